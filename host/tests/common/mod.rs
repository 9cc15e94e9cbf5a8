//! Shared setup of the host's integration tests: a Python virtual environment with the pinned
//! packages of `tests/requirements.txt` (pythonfmu, fmpy, libcosimpy), created once under the
//! target directory; building third-party FMUs from Python classes with pythonfmu; and small
//! helpers for writing test FMU archives.
//!
//! The environment is made idempotently and safely when several tests (or several test
//! processes) ask at once: an exclusive lock file serializes the creation, and a marker file
//! holding the requirements text says the environment is complete. A failing `pip install`
//! fails the test; nothing is skipped silently.

#![allow(dead_code)]

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::{Mutex, MutexGuard, OnceLock};

/// The workspace root.
pub fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().expect("host is inside the workspace").to_owned()
}

/// The pinned Python requirements of the tests.
pub fn requirements() -> PathBuf {
    workspace().join("tests/requirements.txt")
}

/// A ready Python environment.
#[derive(Debug)]
pub struct PyEnv {
    /// The venv folder.
    pub dir: PathBuf,
    /// Its interpreter.
    pub python: PathBuf,
    /// The shared libpython of that interpreter (pythonfmu binaries need its symbols).
    pub libpython: PathBuf,
}

fn run(cmd: &mut Command, what: &str) -> String {
    let out = cmd.output().unwrap_or_else(|e| panic!("{what}: cannot start {cmd:?}: {e}"));
    if !out.status.success() {
        panic!(
            "{what} failed ({}):\n--- stdout ---\n{}\n--- stderr ---\n{}",
            out.status,
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        );
    }
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// The Python environment, created on first use (`SEEDSIM_PYTHON` names the base interpreter;
/// default `python3`).
pub fn pyenv() -> &'static PyEnv {
    static ENV: OnceLock<PyEnv> = OnceLock::new();
    ENV.get_or_init(|| {
        let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("pyenv");
        let reqs = std::fs::read_to_string(requirements()).expect("tests/requirements.txt is readable");
        std::fs::create_dir_all(dir.parent().unwrap()).unwrap();
        let lock_path = dir.with_extension("lock");
        let lock = std::fs::OpenOptions::new().create(true).truncate(false).write(true).open(&lock_path).expect("lock file");
        lock.lock().expect("lock the Python environment");
        let marker = dir.join(".seedsim-requirements");
        let python = dir.join("bin/python");
        if std::fs::read_to_string(&marker).ok().as_deref() != Some(reqs.as_str()) || !python.exists() {
            if dir.exists() {
                std::fs::remove_dir_all(&dir).expect("remove the stale Python environment");
            }
            let base = std::env::var("SEEDSIM_PYTHON").unwrap_or_else(|_| "python3".into());
            run(Command::new(&base).arg("-m").arg("venv").arg(&dir), "creating the Python venv");
            run(
                Command::new(&python).args(["-m", "pip", "install", "--disable-pip-version-check", "--no-input", "-q", "-r"]).arg(requirements()),
                "pip install -r tests/requirements.txt",
            );
            let mut m = std::fs::File::create(&marker).unwrap();
            m.write_all(reqs.as_bytes()).unwrap();
        }
        lock.unlock().expect("unlock the Python environment");
        let libpython = run(
            Command::new(&python).args([
                "-c",
                "import os, sysconfig; print(os.path.join(sysconfig.get_config_var('LIBDIR'), sysconfig.get_config_var('LDLIBRARY')) if sysconfig.get_config_var('Py_ENABLE_SHARED') else '')",
            ]),
            "locating libpython",
        );
        let libpython = PathBuf::from(libpython.trim());
        assert!(
            libpython.is_file(),
            "the Python of {} has no shared libpython (built without --enable-shared); pythonfmu FMUs need one",
            dir.display()
        );
        PyEnv { dir, python, libpython }
    })
}

/// Makes libpython's symbols global in this process, as a Python host would have them: a
/// pythonfmu binary leaves the Python C API undefined and expects it there. Idempotent.
pub fn preload_libpython() {
    static DONE: OnceLock<()> = OnceLock::new();
    DONE.get_or_init(|| {
        use libloading::os::unix::{Library, RTLD_GLOBAL, RTLD_NOW};
        let env = pyenv();
        // SAFETY: loading libpython runs no Python code; it stays loaded for the process.
        let lib = unsafe { Library::open(Some(&env.libpython), RTLD_NOW | RTLD_GLOBAL) }
            .unwrap_or_else(|e| panic!("dlopen {}: {e}", env.libpython.display()));
        std::mem::forget(lib);
    });
}

/// The embedded interpreter of pythonfmu FMUs is process-wide: tests using them in one
/// process take this lock so they do not interleave.
pub fn python_lock() -> MutexGuard<'static, ()> {
    static LOCK: Mutex<()> = Mutex::new(());
    LOCK.lock().unwrap_or_else(|e| e.into_inner())
}

/// Builds the FMU of the Python class in `host/tests/python/<class>.py` into `out` with
/// pythonfmu (extra `pythonfmu build` flags in `flags`, e.g. `--handle-state`); returns its
/// path (`out/<class>.fmu`).
pub fn build_pythonfmu(class: &str, out: &Path, flags: &[&str]) -> PathBuf {
    let env = pyenv();
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/python").join(format!("{class}.py"));
    std::fs::create_dir_all(out).unwrap();
    run(
        Command::new(&env.python)
            .args(["-m", "pythonfmu", "build", "--no-external-tool"])
            .args(flags)
            .arg("-f")
            .arg(&script)
            .arg("-d")
            .arg(out),
        &format!("pythonfmu build of {class}.py"),
    );
    let fmu = out.join(format!("{class}.fmu"));
    assert!(fmu.is_file(), "pythonfmu did not write {}", fmu.display());
    fmu
}

/// Writes a zip archive of `(name, bytes)` entries.
pub fn write_zip(path: &Path, entries: &[(&str, &[u8])]) {
    let f = std::fs::File::create(path).unwrap();
    let mut z = zip::ZipWriter::new(f);
    for (name, bytes) in entries {
        z.start_file(*name, zip::write::SimpleFileOptions::default()).unwrap();
        z.write_all(bytes).unwrap();
    }
    z.finish().unwrap();
}
