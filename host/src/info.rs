//! The text of `seedsim info <FMU>`, after `fmpy info`: identity, capabilities, default
//! experiment and a table of the variables (name, causality, variability, start, unit,
//! description). Read from the archive only; the binary is not loaded.

use std::fmt::Write;

use fmu_core::md::ModelDescription;

/// The info text for a model description and the archive's entries.
pub fn info_text(md: &ModelDescription, entries: &[String]) -> String {
    let mut s = String::new();
    let mut platforms: Vec<&str> = entries
        .iter()
        .filter_map(|e| e.strip_prefix("binaries/"))
        .filter_map(|e| e.split_once('/').map(|p| p.0))
        .collect();
    platforms.sort_unstable();
    platforms.dedup();
    let cs = md.cs();
    let row = |s: &mut String, k: &str, v: &str| {
        let _ = writeln!(s, "  {k:<26} {v}");
    };
    s.push_str("Model Info\n\n");
    row(&mut s, "FMI Version", &md.fmi_version);
    row(&mut s, "FMI Type", if md.co_simulation.is_some() { "Co-Simulation" } else { "-" });
    row(&mut s, "Model Name", &md.model_name);
    row(&mut s, "Model Identifier", &cs.model_identifier);
    row(&mut s, "Description", md.description.as_deref().unwrap_or("-"));
    row(&mut s, "GUID", &md.guid);
    row(&mut s, "Generation Tool", md.generation_tool.as_deref().unwrap_or("-"));
    row(&mut s, "Platforms", &if platforms.is_empty() { "-".to_owned() } else { platforms.join(", ") });
    row(&mut s, "Variables", &md.model_variables.variables.len().to_string());
    row(&mut s, "Naming Convention", md.variable_naming_convention.as_deref().unwrap_or("flat"));
    s.push_str("\nCapabilities\n\n");
    for (k, v) in [
        ("needsExecutionTool", cs.needs_execution_tool),
        ("canHandleVariableCommunicationStepSize", cs.can_handle_variable_communication_step_size),
        ("canInterpolateInputs", cs.can_interpolate_inputs),
        ("canRunAsynchronuously", cs.can_run_asynchronuously),
        ("canBeInstantiatedOnlyOncePerProcess", cs.can_be_instantiated_only_once_per_process),
        ("canNotUseMemoryManagementFunctions", cs.can_not_use_memory_management_functions),
        ("canGetAndSetFMUstate", cs.can_get_and_set_fmu_state),
        ("canSerializeFMUstate", cs.can_serialize_fmu_state),
        ("providesDirectionalDerivative", cs.provides_directional_derivative),
    ] {
        let _ = writeln!(s, "  {k:<40} {v}");
    }
    let _ = writeln!(s, "  {:<40} {}", "maxOutputDerivativeOrder", cs.max_output_derivative_order);
    if let Some(d) = &md.default_experiment {
        s.push_str("\nDefault Experiment\n\n");
        let opt = |x: Option<f64>| x.map_or_else(|| "-".to_owned(), |v| v.to_string());
        row(&mut s, "Start Time", &opt(d.start_time));
        row(&mut s, "Stop Time", &opt(d.stop_time));
        row(&mut s, "Tolerance", &opt(d.tolerance));
        row(&mut s, "Step Size", &opt(d.step_size));
    }
    s.push_str("\nVariables\n\n");
    let mut rows = vec![[
        "Name".to_owned(),
        "Causality".into(),
        "Variability".into(),
        "Type".into(),
        "Start".into(),
        "Unit".into(),
        "Description".into(),
    ]];
    for v in &md.model_variables.variables {
        let start = v
            .real
            .as_ref()
            .and_then(|r| r.start.map(|x| x.to_string()))
            .or_else(|| {
                [&v.integer, &v.boolean, &v.string, &v.enumeration].into_iter().flatten().find_map(|o| o.start.clone())
            })
            .unwrap_or_default();
        let unit = v.real.as_ref().and_then(|r| r.unit.clone()).unwrap_or_default();
        rows.push([
            v.name.clone(),
            v.causality().as_str().to_owned(),
            v.variability().as_str().to_owned(),
            v.type_name().to_owned(),
            start,
            unit,
            v.description.clone().unwrap_or_default(),
        ]);
    }
    let widths: Vec<usize> = (0..6).map(|k| rows.iter().map(|r| r[k].chars().count()).max().unwrap_or(0)).collect();
    for r in &rows {
        let mut line = String::from("  ");
        for (k, w) in widths.iter().enumerate() {
            let _ = write!(line, "{:<w$}  ", r[k], w = *w);
        }
        line.push_str(&r[6]);
        s.push_str(line.trim_end());
        s.push('\n');
    }
    s
}
