//! Rigid multi-sphere clumps: union mass properties against closed forms (a sphere; two
//! disjoint spheres by the parallel-axis theorem; two overlapping spheres via the lens of two
//! spherical caps, V_cap = π h²(3R − h)/3, axial I_cap = π h³(20R² − 15Rh + 3h²)/30 per unit
//! density; the lens volume of unequal spheres), torque-free Euler motion of an asymmetric
//! clump (angular momentum and energy conserved, body-frame momentum against an RK4 solution
//! of Euler's equations), and a clump dropped on a plane coming to rest.

use std::f64::consts::PI;

use fmu_dem::clump::{library, mass_properties, LIBRARY};
use fmu_dem::{ClumpPlacement, InteractionPair, Material, ShapeSphere, TimeStep, Wall, WorldBuilder};
use nalgebra::Vector3;

fn s(x: f64, y: f64, z: f64, r: f64) -> ShapeSphere {
    ShapeSphere { offset: [x, y, z], radius: r }
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn single_sphere_mass_properties_are_exact() {
    let r = 0.01;
    let mp = mass_properties(&[s(0.1, -0.2, 0.3, r)], "t").unwrap();
    let v = 4.0 / 3.0 * PI * r.powi(3);
    assert!(rel(mp.volume, v) < 1e-12, "{} vs {v}", mp.volume);
    assert!((mp.centroid - Vector3::new(0.1, -0.2, 0.3)).norm() < 1e-14);
    for k in 0..3 {
        assert!(rel(mp.principal[k], 0.4 * v * r * r) < 1e-12);
    }
}

#[test]
fn disjoint_spheres_follow_the_parallel_axis_theorem() {
    let (r, d) = (0.01, 0.015);
    let mp = mass_properties(&[s(-d, 0.0, 0.0, r), s(d, 0.0, 0.0, r)], "t").unwrap();
    let v = 4.0 / 3.0 * PI * r.powi(3);
    assert!(rel(mp.volume, 2.0 * v) < 1e-12);
    assert!(mp.centroid.norm() < 1e-14);
    let axial = 2.0 * 0.4 * v * r * r;
    let transverse = 2.0 * (0.4 * v * r * r + v * d * d);
    println!("disjoint: principal {:?}, expected axial {axial:e}, transverse {transverse:e}", mp.principal);
    assert!(rel(mp.principal[0], axial) < 1e-12);
    assert!(rel(mp.principal[1], transverse) < 1e-12);
    assert!(rel(mp.principal[2], transverse) < 1e-12);
    // Principal axis 1 is x.
    assert!((mp.axes.column(0).x.abs() - 1.0).abs() < 1e-12);
}

#[test]
fn overlapping_equal_spheres_match_the_lens_closed_form() {
    let (r, dist) = (0.01, 0.012);
    let mp = mass_properties(&[s(0.0, 0.0, -dist / 2.0, r), s(0.0, 0.0, dist / 2.0, r)], "t").unwrap();
    let v = 4.0 / 3.0 * PI * r.powi(3);
    let h = r - dist / 2.0;
    let cap_v = PI * h * h * (3.0 * r - h) / 3.0;
    let cap_i = PI * h.powi(3) * (20.0 * r * r - 15.0 * r * h + 3.0 * h * h) / 30.0;
    let vol = 2.0 * v - 2.0 * cap_v;
    let axial = 2.0 * 0.4 * v * r * r - 2.0 * cap_i;
    println!("overlap: V = {:e} (closed form {vol:e}), I_axial = {:e} ({axial:e})", mp.volume, mp.principal[0]);
    assert!(rel(mp.volume, vol) < 5e-5);
    assert!(rel(mp.principal[0], axial) < 5e-5);
    assert!(mp.centroid.norm() < 2e-7, "{}", mp.centroid.norm());
    // A naive sum of the two spheres would be 2V: well outside the tolerance.
    assert!(rel(2.0 * v, vol) > 1e-2);
}

#[test]
fn overlapping_unequal_spheres_match_the_lens_volume() {
    let (ra, rb, d) = (0.01, 0.006, 0.012);
    let mp = mass_properties(&[s(0.0, 0.0, 0.0, ra), s(d, 0.0, 0.0, rb)], "t").unwrap();
    let lens = PI
        * (ra + rb - d).powi(2)
        * (d * d + 2.0 * d * rb - 3.0 * rb * rb + 2.0 * d * ra + 6.0 * rb * ra - 3.0 * ra * ra)
        / (12.0 * d);
    let vol = 4.0 / 3.0 * PI * (ra.powi(3) + rb.powi(3)) - lens;
    println!("unequal overlap: V = {:e}, closed form {vol:e}", mp.volume);
    assert!(rel(mp.volume, vol) < 1e-5);
    // Same union listed in the other order: same properties.
    let mq = mass_properties(&[s(d, 0.0, 0.0, rb), s(0.0, 0.0, 0.0, ra)], "t").unwrap();
    assert!(rel(mq.volume, mp.volume) < 1e-5);
    assert!((mq.centroid - mp.centroid).norm() < 1e-7);
}

#[test]
fn library_shapes_have_positive_sorted_principal_moments() {
    for name in LIBRARY {
        let sp = library(name).unwrap();
        let mp = mass_properties(&sp, name).unwrap();
        let naive: f64 = sp.iter().map(|x| 4.0 / 3.0 * PI * x.radius.powi(3)).sum();
        println!(
            "{name}: {} spheres, V = {:.4e} m3 (naive sum {naive:.4e}), I/rho = {:?}",
            sp.len(),
            mp.volume,
            mp.principal
        );
        assert!(mp.volume > 0.0 && mp.volume <= naive * (1.0 + 1e-9));
        assert!(mp.principal[0] > 0.0 && mp.principal[0] <= mp.principal[1] && mp.principal[1] <= mp.principal[2]);
        assert!((mp.axes.determinant() - 1.0).abs() < 1e-9);
    }
    assert!(mass_properties(&[], "x").is_err());
    let e =
        mass_properties(&[s(0.0, 0.0, 0.0, 0.01), s(0.001, 0.0, 0.0, 0.002)], "shapes.bad").unwrap_err().to_string();
    assert!(e.contains("shapes.bad.spheres[1]"), "{e}");
}

fn grain() -> Material {
    Material { density: 1200.0, youngs_modulus: 1e7, poisson: 0.3 }
}

/// Torque-free rigid body in body frame: dπ/dt = π × (π ./ I), RK4.
fn euler_rk4(pi: Vector3<f64>, inertia: Vector3<f64>, t: f64, n: usize) -> Vector3<f64> {
    let f = |p: Vector3<f64>| p.cross(&p.component_div(&inertia));
    let h = t / n as f64;
    let mut p = pi;
    for _ in 0..n {
        let k1 = f(p);
        let k2 = f(p + k1 * (h / 2.0));
        let k3 = f(p + k2 * (h / 2.0));
        let k4 = f(p + k3 * h);
        p += (k1 + 2.0 * k2 + 2.0 * k3 + k4) * (h / 6.0);
    }
    p
}

#[test]
fn free_asymmetric_clump_conserves_angular_momentum_and_energy() {
    let mut b = WorldBuilder::new();
    let m = b.add_material("maize", grain()).unwrap();
    b.set_interaction(m, m, InteractionPair { restitution: 0.5, friction: 0.5, rolling_friction: 0.0 }).unwrap();
    let spheres = library("maize_horse_tooth").unwrap();
    let sh = b.add_shape("horse", &spheres, m).unwrap();
    // Spin mostly about the intermediate principal axis (unstable): it tumbles.
    let ax = mass_properties(&spheres, "horse").unwrap().axes;
    let omega = ax.column(0) * 1.0 + ax.column(1) * 40.0 + ax.column(2) * 2.0;
    b.add_clump(ClumpPlacement {
        shape: sh,
        scale: 1.0,
        pos: [0.0; 3],
        quat: [1.0, 0.0, 0.0, 0.0],
        vel: [0.1, 0.0, 0.0],
        omega: [omega.x, omega.y, omega.z],
    });
    b.gravity([0.0; 3]).time_step(TimeStep::Absolute(2e-5));
    let mut w = b.build().unwrap();
    assert_eq!(w.neighbours().candidates().0, 0);
    let s0 = w.clumps().state(0);
    let pi0 = s0.quat.inverse() * s0.ang_mom;
    let e0 = w.kinetic_energy();
    let mut omega_dirs = Vec::new();
    let t_end = 1.0;
    for _ in 0..10 {
        w.advance(t_end / 10.0).unwrap();
        let s = w.clumps().state(0);
        assert!(
            (s.ang_mom - s0.ang_mom).norm() <= 1e-12 * s0.ang_mom.norm(),
            "L drifted: {:?} vs {:?}",
            s.ang_mom,
            s0.ang_mom
        );
        let e = w.kinetic_energy();
        assert!(rel(e, e0) < 1e-4, "energy {e} vs {e0}");
        omega_dirs.push((s.quat.inverse() * s.omega).normalize());
        // Neighbour list never holds a same-clump pair, so no internal forces.
        assert_eq!(w.neighbours().candidates().0, 0);
    }
    let s = w.clumps().state(0);
    let pi = s.quat.inverse() * s.ang_mom;
    let reference = euler_rk4(pi0, s0.principal, t_end, 200_000);
    println!("free clump: body pi = {pi:?}, RK4 Euler = {reference:?}, |L| = {:e}", s0.ang_mom.norm());
    assert!((pi - reference).norm() < 2e-3 * pi0.norm());
    // It really tumbled: the body-frame spin axis changed by a large angle.
    let min_dot = omega_dirs.iter().map(|d| d.dot(&omega_dirs[0]).abs()).fold(1.0, f64::min);
    assert!(min_dot < 0.5, "no tumbling: {min_dot}");
    // Centre of mass moves uniformly.
    assert!((s.pos.x - 0.1 * t_end).abs() < 1e-12);
}

#[test]
fn clump_dropped_on_a_plane_comes_to_rest_without_gaining_energy() {
    let mut b = WorldBuilder::new();
    let m = b.add_material("soy", grain()).unwrap();
    b.set_interaction(m, m, InteractionPair { restitution: 0.5, friction: 0.5, rolling_friction: 0.01 }).unwrap();
    b.add_wall(Wall::plane("floor", [0.0; 3], [0.0, 0.0, 1.0], m).unwrap());
    // Three equal spheres in a triangle (seed 000's 3-sphere soil particle, scaled to r = 3 mm):
    // a tripod that can rest on the plane.
    let sh = b.add_shape("soil3", &library("soil_3_triangle").unwrap(), m).unwrap();
    let h0 = 0.03;
    b.add_clump(ClumpPlacement {
        shape: sh,
        scale: 0.3,
        pos: [0.0, 0.0, h0],
        quat: [0.9, 0.3, 0.2, 0.1f64].map(|c| c / (0.81f64 + 0.09 + 0.04 + 0.01).sqrt()),
        vel: [0.05, 0.0, 0.0],
        omega: [3.0, -5.0, 1.0],
    });
    b.time_step(TimeStep::FractionOfRayleigh(0.2));
    let mut w = b.build().unwrap();
    let e0 = w.kinetic_energy() + w.potential_energy();
    let mass = w.total_mass();
    for _ in 0..60 {
        w.advance(0.025).unwrap();
        let e = w.kinetic_energy() + w.potential_energy();
        assert!(e <= e0 + 1e-9 * mass * 9.81 * h0, "energy rose: {e} > {e0}");
    }
    let s = w.clumps().state(0);
    let ke = w.kinetic_energy();
    let p = w.particles();
    let bottom = (0..p.len()).map(|i| p.positions()[i].z - p.radii()[i]).fold(f64::INFINITY, f64::min);
    println!(
        "dropped clump at rest: KE = {ke:e} J, |L| = {:e}, lowest sphere bottom z = {bottom:e} m, COM z = {}",
        s.ang_mom.norm(),
        s.pos.z
    );
    assert!(ke < 1e-6 * mass * 9.81 * h0);
    assert!(s.ang_mom.norm() < 1e-9);
    // Resting on the floor: the lowest sphere touches it with a small static overlap.
    assert!(bottom < 0.0 && bottom > -2e-5, "{bottom}");
    // The tripod lies flat: its axis of largest inertia (the triangle's normal) is vertical.
    let axis3 = s.quat * Vector3::z();
    assert!(axis3.z.abs() > 0.99, "{axis3:?}");
}

/// The small bed plus soybean clumps poured by a factory during the run.
fn bed_with_clump_factory() -> String {
    crate::common::small_bed_toml(200)
        + r#"
[[shapes]]
name = "soy"
library = "soybean_5"
[[factories]]
name = "seeds"
region = { kind = "box", min = [0.01, 0.01, 0.1], max = [0.09, 0.09, 0.16] }
shape = "soy"
size = { kind = "normal", mean = 1.0, std_dev = 0.05 }
count = 40
rate = 800.0
velocity = [0.0, 0.0, -0.5]
"#
}

#[test]
fn clumps_from_a_factory_are_thread_count_independent_and_restore_bit_identically() {
    let toml = bed_with_clump_factory();
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        pool.install(|| {
            let mut w = fmu_dem::World::new(&fmu_dem::Scenario::from_toml_str(&toml).unwrap()).unwrap();
            w.advance(0.06).unwrap();
            w
        })
    };
    let mut a = run(1);
    let b = run(2);
    assert!(a.clumps().len() > 20, "{}", a.clumps().len());
    assert_eq!(crate::common::state_bits(&a), crate::common::state_bits(&b));
    let saved = a.save_state().unwrap();
    let mut c = fmu_dem::World::restore_state(&saved).unwrap();
    a.advance(0.03).unwrap();
    c.advance(0.03).unwrap();
    assert_eq!(crate::common::state_bits(&a), crate::common::state_bits(&c));
    assert_eq!(a.clumps().len(), 40);
    // Unknown keys and bad references are refused, naming the entry.
    let bad = |extra: &str, what: &str| {
        let e = fmu_dem::Scenario::from_toml_str(&(crate::common::small_bed_toml(10) + extra)).unwrap_err().to_string();
        assert!(e.contains(what), "{e}");
    };
    bad("[[shapes]]\nname = \"x\"\nlibrary = \"banana\"\n", "shapes.x.library");
    bad("[[shapes]]\nname = \"x\"\nlibrary = \"soil_1\"\ncolour = 3\n", "colour");
    bad(
        "[[factories]]\nname = \"f\"\nregion = { kind = \"box\", min = [0.0, 0.0, 0.0], max = [0.1, 0.1, 0.1] }\nshape = \"nope\"\nsize = { kind = \"fixed\", value = 1.0 }\ncount = 3\n",
        "factories.f.shape",
    );
    bad(
        "[[factories]]\nname = \"f\"\nregion = { kind = \"box\", min = [0.0, 0.0, 0.0], max = [0.1, 0.1, 0.1] }\nsize = { kind = \"fixed\", value = 0.004 }\ncount = 3\nmass = 1.0\n",
        "factories.f.count",
    );
}
