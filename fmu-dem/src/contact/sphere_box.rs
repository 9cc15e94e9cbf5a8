//! `contact_sphere_box`: sphere against a solid oriented box (centre, rotation, half extents h).
//! In box coordinates the closest point is q = clamp(c_local, −h, h) (faces, edges and corners
//! alike); if the centre is inside, the nearest face is taken and δ = r + depth.

use nalgebra::Matrix3;

use super::ContactGeometry;
use crate::Vec3;

/// Contact of a sphere (centre `c` [m], radius `r` [m]) with the box of centre `center` [m],
/// rotation `rot` (local → world) and `half_extents` [m]; `None` without overlap.
#[inline]
#[must_use]
pub fn contact_sphere_box(
    c: &Vec3,
    r: f64,
    center: &Vec3,
    rot: &Matrix3<f64>,
    half_extents: &Vec3,
) -> Option<ContactGeometry> {
    let cl = rot.tr_mul(&(c - center));
    let h = half_extents;
    let q = Vec3::new(cl.x.clamp(-h.x, h.x), cl.y.clamp(-h.y, h.y), cl.z.clamp(-h.z, h.z));
    let d = q - cl;
    let d2 = d.norm_squared();
    if d2 > 0.0 {
        // Centre outside the box: closest point on a face, edge or corner.
        if d2 >= r * r {
            return None;
        }
        let dist = d2.sqrt();
        let nl = d / dist;
        return Some(ContactGeometry { normal: rot * nl, overlap: r - dist, point: center + rot * q });
    }
    // Centre inside (or on) the box: push out through the nearest face.
    let depth = [h.x - cl.x.abs(), h.y - cl.y.abs(), h.z - cl.z.abs()];
    let mut axis = 0;
    for a in 1..3 {
        if depth[a] < depth[axis] {
            axis = a;
        }
    }
    let sign = if cl[axis] >= 0.0 { 1.0 } else { -1.0 };
    let mut outward = Vec3::zeros();
    outward[axis] = sign;
    let mut ql = cl;
    ql[axis] = sign * h[axis];
    Some(ContactGeometry { normal: -(rot * outward), overlap: r + depth[axis], point: center + rot * ql })
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{UnitQuaternion, Vector3};

    fn b() -> (Vec3, Matrix3<f64>, Vec3) {
        (Vec3::new(1.0, 2.0, 3.0), Matrix3::identity(), Vec3::new(0.5, 0.2, 0.1))
    }

    #[test]
    fn face_edge_corner_inside() {
        let (c0, rot, h) = b();
        // Face (+z): centre 0.005 above the top face.
        let g = contact_sphere_box(&(c0 + Vec3::new(0.1, 0.05, 0.105)), 0.01, &c0, &rot, &h).unwrap();
        assert!((g.overlap - 0.005).abs() < 1e-12);
        assert!((g.normal - (-Vec3::z())).norm() < 1e-12);
        assert!((g.point - (c0 + Vec3::new(0.1, 0.05, 0.1))).norm() < 1e-12);
        // Edge (+x, +z): centre diagonal off the edge.
        let s = 0.006 / 2f64.sqrt();
        let g = contact_sphere_box(&(c0 + Vec3::new(0.5 + s, 0.0, 0.1 + s)), 0.01, &c0, &rot, &h).unwrap();
        assert!((g.overlap - 0.004).abs() < 1e-12);
        assert!((g.normal - Vec3::new(-1.0, 0.0, -1.0).normalize()).norm() < 1e-12);
        assert!((g.point - (c0 + Vec3::new(0.5, 0.0, 0.1))).norm() < 1e-12);
        // Corner (+,+,+).
        let s = 0.006 / 3f64.sqrt();
        let g = contact_sphere_box(&(c0 + h + Vec3::new(s, s, s)), 0.01, &c0, &rot, &h).unwrap();
        assert!((g.overlap - 0.004).abs() < 1e-12);
        assert!((g.point - (c0 + h)).norm() < 1e-12);
        // Just out of reach of the corner.
        let s = 0.0101 / 3f64.sqrt();
        assert!(contact_sphere_box(&(c0 + h + Vec3::new(s, s, s)), 0.01, &c0, &rot, &h).is_none());
        // Inside, nearest face is −y (depth 0.02).
        let g = contact_sphere_box(&(c0 + Vec3::new(0.0, -0.18, 0.0)), 0.01, &c0, &rot, &h).unwrap();
        assert!((g.overlap - 0.03).abs() < 1e-12);
        assert!((g.normal - Vec3::y()).norm() < 1e-12);
    }

    #[test]
    fn rotated_box() {
        // Box rotated 90° about z: its local x extent now lies along world y.
        let q = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), std::f64::consts::FRAC_PI_2);
        let rot = *q.to_rotation_matrix().matrix();
        let h = Vec3::new(0.5, 0.2, 0.1);
        let g = contact_sphere_box(&Vec3::new(0.0, 0.505, 0.0), 0.01, &Vec3::zeros(), &rot, &h).unwrap();
        assert!((g.overlap - 0.005).abs() < 1e-12);
        assert!((g.normal - (-Vec3::y())).norm() < 1e-12);
        assert!(contact_sphere_box(&Vec3::new(0.215, 0.0, 0.0), 0.01, &Vec3::zeros(), &rot, &h).is_none());
    }
}
