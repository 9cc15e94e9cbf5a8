//! VTK snapshots for ParaView, written with the `vtkio` crate in the legacy binary format
//! (`.vtk`, big-endian as the format prescribes): the particles as a point cloud (POLYDATA with
//! one vertex cell per particle; point data `radius` [m], `velocity` [m/s], `angular_velocity`
//! [rad/s], `material` and `id`), and every mesh tool as its triangles at the current pose in the
//! world frame (POLYDATA polygons). In ParaView, show particles with the "Point Gaussian"
//! representation scaled by `radius`, or a Glyph filter (sphere, scale by `radius`, factor 2).
//!
//! Snapshot series written during a run (`measure.snapshot_every`, see `measure/snapshots.rs`)
//! use VTK's XML PolyData format instead (`.vtp`, written here by hand: little-endian, raw
//! appended binary blocks each led by a UInt64 byte count, as the VTK file-format document
//! describes), because ParaView's collection reader opens only XML datasets: `particles_NNNNNN.vtp`
//! and `TOOL_NNNNNN.vtp` per snapshot, and one `snapshots.pvd` collection listing every file with
//! its simulation time (`timestep`) and part (0 = particles, 1… = mesh tools), which ParaView opens
//! as one time series.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use vtkio::model::{
    Attribute, Attributes, ByteOrder, DataSet, IOBuffer, Piece, PolyDataPiece, Version, VertexNumbers, Vtk,
};

use serde::{Deserialize, Serialize};

use crate::tool::Tool;
use crate::world::World;
use crate::Vec3;

/// A snapshot could not be written.
#[derive(Debug, thiserror::Error)]
pub enum VtkError {
    /// The output folder could not be created.
    #[error("VTK output folder `{path}`: {message}")]
    Folder {
        /// Folder.
        path: PathBuf,
        /// Reason.
        message: String,
    },
    /// A file could not be written.
    #[error("VTK file `{path}`: {message}")]
    Write {
        /// File.
        path: PathBuf,
        /// Reason.
        message: String,
    },
}

fn write(vtk: Vtk, path: &Path) -> Result<(), VtkError> {
    vtk.export_be(path).map_err(|e| VtkError::Write { path: path.to_path_buf(), message: e.to_string() })
}

fn polydata(
    title: String,
    points: Vec<f64>,
    verts: Option<VertexNumbers>,
    polys: Option<VertexNumbers>,
    point: Vec<Attribute>,
) -> Vtk {
    Vtk {
        version: Version::Legacy { major: 4, minor: 2 },
        title,
        byte_order: ByteOrder::BigEndian,
        file_path: None,
        data: DataSet::PolyData {
            meta: None,
            pieces: vec![Piece::Inline(Box::new(PolyDataPiece {
                points: IOBuffer::F64(points),
                verts,
                lines: None,
                polys,
                strips: None,
                data: Attributes { point, cell: Vec::new() },
            }))],
        },
    }
}

fn flat(v: &[Vec3]) -> Vec<f64> {
    v.iter().flat_map(|p| [p.x, p.y, p.z]).collect()
}

/// Write the world's particles to `path` (`.vtk`).
pub fn write_particles(world: &World, path: &Path) -> Result<(), VtkError> {
    let p = world.particles();
    let n = p.len() as u32;
    let verts = VertexNumbers::Legacy { num_cells: n, vertices: (0..n).flat_map(|i| [1, i]).collect() };
    let attrs = vec![
        Attribute::scalars("radius", 1).with_data(p.radii().to_vec()),
        Attribute::vectors("velocity").with_data(flat(p.velocities())),
        Attribute::vectors("angular_velocity").with_data(flat(p.angular_velocities())),
        Attribute::scalars("material", 1).with_data(p.materials().iter().map(|&m| i32::from(m)).collect::<Vec<_>>()),
        Attribute::scalars("id", 1).with_data(p.ids().iter().map(|&i| i as i32).collect::<Vec<_>>()),
    ];
    let title = format!("fmu-dem particles t = {} s", world.time());
    write(polydata(title, flat(p.positions()), Some(verts), None, attrs), path)
}

/// Write a mesh tool's triangles at its current pose to `path` (`.vtk`); `false` (nothing
/// written) for analytic tools.
pub fn write_tool_mesh(tool: &Tool, time: f64, path: &Path) -> Result<bool, VtkError> {
    let Some(m) = tool.mesh() else { return Ok(false) };
    let q = tool.quaternion();
    let rot = nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(q[0], q[1], q[2], q[3]));
    let pos = Vec3::from(tool.position());
    let pts: Vec<Vec3> = m.vertices.iter().map(|v| pos + rot * Vec3::from(*v)).collect();
    let polys = VertexNumbers::Legacy {
        num_cells: m.triangles.len() as u32,
        vertices: m.triangles.iter().flat_map(|t| [3, t[0], t[1], t[2]]).collect(),
    };
    let title = format!("fmu-dem tool {} t = {time} s", tool.name);
    write(polydata(title, flat(&pts), None, Some(polys), Vec::new()), path)?;
    Ok(true)
}

/// Write snapshot number `index` into `dir` (created if needed): `particles_NNNNNN.vtk` and
/// `TOOL_NNNNNN.vtk` for every mesh tool. Returns the files written.
pub fn write_snapshot(world: &World, dir: &Path, index: usize) -> Result<Vec<PathBuf>, VtkError> {
    std::fs::create_dir_all(dir).map_err(|e| VtkError::Folder { path: dir.to_path_buf(), message: e.to_string() })?;
    let mut files = vec![dir.join(format!("particles_{index:06}.vtk"))];
    write_particles(world, &files[0])?;
    for t in world.tools() {
        let f = dir.join(format!("{}_{index:06}.vtk", t.name));
        if write_tool_mesh(t, world.time(), &f)? {
            files.push(f);
        }
    }
    Ok(files)
}

/// Raw appended data of an XML VTK file: blocks of a UInt64 byte count and little-endian values.
#[derive(Default)]
struct Appended {
    bytes: Vec<u8>,
}

impl Appended {
    /// Append `values` (f64) and return the block's offset.
    fn f64s(&mut self, values: &[f64]) -> usize {
        let at = self.bytes.len();
        self.bytes.extend_from_slice(&(8 * values.len() as u64).to_le_bytes());
        for v in values {
            self.bytes.extend_from_slice(&v.to_le_bytes());
        }
        at
    }

    /// Append `values` (i64) and return the block's offset.
    fn i64s(&mut self, values: &[i64]) -> usize {
        let at = self.bytes.len();
        self.bytes.extend_from_slice(&(8 * values.len() as u64).to_le_bytes());
        for v in values {
            self.bytes.extend_from_slice(&v.to_le_bytes());
        }
        at
    }
}

/// A data array header of an XML VTK file.
fn array_tag(out: &mut String, ty: &str, name: Option<&str>, comps: usize, offset: usize) {
    let name = name.map(|n| format!(" Name=\"{n}\"")).unwrap_or_default();
    let _ = writeln!(
        out,
        "        <DataArray type=\"{ty}\"{name} NumberOfComponents=\"{comps}\" format=\"appended\" offset=\"{offset}\"/>"
    );
}

/// Cells of an XML PolyData piece: connectivity and offsets.
struct Cells {
    connectivity: Vec<i64>,
    offsets: Vec<i64>,
}

/// Write an XML PolyData file: `points`, vertex or polygon cells, f64 point arrays (name,
/// components, values).
fn write_vtp(
    path: &Path,
    points: &[Vec3],
    verts: Option<Cells>,
    polys: Option<Cells>,
    arrays: &[(&str, usize, Vec<f64>)],
) -> Result<(), VtkError> {
    let mut data = Appended::default();
    let mut head = String::from("<?xml version=\"1.0\"?>\n");
    head.push_str("<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n");
    head.push_str("  <PolyData>\n");
    let count = |c: &Option<Cells>| c.as_ref().map_or(0, |c| c.offsets.len());
    let _ = writeln!(
        head,
        "    <Piece NumberOfPoints=\"{}\" NumberOfVerts=\"{}\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"{}\">",
        points.len(),
        count(&verts),
        count(&polys)
    );
    head.push_str("      <PointData>\n");
    for (name, comps, values) in arrays {
        let at = data.f64s(values);
        array_tag(&mut head, "Float64", Some(name), *comps, at);
    }
    head.push_str("      </PointData>\n      <Points>\n");
    let at = data.f64s(&flat(points));
    array_tag(&mut head, "Float64", None, 3, at);
    head.push_str("      </Points>\n");
    for (tag, cells) in [("Verts", verts), ("Polys", polys)] {
        if let Some(c) = cells {
            let _ = writeln!(head, "      <{tag}>");
            let at = data.i64s(&c.connectivity);
            array_tag(&mut head, "Int64", Some("connectivity"), 1, at);
            let at = data.i64s(&c.offsets);
            array_tag(&mut head, "Int64", Some("offsets"), 1, at);
            let _ = writeln!(head, "      </{tag}>");
        }
    }
    head.push_str("    </Piece>\n  </PolyData>\n  <AppendedData encoding=\"raw\">\n   _");
    let mut bytes = head.into_bytes();
    bytes.extend_from_slice(&data.bytes);
    bytes.extend_from_slice(b"\n  </AppendedData>\n</VTKFile>\n");
    std::fs::write(path, bytes).map_err(|e| VtkError::Write { path: path.to_path_buf(), message: e.to_string() })
}

/// Write the world's particles to `path` as XML PolyData (`.vtp`), with the point arrays of
/// [`write_particles`].
pub fn write_particles_vtp(world: &World, path: &Path) -> Result<(), VtkError> {
    let p = world.particles();
    let n = p.len() as i64;
    let verts = Cells { connectivity: (0..n).collect(), offsets: (1..=n).collect() };
    let arrays = [
        ("radius", 1, p.radii().to_vec()),
        ("velocity", 3, flat(p.velocities())),
        ("angular_velocity", 3, flat(p.angular_velocities())),
        ("material", 1, p.materials().iter().map(|&m| f64::from(m)).collect()),
        ("id", 1, p.ids().iter().map(|&i| f64::from(i)).collect()),
    ];
    write_vtp(path, p.positions(), Some(verts), None, &arrays)
}

/// Write a mesh tool's triangles at its current pose to `path` as XML PolyData (`.vtp`);
/// `false` (nothing written) for analytic tools.
pub fn write_tool_mesh_vtp(tool: &Tool, path: &Path) -> Result<bool, VtkError> {
    let Some(m) = tool.mesh() else { return Ok(false) };
    let q = tool.quaternion();
    let rot = nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(q[0], q[1], q[2], q[3]));
    let pos = Vec3::from(tool.position());
    let pts: Vec<Vec3> = m.vertices.iter().map(|v| pos + rot * Vec3::from(*v)).collect();
    let polys = Cells {
        connectivity: m.triangles.iter().flat_map(|t| t.map(i64::from)).collect(),
        offsets: (1..=m.triangles.len() as i64).map(|k| 3 * k).collect(),
    };
    write_vtp(path, &pts, None, Some(polys), &[])?;
    Ok(true)
}

/// One snapshot of a series: its simulation time [s] and files (names inside the folder; the
/// particles first, then the mesh tools).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SeriesEntry {
    /// Simulation time [s].
    pub time: f64,
    /// File names, relative to the series folder.
    pub files: Vec<String>,
}

/// Name of the collection file of a snapshot series.
pub(crate) const PVD_FILE: &str = "snapshots.pvd";

/// Write snapshot number `index` of a series into the existing folder `dir`:
/// `particles_NNNNNN.vtp` and `TOOL_NNNNNN.vtp` per mesh tool.
pub fn write_series_snapshot(world: &World, dir: &Path, index: usize) -> Result<SeriesEntry, VtkError> {
    let mut files = vec![format!("particles_{index:06}.vtp")];
    write_particles_vtp(world, &dir.join(&files[0]))?;
    for t in world.tools() {
        let f = format!("{}_{index:06}.vtp", t.name);
        if write_tool_mesh_vtp(t, &dir.join(&f))? {
            files.push(f);
        }
    }
    Ok(SeriesEntry { time: world.time(), files })
}

/// Write the ParaView collection `dir/snapshots.pvd` listing `entries` (part k = k-th file of
/// each entry). Returns its path.
pub fn write_pvd(dir: &Path, entries: &[SeriesEntry]) -> Result<PathBuf, VtkError> {
    let mut s = String::from("<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <Collection>\n");
    for e in entries {
        for (part, f) in e.files.iter().enumerate() {
            let _ = writeln!(s, "    <DataSet timestep=\"{:e}\" group=\"\" part=\"{part}\" file=\"{f}\"/>", e.time);
        }
    }
    s.push_str("  </Collection>\n</VTKFile>\n");
    let path = dir.join(PVD_FILE);
    std::fs::write(&path, s).map_err(|e| VtkError::Write { path: path.clone(), message: e.to_string() })?;
    Ok(path)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Material, ParticleSpec, ToolShape, WorldBuilder};

    fn piece(path: &Path) -> PolyDataPiece {
        let v = Vtk::import_legacy_be(path).unwrap();
        match v.data {
            DataSet::PolyData { mut pieces, .. } => match pieces.remove(0) {
                Piece::Inline(p) => *p,
                _ => panic!("not inline"),
            },
            _ => panic!("not polydata"),
        }
    }

    #[test]
    fn snapshots_parse_back_with_the_right_counts() {
        let mut b = WorldBuilder::new();
        let m = b.add_material("soil", Material { density: 2500.0, youngs_modulus: 5e6, poisson: 0.3 }).unwrap();
        b.set_interaction(m, m, crate::InteractionPair { restitution: 0.5, friction: 0.5, rolling_friction: 0.0 })
            .unwrap();
        for k in 0..7 {
            let mut p = ParticleSpec::at_rest([0.01 * k as f64, 0.0, 0.5], 0.004 + 0.0001 * k as f64, m);
            p.vel = [0.0, 0.0, -(k as f64)];
            b.add_particle(p);
        }
        let disc = ToolShape::CoveringDisc(crate::geometry::CoveringDisc::default());
        b.add_tool(crate::Tool::new("disc", disc, m, [0.0, 0.0, 1.0], [1.0, 0.0, 0.0, 0.0]).unwrap());
        b.add_tool(
            crate::Tool::new(
                "box",
                ToolShape::Box { half_extents: [0.1; 3] },
                m,
                [0.0, 0.0, 2.0],
                [1.0, 0.0, 0.0, 0.0],
            )
            .unwrap(),
        );
        let w = b.build().unwrap();
        let dir = tempfile::tempdir().unwrap();
        let files = write_snapshot(&w, &dir.path().join("vtk"), 3).unwrap();
        assert_eq!(files.len(), 2, "particles and the one mesh tool: {files:?}");
        assert!(files[1].ends_with("disc_000003.vtk"));
        let p = piece(&files[0]);
        assert_eq!(p.num_points(), 7);
        assert_eq!(p.verts.as_ref().unwrap().num_cells(), 7);
        let radius = p.data.point.iter().find_map(|a| match a {
            Attribute::DataArray(d) if d.name == "radius" => d.data.cast_into::<f64>(),
            _ => None,
        });
        assert_eq!(radius.unwrap(), w.particles().radii());
        let vel = p.data.point.iter().find_map(|a| match a {
            Attribute::DataArray(d) if d.name == "velocity" => d.data.cast_into::<f64>(),
            _ => None,
        });
        assert_eq!(vel.unwrap()[3 * 5 + 2], -5.0);
        let t = piece(&files[1]);
        let mesh = w.tools()[0].mesh().unwrap();
        assert_eq!(t.num_points(), mesh.vertices.len());
        assert_eq!(t.polys.as_ref().unwrap().num_cells(), mesh.triangles.len());
        // Placed at the tool's pose (1 m up).
        let z = t.points.cast_into::<f64>().unwrap();
        assert!((z[2] - (1.0 + mesh.vertices[0][2])).abs() < 1e-12);
    }
}
