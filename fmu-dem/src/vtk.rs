//! VTK snapshots (placeholder).
