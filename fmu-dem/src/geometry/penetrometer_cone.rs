//! Cone penetrometer tip after ASABE S313.3 (Soil Cone Penetrometer): a right circular cone of
//! included angle 2α (standard 30°) and base diameter D (standard 20.27 mm, base area 323 mm²,
//! for soft soils; 12.83 mm, 130 mm², for hard soils) on a coaxial shaft of diameter d (15.88 mm
//! and 9.53 mm respectively) and length L. Axis = local y, tip at the reference point (the
//! origin), the cone opening towards +y: cone height h = (D/2) / tan α, shaft from y = h to
//! y = h + L. Seeds 001 and 002 name a cone penetrometer (TJS-100) but not its cone, so the
//! ASABE cone is the default.
//!
//! The mesh is a revolved regular n-gon (see [`super::revolve`]); its radii are enlarged by
//! √(2π / (n sin(2π/n))) so that the polygonal base has exactly the nominal area πD²/4 (the
//! area the resistance q = F/A is divided by), and the cone volume is exactly πD²h/12.

use serde::{Deserialize, Serialize};

use super::{check, positive, revolve, Field};
use crate::mesh::{MeshError, TriMesh};

/// Parameters of a penetrometer cone with its shaft.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PenetrometerCone {
    /// Cone base diameter D [m] (ASABE S313: 0.02027 or 0.01283).
    #[serde(default = "d_base")]
    pub base_diameter: f64,
    /// Included angle 2α of the cone [deg] (ASABE S313: 30).
    #[serde(default = "d_angle")]
    pub included_angle_deg: f64,
    /// Shaft diameter d [m], at most D (ASABE S313: 0.01588 or 0.00953).
    #[serde(default = "d_shaft")]
    pub shaft_diameter: f64,
    /// Shaft length L above the cone base [m].
    #[serde(default = "d_length")]
    pub shaft_length: f64,
    /// Segments around the axis [1].
    #[serde(default = "d_segments")]
    pub segments: usize,
}

fn d_base() -> f64 {
    ASABE_LARGE_BASE_DIAMETER
}
fn d_angle() -> f64 {
    ASABE_INCLUDED_ANGLE_DEG
}
fn d_shaft() -> f64 {
    ASABE_LARGE_SHAFT_DIAMETER
}
fn d_length() -> f64 {
    0.1
}
fn d_segments() -> usize {
    32
}

/// ASABE S313 cone included angle [deg].
pub(crate) const ASABE_INCLUDED_ANGLE_DEG: f64 = 30.0;
/// ASABE S313 large cone base diameter [m] (base area 323 mm², soft soils).
pub(crate) const ASABE_LARGE_BASE_DIAMETER: f64 = 0.02027;
/// ASABE S313 shaft diameter of the large cone [m].
pub(crate) const ASABE_LARGE_SHAFT_DIAMETER: f64 = 0.01588;

impl Default for PenetrometerCone {
    fn default() -> Self {
        Self {
            base_diameter: d_base(),
            included_angle_deg: d_angle(),
            shaft_diameter: d_shaft(),
            shaft_length: d_length(),
            segments: d_segments(),
        }
    }
}

const NAME: &str = "penetrometer_cone";

impl PenetrometerCone {
    /// Cone height h = (D/2) / tan(α) [m], α the half angle.
    #[must_use]
    pub fn cone_height(&self) -> f64 {
        0.5 * self.base_diameter / (0.5 * self.included_angle_deg.to_radians()).tan()
    }

    /// Nominal base area πD²/4 [m²].
    #[must_use]
    pub fn base_area(&self) -> f64 {
        0.25 * std::f64::consts::PI * self.base_diameter * self.base_diameter
    }

    /// The mesh in the body frame (tip at the origin, axis +y).
    pub fn mesh(&self) -> Result<TriMesh, MeshError> {
        positive(NAME, "base_diameter", self.base_diameter)?;
        check(NAME, "included_angle_deg", self.included_angle_deg, 1.0, 170.0)?;
        positive(NAME, "shaft_diameter", self.shaft_diameter)?;
        check(NAME, "shaft_diameter", self.shaft_diameter, 0.0, self.base_diameter)?;
        positive(NAME, "shaft_length", self.shaft_length)?;
        check(NAME, "segments", self.segments as f64, 8.0, 4096.0)?;
        let n = self.segments as f64;
        let k = (2.0 * std::f64::consts::PI / (n * (2.0 * std::f64::consts::PI / n).sin())).sqrt();
        let (rb, rs, h) = (0.5 * self.base_diameter * k, 0.5 * self.shaft_diameter * k, self.cone_height());
        let top = h + self.shaft_length;
        let mut profile = vec![[0.0, 0.0], [rb, h]];
        if rs < rb {
            profile.push([rs, h]);
        }
        profile.extend([[rs, top], [0.0, top]]);
        revolve(&profile, self.segments, NAME)
    }

    /// The numeric parameters (name, unit, value) a design sweep may set.
    pub(crate) fn fields(&mut self) -> Vec<(&'static str, &'static str, Field<'_>)> {
        vec![
            ("base_diameter", "m", Field::F(&mut self.base_diameter)),
            ("included_angle_deg", "deg", Field::F(&mut self.included_angle_deg)),
            ("shaft_diameter", "m", Field::F(&mut self.shaft_diameter)),
            ("shaft_length", "m", Field::F(&mut self.shaft_length)),
            ("segments", "1", Field::N(&mut self.segments)),
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn asabe_cone_base_area_height_and_volume() {
        let c = PenetrometerCone::default();
        // ASABE S313: 323 mm² base.
        assert!((c.base_area() * 1e6 - 323.0).abs() < 0.5, "{}", c.base_area() * 1e6);
        let h = c.cone_height();
        assert!((h - 0.010135 / (15f64.to_radians()).tan()).abs() < 1e-12);
        let m = c.mesh().unwrap();
        m.check_watertight().unwrap();
        // The base ring (y = h, radius > shaft) spans the nominal area exactly.
        let ring: Vec<[f64; 2]> =
            m.vertices.iter().filter(|v| (v[1] - h).abs() < 1e-15).map(|v| [v[0], v[2]]).collect();
        let rmax = ring.iter().map(|p| p[0].hypot(p[1])).fold(0.0, f64::max);
        let outer: Vec<[f64; 2]> = ring.iter().copied().filter(|p| (p[0].hypot(p[1]) - rmax).abs() < 1e-12).collect();
        assert_eq!(outer.len(), c.segments);
        let mut sorted = outer.clone();
        sorted.sort_by(|a, b| a[1].atan2(a[0]).total_cmp(&b[1].atan2(b[0])));
        let area = crate::geometry::polygon_area(&sorted);
        assert!((area / c.base_area() - 1.0).abs() < 1e-12, "{area}");
        // Volume: cone A h / 3 plus shaft (π d²/4) L, both with the same area factor.
        let shaft = 0.25 * PI * c.shaft_diameter.powi(2) * c.shaft_length;
        assert!((m.volume() / (c.base_area() * h / 3.0 + shaft) - 1.0).abs() < 1e-12, "{}", m.volume());
        // The tip is the lowest point, at the origin.
        let ymin = m.vertices.iter().map(|v| v[1]).fold(f64::INFINITY, f64::min);
        assert_eq!(ymin, 0.0);
        assert!(PenetrometerCone { shaft_diameter: 0.03, ..c }.mesh().is_err());
    }
}
