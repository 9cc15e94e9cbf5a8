//! Asking a built unit for its modelDescription.xml: load the cdylib and call its extra export
//! `fmuCoreModelDescription(resourcesDir, buffer, size) -> i64` (fmu-core's `abi`): a
//! non-negative return is the length of the XML, a negative one minus the length of an error
//! message; a NULL buffer asks for the length only. The XML is parsed with fmu-core and its
//! modelIdentifier checked; the library must export every FMI 2.0 co-simulation function.

use std::ffi::CString;
use std::os::raw::c_char;
use std::path::Path;

use fmu_core::md::{MdError, ModelDescription};

use super::PackError;
use crate::fmu::binding::missing_functions;

type DescribeFn = unsafe extern "C" fn(*const c_char, *mut c_char, usize) -> i64;

/// The modelDescription.xml (text and parsed) of the unit library at `library` for the
/// resources folder `resources`.
pub fn unit_model_description(library: &Path, resources: &Path) -> Result<(String, ModelDescription), PackError> {
    use libloading::os::unix::{Library, RTLD_LOCAL, RTLD_NOW};
    let missing =
        missing_functions(library).map_err(|message| PackError::Load { library: library.to_owned(), message })?;
    if !missing.is_empty() {
        return Err(PackError::MissingFunctions { library: library.to_owned(), names: missing });
    }
    // SAFETY: a unit library built from this workspace; RTLD_NODELETE (0x1000) keeps it mapped
    // as for FMUs, since a unit may leave threads behind.
    let lib = unsafe { Library::open(Some(library), RTLD_NOW | RTLD_LOCAL | 0x0_1000) }
        .map_err(|e| PackError::Load { library: library.to_owned(), message: e.to_string() })?;
    // SAFETY: the symbol has fmu-core's signature.
    let f: DescribeFn = *unsafe { lib.get::<DescribeFn>(b"fmuCoreModelDescription\0") }
        .map_err(|_| PackError::NotAUnit { library: library.to_owned() })?;
    let dir = CString::new(resources.to_string_lossy().as_bytes()).map_err(|_| PackError::Describe {
        library: library.to_owned(),
        resources: resources.to_owned(),
        message: "the path contains a NUL byte".into(),
    })?;
    // SAFETY: NULL buffer: the function only returns the length.
    let n = unsafe { f(dir.as_ptr(), std::ptr::null_mut(), 0) };
    let len = n.unsigned_abs() as usize;
    let mut buf = vec![0u8; len + 1];
    // SAFETY: the buffer has len + 1 bytes, room for the text and its NUL.
    let n2 = unsafe { f(dir.as_ptr(), buf.as_mut_ptr() as *mut c_char, buf.len()) };
    buf.truncate(n2.unsigned_abs() as usize);
    let text = String::from_utf8_lossy(&buf).into_owned();
    if n < 0 || n2 < 0 {
        return Err(PackError::Describe {
            library: library.to_owned(),
            resources: resources.to_owned(),
            message: text,
        });
    }
    let md = ModelDescription::from_xml(&text)
        .map_err(|source| PackError::ModelDescription { library: library.to_owned(), source })?;
    let id = &md.cs().model_identifier;
    if id.is_empty() || !id.chars().all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-') {
        return Err(PackError::ModelDescription {
            library: library.to_owned(),
            source: MdError::Rule(format!(
                "modelIdentifier '{id}' is not a usable library name (letters, digits, '_' and '-')"
            )),
        });
    }
    Ok((text, md))
}
