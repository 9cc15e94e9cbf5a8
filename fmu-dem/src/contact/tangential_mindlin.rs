//! Mindlin tangential sub-model with history (EDEM "Hertz-Mindlin (no slip)"): spring
//! Ft = −St δt with St = 8 G* √(R* δ), dashpot Ft^d = −2√(5/6) β √(St m*) vt, Coulomb cap
//! |Ft| ≤ μs Fn. The stored spring displacement δt is turned into the current tangent plane
//! every step (projected, then rescaled to its former length) before the increment vt·dt.

use crate::Vec3;

/// Relative normal-component size below which the history rescale is skipped.
pub(crate) const RESCALE_SKIP: f64 = 2e-12;

/// Tangential force on body i [N] for one step. Updates the spring displacement `spring` δt [m]
/// (world frame) in place.
///
/// * `normal`: unit contact normal; `vt`: tangential relative velocity of i's contact point
///   with respect to the other body's [m/s];
/// * `st`: tangential stiffness St [N/m], `gamma_t`: tangential damper [N·s/m];
/// * `cap`: Coulomb limit μs·Fn [N] (≥ 0); `dt`: time step [s].
///
/// When the trial force −St δt − γt vt exceeds the cap it is scaled to the cap, and δt is reset
/// to −Ft/St so that |St δt| = μs Fn: the spring holds exactly the sliding force, and a reversal
/// of the sliding direction starts from the cap (no stored excess).
// Always inlined: it is the bulk of the contact kernels, and with two call sites (plain and
// composed) the inliner would otherwise keep it out of line.
#[inline(always)]
pub fn mindlin_tangential(
    spring: &mut Vec3,
    normal: &Vec3,
    vt: &Vec3,
    st: f64,
    gamma_t: f64,
    cap: f64,
    dt: f64,
) -> Vec3 {
    let len2 = spring.norm_squared();
    if len2 > 0.0 {
        let sn = spring.dot(normal);
        let proj = *spring - normal * sn;
        // Rescale to the former length; when the normal component is tiny the factor
        // 1/√(1 − x), x = (δt·n)²/|δt|², differs from 1 by < 1e-12 and is skipped (saves a
        // square root in the common slowly-turning contact).
        let x = sn * sn;
        *spring = if x <= RESCALE_SKIP * len2 {
            proj
        } else {
            let p2 = proj.norm_squared();
            if p2 > 0.0 {
                proj * (len2 / p2).sqrt()
            } else {
                Vec3::zeros()
            }
        };
    }
    *spring += vt * dt;
    let trial = -st * *spring - gamma_t * vt;
    let t2 = trial.norm_squared();
    if t2 <= cap * cap {
        return trial;
    }
    if cap <= 0.0 {
        *spring = Vec3::zeros();
        return Vec3::zeros();
    }
    let ft = trial * (cap / t2.sqrt());
    *spring = -ft / st;
    ft
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stick_then_slip_rescales_history() {
        let n = Vec3::z();
        let mut s = Vec3::zeros();
        let vt = Vec3::new(1.0, 0.0, 0.0);
        // Stick: spring grows by vt dt.
        let f = mindlin_tangential(&mut s, &n, &vt, 1000.0, 0.0, 10.0, 1e-3);
        assert!((f.x + 1.0).abs() < 1e-12 && (s.x - 1e-3).abs() < 1e-15);
        // Slip: trial 1000*0.011 = 11 > 10 → capped, spring shortened to 10/1000.
        s = Vec3::new(0.01, 0.0, 0.0);
        let f = mindlin_tangential(&mut s, &n, &vt, 1000.0, 0.0, 10.0, 1e-3);
        assert!((f.norm() - 10.0).abs() < 1e-12);
        assert!((1000.0 * s.norm() - 10.0).abs() < 1e-12);
    }

    #[test]
    fn history_turns_into_new_tangent_plane() {
        let mut s = Vec3::new(1e-3, 0.0, 0.0);
        let n = Vec3::new(1.0, 0.0, 1.0).normalize();
        let _ = mindlin_tangential(&mut s, &n, &Vec3::zeros(), 1.0, 0.0, 1e9, 1e-3);
        assert!(s.dot(&n).abs() < 1e-18);
        assert!((s.norm() - 1e-3).abs() < 1e-15);
    }
}
