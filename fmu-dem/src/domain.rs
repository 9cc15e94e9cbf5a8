//! Axis-aligned boxes: the removal domain (particles outside it are deleted and counted) and
//! region queries for measurements.

use serde::{Deserialize, Serialize};

use crate::Vec3;

/// Axis-aligned box `[min, max]` in the world frame [m].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Aabb {
    /// Lower corner [m].
    pub min: [f64; 3],
    /// Upper corner [m].
    pub max: [f64; 3],
}

impl Aabb {
    /// Box from two corners [m].
    #[must_use]
    pub fn new(min: [f64; 3], max: [f64; 3]) -> Self {
        Self { min, max }
    }

    /// An unbounded box (nothing is ever outside).
    #[must_use]
    pub fn everything() -> Self {
        Self { min: [f64::NEG_INFINITY; 3], max: [f64::INFINITY; 3] }
    }

    /// True if `p` lies inside or on the boundary.
    #[inline]
    #[must_use]
    pub fn contains(&self, p: &Vec3) -> bool {
        p.x >= self.min[0]
            && p.x <= self.max[0]
            && p.y >= self.min[1]
            && p.y <= self.max[1]
            && p.z >= self.min[2]
            && p.z <= self.max[2]
    }

    /// The box grown by `m` [m] on every side.
    #[must_use]
    pub fn expanded(&self, m: f64) -> Self {
        Self {
            min: [self.min[0] - m, self.min[1] - m, self.min[2] - m],
            max: [self.max[0] + m, self.max[1] + m, self.max[2] + m],
        }
    }
}
