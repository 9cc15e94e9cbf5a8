//! Scenario parsing and validation errors name the field; parameter overrides; time-step
//! refusal; blow-up detection; removal of particles leaving the domain; advance bookkeeping.

use fmu_dem::{DemError, InteractionPair, Material, MaterialId, ParticleSpec, Scenario, TimeStep, World, WorldBuilder};

use crate::common::small_bed_toml;

fn err(toml: &str) -> String {
    Scenario::from_toml_str(toml).unwrap_err().to_string()
}

#[test]
fn malformed_toml_names_the_field() {
    let ok = small_bed_toml(100);
    Scenario::from_toml_str(&ok).unwrap();
    let e = err(&ok.replace("poisson = 0.3\n\n[tool]", "poisson = 0.3\ncolour = 1\n\n[tool]"));
    assert!(e.contains("unknown field `colour`"), "{e}");
    let e = err(&ok.replace("radius = 0.005", "radius = -0.005"));
    assert!(e.contains("bed.radius"), "{e}");
    let e = err(&ok.replace("[soil_soil]\nrestitution = 0.5", "[soil_soil]\nrestitution = 1.5"));
    assert!(e.contains("soil_soil.restitution"), "{e}");
    let e = err(&ok.replace("count = 100", "count = 100\nfill_height = 0.05"));
    assert!(e.contains("bed.count") && e.contains("fill_height"), "{e}");
    let e = err(&ok
        .replace("position = [0.05, 0.05, 0.17]", "position = [0.05, 0.05, 0.17]\nquaternion = [1.0, 1.0, 0.0, 0.0]"));
    assert!(e.contains("plate.quaternion"), "{e}");
    let e = err(&ok.replace("type = \"box\"", "type = \"sphere\""));
    assert!(e.contains("sphere"), "{e}");
    let e = err(&ok.replace("youngs_modulus = 5.0e6", "youngs_modulus = 0.0"));
    assert!(e.contains("soil.youngs_modulus"), "{e}");
    let e = err(&ok.replace("name = \"roller\"", "name = \"plate\""));
    assert!(e.contains("duplicate"), "{e}");
    let e = Scenario::from_file("/nonexistent/scenario.toml").unwrap_err().to_string();
    assert!(e.contains("/nonexistent/scenario.toml"), "{e}");
    // Round trip through TOML.
    let s = Scenario::from_toml_str(&ok).unwrap();
    assert_eq!(Scenario::from_toml_str(&s.to_toml_string().unwrap()).unwrap(), s);
}

#[test]
fn parameters_can_be_listed_and_overridden() {
    let mut s = Scenario::from_toml_str(&small_bed_toml(100)).unwrap();
    let names: Vec<String> = s.param_names().into_iter().map(|p| p.name).collect();
    for n in [
        "soil.youngs_modulus",
        "soil.poisson",
        "soil_soil.friction",
        "soil_tool.restitution",
        "soil_wall.rolling_friction",
        "bed.radius",
        "simulation.dt_fraction_of_rayleigh",
        "simulation.gravity",
    ] {
        assert!(names.iter().any(|x| x == n), "{n} missing from {names:?}");
    }
    s.set_param("soil.youngs_modulus", 1e7).unwrap();
    assert_eq!(s.soil.youngs_modulus, 1e7);
    assert_eq!(s.param("soil.youngs_modulus").unwrap(), 1e7);
    let e = s.set_param("soil.youngs_modulus", -1.0).unwrap_err().to_string();
    assert!(e.contains("soil.youngs_modulus"), "{e}");
    assert_eq!(s.soil.youngs_modulus, 1e7);
    assert!(matches!(s.set_param("soil.colour", 1.0), Err(DemError::UnknownParameter(_))));
    assert!(s.set_param("soil_soil.restitution", 1.2).is_err());
    s.set_param("simulation.dt", 2e-5).unwrap();
    assert_eq!(s.simulation.dt, Some(2e-5));
    assert_eq!(s.simulation.dt_fraction_of_rayleigh, None);
    let info = s.param_names().into_iter().find(|p| p.name == "soil.poisson").unwrap();
    assert_eq!((info.min, info.max, info.max_exclusive, info.unit.as_str()), (0.0, 0.5, true, "1"));
    // Tools with their own material add parameters.
    let t = small_bed_toml(100).replace(
        "position = [0.05, 0.05, 0.12]",
        "position = [0.05, 0.05, 0.12]\ninteraction = { restitution = 0.3, friction = 0.6 }",
    );
    let mut s = Scenario::from_toml_str(&t).unwrap();
    s.set_param("roller.interaction.friction", 0.7).unwrap();
    let w = World::new(&s).unwrap();
    let id = w.materials().find("roller").unwrap();
    let soil = w.materials().find("soil").unwrap();
    assert_eq!(w.materials().coeffs(soil.0, id.0).unwrap().friction, 0.7);
}

#[test]
fn too_large_time_step_is_refused_with_numbers() {
    let t = small_bed_toml(100).replace("dt_fraction_of_rayleigh = 0.2", "dt = 5e-4");
    let e = World::new(&Scenario::from_toml_str(&t).unwrap()).unwrap_err();
    let msg = e.to_string();
    assert!(matches!(e, DemError::TimeStepTooLarge { .. }), "{msg}");
    assert!(msg.contains("Rayleigh") && msg.contains("5.0000e-4"), "{msg}");
    let w = World::new(&Scenario::from_toml_str(&small_bed_toml(100)).unwrap()).unwrap();
    // T_R of the smallest particle (r >= 4.5 mm) with E = 5 MPa is ~0.55 ms.
    assert!((w.dt() / w.rayleigh_time() - 0.2).abs() < 1e-12);
    assert!(w.rayleigh_time() > 5e-4 && w.rayleigh_time() < 6.2e-4, "{}", w.rayleigh_time());
}

/// A builder with one soil material (E 5 MPa, e 0.5, μ 0.5) and that material.
fn soil_builder() -> (WorldBuilder, MaterialId) {
    let mut b = WorldBuilder::new();
    let m = b.add_material("soil", Material { density: 2500.0, youngs_modulus: 5e6, poisson: 0.3 }).unwrap();
    b.set_interaction(m, m, InteractionPair { restitution: 0.5, friction: 0.5, rolling_friction: 0.0 }).unwrap();
    (b, m)
}

fn one_ball(vel: [f64; 3], max_speed: f64) -> World {
    let (mut b, m) = soil_builder();
    let mut p = ParticleSpec::at_rest([0.0, 0.0, 0.0], 0.005, m);
    p.vel = vel;
    b.add_particle(p);
    b.max_speed(max_speed).domain(fmu_dem::Aabb::new([-1.0; 3], [1.0; 3])).time_step(TimeStep::Absolute(1e-5));
    b.build().unwrap()
}

#[test]
fn blow_up_is_detected_with_step_and_particle() {
    let mut w = one_ball([0.0, 0.0, 0.0], 0.05);
    // Gravity accelerates it beyond 0.05 m/s after ~5 ms.
    let e = w.advance(0.01).unwrap_err();
    let msg = e.to_string();
    assert!(matches!(e, DemError::SpeedLimit { particle: 0, .. }), "{msg}");
    assert!(msg.contains("step") && msg.contains("particle id 0"), "{msg}");
    // Where it is and what it touches: a free ball in the air, nothing.
    assert!(
        msg.contains("at x = [0.0000, 0.0000, -0.0") && msg.contains("radius 0.0050 m; touching 0 particles"),
        "{msg}"
    );
}

#[test]
fn a_blow_up_names_the_bodies_and_particles_the_particle_touches() {
    // Two balls pressed 40 % into each other on a floor, with a low speed bound: the first to
    // exceed it names the floor and the other ball.
    let (mut b, m) = soil_builder();
    b.add_particle(ParticleSpec::at_rest([0.0, 0.0, 0.0049], 0.005, m));
    b.add_particle(ParticleSpec::at_rest([0.006, 0.0, 0.0049], 0.005, m));
    b.add_wall(fmu_dem::Wall::plane("floor", [0.0, 0.0, 0.0], [0.0, 0.0, 1.0], m).unwrap());
    b.max_speed(0.5).domain(fmu_dem::Aabb::new([-1.0; 3], [1.0; 3])).time_step(TimeStep::Absolute(1e-6));
    let mut w = b.build().unwrap();
    let msg = w.advance(1e-3).unwrap_err().to_string();
    assert!(msg.contains("touching wall floor, 1 particle)"), "{msg}");
}

#[test]
fn particles_leaving_the_domain_are_removed_and_counted() {
    let mut w = one_ball([0.0, 0.0, 30.0], 50.0);
    w.advance(0.1).unwrap();
    assert_eq!(w.particle_count(), 0);
    assert_eq!(w.removed_count(), 1);
    assert_eq!(w.kinetic_energy(), 0.0);
}

#[test]
fn advance_ends_exactly_and_validates_inputs() {
    let mut w = one_ball([0.0; 3], 50.0);
    let r = w.advance(1e-3).unwrap();
    assert_eq!(r.substeps, 100);
    let r = w.advance(1.05e-4).unwrap();
    assert_eq!(r.substeps, 11);
    assert!(r.dt <= 1e-5);
    assert_eq!(w.time(), 1e-3 + 1.05e-4);
    assert!(w.advance(0.0).is_err());
    assert!(w.advance(f64::NAN).is_err());
    assert!(matches!(
        w.set_tool_motion(0, [0.0; 3], [1.0, 0.0, 0.0, 0.0], [0.0; 3], [0.0; 3]),
        Err(DemError::UnknownTool { .. })
    ));
    let mut w = World::new(&Scenario::from_toml_str(&small_bed_toml(50)).unwrap()).unwrap();
    let p = w.tool_index("plate").unwrap();
    let e = w.set_tool_motion(p, [0.0; 3], [0.5, 0.0, 0.0, 0.0], [0.0; 3], [0.0; 3]).unwrap_err().to_string();
    assert!(e.contains("plate") && e.contains("quat"), "{e}");
    let e = w
        .set_tool_motion(p, [0.0; 3], [1.0, 0.0, 0.0, 0.0], [f64::INFINITY, 0.0, 0.0], [0.0; 3])
        .unwrap_err()
        .to_string();
    assert!(e.contains("vel"), "{e}");
}
