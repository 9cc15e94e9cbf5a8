//! The seedsim co-simulation host: an FMI 2.0 co-simulation importer ([`fmu`]), the system
//! description ([`system`]), the master algorithms ([`master`]), results ([`results`]) and the
//! packing of workspace units into FMUs ([`pack`]). The `seedsim` binary is its CLI.
//!
//! The host drives FMUs through the FMI C ABI only, exactly as fmpy or libcosim would; it never
//! links the physics crates.

#![warn(missing_docs)]

pub mod bench;
pub mod check;
pub mod diagnose;
pub mod fmu;
pub mod info;
pub mod master;
pub mod pack;
pub mod progress;
pub mod results;
pub mod runner;
pub mod ssp;
pub mod suggest;
pub mod system;

pub use fmu::{Fmu, FmuError, Slave, SlaveOptions};

/// The host's version, recorded in every run.
pub const VERSION: &str = env!("CARGO_PKG_VERSION");
pub mod doe;
pub mod plot;
pub mod report;
pub mod sweep;
