//! Seed 001's straw of rigid elements (straw.rs) against hand calculation: the element's mass
//! and inertia against the union of its spheres integrated along the axis, a cantilevered straw
//! bending only at its bonds (chain of rigid links with rotational springs k_b = Sn π R⁴/4 and
//! shear springs k_s = St π R²), a hanging straw stretching only in its bonds (k_a = Sn π R²),
//! breakage at σc A, and the stable time step of the rigid elements against the old chain of
//! spheres joined by 10× stiffer bonds.

use std::f64::consts::PI;

use fmu_dem::straw::StrawSpec;
use fmu_dem::{BondParams, InteractionPair, Material, ParticleSpec, Scenario, TimeStep, World, WorldBuilder};

use crate::common::{rel, MATERIALS};

const R: f64 = 0.0025;
const S: f64 = 0.003;
const RHO: f64 = 153.0;

/// A 0.2 × 0.2 × 0.3 m container without bed particles or tools, seed 001's straw material
/// (ρ = 153 kg/m³, G = 1 MPa, ν = 0.4: E = 2.8 MPa) and `[bonds]` of the given stiffness.
fn straw_toml(dt: f64, sn: f64, st: f64) -> String {
    format!(
        r#"
{MATERIALS}
[container]
size = [0.2, 0.2, 0.3]
[bed]
radius = 0.005
count = 0
[simulation]
dt = {dt:e}
max_speed = 50.0
[straw]
material = {{ density = 153.0, youngs_modulus = 2.8e6, poisson = 0.4 }}
straw_straw = {{ restitution = 0.21, friction = 0.19, rolling_friction = 0.09 }}
straw_soil = {{ restitution = 0.6, friction = 0.55, rolling_friction = 0.2 }}
straw_tool = {{ restitution = 0.3, friction = 0.3, rolling_friction = 0.01 }}
mass_per_area = 0.6
[bonds]
normal_stiffness = {sn:e}
tangential_stiffness = {st:e}
critical_normal_stress = 4.3e7
critical_shear_stress = 1.26e7
"#
    )
}

fn setup(dt: f64, sn: f64, st: f64) -> (World, StrawSpec, BondParams) {
    let s = Scenario::from_toml_str(&straw_toml(dt, sn, st)).unwrap();
    let w = World::new(&s).unwrap();
    (w, s.straw.clone().unwrap(), s.bonds.as_ref().unwrap().params())
}

/// Volume [m³] and moments of inertia per unit density (axial, transverse about the middle)
/// [m⁵] of `n` spheres of radius R in a row at pitch S, integrated exactly along the axis: the
/// union's cross-section is a disc of radius² ρ² = R² − u² (u from the nearest centre), the
/// cells of the centres meet halfway; V = ∫π ρ² dx, I_x = ∫π ρ⁴/2 dx, I_y = ∫(π ρ⁴/4 + π ρ² x²) dx.
fn row_of_spheres(n: usize) -> (f64, f64, f64) {
    let (mut v, mut ix, mut iy) = (0.0, 0.0, 0.0);
    let r2 = R * R;
    for k in 0..n {
        let c = (k as f64 - 0.5 * (n - 1) as f64) * S;
        let lo = if k == 0 { -R } else { -0.5 * S };
        let hi = if k == n - 1 { R } else { 0.5 * S };
        let p2 = |u: f64| r2 * u - u.powi(3) / 3.0;
        let p4 = |u: f64| r2 * r2 * u - 2.0 * r2 * u.powi(3) / 3.0 + u.powi(5) / 5.0;
        // ∫ (R² − u²)(u + c)² du
        let px = |u: f64| {
            r2 * u.powi(3) / 3.0 + c * r2 * u * u + c * c * r2 * u
                - u.powi(5) / 5.0
                - c * u.powi(4) / 2.0
                - c * c * u.powi(3) / 3.0
        };
        v += PI * (p2(hi) - p2(lo));
        ix += PI / 2.0 * (p4(hi) - p4(lo));
        iy += PI / 4.0 * (p4(hi) - p4(lo)) + PI * (px(hi) - px(lo));
    }
    (v, ix, iy)
}

/// Clamp the straw's first sphere to an anchor one diameter behind it (a bond like the others,
/// unbreakable).
fn clamp(w: &mut World, first: u32, start: [f64; 3], dir: [f64; 3], bonds: &BondParams) {
    let anchor = [start[0] - 2.0 * R * dir[0], start[1] - 2.0 * R * dir[1], start[2] - 2.0 * R * dir[2]];
    let p = BondParams { critical_normal_stress: f64::INFINITY, critical_shear_stress: f64::INFINITY, ..*bonds };
    w.add_anchor_bond(first, anchor, p).unwrap();
}

/// Raise gravity smoothly to `g` over `ramp` s, g(t) = g (1 − cos(π t/ramp))/2, then hold it for
/// `hold` s; returns the time-mean of `f` over the hold (the undamped oscillation about the
/// static state averages out).
fn ramp_and_mean<const N: usize>(
    w: &mut World,
    g: f64,
    ramp: f64,
    hold: f64,
    f: impl Fn(&World) -> [f64; N],
) -> [f64; N] {
    let dt = w.dt();
    let n_ramp = (ramp / dt).round() as usize;
    for k in 0..n_ramp {
        let t = k as f64 * dt;
        w.set_gravity([0.0, 0.0, -0.5 * g * (1.0 - (PI * t / ramp).cos())]).unwrap();
        w.advance(dt).unwrap();
    }
    w.set_gravity([0.0, 0.0, -g]).unwrap();
    let n_hold = (hold / dt).round() as usize;
    let mut sum = [0.0; N];
    for _ in 0..n_hold {
        w.advance(dt).unwrap();
        for (s, v) in sum.iter_mut().zip(f(w)) {
            *s += v;
        }
    }
    sum.map(|s| s / n_hold as f64)
}

/// Largest deviation of a centre distance within an element from the sphere spacing [m].
fn element_distortion(w: &World, first: usize, elements: usize) -> f64 {
    let x = w.particles().positions();
    let mut worst: f64 = 0.0;
    for e in 0..elements {
        for k in 0..4 {
            let i = first + 5 * e + k;
            worst = worst.max(((x[i + 1] - x[i]).norm() - S).abs());
        }
    }
    worst
}

#[test]
fn straw_element_mass_and_inertia_are_those_of_the_union_of_its_spheres() {
    let (mut w, spec, bonds) = setup(2e-5, 1.2e7, 1.0e7);
    w.add_straw(&spec, &bonds, [0.05, 0.1, 0.01], [1.0, 0.0, 0.0]).unwrap();
    let (v, ix, iy) = row_of_spheres(5);
    // The lens closed form of StrawSpec::volume (what the sphere-chain straw weighed).
    let lens = PI * (4.0 * R + S) * (2.0 * R - S).powi(2) / 12.0;
    assert!(rel(v, 5.0 * 4.0 / 3.0 * PI * R.powi(3) - 4.0 * lens) < 1e-12);
    assert!(rel(spec.volume(), 5.0 * v) < 1e-12);
    let c = w.clumps();
    assert_eq!(c.len(), 5);
    let st = c.state(0);
    println!(
        "straw element: mass {:.6e} kg (ρ V {:.6e}), principal {:.5e} {:.5e} {:.5e} kg m2 (axis {:.5e}, transverse {:.5e})",
        st.mass,
        RHO * v,
        st.principal[0],
        st.principal[1],
        st.principal[2],
        RHO * ix,
        RHO * iy
    );
    assert!(rel(st.mass, RHO * v) < 1e-4, "{} vs {}", st.mass, RHO * v);
    assert!(rel(w.total_mass(), RHO * spec.volume()) < 1e-4);
    assert!(rel(st.principal[0], RHO * ix) < 1e-4);
    assert!(rel(st.principal[1], RHO * iy) < 1e-4 && rel(st.principal[2], RHO * iy) < 1e-4);
    // 25 spheres, 4 bonds (one per joint between touching end spheres), 85 mm long.
    let p = w.particles();
    assert_eq!((p.len(), w.bonds().len()), (25, 4));
    assert!(((p.positions()[24] - p.positions()[0]).norm() + 2.0 * R - 0.085).abs() < 1e-12);
    for b in w.bonds().bonds() {
        let fmu_dem::BondEnd::Particle(j) = b.b else { panic!("anchor") };
        assert_eq!((b.a % 5, j), (4, b.a + 1));
    }
    // The former sphere-chain key is refused as unknown.
    let old = straw_toml(2e-5, 1.2e7, 1.0e7)
        .replace("mass_per_area = 0.6", "mass_per_area = 0.6\nelement_stiffness_factor = 10.0");
    let e = Scenario::from_toml_str(&old).unwrap_err().to_string();
    assert!(e.contains("element_stiffness_factor"), "{e}");
}

#[test]
fn cantilevered_straw_bends_only_at_its_bonds() {
    // 1000× the paper's stiffness per area keeps the deflection linear (root rotation 2.4e-4).
    let (mut w, spec, bonds) = setup(2e-6, 1.2e10, 1.0e10);
    let start = [0.05, 0.1, 0.15];
    let first = w.add_straw(&spec, &bonds, start, [1.0, 0.0, 0.0]).unwrap();
    clamp(&mut w, first, start, [1.0, 0.0, 0.0], &bonds);
    let z0: Vec<f64> = (0..5).map(|e| w.clumps().state(e).pos.z).collect();
    let g = 9.81;
    let i0 = first as usize;
    let mean = ramp_and_mean::<6>(&mut w, g, 0.03, 0.05, |w| {
        let x = w.particles().positions();
        let mut v = [0.0; 6];
        // Slope of each element (its first to last sphere), then the tip element's deflection.
        for (e, s) in v.iter_mut().take(5).enumerate() {
            let d = x[i0 + 5 * e + 4] - x[i0 + 5 * e];
            *s = -d.z / d.norm();
        }
        v[5] = z0[4] - w.clumps().state(4).pos.z;
        v
    });
    // Hand calculation: joints j = 0 (root) .. 4 at x_j = j·p from the root bond point, element
    // middles at (e + ½) p, element weight W; joint moment M_j = Σ_{e≥j} W (X_e − x_j), shear
    // V_j = (5 − j) W; slope of element e = Σ_{j≤e} M_j/k_b; tip deflection
    // Σ_j [V_j/k_s + M_j/k_b (X_4 − x_j)].
    let lens = PI * (4.0 * R + S) * (2.0 * R - S).powi(2) / 12.0;
    let weight = RHO * (5.0 * 4.0 / 3.0 * PI * R.powi(3) - 4.0 * lens) * g;
    let pitch = 4.0 * S + 2.0 * R;
    let kb = bonds.normal_stiffness * PI * R.powi(4) / 4.0;
    let ks = bonds.tangential_stiffness * PI * R * R;
    let xm = |e: usize| (e as f64 + 0.5) * pitch;
    let moment = |j: usize| (j..5).map(|e| weight * (xm(e) - j as f64 * pitch)).sum::<f64>();
    let tip: f64 = (0..5).map(|j| (5 - j) as f64 * weight / ks + moment(j) / kb * (xm(4) - j as f64 * pitch)).sum();
    println!("cantilevered straw: tip deflection {:.5e} m, rigid links with rotational springs {tip:.5e} m", mean[5]);
    assert!(rel(mean[5], tip) < 0.02, "{} vs {tip}", mean[5]);
    for (e, got) in mean.iter().take(5).enumerate() {
        let slope: f64 = (0..=e).map(|j| moment(j) / kb).sum();
        println!("  element {e}: slope {got:.5e} rad, hand {slope:.5e} rad");
        assert!(rel(*got, slope) < 0.02, "element {e}: {got} vs {slope}");
    }
    // The elements themselves do not deform.
    let d = element_distortion(&w, i0, 5);
    assert!(d < 1e-15, "element distortion {d:e} m");
}

#[test]
fn hanging_straw_stretches_only_in_its_bonds() {
    let (mut w, spec, bonds) = setup(2e-6, 1.2e10, 1.0e10);
    let (start, dir) = ([0.1, 0.1, 0.25], [0.0, 0.0, -1.0]);
    let first = w.add_straw(&spec, &bonds, start, dir).unwrap();
    clamp(&mut w, first, start, dir, &bonds);
    let i0 = first as usize;
    let mean = ramp_and_mean::<5>(&mut w, 9.81, 0.01, 0.01, |w| {
        // Joint 0: the first sphere's drop from its place; joints 1..4: the gap between the
        // touching end spheres beyond 2R.
        let x = w.particles().positions();
        let mut v = [start[2] - x[i0].z, 0.0, 0.0, 0.0, 0.0];
        for (j, s) in v.iter_mut().enumerate().skip(1) {
            *s = (x[i0 + 5 * j] - x[i0 + 5 * j - 1]).norm() - 2.0 * R;
        }
        v
    });
    let lens = PI * (4.0 * R + S) * (2.0 * R - S).powi(2) / 12.0;
    let weight = RHO * (5.0 * 4.0 / 3.0 * PI * R.powi(3) - 4.0 * lens) * 9.81;
    let ka = bonds.normal_stiffness * PI * R * R;
    for (j, got) in mean.iter().enumerate() {
        let expect = (5 - j) as f64 * weight / ka;
        println!("hanging straw: joint {j} stretch {got:.5e} m, hand calculation {expect:.5e} m");
        assert!(rel(*got, expect) < 0.02, "joint {j}: {got} vs {expect}");
    }
    let d = element_distortion(&w, i0, 5);
    assert!(d < 1e-15, "element distortion {d:e} m");
}

#[test]
fn straw_bond_between_rigid_elements_breaks_at_critical_stress_times_area() {
    let (mut w, mut spec, bonds) = setup(2e-6, 1.2e10, 1.0e10);
    spec.elements = 2;
    let sigma_c = 1.0e3;
    let weak = BondParams { critical_normal_stress: sigma_c, critical_shear_stress: 1e9, ..bonds };
    let (start, dir) = ([0.1, 0.1, 0.25], [0.0, 0.0, -1.0]);
    let first = w.add_straw(&spec, &weak, start, dir).unwrap();
    clamp(&mut w, first, start, dir, &bonds);
    let dt = w.dt();
    let rate = 2.0e4; // m/s² per s, slow against the axial period (about 0.1 ms)
    let mut g_break = None;
    for k in 0..100_000 {
        let g = rate * k as f64 * dt;
        w.set_gravity([0.0, 0.0, -g]).unwrap();
        w.advance(dt).unwrap();
        if w.bonds().broken_count() > 0 {
            g_break = Some(g);
            break;
        }
    }
    let g = g_break.expect("the straw bond did not break");
    let lower = w.clumps().state(1).mass;
    let load = lower * g;
    let area = PI * R * R;
    println!(
        "straw joint broke at {load:.5e} N (lower element {lower:.4e} kg at g = {g:.2} m/s2), σc A = {:.5e} N",
        sigma_c * area
    );
    assert!(rel(load, sigma_c * area) < 0.01, "{load} vs {}", sigma_c * area);
    let broken: Vec<_> = w.bonds().bonds().iter().filter(|b| !b.intact()).collect();
    assert_eq!(broken.len(), 1);
    assert!(matches!(broken[0].b, fmu_dem::BondEnd::Particle(_)), "the anchor must hold");
    // The lower element falls away freely; the upper one stays clamped.
    let z1 = w.clumps().state(1).pos.z;
    w.set_gravity([0.0, 0.0, -9.81]).unwrap();
    w.advance(0.01).unwrap();
    assert!(w.clumps().state(1).pos.z < z1 - 1e-4);
    assert_eq!(w.bonds().broken_count(), 1);
}

#[test]
fn rigid_elements_allow_a_larger_time_step_than_the_stiff_bond_chain() {
    // Seed 001's straw and bonds.
    let (sn, st) = (1.2e7, 1.0e7);
    let (mut w, spec, bonds) = setup(1e-6, sn, st);
    w.add_straw(&spec, &bonds, [0.05, 0.1, 0.01], [1.0, 0.0, 0.0]).unwrap();
    let straw = w.materials().find("straw").unwrap();
    let t_r = w.materials().material(straw).rayleigh_time(R);
    let rayleigh_dt = 0.4 * t_r;
    let rigid_dt = w.bonds().max_dt();
    // The former model: 25 free spheres (density scaled to the union's mass), the spheres of an
    // element joined by 10× stiffer unbreakable bonds, the elements by the straw bonds.
    let build = |dt: f64| {
        let mut b = WorldBuilder::new();
        let vs = 4.0 / 3.0 * PI * R.powi(3);
        let rho = RHO * spec.volume() / (25.0 * vs);
        let m = b.add_material("straw", Material { density: rho, youngs_modulus: 2.8e6, poisson: 0.4 }).unwrap();
        b.set_interaction(m, m, InteractionPair { restitution: 0.21, friction: 0.19, rolling_friction: 0.0 }).unwrap();
        for o in spec.offsets() {
            b.add_particle(ParticleSpec::at_rest([o, 0.0, 0.0], R, m));
        }
        let inner = BondParams {
            normal_stiffness: 10.0 * sn,
            tangential_stiffness: 10.0 * st,
            critical_normal_stress: f64::INFINITY,
            critical_shear_stress: f64::INFINITY,
            radius_factor: 1.0,
        };
        for k in 1..25u32 {
            b.add_bond(k - 1, k, if k % 5 == 0 { bonds } else { inner });
        }
        b.time_step(TimeStep::Absolute(dt)).gravity([0.0; 3]);
        b.build()
    };
    let chain_dt = build(1e-7).unwrap().bonds().max_dt();
    println!(
        "straw time step: Rayleigh 0.4 T_R = {rayleigh_dt:.4e} s; bond-limited: rigid elements {rigid_dt:.4e} s, \
         stiff-bond chain {chain_dt:.4e} s; usable: rigid {:.4e} s, chain {:.4e} s",
        rigid_dt.min(rayleigh_dt),
        chain_dt.min(rayleigh_dt)
    );
    assert!(rigid_dt > rayleigh_dt, "the rigid straw should be Rayleigh-limited");
    assert!(chain_dt < rayleigh_dt, "the stiff-bond chain is bond-limited");
    assert!(rigid_dt.min(rayleigh_dt) > 1.5 * chain_dt.min(rayleigh_dt));
    // At twice its bond limit (still below the Rayleigh limit of its lighter spheres) the chain
    // is refused; at 0.4 T_R the rigid straw falls onto the floor and comes to rest there.
    let e = build(2.0 * chain_dt).unwrap_err().to_string();
    assert!(e.contains("stiffest bond"), "{e}");
    let (mut w, spec, bonds) = setup(rayleigh_dt, sn, st);
    w.add_straw(&spec, &bonds, [0.05, 0.1, 0.02], [1.0, 0.0, 0.0]).unwrap();
    w.advance(0.3).unwrap();
    let p = w.particles();
    let top = p.positions().iter().map(|x| x.z).fold(f64::NEG_INFINITY, f64::max);
    println!("rigid straw at dt = 0.4 T_R after 0.3 s: highest centre {top:.5} m, max speed {:.3e} m/s", w.max_speed());
    assert!(w.max_speed() < 0.05, "{}", w.max_speed());
    assert!(top < 1.1 * R, "the straw should lie on the floor: {top}");
    assert_eq!(w.bonds().intact_count(), 4);
    // Bonds 1000× stiffer need dt <= 0.5/ω ≈ 2.6e-6 s between rigid elements: refused at 2e-5 s.
    let (mut w, spec, bonds) = setup(2e-5, 1.2e10, 1.0e10);
    let e = w.add_straw(&spec, &bonds, [0.05, 0.1, 0.02], [1.0, 0.0, 0.0]).unwrap_err().to_string();
    assert!(e.contains("rigid straw elements") && e.contains("0.5/ω"), "{e}");
    assert_eq!(w.particle_count(), 0, "a refused straw adds nothing");
}
