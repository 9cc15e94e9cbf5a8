//! Mesh tools: a sphere on a tessellated plane moves exactly as on the analytic plane (sliding
//! and rolling across triangle edges and through vertices: no bump, no double force); a sphere
//! pressed on a mesh edge and on a mesh vertex gets the Hertz force along the right normal; a
//! tessellated roller pressed into a settled bed gets the analytic cylinder's force within the
//! tessellation error; mesh files and generator parameters are checked with clear errors.

use std::path::Path;

use fmu_dem::mesh::TriMesh;
use fmu_dem::stl::to_binary_stl;
use fmu_dem::{
    InteractionPair, Material, ParticleSpec, Scenario, TimeStep, Tool, ToolShape, Wall, World, WorldBuilder,
};

use crate::common::{rel, small_bed_toml};

const SOIL: Material = Material { density: 2500.0, youngs_modulus: 5.0e6, poisson: 0.3 };
const STEEL: Material = Material { density: 7850.0, youngs_modulus: 2.0e11, poisson: 0.3 };

/// Square [−L, L]² at z = 0 in mm, k × k cells of two triangles (diagonals along x = y).
fn plane_mm(k: usize, l: f64) -> TriMesh {
    let mut v = Vec::new();
    for j in 0..=k {
        for i in 0..=k {
            v.push([-l + 2.0 * l * i as f64 / k as f64, -l + 2.0 * l * j as f64 / k as f64, 0.0]);
        }
    }
    let id = |i: usize, j: usize| (j * (k + 1) + i) as u32;
    let mut t = Vec::new();
    for j in 0..k {
        for i in 0..k {
            t.push([id(i, j), id(i + 1, j), id(i + 1, j + 1)]);
            t.push([id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
        }
    }
    TriMesh::new(v, t, "plane").unwrap()
}

fn cube(side: f64) -> TriMesh {
    let v: Vec<[f64; 3]> =
        (0..8).map(|i| [(i & 1) as f64 * side, ((i >> 1) & 1) as f64 * side, ((i >> 2) & 1) as f64 * side]).collect();
    let quads = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]];
    let t = quads.iter().flat_map(|q| [[q[0], q[1], q[2]], [q[0], q[2], q[3]]]).collect();
    TriMesh::new(v, t, "cube").unwrap()
}

fn write_stl(dir: &Path, name: &str, m: &TriMesh) {
    std::fs::write(dir.join(name), to_binary_stl(m)).unwrap();
}

/// One particle (r = 5 mm) on either the analytic floor plane or a tessellated mesh floor.
fn floor_world(mesh_dir: Option<&Path>, vel: [f64; 3]) -> World {
    let mut b = WorldBuilder::new();
    let soil = b.add_material("soil", SOIL).unwrap();
    let steel = b.add_material("steel", STEEL).unwrap();
    b.set_interaction(soil, steel, InteractionPair { restitution: 0.5, friction: 0.4, rolling_friction: 0.0 }).unwrap();
    b.set_interaction(soil, soil, InteractionPair { restitution: 0.5, friction: 0.5, rolling_friction: 0.0 }).unwrap();
    match mesh_dir {
        None => {
            b.add_wall(Wall::plane("floor", [0.0; 3], [0.0, 0.0, 1.0], steel).unwrap());
        }
        Some(dir) => {
            let shape = ToolShape::Mesh { file: "floor.stl".into(), scale: 0.001 };
            b.add_tool(Tool::new_in(dir, "floor", shape, steel, [0.0; 3], [1.0, 0.0, 0.0, 0.0]).unwrap());
        }
    }
    let r = 0.005;
    let mut p = ParticleSpec::at_rest([-0.0375, -0.0375, r + 2e-5], r, soil);
    p.vel = vel;
    b.add_particle(p);
    b.time_step(TimeStep::Absolute(2e-6));
    b.build().unwrap()
}

#[test]
fn sphere_on_tessellated_plane_moves_exactly_as_on_the_analytic_plane() {
    let dir = tempfile::tempdir().unwrap();
    // 100 mm square, 8 × 8 cells of 25 mm: vertices at multiples of 25 mm − 100 mm.
    write_stl(dir.path(), "floor.stl", &plane_mm(8, 100.0));
    // Starting on the cell diagonal x = y and moving along it (the contact point runs along
    // shared edges and through vertices), then obliquely across edges.
    for vel in [[0.4, 0.4, -0.02], [0.45, 0.13, 0.0]] {
        let mut a = floor_world(None, vel);
        let mut m = floor_world(Some(dir.path()), vel);
        let mut touched = 0;
        for _ in 0..40 {
            a.advance(0.005).unwrap();
            m.advance(0.005).unwrap();
            let (pa, pm) = (a.particles(), m.particles());
            assert_eq!(pa.positions(), pm.positions(), "vel {vel:?}, t = {}", a.time());
            assert_eq!(pa.velocities(), pm.velocities());
            let (fa, fm) = (a.wall_force(0).unwrap(), m.tool_force(0).unwrap());
            assert_eq!(fa.force_avg, fm.force_avg);
            touched += usize::from(fa.force_avg[2] < 0.0);
        }
        // It stayed on the floor and travelled several cells.
        let p = a.particles().positions()[0];
        assert!(touched >= 39 && p.x > 0.0, "touched {touched}, at {p:?}");
        println!("vel {vel:?}: end at {p:?}, speed {:?}", a.particles().velocities()[0]);
    }
}

/// Force on a 125 mm cube mesh (exact in f32) from a particle at `c` [m] (one step, no gravity).
fn cube_force(dir: &Path, c: [f64; 3]) -> ([f64; 3], [f64; 3], f64) {
    let mut b = WorldBuilder::new();
    let soil = b.add_material("soil", SOIL).unwrap();
    let steel = b.add_material("steel", STEEL).unwrap();
    b.set_interaction(soil, steel, InteractionPair { restitution: 0.5, friction: 0.4, rolling_friction: 0.0 }).unwrap();
    b.set_interaction(soil, soil, InteractionPair { restitution: 0.5, friction: 0.5, rolling_friction: 0.0 }).unwrap();
    let shape = ToolShape::Mesh { file: "cube.stl".into(), scale: 1.0 };
    b.add_tool(Tool::new_in(dir, "cube", shape, steel, [0.0; 3], [1.0, 0.0, 0.0, 0.0]).unwrap());
    b.add_particle(ParticleSpec::at_rest(c, 0.005, soil));
    b.gravity([0.0; 3]).time_step(TimeStep::Absolute(1e-6));
    let mut w = b.build().unwrap();
    w.advance(1e-6).unwrap();
    let l = w.tool_force(0).unwrap();
    // E* of two equal materials: E / (2 (1 − ν²)) per the Hertz mixing 1/E* = Σ (1 − ν²)/E.
    let e_star = 1.0 / ((1.0 - 0.09) / SOIL.youngs_modulus + (1.0 - 0.09) / STEEL.youngs_modulus);
    (l.force_inst, l.torque_inst, e_star)
}

#[test]
fn mesh_edge_and_vertex_give_the_hertz_force_along_the_feature_normal() {
    let dir = tempfile::tempdir().unwrap();
    write_stl(dir.path(), "cube.stl", &cube(0.125));
    let (r, delta) = (0.005, 1e-4);
    // Edge x = z = 0.125 (y along the edge), approach along (1, 0, 1)/√2; vertex (0.125, …)
    // along (1, 1, 1)/√3; a face for comparison.
    let cases = [
        ([0.125, 0.04, 0.125], [1.0, 0.0, 1.0]),
        ([0.125, 0.125, 0.125], [1.0, 1.0, 1.0]),
        ([0.03, 0.125, 0.07], [0.0, 1.0, 0.0]),
    ];
    for (feature, d) in cases {
        let n = nalgebra::Vector3::from(d).normalize();
        let q = nalgebra::Vector3::from(feature);
        let c = q + n * (r - delta);
        let (f, t, e_star) = cube_force(dir.path(), c.into());
        let hertz = 4.0 / 3.0 * e_star * r.sqrt() * delta.powf(1.5);
        let f = nalgebra::Vector3::from(f);
        // The body is pushed along −n (away from the particle) by the Hertz force, no more.
        assert!(rel(f.norm(), hertz) < 1e-9, "feature {feature:?}: |F| = {} vs Hertz {hertz}", f.norm());
        assert!((f / f.norm() + n).norm() < 1e-12, "direction {:?} vs {:?}", f / f.norm(), -n);
        // Torque about the reference point (origin): q × F.
        assert!((nalgebra::Vector3::from(t) - q.cross(&f)).norm() < 1e-12 * hertz);
    }
}

/// The small bed with a tessellated copy of its analytic roller (radius 20 mm, length 60 mm).
fn bed_with_mesh_roller() -> (World, f64) {
    let toml = small_bed_toml(300)
        + r#"
[[tools]]
name = "mesh_roller"
shape = { type = "compacting_wheel", diameter = 0.04, width = 0.06, inclination_deg = 0.0, segments = 360 }
position = [0.05, 0.05, 0.19]
"#;
    let s = Scenario::from_toml_str(&toml).unwrap();
    let mut w = World::new(&s).unwrap();
    for _ in 0..10 {
        w.advance(0.02).unwrap();
    }
    let rep = w.settle(1.5).unwrap();
    assert!(rep.converged, "{rep:?}");
    (w, rep.surface_z.unwrap())
}

fn press(state: &[u8], which: &str, surface: f64) -> Vec<f64> {
    let mut w = World::restore_state(state).unwrap();
    let k = w.tool_index(which).unwrap();
    let (radius, v) = (0.02, 0.05);
    w.set_tool_motion(k, [0.05, 0.05, surface + radius + 0.001], [1.0, 0.0, 0.0, 0.0], [0.0, 0.0, -v], [0.0; 3])
        .unwrap();
    let mut fz = Vec::new();
    for _ in 0..12 {
        let t = &w.tools()[k];
        let (p, q) = (t.position(), t.quaternion());
        w.set_tool_motion(k, p, q, [0.0, 0.0, -v], [0.0; 3]).unwrap();
        w.advance(0.01).unwrap();
        fz.push(w.tool_force(k).unwrap().force_avg[2]);
    }
    fz
}

#[test]
fn tessellated_roller_gets_the_analytic_cylinder_force_in_a_bed() {
    let (w, surface) = bed_with_mesh_roller();
    let state = w.save_state().unwrap();
    let analytic = press(&state, "roller", surface);
    let mesh = press(&state, "mesh_roller", surface);
    println!("analytic fz {analytic:?}\nmesh     fz {mesh:?}");
    // Impulse over the first 60 ms (down to 2 mm below the surface), before the two runs'
    // grain-scale differences grow chaotically (later values differ by several %). The
    // inscribed 360-gon lies up to R(1 − cos(π/360)) = 0.76 µm inside the circle (0.5 µm on
    // average) against overlaps of ~10–100 µm: under ~1.5 % of the Hertz force (F ∝ δ^1.5).
    let ia: f64 = analytic[..6].iter().sum();
    let im: f64 = mesh[..6].iter().sum();
    assert!(ia > 0.0 && rel(im, ia) < 0.015, "mesh {im} vs analytic {ia}: {:.2} %", 100.0 * rel(im, ia));
}

#[test]
fn mesh_files_and_generator_parameters_are_checked() {
    let dir = tempfile::tempdir().unwrap();
    let toml = |shape: &str| {
        small_bed_toml(10) + &format!("\n[[tools]]\nname = \"disc\"\nshape = {shape}\nposition = [0.05, 0.05, 0.15]\n")
    };
    let write = |text: &str| {
        let p = dir.path().join("scenario.toml");
        std::fs::write(&p, text).unwrap();
        p
    };
    // Missing file: names the tool field and the path.
    let s = Scenario::from_file(write(&toml(r#"{ type = "mesh", file = "disc.stl", scale = 0.001 }"#))).unwrap();
    let e = World::new(&s).unwrap_err().to_string();
    assert!(e.contains("tools.disc.shape") && e.contains("disc.stl"), "{e}");
    // Truncated file: the reason.
    let bytes = to_binary_stl(&cube(100.0));
    std::fs::write(dir.path().join("disc.stl"), &bytes[..bytes.len() - 10]).unwrap();
    let e = World::new(&s).unwrap_err().to_string();
    assert!(e.contains("truncated"), "{e}");
    // A good file in mm, relative to the scenario's folder.
    std::fs::write(dir.path().join("disc.stl"), &bytes).unwrap();
    let w = World::new(&s).unwrap();
    let m = w.tools()[2].mesh().unwrap();
    assert!(rel(m.volume(), 1e-3) < 1e-12, "scaled to metres");
    // Unknown key, bad generator value.
    let e =
        Scenario::from_toml_str(&toml(r#"{ type = "covering_disc", diameter = 0.3, concavity = 0.5 }"#)).unwrap_err();
    assert!(e.to_string().contains("concavity"), "{e}");
    let e = Scenario::from_toml_str(&toml(r#"{ type = "covering_disc", diameter = 0.3, sphere_radius = 0.1 }"#))
        .unwrap_err()
        .to_string();
    assert!(e.contains("covering_disc.sphere_radius = 0.1") && e.contains("disc.shape"), "{e}");
    // Generated tools build and survive a state round trip.
    for shape in [
        r#"{ type = "covering_disc", open_angle_deg = 60.0 }"#,
        r#"{ type = "press_roller", protrusion_height = 0.025 }"#,
        r#"{ type = "tiller_blade" }"#,
        r#"{ type = "paddle_wheel" }"#,
        r#"{ type = "compacting_wheel", inclination_deg = 15.0 }"#,
    ] {
        let s = Scenario::from_toml_str(&toml(shape)).unwrap();
        let w = World::new(&s).unwrap();
        let back = World::restore_state(&w.save_state().unwrap()).unwrap();
        assert_eq!(back.tools()[2].mesh(), w.tools()[2].mesh(), "{shape}");
        assert_eq!(back.tools()[2].shape, w.tools()[2].shape);
    }
}

#[test]
fn generator_parameters_are_sweepable() {
    let toml = small_bed_toml(10)
        + "\n[[tools]]\nname = \"press\"\nshape = { type = \"press_roller\" }\nposition = [0.05, 0.05, 0.15]\n";
    let mut s = Scenario::from_toml_str(&toml).unwrap();
    let info = s.param_names();
    let h = info.iter().find(|p| p.name == "press.shape.protrusion_height").expect("listed");
    assert_eq!((h.unit.as_str(), h.value), ("m", 0.029));
    s.set_param("press.shape.protrusion_height", 0.035).unwrap();
    assert_eq!(s.param("press.shape.protrusion_height").unwrap(), 0.035);
    let w = World::new(&s).unwrap();
    let m = w.tools()[2].mesh().unwrap();
    let rmax = m.vertices.iter().map(|v| v[0].hypot(v[2])).fold(0.0, f64::max);
    assert!((rmax - (0.15 + 0.035)).abs() < 1e-12, "{rmax}");
    // Out of the generator's range: refused, naming it, and the scenario is unchanged.
    let e = s.set_param("press.shape.protrusion_count", 9.0).unwrap_err().to_string();
    assert!(e.contains("press.shape") && e.contains("width"), "{e}");
    assert_eq!(s.param("press.shape.protrusion_count").unwrap(), 2.0);
    assert!(s.set_param("press.shape.protrusion_count", 1.5).is_err());
}

#[test]
fn mesh_results_do_not_depend_on_the_neighbour_schedule() {
    // A paddle wheel (concave corners between paddles and hub: several contacts per particle)
    // descending and spinning into a falling bed, with the list rebuilt every step (skin 0)
    // or rarely (skin 3 mm, with particle-body relistings in between): the same bits.
    let run = |skin: &str| {
        let toml = small_bed_toml(300).replace("max_speed = 20.0", &format!("max_speed = 20.0\nskin = {skin}"))
            + r#"
[[tools]]
name = "paddles"
shape = { type = "paddle_wheel", diameter = 0.08, hub_diameter = 0.03, hub_width = 0.03, paddle_width = 0.03, paddle_thickness = 0.004, paddles = 6, segments = 24 }
position = [0.05, 0.05, 0.1]
"#;
        let s = Scenario::from_toml_str(&toml).unwrap();
        let mut w = World::new(&s).unwrap();
        let k = w.tool_index("paddles").unwrap();
        w.set_tool_motion(k, [0.05, 0.05, 0.1], [1.0, 0.0, 0.0, 0.0], [0.02, 0.0, -0.3], [0.0, 6.0, 0.0]).unwrap();
        w.advance(0.12).unwrap();
        let state: Vec<u64> = w
            .particles()
            .positions()
            .iter()
            .chain(w.particles().velocities())
            .flat_map(|v| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>())
            .collect();
        let l = w.tool_force(k).unwrap();
        (state, l, w.neighbours().rebuilds(), w.neighbours().body_rebuilds())
    };
    let a = run("0.0");
    let b = run("0.003");
    println!(
        "rebuilds: skin 0 -> {} (+{}), skin 3 mm -> {} (+{}); paddle force {:?}",
        a.2, a.3, b.2, b.3, b.1.force_avg
    );
    assert!(a.2 > 5 * b.2 && b.3 > 0);
    assert!(b.1.force_avg.iter().any(|f| f.abs() > 0.0), "the wheel must touch the bed");
    assert!(a.0 == b.0, "results depend on the neighbour-list schedule");
    assert_eq!(a.1, b.1);
}

#[test]
fn fmu_unit_reads_meshes_from_resources_and_reports_their_loads() {
    use fmu_core::Unit;
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir(dir.path().join("meshes")).unwrap();
    // A 40 mm cube, in mm.
    write_stl(&dir.path().join("meshes"), "block.stl", &cube(40.0));
    let toml = small_bed_toml(150)
        + r#"
[[tools]]
name = "block"
shape = { type = "mesh", file = "meshes/block.stl", scale = 0.001 }
position = [0.03, 0.03, 0.15]

[[tools]]
name = "press"
shape = { type = "press_roller", diameter = 0.04, width = 0.05, protrusion_count = 1, protrusion_base_width = 0.01, protrusion_top_width = 0.005, protrusion_height = 0.005 }
position = [0.05, 0.05, 0.19]
"#;
    std::fs::write(dir.path().join("scenario.toml"), toml).unwrap();
    let mut u = fmu_dem::fmu::DemUnit::load(dir.path()).unwrap();
    let vr = |u: &fmu_dem::fmu::DemUnit, n: &str| u.variables().by_name(n).unwrap_or_else(|| panic!("{n}")).vr;
    u.set_real(vr(&u, "press.shape.protrusion_height"), 0.006).unwrap();
    u.setup(0.0, None).unwrap();
    u.initialize().unwrap();
    let surface = u.get_real(vr(&u, "bed.surface_z")).unwrap();
    // The block's lower face (reference point at its corner) 3 mm into the bed, held.
    u.set_real(vr(&u, "block.pos.z"), surface - 0.003).unwrap();
    u.do_step(0.0, 0.01).unwrap();
    let fz = u.get_real(vr(&u, "block.force.z")).unwrap();
    assert!(fz > 0.0, "{fz}");
}

/// A valley of two triangles 10° up from a crease along y at the origin (faces x < 0 and x > 0).
fn valley(alpha: f64, l: f64) -> TriMesh {
    let (c, s) = (alpha.cos(), alpha.sin());
    let v = vec![[0.0, -l, 0.0], [0.0, l, 0.0], [-l * c, 0.0, l * s], [l * c, 0.0, l * s]];
    TriMesh::new(v, vec![[0, 1, 2], [1, 0, 3]], "valley").unwrap()
}

#[test]
fn a_mesh_contact_that_appears_between_listings_is_not_missed() {
    // A heavy sphere (r = 5 mm, no gravity) slides at 0.5 m/s along −x, centre 4.9 mm over the
    // crease of a 10° valley, touching the x > 0 face. The x < 0 face's closest point lies on
    // the crease (not a local minimum of the distance, so not a contact) until the centre is
    // within z·tan 10° = 0.864 mm of the crease; then that face's interior point is one, at once
    // 0.024 mm deep. A list of 6 mm skin, made with one contact slot, must not miss it: the
    // tool's loads equal those of a list rebuilt every step (skin 0), bit for bit.
    let dir = tempfile::tempdir().unwrap();
    write_stl(dir.path(), "valley.stl", &valley(10f64.to_radians(), 0.1));
    let run = |skin: f64| {
        let mut b = WorldBuilder::new();
        let heavy = b.add_material("heavy", Material { density: 1.0e6, ..SOIL }).unwrap();
        let steel = b.add_material("steel", STEEL).unwrap();
        let pair = InteractionPair { restitution: 0.5, friction: 0.4, rolling_friction: 0.0 };
        b.set_interaction(heavy, steel, pair).unwrap();
        b.set_interaction(heavy, heavy, pair).unwrap();
        let shape = ToolShape::Mesh { file: "valley.stl".into(), scale: 1.0 };
        b.add_tool(Tool::new_in(dir.path(), "valley", shape, steel, [0.0; 3], [1.0, 0.0, 0.0, 0.0]).unwrap());
        let mut p = ParticleSpec::at_rest([0.003, 0.0, 0.0049], 0.005, heavy);
        p.vel = [-0.5, 0.0, 0.0];
        b.add_particle(p);
        b.gravity([0.0; 3]).time_step(TimeStep::Absolute(1e-6)).skin(skin).skin_max(skin.max(1e-12));
        let mut w = b.build().unwrap();
        let mut loads = Vec::new();
        let mut most = 0;
        for _ in 0..5000 {
            w.advance(1e-6).unwrap();
            loads.push(w.tool_force(0).unwrap().force_inst.map(f64::to_bits));
            most = most.max(w.contact_count().1);
        }
        (loads, most, w.neighbours().rebuilds(), w.particles().positions()[0], w.neighbours().slot_relists())
    };
    let every = run(0.0);
    let rare = run(0.006);
    println!("rebuilds {} / {}; most contacts {} / {}; end at {:?}", every.2, rare.2, every.1, rare.1, rare.3);
    assert_eq!(every.1, 2, "the sphere must touch both faces");
    assert!(rare.2 < 10, "the 6 mm list is rebuilt rarely: {}", rare.2);
    assert_eq!(rare.4, 1, "the second face's contact is listed within the step it appears in");
    assert!(rare.3.x < 0.0008, "the sphere must reach the second face: {:?}", rare.3);
    let first = every.0.iter().zip(&rare.0).position(|(a, b)| a != b);
    assert_eq!(first, None, "the loads differ from step {first:?} on");
}
