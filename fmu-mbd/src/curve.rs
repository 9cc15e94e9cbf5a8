//! Tabulated functions y(x) of one variable: piecewise-linear interpolation, the natural cubic
//! spline (second derivative zero at both ends) and the periodic cubic spline (value, slope and
//! curvature continuous across the period), each with its first and second derivatives and its
//! exact integral; used by table drivers, force–deflection springs and non-circular gears.
//!
//! Spline on [x_k, x_k+1], h = x_k+1 − x_k, a = x_k+1 − x, b = x − x_k, with the second
//! derivatives M_k from the tridiagonal (natural) or cyclic (periodic) system
//! h_k−1 M_k−1 + 2 (h_k−1 + h_k) M_k + h_k M_k+1 = 6 ((y_k+1 − y_k)/h_k − (y_k − y_k−1)/h_k−1):
//!
//! ```text
//!   S(x) = M_k a³/(6h) + M_k+1 b³/(6h) + (y_k/h − M_k h/6) a + (y_k+1/h − M_k+1 h/6) b
//! ```
//!
//! Outside [x_0, x_n] (non-periodic tables) the curve is extended by the rule of
//! [`Extrapolation`]: `Hold` keeps the end value (slope 0), `Linear` continues along the end
//! tangent (the slope of the last segment, or the spline's end derivative), so the value and
//! the slope stay continuous. A periodic curve repeats: y(x + P) = y(x), P = x_n − x_0.

use nalgebra::{DMatrix, DVector};

/// How a table is interpolated between its points.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interpolation {
    /// Straight segments (slope jumps at the points).
    Linear,
    /// Natural cubic spline (C² through the points).
    Cubic,
}

/// How a non-periodic table is extended beyond its first and last points.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Extrapolation {
    /// Keep the end value: y = y_0 before x_0, y = y_n after x_n.
    Hold,
    /// Continue along the tangent at the end point.
    Linear,
}

/// A tabulated function.
#[derive(Clone, Debug, PartialEq)]
pub struct Curve {
    x: Vec<f64>,
    y: Vec<f64>,
    /// Second derivatives at the points (all zero for linear interpolation).
    m: Vec<f64>,
    /// ∫ from x_0 to x_k.
    cum: Vec<f64>,
    interp: Interpolation,
    extrap: Extrapolation,
    periodic: bool,
}

fn check_points(x: &[f64], y: &[f64], min: usize) -> Result<(), String> {
    if x.len() != y.len() {
        return Err(format!("{} abscissas but {} values", x.len(), y.len()));
    }
    if x.len() < min {
        return Err(format!("needs at least {min} points, has {}", x.len()));
    }
    if let Some(v) = x.iter().chain(y).find(|v| !v.is_finite()) {
        return Err(format!("has a non-finite entry {v}"));
    }
    if let Some(k) = (1..x.len()).find(|&k| x[k] <= x[k - 1]) {
        return Err(format!("abscissas must increase strictly (point {} at {} follows {})", k + 1, x[k], x[k - 1]));
    }
    Ok(())
}

impl Curve {
    /// A non-periodic table through the points (x_k, y_k), x strictly increasing (at least two
    /// points; a cubic spline through two points is their straight line).
    pub fn new(x: Vec<f64>, y: Vec<f64>, interp: Interpolation, extrap: Extrapolation) -> Result<Self, String> {
        check_points(&x, &y, 2)?;
        let n = x.len() - 1;
        let mut m = vec![0.0; n + 1];
        if interp == Interpolation::Cubic && n >= 2 {
            // Thomas algorithm on the interior unknowns M_1 … M_n−1.
            let h: Vec<f64> = (0..n).map(|k| x[k + 1] - x[k]).collect();
            let mut diag = vec![0.0; n + 1];
            let mut rhs = vec![0.0; n + 1];
            for k in 1..n {
                diag[k] = 2.0 * (h[k - 1] + h[k]);
                rhs[k] = 6.0 * ((y[k + 1] - y[k]) / h[k] - (y[k] - y[k - 1]) / h[k - 1]);
            }
            for k in 2..n {
                let w = h[k - 1] / diag[k - 1];
                diag[k] -= w * h[k - 1];
                rhs[k] -= w * rhs[k - 1];
            }
            for k in (1..n).rev() {
                let next = if k + 1 < n { h[k] * m[k + 1] } else { 0.0 };
                m[k] = (rhs[k] - next) / diag[k];
            }
        }
        Ok(Self::finish(x, y, m, interp, extrap, false))
    }

    /// A periodic cubic spline through (x_k, y_k), k = 0 … n, with y_n = y_0 (at least four
    /// points); the period is x_n − x_0.
    pub fn periodic(x: Vec<f64>, y: Vec<f64>) -> Result<Self, String> {
        check_points(&x, &y, 4)?;
        let n = x.len() - 1;
        let scale = y.iter().fold(1e-300f64, |a, v| a.max(v.abs()));
        if (y[n] - y[0]).abs() > 1e-12 * scale.max(1.0) {
            return Err(format!("a periodic table must end at its first value ({} ≠ {})", y[n], y[0]));
        }
        let h: Vec<f64> = (0..n).map(|k| x[k + 1] - x[k]).collect();
        // Cyclic system for M_0 … M_n−1 (M_n = M_0); small, solved densely.
        let mut a = DMatrix::zeros(n, n);
        let mut b = DVector::zeros(n);
        for k in 0..n {
            let km = (k + n - 1) % n;
            let (hm, hk) = (h[km], h[k]);
            let ym = if k == 0 { y[n - 1] } else { y[k - 1] };
            a[(k, km)] += hm;
            a[(k, k)] += 2.0 * (hm + hk);
            a[(k, (k + 1) % n)] += hk;
            b[k] = 6.0 * ((y[k + 1] - y[k]) / hk - (y[k] - ym) / hm);
        }
        let sol = a.lu().solve(&b).ok_or_else(|| "periodic spline system is singular".to_string())?;
        let mut m: Vec<f64> = sol.iter().copied().collect();
        m.push(m[0]);
        let mut y = y;
        y[n] = y[0];
        Ok(Self::finish(x, y, m, Interpolation::Cubic, Extrapolation::Hold, true))
    }

    fn finish(
        x: Vec<f64>,
        y: Vec<f64>,
        m: Vec<f64>,
        interp: Interpolation,
        extrap: Extrapolation,
        periodic: bool,
    ) -> Self {
        let mut cum = vec![0.0; x.len()];
        for k in 1..x.len() {
            let h = x[k] - x[k - 1];
            cum[k] = cum[k - 1] + 0.5 * h * (y[k - 1] + y[k]) - h * h * h * (m[k - 1] + m[k]) / 24.0;
        }
        Self { x, y, m, cum, interp, extrap, periodic }
    }

    /// First abscissa.
    pub fn x_first(&self) -> f64 {
        self.x[0]
    }

    /// Last abscissa.
    pub fn x_last(&self) -> f64 {
        self.x[self.x.len() - 1]
    }

    /// The tabulated points.
    pub fn points(&self) -> impl Iterator<Item = (f64, f64)> + '_ {
        self.x.iter().copied().zip(self.y.iter().copied())
    }

    /// Segment index k with x_k ≤ x < x_k+1 (x inside the table).
    fn segment(&self, x: f64) -> usize {
        let n = self.x.len() - 1;
        self.x.partition_point(|&v| v <= x).clamp(1, n) - 1
    }

    /// Value, first and second derivative inside segment k.
    fn eval_in(&self, k: usize, x: f64) -> (f64, f64, f64) {
        let (x0, x1, y0, y1) = (self.x[k], self.x[k + 1], self.y[k], self.y[k + 1]);
        let h = x1 - x0;
        let (a, b) = (x1 - x, x - x0);
        let (m0, m1) = (self.m[k], self.m[k + 1]);
        let c0 = y0 / h - m0 * h / 6.0;
        let c1 = y1 / h - m1 * h / 6.0;
        let f = m0 * a * a * a / (6.0 * h) + m1 * b * b * b / (6.0 * h) + c0 * a + c1 * b;
        let d = -m0 * a * a / (2.0 * h) + m1 * b * b / (2.0 * h) - c0 + c1;
        let dd = (m0 * a + m1 * b) / h;
        (f, d, dd)
    }

    /// ∫ from x_k to x inside segment k.
    fn integral_in(&self, k: usize, x: f64) -> f64 {
        let (x0, x1, y0, y1) = (self.x[k], self.x[k + 1], self.y[k], self.y[k + 1]);
        let h = x1 - x0;
        let (a, b) = (x1 - x, x - x0);
        let (m0, m1) = (self.m[k], self.m[k + 1]);
        let c0 = y0 / h - m0 * h / 6.0;
        let c1 = y1 / h - m1 * h / 6.0;
        m0 * (h.powi(4) - a.powi(4)) / (24.0 * h)
            + m1 * b.powi(4) / (24.0 * h)
            + c0 * (h * h - a * a) / 2.0
            + c1 * b * b / 2.0
    }

    /// Value y(x), slope y'(x) and curvature y''(x).
    pub fn eval(&self, x: f64) -> (f64, f64, f64) {
        let n = self.x.len() - 1;
        let (lo, hi) = (self.x[0], self.x[n]);
        if self.periodic {
            let p = hi - lo;
            let xw = lo + (x - lo).rem_euclid(p);
            let xw = if xw >= hi { lo } else { xw };
            return self.eval_in(self.segment(xw), xw);
        }
        if x < lo || x > hi {
            let (k, xe, ye) = if x < lo { (0, lo, self.y[0]) } else { (n - 1, hi, self.y[n]) };
            return match self.extrap {
                Extrapolation::Hold => (ye, 0.0, 0.0),
                Extrapolation::Linear => {
                    let s = self.eval_in(k, xe).1;
                    (ye + s * (x - xe), s, 0.0)
                }
            };
        }
        self.eval_in(self.segment(x), x)
    }

    /// ∫ y from x_0 to x (negative for x < x_0), extrapolation and periods included.
    pub fn integral(&self, x: f64) -> f64 {
        let n = self.x.len() - 1;
        let (lo, hi) = (self.x[0], self.x[n]);
        if self.periodic {
            let p = hi - lo;
            let turns = ((x - lo) / p).floor();
            let xw = x - turns * p;
            let k = self.segment(xw.min(hi));
            return turns * self.cum[n] + self.cum[k] + self.integral_in(k, xw.min(hi));
        }
        if x < lo {
            let (ye, s) = match self.extrap {
                Extrapolation::Hold => (self.y[0], 0.0),
                Extrapolation::Linear => (self.y[0], self.eval_in(0, lo).1),
            };
            let d = x - lo;
            return ye * d + 0.5 * s * d * d;
        }
        if x > hi {
            let (ye, s) = match self.extrap {
                Extrapolation::Hold => (self.y[n], 0.0),
                Extrapolation::Linear => (self.y[n], self.eval_in(n - 1, hi).1),
            };
            let d = x - hi;
            return self.cum[n] + ye * d + 0.5 * s * d * d;
        }
        let k = self.segment(x);
        self.cum[k] + self.integral_in(k, x)
    }

    /// The interpolation.
    pub fn interpolation(&self) -> Interpolation {
        self.interp
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fd_checks(c: &Curve, xs: &[f64]) {
        for &x in xs {
            let e = 1e-6;
            let (f, d, dd) = c.eval(x);
            let (fp, dp, _) = c.eval(x + e);
            let (fm, dm, _) = c.eval(x - e);
            assert!(((fp - fm) / (2.0 * e) - d).abs() < 1e-6 * (1.0 + d.abs()), "slope at {x}");
            assert!(((dp - dm) / (2.0 * e) - dd).abs() < 1e-4 * (1.0 + dd.abs()), "curvature at {x}");
            let ip = c.integral(x + e) - c.integral(x - e);
            assert!((ip / (2.0 * e) - f).abs() < 1e-6 * (1.0 + f.abs()), "integral at {x}");
        }
    }

    #[test]
    fn linear_table_interpolates_and_extrapolates() {
        let c =
            Curve::new(vec![0.0, 1.0, 3.0], vec![0.0, 2.0, 3.0], Interpolation::Linear, Extrapolation::Hold).unwrap();
        assert_eq!(c.eval(0.5).0, 1.0);
        assert_eq!(c.eval(2.0), (2.5, 0.5, 0.0));
        assert_eq!(c.eval(5.0), (3.0, 0.0, 0.0));
        assert_eq!(c.eval(-1.0).0, 0.0);
        assert!((c.integral(3.0) - (1.0 + 5.0)).abs() < 1e-14);
        assert!((c.integral(4.0) - 9.0).abs() < 1e-14);
        let l =
            Curve::new(vec![0.0, 1.0, 3.0], vec![0.0, 2.0, 3.0], Interpolation::Linear, Extrapolation::Linear).unwrap();
        assert_eq!(l.eval(5.0), (4.0, 0.5, 0.0));
        assert_eq!(l.eval(-1.0), (-2.0, 2.0, 0.0));
        fd_checks(&l, &[0.3, 1.7, 4.0, -0.5]);
        assert!(Curve::new(vec![0.0, 0.0], vec![1.0, 2.0], Interpolation::Linear, Extrapolation::Hold).is_err());
    }

    #[test]
    fn natural_spline_reproduces_a_cubic_interior_and_is_c2() {
        let x: Vec<f64> = (0..=10).map(|k| k as f64 * 0.1).collect();
        let y: Vec<f64> = x.iter().map(|v| (3.0 * v).sin()).collect();
        let c = Curve::new(x, y, Interpolation::Cubic, Extrapolation::Linear).unwrap();
        for k in 0..=100 {
            let v = k as f64 * 0.01;
            assert!((c.eval(v).0 - (3.0 * v).sin()).abs() < 2e-3, "{v}");
        }
        assert!(c.eval(0.0).2.abs() < 1e-12 && c.eval(1.0).2.abs() < 1e-12);
        fd_checks(&c, &[0.05, 0.33, 0.71, 0.99, 1.3, -0.2]);
        assert!((c.integral(1.0) - (1.0 - 3f64.cos()) / 3.0).abs() < 1e-4);
    }

    #[test]
    fn periodic_spline_is_smooth_across_the_period() {
        let n = 12;
        let tau = std::f64::consts::TAU;
        let x: Vec<f64> = (0..=n).map(|k| k as f64 * tau / n as f64).collect();
        let y: Vec<f64> = x.iter().map(|v| 0.2 * v.sin() + 0.05 * (2.0 * v).cos()).collect();
        let c = Curve::periodic(x, y).unwrap();
        let (f0, d0, dd0) = c.eval(1e-12);
        let (f1, d1, dd1) = c.eval(tau - 1e-12);
        assert!((f0 - f1).abs() < 1e-9 && (d0 - d1).abs() < 1e-9 && (dd0 - dd1).abs() < 1e-7);
        assert!((c.eval(0.7).0 - c.eval(0.7 + 3.0 * tau).0).abs() < 1e-12);
        assert!((c.eval(0.7).0 - (0.2 * 0.7f64.sin() + 0.05 * 1.4f64.cos())).abs() < 2e-3);
        fd_checks(&c, &[0.1, 2.0, 6.2, 7.0, -1.0]);
        // The integral over a period of a zero-mean function vanishes.
        assert!(c.integral(tau).abs() < 1e-3 && (c.integral(2.0 * tau) - 2.0 * c.integral(tau)).abs() < 1e-12);
    }
}
