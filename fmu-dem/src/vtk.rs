//! VTK snapshots for ParaView, written with the `vtkio` crate in the legacy binary format
//! (`.vtk`, big-endian as the format prescribes): the particles as a point cloud (POLYDATA with
//! one vertex cell per particle; point data `radius` [m], `velocity` [m/s], `angular_velocity`
//! [rad/s], `material` and `id`), and every mesh tool as its triangles at the current pose in the
//! world frame (POLYDATA polygons). In ParaView, show particles with the "Point Gaussian"
//! representation scaled by `radius`, or a Glyph filter (sphere, scale by `radius`, factor 2).

use std::path::{Path, PathBuf};

use vtkio::model::{
    Attribute, Attributes, ByteOrder, DataSet, IOBuffer, Piece, PolyDataPiece, Version, VertexNumbers, Vtk,
};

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
