//! Linear cohesion sub-model, EDEM "Linear Cohesion V2": a normal force F = −k A added to the
//! normal law, k = cohesion energy density [J/m³], A = π r_ov² the contact area. V2 takes
//! r_ov² = R* δ (the Hertz contact radius squared; R* = R for a sphere on a wall), which gives
//! the ratios FORCE_LAWS.md quotes for a monodisperse system with V1's r_ov² = 2Rδ (the lens
//! radius of a sphere of radius R): F_V2 = F_V1/4 particle–particle (R* = R/2) and F_V1/2
//! particle–geometry (R* = R). Attractive, only while the surfaces overlap (δ > 0).

/// Cohesion force [N] (≤ 0, attractive) for `k_pi` = π k [J/m³], overlap δ > 0 [m] and effective
/// radius R* [m]: −π k R* δ.
#[inline]
#[must_use]
pub fn linear_cohesion(k_pi: f64, overlap: f64, r_eff: f64) -> f64 {
    -k_pi * r_eff * overlap
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hand_calculation() {
        // k = 3e4 J/m³, R* = 2.5 mm, δ = 0.1 mm: A = π·2.5e-3·1e-4 = 7.854e-7 m², F = 2.356e-2 N.
        let f = linear_cohesion(std::f64::consts::PI * 3e4, 1e-4, 2.5e-3);
        assert!((f + 2.356_194_490e-2).abs() < 1e-11, "{f}");
    }
}
