//! Particle size distributions for factories: fixed, normal by mean and standard deviation
//! (truncated to ±3σ), or mass fractions per diameter class (sieve analysis, e.g. seed 000
//! Table 1), all multiplied by an explicit coarse-graining (particle size amplification)
//! factor. For spheres the drawn value is the radius [m]; for clump shapes it is a scale factor
//! of the shape (mean 1).
//!
//! Mass fractions: class k spans diameters [d_k, D_k] with mass fraction w_k. Within a class the
//! diameter is uniform, so the mean particle volume is π/6 E[d³] with
//! E[d³] = (D⁴ − d⁴) / (4 (D − d)); the number probability of class k is therefore
//! P_k ∝ w_k / E_k[d³], which makes the expected mass fraction of class k equal w_k.

use serde::{Deserialize, Serialize};

use crate::error::DemError;
use crate::rng::SplitMix64;

/// One diameter class of a sieve analysis.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SizeClass {
    /// Smallest diameter of the class [m].
    pub min_diameter: f64,
    /// Largest diameter of the class [m].
    pub max_diameter: f64,
    /// Mass fraction or percentage (normalized over the classes) [1].
    pub mass_fraction: f64,
}

/// A size distribution (before coarse-graining).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum SizeDistribution {
    /// Every particle the same: radius [m] (spheres) or scale [1] (shapes).
    Fixed {
        /// Radius [m] or scale [1].
        value: f64,
    },
    /// Normal, truncated to mean ± 3 std_dev (and > 0).
    Normal {
        /// Mean radius [m] or scale [1].
        mean: f64,
        /// Standard deviation, same unit.
        std_dev: f64,
    },
    /// Mass fractions per diameter class; the drawn radius is d/2 (spheres only).
    MassFractions {
        /// The classes.
        classes: Vec<SizeClass>,
    },
}

/// A distribution with its coarse-graining factor.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SizeSpec {
    /// The distribution.
    pub dist: SizeDistribution,
    /// Coarse-graining (particle size amplification) factor multiplying every drawn size [1].
    pub coarse_graining: f64,
}

impl SizeSpec {
    /// A fixed size (no coarse-graining).
    #[must_use]
    pub fn fixed(value: f64) -> Self {
        Self { dist: SizeDistribution::Fixed { value }, coarse_graining: 1.0 }
    }

    /// Check the values; `field` prefixes errors.
    pub fn validate(&self, field: &str) -> Result<(), DemError> {
        let f = self.coarse_graining;
        if !(f.is_finite() && f > 0.0) {
            return Err(DemError::param(format!("{field}.coarse_graining"), f, "must be finite and > 0"));
        }
        match &self.dist {
            SizeDistribution::Fixed { value } if !(value.is_finite() && *value > 0.0) => {
                Err(DemError::param(format!("{field}.value"), *value, "must be finite and > 0"))
            }
            SizeDistribution::Normal { mean, std_dev } => {
                if !(mean.is_finite() && *mean > 0.0) {
                    return Err(DemError::param(format!("{field}.mean"), *mean, "must be finite and > 0"));
                }
                if !(std_dev.is_finite() && *std_dev >= 0.0 && *std_dev < mean / 3.0) {
                    return Err(DemError::param(
                        format!("{field}.std_dev"),
                        *std_dev,
                        format!("must be in [0, mean/3 = {}) so that every size is > 0", mean / 3.0),
                    ));
                }
                Ok(())
            }
            SizeDistribution::MassFractions { classes } => {
                if classes.is_empty() {
                    return Err(DemError::config(format!("{field}.classes"), "needs at least one class"));
                }
                for (k, c) in classes.iter().enumerate() {
                    let at = format!("{field}.classes[{k}]");
                    if !(c.min_diameter.is_finite() && c.min_diameter > 0.0) {
                        return Err(DemError::param(
                            format!("{at}.min_diameter"),
                            c.min_diameter,
                            "must be finite and > 0 m",
                        ));
                    }
                    if !(c.max_diameter.is_finite() && c.max_diameter >= c.min_diameter) {
                        return Err(DemError::param(
                            format!("{at}.max_diameter"),
                            c.max_diameter,
                            "must be finite and >= min_diameter (an open class such as `>= 2 mm` needs an assumed upper bound)",
                        ));
                    }
                    if !(c.mass_fraction.is_finite() && c.mass_fraction >= 0.0) {
                        return Err(DemError::param(
                            format!("{at}.mass_fraction"),
                            c.mass_fraction,
                            "must be finite and >= 0",
                        ));
                    }
                }
                if classes.iter().map(|c| c.mass_fraction).sum::<f64>() <= 0.0 {
                    return Err(DemError::config(format!("{field}.classes"), "mass fractions sum to 0"));
                }
                Ok(())
            }
            _ => Ok(()),
        }
    }

    /// Number probabilities of the classes (mass fractions only), normalized.
    #[must_use]
    pub fn class_probabilities(&self) -> Vec<f64> {
        let SizeDistribution::MassFractions { classes } = &self.dist else { return vec![1.0] };
        let p: Vec<f64> = classes.iter().map(|c| c.mass_fraction / mean_cube(c)).collect();
        let s: f64 = p.iter().sum();
        p.into_iter().map(|x| x / s).collect()
    }

    /// Draw one size (radius [m] or scale [1]), coarse-graining applied.
    pub fn draw(&self, rng: &mut SplitMix64) -> f64 {
        let v = match &self.dist {
            SizeDistribution::Fixed { value } => *value,
            SizeDistribution::Normal { mean, std_dev } => loop {
                let z = rng.normal();
                if z.abs() <= 3.0 {
                    break mean + std_dev * z;
                }
            },
            SizeDistribution::MassFractions { classes } => {
                let p = self.class_probabilities();
                let u = rng.uniform();
                let mut acc = 0.0;
                let mut k = classes.len() - 1;
                for (j, pj) in p.iter().enumerate() {
                    acc += pj;
                    if u < acc {
                        k = j;
                        break;
                    }
                }
                let c = &classes[k];
                0.5 * rng.uniform_in(c.min_diameter, c.max_diameter)
            }
        };
        v * self.coarse_graining
    }

    /// Smallest possible size, coarse-graining applied.
    #[must_use]
    pub fn min(&self) -> f64 {
        self.coarse_graining
            * match &self.dist {
                SizeDistribution::Fixed { value } => *value,
                SizeDistribution::Normal { mean, std_dev } => mean - 3.0 * std_dev,
                SizeDistribution::MassFractions { classes } => classes
                    .iter()
                    .filter(|c| c.mass_fraction > 0.0)
                    .map(|c| 0.5 * c.min_diameter)
                    .fold(f64::INFINITY, f64::min),
            }
    }

    /// Largest possible size, coarse-graining applied.
    #[must_use]
    pub fn max(&self) -> f64 {
        self.coarse_graining
            * match &self.dist {
                SizeDistribution::Fixed { value } => *value,
                SizeDistribution::Normal { mean, std_dev } => mean + 3.0 * std_dev,
                SizeDistribution::MassFractions { classes } => {
                    classes.iter().filter(|c| c.mass_fraction > 0.0).map(|c| 0.5 * c.max_diameter).fold(0.0, f64::max)
                }
            }
    }

    /// Mean size, coarse-graining applied.
    #[must_use]
    pub fn mean(&self) -> f64 {
        self.coarse_graining
            * match &self.dist {
                SizeDistribution::Fixed { value } => *value,
                SizeDistribution::Normal { mean, .. } => *mean,
                SizeDistribution::MassFractions { classes } => {
                    let p = self.class_probabilities();
                    classes.iter().zip(p).map(|(c, pk)| pk * 0.25 * (c.min_diameter + c.max_diameter)).sum()
                }
            }
    }
}

/// E[d³] of a class with d uniform in [min, max] [m³].
fn mean_cube(c: &SizeClass) -> f64 {
    let (a, b) = (c.min_diameter, c.max_diameter);
    if b - a <= 1e-15 * b {
        return a.powi(3);
    }
    (b.powi(4) - a.powi(4)) / (4.0 * (b - a))
}
