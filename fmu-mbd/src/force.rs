//! Force elements and the applied generalized forces Q(q, v, t) of the equations of motion:
//! gravity, gyroscopic couples −ω × Jω (body axes), constant loads, the external loads the
//! co-simulation sets per communication step (force [N] at the centre of mass and torque [N m],
//! world frame, held constant or extrapolated linearly from their time derivatives), and
//! - translational spring-dampers along the line of two markers, positive = tension (pulling
//!   the markers together): F = k (L − L0) + c dL/dt + F0, or F = F_table(L − L0) + c dL/dt + F0
//!   with a force–deflection table (piecewise linear or natural cubic; beyond the table it is
//!   continued along its end tangent, so force and stiffness stay continuous);
//! - torsional spring-dampers about a revolute joint's axis: torque on the body of marker j
//!   (reaction on i) T = −k (θ − θ0) − c θ̇ + T0 [N m], θ the joint angle (unwrapped), applied
//!   through the exact Jacobian of θ so the element is conservative for c = 0, potential
//!   ½ k (θ − θ0)² − T0 (θ − θ0);
//! - bushings: 6-DOF linear springs-dampers between markers i and j (Adams BUSHING): with the
//!   deflection d = A_iᵀ (p_j − p_i) and the rotation vector φ = log(A_iᵀ A_j), both in marker-i
//!   axes, and the relative velocities of p_j and of the body of j seen from the body of i,
//!   f = −K d − C ḋ + F0 and τ = −K_r φ − C_r ω_rel + T0 (diagonal K, C, componentwise) act on
//!   j at p_j (the reaction on i at the same point, so the translational part is exactly
//!   conservative); the rotational part is conservative for isotropic K_r (small angles
//!   otherwise, as in Adams).
//!
//! - road contacts (ground excitation under a wheel, see `road`): a vertical (world z)
//!   compliant contact between a marker on a wheel and the road surface h(s) under it, s the
//!   travel distance (the displacement of a named marker along the travel direction, or
//!   speed × time, plus an offset): with the penetration δ = h(s) + z_free − z_p and its rate
//!   δ̇ = h'(s) ṡ − ż_p, F_z = k δ + c δ̇ on the wheel at the marker; with lift-off (default)
//!   F_z = max(0, k δ + c δ̇) (no tension), F_z = 0 for δ ≤ 0; potential ½ k δ² (δ > 0).
//!
//! Q is ordered per body as [force (world) [N]; torque about the centre of mass (body axes) [N m]].
//! Each element returns its contribution to the generalized forces of its (at most four)
//! bodies, so the integrator can differentiate element by element.

use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};

use crate::body::{Frame, PoseSource};
use crate::curve::Curve;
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
    /// Stiffness k [N/m], ≥ 0 (unused with a force table).
    pub stiffness: f64,
    /// Damping c [N s/m], ≥ 0.
    pub damping: f64,
    /// Free length L0 [m], ≥ 0.
    pub free_length: f64,
    /// Preload F0 [N] (positive = tension).
    pub preload: f64,
    /// Optional elastic force [N] (tension positive) as a function of the deflection L − L0 [m].
    pub table: Option<Curve>,
}

/// A torsional spring-damper about the axis of a revolute joint.
#[derive(Clone, Debug, PartialEq)]
pub struct TorsionSpring {
    /// Unique name.
    pub name: String,
    /// Index of the revolute joint in [`Model::joints`].
    pub joint: usize,
    /// Stiffness k [N m/rad], ≥ 0.
    pub stiffness: f64,
    /// Damping c [N m s/rad], ≥ 0.
    pub damping: f64,
    /// Free angle θ0 [rad] (joint coordinate at which the elastic torque is zero).
    pub free_angle: f64,
    /// Preload torque T0 [N m] on the body of marker j about +z_i.
    pub preload: f64,
}

/// A 6-DOF linear bushing between marker i and marker j.
#[derive(Clone, Debug, PartialEq)]
pub struct Bushing {
    /// Unique name.
    pub name: String,
    /// Index of marker i.
    pub i: usize,
    /// Index of marker j.
    pub j: usize,
    /// Translational stiffness along the marker-i axes [N/m].
    pub stiffness: Vector3<f64>,
    /// Translational damping [N s/m].
    pub damping: Vector3<f64>,
    /// Rotational stiffness about the marker-i axes [N m/rad].
    pub torsional_stiffness: Vector3<f64>,
    /// Rotational damping [N m s/rad].
    pub torsional_damping: Vector3<f64>,
    /// Preload force on j, marker-i axes [N].
    pub preload: Vector3<f64>,
    /// Preload torque on j, marker-i axes [N m].
    pub torque_preload: Vector3<f64>,
}

/// Where a road contact's travel distance comes from.
#[derive(Clone, Debug, PartialEq)]
pub enum Travel {
    /// s = offset + (p_m − p_m(0))·direction, p_m the world position of marker `marker`.
    Marker {
        /// Index of the marker in [`Model::markers`].
        marker: usize,
        /// Its world position at the given initial poses [m].
        start: Vector3<f64>,
    },
    /// s = offset + speed · t.
    Speed(f64),
}

/// A vertical road contact under a wheel marker (ground excitation, see the module header).
#[derive(Clone, Debug, PartialEq)]
pub struct RoadContact {
    /// Unique name.
    pub name: String,
    /// Index of the wheel marker (on a moving body) in [`Model::markers`].
    pub marker: usize,
    /// Contact stiffness k [N/m], ≥ 0.
    pub stiffness: f64,
    /// Contact damping c [N s/m], ≥ 0.
    pub damping: f64,
    /// Height of the marker above the road at which the contact force is zero [m].
    pub free_height: f64,
    /// No tension: the force is max(0, k δ + c δ̇).
    pub lift_off: bool,
    /// Source of the travel distance.
    pub travel: Travel,
    /// Unit horizontal travel direction, world.
    pub direction: Vector3<f64>,
    /// Travel distance at the start [m].
    pub offset: f64,
    /// The road profile h(s).
    pub profile: crate::road::Profile,
    /// Multiplier of the profile's heights (1: as given, 0: flat; an ISO 8608 profile's
    /// G_d scales by its square, one class per factor 2) [-].
    pub scale: f64,
    /// Diameter d of the particles the surface is made of [m] (0: a continuum); see
    /// [`grain_height`].
    pub grain: f64,
    /// Radius R of the wheel rolling over the particles [m] (for `grain`).
    pub wheel_radius: f64,
}

/// The height [m] and slope [-] of the path of a wheel centre of radius `r` [m] rolling over a
/// row of touching spheres of diameter `d` [m] centred at s = k d, relative to the path over
/// their tops. With ρ = d/2 the centre lies R + ρ from the nearest sphere's centre: 0 on a top,
/// −Δ midway between two, Δ = (R+ρ) − √((R+ρ)² − ρ²) ≈ ρ²/(2(R+ρ)). The exact path has cusps
/// where the wheel passes from one sphere to the next (a slope jump the contact damping turns
/// into a force jump, and the Newton iteration of a stiff contact fails on); this is its first
/// harmonic through the same top and midway heights, h = −(Δ/2)(1 − cos 2πs/d): the surface of
/// a coarse-grained particle bed, as a rolling wheel sees it, at its particle frequency v/d.
pub fn grain_height(s: f64, d: f64, r: f64) -> (f64, f64) {
    if d <= 0.0 {
        return (0.0, 0.0);
    }
    let (a, rho) = (r + 0.5 * d, 0.5 * d);
    let dip = a - (a * a - rho * rho).sqrt();
    let k = std::f64::consts::TAU / d;
    let (sn, cs) = (k * s).sin_cos();
    (-0.5 * dip * (1.0 - cs), -0.5 * dip * k * sn)
}

/// State of a road contact.
#[derive(Clone, Copy, Debug)]
pub(crate) struct RoadEval {
    /// Travel distance s [m].
    pub distance: f64,
    /// Road height h(s) [m].
    pub height: f64,
    /// Penetration δ [m] (positive in contact).
    pub penetration: f64,
    /// Its rate δ̇ = h'(s) ṡ − ż [m/s].
    pub penetration_rate: f64,
    /// Vertical force on the wheel [N].
    pub force: f64,
}

impl RoadContact {
    /// The travel-distance marker, if any.
    pub(crate) fn travel_marker(&self) -> Option<usize> {
        match self.travel {
            Travel::Marker { marker, .. } => Some(marker),
            Travel::Speed(_) => None,
        }
    }

    /// Evaluates the contact at the wheel frame `fw`, the travel frame `ft` (when travel is
    /// by a marker), velocities `vel` and time `t` [s].
    pub(crate) fn eval(&self, fw: &Frame, ft: &Frame, vel: &[f64], t: f64) -> RoadEval {
        let (distance, rate) = match &self.travel {
            Travel::Marker { start, .. } => {
                (self.offset + (ft.p - start).dot(&self.direction), ft.velocity(vel).dot(&self.direction))
            }
            Travel::Speed(v) => (self.offset + v * t, *v),
        };
        let (h, dh) = self.profile.eval(distance);
        let (hg, dhg) = grain_height(distance, self.grain, self.wheel_radius);
        let (height, slope) = (self.scale * h + hg, self.scale * dh + dhg);
        let penetration = height + self.free_height - fw.p.z;
        let rate_pen = slope * rate - fw.velocity(vel).z;
        let raw = self.stiffness * penetration + self.damping * rate_pen;
        let force = if !self.lift_off {
            raw
        } else if penetration > 0.0 {
            raw.max(0.0)
        } else {
            0.0
        };
        RoadEval { distance, height, penetration, penetration_rate: rate_pen, force }
    }

    /// Elastic potential ½ k δ² (δ > 0 with lift-off) [J].
    pub(crate) fn potential(&self, ev: &RoadEval) -> f64 {
        if self.lift_off && ev.penetration <= 0.0 {
            0.0
        } else {
            0.5 * self.stiffness * ev.penetration * ev.penetration
        }
    }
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
    /// Elastic force [N] at deflection x = L − L0 [m].
    fn elastic(&self, x: f64) -> f64 {
        match &self.table {
            Some(c) => c.eval(x).0,
            None => self.stiffness * x,
        }
    }

    /// Evaluates length, rate and force at marker frames `fi`, `fj` with velocities `vel`.
    pub(crate) fn eval(&self, fi: &Frame, fj: &Frame, vel: &[f64]) -> SpringEval {
        let d = fj.p - fi.p;
        let length = d.norm();
        let e = if length > 1e-12 { d / length } else { Vector3::zeros() };
        let rate = e.dot(&(fj.velocity(vel) - fi.velocity(vel)));
        let force = self.elastic(length - self.free_length) + self.damping * rate + self.preload;
        SpringEval { length, rate, force, e }
    }

    /// Potential energy ∫₀ˣ F_el + F0 x, x = L − L0 (½ k x² + F0 x for a linear spring) [J].
    pub(crate) fn potential(&self, length: f64) -> f64 {
        let x = length - self.free_length;
        let el = match &self.table {
            Some(c) => c.integral(x) - c.integral(0.0),
            None => 0.5 * self.stiffness * x * x,
        };
        el + self.preload * x
    }
}

/// Bushing deflections and loads, marker-i axes.
#[derive(Clone, Copy, Debug)]
pub(crate) struct BushingEval {
    /// Translation d [m].
    pub d: Vector3<f64>,
    /// Rotation vector φ [rad].
    pub phi: Vector3<f64>,
    /// Force on j [N].
    pub force: Vector3<f64>,
    /// Torque on j [N m].
    pub torque: Vector3<f64>,
}

impl Bushing {
    pub(crate) fn eval(&self, fi: &Frame, fj: &Frame, vel: &[f64]) -> BushingEval {
        let ai = fi.axes_w;
        let d = ai.transpose() * (fj.p - fi.p);
        let rel = ai.transpose() * fj.axes_w;
        let phi = crate::math::log_so3(&rel);
        let vrel = ai.transpose() * (fj.velocity(vel) - fi.point_velocity(vel, &fj.p));
        let wrel = ai.transpose() * (fj.omega(vel) - fi.omega(vel));
        let force = -self.stiffness.component_mul(&d) - self.damping.component_mul(&vrel) + self.preload;
        let torque = -self.torsional_stiffness.component_mul(&phi) - self.torsional_damping.component_mul(&wrel)
            + self.torque_preload;
        BushingEval { d, phi, force, torque }
    }

    /// Potential ½ dᵀK d + ½ φᵀK_r φ − F0·d − T0·φ [J].
    pub(crate) fn potential(&self, ev: &BushingEval) -> f64 {
        0.5 * ev.d.dot(&self.stiffness.component_mul(&ev.d))
            + 0.5 * ev.phi.dot(&self.torsional_stiffness.component_mul(&ev.phi))
            - self.preload.dot(&ev.d)
            - self.torque_preload.dot(&ev.phi)
    }
}

/// Angle [rad], rate [rad/s] and torque [N m] of a torsional spring.
#[derive(Clone, Copy, Debug)]
pub(crate) struct TorsionEval {
    pub angle: f64,
    #[allow(dead_code)]
    pub rate: f64,
    pub torque: f64,
    pub row: crate::joint::Row,
}

impl TorsionSpring {
    /// Evaluates the spring with its joint's frames; `reference` is the unwrapped joint angle
    /// near which the angle is taken [rad].
    pub(crate) fn eval(&self, model: &Model, fi: &Frame, fj: &Frame, vel: &[f64], reference: f64) -> TorsionEval {
        let row = model.joints[self.joint].coordinate_row(fi, fj, reference);
        let mut rate = 0.0;
        for (s, f) in [fi, fj].iter().enumerate() {
            if let Some(b) = f.body {
                for k in 0..6 {
                    rate += row.d[s][k] * vel[6 * b + k];
                }
            }
        }
        let torque = -self.stiffness * (row.phi - self.free_angle) - self.damping * rate + self.preload;
        TorsionEval { angle: row.phi, rate, torque, row }
    }

    /// Potential ½ k (θ − θ0)² − T0 (θ − θ0) [J].
    pub(crate) fn potential(&self, angle: f64) -> f64 {
        let x = angle - self.free_angle;
        0.5 * self.stiffness * x * x - self.preload * x
    }
}

/// Generalized forces on up to four bodies (slots with `None` are ground or unused).
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Contrib {
    pub body: [Option<usize>; 4],
    pub q: [[f64; 6]; 4],
}

impl Contrib {
    /// out += this (out has 6 entries per body).
    pub fn add_to(&self, out: &mut [f64]) {
        for s in 0..4 {
            if let Some(b) = self.body[s] {
                for k in 0..6 {
                    out[6 * b + k] += self.q[s][k];
                }
            }
        }
    }

    /// Adds a world force at world point `x` and a world torque on the body of frame `f` in slot `s`.
    fn wrench(&mut self, s: usize, f: &Frame, x: &Vector3<f64>, force: &Vector3<f64>, torque: &Vector3<f64>) {
        self.body[s] = f.body;
        if f.body.is_some() {
            let com = f.p - f.rot * f.s;
            let n = f.rot.transpose() * ((x - com).cross(force) + torque);
            for k in 0..3 {
                self.q[s][k] += force[k];
                self.q[s][3 + k] += n[k];
            }
        }
    }
}

/// A force element of a model (everything but the per-body gravity, gyroscopic and external terms).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Element {
    Load(usize),
    Spring(usize),
    Torsion(usize),
    Bushing(usize),
    Road(usize),
}

impl Element {
    /// Every element of the model in summation order.
    pub fn all(model: &Model) -> Vec<Element> {
        let mut v: Vec<Element> = (0..model.loads.len()).map(Element::Load).collect();
        v.extend((0..model.springs.len()).map(Element::Spring));
        v.extend((0..model.torsion_springs.len()).map(Element::Torsion));
        v.extend((0..model.bushings.len()).map(Element::Bushing));
        v.extend((0..model.roads.len()).map(Element::Road));
        v
    }

    /// The markers whose bodies the element acts on.
    pub fn markers(self, model: &Model) -> (usize, usize) {
        match self {
            Element::Load(k) => (model.loads[k].marker, model.loads[k].marker),
            Element::Spring(k) => (model.springs[k].i, model.springs[k].j),
            Element::Torsion(k) => {
                let j = &model.joints[model.torsion_springs[k].joint];
                (j.i, j.j)
            }
            Element::Bushing(k) => (model.bushings[k].i, model.bushings[k].j),
            Element::Road(k) => {
                let r = &model.roads[k];
                (r.marker, r.travel_marker().unwrap_or(r.marker))
            }
        }
    }

    /// Whether the element's force depends on the velocities.
    pub fn damped(self, model: &Model) -> bool {
        match self {
            Element::Load(_) => false,
            Element::Spring(k) => model.springs[k].damping != 0.0,
            Element::Torsion(k) => model.torsion_springs[k].damping != 0.0,
            Element::Bushing(k) => {
                let b = &model.bushings[k];
                b.damping.iter().chain(b.torsional_damping.iter()).any(|c| *c != 0.0)
            }
            Element::Road(k) => model.roads[k].damping != 0.0,
        }
    }

    /// The element's generalized forces at `poses`, `vel` and time `t` [s]; `angles` are the
    /// unwrapped joint angles near which revolute angles are taken [rad].
    pub fn eval<P: PoseSource + ?Sized>(
        self,
        model: &Model,
        poses: &P,
        vel: &[f64],
        t: f64,
        angles: &[f64],
    ) -> Contrib {
        let (mi, mj) = self.markers(model);
        let fi = Frame::of(&model.markers[mi], poses);
        let fj = Frame::of(&model.markers[mj], poses);
        let mut c = Contrib::default();
        let zero = Vector3::zeros();
        match self {
            Element::Load(k) => {
                let l = &model.loads[k];
                c.wrench(0, &fi, &fi.p, &l.force, &l.torque);
            }
            Element::Spring(k) => {
                let ev = model.springs[k].eval(&fi, &fj, vel);
                let f = ev.e * ev.force;
                c.wrench(0, &fi, &fi.p, &f, &zero);
                c.wrench(1, &fj, &fj.p, &(-f), &zero);
            }
            Element::Torsion(k) => {
                let ts = &model.torsion_springs[k];
                let ev = ts.eval(model, &fi, &fj, vel, angles[ts.joint]);
                c.body = [fi.body, fj.body, None, None];
                for s in 0..2 {
                    for d in 0..6 {
                        c.q[s][d] = ev.torque * ev.row.d[s][d];
                    }
                }
            }
            Element::Bushing(k) => {
                let ev = model.bushings[k].eval(&fi, &fj, vel);
                let f = fi.axes_w * ev.force;
                let t = fi.axes_w * ev.torque;
                c.wrench(0, &fi, &fj.p, &(-f), &(-t));
                c.wrench(1, &fj, &fj.p, &f, &t);
            }
            Element::Road(k) => {
                let ev = model.roads[k].eval(&fi, &fj, vel, t);
                c.wrench(0, &fi, &fi.p, &Vector3::new(0.0, 0.0, ev.force), &zero);
                // The travel marker's body (slot 1) carries no force; it is listed so that the
                // Newton matrix holds the dependence of the force on the travel distance.
                c.body[1] = fj.body;
            }
        }
        c
    }
}

/// The per-body terms: gravity, gyroscopic couple and external load of body `b` at rotation `rot`.
pub(crate) fn body_force(
    model: &Model,
    b: usize,
    rot: &Matrix3<f64>,
    vel: &[f64],
    t: f64,
    ext: &[ExternalLoad],
    out: &mut [f64],
) {
    let body = &model.bodies[b];
    let w = Vector3::new(vel[6 * b + 3], vel[6 * b + 4], vel[6 * b + 5]);
    let gyro = w.cross(&(body.inertia * w));
    let (fe, te) = ext[b].at(t);
    let n = rot.transpose() * te - gyro;
    for k in 0..3 {
        out[6 * b + k] = body.mass * model.gravity[k] + fe[k];
        out[6 * b + 3 + k] = n[k];
    }
}

/// Applied generalized forces Q(q, v, t) into `out` (length 6 × bodies). Summation order is
/// fixed: per body gravity, gyroscopic, external; then constant loads, spring-dampers,
/// torsional springs and bushings, each in model order.
pub(crate) fn applied_forces<P: PoseSource + ?Sized>(
    model: &Model,
    poses: &P,
    vel: &[f64],
    t: f64,
    ext: &[ExternalLoad],
    angles: &[f64],
    out: &mut [f64],
) {
    for b in 0..model.bodies.len() {
        body_force(model, b, &poses.rot(b), vel, t, ext, out);
    }
    for e in model.elements.iter() {
        e.eval(model, poses, vel, t, angles).add_to(out);
    }
}
