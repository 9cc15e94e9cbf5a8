//! Loading an FMU's shared library and resolving all 34 FMI 2.0 co-simulation functions
//! (FMI 2.0.5 §2.1, §4.2), as fmpy does: a binary lacking any of them is refused at open, not at
//! the first call.
//!
//! Statuses are declared as C `int` here (not as the Rust enum) so an out-of-range value from a
//! foreign FMU cannot be undefined behaviour; [`super::logger::status_of`] converts them.

#![allow(non_snake_case)]

use std::os::raw::{c_char, c_int, c_void};
use std::path::Path;

use fmu_core::types::{fmi2CallbackFunctions, fmi2Real, fmi2ValueReference};

type C = *mut c_void;
type S = c_int;
type Vr = *const fmi2ValueReference;
type Str = *const c_char;

macro_rules! functions {
    ($($field:ident: $name:literal => ($($arg:ty),*) $(-> $ret:ty)?;)*) => {
        /// The 34 functions of an FMI 2.0 co-simulation binary.
        #[derive(Clone, Copy)]
        pub struct Functions {
            $(#[doc = concat!("`", $name, "`")] pub $field: unsafe extern "C" fn($($arg),*) $(-> $ret)?,)*
        }

        /// The function names in the order of [`Functions`].
        pub const NAMES: &[&str] = &[$($name),*];

        impl Functions {
            /// Resolves every function; on failure returns the name of the first missing one.
            ///
            /// # Safety
            /// The library must be an FMI 2.0 binary whose functions have the standard's types.
            unsafe fn resolve(lib: &libloading::os::unix::Library) -> Result<Self, &'static str> {
                Ok(Self {
                    $($field: unsafe {
                        *lib.get::<unsafe extern "C" fn($($arg),*) $(-> $ret)?>(concat!($name, "\0").as_bytes()).map_err(|_| $name)?
                    },)*
                })
            }
        }
    };
}

functions! {
    get_types_platform: "fmi2GetTypesPlatform" => () -> Str;
    get_version: "fmi2GetVersion" => () -> Str;
    set_debug_logging: "fmi2SetDebugLogging" => (C, c_int, usize, *const Str) -> S;
    instantiate: "fmi2Instantiate" => (Str, c_int, Str, Str, *const fmi2CallbackFunctions, c_int, c_int) -> C;
    free_instance: "fmi2FreeInstance" => (C);
    setup_experiment: "fmi2SetupExperiment" => (C, c_int, fmi2Real, fmi2Real, c_int, fmi2Real) -> S;
    enter_initialization_mode: "fmi2EnterInitializationMode" => (C) -> S;
    exit_initialization_mode: "fmi2ExitInitializationMode" => (C) -> S;
    terminate: "fmi2Terminate" => (C) -> S;
    reset: "fmi2Reset" => (C) -> S;
    get_real: "fmi2GetReal" => (C, Vr, usize, *mut fmi2Real) -> S;
    get_integer: "fmi2GetInteger" => (C, Vr, usize, *mut c_int) -> S;
    get_boolean: "fmi2GetBoolean" => (C, Vr, usize, *mut c_int) -> S;
    get_string: "fmi2GetString" => (C, Vr, usize, *mut Str) -> S;
    set_real: "fmi2SetReal" => (C, Vr, usize, *const fmi2Real) -> S;
    set_integer: "fmi2SetInteger" => (C, Vr, usize, *const c_int) -> S;
    set_boolean: "fmi2SetBoolean" => (C, Vr, usize, *const c_int) -> S;
    set_string: "fmi2SetString" => (C, Vr, usize, *const Str) -> S;
    get_fmu_state: "fmi2GetFMUstate" => (C, *mut C) -> S;
    set_fmu_state: "fmi2SetFMUstate" => (C, C) -> S;
    free_fmu_state: "fmi2FreeFMUstate" => (C, *mut C) -> S;
    serialized_fmu_state_size: "fmi2SerializedFMUstateSize" => (C, C, *mut usize) -> S;
    serialize_fmu_state: "fmi2SerializeFMUstate" => (C, C, *mut c_char, usize) -> S;
    deserialize_fmu_state: "fmi2DeSerializeFMUstate" => (C, *const c_char, usize, *mut C) -> S;
    get_directional_derivative: "fmi2GetDirectionalDerivative" => (C, Vr, usize, Vr, usize, *const fmi2Real, *mut fmi2Real) -> S;
    set_real_input_derivatives: "fmi2SetRealInputDerivatives" => (C, Vr, usize, *const c_int, *const fmi2Real) -> S;
    get_real_output_derivatives: "fmi2GetRealOutputDerivatives" => (C, Vr, usize, *const c_int, *mut fmi2Real) -> S;
    do_step: "fmi2DoStep" => (C, fmi2Real, fmi2Real, c_int) -> S;
    cancel_step: "fmi2CancelStep" => (C) -> S;
    get_status: "fmi2GetStatus" => (C, c_int, *mut c_int) -> S;
    get_real_status: "fmi2GetRealStatus" => (C, c_int, *mut fmi2Real) -> S;
    get_integer_status: "fmi2GetIntegerStatus" => (C, c_int, *mut c_int) -> S;
    get_boolean_status: "fmi2GetBooleanStatus" => (C, c_int, *mut c_int) -> S;
    get_string_status: "fmi2GetStringStatus" => (C, c_int, *mut Str) -> S;
}

/// `RTLD_NODELETE` of glibc: `dlclose` keeps the library mapped. FMU binaries may leave threads
/// behind (a Rust unit's thread pool, an embedded interpreter's worker) whose code must stay
/// mapped until the process ends, so an FMU's library is never unmapped.
const RTLD_NODELETE: c_int = 0x0_1000;

/// A loaded FMU binary and its resolved functions.
pub struct Binding {
    /// The functions (valid while `_lib` lives).
    pub f: Functions,
    _lib: libloading::os::unix::Library,
}

/// Why a library could not be bound.
#[derive(Debug)]
pub enum BindError {
    /// dlopen failed.
    Load(String),
    /// A function is missing.
    Missing(&'static str),
}

impl Binding {
    /// Loads the library at `path` (dlopen with RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE) and
    /// resolves the 34 functions.
    pub fn load(path: &Path) -> Result<Self, BindError> {
        use libloading::os::unix::{Library, RTLD_LOCAL, RTLD_NOW};
        // SAFETY: loading a library runs its initializers; an FMU binary is trusted code by the
        // nature of co-simulation (the same as fmpy or any master).
        let lib = unsafe { Library::open(Some(path), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE) }
            .map_err(|e| BindError::Load(e.to_string()))?;
        // SAFETY: the symbols are the FMI 2.0 functions with the types of the standard.
        let f = unsafe { Functions::resolve(&lib) }.map_err(BindError::Missing)?;
        Ok(Self { f, _lib: lib })
    }
}

/// Resolves only whether every FMI 2.0 co-simulation function is exported by the library at
/// `path`; returns the missing names.
pub fn missing_functions(path: &Path) -> Result<Vec<&'static str>, String> {
    use libloading::os::unix::{Library, RTLD_LOCAL, RTLD_NOW};
    // SAFETY: as in `Binding::load`.
    let lib = unsafe { Library::open(Some(path), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE) }.map_err(|e| e.to_string())?;
    Ok(NAMES
        .iter()
        .copied()
        .filter(|n| {
            let sym = format!("{n}\0");
            // SAFETY: only the address is looked up, nothing is called.
            unsafe { lib.get::<*const c_void>(sym.as_bytes()) }.is_err()
        })
        .collect())
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_binding_lists_exactly_the_standard_functions() {
        let ours: Vec<&str> = super::NAMES.to_vec();
        let standard: Vec<&str> = fmu_core::exports::function_names().collect();
        assert_eq!(ours, standard);
    }
}
