//! The simulator abstraction of the diagnosis: conditions and effect strengths in, responses
//! out ([`Simulator`]), and its FMU-system implementation ([`FmuSimulator`]): each point is a
//! sweep run spec (`crate::sweep::RunSpec`) of the machine's system with the catalog's
//! parameter values, run with `crate::sweep::run_spec` on J threads, its responses reduced
//! from the recorded signals as a sweep reduces them and kept in a cache folder named by the
//! hash of the spec, so the same point is never run twice (across diagnoses and benchmark
//! campaigns that share the cache).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

use super::catalog::{Catalog, Point};
use super::error::{io, DiagnoseError};
use crate::master::RunOptions;
use crate::pack::{pack, PackOptions};
use crate::results::{read_csv, SIGNALS_CSV};
use crate::sweep::spec::inputs_fingerprint;
use crate::sweep::{run_spec, Response, RunSpec, SPEC_JSON};
use crate::system::System;

/// A simulator of the machine: the responses (catalog order) at each point.
pub trait Simulator: Sync {
    /// The catalog whose conditions, effects and responses the points use.
    fn catalog(&self) -> &Catalog;
    /// The responses at each point, in point order; one value per catalog response.
    fn evaluate(&self, points: &[Point]) -> Result<Vec<Vec<f64>>, DiagnoseError>;
}

/// The file of a cached run's responses.
pub const RESPONSES_JSON: &str = "responses.json";

/// The machine's FMU system as a [`Simulator`].
pub struct FmuSimulator {
    catalog: Catalog,
    system_file: PathBuf,
    inputs: String,
    base: BTreeMap<String, f64>,
    responses: Vec<Response>,
    signals: Vec<String>,
    cache: PathBuf,
    jobs: usize,
    runs: AtomicUsize,
    progress: bool,
}

impl FmuSimulator {
    /// Packs the catalog's system into `cache/fmus` (when it names units), checks every
    /// parameter and signal the catalog uses against the model descriptions, and runs points
    /// `jobs` at a time into `cache/runs/<hash>`.
    pub fn new(catalog: Catalog, cache: &Path, jobs: usize, pack_options: &PackOptions) -> Result<Self, DiagnoseError> {
        let original = System::load(&catalog.system).map_err(crate::sweep::SweepError::from)?;
        std::fs::create_dir_all(cache).map_err(io(cache))?;
        let cache = std::path::absolute(cache).map_err(io(cache))?;
        let (runnable, mds) = if original.components.iter().any(|c| c.unit.is_some()) {
            let packed = pack(&original, &cache.join("fmus"), pack_options).map_err(crate::sweep::SweepError::from)?;
            (packed.system, packed.model_descriptions)
        } else {
            let mut mds = BTreeMap::new();
            for c in &original.components {
                let p = original.fmu_path(c).expect("a component without a unit names an FMU");
                let md = crate::fmu::Fmu::read_model_description(&p)
                    .map_err(|source| crate::sweep::SweepError::Fmu { component: c.name.clone(), source })?;
                mds.insert(c.name.clone(), md);
            }
            (original.clone(), mds)
        };
        let bad = |message: String| DiagnoseError::Catalog { path: catalog.path.clone(), message };
        let mut base = BTreeMap::new();
        for p in catalog.parameters() {
            let (comp, var) = p.split_once('.').expect("checked by the catalog");
            let md = mds.get(comp).ok_or_else(|| {
                bad(format!(
                    "parameter '{p}': no component '{comp}' in {} (components: {})",
                    original.path.display(),
                    mds.keys().cloned().collect::<Vec<_>>().join(", ")
                ))
            })?;
            let v = md.variable(var).ok_or_else(|| {
                let close =
                    crate::suggest::close_names(var, md.model_variables.variables.iter().map(|x| x.name.as_str()), 5);
                bad(format!("parameter '{p}': {comp} has no variable '{var}' (close names: {})", close.join(", ")))
            })?;
            let start = v
                .real
                .as_ref()
                .and_then(|r| r.start)
                .ok_or_else(|| bad(format!("parameter '{p}' is not a Real with a start value")))?;
            let value = original.component(comp).and_then(|c| c.parameters.get(var).copied()).unwrap_or(start);
            base.insert(p, value);
        }
        let responses = catalog.sweep_responses();
        let mut signals = Vec::new();
        // The shortest run: the system's stop, or by travel the stop at the highest speed.
        let shortest = catalog
            .stop
            .as_ref()
            .and_then(|st| {
                let mut p = catalog.point(catalog.conditions.iter().map(|c| c.range[0]).collect());
                let k = catalog.conditions.iter().position(|c| c.name == st.condition)?;
                p.conditions[k] = catalog.conditions[k].range[1];
                catalog.stop_time(&p)
            })
            .unwrap_or(runnable.experiment.stop);
        if shortest <= runnable.experiment.start {
            return Err(bad(format!(
                "[stop]: the run at the highest speed would stop at {shortest} s, not after the start {} s",
                runnable.experiment.start
            )));
        }
        for r in &responses {
            r.check_window(runnable.experiment.start, shortest).map_err(|e| bad(e.to_string()))?;
            let recorded = runnable.recorded_signals().iter().any(|s| s.to_string() == r.signal);
            if !recorded && !signals.contains(&r.signal) {
                signals.push(r.signal.clone());
            }
        }
        let mut check = runnable.clone();
        check.output.signals.extend(signals.iter().cloned());
        check.check_against(&mds).map_err(crate::sweep::SweepError::from)?;
        let system_file = std::path::absolute(&runnable.path).map_err(io(&runnable.path))?;
        let inputs = inputs_fingerprint(&runnable)?;
        Ok(Self {
            catalog,
            system_file,
            inputs,
            base,
            responses,
            signals,
            cache,
            jobs: jobs.max(1),
            runs: AtomicUsize::new(0),
            progress: false,
        })
    }

    /// Draw a progress bar on stderr over each batch of simulations (runs done of the runs to
    /// do, elapsed time, ETA).
    #[must_use]
    pub fn with_progress(mut self, on: bool) -> Self {
        self.progress = on;
        self
    }

    /// How many simulations this simulator has run (cache hits not counted).
    pub fn runs(&self) -> usize {
        self.runs.load(Ordering::SeqCst)
    }

    /// The parameter values before the catalog's terms.
    pub fn base_values(&self) -> &BTreeMap<String, f64> {
        &self.base
    }

    fn spec(&self, point: &Point) -> Result<RunSpec, DiagnoseError> {
        let parameters = self
            .catalog
            .values(point, &self.base)
            .map_err(|m| DiagnoseError::Simulation { what: format!("{point:?}"), message: m })?;
        let mut h = Fnv::new();
        h.feed(self.inputs.as_bytes());
        h.feed(self.system_file.as_os_str().as_encoded_bytes());
        for (k, v) in &parameters {
            h.feed(k.as_bytes());
            h.feed(&v.to_bits().to_le_bytes());
        }
        for s in &self.signals {
            h.feed(s.as_bytes());
        }
        let stop = self.catalog.stop_time(point);
        if let Some(t) = stop {
            h.feed(b"stop");
            h.feed(&t.to_bits().to_le_bytes());
        }
        Ok(RunSpec {
            format: crate::sweep::spec::SPEC_FORMAT.into(),
            run: 1,
            system: self.system_file.clone(),
            parameters,
            signals: self.signals.clone(),
            seed: 0,
            inputs: self.inputs.clone(),
            out: self.cache.join("runs").join(format!("{:016x}", h.0)),
            stop,
        })
    }

    fn cached(&self, spec: &RunSpec) -> Option<Vec<f64>> {
        let text = std::fs::read_to_string(spec.out.join(RESPONSES_JSON)).ok()?;
        let map: BTreeMap<String, f64> = serde_json::from_str(&text).ok()?;
        self.responses.iter().map(|r| map.get(&r.name).copied()).collect()
    }

    fn run(&self, spec: &RunSpec) -> Result<Vec<f64>, DiagnoseError> {
        std::fs::create_dir_all(&spec.out).map_err(io(&spec.out))?;
        let path = spec.out.join(SPEC_JSON);
        std::fs::write(&path, spec.to_json()).map_err(io(&path))?;
        let what = || spec.out.display().to_string();
        let run = run_spec(&path, &RunOptions::default())?;
        self.runs.fetch_add(1, Ordering::SeqCst);
        if !run.complete {
            let message = run.error.map(|e| e.message).unwrap_or_else(|| "incomplete".into());
            return Err(DiagnoseError::Simulation { what: what(), message });
        }
        let (header, rows) = read_csv(&spec.out.join(SIGNALS_CSV)).map_err(crate::sweep::SweepError::from)?;
        let mut map = BTreeMap::new();
        let mut values = Vec::new();
        for r in &self.responses {
            let v = r
                .evaluate(&header, &rows)
                .map_err(|e| DiagnoseError::Simulation { what: what(), message: e.to_string() })?;
            map.insert(r.name.clone(), v);
            values.push(v);
        }
        let p = spec.out.join(RESPONSES_JSON);
        let tmp = spec.out.join("responses.json.tmp");
        std::fs::write(&tmp, serde_json::to_string_pretty(&map).expect("numbers serialize")).map_err(io(&tmp))?;
        std::fs::rename(&tmp, &p).map_err(io(&p))?;
        let _ = std::fs::remove_file(spec.out.join(SIGNALS_CSV));
        Ok(values)
    }
}

impl Simulator for FmuSimulator {
    fn catalog(&self) -> &Catalog {
        &self.catalog
    }

    fn evaluate(&self, points: &[Point]) -> Result<Vec<Vec<f64>>, DiagnoseError> {
        let specs = points.iter().map(|p| self.spec(p)).collect::<Result<Vec<_>, _>>()?;
        let results: Vec<Mutex<Option<Result<Vec<f64>, DiagnoseError>>>> =
            specs.iter().map(|_| Mutex::new(None)).collect();
        let mut pending = Vec::new();
        for (i, s) in specs.iter().enumerate() {
            match self.cached(s) {
                Some(v) => *results[i].lock().expect("not poisoned") = Some(Ok(v)),
                None if !specs[..i].iter().any(|o| o.out == s.out) => pending.push(i),
                None => {}
            }
        }
        let next = AtomicUsize::new(0);
        let bar = if self.progress && !pending.is_empty() {
            let bar = ProgressBar::with_draw_target(Some(pending.len() as u64), ProgressDrawTarget::stderr());
            bar.set_style(
                ProgressStyle::with_template(
                    "{spinner} [{elapsed_precise}] {bar:30.cyan/blue} {pos}/{len} simulations ({msg}), ETA {eta}",
                )
                .expect("a valid template")
                .progress_chars("=> "),
            );
            bar.set_message(format!("{} cached", specs.len() - pending.len()));
            bar.enable_steady_tick(std::time::Duration::from_millis(200));
            bar
        } else {
            ProgressBar::hidden()
        };
        std::thread::scope(|scope| {
            for _ in 0..self.jobs.min(pending.len()) {
                scope.spawn(|| loop {
                    let k = next.fetch_add(1, Ordering::SeqCst);
                    let Some(&i) = pending.get(k) else { break };
                    let r = self.run(&specs[i]);
                    *results[i].lock().unwrap_or_else(|e| e.into_inner()) = Some(r);
                    bar.inc(1);
                });
            }
        });
        bar.finish_and_clear();
        let mut out = Vec::with_capacity(points.len());
        for (i, r) in results.into_iter().enumerate() {
            match r.into_inner().unwrap_or_else(|e| e.into_inner()) {
                Some(v) => out.push(v?),
                None => {
                    // A repeat of an earlier point of this batch.
                    let first = specs.iter().position(|o| o.out == specs[i].out).expect("the first is in the batch");
                    let v: Vec<f64> = out[first].clone();
                    out.push(v);
                }
            }
        }
        Ok(out)
    }
}

/// FNV-1a, 64 bit.
pub(crate) struct Fnv(pub(crate) u64);

impl Fnv {
    pub(crate) fn new() -> Self {
        Self(0xcbf2_9ce4_8422_2325)
    }

    pub(crate) fn feed(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 ^= u64::from(b);
            self.0 = self.0.wrapping_mul(0x0000_0100_0000_01b3);
        }
        self.0 ^= bytes.len() as u64;
        self.0 = self.0.wrapping_mul(0x0000_0100_0000_01b3);
    }
}
