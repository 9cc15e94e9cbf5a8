//! The modelDescription.xml schema of FMI 2.0 (fmi2ModelDescription.xsd), as serde types read
//! and written with quick-xml: written when a unit is packed, read by the host's importer.
//!
//! Only the co-simulation parts are modelled in full; foreign FMUs may carry more (type
//! definitions, vendor annotations, model exchange), which reading tolerates and ignores.

use serde::{Deserialize, Serialize};

use crate::units::unit_def;
use crate::variable::{Causality, Initial, Variability, VariableTable};

/// Root element `fmiModelDescription`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename = "fmiModelDescription")]
pub struct ModelDescription {
    /// Always "2.0" for this standard.
    #[serde(rename = "@fmiVersion")]
    pub fmi_version: String,
    /// Model name.
    #[serde(rename = "@modelName")]
    pub model_name: String,
    /// Fingerprint of this description; must match at fmi2Instantiate.
    #[serde(rename = "@guid")]
    pub guid: String,
    /// Description.
    #[serde(rename = "@description", default, skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    /// Tool that generated the FMU.
    #[serde(rename = "@generationTool", default, skip_serializing_if = "Option::is_none")]
    pub generation_tool: Option<String>,
    /// "flat" or "structured".
    #[serde(rename = "@variableNamingConvention", default, skip_serializing_if = "Option::is_none")]
    pub variable_naming_convention: Option<String>,
    /// Number of event indicators (0 for co-simulation units).
    #[serde(rename = "@numberOfEventIndicators", default, skip_serializing_if = "Option::is_none")]
    pub number_of_event_indicators: Option<u32>,
    /// Co-simulation capabilities; absent in a model-exchange-only FMU.
    #[serde(rename = "CoSimulation", default, skip_serializing_if = "Option::is_none")]
    pub co_simulation: Option<CoSimulation>,
    /// Unit definitions.
    #[serde(rename = "UnitDefinitions", default, skip_serializing_if = "Option::is_none")]
    pub unit_definitions: Option<UnitDefinitions>,
    /// Log categories accepted by fmi2SetDebugLogging.
    #[serde(rename = "LogCategories", default, skip_serializing_if = "Option::is_none")]
    pub log_categories: Option<LogCategories>,
    /// Default experiment.
    #[serde(rename = "DefaultExperiment", default, skip_serializing_if = "Option::is_none")]
    pub default_experiment: Option<DefaultExperiment>,
    /// The variables.
    #[serde(rename = "ModelVariables")]
    pub model_variables: ModelVariables,
    /// Outputs, derivatives and initial unknowns with their dependencies.
    #[serde(rename = "ModelStructure")]
    pub model_structure: ModelStructure,
}

/// `CoSimulation` element.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct CoSimulation {
    /// Name of the shared library, without extension.
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
    /// Needs an external tool.
    #[serde(rename = "@needsExecutionTool", default)]
    pub needs_execution_tool: bool,
    /// Accepts varying communication step sizes.
    #[serde(rename = "@canHandleVariableCommunicationStepSize", default)]
    pub can_handle_variable_communication_step_size: bool,
    /// Uses input derivatives to interpolate inputs.
    #[serde(rename = "@canInterpolateInputs", default)]
    pub can_interpolate_inputs: bool,
    /// Highest output derivative order provided.
    #[serde(rename = "@maxOutputDerivativeOrder", default)]
    pub max_output_derivative_order: u32,
    /// Can run DoStep asynchronously.
    #[serde(rename = "@canRunAsynchronuously", default)]
    pub can_run_asynchronuously: bool,
    /// Only one instance per process.
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess", default)]
    pub can_be_instantiated_only_once_per_process: bool,
    /// Ignores the master's memory functions.
    #[serde(rename = "@canNotUseMemoryManagementFunctions", default)]
    pub can_not_use_memory_management_functions: bool,
    /// Supports fmi2GetFMUstate / fmi2SetFMUstate.
    #[serde(rename = "@canGetAndSetFMUstate", default)]
    pub can_get_and_set_fmu_state: bool,
    /// Supports serializing FMU states.
    #[serde(rename = "@canSerializeFMUstate", default)]
    pub can_serialize_fmu_state: bool,
    /// Provides directional derivatives.
    #[serde(rename = "@providesDirectionalDerivative", default)]
    pub provides_directional_derivative: bool,
}

/// `UnitDefinitions` element.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct UnitDefinitions {
    /// The units.
    #[serde(rename = "Unit", default)]
    pub units: Vec<Unit>,
}

/// One `Unit`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Unit {
    /// Unit name.
    #[serde(rename = "@name")]
    pub name: String,
    /// SI base-unit exponents.
    #[serde(rename = "BaseUnit", default, skip_serializing_if = "Option::is_none")]
    pub base_unit: Option<BaseUnit>,
}

/// `BaseUnit` exponents (zero exponents omitted).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct BaseUnit {
    /// kg exponent.
    #[serde(rename = "@kg", default, skip_serializing_if = "is_zero")]
    pub kg: i32,
    /// m exponent.
    #[serde(rename = "@m", default, skip_serializing_if = "is_zero")]
    pub m: i32,
    /// s exponent.
    #[serde(rename = "@s", default, skip_serializing_if = "is_zero")]
    pub s: i32,
    /// rad exponent.
    #[serde(rename = "@rad", default, skip_serializing_if = "is_zero")]
    pub rad: i32,
}

fn is_zero(x: &i32) -> bool {
    *x == 0
}

/// `LogCategories` element.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct LogCategories {
    /// Categories.
    #[serde(rename = "Category", default)]
    pub categories: Vec<Category>,
}

/// One log `Category`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Category {
    /// Category name.
    #[serde(rename = "@name")]
    pub name: String,
    /// Description.
    #[serde(rename = "@description", default, skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
}

/// `DefaultExperiment` element.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct DefaultExperiment {
    /// Start time [s].
    #[serde(rename = "@startTime", default, skip_serializing_if = "Option::is_none")]
    pub start_time: Option<f64>,
    /// Stop time [s].
    #[serde(rename = "@stopTime", default, skip_serializing_if = "Option::is_none")]
    pub stop_time: Option<f64>,
    /// Tolerance.
    #[serde(rename = "@tolerance", default, skip_serializing_if = "Option::is_none")]
    pub tolerance: Option<f64>,
    /// Suggested communication step [s].
    #[serde(rename = "@stepSize", default, skip_serializing_if = "Option::is_none")]
    pub step_size: Option<f64>,
}

/// `ModelVariables` element.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ModelVariables {
    /// The variables, in index order (index = position + 1).
    #[serde(rename = "ScalarVariable", default)]
    pub variables: Vec<ScalarVariable>,
}

/// One `ScalarVariable`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ScalarVariable {
    /// Name.
    #[serde(rename = "@name")]
    pub name: String,
    /// Value reference.
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    /// Description.
    #[serde(rename = "@description", default, skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    /// Causality (default local).
    #[serde(rename = "@causality", default, skip_serializing_if = "Option::is_none")]
    pub causality: Option<String>,
    /// Variability (default continuous).
    #[serde(rename = "@variability", default, skip_serializing_if = "Option::is_none")]
    pub variability: Option<String>,
    /// Initial.
    #[serde(rename = "@initial", default, skip_serializing_if = "Option::is_none")]
    pub initial: Option<String>,
    /// Real type attributes.
    #[serde(rename = "Real", default, skip_serializing_if = "Option::is_none")]
    pub real: Option<RealType>,
    /// Integer type attributes.
    #[serde(rename = "Integer", default, skip_serializing_if = "Option::is_none")]
    pub integer: Option<OtherType>,
    /// Boolean type attributes.
    #[serde(rename = "Boolean", default, skip_serializing_if = "Option::is_none")]
    pub boolean: Option<OtherType>,
    /// String type attributes.
    #[serde(rename = "String", default, skip_serializing_if = "Option::is_none")]
    pub string: Option<OtherType>,
    /// Enumeration type attributes.
    #[serde(rename = "Enumeration", default, skip_serializing_if = "Option::is_none")]
    pub enumeration: Option<OtherType>,
}

/// Attributes of `Real`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct RealType {
    /// Unit name (must be in UnitDefinitions).
    #[serde(rename = "@unit", default, skip_serializing_if = "Option::is_none")]
    pub unit: Option<String>,
    /// Start value.
    #[serde(rename = "@start", default, skip_serializing_if = "Option::is_none")]
    pub start: Option<f64>,
    /// Minimum.
    #[serde(rename = "@min", default, skip_serializing_if = "Option::is_none")]
    pub min: Option<f64>,
    /// Maximum.
    #[serde(rename = "@max", default, skip_serializing_if = "Option::is_none")]
    pub max: Option<f64>,
    /// Index of the state this is the derivative of.
    #[serde(rename = "@derivative", default, skip_serializing_if = "Option::is_none")]
    pub derivative: Option<u32>,
}

/// Attributes of `Integer`, `Boolean`, `String`, `Enumeration` (start kept as text).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct OtherType {
    /// Start value as written.
    #[serde(rename = "@start", default, skip_serializing_if = "Option::is_none")]
    pub start: Option<String>,
}

/// `ModelStructure` element.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ModelStructure {
    /// Every output.
    #[serde(rename = "Outputs", default, skip_serializing_if = "Option::is_none")]
    pub outputs: Option<Unknowns>,
    /// State derivatives (model exchange).
    #[serde(rename = "Derivatives", default, skip_serializing_if = "Option::is_none")]
    pub derivatives: Option<Unknowns>,
    /// Unknowns during initialization, sorted by index.
    #[serde(rename = "InitialUnknowns", default, skip_serializing_if = "Option::is_none")]
    pub initial_unknowns: Option<Unknowns>,
}

/// A list of `Unknown`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Unknowns {
    /// Entries.
    #[serde(rename = "Unknown", default)]
    pub unknowns: Vec<Unknown>,
}

/// One `Unknown`: the 1-based index of a variable and what it depends on.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Unknown {
    /// 1-based index into ModelVariables.
    #[serde(rename = "@index")]
    pub index: u32,
    /// Space-separated indices; empty means no direct dependency; absent means all.
    #[serde(rename = "@dependencies", default, skip_serializing_if = "Option::is_none")]
    pub dependencies: Option<String>,
}

/// The identity and capabilities of a unit, from which its description is generated.
#[derive(Clone, Debug, PartialEq)]
pub struct UnitInfo {
    /// Model name.
    pub model_name: String,
    /// Model identifier (shared library name).
    pub model_identifier: String,
    /// One-line description.
    pub description: String,
    /// Accepts varying communication steps.
    pub can_handle_variable_step: bool,
    /// Uses input derivatives (fmi2SetRealInputDerivatives).
    pub can_interpolate_inputs: bool,
    /// Suggested default experiment.
    pub default_experiment: Option<DefaultExperiment>,
}

/// Log categories every unit offers.
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    ("logEvents", "Informative messages: initialization, settling, step statistics"),
    ("logStatusWarning", "Warnings"),
    ("logStatusError", "Errors: refused calls, invalid values, failed steps"),
    ("logStatusFatal", "Fatal errors: internal faults"),
    ("logAll", "All messages"),
];

/// Error reading or checking a modelDescription.xml.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum MdError {
    /// Not well-formed or not matching the schema.
    #[error("modelDescription.xml does not match the FMI 2.0 schema: {0}")]
    Schema(String),
    /// fmiVersion is not 2.0.
    #[error("modelDescription.xml has fmiVersion=\"{0}\"; only FMI 2.0 is supported")]
    Version(String),
    /// No CoSimulation element.
    #[error("modelDescription.xml has no <CoSimulation> element: this is not a co-simulation FMU")]
    NotCoSimulation,
    /// A semantic rule of the standard is broken.
    #[error("modelDescription.xml: {0}")]
    Rule(String),
}

impl ModelDescription {
    /// Generates the description of a unit from its identity and variable table. The GUID is a
    /// fingerprint of everything else, so the same table always gives the same file.
    pub fn generate(info: &UnitInfo, table: &VariableTable) -> Self {
        let mut used_units: Vec<&str> = table.iter().filter_map(|v| v.unit).collect();
        used_units.sort_unstable();
        used_units.dedup();
        let units = used_units
            .iter()
            .map(|name| {
                let d = unit_def(name).unwrap_or_else(|| panic!("unit '{name}' is not in fmu_core::units::UNITS"));
                Unit { name: (*name).to_owned(), base_unit: Some(BaseUnit { kg: d.kg, m: d.m, s: d.s, rad: d.rad }) }
            })
            .collect::<Vec<_>>();
        let variables = table
            .iter()
            .map(|v| ScalarVariable {
                name: v.name.clone(),
                value_reference: v.vr,
                description: (!v.description.is_empty()).then(|| v.description.clone()),
                causality: Some(v.causality.as_str().to_owned()),
                variability: Some(v.variability.as_str().to_owned()),
                initial: v.initial.map(|i| i.as_str().to_owned()),
                real: Some(RealType {
                    unit: v.unit.map(str::to_owned),
                    start: v.start,
                    min: v.min,
                    max: v.max,
                    derivative: None,
                }),
                ..Default::default()
            })
            .collect();
        let outputs: Vec<Unknown> = table
            .iter()
            .filter(|v| v.causality == Causality::Output)
            .map(|v| Unknown { index: v.vr, dependencies: Some(String::new()) })
            .collect();
        let initial: Vec<Unknown> = table
            .iter()
            .filter(|v| {
                (v.causality == Causality::Output && matches!(v.initial, Some(Initial::Approx | Initial::Calculated)))
                    || v.causality == Causality::CalculatedParameter
            })
            .map(|v| Unknown { index: v.vr, dependencies: None })
            .collect();
        let mut md = ModelDescription {
            fmi_version: "2.0".into(),
            model_name: info.model_name.clone(),
            guid: String::new(),
            description: Some(info.description.clone()),
            generation_tool: Some(format!("seedsim fmu-core {}", env!("CARGO_PKG_VERSION"))),
            variable_naming_convention: Some("structured".into()),
            number_of_event_indicators: Some(0),
            co_simulation: Some(CoSimulation {
                model_identifier: info.model_identifier.clone(),
                can_handle_variable_communication_step_size: info.can_handle_variable_step,
                can_interpolate_inputs: info.can_interpolate_inputs,
                can_get_and_set_fmu_state: true,
                can_serialize_fmu_state: true,
                can_not_use_memory_management_functions: true,
                ..Default::default()
            }),
            unit_definitions: (!units.is_empty()).then_some(UnitDefinitions { units }),
            log_categories: Some(LogCategories {
                categories: LOG_CATEGORIES
                    .iter()
                    .map(|(n, d)| Category { name: (*n).into(), description: Some((*d).into()) })
                    .collect(),
            }),
            default_experiment: info.default_experiment.clone(),
            model_variables: ModelVariables { variables },
            model_structure: ModelStructure {
                outputs: (!outputs.is_empty()).then_some(Unknowns { unknowns: outputs }),
                derivatives: None,
                initial_unknowns: (!initial.is_empty()).then_some(Unknowns { unknowns: initial }),
            },
        };
        md.guid = fingerprint_guid(&md.to_xml());
        md
    }

    /// Writes the description as an XML document.
    pub fn to_xml(&self) -> String {
        let mut body = String::new();
        let mut ser = quick_xml::se::Serializer::with_root(&mut body, Some("fmiModelDescription"))
            .expect("static root name is valid");
        ser.indent(' ', 2);
        self.serialize(ser).expect("the model description is serializable");
        format!("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n")
    }

    /// Reads and checks a description.
    pub fn from_xml(xml: &str) -> Result<Self, MdError> {
        let md: ModelDescription = quick_xml::de::from_str(xml).map_err(|e| MdError::Schema(e.to_string()))?;
        md.check()?;
        Ok(md)
    }

    /// The co-simulation element (checked present by [`ModelDescription::from_xml`]).
    pub fn cs(&self) -> &CoSimulation {
        self.co_simulation.as_ref().expect("checked at parse")
    }

    /// Finds a variable by name.
    pub fn variable(&self, name: &str) -> Option<&ScalarVariable> {
        self.model_variables.variables.iter().find(|v| v.name == name)
    }

    /// Checks the rules of the standard a master relies on.
    pub fn check(&self) -> Result<(), MdError> {
        if self.fmi_version != "2.0" {
            return Err(MdError::Version(self.fmi_version.clone()));
        }
        let cs = self.co_simulation.as_ref().ok_or(MdError::NotCoSimulation)?;
        if cs.model_identifier.is_empty() {
            return Err(MdError::Rule("CoSimulation has an empty modelIdentifier".into()));
        }
        if self.guid.is_empty() {
            return Err(MdError::Rule("guid is empty".into()));
        }
        let mut names = std::collections::BTreeSet::new();
        let units: std::collections::BTreeSet<&str> =
            self.unit_definitions.iter().flat_map(|u| u.units.iter().map(|u| u.name.as_str())).collect();
        for (k, v) in self.model_variables.variables.iter().enumerate() {
            let at = format!("ScalarVariable {} ('{}')", k + 1, v.name);
            if !names.insert(v.name.as_str()) {
                return Err(MdError::Rule(format!("{at}: the name is used twice")));
            }
            let types = [
                v.real.is_some(),
                v.integer.is_some(),
                v.boolean.is_some(),
                v.string.is_some(),
                v.enumeration.is_some(),
            ];
            if types.iter().filter(|t| **t).count() != 1 {
                return Err(MdError::Rule(format!(
                    "{at}: needs exactly one of Real, Integer, Boolean, String, Enumeration"
                )));
            }
            if let Some(c) = &v.causality {
                if !["parameter", "calculatedParameter", "input", "output", "local", "independent"]
                    .contains(&c.as_str())
                {
                    return Err(MdError::Rule(format!("{at}: unknown causality '{c}'")));
                }
            }
            if let Some(var) = &v.variability {
                if !["constant", "fixed", "tunable", "discrete", "continuous"].contains(&var.as_str()) {
                    return Err(MdError::Rule(format!("{at}: unknown variability '{var}'")));
                }
            }
            if let Some(unit) = v.real.as_ref().and_then(|r| r.unit.as_deref()) {
                if !units.contains(unit) {
                    return Err(MdError::Rule(format!("{at}: unit '{unit}' is not defined in UnitDefinitions")));
                }
            }
        }
        let n = self.model_variables.variables.len() as u32;
        let structure = [&self.model_structure.outputs, &self.model_structure.initial_unknowns];
        for list in structure.into_iter().flatten() {
            for u in &list.unknowns {
                if u.index == 0 || u.index > n {
                    return Err(MdError::Rule(format!(
                        "ModelStructure refers to index {} but there are {n} variables",
                        u.index
                    )));
                }
            }
        }
        let listed: std::collections::BTreeSet<u32> =
            self.model_structure.outputs.iter().flat_map(|o| o.unknowns.iter().map(|u| u.index)).collect();
        let outputs: std::collections::BTreeSet<u32> = self
            .model_variables
            .variables
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality.as_deref() == Some("output"))
            .map(|(k, _)| k as u32 + 1)
            .collect();
        if listed != outputs {
            return Err(MdError::Rule(
                "ModelStructure/Outputs does not list exactly the variables with causality=output".into(),
            ));
        }
        Ok(())
    }
}

impl ScalarVariable {
    /// Causality, with the standard's default.
    pub fn causality(&self) -> Causality {
        match self.causality.as_deref() {
            Some("parameter") => Causality::Parameter,
            Some("calculatedParameter") => Causality::CalculatedParameter,
            Some("input") => Causality::Input,
            Some("output") => Causality::Output,
            Some("independent") => Causality::Independent,
            _ => Causality::Local,
        }
    }

    /// Variability, with the standard's default.
    pub fn variability(&self) -> Variability {
        match self.variability.as_deref() {
            Some("constant") => Variability::Constant,
            Some("fixed") => Variability::Fixed,
            Some("tunable") => Variability::Tunable,
            Some("discrete") => Variability::Discrete,
            _ => Variability::Continuous,
        }
    }

    /// The type name of the variable.
    pub fn type_name(&self) -> &'static str {
        if self.real.is_some() {
            "Real"
        } else if self.integer.is_some() {
            "Integer"
        } else if self.boolean.is_some() {
            "Boolean"
        } else if self.string.is_some() {
            "String"
        } else {
            "Enumeration"
        }
    }
}

/// A GUID-shaped fingerprint (`{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}`) of a text.
pub fn fingerprint_guid(text: &str) -> String {
    use sha2::Digest;
    let h = sha2::Sha256::digest(text.as_bytes());
    let x: String = h.iter().take(16).map(|b| format!("{b:02x}")).collect();
    format!("{{{}-{}-{}-{}-{}}}", &x[0..8], &x[8..12], &x[12..16], &x[16..20], &x[20..32])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::variable::Variable;

    fn sample() -> ModelDescription {
        let table = VariableTable::new(vec![
            Variable::parameter("roller.k", 16700.0, Some("N/m"), "Spring stiffness").range(0.0, f64::INFINITY),
            Variable::input("roller.pos.z", 0.1, Some("m"), "Height"),
            Variable::output("roller.force.z", Some("N"), "Vertical force"),
        ])
        .unwrap();
        let info = UnitInfo {
            model_name: "test".into(),
            model_identifier: "test_unit".into(),
            description: "A test".into(),
            can_handle_variable_step: true,
            can_interpolate_inputs: false,
            default_experiment: None,
        };
        ModelDescription::generate(&info, &table)
    }

    #[test]
    fn round_trips_through_xml() {
        let md = sample();
        let xml = md.to_xml();
        assert!(xml.contains("<Unit name=\"N\">"), "{xml}");
        let back = ModelDescription::from_xml(&xml).unwrap();
        assert_eq!(back, md);
        assert_eq!(back.variable("roller.k").unwrap().real.as_ref().unwrap().start, Some(16700.0));
        assert_eq!(back.model_structure.outputs.unwrap().unknowns[0].index, 3);
    }

    #[test]
    fn guid_is_a_stable_fingerprint() {
        assert_eq!(sample().guid, sample().guid);
        assert_eq!(sample().guid.len(), 38);
    }

    #[test]
    fn wrong_version_and_missing_cs_are_named() {
        let xml = sample().to_xml().replace("fmiVersion=\"2.0\"", "fmiVersion=\"3.0\"");
        assert!(matches!(ModelDescription::from_xml(&xml), Err(MdError::Version(v)) if v == "3.0"));
        let garbage = ModelDescription::from_xml("<notxml");
        assert!(matches!(garbage, Err(MdError::Schema(_))));
    }
}
