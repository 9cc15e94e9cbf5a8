//! Writing a [`System`] as a System Structure Description (SSP 1.0, `.ssd`), in the form other
//! SSP tools read: prefixes `ssd:`, `ssc:`, `ssv:` (libcosim matches them literally), every
//! connected variable declared as an `ssd:Connector` with `ssc:Real`, parameters as inline
//! `ssv:ParameterSet`s, every connection (couplings expanded) as an `ssd:Connection`, the time
//! span in `ssd:DefaultExperiment` with libcosim's fixed-step annotation, and what SSD has no
//! element for in our annotations (TOML text; see [`super::read`]).

use std::fmt::Write as _;

use quick_xml::escape::escape;

use super::{ComponentSettings, SystemSettings, COMPONENT_ANNOTATION, OSP_ANNOTATION, OSP_NS, SYSTEM_ANNOTATION};
use crate::system::{System, VarRef};

/// The SSP 1.0 namespaces.
pub const SSD_NS_URI: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
/// The SSP 1.0 common namespace.
pub const SSC_NS_URI: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
/// The SSP 1.0 parameter values namespace.
pub const SSV_NS_URI: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";

/// A number as written: the shortest text that reads back as the same f64.
fn num(x: f64) -> String {
    format!("{x:?}")
}

fn attr(s: &str) -> String {
    escape(s).into_owned()
}

/// The `.ssd` text of `system`; `source(component)` gives each component's `source` attribute
/// (the FMU's path relative to the .ssd).
pub fn write_ssd(system: &System, source: &dyn Fn(&crate::system::Component) -> String) -> String {
    let mut s = String::new();
    let e = &system.experiment;
    s.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        s,
        "<ssd:SystemStructureDescription xmlns:ssd=\"{SSD_NS_URI}\" xmlns:ssc=\"{SSC_NS_URI}\" xmlns:ssv=\"{SSV_NS_URI}\" xmlns:osp=\"{OSP_NS}\" version=\"1.0\" name=\"{}\" generationTool=\"seedsim {}\">",
        attr(&system.name),
        crate::VERSION
    );
    let description =
        system.description.as_deref().map(|d| format!(" description=\"{}\"", attr(d))).unwrap_or_default();
    let _ = writeln!(s, "  <ssd:System name=\"{}\"{description}>", attr(&system.name));
    s.push_str("    <ssd:Elements>\n");
    let links = system.links();
    for c in &system.components {
        let _ = writeln!(
            s,
            "      <ssd:Component name=\"{}\" type=\"application/x-fmu-sharedlibrary\" source=\"{}\" implementation=\"CoSimulation\">",
            attr(&c.name),
            attr(&source(c))
        );
        // Connectors: outputs, inputs (in connection order), then parameters.
        let mut connectors: Vec<(String, &str)> = Vec::new();
        let mut add = |v: &VarRef, kind: &'static str| {
            if v.component == c.name && !connectors.iter().any(|(n, _)| *n == v.variable) {
                connectors.push((v.variable.clone(), kind));
            }
        };
        for l in &links {
            add(&l.from, "output");
            add(&l.to, "input");
        }
        for p in c.parameters.keys() {
            add(&VarRef { component: c.name.clone(), variable: p.clone() }, "parameter");
        }
        if !connectors.is_empty() {
            s.push_str("        <ssd:Connectors>\n");
            for (n, kind) in &connectors {
                let _ = writeln!(
                    s,
                    "          <ssd:Connector name=\"{}\" kind=\"{kind}\"><ssc:Real/></ssd:Connector>",
                    attr(n)
                );
            }
            s.push_str("        </ssd:Connectors>\n");
        }
        if !c.parameters.is_empty() {
            s.push_str("        <ssd:ParameterBindings>\n          <ssd:ParameterBinding>\n            <ssd:ParameterValues>\n");
            let _ = writeln!(s, "              <ssv:ParameterSet version=\"1.0\" name=\"{}\">", attr(&c.name));
            s.push_str("                <ssv:Parameters>\n");
            for (k, v) in &c.parameters {
                let _ = writeln!(
                    s,
                    "                  <ssv:Parameter name=\"{}\"><ssv:Real value=\"{}\"/></ssv:Parameter>",
                    attr(k),
                    num(*v)
                );
            }
            s.push_str("                </ssv:Parameters>\n              </ssv:ParameterSet>\n            </ssd:ParameterValues>\n          </ssd:ParameterBinding>\n        </ssd:ParameterBindings>\n");
        }
        let settings = ComponentSettings { unit: c.unit.clone(), resources: c.resources.clone() };
        if settings != ComponentSettings::default() {
            let text = toml::to_string(&settings).expect("component settings serialize to TOML");
            let _ = writeln!(
                s,
                "        <ssd:Annotations>\n          <ssc:Annotation type=\"{COMPONENT_ANNOTATION}\">{}</ssc:Annotation>\n        </ssd:Annotations>",
                escape(&text)
            );
        }
        s.push_str("      </ssd:Component>\n");
    }
    s.push_str("    </ssd:Elements>\n");
    if !links.is_empty() {
        s.push_str("    <ssd:Connections>\n");
        for l in &links {
            let _ = writeln!(
                s,
                "      <ssd:Connection startElement=\"{}\" startConnector=\"{}\" endElement=\"{}\" endConnector=\"{}\"/>",
                attr(&l.from.component),
                attr(&l.from.variable),
                attr(&l.to.component),
                attr(&l.to.variable)
            );
        }
        s.push_str("    </ssd:Connections>\n");
    }
    let settings = SystemSettings {
        experiment: e.clone(),
        couplings: system.couplings.clone(),
        power_bonds: system.power_bonds.clone(),
        output: system.output.clone(),
    };
    let text = toml::to_string_pretty(&settings).expect("system settings serialize to TOML");
    let _ = writeln!(
        s,
        "    <ssd:Annotations>\n      <ssc:Annotation type=\"{SYSTEM_ANNOTATION}\">\n{}</ssc:Annotation>\n    </ssd:Annotations>",
        escape(&text)
    );
    s.push_str("  </ssd:System>\n");
    let _ = writeln!(
        s,
        "  <ssd:DefaultExperiment startTime=\"{}\" stopTime=\"{}\">\n    <ssd:Annotations>\n      <ssc:Annotation type=\"{OSP_ANNOTATION}\"><osp:Algorithm><osp:FixedStepAlgorithm baseStepSize=\"{}\"/></osp:Algorithm></ssc:Annotation>\n    </ssd:Annotations>\n  </ssd:DefaultExperiment>",
        num(e.start),
        num(e.stop),
        num(e.step)
    );
    s.push_str("</ssd:SystemStructureDescription>\n");
    s
}
