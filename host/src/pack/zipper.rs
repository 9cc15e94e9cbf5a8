//! Writing a deterministic FMU archive: entries sorted by name, forward slashes, deflate, the
//! DOS epoch (1980-01-01) as every timestamp, fixed permissions (0644; 0755 for the binary).

use std::collections::BTreeMap;
use std::io::Write;
use std::path::Path;

use fmu_core::md::ModelDescription;
use zip::write::SimpleFileOptions;

use super::{doc, io, PackError};

/// Collects the files under `dir` (recursively, following links, at most 64 levels) as
/// `prefix/relative/path` → contents.
fn collect(
    dir: &Path,
    prefix: &str,
    out: &mut BTreeMap<String, (Vec<u8>, u32)>,
    depth: usize,
) -> Result<(), PackError> {
    if depth > 64 {
        return Err(PackError::Io {
            path: dir.to_owned(),
            source: std::io::Error::other("more than 64 nested folders (a link cycle?)"),
        });
    }
    let mut names: Vec<_> = std::fs::read_dir(dir)
        .map_err(io(dir))?
        .map(|e| e.map(|e| e.path()))
        .collect::<Result<_, _>>()
        .map_err(io(dir))?;
    names.sort();
    for p in names {
        let name = p.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
        let key = format!("{prefix}/{name}");
        if p.is_dir() {
            collect(&p, &key, out, depth + 1)?;
        } else {
            let bytes = std::fs::read(&p).map_err(io(&p))?;
            out.insert(key, (bytes, 0o644));
        }
    }
    Ok(())
}

/// Writes the FMU `target` from its description (text and parsed), the unit library and the
/// resources folder.
pub fn write_fmu(
    target: &Path,
    xml: &str,
    md: &ModelDescription,
    library: &Path,
    resources: Option<&Path>,
) -> Result<(), PackError> {
    let mut entries: BTreeMap<String, (Vec<u8>, u32)> = BTreeMap::new();
    entries.insert("modelDescription.xml".into(), (xml.as_bytes().to_vec(), 0o644));
    let so = std::fs::read(library).map_err(io(library))?;
    entries.insert(format!("binaries/{}/{}.so", crate::fmu::PLATFORM, md.cs().model_identifier), (so, 0o755));
    entries.insert("documentation/index.html".into(), (doc::index_html(md).into_bytes(), 0o644));
    if let Some(r) = resources {
        collect(r, "resources", &mut entries, 0)?;
    }
    let zerr = |e: zip::result::ZipError| PackError::Zip { path: target.to_owned(), message: e.to_string() };
    let tmp = target.with_extension("fmu.part");
    let file = std::fs::File::create(&tmp).map_err(io(&tmp))?;
    let mut z = zip::ZipWriter::new(file);
    for (name, (bytes, mode)) in &entries {
        let opts = SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated)
            .last_modified_time(zip::DateTime::default())
            .unix_permissions(*mode);
        z.start_file(name.as_str(), opts).map_err(zerr)?;
        z.write_all(bytes).map_err(io(&tmp))?;
    }
    z.finish().map_err(zerr)?;
    std::fs::rename(&tmp, target).map_err(io(target))?;
    Ok(())
}
