//! Settles the bed of a scenario file, then drives its last tool forward (x) at a given speed
//! and writes VTK snapshots of the particles and mesh tools for ParaView:
//! `cargo run --release -p fmu-dem --example vtk_snapshots -- SCENARIO.toml OUT_DIR [SPEED_M_S]
//! [DURATION_S] [EVERY_S]` (defaults 1 m/s, 0.1 s, 0.01 s). Open `OUT_DIR/particles_*.vtk` and
//! `OUT_DIR/TOOL_*.vtk` as file series in ParaView.

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let usage = "usage: vtk_snapshots SCENARIO.toml OUT_DIR [SPEED_M_S] [DURATION_S] [EVERY_S]";
    let (path, out) = (args.get(1).ok_or(usage)?, args.get(2).ok_or(usage)?);
    let num = |k: usize, d: f64| args.get(k).map_or(Ok(d), |s| s.parse::<f64>());
    let (speed, duration, every) = (num(3, 1.0)?, num(4, 0.1)?, num(5, 0.01)?);
    let scenario = fmu_dem::Scenario::from_file(std::path::Path::new(path))?;
    let mut world = fmu_dem::World::new(&scenario)?;
    world.settle(scenario.bed.settle_time)?;
    let out = std::path::Path::new(out);
    fmu_dem::vtk::write_snapshot(&world, out, 0)?;
    let frames = (duration / every).ceil() as usize;
    for k in 1..=frames {
        let last = world.tools().len().checked_sub(1);
        if let Some(k) = last {
            let t = &world.tools()[k];
            let (p, q) = (t.position(), t.quaternion());
            world.set_tool_motion(k, p, q, [speed, 0.0, 0.0], [0.0; 3])?;
        }
        world.advance(every)?;
        let files = fmu_dem::vtk::write_snapshot(&world, out, k)?;
        let f = last.map(|k| world.tool_force(k)).transpose()?.map(|l| l.force_avg);
        println!("t = {:.4} s: {} files, driven tool force_avg {:?} N", world.time(), files.len(), f);
    }
    Ok(())
}
