//! The run spec of one design point, `runs/NNN/spec.json`: everything one run needs, so any
//! process — `seedsim run-spec SPEC.json`, a Slurm job array task, a shell loop — can run it
//! alone (DESIGN.md, "Scale beyond one machine"). Nothing in it refers to another run.
//!
//! ```json
//! {
//!   "format": "seedsim-run-spec/1",
//!   "run": 3,
//!   "system": "/abs/sweep/fmus/system.toml",
//!   "parameters": { "g.k": 3.0, "g.u": 0.5 },
//!   "signals": ["g.y"],
//!   "seed": 3,
//!   "inputs": "fnv1a64:5c1f0e7a93d2b846",
//!   "out": "/abs/sweep/runs/003"
//! }
//! ```
//!
//! `inputs` fingerprints the system file and every FMU it names (FNV-1a, 64 bit, over their
//! bytes): a run refuses to start when they changed since the spec was written, so the runs of
//! one sweep never mix two versions of the system.
//!
//! `parameters` are `component.parameter` overrides (split at the first '.', as `--set`);
//! `signals` are recorded besides the system's own. A run is complete when its folder holds
//! [`COMPLETE_MARKER`], written (to a temporary name, then renamed) only after `signals.csv` and
//! `run.json` are fully written; a failed run leaves [`FAILURE_FILE`] saying why instead.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::master::RunOptions;
use crate::pack::PackOptions;
use crate::results::{Run, RUN_JSON, SIGNALS_CSV, SIGNALS_PARTIAL_CSV};
use crate::runner::run_to_dir;
use crate::system::{Override, System};

use super::SweepError;

/// The `format` of the run specs this host writes and reads.
pub const SPEC_FORMAT: &str = "seedsim-run-spec/1";
/// The run spec's file name in a run folder.
pub const SPEC_JSON: &str = "spec.json";
/// The completion marker: present only when the run's results are complete and fully written.
pub const COMPLETE_MARKER: &str = "complete.json";
/// Why a run failed (one line or more of text), written by the sweep.
pub const FAILURE_FILE: &str = "failure.txt";
/// The run's captured stdout and stderr, written by the sweep.
pub const LOG_FILE: &str = "log.txt";

/// The run spec of one design point.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunSpec {
    /// Always [`SPEC_FORMAT`].
    pub format: String,
    /// The run's number in its design, from 1.
    pub run: usize,
    /// The system file (absolute).
    pub system: PathBuf,
    /// Parameter overrides, `component.parameter` → value.
    pub parameters: BTreeMap<String, f64>,
    /// Signals recorded besides the system's own, `component.variable`.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub signals: Vec<String>,
    /// The run's random seed (also given to a parameter when the sweep names one).
    pub seed: u64,
    /// Fingerprint of the system file and its FMUs ([`inputs_fingerprint`]).
    pub inputs: String,
    /// The output folder (absolute).
    pub out: PathBuf,
    /// The run's stop time \[s\], replacing the system file's (a diagnosis run per condition).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stop: Option<f64>,
}

/// What [`COMPLETE_MARKER`] holds.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CompletionRecord {
    /// The run's number.
    pub run: usize,
    /// Always true (a marker is only written for a complete run).
    pub complete: bool,
    /// Communication steps taken.
    pub steps: usize,
    /// The last recorded time \[s\].
    pub end_time: f64,
}

fn io(path: &Path) -> impl FnOnce(std::io::Error) -> SweepError + '_ {
    move |source| SweepError::Io { path: path.to_owned(), source }
}

impl RunSpec {
    /// The overrides, parsed from [`RunSpec::parameters`].
    pub fn overrides(&self) -> Result<Vec<Override>, SweepError> {
        self.parameters
            .iter()
            .map(|(k, v)| {
                format!("{k}={v}")
                    .parse::<Override>()
                    .map_err(|e| SweepError::Spec { path: self.out.join(SPEC_JSON), message: e.to_string() })
            })
            .collect()
    }

    /// Reads a run spec.
    pub fn read(path: &Path) -> Result<Self, SweepError> {
        let text = std::fs::read_to_string(path).map_err(io(path))?;
        let spec: Self = serde_json::from_str(&text)
            .map_err(|e| SweepError::Spec { path: path.to_owned(), message: e.to_string() })?;
        if spec.format != SPEC_FORMAT {
            return Err(SweepError::Spec {
                path: path.to_owned(),
                message: format!("format \"{}\" is not \"{SPEC_FORMAT}\"", spec.format),
            });
        }
        Ok(spec)
    }

    /// The JSON text (pretty, with a final newline; keys in a fixed order).
    pub fn to_json(&self) -> String {
        let mut s = serde_json::to_string_pretty(self).expect("a run spec serializes to JSON");
        s.push('\n');
        s
    }

    /// The system of this run: the system file with the overrides applied and the extra
    /// signals recorded; an error when the system file or an FMU is not the one the spec was
    /// written for.
    pub fn system(&self) -> Result<System, SweepError> {
        let mut sys = System::load(&self.system)?;
        let now = inputs_fingerprint(&sys)?;
        if now != self.inputs {
            return Err(SweepError::Spec {
                path: self.out.join(SPEC_JSON),
                message: format!(
                    "the system file or an FMU changed since this run was planned (inputs {} then, {now} now); plan the sweep again",
                    self.inputs
                ),
            });
        }
        sys.apply_overrides(&self.overrides()?)?;
        if let Some(stop) = self.stop {
            sys.experiment.stop = stop;
        }
        for s in &self.signals {
            if !sys.output.signals.contains(s) {
                sys.output.signals.push(s.clone());
            }
        }
        sys.validate()?;
        Ok(sys)
    }
}

/// The fingerprint of a system's inputs: FNV-1a (64 bit) over the system file's bytes, then
/// each component's FMU bytes in component order (a component packed from a unit counts by
/// its crate name only), written `fnv1a64:<16 hex digits>`.
pub fn inputs_fingerprint(system: &System) -> Result<String, SweepError> {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let mut feed = |bytes: &[u8]| {
        for &b in bytes {
            h ^= u64::from(b);
            h = h.wrapping_mul(0x0000_0100_0000_01b3);
        }
        // A separator, so moving bytes from one file to the next changes the hash.
        h ^= bytes.len() as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    };
    let read = |p: &Path| std::fs::read(p).map_err(|source| SweepError::Io { path: p.to_owned(), source });
    feed(&read(&system.path)?);
    for c in &system.components {
        match system.fmu_path(c) {
            Some(p) => feed(&read(&p)?),
            None => feed(c.unit.as_deref().unwrap_or_default().as_bytes()),
        }
    }
    Ok(format!("fnv1a64:{h:016x}"))
}

/// Writes `text` to `path` through a temporary file in the same folder and a rename, so a
/// reader sees either the old file or the whole new one.
pub(crate) fn write_atomically(path: &Path, text: &str) -> Result<(), SweepError> {
    let mut tmp = path.as_os_str().to_owned();
    tmp.push(".tmp");
    let tmp = PathBuf::from(tmp);
    std::fs::write(&tmp, text).map_err(io(&tmp))?;
    std::fs::rename(&tmp, path).map_err(io(path))
}

/// Removes what an earlier attempt of a run left in its folder (results, marker, failure
/// note), keeping the spec and the log.
pub(crate) fn clear_outputs(dir: &Path) -> Result<(), SweepError> {
    for name in [COMPLETE_MARKER, FAILURE_FILE, SIGNALS_CSV, SIGNALS_PARTIAL_CSV, RUN_JSON] {
        let p = dir.join(name);
        match std::fs::remove_file(&p) {
            Ok(()) => {}
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
            Err(e) => return Err(SweepError::Io { path: p, source: e }),
        }
    }
    Ok(())
}

/// Whether a run folder holds a completion marker.
pub fn is_complete(dir: &Path) -> bool {
    dir.join(COMPLETE_MARKER).is_file()
}

/// Runs one spec (the `seedsim run-spec` command): clears earlier outputs in its folder, runs
/// the system into it and, when the run is complete, writes the completion marker. Returns the
/// run (check [`Run::complete`]).
pub fn run_spec(path: &Path, options: &RunOptions) -> Result<Run, SweepError> {
    let spec = RunSpec::read(path)?;
    let sys = spec.system()?;
    std::fs::create_dir_all(&spec.out).map_err(io(&spec.out))?;
    clear_outputs(&spec.out)?;
    let pack = PackOptions { quiet: true, ..PackOptions::default() };
    let run = run_to_dir(&sys, &spec.out, &pack, options)?;
    if run.complete {
        let record = CompletionRecord {
            run: spec.run,
            complete: true,
            steps: run.steps,
            end_time: run.times.last().copied().unwrap_or(run.start),
        };
        let mut text = serde_json::to_string_pretty(&record).expect("a record serializes to JSON");
        text.push('\n');
        write_atomically(&spec.out.join(COMPLETE_MARKER), &text)?;
    }
    Ok(run)
}

/// The completion record of a run folder, if it is complete.
pub fn completion(dir: &Path) -> Option<CompletionRecord> {
    let text = std::fs::read_to_string(dir.join(COMPLETE_MARKER)).ok()?;
    serde_json::from_str(&text).ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_spec_round_trips_and_names_its_overrides() {
        let spec = RunSpec {
            format: SPEC_FORMAT.into(),
            run: 3,
            system: "/s/system.toml".into(),
            parameters: [("g.k".to_string(), 0.1 + 0.2), ("mbd.roller_spring.stiffness".to_string(), 16700.0)].into(),
            signals: vec!["g.y".into()],
            seed: 7,
            inputs: "fnv1a64:0000000000000000".into(),
            out: "/s/runs/003".into(),
            stop: Some(1.25),
        };
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join(SPEC_JSON);
        write_atomically(&p, &spec.to_json()).unwrap();
        let back = RunSpec::read(&p).unwrap();
        assert_eq!(back, spec);
        assert_eq!(back.parameters["g.k"].to_bits(), (0.1f64 + 0.2).to_bits());
        let o = back.overrides().unwrap();
        assert_eq!(
            (o[1].component.as_str(), o[1].parameter.as_str(), o[1].value),
            ("mbd", "roller_spring.stiffness", 16700.0)
        );
        // Every value comes back with the same bits (serde_json's float_roundtrip).
        let mut many = spec.clone();
        many.parameters =
            (0..2000).map(|k| (format!("a.p{k}"), 0.5 + 0.5 * (k as f64).sqrt() / 3.0 - 1e-7 * k as f64)).collect();
        write_atomically(&p, &many.to_json()).unwrap();
        let back = RunSpec::read(&p).unwrap();
        for (k, v) in &many.parameters {
            assert_eq!(back.parameters[k].to_bits(), v.to_bits(), "{k} = {v}");
        }
        std::fs::write(&p, spec.to_json().replace("run-spec/1", "run-spec/9")).unwrap();
        assert!(RunSpec::read(&p).unwrap_err().to_string().contains("is not \"seedsim-run-spec/1\""));
    }
}
