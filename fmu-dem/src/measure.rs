//! Measurements on the particle store: largest speed, kinetic energy (translational ½ m v² +
//! rotational ½ I ω²), gravitational potential energy, particle count in a region, bed surface
//! height (mean over xy columns of the highest particle top) and bulk packing fraction. Sums run
//! in storage order (deterministic).
//!
//! Submodules: `zones` (box zones, mean and CV), `tracked` (tracked particles, local surface),
//! `penetrometer` (virtual probe with flat or ASABE cone tip, CVSC), `snapshots` (VTK series
//! during a run), `recorder` (the `[measure]` configuration, FMU
//! outputs, CSV files).

pub mod penetrometer;
pub mod recorder;
pub mod snapshots;
pub mod tracked;
pub mod zones;

pub use recorder::{MeasureSpec, Recorder};

use crate::particles::Particles;
use crate::Vec3;

/// Largest particle speed [m/s] (0 without particles).
#[must_use]
pub fn max_speed(p: &Particles) -> f64 {
    p.vel.iter().map(|v| v.norm_squared()).fold(0.0, f64::max).sqrt()
}

/// Kinetic energy (translational, rotational) [J].
#[must_use]
pub fn kinetic_energy(p: &Particles) -> (f64, f64) {
    let mut t = 0.0;
    let mut r = 0.0;
    for i in 0..p.len() {
        t += 0.5 * p.mass[i] * p.vel[i].norm_squared();
        r += 0.5 * p.inertia[i] * p.omega[i].norm_squared();
    }
    (t, r)
}

/// Gravitational potential energy −Σ m g·x [J] (zero at the origin).
#[must_use]
pub fn potential_energy(p: &Particles, gravity: &Vec3) -> f64 {
    let mut e = 0.0;
    for i in 0..p.len() {
        e -= p.mass[i] * gravity.dot(&p.pos[i]);
    }
    e
}

/// Total particle mass [kg].
#[must_use]
pub fn total_mass(p: &Particles) -> f64 {
    p.mass.iter().sum()
}

#[inline]
fn in_region(x: &Vec3, region: &[f64; 4]) -> bool {
    x.x >= region[0] && x.x <= region[2] && x.y >= region[1] && x.y <= region[3]
}

/// Number of particles whose centre lies in the xy rectangle `region` = [xmin, ymin, xmax, ymax] [m].
#[must_use]
pub fn count_in_region(p: &Particles, region: [f64; 4]) -> usize {
    p.pos.iter().filter(|x| in_region(x, &region)).count()
}

/// Bed surface height [m] under the xy rectangle `region` = [xmin, ymin, xmax, ymax] [m]: the
/// region is divided into square columns of edge `column` [m] (default: 4 mean radii, i.e. two
/// diameters), the highest particle top z + r is found in each column, and the mean over the
/// non-empty columns is returned. `None` if no particle lies in the region. Infinite region
/// bounds are replaced by the particles' extent.
#[must_use]
pub fn surface_height(p: &Particles, region: [f64; 4], column: Option<f64>) -> Option<f64> {
    let mut reg = region;
    let inside: Vec<usize> = (0..p.len()).filter(|&i| in_region(&p.pos[i], &region)).collect();
    if inside.is_empty() {
        return None;
    }
    for (k, &v) in region.iter().enumerate() {
        if !v.is_finite() {
            let coord = |i: usize| if k % 2 == 0 { p.pos[i].x } else { p.pos[i].y };
            let it = inside.iter().map(|&i| coord(i));
            reg[k] = if k < 2 { it.fold(f64::INFINITY, f64::min) } else { it.fold(f64::NEG_INFINITY, f64::max) };
        }
    }
    let mean_r = inside.iter().map(|&i| p.radius[i]).sum::<f64>() / inside.len() as f64;
    let col = column.unwrap_or(4.0 * mean_r).max(1e-12);
    let nx = (((reg[2] - reg[0]) / col).ceil() as usize).max(1);
    let ny = (((reg[3] - reg[1]) / col).ceil() as usize).max(1);
    let mut top = vec![f64::NEG_INFINITY; nx * ny];
    for &i in &inside {
        let cx = (((p.pos[i].x - reg[0]) / col) as usize).min(nx - 1);
        let cy = (((p.pos[i].y - reg[1]) / col) as usize).min(ny - 1);
        let t = &mut top[cy * nx + cx];
        *t = t.max(p.pos[i].z + p.radius[i]);
    }
    let filled: Vec<f64> = top.into_iter().filter(|t| t.is_finite()).collect();
    Some(filled.iter().sum::<f64>() / filled.len() as f64)
}

/// Bulk packing fraction of the particles whose centre is in the xy rectangle `region` [m]:
/// total sphere volume / (region area × (surface − floor)). `floor_z` is the container floor
/// height [m]. The rough top makes this a slight underestimate of the core packing.
#[must_use]
pub fn packing_fraction(p: &Particles, region: [f64; 4], floor_z: f64, surface_z: f64) -> f64 {
    let area = (region[2] - region[0]) * (region[3] - region[1]);
    let vol: f64 = (0..p.len())
        .filter(|&i| in_region(&p.pos[i], &region))
        .map(|i| 4.0 / 3.0 * std::f64::consts::PI * p.radius[i].powi(3))
        .sum();
    vol / (area * (surface_z - floor_z))
}
