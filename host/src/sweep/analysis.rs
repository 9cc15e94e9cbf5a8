//! The collect and analyse stages of a sweep. Collect: every complete run's responses from its
//! `signals.csv` into `results.csv` (`run`, the factors in natural units, the responses; full
//! f64 precision), and every other run, with why, into `failed.csv`. Analyse: the response
//! surface of each response over the complete runs ([`crate::doe`], the design's own coding;
//! the highest of quadratic, 2FI and linear that the runs can estimate), written as the
//! Design-Expert style report to `anova.txt` and as JSON to `anova.json`.

use std::fmt::Write as _;
use std::path::Path;

use serde::Serialize;

use crate::doe::{Dataset, DoeError, ModelOrder, ResponseSurface, RsmReport, SumOfSquares};
use crate::results::{read_csv, SIGNALS_CSV};

use super::spec::{self, FAILURE_FILE};
use super::{Sweep, SweepError, ANOVA_JSON, ANOVA_TXT, FAILED_CSV, RESULTS_CSV};

/// A complete run's factors and responses.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CollectedRun {
    /// The run's number.
    pub run: usize,
    /// Factor values, natural units.
    pub factors: Vec<f64>,
    /// Response values, in the order of the sweep's responses.
    pub responses: Vec<f64>,
}

/// A run left out of the results, with why.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Excluded {
    /// The run's number.
    pub run: usize,
    /// Factor values, natural units.
    pub factors: Vec<f64>,
    /// Why.
    pub reason: String,
}

/// The collected results of a sweep.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Collected {
    /// Factor names.
    pub factor_names: Vec<String>,
    /// Response names.
    pub response_names: Vec<String>,
    /// The complete runs.
    pub runs: Vec<CollectedRun>,
    /// The runs left out.
    pub excluded: Vec<Excluded>,
}

/// The analysis of one response.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ResponseAnalysis {
    /// The response's name.
    pub name: String,
    /// Its expression.
    pub expression: String,
    /// The fitted surface's report, when one could be fitted.
    pub report: Option<RsmReport>,
    /// Why none could be fitted.
    pub error: Option<String>,
}

/// The analysis of a sweep.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Analysis {
    /// The system's name.
    pub system: String,
    /// The design.
    pub design: String,
    /// Number of runs of the design.
    pub runs: usize,
    /// Number of runs fitted.
    pub fitted_runs: usize,
    /// Each response.
    pub responses: Vec<ResponseAnalysis>,
    /// The runs left out.
    pub excluded: Vec<Excluded>,
    /// The text report (`anova.txt`).
    #[serde(skip)]
    pub text: String,
}

fn write_csv(path: &Path, header: &[String], rows: &[Vec<String>]) -> Result<(), SweepError> {
    let mut w = csv::Writer::from_writer(Vec::new());
    let fail = |e: csv::Error| SweepError::Io { path: path.to_owned(), source: e.into() };
    w.write_record(header).map_err(fail)?;
    for r in rows {
        w.write_record(r).map_err(fail)?;
    }
    let bytes = w.into_inner().map_err(|e| SweepError::Io { path: path.to_owned(), source: e.into_error() })?;
    spec::write_atomically(path, &String::from_utf8(bytes).expect("CSV of UTF-8 fields is UTF-8"))
}

/// The collect stage.
pub fn collect(sweep: &Sweep) -> Result<Collected, SweepError> {
    let factor_names: Vec<String> = sweep.factors().iter().map(|f| f.name()).collect();
    let response_names: Vec<String> = sweep.responses().iter().map(|r| r.name.clone()).collect();
    let points = sweep.design().runs();
    let mut runs = Vec::new();
    let mut excluded = Vec::new();
    for (s, point) in sweep.specs().iter().zip(&points) {
        let exclude = |reason: String| Excluded { run: s.run, factors: point.clone(), reason };
        if !spec::is_complete(&s.out) {
            let reason = std::fs::read_to_string(s.out.join(FAILURE_FILE))
                .map(|t| t.trim().to_owned())
                .unwrap_or_else(|_| "not run (no completion marker)".to_owned());
            excluded.push(exclude(reason));
            continue;
        }
        let (header, rows) = read_csv(&s.out.join(SIGNALS_CSV))?;
        let values: Result<Vec<f64>, String> =
            sweep.responses().iter().map(|r| r.evaluate(&header, &rows).map_err(|e| e.to_string())).collect();
        match values {
            Ok(responses) => runs.push(CollectedRun { run: s.run, factors: point.clone(), responses }),
            Err(reason) => excluded.push(exclude(reason)),
        }
    }
    let mut header = vec!["run".to_owned()];
    header.extend(factor_names.iter().cloned());
    header.extend(response_names.iter().cloned());
    let rows: Vec<Vec<String>> = runs
        .iter()
        .map(|r| {
            let mut row = vec![r.run.to_string()];
            row.extend(r.factors.iter().chain(&r.responses).map(f64::to_string));
            row
        })
        .collect();
    write_csv(&sweep.out().join(RESULTS_CSV), &header, &rows)?;
    let failed = sweep.out().join(FAILED_CSV);
    if excluded.is_empty() {
        match std::fs::remove_file(&failed) {
            Err(e) if e.kind() != std::io::ErrorKind::NotFound => {
                return Err(SweepError::Io { path: failed, source: e })
            }
            _ => {}
        }
    } else {
        let mut header = vec!["run".to_owned()];
        header.extend(factor_names.iter().cloned());
        header.push("reason".into());
        let rows: Vec<Vec<String>> = excluded
            .iter()
            .map(|e| {
                let mut row = vec![e.run.to_string()];
                row.extend(e.factors.iter().map(f64::to_string));
                row.push(e.reason.clone());
                row
            })
            .collect();
        write_csv(&failed, &header, &rows)?;
    }
    Ok(Collected { factor_names, response_names, runs, excluded })
}

/// The highest of quadratic, 2FI and linear that the data can estimate, with notes on the
/// models that could not be fitted.
fn fit(data: &Dataset, sweep: &Sweep) -> Result<(ResponseSurface, Vec<String>), DoeError> {
    let mut notes = Vec::new();
    let mut last = None;
    for order in [ModelOrder::Quadratic, ModelOrder::TwoFactorInteraction, ModelOrder::Linear] {
        match ResponseSurface::fit_order(data, sweep.design().factors(), order, SumOfSquares::Partial) {
            Ok(s) => return Ok((s, notes)),
            Err(e @ (DoeError::TooFewRuns { .. } | DoeError::AliasedTerm { .. })) => {
                notes.push(format!("{} model not fitted: {e}", order.label()));
                last = Some(e);
            }
            Err(e) => return Err(e),
        }
    }
    Err(last.expect("at least one model order is tried"))
}

/// The analyse stage.
pub fn analyze(sweep: &Sweep, collected: &Collected) -> Result<Analysis, SweepError> {
    let w = sweep.run_width();
    let x: Vec<Vec<f64>> = collected.runs.iter().map(|r| r.factors.clone()).collect();
    let mut responses = Vec::new();
    for (k, r) in sweep.responses().iter().enumerate() {
        let y: Vec<f64> = collected.runs.iter().map(|run| run.responses[k]).collect();
        let result = Dataset::new(collected.factor_names.clone(), x.clone(), r.name.clone(), y).and_then(|mut data| {
            data.source = RESULTS_CSV.to_owned();
            fit(&data, sweep)
        });
        let (report, error) = match result {
            Ok((surface, mut notes)) => {
                if !collected.excluded.is_empty() {
                    let list: Vec<String> = collected.excluded.iter().map(|e| format!("{:0w$}", e.run)).collect();
                    notes.push(format!("{} run(s) left out of the fit: {}", list.len(), list.join(", ")));
                }
                (Some(RsmReport::new(&surface, Vec::new(), notes)), None)
            }
            Err(e) => (None, Some(e.to_string())),
        };
        responses.push(ResponseAnalysis { name: r.name.clone(), expression: r.to_string(), report, error });
    }

    let mut text = String::new();
    let _ = writeln!(
        text,
        "Sweep of '{}': {} design, {} runs, {} complete and fitted, {} left out",
        sweep.system().name,
        sweep.design_name(),
        sweep.len(),
        collected.runs.len(),
        collected.excluded.len()
    );
    for f in sweep.factors() {
        let _ = writeln!(text, "  factor {}: {} (coded -1) to {} (coded +1)", f.name(), f.low, f.high);
    }
    if sweep.responses().is_empty() {
        text.push_str("\nNo responses given (--response NAME=FUNC(SIGNAL[, T0, T1])): nothing to fit.\n");
    }
    for a in &responses {
        let _ = writeln!(text, "\n=== Response {} ===", a.expression);
        match (&a.report, &a.error) {
            (Some(rep), _) => text.push_str(&rep.to_text()),
            (None, Some(e)) => {
                let _ = writeln!(text, "No response surface: {e}");
            }
            (None, None) => {}
        }
    }
    if !collected.excluded.is_empty() {
        text.push_str("\nRuns left out:\n");
        for e in &collected.excluded {
            let at: Vec<String> =
                collected.factor_names.iter().zip(&e.factors).map(|(n, v)| format!("{n} = {v}")).collect();
            let _ = writeln!(text, "  run {:0w$} ({}): {}", e.run, at.join(", "), e.reason);
        }
    }
    let analysis = Analysis {
        system: sweep.system().name.clone(),
        design: sweep.design_name().to_owned(),
        runs: sweep.len(),
        fitted_runs: collected.runs.len(),
        responses,
        excluded: collected.excluded.clone(),
        text,
    };
    spec::write_atomically(&sweep.out().join(ANOVA_TXT), &analysis.text)?;
    let mut json = serde_json::to_string_pretty(&analysis).map_err(DoeError::from)?;
    json.push('\n');
    spec::write_atomically(&sweep.out().join(ANOVA_JSON), &json)?;
    Ok(analysis)
}
