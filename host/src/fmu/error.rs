//! The errors of the FMU importer: opening an archive, loading its binary, and every FMI call
//! of a slave that did not succeed. Each names the file or the FMU instance and the problem.

use std::fmt;
use std::path::PathBuf;

use fmu_core::types::fmi2Status;

/// A message an FMU sent to the logger callback.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LogMessage {
    /// Instance name the FMU reported.
    pub instance: String,
    /// Status the FMU gave the message (an out-of-range status is kept as Fatal).
    pub status: fmi2Status,
    /// Log category, e.g. `logStatusError`.
    pub category: String,
    /// The formatted text.
    pub text: String,
}

impl fmt::Display for LogMessage {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "[{}] {}", status_name(self.status), self.text)
    }
}

/// The name of a status as the standard writes it (`fmi2OK`, `fmi2Warning`, …).
pub fn status_name(s: fmi2Status) -> &'static str {
    match s {
        fmi2Status::fmi2OK => "fmi2OK",
        fmi2Status::fmi2Warning => "fmi2Warning",
        fmi2Status::fmi2Discard => "fmi2Discard",
        fmi2Status::fmi2Error => "fmi2Error",
        fmi2Status::fmi2Fatal => "fmi2Fatal",
        fmi2Status::fmi2Pending => "fmi2Pending",
    }
}

/// An FMI function that returned Discard, Error, Fatal or Pending.
#[derive(Clone, Debug, PartialEq)]
pub struct CallError {
    /// Instance name of the slave (the component name in a system).
    pub instance: String,
    /// Model identifier of the FMU.
    pub model: String,
    /// The FMI function, e.g. `fmi2DoStep`.
    pub call: &'static str,
    /// Simulation time of the call \[s\] (the current communication point), where defined.
    pub time: Option<f64>,
    /// The status returned.
    pub status: fmi2Status,
    /// What the FMU logged during the call (or its last problems if it logged nothing then).
    pub messages: Vec<LogMessage>,
}

impl fmt::Display for CallError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} ({}): {}", self.instance, self.model, self.call)?;
        if let Some(t) = self.time {
            write!(f, " at t = {t} s")?;
        }
        write!(f, " returned {}", status_name(self.status))?;
        if self.messages.is_empty() {
            write!(f, " (the FMU logged nothing; some FMUs log only when instantiated with loggingOn)")
        } else {
            write!(f, "; the FMU logged: ")?;
            for (k, m) in self.messages.iter().enumerate() {
                if k > 0 {
                    write!(f, " | ")?;
                }
                write!(f, "{m}")?;
            }
            Ok(())
        }
    }
}

/// Everything that can go wrong opening an FMU or calling it.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum FmuError {
    /// A file could not be read or written.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// The file is not a zip archive (or a damaged one).
    #[error("{path}: not an FMU: the file is not a zip archive ({message})")]
    NotZip {
        /// The file.
        path: PathBuf,
        /// What the zip reader said.
        message: String,
    },
    /// An archive entry that could escape the extraction folder, or uses backslashes.
    #[error("{path}: refusing zip entry '{entry}': {why}")]
    UnsafeEntry {
        /// The file.
        path: PathBuf,
        /// The entry name.
        entry: String,
        /// Why it is refused.
        why: &'static str,
    },
    /// No `modelDescription.xml` at the root of the archive.
    #[error("{path}: not an FMU: the archive has no modelDescription.xml at its root")]
    MissingModelDescription {
        /// The file.
        path: PathBuf,
    },
    /// `modelDescription.xml` is not UTF-8 text.
    #[error("{path}: modelDescription.xml is not UTF-8 text")]
    NotText {
        /// The file.
        path: PathBuf,
    },
    /// The description breaks the schema, has the wrong version, or is not co-simulation.
    #[error("{path}: {source}")]
    ModelDescription {
        /// The file.
        path: PathBuf,
        /// The parser's finding.
        source: fmu_core::md::MdError,
    },
    /// No binary for this platform.
    #[error("{path}: no binary for linux64: expected {expected} in the archive{}", found_list(.found))]
    MissingBinary {
        /// The file.
        path: PathBuf,
        /// The entry looked for.
        expected: String,
        /// The binaries the archive does have.
        found: Vec<String>,
    },
    /// The shared library could not be loaded.
    #[error("{path}: cannot load {library}: {message}")]
    Load {
        /// The FMU file.
        path: PathBuf,
        /// The library inside it.
        library: String,
        /// The loader's message.
        message: String,
    },
    /// A required FMI function is not exported by the binary.
    #[error("{path}: {library} does not export {symbol}, which every FMI 2.0 co-simulation FMU must provide")]
    MissingSymbol {
        /// The FMU file.
        path: PathBuf,
        /// The library inside it.
        library: String,
        /// The missing function.
        symbol: String,
    },
    /// fmi2Instantiate returned NULL.
    #[error("{path}: fmi2Instantiate of '{instance}' returned NULL{}", logged(.messages))]
    Instantiate {
        /// The FMU file.
        path: PathBuf,
        /// The instance name asked for.
        instance: String,
        /// What the FMU logged.
        messages: Vec<LogMessage>,
    },
    /// An FMI call failed.
    #[error("{0}")]
    Call(Box<CallError>),
    /// A variable name that the FMU does not have.
    #[error("{instance}: no variable named '{name}'{}", close_names(.close))]
    UnknownVariable {
        /// The instance.
        instance: String,
        /// The name asked for.
        name: String,
        /// Names that are close to it.
        close: Vec<String>,
    },
    /// A by-name access to a variable of a type the host does not handle there.
    #[error("{instance}: variable '{name}' is of type {type_name}; only Real variables can be read or set by name")]
    NotReal {
        /// The instance.
        instance: String,
        /// The variable.
        name: String,
        /// Its type.
        type_name: &'static str,
    },
    /// A by-name set of a variable whose causality or variability forbids it.
    #[error("{instance}: variable '{name}' cannot be set: {why}")]
    NotSettable {
        /// The instance.
        instance: String,
        /// The variable.
        name: String,
        /// Why.
        why: String,
    },
    /// A call the FMU's capability flags rule out.
    #[error("{instance}: {call} is not available: the FMU declares {flag}=\"false\"")]
    Unsupported {
        /// The instance.
        instance: String,
        /// The call.
        call: &'static str,
        /// The capability flag in modelDescription.xml.
        flag: &'static str,
    },
    /// A call the FMI 2.0 calling sequence forbids at this point (checked by the host before
    /// calling the FMU).
    #[error("{instance}: {call} is not allowed now: {why}")]
    Sequence {
        /// The instance.
        instance: String,
        /// The call.
        call: &'static str,
        /// The rule.
        why: String,
    },
    /// Slices of different lengths passed to a vectorized call.
    #[error("{instance}: {call}: {what}")]
    Argument {
        /// The instance.
        instance: String,
        /// The call.
        call: &'static str,
        /// What is wrong.
        what: String,
    },
}

fn found_list(found: &[String]) -> String {
    if found.is_empty() {
        " (it has no binaries at all)".to_owned()
    } else {
        format!(" (it has: {})", found.join(", "))
    }
}

fn logged(messages: &[LogMessage]) -> String {
    if messages.is_empty() {
        "; the FMU logged nothing".to_owned()
    } else {
        let m: Vec<String> = messages.iter().map(ToString::to_string).collect();
        format!("; the FMU logged: {}", m.join(" | "))
    }
}

fn close_names(close: &[String]) -> String {
    if close.is_empty() {
        String::new()
    } else {
        format!("; close names: {}", close.join(", "))
    }
}

impl FmuError {
    /// The failed call, if this is one.
    pub fn call_error(&self) -> Option<&CallError> {
        match self {
            Self::Call(c) => Some(c),
            _ => None,
        }
    }
}
