//! IFToMM A05 stiff flyball governor (data in the benchmark README; no numeric reference):
//! shaft 1 × 0.01 × 0.01 m (3000 kg/m³, 0.3 kg) on a revolute to ground about z; slider cube
//! 0.1 m (3 kg) on a prismatic along the shaft at s = 0.5 m; two rods 1 × 0.01 × 0.01 m (0.3 kg)
//! with 5 kg point masses at the tips, each rod and its mass one body (5.3 kg, centre of mass
//! 0.9717 m from the hinge), hinged about the shaft's y axis at (±0.05, 0, 1) and starting 30°
//! below the horizontal; spring-dampers k = 8e5 N/m, c = 4e4 N s/m, L0 = 0.5 m from the
//! slider's sides (±0.05, 0, s) to the rod midpoints (unstretched at the start); every body
//! spinning at 2π rad/s about z; gravity −9.81 m/s² along z; 10 s.
//!
//! Stiff: c/m ≈ 7500 1/s, so explicit methods need steps below 1e-4 s. Checks at steps of
//! 1e-3 s and 1e-2 s: the run completes and stays bounded; at 1e-3 s the energy never exceeds
//! its start (at 1e-2 s the O(h²) energy error, 2e-4 E0, exceeds the dissipation and it does);
//! the energy balance E(t) + W_d(t) − E0 stays small, where W_d = ∫ Σ c L̇² dt ≥ 0 is the work
//! the dampers dissipate, integrated independently from the spring rates (so the energy lost is
//! what the dampers took); the axial angular momentum is conserved to 1e-5 at 1e-3 s (1e-4 at
//! 1e-2 s; no torque about z acts on the free shaft, generalized-α conserves it only to its order).
//!
//! Strict step-to-step monotone decay holds only to within the integrator's energy error: after
//! the first 0.1 s (where the dampers take 2.5 mJ) the stiff springs barely change length, the
//! dampers dissipate ~0.1 mJ/s, and the O(h²) energy error of generalized-α oscillates with the
//! 1 s swing of the rods (±0.6 mJ of 239 J at 1e-3 s), so single steps can gain up to 3e-7 E0
//! (ρ∞ = 0.8, with ringing of the overdamped spring mode) or 2e-8 E0 (ρ∞ = 0.5); these bounds
//! are asserted. About half of the steps gain energy at any ρ∞ in [0, 0.8] and any step down to
//! 1e-4 s (measured), so no choice of step or ρ∞ makes the plain integrator monotone. With
//! `[solver] energy_consistent = true` (velocity scaling that closes the discrete energy
//! balance, see the crate's `energy` module) every step loses energy, at 1e-3 and 1e-2 s: that
//! is asserted step by step, with the slider motion kept within 5e-5 m of the plain run at 1e-3 s
//! (the two ρ∞ differ by 1.6e-5 m) and the axial momentum to 1e-5.

use fmu_mbd::{Model, System};
use nalgebra::{UnitQuaternion, Vector3};

pub fn model_toml(dt: f64) -> String {
    let w = std::f64::consts::TAU;
    let (m_rod, m_tip) = (0.3, 5.0);
    let m = m_rod + m_tip;
    let c = (m_rod * 0.5 + m_tip * 1.0) / m;
    let i_perp = m_rod * (1.0 / 12.0 + (0.5 - c) * (0.5 - c)) + m_tip * (1.0 - c) * (1.0 - c);
    let i_axial = m_rod * (0.01 * 0.01 + 0.01 * 0.01) / 12.0;
    let spin = |p: Vector3<f64>| Vector3::new(0.0, 0.0, w).cross(&p);
    let mut t = format!("gravity = [0.0, 0.0, -9.81]\n[solver]\ndt_max = {dt:e}\n");
    let body = |name: &str, mass: f64, inertia: [f64; 3], p: Vector3<f64>, q: UnitQuaternion<f64>, markers: &str| {
        let v = spin(p);
        let q = q.quaternion();
        format!(
            "[[body]]\nname = \"{name}\"\nmass = {mass}\ninertia = [{:e}, {:e}, {:e}]\nposition = [{:.17e}, {:.17e}, {:.17e}]\nquat = [{:.17e}, {:.17e}, {:.17e}, {:.17e}]\nvelocity = [{:.17e}, {:.17e}, {:.17e}]\nomega = [0.0, 0.0, {w:.17e}]\n{markers}",
            inertia[0], inertia[1], inertia[2], p.x, p.y, p.z, q.w, q.i, q.j, q.k, v.x, v.y, v.z
        )
    };
    let ishaft = 0.3 * (1.0 + 1e-4) / 12.0;
    t += &body(
        "shaft",
        0.3,
        [ishaft, ishaft, 0.3 * 2e-4 / 12.0],
        Vector3::new(0.0, 0.0, 0.5),
        UnitQuaternion::identity(),
        "  [[body.marker]]\n  name = \"base\"\n  position = [0.0, 0.0, -0.5]\n  [[body.marker]]\n  name = \"hinge_r\"\n  position = [0.05, 0.0, 0.5]\n  z_axis = [0.0, 1.0, 0.0]\n  [[body.marker]]\n  name = \"hinge_l\"\n  position = [-0.05, 0.0, 0.5]\n  z_axis = [0.0, 1.0, 0.0]\n",
    );
    t += &body(
        "slider",
        3.0,
        [0.005, 0.005, 0.005],
        Vector3::new(0.0, 0.0, 0.5),
        UnitQuaternion::identity(),
        "  [[body.marker]]\n  name = \"side_r\"\n  position = [0.05, 0.0, 0.0]\n  [[body.marker]]\n  name = \"side_l\"\n  position = [-0.05, 0.0, 0.0]\n",
    );
    let rod_markers = format!("  [[body.marker]]\n  name = \"hinge\"\n  position = [{:.17e}, 0.0, 0.0]\n  z_axis = [0.0, 1.0, 0.0]\n  [[body.marker]]\n  name = \"mid\"\n  position = [{:.17e}, 0.0, 0.0]\n", -c, 0.5 - c);
    for (name, side, tilt) in [("rod_r", 1.0, 30f64), ("rod_l", -1.0, 150f64)] {
        let q = UnitQuaternion::from_axis_angle(&Vector3::y_axis(), tilt.to_radians());
        let dir = q * Vector3::x();
        let p = Vector3::new(0.05 * side, 0.0, 1.0) + dir * c;
        t += &body(name, m, [i_axial, i_perp, i_perp], p, q, &rod_markers);
    }
    t += "[[marker]]\nname = \"o\"\nbody = \"ground\"\n";
    for (n, kind, i, j) in [
        ("spin", "revolute", "ground.o", "shaft.base"),
        ("slide", "prismatic", "shaft.base", "slider"),
        ("hr", "revolute", "shaft.hinge_r", "rod_r.hinge"),
        ("hl", "revolute", "shaft.hinge_l", "rod_l.hinge"),
    ] {
        t += &format!("[[joint]]\nname = \"{n}\"\ntype = \"{kind}\"\ni = \"{i}\"\nj = \"{j}\"\n");
    }
    for (n, i, j) in [("spring_r", "slider.side_r", "rod_r.mid"), ("spring_l", "slider.side_l", "rod_l.mid")] {
        t += &format!("[[spring_damper]]\nname = \"{n}\"\ni = \"{i}\"\nj = \"{j}\"\nstiffness = 8e5\ndamping = 4e4\nfree_length = 0.5\n");
    }
    t
}

/// Axial angular momentum of all bodies about the world z axis [kg m²/s].
pub fn axial_momentum(s: &System) -> f64 {
    (0..s.model().bodies.len())
        .map(|b| {
            let (p, q) = s.body_pose(b);
            let (v, w) = s.body_velocity(b);
            let r =
                UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(q[0], q[1], q[2], q[3])).to_rotation_matrix();
            let j = r * s.model().bodies[b].inertia * r.transpose();
            let body = &s.model().bodies[b];
            (j * Vector3::from(w)).z + body.mass * Vector3::from(p).cross(&Vector3::from(v)).z
        })
        .sum()
}

#[test]
fn stiff_governor_is_stable_and_loses_energy_only_to_the_dampers() {
    // (step, ρ∞, bound on |E + W_d − E0| / E0, bound on a single step's rise / E0, E ≤ E0
    // throughout, bound on the relative change of the axial angular momentum)
    for (dt, rho, balance_tol, rise_tol, below, h_tol) in
        [(1e-3, 0.8, 5e-6, 5e-7, true, 1e-5), (1e-3, 0.5, 5e-6, 3e-8, true, 1e-5), (1e-2, 0.8, 3e-4, 2e-4, false, 1e-4)]
    {
        let mut model = Model::from_toml_str(&model_toml(dt)).unwrap();
        model.solver.rho_inf = rho;
        let mut sys = System::new(model).unwrap();
        assert_eq!(sys.dof().dof, 4, "{}", sys.dof());
        let slide = sys.joint_index("slide").unwrap();
        let (e0, h0) = (sys.energy(), axial_momentum(&sys));
        assert!((sys.joint_coordinate(slide) - 0.5).abs() < 1e-12);
        let damper_power =
            |s: &System| (0..2).map(|i| s.model().springs[i].damping * s.spring_rate(i).powi(2)).sum::<f64>();
        let (mut prev, mut p_prev, mut wd) = (e0, damper_power(&sys), 0.0);
        let (mut worst_rise, mut worst_balance, mut highest): (f64, f64, f64) = (0.0, 0.0, f64::NEG_INFINITY);
        let mut s_range = (f64::INFINITY, f64::NEG_INFINITY);
        let n = (10.0 / dt).round() as usize;
        for _ in 0..n {
            sys.advance(dt).unwrap();
            let e = sys.energy();
            let p = damper_power(&sys);
            wd += 0.5 * (p + p_prev) * dt;
            p_prev = p;
            worst_rise = worst_rise.max(e - prev);
            worst_balance = worst_balance.max((e + wd - e0).abs());
            highest = highest.max(e);
            prev = e;
            let s = sys.joint_coordinate(slide);
            s_range = (s_range.0.min(s), s_range.1.max(s));
        }
        let h1 = axial_momentum(&sys);
        eprintln!(
            "A05 dt {dt:e} rho {rho}: E {e0:.6} -> {prev:.6} J (max {highest:.6}), damper work {wd:.3e} J, |E + W_d - E0| <= {worst_balance:.2e} J ({:.1e} E0), largest step rise {worst_rise:.2e} J ({:.1e} E0), slider s in [{:.5}, {:.5}] m, s(10 s) = {:.6} m, axial momentum {h0:.6} -> {h1:.6} kg m2/s, {:.2} Newton iterations per step",
            worst_balance / e0,
            worst_rise / e0,
            s_range.0,
            s_range.1,
            sys.joint_coordinate(slide),
            sys.state().iterations as f64 / sys.state().steps as f64
        );
        assert!(!below || highest <= e0 * (1.0 + 1e-12), "energy rose above its start at dt {dt}: {highest} > {e0}");
        assert!(wd > 0.0 && (!below || prev < e0), "no dissipation at dt {dt}");
        assert!(worst_balance <= balance_tol * e0, "energy balance off by {worst_balance} J at dt {dt}");
        assert!(worst_rise <= rise_tol * e0, "energy rose by {worst_rise} J in a step at dt {dt}, rho {rho}");
        assert!(s_range.0 > 0.0 && s_range.1 < 1.0, "slider left the shaft: {s_range:?}");
        assert!((h1 - h0).abs() < h_tol * h0.abs(), "axial momentum {h0} -> {h1}");
    }
}

/// With `[solver] energy_consistent = true` the velocities are scaled after each step to close
/// the discrete energy balance E_{n+1} = E_n + h/2 (P_n + P_{n+1}) (P the dampers' power, ≤ 0),
/// so the energy decays monotonically at every step, at 1e-3 s and at 1e-2 s and for any ρ∞; the
/// motion stays that of the plain integrator (slider position within the integrator's own
/// error of it), and the axial angular momentum is kept to the integrator's order.
#[test]
fn energy_consistent_governor_decays_monotonically() {
    for (dt, rho, h_tol, s_tol) in [(1e-3, 0.8, 1e-5, 5e-5), (1e-3, 0.5, 1e-5, 5e-5), (1e-2, 0.8, 1e-4, 5e-3)] {
        let plain = Model::from_toml_str(&model_toml(dt)).unwrap();
        let text = model_toml(dt).replace("[solver]\n", "[solver]\nenergy_consistent = true\n");
        let mut model = Model::from_toml_str(&text).unwrap();
        assert!(model.solver.energy_consistent);
        model.solver.rho_inf = rho;
        let mut reference = plain.clone();
        reference.solver.rho_inf = rho;
        let (mut sys, mut base) = (System::new(model).unwrap(), System::new(reference).unwrap());
        let slide = sys.joint_index("slide").unwrap();
        let (e0, h0) = (sys.energy(), axial_momentum(&sys));
        let (mut prev, mut worst_rise, mut smallest_drop, mut ds): (f64, f64, f64, f64) =
            (e0, f64::NEG_INFINITY, f64::INFINITY, 0.0);
        let n = (10.0 / dt).round() as usize;
        for _ in 0..n {
            sys.advance(dt).unwrap();
            base.advance(dt).unwrap();
            let e = sys.energy();
            worst_rise = worst_rise.max(e - prev);
            smallest_drop = smallest_drop.min(prev - e);
            prev = e;
            ds = ds.max((sys.joint_coordinate(slide) - base.joint_coordinate(slide)).abs());
        }
        let h1 = axial_momentum(&sys);
        eprintln!(
            "A05 energy-consistent dt {dt:e} rho {rho}: E {e0:.6} -> {prev:.6} J, every step drops by >= {smallest_drop:.2e} J, |s - s_plain| <= {ds:.2e} m, axial momentum {h0:.6} -> {h1:.6}"
        );
        assert!(worst_rise <= 0.0, "energy rose by {worst_rise} J in a step at dt {dt}, rho {rho}");
        assert!(prev < e0);
        assert!(ds < s_tol, "slider moved {ds} m from the plain integrator's");
        assert!((h1 - h0).abs() < h_tol * h0.abs(), "axial momentum {h0} -> {h1}");
    }
}

#[test]
fn energy_consistent_refuses_drivers() {
    let text = model_toml(1e-3).replace("[solver]\n", "[solver]\nenergy_consistent = true\n").replace(
        "name = \"spin\"\ntype = \"revolute\"\ni = \"ground.o\"\nj = \"shaft.base\"\n",
        "name = \"spin\"\ntype = \"revolute\"\ni = \"ground.o\"\nj = \"shaft.base\"\ndriver = { speed = 6.283185307179586 }\n",
    );
    let e = Model::from_toml_str(&text).unwrap_err().to_string();
    assert!(e.contains("energy_consistent") && e.contains("'spin'"), "{e}");
}
