//! One run of a system file into an output folder, as `seedsim run` does it: pack the
//! components that name units into `OUT/fmus/` (when any do), run, and write
//! `OUT/signals.csv` (or `signals.partial.csv`) and `OUT/run.json`. A self-contained step, so a
//! sweep can run each design point as its own process.

use std::path::Path;

use crate::master::{run_system, MasterError, RunOptions};
use crate::pack::{pack, PackError, PackOptions};
use crate::results::{ResultsError, Run};
use crate::system::System;

/// The folder under OUT that packed FMUs go to.
pub const FMUS_DIR: &str = "fmus";

/// An error of [`run_to_dir`].
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum RunnerError {
    /// Packing failed.
    #[error(transparent)]
    Pack(#[from] PackError),
    /// The run could not start.
    #[error(transparent)]
    Master(#[from] MasterError),
    /// The results could not be written.
    #[error(transparent)]
    Results(#[from] ResultsError),
    /// The plots or the report could not be written.
    #[error(transparent)]
    Report(#[from] crate::report::ReportError),
}

/// Packs (if needed), runs and writes the results of `system` into `out`; returns the run
/// (check [`Run::complete`]).
pub fn run_to_dir(
    system: &System,
    out: &Path,
    pack_options: &PackOptions,
    run_options: &RunOptions,
) -> Result<Run, RunnerError> {
    system.validate().map_err(MasterError::from)?;
    let runnable = if system.components.iter().any(|c| c.unit.is_some()) {
        pack(system, &out.join(FMUS_DIR), pack_options)?.system
    } else {
        system.clone()
    };
    let mut run = run_system(&runnable, run_options)?;
    let file = system.archive.as_ref().unwrap_or(&system.path);
    run.system_file = std::path::absolute(file).unwrap_or_else(|_| file.clone());
    run.write(out)?;
    Ok(run)
}

/// [`run_to_dir`], then the plots of the main signals (`OUT/plots/*.png`, [`crate::plot`]) and
/// `OUT/report.md` linking them with the CSV and run.json ([`crate::report`]), as `seedsim run`
/// writes them. The plots are drawn for a failed run too, from what it recorded.
pub fn run_to_dir_with_report(
    system: &System,
    out: &Path,
    pack_options: &PackOptions,
    run_options: &RunOptions,
) -> Result<Run, RunnerError> {
    let run = run_to_dir(system, out, pack_options, run_options)?;
    crate::report::write_run_report(out, &run, system)?;
    Ok(run)
}
