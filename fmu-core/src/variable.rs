//! The variable table of a unit: one source of truth for name, value reference, causality,
//! variability, initial, start, unit and description (FMI 2.0 §2.2.7).
//!
//! The modelDescription.xml, the setter/getter checks of the C ABI and the host's view of an FMU
//! are all derived from this table.

use serde::{Deserialize, Serialize};

use crate::units::UnitName;

/// FMI causality of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Causality {
    /// Set by the user before (fixed) or during (tunable) the run.
    Parameter,
    /// Computed from parameters during initialization.
    CalculatedParameter,
    /// Set by the master at every communication point.
    Input,
    /// Computed by the unit and read by the master.
    Output,
    /// Internal value, readable for debugging.
    Local,
    /// The independent variable (time).
    Independent,
}

/// FMI variability of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Variability {
    /// Never changes.
    Constant,
    /// Set before initialization, then fixed.
    Fixed,
    /// Changes only at event instants (parameters set between steps).
    Tunable,
    /// Changes only at event instants.
    Discrete,
    /// May change at any time.
    Continuous,
}

/// FMI `initial` attribute.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Initial {
    /// The start value is the initial value.
    Exact,
    /// The start value is a guess.
    Approx,
    /// Computed during initialization.
    Calculated,
}

impl Causality {
    /// The name used in modelDescription.xml.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Parameter => "parameter",
            Self::CalculatedParameter => "calculatedParameter",
            Self::Input => "input",
            Self::Output => "output",
            Self::Local => "local",
            Self::Independent => "independent",
        }
    }
}

impl Variability {
    /// The name used in modelDescription.xml.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Constant => "constant",
            Self::Fixed => "fixed",
            Self::Tunable => "tunable",
            Self::Discrete => "discrete",
            Self::Continuous => "continuous",
        }
    }
}

impl Initial {
    /// The name used in modelDescription.xml.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Exact => "exact",
            Self::Approx => "approx",
            Self::Calculated => "calculated",
        }
    }
}

/// One real-valued scalar variable of a unit.
#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    /// Structured name, e.g. `roller.force.z`.
    pub name: String,
    /// Value reference (the unit's table assigns them 1, 2, 3, … in order).
    pub vr: u32,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// `initial` attribute, where the standard allows one.
    pub initial: Option<Initial>,
    /// Start value (required for inputs and parameters, forbidden for calculated outputs).
    pub start: Option<f64>,
    /// SI unit, or `None` for dimensionless.
    pub unit: Option<UnitName>,
    /// Smallest allowed value.
    pub min: Option<f64>,
    /// Largest allowed value.
    pub max: Option<f64>,
    /// One-line description.
    pub description: String,
}

impl Variable {
    /// A continuous input with its start value.
    pub fn input(name: impl Into<String>, start: f64, unit: Option<UnitName>, description: impl Into<String>) -> Self {
        Self {
            name: name.into(),
            vr: 0,
            causality: Causality::Input,
            variability: Variability::Continuous,
            initial: None,
            start: Some(start),
            unit,
            min: None,
            max: None,
            description: description.into(),
        }
    }

    /// A continuous output computed by the unit (initial = calculated, no start value).
    pub fn output(name: impl Into<String>, unit: Option<UnitName>, description: impl Into<String>) -> Self {
        Self {
            name: name.into(),
            vr: 0,
            causality: Causality::Output,
            variability: Variability::Continuous,
            initial: Some(Initial::Calculated),
            start: None,
            unit,
            min: None,
            max: None,
            description: description.into(),
        }
    }

    /// A fixed parameter (set before initialization) with its default value.
    pub fn parameter(
        name: impl Into<String>,
        start: f64,
        unit: Option<UnitName>,
        description: impl Into<String>,
    ) -> Self {
        Self {
            name: name.into(),
            vr: 0,
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Exact),
            start: Some(start),
            unit,
            min: None,
            max: None,
            description: description.into(),
        }
    }

    /// Sets the allowed range `[min, max]` (either may be infinite for no bound).
    #[must_use]
    pub fn range(mut self, min: f64, max: f64) -> Self {
        self.min = min.is_finite().then_some(min);
        self.max = max.is_finite().then_some(max);
        self
    }

    /// Makes a parameter tunable (settable between steps).
    #[must_use]
    pub fn tunable(mut self) -> Self {
        self.variability = Variability::Tunable;
        self
    }

    /// Checks a value against finiteness and the declared range, naming the variable.
    pub fn check_value(&self, value: f64) -> Result<(), String> {
        if !value.is_finite() {
            return Err(format!("variable '{}' (vr {}): value {value} is not finite", self.name, self.vr));
        }
        if let Some(min) = self.min {
            if value < min {
                return Err(format!(
                    "variable '{}' (vr {}): value {value} is below its minimum {min}",
                    self.name, self.vr
                ));
            }
        }
        if let Some(max) = self.max {
            if value > max {
                return Err(format!(
                    "variable '{}' (vr {}): value {value} is above its maximum {max}",
                    self.name, self.vr
                ));
            }
        }
        Ok(())
    }
}

/// Error in the construction of a variable table.
#[derive(Debug, thiserror::Error, PartialEq)]
#[non_exhaustive]
pub enum TableError {
    /// Two variables share a name.
    #[error("variable name '{0}' is used twice")]
    DuplicateName(String),
    /// A variable breaks the FMI 2.0 rules on causality, variability, initial and start.
    #[error("variable '{name}': {problem}")]
    Illegal {
        /// Variable name.
        name: String,
        /// What is wrong.
        problem: String,
    },
}

/// The ordered table of a unit's variables; value reference `k` is the `k`-th variable (1-based),
/// so a value reference is also the variable's index in modelDescription.xml.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct VariableTable {
    vars: Vec<Variable>,
}

impl VariableTable {
    /// Builds a table, assigning value references 1, 2, 3, … in the given order, and checks it
    /// against the FMI 2.0 rules.
    pub fn new(vars: Vec<Variable>) -> Result<Self, TableError> {
        let mut vars = vars;
        let mut names = std::collections::BTreeSet::new();
        for (k, v) in vars.iter_mut().enumerate() {
            v.vr = u32::try_from(k + 1).expect("fewer than 2^32 variables");
            if !names.insert(v.name.clone()) {
                return Err(TableError::DuplicateName(v.name.clone()));
            }
            check_combination(v).map_err(|problem| TableError::Illegal { name: v.name.clone(), problem })?;
        }
        Ok(Self { vars })
    }

    /// All variables in value-reference order.
    pub fn iter(&self) -> impl Iterator<Item = &Variable> {
        self.vars.iter()
    }

    /// Number of variables.
    pub fn len(&self) -> usize {
        self.vars.len()
    }

    /// True when there are no variables.
    pub fn is_empty(&self) -> bool {
        self.vars.is_empty()
    }

    /// The variable with value reference `vr`.
    pub fn by_vr(&self, vr: u32) -> Option<&Variable> {
        (vr as usize).checked_sub(1).and_then(|k| self.vars.get(k))
    }

    /// The variable with the given name.
    pub fn by_name(&self, name: &str) -> Option<&Variable> {
        self.vars.iter().find(|v| v.name == name)
    }
}

fn check_combination(v: &Variable) -> Result<(), String> {
    use Causality as C;
    use Variability as V;
    match (v.causality, v.variability) {
        (C::Parameter | C::CalculatedParameter, V::Fixed | V::Tunable) => {}
        (C::Input | C::Output | C::Local, V::Continuous | V::Discrete | V::Fixed | V::Tunable | V::Constant) => {}
        (C::Independent, V::Continuous) => {}
        (c, var) => return Err(format!("causality {} with variability {} is not allowed", c.as_str(), var.as_str())),
    }
    match v.causality {
        C::Parameter => {
            if v.initial != Some(Initial::Exact) || v.start.is_none() {
                return Err("a parameter needs initial=exact and a start value".into());
            }
        }
        C::Input => {
            if v.initial.is_some() || v.start.is_none() {
                return Err("an input has no initial attribute and needs a start value".into());
            }
        }
        C::Output | C::Local | C::CalculatedParameter => match v.initial {
            Some(Initial::Calculated) if v.start.is_some() => {
                return Err("a calculated variable must not have a start value".into())
            }
            Some(Initial::Exact | Initial::Approx) if v.start.is_none() => {
                return Err("initial exact/approx needs a start value".into())
            }
            None => return Err("initial must be given".into()),
            _ => {}
        },
        C::Independent => {
            if v.start.is_some() || v.initial.is_some() {
                return Err("the independent variable has neither start nor initial".into());
            }
        }
    }
    if let Some(s) = v.start {
        if !s.is_finite() {
            return Err(format!("start value {s} is not finite"));
        }
        if v.min.is_some_and(|m| s < m) || v.max.is_some_and(|m| s > m) {
            return Err(format!("start value {s} lies outside [{:?}, {:?}]", v.min, v.max));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn value_references_follow_order_and_names_are_unique() {
        let t = VariableTable::new(vec![Variable::input("a", 0.0, None, ""), Variable::output("b", None, "")]).unwrap();
        assert_eq!(t.by_name("b").unwrap().vr, 2);
        assert_eq!(t.by_vr(1).unwrap().name, "a");
        assert!(t.by_vr(0).is_none());
        let dup = VariableTable::new(vec![Variable::output("b", None, ""), Variable::output("b", None, "")]);
        assert_eq!(dup, Err(TableError::DuplicateName("b".into())));
    }

    #[test]
    fn illegal_combinations_are_refused() {
        let mut v = Variable::output("x", None, "");
        v.start = Some(1.0);
        assert!(VariableTable::new(vec![v]).is_err());
        let p = Variable::parameter("k", -1.0, None, "").range(0.0, f64::INFINITY);
        assert!(VariableTable::new(vec![p]).is_err());
    }

    #[test]
    fn check_value_names_the_variable() {
        let t = VariableTable::new(vec![Variable::parameter("k", 1.0, None, "").range(0.0, 10.0)]).unwrap();
        let v = t.by_vr(1).unwrap();
        assert!(v.check_value(f64::NAN).unwrap_err().contains("'k'"));
        assert!(v.check_value(11.0).unwrap_err().contains("maximum"));
        assert!(v.check_value(5.0).is_ok());
    }
}
