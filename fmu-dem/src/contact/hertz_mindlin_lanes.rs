//! Hertz–Mindlin (no slip) sphere–sphere contacts, [`LANES`](crate::lanes::LANES) pairs at once: the geometry of
//! `sphere_sphere.rs`, the force of `hertz_mindlin.rs` (`normal_hertz.rs`, `tangential_mindlin.rs`)
//! and the rolling torque of `rolling_cdt.rs`, with the same IEEE 754 operations in the same order
//! for every lane. Branches become per-lane selections, and there is no fused multiply–add (Rust
//! never contracts), so each lane's result has exactly the bits of the scalar kernels (tested
//! below on random and edge-case contacts). The lanes are fixed-size arrays whose element-wise
//! loops the compiler turns into vector instructions; `gather.rs` compiles the pass once for the
//! baseline target and once with AVX2 enabled, picked at run time.

use super::rolling_cdt::OMEGA_EPS;
use super::tangential_mindlin::RESCALE_SKIP;
use crate::gather::LoadLanes;
use crate::lanes::{F, LANES, M, V};
use crate::Vec3;

/// Where the kernel reads [`LANES`](crate::lanes::LANES) pairs (i, j): the particle arrays (cut
/// to one length, so one bounds check per index serves all of them), the pair indices and the
/// pair coefficients. Particle data are loaded where the kernel first needs them, which keeps
/// fewer vectors live at once.
#[derive(Clone, Copy, Debug)]
pub(crate) struct PairSource<'a> {
    pos: &'a [Vec3],
    vel: &'a [Vec3],
    omega: &'a [Vec3],
    radius: &'a [f64],
    mass: &'a [f64],
    /// First particle of each lane's pair.
    pub i: [usize; LANES],
    /// Second particle of each lane's pair.
    pub j: [usize; LANES],
    /// E* [Pa].
    pub e_star: F,
    /// G* [Pa].
    pub g_star: F,
    /// Damping factor −2√(5/6)β [1].
    pub damping: F,
    /// √(4G*/E*) [1].
    pub tangential_damping_ratio: F,
    /// μs [1].
    pub friction: F,
    /// μr [1].
    pub rolling_friction: F,
    /// Lanes to evaluate; the others (padding, bonded pairs) are left as they are.
    pub active: M,
}

impl<'a> PairSource<'a> {
    /// The arrays of `n` particles; the pair fields start empty (lane 0 everywhere, inactive).
    #[inline(always)]
    pub(crate) fn new(
        n: usize,
        pos: &'a [Vec3],
        vel: &'a [Vec3],
        omega: &'a [Vec3],
        radius: &'a [f64],
        mass: &'a [f64],
    ) -> Self {
        let z = F::splat(0.0);
        Self {
            pos: &pos[..n],
            vel: &vel[..n],
            omega: &omega[..n],
            radius: &radius[..n],
            mass: &mass[..n],
            i: [0; LANES],
            j: [0; LANES],
            e_star: z,
            g_star: z,
            damping: z,
            tangential_damping_ratio: z,
            friction: z,
            rolling_friction: z,
            active: M::default(),
        }
    }
}

/// Evaluate [`LANES`](crate::lanes::LANES) pairs; `spring` is their tangential history δt [m], updated for active
/// lanes (cleared where they do not touch), unchanged for inactive ones.
#[inline(always)]
pub(crate) fn hertz_mindlin_lanes(p: &PairSource<'_>, spring: &mut V, allow_tension: bool, dt: f64) -> LoadLanes {
    // Geometry (contact_sphere_sphere).
    let (pos_i, pos_j) = (V::gather(p.pos, &p.i), V::gather(p.pos, &p.j));
    let (r_i, r_j) = (F::gather(p.radius, &p.i), F::gather(p.radius, &p.j));
    let d = pos_j.sub(pos_i);
    let d2 = d.norm_squared();
    let rs = r_i + r_j;
    let touching = d2.ge(rs * rs).or(d2.eq(F::splat(0.0))).not().and(p.active);
    let dist = d2.sqrt();
    let normal = d.scale(F::splat(1.0) / dist);
    let overlap = rs - dist;
    let point = pos_i.add(normal.scale(r_i - F::splat(0.5) * overlap));
    let li = point.sub(pos_i);
    let lj = point.sub(pos_j);
    let (omega_i, omega_j) = (V::gather(p.omega, &p.i), V::gather(p.omega, &p.j));
    let vi = V::gather(p.vel, &p.i).add(omega_i.cross(li));
    let vj = V::gather(p.vel, &p.j).add(omega_j.cross(lj));
    let rel = vi.sub(vj);
    let r_eff = r_i * r_j / rs;
    let (m_i, m_j) = (F::gather(p.mass, &p.i), F::gather(p.mass, &p.j));
    let m_eff = m_i * m_j / (m_i + m_j);

    // HertzMindlin::force.
    let sqrt_rd = (r_eff * overlap).sqrt();
    let vn = rel.dot(normal);
    let sn = F::splat(2.0) * p.e_star * sqrt_rd;
    let elastic = F::splat(2.0 / 3.0) * sn * overlap;
    let gamma_n = p.damping * (sn * m_eff).sqrt();
    let mut fnorm = elastic + gamma_n * vn;
    if !allow_tension {
        fnorm = fnorm.lt(F::splat(0.0)).pick(F::splat(0.0), fnorm);
    }
    let vt = rel.sub(normal.scale(vn));
    let st = F::splat(8.0) * p.g_star * sqrt_rd;
    let gamma_t = gamma_n * p.tangential_damping_ratio;
    let cap = p.friction * fnorm.max(F::splat(0.0));

    // mindlin_tangential. The rescale of a turned history and the Coulomb slip are computed
    // only when a touching lane needs them (lanes that do not, pick the other branch anyway).
    let old = *spring;
    let len2 = old.norm_squared();
    let sn_t = old.dot(normal);
    let proj = old.sub(normal.scale(sn_t));
    let x = sn_t * sn_t;
    let has = len2.gt(F::splat(0.0));
    let small = x.le(F::splat(RESCALE_SKIP) * len2);
    let turned = if has.and(small.not()).and(touching).any() {
        let p2 = proj.norm_squared();
        let rescaled = p2.gt(F::splat(0.0)).pick3(proj.scale((len2 / p2).sqrt()), V::zeros());
        small.pick3(proj, rescaled)
    } else {
        proj
    };
    let s = has.pick3(turned, old).add(vt.scale(F::splat(dt)));
    let trial = s.scale(-st).sub(vt.scale(gamma_t));
    let t2 = trial.norm_squared();
    let stick = t2.le(cap * cap);
    let (ft, s) = if stick.not().and(touching).any() {
        let no_cap = cap.le(F::splat(0.0));
        let slid = trial.scale(cap / t2.sqrt());
        (
            stick.pick3(trial, no_cap.pick3(V::zeros(), slid)),
            stick.pick3(s, no_cap.pick3(V::zeros(), slid.neg().div(st))),
        )
    } else {
        (trial, s)
    };
    let force = ft.sub(normal.scale(fnorm));
    *spring = p.active.pick3(touching.pick3(s, V::zeros()), old);

    let mut torque_i = li.cross(force);
    let mut torque_j = lj.cross(force.neg());
    let rolling = p.rolling_friction.gt(F::splat(0.0)).and(touching);
    if rolling.any() {
        torque_i = rolling.pick3(torque_i.add(rolling_lanes(p.rolling_friction, fnorm, li, omega_i)), torque_i);
        torque_j = rolling.pick3(torque_j.add(rolling_lanes(p.rolling_friction, fnorm, lj, omega_j)), torque_j);
    }
    LoadLanes { touching, force, torque_i, torque_j }
}

/// `rolling_torque_cdt(mu_r, normal_force, |lever|, omega)` per lane.
#[inline(always)]
fn rolling_lanes(mu_r: F, normal_force: F, lever: V, omega: V) -> V {
    let w = omega.norm_squared().sqrt();
    let off = mu_r.eq(F::splat(0.0)).or(w.le(F::splat(OMEGA_EPS))).or(normal_force.le(F::splat(0.0)));
    let lever = lever.norm_squared().sqrt();
    off.pick3(V::zeros(), omega.scale(-mu_r * normal_force * lever / w))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::{contact_sphere_sphere, ContactKinematics, HertzMindlin};
    use crate::material::PairCoeffs;

    fn bits(v: &Vec3) -> [u64; 3] {
        [v.x.to_bits(), v.y.to_bits(), v.z.to_bits()]
    }

    struct Case {
        pi: Vec3,
        pj: Vec3,
        ri: f64,
        rj: f64,
        vi: Vec3,
        vj: Vec3,
        wi: Vec3,
        wj: Vec3,
        mi: f64,
        mj: f64,
        c: PairCoeffs,
        spring: Vec3,
    }

    /// The scalar definition: the sphere–sphere geometry, `HertzMindlin::force` and the CDT
    /// rolling torque, as `forces.rs` combined them before the lane kernel.
    fn scalar(k: &Case, allow_tension: bool, dt: f64) -> (Option<(Vec3, Vec3, Vec3)>, Vec3) {
        let mut s = k.spring;
        let Some(g) = contact_sphere_sphere(&k.pi, k.ri, &k.pj, k.rj) else { return (None, Vec3::zeros()) };
        let li = g.point - k.pi;
        let lj = g.point - k.pj;
        let kin = ContactKinematics {
            normal: g.normal,
            overlap: g.overlap,
            rel_vel: (k.vi + k.wi.cross(&li)) - (k.vj + k.wj.cross(&lj)),
            r_eff: k.ri * k.rj / (k.ri + k.rj),
            m_eff: k.mi * k.mj / (k.mi + k.mj),
        };
        let model = HertzMindlin { allow_tension };
        let f = model.force(&kin, &k.c, &mut s, dt);
        let mut ti = li.cross(&f.force);
        let mut tj = lj.cross(&(-f.force));
        if k.c.rolling_friction > 0.0 {
            ti += model.rolling_torque(&k.c, f.normal_force, li.norm(), &k.wi);
            tj += model.rolling_torque(&k.c, f.normal_force, lj.norm(), &k.wj);
        }
        (Some((f.force, ti, tj)), s)
    }

    fn coeffs(friction: f64, rolling: f64) -> PairCoeffs {
        PairCoeffs {
            e_star: 2.7e6,
            g_star: 1.0e6,
            damping: 0.9,
            friction,
            rolling_friction: rolling,
            tangential_damping_ratio: (4.0f64 * 1.0 / 2.7).sqrt(),
        }
    }

    /// Random contacts with every branch: apart, touching, stick, slip, zero friction, an empty
    /// and a turned history, spinning and still particles, rolling friction on and off.
    fn cases() -> Vec<Case> {
        let mut s = 987654321u64;
        let mut u = || {
            s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        let mut out = Vec::new();
        for n in 0..400 {
            let r = 0.005 * (1.0 + 0.3 * u());
            let rj = 0.005 * (1.0 + 0.3 * u());
            let dir = Vec3::new(u(), u(), u()).normalize();
            let gap = match n % 5 {
                0 => 1e-4 * u().abs(),  // apart
                _ => -2e-4 * u().abs(), // overlapping
            };
            let pi = Vec3::new(u(), u(), u()) * 0.1;
            let pj = pi + dir * (r + rj + gap);
            let v = |u: &mut dyn FnMut() -> f64, a: f64| Vec3::new(u(), u(), u()) * a;
            let spring = match n % 4 {
                0 => Vec3::zeros(),
                1 => v(&mut u, 1e-6),
                2 => dir * 1e-6,
                _ => v(&mut u, 1e-4),
            };
            let wi = if n % 3 == 0 { Vec3::zeros() } else { v(&mut u, 20.0) };
            let c = coeffs(if n % 7 == 0 { 0.0 } else { 0.5 }, if n % 2 == 0 { 0.0 } else { 0.1 });
            out.push(Case {
                pi,
                pj,
                ri: r,
                rj,
                vi: v(&mut u, 1.0),
                vj: v(&mut u, 0.5),
                wi,
                wj: v(&mut u, 10.0),
                mi: 1e-3 * (1.0 + 0.2 * u()),
                mj: 1e-3 * (1.0 + 0.2 * u()),
                c,
                spring,
            });
        }
        out
    }

    #[test]
    fn every_lane_has_the_bits_of_the_scalar_kernel() {
        let cases = cases();
        for allow_tension in [false, true] {
            for chunk in cases.chunks(LANES) {
                // Lane k is the pair (2k, 2k + 1) of these arrays.
                let pos: Vec<Vec3> = chunk.iter().flat_map(|c| [c.pi, c.pj]).collect();
                let vel: Vec<Vec3> = chunk.iter().flat_map(|c| [c.vi, c.vj]).collect();
                let omega: Vec<Vec3> = chunk.iter().flat_map(|c| [c.wi, c.wj]).collect();
                let radius: Vec<f64> = chunk.iter().flat_map(|c| [c.ri, c.rj]).collect();
                let mass: Vec<f64> = chunk.iter().flat_map(|c| [c.mi, c.mj]).collect();
                let mut p = PairSource::new(pos.len(), &pos, &vel, &omega, &radius, &mass);
                let mut spring = V::default();
                for (k, c) in chunk.iter().enumerate() {
                    p.i[k] = 2 * k;
                    p.j[k] = 2 * k + 1;
                    p.e_star.0[k] = c.c.e_star;
                    p.g_star.0[k] = c.c.g_star;
                    p.damping.0[k] = c.c.damping;
                    p.tangential_damping_ratio.0[k] = c.c.tangential_damping_ratio;
                    p.friction.0[k] = c.c.friction;
                    p.rolling_friction.0[k] = c.c.rolling_friction;
                    p.active.set(k, k != 1); // lane 1 stays inactive: its history must not change
                    spring.set(k, &c.spring);
                }
                let out = hertz_mindlin_lanes(&p, &mut spring, allow_tension, 1e-5);
                for (k, c) in chunk.iter().enumerate() {
                    if k == 1 {
                        assert!(!out.touching.get(k));
                        assert_eq!(bits(&spring.get(k)), bits(&c.spring));
                        continue;
                    }
                    let (want, want_spring) = scalar(c, allow_tension, 1e-5);
                    assert_eq!(bits(&spring.get(k)), bits(&want_spring), "history, lane {k}");
                    match want {
                        None => assert!(!out.touching.get(k)),
                        Some((f, ti, tj)) => {
                            assert!(out.touching.get(k));
                            assert_eq!(bits(&out.force.get(k)), bits(&f), "force");
                            assert_eq!(bits(&out.torque_i.get(k)), bits(&ti), "torque i");
                            assert_eq!(bits(&out.torque_j.get(k)), bits(&tj), "torque j");
                        }
                    }
                }
            }
        }
    }
}
