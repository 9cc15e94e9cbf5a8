//! The cone penetrometer tip (ASABE S313 cone as a mesh): a single elastic sphere (e = 1, no
//! friction) driven against the middle of a lateral face of the polygonal cone gives the Hertz
//! sphere–plane peak force, directed along the face normal, whose axial share is fixed by the
//! cone geometry: for the equal-area n-gon of base area A the face apothem is
//! a = √(A / (n tan(π/n))), so F_z / F = a / √(a² + h²) with h = (D/2)/tan 15°. The cone probe of
//! the virtual penetrometer on a settled bed reads a resistance rising with depth, and its
//! configuration errors name the field.

use fmu_dem::geometry::PenetrometerCone;
use fmu_dem::measure::penetrometer::{self, PenetrometerSpec, Tip};
use fmu_dem::{InteractionPair, Material, ParticleSpec, Scenario, TimeStep, Tool, ToolShape, World, WorldBuilder};

use crate::common::{hertz_impact, rel, small_bed_toml};

#[test]
fn sphere_on_a_cone_face_gives_the_hertz_force_with_the_cone_axial_share() {
    let soil = Material { density: 2500.0, youngs_modulus: 1e7, poisson: 0.3 };
    let steel = Material { density: 7850.0, youngs_modulus: 2e11, poisson: 0.3 };
    let mut b = WorldBuilder::new();
    let ms = b.add_material("soil", soil).unwrap();
    let mt = b.add_material("tool", steel).unwrap();
    let elastic = InteractionPair { restitution: 1.0, friction: 0.0, rolling_friction: 0.0 };
    b.set_interaction(ms, mt, elastic).unwrap();
    b.set_interaction(ms, ms, elastic).unwrap();
    let cone = PenetrometerCone::default();
    let (n, h, area) = (cone.segments as f64, cone.cone_height(), cone.base_area());
    // Tip at the origin, axis +z (local y turned up by +90° about x).
    let s = std::f64::consts::FRAC_1_SQRT_2;
    let shape = ToolShape::PenetrometerCone(cone.clone());
    b.add_tool(Tool::new("cone", shape, mt, [0.0, 0.0, 0.0], [s, s, 0.0, 0.0]).unwrap());
    // Face between the first two base-ring vertices: world azimuth −π/n.
    let apothem = (area / (n * (std::f64::consts::PI / n).tan())).sqrt();
    let phi = -std::f64::consts::PI / n;
    let len = apothem.hypot(h);
    let normal = [h * phi.cos() / len, h * phi.sin() / len, -apothem / len];
    let (r, v, gap) = (0.003, 0.5, 1e-5);
    let on_face = [0.5 * apothem * phi.cos(), 0.5 * apothem * phi.sin(), 0.5 * h];
    let mut p = ParticleSpec::at_rest(std::array::from_fn(|k| on_face[k] + (r + gap) * normal[k]), r, ms);
    p.vel = std::array::from_fn(|k| -v * normal[k]);
    b.add_particle(p);
    b.time_step(TimeStep::Absolute(1e-6)).gravity([0.0; 3]);
    let mut w = b.build().unwrap();
    let mut peak = [0.0f64; 3];
    for _ in 0..2000 {
        w.advance(1e-6).unwrap();
        let f = w.tools()[0].loads().force_inst;
        if f.iter().map(|x| x * x).sum::<f64>() > peak.iter().map(|x| x * x).sum::<f64>() {
            peak = f;
        }
    }
    let e_star = 1.0 / ((1.0 - 0.09) / 1e7 + (1.0 - 0.09) / 2e11);
    let m = 2500.0 * 4.0 / 3.0 * std::f64::consts::PI * r.powi(3);
    let (_, f_hertz, _) = hertz_impact(m, r, e_star, v);
    let f = peak.iter().map(|x| x * x).sum::<f64>().sqrt();
    let axial_share = apothem / len;
    println!(
        "cone face: Hertz F_max {f_hertz:.4} N, measured {f:.4} N; axial F_z {:.4} N vs {:.4} N (share {axial_share:.4})",
        peak[2],
        f_hertz * axial_share
    );
    assert!(rel(f, f_hertz) < 0.005, "{f} vs {f_hertz}");
    // The sphere pushes the cone into it (along −n): upward, by the face's share.
    let along: f64 = (0..3).map(|k| -peak[k] * normal[k]).sum::<f64>() / f;
    assert!(along > 0.9999, "force direction off the face normal: cos = {along}");
    assert!(rel(peak[2], f_hertz * axial_share) < 0.005, "{} vs {}", peak[2], f_hertz * axial_share);
}

fn deep_bed() -> World {
    // The small bin of the other tests, deeper and without its parked tools.
    let toml = small_bed_toml(1100).replace("size = [0.1, 0.1, 0.2]", "size = [0.1, 0.1, 0.25]");
    let toml = &toml[..toml.find("[[tools]]").unwrap()];
    let s = Scenario::from_toml_str(toml).unwrap();
    let mut w = World::new(&s).unwrap();
    w.settle(1.5).unwrap();
    w
}

#[test]
fn cone_probe_resistance_rises_with_depth_in_a_settled_bed() {
    // The small ASABE cone (12.83 mm, 130 mm²), readings to 25 mm below its base.
    let spec = PenetrometerSpec {
        points: vec![[0.05, 0.05]],
        tip: Tip::Cone,
        base_diameter: 0.01283,
        cone_angle_deg: 30.0,
        shaft_diameter: Some(0.00953),
        max_depth: 0.025,
        depth_step: 0.005,
        speed: 0.05,
        cvsc_depth: 0.02,
        time: None,
    };
    let w = deep_bed();
    let p = penetrometer::measure(&w, &spec).unwrap();
    let c = &p.curves[0];
    let kpa: Vec<String> = c.resistance.iter().map(|q| format!("{:.2}", q / 1e3)).collect();
    println!("cone probe: surface {:.4} m, q [kPa] at base depth 5..25 mm: {}", c.surface, kpa.join(" "));
    assert_eq!(c.depth.len(), 5);
    assert!(c.resistance.iter().all(|q| q.is_finite()));
    let (shallow, deep) = ((c.resistance[0] + c.resistance[1]) / 2.0, (c.resistance[3] + c.resistance[4]) / 2.0);
    assert!(deep > shallow && deep > 0.0, "resistance must rise with depth: {shallow} -> {deep}");
    // The cone tip runs 1.87 D below the reading depth: the floor clearance counts it.
    let e = penetrometer::measure(&w, &PenetrometerSpec { max_depth: c.surface - 0.03, ..spec.clone() })
        .unwrap_err()
        .to_string();
    assert!(e.contains("measure.penetrometer.max_depth") && e.contains("tip"), "{e}");
}

#[test]
fn cone_configuration_is_read_and_bad_values_are_named() {
    let parse = |extra: &str| {
        toml::from_str::<PenetrometerSpec>(&format!("points = [[0.05, 0.05]]\n{extra}"))
            .map_err(|e| e.to_string())
            .and_then(|s| s.validate().map(|()| s).map_err(|e| e.to_string()))
    };
    let s = parse("tip = \"cone\"").unwrap();
    assert_eq!(s.tip, Tip::Cone);
    assert!((0.25 * std::f64::consts::PI * s.base_diameter.powi(2) * 1e6 - 323.0).abs() < 0.5);
    assert!((s.cone(0.1).shaft_diameter - 0.01588).abs() < 1e-12);
    assert_eq!(parse("").unwrap().tip, Tip::Flat);
    assert!(parse("tip = \"round\"").unwrap_err().contains("round"));
    assert!(parse("tip = \"cone\"\ncone_angle_deg = 0.0").unwrap_err().contains("measure.penetrometer.cone_angle_deg"));
    assert!(parse("tip = \"cone\"\nshaft_diameter = 0.03")
        .unwrap_err()
        .contains("measure.penetrometer.shaft_diameter"));
}
