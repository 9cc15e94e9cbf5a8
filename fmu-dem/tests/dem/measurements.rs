//! Measurements (measure/): zone mass and count against a hand-placed particle set (exact),
//! the CV formula over zones, tracked-particle displacement and depth after a prescribed push,
//! the virtual penetrometer on a settled bed (resistance rises with depth and with the bed's
//! weight), and the FMU outputs and CSV files of a `[measure]` table.

use fmu_core::Unit;
use fmu_dem::fmu::DemUnit;
use fmu_dem::measure::penetrometer::{self, PenetrometerSpec, Tip};
use fmu_dem::measure::zones::{mean_cv, zone_mass_count};
use fmu_dem::measure::{MeasureSpec, Recorder};
use fmu_dem::{Aabb, InteractionPair, Material, ParticleSpec, Scenario, TimeStep, World, WorldBuilder};

use crate::common::small_bed_toml;

fn loose(specs: &[ParticleSpec], g: [f64; 3]) -> World {
    let mut b = WorldBuilder::new();
    let m = b.add_material("soil", Material { density: 2000.0, youngs_modulus: 1e7, poisson: 0.3 }).unwrap();
    b.set_interaction(m, m, InteractionPair { restitution: 0.5, friction: 0.5, rolling_friction: 0.0 }).unwrap();
    for s in specs {
        let mut s = *s;
        s.material = m;
        b.add_particle(s);
    }
    b.time_step(TimeStep::Absolute(1e-5)).gravity(g);
    b.build().unwrap()
}

#[test]
fn zone_mass_and_count_of_hand_placed_particles_and_cv() {
    // Zone k (x in [k, k+1) × 0.1 m) holds k + 1 spheres of radius 4 mm; one sphere on the
    // boundary x = 0.1 counts in both zones 0 and 1 (boundaries are inclusive).
    let r = 0.004;
    let mut specs = Vec::new();
    for k in 0..3 {
        for j in 0..=k {
            specs.push(ParticleSpec::at_rest(
                [0.1 * k as f64 + 0.02 + 0.012 * j as f64, 0.05, 0.05],
                r,
                fmu_dem::MaterialId(0),
            ));
        }
    }
    specs.push(ParticleSpec::at_rest([0.1, 0.05, 0.08], r, fmu_dem::MaterialId(0)));
    let w = loose(&specs, [0.0; 3]);
    let m = 2000.0 * 4.0 / 3.0 * std::f64::consts::PI * r.powi(3);
    let zone = |k: usize| Aabb::new([0.1 * k as f64, 0.0, 0.0], [0.1 * (k + 1) as f64, 0.1, 0.1]);
    let got: Vec<(f64, usize)> = (0..3).map(|k| zone_mass_count(&w, &zone(k), None)).collect();
    assert_eq!(got[0], (m + m, 2));
    assert_eq!(got[1], (m + m + m, 3));
    assert_eq!(got[2], (m + m + m, 3));
    assert_eq!(zone_mass_count(&w, &Aabb::new([0.5, 0.0, 0.0], [0.6, 0.1, 0.1]), None), (0.0, 0));
    // CV of (2m, 3m, 3m): mean 8m/3, S = √((4/9 + 1/9 + 1/9)/2) m = m/√3.
    let (mean, cv) = mean_cv(&got.iter().map(|g| g.0).collect::<Vec<_>>());
    assert!((mean - 8.0 * m / 3.0).abs() < 1e-15);
    let expect = 100.0 * (1.0 / 3f64.sqrt()) / (8.0 / 3.0);
    assert!((cv - expect).abs() < 1e-9, "{cv} vs {expect}");
}

#[test]
fn tracked_particle_displacement_and_depth_after_a_push() {
    let r = 0.004;
    let v = [0.2, -0.1, 0.05];
    // A tracked seed with a particle 30 mm above it, both pushed with the same velocity.
    let mut a = ParticleSpec::at_rest([0.0, 0.0, 0.0], r, fmu_dem::MaterialId(0));
    a.vel = v;
    let mut b = ParticleSpec::at_rest([0.002, 0.0, 0.03], r, fmu_dem::MaterialId(0));
    b.vel = v;
    let mut w = loose(&[a, b], [0.0; 3]);
    let spec: MeasureSpec = toml::from_str("[[tracked]]\nname = \"seed\"\nposition = [0.001, 0.0, -0.002]").unwrap();
    let rec = Recorder::new(&spec, &w).unwrap();
    assert_eq!(rec.tracked()[0].id, 0);
    assert!((rec.tracked()[0].initial_depth - (0.03 + r)).abs() < 1e-15);
    let n = 500;
    for _ in 0..n {
        w.advance(1e-5).unwrap();
    }
    let vals = rec.values(&w);
    assert_eq!(vals.len(), fmu_dem::measure::recorder::output_names(&spec, &[]).len());
    // Outputs: peak speed, bonds intact, broken, x, y, z, dx, dy, dz, depth (no tools).
    let vals = &vals[2..];
    let t = n as f64 * 1e-5;
    for k in 0..3 {
        assert!((vals[4 + k] - v[k] * t).abs() < 1e-12, "axis {k}: {} vs {}", vals[4 + k], v[k] * t);
        assert!((vals[1 + k] - v[k] * t).abs() < 1e-12);
    }
    assert!((vals[7] - (0.03 + r)).abs() < 1e-12, "depth {}", vals[7]);
    assert!(vals[8].abs() < 1e-12, "depth change {}", vals[8]);
}

#[test]
fn tracked_seed_is_picked_among_its_shape_and_its_own_spheres_are_not_its_cover() {
    // A free soil sphere at the origin, and a two-sphere "seed" clump 20 mm away along x. The
    // point (5 mm, 0, 0) is nearest the soil sphere; with `shape` the seed's nearer member
    // (centre x = 18 mm, id 1: the clump's members follow the free sphere) is picked. With a
    // 10 mm column only the seed's other member is near it, which is not a cover: depth 0.
    let mut b = WorldBuilder::new();
    let m = b.add_material("soil", Material { density: 2000.0, youngs_modulus: 1e7, poisson: 0.3 }).unwrap();
    b.set_interaction(m, m, InteractionPair { restitution: 0.5, friction: 0.5, rolling_friction: 0.0 }).unwrap();
    b.add_particle(ParticleSpec::at_rest([0.0, 0.0, 0.0], 0.004, m));
    let two = [
        fmu_dem::ShapeSphere { offset: [-0.002, 0.0, 0.0], radius: 0.002 },
        fmu_dem::ShapeSphere { offset: [0.002, 0.0, 0.0], radius: 0.002 },
    ];
    let shape = b.add_shape("seed", &two, m).unwrap();
    b.add_clump(fmu_dem::ClumpPlacement {
        shape,
        scale: 1.0,
        pos: [0.02, 0.0, 0.0],
        quat: [1.0, 0.0, 0.0, 0.0],
        vel: [0.0; 3],
        omega: [0.0; 3],
    });
    b.time_step(TimeStep::Absolute(1e-5)).gravity([0.0; 3]);
    let w = b.build().unwrap();
    let any: MeasureSpec = toml::from_str("[[tracked]]\nname = \"s\"\nposition = [0.005, 0.0, 0.0]").unwrap();
    assert_eq!(Recorder::new(&any, &w).unwrap().tracked()[0].id, 0);
    let seed: MeasureSpec = toml::from_str(
        "tracked_column = 0.01\n[[tracked]]\nname = \"s\"\nposition = [0.005, 0.0, 0.0]\nshape = \"seed\"",
    )
    .unwrap();
    let rec = Recorder::new(&seed, &w).unwrap();
    let t = &rec.tracked()[0];
    assert_eq!(t.id, 1);
    assert!((t.initial[0] - 0.018).abs() < 1e-12, "picked member at x = {}", t.initial[0]);
    assert_eq!(t.initial_depth, 0.0, "the seed's own sphere counted as its cover");
    let bad: MeasureSpec =
        toml::from_str("[[tracked]]\nname = \"s\"\nposition = [0.0, 0.0, 0.0]\nshape = \"maize\"").unwrap();
    let e = Recorder::new(&bad, &w).unwrap_err().to_string();
    assert!(e.contains("measure.tracked[0].shape") && e.contains("maize"), "{e}");
    let col: Result<MeasureSpec, _> = toml::from_str("tracked_column = -1.0");
    assert!(col.unwrap().validate().unwrap_err().to_string().contains("measure.tracked_column"));
}

fn settled_bed(density: f64) -> World {
    let toml = small_bed_toml(500).replace("density = 2500.0", &format!("density = {density}"));
    let s = Scenario::from_toml_str(&toml).unwrap();
    let mut w = World::new(&s).unwrap();
    w.settle(1.0).unwrap();
    w
}

#[test]
fn penetrometer_resistance_rises_with_depth_and_bed_weight() {
    let spec = PenetrometerSpec {
        points: vec![[0.05, 0.05]],
        tip: Tip::Flat,
        base_diameter: 0.03,
        cone_angle_deg: 30.0,
        shaft_diameter: None,
        max_depth: 0.03,
        depth_step: 0.005,
        speed: 0.05,
        cvsc_depth: 0.02,
        time: None,
    };
    let light = penetrometer::measure(&settled_bed(1250.0), &spec).unwrap();
    let heavy = penetrometer::measure(&settled_bed(2500.0), &spec).unwrap();
    for (label, p) in [("1250 kg/m3", &light), ("2500 kg/m3", &heavy)] {
        let c = &p.curves[0];
        let kpa: Vec<String> = c.resistance.iter().map(|q| format!("{:.2}", q / 1e3)).collect();
        println!(
            "penetrometer, particle density {label}: surface {:.4} m, q [kPa] at 5..30 mm: {}",
            c.surface,
            kpa.join(" ")
        );
    }
    let q = &heavy.curves[0].resistance;
    let shallow = (q[0] + q[1]) / 2.0;
    let deep = (q[4] + q[5]) / 2.0;
    assert!(deep > shallow, "resistance must rise with depth: {shallow} -> {deep}");
    let sum = |p: &penetrometer::Penetration| p.curves[0].resistance.iter().sum::<f64>();
    assert!(sum(&heavy) > sum(&light), "a heavier bed must resist more");
    // One point: CV 0; the mean is the reading at cvsc_depth.
    assert_eq!(heavy.cvsc, 0.0);
    assert!((heavy.mean - heavy.curves[0].resistance[3]).abs() < 1e-9 * heavy.mean.abs());
    // A push that would end within two particle diameters of the floor is refused, not run.
    let surface = heavy.curves[0].surface;
    let deep = PenetrometerSpec { max_depth: surface - 0.01, ..spec };
    let e = penetrometer::measure(&settled_bed(2500.0), &deep).unwrap_err().to_string();
    assert!(e.contains("measure.penetrometer.max_depth") && e.contains("point 0") && e.contains("floor"), "{e}");
}

#[test]
fn fmu_measure_outputs_and_csv_files() {
    let dir = tempfile::tempdir().unwrap();
    let results = dir.path().join("results");
    let toml = format!(
        r#"{}
[measure]
results_dir = "{}"
[[measure.zones]]
name = "left"
min = [0.0, 0.0, 0.0]
max = [0.05, 0.1, 0.2]
[[measure.zones]]
name = "right"
min = [0.05, 0.0, 0.0]
max = [0.1, 0.1, 0.2]
[[measure.tracked]]
name = "seed"
position = [0.05, 0.05, 0.01]
[measure.surface_line]
start = [0.01, 0.05]
end = [0.09, 0.05]
points = 9
[measure.surface_grid]
region = [0.0, 0.0, 0.1, 0.1]
nx = 4
ny = 3
"#,
        small_bed_toml(150),
        results.display()
    );
    std::fs::write(dir.path().join("scenario.toml"), toml).unwrap();
    let mut u = DemUnit::load(dir.path()).unwrap();
    let vr = |u: &DemUnit, n: &str| u.variables().by_name(n).unwrap_or_else(|| panic!("no {n}")).vr;
    u.setup(0.0, Some(0.02)).unwrap();
    u.initialize().unwrap();
    u.do_step(0.0, 0.01).unwrap();
    u.do_step(0.01, 0.01).unwrap();
    let left = u.get_real(vr(&u, "zone.left.mass")).unwrap();
    let right = u.get_real(vr(&u, "zone.right.mass")).unwrap();
    let nl = u.get_real(vr(&u, "zone.left.count")).unwrap();
    let nr = u.get_real(vr(&u, "zone.right.count")).unwrap();
    assert!(left > 0.0 && right > 0.0 && nl + nr >= 150.0 - 1.0, "{nl} + {nr}");
    let (mean, cv) = mean_cv(&[left, right]);
    assert_eq!(u.get_real(vr(&u, "zones.mass_mean")).unwrap(), mean);
    assert_eq!(u.get_real(vr(&u, "zones.mass_cv")).unwrap(), cv);
    assert!(u.get_real(vr(&u, "tracked.seed.depth")).unwrap() >= 0.0);
    assert!(u.get_real(vr(&u, "dem.max_speed_peak")).unwrap() >= u.get_real(vr(&u, "dem.max_speed")).unwrap());
    let (fp, fm) = (u.get_real(vr(&u, "plate.force_peak")).unwrap(), u.get_real(vr(&u, "plate.force_mean")).unwrap());
    assert!(fp >= fm, "plate |F| peak {fp} mean {fm}");
    assert!(u.get_real(vr(&u, "roller.torque_peak")).unwrap() >= u.get_real(vr(&u, "roller.torque_mean")).unwrap());
    assert_eq!(u.get_real(vr(&u, "bonds.intact")).unwrap(), 0.0);
    for f in ["summary.csv", "zones.csv", "tracked.csv", "surface.csv", "tool_plate.csv", "tool_roller.csv"] {
        let text = std::fs::read_to_string(results.join(f)).unwrap_or_else(|e| panic!("{f}: {e}"));
        assert!(text.lines().count() >= 2, "{f}");
    }
    let summary = std::fs::read_to_string(results.join("summary.csv")).unwrap();
    assert!(summary.contains(&format!("zone.left.mass,{left},kg")), "{summary}");
    assert_eq!(std::fs::read_to_string(results.join("tool_plate.csv")).unwrap().lines().count(), 3);
    let grid = std::fs::read_to_string(results.join("surface_grid.csv")).unwrap();
    assert_eq!(grid.lines().count(), 1 + 12);
    // Every cell of the settled bed has a surface between the floor and the bed top.
    for l in grid.lines().skip(1) {
        let z: f64 = l.rsplit(',').next().unwrap().parse().unwrap();
        assert!(z > 0.0 && z < 0.06, "{l}");
    }
}

#[test]
fn bad_measure_entries_are_named() {
    let bad =
        |extra: &str| Scenario::from_toml_str(&format!("{}\n{extra}", small_bed_toml(10))).unwrap_err().to_string();
    let e = bad("[[measure.zones]]\nname = \"a\"\nmin = [0.0, 0.0, 0.0]\nmax = [0.0, 1.0, 1.0]");
    assert!(e.contains("measure.zones[0].max"), "{e}");
    let e = bad("[measure.penetrometer]\npoints = [[0.05, 0.05]]\nspeed = -1.0");
    assert!(e.contains("measure.penetrometer.speed"), "{e}");
    let e = bad("[measure]\nzone = []");
    assert!(e.contains("zone"), "{e}");
}

#[test]
fn zone_counts_a_clump_once_with_its_mass_at_its_centre() {
    // Two disjoint spheres of radius 4 mm, 20 mm apart, as one clump with its centre at
    // x = 0.05: a zone over x < 0.05 + 1 mm holds the whole clump (one particle, both spheres'
    // mass), though its second sphere lies outside; a zone over the second sphere only holds
    // nothing. A free sphere beside it counts as itself.
    let r = 0.004;
    let mut b = WorldBuilder::new();
    let m = b.add_material("soil", Material { density: 2000.0, youngs_modulus: 1e7, poisson: 0.3 }).unwrap();
    b.set_interaction(m, m, InteractionPair { restitution: 0.5, friction: 0.5, rolling_friction: 0.0 }).unwrap();
    let spheres = [
        fmu_dem::ShapeSphere { offset: [-0.01, 0.0, 0.0], radius: r },
        fmu_dem::ShapeSphere { offset: [0.01, 0.0, 0.0], radius: r },
    ];
    let sh = b.add_shape("pair", &spheres, m).unwrap();
    b.add_clump(fmu_dem::ClumpPlacement {
        shape: sh,
        scale: 1.0,
        pos: [0.05, 0.05, 0.05],
        quat: [1.0, 0.0, 0.0, 0.0],
        vel: [0.0; 3],
        omega: [0.0; 3],
    });
    b.add_particle(ParticleSpec::at_rest([0.02, 0.05, 0.05], r, m));
    b.time_step(TimeStep::Absolute(1e-5)).gravity([0.0; 3]);
    let w = b.build().unwrap();
    let ms = 2000.0 * 4.0 / 3.0 * std::f64::consts::PI * r.powi(3);
    let (mass, n) = zone_mass_count(&w, &Aabb::new([0.0; 3], [0.051, 0.1, 0.1]), None);
    assert_eq!(n, 2, "free sphere + clump");
    assert!((mass - 3.0 * ms).abs() < 1e-12 * ms, "mass {mass} vs {}", 3.0 * ms);
    assert_eq!(zone_mass_count(&w, &Aabb::new([0.055, 0.0, 0.0], [0.1, 0.1, 0.1]), None), (0.0, 0));
    assert_eq!(w.particle_count(), 3);
}

#[test]
fn penetrometer_holds_the_machine_tools_still_in_its_copy() {
    // The plate above the bed is driven down at 2 m/s in the world; the probe's copy must not
    // drive it on into the bed (it would crush the bed and blow up within the 0.6 s probe), so
    // the readings equal those of the same world with the plate at rest, bit for bit.
    let spec = PenetrometerSpec {
        points: vec![[0.02, 0.02]],
        tip: Tip::Flat,
        base_diameter: 0.01,
        cone_angle_deg: 30.0,
        shaft_diameter: None,
        max_depth: 0.02,
        depth_step: 0.005,
        speed: 0.05,
        cvsc_depth: 0.02,
        time: None,
    };
    let mut at_rest = settled_bed(2500.0);
    let plate = at_rest.tool_index("plate").unwrap();
    let (pos, quat) = (at_rest.tools()[plate].position(), at_rest.tools()[plate].quaternion());
    at_rest.set_tool_motion(plate, pos, quat, [0.0; 3], [0.0; 3]).unwrap();
    let mut moving = at_rest.clone();
    moving.set_tool_motion(plate, pos, quat, [0.0, 0.0, -2.0], [0.0; 3]).unwrap();
    let a = penetrometer::measure(&at_rest, &spec).unwrap();
    let b = penetrometer::measure(&moving, &spec).unwrap();
    let bits = |p: &penetrometer::Penetration| p.curves[0].resistance.iter().map(|q| q.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&a), bits(&b));
    assert!(a.curves[0].resistance.iter().any(|&q| q > 0.0), "the probe must feel the bed");
}

#[test]
fn surface_line_and_grid_read_the_bed_not_the_soil_in_the_air() {
    // Three layers of 9 × 9 spheres of radius 4 mm on an 8 mm grid (tops at z = 0.036 m) and a
    // clod 0.1 m over the middle: a surface point under the clod reads the bed's top, as do the
    // others; the highest top there would be the clod's 0.124 m.
    let r = 0.004;
    let mut specs = Vec::new();
    for layer in 0..3 {
        for i in 0..9 {
            for j in 0..9 {
                let x = [0.008 * f64::from(i), 0.008 * f64::from(j), 0.016 + 0.008 * f64::from(layer)];
                specs.push(ParticleSpec::at_rest(x, r, fmu_dem::MaterialId(0)));
            }
        }
    }
    specs.push(ParticleSpec::at_rest([0.032, 0.032, 0.12], r, fmu_dem::MaterialId(0)));
    let w = loose(&specs, [0.0; 3]);
    let spec = MeasureSpec {
        surface_line: Some(fmu_dem::measure::recorder::SurfaceLineSpec {
            start: [0.016, 0.032],
            end: [0.048, 0.032],
            points: 3,
            column: Some(0.003),
        }),
        surface_grid: Some(fmu_dem::measure::recorder::SurfaceGridSpec {
            region: [0.0, 0.0, 0.064, 0.064],
            nx: 2,
            ny: 1,
        }),
        ..MeasureSpec::default()
    };
    let rec = Recorder::new(&spec, &w).unwrap();
    let line = rec.surface_line(&w);
    assert_eq!(line.iter().map(|p| p[0]).collect::<Vec<_>>(), [0.016, 0.032, 0.048]);
    for p in &line {
        assert!((p[2] - 0.036).abs() < 1e-12, "line point {p:?}");
    }
    let grid = rec.surface_grid(&w);
    // Cells of 32 × 64 mm: both columns (radius 32 mm) hold the clod.
    assert_eq!(grid.len(), 2);
    for p in &grid {
        assert!((p[2] - 0.036).abs() < 1e-12, "grid cell {p:?}");
    }
    assert!(
        (fmu_dem::measure::tracked::local_surface_at(w.particles(), [0.032, 0.032], 0.003).unwrap() - 0.124).abs()
            < 1e-12
    );
}
