//! Step rate of the integrator on the 3-body press-roller model (carriage driven on a
//! prismatic, slide on a prismatic, roller on a revolute, one spring; 18 coordinates, 16
//! constraint rows), with a varying external load on the roller every 10 ms.
//!
//! `cargo run --release -p fmu-mbd --example step_rate`

use fmu_mbd::{Model, System};

fn main() -> Result<(), fmu_mbd::MbdError> {
    let model = Model::from_toml_str(include_str!("../tests/data/press_roller.toml"))?;
    let mut sys = System::new(model)?;
    let roller = sys.body_index("roller").expect("the model has a roller");
    let start = std::time::Instant::now();
    for k in 0..2000 {
        let f = 1490.5 + 100.0 * (k as f64 * 0.01).sin();
        sys.set_external_load(roller, [-50.0, 0.0, f], [0.0, 5.0, 0.0])?;
        sys.advance(0.01)?;
    }
    let wall = start.elapsed().as_secs_f64();
    let st = sys.state();
    println!(
        "{} steps of {} s in {wall:.3} s: {:.0} steps/s; {:.2} Newton iterations per step, {} matrix builds; drift {:.1e}",
        st.steps,
        sys.model().solver.dt_max,
        st.steps as f64 / wall,
        st.iterations as f64 / st.steps as f64,
        st.matrix_builds,
        sys.constraint_drift()
    );
    Ok(())
}
