//! Adams' velocity-form GEAR beside the displacement-form gear: the common-velocity marker at the
//! pitch point of gears of pitch diameters 0.1 and 0.2 m (centres 0.15 m apart) gives the ratio
//! −r_in/r_out = −0.5 from its position alone; driven at constant speed against a load torque it
//! holds the velocity ratio to the Newton tolerance and the torques in the ratio; free, with a
//! torsion spring on the input, the pair oscillates at ω = √(k / (J1 + r² J2)) (analytic) exactly
//! as the displacement form does, and the angle relation θ_out = r θ_in, which the velocity form
//! does not impose, does not drift over 2·10⁴ steps.

use fmu_mbd::{Model, System};

/// Two gears on revolutes about world z (input at the origin, output at x = 0.15 m) with the
/// coupler `coupler` and the extra entries `extra` (TOML).
fn pair(input_omega: f64, coupler: &str, extra: &str) -> String {
    format!(
        r#"
gravity = [0.0, 0.0, -9.81]
[[body]]
name = "g1"
mass = 1.0
inertia = [0.01, 0.01, 0.02]
omega = [0.0, 0.0, {input_omega}]
[[body]]
name = "g2"
mass = 2.0
inertia = [0.02, 0.02, 0.04]
position = [0.15, 0.0, 0.0]
omega = [0.0, 0.0, {out}]
[[marker]]
name = "p1"
body = "ground"
[[marker]]
name = "p2"
body = "ground"
position = [0.15, 0.0, 0.0]
[[marker]]
name = "pitch"
body = "ground"
position = [0.05, 0.0, 0.0]
z_axis = [0.0, 1.0, 0.0]
[[joint]]
name = "in"
type = "revolute"
i = "ground.p1"
j = "g1"
{extra}
[[joint]]
name = "out"
type = "revolute"
i = "ground.p2"
j = "g2"
[[coupler]]
name = "mesh"
input = "in"
output = "out"
{coupler}
"#,
        out = -0.5 * input_omega
    )
}

const POSITION: &str = "type = \"gear\"\npitch_diameters = [0.1, 0.2]\n";
const VELOCITY: &str = "type = \"gear\"\nform = \"velocity\"\ncv = \"ground.pitch\"\n";

#[test]
fn velocity_gear_takes_its_ratio_from_the_cv_marker_and_holds_the_torques() {
    let extra = "driver = { speed = 2.0 }\n[[force]]\nname = \"load\"\nat = \"g2\"\ntorque = [0.0, 0.0, 3.0]";
    let mut sys = System::new(Model::from_toml_str(&pair(2.0, VELOCITY, extra)).unwrap()).unwrap();
    assert_eq!(sys.dof().dof, 0, "{}", sys.dof());
    let c = sys.coupler_index("mesh").unwrap();
    assert!((sys.coupler_ratio(c) + 0.5).abs() < 1e-15, "ratio {}", sys.coupler_ratio(c));
    for _ in 0..400 {
        sys.advance(1e-2).unwrap();
        let (w1, w2) = (sys.body_velocity(0).1[2], sys.body_velocity(1).1[2]);
        assert!((w2 + 0.5 * w1).abs() < 1e-10, "ω_out {w2} vs −ω_in/2 {}", -0.5 * w1);
    }
    // Output at constant speed: the mesh holds the load; the input driver supplies r T_L.
    let (t_in, t_out) = sys.coupler_efforts(c);
    assert!((t_out + 3.0).abs() < 1e-6, "T_out {t_out}");
    assert!((t_in / t_out - 0.5).abs() < 1e-9, "T_in {t_in}");
    assert!((sys.driver_effort(0).unwrap() - 1.5).abs() < 1e-6, "driver {}", sys.driver_effort(0).unwrap());
    let (a, b) = (sys.joint_coordinate(0), sys.joint_coordinate(1));
    assert!((a - 8.0).abs() < 1e-9 && (b + 0.5 * a).abs() < 1e-9, "θ_in {a}, θ_out {b}");
}

#[test]
fn velocity_gear_oscillates_like_the_position_gear_without_drift() {
    let (k, j1, j2, r): (f64, f64, f64, f64) = (2.0, 0.02, 0.04, 0.5);
    let omega = (k / (j1 + r * r * j2)).sqrt();
    let extra = format!("[[torsion_spring]]\nname = \"spring\"\njoint = \"in\"\nstiffness = {k}\nfree_angle = 0.0");
    let mut pos = System::new(Model::from_toml_str(&pair(1.0, POSITION, &extra)).unwrap()).unwrap();
    let mut vel = System::new(Model::from_toml_str(&pair(1.0, VELOCITY, &extra)).unwrap()).unwrap();
    assert_eq!(vel.dof().dof, pos.dof().dof);
    let (mut dmax, mut drift, mut rate, mut analytic): (f64, f64, f64, f64) = (0.0, 0.0, 0.0, 0.0);
    let mut drift_first_half: f64 = 0.0;
    let n = 20_000;
    for step in 1..=n {
        pos.advance(1e-3).unwrap();
        vel.advance(1e-3).unwrap();
        let (a, b) = (vel.joint_coordinate(0), vel.joint_coordinate(1));
        dmax = dmax.max((a - pos.joint_coordinate(0)).abs()).max((b - pos.joint_coordinate(1)).abs());
        drift = drift.max((b + r * a).abs());
        if step == n / 2 {
            drift_first_half = drift;
        }
        rate = rate.max((vel.body_velocity(1).1[2] + r * vel.body_velocity(0).1[2]).abs());
        analytic = analytic.max((a - (omega * vel.time()).sin() / omega).abs());
    }
    eprintln!(
        "velocity gear, 2e4 steps of 1 ms: |θ_vel − θ_pos| <= {dmax:.2e} rad, |θ_out + r θ_in| <= {drift:.2e} rad (first half {drift_first_half:.2e}), |ω_out + r ω_in| <= {rate:.2e} rad/s, |θ_in − sin(ωt)/ω| <= {analytic:.2e} rad (ω = {omega:.4} rad/s)"
    );
    assert!(rate < 1e-10, "velocity ratio off by {rate}");
    assert!(drift < 1e-12, "angle relation drifted by {drift}");
    assert!(dmax < 1e-10, "velocity and position forms differ by {dmax} rad");
    // Amplitude 1/ω = 0.12 rad; the generalized-α phase error at ωh = 0.008 over 160 rad.
    assert!(analytic < 3e-4, "θ_in off the analytic oscillation by {analytic} rad");
}

#[test]
fn velocity_gear_errors_name_the_field() {
    for (coupler, field, words) in [
        ("type = \"gear\"\nform = \"velocity\"\n", "cv", "missing"),
        (
            "type = \"gear\"\nform = \"velocity\"\ncv = \"ground.pitch\"\npitch_diameters = [0.1, 0.2]\n",
            "pitch_diameters",
            "cv marker",
        ),
        ("type = \"gear\"\nform = \"velocity\"\ncv = \"ground.p1\"\n", "cv", "no velocity"),
        ("type = \"gear\"\nform = \"velocity\"\ncv = \"g1\"\n", "cv", "carrier"),
        ("type = \"chain\"\nform = \"velocity\"\ncv = \"ground.pitch\"\n", "form", "gear and rack_pinion"),
        ("type = \"gear\"\nform = \"speed\"\ncv = \"ground.pitch\"\n", "form", "position or velocity"),
        ("type = \"gear\"\npitch_diameters = [0.1, 0.2]\ncv = \"ground.pitch\"\n", "cv", "velocity form"),
    ] {
        let e = Model::from_toml_str(&pair(0.0, coupler, "")).unwrap_err().to_string();
        assert!(e.contains("coupler 'mesh'") && e.contains(field) && e.contains(words), "{coupler}: {e}");
    }
}

/// Losses: with an efficiency of 0.9 on the driven side the velocity form needs the same input
/// torque as the displacement form, r T_L / η, in forward power flow.
#[test]
fn velocity_gear_efficiency_matches_the_position_form() {
    let extra = "driver = { speed = 2.0 }\n[[force]]\nname = \"load\"\nat = \"g2\"\ntorque = [0.0, 0.0, 3.0]";
    let mut efforts = Vec::new();
    for form in [POSITION, VELOCITY] {
        let text = pair(2.0, &format!("{form}efficiency = 0.9\n"), extra);
        let mut sys = System::new(Model::from_toml_str(&text).unwrap()).unwrap();
        sys.advance(2.0).unwrap();
        efforts.push(sys.driver_effort(0).unwrap());
    }
    eprintln!("lossy gear: driver torque {:.9} (position form) {:.9} (velocity form) N m", efforts[0], efforts[1]);
    assert!((efforts[0] - 1.5 / 0.9).abs() < 1e-6, "position form {}", efforts[0]);
    assert!((efforts[1] - efforts[0]).abs() < 1e-9, "velocity form {} vs {}", efforts[1], efforts[0]);
}
