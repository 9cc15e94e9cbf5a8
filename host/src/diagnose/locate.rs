//! WHERE the gap lies: per response and condition the comparison error E = S − D (S the
//! baseline simulation, D the mean of the condition's trials) against the validation
//! uncertainty u_val = √(u_num² + u_input² + u_D²) of ASME V&V 20-2009, with the verdict
//! "within uncertainty" where |E| ≤ k·u_val; then which factors carry the gap: for each
//! response, the standardized errors z = E/u_val over the conditions tested against each
//! condition factor (|Pearson correlation|, permutation p-value) and for an offset (|mean z|,
//! sign-flip p-value), all p-values adjusted together by Benjamini–Hochberg. The gap is
//! localized at the factor with the smallest q-value below `alpha`; else at "offset" when
//! that test is below it; else "none".

use serde::Serialize;

use super::frame::Frame;
use super::stats::{benjamini_hochberg, permutation_p, sign_flip_p, Rng};

/// One response at one condition.
#[derive(Clone, Debug, Serialize)]
pub struct WherePoint {
    /// The conditions.
    pub conditions: Vec<f64>,
    /// The response.
    pub response: String,
    /// Whether its trials are held out.
    pub heldout: bool,
    /// Trials averaged.
    pub trials: usize,
    /// Simulation S.
    pub s: f64,
    /// Measurement D (mean of the trials).
    pub d: f64,
    /// E = S − D.
    pub e: f64,
    /// Numerical uncertainty.
    pub u_num: f64,
    /// Input uncertainty.
    pub u_input: f64,
    /// Measurement uncertainty of D (trials' u/√n and the group variance).
    pub u_d: f64,
    /// Validation uncertainty.
    pub u_val: f64,
    /// |E| / u_val.
    pub ratio: f64,
    /// |E| ≤ k·u_val.
    pub within: bool,
}

/// One factor test.
#[derive(Clone, Debug, Serialize)]
pub struct FactorTest {
    /// The response.
    pub response: String,
    /// The condition factor, or "offset".
    pub factor: String,
    /// |corr(z, factor)|, or |mean z| for the offset.
    pub statistic: f64,
    /// Permutation (sign-flip) p-value.
    pub p: f64,
    /// Benjamini–Hochberg q-value.
    pub q: f64,
}

/// The WHERE answer.
#[derive(Clone, Debug, Serialize)]
pub struct Where {
    /// The coverage factor k.
    pub k: f64,
    /// The FDR level.
    pub alpha: f64,
    /// Per condition and response.
    pub points: Vec<WherePoint>,
    /// The factor tests.
    pub tests: Vec<FactorTest>,
    /// The factor carrying the gap: a condition, "offset" or "none".
    pub localized: String,
    /// Fraction of points within uncertainty.
    pub fraction_within: f64,
    /// "within uncertainty" when every point is, else "gap".
    pub verdict: String,
}

/// The WHERE answer of a frame.
pub fn locate(frame: &Frame, condition_names: &[String], k: f64, alpha: f64, permutations: usize, seed: u64) -> Where {
    let mut points = Vec::new();
    let nr = frame.names.len();
    let mut z = vec![Vec::new(); nr];
    let mut at = Vec::new();
    for members in &frame.condition_groups {
        let n = members.len() as f64;
        let i0 = members[0];
        let groups: std::collections::BTreeSet<usize> = members.iter().map(|&i| frame.group[i]).collect();
        for j in 0..nr {
            let d = members.iter().map(|&i| frame.d[i][j]).sum::<f64>() / n;
            let ud2 = members.iter().map(|&i| frame.u_d[i][j].powi(2)).sum::<f64>() / (n * n);
            let u_d = (ud2 + frame.tau2[j] / groups.len() as f64).sqrt();
            let (s, u_num, u_input) = (frame.s[i0][j], frame.u_num[i0][j], frame.u_input[i0][j]);
            let u_val = (u_num * u_num + u_input * u_input + u_d * u_d).sqrt();
            let e = s - d;
            z[j].push(e / u_val);
            points.push(WherePoint {
                conditions: frame.conditions[i0].clone(),
                response: frame.names[j].clone(),
                heldout: frame.heldout[i0],
                trials: members.len(),
                s,
                d,
                e,
                u_num,
                u_input,
                u_d,
                u_val,
                ratio: e.abs() / u_val,
                within: e.abs() <= k * u_val,
            });
        }
        at.push(frame.conditions[i0].clone());
    }
    let mut rng = Rng::new(seed ^ 0x5748_4552_4500_0000);
    let mut tests = Vec::new();
    for j in 0..nr {
        let mean = z[j].iter().sum::<f64>() / z[j].len() as f64;
        tests.push(FactorTest {
            response: frame.names[j].clone(),
            factor: "offset".into(),
            statistic: mean.abs(),
            p: sign_flip_p(&z[j], permutations, &mut rng),
            q: 1.0,
        });
        for (f, name) in condition_names.iter().enumerate() {
            let x: Vec<f64> = at.iter().map(|c| c[f]).collect();
            tests.push(FactorTest {
                response: frame.names[j].clone(),
                factor: name.clone(),
                statistic: super::stats::pearson(&x, &z[j]).abs(),
                p: permutation_p(&x, &z[j], permutations, &mut rng),
                q: 1.0,
            });
        }
    }
    let q = benjamini_hochberg(&tests.iter().map(|t| t.p).collect::<Vec<_>>());
    for (t, q) in tests.iter_mut().zip(q) {
        t.q = q;
    }
    let best = |offset: bool| {
        tests
            .iter()
            .filter(|t| (t.factor == "offset") == offset && t.q <= alpha)
            .min_by(|a, b| a.q.total_cmp(&b.q).then(b.statistic.total_cmp(&a.statistic)))
            .map(|t| t.factor.clone())
    };
    let localized = best(false).or_else(|| best(true)).unwrap_or_else(|| "none".into());
    let within = points.iter().filter(|p| p.within).count();
    let fraction_within = within as f64 / points.len().max(1) as f64;
    let verdict = if within == points.len() { "within uncertainty" } else { "gap" }.to_owned();
    Where { k, alpha, points, tests, localized, fraction_within, verdict }
}
