//! Particle factories (as EDEM's dynamic factories): spheres or clumps created inside a box or
//! a vertical cylinder, up to a total count or a total mass, all at once or at a rate [1/s or
//! kg/s], with random (uniform on SO(3), Shoemake 1992) or fixed orientation and an initial
//! velocity. Insertion is non-overlapping: each particle gets up to `max_attempts` random
//! positions, tested against the particles already near the region and those just placed (a
//! hashed cell grid) and against the walls and tools; those that find no place are counted as failed and reported. Factories
//! act at step boundaries every `interval` [s], placing what the rate asks for by the end of the
//! interval. All draws come from the factory's own seeded generator, in order: deterministic.

use std::collections::HashMap;

use nalgebra::{Quaternion, UnitQuaternion};
use serde::{Deserialize, Serialize};

use crate::clump::{ClumpPlacement, ClumpSet};
use crate::error::DemError;
use crate::material::{MaterialId, MaterialTable};
use crate::particles::ParticleSpec;
use crate::rng::SplitMix64;
use crate::size_dist::{SizeDistribution, SizeSpec};
use crate::world::World;
use crate::Vec3;

/// Where particles are created.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum Region {
    /// Axis-aligned box.
    Box {
        /// Lower corner [m].
        min: [f64; 3],
        /// Upper corner [m].
        max: [f64; 3],
    },
    /// Cylinder with a vertical (z) axis.
    Cylinder {
        /// Centre of the bottom face [m].
        base: [f64; 3],
        /// Radius [m].
        radius: f64,
        /// Height [m].
        height: f64,
    },
}

impl Region {
    fn validate(&self, field: &str) -> Result<(), DemError> {
        match *self {
            Region::Box { min, max } => {
                for a in 0..3 {
                    if !(min[a].is_finite() && max[a].is_finite() && max[a] > min[a]) {
                        return Err(DemError::config(format!("{field}.region"), "box needs finite min < max"));
                    }
                }
            }
            Region::Cylinder { base, radius, height } => {
                if !(base.iter().all(|v| v.is_finite()) && radius.is_finite() && radius > 0.0 && height > 0.0) {
                    return Err(DemError::config(
                        format!("{field}.region"),
                        "cylinder needs a finite base, radius > 0 and height > 0",
                    ));
                }
            }
        }
        Ok(())
    }

    /// Bounding box [m].
    fn bounds(&self) -> ([f64; 3], [f64; 3]) {
        match *self {
            Region::Box { min, max } => (min, max),
            Region::Cylinder { base, radius, height } => {
                ([base[0] - radius, base[1] - radius, base[2]], [base[0] + radius, base[1] + radius, base[2] + height])
            }
        }
    }

    /// A uniform random point at which a body of bounding radius `r` lies wholly inside.
    fn sample(&self, r: f64, rng: &mut SplitMix64) -> Option<Vec3> {
        match *self {
            Region::Box { min, max } => {
                let mut p = Vec3::zeros();
                for a in 0..3 {
                    if max[a] - min[a] <= 2.0 * r {
                        return None;
                    }
                    p[a] = rng.uniform_in(min[a] + r, max[a] - r);
                }
                Some(p)
            }
            Region::Cylinder { base, radius, height } => {
                if radius <= r || height <= 2.0 * r {
                    return None;
                }
                let rr = (radius - r) * rng.uniform().sqrt();
                let phi = 2.0 * std::f64::consts::PI * rng.uniform();
                let z = rng.uniform_in(base[2] + r, base[2] + height - r);
                Some(Vec3::new(base[0] + rr * phi.cos(), base[1] + rr * phi.sin(), z))
            }
        }
    }
}

/// Which clock a factory's `start_time` is on.
///
/// The FMU settles the bed first (time from 0 at the start of settling), then sets the clock to
/// the co-simulation start time and runs. A factory inserts in one of the two phases only, so a
/// seed meant to be dropped while the bed settles can never fall into the running machine instead.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum FactoryPhase {
    /// While the bed settles: `start_time` counts from the start of settling, and the factory must
    /// have finished when settling ends (settling does not stop early before it has).
    #[default]
    Settling,
    /// During the run: `start_time` is co-simulation time.
    Run,
}

/// A factory as configured (`[[factories]]`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FactorySpec {
    /// Name (reports).
    pub name: String,
    /// Creation region.
    pub region: Region,
    /// Clump shape name (none: spheres).
    #[serde(default)]
    pub shape: Option<String>,
    /// Sizes: sphere radius [m] or shape scale [1].
    pub size: SizeDistribution,
    /// Coarse-graining (particle size amplification) factor [1].
    #[serde(default = "one")]
    pub coarse_graining: f64,
    /// Total number of particles (give this or `mass`).
    #[serde(default)]
    pub count: Option<u64>,
    /// Total mass [kg].
    #[serde(default)]
    pub mass: Option<f64>,
    /// Rate: particles per second with `count`, kg per second with `mass`; none: all at once.
    #[serde(default)]
    pub rate: Option<f64>,
    /// Time of the first insertion [s], on the clock of `phase`.
    #[serde(default)]
    pub start_time: f64,
    /// The phase it inserts in: `settling` (default) or `run`.
    #[serde(default)]
    pub phase: FactoryPhase,
    /// Fixed orientation, unit quaternion (w, x, y, z); none: random.
    #[serde(default)]
    pub orientation: Option<[f64; 4]>,
    /// Initial velocity [m/s].
    #[serde(default)]
    pub velocity: [f64; 3],
    /// Random positions tried per particle before it counts as failed.
    #[serde(default = "default_attempts")]
    pub max_attempts: u32,
    /// Random seed.
    #[serde(default = "default_seed")]
    pub seed: u64,
    /// Time between insertions of a rate factory [s].
    #[serde(default = "default_interval")]
    pub interval: f64,
    /// Material of spheres by name (scenario key `material`): `"soil"` (default) or a
    /// `[[materials]]` entry; a shape factory takes its shape's material and refuses this key.
    #[serde(default, rename = "material", skip_serializing_if = "Option::is_none")]
    pub material_name: Option<String>,
    /// Material id of spheres (resolved from `material_name` by the scenario, default the
    /// soil); clumps use their shape's material.
    #[serde(skip, default = "soil")]
    pub material: MaterialId,
}

fn one() -> f64 {
    1.0
}
fn default_attempts() -> u32 {
    100
}
fn default_seed() -> u64 {
    1
}
fn default_interval() -> f64 {
    0.005
}
fn soil() -> MaterialId {
    MaterialId(0)
}

impl FactorySpec {
    /// A sphere factory with defaults: fixed radius, all at once, random orientation, at rest.
    #[must_use]
    pub fn spheres(name: &str, region: Region, radius: f64, count: u64, material: MaterialId) -> Self {
        Self {
            name: name.to_string(),
            region,
            shape: None,
            size: SizeDistribution::Fixed { value: radius },
            coarse_graining: 1.0,
            count: Some(count),
            mass: None,
            rate: None,
            start_time: 0.0,
            phase: FactoryPhase::Settling,
            orientation: None,
            velocity: [0.0; 3],
            max_attempts: default_attempts(),
            seed: default_seed(),
            interval: default_interval(),
            material_name: None,
            material,
        }
    }

    /// The size distribution with its coarse-graining factor.
    #[must_use]
    pub fn size_spec(&self) -> SizeSpec {
        SizeSpec { dist: self.size.clone(), coarse_graining: self.coarse_graining }
    }

    /// Check every field; errors name `factories.NAME.field`.
    pub fn validate(&self) -> Result<(), DemError> {
        let f = format!("factories.{}", self.name);
        self.region.validate(&f)?;
        self.size_spec().validate(&format!("{f}.size"))?;
        if self.shape.is_some() && matches!(self.size, SizeDistribution::MassFractions { .. }) {
            return Err(DemError::config(
                format!("{f}.size"),
                "mass fractions per diameter class apply to spheres; give a shape a fixed or normal scale",
            ));
        }
        match (self.count, self.mass) {
            (Some(_), Some(_)) => return Err(DemError::config(format!("{f}.count"), "give count or mass, not both")),
            (None, None) => return Err(DemError::config(format!("{f}.count"), "give count or mass")),
            (None, Some(m)) if !(m.is_finite() && m > 0.0) => {
                return Err(DemError::param(format!("{f}.mass"), m, "must be finite and > 0 kg"))
            }
            (Some(c), None) if c > (u32::MAX / 4) as u64 => {
                return Err(DemError::param(format!("{f}.count"), c as f64, "too many particles"))
            }
            _ => {}
        }
        if let Some(r) = self.rate {
            if !(r.is_finite() && r > 0.0) {
                return Err(DemError::param(format!("{f}.rate"), r, "must be finite and > 0 (1/s or kg/s)"));
            }
        }
        if !(self.start_time.is_finite() && self.start_time >= 0.0) {
            return Err(DemError::param(format!("{f}.start_time"), self.start_time, "must be finite and >= 0 s"));
        }
        if let Some(q) = self.orientation {
            let n = q.iter().map(|v| v * v).sum::<f64>().sqrt();
            if !(n.is_finite() && (n - 1.0).abs() < 1e-6) {
                return Err(DemError::param(format!("{f}.orientation"), n, "must be a unit quaternion (w, x, y, z)"));
            }
        }
        if !self.velocity.iter().all(|v| v.is_finite()) {
            return Err(DemError::config(format!("{f}.velocity"), "must be finite"));
        }
        if self.max_attempts == 0 {
            return Err(DemError::param(format!("{f}.max_attempts"), 0.0, "must be >= 1"));
        }
        if !(self.interval.is_finite() && self.interval > 0.0) {
            return Err(DemError::param(format!("{f}.interval"), self.interval, "must be finite and > 0 s"));
        }
        Ok(())
    }
}

/// Range of a factory parameter: (min, max, min excluded, max excluded).
pub(crate) type ParamRange = (f64, f64, bool, bool);

const ANY: ParamRange = (f64::NEG_INFINITY, f64::INFINITY, false, false);
const NONNEG: ParamRange = (0.0, f64::INFINITY, false, false);
const POS: ParamRange = (0.0, f64::INFINITY, true, false);

/// A sweepable factory parameter: key (after `NAME.factory.`), unit, integer?, range, what.
pub(crate) struct FactoryParam {
    pub key: &'static str,
    pub unit: &'static str,
    pub integer: bool,
    pub range: ParamRange,
    pub what: &'static str,
}

const fn fp(
    key: &'static str,
    unit: &'static str,
    integer: bool,
    range: ParamRange,
    what: &'static str,
) -> FactoryParam {
    FactoryParam { key, unit, integer, range, what }
}

impl FactorySpec {
    /// The numeric parameters a design sweep may set (FMU parameters `NAME.factory.KEY`):
    /// `count`, `mass` (0 = use the other), `rate` (0 = all at once), `start_time`, `seed`,
    /// `coarse_graining`, the size (`size.value`, or `size.mean` and `size.std_dev`; none for
    /// mass fractions), the region (`region.min.x` … `region.max.z`, or `region.base.x|y|z`,
    /// `region.radius`, `region.height`) and `velocity.x|y|z`. The list depends on the kinds of
    /// size and region only, not on the values.
    pub(crate) fn param_list(&self) -> Vec<FactoryParam> {
        let size_unit = if self.shape.is_some() { "1" } else { "m" };
        let mut v = vec![
            fp("count", "1", true, (0.0, (u32::MAX / 4) as f64, false, false), "total number (0 = use mass)"),
            fp("mass", "kg", false, NONNEG, "total mass (0 = use count)"),
            fp(
                "rate",
                "1/s or kg/s",
                false,
                NONNEG,
                "insertion rate, per second with count, kg/s with mass (0 = all at once)",
            ),
            fp("start_time", "s", false, NONNEG, "time of the first insertion"),
            fp("seed", "1", true, (0.0, 9_007_199_254_740_992.0, false, false), "random seed"),
            fp("coarse_graining", "1", false, POS, "coarse-graining (size amplification) factor"),
        ];
        match self.size {
            SizeDistribution::Fixed { .. } => {
                v.push(fp("size.value", size_unit, false, POS, "particle radius (spheres) or shape scale"))
            }
            SizeDistribution::Normal { .. } => {
                v.push(fp("size.mean", size_unit, false, POS, "mean radius (spheres) or shape scale"));
                v.push(fp("size.std_dev", size_unit, false, NONNEG, "standard deviation of the radius or scale"));
            }
            SizeDistribution::MassFractions { .. } => {}
        }
        match self.region {
            Region::Box { .. } => {
                for (k, w) in [
                    ("region.min.x", "region lower corner x"),
                    ("region.min.y", "region lower corner y"),
                    ("region.min.z", "region lower corner z"),
                    ("region.max.x", "region upper corner x"),
                    ("region.max.y", "region upper corner y"),
                    ("region.max.z", "region upper corner z"),
                ] {
                    v.push(fp(k, "m", false, ANY, w));
                }
            }
            Region::Cylinder { .. } => {
                for (k, w) in [
                    ("region.base.x", "region base centre x"),
                    ("region.base.y", "region base centre y"),
                    ("region.base.z", "region base centre z"),
                ] {
                    v.push(fp(k, "m", false, ANY, w));
                }
                v.push(fp("region.radius", "m", false, POS, "region (cylinder) radius"));
                v.push(fp("region.height", "m", false, POS, "region (cylinder) height"));
            }
        }
        for (k, w) in [
            ("velocity.x", "initial velocity x"),
            ("velocity.y", "initial velocity y"),
            ("velocity.z", "initial velocity z"),
        ] {
            v.push(fp(k, "m/s", false, ANY, w));
        }
        v
    }

    fn slot(&mut self, key: &str) -> Option<&mut f64> {
        let axis = |k: &str| match k.rsplit('.').next() {
            Some("x") => Some(0),
            Some("y") => Some(1),
            Some("z") => Some(2),
            _ => None,
        };
        match (key, &mut self.size, &mut self.region) {
            ("size.value", SizeDistribution::Fixed { value }, _) => Some(value),
            ("size.mean", SizeDistribution::Normal { mean, .. }, _) => Some(mean),
            ("size.std_dev", SizeDistribution::Normal { std_dev, .. }, _) => Some(std_dev),
            (k, _, Region::Box { min, .. }) if k.starts_with("region.min.") => axis(k).map(|a| &mut min[a]),
            (k, _, Region::Box { max, .. }) if k.starts_with("region.max.") => axis(k).map(|a| &mut max[a]),
            (k, _, Region::Cylinder { base, .. }) if k.starts_with("region.base.") => axis(k).map(|a| &mut base[a]),
            ("region.radius", _, Region::Cylinder { radius, .. }) => Some(radius),
            ("region.height", _, Region::Cylinder { height, .. }) => Some(height),
            (k, _, _) if k.starts_with("velocity.") => axis(k).map(|a| &mut self.velocity[a]),
            ("start_time", _, _) => Some(&mut self.start_time),
            ("coarse_graining", _, _) => Some(&mut self.coarse_graining),
            _ => None,
        }
    }

    /// Value of the parameter `key` (see [`FactorySpec::param_list`]).
    pub(crate) fn param(&self, key: &str) -> Option<f64> {
        match key {
            "count" => Some(self.count.unwrap_or(0) as f64),
            "mass" => Some(self.mass.unwrap_or(0.0)),
            "rate" => Some(self.rate.unwrap_or(0.0)),
            "seed" => Some(self.seed as f64),
            k => self.clone().slot(k).map(|v| *v),
        }
    }

    /// Set the parameter `key` (ranges are the caller's; `count` or `mass` > 0 clears the
    /// other); `false` if there is no such parameter.
    pub(crate) fn set_param(&mut self, key: &str, v: f64) -> bool {
        match key {
            "count" => {
                self.count = (v > 0.0).then_some(v as u64);
                if v > 0.0 {
                    self.mass = None;
                }
            }
            "mass" => {
                self.mass = (v > 0.0).then_some(v);
                if v > 0.0 {
                    self.count = None;
                }
            }
            "rate" => self.rate = (v > 0.0).then_some(v),
            "seed" => self.seed = v as u64,
            k => match self.slot(k) {
                Some(x) => *x = v,
                None => return false,
            },
        }
        true
    }
}

/// What a factory has done so far.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FactoryReport {
    /// Factory name.
    pub name: String,
    /// Bodies (spheres or clumps) placed.
    pub placed: u64,
    /// Their mass [kg].
    pub placed_mass: f64,
    /// Bodies that found no free place within `max_attempts`.
    pub failed: u64,
    /// Target reached (or given up)?
    pub done: bool,
}

/// A factory in a world.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FactoryState {
    /// Kept as TOML text in saved states: its tagged enums need a self-describing format.
    #[serde(with = "spec_as_toml")]
    spec: FactorySpec,
    material: MaterialId,
    #[serde(with = "size_as_toml")]
    size: SizeSpec,
    shape: Option<u32>,
    rng: SplitMix64,
    report: FactoryReport,
    next_time: f64,
    /// Smallest and mean sphere radius it can create [m].
    radius_min: f64,
    radius_mean: f64,
}

impl FactoryState {
    /// Validate `spec` against the world's shapes and materials.
    pub(crate) fn new(spec: FactorySpec, clumps: &ClumpSet, materials: &MaterialTable) -> Result<Self, DemError> {
        spec.validate()?;
        let f = format!("factories.{}", spec.name);
        let shape = match &spec.shape {
            Some(n) => Some(clumps.shape_index(n).ok_or_else(|| {
                DemError::config(format!("{f}.shape"), format!("no shape `{n}` (define it in [[shapes]])"))
            })? as u32),
            None => None,
        };
        if spec.material.0 as usize >= materials.len() {
            return Err(DemError::config(format!("{f}.material"), format!("unknown material id {}", spec.material.0)));
        }
        let mut spec = spec;
        let size = spec.size_spec();
        let (mut radius_min, mut radius_mean) = (size.min(), size.mean());
        if let Some(s) = shape {
            let sh = &clumps.shapes()[s as usize];
            spec.material = MaterialId(sh.material);
            radius_min *= sh.min_radius();
            radius_mean *= sh.spheres.iter().map(|x| x.radius).sum::<f64>() / sh.spheres.len() as f64;
        }
        Ok(Self {
            material: spec.material,
            radius_min,
            radius_mean,
            size: spec.size_spec(),
            rng: SplitMix64::new(spec.seed),
            report: FactoryReport { name: spec.name.clone(), placed: 0, placed_mass: 0.0, failed: 0, done: false },
            next_time: spec.start_time,
            shape,
            spec,
        })
    }

    /// Rayleigh time of the smallest sphere this factory can create [s].
    pub(crate) fn rayleigh_time(&self, materials: &MaterialTable) -> f64 {
        materials.material(self.material).rayleigh_time(self.radius_min)
    }

    /// The material, smallest sphere radius [m] and lightest body mass [kg] this factory can
    /// create (for the impact-time limits).
    pub(crate) fn lightest_body(&self, clumps: &ClumpSet, materials: &MaterialTable) -> (u16, f64, f64) {
        let smin = self.size.min();
        let mass = match self.shape {
            Some(s) => clumps.shapes()[s as usize].mass() * smin.powi(3),
            None => materials.material(self.material).density * 4.0 / 3.0 * std::f64::consts::PI * smin.powi(3),
        };
        (self.material.0, self.radius_min, mass)
    }

    /// Mean sphere radius (for the default skin) [m].
    pub(crate) fn nominal_radius(&self) -> f64 {
        self.radius_mean
    }

    /// The factory as configured.
    #[must_use]
    pub fn spec(&self) -> &FactorySpec {
        &self.spec
    }

    /// Its report so far.
    #[must_use]
    pub fn report(&self) -> &FactoryReport {
        &self.report
    }
}

mod spec_as_toml {
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    pub fn serialize<S: Serializer>(v: &super::FactorySpec, s: S) -> Result<S::Ok, S::Error> {
        toml::to_string(v).map_err(serde::ser::Error::custom)?.serialize(s)
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<super::FactorySpec, D::Error> {
        toml::from_str(&String::deserialize(d)?).map_err(serde::de::Error::custom)
    }
}

mod size_as_toml {
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    #[derive(Serialize, Deserialize)]
    struct Wrap {
        size: super::SizeSpec,
    }

    pub fn serialize<S: Serializer>(v: &super::SizeSpec, s: S) -> Result<S::Ok, S::Error> {
        toml::to_string(&Wrap { size: v.clone() }).map_err(serde::ser::Error::custom)?.serialize(s)
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<super::SizeSpec, D::Error> {
        toml::from_str::<Wrap>(&String::deserialize(d)?).map(|w| w.size).map_err(serde::de::Error::custom)
    }
}

/// Local obstacle grid: sphere centres and radii hashed by cell.
struct Obstacles {
    cell: f64,
    map: HashMap<(i64, i64, i64), Vec<(Vec3, f64)>>,
}

impl Obstacles {
    fn key(&self, x: &Vec3) -> (i64, i64, i64) {
        ((x.x / self.cell).floor() as i64, (x.y / self.cell).floor() as i64, (x.z / self.cell).floor() as i64)
    }
    fn add(&mut self, x: Vec3, r: f64) {
        let k = self.key(&x);
        self.map.entry(k).or_default().push((x, r));
    }
    fn free(&self, x: &Vec3, r: f64) -> bool {
        let (i, j, k) = self.key(x);
        for di in -1..=1 {
            for dj in -1..=1 {
                for dk in -1..=1 {
                    if let Some(v) = self.map.get(&(i + di, j + dj, k + dk)) {
                        if v.iter().any(|(y, ry)| (y - x).norm_squared() < (r + ry) * (r + ry)) {
                            return false;
                        }
                    }
                }
            }
        }
        true
    }
}

/// Uniform random rotation (Shoemake 1992, "Uniform random rotations", Graphics Gems III).
fn random_rotation(rng: &mut SplitMix64) -> UnitQuaternion<f64> {
    let (u1, u2, u3) = (rng.uniform(), rng.uniform(), rng.uniform());
    let tau = 2.0 * std::f64::consts::PI;
    let (a, b) = ((1.0 - u1).sqrt(), u1.sqrt());
    UnitQuaternion::new_normalize(Quaternion::new(
        b * (tau * u3).cos(),
        a * (tau * u2).sin(),
        a * (tau * u2).cos(),
        b * (tau * u3).sin(),
    ))
}

impl World {
    /// Reports of the factories.
    #[must_use]
    pub fn factory_reports(&self) -> Vec<FactoryReport> {
        self.factories.iter().map(|f| f.report.clone()).collect()
    }

    /// The first settling-phase factory that has not finished, if any.
    pub(crate) fn pending_settling_factory(&self) -> Option<&FactoryState> {
        self.factories.iter().find(|f| f.spec.phase == FactoryPhase::Settling && !f.report.done)
    }

    /// Let every due factory of the current phase insert at time `t` [s] (called before each step).
    pub(crate) fn run_factories(&mut self, t: f64) -> Result<(), DemError> {
        for k in 0..self.factories.len() {
            let f = &self.factories[k];
            let in_phase = (f.spec.phase == FactoryPhase::Run) == self.running;
            if !in_phase || f.report.done || t + 1e-12 < f.next_time {
                continue;
            }
            self.run_factory(k, t)?;
        }
        Ok(())
    }

    fn run_factory(&mut self, k: usize, t: f64) -> Result<(), DemError> {
        let mut st = self.factories[k].clone();
        let spec = &st.spec;
        let horizon = t - spec.start_time + spec.interval;
        // Amount due by the end of this interval, in bodies or kg.
        let (by_count, total) = match (spec.count, spec.mass) {
            (Some(c), _) => (true, c as f64),
            (None, Some(m)) => (false, m),
            _ => unreachable!("validated"),
        };
        let due = spec.rate.map_or(total, |r| (r * horizon).min(total));
        // Bounding radius of the largest body (for the region margin and the obstacle cells).
        let shape = st.shape.map(|s| self.clumps.shapes()[s as usize].clone());
        let smax = st.size.max();
        let body_r = shape.as_ref().map_or(smax, |sh| sh.bounding_radius() * smax);
        let sphere_max =
            shape.as_ref().map_or(smax, |sh| sh.spheres.iter().map(|s| s.radius).fold(0.0, f64::max) * smax);
        let p = &self.particles;
        let rmax_world = p.radius.iter().copied().fold(0.0, f64::max);
        let (lo, hi) = spec.region.bounds();
        let margin = rmax_world + 2.0 * body_r;
        let mut obs = Obstacles { cell: 2.0 * rmax_world.max(sphere_max).max(1e-9), map: HashMap::new() };
        for i in 0..p.len() {
            let x = p.pos[i];
            if (0..3).all(|a| x[a] > lo[a] - margin && x[a] < hi[a] + margin) {
                obs.add(x, p.radius[i]);
            }
        }
        let done_amount = |r: &FactoryReport| if by_count { (r.placed + r.failed) as f64 } else { r.placed_mass };
        let vel = spec.velocity;
        while done_amount(&st.report) < due - 1e-12 * total.max(1.0) {
            let s = st.size.draw(&mut st.rng);
            let q = match st.spec.orientation {
                Some(q) => UnitQuaternion::new_normalize(Quaternion::new(q[0], q[1], q[2], q[3])),
                None => random_rotation(&mut st.rng),
            };
            let mut placed = false;
            for _ in 0..st.spec.max_attempts {
                let (r, members): (f64, Vec<(Vec3, f64)>) = match &shape {
                    None => (s, vec![(Vec3::zeros(), s)]),
                    Some(sh) => {
                        let qb = q * sh.frame;
                        (
                            sh.bounding_radius() * s,
                            sh.body_offsets
                                .iter()
                                .zip(&sh.spheres)
                                .map(|(b, m)| (qb * (b * s), m.radius * s))
                                .collect(),
                        )
                    }
                };
                let Some(c) = st.spec.region.sample(r, &mut st.rng) else {
                    return Err(DemError::config(
                        format!("factories.{}.region", st.spec.name),
                        format!("too small for a body of bounding radius {r} m"),
                    ));
                };
                let clear = |x: &Vec3, rm: f64| {
                    obs.free(x, rm)
                        && !self.walls.iter().any(|w| w.contact(x, rm).is_some())
                        && !self.tools.iter().any(|t| t.contact(x, rm).is_some())
                };
                if members.iter().all(|(o, rm)| clear(&(c + o), *rm)) {
                    let mass = match st.shape {
                        None => {
                            let sp =
                                ParticleSpec { pos: c.into(), vel, omega: [0.0; 3], radius: s, material: st.material };
                            self.insert_particle(&sp)
                                .map_err(|e| DemError::config(format!("factories.{}", st.spec.name), e.to_string()))?;
                            self.materials.material(st.material).density * 4.0 / 3.0 * std::f64::consts::PI * s.powi(3)
                        }
                        Some(si) => {
                            let pl = ClumpPlacement {
                                shape: si,
                                scale: s,
                                pos: c.into(),
                                quat: [q.w, q.i, q.j, q.k],
                                vel,
                                omega: [0.0; 3],
                            };
                            self.insert_clump(&pl)
                                .map_err(|e| DemError::config(format!("factories.{}", st.spec.name), e.to_string()))?;
                            shape.as_ref().map_or(0.0, |sh| sh.mass()) * s.powi(3)
                        }
                    };
                    for (o, rm) in &members {
                        obs.add(c + o, *rm);
                    }
                    st.report.placed += 1;
                    st.report.placed_mass += mass;
                    placed = true;
                    break;
                }
            }
            if !placed {
                st.report.failed += 1;
                if !by_count {
                    // A mass target cannot count failures as progress: stop this interval.
                    break;
                }
            }
        }
        st.report.done = done_amount(&st.report) >= total - 1e-12 * total.max(1.0);
        st.next_time = if st.spec.rate.is_some() { st.next_time + st.spec.interval } else { f64::INFINITY };
        if st.spec.rate.is_none() {
            st.report.done = true;
        }
        self.factories[k] = st;
        Ok(())
    }
}
