//! The particle sections of a scenario: `[[materials]]` (particle materials besides the soil,
//! e.g. seeds), `[[shapes]]` (clump shapes: a sphere list or a library name, each of the soil or
//! of a named material), `[[factories]]`, `[bed] file` (a saved bed) and `[[furrows]]`; their
//! validation and how they enter the world builder.
//!
//! A `[[materials]]` entry is mixed with every other material before the run (E*, G*, damping
//! from restitution, as `material.rs` mixes the soil): `with_soil` (required) is its pair with
//! the soil, `with_self` with itself (default: `with_soil`), `with_tool` with every tool body
//! (default `[soil_tool]`), `with_wall` with the container (default `[soil_wall]`), `with_straw`
//! with the straw (default the straw's `straw_soil`); two different `[[materials]]` meet with
//! `[soil_soil]`. Each pair takes the contact-law keys of `[soil_soil]` (`normal`, `cohesion`,
//! `rolling`).
//!
//! ```toml
//! [[materials]]
//! name = "seed"                 # shapes refer to it
//! density = 1180.0              # kg/m3
//! youngs_modulus = 2.6e8        # Pa
//! poisson = 0.25
//! with_soil = { restitution = 0.4, friction = 0.35, rolling_friction = 0.05 }
//! with_self = { restitution = 0.5, friction = 0.3 }
//!
//! [[shapes]]
//! name = "clod"
//! spheres = [ { offset = [-0.004, 0.0, 0.0], radius = 0.005 },
//!             { offset = [0.004, 0.0, 0.0], radius = 0.005 } ]
//! [[shapes]]
//! name = "soy"
//! library = "soybean_5"        # see clump::LIBRARY; `scale` multiplies it (default 1)
//! material = "seed"             # default "soil"
//!
//! [[factories]]
//! name = "pour"
//! region = { kind = "cylinder", base = [0.05, 0.05, 0.1], radius = 0.02, height = 0.03 }
//! shape = "clod"                # none: spheres
//! # material = "seed"           # spheres only: "soil" (default) or a [[materials]] name;
//! #                             # a shape factory takes its shape's material
//! size = { kind = "normal", mean = 1.0, std_dev = 0.05 }   # spheres: radius [m]; shapes: scale
//! coarse_graining = 1.0
//! count = 200                   # or mass = 0.5 (kg)
//! rate = 1000.0                 # 1/s with count, kg/s with mass; none: all at once
//! start_time = 0.2              # s, on the clock of `phase`
//! phase = "settling"            # "settling" (default): while the bed settles, time from the
//! #                             # start of settling; settling does not end before it has
//! #                             # finished, and a factory still unfinished when bed.settle_time
//! #                             # is up is an error. "run": co-simulation time, after settling
//! orientation = [1.0, 0.0, 0.0, 0.0]   # none: random
//! velocity = [0.0, 0.0, -0.5]
//! # FMU parameters (fixed, applied when the world is built): pour.factory.count, .mass, .rate,
//! # .start_time, .seed, .coarse_graining, .size.value or .size.mean/.size.std_dev,
//! # .region.min.x … .region.max.z (box) or .region.base.x|y|z/.region.radius/.region.height
//! # (cylinder), .velocity.x|y|z (FactorySpec::param_list)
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
use crate::material::Material;
use crate::material::MaterialId;
use crate::particles::ParticleSpec;
use crate::scenario::{PairSpec, Scenario};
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
    /// Material: `"soil"` (default) or the name of a `[[materials]]` entry.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub material: Option<String>,
}

/// A particle material besides the soil (`[[materials]]`), with its pairs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ParticleMaterialSpec {
    /// Name (shapes refer to it; letters, digits, `_`).
    pub name: String,
    /// Density [kg/m³].
    pub density: f64,
    /// Young's modulus [Pa].
    pub youngs_modulus: f64,
    /// Poisson's ratio [1].
    pub poisson: f64,
    /// Pair with the soil.
    pub with_soil: PairSpec,
    /// Pair with itself (default: `with_soil`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub with_self: Option<PairSpec>,
    /// Pair with the tool bodies (default: `[soil_tool]`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub with_tool: Option<PairSpec>,
    /// Pair with the container walls (default: `[soil_wall]`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub with_wall: Option<PairSpec>,
    /// Pair with the straw (default: the straw's `straw_soil`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub with_straw: Option<PairSpec>,
}

impl ParticleMaterialSpec {
    /// The material.
    #[must_use]
    pub fn material(&self) -> Material {
        Material { density: self.density, youngs_modulus: self.youngs_modulus, poisson: self.poisson }
    }
}

/// Material names a `[[materials]]` entry may not take.
const TAKEN: &[&str] = &["soil", "tool", "wall", crate::straw::STRAW_MATERIAL];

/// Material ids of the bodies and the straw, for the pairs of `[[materials]]`.
pub(crate) struct BodyMaterials {
    /// Container walls.
    pub wall: MaterialId,
    /// Every tool material (the default and the tools' own).
    pub tools: Vec<MaterialId>,
    /// Straw, if laid.
    pub straw: Option<MaterialId>,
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
    for (k, m) in s.materials.iter().enumerate() {
        let f = format!("materials[{k}]");
        let n = &m.name;
        if n.is_empty() || !n.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') {
            return Err(DemError::config(
                format!("{f}.name"),
                format!("`{n}` must be non-empty letters, digits and _"),
            ));
        }
        if TAKEN.contains(&n.as_str())
            || s.tools.iter().any(|t| &t.name == n)
            || s.materials[..k].iter().any(|o| &o.name == n)
        {
            return Err(DemError::config(
                format!("{f}.name"),
                format!("`{n}` is already a material (soil, tool, wall, straw, a tool name or an earlier entry)"),
            ));
        }
        let p = format!("materials.{n}");
        m.material().validate(&p)?;
        m.with_soil.validate(&format!("{p}.with_soil"))?;
        for (key, pair) in [
            ("with_self", &m.with_self),
            ("with_tool", &m.with_tool),
            ("with_wall", &m.with_wall),
            ("with_straw", &m.with_straw),
        ] {
            if let Some(pair) = pair {
                pair.validate(&format!("{p}.{key}"))?;
            }
        }
    }
    for (k, sh) in s.shapes.iter().enumerate() {
        if let Some(m) = &sh.material {
            if m != "soil" && !s.materials.iter().any(|x| &x.name == m) {
                return Err(DemError::config(
                    format!("shapes.{}.material", sh.name),
                    format!("`{m}` is neither `soil` nor a [[materials]] entry"),
                ));
            }
        }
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
        if let Some(m) = &f.material_name {
            let fld = format!("factories.{}.material", f.name);
            if f.shape.is_some() {
                return Err(DemError::config(
                    fld,
                    "a shape factory takes its shape's material; set `material` on the [[shapes]] entry",
                ));
            }
            if m != "soil" && !s.materials.iter().any(|x| &x.name == m) {
                let known: Vec<&str> =
                    std::iter::once("soil").chain(s.materials.iter().map(|x| x.name.as_str())).collect();
                return Err(DemError::config(fld, format!("unknown material `{m}` (known: {})", known.join(", "))));
            }
        }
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
pub(crate) fn add_to_builder(
    s: &Scenario,
    b: &mut WorldBuilder,
    soil: MaterialId,
    bodies: &BodyMaterials,
) -> Result<(), DemError> {
    let own = add_materials(s, b, soil, bodies)?;
    for sh in &s.shapes {
        let mat = match sh.material.as_deref() {
            None | Some("soil") => soil,
            Some(m) => own.iter().find(|(n, _)| n == m).map(|x| x.1).expect("checked by validate"),
        };
        b.add_shape(&sh.name, &sh.spheres()?, mat)?;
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
        // In cell order, so a contact pass reads neighbours near each other in memory
        // (`grid::cell_order`); the bed's particles have no ids a scenario refers to.
        let (spheres, clumps) = data.in_cell_order();
        for sp in spheres {
            b.add_particle(ParticleSpec {
                pos: sp.pos,
                vel: sp.vel,
                omega: sp.omega,
                radius: sp.radius,
                material: soil,
            });
        }
        for c in clumps {
            let shape = b.shape_index(&c.shape).expect("added above");
            b.add_clump(ClumpPlacement { shape, scale: c.scale, pos: c.pos, quat: c.quat, vel: c.vel, omega: c.omega });
        }
    }
    for f in &s.factories {
        let mut f = f.clone();
        f.material = match f.material_name.as_deref() {
            None | Some("soil") => soil,
            Some(m) => own.iter().find(|(n, _)| n == m).map(|x| x.1).expect("checked by validate"),
        };
        b.add_factory(f);
    }
    for (k, fu) in s.furrows.iter().enumerate() {
        for f in fu.ridge_factories(&format!("furrow{k}"), s.bed.radius, s.soil.density, soil) {
            b.add_factory(f);
        }
    }
    Ok(())
}

/// Add the `[[materials]]` entries and their pairs; returns (name, id) of each.
fn add_materials(
    s: &Scenario,
    b: &mut WorldBuilder,
    soil: MaterialId,
    bodies: &BodyMaterials,
) -> Result<Vec<(String, MaterialId)>, DemError> {
    let mut ids: Vec<(String, MaterialId)> = Vec::new();
    for m in &s.materials {
        let id = b.add_material(&m.name, m.material())?;
        let mut pairs = vec![(soil, m.with_soil), (id, m.with_self.unwrap_or(m.with_soil))];
        pairs.push((bodies.wall, m.with_wall.unwrap_or(s.soil_wall)));
        pairs.extend(bodies.tools.iter().map(|&t| (t, m.with_tool.unwrap_or(s.soil_tool))));
        if let (Some(straw), Some(st)) = (bodies.straw, &s.straw) {
            pairs.push((straw, m.with_straw.unwrap_or(st.straw_soil)));
        }
        pairs.extend(ids.iter().map(|(_, other)| (*other, s.soil_soil)));
        for (other, p) in pairs {
            b.set_interaction(id, other, p.interaction())?;
            b.set_contact_laws(id, other, p.laws())?;
        }
        ids.push((m.name.clone(), id));
    }
    Ok(ids)
}

/// Cut the scenario's furrows into the built world.
pub(crate) fn cut_furrows(s: &Scenario, w: &mut World) -> Result<(), DemError> {
    for (k, fu) in s.furrows.iter().enumerate() {
        w.cut_furrow(fu).map_err(|e| DemError::config(format!("furrows[{k}]"), e.to_string()))?;
    }
    Ok(())
}
