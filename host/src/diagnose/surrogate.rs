//! The surrogate of the simulator over (conditions × effect strength), built from a design of
//! experiments so a diagnosis costs tens of simulations: the conditions on a 3-level full
//! factorial over the catalog's ranges (`crate::doe::Design`), each effect's strength at five
//! levels (or its catalog `levels`) over its prior (plus 0, the baseline). For each effect and
//! response the change Δ(c, s) = S(c, s) − S(c, 0) is fitted by least squares (`crate::doe::ResponseSurface`) with
//! every monomial of degree ≤ 3 whose power of each condition is ≤ 2 (falling back to the
//! full quadratic when the design cannot estimate it), and predicted as
//! Δ̂(c, s) − Δ̂(c, 0), so a strength of zero is exactly the baseline. Its numerical
//! uncertainty is the leave-one-out (PRESS) root-mean-square error of the fit, growing with
//! |s| as cv_rmse·|s|/max|prior|. With [`SurrogateKind::Gp`] the change is a Gaussian process
//! instead ([`super::gp`], Matérn 5/2 with per-factor length scales fitted by maximum marginal
//! likelihood), predicted as the posterior of f(c, s) − f(c, 0) with its own variance (small
//! near the design, growing between and beyond it). The baseline
//! itself is fitted over the conditions (quadratic) for the gradients of the input
//! uncertainty; the runs at each calibrated parameter's step give its sensitivity signature.

use super::catalog::{Catalog, Point};
use super::error::DiagnoseError;
use super::gp::{GaussianProcess, Kernel};
use super::simulator::Simulator;
use crate::doe::{Dataset, Design, DoeError, Factor, ModelOrder, ResponseSurface, SumOfSquares, Term};

/// Which surrogate the effects' changes Δ get.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, clap::ValueEnum)]
#[serde(rename_all = "kebab-case")]
pub enum SurrogateKind {
    /// Least-squares response surfaces (the default).
    #[default]
    Rsm,
    /// Gaussian processes, Matérn 5/2 kernel.
    Gp,
    /// Gaussian processes, squared-exponential kernel.
    GpSe,
}

/// One fitted change Δ of one response under one effect.
#[derive(Clone, Debug)]
pub struct DeltaFit {
    /// The response-surface fit, or `None` when the change is zero at every design point (or
    /// a Gaussian process holds the fit).
    pub surface: Option<ResponseSurface>,
    /// The Gaussian-process fit ([`SurrogateKind::Gp`]).
    pub gp: Option<GaussianProcess>,
    /// The leave-one-out root-mean-square error \[response unit\].
    pub cv_rmse: f64,
    /// The largest |Δ| over the design \[response unit\].
    pub max_change: f64,
}

/// The surrogate of one effect.
#[derive(Clone, Debug)]
pub struct EffectSurrogate {
    /// One fit per catalog response.
    pub fits: Vec<DeltaFit>,
    /// The strength levels run, zero first.
    pub levels: Vec<f64>,
    /// The real change at the strongest level, per design condition point, per response.
    pub signature: Vec<Vec<f64>>,
}

/// The change of one response when a calibrated parameter moves: linear in the move δ,
/// δ/step · f(c), f fitted (quadratic) over the design conditions to the runs at `step`.
#[derive(Clone, Debug)]
pub struct RecalibrationFit {
    /// The fit of the change at one step, or `None` when it is zero (or constant) everywhere.
    pub surface: Option<ResponseSurface>,
    /// The constant change when the fit is `None`.
    pub constant: f64,
    /// The leave-one-out RMS error of the fit, at one step.
    pub cv_rmse: f64,
    /// The parameter's step.
    pub step: f64,
}

impl RecalibrationFit {
    /// The change at conditions `c` for a move `delta` of the parameter.
    pub fn predict(&self, c: &[f64], delta: f64) -> f64 {
        let at_step = match &self.surface {
            Some(f) => f.predict(c).unwrap_or(f64::NAN),
            None => self.constant,
        };
        delta / self.step * at_step
    }
}

/// The surrogates of a catalog.
#[derive(Clone, Debug)]
pub struct Surrogates {
    /// The design's condition points (natural units).
    pub conditions: Vec<Vec<f64>>,
    /// The baseline responses at them.
    pub baseline: Vec<Vec<f64>>,
    /// The baseline fits over the conditions, per response (`None` when constant).
    pub baseline_fits: Vec<Option<ResponseSurface>>,
    /// One per effect, catalog order.
    pub effects: Vec<EffectSurrogate>,
    /// Per calibrated parameter: the change of each response at each design condition point
    /// when the parameter moves by its step.
    pub sensitivities: Vec<Vec<Vec<f64>>>,
    /// Per calibrated parameter, per response: the recalibration surrogate.
    pub recalibrations: Vec<Vec<RecalibrationFit>>,
    /// Simulator points evaluated for the design.
    pub points: usize,
}

fn fit_delta(
    catalog: &Catalog,
    kind: SurrogateKind,
    e: usize,
    r: usize,
    x: &[Vec<f64>],
    y: &[f64],
) -> Result<DeltaFit, DiagnoseError> {
    let max_change = y.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    let effect = &catalog.effects[e];
    let response = &catalog.responses[r].name;
    if max_change == 0.0 {
        return Ok(DeltaFit { surface: None, gp: None, cv_rmse: 0.0, max_change });
    }
    if kind != SurrogateKind::Rsm {
        let kernel = if kind == SurrogateKind::Gp { Kernel::Matern52 } else { Kernel::SquaredExponential };
        let mut ranges: Vec<[f64; 2]> = catalog.conditions.iter().map(|c| c.range).collect();
        ranges.push(effect.prior);
        let gp = GaussianProcess::fit(kernel, x, y, &ranges).map_err(|er| DiagnoseError::Surrogate {
            effect: effect.name.clone(),
            response: response.clone(),
            message: er.to_string(),
        })?;
        let loo = gp.loo_residuals();
        let cv_rmse = (loo.iter().map(|v| v * v).sum::<f64>() / loo.len() as f64).sqrt();
        return Ok(DeltaFit { surface: None, gp: Some(gp), cv_rmse, max_change });
    }
    let mut names = catalog.condition_names();
    names.push(format!("{}_strength", effect.name));
    let mut factors: Vec<Factor> = Vec::new();
    for c in &catalog.conditions {
        factors.push(Factor::new(c.name.clone(), c.range[0], c.range[1]).map_err(|er| surr(e, r, catalog, er))?);
    }
    factors.push(
        Factor::new(names[names.len() - 1].clone(), effect.prior[0], effect.prior[1])
            .map_err(|er| surr(e, r, catalog, er))?,
    );
    let data = Dataset::new(names, x.to_vec(), response.clone(), y.to_vec()).map_err(|er| surr(e, r, catalog, er))?;
    let k = factors.len();
    let mut terms = Vec::new();
    for code in 0..4usize.pow(k as u32) {
        let powers: Vec<u32> = (0..k).map(|i| (code / 4usize.pow(i as u32) % 4) as u32).collect();
        let degree: u32 = powers.iter().sum();
        if (1..=3).contains(&degree) && powers[..k - 1].iter().all(|&p| p <= 2) {
            terms.push(Term::from_powers(powers));
        }
    }
    terms.sort_by_key(|t| (t.degree(), t.powers().iter().rev().cloned().collect::<Vec<_>>()));
    let surface = match ResponseSurface::fit(&data, &factors, &terms, SumOfSquares::Partial) {
        Ok(s) => s,
        Err(DoeError::TooFewRuns { .. } | DoeError::AliasedTerm { .. }) => {
            ResponseSurface::fit_order(&data, &factors, ModelOrder::Quadratic, SumOfSquares::Partial)
                .map_err(|er| surr(e, r, catalog, er))?
        }
        Err(DoeError::ConstantResponse { .. }) => {
            return Ok(DeltaFit { surface: None, gp: None, cv_rmse: 0.0, max_change })
        }
        Err(er) => return Err(surr(e, r, catalog, er)),
    };
    let n = y.len() as f64;
    let cv_rmse = match surface.statistics().press {
        Some(p) => (p / n).sqrt(),
        None => (surface.residuals().iter().map(|v| v * v).sum::<f64>() / n).sqrt(),
    };
    Ok(DeltaFit { surface: Some(surface), gp: None, cv_rmse, max_change })
}

fn surr(e: usize, r: usize, catalog: &Catalog, er: DoeError) -> DiagnoseError {
    DiagnoseError::Surrogate {
        effect: catalog.effects[e].name.clone(),
        response: catalog.responses[r].name.clone(),
        message: er.to_string(),
    }
}

impl DeltaFit {
    /// Δ̂(c, s) − Δ̂(c, 0).
    pub fn predict(&self, conditions: &[f64], s: f64) -> f64 {
        if let Some(gp) = &self.gp {
            return self.gp_difference(gp, conditions, s).0;
        }
        match &self.surface {
            None => 0.0,
            Some(f) => {
                let mut a = conditions.to_vec();
                a.push(s);
                let mut b = conditions.to_vec();
                b.push(0.0);
                f.predict(&a).unwrap_or(f64::NAN) - f.predict(&b).unwrap_or(f64::NAN)
            }
        }
    }
}

impl DeltaFit {
    fn gp_difference(&self, gp: &GaussianProcess, conditions: &[f64], s: f64) -> (f64, f64) {
        let mut a = conditions.to_vec();
        a.push(s);
        let mut b = conditions.to_vec();
        b.push(0.0);
        gp.predict_difference(&a, &b)
    }

    /// The variance of the surrogate's Δ̂(c, s) − Δ̂(c, 0) [response unit²]: a response
    /// surface's (cv_rmse·|s|/top)², `top` the largest |strength| of the prior; a Gaussian
    /// process's posterior variance of the difference.
    pub fn variance(&self, conditions: &[f64], s: f64, top: f64) -> f64 {
        match &self.gp {
            Some(gp) => self.gp_difference(gp, conditions, s).1,
            None => {
                let u = self.cv_rmse * s.abs() / top;
                u * u
            }
        }
    }
}

impl Surrogates {
    /// Runs the design on the simulator and fits every surrogate (response surfaces).
    pub fn build(sim: &dyn Simulator) -> Result<Self, DiagnoseError> {
        Self::build_with(sim, SurrogateKind::Rsm)
    }

    /// Runs the design on the simulator and fits every surrogate, the effects' changes with
    /// `kind`.
    pub fn build_with(sim: &dyn Simulator, kind: SurrogateKind) -> Result<Self, DiagnoseError> {
        let catalog = sim.catalog();
        let factors: Vec<Factor> = catalog
            .conditions
            .iter()
            .map(|c| Factor::new(c.name.clone(), c.range[0], c.range[1]))
            .collect::<Result<_, _>>()
            .map_err(|e| DiagnoseError::Arguments(e.to_string()))?;
        let design = Design::full_factorial(factors.clone(), &vec![3; factors.len()])
            .map_err(|e| DiagnoseError::Arguments(e.to_string()))?;
        let conditions = design.runs();
        let nc = conditions.len();
        let mut points: Vec<Point> = conditions.iter().map(|c| catalog.point(c.clone())).collect();
        let mut levels_of = Vec::new();
        for (e, effect) in catalog.effects.iter().enumerate() {
            let levels = effect.design_levels();
            for &s in &levels {
                for c in &conditions {
                    let mut p = catalog.point(c.clone());
                    p.strengths[e] = s;
                    points.push(p);
                }
            }
            levels_of.push(levels);
        }
        for (b, base) in catalog.baseline.iter().enumerate() {
            for c in &conditions {
                let mut p = catalog.point(c.clone());
                p.baseline[b] = base.step;
                points.push(p);
            }
        }
        let values = sim.evaluate(&points)?;
        let baseline: Vec<Vec<f64>> = values[..nc].to_vec();
        let nr = catalog.responses.len();
        let mut at = nc;
        let mut effects = Vec::new();
        for (e, levels) in levels_of.into_iter().enumerate() {
            let mut x = Vec::new();
            let mut ys = vec![Vec::new(); nr];
            for c in &conditions {
                let mut row = c.clone();
                row.push(0.0);
                x.push(row);
                for y in ys.iter_mut() {
                    y.push(0.0);
                }
            }
            let mut strongest = vec![vec![0.0; nr]; nc];
            let top = levels.iter().copied().fold(0.0f64, |a, v| if v.abs() > a.abs() { v } else { a });
            for &s in &levels {
                for (i, c) in conditions.iter().enumerate() {
                    let mut row = c.clone();
                    row.push(s);
                    x.push(row);
                    for r in 0..nr {
                        let d = values[at][r] - baseline[i][r];
                        ys[r].push(d);
                        if s == top {
                            strongest[i][r] = d;
                        }
                    }
                    at += 1;
                }
            }
            let fits = (0..nr).map(|r| fit_delta(catalog, kind, e, r, &x, &ys[r])).collect::<Result<Vec<_>, _>>()?;
            let mut all = vec![0.0];
            all.extend(levels);
            effects.push(EffectSurrogate { fits, levels: all, signature: strongest });
        }
        let mut sensitivities = Vec::new();
        for _ in &catalog.baseline {
            let s: Vec<Vec<f64>> =
                (0..nc).map(|i| (0..nr).map(|r| values[at + i][r] - baseline[i][r]).collect()).collect();
            at += nc;
            sensitivities.push(s);
        }
        let fit_over = |y: Vec<f64>, name: &str| -> (Option<ResponseSurface>, f64) {
            let n = y.len() as f64;
            let mean = y.iter().sum::<f64>() / n;
            match Dataset::new(catalog.condition_names(), conditions.clone(), name.to_owned(), y.clone())
                .and_then(|d| ResponseSurface::fit_order(&d, &factors, ModelOrder::Quadratic, SumOfSquares::Partial))
            {
                Ok(f) => {
                    let cv = match f.statistics().press {
                        Some(p) => (p / n).sqrt(),
                        None => (f.residuals().iter().map(|v| v * v).sum::<f64>() / n).sqrt(),
                    };
                    (Some(f), cv)
                }
                Err(_) => (None, (y.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n).sqrt()),
            }
        };
        let recalibrations = catalog
            .baseline
            .iter()
            .zip(&sensitivities)
            .map(|(b, sens)| {
                (0..nr)
                    .map(|r| {
                        let y: Vec<f64> = sens.iter().map(|row| row[r]).collect();
                        let constant = y.iter().sum::<f64>() / y.len() as f64;
                        let (surface, cv_rmse) = fit_over(y, &catalog.responses[r].name);
                        RecalibrationFit { surface, constant, cv_rmse, step: b.step }
                    })
                    .collect()
            })
            .collect();
        let baseline_fits = (0..nr)
            .map(|r| {
                let y: Vec<f64> = baseline.iter().map(|v| v[r]).collect();
                Dataset::new(catalog.condition_names(), conditions.clone(), catalog.responses[r].name.clone(), y)
                    .and_then(|d| {
                        ResponseSurface::fit_order(&d, &factors, ModelOrder::Quadratic, SumOfSquares::Partial)
                    })
                    .ok()
            })
            .collect();
        Ok(Self { conditions, baseline, baseline_fits, effects, sensitivities, recalibrations, points: points.len() })
    }

    /// The gradient of the baseline response `r` with respect to each condition at `c`
    /// (central differences of the baseline fit, 1 % of each range).
    pub fn baseline_gradient(&self, catalog: &Catalog, r: usize, c: &[f64]) -> Vec<f64> {
        let Some(f) = &self.baseline_fits[r] else { return vec![0.0; c.len()] };
        catalog
            .conditions
            .iter()
            .enumerate()
            .map(|(i, cond)| {
                let h = 0.01 * (cond.range[1] - cond.range[0]);
                let (mut a, mut b) = (c.to_vec(), c.to_vec());
                a[i] += h;
                b[i] -= h;
                (f.predict(&a).unwrap_or(0.0) - f.predict(&b).unwrap_or(0.0)) / (2.0 * h)
            })
            .collect()
    }
}
