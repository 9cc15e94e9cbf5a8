//! The diagnosis engine (host::diagnose) on an analytic simulator whose responses are known in
//! closed form, so every answer can be checked against the truth that made the data:
//! y1 = 10 + 2·speed + p + a·speed (effect `trend`, through speed), y2 = 5 − 0.1·moisture +
//! b·(moisture − 15) (effect `wet`), and an effect `offset` adding c to y1, the same signature
//! as the calibrated parameter p (so not identifiable). Also the catalog, measurements and
//! held-out parsing with their error messages, the parameter mapping and the block likelihood
//! against a dense multivariate normal.

use std::collections::BTreeMap;
use std::path::Path;

use host::diagnose::catalog::{Catalog, Point};
use host::diagnose::frame::block_loglik;
use host::diagnose::{diagnose, DiagnoseError, Holdout, Measured, Options, Simulator};

const CATALOG: &str = r#"
system = "none.toml"
[[condition]]
name = "speed"
range = [0.5, 2.0]
uncertainty = 0.0
map = [{ parameter = "m.speed", form = "equal" }]
[[condition]]
name = "moisture"
range = [10.0, 25.0]
map = [{ parameter = "m.k", form = "relative", gain = -0.01, reference = 15.0 }]
[[baseline]]
parameter = "m.p"
value = 0.0
step = 1.0
[[response]]
name = "y1"
expression = "mean(m.y1)"
[[response]]
name = "y2"
expression = "mean(m.y2)"
[[effect]]
name = "trend"
prior = [0.0, 2.0]
acts = [{ parameter = "m.a", form = "absolute" }]
[[effect]]
name = "wet"
prior = [-0.2, 0.2]
acts = [{ parameter = "m.b", form = "absolute", per = "moisture", reference = 15.0 }]
[[effect]]
name = "offset"
prior = [-3.0, 3.0]
acts = [{ parameter = "m.c", form = "absolute" }]
"#;

struct Analytic(Catalog);

impl Simulator for Analytic {
    fn catalog(&self) -> &Catalog {
        &self.0
    }
    fn evaluate(&self, points: &[Point]) -> Result<Vec<Vec<f64>>, DiagnoseError> {
        Ok(points
            .iter()
            .map(|p| {
                let (v, m) = (p.conditions[0], p.conditions[1]);
                let (a, b, c) = (p.strengths[0], p.strengths[1], p.strengths[2]);
                vec![10.0 + 2.0 * v + p.baseline[0] + a * v + c, 5.0 - 0.1 * m + b * (m - 15.0)]
            })
            .collect())
    }
}

fn catalog() -> Catalog {
    Catalog::from_toml(CATALOG, Path::new("/x/effects.toml")).unwrap()
}

/// Three sites × speeds {0.5, 1, 1.5, 2} × moistures {10, 17.5, 25}, noise 0.1 on both
/// responses, from a truth (a, b, c, p).
fn campaign(truth: [f64; 4], seed: u64) -> String {
    let mut state = seed;
    let mut normal = || {
        // Sum of 12 uniforms − 6 (Irwin–Hall), good enough for test noise.
        let mut s = 0.0;
        for _ in 0..12 {
            state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            s += (state >> 11) as f64 / (1u64 << 53) as f64;
        }
        s - 6.0
    };
    let mut csv = String::from("trial,group,speed,moisture,y1,y1_std,y2,y2_std\n");
    let mut n = 0;
    for site in ["A", "B", "C"] {
        for v in [0.5, 1.0, 1.5, 2.0] {
            for m in [10.0, 17.5, 25.0] {
                n += 1;
                let y1 = 10.0 + 2.0 * v + truth[3] + truth[0] * v + truth[2] + 0.1 * normal();
                let y2 = 5.0 - 0.1 * m + truth[1] * (m - 15.0) + 0.1 * normal();
                csv.push_str(&format!("{n},{site},{v},{m},{y1},0.1,{y2},0.1\n"));
            }
        }
    }
    csv
}

fn run(truth: [f64; 4], holdout: &str) -> host::diagnose::Diagnosis {
    let sim = Analytic(catalog());
    let m = Measured::parse(&campaign(truth, 7), Path::new("m.csv"), sim.catalog()).unwrap();
    let options = Options {
        holdout: Some(Holdout::parse(holdout, &sim.catalog().condition_names()).unwrap()),
        ..Options::default()
    };
    diagnose(&sim, &m, &options).unwrap().0
}

#[test]
fn a_speed_trend_is_located_identified_calibrated_and_removed() {
    let d = run([0.8, 0.0, 0.0, 0.0], "speed>=2");
    assert_eq!(d.where_.localized, "speed", "{:?}", d.where_.tests);
    assert_eq!(d.which.verdict, "identified", "{}", d.which.explanation);
    assert_eq!(d.which.effect.as_deref(), Some("trend"));
    let top = &d.which.candidates[0];
    assert!(top.interval[0] <= 0.8 && 0.8 <= top.interval[1], "{:?}", top.interval);
    assert!((top.strength - 0.8).abs() < 0.1, "{}", top.strength);
    assert!(top.excludes_zero && top.log_bayes_factor > 10.0);
    let h = d.how_far.unwrap();
    // Before: y1 is off by 0.8·2/0.1 = 16 noise units, y2 not at all: pooled √((16² + 0)/2) =
    // 11.3 (plus the noise); after: noise and the site offsets only.
    assert!((h.gap_before - 11.3).abs() < 1.0 && h.gap_after < 2.5, "{} {}", h.gap_before, h.gap_after);
    assert!(h.reduction > 0.8 && h.reduction_interval[0] > 0.7);
}

#[test]
fn a_moisture_effect_is_localized_at_moisture() {
    let d = run([0.0, 0.05, 0.0, 0.0], "moisture>=25");
    assert_eq!(d.where_.localized, "moisture");
    assert_eq!(d.which.effect.as_deref(), Some("wet"), "{}", d.which.explanation);
    assert_eq!(d.which.verdict, "identified");
}

#[test]
fn an_effect_a_calibrated_parameter_absorbs_is_flagged_not_guessed() {
    // The truth is a recalibration of p by 1.5: `offset` fits it exactly but is confounded.
    let d = run([0.0, 0.0, 0.0, 1.5], "speed>=2");
    assert_eq!(d.which.verdict, "confounded", "{}", d.which.explanation);
    let offset = d.which.candidates.iter().find(|c| c.effect == "offset").unwrap();
    assert!(!offset.identifiable && offset.absorbed > 0.999 && offset.closest_parameter.as_deref() == Some("m.p"));
    assert!(offset.separating_experiment.contains("measure another response"), "{}", offset.separating_experiment);
    let trend = d.which.candidates.iter().find(|c| c.effect == "trend").unwrap();
    assert!(trend.identifiable, "a speed trend differs from a constant: cosine {}", trend.absorbed);
}

#[test]
fn nothing_missing_means_no_effect_is_claimed() {
    for seed in [1, 2, 3] {
        let sim = Analytic(catalog());
        let m = Measured::parse(&campaign([0.0; 4], seed), Path::new("m.csv"), sim.catalog()).unwrap();
        let options = Options { seed, ..Options::default() };
        let d = diagnose(&sim, &m, &options).unwrap().0;
        assert_eq!(d.which.verdict, "none", "seed {seed}: {}", d.which.explanation);
        assert!(d.how_far.is_none());
    }
}

#[test]
fn the_same_seed_gives_the_same_report() {
    let a = serde_json::to_string(&run([0.8, 0.0, 0.0, 0.0], "speed>=2")).unwrap();
    let b = serde_json::to_string(&run([0.8, 0.0, 0.0, 0.0], "speed>=2")).unwrap();
    assert_eq!(a, b);
}

#[test]
fn parameters_follow_the_catalog_terms() {
    let c = catalog();
    let base: BTreeMap<String, f64> = [("m.speed", 0.0), ("m.k", 200.0), ("m.a", 0.0), ("m.b", 0.0), ("m.c", 1.0)]
        .iter()
        .map(|(k, v)| (k.to_string(), *v))
        .collect();
    let p =
        Point { conditions: vec![1.5, 20.0], strengths: vec![0.5, 0.1, -2.0], baseline: vec![0.25], refined: false };
    let v = c.values(&p, &base).unwrap();
    assert_eq!(v["m.speed"], 1.5);
    assert!((v["m.k"] - 200.0 * (1.0 - 0.01 * 5.0)).abs() < 1e-12);
    assert_eq!(v["m.a"], 0.5);
    assert!((v["m.b"] - 0.1 * 5.0).abs() < 1e-12);
    assert_eq!(v["m.c"], -1.0);
    assert_eq!(v["m.p"], 0.25);
}

#[test]
fn the_block_likelihood_is_the_dense_multivariate_normal() {
    let r = [0.3, -0.2, 0.5, 0.1, -0.4];
    let v = [0.04, 0.09, 0.01, 0.16, 0.25];
    let g = [0, 0, 1, 1, 1];
    let tau2 = 0.07;
    let n = r.len();
    let cov = nalgebra::DMatrix::from_fn(
        n,
        n,
        |i, j| if i == j { v[i] } else { 0.0 } + if g[i] == g[j] { tau2 } else { 0.0 },
    );
    let chol = cov.clone().cholesky().unwrap();
    let rv = nalgebra::DVector::from_column_slice(&r);
    let maha = (rv.transpose() * chol.inverse() * &rv)[(0, 0)];
    let lndet = 2.0 * chol.l().diagonal().iter().map(|d: &f64| d.ln()).sum::<f64>();
    let dense = -0.5 * (maha + lndet + n as f64 * (2.0 * std::f64::consts::PI).ln());
    let (m, l) = block_loglik(&r, &v, &g, tau2);
    assert!((m - maha).abs() < 1e-12 && (l - dense).abs() < 1e-12, "{m} {maha} {l} {dense}");
}

#[test]
fn catalog_errors_name_the_entry() {
    let bad = |from: &str, to: &str, expect: &str| {
        let e = Catalog::from_toml(&CATALOG.replace(from, to), Path::new("/x/effects.toml")).unwrap_err().to_string();
        assert!(e.contains("/x/effects.toml") && e.contains(expect), "{e}");
    };
    bad(
        "prior = [0.0, 2.0]",
        "prior = [0.5, 2.0]",
        "[[effect]] #1 ('trend'): prior [0.5, 2] must be increasing and hold 0",
    );
    bad("per = \"moisture\"", "per = \"wetness\"", "per = 'wetness' is not a condition");
    bad("uncertainty = 0.0", "uncertainty = 0.0\ncolour = 1", "unknown field `colour`");
    bad("expression = \"mean(m.y1)\"", "expression = \"avg(m.y1)\"", "[[response]] #1 ('y1')");
    bad("form = \"equal\"", "form = \"same\"", "unknown variant `same`");
    let trend = "acts = [{ parameter = \"m.a\", form = \"absolute\" }]";
    bad(trend, &format!("{trend}\nlevels = 2"), "[[effect]] #1 ('trend'): levels must be at least 3");
    let stop = "[stop]\ncondition = \"speed\"\ntime = 0.2\ndistance = 1.0";
    let with_stop = |s: &str| format!("system = \"none.toml\"\n{s}\n");
    bad(
        "system = \"none.toml\"\n",
        &with_stop(&stop.replace("speed", "pace")),
        "[stop]: condition 'pace' is not a condition",
    );
    bad(
        "system = \"none.toml\"\n",
        &with_stop(&format!("{stop}\ngain = -1.0")),
        "[stop]: the speed gain x speed must be > 0",
    );
    bad("system = \"none.toml\"\n", &with_stop(&stop.replace("1.0", "0.0")), "[stop]: distance 0 must be");
    bad("system = \"none.toml\"\n", &with_stop(&format!("{stop}\nwhen = 1")), "unknown field `when`");
    bad(
        "system = \"none.toml\"\n",
        "system = \"none.toml\"\nset = { \"m.p\" = 1.0 }\n",
        "set: 'm.p' is also a [[baseline]]",
    );
    bad(
        "system = \"none.toml\"\n",
        "system = \"none.toml\"\nset = { \"mp\" = 1.0 }\n",
        "set: parameter 'mp' is not component.parameter",
    );
}

#[test]
fn a_stop_by_travel_and_strength_levels_follow_the_catalog() {
    let text = CATALOG.replace(
        "system = \"none.toml\"\n",
        "system = \"none.toml\"\n[stop]\ncondition = \"speed\"\ngain = 0.5\ntime = 0.2\ndistance = 1.5\n",
    );
    let text = text.replace(
        "acts = [{ parameter = \"m.c\", form = \"absolute\" }]",
        "acts = [{ parameter = \"m.c\", form = \"absolute\" }]\nlevels = 3",
    );
    let text = text.replace("system = \"none.toml\"\n", "system = \"none.toml\"\nset = { \"m.k\" = 300.0 }\n");
    let c = Catalog::from_toml(&text, Path::new("/x/effects.toml")).unwrap();
    let base: BTreeMap<String, f64> = [("m.speed", 0.0), ("m.k", 200.0), ("m.a", 0.0), ("m.b", 0.0), ("m.c", 1.0)]
        .iter()
        .map(|(k, v)| (k.to_string(), *v))
        .collect();
    // `set` replaces the model's value, before the conditions' terms act on it.
    let v = c.values(&c.point(vec![1.0, 20.0]), &base).unwrap();
    assert!((v["m.k"] - 300.0 * (1.0 - 0.01 * 5.0)).abs() < 1e-12);
    // 0.2 s + 1.5 m / (0.5 * 1.5 m/s); a speed below the range stops as its low end (0.5).
    let at = |speed: f64| c.stop_time(&Point { conditions: vec![speed, 15.0], ..c.point(vec![speed, 15.0]) });
    assert_eq!(at(1.5), Some(0.2 + 1.5 / 0.75));
    assert_eq!(at(0.1), at(0.5));
    assert_eq!(catalog().stop_time(&catalog().point(vec![1.0, 15.0])), None);
    // Default 5 levels over [0, 2] without the zero; 3 over [-3, 3]: -3 and 3.
    assert_eq!(c.effects[0].design_levels(), vec![0.5, 1.0, 1.5, 2.0]);
    assert_eq!(c.effects[2].design_levels(), vec![-3.0, 3.0]);
}

#[test]
fn measurement_errors_name_file_line_and_column() {
    let c = catalog();
    let err = |text: &str| Measured::parse(text, Path::new("f.csv"), &c).unwrap_err().to_string();
    let e = err("speed,moisture,y1,y1_std\n1,10,x,0.1\n");
    assert!(e.contains("f.csv, line 2, column 'y1'") && e.contains("'x' is not a finite number"), "{e}");
    let e = err("speed,moisture,y1,y1_sd\n1,10,2,0.1\n");
    assert!(e.contains("column 'y1_sd'") && e.contains("did you mean y1_std"), "{e}");
    let e = err("speed,y1,y1_std\n1,2,0.1\n");
    assert!(e.contains("no column 'moisture'"), "{e}");
    let e = err("speed,moisture,y1\n1,10,2\n1.5,10,3\n");
    assert!(e.contains("column 'y1'") && e.contains("replicate rows"), "{e}");
    let e = err("speed,moisture,y1,y1_std\n1,10,2,0\n");
    assert!(e.contains("line 2, column 'y1_std'") && e.contains("must be > 0"), "{e}");
    // Replicates give the pooled within-condition standard deviation: rows 2, 4 and 6, 8.
    let m = Measured::parse("speed,moisture,y1\n1,10,2\n2,10,5\n1,10,4\n2,10,7\n", Path::new("f.csv"), &c).unwrap();
    assert!((m.trials[0].std[0] - 2f64.sqrt()).abs() < 1e-12);
}

#[test]
fn holdout_expressions() {
    let names = vec!["speed".to_string(), "moisture".to_string()];
    let h = Holdout::parse("speed>=1.4 && moisture<20", &names).unwrap();
    let c = catalog();
    let m = Measured::parse("speed,moisture,y1,y1_std\n1.4,15,1,1\n1.4,20,1,1\n1.0,15,1,1\n", Path::new("f.csv"), &c)
        .unwrap();
    let held: Vec<bool> = m.trials.iter().map(|t| h.holds(t)).collect();
    assert_eq!(held, [true, false, false]);
    let e = Holdout::parse("depth>1", &names).unwrap_err().to_string();
    assert!(e.contains("--holdout 'depth>1'") && e.contains("not a condition"), "{e}");
    assert!(Holdout::parse("speed 1", &names).is_err());
    assert!(Holdout::parse("speed>=fast", &names).is_err());
}

#[test]
fn every_example_catalog_reads() {
    let examples = Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples");
    let mut read = 0;
    for entry in std::fs::read_dir(&examples).unwrap() {
        let path = entry.unwrap().path().join("effects.toml");
        if path.exists() {
            let c = Catalog::load(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            assert!(c.system.exists(), "{}: system file {} is missing", path.display(), c.system.display());
            read += 1;
        }
    }
    assert!(read >= 2, "the sprung-wheel and double-press catalogs");
}

#[test]
fn a_gap_no_catalog_effect_explains_is_undecidable_not_identified() {
    // y1 gains 4·speed², a curvature none of the effects has: `trend` (a·speed) narrows the gap
    // but leaves residuals of tens of noise units, so no effect may be claimed.
    let sim = Analytic(catalog());
    let mut csv = String::new();
    for (k, line) in campaign([0.0; 4], 5).lines().enumerate() {
        if k == 0 {
            csv.push_str(line);
        } else {
            let mut f: Vec<String> = line.split(',').map(str::to_owned).collect();
            let v: f64 = f[2].parse().unwrap();
            let y1: f64 = f[4].parse().unwrap();
            f[4] = format!("{}", y1 + 4.0 * v * v);
            csv.push_str(&f.join(","));
        }
        csv.push('\n');
    }
    let m = Measured::parse(&csv, Path::new("m.csv"), sim.catalog()).unwrap();
    let options = Options {
        holdout: Some(Holdout::parse("speed>=2", &sim.catalog().condition_names()).unwrap()),
        ..Options::default()
    };
    let d = diagnose(&sim, &m, &options).unwrap().0;
    let top = &d.which.candidates[0];
    assert!(top.supported && top.fit_chi2 > 25.0, "{} {} {}", top.effect, top.supported, top.fit_chi2);
    assert_eq!(d.which.verdict, "undecidable", "{}", d.which.explanation);
    assert!(d.which.explanation.contains("not among the catalog's effects"), "{}", d.which.explanation);
    assert!(d.which.effect.is_none());
}
