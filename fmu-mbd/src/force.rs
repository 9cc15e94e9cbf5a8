//! Force elements and the applied generalized forces Q(q, v, t) of the equations of motion:
//! gravity, gyroscopic couples −ω × Jω (body axes), translational spring-dampers
//! F = k (L − L0) + c dL/dt + F0 along the line of two markers (positive = tension, pulling the
//! markers together), constant loads, and the external loads the co-simulation sets per
//! communication step (force [N] at the centre of mass and torque [N m], world frame), held
//! constant or extrapolated linearly from their time derivatives.
//!
//! Q is ordered per body as [force (world) [N]; torque about the centre of mass (body axes) [N m]].

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use crate::body::{Frame, Pose};
use crate::model::Model;

/// A translational spring-damper between marker i and marker j.
#[derive(Clone, Debug, PartialEq)]
pub struct SpringDamper {
    /// Unique name.
    pub name: String,
    /// Index of marker i in [`Model::markers`].
    pub i: usize,
    /// Index of marker j.
    pub j: usize,
    /// Stiffness k [N/m], ≥ 0.
    pub stiffness: f64,
    /// Damping c [N s/m], ≥ 0.
    pub damping: f64,
    /// Free length L0 [m], ≥ 0.
    pub free_length: f64,
    /// Preload F0 [N] (positive = tension).
    pub preload: f64,
}

/// A constant load: a world-frame force [N] at a marker and a world-frame torque [N m] on its body.
#[derive(Clone, Debug, PartialEq)]
pub struct ConstantLoad {
    /// Unique name.
    pub name: String,
    /// Index of the marker (on a moving body) where the force acts.
    pub marker: usize,
    /// Force, world frame [N].
    pub force: Vector3<f64>,
    /// Torque, world frame [N m].
    pub torque: Vector3<f64>,
}

/// The external load on a body set by the co-simulation: force [N] at the centre of mass and
/// torque [N m], world frame, with optional time derivatives [N/s], [N m/s] for linear
/// extrapolation from the time `t_ref` [s] at which they were set.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ExternalLoad {
    /// Force at the centre of mass, world [N].
    pub force: Vector3<f64>,
    /// Torque, world [N m].
    pub torque: Vector3<f64>,
    /// d(force)/dt [N/s].
    pub dforce: Vector3<f64>,
    /// d(torque)/dt [N m/s].
    pub dtorque: Vector3<f64>,
    /// Time at which force and torque were set [s].
    pub t_ref: f64,
}

impl ExternalLoad {
    /// Force and torque at time `t` [s].
    pub fn at(&self, t: f64) -> (Vector3<f64>, Vector3<f64>) {
        let dt = t - self.t_ref;
        (self.force + self.dforce * dt, self.torque + self.dtorque * dt)
    }
}

/// State of a spring-damper.
#[derive(Clone, Copy, Debug)]
pub(crate) struct SpringEval {
    /// Length L [m].
    pub length: f64,
    /// dL/dt [m/s].
    pub rate: f64,
    /// Total force (tension positive) [N].
    pub force: f64,
    /// Unit vector from marker i to marker j (zero when L ≈ 0).
    pub e: Vector3<f64>,
}

impl SpringDamper {
    /// Evaluates length, rate and force at marker frames `fi`, `fj` with velocities `vel`.
    pub(crate) fn eval(&self, fi: &Frame, fj: &Frame, vel: &[f64]) -> SpringEval {
        let d = fj.p - fi.p;
        let length = d.norm();
        let e = if length > 1e-12 { d / length } else { Vector3::zeros() };
        let rate = e.dot(&(fj.velocity(vel) - fi.velocity(vel)));
        let force = self.stiffness * (length - self.free_length) + self.damping * rate + self.preload;
        SpringEval { length, rate, force, e }
    }

    /// Potential energy ½ k (L − L0)² + F0 (L − L0) [J].
    pub(crate) fn potential(&self, length: f64) -> f64 {
        let x = length - self.free_length;
        0.5 * self.stiffness * x * x + self.preload * x
    }
}

/// Adds a world force at the origin of `f` and a world torque to Q.
pub(crate) fn add_wrench(q: &mut [f64], f: &Frame, force: &Vector3<f64>, torque: &Vector3<f64>) {
    if let Some(b) = f.body {
        let rt = f.rot.transpose();
        let n = f.s.cross(&(rt * force)) + rt * torque;
        for k in 0..3 {
            q[6 * b + k] += force[k];
            q[6 * b + 3 + k] += n[k];
        }
    }
}

/// Applied generalized forces Q(q, v, t) into `out` (length 6 × bodies); `rot` holds each body's
/// rotation matrix at `poses`. Summation order is fixed: per body gravity, gyroscopic, external;
/// then constant loads, then spring-dampers, each in model order.
pub(crate) fn applied_forces(model: &Model, poses: &[Pose], vel: &[f64], t: f64, ext: &[ExternalLoad], out: &mut [f64]) {
    out.fill(0.0);
    for (b, body) in model.bodies.iter().enumerate() {
        let rt = poses[b].q.to_rotation_matrix().into_inner().transpose();
        let w = Vector3::new(vel[6 * b + 3], vel[6 * b + 4], vel[6 * b + 5]);
        let gyro = w.cross(&(body.inertia * w));
        let (fe, te) = ext[b].at(t);
        let n = rt * te - gyro;
        for k in 0..3 {
            out[6 * b + k] = body.mass * model.gravity[k] + fe[k];
            out[6 * b + 3 + k] = n[k];
        }
    }
    for l in &model.loads {
        let f = Frame::of(&model.markers[l.marker], poses);
        add_wrench(out, &f, &l.force, &l.torque);
    }
    let zero = Vector3::zeros();
    for s in &model.springs {
        let fi = Frame::of(&model.markers[s.i], poses);
        let fj = Frame::of(&model.markers[s.j], poses);
        let ev = s.eval(&fi, &fj, vel);
        let f = ev.e * ev.force;
        add_wrench(out, &fi, &f, &zero);
        add_wrench(out, &fj, &(-f), &zero);
    }
}
