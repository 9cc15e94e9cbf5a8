//! The SSP System Structure Description: TOML → SSD → TOML gives the same system; an SSD
//! written by hand in the style of other tools (prefixes `ssd:`/`ssc:`/`ssv:`, connectors with
//! `ssc:Real`, a parameter set in an `.ssv` file, libcosim's step annotation) imports as what it
//! says; broken files are refused naming the element and attribute; the two-mass oscillator run
//! from an exported `.ssp` gives the same bits as from TOML; and libcosim opens the exported
//! `.ssd` and, running it as it reads it (components, parameter sets, connections, step),
//! matches the host's Jacobi run.

mod common;
mod coupling;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

use coupling::{fmus, Oscillator};
use host::master::{run_system, RunOptions};
use host::ssp;
use host::system::{AlgorithmKind, System};

fn press_roller() -> System {
    System::load(common::workspace().join("examples/press-roller")).unwrap()
}

/// A system file using every key, to round-trip.
const FULL: &str = r#"
name = "full"
description = "every key <&> \"quoted\""
[experiment]
start = 0.25
stop = 1.5
step = 1e-3
algorithm = "iterative"
order = ["b", "a"]
tolerance = 1e-7
extrapolation = "linear"
[experiment.adaptive]
tolerance = 1e-4
absolute_tolerance = 1e-6
min_step = 1e-5
max_step = 0.01
safety = 0.8
rollback = false
estimate_from = ["a", "b.f_c"]
[experiment.iterative]
tolerance = 1e-8
max_iterations = 4
sweep = "jacobi"
averaged = ["b"]

[[component]]
name = "a"
fmu = "fmus/a.fmu"
[component.parameters]
m = 1.0
"k.with dots" = 0.30000000000000004

[[component]]
name = "b"
unit = "oscillator-unit"
resources = "res/b"
[component.parameters]
kc = 1e-300

[[coupling]]
body = "roller"
motion_from = "a"
loads_from = "b"

[[connection]]
from = "a.x"
to = "b.x_in"

[[connection]]
from = "b.f_c"
to = "a.f"

[[power_bond]]
force = "b.f_c"
velocity = "a.x"

[output]
signals = ["b.x", "a.v"]
interval = 2e-3
"#;

fn reread(sys: &System, path: &Path) -> System {
    let text = ssp::to_ssd(sys);
    let mut back = ssp::read_ssd(&text, path).unwrap_or_else(|e| panic!("{e}\n{text}"));
    back.validate().unwrap();
    back.path = sys.path.clone();
    back
}

#[test]
fn toml_to_ssd_to_toml_is_the_same_system() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("system.toml");
    let full = System::from_toml(FULL, &p).unwrap();
    for sys in [press_roller(), full] {
        let back = reread(&sys, &dir.path().join("SystemStructure.ssd"));
        assert_eq!(back, sys, "\n{}", ssp::to_ssd(&sys));
        assert_eq!(back.to_toml(), sys.to_toml());
    }
    // Other tools see the couplings' connections as plain SSD connections (19 for one body: 13 motion, 6 load channels).
    let text = ssp::to_ssd(&press_roller());
    assert_eq!(text.matches("<ssd:Connection ").count(), 19);
    assert_eq!(text.matches("<ssd:Connector name=\"roller.force.z\" kind=\"input\"><ssc:Real/>").count(), 1);
}

/// An SSD as other tools write it, with a parameter set in an .ssv file.
const HANDWRITTEN: &str = r#"<?xml version="1.0" encoding="UTF-8" standalone="yes"?>
<!-- written by hand, in the form of SSP 1.0 exporters -->
<ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
    xmlns:osp="http://opensimulationplatform.com/SSP/OSPAnnotations"
    name="Oscillators" version="1.0">
  <ssd:System name="TwoMasses" description="two masses &amp; a spring">
    <ssd:Elements>
      <ssd:Component name="left" source="resources/a.fmu" type="application/x-fmu-sharedlibrary">
        <ssd:Connectors>
          <ssd:Connector name="x" kind="output"><ssc:Real unit="m"/></ssd:Connector>
          <ssd:Connector name="f" kind="input"><ssc:Real/></ssd:Connector>
        </ssd:Connectors>
        <ssd:ParameterBindings>
          <ssd:ParameterBinding>
            <ssd:ParameterValues>
              <ssv:ParameterSet version="1.0" name="initialValues">
                <ssv:Parameters>
                  <ssv:Parameter name="m"><ssv:Real value="2.5"/></ssv:Parameter>
                  <ssv:Parameter name="k"><ssv:Real value="1.0E+2"/></ssv:Parameter>
                </ssv:Parameters>
              </ssv:ParameterSet>
            </ssd:ParameterValues>
          </ssd:ParameterBinding>
        </ssd:ParameterBindings>
      </ssd:Component>
      <ssd:Component name="right" source="resources/b.fmu">
        <ssd:Connectors>
          <ssd:Connector name="x_in" kind="input"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="f_c" kind="output"><ssc:Real/></ssd:Connector>
        </ssd:Connectors>
        <ssd:ParameterBindings>
          <ssd:ParameterBinding source="right.ssv" prefix="right."/>
        </ssd:ParameterBindings>
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="left" startConnector="x" endElement="right" endConnector="x_in"/>
      <ssd:Connection startElement="right" startConnector="f_c" endElement="left" endConnector="f"/>
    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0.0" stopTime="10.0">
    <ssd:Annotations>
      <ssc:Annotation type="com.opensimulationplatform">
        <osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="0.01"/></osp:Algorithm>
      </ssc:Annotation>
    </ssd:Annotations>
  </ssd:DefaultExperiment>
</ssd:SystemStructureDescription>
"#;

const SSV: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<p:ParameterSet xmlns:p="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="right">
  <p:Parameters>
    <p:Parameter name="right.kc"><p:Real value="-4"/></p:Parameter>
  </p:Parameters>
</p:ParameterSet>
"#;

#[test]
fn a_handwritten_ssd_imports() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("Oscillators.ssd");
    std::fs::write(&path, HANDWRITTEN).unwrap();
    std::fs::write(dir.path().join("right.ssv"), SSV).unwrap();
    let sys = System::load(&path).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(sys.name, "Oscillators");
    assert_eq!(sys.description.as_deref(), Some("two masses & a spring"));
    let e = &sys.experiment;
    assert_eq!((e.start, e.stop, e.step, e.algorithm), (0.0, 10.0, 0.01, AlgorithmKind::GaussSeidel));
    let names: Vec<&str> = sys.components.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(names, ["left", "right"]);
    assert_eq!(sys.components[0].fmu.as_deref(), Some(Path::new("resources/a.fmu")));
    assert_eq!(sys.fmu_path(&sys.components[1]), Some(dir.path().join("resources/b.fmu")));
    assert_eq!(sys.components[0].parameters, BTreeMap::from([("m".to_owned(), 2.5), ("k".to_owned(), 100.0)]));
    assert_eq!(sys.components[1].parameters, BTreeMap::from([("kc".to_owned(), -4.0)]));
    let conns: Vec<(&str, &str)> = sys.connections.iter().map(|c| (c.from.as_str(), c.to.as_str())).collect();
    assert_eq!(conns, [("left.x", "right.x_in"), ("right.f_c", "left.f")]);
    assert!(sys.couplings.is_empty() && sys.power_bonds.is_empty() && sys.output.signals.is_empty());
}

fn import_error(ssd: &str) -> String {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("bad.ssd");
    std::fs::write(&path, ssd).unwrap();
    System::load(&path).map(|_| ()).expect_err("a broken SSD must be refused").to_string()
}

#[test]
fn malformed_ssds_are_refused_naming_element_and_attribute() {
    let cases: &[(&str, &str, &[&str])] = &[
        ("source=\"resources/a.fmu\" type=", "type=", &["bad.ssd", "line 10", "<Component>", "'source' is missing"]),
        ("stopTime=\"10.0\"", "stopTime=\"ten\"", &["<DefaultExperiment>", "stopTime=\"ten\" is not a finite number"]),
        ("stopTime=\"10.0\"", "", &["<DefaultExperiment>", "'stopTime' is missing"]),
        ("baseStepSize=\"0.01\"", "", &["<FixedStepAlgorithm>", "'baseStepSize' is missing"]),
        (
            "<ssv:Real value=\"2.5\"/>",
            "<ssv:Integer value=\"2\"/>",
            &["<Parameter>", "'m' of 'left' has Integer", "ssv:Real"],
        ),
        ("<ssv:Real value=\"2.5\"/>", "<ssv:Real value=\"2,5\"/>", &["line 20", "<Real>", "value=\"2,5\""]),
        (
            "startElement=\"left\"",
            "startElement=\"lefty\"",
            &["<Connection>", "startElement=\"lefty\" names no component"],
        ),
        (
            "name=\"x\" kind=\"output\"><ssc:Real unit=\"m\"/>",
            "name=\"x\" kind=\"output\"><ssc:Integer/>",
            &["<Connection>", "startConnector=\"x\"", "not ssc:Real"],
        ),
        ("<ssd:Connections>", "<ssd:Connections><ssd:Bogus/>", &[]),
        ("</ssd:Elements>", "<ssd:Sytem/></ssd:Elements>", &["<Sytem>", "unknown element in ssd:Elements"]),
        ("SSP1/SystemStructureDescription\"", "SSP1/Other\"", &["namespace", "not the SSP"]),
        ("</ssd:System>", "", &["not well-formed"]),
        ("xmlns:ssv=", "xmlns:ssx=", &["prefix 'ssv' is not bound"]),
        ("source=\"right.ssv\"", "source=\"missing.ssv\"", &["<ParameterBinding>", "source=\"missing.ssv\""]),
    ];
    for (from, to, wanted) in cases {
        assert!(HANDWRITTEN.contains(from), "case {from}");
        let text = HANDWRITTEN.replacen(from, to, 1);
        if wanted.is_empty() {
            // An unknown element inside ssd:Connections is not a connection: ignored, as the
            // standard lets tools ignore what they do not know there.
            let dir = tempfile::tempdir().unwrap();
            let path = dir.path().join("ok.ssd");
            std::fs::write(&path, &text).unwrap();
            std::fs::write(dir.path().join("right.ssv"), SSV).unwrap();
            System::load(&path).unwrap_or_else(|e| panic!("{e}"));
            continue;
        }
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("bad.ssd");
        std::fs::write(&path, &text).unwrap();
        std::fs::write(dir.path().join("right.ssv"), SSV).unwrap();
        let e = System::load(&path).map(|_| ()).expect_err("refused").to_string();
        for w in *wanted {
            assert!(e.contains(w), "replacing {from:?} by {to:?}: the error\n  {e}\nshould contain {w:?}");
        }
    }
    let e = import_error(&HANDWRITTEN.replace("name=\"Oscillators\"", "").replace("name=\"TwoMasses\" ", ""));
    assert!(e.contains("<SystemStructureDescription>") && e.contains("'name' is missing"), "{e}");
    // Our annotation is checked as strictly as a system file.
    let dir = tempfile::tempdir().unwrap();
    let text = ssp::to_ssd(&press_roller()).replace("step = 0.001", "step = 0.001\nstpe = 1");
    let e = ssp::read_ssd(&text, &dir.path().join("x.ssd")).unwrap_err().to_string();
    assert!(e.contains("<Annotation>") && e.contains("org.seedsim.system") && e.contains("stpe"), "{e}");
}

/// The two-mass oscillator's system file over the fixture FMUs (Jacobi, 1 s of 10 ms steps).
fn oscillator(dir: &Path, algorithm: &str) -> System {
    let f = fmus();
    let text = Oscillator::default().system(
        &format!("stop = 1.0\nstep = 0.01\nalgorithm = \"{algorithm}\""),
        &f.a,
        &f.b,
        "",
        "",
    );
    coupling::load(dir, &text)
}

fn packed_ssp(sys: &System, dir: &Path) -> PathBuf {
    let archive = dir.join("oscillator.ssp");
    ssp::write_ssp(sys, &archive).unwrap();
    archive
}

#[test]
fn a_run_from_the_ssp_archive_equals_the_run_from_toml_bit_for_bit() {
    let dir = tempfile::tempdir().unwrap();
    let sys = oscillator(&dir.path().join("toml"), "gauss-seidel");
    let archive = packed_ssp(&sys, dir.path());
    // Deterministic archive bytes.
    let again = dir.path().join("again.ssp");
    ssp::write_ssp(&sys, &again).unwrap();
    assert_eq!(std::fs::read(&archive).unwrap(), std::fs::read(&again).unwrap());
    let from_ssp = System::load(&archive).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(from_ssp.components[0].fmu.as_deref(), Some(Path::new("resources/a.fmu")));
    let a = run_system(&sys, &RunOptions::default()).unwrap();
    let b = run_system(&from_ssp, &RunOptions::default()).unwrap();
    assert!(a.complete && b.complete);
    assert_eq!(a.signals, b.signals);
    assert_eq!(a.times.len(), 101);
    let bits = |r: &host::results::Run| r.rows.iter().flatten().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&a), bits(&b));
    assert_eq!(a.times, b.times);
    // The oscillator moved (the comparison is not of two constant runs).
    assert!(a.signal("b.x").unwrap().iter().any(|x| (x - 0.0).abs() > 1e-3));
}

#[test]
fn seedsim_runs_an_ssp_archive_and_packs_one() {
    let dir = tempfile::tempdir().unwrap();
    let sys = oscillator(&dir.path().join("toml"), "jacobi");
    let archive = packed_ssp(&sys, dir.path());
    let out = dir.path().join("out");
    let r = Command::new(env!("CARGO_BIN_EXE_seedsim"))
        .arg("run")
        .arg(&archive)
        .arg("--out")
        .arg(&out)
        .arg("--quiet")
        .output()
        .unwrap();
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    assert!(String::from_utf8_lossy(&r.stdout).contains("two-mass: complete, 100 steps"));
    assert!(out.join("signals.csv").is_file());
    // The run records the archive it was given, not the unpacked copy in the temp folder.
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("run.json")).unwrap()).unwrap();
    assert_eq!(json["system_file"].as_str().map(Path::new), Some(std::path::absolute(&archive).unwrap().as_path()));
    // pack --ssp of a system of FMU files: the archive and the .ssd beside the FMUs.
    let packed = dir.path().join("packed");
    let r = Command::new(env!("CARGO_BIN_EXE_seedsim"))
        .arg("pack")
        .arg(&sys.path)
        .arg("--out")
        .arg(&packed)
        .arg("--ssp")
        .arg("--quiet")
        .output()
        .unwrap();
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let from_archive = System::load(packed.join("system.ssp")).unwrap();
    let from_ssd = System::load(packed.join("SystemStructure.ssd")).unwrap();
    assert_eq!(from_archive.experiment, sys.experiment);
    assert_eq!(from_ssd.connections, sys.connections);
    assert_eq!(from_ssd.fmu_path(&from_ssd.components[1]), Some(packed.join("b.fmu")));
}

fn python(args: &[&dyn AsRef<std::ffi::OsStr>]) -> String {
    let env = common::pyenv();
    let mut cmd = Command::new(&env.python);
    for a in args {
        cmd.arg(a);
    }
    let out = cmd.output().expect("start python");
    let text = format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    assert!(out.status.success(), "python {:?} failed:\n{text}", cmd.get_args().collect::<Vec<_>>());
    text
}

#[test]
fn libcosim_opens_the_exported_ssd_and_matches_the_host() {
    let dir = tempfile::tempdir().unwrap();
    let mut sys = oscillator(&dir.path().join("toml"), "jacobi");
    // The .ssd beside the FMUs with relative sources, as `seedsim pack --ssp` writes it, and
    // the .ssp archive.
    let lib = dir.path().join("lib");
    std::fs::create_dir_all(&lib).unwrap();
    for c in &mut sys.components {
        let name = format!("{}.fmu", c.name);
        std::fs::copy(c.fmu.as_ref().unwrap(), lib.join(&name)).unwrap();
        c.fmu = Some(PathBuf::from(name));
    }
    sys.path = lib.join("system.toml");
    let ssd = lib.join("SystemStructure.ssd");
    std::fs::write(&ssd, ssp::to_ssd(&sys)).unwrap();
    let archive = packed_ssp(&sys, dir.path());
    let signals = ["a.x", "a.v", "b.x", "b.f_c"];
    let host_run = run_system(&sys, &RunOptions::default()).unwrap();
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/python/libcosim_ssp.py");
    for file in [&ssd, &archive] {
        let csv = dir.path().join("libcosim.csv");
        let out = python(&[
            &script,
            file,
            &"--steps",
            &"100",
            &"--step",
            &"0.01",
            &"--out",
            &csv,
            &signals[0],
            &signals[1],
            &signals[2],
            &signals[3],
        ]);
        println!("{out}");
        let (header, rows) = host::results::read_csv(&csv).unwrap();
        assert_eq!(rows.len(), 100);
        let mut worst = 0.0f64;
        for (k, name) in header.iter().enumerate().skip(1) {
            let ours = host_run.signal(name).unwrap();
            for (i, row) in rows.iter().enumerate() {
                let (a, b) = (row[k], ours[i + 1]);
                worst = worst.max((a - b).abs() / a.abs().max(b.abs()).max(1e-9));
            }
        }
        println!("libcosim from {} vs host Jacobi: largest relative difference {worst:.3e}", file.display());
        // libcosim set the parameters from the parameter sets (mass, stiffness, initial
        // state), connected what the file connects, and stepped with its base step.
        assert!(worst <= 1e-9, "libcosim and the host differ by {worst:e} running {}", file.display());
    }
}
