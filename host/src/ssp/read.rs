//! Reading a System Structure Description (SSP 1.0/2.0 `.ssd`) into a [`System`].
//!
//! Elements are matched by local name within the SSP namespaces (`…/SystemStructureDescription`,
//! `…/SystemStructureCommon`, `…/SystemStructureParameterValues`), whatever prefixes the file
//! binds them to. What is read:
//! - `ssd:SystemStructureDescription` → the system name (that of `ssd:System` if the root has
//!   none); `ssd:System` `description`;
//! - `ssd:DefaultExperiment` `startTime`, `stopTime` (needed), and the step: from our
//!   `org.seedsim.system` annotation, else from libcosim's `com.opensimulationplatform`
//!   annotation (`osp:FixedStepAlgorithm baseStepSize`);
//! - every `ssd:Component` of `ssd:Elements` → a component (`source` → `fmu`, relative to the
//!   .ssd; only FMUs, `type` application/x-fmu-sharedlibrary); its `ssd:ParameterBindings`, inline
//!   (`ssd:ParameterValues`/`ssv:ParameterSet`) or from an `.ssv` file (`source`, relative to
//!   the .ssd), `ssv:Real` values only; a `prefix` is taken off the parameter names;
//! - every `ssd:Connection` → a connection `startElement.startConnector` →
//!   `endElement.endConnector`; a connector declared with another type than `ssc:Real` is refused;
//! - our annotations (type `org.seedsim.system` on `ssd:System`, `org.seedsim.component` on a
//!   component), whose text is TOML holding what SSD has no element for (the algorithm
//!   settings, couplings, power bonds, recorded signals, the unit a component is packed from).
//!   The connections a coupling expands into are then not listed again as `[[connection]]`s.
//!
//! Errors name the file, the line, the element and the attribute.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use super::dom::{self, Element};
use super::{ComponentSettings, SspError, SystemSettings, COMPONENT_ANNOTATION, OSP_ANNOTATION, SYSTEM_ANNOTATION};
use crate::system::{Component, Connection, Experiment, Output, System, VarRef};

/// The namespace suffixes of the SSP standard's schemas (after `http://ssp-standard.org/SSP1/`).
const SSD_NS: &str = "SystemStructureDescription";

struct Ctx<'a> {
    path: &'a Path,
}

impl Ctx<'_> {
    fn err(&self, el: &Element, message: impl Into<String>) -> SspError {
        SspError::Content {
            path: self.path.to_owned(),
            line: el.line,
            element: el.name.clone(),
            message: message.into(),
        }
    }

    fn required<'e>(&self, el: &'e Element, attr: &str) -> Result<&'e str, SspError> {
        el.attribute(attr).ok_or_else(|| self.err(el, format!("the attribute '{attr}' is missing")))
    }

    fn number(&self, el: &Element, attr: &str) -> Result<Option<f64>, SspError> {
        match el.attribute(attr) {
            None => Ok(None),
            Some(s) => match s.trim().parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(Some(v)),
                _ => Err(self.err(el, format!("{attr}=\"{s}\" is not a finite number"))),
            },
        }
    }

    fn annotation_text<'e>(&self, el: &'e Element, kind: &str) -> Option<&'e Element> {
        el.child("Annotations")?.children_named("Annotation").find(|a| a.attribute("type") == Some(kind))
    }
}

/// Whether a namespace URI is one of the SSP standard's (any version).
fn is_ssp(ns: &str, schema: &str) -> bool {
    ns.starts_with("http://ssp-standard.org/SSP") && ns.trim_end_matches('/').ends_with(schema)
}

/// Reads the `.ssd` text read from `path` (paths in it are relative to its folder).
pub fn read_ssd(text: &str, path: &Path) -> Result<System, SspError> {
    let root = dom::parse(text).map_err(|message| SspError::Xml { path: path.to_owned(), message })?;
    let cx = Ctx { path };
    if root.name != "SystemStructureDescription" {
        return Err(cx.err(&root, "the root element must be ssd:SystemStructureDescription"));
    }
    if let Some(ns) = &root.namespace {
        if !is_ssp(ns, SSD_NS) {
            return Err(cx.err(&root, format!("namespace '{ns}' is not the SSP SystemStructureDescription namespace")));
        }
    }
    let system_el = root.child("System").ok_or_else(|| cx.err(&root, "no ssd:System element"))?;
    let settings: Option<SystemSettings> = match cx.annotation_text(system_el, SYSTEM_ANNOTATION) {
        None => None,
        Some(a) => Some(toml::from_str(&a.text).map_err(|e| {
            cx.err(a, format!("annotation type=\"{SYSTEM_ANNOTATION}\": {}", e.to_string().trim_end()))
        })?),
    };
    let name = root
        .attribute("name")
        .or_else(|| system_el.attribute("name"))
        .ok_or_else(|| cx.err(&root, "the attribute 'name' is missing"))?
        .to_owned();

    let experiment = read_experiment(&cx, &root, settings.as_ref())?;

    let mut components = Vec::new();
    let mut real: BTreeMap<(String, String), bool> = BTreeMap::new();
    if let Some(elements) = system_el.child("Elements") {
        for el in &elements.children {
            match el.name.as_str() {
                "Component" => components.push(read_component(&cx, el, &mut real)?),
                "System" | "SignalDictionaryReference" => {
                    return Err(cx.err(el, "nested systems and signal dictionaries are not supported"))
                }
                _ => return Err(cx.err(el, "an unknown element in ssd:Elements")),
            }
        }
    }

    let mut connections = Vec::new();
    if let Some(conns) = system_el.child("Connections") {
        for c in conns.children_named("Connection") {
            let end = |element: &str, connector: &str| -> Result<String, SspError> {
                let e = cx.required(c, element)?;
                let k = cx.required(c, connector)?;
                if !components.iter().any(|x: &Component| x.name == e) {
                    return Err(cx.err(c, format!("{element}=\"{e}\" names no component")));
                }
                if real.get(&(e.to_owned(), k.to_owned())) == Some(&false) {
                    return Err(cx.err(
                        c,
                        format!("{connector}=\"{k}\": connector of {e} is not ssc:Real; only Real connections are supported"),
                    ));
                }
                Ok(format!("{e}.{k}"))
            };
            if c.child("LinearTransformation").is_some() || c.child("BooleanMappingTransformation").is_some() {
                return Err(cx.err(c, "connection transformations are not supported"));
            }
            connections.push(Connection {
                from: end("startElement", "startConnector")?,
                to: end("endElement", "endConnector")?,
            });
        }
    }

    let (couplings, power_bonds, output) = match settings {
        Some(s) => (s.couplings, s.power_bonds, s.output),
        None => (Vec::new(), Vec::new(), Output::default()),
    };
    let mut system = System {
        name,
        description: system_el.attribute("description").map(str::to_owned),
        experiment,
        components,
        couplings,
        connections: Vec::new(),
        power_bonds,
        output,
        path: path.to_owned(),
        archive: None,
    };
    // The connections a coupling stands for are the coupling's, not [[connection]]s.
    let coupled: Vec<(VarRef, VarRef)> = system.links().into_iter().map(|l| (l.from, l.to)).collect();
    system.connections = connections
        .into_iter()
        .filter(|c| match (VarRef::parse(&c.from), VarRef::parse(&c.to)) {
            (Some(f), Some(t)) => !coupled.contains(&(f, t)),
            _ => true,
        })
        .collect();
    Ok(system)
}

fn read_experiment(cx: &Ctx, root: &Element, settings: Option<&SystemSettings>) -> Result<Experiment, SspError> {
    let de = root.child("DefaultExperiment");
    let start = de.map(|d| cx.number(d, "startTime")).transpose()?.flatten();
    let stop = de.map(|d| cx.number(d, "stopTime")).transpose()?.flatten();
    if let Some(s) = settings {
        let mut e = s.experiment.clone();
        // DefaultExperiment is what other tools edit: its times win.
        e.start = start.unwrap_or(e.start);
        e.stop = stop.unwrap_or(e.stop);
        return Ok(e);
    }
    let de = de.ok_or_else(|| cx.err(root, "no ssd:DefaultExperiment (its stopTime and a step are needed)"))?;
    let stop = stop.ok_or_else(|| cx.err(de, "the attribute 'stopTime' is missing"))?;
    let step = de
        .child("Annotations")
        .into_iter()
        .flat_map(|a| a.children_named("Annotation"))
        .filter(|a| a.attribute("type") == Some(OSP_ANNOTATION))
        .flat_map(|a| a.children_named("Algorithm"))
        .flat_map(|a| a.children_named("FixedStepAlgorithm"))
        .next()
        .map(|f| cx.number(f, "baseStepSize").and_then(|v| v.ok_or_else(|| cx.err(f, "the attribute 'baseStepSize' is missing"))))
        .transpose()?
        .ok_or_else(|| {
            cx.err(
                de,
                format!("no communication step: give an annotation type=\"{OSP_ANNOTATION}\" with osp:Algorithm/osp:FixedStepAlgorithm baseStepSize, or ours (type=\"{SYSTEM_ANNOTATION}\")"),
            )
        })?;
    Ok(Experiment {
        start: start.unwrap_or(0.0),
        stop,
        step,
        algorithm: Default::default(),
        order: None,
        tolerance: None,
        extrapolation: Default::default(),
        adaptive: None,
        iterative: None,
    })
}

fn read_component(cx: &Ctx, el: &Element, real: &mut BTreeMap<(String, String), bool>) -> Result<Component, SspError> {
    let name = cx.required(el, "name")?.to_owned();
    if let Some(t) = el.attribute("type") {
        if t != "application/x-fmu-sharedlibrary" {
            return Err(
                cx.err(el, format!("component '{name}': type=\"{t}\" is not an FMU (application/x-fmu-sharedlibrary)"))
            );
        }
    }
    if let Some(i) = el.attribute("implementation") {
        if !matches!(i, "CoSimulation" | "Any") {
            return Err(
                cx.err(el, format!("component '{name}': implementation=\"{i}\"; only CoSimulation FMUs are run"))
            );
        }
    }
    let source = cx.required(el, "source")?;
    if let Some(connectors) = el.child("Connectors") {
        for k in connectors.children_named("Connector") {
            let kname = cx.required(k, "name")?;
            let types = ["Real", "Integer", "Boolean", "String", "Enumeration", "Binary"];
            let t = k.children.iter().find(|c| types.contains(&c.name.as_str()));
            real.insert((name.clone(), kname.to_owned()), t.is_none_or(|t| t.name == "Real"));
        }
    }
    let mut parameters = BTreeMap::new();
    if let Some(bindings) = el.child("ParameterBindings") {
        for b in bindings.children_named("ParameterBinding") {
            let prefix = b.attribute("prefix").unwrap_or("");
            let (set_owner, file_path);
            let set = if let Some(src) = b.attribute("source") {
                let p = cx.path.parent().unwrap_or(Path::new(".")).join(src);
                let text = std::fs::read_to_string(&p).map_err(|e| cx.err(b, format!("source=\"{src}\": {e}")))?;
                set_owner = dom::parse(&text).map_err(|message| SspError::Xml { path: p.clone(), message })?;
                file_path = p;
                if set_owner.name != "ParameterSet" {
                    return Err(SspError::Content {
                        path: file_path,
                        line: set_owner.line,
                        element: set_owner.name.clone(),
                        message: "the root element must be ssv:ParameterSet".into(),
                    });
                }
                (&set_owner, Ctx { path: &file_path })
            } else {
                let values = b
                    .child("ParameterValues")
                    .ok_or_else(|| cx.err(b, "neither a source attribute nor ssd:ParameterValues"))?;
                let set = values.child("ParameterSet").ok_or_else(|| cx.err(values, "no ssv:ParameterSet"))?;
                (set, Ctx { path: cx.path })
            };
            let (set, scx) = set;
            let params = set.child("Parameters").ok_or_else(|| scx.err(set, "no ssv:Parameters"))?;
            for p in params.children_named("Parameter") {
                let pname = scx.required(p, "name")?;
                let pname = pname.strip_prefix(prefix).unwrap_or(pname).to_owned();
                let value = match p.child("Real") {
                    Some(r) => scx.number(r, "value")?.ok_or_else(|| scx.err(r, "the attribute 'value' is missing"))?,
                    None => {
                        let kind = p.children.first().map_or("no value", |c| c.name.as_str());
                        return Err(scx.err(
                            p,
                            format!("parameter '{pname}' of '{name}' has {kind}; only ssv:Real parameter values are supported"),
                        ));
                    }
                };
                parameters.insert(pname, value);
            }
        }
    }
    let settings: ComponentSettings = match cx.annotation_text(el, COMPONENT_ANNOTATION) {
        None => ComponentSettings::default(),
        Some(a) => toml::from_str(&a.text).map_err(|e| {
            cx.err(a, format!("annotation type=\"{COMPONENT_ANNOTATION}\": {}", e.to_string().trim_end()))
        })?,
    };
    let (unit, fmu) = match settings.unit {
        Some(u) => (Some(u), None),
        None => (None, Some(PathBuf::from(source))),
    };
    Ok(Component { name, unit, fmu, resources: settings.resources, parameters })
}
