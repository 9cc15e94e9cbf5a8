//! Shared setup of the end-to-end tests in this folder: the press-roller example packed once
//! per test process, runs of variants of it through the host's master, and signal statistics.

#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use host::master::{run_system, RunOptions};
use host::pack::{pack, PackOptions};
use host::results::Run;
use host::system::{AlgorithmKind, System};

/// The workspace root.
pub fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().expect("host is in the workspace").to_owned()
}

/// The press-roller example packed into FMUs (once per process): the packed system.
pub fn packed_press_roller() -> &'static System {
    static PACKED: OnceLock<(tempfile::TempDir, System)> = OnceLock::new();
    &PACKED
        .get_or_init(|| {
            let dir = tempfile::tempdir().expect("temp dir");
            let system = System::load(&workspace().join("examples/press-roller")).unwrap_or_else(|e| panic!("{e}"));
            let packed = pack(&system, dir.path(), &PackOptions { quiet: true, ..PackOptions::default() })
                .unwrap_or_else(|e| panic!("{e}"));
            (dir, packed.system)
        })
        .1
}

/// The packed FMU of a component of the press-roller example.
pub fn fmu_path(component: &str) -> PathBuf {
    let s = packed_press_roller();
    let c = s.components.iter().find(|c| c.name == component).expect("component");
    s.fmu_path(c).expect("packed component has an FMU")
}

/// A variant of the packed press roller: algorithm, communication step, stop time and
/// parameter overrides (`component.parameter`).
pub fn run_variant(algorithm: AlgorithmKind, step: f64, stop: f64, overrides: &[(&str, f64)]) -> Run {
    let mut s = packed_press_roller().clone();
    s.experiment.algorithm = algorithm;
    s.experiment.step = step;
    s.experiment.stop = stop;
    for (name, value) in overrides {
        let (comp, param) = name.split_once('.').expect("component.parameter");
        let c = s.components.iter_mut().find(|c| c.name == comp).expect("component");
        c.parameters.insert(param.to_owned(), *value);
    }
    run_system(&s, &RunOptions::default()).unwrap_or_else(|e| panic!("{e}"))
}

/// Pack `examples/<example>/<file>` into a temporary folder and run it to `stop` [s] with
/// parameter overrides (`component.parameter`).
pub fn run_example(example: &str, file: &str, stop: f64, overrides: &[(&str, f64)]) -> Run {
    let dir = tempfile::tempdir().expect("temp dir");
    let system = System::load(&workspace().join("examples").join(example).join(file)).unwrap_or_else(|e| panic!("{e}"));
    let mut s = pack(&system, dir.path(), &PackOptions { quiet: true, ..PackOptions::default() })
        .unwrap_or_else(|e| panic!("{e}"))
        .system;
    s.experiment.stop = stop;
    for (name, value) in overrides {
        let (comp, param) = name.split_once('.').expect("component.parameter");
        let c = s.components.iter_mut().find(|c| c.name == comp).expect("component");
        c.parameters.insert(param.to_owned(), *value);
    }
    run_system(&s, &RunOptions::default()).unwrap_or_else(|e| panic!("{e}"))
}

/// A recorded signal.
pub fn signal(run: &Run, name: &str) -> Vec<f64> {
    run.signal(name).unwrap_or_else(|| panic!("signal {name} not recorded; have {:?}", run.signals))
}

/// Mean of a signal over the communication points with `from <= t <= to`.
pub fn mean_over(run: &Run, name: &str, from: f64, to: f64) -> f64 {
    let y = signal(run, name);
    let sel: Vec<f64> =
        run.times.iter().zip(&y).filter(|(t, _)| **t >= from - 1e-12 && **t <= to + 1e-12).map(|(_, v)| *v).collect();
    assert!(!sel.is_empty(), "no samples of {name} in [{from}, {to}]");
    sel.iter().sum::<f64>() / sel.len() as f64
}

/// Total mass carried by the soil in the example: slide + roller [kg] (model.toml).
pub const SOIL_BORNE_MASS: f64 = 10.0;
/// Roller radius [m] (dem/scenario.toml).
pub const ROLLER_RADIUS: f64 = 0.06;
