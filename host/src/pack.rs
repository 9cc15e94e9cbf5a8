//! Packing workspace units into FMUs: for every component of a system that names
//! `unit = "<crate>"`, build the crate's cdylib with `cargo build [--release] -p <crate>…`, ask
//! the library for its modelDescription.xml for the component's resources (the extra export
//! `fmuCoreModelDescription`), and write `OUT/<component>.fmu`:
//!
//! ```text
//! modelDescription.xml
//! binaries/linux64/<modelIdentifier>.so
//! resources/…               (the component's resources folder, recursively)
//! documentation/index.html  (the variables with units and descriptions)
//! ```
//!
//! Archives are deterministic (sorted entries, fixed timestamps, fixed permissions), so the same
//! sources give the same bytes. `OUT/system.toml` is the system rewritten to use the packed
//! FMUs (`fmu = "<component>.fmu"`); components that already name an FMU have it copied to
//! `OUT/<component>.fmu`.

mod build;
mod describe;
mod doc;
mod zipper;

use std::collections::BTreeMap;
use std::ffi::OsString;
use std::path::{Path, PathBuf};

use fmu_core::md::ModelDescription;

pub use build::build_units;
pub use describe::unit_model_description;

use crate::fmu::{Fmu, FmuError};
use crate::system::{System, SystemError};

/// How units are built.
#[derive(Clone, Debug)]
pub struct PackOptions {
    /// The cargo executable (`$CARGO`, else `cargo`).
    pub cargo: OsString,
    /// The workspace whose `Cargo.toml` names the unit crates (`$SEEDSIM_WORKSPACE`, else the
    /// workspace the host was built in).
    pub workspace: PathBuf,
    /// Build with `--release` (default: when the host itself is a release build).
    pub release: bool,
    /// `--target-dir` (default: none, so cargo honours `CARGO_TARGET_DIR`).
    pub target_dir: Option<PathBuf>,
    /// Pass `--quiet` to cargo and capture its messages (shown only on failure).
    pub quiet: bool,
}

impl Default for PackOptions {
    fn default() -> Self {
        Self {
            cargo: std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into()),
            workspace: std::env::var_os("SEEDSIM_WORKSPACE")
                .map_or_else(|| PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/..")), PathBuf::from),
            release: cfg!(not(debug_assertions)),
            target_dir: None,
            quiet: false,
        }
    }
}

/// An error packing a system.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum PackError {
    /// The system description is invalid.
    #[error(transparent)]
    System(#[from] SystemError),
    /// cargo could not be run or failed.
    #[error("{command}: {message}")]
    Cargo {
        /// The command line.
        command: String,
        /// What happened.
        message: String,
    },
    /// cargo built the crate but no cdylib came out.
    #[error("cargo built '{krate}' but produced no cdylib (does its [lib] have crate-type = [\"cdylib\", …]?)")]
    NoLibrary {
        /// The crate.
        krate: String,
    },
    /// The library could not be loaded.
    #[error("{library}: cannot load: {message}")]
    Load {
        /// The library.
        library: PathBuf,
        /// The loader's message.
        message: String,
    },
    /// The library is not a seedsim unit.
    #[error("{library}: does not export fmuCoreModelDescription; is it a unit built on fmu-core?")]
    NotAUnit {
        /// The library.
        library: PathBuf,
    },
    /// The library lacks FMI functions.
    #[error("{library}: does not export {}", .names.join(", "))]
    MissingFunctions {
        /// The library.
        library: PathBuf,
        /// The missing functions.
        names: Vec<&'static str>,
    },
    /// The unit refused the resources.
    #[error("the unit cannot describe itself for resources {resources}: {message}")]
    Describe {
        /// The library.
        library: PathBuf,
        /// The resources folder.
        resources: PathBuf,
        /// The unit's message.
        message: String,
    },
    /// The generated description does not parse or breaks a rule.
    #[error("{library}: the generated modelDescription.xml is invalid: {source}")]
    ModelDescription {
        /// The library.
        library: PathBuf,
        /// The finding.
        source: fmu_core::md::MdError,
    },
    /// A component's unit could not be described or packed.
    #[error("component '{component}' (unit \"{unit}\"{}): {source}", if *.resources_given { "" } else { ", no resources folder given" })]
    Unit {
        /// The component.
        component: String,
        /// The unit crate.
        unit: String,
        /// Whether the component names a resources folder.
        resources_given: bool,
        /// What went wrong.
        source: Box<PackError>,
    },
    /// A component's resources folder does not exist.
    #[error("component '{component}': resources folder {path} does not exist")]
    Resources {
        /// The component.
        component: String,
        /// The folder.
        path: PathBuf,
    },
    /// A component's FMU file does not open.
    #[error("component '{component}': {source}")]
    Fmu {
        /// The component.
        component: String,
        /// Why.
        source: FmuError,
    },
    /// A file could not be read or written.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// The archive could not be written.
    #[error("{path}: {message}")]
    Zip {
        /// The archive.
        path: PathBuf,
        /// What went wrong.
        message: String,
    },
}

pub(crate) fn io(path: &Path) -> impl FnOnce(std::io::Error) -> PackError + '_ {
    move |source| PackError::Io { path: path.to_owned(), source }
}

/// What [`pack`] wrote.
#[derive(Clone, Debug)]
pub struct Packed {
    /// The system using the packed FMUs, as written to `OUT/system.toml`.
    pub system: System,
    /// The FMU of each component, in component order.
    pub fmus: Vec<PathBuf>,
    /// The model description of each component.
    pub model_descriptions: BTreeMap<String, ModelDescription>,
}

/// The units of a system, built, and each component's model description (generated for unit
/// components, read from the FMU for the others).
struct Described {
    /// Private copies of the built libraries (loading the copy, not cargo's file, means a
    /// rebuilt library is never mistaken for one already loaded in this process).
    libraries: BTreeMap<String, PathBuf>,
    _copies: tempfile::TempDir,
    xml: BTreeMap<String, String>,
    mds: BTreeMap<String, ModelDescription>,
}

fn describe_all(system: &System, opts: &PackOptions) -> Result<Described, PackError> {
    system.validate()?;
    let crates: Vec<&str> = {
        let mut c: Vec<&str> = system.components.iter().filter_map(|c| c.unit.as_deref()).collect();
        c.sort_unstable();
        c.dedup();
        c
    };
    let built = if crates.is_empty() { BTreeMap::new() } else { build_units(&crates, opts)? };
    let copies = tempfile::Builder::new().prefix("seedsim-pack-").tempdir().map_err(io(&std::env::temp_dir()))?;
    let mut libraries = BTreeMap::new();
    for (krate, path) in &built {
        let copy = copies.path().join(path.file_name().unwrap_or(krate.as_ref()));
        std::fs::copy(path, &copy).map_err(io(path))?;
        libraries.insert(krate.clone(), copy);
    }
    let empty = tempfile::tempdir().map_err(io(&std::env::temp_dir()))?;
    let mut xml = BTreeMap::new();
    let mut mds = BTreeMap::new();
    for c in &system.components {
        if let Some(unit) = &c.unit {
            let resources = match system.resources_path(c) {
                Some(p) if p.is_dir() => p,
                Some(p) => return Err(PackError::Resources { component: c.name.clone(), path: p }),
                None => empty.path().to_owned(),
            };
            let lib = &libraries[unit.as_str()];
            let (text, md) = unit_model_description(lib, &resources).map_err(|e| PackError::Unit {
                component: c.name.clone(),
                unit: unit.clone(),
                resources_given: c.resources.is_some(),
                source: Box::new(e),
            })?;
            xml.insert(c.name.clone(), text);
            mds.insert(c.name.clone(), md);
        } else if let Some(path) = system.fmu_path(c) {
            let md = Fmu::read_model_description(&path)
                .map_err(|source| PackError::Fmu { component: c.name.clone(), source })?;
            let text = crate::fmu::archive::read_entry(&path, "modelDescription.xml")
                .map_err(|source| PackError::Fmu { component: c.name.clone(), source })?
                .map(|b| String::from_utf8_lossy(&b).into_owned())
                .unwrap_or_default();
            xml.insert(c.name.clone(), text);
            mds.insert(c.name.clone(), md);
        }
    }
    Ok(Described { libraries, _copies: copies, xml, mds })
}

/// Packs every component of `system` into `out` and writes `out/system.toml`.
pub fn pack(system: &System, out: &Path, opts: &PackOptions) -> Result<Packed, PackError> {
    let d = describe_all(system, opts)?;
    system.check_against(&d.mds)?;
    std::fs::create_dir_all(out).map_err(io(out))?;
    let mut packed = system.clone();
    let mut fmus = Vec::new();
    for (c, pc) in system.components.iter().zip(&mut packed.components) {
        let target = out.join(format!("{}.fmu", c.name));
        if let Some(unit) = &c.unit {
            let md = &d.mds[&c.name];
            let resources = system.resources_path(c);
            zipper::write_fmu(&target, &d.xml[&c.name], md, &d.libraries[unit.as_str()], resources.as_deref())?;
        } else if let Some(src) = system.fmu_path(c) {
            let same =
                std::fs::canonicalize(&src).ok().zip(std::fs::canonicalize(&target).ok()).is_some_and(|(a, b)| a == b);
            if !same {
                std::fs::copy(&src, &target).map_err(io(&src))?;
            }
        }
        pc.fmu = Some(PathBuf::from(format!("{}.fmu", c.name)));
        pc.unit = None;
        pc.resources = None;
        fmus.push(target);
    }
    packed.path = out.join(crate::system::SYSTEM_FILE);
    std::fs::write(&packed.path, packed.to_toml()).map_err(io(&packed.path))?;
    Ok(Packed { system: packed, fmus, model_descriptions: d.mds })
}

/// Writes `dir/<system name>/<component>.xml`, the modelDescription.xml of every component
/// (these are the checked-in copies under `modelDescription/`); returns the files written.
pub fn write_model_descriptions(system: &System, dir: &Path, opts: &PackOptions) -> Result<Vec<PathBuf>, PackError> {
    let d = describe_all(system, opts)?;
    let folder = dir.join(&system.name);
    std::fs::create_dir_all(&folder).map_err(io(&folder))?;
    let mut written = Vec::new();
    for c in &system.components {
        let path = folder.join(format!("{}.xml", c.name));
        std::fs::write(&path, &d.xml[&c.name]).map_err(io(&path))?;
        written.push(path);
    }
    Ok(written)
}

/// The modelDescription.xml text of every component, keyed by component name, as
/// [`write_model_descriptions`] would write it.
pub fn model_description_texts(system: &System, opts: &PackOptions) -> Result<BTreeMap<String, String>, PackError> {
    Ok(describe_all(system, opts)?.xml)
}
