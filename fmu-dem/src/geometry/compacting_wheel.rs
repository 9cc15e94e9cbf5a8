//! Compacting wheel with an inclination angle (seed 002): a solid wheel of diameter D and width
//! W, axis = local y before inclination, tilted by δ about the forward axis x (body =
//! R_x(δ) · wheel), so the wheel leans as the SACCD's wheels do. Smooth volume πD²W/4.
//!
//! Seed 002 gives the inclination angle δ (levels 10°–20°, optimum 17.5°, the default); the
//! wheel diameter (0.30 m) and width (0.05 m) are not stated there and are assumptions.

use nalgebra::{Rotation3, Vector3};
use serde::{Deserialize, Serialize};

use super::{check, positive, revolve, Field};
use crate::mesh::{MeshError, TriMesh};
use crate::Vec3;

/// Parameters of an inclined compacting wheel.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CompactingWheel {
    /// Diameter D [m].
    #[serde(default = "d_diameter")]
    pub diameter: f64,
    /// Width W along the axis [m].
    #[serde(default = "d_width")]
    pub width: f64,
    /// Inclination δ of the wheel about the forward axis x [deg].
    #[serde(default = "d_incl")]
    pub inclination_deg: f64,
    /// Segments around the axis [1].
    #[serde(default = "d_segments")]
    pub segments: usize,
}

fn d_diameter() -> f64 {
    0.30
}
fn d_width() -> f64 {
    0.05
}
fn d_incl() -> f64 {
    17.5
}
fn d_segments() -> usize {
    96
}

impl Default for CompactingWheel {
    fn default() -> Self {
        Self { diameter: d_diameter(), width: d_width(), inclination_deg: d_incl(), segments: d_segments() }
    }
}

const NAME: &str = "compacting_wheel";

impl CompactingWheel {
    /// The mesh in the body frame.
    pub fn mesh(&self) -> Result<TriMesh, MeshError> {
        positive(NAME, "diameter", self.diameter)?;
        positive(NAME, "width", self.width)?;
        check(NAME, "inclination_deg", self.inclination_deg, -80.0, 80.0)?;
        check(NAME, "segments", self.segments as f64, 8.0, 4096.0)?;
        let (r, hw) = (0.5 * self.diameter, 0.5 * self.width);
        let m = revolve(&[[0.0, -hw], [r, -hw], [r, hw], [0.0, hw]], self.segments, NAME)?;
        let rot = Rotation3::from_axis_angle(&Vector3::x_axis(), self.inclination_deg.to_radians());
        Ok(m.transformed(rot.matrix(), &Vec3::zeros()))
    }
}

impl CompactingWheel {
    /// The numeric parameters (name, unit, value) a design sweep may set.
    pub(crate) fn fields(&mut self) -> Vec<(&'static str, &'static str, Field<'_>)> {
        vec![
            ("diameter", "m", Field::F(&mut self.diameter)),
            ("width", "m", Field::F(&mut self.width)),
            ("inclination_deg", "deg", Field::F(&mut self.inclination_deg)),
            ("segments", "1", Field::N(&mut self.segments)),
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn wheel_volume_and_inclination() {
        let w = CompactingWheel::default();
        let m = w.mesh().unwrap();
        m.check_watertight().unwrap();
        let n = w.segments as f64;
        let k = n * (2.0 * PI / n).sin() / (2.0 * PI);
        assert!((m.volume() / (k * PI * 0.15 * 0.15 * 0.05) - 1.0).abs() < 1e-12);
        // The cap normal (local y) is tilted by δ about x: its centre-to-cap vector.
        let d = 17.5f64.to_radians();
        let top: Vec<_> =
            m.vertices.iter().filter(|v| (v[1] * d.cos() + v[2] * d.sin() - 0.025).abs() < 1e-12).collect();
        assert_eq!(top.len(), w.segments + 1, "ring and pole");
    }
}
