//! Throughput of the step pipeline on a settled bed: particle-steps per second with 1 and with
//! all available threads, and the per-stage time split. Run with
//! `cargo bench -p fmu-dem --bench throughput` (env DEM_BENCH_N = particle count, default 5000;
//! DEM_BENCH_SOIL_LAWS = extra `[soil_soil]` lines choosing contact laws, e.g.
//! `cohesion = { kind = "jkr", surface_energy = 0.1 }`, to time the composed kernel).
//! `-- --mesh` (or DEM_BENCH_MESH=1) also times the same bed with a covering-disc mesh tool
//! (0.15 m diameter, 72 × 12 profile segments, 20° opening angle, settled with the bed, centre
//! near its surface) moving through it at 1 m/s along x, against the same bed with the disc
//! lifted out.

use std::time::Instant;

use fmu_dem::{Scenario, World};

fn scenario(n: usize) -> String {
    let laws = std::env::var("DEM_BENCH_SOIL_LAWS").unwrap_or_default();
    // The disc settles with the bed, its centre near the expected surface (packing ~0.6).
    let disc_z = (n as f64 * 4.0 / 3.0 * std::f64::consts::PI * 0.005f64.powi(3) / (0.6 * 0.3 * 0.2)).min(0.28);
    format!(
        r#"
[soil]
density = 2500.0
youngs_modulus = 5.0e6
poisson = 0.3
[tool]
density = 7850.0
youngs_modulus = 2.0e11
poisson = 0.3
[wall]
density = 7850.0
youngs_modulus = 2.0e11
poisson = 0.3
[soil_soil]
restitution = 0.5
friction = 0.5
{laws}
[soil_tool]
restitution = 0.5
friction = 0.4
[soil_wall]
restitution = 0.5
friction = 0.3
[container]
size = [0.3, 0.2, 0.3]
[bed]
radius = 0.005
count = {n}
seed = 3
settle_speed = 0.02
spread = {{ kind = "uniform", half_width = 0.1 }}
[simulation]
dt = 5.0e-5

[[tools]]
name = "disc"
shape = {{ type = "covering_disc", diameter = 0.15, sphere_radius = 0.3, thickness = 0.004, open_angle_deg = 20.0 }}
position = [0.09, 0.1, {disc_z}]
"#
    )
}

fn main() {
    let n: usize = std::env::var("DEM_BENCH_N").ok().and_then(|s| s.parse().ok()).unwrap_or(5000);
    // DEM_BENCH_STATE = file: reuse a settled bed saved there by an earlier run.
    let cache = std::env::var("DEM_BENCH_STATE").ok();
    let state = match cache.as_ref().and_then(|p| std::fs::read(p).ok()) {
        Some(bytes) => bytes,
        None => {
            let s = Scenario::from_toml_str(&scenario(n)).unwrap();
            let mut w = World::new(&s).unwrap();
            let t = Instant::now();
            let rep = w.settle(0.8).unwrap();
            println!("settled {} particles: {:?} in {:.1} s wall", w.particle_count(), rep, t.elapsed().as_secs_f64());
            let bytes = w.save_state().unwrap();
            if let Some(p) = &cache {
                std::fs::write(p, &bytes).unwrap();
            }
            bytes
        }
    };
    let max_threads = rayon::current_num_threads();
    let counts: Vec<usize> = match std::env::var("DEM_BENCH_THREADS") {
        Ok(v) => v.split(',').filter_map(|x| x.trim().parse().ok()).collect(),
        Err(_) => vec![1, max_threads],
    };
    let mesh = std::env::args().any(|a| a == "--mesh") || std::env::var("DEM_BENCH_MESH").is_ok_and(|v| v == "1");
    let cases: &[bool] = if mesh { &[false, true] } else { &[false] };
    for (threads, &moving) in counts.iter().flat_map(|t| cases.iter().map(move |m| (*t, m))) {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        let mut w = World::restore_state(&state).unwrap();
        let t = &w.tools()[0];
        let (pos, quat) = (t.position(), t.quaternion());
        if moving {
            // From where it settled, 1 m/s forward.
            w.set_tool_motion(0, pos, quat, [1.0, 0.0, 0.0], [0.0; 3]).unwrap();
        } else {
            // Lifted out of the bed: the spheres alone.
            w.set_tool_motion(0, [pos[0], pos[1], 2.0], quat, [0.0; 3], [0.0; 3]).unwrap();
        }
        let steps = 1000;
        let h = steps as f64 * w.dt();
        pool.install(|| w.advance(0.02 * h).unwrap()); // warm-up
        let t = Instant::now();
        let r = pool.install(|| w.advance(h).unwrap());
        let secs = t.elapsed().as_secs_f64();
        let (pairs, bodies) = w.contact_count();
        let body_listings = w.neighbours().body_rebuilds();
        let label = if moving { "with the disc mesh moving at 1 m/s" } else { "spheres alone" };
        println!(
            "{label}: {} particles, {} threads: {:.3e} particle-steps/s ({:.1} us/step), {} contacts + {} body contacts, {} rebuilds (+ {} particle-body listings) in {} steps",
            w.particle_count(), threads, (w.particle_count() * r.substeps) as f64 / secs, 1e6 * secs / r.substeps as f64,
            pairs, bodies, r.rebuilds, body_listings, r.substeps
        );
        println!("  stages: {}", w.stage_timings());
        if moving {
            let l = w.tool_force(0).unwrap();
            println!("  disc force_avg {:?} N over the last {} steps", l.force_avg, r.substeps);
        }
    }
}
