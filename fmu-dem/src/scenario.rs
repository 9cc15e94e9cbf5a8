//! Configuration of a DEM case (serde + TOML, unknown keys refused): materials (soil, tool
//! steel, wall), pair interactions and contact laws (soil–soil, soil–tool, soil–wall), the
//! container box, the bed, the tools, the solver settings and an optional moisture table;
//! validation with errors naming the dotted field; and the table of numeric parameters a user
//! may sweep (`param_names` / `set_param`), whose names are the TOML key paths (tools by name:
//! `NAME.material.youngs_modulus`), except `soil.moisture` (key `[soil_moisture] moisture`).
//!
//! Particle materials besides the soil, clump shapes, particle factories (with their
//! `NAME.factory.KEY` parameters), saved beds and furrows (`[[materials]]`, `[[shapes]]`,
//! `[[factories]]`, `[bed] file`, `[[furrows]]`) are described in `scenario_particles.rs`.
//!
//! A complete scenario (units: SI; optional keys shown with their defaults where useful):
//!
//! ```
//! use fmu_dem::{Scenario, World};
//! let toml = r#"
//! [soil]                      # particle material
//! density = 2500.0            # kg/m3
//! youngs_modulus = 5.0e6      # Pa
//! poisson = 0.3
//! [tool]                      # default tool material (steel)
//! density = 7850.0
//! youngs_modulus = 2.0e11
//! poisson = 0.3
//! [wall]                      # container walls
//! density = 7850.0
//! youngs_modulus = 2.0e11
//! poisson = 0.3
//! [soil_soil]
//! restitution = 0.5
//! friction = 0.5
//! rolling_friction = 0.0      # optional, CDT rolling friction
//! [soil_tool]
//! restitution = 0.5
//! friction = 0.4
//! [soil_wall]
//! restitution = 0.5
//! friction = 0.3
//! [container]
//! min_corner = [0.0, 0.0, 0.0] # m, floor corner
//! size = [0.1, 0.1, 0.2]       # m, inner size; open top
//! removal_margin = 0.5         # m
//! [bed]
//! radius = 0.005               # m
//! count = 100                  # or fill_height = 0.03 (m)
//! seed = 1
//! settle_time = 2.0            # s, limit
//! settle_speed = 0.01          # m/s
//! spread = { kind = "uniform", half_width = 0.1 }   # or { kind = "normal", std_dev = 0.05 }
//! [simulation]
//! dt_fraction_of_rayleigh = 0.2  # or dt = 2e-5 (s); at most 0.4 T_R
//! max_speed = 50.0               # m/s, blow-up bound
//! gravity = 9.81                 # m/s2, along -z
//! skin = 0.00125                 # m, neighbour-list skin (default 0.25 bed.radius)
//! skin_max = 0.005               # m, adaptive skin cap (default 4 skin; = skin: fixed)
//! cell_order = false             # store the settled bed in cell order before the run
//! allow_normal_tension = false
//! [[tools]]
//! name = "roller"
//! shape = { type = "cylinder", radius = 0.02, half_length = 0.03 }  # axis = local y
//! position = [0.05, 0.05, 0.15]
//! quaternion = [1.0, 0.0, 0.0, 0.0]
//! [[tools]]
//! name = "plate"
//! shape = { type = "box", half_extents = [0.03, 0.03, 0.005] }
//! position = [0.05, 0.05, 0.18]
//! interaction = { restitution = 0.3, friction = 0.6 }  # own soil-plate contact
//! "#;
//! let mut s = Scenario::from_toml_str(toml)?;
//! s.set_param("soil.youngs_modulus", 1.0e7)?;
//! let world = World::new(&s)?;
//! assert_eq!(world.particle_count(), 100);
//! assert_eq!(world.tool_index("plate"), Some(1));
//! # Ok::<(), fmu_dem::DemError>(())
//! ```
//!
//! ## Contact laws per material pair
//!
//! Every pair section (`[soil_soil]`, `[soil_tool]`, `[soil_wall]`, a tool's `interaction`)
//! takes three optional keys choosing its sub-models; without them the pair is plain
//! Hertz–Mindlin (no slip) with CDT rolling friction, as before. `rolling_friction` stays the
//! μr of whichever rolling law.
//!
//! | key | value | sub-model |
//! |---|---|---|
//! | `normal` | `"hertz"` (default) | Hertz spring + Tsuji dashpot |
//! | | `{ kind = "eepa", plasticity_ratio, slope_exponent = 1.5, tensile_exponent, surface_energy, pull_off_force = 0.0, tangential_stiffness_multiplier = 1.0 }` | EEPA (λp [1] in [0, 1); n = 1.5 or 1; X ≥ 1; Δγ [J/m²]; f0 [N] ≤ 0; ξ > 0) |
//! | | `{ kind = "hysteretic", yield_strength }` | Walton–Braun spring, K1 = 5 R* Y (Y [Pa]), K2 = K1/e² |
//! | `cohesion` | `"none"` (default) | — |
//! | | `{ kind = "jkr", surface_energy }` | JKR, γ [J/m²] > 0, pull-off (3/2)πγR*, acts across the gap down to δc |
//! | | `{ kind = "linear", energy_density }` | EDEM Linear Cohesion V2, F = k π R* δ, k [J/m³] |
//! | `rolling` | `"cdt"` (default) | constant directional torque (EDEM standard, Type A) |
//! | | `{ kind = "epsd", damping }` | elastic–plastic spring–dashpot (Type C), ηr [1] ≥ 0 |
//!
//! Refused at initialization, naming the pair: `cohesion` other than none with EEPA (it has its
//! own adhesive branch), JKR with the hysteretic spring (JKR is a Hertz curve). The numeric
//! values become parameters named by their key path, e.g. `soil_soil.cohesion.surface_energy`,
//! `soil_soil.normal.plasticity_ratio`, `soil_soil.rolling.damping`.
//!
//! ## Moisture
//!
//! `[soil_moisture]` tabulates soil properties against moisture content [%] (wet or dry basis,
//! as the source table) and picks one moisture; the FMI parameter is `soil.moisture` [%], and
//! every column is interpolated linearly (see `moisture.rs`). Columns set `[soil]` (`density`,
//! `poisson`, `shear_modulus` or `youngs_modulus`) and the pairs listed in `pairs` (default
//! `["soil_soil"]`: `restitution`, `friction`, `rolling_friction`, `surface_energy` for JKR γ
//! or EEPA Δγ, `cohesion_energy_density` for linear cohesion, `yield_strength` for the hysteretic
//! spring); the parameters they set are not
//! listed separately. A moisture outside the table is an error naming the value and the range.
//!
//! ```
//! use fmu_dem::{CohesionLaw, Scenario, World};
//! let toml = r#"
//! [soil]
//! density = 2670.0
//! youngs_modulus = 7.5e7
//! poisson = 0.25
//! [tool]
//! density = 7850.0
//! youngs_modulus = 2.0e11
//! poisson = 0.3
//! [wall]
//! density = 7850.0
//! youngs_modulus = 2.0e11
//! poisson = 0.3
//! [soil_soil]
//! restitution = 0.6
//! friction = 0.5
//! rolling_friction = 0.1
//! cohesion = { kind = "linear", energy_density = 1.0e4 }
//! rolling = { kind = "epsd", damping = 0.3 }
//! [soil_tool]
//! restitution = 0.6
//! friction = 0.5
//! normal = { kind = "eepa", plasticity_ratio = 0.3, tensile_exponent = 2.69, surface_energy = 76.0, tangential_stiffness_multiplier = 0.59 }
//! [soil_wall]
//! restitution = 0.6
//! friction = 0.3
//! cohesion = { kind = "jkr", surface_energy = 0.55 }
//! [container]
//! size = [0.1, 0.1, 0.2]
//! [bed]
//! radius = 0.005
//! count = 50
//! [soil_moisture]
//! moisture = 9.0            # % -> FMI parameter soil.moisture
//! table = [                 # seed 003 Table 2 (sandy soil), cohesion strength in Pa
//!   { moisture = 1.0,  friction = 0.10, rolling_friction = 0.72, cohesion_energy_density = 11040.0 },
//!   { moisture = 6.0,  friction = 0.07, rolling_friction = 0.68, cohesion_energy_density = 8090.0 },
//!   { moisture = 12.0, friction = 0.02, rolling_friction = 0.66, cohesion_energy_density = 3260.0 },
//!   { moisture = 18.0, friction = 0.02, rolling_friction = 0.59, cohesion_energy_density = 3140.0 },
//! ]
//! "#;
//! let mut s = Scenario::from_toml_str(toml)?;
//! assert!((s.soil_soil.friction - 0.045).abs() < 1e-12);
//! s.set_param("soil.moisture", 12.0)?;
//! assert_eq!(s.soil_soil.cohesion, CohesionLaw::Linear { energy_density: 3260.0 });
//! assert!(s.param_names().iter().any(|p| p.name == "soil_tool.normal.plasticity_ratio"));
//! assert!(s.set_param("soil.moisture", 20.0).is_err());
//! let world = World::new(&s)?;
//! assert!(!world.materials().all_plain());
//! # Ok::<(), fmu_dem::DemError>(())
//! ```

//! ## Straw, bonds and measurements
//!
//! `[straw]` lays seed 001's straw mulch (chains of 5 rigid 5-sphere elements, `straw.rs`) on
//! the settled bed, as a mass per area; it needs `[bonds]`, the Bonding V2 parameters of the
//! bonds between straw elements (`bond.rs`), which also bonds listed particle-id `pairs` at
//! `formation_time`. `[measure]` configures the recorder (`measure/recorder.rs`): box zones,
//! tracked particles, a penetrometer (`tip = "flat"` or `"cone"`, the ASABE S313 30° cone;
//! `cone_angle_deg`, `shaft_diameter`) and a surface line; scalars are FMU outputs and
//! `results_dir` receives CSV files at the end of the run. `snapshot_every = N` (communication
//! steps) or `snapshot_interval = T` (s), with `snapshot_dir` (default `vtk` inside
//! `results_dir`), write VTK snapshots and a ParaView `snapshots.pvd` during the run
//! (`measure/snapshots.rs`); both are FMU parameters (`measure.snapshot_every`,
//! `measure.snapshot_interval`, 0 = off). The FMU lays the straw after the bed
//! settles (`World::lay_scenario_straw`).
//!
//! ```
//! # use fmu_dem::{Scenario, World};
//! # let base = r#"
//! # [soil]
//! # density = 2500.0
//! # youngs_modulus = 5.0e6
//! # poisson = 0.3
//! # [tool]
//! # density = 7850.0
//! # youngs_modulus = 2.0e11
//! # poisson = 0.3
//! # [wall]
//! # density = 7850.0
//! # youngs_modulus = 2.0e11
//! # poisson = 0.3
//! # [soil_soil]
//! # restitution = 0.5
//! # friction = 0.5
//! # [soil_tool]
//! # restitution = 0.5
//! # friction = 0.4
//! # [soil_wall]
//! # restitution = 0.5
//! # friction = 0.3
//! # [container]
//! # size = [0.12, 0.12, 0.2]
//! # [bed]
//! # radius = 0.005
//! # count = 100
//! # [simulation]
//! # dt = 1.0e-5
//! # "#;
//! let toml = format!("{base}{}", r#"
//! [straw]                       # seed 001, Section 2.3.1 and Table 2
//! material = { density = 153.0, youngs_modulus = 2.8e6, poisson = 0.4 }
//! straw_straw = { restitution = 0.21, friction = 0.19, rolling_friction = 0.09 }
//! straw_soil = { restitution = 0.6, friction = 0.55, rolling_friction = 0.2 }
//! straw_tool = { restitution = 0.3, friction = 0.3, rolling_friction = 0.01 }
//! mass_per_area = 0.6           # kg/m2
//! seed = 3
//! settle_time = 0.01           # s, after laying
//! ## sphere_radius = 0.0025, sphere_spacing = 0.003, spheres_per_element = 5, elements = 5,
//! ## drop_gap = 0.0, region = [x0, y0, x1, y1], settle_time = 0.1
//! [bonds]
//! normal_stiffness = 1.2e7      # N/m3
//! tangential_stiffness = 1.0e7  # N/m3
//! critical_normal_stress = 4.3e7  # Pa
//! critical_shear_stress = 1.26e7  # Pa
//! radius_factor = 1.0
//! [measure]
//! results_dir = "results"
//! [[measure.zones]]
//! name = "furrow"
//! min = [0.04, 0.0, 0.0]
//! max = [0.08, 0.12, 0.05]
//! material = "soil"
//! [[measure.tracked]]
//! name = "seed1"
//! position = [0.06, 0.06, 0.02]
//! ## shape = "soy"             # pick only among the members of clumps of this [[shapes]] name
//! ## ([measure] tracked_column = 0.015: radius [m] of the local surface over tracked particles)
//! [measure.penetrometer]
//! points = [[0.03, 0.06], [0.09, 0.06]]
//! base_diameter = 0.02          # m
//! max_depth = 0.03              # m
//! cvsc_depth = 0.02             # m (seed 002: 0.05)
//! tip = "flat"                  # or "cone" (ASABE S313: cone_angle_deg = 30, shaft_diameter = 0.783 D)
//! speed = 0.1                   # m/s
//! [measure.surface_line]
//! start = [0.01, 0.06]
//! end = [0.11, 0.06]
//! points = 11
//! "#);
//! let s = Scenario::from_toml_str(&toml)?;
//! let mut w = World::new(&s)?;
//! w.settle(0.05)?;
//! let laid = w.lay_scenario_straw(&s)?.expect("a straw layer");
//! assert_eq!((laid.elements, laid.bonds), (laid.straws * 5, laid.straws * 4));
//! # Ok::<(), fmu_dem::DemError>(())
//! ```

use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::bed::{self, BedSpec, SizeSpread};
use crate::contact::laws::toml_form;
use crate::contact::{CohesionLaw, ContactLaws, NormalLaw, RollingLaw};
use crate::domain::Aabb;
use crate::error::DemError;
use crate::material::{InteractionPair, Material};
use crate::moisture::MoistureSpec;
use crate::tool::{Tool, ToolShape, QUAT_NORM_TOL};
use crate::world::{TimeStep, World, WorldBuilder, MAX_DT_FRACTION};

/// The soil bin: an axis-aligned box, floor + four side walls, open top.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ContainerSpec {
    /// Lower corner (floor, x_min, y_min) [m].
    #[serde(default)]
    pub min_corner: [f64; 3],
    /// Inner size along x, y, z [m]; z is the height (the top is open).
    pub size: [f64; 3],
    /// Particles whose centre is farther than this outside the container box are removed [m].
    #[serde(default = "default_margin")]
    pub removal_margin: f64,
}

fn default_margin() -> f64 {
    0.5
}

/// The contact properties of a material pair: the interaction (restitution, friction, rolling
/// friction) and the optional choice of contact sub-models (default: plain Hertz–Mindlin with
/// CDT rolling friction). See the module documentation for the keys.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PairSpec {
    /// Coefficient of restitution e [1], 0 < e ≤ 1.
    pub restitution: f64,
    /// Static (Coulomb) friction coefficient μs [1], ≥ 0.
    pub friction: f64,
    /// Rolling friction coefficient μr [1], ≥ 0 (of the `rolling` law); 0 = off.
    #[serde(default)]
    pub rolling_friction: f64,
    /// Normal law: `"hertz"` (default), `{ kind = "eepa", … }`, `{ kind = "hysteretic", … }`.
    #[serde(default, with = "toml_form::normal", skip_serializing_if = "is_default_normal")]
    pub normal: NormalLaw,
    /// Cohesion: `"none"` (default), `{ kind = "jkr", surface_energy }`,
    /// `{ kind = "linear", energy_density }`.
    #[serde(default, with = "toml_form::cohesion", skip_serializing_if = "is_default_cohesion")]
    pub cohesion: CohesionLaw,
    /// Rolling law: `"cdt"` (default) or `{ kind = "epsd", damping }`.
    #[serde(default, with = "toml_form::rolling", skip_serializing_if = "is_default_rolling")]
    pub rolling: RollingLaw,
}

fn is_default_normal(v: &NormalLaw) -> bool {
    *v == NormalLaw::default()
}
fn is_default_cohesion(v: &CohesionLaw) -> bool {
    *v == CohesionLaw::default()
}
fn is_default_rolling(v: &RollingLaw) -> bool {
    *v == RollingLaw::default()
}

impl PairSpec {
    /// The interaction part.
    #[must_use]
    pub fn interaction(&self) -> InteractionPair {
        InteractionPair {
            restitution: self.restitution,
            friction: self.friction,
            rolling_friction: self.rolling_friction,
        }
    }

    /// The sub-model choice.
    #[must_use]
    pub fn laws(&self) -> ContactLaws {
        ContactLaws { normal: self.normal, cohesion: self.cohesion, rolling: self.rolling }
    }

    /// Check ranges and sub-model combinations; `prefix` names the pair in errors.
    pub fn validate(&self, prefix: &str) -> Result<(), DemError> {
        self.interaction().validate(prefix)?;
        self.laws().validate(prefix)
    }
}

impl From<InteractionPair> for PairSpec {
    fn from(p: InteractionPair) -> Self {
        Self {
            restitution: p.restitution,
            friction: p.friction,
            rolling_friction: p.rolling_friction,
            normal: NormalLaw::default(),
            cohesion: CohesionLaw::default(),
            rolling: RollingLaw::default(),
        }
    }
}

impl From<PairSpec> for InteractionPair {
    fn from(p: PairSpec) -> Self {
        p.interaction()
    }
}

/// A tool body.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ToolSpec {
    /// Name: the FMI port prefix, shared with the MBD unit (letters, digits, `_`).
    pub name: String,
    /// Shape (`{ type = "box", half_extents = [..] }` or `{ type = "cylinder", radius, half_length }`).
    pub shape: ToolShape,
    /// Initial reference-point position [m].
    #[serde(default)]
    pub position: [f64; 3],
    /// Initial orientation, unit quaternion (w, x, y, z).
    #[serde(default = "identity_quat")]
    pub quaternion: [f64; 4],
    /// Material of this tool (default: the `[tool]` material).
    #[serde(default)]
    pub material: Option<Material>,
    /// Soil–this-tool interaction and contact laws (default: `[soil_tool]`).
    #[serde(default)]
    pub interaction: Option<PairSpec>,
}

fn identity_quat() -> [f64; 4] {
    [1.0, 0.0, 0.0, 0.0]
}

/// Solver settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SimulationSpec {
    /// Time step [s] (give this or `dt_fraction_of_rayleigh`; neither: 0.2 T_R).
    #[serde(default)]
    pub dt: Option<f64>,
    /// Time step as a fraction of the Rayleigh time of the smallest particle [1], ≤ 0.4.
    #[serde(default)]
    pub dt_fraction_of_rayleigh: Option<f64>,
    /// Blow-up bound: a particle faster than this stops the run with an error [m/s].
    #[serde(default = "default_max_speed")]
    pub max_speed: f64,
    /// Gravitational acceleration, acting along −z [m/s²].
    #[serde(default = "default_gravity")]
    pub gravity: f64,
    /// Neighbour-list skin [m] (default 0.25 × bed.radius).
    #[serde(default)]
    pub skin: Option<f64>,
    /// Largest adaptive skin [m] (default 4 × skin; equal to skin: fixed). Speed only: the
    /// results do not depend on the skin, but with mesh tools their bits can (`neighbour.rs`).
    #[serde(default)]
    pub skin_max: Option<f64>,
    /// Store the settled bed in cell order before the run (`reorder.rs`; the FMU, not with
    /// bonds): faster contact passes. It renumbers the particles and changes the order of the
    /// force sums, so a run is a replicate in bits of one without it, not the same run. Off by
    /// default: the examples' figures and their reduced tests were made without it.
    #[serde(default)]
    pub cell_order: bool,
    /// Let normal damping pull (EDEM/LIGGGHTS default); `false` limits Fn ≥ 0.
    #[serde(default)]
    pub allow_normal_tension: bool,
}

fn default_max_speed() -> f64 {
    50.0
}
fn default_gravity() -> f64 {
    9.81
}

impl Default for SimulationSpec {
    fn default() -> Self {
        Self {
            dt: None,
            dt_fraction_of_rayleigh: None,
            max_speed: default_max_speed(),
            gravity: default_gravity(),
            skin: None,
            skin_max: None,
            cell_order: false,
            allow_normal_tension: false,
        }
    }
}

/// A DEM case.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// Soil particle material.
    pub soil: Material,
    /// Tool material (steel), used by every tool without its own.
    pub tool: Material,
    /// Container wall material.
    pub wall: Material,
    /// Soil–soil interaction and contact laws.
    pub soil_soil: PairSpec,
    /// Soil–tool interaction and contact laws.
    pub soil_tool: PairSpec,
    /// Soil–wall interaction and contact laws.
    pub soil_wall: PairSpec,
    /// Container.
    pub container: ContainerSpec,
    /// Bed.
    pub bed: BedSpec,
    /// Tool bodies.
    #[serde(default)]
    pub tools: Vec<ToolSpec>,
    /// Solver settings.
    #[serde(default)]
    pub simulation: SimulationSpec,
    /// Soil properties as a function of moisture (`[soil_moisture]`); its columns override
    /// `[soil]` and the listed pairs.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub soil_moisture: Option<MoistureSpec>,
    /// Straw layer of bonded rigid-element chains (`[straw]`, see `straw.rs`); needs `[bonds]`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub straw: Option<crate::straw::StrawSpec>,
    /// Bonding V2 parameters and listed bonded pairs (`[bonds]`, see `bond.rs`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bonds: Option<BondsSpec>,
    /// Folder that mesh files (`shape = { type = "mesh", file = … }`) are relative to: the
    /// scenario file's folder when read by [`Scenario::from_file`] (an FMU's `resources/`), else
    /// the current directory unless set.
    #[serde(skip)]
    pub base_dir: Option<std::path::PathBuf>,
    /// Measurements (`[measure]`, see `measure/recorder.rs`).
    #[serde(default, skip_serializing_if = "crate::measure::MeasureSpec::is_empty")]
    pub measure: crate::measure::MeasureSpec,
    /// Particle materials besides the soil (`[[materials]]`, e.g. seeds), with their pairs.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub materials: Vec<crate::scenario_particles::ParticleMaterialSpec>,
    /// Clump shapes (`[[shapes]]`), of the soil or a `[[materials]]` entry.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub shapes: Vec<crate::scenario_particles::ShapeSpec>,
    /// Particle factories (`[[factories]]`), inserting soil spheres or clumps during the run.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub factories: Vec<crate::factory::FactorySpec>,
    /// Furrows cut into a loaded bed or ridges built on it (`[[furrows]]`).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub furrows: Vec<crate::furrow::FurrowSpec>,
}

/// The `[bonds]` table: Bonding V2 parameters (see `bond.rs`) of the straw bonds between
/// elements and of the listed pairs, which form at `formation_time`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BondsSpec {
    /// Normal stiffness per unit area Sn [N/m³] (seed 001: 1.2e7).
    pub normal_stiffness: f64,
    /// Tangential stiffness per unit area St [N/m³] (seed 001: 1e7).
    pub tangential_stiffness: f64,
    /// Critical normal stress σc [Pa] (seed 001: 4.3e7).
    pub critical_normal_stress: f64,
    /// Critical shear stress τc [Pa] (seed 001: 1.26e7).
    pub critical_shear_stress: f64,
    /// Bond disc radius / smaller sphere radius [1].
    #[serde(default = "one")]
    pub radius_factor: f64,
    /// Time the listed pairs bond [s] (0: at the start).
    #[serde(default)]
    pub formation_time: f64,
    /// Particle id pairs to bond (ids in creation order: bed particles first).
    #[serde(default)]
    pub pairs: Vec<[u32; 2]>,
}

fn one() -> f64 {
    1.0
}

impl BondsSpec {
    /// The bond parameters.
    #[must_use]
    pub fn params(&self) -> crate::bond::BondParams {
        crate::bond::BondParams {
            normal_stiffness: self.normal_stiffness,
            tangential_stiffness: self.tangential_stiffness,
            critical_normal_stress: self.critical_normal_stress,
            critical_shear_stress: self.critical_shear_stress,
            radius_factor: self.radius_factor,
        }
    }
}

/// Description of one settable numeric parameter.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ParamInfo {
    /// Dotted name (the TOML key path), e.g. `soil.youngs_modulus`.
    pub name: String,
    /// SI unit (`1` for dimensionless).
    pub unit: String,
    /// What it is.
    pub description: String,
    /// Current value (for optional settings 0 means "not used").
    pub value: f64,
    /// Smallest allowed value.
    pub min: f64,
    /// Largest allowed value.
    pub max: f64,
    /// `min` itself is not allowed.
    pub min_exclusive: bool,
    /// `max` itself is not allowed.
    pub max_exclusive: bool,
    /// Integer-valued (count, seed).
    pub integer: bool,
}

const RESERVED: &[&str] = &[
    "soil",
    "tool",
    "wall",
    "soil_soil",
    "soil_tool",
    "soil_wall",
    "container",
    "bed",
    "simulation",
    "dem",
    "tools",
    "soil_moisture",
    "straw",
    "bonds",
    "measure",
    "materials",
    "shapes",
    "factories",
    "furrows",
];

#[derive(Clone, Copy, Debug)]
enum MatSel {
    Soil,
    Tool,
    Wall,
    ToolOwn(usize),
}

#[derive(Clone, Copy, Debug)]
enum PairSel {
    SoilSoil,
    SoilTool,
    SoilWall,
    ToolOwn(usize),
}

#[derive(Clone, Copy, Debug)]
enum Target {
    Density(MatSel),
    Youngs(MatSel),
    Poisson(MatSel),
    Restitution(PairSel),
    Friction(PairSel),
    Rolling(PairSel),
    Law(PairSel, LawField),
    Moisture,
    BedRadius,
    BedSpread,
    BedCount,
    BedFillHeight,
    BedSeed,
    BedSettleTime,
    BedSettleSpeed,
    BedGap,
    Dt,
    DtFraction,
    MaxSpeed,
    Gravity,
    Skin,
    RemovalMargin,
    /// Parameter of a generated tool shape (tool index, parameter name).
    Shape(usize, &'static str),
    /// Parameter of a particle factory (factory index, key; `factory.rs`).
    Factory(usize, &'static str),
    SnapshotEvery,
    SnapshotInterval,
}

fn pair_sel(name: &str) -> Option<PairSel> {
    match name {
        "soil_soil" => Some(PairSel::SoilSoil),
        "soil_tool" => Some(PairSel::SoilTool),
        "soil_wall" => Some(PairSel::SoilWall),
        _ => None,
    }
}

/// Numeric parameters of the contact sub-models.
#[derive(Clone, Copy, Debug)]
enum LawField {
    EepaPlasticity,
    EepaTensile,
    EepaSurfaceEnergy,
    EepaPullOff,
    EepaTangential,
    HystYield,
    JkrSurfaceEnergy,
    LinearEnergyDensity,
    EpsdDamping,
}

impl LawField {
    fn get(self, p: &PairSpec) -> f64 {
        match (self, p.normal, p.cohesion, p.rolling) {
            (LawField::EepaPlasticity, NormalLaw::Eepa(e), _, _) => e.plasticity_ratio,
            (LawField::EepaTensile, NormalLaw::Eepa(e), _, _) => e.tensile_exponent,
            (LawField::EepaSurfaceEnergy, NormalLaw::Eepa(e), _, _) => e.surface_energy,
            (LawField::EepaPullOff, NormalLaw::Eepa(e), _, _) => e.pull_off_force,
            (LawField::EepaTangential, NormalLaw::Eepa(e), _, _) => e.tangential_stiffness_multiplier,
            (LawField::HystYield, NormalLaw::Hysteretic(h), _, _) => h.yield_strength,
            (LawField::JkrSurfaceEnergy, _, CohesionLaw::Jkr { surface_energy }, _) => surface_energy,
            (LawField::LinearEnergyDensity, _, CohesionLaw::Linear { energy_density }, _) => energy_density,
            (LawField::EpsdDamping, _, _, RollingLaw::Epsd { damping }) => damping,
            _ => f64::NAN,
        }
    }

    fn put(self, p: &mut PairSpec, v: f64) {
        match (self, &mut p.normal, &mut p.cohesion, &mut p.rolling) {
            (LawField::EepaPlasticity, NormalLaw::Eepa(e), _, _) => e.plasticity_ratio = v,
            (LawField::EepaTensile, NormalLaw::Eepa(e), _, _) => e.tensile_exponent = v,
            (LawField::EepaSurfaceEnergy, NormalLaw::Eepa(e), _, _) => e.surface_energy = v,
            (LawField::EepaPullOff, NormalLaw::Eepa(e), _, _) => e.pull_off_force = v,
            (LawField::EepaTangential, NormalLaw::Eepa(e), _, _) => e.tangential_stiffness_multiplier = v,
            (LawField::HystYield, NormalLaw::Hysteretic(h), _, _) => h.yield_strength = v,
            (LawField::JkrSurfaceEnergy, _, CohesionLaw::Jkr { surface_energy }, _) => *surface_energy = v,
            (LawField::LinearEnergyDensity, _, CohesionLaw::Linear { energy_density }, _) => *energy_density = v,
            (LawField::EpsdDamping, _, _, RollingLaw::Epsd { damping }) => *damping = v,
            _ => {}
        }
    }
}

struct Def {
    name: String,
    unit: &'static str,
    desc: String,
    range: (f64, f64, bool, bool),
    integer: bool,
    target: Target,
}

const POS: (f64, f64, bool, bool) = (0.0, f64::INFINITY, true, false);
const NONNEG: (f64, f64, bool, bool) = (0.0, f64::INFINITY, false, false);
/// Largest integer an f64 holds exactly.
const MAX_EXACT: f64 = 9_007_199_254_740_992.0;

impl Scenario {
    /// Parse and validate TOML text; with a `[soil_moisture]` table the interpolated values are
    /// written into `[soil]` and the listed pairs.
    pub fn from_toml_str(text: &str) -> Result<Self, DemError> {
        let mut s: Scenario = toml::from_str(text).map_err(|e| DemError::ScenarioToml(e.to_string()))?;
        s.validate()?;
        s.apply_moisture()?;
        Ok(s)
    }

    /// Read, parse and validate a TOML file; errors name the file.
    pub fn from_file(path: impl AsRef<Path>) -> Result<Self, DemError> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path)
            .map_err(|e| DemError::ScenarioFile { path: path.to_path_buf(), message: e.to_string() })?;
        let mut s = Self::from_toml_str(&text)
            .map_err(|e| DemError::ScenarioFile { path: path.to_path_buf(), message: e.to_string() })?;
        s.base_dir = Some(path.parent().map(Path::to_path_buf).unwrap_or_default());
        Ok(s)
    }

    /// The scenario as TOML text.
    pub fn to_toml_string(&self) -> Result<String, DemError> {
        toml::to_string(self).map_err(|e| DemError::ScenarioToml(e.to_string()))
    }

    /// Check every field (and, with a `[soil_moisture]` table, the table, the moisture and the
    /// values it gives); the error names the first bad one.
    pub fn validate(&self) -> Result<(), DemError> {
        self.validate_fields()?;
        if self.soil_moisture.is_some() {
            let mut c = self.clone();
            c.apply_moisture()?;
            c.validate_fields()?;
        }
        Ok(())
    }

    /// Write the `[soil_moisture]` row at the current moisture into `[soil]` and the listed
    /// pairs (no-op without a table).
    fn apply_moisture(&mut self) -> Result<(), DemError> {
        let Some(ms) = self.soil_moisture.clone() else { return Ok(()) };
        ms.validate_table()?;
        let row = ms.interpolate(ms.moisture)?;
        if let Some(v) = row.density {
            self.soil.density = v;
        }
        if let Some(v) = row.poisson {
            self.soil.poisson = v;
        }
        if let Some(g) = row.shear_modulus {
            self.soil.youngs_modulus = 2.0 * g * (1.0 + self.soil.poisson);
        }
        if let Some(v) = row.youngs_modulus {
            self.soil.youngs_modulus = v;
        }
        for name in &ms.pairs {
            let p = self.pair_mut(pair_sel(name).expect("checked by validate_table"));
            if let Some(v) = row.restitution {
                p.restitution = v;
            }
            if let Some(v) = row.friction {
                p.friction = v;
            }
            if let Some(v) = row.rolling_friction {
                p.rolling_friction = v;
            }
            if let Some(g) = row.surface_energy {
                match (&mut p.cohesion, &mut p.normal) {
                    (CohesionLaw::Jkr { surface_energy }, _) => *surface_energy = g,
                    (_, NormalLaw::Eepa(e)) => e.surface_energy = g,
                    _ => {
                        return Err(DemError::config(
                            "soil_moisture.table",
                            format!("column surface_energy needs `{name}` to have cohesion = {{ kind = \"jkr\" }} or normal = {{ kind = \"eepa\" }}"),
                        ))
                    }
                }
            }
            if let Some(y) = row.yield_strength {
                match &mut p.normal {
                    NormalLaw::Hysteretic(h) => h.yield_strength = y,
                    _ => {
                        return Err(DemError::config(
                            "soil_moisture.table",
                            format!(
                                "column yield_strength needs `{name}` to have normal = {{ kind = \"hysteretic\" }}"
                            ),
                        ))
                    }
                }
            }
            if let Some(k) = row.cohesion_energy_density {
                match &mut p.cohesion {
                    CohesionLaw::Linear { energy_density } => *energy_density = k,
                    _ => {
                        return Err(DemError::config(
                            "soil_moisture.table",
                            format!(
                            "column cohesion_energy_density needs `{name}` to have cohesion = {{ kind = \"linear\" }}"
                        ),
                        ))
                    }
                }
            }
        }
        Ok(())
    }

    /// Parameter names whose values the moisture table sets (hidden from `param_names`).
    fn moisture_overrides(&self) -> Vec<String> {
        let Some(ms) = &self.soil_moisture else { return Vec::new() };
        let mut v = Vec::new();
        for (col, name) in [
            ("density", "soil.density"),
            ("poisson", "soil.poisson"),
            ("shear_modulus", "soil.youngs_modulus"),
            ("youngs_modulus", "soil.youngs_modulus"),
        ] {
            if ms.has(col) {
                v.push(name.to_string());
            }
        }
        for pair in &ms.pairs {
            for (col, key) in [
                ("restitution", "restitution"),
                ("friction", "friction"),
                ("rolling_friction", "rolling_friction"),
                ("surface_energy", "cohesion.surface_energy"),
                ("surface_energy", "normal.surface_energy"),
                ("cohesion_energy_density", "cohesion.energy_density"),
                ("yield_strength", "normal.yield_strength"),
            ] {
                if ms.has(col) {
                    v.push(format!("{pair}.{key}"));
                }
            }
        }
        v
    }

    fn validate_fields(&self) -> Result<(), DemError> {
        self.soil.validate("soil")?;
        self.tool.validate("tool")?;
        self.wall.validate("wall")?;
        self.soil_soil.validate("soil_soil")?;
        self.soil_tool.validate("soil_tool")?;
        self.soil_wall.validate("soil_wall")?;
        let c = &self.container;
        for (a, v) in ["x", "y", "z"].iter().zip(c.size) {
            if !(v.is_finite() && v > 0.0) {
                return Err(DemError::param(format!("container.size.{a}"), v, "must be finite and > 0 m"));
            }
        }
        for (a, v) in ["x", "y", "z"].iter().zip(c.min_corner) {
            if !v.is_finite() {
                return Err(DemError::param(format!("container.min_corner.{a}"), v, "must be finite"));
            }
        }
        if !(c.removal_margin.is_finite() && c.removal_margin >= 0.0) {
            return Err(DemError::param("container.removal_margin", c.removal_margin, "must be finite and >= 0 m"));
        }
        self.bed.validate()?;
        if let Some(b) = &self.bonds {
            b.params().validate("bonds")?;
            if !(b.formation_time.is_finite() && b.formation_time >= 0.0) {
                return Err(DemError::param("bonds.formation_time", b.formation_time, "must be finite and >= 0 s"));
            }
        }
        if let Some(st) = &self.straw {
            st.validate()?;
            if self.bonds.is_none() {
                return Err(DemError::config("straw", "needs a [bonds] table (the bonds between straw elements)"));
            }
        }
        self.measure.validate()?;
        crate::scenario_particles::validate(self)?;
        let sim = &self.simulation;
        match (sim.dt, sim.dt_fraction_of_rayleigh) {
            (Some(_), Some(_)) => {
                return Err(DemError::config(
                    "simulation.dt",
                    "give either simulation.dt or simulation.dt_fraction_of_rayleigh, not both",
                ))
            }
            (Some(dt), None) if !(dt.is_finite() && dt > 0.0) => {
                return Err(DemError::param("simulation.dt", dt, "must be finite and > 0 s"))
            }
            (None, Some(f)) if !(f > 0.0 && f <= MAX_DT_FRACTION) => {
                return Err(DemError::param(
                    "simulation.dt_fraction_of_rayleigh",
                    f,
                    format!("must be in (0, {MAX_DT_FRACTION}]"),
                ))
            }
            _ => {}
        }
        if !(sim.max_speed.is_finite() && sim.max_speed > 0.0) {
            return Err(DemError::param("simulation.max_speed", sim.max_speed, "must be finite and > 0 m/s"));
        }
        if !(sim.gravity.is_finite() && sim.gravity >= 0.0) {
            return Err(DemError::param("simulation.gravity", sim.gravity, "must be finite and >= 0 m/s2"));
        }
        if let Some(s) = sim.skin {
            if !(s.is_finite() && s >= 0.0) {
                return Err(DemError::param("simulation.skin", s, "must be finite and >= 0 m"));
            }
        }
        for (k, t) in self.tools.iter().enumerate() {
            let n = &t.name;
            if n.is_empty()
                || !n.chars().all(|ch| ch.is_ascii_alphanumeric() || ch == '_')
                || n.starts_with(|ch: char| ch.is_ascii_digit())
            {
                return Err(DemError::config(
                    format!("tools[{k}].name"),
                    format!("`{n}` must be non-empty letters, digits and _ (not starting with a digit)"),
                ));
            }
            if RESERVED.contains(&n.as_str()) {
                return Err(DemError::config(format!("tools[{k}].name"), format!("`{n}` is reserved")));
            }
            if self.tools[..k].iter().any(|o| &o.name == n) {
                return Err(DemError::config(format!("tools[{k}].name"), format!("duplicate tool name `{n}`")));
            }
            t.shape.validate(&format!("{n}.shape"))?;
            if !t.position.iter().all(|v| v.is_finite()) {
                return Err(DemError::config(format!("{n}.position"), "must be finite"));
            }
            let qn = t.quaternion.iter().map(|v| v * v).sum::<f64>().sqrt();
            if (qn - 1.0).abs() > QUAT_NORM_TOL || qn.is_nan() {
                return Err(DemError::param(format!("{n}.quaternion"), qn, "must be a unit quaternion (w, x, y, z)"));
            }
            if let Some(m) = &t.material {
                m.validate(&format!("{n}.material"))?;
            }
            if let Some(p) = &t.interaction {
                p.validate(&format!("{n}.interaction"))?;
            }
        }
        Ok(())
    }

    /// The container box [m].
    #[must_use]
    pub fn container_box(&self) -> Aabb {
        let c = &self.container;
        let m = c.min_corner;
        Aabb::new(m, [m[0] + c.size[0], m[1] + c.size[1], m[2] + c.size[2]])
    }

    /// The removal domain: the container box grown by `removal_margin` [m].
    #[must_use]
    pub fn domain(&self) -> Aabb {
        self.container_box().expanded(self.container.removal_margin)
    }

    /// A builder holding everything of this scenario, the bed placed (not settled).
    pub fn builder(&self) -> Result<WorldBuilder, DemError> {
        self.validate()?;
        let mut effective = self.clone();
        effective.apply_moisture()?;
        effective.build_world()
    }

    fn build_world(&self) -> Result<WorldBuilder, DemError> {
        let mut b = WorldBuilder::new();
        let soil = b.add_material("soil", self.soil)?;
        let wall = b.add_material("wall", self.wall)?;
        let tool = b.add_material("tool", self.tool)?;
        for (id, p) in [(soil, &self.soil_soil), (wall, &self.soil_wall), (tool, &self.soil_tool)] {
            b.set_interaction(soil, id, p.interaction())?;
            b.set_contact_laws(soil, id, p.laws())?;
        }
        let cb = self.container_box();
        b.add_container(cb.min, cb.max, wall)?;
        let mut body_mats = vec![tool];
        for t in &self.tools {
            let mat = if t.material.is_some() || t.interaction.is_some() {
                let id = b.add_material(&t.name, t.material.unwrap_or(self.tool))?;
                let p = t.interaction.unwrap_or(self.soil_tool);
                b.set_interaction(soil, id, p.interaction())?;
                b.set_contact_laws(soil, id, p.laws())?;
                body_mats.push(id);
                id
            } else {
                tool
            };
            let base = self.base_dir.as_deref().unwrap_or(std::path::Path::new(""));
            b.add_tool(Tool::new_in(base, &t.name, t.shape.clone(), mat, t.position, t.quaternion)?);
        }
        let straw = match &self.straw {
            Some(st) => Some(crate::straw::add_materials(&mut b, st, soil, wall, &body_mats)?),
            None => None,
        };
        let domain = self.domain();
        if self.bed.file.is_none() {
            let (particles, _) = bed::generate(&self.bed, &cb, domain.max[2], soil)?;
            for p in particles {
                b.add_particle(p);
            }
        }
        let bodies = crate::scenario_particles::BodyMaterials { wall, tools: body_mats, straw };
        crate::scenario_particles::add_to_builder(self, &mut b, soil, &bodies)?;
        let sim = &self.simulation;
        b.time_step(match (sim.dt, sim.dt_fraction_of_rayleigh) {
            (Some(dt), _) => TimeStep::Absolute(dt),
            (None, Some(f)) => TimeStep::FractionOfRayleigh(f),
            (None, None) => TimeStep::FractionOfRayleigh(0.2),
        })
        .gravity([0.0, 0.0, -sim.gravity])
        .max_speed(sim.max_speed)
        .domain(domain)
        .allow_tension(sim.allow_normal_tension)
        .settle_speed(self.bed.settle_speed);
        if let Some(s) = sim.skin {
            b.skin(s);
        }
        if let Some(s) = sim.skin_max {
            b.skin_max(s);
        }
        if let Some(bs) = &self.bonds {
            for &[a, c] in &bs.pairs {
                if bs.formation_time == 0.0 {
                    b.add_bond(a, c, bs.params());
                }
            }
        }
        Ok(b)
    }

    fn defs(&self) -> Vec<Def> {
        let mut d = Vec::new();
        let mat = |d: &mut Vec<Def>, prefix: &str, what: &str, sel: MatSel| {
            d.push(Def {
                name: format!("{prefix}.density"),
                unit: "kg/m3",
                desc: format!("{what} density"),
                range: POS,
                integer: false,
                target: Target::Density(sel),
            });
            d.push(Def {
                name: format!("{prefix}.youngs_modulus"),
                unit: "Pa",
                desc: format!("{what} Young's modulus"),
                range: POS,
                integer: false,
                target: Target::Youngs(sel),
            });
            d.push(Def {
                name: format!("{prefix}.poisson"),
                unit: "1",
                desc: format!("{what} Poisson's ratio"),
                range: (0.0, 0.5, false, true),
                integer: false,
                target: Target::Poisson(sel),
            });
        };
        mat(&mut d, "soil", "Soil particle", MatSel::Soil);
        if let Some(ms) = &self.soil_moisture {
            let (lo, hi) = ms.range();
            d.push(Def {
                name: "soil.moisture".into(),
                unit: "%",
                desc: "Soil moisture content; interpolates the [soil_moisture] table".into(),
                range: (lo, hi, false, false),
                integer: false,
                target: Target::Moisture,
            });
        }
        mat(&mut d, "tool", "Tool", MatSel::Tool);
        mat(&mut d, "wall", "Container wall", MatSel::Wall);
        let pair = |d: &mut Vec<Def>, prefix: &str, what: &str, sel: PairSel| {
            d.push(Def {
                name: format!("{prefix}.restitution"),
                unit: "1",
                desc: format!("{what} coefficient of restitution"),
                range: (0.0, 1.0, true, false),
                integer: false,
                target: Target::Restitution(sel),
            });
            d.push(Def {
                name: format!("{prefix}.friction"),
                unit: "1",
                desc: format!("{what} static friction coefficient"),
                range: NONNEG,
                integer: false,
                target: Target::Friction(sel),
            });
            let spec = self.pair(sel);
            let rolling = match spec.rolling {
                RollingLaw::Cdt => "CDT",
                RollingLaw::Epsd { .. } => "EPSD",
            };
            d.push(Def {
                name: format!("{prefix}.rolling_friction"),
                unit: "1",
                desc: format!("{what} rolling friction coefficient ({rolling})"),
                range: NONNEG,
                integer: false,
                target: Target::Rolling(sel),
            });
            let mut law = |key: &str, unit: &'static str, desc: &str, range, f: LawField| {
                d.push(Def {
                    name: format!("{prefix}.{key}"),
                    unit,
                    desc: format!("{what} {desc}"),
                    range,
                    integer: false,
                    target: Target::Law(sel, f),
                });
            };
            match spec.normal {
                NormalLaw::Hertz => {}
                NormalLaw::Eepa(_) => {
                    law(
                        "normal.plasticity_ratio",
                        "1",
                        "EEPA contact plasticity ratio",
                        (0.0, 1.0, false, true),
                        LawField::EepaPlasticity,
                    );
                    law(
                        "normal.tensile_exponent",
                        "1",
                        "EEPA tensile exponent",
                        (1.0, f64::INFINITY, false, false),
                        LawField::EepaTensile,
                    );
                    law("normal.surface_energy", "J/m2", "EEPA surface energy", NONNEG, LawField::EepaSurfaceEnergy);
                    law(
                        "normal.pull_off_force",
                        "N",
                        "EEPA constant pull-off force (<= 0, attractive)",
                        (f64::NEG_INFINITY, 0.0, false, false),
                        LawField::EepaPullOff,
                    );
                    law(
                        "normal.tangential_stiffness_multiplier",
                        "1",
                        "EEPA tangential stiffness multiplier",
                        POS,
                        LawField::EepaTangential,
                    );
                }
                NormalLaw::Hysteretic(_) => law(
                    "normal.yield_strength",
                    "Pa",
                    "hysteretic spring yield strength (K1 = 5 R* Y)",
                    POS,
                    LawField::HystYield,
                ),
            }
            match spec.cohesion {
                CohesionLaw::None => {}
                CohesionLaw::Jkr { .. } => {
                    law("cohesion.surface_energy", "J/m2", "JKR surface energy", POS, LawField::JkrSurfaceEnergy)
                }
                CohesionLaw::Linear { .. } => law(
                    "cohesion.energy_density",
                    "J/m3",
                    "linear cohesion energy density",
                    NONNEG,
                    LawField::LinearEnergyDensity,
                ),
            }
            if let RollingLaw::Epsd { .. } = spec.rolling {
                law("rolling.damping", "1", "EPSD rolling viscous damping ratio", NONNEG, LawField::EpsdDamping);
            }
        };
        pair(&mut d, "soil_soil", "Soil-soil", PairSel::SoilSoil);
        pair(&mut d, "soil_tool", "Soil-tool", PairSel::SoilTool);
        pair(&mut d, "soil_wall", "Soil-wall", PairSel::SoilWall);
        for (k, t) in self.tools.iter().enumerate() {
            if t.material.is_some() {
                mat(&mut d, &format!("{}.material", t.name), &format!("Tool `{}`", t.name), MatSel::ToolOwn(k));
            }
            if t.interaction.is_some() {
                pair(&mut d, &format!("{}.interaction", t.name), &format!("Soil-`{}`", t.name), PairSel::ToolOwn(k));
            }
        }
        let mut p = |name: &str, unit: &'static str, desc: &str, range, integer, target| {
            d.push(Def { name: name.into(), unit, desc: desc.into(), range, integer, target });
        };
        p("bed.radius", "m", "Nominal particle radius", POS, false, Target::BedRadius);
        p(
            "bed.spread",
            "1",
            "Relative size spread (uniform half width or normal std dev; 0 = monodisperse)",
            (0.0, 0.3, false, false),
            false,
            Target::BedSpread,
        );
        p(
            "bed.count",
            "1",
            "Number of particles (0 = use bed.fill_height)",
            (0.0, u32::MAX as f64 / 2.0, false, false),
            true,
            Target::BedCount,
        );
        p(
            "bed.fill_height",
            "m",
            "Target settled bed height above the floor (0 = use bed.count)",
            NONNEG,
            false,
            Target::BedFillHeight,
        );
        p("bed.seed", "1", "Random seed of the bed", (0.0, MAX_EXACT, false, false), true, Target::BedSeed);
        p("bed.settle_time", "s", "Settling time limit", POS, false, Target::BedSettleTime);
        p(
            "bed.settle_speed",
            "m/s",
            "Settled when the largest particle speed is below this",
            POS,
            false,
            Target::BedSettleSpeed,
        );
        p(
            "bed.lattice_gap",
            "1",
            "Initial lattice gap relative to the largest diameter",
            (0.0, 1.0, false, false),
            false,
            Target::BedGap,
        );
        p("simulation.dt", "s", "Time step (0 = use dt_fraction_of_rayleigh)", NONNEG, false, Target::Dt);
        p(
            "simulation.dt_fraction_of_rayleigh",
            "1",
            "Time step as a fraction of the Rayleigh time (0 = use dt)",
            (0.0, MAX_DT_FRACTION, false, false),
            false,
            Target::DtFraction,
        );
        p("simulation.max_speed", "m/s", "Blow-up bound on particle speed", POS, false, Target::MaxSpeed);
        p("simulation.gravity", "m/s2", "Gravitational acceleration (along -z)", NONNEG, false, Target::Gravity);
        p("simulation.skin", "m", "Neighbour-list skin", NONNEG, false, Target::Skin);
        p(
            "container.removal_margin",
            "m",
            "Particles farther outside the container are removed",
            NONNEG,
            false,
            Target::RemovalMargin,
        );
        // Generated tool shapes: `NAME.shape.PARAM` (ranges checked by the generator).
        for (k, t) in self.tools.iter().enumerate() {
            for (f, unit, integer) in t.shape.param_list() {
                let range = match (integer, unit) {
                    (true, _) => NONNEG,
                    (false, "deg") => (f64::NEG_INFINITY, f64::INFINITY, false, false),
                    _ => NONNEG,
                };
                d.push(Def {
                    name: format!("{}.shape.{f}", t.name),
                    unit,
                    desc: format!("Tool `{}` generated shape: {f}", t.name),
                    range,
                    integer,
                    target: Target::Shape(k, f),
                });
            }
        }
        // Particle factories: `NAME.factory.KEY` (applied when the world is built).
        for (k, f) in self.factories.iter().enumerate() {
            for fp in f.param_list() {
                d.push(Def {
                    name: format!("{}.factory.{}", f.name, fp.key),
                    unit: fp.unit,
                    desc: format!("Factory `{}`: {}", f.name, fp.what),
                    range: fp.range,
                    integer: fp.integer,
                    target: Target::Factory(k, fp.key),
                });
            }
        }
        d.push(Def {
            name: "measure.snapshot_every".into(),
            unit: "1",
            desc: "VTK snapshot every N communication steps (0 = off)".into(),
            range: (0.0, MAX_EXACT, false, false),
            integer: true,
            target: Target::SnapshotEvery,
        });
        d.push(Def {
            name: "measure.snapshot_interval".into(),
            unit: "s",
            desc: "VTK snapshot every T seconds of simulation time (0 = off)".into(),
            range: NONNEG,
            integer: false,
            target: Target::SnapshotInterval,
        });
        let hidden = self.moisture_overrides();
        d.retain(|x| !hidden.contains(&x.name));
        d
    }

    fn mat(&self, s: MatSel) -> &Material {
        match s {
            MatSel::Soil => &self.soil,
            MatSel::Tool => &self.tool,
            MatSel::Wall => &self.wall,
            MatSel::ToolOwn(k) => self.tools[k].material.as_ref().expect("listed only when present"),
        }
    }

    fn mat_mut(&mut self, s: MatSel) -> &mut Material {
        match s {
            MatSel::Soil => &mut self.soil,
            MatSel::Tool => &mut self.tool,
            MatSel::Wall => &mut self.wall,
            MatSel::ToolOwn(k) => self.tools[k].material.as_mut().expect("listed only when present"),
        }
    }

    fn pair(&self, s: PairSel) -> &PairSpec {
        match s {
            PairSel::SoilSoil => &self.soil_soil,
            PairSel::SoilTool => &self.soil_tool,
            PairSel::SoilWall => &self.soil_wall,
            PairSel::ToolOwn(k) => self.tools[k].interaction.as_ref().expect("listed only when present"),
        }
    }

    fn pair_mut(&mut self, s: PairSel) -> &mut PairSpec {
        match s {
            PairSel::SoilSoil => &mut self.soil_soil,
            PairSel::SoilTool => &mut self.soil_tool,
            PairSel::SoilWall => &mut self.soil_wall,
            PairSel::ToolOwn(k) => self.tools[k].interaction.as_mut().expect("listed only when present"),
        }
    }

    fn get(&self, t: Target) -> f64 {
        match t {
            Target::Density(m) => self.mat(m).density,
            Target::Youngs(m) => self.mat(m).youngs_modulus,
            Target::Poisson(m) => self.mat(m).poisson,
            Target::Restitution(p) => self.pair(p).restitution,
            Target::Friction(p) => self.pair(p).friction,
            Target::Rolling(p) => self.pair(p).rolling_friction,
            Target::Law(p, f) => f.get(self.pair(p)),
            Target::Moisture => self.soil_moisture.as_ref().map_or(f64::NAN, |m| m.moisture),
            Target::BedRadius => self.bed.radius,
            Target::BedSpread => self.bed.spread.map_or(0.0, |s| s.width()),
            Target::BedCount => self.bed.count.unwrap_or(0) as f64,
            Target::BedFillHeight => self.bed.fill_height.unwrap_or(0.0),
            Target::BedSeed => self.bed.seed as f64,
            Target::BedSettleTime => self.bed.settle_time,
            Target::BedSettleSpeed => self.bed.settle_speed,
            Target::BedGap => self.bed.lattice_gap,
            Target::Dt => self.simulation.dt.unwrap_or(0.0),
            Target::DtFraction => self.simulation.dt_fraction_of_rayleigh.unwrap_or(0.0),
            Target::MaxSpeed => self.simulation.max_speed,
            Target::Gravity => self.simulation.gravity,
            Target::Skin => self.simulation.skin.unwrap_or(crate::world::DEFAULT_SKIN_FRACTION * self.bed.radius),
            Target::RemovalMargin => self.container.removal_margin,
            Target::Shape(k, f) => self.tools[k].shape.param(f).unwrap_or(f64::NAN),
            Target::Factory(k, f) => self.factories[k].param(f).unwrap_or(f64::NAN),
            Target::SnapshotEvery => self.measure.snapshot_every.unwrap_or(0) as f64,
            Target::SnapshotInterval => self.measure.snapshot_interval.unwrap_or(0.0),
        }
    }

    fn put(&mut self, t: Target, v: f64) {
        match t {
            Target::Density(m) => self.mat_mut(m).density = v,
            Target::Youngs(m) => self.mat_mut(m).youngs_modulus = v,
            Target::Poisson(m) => self.mat_mut(m).poisson = v,
            Target::Restitution(p) => self.pair_mut(p).restitution = v,
            Target::Friction(p) => self.pair_mut(p).friction = v,
            Target::Rolling(p) => self.pair_mut(p).rolling_friction = v,
            Target::Law(p, f) => f.put(self.pair_mut(p), v),
            Target::Moisture => {
                if let Some(m) = &mut self.soil_moisture {
                    m.moisture = v;
                }
            }
            Target::BedRadius => self.bed.radius = v,
            Target::BedSpread => {
                self.bed.spread = if v == 0.0 {
                    None
                } else {
                    Some(match self.bed.spread {
                        Some(SizeSpread::Normal { .. }) => SizeSpread::Normal { std_dev: v },
                        _ => SizeSpread::Uniform { half_width: v },
                    })
                }
            }
            Target::BedCount => {
                if v > 0.0 {
                    self.bed.count = Some(v as u64);
                    self.bed.fill_height = None;
                } else {
                    self.bed.count = None;
                }
            }
            Target::BedFillHeight => {
                if v > 0.0 {
                    self.bed.fill_height = Some(v);
                    self.bed.count = None;
                } else {
                    self.bed.fill_height = None;
                }
            }
            Target::BedSeed => self.bed.seed = v as u64,
            Target::BedSettleTime => self.bed.settle_time = v,
            Target::BedSettleSpeed => self.bed.settle_speed = v,
            Target::BedGap => self.bed.lattice_gap = v,
            Target::Dt => {
                if v > 0.0 {
                    self.simulation.dt = Some(v);
                    self.simulation.dt_fraction_of_rayleigh = None;
                } else {
                    self.simulation.dt = None;
                }
            }
            Target::DtFraction => {
                if v > 0.0 {
                    self.simulation.dt_fraction_of_rayleigh = Some(v);
                    self.simulation.dt = None;
                } else {
                    self.simulation.dt_fraction_of_rayleigh = None;
                }
            }
            Target::MaxSpeed => self.simulation.max_speed = v,
            Target::Gravity => self.simulation.gravity = v,
            Target::Skin => self.simulation.skin = Some(v),
            Target::RemovalMargin => self.container.removal_margin = v,
            Target::Shape(k, f) => {
                self.tools[k].shape.set_param(f, v);
            }
            Target::Factory(k, f) => {
                self.factories[k].set_param(f, v);
            }
            Target::SnapshotEvery => {
                self.measure.snapshot_every = (v > 0.0).then_some(v as u64);
                if v > 0.0 {
                    self.measure.snapshot_interval = None;
                }
            }
            Target::SnapshotInterval => {
                self.measure.snapshot_interval = (v > 0.0).then_some(v);
                if v > 0.0 {
                    self.measure.snapshot_every = None;
                }
            }
        }
    }

    /// Every settable numeric parameter with unit, description, current value and range. The
    /// list depends only on the scenario's structure (tools with their own material or
    /// interaction add entries), not on the values.
    #[must_use]
    pub fn param_names(&self) -> Vec<ParamInfo> {
        self.defs()
            .into_iter()
            .map(|d| ParamInfo {
                value: self.get(d.target),
                name: d.name,
                unit: d.unit.to_string(),
                description: d.desc,
                min: d.range.0,
                max: d.range.1,
                min_exclusive: d.range.2,
                max_exclusive: d.range.3,
                integer: d.integer,
            })
            .collect()
    }

    /// Current value of parameter `name`.
    pub fn param(&self, name: &str) -> Result<f64, DemError> {
        let d = self
            .defs()
            .into_iter()
            .find(|d| d.name == name)
            .ok_or_else(|| DemError::UnknownParameter(name.to_string()))?;
        Ok(self.get(d.target))
    }

    /// Set parameter `name` to `value`: checked against its range, then the whole scenario is
    /// validated; on error the scenario is left unchanged.
    pub fn set_param(&mut self, name: &str, value: f64) -> Result<(), DemError> {
        let Some(d) = self.defs().into_iter().find(|d| d.name == name) else {
            if self.moisture_overrides().iter().any(|h| h == name) {
                return Err(DemError::config(name, "is set by the [soil_moisture] table; set soil.moisture instead"));
            }
            return Err(DemError::UnknownParameter(name.to_string()));
        };
        let (lo, hi, lo_x, hi_x) = d.range;
        let ok_lo = if lo_x { value > lo } else { value >= lo };
        let ok_hi = if hi_x { value < hi } else { value <= hi };
        if !(value.is_finite() && ok_lo && ok_hi) {
            let (l, r) = (if lo_x { "(" } else { "[" }, if hi_x { ")" } else { "]" });
            return Err(DemError::param(name, value, format!("must be in {l}{lo}, {hi}{r}")));
        }
        if d.integer && value.fract() != 0.0 {
            return Err(DemError::param(name, value, "must be an integer"));
        }
        let old = self.clone();
        self.put(d.target, value);
        if let Err(e) = self.validate().and_then(|()| self.apply_moisture()) {
            *self = old;
            return Err(e);
        }
        Ok(())
    }
}

impl World {
    /// Build the world of a scenario: materials and mixed tables, container, tools, and the bed
    /// placed on its lattice (not settled; call [`World::settle`]).
    pub fn new(s: &Scenario) -> Result<World, DemError> {
        let mut w = s.builder()?.build()?;
        crate::scenario_particles::cut_furrows(s, &mut w)?;
        if let Some(bs) = s.bonds.as_ref().filter(|b| b.formation_time > 0.0) {
            for &[a, b] in &bs.pairs {
                w.bonds.schedule(bs.formation_time, a, b, bs.params())?;
            }
        }
        Ok(w)
    }
}
