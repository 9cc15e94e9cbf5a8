//! Unpacking an FMU archive (FMI 2.0.5 §2.3) into a private temporary folder, refusing entry
//! names that could escape it: `..` components, absolute paths, backslashes, and links.

use std::fs;
use std::io::{Read, Write};
use std::path::{Component, Path, PathBuf};

use super::error::FmuError;

/// An FMU unpacked into a private folder that is removed when this is dropped.
#[derive(Debug)]
pub struct Unpacked {
    dir: tempfile::TempDir,
    /// Every file entry, as written in the archive (forward slashes).
    pub entries: Vec<String>,
}

impl Unpacked {
    /// The folder the archive was unpacked into.
    pub fn dir(&self) -> &Path {
        self.dir.path()
    }
}

/// Checks one entry name; returns the relative path it may be written to.
pub fn safe_entry_path(archive: &Path, name: &str) -> Result<PathBuf, FmuError> {
    let refuse = |why| FmuError::UnsafeEntry { path: archive.to_owned(), entry: name.to_owned(), why };
    if name.contains('\\') {
        return Err(refuse("it contains a backslash (FMI 2.0 requires forward slashes)"));
    }
    if name.starts_with('/') {
        return Err(refuse("it is an absolute path"));
    }
    if name.contains('\0') {
        return Err(refuse("it contains a NUL byte"));
    }
    let p = Path::new(name);
    let mut out = PathBuf::new();
    for c in p.components() {
        match c {
            Component::Normal(s) => out.push(s),
            Component::CurDir => {}
            Component::ParentDir => return Err(refuse("it contains a '..' component")),
            Component::RootDir | Component::Prefix(_) => return Err(refuse("it is an absolute path")),
        }
    }
    Ok(out)
}

/// Unpacks the archive at `path`.
pub fn unpack(path: &Path) -> Result<Unpacked, FmuError> {
    let io = |p: &Path| {
        let p = p.to_owned();
        move |source| FmuError::Io { path: p, source }
    };
    let file = fs::File::open(path).map_err(io(path))?;
    let mut zip =
        zip::ZipArchive::new(file).map_err(|e| FmuError::NotZip { path: path.to_owned(), message: e.to_string() })?;
    let dir = tempfile::Builder::new().prefix("seedsim-fmu-").tempdir().map_err(io(&std::env::temp_dir()))?;
    let mut entries = Vec::new();
    for k in 0..zip.len() {
        let mut entry =
            zip.by_index(k).map_err(|e| FmuError::NotZip { path: path.to_owned(), message: e.to_string() })?;
        let name = entry.name().to_owned();
        let rel = safe_entry_path(path, &name)?;
        if entry.is_symlink() {
            return Err(FmuError::UnsafeEntry { path: path.to_owned(), entry: name, why: "it is a symbolic link" });
        }
        let target = dir.path().join(&rel);
        if entry.is_dir() {
            fs::create_dir_all(&target).map_err(io(&target))?;
            continue;
        }
        if let Some(parent) = target.parent() {
            fs::create_dir_all(parent).map_err(io(parent))?;
        }
        let mut bytes = Vec::with_capacity(entry.size() as usize);
        entry
            .read_to_end(&mut bytes)
            .map_err(|e| FmuError::NotZip { path: path.to_owned(), message: format!("entry '{name}': {e}") })?;
        let mut out = fs::File::create(&target).map_err(io(&target))?;
        out.write_all(&bytes).map_err(io(&target))?;
        entries.push(name);
    }
    Ok(Unpacked { dir, entries })
}

/// Reads one entry of the archive at `path` (`None` when it has no such entry).
pub fn read_entry(path: &Path, name: &str) -> Result<Option<Vec<u8>>, FmuError> {
    let file = fs::File::open(path).map_err(|source| FmuError::Io { path: path.to_owned(), source })?;
    let mut zip =
        zip::ZipArchive::new(file).map_err(|e| FmuError::NotZip { path: path.to_owned(), message: e.to_string() })?;
    let mut entry = match zip.by_name(name) {
        Ok(e) => e,
        Err(zip::result::ZipError::FileNotFound) => return Ok(None),
        Err(e) => return Err(FmuError::NotZip { path: path.to_owned(), message: e.to_string() }),
    };
    let mut bytes = Vec::new();
    entry
        .read_to_end(&mut bytes)
        .map_err(|e| FmuError::NotZip { path: path.to_owned(), message: format!("entry '{name}': {e}") })?;
    Ok(Some(bytes))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn refuses_escaping_names() {
        let a = Path::new("x.fmu");
        assert!(safe_entry_path(a, "../evil").is_err());
        assert!(safe_entry_path(a, "resources/../../evil").is_err());
        assert!(safe_entry_path(a, "/etc/passwd").is_err());
        assert!(safe_entry_path(a, "binaries\\linux64\\a.so").is_err());
        assert_eq!(safe_entry_path(a, "./resources/a.txt").unwrap(), PathBuf::from("resources/a.txt"));
    }
}
