//! A safe FMI 2.0 co-simulation instance: every call of the calling sequence (FMI 2.0.5 §4.2.4),
//! each status mapped once into `Result` — Warning is `Ok` with the warning recorded; Discard,
//! Error, Fatal (and Pending, as this host never asks for asynchronous steps) are a
//! [`CallError`] carrying the instance, the call, the simulation time and what the FMU logged.
//!
//! The host also enforces two rules before calling: after a Set in step mode no Get from the
//! same FMU until its next DoStep (§4.2.4), and nothing at all after fmi2Fatal. The capability
//! flags gate the FMU-state and input-derivative calls.

use std::ffi::CString;
use std::os::raw::{c_char, c_int, c_void};
use std::sync::atomic::{AtomicU64, Ordering};

use fmu_core::md::ModelDescription;
use fmu_core::types::{fmi2Status, FMI2_CO_SIMULATION};
use fmu_core::variable::{Causality, Variability};

use super::error::{CallError, FmuError, LogMessage};
use super::logger::{status_of, Callbacks};
use super::Fmu;

/// How a slave is instantiated.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SlaveOptions {
    /// `loggingOn` of fmi2Instantiate: the FMU sends its debug messages too.
    pub logging_on: bool,
    /// Print every message to stderr as it arrives (debug level).
    pub verbose: bool,
    /// `visible` of fmi2Instantiate.
    pub visible: bool,
}

/// Where a slave is in the calling sequence, as the host sees it: the standard's instance
/// states, the same enum the units use (fmu-core). After `Fatal` the host makes no further
/// call, not even fmi2FreeInstance.
pub use fmu_core::state::State as Phase;

/// A saved FMU state (fmi2GetFMUstate). Free it with [`Slave::free_state`]; states still held
/// when the slave is dropped are freed before its instance.
#[derive(Debug)]
pub struct FmuState {
    ptr: *mut c_void,
    owner: u64,
    phase: Phase,
    time: Option<f64>,
}

static NEXT_ID: AtomicU64 = AtomicU64::new(1);

/// An instance of an FMU. Not `Send`: an FMI 2.0 instance is used from one thread.
pub struct Slave {
    fmu: Fmu,
    name: String,
    /// The instance name as passed to the FMU, which may keep the pointer.
    _cname: CString,
    c: *mut c_void,
    callbacks: Callbacks,
    phase: Phase,
    experiment: bool,
    time: f64,
    set_since_step: bool,
    warnings: Vec<String>,
    states: Vec<*mut c_void>,
    id: u64,
}

impl std::fmt::Debug for Slave {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Slave").field("name", &self.name).field("phase", &self.phase).field("time", &self.time).finish()
    }
}

fn c_string(s: &str) -> CString {
    CString::new(s.replace('\0', " ")).expect("NULs replaced")
}

impl Slave {
    pub(crate) fn instantiate(fmu: Fmu, name: &str, options: SlaveOptions) -> Result<Self, FmuError> {
        let callbacks = Callbacks::new(options.verbose);
        let cname = c_string(name);
        let guid = c_string(&fmu.model_description().guid);
        let uri = c_string(&fmu_core::resource::resource_uri(&fmu.resources_dir()));
        let f = fmu.functions();
        // SAFETY: every pointer is valid for the call; the callbacks are boxed and owned by the
        // slave, so they outlive the instance as the standard requires.
        let c = unsafe {
            (f.instantiate)(
                cname.as_ptr(),
                FMI2_CO_SIMULATION,
                guid.as_ptr(),
                uri.as_ptr(),
                callbacks.functions(),
                c_int::from(options.visible),
                c_int::from(options.logging_on),
            )
        };
        if c.is_null() {
            return Err(FmuError::Instantiate {
                path: fmu.path().to_owned(),
                instance: name.to_owned(),
                messages: callbacks.log.since(0),
            });
        }
        let start = fmu.model_description().default_experiment.as_ref().and_then(|d| d.start_time).unwrap_or(0.0);
        Ok(Self {
            fmu,
            name: name.to_owned(),
            _cname: cname,
            c,
            callbacks,
            phase: Phase::Instantiated,
            experiment: false,
            time: start,
            set_since_step: false,
            warnings: Vec::new(),
            states: Vec::new(),
            id: NEXT_ID.fetch_add(1, Ordering::Relaxed),
        })
    }

    /// The instance name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The FMU it is an instance of.
    pub fn fmu(&self) -> &Fmu {
        &self.fmu
    }

    /// Its model description.
    pub fn model_description(&self) -> &ModelDescription {
        self.fmu.model_description()
    }

    /// Where it is in the calling sequence.
    pub fn phase(&self) -> Phase {
        self.phase
    }

    /// The current communication point \[s\].
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Every message the FMU has logged so far.
    pub fn messages(&self) -> Vec<LogMessage> {
        self.callbacks.log.since(0)
    }

    /// The messages logged from index `from` on (see [`Slave::message_count`]).
    pub fn messages_since(&self, from: usize) -> Vec<LogMessage> {
        self.callbacks.log.since(from)
    }

    /// How many messages the FMU has logged so far.
    pub fn message_count(&self) -> usize {
        self.callbacks.log.len()
    }

    /// The calls that returned fmi2Warning, each with what was logged.
    pub fn warnings(&self) -> &[String] {
        &self.warnings
    }

    fn sequence(&self, call: &'static str, why: impl Into<String>) -> FmuError {
        FmuError::Sequence { instance: self.name.clone(), call, why: why.into() }
    }

    fn usable(&self, call: &'static str) -> Result<(), FmuError> {
        if self.phase == Phase::Fatal {
            return Err(self.sequence(call, "an earlier call returned fmi2Fatal; the instance may not be called again"));
        }
        Ok(())
    }

    /// Runs one FMI call and maps its status.
    fn call(
        &mut self,
        call: &'static str,
        time: Option<f64>,
        f: impl FnOnce(&super::binding::Functions, *mut c_void) -> c_int,
    ) -> Result<(), FmuError> {
        self.usable(call)?;
        let before = self.callbacks.log.len();
        let raw = f(self.fmu.functions(), self.c);
        let status = status_of(raw);
        match status {
            fmi2Status::fmi2OK => Ok(()),
            fmi2Status::fmi2Warning => {
                let msgs: Vec<String> = self.callbacks.log.since(before).iter().map(ToString::to_string).collect();
                let at = time.map(|t| format!(" at t = {t} s")).unwrap_or_default();
                self.warnings.push(format!(
                    "{call}{at}: {}",
                    if msgs.is_empty() { "(nothing logged)".to_owned() } else { msgs.join(" | ") }
                ));
                Ok(())
            }
            _ => {
                let mut messages = self.callbacks.log.since(before);
                if messages.is_empty() {
                    messages = self.callbacks.log.last_problems(3);
                }
                if !(0..=5).contains(&raw) {
                    messages.push(LogMessage {
                        instance: self.name.clone(),
                        status,
                        category: "seedsim".into(),
                        text: format!("{call} returned {raw}, which is not an fmi2Status"),
                    });
                }
                if status == fmi2Status::fmi2Pending {
                    messages.push(LogMessage {
                        instance: self.name.clone(),
                        status,
                        category: "seedsim".into(),
                        text: "asynchronous steps are not supported by this host".into(),
                    });
                }
                self.phase = match status {
                    fmi2Status::fmi2Fatal => Phase::Fatal,
                    fmi2Status::fmi2Discard if call == "fmi2DoStep" => Phase::StepFailed,
                    fmi2Status::fmi2Discard => self.phase,
                    _ => Phase::Error,
                };
                Err(FmuError::Call(Box::new(CallError {
                    instance: self.name.clone(),
                    model: self.fmu.model_identifier().to_owned(),
                    call,
                    time,
                    status,
                    messages,
                })))
            }
        }
    }

    fn now(&self) -> Option<f64> {
        self.experiment.then_some(self.time)
    }

    /// fmi2SetDebugLogging.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Result<(), FmuError> {
        let cats: Vec<CString> = categories.iter().map(|c| c_string(c)).collect();
        let ptrs: Vec<*const c_char> = cats.iter().map(|c| c.as_ptr()).collect();
        let t = self.now();
        // SAFETY: the pointers live until the call returns.
        self.call("fmi2SetDebugLogging", t, |f, c| unsafe {
            (f.set_debug_logging)(c, c_int::from(on), ptrs.len(), ptrs.as_ptr())
        })
    }

    /// fmi2SetupExperiment: the start time \[s\], an optional stop time \[s\] and tolerance.
    pub fn setup_experiment(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Result<(), FmuError> {
        if self.phase != Phase::Instantiated {
            return Err(self.sequence(
                "fmi2SetupExperiment",
                format!("only in the instantiated state (the slave is {:?})", self.phase),
            ));
        }
        // SAFETY: plain values.
        self.call("fmi2SetupExperiment", Some(start), |f, c| unsafe {
            (f.setup_experiment)(
                c,
                c_int::from(tolerance.is_some()),
                tolerance.unwrap_or(0.0),
                start,
                c_int::from(stop.is_some()),
                stop.unwrap_or(0.0),
            )
        })?;
        self.experiment = true;
        self.time = start;
        Ok(())
    }

    /// fmi2EnterInitializationMode (after [`Slave::setup_experiment`]).
    pub fn enter_initialization_mode(&mut self) -> Result<(), FmuError> {
        if self.phase != Phase::Instantiated || !self.experiment {
            return Err(self
                .sequence("fmi2EnterInitializationMode", "only in the instantiated state, after fmi2SetupExperiment"));
        }
        let t = self.now();
        // SAFETY: plain call on a live instance.
        self.call("fmi2EnterInitializationMode", t, |f, c| unsafe { (f.enter_initialization_mode)(c) })?;
        self.phase = Phase::InitializationMode;
        Ok(())
    }

    /// fmi2ExitInitializationMode.
    pub fn exit_initialization_mode(&mut self) -> Result<(), FmuError> {
        if self.phase != Phase::InitializationMode {
            return Err(self.sequence("fmi2ExitInitializationMode", "only in initialization mode"));
        }
        let t = self.now();
        // SAFETY: plain call on a live instance.
        self.call("fmi2ExitInitializationMode", t, |f, c| unsafe { (f.exit_initialization_mode)(c) })?;
        self.phase = Phase::StepComplete;
        self.set_since_step = false;
        Ok(())
    }

    /// fmi2DoStep from `t` over `h` \[s\]; on success the communication point is `t + h`.
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<(), FmuError> {
        if self.phase != Phase::StepComplete {
            return Err(self.sequence(
                "fmi2DoStep",
                format!("only after initialization and a complete step (the slave is {:?})", self.phase),
            ));
        }
        // SAFETY: plain values.
        self.call("fmi2DoStep", Some(t), |f, c| unsafe { (f.do_step)(c, t, h, 1) })?;
        self.time = t + h;
        self.set_since_step = false;
        Ok(())
    }

    /// fmi2Terminate.
    pub fn terminate(&mut self) -> Result<(), FmuError> {
        if !matches!(self.phase, Phase::StepComplete | Phase::StepFailed) {
            return Err(
                self.sequence("fmi2Terminate", format!("only after initialization (the slave is {:?})", self.phase))
            );
        }
        let t = self.now();
        // SAFETY: plain call on a live instance.
        self.call("fmi2Terminate", t, |f, c| unsafe { (f.terminate)(c) })?;
        self.phase = Phase::Terminated;
        Ok(())
    }

    /// fmi2Reset: back to the instantiated state with start values.
    pub fn reset(&mut self) -> Result<(), FmuError> {
        let t = self.now();
        // SAFETY: plain call on a live instance.
        self.call("fmi2Reset", t, |f, c| unsafe { (f.reset)(c) })?;
        self.phase = Phase::Instantiated;
        self.experiment = false;
        self.set_since_step = false;
        self.time = self.model_description().default_experiment.as_ref().and_then(|d| d.start_time).unwrap_or(0.0);
        Ok(())
    }

    /// fmi2SetReal by value reference.
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), FmuError> {
        if vrs.len() != values.len() {
            return Err(FmuError::Argument {
                instance: self.name.clone(),
                call: "fmi2SetReal",
                what: format!("{} value references but {} values", vrs.len(), values.len()),
            });
        }
        let t = self.now();
        // SAFETY: both slices have vrs.len() elements.
        self.call("fmi2SetReal", t, |f, c| unsafe { (f.set_real)(c, vrs.as_ptr(), vrs.len(), values.as_ptr()) })?;
        if self.phase == Phase::StepComplete {
            self.set_since_step = true;
        }
        Ok(())
    }

    /// fmi2GetReal by value reference. Refused after a Set in step mode until the next DoStep.
    pub fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), FmuError> {
        if vrs.len() != values.len() {
            return Err(FmuError::Argument {
                instance: self.name.clone(),
                call: "fmi2GetReal",
                what: format!("{} value references but room for {} values", vrs.len(), values.len()),
            });
        }
        if self.set_since_step {
            return Err(self.sequence(
                "fmi2GetReal",
                "a Set was made since the last fmi2DoStep; FMI 2.0 forbids a Get before the next DoStep",
            ));
        }
        let t = self.now();
        // SAFETY: both slices have vrs.len() elements.
        self.call("fmi2GetReal", t, |f, c| unsafe { (f.get_real)(c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) })
    }

    /// The value reference of the Real variable named `name`, or an error listing close names.
    pub fn vr(&self, name: &str) -> Result<u32, FmuError> {
        self.fmu.real_vr(&self.name, name)
    }

    /// Sets a Real parameter or input by name (`slave.set("roller.k", 16700.0)`).
    pub fn set(&mut self, name: &str, value: f64) -> Result<(), FmuError> {
        let vr = self.vr(name)?;
        let v = self.fmu.variable(name).expect("looked up above");
        let not = |why: &str| FmuError::NotSettable {
            instance: self.name.clone(),
            name: name.to_owned(),
            why: why.to_owned(),
        };
        let before_init = matches!(self.phase, Phase::Instantiated | Phase::InitializationMode);
        match (v.causality(), v.variability()) {
            (_, Variability::Constant) => return Err(not("it is a constant")),
            (Causality::Input, _) | (Causality::Parameter, Variability::Tunable) => {}
            (Causality::Parameter, _) if before_init => {}
            (Causality::Parameter, _) => {
                return Err(not("it is a fixed parameter, settable only before fmi2ExitInitializationMode"))
            }
            (Causality::Output | Causality::CalculatedParameter | Causality::Independent, _) => {
                return Err(not(&format!("its causality is {}", v.causality().as_str())))
            }
            (Causality::Local, _) if before_init && v.real.as_ref().is_some_and(|r| r.start.is_some()) => {}
            (Causality::Local, _) => return Err(not("it is a local variable")),
        }
        self.set_real(&[vr], &[value])
    }

    /// Reads a Real variable by name.
    pub fn get(&mut self, name: &str) -> Result<f64, FmuError> {
        let vr = self.vr(name)?;
        let mut v = [0.0];
        self.get_real(&[vr], &mut v)?;
        Ok(v[0])
    }

    fn capability(&self, call: &'static str, flag: &'static str, on: bool) -> Result<(), FmuError> {
        if on {
            Ok(())
        } else {
            Err(FmuError::Unsupported { instance: self.name.clone(), call, flag })
        }
    }

    /// fmi2SetRealInputDerivatives (only when `canInterpolateInputs`).
    pub fn set_real_input_derivatives(&mut self, vrs: &[u32], orders: &[i32], values: &[f64]) -> Result<(), FmuError> {
        let cs = self.model_description().cs();
        self.capability("fmi2SetRealInputDerivatives", "canInterpolateInputs", cs.can_interpolate_inputs)?;
        if vrs.len() != values.len() || vrs.len() != orders.len() {
            return Err(FmuError::Argument {
                instance: self.name.clone(),
                call: "fmi2SetRealInputDerivatives",
                what: "value references, orders and values differ in length".into(),
            });
        }
        let t = self.now();
        // SAFETY: the three slices have vrs.len() elements.
        self.call("fmi2SetRealInputDerivatives", t, |f, c| unsafe {
            (f.set_real_input_derivatives)(c, vrs.as_ptr(), vrs.len(), orders.as_ptr(), values.as_ptr())
        })?;
        if self.phase == Phase::StepComplete {
            self.set_since_step = true;
        }
        Ok(())
    }

    /// fmi2GetFMUstate (only when `canGetAndSetFMUstate`).
    pub fn get_state(&mut self) -> Result<FmuState, FmuError> {
        let cs = self.model_description().cs();
        self.capability("fmi2GetFMUstate", "canGetAndSetFMUstate", cs.can_get_and_set_fmu_state)?;
        let mut ptr: *mut c_void = std::ptr::null_mut();
        let t = self.now();
        // SAFETY: ptr is a valid out-pointer (NULL asks for a new state).
        self.call("fmi2GetFMUstate", t, |f, c| unsafe { (f.get_fmu_state)(c, &mut ptr) })?;
        self.states.push(ptr);
        Ok(FmuState { ptr, owner: self.id, phase: self.phase, time: Some(self.time) })
    }

    fn own(&self, call: &'static str, state: &FmuState) -> Result<(), FmuError> {
        if state.owner != self.id || !self.states.contains(&state.ptr) {
            return Err(FmuError::Argument {
                instance: self.name.clone(),
                call,
                what: "the FMU state belongs to another instance".into(),
            });
        }
        Ok(())
    }

    /// fmi2SetFMUstate: restores a state of this instance.
    pub fn set_state(&mut self, state: &FmuState) -> Result<(), FmuError> {
        let cs = self.model_description().cs();
        self.capability("fmi2SetFMUstate", "canGetAndSetFMUstate", cs.can_get_and_set_fmu_state)?;
        self.own("fmi2SetFMUstate", state)?;
        let t = self.now();
        // SAFETY: the state was returned by this instance and not yet freed.
        self.call("fmi2SetFMUstate", t, |f, c| unsafe { (f.set_fmu_state)(c, state.ptr) })?;
        self.phase = state.phase;
        if let Some(t) = state.time {
            self.time = t;
        }
        self.set_since_step = false;
        Ok(())
    }

    /// fmi2FreeFMUstate.
    pub fn free_state(&mut self, state: FmuState) -> Result<(), FmuError> {
        self.own("fmi2FreeFMUstate", &state)?;
        self.states.retain(|p| *p != state.ptr);
        let mut ptr = state.ptr;
        let t = self.now();
        // SAFETY: the state was returned by this instance and not yet freed.
        self.call("fmi2FreeFMUstate", t, |f, c| unsafe { (f.free_fmu_state)(c, &mut ptr) })
    }

    /// fmi2SerializedFMUstateSize + fmi2SerializeFMUstate (only when `canSerializeFMUstate`).
    pub fn serialize_state(&mut self, state: &FmuState) -> Result<Vec<u8>, FmuError> {
        let cs = self.model_description().cs();
        self.capability("fmi2SerializeFMUstate", "canSerializeFMUstate", cs.can_serialize_fmu_state)?;
        self.own("fmi2SerializeFMUstate", state)?;
        let mut size = 0usize;
        let t = self.now();
        // SAFETY: size is a valid out-pointer.
        self.call("fmi2SerializedFMUstateSize", t, |f, c| unsafe {
            (f.serialized_fmu_state_size)(c, state.ptr, &mut size)
        })?;
        let mut bytes = vec![0u8; size];
        // SAFETY: the buffer has `size` bytes.
        self.call("fmi2SerializeFMUstate", t, |f, c| unsafe {
            (f.serialize_fmu_state)(c, state.ptr, bytes.as_mut_ptr() as *mut c_char, size)
        })?;
        Ok(bytes)
    }

    /// fmi2DeSerializeFMUstate (only when `canSerializeFMUstate`). Restoring the returned state
    /// puts the slave in step mode; its communication point is not known to the host until the
    /// next [`Slave::do_step`].
    pub fn deserialize_state(&mut self, bytes: &[u8]) -> Result<FmuState, FmuError> {
        let cs = self.model_description().cs();
        self.capability("fmi2DeSerializeFMUstate", "canSerializeFMUstate", cs.can_serialize_fmu_state)?;
        let mut ptr: *mut c_void = std::ptr::null_mut();
        let t = self.now();
        // SAFETY: the buffer has bytes.len() bytes; ptr is a valid out-pointer.
        self.call("fmi2DeSerializeFMUstate", t, |f, c| unsafe {
            (f.deserialize_fmu_state)(c, bytes.as_ptr() as *const c_char, bytes.len(), &mut ptr)
        })?;
        self.states.push(ptr);
        Ok(FmuState { ptr, owner: self.id, phase: Phase::StepComplete, time: None })
    }
}

impl Drop for Slave {
    fn drop(&mut self) {
        if self.phase == Phase::Fatal {
            // The standard allows no call after fmi2Fatal, not even fmi2FreeInstance; the
            // instance may still hold the callbacks, so they are leaked rather than freed.
            std::mem::forget(std::mem::replace(&mut self.callbacks, Callbacks::new(false)));
            return;
        }
        let f = *self.fmu.functions();
        for mut p in std::mem::take(&mut self.states) {
            // SAFETY: each state was returned by this instance and not yet freed.
            unsafe { (f.free_fmu_state)(self.c, &mut p) };
        }
        // SAFETY: the instance is live and freed once.
        unsafe { (f.free_instance)(self.c) };
    }
}
