//! The `seedsim` command line in the forms other tools depend on: `pack`, `run` (packing the
//! units it names, `--set`, `--algorithm`, `--step`, `--stop`, `--quiet`), `info` and `validate`,
//! with a unit crate (`tests/fixtures/gain-unit`) and pythonfmu FMUs.

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn fixture() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/gain-unit")
}

/// `seedsim` with the test unit's workspace and its own target dir.
fn seedsim(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_seedsim"))
        .args(args)
        .env("SEEDSIM_WORKSPACE", fixture())
        .env("CARGO_TARGET_DIR", PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("gain-unit-target"))
        .output()
        .unwrap()
}

fn text(o: &Output) -> (String, String) {
    (String::from_utf8_lossy(&o.stdout).into_owned(), String::from_utf8_lossy(&o.stderr).into_owned())
}

fn example(dir: &Path) -> PathBuf {
    let ex = dir.join("example");
    std::fs::create_dir_all(ex.join("g")).unwrap();
    std::fs::write(ex.join("g/offset.txt"), "0.25").unwrap();
    std::fs::write(
        ex.join("system.toml"),
        r#"name = "gain-cli"
[experiment]
stop = 1.0
step = 0.25
algorithm = "jacobi"

[[component]]
name = "g"
unit = "gain-unit"
resources = "g"
[component.parameters]
u = 2

[output]
signals = ["g.y", "g.x"]
"#,
    )
    .unwrap();
    ex
}

#[test]
fn run_packs_the_units_and_writes_signals_and_metadata() {
    let dir = tempfile::tempdir().unwrap();
    let ex = example(dir.path());
    let out = dir.path().join("out");
    let o = seedsim(&[
        "run",
        ex.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--set",
        "g.k=4",
        "--stop",
        "0.5",
        "--algorithm",
        "gauss-seidel",
        "--quiet",
    ]);
    let (stdout, stderr) = text(&o);
    assert!(o.status.success(), "{stdout}\n{stderr}");
    assert_eq!(stdout.lines().count(), 1, "one summary line: {stdout}");
    assert!(stdout.contains("gain-cli: complete, 2 steps"), "{stdout}");
    assert!(out.join("fmus/g.fmu").is_file() && out.join("fmus/system.toml").is_file());
    let (header, rows) = host::results::read_csv(&out.join("signals.csv")).unwrap();
    assert_eq!(header, ["time", "g.y", "g.x"]);
    assert_eq!(rows, [[0.0, 8.25, 0.0], [0.25, 8.25, 0.5], [0.5, 8.25, 1.0]]);
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("run.json")).unwrap()).unwrap();
    assert_eq!(json["complete"], true);
    assert_eq!(json["algorithm"], "gauss-seidel");
    assert_eq!(json["stop"], 0.5);
    assert_eq!(json["steps"], 2);
    assert_eq!(json["system"], "gain-cli");
    assert_eq!(json["host_version"], host::VERSION);
    let g = &json["components"][0];
    assert_eq!(g["model_identifier"], "gain_unit");
    assert_eq!(g["parameters"]["k"], 4.0);
    assert!(g["guid"].as_str().unwrap().starts_with('{'));
    assert!(g["fmu"].as_str().unwrap().ends_with("out/fmus/g.fmu"));
    assert!(json["system_file"].as_str().unwrap().ends_with("example/system.toml"));
    assert!(json["wall_time_s"].as_f64().unwrap() >= 0.0 && g["do_step_wall_s"].as_f64().is_some());
}

#[test]
fn pack_info_and_validate() {
    let dir = tempfile::tempdir().unwrap();
    let ex = example(dir.path());
    let out = dir.path().join("packed");
    let o = seedsim(&["pack", ex.join("system.toml").to_str().unwrap(), "--out", out.to_str().unwrap(), "--quiet"]);
    let (stdout, stderr) = text(&o);
    assert!(o.status.success(), "{stdout}\n{stderr}");
    assert!(stdout.contains("g.fmu") && stdout.contains("system.toml"), "{stdout}");

    let o = seedsim(&["info", out.join("g.fmu").to_str().unwrap()]);
    let (stdout, stderr) = text(&o);
    assert!(o.status.success(), "{stderr}");
    assert!(stdout.contains("Model Identifier           gain_unit"), "{stdout}");
    assert!(stdout.contains("canGetAndSetFMUstate                     true"), "{stdout}");
    let p_row = stdout.lines().find(|l| l.trim_start().starts_with("p ")).unwrap();
    for field in ["parameter", "fixed", "Real", "0.25", "m", "Offset"] {
        assert!(p_row.contains(field), "{p_row}");
    }

    let o = seedsim(&["validate", out.join("g.fmu").to_str().unwrap()]);
    let (stdout, stderr) = text(&o);
    assert!(o.status.success(), "{stdout}\n{stderr}");
    assert!(stdout.contains("valid FMI 2.0 co-simulation FMU"), "{stdout}");
    for sys in [ex.clone(), out.clone()] {
        let o = seedsim(&["validate", sys.to_str().unwrap()]);
        let (stdout, stderr) = text(&o);
        assert!(o.status.success(), "{stdout}\n{stderr}");
        assert!(stdout.contains("valid system 'gain-cli': 1 components"), "{stdout}");
    }
    let bad = ex.join("bad.toml");
    let sys = std::fs::read_to_string(ex.join("system.toml")).unwrap();
    std::fs::write(&bad, sys.replace("u = 2", "uu = 2")).unwrap();
    let o = seedsim(&["validate", bad.to_str().unwrap()]);
    let (_, stderr) = text(&o);
    assert!(!o.status.success());
    assert!(
        stderr.contains("bad.toml")
            && stderr.contains("[[component]] 'g' parameter 'uu'")
            && stderr.contains("close names: u"),
        "{stderr}"
    );
}

#[test]
fn bad_set_arguments_are_refused_with_the_form_expected() {
    let dir = tempfile::tempdir().unwrap();
    let ex = example(dir.path());
    let out = dir.path().join("out");
    for (arg, expect) in [
        ("gk=4", "expected component.parameter=value"),
        ("g.k", "no '=' found"),
        ("g.k=four", "'four' is not a finite number"),
        ("h.k=4", "no component named 'h'"),
    ] {
        let o = seedsim(&["run", ex.to_str().unwrap(), "--out", out.to_str().unwrap(), "--set", arg, "--quiet"]);
        let (_, stderr) = text(&o);
        assert!(!o.status.success(), "{arg} was accepted");
        assert!(stderr.contains(expect), "--set {arg}: {stderr}");
    }
    assert!(!out.join("signals.csv").exists());
    let o = seedsim(&["run", ex.to_str().unwrap(), "--out", out.to_str().unwrap(), "--step", "0", "--quiet"]);
    let (_, stderr) = text(&o);
    assert!(!o.status.success() && stderr.contains("[experiment] step"), "{stderr}");
    let o = seedsim(&["run", ex.to_str().unwrap(), "--out", out.to_str().unwrap(), "--algorithm", "newton"]);
    let (_, stderr) = text(&o);
    assert!(!o.status.success() && stderr.contains("unknown algorithm 'newton'"), "{stderr}");
}

#[test]
fn a_failed_run_exits_nonzero_and_writes_a_partial_csv() {
    let dir = tempfile::tempdir().unwrap();
    let env = common::pyenv();
    common::build_pythonfmu("Counter", dir.path(), &[]);
    std::fs::write(
        dir.path().join("system.toml"),
        "name = \"counter\"\n[experiment]\nstop = 1\nstep = 0.1\n[[component]]\nname = \"c\"\nfmu = \"Counter.fmu\"\n[component.parameters]\nfail_at = 4\n[output]\nsignals = [\"c.n\"]\n",
    )
    .unwrap();
    let out = dir.path().join("out");
    let o = Command::new(env!("CARGO_BIN_EXE_seedsim"))
        .args(["run", dir.path().to_str().unwrap(), "--out", out.to_str().unwrap()])
        // pythonfmu binaries expect the Python C API in the process, as in a Python host.
        .env("LD_PRELOAD", &env.libpython)
        .output()
        .unwrap();
    let (stdout, stderr) = text(&o);
    assert_eq!(o.status.code(), Some(1), "{stdout}\n{stderr}");
    assert!(
        stdout.contains("counter: FAILED, 3 steps") && stdout.contains("fmi2DoStep at t = 0.3 s returned"),
        "{stdout}"
    );
    assert!(!out.join("signals.csv").exists());
    let (_, rows) = host::results::read_csv(&out.join("signals.partial.csv")).unwrap();
    assert_eq!(rows.iter().map(|r| r[1]).collect::<Vec<_>>(), [0.0, 1.0, 2.0, 3.0]);
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("run.json")).unwrap()).unwrap();
    assert_eq!(json["complete"], false);
    assert_eq!(json["error"]["component"], "c");
    assert_eq!(json["error"]["call"], "fmi2DoStep");
}
