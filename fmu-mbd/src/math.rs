//! Rotation helpers on SO(3): the skew (cross-product) matrix, the exponential map from a
//! rotation vector [rad] to a unit quaternion, and its right tangent operator T(φ) with
//! exp(φ + δ) ≈ exp(φ) exp(T(φ) δ) (Brüls, Cardona & Arnold, Mech. Mach. Theory 48 (2012) 121–137).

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
    fn exp_is_a_rotation_by_the_vector() {
        let phi = Vector3::new(0.0, 0.0, 1.0);
        let q = exp_so3(&phi);
        let x = q * Vector3::x();
        assert!((x - Vector3::new(1f64.cos(), 1f64.sin(), 0.0)).norm() < 1e-15);
        assert!((wrap_angle(3.0 * std::f64::consts::PI) - std::f64::consts::PI).abs() < 1e-12);
    }
}
