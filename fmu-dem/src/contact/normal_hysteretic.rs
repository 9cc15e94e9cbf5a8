//! Hysteretic spring normal sub-model (Walton & Braun 1986; EDEM "Hysteretic Spring";
//! `/work/shared/FORCE_LAWS.md`): loading Fn = K1 δ while K1 δ < K2 (δ − δ0), unloading and
//! reloading Fn = K2 (δ − δ0) for δ > δ0, Fn = 0 once δ ≤ δ0, with K1 = 5 R* Y (Y = min(Y1, Y2),
//! yield strength [Pa]) and K2 = K1/e², so that the coefficient of restitution is
//! e = √(K1/K2). The history is δmax [m]: δ0 = δmax (1 − K1/K2); loading (δ ≥ δmax) moves it.
//! The contact is forgotten when the surfaces separate (δ ≤ 0: the caller resets δmax). No
//! dashpot: the energy loss is the hysteresis.
//!
//! Time step: the Rayleigh rule sizes dt from E, ν and ρ, not from K2; the unloading contact
//! lasts π√(m*/K2)/2, so check that dt resolves it (≥ 10 steps) when Y is large or e small.

/// Mixed hysteretic-spring coefficients of a pair.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct HystereticCoeffs {
    /// K1 / R* = 5 Y [Pa].
    pub k1_per_radius: f64,
    /// K1/K2 = e² [1].
    pub k1_over_k2: f64,
}

impl HystereticCoeffs {
    /// From the yield strength Y [Pa] and the restitution e [1].
    #[must_use]
    pub fn new(yield_strength: f64, restitution: f64) -> Self {
        Self { k1_per_radius: 5.0 * yield_strength, k1_over_k2: restitution * restitution }
    }

    /// Loading stiffness K1 [N/m] for effective radius `r_eff` [m].
    #[inline]
    #[must_use]
    pub fn k1(&self, r_eff: f64) -> f64 {
        self.k1_per_radius * r_eff
    }

    /// Normal force [N] (≥ 0) at overlap δ > 0 [m]; updates δmax [m].
    #[inline]
    pub fn force(&self, overlap: f64, r_eff: f64, delta_max: &mut f64) -> f64 {
        let k1 = self.k1(r_eff);
        if overlap >= *delta_max {
            *delta_max = overlap;
            return k1 * overlap;
        }
        // K2 (δ − δ0) with δ0 = δmax (1 − K1/K2).
        let k2 = k1 / self.k1_over_k2;
        let delta0 = *delta_max * (1.0 - self.k1_over_k2);
        (k2 * (overlap - delta0)).max(0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn loading_unloading_residual_overlap() {
        let c = HystereticCoeffs::new(1e6, 0.5);
        let r = 0.002;
        let k1 = 5.0 * 1e6 * r;
        let mut h = 0.0;
        assert_eq!(c.force(1e-4, r, &mut h), k1 * 1e-4);
        // δ0 = δmax (1 − e²) = 0.75e-4; K2 = 4 K1.
        let f = c.force(0.9e-4, r, &mut h);
        assert!((f - 4.0 * k1 * 0.15e-4).abs() < 1e-9 * f);
        assert_eq!(c.force(0.7e-4, r, &mut h), 0.0);
        // Reloading follows K2 back to the loading line, then K1.
        assert!((c.force(0.95e-4, r, &mut h) - 4.0 * k1 * 0.2e-4).abs() < 1e-9);
        assert_eq!(c.force(1.1e-4, r, &mut h), k1 * 1.1e-4);
    }
}
