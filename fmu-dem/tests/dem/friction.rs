//! Sliding and rolling of a solid sphere on a plane. Sliding with μs: the sphere decelerates at
//! μ g and spins up until rolling starts at v = 5/7 v0 (t = 2 v0/(7 μ g)). Rolling with CDT
//! rolling friction μr: a = −(5/7) μr g (dem-benchmarks/README.md).

use fmu_dem::{InteractionPair, Material, ParticleSpec, TimeStep, Wall, WorldBuilder};

const R: f64 = 0.01;
const G: f64 = 9.81;

fn sphere_on_floor(mu: f64, mu_r: f64, vel: [f64; 3], omega: [f64; 3]) -> fmu_dem::World {
    let mat = Material { density: 2500.0, youngs_modulus: 5e7, poisson: 0.3 };
    let mut b = WorldBuilder::new();
    let id = b.add_material("ball", mat).unwrap();
    b.set_interaction(id, id, InteractionPair { restitution: 0.5, friction: mu, rolling_friction: mu_r }).unwrap();
    b.add_wall(Wall::plane("floor", [0.0; 3], [0.0, 0.0, 1.0], id).unwrap());
    // Start at the static overlap mg = (4/3) E* √R δ^{3/2} to avoid a bounce.
    let m = mat.density * 4.0 / 3.0 * std::f64::consts::PI * R.powi(3);
    let e_star = 1.0 / (2.0 * (1.0 - mat.poisson * mat.poisson) / mat.youngs_modulus);
    let d0 = (m * G / (4.0 / 3.0 * e_star * R.sqrt())).powf(2.0 / 3.0);
    let mut p = ParticleSpec::at_rest([0.0, 0.0, R - d0], R, id);
    p.vel = vel;
    p.omega = omega;
    b.add_particle(p);
    b.time_step(TimeStep::FractionOfRayleigh(0.05)).gravity([0.0, 0.0, -G]);
    b.build().unwrap()
}

#[test]
fn sliding_sphere_decelerates_at_mu_g_then_rolls_at_five_sevenths() {
    let (mu, v0) = (0.3, 1.0);
    let mut w = sphere_on_floor(mu, 0.0, [v0, 0.0, 0.0], [0.0; 3]);
    let t_roll = 2.0 * v0 / (7.0 * mu * G);
    // Mid-slide: v = v0 − μ g t.
    let t1 = 0.5 * t_roll;
    w.advance(t1).unwrap();
    let v1 = w.particles().velocities()[0].x;
    let expect1 = v0 - mu * G * t1;
    println!("sliding: v({t1:.4} s) = {v1:.5} m/s, analytic {expect1:.5}");
    assert!((v1 - expect1).abs() / expect1 < 0.01);
    // Well after rolling sets in.
    w.advance(2.0 * t_roll).unwrap();
    let p = w.particles();
    let v2 = p.velocities()[0].x;
    let wy = p.angular_velocities()[0].y;
    println!("rolling: v = {v2:.5} m/s (5/7 v0 = {:.5}), omega*R = {:.5}", 5.0 / 7.0 * v0, wy * R);
    assert!((v2 - 5.0 / 7.0 * v0).abs() / (5.0 / 7.0 * v0) < 0.01);
    assert!((wy * R - v2).abs() / v2 < 0.01);
}

#[test]
fn rolling_friction_cdt_decelerates_at_five_sevenths_mu_r_g() {
    let (mu_r, v0) = (0.05, 0.5);
    let mut w = sphere_on_floor(0.5, mu_r, [v0, 0.0, 0.0], [0.0, v0 / R, 0.0]);
    let t = 0.4;
    w.advance(t).unwrap();
    let v = w.particles().velocities()[0].x;
    let expect = v0 - 5.0 / 7.0 * mu_r * G * t;
    println!("rolling friction: v({t} s) = {v:.5} m/s, analytic {expect:.5}");
    assert!((v - expect).abs() / expect < 0.02);
}
