//! Accuracy of the master algorithms on the classic two-mass oscillator split over two FMUs
//! (see `coupling/mod.rs` for the split and its force–displacement causality), against the
//! analytic solution exp(A·t)·z(0): the error for h, h/2, h/4, h/8 and the observed order of
//! every algorithm, printed as a table (`cargo test --release -p host --test coupling_accuracy
//! -- --nocapture`); and what the master must do around it: capability flags respected up
//! front, zero-order-hold fallbacks reported, energy residuals, statistics in run.json, and a
//! failing FMU (fmi2Error, fmi2Fatal, a panic, fmi2Discard) stopping the run cleanly.

mod coupling;

use std::path::Path;

use coupling::{do_steps, fmus, load, run_text, without, Oscillator};
use host::master::{run_system, RunOptions};
use host::results::Run;

/// The communication steps of the order study: h, h/2, h/4, h/8.
const H: [f64; 4] = [0.01, 0.005, 0.0025, 0.00125];
/// Its duration \[s\].
const T: f64 = 2.0;

fn fixed(algorithm: &str, extrapolation: &str, h: f64) -> String {
    format!("stop = {T:?}\nstep = {h:?}\nalgorithm = \"{algorithm}\"\nextrapolation = \"{extrapolation}\"")
}

fn iterative(h: f64) -> String {
    format!(
        "stop = {T:?}\nstep = {h:?}\nalgorithm = \"iterative\"\nextrapolation = \"linear\"\n[experiment.iterative]\ntolerance = 1e-10\nabsolute_tolerance = 1e-10\nmax_iterations = 30"
    )
}

/// Adaptive Jacobi with linear extrapolation at tolerance `tol`, first step `h`.
fn adaptive(tol: f64, h: f64, stop: f64) -> String {
    format!(
        "stop = {stop:?}\nstep = {h:?}\nalgorithm = \"jacobi\"\nextrapolation = \"linear\"\n[experiment.adaptive]\ntolerance = {tol:?}\nmin_step = 1e-5\nmax_step = 0.05"
    )
}

fn order(e: &[f64], h: &[f64]) -> Vec<f64> {
    e.windows(2).zip(h.windows(2)).map(|(e, h)| (e[0] / e[1]).ln() / (h[0] / h[1]).ln()).collect()
}

struct Row {
    name: &'static str,
    h: Vec<f64>,
    steps: Vec<usize>,
    do_steps: Vec<usize>,
    errors: Vec<f64>,
    energy: Vec<f64>,
}

impl Row {
    fn orders(&self) -> Vec<f64> {
        order(&self.errors, &self.h)
    }
}

fn study(name: &'static str, experiment: impl Fn(usize) -> String) -> Row {
    let osc = Oscillator::default();
    let f = fmus();
    let dir = tempfile::tempdir().unwrap();
    let mut row =
        Row { name, h: Vec::new(), steps: Vec::new(), do_steps: Vec::new(), errors: Vec::new(), energy: Vec::new() };
    for k in 0..H.len() {
        let run = run_text(&dir.path().join(k.to_string()), &osc.system(&experiment(k), &f.a, &f.b, "", ""));
        assert!(run.complete, "{name}: {:?}", run.error);
        let c = run.coupling.as_ref().unwrap();
        row.h.push((run.stop - run.start) / c.accepted_steps as f64);
        row.steps.push(c.accepted_steps);
        row.do_steps.push(do_steps(&run));
        row.errors.push(osc.error(&run));
        row.energy.push(c.energy_residual_relative.unwrap());
    }
    row
}

fn print(rows: &[Row]) {
    println!("\ntwo-mass oscillator, T = {T} s, max position error against exp(A·t)·z(0)");
    println!(
        "{:<30} {:>10} {:>6} {:>8} {:>11} {:>6} {:>9}",
        "algorithm", "h [s]", "steps", "DoSteps", "error [m]", "order", "E_res/E"
    );
    for r in rows {
        let o = r.orders();
        for k in 0..r.h.len() {
            let ord = if k == 0 { "".to_owned() } else { format!("{:.2}", o[k - 1]) };
            let name = if k == 0 { r.name } else { "" };
            println!(
                "{name:<30} {:>10.3e} {:>6} {:>8} {:>11.3e} {ord:>6} {:>9.2e}",
                r.h[k], r.steps[k], r.do_steps[k], r.errors[k], r.energy[k]
            );
        }
    }
}

#[test]
fn the_fixture_exports_are_fresh() {
    let path = coupling::fixture().join("src/fmi2_exports.rs");
    fmu_core::exports::check_generated(&path, &fmu_core::exports::source("crate::OscillatorUnit")).unwrap();
}

#[test]
fn the_analytic_solution_solves_the_ode() {
    let osc = Oscillator::default();
    let a = osc.matrix();
    let (t, d) = (0.7, 1e-5);
    let central = (osc.exact(t + d) - osc.exact(t - d)) / (2.0 * d);
    assert!((central - a * osc.exact(t)).norm() < 1e-6, "{central} vs {}", a * osc.exact(t));
    assert_eq!(osc.exact(0.0), nalgebra::Vector4::from(osc.z0));
}

/// The table of errors and observed orders of every algorithm, and what it must show.
#[test]
fn every_algorithm_converges_at_its_order() {
    let rows = vec![
        study("Jacobi, constant (ZOH)", |k| fixed("jacobi", "constant", H[k])),
        study("Gauss-Seidel, constant", |k| fixed("gauss-seidel", "constant", H[k])),
        study("Jacobi, linear", |k| fixed("jacobi", "linear", H[k])),
        study("Gauss-Seidel, linear", |k| fixed("gauss-seidel", "linear", H[k])),
        study("iterative (tol 1e-10)", |k| iterative(H[k])),
        study("adaptive Jacobi lin, 1e-3/4^k", |k| adaptive(1e-3 / 4f64.powi(k as i32), H[0], T)),
    ];
    print(&rows);
    for r in &rows[..2] {
        for o in r.orders() {
            assert!((0.8..=1.3).contains(&o), "{}: order {o} is not ≈ 1", r.name);
        }
    }
    for r in &rows[2..5] {
        for o in r.orders() {
            assert!(o >= 1.8, "{}: order {o} is below 1.8", r.name);
        }
    }
    let iterative = &rows[4];
    for (k, h) in H.iter().enumerate() {
        assert!(
            iterative.errors[k] < 0.05 * rows[0].errors[k],
            "iterative is not much better than Jacobi ZOH at h = {h}"
        );
        assert!(
            iterative.errors[k] < rows[2].errors[k].min(rows[3].errors[k]),
            "iterative is not better than the explicit linear schemes at h = {h}"
        );
        assert!(iterative.errors[k] < 2e-3, "iterative error {} at h = {h} is not bounded", iterative.errors[k]);
    }
    // The energy residual of an explicit scheme goes to zero with the step; at the converged
    // fixed point both sides see the same interface, so it vanishes.
    for r in &rows[..4] {
        assert!(r.energy[3] < 0.5 * r.energy[0], "{}: energy residual {:?} does not shrink", r.name, r.energy);
    }
    assert!(iterative.energy.iter().all(|e| *e < 1e-9), "iterative energy residual {:?}", iterative.energy);
    // The adaptive runs follow the tolerance: ~2nd order in their mean step, error ~ tolerance.
    let adaptive = &rows[5];
    for o in adaptive.orders() {
        assert!(o >= 1.7, "adaptive: order {o} in the mean step is below 1.7");
    }
}

/// A decaying transient (both masses damped to ground, 8 s): the adaptive step is small while
/// the fast mode rings and grows as it decays. It meets a maximum error of 5e-4 m with fewer
/// DoSteps (rejected attempts included) than a fixed step of the same cost can.
#[test]
fn adaptive_steps_reach_a_tolerance_with_fewer_steps_than_fixed() {
    let osc = Oscillator { c1: 1.0, c2: 1.0, ..Oscillator::default() };
    let (stop, target) = (8.0, 5e-4);
    let f = fmus();
    let dir = tempfile::tempdir().unwrap();
    let text = adaptive(1e-4, 0.01, stop).replace("\"jacobi\"", "\"gauss-seidel\"");
    let run = run_text(&dir.path().join("adaptive"), &osc.system(&text, &f.a, &f.b, "", ""));
    assert!(run.complete, "{:?}", run.error);
    let c = run.coupling.as_ref().unwrap();
    let (err, cost) = (osc.error(&run), do_steps(&run));
    println!(
        "adaptive Gauss-Seidel linear, tol 1e-4: {} steps ({} rejected), {cost} DoSteps, h in [{:.2e}, {:.2e}] s, error {err:.3e} m",
        c.accepted_steps, c.rejected_steps, c.min_step_s, c.max_step_s
    );
    assert!(err <= target, "adaptive error {err} above the target {target}");
    assert!(c.max_step_s > 5.0 * c.mean_step_s.min(0.01), "the step did not grow: {c:?}");
    // A fixed step with the same number of DoSteps misses the target.
    let n = cost / 2;
    let fixed_text =
        fixed("gauss-seidel", "linear", stop / n as f64).replace(&format!("stop = {T:?}"), &format!("stop = {stop:?}"));
    let same_cost = run_text(&dir.path().join("fixed"), &osc.system(&fixed_text, &f.a, &f.b, "", ""));
    let fixed_err = osc.error(&same_cost);
    println!("fixed Gauss-Seidel linear, {n} steps ({} DoSteps): error {fixed_err:.3e} m", do_steps(&same_cost));
    assert_eq!(do_steps(&same_cost), 2 * n);
    assert!(fixed_err > target, "a fixed step of the same cost meets the target too ({fixed_err})");
}

/// The run.json of a run, after [`Run::write`] into `dir`.
fn written(run: &Run, dir: &Path) -> serde_json::Value {
    run.write(dir).unwrap();
    serde_json::from_str(&std::fs::read_to_string(dir.join("run.json")).unwrap()).unwrap()
}

#[test]
fn run_json_holds_the_coupling_statistics() {
    let osc = Oscillator::default();
    let f = fmus();
    let dir = tempfile::tempdir().unwrap();
    let text = adaptive(1e-3, 0.01, 1.0);
    let run = run_text(&dir.path().join("adaptive"), &osc.system(&text, &f.a, &f.b, "", ""));
    let json = written(&run, &dir.path().join("adaptive/out"));
    let c = &json["coupling"];
    assert_eq!(c["step_control"], "adaptive");
    assert_eq!(c["extrapolation"], "linear");
    let accepted = c["accepted_steps"].as_u64().unwrap();
    assert_eq!(accepted, json["steps"].as_u64().unwrap());
    assert!(c["rejected_steps"].as_u64().unwrap() > 0, "{c}");
    let (min, mean, max) =
        (c["min_step_s"].as_f64().unwrap(), c["mean_step_s"].as_f64().unwrap(), c["max_step_s"].as_f64().unwrap());
    assert!(min < mean && mean < max && max <= 0.05, "{c}");
    assert!((mean * accepted as f64 - 1.0).abs() < 1e-9, "steps do not add up to the run: {c}");
    assert!(c["max_error_estimate"].as_f64().unwrap() <= 1.0 || c["forced_steps"].as_u64().unwrap() > 0, "{c}");
    let e = &c["energy"][0];
    assert_eq!((e["force"].as_str(), e["velocity"].as_str()), (Some("b.f_c"), Some("a.v")));
    let (rec, sent, res) =
        (e["received_j"].as_f64().unwrap(), e["sent_j"].as_f64().unwrap(), e["residual_j"].as_f64().unwrap());
    assert!((rec - sent - res).abs() < 1e-12 && e["transferred_j"].as_f64().unwrap() > rec.abs(), "{e}");
    assert!(c["energy_residual_relative"].as_f64().unwrap() < 1e-2, "{c}");
    // Recorded after every accepted step.
    assert_eq!(run.times.len() as u64, accepted + 1);
    assert!((run.times.last().unwrap() - 1.0).abs() < 1e-12);

    // Iterative: passes per step, and steps that ran out of passes.
    let text = "stop = 0.5\nstep = 0.01\nalgorithm = \"iterative\"\n[experiment.iterative]\ntolerance = 1e-12\nmax_iterations = 3";
    let run = run_text(&dir.path().join("iterative"), &osc.system(text, &f.a, &f.b, "", ""));
    let json = written(&run, &dir.path().join("iterative/out"));
    let c = &json["coupling"];
    assert_eq!((c["step_control"].as_str(), c["accepted_steps"].as_u64()), (Some("fixed"), Some(50)));
    assert_eq!((c["iterations"].as_u64(), c["max_iterations_per_step"].as_u64()), (Some(150), Some(3)));
    assert_eq!(c["unconverged_steps"].as_u64(), Some(50));
    assert_eq!(json["algorithm"], "iterative");
    assert_eq!(run.components[0].do_steps, 150);
}

/// An output interval makes the adaptive steps end on its multiples.
#[test]
fn adaptive_steps_end_on_the_output_interval() {
    let osc = Oscillator::default();
    let f = fmus();
    let dir = tempfile::tempdir().unwrap();
    let text = osc
        .system(&adaptive(1e-3, 0.01, 1.0), &f.a, &f.b, "", "")
        .replace("signals = [\"b.x\", \"b.v\"]", "signals = [\"b.x\", \"b.v\"]\ninterval = 0.1");
    let run = run_text(dir.path(), &text);
    assert!(run.complete, "{:?}", run.error);
    assert_eq!(run.times.len(), 11, "{:?}", run.times);
    for (k, t) in run.times.iter().enumerate() {
        assert!((t - 0.1 * k as f64).abs() < 1e-12, "{:?}", run.times);
    }
    assert!(run.coupling.unwrap().accepted_steps > 10);
}

#[test]
fn capability_flags_are_respected_up_front() {
    let osc = Oscillator::default();
    let f = fmus();
    let dir = tempfile::tempdir().unwrap();
    let frozen = without(&f.b, dir.path(), "b_no_state.fmu", &["canGetAndSetFMUstate", "canSerializeFMUstate"]);
    let error_of = |name: &str, experiment: &str, b: &Path| {
        let sys = load(&dir.path().join(name), &osc.system(experiment, &f.a, b, "", ""));
        run_system(&sys, &RunOptions::default()).map(|_| ()).unwrap_err().to_string()
    };
    // No rollback: iterative and adaptive (with rollback) are refused, naming the FMU.
    for (name, experiment) in [("it", iterative(0.01)), ("ad", adaptive(1e-3, 0.01, 0.5))] {
        let e = error_of(name, &experiment, &frozen);
        assert!(
            e.contains("component 'b'")
                && e.contains("canGetAndSetFMUstate=\"false\"")
                && e.contains("iterative")
                && e.contains("step rejection"),
            "{e}"
        );
        assert!(!e.contains("component 'a'"), "{e}");
    }
    // It still runs the explicit schemes, and an adaptive step without rollback (it is never
    // asked for its state: the host refuses fmi2GetFMUstate on it, which would fail the run).
    for (name, experiment) in
        [("gs", fixed("gauss-seidel", "linear", 0.01)), ("var", adaptive(1e-3, 0.01, 0.5) + "\nrollback = false")]
    {
        let sys = load(&dir.path().join(name), &osc.system(&experiment, &f.a, &frozen, "", ""));
        let run = run_system(&sys, &RunOptions::default()).unwrap();
        assert!(run.complete, "{name}: {:?}", run.error);
        let c = run.coupling.unwrap();
        assert_eq!(c.rejected_steps, 0);
        if name == "var" {
            assert_eq!(c.step_control, "variable");
            assert!(c.max_step_s > c.min_step_s);
        }
    }
    // No variable step: adaptive is refused with or without rollback; a fixed step runs.
    let fixed_only = without(&f.b, dir.path(), "b_fixed.fmu", &["canHandleVariableCommunicationStepSize"]);
    for (name, experiment) in
        [("ad2", adaptive(1e-3, 0.01, 0.5)), ("var2", adaptive(1e-3, 0.01, 0.5) + "\nrollback = false")]
    {
        let e = error_of(name, &experiment, &fixed_only);
        assert!(
            e.contains("component 'b'")
                && e.contains("canHandleVariableCommunicationStepSize=\"false\"")
                && e.contains("adaptive"),
            "{e}"
        );
    }
    let sys = load(&dir.path().join("fixed"), &osc.system(&iterative(0.01), &f.a, &fixed_only, "", ""));
    assert!(run_system(&sys, &RunOptions::default()).unwrap().complete);
}

/// Linear extrapolation where the receiver cannot take input derivatives: those inputs fall
/// back to a zero-order hold, run.json says which and why, and the order drops to 1.
#[test]
fn inputs_of_an_fmu_without_interpolation_fall_back_to_zero_order_hold() {
    let osc = Oscillator::default();
    let f = fmus();
    let dir = tempfile::tempdir().unwrap();
    let held = without(&f.a, dir.path(), "a_held.fmu", &["canInterpolateInputs"]);
    let mut errors = Vec::new();
    for (k, h) in [0.005, 0.0025].into_iter().enumerate() {
        let run =
            run_text(&dir.path().join(k.to_string()), &osc.system(&fixed("jacobi", "linear", h), &held, &f.b, "", ""));
        assert!(run.complete, "{:?}", run.error);
        let c = run.coupling.as_ref().unwrap();
        assert_eq!(c.zero_order_hold_fallbacks.len(), 1, "{:?}", c.zero_order_hold_fallbacks);
        let why = &c.zero_order_hold_fallbacks[0];
        assert!(
            why.contains("component 'a'")
                && why.contains("canInterpolateInputs")
                && why.contains("a.f")
                && why.contains("zero-order hold"),
            "{why}"
        );
        errors.push(osc.error(&run));
    }
    let o = (errors[0] / errors[1]).log2();
    assert!((0.8..=1.3).contains(&o), "order {o} with a held force input");
    // With constant extrapolation nothing falls back.
    let run = run_text(&dir.path().join("c"), &osc.system(&fixed("jacobi", "constant", 0.005), &held, &f.b, "", ""));
    assert!(run.coupling.unwrap().zero_order_hold_fallbacks.is_empty());
}

/// An FMU failing mid-run with fmi2Error, fmi2Fatal or a panic (fmi2Fatal through fmu-core)
/// stops the run cleanly under every algorithm: what was computed is kept, marked incomplete,
/// and the failure names the component, the call and the time.
#[test]
fn a_failing_fmu_stops_the_run_cleanly_with_the_results_so_far() {
    let osc = Oscillator::default();
    let f = fmus();
    let dir = tempfile::tempdir().unwrap();
    let experiments = [
        ("jacobi", fixed("jacobi", "constant", 0.01)),
        ("iterative", iterative(0.01)),
        ("adaptive", adaptive(1e-3, 0.01, 1.0)),
    ];
    // (A panic is tried under one algorithm only: its backtrace, with RUST_BACKTRACE set, is slow.)
    for (mode, status, algorithms) in [(1, "fmi2Error", 3), (2, "fmi2Fatal", 3), (4, "fmi2Fatal", 1)] {
        for (name, experiment) in &experiments[..algorithms] {
            let case = format!("{name}-{mode}");
            let extra = format!("\"fault.mode\" = {mode}\n\"fault.time\" = 0.5");
            let run = run_text(&dir.path().join(&case), &osc.system(experiment, &f.a, &f.b, "", &extra));
            assert!(!run.complete, "{case}");
            let e = run.error.as_ref().unwrap();
            assert_eq!((e.component.as_deref(), e.call.as_deref()), (Some("b"), Some("fmi2DoStep")), "{case}: {e:?}");
            let t = e.time.unwrap();
            assert!(t <= 0.5 + 1e-12 && t > 0.45, "{case}: failed at {t}");
            assert!(e.message.contains(status) && e.message.contains("deliberate"), "{case}: {}", e.message);
            // The rows up to the failure are kept, and written as a partial CSV.
            let last = *run.times.last().unwrap();
            assert!((last - t).abs() < 1e-9, "{case}: last row at {last}, failure at {t}");
            assert!(run.rows.len() > 10);
            let out = dir.path().join(&case).join("out");
            let json = written(&run, &out);
            assert!(out.join("signals.partial.csv").is_file() && !out.join("signals.csv").exists());
            assert_eq!(json["complete"], false);
            assert_eq!(json["error"]["component"], "b");
            assert!(json["coupling"]["accepted_steps"].as_u64().unwrap() > 0);
        }
    }
}

/// fmi2Discard (the FMU cannot complete a step that long) is answered by rollback and a
/// shorter step under adaptive control; without it the run stops, naming the discard.
#[test]
fn a_discarded_step_is_retried_shorter() {
    let osc = Oscillator::default();
    let f = fmus();
    let dir = tempfile::tempdir().unwrap();
    let extra = "\"fault.mode\" = 5\n\"fault.time\" = 0.2\n\"fault.max_step\" = 0.002";
    let run = run_text(&dir.path().join("adaptive"), &osc.system(&adaptive(1e-2, 0.01, 1.0), &f.a, &f.b, "", extra));
    assert!(run.complete, "{:?}", run.error);
    let c = run.coupling.unwrap();
    assert!(c.rejected_steps > 0, "{c:?}");
    let times = &run.times;
    for w in times.windows(2).filter(|w| w[0] >= 0.2) {
        assert!(w[1] - w[0] <= 0.002 * (1.0 + 1e-9), "a step of {} s from {} s was not discarded", w[1] - w[0], w[0]);
    }
    let run = run_text(
        &dir.path().join("fixed"),
        &osc.system(&fixed("gauss-seidel", "constant", 0.01), &f.a, &f.b, "", extra),
    );
    let e = run.error.unwrap();
    assert!(!run.complete && e.component.as_deref() == Some("b") && e.message.contains("fmi2Discard"), "{e:?}");
}

#[test]
fn system_file_settings_are_checked() {
    let osc = Oscillator::default();
    let f = fmus();
    let dir = tempfile::tempdir().unwrap();
    let bad = |name: &str, text: &str| {
        let path = dir.path().join(format!("{name}.toml"));
        std::fs::write(&path, text).unwrap();
        host::system::System::load(&path).unwrap_err().to_string()
    };
    let good = osc.system(&adaptive(1e-3, 0.01, 1.0), &f.a, &f.b, "", "");
    let e = bad("min", &good.replace("min_step = 1e-5", "min_step = 0.02"));
    assert!(e.contains("[experiment.adaptive]") && e.contains("outside"), "{e}");
    let e = bad("tol", &good.replace("tolerance = 0.001", "tolerance = -1.0"));
    assert!(e.contains("[experiment.adaptive]") && e.contains("tolerance"), "{e}");
    let e = bad("key", &good.replace("min_step = 1e-5", "min_stp = 1e-5"));
    assert!(e.contains("min_stp"), "{e}");
    let e = bad("extrap", &good.replace("extrapolation = \"linear\"", "extrapolation = \"cubic\""));
    assert!(e.contains("cubic"), "{e}");
    let e = bad(
        "it",
        &osc.system(
            &(fixed("jacobi", "constant", 0.01) + "\n[experiment.iterative]\nmax_iterations = 3"),
            &f.a,
            &f.b,
            "",
            "",
        ),
    );
    assert!(e.contains("[experiment.iterative]") && e.contains("\"iterative\""), "{e}");
    let e = bad("bond", &good.replace("force = \"b.f_c\"", "force = \"b.x\""));
    assert!(e.contains("[[power_bond]] #1") && e.contains("no connection takes b.x"), "{e}");
    // The new keys survive a rewrite (seedsim pack writes OUT/system.toml this way).
    let it = iterative(0.01).replace("max_iterations = 30", "max_iterations = 30\nsweep = \"jacobi\"");
    for text in [good.clone(), osc.system(&it, &f.a, &f.b, "", "")] {
        let sys = load(&dir.path().join("rewrite"), &text);
        let again = host::system::System::from_toml(&sys.to_toml(), &sys.path).unwrap();
        assert_eq!(again, sys, "{}", sys.to_toml());
    }
    // Defaults: an old system file means what it meant.
    let sys = load(&dir.path().join("old"), &osc.system("stop = 1.0\nstep = 0.01", &f.a, &f.b, "", ""));
    assert_eq!(sys.experiment.algorithm, host::system::AlgorithmKind::GaussSeidel);
    assert_eq!(sys.experiment.extrapolation, host::master::Extrapolation::Constant);
    assert!(sys.experiment.adaptive.is_none() && sys.experiment.iterative.is_none());
    assert!(!sys.to_toml().contains("extrapolation"));
}

/// An FMU that crashes the process (abort) mid-run: `seedsim run --isolate` survives it in the
/// parent, and run.json names the component, the call and the time, with the rows so far in
/// signals.partial.csv.
#[test]
fn a_crashing_fmu_is_survived_with_run_isolate() {
    let osc = Oscillator::default();
    let f = fmus();
    let dir = tempfile::tempdir().unwrap();
    let extra = "\"fault.mode\" = 3\n\"fault.time\" = 0.305";
    let sys =
        load(&dir.path().join("sys"), &osc.system(&fixed("gauss-seidel", "constant", 0.01), &f.a, &f.b, "", extra));
    let out = dir.path().join("out");
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_seedsim"))
        .arg("run")
        .arg(&sys.path)
        .arg("--out")
        .arg(&out)
        .args(["--quiet", "--isolate"])
        .output()
        .unwrap();
    let (stdout, stderr) = (String::from_utf8_lossy(&o.stdout), String::from_utf8_lossy(&o.stderr));
    assert_eq!(o.status.code(), Some(1), "{stdout}\n{stderr}");
    assert!(stderr.contains("deliberate abort"), "{stderr}");
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("run.json")).unwrap()).unwrap();
    assert_eq!(json["complete"], false);
    let e = &json["error"];
    assert_eq!((e["component"].as_str(), e["call"].as_str()), (Some("b"), Some("fmi2DoStep")), "{e}");
    let t = e["time"].as_f64().unwrap();
    assert!((t - 0.3).abs() < 1e-9, "{e}");
    let message = e["message"].as_str().unwrap();
    assert!(
        message.contains("signal 6 (SIGABRT)")
            && message.contains("component 'b'")
            && message.contains("signals.partial.csv"),
        "{message}"
    );
    assert!(stdout.contains("FAILED"), "{stdout}");
    // The preliminary run.json's description survives, and the rows up to the crash.
    assert_eq!(json["system"], "two-mass");
    assert_eq!(json["components"][1]["name"], "b");
    let (header, rows) = host::results::read_csv(&out.join("signals.partial.csv")).unwrap();
    assert_eq!(header[0], "time");
    assert_eq!(rows.len(), 31, "rows at t = 0 … 0.3");
    assert!((rows.last().unwrap()[0] - 0.3).abs() < 1e-12);
    assert!(!out.join("signals.csv").exists());

    // The same run without a fault completes through the child, as a plain run does.
    let sys = load(&dir.path().join("ok"), &osc.system(&fixed("gauss-seidel", "constant", 0.01), &f.a, &f.b, "", ""));
    let out = dir.path().join("out-ok");
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_seedsim"))
        .arg("run")
        .arg(&sys.path)
        .arg("--out")
        .arg(&out)
        .args(["--quiet", "--isolate"])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("run.json")).unwrap()).unwrap();
    assert_eq!(json["complete"], true);
    assert!(json.get("error").is_none());
    assert!(
        out.join("signals.csv").is_file() && !out.join("signals.partial.csv").exists() && !out.join("journal").exists()
    );
}
