//! Hertz normal sub-model (EDEM "Hertz-Mindlin (no slip)"): elastic Fn = (4/3) E* √R* δ^{3/2}
//! and damping Fn^d = −2√(5/6) β √(Sn m*) vn with Sn = 2 E* √(R* δ) (Tsuji et al. 1992).

/// Normal force split into its parts (positive = repulsive) [N].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NormalForce {
    /// Elastic part (4/3) E* √R* δ^{3/2} [N], ≥ 0.
    pub elastic: f64,
    /// Damping part γn·δ̇ [N]; opposes the overlap rate, so negative while separating.
    pub damping: f64,
    /// The damper γn = −2√(5/6) β √(Sn m*) [N·s/m].
    pub gamma: f64,
}

impl NormalForce {
    /// Elastic + damping [N]; may be negative (attractive) at the end of a damped contact.
    #[inline]
    #[must_use]
    pub fn total(&self) -> f64 {
        self.elastic + self.damping
    }
}

/// Hertz spring and dashpot for overlap `overlap` δ [m] and overlap rate `overlap_rate` δ̇ [m/s]
/// (positive while approaching). `sqrt_rd` = √(R* δ) [m] is computed once per contact by the
/// caller, `e_star` E* [Pa], `m_eff` m* [kg], `damping` = −2√(5/6)β [1].
#[inline]
#[must_use]
pub fn hertz_normal(
    overlap: f64,
    overlap_rate: f64,
    sqrt_rd: f64,
    e_star: f64,
    m_eff: f64,
    damping: f64,
) -> NormalForce {
    // Sn = 2 E* √(R* δ); (4/3) E* √R* δ^{3/2} = (2/3) Sn δ.
    let sn = 2.0 * e_star * sqrt_rd;
    let elastic = (2.0 / 3.0) * sn * overlap;
    let gamma_n = damping * (sn * m_eff).sqrt();
    NormalForce { elastic, damping: gamma_n * overlap_rate, gamma: gamma_n }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn elastic_matches_hertz() {
        let (e, r, d) = (25e9, 0.005, 1e-4);
        let f = hertz_normal(d, 0.0, (r * d).sqrt(), e, 1.0, 0.0);
        let hertz = 4.0 / 3.0 * e * r.sqrt() * d.powf(1.5);
        assert!((f.elastic - hertz).abs() / hertz < 1e-14);
        assert_eq!(f.damping, 0.0);
    }
}
