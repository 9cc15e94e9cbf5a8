//! A mass on a vertical prismatic joint to ground with a spring-damper to ground: the static
//! equilibrium z = L0 − (m g + F0)/k, and the free vibration's natural frequency √(k/m) and
//! damping ratio c / (2 √(k m)) against the analytic solution.

use fmu_mbd::{Model, System};

const M: f64 = 2.0;
const K: f64 = 800.0;
const L0: f64 = 0.5;
const F0: f64 = 3.0;
const G: f64 = 9.81;

fn model(z0: f64, damping: f64) -> Model {
    let text = format!(
        r#"
gravity = [0.0, 0.0, -{G}]
[solver]
dt_max = 1e-3
[[body]]
name = "mass"
mass = {M}
inertia = [0.01, 0.01, 0.01]
position = [0.0, 0.0, {z0}]
[[joint]]
name = "slider"
type = "prismatic"
i = "ground"
j = "mass"
[[spring_damper]]
name = "spring"
i = "ground"
j = "mass"
stiffness = {K}
damping = {damping}
free_length = {L0}
preload = {F0}
"#
    );
    Model::from_toml_str(&text).unwrap()
}

fn z_eq() -> f64 {
    L0 - (M * G + F0) / K
}

#[test]
fn static_equilibrium_matches_analytic() {
    let mut sys = System::new(model(z_eq(), 10.0)).unwrap();
    sys.advance(1.0).unwrap();
    let (p, _) = sys.body_pose(0);
    eprintln!("equilibrium z {:.12} analytic {:.12}", p[2], z_eq());
    assert!((p[2] - z_eq()).abs() < 1e-10);
    assert!((sys.joint_coordinate(0) - z_eq()).abs() < 1e-10);
    assert!((sys.spring_length(0) - z_eq()).abs() < 1e-10);
    assert!((sys.spring_force(0) + M * G).abs() < 1e-7, "spring force {}", sys.spring_force(0));
    // The prismatic joint carries no axial load and, here, no side load.
    let (f, t) = sys.joint_reaction(0);
    assert!(f.iter().chain(t.iter()).all(|x| x.abs() < 1e-7), "{f:?} {t:?}");

    // From a displaced start, critical damping settles at the same point.
    let mut sys = System::new(model(z_eq() + 0.05, 2.0 * (K * M).sqrt())).unwrap();
    sys.advance(3.0).unwrap();
    assert!((sys.body_pose(0).0[2] - z_eq()).abs() < 1e-8);
}

/// Peaks of x(t) by parabolic interpolation: (time, value).
fn peaks(t: &[f64], x: &[f64]) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    for k in 1..x.len() - 1 {
        if x[k] > x[k - 1] && x[k] >= x[k + 1] {
            let (a, b, c) = (x[k - 1], x[k], x[k + 1]);
            let d = 0.5 * (a - c) / (a - 2.0 * b + c);
            let h = t[k + 1] - t[k];
            out.push((t[k] + d * h, b - 0.25 * (a - c) * d));
        }
    }
    out
}

fn vibrate(zeta: f64) -> (f64, f64) {
    let c = 2.0 * zeta * (K * M).sqrt();
    let mut sys = System::new(model(z_eq() + 0.01, c)).unwrap();
    let (mut t, mut x) = (vec![0.0], vec![0.01]);
    for _ in 0..3000 {
        sys.advance(1e-3).unwrap();
        t.push(sys.time());
        x.push(sys.body_pose(0).0[2] - z_eq());
    }
    let p = peaks(&t, &x);
    let n = p.len() - 1;
    let td = (p[n].0 - p[0].0) / n as f64;
    let delta = (p[0].1 / p[n].1).ln() / n as f64;
    let zeta_m = delta / (4.0 * std::f64::consts::PI.powi(2) + delta * delta).sqrt();
    let wn = 2.0 * std::f64::consts::PI / td / (1.0 - zeta_m * zeta_m).sqrt();
    (wn, zeta_m)
}

#[test]
fn free_vibration_frequency_and_damping_ratio() {
    let wn_exact = (K / M).sqrt();
    let (wn, z) = vibrate(0.05);
    eprintln!("damped: ωn {wn:.6} rad/s (exact {wn_exact}), ζ {z:.6} (exact 0.05)");
    assert!((wn / wn_exact - 1.0).abs() < 2e-4, "ωn {wn}");
    assert!((z / 0.05 - 1.0).abs() < 5e-3, "ζ {z}");
    let (wn0, z0) = vibrate(0.0);
    eprintln!("undamped: ωn {wn0:.6} rad/s, numerical ζ {z0:.2e}");
    assert!((wn0 / wn_exact - 1.0).abs() < 2e-4, "ωn {wn0}");
    assert!(z0.abs() < 1e-5, "numerical damping {z0}");
}

/// A stiff spring-damper like A05's (k = 8e5 N/m, c = 4e4 N s/m on 5 kg: c/m = 8000 1/s,
/// ten times 1/dt) stays stable at dt = 1e-3 and loses energy monotonically.
#[test]
fn stiff_spring_damper_is_stable_at_large_steps() {
    let mut m = model(0.45, 4e4);
    m.bodies[0].mass = 5.0;
    m.springs[0].stiffness = 8e5;
    m.springs[0].preload = 0.0;
    let mut sys = System::new(m).unwrap();
    let z_static = L0 - 5.0 * G / 8e5;
    let mut e_prev = sys.energy();
    let mut rises: f64 = 0.0;
    for _ in 0..1500 {
        sys.advance(1e-3).unwrap();
        let e = sys.energy();
        rises = rises.max(e - e_prev);
        e_prev = e;
    }
    eprintln!(
        "stiff: z {:.9} (static {z_static:.9}), largest energy rise per step {rises:.2e} J",
        sys.body_pose(0).0[2]
    );
    assert!(rises <= 1e-9, "energy rose by {rises} J in a step");
    assert!((sys.body_pose(0).0[2] - z_static).abs() < 1e-9);
}
