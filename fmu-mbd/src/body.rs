//! Rigid bodies and markers: mass [kg], inertia tensor about the centre of mass in body axes
//! [kg m2], initial pose and velocity of a body; markers are frames fixed on a body (or on the
//! implicit fixed body "ground", whose frame is the world frame). Also the pose of a body in the
//! integrator's absolute coordinates, the poses with their rotation matrices computed once
//! (`Kin`), and the world kinematics of a marker computed from them.

use nalgebra::{Matrix3, UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};

use crate::error::MbdError;

/// The reserved name of the fixed body whose frame is the world frame.
pub const GROUND: &str = "ground";

/// Which body a marker, joint end or force is on.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum BodyId {
    /// The implicit fixed body; its frame is the world frame.
    Ground,
    /// The body with this index in [`crate::Model::bodies`].
    Body(usize),
}

impl BodyId {
    /// The index of a moving body, `None` for ground.
    pub fn index(self) -> Option<usize> {
        match self {
            Self::Ground => None,
            Self::Body(k) => Some(k),
        }
    }
}

/// A rigid body.
#[derive(Clone, Debug, PartialEq)]
pub struct Body {
    /// Unique name (letters, digits, `_`).
    pub name: String,
    /// Mass [kg], > 0.
    pub mass: f64,
    /// Inertia tensor about the centre of mass in body axes [kg m2], symmetric positive definite.
    pub inertia: Matrix3<f64>,
    /// Initial (approximate) position of the centre of mass, world frame [m].
    pub position: Vector3<f64>,
    /// Initial (approximate) orientation: body axes → world.
    pub orientation: UnitQuaternion<f64>,
    /// Initial velocity of the centre of mass, world frame [m/s].
    pub velocity: Vector3<f64>,
    /// Initial angular velocity, world frame [rad/s].
    pub omega: Vector3<f64>,
}

/// A frame fixed on a body.
#[derive(Clone, Debug, PartialEq)]
pub struct Marker {
    /// Qualified name `body.marker`, or the body name alone for the body's own frame.
    pub name: String,
    /// The body it is on.
    pub body: BodyId,
    /// Origin in body coordinates, relative to the centre of mass [m] (world coordinates on ground).
    pub position: Vector3<f64>,
    /// Axes in body coordinates: columns are the marker's x, y, z unit vectors.
    pub axes: Matrix3<f64>,
}

/// Pose of a body in absolute coordinates: centre of mass [m] and orientation (body → world).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Pose {
    /// Position of the centre of mass, world frame [m].
    pub r: Vector3<f64>,
    /// Orientation, body axes → world.
    pub q: UnitQuaternion<f64>,
}

/// World kinematics of a marker at a pose.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Frame {
    /// Index of the moving body, `None` on ground.
    pub body: Option<usize>,
    /// Rotation matrix of the body (identity on ground).
    pub rot: Matrix3<f64>,
    /// Marker origin in body coordinates [m].
    pub s: Vector3<f64>,
    /// Marker axes in body coordinates (columns).
    pub axes_b: Matrix3<f64>,
    /// Marker origin, world [m].
    pub p: Vector3<f64>,
    /// Marker axes, world (columns).
    pub axes_w: Matrix3<f64>,
}

/// Where frames read the bodies' poses and rotation matrices from.
pub(crate) trait PoseSource {
    /// Pose of body `b`.
    fn pose(&self, b: usize) -> &Pose;
    /// Rotation matrix of body `b` (body axes → world).
    fn rot(&self, b: usize) -> Matrix3<f64>;
}

impl PoseSource for [Pose] {
    fn pose(&self, b: usize) -> &Pose {
        &self[b]
    }
    fn rot(&self, b: usize) -> Matrix3<f64> {
        self[b].q.to_rotation_matrix().into_inner()
    }
}

impl PoseSource for Vec<Pose> {
    fn pose(&self, b: usize) -> &Pose {
        &self[b]
    }
    fn rot(&self, b: usize) -> Matrix3<f64> {
        self[b].q.to_rotation_matrix().into_inner()
    }
}

/// Poses with their rotation matrices computed once.
#[derive(Clone, Debug, Default)]
pub(crate) struct Kin {
    pub poses: Vec<Pose>,
    pub rots: Vec<Matrix3<f64>>,
}

impl Kin {
    /// The poses with their rotation matrices.
    pub fn new(poses: &[Pose]) -> Self {
        let mut k = Self::default();
        k.set_all(poses);
        k
    }

    /// Replaces every pose.
    pub fn set_all(&mut self, poses: &[Pose]) {
        self.poses.clear();
        self.poses.extend_from_slice(poses);
        self.rots.clear();
        self.rots.extend(poses.iter().map(|p| p.q.to_rotation_matrix().into_inner()));
    }
}

impl PoseSource for Kin {
    fn pose(&self, b: usize) -> &Pose {
        &self.poses[b]
    }
    fn rot(&self, b: usize) -> Matrix3<f64> {
        self.rots[b]
    }
}

impl Frame {
    /// The kinematics of `m` with the bodies at `poses`.
    pub fn of<P: PoseSource + ?Sized>(m: &Marker, poses: &P) -> Self {
        match m.body {
            BodyId::Ground => Self {
                body: None,
                rot: Matrix3::identity(),
                s: m.position,
                axes_b: m.axes,
                p: m.position,
                axes_w: m.axes,
            },
            BodyId::Body(b) => {
                let rot = poses.rot(b);
                Self {
                    body: Some(b),
                    rot,
                    s: m.position,
                    axes_b: m.axes,
                    p: poses.pose(b).r + rot * m.position,
                    axes_w: rot * m.axes,
                }
            }
        }
    }

    /// World velocity of the marker origin given the body velocity (v world, ω body) [m/s].
    pub fn velocity(&self, vel: &[f64]) -> Vector3<f64> {
        match self.body {
            None => Vector3::zeros(),
            Some(b) => {
                let v = Vector3::new(vel[6 * b], vel[6 * b + 1], vel[6 * b + 2]);
                let w = Vector3::new(vel[6 * b + 3], vel[6 * b + 4], vel[6 * b + 5]);
                v + self.rot * w.cross(&self.s)
            }
        }
    }

    /// World angular velocity of the marker's body (zero on ground) [rad/s].
    pub fn omega(&self, vel: &[f64]) -> Vector3<f64> {
        match self.body {
            None => Vector3::zeros(),
            Some(b) => self.rot * Vector3::new(vel[6 * b + 3], vel[6 * b + 4], vel[6 * b + 5]),
        }
    }

    /// World velocity of the point at world position `x` moving with the marker's body [m/s].
    pub fn point_velocity(&self, vel: &[f64], x: &Vector3<f64>) -> Vector3<f64> {
        match self.body {
            None => Vector3::zeros(),
            Some(b) => {
                let v = Vector3::new(vel[6 * b], vel[6 * b + 1], vel[6 * b + 2]);
                let com = self.p - self.rot * self.s;
                v + self.omega(vel).cross(&(x - com))
            }
        }
    }
}

/// Checks that an inertia tensor [kg m2] is finite, symmetric, positive definite and
/// physically realizable (principal moments obey the triangle inequality).
pub(crate) fn validate_inertia(entry: &str, j: &Matrix3<f64>) -> Result<(), MbdError> {
    if j.iter().any(|x| !x.is_finite()) {
        return Err(MbdError::entry(entry, "inertia", "has a non-finite entry"));
    }
    let scale = j.abs().max();
    if (j - j.transpose()).abs().max() > 1e-12 * scale {
        return Err(MbdError::entry(entry, "inertia", "tensor is not symmetric"));
    }
    let eig = j.symmetric_eigen().eigenvalues;
    let (lo, hi) = (eig.min(), eig.max());
    if lo <= 0.0 || lo <= 1e-14 * hi || j.cholesky().is_none() {
        return Err(MbdError::entry(
            entry,
            "inertia",
            format!(
                "tensor is not positive definite (principal moments {:.4e}, {:.4e}, {:.4e} kg m2)",
                eig[0], eig[1], eig[2]
            ),
        ));
    }
    let sum = eig.sum();
    if 2.0 * hi > sum * (1.0 + 1e-9) {
        return Err(MbdError::entry(
            entry,
            "inertia",
            format!(
                "principal moments {:.4e}, {:.4e}, {:.4e} kg m2 break the triangle inequality (no rigid body has them)",
                eig[0], eig[1], eig[2]
            ),
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inertia_checks() {
        assert!(validate_inertia("b", &Matrix3::from_diagonal(&Vector3::new(1.0, 2.0, 2.5))).is_ok());
        let e = validate_inertia("body 'b'", &Matrix3::from_diagonal(&Vector3::new(1.0, -2.0, 2.0))).unwrap_err();
        assert!(e.to_string().contains("body 'b'") && e.to_string().contains("positive definite"), "{e}");
        assert!(validate_inertia("b", &Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, 5.0))).is_err());
    }
}
