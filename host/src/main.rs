//! `seedsim`, the command line of the co-simulation host:
//!
//! ```text
//! seedsim pack <EXAMPLE_DIR | system.toml | .ssd | .ssp> --out DIR [--ssp]
//! seedsim run <EXAMPLE_DIR | system.toml | .ssd | .ssp> --out DIR [--set comp.param=value]... [--algorithm jacobi|gauss-seidel|iterative] [--extrapolation constant|linear] [--step H] [--stop T] [--isolate] [--quiet]
//! seedsim info <FMU>
//! seedsim validate <FMU | EXAMPLE_DIR | system.toml>
//! seedsim sweep <EXAMPLE_DIR | system.toml> --design ccd|bbd|full|single|lhs --factor comp.param=low:high... [--response NAME=FUNC(SIGNAL[, T0, T1])]... [--stop-travel COMP.PARAM:DISTANCE:TIME] --out DIR [--jobs J] [--quiet] [--plan-only]
//! seedsim plot <RUN_DIR> [--signals a,b,...]
//! seedsim plot --csv FILE --x COL --y COL[,COL...] [--group COL[,COL...]] [--kind line|points] --out FILE.png
//! seedsim diagnose <MACHINE> --measured F.csv [--holdout EXPR] --out DIR | diagnose [MACHINE] --benchmark --campaigns K --out DIR
//! seedsim run-spec <SPEC.json> [--quiet]      (hidden: one run of a sweep, as a scheduler runs it)
//! ```
//!
//! An EXAMPLE_DIR argument means `<dir>/system.toml` (or `<dir>/SystemStructure.ssd`). A system
//! can be given as an SSP System Structure Description (`.ssd`) or archive (`.ssp`) wherever a
//! system file is asked for. Other tools depend on these forms.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{Context, Result};
use clap::{Parser, Subcommand};

use host::master::RunOptions;
use host::pack::PackOptions;
use host::system::{AlgorithmKind, Override, System};

#[derive(Parser)]
#[command(
    name = "seedsim",
    version,
    about = "Co-simulation host for soil-engaging seeding machinery (FMI 2.0 co-simulation master)"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Build the units a system names and pack them into FMUs, with DIR/system.toml using them.
    Pack {
        /// An example folder (its system.toml) or a system file.
        system: PathBuf,
        /// Output folder.
        #[arg(long)]
        out: PathBuf,
        /// Do not show cargo's progress.
        #[arg(long)]
        quiet: bool,
        /// Also write the SSP form: DIR/system.ssp (SystemStructure.ssd + resources/*.fmu) and DIR/SystemStructure.ssd beside the FMUs.
        #[arg(long)]
        ssp: bool,
    },
    /// Run a system (packing its units into DIR/fmus first); writes DIR/signals.csv and DIR/run.json.
    Run {
        /// An example folder (its system.toml) or a system file.
        system: PathBuf,
        /// Output folder.
        #[arg(long)]
        out: PathBuf,
        /// Parameter override component.parameter=value (repeatable).
        #[arg(long = "set", value_name = "COMP.PARAM=VALUE")]
        set: Vec<Override>,
        /// Master algorithm (overrides the system file).
        #[arg(long, value_name = "jacobi|gauss-seidel|iterative")]
        algorithm: Option<AlgorithmKind>,
        /// Input extrapolation (overrides the system file).
        #[arg(long, value_name = "constant|linear")]
        extrapolation: Option<host::master::Extrapolation>,
        /// Communication step \[s\] (overrides the system file).
        #[arg(long, value_name = "H")]
        step: Option<f64>,
        /// Stop time \[s\] (overrides the system file).
        #[arg(long, value_name = "T")]
        stop: Option<f64>,
        /// Only the summary line: no build progress, no progress bar (the bar is also hidden when stderr is not a terminal).
        #[arg(long)]
        quiet: bool,
        /// Print every message the FMUs log (asks them for debug messages too).
        #[arg(long, short)]
        verbose: bool,
        /// Run in a child process: if it crashes, run.json still records the component, call and time.
        #[arg(long)]
        isolate: bool,
    },
    /// Show an FMU's identity, capabilities and variables.
    Info {
        /// The FMU file.
        fmu: PathBuf,
    },
    /// Check an FMU's structure, or a system file (against its FMUs and units).
    Validate {
        /// An FMU file, an example folder or a system file.
        path: PathBuf,
    },
    /// Run a design of experiments over parameters: one child process per run (resumable), DIR/results.csv and the response-surface ANOVA of each response.
    Sweep(Box<SweepArgs>),
    /// Write PNG plots of a run's signals into RUN_DIR/plots/, or (--csv) one chart of a CSV's columns.
    Plot(Box<PlotArgs>),
    /// Run one run spec of a sweep (DIR/runs/NNN/spec.json) and mark it complete.
    #[command(name = "run-spec", hide = true)]
    RunSpec {
        /// The run spec.
        spec: PathBuf,
        /// Only the summary line.
        #[arg(long)]
        quiet: bool,
        /// Print every message the FMUs log.
        #[arg(long, short)]
        verbose: bool,
    },
    /// Benchmarks: `bench dem` runs the standard packed-bed DEM case and prints one JSON line.
    #[command(subcommand)]
    Bench(BenchCommand),
    /// Diagnose the sim-to-real gap (where, which unmodelled effect, how far), or run its blind benchmark.
    Diagnose(Box<host::diagnose::cli::DiagnoseArgs>),
    /// Fit a quadratic response surface to any CSV and print its ANOVA (Design-Expert form).
    Rsm {
        /// The CSV file (header row).
        #[arg(long)]
        data: PathBuf,
        /// Factor columns, comma-separated (a header, a unique `_`-separated piece of one, or NAME=COLUMN).
        #[arg(long, value_delimiter = ',', required = true)]
        factors: Vec<String>,
        /// Response column.
        #[arg(long)]
        response: String,
        /// Print JSON instead of the text report.
        #[arg(long)]
        json: bool,
    },
}

/// The benchmarks of `seedsim bench`.
#[derive(Subcommand)]
enum BenchCommand {
    /// The standard packed-bed DEM case (r = 5 mm spheres, Hertz–Mindlin, dt = 1e-5 s); last line: one JSON object.
    Dem {
        /// Particles in the bed.
        #[arg(long, default_value_t = 20_000)]
        particles: usize,
        /// Timed steps (after a warm-up of max(100, S/10)).
        #[arg(long, default_value_t = 1000)]
        steps: usize,
        /// Add a disc tool moved through the bed at 1 m/s.
        #[arg(long)]
        mesh: bool,
        /// Run a peer code on the same case and bed right after, and give the ratio (liggghts: 2 MPI ranks).
        #[arg(long, value_name = "liggghts")]
        peer: Option<String>,
        /// Folder for the cached settled beds and the peer's files.
        #[arg(long, default_value = "target/bench-dem")]
        cache: PathBuf,
        /// Do not show cargo's progress.
        #[arg(long)]
        quiet: bool,
    },
}

/// The arguments of `seedsim sweep`.
#[derive(clap::Args)]
struct SweepArgs {
    /// An example folder (its system.toml) or a system file.
    system: PathBuf,
    /// The design.
    #[arg(long, value_name = "ccd|bbd|full|single|lhs")]
    design: host::sweep::DesignChoice,
    /// A factor: a parameter and its values at coded -1 and +1 (repeatable).
    #[arg(long = "factor", value_name = "COMP.PARAM=LOW:HIGH", required = true)]
    factors: Vec<host::sweep::FactorSpec>,
    /// Levels per factor (full, default 2) or of each varied factor (single, default 5).
    #[arg(long)]
    levels: Option<usize>,
    /// Centre points (ccd, bbd: default 1; full: default 0).
    #[arg(long = "centre-points", visible_alias = "center-points", value_name = "N")]
    centre_points: Option<usize>,
    /// Runs of a Latin hypercube (default 10 per factor).
    #[arg(long)]
    runs: Option<usize>,
    /// Axial distance of a central composite design.
    #[arg(long, value_name = "rotatable|face|VALUE", value_parser = host::sweep::parse_alpha)]
    alpha: Option<host::doe::Alpha>,
    /// Seed S: of the Latin hypercube; run n gets seed S + n - 1.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// A parameter that receives each run's seed.
    #[arg(long = "seed-param", value_name = "COMP.PARAM")]
    seed_param: Option<String>,
    /// Parameter override for every run, component.parameter=value (repeatable).
    #[arg(long = "set", value_name = "COMP.PARAM=VALUE")]
    set: Vec<Override>,
    /// A response: NAME=FUNC(SIGNAL[, T0, T1]) with FUNC mean, min, max, absmax, first, last, rms, std, range or integral (repeatable).
    #[arg(long = "response", value_name = "NAME=EXPR")]
    responses: Vec<host::sweep::Response>,
    /// Each run's stop by travel instead of the system file's: TIME [s] + DISTANCE [m] / the run's value of COMP.PARAM [m/s] (a --factor or a --set), e.g. mbd.travel.speed:1.35:0.27; response windows must lie inside each run's stop.
    #[arg(long = "stop-travel", value_name = "COMP.PARAM:DISTANCE:TIME")]
    stop_travel: Option<host::sweep::StopTravel>,
    /// Output folder.
    #[arg(long)]
    out: PathBuf,
    /// Runs at once (default: the number of cores).
    #[arg(long, short)]
    jobs: Option<usize>,
    /// No progress bar, no build progress, no printed analysis: the summary line only.
    #[arg(long)]
    quiet: bool,
    /// Only plan: pack, check and write DIR/runs/NNN/spec.json, run nothing (for a scheduler to run each spec with `seedsim run-spec`; the same sweep command afterwards collects and analyses).
    #[arg(long = "plan-only")]
    plan_only: bool,
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match dispatch(cli.command) {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {}", message(&e));
            ExitCode::FAILURE
        }
    }
}

/// The error and its causes, leaving out a cause whose text the message before it already
/// contains (the library's errors include their sources in their own text).
fn message(e: &anyhow::Error) -> String {
    let mut out = e.to_string();
    let mut last = out.clone();
    for cause in e.chain().skip(1) {
        let s = cause.to_string();
        if !last.contains(&s) {
            out.push_str(": ");
            out.push_str(&s);
        }
        last = s;
    }
    out
}

/// `seedsim plot`: a run's signals (RUN_DIR), or a chart of a CSV's columns (--csv).
#[derive(clap::Args)]
struct PlotArgs {
    /// The run's output folder (holding signals.csv).
    #[arg(required_unless_present = "csv", conflicts_with = "csv")]
    run_dir: Option<PathBuf>,
    /// Signals to plot, comma-separated (default: the system's [output] signals).
    #[arg(long, value_delimiter = ',', conflicts_with = "csv")]
    signals: Vec<String>,
    /// A CSV file (header row) to chart instead of a run: needs --x, --y and --out.
    #[arg(long, value_name = "FILE", requires_all = ["x", "y", "out"])]
    csv: Option<PathBuf>,
    /// The x column (its header, e.g. "speed [m/s]"; the unit in brackets labels the axis).
    #[arg(long, value_name = "COL", requires = "csv")]
    x: Option<String>,
    /// The y columns, comma-separated: one series each (a colour each, or with --group one line style each).
    #[arg(long, value_name = "COL,...", value_delimiter = ',', requires = "csv")]
    y: Vec<String>,
    /// Columns whose values split the rows into series (a colour per group).
    #[arg(long, value_name = "COL,...", value_delimiter = ',', requires = "csv")]
    group: Vec<String>,
    /// Lines through the points in the order of x (with markers), or markers only.
    #[arg(long, value_enum, default_value = "line", requires = "csv")]
    kind: host::plot::chart::ChartKind,
    /// The PNG to write.
    #[arg(long, value_name = "FILE.png", requires = "csv")]
    out: Option<PathBuf>,
    /// Title (default: the CSV's file name without extension).
    #[arg(long, requires = "csv")]
    title: Option<String>,
    /// x-axis label (default: the x column's header).
    #[arg(long, requires = "csv")]
    xlabel: Option<String>,
    /// y-axis label (default: the y columns' names and units).
    #[arg(long, requires = "csv")]
    ylabel: Option<String>,
}

fn dispatch(command: Command) -> Result<ExitCode> {
    match command {
        Command::Pack { system, out, quiet, ssp } => pack(&system, &out, quiet, ssp),
        Command::Run { system, out, set, algorithm, extrapolation, step, stop, quiet, verbose, isolate } => {
            if isolate {
                return isolated(&out);
            }
            run(&system, &out, &set, algorithm, extrapolation, step, stop, quiet, verbose)
        }
        Command::Info { fmu } => info(&fmu),
        Command::Sweep(args) => sweep(*args),
        Command::Plot(args) => plot(*args),
        Command::RunSpec { spec, quiet: _, verbose } => run_spec(&spec, verbose),
        Command::Validate { path } => validate(&path),
        Command::Bench(BenchCommand::Dem { particles, steps, mesh, peer, cache, quiet }) => {
            let b = host::bench::DemBench { particles, steps, mesh, peer, cache };
            host::bench::run_dem(&b, &PackOptions { quiet, ..PackOptions::default() })?;
            Ok(ExitCode::SUCCESS)
        }
        Command::Diagnose(args) => Ok(host::diagnose::cli::run(*args)?),
        Command::Rsm { data, factors, response, json } => {
            print!("{}", host::doe::rsm_cli(&data, &factors, &response, json)?);
            Ok(ExitCode::SUCCESS)
        }
    }
}

fn pack(system: &Path, out: &Path, quiet: bool, ssp: bool) -> Result<ExitCode> {
    let sys = System::load(system)?;
    let packed = host::pack::pack(&sys, out, &PackOptions { quiet, ..PackOptions::default() })?;
    for f in &packed.fmus {
        println!("{}", f.display());
    }
    println!("{}", packed.system.path.display());
    if ssp {
        let ssd = out.join(host::ssp::SSD_FILE);
        std::fs::write(&ssd, host::ssp::to_ssd(&packed.system)).with_context(|| ssd.display().to_string())?;
        println!("{}", ssd.display());
        let archive = out.join(host::ssp::SSP_FILE);
        host::ssp::write_ssp(&packed.system, &archive)?;
        println!("{}", archive.display());
    }
    Ok(ExitCode::SUCCESS)
}

#[allow(clippy::too_many_arguments)]
fn run(
    system: &Path,
    out: &Path,
    set: &[Override],
    algorithm: Option<AlgorithmKind>,
    extrapolation: Option<host::master::Extrapolation>,
    step: Option<f64>,
    stop: Option<f64>,
    quiet: bool,
    verbose: bool,
) -> Result<ExitCode> {
    let mut sys = System::load(system)?;
    if let Some(a) = algorithm {
        sys.experiment.algorithm = a;
    }
    if let Some(x) = extrapolation {
        sys.experiment.extrapolation = x;
    }
    if let Some(h) = step {
        sys.experiment.step = h;
    }
    if let Some(t) = stop {
        sys.experiment.stop = t;
    }
    sys.apply_overrides(set)?;
    sys.validate()?;
    let run = host::runner::run_to_dir_with_report(
        &sys,
        out,
        &PackOptions { quiet, ..PackOptions::default() },
        &RunOptions { verbose, logging_on: verbose, progress: !quiet && !verbose },
    )?;
    println!("{}", run.summary());
    Ok(if run.complete { ExitCode::SUCCESS } else { ExitCode::FAILURE })
}

/// `seedsim run --isolate`: the same command in a child process (`host::master::isolate`).
fn isolated(out: &Path) -> Result<ExitCode> {
    let exe = std::env::current_exe().context("locating the seedsim executable")?;
    let args: Vec<std::ffi::OsString> = std::env::args_os().skip(1).filter(|a| a != "--isolate").collect();
    let code = host::master::isolate::run_isolated(&exe, &args, out)?;
    Ok(ExitCode::from(u8::try_from(code).unwrap_or(1)))
}

fn sweep(a: SweepArgs) -> Result<ExitCode> {
    use host::sweep::{Progress, Sweep, SweepConfig};
    let config = SweepConfig {
        system: a.system,
        design: a.design,
        factors: a.factors,
        levels: a.levels,
        centre_points: a.centre_points,
        runs: a.runs,
        alpha: a.alpha,
        seed: a.seed,
        seed_parameter: a.seed_param,
        set: a.set,
        responses: a.responses,
        stop_travel: a.stop_travel,
        out: a.out,
        pack: PackOptions { quiet: a.quiet, ..PackOptions::default() },
    };
    let sweep = Sweep::prepare(&config)?;
    let pending = sweep.pending();
    let (n, w) = (sweep.len(), sweep.run_width());
    if a.plan_only {
        println!(
            "{} design: {n} runs planned, {} without a completion marker; run each with: seedsim run-spec {}/{}/{}/spec.json",
            sweep.design_name(),
            pending.len(),
            sweep.out().display(),
            host::sweep::RUNS_DIR,
            "N".repeat(w)
        );
        return Ok(ExitCode::SUCCESS);
    }
    let jobs =
        a.jobs.unwrap_or_else(|| std::thread::available_parallelism().map_or(1, std::num::NonZeroUsize::get)).max(1);
    if pending.len() < n {
        println!("resuming: {} of {n} runs already complete, {} to run", n - pending.len(), pending.len());
    } else {
        println!("{} design: {n} runs, {jobs} at a time, into {}", sweep.design_name(), sweep.out().display());
    }
    let exe = std::env::current_exe().context("locating the seedsim executable to run each run")?;
    let progress = Progress::new(pending.len(), Progress::wanted(a.quiet), w);
    let outcomes = sweep.execute(&pending, &exe, jobs, &progress);
    progress.finish();
    let collected = sweep.collect()?;
    for e in &collected.excluded {
        eprintln!("warning: run {:0w$} left out of the results and the fit: {}", e.run, e.reason);
    }
    let analysis = sweep.analyze(&collected)?;
    if !a.quiet {
        print!("{}", analysis.text);
    }
    let out = sweep.out();
    println!(
        "sweep: {n} runs ({} run now), {} complete, {} left out; {}, {}",
        outcomes.len(),
        collected.runs.len(),
        collected.excluded.len(),
        out.join(host::sweep::RESULTS_CSV).display(),
        out.join(host::sweep::ANOVA_TXT).display()
    );
    Ok(if collected.excluded.is_empty() { ExitCode::SUCCESS } else { ExitCode::FAILURE })
}

fn plot(a: PlotArgs) -> Result<ExitCode> {
    if let Some(csv) = a.csv {
        let (Some(x), Some(out)) = (a.x, a.out) else { anyhow::bail!("plot --csv: give --x COL and --out FILE.png") };
        let spec = host::plot::csv_chart::CsvChart {
            x,
            y: a.y,
            group: a.group,
            kind: a.kind,
            title: a.title,
            x_label: a.xlabel,
            y_label: a.ylabel,
        };
        host::plot::csv_chart::plot_csv(&csv, &spec, &out)?;
        println!("{}", out.display());
        return Ok(ExitCode::SUCCESS);
    }
    let run_dir = a.run_dir.context("plot: give a RUN_DIR or --csv FILE")?;
    let chosen = (!a.signals.is_empty()).then_some(&a.signals[..]);
    for p in host::plot::plot_run_dir(&run_dir, chosen)? {
        println!("{}", p.display());
    }
    Ok(ExitCode::SUCCESS)
}

fn run_spec(spec: &Path, verbose: bool) -> Result<ExitCode> {
    let run = host::sweep::run_spec(spec, &RunOptions { verbose, logging_on: verbose, progress: false })?;
    println!("{}", run.summary());
    Ok(if run.complete { ExitCode::SUCCESS } else { ExitCode::FAILURE })
}

fn info(fmu: &Path) -> Result<ExitCode> {
    let md = host::Fmu::read_model_description(fmu)?;
    let file = std::fs::File::open(fmu).with_context(|| fmu.display().to_string())?;
    let zip = zip::ZipArchive::new(file).with_context(|| format!("{}: not a zip archive", fmu.display()))?;
    let entries: Vec<String> = zip.file_names().map(str::to_owned).collect();
    print!("{}", host::info::info_text(&md, &entries));
    Ok(ExitCode::SUCCESS)
}

fn validate(path: &Path) -> Result<ExitCode> {
    let is_fmu = path.is_file() && path.extension().is_some_and(|e| e.eq_ignore_ascii_case("fmu"));
    if is_fmu {
        let report = host::check::check_fmu(path);
        for w in &report.warnings {
            println!("warning: {w}");
        }
        for e in &report.errors {
            println!("error: {e}");
        }
        if report.ok() {
            println!("{}: valid FMI 2.0 co-simulation FMU", path.display());
            return Ok(ExitCode::SUCCESS);
        }
        return Ok(ExitCode::FAILURE);
    }
    let sys = System::load(path)?;
    let texts = host::pack::model_description_texts(&sys, &PackOptions { quiet: true, ..PackOptions::default() })?;
    let mut mds = std::collections::BTreeMap::new();
    let mut broken = false;
    for (name, xml) in &texts {
        let md = fmu_core::ModelDescription::from_xml(xml).with_context(|| format!("component '{name}'"))?;
        for e in host::check::description_rules(&md) {
            println!("error: component '{name}': {e}");
            broken = true;
        }
        mds.insert(name.clone(), md);
    }
    sys.check_against(&mds)?;
    for c in &sys.components {
        if let Some(p) = sys.fmu_path(c) {
            let report = host::check::check_fmu(&p);
            for w in &report.warnings {
                println!("warning: component '{}': {w}", c.name);
            }
            for e in &report.errors {
                println!("error: component '{}': {e}", c.name);
                broken = true;
            }
        }
    }
    if broken {
        return Ok(ExitCode::FAILURE);
    }
    println!(
        "{}: valid system '{}': {} components, {} connections, {} recorded signals",
        sys.path.display(),
        sys.name,
        sys.components.len(),
        sys.links().len(),
        sys.recorded_signals().len()
    );
    Ok(ExitCode::SUCCESS)
}
