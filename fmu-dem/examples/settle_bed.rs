//! Settles the bed of a scenario file and prints the settling report and timings:
//! `cargo run --release -p fmu-dem --example settle_bed -- path/to/scenario.toml`.

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args().nth(1).ok_or("usage: settle_bed SCENARIO.toml")?;
    let scenario = fmu_dem::Scenario::from_file(std::path::Path::new(&path))?;
    let t0 = std::time::Instant::now();
    let mut world = fmu_dem::World::new(&scenario)?;
    let report = match scenario.bed.packing_friction {
        Some(f) => world.settle_dense(scenario.bed.settle_time, f)?,
        None => world.settle(scenario.bed.settle_time)?,
    };
    let wall = t0.elapsed().as_secs_f64();
    println!("{report:?}");
    println!(
        "particles {}, dt {:.3e} s (Rayleigh {:.3e} s), wall {:.2} s, {:.3e} particle-steps/s",
        world.particle_count(),
        world.dt(),
        world.rayleigh_time(),
        wall,
        world.particle_count() as f64 * report.steps as f64 / wall
    );
    Ok(())
}
