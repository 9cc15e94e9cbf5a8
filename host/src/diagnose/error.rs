//! The errors of the diagnosis: each names the file, the row or entry and the problem.

use std::path::PathBuf;

/// An error of `seedsim diagnose` and its library.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum DiagnoseError {
    /// The effect catalog is unreadable or inconsistent.
    #[error("{path}: {message}")]
    Catalog {
        /// The catalog file.
        path: PathBuf,
        /// The entry and what is wrong with it.
        message: String,
    },
    /// The measurements file is unreadable or inconsistent.
    #[error("{path}{}: {message}", location(*.line, .column.as_deref()))]
    Measured {
        /// The CSV file.
        path: PathBuf,
        /// The line (1 = the header), when one is concerned.
        line: Option<usize>,
        /// The column, when one is concerned.
        column: Option<String>,
        /// What is wrong.
        message: String,
    },
    /// A `--holdout` expression does not parse or names no condition.
    #[error("--holdout '{text}': {message}")]
    Holdout {
        /// The expression.
        text: String,
        /// What is wrong.
        message: String,
    },
    /// The arguments do not make a diagnosis.
    #[error("{0}")]
    Arguments(String),
    /// A simulation could not be run or gave no value.
    #[error("simulation {what}: {message}")]
    Simulation {
        /// Which run (its parameters or cache folder).
        what: String,
        /// Why.
        message: String,
    },
    /// The runs (specs, packing, the system) failed.
    #[error(transparent)]
    Sweep(#[from] crate::sweep::SweepError),
    /// A surrogate could not be fitted.
    #[error("surrogate of effect '{effect}', response '{response}': {message}")]
    Surrogate {
        /// The effect.
        effect: String,
        /// The response.
        response: String,
        /// Why.
        message: String,
    },
    /// A plot could not be drawn.
    #[error(transparent)]
    Plot(#[from] crate::plot::PlotError),
    /// A file could not be read or written.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
}

fn location(line: Option<usize>, column: Option<&str>) -> String {
    match (line, column) {
        (Some(l), Some(c)) => format!(", line {l}, column '{c}'"),
        (Some(l), None) => format!(", line {l}"),
        (None, Some(c)) => format!(", column '{c}'"),
        (None, None) => String::new(),
    }
}

pub(crate) fn io(path: &std::path::Path) -> impl FnOnce(std::io::Error) -> DiagnoseError + '_ {
    move |source| DiagnoseError::Io { path: path.to_owned(), source }
}
