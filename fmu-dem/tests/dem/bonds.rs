//! Bonding V2 (bond.rs) against hand calculation: axial stiffness of a hanging chain
//! (stretch of joint k = load below it / (Sn A)), a cantilever chain (joint rotation M/(Sn J/2)
//! plus shear slip V/(St A), summed to the tip as a discrete Timoshenko beam), a single
//! anchored sphere in shear, breakage of a chain under slowly rising tension at σc A, broken
//! bonds staying broken, bonded overlapping spheres at rest, and the straw layer of seed 001
//! (rigid elements: mass per area, no initial overlaps, 1 and 2 threads bit-identical, save and
//! restore bit-identical; see straw.rs for the single straw).

use fmu_dem::{BondParams, InteractionPair, Material, ParticleSpec, Scenario, TimeStep, World, WorldBuilder};

use crate::common::{rel, small_bed_toml, state_bits};

const R: f64 = 0.0025;
const RHO: f64 = 1000.0;

fn stiff() -> BondParams {
    BondParams {
        normal_stiffness: 1.0e10,
        tangential_stiffness: 8.0e9,
        critical_normal_stress: f64::INFINITY,
        critical_shear_stress: f64::INFINITY,
        radius_factor: 1.0,
    }
}

fn mass() -> f64 {
    RHO * 4.0 / 3.0 * std::f64::consts::PI * R.powi(3)
}

/// Spheres at `centres`, each bonded to the next, the first clamped to an anchor at `anchor`.
fn chain(anchor: [f64; 3], centres: &[[f64; 3]], p: BondParams, g: [f64; 3], dt: f64) -> World {
    let mut b = WorldBuilder::new();
    let m = b.add_material("stem", Material { density: RHO, youngs_modulus: 1e7, poisson: 0.3 }).unwrap();
    b.set_interaction(m, m, InteractionPair { restitution: 0.5, friction: 0.3, rolling_friction: 0.0 }).unwrap();
    for &c in centres {
        b.add_particle(ParticleSpec::at_rest(c, R, m));
    }
    b.add_anchor_bond(0, anchor, p);
    for k in 1..centres.len() as u32 {
        b.add_bond(k - 1, k, p);
    }
    b.time_step(TimeStep::Absolute(dt)).gravity(g).max_speed(1e3);
    b.build().unwrap()
}

/// Time-mean of `f(world) - f(initial)` over `steps` steps (the undamped oscillation about the
/// static position averages out).
fn mean_displacement(w: &mut World, steps: usize, f: impl Fn(&World) -> f64) -> f64 {
    let x0 = f(w);
    let dt = w.dt();
    let mut s = 0.0;
    for _ in 0..steps {
        w.advance(dt).unwrap();
        s += f(w) - x0;
    }
    s / steps as f64
}

#[test]
fn axial_stiffness_of_a_hanging_chain() {
    let p = stiff();
    let n = 3;
    let l = 2.0 * R;
    let centres: Vec<[f64; 3]> = (1..=n).map(|k| [0.0, 0.0, -(k as f64) * l]).collect();
    let g = 9.81;
    let mut w = chain([0.0; 3], &centres, p, [0.0, 0.0, -g], 1e-6);
    // Joint k carries the weight of the n - k + 1 spheres below it.
    let ka = p.normal_stiffness * std::f64::consts::PI * R * R;
    let expect: f64 = (1..=n).map(|k| (n - k + 1) as f64 * mass() * g / ka).sum();
    let got = -mean_displacement(&mut w, 60_000, |w| w.particles().positions()[n - 1].z);
    println!(
        "hanging chain of {n}: tip stretch {got:.5e} m, hand calculation {expect:.5e} m (k = Sn A = {ka:.4e} N/m)"
    );
    assert!(rel(got, expect) < 0.01, "{got} vs {expect}");
    // The top bond's normal force oscillates about the weight of the chain (tension < 0).
    assert!(w.bonds().bonds().iter().all(|b| b.intact()));
}

#[test]
fn cantilever_chain_against_discrete_beam_theory() {
    let p = stiff();
    let n = 4;
    let l = 2.0 * R;
    let centres: Vec<[f64; 3]> = (1..=n).map(|k| [k as f64 * l, 0.0, 0.0]).collect();
    let g = 9.81;
    let mut w = chain([0.0; 3], &centres, p, [0.0, 0.0, -g], 1e-6);
    let (area, j) = (std::f64::consts::PI * R * R, 0.5 * std::f64::consts::PI * R.powi(4));
    let (ks, kb) = (p.tangential_stiffness * area, p.normal_stiffness * 0.5 * j);
    let mg = mass() * g;
    let x_tip = n as f64 * l;
    let mut expect = 0.0;
    for k in 1..=n {
        let xc = (k as f64 - 0.5) * l;
        let shear = (n - k + 1) as f64 * mg;
        let moment: f64 = (k..=n).map(|s| mg * (s as f64 * l - xc)).sum();
        expect += shear / ks + moment / kb * (x_tip - xc);
    }
    // Continuous Euler-Bernoulli beam under its own weight, E I = Sn L (π R⁴/4): w ℓ⁴/(8 E I).
    let ei = p.normal_stiffness * l * std::f64::consts::PI * R.powi(4) / 4.0;
    let beam = (mg / l) * x_tip.powi(4) / (8.0 * ei);
    let got = -mean_displacement(&mut w, 80_000, |w| w.particles().positions()[n - 1].z);
    println!(
        "cantilever of {n}: tip deflection {got:.5e} m, discrete joints {expect:.5e} m, continuous beam {beam:.5e} m"
    );
    assert!(rel(got, expect) < 0.01, "{got} vs {expect}");
}

#[test]
fn tangential_stiffness_of_one_anchored_sphere() {
    let p = stiff();
    let l = 2.0 * R;
    let g = 9.81;
    let mut w = chain([0.0; 3], &[[l, 0.0, 0.0]], p, [0.0, 0.0, -g], 1e-6);
    let (area, j) = (std::f64::consts::PI * R * R, 0.5 * std::f64::consts::PI * R.powi(4));
    let mg = mass() * g;
    // Shear slip V/(St A) plus the rotation about the bond point (moment mg L/2) times L/2.
    let expect = mg / (p.tangential_stiffness * area) + mg * (0.5 * l) * (0.5 * l) / (p.normal_stiffness * 0.5 * j);
    let got = -mean_displacement(&mut w, 40_000, |w| w.particles().positions()[0].z);
    println!("anchored sphere in shear: deflection {got:.5e} m, hand calculation {expect:.5e} m");
    assert!(rel(got, expect) < 0.01, "{got} vs {expect}");
}

#[test]
fn chain_breaks_at_critical_stress_times_area_and_stays_broken() {
    let sigma_c = 1.0e3;
    let p = BondParams { critical_normal_stress: sigma_c, critical_shear_stress: 1e9, ..stiff() };
    let n = 2;
    let l = 2.0 * R;
    let centres: Vec<[f64; 3]> = (1..=n).map(|k| [0.0, 0.0, -(k as f64) * l]).collect();
    let dt = 1e-6;
    let mut w = chain([0.0; 3], &centres, p, [0.0; 3], dt);
    let area = std::f64::consts::PI * R * R;
    let rate = 1500.0; // m/s² per s: g(t) = rate t, slow against the bond period
    let mut g_break = None;
    for k in 0..300_000 {
        let g = rate * (k as f64 * dt);
        w.set_gravity([0.0, 0.0, -g]).unwrap();
        w.advance(dt).unwrap();
        if w.bonds().broken_count() > 0 {
            g_break = Some(g);
            break;
        }
    }
    let g = g_break.expect("the chain did not break");
    // The top (anchor) bond carries the whole chain and breaks first.
    let top = w.bonds().bonds().iter().find(|b| matches!(b.b, fmu_dem::BondEnd::Anchor(_))).unwrap();
    assert!(!top.intact());
    assert!(top.stress[0] > sigma_c);
    assert_eq!(w.bonds().intact_count(), n - 1);
    let load = n as f64 * mass() * g;
    println!("chain under rising tension broke at {load:.5e} N, sigma_c A = {:.5e} N", sigma_c * area);
    assert!(rel(load, sigma_c * area) < 0.01, "{load} vs {}", sigma_c * area);
    // Broken stays broken while the chain falls on.
    let t_break = top.broken_at;
    w.advance(1e-3).unwrap();
    assert!(w.bonds().bonds().iter().any(|b| b.broken_at == t_break && t_break.is_some()));
    assert_eq!(w.bonds().broken_count(), 1);
}

#[test]
fn bonded_overlapping_spheres_stay_at_rest() {
    // A straw element's neighbours: centres 3 mm apart, diameter 5 mm (2 mm overlap).
    let build = |bonded: bool| {
        let mut b = WorldBuilder::new();
        let m = b.add_material("straw", Material { density: 153.0, youngs_modulus: 2.8e6, poisson: 0.4 }).unwrap();
        b.set_interaction(m, m, InteractionPair { restitution: 0.2, friction: 0.2, rolling_friction: 0.0 }).unwrap();
        b.add_particle(ParticleSpec::at_rest([0.0; 3], R, m));
        b.add_particle(ParticleSpec::at_rest([0.003, 0.0, 0.0], R, m));
        if bonded {
            b.add_bond(0, 1, BondParams { critical_normal_stress: 4.3e7, critical_shear_stress: 1.26e7, ..stiff() });
        }
        b.time_step(TimeStep::Absolute(1e-6)).gravity([0.0; 3]).max_speed(1e3);
        b.build().unwrap()
    };
    let mut w = build(true);
    let before = state_bits(&w);
    w.advance(1e-3).unwrap();
    assert_eq!(state_bits(&w), before, "a bonded pair at rest must stay at rest");
    assert_eq!(w.contact_count().0, 0);
    let mut free = build(false);
    free.advance(1e-3).unwrap();
    assert!(free.particles().velocities()[1].x > 0.1, "unbonded overlapping spheres are pushed apart");
}

fn straw_toml(threads_note: &str) -> String {
    let base = small_bed_toml(150).replace("dt_fraction_of_rayleigh = 0.2", "dt = 1.0e-5");
    format!(
        r#"{base}
# {threads_note}
[straw]
material = {{ density = 153.0, youngs_modulus = 2.8e6, poisson = 0.4 }}
straw_straw = {{ restitution = 0.21, friction = 0.19, rolling_friction = 0.09 }}
straw_soil = {{ restitution = 0.6, friction = 0.55, rolling_friction = 0.2 }}
straw_tool = {{ restitution = 0.3, friction = 0.3, rolling_friction = 0.01 }}
mass_per_area = 0.6
seed = 5
settle_time = 0.02

[bonds]
normal_stiffness = 1.2e7
tangential_stiffness = 1.0e7
critical_normal_stress = 4.3e7
critical_shear_stress = 1.26e7
"#
    )
}

#[test]
fn straw_layer_of_seed_001_mass_per_area_and_determinism() {
    let s = Scenario::from_toml_str(&straw_toml("")).unwrap();
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        pool.install(|| {
            let mut w = World::new(&s).unwrap();
            w.settle(0.05).unwrap();
            let n_bed = w.particle_count();
            let rep = w.lay_straw(s.straw.as_ref().unwrap(), &s.bonds.as_ref().unwrap().params()).unwrap();
            let p = w.particles();
            // No two spheres of different straws overlap at placement; all inside the footprint.
            for a in n_bed..p.len() {
                let xa = p.positions()[a];
                assert!(xa.x - R >= 0.0 && xa.x + R <= 0.1 && xa.y - R >= 0.0 && xa.y + R <= 0.1);
                for b in a + 1..p.len() {
                    if (a - n_bed) / 25 != (b - n_bed) / 25 {
                        assert!((p.positions()[b] - xa).norm() >= 2.0 * R, "straw spheres {a} and {b} overlap");
                    }
                }
            }
            // The straw is the only clump kind here: its rigid elements.
            let straw_mass = w.clumps().total_mass();
            assert_eq!(w.clumps().len(), rep.elements);
            // A zone over everything, straw only, weighs the straw (same summation order) and
            // counts each rigid element once.
            let straw_id = w.materials().find("straw").unwrap().0;
            let all = fmu_dem::Aabb::everything();
            let (zm, zn) = fmu_dem::measure::zones::zone_mass_count(&w, &all, Some(straw_id));
            assert_eq!((zm, zn), (straw_mass, rep.elements));
            w.advance(0.02).unwrap();
            (rep, straw_mass, state_bits(&w), w.bonds().intact_count())
        })
    };
    let (rep, straw_mass, bits1, intact) = run(1);
    let (_, _, bits2, _) = run(2);
    // One straw: 153 kg/m³ × (25 spheres − 20 lenses at 3 mm).
    let lens = std::f64::consts::PI * (4.0 * R + 0.003) * (2.0 * R - 0.003).powi(2) / 12.0;
    let m_straw = 153.0 * (25.0 * 4.0 / 3.0 * std::f64::consts::PI * R.powi(3) - 20.0 * lens);
    let area = 0.1 * 0.1;
    println!(
        "straw layer: {} straws ({} spheres, {} bonds, top {:.4} m), {:.4} kg/m2",
        rep.straws,
        rep.spheres,
        rep.bonds,
        rep.top,
        straw_mass / area
    );
    // The elements' mass is integrated over the union of their spheres (clump.rs quadrature).
    assert!(rel(rep.straw_mass, m_straw) < 1e-4, "{} vs {m_straw}", rep.straw_mass);
    assert_eq!(rep.straws, (0.6 * area / m_straw).round() as usize);
    assert!((straw_mass / area - 0.6).abs() <= 0.5 * m_straw / area + 1e-12);
    assert_eq!((rep.elements, rep.spheres, rep.bonds), (rep.straws * 5, rep.straws * 25, rep.straws * 4));
    assert_eq!(intact, rep.bonds, "no straw bond breaks while the layer settles");
    assert!(bits1 == bits2, "straw layer differs between 1 and 2 threads");
}

#[test]
fn straw_bonds_save_restore_bit_identically_and_fmu_lays_the_straw() {
    let toml = straw_toml("fmu").replace("settle_time = 1.5", "settle_time = 0.05");
    let s = Scenario::from_toml_str(&toml).unwrap();
    let mut w = World::new(&s).unwrap();
    w.settle(0.02).unwrap();
    w.lay_scenario_straw(&s).unwrap().unwrap();
    w.advance(0.005).unwrap();
    let mut r = World::restore_state(&w.save_state().unwrap()).unwrap();
    w.advance(0.005).unwrap();
    r.advance(0.005).unwrap();
    assert!(state_bits(&w) == state_bits(&r), "restored straw world diverged");
    assert_eq!(w.bonds(), r.bonds());
    assert_eq!(w.clumps(), r.clumps(), "restored straw elements diverged");
    // The FMU lays the straw at initialization and reports the bonds.
    use fmu_core::Unit;
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("scenario.toml"), &toml).unwrap();
    let mut u = fmu_dem::fmu::DemUnit::load(dir.path()).unwrap();
    u.setup(0.0, None).unwrap();
    u.initialize().unwrap();
    let vr = u.variables().by_name("bonds.intact").unwrap().vr;
    let n = u.get_real(vr).unwrap();
    assert_eq!(n, (s.bonds.as_ref().map(|_| 29 * 4)).unwrap() as f64, "{n} intact bonds");
    let count = u.variables().by_name("dem.particle_count").unwrap().vr;
    assert_eq!(u.get_real(count).unwrap(), 150.0 + 29.0 * 25.0);
    // FMU state save and restore continue bit-identically with the straw elements and bonds.
    let outputs = |u: &mut fmu_dem::fmu::DemUnit| -> Vec<u64> {
        (1..=u.variables().len() as u32).map(|v| u.get_real(v).unwrap().to_bits()).collect()
    };
    u.do_step(0.0, 0.002).unwrap();
    let saved = u.save_state().unwrap();
    u.do_step(0.002, 0.002).unwrap();
    let after = outputs(&mut u);
    u.restore_state(&saved).unwrap();
    u.do_step(0.002, 0.002).unwrap();
    assert!(outputs(&mut u) == after, "FMU straw state restore diverged");
}

#[test]
fn listed_pairs_bond_at_their_formation_time_and_straw_needs_bonds() {
    let toml = format!(
        "{}\n[bonds]\nnormal_stiffness = 1.0e6\ntangential_stiffness = 1.0e6\ncritical_normal_stress = 1.0e9\ncritical_shear_stress = 1.0e9\nformation_time = 0.01\npairs = [[0, 1], [2, 3]]\n",
        small_bed_toml(20)
    );
    let s = Scenario::from_toml_str(&toml).unwrap();
    let mut w = World::new(&s).unwrap();
    assert_eq!(w.bonds().len(), 0);
    w.advance(0.005).unwrap();
    assert_eq!(w.bonds().len(), 0, "formed too early");
    w.advance(0.01).unwrap();
    assert_eq!(w.bonds().len(), 2);
    assert!(w.bonds().bonds().iter().all(|b| b.intact()));
    // At creation (formation_time 0) they exist right away.
    let s0 = Scenario::from_toml_str(&toml.replace("formation_time = 0.01", "formation_time = 0.0")).unwrap();
    assert_eq!(World::new(&s0).unwrap().bonds().len(), 2);
    // Unknown ids and a straw layer without [bonds] are refused, naming the entry.
    let bad = toml.replace("[2, 3]", "[2, 999]").replace("formation_time = 0.01", "formation_time = 0.0");
    let e = World::new(&Scenario::from_toml_str(&bad).unwrap()).unwrap_err().to_string();
    assert!(e.contains("bonds.pair [2, 999]") && e.contains("999"), "{e}");
    // A bond too stiff for the time step is refused with the limit.
    let stiff_toml = toml
        .replace("normal_stiffness = 1.0e6", "normal_stiffness = 1.0e11")
        .replace("formation_time = 0.01", "formation_time = 0.0");
    let e = World::new(&Scenario::from_toml_str(&stiff_toml).unwrap()).unwrap_err().to_string();
    assert!(e.contains("stiffest bond") && e.contains("0.5/ω"), "{e}");
    let straw_only = straw_toml("").split("[bonds]").next().unwrap().to_string();
    let e = Scenario::from_toml_str(&straw_only).unwrap_err().to_string();
    assert!(e.contains("straw") && e.contains("[bonds]"), "{e}");
}
