//! Builds a soil bed once and saves it for reuse (`[bed] file = "..."`): the scenario's bed is
//! placed and settled (dense settling with `bed.packing_friction`), its factories run to
//! completion and the world settles again, then the particles are written as a checksummed
//! bed file: `cargo run --release -p fmu-dem --example build_bed -- scenario.toml out.bed`.

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let (Some(scenario), Some(out)) = (args.next(), args.next()) else {
        return Err("usage: build_bed SCENARIO.toml OUT.bed".into());
    };
    let s = fmu_dem::Scenario::from_file(std::path::Path::new(&scenario))?;
    let t0 = std::time::Instant::now();
    let mut w = fmu_dem::World::new(&s)?;
    let report = match s.bed.packing_friction {
        Some(f) => w.settle_dense(s.bed.settle_time, f)?,
        None => w.settle(s.bed.settle_time)?,
    };
    println!("settled: {report:?}");
    // Pour what the factories still have to insert, then settle that too.
    let mut guard = 0;
    while w.factory_reports().iter().any(|r| !r.done) && guard < 10_000 {
        w.advance(0.05)?;
        guard += 1;
    }
    if !s.factories.is_empty() || !s.furrows.is_empty() {
        println!("after the factories: {:?}", w.settle(s.bed.settle_time)?);
    }
    for r in w.factory_reports() {
        println!("factory {}: placed {} ({:.4} kg), could not place {}", r.name, r.placed, r.placed_mass, r.failed);
    }
    w.save_bed(std::path::Path::new(&out))?;
    println!(
        "wrote {out}: {} particle entries ({} bodies, {} clumps), {:.4} kg, wall {:.1} s",
        w.particle_count(),
        w.body_count(),
        w.clumps().len(),
        w.total_mass(),
        t0.elapsed().as_secs_f64()
    );
    Ok(())
}
