//! One FMU instance: the checks and state transitions of every FMI 2.0 co-simulation call,
//! in safe Rust, around a [`Unit`]. The C ABI in `abi` only converts arguments and catches
//! panics; everything the standard asks of a call happens here.

use std::ffi::CString;
use std::path::PathBuf;

use serde::{Deserialize, Serialize};

use crate::md::{ModelDescription, LOG_CATEGORIES};
use crate::state::{allowed, Call, State};
use crate::types::{fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2Status};
use crate::unit::{Unit, UnitError};
use crate::variable::{Causality, Variability};

/// Marks a live instance, so a foreign or freed pointer is caught before use where possible.
pub(crate) const MAGIC: u64 = 0x5345_4544_5349_4d31; // "SEEDSIM1"

/// Where messages go: the master's logger callback, plus the last error kept for inspection.
pub struct Logger {
    callback: fmi2CallbackLogger,
    env: fmi2ComponentEnvironment,
    name: CString,
    /// Whether debug (non-warning, non-error) messages are sent.
    pub logging_on: bool,
    /// The last message of status Warning or worse.
    pub last_problem: Option<String>,
}

impl Logger {
    /// A logger that forwards to `callback` (may be `None`: messages are then only kept).
    pub fn new(
        callback: fmi2CallbackLogger,
        env: fmi2ComponentEnvironment,
        instance_name: &str,
        logging_on: bool,
    ) -> Self {
        Self { callback, env, name: c_string(instance_name), logging_on, last_problem: None }
    }

    /// Sends a message; errors and warnings always, others only with debug logging on.
    pub fn log(&mut self, status: fmi2Status, message: &str) {
        let category = match status {
            fmi2Status::fmi2OK | fmi2Status::fmi2Pending => "logEvents",
            fmi2Status::fmi2Warning => "logStatusWarning",
            fmi2Status::fmi2Discard | fmi2Status::fmi2Error => "logStatusError",
            fmi2Status::fmi2Fatal => "logStatusFatal",
        };
        if status >= fmi2Status::fmi2Warning {
            self.last_problem = Some(message.to_owned());
        } else if !self.logging_on {
            return;
        }
        if let Some(cb) = self.callback {
            let cat = c_string(category);
            let msg = c_string(message);
            // SAFETY: the master gave this callback for this instance's lifetime; the message
            // is passed through "%s" so no format directive in it is interpreted.
            unsafe { cb(self.env, self.name.as_ptr(), status, cat.as_ptr(), c"%s".as_ptr(), msg.as_ptr()) };
        }
    }
}

fn c_string(s: &str) -> CString {
    CString::new(s.replace('\0', " ")).expect("NULs replaced")
}

/// A saved FMU state: the instance's own part and the unit's bytes.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct SavedState {
    /// Model identifier of the unit that saved it.
    pub model_identifier: String,
    /// GUID of the description it belongs to.
    pub guid: String,
    /// Instance state.
    pub state: State,
    /// Current communication point [s].
    pub time: f64,
    /// Start time [s].
    pub start_time: f64,
    /// Stop time [s], if defined.
    pub stop_time: Option<f64>,
    /// The unit's serialized state.
    pub unit: Vec<u8>,
}

const SERIAL_MAGIC: &[u8; 8] = b"SSFMUST1";

/// An instance of a unit.
pub struct Instance<U: Unit> {
    pub(crate) magic: u64,
    /// Messages to the master.
    pub logger: Logger,
    state: State,
    resources: PathBuf,
    guid: String,
    unit: U,
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
}

/// Relative tolerance on the communication point given to fmi2DoStep.
const TIME_TOLERANCE: f64 = 1e-9;

impl<U: Unit> Instance<U> {
    /// fmi2Instantiate: checks the type and the GUID, reads the resources. On failure the
    /// reason has been logged and `None` is returned.
    pub fn instantiate(
        mut logger: Logger,
        fmu_type_is_cs: bool,
        guid: &str,
        resource_location: Option<&str>,
    ) -> Option<Box<Self>> {
        let info = U::info();
        if !fmu_type_is_cs {
            logger.log(
                fmi2Status::fmi2Error,
                &format!(
                    "fmi2Instantiate: {} is a co-simulation FMU; model exchange is not provided",
                    info.model_identifier
                ),
            );
            return None;
        }
        let Some(location) = resource_location else {
            logger.log(
                fmi2Status::fmi2Error,
                "fmi2Instantiate: fmuResourceLocation is NULL; this unit reads its configuration from resources/",
            );
            return None;
        };
        let resources = match crate::resource::resource_dir(location) {
            Ok(p) => p,
            Err(e) => {
                logger.log(fmi2Status::fmi2Error, &format!("fmi2Instantiate: {e}"));
                return None;
            }
        };
        let unit = match U::load(&resources) {
            Ok(u) => u,
            Err(e) => {
                logger.log(
                    fmi2Status::fmi2Error,
                    &format!(
                        "fmi2Instantiate: cannot load {} from {}: {e}",
                        info.model_identifier,
                        resources.display()
                    ),
                );
                return None;
            }
        };
        let own_guid = ModelDescription::generate(&info, unit.variables()).guid;
        if own_guid != guid {
            logger.log(
                fmi2Status::fmi2Error,
                &format!(
                    "fmi2Instantiate: GUID {guid} does not match this unit's {own_guid} for the resources in {}",
                    resources.display()
                ),
            );
            return None;
        }
        logger.log(fmi2Status::fmi2OK, &format!("instantiated {} from {}", info.model_identifier, resources.display()));
        Some(Box::new(Self {
            magic: MAGIC,
            logger,
            state: State::Instantiated,
            resources,
            guid: own_guid,
            unit,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
        }))
    }

    /// The current state.
    pub fn state(&self) -> State {
        self.state
    }

    /// The current communication point [s].
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The unit inside.
    pub fn unit(&self) -> &U {
        &self.unit
    }

    /// Moves to the fatal state (after a panic) and logs why.
    pub fn fatal(&mut self, call: &str, message: &str) -> fmi2Status {
        self.state = State::Fatal;
        self.logger.log(fmi2Status::fmi2Fatal, &format!("{call}: {message}"));
        fmi2Status::fmi2Fatal
    }

    /// Checks that `call` is allowed now; logs and enters the error state if not.
    fn enter(&mut self, call: Call, name: &str) -> Result<(), fmi2Status> {
        if allowed(call, self.state) {
            Ok(())
        } else {
            let msg = format!("{name}: not allowed in state {}", self.state.name());
            Err(self.fail(&msg))
        }
    }

    /// Logs an error and moves to the error state.
    fn fail(&mut self, message: &str) -> fmi2Status {
        if self.state != State::Fatal {
            self.state = State::Error;
        }
        self.logger.log(fmi2Status::fmi2Error, message);
        fmi2Status::fmi2Error
    }

    fn unit_result(&mut self, call: &str, r: Result<(), UnitError>) -> fmi2Status {
        match r {
            Ok(()) => fmi2Status::fmi2OK,
            Err(UnitError::Discard(m)) => {
                self.state = State::StepFailed;
                self.logger.log(fmi2Status::fmi2Discard, &format!("{call}: {m}"));
                fmi2Status::fmi2Discard
            }
            Err(UnitError::Fatal(m)) => self.fatal(call, &m),
            Err(e) => self.fail(&format!("{call}: {e}")),
        }
    }

    /// fmi2SetDebugLogging.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> fmi2Status {
        if let Err(s) = self.enter(Call::SetDebugLogging, "fmi2SetDebugLogging") {
            return s;
        }
        if let Some(bad) = categories.iter().find(|c| !LOG_CATEGORIES.iter().any(|(n, _)| n == c)) {
            return self.fail(&format!("fmi2SetDebugLogging: unknown log category '{bad}'"));
        }
        self.logger.logging_on = on;
        fmi2Status::fmi2OK
    }

    /// fmi2SetupExperiment.
    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> fmi2Status {
        if let Err(s) = self.enter(Call::SetupExperiment, "fmi2SetupExperiment") {
            return s;
        }
        if !start.is_finite() {
            return self.fail(&format!("fmi2SetupExperiment: startTime {start} is not finite"));
        }
        if let Some(stop) = stop {
            if !stop.is_finite() || stop < start {
                return self.fail(&format!(
                    "fmi2SetupExperiment: stopTime {stop} is not a finite time at or after startTime {start}"
                ));
            }
        }
        self.start_time = start;
        self.stop_time = stop;
        self.time = start;
        fmi2Status::fmi2OK
    }

    /// fmi2EnterInitializationMode.
    pub fn enter_initialization_mode(&mut self) -> fmi2Status {
        if let Err(s) = self.enter(Call::EnterInitializationMode, "fmi2EnterInitializationMode") {
            return s;
        }
        let r = self.unit.setup(self.start_time, self.stop_time);
        let s = self.unit_result("fmi2EnterInitializationMode", r);
        if s == fmi2Status::fmi2OK {
            self.state = State::InitializationMode;
        }
        s
    }

    /// fmi2ExitInitializationMode.
    pub fn exit_initialization_mode(&mut self) -> fmi2Status {
        if let Err(s) = self.enter(Call::ExitInitializationMode, "fmi2ExitInitializationMode") {
            return s;
        }
        let r = self.unit.initialize();
        let s = self.unit_result("fmi2ExitInitializationMode", r);
        if s == fmi2Status::fmi2OK {
            self.state = State::StepComplete;
            self.time = self.start_time;
            self.logger.log(fmi2Status::fmi2OK, "initialized");
        }
        s
    }

    /// fmi2Terminate.
    pub fn terminate(&mut self) -> fmi2Status {
        if let Err(s) = self.enter(Call::Terminate, "fmi2Terminate") {
            return s;
        }
        self.state = State::Terminated;
        fmi2Status::fmi2OK
    }

    /// fmi2Reset: back to the state right after fmi2Instantiate.
    pub fn reset(&mut self) -> fmi2Status {
        if let Err(s) = self.enter(Call::Reset, "fmi2Reset") {
            return s;
        }
        match U::load(&self.resources) {
            Ok(u) => {
                self.unit = u;
                self.state = State::Instantiated;
                self.time = 0.0;
                self.start_time = 0.0;
                self.stop_time = None;
                fmi2Status::fmi2OK
            }
            Err(e) => {
                self.fail(&format!("fmi2Reset: cannot reload the resources in {}: {e}", self.resources.display()))
            }
        }
    }

    /// fmi2GetReal.
    pub fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> fmi2Status {
        if let Err(s) = self.enter(Call::GetValues, "fmi2GetReal") {
            return s;
        }
        for (vr, out) in vrs.iter().zip(values.iter_mut()) {
            if self.unit.variables().by_vr(*vr).is_none() {
                return self.fail(&format!("fmi2GetReal: no Real variable has value reference {vr}"));
            }
            match self.unit.get_real(*vr) {
                Ok(v) => *out = v,
                Err(e) => {
                    let name = self.unit.variables().by_vr(*vr).map(|v| v.name.clone()).unwrap_or_default();
                    return self.fail(&format!("fmi2GetReal: variable '{name}' (vr {vr}): {e}"));
                }
            }
        }
        fmi2Status::fmi2OK
    }

    /// fmi2SetReal: every value is checked before any is applied.
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> fmi2Status {
        if let Err(s) = self.enter(Call::SetValues, "fmi2SetReal") {
            return s;
        }
        for (vr, value) in vrs.iter().zip(values) {
            if let Err(m) = self.check_settable(*vr, *value) {
                return self.fail(&format!("fmi2SetReal: {m}"));
            }
        }
        for (vr, value) in vrs.iter().zip(values) {
            let r = self.unit.set_real(*vr, *value);
            let s = self.unit_result("fmi2SetReal", r);
            if s != fmi2Status::fmi2OK {
                return s;
            }
        }
        fmi2Status::fmi2OK
    }

    fn check_settable(&self, vr: u32, value: f64) -> Result<(), String> {
        let var =
            self.unit.variables().by_vr(vr).ok_or_else(|| format!("no Real variable has value reference {vr}"))?;
        let ok = match (self.state, var.causality, var.variability) {
            (_, Causality::Input, _) => true,
            (State::Instantiated | State::InitializationMode, Causality::Parameter, _) => true,
            (State::StepComplete, Causality::Parameter, Variability::Tunable) => true,
            _ => false,
        };
        if !ok {
            return Err(format!(
                "variable '{}' (vr {vr}, causality {}, variability {}) cannot be set in state {}",
                var.name,
                var.causality.as_str(),
                var.variability.as_str(),
                self.state.name()
            ));
        }
        var.check_value(value)
    }

    /// fmi2SetRealInputDerivatives.
    pub fn set_real_input_derivatives(&mut self, vrs: &[u32], orders: &[i32], values: &[f64]) -> fmi2Status {
        if let Err(s) = self.enter(Call::SetRealInputDerivatives, "fmi2SetRealInputDerivatives") {
            return s;
        }
        if !U::info().can_interpolate_inputs {
            return self.fail(
                "fmi2SetRealInputDerivatives: this unit does not interpolate inputs (canInterpolateInputs=false)",
            );
        }
        for ((vr, order), value) in vrs.iter().zip(orders).zip(values) {
            let Some(var) = self.unit.variables().by_vr(*vr) else {
                return self.fail(&format!("fmi2SetRealInputDerivatives: no Real variable has value reference {vr}"));
            };
            if var.causality != Causality::Input {
                let m = format!("fmi2SetRealInputDerivatives: variable '{}' is not an input", var.name);
                return self.fail(&m);
            }
            if *order < 1 || !value.is_finite() {
                let m = format!(
                    "fmi2SetRealInputDerivatives: variable '{}': order {order} must be >= 1 and value {value} finite",
                    var.name
                );
                return self.fail(&m);
            }
        }
        for ((vr, order), value) in vrs.iter().zip(orders).zip(values) {
            let r = self.unit.set_real_input_derivative(*vr, *order, *value);
            let s = self.unit_result("fmi2SetRealInputDerivatives", r);
            if s != fmi2Status::fmi2OK {
                return s;
            }
        }
        fmi2Status::fmi2OK
    }

    /// Get/set of a type this unit has no variables of: fine for an empty list, an error
    /// naming the value reference otherwise.
    pub fn no_variables_of_type(&mut self, call: &str, vrs: &[u32], is_set: bool) -> fmi2Status {
        let c = if is_set { Call::SetValues } else { Call::GetValues };
        if let Err(s) = self.enter(c, call) {
            return s;
        }
        match vrs.first() {
            None => fmi2Status::fmi2OK,
            Some(vr) => {
                let what = match self.unit.variables().by_vr(*vr) {
                    Some(v) => format!("variable '{}' (vr {vr}) is Real", v.name),
                    None => format!("no variable has value reference {vr}"),
                };
                self.fail(&format!("{call}: {what}; this unit has only Real variables"))
            }
        }
    }

    /// fmi2DoStep.
    pub fn do_step(&mut self, t: f64, h: f64) -> fmi2Status {
        if let Err(s) = self.enter(Call::DoStep, "fmi2DoStep") {
            return s;
        }
        if !(h.is_finite() && h > 0.0) {
            return self.fail(&format!("fmi2DoStep: communicationStepSize {h} must be finite and > 0"));
        }
        if !t.is_finite() || (t - self.time).abs() > TIME_TOLERANCE * self.time.abs().max(1.0) {
            return self.fail(&format!("fmi2DoStep: currentCommunicationPoint {t} is not the expected {}", self.time));
        }
        if let Some(stop) = self.stop_time {
            if t + h > stop + TIME_TOLERANCE * stop.abs().max(1.0) {
                return self.fail(&format!("fmi2DoStep: step to {} goes past the stop time {stop}", t + h));
            }
        }
        let r = self.unit.do_step(t, h);
        let s = self.unit_result("fmi2DoStep", r);
        if s == fmi2Status::fmi2OK {
            self.time = t + h;
        }
        s
    }

    /// fmi2Get*Status: this unit never runs asynchronously.
    pub fn status_real(&mut self, kind_is_last_successful_time: bool) -> Result<f64, fmi2Status> {
        self.enter(Call::GetStatus, "fmi2GetRealStatus")?;
        if kind_is_last_successful_time {
            Ok(self.time)
        } else {
            Err(self.fail("fmi2GetRealStatus: only fmi2LastSuccessfulTime is provided"))
        }
    }

    /// fmi2GetBooleanStatus(fmi2Terminated): this unit never asks to terminate.
    pub fn status_terminated(&mut self, kind_is_terminated: bool) -> Result<bool, fmi2Status> {
        self.enter(Call::GetStatus, "fmi2GetBooleanStatus")?;
        if kind_is_terminated {
            Ok(false)
        } else {
            Err(self.fail("fmi2GetBooleanStatus: only fmi2Terminated is provided"))
        }
    }

    /// A call this unit does not support: logged, fmi2Error.
    pub fn unsupported(&mut self, call: &str, why: &str) -> fmi2Status {
        self.fail(&format!("{call}: not supported: {why}"))
    }

    /// Checks that an FMU-state call is allowed now.
    pub fn enter_state_call(&mut self, name: &str) -> Result<(), fmi2Status> {
        self.enter(Call::FmuState, name)
    }

    /// fmi2GetFMUstate.
    pub fn save(&mut self) -> Result<SavedState, fmi2Status> {
        self.enter(Call::FmuState, "fmi2GetFMUstate")?;
        match self.unit.save_state() {
            Ok(bytes) => Ok(SavedState {
                model_identifier: U::info().model_identifier,
                guid: self.guid.clone(),
                state: self.state,
                time: self.time,
                start_time: self.start_time,
                stop_time: self.stop_time,
                unit: bytes,
            }),
            Err(e) => Err(self.fail(&format!("fmi2GetFMUstate: {e}"))),
        }
    }

    /// fmi2SetFMUstate.
    pub fn restore(&mut self, saved: &SavedState) -> fmi2Status {
        if let Err(s) = self.enter(Call::FmuState, "fmi2SetFMUstate") {
            return s;
        }
        if saved.guid != self.guid || saved.model_identifier != U::info().model_identifier {
            return self.fail(&format!(
                "fmi2SetFMUstate: the state belongs to {} {}, not to this instance ({} {})",
                saved.model_identifier,
                saved.guid,
                U::info().model_identifier,
                self.guid
            ));
        }
        if let Err(e) = self.unit.restore_state(&saved.unit) {
            return self.fail(&format!("fmi2SetFMUstate: {e}"));
        }
        self.state = saved.state;
        self.time = saved.time;
        self.start_time = saved.start_time;
        self.stop_time = saved.stop_time;
        fmi2Status::fmi2OK
    }
}

/// Serializes a saved state into bytes (fmi2SerializeFMUstate): a magic header, then postcard.
pub fn serialize_state(saved: &SavedState) -> Vec<u8> {
    let mut out = SERIAL_MAGIC.to_vec();
    out.extend(postcard::to_stdvec(saved).expect("saved state is serializable"));
    out
}

/// Reads bytes written by [`serialize_state`] (fmi2DeSerializeFMUstate).
pub fn deserialize_state(bytes: &[u8]) -> Result<SavedState, String> {
    let body = bytes
        .strip_prefix(SERIAL_MAGIC.as_slice())
        .ok_or("the bytes are not a serialized FMU state of this toolkit (bad header)")?;
    postcard::from_bytes(body).map_err(|e| format!("the serialized FMU state is corrupt: {e}"))
}
