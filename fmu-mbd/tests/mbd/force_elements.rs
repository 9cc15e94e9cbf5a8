//! Force elements against analytic results: a torsion spring on a revolute oscillates at
//! √(k/J) about its free angle and conserves energy, its preload shifts the equilibrium by
//! T0/k, its damping decays the swing as exp(−c t/2J); a bushing deflects by m g/k_z under its
//! body's weight and turns by T/k_r under a torque; a spring with a force–deflection table
//! settles where the table's force equals the weight (linear and cubic tables; beyond the table
//! it continues along the end tangent).

use fmu_mbd::{Model, System};

fn flywheel(spring: &str) -> String {
    format!(
        r#"
gravity = [0.0, 0.0, -9.81]
[[body]]
name = "wheel"
mass = 3.0
inertia = [0.03, 0.03, 0.05]
[[joint]]
name = "hinge"
type = "revolute"
i = "ground"
j = "wheel"
[[torsion_spring]]
name = "coil"
joint = "hinge"
{spring}
"#
    )
}

#[test]
fn torsion_spring_frequency_energy_preload_and_damping() {
    let (k, j): (f64, f64) = (2.0, 0.05);
    let w = (k / j).sqrt();
    let mut model = Model::from_toml_str(&flywheel("stiffness = 2.0\nfree_angle = 0.3")).unwrap();
    model.solver.dt_max = 1e-4;
    let mut sys = System::new(model).unwrap();
    let e0 = sys.energy();
    let (mut worst, mut worst_e) = (0.0f64, 0.0f64);
    for _ in 0..200 {
        sys.advance(0.01).unwrap();
        let th = sys.joint_coordinate(0);
        worst = worst.max((th - 0.3 * (1.0 - (w * sys.time()).cos())).abs());
        worst_e = worst_e.max((sys.energy() - e0).abs());
    }
    eprintln!("torsion spring k {k} N m/rad on J {j} kg m2: |θ − θ0 (1 − cos ωt)| ≤ {worst:.1e} rad over 2 s, |ΔE| ≤ {worst_e:.1e} J of {:.4} J, torque output {:.4} N m", 0.5 * k * 0.09, sys.torsion_torque(0));
    assert!(worst < 1e-4);
    assert!(worst_e < 1e-6);
    assert!((sys.torsion_torque(0) + k * (sys.joint_coordinate(0) - 0.3)).abs() < 1e-12);

    // Preload T0 and damping: settles at θ0 + T0/k; the swing decays at c/(2J).
    let mut sys = System::new(
        Model::from_toml_str(&flywheel("stiffness = 2.0\ndamping = 0.02\nfree_angle = 0.0\npreload = 0.5")).unwrap(),
    )
    .unwrap();
    let mut peaks = Vec::new();
    let mut prev = (0.0, 0.0);
    for _ in 0..4000 {
        sys.advance(1e-3).unwrap();
        let th = sys.joint_coordinate(0);
        if prev.1 > prev.0 && prev.1 > th {
            peaks.push((sys.time(), prev.1 - 0.25));
        }
        prev = (prev.1, th);
    }
    let rate = (peaks[0].1 / peaks[2].1).ln() / (peaks[2].0 - peaks[0].0);
    eprintln!(
        "torsion spring with preload 0.5 N m and c 0.02: swing decay rate {rate:.5} 1/s (c/2J = 0.2), centre 0.25 rad"
    );
    assert!((rate - 0.2).abs() < 2e-3, "{rate}");
    let mut sys =
        System::new(Model::from_toml_str(&flywheel("stiffness = 2.0\ndamping = 0.6\npreload = 0.5")).unwrap()).unwrap();
    sys.advance(5.0).unwrap();
    assert!((sys.joint_coordinate(0) - 0.25).abs() < 1e-6, "{}", sys.joint_coordinate(0));
}

#[test]
fn bushing_deflects_by_weight_over_stiffness() {
    let text = r#"
gravity = [0.0, 0.0, -9.81]
[[body]]
name = "block"
mass = 4.0
inertia = [0.02, 0.03, 0.04]
[[bushing]]
name = "mount"
i = "ground"
j = "block"
stiffness = [1e4, 2e4, 4e4]
damping = [200.0, 300.0, 400.0]
torsional_stiffness = [50.0, 60.0, 80.0]
torsional_damping = [1.0, 1.0, 1.0]
[[force]]
name = "twist"
at = "block"
force = [20.0, 0.0, 0.0]
torque = [0.0, 0.0, 1.6]
"#;
    let mut sys = System::new(Model::from_toml_str(text).unwrap()).unwrap();
    assert_eq!(sys.dof().dof, 6);
    sys.advance(3.0).unwrap();
    let (p, q) = sys.body_pose(0);
    let yaw = 2.0 * q[3].atan2(q[0]);
    eprintln!(
        "bushing: x {:.6e} m (F/kx = 2e-3), z {:.6e} m (−m g/kz = {:.6e}), yaw {yaw:.6e} rad (T/k_rz = 2e-2)",
        p[0],
        p[2],
        -4.0 * 9.81 / 4e4
    );
    assert!((p[0] - 20.0 / 1e4).abs() < 1e-8);
    assert!((p[2] + 4.0 * 9.81 / 4e4).abs() < 1e-9);
    assert!((yaw - 1.6 / 80.0).abs() < 1e-8);
    let (f, t) = sys.bushing_load(0);
    assert!((f[2] - 4.0 * 9.81).abs() < 1e-6 && (t[2] + 1.6).abs() < 1e-6, "{f:?} {t:?}");
}

/// A 10 kg mass hanging on a spring from a ground point 1 m above it, free length 0.8 m.
fn hanging(spring: &str) -> String {
    format!(
        r#"
gravity = [0.0, 0.0, -9.81]
[[body]]
name = "mass"
mass = 10.0
inertia = [0.01, 0.01, 0.01]
[[marker]]
name = "hook"
body = "ground"
position = [0.0, 0.0, 1.0]
[[joint]]
name = "guide"
type = "prismatic"
i = "ground"
j = "mass"
[[spring_damper]]
name = "s"
i = "ground.hook"
j = "mass"
free_length = 0.8
damping = 300.0
{spring}
"#
    )
}

#[test]
fn tabulated_spring_settles_where_its_force_equals_the_weight() {
    let w = 98.1;
    // Linear, hardening 1000 N/m to 0.05 m, then 4000 N/m up to the last point (0.06 m, 90 N):
    // the weight is carried beyond the table, on its extension at 4000 N/m, at
    // 0.06 + 8.1/4000 = 0.06203 m. Second table: 1000 then 3000 N/m, carried inside it at
    // 0.05 + 48.1/3000 = 0.06603 m.
    for (table, interp, expect) in [
        ("[[-0.1, -100.0], [0.0, 0.0], [0.05, 50.0], [0.06, 90.0]]", "linear", 0.06 + (w - 90.0) / 4000.0),
        ("[[0.0, 0.0], [0.05, 50.0], [0.1, 200.0]]", "linear", 0.05 + (w - 50.0) / 3000.0),
    ] {
        let mut sys = System::new(
            Model::from_toml_str(&hanging(&format!("force_table = {table}\ninterpolation = \"{interp}\""))).unwrap(),
        )
        .unwrap();
        sys.advance(4.0).unwrap();
        let x = sys.spring_length(0) - 0.8;
        eprintln!(
            "table spring ({interp}, {table}): deflection {x:.6} m (expected {expect:.6}), force {:.4} N",
            sys.spring_force(0)
        );
        assert!((x - expect).abs() < 1e-7, "{x} vs {expect}");
        assert!((sys.spring_force(0) - w).abs() < 1e-4);
    }
    // Cubic: a natural spline through F = 2e4 x² at 0, 0.02, …, 0.1 m; the weight is carried
    // where the spline gives 98.1 N (near √(98.1/2e4) = 0.0700 m).
    let pts: Vec<String> =
        (0..=5).map(|k| format!("[{}, {}]", 0.02 * k as f64, 2e4 * (0.02 * k as f64).powi(2))).collect();
    let text = hanging(&format!("force_table = [{}]\ninterpolation = \"cubic\"", pts.join(", ")));
    let model = Model::from_toml_str(&text).unwrap();
    let table = model.springs[0].table.clone().unwrap();
    let mut sys = System::new(model).unwrap();
    sys.advance(4.0).unwrap();
    let x = sys.spring_length(0) - 0.8;
    eprintln!(
        "cubic table spring: deflection {x:.6} m, table force there {:.5} N (weight 98.1 N), x² law {:.6} m",
        table.eval(x).0,
        (w / 2e4f64).sqrt()
    );
    assert!((table.eval(x).0 - w).abs() < 1e-4);
    assert!((x - (w / 2e4f64).sqrt()).abs() < 1e-3);
    // Undamped, the tabulated spring conserves energy (its potential is the table's integral).
    let mut model = Model::from_toml_str(&text.replace("damping = 300.0", "damping = 0.0")).unwrap();
    model.solver.dt_max = 1e-4;
    let mut sys = System::new(model).unwrap();
    let e0 = sys.energy();
    let mut worst: f64 = 0.0;
    for _ in 0..100 {
        sys.advance(0.01).unwrap();
        worst = worst.max((sys.energy() - e0).abs());
    }
    eprintln!("cubic table spring, undamped over 1 s: |ΔE| ≤ {worst:.2e} J");
    assert!(worst < 1e-4);
}
