//! `contact_sphere_sphere`: overlap δ = ri + rj − |xj − xi|, normal n = (xj − xi)/|xj − xi|,
//! contact point at the middle of the overlap, xi + (ri − δ/2) n.

use super::ContactGeometry;
use crate::Vec3;

/// Contact of sphere i (centre `ci` [m], radius `ri` [m]) with sphere j; `None` when they do not
/// overlap (or the centres coincide, where no normal is defined).
#[inline]
#[must_use]
pub fn contact_sphere_sphere(ci: &Vec3, ri: f64, cj: &Vec3, rj: f64) -> Option<ContactGeometry> {
    let d = cj - ci;
    let d2 = d.norm_squared();
    let rs = ri + rj;
    if d2 >= rs * rs || d2 == 0.0 {
        return None;
    }
    let dist = d2.sqrt();
    let normal = d * (1.0 / dist);
    let overlap = rs - dist;
    Some(ContactGeometry { normal, overlap, point: ci + normal * (ri - 0.5 * overlap) })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn overlap_and_point() {
        let g = contact_sphere_sphere(&Vec3::zeros(), 1.0, &Vec3::new(1.5, 0.0, 0.0), 1.0).unwrap();
        assert!((g.overlap - 0.5).abs() < 1e-15);
        assert_eq!(g.normal, Vec3::x());
        assert!((g.point.x - 0.75).abs() < 1e-15);
        assert!(contact_sphere_sphere(&Vec3::zeros(), 1.0, &Vec3::new(2.0, 0.0, 0.0), 1.0).is_none());
    }
}
