//! Dense linear solves: LU with partial pivoting, falling back to the SVD least-squares
//! (pseudo-inverse) solution when the matrix is singular, so that a rank-deficient system (a
//! redundant or singular constraint set) gives the minimum-norm answer instead of a crash.

use nalgebra::{DMatrix, DVector};

use crate::error::MbdError;

/// Solves `a x = b`; `what` and `time` [s] name the system in the error.
pub(crate) fn solve(a: DMatrix<f64>, b: &DVector<f64>, what: &str, time: f64) -> Result<DVector<f64>, MbdError> {
    if let Some(x) = a.clone().lu().solve(b) {
        if x.iter().all(|v| v.is_finite()) {
            return Ok(x);
        }
    }
    lstsq(a, b).ok_or_else(|| MbdError::Singular { what: what.to_owned(), time })
}

/// Minimum-norm least-squares solution by SVD, singular values below 1e-12·σ_max dropped.
pub(crate) fn lstsq(a: DMatrix<f64>, b: &DVector<f64>) -> Option<DVector<f64>> {
    if a.iter().any(|v| !v.is_finite()) {
        return None;
    }
    let svd = a.svd(true, true);
    let smax = svd.singular_values.max();
    let x = svd.solve(b, 1e-12 * smax.max(f64::MIN_POSITIVE)).ok()?;
    x.iter().all(|v| v.is_finite()).then_some(x)
}

/// Dense LU factorization with partial pivoting (Doolittle, row-major), for the small Newton
/// matrices of the integrator; faster than the generic one for n of a few tens.
#[derive(Clone, Debug)]
pub(crate) struct DenseLu {
    n: usize,
    lu: Vec<f64>,
    perm: Vec<usize>,
}

impl DenseLu {
    /// Factors `a`; `None` when a pivot is zero or not finite (singular matrix).
    pub fn new(a: &DMatrix<f64>) -> Option<Self> {
        let n = a.nrows();
        let mut lu = vec![0.0; n * n];
        for r in 0..n {
            for c in 0..n {
                lu[r * n + c] = a[(r, c)];
            }
        }
        let mut perm: Vec<usize> = (0..n).collect();
        let scale = lu.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        for k in 0..n {
            let p = (k..n).max_by(|&x, &y| lu[x * n + k].abs().total_cmp(&lu[y * n + k].abs())).unwrap_or(k);
            let piv = lu[p * n + k];
            if !piv.is_finite() || piv.abs() <= 1e-14 * scale {
                return None;
            }
            if p != k {
                for c in 0..n {
                    lu.swap(p * n + c, k * n + c);
                }
                perm.swap(p, k);
            }
            for r in k + 1..n {
                let f = lu[r * n + k] / piv;
                lu[r * n + k] = f;
                if f != 0.0 {
                    for c in k + 1..n {
                        lu[r * n + c] -= f * lu[k * n + c];
                    }
                }
            }
        }
        Some(Self { n, lu, perm })
    }

    /// Solves A x = b.
    pub fn solve(&self, b: &DVector<f64>) -> DVector<f64> {
        let n = self.n;
        let mut x: Vec<f64> = self.perm.iter().map(|&p| b[p]).collect();
        for r in 0..n {
            let mut s = x[r];
            for c in 0..r {
                s -= self.lu[r * n + c] * x[c];
            }
            x[r] = s;
        }
        for r in (0..n).rev() {
            let mut s = x[r];
            for c in r + 1..n {
                s -= self.lu[r * n + c] * x[c];
            }
            x[r] = s / self.lu[r * n + r];
        }
        DVector::from_vec(x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lu_solves_and_detects_singularity() {
        let a = DMatrix::from_row_slice(3, 3, &[0.0, 2.0, 1.0, 1.0, 1.0, 0.0, 3.0, 0.0, 1.0]);
        let b = DVector::from_vec(vec![1.0, 2.0, 3.0]);
        let x = DenseLu::new(&a).unwrap().solve(&b);
        assert!((&a * &x - &b).amax() < 1e-14);
        let s = DMatrix::from_row_slice(2, 2, &[1.0, 2.0, 2.0, 4.0]);
        assert!(DenseLu::new(&s).is_none());
        let y = lstsq(s, &DVector::from_vec(vec![1.0, 2.0])).unwrap();
        assert!((y[0] + 2.0 * y[1] - 1.0).abs() < 1e-12);
    }
}
