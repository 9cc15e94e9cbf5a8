//! Packing a unit crate into an FMU (the test unit `tests/fixtures/gain-unit`, built by cargo
//! like fmu-dem and fmu-mbd are): the archive's layout, its determinism, the rewritten system
//! file, running the packed FMU, and the FMU-state calls of an fmu-core unit.

mod common;

use std::path::{Path, PathBuf};

use host::fmu::{Fmu, SlaveOptions};
use host::master::{run_system, RunOptions};
use host::pack::{pack, write_model_descriptions, PackError, PackOptions};
use host::system::System;

fn fixture() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/gain-unit")
}

/// The unit's own target dir (not the one of the `cargo test` running us).
fn opts() -> PackOptions {
    PackOptions {
        workspace: fixture(),
        target_dir: Some(PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("gain-unit-target")),
        quiet: true,
        ..PackOptions::default()
    }
}

fn system(dir: &Path, extra: &str) -> System {
    let res = dir.join("g_res");
    std::fs::create_dir_all(res.join("tables")).unwrap();
    std::fs::write(res.join("offset.txt"), "0.25\n").unwrap();
    std::fs::write(res.join("tables/note.txt"), "nested\n").unwrap();
    let text = format!(
        r#"
name = "gain-demo"
[experiment]
stop = 1.0
step = 0.25

[[component]]
name = "g"
unit = "gain-unit"
resources = "g_res"
[component.parameters]
k = 3.0
u = 2

[output]
signals = ["g.y", "g.x"]
{extra}
"#
    );
    std::fs::write(dir.join("system.toml"), text).unwrap();
    System::load(dir).unwrap()
}

#[test]
fn the_test_units_exports_are_fresh() {
    let path = fixture().join("src/fmi2_exports.rs");
    fmu_core::exports::check_generated(&path, &fmu_core::exports::source("crate::GainUnit")).unwrap();
}

#[test]
fn packs_a_unit_into_a_deterministic_fmu_that_runs() {
    let dir = tempfile::tempdir().unwrap();
    let sys = system(dir.path(), "");
    let out = dir.path().join("out");
    let packed = pack(&sys, &out, &opts()).unwrap();
    let fmu_path = out.join("g.fmu");
    assert_eq!(packed.fmus, std::slice::from_ref(&fmu_path));

    let mut z = zip::ZipArchive::new(std::fs::File::open(&fmu_path).unwrap()).unwrap();
    let names: Vec<String> = (0..z.len()).map(|k| z.by_index(k).unwrap().name().to_owned()).collect();
    assert_eq!(
        names,
        [
            "binaries/linux64/gain_unit.so",
            "documentation/index.html",
            "modelDescription.xml",
            "resources/offset.txt",
            "resources/tables/note.txt"
        ]
    );
    let doc =
        String::from_utf8(host::fmu::archive::read_entry(&fmu_path, "documentation/index.html").unwrap().unwrap())
            .unwrap();
    assert!(doc.contains("<code>y</code>") && doc.contains("k*u + p"), "{doc}");

    // The same sources give the same bytes.
    let first = std::fs::read(&fmu_path).unwrap();
    pack(&sys, &out, &opts()).unwrap();
    assert_eq!(first, std::fs::read(&fmu_path).unwrap(), "packing is not deterministic");

    // OUT/system.toml names the packed FMU and runs.
    let text = std::fs::read_to_string(out.join("system.toml")).unwrap();
    assert!(text.contains("fmu = \"g.fmu\"") && !text.contains("unit ="), "{text}");
    let again = System::load(&out).unwrap();
    assert_eq!(again.components[0].parameters["k"], 3.0);
    let run = run_system(&again, &RunOptions::default()).unwrap();
    assert!(run.complete, "{:?}", run.error);
    assert_eq!(run.signal("g.y").unwrap(), [6.25; 5]);
    assert_eq!(run.signal("g.x").unwrap(), [0.0, 0.5, 1.0, 1.5, 2.0]);
    assert_eq!(run.times, [0.0, 0.25, 0.5, 0.75, 1.0]);
    assert_eq!(run.components[0].model_identifier, "gain_unit");

    // The checked-in copy of a description is the FMU's.
    let md_dir = dir.path().join("md");
    let written = write_model_descriptions(&sys, &md_dir, &opts()).unwrap();
    assert_eq!(written, [md_dir.join("gain-demo/g.xml")]);
    let in_fmu = host::fmu::archive::read_entry(&fmu_path, "modelDescription.xml").unwrap().unwrap();
    assert_eq!(std::fs::read(&written[0]).unwrap(), in_fmu);
}

#[test]
fn a_packed_unit_saves_restores_and_serializes_its_state() {
    let dir = tempfile::tempdir().unwrap();
    let sys = system(dir.path(), "");
    let packed = pack(&sys, &dir.path().join("out"), &opts()).unwrap();
    let fmu = Fmu::open(&packed.fmus[0]).unwrap();
    let mut s = fmu.instantiate("g", SlaveOptions::default()).unwrap();
    s.setup_experiment(None, 0.0, Some(10.0)).unwrap();
    s.enter_initialization_mode().unwrap();
    s.set("u", 1.0).unwrap();
    s.exit_initialization_mode().unwrap();
    s.do_step(0.0, 0.5).unwrap();
    let saved = s.get_state().unwrap();
    let bytes = s.serialize_state(&saved).unwrap();
    s.do_step(0.5, 0.5).unwrap();
    let x_after = s.get("x").unwrap();
    assert_eq!(x_after, 1.0);
    s.set_state(&saved).unwrap();
    assert_eq!(s.get("x").unwrap(), 0.5);
    assert_eq!(s.time(), 0.5);
    s.do_step(0.5, 0.5).unwrap();
    assert_eq!(s.get("x").unwrap().to_bits(), x_after.to_bits());
    let restored = s.deserialize_state(&bytes).unwrap();
    s.set_state(&restored).unwrap();
    assert_eq!(s.get("x").unwrap(), 0.5);
    s.free_state(saved).unwrap();
    s.free_state(restored).unwrap();
    // A wrong-state call is refused by the FMU with its message in the error.
    let e = s.setup_experiment(None, 0.0, None).unwrap_err().to_string();
    assert!(e.contains("fmi2SetupExperiment"), "{e}");
    let e = s.do_step(0.7, 0.5).unwrap_err().to_string();
    assert!(e.contains("fmi2DoStep at t = 0.7 s returned fmi2Error") && e.contains("not the expected"), "{e}");
}

#[test]
fn a_unit_that_does_not_exist_is_a_cargo_error() {
    let dir = tempfile::tempdir().unwrap();
    let sys = system(dir.path(), "");
    let mut bad = sys.clone();
    bad.components[0].unit = Some("no-such-unit".into());
    let e = pack(&bad, &dir.path().join("out"), &opts()).unwrap_err();
    assert!(matches!(e, PackError::Cargo { .. }), "{e}");
    assert!(e.to_string().contains("no-such-unit"), "{e}");
}

#[test]
fn a_connection_to_an_unknown_variable_is_found_at_pack_time() {
    let dir = tempfile::tempdir().unwrap();
    let sys = system(dir.path(), "");
    let mut bad = sys.clone();
    bad.connections.push(host::system::Connection { from: "g.y".into(), to: "g.uu".into() });
    let e = pack(&bad, &dir.path().join("out"), &opts()).unwrap_err().to_string();
    assert!(
        e.contains("[[connection]] #1") && e.contains("g has no variable 'uu'") && e.contains("close names: u"),
        "{e}"
    );
}

/// An outside master agrees: fmpy validates the packed FMU and simulates it to the values the
/// host computes.
#[test]
fn fmpy_validates_the_packed_fmu_and_simulates_it_like_the_host() {
    let dir = tempfile::tempdir().unwrap();
    let sys = system(dir.path(), "");
    let packed = pack(&sys, &dir.path().join("out"), &opts()).unwrap();
    let fmu = &packed.fmus[0];
    let py = &common::pyenv().python;
    let o = std::process::Command::new(py).args(["-m", "fmpy", "validate"]).arg(fmu).output().unwrap();
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(
        o.status.success() && stdout.contains("No problems found"),
        "fmpy validate: {stdout}{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let script = format!(
        "import fmpy\nr = fmpy.simulate_fmu({:?}, stop_time=1.0, output_interval=0.25, start_values={{'u': 2.0, 'k': 3.0}}, output=['y', 'x'])\nprint(' '.join(repr(float(v)) for row in r for v in row))\n",
        fmu.display().to_string()
    );
    let o = std::process::Command::new(py).arg("-c").arg(script).output().unwrap();
    assert!(o.status.success(), "fmpy simulate: {}", String::from_utf8_lossy(&o.stderr));
    let values: Vec<f64> = String::from_utf8_lossy(&o.stdout).split_whitespace().map(|v| v.parse().unwrap()).collect();
    let run = run_system(&packed.system, &RunOptions::default()).unwrap();
    let ours: Vec<f64> = run.times.iter().zip(&run.rows).flat_map(|(t, r)| [*t, r[0], r[1]]).collect();
    assert_eq!(values, ours, "fmpy (time, y, x) rows differ from the host's");
}
