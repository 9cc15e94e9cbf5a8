//! `seedsim`, the command line of the co-simulation host:
//!
//! ```text
//! seedsim pack <EXAMPLE_DIR | system.toml> --out DIR
//! seedsim run <EXAMPLE_DIR | system.toml> --out DIR [--set comp.param=value]... [--algorithm jacobi|gauss-seidel] [--step H] [--stop T] [--quiet]
//! seedsim info <FMU>
//! seedsim validate <FMU | EXAMPLE_DIR | system.toml>
//! ```
//!
//! An EXAMPLE_DIR argument means `<dir>/system.toml`. Other tools depend on these forms.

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
        #[arg(long, value_name = "jacobi|gauss-seidel")]
        algorithm: Option<AlgorithmKind>,
        /// Communication step \[s\] (overrides the system file).
        #[arg(long, value_name = "H")]
        step: Option<f64>,
        /// Stop time \[s\] (overrides the system file).
        #[arg(long, value_name = "T")]
        stop: Option<f64>,
        /// Only the summary line: no build progress.
        #[arg(long)]
        quiet: bool,
        /// Print every message the FMUs log (asks them for debug messages too).
        #[arg(long, short)]
        verbose: bool,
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

fn dispatch(command: Command) -> Result<ExitCode> {
    match command {
        Command::Pack { system, out, quiet } => pack(&system, &out, quiet),
        Command::Run {
            system,
            out,
            set,
            algorithm,
            step,
            stop,
            quiet,
            verbose,
        } => run(&system, &out, &set, algorithm, step, stop, quiet, verbose),
        Command::Info { fmu } => info(&fmu),
        Command::Validate { path } => validate(&path),
        Command::Rsm { data, factors, response, json } => {
            print!("{}", host::doe::rsm_cli(&data, &factors, &response, json)?);
            Ok(ExitCode::SUCCESS)
        }
    }
}

fn pack(system: &Path, out: &Path, quiet: bool) -> Result<ExitCode> {
    let sys = System::load(system)?;
    let packed = host::pack::pack(
        &sys,
        out,
        &PackOptions {
            quiet,
            ..PackOptions::default()
        },
    )?;
    for f in &packed.fmus {
        println!("{}", f.display());
    }
    println!("{}", packed.system.path.display());
    Ok(ExitCode::SUCCESS)
}

#[allow(clippy::too_many_arguments)]
fn run(
    system: &Path,
    out: &Path,
    set: &[Override],
    algorithm: Option<AlgorithmKind>,
    step: Option<f64>,
    stop: Option<f64>,
    quiet: bool,
    verbose: bool,
) -> Result<ExitCode> {
    let mut sys = System::load(system)?;
    if let Some(a) = algorithm {
        sys.experiment.algorithm = a;
    }
    if let Some(h) = step {
        sys.experiment.step = h;
    }
    if let Some(t) = stop {
        sys.experiment.stop = t;
    }
    sys.apply_overrides(set)?;
    sys.validate()?;
    let run = host::runner::run_to_dir(
        &sys,
        out,
        &PackOptions {
            quiet,
            ..PackOptions::default()
        },
        &RunOptions {
            verbose,
            logging_on: verbose,
        },
    )?;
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
    let texts = host::pack::model_description_texts(
        &sys,
        &PackOptions {
            quiet: true,
            ..PackOptions::default()
        },
    )?;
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
