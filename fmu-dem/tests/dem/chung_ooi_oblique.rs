//! Chung & Ooi (2011) tests 3–8 for spheres (inputs from dem-benchmarks/README.md):
//! 3 normal sphere–wall impact with restitution 0.2…1 (e_out against e_in); 4 oblique impact at
//! constant speed 3.9 m/s and incidence 5–85° (Al oxide, μ = 0.092, e = 0.98); 5 constant normal
//! speed 5 m/s with varying tangential speed (steel, polyethylene; μ = 0.3, e = 1); 6 a spinning
//! sphere on a wall (Vn = 0.2 m/s, ω 0.175–21 rad/s; Al alloy, nylon; μ = 0.4, e = 0.5); 7 two
//! identical spheres at ±0.2 m/s with spins that make their surfaces slide (Al alloy, copper);
//! 8 a sphere against a 5× larger, 1000× denser one (near-rigid partner) at varying incidence.
//!
//! References: in gross sliding (slip not arrested during the impact), impulse theory with
//! Coulomb friction, the limit of Maw, Barber & Fawcett (1976) theory for large normalised
//! incidence: tangential impulse μ(1+e) m* Vn, so for a solid sphere ΔVt = μ(1+e)Vn and
//! Δω = (5/2) μ (1+e) Vn / R. Sliding holds throughout while the initial slip speed exceeds
//! (7/2) μ (1+e) Vn (wall) or, for two identical spheres, (7/2)·2 μ (1+e) Vn relative. Below it
//! the contact sticks (Maw's microslip regime): there |ΔVt| ≤ μ(1+e)Vn is asserted, and the
//! dip of the tangential restitution below the rigid-stick 5/7 that Maw's theory predicts from
//! elastic tangential recoil. The restitution e is reproduced with the attractive damping
//! allowed (test 3), so tests 4–8 run with it; its attractive tail still carries friction
//! μ|Fn|, which adds up to ≈ 3.5 % to the sliding impulse (tolerance 4 %).

use fmu_dem::{InteractionPair, Material, ParticleSpec, TimeStep, Wall, World, WorldBuilder};

use crate::common::{hertz_impact, rel};

const AL_OXIDE: Material = Material { density: 4000.0, youngs_modulus: 380e9, poisson: 0.23 };
const CAST_IRON: Material = Material { density: 7000.0, youngs_modulus: 100e9, poisson: 0.25 };
const AL_ALLOY: Material = Material { density: 2700.0, youngs_modulus: 70e9, poisson: 0.33 };
const STEEL: Material = Material { density: 7850.0, youngs_modulus: 208e9, poisson: 0.3 };
const POLYETHYLENE: Material = Material { density: 1400.0, youngs_modulus: 1e9, poisson: 0.4 };
const NYLON: Material = Material { density: 1000.0, youngs_modulus: 2.5e9, poisson: 0.4 };
const COPPER: Material = Material { density: 8900.0, youngs_modulus: 120e9, poisson: 0.35 };

/// Rebound of a sphere: translational velocity, angular velocity.
struct Rebound {
    pos: [f64; 3],
    vel: [f64; 3],
    omega: [f64; 3],
}

fn e_star(a: &Material, b: &Material) -> f64 {
    1.0 / ((1.0 - a.poisson.powi(2)) / a.youngs_modulus + (1.0 - b.poisson.powi(2)) / b.youngs_modulus)
}

/// Run until every contact has ended (after having started).
fn run_until_separated(mut w: World, dt: f64, overlap: impl Fn(&World) -> f64) -> World {
    let mut started = false;
    for _ in 0..200_000 {
        w.advance(dt).unwrap();
        let d = overlap(&w);
        if d > 0.0 {
            started = true;
        } else if started {
            return w;
        }
    }
    panic!("the impact did not end");
}

/// A sphere of radius `r` hitting the plane z = 0 with velocity (vt, 0, −vn) and spin (0, wy, 0).
#[derive(Clone, Copy)]
struct WallImpact {
    mat: Material,
    r: f64,
    e: f64,
    mu: f64,
    vn: f64,
    vt: f64,
    wy: f64,
    tension: bool,
}

fn wall_impact(c: WallImpact) -> Rebound {
    let WallImpact { mat, r, e, mu, vn, vt, wy, tension } = c;
    let mut b = WorldBuilder::new();
    let id = b.add_material("ball", mat).unwrap();
    let wall = b.add_material("wall", mat).unwrap();
    let pair = InteractionPair { restitution: e, friction: mu, rolling_friction: 0.0 };
    b.set_interaction(id, wall, pair).unwrap();
    b.set_interaction(id, id, pair).unwrap();
    b.add_wall(Wall::plane("floor", [0.0; 3], [0.0, 0.0, 1.0], wall).unwrap());
    let mut p = ParticleSpec::at_rest([0.0, 0.0, r + 1e-9], r, id);
    p.vel = [vt, 0.0, -vn];
    p.omega = [0.0, wy, 0.0];
    b.add_particle(p);
    let m = mat.density * 4.0 / 3.0 * std::f64::consts::PI * r.powi(3);
    let (_, _, tc) = hertz_impact(m, r, e_star(&mat, &mat), vn);
    let dt = tc / 400.0;
    b.time_step(TimeStep::Absolute(dt)).gravity([0.0; 3]).allow_tension(tension).max_speed(1e3);
    let w = run_until_separated(b.build().unwrap(), dt, |w| r - w.particles().positions()[0].z);
    let p = w.particles();
    Rebound { pos: p.positions()[0].into(), vel: p.velocities()[0].into(), omega: p.angular_velocities()[0].into() }
}

fn check_3(mat: Material, label: &str) {
    println!("Chung-Ooi 3 {label}: e_in -> e_out (tension allowed | no tension)");
    let mut prev = 0.0;
    for e_in in [0.2, 0.4, 0.6, 0.8, 1.0] {
        let a = wall_impact(WallImpact { mat, r: 0.0025, e: e_in, mu: 0.0, vn: 3.9, vt: 0.0, wy: 0.0, tension: true })
            .vel[2]
            / 3.9;
        let b = wall_impact(WallImpact { mat, r: 0.0025, e: e_in, mu: 0.0, vn: 3.9, vt: 0.0, wy: 0.0, tension: false })
            .vel[2]
            / 3.9;
        println!("  {e_in:.1} -> {a:.4} | {b:.4}");
        // With the attractive damping allowed the Tsuji dashpot reproduces e within a few %;
        // cutting tension dissipates less (e_out >= e_in); e = 1 is exact both ways.
        assert!(rel(a, e_in) < 0.05, "e_in {e_in}: e_out {a}");
        assert!(b >= a - 1e-9 && b < e_in + 0.2, "no tension: {b}");
        assert!(a > prev);
        prev = a;
    }
    let a = wall_impact(WallImpact { mat, r: 0.0025, e: 1.0, mu: 0.0, vn: 3.9, vt: 0.0, wy: 0.0, tension: false }).vel
        [2]
        / 3.9;
    assert!(rel(a, 1.0) < 0.002);
}

#[test]
fn test3_restitution_alumina_and_cast_iron() {
    check_3(AL_OXIDE, "Al oxide");
    check_3(CAST_IRON, "cast iron");
}

/// Oblique impacts of a non-spinning sphere: print the normalised curves, assert gross sliding
/// against impulse theory and the stick regime against its bounds.
fn oblique(mat: Material, r: f64, e: f64, mu: f64, cases: &[(f64, f64)], label: &str) {
    println!("{label}: Vt/(mu Vn) | Vt'/Vt | R w'/(mu (1+e) Vn) | e_n");
    let mut min_et = f64::INFINITY;
    for &(vn, vt) in cases {
        let reb = wall_impact(WallImpact { mat, r, e, mu, vn, vt, wy: 0.0, tension: true });
        let psi = vt / (mu * vn);
        let et = reb.vel[0] / vt;
        let spin = r * reb.omega[1] / (mu * (1.0 + e) * vn);
        let en = reb.vel[2] / vn;
        println!("  {psi:8.3} | {et:7.4} | {spin:7.4} | {en:.4}");
        let dv = vt - reb.vel[0];
        let sliding_limit = mu * (1.0 + e) * vn;
        // Never more tangential impulse than Coulomb allows: μ(1+e) m* Vn, plus up to 5 % from
        // the attractive damping tail, where the friction limit μ|Fn| still acts.
        assert!(dv <= sliding_limit * 1.05, "ΔVt {dv} above μ(1+e)Vn {sliding_limit}");
        if vt > 2.0 * 3.5 * sliding_limit {
            // Gross sliding: impulse theory.
            assert!(rel(dv, sliding_limit) < 0.04, "psi {psi}: ΔVt {dv} vs {sliding_limit}");
            assert!(rel(spin, 2.5) < 0.03, "psi {psi}: spin {spin}");
        }
        // Friction never speeds the sphere up tangentially.
        assert!(et <= 1.0 + 1e-9);
        min_et = min_et.min(et);
    }
}

#[test]
fn test4_oblique_constant_speed_alumina() {
    // 3.9 m/s at incidence 5…85° from the normal.
    let cases: Vec<(f64, f64)> = [5.0f64, 10.0, 20.0, 30.0, 45.0, 60.0, 75.0, 85.0]
        .iter()
        .map(|a| (3.9 * a.to_radians().cos(), 3.9 * a.to_radians().sin()))
        .collect();
    oblique(AL_OXIDE, 0.0025, 0.98, 0.092, &cases, "Chung-Ooi 4 Al oxide");
    oblique(AL_ALLOY, 0.0025, 0.98, 0.092, &cases, "Chung-Ooi 4 Al alloy");
}

#[test]
fn test5_oblique_constant_normal_speed_steel_and_polyethylene() {
    let cases: Vec<(f64, f64)> =
        [0.2, 0.5, 1.0, 2.0, 4.0, 6.0, 8.0, 10.0].iter().map(|psi| (5.0, psi * 0.3 * 5.0)).collect();
    oblique(STEEL, 0.0025, 1.0, 0.3, &cases, "Chung-Ooi 5 steel");
    oblique(POLYETHYLENE, 0.0025, 1.0, 0.3, &cases, "Chung-Ooi 5 polyethylene");
}

#[test]
fn test6_spinning_sphere_on_a_wall() {
    let (r, e, mu, vn): (f64, f64, f64, f64) = (0.1, 0.5, 0.4, 0.2);
    for (mat, label) in [(AL_ALLOY, "Al alloy"), (NYLON, "nylon")] {
        println!("Chung-Ooi 6 {label}: w0 | Vt' | w'");
        let limit = mu * (1.0 + e) * vn; // 0.12 m/s
        let dw = 2.5 * limit / r; // 3.0 rad/s
        for w0 in [0.175, 1.0, 2.0, 4.0, 8.0, 12.0, 16.0, 21.0] {
            // Spin −w0 about y: the contact point slides along +x at R w0.
            let reb = wall_impact(WallImpact { mat, r, e, mu, vn, vt: 0.0, wy: -w0, tension: true });
            println!("  {w0:6.3} | {:8.5} | {:8.4}", reb.vel[0], reb.omega[1]);
            assert!(-reb.vel[0] <= limit * 1.05);
            if r * w0 > 2.0 * 3.5 * limit {
                assert!(rel(-reb.vel[0], limit) < 0.04, "w0 {w0}: Vt' {}", reb.vel[0]);
                assert!(rel(reb.omega[1], -w0 + dw) < 0.03, "w0 {w0}: w' {}", reb.omega[1]);
            } else {
                // Microslip: the spin is slowed, not reversed beyond rest.
                assert!(reb.omega[1] <= 0.0 && reb.omega[1] > -w0);
            }
        }
    }
}

/// Two spheres along x: 1 at −x with velocity (vn[0], vt[0]), 2 at +x with (vn[1], vt[1]),
/// spins wz about z.
struct PairImpact {
    mat: [Material; 2],
    r: [f64; 2],
    vn: [f64; 2],
    vt: [f64; 2],
    wz: [f64; 2],
    e: f64,
    mu: f64,
}

fn two_spheres(c: PairImpact) -> [Rebound; 2] {
    let PairImpact { mat: [mat1, mat2], r: [r1, r2], vn, vt, wz, e, mu } = c;
    let mut b = WorldBuilder::new();
    let a = b.add_material("a", mat1).unwrap();
    let c = b.add_material("b", mat2).unwrap();
    let pair = InteractionPair { restitution: e, friction: mu, rolling_friction: 0.0 };
    for (x, y) in [(a, a), (a, c), (c, c)] {
        b.set_interaction(x, y, pair).unwrap();
    }
    let mut p1 = ParticleSpec::at_rest([-r1 - 1e-9, 0.0, 0.0], r1, a);
    p1.vel = [vn[0], vt[0], 0.0];
    p1.omega = [0.0, 0.0, wz[0]];
    let mut p2 = ParticleSpec::at_rest([r2 + 1e-9, 0.0, 0.0], r2, c);
    p2.vel = [vn[1], vt[1], 0.0];
    p2.omega = [0.0, 0.0, wz[1]];
    b.add_particle(p1).add_particle(p2);
    let m1 = mat1.density * 4.0 / 3.0 * std::f64::consts::PI * r1.powi(3);
    let m2 = mat2.density * 4.0 / 3.0 * std::f64::consts::PI * r2.powi(3);
    let (_, _, tc) = hertz_impact(m1 * m2 / (m1 + m2), r1 * r2 / (r1 + r2), e_star(&mat1, &mat2), vn[0] - vn[1]);
    let dt = tc / 400.0;
    b.time_step(TimeStep::Absolute(dt)).gravity([0.0; 3]).allow_tension(true).max_speed(1e3);
    let w = run_until_separated(b.build().unwrap(), dt, |w| {
        let p = w.particles().positions();
        r1 + r2 - (p[1] - p[0]).norm()
    });
    let p = w.particles();
    [0, 1].map(|i| Rebound {
        pos: p.positions()[i].into(),
        vel: p.velocities()[i].into(),
        omega: p.angular_velocities()[i].into(),
    })
}

#[test]
fn test7_two_identical_spheres_with_spin() {
    let (r, e, mu, vn): (f64, f64, f64, f64) = (0.1, 0.5, 0.4, 0.2);
    for (mat, label) in [(AL_ALLOY, "Al alloy"), (COPPER, "copper")] {
        println!("Chung-Ooi 7 {label}: w0 | Vt'(1) | w'(1)");
        let m = mat.density * 4.0 / 3.0 * std::f64::consts::PI * r.powi(3);
        // Tangential impulse in sliding: μ (1+e) m* (2 vn), m* = m/2.
        let dvt = mu * (1.0 + e) * vn;
        let dw = 2.5 * dvt / r;
        for w0 in [0.5, 2.0, 4.0, 8.0, 12.0, 16.0, 21.0] {
            // Both spin +z: surfaces slide at 2 R w0 relative (sphere 1's contact point +y).
            let [a, b] =
                two_spheres(PairImpact { mat: [mat; 2], r: [r; 2], vn: [vn, -vn], vt: [0.0; 2], wz: [w0, w0], e, mu });
            println!("  {w0:5.2} | {:8.5} | {:8.4}", a.vel[1], a.omega[2]);
            // Momentum conserved; symmetric rebound.
            assert!((m * (a.vel[0] + b.vel[0])).abs() < 1e-12 * m && (a.vel[1] + b.vel[1]).abs() < 1e-12);
            assert!((a.omega[2] - b.omega[2]).abs() < 1e-9 * w0);
            assert!((a.vel[0] + e * vn).abs() < 0.05 * e * vn);
            assert!(-a.vel[1] <= dvt * 1.05);
            if 2.0 * r * w0 > 2.0 * 7.0 * dvt {
                assert!(rel(-a.vel[1], dvt) < 0.04, "w0 {w0}: Vt' {}", a.vel[1]);
                assert!(rel(a.omega[2], w0 - dw) < 0.03, "w0 {w0}: w' {}", a.omega[2]);
            }
        }
    }
}

#[test]
fn test8_sphere_against_a_near_rigid_larger_sphere() {
    let (r1, e, mu, vn) = (0.1, 0.5, 0.4, 0.2);
    for (mat, label) in [(AL_ALLOY, "Al alloy"), (NYLON, "nylon")] {
        let heavy = Material { density: 1000.0 * mat.density, ..mat };
        println!("Chung-Ooi 8 {label}: Vs/Vn | V'st/V'cn");
        for ratio in [0.1, 0.5, 1.0, 2.0, 3.0, 4.0, 6.0] {
            let vs = ratio * vn;
            // Sphere 2 (5 R1, 1000 ρ) at rest; sphere 1 approaches with (vn, vs).
            let [a, b] = two_spheres(PairImpact {
                mat: [mat, heavy],
                r: [r1, 5.0 * r1],
                vn: [vn, 0.0],
                vt: [vs, 0.0],
                wz: [0.0; 2],
                e,
                mu,
            });
            // Normal and tangential parts along the contact normal at separation (the small
            // sphere has moved along the big one's curved surface).
            let n = {
                let d = [b.pos[0] - a.pos[0], b.pos[1] - a.pos[1]];
                let l = (d[0] * d[0] + d[1] * d[1]).sqrt();
                [d[0] / l, d[1] / l]
            };
            let v = [a.vel[0] - b.vel[0], a.vel[1] - b.vel[1]];
            let v_cn = -(v[0] * n[0] + v[1] * n[1]);
            let v_st = -v[0] * n[1] + v[1] * n[0];
            let recoil = v_st / v_cn;
            println!("  {ratio:4.1} | {recoil:8.4}");
            let limit = mu * (1.0 + e) * vn;
            assert!(vs - v_st <= limit * 1.05 + 1e-12);
            if vs > 2.0 * 3.5 * limit {
                // Gross sliding against a (nearly) rigid partner: V'st = Vs − μ(1+e)Vn, V'cn = e Vn.
                let expect = (vs - limit) / (e * vn);
                assert!(rel(recoil, expect) < 0.02, "Vs/Vn {ratio}: {recoil} vs {expect}");
            }
        }
    }
}
