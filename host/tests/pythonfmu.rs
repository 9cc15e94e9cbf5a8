//! The host against third-party FMUs built with pythonfmu (FMI 2.0 co-simulation FMUs from
//! Python classes, `host/tests/python/*.py`): import, instantiate, run, and get the values the
//! FMU computes; and the master on two of them, Jacobi against Gauss–Seidel, on a case small
//! enough to check by hand.

mod common;

use std::path::Path;

use host::fmu::{Fmu, FmuError, SlaveOptions};
use host::master::{run_system, RunOptions};
use host::system::System;

fn gain(dir: &Path) -> Fmu {
    common::preload_libpython();
    Fmu::open(common::build_pythonfmu("Gain", dir, &[])).expect("the pythonfmu FMU opens")
}

#[test]
fn imports_a_pythonfmu_fmu_and_gets_the_values_it_computes() {
    let _py = common::python_lock();
    let dir = tempfile::tempdir().unwrap();
    let fmu = gain(dir.path());
    let md = fmu.model_description();
    assert_eq!(md.model_name, "Gain");
    assert_eq!(fmu.model_identifier(), "Gain");
    assert!(md.generation_tool.as_deref().unwrap_or("").contains("PythonFMU"));

    let mut s = fmu.instantiate("gain", SlaveOptions::default()).unwrap();
    s.set("k", 3.0).unwrap();
    s.set("p", 0.5).unwrap();
    s.setup_experiment(None, 0.0, Some(1.0)).unwrap();
    s.enter_initialization_mode().unwrap();
    s.set("u", 2.0).unwrap();
    s.exit_initialization_mode().unwrap();
    s.do_step(0.0, 0.1).unwrap();
    assert_eq!(s.get("y").unwrap(), 3.0 * 2.0 + 0.5);
    assert!((s.get("x").unwrap() - 0.2).abs() < 1e-15);

    // After a Set, no Get from the same FMU before its next DoStep.
    s.set("u", 1.0).unwrap();
    let e = s.get("y").unwrap_err();
    assert!(matches!(e, FmuError::Sequence { .. }), "{e}");
    s.do_step(0.1, 0.1).unwrap();
    assert_eq!(s.get("y").unwrap(), 3.5);
    assert!((s.get("x").unwrap() - 0.3).abs() < 1e-15);
    assert_eq!(s.time(), 0.1 + 0.1);

    let e = s.get("kk").unwrap_err().to_string();
    assert!(e.contains("no variable named 'kk'") && e.contains("close names: k"), "{e}");
    let e = s.set("y", 1.0).unwrap_err().to_string();
    assert!(e.contains("cannot be set") && e.contains("output"), "{e}");
    // The capability flags say no FMU state: a clear error, the FMU is not called.
    let e = s.get_state().unwrap_err().to_string();
    assert!(e.contains("canGetAndSetFMUstate=\"false\""), "{e}");
    let e = s.set_real_input_derivatives(&[0], &[1], &[1.0]).unwrap_err().to_string();
    assert!(e.contains("canInterpolateInputs"), "{e}");
    s.terminate().unwrap();
}

fn two_fmu_system(dir: &Path, algorithm: &str, order: &str, fail_at: f64) -> System {
    common::preload_libpython();
    common::build_pythonfmu("Counter", &dir.join("fmus"), &[]);
    common::build_pythonfmu("Gain", &dir.join("fmus"), &[]);
    let text = format!(
        r#"
name = "counter-gain"
[experiment]
stop = 0.3
step = 0.1
algorithm = "{algorithm}"
{order}

[[component]]
name = "gain"
fmu = "fmus/Gain.fmu"
[component.parameters]
p = 0.5

[[component]]
name = "counter"
fmu = "fmus/Counter.fmu"
[component.parameters]
fail_at = {fail_at}

[[connection]]
from = "counter.n"
to = "gain.u"

[output]
signals = ["gain.y", "gain.x"]
"#
    );
    let path = dir.join("system.toml");
    std::fs::write(&path, text).unwrap();
    System::load(&path).unwrap()
}

/// counter.n after step k is k. gain steps with u held: y = 2u + 0.5, x += u·h.
/// Jacobi: gain sees n(t_k) while stepping from t_k, so y(t_k+1) = 2k + 0.5.
/// Gauss–Seidel with counter first: gain sees n(t_k+1) = k + 1, so y(t_k+1) = 2(k+1) + 0.5.
/// Gauss–Seidel with gain first is Jacobi again.
#[test]
fn jacobi_and_gauss_seidel_give_the_hand_computed_values() {
    let _py = common::python_lock();
    let dir = tempfile::tempdir().unwrap();
    let cases = [
        ("jacobi", "", vec![0.0, 0.5, 2.5, 4.5], vec![0.0, 0.0, 0.1, 0.3]),
        ("gauss-seidel", r#"order = ["counter", "gain"]"#, vec![0.0, 2.5, 4.5, 6.5], vec![0.0, 0.1, 0.3, 0.6]),
        ("gauss-seidel", r#"order = ["gain", "counter"]"#, vec![0.0, 0.5, 2.5, 4.5], vec![0.0, 0.0, 0.1, 0.3]),
    ];
    for (k, (algorithm, order, y, x)) in cases.into_iter().enumerate() {
        let sub = dir.path().join(format!("case{k}"));
        let system = two_fmu_system(&sub, algorithm, order, 0.0);
        let run = run_system(&system, &RunOptions::default()).unwrap();
        assert!(run.complete, "{:?}", run.error);
        assert_eq!(run.algorithm, algorithm);
        assert_eq!(run.signals, ["counter.n", "gain.y", "gain.x"]);
        assert_eq!(run.times, [0.0, 0.1, 0.2, 0.3]);
        assert_eq!(run.signal("counter.n").unwrap(), [0.0, 1.0, 2.0, 3.0], "{algorithm} {order}");
        assert_eq!(run.signal("gain.y").unwrap(), y, "{algorithm} {order}");
        let got_x = run.signal("gain.x").unwrap();
        for (g, e) in got_x.iter().zip(&x) {
            assert!((g - e).abs() < 1e-12, "{algorithm} {order}: x = {got_x:?}, expected {x:?}");
        }
        assert_eq!(run.steps, 3);
        assert!(run.components.iter().all(|c| c.do_steps == 3));
        let csv = run.write(&sub.join("out")).unwrap();
        let (header, rows) = host::results::read_csv(&csv).unwrap();
        assert_eq!(header, ["time", "counter.n", "gain.y", "gain.x"]);
        assert_eq!(rows.len(), 4);
        assert_eq!(rows[3][2], y[3]);
    }
}

#[test]
fn a_run_that_fails_part_way_keeps_what_it_computed_and_says_so() {
    let _py = common::python_lock();
    let dir = tempfile::tempdir().unwrap();
    let system = two_fmu_system(dir.path(), "jacobi", "", 3.0);
    // pythonfmu forwards the messages of its Python slave (errors too) only with loggingOn.
    let run = run_system(&system, &RunOptions { logging_on: true, ..RunOptions::default() }).unwrap();
    assert!(!run.complete);
    let e = run.error.as_ref().unwrap();
    assert_eq!(e.component.as_deref(), Some("counter"));
    assert_eq!(e.call.as_deref(), Some("fmi2DoStep"));
    assert_eq!(e.time, Some(0.2));
    assert!(e.message.contains("refused on purpose"), "{}", e.message);
    assert_eq!(run.times, [0.0, 0.1, 0.2]);
    assert_eq!(run.steps, 2);
    let out = dir.path().join("out");
    let csv = run.write(&out).unwrap();
    assert_eq!(csv.file_name().unwrap(), "signals.partial.csv");
    assert!(!out.join("signals.csv").exists());
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("run.json")).unwrap()).unwrap();
    assert_eq!(json["complete"], false);
    assert_eq!(json["error"]["component"], "counter");
    assert_eq!(json["error"]["time"], 0.2);
}

#[test]
fn saves_restores_and_serializes_the_state_of_a_pythonfmu_fmu() {
    let _py = common::python_lock();
    let dir = tempfile::tempdir().unwrap();
    common::preload_libpython();
    let fmu = Fmu::open(common::build_pythonfmu("Gain", dir.path(), &["--handle-state", "--serialize-state"])).unwrap();
    let mut s = fmu.instantiate("gain", SlaveOptions::default()).unwrap();
    s.setup_experiment(None, 0.0, None).unwrap();
    s.enter_initialization_mode().unwrap();
    s.set("u", 1.0).unwrap();
    s.exit_initialization_mode().unwrap();
    s.do_step(0.0, 0.5).unwrap();
    let saved = s.get_state().unwrap();
    let bytes = s.serialize_state(&saved).unwrap();
    assert!(!bytes.is_empty());
    s.do_step(0.5, 0.5).unwrap();
    assert_eq!(s.get("x").unwrap(), 1.0);
    s.set_state(&saved).unwrap();
    assert_eq!(s.get("x").unwrap(), 0.5);
    assert_eq!(s.time(), 0.5);
    s.do_step(0.5, 0.5).unwrap();
    let restored = s.deserialize_state(&bytes).unwrap();
    s.set_state(&restored).unwrap();
    assert_eq!(s.get("x").unwrap(), 0.5);
    s.free_state(saved).unwrap();
    s.free_state(restored).unwrap();
}
