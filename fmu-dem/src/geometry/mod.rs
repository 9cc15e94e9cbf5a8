//! Tool meshes generated from parameters (so a design sweep can change them), each a closed,
//! outward-oriented triangle mesh in the tool's body frame (rotation axis = local y, like the
//! analytic cylinder): concave covering disc (seed 000), press grooving roller with ring
//! protrusions (seed 001), rotary tiller L-blade (seed 001), paddle wheel (seed 004), inclined
//! compacting wheel (seed 002), cavity former (duckbill, seed 003), and the ASABE S313
//! penetrometer cone. Defaults are the dimensions the papers state; where a paper
//! gives none, the default is a stated assumption (see each file).
//!
//! Two builders make every shape: [`revolve`] turns a closed profile polygon in the (ρ, y)
//! half-plane about the y axis on `segments` rings (a regular n-gon instead of the circle, so
//! every horizontal section of the solid is the exact section scaled by n·sin(2π/n)/(2π) and the
//! mesh volume is that factor times the profile's Pappus volume 2π·Σ…), and [`extrude`] sweeps a
//! polygon given as convex pieces along an axis.

pub mod cavity_former;
pub mod compacting_wheel;
pub mod covering_disc;
pub mod paddle_wheel;
pub mod penetrometer_cone;
pub mod press_roller;
pub mod tiller_blade;

pub use cavity_former::CavityFormer;
pub use compacting_wheel::CompactingWheel;
pub use covering_disc::CoveringDisc;
pub use paddle_wheel::PaddleWheel;
pub use penetrometer_cone::PenetrometerCone;
pub use press_roller::PressRoller;
pub use tiller_blade::TillerBlade;

use std::f64::consts::PI;

use crate::mesh::{MeshError, TriMesh};

/// A generator parameter, for reading and setting by name (sweeps).
pub(crate) enum Field<'a> {
    /// A real value.
    F(&'a mut f64),
    /// A count.
    N(&'a mut usize),
}

/// Check a generator parameter: finite and within [lo, hi].
pub(crate) fn check(generator: &'static str, field: &'static str, v: f64, lo: f64, hi: f64) -> Result<(), MeshError> {
    if v.is_finite() && v >= lo && v <= hi {
        return Ok(());
    }
    let reason =
        if hi == f64::MAX { format!("must be finite and >= {lo}") } else { format!("must be within [{lo}, {hi}]") };
    Err(MeshError::Parameter { generator, field, value: v, reason })
}

/// Check a strictly positive length [m].
pub(crate) fn positive(generator: &'static str, field: &'static str, v: f64) -> Result<(), MeshError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(MeshError::Parameter { generator, field, value: v, reason: "must be finite and > 0".into() })
    }
}

/// Revolve the closed profile `profile` (points (ρ, y) [m], ρ ≥ 0, in order around the region,
/// either sense) about the y axis on `segments` rings. Profile points with ρ = 0 lie on the
/// axis and become single poles. The result is closed and outward-oriented.
pub fn revolve(profile: &[[f64; 2]], segments: usize, name: &str) -> Result<TriMesh, MeshError> {
    let n = segments;
    let mut vertices = Vec::new();
    // Vertex ids per profile point: one pole or n ring vertices.
    let mut ids: Vec<Vec<u32>> = Vec::with_capacity(profile.len());
    for &[rho, y] in profile {
        let base = vertices.len() as u32;
        if rho == 0.0 {
            vertices.push([0.0, y, 0.0]);
            ids.push(vec![base; n]);
        } else {
            for k in 0..n {
                let th = 2.0 * PI * k as f64 / n as f64;
                // Angle from local x towards local −z... any fixed sense; orientation fixed below.
                vertices.push([rho * th.cos(), y, rho * th.sin()]);
            }
            ids.push((base..base + n as u32).collect());
        }
    }
    let mut triangles = Vec::new();
    let m = profile.len();
    for p in 0..m {
        let (a, b) = (&ids[p], &ids[(p + 1) % m]);
        for k in 0..n {
            let k1 = (k + 1) % n;
            let quad = [a[k], a[k1], b[k1], b[k]];
            // Skip the collapsed triangle at a pole.
            if quad[0] != quad[1] {
                triangles.push([quad[0], quad[1], quad[2]]);
            }
            if quad[2] != quad[3] {
                triangles.push([quad[0], quad[2], quad[3]]);
            }
        }
    }
    let mut mesh = TriMesh::new(vertices, triangles, name)?;
    if mesh.volume() < 0.0 {
        for t in &mut mesh.triangles {
            t.swap(1, 2);
        }
    }
    Ok(mesh)
}

/// Volume of the solid made by [`revolve`] from `profile` on `segments` rings [m³]: the Pappus
/// volume of the polygon, 2π·|Σ (ρᵢ² + ρᵢρⱼ + ρⱼ²)(yⱼ − yᵢ)/6| … scaled by n·sin(2π/n)/(2π).
#[must_use]
pub fn revolved_volume(profile: &[[f64; 2]], segments: usize) -> f64 {
    let m = profile.len();
    // ∮ ρ² dy / 2 over the closed profile = ∫∫ ρ dρ dy; times 2π is Pappus.
    let mut s = 0.0;
    for i in 0..m {
        let [r0, y0] = profile[i];
        let [r1, y1] = profile[(i + 1) % m];
        s += (r0 * r0 + r0 * r1 + r1 * r1) * (y1 - y0) / 6.0;
    }
    let n = segments as f64;
    2.0 * PI * s.abs() * (n * (2.0 * PI / n).sin() / (2.0 * PI))
}

/// Extrude a polygon in the (u, v) plane, given as convex pieces sharing edges (each piece
/// counter-clockwise or clockwise, all the same sense), along w from `w0` to `w1` [m]; the
/// coordinates map to the body frame by `axes`: (u, v, w) → indices into (x, y, z).
pub fn extrude(pieces: &[Vec<[f64; 2]>], w0: f64, w1: f64, axes: [usize; 3], name: &str) -> Result<TriMesh, MeshError> {
    // Shared outline vertices: identical (u, v) points become one vertex per cap.
    let mut pts: Vec<[f64; 2]> = Vec::new();
    let mut find = |p: [f64; 2]| -> u32 {
        if let Some(i) = pts.iter().position(|q| q == &p) {
            i as u32
        } else {
            pts.push(p);
            (pts.len() - 1) as u32
        }
    };
    let idx: Vec<Vec<u32>> = pieces.iter().map(|pc| pc.iter().map(|&p| find(p)).collect()).collect();
    let np = pts.len() as u32;
    let place = |p: [f64; 2], w: f64| {
        let mut v = [0.0; 3];
        v[axes[0]] = p[0];
        v[axes[1]] = p[1];
        v[axes[2]] = w;
        v
    };
    let mut vertices: Vec<[f64; 3]> = pts.iter().map(|&p| place(p, w0)).collect();
    vertices.extend(pts.iter().map(|&p| place(p, w1)));
    let mut triangles = Vec::new();
    // Directed boundary edges: interior edges appear once in each direction and cancel.
    let mut edges: Vec<(u32, u32)> = Vec::new();
    for pc in &idx {
        for k in 1..pc.len() - 1 {
            triangles.push([pc[0], pc[k + 1], pc[k]]);
            triangles.push([pc[0] + np, pc[k] + np, pc[k + 1] + np]);
        }
        for k in 0..pc.len() {
            edges.push((pc[k], pc[(k + 1) % pc.len()]));
        }
    }
    for &(a, b) in &edges {
        if !edges.contains(&(b, a)) {
            triangles.push([a, b, b + np]);
            triangles.push([a, b + np, a + np]);
        }
    }
    let mut mesh = TriMesh::new(vertices, triangles, name)?;
    if mesh.volume() < 0.0 {
        for t in &mut mesh.triangles {
            t.swap(1, 2);
        }
    }
    Ok(mesh)
}

/// Area of a simple polygon (shoelace) [m²].
#[must_use]
pub fn polygon_area(p: &[[f64; 2]]) -> f64 {
    let n = p.len();
    0.5 * (0..n).map(|i| p[i][0] * p[(i + 1) % n][1] - p[(i + 1) % n][0] * p[i][1]).sum::<f64>().abs()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn revolved_cylinder_and_cone() {
        // Cylinder ρ ≤ 0.1, |y| ≤ 0.02 with poles on the axis.
        let prof = [[0.0, -0.02], [0.1, -0.02], [0.1, 0.02], [0.0, 0.02]];
        for n in [8, 64] {
            let m = revolve(&prof, n, "cyl").unwrap();
            m.check_watertight().unwrap();
            let k = n as f64 * (2.0 * PI / n as f64).sin() / (2.0 * PI);
            let exact = PI * 0.01 * 0.04 * k;
            assert!((m.volume() - exact).abs() < 1e-15, "n = {n}");
            assert!((revolved_volume(&prof, n) - exact).abs() < 1e-15);
        }
        // Annulus (no poles), tessellated area → 2π(R1 + R2)(h) + 2π(R2² − R1²) as n grows.
        let prof = [[0.05, 0.0], [0.1, 0.0], [0.1, 0.03], [0.05, 0.03]];
        let m = revolve(&prof, 512, "ring").unwrap();
        m.check_watertight().unwrap();
        let area = 2.0 * PI * (0.05 + 0.1) * 0.03 + 2.0 * PI * (0.01 - 0.0025);
        assert!((m.area() / area - 1.0).abs() < 1e-4, "{}", m.area() / area);
        assert!((m.volume() / (PI * (0.01 - 0.0025) * 0.03) - 1.0).abs() < 1e-4);
    }

    #[test]
    fn extruded_l_shape() {
        // L = two rectangles sharing an edge: area 0.3·0.1 + 0.2·0.1.
        let pieces = vec![
            vec![[0.0, 0.0], [0.1, 0.0], [0.1, 0.3], [0.0, 0.3]],
            vec![[0.1, 0.0], [0.3, 0.0], [0.3, 0.1], [0.1, 0.1]],
        ];
        // The shared edge is split by the vertex (0.1, 0.1): pieces must share whole edges, so
        // cut the first piece there.
        let pieces = vec![vec![[0.0, 0.0], [0.1, 0.0], [0.1, 0.1], [0.1, 0.3], [0.0, 0.3]], pieces[1].clone()];
        let m = extrude(&pieces, -0.01, 0.01, [1, 2, 0], "L").unwrap();
        m.check_watertight().unwrap();
        assert!((m.volume() - 0.05 * 0.02).abs() < 1e-15);
        assert!((m.area() - (2.0 * 0.05 + 0.02 * 1.2)).abs() < 1e-14);
    }
}
