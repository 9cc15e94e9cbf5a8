//! Parameter overrides from the command line: `--set component.parameter=value`, for example
//! `--set mbd.roller_spring.stiffness=16700` (the component is the part before the first '.').

use std::fmt;
use std::str::FromStr;

/// One `component.parameter=value`.
#[derive(Clone, Debug, PartialEq)]
pub struct Override {
    /// Component name.
    pub component: String,
    /// Parameter name inside the component (may itself contain dots).
    pub parameter: String,
    /// The value.
    pub value: f64,
}

/// Why an override does not parse.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum OverrideError {
    /// No '='.
    #[error("--set '{0}': expected component.parameter=value (no '=' found)")]
    NoEquals(String),
    /// No '.' before the '=', or an empty component or parameter name.
    #[error("--set '{0}': expected component.parameter=value (the name must be component.parameter, e.g. mbd.roller_spring.stiffness)")]
    NoComponent(String),
    /// The value is not a finite number.
    #[error("--set '{text}': the value '{value}' is not a finite number")]
    BadValue {
        /// The whole argument.
        text: String,
        /// The value part.
        value: String,
    },
}

impl FromStr for Override {
    type Err = OverrideError;

    fn from_str(s: &str) -> Result<Self, OverrideError> {
        let (name, value) = s.split_once('=').ok_or_else(|| OverrideError::NoEquals(s.to_owned()))?;
        let (component, parameter) =
            name.trim().split_once('.').ok_or_else(|| OverrideError::NoComponent(s.to_owned()))?;
        if component.is_empty() || parameter.is_empty() {
            return Err(OverrideError::NoComponent(s.to_owned()));
        }
        let v: f64 = value
            .trim()
            .parse()
            .map_err(|_| OverrideError::BadValue { text: s.to_owned(), value: value.to_owned() })?;
        if !v.is_finite() {
            return Err(OverrideError::BadValue { text: s.to_owned(), value: value.to_owned() });
        }
        Ok(Self { component: component.to_owned(), parameter: parameter.to_owned(), value: v })
    }
}

impl fmt::Display for Override {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}.{}={}", self.component, self.parameter, self.value)
    }
}
