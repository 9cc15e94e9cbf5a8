//! The particle sections of a scenario: `[[shapes]]` (clump shapes: a sphere list or a library
//! name), `[[factories]]`, `[bed] file` (a saved bed) and `[[furrows]]`; their validation and
//! how they enter the world builder.
//!
//! ```toml
//! [[shapes]]
//! name = "clod"
//! spheres = [ { offset = [-0.004, 0.0, 0.0], radius = 0.005 },
//!             { offset = [0.004, 0.0, 0.0], radius = 0.005 } ]
//! [[shapes]]
//! name = "soy"
//! library = "soybean_5"        # see clump::LIBRARY; `scale` multiplies it (default 1)
//!
//! [[factories]]
//! name = "pour"
//! region = { kind = "cylinder", base = [0.05, 0.05, 0.1], radius = 0.02, height = 0.03 }
//! shape = "clod"                # none: spheres
//! size = { kind = "normal", mean = 1.0, std_dev = 0.05 }   # spheres: radius [m]; shapes: scale
//! coarse_graining = 1.0
//! count = 200                   # or mass = 0.5 (kg)
//! rate = 1000.0                 # 1/s with count, kg/s with mass; none: all at once
//! orientation = [1.0, 0.0, 0.0, 0.0]   # none: random
//! velocity = [0.0, 0.0, -0.5]
//!
//! [[furrows]]
//! start = [0.0, 0.05]
//! end = [0.1, 0.05]
//! profile = { kind = "v", depth = 0.02, top_width = 0.04 }  # or trapezoid, or ridges
//! ```

use std::path::PathBuf;

use serde::{Deserialize, Serialize};

use crate::bed_file::BedData;
use crate::clump::{self, ClumpPlacement, ShapeSphere};
use crate::error::DemError;
use crate::furrow::FurrowProfile;
use crate::material::MaterialId;
use crate::particles::ParticleSpec;
use crate::scenario::Scenario;
use crate::world::{World, WorldBuilder};

/// A clump shape of the scenario.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShapeSpec {
    /// Name (factories refer to it).
    pub name: String,
    /// Spheres in the shape frame (give this or `library`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub spheres: Option<Vec<ShapeSphere>>,
    /// A built-in shape (`clump::LIBRARY`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub library: Option<String>,
    /// Factor on the offsets and radii [1].
    #[serde(default = "one")]
    pub scale: f64,
}

fn one() -> f64 {
    1.0
}

impl ShapeSpec {
    /// The spheres (scaled), or an error naming `shapes.NAME`.
    pub fn spheres(&self) -> Result<Vec<ShapeSphere>, DemError> {
        let f = format!("shapes.{}", self.name);
        if !(self.scale.is_finite() && self.scale > 0.0) {
            return Err(DemError::param(format!("{f}.scale"), self.scale, "must be finite and > 0"));
        }
        let list = match (&self.spheres, &self.library) {
            (Some(s), None) => s.clone(),
            (None, Some(l)) => clump::library(l).ok_or_else(|| {
                DemError::config(
                    format!("{f}.library"),
                    format!("unknown shape `{l}` (known: {})", clump::LIBRARY.join(", ")),
                )
            })?,
            _ => return Err(DemError::config(f, "give either spheres or library")),
        };
        Ok(list
            .into_iter()
            .map(|s| ShapeSphere { offset: s.offset.map(|v| v * self.scale), radius: s.radius * self.scale })
            .collect())
    }
}

/// Validate shapes, factories and furrows (errors name the entry).
pub(crate) fn validate(s: &Scenario) -> Result<(), DemError> {
    for (k, sh) in s.shapes.iter().enumerate() {
        if s.shapes[..k].iter().any(|o| o.name == sh.name) {
            return Err(DemError::config(format!("shapes[{k}].name"), format!("duplicate shape name `{}`", sh.name)));
        }
        clump::mass_properties(&sh.spheres()?, &format!("shapes.{}", sh.name)).map(|_| ())?;
    }
    for (k, f) in s.factories.iter().enumerate() {
        if s.factories[..k].iter().any(|o| o.name == f.name) {
            return Err(DemError::config(
                format!("factories[{k}].name"),
                format!("duplicate factory name `{}`", f.name),
            ));
        }
        f.validate()?;
        if let Some(n) = &f.shape {
            if !s.shapes.iter().any(|sh| &sh.name == n) {
                return Err(DemError::config(
                    format!("factories.{}.shape", f.name),
                    format!("no [[shapes]] entry `{n}`"),
                ));
            }
        }
    }
    for (k, fu) in s.furrows.iter().enumerate() {
        fu.validate(&format!("furrows[{k}]"))?;
        if s.bed.file.is_none() && !matches!(fu.profile, FurrowProfile::Ridges { .. }) {
            return Err(DemError::config(
                format!("furrows[{k}]"),
                "a furrow is cut into a settled bed: give bed.file (build one with the build_bed example)",
            ));
        }
    }
    Ok(())
}

/// The path of `bed.file`, resolved against the scenario's directory.
#[must_use]
pub fn bed_path(s: &Scenario) -> Option<PathBuf> {
    let f = s.bed.file.as_ref()?;
    let p = PathBuf::from(f);
    Some(if p.is_absolute() { p } else { s.base_dir.clone().unwrap_or_default().join(p) })
}

/// Add shapes, the saved bed, factories and ridge factories of `s` to the builder.
pub(crate) fn add_to_builder(s: &Scenario, b: &mut WorldBuilder, soil: MaterialId) -> Result<(), DemError> {
    for sh in &s.shapes {
        b.add_shape(&sh.name, &sh.spheres()?, soil)?;
    }
    if let Some(path) = bed_path(s) {
        let data = BedData::read(&path)?;
        let name = path.display().to_string();
        for (n, spheres) in &data.shapes {
            match s.shapes.iter().find(|x| &x.name == n) {
                Some(sh) if sh.spheres()? != *spheres => {
                    return Err(DemError::BedFile {
                        path: name.clone(),
                        reason: format!("shape `{n}` differs from the scenario's [[shapes]] entry of that name"),
                    })
                }
                Some(_) => {}
                None => {
                    b.add_shape(n, spheres, soil)?;
                }
            }
        }
        for sp in &data.spheres {
            b.add_particle(ParticleSpec {
                pos: sp.pos,
                vel: sp.vel,
                omega: sp.omega,
                radius: sp.radius,
                material: soil,
            });
        }
        for c in &data.clumps {
            let shape = b.shape_index(&c.shape).expect("added above");
            b.add_clump(ClumpPlacement { shape, scale: c.scale, pos: c.pos, quat: c.quat, vel: c.vel, omega: c.omega });
        }
    }
    for f in &s.factories {
        let mut f = f.clone();
        f.material = soil;
        b.add_factory(f);
    }
    for (k, fu) in s.furrows.iter().enumerate() {
        for f in fu.ridge_factories(&format!("furrow{k}"), s.bed.radius, s.soil.density, soil) {
            b.add_factory(f);
        }
    }
    Ok(())
}

/// Cut the scenario's furrows into the built world.
pub(crate) fn cut_furrows(s: &Scenario, w: &mut World) -> Result<(), DemError> {
    for (k, fu) in s.furrows.iter().enumerate() {
        w.cut_furrow(fu).map_err(|e| DemError::config(format!("furrows[{k}]"), e.to_string()))?;
    }
    Ok(())
}
