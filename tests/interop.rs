//! Interoperability of the two units with the real tools, as another user of them would work:
//! fmpy validates both FMUs; fmpy's standalone runs equal the host's bit for bit; libcosim
//! (libcosimpy) runs the coupled press roller and matches the host's Jacobi run to 1e-9
//! relative; and a C program compiled by the system C compiler against each unit's cbindgen
//! header links the unit's shared library, steps it and checks an output against an analytic
//! value. The pinned Python packages (tests/requirements.txt) are installed by the test run;
//! a failed install fails the tests.

#[path = "../host/tests/common/mod.rs"]
mod common;
#[path = "support.rs"]
mod support;

use std::path::{Path, PathBuf};
use std::process::Command;

use host::master::{run_system, RunOptions};
use host::results::{read_csv, Run};
use host::system::{AlgorithmKind, System};
use support::*;

fn python(args: &[&dyn AsRef<std::ffi::OsStr>]) -> String {
    let env = common::pyenv();
    let mut cmd = Command::new(&env.python);
    for a in args {
        cmd.arg(a);
    }
    let out = cmd.output().expect("start python");
    let text = format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    assert!(out.status.success(), "python {:?} failed:\n{text}", cmd.get_args().collect::<Vec<_>>());
    text
}

fn script(name: &str) -> PathBuf {
    workspace().join("tests/python").join(name)
}

#[test]
fn fmpy_validates_both_fmus() {
    let out = python(&[&script("fmpy_check.py"), &"validate", &fmu_path("dem"), &fmu_path("mbd")]);
    println!("{out}");
    assert_eq!(out.matches(": valid").count(), 2, "{out}");
}

/// Runs one FMU alone in the host with constant inputs, as fmpy does.
fn host_standalone(component: &str, inputs: &[(&str, f64)], step: f64, stop: f64, dir: &Path) -> Run {
    let md = host::fmu::Fmu::read_model_description(&fmu_path(component)).unwrap_or_else(|e| panic!("{e}"));
    let outputs: Vec<String> = md
        .model_variables
        .variables
        .iter()
        .filter(|v| v.causality.as_deref() == Some("output"))
        .map(|v| format!("\"{component}.{}\"", v.name))
        .collect();
    let params: String = inputs.iter().map(|(n, v)| format!("\"{n}\" = {v:?}\n")).collect();
    let toml = format!(
        "name = \"{component}-alone\"\n[experiment]\nstart = 0.0\nstop = {stop:?}\nstep = {step:?}\nalgorithm = \"jacobi\"\n\n[[component]]\nname = \"{component}\"\nfmu = {:?}\n[component.parameters]\n{params}\n[output]\nsignals = [{}]\n",
        fmu_path(component).display().to_string(),
        outputs.join(", ")
    );
    let file = dir.join("system.toml");
    std::fs::write(&file, toml).unwrap();
    let system = System::load(&file).unwrap_or_else(|e| panic!("{e}"));
    run_system(&system, &RunOptions::default()).unwrap_or_else(|e| panic!("{e}"))
}

/// fmpy's `simulate_fmu` and the host run the same FMU with the same constant inputs; every
/// output at every communication point must have the same bits.
fn fmpy_equals_host(component: &str, inputs: &[(&str, f64)], step: f64, stop: f64) {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("fmpy.csv");
    let mut args: Vec<Box<dyn AsRef<std::ffi::OsStr>>> = vec![
        Box::new(script("fmpy_check.py")),
        Box::new("simulate"),
        Box::new(fmu_path(component)),
        Box::new("--step".to_owned()),
        Box::new(format!("{step:?}")),
        Box::new("--stop".to_owned()),
        Box::new(format!("{stop:?}")),
        Box::new("--out".to_owned()),
        Box::new(csv.clone()),
    ];
    for (n, v) in inputs {
        args.push(Box::new("--input".to_owned()));
        args.push(Box::new(format!("{n}={v:?}")));
    }
    let refs: Vec<&dyn AsRef<std::ffi::OsStr>> = args.iter().map(|b| b.as_ref()).collect();
    python(&refs);
    let (header, rows) = read_csv(&csv).unwrap_or_else(|e| panic!("{e}"));
    let run = host_standalone(component, inputs, step, stop, dir.path());
    assert_eq!(rows.len(), run.times.len(), "fmpy and the host recorded different numbers of points");
    let mut compared = 0;
    for (k, name) in header.iter().enumerate().skip(1) {
        let ours = signal(&run, &format!("{component}.{name}"));
        for (i, row) in rows.iter().enumerate() {
            assert_eq!(
                row[k].to_bits(),
                ours[i].to_bits(),
                "{component}.{name} at t = {}: fmpy {} vs host {}",
                row[0],
                row[k],
                ours[i]
            );
            compared += 1;
        }
    }
    println!(
        "{component}: fmpy and host agree bitwise on {} outputs x {} points ({compared} values)",
        header.len() - 1,
        rows.len()
    );
}

#[test]
fn fmpy_and_host_agree_bitwise_on_the_multibody_unit() {
    fmpy_equals_host("mbd", &[("roller.force.z", 60.0), ("roller.torque.y", 0.5)], 1e-3, 0.05);
}

#[test]
fn fmpy_and_host_agree_bitwise_on_the_dem_unit() {
    // The roller held 2.3 mm into the settled bed (surface 0.0523 m), turning slowly.
    let inputs = [
        ("roller.pos.x", 0.10),
        ("roller.pos.y", 0.08),
        ("roller.pos.z", 0.11),
        ("roller.quat.w", 1.0),
        ("roller.omega.y", 0.5),
    ];
    fmpy_equals_host("dem", &inputs, 1e-3, 0.01);
}

#[test]
fn libcosim_matches_the_host_jacobi_run() {
    let (step, stop) = (1e-3, 0.05);
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("libcosim.csv");
    let system_file = packed_press_roller().path.clone();
    let out = python(&[
        &script("libcosim_run.py"),
        &system_file,
        &"--out",
        &csv,
        &"--step",
        &format!("{step:?}"),
        &"--stop",
        &format!("{stop:?}"),
    ]);
    println!("{out}");
    let (header, rows) = read_csv(&csv).unwrap_or_else(|e| panic!("{e}"));
    let run = run_variant(AlgorithmKind::Jacobi, step, stop, &[]);
    let mut worst = (0.0f64, String::new());
    for (k, name) in header.iter().enumerate().skip(1) {
        let ours = signal(&run, name);
        for row in &rows {
            let i = run
                .times
                .iter()
                .position(|t| (t - row[0]).abs() < 1e-9)
                .unwrap_or_else(|| panic!("no host point at t = {}", row[0]));
            let (a, b) = (row[k], ours[i]);
            let rel = (a - b).abs() / a.abs().max(b.abs()).max(1e-6);
            if rel > worst.0 {
                worst = (rel, format!("{name} at t = {}: libcosim {a} vs host {b}", row[0]));
            }
        }
    }
    println!(
        "libcosim vs host Jacobi over {} signals x {} steps: largest relative difference {:.3e} ({})",
        header.len() - 1,
        rows.len(),
        worst.0,
        worst.1
    );
    assert!(worst.0 <= 1e-9, "libcosim and the host differ: {}", worst.1);
    // The run did something: the roller reached the soil.
    assert!(rows.iter().any(|r| r[header.iter().position(|h| h == "dem.roller.force.z").unwrap()] > 1.0));
}

/// Compiles tests/c/fmu_smoke.c against a unit's header and its shared library (taken from
/// the packed FMU), runs it and returns its output.
fn c_smoke(component: &str, header: &str, include: &str, args: &[String]) -> String {
    let dir = tempfile::tempdir().unwrap();
    let fmu = fmu_path(component);
    let mut archive = zip::ZipArchive::new(std::fs::File::open(&fmu).unwrap()).unwrap();
    let lib_name = (0..archive.len())
        .map(|i| archive.by_index(i).unwrap().name().to_owned())
        .find(|n| n.starts_with("binaries/linux64/") && n.ends_with(".so"))
        .expect("linux64 binary");
    let lib = dir.path().join(Path::new(&lib_name).file_name().unwrap());
    std::io::copy(&mut archive.by_name(&lib_name).unwrap(), &mut std::fs::File::create(&lib).unwrap()).unwrap();
    let exe = dir.path().join("smoke");
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".into());
    let out = Command::new(&cc)
        .arg("-std=c11")
        .arg("-Wall")
        .arg("-Werror")
        .arg(format!("-DUNIT_HEADER=\"{header}\""))
        .arg("-I")
        .arg(workspace().join(include))
        .arg(workspace().join("tests/c/fmu_smoke.c"))
        .arg(&lib)
        .arg(format!("-Wl,-rpath,{}", dir.path().display()))
        .arg("-o")
        .arg(&exe)
        .output()
        .unwrap_or_else(|e| panic!("cannot start the C compiler {cc}: {e}"));
    assert!(out.status.success(), "C compile failed:\n{}", String::from_utf8_lossy(&out.stderr));
    let run = Command::new(&exe).args(args).output().unwrap();
    let text = format!("{}{}", String::from_utf8_lossy(&run.stdout), String::from_utf8_lossy(&run.stderr));
    assert!(run.status.success(), "the C program failed:\n{text}");
    text
}

#[test]
fn a_c_program_links_and_steps_the_multibody_unit() {
    // Without soil, slide + roller (10 kg) hang on the 16.7 N/mm spring with 400 N s/m damping:
    // a damped oscillator from z0 = 0.116 m towards z_eq = 0.108 − m g / k.
    let (m, k, c, g) = (10.0f64, 16700.0f64, 400.0f64, 9.81f64);
    let (z0, z_free) = (0.116f64, 0.40 - 0.292);
    let z_eq = z_free - m * g / k;
    let w = (k / m).sqrt();
    let zeta = c / (2.0 * (k * m).sqrt());
    let wd = w * (1.0 - zeta * zeta).sqrt();
    let t = 0.1;
    let z = z_eq
        + (z0 - z_eq) * (-zeta * w * t).exp() * ((wd * t).cos() + zeta / (1.0 - zeta * zeta).sqrt() * (wd * t).sin());
    let res = workspace().join("examples/press-roller/mbd");
    let args = [
        res.display().to_string(),
        "1e-3".into(),
        "100".into(),
        "roller.pos.z".into(),
        format!("{}", z - 5e-5),
        format!("{}", z + 5e-5),
    ];
    let text = c_smoke("mbd", "fmu_mbd.h", "fmu-mbd/include", &args);
    println!("{text}analytic z(0.1 s) = {z:.6} m");
}

#[test]
fn a_c_program_links_and_steps_the_dem_unit() {
    // The roller held 2.3 mm into the settled bed: the soil pushes it up.
    let res = workspace().join("examples/press-roller/dem");
    let mut args =
        vec![res.display().to_string(), "1e-3".into(), "5".into(), "roller.force.z".into(), "0.5".into(), "500".into()];
    args.extend(["roller.pos.x=0.1", "roller.pos.y=0.08", "roller.pos.z=0.11", "roller.quat.w=1"].map(String::from));
    let text = c_smoke("dem", "fmu_dem.h", "fmu-dem/include", &args);
    println!("{text}");
}
