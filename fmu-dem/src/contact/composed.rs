//! The composed contact model: per material pair, the sub-model choice of `laws.rs` mixed into
//! [`PairModel`] coefficients before the time loop, and [`composed_force`], which evaluates one
//! contact from its sub-models and sums their forces in this order:
//!
//! 1. normal law (Hertz, EEPA or hysteretic spring): elastic part f_e and dashpot f_d
//!    (Tsuji γn = −2√(5/6)β√(Sn m*) with the law's Sn; none for the hysteretic spring);
//! 2. tension limit (`allow_tension = false`): f_e + f_d is kept ≥ min(f_e, 0), so damping
//!    never pulls beyond the law's own adhesion (for Hertz this is Fn ≥ 0, the plain model);
//! 3. cohesion (JKR correction F_JKR − F_Hertz, or linear −πkR*δ) is added: Fn;
//! 4. Mindlin tangential force with St = ξ·8G*√(R*δ) (ξ = 1 except EEPA), its dashpot, and the
//!    Coulomb cap μs·S, where S = max(0, f_e + f_d + JKR repulsive correction) is the repulsive
//!    part of the normal force (EDEM's JKR rule, applied to every cohesion law);
//! 5. total force on body i: Ft − n Fn. The rolling torque (CDT or EPSD, capped with S) is
//!    evaluated by the caller from the returned S and normal stiffness.
//!
//! For Hertz + no cohesion + CDT every operation is the one of `hertz_mindlin.rs`, so the result
//! is bit-identical to the plain kernel (tested); the step uses the plain kernel whenever every
//! pair is plain and this one otherwise, chosen once per pass. The law kinds are enums matched
//! per contact with static dispatch (no virtual call), and the contact's own pair decides.

use super::cohesion_jkr::JkrCoeffs;
use super::hertz_mindlin::ContactKinematics;
use super::laws::{CohesionLaw, ContactLaws, NormalLaw, RollingLaw};
use super::normal_eepa::EepaCoeffs;
use super::normal_hertz::hertz_normal;
use super::normal_hysteretic::HystereticCoeffs;
use super::tangential_mindlin::mindlin_tangential;
use crate::material::PairCoeffs;
use crate::Vec3;

/// Mixed normal-law coefficients.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum NormalCoeffs {
    /// Hertz (uses `PairCoeffs` only).
    Hertz,
    /// EEPA.
    Eepa(EepaCoeffs),
    /// Hysteretic spring.
    Hysteretic(HystereticCoeffs),
}

/// Mixed cohesion coefficients.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum CohesionCoeffs {
    /// None.
    None,
    /// JKR.
    Jkr(JkrCoeffs),
    /// Linear cohesion: π k [J/m³].
    Linear(f64),
}

/// Mixed rolling coefficients (μr is `PairCoeffs::rolling_friction`).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum RollingCoeffs {
    /// Constant directional torque.
    Cdt,
    /// EPSD with viscous damping ratio ηr [1].
    Epsd(f64),
}

/// The mixed sub-model coefficients of one material pair, with its elastic coefficients (one
/// table lookup per contact).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PairModel {
    /// Elastic, damping and friction coefficients of the pair.
    pub coeffs: PairCoeffs,
    /// Normal law.
    pub normal: NormalCoeffs,
    /// Cohesion law.
    pub cohesion: CohesionCoeffs,
    /// Rolling law.
    pub rolling: RollingCoeffs,
}

impl PairModel {
    /// Mix the laws of a pair with its elastic coefficients and restitution e [1].
    #[must_use]
    pub fn mix(laws: &ContactLaws, c: &PairCoeffs, restitution: f64) -> Self {
        Self {
            coeffs: *c,
            normal: match laws.normal {
                NormalLaw::Hertz => NormalCoeffs::Hertz,
                NormalLaw::Eepa(p) => NormalCoeffs::Eepa(EepaCoeffs::new(c.e_star, &p)),
                NormalLaw::Hysteretic(p) => {
                    NormalCoeffs::Hysteretic(HystereticCoeffs::new(p.yield_strength, restitution))
                }
            },
            cohesion: match laws.cohesion {
                CohesionLaw::None => CohesionCoeffs::None,
                CohesionLaw::Jkr { surface_energy } => CohesionCoeffs::Jkr(JkrCoeffs::new(c.e_star, surface_energy)),
                CohesionLaw::Linear { energy_density } => CohesionCoeffs::Linear(std::f64::consts::PI * energy_density),
            },
            rolling: match laws.rolling {
                RollingLaw::Cdt => RollingCoeffs::Cdt,
                RollingLaw::Epsd { damping } => RollingCoeffs::Epsd(damping),
            },
        }
    }

    /// Hertz + no cohesion + CDT.
    #[must_use]
    pub fn is_plain(&self) -> bool {
        matches!(
            (self.normal, self.cohesion, self.rolling),
            (NormalCoeffs::Hertz, CohesionCoeffs::None, RollingCoeffs::Cdt)
        )
    }

    /// Does the force reach into a gap (JKR)?
    #[inline]
    #[must_use]
    pub fn has_gap(&self) -> bool {
        matches!(self.cohesion, CohesionCoeffs::Jkr(_))
    }

    /// Largest gap −δc [m] over which a contact of effective radius up to `r_eff` [m] acts
    /// (0 without JKR).
    #[must_use]
    pub fn gap(&self, r_eff: f64) -> f64 {
        match self.cohesion {
            CohesionCoeffs::Jkr(j) => -j.critical_overlap(r_eff),
            _ => 0.0,
        }
    }
}

/// Output of the composed model for body i (body j receives the opposite force).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ComposedForce {
    /// Total contact force on i [N].
    pub force: Vec3,
    /// Normal force Fn [N] (positive = repulsive; negative with cohesion).
    pub normal_force: f64,
    /// Repulsive part S ≥ 0 [N]: sets the Coulomb and rolling caps.
    pub support: f64,
    /// Normal secant stiffness [N/m] (EPSD rolling spring).
    pub kn: f64,
}

/// Evaluate one contact, or `None` if the bodies do not interact (δ ≤ 0, or beyond the JKR gap
/// δ ≤ δc). Updates the tangential spring δt [m] and the normal-law history `normal_hist`
/// (EEPA δpⁿ, hysteretic δmax); both are cleared at and below zero overlap.
// Always inlined into the two kernels: the call and the `Option` return cost more than the
// plain model's whole normal law.
#[inline(always)]
pub fn composed_force(
    m: &PairModel,
    allow_tension: bool,
    k: &ContactKinematics,
    spring: &mut Vec3,
    normal_hist: &mut f64,
    dt: f64,
) -> Option<ComposedForce> {
    let c = &m.coeffs;
    let d = k.overlap;
    if d <= 0.0 {
        *spring = Vec3::zeros();
        *normal_hist = 0.0;
        return match m.cohesion {
            CohesionCoeffs::Jkr(j) if d > j.critical_overlap(k.r_eff) => {
                // In the gap: no Hertz force, no damping (Sn = 0), no tangential force.
                let f = j.cohesion(d, k.r_eff, 0.0).force;
                Some(ComposedForce { force: -k.normal * f, normal_force: f, support: 0.0, kn: 0.0 })
            }
            _ => None,
        };
    }
    let sqrt_rd = (k.r_eff * d).sqrt();
    let vn = k.rel_vel.dot(&k.normal);
    // (1) Normal law: elastic, damping; tangential stiffness and damper; secant stiffness.
    let (elastic, damping, st, gamma_t, kn) = match m.normal {
        NormalCoeffs::Hertz => {
            let nf = hertz_normal(d, vn, sqrt_rd, c.e_star, k.m_eff, c.damping);
            let kn = (4.0 / 3.0) * c.e_star * sqrt_rd;
            (nf.elastic, nf.damping, 8.0 * c.g_star * sqrt_rd, nf.gamma * c.tangential_damping_ratio, kn)
        }
        NormalCoeffs::Eepa(e) => {
            let f = e.force(d, k.r_eff, normal_hist);
            let gamma_n = c.damping * (f.sn * k.m_eff).sqrt();
            let st = e.tangential_multiplier * 8.0 * c.g_star * sqrt_rd;
            (f.force, gamma_n * vn, st, c.damping * (st * k.m_eff).sqrt(), f.k_secant)
        }
        NormalCoeffs::Hysteretic(h) => {
            let f = h.force(d, k.r_eff, normal_hist);
            let st = 8.0 * c.g_star * sqrt_rd;
            (f, 0.0, st, c.damping * (st * k.m_eff).sqrt(), h.k1(k.r_eff))
        }
    };
    // (2) Tension limit.
    let mut rep = elastic + damping;
    if !allow_tension {
        let floor = elastic.min(0.0);
        if rep < floor {
            rep = floor;
        }
    }
    // (3) Cohesion.
    let (fnorm, support) = match m.cohesion {
        CohesionCoeffs::None => (rep, rep.max(0.0)),
        CohesionCoeffs::Jkr(j) => {
            let coh = j.cohesion(d, k.r_eff, elastic);
            (rep + coh.force, (rep + coh.support).max(0.0))
        }
        CohesionCoeffs::Linear(k_pi) => (rep + super::cohesion_linear::linear_cohesion(k_pi, d, k.r_eff), rep.max(0.0)),
    };
    // (4) Tangential.
    let vt = k.rel_vel - k.normal * vn;
    let ft = mindlin_tangential(spring, &k.normal, &vt, st, gamma_t, c.friction * support, dt);
    // (5) Sum.
    Some(ComposedForce { force: ft - k.normal * fnorm, normal_force: fnorm, support, kn })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::HertzMindlin;
    use crate::material::{InteractionPair, Material};
    use crate::rng::SplitMix64;

    /// Hertz + none + CDT through the composed path gives the plain kernel's bits.
    #[test]
    fn plain_laws_match_the_hertz_mindlin_kernel_bitwise() {
        let m = Material { density: 2500.0, youngs_modulus: 5e6, poisson: 0.3 };
        let ip = InteractionPair { restitution: 0.5, friction: 0.5, rolling_friction: 0.1 };
        let c = PairCoeffs::mix(&m, &m, &ip);
        let pm = PairModel::mix(&ContactLaws::default(), &c, 0.5);
        assert!(pm.is_plain());
        let mut rng = SplitMix64::new(7);
        for allow_tension in [false, true] {
            let hm = HertzMindlin { allow_tension };
            for _ in 0..2000 {
                let n = Vec3::new(rng.uniform_in(-1.0, 1.0), rng.uniform_in(-1.0, 1.0), rng.uniform_in(-1.0, 1.0))
                    .normalize();
                let k = ContactKinematics {
                    normal: n,
                    overlap: rng.uniform_in(1e-7, 1e-4),
                    rel_vel: Vec3::new(rng.uniform_in(-1.0, 1.0), rng.uniform_in(-1.0, 1.0), rng.uniform_in(-1.0, 1.0)),
                    r_eff: rng.uniform_in(1e-3, 5e-3),
                    m_eff: rng.uniform_in(1e-4, 1e-3),
                };
                let s0 =
                    Vec3::new(rng.uniform_in(-1e-5, 1e-5), rng.uniform_in(-1e-5, 1e-5), rng.uniform_in(-1e-5, 1e-5));
                let (mut s1, mut s2, mut h) = (s0, s0, 0.0);
                let a = hm.force(&k, &c, &mut s1, 1e-5);
                let b = composed_force(&pm, allow_tension, &k, &mut s2, &mut h, 1e-5).unwrap();
                assert_eq!(a.force.map(f64::to_bits), b.force.map(f64::to_bits));
                assert_eq!(s1.map(f64::to_bits), s2.map(f64::to_bits));
                assert_eq!(a.normal_force.max(0.0).to_bits(), b.support.to_bits());
            }
        }
    }
}
