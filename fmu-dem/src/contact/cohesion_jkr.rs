//! JKR cohesion sub-model (EDEM "Hertz-Mindlin with JKR"; Johnson, Kendall & Roberts 1971;
//! `/work/shared/FORCE_LAWS.md`). The JKR normal force, as a function of the contact radius a,
//!
//!   F_JKR(a) = (4E*/(3R*)) a³ − √(8πγE*) a^{3/2},   δ(a) = a²/R* − √(2πγa/E*),
//!
//! is used for loading and unloading alike (stateless), on the stable branch a ≥ a_c, from the
//! Hertz limit at large δ down to the critical overlap δc < 0 (a gap) where dδ/da = 0:
//! a_c³ = πγR*²/(8E*), δc = −3a_c²/R*, F(δc) = −(5/6)πγR*. The minimum force, the pull-off
//! force, is F_po = −(3/2)πγR* (at a³ = 9πγR*²/(8E*)); F(δ = 0) = −(4/3)πγR*; F = 0 at
//! δ0 = a0²/(3R*), a0³ = 9πγR*²/(2E*).
//!
//! Convention for γ: the formulas above are the standard JKR curve with work of adhesion w = γ,
//! which makes the pull-off force (3/2)πγR* as EDEM states it. EDEM prints the curve as
//! −4√(πγE*)a^{3/2} + 4E*a³/(3R*), δ = a²/R* − 2√(πγa/E*), i.e. w = 2γ, whose pull-off would
//! be 3πγR*; the two statements cannot both hold, and this crate follows the stated pull-off.
//! EDEM's printed a_c = [(9πγR*²/(2E*))(3/4 − 1/√2)]^{1/3} is not the end of its own curve
//! either; δc here is where the stable branch ends (dδ/da = 0).
//!
//! As a sub-model this returns the difference to the Hertz force at the same overlap, so that
//! Hertz normal + JKR cohesion = F_JKR; the Coulomb limit uses only the repulsive part
//! (4E*/(3R*))a³ (EDEM), returned as a correction to the Hertz force too. a(δ) is the largest
//! root of s⁴/R* − √(2πγ/E*) s − δ = 0, s = √a, found by Newton's method from above (the
//! quartic is convex in s, so the iterates decrease monotonically to the root).

/// Mixed JKR coefficients of a pair.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct JkrCoeffs {
    /// 4E*/3 [Pa].
    pub hertz_factor: f64,
    /// √(8πγE*) [N/m^{3/2}].
    pub attraction: f64,
    /// √(2πγ/E*) [m^{1/2}].
    pub gap_factor: f64,
    /// 3 (πγ/(8E*))^{2/3} [m^{2/3}]: δc = −this · R*^{1/3}.
    pub critical_factor: f64,
}

/// JKR correction to the Hertz normal force of the same overlap.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CohesionForce {
    /// Added to the normal force [N]: F_JKR − F_Hertz (negative = attractive).
    pub force: f64,
    /// Added to the force that sets the Coulomb limit [N]: (4E*/(3R*))a³ − F_Hertz (≥ 0).
    pub support: f64,
}

impl JkrCoeffs {
    /// From E* [Pa] and the surface energy γ [J/m²].
    #[must_use]
    pub fn new(e_star: f64, surface_energy: f64) -> Self {
        let pg = std::f64::consts::PI * surface_energy;
        Self {
            hertz_factor: 4.0 / 3.0 * e_star,
            attraction: (8.0 * pg * e_star).sqrt(),
            gap_factor: (2.0 * pg / e_star).sqrt(),
            critical_factor: 3.0 * (pg / (8.0 * e_star)).powf(2.0 / 3.0),
        }
    }

    /// Critical overlap δc < 0 [m]: the force acts for δ > δc.
    #[inline]
    #[must_use]
    pub fn critical_overlap(&self, r_eff: f64) -> f64 {
        -self.critical_factor * r_eff.cbrt()
    }

    /// Contact radius a [m] on the stable branch at overlap δ ≥ δc [m].
    #[must_use]
    pub fn contact_radius(&self, overlap: f64, r_eff: f64) -> f64 {
        let c = self.gap_factor;
        // Start above the root: s0 ≥ (2R*|δ|)^{1/4} and ≥ (2cR*)^{1/3} give g(s0) ≥ 0 with s0
        // right of the minimum of g(s) = s⁴/R* − c s − δ.
        let mut s = (2.0 * r_eff * overlap.abs()).sqrt().sqrt().max((2.0 * c * r_eff).cbrt());
        let inv_r = 1.0 / r_eff;
        for _ in 0..100 {
            let s2 = s * s;
            let g = s2 * s2 * inv_r - c * s - overlap;
            let dg = 4.0 * s2 * s * inv_r - c;
            if dg.is_nan() || dg <= 0.0 {
                break;
            }
            let step = g / dg;
            s -= step;
            if step <= 1e-15 * s {
                break;
            }
        }
        s * s
    }

    /// Total JKR force F_JKR(δ) [N] and its repulsive part (4E*/(3R*))a³ [N], for δ > δc.
    #[inline]
    #[must_use]
    pub fn force(&self, overlap: f64, r_eff: f64) -> (f64, f64) {
        let a = self.contact_radius(overlap, r_eff);
        let a32 = a * a.sqrt();
        let rep = self.hertz_factor / r_eff * a32 * a32;
        (rep - self.attraction * a32, rep)
    }

    /// The cohesion sub-model: correction to the Hertz force `hertz` [N] (0 for δ ≤ 0).
    #[inline]
    #[must_use]
    pub fn cohesion(&self, overlap: f64, r_eff: f64, hertz: f64) -> CohesionForce {
        let (f, rep) = self.force(overlap, r_eff);
        CohesionForce { force: f - hertz, support: (rep - hertz).max(0.0) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    // γ = 0.1 J/m², R* = 2.5 mm (two 5 mm spheres), E = 5 MPa, ν = 0.3.
    const G: f64 = 0.1;
    const R: f64 = 2.5e-3;

    fn c() -> (JkrCoeffs, f64) {
        let e_star = 5e6 / (2.0 * (1.0 - 0.09));
        (JkrCoeffs::new(e_star, G), e_star)
    }

    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs()
    }

    #[test]
    fn closed_form_points() {
        let (j, e) = c();
        // δ = 0: F = −(4/3)πγR*.
        let (f0, _) = j.force(0.0, R);
        println!("JKR F(0) = {f0:.6e} N, closed form {:.6e}", -4.0 / 3.0 * PI * G * R);
        assert!(rel(f0, -4.0 / 3.0 * PI * G * R) < 1e-10);
        // Zero force at δ0 = a0²/(3R*), a0³ = 9πγR*²/(2E*).
        let a0 = (9.0 * PI * G * R * R / (2.0 * e)).cbrt();
        let d0 = a0 * a0 / (3.0 * R);
        assert!(rel(j.contact_radius(d0, R), a0) < 1e-10);
        assert!(j.force(d0, R).0.abs() < 1e-10 * PI * G * R);
        // Critical gap: δc = −3a_c²/R*, F(δc) = −(5/6)πγR*.
        let ac = (PI * G * R * R / (8.0 * e)).cbrt();
        let dc = j.critical_overlap(R);
        assert!(rel(dc, -3.0 * ac * ac / R) < 1e-12);
        let (fc, _) = j.force(dc, R);
        println!("JKR δc = {dc:.6e} m, F(δc) = {fc:.6e} N, closed form {:.6e}", -5.0 / 6.0 * PI * G * R);
        assert!(rel(fc, -5.0 / 6.0 * PI * G * R) < 1e-5);
        // Pull-off at a³ = 9πγR*²/(8E*): F = −(3/2)πγR* = −1.178 mN.
        let apo = (9.0 * PI * G * R * R / (8.0 * e)).cbrt();
        let dpo = apo * apo / R - (2.0 * PI * G * apo / e).sqrt();
        let (fpo, _) = j.force(dpo, R);
        assert!(rel(fpo, -1.5 * PI * G * R) < 1e-10);
        assert!((fpo + 1.178e-3).abs() < 1e-6);
        // Large overlap: F → Hertz from below, the repulsive part from above.
        let d = 0.02 * R;
        let (f, rep) = j.force(d, R);
        let hertz = 4.0 / 3.0 * e * R.sqrt() * d.powf(1.5);
        assert!(f < hertz && rep > hertz && rel(f, hertz) < 0.05);
    }

    #[test]
    fn dense_sweep_minimum_is_the_pull_off() {
        let (j, _) = c();
        let dc = j.critical_overlap(R);
        let mut fmin = f64::INFINITY;
        for k in 0..=100_000 {
            let d = dc * (1.0 - 1e-12) + (-2.0 * dc) * k as f64 / 100_000.0;
            fmin = fmin.min(j.force(d, R).0);
        }
        assert!(rel(fmin, -1.5 * PI * G * R) < 1e-6, "{fmin}");
    }
}
