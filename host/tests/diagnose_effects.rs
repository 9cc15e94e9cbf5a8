//! Each effect of the sprung-wheel catalog (examples/sprung-wheel/effects.toml), switched on in
//! the real simulator (the multibody unit packed into an FMU), changes the responses the way
//! its physics says:
//! - roughness (ISO 8608 profile heights × s): no vibration on the flat soil, a vibration that
//!   grows with the travel speed, and in proportion to s (a linear contact that does not lift
//!   off: the force is linear in the profile heights);
//! - wheel_slip: the meter turns (1 − s) times the rolling angle (v/R)(T − t_ramp/2) of the
//!   STEP5-ramped travel, nothing else changes;
//! - coarse_graining (particles of diameter d under the wheel): a vibration growing with d and
//!   with speed (the texture's frequency v/d and its slope × speed both grow);
//! - residue (a resisting force s on the wheel): the carriage's pull grows by s;
//! - extra_mass (wheel mass × (1 + s)): the soil carries s·m·g more, less what the downforce
//!   spring takes up as the wheel sinks (k_s/(k_s + k_p) of it);
//! - soil_site (stiffness × (1 + s)): a smaller sinkage, and the downforce spring pushing more
//!   by its stiffness × the sinkage saved;
//! - moisture_softening: nothing at the reference moisture 15 %, a softer soil (more sinkage)
//!   when wetter;
//! - slope (gravity tilted by s about the lateral axis, g_x = −9.81 s): the carriage's pull
//!   grows by the whole towed mass × 9.81 s.

use std::path::PathBuf;

use host::diagnose::{Catalog, FmuSimulator, Point, Simulator};
use host::pack::PackOptions;

#[test]
fn each_catalog_effect_changes_the_responses_as_its_physics_says() {
    let machine = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../examples/sprung-wheel");
    let catalog = Catalog::load(&machine).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let sim = FmuSimulator::new(catalog.clone(), dir.path(), 2, &PackOptions { quiet: true, ..PackOptions::default() })
        .unwrap();
    let e = |name: &str| catalog.effect_index(name).unwrap_or_else(|| panic!("no effect {name}"));
    let r = |name: &str| catalog.responses.iter().position(|x| x.name == name).unwrap();
    let point = |speed: f64, moisture: f64, effect: Option<(&str, f64)>| {
        let mut p: Point = catalog.point(vec![speed, moisture]);
        if let Some((n, s)) = effect {
            p.strengths[e(n)] = s;
        }
        p
    };
    let cases: Vec<Point> = vec![
        point(0.5, 15.0, None),
        point(2.0, 15.0, None),
        point(0.5, 25.0, None),
        point(0.5, 15.0, Some(("roughness", 1.0))),
        point(2.0, 15.0, Some(("roughness", 1.0))),
        point(2.0, 15.0, Some(("roughness", 2.0))),
        point(0.5, 15.0, Some(("wheel_slip", 0.1))),
        point(2.0, 15.0, Some(("wheel_slip", 0.1))),
        point(0.5, 15.0, Some(("coarse_graining", 5.0))),
        point(0.5, 15.0, Some(("coarse_graining", 15.0))),
        point(2.0, 15.0, Some(("coarse_graining", 15.0))),
        point(0.5, 15.0, Some(("residue", 30.0))),
        point(0.5, 15.0, Some(("extra_mass", 0.3))),
        point(0.5, 15.0, Some(("soil_site", 0.2))),
        point(0.5, 15.0, Some(("moisture_softening", 0.03))),
        point(0.5, 25.0, Some(("moisture_softening", 0.03))),
        point(0.5, 15.0, Some(("slope", 0.05))),
    ];
    let y = sim.evaluate(&cases).unwrap();
    let (force, arm, vib, pull, meter) = (r("force"), r("arm"), r("vib"), r("pull"), r("meter"));
    let (b05, b20, b05wet) = (&y[0], &y[1], &y[2]);
    // Unchanged: within 1e-4 of the response's measurement noise.
    let noise: Vec<f64> = catalog.responses.iter().map(|x| x.noise.unwrap()).collect();
    let same = |a: &[f64], b: &[f64], skip: &[usize]| {
        for k in 0..a.len() {
            if !skip.contains(&k) {
                assert!((a[k] - b[k]).abs() <= 1e-4 * noise[k], "response {k}: {} vs {}", a[k], b[k]);
            }
        }
    };
    // The flat soil: no vibration once the ramp's transient has died out.
    assert!(b05[vib] < 0.05 && b20[vib] < 0.05, "baseline vibration {} {}", b05[vib], b20[vib]);

    // Roughness: grows with speed, linear in the heights.
    let (r05, r20, r20x2) = (&y[3], &y[4], &y[5]);
    assert!(
        r05[vib] > 0.5 && r20[vib] > 5.0 * r05[vib],
        "roughness vib {} at 0.5 m/s, {} at 2 m/s",
        r05[vib],
        r20[vib]
    );
    assert!((r20x2[vib] / r20[vib] - 2.0).abs() < 0.02, "vib at 2x the heights: {} vs {}", r20x2[vib], r20[vib]);
    same(r05, b05, &[force, arm, vib, pull]);

    // Slip: the meter's angle is (1 − s)(v/R)(T − t_ramp/2), T = 0.7 s, t_ramp = 0.15 s, R = 0.15 m.
    for (v, base, slip) in [(0.5, b05, &y[6]), (2.0, b20, &y[7])] {
        let rolling = v / 0.15 * (0.7 - 0.075);
        assert!((base[meter] - rolling).abs() < 1e-6 * rolling, "meter {} vs {rolling}", base[meter]);
        assert!(
            (slip[meter] - 0.9 * rolling).abs() < 1e-6 * rolling,
            "slipping meter {} vs {}",
            slip[meter],
            0.9 * rolling
        );
        same(slip, base, &[meter]);
    }

    // Coarse-graining: vibration growing with the particle size and the speed.
    let (g5, g15, g15fast) = (&y[8], &y[9], &y[10]);
    assert!(g5[vib] > 1.0 && g15[vib] > 2.0 * g5[vib], "grain vib {} (5 mm), {} (15 mm)", g5[vib], g15[vib]);
    assert!(g15fast[vib] > 1.5 * g15[vib], "grain vib {} at 2 m/s vs {} at 0.5", g15fast[vib], g15[vib]);
    assert_eq!(g5[meter], b05[meter]);

    // Residue: the pull grows by the resisting force.
    let res = &y[11];
    assert!((res[pull] - b05[pull] - 30.0).abs() < 0.3, "pull {} vs {} + 30", res[pull], b05[pull]);

    // Extra mass: 0.3 × 11.5 kg × g more weight at the wheel centre, shared by the soil
    // (150 kN/m) and the downforce spring (4 kN/m, which pushes less as the wheel sinks): the
    // soil carries the fraction k_s/(k_s + k_p) of it.
    let m = &y[12];
    let dw = 0.3 * 11.5 * 9.81 * 150e3 / (150e3 + 4e3);
    assert!((m[force] - b05[force] - dw).abs() < 0.005 * dw, "force {} vs {} + {dw}", m[force], b05[force]);

    // Another site's stiffer soil: the same load, less sinkage (the arm rises: its angle falls
    // with sinkage as the wheel hangs below the pivot).
    let site = &y[13];
    // The downforce spring (4 kN/m) pushes more by k_p × the smaller sinkage F/k_s − F/(1.2 k_s).
    let more = 4e3 * b05[force] * (1.0 / 150e3 - 1.0 / 180e3);
    assert!((site[force] - b05[force] - more).abs() < 0.1 * more, "force {} vs {} + {more}", site[force], b05[force]);
    let softer_arm = b05wet[arm] - b05[arm];
    assert!(softer_arm.abs() > 1e-5, "the calibrated moisture law changes the sinkage: {softer_arm}");
    assert!((site[arm] - b05[arm]) * softer_arm < 0.0, "stiffer soil moves the arm against softer soil");

    // Moisture softening: nothing at 15 %, softer (same direction as the calibrated law) when wet.
    same(&y[14], b05, &[]);
    let wet = &y[15];
    assert!((wet[arm] - b05wet[arm]) * softer_arm > 0.0, "wet arm {} vs {}", wet[arm], b05wet[arm]);
    assert!((wet[arm] - b05wet[arm]).abs() > 0.5 * softer_arm.abs());

    // Slope: uphill by 0.05 rad the travel drive lifts carriage, wheel and rim (20 + 11.5 +
    // 0.5 kg) along g_x = −9.81 × 0.05 m/s²: the pull grows by their weight component.
    let up = &y[16];
    let dp = (20.0 + 11.5 + 0.5) * 9.81 * 0.05;
    assert!((up[pull] - b05[pull] - dp).abs() < 0.01 * dp, "pull {} vs {} + {dp}", up[pull], b05[pull]);
}
