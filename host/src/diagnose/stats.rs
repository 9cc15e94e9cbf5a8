//! Small statistics of the diagnosis: normal densities and quantiles, log-sum-exp, Pearson
//! correlation and cosine similarity, permutation and sign-flip tests, Benjamini–Hochberg
//! adjusted p-values (Benjamini & Hochberg 1995), percentiles (linear interpolation between
//! order statistics) and a seeded generator with normal variates (Box–Muller).

use statrs::distribution::{ContinuousCDF, Normal};

pub(crate) use crate::doe::design::SplitMix64 as Rng;

/// ln N(x; mean, var).
pub fn ln_normal(x: f64, mean: f64, var: f64) -> f64 {
    -0.5 * ((x - mean).powi(2) / var + (2.0 * std::f64::consts::PI * var).ln())
}

/// The standard normal CDF.
pub fn phi(x: f64) -> f64 {
    Normal::new(0.0, 1.0).expect("the standard normal exists").cdf(x)
}

/// The standard normal quantile.
pub fn phi_inv(p: f64) -> f64 {
    Normal::new(0.0, 1.0).expect("the standard normal exists").inverse_cdf(p)
}

/// ln Σ exp(v).
pub fn log_sum_exp(v: &[f64]) -> f64 {
    let m = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if !m.is_finite() {
        return m;
    }
    m + v.iter().map(|x| (x - m).exp()).sum::<f64>().ln()
}

/// The Pearson correlation of two samples (0 when either is constant).
pub fn pearson(x: &[f64], y: &[f64]) -> f64 {
    let n = x.len() as f64;
    let (mx, my) = (x.iter().sum::<f64>() / n, y.iter().sum::<f64>() / n);
    let (mut sxy, mut sxx, mut syy) = (0.0, 0.0, 0.0);
    for (a, b) in x.iter().zip(y) {
        sxy += (a - mx) * (b - my);
        sxx += (a - mx).powi(2);
        syy += (b - my).powi(2);
    }
    if sxx <= 0.0 || syy <= 0.0 {
        0.0
    } else {
        sxy / (sxx * syy).sqrt()
    }
}

/// a·b / (|a| |b|) (0 when either is zero).
pub fn cosine(a: &[f64], b: &[f64]) -> f64 {
    let (ab, aa, bb) = a.iter().zip(b).fold((0.0, 0.0, 0.0), |(s, p, q), (x, y)| (s + x * y, p + x * x, q + y * y));
    if aa <= 0.0 || bb <= 0.0 {
        0.0
    } else {
        ab / (aa * bb).sqrt()
    }
}

/// The permutation p-value of |corr(x, y)|: (1 + #{perm ≥ observed}) / (1 + B).
pub(crate) fn permutation_p(x: &[f64], y: &[f64], permutations: usize, rng: &mut Rng) -> f64 {
    let observed = pearson(x, y).abs();
    let mut z = y.to_vec();
    let mut hits = 0usize;
    for _ in 0..permutations {
        rng.shuffle(&mut z);
        if pearson(x, &z).abs() >= observed - 1e-12 {
            hits += 1;
        }
    }
    (1 + hits) as f64 / (1 + permutations) as f64
}

/// The sign-flip p-value of |mean(z)| (symmetric null around 0).
pub(crate) fn sign_flip_p(z: &[f64], flips: usize, rng: &mut Rng) -> f64 {
    let n = z.len() as f64;
    let observed = (z.iter().sum::<f64>() / n).abs();
    let mut hits = 0usize;
    for _ in 0..flips {
        let m: f64 = z.iter().map(|v| if rng.next_u64() & 1 == 1 { *v } else { -*v }).sum::<f64>() / n;
        if m.abs() >= observed - 1e-12 {
            hits += 1;
        }
    }
    (1 + hits) as f64 / (1 + flips) as f64
}

/// Benjamini–Hochberg adjusted p-values (q-values), same order as `p`.
pub fn benjamini_hochberg(p: &[f64]) -> Vec<f64> {
    let m = p.len();
    let mut order: Vec<usize> = (0..m).collect();
    order.sort_by(|&a, &b| p[a].total_cmp(&p[b]).then(a.cmp(&b)));
    let mut q = vec![0.0; m];
    let mut running = 1.0f64;
    for (rank, &i) in order.iter().enumerate().rev() {
        running = running.min(p[i] * m as f64 / (rank + 1) as f64);
        q[i] = running.min(1.0);
    }
    q
}

/// The `f`-quantile (0..1) of `v` by linear interpolation between order statistics.
pub fn percentile(v: &[f64], f: f64) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    let x = f.clamp(0.0, 1.0) * (s.len() - 1) as f64;
    let (i, t) = (x.floor() as usize, x - x.floor());
    if i + 1 < s.len() {
        s[i] * (1.0 - t) + s[i + 1] * t
    } else {
        s[i]
    }
}

/// The median.
pub fn median(v: &[f64]) -> f64 {
    percentile(v, 0.5)
}

impl Rng {
    /// A standard normal variate (Box–Muller, one of the pair).
    pub(crate) fn normal(&mut self) -> f64 {
        let u1 = (self.next_f64()).max(1e-300);
        let u2 = self.next_f64();
        (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
    }

    /// Uniform in [lo, hi).
    pub(crate) fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next_f64()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bh_matches_the_step_up_definition() {
        // Benjamini & Hochberg (1995): q_(i) = min over j >= i of p_(j) m / j. Sorted p: 0.01,
        // 0.03, 0.04, 0.20 (m = 4) -> p m / j = 0.04, 0.06, 0.0533, 0.2 -> 0.04, 0.0533, 0.0533, 0.2.
        let q = benjamini_hochberg(&[0.01, 0.04, 0.03, 0.20]);
        let expect = [0.04, 0.16 / 3.0, 0.16 / 3.0, 0.2];
        for (a, b) in q.iter().zip(expect) {
            assert!((a - b).abs() < 1e-12, "{q:?}");
        }
    }

    #[test]
    fn normal_variates_have_unit_variance_and_the_cdf_its_known_values() {
        let mut r = Rng::new(3);
        let v: Vec<f64> = (0..20000).map(|_| r.normal()).collect();
        let m = v.iter().sum::<f64>() / v.len() as f64;
        let s2 = v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (v.len() - 1) as f64;
        assert!(m.abs() < 0.03 && (s2 - 1.0).abs() < 0.04, "{m} {s2}");
        assert!((phi(1.6448536269514722) - 0.95).abs() < 1e-9);
        assert!((phi_inv(0.975) - 1.959963984540054).abs() < 1e-9);
        assert!((log_sum_exp(&[1000.0, 1000.0]) - (1000.0 + 2f64.ln())).abs() < 1e-9);
    }

    #[test]
    fn a_permutation_test_finds_a_trend_and_not_noise() {
        let mut r = Rng::new(5);
        let x: Vec<f64> = (0..20).map(|k| k as f64).collect();
        let trend: Vec<f64> = x.iter().map(|v| 0.3 * v + r.normal()).collect();
        let noise: Vec<f64> = x.iter().map(|_| r.normal()).collect();
        assert!(permutation_p(&x, &trend, 999, &mut r) < 0.01);
        assert!(permutation_p(&x, &noise, 999, &mut r) > 0.01);
    }
}
