//! Furrows in a bed, along a straight line in the xy plane from `start` to `end`: cut (remove
//! every particle whose centre lies above the furrow bottom inside the cross-section profile,
//! V or trapezoid of given depth and top width, measured down from the surface height) or
//! built as two ridges of heaped soil on both sides of the line (seed 000 §2.1: two ridges
//! 150 mm wide and 60 mm high, 50 mm apart; in EDEM they were poured by two box factories,
//! §2.2.2), here two box factories over the ridge footprints pouring the soil mass of a
//! rectangular ridge of the given height at packing fraction 0.6, which settles
//! into a heap. A whole clump goes when its centre of mass is inside the cut.
//!
//! Cut profile: with lateral distance y from the line, the bottom lies at
//! z = surface − d(y), d(y) = depth (1 − 2|y|/w) for a V (top width w), and for a trapezoid
//! (bottom width b) d = depth for |y| ≤ b/2 and depth (w/2 − |y|)/((w − b)/2) up to w/2.

use serde::{Deserialize, Serialize};

use crate::error::DemError;
use crate::factory::{FactorySpec, Region};
use crate::material::MaterialId;
use crate::particles::NO_CLUMP;
use crate::size_dist::SizeDistribution;
use crate::world::World;
use crate::Vec3;

/// Packing fraction assumed for the soil mass of a ridge [1].
const RIDGE_PACKING: f64 = 0.6;

/// Cross-section of a furrow.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum FurrowProfile {
    /// V-shaped cut.
    V {
        /// Depth below the surface [m].
        depth: f64,
        /// Width at the surface [m].
        top_width: f64,
    },
    /// Trapezoidal cut.
    Trapezoid {
        /// Depth [m].
        depth: f64,
        /// Width at the surface [m].
        top_width: f64,
        /// Width at the bottom [m] (≤ top width).
        bottom_width: f64,
    },
    /// Two ridges built on the surface, one each side of the line (seed 000).
    Ridges {
        /// Ridge height [m].
        height: f64,
        /// Width of each ridge [m].
        width: f64,
        /// Lateral distance between the ridges [m].
        gap: f64,
    },
}

/// A furrow (`[[furrows]]`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FurrowSpec {
    /// Start of the centre line (x, y) [m].
    pub start: [f64; 2],
    /// End of the centre line (x, y) [m].
    pub end: [f64; 2],
    /// Surface height the profile is measured from [m] (none: the bed surface; ridges need it
    /// when the bed is not yet settled).
    #[serde(default)]
    pub surface_z: Option<f64>,
    /// The profile.
    pub profile: FurrowProfile,
}

impl FurrowSpec {
    /// Check the values; `field` prefixes errors.
    pub fn validate(&self, field: &str) -> Result<(), DemError> {
        if !self.start.iter().chain(&self.end).all(|v| v.is_finite()) {
            return Err(DemError::config(format!("{field}.start/end"), "must be finite"));
        }
        let d = Vec3::new(self.end[0] - self.start[0], self.end[1] - self.start[1], 0.0);
        if d.norm() <= 0.0 {
            return Err(DemError::config(format!("{field}.end"), "must differ from start"));
        }
        let pos = |name: &str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(DemError::param(format!("{field}.profile.{name}"), v, "must be finite and > 0 m"))
            }
        };
        match self.profile {
            FurrowProfile::V { depth, top_width } => {
                pos("depth", depth)?;
                pos("top_width", top_width)?;
            }
            FurrowProfile::Trapezoid { depth, top_width, bottom_width } => {
                pos("depth", depth)?;
                pos("top_width", top_width)?;
                if !(bottom_width.is_finite() && bottom_width >= 0.0 && bottom_width < top_width) {
                    return Err(DemError::param(
                        format!("{field}.profile.bottom_width"),
                        bottom_width,
                        "must be in [0, top_width)",
                    ));
                }
            }
            FurrowProfile::Ridges { height, width, gap } => {
                pos("height", height)?;
                pos("width", width)?;
                if !(gap.is_finite() && gap >= 0.0) {
                    return Err(DemError::param(format!("{field}.profile.gap"), gap, "must be finite and >= 0 m"));
                }
                if d.x != 0.0 && d.y != 0.0 {
                    return Err(DemError::config(
                        format!("{field}.end"),
                        "ridges are poured by axis-aligned box factories: the line must run along x or y",
                    ));
                }
                if self.surface_z.is_none() {
                    return Err(DemError::config(format!("{field}.surface_z"), "ridges need the surface height"));
                }
            }
        }
        Ok(())
    }

    /// Depth of the cut bottom below the surface at lateral distance `y` [m] (None: outside).
    #[must_use]
    pub fn cut_depth(&self, y: f64) -> Option<f64> {
        let y = y.abs();
        match self.profile {
            FurrowProfile::V { depth, top_width } => {
                (y <= 0.5 * top_width).then(|| depth * (1.0 - 2.0 * y / top_width))
            }
            FurrowProfile::Trapezoid { depth, top_width, bottom_width } => {
                let (t, b) = (0.5 * top_width, 0.5 * bottom_width);
                if y <= b {
                    Some(depth)
                } else if y <= t {
                    Some(depth * (t - y) / (t - b))
                } else {
                    None
                }
            }
            FurrowProfile::Ridges { .. } => None,
        }
    }

    /// (along-line coordinate, lateral distance) of `x` [m].
    fn line_coords(&self, x: &Vec3) -> (f64, f64, f64) {
        let a = Vec3::new(self.start[0], self.start[1], 0.0);
        let d = Vec3::new(self.end[0] - self.start[0], self.end[1] - self.start[1], 0.0);
        let len = d.norm();
        let t = d / len;
        let r = Vec3::new(x.x, x.y, 0.0) - a;
        (r.dot(&t), t.x * r.y - t.y * r.x, len)
    }

    /// The two box factories of a ridge profile pouring soil of `radius` [m] and `density`
    /// [kg/m³] (none for cut profiles).
    #[must_use]
    pub fn ridge_factories(&self, name: &str, radius: f64, density: f64, material: MaterialId) -> Vec<FactorySpec> {
        let FurrowProfile::Ridges { height, width, gap } = self.profile else { return Vec::new() };
        let z0 = self.surface_z.unwrap_or(0.0);
        let (x0, x1) = (self.start[0].min(self.end[0]), self.start[0].max(self.end[0]));
        let (y0, y1) = (self.start[1].min(self.end[1]), self.start[1].max(self.end[1]));
        let along_x = self.end[1] == self.start[1];
        let len = if along_x { x1 - x0 } else { y1 - y0 };
        let mass = RIDGE_PACKING * width * height * len * density;
        // Pour from a box twice the ridge height (a random insertion is looser than the heap).
        let (zl, zh) = (z0 + radius, z0 + radius + 2.0 * height + 2.0 * radius);
        [-1.0, 1.0]
            .iter()
            .enumerate()
            .map(|(k, side)| {
                let (l0, l1) = (0.5 * gap, 0.5 * gap + width);
                let region = if along_x {
                    let c = y0;
                    let (a, b) = if *side < 0.0 { (c - l1, c - l0) } else { (c + l0, c + l1) };
                    Region::Box { min: [x0, a, zl], max: [x1, b, zh] }
                } else {
                    let c = x0;
                    let (a, b) = if *side < 0.0 { (c - l1, c - l0) } else { (c + l0, c + l1) };
                    Region::Box { min: [a, y0, zl], max: [b, y1, zh] }
                };
                let mut f = FactorySpec::spheres(&format!("{name}_ridge{k}"), region, radius, 1, material);
                f.count = None;
                f.mass = Some(mass);
                f.size = SizeDistribution::Fixed { value: radius };
                f.seed = 1000 + k as u64;
                f
            })
            .collect()
    }
}

impl World {
    /// Cut furrow `f` into the bed: remove every free sphere whose centre, and every clump whose
    /// centre of mass, lies above the furrow bottom within the profile; returns how many bodies
    /// were removed. Ridges are not cut (use [`FurrowSpec::ridge_factories`]).
    pub fn cut_furrow(&mut self, f: &FurrowSpec) -> Result<usize, DemError> {
        f.validate("furrow")?;
        if matches!(f.profile, FurrowProfile::Ridges { .. }) {
            return Ok(0);
        }
        let surface = match f.surface_z {
            Some(z) => z,
            None => self.bed_surface_z().ok_or_else(|| DemError::config("furrow.surface_z", "the bed is empty"))?,
        };
        let inside = |x: &Vec3| {
            let (s, y, len) = f.line_coords(x);
            (0.0..=len).contains(&s) && f.cut_depth(y).is_some_and(|d| x.z > surface - d)
        };
        let keep_clump: Vec<bool> = (0..self.clumps.len()).map(|c| !inside(&self.clumps.pos[c])).collect();
        let p = &self.particles;
        let keep: Vec<bool> = (0..p.len())
            .map(|i| match p.clump[i] {
                NO_CLUMP => !inside(&p.pos[i]),
                c => keep_clump[c as usize],
            })
            .collect();
        let free_gone = (0..p.len()).filter(|&i| p.clump[i] == NO_CLUMP && !keep[i]).count();
        let clumps_gone = keep_clump.iter().filter(|k| !**k).count();
        if free_gone + clumps_gone > 0 {
            self.clumps.retain(&mut self.particles, &keep_clump, &keep);
            self.neighbours.invalidate();
        }
        Ok(free_gone + clumps_gone)
    }
}
