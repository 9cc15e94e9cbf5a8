//! The short Markdown report of a run, `OUT/report.md`, written by `seedsim run` beside the
//! results: status, experiment, components and their parameters, and relative links to
//! `signals.csv` (or `signals.partial.csv`), `run.json` and the plots `plots/*.png`
//! ([`crate::plot`]). It holds nothing that changes between two identical runs (no wall
//! times: those are in run.json), so the same command writes the same file.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use crate::plot::{plot_run_dir, signals_file, PlotError, PLOTS_DIR};
use crate::results::{Run, RUN_JSON};
use crate::system::System;

/// The report's file name.
pub const REPORT_MD: &str = "report.md";

/// An error writing a report.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ReportError {
    /// The plots could not be drawn.
    #[error(transparent)]
    Plot(#[from] PlotError),
    /// The report could not be written.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
}

/// Writes the plots of the system's `[output] signals` (every recorded signal when it lists
/// none; PNGs of an earlier run in `out/plots/` are removed first) and `report.md` into the
/// run folder `out`; returns the report's path.
pub fn write_run_report(out: &Path, run: &Run, system: &System) -> Result<PathBuf, ReportError> {
    let plots = if run.rows.is_empty() || signals_file(out).is_none() {
        Vec::new()
    } else {
        let main: Vec<String> = system.output.signals.iter().filter(|s| run.signals.contains(s)).cloned().collect();
        let chosen = if main.is_empty() { run.signals.clone() } else { main };
        clear_plots(&out.join(PLOTS_DIR))?;
        plot_run_dir(out, Some(&chosen))?
    };
    let path = out.join(REPORT_MD);
    std::fs::write(&path, report_text(out, run, &plots))
        .map_err(|source| ReportError::Io { path: path.clone(), source })?;
    Ok(path)
}

/// Removes the PNGs an earlier run left in `dir`, so the plots folder shows this run only.
fn clear_plots(dir: &Path) -> Result<(), ReportError> {
    let Ok(entries) = std::fs::read_dir(dir) else { return Ok(()) };
    for e in entries.flatten() {
        let p = e.path();
        if p.extension().is_some_and(|x| x == "png") {
            std::fs::remove_file(&p).map_err(|source| ReportError::Io { path: p.clone(), source })?;
        }
    }
    Ok(())
}

/// A path relative to `dir` with '/' separators, for a Markdown link.
fn link(dir: &Path, p: &Path) -> String {
    let rel = p.strip_prefix(dir).unwrap_or(p);
    rel.components().map(|c| c.as_os_str().to_string_lossy().into_owned()).collect::<Vec<_>>().join("/")
}

/// The text of `report.md` for a run written into `dir` with the given plot files.
pub fn report_text(dir: &Path, run: &Run, plots: &[PathBuf]) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "# Run of {}\n", run.system);
    let end = run.times.last().copied().unwrap_or(run.start);
    if run.complete {
        let _ = writeln!(
            s,
            "**Complete**: {} steps of {} s with {}, t = {} … {} s.\n",
            run.steps, run.step, run.algorithm, run.start, end
        );
    } else {
        let _ = write!(s, "**FAILED** after {} steps, at t = {end} s", run.steps);
        if let Some(e) = &run.error {
            let mut at: Vec<String> = Vec::new();
            if let Some(c) = &e.component {
                at.push(format!("component `{c}`"));
            }
            if let Some(c) = &e.call {
                at.push(format!("`{c}`"));
            }
            if !at.is_empty() {
                let _ = write!(s, " ({})", at.join(", "));
            }
            let _ = write!(s, ": {}", e.message.replace('\n', " "));
        }
        s.push_str("\n\n");
    }
    let _ = writeln!(s, "System file: `{}`\n", run.system_file.display());
    s.push_str("## Files\n\n");
    match signals_file(dir) {
        Some(csv) => {
            let l = link(dir, &csv);
            let _ = writeln!(s, "- [{l}]({l}): time and {} signals, {} rows", run.signals.len(), run.rows.len());
        }
        None => s.push_str("- no signals were recorded\n"),
    }
    let _ = writeln!(s, "- [{RUN_JSON}]({RUN_JSON}): what produced the run (host version, FMUs, parameters, timings)");
    if !plots.is_empty() {
        let _ = writeln!(s, "- [{PLOTS_DIR}/]({PLOTS_DIR}/): {} plots", plots.len());
    }
    s.push_str("\n## Components\n\n| component | model | FMU | parameters |\n|---|---|---|---|\n");
    for c in &run.components {
        let params: Vec<String> = c.parameters.iter().map(|(k, v)| format!("{k} = {v}")).collect();
        let fmu = c.fmu.file_name().map(|f| f.to_string_lossy().into_owned()).unwrap_or_default();
        let _ = writeln!(s, "| {} | {} | {} | {} |", c.name, c.model_name, fmu, params.join(", "));
    }
    if !plots.is_empty() {
        s.push_str("\n## Plots\n");
        for p in plots {
            let l = link(dir, p);
            let name = p.file_stem().map(|f| f.to_string_lossy().into_owned()).unwrap_or_default();
            let _ = write!(s, "\n### {name}\n\n![{name}]({l})\n");
        }
    }
    s
}
