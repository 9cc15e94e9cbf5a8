//! The campaign generator of the blind benchmark, a code path apart from the diagnosis: it
//! draws the hidden truth (nothing, one catalog effect at a strength drawn uniformly from its
//! prior (at least 2 % of its width away from zero), or a rescaling of a calibrated baseline parameter of non-zero value by ±10–30 %), runs the real
//! simulator at every condition of the campaign grid (each condition's `levels` over its
//! range), adds a site offset per site and response (normal, half the noise) and measurement
//! noise (normal, the response's `noise`), and writes `measured.csv` (three sites, every
//! condition once per site, with `NAME_std` columns). The held-out set is where the truth acts
//! most: the top level of the first condition it acts through (of the first condition for a
//! truth that acts through none). The truth is kept in memory and written to `truth.json`
//! only by [`Campaign::reveal`], after the diagnosis.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use serde::Serialize;

use crate::diagnose::catalog::Point;
use crate::diagnose::error::{io, DiagnoseError};
use crate::diagnose::simulator::Simulator;
use crate::diagnose::stats::Rng;

/// The sites of a campaign.
pub const SITES: [&str; 3] = ["siteA", "siteB", "siteC"];

/// What a campaign hid.
#[derive(Clone, Debug, Serialize)]
pub struct Truth {
    /// The hidden effect, if one.
    pub effect: Option<String>,
    /// Its strength (or the rescaling's relative change).
    pub strength: f64,
    /// The rescaled baseline parameter, if that was the truth.
    pub rescaled: Option<String>,
    /// Whether the truth is identifiable against the calibrated parameters (filled by the
    /// scoring from the catalog's signatures).
    pub identifiable: bool,
}

/// A generated campaign.
pub struct Campaign {
    /// The measurements file.
    pub csv: PathBuf,
    /// The held-out expression.
    pub holdout: String,
    /// RMS over held-out values of (truth − baseline)/noise.
    pub snr: f64,
    truth: Truth,
}

impl Campaign {
    /// Writes `truth.json` and returns the truth.
    pub fn reveal(self, dir: &Path) -> Result<Truth, DiagnoseError> {
        let p = dir.join("truth.json");
        std::fs::write(&p, serde_json::to_string_pretty(&self.truth).expect("serializes") + "\n").map_err(io(&p))?;
        Ok(self.truth)
    }
}

/// Makes campaign `k` (from 0) into `dir`.
/// `noise_scale` multiplies every response's `noise` (and so the site offsets).
pub fn generate(
    sim: &dyn Simulator,
    k: usize,
    seed: u64,
    noise_scale: f64,
    dir: &Path,
) -> Result<Campaign, DiagnoseError> {
    let catalog = sim.catalog();
    let mut rng = Rng::new(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ (k as u64).wrapping_mul(0xD1B5_4A32_D192_ED03));
    let cases = catalog.effects.len() + 2;
    let case = k % cases;
    let mut truth = Truth { effect: None, strength: 0.0, rescaled: None, identifiable: false };
    let mut hidden = catalog.point(vec![0.0; catalog.conditions.len()]);
    if case >= 1 && case <= catalog.effects.len() {
        let e = &catalog.effects[case - 1];
        let [lo, hi] = e.prior;
        let side = if lo < 0.0 && hi > 0.0 {
            if rng.next_u64() & 1 == 1 {
                hi
            } else {
                lo
            }
        } else if hi > 0.0 {
            hi
        } else {
            lo
        };
        let s = side * rng.uniform(0.25, 1.0);
        hidden.strengths[case - 1] = s;
        truth.effect = Some(e.name.clone());
        truth.strength = s;
    } else if case == cases - 1 && catalog.baseline.iter().any(|b| b.value != 0.0) {
        let nonzero: Vec<usize> = (0..catalog.baseline.len()).filter(|&b| catalog.baseline[b].value != 0.0).collect();
        let b = nonzero[rng.below(nonzero.len())];
        let f = rng.uniform(0.1, 0.3) * if rng.next_u64() & 1 == 1 { 1.0 } else { -1.0 };
        hidden.baseline[b] = catalog.baseline[b].value * f;
        truth.rescaled = Some(catalog.baseline[b].parameter.clone());
        truth.strength = f;
    }
    // The campaign grid.
    let levels: Vec<Vec<f64>> = catalog
        .conditions
        .iter()
        .map(|c| {
            let n = c.levels.unwrap_or(3);
            (0..n).map(|i| c.range[0] + (c.range[1] - c.range[0]) * i as f64 / (n - 1) as f64).collect()
        })
        .collect();
    let mut grid: Vec<Vec<f64>> = vec![vec![]];
    for l in &levels {
        grid = grid.iter().flat_map(|g| l.iter().map(move |v| [g.clone(), vec![*v]].concat())).collect();
    }
    let mut points: Vec<Point> = Vec::new();
    for c in &grid {
        let mut p = hidden.clone();
        p.conditions = c.clone();
        points.push(p);
        points.push(catalog.point(c.clone()));
    }
    let values = sim.evaluate(&points)?;
    let responses: Vec<(usize, f64)> =
        catalog.responses.iter().enumerate().filter_map(|(r, x)| x.noise.map(|n| (r, n * noise_scale))).collect();
    if responses.is_empty() {
        return Err(DiagnoseError::Catalog {
            path: catalog.path.clone(),
            message: "the benchmark needs at least one [[response]] with a `noise`".into(),
        });
    }
    let through = truth
        .effect
        .as_ref()
        .and_then(|e| catalog.effects.iter().find(|x| &x.name == e))
        .and_then(|e| catalog.through(e).first().cloned())
        .unwrap_or_else(|| catalog.conditions[0].name.clone());
    let f = catalog.conditions.iter().position(|c| c.name == through).expect("a condition");
    let top = levels[f][levels[f].len() - 1];
    let holdout = format!("{through}>={top}");
    let offsets: Vec<Vec<f64>> =
        SITES.iter().map(|_| responses.iter().map(|(_, n)| 0.5 * n * rng.normal()).collect()).collect();
    let mut csv = String::from("trial,group");
    for c in &catalog.conditions {
        let _ = write!(csv, ",{}", c.name);
    }
    for (r, _) in &responses {
        let n = &catalog.responses[*r].name;
        let _ = write!(csv, ",{n},{n}_std");
    }
    csv.push('\n');
    let mut trial = 0;
    let (mut snr2, mut snr_n) = (0.0, 0usize);
    for (si, site) in SITES.iter().enumerate() {
        for (g, c) in grid.iter().enumerate() {
            trial += 1;
            let _ = write!(csv, "{trial},{site}");
            for v in c {
                let _ = write!(csv, ",{v}");
            }
            for (q, (r, n)) in responses.iter().enumerate() {
                let v = values[2 * g][*r] + offsets[si][q] + n * rng.normal();
                let _ = write!(csv, ",{v},{n}");
                if si == 0 && c[f] >= top {
                    snr2 += ((values[2 * g][*r] - values[2 * g + 1][*r]) / n).powi(2);
                    snr_n += 1;
                }
            }
            csv.push('\n');
        }
    }
    let path = dir.join("measured.csv");
    std::fs::write(&path, csv).map_err(io(&path))?;
    Ok(Campaign { csv: path, holdout, snr: (snr2 / snr_n.max(1) as f64).sqrt(), truth })
}
