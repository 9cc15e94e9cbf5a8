//! Surviving a crash of the process: `seedsim run --isolate` runs the run in a child process
//! and, should that process die (a segfault or an abort inside an FMU), writes `run.json`
//! itself with what the child left behind.
//!
//! The child is the same `seedsim run` without `--isolate`, with `SEEDSIM_JOURNAL=<out>` in its
//! environment. There the master keeps a journal in the output folder as it runs:
//!
//! - `run.json` at the start: the run's description, `complete: false`, and an `error` saying it
//!   did not finish (overwritten by the final one when it does);
//! - `signals.partial.csv`: the header, then every recorded row as soon as it is recorded;
//! - `journal`: one line `component<TAB>call<TAB>time`, rewritten in place (one `pwrite`, no
//!   sync: the page cache outlives the process) before every fmi2DoStep, FMU-state call and
//!   initialization stage; `-` for no time.
//!
//! When the child dies by a signal or exits with a status other than 0 or 1, the parent reads
//! the journal and the preliminary run.json, and writes run.json with `complete: false` and
//! `error: {component, call, time, message}`, the message naming the signal; the rows written
//! until then stay in `signals.partial.csv`.

use std::ffi::OsString;
use std::fs::File;
use std::io::Write;
use std::os::unix::fs::FileExt;
use std::path::{Path, PathBuf};

use crate::results::{Run, RunFailure, RUN_JSON, SIGNALS_CSV, SIGNALS_PARTIAL_CSV};

/// The environment variable that makes a run keep a journal in the given folder.
pub const JOURNAL_ENV: &str = "SEEDSIM_JOURNAL";
/// The journal file's name in the output folder.
pub const JOURNAL_FILE: &str = "journal";
/// Size of the in-place journal record \[bytes\].
const RECORD: usize = 512;

/// The journal of a run in a child process.
pub struct Journal {
    dir: PathBuf,
    last: File,
    csv: Option<File>,
}

impl std::fmt::Debug for Journal {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Journal").field("dir", &self.dir).finish()
    }
}

impl Journal {
    /// The journal asked for by [`JOURNAL_ENV`], if any (`None` also when it cannot be made:
    /// the run then goes on without one, and says so on stderr).
    pub fn from_env() -> Option<Self> {
        let dir = PathBuf::from(std::env::var_os(JOURNAL_ENV)?);
        match Self::create(&dir) {
            Ok(j) => Some(j),
            Err(e) => {
                eprintln!("warning: cannot keep the run journal in {}: {e}", dir.display());
                None
            }
        }
    }

    fn create(dir: &Path) -> std::io::Result<Self> {
        std::fs::create_dir_all(dir)?;
        let last = File::create(dir.join(JOURNAL_FILE))?;
        Ok(Self { dir: dir.to_owned(), last, csv: None })
    }

    /// Notes the FMI call about to be made.
    pub fn note(&self, component: &str, call: &str, time: Option<f64>) {
        let t = time.map_or_else(|| "-".to_owned(), |t| format!("{t:?}"));
        let mut line = format!("{component}\t{call}\t{t}\n").into_bytes();
        line.truncate(RECORD - 1);
        line.resize(RECORD, b' ');
        let _ = self.last.write_at(&line, 0);
    }

    /// Writes the preliminary run.json (complete: false) and starts the partial CSV.
    pub fn start(&mut self, run: &Run) {
        let stale = self.dir.join(SIGNALS_CSV);
        if stale.exists() {
            let _ = std::fs::remove_file(&stale);
        }
        let mut pre = run.clone();
        pre.complete = false;
        pre.error = Some(RunFailure {
            component: None,
            call: None,
            time: None,
            message: "the run did not finish: its process ended early".into(),
        });
        if let Ok(json) = serde_json::to_string_pretty(&pre) {
            let _ = std::fs::write(self.dir.join(RUN_JSON), json + "\n");
        }
        self.csv = File::create(self.dir.join(SIGNALS_PARTIAL_CSV)).ok();
        let mut header = vec!["time".to_owned()];
        header.extend(run.signals.iter().cloned());
        self.line(&header.join(","));
    }

    /// Appends a recorded row.
    pub fn row(&mut self, t: f64, values: &[f64]) {
        let mut s = t.to_string();
        for v in values {
            s.push(',');
            s.push_str(&v.to_string());
        }
        self.line(&s);
    }

    fn line(&mut self, s: &str) {
        if let Some(f) = &mut self.csv {
            let _ = f.write_all(format!("{s}\n").as_bytes());
        }
    }
}

/// An error of [`run_isolated`].
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum IsolateError {
    /// The child process could not be started or waited for.
    #[error("cannot run the child process {exe}: {source}")]
    Spawn {
        /// The executable.
        exe: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// The results could not be written.
    #[error(transparent)]
    Results(#[from] crate::results::ResultsError),
}

/// The name of a signal number.
fn signal_name(sig: i32) -> &'static str {
    match sig {
        4 => "SIGILL",
        6 => "SIGABRT",
        7 => "SIGBUS",
        8 => "SIGFPE",
        9 => "SIGKILL",
        11 => "SIGSEGV",
        15 => "SIGTERM",
        _ => "a signal",
    }
}

/// Runs `exe args…` (a `seedsim run` writing into `out`) as a child process with a journal, and
/// returns its exit status code; if the child dies, writes `out/run.json` from its journal first
/// (and returns 1). What the child prints goes to this process's stdout and stderr.
pub fn run_isolated(exe: &Path, args: &[OsString], out: &Path) -> Result<i32, IsolateError> {
    std::fs::create_dir_all(out).map_err(|source| IsolateError::Spawn { exe: exe.to_owned(), source })?;
    let _ = std::fs::remove_file(out.join(JOURNAL_FILE));
    let status = std::process::Command::new(exe)
        .args(args)
        .env(JOURNAL_ENV, std::path::absolute(out).unwrap_or_else(|_| out.to_owned()))
        .status()
        .map_err(|source| IsolateError::Spawn { exe: exe.to_owned(), source })?;
    use std::os::unix::process::ExitStatusExt;
    if let Some(code) = status.code().filter(|c| *c == 0 || *c == 1) {
        let _ = std::fs::remove_file(out.join(JOURNAL_FILE));
        return Ok(code);
    }
    let how = match (status.signal(), status.code()) {
        (Some(sig), _) => format!("was killed by signal {sig} ({})", signal_name(sig)),
        (None, Some(code)) => format!("exited with status {code}"),
        (None, None) => "ended abnormally".to_owned(),
    };
    let failure = crash_failure(out, &how);
    let json_path = out.join(RUN_JSON);
    let mut json: serde_json::Value = std::fs::read_to_string(&json_path)
        .ok()
        .and_then(|s| serde_json::from_str(&s).ok())
        .unwrap_or_else(|| serde_json::json!({}));
    if let Some(obj) = json.as_object_mut() {
        obj.insert("complete".into(), false.into());
        obj.insert("error".into(), serde_json::to_value(&failure).expect("a failure serializes"));
        if let Some((rows, last)) = partial_rows(out) {
            obj.insert("steps_recorded".into(), rows.into());
            obj.insert("last_recorded_time".into(), last.into());
        }
    }
    let text = serde_json::to_string_pretty(&json).expect("JSON serializes") + "\n";
    std::fs::write(&json_path, text)
        .map_err(|source| crate::results::ResultsError::Io { path: json_path.clone(), source })?;
    println!("{}: FAILED — {}", out.display(), failure.message);
    Ok(1)
}

/// The failure of a dead child from its journal.
fn crash_failure(out: &Path, how: &str) -> RunFailure {
    let last = std::fs::read_to_string(out.join(JOURNAL_FILE)).unwrap_or_default();
    let mut parts = last.lines().next().unwrap_or("").trim_end().split('\t');
    let (component, call, time) = (parts.next(), parts.next(), parts.next());
    let component = component.filter(|c| !c.is_empty()).map(str::to_owned);
    let call = call.map(str::to_owned);
    let time = time.and_then(|t| t.trim().parse::<f64>().ok());
    let recorded = partial_rows(out)
        .map(|(_, t)| format!("; the rows recorded until t = {t} s are in {SIGNALS_PARTIAL_CSV}"))
        .unwrap_or_default();
    let message = match (&component, &call) {
        (Some(c), Some(f)) => format!(
            "the run's process {how} in {f} of component '{c}'{}{recorded}",
            time.map(|t| format!(" at t = {t} s")).unwrap_or_default()
        ),
        _ => format!("the run's process {how} before its first FMU call{recorded}"),
    };
    RunFailure { component, call, time, message }
}

/// The number of data rows of the partial CSV and the last recorded time.
fn partial_rows(out: &Path) -> Option<(usize, f64)> {
    let text = std::fs::read_to_string(out.join(SIGNALS_PARTIAL_CSV)).ok()?;
    let rows: Vec<&str> = text.lines().skip(1).filter(|l| !l.trim().is_empty()).collect();
    let last = rows.last()?.split(',').next()?.parse::<f64>().ok()?;
    Some((rows.len(), last))
}
