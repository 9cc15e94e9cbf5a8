//! IFToMM A01 simple planar pendulum: 1 kg point mass on a massless 1 m rod, revolute joint to
//! ground at the origin, gravity 9.81 m/s² along −y (the benchmark's frame is kept: the model
//! sets `gravity = [0, -9.81, 0]` and the hinge axis is world z). The point mass is a body
//! with inertia 1e-8 kg m² about its centre (a 1 kg sphere of radius 0.16 mm): it adds a relative
//! 1e-8 to the moment of inertia about the pivot, a frequency shift of 5e-9, far below the
//! 1e-3 tolerance over 2000 s. Reference: A01_solution_data.txt (x, y every 0.5 s).

use fmu_mbd::{Model, System};

pub const A01: &str = include_str!("../data/a01_pendulum.toml");

fn reference() -> Vec<(f64, f64, f64)> {
    let text = std::fs::read_to_string(crate::benchmark_file("A01_solution_data.txt")).unwrap();
    text.lines()
        .skip(1)
        .filter_map(|l| {
            let v: Vec<f64> = l.split_whitespace().filter_map(|x| x.parse().ok()).collect();
            (v.len() == 3).then(|| (v[0], v[1], v[2]))
        })
        .collect()
}

/// Runs to `t_end`, returning the largest |Δx|, |Δy| against the reference and when it occurred.
fn run(t_end: f64, dt: f64) -> (f64, f64, System) {
    let mut model = Model::from_toml_str(A01).unwrap();
    model.set_param("mbd.dt_max", dt).unwrap();
    let mut sys = System::new(model).unwrap();
    let bob = sys.body_index("bob").unwrap();
    let mut worst = (0.0, 0.0);
    for (t, x, y) in reference() {
        if t > t_end + 1e-9 {
            break;
        }
        if t > 0.0 {
            sys.advance(t - sys.time()).unwrap();
        }
        let (p, _) = sys.body_pose(bob);
        let e = (p[0] - x).abs().max((p[1] - y).abs());
        if e > worst.0 {
            worst = (e, t);
        }
    }
    (worst.0, worst.1, sys)
}

#[test]
fn a01_first_10_s_within_1e_3() {
    let (err, at, sys) = run(10.0, 1e-3);
    eprintln!(
        "A01 10 s: max error {err:.3e} at t = {at} s, drift {:.2e}, energy {:.9}",
        sys.constraint_drift(),
        sys.energy()
    );
    assert!(err < 1e-3, "max error {err} at t = {at}");
    assert!(sys.constraint_drift() < 1e-9);
}

/// The whole 2000 s horizon at the IFToMM high-precision tolerance (1e-3): the phase error of
/// generalized-α is O(h²) and grows linearly in time (6.6e-4 after 200 s at dt = 5e-4, for any
/// ρ∞ in [0.8, 0.95]), so the full horizon needs dt = 1.8e-4: 1.1e7 steps of the one-body
/// model, about 17–20 s in release on one core (the suite's longest test). Measured max error
/// 9.3e-4 at t = 1995.5 s (1.03e-3 at dt = 1.9e-4, 1.13e-3 at 2e-4).
#[test]
fn a01_full_2000_s_high_precision() {
    let (err, at, sys) = run(2000.0, 1.8e-4);
    eprintln!(
        "A01 2000 s at dt 1.8e-4: max error {err:.3e} at t = {at} s, {} steps, drift {:.2e}",
        sys.state().steps,
        sys.constraint_drift()
    );
    assert!(err < 1e-3, "max error {err} at t = {at}");
    assert!(sys.constraint_drift() < 1e-9);
}
