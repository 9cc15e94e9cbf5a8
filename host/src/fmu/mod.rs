//! The FMI 2.0 co-simulation importer: [`Fmu::open`] unpacks an archive, reads and checks its
//! modelDescription.xml with `fmu_core::md`, loads `binaries/linux64/<modelIdentifier>.so` and
//! resolves the 34 functions; [`Fmu::instantiate`] makes a [`Slave`], a safe instance.
//!
//! Checks, in order, each a typed [`FmuError`] naming the file: a zip archive; no entry that
//! could escape the extraction folder; a `modelDescription.xml` at the root that matches the
//! schema, says `fmiVersion="2.0"` and has a `<CoSimulation>` element; a linux64 binary; every
//! FMI 2.0 co-simulation function exported.

pub mod archive;
pub mod binding;
pub mod error;
pub mod logger;
pub mod slave;

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use fmu_core::md::{ModelDescription, ScalarVariable};

pub use error::{status_name, CallError, FmuError, LogMessage};
pub use slave::{FmuState, Phase, Slave, SlaveOptions};

use binding::{BindError, Binding};

/// The binary folder of this platform inside an FMU.
pub const PLATFORM: &str = "linux64";

/// An opened FMU: the unpacked archive (removed when the last handle to it is dropped), its
/// model description and its loaded binary. Cheap to clone; slaves keep it alive.
#[derive(Clone)]
pub struct Fmu {
    inner: Arc<Inner>,
}

struct Inner {
    path: PathBuf,
    md: ModelDescription,
    index: HashMap<String, usize>,
    library: PathBuf,
    binding: Binding,
    // Dropped last: the binary and resources live in it.
    unpacked: archive::Unpacked,
}

impl std::fmt::Debug for Fmu {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Fmu").field("path", &self.inner.path).field("model", &self.inner.md.model_name).finish()
    }
}

impl Fmu {
    /// Opens the FMU file at `path` (see the module documentation for the checks).
    pub fn open(path: impl AsRef<Path>) -> Result<Self, FmuError> {
        let path = path.as_ref().to_owned();
        let unpacked = archive::unpack(&path)?;
        if !unpacked.entries.iter().any(|e| e == "modelDescription.xml" || e == "./modelDescription.xml") {
            return Err(FmuError::MissingModelDescription { path });
        }
        let md_path = unpacked.dir().join("modelDescription.xml");
        let bytes = std::fs::read(&md_path).map_err(|source| FmuError::Io { path: md_path.clone(), source })?;
        let xml = String::from_utf8(bytes).map_err(|_| FmuError::NotText { path: path.clone() })?;
        let md = ModelDescription::from_xml(xml.trim_start_matches('\u{feff}'))
            .map_err(|source| FmuError::ModelDescription { path: path.clone(), source })?;
        let id = md.cs().model_identifier.clone();
        if id.contains('/') || id.contains('\\') || id.starts_with('.') {
            return Err(FmuError::ModelDescription {
                path,
                source: fmu_core::md::MdError::Rule(format!("modelIdentifier '{id}' is not a valid file name")),
            });
        }
        let rel = format!("binaries/{PLATFORM}/{id}.so");
        let library = unpacked.dir().join(&rel);
        if !library.is_file() {
            let found =
                unpacked.entries.iter().filter(|e| e.starts_with("binaries/") && !e.ends_with('/')).cloned().collect();
            return Err(FmuError::MissingBinary { path, expected: rel, found });
        }
        let binding = Binding::load(&library).map_err(|e| match e {
            BindError::Load(mut message) => FmuError::Load {
                path: path.clone(),
                library: rel.clone(),
                message: {
                    if message.contains("undefined symbol: Py") || message.contains("undefined symbol: _Py") {
                        message.push_str(" (the binary expects the Python C API in the process, as pythonfmu FMUs do: preload libpython, e.g. LD_PRELOAD=/path/to/libpython3.x.so)");
                    }
                    message
                },
            },
            BindError::Missing(symbol) => FmuError::MissingSymbol {
                path: path.clone(),
                library: rel.clone(),
                symbol: symbol.to_owned(),
            },
        })?;
        let resources = unpacked.dir().join("resources");
        if !resources.exists() {
            std::fs::create_dir_all(&resources).map_err(|source| FmuError::Io { path: resources.clone(), source })?;
        }
        let index = md.model_variables.variables.iter().enumerate().map(|(k, v)| (v.name.clone(), k)).collect();
        Ok(Self { inner: Arc::new(Inner { path, md, index, library, binding, unpacked }) })
    }

    /// Reads and checks only the modelDescription.xml of the FMU file at `path`, without
    /// unpacking it or loading its binary.
    pub fn read_model_description(path: impl AsRef<Path>) -> Result<ModelDescription, FmuError> {
        let path = path.as_ref();
        let xml = archive::read_entry(path, "modelDescription.xml")?
            .ok_or_else(|| FmuError::MissingModelDescription { path: path.to_owned() })?;
        let xml = String::from_utf8(xml).map_err(|_| FmuError::NotText { path: path.to_owned() })?;
        ModelDescription::from_xml(xml.trim_start_matches('\u{feff}'))
            .map_err(|source| FmuError::ModelDescription { path: path.to_owned(), source })
    }

    /// The FMU file.
    pub fn path(&self) -> &Path {
        &self.inner.path
    }

    /// Its model description.
    pub fn model_description(&self) -> &ModelDescription {
        &self.inner.md
    }

    /// Its model identifier.
    pub fn model_identifier(&self) -> &str {
        &self.inner.md.cs().model_identifier
    }

    /// The folder it was unpacked into.
    pub fn dir(&self) -> &Path {
        self.inner.unpacked.dir()
    }

    /// Its `resources/` folder (created empty when the archive has none).
    pub fn resources_dir(&self) -> PathBuf {
        self.dir().join("resources")
    }

    /// The loaded shared library.
    pub fn library_path(&self) -> &Path {
        &self.inner.library
    }

    /// Every file entry of the archive.
    pub fn entries(&self) -> &[String] {
        &self.inner.unpacked.entries
    }

    /// A variable by name.
    pub fn variable(&self, name: &str) -> Option<&ScalarVariable> {
        self.inner.index.get(name).map(|k| &self.inner.md.model_variables.variables[*k])
    }

    /// The variable named `name`, or an error listing close names; `instance` names the
    /// asker in the error.
    pub fn lookup(&self, instance: &str, name: &str) -> Result<&ScalarVariable, FmuError> {
        self.variable(name).ok_or_else(|| FmuError::UnknownVariable {
            instance: instance.to_owned(),
            name: name.to_owned(),
            close: crate::suggest::close_names(
                name,
                self.inner.md.model_variables.variables.iter().map(|v| v.name.as_str()),
                5,
            ),
        })
    }

    /// The value reference of the Real variable named `name`.
    pub fn real_vr(&self, instance: &str, name: &str) -> Result<u32, FmuError> {
        let v = self.lookup(instance, name)?;
        if v.real.is_none() {
            return Err(FmuError::NotReal {
                instance: instance.to_owned(),
                name: name.to_owned(),
                type_name: v.type_name(),
            });
        }
        Ok(v.value_reference)
    }

    /// fmi2Instantiate as co-simulation slave named `instance`.
    pub fn instantiate(&self, instance: &str, options: SlaveOptions) -> Result<Slave, FmuError> {
        Slave::instantiate(self.clone(), instance, options)
    }

    pub(crate) fn functions(&self) -> &binding::Functions {
        &self.inner.binding.f
    }
}
