//! Couplers: a gear pair keeps θ_out = r θ_in over many turns and its torques in the ratio
//! T_in/T_out = −r; the efficiency scales the driven side's torque (forward and backward power
//! flow); rack and pinion and a chain drive follow their ratios; the seed 004 gear train
//! (D 180/180/220 mm, lever 130 mm) transfers a paddle torque to the planting arm exactly as
//! Eqs. (1)–(4) give, compared with the paper's Table 2 and the 160 N gripper threshold; a
//! non-circular gear follows its tabulated law with the reaction torques in the ratio of the
//! law's derivative.

use fmu_mbd::{Model, System};

const TAU: f64 = std::f64::consts::TAU;

/// Two gears on revolutes (axes z) to ground, the input driven at `speed` [rad/s], a constant
/// torque `load` [N m] about z on the output gear, and the coupler given by `coupler` (TOML).
fn pair(speed: f64, load: f64, coupler: &str) -> String {
    format!(
        r#"
gravity = [0.0, 0.0, -9.81]
[[body]]
name = "g1"
mass = 1.0
inertia = [0.01, 0.01, 0.02]
[[body]]
name = "g2"
mass = 2.0
inertia = [0.02, 0.02, 0.04]
position = [0.15, 0.0, 0.0]
[[marker]]
name = "p1"
body = "ground"
[[marker]]
name = "p2"
body = "ground"
position = [0.15, 0.0, 0.0]
[[joint]]
name = "in"
type = "revolute"
i = "ground.p1"
j = "g1"
driver = {{ speed = {speed} }}
[[joint]]
name = "out"
type = "revolute"
i = "ground.p2"
j = "g2"
[[force]]
name = "load"
at = "g2"
torque = [0.0, 0.0, {load}]
[[coupler]]
name = "mesh"
{coupler}
"#
    )
}

#[test]
fn gear_pair_keeps_its_ratio_and_torque_ratio() {
    let text = pair(2.0, 3.0, "type = \"gear\"\ninput = \"in\"\noutput = \"out\"\npitch_diameters = [0.1, 0.2]\n");
    let mut sys = System::new(Model::from_toml_str(&text).unwrap()).unwrap();
    assert_eq!(sys.dof().dof, 0, "{}", sys.dof());
    let c = sys.coupler_index("mesh").unwrap();
    assert_eq!(sys.coupler_ratio(c), -0.5);
    for _ in 0..4 {
        sys.advance(1.0).unwrap();
        let (a, b) = (sys.joint_coordinate(0), sys.joint_coordinate(1));
        assert!((b + 0.5 * a).abs() < 1e-9, "θ_out {b} vs −θ_in/2 {}", -0.5 * a);
        // Output at constant speed: the coupler holds the load; the input driver supplies r T_L.
        let (t_in, t_out) = sys.coupler_efforts(c);
        assert!((t_out + 3.0).abs() < 1e-6, "T_out {t_out}");
        assert!((t_in / t_out + sys.coupler_ratio(c)).abs() < 1e-12, "T_in {t_in}");
        assert!((sys.driver_effort(0).unwrap() - 1.5).abs() < 1e-6, "driver {}", sys.driver_effort(0).unwrap());
    }
    assert!((sys.joint_coordinate(0) - 8.0).abs() < 1e-9);
    eprintln!(
        "gear pair: θ_in {:.6} rad, θ_out {:.6} rad, driver torque {:.9} N m (r T_L = 1.5)",
        sys.joint_coordinate(0),
        sys.joint_coordinate(1),
        sys.driver_effort(0).unwrap()
    );
}

#[test]
fn efficiency_scales_the_driven_side() {
    for (load, expect) in [(3.0, 1.5 / 0.9), (-3.0, -1.5 * 0.9)] {
        // load > 0 opposes the output's motion (θ_out decreases): the input drives, power flows
        // forward; load < 0 drives the output and the input brakes: power flows backward.
        let text = pair(
            2.0,
            load,
            "type = \"gear\"\ninput = \"in\"\noutput = \"out\"\npitch_diameters = [0.1, 0.2]\nefficiency = 0.9\n",
        );
        let mut sys = System::new(Model::from_toml_str(&text).unwrap()).unwrap();
        sys.advance(0.5).unwrap();
        let effort = sys.driver_effort(0).unwrap();
        let p_in = effort * 2.0;
        let p_out = -load;
        eprintln!("gear η = 0.9, load {load:+}: driver torque {effort:.9} N m (expected {expect:.9}); power in {p_in:.6} W, to the load {:.6} W", -p_out);
        assert!((effort - expect).abs() < 1e-6, "{effort} vs {expect}");
    }
}

#[test]
fn rack_and_pinion_and_chain_follow_their_ratios() {
    let text = r#"
gravity = [0.0, 0.0, 0.0]
[[body]]
name = "pinion"
mass = 1.0
inertia = [0.01, 0.01, 0.01]
[[body]]
name = "rack"
mass = 4.0
inertia = [0.1, 0.1, 0.1]
position = [0.0, -0.05, 0.0]
  [[body.marker]]
  name = "x"
  z_axis = [1.0, 0.0, 0.0]
[[body]]
name = "sprocket"
mass = 1.0
inertia = [0.01, 0.01, 0.01]
position = [0.5, 0.0, 0.0]
[[marker]]
name = "x"
body = "ground"
position = [0.0, -0.05, 0.0]
z_axis = [1.0, 0.0, 0.0]
[[marker]]
name = "s"
body = "ground"
position = [0.5, 0.0, 0.0]
[[joint]]
name = "turn"
type = "revolute"
i = "ground"
j = "pinion"
driver = { type = "constant", of = "velocity", value = 3.0 }
[[joint]]
name = "slide"
type = "prismatic"
i = "ground.x"
j = "rack.x"
[[joint]]
name = "spin"
type = "revolute"
i = "ground.s"
j = "sprocket"
[[force]]
name = "push"
at = "rack"
force = [-20.0, 0.0, 0.0]
[[coupler]]
name = "teeth"
type = "rack_pinion"
input = "turn"
output = "slide"
pitch_radius = 0.05
[[coupler]]
name = "chain"
type = "chain"
input = "turn"
output = "spin"
sprocket_diameters = [0.08, 0.2]
"#;
    let mut sys = System::new(Model::from_toml_str(text).unwrap()).unwrap();
    assert_eq!(sys.dof().dof, 0);
    sys.advance(2.0).unwrap();
    let (th, s, phi) = (sys.joint_coordinate(0), sys.joint_coordinate(1), sys.joint_coordinate(2));
    assert!((th - 6.0).abs() < 1e-9);
    assert!((s - 0.05 * 6.0).abs() < 1e-9, "rack at {s}");
    assert!((phi - 0.4 * 6.0).abs() < 1e-9, "sprocket at {phi}");
    // The rack at constant speed: the coupler force balances the push; the pinion needs r F.
    let (_, f_rack) = sys.coupler_efforts(sys.coupler_index("teeth").unwrap());
    assert!((f_rack - 20.0).abs() < 1e-6, "{f_rack}");
    assert!((sys.driver_effort(0).unwrap() - 0.05 * 20.0).abs() < 1e-6);
}

/// The seed 004 transmission: covering-device gear D1 = 180 mm, intermediary D2 = 180 mm,
/// planting gear D3 = 220 mm meshing in a row; the planting arm is the 130 mm lever on gear 3,
/// held at its tip by the gripper mechanism (an inplane joint whose normal is the tip's
/// direction of travel, so its reaction is the force F_a the arm transmits). The paddle force F_r
/// acts at l_p from gear 1: M1 = F_r l_p (l_p is not in the paper; 86.64 mm is back-solved in
/// CHECKS.md C4-1 from Table 2).
fn gear_train(m1: f64) -> String {
    let (d1, d2, d3, la) = (0.18, 0.18, 0.22, 0.13);
    let (x2, x3) = (0.5 * (d1 + d2), 0.5 * (d1 + d2) + 0.5 * (d2 + d3));
    format!(
        r#"
gravity = [0.0, 0.0, -9.81]
[[body]]
name = "wheel1"
mass = 1.5
inertia = [0.003, 0.003, 0.006]
[[body]]
name = "wheel2"
mass = 1.5
inertia = [0.003, 0.003, 0.006]
position = [{x2}, 0.0, 0.0]
[[body]]
name = "wheel3"
mass = 2.2
inertia = [0.0067, 0.0067, 0.0133]
position = [{x3}, 0.0, 0.0]
  [[body.marker]]
  name = "arm_tip"
  position = [0.0, {la}, 0.0]
[[marker]]
name = "a1"
body = "ground"
[[marker]]
name = "a2"
body = "ground"
position = [{x2}, 0.0, 0.0]
[[marker]]
name = "a3"
body = "ground"
position = [{x3}, 0.0, 0.0]
[[marker]]
name = "gripper"
body = "ground"
position = [{x3}, {la}, 0.0]
z_axis = [1.0, 0.0, 0.0]
[[joint]]
name = "shaft1"
type = "revolute"
i = "ground.a1"
j = "wheel1"
[[joint]]
name = "shaft2"
type = "revolute"
i = "ground.a2"
j = "wheel2"
[[joint]]
name = "shaft3"
type = "revolute"
i = "ground.a3"
j = "wheel3"
[[joint]]
name = "gripper"
type = "inplane"
i = "ground.gripper"
j = "wheel3.arm_tip"
[[coupler]]
name = "mesh12"
type = "gear"
input = "shaft1"
output = "shaft2"
pitch_diameters = [{d1}, {d2}]
[[coupler]]
name = "mesh23"
type = "gear"
input = "shaft2"
output = "shaft3"
pitch_diameters = [{d2}, {d3}]
[[force]]
name = "paddle"
at = "wheel1"
torque = [0.0, 0.0, {m1}]
"#
    )
}

#[test]
fn seed004_gear_train_transfers_the_paddle_force_to_the_planting_arm() {
    let (d1, d2, d3, la, lp) = (0.18, 0.18, 0.22, 0.13, 0.08664);
    let text = std::fs::read_to_string(crate::seed_file("004_T2_paddle_and_transferred_forces_sim.csv")).unwrap();
    let mut consistent = 0;
    let mut fa_min = f64::INFINITY;
    for line in text.lines().skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        let (fr, fa_paper): (f64, f64) = (f[3].parse().unwrap(), f[4].parse().unwrap());
        let m1 = fr * lp;
        let mut sys = System::new(Model::from_toml_str(&gear_train(m1)).unwrap()).unwrap();
        assert_eq!(sys.dof().dof, 0, "{}", sys.dof());
        sys.advance(0.05).unwrap();
        let (f_grip, _) = sys.joint_reaction(sys.joint_index("gripper").unwrap());
        let fa = f_grip[0].abs();
        let m2 = sys.coupler_efforts(sys.coupler_index("mesh12").unwrap()).1.abs();
        let m3 = sys.coupler_efforts(sys.coupler_index("mesh23").unwrap()).1.abs();
        let formula = m1 * (d2 / d1) * (d3 / d2) / la;
        assert!((m2 - m1 * d2 / d1).abs() < 1e-9 * m1, "M2 {m2}");
        assert!((m3 - m1 * d3 / d1).abs() < 1e-9 * m1, "M3 {m3}");
        assert!((fa - formula).abs() < 1e-9 * formula, "F_a {fa} vs Eqs. (1)-(4) {formula}");
        let closes = fa >= 160.0;
        eprintln!(
            "seed 004 {:10} {} km/h {:>2} %: F_r {fr:5.1} N -> M1 {m1:6.3} M2 {m2:6.3} M3 {m3:6.3} N m, F_a {fa:7.2} N (Table 2: {fa_paper:5.1} N, diff {:+6.2}); gripper (160 N) {}",
            f[0],
            f[1],
            f[2],
            fa - fa_paper,
            if closes { "closes" } else { "SLIPS" }
        );
        if (fa - fa_paper).abs() < 1.0 {
            consistent += 1;
        } else {
            assert!((fa - fa_paper).abs() > 2.0, "row neither reproduces nor is flagged");
        }
        assert!(closes);
        fa_min = fa_min.min(fa);
    }
    eprintln!("seed 004: {consistent} of 12 rows within 1 N of Table 2 with l_p = {lp} m; smallest F_a {fa_min:.1} N, margin {:.1} N over the 160 N gripper threshold; paddle force needed to close: {:.1} N", fa_min - 160.0, 160.0 * la * d1 / (d3 * lp));
    assert_eq!(consistent, 8, "CHECKS.md C4-1: 8 rows reproduce, 4 do not");
}

#[test]
fn noncircular_gear_follows_its_law_and_the_torque_ratio_is_its_derivative() {
    // Output angle y = x + 0.3 sin x over one input turn (24 points), so f' = 1 + 0.3 cos x.
    let n = 24;
    let pts: Vec<String> = (0..=n)
        .map(|k| {
            let x = TAU * k as f64 / n as f64;
            format!("[{x:.17e}, {:.17e}]", x + 0.3 * x.sin())
        })
        .collect();
    let load = 2.0;
    let text = pair(
        TAU,
        load,
        &format!("type = \"noncircular\"\ninput = \"in\"\noutput = \"out\"\ntable = [{}]\n", pts.join(", ")),
    );
    let mut model = Model::from_toml_str(&text).unwrap();
    model.solver.dt_max = 5e-4;
    let mut sys = System::new(model).unwrap();
    let c = sys.coupler_index("mesh").unwrap();
    let (out0, j2) = (sys.joint_coordinate(1), 0.04);
    let mut worst_law: f64 = 0.0;
    let mut worst_exact: f64 = 0.0;
    let mut worst_ratio: f64 = 0.0;
    let mut worst_effort: f64 = 0.0;
    for k in 1..=300 {
        sys.advance(0.01).unwrap();
        let (x, y) = (sys.joint_coordinate(0), sys.joint_coordinate(1) - out0);
        let law = sys.model().couplers[c].law.eval(x).0;
        worst_law = worst_law.max((y - law).abs());
        worst_exact = worst_exact.max((y - (x + 0.3 * x.sin())).abs());
        let fd = sys.coupler_ratio(c);
        let (t_in, t_out) = sys.coupler_efforts(c);
        worst_ratio = worst_ratio.max((t_in + fd * t_out).abs());
        // The output gear: J2 θ̈2 = T_load + T_out; the driver supplies −T_in.
        let acc2 = sys.body_acceleration(1).1[2];
        let expect = fd * (load - j2 * acc2);
        worst_effort = worst_effort.max((sys.driver_effort(0).unwrap() + t_in).abs().max((t_in - expect).abs()));
        if k % 100 == 0 {
            // After every full input turn the output has advanced exactly one turn.
            assert!((y - TAU * (k / 100) as f64).abs() < 1e-8, "after {} turns: {y}", k / 100);
        }
    }
    eprintln!("noncircular gear over 3 turns: |θ_out − f(θ_in)| ≤ {worst_law:.1e} rad, vs the exact law {worst_exact:.1e} rad (24-point spline), |T_in + f' T_out| ≤ {worst_ratio:.1e} N m, driver torque vs f'(T_L − J2 θ̈2) {worst_effort:.1e} N m");
    assert!(worst_law < 1e-9);
    assert!(worst_exact < 2e-4);
    assert!(worst_ratio < 1e-9);
    assert!(worst_effort < 1e-5);
}
