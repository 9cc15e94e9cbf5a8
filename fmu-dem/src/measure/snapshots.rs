//! VTK snapshot series written from inside a run (`[measure] snapshot_every` or
//! `snapshot_interval`): snapshot 0 at the start (the end of initialization), then after every
//! N-th communication step, or at the first communication point at or after each multiple of
//! T [s] past the start (snapshots are taken at step ends, so T below the communication step
//! gives one per step). Files (see `vtk.rs`): `particles_NNNNNN.vtp`, `TOOL_NNNNNN.vtp` per
//! mesh tool, numbered from 0, and `snapshots.pvd`, rewritten after every snapshot so that a run
//! stopped early still leaves a collection ParaView opens. The folder is `snapshot_dir`
//! (default `vtk`), relative to `results_dir` when that is set, else to the working directory;
//! it is created at the start, and a folder that cannot be created or written is an error
//! naming `measure.snapshot_dir` and the path. The counters travel in the unit's saved state,
//! so a step that is rolled back and redone overwrites its numbers.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use super::MeasureSpec;
use crate::error::DemError;
use crate::vtk::{self, SeriesEntry};
use crate::world::World;

/// Default snapshot folder (inside `results_dir`).
pub(crate) const DEFAULT_DIR: &str = "vtk";

/// A running snapshot series.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Snapshots {
    /// Folder [path].
    dir: PathBuf,
    /// Every N communication steps (0: by time).
    every: u64,
    /// Every T seconds of simulation time (0: by steps) [s].
    interval: f64,
    /// Start time [s].
    start: f64,
    /// Communication steps done.
    steps: u64,
    /// Time of the next time-based snapshot [s].
    next_time: f64,
    /// Snapshots written.
    entries: Vec<SeriesEntry>,
}

fn folder_err(dir: &Path, e: impl std::fmt::Display) -> DemError {
    DemError::config("measure.snapshot_dir", format!("`{}`: {e}", dir.display()))
}

impl Snapshots {
    /// Start a series for `spec` on `world` (none if snapshots are off): the folder is resolved
    /// against `base` and created, snapshot 0 written.
    pub fn start(spec: &MeasureSpec, world: &World, base: &Path) -> Result<Option<Self>, DemError> {
        let every = spec.snapshot_every.unwrap_or(0);
        let interval = spec.snapshot_interval.unwrap_or(0.0);
        if every == 0 && interval == 0.0 {
            return Ok(None);
        }
        let sub = spec.snapshot_dir.clone().unwrap_or_else(|| PathBuf::from(DEFAULT_DIR));
        let dir = if sub.is_absolute() {
            sub
        } else {
            match &spec.results_dir {
                Some(r) if r.is_absolute() => r.join(sub),
                Some(r) => base.join(r).join(sub),
                None => base.join(sub),
            }
        };
        std::fs::create_dir_all(&dir).map_err(|e| folder_err(&dir, e))?;
        let start = world.time();
        let mut s = Self { dir, every, interval, start, steps: 0, next_time: start + interval, entries: Vec::new() };
        s.write(world)?;
        Ok(Some(s))
    }

    /// The folder.
    #[must_use]
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// The snapshots written so far.
    #[must_use]
    pub fn entries(&self) -> &[SeriesEntry] {
        &self.entries
    }

    fn write(&mut self, world: &World) -> Result<(), DemError> {
        let e =
            vtk::write_series_snapshot(world, &self.dir, self.entries.len()).map_err(|e| folder_err(&self.dir, e))?;
        self.entries.push(e);
        vtk::write_pvd(&self.dir, &self.entries).map_err(|e| folder_err(&self.dir, e))?;
        Ok(())
    }

    /// After a communication step: write a snapshot if one is due.
    pub fn after_step(&mut self, world: &World) -> Result<(), DemError> {
        self.steps += 1;
        let due = if self.every > 0 {
            self.steps % self.every == 0
        } else {
            let t = world.time();
            let tol = 1e-9 * self.interval.max(t.abs());
            let due = t >= self.next_time - tol;
            while self.next_time <= t + tol {
                let k = ((self.next_time - self.start) / self.interval).round() + 1.0;
                self.next_time = self.start + k * self.interval;
            }
            due
        };
        if due {
            self.write(world)?;
        }
        Ok(())
    }
}
