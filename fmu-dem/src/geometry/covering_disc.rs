//! Concave covering disc (seed 000): a spherical-cap shell between the concentric spheres of
//! radius R (the concave face) and R + t, cut by the cylinder ρ ≤ D/2, axis = local y with the
//! concave side towards +y and the inner rim circle in the plane y = 0 (the reference point is
//! the rim centre). Its volume is V = (2π/3)·[((R+t)³ − ((R+t)² − a²)^{3/2}) − (R³ − (R² − a²)^{3/2})]
//! with a = D/2 (∫ 2πρ·(√((R+t)² − ρ²) − √(R² − ρ²)) dρ). The opening angle (angle between the
//! disc plane and the forward line x, about z) and the tilt (about x) may be given here or by the
//! tool pose: body = R_z(open) · R_x(tilt) · disc.
//!
//! Seed 000 gives the opening angle levels (50°, 60°, 70°) but not the disc's size; the default
//! diameter 0.36 m, concavity radius 0.5 m and thickness 4 mm are typical covering-disc values
//! (an assumption to replace by the drawing's).

use std::f64::consts::PI;

use nalgebra::{Rotation3, Vector3};
use serde::{Deserialize, Serialize};

use super::{check, positive, revolve, Field};
use crate::mesh::{MeshError, TriMesh};
use crate::Vec3;

/// Parameters of a concave covering disc.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CoveringDisc {
    /// Rim diameter D [m].
    #[serde(default = "d_diameter")]
    pub diameter: f64,
    /// Radius of the concave spherical face R [m] (> D/2).
    #[serde(default = "d_sphere_radius")]
    pub sphere_radius: f64,
    /// Shell thickness t [m].
    #[serde(default = "d_thickness")]
    pub thickness: f64,
    /// Opening angle between the disc plane and the forward direction, about z [deg].
    #[serde(default)]
    pub open_angle_deg: f64,
    /// Tilt of the disc about the forward axis x [deg].
    #[serde(default)]
    pub tilt_deg: f64,
    /// Segments around the axis [1].
    #[serde(default = "d_segments")]
    pub segments: usize,
    /// Points along each spherical arc of the profile [1].
    #[serde(default = "d_rings")]
    pub rings: usize,
}

fn d_diameter() -> f64 {
    0.36
}
fn d_sphere_radius() -> f64 {
    0.5
}
fn d_thickness() -> f64 {
    0.004
}
fn d_segments() -> usize {
    72
}
fn d_rings() -> usize {
    12
}

impl Default for CoveringDisc {
    fn default() -> Self {
        Self {
            diameter: d_diameter(),
            sphere_radius: d_sphere_radius(),
            thickness: d_thickness(),
            open_angle_deg: 0.0,
            tilt_deg: 0.0,
            segments: d_segments(),
            rings: d_rings(),
        }
    }
}

const NAME: &str = "covering_disc";

impl CoveringDisc {
    fn validate(&self) -> Result<(), MeshError> {
        positive(NAME, "diameter", self.diameter)?;
        positive(NAME, "thickness", self.thickness)?;
        check(NAME, "sphere_radius", self.sphere_radius, 0.5 * self.diameter * (1.0 + 1e-9), f64::MAX)?;
        check(NAME, "open_angle_deg", self.open_angle_deg, -180.0, 180.0)?;
        check(NAME, "tilt_deg", self.tilt_deg, -90.0, 90.0)?;
        check(NAME, "segments", self.segments as f64, 8.0, 4096.0)?;
        check(NAME, "rings", self.rings as f64, 2.0, 1024.0)
    }

    /// The profile polygon (ρ, y) [m] revolved about y.
    #[must_use]
    pub fn profile(&self) -> Vec<[f64; 2]> {
        let a = 0.5 * self.diameter;
        let (r, t) = (self.sphere_radius, self.thickness);
        let yc = (r * r - a * a).sqrt();
        let m = self.rings;
        let mut p = Vec::with_capacity(2 * m + 2);
        // Concave face from the axis out to the rim (polar angle 0 → asin(a/R)).
        let (phi_i, phi_o) = ((a / r).asin(), (a / (r + t)).asin());
        for k in 0..=m {
            let phi = phi_i * k as f64 / m as f64;
            p.push([r * phi.sin(), yc - r * phi.cos()]);
        }
        // Rim, then the convex face back to the axis.
        for k in (0..=m).rev() {
            let phi = phi_o * k as f64 / m as f64;
            p.push([(r + t) * phi.sin(), yc - (r + t) * phi.cos()]);
        }
        p[m][0] = a;
        p[m + 1][0] = a;
        p
    }

    /// Exact volume of the smooth shell [m³].
    #[must_use]
    pub fn exact_volume(&self) -> f64 {
        let a = 0.5 * self.diameter;
        let (r, s) = (self.sphere_radius, self.sphere_radius + self.thickness);
        2.0 * PI / 3.0 * ((s.powi(3) - (s * s - a * a).powf(1.5)) - (r.powi(3) - (r * r - a * a).powf(1.5)))
    }

    /// The mesh in the body frame.
    pub fn mesh(&self) -> Result<TriMesh, MeshError> {
        self.validate()?;
        let m = revolve(&self.profile(), self.segments, NAME)?;
        let rot = Rotation3::from_axis_angle(&Vector3::z_axis(), self.open_angle_deg.to_radians())
            * Rotation3::from_axis_angle(&Vector3::x_axis(), self.tilt_deg.to_radians());
        Ok(m.transformed(rot.matrix(), &Vec3::zeros()))
    }
}

impl CoveringDisc {
    /// The numeric parameters (name, unit, value) a design sweep may set.
    pub(crate) fn fields(&mut self) -> Vec<(&'static str, &'static str, Field<'_>)> {
        vec![
            ("diameter", "m", Field::F(&mut self.diameter)),
            ("sphere_radius", "m", Field::F(&mut self.sphere_radius)),
            ("thickness", "m", Field::F(&mut self.thickness)),
            ("open_angle_deg", "deg", Field::F(&mut self.open_angle_deg)),
            ("tilt_deg", "deg", Field::F(&mut self.tilt_deg)),
            ("segments", "1", Field::N(&mut self.segments)),
            ("rings", "1", Field::N(&mut self.rings)),
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::revolved_volume;

    #[test]
    fn shell_volume_and_closure() {
        let d = CoveringDisc { open_angle_deg: 60.0, tilt_deg: 10.0, ..CoveringDisc::default() };
        let m = d.mesh().unwrap();
        m.check_watertight().unwrap();
        // Exact for the tessellation (rotation keeps volume) …
        let v_tess = revolved_volume(&d.profile(), d.segments);
        assert!((m.volume() / v_tess - 1.0).abs() < 1e-12, "{} vs {v_tess}", m.volume());
        // … and within the tessellation error of the smooth shell (n = 72: 1 − k ≈ 1.3e-3).
        let rel = m.volume() / d.exact_volume() - 1.0;
        assert!(rel < 0.0 && rel > -2.5e-3, "{rel}");
        let fine = CoveringDisc { segments: 720, rings: 60, ..CoveringDisc::default() };
        let rel = fine.mesh().unwrap().volume() / fine.exact_volume() - 1.0;
        assert!(rel.abs() < 5e-5, "{rel}");
        // Area → 2πR·h (concave cap) + 2π(R+t)·h' (convex cap) + rim 2πa·(gap).
        let (a, r, t) = (0.18f64, 0.5f64, 0.004f64);
        let h = r - (r * r - a * a).sqrt();
        let ho = (r + t) - ((r + t).powi(2) - a * a).sqrt();
        let yc = (r * r - a * a).sqrt();
        let rim = ((r + t).powi(2) - a * a).sqrt() - yc;
        let area = 2.0 * PI * r * h + 2.0 * PI * (r + t) * ho + 2.0 * PI * a * rim;
        assert!((fine.mesh().unwrap().area() / area - 1.0).abs() < 1e-4);
        let e = CoveringDisc { sphere_radius: 0.1, ..CoveringDisc::default() }.mesh().unwrap_err().to_string();
        assert!(e.contains("covering_disc.sphere_radius"), "{e}");
    }
}
