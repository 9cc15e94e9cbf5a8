//! Hertz–Mindlin (no slip) contact model, EDEM's default, composed of the sub-models
//! `normal_hertz`, `tangential_mindlin` and `rolling_cdt`. Shared kinematics (√(R*δ), the
//! normal and tangential relative velocity) are computed once per contact. Sum order: normal
//! (elastic + damping, optionally limited to ≥ 0) along −n, then tangential; the rolling torque
//! is returned separately.
//!
//! Tension choice: EDEM and LIGGGHTS (`limitForce off`) let the damped normal force become
//! attractive near the end of a contact. This crate makes it an explicit switch,
//! `allow_tension`; the scenario default is `false` (no attraction: Fn = max(0, elastic +
//! damping), and the Coulomb cap uses that Fn), since the baseline soil has no adhesion and
//! cohesion is a separate model. Consequence, measured in `tests/dem/restitution.rs`: with
//! `true` the rebound coefficient equals the input e (0.4999 for e = 0.5); with `false` it is
//! higher (0.550 for e = 0.5, 0.325 for 0.2, 0.808 for 0.8), as Thornton et al. (2013) report for
//! Hertz contacts without tension. Calibrate e with the switch you run.
//!
//! The tangential damper uses γt = γn·√(St/Sn) = γn·√(4G*/E*), the same as
//! −2√(5/6)β√(St m*), with one square root less.

use super::normal_hertz::hertz_normal;
use super::rolling_cdt::rolling_torque_cdt;
use super::tangential_mindlin::mindlin_tangential;
use crate::material::PairCoeffs;
use crate::Vec3;

/// Kinematics of one contact, computed by the caller from the geometry and body velocities.
#[derive(Clone, Copy, Debug)]
pub struct ContactKinematics {
    /// Unit normal from body i towards body j.
    pub normal: Vec3,
    /// Overlap δ [m]: > 0 for the Hertz–Mindlin model; the composed model also takes the
    /// negative overlap (gap) of a JKR contact.
    pub overlap: f64,
    /// Velocity of i's material point at the contact minus j's [m/s].
    pub rel_vel: Vec3,
    /// Effective radius R* [m].
    pub r_eff: f64,
    /// Effective mass m* [kg].
    pub m_eff: f64,
}

/// Output of the contact model for body i (body j receives the opposite force).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactForce {
    /// Total contact force on i [N].
    pub force: Vec3,
    /// Normal force magnitude used (after the tension limit) [N].
    pub normal_force: f64,
}

/// The Hertz–Mindlin model with its switches.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct HertzMindlin {
    /// Allow an attractive (negative) normal force from damping (EDEM/LIGGGHTS default); `false`
    /// limits Fn to ≥ 0.
    pub allow_tension: bool,
}

impl HertzMindlin {
    /// Contact force on body i; updates the tangential spring `spring` δt [m] (history).
    #[inline]
    pub fn force(&self, k: &ContactKinematics, c: &PairCoeffs, spring: &mut Vec3, dt: f64) -> ContactForce {
        let sqrt_rd = (k.r_eff * k.overlap).sqrt();
        let vn = k.rel_vel.dot(&k.normal);
        let nf = hertz_normal(k.overlap, vn, sqrt_rd, c.e_star, k.m_eff, c.damping);
        let mut fnorm = nf.total();
        if !self.allow_tension && fnorm < 0.0 {
            fnorm = 0.0;
        }
        let vt = k.rel_vel - k.normal * vn;
        let st = 8.0 * c.g_star * sqrt_rd;
        let gamma_t = nf.gamma * c.tangential_damping_ratio;
        let ft = mindlin_tangential(spring, &k.normal, &vt, st, gamma_t, c.friction * fnorm.max(0.0), dt);
        ContactForce { force: ft - k.normal * fnorm, normal_force: fnorm }
    }

    /// Rolling-friction torque on a body with angular velocity `omega` [rad/s] whose centre is
    /// `lever` [m] from the contact point.
    #[inline]
    #[must_use]
    pub fn rolling_torque(&self, c: &PairCoeffs, normal_force: f64, lever: f64, omega: &Vec3) -> Vec3 {
        rolling_torque_cdt(c.rolling_friction, normal_force, lever, omega)
    }
}
