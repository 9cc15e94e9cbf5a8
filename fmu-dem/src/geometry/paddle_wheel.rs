//! Paddle (soil covering) wheel (seed 004): a hub cylinder (radius r_h, width w_h, axis = local
//! y) with `paddles` flat rectangular paddles standing radially from the hub out to the wheel
//! radius D/2, equally spaced in angle, each of axial width w_p and thickness t_p. Each paddle
//! is its own closed box starting just inside the hub polygon, so the volume is the sum of the
//! parts: V = V_hub + paddles · t_p·w_p·(D/2 − r_h·cos(π/n)).
//!
//! Seed 004 gives the wheel diameter 0.6 m and 8 paddles; hub diameter (0.2 m), hub width
//! (0.08 m), paddle width (0.08 m) and thickness (8 mm) are not stated and are assumptions.

use std::f64::consts::PI;

use nalgebra::{Rotation3, Vector3};
use serde::{Deserialize, Serialize};

use super::{check, extrude, positive, revolve, Field};
use crate::mesh::{MeshError, TriMesh};
use crate::Vec3;

/// Parameters of a paddle wheel.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PaddleWheel {
    /// Outer diameter D (paddle tips) [m].
    #[serde(default = "d_diameter")]
    pub diameter: f64,
    /// Number of paddles [1].
    #[serde(default = "d_paddles")]
    pub paddles: usize,
    /// Hub diameter [m].
    #[serde(default = "d_hub")]
    pub hub_diameter: f64,
    /// Hub width along the axis [m].
    #[serde(default = "d_hub_width")]
    pub hub_width: f64,
    /// Paddle width along the axis [m].
    #[serde(default = "d_paddle_width")]
    pub paddle_width: f64,
    /// Paddle thickness [m].
    #[serde(default = "d_paddle_thickness")]
    pub paddle_thickness: f64,
    /// Segments of the hub around the axis [1].
    #[serde(default = "d_segments")]
    pub segments: usize,
}

fn d_diameter() -> f64 {
    0.6
}
fn d_paddles() -> usize {
    8
}
fn d_hub() -> f64 {
    0.2
}
fn d_hub_width() -> f64 {
    0.08
}
fn d_paddle_width() -> f64 {
    0.08
}
fn d_paddle_thickness() -> f64 {
    0.008
}
fn d_segments() -> usize {
    64
}

impl Default for PaddleWheel {
    fn default() -> Self {
        Self {
            diameter: d_diameter(),
            paddles: d_paddles(),
            hub_diameter: d_hub(),
            hub_width: d_hub_width(),
            paddle_width: d_paddle_width(),
            paddle_thickness: d_paddle_thickness(),
            segments: d_segments(),
        }
    }
}

const NAME: &str = "paddle_wheel";

impl PaddleWheel {
    /// Radius where each paddle starts (inside every side of the hub polygon) [m].
    #[must_use]
    pub fn paddle_root(&self) -> f64 {
        0.5 * self.hub_diameter * (PI / self.segments as f64).cos() * (1.0 - 1e-3)
    }

    /// The mesh in the body frame.
    pub fn mesh(&self) -> Result<TriMesh, MeshError> {
        positive(NAME, "diameter", self.diameter)?;
        check(NAME, "hub_diameter", self.hub_diameter, 1e-6, self.diameter * (1.0 - 1e-6))?;
        positive(NAME, "hub_width", self.hub_width)?;
        positive(NAME, "paddle_width", self.paddle_width)?;
        check(NAME, "paddles", self.paddles as f64, 1.0, 1000.0)?;
        check(NAME, "segments", self.segments as f64, 8.0, 4096.0)?;
        // Paddles must not intersect each other at the root.
        let max_t = 2.0 * self.paddle_root() * (PI / self.paddles as f64).sin();
        check(NAME, "paddle_thickness", self.paddle_thickness, 1e-6, if self.paddles > 1 { max_t } else { f64::MAX })?;
        let (rh, hw) = (0.5 * self.hub_diameter, 0.5 * self.hub_width);
        let mut m = revolve(&[[0.0, -hw], [rh, -hw], [rh, hw], [0.0, hw]], self.segments, NAME)?;
        // A paddle along local −z: radial span in z, thickness in x, width in y.
        let (r0, r1) = (self.paddle_root(), 0.5 * self.diameter);
        let (ht, hp) = (0.5 * self.paddle_thickness, 0.5 * self.paddle_width);
        let rect = vec![vec![[-ht, -r1], [ht, -r1], [ht, -r0], [-ht, -r0]]];
        let paddle = extrude(&rect, -hp, hp, [0, 2, 1], NAME)?;
        for k in 0..self.paddles {
            let rot = Rotation3::from_axis_angle(&Vector3::y_axis(), 2.0 * PI * k as f64 / self.paddles as f64);
            m.append(&paddle.clone().transformed(rot.matrix(), &Vec3::zeros()));
        }
        Ok(m)
    }
}

impl PaddleWheel {
    /// The numeric parameters (name, unit, value) a design sweep may set.
    pub(crate) fn fields(&mut self) -> Vec<(&'static str, &'static str, Field<'_>)> {
        vec![
            ("diameter", "m", Field::F(&mut self.diameter)),
            ("paddles", "1", Field::N(&mut self.paddles)),
            ("hub_diameter", "m", Field::F(&mut self.hub_diameter)),
            ("hub_width", "m", Field::F(&mut self.hub_width)),
            ("paddle_width", "m", Field::F(&mut self.paddle_width)),
            ("paddle_thickness", "m", Field::F(&mut self.paddle_thickness)),
            ("segments", "1", Field::N(&mut self.segments)),
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paddle_wheel_parts() {
        let p = PaddleWheel::default();
        let m = p.mesh().unwrap();
        m.check_watertight().unwrap();
        let n = p.segments as f64;
        let k = n * (2.0 * PI / n).sin() / (2.0 * PI);
        let hub = k * PI * 0.1 * 0.1 * 0.08;
        let paddles = 8.0 * 0.008 * 0.08 * (0.3 - p.paddle_root());
        assert!((m.volume() / (hub + paddles) - 1.0).abs() < 1e-12);
        let tip = m.vertices.iter().map(|v| v[0].hypot(v[2])).fold(0.0, f64::max);
        // Tip corners: radius √(0.3² + 0.004²).
        assert!((tip - 0.3f64.hypot(0.004)).abs() < 1e-12);
    }
}
