//! The importer's errors on malformed FMUs: each names the file and the problem (not a zip, no
//! modelDescription.xml, bad XML, the wrong FMI version, not co-simulation, no linux64 binary, an
//! entry that would escape the extraction folder, a missing FMI function, a NULL instance).

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

use host::fmu::{Fmu, FmuError, SlaveOptions};

const MD: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="stub" guid="{0d0e0a0d-0000-0000-0000-000000000001}">
  <CoSimulation modelIdentifier="stub"/>
  <ModelVariables>
    <ScalarVariable name="u" valueReference="1" causality="input"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="2" causality="output"><Real/></ScalarVariable>
  </ModelVariables>
  <ModelStructure><Outputs><Unknown index="2"/></Outputs></ModelStructure>
</fmiModelDescription>
"#;

fn err(path: &Path) -> String {
    let e = Fmu::open(path).expect_err("the FMU must be refused");
    let s = e.to_string();
    assert!(s.contains(&path.display().to_string()), "the error does not name the file: {s}");
    s
}

/// Compiles `tests/c/stub_fmu.c` into a shared library.
fn stub_library(dir: &Path, defines: &[&str]) -> PathBuf {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/c/stub_fmu.c");
    let out = dir.join(format!("stub{}.so", defines.len()));
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".into());
    let status = Command::new(cc)
        .args(["-shared", "-fPIC", "-o"])
        .arg(&out)
        .arg(&src)
        .args(defines.iter().map(|d| format!("-D{d}")))
        .status()
        .unwrap();
    assert!(status.success(), "compiling the stub FMU failed");
    out
}

#[test]
fn a_file_that_is_not_a_zip() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("text.fmu");
    std::fs::write(&p, "not a zip at all").unwrap();
    let e = err(&p);
    assert!(e.contains("not a zip archive"), "{e}");
    assert!(matches!(Fmu::open(&p), Err(FmuError::NotZip { .. })));
    let e = Fmu::open(dir.path().join("missing.fmu")).unwrap_err().to_string();
    assert!(e.contains("missing.fmu") && e.contains("No such file"), "{e}");
}

#[test]
fn a_zip_without_model_description() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("nomd.fmu");
    common::write_zip(&p, &[("resources/a.txt", b"x"), ("binaries/linux64/stub.so", b"")]);
    let e = err(&p);
    assert!(e.contains("no modelDescription.xml"), "{e}");
}

#[test]
fn a_bad_xml() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("badxml.fmu");
    common::write_zip(&p, &[("modelDescription.xml", b"<fmiModelDescription fmiVersion=\"2.0\" <<<")]);
    let e = err(&p);
    assert!(e.contains("does not match the FMI 2.0 schema"), "{e}");
    let p = dir.path().join("noguid.fmu");
    common::write_zip(
        &p,
        &[("modelDescription.xml", MD.replace(r#" guid="{0d0e0a0d-0000-0000-0000-000000000001}""#, "").as_bytes())],
    );
    let e = err(&p);
    assert!(e.contains("schema") && e.contains("guid"), "{e}");
}

#[test]
fn fmi_version_3() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("fmi3.fmu");
    common::write_zip(
        &p,
        &[("modelDescription.xml", MD.replace("fmiVersion=\"2.0\"", "fmiVersion=\"3.0\"").as_bytes())],
    );
    let e = err(&p);
    assert!(e.contains("fmiVersion=\"3.0\"") && e.contains("only FMI 2.0"), "{e}");
}

#[test]
fn not_co_simulation() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("me.fmu");
    let md = MD.replace(r#"<CoSimulation modelIdentifier="stub"/>"#, r#"<ModelExchange modelIdentifier="stub"/>"#);
    common::write_zip(&p, &[("modelDescription.xml", md.as_bytes())]);
    let e = err(&p);
    assert!(e.contains("not a co-simulation FMU"), "{e}");
}

#[test]
fn missing_binary() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("nobin.fmu");
    common::write_zip(&p, &[("modelDescription.xml", MD.as_bytes()), ("binaries/win64/stub.dll", b"MZ")]);
    let e = err(&p);
    assert!(
        e.contains("no binary for linux64: expected binaries/linux64/stub.so")
            && e.contains("it has: binaries/win64/stub.dll"),
        "{e}"
    );
}

#[test]
fn entries_that_could_escape_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    for (k, name) in ["../evil.txt", "resources/../../evil.txt", "/abs.txt", "resources\\win.txt"].iter().enumerate() {
        let p = dir.path().join(format!("evil{k}.fmu"));
        common::write_zip(&p, &[("modelDescription.xml", MD.as_bytes()), (name, b"x")]);
        let e = err(&p);
        assert!(e.contains("refusing zip entry"), "{e}");
    }
    assert!(!dir.path().parent().unwrap().join("evil.txt").exists());
}

#[test]
fn a_binary_without_every_fmi_function() {
    let dir = tempfile::tempdir().unwrap();
    let lib = stub_library(dir.path(), &["OMIT_CANCEL_STEP"]);
    let p = dir.path().join("nocancel.fmu");
    common::write_zip(
        &p,
        &[("modelDescription.xml", MD.as_bytes()), ("binaries/linux64/stub.so", &std::fs::read(lib).unwrap())],
    );
    let e = err(&p);
    assert!(e.contains("does not export fmi2CancelStep"), "{e}");
    let p = dir.path().join("garbage.fmu");
    common::write_zip(&p, &[("modelDescription.xml", MD.as_bytes()), ("binaries/linux64/stub.so", b"not an ELF file")]);
    let e = err(&p);
    assert!(e.contains("cannot load binaries/linux64/stub.so"), "{e}");
}

#[test]
fn instantiate_returning_null_reports_what_the_fmu_logged() {
    let dir = tempfile::tempdir().unwrap();
    let lib = stub_library(dir.path(), &[]);
    let p = dir.path().join("stub.fmu");
    common::write_zip(
        &p,
        &[("modelDescription.xml", MD.as_bytes()), ("binaries/linux64/stub.so", &std::fs::read(lib).unwrap())],
    );
    let fmu = Fmu::open(&p).unwrap();
    assert_eq!(fmu.model_identifier(), "stub");
    let e = fmu.instantiate("inst", SlaveOptions::default()).unwrap_err();
    let s = e.to_string();
    assert!(matches!(e, FmuError::Instantiate { .. }));
    assert!(s.contains("stub.fmu") && s.contains("fmi2Instantiate of 'inst' returned NULL"), "{s}");
    // The printf-style message, formatted by the C logger shim, with the resource URI passed.
    assert!(s.contains("license 42 missing") && s.contains("from file:///") && s.contains("/resources"), "{s}");
}
