//! `seedsim bench dem`: builds and runs the DEM unit's standard packed-bed benchmark (the
//! `bench_dem` example of `fmu-dem`, which defines the case, its LIGGGHTS twin and the JSON
//! line) with cargo, in the workspace the host packs units from. The host stays free of the
//! physics crates: it only builds and starts the benchmark program and passes its output on.

use std::io::{BufRead, BufReader};
use std::path::PathBuf;
use std::process::{Command, ExitStatus, Stdio};

use crate::pack::PackOptions;

/// What can go wrong starting the benchmark.
#[derive(Debug, thiserror::Error)]
pub enum BenchError {
    /// cargo could not build the benchmark program.
    #[error("building the DEM benchmark with `{command}` failed: {message}")]
    Build {
        /// The cargo command line.
        command: String,
        /// What failed.
        message: String,
    },
    /// The benchmark program could not be started or failed.
    #[error("the DEM benchmark {program} {message}")]
    Run {
        /// The benchmark executable.
        program: String,
        /// What failed.
        message: String,
    },
}

/// Settings of one `bench dem` run.
#[derive(Clone, Debug)]
pub struct DemBench {
    /// Particles in the bed.
    pub particles: usize,
    /// Timed steps.
    pub steps: usize,
    /// Add the moving disc tool.
    pub mesh: bool,
    /// Also run this peer code on the same case (`liggghts`).
    pub peer: Option<String>,
    /// Folder for the cached settled beds and the peer's input files.
    pub cache: PathBuf,
}

/// Build the benchmark program and return its path.
fn build(opts: &PackOptions) -> Result<PathBuf, BenchError> {
    let mut cmd = Command::new(&opts.cargo);
    cmd.arg("build").arg("--manifest-path").arg(opts.workspace.join("Cargo.toml")).args([
        "--release",
        "-p",
        "fmu-dem",
        "--example",
        "bench_dem",
        "--message-format=json-render-diagnostics",
    ]);
    if let Some(t) = &opts.target_dir {
        cmd.arg("--target-dir").arg(t);
    }
    if opts.quiet {
        cmd.arg("--quiet");
    }
    cmd.stdout(Stdio::piped()).stderr(Stdio::inherit()).stdin(Stdio::null());
    let line = format!("{cmd:?}");
    let fail = |message: String| BenchError::Build { command: line.clone(), message };
    let mut child = cmd.spawn().map_err(|e| fail(format!("cannot start: {e}")))?;
    let mut exe = None;
    for l in BufReader::new(child.stdout.take().expect("piped")).lines() {
        let Ok(l) = l else { break };
        let Ok(msg) = serde_json::from_str::<serde_json::Value>(&l) else { continue };
        if msg["reason"] == "compiler-artifact" && msg["target"]["name"] == "bench_dem" {
            if let Some(e) = msg["executable"].as_str() {
                exe = Some(PathBuf::from(e));
            }
        }
    }
    let status = child.wait().map_err(|e| fail(format!("cannot wait: {e}")))?;
    if !status.success() {
        return Err(fail(format!("cargo exited with {status}")));
    }
    exe.ok_or_else(|| fail("cargo reported no bench_dem executable".into()))
}

/// Build and run the benchmark; its progress goes to stderr and its JSON line to stdout.
pub fn run_dem(b: &DemBench, opts: &PackOptions) -> Result<ExitStatus, BenchError> {
    let exe = build(opts)?;
    let mut cmd = Command::new(&exe);
    cmd.arg("--particles").arg(b.particles.to_string()).arg("--steps").arg(b.steps.to_string());
    cmd.arg("--cache").arg(&b.cache);
    if b.mesh {
        cmd.arg("--mesh");
    }
    if let Some(p) = &b.peer {
        cmd.arg("--peer").arg(p);
    }
    let status = cmd
        .status()
        .map_err(|e| BenchError::Run { program: exe.display().to_string(), message: format!("cannot start: {e}") })?;
    if status.success() {
        Ok(status)
    } else {
        Err(BenchError::Run { program: exe.display().to_string(), message: format!("exited with {status}") })
    }
}
