//! The system description: a TOML file naming the components (FMUs, or workspace units to pack),
//! their parameters, the connections between them, the experiment and what to record.
//!
//! ```toml
//! name = "press-roller"
//! description = "Press roller on a soil bin"
//! [experiment]
//! start = 0.0                  # s (default 0)
//! stop = 0.5                   # s
//! step = 1e-3                  # communication step h [s]
//! algorithm = "gauss-seidel"   # "jacobi", "gauss-seidel" (default) or "iterative"
//! order = ["mbd", "dem"]       # Gauss–Seidel order (default: component order)
//! # tolerance = 1e-6           # optional, passed to fmi2SetupExperiment
//! # extrapolation = "linear"   # input extrapolation: "constant" (default) or "linear"
//! # [experiment.adaptive]      # adaptive communication step (step = the first step)
//! # tolerance = 1e-3           # interface error tolerance, relative (default 1e-3)
//! # absolute_tolerance = 1e-3  # absolute [output units] (default: tolerance)
//! # min_step = 1e-6            # [s] (default step/1000)
//! # max_step = 1e-2            # [s] (default 1000·step, at most stop − start)
//! # safety = 0.9               # controller safety factor (default 0.9)
//! # rollback = true            # reject and retry through FMU state (default true)
//! # estimate_from = ["mbd"]     # outputs the error estimate judges (default: every connected one)
//! # [experiment.iterative]     # settings of algorithm = "iterative"
//! # tolerance = 1e-6           # convergence tolerance, relative (default 1e-6)
//! # absolute_tolerance = 1e-6  # absolute (default: tolerance)
//! # max_iterations = 10        # passes per step, predictor included (default 10)
//! # sweep = "gauss-seidel"     # or "jacobi" (default "gauss-seidel")
//! # averaged = ["dem"]         # components whose outputs are step averages: their inputs hold
//! #                            # the iterate's end value (default none)
//!
//! [[component]]
//! name = "mbd"
//! unit = "fmu-mbd"             # workspace crate to pack from source (its cdylib); OR
//! # fmu = "mbd.fmu"            # a ready FMU file (path relative to the system file)
//! resources = "mbd"            # folder next to the system file, copied into resources/ (pack only)
//! [component.parameters]
//! "roller_spring.stiffness" = 16700.0
//!
//! [[coupling]]                 # the DEM–MBD body contract, expanded into 26 connections
//! body = "roller"
//! motion_from = "mbd"          # roller.{pos.x,y,z, quat.w,x,y,z, vel.x,y,z, omega.x,y,z}
//! loads_from = "dem"           # roller.{force,torque}.{x,y,z}
//!
//! [[connection]]
//! from = "mbd.some.output"     # component.variable (split at the first '.')
//! to = "dem.some.input"
//!
//! [[power_bond]]               # an energy residual for a force–velocity pair besides those of
//! force = "dem.f"              # the couplings: a force output and the velocity output of the
//! velocity = "mbd.v"           # component it acts on, each connected to the other component
//!
//! [output]
//! signals = ["mbd.roller.pos.z"]   # recorded besides every connected signal
//! interval = 1e-3                  # optional; default every communication step
//! ```
//!
//! Checks happen in two stages, each error naming the system file and the entry: [`System::load`]
//! checks what the file alone decides (unknown component, duplicate targets, `step <= 0`,
//! `stop < start`, …); [`System::check_against`] checks the connections, parameters and
//! signals against the components' model descriptions once the FMUs are open.

mod overrides;
mod problems;

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

use fmu_core::md::ModelDescription;
use fmu_core::variable::{Causality, Variability};
use serde::{Deserialize, Serialize};

use crate::master::{Extrapolation, Sweep};

pub use overrides::{Override, OverrideError};
pub use problems::{Problem, SystemError};

/// The file name an example folder holds its system description in.
pub const SYSTEM_FILE: &str = "system.toml";

/// A system description.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct System {
    /// Name (also the folder of its checked-in model descriptions).
    pub name: String,
    /// What it shows.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    /// The experiment.
    pub experiment: Experiment,
    /// The components, in order.
    #[serde(rename = "component", default)]
    pub components: Vec<Component>,
    /// DEM–MBD body couplings, each expanded into connections.
    #[serde(rename = "coupling", default, skip_serializing_if = "Vec::is_empty")]
    pub couplings: Vec<Coupling>,
    /// Single connections.
    #[serde(rename = "connection", default, skip_serializing_if = "Vec::is_empty")]
    pub connections: Vec<Connection>,
    /// Force–velocity pairs whose energy residual is reported, besides those of the couplings.
    #[serde(rename = "power_bond", default, skip_serializing_if = "Vec::is_empty")]
    pub power_bonds: Vec<PowerBond>,
    /// What to record.
    #[serde(default, skip_serializing_if = "Output::is_empty")]
    pub output: Output,
    /// The file it was read from (paths in it are relative to its folder).
    #[serde(skip)]
    pub path: PathBuf,
    /// The `.ssp` archive `path` was unpacked from, if it came from one (what a run records as
    /// its system file: the unpacked copy is a cache).
    #[serde(skip)]
    pub archive: Option<PathBuf>,
}

/// `[experiment]`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Experiment {
    /// Start time \[s\].
    #[serde(default)]
    pub start: f64,
    /// Stop time \[s\].
    pub stop: f64,
    /// Communication step h \[s\].
    pub step: f64,
    /// The master algorithm.
    #[serde(default)]
    pub algorithm: AlgorithmKind,
    /// Gauss–Seidel order of the components (default: component order).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub order: Option<Vec<String>>,
    /// Tolerance passed to fmi2SetupExperiment.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tolerance: Option<f64>,
    /// Input extrapolation over a step.
    #[serde(default, skip_serializing_if = "is_default")]
    pub extrapolation: Extrapolation,
    /// Adaptive communication step (`[experiment.adaptive]`); absent: fixed step.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub adaptive: Option<AdaptiveConfig>,
    /// Settings of the iterative algorithm (`[experiment.iterative]`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub iterative: Option<IterativeConfig>,
}

fn is_default<T: Default + PartialEq>(x: &T) -> bool {
    *x == T::default()
}

/// `[experiment.adaptive]`: the communication step follows an interface error estimate, with a
/// PI controller (see `host::master::Adaptive`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AdaptiveConfig {
    /// Relative tolerance of the interface error estimate.
    #[serde(default = "default_adaptive_tolerance")]
    pub tolerance: f64,
    /// Absolute tolerance \[output units\] (default: `tolerance`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub absolute_tolerance: Option<f64>,
    /// Smallest step \[s\] (default `step`/1000).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub min_step: Option<f64>,
    /// Largest step \[s\] (default 1000·`step`, at most `stop − start`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_step: Option<f64>,
    /// Safety factor of the controller, in (0, 1].
    #[serde(default = "default_safety")]
    pub safety: f64,
    /// Reject and retry steps through FMU state (needs canGetAndSetFMUstate); `false` only
    /// adapts the next step.
    #[serde(default = "yes")]
    pub rollback: bool,
    /// The outputs the error estimate judges: `component` (all its connected outputs) or
    /// `component.variable`; empty: every connected output.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub estimate_from: Vec<String>,
}

/// `[experiment.iterative]`: the settings of `algorithm = "iterative"`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct IterativeConfig {
    /// Relative convergence tolerance of the interface values.
    #[serde(default = "default_iterative_tolerance")]
    pub tolerance: f64,
    /// Absolute convergence tolerance \[output units\] (default: `tolerance`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub absolute_tolerance: Option<f64>,
    /// Largest number of passes per step, the predictor included.
    #[serde(default = "default_max_iterations")]
    pub max_iterations: usize,
    /// How members are visited within a pass.
    #[serde(default, skip_serializing_if = "is_default")]
    pub sweep: Sweep,
    /// Components whose outputs are averages over the step they end (the DEM unit): inputs
    /// fed from them hold the latest iterate's end value over the step.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub averaged: Vec<String>,
}

impl Default for IterativeConfig {
    fn default() -> Self {
        Self {
            tolerance: default_iterative_tolerance(),
            absolute_tolerance: None,
            max_iterations: default_max_iterations(),
            sweep: Sweep::default(),
            averaged: Vec::new(),
        }
    }
}

fn default_adaptive_tolerance() -> f64 {
    1e-3
}
fn default_safety() -> f64 {
    0.9
}
fn yes() -> bool {
    true
}
fn default_iterative_tolerance() -> f64 {
    1e-6
}
fn default_max_iterations() -> usize {
    10
}

/// `[[power_bond]]`: a force–velocity connection pair whose energy residual is reported.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PowerBond {
    /// The force (or torque) output, `component.variable`, acting on the velocity's component.
    pub force: String,
    /// The velocity (or angular velocity) output, `component.variable`.
    pub velocity: String,
}

/// The master algorithms a system file can name.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum AlgorithmKind {
    /// Every component steps with the inputs of the last communication point.
    Jacobi,
    /// Components step one after another, each with the newest outputs of the others.
    #[default]
    GaussSeidel,
    /// Each step repeated with rollback until the interface values converge.
    Iterative,
}

impl AlgorithmKind {
    /// The name as written in a system file.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Jacobi => "jacobi",
            Self::GaussSeidel => "gauss-seidel",
            Self::Iterative => "iterative",
        }
    }
}

impl std::str::FromStr for AlgorithmKind {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "jacobi" => Ok(Self::Jacobi),
            "gauss-seidel" => Ok(Self::GaussSeidel),
            "iterative" => Ok(Self::Iterative),
            _ => Err(format!("unknown algorithm '{s}' (expected \"jacobi\", \"gauss-seidel\" or \"iterative\")")),
        }
    }
}

/// `[[component]]`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Component {
    /// Name, unique in the system (no '.').
    pub name: String,
    /// Workspace crate to pack (its cdylib).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub unit: Option<String>,
    /// A ready FMU file, relative to the system file.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fmu: Option<PathBuf>,
    /// Folder copied into the FMU's `resources/` when packing, relative to the system file.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub resources: Option<PathBuf>,
    /// Parameter values set before initialization.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub parameters: BTreeMap<String, f64>,
}

/// `[[coupling]]`: the DEM–MBD body contract (DESIGN.md) for one tool body.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Coupling {
    /// Body name, the same in both units.
    pub body: String,
    /// The component that outputs the body's pose and velocities (the MBD unit).
    pub motion_from: String,
    /// The component that outputs the contact force and torque (the DEM unit).
    pub loads_from: String,
}

/// The motion channels of a coupled body, from `motion_from` to `loads_from`.
pub const MOTION_CHANNELS: &[&str] = &[
    "pos.x", "pos.y", "pos.z", "quat.w", "quat.x", "quat.y", "quat.z", "vel.x", "vel.y", "vel.z", "omega.x", "omega.y",
    "omega.z",
];
/// The load channels of a coupled body, from `loads_from` to `motion_from`.
pub const LOAD_CHANNELS: &[&str] = &["force.x", "force.y", "force.z", "torque.x", "torque.y", "torque.z"];

/// `[[connection]]`.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Connection {
    /// Source, `component.variable` (an output).
    pub from: String,
    /// Target, `component.variable` (an input).
    pub to: String,
}

/// `[output]`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Output {
    /// Signals recorded besides every connected signal, `component.variable`.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub signals: Vec<String>,
    /// Recording interval \[s\], a multiple of the step; default every step.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub interval: Option<f64>,
}

impl Output {
    fn is_empty(&self) -> bool {
        self.signals.is_empty() && self.interval.is_none()
    }
}

/// A variable of a component, written `component.variable`.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct VarRef {
    /// Component name.
    pub component: String,
    /// Variable name in that component.
    pub variable: String,
}

impl VarRef {
    /// Splits `component.variable` at the first '.'.
    pub fn parse(s: &str) -> Option<Self> {
        let (c, v) = s.split_once('.')?;
        (!c.is_empty() && !v.is_empty()).then(|| Self { component: c.to_owned(), variable: v.to_owned() })
    }
}

impl std::fmt::Display for VarRef {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}.{}", self.component, self.variable)
    }
}

/// One connection after expanding couplings, with the entry it came from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Link {
    /// The source output.
    pub from: VarRef,
    /// The target input.
    pub to: VarRef,
    /// The entry of the system file, e.g. `[[connection]] #2`.
    pub entry: String,
}

impl System {
    /// Reads and checks a system file — TOML, or an SSP `.ssd` / `.ssp` ([`crate::ssp`]); a
    /// folder means its `system.toml` (or `SystemStructure.ssd`).
    pub fn load(path: impl AsRef<Path>) -> Result<Self, SystemError> {
        let path = resolve_path(path.as_ref());
        if crate::ssp::is_ssp_path(&path) {
            let sys = crate::ssp::load(&path)?;
            sys.validate()?;
            return Ok(sys);
        }
        let text = std::fs::read_to_string(&path).map_err(|source| SystemError::Io { path: path.clone(), source })?;
        Self::from_toml(&text, &path)
    }

    /// Parses and checks the text of a system file read from `path`.
    pub fn from_toml(text: &str, path: &Path) -> Result<Self, SystemError> {
        let mut sys: System = toml::from_str(text)
            .map_err(|e| SystemError::Parse { path: path.to_owned(), message: e.to_string().trim_end().to_owned() })?;
        sys.path = path.to_owned();
        sys.validate()?;
        Ok(sys)
    }

    /// Writes the description back as TOML.
    pub fn to_toml(&self) -> String {
        let mut s = toml::to_string_pretty(self).expect("a system description serializes to TOML");
        if !s.ends_with('\n') {
            s.push('\n');
        }
        s
    }

    /// The folder that paths in the file are relative to.
    pub fn base_dir(&self) -> PathBuf {
        match self.path.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_owned(),
            _ => PathBuf::from("."),
        }
    }

    /// A component by name.
    pub fn component(&self, name: &str) -> Option<&Component> {
        self.components.iter().find(|c| c.name == name)
    }

    /// The FMU file of a component given by `fmu = …`, resolved against the system file.
    pub fn fmu_path(&self, c: &Component) -> Option<PathBuf> {
        c.fmu.as_ref().map(|p| self.base_dir().join(p))
    }

    /// The resources folder of a component, resolved against the system file.
    pub fn resources_path(&self, c: &Component) -> Option<PathBuf> {
        c.resources.as_ref().map(|p| self.base_dir().join(p))
    }

    /// Every connection, couplings expanded (couplings first, then `[[connection]]`s).
    pub fn links(&self) -> Vec<Link> {
        let mut out = Vec::new();
        for (k, c) in self.couplings.iter().enumerate() {
            let entry = format!("[[coupling]] #{} (body = \"{}\")", k + 1, c.body);
            let var =
                |comp: &str, ch: &str| VarRef { component: comp.to_owned(), variable: format!("{}.{ch}", c.body) };
            for ch in MOTION_CHANNELS {
                out.push(Link { from: var(&c.motion_from, ch), to: var(&c.loads_from, ch), entry: entry.clone() });
            }
            for ch in LOAD_CHANNELS {
                out.push(Link { from: var(&c.loads_from, ch), to: var(&c.motion_from, ch), entry: entry.clone() });
            }
        }
        for (k, c) in self.connections.iter().enumerate() {
            let entry = format!("[[connection]] #{} (from = \"{}\", to = \"{}\")", k + 1, c.from, c.to);
            if let (Some(from), Some(to)) = (VarRef::parse(&c.from), VarRef::parse(&c.to)) {
                out.push(Link { from, to, entry });
            }
        }
        out
    }

    /// Every power bond as (force, velocity): per `[[coupling]]` force·vel and torque·omega on
    /// each axis, then the `[[power_bond]]` entries (those that parse).
    pub fn power_bond_pairs(&self) -> Vec<(VarRef, VarRef)> {
        let mut out = Vec::new();
        for c in &self.couplings {
            let var =
                |comp: &str, ch: String| VarRef { component: comp.to_owned(), variable: format!("{}.{ch}", c.body) };
            for (load, motion) in [("force", "vel"), ("torque", "omega")] {
                for axis in ["x", "y", "z"] {
                    out.push((
                        var(&c.loads_from, format!("{load}.{axis}")),
                        var(&c.motion_from, format!("{motion}.{axis}")),
                    ));
                }
            }
        }
        for b in &self.power_bonds {
            if let (Some(f), Some(v)) = (VarRef::parse(&b.force), VarRef::parse(&b.velocity)) {
                out.push((f, v));
            }
        }
        out
    }

    /// The Gauss–Seidel order as component indices.
    pub fn order(&self) -> Vec<usize> {
        match &self.experiment.order {
            Some(o) => o.iter().filter_map(|n| self.components.iter().position(|c| &c.name == n)).collect(),
            None => (0..self.components.len()).collect(),
        }
    }

    /// The signals recorded: every connection source (in connection order), then the
    /// `[output]` signals, without repeats.
    pub fn recorded_signals(&self) -> Vec<VarRef> {
        let mut seen = BTreeSet::new();
        let mut out = Vec::new();
        let extra = self.output.signals.iter().filter_map(|s| VarRef::parse(s));
        for v in self.links().into_iter().map(|l| l.from).chain(extra) {
            if seen.insert(v.clone()) {
                out.push(v);
            }
        }
        out
    }

    fn invalid(&self, problems: Vec<Problem>) -> Result<(), SystemError> {
        if problems.is_empty() {
            Ok(())
        } else {
            Err(SystemError::Invalid { path: self.path.clone(), problems })
        }
    }

    /// The checks the file alone decides.
    pub fn validate(&self) -> Result<(), SystemError> {
        let mut p = Vec::new();
        let mut add = |entry: &str, problem: String| p.push(Problem { entry: entry.to_owned(), problem });
        if self.name.trim().is_empty() || self.name.contains(['/', '\\']) {
            add("name", format!("'{}' is not usable as a name (empty, or contains a path separator)", self.name));
        }
        let e = &self.experiment;
        if e.step.is_nan() || e.step <= 0.0 || !e.step.is_finite() {
            add("[experiment] step", format!("step = {} must be a positive number of seconds", e.step));
        }
        if !e.start.is_finite() || !e.stop.is_finite() {
            add("[experiment]", format!("start = {} and stop = {} must be finite", e.start, e.stop));
        } else if e.stop < e.start {
            add("[experiment] stop", format!("stop = {} is before start = {}", e.stop, e.start));
        }
        if let Some(t) = e.tolerance {
            if t.is_nan() || t <= 0.0 {
                add("[experiment] tolerance", format!("tolerance = {t} must be positive"));
            }
        }
        let names: Vec<&str> = self.components.iter().map(|c| c.name.as_str()).collect();
        if names.is_empty() {
            add("[[component]]", "the system has no components".into());
        }
        let mut seen = BTreeSet::new();
        for c in &self.components {
            let entry = format!("[[component]] '{}'", c.name);
            if c.name.is_empty() || c.name.contains(['.', '/', '\\', '=']) || c.name.chars().any(char::is_whitespace) {
                add(&entry, "a component name must be non-empty and contain no '.', '/', '\\', '=' or spaces".into());
            }
            if !seen.insert(c.name.as_str()) {
                add(&entry, "the name is used by two components".into());
            }
            match (&c.unit, &c.fmu) {
                (Some(_), Some(_)) => {
                    add(&entry, "give either unit = \"<crate>\" or fmu = \"<file>\", not both".into())
                }
                (None, None) => add(&entry, "give unit = \"<crate>\" (pack from source) or fmu = \"<file>\"".into()),
                (None, Some(_)) if c.resources.is_some() => add(
                    &entry,
                    "resources applies only to a component packed from a unit (an FMU carries its own resources)"
                        .into(),
                ),
                _ => {}
            }
            for (k, v) in &c.parameters {
                if !v.is_finite() {
                    add(&format!("[[component]] '{}' parameter '{k}'", c.name), format!("value {v} is not finite"));
                }
            }
        }
        let known = |n: &str| names.contains(&n);
        let unknown = |n: &str| {
            let close = crate::suggest::close_names(n, names.iter().copied(), 3);
            if close.is_empty() {
                format!("no component named '{n}' (components: {})", names.join(", "))
            } else {
                format!("no component named '{n}'; close names: {}", close.join(", "))
            }
        };
        if let Some(order) = &e.order {
            let entry = "[experiment] order";
            for n in order {
                if !known(n) {
                    add(entry, unknown(n));
                }
            }
            let listed: BTreeSet<&str> = order.iter().map(String::as_str).collect();
            if listed.len() != order.len() {
                add(entry, "a component is listed twice".into());
            }
            for n in &names {
                if !listed.contains(n) {
                    add(entry, format!("component '{n}' is missing (the order must list every component once)"));
                }
            }
        }
        for (k, c) in self.couplings.iter().enumerate() {
            let entry = format!("[[coupling]] #{} (body = \"{}\")", k + 1, c.body);
            for n in [&c.motion_from, &c.loads_from] {
                if !known(n) {
                    add(&entry, unknown(n));
                }
            }
            if c.motion_from == c.loads_from {
                add(&entry, "motion_from and loads_from are the same component".into());
            }
            if c.body.is_empty() {
                add(&entry, "body is empty".into());
            }
        }
        for (k, c) in self.connections.iter().enumerate() {
            let entry = format!("[[connection]] #{} (from = \"{}\", to = \"{}\")", k + 1, c.from, c.to);
            for (key, s) in [("from", &c.from), ("to", &c.to)] {
                match VarRef::parse(s) {
                    None => add(&entry, format!("{key} = \"{s}\" is not of the form component.variable")),
                    Some(v) if !known(&v.component) => add(&entry, unknown(&v.component)),
                    Some(_) => {}
                }
            }
        }
        let mut targets: BTreeMap<VarRef, String> = BTreeMap::new();
        for l in self.links() {
            if let Some(first) = targets.get(&l.to) {
                add(&l.entry, format!("input {} is already the target of {first}", l.to));
            } else {
                targets.insert(l.to.clone(), l.entry.clone());
            }
        }
        for s in &self.output.signals {
            match VarRef::parse(s) {
                None => add("[output] signals", format!("\"{s}\" is not of the form component.variable")),
                Some(v) if !known(&v.component) => {
                    add("[output] signals", format!("\"{s}\": {}", unknown(&v.component)))
                }
                Some(_) => {}
            }
        }
        for (k, b) in self.power_bonds.iter().enumerate() {
            let entry = format!("[[power_bond]] #{} (force = \"{}\", velocity = \"{}\")", k + 1, b.force, b.velocity);
            let (f, v) = (VarRef::parse(&b.force), VarRef::parse(&b.velocity));
            for (key, s, r) in [("force", &b.force, &f), ("velocity", &b.velocity, &v)] {
                match r {
                    None => add(&entry, format!("{key} = \"{s}\" is not of the form component.variable")),
                    Some(x) if !known(&x.component) => add(&entry, unknown(&x.component)),
                    Some(_) => {}
                }
            }
            if let (Some(f), Some(v)) = (f, v) {
                let links = self.links();
                let feeds = |from: &VarRef, to: &str| links.iter().any(|l| &l.from == from && l.to.component == to);
                if f.component == v.component {
                    add(&entry, "force and velocity are outputs of the same component".into());
                } else {
                    if known(&f.component) && known(&v.component) && !feeds(&f, &v.component) {
                        add(&entry, format!("no connection takes {f} to an input of '{}'", v.component));
                    }
                    if known(&f.component) && known(&v.component) && !feeds(&v, &f.component) {
                        add(&entry, format!("no connection takes {v} to an input of '{}'", f.component));
                    }
                }
            }
        }
        if let Some(a) = &e.adaptive {
            let entry = "[experiment.adaptive]";
            if a.tolerance.is_nan() || a.tolerance <= 0.0 {
                add(entry, format!("tolerance = {} must be positive", a.tolerance));
            }
            if a.absolute_tolerance.is_some_and(|x| x.is_nan() || x < 0.0) {
                add(
                    entry,
                    format!("absolute_tolerance = {} must not be negative", a.absolute_tolerance.unwrap_or(0.0)),
                );
            }
            if a.safety.is_nan() || a.safety <= 0.0 || a.safety > 1.0 {
                add(entry, format!("safety = {} must be in (0, 1]", a.safety));
            }
            for x in &a.estimate_from {
                let component = x.split_once('.').map_or(x.as_str(), |(c, _)| c);
                if !known(component) {
                    add(&format!("{entry} estimate_from \"{x}\""), unknown(component));
                }
            }
            let min = a.min_step.unwrap_or(e.step / 1000.0);
            let max = a.max_step.unwrap_or(f64::INFINITY);
            if min.is_nan() || min <= 0.0 {
                add(entry, format!("min_step = {min} must be a positive number of seconds"));
            } else if max.is_nan() || max < min {
                add(entry, format!("max_step = {max} is below min_step = {min}"));
            } else if e.step < min || e.step > max {
                add(
                    entry,
                    format!(
                        "the first step, [experiment] step = {}, is outside [min_step, max_step] = [{min}, {max}]",
                        e.step
                    ),
                );
            }
        }
        if let Some(it) = &e.iterative {
            let entry = "[experiment.iterative]";
            if it.tolerance.is_nan() || it.tolerance <= 0.0 {
                add(entry, format!("tolerance = {} must be positive", it.tolerance));
            }
            if it.absolute_tolerance.is_some_and(|x| x.is_nan() || x < 0.0) {
                add(
                    entry,
                    format!("absolute_tolerance = {} must not be negative", it.absolute_tolerance.unwrap_or(0.0)),
                );
            }
            for n in &it.averaged {
                if !known(n) {
                    add(&format!("{entry} averaged"), unknown(n));
                }
            }
            if it.max_iterations == 0 {
                add(entry, "max_iterations must be at least 1".into());
            }
            if e.algorithm != AlgorithmKind::Iterative {
                add(
                    entry,
                    format!("these settings apply to algorithm = \"iterative\", not \"{}\"", e.algorithm.as_str()),
                );
            }
        }
        if let Some(i) = self.output.interval {
            let h = e.step;
            let ratio = i / h;
            if i.is_nan() || i <= 0.0 || !i.is_finite() {
                add("[output] interval", format!("interval = {i} must be a positive number of seconds"));
            } else if h > 0.0 && ((ratio - ratio.round()).abs() > 1e-9 * ratio.max(1.0) || ratio.round() < 1.0) {
                add("[output] interval", format!("interval = {i} is not a whole multiple of step = {h}"));
            }
        }
        self.invalid(p)
    }

    /// Checks connections, parameters and recorded signals against the components' model
    /// descriptions (keyed by component name).
    pub fn check_against(&self, mds: &BTreeMap<String, ModelDescription>) -> Result<(), SystemError> {
        let mut p = Vec::new();
        let lookup = |v: &VarRef| -> Result<&fmu_core::md::ScalarVariable, String> {
            let md =
                mds.get(&v.component).ok_or_else(|| format!("no model description for component '{}'", v.component))?;
            md.variable(&v.variable).ok_or_else(|| {
                let close = crate::suggest::close_names(
                    &v.variable,
                    md.model_variables.variables.iter().map(|x| x.name.as_str()),
                    5,
                );
                let hint =
                    if close.is_empty() { String::new() } else { format!("; close names: {}", close.join(", ")) };
                format!("{} has no variable '{}'{hint}", v.component, v.variable)
            })
        };
        for l in self.links() {
            match lookup(&l.from) {
                Err(e) => p.push(Problem { entry: l.entry.clone(), problem: e }),
                Ok(var) if var.causality() != Causality::Output => p.push(Problem {
                    entry: l.entry.clone(),
                    problem: format!(
                        "source {} is not an output (its causality is {})",
                        l.from,
                        var.causality().as_str()
                    ),
                }),
                Ok(var) if var.real.is_none() => p.push(Problem {
                    entry: l.entry.clone(),
                    problem: format!(
                        "source {} is of type {}; only Real connections are supported",
                        l.from,
                        var.type_name()
                    ),
                }),
                Ok(_) => {}
            }
            match lookup(&l.to) {
                Err(e) => p.push(Problem { entry: l.entry.clone(), problem: e }),
                Ok(var) if var.causality() != Causality::Input => p.push(Problem {
                    entry: l.entry.clone(),
                    problem: format!("target {} is not an input (its causality is {})", l.to, var.causality().as_str()),
                }),
                Ok(var) if var.real.is_none() => p.push(Problem {
                    entry: l.entry.clone(),
                    problem: format!(
                        "target {} is of type {}; only Real connections are supported",
                        l.to,
                        var.type_name()
                    ),
                }),
                Ok(_) => {}
            }
        }
        for c in &self.components {
            for name in c.parameters.keys() {
                let entry = format!("[[component]] '{}' parameter '{name}'", c.name);
                let v = VarRef { component: c.name.clone(), variable: name.clone() };
                match lookup(&v) {
                    Err(e) => p.push(Problem { entry, problem: e }),
                    Ok(var) if var.real.is_none() => p.push(Problem {
                        entry,
                        problem: format!("it is of type {}; only Real parameters can be set", var.type_name()),
                    }),
                    Ok(var) if var.variability() == Variability::Constant => {
                        p.push(Problem { entry, problem: "it is a constant".into() })
                    }
                    Ok(var) if !matches!(var.causality(), Causality::Parameter | Causality::Input) => p.push(Problem {
                        entry,
                        problem: format!("it is not a parameter (its causality is {})", var.causality().as_str()),
                    }),
                    Ok(_) => {}
                }
            }
        }
        for s in &self.output.signals {
            if let Some(v) = VarRef::parse(s) {
                match lookup(&v) {
                    Err(e) => p.push(Problem { entry: "[output] signals".into(), problem: format!("\"{s}\": {e}") }),
                    Ok(var) if var.real.is_none() => p.push(Problem {
                        entry: "[output] signals".into(),
                        problem: format!("\"{s}\" is of type {}; only Real signals are recorded", var.type_name()),
                    }),
                    Ok(_) => {}
                }
            }
        }
        self.invalid(p)
    }

    /// Applies `--set component.parameter=value` overrides.
    pub fn apply_overrides(&mut self, overrides: &[Override]) -> Result<(), SystemError> {
        let names: Vec<String> = self.components.iter().map(|c| c.name.clone()).collect();
        let mut p = Vec::new();
        for o in overrides {
            match self.components.iter_mut().find(|c| c.name == o.component) {
                Some(c) => {
                    c.parameters.insert(o.parameter.clone(), o.value);
                }
                None => p.push(Problem {
                    entry: format!("--set {o}"),
                    problem: format!("no component named '{}' (components: {})", o.component, names.join(", ")),
                }),
            }
        }
        self.invalid(p)
    }
}

/// The system file a command-line argument means: a folder means its `system.toml`, or its
/// `SystemStructure.ssd` when it has no `system.toml` (an unpacked `.ssp`).
pub fn resolve_path(p: &Path) -> PathBuf {
    if p.is_dir() {
        let toml = p.join(SYSTEM_FILE);
        let ssd = p.join(crate::ssp::SSD_FILE);
        if !toml.exists() && ssd.exists() {
            ssd
        } else {
            toml
        }
    } else {
        p.to_owned()
    }
}
