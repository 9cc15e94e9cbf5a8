//! Static walls: infinite planes (a point and the unit normal pointing to the particle side) and
//! the axis-aligned box container made of five of them (floor + four sides, open top).

use serde::{Deserialize, Serialize};

use crate::contact::{contact_sphere_plane, ContactGeometry};
use crate::error::DemError;
use crate::material::MaterialId;
use crate::tool::LoadAccumulator;
use crate::Vec3;

/// An infinite static plane.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Wall {
    /// Name (e.g. `floor`, `side_x_min`).
    pub name: String,
    /// A point on the plane [m].
    pub point: Vec3,
    /// Unit normal pointing to the side where particles live.
    pub normal: Vec3,
    /// Material.
    pub material: MaterialId,
    pub(crate) loads: LoadAccumulator,
}

impl Wall {
    /// Plane through `point` [m] with normal `normal` (normalized here; must be non-zero).
    pub fn plane(name: &str, point: [f64; 3], normal: [f64; 3], material: MaterialId) -> Result<Self, DemError> {
        let n = Vec3::from(normal);
        let len = n.norm();
        if !(len.is_finite() && len > 0.0 && point.iter().all(|v| v.is_finite())) {
            return Err(DemError::config(format!("wall `{name}`"), "point must be finite and normal non-zero"));
        }
        Ok(Self {
            name: name.to_string(),
            point: Vec3::from(point),
            normal: n / len,
            material,
            loads: LoadAccumulator::default(),
        })
    }

    /// The five planes of an axis-aligned box container `[min, max]` [m] (floor at min z, four
    /// sides, open top), normals pointing inwards.
    pub fn container(min: [f64; 3], max: [f64; 3], material: MaterialId) -> Result<Vec<Self>, DemError> {
        for a in 0..3 {
            if !(min[a].is_finite() && max[a].is_finite() && max[a] > min[a]) {
                return Err(DemError::config("container.size", format!("axis {a}: max must exceed min")));
            }
        }
        Ok(vec![
            Self::plane("floor", min, [0.0, 0.0, 1.0], material)?,
            Self::plane("side_x_min", min, [1.0, 0.0, 0.0], material)?,
            Self::plane("side_x_max", max, [-1.0, 0.0, 0.0], material)?,
            Self::plane("side_y_min", min, [0.0, 1.0, 0.0], material)?,
            Self::plane("side_y_max", max, [0.0, -1.0, 0.0], material)?,
        ])
    }

    /// Contact with a sphere (centre `c` [m], radius `r` [m]).
    #[inline]
    #[must_use]
    pub fn contact(&self, c: &Vec3, r: f64) -> Option<ContactGeometry> {
        contact_sphere_plane(c, r, &self.point, &self.normal)
    }
}
