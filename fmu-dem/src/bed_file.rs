//! Saved particle beds: a settled bed (free spheres and clumps with their shapes) written once
//! and loaded by scenarios (`[bed] file = "..."`, relative to the scenario's directory, i.e. the
//! FMU's `resources/`), as EDEM users prepare a soil bin once and reuse it.
//!
//! Format (little endian): magic `FMUDEMBED\0` (10 bytes), format version u32 (= 1), number of
//! particle entries u64, number of clumps u64, payload length u64, SHA-256 of the payload
//! (32 bytes), payload = postcard encoding of [`BedData`]. A file with another magic or version,
//! a short or long payload, a checksum mismatch, or a payload that does not decode is refused
//! with an error naming the file and the problem.

use std::path::Path;

use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

use crate::clump::ShapeSphere;
use crate::error::DemError;
use crate::grid::cell_order;
use crate::particles::NO_CLUMP;
use crate::world::World;

const MAGIC: &[u8; 10] = b"FMUDEMBED\0";
const FORMAT_VERSION: u32 = 1;
const HEADER_LEN: usize = 10 + 4 + 8 + 8 + 8 + 32;

/// One free sphere of a saved bed.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SavedSphere {
    /// Centre [m].
    pub pos: [f64; 3],
    /// Velocity [m/s].
    pub vel: [f64; 3],
    /// Angular velocity [rad/s].
    pub omega: [f64; 3],
    /// Radius [m].
    pub radius: f64,
}

/// One clump of a saved bed.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SavedClump {
    /// Shape name (in [`BedData::shapes`]).
    pub shape: String,
    /// Size factor [1].
    pub scale: f64,
    /// Centre of mass [m].
    pub pos: [f64; 3],
    /// Orientation of the shape frame (w, x, y, z).
    pub quat: [f64; 4],
    /// Velocity [m/s].
    pub vel: [f64; 3],
    /// Angular velocity [rad/s].
    pub omega: [f64; 3],
}

/// The content of a bed file.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct BedData {
    /// Free spheres (material: the scenario's soil).
    pub spheres: Vec<SavedSphere>,
    /// Clump shapes used, by name.
    pub shapes: Vec<(String, Vec<ShapeSphere>)>,
    /// Clumps.
    pub clumps: Vec<SavedClump>,
    /// Container box when saved `[min, max]` [m], if any.
    pub container: Option<([f64; 3], [f64; 3])>,
}

impl BedData {
    /// Current format version (written in the header).
    #[must_use]
    pub const fn format_version() -> u32 {
        FORMAT_VERSION
    }

    /// The free spheres and the clumps (by centre of mass), each in cell order
    /// ([`cell_order`], cells of twice the largest sphere radius): the
    /// order to add them to a world in, so that the contact pass finds neighbours near each other
    /// in memory. A bed's particles get their ids from this order.
    #[must_use]
    pub fn in_cell_order(&self) -> (Vec<&SavedSphere>, Vec<&SavedClump>) {
        let member_max = |c: &SavedClump| {
            let sh = self.shapes.iter().find(|(n, _)| *n == c.shape).map_or(&[][..], |(_, s)| &s[..]);
            sh.iter().fold(0.0f64, |m, s| m.max(s.radius)) * c.scale
        };
        let r_max = self.spheres.iter().map(|s| s.radius).chain(self.clumps.iter().map(member_max)).fold(0.0, f64::max);
        let cell = 2.0 * r_max;
        let pos = |p: &[f64; 3]| crate::Vec3::from(*p);
        let spheres = cell_order(&self.spheres.iter().map(|s| pos(&s.pos)).collect::<Vec<_>>(), cell);
        let clumps = cell_order(&self.clumps.iter().map(|c| pos(&c.pos)).collect::<Vec<_>>(), cell);
        (spheres.into_iter().map(|i| &self.spheres[i]).collect(), clumps.into_iter().map(|i| &self.clumps[i]).collect())
    }

    /// The bed of `world`: every free sphere and clump.
    #[must_use]
    pub fn from_world(world: &World) -> Self {
        let p = world.particles();
        let spheres = (0..p.len())
            .filter(|&i| p.clump[i] == NO_CLUMP)
            .map(|i| SavedSphere {
                pos: p.pos[i].into(),
                vel: p.vel[i].into(),
                omega: p.omega[i].into(),
                radius: p.radius[i],
            })
            .collect();
        let cs = world.clumps();
        let shapes = cs.shapes().iter().map(|s| (s.name.clone(), s.spheres.clone())).collect();
        let clumps = (0..cs.len())
            .map(|c| {
                let st = cs.state(c);
                let sh = &cs.shapes()[st.shape as usize];
                // Stored quaternion is principal → world; save the shape frame's orientation.
                let q = st.quat * sh.frame.inverse();
                SavedClump {
                    shape: sh.name.clone(),
                    scale: cs.scale[c],
                    pos: st.pos.into(),
                    quat: [q.w, q.i, q.j, q.k],
                    vel: st.vel.into(),
                    omega: st.omega.into(),
                }
            })
            .collect();
        Self { spheres, shapes, clumps, container: world.container().map(|c| (c.min, c.max)) }
    }

    /// Number of particle entries (free spheres plus clump members).
    #[must_use]
    pub fn particle_entries(&self) -> usize {
        self.spheres.len()
            + self
                .clumps
                .iter()
                .map(|c| self.shapes.iter().find(|(n, _)| *n == c.shape).map_or(0, |(_, s)| s.len()))
                .sum::<usize>()
    }

    /// Encode with header and checksum.
    pub fn to_bytes(&self) -> Result<Vec<u8>, DemError> {
        let payload =
            postcard::to_stdvec(self).map_err(|e| DemError::State { action: "serialize", message: e.to_string() })?;
        let mut out = Vec::with_capacity(HEADER_LEN + payload.len());
        out.extend_from_slice(MAGIC);
        out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
        out.extend_from_slice(&(self.particle_entries() as u64).to_le_bytes());
        out.extend_from_slice(&(self.clumps.len() as u64).to_le_bytes());
        out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
        out.extend_from_slice(&Sha256::digest(&payload));
        out.extend_from_slice(&payload);
        Ok(out)
    }

    /// Decode and check; `name` (the file) prefixes errors.
    pub fn from_bytes(bytes: &[u8], name: &str) -> Result<Self, DemError> {
        let bad = |why: String| DemError::BedFile { path: name.to_string(), reason: why };
        if bytes.len() < HEADER_LEN {
            return Err(bad(format!("truncated: {} bytes, shorter than the {HEADER_LEN}-byte header", bytes.len())));
        }
        if &bytes[..10] != MAGIC {
            return Err(bad("not a bed file (wrong magic)".into()));
        }
        let u32_at = |o: usize| u32::from_le_bytes(bytes[o..o + 4].try_into().expect("4 bytes"));
        let u64_at = |o: usize| u64::from_le_bytes(bytes[o..o + 8].try_into().expect("8 bytes"));
        let version = u32_at(10);
        if version != FORMAT_VERSION {
            return Err(bad(format!("format version {version}, this program reads version {FORMAT_VERSION}")));
        }
        let entries = u64_at(14);
        let nclumps = u64_at(22);
        let len = u64_at(30);
        let payload = &bytes[HEADER_LEN..];
        if payload.len() as u64 != len {
            return Err(bad(format!(
                "payload is {} bytes, the header says {len} ({})",
                payload.len(),
                if (payload.len() as u64) < len { "truncated" } else { "trailing data" }
            )));
        }
        if Sha256::digest(payload).as_slice() != &bytes[38..70] {
            return Err(bad("SHA-256 checksum mismatch: the file is corrupt".into()));
        }
        let data: BedData = postcard::from_bytes(payload).map_err(|e| bad(format!("payload does not decode: {e}")))?;
        if data.particle_entries() as u64 != entries || data.clumps.len() as u64 != nclumps {
            return Err(bad(format!(
                "header counts ({entries} particles, {nclumps} clumps) differ from the payload ({}, {})",
                data.particle_entries(),
                data.clumps.len()
            )));
        }
        for (k, c) in data.clumps.iter().enumerate() {
            if !data.shapes.iter().any(|(n, _)| *n == c.shape) {
                return Err(bad(format!("clump {k} uses shape `{}` that the file does not define", c.shape)));
            }
        }
        Ok(data)
    }

    /// Write to `path`.
    pub fn write(&self, path: &Path) -> Result<(), DemError> {
        std::fs::write(path, self.to_bytes()?)
            .map_err(|e| DemError::BedFile { path: path.display().to_string(), reason: e.to_string() })
    }

    /// Read from `path`.
    pub fn read(path: &Path) -> Result<Self, DemError> {
        let bytes = std::fs::read(path)
            .map_err(|e| DemError::BedFile { path: path.display().to_string(), reason: e.to_string() })?;
        Self::from_bytes(&bytes, &path.display().to_string())
    }
}

impl World {
    /// Save this world's particles (free spheres and clumps) as a bed file.
    pub fn save_bed(&self, path: &Path) -> Result<(), DemError> {
        BedData::from_world(self).write(path)
    }
}
