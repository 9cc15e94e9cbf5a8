//! `seedsim validate`: the structure checks of an FMU and of a system.
//!
//! An FMU: a safe zip archive with a modelDescription.xml that fmu-core reads and checks
//! (schema, fmiVersion 2.0, co-simulation, unique names, defined units, `Outputs` listing
//! exactly the outputs), plus the rules of FMI 2.0.5 §2.2.7 on start values and `initial`,
//! sorted `ModelStructure` lists, and a linux64 binary exporting the 34 functions (a binary that
//! cannot be loaded into this process, such as one expecting an embedding interpreter, is a
//! warning, since its exports cannot be listed then).

use std::path::Path;

use fmu_core::md::ModelDescription;
use fmu_core::variable::{Causality, Variability};

use crate::fmu::{archive, binding, FmuError};

/// The findings of a check.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Report {
    /// Rules broken.
    pub errors: Vec<String>,
    /// Things worth knowing that break no rule.
    pub warnings: Vec<String>,
}

impl Report {
    /// Whether no rule is broken.
    pub fn ok(&self) -> bool {
        self.errors.is_empty()
    }
}

/// The §2.2.7 rules on a description that fmu-core's reader does not already check.
pub fn description_rules(md: &ModelDescription) -> Vec<String> {
    let mut e = Vec::new();
    for (k, v) in md.model_variables.variables.iter().enumerate() {
        let at = format!("ScalarVariable {} ('{}')", k + 1, v.name);
        let has_start = v.real.as_ref().is_some_and(|r| r.start.is_some())
            || [&v.integer, &v.boolean, &v.string, &v.enumeration].into_iter().flatten().any(|o| o.start.is_some());
        let initial = v.initial.as_deref();
        match (v.causality(), v.variability()) {
            (Causality::Input, _) if !has_start => e.push(format!("{at}: an input needs a start value")),
            (Causality::Input, _) if initial.is_some() => {
                e.push(format!("{at}: an input may not have an initial attribute"))
            }
            (Causality::Parameter, Variability::Fixed | Variability::Tunable) => {
                if !has_start {
                    e.push(format!("{at}: a parameter needs a start value"));
                }
                if initial.is_some_and(|i| i != "exact") {
                    e.push(format!(
                        "{at}: a parameter must have initial=\"exact\" (it has \"{}\")",
                        initial.unwrap_or_default()
                    ));
                }
            }
            (
                Causality::Parameter | Causality::CalculatedParameter,
                Variability::Constant | Variability::Discrete | Variability::Continuous,
            ) => e.push(format!(
                "{at}: causality {} cannot have variability {}",
                v.causality().as_str(),
                v.variability().as_str()
            )),
            (_, Variability::Constant) if !has_start => e.push(format!("{at}: a constant needs a start value")),
            _ => {}
        }
        if initial == Some("calculated") && has_start {
            e.push(format!("{at}: initial=\"calculated\" forbids a start value"));
        }
        if v.causality() == Causality::Independent && has_start {
            e.push(format!("{at}: the independent variable may not have a start value"));
        }
    }
    let ms = &md.model_structure;
    for (name, list) in
        [("Outputs", &ms.outputs), ("Derivatives", &ms.derivatives), ("InitialUnknowns", &ms.initial_unknowns)]
    {
        if let Some(l) = list {
            if l.unknowns.windows(2).any(|w| w[0].index >= w[1].index) {
                e.push(format!("ModelStructure/{name} is not sorted by strictly increasing index"));
            }
        }
    }
    e
}

/// Checks the FMU file at `path`.
pub fn check_fmu(path: &Path) -> Report {
    let mut r = Report::default();
    let md = match crate::fmu::Fmu::read_model_description(path) {
        Ok(md) => md,
        Err(e) => {
            r.errors.push(e.to_string());
            return r;
        }
    };
    r.errors.extend(description_rules(&md));
    let unpacked = match archive::unpack(path) {
        Ok(u) => u,
        Err(e) => {
            r.errors.push(e.to_string());
            return r;
        }
    };
    let rel = format!("binaries/{}/{}.so", crate::fmu::PLATFORM, md.cs().model_identifier);
    let lib = unpacked.dir().join(&rel);
    if !lib.is_file() {
        let found: Vec<String> = unpacked.entries.iter().filter(|e| e.starts_with("binaries/")).cloned().collect();
        r.errors.push(FmuError::MissingBinary { path: path.to_owned(), expected: rel, found }.to_string());
        return r;
    }
    match binding::missing_functions(&lib) {
        Ok(missing) if missing.is_empty() => {}
        Ok(missing) => r.errors.push(format!("{}: {rel} does not export {}", path.display(), missing.join(", "))),
        Err(e) => r.warnings.push(format!(
            "{}: {rel} cannot be loaded into this process, so its exported functions were not checked: {e}",
            path.display()
        )),
    }
    if md.cs().needs_execution_tool {
        r.warnings
            .push(format!("{}: needsExecutionTool=\"true\": the FMU needs a tool outside the archive", path.display()));
    }
    r
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn start_and_initial_rules() {
        let xml = r#"<fmiModelDescription fmiVersion="2.0" modelName="m" guid="g">
  <CoSimulation modelIdentifier="m"/>
  <ModelVariables>
    <ScalarVariable name="u" valueReference="1" causality="input"><Real/></ScalarVariable>
    <ScalarVariable name="p" valueReference="2" causality="parameter" variability="fixed" initial="approx"><Real start="1"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="3" causality="output" initial="calculated"><Real start="1"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure><Outputs><Unknown index="3"/></Outputs></ModelStructure>
</fmiModelDescription>"#;
        let md = ModelDescription::from_xml(xml).unwrap();
        let e = description_rules(&md);
        assert_eq!(e.len(), 3, "{e:?}");
        assert!(e[0].contains("'u'") && e[0].contains("start"));
        assert!(e[1].contains("'p'") && e[1].contains("exact"));
        assert!(e[2].contains("'y'") && e[2].contains("forbids a start"));
    }
}
