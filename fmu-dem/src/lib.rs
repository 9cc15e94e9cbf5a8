//! Soil DEM (discrete element method) for soil-engaging seeding tools: spherical particles with
//! contact laws as EDEM documents them (see `/work/shared/FORCE_LAWS.md`), chosen per material
//! pair: Hertz–Mindlin (no slip) by default, EEPA or hysteretic-spring normal laws, JKR or linear
//! cohesion, CDT or EPSD rolling resistance; soil properties interpolated in moisture;
//! a uniform cell grid with a Verlet skin for neighbour search, planar walls and a box container,
//! kinematic tool bodies (boxes, cylinders and triangle meshes: STL files or the paper tools'
//! parameter generators of [`geometry`]) whose contact loads are returned time-averaged over an
//! advance, and semi-implicit Euler time integration; Bonding V2 bonds (`bond.rs`) and seed
//! 001's straw layer of bonded rigid-element chains (`straw.rs`); measurements (`measure/`: box zones,
//! tracked particles, penetrometer and CVSC, surface line, tool force series, CSV); VTK
//! snapshots for ParaView ([`vtk`]).
//!
//! Mesh tools: `shape = { type = "mesh", file = "disc.stl", scale = 0.001 }` (binary or ASCII
//! STL, relative to the scenario's folder, i.e. the FMU's `resources/`; [`stl`] refuses malformed
//! files with the reason), or a generator, e.g. `shape = { type = "covering_disc", diameter =
//! 0.36, sphere_radius = 0.5, open_angle_deg = 60.0 }`, `press_roller`, `tiller_blade`,
//! `paddle_wheel`, `compacting_wheel`, `cavity_former`, whose numbers are scenario parameters
//! (`NAME.shape.PARAM`). Sphere–mesh contact (`contact/sphere_mesh.rs`) finds the triangles near
//! a sphere through a BVH ([`bvh`]), classifies the closest point as face, edge or vertex and
//! keeps one contact per smooth surface, so the existing contact laws apply unchanged.
//!
//! The state lives in [`World`]; the step pipeline (`step.rs`: neighbours → contact forces →
//! accumulation → integration) holds only scratch buffers. All parallel work (rayon) writes into
//! per-contact or per-particle slots and every sum runs in a fixed sequential order, so results
//! are bit-identical whatever the thread count.
//!
//! Particles beyond single spheres: rigid multi-sphere clumps with mass properties integrated
//! over the union of their spheres and a symplectic rigid-body rotation (`clump.rs`, shape
//! library of the papers), size distributions with a coarse-graining factor (`size_dist.rs`),
//! particle factories inserting during the run (`factory.rs`), saved checksummed beds
//! (`bed_file.rs`, `examples/build_bed.rs`), furrows cut or ridges built (`furrow.rs`), the
//! scenario sections `[[shapes]]`, `[[factories]]`, `[[furrows]]`, `[bed] file`
//! (`scenario_particles.rs`) and the angle-of-repose plate test (`repose.rs`).
//!
//! Entry points: [`Scenario`] (TOML configuration), [`World::new`], [`World::settle`],
//! [`World::set_tool_motion`], [`World::advance`], [`World::tool_force`].
#![warn(missing_docs)]
// Units are written in brackets, `[m]`, `[Pa]`, `[1]` (project style); they are not links.
#![allow(rustdoc::broken_intra_doc_links)]

pub mod bed;
pub mod bed_file;
pub mod bond;
pub mod bvh;
pub mod clump;
mod clump_world;
pub mod contact;
pub mod domain;
pub mod error;
pub mod factory;
#[doc(hidden)]
#[rustfmt::skip]
pub mod fmi2_exports;
pub mod fmu;
mod forces;
pub mod furrow;
mod gather;
pub mod geometry;
pub mod grid;
pub mod history;
pub mod impact_time;
mod integrate;
mod lanes;
pub mod material;
pub mod measure;
pub mod mesh;
pub mod moisture;
pub mod neighbour;
pub mod particles;
pub mod reorder;
pub mod repose;
pub mod rng;
pub mod scenario;
pub mod scenario_particles;
pub mod size_dist;
mod step;
pub mod stl;
pub mod straw;
pub mod timers;
pub mod tool;
pub mod vtk;
pub mod wall;
pub mod world;

/// A 3-vector of `f64` (positions [m], velocities [m/s], forces [N], …).
pub type Vec3 = nalgebra::Vector3<f64>;

pub use bed::{BedReport, SettleReport};
pub use bond::{Bond, BondEnd, BondParams, BondSet};
pub use clump::{ClumpPlacement, ClumpSet, ClumpShape, MassProperties, ShapeSphere};
pub use contact::{CohesionLaw, ContactLaws, EepaParams, HystereticParams, NormalLaw, RollingLaw};
pub use domain::Aabb;
pub use error::DemError;
pub use factory::{FactoryReport, FactorySpec, Region};
pub use material::{InteractionPair, Material, MaterialId, MaterialTable, PairCoeffs};
pub use moisture::{MoistureRow, MoistureSpec};
pub use particles::{ParticleSpec, Particles};
pub use scenario::{PairSpec, ParamInfo, Scenario};
pub use size_dist::{SizeClass, SizeDistribution, SizeSpec};
pub use tool::{BodyLoads, Tool, ToolLoads, ToolShape};
pub use wall::Wall;
pub use world::{AdvanceReport, TimeStep, World, WorldBuilder};

/// Let the plain Hertz–Mindlin pair pass use AVX2 where the CPU has it (`true`, the default) or
/// keep it on the baseline instruction set (`false`). The results are bit-identical either way
/// (`contact/hertz_mindlin_lanes.rs`); the switch exists to test that and to measure the
/// difference. It applies to the whole process.
pub fn set_vector_instructions(enabled: bool) {
    gather::BASELINE_ONLY.store(!enabled, std::sync::atomic::Ordering::Relaxed);
}

/// Whether the plain pair pass uses AVX2 now: allowed ([`set_vector_instructions`]) and the CPU
/// has it.
#[must_use]
pub fn vector_instructions_in_use() -> bool {
    gather::avx2_in_use()
}
