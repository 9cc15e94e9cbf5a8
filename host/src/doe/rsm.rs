//! Least-squares polynomial response surfaces (linear, 2FI, full quadratic or any term list)
//! fitted in coded units by Householder QR, with the ANOVA table of Design-Expert: the model,
//! each term (partial, "Type III", sums of squares by default, or sequential), the residual
//! split into lack of fit and pure error (from replicated runs), the corrected total, each with
//! SS, df, MS, F and p (Fisher–Snedecor); fit statistics (std. dev., CV %, R², adjusted R²,
//! predicted R² from PRESS, adequate precision); backward elimination by p-value with optional
//! hierarchy; coefficients in coded and natural units; and confidence and prediction intervals
//! (Student t). Method: Montgomery, *Design and Analysis of Experiments*, ch. 10–11; Myers,
//! Montgomery & Anderson-Cook, *Response Surface Methodology*, ch. 2–3.

use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};
use statrs::distribution::{ContinuousCDF, FisherSnedecor, StudentsT};

use super::design::Factor;
use super::error::DoeError;
use super::table::Dataset;
use super::terms::{coded_to_natural, ModelOrder, Term};

/// Which sums of squares the ANOVA gives each term.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum SumOfSquares {
    /// Partial ("Type III"): the increase of the residual SS when the term alone is dropped
    /// from the model, β²/[(XᵀX)⁻¹]ⱼⱼ. Design-Expert's default; reproduces the seed tables.
    #[default]
    Partial,
    /// Sequential ("Type I"): the reduction of the residual SS when the term is added after the
    /// terms before it. They add up to the model SS; they depend on the term order.
    Sequential,
}

/// One row of an ANOVA table.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct AnovaRow {
    /// `Model`, a term name, `Residual`, `Lack of Fit`, `Pure Error` or `Cor Total`.
    pub source: String,
    /// Sum of squares.
    pub sum_of_squares: f64,
    /// Degrees of freedom.
    pub df: usize,
    /// Mean square SS/df (absent for the total).
    pub mean_square: Option<f64>,
    /// F value (model, terms: MS/MS_residual; lack of fit: MS/MS_pure error).
    pub f_value: Option<f64>,
    /// p value: upper tail of the F distribution.
    pub p_value: Option<f64>,
}

impl AnovaRow {
    fn plain(source: &str, ss: f64, df: usize, with_ms: bool) -> Self {
        Self {
            source: source.to_string(),
            sum_of_squares: ss,
            df,
            mean_square: (with_ms && df > 0).then(|| ss / df as f64),
            f_value: None,
            p_value: None,
        }
    }

    fn tested(source: &str, ss: f64, df: usize, denominator_ms: f64, denominator_df: usize) -> Self {
        let mut row = Self::plain(source, ss, df, true);
        if let (Some(ms), true) = (row.mean_square, denominator_ms > 0.0 && denominator_df > 0) {
            let f = ms / denominator_ms;
            row.f_value = Some(f);
            row.p_value = f_upper_tail(f, df, denominator_df);
        }
        row
    }
}

fn f_upper_tail(f: f64, df1: usize, df2: usize) -> Option<f64> {
    let dist = FisherSnedecor::new(df1 as f64, df2 as f64).ok()?;
    Some(dist.sf(f.max(0.0)))
}

fn t_quantile(prob: f64, df: usize) -> f64 {
    StudentsT::new(0.0, 1.0, df as f64).map(|t| t.inverse_cdf(prob)).unwrap_or(f64::NAN)
}

/// The ANOVA table of a fitted response surface.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Anova {
    /// How the term rows were computed.
    pub sum_of_squares_type: SumOfSquares,
    /// The model: regression SS corrected for the mean, df = terms − 1.
    pub model: AnovaRow,
    /// One row per term (intercept excluded), in model order.
    pub terms: Vec<AnovaRow>,
    /// Residual SS, df = runs − terms.
    pub residual: AnovaRow,
    /// Lack of fit (residual minus pure error), when there are replicates and df left for it.
    pub lack_of_fit: Option<AnovaRow>,
    /// Pure error from runs with identical factor settings, when there are replicates.
    pub pure_error: Option<AnovaRow>,
    /// Total SS corrected for the mean, df = runs − 1.
    pub cor_total: AnovaRow,
}

impl Anova {
    /// The row of a term, by its name (`H`, `H*V`, `H^2`).
    pub fn term(&self, name: &str) -> Option<&AnovaRow> {
        self.terms.iter().find(|r| r.source == name)
    }

    /// All rows in printing order.
    pub fn rows(&self) -> Vec<&AnovaRow> {
        let mut rows = vec![&self.model];
        rows.extend(&self.terms);
        rows.push(&self.residual);
        rows.extend(self.lack_of_fit.as_ref());
        rows.extend(self.pure_error.as_ref());
        rows.push(&self.cor_total);
        rows
    }
}

/// Summary statistics of a fit, as Design-Expert prints them under the ANOVA.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FitStatistics {
    /// Number of runs.
    pub runs: usize,
    /// Number of coefficients, intercept included.
    pub terms: usize,
    /// √MS_residual.
    pub std_dev: f64,
    /// Mean of the response.
    pub mean: f64,
    /// 100·std. dev./mean (absent when the mean is 0).
    pub cv_percent: Option<f64>,
    /// 1 − SS_residual/SS_total.
    pub r_squared: f64,
    /// 1 − MS_residual/(SS_total/(n − 1)).
    pub adj_r_squared: f64,
    /// Σ (eᵢ/(1 − hᵢᵢ))² (absent when a run has leverage 1).
    pub press: Option<f64>,
    /// 1 − PRESS/SS_total.
    pub pred_r_squared: Option<f64>,
    /// (max ŷ − min ŷ)/√(p·MS_residual/n) over the design points; above 4 is adequate.
    pub adeq_precision: Option<f64>,
}

/// A coefficient in coded units with its standard error, 95 % confidence interval and variance
/// inflation factor.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Coefficient {
    /// Term name.
    pub term: String,
    /// Estimate (coded units).
    pub estimate: f64,
    /// Standard error √(MS_residual·[(XᵀX)⁻¹]ⱼⱼ).
    pub std_error: f64,
    /// Lower end of the 95 % confidence interval.
    pub ci_low: f64,
    /// Upper end of the 95 % confidence interval.
    pub ci_high: f64,
    /// Variance inflation factor (absent for the intercept).
    pub vif: Option<f64>,
}

/// A coefficient of the same surface written in natural (actual) units.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct NaturalCoefficient {
    /// Term name.
    pub term: String,
    /// Coefficient in natural units.
    pub value: f64,
}

/// A prediction with its confidence interval (for the mean) and prediction interval (for one
/// new observation).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Prediction {
    /// Predicted mean ŷ.
    pub mean: f64,
    /// Standard error of the mean √(MS_residual·x₀ᵀ(XᵀX)⁻¹x₀).
    pub std_error_mean: f64,
    /// Confidence level used for both intervals, e.g. 0.95.
    pub level: f64,
    /// Confidence interval of the mean.
    pub ci: (f64, f64),
    /// Prediction interval of one new observation.
    pub pi: (f64, f64),
}

/// A term dropped by backward elimination, with its p value when it was dropped.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct EliminatedTerm {
    /// Term name.
    pub term: String,
    /// Its partial-SS p value in the model it was dropped from.
    pub p_value: f64,
}

/// A fitted polynomial response surface.
#[derive(Clone, Debug)]
pub struct ResponseSurface {
    data: Dataset,
    factors: Vec<Factor>,
    terms: Vec<Term>,
    model: String,
    ss_type: SumOfSquares,
    coef: Vec<f64>,
    /// (XᵀX)⁻¹ in coded units.
    cov: DMatrix<f64>,
    coded: Vec<Vec<f64>>,
    fitted: Vec<f64>,
    leverage: Vec<f64>,
    mse: f64,
    df_residual: usize,
    anova: Anova,
    stats: FitStatistics,
}

impl ResponseSurface {
    /// Fits one of the standard models.
    pub fn fit_order(
        data: &Dataset,
        factors: &[Factor],
        order: ModelOrder,
        ss: SumOfSquares,
    ) -> Result<Self, DoeError> {
        let terms = order.terms(data.factor_names.len());
        Self::fit_labelled(data, factors, &terms, order.label(), ss)
    }

    /// Fits the terms named (`H`, `HV` or `H*V`, `H^2`); the intercept is always included.
    pub fn fit_named(data: &Dataset, factors: &[Factor], terms: &[&str], ss: SumOfSquares) -> Result<Self, DoeError> {
        let parsed = terms.iter().map(|t| Term::parse(t, &data.factor_names)).collect::<Result<Vec<_>, _>>()?;
        Self::fit_labelled(data, factors, &parsed, "custom", ss)
    }

    /// Fits the given terms (the intercept is added first if absent, repeats are dropped).
    /// `factors` gives the coding of each data column (same order and names); ANOVA and natural
    /// coefficients do not depend on it, the coded coefficients do.
    pub fn fit(data: &Dataset, factors: &[Factor], terms: &[Term], ss: SumOfSquares) -> Result<Self, DoeError> {
        Self::fit_labelled(data, factors, terms, "custom", ss)
    }

    fn fit_labelled(
        data: &Dataset,
        factors: &[Factor],
        terms: &[Term],
        model: &str,
        ss: SumOfSquares,
    ) -> Result<Self, DoeError> {
        let k = data.factor_names.len();
        let response = data.response_name.clone();
        if factors.len() != k {
            return Err(DoeError::DimensionMismatch {
                context: format!("coding of `{response}`"),
                expected: k,
                got: factors.len(),
            });
        }
        for (f, n) in factors.iter().zip(&data.factor_names) {
            f.validate()?;
            if &f.name != n {
                return Err(DoeError::InvalidFactor {
                    factor: f.name.clone(),
                    problem: format!("coding given for `{}` but the data column is `{n}`", f.name),
                });
            }
        }
        let mut list = vec![Term::intercept(k)];
        for t in terms {
            if t.powers().len() != k {
                return Err(DoeError::InvalidTerm {
                    term: format!("{:?}", t.powers()),
                    problem: format!("has {} powers for {k} factors", t.powers().len()),
                });
            }
            if !list.contains(t) {
                list.push(t.clone());
            }
        }
        let n = data.len();
        let p = list.len();
        if p < 2 {
            return Err(DoeError::InvalidTerm {
                term: "Intercept".into(),
                problem: "the model needs at least one term besides the intercept".into(),
            });
        }
        if n < p + 1 {
            return Err(DoeError::TooFewRuns { response, model: model.to_string(), terms: p, needed: p + 1, runs: n });
        }
        let (ymin, ymax) = data.response_range();
        if ymin == ymax {
            return Err(DoeError::ConstantResponse { response, value: ymin });
        }
        let names = &data.factor_names;
        let coded: Vec<Vec<f64>> =
            data.x.iter().map(|run| run.iter().zip(factors).map(|(&z, f)| f.encode(z)).collect()).collect();
        let x = DMatrix::from_fn(n, p, |r, c| list[c].eval(&coded[r]));
        let y = DVector::from_column_slice(&data.y);

        let qr = x.clone().qr();
        let r = qr.r();
        let q = qr.q();
        for j in 0..p {
            let norm = x.column(j).norm();
            if norm == 0.0 || r[(j, j)].abs() <= 1e-10 * norm {
                return Err(DoeError::AliasedTerm { response, term: list[j].name(names) });
            }
        }
        let qty = q.transpose() * &y;
        let coef = r
            .solve_upper_triangular(&qty)
            .ok_or_else(|| DoeError::AliasedTerm { response: response.clone(), term: "?".into() })?;
        let r_inv = r
            .solve_upper_triangular(&DMatrix::identity(p, p))
            .ok_or_else(|| DoeError::AliasedTerm { response: response.clone(), term: "?".into() })?;
        let cov = &r_inv * r_inv.transpose();

        let fitted_v = &x * &coef;
        let fitted: Vec<f64> = fitted_v.iter().copied().collect();
        let resid: Vec<f64> = data.y.iter().zip(&fitted).map(|(a, b)| a - b).collect();
        let leverage: Vec<f64> = (0..n).map(|i| q.row(i).norm_squared()).collect();
        let mean = data.y.iter().sum::<f64>() / n as f64;
        let ss_total: f64 = data.y.iter().map(|v| (v - mean).powi(2)).sum();
        let ss_res: f64 = resid.iter().map(|e| e * e).sum();
        let ss_model = (ss_total - ss_res).max(0.0);
        let df_res = n - p;
        let mse = ss_res / df_res as f64;

        let model_row = AnovaRow::tested("Model", ss_model, p - 1, mse, df_res);
        let term_rows = (1..p)
            .map(|j| {
                let ss_j = match ss {
                    SumOfSquares::Partial => coef[j] * coef[j] / cov[(j, j)],
                    SumOfSquares::Sequential => qty[j] * qty[j],
                };
                AnovaRow::tested(&list[j].name(names), ss_j, 1, mse, df_res)
            })
            .collect();
        let residual = AnovaRow::plain("Residual", ss_res, df_res, true);

        // Pure error: groups of runs with the same coded settings.
        let mut groups: Vec<(usize, Vec<f64>)> = Vec::new();
        for (i, run) in coded.iter().enumerate() {
            match groups
                .iter_mut()
                .find(|(g, _)| coded[*g].iter().zip(run).all(|(a, b)| (a - b).abs() <= 1e-9 * (1.0 + a.abs())))
            {
                Some((_, ys)) => ys.push(data.y[i]),
                None => groups.push((i, vec![data.y[i]])),
            }
        }
        let df_pe = n - groups.len();
        let ss_pe: f64 = groups
            .iter()
            .map(|(_, ys)| {
                let m = ys.iter().sum::<f64>() / ys.len() as f64;
                ys.iter().map(|v| (v - m).powi(2)).sum::<f64>()
            })
            .sum();
        let (lack_of_fit, pure_error) = if df_pe > 0 {
            let pe = AnovaRow::plain("Pure Error", ss_pe, df_pe, true);
            let df_lof = df_res.saturating_sub(df_pe);
            let lof = (df_lof > 0).then(|| {
                AnovaRow::tested("Lack of Fit", (ss_res - ss_pe).max(0.0), df_lof, ss_pe / df_pe as f64, df_pe)
            });
            (lof, Some(pe))
        } else {
            (None, None)
        };
        let cor_total = AnovaRow::plain("Cor Total", ss_total, n - 1, false);
        let anova = Anova {
            sum_of_squares_type: ss,
            model: model_row,
            terms: term_rows,
            residual,
            lack_of_fit,
            pure_error,
            cor_total,
        };

        let std_dev = mse.sqrt();
        let press = if leverage.iter().all(|&h| h < 1.0 - 1e-10) {
            Some(resid.iter().zip(&leverage).map(|(e, h)| (e / (1.0 - h)).powi(2)).sum::<f64>())
        } else {
            None
        };
        let (fmin, fmax) = fitted.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| (a.min(v), b.max(v)));
        let stats = FitStatistics {
            runs: n,
            terms: p,
            std_dev,
            mean,
            cv_percent: (mean != 0.0).then(|| 100.0 * std_dev / mean),
            r_squared: 1.0 - ss_res / ss_total,
            adj_r_squared: 1.0 - mse / (ss_total / (n - 1) as f64),
            press,
            pred_r_squared: press.map(|p| 1.0 - p / ss_total),
            adeq_precision: (mse > 0.0).then(|| (fmax - fmin) / (p as f64 * mse / n as f64).sqrt()),
        };

        Ok(Self {
            data: data.clone(),
            factors: factors.to_vec(),
            terms: list,
            model: model.to_string(),
            ss_type: ss,
            coef: coef.iter().copied().collect(),
            cov,
            coded,
            fitted,
            leverage,
            mse,
            df_residual: df_res,
            anova,
            stats,
        })
    }

    /// The response's name.
    pub fn response(&self) -> &str {
        &self.data.response_name
    }

    /// The data the surface was fitted to.
    pub fn data(&self) -> &Dataset {
        &self.data
    }

    /// The factors with their coding.
    pub fn factors(&self) -> &[Factor] {
        &self.factors
    }

    /// The factor names.
    pub fn factor_names(&self) -> &[String] {
        &self.data.factor_names
    }

    /// The model label ("linear", "2FI", "quadratic", "custom", "reduced quadratic").
    pub fn model(&self) -> &str {
        &self.model
    }

    /// The terms, intercept first.
    pub fn terms(&self) -> &[Term] {
        &self.terms
    }

    /// The term names, intercept first.
    pub fn term_names(&self) -> Vec<String> {
        self.terms.iter().map(|t| t.name(self.factor_names())).collect()
    }

    /// The ANOVA table.
    pub fn anova(&self) -> &Anova {
        &self.anova
    }

    /// The fit statistics.
    pub fn statistics(&self) -> &FitStatistics {
        &self.stats
    }

    /// Residual mean square (the error variance estimate).
    pub fn mean_square_residual(&self) -> f64 {
        self.mse
    }

    /// Residual degrees of freedom.
    pub fn df_residual(&self) -> usize {
        self.df_residual
    }

    /// Fitted values at the runs.
    pub fn fitted(&self) -> &[f64] {
        &self.fitted
    }

    /// Residuals (observed − fitted).
    pub fn residuals(&self) -> Vec<f64> {
        self.data.y.iter().zip(&self.fitted).map(|(a, b)| a - b).collect()
    }

    /// Leverages hᵢᵢ of the runs.
    pub fn leverage(&self) -> &[f64] {
        &self.leverage
    }

    /// The runs in coded units.
    pub fn coded_runs(&self) -> &[Vec<f64>] {
        &self.coded
    }

    /// The coded coefficients with standard errors, 95 % intervals and VIFs.
    pub fn coefficients(&self) -> Vec<Coefficient> {
        let t = t_quantile(0.975, self.df_residual);
        let n = self.coded.len() as f64;
        self.terms
            .iter()
            .enumerate()
            .map(|(j, term)| {
                let se = (self.mse * self.cov[(j, j)]).sqrt();
                let vif = (!term.is_intercept()).then(|| {
                    let col: Vec<f64> = self.coded.iter().map(|x| term.eval(x)).collect();
                    let m = col.iter().sum::<f64>() / n;
                    self.cov[(j, j)] * col.iter().map(|v| (v - m).powi(2)).sum::<f64>()
                });
                Coefficient {
                    term: term.name(self.factor_names()),
                    estimate: self.coef[j],
                    std_error: se,
                    ci_low: self.coef[j] - t * se,
                    ci_high: self.coef[j] + t * se,
                    vif,
                }
            })
            .collect()
    }

    /// A coded coefficient by term name (`Intercept`, `H`, `H*V` or `HV`, `H^2`).
    pub fn coefficient(&self, name: &str) -> Option<f64> {
        let t = Term::parse(name, self.factor_names()).ok()?;
        self.terms.iter().position(|u| *u == t).map(|j| self.coef[j])
    }

    /// The coefficients in natural units (the "final equation in terms of actual factors").
    /// A non-hierarchical model can produce natural terms outside its own; they are listed after.
    pub fn natural_coefficients(&self) -> Vec<NaturalCoefficient> {
        coded_to_natural(&self.terms, &self.coef, &self.factors)
            .into_iter()
            .map(|(t, value)| NaturalCoefficient { term: t.name(self.factor_names()), value })
            .collect()
    }

    /// A natural-unit coefficient by term name.
    pub fn natural_coefficient(&self, name: &str) -> Option<f64> {
        let t = Term::parse(name, self.factor_names()).ok()?;
        coded_to_natural(&self.terms, &self.coef, &self.factors).into_iter().find(|(u, _)| *u == t).map(|(_, v)| v)
    }

    fn check_point(&self, x: &[f64], what: &str) -> Result<(), DoeError> {
        if x.len() != self.factors.len() {
            return Err(DoeError::DimensionMismatch {
                context: format!("{what} of `{}`", self.response()),
                expected: self.factors.len(),
                got: x.len(),
            });
        }
        Ok(())
    }

    /// Prediction at a point given in coded units.
    pub fn predict_coded(&self, coded: &[f64]) -> Result<f64, DoeError> {
        self.check_point(coded, "prediction")?;
        Ok(self.eval_coded(coded))
    }

    pub(crate) fn eval_coded(&self, coded: &[f64]) -> f64 {
        self.terms.iter().zip(&self.coef).map(|(t, b)| b * t.eval(coded)).sum()
    }

    pub(crate) fn eval_natural(&self, natural: &[f64]) -> f64 {
        let coded: Vec<f64> = natural.iter().zip(&self.factors).map(|(&z, f)| f.encode(z)).collect();
        self.eval_coded(&coded)
    }

    /// Prediction at a point given in natural units.
    pub fn predict(&self, natural: &[f64]) -> Result<f64, DoeError> {
        self.check_point(natural, "prediction")?;
        Ok(self.eval_natural(natural))
    }

    /// Prediction at a natural-unit point with its confidence interval (mean) and prediction
    /// interval (one new run) at `level` (e.g. 0.95), from the t distribution with the residual
    /// degrees of freedom.
    pub fn interval(&self, natural: &[f64], level: f64) -> Result<Prediction, DoeError> {
        self.check_point(natural, "interval")?;
        if !(level > 0.0 && level < 1.0) {
            return Err(DoeError::InvalidGoal {
                response: self.response().to_string(),
                problem: format!("confidence level {level} is not in (0, 1)"),
            });
        }
        let coded: Vec<f64> = natural.iter().zip(&self.factors).map(|(&z, f)| f.encode(z)).collect();
        let x0 = DVector::from_iterator(self.terms.len(), self.terms.iter().map(|t| t.eval(&coded)));
        let v = (x0.transpose() * &self.cov * &x0)[(0, 0)];
        let mean = self.eval_coded(&coded);
        let t = t_quantile(0.5 + 0.5 * level, self.df_residual);
        let se = (self.mse * v).sqrt();
        let sp = (self.mse * (1.0 + v)).sqrt();
        Ok(Prediction {
            mean,
            std_error_mean: se,
            level,
            ci: (mean - t * se, mean + t * se),
            pi: (mean - t * sp, mean + t * sp),
        })
    }

    /// The observed response range (default limits of desirability goals).
    pub fn observed_range(&self) -> (f64, f64) {
        self.data.response_range()
    }

    /// The coded ±1 box in natural units, one `(low, high)` per factor.
    pub fn factorial_bounds(&self) -> Vec<(f64, f64)> {
        self.factors.iter().map(|f| (f.low, f.high)).collect()
    }

    /// Refits with other terms, same data, coding and SS type.
    pub fn refit(&self, terms: &[Term]) -> Result<Self, DoeError> {
        Self::fit_labelled(&self.data, &self.factors, terms, "custom", self.ss_type)
    }

    /// Backward elimination: repeatedly drops the term with the largest partial-SS p value
    /// above `alpha_out` and refits. With `hierarchy`, a term is kept while a higher-order term
    /// containing it (`H` under `H*V` or `H^2`) is in the model. At least one term is kept.
    pub fn eliminate(&self, alpha_out: f64, hierarchy: bool) -> Result<(Self, Vec<EliminatedTerm>), DoeError> {
        let mut current = self.clone();
        let mut removed = Vec::new();
        loop {
            if current.terms.len() <= 2 {
                break;
            }
            let names = current.factor_names().to_vec();
            let mut worst: Option<(usize, f64)> = None;
            for j in 1..current.terms.len() {
                let term = &current.terms[j];
                if hierarchy && current.terms.iter().any(|u| u.has_parent(term)) {
                    continue;
                }
                let ss = current.coef[j] * current.coef[j] / current.cov[(j, j)];
                let p = if current.mse > 0.0 {
                    f_upper_tail(ss / current.mse, 1, current.df_residual).unwrap_or(0.0)
                } else {
                    0.0
                };
                let worse = match worst {
                    Some((_, q)) => p > q,
                    None => true,
                };
                if p > alpha_out && worse {
                    worst = Some((j, p));
                }
            }
            let Some((j, p)) = worst else { break };
            removed.push(EliminatedTerm { term: current.terms[j].name(&names), p_value: p });
            let mut terms = current.terms.clone();
            terms.remove(j);
            let label = if current.model.starts_with("reduced") {
                current.model.clone()
            } else {
                format!("reduced {}", current.model)
            };
            current = Self::fit_labelled(&current.data, &current.factors, &terms, &label, current.ss_type)?;
        }
        Ok((current, removed))
    }
}
