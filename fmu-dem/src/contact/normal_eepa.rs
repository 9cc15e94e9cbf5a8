//! EEPA normal sub-model, Edinburgh Elasto-Plastic Adhesion (Morrissey 2013 PhD thesis;
//! Thakur et al., Granular Matter 16 (2014) 383–400; `/work/shared/FORCE_LAWS.md`), with the
//! per-contact history δpⁿ (plastic overlap to the power n). Forces in N, positive = repulsive:
//!
//! * virgin loading, while λp δⁿ ≥ δpⁿ: f = f0 + k1 δⁿ, and δpⁿ := λp δⁿ (so δpⁿ = λp δmaxⁿ);
//! * unloading/reloading: f = f0 + k2 (δⁿ − δpⁿ), down to the adhesive branch;
//! * adhesive branch, where −k_adh δ^X ≥ k2 (δⁿ − δpⁿ): f = f0 − k_adh δ^X.
//!
//! In one expression f − f0 = k1δⁿ on virgin loading, else max(k2(δⁿ − δpⁿ), −k_adh δ^X).
//! k1 = (4/3)E*√R* for n = 1.5 (Hertz-like), 2E*R* for n = 1; k2 = k1/(1 − λp). The largest
//! adhesive force f_min = 1.5 π Δγ a, with a the contact-patch radius at the plastic overlap,
//! a² = 2R*δp (the sphere–sphere or sphere–plane intersection radius to first order in δp/R;
//! LIGGGHTS `normal_model_edinburgh.h` computes the exact lens), is capped at 0.5 k2 δpⁿ as in
//! LIGGGHTS; the branches meet at δ_minⁿ = δpⁿ − f_min/k2 and k_adh = f_min/δ_min^X.
//!
//! Simplification (documented choice): the adhesive branch is reversible; LIGGGHTS also lowers
//! δp when a contact reloads from the adhesive branch, this model does not.
//!
//! Damping uses the tangent stiffness of virgin loading, Sn = n k1 δ^{n−1} (= 2E*√(R*δ) for
//! n = 1.5, the Hertz–Mindlin Sn), in the Tsuji dashpot γn = −2√(5/6)β√(Sn m*). The unloading
//! branch is stiffer by k2/k1 = 1/(1 − λp) than the Hertz curve the Rayleigh time step is sized
//! for; at large λp check that dt resolves it.

/// Mixed EEPA coefficients of a pair.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct EepaCoeffs {
    /// k1 / √R* [N/m²] (n = 1.5: (4/3)E*) or k1 / R* [Pa] (n = 1: 2E*).
    pub k1_factor: f64,
    /// n = 1 (linear) rather than 1.5.
    pub linear: bool,
    /// k2/k1 = 1/(1 − λp) [1].
    pub k2_over_k1: f64,
    /// λp [1].
    pub plasticity_ratio: f64,
    /// X [1].
    pub tensile_exponent: f64,
    /// 1.5 π Δγ [N/m].
    pub adhesion: f64,
    /// f0 [N] (≤ 0).
    pub pull_off_force: f64,
    /// ξ [1].
    pub tangential_multiplier: f64,
}

/// EEPA output for one contact.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EepaForce {
    /// f [N] including f0, positive = repulsive.
    pub force: f64,
    /// Tangent stiffness of virgin loading n k1 δ^{n−1} [N/m] (damping).
    pub sn: f64,
    /// Secant stiffness of virgin loading k1 δ^{n−1} [N/m] (EPSD rolling spring).
    pub k_secant: f64,
}

impl EepaCoeffs {
    /// Mix from E* [Pa] and the parameters.
    #[must_use]
    pub fn new(e_star: f64, p: &crate::contact::laws::EepaParams) -> Self {
        let linear = p.slope_exponent == 1.0;
        Self {
            k1_factor: if linear { 2.0 * e_star } else { 4.0 / 3.0 * e_star },
            linear,
            k2_over_k1: 1.0 / (1.0 - p.plasticity_ratio),
            plasticity_ratio: p.plasticity_ratio,
            tensile_exponent: p.tensile_exponent,
            adhesion: 1.5 * std::f64::consts::PI * p.surface_energy,
            pull_off_force: p.pull_off_force,
            tangential_multiplier: p.tangential_stiffness_multiplier,
        }
    }

    /// k1 [N/mⁿ] for effective radius `r_eff` [m].
    #[inline]
    #[must_use]
    pub fn k1(&self, r_eff: f64) -> f64 {
        if self.linear {
            self.k1_factor * r_eff
        } else {
            self.k1_factor * r_eff.sqrt()
        }
    }

    #[inline]
    fn pow_n(&self, x: f64) -> f64 {
        if self.linear {
            x
        } else {
            x * x.sqrt()
        }
    }

    #[inline]
    fn root_n(&self, x: f64) -> f64 {
        // x^{1/n}: n = 1.5 gives x^{2/3} = cbrt(x²).
        if self.linear {
            x
        } else {
            (x * x).cbrt()
        }
    }

    /// Branch boundaries of a contact with plastic-overlap power `dp_n` = δpⁿ [mⁿ]: the largest
    /// adhesive force f_min [N] (≥ 0, without f0), the overlap δ_min [m] where the branches meet
    /// and k_adh [N/m^X].
    #[must_use]
    pub fn adhesive_branch(&self, r_eff: f64, dp_n: f64) -> (f64, f64, f64) {
        if dp_n <= 0.0 {
            return (0.0, 0.0, 0.0);
        }
        let k2 = self.k1(r_eff) * self.k2_over_k1;
        let dp = self.root_n(dp_n);
        let a = (2.0 * r_eff * dp).sqrt();
        let f_min = (self.adhesion * a).min(0.5 * k2 * dp_n);
        if f_min <= 0.0 {
            return (0.0, dp, 0.0);
        }
        let d_min = self.root_n(dp_n - f_min / k2);
        (f_min, d_min, f_min / d_min.powf(self.tensile_exponent))
    }

    /// Normal force at overlap `overlap` δ > 0 [m]; updates the history `dp_n` = δpⁿ [mⁿ].
    #[inline]
    pub fn force(&self, overlap: f64, r_eff: f64, dp_n: &mut f64) -> EepaForce {
        let k1 = self.k1(r_eff);
        let dn = self.pow_n(overlap);
        let (sn, k_secant) = if self.linear {
            (k1, k1)
        } else {
            let s = k1 * overlap.sqrt();
            (1.5 * s, s)
        };
        let f = if *dp_n <= self.plasticity_ratio * dn {
            *dp_n = self.plasticity_ratio * dn;
            k1 * dn
        } else {
            let k2 = k1 * self.k2_over_k1;
            let unload = k2 * (dn - *dp_n);
            if unload >= 0.0 {
                // The adhesive branch -k_adh δ^X is never positive, so it cannot win the max:
                // skip its roots and powers (most unloading contacts of a loaded bed are here).
                unload
            } else {
                let (_, _, k_adh) = self.adhesive_branch(r_eff, *dp_n);
                unload.max(-k_adh * overlap.powf(self.tensile_exponent))
            }
        };
        EepaForce { force: self.pull_off_force + f, sn, k_secant }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::laws::EepaParams;

    const R: f64 = 0.005;
    const E: f64 = 5e7;

    fn coeffs(f0: f64) -> EepaCoeffs {
        // Seed 002 Table 1 values (λp 0.3, n 1.5, X 2.69); Δγ lowered so f_min is not capped.
        let p = EepaParams {
            plasticity_ratio: 0.3,
            slope_exponent: 1.5,
            tensile_exponent: 2.69,
            surface_energy: 5.0,
            pull_off_force: f0,
            tangential_stiffness_multiplier: 0.59,
        };
        EepaCoeffs::new(E, &p)
    }

    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs().max(1e-300)
    }

    /// Loading to δmax, unloading through zero force to the adhesive branch, reloading past δmax:
    /// every point against the branch formulas.
    #[test]
    fn load_unload_reload_cycle_traces_the_three_branches() {
        let f0 = -0.01;
        let c = coeffs(f0);
        let k1 = 4.0 / 3.0 * E * R.sqrt();
        let k2 = k1 / (1.0 - 0.3);
        let mut h = 0.0;
        let dmax = 1e-4;
        // Virgin loading.
        for k in 1..=10 {
            let d = dmax * k as f64 / 10.0;
            let f = c.force(d, R, &mut h).force;
            assert!(rel(f, f0 + k1 * d.powf(1.5)) < 1e-12, "virgin {d}: {f}");
        }
        // δpⁿ = λp δmaxⁿ: residual plastic overlap δp = λp^{1/n} δmax.
        let dp = 0.3f64.powf(1.0 / 1.5) * dmax;
        assert!(rel(h, 0.3 * dmax.powf(1.5)) < 1e-12);
        // Unloading branch: f0 + k2(δⁿ − δpⁿ); zero elastic part exactly at δp.
        for d in [0.9 * dmax, 0.7 * dmax, dp * 1.2, dp] {
            let f = c.force(d, R, &mut h).force;
            let expect = f0 + k2 * (d.powf(1.5) - dp.powf(1.5));
            assert!((f - expect).abs() < 1e-12 * k1 * dmax.powf(1.5), "unload {d}: {f} vs {expect}");
        }
        assert!((c.force(dp, R, &mut h).force - f0).abs() < 1e-12);
        // Branch meeting point and the minimum force f0 − 1.5πΔγa with a = √(2R*δp).
        let (f_min, d_min, k_adh) = c.adhesive_branch(R, h);
        let a = (2.0 * R * dp).sqrt();
        assert!(rel(f_min, 1.5 * std::f64::consts::PI * 5.0 * a) < 1e-12);
        assert!(f_min < 0.5 * k2 * dp.powf(1.5), "cap active: choose a smaller surface energy");
        assert!(rel(d_min, (dp.powf(1.5) - f_min / k2).powf(1.0 / 1.5)) < 1e-12);
        assert!(rel(k2 * (d_min.powf(1.5) - dp.powf(1.5)), -f_min) < 1e-9);
        // Scan the unloading to find the smallest force: it is f0 − f_min, at δ_min.
        let mut fmin_seen = f64::INFINITY;
        let mut at = 0.0;
        for k in 0..=20000 {
            let d = dp * (1.0 - k as f64 / 20000.0) + 1e-12;
            let f = c.force(d, R, &mut h).force;
            if f < fmin_seen {
                fmin_seen = f;
                at = d;
            }
        }
        println!(
            "EEPA pull-off: min force {fmin_seen:.6e} N at {at:.4e} m; formula {:.6e} N at {d_min:.4e} m",
            f0 - f_min
        );
        // The minimum is the corner where the branches meet: exact at δ_min, and the scan (step
        // δp/20000) comes within one step's slope of it.
        assert!(rel(c.force(d_min, R, &mut h).force, f0 - f_min) < 1e-9);
        assert!(rel(fmin_seen, f0 - f_min) < 1e-4);
        assert!(rel(at, d_min) < 1e-3);
        // Adhesive branch below δ_min: f0 − k_adh δ^X.
        for d in [0.8 * d_min, 0.3 * d_min] {
            let f = c.force(d, R, &mut h).force;
            assert!(rel(f, f0 - k_adh * d.powf(2.69)) < 1e-12, "adhesive {d}");
        }
        // Reloading retraces adhesive then unloading branch (history unchanged) ...
        let f = c.force(0.5 * dmax, R, &mut h).force;
        assert!(rel(f, f0 + k2 * ((0.5 * dmax).powf(1.5) - dp.powf(1.5))) < 1e-12);
        // ... and joins virgin loading at δmax, beyond which δp grows.
        let d = 1.2 * dmax;
        let f = c.force(d, R, &mut h).force;
        assert!(rel(f, f0 + k1 * d.powf(1.5)) < 1e-12);
        assert!(rel(h, 0.3 * d.powf(1.5)) < 1e-12);
    }

    #[test]
    fn linear_exponent_and_plasticity() {
        let p = EepaParams {
            plasticity_ratio: 0.5,
            slope_exponent: 1.0,
            tensile_exponent: 1.5,
            surface_energy: 0.0,
            pull_off_force: 0.0,
            tangential_stiffness_multiplier: 1.0,
        };
        let c = EepaCoeffs::new(E, &p);
        let k1 = 2.0 * E * R;
        let mut h = 0.0;
        assert!(rel(c.force(1e-4, R, &mut h).force, k1 * 1e-4) < 1e-14);
        // λp = 0.5, n = 1: δp = δmax/2, k2 = 2 k1; no surface energy, so no tension.
        assert!(c.force(0.5e-4, R, &mut h).force.abs() < 1e-12);
        assert!(rel(c.force(0.75e-4, R, &mut h).force, 2.0 * k1 * 0.25e-4) < 1e-12);
        assert_eq!(c.force(0.25e-4, R, &mut h).force, 0.0);
    }
}
