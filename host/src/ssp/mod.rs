//! The SSP standard's System Structure Description (`.ssd`) and its archive (`.ssp`), mapping
//! one-to-one to the TOML system file ([`System`]): components with their FMU and parameter
//! values, connections, and — in our own annotations — the algorithm settings, couplings,
//! power bonds and recorded signals, so a system written here opens in other SSP tools
//! (libcosim, OMSimulator, …) and one written there opens here.
//!
//! - [`read::read_ssd`] / [`write::write_ssd`]: the XML (see each module for the mapping);
//! - [`write_ssp`]: an `.ssp` archive (`SystemStructure.ssd` + `resources/<component>.fmu`) of
//!   a system whose components are FMU files (a packed system), deterministic (entries sorted,
//!   fixed timestamps);
//! - [`load`]: a `.ssd` file, or an `.ssp` archive unpacked into a folder named after its
//!   contents under the temporary directory (so the FMUs have a place to be loaded from).

mod dom;
pub mod read;
pub mod write;

use std::collections::BTreeMap;
use std::io::{Read, Write};
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::system::{Coupling, Experiment, Output, PowerBond, System};

pub use read::read_ssd;
pub use write::write_ssd;

/// The file name `seedsim pack --ssp` gives the archive.
pub const SSP_FILE: &str = "system.ssp";
/// The file name of the description inside an `.ssp` archive.
pub const SSD_FILE: &str = "SystemStructure.ssd";
/// Our annotation on `ssd:System`: TOML with the experiment, couplings, power bonds, output.
pub const SYSTEM_ANNOTATION: &str = "org.seedsim.system";
/// Our annotation on `ssd:Component`: TOML with the unit a component is packed from.
pub const COMPONENT_ANNOTATION: &str = "org.seedsim.component";
/// libcosim's annotation type (its fixed-step algorithm's base step).
pub const OSP_ANNOTATION: &str = "com.opensimulationplatform";
/// The namespace of libcosim's annotation elements.
pub const OSP_NS: &str = "http://opensimulationplatform.com/SSP/OSPAnnotations";

/// What the `org.seedsim.system` annotation holds: the parts of a system file SSD has no
/// element for.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SystemSettings {
    /// `[experiment]` (start and stop also in `ssd:DefaultExperiment`, which wins on reading).
    pub experiment: Experiment,
    /// `[[coupling]]`s.
    #[serde(rename = "coupling", default, skip_serializing_if = "Vec::is_empty")]
    pub couplings: Vec<Coupling>,
    /// `[[power_bond]]`s.
    #[serde(rename = "power_bond", default, skip_serializing_if = "Vec::is_empty")]
    pub power_bonds: Vec<PowerBond>,
    /// `[output]`.
    #[serde(default)]
    pub output: Output,
}

/// What the `org.seedsim.component` annotation holds.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ComponentSettings {
    /// The workspace crate the component is packed from (its `source` is then where `pack`
    /// puts the FMU).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub unit: Option<String>,
    /// Its resources folder, relative to the .ssd.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub resources: Option<PathBuf>,
}

/// An error reading or writing SSP files.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum SspError {
    /// A file could not be read or written.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// Not well-formed XML.
    #[error("{path}: {message}")]
    Xml {
        /// The file.
        path: PathBuf,
        /// What is wrong, with the line.
        message: String,
    },
    /// An element or attribute that breaks the format or asks for what the host cannot do.
    #[error("{path}: line {line}: <{element}>: {message}")]
    Content {
        /// The file.
        path: PathBuf,
        /// The line the element starts on.
        line: usize,
        /// The element's local name.
        element: String,
        /// What is wrong (naming the attribute).
        message: String,
    },
    /// The archive is broken or cannot hold the system.
    #[error("{path}: {message}")]
    Archive {
        /// The archive.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
}

fn io(path: &Path) -> impl FnOnce(std::io::Error) -> SspError + '_ {
    move |source| SspError::Io { path: path.to_owned(), source }
}

/// Whether a path names an SSP file (`.ssd` or `.ssp`, any case).
pub fn is_ssp_path(path: &Path) -> bool {
    path.extension().is_some_and(|e| e.eq_ignore_ascii_case("ssd") || e.eq_ignore_ascii_case("ssp"))
}

/// Reads a `.ssd` file, or an `.ssp` archive (unpacked first, see [`unpack`]).
pub fn load(path: &Path) -> Result<System, SspError> {
    if path.extension().is_some_and(|e| e.eq_ignore_ascii_case("ssp")) {
        let dir = unpack(path)?;
        let ssd = dir.join(SSD_FILE);
        let text = std::fs::read_to_string(&ssd).map_err(io(&ssd))?;
        let mut system = read_ssd(&text, &ssd)?;
        system.archive = Some(path.to_owned());
        Ok(system)
    } else {
        let text = std::fs::read_to_string(path).map_err(io(path))?;
        read_ssd(&text, path)
    }
}

/// FNV-1a, 64 bits: names the unpacked folder after the archive's bytes.
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, b| (h ^ u64::from(*b)).wrapping_mul(0x0100_0000_01b3))
}

/// Unpacks an `.ssp` archive into `<temp>/seedsim-ssp-<name>-<hash of its bytes>/` (once: a
/// folder already unpacked from the same bytes is reused) and returns that folder. Entries
/// that would land outside it are refused; the archive must hold `SystemStructure.ssd`.
pub fn unpack(path: &Path) -> Result<PathBuf, SspError> {
    let bytes = std::fs::read(path).map_err(io(path))?;
    let bad = |message: String| SspError::Archive { path: path.to_owned(), message };
    let mut zip =
        zip::ZipArchive::new(std::io::Cursor::new(&bytes)).map_err(|e| bad(format!("not a zip archive: {e}")))?;
    if zip.index_for_name(SSD_FILE).is_none() {
        return Err(bad(format!("the archive has no {SSD_FILE} at its root")));
    }
    let stem = path.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
    let stem: String = stem.chars().map(|c| if c.is_ascii_alphanumeric() || c == '-' { c } else { '_' }).collect();
    let dir = std::env::temp_dir().join(format!("seedsim-ssp-{stem}-{:016x}", fnv1a(&bytes)));
    if dir.join(".complete").exists() {
        return Ok(dir);
    }
    let part = dir.with_extension(format!("part{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&part);
    for i in 0..zip.len() {
        let mut f = zip.by_index(i).map_err(|e| bad(format!("entry #{i}: {e}")))?;
        let name = f.name().to_owned();
        let rel =
            f.enclosed_name().ok_or_else(|| bad(format!("entry '{name}' would be written outside the folder")))?;
        let target = part.join(rel);
        if f.is_dir() {
            std::fs::create_dir_all(&target).map_err(io(&target))?;
            continue;
        }
        if let Some(parent) = target.parent() {
            std::fs::create_dir_all(parent).map_err(io(parent))?;
        }
        let mut data = Vec::new();
        f.read_to_end(&mut data).map_err(|e| bad(format!("entry '{name}': {e}")))?;
        std::fs::write(&target, data).map_err(io(&target))?;
    }
    std::fs::write(part.join(".complete"), b"").map_err(io(&part))?;
    match std::fs::rename(&part, &dir) {
        Ok(()) => {}
        // Another process unpacked the same archive first: use its folder.
        Err(_) if dir.join(".complete").exists() => {
            let _ = std::fs::remove_dir_all(&part);
        }
        Err(e) => return Err(SspError::Io { path: dir, source: e }),
    }
    Ok(dir)
}

/// Writes `target` (`.ssp`): `SystemStructure.ssd` and `resources/<component>.fmu` for every
/// component, which must name an FMU file (pack the system first). Deterministic bytes.
pub fn write_ssp(system: &System, target: &Path) -> Result<(), SspError> {
    let mut entries: BTreeMap<String, Vec<u8>> = BTreeMap::new();
    let mut packed = system.clone();
    for c in &mut packed.components {
        let src = system.fmu_path(c).ok_or_else(|| SspError::Archive {
            path: target.to_owned(),
            message: format!(
                "component '{}' names unit \"{}\", not an FMU: pack the system first",
                c.name,
                c.unit.clone().unwrap_or_default()
            ),
        })?;
        let bytes = std::fs::read(&src).map_err(io(&src))?;
        let entry = format!("resources/{}.fmu", c.name);
        entries.insert(entry.clone(), bytes);
        c.fmu = Some(PathBuf::from(entry));
        c.unit = None;
        c.resources = None;
    }
    let ssd =
        write_ssd(&packed, &|c| c.fmu.as_ref().map(|p| p.to_string_lossy().replace('\\', "/")).unwrap_or_default());
    entries.insert(SSD_FILE.to_owned(), ssd.into_bytes());
    let zerr = |e: zip::result::ZipError| SspError::Archive { path: target.to_owned(), message: e.to_string() };
    let tmp = target.with_extension("ssp.part");
    let file = std::fs::File::create(&tmp).map_err(io(&tmp))?;
    let mut z = zip::ZipWriter::new(file);
    for (name, bytes) in &entries {
        let opts = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated)
            .last_modified_time(zip::DateTime::default())
            .unix_permissions(0o644);
        z.start_file(name.as_str(), opts).map_err(zerr)?;
        z.write_all(bytes).map_err(io(&tmp))?;
    }
    z.finish().map_err(zerr)?;
    std::fs::rename(&tmp, target).map_err(io(target))?;
    Ok(())
}

/// The `.ssd` text of a system as it stands (component sources: their FMU paths relative to
/// the system file, or `resources/<component>.fmu` for a component packed from a unit).
pub fn to_ssd(system: &System) -> String {
    write_ssd(system, &|c| match &c.fmu {
        Some(p) => p.to_string_lossy().replace('\\', "/"),
        None => format!("resources/{}.fmu", c.name),
    })
}
