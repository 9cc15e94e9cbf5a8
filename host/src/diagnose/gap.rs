//! HOW FAR the gap shrinks, on the held-out trials only (never used to calibrate or select):
//! per response the RMSE and bias of E = S − D and the mean |E|/u_val before (the baseline)
//! and after (the chosen effect at its posterior predictive mean: the mixture over the
//! strength grid); the pooled gap √(mean (E/u_D)²) over trials and responses, the reduction
//! 1 − gap_after/gap_before with a percentile bootstrap interval over held-out trials, and the
//! coverage of the 90 % posterior predictive intervals (mixture of normals over the grid, with
//! u_val and the group variance; quantiles by bisection of the mixture CDF).

use serde::Serialize;

use super::catalog::Catalog;
use super::frame::Frame;
use super::identify::{predict, Candidate};
use super::stats::{percentile, phi, Rng};
use super::surrogate::Surrogates;

/// One response's figures.
#[derive(Clone, Debug, Serialize)]
pub struct ResponseGap {
    /// The response.
    pub response: String,
    /// RMSE before.
    pub rmse_before: f64,
    /// RMSE after.
    pub rmse_after: f64,
    /// Mean E before.
    pub bias_before: f64,
    /// Mean E after.
    pub bias_after: f64,
    /// Mean |E|/u_val before.
    pub ratio_before: f64,
    /// Mean |E|/u_val after.
    pub ratio_after: f64,
}

/// One held-out prediction (for the plot and the record).
#[derive(Clone, Debug, Serialize)]
pub struct HeldPoint {
    /// The trial label.
    pub trial: String,
    /// The response.
    pub response: String,
    /// Measured.
    pub d: f64,
    /// Baseline.
    pub before: f64,
    /// With the effect.
    pub after: f64,
    /// 90 % predictive interval.
    pub interval: [f64; 2],
    /// Measurement uncertainty.
    pub u_d: f64,
}

/// The HOW FAR answer.
#[derive(Clone, Debug, Serialize)]
pub struct HowFar {
    /// The effect added ("none": the baseline).
    pub effect: String,
    /// Held-out trials.
    pub trials: usize,
    /// Pooled gap before.
    pub gap_before: f64,
    /// Pooled gap after.
    pub gap_after: f64,
    /// 1 − gap_after/gap_before.
    pub reduction: f64,
    /// Its 90 % bootstrap interval.
    pub reduction_interval: [f64; 2],
    /// Fraction of held-out values inside their 90 % prediction interval.
    pub coverage90: f64,
    /// Per response.
    pub responses: Vec<ResponseGap>,
    /// Every held-out prediction.
    pub points: Vec<HeldPoint>,
}

/// The 90 % interval of a normal mixture.
fn mixture_interval(parts: &[(f64, f64, f64)]) -> [f64; 2] {
    let cdf = |x: f64| parts.iter().map(|(w, m, v)| w * phi((x - m) / v.sqrt())).sum::<f64>();
    let lo0 = parts.iter().map(|(_, m, v)| m - 10.0 * v.sqrt()).fold(f64::INFINITY, f64::min);
    let hi0 = parts.iter().map(|(_, m, v)| m + 10.0 * v.sqrt()).fold(f64::NEG_INFINITY, f64::max);
    let solve = |p: f64| {
        let (mut a, mut b) = (lo0, hi0);
        for _ in 0..80 {
            let c = 0.5 * (a + b);
            if cdf(c) < p {
                a = c;
            } else {
                b = c;
            }
        }
        0.5 * (a + b)
    };
    [solve(0.05), solve(0.95)]
}

/// The HOW FAR answer for `chosen` (None: the baseline).
pub fn how_far(
    frame: &Frame,
    sur: &Surrogates,
    catalog: &Catalog,
    chosen: Option<&Candidate>,
    bootstrap: usize,
    seed: u64,
) -> HowFar {
    let held = frame.heldout_trials();
    let nr = frame.names.len();
    let effect = chosen.map(|c| c.model);
    let posterior: Vec<(f64, f64)> = chosen.map(|c| c.posterior.clone()).unwrap_or_else(|| vec![(0.0, 1.0)]);
    let mut points = Vec::new();
    // Per held-out trial: squared standardized errors before/after summed over responses.
    let mut per_trial = Vec::new();
    let mut inside = 0usize;
    let mut responses = Vec::new();
    let mut eb = vec![Vec::new(); nr];
    let mut ea = vec![Vec::new(); nr];
    let mut rb = vec![Vec::new(); nr];
    let mut ra = vec![Vec::new(); nr];
    for &i in &held {
        let (mut sb, mut sa) = (0.0, 0.0);
        for j in 0..nr {
            let parts: Vec<(f64, f64, f64)> = posterior
                .iter()
                .filter(|(_, w)| *w > 1e-12)
                .map(|&(s, w)| {
                    let (m, v) = predict(frame, sur, effect, catalog, s, i, j);
                    (w, m, v + frame.tau2[j])
                })
                .collect();
            let wsum: f64 = parts.iter().map(|p| p.0).sum();
            let parts: Vec<(f64, f64, f64)> = parts.into_iter().map(|(w, m, v)| (w / wsum, m, v)).collect();
            let after = parts.iter().map(|(w, m, _)| w * m).sum::<f64>();
            let before = frame.s[i][j];
            let d = frame.d[i][j];
            let u_val = (frame.var(i, j) + frame.tau2[j]).sqrt();
            let interval = mixture_interval(&parts);
            if d >= interval[0] && d <= interval[1] {
                inside += 1;
            }
            let ud = frame.u_d[i][j];
            sb += ((before - d) / ud).powi(2);
            sa += ((after - d) / ud).powi(2);
            eb[j].push(before - d);
            ea[j].push(after - d);
            rb[j].push((before - d).abs() / u_val);
            ra[j].push((after - d).abs() / u_val);
            points.push(HeldPoint {
                trial: frame.labels[i].clone(),
                response: frame.names[j].clone(),
                d,
                before,
                after,
                interval,
                u_d: ud,
            });
        }
        per_trial.push((sb, sa));
    }
    let mean = |v: &[f64]| if v.is_empty() { f64::NAN } else { v.iter().sum::<f64>() / v.len() as f64 };
    let rms = |v: &[f64]| mean(&v.iter().map(|x| x * x).collect::<Vec<_>>()).sqrt();
    for j in 0..nr {
        responses.push(ResponseGap {
            response: frame.names[j].clone(),
            rmse_before: rms(&eb[j]),
            rmse_after: rms(&ea[j]),
            bias_before: mean(&eb[j]),
            bias_after: mean(&ea[j]),
            ratio_before: mean(&rb[j]),
            ratio_after: mean(&ra[j]),
        });
    }
    let gap = |rows: &[(f64, f64)], k: usize| {
        let s: f64 = rows.iter().map(|r| if k == 0 { r.0 } else { r.1 }).sum();
        (s / (rows.len() * nr).max(1) as f64).sqrt()
    };
    let (gb, ga) = (gap(&per_trial, 0), gap(&per_trial, 1));
    let reduction = if gb > 0.0 { 1.0 - ga / gb } else { 0.0 };
    let mut rng = Rng::new(seed ^ 0x484f_5746_4152_0000);
    let mut boot = Vec::with_capacity(bootstrap);
    if !per_trial.is_empty() {
        for _ in 0..bootstrap {
            let sample: Vec<(f64, f64)> = (0..per_trial.len()).map(|_| per_trial[rng.below(per_trial.len())]).collect();
            let (b, a) = (gap(&sample, 0), gap(&sample, 1));
            if b > 0.0 {
                boot.push(1.0 - a / b);
            }
        }
    }
    HowFar {
        effect: chosen.map(|c| c.effect.clone()).unwrap_or_else(|| "none".into()),
        trials: held.len(),
        gap_before: gb,
        gap_after: ga,
        reduction,
        reduction_interval: [percentile(&boot, 0.05), percentile(&boot, 0.95)],
        coverage90: inside as f64 / points.len().max(1) as f64,
        responses,
        points,
    }
}
