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
