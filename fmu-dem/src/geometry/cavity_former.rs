//! Cavity former (duckbill) of a vertical-insertion cavity planter (seed 003): the closed
//! duckbill as a solid of revolution about the local z axis, a cone of length L_t from the tip
//! up to the diameter D, then a cylinder of length L_b up to the mount. The origin is the mount
//! (the crank pin it hangs from), the tip is at z = −(L_t + L_b): the tool's tip trajectory is
//! its reference point shifted by that length while it keeps its orientation. Volume (smooth):
//! πD²/4 · (L_t/3 + L_b), scaled by the n-gon factor n·sin(2π/n)/(2π) of `revolve`.
//!
//! Seed 003 gives no duckbill dimensions (only the seed-taking wheel's groove); the defaults
//! (D 40 mm, L_t 60 mm, L_b 100 mm) are assumptions. The two jaws (fixed and movable) of the
//! machine are closed during insertion, so one solid stands for both.

use nalgebra::{Rotation3, Vector3};
use serde::{Deserialize, Serialize};

use super::{check, positive, revolve, Field};
use crate::mesh::{MeshError, TriMesh};
use crate::Vec3;

/// Parameters of a cavity former.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CavityFormer {
    /// Diameter D of the body [m].
    #[serde(default = "d_diameter")]
    pub diameter: f64,
    /// Length L_t of the conical tip [m].
    #[serde(default = "d_tip")]
    pub tip_length: f64,
    /// Length L_b of the cylindrical body above the tip [m].
    #[serde(default = "d_body")]
    pub body_length: f64,
    /// Segments around the axis [1].
    #[serde(default = "d_segments")]
    pub segments: usize,
}

fn d_diameter() -> f64 {
    0.04
}
fn d_tip() -> f64 {
    0.06
}
fn d_body() -> f64 {
    0.10
}
fn d_segments() -> usize {
    32
}

impl Default for CavityFormer {
    fn default() -> Self {
        Self { diameter: d_diameter(), tip_length: d_tip(), body_length: d_body(), segments: d_segments() }
    }
}

const NAME: &str = "cavity_former";

impl CavityFormer {
    /// Distance from the mount (the reference point) down to the tip [m].
    #[must_use]
    pub fn length(&self) -> f64 {
        self.tip_length + self.body_length
    }

    /// The mesh in the body frame (axis local z, tip down).
    pub fn mesh(&self) -> Result<TriMesh, MeshError> {
        positive(NAME, "diameter", self.diameter)?;
        positive(NAME, "tip_length", self.tip_length)?;
        positive(NAME, "body_length", self.body_length)?;
        check(NAME, "segments", self.segments as f64, 8.0, 4096.0)?;
        let (r, l) = (0.5 * self.diameter, self.length());
        // Profile in (ρ, y) with y = −z before the turn: tip pole, cone, cylinder, top pole.
        let profile = [[0.0, -l], [r, -l + self.tip_length], [r, 0.0], [0.0, 0.0]];
        let m = revolve(&profile, self.segments, NAME)?;
        // R_x(+90°) takes local y to z: (x, y, z) → (x, −z, y).
        let rot = Rotation3::from_axis_angle(&Vector3::x_axis(), std::f64::consts::FRAC_PI_2);
        Ok(m.transformed(rot.matrix(), &Vec3::zeros()))
    }

    /// The numeric parameters (name, unit, value) a design sweep may set.
    pub(crate) fn fields(&mut self) -> Vec<(&'static str, &'static str, Field<'_>)> {
        vec![
            ("diameter", "m", Field::F(&mut self.diameter)),
            ("tip_length", "m", Field::F(&mut self.tip_length)),
            ("body_length", "m", Field::F(&mut self.body_length)),
            ("segments", "1", Field::N(&mut self.segments)),
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn cone_and_cylinder_volume_tip_and_axis() {
        let c = CavityFormer::default();
        let m = c.mesh().unwrap();
        m.check_watertight().unwrap();
        let n = c.segments as f64;
        let k = n * (2.0 * PI / n).sin() / (2.0 * PI);
        let exact = k * PI * 0.02 * 0.02 * (0.06 / 3.0 + 0.10);
        assert!((m.volume() / exact - 1.0).abs() < 1e-12, "{} vs {exact}", m.volume());
        // The tip is the lowest vertex, on the axis, 0.16 m below the mount; the top at z = 0.
        let low = m.vertices.iter().min_by(|a, b| a[2].total_cmp(&b[2])).unwrap();
        assert!((low[2] + 0.16).abs() < 1e-15 && low[0].abs() < 1e-15 && low[1].abs() < 1e-15, "{low:?}");
        let top = m.vertices.iter().map(|v| v[2]).fold(f64::MIN, f64::max);
        assert!(top.abs() < 1e-15);
        // Every ring vertex lies at ρ = D/2 (cylinder and cone base) in the x–y plane.
        let rho_max = m.vertices.iter().map(|v| v[0].hypot(v[1])).fold(0.0, f64::max);
        assert!((rho_max - 0.02).abs() < 1e-15);
        // The cone's half angle: at 30 mm above the tip the radius is 10 mm.
        let ring: Vec<_> = m.vertices.iter().filter(|v| (v[2] + 0.10).abs() < 1e-12).collect();
        assert_eq!(ring.len(), c.segments);
        assert!(c.clone().mesh().is_ok());
        let bad = CavityFormer { tip_length: -0.01, ..CavityFormer::default() };
        assert!(bad.mesh().unwrap_err().to_string().contains("tip_length"));
    }
}
