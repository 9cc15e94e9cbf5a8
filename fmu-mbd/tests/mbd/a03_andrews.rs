//! IFToMM A03 Andrews' squeezer (Hairer & Wanner, Solving ODEs II, §VII.7; the Test Set for IVP
//! solvers) built in Cartesian coordinates: seven planar bodies in the xy plane (joint axes
//! world z), ten revolute joints (O, F, B, A twice, G, H and three at E), the spring C–D
//! (4530 N/m, free length 0.07785 m) and the driving torque 0.033 N m on the crank, no gravity,
//! from the consistent state at rest of A03_andrews_reference.txt. In 3-D the ten revolutes give
//! 50 rows of rank 41 (the planar loops repeat their out-of-plane rows; the rank analysis
//! leaves 9 out): one degree of freedom.
//!
//! Body frames sit at the centres of mass with x along the body's reference line, so that the
//! joint angles are Hairer's coordinates: β (O, crank), Θ (F, link 2 from the crank), γ (B,
//! triangle), δ (A, body 5), Φ (G, link 4 from body 5), ε (A, body 7), Ω (H, link 6 from body 7).
//! Centres of mass on the links follow the mass matrix (7.11) of Hairer & Wanner: da from F on
//! FE, ea from E on GE, fa from E on HE, ra from O on the crank; on the three bodies pivoted at
//! B and A only the distance √(sa² + sb²), √(ta² + tb²), √(ua² + ub²) enters, placed at
//! (sb, −sa), (ta, tb), (ub, −ua) in their frames.
//!
//! Checks: the accelerations at t = 0 against the reference qdd0 (to 1e-6; they agree to 10
//! digits); the seven angles at t = 0.03 s within 1e-3 rad (the library's high precision)
//! against the PSIDE solution; the invariant T + V − E0 − τ (β − β0) over the run below 1e-4 of
//! the torque's work. At dt = 5e-6 s (6000 steps) the largest angle error is 2.8e-5 rad (β, Θ),
//! the invariant 1.3e-5 J of 0.52 J; the error is second order (1.1e-4 rad at 1e-5 s, 4.5e-4
//! rad at 2e-5 s).

use fmu_mbd::{Model, System};

const M: [f64; 7] = [0.04325, 0.00365, 0.02373, 0.00706, 0.07050, 0.00706, 0.05498];
const I: [f64; 7] = [2.194e-6, 4.410e-7, 5.255e-6, 5.667e-7, 1.169e-5, 5.667e-7, 1.912e-5];
const XA: f64 = -0.06934;
const YA: f64 = -0.00227;
const XB: f64 = -0.03635;
const YB: f64 = 0.03273;
const XC: f64 = 0.014;
const YC: f64 = 0.072;
const D: f64 = 28e-3;
const DA: f64 = 115e-4;
const E: f64 = 2e-2;
const EA: f64 = 1421e-5;
const RR: f64 = 7e-3;
const RA: f64 = 92e-5;
const L0: f64 = 7785e-5;
const SS: f64 = 35e-3;
const SA: f64 = 1874e-5;
const SB: f64 = 1043e-5;
const SC: f64 = 18e-3;
const SD: f64 = 2e-2;
const TA: f64 = 2308e-5;
const TB: f64 = 916e-5;
const U: f64 = 4e-2;
const UA: f64 = 1228e-5;
const UB: f64 = 449e-5;
const ZF: f64 = 2e-2;
const ZT: f64 = 4e-2;
const FA: f64 = 1421e-5;
const MOM: f64 = 33e-3;
const C0: f64 = 4530.0;

/// Reference rows of A03_andrews_reference.txt: (q0, qdd0 of β and Θ, q at 0.03 s).
fn reference() -> ([f64; 7], [f64; 2], [f64; 7]) {
    let text = std::fs::read_to_string(crate::benchmark_file("A03_andrews_reference.txt")).unwrap();
    let row = |key: &str| -> Vec<f64> {
        let line = text.lines().find(|l| l.starts_with(key)).unwrap_or_else(|| panic!("no line {key}"));
        line.split("=").nth(1).unwrap().split_whitespace().map_while(|v| v.parse().ok()).collect()
    };
    let q0 = row("q0 ");
    let qdd0 = row("qdd0(beta,Theta)");
    let q = row("q(0.03)");
    (q0.try_into().unwrap(), [qdd0[0], qdd0[1]], q.try_into().unwrap())
}

/// The model at the reference state q0 = [β, Θ, γ, Φ, δ, Ω, ε].
pub fn model_toml(q0: &[f64; 7], dt: f64) -> String {
    let [beta, theta, gamma, phi, delta, omega, eps] = *q0;
    let rot = |a: f64| nalgebra::Vector2::new(a.cos(), a.sin());
    let perp = |a: f64| nalgebra::Vector2::new(-a.sin(), a.cos());
    let a = nalgebra::Vector2::new(XA, YA);
    let b = nalgebra::Vector2::new(XB, YB);
    // Centres of mass in the world.
    let com = [
        rot(beta) * RA,
        rot(beta) * RR - rot(beta + theta) * DA,
        b + rot(gamma) * SB - perp(gamma) * SA,
        a + rot(delta) * ZT - perp(phi + delta) * (E - EA),
        a + rot(delta) * TA + perp(delta) * TB,
        a - perp(eps) * U + rot(omega + eps) * (ZF - FA),
        a + rot(eps) * UB - perp(eps) * UA,
    ];
    let angle = [beta, beta + theta, gamma, phi + delta, delta, omega + eps, eps];
    // Markers (body coordinates from the centre of mass).
    let markers: [&[(&str, f64, f64)]; 7] = [
        &[("o", -RA, 0.0), ("f", RR - RA, 0.0)],
        &[("f", DA, 0.0), ("e", DA - D, 0.0)],
        &[("b", -SB, SA), ("e", -SB, SA - SS), ("d", SD - SB, SA - SC)],
        &[("g", 0.0, E - EA), ("e", 0.0, -EA)],
        &[("a", -TA, -TB), ("g", ZT - TA, -TB)],
        &[("h", FA - ZF, 0.0), ("e", FA, 0.0)],
        &[("a", -UB, UA), ("h", -UB, UA - U)],
    ];
    let mut t = format!("gravity = [0.0, 0.0, 0.0]\n[solver]\ndt_max = {dt:e}\n");
    for k in 0..7 {
        let (s, c) = (0.5 * angle[k]).sin_cos();
        t += &format!(
            "[[body]]\nname = \"b{}\"\nmass = {}\ninertia = [{i}, {i}, {i}]\nposition = [{:.17e}, {:.17e}, 0.0]\nquat = [{c:.17e}, 0.0, 0.0, {s:.17e}]\n",
            k + 1,
            M[k],
            com[k].x,
            com[k].y,
            i = I[k]
        );
        for (n, x, y) in markers[k] {
            t += &format!("  [[body.marker]]\n  name = \"{n}\"\n  position = [{x:.17e}, {y:.17e}, 0.0]\n");
        }
    }
    for (n, x, y) in [("o", 0.0, 0.0), ("a", XA, YA), ("b", XB, YB), ("c", XC, YC)] {
        t += &format!("[[marker]]\nname = \"{n}\"\nbody = \"ground\"\nposition = [{x}, {y}, 0.0]\n");
    }
    for (n, i, j) in [
        ("beta", "ground.o", "b1.o"),
        ("theta", "b1.f", "b2.f"),
        ("gamma", "ground.b", "b3.b"),
        ("delta", "ground.a", "b5.a"),
        ("phi", "b5.g", "b4.g"),
        ("epsilon", "ground.a", "b7.a"),
        ("omega", "b7.h", "b6.h"),
        ("e23", "b2.e", "b3.e"),
        ("e34", "b3.e", "b4.e"),
        ("e36", "b3.e", "b6.e"),
    ] {
        t += &format!("[[joint]]\nname = \"{n}\"\ntype = \"revolute\"\ni = \"{i}\"\nj = \"{j}\"\n");
    }
    t += &format!(
        "[[spring_damper]]\nname = \"cd\"\ni = \"ground.c\"\nj = \"b3.d\"\nstiffness = {C0}\nfree_length = {L0}\n"
    );
    t += &format!("[[force]]\nname = \"drive\"\nat = \"b1\"\ntorque = [0.0, 0.0, {MOM}]\n");
    t
}

/// The seven coordinates in Hairer's order from the joint angles.
fn coords(s: &System) -> [f64; 7] {
    let j = |n: &str| s.joint_coordinate(s.joint_index(n).unwrap());
    [j("beta"), j("theta"), j("gamma"), j("phi"), j("delta"), j("omega"), j("epsilon")]
}

#[test]
fn initial_state_and_accelerations_match_the_reference() {
    let (q0, qdd0, _) = reference();
    let sys = System::new(Model::from_toml_str(&model_toml(&q0, 1e-5)).unwrap()).unwrap();
    let d = sys.dof();
    assert_eq!((d.bodies, d.constraint_rows, d.rank, d.dof), (7, 50, 41, 1), "{d}");
    let q = coords(&sys);
    for k in 0..7 {
        assert!((q[k] - q0[k]).abs() < 1e-12, "coordinate {k}: {} vs {}", q[k], q0[k]);
    }
    // β̈ = crank angular acceleration; Θ̈ = link 2's minus the crank's.
    let w1 = sys.body_acceleration(0).1[2];
    let w2 = sys.body_acceleration(1).1[2];
    eprintln!(
        "A03 t = 0: β'' {w1:.10e} (reference {:.10e}), Θ'' {:.10e} (reference {:.10e})",
        qdd0[0],
        w2 - w1,
        qdd0[1]
    );
    assert!((w1 - qdd0[0]).abs() < 1e-6 * qdd0[0].abs());
    assert!((w2 - w1 - qdd0[1]).abs() < 1e-6 * qdd0[1].abs());
}

#[test]
fn angles_at_30_ms_match_pside_and_the_energy_invariant_holds() {
    let (q0, _, qref) = reference();
    let dt = 5e-6;
    let mut sys = System::new(Model::from_toml_str(&model_toml(&q0, dt)).unwrap()).unwrap();
    let e0 = sys.energy();
    let n = (0.03f64 / dt).round() as usize;
    let mut worst_inv: f64 = 0.0;
    let mut scale: f64 = 0.0;
    for _ in 0..n {
        sys.advance(dt).unwrap();
        let work = MOM * (sys.joint_coordinate(0) - q0[0]);
        worst_inv = worst_inv.max((sys.energy() - e0 - work).abs());
        scale = scale.max(work.abs());
    }
    assert!((sys.time() - 0.03).abs() < 1e-15);
    let q = coords(&sys);
    let names = ["beta", "Theta", "gamma", "Phi", "delta", "Omega", "epsilon"];
    let mut worst: f64 = 0.0;
    for k in 0..7 {
        eprintln!(
            "A03 t = 0.03 s: {:8} {:+.10} (PSIDE {:+.10}, error {:.2e} rad)",
            names[k],
            q[k],
            qref[k],
            (q[k] - qref[k]).abs()
        );
        worst = worst.max((q[k] - qref[k]).abs());
    }
    eprintln!(
        "A03 dt {dt:e}: largest angle error {worst:.2e} rad; |T + V − E0 − τ(β − β0)| ≤ {worst_inv:.2e} J (work of the torque up to {scale:.3} J); {} Newton iterations per step",
        sys.state().iterations as f64 / sys.state().steps as f64
    );
    assert!(worst < 1e-3, "largest angle error {worst}");
    assert!(worst_inv < 1e-4 * scale, "energy invariant {worst_inv} J");
}
