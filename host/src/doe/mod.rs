//! Design of experiments and response-surface methodology for seeding-machinery studies, as the
//! seed papers do them in Design-Expert: designs in coded and natural units ([`design`]), CSV
//! data ([`table`]), polynomial terms ([`terms`]), least-squares fits with the ANOVA table,
//! fit statistics, elimination and intervals ([`rsm`]), single-response and Derringer–Suich
//! desirability optimisation ([`optimize`]) and the report behind `seedsim rsm` ([`report`]).
//!
//! ```no_run
//! use std::path::Path;
//! let text = host::doe::rsm_cli(
//!     Path::new("001_T6_CCD_design_results.csv"),
//!     &["H".to_string(), "V".to_string()],
//!     "B",
//!     false,
//! )?;
//! println!("{text}");
//! # Ok::<(), host::doe::DoeError>(())
//! ```

pub mod design;
pub mod error;
pub mod optimize;
pub mod report;
pub mod rsm;
pub mod table;
pub mod terms;

use std::path::Path;

pub use design::{rotatable_alpha, Alpha, Design, DesignKind, Factor};
pub use error::DoeError;
pub use optimize::{
    maximize_in_box, optimize_desirability, optimize_response, Criterion, Goal, GoalValue, Optimum, SearchOptions,
};
pub use report::RsmReport;
pub use rsm::{
    Anova, AnovaRow, Coefficient, EliminatedTerm, FitStatistics, NaturalCoefficient, Prediction, ResponseSurface,
    SumOfSquares,
};
pub use table::{Dataset, Table};
pub use terms::{ModelOrder, Term};

/// Options of [`rsm_analyze`].
#[derive(Clone, Debug, PartialEq)]
pub struct RsmOptions {
    /// The model; `None` fits the highest of quadratic, 2FI, linear that the data can estimate.
    pub model: Option<ModelOrder>,
    /// Sums of squares for the term rows.
    pub sum_of_squares: SumOfSquares,
    /// Backward elimination: drop terms with p above this value.
    pub eliminate: Option<f64>,
    /// Keep the model hierarchical during elimination.
    pub hierarchy: bool,
}

impl Default for RsmOptions {
    fn default() -> Self {
        Self { model: None, sum_of_squares: SumOfSquares::Partial, eliminate: None, hierarchy: true }
    }
}

/// Reads `data`, fits the response surface of `response` on `factors` and returns the report.
/// Factor and response names are CSV columns: exact headers, a unique `_`-separated token of a
/// header (`H` for `protrusion_height_H_mm`), or `NAME=COLUMN`; entries may also be
/// comma-separated lists (`"H,V"`). The coding (coded ±1) is inferred from the runs with
/// [`Dataset::infer_factors`].
pub fn rsm_analyze(
    data: &Path,
    factors: &[String],
    response: &str,
    options: &RsmOptions,
) -> Result<RsmReport, DoeError> {
    let table = Table::read(data)?;
    let specs: Vec<&str> = factors.iter().flat_map(|f| f.split(',')).map(str::trim).filter(|s| !s.is_empty()).collect();
    let dataset = table.dataset(&specs, response)?;
    let coding = dataset.infer_factors()?;
    let mut notes = Vec::new();
    let surface = match options.model {
        Some(order) => ResponseSurface::fit_order(&dataset, &coding, order, options.sum_of_squares)?,
        None => {
            let mut last = None;
            let mut found = None;
            for order in [ModelOrder::Quadratic, ModelOrder::TwoFactorInteraction, ModelOrder::Linear] {
                match ResponseSurface::fit_order(&dataset, &coding, order, options.sum_of_squares) {
                    Ok(s) => {
                        found = Some(s);
                        break;
                    }
                    Err(e @ (DoeError::TooFewRuns { .. } | DoeError::AliasedTerm { .. })) => {
                        notes.push(format!("{} model not fitted: {e}", order.label()));
                        last = Some(e);
                    }
                    Err(e) => return Err(e),
                }
            }
            match (found, last) {
                (Some(s), _) => s,
                (None, Some(e)) => return Err(e),
                (None, None) => unreachable!("at least one model order is tried"),
            }
        }
    };
    let (surface, eliminated) = match options.eliminate {
        Some(alpha) => surface.eliminate(alpha, options.hierarchy)?,
        None => (surface, Vec::new()),
    };
    Ok(RsmReport::new(&surface, eliminated, notes))
}

/// The `seedsim rsm --data F.csv --factors H,V --response B [--json]` command: the report of
/// [`rsm_analyze`] with default options, as aligned text or as JSON.
pub fn rsm_cli(data: &Path, factors: &[String], response: &str, json: bool) -> Result<String, DoeError> {
    let report = rsm_analyze(data, factors, response, &RsmOptions::default())?;
    if json {
        report.to_json()
    } else {
        Ok(report.to_text())
    }
}
