//! End-to-end tests of the design-of-experiments module against the seed papers: seed 001
//! Table 6 → Table 7 (seeding depth), Table 9 → Tables 10 and 11 (covering mass and CV), the
//! regression equations and optima of Sections 3.1.2 and 3.2.2; seed 002 Table 3 → Eq. 5, its
//! lack of fit and its optimum; the designs of Tables 5, 8 and 2; and the error messages.
//! Printed numbers are compared to the digits printed (half a unit of the last digit).

use std::path::PathBuf;

use host::doe::{
    optimize_desirability, optimize_response, rotatable_alpha, rsm_cli, Alpha, Criterion, Dataset, Design, DoeError,
    Factor, Goal, ModelOrder, ResponseSurface, SumOfSquares, Table, Term,
};

/// A file of the seed data set (shared/data/seeds beside the workspace, or /work/shared).
fn seed_file(name: &str) -> PathBuf {
    let here = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    for base in [
        here.join("../../shared/data/seeds"),
        here.join("../shared/data/seeds"),
        PathBuf::from("/work/shared/data/seeds"),
    ] {
        let p = base.join(name);
        if p.exists() {
            return p;
        }
    }
    panic!("seed data file {name} not found under shared/data/seeds");
}

fn table(name: &str) -> Table {
    Table::read(&seed_file(name)).unwrap_or_else(|e| panic!("{e}"))
}

/// Asserts that `actual` rounds to the number printed as `printed` (half a unit of its last
/// decimal, plus a hair for binary rounding).
fn assert_printed(actual: f64, printed: &str, what: &str) {
    let t = printed.trim().replace('\u{2212}', "-");
    let value: f64 = t.parse().unwrap_or_else(|_| panic!("{what}: printed value `{printed}` is not a number"));
    let decimals = t.split_once('.').map_or(0, |(_, d)| d.len()) as i32;
    let tol = 0.5 * 10f64.powi(-decimals) * (1.0 + 1e-9) + 1e-12;
    assert!((actual - value).abs() <= tol, "{what}: computed {actual}, printed {printed} (tolerance {tol})");
}

/// Asserts a printed p value, "<0.0001" included.
fn assert_p(actual: f64, printed: &str, what: &str) {
    let t = printed.trim();
    if let Some(bound) = t.strip_prefix('<') {
        let b: f64 = bound.trim().parse().unwrap();
        assert!(actual < b, "{what}: p {actual} not below {b}");
    } else {
        assert_printed(actual, t, what);
    }
}

fn fit_quadratic(file: &str, factors: &[&str], response: &str) -> ResponseSurface {
    let data = table(file).dataset(factors, response).unwrap();
    let coding = data.infer_factors().unwrap();
    ResponseSurface::fit_order(&data, &coding, ModelOrder::Quadratic, SumOfSquares::Partial).unwrap()
}

/// Checks every row of a transcribed ANOVA table (columns term, sum_of_squares, df,
/// mean_square, F_value, p_value) against a fitted surface.
fn check_anova(surface: &ResponseSurface, anova_csv: &str) {
    let t = table(anova_csv);
    let names = surface.factor_names().to_vec();
    let terms = t.headers().iter().position(|h| h == "term").unwrap();
    let col = |name: &str| t.headers().iter().position(|h| h == name).unwrap();
    let text = std::fs::read_to_string(seed_file(anova_csv)).unwrap();
    let mut rdr = csv::Reader::from_reader(text.as_bytes());
    let a = surface.anova();
    let mut checked = 0;
    for rec in rdr.records() {
        let rec = rec.unwrap();
        let source = &rec[terms];
        let row = match source {
            "Model" => &a.model,
            "Residual" => &a.residual,
            "Lack of fit" => a.lack_of_fit.as_ref().unwrap(),
            "Pure error" => a.pure_error.as_ref().unwrap(),
            "Cor total" => &a.cor_total,
            term => {
                let name = Term::parse(term, &names).unwrap().name(&names);
                a.term(&name).unwrap_or_else(|| panic!("no ANOVA row for {name}"))
            }
        };
        let what = |c: &str| format!("{anova_csv} {source} {c}");
        assert_printed(row.sum_of_squares, &rec[col("sum_of_squares")], &what("SS"));
        assert_eq!(row.df.to_string(), &rec[col("df")], "{}", what("df"));
        if !rec[col("mean_square")].is_empty() {
            assert_printed(row.mean_square.unwrap(), &rec[col("mean_square")], &what("MS"));
        }
        if !rec[col("F_value")].is_empty() {
            assert_printed(row.f_value.unwrap(), &rec[col("F_value")], &what("F"));
        }
        if !rec[col("p_value")].is_empty() {
            assert_p(row.p_value.unwrap(), &rec[col("p_value")], &what("p"));
        }
        checked += 1;
    }
    assert_eq!(checked, t.len());
}

/// Coefficients of DERIVED_regression_refits.csv for one equation: (term, published, full
/// refit, published-terms refit), as text.
fn derived(equation: &str) -> Vec<[String; 4]> {
    let text = std::fs::read_to_string(seed_file("DERIVED_regression_refits.csv")).unwrap();
    let mut rdr = csv::Reader::from_reader(text.as_bytes());
    rdr.records()
        .map(|r| r.unwrap())
        .filter(|r| &r[0] == equation)
        .map(|r| [r[2].to_string(), r[3].to_string(), r[4].to_string(), r[5].to_string()])
        .collect()
}

// ---------------------------------------------------------------- seed 001, CCD (Tables 5–7)

#[test]
fn seed001_table6_reproduces_table7_anova() {
    let s = fit_quadratic("001_T6_CCD_design_results.csv", &["H", "V"], "B");
    check_anova(&s, "001_T7_ANOVA_seeding_depth_B.csv");
    let a = s.anova();
    assert_printed(a.model.sum_of_squares, "62.76", "SS model");
    assert_printed(a.term("H").unwrap().sum_of_squares, "35.38", "SS H");
    assert_printed(a.term("V").unwrap().sum_of_squares, "23.91", "SS V");
    assert_printed(a.term("H*V").unwrap().sum_of_squares, "2.10", "SS HV");
    assert_printed(a.residual.sum_of_squares, "0.6957", "SS residual");
    assert_printed(a.pure_error.as_ref().unwrap().sum_of_squares, "0.5920", "SS pure error");
    assert_printed(a.cor_total.sum_of_squares, "63.45", "SS cor total");
    // The paper's R² 0.99 and adjusted R² 0.98 (Section 3.1.2).
    assert_printed(s.statistics().r_squared, "0.99", "R²");
    assert_printed(s.statistics().adj_r_squared, "0.98", "adjusted R²");
}

#[test]
fn seed001_partial_not_sequential_ss_reproduce_table7() {
    let data = table("001_T6_CCD_design_results.csv").dataset(&["H", "V"], "B").unwrap();
    let coding = data.infer_factors().unwrap();
    let seq = ResponseSurface::fit_order(&data, &coding, ModelOrder::Quadratic, SumOfSquares::Sequential).unwrap();
    let part = ResponseSurface::fit_order(&data, &coding, ModelOrder::Quadratic, SumOfSquares::Partial).unwrap();
    // Sequential SS add up to the model SS; H^2 entered before V^2 takes 1.36 + share of V^2.
    let total: f64 = seq.anova().terms.iter().map(|r| r.sum_of_squares).sum();
    assert!((total - seq.anova().model.sum_of_squares).abs() < 1e-9);
    let h2_seq = seq.anova().term("H^2").unwrap().sum_of_squares;
    let h2_part = part.anova().term("H^2").unwrap().sum_of_squares;
    eprintln!("sequential H^2 {h2_seq}, partial H^2 {h2_part}");
    assert_printed(h2_part, "1.36", "partial SS H^2");
    assert!((h2_seq - 1.36).abs() > 0.005, "sequential SS H^2 {h2_seq} would also print 1.36");
}

#[test]
fn seed001_seeding_depth_equation_in_natural_units() {
    let s = fit_quadratic("001_T6_CCD_design_results.csv", &["H", "V"], "B");
    for [term, published, full, _] in derived("001 B") {
        let v = s.natural_coefficient(&term).unwrap();
        assert_printed(v, &full, &format!("B full refit {term}"));
        if !published.is_empty() {
            assert_printed(v, &published, &format!("B published {term}"));
        }
    }
    // CHECKS.md C1-8: the full model at H = 29 gives 23.28 … 27.35 mm (printed 23.3–27.3).
    assert_printed(s.predict(&[29.0, 1.5]).unwrap(), "23.28", "B(29, 1.5)");
    assert_printed(s.predict(&[29.0, 7.5]).unwrap(), "27.35", "B(29, 7.5)");
}

#[test]
fn seed001_backward_elimination_drops_v2_and_refits() {
    let s = fit_quadratic("001_T6_CCD_design_results.csv", &["H", "V"], "B");
    let (reduced, removed) = s.eliminate(0.05, true).unwrap();
    assert_eq!(removed.len(), 1);
    assert_eq!(removed[0].term, "V^2");
    assert_p(removed[0].p_value, "0.6017", "p V^2");
    assert_eq!(reduced.term_names(), ["Intercept", "H", "V", "H*V", "H^2"]);
    for [term, _, _, refit] in derived("001 B") {
        if refit != "(dropped)" {
            assert_printed(reduced.natural_coefficient(&term).unwrap(), &refit, &format!("B reduced refit {term}"));
        }
    }
}

#[test]
fn seed001_seeding_depth_optimum() {
    let s = fit_quadratic("001_T6_CCD_design_results.csv", &["H", "V"], "B");
    let bounds = [(27.5, 32.5), (1.5, 7.5)];
    // B = 25 mm is reached on a whole curve of (H, V); the paper's point (28.54, 4.54) keeps
    // the forward speed at its centre value. The second goal says exactly that.
    let opt = optimize_desirability(&[Criterion::target(&s, 25.0), Criterion::factor(1, Goal::Target(4.5))], &bounds)
        .unwrap();
    let h = opt.factor("H").unwrap();
    let v = opt.factor("V").unwrap();
    eprintln!("B target with V target: {opt:?}");
    assert!((opt.value("B").unwrap() - 25.0).abs() < 1e-3);
    assert!((h - 28.54).abs() <= 0.02 * 5.0, "H {h} vs 28.54");
    assert!((v - 4.54).abs() <= 0.02 * 6.0, "V {v} vs 4.54");
    // The paper's own point lies on the B = 25 curve of the full model (CHECKS.md C1-8).
    assert_printed(s.predict(&[28.54, 4.54]).unwrap(), "25.00", "B(28.54, 4.54)");
    // The target alone: every local search ends on the B = 25 curve; of those end points the
    // one nearest the centre of the bounds is returned.
    let alone = optimize_response(&s, Goal::Target(25.0), &bounds).unwrap();
    eprintln!("B target alone: {alone:?}");
    assert!((alone.value("B").unwrap() - 25.0).abs() < 1e-6);
}

// ---------------------------------------------------------------- seed 001, BBD (Tables 8–11)

#[test]
fn seed001_table9_reproduces_table10_covering_mass() {
    let s = fit_quadratic("001_T9_BBD_design_results.csv", &["L", "N", "V"], "M");
    check_anova(&s, "001_T10_ANOVA_covering_mass_M.csv");
}

#[test]
fn seed001_table9_reproduces_table11_covering_cv() {
    let s = fit_quadratic("001_T9_BBD_design_results.csv", &["L", "N", "V"], "CV");
    check_anova(&s, "001_T11_ANOVA_covering_CV.csv");
}

#[test]
fn seed001_covering_equations_full_and_reduced() {
    for (response, eq, dropped) in [("M", "001 M", vec!["L*N", "L*V", "N*V"]), ("CV", "001 CV", vec!["L*N", "L*V"])] {
        let s = fit_quadratic("001_T9_BBD_design_results.csv", &["L", "N", "V"], response);
        for [term, _, full, _] in derived(eq) {
            assert_printed(s.natural_coefficient(&term).unwrap(), &full, &format!("{eq} full {term}"));
        }
        let (reduced, removed) = s.eliminate(0.05, true).unwrap();
        let mut gone: Vec<String> = removed.iter().map(|r| r.term.clone()).collect();
        gone.sort();
        assert_eq!(gone, dropped, "{eq} eliminated terms");
        for [term, _, _, refit] in derived(eq) {
            if refit != "(dropped)" {
                assert_printed(reduced.natural_coefficient(&term).unwrap(), &refit, &format!("{eq} reduced {term}"));
            }
        }
    }
}

#[test]
fn seed001_covering_optimum_by_desirability() {
    let m = fit_quadratic("001_T9_BBD_design_results.csv", &["L", "N", "V"], "M");
    let cv = fit_quadratic("001_T9_BBD_design_results.csv", &["L", "N", "V"], "CV");
    let bounds = [(40.0, 60.0), (250.0, 350.0), (1.5, 7.5)];
    let opt = optimize_desirability(&[Criterion::maximize(&m), Criterion::minimize(&cv)], &bounds).unwrap();
    eprintln!("covering optimum: {opt:?}");
    let (l, n, v) = (opt.factor("L").unwrap(), opt.factor("N").unwrap(), opt.factor("V").unwrap());
    assert!((l - 55.3).abs() <= 0.02 * 20.0, "L {l} vs 55.3");
    assert!((n - 350.0).abs() <= 0.02 * 100.0, "N {n} vs 350");
    assert!((v - 3.2).abs() <= 0.02 * 6.0, "V {v} vs 3.2");
    assert!((opt.value("M").unwrap() - 134.3).abs() <= 1.0, "M {:?}", opt.value("M"));
    assert!((opt.value("CV").unwrap() - 8.88).abs() <= 0.3, "CV {:?}", opt.value("CV"));
    // CHECKS.md C1-10/11: the full models at the paper's optimum.
    assert_printed(m.predict(&[55.3, 350.0, 3.2]).unwrap(), "134.3", "M at the optimum");
    assert_printed(cv.predict(&[55.3, 350.0, 3.2]).unwrap(), "8.9", "CV at the optimum");
}

// ---------------------------------------------------------------- seed 002 (Tables 2–3, Eq. 5)

fn seed002() -> ResponseSurface {
    let data = table("002_T3_design_results.csv")
        .dataset(&["A=A_coded_L_ky", "B=B_coded_L_kz", "C=C_coded_delta"], "CVSC")
        .unwrap();
    let coding = data.infer_factors().unwrap();
    for f in &coding {
        assert_eq!((f.low, f.high), (-1.0, 1.0), "factorial runs code ±1");
    }
    ResponseSurface::fit_order(&data, &coding, ModelOrder::Quadratic, SumOfSquares::Partial).unwrap()
}

#[test]
fn seed002_eq5_coefficients_and_lack_of_fit() {
    let s = seed002();
    let expected = [
        ("Intercept", "16.8646"),
        ("A", "-1.46183"),
        ("B", "-2.3221"),
        ("C", "-5.82622"),
        ("AB", "0.2875"),
        ("AC", "2.1375"),
        ("BC", "0.6875"),
        ("A^2", "1.98483"),
        ("B^2", "0.341216"),
        ("C^2", "3.36335"),
    ];
    for (term, value) in expected {
        assert_printed(s.coefficient(term).unwrap(), value, &format!("Eq. 5 {term}"));
    }
    // The published, rounded Eq. 5 (002_eq5_CVSC_regression.csv): every coefficient is the
    // refit rounded to its printed digits, except the intercept (16.8646 printed 16.87) and B²
    // (0.341216 printed 0.3408), which are off by 0.5 and 4.2 units of their last digit.
    let text = std::fs::read_to_string(seed_file("002_eq5_CVSC_regression.csv")).unwrap();
    let mut rdr = csv::Reader::from_reader(text.as_bytes());
    let mut not_rounded = Vec::new();
    for r in rdr.records() {
        let r = r.unwrap();
        let (term, printed) = (r[3].to_string(), r[4].to_string());
        let v = s.coefficient(&term).unwrap();
        let p: f64 = printed.parse().unwrap();
        let unit = 10f64.powi(-(printed.split_once('.').map_or(0, |(_, d)| d.len()) as i32));
        assert!((v - p).abs() <= 5.0 * unit + 1e-12, "published Eq. 5 {term}: {v} vs {printed}");
        if (v - p).abs() > 0.5 * unit + 1e-12 {
            not_rounded.push(term);
        }
    }
    assert_eq!(not_rounded, ["intercept", "B^2"]);
    let a = s.anova();
    let lof = a.lack_of_fit.as_ref().unwrap();
    assert_printed(lof.f_value.unwrap(), "15.1", "lack-of-fit F");
    assert_printed(lof.p_value.unwrap(), "0.005", "lack-of-fit p");
    assert!(lof.p_value.unwrap() < 0.05, "lack of fit is significant");
    assert_printed(a.model.f_value.unwrap(), "8.04", "model F");
    assert_printed(a.model.p_value.unwrap(), "0.0016", "model p");
    assert_printed(s.statistics().r_squared, "0.879", "R²");
    assert_printed(a.residual.sum_of_squares, "112.07", "residual SS");
    assert_printed(a.pure_error.as_ref().unwrap().sum_of_squares, "6.953", "pure error SS");
}

#[test]
fn seed002_optimum_minimises_cvsc() {
    let s = seed002();
    let opt = optimize_response(&s, Goal::Minimize, &[(-1.0, 1.0); 3]).unwrap();
    eprintln!("002 optimum: {opt:?}");
    assert_printed(opt.value("CVSC").unwrap(), "12.89", "CVSC minimum");
    assert_printed(opt.factor("A").unwrap(), "-0.14", "A");
    assert_printed(opt.factor("B").unwrap(), "1.00", "B");
    assert_printed(opt.factor("C").unwrap(), "0.81", "C");
    // Decoded with Table 2 (L_ky = 125 + 15A, L_kz = 240 + 12B): 122.90 mm, 252.00 mm.
    let l_ky = Factor::from_centre_step("L_ky", 125.0, 15.0).unwrap();
    let l_kz = Factor::from_centre_step("L_kz", 240.0, 12.0).unwrap();
    assert_printed(l_ky.decode(-0.14), "122.90", "L_ky");
    assert_printed(l_kz.decode(opt.factor("B").unwrap()), "252.00", "L_kz");
}

// ---------------------------------------------------------------- designs (Tables 5, 8, 2)

fn multiset(runs: &[Vec<f64>], decimals: &[usize]) -> Vec<String> {
    let mut v: Vec<String> = runs
        .iter()
        .map(|r| r.iter().zip(decimals).map(|(x, &d)| format!("{x:.d$}")).collect::<Vec<_>>().join(","))
        .collect();
    v.sort();
    v
}

#[test]
fn ccd_k2_matches_seed001_tables_5_and_6() {
    let h = Factor::from_centre_step("H", 30.0, 2.5).unwrap();
    let v = Factor::from_centre_step("V", 4.5, 2.12).unwrap();
    let d = Design::central_composite(vec![h.clone(), v.clone()], Alpha::Rotatable, 5).unwrap();
    assert_eq!(d.len(), 4 + 4 + 5);
    assert_printed(rotatable_alpha(2), "1.414", "alpha k=2");
    // Table 5: coded level → natural H and V, as printed.
    let t5 = table("001_T5_CCD_levels.csv");
    let coded = t5.numeric_column("coded_level").unwrap();
    let hs = t5.numeric_column("H").unwrap();
    let vs = t5.numeric_column("V").unwrap();
    let text = std::fs::read_to_string(seed_file("001_T5_CCD_levels.csv")).unwrap();
    let mut rdr = csv::Reader::from_reader(text.as_bytes());
    for (i, r) in rdr.records().enumerate() {
        let r = r.unwrap();
        // ±1.414 is the printed α; the design uses (2^2)^{1/4} exactly.
        let x = if coded[i].abs() > 1.0 { coded[i].signum() * rotatable_alpha(2) } else { coded[i] };
        assert_printed(h.decode(x), &r[1], "Table 5 H");
        assert_printed(v.decode(x), &r[2], "Table 5 V");
        assert!((h.encode(hs[i]) - x).abs() < 0.015 && (v.encode(vs[i]) - x).abs() < 0.015);
    }
    // Table 6: the same 13 runs, as printed (H to 0.1 mm, V to 0.01 km/h).
    let t6 = table("001_T6_CCD_design_results.csv").dataset(&["H", "V"], "B").unwrap();
    assert_eq!(multiset(&d.runs(), &[1, 2]), multiset(&t6.x, &[1, 2]));
}

#[test]
fn bbd_k3_matches_seed001_tables_8_and_9() {
    let t8 = table("001_T8_BBD_levels.csv");
    let lo = t8.numeric_column("level_minus1").unwrap();
    let hi = t8.numeric_column("level_plus1").unwrap();
    let names = ["L", "N", "V"];
    let factors: Vec<Factor> = (0..3).map(|i| Factor::new(names[i], lo[i], hi[i]).unwrap()).collect();
    let d = Design::box_behnken(factors, 5).unwrap();
    assert_eq!(d.len(), 12 + 5);
    assert_eq!(d.coded_runs().iter().filter(|r| r.iter().all(|&x| x == 0.0)).count(), 5);
    let t9 = table("001_T9_BBD_design_results.csv").dataset(&names, "M").unwrap();
    assert_eq!(multiset(&d.runs(), &[2, 2, 2]), multiset(&t9.x, &[2, 2, 2]));
    let four =
        Design::box_behnken((0..4).map(|i| Factor::new(format!("x{i}"), -1.0, 1.0).unwrap()).collect(), 3).unwrap();
    assert_eq!(four.len(), 24 + 3);
}

#[test]
fn ccd_k3_matches_seed002_tables_2_and_3() {
    let factors = vec![
        Factor::from_centre_step("L_ky", 125.0, 15.0).unwrap(),
        Factor::from_centre_step("L_kz", 240.0, 12.0).unwrap(),
        Factor::from_centre_step("delta", 15.0, 3.0).unwrap(),
    ];
    let d = Design::central_composite(factors.clone(), Alpha::Rotatable, 6).unwrap();
    assert_eq!(d.len(), 8 + 6 + 6);
    assert_printed(rotatable_alpha(3), "1.682", "alpha k=3");
    let t2 = table("002_T2_factor_codes.csv");
    let codes = t2.numeric_column("test_code").unwrap();
    for (j, col) in ["L_ky_mm", "L_kz_mm", "delta_deg"].iter().enumerate() {
        let printed = t2.numeric_column(col).unwrap();
        for (x, p) in codes.iter().zip(printed) {
            let x = if x.abs() > 1.0 { x.signum() * rotatable_alpha(3) } else { *x };
            // Table 2 prints the axial levels rounded to whole units (99.77 → 100).
            assert!((factors[j].decode(x) - p).abs() <= 0.5, "{col} at {x}: {} vs {p}", factors[j].decode(x));
        }
    }
    let t3 =
        table("002_T3_design_results.csv").dataset(&["A_coded_L_ky", "B_coded_L_kz", "C_coded_delta"], "CVSC").unwrap();
    let coded: Vec<Vec<f64>> = d.coded_runs().to_vec();
    assert_eq!(multiset(&coded, &[3, 3, 3]), multiset(&t3.x, &[3, 3, 3]));
    let face = Design::central_composite(factors, Alpha::FaceCentred, 1).unwrap();
    assert!(face.coded_runs().iter().flatten().all(|x| x.abs() <= 1.0));
}

#[test]
fn latin_hypercube_is_deterministic_and_stratified() {
    let factors: Vec<Factor> = vec![
        Factor::new("a", 0.0, 10.0).unwrap(),
        Factor::new("b", -5.0, 5.0).unwrap(),
        Factor::new("c", 1.0, 2.0).unwrap(),
    ];
    let a = Design::latin_hypercube(factors.clone(), 20, 42).unwrap();
    let b = Design::latin_hypercube(factors.clone(), 20, 42).unwrap();
    let c = Design::latin_hypercube(factors.clone(), 20, 43).unwrap();
    assert_eq!(a.runs(), b.runs());
    assert_ne!(a.runs(), c.runs());
    for i in 0..3 {
        let mut strata: Vec<usize> =
            a.coded_runs().iter().map(|r| ((r[i] + 1.0) / 2.0 * 20.0).floor() as usize).collect();
        strata.sort();
        assert_eq!(strata, (0..20).collect::<Vec<_>>(), "factor {i} has one run per stratum");
    }
    for run in a.runs() {
        for (x, f) in run.iter().zip(&factors) {
            assert!(*x >= f.low && *x <= f.high);
        }
    }
    let with_centre = Design::latin_hypercube(factors, 10, 1).unwrap().with_centre_points(2);
    assert_eq!(with_centre.len(), 12);
    assert_eq!(with_centre.runs()[11], vec![5.0, 0.0, 1.5]);
}

#[test]
fn full_factorial_and_single_factor_designs() {
    let f = vec![Factor::new("H", 25.0, 35.0).unwrap(), Factor::new("V", 1.5, 7.5).unwrap()];
    let ff = Design::full_factorial(f.clone(), &[3, 2]).unwrap();
    assert_eq!(ff.len(), 6);
    assert_eq!(ff.runs()[1], vec![30.0, 1.5]);
    let sf = Design::single_factor(f, 1, 5).unwrap();
    let v: Vec<f64> = sf.runs().iter().map(|r| r[1]).collect();
    assert_eq!(v, vec![1.5, 3.0, 4.5, 6.0, 7.5]);
    assert!(sf.runs().iter().all(|r| r[0] == 30.0));
}

// ---------------------------------------------------------------- intervals and the CLI report

#[test]
fn intervals_follow_the_leverage() {
    let s = fit_quadratic("001_T6_CCD_design_results.csv", &["H", "V"], "B");
    let data = s.data().clone();
    let p = s.interval(&data.x[0], 0.95).unwrap();
    let h = s.leverage()[0];
    assert!((p.std_error_mean.powi(2) - s.mean_square_residual() * h).abs() < 1e-12);
    assert!((p.mean - s.fitted()[0]).abs() < 1e-12);
    assert!(p.pi.0 < p.ci.0 && p.ci.1 < p.pi.1);
    // t(0.975, 7) = 2.3646.
    assert!(((p.ci.1 - p.mean) / p.std_error_mean - 2.364_624).abs() < 1e-4);
}

#[test]
fn cli_report_text_and_json() {
    let file = seed_file("001_T6_CCD_design_results.csv");
    let text = rsm_cli(&file, &["H,V".to_string()], "B", false).unwrap();
    eprintln!("{text}");
    for needle in [
        "Model",
        "62.76",
        "35.38",
        "23.91",
        "0.6957",
        "0.5920",
        "63.45",
        "Lack of Fit",
        "Pure Error",
        "Cor Total",
        "not significant",
        "H^2",
    ] {
        assert!(text.contains(needle), "report lacks `{needle}`:\n{text}");
    }
    let json = rsm_cli(&file, &["H".to_string(), "V".to_string()], "B", true).unwrap();
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert_printed(v["anova"]["model"]["sum_of_squares"].as_f64().unwrap(), "62.76", "JSON model SS");
    assert_eq!(v["model"], "quadratic");
    // A two-level factorial cannot carry squares: the CLI falls back to 2FI and says why.
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
    let f = dir.join("doe_factorial.csv");
    std::fs::write(&f, "a,b,y\n-1,-1,1\n1,-1,2\n-1,1,3\n1,1,5\n0,0,2.6\n0,0,2.9\n0,0,2.7\n0,0,2.8\n").unwrap();
    let text = rsm_cli(&f, &["a,b".to_string()], "y", false).unwrap();
    assert!(text.contains("Model: 2FI"), "{text}");
    assert!(text.contains("b^2"), "the note names the aliased term:\n{text}");
}

// ---------------------------------------------------------------- errors

#[test]
fn error_missing_column_lists_the_available_ones() {
    let file = seed_file("001_T6_CCD_design_results.csv");
    let e = rsm_cli(&file, &["H".to_string(), "Q".to_string()], "B", false).unwrap_err();
    let msg = e.to_string();
    assert!(matches!(e, DoeError::MissingColumn { .. }), "{msg}");
    assert!(
        msg.contains("001_T6_CCD_design_results.csv")
            && msg.contains("`Q`")
            && msg.contains("forward_speed_V_km_per_h"),
        "{msg}"
    );
    let e = rsm_cli(&file, &["H".to_string(), "V".to_string()], "Z", false).unwrap_err();
    assert!(e.to_string().contains("`Z`"), "{e}");
    // A short name is a `_`-token of exactly one header: `depth` finds seeding_depth_B_mm,
    // `30` (a token of no header) does not.
    assert!(rsm_cli(&file, &["H".to_string(), "V".to_string()], "depth", false).is_ok());
}

#[test]
fn error_non_numeric_cell_names_line_and_column() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
    let f = dir.join("doe_bad_cell.csv");
    std::fs::write(&f, "H,V,B\n27.5,2.38,22.6\n32.5,2.38,25.6\n27.5,six,24.6\n").unwrap();
    let e = rsm_cli(&f, &["H".to_string(), "V".to_string()], "B", false).unwrap_err();
    let msg = e.to_string();
    assert!(matches!(e, DoeError::NonNumeric { line: 4, .. }), "{msg}");
    assert!(
        msg.contains("line 4")
            && msg.contains("column `V`")
            && msg.contains("`six`")
            && msg.contains("doe_bad_cell.csv"),
        "{msg}"
    );
}

#[test]
fn error_too_few_runs_names_the_numbers() {
    let data = table("002_T3_design_results.csv")
        .dataset(&["A=A_coded_L_ky", "B=B_coded_L_kz", "C=C_coded_delta"], "CVSC")
        .unwrap();
    let few = Dataset::new(data.factor_names.clone(), data.x[..8].to_vec(), "CVSC", data.y[..8].to_vec()).unwrap();
    let coding = vec![
        Factor::new("A", -1.0, 1.0).unwrap(),
        Factor::new("B", -1.0, 1.0).unwrap(),
        Factor::new("C", -1.0, 1.0).unwrap(),
    ];
    let e = ResponseSurface::fit_order(&few, &coding, ModelOrder::Quadratic, SumOfSquares::Partial).unwrap_err();
    let msg = e.to_string();
    assert!(matches!(e, DoeError::TooFewRuns { terms: 10, needed: 11, runs: 8, .. }), "{msg}");
    assert!(
        msg.contains("10 terms")
            && msg.contains("at least 11 runs")
            && msg.contains("have 8")
            && msg.contains("`CVSC`"),
        "{msg}"
    );
    // Factorial plus centre runs: enough runs, but B^2 is aliased with A^2.
    let mut x = data.x[..8].to_vec();
    x.extend_from_slice(&data.x[14..]);
    let mut y = data.y[..8].to_vec();
    y.extend_from_slice(&data.y[14..]);
    let cube = Dataset::new(data.factor_names.clone(), x, "CVSC", y).unwrap();
    let e = ResponseSurface::fit_order(&cube, &coding, ModelOrder::Quadratic, SumOfSquares::Partial).unwrap_err();
    assert!(matches!(&e, DoeError::AliasedTerm { term, .. } if term == "B^2"), "{e}");
}
