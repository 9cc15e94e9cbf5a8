//! Triangle meshes of tool bodies: indexed vertices [m] and triangles whose vertex order gives
//! the outward normal by the right-hand rule, n = (b − a) × (c − a) / |…|. Validation (finite
//! vertices, indices in range, no zero-area faces), surface area A = Σ |(b − a) × (c − a)| / 2,
//! enclosed volume by the divergence theorem V = Σ a · (b × c) / 6 (positive for outward normals
//! of a closed surface), and the watertightness test (every edge used by exactly two faces, once
//! in each direction).

use std::collections::HashMap;
use std::sync::Arc;

use nalgebra::Matrix3;
use serde::{Deserialize, Serialize};

use crate::Vec3;

/// A face is degenerate when its doubled area |(b − a) × (c − a)| is below this fraction of its
/// longest edge squared (a needle or a point) [1].
pub(crate) const DEGENERATE_RATIO: f64 = 1e-12;

/// Why a mesh was refused.
#[derive(Debug, thiserror::Error, Clone, PartialEq)]
pub enum MeshError {
    /// No triangles.
    #[error("{source_name}: the mesh has no triangles")]
    Empty {
        /// File or generator name.
        source_name: String,
    },
    /// A vertex coordinate is NaN or infinite.
    #[error("{source_name}: triangle {triangle} vertex {vertex} is not finite: {coords:?}")]
    NonFinite {
        /// File or generator name.
        source_name: String,
        /// Triangle number (0-based, file order).
        triangle: usize,
        /// Vertex within the triangle (0..3).
        vertex: usize,
        /// The coordinates read.
        coords: [f64; 3],
    },
    /// A triangle refers to a vertex that does not exist.
    #[error("{source_name}: triangle {triangle} refers to vertex {index}, but there are {count} vertices")]
    BadIndex {
        /// File or generator name.
        source_name: String,
        /// Triangle number.
        triangle: usize,
        /// The index.
        index: u32,
        /// Number of vertices.
        count: usize,
    },
    /// Zero-area faces (repeated vertices, collinear vertices).
    #[error("{source_name}: {count} degenerate (zero-area) triangle(s), first: {first:?} (0-based)")]
    Degenerate {
        /// File or generator name.
        source_name: String,
        /// How many.
        count: usize,
        /// The first few triangle numbers.
        first: Vec<usize>,
    },
    /// The STL file could not be read or parsed.
    #[error("{source_name}: {reason}")]
    Stl {
        /// File name.
        source_name: String,
        /// What is wrong, with the position in the file.
        reason: String,
    },
    /// A generator parameter is out of range.
    #[error("{generator}.{field} = {value}: {reason}")]
    Parameter {
        /// Generator (tool shape type).
        generator: &'static str,
        /// Parameter.
        field: &'static str,
        /// Value given.
        value: f64,
        /// The allowed range.
        reason: String,
    },
}

/// An indexed triangle mesh [m].
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct TriMesh {
    /// Vertex positions [m].
    pub vertices: Vec<[f64; 3]>,
    /// Triangles as vertex indices, counter-clockwise seen from outside.
    pub triangles: Vec<[u32; 3]>,
}

impl TriMesh {
    /// A validated mesh (`source_name` names the file or generator in errors): at least one
    /// triangle, finite vertices, indices in range, no zero-area face.
    pub fn new(vertices: Vec<[f64; 3]>, triangles: Vec<[u32; 3]>, source_name: &str) -> Result<Self, MeshError> {
        let m = Self { vertices, triangles };
        m.validate(source_name)?;
        Ok(m)
    }

    /// A validated mesh from a triangle soup (as STL stores it): bit-identical vertices are merged.
    pub fn from_soup(tris: &[[[f64; 3]; 3]], source_name: &str) -> Result<Self, MeshError> {
        if tris.is_empty() {
            return Err(MeshError::Empty { source_name: source_name.into() });
        }
        for (t, tri) in tris.iter().enumerate() {
            for (k, v) in tri.iter().enumerate() {
                if !v.iter().all(|x| x.is_finite()) {
                    return Err(MeshError::NonFinite {
                        source_name: source_name.into(),
                        triangle: t,
                        vertex: k,
                        coords: *v,
                    });
                }
            }
        }
        let mut index: HashMap<[u64; 3], u32> = HashMap::new();
        let mut vertices = Vec::new();
        let mut triangles = Vec::with_capacity(tris.len());
        for tri in tris {
            let mut ids = [0u32; 3];
            for (k, v) in tri.iter().enumerate() {
                // +0.0 and −0.0 are the same point.
                let key = v.map(|x| (x + 0.0).to_bits());
                ids[k] = *index.entry(key).or_insert_with(|| {
                    vertices.push(*v);
                    (vertices.len() - 1) as u32
                });
            }
            triangles.push(ids);
        }
        Self::new(vertices, triangles, source_name)
    }

    /// Check the mesh (see [`TriMesh::new`]).
    pub fn validate(&self, source_name: &str) -> Result<(), MeshError> {
        if self.triangles.is_empty() {
            return Err(MeshError::Empty { source_name: source_name.into() });
        }
        let n = self.vertices.len();
        let mut degenerate = Vec::new();
        for (t, tri) in self.triangles.iter().enumerate() {
            for (k, &i) in tri.iter().enumerate() {
                let Some(v) = self.vertices.get(i as usize) else {
                    return Err(MeshError::BadIndex {
                        source_name: source_name.into(),
                        triangle: t,
                        index: i,
                        count: n,
                    });
                };
                if !v.iter().all(|x| x.is_finite()) {
                    return Err(MeshError::NonFinite {
                        source_name: source_name.into(),
                        triangle: t,
                        vertex: k,
                        coords: *v,
                    });
                }
            }
            if self.is_degenerate(t) {
                degenerate.push(t);
            }
        }
        if !degenerate.is_empty() {
            return Err(MeshError::Degenerate {
                source_name: source_name.into(),
                count: degenerate.len(),
                first: degenerate.into_iter().take(8).collect(),
            });
        }
        Ok(())
    }

    /// Corner positions of triangle `t` [m].
    #[must_use]
    pub fn corners(&self, t: usize) -> [Vec3; 3] {
        self.triangles[t].map(|i| Vec3::from(self.vertices[i as usize]))
    }

    fn is_degenerate(&self, t: usize) -> bool {
        let [a, b, c] = self.corners(t);
        let longest = (b - a).norm_squared().max((c - b).norm_squared()).max((a - c).norm_squared());
        let doubled = (b - a).cross(&(c - a)).norm();
        !(doubled > DEGENERATE_RATIO * longest)
    }

    /// Surface area [m²].
    #[must_use]
    pub fn area(&self) -> f64 {
        (0..self.triangles.len())
            .map(|t| {
                let [a, b, c] = self.corners(t);
                0.5 * (b - a).cross(&(c - a)).norm()
            })
            .sum()
    }

    /// Enclosed volume [m³] (signed: positive for outward normals; meaningful for closed meshes).
    #[must_use]
    pub fn volume(&self) -> f64 {
        (0..self.triangles.len())
            .map(|t| {
                let [a, b, c] = self.corners(t);
                a.dot(&b.cross(&c)) / 6.0
            })
            .sum()
    }

    /// `Ok` if every edge is shared by exactly two faces traversing it in opposite directions
    /// (closed, consistently oriented); otherwise the first offending edge.
    pub fn check_watertight(&self) -> Result<(), String> {
        let mut directed: HashMap<(u32, u32), u32> = HashMap::new();
        for tri in &self.triangles {
            for k in 0..3 {
                *directed.entry((tri[k], tri[(k + 1) % 3])).or_default() += 1;
            }
        }
        let mut edges: Vec<_> = directed.iter().collect();
        edges.sort();
        for (&(a, b), &count) in edges {
            let back = directed.get(&(b, a)).copied().unwrap_or(0);
            if count != 1 || back != 1 {
                return Err(format!(
                    "edge ({a}, {b}) is used {count} time(s) in this direction and {back} time(s) in the other"
                ));
            }
        }
        Ok(())
    }

    /// The mesh with every vertex scaled by `s` [1] (e.g. 0.001 for a file in mm).
    #[must_use]
    pub fn scaled(mut self, s: f64) -> Self {
        for v in &mut self.vertices {
            *v = v.map(|x| x * s);
        }
        self
    }

    /// The mesh rotated by `rot` then translated by `shift` [m].
    #[must_use]
    pub fn transformed(mut self, rot: &Matrix3<f64>, shift: &Vec3) -> Self {
        for v in &mut self.vertices {
            *v = (rot * Vec3::from(*v) + shift).into();
        }
        self
    }

    /// Append the triangles of `other` (as a separate component).
    pub fn append(&mut self, other: &TriMesh) {
        let off = self.vertices.len() as u32;
        self.vertices.extend_from_slice(&other.vertices);
        self.triangles.extend(other.triangles.iter().map(|t| t.map(|i| i + off)));
    }

    /// Radius of the smallest origin-centred sphere containing every vertex [m].
    #[must_use]
    pub fn bounding_radius(&self) -> f64 {
        self.vertices.iter().map(|v| Vec3::from(*v).norm()).fold(0.0, f64::max)
    }
}

/// A tool's mesh: the triangles (saved with the state) and the contact structures built from
/// them (rebuilt on restore), shared between clones.
#[derive(Clone)]
pub(crate) struct MeshBody {
    pub(crate) data: Arc<TriMesh>,
    pub(crate) shape: Arc<crate::contact::sphere_mesh::MeshShape>,
}

impl MeshBody {
    pub(crate) fn new(m: TriMesh) -> Self {
        let shape = Arc::new(crate::contact::sphere_mesh::MeshShape::new(&m));
        Self { data: Arc::new(m), shape }
    }
}

impl std::fmt::Debug for MeshBody {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "MeshBody({} vertices, {} triangles)", self.data.vertices.len(), self.data.triangles.len())
    }
}

impl PartialEq for MeshBody {
    fn eq(&self, other: &Self) -> bool {
        self.data == other.data
    }
}

impl Serialize for MeshBody {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        self.data.serialize(s)
    }
}

impl<'de> Deserialize<'de> for MeshBody {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let m = TriMesh::deserialize(d)?;
        m.validate("saved state").map_err(serde::de::Error::custom)?;
        Ok(MeshBody::new(m))
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// Unit cube [0, 1]³, outward.
    pub(crate) fn cube() -> TriMesh {
        let v: Vec<[f64; 3]> = (0..8).map(|i| [(i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64]).collect();
        let quads = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]];
        let t = quads.iter().flat_map(|q| [[q[0], q[1], q[2]], [q[0], q[2], q[3]]]).collect();
        TriMesh::new(v, t, "cube").unwrap()
    }

    #[test]
    fn cube_measures() {
        let m = cube();
        assert!((m.volume() - 1.0).abs() < 1e-15);
        assert!((m.area() - 6.0).abs() < 1e-15);
        m.check_watertight().unwrap();
        let s = m.clone().scaled(0.5);
        assert!((s.volume() - 0.125).abs() < 1e-15);
        let mut open = m.clone();
        open.triangles.pop();
        assert!(open.check_watertight().is_err());
        let mut flipped = m;
        flipped.triangles[0].swap(1, 2);
        assert!(flipped.check_watertight().is_err());
    }

    #[test]
    fn refuses_bad_meshes() {
        let e = TriMesh::new(vec![], vec![], "x.stl").unwrap_err();
        assert!(matches!(e, MeshError::Empty { .. }), "{e}");
        let v = vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [2.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
        let e = TriMesh::new(v.clone(), vec![[0, 1, 3], [0, 1, 2]], "x.stl").unwrap_err();
        assert!(e.to_string().contains("1 degenerate") && e.to_string().contains("[1]"), "{e}");
        let e = TriMesh::new(v.clone(), vec![[0, 1, 7]], "x.stl").unwrap_err();
        assert!(e.to_string().contains("vertex 7"), "{e}");
        let e = TriMesh::from_soup(&[[[0.0; 3], [1.0, 0.0, f64::NAN], [0.0, 1.0, 0.0]]], "x.stl").unwrap_err();
        assert!(e.to_string().contains("triangle 0 vertex 1"), "{e}");
        let m = TriMesh::from_soup(
            &[[[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]], [[1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0]]],
            "q",
        )
        .unwrap();
        assert_eq!(m.vertices.len(), 4);
    }
}
