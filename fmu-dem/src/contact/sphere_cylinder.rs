//! `contact_sphere_cylinder`: sphere against a finite solid cylinder (radius R, half length L,
//! axis = local y) with flat end caps. In local coordinates the centre has axial coordinate y and
//! radial vector ρ; the closest point of the solid is (ρ̂·min(|ρ|, R), clamp(y, −L, L)), which
//! covers the curved face, the caps and the rims. A centre inside is pushed out through the
//! nearer of the curved face (depth R − |ρ|) and the nearer cap (depth L − |y|).

use nalgebra::Matrix3;

use super::ContactGeometry;
use crate::Vec3;

/// Contact of a sphere (centre `c` [m], radius `r` [m]) with the cylinder of centre `center` [m],
/// rotation `rot` (local → world; the axis is local y), `radius` [m] and `half_length` [m];
/// `None` without overlap.
#[inline]
#[must_use]
pub fn contact_sphere_cylinder(
    c: &Vec3,
    r: f64,
    center: &Vec3,
    rot: &Matrix3<f64>,
    radius: f64,
    half_length: f64,
) -> Option<ContactGeometry> {
    let cl = rot.tr_mul(&(c - center));
    let rho2 = cl.x * cl.x + cl.z * cl.z;
    let rho = rho2.sqrt();
    let yc = cl.y.clamp(-half_length, half_length);
    let outside_radial = rho > radius;
    let outside_axial = cl.y.abs() > half_length;
    if outside_radial || outside_axial {
        // Closest point on the surface: curved face, cap or rim.
        let scale = if outside_radial { radius / rho } else { 1.0 };
        let q = Vec3::new(cl.x * scale, yc, cl.z * scale);
        let d = q - cl;
        let d2 = d.norm_squared();
        if d2 >= r * r || d2 == 0.0 {
            return None;
        }
        let dist = d2.sqrt();
        return Some(ContactGeometry { normal: rot * (d / dist), overlap: r - dist, point: center + rot * q });
    }
    // Centre inside the solid.
    let depth_radial = radius - rho;
    let depth_axial = half_length - cl.y.abs();
    if depth_axial <= depth_radial {
        let sign = if cl.y >= 0.0 { 1.0 } else { -1.0 };
        let q = Vec3::new(cl.x, sign * half_length, cl.z);
        Some(ContactGeometry {
            normal: -(rot * Vec3::new(0.0, sign, 0.0)),
            overlap: r + depth_axial,
            point: center + rot * q,
        })
    } else {
        // Radial push-out; on the axis itself the direction is arbitrary: take local +x.
        let out = if rho > 0.0 { Vec3::new(cl.x / rho, 0.0, cl.z / rho) } else { Vec3::x() };
        let q = Vec3::new(out.x * radius, cl.y, out.z * radius);
        Some(ContactGeometry { normal: -(rot * out), overlap: r + depth_radial, point: center + rot * q })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{UnitQuaternion, Vector3};

    const R: f64 = 0.1;
    const L: f64 = 0.02;

    fn q(c: Vec3) -> Option<ContactGeometry> {
        contact_sphere_cylinder(&c, 0.01, &Vec3::zeros(), &Matrix3::identity(), R, L)
    }

    #[test]
    fn curved_face() {
        // Below the axis (local −z), within the length.
        let g = q(Vec3::new(0.0, 0.01, -0.107)).unwrap();
        assert!((g.overlap - 0.003).abs() < 1e-12);
        assert!((g.normal - Vec3::z()).norm() < 1e-12);
        assert!((g.point - Vec3::new(0.0, 0.01, -0.1)).norm() < 1e-12);
        // At 45° in the x–z plane.
        let dir = Vec3::new(1.0, 0.0, 1.0).normalize();
        let g = q(dir * 0.108).unwrap();
        assert!((g.overlap - 0.002).abs() < 1e-12);
        assert!((g.normal + dir).norm() < 1e-12);
        assert!(q(Vec3::new(0.0, 0.0, -0.1105)).is_none());
    }

    #[test]
    fn caps_and_rims() {
        // Cap +y, inside the radius.
        let g = q(Vec3::new(0.03, 0.026, 0.04)).unwrap();
        assert!((g.overlap - 0.004).abs() < 1e-12);
        assert!((g.normal - (-Vec3::y())).norm() < 1e-12);
        assert!((g.point - Vec3::new(0.03, 0.02, 0.04)).norm() < 1e-12);
        // Rim: diagonal from the circular edge at (x = R, y = L).
        let s = 0.007 / 2f64.sqrt();
        let g = q(Vec3::new(R + s, L + s, 0.0)).unwrap();
        assert!((g.overlap - 0.003).abs() < 1e-12);
        assert!((g.normal - (-Vec3::new(1.0, 1.0, 0.0).normalize())).norm() < 1e-12);
        assert!((g.point - Vec3::new(R, L, 0.0)).norm() < 1e-12);
        // Beyond the rim's reach although within both the slab and the infinite cylinder + r.
        let s = 0.0075;
        assert!(q(Vec3::new(R + s, L + s, 0.0)).is_none());
    }

    #[test]
    fn inside_and_rotated() {
        // Inside near the curved face: depth 0.005 radially, 0.015 axially.
        let g = q(Vec3::new(0.095, 0.005, 0.0)).unwrap();
        assert!((g.overlap - 0.015).abs() < 1e-12);
        assert!((g.normal - (-Vec3::x())).norm() < 1e-12);
        // Inside near a cap.
        let g = q(Vec3::new(0.0, -0.018, 0.0)).unwrap();
        assert!((g.overlap - 0.012).abs() < 1e-12);
        assert!((g.normal - Vec3::y()).norm() < 1e-12);
        // Axis rotated to world x (90° about z maps local y to world −x).
        let rq = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), std::f64::consts::FRAC_PI_2);
        let rot = *rq.to_rotation_matrix().matrix();
        let g = contact_sphere_cylinder(&Vec3::new(0.0, 0.0, -0.105), 0.01, &Vec3::zeros(), &rot, R, L).unwrap();
        assert!((g.overlap - 0.005).abs() < 1e-12);
        assert!((g.normal - Vec3::z()).norm() < 1e-12);
        // Along world x the body is only 2L long.
        assert!(contact_sphere_cylinder(&Vec3::new(0.031, 0.0, 0.0), 0.01, &Vec3::zeros(), &rot, R, L).is_none());
        assert!(contact_sphere_cylinder(&Vec3::new(0.029, 0.0, 0.0), 0.01, &Vec3::zeros(), &rot, R, L).is_some());
    }
}
