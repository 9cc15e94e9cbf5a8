//! The data frame of a diagnosis: the measured trials with their held-out mark, the baseline
//! simulation S at each trial's conditions (real runs), and the parts of the validation
//! uncertainty of ASME V&V 20-2009: u_num (the change of S when the step parameter is refined,
//! `[numerical]`), u_input (the conditions' standard uncertainties through the baseline's
//! gradient, first order) and u_D (the measurement's), plus the between-group (site) variance
//! τ² of each response, estimated by moments from the calibration trials' baseline residuals
//! after removing each condition's mean (so a missing effect, the same at a condition for every group, does not
//! enter it).

use super::catalog::Point;
use super::error::DiagnoseError;
use super::holdout::Holdout;
use super::measured::{condition_groups, Measured};
use super::simulator::Simulator;
use super::surrogate::Surrogates;

/// The prepared data.
#[derive(Clone, Debug)]
pub struct Frame {
    /// The measured responses' names.
    pub names: Vec<String>,
    /// Their catalog indices.
    pub index: Vec<usize>,
    /// Conditions per trial.
    pub conditions: Vec<Vec<f64>>,
    /// Measured values per trial and response.
    pub d: Vec<Vec<f64>>,
    /// Measurement uncertainties per trial and response.
    pub u_d: Vec<Vec<f64>>,
    /// Baseline simulation per trial and response.
    pub s: Vec<Vec<f64>>,
    /// Numerical uncertainty per trial and response.
    pub u_num: Vec<Vec<f64>>,
    /// Input uncertainty per trial and response.
    pub u_input: Vec<Vec<f64>>,
    /// Group index per trial.
    pub group: Vec<usize>,
    /// The group labels.
    pub group_names: Vec<String>,
    /// Between-group variance per response.
    pub tau2: Vec<f64>,
    /// Whether each trial is held out.
    pub heldout: Vec<bool>,
    /// The trials of each distinct condition, in order of first appearance.
    pub condition_groups: Vec<Vec<usize>>,
    /// The trial labels.
    pub labels: Vec<String>,
}

impl Frame {
    /// Runs the baseline at every measured condition and assembles the frame.
    pub fn build(
        sim: &dyn Simulator,
        surrogates: &Surrogates,
        measured: &Measured,
        holdout: Option<&Holdout>,
    ) -> Result<Self, DiagnoseError> {
        let catalog = sim.catalog();
        let trials = &measured.trials;
        let cgroups = condition_groups(trials);
        let mut points: Vec<Point> = cgroups.iter().map(|g| catalog.point(trials[g[0]].conditions.clone())).collect();
        if catalog.numerical.is_some() {
            let refined: Vec<Point> = points.iter().map(|p| Point { refined: true, ..p.clone() }).collect();
            points.extend(refined);
        }
        let values = sim.evaluate(&points)?;
        let ng = cgroups.len();
        let nr = measured.responses.len();
        let index = measured.response_index.clone();
        let n = trials.len();
        let (mut s, mut u_num, mut u_input) = (vec![vec![0.0; nr]; n], vec![vec![0.0; nr]; n], vec![vec![0.0; nr]; n]);
        for (g, members) in cgroups.iter().enumerate() {
            for &i in members {
                for (j, &r) in index.iter().enumerate() {
                    s[i][j] = values[g][r];
                    if catalog.numerical.is_some() {
                        u_num[i][j] = (values[ng + g][r] - values[g][r]).abs();
                    }
                    let grad = surrogates.baseline_gradient(catalog, r, &trials[i].conditions);
                    u_input[i][j] = grad
                        .iter()
                        .zip(&catalog.conditions)
                        .map(|(gr, c)| (gr * c.uncertainty).powi(2))
                        .sum::<f64>()
                        .sqrt();
                }
            }
        }
        let group_names = measured.groups();
        let group: Vec<usize> =
            trials.iter().map(|t| group_names.iter().position(|g| *g == t.group).unwrap_or(0)).collect();
        let d: Vec<Vec<f64>> = trials.iter().map(|t| t.values.clone()).collect();
        let u_d: Vec<Vec<f64>> = trials.iter().map(|t| t.std.clone()).collect();
        let heldout: Vec<bool> = trials.iter().map(|t| holdout.is_some_and(|h| h.holds(t))).collect();
        let mut tau2 = vec![0.0; nr];
        let gcount = group_names.len();
        if gcount > 1 {
            for j in 0..nr {
                // Residuals about each condition's mean, averaged per group.
                let mut sum = vec![0.0; gcount];
                let mut cnt = vec![0usize; gcount];
                let mut within = 0.0;
                let mut within_n = 0usize;
                for members in &cgroups {
                    // Calibration trials only: nothing held out enters the calibration.
                    let members: Vec<usize> = members.iter().copied().filter(|&i| !heldout[i]).collect();
                    if members.len() < 2 {
                        continue;
                    }
                    let m = members.iter().map(|&i| d[i][j] - s[i][j]).sum::<f64>() / members.len() as f64;
                    for &i in &members {
                        sum[group[i]] += d[i][j] - s[i][j] - m;
                        cnt[group[i]] += 1;
                        within += u_d[i][j].powi(2);
                        within_n += 1;
                    }
                }
                let used: Vec<usize> = (0..gcount).filter(|&g| cnt[g] > 0).collect();
                if used.len() > 1 && within_n > 0 {
                    let means: Vec<f64> = used.iter().map(|&g| sum[g] / cnt[g] as f64).collect();
                    let mm = means.iter().sum::<f64>() / means.len() as f64;
                    let between = means.iter().map(|v| (v - mm).powi(2)).sum::<f64>() / (means.len() - 1) as f64;
                    let per = used.iter().map(|&g| cnt[g] as f64).sum::<f64>() / used.len() as f64;
                    tau2[j] = (between - within / within_n as f64 / per).max(0.0);
                }
            }
        }
        Ok(Self {
            names: measured.responses.clone(),
            index,
            conditions: trials.iter().map(|t| t.conditions.clone()).collect(),
            d,
            u_d,
            s,
            u_num,
            u_input,
            group,
            group_names,
            tau2,
            heldout,
            condition_groups: cgroups,
            labels: trials.iter().map(|t| t.label.clone()).collect(),
        })
    }

    /// The variance of trial i, response j before any surrogate: u_D² + u_num² + u_input².
    pub fn var(&self, i: usize, j: usize) -> f64 {
        self.u_d[i][j].powi(2) + self.u_num[i][j].powi(2) + self.u_input[i][j].powi(2)
    }

    /// The calibration trials.
    pub fn calibration(&self) -> Vec<usize> {
        (0..self.d.len()).filter(|&i| !self.heldout[i]).collect()
    }

    /// The held-out trials.
    pub fn heldout_trials(&self) -> Vec<usize> {
        (0..self.d.len()).filter(|&i| self.heldout[i]).collect()
    }
}

/// ln N(r; 0, Σ) with Σ = diag(v) + τ² per group (the rows of one group share an offset):
/// per group, by the Sherman–Morrison formula, −½(Σr²/v − τ²(Σr/v)²/(1 + τ²Σ1/v)) −
/// ½(Σ ln 2πv + ln(1 + τ²Σ1/v)). Also returns the Mahalanobis distance² (first) for a χ² test.
pub fn block_loglik(r: &[f64], v: &[f64], group: &[usize], tau2: f64) -> (f64, f64) {
    let ng = group.iter().copied().max().map_or(0, |g| g + 1);
    let (mut a, mut b, mut c, mut lnv) = (vec![0.0; ng], vec![0.0; ng], vec![0.0; ng], 0.0);
    for ((&ri, &vi), &g) in r.iter().zip(v).zip(group) {
        a[g] += ri * ri / vi;
        b[g] += ri / vi;
        c[g] += 1.0 / vi;
        lnv += (2.0 * std::f64::consts::PI * vi).ln();
    }
    let (mut maha, mut lndet) = (0.0, lnv);
    for g in 0..ng {
        if c[g] == 0.0 {
            continue;
        }
        let den = 1.0 + tau2 * c[g];
        maha += a[g] - tau2 * b[g] * b[g] / den;
        lndet += den.ln();
    }
    (maha, -0.5 * (maha + lndet))
}
