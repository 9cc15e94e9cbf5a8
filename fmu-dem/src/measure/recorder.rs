//! Measurement configuration (`[measure]` in the scenario) and the recorder that samples a
//! running world after each step: zones (mass, count; mean and CV over zones), tracked
//! particles, the penetrometer (once, at its time), the soil surface on a line and a grid, the peak
//! particle speed, intact and broken bond counts, VTK snapshot series (`snapshots.rs`), and per-tool force and torque series with peak
//! and mean of |F| and |T| (step-averaged; seed 004's paddle forces). Scalars become FMU outputs (names from [`output_names`]); every
//! series and curve goes to CSV files in `results_dir` at the end of a run.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use super::penetrometer::{self, Penetration, PenetrometerSpec};
use super::snapshots::Snapshots;
use super::tracked::{self, Tracked};
use super::zones::{mean_cv, zone_mass_count};
use crate::domain::Aabb;
use crate::error::DemError;
use crate::world::World;

/// A box zone `[[measure.zones]]`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ZoneSpec {
    /// Name (FMU outputs `zone.NAME.mass`, `zone.NAME.count`).
    pub name: String,
    /// Lower corner [m].
    pub min: [f64; 3],
    /// Upper corner [m].
    pub max: [f64; 3],
    /// Count only this material (`"soil"`, `"straw"`; default: all).
    #[serde(default)]
    pub material: Option<String>,
}

/// A tracked particle `[[measure.tracked]]`: the particle nearest `position` when the run starts
/// (with `shape`: the nearest member sphere of a clump of that `[[shapes]]` name, e.g. a seed).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrackedSpec {
    /// Name (FMU outputs `tracked.NAME.*`).
    pub name: String,
    /// Where to pick the particle [m].
    pub position: [f64; 3],
    /// Pick only among the members of clumps of this shape. (No `skip_serializing_if` in the
    /// measure spec: it travels in the FMU state, whose postcard encoding is not self-describing.)
    #[serde(default)]
    pub shape: Option<String>,
}

/// Surface heights along a line `[measure.surface_line]`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SurfaceLineSpec {
    /// Start (x, y) [m].
    pub start: [f64; 2],
    /// End (x, y) [m].
    pub end: [f64; 2],
    /// Number of points (≥ 2).
    pub points: u32,
    /// Horizontal radius of the column whose supported top is the surface [m] (default 2 mean
    /// radii; the support under it is counted at least 2 largest diameters around).
    #[serde(default)]
    pub column: Option<f64>,
}

/// Surface heights on a grid `[measure.surface_grid]`: cell centres of an nx × ny grid over
/// `region`, each the supported top (`tracked::bed_surface_at`) within half the larger cell edge.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SurfaceGridSpec {
    /// `[xmin, ymin, xmax, ymax]` [m].
    pub region: [f64; 4],
    /// Cells along x.
    pub nx: u32,
    /// Cells along y.
    pub ny: u32,
}

/// The `[measure]` table.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MeasureSpec {
    /// Folder for the CSV files written at the end of a run (none: no files).
    #[serde(default)]
    pub results_dir: Option<PathBuf>,
    /// Box zones.
    #[serde(default)]
    pub zones: Vec<ZoneSpec>,
    /// Tracked particles.
    #[serde(default)]
    pub tracked: Vec<TrackedSpec>,
    /// Horizontal radius of the local surface over a tracked particle [m] (default 4 mean radii).
    #[serde(default)]
    pub tracked_column: Option<f64>,
    /// Depth band [lo, hi] [m] of a qualified seeding depth (seed 001: 25 ± 5 mm): adds the
    /// outputs `tracked.depth_mean`, `tracked.depth_std` and `tracked.qualified` [%].
    #[serde(default)]
    pub depth_band: Option<[f64; 2]>,
    /// Virtual penetrometer.
    #[serde(default)]
    pub penetrometer: Option<PenetrometerSpec>,
    /// Surface profile line.
    #[serde(default)]
    pub surface_line: Option<SurfaceLineSpec>,
    /// Surface height grid.
    #[serde(default)]
    pub surface_grid: Option<SurfaceGridSpec>,
    /// VTK snapshot every N communication steps (0 or none: off; see `measure/snapshots.rs`).
    #[serde(default)]
    pub snapshot_every: Option<u64>,
    /// VTK snapshot every T seconds of simulation time [s] (0 or none: off).
    #[serde(default)]
    pub snapshot_interval: Option<f64>,
    /// Snapshot folder (default `vtk`), relative to `results_dir` (or the working directory).
    #[serde(default)]
    pub snapshot_dir: Option<PathBuf>,
}

fn name_ok(n: &str) -> bool {
    !n.is_empty() && n.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
}

impl MeasureSpec {
    /// Nothing configured.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        *self == Self::default()
    }

    /// Check every entry; errors name `measure.zones[k].FIELD` etc.
    pub fn validate(&self) -> Result<(), DemError> {
        for (k, z) in self.zones.iter().enumerate() {
            let f = |x: &str| format!("measure.zones[{k}].{x}");
            if !name_ok(&z.name) || self.zones[..k].iter().any(|o| o.name == z.name) {
                return Err(DemError::config(f("name"), format!("`{}` must be unique letters, digits, _", z.name)));
            }
            if !(z.min.iter().chain(&z.max).all(|v| v.is_finite()) && (0..3).all(|a| z.max[a] > z.min[a])) {
                return Err(DemError::config(f("max"), "corners must be finite with max > min on every axis"));
            }
            if let Some(m) = &z.material {
                if m != "soil" && m != "straw" {
                    return Err(DemError::config(f("material"), format!("`{m}` is not `soil` or `straw`")));
                }
            }
        }
        for (k, t) in self.tracked.iter().enumerate() {
            if !name_ok(&t.name) || self.tracked[..k].iter().any(|o| o.name == t.name) {
                return Err(DemError::config(
                    format!("measure.tracked[{k}].name"),
                    format!("`{}` must be unique letters, digits, _", t.name),
                ));
            }
            if !t.position.iter().all(|v| v.is_finite()) {
                return Err(DemError::config(format!("measure.tracked[{k}].position"), "must be finite"));
            }
        }
        if let Some(c) = self.tracked_column {
            if !(c.is_finite() && c > 0.0) {
                return Err(DemError::param("measure.tracked_column", c, "must be finite and > 0 m"));
            }
        }
        if let Some(b) = self.depth_band {
            if self.tracked.is_empty() || !(b[0].is_finite() && b[1].is_finite() && b[1] > b[0]) {
                return Err(DemError::config(
                    "measure.depth_band",
                    "needs tracked particles and a finite band [lo, hi] with hi > lo (m)",
                ));
            }
        }
        if let Some(p) = &self.penetrometer {
            p.validate()?;
        }
        if let Some(s) = &self.surface_line {
            if s.points < 2 || !s.start.iter().chain(&s.end).all(|v| v.is_finite()) {
                return Err(DemError::config("measure.surface_line", "needs finite start and end and points >= 2"));
            }
            if let Some(c) = s.column {
                if !(c.is_finite() && c > 0.0) {
                    return Err(DemError::param("measure.surface_line.column", c, "must be finite and > 0 m"));
                }
            }
        }
        if let Some(g) = &self.surface_grid {
            let r = g.region;
            if g.nx == 0 || g.ny == 0 || !r.iter().all(|v| v.is_finite()) || r[2] <= r[0] || r[3] <= r[1] {
                return Err(DemError::config(
                    "measure.surface_grid",
                    "needs a finite region [xmin, ymin, xmax, ymax] with max > min and nx, ny >= 1",
                ));
            }
        }
        if let Some(t) = self.snapshot_interval {
            if !(t.is_finite() && t >= 0.0) {
                return Err(DemError::param("measure.snapshot_interval", t, "must be finite and >= 0 s"));
            }
        }
        if self.snapshot_every.unwrap_or(0) > 0 && self.snapshot_interval.unwrap_or(0.0) > 0.0 {
            return Err(DemError::config(
                "measure.snapshot_every",
                "give either measure.snapshot_every (steps) or measure.snapshot_interval (s), not both",
            ));
        }
        if self.snapshot_dir.as_ref().is_some_and(|d| d.as_os_str().is_empty()) {
            return Err(DemError::config("measure.snapshot_dir", "must not be empty"));
        }
        Ok(())
    }
}

/// One scalar output: name, SI unit (None: dimensionless or count), description.
pub type OutputName = (String, Option<&'static str>, String);

/// The scalar outputs of `spec` for a world with tools `tools`, in the order of
/// [`Recorder::values`].
#[must_use]
pub fn output_names(spec: &MeasureSpec, tools: &[String]) -> Vec<OutputName> {
    let mut v: Vec<OutputName> = vec![
        ("dem.max_speed_peak".into(), Some("m/s"), "Largest particle speed since the start of the run".into()),
        ("bonds.intact".into(), None, "Intact bonds (straw, listed pairs)".into()),
        ("bonds.broken".into(), None, "Bonds broken so far".into()),
    ];
    for z in &spec.zones {
        v.push((format!("zone.{}.mass", z.name), Some("kg"), format!("Particle mass in zone {}", z.name)));
        v.push((format!("zone.{}.count", z.name), None, format!("Particles in zone {}", z.name)));
    }
    if !spec.zones.is_empty() {
        v.push(("zones.mass_mean".into(), Some("kg"), "Mean particle mass over the zones".into()));
        v.push(("zones.mass_cv".into(), None, "Coefficient of variation of the zone masses [%] (sample std)".into()));
    }
    for t in &spec.tracked {
        for (k, what) in [("x", "x position"), ("y", "y position"), ("z", "z position")] {
            v.push((format!("tracked.{}.{k}", t.name), Some("m"), format!("Tracked particle {}: {what}", t.name)));
        }
        for (k, what) in [("dx", "x displacement"), ("dy", "y displacement"), ("dz", "vertical displacement")] {
            v.push((
                format!("tracked.{}.{k}", t.name),
                Some("m"),
                format!("Tracked particle {}: {what} from the start", t.name),
            ));
        }
        v.push((
            format!("tracked.{}.depth", t.name),
            Some("m"),
            format!("Tracked particle {}: depth below the local surface", t.name),
        ));
        v.push((
            format!("tracked.{}.depth_change", t.name),
            Some("m"),
            format!("Tracked particle {}: depth now minus depth at the start", t.name),
        ));
    }
    if spec.depth_band.is_some() {
        v.push((
            "tracked.depth_mean".into(),
            Some("m"),
            "Mean depth of the tracked particles below the surface".into(),
        ));
        v.push(("tracked.depth_std".into(), Some("m"), "Sample standard deviation of the tracked depths".into()));
        v.push((
            "tracked.qualified".into(),
            None,
            "Share of tracked particles with depth in measure.depth_band [%]".into(),
        ));
    }
    if spec.penetrometer.is_some() {
        v.push((
            "penetrometer.mean_resistance".into(),
            Some("Pa"),
            "Mean penetration resistance at cvsc_depth (0 before the measurement)".into(),
        ));
        v.push((
            "penetrometer.cvsc".into(),
            None,
            "Coefficient of variation of soil compaction at cvsc_depth [%]".into(),
        ));
    }
    for t in tools {
        v.push((format!("{t}.force_peak"), Some("N"), format!("Tool {t}: largest step-averaged |F| so far")));
        v.push((format!("{t}.force_mean"), Some("N"), format!("Tool {t}: mean step-averaged |F| so far")));
        v.push((format!("{t}.torque_peak"), Some("N.m"), format!("Tool {t}: largest step-averaged |T| so far")));
        v.push((format!("{t}.torque_mean"), Some("N.m"), format!("Tool {t}: mean step-averaged |T| so far")));
    }
    v
}

/// Samples a world during a run.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Recorder {
    spec: MeasureSpec,
    column: f64,
    tracked: Vec<Tracked>,
    peak_speed: f64,
    /// Per tool: (time, force xyz, torque xyz) of every sample.
    series: Vec<Vec<[f64; 7]>>,
    penetration: Option<Penetration>,
    written: bool,
    snapshots: Option<Snapshots>,
}

impl Recorder {
    /// Start recording on `world` (tracked particles are picked now; the penetrometer runs now
    /// if it has no time).
    pub fn new(spec: &MeasureSpec, world: &World) -> Result<Self, DemError> {
        spec.validate()?;
        let p = world.particles();
        let column = spec.tracked_column.unwrap_or_else(|| tracked::default_column(p));
        let mut tr = Vec::new();
        for (k, t) in spec.tracked.iter().enumerate() {
            let id = match &t.shape {
                None => tracked::nearest(p, t.position),
                Some(name) => {
                    let c = world.clumps();
                    let s = c.shapes.iter().position(|sh| &sh.name == name).ok_or_else(|| {
                        DemError::config(format!("measure.tracked[{k}].shape"), format!("no clump shape `{name}`"))
                    })? as u32;
                    let clump = p.clumps();
                    tracked::nearest_where(p, t.position, |i| {
                        clump[i] != crate::particles::NO_CLUMP && c.shape[clump[i] as usize] == s
                    })
                }
            }
            .ok_or_else(|| DemError::config(format!("measure.tracked[{k}]"), "no particles to track"))?;
            tr.push(Tracked::start(p, &t.name, id, column).expect("id just found"));
        }
        let mut r = Self {
            spec: spec.clone(),
            column,
            tracked: tr,
            peak_speed: world.max_speed(),
            series: vec![Vec::new(); world.tools().len()],
            penetration: None,
            written: false,
            snapshots: None,
        };
        if let Some(ps) = spec.penetrometer.as_ref().filter(|p| p.time.is_none()) {
            r.penetration = Some(penetrometer::measure(world, ps)?);
        }
        Ok(r)
    }

    /// Start the VTK snapshot series if the spec asks for one (folders relative to `base`):
    /// writes snapshot 0 of `world` now.
    pub fn start_snapshots(&mut self, world: &World, base: &Path) -> Result<(), DemError> {
        self.snapshots = Snapshots::start(&self.spec, world, base)?;
        Ok(())
    }

    /// The snapshot series, if running.
    #[must_use]
    pub fn snapshots(&self) -> Option<&Snapshots> {
        self.snapshots.as_ref()
    }

    /// The tracked particles.
    #[must_use]
    pub fn tracked(&self) -> &[Tracked] {
        &self.tracked
    }

    /// The penetrometer result, once measured.
    #[must_use]
    pub fn penetration(&self) -> Option<&Penetration> {
        self.penetration.as_ref()
    }

    /// Sample after a step (tool forces, peak speed; the penetrometer when its time is due).
    pub fn sample(&mut self, world: &World) -> Result<(), DemError> {
        self.peak_speed = self.peak_speed.max(world.max_speed());
        for (k, s) in self.series.iter_mut().enumerate() {
            let l = world.tool_force(k)?;
            let f = l.force_avg;
            let t = l.torque_avg;
            s.push([world.time(), f[0], f[1], f[2], t[0], t[1], t[2]]);
        }
        if let Some(ps) = &self.spec.penetrometer {
            if self.penetration.is_none() && ps.time.is_some_and(|t| world.time() >= t - 1e-12) {
                self.penetration = Some(penetrometer::measure(world, ps)?);
            }
        }
        if let Some(s) = &mut self.snapshots {
            s.after_step(world)?;
        }
        Ok(())
    }

    fn material(world: &World, name: &Option<String>) -> Option<Option<u16>> {
        match name {
            None => Some(None),
            Some(n) => world.materials().find(n).map(|m| Some(m.0)),
        }
    }

    /// Zone masses [kg] and counts now.
    #[must_use]
    pub fn zones(&self, world: &World) -> Vec<(f64, usize)> {
        self.spec
            .zones
            .iter()
            .map(|z| match Self::material(world, &z.material) {
                Some(m) => zone_mass_count(world, &Aabb::new(z.min, z.max), m),
                None => (0.0, 0),
            })
            .collect()
    }

    /// Peak and mean of |F| of tool `k` over the samples [N].
    #[must_use]
    pub fn force_peak_mean(&self, k: usize) -> (f64, f64) {
        self.peak_mean(k, 1)
    }

    /// Peak and mean of |T| of tool `k` over the samples [N·m].
    #[must_use]
    pub fn torque_peak_mean(&self, k: usize) -> (f64, f64) {
        self.peak_mean(k, 4)
    }

    fn peak_mean(&self, k: usize, c: usize) -> (f64, f64) {
        let s = &self.series[k];
        let mag = |r: &[f64; 7]| (r[c] * r[c] + r[c + 1] * r[c + 1] + r[c + 2] * r[c + 2]).sqrt();
        let peak = s.iter().map(mag).fold(0.0, f64::max);
        let mean = if s.is_empty() { 0.0 } else { s.iter().map(mag).sum::<f64>() / s.len() as f64 };
        (peak, mean)
    }

    /// The scalar outputs now, in the order of [`output_names`].
    #[must_use]
    pub fn values(&self, world: &World) -> Vec<f64> {
        let b = world.bonds();
        let mut v = vec![self.peak_speed, b.intact_count() as f64, b.broken_count() as f64];
        let zones = self.zones(world);
        for &(m, n) in &zones {
            v.push(m);
            v.push(n as f64);
        }
        if !zones.is_empty() {
            let (mean, cv) = mean_cv(&zones.iter().map(|z| z.0).collect::<Vec<_>>());
            v.push(mean);
            v.push(cv);
        }
        let mut depths = Vec::with_capacity(self.tracked.len());
        for t in &self.tracked {
            let now = t.now(world.particles(), self.column, world.footprint());
            v.extend(now.pos);
            v.extend(now.disp);
            v.push(now.depth);
            v.push(now.depth - t.initial_depth);
            depths.push(now.depth);
        }
        if let Some(band) = self.spec.depth_band {
            let (mean, std, q) = tracked::depth_summary(&depths, band);
            v.extend([mean, std, q]);
        }
        if self.spec.penetrometer.is_some() {
            let (m, cv) = self.penetration.as_ref().map_or((0.0, 0.0), |p| (p.mean, p.cvsc));
            v.push(m);
            v.push(cv);
        }
        for k in 0..self.series.len() {
            let (p, m) = self.force_peak_mean(k);
            let (tp, tm) = self.torque_peak_mean(k);
            v.extend([p, m, tp, tm]);
        }
        v
    }

    /// Surface heights along the configured line: (x, y, z) [m], z the bed's supported surface
    /// (`tracked::bed_surface_at`: soil in the air does not count); NaN where no particle is.
    #[must_use]
    pub fn surface_line(&self, world: &World) -> Vec<[f64; 3]> {
        let Some(s) = &self.spec.surface_line else { return Vec::new() };
        let p = world.particles();
        let col = s.column.unwrap_or(0.5 * tracked::default_column(p));
        let points: Vec<[f64; 2]> = (0..s.points)
            .map(|k| {
                let f = f64::from(k) / f64::from(s.points - 1);
                [s.start[0] + f * (s.end[0] - s.start[0]), s.start[1] + f * (s.end[1] - s.start[1])]
            })
            .collect();
        with_surface(p, &points, col)
    }

    /// Surface heights at the cell centres of the configured grid: (x, y, z) [m], row by row
    /// (x fastest); z as for [`Self::surface_line`].
    #[must_use]
    pub fn surface_grid(&self, world: &World) -> Vec<[f64; 3]> {
        let Some(g) = &self.spec.surface_grid else { return Vec::new() };
        let r = g.region;
        let (dx, dy) = ((r[2] - r[0]) / f64::from(g.nx), (r[3] - r[1]) / f64::from(g.ny));
        let col = 0.5 * dx.max(dy);
        let points: Vec<[f64; 2]> = (0..g.ny)
            .flat_map(|j| (0..g.nx).map(move |i| [r[0] + (f64::from(i) + 0.5) * dx, r[1] + (f64::from(j) + 0.5) * dy]))
            .collect();
        with_surface(world.particles(), &points, col)
    }

    /// Whether the CSV files were written.
    #[must_use]
    pub fn written(&self) -> bool {
        self.written
    }

    /// Write the CSV files into `results_dir` (if configured; a relative folder is taken from
    /// `base`): `summary.csv` (every scalar output), `zones.csv`, `tracked.csv`,
    /// `penetrometer.csv` (depth, resistance in kPa per point), `surface.csv`, `surface_grid.csv`, and
    /// `tool_NAME.csv` (time, force, torque). Returns the folder.
    pub fn write_csv(&mut self, world: &World, base: &Path) -> Result<Option<PathBuf>, DemError> {
        let Some(dir) = &self.spec.results_dir else { return Ok(None) };
        let dir = if dir.is_absolute() { dir.clone() } else { base.join(dir) };
        let io = |e: std::io::Error, f: &Path| DemError::config("measure.results_dir", format!("{}: {e}", f.display()));
        std::fs::create_dir_all(&dir).map_err(|e| io(e, &dir))?;
        let tools: Vec<String> = world.tools().iter().map(|t| t.name.clone()).collect();
        let mut files: Vec<(String, String)> = Vec::new();
        let mut s = String::from("name,value,unit\n");
        for ((n, u, _), v) in output_names(&self.spec, &tools).iter().zip(self.values(world)) {
            let _ = writeln!(s, "{n},{v},{}", u.unwrap_or(""));
        }
        files.push(("summary.csv".into(), s));
        if !self.spec.zones.is_empty() {
            let mut s = String::from("zone,mass_kg,count\n");
            for (z, (m, n)) in self.spec.zones.iter().zip(self.zones(world)) {
                let _ = writeln!(s, "{},{m},{n}", z.name);
            }
            files.push(("zones.csv".into(), s));
        }
        if !self.tracked.is_empty() {
            let mut s = String::from("name,id,x0,y0,z0,depth0,x,y,z,dx,dy,dz,depth\n");
            for t in &self.tracked {
                let n = t.now(world.particles(), self.column, world.footprint());
                let _ = writeln!(
                    s,
                    "{},{},{},{},{},{},{},{},{},{},{},{},{}",
                    t.name,
                    t.id,
                    t.initial[0],
                    t.initial[1],
                    t.initial[2],
                    t.initial_depth,
                    n.pos[0],
                    n.pos[1],
                    n.pos[2],
                    n.disp[0],
                    n.disp[1],
                    n.disp[2],
                    n.depth
                );
            }
            files.push(("tracked.csv".into(), s));
        }
        if let Some(p) = &self.penetration {
            let mut s = String::from("point,x,y,surface_m,depth_m,resistance_kPa\n");
            for (k, c) in p.curves.iter().enumerate() {
                for (d, q) in c.depth.iter().zip(&c.resistance) {
                    let _ = writeln!(s, "{k},{},{},{},{d},{}", c.point[0], c.point[1], c.surface, q / 1e3);
                }
            }
            files.push(("penetrometer.csv".into(), s));
        }
        let line = self.surface_line(world);
        if !line.is_empty() {
            let mut s = String::from("x,y,z\n");
            for p in line {
                let _ = writeln!(s, "{},{},{}", p[0], p[1], p[2]);
            }
            files.push(("surface.csv".into(), s));
        }
        let grid = self.surface_grid(world);
        if !grid.is_empty() {
            let mut s = String::from("x,y,z\n");
            for p in grid {
                let _ = writeln!(s, "{},{},{}", p[0], p[1], p[2]);
            }
            files.push(("surface_grid.csv".into(), s));
        }
        for (k, name) in tools.iter().enumerate() {
            let mut s = String::from("time,fx,fy,fz,tx,ty,tz\n");
            for r in &self.series[k] {
                let _ = writeln!(s, "{},{},{},{},{},{},{}", r[0], r[1], r[2], r[3], r[4], r[5], r[6]);
            }
            files.push((format!("tool_{name}.csv"), s));
        }
        for (f, text) in files {
            let path = dir.join(f);
            std::fs::write(&path, text).map_err(|e| io(e, &path))?;
        }
        self.written = true;
        Ok(Some(dir))
    }
}

/// `(x, y, bed surface)` [m] at each point, NaN where no particle is.
fn with_surface(p: &crate::particles::Particles, points: &[[f64; 2]], column: f64) -> Vec<[f64; 3]> {
    let z = tracked::bed_surfaces_at(p, points, column);
    points.iter().zip(z).map(|(xy, z)| [xy[0], xy[1], z.unwrap_or(f64::NAN)]).collect()
}
