//! Chung & Ooi (2011) tests 1 and 2: elastic normal impact (e = 1, no damping) of two identical
//! spheres and of a sphere on a (1000x stiffer) plane; δ_max, F_max and the contact time against
//! the analytic Hertz values (and the tabulated values of dem-benchmarks/README.md).

use fmu_dem::{InteractionPair, Material, ParticleSpec, TimeStep, Wall, WorldBuilder};

use crate::common::{hertz_impact, rel};

struct Measured {
    delta_max: f64,
    f_max: f64,
    t_c: f64,
    v_out: f64,
}

/// Run an impact one step at a time; `overlap` reads the current overlap from the world.
fn run(
    mut w: fmu_dem::World,
    dt: f64,
    steps: usize,
    overlap: impl Fn(&fmu_dem::World) -> f64,
    speed: impl Fn(&fmu_dem::World) -> f64,
) -> Measured {
    let mut m = Measured { delta_max: 0.0, f_max: 0.0, t_c: 0.0, v_out: 0.0 };
    let mut prev = overlap(&w);
    let mut t_in = None;
    for _ in 0..steps {
        let t0 = w.time();
        w.advance(dt).unwrap();
        let d = overlap(&w);
        m.delta_max = m.delta_max.max(d);
        let f = w.contact_force_on(0).unwrap();
        m.f_max = m.f_max.max((f[0] * f[0] + f[1] * f[1] + f[2] * f[2]).sqrt());
        // Contact start/end by linear interpolation of the overlap sign change.
        if prev <= 0.0 && d > 0.0 {
            t_in = Some(t0 + dt * (-prev) / (d - prev));
        }
        if prev > 0.0 && d <= 0.0 {
            m.t_c = t0 + dt * prev / (prev - d) - t_in.unwrap();
            m.v_out = speed(&w);
            return m;
        }
        prev = d;
    }
    panic!("contact did not end");
}

fn two_spheres(mat: Material, label: &str, table: (f64, f64, f64)) {
    let r = 0.010;
    let v = 10.0;
    let mut b = WorldBuilder::new();
    let id = b.add_material("glass", mat).unwrap();
    b.set_interaction(id, id, InteractionPair { restitution: 1.0, friction: 0.35, rolling_friction: 0.0 }).unwrap();
    let gap = 1e-6;
    let mut p0 = ParticleSpec::at_rest([-r - gap, 0.0, 0.0], r, id);
    p0.vel = [v, 0.0, 0.0];
    let mut p1 = ParticleSpec::at_rest([r + gap, 0.0, 0.0], r, id);
    p1.vel = [-v, 0.0, 0.0];
    b.add_particle(p0).add_particle(p1);
    let m = mat.density * 4.0 / 3.0 * std::f64::consts::PI * r.powi(3);
    let e_star = 1.0 / (2.0 * (1.0 - mat.poisson * mat.poisson) / mat.youngs_modulus);
    let (d_a, f_a, t_a) = hertz_impact(m / 2.0, r / 2.0, e_star, 2.0 * v);
    let dt = t_a / 4000.0;
    b.time_step(TimeStep::Absolute(dt)).gravity([0.0; 3]);
    let w = b.build().unwrap();
    let got = run(
        w,
        dt,
        20000,
        |w| {
            let p = w.particles().positions();
            2.0 * r - (p[1] - p[0]).norm()
        },
        |w| w.particles().velocities()[0].x,
    );
    println!(
        "Chung-Ooi 1 {label}: delta_max {:.2} um (analytic {:.2}, err {:.3} %), F_max {:.3} kN ({:.3}, {:.3} %), t_c {:.2} us ({:.2}, {:.3} %)",
        got.delta_max * 1e6, d_a * 1e6, 100.0 * rel(got.delta_max, d_a),
        got.f_max / 1e3, f_a / 1e3, 100.0 * rel(got.f_max, f_a),
        got.t_c * 1e6, t_a * 1e6, 100.0 * rel(got.t_c, t_a)
    );
    assert!(rel(got.delta_max, d_a) < 0.01);
    assert!(rel(got.f_max, f_a) < 0.01);
    assert!(rel(got.t_c, t_a) < 0.01);
    // Elastic: rebound speed equals impact speed.
    assert!(rel(-got.v_out, v) < 0.005, "v_out {}", got.v_out);
    // The analytic formulas reproduce the published table.
    assert!(rel(d_a, table.0) < 0.005 && rel(f_a, table.1) < 0.005 && rel(t_a, table.2) < 0.005, "{d_a} {f_a} {t_a}");
}

#[test]
fn test1_two_spheres_glass() {
    two_spheres(
        Material { density: 2800.0, youngs_modulus: 48e9, poisson: 0.20 },
        "glass",
        (274.1e-6, 10.70e3, 40.3e-6),
    );
}

#[test]
fn test1_two_spheres_limestone() {
    two_spheres(
        Material { density: 2500.0, youngs_modulus: 20e9, poisson: 0.25 },
        "limestone",
        (368.3e-6, 7.11e3, 54.2e-6),
    );
}

fn sphere_plane(mat: Material, label: &str, table: (f64, f64, f64)) {
    let r = 0.1;
    let v = 0.2;
    let mut b = WorldBuilder::new();
    let id = b.add_material("ball", mat).unwrap();
    let wall = b.add_material("wall", Material { youngs_modulus: 1000.0 * mat.youngs_modulus, ..mat }).unwrap();
    b.set_interaction(id, wall, InteractionPair { restitution: 1.0, friction: 0.0, rolling_friction: 0.0 }).unwrap();
    b.set_interaction(id, id, InteractionPair { restitution: 1.0, friction: 0.0, rolling_friction: 0.0 }).unwrap();
    b.add_wall(Wall::plane("floor", [0.0; 3], [0.0, 0.0, 1.0], wall).unwrap());
    let mut p = ParticleSpec::at_rest([0.0, 0.0, r + 1e-7], r, id);
    p.vel = [0.0, 0.0, -v];
    b.add_particle(p);
    let m = mat.density * 4.0 / 3.0 * std::f64::consts::PI * r.powi(3);
    let nu2 = 1.0 - mat.poisson * mat.poisson;
    let e_star = 1.0 / (nu2 / mat.youngs_modulus + nu2 / (1000.0 * mat.youngs_modulus));
    let (d_a, f_a, t_a) = hertz_impact(m, r, e_star, v);
    let e_rigid = mat.youngs_modulus / nu2;
    let (d_r, f_r, t_r) = hertz_impact(m, r, e_rigid, v);
    let dt = t_a / 4000.0;
    b.time_step(TimeStep::Absolute(dt)).gravity([0.0; 3]);
    let w = b.build().unwrap();
    let got = run(w, dt, 20000, |w| r - w.particles().positions()[0].z, |w| w.particles().velocities()[0].z);
    println!(
        "Chung-Ooi 2 {label}: delta_max {:.3} um (analytic {:.3}, err {:.3} %), F_max {:.4} kN ({:.4}, {:.3} %), t_c {:.2} us ({:.2}, {:.3} %)",
        got.delta_max * 1e6, d_a * 1e6, 100.0 * rel(got.delta_max, d_a),
        got.f_max / 1e3, f_a / 1e3, 100.0 * rel(got.f_max, f_a),
        got.t_c * 1e6, t_a * 1e6, 100.0 * rel(got.t_c, t_a)
    );
    assert!(rel(got.delta_max, d_a) < 0.01);
    assert!(rel(got.f_max, f_a) < 0.01);
    assert!(rel(got.t_c, t_a) < 0.01);
    assert!(rel(got.v_out, v) < 0.005, "v_out {}", got.v_out);
    // Published values are for a rigid plane; the 1000x stiffer wall differs by < 0.1 %.
    assert!(rel(d_r, table.0) < 0.005 && rel(f_r, table.1) < 0.005 && rel(t_r, table.2) < 0.005, "{d_r} {f_r} {t_r}");
    assert!(rel(got.delta_max, table.0) < 0.01 && rel(got.f_max, table.1) < 0.01 && rel(got.t_c, table.2) < 0.01);
}

#[test]
fn test2_sphere_plane_aluminium() {
    sphere_plane(
        Material { density: 2699.0, youngs_modulus: 70e9, poisson: 0.30 },
        "Al alloy",
        (49.7e-6, 11.37e3, 732e-6),
    );
}

#[test]
fn test2_sphere_plane_magnesium() {
    sphere_plane(
        Material { density: 1800.0, youngs_modulus: 40e9, poisson: 0.35 },
        "Mg alloy",
        (52.1e-6, 7.23e3, 767e-6),
    );
}

/// The impact-time check (`impact_time.rs`): a soil sphere (r 5 mm, E 5 MPa) falling onto a
/// steel floor with dt = 0.3 T_R, which the Rayleigh time accepts at any speed. The Hertz time at
/// the impact speed is the analytic one (the sphere on the floor at v, and two such spheres at
/// the bound 2v, which is the same time); at 10 m/s the impact takes more than 4 steps and runs,
/// at 40 m/s fewer, and the run stops before the contact with the pair and the numbers.
#[test]
fn time_step_is_checked_against_the_hertz_time_at_the_impact_speed() {
    let (r, rho) = (0.005, 2500.0);
    let soil = Material { density: rho, youngs_modulus: 5.0e6, poisson: 0.3 };
    let steel = Material { density: 7850.0, youngs_modulus: 2.0e11, poisson: 0.3 };
    let drop = |v: f64| {
        let mut b = WorldBuilder::new();
        let id = b.add_material("soil", soil).unwrap();
        let st = b.add_material("steel", steel).unwrap();
        let pair = InteractionPair { restitution: 0.5, friction: 0.3, rolling_friction: 0.0 };
        b.set_interaction(id, id, pair).unwrap();
        b.set_interaction(id, st, pair).unwrap();
        b.add_wall(Wall::plane("floor", [0.0; 3], [0.0, 0.0, 1.0], st).unwrap());
        let mut p = ParticleSpec::at_rest([0.0, 0.0, r + 2e-3], r, id);
        p.vel = [0.0, 0.0, -v];
        b.add_particle(p);
        b.time_step(TimeStep::FractionOfRayleigh(0.3)).gravity([0.0; 3]).max_speed(100.0);
        b.build().unwrap()
    };
    let m = rho * 4.0 / 3.0 * std::f64::consts::PI * r.powi(3);
    let nu2 = 1.0 - 0.3 * 0.3;
    let (_, _, t_wall) = hertz_impact(m, r, 1.0 / (nu2 / 5.0e6 + nu2 / 2.0e11), 10.0);
    let (_, _, t_pair) = hertz_impact(m / 2.0, r / 2.0, 5.0e6 / (2.0 * nu2), 20.0);
    let mut w = drop(10.0);
    let (f, v, t_h, pair) = w.impact_time_fraction().unwrap();
    println!(
        "10 m/s: {pair} at {v} m/s: t_H {t_h:.4e} s (analytic: on the floor {t_wall:.4e}, pair {t_pair:.4e}), \
         dt/t_H {f:.3}, dt {:.4e} s",
        w.dt()
    );
    assert!(pair.contains("soil"), "{pair}");
    assert!(rel(t_h, t_wall) < 0.002 && rel(t_h, t_pair) < 0.002, "{t_h} vs {t_wall}, {t_pair}");
    assert!(f < fmu_dem::impact_time::MAX_DT_FRACTION_HERTZ && f > 0.2, "{f}");
    w.advance(2e-3).unwrap();
    assert!(w.particles().velocities()[0].z > 0.0, "the sphere did not rebound");

    let mut w = drop(40.0);
    let e = w.advance(2e-3).unwrap_err();
    let msg = e.to_string();
    println!("40 m/s: {msg}");
    assert!(matches!(e, fmu_dem::DemError::ImpactTimeStep { step: 1, .. }), "{msg}");
    assert!(msg.contains("soil") && msg.contains("80.000 m/s") && msg.contains("0.25"), "{msg}");
}
