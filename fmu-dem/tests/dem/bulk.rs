//! Bulk behaviour: the angle of repose of cohesionless spheres poured on a rough plate rises
//! with sliding and with rolling friction (Zhou et al. 2002, Powder Technol. 125:45 report the
//! same trends; the `repose` example prints the full grid), and mass, linear and angular
//! momentum are conserved among colliding spheres and clumps without gravity or walls, and mass
//! in a closed box.

use fmu_dem::clump::library;
use fmu_dem::repose::{run, ReposeCase};
use fmu_dem::rng::SplitMix64;
use fmu_dem::{ClumpPlacement, InteractionPair, Material, ParticleSpec, TimeStep, WorldBuilder};
use nalgebra::Vector3;

#[test]
fn angle_of_repose_rises_with_sliding_and_rolling_friction() {
    let case = |mu: f64, mu_r: f64| {
        let r = run(&ReposeCase { count: 500, friction: mu, rolling_friction: mu_r, ..ReposeCase::default() }).unwrap();
        println!("repose: mu = {mu}, mu_r = {mu_r}: {:.1} deg, {} on the plate", r.angle_deg, r.on_plate);
        r.angle_deg
    };
    let a = case(0.2, 0.0);
    let b = case(0.5, 0.0);
    let c = case(0.5, 0.2);
    assert!(a + 5.0 < b, "sliding friction: {a} -> {b}");
    assert!(b + 5.0 < c, "rolling friction: {b} -> {c}");
    assert!(c < 60.0);
}

fn angular_momentum(w: &fmu_dem::World) -> Vector3<f64> {
    let p = w.particles();
    let mut l = Vector3::zeros();
    for i in 0..p.len() {
        if p.clumps()[i] == u32::MAX {
            l += p.positions()[i].cross(&(p.velocities()[i] * p.masses()[i]))
                + p.angular_velocities()[i] * p.inertias()[i];
        }
    }
    for c in 0..w.clumps().len() {
        let s = w.clumps().state(c);
        l += s.pos.cross(&(s.vel * s.mass)) + s.ang_mom;
    }
    l
}

fn cloud(walls: bool) -> fmu_dem::World {
    let mat = Material { density: 2500.0, youngs_modulus: 5e6, poisson: 0.3 };
    let mut b = WorldBuilder::new();
    let m = b.add_material("soil", mat).unwrap();
    b.set_interaction(m, m, InteractionPair { restitution: 0.6, friction: 0.5, rolling_friction: 0.0 }).unwrap();
    let sh = b.add_shape("clod", &library("soil_3_triangle").unwrap(), m).unwrap();
    let mut rng = SplitMix64::new(4);
    // Bodies on a 5 x 5 x 4 lattice, 25 mm apart, moving towards the centre with noise.
    let mut k = 0;
    for ix in 0..5 {
        for iy in 0..5 {
            for iz in 0..4 {
                let x = Vector3::new(ix as f64 - 2.0, iy as f64 - 2.0, iz as f64 - 1.5) * 0.025;
                let v = -x * 8.0 + Vector3::new(rng.uniform_in(-0.1, 0.1), rng.uniform_in(-0.1, 0.1), 0.0);
                if k % 2 == 0 {
                    b.add_particle(ParticleSpec {
                        pos: x.into(),
                        vel: v.into(),
                        omega: [0.0, 5.0, 0.0],
                        radius: 0.006,
                        material: m,
                    });
                } else {
                    b.add_clump(ClumpPlacement {
                        shape: sh,
                        scale: 0.5,
                        pos: x.into(),
                        quat: [1.0, 0.0, 0.0, 0.0],
                        vel: v.into(),
                        omega: [2.0, 0.0, -3.0],
                    });
                }
                k += 1;
            }
        }
    }
    if walls {
        b.add_container([-0.08, -0.08, -0.08], [0.08, 0.08, 0.08], m).unwrap();
    }
    b.gravity([0.0; 3]).time_step(TimeStep::FractionOfRayleigh(0.2));
    b.build().unwrap()
}

#[test]
fn colliding_spheres_and_clumps_conserve_mass_and_momentum() {
    let mut w = cloud(false);
    let m0 = w.total_mass();
    let p0 = Vector3::from(w.momentum());
    let l0 = angular_momentum(&w);
    let scale: f64 = w.particles().velocities().iter().zip(w.particles().masses()).map(|(v, m)| v.norm() * m).sum();
    let n0 = w.body_count();
    let mut touched = 0;
    for _ in 0..30 {
        w.advance(0.005).unwrap();
        touched = touched.max(w.contact_count().0);
        let p = Vector3::from(w.momentum());
        let l = angular_momentum(&w);
        assert!((p - p0).norm() < 1e-13 * scale, "momentum drift {:e} (scale {scale:e})", (p - p0).norm());
        assert!((l - l0).norm() < 1e-12 * scale * 0.1, "angular momentum drift {:e}", (l - l0).norm());
    }
    println!(
        "cloud: {n0} bodies, up to {touched} contacts, |dP| = {:e}, |dL| = {:e} (scale {scale:e})",
        (Vector3::from(w.momentum()) - p0).norm(),
        (angular_momentum(&w) - l0).norm()
    );
    assert!(touched > 20, "the bodies must collide: {touched}");
    assert_eq!(w.body_count(), n0);
    assert!((w.total_mass() - m0).abs() < 1e-14 * m0);
}

#[test]
fn closed_box_keeps_its_mass_and_loses_energy() {
    let mut w = cloud(true);
    let m0 = w.total_mass();
    let n0 = w.body_count();
    let mut e_prev = w.kinetic_energy();
    for _ in 0..10 {
        w.advance(0.02).unwrap();
        let e = w.kinetic_energy();
        assert!(e <= e_prev * (1.0 + 1e-9), "kinetic energy rose without gravity: {e_prev} -> {e}");
        e_prev = e;
    }
    assert_eq!(w.body_count(), n0);
    assert_eq!(w.removed_count(), 0);
    assert!((w.total_mass() - m0).abs() < 1e-14 * m0);
}
