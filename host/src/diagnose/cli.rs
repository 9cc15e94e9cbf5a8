//! The `seedsim diagnose` command: `diagnose MACHINE --measured F.csv [--holdout EXPR] --out
//! DIR`, or `diagnose [MACHINE] --benchmark --campaigns K --out DIR` (MACHINE defaults to
//! `examples/sprung-wheel`). The simulator's runs are cached in `DIR/cache` (or `--cache`).

use std::path::PathBuf;
use std::process::ExitCode;

use super::benchmark;
use super::catalog::Catalog;
use super::error::DiagnoseError;
use super::holdout::Holdout;
use super::measured::Measured;
use super::simulator::FmuSimulator;
use super::{diagnose, Options};
use crate::pack::PackOptions;

/// The arguments of `seedsim diagnose`.
#[derive(clap::Args, Debug)]
pub struct DiagnoseArgs {
    /// The machine: a folder with effects.toml (and its system file), or an effects.toml.
    #[arg(default_value = "examples/sprung-wheel")]
    pub machine: PathBuf,
    /// The measurements CSV (conditions, responses, NAME_std, group, trial).
    #[arg(long)]
    pub measured: Option<PathBuf>,
    /// The held-out trials, e.g. `speed>=1.4` or `speed>1.2 && moisture<=20`.
    #[arg(long)]
    pub holdout: Option<String>,
    /// Output folder.
    #[arg(long)]
    pub out: PathBuf,
    /// Run the blind benchmark instead (synthetic campaigns with a hidden effect).
    #[arg(long)]
    pub benchmark: bool,
    /// Campaigns of the benchmark.
    #[arg(long, default_value_t = 14)]
    pub campaigns: usize,
    /// Multiplier of every response's benchmark noise (spreads the signal-to-noise ratios).
    #[arg(long = "noise-scale", default_value_t = 1.0)]
    pub noise_scale: f64,
    /// Seed of the tests, the bootstrap and the campaigns.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Simulations at once (default: the number of cores).
    #[arg(long, short)]
    pub jobs: Option<usize>,
    /// The surrogate of the effects' changes: response surfaces or Gaussian processes.
    #[arg(long, value_enum, default_value_t = super::SurrogateKind::Rsm)]
    pub surrogate: super::SurrogateKind,
    /// The run cache (default DIR/cache).
    #[arg(long)]
    pub cache: Option<PathBuf>,
    /// No progress bar (it is drawn on stderr when stdout is a terminal).
    #[arg(long)]
    pub quiet: bool,
}

/// Runs the command.
pub fn run(a: DiagnoseArgs) -> Result<ExitCode, DiagnoseError> {
    let catalog = Catalog::load(&a.machine)?;
    let jobs = a.jobs.unwrap_or_else(|| std::thread::available_parallelism().map_or(1, std::num::NonZeroUsize::get));
    let cache = a.cache.clone().unwrap_or_else(|| a.out.join("cache"));
    let sim = FmuSimulator::new(catalog.clone(), &cache, jobs, &PackOptions { quiet: true, ..PackOptions::default() })?
        .with_progress(!a.quiet && std::io::IsTerminal::is_terminal(&std::io::stdout()));
    let mut options = Options { seed: a.seed, surrogate: a.surrogate, ..Options::default() };
    if a.benchmark {
        if a.measured.is_some() || a.holdout.is_some() {
            return Err(DiagnoseError::Arguments(
                "--benchmark makes its own measurements and held-out sets: leave out --measured and --holdout".into(),
            ));
        }
        if !(a.noise_scale > 0.0 && a.noise_scale.is_finite()) {
            return Err(DiagnoseError::Arguments(format!(
                "--noise-scale {} must be a finite number > 0",
                a.noise_scale
            )));
        }
        let b = benchmark::run(&sim, a.campaigns, a.seed, a.noise_scale, &a.out, &options)?;
        let s = &b.summary;
        println!(
            "benchmark: {} campaigns; top-1 (SNR>=1.5) {:.0} % of {}, false claims {:.0} % of {}, confounded flagged {:.0} % of {}, median reduction {:.3}, PI coverage {:.1} %, localization {:.0} % of {}; {} simulations; {}",
            s.campaigns, 100.0 * s.top1_snr_high.0, s.top1_snr_high.1, 100.0 * s.false_claims.0, s.false_claims.1,
            100.0 * s.confounded_flagged.0, s.confounded_flagged.1, s.median_reduction, 100.0 * s.coverage90,
            100.0 * s.localization.0, s.localization.1, sim.runs(), a.out.join("benchmark.md").display()
        );
        return Ok(ExitCode::SUCCESS);
    }
    let measured_path =
        a.measured.ok_or_else(|| DiagnoseError::Arguments("give --measured F.csv (or --benchmark)".into()))?;
    let measured = Measured::read(&measured_path, &catalog)?;
    options.holdout = a.holdout.as_deref().map(|h| Holdout::parse(h, &catalog.condition_names())).transpose()?;
    let (d, _) = diagnose(&sim, &measured, &options)?;
    let md = super::report::write_report(&a.out, &d, &catalog)?;
    println!(
        "diagnose: where {} (localized: {}); which {}{}; {}; {} simulations run; {}",
        d.where_.verdict,
        d.where_.localized,
        d.which.verdict,
        d.which.effect.as_ref().map(|e| format!(" ({e})")).unwrap_or_default(),
        d.how_far
            .as_ref()
            .map(|h| format!("held-out gap {:.3} -> {:.3}, reduction {:.3}", h.gap_before, h.gap_after, h.reduction))
            .unwrap_or_else(|| "no held-out trials".into()),
        sim.runs(),
        md.display()
    );
    Ok(ExitCode::SUCCESS)
}
