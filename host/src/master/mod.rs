//! The co-simulation master: a [`World`] of slaves (state), an [`Algorithm`] that advances it by
//! one communication step, and the executor ([`execute`]) that checks the FMUs' capabilities,
//! initializes, steps to the stop time, records, keeps the statistics and terminates.
//!
//! Algorithms, one file each: [`Jacobi`] and [`GaussSeidel`] (explicit, with constant or linear
//! input [`Extrapolation`]), [`Iterative`] (fixed-point iteration with rollback until the
//! interface converges) and [`Adaptive`] (any of them with an interface error estimate, step
//! rejection through FMU state and a PI step-size controller). The energy residual of every
//! force–velocity pair ([`energy`]) and the step statistics ([`CouplingStats`]) go to run.json.
//!
//! Initialization (FMI 2.0.5 §4.2.4): instantiate every component, set its parameters, then
//! fmi2SetupExperiment and fmi2EnterInitializationMode for all; in the algorithm's order, read
//! each component's outputs and set the inputs they feed, once; then
//! fmi2ExitInitializationMode for all. The run records the signals at the start time and after
//! each communication step (or every `[output] interval`).
//!
//! [`run_system`] does all of it for a [`System`] whose components name FMU files; a failure
//! after the FMUs are open gives a [`Run`] with `complete = false` and what was computed so far.

mod adaptive;
mod algorithm;
pub mod energy;
mod execute;
mod extrapolation;
mod gauss_seidel;
pub mod isolate;
mod iterative;
mod jacobi;
mod observer;
mod stats;
mod world;

use std::collections::BTreeMap;
use std::path::PathBuf;
use std::time::Instant;

pub use adaptive::{Adaptive, AdaptiveSettings, EstimateFrom};
pub use algorithm::{Algorithm, Needs, Step};
pub use execute::{execute, require, Plan};
pub use extrapolation::{Extrapolation, InputValue, SourceView};
pub use gauss_seidel::GaussSeidel;
pub use iterative::{Iterative, Sweep};
pub use jacobi::Jacobi;
pub use observer::{StepEvent, StepObserver};
pub use stats::{CouplingStats, EnergyResidual};
pub use world::{Member, Wire, World};

use crate::fmu::{Fmu, FmuError, SlaveOptions};
use crate::results::{ComponentRecord, Run, RunFailure};
use crate::system::{AlgorithmKind, System, SystemError};

/// An error of the master.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum MasterError {
    /// The system description is invalid (alone or against the FMUs).
    #[error(transparent)]
    System(#[from] SystemError),
    /// A component's FMU could not be opened.
    #[error("component '{component}': {source}")]
    Open {
        /// The component.
        component: String,
        /// Why.
        source: FmuError,
    },
    /// A component names a unit to pack rather than an FMU file.
    #[error("component '{component}' names unit \"{unit}\": pack the system first (seedsim pack, or seedsim run, which packs)")]
    NotPacked {
        /// The component.
        component: String,
        /// The unit crate.
        unit: String,
    },
    /// The experiment cannot be carried out as asked.
    #[error("{0}")]
    Plan(String),
    /// A call to a component failed.
    #[error("{source}")]
    Component {
        /// The component.
        component: String,
        /// The failed call.
        source: FmuError,
    },
}

impl MasterError {
    /// The record of this error in run.json.
    pub fn failure(&self) -> RunFailure {
        let message = self.to_string();
        match self {
            Self::Component { component, source } => {
                let (call, time) = match source {
                    FmuError::Call(c) => (Some(c.call.to_owned()), c.time),
                    FmuError::Sequence { call, .. }
                    | FmuError::Unsupported { call, .. }
                    | FmuError::Argument { call, .. } => (Some((*call).to_owned()), None),
                    _ => (None, None),
                };
                RunFailure { component: Some(component.clone()), call, time, message }
            }
            Self::Open { component, .. } | Self::NotPacked { component, .. } => {
                RunFailure { component: Some(component.clone()), call: None, time: None, message }
            }
            _ => RunFailure { component: None, call: None, time: None, message },
        }
    }
}

/// How [`run_system`] runs.
#[derive(Clone, Copy, Debug, Default)]
pub struct RunOptions {
    /// Print every message the FMUs log (debug level).
    pub verbose: bool,
    /// Ask the FMUs for their debug messages too (`loggingOn`).
    pub logging_on: bool,
    /// Draw a progress bar on stderr (simulated time, ETA) when stderr is a terminal.
    pub progress: bool,
}

/// The algorithm a system asks for: `[experiment] algorithm` with its `extrapolation` and
/// `[experiment.iterative]` settings, wrapped in [`Adaptive`] when `[experiment.adaptive]` is
/// given.
pub fn algorithm_for(system: &System) -> Box<dyn Algorithm> {
    let e = &system.experiment;
    let base: Box<dyn Algorithm> = match e.algorithm {
        AlgorithmKind::Jacobi => Box::new(Jacobi::new(e.extrapolation)),
        AlgorithmKind::GaussSeidel => Box::new(GaussSeidel::new(system.order()).with_extrapolation(e.extrapolation)),
        AlgorithmKind::Iterative => {
            let c = e.iterative.clone().unwrap_or_default();
            Box::new(Iterative {
                order: system.order(),
                sweep: c.sweep,
                extrapolation: e.extrapolation,
                tolerance: c.tolerance,
                absolute_tolerance: c.absolute_tolerance.unwrap_or(c.tolerance),
                max_iterations: c.max_iterations,
                averaged: c.averaged.clone(),
            })
        }
    };
    match &e.adaptive {
        None => base,
        Some(a) => {
            let span = (e.stop - e.start).max(e.step);
            let settings = AdaptiveSettings {
                tolerance: a.tolerance,
                absolute_tolerance: a.absolute_tolerance.unwrap_or(a.tolerance),
                min_step: a.min_step.unwrap_or(e.step / 1000.0),
                max_step: a.max_step.unwrap_or((1000.0 * e.step).min(span)).max(e.step),
                safety: a.safety,
                rollback: a.rollback,
            };
            Box::new(Adaptive::new(base, settings, e.extrapolation).estimating_from(a.estimate_from.clone()))
        }
    }
}

/// The coupling statistics a system's run starts with (settings, nothing counted yet).
fn coupling_stats(system: &System) -> CouplingStats {
    let e = &system.experiment;
    let control = match &e.adaptive {
        None => "fixed",
        Some(a) if a.rollback => "adaptive",
        Some(_) => "variable",
    };
    CouplingStats::new(e.extrapolation.as_str(), control)
}

/// Opens every component's FMU (components must name `fmu = …`).
pub fn open_fmus(system: &System) -> Result<Vec<Fmu>, MasterError> {
    system
        .components
        .iter()
        .map(|c| {
            let path = system.fmu_path(c).ok_or_else(|| MasterError::NotPacked {
                component: c.name.clone(),
                unit: c.unit.clone().unwrap_or_default(),
            })?;
            Fmu::open(&path).map_err(|source| MasterError::Open { component: c.name.clone(), source })
        })
        .collect()
}

/// The model descriptions of opened FMUs, keyed by component name.
pub fn model_descriptions(system: &System, fmus: &[Fmu]) -> BTreeMap<String, fmu_core::ModelDescription> {
    system.components.iter().zip(fmus).map(|(c, f)| (c.name.clone(), f.model_description().clone())).collect()
}

/// Runs a system whose components are FMU files: checks it against the FMUs, instantiates,
/// initializes, steps and terminates. `Err` only when nothing could be started (invalid system,
/// FMU that does not open); a failure after that is in the returned run (`complete = false`).
pub fn run_system(system: &System, options: &RunOptions) -> Result<Run, MasterError> {
    let e = &system.experiment;
    let bar = options.progress.then(|| crate::progress::RunProgress::on_terminal(&system.name, e.start, e.stop));
    run_system_with(system, options, bar.flatten().map(|p| Box::new(p) as Box<dyn StepObserver>))
}

/// [`run_system`] with `observer` told about every accepted step (instead of the progress bar
/// `options.progress` asks for).
pub fn run_system_with(
    system: &System,
    options: &RunOptions,
    observer: Option<Box<dyn StepObserver>>,
) -> Result<Run, MasterError> {
    let t0 = Instant::now();
    system.validate()?;
    let fmus = open_fmus(system)?;
    system.check_against(&model_descriptions(system, &fmus))?;
    let plan = Plan::of(system, &fmus)?;
    let mut algorithm = algorithm_for(system);
    require(
        algorithm.needs(),
        &algorithm.name(),
        system.components.iter().zip(&fmus).map(|(c, f)| (c.name.as_str(), f.model_description())),
    )?;
    let mut run = Run {
        host_version: crate::VERSION.to_owned(),
        system: system.name.clone(),
        system_file: system.path.clone(),
        algorithm: algorithm.name(),
        order: Vec::new(),
        start: plan.start,
        stop: plan.stop,
        step: plan.step,
        signals: system.recorded_signals().iter().map(ToString::to_string).collect(),
        times: Vec::new(),
        rows: Vec::new(),
        components: system
            .components
            .iter()
            .zip(&fmus)
            .map(|(c, f)| ComponentRecord {
                name: c.name.clone(),
                fmu: absolute(f.path()),
                guid: f.model_description().guid.clone(),
                model_identifier: f.model_identifier().to_owned(),
                model_name: f.model_description().model_name.clone(),
                parameters: c.parameters.clone(),
                do_steps: 0,
                do_step_wall_s: 0.0,
                do_step_time_s: 0.0,
                warnings: Vec::new(),
            })
            .collect(),
        steps: 0,
        wall_time_s: 0.0,
        complete: false,
        error: None,
        coupling: Some(coupling_stats(system)),
    };
    let slave_options = SlaveOptions { logging_on: options.logging_on, verbose: options.verbose, visible: false };
    let mut members = Vec::new();
    for (c, f) in system.components.iter().zip(&fmus) {
        match f.instantiate(&c.name, slave_options) {
            Ok(s) => members.push(Member::new(c.name.clone(), s, c.parameters.clone())),
            Err(source) => {
                run.error = Some(MasterError::Component { component: c.name.clone(), source }.failure());
                run.wall_time_s = t0.elapsed().as_secs_f64();
                return Ok(run);
            }
        }
    }
    let (wires, recorded) = wiring(system, &fmus);
    let mut world = World::new(members, &wires, &recorded);
    world.journal = isolate::Journal::from_env();
    world.observer = observer;
    let linear = system.experiment.extrapolation == Extrapolation::Linear
        || system.experiment.algorithm == AlgorithmKind::Iterative;
    if let Some(stats) = run.coupling.as_mut().filter(|_| linear) {
        stats.zero_order_hold_fallbacks = world
            .held_inputs()
            .into_iter()
            .map(|(c, inputs)| {
                format!(
                    "component '{c}' declares canInterpolateInputs=\"false\", so FMI 2.0 lets it take no input derivatives: its inputs {} are held constant over each step (zero-order hold)",
                    inputs.join(", ")
                )
            })
            .collect();
    }
    // The first six pairs of each [[coupling]] are its loads: averages over the step (DESIGN.md).
    let averaged_pairs = 6 * system.couplings.len();
    for (i, (force, velocity)) in system.power_bond_pairs().into_iter().enumerate() {
        let at = |v: &crate::system::VarRef| {
            let m = system.components.iter().position(|c| c.name == v.component).expect("checked component");
            (m, fmus[m].variable(&v.variable).expect("checked variable").value_reference)
        };
        let label = (force.to_string(), velocity.to_string());
        if let Err(why) = world.add_bond(at(&force), at(&velocity), label, i < averaged_pairs) {
            return Err(MasterError::Plan(format!("power bond {force}·{velocity}: {why}")));
        }
    }
    run.order = algorithm.order(&world).iter().map(|m| world.members[*m].name.clone()).collect();
    if let Some(j) = &mut world.journal {
        j.start(&run);
    }
    let result = execute(&mut world, algorithm.as_mut(), &plan, &mut run);
    for (rec, m) in run.components.iter_mut().zip(&world.members) {
        rec.do_steps = m.do_steps;
        rec.do_step_wall_s = m.do_step_wall.as_secs_f64();
        rec.do_step_time_s = m.do_step_time;
        rec.warnings = m.slave.warnings().to_vec();
    }
    match result {
        Ok(()) => run.complete = true,
        Err(e) => run.error = Some(e.failure()),
    }
    run.wall_time_s = t0.elapsed().as_secs_f64();
    Ok(run)
}

fn absolute(p: &std::path::Path) -> PathBuf {
    std::path::absolute(p).unwrap_or_else(|_| p.to_owned())
}

/// The connections and recorded signals of a system, by member index and value reference.
/// The system must have been checked against the FMUs.
pub fn wiring(system: &System, fmus: &[Fmu]) -> (Vec<Wire>, Vec<(usize, u32, String)>) {
    let index = |name: &str| system.components.iter().position(|c| c.name == name).expect("checked component");
    let vr = |m: usize, var: &str| fmus[m].variable(var).expect("checked variable").value_reference;
    let wires = system
        .links()
        .iter()
        .map(|l| {
            let (from, to) = (index(&l.from.component), index(&l.to.component));
            Wire { from, from_vr: vr(from, &l.from.variable), to, to_vr: vr(to, &l.to.variable) }
        })
        .collect();
    let recorded = system
        .recorded_signals()
        .iter()
        .map(|s| {
            let m = index(&s.component);
            (m, vr(m, &s.variable), s.to_string())
        })
        .collect();
    (wires, recorded)
}
