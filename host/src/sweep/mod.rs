//! Sweeps, behind `seedsim sweep`: a design of experiments over FMU parameters ([`crate::doe`]),
//! run as one independent process per design point, with the responses collected and the
//! response surface of each fitted. The stages, one file each:
//!
//! 1. plan ([`Sweep::prepare`], this file): parse the factors (`comp.param=low:high`), build the
//!    design, pack the units once into `DIR/fmus/`, check factors and responses against the
//!    model descriptions, and write one self-contained run spec per run,
//!    `DIR/runs/NNN/spec.json` ([`spec`]);
//! 2. execute ([`pool`]): every run not yet marked complete, in its own child process
//!    (`seedsim run-spec SPEC.json`), up to J at once, with a progress bar ([`progress`]);
//! 3. collect ([`analysis`]): the responses ([`response`]) of every complete run into
//!    `DIR/results.csv`, failed runs into `DIR/failed.csv`;
//! 4. analyse ([`analysis`]): the response surface and ANOVA of each response,
//!    `DIR/anova.txt` and `DIR/anova.json`.
//!
//! A sweep is resumable: started again with the same arguments it re-runs only the runs that
//! have no completion marker. A run is never marked complete before its results are fully
//! written, and a failed run is reported (which run, why) and left out of the fit.
//!
//! Since every run is a spec file and a process, a cluster scheduler can run them instead,
//! for example a Slurm job array:
//!
//! ```text
//! seedsim sweep SYSTEM --design ccd --factor … --out DIR --plan-only
//! sbatch --array=1-9 --wrap 'seedsim run-spec DIR/runs/$(printf %03d $SLURM_ARRAY_TASK_ID)/spec.json'
//! seedsim sweep SYSTEM --design ccd --factor … --response … --out DIR   # collects and analyses
//! ```

pub mod analysis;
pub mod pool;
pub mod progress;
pub mod response;
pub mod spec;

use std::collections::BTreeMap;
use std::fmt;
use std::path::{Path, PathBuf};
use std::str::FromStr;

use fmu_core::md::ModelDescription;
use fmu_core::variable::{Causality, Variability};
use serde::Serialize;

use crate::doe::{Alpha, Design, DoeError, Factor};
use crate::pack::{pack, PackError, PackOptions};
use crate::results::ResultsError;
use crate::runner::{RunnerError, FMUS_DIR};
use crate::system::{Override, System, SystemError};

pub use analysis::{Analysis, Collected, Excluded, ResponseAnalysis};
pub use pool::{RunOutcome, RunStatus};
pub use progress::Progress;
pub use response::{Reduction, Response, ResponseError};
pub use spec::{run_spec, RunSpec, COMPLETE_MARKER, SPEC_JSON};

/// The folder of the run folders under a sweep's output folder.
pub const RUNS_DIR: &str = "runs";
/// The collected factors and responses of the complete runs.
pub const RESULTS_CSV: &str = "results.csv";
/// The runs left out, with why.
pub const FAILED_CSV: &str = "failed.csv";
/// The analysis as text.
pub const ANOVA_TXT: &str = "anova.txt";
/// The analysis as JSON.
pub const ANOVA_JSON: &str = "anova.json";
/// The sweep's definition: system, design, factors, runs and responses.
pub const SWEEP_JSON: &str = "sweep.json";

/// An error of a sweep.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum SweepError {
    /// A `--factor` is malformed or does not name a settable parameter.
    #[error("--factor '{text}': {problem}")]
    Factor {
        /// The factor as written.
        text: String,
        /// What is wrong.
        problem: String,
    },
    /// A `--response` is malformed or names a signal the system does not have.
    #[error(transparent)]
    Response(#[from] ResponseError),
    /// The arguments do not make a sweep.
    #[error("{0}")]
    Arguments(String),
    /// The design cannot be built, or the analysis failed.
    #[error(transparent)]
    Design(#[from] DoeError),
    /// The system description is invalid.
    #[error(transparent)]
    System(#[from] SystemError),
    /// Packing the units failed.
    #[error(transparent)]
    Pack(#[from] PackError),
    /// A run could not be started.
    #[error(transparent)]
    Runner(#[from] RunnerError),
    /// Results could not be read.
    #[error(transparent)]
    Results(#[from] ResultsError),
    /// A component's model description could not be read.
    #[error("component '{component}': {source}")]
    Fmu {
        /// The component.
        component: String,
        /// Why.
        source: crate::fmu::FmuError,
    },
    /// A run spec is unreadable or malformed.
    #[error("{path}: {message}")]
    Spec {
        /// The spec file.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
    /// The output folder holds a different sweep.
    #[error(
        "{path} was written by a different sweep ({what}); give another --out, or remove the folder to start over"
    )]
    Mismatch {
        /// The spec file that differs.
        path: PathBuf,
        /// What differs.
        what: String,
    },
    /// A file could not be read or written.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
}

/// One `--factor comp.param=low:high`: a parameter and its natural values at coded −1 and +1.
#[derive(Clone, Debug, PartialEq)]
pub struct FactorSpec {
    /// Component name.
    pub component: String,
    /// Parameter name inside the component.
    pub parameter: String,
    /// Natural value at coded −1.
    pub low: f64,
    /// Natural value at coded +1.
    pub high: f64,
}

impl FactorSpec {
    /// The factor's name, `component.parameter` (its column in `results.csv`, its term name).
    pub fn name(&self) -> String {
        format!("{}.{}", self.component, self.parameter)
    }
}

impl fmt::Display for FactorSpec {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}={}:{}", self.name(), self.low, self.high)
    }
}

impl FromStr for FactorSpec {
    type Err = SweepError;

    fn from_str(s: &str) -> Result<Self, SweepError> {
        let bad = |problem: &str| SweepError::Factor { text: s.to_owned(), problem: problem.to_owned() };
        let form = "expected component.parameter=low:high, e.g. mbd.roller_spring.stiffness=12000:20000";
        let (name, range) = s.split_once('=').ok_or_else(|| bad(&format!("no '=' found; {form}")))?;
        let (component, parameter) =
            name.trim().split_once('.').ok_or_else(|| bad(&format!("no '.' in the name; {form}")))?;
        if component.is_empty() || parameter.is_empty() {
            return Err(bad(form));
        }
        let (lo, hi) =
            range.trim().split_once(':').ok_or_else(|| bad(&format!("no ':' between low and high; {form}")))?;
        let num = |t: &str, which: &str| {
            t.trim()
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| bad(&format!("the {which} level '{}' is not a finite number", t.trim())))
        };
        let (low, high) = (num(lo, "low")?, num(hi, "high")?);
        if low >= high {
            return Err(bad(&format!("the low level {low} is not below the high level {high}")));
        }
        Ok(Self { component: component.to_owned(), parameter: parameter.to_owned(), low, high })
    }
}

/// The stop time \[s\] of a run that travels `distance` \[m\] at `speed` \[m/s\] after `time` \[s\]
/// (ramp and settling): `time + distance / speed`. Used by `seedsim sweep --stop-travel` and the
/// diagnosis' `[stop]`.
pub fn travel_stop(time: f64, distance: f64, speed: f64) -> f64 {
    time + distance / speed
}

/// One `--stop-travel COMP.PARAM:DISTANCE:TIME`: each run stops at [`travel_stop`] of its value
/// of the speed parameter `COMP.PARAM` \[m/s\] (a factor or a `--set` of the sweep).
#[derive(Clone, Debug, PartialEq)]
pub struct StopTravel {
    /// The speed parameter, `component.parameter`.
    pub parameter: String,
    /// The distance each run travels \[m\] (> 0).
    pub distance: f64,
    /// The time besides the travel \[s\] (>= 0).
    pub time: f64,
}

impl fmt::Display for StopTravel {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}:{}", self.parameter, self.distance, self.time)
    }
}

impl FromStr for StopTravel {
    type Err = SweepError;

    fn from_str(s: &str) -> Result<Self, SweepError> {
        let bad = |problem: String| SweepError::Arguments(format!("--stop-travel '{s}': {problem}"));
        let form = "expected component.parameter:distance:time, e.g. mbd.travel.speed:1.35:0.27";
        let mut parts = s.rsplitn(3, ':');
        let (time, distance, parameter) = match (parts.next(), parts.next(), parts.next()) {
            (Some(t), Some(d), Some(p)) => (t.trim(), d.trim(), p.trim()),
            _ => return Err(bad(format!("not three ':'-separated parts; {form}"))),
        };
        if !matches!(parameter.split_once('.'), Some((c, p)) if !c.is_empty() && !p.is_empty()) {
            return Err(bad(format!("'{parameter}' is not component.parameter; {form}")));
        }
        let num = |t: &str| t.parse::<f64>().ok().filter(|v| v.is_finite());
        let distance = num(distance)
            .filter(|&d| d > 0.0)
            .ok_or_else(|| bad(format!("the distance '{distance}' is not a finite number > 0 [m]")))?;
        let time = num(time)
            .filter(|&t| t >= 0.0)
            .ok_or_else(|| bad(format!("the time '{time}' is not a finite number >= 0 [s]")))?;
        Ok(Self { parameter: parameter.to_owned(), distance, time })
    }
}

impl StopTravel {
    /// The stop \[s\] of run `run` with parameter values `parameters`, after the experiment's
    /// `start` \[s\]; an error naming the run and the numbers when its speed is not a finite
    /// number > 0 or the stop is not after the start.
    fn stop_of(&self, run: usize, parameters: &BTreeMap<String, f64>, start: f64) -> Result<f64, SweepError> {
        let speed = parameters[&self.parameter];
        if !(speed.is_finite() && speed > 0.0) {
            return Err(SweepError::Arguments(format!(
                "--stop-travel {self}: run {run} has {} = {speed}, not a finite speed > 0 [m/s]",
                self.parameter
            )));
        }
        let stop = travel_stop(self.time, self.distance, speed);
        if !(stop > start) {
            return Err(SweepError::Arguments(format!(
                "--stop-travel {self}: run {run} would stop at {stop} s ({} s + {} m / {speed} m/s), not after the experiment's start {start} s",
                self.time, self.distance
            )));
        }
        Ok(stop)
    }
}

/// The designs `--design` names.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum DesignChoice {
    /// Central composite (`ccd`).
    Ccd,
    /// Box–Behnken (`bbd`).
    Bbd,
    /// Full factorial (`full`).
    Full,
    /// One factor at a time (`single`).
    Single,
    /// Latin hypercube (`lhs`).
    Lhs,
}

impl FromStr for DesignChoice {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "ccd" => Ok(Self::Ccd),
            "bbd" => Ok(Self::Bbd),
            "full" => Ok(Self::Full),
            "single" => Ok(Self::Single),
            "lhs" => Ok(Self::Lhs),
            _ => Err(format!("unknown design '{s}' (expected ccd, bbd, full, single or lhs)")),
        }
    }
}

/// `--alpha rotatable|face|VALUE`: the axial distance of a central composite design.
pub fn parse_alpha(s: &str) -> Result<Alpha, String> {
    match s {
        "rotatable" => Ok(Alpha::Rotatable),
        "face" | "face-centred" | "face-centered" => Ok(Alpha::FaceCentred),
        _ => match s.parse::<f64>() {
            Ok(a) if a.is_finite() && a > 0.0 => Ok(Alpha::Value(a)),
            _ => Err(format!("'{s}' is not rotatable, face or a positive number")),
        },
    }
}

/// Everything `seedsim sweep` is given.
#[derive(Clone, Debug)]
pub struct SweepConfig {
    /// The system file (or example folder).
    pub system: PathBuf,
    /// The design.
    pub design: DesignChoice,
    /// The factors, in order.
    pub factors: Vec<FactorSpec>,
    /// Levels per factor (`full`, default 2) or of the varied factor (`single`, default 5).
    pub levels: Option<usize>,
    /// Centre points appended (`ccd`, `bbd`: default 1, since a deterministic simulation gives
    /// the same value at every replicate; `full`: default 0).
    pub centre_points: Option<usize>,
    /// Number of runs of a Latin hypercube (default 10 per factor).
    pub runs: Option<usize>,
    /// Axial distance of a central composite design (default rotatable).
    pub alpha: Option<Alpha>,
    /// The seed S: of the Latin hypercube, and run `n` gets seed `S + n − 1`.
    pub seed: u64,
    /// A parameter that receives each run's seed, `component.parameter`.
    pub seed_parameter: Option<String>,
    /// Overrides applied to every run.
    pub set: Vec<Override>,
    /// The responses.
    pub responses: Vec<Response>,
    /// Each run's stop by its travel (else the system file's stop).
    pub stop_travel: Option<StopTravel>,
    /// The output folder.
    pub out: PathBuf,
    /// How the units are packed.
    pub pack: PackOptions,
}

/// A prepared sweep: its design and one written run spec per run.
#[derive(Clone, Debug)]
pub struct Sweep {
    system: System,
    design: Design,
    design_name: String,
    factors: Vec<FactorSpec>,
    responses: Vec<Response>,
    stop_travel: Option<StopTravel>,
    specs: Vec<RunSpec>,
    out: PathBuf,
}

/// What `sweep.json` holds.
#[derive(Serialize)]
struct SweepRecord<'a> {
    host_version: &'a str,
    system: &'a Path,
    design: &'a str,
    factors: Vec<FactorRecord>,
    centre_points: usize,
    coded_runs: &'a [Vec<f64>],
    responses: Vec<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    stop_travel: Option<String>,
    runs: usize,
}

#[derive(Serialize)]
struct FactorRecord {
    name: String,
    low: f64,
    high: f64,
}

fn io(path: &Path) -> impl FnOnce(std::io::Error) -> SweepError + '_ {
    move |source| SweepError::Io { path: path.to_owned(), source }
}

fn run_width(n: usize) -> usize {
    n.to_string().len().max(3)
}

/// Builds the design a configuration asks for.
pub fn build_design(config: &SweepConfig) -> Result<(Design, String), SweepError> {
    let factors = config.factors.iter().map(|f| Factor::new(f.name(), f.low, f.high)).collect::<Result<Vec<_>, _>>()?;
    if factors.is_empty() {
        return Err(SweepError::Arguments("a sweep needs at least one --factor".into()));
    }
    let k = factors.len();
    let only = |what: &str, given: bool, designs: &str| {
        if given {
            Err(SweepError::Arguments(format!("--{what} applies only to --design {designs}")))
        } else {
            Ok(())
        }
    };
    use DesignChoice::*;
    only("levels", config.levels.is_some() && !matches!(config.design, Full | Single), "full or single")?;
    only("runs", config.runs.is_some() && config.design != Lhs, "lhs")?;
    only("alpha", config.alpha.is_some() && config.design != Ccd, "ccd")?;
    only("centre-points", config.centre_points.is_some() && matches!(config.design, Single | Lhs), "ccd, bbd or full")?;
    let design = match config.design {
        Ccd => Design::central_composite(
            factors,
            config.alpha.unwrap_or(Alpha::Rotatable),
            config.centre_points.unwrap_or(1),
        )?,
        Bbd => Design::box_behnken(factors, config.centre_points.unwrap_or(1))?,
        Full => Design::full_factorial(factors, &vec![config.levels.unwrap_or(2); k])?
            .with_centre_points(config.centre_points.unwrap_or(0)),
        Single => {
            let levels = config.levels.unwrap_or(5);
            let mut coded = Vec::new();
            for i in 0..k {
                coded.extend_from_slice(Design::single_factor(factors.clone(), i, levels)?.coded_runs());
            }
            Design::from_coded(factors, coded)?
        }
        Lhs => Design::latin_hypercube(factors, config.runs.unwrap_or(10 * k), config.seed)?,
    };
    let name = match config.design {
        Ccd => "central composite",
        Bbd => "Box–Behnken",
        Full => "full factorial",
        Single => "one factor at a time",
        Lhs => "Latin hypercube",
    };
    Ok((design, name.to_owned()))
}

/// Checks that `name` is a Real parameter (or input) that can be set before initialization.
fn settable(md: &ModelDescription, component: &str, name: &str) -> Result<(), String> {
    let var = md.variable(name).ok_or_else(|| {
        let close = crate::suggest::close_names(name, md.model_variables.variables.iter().map(|v| v.name.as_str()), 5);
        let hint = if close.is_empty() { String::new() } else { format!("; close names: {}", close.join(", ")) };
        format!("{component} has no variable '{name}'{hint}")
    })?;
    if var.real.is_none() {
        return Err(format!("{component}.{name} is of type {}; only Real parameters can be set", var.type_name()));
    }
    if var.variability() == Variability::Constant {
        return Err(format!("{component}.{name} is a constant"));
    }
    if !matches!(var.causality(), Causality::Parameter | Causality::Input) {
        return Err(format!("{component}.{name} is not a parameter (its causality is {})", var.causality().as_str()));
    }
    Ok(())
}

impl Sweep {
    /// Plans a sweep: builds the design, packs the units into `OUT/fmus/` (when the system
    /// names any), checks factors and responses against the model descriptions, and writes
    /// `OUT/sweep.json` and every `OUT/runs/NNN/spec.json`. Existing specs must be the same
    /// as the new ones (a resumed sweep), else [`SweepError::Mismatch`]: other parameter
    /// values, or a system file or FMU that changed since (its fingerprint; the FMUs in
    /// `OUT/fmus/` are packed again before the comparison).
    pub fn prepare(config: &SweepConfig) -> Result<Self, SweepError> {
        let (design, design_name) = build_design(config)?;
        let mut names: Vec<String> = config.factors.iter().map(FactorSpec::name).collect();
        names.push("run".into());
        for (i, r) in config.responses.iter().enumerate() {
            if names.contains(&r.name) || config.responses[..i].iter().any(|q| q.name == r.name) {
                return Err(ResponseError {
                    text: r.text.clone(),
                    problem: format!(
                        "the name '{}' is already used by a factor, another response or the run column",
                        r.name
                    ),
                }
                .into());
            }
        }
        let original = System::load(&config.system)?;
        std::fs::create_dir_all(&config.out).map_err(io(&config.out))?;
        let out = std::path::absolute(&config.out).map_err(io(&config.out))?;
        let (runnable, mds) = if original.components.iter().any(|c| c.unit.is_some()) {
            let packed = pack(&original, &out.join(FMUS_DIR), &config.pack)?;
            (packed.system, packed.model_descriptions)
        } else {
            let mut mds = BTreeMap::new();
            for c in &original.components {
                let path = original.fmu_path(c).expect("a component without a unit names an FMU");
                let md = crate::fmu::Fmu::read_model_description(&path)
                    .map_err(|source| SweepError::Fmu { component: c.name.clone(), source })?;
                mds.insert(c.name.clone(), md);
            }
            (original.clone(), mds)
        };
        let system_file = std::path::absolute(&runnable.path).map_err(io(&runnable.path))?;

        let md_of = |component: &str| mds.get(component);
        for (f, spec) in config.factors.iter().zip(config.factors.iter().map(ToString::to_string)) {
            let md = md_of(&f.component).ok_or_else(|| SweepError::Factor {
                text: spec.clone(),
                problem: format!(
                    "no component named '{}' (components: {})",
                    f.component,
                    original.components.iter().map(|c| c.name.as_str()).collect::<Vec<_>>().join(", ")
                ),
            })?;
            settable(md, &f.component, &f.parameter)
                .map_err(|problem| SweepError::Factor { text: spec.clone(), problem })?;
        }
        let seed_target = match &config.seed_parameter {
            Some(p) => {
                let o: Override = format!("{p}=0")
                    .parse()
                    .map_err(|_| SweepError::Arguments(format!("--seed-param '{p}': expected component.parameter")))?;
                let md = md_of(&o.component).ok_or_else(|| {
                    SweepError::Arguments(format!("--seed-param '{p}': no component named '{}'", o.component))
                })?;
                settable(md, &o.component, &o.parameter)
                    .map_err(|e| SweepError::Arguments(format!("--seed-param '{p}': {e}")))?;
                Some(p.clone())
            }
            None => None,
        };
        if let Some(st) = &config.stop_travel {
            let swept = config.factors.iter().any(|f| f.name() == st.parameter)
                || config.set.iter().any(|o| format!("{}.{}", o.component, o.parameter) == st.parameter);
            if !swept {
                return Err(SweepError::Arguments(format!(
                    "--stop-travel {st}: {} is neither a --factor nor a --set of this sweep (factors: {})",
                    st.parameter,
                    config.factors.iter().map(FactorSpec::name).collect::<Vec<_>>().join(", ")
                )));
            }
        }
        let mut signals: Vec<String> = Vec::new();
        for r in &config.responses {
            if config.stop_travel.is_none() {
                r.check_window(runnable.experiment.start, runnable.experiment.stop)?;
            }
            let v = crate::system::VarRef::parse(&r.signal).expect("a parsed response names component.variable");
            let md = md_of(&v.component).ok_or_else(|| ResponseError {
                text: r.text.clone(),
                problem: format!("no component named '{}'", v.component),
            })?;
            match md.variable(&v.variable) {
                None => {
                    let close = crate::suggest::close_names(
                        &v.variable,
                        md.model_variables.variables.iter().map(|x| x.name.as_str()),
                        5,
                    );
                    let hint =
                        if close.is_empty() { String::new() } else { format!("; close names: {}", close.join(", ")) };
                    return Err(ResponseError {
                        text: r.text.clone(),
                        problem: format!("{} has no variable '{}'{hint}", v.component, v.variable),
                    }
                    .into());
                }
                Some(var) if var.real.is_none() => {
                    return Err(ResponseError {
                        text: r.text.clone(),
                        problem: format!("{} is of type {}; only Real signals are recorded", r.signal, var.type_name()),
                    }
                    .into())
                }
                Some(_) => {}
            }
            let recorded = runnable.recorded_signals().iter().any(|s| s.to_string() == r.signal);
            if !recorded && !signals.contains(&r.signal) {
                signals.push(r.signal.clone());
            }
        }

        let inputs = spec::inputs_fingerprint(&runnable)?;
        let n = design.len();
        let width = run_width(n);
        let mut specs = Vec::with_capacity(n);
        for (i, point) in design.runs().iter().enumerate() {
            let run = i + 1;
            let mut parameters: BTreeMap<String, f64> =
                config.set.iter().map(|o| (format!("{}.{}", o.component, o.parameter), o.value)).collect();
            for (f, &x) in config.factors.iter().zip(point) {
                parameters.insert(f.name(), x);
            }
            let seed = config.seed.wrapping_add(i as u64);
            if let Some(p) = &seed_target {
                parameters.insert(p.clone(), seed as f64);
            }
            let start = runnable.experiment.start;
            let stop = match &config.stop_travel {
                Some(st) => {
                    let stop = st.stop_of(run, &parameters, start)?;
                    for r in &config.responses {
                        r.check_window(start, stop).map_err(|e| ResponseError {
                            text: e.text,
                            problem: format!("run {run} (its stop {stop} s by --stop-travel): {}", e.problem),
                        })?;
                    }
                    Some(stop)
                }
                None => None,
            };
            specs.push(RunSpec {
                format: spec::SPEC_FORMAT.into(),
                run,
                system: system_file.clone(),
                parameters,
                signals: signals.clone(),
                seed,
                inputs: inputs.clone(),
                out: out.join(RUNS_DIR).join(format!("{run:0width$}")),
                stop,
            });
        }
        // The parameters and signals against the model descriptions, as a run would check them,
        // so a typo fails here rather than in every run. Values an FMU refuses (outside a
        // declared range, say) are left to the runs: those runs fail and are reported, the
        // others go on.
        if let Some(first) = specs.first() {
            let mut sys = runnable.clone();
            sys.apply_overrides(&first.overrides()?)?;
            sys.experiment.stop = first.stop.unwrap_or(sys.experiment.stop);
            sys.output.signals.extend(signals.iter().cloned());
            sys.validate()?;
            sys.check_against(&mds)?;
        }

        for s in &specs {
            std::fs::create_dir_all(&s.out).map_err(io(&s.out))?;
            let path = s.out.join(SPEC_JSON);
            match std::fs::read_to_string(&path) {
                Ok(text) => {
                    let old: Option<RunSpec> = serde_json::from_str(&text).ok();
                    if old.as_ref() != Some(s) {
                        let what = match old {
                            None => "an unreadable spec".to_owned(),
                            Some(o) if o.inputs != s.inputs => "the system file or an FMU has changed since".to_owned(),
                            Some(o) if o.parameters != s.parameters => "other parameter values".to_owned(),
                            Some(o) if o.system != s.system => format!("system {}", o.system.display()),
                            Some(o) if o.signals != s.signals => "other recorded signals (other responses)".to_owned(),
                            Some(o) if o.stop != s.stop => {
                                let show = |t: Option<f64>| {
                                    t.map_or_else(
                                        || "the system file's".to_owned(),
                                        |t| format!("{t} s by --stop-travel"),
                                    )
                                };
                                format!("other stop ({} then, {} now)", show(o.stop), show(s.stop))
                            }
                            Some(_) => "another seed or run number".to_owned(),
                        };
                        return Err(SweepError::Mismatch { path, what });
                    }
                }
                Err(e) if e.kind() == std::io::ErrorKind::NotFound => spec::write_atomically(&path, &s.to_json())?,
                Err(e) => return Err(SweepError::Io { path, source: e }),
            }
        }
        // Run folders beyond this design (a larger sweep before) would be mistaken for its runs.
        let runs_dir = out.join(RUNS_DIR);
        let extra = std::fs::read_dir(&runs_dir)
            .map_err(io(&runs_dir))?
            .filter_map(Result::ok)
            .filter(|e| e.path().is_dir() && !specs.iter().any(|s| s.out == e.path()))
            .map(|e| e.path())
            .next();
        if let Some(p) = extra {
            return Err(SweepError::Mismatch {
                path: p,
                what: format!("a run folder that this design of {n} runs does not have"),
            });
        }

        let sweep = Self {
            system: runnable,
            design,
            design_name,
            factors: config.factors.clone(),
            responses: config.responses.clone(),
            stop_travel: config.stop_travel.clone(),
            specs,
            out,
        };
        sweep.write_record()?;
        Ok(sweep)
    }

    fn write_record(&self) -> Result<(), SweepError> {
        let record = SweepRecord {
            host_version: crate::VERSION,
            system: &self.system.path,
            design: &self.design_name,
            factors: self.factors.iter().map(|f| FactorRecord { name: f.name(), low: f.low, high: f.high }).collect(),
            centre_points: self.design.centre_points(),
            coded_runs: self.design.coded_runs(),
            responses: self.responses.iter().map(ToString::to_string).collect(),
            stop_travel: self.stop_travel.as_ref().map(ToString::to_string),
            runs: self.specs.len(),
        };
        let mut text = serde_json::to_string_pretty(&record).expect("the sweep record serializes to JSON");
        text.push('\n');
        spec::write_atomically(&self.out.join(SWEEP_JSON), &text)
    }

    /// The output folder (absolute).
    pub fn out(&self) -> &Path {
        &self.out
    }

    /// The system the runs use (the packed one when units were packed).
    pub fn system(&self) -> &System {
        &self.system
    }

    /// The design.
    pub fn design(&self) -> &Design {
        &self.design
    }

    /// The design's name, e.g. "central composite".
    pub fn design_name(&self) -> &str {
        &self.design_name
    }

    /// The factors.
    pub fn factors(&self) -> &[FactorSpec] {
        &self.factors
    }

    /// The responses.
    pub fn responses(&self) -> &[Response] {
        &self.responses
    }

    /// The run specs, run 1 first.
    pub fn specs(&self) -> &[RunSpec] {
        &self.specs
    }

    /// The digits of a run number in its folder name (`runs/007`): at least 3.
    pub fn run_width(&self) -> usize {
        run_width(self.specs.len())
    }

    /// Number of runs.
    pub fn len(&self) -> usize {
        self.specs.len()
    }

    /// Whether the design has no runs (never, for a prepared sweep).
    pub fn is_empty(&self) -> bool {
        self.specs.is_empty()
    }

    /// The runs (numbers from 1) that have no completion marker.
    pub fn pending(&self) -> Vec<usize> {
        self.specs.iter().filter(|s| !spec::is_complete(&s.out)).map(|s| s.run).collect()
    }

    /// Runs the given runs, each in its own process `exe run-spec SPEC --quiet`, `jobs` at once.
    pub fn execute(&self, runs: &[usize], exe: &Path, jobs: usize, progress: &Progress) -> Vec<RunOutcome> {
        pool::execute(self, runs, exe, jobs, progress)
    }

    /// Collects the responses of the complete runs into `results.csv` (and the others into
    /// `failed.csv`).
    pub fn collect(&self) -> Result<Collected, SweepError> {
        analysis::collect(self)
    }

    /// Fits the response surface of every response; writes `anova.txt` and `anova.json`.
    pub fn analyze(&self, collected: &Collected) -> Result<Analysis, SweepError> {
        analysis::analyze(self, collected)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn factors_parse_and_name_their_problems() {
        let f: FactorSpec = "mbd.roller_spring.stiffness=12000:2e4".parse().unwrap();
        assert_eq!(
            (f.component.as_str(), f.parameter.as_str(), f.low, f.high),
            ("mbd", "roller_spring.stiffness", 12000.0, 20000.0)
        );
        assert_eq!(f.name(), "mbd.roller_spring.stiffness");
        let f: FactorSpec = "g.p=-1e-3:-1e-4".parse().unwrap();
        assert_eq!((f.low, f.high), (-1e-3, -1e-4));
        for (text, expect) in [
            ("g.k", "no '=' found"),
            ("gk=1:2", "no '.'"),
            ("g.k=1", "no ':'"),
            ("g.k=a:2", "low level 'a'"),
            ("g.k=2:1", "not below the high level"),
        ] {
            let e = text.parse::<FactorSpec>().unwrap_err().to_string();
            assert!(e.contains(&format!("--factor '{text}'")) && e.contains(expect), "{text}: {e}");
        }
    }

    #[test]
    fn stop_travel_parses_and_names_its_problems() {
        let st: StopTravel = "mbd.travel.speed:1.35:0.27".parse().unwrap();
        assert_eq!(st, StopTravel { parameter: "mbd.travel.speed".into(), distance: 1.35, time: 0.27 });
        assert_eq!(st.to_string(), "mbd.travel.speed:1.35:0.27");
        // 0.27 s + 1.35 m at 1.25 m/s (1.08 s) = 1.35 s.
        assert!((travel_stop(0.27, 1.35, 1.25) - 1.35).abs() < 1e-12);
        for (text, expect) in [
            ("mbd.travel.speed:1.35", "not three"),
            ("speed:1.35:0.27", "'speed' is not component.parameter"),
            ("mbd.v:0:0.27", "the distance '0' is not a finite number > 0"),
            ("mbd.v:x:0.27", "the distance 'x'"),
            ("mbd.v:1:-0.1", "the time '-0.1' is not a finite number >= 0"),
            ("mbd.v:1:inf", "the time 'inf'"),
        ] {
            let e = text.parse::<StopTravel>().unwrap_err().to_string();
            assert!(e.contains(&format!("--stop-travel '{text}'")) && e.contains(expect), "{text}: {e}");
        }
        let p = |v: f64| BTreeMap::from([("mbd.v".to_owned(), v)]);
        let st: StopTravel = "mbd.v:1:0.5".parse().unwrap();
        assert_eq!(st.stop_of(3, &p(2.0), 0.0).unwrap(), 1.0);
        for (v, start, expect) in [
            (0.0, 0.0, "run 3 has mbd.v = 0, not a finite speed > 0"),
            (-1.0, 0.0, "run 3 has mbd.v = -1"),
            (f64::NAN, 0.0, "run 3 has mbd.v = NaN"),
            (2.0, 1.0, "run 3 would stop at 1 s (0.5 s + 1 m / 2 m/s), not after the experiment's start 1 s"),
        ] {
            let e = st.stop_of(3, &p(v), start).unwrap_err().to_string();
            assert!(e.contains("--stop-travel mbd.v:1:0.5") && e.contains(expect), "{v}: {e}");
        }
    }

    #[test]
    fn designs_and_their_options() {
        let config = |design, factors: &[&str]| SweepConfig {
            system: "s.toml".into(),
            design,
            factors: factors.iter().map(|f| f.parse().unwrap()).collect(),
            levels: None,
            centre_points: None,
            runs: None,
            alpha: None,
            seed: 1,
            seed_parameter: None,
            set: vec![],
            responses: vec![],
            stop_travel: None,
            out: "o".into(),
            pack: PackOptions::default(),
        };
        let two = ["a.x=0:1", "a.y=10:20"];
        assert_eq!(build_design(&config(DesignChoice::Ccd, &two)).unwrap().0.len(), 4 + 4 + 1);
        assert_eq!(build_design(&config(DesignChoice::Full, &two)).unwrap().0.len(), 4);
        let mut c = config(DesignChoice::Full, &two);
        c.levels = Some(3);
        let (d, _) = build_design(&c).unwrap();
        assert_eq!(d.len(), 9);
        assert_eq!(d.runs()[8], vec![1.0, 20.0]);
        assert_eq!(build_design(&config(DesignChoice::Single, &two)).unwrap().0.len(), 10);
        assert_eq!(build_design(&config(DesignChoice::Lhs, &two)).unwrap().0.len(), 20);
        assert_eq!(build_design(&config(DesignChoice::Bbd, &["a.x=0:1", "a.y=0:1", "a.z=0:1"])).unwrap().0.len(), 13);
        let mut c = config(DesignChoice::Ccd, &two);
        c.levels = Some(3);
        assert!(build_design(&c).unwrap_err().to_string().contains("--levels applies only to --design full or single"));
        assert!(build_design(&config(DesignChoice::Bbd, &two)).unwrap_err().to_string().contains("Box–Behnken"));
        assert!(build_design(&config(DesignChoice::Ccd, &[]))
            .unwrap_err()
            .to_string()
            .contains("at least one --factor"));
        assert_eq!(parse_alpha("face").unwrap(), Alpha::FaceCentred);
        assert!(parse_alpha("-1").is_err());
    }
}
