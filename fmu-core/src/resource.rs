//! Parsing of `fmuResourceLocation` (FMI 2.0 §2.1.6): an RFC 3986 `file` URI to the FMU's
//! `resources/` directory, accepted as `file:///abs/path`, `file:/abs/path` and
//! `file://localhost/abs/path`, with percent-encoded bytes decoded.

use std::path::PathBuf;

/// Converts a resource location URI into a directory path, or says what is wrong with it.
pub fn resource_dir(uri: &str) -> Result<PathBuf, String> {
    let rest = if let Some(r) = uri.strip_prefix("file://localhost/") {
        format!("/{r}")
    } else if let Some(r) = uri.strip_prefix("file:///") {
        format!("/{r}")
    } else if let Some(r) = uri.strip_prefix("file://") {
        return Err(format!(
            "fmuResourceLocation '{uri}' names a remote host ('{}'); only local file URIs are supported",
            r.split('/').next().unwrap_or("")
        ));
    } else if let Some(r) = uri.strip_prefix("file:/") {
        format!("/{r}")
    } else {
        return Err(format!("fmuResourceLocation '{uri}' is not a file URI (expected file:///absolute/path)"));
    };
    let decoded =
        percent_decode(&rest).ok_or_else(|| format!("fmuResourceLocation '{uri}' has a malformed percent escape"))?;
    Ok(PathBuf::from(decoded))
}

fn percent_decode(s: &str) -> Option<String> {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut k = 0;
    while k < bytes.len() {
        if bytes[k] == b'%' {
            let hex = std::str::from_utf8(bytes.get(k + 1..k + 3)?).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            k += 3;
        } else {
            out.push(bytes[k]);
            k += 1;
        }
    }
    String::from_utf8(out).ok()
}

/// The URI form of a directory path, as a master passes it (`file:///…`, spaces and other
/// reserved bytes percent-encoded).
pub fn resource_uri(dir: &std::path::Path) -> String {
    let mut s = String::from("file://");
    for b in dir.to_string_lossy().bytes() {
        if b.is_ascii_alphanumeric() || b"/-._~".contains(&b) {
            s.push(b as char);
        } else {
            s.push_str(&format!("%{b:02X}"));
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn accepts_the_forms_masters_pass() {
        assert_eq!(resource_dir("file:///tmp/a/resources").unwrap(), PathBuf::from("/tmp/a/resources"));
        assert_eq!(resource_dir("file:/tmp/a/resources").unwrap(), PathBuf::from("/tmp/a/resources"));
        assert_eq!(resource_dir("file://localhost/tmp/a").unwrap(), PathBuf::from("/tmp/a"));
        assert_eq!(resource_dir("file:///tmp/my%20dir").unwrap(), PathBuf::from("/tmp/my dir"));
        assert!(resource_dir("http://x/y").is_err());
        assert!(resource_dir("file://server/share").is_err());
        assert!(resource_dir("file:///bad%zz").is_err());
    }

    #[test]
    fn uri_round_trips() {
        let p = std::path::Path::new("/tmp/with space/résumé");
        assert_eq!(resource_dir(&resource_uri(p)).unwrap(), p);
    }
}
