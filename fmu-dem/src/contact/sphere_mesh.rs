//! `MeshShape::contacts`: sphere against a triangle mesh (a two-sided surface, as LIGGGHTS and
//! EDEM treat geometry), in the body frame. Per triangle the closest point q to the centre c:
//! the projection onto the plane if it falls inside (barycentric coordinates ≥ −ε), classified
//! as face, edge or vertex by which coordinates are within ε of 0; otherwise the nearest of the
//! three edge segments, classified edge or vertex by its parameter. Overlap δ = r − |c − q|.
//!
//! One smooth surface must give one contact, however many triangles the sphere touches. The
//! contacts kept are the local minima of the distance over the surface: a face contact always;
//! an edge contact only if every face sharing the edge also found its closest point on that edge;
//! a vertex contact only if every face around the vertex found its closest point at that vertex
//! (otherwise a neighbouring face is closer and already counted). Repeats of the same edge or
//! vertex are merged, and of the remaining contacts, sorted by distance, one whose normal
//! coincides with a nearer one's (within `NORMAL_TOL`) is dropped (a thin plate's far side, a
//! feature found twice by rounding). A face-plane projection keeps the plane's formula
//! d = (c − a)·n̂, so a sphere on a tessellated plane gets the analytic plane's force bit for bit
//! wherever its contact point lies (face, shared edge or vertex). Several contacts remain only
//! where the surface is concave (a sphere in a corner) or has sharp features; they are ordered
//! by their normal's component along a fixed direction, and that order is their history slot.

use std::cell::RefCell;

use crate::bvh::Bvh;
use crate::mesh::TriMesh;
use crate::Vec3;

use super::ContactGeometry;

/// Tolerance on barycentric coordinates and edge parameters for face/edge/vertex classification [1].
pub(crate) const FEATURE_EPS: f64 = 1e-9;
/// Two contacts of one sphere whose unit normals n₁, n₂ have 1 − n₁·n₂ below this (angle under
/// 2.6°) are one contact: the farther lies behind the nearer along almost the same ray (a thin
/// shell's far side, a feature found twice by rounding) [1].
pub(crate) const NORMAL_TOL: f64 = 1e-3;
/// Most contacts one sphere keeps with one mesh (history slots per particle–mesh pair).
pub(crate) const MAX_MESH_CONTACTS: usize = 4;

/// The surface feature a closest point lies on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Feature {
    /// Interior of triangle t.
    Face(u32),
    /// Edge (global edge index).
    Edge(u32),
    /// Vertex (global vertex index).
    Vertex(u32),
}

/// One sphere–mesh contact in the body frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MeshContact {
    /// Geometry (normal from the centre towards the surface, overlap [m], closest point [m]).
    pub geom: ContactGeometry,
    /// Feature of the closest point.
    pub feature: Feature,
}

/// A blank entry for contact buffers.
pub(crate) const EMPTY_CONTACT: MeshContact = MeshContact {
    geom: ContactGeometry { normal: Vec3::new(0.0, 0.0, 0.0), overlap: 0.0, point: Vec3::new(0.0, 0.0, 0.0) },
    feature: Feature::Face(0),
};

#[derive(Clone, Copy, Debug)]
struct TriData {
    a: Vec3,
    e0: Vec3,
    e1: Vec3,
    n: Vec3,
    d00: f64,
    d01: f64,
    d11: f64,
    inv: f64,
    /// Global vertex indices.
    v: [u32; 3],
    /// Global edge indices of (v0 v1), (v1 v2), (v2 v0).
    e: [u32; 3],
}

/// A mesh prepared for contact: per-triangle data, edge and vertex adjacency, BVH.
#[derive(Clone, Debug)]
pub struct MeshShape {
    tris: Vec<TriData>,
    /// Number of faces around edge k: `edge_start[k + 1] − edge_start[k]`.
    edge_start: Vec<u32>,
    /// Number of faces around vertex k, likewise.
    vert_start: Vec<u32>,
    bvh: Bvh,
    bounding_radius: f64,
}

#[derive(Clone, Copy, Debug)]
struct Hit {
    tri: u32,
    feature: Feature,
    dist: f64,
    q: Vec3,
    /// Unit normal from the centre towards q.
    n: Vec3,
}

thread_local! {
    static HITS: RefCell<Vec<Hit>> = const { RefCell::new(Vec::new()) };
}

/// Prefix sums of how often each of 0..n occurs in `items`.
fn starts(n: usize, items: &[u32]) -> Vec<u32> {
    let mut start = vec![0u32; n + 1];
    for &k in items {
        start[k as usize + 1] += 1;
    }
    for k in 0..n {
        start[k + 1] += start[k];
    }
    start
}

impl MeshShape {
    /// Prepare a (validated) mesh given in the body frame [m].
    #[must_use]
    pub fn new(m: &TriMesh) -> Self {
        let mut edge_id: std::collections::HashMap<(u32, u32), u32> = std::collections::HashMap::new();
        let mut edge_items = Vec::new();
        let mut vert_items = Vec::new();
        let mut tris = Vec::with_capacity(m.triangles.len());
        let mut boxes = Vec::with_capacity(m.triangles.len());
        for (t, tri) in m.triangles.iter().enumerate() {
            let [a, b, c] = m.corners(t);
            let (e0, e1) = (b - a, c - a);
            let n = e0.cross(&e1).normalize();
            let (d00, d01, d11) = (e0.dot(&e0), e0.dot(&e1), e1.dot(&e1));
            let mut e = [0u32; 3];
            for k in 0..3 {
                let (p, q) = (tri[k], tri[(k + 1) % 3]);
                let key = (p.min(q), p.max(q));
                let next = edge_id.len() as u32;
                e[k] = *edge_id.entry(key).or_insert(next);
                edge_items.push(e[k]);
                vert_items.push(tri[k]);
            }
            tris.push(TriData { a, e0, e1, n, d00, d01, d11, inv: 1.0 / (d00 * d11 - d01 * d01), v: *tri, e });
            boxes.push((a.inf(&b).inf(&c), a.sup(&b).sup(&c)));
        }
        Self {
            tris,
            edge_start: starts(edge_id.len(), &edge_items),
            vert_start: starts(m.vertices.len(), &vert_items),
            bvh: Bvh::build(&boxes),
            bounding_radius: m.bounding_radius(),
        }
    }

    /// Radius of the smallest body-frame-origin sphere containing the mesh [m].
    #[must_use]
    pub fn bounding_radius(&self) -> f64 {
        self.bounding_radius
    }

    /// Number of triangles.
    #[must_use]
    pub fn triangle_count(&self) -> usize {
        self.tris.len()
    }

    /// Closest point of triangle t to c, if closer than r.
    #[inline]
    fn closest(&self, t: u32, c: &Vec3, r: f64) -> Option<Hit> {
        let d = &self.tris[t as usize];
        let ap = c - d.a;
        let h = ap.dot(&d.n);
        if h.abs() >= r {
            return None;
        }
        let (d20, d21) = (ap.dot(&d.e0), ap.dot(&d.e1));
        let v = (d.d11 * d20 - d.d01 * d21) * d.inv;
        let w = (d.d00 * d21 - d.d01 * d20) * d.inv;
        let u = 1.0 - v - w;
        if u >= -FEATURE_EPS && v >= -FEATURE_EPS && w >= -FEATURE_EPS {
            // Projection inside: plane formula. Coordinates near 0 mark an edge or vertex.
            let small = [u <= FEATURE_EPS, v <= FEATURE_EPS, w <= FEATURE_EPS];
            let feature = match small {
                [false, false, false] => Feature::Face(t),
                // u ≈ 0: edge v1 v2 (index 1); v ≈ 0: edge v2 v0 (2); w ≈ 0: edge v0 v1 (0).
                [true, false, false] => Feature::Edge(d.e[1]),
                [false, true, false] => Feature::Edge(d.e[2]),
                [false, false, true] => Feature::Edge(d.e[0]),
                // Two ≈ 0: the vertex whose own coordinate is ≈ 1.
                [false, true, true] => Feature::Vertex(d.v[0]),
                [true, false, true] => Feature::Vertex(d.v[1]),
                [true, true, false] => Feature::Vertex(d.v[2]),
                [true, true, true] => Feature::Face(t),
            };
            let n = if h > 0.0 { -d.n } else { d.n };
            return Some(Hit { tri: t, feature, dist: h.abs(), q: c - d.n * h, n });
        }
        // Outside: nearest point on the three edges.
        let corners = [d.a, d.a + d.e0, d.a + d.e1];
        let mut best: Option<(f64, Vec3, Feature)> = None;
        for k in 0..3 {
            let (p0, p1) = (corners[k], corners[(k + 1) % 3]);
            let e = p1 - p0;
            let s = ((c - p0).dot(&e) / e.dot(&e)).clamp(0.0, 1.0);
            let (q, f) = if s <= FEATURE_EPS {
                (p0, Feature::Vertex(d.v[k]))
            } else if s >= 1.0 - FEATURE_EPS {
                (p1, Feature::Vertex(d.v[(k + 1) % 3]))
            } else {
                (p0 + e * s, Feature::Edge(d.e[k]))
            };
            let d2 = (q - c).norm_squared();
            if best.map_or(true, |(b, _, _)| d2 < b) {
                best = Some((d2, q, f));
            }
        }
        let (d2, q, feature) = best?;
        if d2 >= r * r || d2 == 0.0 {
            return None;
        }
        let dist = d2.sqrt();
        Some(Hit { tri: t, feature, dist, q, n: (q - c) / dist })
    }

    /// Deduplicated contacts of a sphere (centre `c` [m] in the body frame, radius `r` [m]),
    /// written to `out` ordered by history slot; returns their number (at most `MAX_MESH_CONTACTS`, 4).
    pub fn contacts(&self, c: &Vec3, r: f64, out: &mut [MeshContact; MAX_MESH_CONTACTS]) -> usize {
        HITS.with(|cell| {
            let mut hits = cell.borrow_mut();
            hits.clear();
            self.bvh.query_sphere(c, r, |t| {
                if let Some(h) = self.closest(t, c, r) {
                    hits.push(h);
                }
            });
            self.select(&mut hits, out)
        })
    }

    /// Is hit `k` a local minimum of the distance, reported first for its feature? A face
    /// always; an edge or vertex if every face around it reported it (each triangle reports one
    /// feature, so counting the reports suffices: O(hits) per hit).
    fn keep(&self, hits: &[Hit], k: usize) -> bool {
        let h = &hits[k];
        let (s, t) = match h.feature {
            Feature::Face(_) => return true,
            Feature::Edge(e) => (self.edge_start[e as usize], self.edge_start[e as usize + 1]),
            Feature::Vertex(v) => (self.vert_start[v as usize], self.vert_start[v as usize + 1]),
        };
        if hits[..k].iter().any(|o| o.feature == h.feature) {
            return false;
        }
        hits[k..].iter().filter(|o| o.feature == h.feature).count() == (t - s) as usize
    }

    fn select(&self, hits: &mut [Hit], out: &mut [MeshContact; MAX_MESH_CONTACTS]) -> usize {
        if hits.is_empty() {
            return 0;
        }
        // Deterministic order whatever the BVH visiting order: by distance, faces first, then
        // by triangle.
        let rank = |f: &Feature| match f {
            Feature::Face(_) => 0,
            Feature::Edge(_) => 1,
            Feature::Vertex(_) => 2,
        };
        hits.sort_unstable_by(|a, b| {
            a.dist.total_cmp(&b.dist).then(rank(&a.feature).cmp(&rank(&b.feature))).then(a.tri.cmp(&b.tri))
        });
        let mut n = 0;
        let mut push = |h: &Hit, n: &mut usize| {
            if *n < MAX_MESH_CONTACTS && !out[..*n].iter().any(|o| 1.0 - o.geom.normal.dot(&h.n) < NORMAL_TOL) {
                out[*n] =
                    MeshContact { geom: ContactGeometry { normal: h.n, overlap: 0.0, point: h.q }, feature: h.feature };
                // Overlap filled by the caller's radius: stored as distance for now.
                out[*n].geom.overlap = h.dist;
                *n += 1;
            }
        };
        for k in 0..hits.len() {
            if self.keep(hits, k) {
                push(&hits[k], &mut n);
            }
        }
        if n == 0 {
            // Rounding left no local minimum (cannot happen in exact arithmetic): the nearest.
            push(&hits[0], &mut n);
        }
        // Slot order: by the normal's component along a fixed direction.
        const DIR: [f64; 3] = [0.267_261_241_912_424_4, 0.534_522_483_824_848_8, 0.801_783_725_737_273_2];
        let dir = Vec3::from(DIR);
        out[..n].sort_by(|a, b| a.geom.normal.dot(&dir).total_cmp(&b.geom.normal.dot(&dir)));
        n
    }
}

/// Contacts of a sphere (centre `c`, radius `r` [m], world frame) with a mesh body at position
/// `pos` [m] and rotation `rot` (body → world); returns the number written to `out`, whose
/// geometry is in the world frame.
#[inline]
pub fn contacts_sphere_mesh(
    c: &Vec3,
    r: f64,
    pos: &Vec3,
    rot: &nalgebra::Matrix3<f64>,
    mesh: &MeshShape,
    out: &mut [MeshContact; MAX_MESH_CONTACTS],
) -> usize {
    let cl = rot.tr_mul(&(c - pos));
    if cl.norm() > mesh.bounding_radius + r {
        return 0;
    }
    let n = mesh.contacts(&cl, r, out);
    for m in &mut out[..n] {
        m.geom.overlap = r - m.geom.overlap;
        m.geom.normal = rot * m.geom.normal;
        m.geom.point = pos + rot * m.geom.point;
    }
    n
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::contact_sphere_plane;
    use nalgebra::Matrix3;

    /// Square [−L, L]² at z = 0 in k × k cells, each cut into two triangles, normals +z.
    fn plane(k: usize, l: f64) -> TriMesh {
        let mut v = Vec::new();
        for j in 0..=k {
            for i in 0..=k {
                v.push([-l + 2.0 * l * i as f64 / k as f64, -l + 2.0 * l * j as f64 / k as f64, 0.0]);
            }
        }
        let id = |i: usize, j: usize| (j * (k + 1) + i) as u32;
        let mut t = Vec::new();
        for j in 0..k {
            for i in 0..k {
                t.push([id(i, j), id(i + 1, j), id(i + 1, j + 1)]);
                t.push([id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
            }
        }
        TriMesh::new(v, t, "plane").unwrap()
    }

    fn world(m: &MeshShape, c: Vec3, r: f64) -> Vec<ContactGeometry> {
        let mut out = [EMPTY_CONTACT; MAX_MESH_CONTACTS];
        let n = contacts_sphere_mesh(&c, r, &Vec3::zeros(), &Matrix3::identity(), m, &mut out);
        out[..n].iter().map(|c| c.geom).collect()
    }

    #[test]
    fn tessellated_plane_equals_analytic_plane_at_faces_edges_and_vertices() {
        let m = MeshShape::new(&plane(8, 0.1));
        let r = 0.005;
        // Cell size 0.025: vertices at multiples of 0.025 − 0.1, diagonals i = j.
        for (x, y) in [(0.0031, 0.0107), (0.0125, 0.0), (0.0, 0.0), (0.025, 0.025), (0.0101, 0.0101), (0.025, 0.0125)] {
            let c = Vec3::new(x, y, 0.0042);
            let g = world(&m, c, r);
            assert_eq!(g.len(), 1, "one contact at ({x}, {y}): {g:?}");
            let p = contact_sphere_plane(&c, r, &Vec3::zeros(), &Vec3::z()).unwrap();
            assert_eq!(g[0], p, "at ({x}, {y})");
        }
    }

    #[test]
    fn edge_and_vertex_normals() {
        // Unit cube: a sphere off an edge and off a corner touches that feature only.
        let m = MeshShape::new(&crate::mesh::tests::cube());
        let r = 0.1;
        let dir = Vec3::new(1.0, 0.0, 1.0).normalize();
        let g = world(&m, Vec3::new(1.0, 0.5, 1.0) + dir * 0.07, r);
        assert_eq!(g.len(), 1, "{g:?}");
        assert!((g[0].normal + dir).norm() < 1e-12 && (g[0].overlap - 0.03).abs() < 1e-12);
        assert!((g[0].point - Vec3::new(1.0, 0.5, 1.0)).norm() < 1e-12);
        let dir = Vec3::new(-1.0, -1.0, -1.0).normalize();
        let g = world(&m, dir * 0.08, r);
        assert_eq!(g.len(), 1, "{g:?}");
        assert!((g[0].normal + dir).norm() < 1e-12 && (g[0].overlap - 0.02).abs() < 1e-12);
        // Near an edge but over one face: the face only.
        let g = world(&m, Vec3::new(0.97, 0.5, 1.06), r);
        assert_eq!(g.len(), 1, "{g:?}");
        assert!((g[0].normal + Vec3::z()).norm() < 1e-15 && (g[0].overlap - 0.04).abs() < 1e-12);
    }

    #[test]
    fn thin_plate_far_side_is_not_a_second_contact() {
        // 100 × 100 × 2 mm plate; a sphere (r = 5 mm) 3 mm deep into the top face is within
        // r of the bottom face too, along the same ray: one contact, from the top face.
        let mut plate = crate::mesh::tests::cube();
        for v in &mut plate.vertices {
            *v = [v[0] * 0.1, v[1] * 0.1, v[2] * 0.002];
        }
        let m = MeshShape::new(&plate);
        let g = world(&m, Vec3::new(0.05, 0.05, 0.004), 0.005);
        assert_eq!(g.len(), 1, "{g:?}");
        assert!((g[0].overlap - 0.003).abs() < 1e-15 && g[0].normal == -Vec3::z());
    }

    #[test]
    fn concave_corner_gives_two_contacts() {
        // Inside the cube (the surface is two-sided): a sphere in the corner at x = y = 0 touches
        // two walls.
        let m = MeshShape::new(&crate::mesh::tests::cube());
        let g = world(&m, Vec3::new(0.08, 0.09, 0.5), 0.1);
        assert_eq!(g.len(), 2, "{g:?}");
        let mut overlaps: Vec<f64> = g.iter().map(|c| c.overlap).collect();
        overlaps.sort_by(f64::total_cmp);
        assert!((overlaps[0] - 0.01).abs() < 1e-12 && (overlaps[1] - 0.02).abs() < 1e-12);
    }
}
