//! The C types of the FMI 2.0 standard (fmi2TypesPlatform.h, fmi2FunctionTypes.h), written by hand.
//!
//! Only what the co-simulation interface needs. Layouts follow the standard's headers exactly so
//! any FMI 2.0 master (fmpy, libcosim, a C program) can call the exported functions.

#![allow(non_camel_case_types, non_snake_case)]

use std::os::raw::{c_char, c_int, c_uint, c_void};

/// Opaque pointer to an FMU instance.
pub type fmi2Component = *mut c_void;
/// Opaque pointer to the master's environment, passed back in callbacks.
pub type fmi2ComponentEnvironment = *mut c_void;
/// Opaque pointer to a saved FMU state.
pub type fmi2FMUstate = *mut c_void;
/// Value reference of a variable.
pub type fmi2ValueReference = c_uint;
/// Real number.
pub type fmi2Real = f64;
/// Integer number.
pub type fmi2Integer = c_int;
/// Boolean (0 = false, 1 = true).
pub type fmi2Boolean = c_int;
/// Character.
pub type fmi2Char = c_char;
/// Zero-terminated string.
pub type fmi2String = *const fmi2Char;
/// Byte of serialized state.
pub type fmi2Byte = c_char;

/// fmi2True.
pub const FMI2_TRUE: fmi2Boolean = 1;
/// fmi2False.
pub const FMI2_FALSE: fmi2Boolean = 0;

/// Status returned by every FMI function.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum fmi2Status {
    /// Success.
    fmi2OK = 0,
    /// Success with a warning logged.
    fmi2Warning = 1,
    /// The step was only partly done; the master may retry from a saved state.
    fmi2Discard = 2,
    /// The call failed; the instance is in the error state.
    fmi2Error = 3,
    /// The instance is unusable.
    fmi2Fatal = 4,
    /// An asynchronous step is still running.
    fmi2Pending = 5,
}

/// Interface type requested at instantiation (`fmi2ModelExchange` or `fmi2CoSimulation`).
/// Kept as a plain C int so an out-of-range value from a master cannot be undefined behaviour.
pub type fmi2Type = c_int;
/// fmi2Type value for model exchange.
pub const FMI2_MODEL_EXCHANGE: fmi2Type = 0;
/// fmi2Type value for co-simulation.
pub const FMI2_CO_SIMULATION: fmi2Type = 1;

/// Kind of status asked for by fmi2Get*Status, as a plain C int (see [`fmi2Type`]).
pub type fmi2StatusKind = c_int;
/// Status of an asynchronous DoStep.
pub const FMI2_DO_STEP_STATUS: fmi2StatusKind = 0;
/// Pending status message.
pub const FMI2_PENDING_STATUS: fmi2StatusKind = 1;
/// Last successful time.
pub const FMI2_LAST_SUCCESSFUL_TIME: fmi2StatusKind = 2;
/// Whether the slave wants to terminate.
pub const FMI2_TERMINATED: fmi2StatusKind = 3;

/// The master's logger: `logger(env, instanceName, status, category, message, ...)`, printf-style.
pub type fmi2CallbackLogger = Option<
    unsafe extern "C" fn(
        componentEnvironment: fmi2ComponentEnvironment,
        instanceName: fmi2String,
        status: fmi2Status,
        category: fmi2String,
        message: fmi2String,
        ...
    ),
>;
/// calloc-like allocator provided by the master.
pub type fmi2CallbackAllocateMemory = Option<unsafe extern "C" fn(nobj: usize, size: usize) -> *mut c_void>;
/// free-like deallocator provided by the master.
pub type fmi2CallbackFreeMemory = Option<unsafe extern "C" fn(obj: *mut c_void)>;
/// Notification that an asynchronous step finished.
pub type fmi2StepFinished =
    Option<unsafe extern "C" fn(componentEnvironment: fmi2ComponentEnvironment, status: fmi2Status)>;

/// Callback functions handed over at fmi2Instantiate.
#[repr(C)]
#[derive(Clone, Copy)]
pub struct fmi2CallbackFunctions {
    /// Logger.
    pub logger: fmi2CallbackLogger,
    /// Allocator.
    pub allocateMemory: fmi2CallbackAllocateMemory,
    /// Deallocator.
    pub freeMemory: fmi2CallbackFreeMemory,
    /// Step-finished notification (asynchronous stepping; not used by these units).
    pub stepFinished: fmi2StepFinished,
    /// Master's environment pointer.
    pub componentEnvironment: fmi2ComponentEnvironment,
}

/// The value of `fmi2GetTypesPlatform`.
pub const FMI2_TYPES_PLATFORM: &std::ffi::CStr = c"default";
/// The value of `fmi2GetVersion`.
pub const FMI2_VERSION: &std::ffi::CStr = c"2.0";
