//! What a run produced and how it is written: `signals.csv` (a `time` column, then one column per
//! recorded signal named `component.variable`, every value in full f64 precision through the
//! round-tripping `{}` Display) and `run.json` (what produced it: host version, system,
//! algorithm, experiment, each component's FMU, GUID, model identifier and parameters, wall
//! times, number of steps, `complete`, on failure `error: {component, call, time, message}`, and
//! the coupling statistics `coupling`: accepted and rejected steps, iterations, step sizes, the
//! inputs held constant for want of canInterpolateInputs, and the energy residual of every
//! force–velocity pair, see `host::master::CouplingStats`).
//!
//! A run that failed part-way writes what it computed to `signals.partial.csv` instead, with
//! `complete: false`, so no partial result looks complete; a stale file of the other name from
//! an earlier run in the same folder is removed.

use std::collections::BTreeMap;
use std::io::Write;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

/// The CSV of a complete run.
pub const SIGNALS_CSV: &str = "signals.csv";
/// The CSV of a run that failed part-way.
pub const SIGNALS_PARTIAL_CSV: &str = "signals.partial.csv";
/// The metadata file.
pub const RUN_JSON: &str = "run.json";

/// Where and why a run stopped early.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunFailure {
    /// The component whose call failed, if one did.
    pub component: Option<String>,
    /// The FMI call, e.g. `fmi2DoStep`.
    pub call: Option<String>,
    /// Simulation time of the failure \[s\].
    pub time: Option<f64>,
    /// The full message.
    pub message: String,
}

/// One component of a run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ComponentRecord {
    /// Component name.
    pub name: String,
    /// The FMU file run.
    pub fmu: PathBuf,
    /// Its GUID.
    pub guid: String,
    /// Its model identifier.
    pub model_identifier: String,
    /// Its model name.
    pub model_name: String,
    /// The parameter values set before initialization.
    pub parameters: BTreeMap<String, f64>,
    /// Number of fmi2DoStep calls.
    pub do_steps: usize,
    /// Wall time spent in fmi2DoStep \[s\].
    pub do_step_wall_s: f64,
    /// Simulated time stepped over by fmi2DoStep \[s\], rejected and repeated steps included.
    #[serde(default)]
    pub do_step_time_s: f64,
    /// Calls that returned fmi2Warning, with what was logged.
    pub warnings: Vec<String>,
}

/// A run: the recorded signals and what produced them.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Run {
    /// Host version.
    pub host_version: String,
    /// System name.
    pub system: String,
    /// The system file.
    pub system_file: PathBuf,
    /// Algorithm name (`jacobi`, `gauss-seidel`).
    pub algorithm: String,
    /// The component order the algorithm used.
    pub order: Vec<String>,
    /// Start time \[s\].
    pub start: f64,
    /// Stop time \[s\].
    pub stop: f64,
    /// Communication step \[s\].
    pub step: f64,
    /// Recorded signal names, `component.variable` (the CSV columns after `time`).
    pub signals: Vec<String>,
    /// Times of the recorded rows \[s\].
    #[serde(skip)]
    pub times: Vec<f64>,
    /// Recorded rows, one value per signal.
    #[serde(skip)]
    pub rows: Vec<Vec<f64>>,
    /// The components.
    pub components: Vec<ComponentRecord>,
    /// Communication steps completed.
    pub steps: usize,
    /// Wall time of the whole run, initialization included \[s\].
    pub wall_time_s: f64,
    /// Whether the run reached the stop time and terminated every component.
    pub complete: bool,
    /// Why it stopped early.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub error: Option<RunFailure>,
    /// How the coupling went (step control, iterations, energy residuals).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub coupling: Option<crate::master::CouplingStats>,
}

impl Run {
    /// The recorded values of one signal, by name.
    pub fn signal(&self, name: &str) -> Option<Vec<f64>> {
        let k = self.signals.iter().position(|s| s == name)?;
        Some(self.rows.iter().map(|r| r[k]).collect())
    }

    /// The last recorded value of a signal.
    pub fn last(&self, name: &str) -> Option<f64> {
        self.signal(name).and_then(|v| v.last().copied())
    }

    /// Writes the CSV (complete or partial) and `run.json` into `dir` (created if needed);
    /// returns the CSV's path.
    pub fn write(&self, dir: &Path) -> Result<PathBuf, ResultsError> {
        let io = |path: &Path| {
            let path = path.to_owned();
            move |source| ResultsError::Io { path, source }
        };
        std::fs::create_dir_all(dir).map_err(io(dir))?;
        let (name, stale) =
            if self.complete { (SIGNALS_CSV, SIGNALS_PARTIAL_CSV) } else { (SIGNALS_PARTIAL_CSV, SIGNALS_CSV) };
        let stale = dir.join(stale);
        if stale.exists() {
            std::fs::remove_file(&stale).map_err(io(&stale))?;
        }
        let csv_path = dir.join(name);
        std::fs::write(&csv_path, self.csv()).map_err(io(&csv_path))?;
        let json_path = dir.join(RUN_JSON);
        let json = serde_json::to_string_pretty(self).expect("a run serializes to JSON");
        let mut f = std::fs::File::create(&json_path).map_err(io(&json_path))?;
        f.write_all(json.as_bytes()).and_then(|()| f.write_all(b"\n")).map_err(io(&json_path))?;
        Ok(csv_path)
    }

    /// The CSV text.
    pub fn csv(&self) -> String {
        let mut w = csv::Writer::from_writer(Vec::new());
        let mut header = vec!["time".to_owned()];
        header.extend(self.signals.iter().cloned());
        w.write_record(&header).expect("writing to memory");
        for (t, row) in self.times.iter().zip(&self.rows) {
            let mut rec = vec![t.to_string()];
            rec.extend(row.iter().map(f64::to_string));
            w.write_record(&rec).expect("writing to memory");
        }
        String::from_utf8(w.into_inner().expect("writing to memory")).expect("CSV of numbers is UTF-8")
    }

    /// A one-line summary.
    pub fn summary(&self) -> String {
        let status = if self.complete { "complete".to_owned() } else { "FAILED".to_owned() };
        let steps = match &self.coupling {
            Some(c) if c.step_control != "fixed" && c.accepted_steps > 0 => format!(
                "{} {} steps of {:.3e}–{:.3e} s ({} rejected)",
                self.steps, c.step_control, c.min_step_s, c.max_step_s, c.rejected_steps
            ),
            _ => format!("{} steps of {} s", self.steps, self.step),
        };
        let mut s = format!(
            "{}: {status}, {steps} with {} to t = {} s, {} signals, {:.3} s wall",
            self.system,
            self.algorithm,
            self.times.last().copied().unwrap_or(self.start),
            self.signals.len(),
            self.wall_time_s
        );
        if let Some(e) = &self.error {
            s.push_str(&format!(" — {}", e.message));
        }
        s
    }
}

/// Reads a CSV written by [`Run::write`]: the signal names and the rows (time first).
pub fn read_csv(path: &Path) -> Result<(Vec<String>, Vec<Vec<f64>>), ResultsError> {
    let bad = |message: String| ResultsError::Csv { path: path.to_owned(), message };
    let mut r = csv::Reader::from_path(path).map_err(|e| bad(e.to_string()))?;
    let header: Vec<String> = r.headers().map_err(|e| bad(e.to_string()))?.iter().map(str::to_owned).collect();
    let mut rows = Vec::new();
    for rec in r.records() {
        let rec = rec.map_err(|e| bad(e.to_string()))?;
        rows.push(
            rec.iter()
                .map(|x| x.parse::<f64>().map_err(|e| bad(format!("'{x}': {e}"))))
                .collect::<Result<Vec<_>, _>>()?,
        );
    }
    Ok((header, rows))
}

/// An error writing or reading results.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ResultsError {
    /// A file could not be written or read.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// A CSV file could not be read.
    #[error("{path}: {message}")]
    Csv {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(complete: bool) -> Run {
        Run {
            host_version: crate::VERSION.into(),
            system: "t".into(),
            system_file: "t.toml".into(),
            algorithm: "jacobi".into(),
            order: vec!["a".into()],
            start: 0.0,
            stop: 0.2,
            step: 0.1,
            signals: vec!["a.y".into()],
            times: vec![0.0, 0.1],
            rows: vec![vec![0.1 + 0.2], vec![1.0 / 3.0]],
            components: vec![],
            steps: 1,
            wall_time_s: 0.0,
            complete,
            error: (!complete).then(|| RunFailure {
                component: Some("a".into()),
                call: Some("fmi2DoStep".into()),
                time: Some(0.1),
                message: "boom".into(),
            }),
            coupling: None,
        }
    }

    #[test]
    fn csv_round_trips_every_bit() {
        let dir = tempfile::tempdir().unwrap();
        let path = run(true).write(dir.path()).unwrap();
        assert_eq!(path.file_name().unwrap(), SIGNALS_CSV);
        let (h, rows) = read_csv(&path).unwrap();
        assert_eq!(h, ["time", "a.y"]);
        assert_eq!(rows[0][1].to_bits(), (0.1f64 + 0.2).to_bits());
        assert_eq!(rows[1][1].to_bits(), (1.0f64 / 3.0).to_bits());
    }

    #[test]
    fn a_failed_run_writes_a_partial_csv_and_removes_a_stale_complete_one() {
        let dir = tempfile::tempdir().unwrap();
        run(true).write(dir.path()).unwrap();
        run(false).write(dir.path()).unwrap();
        assert!(!dir.path().join(SIGNALS_CSV).exists());
        assert!(dir.path().join(SIGNALS_PARTIAL_CSV).exists());
        let json: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(dir.path().join(RUN_JSON)).unwrap()).unwrap();
        assert_eq!(json["complete"], false);
        assert_eq!(json["error"]["call"], "fmi2DoStep");
        assert_eq!(json["error"]["time"], 0.1);
    }
}
