//! The system description: parsing, the checks the file alone decides and those against model
//! descriptions (each error naming the file and the entry), coupling expansion, writing back,
//! and `--set` overrides.

use std::collections::BTreeMap;
use std::path::Path;

use fmu_core::ModelDescription;
use host::system::{AlgorithmKind, Override, OverrideError, System, SystemError};

const GOOD: &str = r#"
name = "press-roller"
description = "a test"
[experiment]
start = 0.0
stop = 0.5
step = 1e-3
algorithm = "gauss-seidel"
order = ["mbd", "dem"]

[[component]]
name = "mbd"
unit = "fmu-mbd"
resources = "mbd"
[component.parameters]
"roller_spring.stiffness" = 16700
"roller.mass" = 12.5

[[component]]
name = "dem"
fmu = "dem.fmu"

[[coupling]]
body = "roller"
motion_from = "mbd"
loads_from = "dem"

[[connection]]
from = "mbd.frame.pos.z"
to = "dem.frame.pos.z"

[output]
signals = ["mbd.roller.pos.z", "dem.bed.surface_z"]
interval = 2e-3
"#;

fn parse(text: &str) -> Result<System, SystemError> {
    System::from_toml(text, Path::new("examples/x/system.toml"))
}

fn invalid(text: &str) -> String {
    let e = parse(text).expect_err("must be refused").to_string();
    assert!(e.starts_with("examples/x/system.toml: "), "the error does not name the file: {e}");
    e
}

#[test]
fn a_good_file_parses_and_round_trips() {
    let s = parse(GOOD).unwrap();
    assert_eq!(s.name, "press-roller");
    assert_eq!(s.experiment.algorithm, AlgorithmKind::GaussSeidel);
    assert_eq!(s.components[0].parameters["roller_spring.stiffness"], 16700.0);
    assert_eq!(s.order(), [0, 1]);
    assert_eq!(s.fmu_path(&s.components[1]).unwrap(), Path::new("examples/x/dem.fmu"));
    let links = s.links();
    assert_eq!(links.len(), 13 + 6 + 1);
    assert_eq!(links[0].from.to_string(), "mbd.roller.pos.x");
    assert_eq!(links[0].to.to_string(), "dem.roller.pos.x");
    assert_eq!(links[13].from.to_string(), "dem.roller.force.x");
    assert_eq!(links[13].to.to_string(), "mbd.roller.force.x");
    assert!(links[6].to.variable == "roller.quat.z" && links[12].to.variable == "roller.omega.z");
    let rec: Vec<String> = s.recorded_signals().iter().map(ToString::to_string).collect();
    assert_eq!(rec.len(), 20 + 1, "connected sources then the extra one not already there: {rec:?}");
    assert_eq!(rec.last().unwrap(), "dem.bed.surface_z");
    let back = System::from_toml(&s.to_toml(), &s.path).unwrap();
    assert_eq!(back, s);
    // Defaults: start 0, Gauss–Seidel in component order.
    let minimal =
        parse("name = \"m\"\n[experiment]\nstop = 1\nstep = 0.5\n[[component]]\nname = \"a\"\nfmu = \"a.fmu\"\n")
            .unwrap();
    assert_eq!((minimal.experiment.start, minimal.experiment.algorithm), (0.0, AlgorithmKind::GaussSeidel));
}

#[test]
fn unknown_keys_and_wrong_types_name_the_key() {
    let e = invalid(&GOOD.replace("step = 1e-3", "step = 1e-3\nstpe = 2"));
    assert!(e.contains("stpe"), "{e}");
    let e = invalid(&GOOD.replace("body = \"roller\"", "body = \"roller\"\nbodies = 1"));
    assert!(e.contains("bodies"), "{e}");
    let e = invalid(&GOOD.replace("algorithm = \"gauss-seidel\"", "algorithm = \"newton\""));
    assert!(e.contains("newton") && e.contains("jacobi"), "{e}");
    let e = invalid(&GOOD.replace("stop = 0.5", "stop = \"late\""));
    assert!(e.contains("stop") || e.contains("line"), "{e}");
}

#[test]
fn experiment_errors_name_the_entry() {
    let e = invalid(&GOOD.replace("step = 1e-3", "step = 0"));
    assert!(e.contains("[experiment] step") && e.contains("positive"), "{e}");
    let e = invalid(&GOOD.replace("step = 1e-3", "step = -1e-3"));
    assert!(e.contains("[experiment] step"), "{e}");
    let e = invalid(&GOOD.replace("stop = 0.5", "stop = -1"));
    assert!(e.contains("[experiment] stop") && e.contains("before start"), "{e}");
    let e = invalid(&GOOD.replace("order = [\"mbd\", \"dem\"]", "order = [\"mbd\"]"));
    assert!(e.contains("[experiment] order") && e.contains("'dem' is missing"), "{e}");
    let e = invalid(&GOOD.replace("interval = 2e-3", "interval = 1.5e-3"));
    assert!(e.contains("[output] interval") && e.contains("multiple"), "{e}");
    let adaptive = "order = [\"mbd\", \"dem\"]\n[experiment.adaptive]\nestimate_from = [\"mbd.roller.pos.z\", \"dme\"]";
    let e = invalid(&GOOD.replace("order = [\"mbd\", \"dem\"]", adaptive));
    assert!(e.contains("[experiment.adaptive] estimate_from \"dme\"") && e.contains("close names: dem"), "{e}");
    let iterative =
        "algorithm = \"iterative\"\norder = [\"mbd\", \"dem\"]\n[experiment.iterative]\naveraged = [\"dm\"]";
    let e = invalid(&GOOD.replace("algorithm = \"gauss-seidel\"\norder = [\"mbd\", \"dem\"]", iterative));
    assert!(e.contains("[experiment.iterative] averaged") && e.contains("'dm'"), "{e}");
    let ok =
        GOOD.replace("algorithm = \"gauss-seidel\"\norder = [\"mbd\", \"dem\"]", &iterative.replace("dm\"", "dem\""));
    assert_eq!(parse(&ok).unwrap().experiment.iterative.unwrap().averaged, ["dem"]);
}

#[test]
fn component_and_connection_errors_name_the_entry() {
    let e = invalid(&GOOD.replace("from = \"mbd.frame.pos.z\"", "from = \"mdb.frame.pos.z\""));
    assert!(
        e.contains("[[connection]] #1 (from = \"mdb.frame.pos.z\"")
            && e.contains("no component named 'mdb'")
            && e.contains("close names: mbd"),
        "{e}"
    );
    let e = invalid(&GOOD.replace("from = \"mbd.frame.pos.z\"", "from = \"framepos\""));
    assert!(e.contains("[[connection]] #1") && e.contains("not of the form component.variable"), "{e}");
    let e = invalid(&GOOD.replace("loads_from = \"dem\"", "loads_from = \"soil\""));
    assert!(e.contains("[[coupling]] #1 (body = \"roller\")") && e.contains("no component named 'soil'"), "{e}");
    let e = invalid(&GOOD.replace("to = \"dem.frame.pos.z\"", "to = \"dem.roller.pos.z\""));
    assert!(
        e.contains("[[connection]] #1")
            && e.contains("input dem.roller.pos.z is already the target of [[coupling]] #1"),
        "{e}"
    );
    let e = invalid(&GOOD.replace("fmu = \"dem.fmu\"", "fmu = \"dem.fmu\"\nunit = \"fmu-dem\""));
    assert!(e.contains("[[component]] 'dem'") && e.contains("not both"), "{e}");
    let e = invalid(&GOOD.replace("name = \"dem\"", "name = \"mbd\""));
    assert!(e.contains("[[component]] 'mbd'") && e.contains("two components"), "{e}");
    let e = invalid(&GOOD.replace("name = \"dem\"", "name = \"d.em\""));
    assert!(e.contains("[[component]] 'd.em'"), "{e}");
    let e = invalid(&GOOD.replace("signals = [\"mbd.roller.pos.z\"", "signals = [\"xyz.a\""));
    assert!(e.contains("[output] signals") && e.contains("xyz"), "{e}");
    // Several problems are all listed.
    let e = invalid(&GOOD.replace("step = 1e-3", "step = 0").replace("loads_from = \"dem\"", "loads_from = \"soil\""));
    assert!(e.contains("problems:") && e.contains("[experiment] step") && e.contains("[[coupling]] #1"), "{e}");
}

fn md(vars: &[(&str, &str)]) -> ModelDescription {
    let mut xml = String::from(
        "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"m\" guid=\"{g}\"><CoSimulation modelIdentifier=\"m\"/><ModelVariables>",
    );
    for (k, (name, causality)) in vars.iter().enumerate() {
        let start = if *causality == "output" { "" } else { " start=\"0\"" };
        xml.push_str(&format!(
            "<ScalarVariable name=\"{name}\" valueReference=\"{}\" causality=\"{causality}\"><Real{start}/></ScalarVariable>",
            k + 1
        ));
    }
    xml.push_str("</ModelVariables><ModelStructure><Outputs>");
    for (k, (_, causality)) in vars.iter().enumerate() {
        if *causality == "output" {
            xml.push_str(&format!("<Unknown index=\"{}\"/>", k + 1));
        }
    }
    xml.push_str("</Outputs></ModelStructure></fmiModelDescription>");
    ModelDescription::from_xml(&xml).unwrap()
}

#[test]
fn connections_are_checked_against_the_model_descriptions() {
    let text = r#"
name = "t"
[experiment]
stop = 1
step = 0.1
[[component]]
name = "a"
fmu = "a.fmu"
[component.parameters]
gain = 2
[[component]]
name = "b"
fmu = "b.fmu"
[[connection]]
from = "a.y"
to = "b.u"
[[connection]]
from = "b.u"
to = "a.y"
[[connection]]
from = "a.yy"
to = "b.v"
"#;
    let s = parse(text).unwrap();
    let mut mds = BTreeMap::new();
    mds.insert("a".to_owned(), md(&[("y", "output"), ("gain", "parameter")]));
    mds.insert("b".to_owned(), md(&[("u", "input"), ("v", "input"), ("w", "output")]));
    s.check_against(&mds).unwrap_err();
    let e = s.check_against(&mds).unwrap_err();
    let problems = e.problems();
    let text = e.to_string();
    assert!(text.starts_with("examples/x/system.toml: "), "{text}");
    assert_eq!(problems.len(), 3, "{text}");
    assert!(
        problems[0].entry.starts_with("[[connection]] #2")
            && problems[0].problem.contains("source b.u is not an output (its causality is input)"),
        "{text}"
    );
    assert!(
        problems[1].entry.starts_with("[[connection]] #2")
            && problems[1].problem.contains("target a.y is not an input (its causality is output)"),
        "{text}"
    );
    assert!(
        problems[2].entry.starts_with("[[connection]] #3")
            && problems[2].problem.contains("a has no variable 'yy'; close names: y"),
        "{text}"
    );

    let mut s2 = s.clone();
    s2.connections.truncate(1);
    s2.check_against(&mds).unwrap();
    s2.components[0].parameters.insert("gian".into(), 1.0);
    let e = s2.check_against(&mds).unwrap_err().to_string();
    assert!(e.contains("[[component]] 'a' parameter 'gian'") && e.contains("close names: gain"), "{e}");
    s2.components[0].parameters.remove("gian");
    s2.components[0].parameters.insert("y".into(), 1.0);
    let e = s2.check_against(&mds).unwrap_err().to_string();
    assert!(e.contains("parameter 'y'") && e.contains("not a parameter"), "{e}");
}

#[test]
fn set_overrides_parse_and_apply() {
    let o: Override = "mbd.roller_spring.stiffness=16700".parse().unwrap();
    assert_eq!((o.component.as_str(), o.parameter.as_str(), o.value), ("mbd", "roller_spring.stiffness", 16700.0));
    let o: Override = "dem.soil.surface_energy = 1.5e-2".parse().unwrap();
    assert_eq!(o.value, 1.5e-2);
    assert!(matches!("mbd.k".parse::<Override>(), Err(OverrideError::NoEquals(_))));
    assert!(matches!("stiffness=1".parse::<Override>(), Err(OverrideError::NoComponent(_))));
    assert!(matches!(".k=1".parse::<Override>(), Err(OverrideError::NoComponent(_))));
    assert!(matches!("mbd.=1".parse::<Override>(), Err(OverrideError::NoComponent(_))));
    let e = "mbd.k=soft".parse::<Override>().unwrap_err();
    assert!(
        e.to_string().contains("--set 'mbd.k=soft'") && e.to_string().contains("'soft' is not a finite number"),
        "{e}"
    );
    assert!("mbd.k=inf".parse::<Override>().is_err());
    assert!("mbd.k=NaN".parse::<Override>().is_err());

    let mut s = parse(GOOD).unwrap();
    s.apply_overrides(&["mbd.roller_spring.stiffness=2e4".parse().unwrap(), "dem.bed.seed=7".parse().unwrap()])
        .unwrap();
    assert_eq!(s.components[0].parameters["roller_spring.stiffness"], 2e4);
    assert_eq!(s.components[1].parameters["bed.seed"], 7.0);
    let e = s.apply_overrides(&["soil.k=1".parse().unwrap()]).unwrap_err().to_string();
    assert!(e.contains("--set soil.k=1") && e.contains("no component named 'soil'"), "{e}");
}

#[test]
fn a_folder_means_its_system_toml() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("system.toml"), GOOD).unwrap();
    let s = System::load(dir.path()).unwrap();
    assert_eq!(s.path, dir.path().join("system.toml"));
    let e = System::load(dir.path().join("nope.toml")).unwrap_err().to_string();
    assert!(e.contains("nope.toml"), "{e}");
}
