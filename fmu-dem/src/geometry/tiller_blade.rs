//! Rotary tiller L-blade (seed 001): a plate of thickness t (along the tangential direction,
//! local x) shaped as a bent strip of width b in the y–z plane: a radial shank from the flange
//! radius r₀ down (local −z) to the bend, then the working part of length w (the working width)
//! turned by the bend angle β towards +y (β = 90° is the L). The bend is mitred, so the strip's
//! area is exactly b × (centreline length) and V = t·b·(L_shank + w). The rotor axis is local y
//! through the reference point; the outer edge of the blade tip reaches the rotation radius R.
//!
//! Seed 001 gives the rotation radius of the covering rotary tiller blade, 195 mm (front and
//! rear rotors: 245 and 225 mm); the working width (60 mm), bend angle (90°), strip width (40 mm),
//! thickness (8 mm) and flange radius (80 mm) are not stated and are assumptions.

use serde::{Deserialize, Serialize};

use super::{check, extrude, polygon_area, positive, Field};
use crate::mesh::{MeshError, TriMesh};

/// Parameters of an L-blade.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TillerBlade {
    /// Rotation radius R of the blade tip's outer edge [m].
    #[serde(default = "d_radius")]
    pub rotation_radius: f64,
    /// Length of the bent working part (working width) [m].
    #[serde(default = "d_width")]
    pub working_width: f64,
    /// Bend angle β between shank and working part [deg] (90 = L).
    #[serde(default = "d_bend")]
    pub bend_deg: f64,
    /// Plate thickness t [m].
    #[serde(default = "d_thickness")]
    pub thickness: f64,
    /// Strip width b [m].
    #[serde(default = "d_strip")]
    pub strip_width: f64,
    /// Radius where the shank starts (flange) [m].
    #[serde(default = "d_flange")]
    pub flange_radius: f64,
}

fn d_radius() -> f64 {
    0.195
}
fn d_width() -> f64 {
    0.06
}
fn d_bend() -> f64 {
    90.0
}
fn d_thickness() -> f64 {
    0.008
}
fn d_strip() -> f64 {
    0.04
}
fn d_flange() -> f64 {
    0.08
}

impl Default for TillerBlade {
    fn default() -> Self {
        Self {
            rotation_radius: d_radius(),
            working_width: d_width(),
            bend_deg: d_bend(),
            thickness: d_thickness(),
            strip_width: d_strip(),
            flange_radius: d_flange(),
        }
    }
}

const NAME: &str = "tiller_blade";

impl TillerBlade {
    /// Centreline (y, z): flange point, bend point, tip point [m].
    #[must_use]
    pub fn centreline(&self) -> [[f64; 2]; 3] {
        let beta = self.bend_deg.to_radians();
        let (s, c) = (beta.sin(), beta.cos());
        let w = self.working_width;
        // Bend depth chosen so that the working part's outer edge ends at z = −R.
        let z_bend = self.rotation_radius - 0.5 * self.strip_width * s - w * c;
        [[0.0, -self.flange_radius], [0.0, -z_bend], [w * s, -z_bend - w * c]]
    }

    /// The two convex pieces of the mitred strip outline (y, z) [m].
    #[must_use]
    pub fn pieces(&self) -> Vec<Vec<[f64; 2]>> {
        let [p0, p1, p2] = self.centreline();
        let h = 0.5 * self.strip_width;
        let dir = |a: [f64; 2], b: [f64; 2]| {
            let d = [b[0] - a[0], b[1] - a[1]];
            let l = d[0].hypot(d[1]);
            [d[0] / l, d[1] / l]
        };
        let (d1, d2) = (dir(p0, p1), dir(p1, p2));
        // Left normals.
        let (n1, n2) = ([-d1[1], d1[0]], [-d2[1], d2[0]]);
        // Miter at the bend: along the bisector of the normals, length h / cos(half angle).
        let m = [n1[0] + n2[0], n1[1] + n2[1]];
        let scale = h / (m[0] * n1[0] + m[1] * n1[1]);
        let mit = [m[0] * scale, m[1] * scale];
        let off = |p: [f64; 2], n: [f64; 2], s: f64| [p[0] + s * n[0], p[1] + s * n[1]];
        let (l0, r0) = (off(p0, n1, h), off(p0, n1, -h));
        let (l1, r1) = ([p1[0] + mit[0], p1[1] + mit[1]], [p1[0] - mit[0], p1[1] - mit[1]]);
        let (l2, r2) = (off(p2, n2, h), off(p2, n2, -h));
        vec![vec![r0, r1, l1, l0], vec![r1, r2, l2, l1]]
    }

    /// The mesh in the body frame.
    pub fn mesh(&self) -> Result<TriMesh, MeshError> {
        positive(NAME, "thickness", self.thickness)?;
        positive(NAME, "strip_width", self.strip_width)?;
        positive(NAME, "working_width", self.working_width)?;
        check(NAME, "bend_deg", self.bend_deg, 0.0, 135.0)?;
        check(NAME, "flange_radius", self.flange_radius, 0.0, f64::MAX)?;
        let [p0, p1, _] = self.centreline();
        if !(p0[1] - p1[1] > self.strip_width) {
            return Err(MeshError::Parameter {
                generator: NAME,
                field: "rotation_radius",
                value: self.rotation_radius,
                reason: format!(
                    "leaves a shank of {:.4} m, shorter than the strip width: increase it or reduce flange_radius",
                    p0[1] - p1[1]
                ),
            });
        }
        let pieces = self.pieces();
        debug_assert!(pieces.iter().all(|p| polygon_area(p) > 0.0));
        let ht = 0.5 * self.thickness;
        extrude(&pieces, -ht, ht, [1, 2, 0], NAME)
    }
}

impl TillerBlade {
    /// The numeric parameters (name, unit, value) a design sweep may set.
    pub(crate) fn fields(&mut self) -> Vec<(&'static str, &'static str, Field<'_>)> {
        vec![
            ("rotation_radius", "m", Field::F(&mut self.rotation_radius)),
            ("working_width", "m", Field::F(&mut self.working_width)),
            ("bend_deg", "deg", Field::F(&mut self.bend_deg)),
            ("thickness", "m", Field::F(&mut self.thickness)),
            ("strip_width", "m", Field::F(&mut self.strip_width)),
            ("flange_radius", "m", Field::F(&mut self.flange_radius)),
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn l_blade_volume_and_reach() {
        for bend in [90.0, 60.0, 120.0] {
            let b = TillerBlade { bend_deg: bend, ..TillerBlade::default() };
            let m = b.mesh().unwrap();
            m.check_watertight().unwrap();
            let [p0, p1, p2] = b.centreline();
            let len = (p1[1] - p0[1]).abs() + (p2[0] - p1[0]).hypot(p2[1] - p1[1]);
            assert!((len - b.working_width - (p0[1] - p1[1])).abs() < 1e-15);
            let v = b.thickness * b.strip_width * len;
            assert!((m.volume() / v - 1.0).abs() < 1e-12, "bend {bend}: {} vs {v}", m.volume());
        }
        // L (90°): the tip's outer edge lies at z = −R.
        let m = TillerBlade::default().mesh().unwrap();
        let zmin = m.vertices.iter().map(|v| v[2]).fold(f64::INFINITY, f64::min);
        assert!((zmin + 0.195).abs() < 1e-15, "{zmin}");
    }
}
