//! STL reader (binary and ASCII) into a validated [`TriMesh`]. Binary STL: 80-byte header,
//! u32 little-endian triangle count n, then n records of 50 bytes (normal, three vertices as
//! f32 × 3, u16 attribute), so the file is exactly 84 + 50 n bytes. ASCII STL: `solid`,
//! `facet normal … / outer loop / vertex x y z ×3 / endloop / endfacet`, `endsolid`. Stored
//! normals are ignored: the vertex order defines the face. A file is binary when its size is
//! 84 + 50 n for the count it declares (binary files may also begin with `solid`), else ASCII
//! when it begins with `solid`, else refused naming the size mismatch.
//!
//! A small reader of our own rather than the `stl_io` crate: `stl_io` reports a bare I/O error
//! without the triangle or line concerned, accepts NaN vertices and declared counts that do not
//! match the file size, and needs a newer Rust than the workspace minimum.

use std::path::Path;

use crate::mesh::{MeshError, TriMesh};

/// Read an STL file, scaling every coordinate by `scale` [1] (0.001 for a file in mm).
pub fn read_stl(path: &Path, scale: f64) -> Result<TriMesh, MeshError> {
    let name = path.display().to_string();
    let bytes = std::fs::read(path).map_err(|e| MeshError::Stl { source_name: name.clone(), reason: e.to_string() })?;
    parse_stl(&bytes, &name, scale)
}

/// Parse STL bytes (`name` appears in errors).
pub fn parse_stl(bytes: &[u8], name: &str, scale: f64) -> Result<TriMesh, MeshError> {
    let err = |reason: String| MeshError::Stl { source_name: name.into(), reason };
    if !(scale.is_finite() && scale > 0.0) {
        return Err(err(format!("scale = {scale} must be finite and > 0")));
    }
    if bytes.is_empty() {
        return Err(err("the file is empty".into()));
    }
    let declared = (bytes.len() >= 84).then(|| u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]) as u64);
    let binary_size = declared.map(|n| 84 + 50 * n);
    let looks_ascii = bytes.iter().skip_while(|b| b.is_ascii_whitespace()).take(5).eq(b"solid".iter());
    let soup = if binary_size == Some(bytes.len() as u64) {
        parse_binary(bytes, name)?
    } else if looks_ascii {
        parse_ascii(bytes, name)?
    } else {
        return Err(err(match declared {
            None => format!("{} bytes: too short for a binary STL (84-byte header) and not ASCII STL", bytes.len()),
            Some(n) => {
                let have = (bytes.len() as u64 - 84) / 50;
                let kind = if (bytes.len() as u64) < 84 + 50 * n { "truncated" } else { "wrong triangle count" };
                format!(
                    "{kind}: the binary header declares {n} triangles ({} bytes) but the file has {} bytes ({have} whole triangles)",
                    84 + 50 * n,
                    bytes.len()
                )
            }
        }));
    };
    let scaled: Vec<[[f64; 3]; 3]> = soup.iter().map(|t| t.map(|v| v.map(|x| x * scale))).collect();
    TriMesh::from_soup(&scaled, name)
}

fn parse_binary(bytes: &[u8], name: &str) -> Result<Vec<[[f64; 3]; 3]>, MeshError> {
    let n = (bytes.len() - 84) / 50;
    let f = |o: usize| f64::from(f32::from_le_bytes([bytes[o], bytes[o + 1], bytes[o + 2], bytes[o + 3]]));
    let mut out = Vec::with_capacity(n);
    for t in 0..n {
        let base = 84 + 50 * t + 12;
        let mut tri = [[0.0; 3]; 3];
        for (k, v) in tri.iter_mut().enumerate() {
            *v = [f(base + 12 * k), f(base + 12 * k + 4), f(base + 12 * k + 8)];
            if !v.iter().all(|x| x.is_finite()) {
                return Err(MeshError::NonFinite { source_name: name.into(), triangle: t, vertex: k, coords: *v });
            }
        }
        out.push(tri);
    }
    Ok(out)
}

fn parse_ascii(bytes: &[u8], name: &str) -> Result<Vec<[[f64; 3]; 3]>, MeshError> {
    let err = |line: usize, reason: String| MeshError::Stl {
        source_name: name.into(),
        reason: format!("line {line}: {reason}"),
    };
    let text = std::str::from_utf8(bytes).map_err(|e| err(0, format!("not UTF-8 text ({e})")))?;
    let mut out = Vec::new();
    let mut verts: Vec<[f64; 3]> = Vec::new();
    let mut in_facet = false;
    let mut ended = false;
    let mut last_line = 0;
    for (ln, line) in text.lines().enumerate() {
        let ln = ln + 1;
        last_line = ln;
        let mut words = line.split_whitespace();
        let Some(first) = words.next() else { continue };
        if ended {
            return Err(err(ln, format!("text after `endsolid`: `{}`", line.trim())));
        }
        match first {
            "solid" if ln_is_first(&out, in_facet) => {}
            "facet" => {
                if in_facet {
                    return Err(err(ln, "`facet` inside a facet (missing `endfacet`)".into()));
                }
                in_facet = true;
                verts.clear();
            }
            "outer" | "endloop" => {
                if !in_facet {
                    return Err(err(ln, format!("`{first}` outside a facet")));
                }
            }
            "vertex" => {
                if !in_facet {
                    return Err(err(ln, "`vertex` outside a facet".into()));
                }
                let mut v = [0.0f64; 3];
                for (k, c) in v.iter_mut().enumerate() {
                    let w = words.next().ok_or_else(|| err(ln, format!("vertex has {k} coordinates, needs 3")))?;
                    *c = w.parse().map_err(|_| err(ln, format!("vertex coordinate `{w}` is not a number")))?;
                }
                if !v.iter().all(|x| x.is_finite()) {
                    return Err(MeshError::NonFinite {
                        source_name: name.into(),
                        triangle: out.len(),
                        vertex: verts.len(),
                        coords: v,
                    });
                }
                verts.push(v);
            }
            "endfacet" => {
                if !in_facet {
                    return Err(err(ln, "`endfacet` without `facet`".into()));
                }
                if verts.len() != 3 {
                    return Err(err(ln, format!("facet {} has {} vertices, needs 3", out.len(), verts.len())));
                }
                out.push([verts[0], verts[1], verts[2]]);
                in_facet = false;
            }
            "endsolid" => {
                if in_facet {
                    return Err(err(ln, "`endsolid` inside a facet".into()));
                }
                ended = true;
            }
            other => return Err(err(ln, format!("unexpected `{other}`"))),
        }
    }
    if in_facet {
        return Err(err(last_line, format!("truncated: facet {} not closed (no `endfacet`)", out.len())));
    }
    if !ended {
        return Err(err(last_line, "truncated: no `endsolid`".into()));
    }
    if out.is_empty() {
        return Err(MeshError::Empty { source_name: name.into() });
    }
    Ok(out)
}

/// `solid` is only allowed before the first facet.
fn ln_is_first(out: &[[[f64; 3]; 3]], in_facet: bool) -> bool {
    out.is_empty() && !in_facet
}

/// Binary STL bytes of a mesh (for tests and exporting generated tools).
#[must_use]
pub fn to_binary_stl(m: &TriMesh) -> Vec<u8> {
    let mut b = vec![0u8; 80];
    b[..17].copy_from_slice(b"fmu-dem tool mesh");
    b.extend_from_slice(&(m.triangles.len() as u32).to_le_bytes());
    for t in 0..m.triangles.len() {
        let [a, p, c] = m.corners(t);
        let n = (p - a).cross(&(c - a)).normalize();
        for v in [n, a, p, c] {
            for x in v.iter() {
                b.extend_from_slice(&(*x as f32).to_le_bytes());
            }
        }
        b.extend_from_slice(&[0, 0]);
    }
    b
}

#[cfg(test)]
mod tests {
    use super::*;

    const ASCII: &str = "solid square\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 10 0 0\n   vertex 10 10 0\n  endloop\n endfacet\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 10 10 0\n   vertex 0 10 0\n  endloop\n endfacet\nendsolid square\n";

    #[test]
    fn ascii_and_binary_agree() {
        let a = parse_stl(ASCII.as_bytes(), "sq.stl", 0.001).unwrap();
        assert_eq!((a.vertices.len(), a.triangles.len()), (4, 2));
        assert!((a.area() - 1e-4).abs() < 1e-18);
        let bin = to_binary_stl(&a);
        let b = parse_stl(&bin, "sq.stl", 1.0).unwrap();
        assert_eq!(b.triangles, a.triangles);
        // f32 storage: equal within single precision.
        for (p, q) in a.vertices.iter().zip(&b.vertices) {
            assert!((0..3).all(|k| (p[k] - q[k]).abs() < 1e-9));
        }
        // A binary file whose header happens to start with `solid` is still binary.
        let mut bin2 = bin.clone();
        bin2[..5].copy_from_slice(b"solid");
        assert_eq!(parse_stl(&bin2, "x", 1.0).unwrap().triangles.len(), 2);
    }

    #[test]
    fn malformed_files_are_refused_with_the_reason() {
        let a = parse_stl(ASCII.as_bytes(), "sq.stl", 1.0).unwrap();
        let bin = to_binary_stl(&a);
        let e = parse_stl(&bin[..bin.len() - 7], "sq.stl", 1.0).unwrap_err().to_string();
        assert!(e.contains("truncated") && e.contains("declares 2 triangles"), "{e}");
        let mut more = bin.clone();
        more[80] = 1;
        let e = parse_stl(&more, "sq.stl", 1.0).unwrap_err().to_string();
        assert!(e.contains("wrong triangle count") && e.contains("declares 1"), "{e}");
        let mut nan = bin.clone();
        nan[84 + 50 + 12 + 12 + 4..84 + 50 + 12 + 12 + 8].copy_from_slice(&f32::NAN.to_le_bytes());
        let e = parse_stl(&nan, "sq.stl", 1.0).unwrap_err().to_string();
        assert!(e.contains("triangle 1 vertex 1") && e.contains("not finite"), "{e}");
        let e = parse_stl(b"", "e.stl", 1.0).unwrap_err().to_string();
        assert!(e.contains("empty"), "{e}");
        let e = parse_stl(b"solid x\nendsolid x\n", "e.stl", 1.0).unwrap_err().to_string();
        assert!(e.contains("no triangles"), "{e}");
        let cut = &ASCII[..ASCII.find("endloop").unwrap()];
        let e = parse_stl(cut.as_bytes(), "c.stl", 1.0).unwrap_err().to_string();
        assert!(e.contains("truncated"), "{e}");
        let bad = ASCII.replacen("vertex 10 0 0", "vertex 10 zero 0", 1);
        let e = parse_stl(bad.as_bytes(), "b.stl", 1.0).unwrap_err().to_string();
        assert!(e.contains("line 5") && e.contains("`zero`"), "{e}");
        let degen = ASCII.replacen("vertex 10 10 0\n  endloop", "vertex 20 0 0\n  endloop", 1);
        let e = parse_stl(degen.as_bytes(), "d.stl", 1.0).unwrap_err().to_string();
        assert!(e.contains("degenerate") && e.contains("[0]"), "{e}");
        let e = parse_stl(ASCII.as_bytes(), "sq.stl", f64::NAN).unwrap_err().to_string();
        assert!(e.contains("scale"), "{e}");
    }
}
