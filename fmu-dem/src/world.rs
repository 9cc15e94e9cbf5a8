//! The DEM state: particle store (structure-of-arrays), walls, tool bodies, mixed material
//! tables, neighbour list with contact history, time and counters. The step pipeline lives in
//! `step.rs`; this file holds construction (`WorldBuilder`, `World::new` from a scenario), the
//! public API the FMU layer calls, and save/restore (serde + postcard).
//!
//! Time step: the Rayleigh time T_R = π R √(ρ/G)/(0.1631 ν + 0.8766) of the smallest particle
//! (EDEM) bounds dt: dt > [`MAX_DT_FRACTION`]·T_R is refused.

use serde::{Deserialize, Serialize};

use crate::bond::{BondParams, BondSet};
use crate::clump::{ClumpPlacement, ClumpSet, ClumpShape, ShapeSphere};
use crate::contact::{ContactLaws, HertzMindlin};
use crate::domain::Aabb;
use crate::error::DemError;
use crate::material::{InteractionPair, Material, MaterialId, MaterialTable};
use crate::measure;
use crate::neighbour::NeighbourList;
use crate::particles::{ParticleSpec, Particles};
use crate::step::StepBuffers;
use crate::timers::StageTimers;
use crate::tool::{BodyLoads, Tool, ToolLoads};
use crate::wall::Wall;
use crate::Vec3;

/// Largest accepted dt as a fraction of the Rayleigh time (EDEM's normal range is 10–40 %).
pub const MAX_DT_FRACTION: f64 = 0.4;

/// Default skin of the neighbour list as a fraction of the mean particle radius.
pub const DEFAULT_SKIN_FRACTION: f64 = 0.25;

/// How the time step is given.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum TimeStep {
    /// dt in seconds.
    Absolute(f64),
    /// dt as a fraction of the Rayleigh time of the smallest particle.
    FractionOfRayleigh(f64),
}

/// Numerical and physical settings of the step.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct StepConfig {
    /// Time step [s].
    pub dt: f64,
    /// Gravity vector [m/s²].
    pub gravity: Vec3,
    /// Blow-up bound on particle speed [m/s].
    pub max_speed: f64,
    /// Particles whose centre leaves this box are removed.
    pub domain: Aabb,
    /// Contact model switches.
    pub model: HertzMindlin,
    /// Settling criterion: max particle speed [m/s].
    pub settle_speed: f64,
}

/// Summary of one [`World::advance`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct AdvanceReport {
    /// Sub-steps taken, n = ceil(h / dt).
    pub substeps: usize,
    /// Sub-step length h / n [s].
    pub dt: f64,
    /// Time at the end [s].
    pub time: f64,
    /// Particles removed during the advance.
    pub removed: u64,
    /// Largest particle speed at the end [m/s].
    pub max_speed: f64,
    /// Neighbour-list builds during the advance.
    pub rebuilds: u64,
}

/// The DEM world.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct World {
    pub(crate) particles: Particles,
    pub(crate) walls: Vec<Wall>,
    pub(crate) tools: Vec<Tool>,
    pub(crate) materials: MaterialTable,
    pub(crate) config: StepConfig,
    pub(crate) neighbours: NeighbourList,
    pub(crate) time: f64,
    pub(crate) steps: u64,
    pub(crate) removed: u64,
    pub(crate) next_id: u32,
    pub(crate) rayleigh_time: f64,
    pub(crate) container: Option<Aabb>,
    pub(crate) last_max_speed: f64,
    /// Bonds (straw chains, listed pairs); see `bond.rs`.
    #[serde(default)]
    pub(crate) bonds: BondSet,
    /// Rigid multi-sphere clumps (empty: sphere-only fast path).
    #[serde(default)]
    pub(crate) clumps: ClumpSet,
    /// Particle factories inserting during the run.
    #[serde(default)]
    pub(crate) factories: Vec<crate::factory::FactoryState>,
    /// False while the bed settles, true once [`World::begin_run`] has set the run's clock:
    /// selects which factories insert (`FactoryPhase`).
    #[serde(default)]
    pub(crate) running: bool,
    /// Critical impact speeds of the material pairs (`impact_time.rs`).
    #[serde(default)]
    pub(crate) impact: crate::impact_time::ImpactLimits,
    #[serde(skip)]
    pub(crate) buffers: StepBuffers,
    #[serde(skip)]
    pub(crate) timers: StageTimers,
}

/// Assembles a [`World`] from materials, particles, walls and tools.
#[derive(Clone, Debug)]
pub struct WorldBuilder {
    materials: MaterialTable,
    particles: Vec<ParticleSpec>,
    walls: Vec<Wall>,
    tools: Vec<Tool>,
    time_step: TimeStep,
    gravity: [f64; 3],
    max_speed: f64,
    domain: Aabb,
    skin: Option<f64>,
    skin_max: Option<f64>,
    allow_tension: bool,
    container: Option<Aabb>,
    settle_speed: f64,
    bonds: Vec<(u32, crate::bond::BondEnd, BondParams)>,
    shapes: Vec<(String, Vec<ShapeSphere>, MaterialId)>,
    clumps: Vec<ClumpPlacement>,
    factories: Vec<crate::factory::FactorySpec>,
}

impl Default for WorldBuilder {
    fn default() -> Self {
        Self::new()
    }
}

impl WorldBuilder {
    /// Defaults: dt = 0.2 T_R, gravity (0, 0, −9.81) m/s², max speed 100 m/s, unbounded domain,
    /// skin 0.25 mean radius, no tension, settle speed 0.01 m/s.
    #[must_use]
    pub fn new() -> Self {
        Self {
            materials: MaterialTable::new(),
            particles: Vec::new(),
            walls: Vec::new(),
            tools: Vec::new(),
            time_step: TimeStep::FractionOfRayleigh(0.2),
            gravity: [0.0, 0.0, -9.81],
            max_speed: 100.0,
            domain: Aabb::everything(),
            skin: None,
            skin_max: None,
            allow_tension: false,
            container: None,
            settle_speed: 0.01,
            bonds: Vec::new(),
            shapes: Vec::new(),
            clumps: Vec::new(),
            factories: Vec::new(),
        }
    }

    /// Add a material; errors name `name.field`.
    pub fn add_material(&mut self, name: &str, m: Material) -> Result<MaterialId, DemError> {
        self.materials.add(name, m)
    }

    /// Set the interaction of two materials.
    pub fn set_interaction(&mut self, a: MaterialId, b: MaterialId, p: InteractionPair) -> Result<&mut Self, DemError> {
        self.materials.set_interaction(a, b, p)?;
        Ok(self)
    }

    /// Choose the contact sub-models (normal, cohesion, rolling) of two materials; validated,
    /// errors name `a_b.field`. Pairs without a call use plain Hertz–Mindlin.
    pub fn set_contact_laws(&mut self, a: MaterialId, b: MaterialId, laws: ContactLaws) -> Result<&mut Self, DemError> {
        self.materials.set_laws(a, b, laws)?;
        Ok(self)
    }

    /// Add a particle (validated at build).
    pub fn add_particle(&mut self, p: ParticleSpec) -> &mut Self {
        self.particles.push(p);
        self
    }

    /// Bond particles `a` and `b` (indices of `add_particle` calls, which are their ids) at
    /// creation with Bonding V2 parameters (see `bond.rs`); checked at build.
    pub fn add_bond(&mut self, a: u32, b: u32, params: BondParams) -> &mut Self {
        self.bonds.push((a, crate::bond::BondEnd::Particle(b), params));
        self
    }

    /// Clamp particle `a` to a fixed virtual sphere of its radius centred at `anchor` [m] with
    /// a Bonding V2 bond (a built-in support, e.g. for a cantilever).
    pub fn add_anchor_bond(&mut self, a: u32, anchor: [f64; 3], params: BondParams) -> &mut Self {
        self.bonds.push((a, crate::bond::BondEnd::Anchor(anchor), params));
        self
    }

    /// Define a clump shape (spheres in the shape frame) of `material`; returns its index.
    /// Mass properties are computed at build (see `clump.rs`).
    pub fn add_shape(&mut self, name: &str, spheres: &[ShapeSphere], material: MaterialId) -> Result<u32, DemError> {
        if self.shapes.iter().any(|(n, _, _)| n == name) {
            return Err(DemError::config(format!("shapes.{name}"), "duplicate shape name"));
        }
        self.shapes.push((name.to_string(), spheres.to_vec(), material));
        Ok(self.shapes.len() as u32 - 1)
    }

    /// Index of shape `name`.
    #[must_use]
    pub fn shape_index(&self, name: &str) -> Option<u32> {
        self.shapes.iter().position(|(n, _, _)| n == name).map(|k| k as u32)
    }

    /// Add a clump (validated at build).
    pub fn add_clump(&mut self, c: ClumpPlacement) -> &mut Self {
        self.clumps.push(c);
        self
    }

    /// Add a particle factory (inserting during the run; validated at build).
    pub fn add_factory(&mut self, f: crate::factory::FactorySpec) -> &mut Self {
        self.factories.push(f);
        self
    }

    /// Add a plane wall.
    pub fn add_wall(&mut self, w: Wall) -> &mut Self {
        self.walls.push(w);
        self
    }

    /// Add the five walls of a box container `[min, max]` [m]; also used by measurements.
    pub fn add_container(&mut self, min: [f64; 3], max: [f64; 3], material: MaterialId) -> Result<&mut Self, DemError> {
        self.walls.extend(Wall::container(min, max, material)?);
        self.container = Some(Aabb::new(min, max));
        Ok(self)
    }

    /// Add a tool body.
    pub fn add_tool(&mut self, t: Tool) -> &mut Self {
        self.tools.push(t);
        self
    }

    /// Time step rule.
    pub fn time_step(&mut self, ts: TimeStep) -> &mut Self {
        self.time_step = ts;
        self
    }

    /// Gravity vector [m/s²].
    pub fn gravity(&mut self, g: [f64; 3]) -> &mut Self {
        self.gravity = g;
        self
    }

    /// Blow-up bound on particle speed [m/s].
    pub fn max_speed(&mut self, v: f64) -> &mut Self {
        self.max_speed = v;
        self
    }

    /// Removal domain.
    pub fn domain(&mut self, d: Aabb) -> &mut Self {
        self.domain = d;
        self
    }

    /// Largest adaptive neighbour-list skin [m] (default 4 × the skin; equal to it: fixed).
    pub fn skin_max(&mut self, s: f64) -> &mut Self {
        self.skin_max = Some(s);
        self
    }

    /// Neighbour-list skin [m].
    pub fn skin(&mut self, s: f64) -> &mut Self {
        self.skin = Some(s);
        self
    }

    /// Allow attractive normal damping force (see `contact::hertz_mindlin`).
    pub fn allow_tension(&mut self, yes: bool) -> &mut Self {
        self.allow_tension = yes;
        self
    }

    /// Settling criterion [m/s].
    pub fn settle_speed(&mut self, v: f64) -> &mut Self {
        self.settle_speed = v;
        self
    }

    /// Material table so far.
    #[must_use]
    pub fn materials(&self) -> &MaterialTable {
        &self.materials
    }

    /// Validate everything and build the world.
    pub fn build(self) -> Result<World, DemError> {
        let nmat = self.materials.len();
        let mut particles = Particles::default();
        let mut rmin = f64::INFINITY;
        let mut rsum = 0.0;
        let mut used = vec![false; nmat];
        for (k, s) in self.particles.iter().enumerate() {
            let bad = |field: &str, why: String| DemError::config(format!("particle {k}.{field}"), why);
            if !(s.radius.is_finite() && s.radius > 0.0) {
                return Err(bad("radius", format!("must be finite and > 0 m (got {})", s.radius)));
            }
            if !s.pos.iter().chain(&s.vel).chain(&s.omega).all(|v| v.is_finite()) {
                return Err(bad("pos/vel/omega", "must be finite".into()));
            }
            let m = s.material.0 as usize;
            if m >= nmat {
                return Err(bad("material", format!("unknown material id {m}")));
            }
            used[m] = true;
            if rmin > s.radius {
                rmin = s.radius;
            }
            rsum += s.radius;
            let density = self.materials.material(s.material).density;
            particles.push(k as u32, s, density);
        }
        let mut clumps = ClumpSet::default();
        for (name, spheres, mat) in &self.shapes {
            if mat.0 as usize >= nmat {
                return Err(DemError::config(
                    format!("shapes.{name}.material"),
                    format!("unknown material id {}", mat.0),
                ));
            }
            used[mat.0 as usize] = true;
            let density = self.materials.material(*mat).density;
            clumps.add_shape(ClumpShape::new(name, spheres, density, mat.0)?)?;
        }
        let mut next_id = particles.len() as u32;
        for (k, c) in self.clumps.iter().enumerate() {
            let n = clumps
                .push(&mut particles, c, &mut next_id)
                .map_err(|e| DemError::config(format!("clump {k}"), e.to_string()))?;
            let sh = &clumps.shapes()[c.shape as usize];
            rmin = rmin.min(sh.min_radius() * c.scale);
            rsum += sh.spheres.iter().map(|s| s.radius * c.scale).sum::<f64>();
            debug_assert!(n > 0);
        }
        let mut factories = Vec::with_capacity(self.factories.len());
        for f in &self.factories {
            factories.push(crate::factory::FactoryState::new(f.clone(), &clumps, &self.materials)?);
            used[f.material.0 as usize] = true;
        }
        // Every pair that can meet needs an interaction.
        let body_mats: Vec<MaterialId> =
            self.walls.iter().map(|w| w.material).chain(self.tools.iter().map(|t| t.material)).collect();
        for a in (0..nmat).filter(|&a| used[a]) {
            let ma = MaterialId(a as u16);
            let partners =
                (0..nmat).filter(|&b| used[b]).map(|b| MaterialId(b as u16)).chain(body_mats.iter().copied());
            for mb in partners {
                if mb.0 as usize >= nmat {
                    return Err(DemError::config("material", format!("unknown material id {}", mb.0)));
                }
                if self.materials.coeffs(ma.0, mb.0).is_none() {
                    return Err(DemError::config(
                        format!("{}_{}", self.materials.name(ma), self.materials.name(mb)),
                        "no interaction (restitution, friction) defined for this material pair",
                    ));
                }
            }
        }
        for (k, t) in self.tools.iter().enumerate() {
            if self.tools[..k].iter().any(|o| o.name == t.name) {
                return Err(DemError::config(format!("tools.{}", t.name), "duplicate tool name"));
            }
        }
        if self.walls.len() + self.tools.len() > crate::neighbour::MAX_BODIES {
            return Err(DemError::config("tools", "too many bodies"));
        }
        // Rayleigh time of the smallest particle (over the particle materials in use).
        let rayleigh =
            self.particles
                .iter()
                .map(|s| self.materials.material(s.material).rayleigh_time(s.radius))
                .chain((0..particles.len()).filter(|&i| particles.clump[i] != crate::particles::NO_CLUMP).map(|i| {
                    self.materials.material(MaterialId(particles.material[i])).rayleigh_time(particles.radius[i])
                }))
                .chain(factories.iter().map(|f| f.rayleigh_time(&self.materials)))
                .fold(f64::INFINITY, f64::min);
        let dt = match self.time_step {
            TimeStep::Absolute(dt) => dt,
            TimeStep::FractionOfRayleigh(f) => {
                if !(f.is_finite() && f > 0.0 && f <= MAX_DT_FRACTION) {
                    return Err(DemError::param(
                        "dt_fraction_of_rayleigh",
                        f,
                        format!("must be in (0, {MAX_DT_FRACTION}]"),
                    ));
                }
                if !rayleigh.is_finite() {
                    return Err(DemError::config(
                        "dt_fraction_of_rayleigh",
                        "needs particles to compute the Rayleigh time; give dt instead",
                    ));
                }
                f * rayleigh
            }
        };
        if !(dt.is_finite() && dt > 0.0) {
            return Err(DemError::param("dt", dt, "must be finite and > 0 s"));
        }
        if rayleigh.is_finite() && dt > MAX_DT_FRACTION * rayleigh {
            return Err(DemError::TimeStepTooLarge {
                dt,
                fraction: dt / rayleigh,
                rayleigh,
                radius: rmin,
                limit: MAX_DT_FRACTION,
                max_dt: MAX_DT_FRACTION * rayleigh,
            });
        }
        if !(self.max_speed.is_finite() && self.max_speed > 0.0) {
            return Err(DemError::param("max_speed", self.max_speed, "must be finite and > 0 m/s"));
        }
        if !self.gravity.iter().all(|g| g.is_finite()) {
            return Err(DemError::config("gravity", "must be finite"));
        }
        let mean_r = if particles.is_empty() {
            factories.iter().map(|f| f.nominal_radius()).fold(0.0, f64::max)
        } else {
            rsum / particles.len() as f64
        };
        let skin = self.skin.unwrap_or(DEFAULT_SKIN_FRACTION * mean_r);
        if !(skin.is_finite() && skin >= 0.0) {
            return Err(DemError::param("skin", skin, "must be finite and >= 0 m"));
        }
        // Gap-acting laws (JKR) widen the contact search by their largest gap, bounded with the
        // largest effective radius (R* = r for a wall; −δc grows with R*).
        let rmax = particles.radius.iter().copied().fold(0.0, f64::max);
        let mut neighbours = NeighbourList::new(skin);
        if let Some(m) = self.skin_max {
            if !(m.is_finite() && m >= skin) {
                return Err(DemError::param("skin_max", m, format!("must be finite and >= the skin ({skin} m)")));
            }
            neighbours.set_skin_max(m);
        }
        neighbours.configure(self.materials.max_gap(rmax), !self.materials.all_plain());
        let mut w = World {
            particles,
            walls: self.walls,
            tools: self.tools,
            materials: self.materials,
            config: StepConfig {
                dt,
                gravity: Vec3::from(self.gravity),
                max_speed: self.max_speed,
                domain: self.domain,
                model: HertzMindlin { allow_tension: self.allow_tension },
                settle_speed: self.settle_speed,
            },
            neighbours,
            time: 0.0,
            steps: 0,
            removed: 0,
            next_id,
            rayleigh_time: rayleigh,
            container: self.container,
            last_max_speed: 0.0,
            bonds: BondSet::default(),
            clumps,
            factories,
            running: false,
            impact: Default::default(),
            buffers: StepBuffers::default(),
            timers: StageTimers::default(),
        };
        w.last_max_speed = measure::max_speed(&w.particles);
        w.refresh_impact_limits();
        for (a, b, params) in self.bonds {
            match b {
                crate::bond::BondEnd::Particle(b) => w.bonds.add(&w.particles, &w.clumps, a, b, params)?,
                crate::bond::BondEnd::Anchor(x) => w.bonds.add_anchor(&w.particles, &w.clumps, a, x, params)?,
            }
        }
        w.bonds.check_time_step(w.config.dt)?;
        // Particles starting outside the domain are removed (and counted) right away.
        let gone = if w.clumps.is_empty() {
            w.particles.remove_outside(&w.config.domain)
        } else {
            w.clumps.remove_outside(&mut w.particles, &w.config.domain)
        };
        w.removed += gone as u64;
        Ok(w)
    }
}

impl World {
    /// Time [s].
    #[must_use]
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Set the clock [s] (without changing the phase; see [`World::begin_run`]).
    pub fn set_time(&mut self, t: f64) {
        self.time = t;
    }

    /// End the settling phase: set the clock to the run's start time `t0` [s] and switch the
    /// factories over to the run phase (`FactoryPhase::Run`, whose `start_time` is on this
    /// clock). Refused, naming the factory, when a settling-phase factory has not finished,
    /// since it would otherwise insert into the running machine or never.
    pub fn begin_run(&mut self, t0: f64) -> Result<(), DemError> {
        if !t0.is_finite() {
            return Err(DemError::param("start time", t0, "must be finite"));
        }
        if let Some(f) = self.pending_settling_factory() {
            let spec = f.spec();
            return Err(DemError::config(
                format!("factories.{}.start_time", spec.name),
                format!(
                    "the factory (phase \"settling\", start_time {} s) had not finished when the bed's settling \
                     ended at t = {:.4} s ({} of its bodies placed); raise bed.settle_time, start it earlier, or \
                     give it phase = \"run\" to insert during the run on the co-simulation clock",
                    spec.start_time,
                    self.time,
                    f.report().placed
                ),
            ));
        }
        self.time = t0;
        self.running = true;
        Ok(())
    }

    /// Steps taken so far.
    #[must_use]
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// Nominal (largest) time step [s].
    #[must_use]
    pub fn dt(&self) -> f64 {
        self.config.dt
    }

    /// Rayleigh time of the smallest particle at build [s] (infinite without particles).
    #[must_use]
    pub fn rayleigh_time(&self) -> f64 {
        self.rayleigh_time
    }

    /// Bonds and their state.
    #[must_use]
    pub fn bonds(&self) -> &BondSet {
        &self.bonds
    }

    /// Bond set, to add or schedule bonds between existing particles.
    pub fn bonds_mut(&mut self) -> &mut BondSet {
        &mut self.bonds
    }

    /// Bond two existing particles (ids) now.
    pub fn add_bond(&mut self, a: u32, b: u32, params: BondParams) -> Result<(), DemError> {
        self.bonds.add(&self.particles, &self.clumps, a, b, params)
    }

    /// Clamp particle `a` (id) now to a fixed virtual sphere of its radius at `anchor` [m].
    pub fn add_anchor_bond(&mut self, a: u32, anchor: [f64; 3], params: BondParams) -> Result<(), DemError> {
        self.bonds.add_anchor(&self.particles, &self.clumps, a, anchor, params)
    }

    /// Change gravity [m/s²] (e.g. a slow load ramp in a test).
    pub fn set_gravity(&mut self, g: [f64; 3]) -> Result<(), DemError> {
        if !g.iter().all(|v| v.is_finite()) {
            return Err(DemError::config("gravity", "must be finite"));
        }
        self.config.gravity = Vec3::from(g);
        Ok(())
    }

    /// Step settings.
    #[must_use]
    pub fn config(&self) -> &StepConfig {
        &self.config
    }

    /// Particle store (read-only).
    #[must_use]
    pub fn particles(&self) -> &Particles {
        &self.particles
    }

    /// Number of particles.
    #[must_use]
    pub fn particle_count(&self) -> usize {
        self.particles.len()
    }

    /// Particles removed so far for leaving the domain.
    #[must_use]
    pub fn removed_count(&self) -> u64 {
        self.removed
    }

    /// Materials and mixed pair coefficients.
    #[must_use]
    pub fn materials(&self) -> &MaterialTable {
        &self.materials
    }

    /// Neighbour list and contact history.
    #[must_use]
    pub fn neighbours(&self) -> &NeighbourList {
        &self.neighbours
    }

    /// The container box, if the world has one.
    #[must_use]
    pub fn container(&self) -> Option<Aabb> {
        self.container
    }

    /// Walls.
    #[must_use]
    pub fn walls(&self) -> &[Wall] {
        &self.walls
    }

    /// Tools.
    #[must_use]
    pub fn tools(&self) -> &[Tool] {
        &self.tools
    }

    /// Index of the tool called `name`.
    #[must_use]
    pub fn tool_index(&self, name: &str) -> Option<usize> {
        self.tools.iter().position(|t| t.name == name)
    }

    fn tool_mut(&mut self, idx: usize) -> Result<&mut Tool, DemError> {
        let count = self.tools.len();
        self.tools.get_mut(idx).ok_or(DemError::UnknownTool { index: idx, count })
    }

    /// Set a tool's pose at the start of the next advance and its constant velocities there:
    /// position [m], unit quaternion (w, x, y, z), linear velocity [m/s] and angular velocity
    /// [rad/s], world frame. Rejects non-finite values and |q| ≠ 1 (tolerance 1e-6).
    pub fn set_tool_motion(
        &mut self,
        idx: usize,
        pos: [f64; 3],
        quat: [f64; 4],
        vel: [f64; 3],
        omega: [f64; 3],
    ) -> Result<(), DemError> {
        self.tool_mut(idx)?.set_motion(pos, quat, vel, omega)
    }

    /// Loads on tool `idx` from the last advance: force and torque (about its reference point,
    /// world frame) averaged over the advance and of its last sub-step.
    pub fn tool_force(&self, idx: usize) -> Result<ToolLoads, DemError> {
        self.tools.get(idx).map(Tool::loads).ok_or(DemError::UnknownTool { index: idx, count: self.tools.len() })
    }

    /// Loads on wall `idx` from the last advance (torque about the wall's point).
    pub fn wall_force(&self, idx: usize) -> Result<BodyLoads, DemError> {
        self.walls.get(idx).map(|w| w.loads.result).ok_or(DemError::UnknownWall { index: idx, count: self.walls.len() })
    }

    /// Kinetic energy, translational + rotational [J].
    #[must_use]
    pub fn kinetic_energy(&self) -> f64 {
        let (t, r) = self.kinetic_energy_parts();
        t + r
    }

    /// Kinetic energy split (translational, rotational) [J]; clumps count as rigid bodies.
    #[must_use]
    pub fn kinetic_energy_parts(&self) -> (f64, f64) {
        if self.clumps.is_empty() {
            return measure::kinetic_energy(&self.particles);
        }
        crate::clump_world::kinetic_energy(self)
    }

    /// Gravitational potential energy −Σ m g·x (zero at the origin) [J]; clumps at their centre
    /// of mass.
    #[must_use]
    pub fn potential_energy(&self) -> f64 {
        if self.clumps.is_empty() {
            return measure::potential_energy(&self.particles, &self.config.gravity);
        }
        crate::clump_world::potential_energy(self)
    }

    /// Rigid clumps (shapes, states).
    #[must_use]
    pub fn clumps(&self) -> &crate::clump::ClumpSet {
        &self.clumps
    }

    /// Largest particle speed [m/s].
    #[must_use]
    pub fn max_speed(&self) -> f64 {
        measure::max_speed(&self.particles)
    }

    /// Bed surface height [m] over the container footprint (or all particles without a
    /// container): mean over columns of the highest particle top; see [`measure::surface_height`].
    #[must_use]
    pub fn bed_surface_z(&self) -> Option<f64> {
        let region = self.footprint();
        measure::surface_height(&self.particles, region, None)
    }

    /// xy footprint `[xmin, ymin, xmax, ymax]` used for bed measurements [m].
    #[must_use]
    pub fn footprint(&self) -> [f64; 4] {
        match self.container {
            Some(c) => [c.min[0], c.min[1], c.max[0], c.max[1]],
            None => [f64::NEG_INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::INFINITY],
        }
    }

    /// Contact force (without gravity) on the particle at storage index `i` in the last step [N].
    #[must_use]
    pub fn contact_force_on(&self, i: usize) -> Option<[f64; 3]> {
        self.buffers.force.get(i).map(|f| (*f).into())
    }

    /// Number of touching (particle–particle, particle–body) contacts in the last step.
    #[must_use]
    pub fn contact_count(&self) -> (usize, usize) {
        (self.buffers.touching_pairs, self.buffers.body_out.iter().filter(|o| o.touching).count())
    }

    /// Per-stage timers.
    #[must_use]
    pub fn stage_timings(&self) -> &StageTimers {
        &self.timers
    }

    /// Serialize the whole state (particles, contact history, tools and their poses and loads,
    /// time, counters) with postcard.
    pub fn save_state(&self) -> Result<Vec<u8>, DemError> {
        postcard::to_stdvec(self).map_err(|e| DemError::State { action: "serialize", message: e.to_string() })
    }

    /// Restore a state written by [`save_state`](Self::save_state); the restored world continues
    /// bit-identically.
    pub fn restore_state(bytes: &[u8]) -> Result<World, DemError> {
        postcard::from_bytes(bytes).map_err(|e| DemError::State { action: "deserialize", message: e.to_string() })
    }

    /// Advance by `h` [s]: n = ceil(h/dt) sub-steps of dt' = h/n ≤ dt, ending exactly at t + h.
    /// Tools move rigidly from their current (input) pose with constant velocities; their loads
    /// are averaged over the advance and the last sub-step's values kept.
    pub fn advance(&mut self, h: f64) -> Result<AdvanceReport, DemError> {
        if !(h.is_finite() && h > 0.0) {
            return Err(DemError::InvalidStepSize { h, reason: "must be finite and > 0".into() });
        }
        let ratio = h / self.config.dt;
        if ratio > 1e9 {
            return Err(DemError::InvalidStepSize {
                h,
                reason: format!("needs more than 1e9 sub-steps of dt = {} s", self.config.dt),
            });
        }
        // A step that is an integer multiple of dt (within 1e-9 relative, as masters' time
        // grids are: fmpy's t(k+1) − t(k), libcosim's integer nanoseconds) runs exactly n
        // sub-steps of the nominal dt, and averages over n·dt: the last bits of h then never
        // reach the particles, so two masters with slightly different time grids get the same
        // bits. Other steps run ceil(h/dt) equal sub-steps ending exactly at t + h.
        let nearest = ratio.round();
        let (n, dt) = if nearest >= 1.0 && (ratio - nearest).abs() <= 1e-9 * nearest {
            (nearest as usize, self.config.dt)
        } else {
            let n = (ratio.ceil() as usize).max(1);
            (n, h / n as f64)
        };
        let h_eff = n as f64 * dt;
        let t0 = self.time;
        let removed0 = self.removed;
        let rebuilds0 = self.neighbours.rebuilds;
        for t in &mut self.tools {
            t.rebase();
            t.loads.begin();
        }
        for w in &mut self.walls {
            w.loads.begin();
        }
        for k in 0..n {
            if !self.factories.is_empty() {
                self.run_factories(t0 + k as f64 * dt)?;
            }
            let tau = k as f64 * dt;
            for t in &mut self.tools {
                t.set_tau(tau);
            }
            self.step(dt)?;
            self.time = t0 + (k + 1) as f64 * dt;
        }
        self.time = t0 + h;
        for t in &mut self.tools {
            t.set_tau(h_eff);
            t.loads.finish(h_eff);
        }
        for w in &mut self.walls {
            w.loads.finish(h_eff);
        }
        Ok(AdvanceReport {
            substeps: n,
            dt,
            time: self.time,
            removed: self.removed - removed0,
            max_speed: self.last_max_speed,
            rebuilds: self.neighbours.rebuilds - rebuilds0,
        })
    }

    /// Replace the material properties named `name` (e.g. after an FMI parameter change) and
    /// re-mix every pair it takes part in. Particle masses are not changed.
    pub fn set_material(&mut self, name: &str, m: Material) -> Result<(), DemError> {
        let id = self.materials.find(name).ok_or_else(|| DemError::config(name, "no such material"))?;
        self.materials.set_material(id, m)
    }

    /// Replace the interaction of two named materials (their contact laws are kept).
    pub fn set_interaction(&mut self, a: &str, b: &str, p: InteractionPair) -> Result<(), DemError> {
        let ia = self.materials.find(a).ok_or_else(|| DemError::config(a, "no such material"))?;
        let ib = self.materials.find(b).ok_or_else(|| DemError::config(b, "no such material"))?;
        self.materials.set_interaction(ia, ib, p)
    }

    /// Replace the contact sub-models of two named materials; the contact search and history
    /// are reconfigured for the new laws (the list is rebuilt at the next step).
    pub fn set_contact_laws(&mut self, a: &str, b: &str, laws: ContactLaws) -> Result<(), DemError> {
        let ia = self.materials.find(a).ok_or_else(|| DemError::config(a, "no such material"))?;
        let ib = self.materials.find(b).ok_or_else(|| DemError::config(b, "no such material"))?;
        self.materials.set_laws(ia, ib, laws)?;
        let rmax = self.particles.radius.iter().copied().fold(0.0, f64::max);
        let extended = self.neighbours.extended() || !self.materials.all_plain();
        self.neighbours.configure(self.materials.max_gap(rmax), extended);
        Ok(())
    }
}
