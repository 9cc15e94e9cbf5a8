//! examples/slope-adaptive (seed 002) at a reduced size (particle radius 10 mm): the multibody
//! SACCD (two sprung, inclined compacting wheels, opener, roll at the slope variation rate)
//! coupled to the EEPA soil bed.
//! - Seed 002 §3.3 states that the left and right wheel forces are nearly identical at 0 rad/s
//!   and diverge as the slope variation rate grows; on the two-level subset 0 and 0.35 rad/s the
//!   left–right asymmetry of the mean compaction force must grow. Checked on the earlier 80 mm
//!   bed: on the default's 0.14 m bed the 10 mm packing alone gave the two wheels 13 % apart at
//!   0 rad/s (0.128 at 0, 0.124 at 0.35 rad/s, measured once), more than 10 mm resolves; the
//!   default's 7 mm bed shows the growth (README.md).
//! - Seed 002 §2.4 reads CVSC at 0.05 m with a penetrometer on the seed row: the default's
//!   0.14 m bed must leave the probe room to reach 0.05 m (fmu-dem refuses a tip within two
//!   particle diameters of the floor), and CVSC must come out finite and positive (the CV of five
//!   resistances is zero only if they are all equal).

use std::path::{Path, PathBuf};

use host::master::{run_system, RunOptions};
use host::pack::{pack, PackOptions};
use host::results::Run;
use host::system::System;

/// Time window of the steady contact [s] (wheels in the soil from about 0.13 s).
const WINDOW: (f64, f64) = (0.18, 0.30);
/// The penetrometer is probed this long before the end of the reduced run [s].
const PROBE_BEFORE_END: f64 = 0.005;

/// Which soil bin the reduced copy has.
#[derive(Clone, Copy)]
enum Bin {
    /// The default's 0.14 m bed with its penetrometer, probed at the reduced run's end.
    Default,
    /// The earlier default's 80 mm bed (floor at z = 0, same surface height), no penetrometer.
    Shallow,
}

fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().expect("host is in the workspace").to_owned()
}

/// `text` with `from` replaced by `to`; panics naming the key if `from` is not in it.
fn edit(text: &str, from: &str, to: &str) -> String {
    assert!(text.contains(from), "the example no longer has `{from}`: update the test");
    text.replace(from, to)
}

/// Copy the example into `dir` at the reduced size (particle radius 10 mm) with `bin`.
fn reduced_copy(dir: &Path, bin: Bin) -> PathBuf {
    let src = workspace().join("examples/slope-adaptive");
    let dst = dir.join("slope-adaptive");
    for sub in ["mbd", "dem"] {
        std::fs::create_dir_all(dst.join(sub)).expect("mkdir");
    }
    std::fs::copy(src.join("mbd/model.toml"), dst.join("mbd/model.toml")).expect("copy model");
    let system = std::fs::read_to_string(src.join("system.toml")).expect("read system");
    let scenario = std::fs::read_to_string(src.join("dem/scenario.toml")).expect("read scenario");
    let cut = scenario.find("[measure.penetrometer]").expect("the example has a penetrometer");
    let (bed, probe) = scenario.split_at(cut);
    assert!(probe.contains("cvsc_depth = 0.05\n"), "the default penetrometer must read CVSC at seed 002's 0.05 m");
    let bed = edit(bed, "radius = 0.007", "radius = 0.010");
    let (system, scenario) = match bin {
        Bin::Default => {
            let probe = edit(probe, "time = 0.335\n", &format!("time = {}\n", WINDOW.1 - PROBE_BEFORE_END));
            (system, bed + &probe)
        }
        Bin::Shallow => {
            let bed = edit(&bed, "min_corner = [0.0, 0.0, -0.06]", "min_corner = [0.0, 0.0, 0.0]");
            let bed = edit(&bed, "size = [1.15, 0.24, 0.46]", "size = [1.15, 0.24, 0.40]");
            let bed = edit(&bed, "fill_height = 0.14\n", "fill_height = 0.08\n");
            let system: String =
                system.lines().filter(|l| !l.contains("dem.penetrometer.")).map(|l| format!("{l}\n")).collect();
            (system, bed)
        }
    };
    std::fs::write(dst.join("system.toml"), system).expect("write system");
    std::fs::write(dst.join("dem/scenario.toml"), scenario).expect("write scenario");
    dst
}

/// The reduced example with `bin`, packed into `tmp`, run to `WINDOW.1` at each slope rate
/// [rad/s].
fn run_rates(tmp: &Path, bin: Bin, rates: &[f64]) -> Vec<Run> {
    let example = reduced_copy(tmp, bin);
    let system = System::load(&example).unwrap_or_else(|e| panic!("{e}"));
    let packed = pack(&system, &tmp.join("fmus"), &PackOptions { quiet: true, ..PackOptions::default() })
        .unwrap_or_else(|e| panic!("{e}"))
        .system;
    rates
        .iter()
        .map(|&rate| {
            let mut s = packed.clone();
            s.experiment.stop = WINDOW.1;
            let mbd = s.components.iter_mut().find(|c| c.name == "mbd").expect("mbd component");
            mbd.parameters.insert("roll.scale".to_owned(), rate);
            run_system(&s, &RunOptions::default()).unwrap_or_else(|e| panic!("{e}"))
        })
        .collect()
}

fn mean_over(run: &Run, name: &str) -> f64 {
    let y = run.signal(name).unwrap_or_else(|| panic!("signal {name} not recorded"));
    let sel: Vec<f64> =
        run.times.iter().zip(&y).filter(|(t, _)| **t >= WINDOW.0 && **t <= WINDOW.1).map(|(_, v)| *v).collect();
    sel.iter().sum::<f64>() / sel.len() as f64
}

/// Mean vertical soil force on the left and right wheel over `WINDOW` [N].
fn wheel_forces(run: &Run) -> (f64, f64) {
    (mean_over(run, "dem.wheel_l.force.z"), mean_over(run, "dem.wheel_r.force.z"))
}

#[test]
fn left_right_asymmetry_grows_with_the_slope_variation_rate() {
    let tmp = tempfile::tempdir().expect("temp dir");
    let rates = [0.0, 0.35];
    let mut asym = Vec::new();
    for (run, rate) in run_rates(tmp.path(), Bin::Shallow, &rates).iter().zip(rates) {
        let (l, r) = wheel_forces(run);
        let a = (l - r).abs() / (0.5 * (l + r));
        println!("rate {rate} rad/s: mean compaction force left {l:.2} N, right {r:.2} N, asymmetry {a:.3}");
        assert!(l > 5.0 && r > 5.0, "both wheels must carry soil load (left {l} N, right {r} N)");
        asym.push(a);
    }
    assert!(asym[1] > asym[0], "the left-right asymmetry must grow with the slope rate: {asym:?}");
}

#[test]
fn the_default_bed_gives_cvsc_at_the_seeds_depth() {
    let tmp = tempfile::tempdir().expect("temp dir");
    let runs = run_rates(tmp.path(), Bin::Default, &[0.35]);
    let run = &runs[0];
    let (l, r) = wheel_forces(run);
    assert!(l > 5.0 && r > 5.0, "both wheels must carry soil load (left {l} N, right {r} N)");
    let last = |name: &str| {
        let y = run.signal(name).unwrap_or_else(|| panic!("signal {name} not recorded"));
        *y.last().expect("a recorded run has samples")
    };
    let (cvsc, q) = (last("dem.penetrometer.cvsc"), last("dem.penetrometer.mean_resistance"));
    println!("0.35 rad/s: CVSC at 0.05 m {cvsc:.2} %, mean resistance {:.1} kPa", 1e-3 * q);
    assert!(q.is_finite() && q > 0.0, "the probe must meet soil resistance at 0.05 m, got {q} Pa");
    assert!(cvsc.is_finite() && cvsc > 0.0, "CVSC at 0.05 m must be finite and positive, got {cvsc}");
}
