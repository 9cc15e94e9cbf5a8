//! The `Unit` trait: what a physics crate implements to become an FMI 2.0 co-simulation unit.
//!
//! fmu-core does all of the standard around it (state machine, argument and value checks,
//! logging, panic catching, FMU-state handling); a unit only maps its variable table onto its
//! model. A unit never sees a wrong-state call, an unknown value reference, a non-finite value,
//! a value outside a variable's declared `[min, max]`, or a set on a variable whose causality
//! forbids it: fmu-core refuses those first, naming the call and the variable.

use std::path::Path;

use crate::md::UnitInfo;
use crate::variable::VariableTable;

/// An error a unit reports; fmu-core maps it to an FMI status and sends the message to the
/// master's logger.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum UnitError {
    /// The call failed; the instance goes to the error state (fmi2Error).
    #[error("{0}")]
    Error(String),
    /// A step could not be completed but the instance is intact (fmi2Discard): the master may
    /// restore a saved state and retry with a smaller step.
    #[error("{0}")]
    Discard(String),
    /// The unit is corrupted (fmi2Fatal).
    #[error("{0}")]
    Fatal(String),
}

impl UnitError {
    /// Shorthand for [`UnitError::Error`] from anything displayable.
    pub fn error(e: impl std::fmt::Display) -> Self {
        Self::Error(e.to_string())
    }
}

/// A model behind the FMI 2.0 co-simulation interface.
///
/// Call order as fmu-core guarantees it: [`Unit::load`] at fmi2Instantiate (and again at
/// fmi2Reset); any number of [`Unit::set_real`] on parameters and inputs; [`Unit::setup`] at
/// fmi2EnterInitializationMode; more sets; [`Unit::initialize`] at fmi2ExitInitializationMode;
/// then [`Unit::do_step`], sets of inputs and tunable parameters, and gets, in any order.
/// [`Unit::get_real`] may be called from initialization mode on.
pub trait Unit: Sized + 'static {
    /// Identity and capabilities. The model identifier must equal the shared library name.
    fn info() -> UnitInfo;

    /// Reads the unit's configuration from the FMU's `resources/` directory and builds the
    /// unit, uninitialized, with every variable at its start value. Errors name the file and
    /// the field.
    fn load(resources: &Path) -> Result<Self, UnitError>;

    /// The variable table; must be the same for the same resources (it is the source of the
    /// modelDescription.xml and its GUID).
    fn variables(&self) -> &VariableTable;

    /// Sets a real variable (parameter or input). The value is finite and in range.
    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), UnitError>;

    /// Reads a real variable.
    fn get_real(&mut self, vr: u32) -> Result<f64, UnitError>;

    /// Receives the `order`-th time derivative of a real input, valid until the next step.
    /// Only called when [`UnitInfo::can_interpolate_inputs`] is true.
    fn set_real_input_derivative(&mut self, vr: u32, order: i32, value: f64) -> Result<(), UnitError> {
        let _ = (vr, order, value);
        Err(UnitError::Error("this unit does not interpolate inputs".into()))
    }

    /// The experiment's start time [s] and optional stop time [s], at
    /// fmi2EnterInitializationMode.
    fn setup(&mut self, start_time: f64, stop_time: Option<f64>) -> Result<(), UnitError> {
        let _ = (start_time, stop_time);
        Ok(())
    }

    /// Builds the initial state from the parameters and inputs set so far
    /// (fmi2ExitInitializationMode).
    fn initialize(&mut self) -> Result<(), UnitError>;

    /// Advances from `t` to `t + h` [s], inputs held (or extrapolated) over the step.
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), UnitError>;

    /// Serializes the complete mutable state, so that [`Unit::restore_state`] followed by the
    /// same calls continues bit-identically.
    fn save_state(&self) -> Result<Vec<u8>, UnitError>;

    /// Restores a state produced by [`Unit::save_state`] of an instance with the same
    /// resources.
    fn restore_state(&mut self, bytes: &[u8]) -> Result<(), UnitError>;
}
