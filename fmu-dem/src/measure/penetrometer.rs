//! Virtual penetrometer (seeds 001, 002): a rigid probe, axis vertical, pushed down at constant
//! speed v from just above the local soil surface on a copy of the world (the run itself is not
//! disturbed); all sampling points are probed at the same time, so keep them more than a few
//! diameters apart. Two tips (`tip`):
//! - `"cone"`: the cone penetrometer of ASABE S313.3 as a triangle mesh
//!   (`geometry::PenetrometerCone`): included angle `cone_angle_deg` (30°), base diameter D
//!   (default 20.27 mm, base area 323 mm²; the small cone is 12.83 mm, 130 mm²) on a shaft of
//!   diameter `shaft_diameter` (default 0.783 D, ASABE's 15.88 mm for the large cone). The depth
//!   is that of the cone base below the surface (ASAE EP542: readings at the base), so the tip
//!   runs h = (D/2)/tan(15°) = 1.87 D deeper.
//! - `"flat"` (default, the earlier probe): a flat-ended cylinder of diameter D; depth = tip
//!   depth.
//! The resistance is the vertical contact force on the probe averaged over each depth increment,
//! divided by the base area: q = F_z / (π D²/4) [Pa] (tip plus shaft friction, as a cone
//! penetrometer reads), against depth below the local bed surface at the start
//! (`tracked::bed_surface_at`: particles thrown above the bed do not count). Seeds 001 and 002
//! name a cone penetrometer (TJS-100) without its cone, hence the ASABE cone. The push speed should
//! stay slow against the particles' rebound (the ASABE rate is 0.03 m/s; faster pushes add inertia
//! to q). The coefficient of variation of compaction (CVSC, seed 002) is the CV (sample standard
//! deviation) of q at `cvsc_depth` over the sampling points.
//! The world's own tools are held still in the copy while the probe is pushed.
//! A rigid probe driven at constant speed cannot squeeze grains against the rigid floor (the
//! force would grow without bound and the particles blow up), so each point must leave at least
//! `FLOOR_CLEARANCE` (2) largest particle diameters between the deepest tip and the container
//! floor; a point that does not is refused, naming the depths.

use serde::{Deserialize, Serialize};

use super::zones::mean_cv;
use crate::error::DemError;
use crate::geometry::PenetrometerCone;
use crate::measure::tracked::bed_surface_at;
use crate::tool::{Tool, ToolShape};
use crate::world::World;

/// Least room between the deepest tip and the container floor, in largest particle diameters.
pub(crate) const FLOOR_CLEARANCE: f64 = 2.0;

/// The `[measure.penetrometer]` table.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PenetrometerSpec {
    /// Sampling points (x, y) [m].
    pub points: Vec<[f64; 2]>,
    /// Probe tip: `"flat"` (default) or `"cone"` (ASABE S313).
    #[serde(default)]
    pub tip: Tip,
    /// Probe (cone) base diameter D [m] (default 20.27 mm, the ASABE cone of 323 mm²).
    #[serde(default = "d_diameter")]
    pub base_diameter: f64,
    /// Included angle of the cone [deg] (ASABE S313: 30°).
    #[serde(default = "d_angle")]
    pub cone_angle_deg: f64,
    /// Shaft diameter above the cone [m], at most D (default 0.783 D, ASABE's 15.88 mm for
    /// the 20.27 mm cone).
    #[serde(default)]
    pub shaft_diameter: Option<f64>,
    /// Deepest tip depth [m].
    #[serde(default = "d_depth")]
    pub max_depth: f64,
    /// Depth increment of the reading [m].
    #[serde(default = "d_step")]
    pub depth_step: f64,
    /// Push speed [m/s].
    #[serde(default = "d_speed")]
    pub speed: f64,
    /// Depth of the CVSC reading [m] (seed 002: 0.05).
    #[serde(default = "d_cvsc")]
    pub cvsc_depth: f64,
    /// Simulation time of the measurement [s] (default: at the end of initialization).
    #[serde(default)]
    pub time: Option<f64>,
}

/// The probe's tip.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Tip {
    /// Flat-ended cylinder of the base diameter.
    #[default]
    Flat,
    /// ASABE S313 cone on a shaft (a triangle mesh).
    Cone,
}

/// Default shaft diameter / base diameter: ASABE S313's 15.88 mm shaft of the 20.27 mm cone.
pub(crate) const SHAFT_RATIO: f64 = 15.88 / 20.27;

fn d_diameter() -> f64 {
    crate::geometry::penetrometer_cone::ASABE_LARGE_BASE_DIAMETER
}
fn d_angle() -> f64 {
    crate::geometry::penetrometer_cone::ASABE_INCLUDED_ANGLE_DEG
}
fn d_depth() -> f64 {
    0.06
}
fn d_step() -> f64 {
    0.005
}
fn d_speed() -> f64 {
    0.1
}
fn d_cvsc() -> f64 {
    0.05
}

impl PenetrometerSpec {
    /// Check ranges; errors name `measure.penetrometer.FIELD`.
    pub fn validate(&self) -> Result<(), DemError> {
        let f = |k: &str| format!("measure.penetrometer.{k}");
        if self.points.is_empty() || !self.points.iter().flatten().all(|v| v.is_finite()) {
            return Err(DemError::config(f("points"), "needs at least one finite [x, y] point"));
        }
        for (k, v) in [
            ("base_diameter", self.base_diameter),
            ("max_depth", self.max_depth),
            ("depth_step", self.depth_step),
            ("speed", self.speed),
            ("cvsc_depth", self.cvsc_depth),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(DemError::param(f(k), v, "must be finite and > 0"));
            }
        }
        if !(self.cone_angle_deg.is_finite() && self.cone_angle_deg >= 1.0 && self.cone_angle_deg <= 170.0) {
            return Err(DemError::param(f("cone_angle_deg"), self.cone_angle_deg, "must be within [1, 170] deg"));
        }
        if let Some(d) = self.shaft_diameter {
            if !(d.is_finite() && d > 0.0 && d <= self.base_diameter) {
                return Err(DemError::param(f("shaft_diameter"), d, "must be > 0 and at most base_diameter"));
            }
        }
        if self.depth_step > self.max_depth || self.cvsc_depth > self.max_depth {
            return Err(DemError::config(f("max_depth"), "must be at least depth_step and cvsc_depth"));
        }
        if let Some(t) = self.time {
            if !(t.is_finite() && t >= 0.0) {
                return Err(DemError::param(f("time"), t, "must be finite and >= 0 s"));
            }
        }
        Ok(())
    }

    /// The cone of a `tip = "cone"` probe (shaft length `shaft_length` [m]).
    #[must_use]
    pub fn cone(&self, shaft_length: f64) -> PenetrometerCone {
        PenetrometerCone {
            base_diameter: self.base_diameter,
            included_angle_deg: self.cone_angle_deg,
            shaft_diameter: self.shaft_diameter.unwrap_or(SHAFT_RATIO * self.base_diameter),
            shaft_length,
            ..PenetrometerCone::default()
        }
    }

    /// How far the tip runs below the reading depth [m]: the cone height for the cone, 0 for
    /// the flat tip.
    #[must_use]
    pub fn tip_below_depth(&self) -> f64 {
        match self.tip {
            Tip::Flat => 0.0,
            Tip::Cone => self.cone(1.0).cone_height(),
        }
    }
}

/// Resistance against depth at one sampling point.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PenetrationCurve {
    /// Sampling point (x, y) [m].
    pub point: [f64; 2],
    /// Local surface height at the start [m].
    pub surface: f64,
    /// Tip depths below the surface [m].
    pub depth: Vec<f64>,
    /// Resistance at each depth [Pa].
    pub resistance: Vec<f64>,
}

impl PenetrationCurve {
    /// Resistance at depth `d` [m], linear between readings (0 above the first).
    #[must_use]
    pub fn at(&self, d: f64) -> f64 {
        let k = self.depth.partition_point(|&x| x < d);
        if k == 0 {
            return if self.depth.first() == Some(&d) { self.resistance[0] } else { 0.0 };
        }
        if k == self.depth.len() {
            return *self.resistance.last().unwrap_or(&0.0);
        }
        let (d0, d1) = (self.depth[k - 1], self.depth[k]);
        let (q0, q1) = (self.resistance[k - 1], self.resistance[k]);
        q0 + (q1 - q0) * (d - d0) / (d1 - d0)
    }
}

/// Result of a penetrometer measurement.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Penetration {
    /// One curve per sampling point.
    pub curves: Vec<PenetrationCurve>,
    /// Mean resistance at `cvsc_depth` [Pa].
    pub mean: f64,
    /// CVSC: coefficient of variation of the resistance at `cvsc_depth` over the points [%].
    pub cvsc: f64,
    /// Simulation time of the measurement [s].
    pub time: f64,
}

/// Probe every point of `spec` on a copy of `world`. The probes use the world's `tool`
/// material (a scenario world has it).
pub fn measure(world: &World, spec: &PenetrometerSpec) -> Result<Penetration, DemError> {
    spec.validate()?;
    let mut w = world.clone();
    // The machine's own tools stand still in the copy (otherwise they would drive on with their
    // last velocities, e.g. a wheel into the bin's end wall, while the probe is pushed).
    for t in 0..w.tools.len() {
        let (pos, quat) = (w.tools[t].position(), w.tools[t].quaternion());
        w.set_tool_motion(t, pos, quat, [0.0; 3], [0.0; 3])?;
    }
    let mat = w
        .materials
        .find("tool")
        .ok_or_else(|| DemError::config("measure.penetrometer", "the world has no `tool` material for the probe"))?;
    let radius = 0.5 * spec.base_diameter;
    let below = spec.tip_below_depth();
    let gap = 0.1 * radius;
    // Rotation by +90° about x turns the probe axis (local y) to z.
    let s = std::f64::consts::FRAC_1_SQRT_2;
    let quat = [s, s, 0.0, 0.0];
    let column = 2.0 * radius;
    let mut first = Vec::new();
    let mut surfaces = Vec::new();
    // Largest particle diameter [m], for the floor clearance.
    let dmax = 2.0 * w.particles.radius.iter().copied().fold(0.0, f64::max);
    for (k, pt) in spec.points.iter().enumerate() {
        let surface = bed_surface_at(&w.particles, *pt, column).ok_or_else(|| {
            DemError::config("measure.penetrometer.points", format!("no particles under point {k} {pt:?}"))
        })?;
        if let Some(c) = w.container {
            let room = surface - spec.max_depth - below - c.min[2];
            if room < FLOOR_CLEARANCE * dmax {
                return Err(DemError::config(
                    "measure.penetrometer.max_depth",
                    format!(
                        "point {k} {pt:?}: the tip would stop {:.1} mm above the floor (surface {:.1} mm over it, \
                         max_depth {:.1} mm, tip {:.1} mm below that), less than {FLOOR_CLEARANCE} particle \
                         diameters ({:.1} mm): the probe would jam grains against the floor; deepen the bed or \
                         reduce max_depth",
                        1e3 * room,
                        1e3 * (surface - c.min[2]),
                        1e3 * spec.max_depth,
                        1e3 * below,
                        1e3 * FLOOR_CLEARANCE * dmax
                    ),
                ));
            }
        }
        let (shape, pos) = match spec.tip {
            Tip::Flat => {
                let half = 0.5 * spec.max_depth + spec.base_diameter;
                (ToolShape::Cylinder { radius, half_length: half }, [pt[0], pt[1], surface + gap + half])
            }
            // Reference point at the tip; the shaft stands out of the bed at the deepest reading.
            Tip::Cone => (
                ToolShape::PenetrometerCone(spec.cone(spec.max_depth + 2.0 * spec.base_diameter)),
                [pt[0], pt[1], surface + gap],
            ),
        };
        w.tools.push(Tool::new(&format!("penetrometer_{k}"), shape, mat, pos, quat)?);
        first.push(w.tools.len() - 1);
        surfaces.push(surface);
    }
    w.neighbours.invalidate();
    for &t in &first {
        let pos = w.tools[t].position();
        w.set_tool_motion(t, pos, quat, [0.0, 0.0, -spec.speed], [0.0; 3])?;
    }
    let area = std::f64::consts::PI * radius * radius;
    let mut curves: Vec<PenetrationCurve> = spec
        .points
        .iter()
        .zip(&surfaces)
        .map(|(&point, &surface)| PenetrationCurve { point, surface, depth: Vec::new(), resistance: Vec::new() })
        .collect();
    // Approach the surface (the cone: until its base reaches it), then read every depth step.
    w.advance((gap + below) / spec.speed)?;
    let n = (spec.max_depth / spec.depth_step).round().max(1.0) as usize;
    for k in 1..=n {
        w.advance(spec.depth_step / spec.speed)?;
        for (c, &t) in curves.iter_mut().zip(&first) {
            c.depth.push(k as f64 * spec.depth_step);
            c.resistance.push(w.tools[t].loads().force_avg[2] / area);
        }
    }
    let at: Vec<f64> = curves.iter().map(|c| c.at(spec.cvsc_depth)).collect();
    let (mean, cvsc) = mean_cv(&at);
    Ok(Penetration { curves, mean, cvsc, time: world.time() })
}
