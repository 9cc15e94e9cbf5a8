//! Rolling friction sub-model, EDEM "Standard Rolling Friction" = constant directional torque
//! (CDT, Ai et al. 2011 Type A): τi = −μr Fn Ri ω̂i, Ri = distance from the contact point to the
//! centre of body i, ω̂i its unit angular velocity. Off (no cost) when μr = 0.

use crate::Vec3;

/// Angular speed [rad/s] below which the rolling torque is not applied: ω̂ is undefined at rest
/// (Type A is known to chatter in static states, Ai et al. 2011).
pub const OMEGA_EPS: f64 = 1e-9;

/// Rolling resistance torque on body i [N·m]: `mu_r` μr [1], `normal_force` Fn [N] (≥ 0),
/// `lever` Ri [m], `omega` ωi [rad/s].
#[inline]
#[must_use]
pub fn rolling_torque_cdt(mu_r: f64, normal_force: f64, lever: f64, omega: &Vec3) -> Vec3 {
    let w = omega.norm();
    if mu_r == 0.0 || w <= OMEGA_EPS || normal_force <= 0.0 {
        return Vec3::zeros();
    }
    omega * (-mu_r * normal_force * lever / w)
}
