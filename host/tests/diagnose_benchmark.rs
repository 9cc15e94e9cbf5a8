//! The blind benchmark of the gap diagnosis at small size on the real simulator: the
//! sprung-wheel machine (examples/sprung-wheel, the multibody unit packed into an FMU and run
//! by the host) with one campaign per case (nothing hidden, each of the seven catalog effects,
//! a rescaled calibrated parameter). Every campaign whose held-out signal is at least 1.5
//! times the noise must be answered right: the hidden identifiable effect identified, a
//! confounded truth flagged, no claim when nothing is missing; WHERE must name the factor the
//! effect acts through; the 90 % intervals must cover most held-out values. Then the
//! `seedsim diagnose` command on one campaign's CSV writes report.json (where, which, how_far)
//! and report.md with plots, the same bytes twice.

use std::path::PathBuf;
use std::process::Command;

use host::diagnose::{benchmark, Catalog, FmuSimulator, Options};
use host::pack::PackOptions;

fn machine() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../examples/sprung-wheel")
}

#[test]
fn the_blind_benchmark_meets_its_targets_on_a_small_set() {
    let dir = tempfile::tempdir().unwrap();
    let catalog = Catalog::load(&machine()).unwrap();
    let cache = dir.path().join("cache");
    let sim = FmuSimulator::new(catalog, &cache, 2, &PackOptions { quiet: true, ..PackOptions::default() }).unwrap();
    let out = dir.path().join("bench");
    let b = benchmark::run(&sim, 10, 1, 1.0, &out, &Options::default()).unwrap();
    println!("{}", std::fs::read_to_string(out.join("benchmark.md")).unwrap());
    println!("{} simulations", sim.runs());
    for c in &b.campaigns {
        if c.snr >= 1.5 || c.truth.effect.is_none() && c.truth.rescaled.is_none() {
            assert!(
                c.correct,
                "campaign {}: hidden {:?} / {:?}, verdict {} ({:?})",
                c.campaign, c.truth.effect, c.truth.rescaled, c.verdict, c.chosen
            );
        }
        if let Some(f) = &c.expected_factor {
            if c.snr >= 1.5 || f == "none" {
                assert_eq!(&c.localized, f, "campaign {}", c.campaign);
            }
        }
        if c.correct && c.verdict == "identified" {
            assert!(c.reduction > 0.5, "campaign {}: reduction {}", c.campaign, c.reduction);
        }
    }
    let s = &b.summary;
    assert!(s.coverage90 > 0.75 && s.coverage90 <= 1.0, "coverage {}", s.coverage90);
    assert_eq!(s.false_claims.0, 0.0);
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("benchmark.json")).unwrap()).unwrap();
    assert_eq!(json["campaigns"].as_array().unwrap().len(), 10);

    // The command on campaign 2's measurements, twice, from the same cache: same report.
    let csv = benchmark::campaign_dir(&out, 1).join("measured.csv");
    let truth = std::fs::read_to_string(benchmark::campaign_dir(&out, 1).join("truth.json")).unwrap();
    let mut reports = Vec::new();
    for k in 0..2 {
        let report = dir.path().join(format!("report{k}"));
        let o = Command::new(env!("CARGO_BIN_EXE_seedsim"))
            .arg("diagnose")
            .arg(machine())
            .arg("--measured")
            .arg(&csv)
            .args(["--holdout", &b.campaigns[1].holdout, "--jobs", "2"])
            .arg("--out")
            .arg(&report)
            .arg("--cache")
            .arg(&cache)
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let text = std::fs::read_to_string(report.join("report.json")).unwrap();
        let j: serde_json::Value = serde_json::from_str(&text).unwrap();
        for key in ["where", "which", "how_far"] {
            assert!(!j[key].is_null(), "report.json lacks {key}");
        }
        assert!(j["how_far"]["gap_before"].is_number() && j["how_far"]["reduction_interval"].is_array());
        assert!(j["which"]["candidates"][0]["effect"].is_string());
        let md = std::fs::read_to_string(report.join("report.md")).unwrap();
        assert!(md.contains("## Where") && md.contains("plots/ranking.png"));
        assert!(report.join("plots/heldout.png").is_file() && report.join("plots/residuals_speed.png").is_file());
        reports.push(text);
    }
    assert_eq!(reports[0], reports[1]);
    // The diagnosis named the hidden effect of campaign 2 from its CSV alone.
    let t: serde_json::Value = serde_json::from_str(&truth).unwrap();
    let j: serde_json::Value = serde_json::from_str(&reports[0]).unwrap();
    if b.campaigns[1].snr >= 1.5 {
        assert_eq!(j["which"]["effect"], t["effect"]);
    }

    // A catalog naming a parameter the model does not have is refused, naming it.
    let text = std::fs::read_to_string(machine().join("effects.toml"))
        .unwrap()
        .replace("mbd.residue.force.x", "mbd.residue.forse.x");
    let bad = Catalog::from_toml(&text, &machine().join("effects.toml")).unwrap();
    let e =
        FmuSimulator::new(bad, &dir.path().join("cache2"), 1, &PackOptions { quiet: true, ..PackOptions::default() })
            .err()
            .expect("an unknown parameter")
            .to_string();
    assert!(e.contains("effects.toml") && e.contains("'mbd.residue.forse.x'") && e.contains("residue.force.x"), "{e}");
}
