//! Coupling schemes on the DEM–MBD press roller (examples/press-roller): the error of the
//! roller's sinkage and of the soil force against a reference run, against the DEM work each
//! scheme spent (DEM sub-steps, rejected and repeated steps included).
//!
//! ```sh
//! cargo run --release -p host --example press_roller_schemes -- [--stop 0.2] [--out target/press-roller-schemes] [--only NAME,...]
//! ```
//!
//! Not a timed test: it runs about a dozen coupled runs of `stop` seconds each (the bed settles
//! for about 14 s of wall time in each). Every run's results are kept in `OUT/NAME/` and a run
//! whose `run.json` is there and complete is read back instead of run again, so the command can
//! be interrupted and resumed. Set `RAYON_NUM_THREADS=1` to leave the other core free.
//!
//! Figures: z_end, the roller's height at the stop time; F_mean, the mean vertical soil force
//! on the roller over the second half; J, the soil impulse on the roller over the whole run
//! (each recorded force is the DEM's average over the step that ends there, so Σ F_k·h_k is
//! the exact impulse the MBD received). Errors are against the reference, Gauss–Seidel at a
//! communication step of one DEM time step (2.5e-5 s), the tightest explicit coupling there is.

use std::path::{Path, PathBuf};

use host::master::{run_system, RunOptions};
use host::pack::PackOptions;
use host::results::Run;
use host::system::{AdaptiveConfig, AlgorithmKind, IterativeConfig, System};

/// The DEM's time step in examples/press-roller/dem/scenario.toml \[s\].
const DEM_DT: f64 = 2.5e-5;
const Z: &str = "mbd.roller.pos.z";
const FZ: &str = "dem.roller.force.z";

struct Variant {
    name: &'static str,
    apply: fn(&mut System),
}

fn gs(h: f64) -> impl Fn(&mut System) {
    move |s: &mut System| {
        s.experiment.algorithm = AlgorithmKind::GaussSeidel;
        s.experiment.step = h;
    }
}

fn adaptive(s: &mut System, tolerance: f64, absolute_tolerance: f64, estimate_from: &[&str]) {
    s.experiment.algorithm = AlgorithmKind::GaussSeidel;
    s.experiment.step = 1e-3;
    s.experiment.adaptive = Some(AdaptiveConfig {
        tolerance,
        absolute_tolerance: Some(absolute_tolerance),
        min_step: Some(DEM_DT),
        max_step: Some(4e-3),
        safety: 0.9,
        rollback: true,
        estimate_from: estimate_from.iter().map(|x| (*x).to_owned()).collect(),
    });
}

fn iterative(s: &mut System, h: f64, tolerance: f64, max_iterations: usize, averaged: &[&str]) {
    s.experiment.algorithm = AlgorithmKind::Iterative;
    s.experiment.step = h;
    s.experiment.iterative = Some(IterativeConfig {
        tolerance,
        absolute_tolerance: Some(1e-5),
        max_iterations,
        averaged: averaged.iter().map(|x| (*x).to_owned()).collect(),
        ..IterativeConfig::default()
    });
}

fn variants() -> Vec<Variant> {
    vec![
        Variant { name: "reference-gs-2.5e-5", apply: |s| gs(2.5e-5)(s) },
        Variant { name: "gs-4e-3", apply: |s| gs(4e-3)(s) },
        Variant { name: "gs-2e-3", apply: |s| gs(2e-3)(s) },
        Variant { name: "gs-1e-3", apply: |s| gs(1e-3)(s) },
        Variant { name: "gs-5e-4", apply: |s| gs(5e-4)(s) },
        Variant { name: "gs-2.5e-4", apply: |s| gs(2.5e-4)(s) },
        Variant { name: "gs-5e-5", apply: |s| gs(5e-5)(s) },
        Variant { name: "adaptive-all-1e-2", apply: |s| adaptive(s, 1e-2, 1e-2, &[]) },
        Variant { name: "adaptive-motion-1e-3", apply: |s| adaptive(s, 1e-3, 1e-5, &["mbd"]) },
        Variant { name: "adaptive-motion-1e-2", apply: |s| adaptive(s, 1e-2, 1e-4, &["mbd"]) },
        Variant { name: "iterative-2e-3", apply: |s| iterative(s, 2e-3, 1e-3, 4, &[]) },
        Variant { name: "iterative-averaged-4e-3", apply: |s| iterative(s, 4e-3, 1e-3, 4, &["dem"]) },
        Variant { name: "iterative-averaged-2e-3", apply: |s| iterative(s, 2e-3, 1e-3, 4, &["dem"]) },
    ]
}

struct Figures {
    z_end: f64,
    f_mean: f64,
    impulse: f64,
    dem_substeps: f64,
    do_steps: usize,
    rejected: usize,
    wall_s: f64,
    energy_residual: f64,
}

fn figures(run: &Run) -> Figures {
    let z = run.signal(Z).expect("roller height recorded");
    let f = run.signal(FZ).expect("soil force recorded");
    let t = &run.times;
    let half = 0.5 * (run.start + run.stop);
    let (mut impulse, mut late, mut late_t) = (0.0, 0.0, 0.0);
    for k in 1..t.len() {
        let h = t[k] - t[k - 1];
        impulse += f[k] * h;
        if t[k - 1] >= half - 1e-12 {
            late += f[k] * h;
            late_t += h;
        }
    }
    let dem = run.components.iter().find(|c| c.name == "dem").expect("a dem component");
    let c = run.coupling.as_ref();
    Figures {
        z_end: *z.last().expect("rows"),
        f_mean: late / late_t,
        impulse,
        dem_substeps: dem.do_step_time_s / DEM_DT,
        do_steps: dem.do_steps,
        rejected: c.map_or(0, |c| c.rejected_steps),
        wall_s: dem.do_step_wall_s,
        energy_residual: c.and_then(|c| c.energy_residual_relative).unwrap_or(f64::NAN),
    }
}

fn load_or_run(system: &System, dir: &Path) -> anyhow::Result<Run> {
    let json = dir.join("run.json");
    if let Ok(text) = std::fs::read_to_string(&json) {
        let mut run: Run = serde_json::from_str(&text)?;
        if run.complete {
            let (names, rows) = host::results::read_csv(&dir.join("signals.csv"))?;
            run.signals = names.into_iter().skip(1).collect();
            run.times = rows.iter().map(|r| r[0]).collect();
            run.rows = rows.into_iter().map(|r| r[1..].to_vec()).collect();
            return Ok(run);
        }
    }
    let run = run_system(system, &RunOptions::default())?;
    run.write(dir)?;
    anyhow::ensure!(run.complete, "{}: the run failed: {:?}", dir.display(), run.error);
    Ok(run)
}

fn main() -> anyhow::Result<()> {
    let mut stop = 0.2;
    let mut out = PathBuf::from("target/press-roller-schemes");
    let mut only: Option<Vec<String>> = None;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--stop" => stop = args.next().ok_or_else(|| anyhow::anyhow!("--stop needs a value"))?.parse()?,
            "--out" => out = args.next().ok_or_else(|| anyhow::anyhow!("--out needs a value"))?.into(),
            "--only" => {
                only = Some(
                    args.next()
                        .ok_or_else(|| anyhow::anyhow!("--only needs names"))?
                        .split(',')
                        .map(str::to_owned)
                        .collect(),
                )
            }
            _ => anyhow::bail!("unknown argument {a} (expected --stop T, --out DIR, --only NAME,...)"),
        }
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/press-roller");
    let system = System::load(&root)?;
    let packed = host::pack::pack(&system, &out.join("fmus"), &PackOptions { quiet: true, ..PackOptions::default() })?;
    let mut base = packed.system;
    base.experiment.stop = stop;
    let mut reference: Option<Figures> = None;
    println!("press roller, {stop} s; errors against Gauss–Seidel at h = 2.5e-5 s (one DEM step)");
    println!(
        "| scheme | DEM sub-steps | DoSteps | rejected | z_end [m] | err z [m] | F_mean [N] | err F [N] | J [N s] | err J [N s] | energy residual | DEM wall [s] |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|");
    for v in variants() {
        let wanted = only.as_ref().is_none_or(|o| o.iter().any(|n| n == v.name)) || reference.is_none();
        if !wanted {
            continue;
        }
        let mut s = base.clone();
        (v.apply)(&mut s);
        s.validate()?;
        let run = load_or_run(&s, &out.join(v.name))?;
        let f = figures(&run);
        let r = reference.as_ref().unwrap_or(&f);
        println!(
            "| {} | {:.0} | {} | {} | {:.7} | {:.2e} | {:.3} | {:.2e} | {:.5} | {:.2e} | {:.1e} | {:.1} |",
            v.name,
            f.dem_substeps,
            f.do_steps,
            f.rejected,
            f.z_end,
            (f.z_end - r.z_end).abs(),
            f.f_mean,
            (f.f_mean - r.f_mean).abs(),
            f.impulse,
            (f.impulse - r.impulse).abs(),
            f.energy_residual,
            f.wall_s
        );
        if reference.is_none() {
            reference = Some(f);
        }
    }
    Ok(())
}
