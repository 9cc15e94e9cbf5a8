//! Helpers of the coupling-accuracy tests: the two-mass oscillator split over two instances of
//! the fixture unit `tests/fixtures/oscillator-unit` (packed once per test process), its
//! analytic solution, system files for every algorithm, and FMU copies with capability flags
//! turned off.
//!
//! The split and its causality (force–displacement coupling):
//!
//! ```text
//!   ground ─k1─ [m1] ═══ kc, cc ═══ [m2] ─k2─ ground
//!   component a: m1, k1; input f = force on m1;           outputs x, v (of m1)
//!   component b: m2, k2 and the coupling spring-damper;   inputs x_in, v_in (of m1);
//!                output f_c = kc·(x2 − x1) + cc·(v2 − v1), the force on m1 (−f_c acts on m2)
//!   connections a.x → b.x_in, a.v → b.v_in, b.f_c → a.f;  power bond b.f_c · a.v
//! ```
//!
//! b has direct feedthrough (f_c depends on its inputs), a has none. The monolithic system is
//! ż = A·z with z = (x1, v1, x2, v2), solved exactly by z(t) = exp(A·t)·z(0).

#![allow(dead_code)]

use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use host::master::{run_system, RunOptions};
use host::pack::{pack, PackOptions};
use host::results::Run;
use host::system::System;
use nalgebra::{Matrix4, Vector4};

/// The fixture unit crate.
pub fn fixture() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/oscillator-unit")
}

/// The packed FMUs of the two components, `a.fmu` and `b.fmu` (built once per process).
pub struct Fmus {
    /// Holds the folder.
    _dir: tempfile::TempDir,
    /// The folder.
    pub dir: PathBuf,
    /// Component a's FMU.
    pub a: PathBuf,
    /// Component b's FMU.
    pub b: PathBuf,
}

/// Packs the fixture unit (cargo build in its own workspace and target dir).
pub fn fmus() -> &'static Fmus {
    static FMUS: OnceLock<Fmus> = OnceLock::new();
    FMUS.get_or_init(|| {
        let dir = tempfile::tempdir().unwrap();
        let text = "name = \"osc-pack\"\n[experiment]\nstop = 1.0\nstep = 0.1\n\n[[component]]\nname = \"a\"\nunit = \"oscillator-unit\"\n\n[[component]]\nname = \"b\"\nunit = \"oscillator-unit\"\n";
        std::fs::write(dir.path().join("system.toml"), text).unwrap();
        let sys = System::load(dir.path()).unwrap();
        let opts = PackOptions {
            workspace: fixture(),
            target_dir: Some(PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("oscillator-unit-target")),
            quiet: true,
            ..PackOptions::default()
        };
        let out = dir.path().join("fmus");
        let packed = pack(&sys, &out, &opts).unwrap();
        Fmus {
            dir: out.clone(),
            a: packed.fmus[0].clone(),
            b: packed.fmus[1].clone(),
            _dir: dir,
        }
    })
}

/// A copy of `fmu` (into `dir`, named `name`) whose modelDescription.xml has each
/// `attribute="true"` of `flags` turned to `"false"` (the binary is unchanged).
pub fn without(fmu: &Path, dir: &Path, name: &str, flags: &[&str]) -> PathBuf {
    let mut z = zip::ZipArchive::new(std::fs::File::open(fmu).unwrap()).unwrap();
    let out = dir.join(name);
    let mut w = zip::ZipWriter::new(std::fs::File::create(&out).unwrap());
    for k in 0..z.len() {
        let mut e = z.by_index(k).unwrap();
        let entry = e.name().to_owned();
        let mut bytes = Vec::new();
        e.read_to_end(&mut bytes).unwrap();
        if entry == "modelDescription.xml" {
            let mut xml = String::from_utf8(bytes).unwrap();
            for f in flags {
                let on = format!("{f}=\"true\"");
                assert!(xml.contains(&on), "{entry} has no {on}");
                xml = xml.replace(&on, &format!("{f}=\"false\""));
            }
            bytes = xml.into_bytes();
        }
        w.start_file(entry, zip::write::SimpleFileOptions::default()).unwrap();
        w.write_all(&bytes).unwrap();
    }
    w.finish().unwrap();
    out
}

/// The two-mass oscillator.
#[derive(Clone, Copy, Debug)]
pub struct Oscillator {
    /// Masses \[kg\].
    pub m1: f64,
    /// \[kg\]
    pub m2: f64,
    /// Springs to ground \[N/m\].
    pub k1: f64,
    /// \[N/m\]
    pub k2: f64,
    /// Dampers to ground \[N·s/m\].
    pub c1: f64,
    /// \[N·s/m\]
    pub c2: f64,
    /// Coupling spring \[N/m\] and damper \[N·s/m\].
    pub kc: f64,
    /// \[N·s/m\]
    pub cc: f64,
    /// Initial state (x1, v1, x2, v2).
    pub z0: [f64; 4],
}

impl Default for Oscillator {
    /// Two equal masses: a slow in-phase mode (ω = √10 ≈ 3.2 rad/s, undamped) and a fast
    /// out-of-phase mode (ω = √210 ≈ 14.5 rad/s, decaying as e^(−2t)), both excited by x1(0) = 1.
    fn default() -> Self {
        Self { m1: 1.0, m2: 1.0, k1: 10.0, k2: 10.0, c1: 0.0, c2: 0.0, kc: 100.0, cc: 2.0, z0: [1.0, 0.0, 0.0, 0.0] }
    }
}

impl Oscillator {
    /// The system matrix of ż = A·z.
    pub fn matrix(&self) -> Matrix4<f64> {
        let (m1, m2, k1, k2, kc, cc) = (self.m1, self.m2, self.k1, self.k2, self.kc, self.cc);
        let (c1, c2) = (self.c1, self.c2);
        Matrix4::new(
            0.0,
            1.0,
            0.0,
            0.0, //
            -(k1 + kc) / m1,
            -(c1 + cc) / m1,
            kc / m1,
            cc / m1, //
            0.0,
            0.0,
            0.0,
            1.0, //
            kc / m2,
            cc / m2,
            -(k2 + kc) / m2,
            -(c2 + cc) / m2,
        )
    }

    /// The exact state at `t` \[s\].
    pub fn exact(&self, t: f64) -> Vector4<f64> {
        (self.matrix() * t).exp() * Vector4::from(self.z0)
    }

    /// The largest position error of a run against the exact solution over its recorded rows.
    pub fn error(&self, run: &Run) -> f64 {
        let x1 = run.signal("a.x").expect("a.x recorded");
        let x2 = run.signal("b.x").expect("b.x recorded");
        let mut worst = 0.0f64;
        for (k, t) in run.times.iter().enumerate() {
            let z = self.exact(*t);
            worst = worst.max((x1[k] - z[0]).abs()).max((x2[k] - z[2]).abs());
        }
        worst
    }

    /// The system file of a run of `experiment` (the `[experiment]` body without its header,
    /// plus any sub-tables), with the components' FMUs `a`, `b` and extra parameters.
    pub fn system(&self, experiment: &str, a: &Path, b: &Path, extra_a: &str, extra_b: &str) -> String {
        format!(
            r#"name = "two-mass"
[experiment]
{experiment}

[[component]]
name = "a"
fmu = {a:?}
[component.parameters]
m = {m1:?}
k = {k1:?}
c = {c1:?}
x0 = {x1:?}
v0 = {v1:?}
{extra_a}

[[component]]
name = "b"
fmu = {b:?}
[component.parameters]
m = {m2:?}
k = {k2:?}
c = {c2:?}
kc = {kc:?}
cc = {cc:?}
x0 = {x2:?}
v0 = {v2:?}
{extra_b}

[[connection]]
from = "a.x"
to = "b.x_in"

[[connection]]
from = "a.v"
to = "b.v_in"

[[connection]]
from = "b.f_c"
to = "a.f"

[[power_bond]]
force = "b.f_c"
velocity = "a.v"

[output]
signals = ["b.x", "b.v"]
"#,
            m1 = self.m1,
            c1 = self.c1,
            c2 = self.c2,
            k1 = self.k1,
            x1 = self.z0[0],
            v1 = self.z0[1],
            m2 = self.m2,
            k2 = self.k2,
            kc = self.kc,
            cc = self.cc,
            x2 = self.z0[2],
            v2 = self.z0[3],
        )
    }
}

/// Writes `text` as `dir/system.toml` and loads it.
pub fn load(dir: &Path, text: &str) -> System {
    std::fs::create_dir_all(dir).unwrap();
    let path = dir.join("system.toml");
    std::fs::write(&path, text).unwrap();
    System::load(&path).unwrap_or_else(|e| panic!("{e}\n{text}"))
}

/// Runs a system file text in a fresh folder under `dir`.
pub fn run_text(dir: &Path, text: &str) -> Run {
    let sys = load(dir, text);
    run_system(&sys, &RunOptions::default()).unwrap_or_else(|e| panic!("{e}"))
}

/// The total number of fmi2DoStep calls of a run.
pub fn do_steps(run: &Run) -> usize {
    run.components.iter().map(|c| c.do_steps).sum()
}
