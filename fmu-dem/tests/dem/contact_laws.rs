//! Contact laws beyond plain Hertz–Mindlin, run through the World against analytic values:
//! JKR pull-off of two separating spheres (and the adhesion work), linear cohesion static
//! overlap, hysteretic-spring restitution √(K1/K2) on repeated impacts, EEPA impact restitution
//! from the plasticity ratio, EPSD vs CDT rolling resistance on an incline; the composed kernel
//! is deterministic across thread counts and save/restore.

use std::f64::consts::PI;

use fmu_dem::contact::cohesion_jkr::JkrCoeffs;
use fmu_dem::{
    CohesionLaw, ContactLaws, EepaParams, HystereticParams, InteractionPair, Material, NormalLaw, ParticleSpec,
    RollingLaw, Scenario, TimeStep, Wall, World, WorldBuilder,
};

use crate::common::{rel, small_bed_toml, state_bits};

fn e_star_same(m: &Material) -> f64 {
    m.youngs_modulus / (2.0 * (1.0 - m.poisson * m.poisson))
}

/// Two 5 mm spheres (R* = 2.5 mm), γ = 0.1 J/m², no damping, start at the zero-force overlap
/// δ0 and are pulled apart at ±5 mm/s. The normal force follows F_JKR(δ) (a function of δ
/// only), so its minimum along the separation is the pull-off force (3/2)πγR* = 1.178 mN, the
/// force acts across the gap down to δc < 0, and the kinetic energy lost is the adhesion work
/// ∫ F dδ from δ0 to δc.
#[test]
fn jkr_two_spheres_separate_at_the_pull_off_force() {
    let (r, gamma, v) = (0.005, 0.1, 0.005);
    let mat = Material { density: 2500.0, youngs_modulus: 5e6, poisson: 0.3 };
    let mut b = WorldBuilder::new();
    let id = b.add_material("soil", mat).unwrap();
    b.set_interaction(id, id, InteractionPair { restitution: 1.0, friction: 0.0, rolling_friction: 0.0 }).unwrap();
    b.set_contact_laws(
        id,
        id,
        ContactLaws { cohesion: CohesionLaw::Jkr { surface_energy: gamma }, ..Default::default() },
    )
    .unwrap();
    let (r_eff, e_star) = (r / 2.0, e_star_same(&mat));
    let a0 = (9.0 * PI * gamma * r_eff * r_eff / (2.0 * e_star)).cbrt();
    let d0 = a0 * a0 / (3.0 * r_eff);
    let mut p0 = ParticleSpec::at_rest([0.0, 0.0, 0.0], r, id);
    let mut p1 = ParticleSpec::at_rest([2.0 * r - d0, 0.0, 0.0], r, id);
    p0.vel = [-v, 0.0, 0.0];
    p1.vel = [v, 0.0, 0.0];
    b.add_particle(p0).add_particle(p1);
    let dt = 1e-6;
    b.time_step(TimeStep::Absolute(dt)).gravity([0.0; 3]);
    let mut w = b.build().unwrap();
    let j = JkrCoeffs::new(e_star, gamma);
    let dc = j.critical_overlap(r_eff);
    assert!(w.neighbours().gap() >= -dc, "contact search must reach the JKR gap");
    let (mut fmin, mut last_overlap, mut first) = (f64::INFINITY, f64::NAN, None);
    for _ in 0..3000 {
        // The step's force is computed at the positions before it.
        let x = w.particles().positions();
        let overlap = 2.0 * r - (x[1].x - x[0].x);
        w.advance(dt).unwrap();
        // Force on sphere 0 is −n Fn with n = +x.
        let fnorm = -w.contact_force_on(0).unwrap()[0];
        first.get_or_insert(fnorm);
        if fnorm != 0.0 {
            last_overlap = overlap;
        }
        fmin = fmin.min(fnorm);
    }
    let f_po = 1.5 * PI * gamma * r_eff;
    println!(
        "JKR: min normal force {:.6e} N, (3/2) pi gamma R* = {f_po:.6e} N (rel {:.2e}); first-step force {:.3e} N; last overlap with force {last_overlap:.4e} m, delta_c = {dc:.4e} m",
        fmin,
        rel(-fmin, f_po),
        first.unwrap()
    );
    assert!(rel(-fmin, f_po) < 0.01);
    assert!((f_po - 1.178e-3).abs() < 1e-6);
    assert!(first.unwrap().abs() < 0.02 * f_po, "starts near the zero-force overlap");
    assert!(
        last_overlap < 0.0 && last_overlap > dc && last_overlap < dc + 4.0 * v * dt,
        "force acts across the gap to delta_c"
    );
    assert_eq!(w.contact_count().0, 0, "separated");
    // Kinetic energy lost = adhesion work −∫_{δc}^{δ0} F dδ (Simpson).
    let n = 20000;
    let h = (d0 - dc) / n as f64;
    let mut work = 0.0;
    for k in 0..=n {
        let wgt = if k == 0 || k == n {
            1.0
        } else if k % 2 == 1 {
            4.0
        } else {
            2.0
        };
        work -= wgt * j.force(dc + k as f64 * h, r_eff).0;
    }
    work *= h / 3.0;
    let m = w.particles().masses()[0];
    let vr = w.particles().velocities()[1].x - w.particles().velocities()[0].x;
    let lost = 0.25 * m * ((2.0 * v).powi(2) - vr * vr);
    println!("JKR: kinetic energy lost {lost:.5e} J, adhesion work {work:.5e} J");
    assert!(rel(lost, work) < 0.02);
}

/// A 10 mm sphere resting on the floor with linear cohesion k = 3e5 J/m³ sinks until
/// (4/3)E*√R δ^{3/2} = m g + π k R δ (V2: A = π R* δ, R* = R on a wall).
#[test]
fn linear_cohesion_sphere_rests_at_the_cohesive_overlap() {
    let (r, k, g): (f64, f64, f64) = (0.01, 3e5, 9.81);
    let mat = Material { density: 2500.0, youngs_modulus: 5e7, poisson: 0.3 };
    let mut b = WorldBuilder::new();
    let id = b.add_material("ball", mat).unwrap();
    b.set_interaction(id, id, InteractionPair { restitution: 0.5, friction: 0.5, rolling_friction: 0.0 }).unwrap();
    b.set_contact_laws(
        id,
        id,
        ContactLaws { cohesion: CohesionLaw::Linear { energy_density: k }, ..Default::default() },
    )
    .unwrap();
    b.add_wall(Wall::plane("floor", [0.0; 3], [0.0, 0.0, 1.0], id).unwrap());
    let e_star = e_star_same(&mat);
    let m = mat.density * 4.0 / 3.0 * PI * r.powi(3);
    let hertz0 = (m * g / (4.0 / 3.0 * e_star * r.sqrt())).powf(2.0 / 3.0);
    b.add_particle(ParticleSpec::at_rest([0.0, 0.0, r - hertz0], r, id));
    b.time_step(TimeStep::FractionOfRayleigh(0.2)).gravity([0.0, 0.0, -g]);
    let mut w = b.build().unwrap();
    w.advance(0.1).unwrap();
    let overlap = r - w.particles().positions()[0].z;
    // Solve (4/3)E*√R δ^{3/2} − π k R δ − m g = 0 by bisection.
    let f = |d: f64| 4.0 / 3.0 * e_star * r.sqrt() * d.powf(1.5) - PI * k * r * d - m * g;
    let (mut lo, mut hi) = (hertz0, 10.0 * hertz0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if f(mid) > 0.0 {
            hi = mid
        } else {
            lo = mid
        }
    }
    let cohesion = PI * k * r * lo;
    println!(
        "linear cohesion: rest overlap {overlap:.6e} m, analytic {lo:.6e} m (Hertz alone {hertz0:.4e} m); F = k pi R delta = {cohesion:.5e} N vs m g = {:.5e} N",
        m * g
    );
    assert!(rel(overlap, lo) < 1e-3);
    assert!(lo > 1.2 * hertz0, "cohesion must matter in this test");
}

/// Hysteretic spring (K1 = 5 R* Y, K2 = K1/e²) between a floor and a ceiling: each impact
/// rebounds with e = √(K1/K2), also the second floor impact (the contact is forgotten after
/// separation).
#[test]
fn hysteretic_spring_restitution_is_sqrt_k1_over_k2() {
    for e in [0.5, 0.8] {
        let r = 0.0025;
        let mat = Material { density: 2500.0, youngs_modulus: 5e7, poisson: 0.3 };
        let mut b = WorldBuilder::new();
        let id = b.add_material("ball", mat).unwrap();
        b.set_interaction(id, id, InteractionPair { restitution: e, friction: 0.3, rolling_friction: 0.0 }).unwrap();
        let laws = ContactLaws {
            normal: NormalLaw::Hysteretic(HystereticParams { yield_strength: 1e6 }),
            ..Default::default()
        };
        b.set_contact_laws(id, id, laws).unwrap();
        let gap = 5e-4;
        b.add_wall(Wall::plane("floor", [0.0; 3], [0.0, 0.0, 1.0], id).unwrap());
        b.add_wall(Wall::plane("ceiling", [0.0, 0.0, 2.0 * r + gap], [0.0, 0.0, -1.0], id).unwrap());
        let mut p = ParticleSpec::at_rest([0.0, 0.0, r + 1e-5], r, id);
        p.vel = [0.0, 0.0, -1.0];
        b.add_particle(p);
        let dt = 2e-7;
        b.time_step(TimeStep::Absolute(dt)).gravity([0.0; 3]);
        let mut w = b.build().unwrap();
        let mut speeds = vec![1.0];
        let mut in_contact = false;
        for _ in 0..200_000 {
            w.advance(dt).unwrap();
            let touching = w.contact_count().1 > 0;
            if in_contact && !touching {
                speeds.push(w.particles().velocities()[0].z.abs());
                if speeds.len() == 4 {
                    break;
                }
            }
            in_contact = touching;
        }
        let ratios: Vec<f64> = speeds.windows(2).map(|s| s[1] / s[0]).collect();
        println!("hysteretic e = {e}: rebound ratios floor, ceiling, floor = {ratios:.5?}");
        assert_eq!(ratios.len(), 3);
        for q in ratios {
            assert!(rel(q, e) < 0.01, "{q} vs {e}");
        }
    }
}

/// EEPA sphere–wall impact without damping (e = 1) or adhesion: the energy returned on the
/// unloading branch gives e_out² = [1 − x^{n+1} − (n+1) λp (1 − x)]/(1 − λp), x = λp^{1/n}
/// (for n = 1: e_out = √(1 − λp)).
#[test]
fn eepa_impact_restitution_follows_the_plasticity_ratio() {
    for (n, lambda) in [(1.0, 0.36), (1.5, 0.3)] {
        let r = 0.0025;
        let mat = Material { density: 2500.0, youngs_modulus: 5e7, poisson: 0.3 };
        let mut b = WorldBuilder::new();
        let id = b.add_material("ball", mat).unwrap();
        b.set_interaction(id, id, InteractionPair { restitution: 1.0, friction: 0.3, rolling_friction: 0.0 }).unwrap();
        let eepa = EepaParams {
            plasticity_ratio: lambda,
            slope_exponent: n,
            tensile_exponent: 2.0,
            surface_energy: 0.0,
            pull_off_force: 0.0,
            tangential_stiffness_multiplier: 1.0,
        };
        b.set_contact_laws(id, id, ContactLaws { normal: NormalLaw::Eepa(eepa), ..Default::default() }).unwrap();
        b.add_wall(Wall::plane("floor", [0.0; 3], [0.0, 0.0, 1.0], id).unwrap());
        let mut p = ParticleSpec::at_rest([0.0, 0.0, r + 1e-6], r, id);
        p.vel = [0.0, 0.0, -0.5];
        b.add_particle(p);
        let dt = 1e-7;
        b.time_step(TimeStep::Absolute(dt)).gravity([0.0; 3]);
        let mut w = b.build().unwrap();
        let mut was = false;
        for _ in 0..100_000 {
            w.advance(dt).unwrap();
            let touching = w.contact_count().1 > 0;
            if was && !touching {
                break;
            }
            was = touching;
        }
        let e_out = w.particles().velocities()[0].z / 0.5;
        let x: f64 = lambda.powf(1.0 / n);
        let expect = ((1.0 - x.powf(n + 1.0) - (n + 1.0) * lambda * (1.0 - x)) / (1.0 - lambda)).sqrt();
        println!("EEPA n = {n}, lambda_p = {lambda}: e_out = {e_out:.5}, analytic {expect:.5}");
        assert!(rel(e_out, expect) < 0.01);
    }
}

/// A sphere on a floor under gravity tilted by θ (so the rolling torque needed to hold it is
/// m g sinθ R). With tanθ = μr/2 the EPSD spring holds it still once the start-up transient
/// has decayed; CDT, whose torque is ±μr Fn R depending only on the sign of ω, makes ω chatter
/// at every step (Ai et al. 2011). With tanθ = 2μr both
/// roll, EPSD at full mobilisation: a = (5/7) g (sinθ − μr cosθ).
#[test]
fn epsd_holds_a_sphere_on_an_incline_where_cdt_chatters() {
    let (r, mu_r, g): (f64, f64, f64) = (0.01, 0.1, 9.81);
    let run = |rolling: RollingLaw, tan: f64, t: f64| {
        let mat = Material { density: 2500.0, youngs_modulus: 5e7, poisson: 0.3 };
        let mut b = WorldBuilder::new();
        let id = b.add_material("ball", mat).unwrap();
        b.set_interaction(id, id, InteractionPair { restitution: 0.5, friction: 0.8, rolling_friction: mu_r }).unwrap();
        b.set_contact_laws(id, id, ContactLaws { rolling, ..Default::default() }).unwrap();
        b.add_wall(Wall::plane("floor", [0.0; 3], [0.0, 0.0, 1.0], id).unwrap());
        let th = tan.atan();
        let e_star = e_star_same(&mat);
        let m = mat.density * 4.0 / 3.0 * PI * r.powi(3);
        let d0 = (m * g * th.cos() / (4.0 / 3.0 * e_star * r.sqrt())).powf(2.0 / 3.0);
        b.add_particle(ParticleSpec::at_rest([0.0, 0.0, r - d0], r, id));
        b.time_step(TimeStep::FractionOfRayleigh(0.05)).gravity([g * th.sin(), 0.0, -g * th.cos()]);
        let mut w = b.build().unwrap();
        w.advance(t).unwrap();
        // Sample the last 0.05 s.
        let (mut wmax, mut flips, mut last) = (0.0f64, 0, 0.0f64);
        let dt = w.dt();
        let steps = (0.05 / dt) as usize;
        for _ in 0..steps {
            w.advance(dt).unwrap();
            let wy = w.particles().angular_velocities()[0].y;
            wmax = wmax.max(wy.abs());
            if wy * last < 0.0 {
                flips += 1;
            }
            last = wy;
        }
        (w.particles().positions()[0].x, w.particles().velocities()[0].x, wmax, flips, steps)
    };
    let (x_e, v_e, w_e, flips_e, steps) = run(RollingLaw::Epsd { damping: 0.3 }, 0.5 * mu_r, 0.5);
    let (x_c, v_c, w_c, flips_c, _) = run(RollingLaw::Cdt, 0.5 * mu_r, 0.5);
    println!("incline tan = mu_r/2, last 0.05 s ({steps} steps): EPSD x = {x_e:.3e} m, v = {v_e:.3e} m/s, max|w| = {w_e:.3e} rad/s, {flips_e} sign flips; CDT x = {x_c:.3e} m, v = {v_c:.3e} m/s, max|w| = {w_c:.3e} rad/s, {flips_c} sign flips");
    // EPSD: the start-up transient (the rolling spring takes up the load) has decayed; the
    // sphere sits at the spring's static deflection x ≈ R m g sinθ R / k_r.
    assert!(w_e < 1e-5 && v_e.abs() < 1e-7, "EPSD must hold the sphere at rest");
    // Static deflection: rolling spring R·M/k_r (M = m g sinθ R, k_r = 2.25 kn μr² R², kn =
    // (4/3)E*√(Rδ)) plus the tangential spring F/St (St = 8G*√(Rδ)).
    let mat = Material { density: 2500.0, youngs_modulus: 5e7, poisson: 0.3 };
    let th = (0.5 * mu_r).atan();
    let m = mat.density * 4.0 / 3.0 * PI * r.powi(3);
    let e_star = e_star_same(&mat);
    let g_star = mat.youngs_modulus / (4.0 * (2.0 - mat.poisson) * (1.0 + mat.poisson));
    let d0 = (m * g * th.cos() / (4.0 / 3.0 * e_star * r.sqrt())).powf(2.0 / 3.0);
    let kn = 4.0 / 3.0 * e_star * (r * d0).sqrt();
    let k_r = 2.25 * kn * mu_r * mu_r * r * r;
    let x_static = r * (m * g * th.sin() * r) / k_r + m * g * th.sin() / (8.0 * g_star * (r * d0).sqrt());
    println!("EPSD static deflection {x_e:.5e} m, analytic {x_static:.5e} m");
    assert!(rel(x_e, x_static) < 0.01, "EPSD static deflection");
    assert!(flips_e <= 4, "EPSD must not oscillate ({flips_e} flips)");
    assert!(flips_c > steps / 4, "CDT chatters in the static state ({flips_c} flips)");
    assert!(w_c > 100.0 * w_e.max(1e-9));
    // Rolling down a steeper incline: EPSD at full mobilisation decelerates like CDT.
    let tan = 2.0 * mu_r;
    let th: f64 = tan.atan();
    let t = 0.2;
    let (_, v_e, ..) = run(RollingLaw::Epsd { damping: 0.3 }, tan, t);
    let (_, v_c, ..) = run(RollingLaw::Cdt, tan, t);
    let a = 5.0 / 7.0 * g * (th.sin() - mu_r * th.cos());
    let expect = a * (t + 0.05);
    println!("incline tan = 2 mu_r: v after {:.2} s EPSD {v_e:.5} m/s, CDT {v_c:.5} m/s, analytic (5/7) g (sin - mu_r cos) t = {expect:.5} m/s", t + 0.05);
    assert!(rel(v_e, expect) < 0.02);
    assert!(rel(v_c, expect) < 0.02);
}

fn composed_bed() -> String {
    small_bed_toml(200)
        .replace(
            "[soil_soil]\nrestitution = 0.5\nfriction = 0.5",
            "[soil_soil]\nrestitution = 0.5\nfriction = 0.5\nrolling_friction = 0.1\nrolling = { kind = \"epsd\", damping = 0.3 }\nnormal = { kind = \"eepa\", plasticity_ratio = 0.3, tensile_exponent = 2.69, surface_energy = 5.0, tangential_stiffness_multiplier = 0.59 }",
        )
        .replace("[soil_wall]\nrestitution = 0.5", "[soil_wall]\nrestitution = 0.5\ncohesion = { kind = \"jkr\", surface_energy = 0.5 }")
}

#[test]
fn composed_laws_are_deterministic_and_restore_bit_identically() {
    let s = Scenario::from_toml_str(&composed_bed()).unwrap();
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        pool.install(|| {
            let mut w = World::new(&s).unwrap();
            assert!(!w.materials().all_plain());
            w.settle(0.08).unwrap();
            w
        })
    };
    let mut a = run(1);
    let b = run(2);
    assert!(state_bits(&a) == state_bits(&b), "1 vs 2 threads differ");
    let h = a.neighbours().pair_history();
    assert!(!h.is_empty() && a.neighbours().gap() > 0.0);
    let bytes = a.save_state().unwrap();
    let mut r = World::restore_state(&bytes).unwrap();
    a.advance(0.02).unwrap();
    r.advance(0.02).unwrap();
    assert!(state_bits(&a) == state_bits(&r), "restore differs");
    let (pairs, walls) = a.contact_count();
    println!("composed bed: {pairs} pair contacts, {walls} wall contacts, gap {:.3e} m", a.neighbours().gap());
    assert!(pairs > 0 && walls > 0);
}
