//! Generator of a unit's `fmi2_exports.rs`: the 34 `#[no_mangle]` FMI 2.0 co-simulation
//! functions (FMI 2.0.5 §2.1, §4.2), each forwarding to [`crate::abi`], plus
//! `fmuCoreModelDescription`. The signature list below is the one place the C ABI is written;
//! a unit checks in the generated file (so cbindgen can read real functions and make the C
//! header) and a test fails when the checked-in file differs from [`source`].

/// The 34 functions: (name, C parameters as Rust, return type, body).
const FUNCTIONS: &[(&str, &str, &str, &str)] = &[
    ("fmi2GetTypesPlatform", "", "*const c_char", "abi::get_types_platform()"),
    ("fmi2GetVersion", "", "*const c_char", "abi::get_version()"),
    ("fmi2SetDebugLogging", "c: fmi2Component, loggingOn: fmi2Boolean, nCategories: usize, categories: *const fmi2String", "fmi2Status", "abi::set_debug_logging::<U>(c, loggingOn, nCategories, categories)"),
    ("fmi2Instantiate", "instanceName: fmi2String, fmuType: fmi2Type, fmuGUID: fmi2String, fmuResourceLocation: fmi2String, functions: *const fmi2CallbackFunctions, visible: fmi2Boolean, loggingOn: fmi2Boolean", "fmi2Component", "abi::instantiate::<U>(instanceName, fmuType, fmuGUID, fmuResourceLocation, functions, visible, loggingOn)"),
    ("fmi2FreeInstance", "c: fmi2Component", "", "abi::free_instance::<U>(c)"),
    ("fmi2SetupExperiment", "c: fmi2Component, toleranceDefined: fmi2Boolean, tolerance: fmi2Real, startTime: fmi2Real, stopTimeDefined: fmi2Boolean, stopTime: fmi2Real", "fmi2Status", "abi::setup_experiment::<U>(c, toleranceDefined, tolerance, startTime, stopTimeDefined, stopTime)"),
    ("fmi2EnterInitializationMode", "c: fmi2Component", "fmi2Status", "abi::enter_initialization_mode::<U>(c)"),
    ("fmi2ExitInitializationMode", "c: fmi2Component", "fmi2Status", "abi::exit_initialization_mode::<U>(c)"),
    ("fmi2Terminate", "c: fmi2Component", "fmi2Status", "abi::terminate::<U>(c)"),
    ("fmi2Reset", "c: fmi2Component", "fmi2Status", "abi::reset::<U>(c)"),
    ("fmi2GetReal", "c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Real", "fmi2Status", "abi::get_real::<U>(c, vr, nvr, value)"),
    ("fmi2GetInteger", "c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, _value: *mut fmi2Integer", "fmi2Status", "abi::other_type::<U>(c, \"fmi2GetInteger\", vr, nvr, false)"),
    ("fmi2GetBoolean", "c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, _value: *mut fmi2Boolean", "fmi2Status", "abi::other_type::<U>(c, \"fmi2GetBoolean\", vr, nvr, false)"),
    ("fmi2GetString", "c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, _value: *mut fmi2String", "fmi2Status", "abi::other_type::<U>(c, \"fmi2GetString\", vr, nvr, false)"),
    ("fmi2SetReal", "c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Real", "fmi2Status", "abi::set_real::<U>(c, vr, nvr, value)"),
    ("fmi2SetInteger", "c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, _value: *const fmi2Integer", "fmi2Status", "abi::other_type::<U>(c, \"fmi2SetInteger\", vr, nvr, true)"),
    ("fmi2SetBoolean", "c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, _value: *const fmi2Boolean", "fmi2Status", "abi::other_type::<U>(c, \"fmi2SetBoolean\", vr, nvr, true)"),
    ("fmi2SetString", "c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, _value: *const fmi2String", "fmi2Status", "abi::other_type::<U>(c, \"fmi2SetString\", vr, nvr, true)"),
    ("fmi2GetFMUstate", "c: fmi2Component, FMUstate: *mut fmi2FMUstate", "fmi2Status", "abi::get_fmu_state::<U>(c, FMUstate)"),
    ("fmi2SetFMUstate", "c: fmi2Component, FMUstate: fmi2FMUstate", "fmi2Status", "abi::set_fmu_state::<U>(c, FMUstate)"),
    ("fmi2FreeFMUstate", "c: fmi2Component, FMUstate: *mut fmi2FMUstate", "fmi2Status", "abi::free_fmu_state::<U>(c, FMUstate)"),
    ("fmi2SerializedFMUstateSize", "c: fmi2Component, FMUstate: fmi2FMUstate, size: *mut usize", "fmi2Status", "abi::serialized_fmu_state_size::<U>(c, FMUstate, size)"),
    ("fmi2SerializeFMUstate", "c: fmi2Component, FMUstate: fmi2FMUstate, serializedState: *mut fmi2Byte, size: usize", "fmi2Status", "abi::serialize_fmu_state::<U>(c, FMUstate, serializedState, size)"),
    ("fmi2DeSerializeFMUstate", "c: fmi2Component, serializedState: *const fmi2Byte, size: usize, FMUstate: *mut fmi2FMUstate", "fmi2Status", "abi::deserialize_fmu_state::<U>(c, serializedState, size, FMUstate)"),
    ("fmi2GetDirectionalDerivative", "c: fmi2Component, _vUnknown_ref: *const fmi2ValueReference, _nUnknown: usize, _vKnown_ref: *const fmi2ValueReference, _nKnown: usize, _dvKnown: *const fmi2Real, _dvUnknown: *mut fmi2Real", "fmi2Status", "abi::get_directional_derivative::<U>(c)"),
    ("fmi2SetRealInputDerivatives", "c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, order: *const fmi2Integer, value: *const fmi2Real", "fmi2Status", "abi::set_real_input_derivatives::<U>(c, vr, nvr, order, value)"),
    ("fmi2GetRealOutputDerivatives", "c: fmi2Component, _vr: *const fmi2ValueReference, _nvr: usize, _order: *const fmi2Integer, _value: *mut fmi2Real", "fmi2Status", "abi::get_real_output_derivatives::<U>(c)"),
    ("fmi2DoStep", "c: fmi2Component, currentCommunicationPoint: fmi2Real, communicationStepSize: fmi2Real, noSetFMUStatePriorToCurrentPoint: fmi2Boolean", "fmi2Status", "abi::do_step::<U>(c, currentCommunicationPoint, communicationStepSize, noSetFMUStatePriorToCurrentPoint)"),
    ("fmi2CancelStep", "c: fmi2Component", "fmi2Status", "abi::cancel_step::<U>(c)"),
    ("fmi2GetStatus", "c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Status", "fmi2Status", "abi::get_status::<U>(c, s, value)"),
    ("fmi2GetRealStatus", "c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Real", "fmi2Status", "abi::get_real_status::<U>(c, s, value)"),
    ("fmi2GetIntegerStatus", "c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Integer", "fmi2Status", "abi::get_integer_status::<U>(c, s, value)"),
    ("fmi2GetBooleanStatus", "c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Boolean", "fmi2Status", "abi::get_boolean_status::<U>(c, s, value)"),
    ("fmi2GetStringStatus", "c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2String", "fmi2Status", "abi::get_string_status::<U>(c, s, value)"),
];

/// Names of the 34 FMI 2.0 co-simulation functions, in the order of the standard.
pub fn function_names() -> impl Iterator<Item = &'static str> {
    FUNCTIONS.iter().map(|f| f.0)
}

/// The Rust source of a unit's exports; `unit_type` is the path of its [`crate::Unit`] type
/// as seen from the unit crate's root, e.g. `crate::fmu::DemUnit`.
pub fn source(unit_type: &str) -> String {
    let mut s = String::new();
    s.push_str("//! The FMI 2.0 co-simulation C ABI of this unit: one symbol per function, forwarding to\n");
    s.push_str("//! `fmu_core::abi`. Generated by `fmu_core::exports::source`; do not edit by hand (the\n");
    s.push_str("//! `exports_are_fresh` test regenerates and compares; run it with UPDATE_GENERATED=1 to\n");
    s.push_str("//! rewrite this file).\n\n");
    s.push_str(
        "#![allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments, unsafe_op_in_unsafe_fn)]\n\n",
    );
    s.push_str("use std::os::raw::c_char;\n\n");
    s.push_str("use fmu_core::abi;\n");
    s.push_str("use fmu_core::types::*;\n\n");
    s.push_str(&format!("type U = {unit_type};\n"));
    for (name, params, ret, body) in FUNCTIONS {
        let ret = if ret.is_empty() { String::new() } else { format!(" -> {ret}") };
        let unsafety = if params.is_empty() { "" } else { "unsafe " };
        s.push_str(&format!("\n/// `{name}` of the FMI 2.0 standard.\n#[no_mangle]\npub {unsafety}extern \"C\" fn {name}({params}){ret} {{\n    {body}\n}}\n"));
    }
    s.push_str("\n/// Writes this unit's modelDescription.xml for a resources directory into `buffer`; returns its\n");
    s.push_str("/// length, or minus the length of an error message written instead (see `fmu_core::abi::model_description`).\n");
    s.push_str("#[no_mangle]\npub unsafe extern \"C\" fn fmuCoreModelDescription(resourcesDir: *const c_char, buffer: *mut c_char, size: usize) -> i64 {\n");
    s.push_str("    abi::model_description::<U>(resourcesDir, buffer, size)\n}\n");
    s
}

/// Compares a checked-in generated file with what the generator produces now; with the
/// environment variable `UPDATE_GENERATED=1` rewrites it instead. Returns an error describing
/// the first differing line.
pub fn check_generated(path: &std::path::Path, expected: &str) -> Result<(), String> {
    let current = std::fs::read_to_string(path).unwrap_or_default();
    if current == expected {
        return Ok(());
    }
    if std::env::var("UPDATE_GENERATED").as_deref() == Ok("1") {
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        }
        return std::fs::write(path, expected).map_err(|e| format!("{}: {e}", path.display()));
    }
    let line = current
        .lines()
        .zip(expected.lines())
        .position(|(a, b)| a != b)
        .map_or_else(|| current.lines().count().min(expected.lines().count()) + 1, |k| k + 1);
    Err(format!(
        "{} is stale: it differs from the generated text at line {line}; run the tests with UPDATE_GENERATED=1 to regenerate",
        path.display()
    ))
}

#[cfg(test)]
mod tests {
    #[test]
    fn exactly_the_34_functions_of_the_standard() {
        let names: Vec<_> = super::function_names().collect();
        assert_eq!(names.len(), 34);
        let unique: std::collections::BTreeSet<_> = names.iter().collect();
        assert_eq!(unique.len(), 34);
        assert!(names.contains(&"fmi2CancelStep") && names.contains(&"fmi2DeSerializeFMUstate"));
    }
}
