//! examples/covering-discs (seed 000) at a reduced size: the multibody seeding unit (two concave
//! covering discs at an opening angle on free revolutes, the beam with its two 16.7 N/mm springs,
//! the compacting roller) coupled to the soil DEM unit, towed over the seed furrow between two
//! ridges. The bin is cut to 0.55 m with one soybean seed (x = 0.35 m), and the run stops once
//! the discs have passed it (covering only). Seed 000 (Abstract, §2.1.3, §3.1, Conclusion 1)
//! states that after covering the seed's vertical displacement (along the travel) rises and its
//! horizontal (lateral) displacement falls as the forward speed rises, and that both fall as the
//! opening angle of the discs rises; on the two-level subset 0.75 / 1.47 m/s at 50°, and 50° /
//! 70° at 0.75 m/s, those four directions are asserted, and the largest soil particle speed must
//! rise with the forward speed (seed 000: 1.49 → 1.96 m/s).

#[path = "support.rs"]
mod support;

use std::path::{Path, PathBuf};

use host::master::{run_system, RunOptions};
use host::pack::{pack, PackOptions};
use host::results::Run;
use host::system::System;
use support::workspace;

/// Travel [m] at which the covering is read: the discs' rim centres 0.15 m past the seed
/// (start x = -0.20 m, seed at 0.35 m), before the roller (axle at -0.48 m, front 0.12 m ahead)
/// reaches it.
const COVERED_AT: f64 = 0.70;
/// Stop time [s]: the travel ramps to speed over 0.1-0.3 s, so 0.75 m/s covers 0.70 m by 1.13 s.
const STOP: f64 = 1.15;

/// Replace `from` by `to` in `text`, failing when the example no longer has `from`.
fn edit(text: &str, from: &str, to: &str) -> String {
    assert!(text.contains(from), "the example's scenario changed (`{from}` not found): update the test");
    text.replacen(from, to, 1)
}

/// Copy the example into `dir` at the reduced size: bin 0.55 m (x 0.05-0.60 m), one seed,
/// settling limited to 0.6 s.
fn reduced_copy(dir: &Path) -> PathBuf {
    let src = workspace().join("examples/covering-discs");
    let dst = dir.join("covering-discs");
    for sub in ["mbd", "dem"] {
        std::fs::create_dir_all(dst.join(sub)).expect("mkdir");
    }
    std::fs::copy(src.join("system.toml"), dst.join("system.toml")).expect("copy system");
    std::fs::copy(src.join("mbd/model.toml"), dst.join("mbd/model.toml")).expect("copy model");
    let s = std::fs::read_to_string(src.join("dem/scenario.toml")).expect("read scenario");
    let s = edit(&s, "size = [1.0, 0.45, 0.40]", "size = [0.55, 0.45, 0.40]");
    let s = edit(&s, "end = [0.90, 0.225]", "end = [0.60, 0.225]");
    let s = edit(&s, "settle_time = 0.8", "settle_time = 0.6");
    let cut = |s: &str, start: &str, end: &str| {
        let a = s.find(start).unwrap_or_else(|| panic!("`{start}` not in the scenario: update the test"));
        let b = a + s[a..].find(end).unwrap_or_else(|| panic!("`{end}` not after `{start}`: update the test"));
        format!("{}{}", &s[..a], &s[b..])
    };
    let s = cut(&s, "[[factories]]\nname = \"seed2\"", "[measure]");
    let s = cut(&s, "[[measure.tracked]]\nname = \"seed2\"", "# Heaped soil");
    assert!(!s.contains("seed2"), "seed 2 is still in the reduced scenario");
    std::fs::write(dst.join("dem/scenario.toml"), s).expect("write scenario");
    dst
}

/// The covering result of one run: (|dx|, |dy|) of seed 1 after covering [m] and the largest
/// particle speed once the unit moves [m/s].
struct Covering {
    vertical: f64,
    horizontal: f64,
    max_speed: f64,
}

fn covering(run: &Run) -> Covering {
    let sig = |n: &str| run.signal(n).unwrap_or_else(|| panic!("signal {n} not recorded"));
    let q = sig("mbd.travel.q");
    let k =
        q.iter().position(|&v| v >= COVERED_AT).unwrap_or_else(|| panic!("the unit travelled only {:?} m", q.last()));
    let (dx, dy) = (sig("dem.tracked.seed1.dx"), sig("dem.tracked.seed1.dy"));
    let speed = sig("dem.dem.max_speed");
    let max_speed = (0..q.len()).filter(|&i| q[i] > 0.0).map(|i| speed[i]).fold(0.0, f64::max);
    Covering { vertical: dx[k].abs(), horizontal: dy[k].abs(), max_speed }
}

#[test]
fn seed_displacement_after_covering_follows_speed_and_opening_angle() {
    let tmp = tempfile::tempdir().expect("temp dir");
    let example = reduced_copy(tmp.path());
    let system = System::load(&example).unwrap_or_else(|e| panic!("{e}"));
    let mut packed = pack(&system, &tmp.path().join("fmus"), &PackOptions { quiet: true, ..PackOptions::default() })
        .unwrap_or_else(|e| panic!("{e}"))
        .system;
    packed.experiment.stop = STOP;
    packed.output.signals.retain(|s| !s.contains("seed2"));
    let run = |angle_deg: f64, speed: f64| {
        let mut s = packed.clone();
        let mbd = s.components.iter_mut().find(|c| c.name == "mbd").expect("mbd component");
        mbd.parameters.insert("open_l.scale".to_owned(), angle_deg.to_radians());
        mbd.parameters.insert("travel.scale".to_owned(), speed);
        let c = covering(&run_system(&s, &RunOptions::default()).unwrap_or_else(|e| panic!("{e}")));
        println!(
            "{angle_deg} deg, {speed} m/s: seed after covering vertical {:.1} mm, horizontal {:.1} mm; max soil speed {:.2} m/s",
            c.vertical * 1e3,
            c.horizontal * 1e3,
            c.max_speed
        );
        c
    };
    let slow = run(50.0, 0.75);
    let fast = run(50.0, 1.47);
    let wide = run(70.0, 0.75);
    assert!(
        fast.max_speed > slow.max_speed,
        "max soil speed must rise with speed: {} -> {} m/s",
        slow.max_speed,
        fast.max_speed
    );
    assert!(
        fast.vertical > slow.vertical,
        "vertical displacement must rise with speed: {} -> {} m",
        slow.vertical,
        fast.vertical
    );
    assert!(
        fast.horizontal < slow.horizontal,
        "horizontal displacement must fall with speed: {} -> {} m",
        slow.horizontal,
        fast.horizontal
    );
    assert!(
        wide.vertical < slow.vertical,
        "vertical displacement must fall with opening angle 50 -> 70 deg: {} -> {} m",
        slow.vertical,
        wide.vertical
    );
    assert!(
        wide.horizontal < slow.horizontal,
        "horizontal displacement must fall with opening angle 50 -> 70 deg: {} -> {} m",
        slow.horizontal,
        wide.horizontal
    );
}
