//! The report of a diagnosis: `DIR/report.json` (every number; keys `where`, `which`,
//! `how_far`) and `DIR/report.md` with the plots under `DIR/plots/`: standardized errors
//! against each condition factor, the candidate ranking, the held-out points before and after.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use super::catalog::Catalog;
use super::error::{io, DiagnoseError};
use super::plots::{scatter, Series};
use super::Diagnosis;

/// Writes report.json, report.md and the plots into `dir`; returns the report.md path.
pub fn write_report(dir: &Path, d: &Diagnosis, catalog: &Catalog) -> Result<PathBuf, DiagnoseError> {
    let plots = dir.join("plots");
    std::fs::create_dir_all(&plots).map_err(io(&plots))?;
    let json = serde_json::to_string_pretty(d).expect("a diagnosis serializes to JSON") + "\n";
    let jp = dir.join("report.json");
    std::fs::write(&jp, json).map_err(io(&jp))?;
    let mut figures = Vec::new();
    let responses: Vec<String> = {
        let mut v: Vec<String> = Vec::new();
        for p in &d.where_.points {
            if !v.contains(&p.response) {
                v.push(p.response.clone());
            }
        }
        v
    };
    for (f, c) in catalog.conditions.iter().enumerate() {
        let series: Vec<Series> = responses
            .iter()
            .map(|r| Series {
                label: r.clone(),
                points: d
                    .where_
                    .points
                    .iter()
                    .filter(|p| &p.response == r)
                    .map(|p| (p.conditions[f], p.e / p.u_val))
                    .collect(),
            })
            .collect();
        let name = format!("residuals_{}.png", c.name);
        scatter(
            &plots.join(&name),
            &format!("E/u_val against {}", c.name),
            &format!("{} [{}]", c.name, c.unit),
            &series,
            &[d.options.k],
            false,
        )?;
        figures.push((format!("Standardized error E/u_val against {} (lines at ±k)", c.name), name));
    }
    let ranking = Series {
        label: "score gain".into(),
        points: d.which.candidates.iter().enumerate().map(|(k, c)| ((k + 1) as f64, c.score_gain)).collect(),
    };
    scatter(&plots.join("ranking.png"), "candidates: score gain over baseline", "rank", &[ranking], &[], true)?;
    figures.push((
        "Leave-one-condition-out score gain of each candidate, by rank (see the table)".into(),
        "ranking.png".into(),
    ));
    if let Some(h) = &d.how_far {
        let before = Series {
            label: "before".into(),
            points: h.points.iter().enumerate().map(|(k, p)| ((k + 1) as f64, (p.before - p.d) / p.u_d)).collect(),
        };
        let after = Series {
            label: format!("with {}", h.effect),
            points: h.points.iter().enumerate().map(|(k, p)| ((k + 1) as f64, (p.after - p.d) / p.u_d)).collect(),
        };
        scatter(
            &plots.join("heldout.png"),
            "held-out: (S - D)/u_D",
            "held-out point",
            &[before, after],
            &[1.645],
            false,
        )?;
        figures
            .push(("Held-out errors before and after, in units of u_D (lines at ±1.645)".into(), "heldout.png".into()));
    }
    let md = markdown(d, &figures);
    let mp = dir.join("report.md");
    std::fs::write(&mp, md).map_err(io(&mp))?;
    Ok(mp)
}

fn g(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        format!("{v}")
    } else if v.abs() >= 1e4 || v.abs() < 1e-3 {
        format!("{v:.3e}")
    } else {
        format!("{v:.4}")
    }
}

fn markdown(d: &Diagnosis, figures: &[(String, String)]) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "# Sim-to-real gap diagnosis\n");
    let _ = writeln!(
        s,
        "Catalog `{}`, measurements `{}`, held out: `{}`, seed {}; {} design points behind the surrogates.\n",
        d.catalog,
        d.measured,
        d.holdout.as_deref().unwrap_or("none"),
        d.options.seed,
        d.design_points
    );
    let w = &d.where_;
    let _ = writeln!(
        s,
        "## Where\n\nVerdict: **{}** ({:.0} % of {} points within k = {} u_val); gap localized at: **{}**.\n",
        w.verdict,
        100.0 * w.fraction_within,
        w.points.len(),
        w.k,
        w.localized
    );
    let _ = writeln!(s, "| conditions | response | held out | S | D | E | u_num | u_input | u_D | u_val | abs(E)/u_val |\n|---|---|---|---|---|---|---|---|---|---|---|");
    for p in &w.points {
        let c: Vec<String> = p.conditions.iter().map(|v| g(*v)).collect();
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {:.2}{} |",
            c.join(", "),
            p.response,
            if p.heldout { "yes" } else { "" },
            g(p.s),
            g(p.d),
            g(p.e),
            g(p.u_num),
            g(p.u_input),
            g(p.u_d),
            g(p.u_val),
            p.ratio,
            if p.within { "" } else { " **gap**" }
        );
    }
    let _ = writeln!(s, "\n| response | factor | statistic | p | q (BH) |\n|---|---|---|---|---|");
    for t in &w.tests {
        let _ = writeln!(s, "| {} | {} | {:.3} | {:.4} | {:.4} |", t.response, t.factor, t.statistic, t.p, t.q);
    }
    let h = &d.which;
    let _ = writeln!(
        s,
        "\n## Which\n\nVerdict: **{}**{}. {}.\n\nBaseline: score {:.2}, chi-square p = {:.3e}.\n",
        h.verdict,
        h.effect.as_ref().map(|e| format!(" ({e})")).unwrap_or_default(),
        h.explanation,
        h.baseline_score,
        h.baseline_p
    );
    let _ = writeln!(s, "| rank | effect | through | score gain | ln BF | ln odds | strength | 90 % interval | excludes 0 | identifiable | closest parameter (cos) | fit chi-square / dof (p) | supported |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    for (k, c) in h.candidates.iter().enumerate() {
        let _ = writeln!(
            s,
            "| {} | {} | {} | {:.2} | {:.2} | {:.2} | {} | [{}, {}] | {} | {} | {} ({:.3}) | {:.2} ({:.1e}) | {} |",
            k + 1,
            c.effect,
            if c.through.is_empty() { "-".into() } else { c.through.join(", ") },
            c.score_gain,
            c.log_bayes_factor,
            c.log_odds,
            g(c.strength),
            g(c.interval[0]),
            g(c.interval[1]),
            c.excludes_zero,
            c.identifiable,
            c.closest_parameter.as_deref().unwrap_or("-"),
            c.correlation,
            c.fit_chi2,
            c.fit_p,
            c.supported
        );
    }
    for c in h.candidates.iter().filter(|c| !c.identifiable) {
        let _ = writeln!(
            s,
            "\n- {}: not identifiable against the calibrated parameters (projection cosine {:.3}); {}.",
            c.effect, c.absorbed, c.separating_experiment
        );
    }
    if let Some(f) = &d.how_far {
        let _ = writeln!(s, "\n## How far\n\nOn {} held-out trials, adding **{}**: gap {:.3} -> {:.3} (in units of u_D), reduction {:.3} (90 % bootstrap [{:.3}, {:.3}]); 90 % prediction intervals cover {:.0} % of the held-out values.\n",
            f.trials, f.effect, f.gap_before, f.gap_after, f.reduction, f.reduction_interval[0], f.reduction_interval[1], 100.0 * f.coverage90);
        let _ = writeln!(s, "| response | RMSE before | RMSE after | bias before | bias after | abs(E)/u_val before | after |\n|---|---|---|---|---|---|---|");
        for r in &f.responses {
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} | {} | {:.2} | {:.2} |",
                r.response,
                g(r.rmse_before),
                g(r.rmse_after),
                g(r.bias_before),
                g(r.bias_after),
                r.ratio_before,
                r.ratio_after
            );
        }
    } else {
        let _ = writeln!(s, "\n## How far\n\nNo held-out trials (`--holdout EXPR`): nothing to report.");
    }
    let _ = writeln!(s, "\n## Plots\n");
    for (caption, file) in figures {
        let _ = writeln!(s, "![{caption}](plots/{file})\n");
    }
    s
}
