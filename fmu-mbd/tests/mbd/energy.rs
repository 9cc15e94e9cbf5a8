//! Energy and momentum: the undamped pendulum keeps its mechanical energy over 10⁴ steps (the
//! index-3 velocities carry an O(h²) error, so the energy error oscillates with the kinetic
//! energy but does not drift); a torque-free asymmetric body keeps its angular momentum and
//! energy (tests the rotation update and the gyroscopic term); an undamped four-bar linkage
//! (a closed loop with redundant planar rows) keeps its energy within 1e-3 of its kinetic
//! energy over 1e5 steps of 1 ms.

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

/// A four-bar linkage (crank 0.1 m, coupler 0.35 m, rocker 0.25 m, ground 0.4 m: a Grashof
/// crank-rocker) of slender rods in the vertical xy plane under gravity −y, no damping: four
/// revolutes, 20 rows of rank 17 (the closed planar loop repeats 3 out-of-plane rows), 1 DOF.
pub fn four_bar(omega: f64) -> String {
    let (l2, l3, l4, l1) = (0.1f64, 0.35f64, 0.25f64, 0.4f64);
    let th2 = 60f64.to_radians();
    let a = nalgebra::Vector2::new(l2 * th2.cos(), l2 * th2.sin());
    let o4 = nalgebra::Vector2::new(l1, 0.0);
    // B: the upper intersection of the circles (A, l3) and (O4, l4).
    let d = (o4 - a).norm();
    let x = (d * d + l3 * l3 - l4 * l4) / (2.0 * d);
    let h = (l3 * l3 - x * x).sqrt();
    let u = (o4 - a) / d;
    let b = a + u * x + nalgebra::Vector2::new(-u.y, u.x) * h;
    let rod = |name: &str,
               m: f64,
               l: f64,
               p: nalgebra::Vector2<f64>,
               q: nalgebra::Vector2<f64>,
               tip: (&str, &str),
               w: f64| {
        let c = (p + q) * 0.5;
        let ang = (q.y - p.y).atan2(q.x - p.x);
        let (s, co) = (0.5 * ang).sin_cos();
        let i = m * l * l / 12.0;
        let v = nalgebra::Vector3::new(0.0, 0.0, w).cross(&nalgebra::Vector3::new(c.x, c.y, 0.0));
        format!(
            "[[body]]\nname = \"{name}\"\nmass = {m}\ninertia = [{:e}, {i:e}, {i:e}]\nposition = [{:.17e}, {:.17e}, 0.0]\nquat = [{co:.17e}, 0.0, 0.0, {s:.17e}]\nvelocity = [{:.17e}, {:.17e}, 0.0]\nomega = [0.0, 0.0, {w}]\n  [[body.marker]]\n  name = \"{}\"\n  position = [{:.17e}, 0.0, 0.0]\n  [[body.marker]]\n  name = \"{}\"\n  position = [{:.17e}, 0.0, 0.0]\n",
            i * 1e-3, c.x, c.y, v.x, v.y, tip.0, -0.5 * l, tip.1, 0.5 * l
        )
    };
    let zero = nalgebra::Vector2::zeros();
    let mut t = String::from("gravity = [0.0, -9.81, 0.0]\n[solver]\ndt_max = 1e-3\n");
    t += &rod("crank", 0.5, l2, zero, a, ("o", "a"), omega);
    t += &rod("coupler", 1.0, l3, a, b, ("a", "b"), 0.0);
    t += &rod("rocker", 0.8, l4, o4, b, ("o", "b"), 0.0);
    t += "[[marker]]\nname = \"o2\"\nbody = \"ground\"\n[[marker]]\nname = \"o4\"\nbody = \"ground\"\nposition = [0.4, 0.0, 0.0]\n";
    for (n, i, j) in [
        ("p2", "ground.o2", "crank.o"),
        ("pa", "crank.a", "coupler.a"),
        ("pb", "coupler.b", "rocker.b"),
        ("p4", "ground.o4", "rocker.o"),
    ] {
        t += &format!("[[joint]]\nname = \"{n}\"\ntype = \"revolute\"\ni = \"{i}\"\nj = \"{j}\"\n");
    }
    t
}

#[test]
fn undamped_four_bar_conserves_energy_over_1e5_steps() {
    let mut sys = System::new(Model::from_toml_str(&four_bar(30.0)).unwrap()).unwrap();
    let d = sys.dof().clone();
    assert_eq!((d.constraint_rows, d.rank, d.dof), (20, 17, 1), "{d}");
    let e0 = sys.energy();
    let (mut worst, mut ke_max) = (0.0f64, 0.0f64);
    let start = std::time::Instant::now();
    for _ in 0..10_000 {
        sys.advance(0.01).unwrap();
        worst = worst.max((sys.energy() - e0).abs());
        ke_max = ke_max.max(sys.energy_parts().kinetic);
    }
    let st = sys.state();
    eprintln!(
        "four-bar, 1e5 steps of 1 ms (100 s): |E − E0| ≤ {worst:.2e} J = {:.1e} of the largest kinetic energy {ke_max:.4} J; crank turned {:.1} rad; drift {:.1e} m; {:.2} Newton iterations per step, {} matrix builds; {:.2} s",
        worst / ke_max,
        sys.joint_coordinate(0),
        sys.constraint_drift(),
        st.iterations as f64 / st.steps as f64,
        st.matrix_builds,
        start.elapsed().as_secs_f64()
    );
    assert_eq!(st.steps, 100_000);
    // Generalized-α keeps no exact energy: its error oscillates with the motion at O((ωh)²)
    // (here 7e-4 of the kinetic energy, ω up to 30 rad/s at h = 1 ms) without a secular drift.
    assert!(worst < 1e-3 * ke_max, "energy error {worst} J");
    assert!(sys.constraint_drift() < 1e-9);
}
