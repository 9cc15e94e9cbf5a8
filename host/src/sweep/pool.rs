//! The execute stage of a sweep: each pending run in its own child process,
//! `seedsim run-spec runs/NNN/spec.json --quiet`, at most J at a time, its stdout and stderr
//! captured in `runs/NNN/log.txt`. A child that crashes, is killed or fails takes only its own
//! run with it. Whether a run is complete is read from its folder (the completion marker),
//! never from the exit status alone; a run without a marker gets `runs/NNN/failure.txt` saying
//! why (the run's recorded error, else the child's last message and exit status).

use std::path::Path;
use std::process::{Command, ExitStatus, Stdio};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

use crate::results::RUN_JSON;

use super::progress::Progress;
use super::spec::{self, FAILURE_FILE, LOG_FILE, SPEC_JSON};
use super::Sweep;

/// How a run ended.
#[derive(Clone, Debug, PartialEq)]
pub enum RunStatus {
    /// Complete and marked so.
    Complete {
        /// The last recorded time \[s\].
        end_time: f64,
    },
    /// Not complete.
    Failed {
        /// Why, in one line.
        reason: String,
    },
}

/// The outcome of one run of this invocation.
#[derive(Clone, Debug, PartialEq)]
pub struct RunOutcome {
    /// The run's number.
    pub run: usize,
    /// How it ended.
    pub status: RunStatus,
}

/// Runs `runs` (numbers from 1) of `sweep`, `jobs` (at least 1) at a time; returns their
/// outcomes in run order.
pub fn execute(sweep: &Sweep, runs: &[usize], exe: &Path, jobs: usize, progress: &Progress) -> Vec<RunOutcome> {
    let next = AtomicUsize::new(0);
    let outcomes = Mutex::new(Vec::with_capacity(runs.len()));
    let workers = jobs.max(1).min(runs.len().max(1));
    std::thread::scope(|scope| {
        for _ in 0..workers {
            scope.spawn(|| loop {
                let k = next.fetch_add(1, Ordering::SeqCst);
                let Some(&run) = runs.get(k) else { break };
                progress.started(run);
                let status = run_one(sweep, run, exe);
                progress.finished(run, &status);
                outcomes.lock().unwrap_or_else(|e| e.into_inner()).push(RunOutcome { run, status });
            });
        }
    });
    let mut out = outcomes.into_inner().unwrap_or_else(|e| e.into_inner());
    out.sort_by_key(|o| o.run);
    out
}

fn run_one(sweep: &Sweep, run: usize, exe: &Path) -> RunStatus {
    let dir = &sweep.specs()[run - 1].out;
    let status = match launch(dir, exe) {
        Ok(status) => status,
        Err(reason) => return fail(dir, reason),
    };
    if let Some(record) = spec::completion(dir) {
        return RunStatus::Complete { end_time: record.end_time };
    }
    fail(dir, failure_reason(dir, status))
}

fn launch(dir: &Path, exe: &Path) -> Result<ExitStatus, String> {
    spec::clear_outputs(dir).map_err(|e| e.to_string())?;
    let log_path = dir.join(LOG_FILE);
    let log = std::fs::File::create(&log_path).map_err(|e| format!("{}: {e}", log_path.display()))?;
    let err = log.try_clone().map_err(|e| format!("{}: {e}", log_path.display()))?;
    Command::new(exe)
        .arg("run-spec")
        .arg(dir.join(SPEC_JSON))
        .arg("--quiet")
        .stdin(Stdio::null())
        .stdout(log)
        .stderr(err)
        .status()
        .map_err(|e| format!("cannot start {}: {e}", exe.display()))
}

fn fail(dir: &Path, reason: String) -> RunStatus {
    let _ = std::fs::write(dir.join(FAILURE_FILE), format!("{reason}\n"));
    RunStatus::Failed { reason }
}

/// Why a run has no completion marker: the error its run.json records, else the child's last
/// line of output; with the exit status.
fn failure_reason(dir: &Path, status: ExitStatus) -> String {
    let exit = describe(status);
    let recorded = std::fs::read_to_string(dir.join(RUN_JSON))
        .ok()
        .and_then(|t| serde_json::from_str::<serde_json::Value>(&t).ok())
        .and_then(|j| j["error"]["message"].as_str().map(str::to_owned));
    if let Some(message) = recorded {
        return format!("{message} ({exit})");
    }
    let last = std::fs::read_to_string(dir.join(LOG_FILE)).ok().and_then(|t| {
        t.lines().rev().find(|l| !l.trim().is_empty()).map(|l| l.trim().trim_start_matches("error: ").to_owned())
    });
    match last {
        Some(line) => format!("{line} ({exit})"),
        None => format!("no completion marker and no output ({exit})"),
    }
}

fn describe(status: ExitStatus) -> String {
    if let Some(code) = status.code() {
        return format!("exit status {code}");
    }
    #[cfg(unix)]
    {
        use std::os::unix::process::ExitStatusExt;
        if let Some(sig) = status.signal() {
            return format!("killed by signal {sig}");
        }
    }
    status.to_string()
}
