//! `seedsim plot --csv`: a chart of a CSV's columns is written as a PNG, the same CSV gives the
//! same bytes, and a missing column, a non-numeric cell and an empty file are refused with the
//! file and the column named.

use std::path::Path;
use std::process::{Command, Output};

fn seedsim(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_seedsim")).args(args).output().unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

const TABLE: &str = "\
angle [deg],speed [m/s],v_ours [mm],v_paper [mm]
50,0.75,12.5,14.0
50,1.47,20.1,
50,1.11,15.0,17.5
70,0.75,8.5,9.0
70,1.47,10.1,12.0
";

fn chart(csv: &Path, out: &Path, extra: &[&str]) -> Output {
    let mut args = vec![
        "plot",
        "--csv",
        csv.to_str().unwrap(),
        "--x",
        "speed [m/s]",
        "--y",
        "v_ours [mm],v_paper [mm]",
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    seedsim(&args)
}

#[test]
fn a_csv_chart_is_a_png_and_the_same_csv_gives_the_same_bytes() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("table.csv");
    std::fs::write(&csv, TABLE).unwrap();
    let (a, b) = (dir.path().join("plots/a.png"), dir.path().join("b.png"));
    for out in [&a, &b] {
        let o = chart(&csv, out, &["--group", "angle [deg]"]);
        assert!(o.status.success(), "{}", stderr(&o));
    }
    let bytes = std::fs::read(&a).unwrap();
    assert!(bytes.len() > 1000, "a PNG of {} bytes", bytes.len());
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    assert_eq!(bytes, std::fs::read(&b).unwrap(), "same CSV, other bytes");
    // Other data (a changed cell) draws another picture.
    std::fs::write(&csv, TABLE.replace("20.1", "25.1")).unwrap();
    let o = chart(&csv, &b, &["--group", "angle [deg]"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_ne!(bytes, std::fs::read(&b).unwrap());
    // Markers only, and no groups.
    let o = chart(&csv, &b, &["--kind", "points"]);
    assert!(o.status.success(), "{}", stderr(&o));
}

#[test]
fn a_csv_chart_refuses_a_missing_column_a_text_cell_and_an_empty_file() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("table.csv");
    let out = dir.path().join("x.png");
    std::fs::write(&csv, TABLE).unwrap();
    let o = seedsim(&[
        "plot",
        "--csv",
        csv.to_str().unwrap(),
        "--x",
        "speed [m/s]",
        "--y",
        "v_our [mm]",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(!o.status.success());
    let e = stderr(&o);
    assert!(e.contains("table.csv") && e.contains("no column 'v_our [mm]'") && e.contains("--y"), "{e}");
    assert!(e.contains("close names: v_ours [mm]"), "{e}");
    let o = chart(&csv, &out, &["--group", "soil"]);
    assert!(stderr(&o).contains("no column 'soil' (given to --group)"), "{}", stderr(&o));

    std::fs::write(&csv, TABLE.replace("15.0", "n/a")).unwrap();
    let e = stderr(&chart(&csv, &out, &[]));
    assert!(e.contains("table.csv: line 4, column 'v_ours [mm]': 'n/a' is not a number"), "{e}");

    std::fs::write(&csv, "").unwrap();
    let e = stderr(&chart(&csv, &out, &[]));
    assert!(e.contains("table.csv: no header row"), "{e}");
    std::fs::write(&csv, TABLE.lines().next().unwrap()).unwrap();
    let e = stderr(&chart(&csv, &out, &[]));
    assert!(e.contains("table.csv: no data rows"), "{e}");
    std::fs::write(&csv, "speed [m/s],v_ours [mm],v_paper [mm]\n1,,\n2,,\n").unwrap();
    let e = stderr(&chart(&csv, &out, &[]));
    assert!(e.contains("no point to draw"), "{e}");
    assert!(!out.exists(), "no PNG for a refused chart");

    // --csv without --x is a usage error naming it.
    let o = seedsim(&["plot", "--csv", csv.to_str().unwrap(), "--y", "a", "--out", "x.png"]);
    assert!(!o.status.success() && stderr(&o).contains("--x"), "{}", stderr(&o));
}
