//! Angle of repose on a fixed plate for a grid of sliding and rolling friction coefficients:
//! `cargo run --release -p fmu-dem --example repose [COUNT]`.

use fmu_dem::repose::{run, ReposeCase};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let count = std::env::args().nth(1).map_or(Ok(700), |s| s.parse())?;
    println!("friction rolling_friction angle_deg on_plate height_m wall_s");
    for &mu in &[0.2, 0.5, 0.8] {
        for &mu_r in &[0.0, 0.05, 0.2] {
            let t0 = std::time::Instant::now();
            let r = run(&ReposeCase { count, friction: mu, rolling_friction: mu_r, ..ReposeCase::default() })?;
            println!("{mu} {mu_r} {:.1} {} {:.4} {:.1}", r.angle_deg, r.on_plate, r.height, t0.elapsed().as_secs_f64());
        }
    }
    Ok(())
}
