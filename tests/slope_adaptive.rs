//! examples/slope-adaptive (seed 002) at a reduced size: the multibody SACCD (two sprung,
//! inclined compacting wheels, opener, roll at the slope variation rate) coupled to the EEPA
//! soil bed. Seed 002 §3.3 states that the left and right wheel forces are nearly identical at
//! 0 rad/s and diverge as the slope variation rate grows; on the two-level subset 0 and
//! 0.35 rad/s the left–right asymmetry of the mean compaction force must grow.

use std::path::{Path, PathBuf};

use host::master::{run_system, RunOptions};
use host::pack::{pack, PackOptions};
use host::results::Run;
use host::system::System;

/// Time window of the steady contact [s] (wheels in the soil from about 0.13 s).
const WINDOW: (f64, f64) = (0.18, 0.30);

fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().expect("host is in the workspace").to_owned()
}

/// Copy the example into `dir` at the reduced size: particle radius 10 mm, no penetrometer.
fn reduced_copy(dir: &Path) -> PathBuf {
    let src = workspace().join("examples/slope-adaptive");
    let dst = dir.join("slope-adaptive");
    for sub in ["mbd", "dem"] {
        std::fs::create_dir_all(dst.join(sub)).expect("mkdir");
    }
    let system = std::fs::read_to_string(src.join("system.toml")).expect("read system");
    let system: String =
        system.lines().filter(|l| !l.contains("dem.penetrometer.")).map(|l| format!("{l}\n")).collect();
    std::fs::write(dst.join("system.toml"), system).expect("write system");
    std::fs::copy(src.join("mbd/model.toml"), dst.join("mbd/model.toml")).expect("copy model");
    let scenario = std::fs::read_to_string(src.join("dem/scenario.toml")).expect("read scenario");
    let cut = scenario.find("[measure.penetrometer]").expect("the example has a penetrometer");
    let reduced = scenario[..cut].replace("radius = 0.007", "radius = 0.010");
    assert_ne!(reduced, scenario[..cut], "the bed radius key moved: update the test");
    std::fs::write(dst.join("dem/scenario.toml"), reduced).expect("write scenario");
    dst
}

fn mean_over(run: &Run, name: &str) -> f64 {
    let y = run.signal(name).unwrap_or_else(|| panic!("signal {name} not recorded"));
    let sel: Vec<f64> =
        run.times.iter().zip(&y).filter(|(t, _)| **t >= WINDOW.0 && **t <= WINDOW.1).map(|(_, v)| *v).collect();
    sel.iter().sum::<f64>() / sel.len() as f64
}

#[test]
fn left_right_asymmetry_grows_with_the_slope_variation_rate() {
    let tmp = tempfile::tempdir().expect("temp dir");
    let example = reduced_copy(tmp.path());
    let system = System::load(&example).unwrap_or_else(|e| panic!("{e}"));
    let packed = pack(&system, &tmp.path().join("fmus"), &PackOptions { quiet: true, ..PackOptions::default() })
        .unwrap_or_else(|e| panic!("{e}"))
        .system;
    let mut asym = Vec::new();
    for rate in [0.0, 0.35] {
        let mut s = packed.clone();
        s.experiment.stop = WINDOW.1;
        let mbd = s.components.iter_mut().find(|c| c.name == "mbd").expect("mbd component");
        mbd.parameters.insert("roll.scale".to_owned(), rate);
        let run = run_system(&s, &RunOptions::default()).unwrap_or_else(|e| panic!("{e}"));
        let (l, r) = (mean_over(&run, "dem.wheel_l.force.z"), mean_over(&run, "dem.wheel_r.force.z"));
        let a = (l - r).abs() / (0.5 * (l + r));
        println!("rate {rate} rad/s: mean compaction force left {l:.2} N, right {r:.2} N, asymmetry {a:.3}");
        assert!(l > 5.0 && r > 5.0, "both wheels must carry soil load (left {l} N, right {r} N)");
        asym.push(a);
    }
    assert!(asym[1] > asym[0], "the left-right asymmetry must grow with the slope rate: {asym:?}");
}
