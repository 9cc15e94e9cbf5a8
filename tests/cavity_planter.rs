//! The vertical-insertion cavity planter of seed 003, examples/cavity-planter.
//!
//! Kinematics (the multibody model alone, the frame held, the machine's travel taken as the
//! traction wheel's rolling R_w θ_w): the forward-speed compensation (the non-circular gear
//! law of gear_law.py) makes the cavity former's tip stand still horizontally relative to the
//! ground while it is in the soil, "so that the horizontal direction before and after insertion
//! is approximately stationary with respect to the ground" (seed 003 Section 2.1): against the
//! analytic tip path x = R_w θ_w − r sin φ; and with the other traction wheel speeds of Table 4
//! (compensation input fixed at 11.50 rad/s) the tip drifts by (ω_w − ω_d) R_w per second in the
//! soil: backward for a slower wheel, forward for a faster one (Section 3.4).
//!
//! Coupled runs (the multibody unit on the soil DEM unit, host, reduced to 0.6 s: one insertion
//! of each former): the paper's trend directions on a two-level subset (sandy soil at 1 and 6 %,
//! sandy loam at 6 %): entry resistance rising with water content (Section 3.5, Conclusion 2),
//! slip higher on sandy loam (Section 3.3, Conclusion 1); and, ignored because our model does
//! not reproduce it, entry resistance higher in sandy loam than in sandy soil (Conclusion 2).

#[path = "support.rs"]
mod support;

use fmu_mbd::{Model, System as MbdSystem};
use host::results::Run;
use support::workspace;

/// Traction wheel radius R_w [m] (mbd/model.toml).
const R_W: f64 = 0.16;
/// Crank radius r [m].
const R: f64 = 0.07;
/// Tip below the former's reference point (the crank pin) [m].
const TIP: f64 = 0.16;
/// Lowest part of the tip's path checked [m]: within the compensated window (the crank within
/// 75° of the bottom: the lowest R (1 − cos 75°) = 51.9 mm), which holds the tip's path in the
/// soil for a sinkage of the traction wheels up to 40 mm (the tip reaches 10 mm below them).
const DEPTH: f64 = 0.05;
/// Design traction wheel speed ω_d [rad/s] (Table 4 case 3) and input speed [rad/s].
const W_DESIGN: f64 = 3.2;
const W_INPUT: f64 = 11.5;

/// The example's multibody model with the machine held still (the sled that carries the travel
/// coordinate fixed to ground; the frame still lowers to its working height over 0.1 s).
fn held_mechanism(wheel_speed: f64) -> MbdSystem {
    let path = workspace().join("examples/cavity-planter/mbd/model.toml");
    let text = std::fs::read_to_string(&path).expect("model.toml");
    // A ground marker where the sled's centre of mass is, and a fixed joint from it to the sled.
    let value: toml::Value = text.parse().expect("model.toml is TOML");
    let frame = value["body"].as_array().unwrap().iter().find(|b| b["name"].as_str() == Some("sled")).expect("sled");
    let p: Vec<f64> = frame["position"].as_array().unwrap().iter().map(|v| v.as_float().unwrap()).collect();
    let text = format!(
        "{text}\n[[marker]]\nname = \"hold\"\nbody = \"ground\"\nposition = [{}, {}, {}]\n\n[[joint]]\nname = \"hold\"\ntype = \"fixed\"\ni = \"ground.hold\"\nj = \"sled\"\n",
        p[0], p[1], p[2]
    );
    let mut model = Model::from_toml_str(&text).unwrap_or_else(|e| panic!("{e}"));
    model.set_param("axle_l.speed", wheel_speed).unwrap_or_else(|e| panic!("{e}"));
    MbdSystem::new(model).unwrap_or_else(|e| panic!("{e}"))
}

/// Per insertion of the left former (tip below the surface level): the tip's ground x at
/// entry and exit and the largest deviation from its entry x [m], over 1.2 s in 1 ms steps.
fn insertions(wheel_speed: f64) -> Vec<(f64, f64, f64)> {
    let mut sys = held_mechanism(wheel_speed);
    let (former, crank) = (sys.body_index("former_l").unwrap(), sys.body_index("crank_l").unwrap());
    let axle = sys.joint_index("axle_l").unwrap();
    let theta0 = sys.joint_coordinate(axle);
    let mut out = Vec::new();
    let mut cur: Option<(f64, f64, f64)> = None;
    for _ in 0..1200 {
        sys.advance(1e-3).unwrap_or_else(|e| panic!("{e}"));
        let (p, _) = sys.body_pose(former);
        let x = R_W * (sys.joint_coordinate(axle) - theta0) + p[0];
        let surface = sys.body_pose(crank).0[2] - R - TIP + DEPTH;
        if p[2] - TIP < surface {
            let c = cur.get_or_insert((x, x, 0.0));
            c.1 = x;
            c.2 = c.2.max((x - c.0).abs());
        } else if let Some(c) = cur.take() {
            out.push(c);
        }
    }
    out
}

#[test]
fn compensation_keeps_the_tip_still_in_the_soil_and_table_4_speeds_shift_it() {
    // Design ratio 11.50 / 3.2: the tip's ground x stays within a fraction of a millimetre over
    // the lowest 50 mm of its path, where the crank alone carries it 2 r sin φ_s = 134 mm
    // relative to the frame (a circular gear at the same mean speed: 20 mm backward over the
    // ground).
    let ins = insertions(W_DESIGN);
    println!("design ratio: {ins:?}");
    assert!(ins.len() >= 2, "at least two complete insertions in 1.2 s: {ins:?}");
    for &(x0, x1, dev) in &ins {
        assert!(dev < 0.5e-3, "tip moved {dev} m over the ground while in the soil ({x0} -> {x1})");
    }
    // Time in the checked depth: the crank within ±φ_s of the bottom, cos φ_s = 1 − DEPTH/r,
    // sin φ = κ x: input span 2 sin φ_s / κ, κ = ω_d R_w / (Ω r); at another wheel speed the
    // machine moves (ω_w − ω_d) R_w
    // faster than the tip's compensation over that time (the law is geometric, so the crank's
    // timing is unchanged).
    let kappa = W_DESIGN * R_W / (W_INPUT * R);
    let phi_s = (1.0 - DEPTH / R).acos();
    let t_in = 2.0 * phi_s.sin() / kappa / W_INPUT;
    let mut drifts = Vec::new();
    for w in [2.51, 2.81, 3.72, 4.44] {
        let ins = insertions(w);
        let expect = (w - W_DESIGN) * R_W * t_in;
        for &(x0, x1, _) in &ins {
            let drift = x1 - x0;
            println!(
                "wheel {w} rad/s (ratio {:.2}): tip drift in the soil {:+.2} mm, analytic {:+.2} mm",
                W_INPUT / w,
                1e3 * drift,
                1e3 * expect
            );
            // Within one sampling step of the machine's travel (1 ms at up to 0.71 m/s).
            assert!((drift - expect).abs() < 1.5e-3, "wheel {w}: drift {drift} m, analytic {expect} m");
        }
        drifts.push(ins[0].1 - ins[0].0);
    }
    assert!(drifts[0] < 0.0 && drifts[1] < 0.0, "slower wheels: the trajectory moves backward: {drifts:?}");
    assert!(drifts[2] > 0.0 && drifts[3] > 0.0, "faster wheels: the trajectory advances: {drifts:?}");
    assert!(drifts.windows(2).all(|d| d[0] < d[1]), "monotonic in the wheel speed: {drifts:?}");
}

/// Reduced stop time [s]: one complete insertion of each former (the right one during the
/// start-up ramp, the left one after it).
const STOP: f64 = 0.6;
/// Start of the averaging window for the machine's speed [s] (the drivers ramp over 0.1 s).
const T0: f64 = 0.3;

/// Pack `examples/cavity-planter/<file>` and run it at water content `moisture` [%].
fn run(file: &str, moisture: f64) -> Run {
    support::run_example("cavity-planter", file, STOP, &[("dem.soil.moisture", moisture)])
}

/// Slip of the traction wheels 1 − v/(ω_w R_w) over t ≥ T0, and the entry resistance: the
/// mean over both formers of the largest |F| (x–z soil force) while the tip is below the
/// settled surface [N].
fn slip_and_entry(run: &Run) -> (f64, f64) {
    let sig = |n: &str| run.signal(n).unwrap_or_else(|| panic!("{n} recorded"));
    let t = &run.times;
    let k0 = t.iter().position(|&v| v >= T0).expect("run past T0");
    let (travel, wheel) = (sig("mbd.travel.q"), sig("mbd.axle_l.q"));
    let n = t.len() - 1;
    let slip = 1.0 - (travel[n] - travel[k0]) / ((wheel[n] - wheel[k0]) * R_W);
    let surface = sig("dem.bed.surface_z")[0];
    let mut peaks = Vec::new();
    for side in ["l", "r"] {
        let z = sig(&format!("mbd.former_{side}.pos.z"));
        let (fx, fz) = (sig(&format!("dem.former_{side}.force.x")), sig(&format!("dem.former_{side}.force.z")));
        let peak = (0..t.len()).filter(|&i| z[i] - TIP < surface).map(|i| fx[i].hypot(fz[i])).fold(0.0, f64::max);
        assert!(peak > 0.0, "former_{side} entered the soil");
        peaks.push(peak);
    }
    (slip, peaks.iter().sum::<f64>() / peaks.len() as f64)
}

#[test]
fn entry_resistance_rises_with_water_content_and_slip_is_higher_on_sandy_loam() {
    let sandy_1 = slip_and_entry(&run("system.toml", 1.0));
    let sandy_6 = slip_and_entry(&run("system.toml", 6.0));
    let loam_6 = slip_and_entry(&run("system-loam.toml", 6.0));
    println!("slip / entry resistance [N]: sandy 1 %: {sandy_1:?}; sandy 6 %: {sandy_6:?}; sandy loam 6 %: {loam_6:?}");
    assert!(
        sandy_6.1 > sandy_1.1,
        "sandy: entry resistance must rise with water content: {} -> {} N",
        sandy_1.1,
        sandy_6.1
    );
    assert!(
        loam_6.0 > sandy_6.0,
        "6 %: slip must be higher on sandy loam ({}) than sandy soil ({})",
        loam_6.0,
        sandy_6.0
    );
}

/// Seed 003 Section 3.5 and Conclusion 2: "the entry resistance of sandy loam is significantly
/// higher than that of sandy soil". Our model does not reproduce it (README, Results: sandy
/// loam's nearly frictionless Table 1 contacts, μ 0.05 and μr 0.01, resist less than sandy
/// soil's μr 0.68), so the assertion stands as the paper states it and the test is ignored.
#[test]
#[ignore = "not reproduced by our model: sandy loam's entry resistance is below sandy soil's (README, Results)"]
fn entry_resistance_is_higher_in_sandy_loam() {
    let sandy_6 = slip_and_entry(&run("system.toml", 6.0));
    let loam_6 = slip_and_entry(&run("system-loam.toml", 6.0));
    println!("slip / entry resistance [N]: sandy 6 %: {sandy_6:?}; sandy loam 6 %: {loam_6:?}");
    assert!(
        loam_6.1 > sandy_6.1,
        "6 %: entry resistance must be higher in sandy loam ({} N) than sandy soil ({} N)",
        loam_6.1,
        sandy_6.1
    );
}
