//! The blind benchmark of the diagnosis, `seedsim diagnose --benchmark --campaigns K`: each
//! campaign is made by [`campaign`] (a code path of its own: it runs the simulator with a
//! hidden effect and writes a measurements CSV; the hidden label goes to `truth.json` only
//! after the diagnosis has run on the CSV), diagnosed from the CSV alone, and scored here:
//! top-1 and top-2 identification against the held-out signal-to-noise ratio, false claims when
//! nothing is missing, the rate at which a confounded truth is flagged instead of guessed, the
//! median gap reduction when identified, the coverage of the 90 % prediction intervals, and
//! whether WHERE localized the factor the effect acts through.

pub mod campaign;

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use serde::Serialize;

use super::error::{io, DiagnoseError};
use super::holdout::Holdout;
use super::measured::Measured;
use super::simulator::Simulator;
use super::stats::median;
use super::{diagnose, Options};
use campaign::{Campaign, Truth};

/// One scored campaign.
#[derive(Clone, Debug, Serialize)]
pub struct CampaignScore {
    /// Its number, from 1.
    pub campaign: usize,
    /// What was hidden.
    pub truth: Truth,
    /// The held-out expression.
    pub holdout: String,
    /// RMS over held-out values of (truth − baseline)/noise.
    pub snr: f64,
    /// The WHICH verdict.
    pub verdict: String,
    /// The chosen effect.
    pub chosen: Option<String>,
    /// The two best-ranked candidates.
    pub top2: Vec<String>,
    /// WHERE's localized factor.
    pub localized: String,
    /// The factor expected there ("none" when nothing is hidden; None: not scored).
    pub expected_factor: Option<String>,
    /// The gap reduction on held-out data.
    pub reduction: f64,
    /// Held-out values inside their 90 % interval, and all.
    pub covered: (usize, usize),
    /// Identified right (identifiable truth), flagged (confounded truth), or no false claim (none).
    pub correct: bool,
}

/// The summary over campaigns.
#[derive(Clone, Debug, Serialize)]
pub struct Summary {
    /// Campaigns run.
    pub campaigns: usize,
    /// Top-1 accuracy on identifiable truths with SNR ≥ 1.5, and how many.
    pub top1_snr_high: (f64, usize),
    /// Top-1 accuracy on identifiable truths with SNR < 1.5, and how many.
    pub top1_snr_low: (f64, usize),
    /// Top-2 accuracy on identifiable truths, and how many.
    pub top2: (f64, usize),
    /// False-claim rate when nothing is missing, and how many.
    pub false_claims: (f64, usize),
    /// Rate at which a confounded truth is flagged, and how many.
    pub confounded_flagged: (f64, usize),
    /// Median gap reduction over correctly identified campaigns.
    pub median_reduction: f64,
    /// Coverage of the 90 % prediction intervals over all held-out values.
    pub coverage90: f64,
    /// Localization accuracy, and how many were scored.
    pub localization: (f64, usize),
    /// Simulations run (cache hits not counted), when known.
    pub simulations: Option<usize>,
}

/// The benchmark's record, `DIR/benchmark.json`.
#[derive(Clone, Debug, Serialize)]
pub struct Benchmark {
    /// The seed.
    pub seed: u64,
    /// The multiplier of every response's noise.
    pub noise_scale: f64,
    /// The surrogate of the effects' changes.
    pub surrogate: super::SurrogateKind,
    /// The summary.
    pub summary: Summary,
    /// Each campaign.
    pub campaigns: Vec<CampaignScore>,
}

/// Runs K campaigns into `out/campaigns/NNN/` and writes `out/benchmark.json` and
/// `out/benchmark.md`.
pub fn run(
    sim: &dyn Simulator,
    campaigns: usize,
    seed: u64,
    noise_scale: f64,
    out: &Path,
    options: &Options,
) -> Result<Benchmark, DiagnoseError> {
    let catalog = sim.catalog();
    let mut scores = Vec::new();
    for k in 0..campaigns {
        let dir = out.join("campaigns").join(format!("{:03}", k + 1));
        std::fs::create_dir_all(&dir).map_err(io(&dir))?;
        let c: Campaign = campaign::generate(sim, k, seed, noise_scale, &dir)?;
        // The diagnosis sees only the CSV and the held-out expression.
        let measured = Measured::read(&c.csv, catalog)?;
        let mut opts = options.clone();
        opts.seed = seed.wrapping_add(k as u64);
        opts.holdout = Some(Holdout::parse(&c.holdout, &catalog.condition_names())?);
        let (d, _) = diagnose(sim, &measured, &opts)?;
        super::report::write_report(&dir, &d, catalog)?;
        let (holdout, snr) = (c.holdout.clone(), c.snr);
        let mut truth = c.reveal(&dir)?;
        let identifiable_truth = match &truth.effect {
            Some(e) => {
                d.which.candidates.iter().find(|x| &x.effect == e).is_some_and(|x| x.identifiable)
                    && truth.rescaled.is_none()
            }
            None => false,
        };
        truth.identifiable = identifiable_truth;
        let nothing = truth.effect.is_none() && truth.rescaled.is_none();
        let correct = if nothing {
            !matches!(d.which.verdict.as_str(), "identified" | "confounded")
        } else if identifiable_truth {
            d.which.verdict == "identified" && d.which.effect == truth.effect
        } else {
            d.which.verdict == "confounded"
        };
        let expected_factor = if nothing {
            Some("none".to_owned())
        } else {
            truth
                .effect
                .as_ref()
                .and_then(|e| catalog.effects.iter().find(|x| &x.name == e))
                .and_then(|e| catalog.through(e).first().cloned())
        };
        let how = d.how_far.as_ref();
        scores.push(CampaignScore {
            campaign: k + 1,
            holdout,
            snr,
            verdict: d.which.verdict.clone(),
            chosen: d.which.effect.clone(),
            top2: d.which.candidates.iter().take(2).map(|x| x.effect.clone()).collect(),
            localized: d.where_.localized.clone(),
            expected_factor,
            reduction: how.map_or(f64::NAN, |h| h.reduction),
            covered: how.map_or((0, 0), |h| {
                let n = h.points.len();
                ((h.coverage90 * n as f64).round() as usize, n)
            }),
            correct,
            truth,
        });
    }
    let summary = summarize(&scores, catalog);
    let b = Benchmark { seed, noise_scale, surrogate: options.surrogate, summary, campaigns: scores };
    let jp = out.join("benchmark.json");
    std::fs::write(&jp, serde_json::to_string_pretty(&b).expect("serializes") + "\n").map_err(io(&jp))?;
    let mp = out.join("benchmark.md");
    std::fs::write(&mp, markdown(&b)).map_err(io(&mp))?;
    Ok(b)
}

fn rate(v: &[bool]) -> (f64, usize) {
    (if v.is_empty() { f64::NAN } else { v.iter().filter(|&&x| x).count() as f64 / v.len() as f64 }, v.len())
}

fn summarize(scores: &[CampaignScore], catalog: &super::Catalog) -> Summary {
    let identifiable =
        |s: &&CampaignScore| s.truth.effect.is_some() && s.truth.rescaled.is_none() && s.truth.identifiable;
    let hi: Vec<bool> = scores.iter().filter(identifiable).filter(|s| s.snr >= 1.5).map(|s| s.correct).collect();
    let lo: Vec<bool> = scores.iter().filter(identifiable).filter(|s| s.snr < 1.5).map(|s| s.correct).collect();
    let top2: Vec<bool> = scores
        .iter()
        .filter(identifiable)
        .map(|s| s.truth.effect.as_ref().is_some_and(|e| s.top2.contains(e)))
        .collect();
    let none: Vec<bool> =
        scores.iter().filter(|s| s.truth.effect.is_none() && s.truth.rescaled.is_none()).map(|s| !s.correct).collect();
    let conf: Vec<bool> = scores
        .iter()
        .filter(|s| s.truth.rescaled.is_some() || (s.truth.effect.is_some() && !s.truth.identifiable))
        .map(|s| s.correct)
        .collect();
    let red: Vec<f64> = scores
        .iter()
        .filter(identifiable)
        .filter(|s| s.correct && s.reduction.is_finite())
        .map(|s| s.reduction)
        .collect();
    let (inside, all) = scores.iter().fold((0, 0), |(a, b), s| (a + s.covered.0, b + s.covered.1));
    let loc: Vec<bool> = scores.iter().filter_map(|s| s.expected_factor.as_ref().map(|f| &s.localized == f)).collect();
    let _ = catalog;
    Summary {
        campaigns: scores.len(),
        top1_snr_high: rate(&hi),
        top1_snr_low: rate(&lo),
        top2: rate(&top2),
        false_claims: rate(&none),
        confounded_flagged: rate(&conf),
        median_reduction: if red.is_empty() { f64::NAN } else { median(&red) },
        coverage90: if all == 0 { f64::NAN } else { inside as f64 / all as f64 },
        localization: rate(&loc),
        simulations: None,
    }
}

fn markdown(b: &Benchmark) -> String {
    let s = &b.summary;
    let mut t = String::new();
    let pct = |(r, n): (f64, usize)| if n == 0 { "- (0)".to_owned() } else { format!("{:.0} % ({n})", 100.0 * r) };
    let _ = writeln!(
        t,
        "# Blind benchmark of the gap diagnosis\n\n{} campaigns, seed {}, noise x {}, surrogate {:?}.\n",
        s.campaigns, b.seed, b.noise_scale, b.surrogate
    );
    let _ = writeln!(t, "| figure | measured | target |\n|---|---|---|");
    let _ = writeln!(t, "| top-1, held-out SNR >= 1.5 | {} | >= 90 % |", pct(s.top1_snr_high));
    let _ = writeln!(t, "| top-1, held-out SNR < 1.5 | {} | - |", pct(s.top1_snr_low));
    let _ = writeln!(t, "| top-2 (identifiable truths) | {} | - |", pct(s.top2));
    let _ = writeln!(t, "| false claims when nothing is missing | {} | <= 5 % |", pct(s.false_claims));
    let _ = writeln!(t, "| confounded truth flagged | {} | - |", pct(s.confounded_flagged));
    let _ = writeln!(t, "| median gap reduction when identified | {:.3} | >= 0.7 |", s.median_reduction);
    let _ = writeln!(t, "| 90 % PI coverage of held-out values | {:.1} % | 85-95 % |", 100.0 * s.coverage90);
    let _ = writeln!(t, "| localization right | {} | >= 90 % |", pct(s.localization));
    let _ = writeln!(t, "\n| # | hidden | strength | held out | SNR | verdict | chosen | top-2 | localized (expected) | reduction | right |\n|---|---|---|---|---|---|---|---|---|---|---|");
    for c in &b.campaigns {
        let hidden = match (&c.truth.effect, &c.truth.rescaled) {
            (Some(e), _) => e.clone(),
            (None, Some(p)) => format!("rescale {p}"),
            (None, None) => "none".into(),
        };
        let _ = writeln!(
            t,
            "| {} | {} | {:.4} | `{}` | {:.2} | {} | {} | {} | {} ({}) | {:.3} | {} |",
            c.campaign,
            hidden,
            c.truth.strength,
            c.holdout,
            c.snr,
            c.verdict,
            c.chosen.as_deref().unwrap_or("-"),
            c.top2.join(", "),
            c.localized,
            c.expected_factor.as_deref().unwrap_or("-"),
            c.reduction,
            c.correct
        );
    }
    t
}

/// The default benchmark output's campaign folder.
pub fn campaign_dir(out: &Path, k: usize) -> PathBuf {
    out.join("campaigns").join(format!("{:03}", k + 1))
}
