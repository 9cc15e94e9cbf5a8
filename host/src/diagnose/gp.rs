//! Gaussian-process regression (Rasmussen & Williams, Gaussian Processes for Machine Learning,
//! 2006, ch. 2 and 5): the surrogate of the simulator beside the response surfaces. A zero-mean
//! process on the standardized output y' = (y − ȳ)/s_y over inputs coded to [−1, 1] by their
//! ranges, with an anisotropic (ARD) stationary kernel plus a noise (nugget) term,
//!
//! ```text
//!   squared exponential:  k(x, x') = σ_f² exp(−r²/2)
//!   Matérn 5/2:           k(x, x') = σ_f² (1 + √5 r + 5 r²/3) exp(−√5 r)
//!   r² = Σ_i (x_i − x'_i)² / ℓ_i²,     K_y = K + σ_n² I,
//! ```
//!
//! its hyperparameters θ = (ln ℓ_1 … ln ℓ_d, ln σ_f, ln σ_n) fitted by maximizing the log
//! marginal likelihood
//!
//! ```text
//!   L(θ) = −½ y'ᵀ K_y⁻¹ y' − Σ ln diag(chol K_y) − n/2 ln 2π,
//!   ∂L/∂θ_j = ½ tr((α αᵀ − K_y⁻¹) ∂K_y/∂θ_j),   α = K_y⁻¹ y'   (R&W eq. 5.9),
//! ```
//!
//! by BFGS with a backtracking (Armijo) line search, projected on box bounds of θ, from a fixed
//! set of start points (deterministic: the same data give the same bits). The prediction is the
//! posterior of the latent function (the noise term is left out):
//! mean k_*ᵀ α, variance k(x_*, x_*) − v ᵀ v with v = L⁻¹ k_*, both mapped back to y's unit;
//! [`GaussianProcess::predict_difference`] gives the mean and variance of f(a) − f(b) with
//! their posterior covariance, which is what the diagnosis needs for Δ̂(c, s) − Δ̂(c, 0).

use nalgebra::{Cholesky, DMatrix, DVector, Dyn};

/// The covariance function.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Kernel {
    /// Squared exponential (infinitely smooth).
    SquaredExponential,
    /// Matérn ν = 5/2 (twice differentiable).
    Matern52,
}

/// Box bounds of the hyperparameters (coded inputs, standardized output).
pub const LENGTH_BOUNDS: [f64; 2] = [0.05, 50.0];
/// Bounds of σ_f (standardized output).
pub const SIGNAL_BOUNDS: [f64; 2] = [0.02, 50.0];
/// Bounds of σ_n (standardized output): the simulator is deterministic, so the noise term is a
/// nugget for conditioning and for what the kernel cannot represent.
pub const NOISE_BOUNDS: [f64; 2] = [1e-5, 1.0];

/// A fitted Gaussian process.
#[derive(Clone, Debug)]
pub struct GaussianProcess {
    kernel: Kernel,
    /// Coded training inputs, one row per point.
    x: Vec<Vec<f64>>,
    lo: Vec<f64>,
    hi: Vec<f64>,
    mean: f64,
    scale: f64,
    /// ln ℓ_1 … ln ℓ_d, ln σ_f, ln σ_n.
    theta: Vec<f64>,
    chol: Cholesky<f64, Dyn>,
    alpha: DVector<f64>,
    /// The maximized log marginal likelihood (standardized output).
    pub log_likelihood: f64,
}

/// Why a fit is impossible.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GpError {
    /// Wrong shapes or ranges.
    #[error("Gaussian process: {0}")]
    Input(String),
}

fn code(v: f64, lo: f64, hi: f64) -> f64 {
    2.0 * (v - lo) / (hi - lo) - 1.0
}

/// The kernel value without σ_f² and its derivative factors: returns (k/σ_f², and per input
/// dimension ∂(k/σ_f²)/∂ln ℓ_i) for coded points a, b and length scales ℓ.
fn kernel_parts(kernel: Kernel, a: &[f64], b: &[f64], ell: &[f64], grad: Option<&mut [f64]>) -> f64 {
    let mut r2 = 0.0;
    for i in 0..a.len() {
        let d = (a[i] - b[i]) / ell[i];
        r2 += d * d;
    }
    match kernel {
        Kernel::SquaredExponential => {
            let k = (-0.5 * r2).exp();
            if let Some(g) = grad {
                for i in 0..a.len() {
                    let d = (a[i] - b[i]) / ell[i];
                    g[i] = k * d * d;
                }
            }
            k
        }
        Kernel::Matern52 => {
            let r = r2.sqrt();
            let s5 = 5f64.sqrt();
            let e = (-s5 * r).exp();
            let k = (1.0 + s5 * r + 5.0 * r2 / 3.0) * e;
            if let Some(g) = grad {
                // ∂k/∂r = −(5/3) r (1 + √5 r) e,  ∂r/∂ln ℓ_i = −d_i²/r.
                for i in 0..a.len() {
                    let d = (a[i] - b[i]) / ell[i];
                    g[i] = 5.0 / 3.0 * (1.0 + s5 * r) * e * d * d;
                }
            }
            k
        }
    }
}

/// The log marginal likelihood and its gradient in θ for coded inputs `x` and standardized `y`;
/// None when K_y is not positive definite.
pub fn log_marginal_likelihood(kernel: Kernel, x: &[Vec<f64>], y: &[f64], theta: &[f64]) -> Option<(f64, Vec<f64>)> {
    let n = x.len();
    let d = x.first().map_or(0, Vec::len);
    let ell: Vec<f64> = theta[..d].iter().map(|t| t.exp()).collect();
    let sf2 = (2.0 * theta[d]).exp();
    let sn2 = (2.0 * theta[d + 1]).exp();
    let mut k = DMatrix::zeros(n, n);
    // dk[i] holds ∂K/∂ln ℓ_i.
    let mut dk = vec![DMatrix::zeros(n, n); d];
    let mut g = vec![0.0; d];
    for a in 0..n {
        for b in 0..=a {
            let v = sf2 * kernel_parts(kernel, &x[a], &x[b], &ell, Some(&mut g));
            k[(a, b)] = v;
            k[(b, a)] = v;
            for i in 0..d {
                dk[i][(a, b)] = sf2 * g[i];
                dk[i][(b, a)] = sf2 * g[i];
            }
        }
    }
    let kf = k.clone();
    for a in 0..n {
        k[(a, a)] += sn2;
    }
    let chol = Cholesky::new(k)?;
    let yv = DVector::from_column_slice(y);
    let alpha = chol.solve(&yv);
    let log_det_half: f64 = (0..n).map(|i| chol.l_dirty()[(i, i)].ln()).sum();
    let l = -0.5 * yv.dot(&alpha) - log_det_half - 0.5 * n as f64 * std::f64::consts::TAU.ln();
    let kinv = chol.inverse();
    let w = &alpha * alpha.transpose() - kinv;
    // ½ tr(W ∂K) = ½ Σ_ab W_ab ∂K_ab (both symmetric).
    let half_trace = |m: &DMatrix<f64>| 0.5 * w.component_mul(m).sum();
    let mut grad: Vec<f64> = dk.iter().map(half_trace).collect();
    grad.push(half_trace(&(kf * 2.0)));
    grad.push(sn2 * w.trace());
    Some((l, grad))
}

impl GaussianProcess {
    /// Fits a process to points `x` (natural units, one row each) with values `y`, each input
    /// coded by its `ranges` [low, high].
    pub fn fit(kernel: Kernel, x: &[Vec<f64>], y: &[f64], ranges: &[[f64; 2]]) -> Result<Self, GpError> {
        let n = x.len();
        let d = ranges.len();
        if n < 2 || y.len() != n {
            return Err(GpError::Input(format!("{n} points and {} values: need at least 2 of each, as many", y.len())));
        }
        if x.iter().any(|r| r.len() != d) {
            return Err(GpError::Input(format!("every point needs {d} coordinates")));
        }
        if ranges.iter().any(|r| !(r[0].is_finite() && r[1].is_finite() && r[1] > r[0])) {
            return Err(GpError::Input("every range must be finite and increasing".into()));
        }
        if x.iter().flatten().chain(y).any(|v| !v.is_finite()) {
            return Err(GpError::Input("a point or value is not finite".into()));
        }
        let lo: Vec<f64> = ranges.iter().map(|r| r[0]).collect();
        let hi: Vec<f64> = ranges.iter().map(|r| r[1]).collect();
        let xc: Vec<Vec<f64>> = x.iter().map(|r| (0..d).map(|i| code(r[i], lo[i], hi[i])).collect()).collect();
        let mean = y.iter().sum::<f64>() / n as f64;
        let var = y.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n as f64;
        let scale = if var > 0.0 { var.sqrt() } else { 1.0 };
        let ys: Vec<f64> = y.iter().map(|v| (v - mean) / scale).collect();
        let bounds = bounds(d);
        let mut best: Option<(f64, Vec<f64>)> = None;
        for start in [0.3f64, 1.0, 3.0] {
            let mut theta: Vec<f64> = vec![start.ln(); d];
            theta.push(0.0);
            theta.push(1e-3f64.ln());
            if let Some((l, t)) = maximize(kernel, &xc, &ys, theta, &bounds) {
                if best.as_ref().is_none_or(|(b, _)| l > *b) {
                    best = Some((l, t));
                }
            }
        }
        let (log_likelihood, theta) =
            best.ok_or_else(|| GpError::Input("the covariance matrix is singular at every start point".into()))?;
        Self::with_theta(kernel, xc, &ys, lo, hi, mean, scale, theta, log_likelihood)
    }

    /// Fits with fixed hyperparameters θ = (ln ℓ…, ln σ_f, ln σ_n) (coded inputs, standardized
    /// output), without the optimizer.
    pub fn with_hyperparameters(
        kernel: Kernel,
        x: &[Vec<f64>],
        y: &[f64],
        ranges: &[[f64; 2]],
        theta: Vec<f64>,
    ) -> Result<Self, GpError> {
        let d = ranges.len();
        if theta.len() != d + 2 {
            return Err(GpError::Input(format!("θ needs {} entries", d + 2)));
        }
        let lo: Vec<f64> = ranges.iter().map(|r| r[0]).collect();
        let hi: Vec<f64> = ranges.iter().map(|r| r[1]).collect();
        let xc: Vec<Vec<f64>> = x.iter().map(|r| (0..d).map(|i| code(r[i], lo[i], hi[i])).collect()).collect();
        let n = y.len();
        let mean = y.iter().sum::<f64>() / n as f64;
        let var = y.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n as f64;
        let scale = if var > 0.0 { var.sqrt() } else { 1.0 };
        let ys: Vec<f64> = y.iter().map(|v| (v - mean) / scale).collect();
        let l = log_marginal_likelihood(kernel, &xc, &ys, &theta)
            .ok_or_else(|| GpError::Input("the covariance matrix is not positive definite".into()))?
            .0;
        Self::with_theta(kernel, xc, &ys, lo, hi, mean, scale, theta, l)
    }

    #[allow(clippy::too_many_arguments)]
    fn with_theta(
        kernel: Kernel,
        x: Vec<Vec<f64>>,
        ys: &[f64],
        lo: Vec<f64>,
        hi: Vec<f64>,
        mean: f64,
        scale: f64,
        theta: Vec<f64>,
        log_likelihood: f64,
    ) -> Result<Self, GpError> {
        let n = x.len();
        let d = lo.len();
        let ell: Vec<f64> = theta[..d].iter().map(|t| t.exp()).collect();
        let (sf2, sn2) = ((2.0 * theta[d]).exp(), (2.0 * theta[d + 1]).exp());
        let k = DMatrix::from_fn(n, n, |a, b| {
            sf2 * kernel_parts(kernel, &x[a], &x[b], &ell, None) + if a == b { sn2 } else { 0.0 }
        });
        let chol =
            Cholesky::new(k).ok_or_else(|| GpError::Input("the covariance matrix is not positive definite".into()))?;
        let alpha = chol.solve(&DVector::from_column_slice(ys));
        Ok(Self { kernel, x, lo, hi, mean, scale, theta, chol, alpha, log_likelihood })
    }

    /// The fitted length scales (coded units: the range of an input is 2), σ_f and σ_n
    /// (standardized output).
    pub fn hyperparameters(&self) -> (Vec<f64>, f64, f64) {
        let d = self.lo.len();
        let e: Vec<f64> = self.theta.iter().map(|t| t.exp()).collect();
        (e[..d].to_vec(), e[d], e[d + 1])
    }

    fn coded(&self, p: &[f64]) -> Vec<f64> {
        (0..self.lo.len()).map(|i| code(p[i], self.lo[i], self.hi[i])).collect()
    }

    fn k_vec(&self, c: &[f64]) -> DVector<f64> {
        let d = self.lo.len();
        let ell: Vec<f64> = self.theta[..d].iter().map(|t| t.exp()).collect();
        let sf2 = (2.0 * self.theta[d]).exp();
        DVector::from_iterator(self.x.len(), self.x.iter().map(|xi| sf2 * kernel_parts(self.kernel, c, xi, &ell, None)))
    }

    fn k_pair(&self, a: &[f64], b: &[f64]) -> f64 {
        let d = self.lo.len();
        let ell: Vec<f64> = self.theta[..d].iter().map(|t| t.exp()).collect();
        (2.0 * self.theta[d]).exp() * kernel_parts(self.kernel, a, b, &ell, None)
    }

    /// Posterior mean and variance of the latent function at `p` (natural units; y's unit and
    /// its square).
    pub fn predict(&self, p: &[f64]) -> (f64, f64) {
        let c = self.coded(p);
        let ks = self.k_vec(&c);
        let m = ks.dot(&self.alpha);
        let v = self.chol.l_dirty().solve_lower_triangular(&ks).unwrap_or_else(|| ks.clone() * f64::NAN);
        let var = (self.k_pair(&c, &c) - v.dot(&v)).max(0.0);
        (self.mean + self.scale * m, self.scale * self.scale * var)
    }

    /// Posterior mean and variance of f(a) − f(b) (natural units).
    pub fn predict_difference(&self, a: &[f64], b: &[f64]) -> (f64, f64) {
        let (ca, cb) = (self.coded(a), self.coded(b));
        let kd = self.k_vec(&ca) - self.k_vec(&cb);
        let m = kd.dot(&self.alpha);
        let v = self.chol.l_dirty().solve_lower_triangular(&kd).unwrap_or_else(|| kd.clone() * f64::NAN);
        let prior = self.k_pair(&ca, &ca) + self.k_pair(&cb, &cb) - 2.0 * self.k_pair(&ca, &cb);
        (self.scale * m, self.scale * self.scale * (prior - v.dot(&v)).max(0.0))
    }

    /// Leave-one-out residuals of the fitted process at its hyperparameters (R&W eq. 5.12:
    /// y_i − μ_{−i} = [K_y⁻¹ y]_i / [K_y⁻¹]_ii), in y's unit.
    pub fn loo_residuals(&self) -> Vec<f64> {
        let kinv = self.chol.inverse();
        (0..self.x.len()).map(|i| self.scale * self.alpha[i] / kinv[(i, i)]).collect()
    }
}

fn bounds(d: usize) -> Vec<[f64; 2]> {
    let ln = |b: [f64; 2]| [b[0].ln(), b[1].ln()];
    let mut v = vec![ln(LENGTH_BOUNDS); d];
    v.push(ln(SIGNAL_BOUNDS));
    v.push(ln(NOISE_BOUNDS));
    v
}

fn project(theta: &mut [f64], bounds: &[[f64; 2]]) {
    for (t, b) in theta.iter_mut().zip(bounds) {
        *t = t.clamp(b[0], b[1]);
    }
}

/// BFGS ascent of L(θ) with Armijo backtracking, projected on the bounds (a coordinate at a
/// bound whose gradient points outwards is held there). Returns the best (L, θ) reached.
fn maximize(
    kernel: Kernel,
    x: &[Vec<f64>],
    y: &[f64],
    mut theta: Vec<f64>,
    bounds: &[[f64; 2]],
) -> Option<(f64, Vec<f64>)> {
    let m = theta.len();
    project(&mut theta, bounds);
    let (mut l, mut g) = log_marginal_likelihood(kernel, x, y, &theta)?;
    let mut h = DMatrix::<f64>::identity(m, m);
    for _ in 0..200 {
        let free: Vec<bool> = (0..m)
            .map(|i| !((theta[i] <= bounds[i][0] && g[i] < 0.0) || (theta[i] >= bounds[i][1] && g[i] > 0.0)))
            .collect();
        let gf = DVector::from_iterator(m, (0..m).map(|i| if free[i] { g[i] } else { 0.0 }));
        if gf.norm() < 1e-6 {
            break;
        }
        let mut dir = &h * &gf;
        for i in 0..m {
            if !free[i] {
                dir[i] = 0.0;
            }
        }
        if dir.dot(&gf) <= 0.0 {
            h = DMatrix::identity(m, m);
            dir = gf.clone();
        }
        // Steps of at most 2 in ln θ.
        let longest = dir.amax();
        let mut step = if longest > 2.0 { 2.0 / longest } else { 1.0 };
        let mut accepted = None;
        for _ in 0..30 {
            let mut t: Vec<f64> = (0..m).map(|i| theta[i] + step * dir[i]).collect();
            project(&mut t, bounds);
            if let Some((lt, gt)) = log_marginal_likelihood(kernel, x, y, &t) {
                let rise: f64 = (0..m).map(|i| gf[i] * (t[i] - theta[i])).sum();
                if lt >= l + 1e-4 * rise && lt.is_finite() {
                    accepted = Some((lt, gt, t));
                    break;
                }
            }
            step *= 0.5;
        }
        let Some((lt, gt, t)) = accepted else { break };
        let s = DVector::from_iterator(m, (0..m).map(|i| t[i] - theta[i]));
        // Ascent on L = descent on −L: y = ∇(−L)_new − ∇(−L)_old.
        let yk = DVector::from_iterator(m, (0..m).map(|i| -(gt[i] - g[i])));
        let sy = s.dot(&yk);
        if sy > 1e-12 {
            let rho = 1.0 / sy;
            let i = DMatrix::<f64>::identity(m, m);
            let a = &i - rho * &s * yk.transpose();
            let b = &i - rho * &yk * s.transpose();
            h = &a * &h * &b + rho * &s * s.transpose();
        }
        let done = (lt - l).abs() < 1e-9 * (1.0 + l.abs());
        theta = t;
        l = lt;
        g = gt;
        if done {
            break;
        }
    }
    Some((l, theta))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn data() -> (Vec<Vec<f64>>, Vec<f64>) {
        let mut x = Vec::new();
        let mut y = Vec::new();
        for i in 0..5 {
            for j in 0..4 {
                let (a, b) = (i as f64 / 4.0, j as f64 / 3.0 * 10.0);
                x.push(vec![a, b]);
                y.push((3.0 * a).sin() + 0.05 * b * a);
            }
        }
        (x, y)
    }

    #[test]
    fn the_gradient_matches_finite_differences() {
        let (x, y) = data();
        for kernel in [Kernel::SquaredExponential, Kernel::Matern52] {
            let theta = vec![0.4f64.ln(), 1.3f64.ln(), 0.8f64.ln(), 0.05f64.ln()];
            let (_, g) = log_marginal_likelihood(kernel, &x, &y, &theta).unwrap();
            for j in 0..theta.len() {
                let h = 1e-5;
                let mut tp = theta.clone();
                tp[j] += h;
                let mut tm = theta.clone();
                tm[j] -= h;
                let fd = (log_marginal_likelihood(kernel, &x, &y, &tp).unwrap().0
                    - log_marginal_likelihood(kernel, &x, &y, &tm).unwrap().0)
                    / (2.0 * h);
                assert!((fd - g[j]).abs() <= 1e-6 * (1.0 + fd.abs()), "{kernel:?} θ{j}: analytic {} vs fd {fd}", g[j]);
            }
        }
    }

    #[test]
    fn the_likelihood_of_one_point_is_the_normal_density() {
        // One point: K_y = σ_f² + σ_n², L = −y²/(2 K_y) − ½ ln K_y − ½ ln 2π.
        let theta = vec![0.0, 0.7f64.ln(), 0.2f64.ln()];
        let (l, _) = log_marginal_likelihood(Kernel::Matern52, &[vec![0.3]], &[1.5], &theta).unwrap();
        let ky: f64 = 0.49 + 0.04;
        let want = -1.5 * 1.5 / (2.0 * ky) - 0.5 * ky.ln() - 0.5 * std::f64::consts::TAU.ln();
        assert!((l - want).abs() < 1e-12, "{l} vs {want}");
    }

    #[test]
    fn a_noise_free_fit_interpolates_with_zero_variance_at_the_data_and_the_prior_far_away() {
        let (x, y) = data();
        let ranges = [[0.0, 1.0], [0.0, 10.0]];
        for kernel in [Kernel::SquaredExponential, Kernel::Matern52] {
            let theta = vec![0.5f64.ln(), 1.0f64.ln(), 0.0, 1e-6f64.ln()];
            let gp = GaussianProcess::with_hyperparameters(kernel, &x, &y, &ranges, theta).unwrap();
            let sd = {
                let m = y.iter().sum::<f64>() / y.len() as f64;
                (y.iter().map(|v| (v - m).powi(2)).sum::<f64>() / y.len() as f64).sqrt()
            };
            for (p, &v) in x.iter().zip(&y) {
                let (m, var) = gp.predict(p);
                assert!((m - v).abs() < 1e-5 * sd, "{kernel:?} at {p:?}: {m} vs {v}");
                assert!(var < 1e-8 * sd * sd, "{kernel:?} variance {var} at a training point");
            }
            // Far away (100 ranges out) the posterior is the prior: mean ȳ, variance σ_f² s_y².
            let (m, var) = gp.predict(&[100.0, 1000.0]);
            let mean = y.iter().sum::<f64>() / y.len() as f64;
            assert!((m - mean).abs() < 1e-9, "{m} vs {mean}");
            assert!((var - sd * sd).abs() < 1e-9 * sd * sd, "{var} vs {}", sd * sd);
            // The difference of a point with itself is exactly nothing.
            let (dm, dv) = gp.predict_difference(&[0.4, 2.0], &[0.4, 2.0]);
            assert_eq!((dm, dv), (0.0, 0.0));
        }
    }

    #[test]
    fn the_fit_recovers_a_smooth_function_and_ignores_an_irrelevant_input() {
        // y depends on the first input only: the fitted length of the second grows long.
        let mut x = Vec::new();
        let mut y = Vec::new();
        for i in 0..7 {
            for j in 0..3 {
                let (a, b) = (i as f64 / 6.0, j as f64);
                x.push(vec![a, b]);
                y.push((2.0 * a).exp());
            }
        }
        let gp = GaussianProcess::fit(Kernel::SquaredExponential, &x, &y, &[[0.0, 1.0], [0.0, 2.0]]).unwrap();
        let (ell, _, _) = gp.hyperparameters();
        assert!(ell[1] > 5.0 * ell[0], "length scales {ell:?}");
        let (m, var) = gp.predict(&[0.55, 1.3]);
        let want = 1.1f64.exp();
        assert!((m - want).abs() < 1e-3 * want, "{m} vs {want}");
        assert!(var.sqrt() < 1e-2 * want);
        // Between the data, at an off-grid value of the irrelevant input too.
        for a in [0.05, 0.31, 0.77, 0.93] {
            let (m, var) = gp.predict(&[a, 0.5]);
            let want = (2.0 * a).exp();
            assert!((m - want).abs() <= 1e-3 * want, "at {a}: {m} ± {} vs {want}", var.sqrt());
            assert!(var > 0.0);
        }
        // Refitting gives the same bits.
        let again = GaussianProcess::fit(Kernel::SquaredExponential, &x, &y, &[[0.0, 1.0], [0.0, 2.0]]).unwrap();
        assert_eq!(again.predict(&[0.2, 0.4]).0.to_bits(), gp.predict(&[0.2, 0.4]).0.to_bits());
    }

    #[test]
    fn the_leave_one_out_shortcut_matches_refitting_without_the_point() {
        let (x, y) = data();
        let ranges = [[0.0, 1.0], [0.0, 10.0]];
        let theta = vec![0.6f64.ln(), 2.0f64.ln(), 0.0, 0.01f64.ln()];
        let gp = GaussianProcess::with_hyperparameters(Kernel::Matern52, &x, &y, &ranges, theta.clone()).unwrap();
        let loo = gp.loo_residuals();
        // Refit without point 7 with the same standardization (so the same θ means the same
        // prior): shift the remaining values by the full data's mean and scale.
        let k = 7;
        let (xs, ys): (Vec<_>, Vec<_>) =
            x.iter().zip(&y).enumerate().filter(|(i, _)| *i != k).map(|(_, (a, b))| (a.clone(), *b)).unzip();
        let n = y.len() as f64;
        let mean = y.iter().sum::<f64>() / n;
        let scale = (y.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n).sqrt();
        let xc: Vec<Vec<f64>> = xs.iter().map(|r| vec![code(r[0], 0.0, 1.0), code(r[1], 0.0, 10.0)]).collect();
        let yc: Vec<f64> = ys.iter().map(|v| (v - mean) / scale).collect();
        let part = GaussianProcess::with_theta(
            Kernel::Matern52,
            xc,
            &yc,
            vec![0.0, 0.0],
            vec![1.0, 10.0],
            mean,
            scale,
            theta,
            0.0,
        )
        .unwrap();
        let want = y[k] - part.predict(&x[k]).0;
        assert!((loo[k] - want).abs() < 1e-9 * scale, "{} vs {want}", loo[k]);
    }
}
