//! Rolling resistance sub-model, elastic–plastic spring–dashpot (EPSD; Ai et al., Powder
//! Technol. 206 (2011) 269, model Type C; EDEM "Type C"; LIGGGHTS `rolling_friction epsd`):
//! M = M^k + M^d. The spring torque is incremental, ΔM^k = −k_r Δθ_r with Δθ_r = ω_rel,t dt
//! (the tangential part of the relative angular velocity), k_r = 2.25 kn μr² Rr², and capped at
//! |M^k| ≤ μr Rr Fn (full mobilisation); the viscous part M^d = −ηr · 2√(I_r k_r) · ω_rel,t
//! acts only below the cap (Ai et al.). Rr = R*, kn the normal secant stiffness Fn/δ of the
//! normal law, I_r the equivalent moment of inertia about the contact point,
//! 1/I_r = 1/(I_i + m_i r_i²) + 1/(I_j + m_j r_j²) (I_i + m_i r_i² for a wall or tool).
//! The stored spring torque is turned into the current tangent plane every step (projected and
//! rescaled to its length), as the tangential spring is. Off (and history cleared) when μr = 0
//! or Fn ≤ 0. Units: torques [N·m], stiffness [N·m/rad], ω [rad/s].

use crate::Vec3;

/// Inputs of the EPSD torque of one contact.
#[derive(Clone, Copy, Debug)]
pub struct EpsdInput {
    /// Unit contact normal.
    pub normal: Vec3,
    /// ωi − ωj [rad/s].
    pub omega_rel: Vec3,
    /// Normal secant stiffness kn [N/m].
    pub kn: f64,
    /// Rolling friction μr [1].
    pub mu_r: f64,
    /// Rolling radius Rr = R* [m].
    pub r_roll: f64,
    /// Equivalent moment of inertia I_r [kg·m²].
    pub inertia: f64,
    /// Viscous damping ratio ηr [1].
    pub damping: f64,
    /// Normal force Fn [N] (repulsive part).
    pub normal_force: f64,
    /// Time step [s].
    pub dt: f64,
}

/// Rolling torque on body i [N·m] (body j receives the opposite); updates the stored spring
/// torque `spring` M^k [N·m] (with the sign of the torque it applies to body j).
#[inline]
pub fn rolling_torque_epsd(spring: &mut Vec3, c: &EpsdInput) -> Vec3 {
    if c.mu_r == 0.0 || c.normal_force <= 0.0 {
        *spring = Vec3::zeros();
        return Vec3::zeros();
    }
    let n = &c.normal;
    let len2 = spring.norm_squared();
    if len2 > 0.0 {
        let proj = *spring - n * spring.dot(n);
        let p2 = proj.norm_squared();
        *spring = if p2 > 0.0 { proj * (len2 / p2).sqrt() } else { Vec3::zeros() };
    }
    let wt = c.omega_rel - n * c.omega_rel.dot(n);
    let k_r = 2.25 * c.kn * c.mu_r * c.mu_r * c.r_roll * c.r_roll;
    *spring += wt * (k_r * c.dt);
    let cap = c.mu_r * c.r_roll * c.normal_force;
    let m2 = spring.norm_squared();
    if m2 > cap * cap {
        *spring *= cap / m2.sqrt();
        return -*spring;
    }
    -(*spring + wt * (c.damping * 2.0 * (c.inertia * k_r).sqrt()))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn input(w: Vec3) -> EpsdInput {
        EpsdInput {
            normal: Vec3::z(),
            omega_rel: w,
            kn: 1e4,
            mu_r: 0.1,
            r_roll: 0.01,
            inertia: 1e-6,
            damping: 0.0,
            normal_force: 1.0,
            dt: 1e-3,
        }
    }

    #[test]
    fn spring_builds_then_caps() {
        let mut m = Vec3::zeros();
        // k_r = 2.25·1e4·0.01·1e-4 = 2.25e-2 N·m/rad; one step of 0.1 rad/s: 2.25e-6 N·m.
        let t = rolling_torque_epsd(&mut m, &input(Vec3::new(0.1, 0.0, 0.0)));
        assert!((t.x + 2.25e-6).abs() < 1e-18 && t.y == 0.0);
        // Twisting about the normal is not resisted.
        let mut m2 = Vec3::zeros();
        assert_eq!(rolling_torque_epsd(&mut m2, &input(Vec3::new(0.0, 0.0, 5.0))), Vec3::zeros());
        // Cap μr Rr Fn = 1e-3 N·m.
        let t = rolling_torque_epsd(&mut m, &input(Vec3::new(1e3, 0.0, 0.0)));
        assert!((t.norm() - 1e-3).abs() < 1e-15 && (m.norm() - 1e-3).abs() < 1e-15);
    }
}
