//! `seedsim sweep`, `seedsim plot` and the plots and report of `seedsim run`, over the test unit
//! `tests/fixtures/gain-unit` (y = k·u + p, x = ∫u dt; p = 0.25 from its resources) and the
//! pythonfmu `Counter` (whose `fail_at` parameter makes a run fail): results equal to the
//! analytic responses, the fitted surface recovering their coefficients, resumption re-running
//! only the runs without a completion marker (and refusing a changed design or system), failed
//! runs reported and left out of the fit, per-run seeds, errors naming the bad factor or
//! response, PNGs byte-identical for the same data, and the links of report.md.

mod common;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::SystemTime;

fn fixture() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/gain-unit")
}

/// `seedsim` with the test unit's workspace and its own target dir (shared with tests/cli.rs).
fn seedsim(args: &[&str], env: &[(&str, &Path)]) -> Output {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_seedsim"));
    cmd.args(args)
        .env("SEEDSIM_WORKSPACE", fixture())
        .env("CARGO_TARGET_DIR", PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("gain-unit-target"));
    for (k, v) in env {
        cmd.env(k, v);
    }
    cmd.output().unwrap()
}

fn text(o: &Output) -> (String, String) {
    (String::from_utf8_lossy(&o.stdout).into_owned(), String::from_utf8_lossy(&o.stderr).into_owned())
}

/// An example folder running the gain unit for 1 s in steps of 0.25 s, with u = 2 unless a
/// sweep sets it, and `extra` appended to the system file.
fn example(dir: &Path, extra: &str) -> PathBuf {
    let ex = dir.join("example");
    std::fs::create_dir_all(ex.join("g")).unwrap();
    std::fs::write(ex.join("g/offset.txt"), "0.25").unwrap();
    std::fs::write(
        ex.join("system.toml"),
        format!(
            r#"name = "gain-sweep"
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
{extra}
[output]
signals = ["g.y", "g.x"]
"#
        ),
    )
    .unwrap();
    ex
}

/// results.csv as column name → values.
fn results(out: &Path) -> BTreeMap<String, Vec<f64>> {
    let mut r = csv::Reader::from_path(out.join("results.csv")).unwrap();
    let header: Vec<String> = r.headers().unwrap().iter().map(str::to_owned).collect();
    let mut cols: BTreeMap<String, Vec<f64>> = header.iter().map(|h| (h.clone(), Vec::new())).collect();
    for rec in r.records() {
        for (h, v) in header.iter().zip(rec.unwrap().iter()) {
            cols.get_mut(h).unwrap().push(v.parse().unwrap());
        }
    }
    cols
}

fn json(path: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))).unwrap()
}

/// The natural-unit coefficients of a response in anova.json.
fn natural(anova: &serde_json::Value, response: &str) -> BTreeMap<String, f64> {
    let r = anova["responses"].as_array().unwrap().iter().find(|r| r["name"] == response).unwrap();
    r["report"]["natural_coefficients"]
        .as_array()
        .unwrap_or_else(|| panic!("no report for {response}: {r}"))
        .iter()
        .map(|c| (c["term"].as_str().unwrap().to_owned(), c["value"].as_f64().unwrap()))
        .collect()
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * (1.0 + b.abs())
}

#[test]
fn a_ccd_sweep_reproduces_the_analytic_responses_and_their_surface() {
    let dir = tempfile::tempdir().unwrap();
    let ex = example(dir.path(), "");
    let out = dir.path().join("sweep");
    let o = seedsim(
        &[
            "sweep",
            ex.to_str().unwrap(),
            "--design",
            "ccd",
            "--factor",
            "g.k=1:3",
            "--factor",
            "g.u=0.5:1.5",
            "--response",
            "y=last(g.y)",
            "--response",
            "x=last(g.x)",
            "--response",
            "m=mean(g.y, 0.25, 1)",
            "--out",
            out.to_str().unwrap(),
            "--jobs",
            "2",
        ],
        &[],
    );
    let (stdout, stderr) = text(&o);
    assert!(o.status.success(), "{stdout}\n{stderr}");
    assert!(stdout.contains("central composite design: 9 runs, 2 at a time"), "{stdout}");
    assert!(stdout.contains("sweep: 9 runs (9 run now), 9 complete, 0 left out"), "{stdout}");
    assert!(
        stdout.contains("=== Response y=last(g.y) ===") && stdout.contains("Equation in natural units"),
        "{stdout}"
    );

    // One self-contained spec per run, naming the packed system, the parameters, seed and folder.
    let spec = json(&out.join("runs/001/spec.json"));
    assert!(spec["system"].as_str().unwrap().ends_with("sweep/fmus/system.toml"), "{spec}");
    assert_eq!(spec["parameters"], serde_json::json!({"g.k": 1.0, "g.u": 0.5}));
    assert_eq!((spec["seed"].as_u64(), spec["run"].as_u64()), (Some(1), Some(1)));
    assert!(spec["out"].as_str().unwrap().ends_with("sweep/runs/001"));
    assert!(spec["inputs"].as_str().unwrap().starts_with("fnv1a64:"), "{spec}");
    let centre = json(&out.join("runs/009/spec.json"));
    assert_eq!(centre["parameters"], serde_json::json!({"g.k": 2.0, "g.u": 1.0}));
    for k in 1..=9 {
        assert!(out.join(format!("runs/{k:03}/complete.json")).is_file());
    }

    // results.csv: the analytic values y = k·u + p, x = u·T, m = y (after the first step).
    let r = results(&out);
    assert_eq!(r.keys().cloned().collect::<Vec<_>>(), ["g.k", "g.u", "m", "run", "x", "y"]);
    assert_eq!(r["run"], (1..=9).map(f64::from).collect::<Vec<_>>());
    let alpha = std::f64::consts::SQRT_2;
    assert!(close(r["g.k"][4], 2.0 - alpha, 1e-15) && close(r["g.u"][7], 1.0 + 0.5 * alpha, 1e-15));
    for (i, (&k, &u)) in r["g.k"].iter().zip(&r["g.u"]).enumerate() {
        let (y, x, m) = (r["y"][i], r["x"][i], r["m"][i]);
        assert!(close(y, k * u + 0.25, 1e-13), "run {}: y {y} for k {k}, u {u}", i + 1);
        assert!(close(x, u, 1e-13), "run {}: x {x} for u {u}", i + 1);
        assert!(close(m, k * u + 0.25, 1e-13), "run {}: m {m}", i + 1);
    }

    // The fitted quadratic recovers y = 0.25 + 1·k·u and x = u exactly.
    let anova = json(&out.join("anova.json"));
    assert_eq!((anova["runs"].as_u64(), anova["fitted_runs"].as_u64()), (Some(9), Some(9)));
    let y = natural(&anova, "y");
    let expect_y = [("Intercept", 0.25), ("g.k", 0.0), ("g.u", 0.0), ("g.k*g.u", 1.0), ("g.k^2", 0.0), ("g.u^2", 0.0)];
    assert_eq!(y.len(), expect_y.len(), "{y:?}");
    for (term, value) in expect_y {
        assert!((y[term] - value).abs() < 1e-9, "y: {term} = {} (expected {value})", y[term]);
    }
    let x = natural(&anova, "x");
    for (term, value) in
        [("Intercept", 0.0), ("g.k", 0.0), ("g.u", 1.0), ("g.k*g.u", 0.0), ("g.k^2", 0.0), ("g.u^2", 0.0)]
    {
        assert!((x[term] - value).abs() < 1e-9, "x: {term} = {} (expected {value})", x[term]);
    }
    let yr = &anova["responses"][0]["report"];
    assert_eq!(yr["model"], "quadratic");
    assert!((yr["statistics"]["r_squared"].as_f64().unwrap() - 1.0).abs() < 1e-12);
    let txt = std::fs::read_to_string(out.join("anova.txt")).unwrap();
    assert!(txt.contains("=== Response m=mean(g.y, 0.25, 1) ===") && txt.contains("ANOVA"), "{txt}");
    assert!(!out.join("failed.csv").exists());
    // The same surface from results.csv through `seedsim rsm`.
    let o = seedsim(
        &[
            "rsm",
            "--data",
            out.join("results.csv").to_str().unwrap(),
            "--factors",
            "k=g.k,u=g.u",
            "--response",
            "y",
            "--json",
        ],
        &[],
    );
    let (stdout, stderr) = text(&o);
    assert!(o.status.success(), "{stderr}");
    let rsm: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    let ku = rsm["natural_coefficients"].as_array().unwrap().iter().find(|c| c["term"] == "k*u").unwrap();
    assert!((ku["value"].as_f64().unwrap() - 1.0).abs() < 1e-9);
}

fn mtime(p: &Path) -> SystemTime {
    std::fs::metadata(p).unwrap_or_else(|e| panic!("{}: {e}", p.display())).modified().unwrap()
}

#[test]
fn a_resumed_sweep_runs_only_the_runs_without_a_completion_marker() {
    let dir = tempfile::tempdir().unwrap();
    let ex = example(dir.path(), "");
    let out = dir.path().join("sweep");
    let args = |range: &'static str| {
        vec![
            "sweep".to_owned(),
            ex.to_str().unwrap().to_owned(),
            "--design".into(),
            "full".into(),
            "--factor".into(),
            "g.k=1:3".into(),
            "--factor".into(),
            range.into(),
            "--response".into(),
            "y=last(g.y)".into(),
            "--out".into(),
            out.to_str().unwrap().to_owned(),
            "--quiet".into(),
        ]
    };
    let run = |a: Vec<String>| {
        let a: Vec<&str> = a.iter().map(String::as_str).collect();
        seedsim(&a, &[])
    };
    let o = run(args("g.u=1:2"));
    let (stdout, stderr) = text(&o);
    assert!(o.status.success(), "{stdout}\n{stderr}");
    assert_eq!(stdout.lines().count(), 2, "--quiet: the plan and the summary line only: {stdout}");
    assert!(stdout.contains("sweep: 4 runs (4 run now), 4 complete"), "{stdout}");
    let marker = |k: usize| out.join(format!("runs/{k:03}/complete.json"));
    let before: Vec<SystemTime> = (1..=4).map(|k| mtime(&marker(k))).collect();
    let first = std::fs::read(out.join("results.csv")).unwrap();

    // A sweep killed while run 3 was being written: no marker, partial outputs.
    std::thread::sleep(std::time::Duration::from_millis(20));
    std::fs::remove_file(marker(3)).unwrap();
    std::fs::remove_file(out.join("runs/003/run.json")).unwrap();
    std::fs::write(out.join("runs/003/signals.csv"), "time,g.y\n0,").unwrap();
    let o = run(args("g.u=1:2"));
    let (stdout, stderr) = text(&o);
    assert!(o.status.success(), "{stdout}\n{stderr}");
    assert!(stdout.contains("resuming: 3 of 4 runs already complete, 1 to run"), "{stdout}");
    assert!(stdout.contains("sweep: 4 runs (1 run now), 4 complete, 0 left out"), "{stdout}");
    for k in [1, 2, 4] {
        assert_eq!(mtime(&marker(k)), before[k - 1], "run {k} ran again");
    }
    assert!(mtime(&marker(3)) > before[2], "run 3 did not run again");
    assert!(out.join("runs/003/run.json").is_file());
    assert_eq!(std::fs::read(out.join("results.csv")).unwrap(), first, "the resumed sweep collects the same results");

    // Nothing left to run: nothing runs.
    let o = run(args("g.u=1:2"));
    let (stdout, _) = text(&o);
    assert!(
        stdout.contains("resuming: 4 of 4 runs already complete, 0 to run") && stdout.contains("(0 run now)"),
        "{stdout}"
    );

    // Another design into the same folder is refused, not mixed in.
    let o = run(args("g.u=1:5"));
    let (_, stderr) = text(&o);
    assert!(!o.status.success());
    assert!(stderr.contains("/spec.json was written by a different sweep (other parameter values)"), "{stderr}");

    // So is the same design over a changed system, and a spec run by hand refuses it too.
    let sys = std::fs::read_to_string(ex.join("system.toml")).unwrap();
    std::fs::write(ex.join("system.toml"), sys.replace("stop = 1.0", "stop = 0.5")).unwrap();
    let o = run(args("g.u=1:2"));
    let (_, stderr) = text(&o);
    assert!(!o.status.success());
    assert!(stderr.contains("(the system file or an FMU has changed since)"), "{stderr}");
    let o = seedsim(&["run-spec", out.join("runs/002/spec.json").to_str().unwrap()], &[]);
    let (_, stderr) = text(&o);
    assert!(
        !o.status.success() && stderr.contains("the system file or an FMU changed since this run was planned"),
        "{stderr}"
    );
    assert!(out.join("runs/002/complete.json").is_file(), "a refused run leaves the earlier results alone");
}

#[test]
fn a_failing_run_is_reported_and_left_out_of_the_fit() {
    let dir = tempfile::tempdir().unwrap();
    let env = common::pyenv();
    let ex = example(dir.path(), "");
    common::build_pythonfmu("Counter", &ex, &[]);
    let sys = std::fs::read_to_string(ex.join("system.toml")).unwrap();
    std::fs::write(
        ex.join("system.toml"),
        sys.replace("[output]", "[[component]]\nname = \"c\"\nfmu = \"Counter.fmu\"\n\n[output]"),
    )
    .unwrap();
    let out = dir.path().join("sweep");
    // c.fail_at = 0 (never), 4 (fails the 4th and last step), 8 (never reached): the 3 runs
    // with fail_at = 4 fail.
    let args = [
        "sweep",
        ex.to_str().unwrap(),
        "--design",
        "full",
        "--levels",
        "3",
        "--factor",
        "g.k=1:3",
        "--factor",
        "c.fail_at=0:8",
        "--response",
        "y=last(g.y)",
        "--response",
        "n=last(c.n)",
        "--out",
        out.to_str().unwrap(),
        "--jobs",
        "2",
        "--quiet",
    ];
    let preload: [(&str, &Path); 1] = [("LD_PRELOAD", env.libpython.as_path())];
    let o = seedsim(&args, &preload);
    let (stdout, stderr) = text(&o);
    assert_eq!(o.status.code(), Some(1), "a sweep with failed runs exits with 1:\n{stdout}\n{stderr}");
    assert!(stdout.contains("sweep: 9 runs (9 run now), 6 complete, 3 left out"), "{stdout}");
    for k in [4, 5, 6] {
        let w = format!("warning: run {k:03} left out of the results and the fit: ");
        let line =
            stderr.lines().find(|l| l.starts_with(&w)).unwrap_or_else(|| panic!("no warning for run {k}:\n{stderr}"));
        assert!(line.contains("fmi2DoStep") && line.contains("exit status 1"), "{line}");
        let d = out.join(format!("runs/{k:03}"));
        assert!(!d.join("complete.json").exists(), "a failed run is never marked complete");
        assert!(std::fs::read_to_string(d.join("failure.txt")).unwrap().contains("fmi2DoStep"));
        assert!(d.join("signals.partial.csv").is_file() && !d.join("signals.csv").exists());
    }
    let r = results(&out);
    assert_eq!(r["run"], [1.0, 2.0, 3.0, 7.0, 8.0, 9.0]);
    assert!(r["c.fail_at"].iter().all(|&f| f != 4.0));
    for ((&y, &k), &n) in r["y"].iter().zip(&r["g.k"]).zip(&r["n"]) {
        assert!(close(y, 2.0 * k + 0.25, 1e-13) && n == 4.0, "y {y} for k {k}, n {n}");
    }
    let failed = std::fs::read_to_string(out.join("failed.csv")).unwrap();
    assert_eq!(failed.lines().count(), 4, "{failed}");
    assert!(failed.starts_with("run,g.k,c.fail_at,reason\n4,1,4,"), "{failed}");

    // The fit uses the 6 complete runs (2 levels of fail_at left: the 2FI model), and says so.
    let anova = json(&out.join("anova.json"));
    assert_eq!(anova["fitted_runs"], 6);
    assert_eq!(anova["excluded"].as_array().unwrap().len(), 3);
    let y = &anova["responses"][0];
    assert_eq!(y["report"]["statistics"]["runs"], 6);
    assert_eq!(y["report"]["model"], "2FI");
    let notes = y["report"]["notes"].to_string();
    assert!(notes.contains("3 run(s) left out of the fit: 004, 005, 006"), "{notes}");
    let c = natural(&anova, "y");
    assert!(
        (c["g.k"] - 2.0).abs() < 1e-9 && (c["Intercept"] - 0.25).abs() < 1e-9 && c["c.fail_at"].abs() < 1e-9,
        "{c:?}"
    );
    assert!(anova["responses"][1]["error"].as_str().unwrap().contains("same value 4"), "n is 4 in every complete run");
    let txt = std::fs::read_to_string(out.join("anova.txt")).unwrap();
    assert!(txt.contains("Runs left out:\n  run 004 (g.k = 1, c.fail_at = 4): "), "{txt}");

    // Resuming re-runs the failed runs only (they fail again, deterministically).
    let o = seedsim(&args, &preload);
    let (stdout, _) = text(&o);
    assert!(
        stdout.contains("resuming: 6 of 9 runs already complete, 3 to run")
            && stdout.contains("(3 run now), 6 complete, 3 left out"),
        "{stdout}"
    );
}

#[test]
fn bad_factors_and_responses_are_refused_before_any_run() {
    let dir = tempfile::tempdir().unwrap();
    let ex = example(dir.path(), "");
    let out = dir.path().join("sweep");
    for (factor, response, expect) in [
        ("g.k=1:3", "B=avg(g.y)", "--response 'B=avg(g.y)': unknown function 'avg'"),
        ("g.k=1:3", "B=mean(g.y, 0.5)", "--response 'B=mean(g.y, 0.5)': mean takes a signal and optionally a window"),
        ("g.k=3:1", "B=last(g.y)", "--factor 'g.k=3:1': the low level 3 is not below the high level 1"),
        ("g.kk=1:3", "B=last(g.y)", "--factor 'g.kk=1:3': g has no variable 'kk'; close names: k"),
        ("g.y=1:3", "B=last(g.y)", "--factor 'g.y=1:3': g.y is not a parameter (its causality is output)"),
        ("h.k=1:3", "B=last(g.y)", "--factor 'h.k=1:3': no component named 'h' (components: g)"),
        ("g.k=1:3", "B=last(g.yy)", "--response 'B=last(g.yy)': g has no variable 'yy'; close names: y"),
        (
            "g.k=1:3",
            "B=mean(g.y, 0, 2)",
            "--response 'B=mean(g.y, 0, 2)': the window [0, 2] s is not inside the experiment's [0, 1] s",
        ),
        ("g.k=1:3", "g.k=last(g.y)", "letters, digits and '_'"),
    ] {
        let o = seedsim(
            &[
                "sweep",
                ex.to_str().unwrap(),
                "--design",
                "single",
                "--factor",
                factor,
                "--response",
                response,
                "--out",
                out.to_str().unwrap(),
                "--quiet",
            ],
            &[],
        );
        let (stdout, stderr) = text(&o);
        assert!(!o.status.success(), "{factor} {response} accepted: {stdout}");
        assert!(stderr.contains(expect), "{factor} {response}:\n{stderr}");
    }
    assert!(
        !out.join("runs").exists() || std::fs::read_dir(out.join("runs")).unwrap().next().is_none(),
        "no run was planned"
    );
    let o = seedsim(
        &[
            "sweep",
            ex.to_str().unwrap(),
            "--design",
            "ccd",
            "--factor",
            "g.k=1:3",
            "--levels",
            "3",
            "--out",
            out.to_str().unwrap(),
        ],
        &[],
    );
    assert!(text(&o).1.contains("--levels applies only to --design full or single"), "{}", text(&o).1);
}

#[test]
fn a_latin_hypercube_gives_each_run_its_seed() {
    let dir = tempfile::tempdir().unwrap();
    let ex = example(dir.path(), "");
    let out = dir.path().join("sweep");
    // p receives the seed S + n - 1 of run n, so y = 2k + S + n - 1.
    let o = seedsim(
        &[
            "sweep",
            ex.to_str().unwrap(),
            "--design",
            "lhs",
            "--runs",
            "4",
            "--seed",
            "5",
            "--seed-param",
            "g.p",
            "--factor",
            "g.k=1:3",
            "--response",
            "y=last(g.y)",
            "--out",
            out.to_str().unwrap(),
            "--quiet",
        ],
        &[],
    );
    let (stdout, stderr) = text(&o);
    assert!(o.status.success(), "{stdout}\n{stderr}");
    let r = results(&out);
    let mut strata = vec![false; 4];
    for ((&run, &k), &y) in r["run"].iter().zip(&r["g.k"]).zip(&r["y"]) {
        assert!(close(y, 2.0 * k + 5.0 + run - 1.0, 1e-13), "run {run}: y {y} for k {k}");
        strata[((k - 1.0) / 0.5) as usize] = true;
    }
    assert_eq!(strata, [true; 4], "one run in each quarter of [1, 3]: {:?}", r["g.k"]);
    assert_eq!(json(&out.join("runs/004/spec.json"))["seed"], 8);
    let o = seedsim(
        &[
            "sweep",
            ex.to_str().unwrap(),
            "--design",
            "lhs",
            "--seed-param",
            "g.q",
            "--factor",
            "g.k=1:3",
            "--out",
            dir.path().join("o2").to_str().unwrap(),
        ],
        &[],
    );
    assert!(text(&o).1.contains("--seed-param 'g.q': g has no variable 'q'"), "{}", text(&o).1);
}

#[test]
fn a_planned_sweep_runs_spec_by_spec_as_a_scheduler_would() {
    let dir = tempfile::tempdir().unwrap();
    let ex = example(dir.path(), "");
    let out = dir.path().join("sweep");
    let sweep = |extra: &[&str]| {
        let mut a = vec![
            "sweep",
            ex.to_str().unwrap(),
            "--design",
            "full",
            "--factor",
            "g.k=1:3",
            "--factor",
            "g.u=1:2",
            "--response",
            "y=last(g.y)",
        ];
        a.extend_from_slice(&["--out", out.to_str().unwrap(), "--quiet"]);
        a.extend_from_slice(extra);
        seedsim(&a, &[])
    };
    let o = sweep(&["--plan-only"]);
    let (stdout, stderr) = text(&o);
    assert!(o.status.success(), "{stdout}\n{stderr}");
    assert!(
        stdout.contains(
            "full factorial design: 4 runs planned, 4 without a completion marker; run each with: seedsim run-spec"
        ),
        "{stdout}"
    );
    assert!(stdout.trim_end().ends_with("sweep/runs/NNN/spec.json"), "{stdout}");
    assert!(!out.join("runs/001/complete.json").exists() && !out.join("results.csv").exists());
    // One array task: run 2 alone, from its spec.
    let o = seedsim(&["run-spec", out.join("runs/002/spec.json").to_str().unwrap(), "--quiet"], &[]);
    let (stdout, stderr) = text(&o);
    assert!(o.status.success() && stdout.contains("gain-sweep: complete, 4 steps"), "{stdout}\n{stderr}");
    assert!(out.join("runs/002/complete.json").is_file() && out.join("runs/002/signals.csv").is_file());
    let o = sweep(&[]);
    let (stdout, stderr) = text(&o);
    assert!(o.status.success(), "{stdout}\n{stderr}");
    assert!(
        stdout.contains("resuming: 1 of 4 runs already complete, 3 to run")
            && stdout.contains("4 complete, 0 left out"),
        "{stdout}"
    );
    assert_eq!(results(&out)["y"], [1.25, 3.25, 2.25, 6.25]);
}

#[test]
fn stop_travel_gives_each_run_its_own_stop() {
    let dir = tempfile::tempdir().unwrap();
    let ex = example(dir.path(), "");
    let out = dir.path().join("sweep");
    let sweep = |out: &Path, extra: &[&str]| {
        let mut a = vec!["sweep", ex.to_str().unwrap(), "--design", "full", "--factor", "g.u=1:2", "--set", "g.k=2"];
        a.extend_from_slice(extra);
        a.extend_from_slice(&["--out", out.to_str().unwrap(), "--quiet"]);
        seedsim(&a, &[])
    };
    // Stop = 0.5 s + 1 m / u: 1.5 s at u = 1, 1 s at u = 2 (the system file's is 1 s).
    let o = sweep(&out, &["--stop-travel", "g.u:1:0.5", "--response", "y=last(g.y)"]);
    let (stdout, stderr) = text(&o);
    assert!(o.status.success() && stdout.contains("2 complete, 0 left out"), "{stdout}\n{stderr}");
    for (run, stop) in [("001", 1.5), ("002", 1.0)] {
        assert_eq!(json(&out.join(format!("runs/{run}/spec.json")))["stop"], stop, "run {run}");
        assert_eq!(json(&out.join(format!("runs/{run}/complete.json")))["end_time"], stop, "run {run}");
    }
    assert_eq!(json(&out.join("sweep.json"))["stop_travel"], "g.u:1:0.5");
    let refused = |out: &Path, extra: &[&str], expect: &str| {
        let o = sweep(out, extra);
        let (stdout, stderr) = text(&o);
        assert!(!o.status.success() && stderr.contains(expect), "{extra:?}:\n{stdout}\n{stderr}");
    };
    refused(
        &out,
        &["--stop-travel", "g.u:1:0.25", "--response", "y=last(g.y)"],
        "written by a different sweep (other stop (1.5 s by --stop-travel then, 1.25 s by --stop-travel now))",
    );
    refused(&out, &["--response", "y=last(g.y)"], "other stop (1.5 s by --stop-travel then, the system file's now)");
    let other = dir.path().join("other");
    refused(
        &other,
        &["--stop-travel", "g.p:1:0.5"],
        "--stop-travel g.p:1:0.5: g.p is neither a --factor nor a --set of this sweep (factors: g.u)",
    );
    refused(&other, &["--stop-travel", "g.u:1"], "--stop-travel 'g.u:1': not three ':'-separated parts");
    // The window fits run 1's stop (1.5 s) but not run 2's (1 s).
    refused(
        &other,
        &["--stop-travel", "g.u:1:0.5", "--response", "m=mean(g.y, 0, 1.2)"],
        "run 2 (its stop 1 s by --stop-travel): the window [0, 1.2] s is not inside the experiment's [0, 1] s",
    );
    // A --set speed counts too; one that makes no sense names the run and the number.
    refused(&other, &["--set", "g.p=-1", "--stop-travel", "g.p:1:0.5"], "run 1 has g.p = -1, not a finite speed > 0");
}

/// The targets of the Markdown links `](target)` in a text.
fn links(md: &str) -> Vec<String> {
    md.split("](").skip(1).map(|rest| rest.split(')').next().unwrap().to_owned()).collect()
}

#[test]
fn run_writes_plots_and_a_report_and_plot_redraws_them_identically() {
    let dir = tempfile::tempdir().unwrap();
    let ex = example(dir.path(), "");
    let (a, b) = (dir.path().join("a"), dir.path().join("b"));
    for out in [&a, &b] {
        let o =
            seedsim(&["run", ex.to_str().unwrap(), "--out", out.to_str().unwrap(), "--set", "g.k=3", "--quiet"], &[]);
        let (stdout, stderr) = text(&o);
        assert!(o.status.success(), "{stdout}\n{stderr}");
        assert_eq!(stdout.lines().count(), 1, "{stdout}");
    }
    let report = std::fs::read_to_string(a.join("report.md")).unwrap();
    assert!(report.starts_with("# Run of gain-sweep\n\n**Complete**: 4 steps of 0.25 s with jacobi"), "{report}");
    assert!(report.contains("| g | gain | g.fmu | k = 3, u = 2 |"), "{report}");
    let targets = links(&report);
    for t in ["signals.csv", "run.json", "plots/", "plots/g.y.png", "plots/g.x.png"] {
        assert!(targets.iter().any(|l| l == t), "report.md does not link {t}: {targets:?}");
    }
    for t in &targets {
        assert!(a.join(t).exists(), "report.md links {t}, which does not exist");
    }
    let png = |d: &Path, s: &str| std::fs::read(d.join("plots").join(format!("{s}.png"))).unwrap();
    assert_eq!(&png(&a, "g.y")[..8], b"\x89PNG\r\n\x1a\n");
    assert_eq!(png(&a, "g.y"), png(&b, "g.y"), "the same run gives byte-identical plots");
    assert_ne!(png(&a, "g.y"), png(&a, "g.x"));
    assert_eq!(report, std::fs::read_to_string(b.join("report.md")).unwrap(), "the same run gives the same report");

    // `seedsim plot` redraws the same bytes, one signal or the default ones.
    let before = png(&a, "g.x");
    std::fs::remove_dir_all(a.join("plots")).unwrap();
    let o = seedsim(&["plot", a.to_str().unwrap(), "--signals", "g.x"], &[]);
    let (stdout, stderr) = text(&o);
    assert!(o.status.success(), "{stderr}");
    assert_eq!(stdout.lines().collect::<Vec<_>>(), [a.join("plots/g.x.png").to_str().unwrap()]);
    assert_eq!(png(&a, "g.x"), before);
    let o = seedsim(&["plot", a.to_str().unwrap()], &[]);
    assert!(o.status.success() && a.join("plots/g.y.png").is_file(), "{}", text(&o).1);
    let o = seedsim(&["plot", a.to_str().unwrap(), "--signals", "g.z"], &[]);
    let (_, stderr) = text(&o);
    assert!(!o.status.success() && stderr.contains("'g.z' was not recorded; close names: g.x, g.y"), "{stderr}");
    let o = seedsim(&["plot", dir.path().to_str().unwrap()], &[]);
    assert!(!o.status.success() && text(&o).1.contains("no signals.csv"), "{}", text(&o).1);
}
