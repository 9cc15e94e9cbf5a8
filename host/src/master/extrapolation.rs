//! Input extrapolation: the input function u(t+τ) = u + u̇·τ a receiver gets over a step from t,
//! made from what the master knows of the source output — its committed values at the previous
//! communication point and at t, and its newest value (at t + h when the source has already
//! stepped, as in Gauss–Seidel).
//!
//! - Constant (zero-order hold): u = the newest value, u̇ = 0. First order in h.
//! - Linear: u̇ from the last two exchanged values, set with fmi2SetRealInputDerivatives. From a
//!   source still at t this extrapolates the line through y(t_prev), y(t); from a source already
//!   at t + h it interpolates the line through y(t), y(t + h) (u = y(t)). Second order in h.
//!
//! FMI 2.0 sets an input once per step; a receiver that does not declare canInterpolateInputs
//! cannot follow a line, so it gets the constant rule (the newest value), and the run reports
//! those inputs ([`super::World::held_inputs`]).

use serde::{Deserialize, Serialize};

/// How inputs are extrapolated over a step.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Extrapolation {
    /// Zero-order hold.
    #[default]
    Constant,
    /// First-order (linear) extrapolation through input derivatives.
    Linear,
}

impl Extrapolation {
    /// The name as written in a system file.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Constant => "constant",
            Self::Linear => "linear",
        }
    }

    /// The order q of the interface error estimate (∝ h^q).
    pub fn estimate_order(self) -> u32 {
        match self {
            Self::Constant => 1,
            Self::Linear => 2,
        }
    }

    /// The input function for a receiver about to step.
    pub fn input(self, s: &SourceView, interpolates: bool) -> InputValue {
        match self {
            Self::Constant => InputValue::held(s.current),
            Self::Linear if !interpolates => InputValue::held(s.current),
            Self::Linear => {
                if let Some(h) = s.ahead.filter(|h| *h > 0.0) {
                    // The source is ahead (Gauss–Seidel): the line through y(t) and y(t + h).
                    InputValue::line(s.start, (s.current - s.start) / h)
                } else if let Some((tp, vp)) = s.prev.filter(|(tp, _)| s.start_time > *tp) {
                    InputValue::line(s.current, (s.current - vp) / (s.start_time - tp))
                } else {
                    // No history yet (the first step): hold, but say so with a zero slope.
                    InputValue::line(s.current, 0.0)
                }
            }
        }
    }
}

impl std::str::FromStr for Extrapolation {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "constant" => Ok(Self::Constant),
            "linear" => Ok(Self::Linear),
            _ => Err(format!("unknown extrapolation '{s}' (expected \"constant\" or \"linear\")")),
        }
    }
}

/// What the master knows of one output of a source member.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SourceView {
    /// The newest observed value.
    pub current: f64,
    /// The step \[s\] the source has already taken from the start of the current step, if it
    /// has (its newest value is then at the end of that step).
    pub ahead: Option<f64>,
    /// The committed value at the start of the current step.
    pub start: f64,
    /// Its time \[s\].
    pub start_time: f64,
    /// The committed (time \[s\], value) at the communication point before, if any.
    pub prev: Option<(f64, f64)>,
}

/// An input function over a step: `value` at its start, `derivative` (per second) if the
/// receiver is to follow a line.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InputValue {
    /// The value at the start of the step.
    pub value: f64,
    /// Its first time derivative, set with fmi2SetRealInputDerivatives.
    pub derivative: Option<f64>,
}

impl InputValue {
    /// A value held over the step.
    pub fn held(value: f64) -> Self {
        Self { value, derivative: None }
    }

    /// A line: `value` at the start, slope `derivative`.
    pub fn line(value: f64, derivative: f64) -> Self {
        Self { value, derivative: Some(if derivative.is_finite() { derivative } else { 0.0 }) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rules() {
        let behind = SourceView { current: 3.0, ahead: None, start: 3.0, start_time: 1.0, prev: Some((0.5, 2.0)) };
        assert_eq!(Extrapolation::Constant.input(&behind, true), InputValue::held(3.0));
        assert_eq!(Extrapolation::Linear.input(&behind, true), InputValue::line(3.0, 2.0));
        assert_eq!(Extrapolation::Linear.input(&behind, false), InputValue::held(3.0));
        let ahead = SourceView { current: 5.0, ahead: Some(0.5), ..behind };
        assert_eq!(Extrapolation::Constant.input(&ahead, true), InputValue::held(5.0));
        assert_eq!(Extrapolation::Linear.input(&ahead, true), InputValue::line(3.0, 4.0));
        let first = SourceView { prev: None, ..behind };
        assert_eq!(Extrapolation::Linear.input(&first, true), InputValue::line(3.0, 0.0));
    }
}
