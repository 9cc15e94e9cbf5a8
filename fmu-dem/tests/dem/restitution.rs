//! Normal sphere–plane impact with damping (Chung & Ooi 2011 test 3 inputs: Al oxide, R = 2.5 mm,
//! v = 3.9 m/s). With β = ln e/√(ln²e + π²) and the damper γ = 2√(5/6)|β|√(Sn m*) ∝ δ^{1/4}
//! (Tsuji et al. 1992), the rebound coefficient of a Hertz contact is velocity independent:
//!
//! * with tension allowed (EDEM/LIGGGHTS default) the damper pulls at the end of the contact and
//!   the measured coefficient equals the input e (measured 0.1999, 0.4999, 0.8000 for e = 0.2,
//!   0.5, 0.8);
//! * without tension (this crate's default) the contact ends earlier, when the damped force
//!   reaches zero, so less energy is dissipated and the rebound is higher (measured 0.325,
//!   0.550, 0.808), the trend Thornton et al. (2013) report.
//!
//! The bands below bracket the measured values.

use fmu_dem::{InteractionPair, Material, ParticleSpec, TimeStep, Wall, WorldBuilder};

fn rebound(e: f64, allow_tension: bool) -> f64 {
    let r = 0.0025;
    let v = 3.9;
    let mat = Material { density: 4000.0, youngs_modulus: 380e9, poisson: 0.23 };
    let mut b = WorldBuilder::new();
    let id = b.add_material("ball", mat).unwrap();
    b.set_interaction(id, id, InteractionPair { restitution: e, friction: 0.0, rolling_friction: 0.0 }).unwrap();
    b.add_wall(Wall::plane("floor", [0.0; 3], [0.0, 0.0, 1.0], id).unwrap());
    let mut p = ParticleSpec::at_rest([0.0, 0.0, r + 1e-8], r, id);
    p.vel = [0.0, 0.0, -v];
    b.add_particle(p);
    // t_c ≈ 7.6 µs here: about 1900 steps per contact.
    let dt = 4e-9;
    b.time_step(TimeStep::Absolute(dt)).gravity([0.0; 3]).allow_tension(allow_tension);
    let mut w = b.build().unwrap();
    // Run until the sphere has left the wall (no overlap, moving up) and a margin after.
    w.advance(6000.0 * dt).unwrap();
    let p = w.particles();
    assert!(p.positions()[0].z > r, "still in contact");
    p.velocities()[0].z / v
}

#[test]
fn restitution_e05_in_documented_band() {
    let with_tension = rebound(0.5, true);
    let no_tension = rebound(0.5, false);
    println!("e_in = 0.5: e_out with tension {with_tension:.4}, without tension {no_tension:.4}");
    for e in [0.2, 0.8] {
        println!("e_in = {e}: e_out with tension {:.4}, without tension {:.4}", rebound(e, true), rebound(e, false));
    }
    assert!((with_tension - 0.5).abs() < 0.01, "{with_tension}");
    assert!((0.54..0.56).contains(&no_tension), "{no_tension}");
    assert!(no_tension > with_tension);
    // Elastic limit.
    assert!((rebound(1.0, false) - 1.0).abs() < 1e-3);
}
