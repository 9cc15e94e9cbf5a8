//! Typed errors of the design-of-experiments module: CSV reading and column lookup, design
//! construction, polynomial terms, model fitting and optimisation. Every message names the file,
//! line, column, factor, term or response concerned and the numbers involved.

use std::path::PathBuf;

/// An error from designing, reading, fitting or optimising an experiment.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum DoeError {
    /// The CSV file could not be opened or read.
    #[error("{}: cannot read: {source}", file.display())]
    Io {
        /// The file.
        file: PathBuf,
        /// The underlying I/O error.
        #[source]
        source: std::io::Error,
    },
    /// The CSV file is malformed (for example a row with the wrong number of cells).
    #[error("{}: malformed CSV: {source}", file.display())]
    Csv {
        /// The file.
        file: PathBuf,
        /// The underlying CSV error.
        #[source]
        source: csv::Error,
    },
    /// The CSV file has a header but no data rows.
    #[error("{}: no data rows below the header", file.display())]
    EmptyTable {
        /// The file.
        file: PathBuf,
    },
    /// A requested column is not in the header.
    #[error("{}: no column `{column}`; available columns: {}", file.display(), available.join(", "))]
    MissingColumn {
        /// The file.
        file: PathBuf,
        /// The column asked for.
        column: String,
        /// The header of the file.
        available: Vec<String>,
    },
    /// A short column name matches more than one header entry.
    #[error("{}: `{column}` matches several columns ({}); name one exactly", file.display(), candidates.join(", "))]
    AmbiguousColumn {
        /// The file.
        file: PathBuf,
        /// The name asked for.
        column: String,
        /// The columns it matches.
        candidates: Vec<String>,
    },
    /// A cell of a factor or response column is not a finite number.
    #[error("{}: line {line}, column `{column}`: `{value}` is not a finite number", file.display())]
    NonNumeric {
        /// The file.
        file: PathBuf,
        /// The 1-based line of the file (the header is line 1).
        line: u64,
        /// The column.
        column: String,
        /// The cell as written.
        value: String,
    },
    /// A factor definition is invalid (bounds not increasing or not finite, empty or repeated
    /// name).
    #[error("factor `{factor}`: {problem}")]
    InvalidFactor {
        /// The factor's name.
        factor: String,
        /// What is wrong.
        problem: String,
    },
    /// A design cannot be built with the given arguments.
    #[error("{design} design: {problem}")]
    InvalidDesign {
        /// The kind of design.
        design: &'static str,
        /// What is wrong.
        problem: String,
    },
    /// The model has too many terms for the number of runs.
    #[error(
        "response `{response}`: the {model} model has {terms} terms, so it needs at least {needed} \
         runs (one more than its terms, to estimate the error); the data have {runs}"
    )]
    TooFewRuns {
        /// The response.
        response: String,
        /// The model (for example "quadratic").
        model: String,
        /// Number of coefficients, intercept included.
        terms: usize,
        /// Number of runs needed.
        needed: usize,
        /// Number of runs available.
        runs: usize,
    },
    /// A term cannot be estimated because the design aliases it with earlier terms.
    #[error(
        "response `{response}`: term `{term}` cannot be estimated from this design (aliased with the terms before it)"
    )]
    AliasedTerm {
        /// The response.
        response: String,
        /// The aliased term.
        term: String,
    },
    /// The response takes the same value in every run, so nothing can be fitted.
    #[error("response `{response}`: every run has the same value {value}; nothing to fit")]
    ConstantResponse {
        /// The response.
        response: String,
        /// Its single value.
        value: f64,
    },
    /// A term could not be parsed or does not fit the factors.
    #[error("term `{term}`: {problem}")]
    InvalidTerm {
        /// The term as written.
        term: String,
        /// What is wrong.
        problem: String,
    },
    /// A point has the wrong number of factor values.
    #[error("{context}: expected {expected} factor values, got {got}")]
    DimensionMismatch {
        /// Where the mismatch was found.
        context: String,
        /// Number of factors.
        expected: usize,
        /// Number of values given.
        got: usize,
    },
    /// An optimisation goal is invalid (limits not increasing, target outside its limits,
    /// weights not positive, responses fitted on different factors).
    #[error("optimisation of `{response}`: {problem}")]
    InvalidGoal {
        /// The response or factor the goal is on.
        response: String,
        /// What is wrong.
        problem: String,
    },
    /// The report could not be serialised to JSON.
    #[error("JSON report: {0}")]
    Json(#[from] serde_json::Error),
}
