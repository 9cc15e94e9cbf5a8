//! The first coupled machine, examples/press-roller: the multibody unit (carriage, slide,
//! roller, 16.7 N/mm spring) coupled to the soil DEM unit through FMI, run by the host.
//! (a) At rest, the steady vertical soil force equals the spring force plus the weight the
//! soil carries, within 2 %. (b) Over communication steps h, h/2, h/4, h/8 the coupled result
//! converges; the observed order is printed. (c) Towed at 0.5 m/s the roller shows a rolling
//! resistance and a sinkage in the bands the example's README states.

#[path = "support.rs"]
mod support;

use host::system::AlgorithmKind;
use support::*;

const G: f64 = 9.81;

#[test]
fn at_rest_the_soil_carries_spring_force_plus_weight() {
    let run = run_variant(AlgorithmKind::GaussSeidel, 1e-3, 0.4, &[]);
    let (from, to) = (0.3, 0.4);
    let soil = mean_over(&run, "dem.roller.force.z", from, to);
    // Spring force is reported tension-positive: it pushes the slide down when negative.
    let spring = mean_over(&run, "mbd.press_spring.force", from, to);
    let expected = -spring + SOIL_BORNE_MASS * G;
    let err = (soil - expected) / expected;
    let z = signal(&run, "mbd.roller.pos.z");
    let drift = (z[z.len() - 1] - z[z.len() - 101]).abs();
    println!("static: soil Fz {soil:.4} N, spring {spring:.4} N (tension +), weight {:.4} N, expected {expected:.4} N, error {:.3} %, roller z drift over the last 0.1 s {drift:.2e} m", SOIL_BORNE_MASS * G, 100.0 * err);
    assert!(soil > 0.0, "the soil must carry the roller");
    assert!(err.abs() < 0.02, "force balance off by {:.2} %", 100.0 * err);
    assert!(drift < 2e-4, "the roller is not at rest: drift {drift} m");
}

#[test]
fn coupled_result_converges_with_the_communication_step() {
    // The drop of the roller onto the bed and its first rebound: 60 ms, Gauss–Seidel.
    let stop = 0.06;
    let steps = [2e-3, 1e-3, 5e-4, 2.5e-4];
    let runs: Vec<_> = steps.iter().map(|h| run_variant(AlgorithmKind::GaussSeidel, *h, stop, &[])).collect();
    // Quantities at t = stop: roller height, and the impulse the soil gave the roller.
    let z: Vec<f64> = runs.iter().map(|r| *signal(r, "mbd.roller.pos.z").last().unwrap()).collect();
    let impulse: Vec<f64> =
        runs.iter().zip(&steps).map(|(r, h)| signal(r, "dem.roller.force.z")[1..].iter().sum::<f64>() * h).collect();
    let mut report = String::from("h [s]        z(0.06) [m]          soil impulse [N s]\n");
    for k in 0..steps.len() {
        report += &format!("{:<12} {:<20.12} {:.9}\n", steps[k], z[k], impulse[k]);
    }
    for (name, y) in [("z", &z), ("impulse", &impulse)] {
        let d: Vec<f64> = y.windows(2).map(|w| (w[0] - w[1]).abs()).collect();
        let p: Vec<f64> = d.windows(2).map(|w| (w[0] / w[1]).log2()).collect();
        report += &format!(
            "{name}: successive differences {:?}, observed orders {:?}\n",
            d.iter().map(|x| format!("{x:.3e}")).collect::<Vec<_>>(),
            p.iter().map(|x| format!("{x:.2}")).collect::<Vec<_>>()
        );
        assert!(d[2] < d[0], "{name} does not converge: {report}");
        let p_mean = (d[0] / d[2]).log2() / 2.0;
        report += &format!("{name}: mean observed order {p_mean:.2}\n");
        assert!(p_mean > 0.5, "{name}: observed order {p_mean:.2} too low\n{report}");
    }
    println!("{report}");
}

#[test]
fn towing_gives_rolling_resistance_and_sinkage() {
    let speed = 0.5;
    let run = run_variant(AlgorithmKind::GaussSeidel, 1e-3, 0.45, &[("mbd.travel.speed", speed)]);
    let (from, to) = (0.2, 0.4);
    let fx = mean_over(&run, "dem.roller.force.x", from, to);
    let fz = mean_over(&run, "dem.roller.force.z", from, to);
    let z = mean_over(&run, "mbd.roller.pos.z", from, to);
    let omega = mean_over(&run, "mbd.roller.omega.y", from, to);
    let v = mean_over(&run, "mbd.roller.vel.x", from, to);
    let surface0 = signal(&run, "dem.bed.surface_z")[0];
    let sinkage = surface0 - (z - ROLLER_RADIUS);
    let coefficient = -fx / fz;
    let slip = 1.0 - omega * ROLLER_RADIUS / v;
    println!(
        "towing at {speed} m/s: rolling resistance {:.2} N against a vertical soil force {fz:.2} N (coefficient {coefficient:.3}), sinkage {:.2} mm below the settled surface, roller speed {omega:.3} rad/s (slip {:.2})",
        -fx,
        1e3 * sinkage,
        slip
    );
    assert!((v - speed).abs() < 1e-6, "the carriage must move at the driven speed");
    assert!(fx < 0.0, "the soil must resist the motion (Fx = {fx} N)");
    assert!(
        (0.2..1.2).contains(&coefficient),
        "rolling resistance coefficient {coefficient} outside the README's band 0.2-1.2"
    );
    assert!((0.002..0.02).contains(&sinkage), "sinkage {sinkage} m outside the README's band 2-20 mm");
    assert!(omega > 0.0, "the roller must turn forwards");
}
