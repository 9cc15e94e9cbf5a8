//! Tracked particles (seed 000's seeds): the particle nearest a given position when tracking
//! starts (optionally only among the members of clumps of one shape, so a seed is found among
//! the soil), its position, its displacement from the start (x: horizontal along travel, y:
//! lateral, z: vertical) and its depth below the local soil surface, d = surface − z, where the
//! surface is the highest particle top (z + r) among the other particles (not the members of
//! its own clump) within a horizontal radius `column` of it (default 4 mean radii) that has
//! support below it (`bed_surface_at`: soil thrown into the air above a seed does not bury it). A particle
//! outside the bed's footprint (thrown over the bin's side, still inside the removal margin) has
//! no depth: NaN, as a removed one, so a seed sliding down the outside of the bin is not counted
//! as buried.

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

/// Local surface height over storage index `i` [m]: the bed's surface ([`bed_surface_at`]'s
/// rule: a top counts when it has support below it, so soil in the air over the particle does not
/// make it deeper) in the column of radius `column` around it, without `i` itself and the other
/// members of its clump (None: no neighbours).
#[must_use]
pub fn local_surface(p: &Particles, i: usize, column: f64) -> Option<f64> {
    let x = p.pos[i];
    let own = p.clump[i];
    supported_top(p, [x.x, x.y], column, largest_radius(p), |k| k != i && (own == NO_CLUMP || p.clump[k] != own))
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

    /// Its state now; `footprint` `[xmin, ymin, xmax, ymax]` [m] is the bed's (the depth is
    /// NaN outside it).
    #[must_use]
    pub fn now(&self, p: &Particles, column: f64, footprint: [f64; 4]) -> TrackedNow {
        let Ok(i) = p.id.binary_search(&self.id) else {
            return TrackedNow { pos: [f64::NAN; 3], disp: [f64::NAN; 3], depth: f64::NAN };
        };
        let x = p.pos[i];
        let d = x - Vec3::from(self.initial);
        let inside = (footprint[0]..=footprint[2]).contains(&x.x) && (footprint[1]..=footprint[3]).contains(&x.y);
        let depth = if inside { local_surface(p, i, column).map_or(0.0, |s| s - x.z) } else { f64::NAN };
        TrackedNow { pos: x.into(), disp: d.into(), depth }
    }
}

/// Seeding depth over the tracked particles (seed 001 §2.5: B̄ = Σ Bᵢ / N, qualified rate
/// Q = n / N with n the particles whose depth lies in `band` = [lo, hi] [m], the agronomic
/// 25 ± 5 mm): (mean depth [m], sample standard deviation [m], Q [%]). A particle that left the
/// domain or the bed's footprint (NaN depth) counts in N, never in n, and is left out of the
/// mean and deviation; with no finite depth the mean and deviation are NaN.
#[must_use]
pub fn depth_summary(depths: &[f64], band: [f64; 2]) -> (f64, f64, f64) {
    let finite: Vec<f64> = depths.iter().copied().filter(|d| d.is_finite()).collect();
    let n = finite.len();
    let mean = if n == 0 { f64::NAN } else { finite.iter().sum::<f64>() / n as f64 };
    let std = match n {
        0 => f64::NAN,
        1 => 0.0,
        _ => (finite.iter().map(|d| (d - mean).powi(2)).sum::<f64>() / (n - 1) as f64).sqrt(),
    };
    let qualified = finite.iter().filter(|d| **d >= band[0] && **d <= band[1]).count();
    let q = if depths.is_empty() { 0.0 } else { 100.0 * qualified as f64 / depths.len() as f64 };
    (mean, std, q)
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

/// Particles a bed particle needs within `SUPPORT_SPAN` (2) of its own diameter below its top,
/// in its column widened to at least `SUPPORT_SPAN` of the largest diameter, for
/// [`bed_surface_at`].
const SUPPORT_COUNT: usize = 3;
/// Depth below a particle's top, in its diameters, searched for support.
const SUPPORT_SPAN: f64 = 2.0;

/// Height of the bed's surface in the vertical column of radius `column` [m] around `xy` [m]:
/// the highest particle top of the column with at least `SUPPORT_COUNT` (3) other particles whose
/// tops lie within `SUPPORT_SPAN` (2) of its diameter below it (counted in the column widened to
/// at least 2 of the largest diameters), so that particles thrown into the
/// air or lying loose far above the bed (a tool's spray) do not count as the surface. A particle
/// resting on the bed counts. `None` without particles in the column; the highest top when no
/// particle has that support.
#[must_use]
pub fn bed_surface_at(p: &Particles, xy: [f64; 2], column: f64) -> Option<f64> {
    supported_top(p, xy, column, largest_radius(p), |_| true)
}

/// [`bed_surface_at`] at each of `points` [m] (the largest radius found once for all).
#[must_use]
pub fn bed_surfaces_at(p: &Particles, points: &[[f64; 2]], column: f64) -> Vec<Option<f64>> {
    let r_max = largest_radius(p);
    points.iter().map(|&xy| supported_top(p, xy, column, r_max, |_| true)).collect()
}

/// Largest particle radius [m] (0 without particles).
fn largest_radius(p: &Particles) -> f64 {
    p.radius.iter().copied().fold(0.0, f64::max)
}

/// [`bed_surface_at`] over the particles `k` with `keep(k)`. The candidate tops are those of
/// the column; their support is counted in a column at least [`SUPPORT_SPAN`] of the largest
/// diameter wide, so that a narrow column (a probe's, or 1.5 radii around a seed) holding too few
/// particles to support its own top does not read the surface below the true one.
/// `r_max` is the largest particle radius [m].
fn supported_top(p: &Particles, xy: [f64; 2], column: f64, r_max: f64, keep: impl Fn(usize) -> bool) -> Option<f64> {
    let reach = column.max(SUPPORT_SPAN * 2.0 * r_max);
    let (c2, reach2) = (column * column, reach * reach);
    // (top [m], diameter [m], in the column)
    let mut tops: Vec<(f64, f64, bool)> = (0..p.len())
        .filter(|&k| keep(k))
        .filter_map(|k| {
            let h2 = (p.pos[k].x - xy[0]).powi(2) + (p.pos[k].y - xy[1]).powi(2);
            (h2 <= reach2).then(|| (p.pos[k].z + p.radius[k], 2.0 * p.radius[k], h2 <= c2))
        })
        .collect();
    tops.sort_by(|a, b| b.0.total_cmp(&a.0));
    let highest = tops.iter().find(|t| t.2)?.0;
    let supported = (0..tops.len()).filter(|&k| tops[k].2).find(|&k| {
        let (top, d, _) = tops[k];
        tops[k + 1..].iter().take_while(|t| t.0 >= top - SUPPORT_SPAN * d).count() >= SUPPORT_COUNT
    });
    Some(supported.map_or(highest, |k| tops[k].0))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::material::MaterialId;
    use crate::particles::ParticleSpec;

    /// Radius of the test beds' spheres [m].
    const R: f64 = 0.002;

    /// A sphere of radius [`R`] at rest at `x`, with the next id.
    fn add(p: &mut Particles, x: [f64; 3]) -> u32 {
        let id = p.len() as u32;
        p.push(id, &ParticleSpec::at_rest(x, R, MaterialId(0)), 2500.0);
        id
    }

    /// Three layers of 7 × 7 spheres of 4 mm on a 4 mm grid, centres z = 0.016–0.024 m (tops at
    /// 0.026 m).
    fn layered_bed() -> Particles {
        let mut p = Particles::default();
        for layer in 0..3 {
            for i in -3..=3 {
                for j in -3..=3 {
                    add(&mut p, [0.004 * f64::from(i), 0.004 * f64::from(j), 0.016 + 0.004 * f64::from(layer)]);
                }
            }
        }
        p
    }

    #[test]
    fn a_tracked_particle_outside_the_footprint_has_no_depth() {
        // A row of spheres in a bin 0..0.1 m; the seed sits under them, then outside the bin's
        // side (y = 0.105 m, beside the wall), as when thrown over it.
        let r = 0.002;
        let mut p = Particles::default();
        for k in 0..5 {
            p.push(k, &ParticleSpec::at_rest([0.09 + 0.002 * k as f64, 0.098, 0.02], r, MaterialId(0)), 2500.0);
        }
        p.push(9, &ParticleSpec::at_rest([0.094, 0.098, 0.01], r, MaterialId(0)), 2500.0);
        let bin = [0.0, 0.0, 0.1, 0.1];
        let t = Tracked::start(&p, "seed", 9, 0.008).unwrap();
        let inside = t.now(&p, 0.008, bin);
        assert!((inside.depth - (0.022 - 0.01)).abs() < 1e-12, "{}", inside.depth);
        p.pos[5].y = 0.105;
        let outside = t.now(&p, 0.008, bin);
        assert!(outside.depth.is_nan(), "{}", outside.depth);
        assert_eq!(outside.pos, [0.094, 0.105, 0.01], "the position is still reported");
        let (m, _, q) = depth_summary(&[inside.depth, outside.depth], [0.0, 0.05]);
        assert_eq!((m, q), (inside.depth, 50.0), "counted in N, not in the mean");
    }

    #[test]
    fn bed_surface_ignores_particles_in_the_air_above_the_bed() {
        // The layered bed, one sphere resting on it, and two thrown 0.08 and 0.15 m above it.
        let mut p = layered_bed();
        add(&mut p, [0.001, 0.0, 0.028]);
        add(&mut p, [0.0, 0.001, 0.10]);
        add(&mut p, [-0.001, 0.0, 0.17]);
        assert_eq!(local_surface_at(&p, [0.0, 0.0], 0.01), Some(0.17 + R));
        assert_eq!(bed_surface_at(&p, [0.0, 0.0], 0.01), Some(0.028 + R));
        // Only the flying spheres in a column: the highest top.
        let mut q = Particles::default();
        add(&mut q, [0.0, 0.0, 0.10]);
        add(&mut q, [0.0, 0.0, 0.17]);
        assert_eq!(bed_surface_at(&q, [0.0, 0.0], 0.01), Some(0.17 + R));
        assert_eq!(bed_surface_at(&q, [1.0, 1.0], 0.01), None);
    }

    #[test]
    fn soil_in_the_air_over_a_tracked_seed_does_not_bury_it() {
        // The layered bed, a seed at z = 0.012 m under it and a clod thrown 0.1 m above the
        // seed: its depth is 0.014 m below the bed, not 0.09 m.
        let mut p = layered_bed();
        let seed = add(&mut p, [0.0, 0.0, 0.012]);
        add(&mut p, [0.001, 0.0, 0.10]);
        let t = Tracked::start(&p, "seed", seed, 0.01).unwrap();
        assert!((t.initial_depth - 0.014).abs() < 1e-12, "{}", t.initial_depth);
        let now = t.now(&p, 0.01, [-1.0, -1.0, 1.0, 1.0]);
        assert!((now.depth - 0.014).abs() < 1e-12, "{}", now.depth);
    }

    #[test]
    fn a_narrow_column_counts_support_around_it() {
        // The layered bed, one sphere resting on its middle (top 0.030 m) and two packed deep in
        // the middle column (tops 0.016 m). A column of 1 mm holds the resting sphere and the
        // stack under it only: counted in that column alone the first top with 3 others within
        // two diameters below would be 0.022 m, a layer under the surface; counted around it,
        // the resting sphere is supported.
        let mut p = layered_bed();
        add(&mut p, [0.0, 0.0, 0.028]);
        add(&mut p, [0.0005, 0.0, 0.014]);
        add(&mut p, [-0.0005, 0.0, 0.014]);
        assert_eq!(bed_surface_at(&p, [0.0, 0.0], 0.001), Some(0.028 + R));
    }

    #[test]
    fn depth_summary_mean_std_and_qualified_rate() {
        // Four seeds at 21, 24, 26, 31 mm and one lost: mean 25.5 mm, sample std by hand
        // sqrt((4.5² + 1.5² + 0.5² + 5.5²)/3) = 4.203 mm; qualified (20-30 mm) 3 of 5 = 60 %.
        let d = [0.021, 0.024, 0.026, 0.031, f64::NAN];
        let (m, s, q) = depth_summary(&d, [0.020, 0.030]);
        assert!((m - 0.0255).abs() < 1e-15, "{m}");
        let want = ((4.5f64.powi(2) + 1.5f64.powi(2) + 0.5f64.powi(2) + 5.5f64.powi(2)) / 3.0).sqrt() * 1e-3;
        assert!((s - want).abs() < 1e-15, "{s} vs {want}");
        assert!((q - 60.0).abs() < 1e-12, "{q}");
        // The band is closed; no finite depth: NaN mean and deviation, 0 %.
        assert_eq!(depth_summary(&[0.02, 0.03], [0.02, 0.03]).2, 100.0);
        let (m, s, q) = depth_summary(&[f64::NAN], [0.02, 0.03]);
        assert!(m.is_nan() && s.is_nan() && q == 0.0);
    }
}
