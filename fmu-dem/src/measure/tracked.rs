//! Tracked particles (seed 000's seeds): the particle nearest a given position when tracking
//! starts (optionally only among the members of clumps of one shape, so a seed is found among
//! the soil), its position, its displacement from the start (x: horizontal along travel, y:
//! lateral, z: vertical) and its depth below the local soil surface, d = surface − z, where the
//! surface is the highest particle top (z + r) among the other particles (not the members of
//! its own clump) within a horizontal radius `column` of it (default 4 mean radii).

use serde::{Deserialize, Serialize};

use crate::particles::{Particles, NO_CLUMP};
use crate::Vec3;

/// One tracked particle.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Tracked {
    /// Name (the FMI output prefix `tracked.NAME`).
    pub name: String,
    /// Particle id.
    pub id: u32,
    /// Position when tracking started [m].
    pub initial: [f64; 3],
    /// Depth below the local surface when tracking started [m].
    pub initial_depth: f64,
}

/// State of a tracked particle now.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TrackedNow {
    /// Position [m] (NaN once the particle has left the domain).
    pub pos: [f64; 3],
    /// Displacement from the start [m].
    pub disp: [f64; 3],
    /// Depth below the local surface [m].
    pub depth: f64,
}

/// Id of the particle whose centre is nearest `x` (lowest id on ties); None without particles.
#[must_use]
pub fn nearest(p: &Particles, x: [f64; 3]) -> Option<u32> {
    let x = Vec3::from(x);
    (0..p.len()).map(|i| ((p.pos[i] - x).norm_squared(), p.id[i])).min_by(|a, b| a.0.total_cmp(&b.0)).map(|t| t.1)
}

/// Id of the particle nearest `x` among the storage indices with `keep(i)` (lowest id on ties);
/// None when none is kept.
#[must_use]
pub fn nearest_where(p: &Particles, x: [f64; 3], keep: impl Fn(usize) -> bool) -> Option<u32> {
    let x = Vec3::from(x);
    (0..p.len())
        .filter(|&i| keep(i))
        .map(|i| ((p.pos[i] - x).norm_squared(), p.id[i]))
        .min_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)))
        .map(|t| t.1)
}

/// Local surface height over storage index `i` [m], excluding `i` itself and the other members
/// of its clump (None: no neighbours).
#[must_use]
pub fn local_surface(p: &Particles, i: usize, column: f64) -> Option<f64> {
    let x = p.pos[i];
    let c2 = column * column;
    let own = p.clump[i];
    (0..p.len())
        .filter(|&k| k != i && (own == NO_CLUMP || p.clump[k] != own))
        .filter(|&k| (p.pos[k].x - x.x).powi(2) + (p.pos[k].y - x.y).powi(2) <= c2)
        .map(|k| p.pos[k].z + p.radius[k])
        .reduce(f64::max)
}

/// Default column radius: 4 mean radii [m].
#[must_use]
pub fn default_column(p: &Particles) -> f64 {
    if p.is_empty() {
        return 0.0;
    }
    4.0 * p.radius.iter().sum::<f64>() / p.len() as f64
}

impl Tracked {
    /// Start tracking particle `id` (must exist).
    #[must_use]
    pub fn start(p: &Particles, name: &str, id: u32, column: f64) -> Option<Self> {
        let i = p.id.binary_search(&id).ok()?;
        let depth = local_surface(p, i, column).map_or(0.0, |s| s - p.pos[i].z);
        Some(Self { name: name.into(), id, initial: p.pos[i].into(), initial_depth: depth })
    }

    /// Its state now.
    #[must_use]
    pub fn now(&self, p: &Particles, column: f64) -> TrackedNow {
        let Ok(i) = p.id.binary_search(&self.id) else {
            return TrackedNow { pos: [f64::NAN; 3], disp: [f64::NAN; 3], depth: f64::NAN };
        };
        let x = p.pos[i];
        let d = x - Vec3::from(self.initial);
        TrackedNow { pos: x.into(), disp: d.into(), depth: local_surface(p, i, column).map_or(0.0, |s| s - x.z) }
    }
}

/// Surface height over the point `xy` [m]: the highest particle top within horizontal radius
/// `column` (None: no particle there).
#[must_use]
pub fn local_surface_at(p: &Particles, xy: [f64; 2], column: f64) -> Option<f64> {
    let c2 = column * column;
    (0..p.len())
        .filter(|&k| (p.pos[k].x - xy[0]).powi(2) + (p.pos[k].y - xy[1]).powi(2) <= c2)
        .map(|k| p.pos[k].z + p.radius[k])
        .reduce(f64::max)
}
