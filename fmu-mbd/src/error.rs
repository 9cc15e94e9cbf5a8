//! The typed errors of the multibody unit. Every variant names the model entry (body, marker,
//! joint, element, parameter) and the field it concerns, or the time at which a step failed.

use std::path::PathBuf;

/// An error of model reading, assembly or integration.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum MbdError {
    /// The model file could not be read; names the file.
    #[error("cannot read model file {}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// What the operating system said.
        #[source]
        source: std::io::Error,
    },
    /// An error inside a model file; names the file, then the error.
    #[error("model file {}: {source}", path.display())]
    File {
        /// The file.
        path: PathBuf,
        /// The error in it.
        #[source]
        source: Box<MbdError>,
    },
    /// The text is not valid TOML, or a top-level key is unknown.
    #[error("model TOML: {0}")]
    Toml(String),
    /// An entry does not match its schema (unknown field, wrong type, missing field).
    #[error("{entry}: {problem}")]
    Schema {
        /// The entry, e.g. `body 'arm'` or `joint #2`.
        entry: String,
        /// What the TOML reader said.
        problem: String,
    },
    /// A field of an entry has an invalid value or names something that does not exist.
    #[error("{entry}: `{field}`: {problem}")]
    Entry {
        /// The entry, e.g. `spring_damper 'downforce'`.
        entry: String,
        /// The field, e.g. `stiffness`.
        field: String,
        /// What is wrong.
        problem: String,
    },
    /// The initial assembly could not satisfy the constraints from the given poses.
    #[error("initial assembly failed after {iterations} iterations: {row} is violated by {residual:.3e} (m or rad); check that the mechanism can be assembled near the given poses")]
    NotAssemblable {
        /// The constraint row with the largest violation, e.g. `joint 'hinge': point y`.
        row: String,
        /// Its violation [m or rad].
        residual: f64,
        /// Iterations done.
        iterations: usize,
    },
    /// The Newton iteration of an integration step did not converge.
    #[error("Newton iteration did not converge at t = {time} s after {iterations} iterations: residual {residual:.3e} (force [N] or constraint [m]); reduce dt_max or check the model")]
    NewtonFailed {
        /// Time at the end of the failed sub-step [s].
        time: f64,
        /// Largest residual left [N or m].
        residual: f64,
        /// Iterations done.
        iterations: usize,
    },
    /// A linear system could not be solved.
    #[error("singular {what} at t = {time} s")]
    Singular {
        /// Which system.
        what: String,
        /// Time [s].
        time: f64,
    },
    /// A value passed through the API is invalid (not finite, out of range, bad index).
    #[error("{what}: {problem}")]
    Input {
        /// What was passed, e.g. `set_external_load(body 2).force`.
        what: String,
        /// What is wrong.
        problem: String,
    },
    /// No parameter of that name.
    #[error("unknown parameter `{0}` (see Model::param_names)")]
    UnknownParam(String),
    /// A saved state does not fit this system.
    #[error("cannot restore state: {0}")]
    State(String),
}

impl MbdError {
    pub(crate) fn entry(entry: impl Into<String>, field: impl Into<String>, problem: impl Into<String>) -> Self {
        Self::Entry { entry: entry.into(), field: field.into(), problem: problem.into() }
    }

    pub(crate) fn input(what: impl Into<String>, problem: impl Into<String>) -> Self {
        Self::Input { what: what.into(), problem: problem.into() }
    }
}
