//! The double-press seeding and covering device of seed 001, examples/double-press: the
//! multibody unit (grooving roller on a free vertical slide, rotary tiller of four L-blades at
//! working depth L and speed N, floating rear press roller on pin and spring, towed at V)
//! coupled to the EEPA soil DEM unit, run by the host at a reduced size (particle radius 10 mm
//! instead of 7 mm for the soil and the 24 wheat seeds, dt 2e-4 s, the stop set per speed to just
//! after the rear roller has passed the measured row). The trend directions seed 001 states, on a
//! two-level subset:
//! - seeding depth rises with the protrusion height H (Section 3.1.1, Table 6): H 25 → 35 mm
//!   (Table 3's single-factor levels) at 7.5 km/h;
//! - seeding depth rises with the forward speed V (Section 3.1.1, Table 6): 4.5 → 7.5 km/h at
//!   H = 25 mm;
//! - the coefficient of variation of the covering mass over the zones rises with V
//!   (Section 3.2.1, Table 9): 4.5 → 7.5 km/h, the same two runs;
//! - the covering mass falls from its peak near 4.5 km/h to 7.5 km/h (Table 9), the same two runs.
//!
//! Only the last is asserted in a test that runs; the other three are ignored tests (at this
//! size they do not hold above the bed's run-to-run scatter: README, Test). Each run's own
//! measures must also be sane: every seed pressed below the surface, covering
//! soil in every zone.

#[path = "support.rs"]
mod support;

use host::master::{run_system, RunOptions};
use host::pack::{pack, PackOptions};
use host::results::Run;
use host::system::System;
use support::workspace;

const KMH: f64 = 1.0 / 3.6;

/// Copy the example into `dir` at the reduced size: particle radius 10 mm (the bed's and the wheat
/// seeds' sphere), dt 2e-4 s.
fn reduced_copy(dir: &std::path::Path) -> std::path::PathBuf {
    let src = workspace().join("examples/double-press");
    let dst = dir.join("double-press");
    for sub in ["mbd", "dem"] {
        std::fs::create_dir_all(dst.join(sub)).expect("mkdir");
    }
    std::fs::copy(src.join("system.toml"), dst.join("system.toml")).expect("copy system");
    std::fs::copy(src.join("mbd/model.toml"), dst.join("mbd/model.toml")).expect("copy model");
    let scenario = std::fs::read_to_string(src.join("dem/scenario.toml")).expect("read scenario");
    let reduced = scenario.replace("radius = 0.007", "radius = 0.010").replace("dt = 1.0e-4", "dt = 2.0e-4");
    assert_eq!(
        reduced.matches("0.010").count(),
        scenario.matches("0.010").count() + 2,
        "the bed radius or the wheat seed's sphere radius key moved: update the test"
    );
    assert!(reduced.contains("dt = 2.0e-4"), "the dt key moved: update the test");
    std::fs::write(dst.join("dem/scenario.toml"), reduced).expect("write scenario");
    dst
}

/// Seeding depth [mm], qualified rate [%], covering mass [g per zone] and its CV [%] at the end.
struct Measures {
    depth: f64,
    qualified: f64,
    mass: f64,
    cv: f64,
}

fn last(run: &Run, name: &str) -> f64 {
    *run.signal(name).unwrap_or_else(|| panic!("signal {name} not recorded")).last().expect("samples")
}

fn run(packed: &System, h: f64, v_kmh: f64) -> Measures {
    let mut s = packed.clone();
    // The rear roller's back edge starts 1.34 m behind the measured row's end (x 0.60 m): it has
    // passed the row after 1.35 m of travel (counted from the 0.1 s ramp's half); 0.1 s more lets
    // thrown seeds land (0.02 s left one in the air at 7.5 km/h), and the grooving roller's front
    // is then still 63 mm or more short of the bin's end wall (examples/double-press/sweep.sh's stop).
    s.experiment.stop = 0.2 + 1.35 / (v_kmh * KMH);
    let dem = s.components.iter_mut().find(|c| c.name == "dem").expect("dem component");
    dem.parameters.insert("groover.shape.protrusion_height".to_owned(), h);
    let mbd = s.components.iter_mut().find(|c| c.name == "mbd").expect("mbd component");
    mbd.parameters.insert("travel.speed".to_owned(), v_kmh * KMH);
    let r = run_system(&s, &RunOptions::default()).unwrap_or_else(|e| panic!("{e}"));
    let m = Measures {
        depth: 1e3 * last(&r, "dem.tracked.depth_mean"),
        qualified: last(&r, "dem.tracked.qualified"),
        mass: 1e3 * last(&r, "dem.zones.mass_mean"),
        cv: last(&r, "dem.zones.mass_cv"),
    };
    println!(
        "H {:.0} mm, V {v_kmh} km/h: depth {:.2} mm, qualified {:.0} %, covering mass {:.1} g, CV {:.2} %",
        1e3 * h,
        m.depth,
        m.qualified,
        m.mass,
        m.cv
    );
    assert!(m.depth > 5.0, "the seeds must end below the surface: mean depth {} mm", m.depth);
    assert!(m.mass > 10.0, "covering soil must lie over the furrow: {} g per zone", m.mass);
    m
}

/// The three runs of the subset (packed once per test process): (H 25 mm, 7.5 km/h),
/// (H 35 mm, 7.5 km/h), (H 25 mm, 4.5 km/h).
fn runs() -> &'static [Measures; 3] {
    static RUNS: std::sync::OnceLock<[Measures; 3]> = std::sync::OnceLock::new();
    RUNS.get_or_init(|| {
        let tmp = tempfile::tempdir().expect("temp dir");
        let example = reduced_copy(tmp.path());
        let system = System::load(&example).unwrap_or_else(|e| panic!("{e}"));
        let packed = pack(&system, &tmp.path().join("fmus"), &PackOptions { quiet: true, ..PackOptions::default() })
            .unwrap_or_else(|e| panic!("{e}"))
            .system;
        [run(&packed, 0.025, 7.5), run(&packed, 0.035, 7.5), run(&packed, 0.025, 4.5)]
    })
}

/// Seed 001 Table 9 and Section 3.2.1: the covering mass peaks near 4.5 km/h, so it is lower at
/// 7.5 km/h than at 4.5 km/h (held on this bed and on two others, `dem.bed.seed` 2002 and 2003:
/// README, Test).
#[test]
fn covering_mass_falls_past_its_peak_with_speed() {
    let [low_h_fast, _, low_h_mid] = runs();
    assert!(
        low_h_fast.mass < low_h_mid.mass,
        "the covering mass must fall from its peak near 4.5 km/h to 7.5 km/h: {} -> {} g",
        low_h_mid.mass,
        low_h_fast.mass
    );
}

/// Seed 001 Table 9 and Section 3.2.1: the CV of the covering mass rises with V. Asserted (and
/// held) while the seeds were soil particles of the bed; with the wheat seeds (issue 6) this bed
/// gives 45.5 -> 28.5 % and two other beds 37.2 -> 44.6 and 41.8 -> 49.2 % (README, Test): the mean
/// over the three is flat, so the assertion stands as the paper states it and the test is ignored
/// (`-- --ignored` runs it).
#[test]
#[ignore = "with the wheat seeds the CV direction holds on 2 of 3 beds, not on the test's (README, Test)"]
fn covering_cv_rises_with_speed() {
    let [low_h_fast, _, low_h_mid] = runs();
    assert!(
        low_h_fast.cv > low_h_mid.cv,
        "the CV of the covering mass must rise with V (4.5 -> 7.5 km/h at H 25 mm): {} -> {} %",
        low_h_mid.cv,
        low_h_fast.cv
    );
}

/// Seed 001 Table 6: seeding depth rises with H and with V. At this reduced size the mean depth
/// of the tracked seeds scatters by more than either effect: the two directions swapped between
/// two engine builds that differ only in the order of floating-point force sums (H: 43.6 → 49.4
/// then 59.1 → 51.8 mm; V: 47.2 → 43.6 then 37.5 → 59.1 mm). The assertions stand as the paper
/// states them and the test is ignored (`-- --ignored` runs it); README, "Why we differ".
#[test]
#[ignore = "not resolved above the bed's noise at this size: the directions swap between engine builds (README, Why we differ)"]
fn depth_rises_with_protrusion_height_and_speed() {
    let [low_h_fast, high_h_fast, low_h_mid] = runs();
    assert!(
        high_h_fast.depth > low_h_fast.depth,
        "seeding depth must rise with H (25 -> 35 mm at 7.5 km/h): {} -> {} mm",
        low_h_fast.depth,
        high_h_fast.depth
    );
    assert!(
        low_h_fast.depth > low_h_mid.depth,
        "seeding depth must rise with V (4.5 -> 7.5 km/h at H 25 mm): {} -> {} mm",
        low_h_mid.depth,
        low_h_fast.depth
    );
}
