//! Kinematic tool bodies (box, cylinder with axis = local y, triangle meshes from STL files or
//! from the generators of `geometry/`, the penetrometer cone among them). Within an advance of length h the
//! body moves rigidly from its input pose with constant velocities: p(τ) = p0 + v τ and
//! q(τ) = exp(ω τ / 2) ⊗ q0 (ω in the world frame; exact for constant ω). Contact loads are
//! accumulated per sub-step as impulses and returned averaged over the advance (impulse / h,
//! the DEM ↔ MBD coupling contract in DESIGN.md) and as the last sub-step's value.

use std::path::Path;

use nalgebra::{Matrix3, Quaternion, UnitQuaternion};
use serde::{Deserialize, Serialize};

use crate::contact::sphere_mesh::{contacts_sphere_mesh, MAX_MESH_CONTACTS};
use crate::contact::{contact_sphere_box, contact_sphere_cylinder, ContactGeometry};
use crate::error::DemError;
use crate::geometry::{
    CavityFormer, CompactingWheel, CoveringDisc, Field, PaddleWheel, PenetrometerCone, PressRoller, TillerBlade,
};
use crate::material::MaterialId;
use crate::mesh::{MeshBody, MeshError, TriMesh};
use crate::Vec3;

/// Shape of a tool body in its local frame (centred on the reference point).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum ToolShape {
    /// Solid box.
    Box {
        /// Half extents along local x, y, z [m].
        half_extents: [f64; 3],
    },
    /// Solid cylinder with flat caps, axis along local y.
    Cylinder {
        /// Radius [m].
        radius: f64,
        /// Half length along the axis [m].
        half_length: f64,
    },
    /// Triangle mesh from an STL file (binary or ASCII), in the body frame.
    Mesh {
        /// File, relative to the scenario's folder (the FMU's `resources/`).
        file: String,
        /// Factor from file units to metres [1] (0.001 for a file in mm).
        #[serde(default = "unit_scale")]
        scale: f64,
    },
    /// Concave covering disc (seed 000), generated.
    CoveringDisc(CoveringDisc),
    /// Press grooving roller with ring protrusions (seed 001), generated.
    PressRoller(PressRoller),
    /// Rotary tiller L-blade (seed 001), generated.
    TillerBlade(TillerBlade),
    /// Paddle wheel (seed 004), generated.
    PaddleWheel(PaddleWheel),
    /// Compacting wheel with an inclination angle (seed 002), generated.
    CompactingWheel(CompactingWheel),
    /// ASABE S313 penetrometer cone on its shaft (tip at the reference point), generated.
    PenetrometerCone(PenetrometerCone),
    /// Cavity former (duckbill) of a vertical-insertion planter (seed 003), generated.
    CavityFormer(CavityFormer),
}

fn unit_scale() -> f64 {
    1.0
}

impl ToolShape {
    /// Check that every dimension is finite and > 0; `field` prefixes errors.
    pub fn validate(&self, field: &str) -> Result<(), DemError> {
        let check = |name: &str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(DemError::param(format!("{field}.{name}"), v, "must be finite and > 0 m"))
            }
        };
        match *self {
            ToolShape::Box { half_extents } => {
                for (a, v) in ["x", "y", "z"].iter().zip(half_extents) {
                    check(&format!("half_extents.{a}"), v)?;
                }
                Ok(())
            }
            ToolShape::Cylinder { radius, half_length } => {
                check("radius", radius)?;
                check("half_length", half_length)
            }
            ToolShape::Mesh { scale, .. } => check("scale", scale),
            // Generators check their parameters while building (milliseconds).
            _ => self.build_mesh(Path::new("")).map(|_| ()).map_err(|e| DemError::config(field, e.to_string())),
        }
    }

    fn fields(&mut self) -> Vec<(&'static str, &'static str, Field<'_>)> {
        match self {
            ToolShape::CoveringDisc(g) => g.fields(),
            ToolShape::PressRoller(g) => g.fields(),
            ToolShape::TillerBlade(g) => g.fields(),
            ToolShape::PaddleWheel(g) => g.fields(),
            ToolShape::CompactingWheel(g) => g.fields(),
            ToolShape::PenetrometerCone(g) => g.fields(),
            ToolShape::CavityFormer(g) => g.fields(),
            _ => Vec::new(),
        }
    }

    /// Numeric parameters of a generated shape that a design sweep may set: (name, unit,
    /// integer?), e.g. `("protrusion_height", "m", false)`; none for the other shapes.
    #[must_use]
    pub fn param_list(&self) -> Vec<(&'static str, &'static str, bool)> {
        self.clone().fields().into_iter().map(|(n, u, f)| (n, u, matches!(f, Field::N(_)))).collect()
    }

    /// Value of the generator parameter `name`.
    #[must_use]
    pub fn param(&self, name: &str) -> Option<f64> {
        self.clone().fields().into_iter().find(|(n, _, _)| *n == name).map(|(_, _, f)| match f {
            Field::F(v) => *v,
            Field::N(v) => *v as f64,
        })
    }

    /// Set the generator parameter `name` (a count is rounded down; callers check it is an
    /// integer); `false` if there is no such parameter.
    pub fn set_param(&mut self, name: &str, value: f64) -> bool {
        match self.fields().into_iter().find(|(n, _, _)| *n == name) {
            Some((_, _, Field::F(v))) => *v = value,
            Some((_, _, Field::N(v))) => *v = value.max(0.0) as usize,
            None => return false,
        }
        true
    }

    /// The triangle mesh of a mesh shape (STL read relative to `base`, or generated); `None`
    /// for the analytic primitives.
    pub fn build_mesh(&self, base: &Path) -> Result<Option<TriMesh>, MeshError> {
        Ok(Some(match self {
            ToolShape::Box { .. } | ToolShape::Cylinder { .. } => return Ok(None),
            ToolShape::Mesh { file, scale } => crate::stl::read_stl(&base.join(file), *scale)?,
            ToolShape::CoveringDisc(g) => g.mesh()?,
            ToolShape::PressRoller(g) => g.mesh()?,
            ToolShape::TillerBlade(g) => g.mesh()?,
            ToolShape::PaddleWheel(g) => g.mesh()?,
            ToolShape::CompactingWheel(g) => g.mesh()?,
            ToolShape::PenetrometerCone(g) => g.mesh()?,
            ToolShape::CavityFormer(g) => g.mesh()?,
        }))
    }

    /// Radius of the smallest sphere about the reference point containing an analytic shape
    /// [m] (`None` for meshes: see [`Tool::bounding_radius`]).
    #[must_use]
    pub fn bounding_radius(&self) -> Option<f64> {
        match *self {
            ToolShape::Box { half_extents: h } => Some(Vec3::from(h).norm()),
            ToolShape::Cylinder { radius, half_length } => Some((radius * radius + half_length * half_length).sqrt()),
            _ => None,
        }
    }
}

/// Contact loads on a body [N], [N·m] (world frame; torque about the body's reference point).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct BodyLoads {
    /// Force averaged over the last advance (impulse / h) [N].
    pub force_avg: [f64; 3],
    /// Torque averaged over the last advance [N·m].
    pub torque_avg: [f64; 3],
    /// Force of the last sub-step [N].
    pub force_inst: [f64; 3],
    /// Torque of the last sub-step [N·m].
    pub torque_inst: [f64; 3],
}

/// Loads on a tool body (same layout as walls).
pub type ToolLoads = BodyLoads;

/// Impulse accumulator behind [`BodyLoads`].
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub(crate) struct LoadAccumulator {
    impulse_f: Vec3,
    impulse_t: Vec3,
    duration: f64,
    pub(crate) step_f: Vec3,
    pub(crate) step_t: Vec3,
    pub(crate) result: BodyLoads,
}

impl LoadAccumulator {
    pub(crate) fn begin(&mut self) {
        self.impulse_f = Vec3::zeros();
        self.impulse_t = Vec3::zeros();
        self.duration = 0.0;
    }

    /// Start a sub-step's sums.
    #[inline]
    pub(crate) fn zero_step(&mut self) {
        self.step_f = Vec3::zeros();
        self.step_t = Vec3::zeros();
    }

    /// Close a sub-step of length dt.
    pub(crate) fn end_step(&mut self, dt: f64) {
        self.impulse_f += self.step_f * dt;
        self.impulse_t += self.step_t * dt;
        self.duration += dt;
        self.result.force_inst = self.step_f.into();
        self.result.torque_inst = self.step_t.into();
    }

    /// Close the advance of length h.
    pub(crate) fn finish(&mut self, h: f64) {
        if h > 0.0 {
            self.result.force_avg = (self.impulse_f / h).into();
            self.result.torque_avg = (self.impulse_t / h).into();
        }
    }
}

/// A rigid tool body moved kinematically.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Tool {
    /// Name (the port prefix, shared with the MBD unit).
    pub name: String,
    /// Shape.
    #[serde(with = "shape_repr")]
    pub shape: ToolShape,
    /// Material.
    pub material: MaterialId,
    /// Triangles of a mesh shape (body frame) with their contact structures.
    mesh: Option<MeshBody>,
    /// Bounding radius about the reference point [m].
    bound: f64,
    ref_pos: Vec3,
    ref_quat: UnitQuaternion<f64>,
    vel: Vec3,
    omega: Vec3,
    tau: f64,
    pos: Vec3,
    quat: UnitQuaternion<f64>,
    rot: Matrix3<f64>,
    pub(crate) loads: LoadAccumulator,
}

/// [`ToolShape`] in binary state formats: its TOML text (the internally tagged form needs a
/// self-describing format, which postcard is not). A mesh's triangles travel in `Tool::mesh`.
mod shape_repr {
    use super::ToolShape;
    use serde::{de::Error as _, ser::Error as _, Deserialize, Deserializer, Serialize, Serializer};

    pub fn serialize<S: Serializer>(s: &ToolShape, ser: S) -> Result<S::Ok, S::Error> {
        toml::to_string(s).map_err(S::Error::custom)?.serialize(ser)
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(de: D) -> Result<ToolShape, D::Error> {
        toml::from_str(&String::deserialize(de)?).map_err(D::Error::custom)
    }
}

/// Accepted deviation of an input quaternion's norm from 1.
pub const QUAT_NORM_TOL: f64 = 1e-6;

impl Tool {
    /// A tool at rest at `pos` [m] with orientation `quat` (w, x, y, z; normalized if within
    /// [`QUAT_NORM_TOL`] of unit length); an STL file is looked up relative to the current
    /// directory (see [`Tool::new_in`]).
    pub fn new(
        name: &str,
        shape: ToolShape,
        material: MaterialId,
        pos: [f64; 3],
        quat: [f64; 4],
    ) -> Result<Self, DemError> {
        Self::new_in(Path::new(""), name, shape, material, pos, quat)
    }

    /// As [`Tool::new`], STL files relative to `base` (the scenario's folder).
    pub fn new_in(
        base: &Path,
        name: &str,
        shape: ToolShape,
        material: MaterialId,
        pos: [f64; 3],
        quat: [f64; 4],
    ) -> Result<Self, DemError> {
        let field = format!("tools.{name}.shape");
        shape.validate(&field)?;
        let mesh = shape.build_mesh(base).map_err(|e| DemError::config(&field, e.to_string()))?.map(MeshBody::new);
        let bound = match &mesh {
            Some(m) => m.shape.bounding_radius(),
            None => shape.bounding_radius().unwrap_or(0.0),
        };
        let mut t = Self {
            name: name.to_string(),
            shape,
            material,
            mesh,
            bound,
            ref_pos: Vec3::zeros(),
            ref_quat: UnitQuaternion::identity(),
            vel: Vec3::zeros(),
            omega: Vec3::zeros(),
            tau: 0.0,
            pos: Vec3::zeros(),
            quat: UnitQuaternion::identity(),
            rot: Matrix3::identity(),
            loads: LoadAccumulator::default(),
        };
        t.set_motion(pos, quat, [0.0; 3], [0.0; 3])?;
        Ok(t)
    }

    /// Set the reference pose and constant velocities for the coming motion (validated: all
    /// finite, |q| = 1 within [`QUAT_NORM_TOL`]).
    pub fn set_motion(
        &mut self,
        pos: [f64; 3],
        quat: [f64; 4],
        vel: [f64; 3],
        omega: [f64; 3],
    ) -> Result<(), DemError> {
        let bad = |field: &str, reason: &str| DemError::InvalidToolMotion {
            tool: self.name.clone(),
            field: field.to_string(),
            reason: reason.to_string(),
        };
        if !pos.iter().all(|v| v.is_finite()) {
            return Err(bad("pos", &format!("is not finite: {pos:?}")));
        }
        if !quat.iter().all(|v| v.is_finite()) {
            return Err(bad("quat", &format!("is not finite: {quat:?}")));
        }
        let q = Quaternion::new(quat[0], quat[1], quat[2], quat[3]);
        let norm = q.norm();
        if (norm - 1.0).abs() > QUAT_NORM_TOL {
            return Err(bad("quat", &format!("is not a unit quaternion: |q| = {norm} ({quat:?})")));
        }
        if !vel.iter().all(|v| v.is_finite()) {
            return Err(bad("vel", &format!("is not finite: {vel:?}")));
        }
        if !omega.iter().all(|v| v.is_finite()) {
            return Err(bad("omega", &format!("is not finite: {omega:?}")));
        }
        self.ref_pos = Vec3::from(pos);
        self.ref_quat = UnitQuaternion::from_quaternion(q);
        self.vel = Vec3::from(vel);
        self.omega = Vec3::from(omega);
        self.set_tau(0.0);
        Ok(())
    }

    /// Make the current pose the reference (start of an advance), keeping the velocities.
    pub(crate) fn rebase(&mut self) {
        self.ref_pos = self.pos;
        self.ref_quat = self.quat;
        self.tau = 0.0;
    }

    /// Move to time τ [s] after the reference pose.
    pub(crate) fn set_tau(&mut self, tau: f64) {
        self.tau = tau;
        self.pos = self.ref_pos + self.vel * tau;
        self.quat = UnitQuaternion::from_scaled_axis(self.omega * tau) * self.ref_quat;
        self.rot = *self.quat.to_rotation_matrix().matrix();
    }

    /// Current reference-point position [m].
    #[must_use]
    pub fn position(&self) -> [f64; 3] {
        self.pos.into()
    }

    /// Current orientation (w, x, y, z).
    #[must_use]
    pub fn quaternion(&self) -> [f64; 4] {
        let q = self.quat.quaternion();
        [q.w, q.i, q.j, q.k]
    }

    /// Linear velocity [m/s] (world frame).
    #[must_use]
    pub fn velocity(&self) -> [f64; 3] {
        self.vel.into()
    }

    /// Angular velocity [rad/s] (world frame).
    #[must_use]
    pub fn angular_velocity(&self) -> [f64; 3] {
        self.omega.into()
    }

    /// Loads of the last advance.
    #[must_use]
    pub fn loads(&self) -> ToolLoads {
        self.loads.result
    }

    pub(crate) fn pos_vec(&self) -> Vec3 {
        self.pos
    }

    pub(crate) fn quat_unit(&self) -> UnitQuaternion<f64> {
        self.quat
    }

    /// Velocity of the body's material point at `x` [m/s].
    #[inline]
    pub(crate) fn point_velocity(&self, x: &Vec3) -> Vec3 {
        self.vel + self.omega.cross(&(x - self.pos))
    }

    /// Radius of the smallest sphere about the reference point containing the body [m].
    #[must_use]
    pub fn bounding_radius(&self) -> f64 {
        self.bound
    }

    /// The triangle mesh of a mesh tool (body frame).
    #[must_use]
    pub fn mesh(&self) -> Option<&TriMesh> {
        self.mesh.as_ref().map(|m| &*m.data)
    }

    /// Contact with a sphere at the current pose (for a mesh, the first of its contacts; see
    /// [`Tool::contact_slot`]).
    #[inline]
    #[must_use]
    pub fn contact(&self, c: &Vec3, r: f64) -> Option<ContactGeometry> {
        self.contact_slot(c, r, 0)
    }

    /// Contact number `slot` of a sphere with the body: analytic shapes have one (slot 0); a
    /// mesh has up to `MAX_MESH_CONTACTS` (4) after deduplication (`contact/sphere_mesh.rs`),
    /// each with its own tangential history.
    #[inline]
    #[must_use]
    pub fn contact_slot(&self, c: &Vec3, r: f64, slot: usize) -> Option<ContactGeometry> {
        self.contact_slot_counted(c, r, slot).0
    }

    /// [`Tool::contact_slot`], and the number of contacts the sphere has with the body now (0 or
    /// 1 for an analytic shape; up to `MAX_MESH_CONTACTS` for a mesh).
    #[inline]
    #[must_use]
    pub fn contact_slot_counted(&self, c: &Vec3, r: f64, slot: usize) -> (Option<ContactGeometry>, usize) {
        let one = |g: Option<ContactGeometry>| {
            let n = usize::from(g.is_some());
            (g.filter(|_| slot == 0), n)
        };
        match (&self.shape, &self.mesh) {
            (_, Some(m)) => {
                let mut out = [crate::contact::sphere_mesh::EMPTY_CONTACT; MAX_MESH_CONTACTS];
                let n = contacts_sphere_mesh(c, r, &self.pos, &self.rot, &m.shape, &mut out);
                ((slot < n).then(|| out[slot].geom), n)
            }
            (ToolShape::Box { half_extents }, None) => {
                one(contact_sphere_box(c, r, &self.pos, &self.rot, &Vec3::from(*half_extents)))
            }
            (ToolShape::Cylinder { radius, half_length }, None) => {
                one(contact_sphere_cylinder(c, r, &self.pos, &self.rot, *radius, *half_length))
            }
            _ => (None, 0),
        }
    }

    /// Number of contact slots a sphere (centre `c`, radius `r` [m]) may need with this body:
    /// 0 if it does not touch.
    #[must_use]
    pub fn contact_slots(&self, c: &Vec3, r: f64) -> usize {
        match &self.mesh {
            Some(m) => {
                let mut out = [crate::contact::sphere_mesh::EMPTY_CONTACT; MAX_MESH_CONTACTS];
                contacts_sphere_mesh(c, r, &self.pos, &self.rot, &m.shape, &mut out)
            }
            None => usize::from(self.contact(c, r).is_some()),
        }
    }

    /// Upper bound on how far any point of the body's surface has moved from the pose (`p`,
    /// `q`) [m]: translation + rotation angle × bounding radius. A cylinder is invariant under
    /// spin about its own axis, so only the change of the axis direction counts (a spinning
    /// disc or press wheel does not force neighbour-list rebuilds).
    pub(crate) fn displacement_bound(&self, p: &Vec3, q: &UnitQuaternion<f64>) -> f64 {
        let angle = match self.shape {
            ToolShape::Cylinder { .. } => {
                let a = self.quat * Vec3::y();
                let b = q * Vec3::y();
                // Angle between unit vectors, robust near 0: 2·asin(|a − b|/2).
                2.0 * (0.5 * (a - b).norm()).min(1.0).asin()
            }
            // Boxes and meshes (a tessellated wheel is not invariant under its own spin).
            _ => self.quat.angle_to(q),
        };
        (self.pos - p).norm() + angle * self.bound
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_rotation_integration() {
        let mut t = Tool::new(
            "disc",
            ToolShape::Cylinder { radius: 0.1, half_length: 0.01 },
            MaterialId(0),
            [0.0; 3],
            [1.0, 0.0, 0.0, 0.0],
        )
        .unwrap();
        t.set_motion([1.0, 0.0, 0.0], [1.0, 0.0, 0.0, 0.0], [2.0, 0.0, 0.0], [0.0, std::f64::consts::PI, 0.0]).unwrap();
        t.set_tau(0.5);
        assert!((t.position()[0] - 2.0).abs() < 1e-15);
        // Half a turn per second about y: after 0.5 s, a quarter turn.
        let q = t.quaternion();
        let h = std::f64::consts::FRAC_PI_4;
        assert!((q[0] - h.cos()).abs() < 1e-14 && (q[2] - h.sin()).abs() < 1e-14);
        // Spin about the own axis (local y = world y here) does not move the surface.
        let p0 = t.pos_vec();
        let q0 = t.quat_unit();
        t.set_tau(0.7);
        assert!(t.displacement_bound(&p0, &q0) - (t.pos_vec() - p0).norm() < 1e-12);
        let err = t.set_motion([0.0; 3], [1.0, 0.1, 0.0, 0.0], [0.0; 3], [0.0; 3]).unwrap_err().to_string();
        assert!(err.contains("disc") && err.contains("quat"), "{err}");
        let err = t.set_motion([f64::NAN, 0.0, 0.0], [1.0, 0.0, 0.0, 0.0], [0.0; 3], [0.0; 3]).unwrap_err().to_string();
        assert!(err.contains("pos"), "{err}");
    }
}
