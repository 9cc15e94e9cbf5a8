//! Rotation helpers on SO(3): the skew (cross-product) matrix, the exponential map from a
//! rotation vector [rad] to a unit quaternion, its right tangent operator T(φ) with
//! exp(φ + δ) ≈ exp(φ) exp(T(φ) δ) (Brüls, Cardona & Arnold, Mech. Mach. Theory 48 (2012)
//! 121–137), and the logarithm of a rotation matrix, θ = atan2(|w|, (tr R − 1)/2) with
//! w = vee(R − Rᵀ)/2 = sin θ · axis, accurate to rounding at small angles (an arccos of the
//! trace would lose half the digits there).

use nalgebra::{Matrix3, Quaternion, UnitQuaternion, Vector3};

/// The matrix ṽ with ṽ w = v × w.
pub(crate) fn skew(v: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -v.z, v.y, v.z, 0.0, -v.x, -v.y, v.x, 0.0)
}

/// exp: rotation vector φ [rad] (axis times angle) → unit quaternion.
pub(crate) fn exp_so3(phi: &Vector3<f64>) -> UnitQuaternion<f64> {
    let th2 = phi.norm_squared();
    let (s, c) = if th2 < 1e-12 {
        (0.5 - th2 / 48.0, 1.0 - th2 / 8.0)
    } else {
        let th = th2.sqrt();
        ((0.5 * th).sin() / th, (0.5 * th).cos())
    };
    UnitQuaternion::new_normalize(Quaternion::new(c, s * phi.x, s * phi.y, s * phi.z))
}

/// Right tangent operator T(φ) = I − (1 − cos θ)/θ² φ̃ + (θ − sin θ)/θ³ φ̃², θ = |φ|.
pub(crate) fn tangent_so3(phi: &Vector3<f64>) -> Matrix3<f64> {
    let th2 = phi.norm_squared();
    let (a, b) = if th2 < 1e-8 {
        (0.5 - th2 / 24.0, 1.0 / 6.0 - th2 / 120.0)
    } else {
        let th = th2.sqrt();
        ((1.0 - th.cos()) / th2, (th - th.sin()) / (th2 * th))
    };
    let k = skew(phi);
    Matrix3::identity() - k * a + k * k * b
}

/// log: rotation matrix → rotation vector [rad] (axis times angle, angle in [0, π]).
pub(crate) fn log_so3(r: &Matrix3<f64>) -> Vector3<f64> {
    let w = 0.5 * Vector3::new(r[(2, 1)] - r[(1, 2)], r[(0, 2)] - r[(2, 0)], r[(1, 0)] - r[(0, 1)]);
    let s = w.norm();
    let c = 0.5 * (r.trace() - 1.0);
    let th = s.atan2(c);
    if c > -0.7 {
        // θ / sin θ, with its series where sin θ ≈ θ is tiny.
        let f = if s < 1e-6 { 1.0 + th * th / 6.0 } else { th / s };
        return w * f;
    }
    // Near π: the axis from the symmetric part, (R + Rᵀ)/2 = cos θ I + (1 − cos θ) a aᵀ; its sign from w.
    let b = (r + r.transpose()) * 0.5 - Matrix3::identity() * c;
    let k = (0..3).max_by(|&i, &j| b[(i, i)].total_cmp(&b[(j, j)])).unwrap_or(0);
    let mut a = b.column(k).into_owned() / (b[(k, k)] * (1.0 - c)).max(f64::MIN_POSITIVE).sqrt();
    a /= a.norm().max(f64::MIN_POSITIVE);
    if a.dot(&w) < 0.0 {
        a = -a;
    }
    a * th
}

/// Wraps an angle into (−π, π] [rad].
pub(crate) fn wrap_angle(a: f64) -> f64 {
    let two_pi = std::f64::consts::TAU;
    let mut w = a.rem_euclid(two_pi);
    if w > std::f64::consts::PI {
        w -= two_pi;
    }
    w
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tangent_operator_matches_finite_differences() {
        let phi = Vector3::new(0.3, -0.7, 0.5);
        let t = tangent_so3(&phi);
        let q0 = exp_so3(&phi);
        for k in 0..3 {
            let mut d = Vector3::zeros();
            d[k] = 1e-7;
            let q1 = exp_so3(&(phi + d));
            let rel = q0.inverse() * q1;
            let fd = rel.scaled_axis() / 1e-7;
            let an = t.column(k);
            assert!((fd - an).norm() < 1e-6, "column {k}: {fd} vs {an}");
        }
    }

    #[test]
    fn log_inverts_exp_at_small_moderate_and_large_angles() {
        for phi in [
            Vector3::new(1e-9, -2e-9, 3e-10),
            Vector3::new(1e-5, 3e-6, -2e-5),
            Vector3::new(0.3, -0.7, 0.5),
            Vector3::new(2.0, 1.0, -1.5),
            Vector3::new(0.0, 3.1, 0.02),
        ] {
            let r = exp_so3(&phi).to_rotation_matrix().into_inner();
            let back = log_so3(&r);
            assert!((back - phi).norm() < 1e-14 * phi.norm().max(1e-300) + 1e-15, "{phi} -> {back}");
        }
        let r = exp_so3(&Vector3::new(0.0, 0.0, std::f64::consts::PI - 1e-9)).to_rotation_matrix().into_inner();
        assert!((log_so3(&r).z - (std::f64::consts::PI - 1e-9)).abs() < 1e-7);
    }

    #[test]
    fn exp_is_a_rotation_by_the_vector() {
        let phi = Vector3::new(0.0, 0.0, 1.0);
        let q = exp_so3(&phi);
        let x = q * Vector3::x();
        assert!((x - Vector3::new(1f64.cos(), 1f64.sin(), 0.0)).norm() < 1e-15);
        assert!((wrap_angle(3.0 * std::f64::consts::PI) - std::f64::consts::PI).abs() < 1e-12);
    }
}
