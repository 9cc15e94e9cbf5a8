//! Box zones: particle mass and count with centre inside an axis-aligned box, and the mean and
//! coefficient of variation over zones, CV = S / M̄ × 100 % with the sample standard deviation
//! S = √(Σ (Mi − M̄)² / (N − 1)) (seed 001, soil-covering mass over measurement sections).
//! A rigid clump is one particle: it counts once, with its mass, where its centre of mass lies
//! (as EDEM's mass sensors count multi-sphere particles).

use crate::domain::Aabb;
use crate::particles::NO_CLUMP;
use crate::world::World;

/// Mass [kg] and count of the particles (free spheres and clumps) whose centre lies in `zone`
/// (boundary included), of material `material` only if given. Summed in storage order, free
/// spheres first, then clumps.
#[must_use]
pub fn zone_mass_count(w: &World, zone: &Aabb, material: Option<u16>) -> (f64, usize) {
    let p = w.particles();
    let mut m = 0.0;
    let mut n = 0;
    for i in 0..p.len() {
        if p.clump[i] == NO_CLUMP && material.is_none_or(|k| p.material[i] == k) && zone.contains(&p.pos[i]) {
            m += p.mass[i];
            n += 1;
        }
    }
    let c = w.clumps();
    for k in 0..c.len() {
        let first = c.first[k] as usize;
        if material.is_none_or(|mat| p.material[first] == mat) && zone.contains(&c.pos[k]) {
            m += c.mass_of(k);
            n += 1;
        }
    }
    (m, n)
}

/// Mean and coefficient of variation [%] of `values` (sample standard deviation, N − 1).
/// CV is 0 for fewer than two values and NaN for a zero mean.
#[must_use]
pub fn mean_cv(values: &[f64]) -> (f64, f64) {
    let n = values.len();
    if n == 0 {
        return (0.0, 0.0);
    }
    let mean = values.iter().sum::<f64>() / n as f64;
    if n < 2 {
        return (mean, 0.0);
    }
    let var = values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1) as f64;
    (mean, 100.0 * var.sqrt() / mean)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cv_by_hand() {
        // 2, 4, 6: mean 4, S = √((4 + 0 + 4)/2) = 2, CV = 50 %.
        let (m, cv) = mean_cv(&[2.0, 4.0, 6.0]);
        assert_eq!(m, 4.0);
        assert!((cv - 50.0).abs() < 1e-12);
        assert_eq!(mean_cv(&[3.0]), (3.0, 0.0));
    }
}
