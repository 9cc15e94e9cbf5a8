//! WHICH unmodelled effect: each catalog effect is added in turn and its strength s calibrated
//! on the calibration trials through its surrogate, on a grid over the prior range (uniform
//! prior): the likelihood is Gaussian with the block covariance of [`super::frame::block_loglik`]
//! and per-row variance u_D² + u_num² + u_input² + u_surr², u_surr² the surrogate's
//! variance of the change at (c, s): (cv_rmse·|s|/max|prior|)² for a response surface (its
//! cross-validated error), the posterior variance for a Gaussian process. From the grid: the posterior mean and 90 % interval of s,
//! the marginal likelihood (mean of the likelihood over the grid) and the Bayes factor against
//! the baseline (s = 0). Candidates are ranked by the leave-one-condition-out predictive score
//! Σ_g ln p(D_g | D_−g) (each condition's trials predicted from the posterior of the others).
//! An effect whose sensitivity signature (its change of every measured response at every design
//! condition, in units of the measurement uncertainty) lies within 0.95 of the span of the
//! calibrated parameters' signatures (cosine of the projection) is flagged not identifiable:
//! recalibrating those parameters absorbs it; the design condition where the residual of the
//! projection is largest is suggested as the separating experiment.
//!
//! Each calibrated baseline parameter is a candidate too ("recalibration"): its move δ on a
//! grid over ±30 % of its value (±10 steps for a zero value), its change linear in δ from the
//! runs at its step (`surrogate::RecalibrationFit`). When a recalibration is the best
//! supported candidate, or one scores within 1 of the best effect, the verdict is
//! "confounded": no effect can be told from recalibrating the baseline on these data.
//!
//! Verdict: a candidate is supported when its score beats the baseline's by at least
//! `min_score_gain`, its posterior odds against the baseline are at least `min_log_odds`, and
//! its interval excludes zero (the interval's end nearest 0 more than one grid step from it).
//! The posterior odds count every candidate tried: the baseline ("nothing missing") has prior
//! probability ½ and the K candidates share the other ½, so the odds of candidate e against
//! the baseline are BF_e / K (ln: ln BF − ln K). Without that, the best of K candidates fitted
//! to pure noise reaches a Bayes factor of about K by chance, and at a low signal-to-noise ratio
//! the diagnosis would claim an effect where the data hold none. None supported: "none" when the baseline passes
//! a χ² test at 1 % on the calibration data, else "undecidable". The best supported flagged
//! not identifiable: "confounded". The best supported leaving the calibration data far outside
//! their uncertainty (χ² per degree of freedom at its posterior mean strength above
//! `max_fit_chi2`, 25: residuals over 5 u_val RMS): "undecidable", it narrows a gap it
//! does not explain. A second supported candidate within 1 of the score and
//! ln 3 of the Bayes factor: "undecidable". Else "identified".

use serde::Serialize;
use statrs::distribution::{ChiSquared, ContinuousCDF};

use super::catalog::Catalog;
use super::frame::{block_loglik, Frame};
use super::stats::{cosine, log_sum_exp};
use super::surrogate::Surrogates;

/// Settings of the WHICH answer.
#[derive(Clone, Debug, Serialize)]
pub struct WhichSettings {
    /// Grid points over each prior.
    pub grid: usize,
    /// Least gain of the predictive score over the baseline [nats].
    pub min_score_gain: f64,
    /// Least ln posterior odds of a candidate against the baseline, ln BF − ln K (K the
    /// number of candidates).
    pub min_log_odds: f64,
    /// Signature cosine above which an effect is not identifiable.
    pub confound: f64,
    /// Largest χ² per degree of freedom of the calibration data with the best candidate
    /// ([`Candidate::fit_chi2`]) for the verdict "identified": above it the candidate narrows
    /// a gap it does not explain. Not a χ² test at a small p: a stochastic effect (a road
    /// profile) calibrated through its mean leaves residuals a few times u_val, and must pass
    /// (the blind benchmark's strongest roughness campaign, identified right, ends at 21.8;
    /// the double-press field data's best candidate at 38.8, README of that example).
    pub max_fit_chi2: f64,
}

impl Default for WhichSettings {
    fn default() -> Self {
        Self { grid: 61, min_score_gain: 2.0, min_log_odds: 10f64.ln(), confound: 0.95, max_fit_chi2: 25.0 }
    }
}

/// One candidate effect.
#[derive(Clone, Debug, Serialize)]
pub struct Candidate {
    /// The effect.
    pub effect: String,
    /// The conditions it acts through.
    pub through: Vec<String>,
    /// Leave-one-condition-out predictive score [nats].
    pub score: f64,
    /// Its gain over the baseline's score.
    pub score_gain: f64,
    /// ln Bayes factor against the baseline.
    pub log_bayes_factor: f64,
    /// ln posterior odds against the baseline, ln BF − ln K (K candidates, the baseline's prior
    /// probability ½).
    pub log_odds: f64,
    /// Posterior mean of the strength.
    pub strength: f64,
    /// Its 90 % posterior interval.
    pub interval: [f64; 2],
    /// Whether the interval excludes zero.
    pub excludes_zero: bool,
    /// Whether the effect is identifiable from these data against the calibrated parameters.
    pub identifiable: bool,
    /// The calibrated parameter whose signature is closest.
    pub closest_parameter: Option<String>,
    /// |cosine| with it.
    pub correlation: f64,
    /// Cosine of the signature's projection on the span of all calibrated parameters.
    pub absorbed: f64,
    /// The condition that separates it best from the calibrated parameters, and what to do.
    pub separating_experiment: String,
    /// Whether it is supported (score, Bayes factor, interval).
    pub supported: bool,
    /// χ² p-value of the calibration data with the candidate at its posterior mean strength
    /// (the baseline's test, with the candidate's predictions and variances).
    pub fit_p: f64,
    /// That χ² per degree of freedom (the mean squared standardized residual): whether the
    /// candidate brings the data near their uncertainty (about 1), or only nearer.
    pub fit_chi2: f64,
    /// "effect", or "recalibration" (a move of a calibrated baseline parameter, no new effect).
    pub kind: String,
    /// The posterior over the grid: (strength, weight).
    #[serde(skip)]
    pub posterior: Vec<(f64, f64)>,
    /// The model index: an effect (catalog order), then the calibrated parameters.
    #[serde(skip)]
    pub(crate) model: usize,
}

/// The WHICH answer.
#[derive(Clone, Debug, Serialize)]
pub struct Which {
    /// "identified", "confounded", "none" or "undecidable".
    pub verdict: String,
    /// The chosen effect (identified or confounded).
    pub effect: Option<String>,
    /// What the verdict means here.
    pub explanation: String,
    /// The baseline's predictive score.
    pub baseline_score: f64,
    /// χ² p-value of the baseline on the calibration data.
    pub baseline_p: f64,
    /// The candidates, best score first.
    pub candidates: Vec<Candidate>,
    /// The settings.
    pub settings: WhichSettings,
}

/// The grid over a prior, with 0 exactly on it.
pub fn grid(prior: [f64; 2], n: usize) -> Vec<f64> {
    let n = n.max(3);
    let mut g: Vec<f64> = (0..n).map(|k| prior[0] + (prior[1] - prior[0]) * k as f64 / (n - 1) as f64).collect();
    let near = (0..n).min_by(|&a, &b| g[a].abs().total_cmp(&g[b].abs())).expect("n >= 3");
    g[near] = 0.0;
    g
}

/// The model of one candidate at one grid strength: predicted means and variances per trial
/// and response.
pub(crate) fn predict(
    frame: &Frame,
    surrogates: &Surrogates,
    effect: Option<usize>,
    catalog: &Catalog,
    s: f64,
    i: usize,
    j: usize,
) -> (f64, f64) {
    let base = (frame.s[i][j], frame.var(i, j));
    let Some(e) = effect else { return base };
    if e >= catalog.effects.len() {
        let b = e - catalog.effects.len();
        let fit = &surrogates.recalibrations[b][frame.index[j]];
        let u = fit.cv_rmse * s / fit.step;
        return (base.0 + fit.predict(&frame.conditions[i], s), base.1 + u * u);
    }
    let fit = &surrogates.effects[e].fits[frame.index[j]];
    let top = catalog.effects[e].prior[0].abs().max(catalog.effects[e].prior[1].abs());
    let c = &frame.conditions[i];
    (base.0 + fit.predict(c, s), base.1 + fit.variance(c, s, top))
}

/// ln p(D_rows | s) over the rows, summed over responses.
fn loglik(frame: &Frame, sur: &Surrogates, cat: &Catalog, effect: Option<usize>, s: f64, rows: &[usize]) -> f64 {
    let mut total = 0.0;
    for j in 0..frame.names.len() {
        let (mut r, mut v, mut g) = (Vec::new(), Vec::new(), Vec::new());
        for &i in rows {
            let (m, var) = predict(frame, sur, effect, cat, s, i, j);
            r.push(frame.d[i][j] - m);
            v.push(var);
            g.push(frame.group[i]);
        }
        total += block_loglik(&r, &v, &g, frame.tau2[j]).1;
    }
    total
}

/// χ² test of the rows with `effect` at strength `s`: the Mahalanobis distance of the
/// residuals under the block covariance (per-row variance and the site variance), against a
/// χ² distribution with one degree of freedom per row and response: (p-value, χ² per degree
/// of freedom).
fn fit_test(
    frame: &Frame,
    sur: &Surrogates,
    cat: &Catalog,
    effect: Option<usize>,
    s: f64,
    rows: &[usize],
) -> (f64, f64) {
    let (mut maha, mut n) = (0.0, 0usize);
    for j in 0..frame.names.len() {
        let (mut r, mut v, mut g) = (Vec::new(), Vec::new(), Vec::new());
        for &i in rows {
            let (m, var) = match effect {
                Some(_) => predict(frame, sur, effect, cat, s, i, j),
                None => (frame.s[i][j], frame.var(i, j)),
            };
            r.push(frame.d[i][j] - m);
            v.push(var);
            g.push(frame.group[i]);
        }
        maha += block_loglik(&r, &v, &g, frame.tau2[j]).0;
        n += r.len();
    }
    let p = ChiSquared::new(n.max(1) as f64).map(|c| 1.0 - c.cdf(maha)).unwrap_or(f64::NAN);
    (p, maha / n.max(1) as f64)
}

/// The calibration rows without each calibration condition, and that condition's rows.
fn folds(frame: &Frame) -> Vec<(Vec<usize>, Vec<usize>)> {
    frame
        .condition_groups
        .iter()
        .filter(|g| !frame.heldout[g[0]])
        .map(|g| {
            let out: Vec<usize> = g.iter().copied().filter(|&i| !frame.heldout[i]).collect();
            let rest: Vec<usize> = frame.calibration().into_iter().filter(|i| !out.contains(i)).collect();
            (rest, out)
        })
        .collect()
}

/// The WHICH answer.
pub fn identify(frame: &Frame, sur: &Surrogates, catalog: &Catalog, settings: &WhichSettings) -> Which {
    let cal = frame.calibration();
    let folds = folds(frame);
    let base_all = loglik(frame, sur, catalog, None, 0.0, &cal);
    let base_score: f64 = folds.iter().map(|(rest, _)| base_all - loglik(frame, sur, catalog, None, 0.0, rest)).sum();
    let baseline_p = fit_test(frame, sur, catalog, None, 0.0, &cal).0;
    // Measurement scale per response, for the signatures.
    let scale: Vec<f64> = (0..frame.names.len())
        .map(|j| super::stats::median(&frame.u_d.iter().map(|u| u[j]).collect::<Vec<_>>()))
        .collect();
    let mut candidates = Vec::new();
    let ne = catalog.effects.len();
    let log_k = ((ne + catalog.baseline.len()) as f64).ln();
    for e in 0..ne + catalog.baseline.len() {
        let recal = e >= ne;
        let prior = if recal { recalibration_prior(&catalog.baseline[e - ne]) } else { catalog.effects[e].prior };
        let g = grid(prior, settings.grid);
        let step = (prior[1] - prior[0]) / (g.len() - 1) as f64;
        let all: Vec<f64> = g.iter().map(|&s| loglik(frame, sur, catalog, Some(e), s, &cal)).collect();
        let zero = g.iter().position(|&s| s == 0.0).expect("0 is on the grid");
        let log_m = log_sum_exp(&all) - (g.len() as f64).ln();
        let log_bf = log_m - all[zero];
        let lse = log_sum_exp(&all);
        let w: Vec<f64> = all.iter().map(|l| (l - lse).exp()).collect();
        let mean: f64 = g.iter().zip(&w).map(|(s, w)| s * w).sum();
        let quantile = |p: f64| {
            let mut acc = 0.0;
            for (k, &wk) in w.iter().enumerate() {
                if acc + wk >= p {
                    let t = if wk > 0.0 { (p - acc) / wk } else { 0.0 };
                    let lo = if k == 0 { g[0] } else { 0.5 * (g[k - 1] + g[k]) };
                    let hi = if k + 1 == g.len() { g[k] } else { 0.5 * (g[k] + g[k + 1]) };
                    return lo + t * (hi - lo);
                }
                acc += wk;
            }
            g[g.len() - 1]
        };
        let interval = [quantile(0.05), quantile(0.95)];
        let excludes_zero = interval[0] > step || interval[1] < -step;
        let mut score = 0.0;
        for (rest, _) in &folds {
            let lr: Vec<f64> = g.iter().map(|&s| loglik(frame, sur, catalog, Some(e), s, rest)).collect();
            let lr_lse = log_sum_exp(&lr);
            let terms: Vec<f64> = lr.iter().zip(&all).map(|(r, a)| (r - lr_lse) + (a - r)).collect();
            score += log_sum_exp(&terms);
        }
        let supported =
            score - base_score >= settings.min_score_gain && log_bf - log_k >= settings.min_log_odds && excludes_zero;
        let (fit_p, fit_chi2) = fit_test(frame, sur, catalog, Some(e), mean, &cal);
        if recal {
            let b = &catalog.baseline[e - ne];
            candidates.push(Candidate {
                effect: format!("recalibrate {}", b.parameter),
                through: Vec::new(),
                score,
                score_gain: score - base_score,
                log_bayes_factor: log_bf,
                log_odds: log_bf - log_k,
                strength: mean,
                interval,
                excludes_zero,
                identifiable: true,
                closest_parameter: Some(b.parameter.clone()),
                correlation: 1.0,
                absorbed: 1.0,
                separating_experiment: String::new(),
                supported,
                fit_p,
                fit_chi2,
                kind: "recalibration".into(),
                posterior: g.iter().copied().zip(w.iter().copied()).collect(),
                model: e,
            });
            continue;
        }
        let effect = &catalog.effects[e];
        // Signatures over the design conditions and the measured responses.
        let sig = |m: &Vec<Vec<f64>>| -> Vec<f64> {
            m.iter().flat_map(|row| frame.index.iter().zip(&scale).map(move |(&r, sc)| row[r] / sc)).collect()
        };
        let ge = sig(&sur.effects[e].signature);
        let gp: Vec<Vec<f64>> = sur.sensitivities.iter().map(sig).collect();
        let (mut closest, mut corr) = (None, 0.0f64);
        for (b, v) in gp.iter().enumerate() {
            let c = cosine(&ge, v).abs();
            if c > corr {
                corr = c;
                closest = Some(catalog.baseline[b].parameter.clone());
            }
        }
        let (absorbed, residual) = project(&ge, &gp);
        let norm = ge.iter().map(|v| v * v).sum::<f64>().sqrt();
        let identifiable = norm > 0.0 && absorbed < settings.confound;
        let nr = frame.index.len();
        let separating_experiment = if norm == 0.0 {
            "the effect changes none of the measured responses: measure another response".to_owned()
        } else {
            let per: Vec<f64> = (0..sur.conditions.len())
                .map(|c| residual[c * nr..(c + 1) * nr].iter().map(|v| v * v).sum::<f64>().sqrt())
                .collect();
            let best = (0..per.len()).max_by(|&a, &b| per[a].total_cmp(&per[b])).unwrap_or(0);
            let largest = per[best] / norm;
            let at: Vec<String> = catalog
                .conditions
                .iter()
                .zip(&sur.conditions[best])
                .map(|(c, v)| format!("{} = {v}", c.name))
                .collect();
            if largest < 0.05 {
                "no condition within the catalog's ranges separates it from recalibrating the baseline: measure another response".to_owned()
            } else {
                format!("measure at {} (where it differs most from a recalibration)", at.join(", "))
            }
        };
        let supported =
            score - base_score >= settings.min_score_gain && log_bf - log_k >= settings.min_log_odds && excludes_zero;
        candidates.push(Candidate {
            effect: effect.name.clone(),
            through: catalog.through(effect),
            score,
            score_gain: score - base_score,
            log_bayes_factor: log_bf,
            log_odds: log_bf - log_k,
            strength: mean,
            interval,
            excludes_zero,
            identifiable,
            closest_parameter: closest,
            correlation: corr,
            absorbed,
            separating_experiment,
            supported,
            fit_p,
            fit_chi2,
            kind: "effect".into(),
            posterior: g.iter().copied().zip(w.iter().copied()).collect(),
            model: e,
        });
    }
    candidates.sort_by(|a, b| b.score.total_cmp(&a.score).then(a.effect.cmp(&b.effect)));
    let supported: Vec<&Candidate> = candidates.iter().filter(|c| c.supported).collect();
    let (verdict, effect, explanation) = match supported.as_slice() {
        [] if baseline_p >= 0.01 => (
            "none",
            None,
            format!("no effect needed: the baseline passes the chi-square test (p = {baseline_p:.3}) and no candidate is supported"),
        ),
        [] => (
            "undecidable",
            None,
            format!("the baseline misses the data (chi-square p = {baseline_p:.2e}) but no catalog effect is supported"),
        ),
        [top, rest @ ..] => {
            let rival = rest.iter().find(|c| {
                c.kind == "effect" && top.score - c.score < 1.0 && top.log_bayes_factor - c.log_bayes_factor < 3f64.ln()
            });
            let recalibration = rest.iter().find(|c| c.kind == "recalibration" && top.score - c.score < 1.0);
            if top.kind == "recalibration" {
                (
                    "confounded",
                    Some(top.effect.clone()),
                    format!(
                        "{} explains the data at least as well as any catalog effect: no unmodelled effect can be told from a recalibration here",
                        top.effect
                    ),
                )
            } else if let Some(r) = recalibration {
                (
                    "confounded",
                    Some(top.effect.clone()),
                    format!("{} explains the data best but {} does about as well (score {:.2} vs {:.2})", top.effect, r.effect, top.score, r.score),
                )
            } else if !top.identifiable {
                (
                    "confounded",
                    Some(top.effect.clone()),
                    format!(
                        "{} explains the data best but recalibrating {} absorbs it (signature cosine {:.3}); {}",
                        top.effect,
                        top.closest_parameter.as_deref().unwrap_or("the baseline"),
                        top.absorbed,
                        top.separating_experiment
                    ),
                )
            } else if top.fit_chi2 > settings.max_fit_chi2 {
                (
                    "undecidable",
                    None,
                    format!(
                        "{} narrows the gap most, but the calibration data stay far outside their uncertainty with it (chi-square {:.1} per degree of freedom, above {}; p = {:.2e}): the gap's main cause is not among the catalog's effects",
                        top.effect, top.fit_chi2, settings.max_fit_chi2, top.fit_p
                    ),
                )
            } else if let Some(r) = rival {
                (
                    "undecidable",
                    None,
                    format!("{} and {} explain the data about equally well", top.effect, r.effect),
                )
            } else {
                ("identified", Some(top.effect.clone()), format!("{} is supported", top.effect))
            }
        }
    };
    Which {
        verdict: verdict.to_owned(),
        effect,
        explanation,
        baseline_score: base_score,
        baseline_p,
        candidates,
        settings: settings.clone(),
    }
}

/// The prior range of a recalibration move: ±30 % of the calibrated value, or ±10 steps when
/// the value is 0.
pub fn recalibration_prior(b: &super::catalog::Baseline) -> [f64; 2] {
    let half = if b.value != 0.0 { 0.3 * b.value.abs() } else { 10.0 * b.step.abs() };
    [-half, half]
}

/// The cosine between `v` and its least-squares projection on the span of `basis`, and the
/// residual v − projection.
fn project(v: &[f64], basis: &[Vec<f64>]) -> (f64, Vec<f64>) {
    if basis.is_empty() {
        return (0.0, v.to_vec());
    }
    let n = v.len();
    let a = nalgebra::DMatrix::from_fn(n, basis.len(), |r, c| basis[c][r]);
    let b = nalgebra::DVector::from_column_slice(v);
    let svd = a.clone().svd(true, true);
    let x = svd.solve(&b, 1e-12).unwrap_or_else(|_| nalgebra::DVector::zeros(basis.len()));
    let p = &a * x;
    let residual: Vec<f64> = (0..n).map(|i| v[i] - p[i]).collect();
    (cosine(v, p.as_slice()).abs(), residual)
}
