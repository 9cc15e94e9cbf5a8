//! Drivers: a revolute driven at constant speed turns through several revolutions with a
//! continuous (unwrapped) coordinate; a speed change during the run keeps the coordinate
//! continuous.

use fmu_mbd::{Model, System};

const WHEEL: &str = r#"
gravity = [0.0, 0.0, -9.81]
[[body]]
name = "wheel"
mass = 5.0
inertia = [0.2, 0.2, 0.4]
position = [0.0, 0.0, 0.5]
  [[body.marker]]
  name = "hub"
  z_axis = [0.0, 1.0, 0.0]
[[marker]]
name = "axle"
body = "ground"
position = [0.0, 0.0, 0.5]
z_axis = [0.0, 1.0, 0.0]
[[joint]]
name = "spin"
type = "revolute"
i = "ground.axle"
j = "wheel.hub"
driver = { speed = 6.283185307179586 }
"#;

#[test]
fn revolute_driver_turns_with_unwrapped_angle() {
    let mut s = System::new(Model::from_toml_str(WHEEL).unwrap()).unwrap();
    assert_eq!(s.dof().dof, 0);
    s.advance(2.25).unwrap();
    let tau = std::f64::consts::TAU;
    assert!((s.joint_coordinate(0) - 2.25 * tau).abs() < 1e-9, "{}", s.joint_coordinate(0));
    let (_, w) = s.body_velocity(0);
    assert!((w[1] - tau).abs() < 1e-6, "{w:?}");
    // No torque is needed to keep a balanced wheel at constant speed.
    assert!(s.driver_effort(0).unwrap().abs() < 1e-6);
    s.set_param("spin.speed", -tau).unwrap();
    s.advance(0.25).unwrap();
    assert!((s.joint_coordinate(0) - 2.0 * tau).abs() < 1e-9, "{}", s.joint_coordinate(0));
}

/// A wheel on a revolute and a slider on a prismatic, each with a driver given as TOML.
fn driven(rev: &str, pri: &str) -> String {
    format!(
        r#"
gravity = [0.0, 0.0, -9.81]
[[body]]
name = "wheel"
mass = 5.0
inertia = [0.2, 0.2, 0.4]
[[body]]
name = "slider"
mass = 2.0
inertia = [0.1, 0.1, 0.1]
position = [1.0, 0.0, 0.0]
  [[body.marker]]
  name = "x"
  z_axis = [1.0, 0.0, 0.0]
[[marker]]
name = "x"
body = "ground"
position = [1.0, 0.0, 0.0]
z_axis = [1.0, 0.0, 0.0]
[[joint]]
name = "spin"
type = "revolute"
i = "ground"
j = "wheel"
driver = {rev}
[[joint]]
name = "slide"
type = "prismatic"
i = "ground.x"
j = "slider.x"
driver = {pri}
"#
    )
}

#[test]
fn position_drivers_step_step5_and_cubic_table() {
    use fmu_mbd::driver::{step, step5};
    let half_pi = std::f64::consts::FRAC_PI_2;
    let table = "[[0.0, 0.0], [0.5, 0.1], [1.0, 0.15], [1.5, 0.12]]";
    for (rev, kind) in [
        (format!("{{ type = \"step\", of = \"position\", t = [0.0, 1.0], value = [0.0, {half_pi}] }}"), "step"),
        (format!("{{ type = \"step5\", of = \"position\", t = [0.0, 1.0], value = [0.0, {half_pi}] }}"), "step5"),
    ] {
        let pri = format!("{{ type = \"table\", of = \"position\", points = {table}, interpolation = \"cubic\" }}");
        let model = Model::from_toml_str(&driven(&rev, &pri)).unwrap();
        let curve = match &model.joints[1].driver.as_ref().unwrap().motion {
            fmu_mbd::MotionFn::Table(c) => c.clone(),
            m => panic!("{m:?}"),
        };
        let mut s = System::new(model).unwrap();
        assert_eq!(s.dof().dof, 0);
        for k in 1..=20 {
            s.advance(0.1).unwrap();
            let t = 0.1 * k as f64;
            let th = if kind == "step" { step(t, 0.0, 0.0, 1.0, half_pi) } else { step5(t, 0.0, 0.0, 1.0, half_pi) };
            assert!((s.joint_coordinate(0) - th).abs() < 1e-9, "{kind} at {t}: {} vs {th}", s.joint_coordinate(0));
            assert!((s.joint_coordinate(1) - curve.eval(t).0).abs() < 1e-9, "table at {t}");
        }
        // Held after the table's end (extrapolation "hold", the default for drivers).
        assert!((s.joint_coordinate(1) - 0.12).abs() < 1e-9);
        assert!(s.body_velocity(1).0[0].abs() < 1e-6);
    }
}

#[test]
fn velocity_driver_scale_is_a_parameter_and_keeps_the_coordinate_continuous() {
    let text = driven(
        "{ type = \"constant\", of = \"velocity\", value = 2.0 }",
        "{ type = \"constant\", of = \"position\", value = 0.05 }",
    );
    let model = Model::from_toml_str(&text).unwrap();
    let names: Vec<String> = model.param_names().into_iter().map(|p| p.name).collect();
    assert!(names.contains(&"spin.scale".to_string()) && !names.iter().any(|n| n.starts_with("slide.")), "{names:?}");
    let mut s = System::new(model).unwrap();
    assert!((s.joint_coordinate(1) - 0.05).abs() < 1e-12, "the position driver moved the slider at assembly");
    s.advance(1.0).unwrap();
    assert!((s.joint_coordinate(0) - 2.0).abs() < 1e-9);
    s.set_param("spin.scale", 0.5).unwrap();
    s.advance(1.0).unwrap();
    assert!((s.joint_coordinate(0) - 3.0).abs() < 1e-9, "{}", s.joint_coordinate(0));
}
