//! Optimisation of fitted response surfaces inside factor bounds: one response to its minimum,
//! maximum or a target, and several responses (and factor goals) through the Derringer–Suich
//! overall desirability D = (∏ dᵢ^{rᵢ})^{1/Σrᵢ} with maximize / minimize / target / in-range
//! goals, weights and importances (Derringer & Suich, J. Quality Technology 12, 1980; the
//! Design-Expert conventions: limits default to the observed response range). Solved by a
//! deterministic multi-start search: a grid (or, for many factors, a seeded Latin hypercube) of
//! start points, then a bounded Nelder–Mead simplex (Nelder & Mead 1965) from the best of them;
//! ties go to the point nearest the centre of the bounds.

use serde::Serialize;

use super::design::{Design, Factor};
use super::error::DoeError;
use super::rsm::ResponseSurface;

/// What a goal asks of a response or factor.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub enum Goal {
    /// As large as possible.
    Maximize,
    /// As small as possible.
    Minimize,
    /// As close to the value as possible.
    Target(f64),
    /// Anywhere within the limits (desirability 1 inside, 0 outside).
    InRange,
}

#[derive(Clone, Copy, Debug)]
enum Source<'a> {
    Response(&'a ResponseSurface),
    Factor(usize),
}

/// One goal of a desirability optimisation: a response (or a factor), what is wanted of it, its
/// limits, weights (the exponents of the desirability ramps) and importance.
#[derive(Clone, Debug)]
pub struct Criterion<'a> {
    source: Source<'a>,
    goal: Goal,
    limits: Option<(f64, f64)>,
    weights: (f64, f64),
    importance: f64,
}

impl<'a> Criterion<'a> {
    fn new(source: Source<'a>, goal: Goal) -> Self {
        Self { source, goal, limits: None, weights: (1.0, 1.0), importance: 1.0 }
    }

    /// Maximise a response; limits default to its observed range.
    pub fn maximize(surface: &'a ResponseSurface) -> Self {
        Self::new(Source::Response(surface), Goal::Maximize)
    }

    /// Minimise a response; limits default to its observed range.
    pub fn minimize(surface: &'a ResponseSurface) -> Self {
        Self::new(Source::Response(surface), Goal::Minimize)
    }

    /// Bring a response to `target`; limits default to its observed range.
    pub fn target(surface: &'a ResponseSurface, target: f64) -> Self {
        Self::new(Source::Response(surface), Goal::Target(target))
    }

    /// Keep a response within its limits.
    pub fn in_range(surface: &'a ResponseSurface) -> Self {
        Self::new(Source::Response(surface), Goal::InRange)
    }

    /// A goal on factor `index` itself (natural units); limits default to its search bounds.
    pub fn factor(index: usize, goal: Goal) -> Self {
        Self::new(Source::Factor(index), goal)
    }

    /// Sets the lower and upper limits of the desirability ramp.
    #[must_use]
    pub fn limits(mut self, lower: f64, upper: f64) -> Self {
        self.limits = Some((lower, upper));
        self
    }

    /// Sets the weight (exponent) of the ramp; both sides for a target.
    #[must_use]
    pub fn weight(mut self, w: f64) -> Self {
        self.weights = (w, w);
        self
    }

    /// Sets the lower and upper weights of a target ramp.
    #[must_use]
    pub fn weights(mut self, lower: f64, upper: f64) -> Self {
        self.weights = (lower, upper);
        self
    }

    /// Sets the importance rᵢ (the exponent in the geometric mean), default 1.
    #[must_use]
    pub fn importance(mut self, r: f64) -> Self {
        self.importance = r;
        self
    }

    fn name(&self, factors: &[String]) -> String {
        match self.source {
            Source::Response(s) => s.response().to_string(),
            Source::Factor(i) => factors.get(i).cloned().unwrap_or_else(|| format!("factor {i}")),
        }
    }

    fn value(&self, natural: &[f64]) -> f64 {
        match self.source {
            Source::Response(s) => s.eval_natural(natural),
            Source::Factor(i) => natural[i],
        }
    }

    /// The individual desirability dᵢ ∈ [0, 1] of a value, with limits `(lower, upper)`.
    fn desirability_with(&self, y: f64, (lo, hi): (f64, f64)) -> f64 {
        let (w1, w2) = self.weights;
        match self.goal {
            Goal::Maximize => {
                if y <= lo {
                    0.0
                } else if y >= hi {
                    1.0
                } else {
                    ((y - lo) / (hi - lo)).powf(w1)
                }
            }
            Goal::Minimize => {
                if y >= hi {
                    0.0
                } else if y <= lo {
                    1.0
                } else {
                    ((hi - y) / (hi - lo)).powf(w1)
                }
            }
            Goal::Target(t) => {
                if y < lo || y > hi {
                    0.0
                } else if y <= t {
                    if t > lo {
                        ((y - lo) / (t - lo)).powf(w1)
                    } else {
                        1.0
                    }
                } else if hi > t {
                    ((hi - y) / (hi - t)).powf(w2)
                } else {
                    1.0
                }
            }
            Goal::InRange => {
                if (lo..=hi).contains(&y) {
                    1.0
                } else {
                    0.0
                }
            }
        }
    }

    fn resolved_limits(&self, bounds: &[(f64, f64)]) -> (f64, f64) {
        self.limits.unwrap_or_else(|| match self.source {
            Source::Response(s) => s.observed_range(),
            Source::Factor(i) => bounds[i],
        })
    }

    fn validate(&self, name: &str, bounds: &[(f64, f64)]) -> Result<(), DoeError> {
        let bad = |problem: String| Err(DoeError::InvalidGoal { response: name.to_string(), problem });
        if let Source::Factor(i) = self.source {
            if i >= bounds.len() {
                return bad(format!("factor index {i} out of range for {} factors", bounds.len()));
            }
        }
        let (lo, hi) = self.resolved_limits(bounds);
        if !(lo.is_finite() && hi.is_finite() && lo < hi) {
            return bad(format!("limits {lo} … {hi} are not increasing"));
        }
        if let Goal::Target(t) = self.goal {
            if !(lo..=hi).contains(&t) {
                return bad(format!("target {t} lies outside the limits {lo} … {hi}"));
            }
        }
        let (w1, w2) = self.weights;
        if !(w1 > 0.0 && w2 > 0.0 && w1.is_finite() && w2.is_finite()) {
            return bad(format!("weights {w1}, {w2} must be positive"));
        }
        if !(self.importance > 0.0 && self.importance.is_finite()) {
            return bad(format!("importance {} must be positive", self.importance));
        }
        Ok(())
    }
}

/// The value of one response (or factor goal) at an optimum.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct GoalValue {
    /// Response or factor name.
    pub name: String,
    /// Its value at the optimum (natural units).
    pub value: f64,
    /// Its individual desirability, for desirability optimisations.
    pub desirability: Option<f64>,
}

/// The result of an optimisation.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Optimum {
    /// Factor names.
    pub factors: Vec<String>,
    /// The optimal settings, natural units.
    pub natural: Vec<f64>,
    /// The overall desirability D, for desirability optimisations.
    pub desirability: Option<f64>,
    /// Each response (and factor goal) at the optimum.
    pub values: Vec<GoalValue>,
}

impl Optimum {
    /// A factor's optimal setting by name.
    pub fn factor(&self, name: &str) -> Option<f64> {
        self.factors.iter().position(|f| f == name).map(|i| self.natural[i])
    }

    /// A response's (or factor goal's) value at the optimum by name.
    pub fn value(&self, name: &str) -> Option<f64> {
        self.values.iter().find(|v| v.name == name).map(|v| v.value)
    }
}

/// Settings of the multi-start search.
#[derive(Clone, Debug, PartialEq)]
pub struct SearchOptions {
    /// Start-point grid per factor; `None` picks 41, 21, 11, 7, 5 points for 1 … 5 factors and a
    /// Latin hypercube of 512 points beyond.
    pub grid: Option<usize>,
    /// Number of best start points refined by Nelder–Mead.
    pub local_searches: usize,
    /// Iteration limit of each Nelder–Mead run.
    pub max_iterations: usize,
}

impl Default for SearchOptions {
    fn default() -> Self {
        Self { grid: None, local_searches: 12, max_iterations: 20_000 }
    }
}

fn check_bounds(names: &[String], bounds: &[(f64, f64)]) -> Result<(), DoeError> {
    if bounds.len() != names.len() {
        return Err(DoeError::DimensionMismatch {
            context: "optimisation bounds".into(),
            expected: names.len(),
            got: bounds.len(),
        });
    }
    for (n, &(lo, hi)) in names.iter().zip(bounds) {
        if !(lo.is_finite() && hi.is_finite() && lo <= hi) {
            return Err(DoeError::InvalidGoal {
                response: n.clone(),
                problem: format!("search bounds {lo} … {hi} are not increasing"),
            });
        }
    }
    Ok(())
}

/// Optimises one response inside `bounds` (natural units, one `(low, high)` per factor):
/// maximum, minimum, or closest approach to a target (minimum of (ŷ − t)²).
pub fn optimize_response(surface: &ResponseSurface, goal: Goal, bounds: &[(f64, f64)]) -> Result<Optimum, DoeError> {
    let names = surface.factor_names().to_vec();
    check_bounds(&names, bounds)?;
    let objective = |x: &[f64]| -> f64 {
        let y = surface.eval_natural(x);
        match goal {
            Goal::Maximize => y,
            Goal::Minimize => -y,
            Goal::Target(t) => -(y - t).powi(2),
            Goal::InRange => 0.0,
        }
    };
    if goal == Goal::InRange {
        return Err(DoeError::InvalidGoal {
            response: surface.response().to_string(),
            problem: "an in-range goal alone has nothing to optimise".into(),
        });
    }
    let (x, _) = maximize_in_box(&objective, bounds, &SearchOptions::default());
    let value = surface.eval_natural(&x);
    Ok(Optimum {
        factors: names,
        natural: x,
        desirability: None,
        values: vec![GoalValue { name: surface.response().to_string(), value, desirability: None }],
    })
}

/// Maximises the overall desirability of the criteria inside `bounds` (natural units). All
/// response surfaces must be fitted on the same factors (same names, same order).
pub fn optimize_desirability(criteria: &[Criterion<'_>], bounds: &[(f64, f64)]) -> Result<Optimum, DoeError> {
    let first = criteria.iter().find_map(|c| match c.source {
        Source::Response(s) => Some(s),
        Source::Factor(_) => None,
    });
    let Some(first) = first else {
        return Err(DoeError::InvalidGoal {
            response: "(none)".into(),
            problem: "at least one response goal is needed".into(),
        });
    };
    let names = first.factor_names().to_vec();
    check_bounds(&names, bounds)?;
    for c in criteria {
        let name = c.name(&names);
        if let Source::Response(s) = c.source {
            if s.factor_names() != names.as_slice() {
                return Err(DoeError::InvalidGoal {
                    response: name,
                    problem: format!(
                        "fitted on factors {} but `{}` on {}",
                        s.factor_names().join(", "),
                        first.response(),
                        names.join(", ")
                    ),
                });
            }
        }
        c.validate(&name, bounds)?;
    }
    let limits: Vec<(f64, f64)> = criteria.iter().map(|c| c.resolved_limits(bounds)).collect();
    let total_importance: f64 = criteria.iter().map(|c| c.importance).sum();
    let overall = |x: &[f64]| -> f64 {
        let mut log_sum = 0.0;
        for (c, &lim) in criteria.iter().zip(&limits) {
            let d = c.desirability_with(c.value(x), lim);
            if d <= 0.0 {
                return 0.0;
            }
            log_sum += c.importance * d.ln();
        }
        (log_sum / total_importance).exp()
    };
    let (x, d) = maximize_in_box(&overall, bounds, &SearchOptions::default());
    let values = criteria
        .iter()
        .zip(&limits)
        .map(|(c, &lim)| {
            let v = c.value(&x);
            GoalValue { name: c.name(&names), value: v, desirability: Some(c.desirability_with(v, lim)) }
        })
        .collect();
    Ok(Optimum { factors: names, natural: x, desirability: Some(d), values })
}

/// Maximises `f` over the box `bounds` by a deterministic multi-start bounded Nelder–Mead
/// search; returns the best point and value. Among end points within 1e-9 (relative) of the
/// best value the one nearest the centre of the box is returned.
pub fn maximize_in_box(f: &dyn Fn(&[f64]) -> f64, bounds: &[(f64, f64)], options: &SearchOptions) -> (Vec<f64>, f64) {
    let k = bounds.len();
    let to_x = |u: &[f64]| -> Vec<f64> {
        u.iter().zip(bounds).map(|(&u, &(lo, hi))| lo + u.clamp(0.0, 1.0) * (hi - lo)).collect()
    };
    let g = |u: &[f64]| -> f64 {
        let v = f(&to_x(u));
        if v.is_nan() {
            f64::INFINITY
        } else {
            -v
        }
    };
    if k == 0 {
        return (Vec::new(), f(&[]));
    }
    // Start points in the unit box.
    let per_dim = options.grid.unwrap_or(match k {
        1 => 41,
        2 => 21,
        3 => 11,
        4 => 7,
        5 => 5,
        _ => 0,
    });
    let mut starts: Vec<Vec<f64>> = if per_dim >= 2 {
        let total = per_dim.pow(k as u32);
        (0..total)
            .map(|mut idx| {
                (0..k)
                    .map(|_| {
                        let j = idx % per_dim;
                        idx /= per_dim;
                        j as f64 / (per_dim - 1) as f64
                    })
                    .collect()
            })
            .collect()
    } else {
        let unit: Vec<Factor> = (0..k).map(|i| Factor { name: format!("x{i}"), low: 0.0, high: 1.0 }).collect();
        Design::latin_hypercube(unit, 512, 0x05EE_DD0E)
            .map(|d| d.coded_runs().iter().map(|r| r.iter().map(|v| 0.5 * (v + 1.0)).collect()).collect())
            .unwrap_or_default()
    };
    starts.push(vec![0.5; k]);
    let mut scored: Vec<(f64, Vec<f64>)> = starts.into_iter().map(|u| (g(&u), u)).collect();
    scored.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut chosen: Vec<Vec<f64>> = Vec::new();
    for (_, u) in &scored {
        if chosen.len() >= options.local_searches.max(1) {
            break;
        }
        if !chosen.iter().any(|c| dist(c, u) < 1e-12) {
            chosen.push(u.clone());
        }
    }
    let mut results: Vec<(f64, Vec<f64>)> = chosen
        .into_iter()
        .map(|u0| {
            let (u1, v1) = nelder_mead(&g, u0, 0.05, options.max_iterations);
            let (u2, v2) = nelder_mead(&g, u1.clone(), 0.01, options.max_iterations);
            if v2 <= v1 {
                (v2, u2)
            } else {
                (v1, u1)
            }
        })
        .collect();
    results.sort_by(|a, b| a.0.total_cmp(&b.0));
    let best = results[0].0;
    let tol = 1e-9 * (1.0 + best.abs());
    let centre = vec![0.5; k];
    let pick = results
        .iter()
        .filter(|(v, _)| *v <= best + tol)
        .min_by(|a, b| dist(&a.1, &centre).total_cmp(&dist(&b.1, &centre)))
        .map(|(_, u)| u.clone())
        .unwrap_or_else(|| results[0].1.clone());
    let x = to_x(&pick);
    let v = f(&x);
    (x, v)
}

fn dist(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y).powi(2)).sum::<f64>().sqrt()
}

fn project(u: &mut [f64]) {
    for v in u {
        *v = v.clamp(0.0, 1.0);
    }
}

/// Nelder–Mead minimisation in the unit box (every trial point projected onto it), standard
/// coefficients (reflection 1, expansion 2, contraction ½, shrink ½).
fn nelder_mead(g: &dyn Fn(&[f64]) -> f64, x0: Vec<f64>, step: f64, max_iter: usize) -> (Vec<f64>, f64) {
    let k = x0.len();
    let mut simplex: Vec<Vec<f64>> = vec![x0.clone()];
    for i in 0..k {
        let mut v = x0.clone();
        v[i] = if v[i] + step <= 1.0 { v[i] + step } else { v[i] - step };
        simplex.push(v);
    }
    let mut values: Vec<f64> = simplex.iter().map(|v| g(v)).collect();
    let along = |a: &[f64], b: &[f64], t: f64| -> Vec<f64> {
        let mut p: Vec<f64> = a.iter().zip(b).map(|(a, b)| a + t * (b - a)).collect();
        project(&mut p);
        p
    };
    for _ in 0..max_iter {
        let mut order: Vec<usize> = (0..=k).collect();
        order.sort_by(|&a, &b| values[a].total_cmp(&values[b]));
        simplex = order.iter().map(|&i| simplex[i].clone()).collect();
        values = order.iter().map(|&i| values[i]).collect();
        let spread = values[k] - values[0];
        let diameter = simplex[1..].iter().map(|v| dist(v, &simplex[0])).fold(0.0, f64::max);
        if spread <= 1e-15 * (1.0 + values[0].abs()) && diameter < 1e-10 {
            break;
        }
        if diameter < 1e-13 {
            break;
        }
        let centroid: Vec<f64> = (0..k).map(|d| simplex[..k].iter().map(|v| v[d]).sum::<f64>() / k as f64).collect();
        let worst = simplex[k].clone();
        let xr = along(&centroid, &worst, -1.0);
        let fr = g(&xr);
        if fr < values[0] {
            let xe = along(&centroid, &worst, -2.0);
            let fe = g(&xe);
            if fe < fr {
                simplex[k] = xe;
                values[k] = fe;
            } else {
                simplex[k] = xr;
                values[k] = fr;
            }
            continue;
        }
        if fr < values[k - 1] {
            simplex[k] = xr;
            values[k] = fr;
            continue;
        }
        let (xc, fc) = if fr < values[k] {
            let xc = along(&centroid, &xr, 0.5);
            let fc = g(&xc);
            (xc, fc)
        } else {
            let xc = along(&centroid, &worst, 0.5);
            let fc = g(&xc);
            (xc, fc)
        };
        if fc < fr.min(values[k]) {
            simplex[k] = xc;
            values[k] = fc;
            continue;
        }
        let best = simplex[0].clone();
        for i in 1..=k {
            simplex[i] = along(&best, &simplex[i], 0.5);
            values[i] = g(&simplex[i]);
        }
    }
    let (i, _) = values.iter().enumerate().min_by(|a, b| a.1.total_cmp(b.1)).unwrap_or((0, &0.0));
    (simplex[i].clone(), values[i])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_interior_and_boundary_optima() {
        let f = |x: &[f64]| -(x[0] - 0.3).powi(2) - (x[1] + 2.0).powi(2);
        let (x, _) = maximize_in_box(&f, &[(0.0, 1.0), (-1.0, 1.0)], &SearchOptions::default());
        assert!((x[0] - 0.3).abs() < 1e-6 && (x[1] + 1.0).abs() < 1e-9, "{x:?}");
    }
}
