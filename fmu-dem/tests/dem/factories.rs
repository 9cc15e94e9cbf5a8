//! Size distributions (seed 000 Table 1 mass fractions, coarse-grained), particle factories
//! (count, mass, rate, regions, non-overlap, failures reported, clumps), saved beds (round trip,
//! corrupt / truncated / wrong-version files refused), furrows, and sphere factories of a named
//! `[[materials]]` entry (its density and its pair restitution), through the scenario TOML.

use fmu_dem::bed_file::BedData;
use fmu_dem::rng::SplitMix64;
use fmu_dem::{
    FactorySpec, InteractionPair, Material, Region, Scenario, SizeClass, SizeDistribution, SizeSpec, TimeStep, Wall,
    World, WorldBuilder,
};

use crate::common::{rel, MATERIALS};

/// seed 000 Table 1 (`/work/shared/data/seeds/000_T1_soil_particle_size_distribution.csv`):
/// diameter classes [mm] and mass proportions [%]; the open class "≥ 2 mm" is closed at an
/// assumed 3 mm.
const TABLE1: [(f64, f64, f64); 7] = [
    (0.05, 0.1, 2.20),
    (0.1, 0.2, 14.48),
    (0.2, 0.3, 5.74),
    (0.3, 0.45, 20.58),
    (0.45, 1.0, 25.43),
    (1.0, 2.0, 16.39),
    (2.0, 3.0, 4.65),
];

fn table1_classes() -> Vec<SizeClass> {
    TABLE1
        .iter()
        .map(|&(a, b, w)| SizeClass { min_diameter: a * 1e-3, max_diameter: b * 1e-3, mass_fraction: w })
        .collect()
}

#[test]
fn mass_fraction_sampling_reproduces_seed000_table1() {
    let cg = 10.0;
    let spec = SizeSpec { dist: SizeDistribution::MassFractions { classes: table1_classes() }, coarse_graining: cg };
    spec.validate("size").unwrap();
    let mut rng = SplitMix64::new(5);
    let n = 1_000_000;
    let mut mass = [0.0; 7];
    let mut samples = Vec::with_capacity(n);
    for _ in 0..n {
        let r = spec.draw(&mut rng);
        let d = 2.0 * r / cg * 1e3; // back to the table's diameters [mm]
        let k = TABLE1.iter().position(|&(a, b, _)| d >= a && d <= b).expect("inside a class");
        mass[k] += r.powi(3);
        samples.push((k, r.powi(3)));
    }
    let total: f64 = mass.iter().sum();
    // The table's proportions sum to 89.47 %; they are normalized.
    let wsum: f64 = TABLE1.iter().map(|t| t.2).sum();
    for (k, &(a, b, w)) in TABLE1.iter().enumerate() {
        let f = mass[k] / total;
        let want = w / wsum;
        // Standard error of a ratio estimator: sqrt(Σ (m_i (1[k_i = k] − f))²) / Σ m_i. The
        // coarse classes carry few, heavy particles, hence a wide sampling tolerance there.
        let se =
            samples.iter().map(|&(kk, m)| (m * (f64::from(u8::from(kk == k)) - f)).powi(2)).sum::<f64>().sqrt() / total;
        println!(
            "class {a}-{b} mm: mass fraction {:.2} % (table {:.2} %), sampling s.e. {:.2} %",
            100.0 * f,
            100.0 * want,
            100.0 * se
        );
        assert!((f - want).abs() < 4.0 * se + 1e-4, "class {k}: {f} vs {want} (s.e. {se})");
        assert!(se < 0.03, "tolerance too loose to test anything: {se}");
    }
    // Coarse-graining multiplies the sizes.
    assert!((spec.max() - cg * 1.5e-3).abs() < 1e-15);
    let bad = SizeSpec { dist: SizeDistribution::MassFractions { classes: vec![] }, coarse_graining: 1.0 };
    assert!(bad.validate("f.size").unwrap_err().to_string().contains("f.size.classes"));
    let bad = SizeSpec { dist: SizeDistribution::Normal { mean: 1e-3, std_dev: 5e-4 }, coarse_graining: 1.0 };
    assert!(bad.validate("f.size").unwrap_err().to_string().contains("f.size.std_dev"));
}

#[test]
fn normal_distribution_has_its_mean_and_deviation() {
    let spec = SizeSpec { dist: SizeDistribution::Normal { mean: 0.005, std_dev: 0.0005 }, coarse_graining: 2.0 };
    let mut rng = SplitMix64::new(9);
    let xs: Vec<f64> = (0..50_000).map(|_| spec.draw(&mut rng)).collect();
    let m = xs.iter().sum::<f64>() / xs.len() as f64;
    let sd = (xs.iter().map(|x| (x - m).powi(2)).sum::<f64>() / xs.len() as f64).sqrt();
    println!("normal x2: mean {m:e}, sd {sd:e}");
    assert!((m - 0.01).abs() < 0.01 * 0.01);
    // Truncation at 3σ lowers the deviation by 1.3 %.
    assert!((sd - 0.001 * 0.9865).abs() < 0.02 * 0.001);
}

fn soil() -> Material {
    Material { density: 2500.0, youngs_modulus: 5e6, poisson: 0.3 }
}

fn builder() -> (WorldBuilder, fmu_dem::MaterialId) {
    let mut b = WorldBuilder::new();
    let m = b.add_material("soil", soil()).unwrap();
    b.set_interaction(m, m, InteractionPair { restitution: 0.5, friction: 0.5, rolling_friction: 0.0 }).unwrap();
    (b, m)
}

fn min_gap(w: &World) -> f64 {
    let p = w.particles();
    let mut g = f64::INFINITY;
    for i in 0..p.len() {
        for j in i + 1..p.len() {
            if p.clumps()[i] != u32::MAX && p.clumps()[i] == p.clumps()[j] {
                continue;
            }
            let d = (p.positions()[i] - p.positions()[j]).norm() - p.radii()[i] - p.radii()[j];
            g = g.min(d);
        }
    }
    g
}

#[test]
fn factory_inserts_at_its_rate_without_overlaps() {
    let (mut b, m) = builder();
    let region = Region::Cylinder { base: [0.0, 0.0, 0.0], radius: 0.05, height: 0.05 };
    let mut f = FactorySpec::spheres("pour", region, 0.004, 300, m);
    f.rate = Some(1000.0); // 1/s: done after 0.3 s
    f.velocity = [0.0, 0.0, -0.2];
    f.size = SizeDistribution::Normal { mean: 0.004, std_dev: 0.0004 };
    b.add_factory(f).gravity([0.0; 3]).time_step(TimeStep::Absolute(5e-5));
    let mut w = b.build().unwrap();
    assert_eq!(w.particle_count(), 0);
    w.advance(0.1).unwrap();
    let n1 = w.particle_count();
    println!("after 0.1 s: {n1} particles; min gap {:e} m", min_gap(&w));
    // Interval 5 ms, inserted ahead for each interval: 100 ± one interval's worth.
    assert!((95..=105).contains(&n1), "{n1}");
    w.advance(0.3).unwrap();
    let r = &w.factory_reports()[0];
    println!("report {r:?}");
    assert_eq!(r.placed + r.failed, 300);
    assert_eq!(r.placed as usize, w.particle_count());
    assert!(r.done);
    let v = w.particles().velocities()[0];
    assert!((v.z + 0.2).abs() < 1e-9, "initial velocity kept without contacts/gravity: {v:?}");
}

#[test]
fn factory_reports_particles_it_cannot_place() {
    let (mut b, m) = builder();
    // 2 cm box: at most a few 8 mm spheres fit.
    let region = Region::Box { min: [0.0; 3], max: [0.02, 0.02, 0.02] };
    let mut f = FactorySpec::spheres("tight", region, 0.004, 50, m);
    f.max_attempts = 50;
    b.add_factory(f).gravity([0.0; 3]);
    let mut w = b.build().unwrap();
    w.advance(w.dt()).unwrap();
    let r = &w.factory_reports()[0];
    println!("tight box: placed {}, failed {}", r.placed, r.failed);
    assert!(r.placed >= 1 && r.placed <= 8, "{r:?}");
    assert_eq!(r.placed + r.failed, 50);
    assert!(min_gap(&w) >= 0.0);
}

#[test]
fn factory_by_mass_places_clumps_with_fixed_orientation() {
    let (mut b, m) = builder();
    let sh = b.add_shape("soil3", &fmu_dem::clump::library("soil_3_line").unwrap(), m).unwrap();
    let region = Region::Box { min: [0.0; 3], max: [0.3, 0.3, 0.3] };
    let mut f = FactorySpec::spheres("clods", region, 1.0, 1, m);
    f.shape = Some("soil3".into());
    f.count = None;
    f.mass = Some(0.5);
    f.size = SizeDistribution::Fixed { value: 0.5 };
    f.orientation = Some([1.0, 0.0, 0.0, 0.0]);
    b.add_factory(f).gravity([0.0; 3]);
    let mut w = b.build().unwrap();
    w.advance(w.dt()).unwrap();
    let r = w.factory_reports()[0].clone();
    let clump_mass = w.clumps().shapes()[sh as usize].mass() * 0.125;
    println!(
        "mass factory: {} clumps, {} kg (target 0.5, one clump {clump_mass:.4e} kg)",
        w.clumps().len(),
        r.placed_mass
    );
    assert!(r.placed_mass >= 0.5 && r.placed_mass < 0.5 + clump_mass + 1e-12);
    assert!((w.total_mass() - r.placed_mass).abs() < 1e-12);
    assert!(min_gap(&w) >= 0.0);
    // Fixed orientation: every clump's long axis (x in the shape frame) stays along x.
    let p = w.particles();
    for c in 0..w.clumps().len() {
        let i = (0..p.len()).find(|&i| p.clumps()[i] == c as u32).unwrap();
        let d = p.positions()[i + 2] - p.positions()[i];
        assert!(d.y.abs() < 1e-12 && d.z.abs() < 1e-12 && (d.x - 0.008).abs() < 1e-12, "{d:?}");
    }
}

fn bed_toml(extra: &str) -> String {
    format!(
        r#"
{MATERIALS}
[container]
size = [0.1, 0.1, 0.2]
{extra}
"#
    )
}

#[test]
fn saved_bed_round_trips_and_bad_files_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    // A bed of spheres and clumps poured by factories from the scenario.
    let toml = bed_toml(
        r#"
[bed]
radius = 0.005
count = 60
seed = 3
[[shapes]]
name = "soy"
library = "soybean_5"
scale = 1.5
[[factories]]
name = "seeds"
region = { kind = "box", min = [0.01, 0.01, 0.12], max = [0.09, 0.09, 0.18] }
shape = "soy"
size = { kind = "fixed", value = 1.0 }
count = 10
"#,
    );
    let s = Scenario::from_toml_str(&toml).unwrap();
    let mut w = World::new(&s).unwrap();
    w.settle(0.6).unwrap();
    assert_eq!(w.clumps().len(), 10);
    let path = dir.path().join("bed.bin");
    w.save_bed(&path).unwrap();
    let data = BedData::read(&path).unwrap();
    assert_eq!(data.spheres.len(), 60);
    assert_eq!(data.clumps.len(), 10);

    // Loaded by a scenario (relative to its directory), with a furrow cut into it.
    let toml2 = bed_toml(
        r#"
[bed]
radius = 0.005
file = "bed.bin"
[[furrows]]
start = [0.0, 0.05]
end = [0.1, 0.05]
profile = { kind = "trapezoid", depth = 0.5, top_width = 0.04, bottom_width = 0.02 }
surface_z = 0.5
"#,
    );
    std::fs::write(dir.path().join("s.toml"), &toml2).unwrap();
    let s2 = Scenario::from_file(dir.path().join("s.toml")).unwrap();
    let w2 = World::new(&s2).unwrap();
    // Whatever the furrow removed had its centre within 2 cm of the line y = 0.05.
    let p2 = w2.particles();
    let free_near =
        (0..p2.len()).filter(|&i| p2.clumps()[i] == u32::MAX && (p2.positions()[i].y - 0.05).abs() < 0.0099).count();
    let clumps_near = (0..w2.clumps().len()).filter(|&c| (w2.clumps().state(c).pos.y - 0.05).abs() < 0.0099).count();
    assert_eq!(free_near + clumps_near, 0);
    assert!(w2.particle_count() < w.particle_count());
    let far_before = w.particles().positions().iter().filter(|x| (x.y - 0.05).abs() > 0.0201).count();
    let far_after = w2.particles().positions().iter().filter(|x| (x.y - 0.05).abs() > 0.0201).count();
    assert!(far_after >= far_before - 10 * 5, "furrow removed far particles: {far_before} -> {far_after}");
    println!("bed: {} entries saved, {} after the furrow", w.particle_count(), w2.particle_count());
    // Without the furrow the load is exact.
    let toml3 = bed_toml(&format!("[bed]\nradius = 0.005\nfile = \"{}\"\n", path.display()));
    let w3 = World::new(&Scenario::from_toml_str(&toml3).unwrap()).unwrap();
    assert_eq!(w3.particle_count(), w.particle_count());
    // The same particles, stored in cell order (`BedData::in_cell_order`): compare them sorted.
    let sorted = |w: &World| {
        let mut v = w.particles().positions().to_vec();
        v.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)).then(a.z.total_cmp(&b.z)));
        v
    };
    for (a, b) in sorted(&w3).iter().zip(&sorted(&w)) {
        assert!((a - b).norm() < 1e-12);
    }
    let p3 = w3.particles();
    let free: Vec<_> = (0..p3.len()).filter(|&i| p3.clumps()[i] == u32::MAX).map(|i| p3.positions()[i]).collect();
    let (in_order, _) = data.in_cell_order();
    assert_eq!(free.len(), in_order.len());
    assert!(free.iter().zip(&in_order).all(|(a, b)| a.x == b.pos[0] && a.y == b.pos[1] && a.z == b.pos[2]));
    assert!(in_order.iter().zip(&data.spheres).any(|(a, b)| a.pos != b.pos), "the saved order is already cell order");
    assert!((w3.total_mass() - w.total_mass()).abs() < 1e-12 * w.total_mass());

    // Corruptions.
    let bytes = std::fs::read(&path).unwrap();
    let check = |b: &[u8], what: &str| {
        let e = BedData::from_bytes(b, "x.bed").unwrap_err().to_string();
        println!("{what}: {e}");
        assert!(e.contains("x.bed") && e.contains(what), "{e}");
    };
    check(&bytes[..bytes.len() - 7], "truncated");
    check(&bytes[..20], "truncated");
    let mut flip = bytes.clone();
    let last = flip.len() - 3;
    flip[last] ^= 0x40;
    check(&flip, "checksum");
    let mut ver = bytes.clone();
    ver[10..14].copy_from_slice(&(BedData::format_version() + 1).to_le_bytes());
    check(&ver, "version");
    let mut magic = bytes.clone();
    magic[0] = b'X';
    check(&magic, "magic");
    let missing = bed_toml("[bed]\nradius = 0.005\nfile = \"/nonexistent/bed.bin\"\n");
    let e = World::new(&Scenario::from_toml_str(&missing).unwrap()).unwrap_err().to_string();
    assert!(e.contains("/nonexistent/bed.bin"), "{e}");
    // A furrow needs a saved bed.
    let e = Scenario::from_toml_str(&bed_toml(
        "[bed]\nradius = 0.005\ncount = 5\n[[furrows]]\nstart = [0.0, 0.0]\nend = [0.1, 0.0]\nprofile = { kind = \"v\", depth = 0.01, top_width = 0.02 }\n",
    ))
    .unwrap_err()
    .to_string();
    assert!(e.contains("furrows[0]") && e.contains("bed.file"), "{e}");
}

#[test]
fn v_furrow_removes_exactly_the_cross_section() {
    // Spheres on a regular grid; a V furrow of depth 2 cm, top width 4 cm from z = 0.05.
    let (mut b, m) = builder();
    let mut k = 0;
    for ix in 0..20 {
        for iy in 0..20 {
            for iz in 0..10 {
                let pos = [0.0025 + 0.005 * ix as f64, 0.0025 + 0.005 * iy as f64, 0.0025 + 0.005 * iz as f64];
                b.add_particle(fmu_dem::ParticleSpec::at_rest(pos, 0.002, m));
                k += 1;
            }
        }
    }
    b.add_wall(Wall::plane("floor", [0.0; 3], [0.0, 0.0, 1.0], m).unwrap());
    let mut w = b.build().unwrap();
    let f = fmu_dem::furrow::FurrowSpec {
        start: [0.0, 0.05],
        end: [0.1, 0.05],
        surface_z: Some(0.05),
        profile: fmu_dem::furrow::FurrowProfile::V { depth: 0.02, top_width: 0.04 },
    };
    let gone = w.cut_furrow(&f).unwrap();
    // Count the grid points above the V bottom by hand.
    let mut expect = 0;
    for iy in 0..20 {
        let y: f64 = 0.0025 + 0.005 * iy as f64 - 0.05;
        if y.abs() > 0.02 {
            continue;
        }
        let bottom = 0.05 - 0.02 * (1.0 - y.abs() / 0.02);
        expect += 20 * (0..10).filter(|&iz| 0.0025 + 0.005 * iz as f64 > bottom).count();
    }
    println!("V furrow: removed {gone} of {k} (expected {expect})");
    assert_eq!(gone, expect);
    assert_eq!(w.particle_count(), k - expect);
    // Ridges: seed 000's 150 mm wide, 60 mm high ridges 50 mm apart, as two box factories.
    let r = fmu_dem::furrow::FurrowSpec {
        start: [0.0, 0.5],
        end: [4.0, 0.5],
        surface_z: Some(0.1),
        profile: fmu_dem::furrow::FurrowProfile::Ridges { height: 0.06, width: 0.15, gap: 0.05 },
    };
    let fs = r.ridge_factories("r", 0.01, 1950.0, m);
    assert_eq!(fs.len(), 2);
    let Region::Box { min, max } = fs[0].region else { panic!() };
    assert!((min[1] - (0.5 - 0.175)).abs() < 1e-12 && (max[1] - (0.5 - 0.025)).abs() < 1e-12);
    assert!((fs[0].mass.unwrap() - 0.6 * 0.15 * 0.06 * 4.0 * 1950.0).abs() < 1e-9);
}

/// A scenario with no bed, gravity off, tension-allowing damping (so the rebound coefficient
/// equals the input restitution), a wheat-seed material (seed 001: ρ = 1350 kg/m³, G = 51 MPa,
/// ν = 0.42, E = 2G(1 + ν)) and one sphere factory of `material` shooting a 3 mm sphere at
/// 1 m/s onto the container floor.
fn seed_factory_toml(material: &str) -> String {
    bed_toml(&format!(
        r#"
[bed]
radius = 0.003
count = 0
[simulation]
dt = 2.0e-7
gravity = 0.0
allow_normal_tension = true
[[materials]]
name = "seed"
density = 1350.0
youngs_modulus = 1.4484e8
poisson = 0.42
with_soil = {{ restitution = 0.3, friction = 0.4 }}
with_wall = {{ restitution = 0.4, friction = 0.0 }}
[[factories]]
name = "drill"
region = {{ kind = "box", min = [0.045, 0.045, 0.0], max = [0.055, 0.055, 0.0062] }}
size = {{ kind = "fixed", value = 0.003 }}
count = 1
velocity = [0.0, 0.0, -1.0]
{material}
"#
    ))
}

#[test]
fn sphere_factory_of_a_named_material_has_its_density_and_pair_laws() {
    let r: f64 = 0.003;
    let vol = 4.0 / 3.0 * std::f64::consts::PI * r.powi(3);
    let drop = |material: &str| {
        let s = Scenario::from_toml_str(&seed_factory_toml(material)).unwrap();
        let mut w = World::new(&s).unwrap();
        // Contact time about 0.14 ms for the seed (Hertz, E* ≈ 1.76e8 Pa), 0.7 ms for the soil
        // (E* ≈ 5.5e6 Pa); the sphere starts at most 0.2 mm above the floor.
        w.advance(1.5e-3).unwrap();
        let p = w.particles();
        assert_eq!(p.len(), 1);
        assert!(p.positions()[0].z > r, "still touching the floor");
        let name = w.materials().name(fmu_dem::MaterialId(p.materials()[0])).to_string();
        (name, p.masses()[0], p.velocities()[0].z / 1.0)
    };
    let (name, m, e) = drop(r#"material = "seed""#);
    println!("seed-material factory: mass {m:.5e} kg (ρ V = {:.5e}), rebound {e:.4} (seed–wall e = 0.4)", 1350.0 * vol);
    assert_eq!(name, "seed");
    assert!(rel(m, 1350.0 * vol) < 1e-12, "{m}");
    assert!((e - 0.4).abs() < 0.01, "{e}");
    // Default and explicit soil: the soil's density and the soil–wall restitution 0.5.
    for key in ["", r#"material = "soil""#] {
        let (name, m, e) = drop(key);
        println!("soil factory ({key:?}): mass {m:.5e} kg, rebound {e:.4} (soil–wall e = 0.5)");
        assert_eq!(name, "soil");
        assert!(rel(m, 2500.0 * vol) < 1e-12, "{m}");
        assert!((e - 0.5).abs() < 0.01, "{e}");
    }
    // An unknown material is refused naming the factory and the known materials; a shape
    // factory takes its shape's material.
    let e = Scenario::from_toml_str(&seed_factory_toml(r#"material = "maize""#)).unwrap_err().to_string();
    assert!(e.contains("factories.drill.material") && e.contains("maize") && e.contains("soil, seed"), "{e}");
    let shaped = seed_factory_toml(r#"material = "seed""#).replace(
        "[[factories]]",
        "[[shapes]]\nname = \"wheat\"\nlibrary = \"wheat_5\"\n[[factories]]\nshape = \"wheat\"",
    );
    let e = Scenario::from_toml_str(&shaped).unwrap_err().to_string();
    assert!(e.contains("factories.drill.material") && e.contains("[[shapes]]"), "{e}");
}

/// The small bin of `common.rs` with 120 settled spheres and one factory dropping a 5 mm sphere
/// from 0.15 m, given its `start_time` and `phase` lines.
fn phased_factory_toml(timing: &str) -> String {
    crate::common::small_bed_toml(120)
        + &format!(
            r#"
[[factories]]
name = "seed_drop"
region = {{ kind = "box", min = [0.04, 0.04, 0.14], max = [0.06, 0.06, 0.16] }}
size = {{ kind = "fixed", value = 0.005 }}
count = 1
{timing}
"#
        )
}

#[test]
fn factories_insert_in_their_phase_and_settling_waits_for_them() {
    // Settling phase (the default), due at 0.6 s: the bed alone settles well before that, but
    // settling goes on until the sphere has been dropped and has come to rest on the bed.
    let s = Scenario::from_toml_str(&phased_factory_toml("start_time = 0.6")).unwrap();
    let mut w = World::new(&s).unwrap();
    let n0 = w.particles().len();
    let rep = w.settle(s.bed.settle_time).unwrap();
    println!("settling with a factory at 0.6 s: {:.3} s, converged {}", rep.time, rep.converged);
    assert!(rep.converged && rep.time > 0.6 + (2.0f64 * 0.1 / 9.81).sqrt(), "{rep:?}");
    assert_eq!(w.particles().len(), n0 + 1);
    let top = w.particles().positions().iter().map(|x| x.z).fold(0.0, f64::max);
    assert!(top < 0.06, "the dropped sphere is still in the air: z = {top}");
    w.begin_run(0.0).unwrap();
    assert_eq!(w.time(), 0.0);
    w.advance(0.01).unwrap();
    assert_eq!(w.particles().len(), n0 + 1, "a finished factory inserts again");

    // A settling-phase factory due after the end of settling is refused when the run begins,
    // naming the factory and the fix; it never inserts into the running machine.
    let s = Scenario::from_toml_str(&phased_factory_toml("start_time = 2.0")).unwrap();
    let mut w = World::new(&s).unwrap();
    let rep = w.settle(s.bed.settle_time).unwrap();
    assert!(!rep.converged, "settling must not end before the factory's time");
    let e = w.begin_run(0.0).unwrap_err().to_string();
    println!("{e}");
    assert!(e.contains("factories.seed_drop.start_time") && e.contains("phase = \"run\""), "{e}");

    // Run phase: nothing during settling; inserted at 0.05 s of the run's clock (start 1.0 s).
    let s = Scenario::from_toml_str(&phased_factory_toml("start_time = 1.05\nphase = \"run\"")).unwrap();
    let mut w = World::new(&s).unwrap();
    let n0 = w.particles().len();
    let rep = w.settle(s.bed.settle_time).unwrap();
    assert!(rep.converged && rep.time < 1.05, "{rep:?}");
    assert_eq!(w.particles().len(), n0);
    w.begin_run(1.0).unwrap();
    w.advance(0.04).unwrap();
    assert_eq!(w.particles().len(), n0, "inserted before its start time");
    w.advance(0.02).unwrap();
    assert_eq!(w.particles().len(), n0 + 1);

    // An unknown phase is refused naming the key.
    let e = Scenario::from_toml_str(&phased_factory_toml("phase = \"later\"")).unwrap_err().to_string();
    assert!(e.contains("phase") && e.contains("later"), "{e}");
}
