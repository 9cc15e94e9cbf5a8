//! The instance state machine of FMI 2.0 co-simulation, as one table of allowed calls per state
//! (FMI 2.0.5 §4.2.4, "state machine of calling sequence from master to slave").
//!
//! Every exported function checks its entry here first; a call outside its states returns
//! fmi2Error and logs the call and the state.

use serde::{Deserialize, Serialize};

/// The states of an instance. `StepInProgress` and `StepCanceled` never occur: these units
/// step synchronously.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum State {
    /// After fmi2Instantiate (and fmi2Reset).
    Instantiated,
    /// Between fmi2EnterInitializationMode and fmi2ExitInitializationMode.
    InitializationMode,
    /// After a successful step (or initialization): ready for the next step.
    StepComplete,
    /// After a step returned fmi2Discard.
    StepFailed,
    /// After fmi2Terminate.
    Terminated,
    /// After a call returned fmi2Error.
    Error,
    /// After a call returned fmi2Fatal.
    Fatal,
}

impl State {
    const fn bit(self) -> u16 {
        1 << self as u16
    }

    /// Name as the standard writes it.
    pub fn name(self) -> &'static str {
        match self {
            Self::Instantiated => "instantiated",
            Self::InitializationMode => "initializationMode",
            Self::StepComplete => "stepComplete",
            Self::StepFailed => "stepFailed",
            Self::Terminated => "terminated",
            Self::Error => "error",
            Self::Fatal => "fatal",
        }
    }
}

/// The calls that depend on the state.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[allow(missing_docs)]
pub enum Call {
    SetDebugLogging,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetValues,
    SetValues,
    FmuState,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
}

const I: u16 = State::Instantiated.bit();
const N: u16 = State::InitializationMode.bit();
const C: u16 = State::StepComplete.bit();
const F: u16 = State::StepFailed.bit();
const T: u16 = State::Terminated.bit();
const E: u16 = State::Error.bit();
const X: u16 = State::Fatal.bit();

/// The table: for each call, the states in which it is allowed.
const TABLE: &[(Call, u16)] = &[
    (Call::SetDebugLogging, I | N | C | F | T | E),
    // Freeing must stay possible in every state, fatal included, or the master leaks.
    (Call::FreeInstance, I | N | C | F | T | E | X),
    (Call::SetupExperiment, I),
    (Call::EnterInitializationMode, I),
    (Call::ExitInitializationMode, N),
    (Call::Terminate, C | F),
    (Call::Reset, I | N | C | F | T | E),
    (Call::GetValues, N | C | F | T | E),
    (Call::SetValues, I | N | C),
    (Call::FmuState, I | N | C | F | T | E),
    (Call::GetDirectionalDerivative, N | C | F | T | E),
    (Call::SetRealInputDerivatives, I | N | C),
    (Call::GetRealOutputDerivatives, C | F | T | E),
    (Call::DoStep, C),
    // Only in stepInProgress, which a synchronous unit never enters.
    (Call::CancelStep, 0),
    (Call::GetStatus, C | F | T),
];

/// Whether `call` is allowed in `state`.
pub fn allowed(call: Call, state: State) -> bool {
    TABLE.iter().find(|(c, _)| *c == call).is_some_and(|(_, mask)| mask & state.bit() != 0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_matches_the_standard_on_key_calls() {
        assert!(allowed(Call::DoStep, State::StepComplete));
        assert!(!allowed(Call::DoStep, State::InitializationMode));
        assert!(!allowed(Call::DoStep, State::Instantiated));
        assert!(allowed(Call::Terminate, State::StepFailed));
        assert!(!allowed(Call::Terminate, State::Instantiated));
        assert!(allowed(Call::SetupExperiment, State::Instantiated));
        assert!(!allowed(Call::SetupExperiment, State::InitializationMode));
        assert!(!allowed(Call::GetValues, State::Instantiated));
        assert!(allowed(Call::FmuState, State::Error));
        assert!(!allowed(Call::SetValues, State::Terminated));
        assert!(!allowed(Call::CancelStep, State::StepComplete));
        assert!(allowed(Call::FreeInstance, State::Fatal));
        assert!(!allowed(Call::Reset, State::Fatal));
    }

    #[test]
    fn every_call_has_an_entry() {
        use Call::*;
        for c in [
            SetDebugLogging,
            FreeInstance,
            SetupExperiment,
            EnterInitializationMode,
            ExitInitializationMode,
            Terminate,
            Reset,
            GetValues,
            SetValues,
            FmuState,
            GetDirectionalDerivative,
            SetRealInputDerivatives,
            GetRealOutputDerivatives,
            DoStep,
            CancelStep,
            GetStatus,
        ] {
            assert!(TABLE.iter().any(|(t, _)| *t == c), "{c:?}");
        }
    }
}
