//! The sim-to-real gap diagnosis behind `seedsim diagnose` (issue 7): given a machine's model
//! with its effect catalog ([`catalog`], `effects.toml`) and measurements ([`measured`]), it
//! answers three questions with evidence:
//!
//! 1. WHERE the gap lies ([`locate`]): E = S − D against u_val (ASME V&V 20), residuals
//!    against each factor with permutation p-values and Benjamini–Hochberg control;
//! 2. WHICH unmodelled effect causes it ([`identify`]): each catalog effect calibrated in turn
//!    through a surrogate of the simulator ([`surrogate`], built from a design of experiments
//!    on the real simulator, [`simulator`]; response surfaces by default, Gaussian processes
//!    [`gp`] with `--surrogate gp`), ranked by leave-one-condition-out predictive
//!    score, with the Bayes factor, the strength's posterior interval, and an identifiability
//!    flag against the baseline's calibrated parameters;
//! 3. HOW FAR the gap shrinks on held-out conditions ([`gap`]).
//!
//! [`benchmark`] checks it blind on synthetic campaigns of the real simulator with a hidden
//! effect. Reports: `DIR/report.json` (keys `where`, `which`, `how_far`) and `DIR/report.md`
//! with PNG plots ([`report`], [`plots`]); the same inputs and seed give the same report.

pub mod benchmark;
pub mod catalog;
pub mod cli;
pub mod error;
pub mod frame;
pub mod gap;
pub mod gp;
pub mod holdout;
pub mod identify;
pub mod locate;
pub mod measured;
pub mod plots;
pub mod report;
pub mod simulator;
pub mod stats;
pub mod surrogate;

use serde::Serialize;

pub use catalog::{Catalog, Point, CATALOG_FILE};
pub use error::DiagnoseError;
pub use frame::Frame;
pub use gap::HowFar;
pub use holdout::Holdout;
pub use identify::{Which, WhichSettings};
pub use locate::Where;
pub use measured::Measured;
pub use simulator::{FmuSimulator, Simulator};
pub use surrogate::{SurrogateKind, Surrogates};

/// Settings of a diagnosis.
#[derive(Clone, Debug, Serialize)]
pub struct Options {
    /// The held-out selection.
    #[serde(skip)]
    pub holdout: Option<Holdout>,
    /// The seed of the permutation tests and the bootstrap.
    pub seed: u64,
    /// Coverage factor k of "within uncertainty".
    pub k: f64,
    /// FDR level of the factor tests.
    pub alpha: f64,
    /// Permutations per test.
    pub permutations: usize,
    /// Bootstrap resamples.
    pub bootstrap: usize,
    /// WHICH settings.
    pub which: WhichSettings,
    /// The surrogate of the effects' changes.
    pub surrogate: SurrogateKind,
}

impl Default for Options {
    fn default() -> Self {
        Self {
            holdout: None,
            seed: 1,
            k: 2.0,
            alpha: 0.05,
            permutations: 999,
            bootstrap: 1000,
            which: WhichSettings::default(),
            surrogate: SurrogateKind::default(),
        }
    }
}

/// A whole diagnosis.
#[derive(Clone, Debug, Serialize)]
pub struct Diagnosis {
    /// The catalog file.
    pub catalog: String,
    /// The measurements file.
    pub measured: String,
    /// The held-out expression.
    pub holdout: Option<String>,
    /// The settings.
    pub options: Options,
    /// Simulator points behind the surrogates (cached runs included).
    pub design_points: usize,
    /// The WHERE answer.
    #[serde(rename = "where")]
    pub where_: Where,
    /// The WHICH answer.
    pub which: Which,
    /// The HOW FAR answer (None without held-out trials).
    pub how_far: Option<HowFar>,
}

/// Runs the three answers.
pub fn diagnose(
    sim: &dyn Simulator,
    measured: &Measured,
    options: &Options,
) -> Result<(Diagnosis, Frame), DiagnoseError> {
    let catalog = sim.catalog();
    let surrogates = Surrogates::build_with(sim, options.surrogate)?;
    let frame = Frame::build(sim, &surrogates, measured, options.holdout.as_ref())?;
    if frame.calibration().is_empty() {
        return Err(DiagnoseError::Arguments(format!(
            "--holdout '{}' holds out every trial: nothing is left to calibrate on",
            options.holdout.as_ref().map(|h| h.text.as_str()).unwrap_or("")
        )));
    }
    let where_ = locate::locate(
        &frame,
        &catalog.condition_names(),
        options.k,
        options.alpha,
        options.permutations,
        options.seed,
    );
    let which = identify::identify(&frame, &surrogates, catalog, &options.which);
    let how_far = (!frame.heldout_trials().is_empty()).then(|| {
        let chosen = which.effect.as_ref().and_then(|e| which.candidates.iter().find(|c| &c.effect == e));
        gap::how_far(&frame, &surrogates, catalog, chosen, options.bootstrap, options.seed)
    });
    Ok((
        Diagnosis {
            catalog: catalog.path.display().to_string(),
            measured: measured.path.display().to_string(),
            holdout: options.holdout.as_ref().map(|h| h.text.clone()),
            options: options.clone(),
            design_points: surrogates.points,
            where_,
            which,
            how_far,
        },
        frame,
    ))
}
