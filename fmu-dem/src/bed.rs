//! Particle bed: radii drawn from a seeded size distribution (SplitMix64), centres on a jittered
//! simple-cubic lattice of spacing s = 2 r_max (1 + gap) inside the container (jitter ≤ (s −
//! 2 r_max)/2 per axis, so no two spheres overlap and none touches a wall), the top layer's sites
//! chosen at random; then settling under gravity until the largest speed drops below a threshold
//! (after at least the free-fall time of the top layer) or a time limit is reached. Reports the
//! surface height and bulk packing fraction.

use serde::{Deserialize, Serialize};

use crate::domain::Aabb;
use crate::error::DemError;
use crate::material::MaterialId;
use crate::measure;
use crate::particles::ParticleSpec;
use crate::rng::SplitMix64;
use crate::world::World;

/// Particle size distribution, relative to the nominal radius.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum SizeSpread {
    /// r = R (1 + x), x uniform in [−half_width, half_width]; 0 ≤ half_width < 1.
    Uniform {
        /// Relative half width [1].
        half_width: f64,
    },
    /// r = R (1 + σ z), z standard normal truncated to |z| ≤ 3; 0 ≤ σ ≤ 0.3.
    Normal {
        /// Relative standard deviation σ [1].
        std_dev: f64,
    },
}

impl SizeSpread {
    /// The relative width parameter (half width or σ).
    #[must_use]
    pub fn width(&self) -> f64 {
        match *self {
            SizeSpread::Uniform { half_width } => half_width,
            SizeSpread::Normal { std_dev } => std_dev,
        }
    }

    /// Largest possible radius / nominal radius.
    #[must_use]
    pub fn max_factor(&self) -> f64 {
        match *self {
            SizeSpread::Uniform { half_width } => 1.0 + half_width,
            SizeSpread::Normal { std_dev } => 1.0 + 3.0 * std_dev,
        }
    }

    /// E[(r/R)³], for the particle count of a fill height.
    #[must_use]
    pub fn mean_cube_factor(&self) -> f64 {
        match *self {
            SizeSpread::Uniform { half_width } => 1.0 + half_width * half_width,
            SizeSpread::Normal { std_dev } => 1.0 + 3.0 * std_dev * std_dev,
        }
    }

    fn draw(&self, rng: &mut SplitMix64) -> f64 {
        match *self {
            SizeSpread::Uniform { half_width } => 1.0 + half_width * (2.0 * rng.uniform() - 1.0),
            SizeSpread::Normal { std_dev } => loop {
                let z = rng.normal();
                if z.abs() <= 3.0 {
                    break 1.0 + std_dev * z;
                }
            },
        }
    }

    /// Check the range; `field` prefixes errors.
    pub fn validate(&self, field: &str) -> Result<(), DemError> {
        match *self {
            SizeSpread::Uniform { half_width } if !(0.0..1.0).contains(&half_width) => {
                Err(DemError::param(format!("{field}.half_width"), half_width, "must be in [0, 1)"))
            }
            SizeSpread::Normal { std_dev } if !(0.0..=0.3).contains(&std_dev) => {
                Err(DemError::param(format!("{field}.std_dev"), std_dev, "must be in [0, 0.3]"))
            }
            _ => Ok(()),
        }
    }
}

/// How to build the bed.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BedSpec {
    /// Nominal particle radius [m].
    pub radius: f64,
    /// Size distribution (none: all particles have `radius`).
    #[serde(default)]
    pub spread: Option<SizeSpread>,
    /// Number of particles (give this or `fill_height`).
    #[serde(default)]
    pub count: Option<u64>,
    /// Target settled bed height above the floor [m], converted to a count assuming a packing
    /// fraction of [`FILL_PACKING`].
    #[serde(default)]
    pub fill_height: Option<f64>,
    /// Random seed of sizes, jitter and top-layer sites.
    #[serde(default = "default_seed")]
    pub seed: u64,
    /// Settling time limit [s].
    #[serde(default = "default_settle_time")]
    pub settle_time: f64,
    /// Settled when the largest particle speed is below this [m/s].
    #[serde(default = "default_settle_speed")]
    pub settle_speed: f64,
    /// Lattice gap between neighbouring largest spheres, relative to the largest diameter [1].
    #[serde(default = "default_gap")]
    pub lattice_gap: f64,
    /// Sliding friction [1] the contacts are capped at (rolling friction off) during the first
    /// half of the settling time, so the bed falls into a dense random packing before its real
    /// friction is restored for the second half (none: settle with the real friction).
    #[serde(default)]
    pub packing_friction: Option<f64>,
    /// A saved bed to load instead of generating one (`bed_file.rs`), relative to the
    /// scenario's directory (the FMU's resources/); `count`/`fill_height` are then not used.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub file: Option<String>,
}

fn default_seed() -> u64 {
    1
}
fn default_settle_time() -> f64 {
    2.0
}
fn default_settle_speed() -> f64 {
    0.01
}
fn default_gap() -> f64 {
    0.1
}

/// Packing fraction assumed to turn a fill height into a particle count.
pub const FILL_PACKING: f64 = 0.6;

impl BedSpec {
    /// Validate; errors name `bed.<field>`.
    pub fn validate(&self) -> Result<(), DemError> {
        if !(self.radius.is_finite() && self.radius > 0.0) {
            return Err(DemError::param("bed.radius", self.radius, "must be finite and > 0 m"));
        }
        if let Some(s) = &self.spread {
            s.validate("bed.spread")?;
        }
        match (self.count, self.fill_height) {
            _ if self.file.is_some() => {}
            (Some(_), Some(_)) => {
                return Err(DemError::config("bed.count", "give either bed.count or bed.fill_height, not both"))
            }
            (None, None) => return Err(DemError::config("bed.count", "give bed.count or bed.fill_height")),
            (Some(c), None) if c > u32::MAX as u64 / 2 => {
                return Err(DemError::param("bed.count", c as f64, "too many particles"))
            }
            (None, Some(h)) if !(h.is_finite() && h >= 0.0) => {
                return Err(DemError::param("bed.fill_height", h, "must be finite and >= 0 m"))
            }
            _ => {}
        }
        if !(self.settle_time.is_finite() && self.settle_time > 0.0) {
            return Err(DemError::param("bed.settle_time", self.settle_time, "must be finite and > 0 s"));
        }
        if !(self.settle_speed.is_finite() && self.settle_speed > 0.0) {
            return Err(DemError::param("bed.settle_speed", self.settle_speed, "must be finite and > 0 m/s"));
        }
        if let Some(f) = self.packing_friction {
            if !(f.is_finite() && f >= 0.0) {
                return Err(DemError::param("bed.packing_friction", f, "must be finite and >= 0"));
            }
        }
        if !(0.0..=1.0).contains(&self.lattice_gap) {
            return Err(DemError::param("bed.lattice_gap", self.lattice_gap, "must be in [0, 1]"));
        }
        Ok(())
    }

    /// Particle count: `count`, or the number filling `fill_height` over `area` [m²].
    #[must_use]
    pub fn particle_count(&self, area: f64) -> u64 {
        if let Some(c) = self.count {
            return c;
        }
        let h = self.fill_height.unwrap_or(0.0);
        let cube = self.spread.map_or(1.0, |s| s.mean_cube_factor());
        let v = 4.0 / 3.0 * std::f64::consts::PI * self.radius.powi(3) * cube;
        (FILL_PACKING * area * h / v).round() as u64
    }
}

/// What [`generate`] placed.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct BedReport {
    /// Particles placed.
    pub count: usize,
    /// Smallest radius [m].
    pub radius_min: f64,
    /// Largest radius [m].
    pub radius_max: f64,
    /// Lattice spacing [m].
    pub spacing: f64,
    /// Number of lattice layers.
    pub layers: usize,
    /// Highest sphere top before settling [m].
    pub top: f64,
}

/// Place the bed of `spec` in the container `interior`; `z_limit` [m] is the highest allowed
/// sphere top (the removal domain). Errors name the bed field at fault.
pub fn generate(
    spec: &BedSpec,
    interior: &Aabb,
    z_limit: f64,
    material: MaterialId,
) -> Result<(Vec<ParticleSpec>, BedReport), DemError> {
    spec.validate()?;
    let lx = interior.max[0] - interior.min[0];
    let ly = interior.max[1] - interior.min[1];
    let n = spec.particle_count(lx * ly) as usize;
    let mut rng = SplitMix64::new(spec.seed);
    let radii: Vec<f64> = (0..n).map(|_| spec.radius * spec.spread.map_or(1.0, |s| s.draw(&mut rng))).collect();
    let rmax = radii.iter().copied().fold(0.0, f64::max).max(if n == 0 { spec.radius } else { 0.0 });
    let rmin = radii.iter().copied().fold(f64::INFINITY, f64::min);
    let s = 2.0 * rmax * (1.0 + spec.lattice_gap);
    let nx = (lx / s).floor() as usize;
    let ny = (ly / s).floor() as usize;
    if nx == 0 || ny == 0 {
        return Err(DemError::param(
            "bed.radius",
            spec.radius,
            format!("lattice spacing {s} m does not fit the container footprint {lx} m x {ly} m"),
        ));
    }
    let per_layer = nx * ny;
    let layers = n.div_ceil(per_layer);
    let x0 = interior.min[0] + 0.5 * (lx - nx as f64 * s) + 0.5 * s;
    let y0 = interior.min[1] + 0.5 * (ly - ny as f64 * s) + 0.5 * s;
    let z0 = interior.min[2] + 0.5 * s;
    let top = z0 + layers.saturating_sub(1) as f64 * s + rmax;
    if n > 0 && top > z_limit {
        return Err(DemError::config(
            "bed.count",
            format!("{n} particles need {layers} lattice layers of {per_layer} up to z = {top:.4} m, above the domain top {z_limit:.4} m (raise container.size.z or container.removal_margin, or lower bed.count / bed.lattice_gap)"),
        ));
    }
    // Sites: full layers in order; the last layer's sites picked by a seeded shuffle.
    let mut sites: Vec<(usize, usize, usize)> = Vec::with_capacity(n);
    for l in 0..layers {
        let mut layer: Vec<(usize, usize, usize)> = (0..per_layer).map(|k| (k % nx, k / nx, l)).collect();
        let take = (n - sites.len()).min(per_layer);
        if take < per_layer {
            for k in (1..layer.len()).rev() {
                let j = rng.below(k as u64 + 1) as usize;
                layer.swap(k, j);
            }
            layer.truncate(take);
            layer.sort_unstable();
        }
        sites.extend(layer);
    }
    let jit = 0.5 * (s - 2.0 * rmax) * 0.99;
    let specs = sites
        .iter()
        .zip(&radii)
        .map(|(&(i, j, l), &r)| {
            let pos = [
                x0 + i as f64 * s + rng.uniform_in(-jit, jit),
                y0 + j as f64 * s + rng.uniform_in(-jit, jit),
                z0 + l as f64 * s + rng.uniform_in(-jit, jit),
            ];
            ParticleSpec::at_rest(pos, r, material)
        })
        .collect();
    Ok((
        specs,
        BedReport { count: n, radius_min: if n > 0 { rmin } else { 0.0 }, radius_max: rmax, spacing: s, layers, top },
    ))
}

/// Result of [`World::settle`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SettleReport {
    /// Whether the speed criterion was met before the time limit.
    pub converged: bool,
    /// Simulated settling time [s].
    pub time: f64,
    /// Steps taken.
    pub steps: u64,
    /// Largest particle speed at the end [m/s].
    pub max_speed: f64,
    /// Kinetic energy at the end [J].
    pub kinetic_energy: f64,
    /// Bed surface height [m] (see [`measure::surface_height`]).
    pub surface_z: Option<f64>,
    /// Bulk packing fraction (needs a container) [1].
    pub packing_fraction: Option<f64>,
    /// Particles left.
    pub particle_count: usize,
}

/// Simulated time between two checks of the settling criterion [s].
pub const SETTLE_CHECK_INTERVAL: f64 = 0.01;

impl World {
    /// Settles as [`World::settle`], but with contact friction capped at `packing_friction`
    /// (rolling friction off) for the first half of `max_time`, then with the real friction for
    /// the second half: a dense bed, as a soil bin prepared by vibration or lubricated
    /// pluviation. The report is that of the second half, with the time and steps of both.
    pub fn settle_dense(&mut self, max_time: f64, packing_friction: f64) -> Result<SettleReport, DemError> {
        let real = self.materials.clone();
        self.materials = real.with_friction_capped(packing_friction)?;
        let first = self.settle(0.5 * max_time);
        self.materials = real;
        let first = first?;
        let mut second = self.settle(0.5 * max_time)?;
        second.time += first.time;
        second.steps += first.steps;
        Ok(second)
    }

    /// Free-fall time [s] of the highest particle to the floor (the container's, else the lowest
    /// particle); 0 without gravity.
    fn fall_time(&self) -> f64 {
        let g = self.config.gravity.norm();
        let p = &self.particles;
        let zmax = p.pos.iter().map(|x| x.z).fold(f64::NEG_INFINITY, f64::max);
        let zfloor =
            self.container.map_or_else(|| p.pos.iter().map(|x| x.z).fold(f64::INFINITY, f64::min), |c| c.min[2]);
        if g > 0.0 && zmax > zfloor {
            (2.0 * (zmax - zfloor) / g).sqrt()
        } else {
            0.0
        }
    }

    /// Let the particles settle under gravity: advance in chunks of [`SETTLE_CHECK_INTERVAL`]
    /// until the largest particle speed is below the settle speed (checked only after the top
    /// particle's free-fall time to the floor) or `max_time` [s] has passed. Tools stay in the
    /// world and move with their current velocities.
    pub fn settle(&mut self, max_time: f64) -> Result<SettleReport, DemError> {
        if !(max_time.is_finite() && max_time > 0.0) {
            return Err(DemError::param("bed.settle_time", max_time, "must be finite and > 0 s"));
        }
        let steps0 = self.steps;
        let mut elapsed = 0.0;
        let mut converged = false;
        // No convergence before the highest particle could have fallen to the floor, counted
        // again from each chunk in which a factory inserted.
        let mut count = self.particles.len();
        let mut fall_until = self.fall_time();
        while elapsed < max_time * (1.0 - 1e-12) {
            let h = SETTLE_CHECK_INTERVAL.min(max_time - elapsed);
            self.advance(h)?;
            elapsed += h;
            if self.particles.len() != count {
                count = self.particles.len();
                fall_until = elapsed + self.fall_time();
            }
            // Not settled while a settling-phase factory has still to insert (a seed dropped at
            // 0.35 s must land in the bed, not in the running machine).
            let factories_done = self.pending_settling_factory().is_none();
            if elapsed >= fall_until && factories_done && self.last_max_speed < self.config.settle_speed {
                converged = true;
                break;
            }
        }
        let surface_z = self.bed_surface_z();
        let packing_fraction = match (self.container, surface_z) {
            (Some(c), Some(s)) if s > c.min[2] => {
                Some(measure::packing_fraction(&self.particles, self.footprint(), c.min[2], s))
            }
            _ => None,
        };
        Ok(SettleReport {
            converged,
            time: elapsed,
            steps: self.steps - steps0,
            max_speed: self.last_max_speed,
            kinetic_energy: self.kinetic_energy(),
            surface_z,
            packing_fraction,
            particle_count: self.particles.len(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lattice_has_no_overlaps_and_stays_inside() {
        let spec = BedSpec {
            radius: 0.005,
            spread: Some(SizeSpread::Uniform { half_width: 0.2 }),
            count: Some(500),
            fill_height: None,
            seed: 11,
            settle_time: 1.0,
            settle_speed: 0.01,
            packing_friction: None,
            lattice_gap: 0.1,
            file: None,
        };
        let b = Aabb::new([0.0, 0.0, 0.0], [0.1, 0.08, 0.3]);
        let (ps, rep) = generate(&spec, &b, 1.0, MaterialId(0)).unwrap();
        assert_eq!(ps.len(), 500);
        assert!(rep.radius_max <= 0.006 && rep.radius_min >= 0.004);
        for (k, a) in ps.iter().enumerate() {
            for a_ax in 0..3 {
                assert!(a.pos[a_ax] - a.radius > b.min[a_ax] && a.pos[a_ax] + a.radius < b.max[a_ax]);
            }
            for c in &ps[k + 1..] {
                let d = nalgebra::Vector3::from(a.pos) - nalgebra::Vector3::from(c.pos);
                assert!(d.norm() > a.radius + c.radius);
            }
        }
        // Deterministic.
        let (ps2, _) = generate(&spec, &b, 1.0, MaterialId(0)).unwrap();
        assert_eq!(ps, ps2);
        // Too high for the domain.
        let e = generate(&BedSpec { count: Some(100_000), ..spec.clone() }, &b, 1.0, MaterialId(0))
            .unwrap_err()
            .to_string();
        assert!(e.contains("bed.count"), "{e}");
    }
}
