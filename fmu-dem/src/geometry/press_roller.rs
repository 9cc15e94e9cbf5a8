//! Press grooving roller with ring protrusions (seed 001): a cylinder of radius R and width W
//! (axis = local y, centred on the reference point) carrying `count` circumferential ridges of
//! trapezoidal section (height H, base width b, top width b_t) at spacing s, centred on the
//! roller; the ridges press the seed furrows, so H sets the furrow depth. Smooth volume:
//! V = πR²W + count · 2π ∫₀ᴴ (R + u)(b − (b − b_t) u/H) du.
//!
//! Seed 001 gives the protrusion height (optimum 29 mm, levels 25–35 mm), the strip width 50 mm
//! (the default ridge top width) and the row spacing 225 mm (the default ridge spacing); the
//! roller diameter (0.30 m), width (0.45 m, two rows) and ridge base width (80 mm) are not
//! stated there and are assumptions.

use serde::{Deserialize, Serialize};

use super::{check, positive, revolve, Field};
use crate::mesh::{MeshError, TriMesh};

/// Parameters of a press grooving roller.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PressRoller {
    /// Roller diameter 2R without the protrusions [m].
    #[serde(default = "d_diameter")]
    pub diameter: f64,
    /// Roller width W along its axis [m].
    #[serde(default = "d_width")]
    pub width: f64,
    /// Protrusion height H [m].
    #[serde(default = "d_height")]
    pub protrusion_height: f64,
    /// Number of ring protrusions [1].
    #[serde(default = "d_count")]
    pub protrusion_count: usize,
    /// Axial spacing of the protrusions [m].
    #[serde(default = "d_spacing")]
    pub protrusion_spacing: f64,
    /// Protrusion width at the roller surface [m].
    #[serde(default = "d_base")]
    pub protrusion_base_width: f64,
    /// Protrusion width at its crest [m].
    #[serde(default = "d_top")]
    pub protrusion_top_width: f64,
    /// Segments around the axis [1].
    #[serde(default = "d_segments")]
    pub segments: usize,
}

fn d_diameter() -> f64 {
    0.30
}
fn d_width() -> f64 {
    0.45
}
fn d_height() -> f64 {
    0.029
}
fn d_count() -> usize {
    2
}
fn d_spacing() -> f64 {
    0.225
}
fn d_base() -> f64 {
    0.08
}
fn d_top() -> f64 {
    0.05
}
fn d_segments() -> usize {
    96
}

impl Default for PressRoller {
    fn default() -> Self {
        Self {
            diameter: d_diameter(),
            width: d_width(),
            protrusion_height: d_height(),
            protrusion_count: d_count(),
            protrusion_spacing: d_spacing(),
            protrusion_base_width: d_base(),
            protrusion_top_width: d_top(),
            segments: d_segments(),
        }
    }
}

const NAME: &str = "press_roller";

impl PressRoller {
    fn validate(&self) -> Result<(), MeshError> {
        positive(NAME, "diameter", self.diameter)?;
        positive(NAME, "width", self.width)?;
        check(NAME, "protrusion_height", self.protrusion_height, 0.0, self.diameter)?;
        check(NAME, "protrusion_count", self.protrusion_count as f64, 0.0, 1000.0)?;
        positive(NAME, "protrusion_base_width", self.protrusion_base_width)?;
        check(NAME, "protrusion_top_width", self.protrusion_top_width, 0.0, self.protrusion_base_width)?;
        check(NAME, "segments", self.segments as f64, 8.0, 4096.0)?;
        let n = self.protrusion_count as f64;
        if self.protrusion_count > 0 {
            // Ridges must not overlap each other nor the roller ends.
            check(
                NAME,
                "protrusion_spacing",
                self.protrusion_spacing,
                if n > 1.0 { self.protrusion_base_width } else { 0.0 },
                f64::MAX,
            )?;
            let span = (n - 1.0) * self.protrusion_spacing + self.protrusion_base_width;
            check(NAME, "width", self.width, span, f64::MAX)?;
        }
        Ok(())
    }

    /// The profile polygon (ρ, y) [m] revolved about y.
    #[must_use]
    pub fn profile(&self) -> Vec<[f64; 2]> {
        let r = 0.5 * self.diameter;
        let (hw, h) = (0.5 * self.width, self.protrusion_height);
        let (b, bt) = (0.5 * self.protrusion_base_width, 0.5 * self.protrusion_top_width);
        let n = self.protrusion_count;
        let mut p = vec![[0.0, -hw], [r, -hw]];
        for k in 0..n {
            let yc = (k as f64 - 0.5 * (n as f64 - 1.0)) * self.protrusion_spacing;
            if h > 0.0 {
                for q in [[r, yc - b], [r + h, yc - bt], [r + h, yc + bt], [r, yc + b]] {
                    if p.last() != Some(&q) {
                        p.push(q);
                    }
                }
            }
        }
        for q in [[r, hw], [0.0, hw]] {
            if p.last() != Some(&q) {
                p.push(q);
            }
        }
        // A zero top width makes a triangular ridge: drop the repeated crest point.
        p.dedup();
        p
    }

    /// The mesh in the body frame.
    pub fn mesh(&self) -> Result<TriMesh, MeshError> {
        self.validate()?;
        revolve(&self.profile(), self.segments, NAME)
    }
}

impl PressRoller {
    /// The numeric parameters (name, unit, value) a design sweep may set.
    pub(crate) fn fields(&mut self) -> Vec<(&'static str, &'static str, Field<'_>)> {
        vec![
            ("diameter", "m", Field::F(&mut self.diameter)),
            ("width", "m", Field::F(&mut self.width)),
            ("protrusion_height", "m", Field::F(&mut self.protrusion_height)),
            ("protrusion_count", "1", Field::N(&mut self.protrusion_count)),
            ("protrusion_spacing", "m", Field::F(&mut self.protrusion_spacing)),
            ("protrusion_base_width", "m", Field::F(&mut self.protrusion_base_width)),
            ("protrusion_top_width", "m", Field::F(&mut self.protrusion_top_width)),
            ("segments", "1", Field::N(&mut self.segments)),
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn roller_volume_against_the_closed_form() {
        let p = PressRoller::default();
        let m = p.mesh().unwrap();
        m.check_watertight().unwrap();
        let (r, w, h) = (0.15, 0.45, 0.029);
        let (b, bt) = (0.08, 0.05);
        let ring = 2.0 * PI * (r * (b * h - (b - bt) * h / 2.0) + (b * h * h / 2.0 - (b - bt) * h * h / 3.0));
        let smooth = PI * r * r * w + 2.0 * ring;
        let n = p.segments as f64;
        let k = n * (2.0 * PI / n).sin() / (2.0 * PI);
        assert!((m.volume() / (k * smooth) - 1.0).abs() < 1e-12, "{} vs {}", m.volume(), k * smooth);
        // The protrusion crest reaches R + H.
        let rmax = m.vertices.iter().map(|v| v[0].hypot(v[2])).fold(0.0, f64::max);
        assert!((rmax - (r + h)).abs() < 1e-15);
        let e = PressRoller { protrusion_count: 9, ..PressRoller::default() }.mesh().unwrap_err().to_string();
        assert!(e.contains("press_roller.width"), "{e}");
    }
}
