//! Integration tests of fmu-mbd: benchmarks with reference solutions, analytic checks, and the
//! API contracts (state save/restore, error messages). One test binary for the crate.

mod a01_pendulum;
mod a03_andrews;
mod a05_flyball;
mod couplers;
mod drivers;
mod energy;
mod fmu_unit;
mod force_elements;
mod gear_velocity;
mod joints;
mod model_errors;
mod press_roller;
mod prismatic_spring;
mod redundant;
mod road;
mod seed001_roller;
mod state;

use std::path::PathBuf;

/// Path of a file under the shared benchmark data.
pub fn benchmark_file(name: &str) -> PathBuf {
    let here = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    for base in [
        here.join("../../shared/data/mbd-benchmarks"),
        here.join("../shared/data/mbd-benchmarks"),
        PathBuf::from("/work/shared/data/mbd-benchmarks"),
    ] {
        let p = base.join(name);
        if p.exists() {
            return p;
        }
    }
    panic!("benchmark file {name} not found under shared/data/mbd-benchmarks");
}

/// Path of a file under the shared seed data.
pub fn seed_file(name: &str) -> PathBuf {
    let here = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    for base in [
        here.join("../../shared/data/seeds"),
        here.join("../shared/data/seeds"),
        PathBuf::from("/work/shared/data/seeds"),
    ] {
        let p = base.join(name);
        if p.exists() {
            return p;
        }
    }
    panic!("seed file {name} not found under shared/data/seeds");
}
