//! The examples' table → CSV → PNG path on sweep folders of the layout each table.py reads
//! (`tests/fixtures/example-sweeps/`, written by its make.py: a few rows of round numbers): each
//! sweep script, run with SKIP_SWEEP=1, writes its comparison CSV, with our measures worked out
//! by hand from the fixture beside the paper's values (`/work/shared/data/seeds`), and draws
//! its PNGs with `seedsim plot --csv`. Needs python3 (standard library only).

use std::path::{Path, PathBuf};
use std::process::Command;

fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap().to_owned()
}

/// Copies the fixture of `example` into a temporary folder and runs the example's sweep
/// script there with SKIP_SWEEP=1; returns the folder (kept alive by the TempDir).
fn run_script(example: &str, script: &str, args_before_out: &[&str]) -> (tempfile::TempDir, PathBuf) {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join(example);
    copy_dir(&Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/example-sweeps").join(example), &out);
    let mut cmd = Command::new("sh");
    cmd.arg(format!("examples/{example}/{script}")).args(args_before_out).arg(&out);
    let o = cmd
        .current_dir(workspace())
        .env("SKIP_SWEEP", "1")
        .env("SEEDSIM", env!("CARGO_BIN_EXE_seedsim"))
        .output()
        .expect("sh and python3 are needed for the examples' scripts");
    assert!(
        o.status.success(),
        "{example}/{script} failed:\n{}\n{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
    (tmp, out)
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        if e.file_type().unwrap().is_dir() {
            copy_dir(&e.path(), &to.join(e.file_name()));
        } else {
            std::fs::copy(e.path(), to.join(e.file_name())).unwrap();
        }
    }
}

/// A CSV (no quoted cells) as its header and rows.
fn table(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut lines = text.lines().map(|l| l.split(',').map(str::to_owned).collect::<Vec<_>>());
    (lines.next().unwrap(), lines.collect())
}

/// The cell of `column` in the row whose `keys` columns hold the given values.
fn cell(path: &Path, keys: &[(&str, &str)], column: &str) -> String {
    let (header, rows) = table(path);
    let at = |c: &str| {
        header.iter().position(|h| h == c).unwrap_or_else(|| panic!("{}: no column {c}: {header:?}", path.display()))
    };
    let row = rows
        .iter()
        .find(|r| keys.iter().all(|(k, v)| r[at(k)] == *v))
        .unwrap_or_else(|| panic!("{}: no row {keys:?}", path.display()));
    row[at(column)].clone()
}

fn value(path: &Path, keys: &[(&str, &str)], column: &str) -> f64 {
    let c = cell(path, keys, column);
    c.parse().unwrap_or_else(|_| panic!("{}: {column} at {keys:?} is '{c}'", path.display()))
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-4 * b.abs().max(1.0)
}

/// Each of `names` is a PNG in `dir`, of some size.
fn pngs(dir: &Path, names: &[&str]) {
    for n in names {
        let p = dir.join(format!("{n}.png"));
        let b = std::fs::read(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
        assert!(b.len() > 2000 && b.starts_with(b"\x89PNG\r\n\x1a\n"), "{}: {} bytes", p.display(), b.len());
    }
}

#[test]
fn covering_discs_table_csv_and_plots() {
    let (_tmp, out) = run_script("covering-discs", "sweep.sh", &[]);
    let c = out.join("compare.csv");
    let k = |a: &'static str, v: &'static str| [("opening angle [deg]", a), ("speed [m/s]", v)];
    // Run 0 (50 deg, 0.75 m/s): seeds 1 and 2 moved dx = -12 / -14 mm, dy = -20 mm after their
    // position at 0.2 s (-5, -4 mm from the drop, not counted).
    assert!(close(value(&c, &k("50", "0.75"), "vertical_after_covering_ours [mm]"), 13.0));
    assert!(close(value(&c, &k("50", "0.75"), "horizontal_after_covering_ours [mm]"), 20.0));
    assert!(close(value(&c, &k("50", "0.75"), "vertical_change_by_compaction_ours [mm]"), 0.0));
    // Largest particle speed (1 + i/10) q while the discs are over the ridges (q <= 0.95 m).
    assert!(close(value(&c, &k("70", "1.47"), "max_soil_speed_ours [m/s]"), 1.3 * 0.9));
    // Seed 000 Section 3.1: 1.49 and 1.96 m/s at 0.75 and 1.47 m/s.
    assert!(close(value(&c, &k("50", "0.75"), "max_soil_speed_paper [m/s]"), 1.49));
    assert!(close(value(&c, &k("70", "1.47"), "max_soil_speed_paper [m/s]"), 1.96));
    assert!(close(value(&c, &k("70", "1.47"), "sowing_depth_paper_max [mm]"), 50.0));
    let dir = out.join("plots");
    let names =
        ["displacement_vs_speed", "displacement_vs_angle", "compaction_vs_speed", "sowing_depth", "max_soil_speed"];
    pngs(&dir, &names);
    // Drawn again from the same table: the same bytes.
    let first = std::fs::read(dir.join("max_soil_speed.png")).unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_seedsim"))
        .args(["plot", "--csv", c.to_str().unwrap(), "--x", "speed [m/s]", "--group", "opening angle [deg]"])
        .args([
            "--y",
            "max_soil_speed_ours [m/s],max_soil_speed_paper [m/s]",
            "--ylabel",
            "largest soil particle speed [m/s]",
        ])
        .args([
            "--title",
            "Largest soil particle speed (Section 3.1)",
            "--out",
            dir.join("again.png").to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(first, std::fs::read(dir.join("again.png")).unwrap(), "sweep.sh's chart and the same command differ");
}

#[test]
fn double_press_tables_csv_and_plots() {
    let (_tmp, out) = run_script("double-press", "sweep.sh", &[]);
    // Fixture: B = H - 5 mm + V / 10; field M = 120 g + V, CV = 4 V; BBD M = 100 g + V.
    let f = out.join("compare-field.csv");
    assert!(close(value(&f, &[("V [km/h]", "4.5")], "B_ours [mm]"), 26.5));
    assert!(close(value(&f, &[("V [km/h]", "4.5")], "M_ours [g]"), 124.5));
    assert!(close(value(&f, &[("V [km/h]", "7.5")], "CV_ours [%]"), 30.0));
    // Seed 001 Table 12 (field): 25.7 mm, 143.2 g at 4.5 km/h; 72 % qualified at 7.5 km/h.
    assert!(close(value(&f, &[("V [km/h]", "4.5")], "B_field [mm]"), 25.7));
    assert!(close(value(&f, &[("V [km/h]", "4.5")], "M_field [g]"), 143.2));
    assert!(close(value(&f, &[("V [km/h]", "7.5")], "Q_field [%]"), 72.0));
    let c = out.join("compare-ccd.csv");
    assert!(close(value(&c, &[("run", "1")], "B_ours [mm]"), 27.5 - 5.0 + 0.238));
    assert!(close(value(&c, &[("run", "1")], "B_paper [mm]"), 22.6));
    // A Table 6 point the fixture did not run: the paper's value, ours empty.
    assert_eq!(cell(&c, &[("H [mm]", "26.5")], "B_ours [mm]"), "");
    let b = out.join("compare-bbd.csv");
    assert!(close(value(&b, &[("run", "1")], "M_ours [g]"), 101.5));
    assert!(close(value(&b, &[("run", "1")], "M_paper [g]"), 95.85));
    let names = [
        "field_depth",
        "field_qualified",
        "field_mass",
        "field_cv",
        "ccd_depth_vs_H",
        "ccd_depth_vs_V",
        "bbd_mass_vs_V",
        "bbd_cv_vs_V",
    ];
    pngs(&out.join("plots"), &names);
}

#[test]
fn slope_adaptive_tables_csv_and_plots() {
    let (_tmp, out) = run_script("slope-adaptive", "paper_sweep.sh", &["examples/slope-adaptive"]);
    // Fixture: F_L = 200 + 100 rate, F_R = 200 - 100 rate [N]: asymmetry 200 rate / 200.
    let s = out.join("slope/compare.csv");
    let k = [("slope rate [rad/s]", "0.35")];
    assert!(close(value(&s, &k, "F_L_mean_ours [N]"), 235.0));
    assert!(close(value(&s, &k, "F_R_mean_ours [N]"), 165.0));
    assert!(close(value(&s, &k, "asymmetry_mean_ours [-]"), 0.35));
    assert_eq!(cell(&s, &k, "CVSC_ours [%]"), "", "no CVSC recorded, an empty cell");
    // Seed 002 Section 3.3: CVSC 15.46 % at 0.35 rad/s.
    assert!(close(value(&s, &k, "CVSC_paper [%]"), 15.46));
    let c = out.join("ccd/compare.csv");
    assert!(close(value(&c, &[("run", "1")], "CVSC_ours [%]"), 25.0));
    // Seed 002 Table 3: run 1 31.2 %; run 3 not in the fixture.
    assert!(close(value(&c, &[("run", "1")], "CVSC_paper [%]"), 31.2));
    assert_eq!(cell(&c, &[("run", "3")], "CVSC_ours [%]"), "");
    let names =
        ["force_vs_slope_rate", "force_std_vs_slope_rate", "asymmetry_vs_slope_rate", "cvsc_vs_slope_rate", "ccd_cvsc"];
    pngs(&out.join("plots"), &names);
}

#[test]
fn cavity_planter_tables_csv_and_plots() {
    let (_tmp, out) = run_script("cavity-planter", "sweep.sh", &[]);
    // Fixture: one insertion per former with F = (3, 4 + w / 2) N; travel 0.4 t, wheel 3 t.
    let e = out.join("compare-entry.csv");
    let k = |soil: &'static str, w: &'static str| [("soil", soil), ("water content [%]", w)];
    assert!(close(value(&e, &k("sandy soil", "1"), "entry_resistance_left_ours [N]"), 3f64.hypot(4.5)));
    assert!(close(value(&e, &k("sandy loam", "18"), "entry_resistance_right_ours [N]"), 3f64.hypot(13.0)));
    // Seed 003 Figs. 12-13: 57.99 N (sandy, left, 1 %), 49.18 N (sandy loam, right, 18 %).
    assert!(close(value(&e, &k("sandy soil", "1"), "entry_resistance_left_paper [N]"), 57.99));
    assert!(close(value(&e, &k("sandy loam", "18"), "entry_resistance_right_paper [N]"), 49.18));
    let s = out.join("compare-speed.csv");
    assert!(close(value(&s, &k("sandy soil", "1"), "speed_ours [mm/s]"), 400.0));
    assert!(close(value(&s, &k("sandy soil", "1"), "slip_ours [-]"), 1.0 - 0.4 / (3.0 * 0.16)));
    // Seed 003 Fig. 7: -420.035 mm/s on sandy soil at 1 % (its x axis points backward).
    assert!(close(value(&s, &k("sandy soil", "1"), "speed_paper [mm/s]"), 420.035));
    pngs(&out.join("plots"), &["entry_resistance_left", "entry_resistance_right", "speed", "slip"]);
}

#[test]
fn tree_planter_paddle_table_csv_and_plots() {
    let (_tmp, out) = run_script("tree-planter-paddle", "sweep.sh", &[]);
    // Fixture: |F| = 100 + 2 moisture + 50 speed [N] once in soil.
    let c = out.join("compare.csv");
    let k = |soil: &'static str, v: &'static str, m: &'static str| {
        [("soil", soil), ("speed [km/h]", v), ("moisture [%]", m)]
    };
    assert!(close(value(&c, &k("sandy", "1", "0"), "F_max_ours [N]"), 150.0));
    assert!(close(value(&c, &k("clay", "3", "50"), "F_mean_ours [N]"), 350.0));
    // Eqs. (1)-(4): F_a = F l_p D3 / (D1 l_a).
    assert!(close(value(&c, &k("sandy", "1", "0"), "F_transferred_ours [N]"), 150.0 * 0.08664 * 0.22 / (0.18 * 0.13)));
    // Seed 004 Table 2: sandy 1 km/h 0 %: 276 N and 225 N; clay 3 km/h 50 %: 445 N.
    assert!(close(value(&c, &k("sandy", "1", "0"), "F_max_paper [N]"), 276.0));
    assert!(close(value(&c, &k("sandy", "1", "0"), "F_transferred_paper [N]"), 225.0));
    assert!(close(value(&c, &k("clay", "3", "50"), "F_max_paper [N]"), 445.0));
    pngs(&out.join("plots"), &["max_force", "mean_force", "transferred_force"]);
}
