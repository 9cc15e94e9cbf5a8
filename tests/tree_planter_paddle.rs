//! The covering paddle wheel of seed 004's tree planting machine, examples/tree-planter-paddle:
//! the multibody unit (towed carriage, free axle, wheel yawed 20°) coupled to the soil DEM unit,
//! run by the host at a reduced size (0.6 s instead of 0.9 s, 3 km/h). The trend directions the
//! paper states (seed 004, Results and Table 2) on a two-level subset: the soil force on the
//! paddle wheel rises with moisture in sand (0 % → 50 %, Table 1's rows), and is larger in sand
//! than in clay at the same moisture and speed; and the force transferred through the gear
//! train (Eqs. 1–4: D 180/180/220 mm, arm 130 mm) exceeds the 160 N gripper threshold, as in
//! every row of the paper's Table 2.

#[path = "support.rs"]
mod support;

use host::results::Run;

/// Working speed 3 km/h [m/s].
const SPEED_3KMH: f64 = 3.0 / 3.6;
/// Reduced stop time [s]: the wheel enters the bed at about 0.05 s and has turned past three
/// paddles by 0.6 s.
const STOP: f64 = 0.6;

/// Pack `examples/tree-planter-paddle/<file>` and run it at `moisture` [%] and `speed` [m/s].
fn run(file: &str, moisture: f64, speed: f64) -> Run {
    support::run_example(
        "tree-planter-paddle",
        file,
        STOP,
        &[("dem.soil.moisture", moisture), ("mbd.travel.speed", speed)],
    )
}

/// Peak |F| and mean |F| after first contact of the wheel's step-averaged soil force [N].
fn peak_and_mean(run: &Run) -> (f64, f64) {
    let f: Vec<Vec<f64>> = ["x", "y", "z"]
        .iter()
        .map(|a| run.signal(&format!("dem.wheel.force.{a}")).expect("wheel force recorded"))
        .collect();
    let mag: Vec<f64> = (0..f[0].len()).map(|i| (f[0][i].powi(2) + f[1][i].powi(2) + f[2][i].powi(2)).sqrt()).collect();
    let first = mag.iter().position(|m| *m > 0.0).expect("the wheel reaches the soil");
    let in_soil = &mag[first..];
    let peak = in_soil.iter().copied().fold(0.0, f64::max);
    (peak, in_soil.iter().sum::<f64>() / in_soil.len() as f64)
}

/// Force at the planting arm from the paddle force, seed 004 Eqs. (1)–(4): M1 = F_r l_p,
/// M3 = M1 D3/D1 (the intermediary gear cancels), F_a = M3 / l_a [N]. l_p = 86.64 mm is not in
/// the paper; CHECKS.md C4-1 back-solves it from Table 2.
fn transferred(f_r: f64) -> f64 {
    let (d1, d3, la, lp) = (0.18, 0.22, 0.13, 0.08664);
    f_r * lp * d3 / (d1 * la)
}

#[test]
fn paddle_force_rises_with_moisture_and_is_larger_in_sand() {
    let dry_sand = peak_and_mean(&run("system.toml", 0.0, SPEED_3KMH));
    let wet_sand = peak_and_mean(&run("system.toml", 50.0, SPEED_3KMH));
    let wet_clay = peak_and_mean(&run("system-clay.toml", 50.0, SPEED_3KMH));
    println!(
        "3 km/h, 0.6 s: sand 0 %: peak {:.1} N, mean {:.1} N; sand 50 %: peak {:.1} N, mean {:.1} N; clay 50 %: peak {:.1} N, mean {:.1} N",
        dry_sand.0, dry_sand.1, wet_sand.0, wet_sand.1, wet_clay.0, wet_clay.1
    );
    assert!(wet_sand.1 > dry_sand.1, "sand: mean force must rise with moisture: {} -> {} N", dry_sand.1, wet_sand.1);
    assert!(wet_sand.0 > dry_sand.0, "sand: peak force must rise with moisture: {} -> {} N", dry_sand.0, wet_sand.0);
    assert!(
        wet_sand.1 > wet_clay.1,
        "50 %: mean force must be larger in sand ({} N) than clay ({} N)",
        wet_sand.1,
        wet_clay.1
    );
    assert!(
        wet_sand.0 > wet_clay.0,
        "50 %: peak force must be larger in sand ({} N) than clay ({} N)",
        wet_sand.0,
        wet_clay.0
    );
    for (name, (peak, _)) in [("dry sand", dry_sand), ("wet sand", wet_sand), ("wet clay", wet_clay)] {
        let fa = transferred(peak);
        println!("{name}: transferred force {fa:.1} N against the 160 N gripper threshold");
        assert!(fa > 160.0, "{name}: transferred force {fa} N does not close the gripper (160 N)");
    }
}
