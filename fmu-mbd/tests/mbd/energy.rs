//! Energy and momentum: the undamped pendulum keeps its mechanical energy over 10⁴ steps (the
//! index-3 velocities carry an O(h²) error, so the energy error oscillates with the kinetic
//! energy but does not drift); a torque-free asymmetric body keeps its angular momentum and
//! energy (tests the rotation update and the gyroscopic term).

use fmu_mbd::{Model, System};

/// Runs the A01 pendulum for `n` steps of `dt`; returns (max |E − E0|, max over the last
/// tenth) relative to m g L.
fn pendulum_energy(dt: f64, n: usize) -> (f64, f64) {
    let mut model = Model::from_toml_str(crate::a01_pendulum::A01).unwrap();
    model.set_param("mbd.dt_max", dt).unwrap();
    let mut sys = System::new(model).unwrap();
    let e0 = sys.energy();
    let mgl = 9.81;
    let (mut worst, mut late) = (0.0f64, 0.0f64);
    for k in 0..n {
        sys.advance(dt).unwrap();
        let e = (sys.energy() - e0).abs() / mgl;
        worst = worst.max(e);
        if k >= n - n / 10 {
            late = late.max(e);
        }
    }
    (worst, late)
}

#[test]
fn undamped_pendulum_energy_bounded_over_1e4_steps() {
    for (dt, bound) in [(1e-3, 2e-5), (1e-2, 2e-3)] {
        let (worst, late) = pendulum_energy(dt, 10_000);
        eprintln!("pendulum dt {dt}: max |ΔE|/(mgL) over 1e4 steps {worst:.3e}, over the last 1e3 {late:.3e}");
        assert!(worst < bound, "dt {dt}: {worst}");
    }
}

#[test]
fn torque_free_body_keeps_momentum_and_energy() {
    let text = r#"
gravity = [0.0, 0.0, 0.0]
[solver]
dt_max = 1e-3
[[body]]
name = "tumbler"
mass = 3.0
inertia = [2.0, 2.5, 3.0]
products = [0.1, 0.0, -0.05]
velocity = [0.3, 0.0, 0.1]
omega = [0.2, 3.0, 0.1]
"#;
    let mut sys = System::new(Model::from_toml_str(text).unwrap()).unwrap();
    let momentum = |s: &System| {
        let (_, q) = s.body_pose(0);
        let (_, w) = s.body_velocity(0);
        let q = nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(q[0], q[1], q[2], q[3]));
        let r = q.to_rotation_matrix();
        let j = r * s.model().bodies[0].inertia * r.transpose();
        j * nalgebra::Vector3::from(w)
    };
    let (h0, e0) = (momentum(&sys), sys.energy());
    sys.advance(10.0).unwrap();
    let (h1, e1) = (momentum(&sys), sys.energy());
    eprintln!("tumbler 10 s: |ΔH|/|H| {:.2e}, ΔE/E {:.2e}", (h1 - h0).norm() / h0.norm(), (e1 - e0) / e0);
    assert!((h1 - h0).norm() / h0.norm() < 1e-4);
    assert!(((e1 - e0) / e0).abs() < 1e-4);
    let (p, _) = sys.body_pose(0);
    assert!((p[0] - 3.0).abs() < 1e-10 && (p[2] - 1.0).abs() < 1e-10);
}
