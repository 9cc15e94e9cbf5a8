//! The standard packed-bed throughput case (issue 3's benchmark definition), run by
//! `seedsim bench dem` and usable on its own:
//!
//! `cargo run --release -p fmu-dem --example bench_dem -- --particles N --steps S [--mesh]
//!  [--cache DIR] [--peer liggghts]`
//!
//! The case: monodisperse spheres r = 5 mm, ρ = 2500 kg/m³, E = 5 MPa, ν = 0.3, restitution 0.5,
//! friction 0.5 (particle–particle and particle–wall), no rolling friction, Hertz–Mindlin with
//! tangential history, gravity, dt = 1e-5 s, in a square open-top box with plane walls, the bed
//! settled at rest first (at a coarser step, once, cached in `--cache`; loaded in cell order,
//! `grid::cell_order`, as the engine stores a loaded bed), timed over S steps after
//! a warm-up of max(100, S/10) steps. `--mesh` adds a disc tool (diameter 0.2 m, 6 mm thick,
//! axis along y, an STL triangle mesh of 256 faces that both codes read, cutting 0.08 m deep,
//! starting a quarter of the box side in; the spheres its volume overlaps are taken out of the
//! bed for both codes) moved through the bed at 1 m/s along x.
//!
//! The last line printed is one JSON object: `particle_steps_per_s` (particles × steps / wall
//! time of the timed steps), `contacts_per_particle` (touching particle–particle plus
//! particle–body contacts at the end, divided by the particle count; twice the pair count over N
//! is the coordination number, also given), `bytes_per_particle` (growth of the process's peak
//! resident memory from before the world is built to the end of the run, divided by N).
//!
//! `--peer liggghts` writes the same case as a LIGGGHTS input script with the same settled bed
//! (`in.bench`, `data.bed` under the cache folder), runs it on 2 MPI ranks
//! (`mpirun -np 2 liggghts`, Debian package `liggghts`) right after our run, and adds the peer's
//! figures and the ratio to the JSON line.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};
use std::time::Instant;

use fmu_dem::{InteractionPair, Material, ParticleSpec, TimeStep, Tool, ToolShape, World, WorldBuilder};

const RADIUS: f64 = 0.005;
const DENSITY: f64 = 2500.0;
const YOUNGS: f64 = 5.0e6;
const POISSON: f64 = 0.3;
const RESTITUTION: f64 = 0.5;
const FRICTION: f64 = 0.5;
const DT: f64 = 1.0e-5;
const WALL_YOUNGS: f64 = 2.0e11;
/// Neighbour skin [m]: our default, 0.25 of the radius; LIGGGHTS is given the same.
const SKIN: f64 = 0.25 * RADIUS;
/// Disc tool: radius [m], half thickness [m], height of its centre over the bed surface [m]
/// (so it cuts 0.08 m deep), start at this fraction of the box side along x, speed [m/s].
const DISC_RADIUS: f64 = 0.1;
const DISC_HALF_THICKNESS: f64 = 0.003;
const DISC_RISE: f64 = 0.02;
const DISC_START: f64 = 0.25;
const DISC_SPEED: f64 = 1.0;
/// Sides of the disc's STL mesh (4 triangles each: rim pair and two cap fans).
const DISC_SEGMENTS: usize = 64;

struct Args {
    particles: usize,
    steps: usize,
    mesh: bool,
    cache: PathBuf,
    peer: Option<String>,
    settle_only: bool,
    /// Keep the contact pass off AVX2 (`--no-avx2`): the baseline path, same bits.
    no_avx2: bool,
}

fn parse_args() -> Result<Args, String> {
    let mut a = Args {
        particles: 20_000,
        steps: 1000,
        mesh: false,
        cache: PathBuf::from("target/bench-dem"),
        peer: None,
        settle_only: false,
        no_avx2: false,
    };
    let mut it = std::env::args().skip(1);
    while let Some(k) = it.next() {
        let mut value = |name: &str| it.next().ok_or_else(|| format!("{name} needs a value"));
        match k.as_str() {
            "--particles" => {
                a.particles = value("--particles")?.parse().map_err(|e| format!("--particles: {e}"))?;
            }
            "--steps" => a.steps = value("--steps")?.parse().map_err(|e| format!("--steps: {e}"))?,
            "--cache" => a.cache = PathBuf::from(value("--cache")?),
            "--peer" => a.peer = Some(value("--peer")?),
            "--mesh" => a.mesh = true,
            "--settle-only" => a.settle_only = true,
            "--no-avx2" => a.no_avx2 = true,
            other => return Err(format!("unknown argument '{other}'")),
        }
    }
    if a.particles < 100 {
        return Err(format!("--particles must be at least 100 (got {})", a.particles));
    }
    if a.steps == 0 {
        return Err("--steps must be at least 1".into());
    }
    if let Some(p) = &a.peer {
        if p != "liggghts" {
            return Err(format!("--peer: unknown peer '{p}' (known: liggghts)"));
        }
    }
    Ok(a)
}

/// Inner side of the square box [m]: the settled bed (packing ≈ 0.6) is about half as high.
fn box_side(n: usize) -> f64 {
    let v = 4.0 / 3.0 * std::f64::consts::PI * RADIUS.powi(3);
    (n as f64 * v / 0.3).cbrt()
}

fn box_height(n: usize) -> f64 {
    1.6 * box_side(n)
}

fn builder(n: usize, time_step: TimeStep) -> Result<(WorldBuilder, fmu_dem::MaterialId, fmu_dem::MaterialId), String> {
    let e = |x: fmu_dem::DemError| x.to_string();
    let mut b = WorldBuilder::new();
    let soil =
        b.add_material("soil", Material { density: DENSITY, youngs_modulus: YOUNGS, poisson: POISSON }).map_err(e)?;
    let wall = b
        .add_material("wall", Material { density: 7850.0, youngs_modulus: WALL_YOUNGS, poisson: POISSON })
        .map_err(e)?;
    let pair = InteractionPair { restitution: RESTITUTION, friction: FRICTION, rolling_friction: 0.0 };
    b.set_interaction(soil, soil, pair).map_err(e)?;
    b.set_interaction(soil, wall, pair).map_err(e)?;
    let l = box_side(n);
    b.add_container([0.0; 3], [l, l, box_height(n)], wall).map_err(e)?;
    b.time_step(time_step).skin(SKIN).max_speed(50.0).settle_speed(0.02);
    Ok((b, soil, wall))
}

fn cache_file(dir: &Path, n: usize) -> PathBuf {
    dir.join(format!("bed-{n}.txt"))
}

/// Pour N spheres from a loose jittered lattice and settle them (dt = 0.2 T_R, dense packing);
/// write the centres, one `x y z` line each (shortest round-trip decimal).
fn settle(n: usize, file: &Path) -> Result<(), String> {
    let (mut b, soil, _) = builder(n, TimeStep::FractionOfRayleigh(0.2))?;
    let l = box_side(n);
    let pitch = 2.2 * RADIUS;
    let per_row = ((l - 2.0 * RADIUS) / pitch).floor() as usize;
    let mut state = 0x9e37_79b9_7f4a_7c15_u64;
    let mut jitter = || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        ((state >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 0.1 * RADIUS
    };
    for k in 0..n {
        let (i, j, m) = (k % per_row, (k / per_row) % per_row, k / (per_row * per_row));
        let p = [
            RADIUS * 1.1 + i as f64 * pitch + jitter(),
            RADIUS * 1.1 + j as f64 * pitch + jitter(),
            RADIUS * 1.1 + m as f64 * pitch,
        ];
        b.add_particle(ParticleSpec::at_rest(p, RADIUS, soil));
    }
    if RADIUS * 1.1 + (n / (per_row * per_row)) as f64 * pitch > box_height(n) {
        return Err("bed does not fit the box".into());
    }
    let mut w = b.build().map_err(|e| e.to_string())?;
    let t = Instant::now();
    let rep = w.settle_dense(2.0, 0.1).map_err(|e| e.to_string())?;
    eprintln!("settled {} spheres in {:.1} s wall: {rep:?}", w.particle_count(), t.elapsed().as_secs_f64());
    if w.particle_count() != n {
        return Err(format!("{} of {n} spheres left the box while settling", n - w.particle_count()));
    }
    let mut text = String::new();
    for p in w.particles().positions() {
        let _ = writeln!(text, "{} {} {}", p.x, p.y, p.z);
    }
    std::fs::create_dir_all(file.parent().unwrap_or(Path::new("."))).map_err(|e| format!("{}: {e}", file.display()))?;
    let tmp = file.with_extension("tmp");
    std::fs::write(&tmp, text).map_err(|e| format!("{}: {e}", tmp.display()))?;
    std::fs::rename(&tmp, file).map_err(|e| format!("{}: {e}", file.display()))
}

fn read_bed(file: &Path, n: usize) -> Result<Vec<[f64; 3]>, String> {
    let text = std::fs::read_to_string(file).map_err(|e| format!("{}: {e}", file.display()))?;
    let mut out = Vec::with_capacity(n);
    for (k, line) in text.lines().enumerate() {
        let v: Vec<f64> = line
            .split_whitespace()
            .map(str::parse)
            .collect::<Result<_, _>>()
            .map_err(|e| format!("{} line {}: {e}", file.display(), k + 1))?;
        if v.len() != 3 || !v.iter().all(|x| x.is_finite()) {
            return Err(format!("{} line {}: expected three finite numbers", file.display(), k + 1));
        }
        out.push([v[0], v[1], v[2]]);
    }
    if out.len() != n {
        return Err(format!("{}: holds {} spheres, expected {n}", file.display(), out.len()));
    }
    // In cell order, as the engine stores a loaded bed (`BedData::in_cell_order`); LIGGGHTS gets
    // the same order in its data file (and sorts its atoms by bins itself).
    let at: Vec<fmu_dem::Vec3> = out.iter().map(|p| fmu_dem::Vec3::from(*p)).collect();
    Ok(fmu_dem::grid::cell_order(&at, 2.0 * RADIUS + SKIN).into_iter().map(|i| out[i]).collect())
}

/// Resident-set figures of this process [bytes]: (current, peak).
fn rss() -> (f64, f64) {
    let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    let field = |name: &str| {
        status
            .lines()
            .find(|l| l.starts_with(name))
            .and_then(|l| l.split_whitespace().nth(1))
            .and_then(|v| v.parse::<f64>().ok())
            .map_or(f64::NAN, |kb| kb * 1024.0)
    };
    (field("VmRSS:"), field("VmHWM:"))
}

/// User + system CPU time of this process so far [s] (`/proc/self/stat`, clock ticks of 10 ms).
fn cpu_seconds() -> f64 {
    let stat = std::fs::read_to_string("/proc/self/stat").unwrap_or_default();
    // Fields after the command name (which ends with the last ')'): utime and stime are the
    // 12th and 13th.
    let rest = stat.rsplit_once(')').map_or("", |(_, r)| r);
    let f: Vec<f64> = rest.split_whitespace().skip(11).take(2).filter_map(|v| v.parse().ok()).collect();
    if f.len() == 2 {
        (f[0] + f[1]) / 100.0
    } else {
        f64::NAN
    }
}

/// Centre of the disc tool at the start [m].
fn disc_centre(bed: &[[f64; 3]]) -> [f64; 3] {
    let l = box_side(bed.len());
    [DISC_START * l, 0.5 * l, surface(bed) + DISC_RISE]
}

/// The bed less the spheres that overlap the disc at its start (distance to the solid disc
/// below the radius, with 0.1 mm to spare).
fn clear_disc(bed: &[[f64; 3]], c: [f64; 3]) -> Vec<[f64; 3]> {
    bed.iter()
        .filter(|p| {
            let radial = ((p[0] - c[0]).powi(2) + (p[2] - c[2]).powi(2)).sqrt();
            let dr = (radial - DISC_RADIUS).max(0.0);
            let dy = ((p[1] - c[1]).abs() - DISC_HALF_THICKNESS).max(0.0);
            (dr * dr + dy * dy).sqrt() >= RADIUS + 1e-4
        })
        .copied()
        .collect()
}

fn surface(bed: &[[f64; 3]]) -> f64 {
    let mut z: Vec<f64> = bed.iter().map(|p| p[2]).collect();
    z.sort_by(f64::total_cmp);
    z[(0.98 * (z.len() - 1) as f64) as usize] + RADIUS
}

struct Ours {
    wall_s: f64,
    particle_steps_per_s: f64,
    contacts_per_particle: f64,
    coordination: f64,
    bytes_per_particle: f64,
    threads: usize,
}

fn run_ours(a: &Args, bed: &[[f64; 3]], c: [f64; 3]) -> Result<Ours, String> {
    let n = bed.len();
    let (rss0, _) = rss();
    let (mut b, soil, wall) = builder(n, TimeStep::Absolute(DT))?;
    for p in bed {
        b.add_particle(ParticleSpec::at_rest(*p, RADIUS, soil));
    }
    if a.mesh {
        // The same STL file the LIGGGHTS twin reads.
        let stl = a.cache.join("disc.stl");
        std::fs::create_dir_all(&a.cache).map_err(|e| format!("{}: {e}", a.cache.display()))?;
        std::fs::write(&stl, disc_stl(DISC_RADIUS, DISC_HALF_THICKNESS, DISC_SEGMENTS))
            .map_err(|e| format!("{}: {e}", stl.display()))?;
        let shape = ToolShape::Mesh { file: "disc.stl".into(), scale: 1.0 };
        let tool = Tool::new_in(&a.cache, "disc", shape, wall, c, [1.0, 0.0, 0.0, 0.0]).map_err(|e| e.to_string())?;
        b.add_tool(tool);
    }
    let mut w = b.build().map_err(|e| e.to_string())?;
    let warm = (a.steps / 10).max(100);
    let set_disc = |w: &mut World| -> Result<(), String> {
        if a.mesh {
            let x = c[0] + DISC_SPEED * w.time();
            w.set_tool_motion(0, [x, c[1], c[2]], [1.0, 0.0, 0.0, 0.0], [DISC_SPEED, 0.0, 0.0], [0.0; 3])
                .map_err(|e| e.to_string())?;
        }
        Ok(())
    };
    set_disc(&mut w)?;
    w.advance(warm as f64 * DT).map_err(|e| e.to_string())?;
    set_disc(&mut w)?;
    let t = Instant::now();
    let cpu0 = cpu_seconds();
    let rep = w.advance(a.steps as f64 * DT).map_err(|e| e.to_string())?;
    let wall_s = t.elapsed().as_secs_f64();
    let cpu_s = cpu_seconds() - cpu0;
    let (_, peak) = rss();
    let (cand_pairs, cand_bodies) = w.neighbours().candidates();
    eprintln!(
        "ours: timed steps used {cpu_s:.2} CPU s ({:.4e} particle steps per CPU s; on a shared machine \
         less noisy than the wall time)",
        w.particle_count() as f64 * rep.substeps as f64 / cpu_s
    );
    eprintln!(
        "ours: {} steps, {} full rebuilds, {} body-only listings, {cand_pairs} pair and {cand_bodies} body \
         candidates, state hash {:016x}; stages (warm-up included): {}",
        rep.substeps,
        w.neighbours().rebuilds(),
        w.neighbours().body_rebuilds(),
        state_hash(&w),
        w.stage_timings()
    );
    let (pairs, bodies) = w.contact_count();
    let np = w.particle_count() as f64;
    Ok(Ours {
        wall_s,
        particle_steps_per_s: np * rep.substeps as f64 / wall_s,
        contacts_per_particle: (pairs + bodies) as f64 / np,
        coordination: 2.0 * pairs as f64 / np,
        bytes_per_particle: (peak - rss0) / n as f64,
        threads: rayon::current_num_threads(),
    })
}

/// FNV-1a hash of the bits of every position, velocity and angular velocity (to tell a
/// bit-identical run from one that is not: thread counts, code changes meant to keep the bits).
fn state_hash(w: &World) -> u64 {
    let p = w.particles();
    let mut h = 0xcbf2_9ce4_8422_2325_u64;
    for v in p.positions().iter().chain(p.velocities()).chain(p.angular_velocities()) {
        for c in v.iter() {
            h = (h ^ c.to_bits()).wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
    h
}

/// Write the LIGGGHTS version of the case: `data.bed` (the same settled spheres) and `in.bench`.
fn write_liggghts(dir: &Path, a: &Args, bed: &[[f64; 3]], c: [f64; 3]) -> Result<PathBuf, String> {
    let n = bed.len();
    let (l, h) = (box_side(n), box_height(n));
    let pad = 0.2 * l;
    // The simulation box holds the bed and the disc's whole path (LIGGGHTS drops mesh parts
    // outside it); the split into 2 ranks along x stays at the middle of the bed.
    let travel = DISC_SPEED * DT * ((a.steps / 10).max(100) + a.steps) as f64;
    let (mut lo, mut hi) = ([-pad, -pad, -pad], [l + pad, l + pad, h + pad]);
    if a.mesh {
        lo[0] = lo[0].min(c[0] - DISC_RADIUS - pad);
        hi[0] = hi[0].max(c[0] + DISC_RADIUS + travel + pad);
        hi[2] = hi[2].max(c[2] + DISC_RADIUS + pad);
    }
    let ext = (0.5 * l - lo[0]).max(hi[0] - 0.5 * l);
    let (lo0, hi0) = (0.5 * l - ext, 0.5 * l + ext);
    let mut data = format!(
        "LIGGGHTS data file: packed bed of {n} spheres (fmu-dem bench_dem)\n\n{n} atoms\n2 atom types\n\n\
         {} {} xlo xhi\n{} {} ylo yhi\n{} {} zlo zhi\n\nAtoms\n\n",
        lo0, hi0, lo[1], hi[1], lo[2], hi[2]
    );
    for (k, p) in bed.iter().enumerate() {
        let _ = writeln!(data, "{} 1 {} {} {} {} {}", k + 1, 2.0 * RADIUS, DENSITY, p[0], p[1], p[2]);
    }
    let warm = (a.steps / 10).max(100);
    let mut mesh = String::new();
    if a.mesh {
        let stl = dir.join("disc.stl");
        std::fs::write(&stl, disc_stl(DISC_RADIUS, DISC_HALF_THICKNESS, DISC_SEGMENTS))
            .map_err(|e| format!("{}: {e}", stl.display()))?;
        let _ = write!(
            mesh,
            "fix disc all mesh/surface file disc.stl type 2 move {} {} {}\n\
             fix wdisc all wall/gran model hertz tangential history mesh n_meshes 1 meshes disc\n\
             fix mvdisc all move/mesh mesh disc linear {DISC_SPEED} 0.0 0.0\n",
            c[0], c[1], c[2]
        );
    }
    let wall = |name: &str, kind: &str, at: f64| {
        format!("fix {name} all wall/gran model hertz tangential history primitive type 2 {kind} {at}\n")
    };
    let script = format!(
        "# The fmu-dem standard packed-bed case ({n} spheres, {} timed steps{}).\n\
         atom_style granular\natom_modify map array\nboundary f f f\nnewton off\nprocessors 2 1 1\n\
         communicate single vel yes\nunits si\nhard_particles yes\nread_data data.bed\n\
         neighbor {SKIN} bin\nneigh_modify delay 0\n\
         fix m1 all property/global youngsModulus peratomtype {YOUNGS} {WALL_YOUNGS}\n\
         fix m2 all property/global poissonsRatio peratomtype {POISSON} {POISSON}\n\
         fix m3 all property/global coefficientRestitution peratomtypepair 2 {e} {e} {e} {e}\n\
         fix m4 all property/global coefficientFriction peratomtypepair 2 {f} {f} {f} {f}\n\
         pair_style gran model hertz tangential history\npair_coeff * *\n\
         timestep {DT}\nfix gravi all gravity 9.81 vector 0.0 0.0 -1.0\n{}{}{}{}{}{mesh}\
         fix integr all nve/sphere\nthermo 100000\nthermo_modify lost ignore norm no\n\
         run {warm}\nrun {}\n",
        a.steps,
        if a.mesh { ", disc mesh at 1 m/s" } else { "" },
        wall("wz", "zplane", 0.0),
        wall("wx0", "xplane", 0.0),
        wall("wx1", "xplane", l),
        wall("wy0", "yplane", 0.0),
        wall("wy1", "yplane", l),
        a.steps,
        e = RESTITUTION,
        f = FRICTION,
    );
    std::fs::write(dir.join("data.bed"), data).map_err(|e| format!("{}: {e}", dir.display()))?;
    let input = dir.join("in.bench");
    std::fs::write(&input, script).map_err(|e| format!("{}: {e}", input.display()))?;
    Ok(input)
}

/// ASCII STL of a closed disc (cylinder of `half` half-thickness, axis along y) with `seg` sides.
fn disc_stl(radius: f64, half: f64, seg: usize) -> String {
    let mut s = String::from("solid disc\n");
    let mut tri = |a: [f64; 3], b: [f64; 3], c: [f64; 3]| {
        let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
        let v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
        let nrm = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
        let len = (nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]).sqrt();
        let _ = writeln!(s, " facet normal {} {} {}\n  outer loop", nrm[0] / len, nrm[1] / len, nrm[2] / len);
        for p in [a, b, c] {
            let _ = writeln!(s, "   vertex {} {} {}", p[0], p[1], p[2]);
        }
        let _ = writeln!(s, "  endloop\n endfacet");
    };
    let rim = |k: usize, y: f64| {
        let phi = 2.0 * std::f64::consts::PI * k as f64 / seg as f64;
        [radius * phi.cos(), y, radius * phi.sin()]
    };
    for k in 0..seg {
        let (a0, a1, b0, b1) = (rim(k, -half), rim(k + 1, -half), rim(k, half), rim(k + 1, half));
        tri(a0, b0, b1);
        tri(a0, b1, a1);
        tri([0.0, half, 0.0], b1, b0);
        tri([0.0, -half, 0.0], a0, a1);
    }
    s.push_str("endsolid disc\n");
    s
}

struct Peer {
    loop_s: f64,
    particle_steps_per_s: f64,
    bytes_per_particle: f64,
}

/// Run LIGGGHTS on 2 MPI ranks and read the timed run's "Loop time" and memory lines.
fn run_liggghts(input: &Path, n: usize, steps: usize) -> Result<Peer, String> {
    let dir = input.parent().unwrap_or(Path::new("."));
    let out = Command::new("mpirun")
        .args(["--allow-run-as-root", "--oversubscribe", "-np", "2", "liggghts", "-echo", "none", "-in", "in.bench"])
        .current_dir(dir)
        .output()
        .map_err(|e| format!("cannot start mpirun/liggghts (apt install liggghts): {e}"))?;
    let text = String::from_utf8_lossy(&out.stdout).to_string();
    std::fs::write(dir.join("log.stdout"), &text).map_err(|e| e.to_string())?;
    if !out.status.success() {
        return Err(format!(
            "liggghts failed ({}); see {}/log.stdout: {}",
            out.status,
            dir.display(),
            String::from_utf8_lossy(&out.stderr).lines().last().unwrap_or("")
        ));
    }
    let loop_s = text
        .lines()
        .filter(|l| l.starts_with("Loop time of"))
        .last()
        .and_then(|l| l.split_whitespace().nth(3))
        .and_then(|v| v.parse::<f64>().ok())
        .ok_or_else(|| format!("no 'Loop time of' line in {}/log.stdout", dir.display()))?;
    // "Memory usage per processor = X Mbytes" (LIGGGHTS's own estimate of its arrays).
    let mem = text
        .lines()
        .filter(|l| l.contains("Memory usage per processor"))
        .last()
        .and_then(|l| l.split('=').nth(1))
        .and_then(|v| v.split_whitespace().next())
        .and_then(|v| v.parse::<f64>().ok())
        .map_or(f64::NAN, |mb| 2.0 * mb * 1024.0 * 1024.0);
    Ok(Peer { loop_s, particle_steps_per_s: (n * steps) as f64 / loop_s, bytes_per_particle: mem / n as f64 })
}

fn main() -> ExitCode {
    match real_main() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("bench_dem: {e}");
            ExitCode::FAILURE
        }
    }
}

fn real_main() -> Result<(), String> {
    let a = parse_args()?;
    let file = cache_file(&a.cache, a.particles);
    if a.settle_only {
        return settle(a.particles, &file);
    }
    if !file.exists() {
        // Settle in a child process so this process's peak memory is the run's alone.
        let exe = std::env::current_exe().map_err(|e| e.to_string())?;
        let st = Command::new(exe)
            .args(["--settle-only", "--particles", &a.particles.to_string(), "--cache"])
            .arg(&a.cache)
            .status()
            .map_err(|e| e.to_string())?;
        if !st.success() {
            return Err(format!("settling the bed failed ({st})"));
        }
    }
    let mut bed = read_bed(&file, a.particles)?;
    let c = disc_centre(&bed);
    if a.mesh {
        bed = clear_disc(&bed, c);
    }
    fmu_dem::set_vector_instructions(!a.no_avx2);
    let ours = run_ours(&a, &bed, c)?;
    let mut json = format!(
        "{{\"case\":\"packed-bed\",\"particles\":{},\"steps\":{},\"mesh\":{},\"avx2\":{},\"threads\":{},\"wall_s\":{:.4},\
         \"particle_steps_per_s\":{:.6e},\"contacts_per_particle\":{:.4},\"coordination_number\":{:.4},\
         \"bytes_per_particle\":{:.1}",
        bed.len(),
        a.steps,
        a.mesh,
        fmu_dem::vector_instructions_in_use(),
        ours.threads,
        ours.wall_s,
        ours.particle_steps_per_s,
        ours.contacts_per_particle,
        ours.coordination,
        ours.bytes_per_particle
    );
    if a.peer.is_some() {
        let dir = a.cache.join(format!("liggghts-{}{}", a.particles, if a.mesh { "-mesh" } else { "" }));
        std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        let input = write_liggghts(&dir, &a, &bed, c)?;
        let peer = run_liggghts(&input, bed.len(), a.steps)?;
        let _ = write!(
            json,
            ",\"peer\":\"liggghts\",\"peer_ranks\":2,\"peer_wall_s\":{:.4},\"peer_particle_steps_per_s\":{:.6e},\
             \"peer_bytes_per_particle\":{:.1},\"ratio\":{:.3}",
            peer.loop_s,
            peer.particle_steps_per_s,
            peer.bytes_per_particle,
            ours.particle_steps_per_s / peer.particle_steps_per_s
        );
    }
    json.push('}');
    println!("{json}");
    Ok(())
}
