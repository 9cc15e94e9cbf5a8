//! `contact_sphere_plane`: signed distance d = (c − p)·n̂ of the centre from the plane through p
//! with outward normal n̂; overlap δ = r − d; contact point = projection of the centre on the plane.

use super::ContactGeometry;
use crate::Vec3;

/// Contact of a sphere (centre `c` [m], radius `r` [m]) with the plane through `p` [m] whose unit
/// `normal` points to the side where particles live.
///
/// Returns `None` if there is no overlap, and also when the centre lies more than one radius
/// behind the plane (δ ≥ 2r): such a particle has gone through the wall, and a wall that pulled it
/// back from any depth would inject unbounded energy. It then leaves the domain and is removed.
#[inline]
#[must_use]
pub fn contact_sphere_plane(c: &Vec3, r: f64, p: &Vec3, normal: &Vec3) -> Option<ContactGeometry> {
    let d = (c - p).dot(normal);
    let overlap = r - d;
    if overlap <= 0.0 || overlap >= 2.0 * r {
        return None;
    }
    Some(ContactGeometry { normal: -normal, overlap, point: c - normal * d })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn floor_contact() {
        let g = contact_sphere_plane(&Vec3::new(1.0, 2.0, 0.009), 0.01, &Vec3::zeros(), &Vec3::z()).unwrap();
        assert!((g.overlap - 0.001).abs() < 1e-15);
        assert_eq!(g.normal, -Vec3::z());
        assert_eq!(g.point, Vec3::new(1.0, 2.0, 0.0));
        assert!(contact_sphere_plane(&Vec3::new(0.0, 0.0, 0.011), 0.01, &Vec3::zeros(), &Vec3::z()).is_none());
        assert!(contact_sphere_plane(&Vec3::new(0.0, 0.0, -0.011), 0.01, &Vec3::zeros(), &Vec3::z()).is_none());
    }
}
