//! The simulated system: a model with its assembled state, advanced over communication steps by
//! equal internal sub-steps, and the outputs the co-simulation reads (poses, velocities, spring,
//! torsion-spring, bushing, joint and coupler quantities, reactions, constraint drift,
//! mechanical energy). This is the API the FMU layer calls.

use nalgebra::{UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};

use crate::assembly::{assemble_positions, initial_accelerations, project_velocities};
use crate::body::{Frame, Kin, Pose};
use crate::constraint::{initial_flow, Constraints, DriveState};
use crate::dof::{analyse, DofReport};
use crate::error::MbdError;
use crate::force::ExternalLoad;
use crate::integrator::{reconcile, step, Ctx, Factor, Scratch, State, Structure};
use crate::joint::JointType;
use crate::math::wrap_angle;
use crate::model::Model;

pub use crate::energy::Energy;

#[derive(Serialize, Deserialize)]
struct Snapshot {
    state: State,
    params: Vec<f64>,
}

/// A model with its integrator state.
#[derive(Debug)]
pub struct System {
    model: Model,
    cons: Constraints,
    active: Vec<usize>,
    dof: DofReport,
    structure: Structure,
    state: State,
    factor: Option<Factor>,
    /// The factor of `State::reconcile`.
    rfactor: Option<Factor>,
    scratch: Scratch,
}

fn finite3(what: &str, v: [f64; 3]) -> Result<Vector3<f64>, MbdError> {
    if v.iter().all(|x| x.is_finite()) {
        Ok(Vector3::from(v))
    } else {
        Err(MbdError::input(what, format!("{v:?} has a non-finite component")))
    }
}

impl Clone for System {
    fn clone(&self) -> Self {
        // The cached factorization is derived from the state; the clone recomputes it.
        Self {
            model: self.model.clone(),
            cons: self.cons.clone(),
            active: self.active.clone(),
            dof: self.dof.clone(),
            structure: self.structure.clone(),
            state: self.state.clone(),
            factor: None,
            rfactor: None,
            scratch: Scratch::default(),
        }
    }
}

/// Follows each revolute angle continuously across ±π.
fn unwrap_angles(model: &Model, st: &mut State) {
    for (k, j) in model.joints.iter().enumerate() {
        if j.kind == JointType::Revolute {
            let th =
                j.coordinate(&Frame::of(&model.markers[j.i], &st.poses), &Frame::of(&model.markers[j.j], &st.poses));
            let prev = st.angles[k];
            st.angles[k] = prev + wrap_angle(th - prev);
        }
    }
}

impl System {
    /// Assembles the model at time 0; see [`System::new_at`].
    pub fn new(model: Model) -> Result<Self, MbdError> {
        Self::new_at(model, 0.0)
    }

    /// Assembles the model at start time `t0` [s]: projects the given poses onto the
    /// constraints (drivers included), analyses the rank, projects the given velocities onto
    /// the constraint tangent and computes consistent accelerations and multipliers.
    pub fn new_at(model: Model, t0: f64) -> Result<Self, MbdError> {
        if !t0.is_finite() {
            return Err(MbdError::input("start time", format!("{t0} is not finite")));
        }
        let cons = Constraints::new(&model);
        let nb = model.bodies.len();
        let mut poses: Vec<Pose> = model.bodies.iter().map(|b| Pose { r: b.position, q: b.orientation }).collect();
        let mut drives = vec![DriveState::default(); model.joints.len()];
        let mut raw_angles = vec![0.0; model.joints.len()];
        for (k, j) in model.joints.iter().enumerate() {
            let measured =
                j.coordinate(&Frame::of(&model.markers[j.i], &poses), &Frame::of(&model.markers[j.j], &poses));
            if j.kind == JointType::Revolute {
                raw_angles[k] = measured;
            }
            if let Some(d) = &j.driver {
                drives[k] = DriveState { s_ref: d.initial.unwrap_or(measured), t_ref: t0 };
            }
        }
        assemble_positions(&model, &cons, &mut poses, t0, &drives, &raw_angles)?;
        let mut rows = Vec::new();
        cons.eval(&model, &poses, t0, &drives, &raw_angles, &mut rows);
        let (dof, active) = analyse(&model, &cons, &rows, nb);

        let mut vel = vec![0.0; 6 * nb];
        for (b, body) in model.bodies.iter().enumerate() {
            let w = poses[b].q.inverse() * body.omega;
            for k in 0..3 {
                vel[6 * b + k] = body.velocity[k];
                vel[6 * b + 3 + k] = w[k];
            }
        }
        project_velocities(&model, &cons, &active, &poses, &mut vel, t0, &drives, &raw_angles)?;
        let ext = vec![ExternalLoad { t_ref: t0, ..ExternalLoad::default() }; nb];
        let mut angles = vec![0.0; model.joints.len()];
        for (k, j) in model.joints.iter().enumerate() {
            if j.kind == JointType::Revolute {
                let th = j.coordinate(&Frame::of(&model.markers[j.i], &poses), &Frame::of(&model.markers[j.j], &poses));
                angles[k] = match Constraints::target(&model, k, &drives, t0) {
                    Some((s, _)) => s + wrap_angle(th - s),
                    None => raw_angles[k] + wrap_angle(th - raw_angles[k]),
                };
            }
        }
        let flow = initial_flow(&model);
        let (acc, lambda) =
            initial_accelerations(&model, &cons, &active, &poses, &vel, t0, &drives, &ext, &angles, &flow)?;
        let state = State {
            time: t0,
            poses,
            alg: acc.clone(),
            acc,
            vel,
            lambda,
            previous: None,
            ext,
            drives,
            angles,
            flow,
            steps: 0,
            iterations: 0,
            matrix_builds: 0,
            newton: None,
            reconcile: None,
        };
        let structure = Structure::new(&model, &cons, &active);
        Ok(Self {
            model,
            cons,
            active,
            dof,
            structure,
            state,
            factor: None,
            rfactor: None,
            scratch: Scratch::default(),
        })
    }

    /// The model (with any parameter overrides).
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// Degrees of freedom, rank and redundant constraints at the assembled pose.
    pub fn dof(&self) -> &DofReport {
        &self.dof
    }

    /// The integrator state.
    pub fn state(&self) -> &State {
        &self.state
    }

    /// Time [s].
    pub fn time(&self) -> f64 {
        self.state.time
    }

    /// Index of the body named `name`.
    pub fn body_index(&self, name: &str) -> Option<usize> {
        self.model.body_index(name)
    }

    /// Index of the joint named `name`.
    pub fn joint_index(&self, name: &str) -> Option<usize> {
        self.model.joint_index(name)
    }

    /// Index of the spring-damper named `name`.
    pub fn spring_index(&self, name: &str) -> Option<usize> {
        self.model.spring_index(name)
    }

    /// Index of the coupler named `name`.
    pub fn coupler_index(&self, name: &str) -> Option<usize> {
        self.model.coupler_index(name)
    }

    /// Index of the torsion spring named `name`.
    pub fn torsion_index(&self, name: &str) -> Option<usize> {
        self.model.torsion_index(name)
    }

    /// Index of the bushing named `name`.
    pub fn bushing_index(&self, name: &str) -> Option<usize> {
        self.model.bushing_index(name)
    }

    #[cfg(test)]
    pub(crate) fn parts(&self) -> (&Model, &Constraints, &[usize], &Structure, &State) {
        (&self.model, &self.cons, &self.active, &self.structure, &self.state)
    }

    fn check_body(&self, what: &str, idx: usize) -> Result<(), MbdError> {
        if idx < self.model.bodies.len() {
            Ok(())
        } else {
            Err(MbdError::input(format!("{what}(body {idx})"), format!("there are {} bodies", self.model.bodies.len())))
        }
    }

    /// Sets the external load on body `idx`: force [N] at its centre of mass and torque [N m],
    /// world frame, held from now on; clears its derivatives.
    pub fn set_external_load(&mut self, idx: usize, force: [f64; 3], torque: [f64; 3]) -> Result<(), MbdError> {
        self.check_body("set_external_load", idx)?;
        let f = finite3(&format!("set_external_load(body '{}').force", self.model.bodies[idx].name), force)?;
        let t = finite3(&format!("set_external_load(body '{}').torque", self.model.bodies[idx].name), torque)?;
        self.state.ext[idx] = ExternalLoad { force: f, torque: t, t_ref: self.state.time, ..ExternalLoad::default() };
        Ok(())
    }

    /// Sets the time derivatives [N/s], [N m/s] of the external load on body `idx`: the load
    /// is extrapolated linearly from the time it was set.
    pub fn set_external_derivative(&mut self, idx: usize, dforce: [f64; 3], dtorque: [f64; 3]) -> Result<(), MbdError> {
        self.check_body("set_external_derivative", idx)?;
        let f = finite3(&format!("set_external_derivative(body '{}').dforce", self.model.bodies[idx].name), dforce)?;
        let t = finite3(&format!("set_external_derivative(body '{}').dtorque", self.model.bodies[idx].name), dtorque)?;
        self.state.ext[idx].dforce = f;
        self.state.ext[idx].dtorque = t;
        Ok(())
    }

    /// The external load on body `idx` at the current time: (force [N], torque [N m]), world.
    pub fn external_load(&self, idx: usize) -> ([f64; 3], [f64; 3]) {
        let (f, t) = self.state.ext[idx].at(self.state.time);
        (f.into(), t.into())
    }

    /// Advances from t to t + h [s] in ceil(h/dt_max) equal sub-steps, ending exactly at t + h.
    /// Inputs changed since the last step (loads, parameters) first update the accelerations
    /// and multipliers (see `integrator::reconcile`), so a load held over the step acts with
    /// its full impulse. On error the state is left as it was at t, so the caller may retry
    /// with a smaller step.
    pub fn advance(&mut self, h: f64) -> Result<(), MbdError> {
        if !(h.is_finite() && h > 0.0) {
            return Err(MbdError::input("advance(h)", format!("step {h} s must be finite and > 0")));
        }
        let t0 = self.state.time;
        // A step that is an integer multiple of dt_max (within 1e-9 relative, as masters' time
        // grids are: fmpy's t(k+1) − t(k), libcosim's integer nanoseconds) runs n sub-steps of
        // exactly dt_max and ends on the time grid k·dt_max, so the last bits of the master's
        // h and t never reach the state: two masters give the same bits. Other steps take
        // ceil(h/dt_max) equal sub-steps ending at t + h.
        let dt_max = self.model.solver.dt_max;
        let ratio = h / dt_max;
        let nearest = ratio.round();
        let snapped = nearest >= 1.0 && (ratio - nearest).abs() <= 1e-9 * nearest;
        let (n, dt) =
            if snapped { (nearest as u64, dt_max) } else { (ratio.ceil().max(1.0) as u64, h / ratio.ceil().max(1.0)) };
        let ctx = Ctx { model: &self.model, cons: &self.cons, active: &self.active, structure: &self.structure };
        let before = self.state.clone();
        let run = |state: &mut State,
                   factor: &mut Option<Factor>,
                   rfactor: &mut Option<Factor>,
                   scratch: &mut Scratch|
         -> Result<(), MbdError> {
            reconcile(&ctx, state, rfactor)?;
            for _ in 0..n {
                step(&ctx, state, factor, scratch, dt)?;
                unwrap_angles(ctx.model, state);
            }
            Ok(())
        };
        if let Err(e) = run(&mut self.state, &mut self.factor, &mut self.rfactor, &mut self.scratch) {
            self.state = before;
            self.factor = None;
            self.rfactor = None;
            return Err(e);
        }
        let k0 = (t0 / dt_max).round();
        self.state.time =
            if snapped && (t0 - k0 * dt_max).abs() <= 1e-9 * dt_max { (k0 + n as f64) * dt_max } else { t0 + h };
        Ok(())
    }

    fn frame(&self, marker: usize) -> Frame {
        Frame::of(&self.model.markers[marker], &self.state.poses)
    }

    /// Pose of body `idx`: position of its centre of mass (its reference point) [m] and unit
    /// quaternion (w, x, y, z), world frame.
    pub fn body_pose(&self, idx: usize) -> ([f64; 3], [f64; 4]) {
        let p = &self.state.poses[idx];
        let q = p.q.quaternion();
        (p.r.into(), [q.w, q.i, q.j, q.k])
    }

    /// Velocity of body `idx`: linear velocity of the centre of mass [m/s] and angular
    /// velocity [rad/s], both world frame.
    pub fn body_velocity(&self, idx: usize) -> ([f64; 3], [f64; 3]) {
        let v = &self.state.vel[6 * idx..6 * idx + 6];
        let w = self.state.poses[idx].q * Vector3::new(v[3], v[4], v[5]);
        ([v[0], v[1], v[2]], w.into())
    }

    /// Acceleration of body `idx`: linear [m/s2] and angular [rad/s2], world frame.
    pub fn body_acceleration(&self, idx: usize) -> ([f64; 3], [f64; 3]) {
        let a = &self.state.acc[6 * idx..6 * idx + 6];
        let w = self.state.poses[idx].q * Vector3::new(a[3], a[4], a[5]);
        ([a[0], a[1], a[2]], w.into())
    }

    fn spring_eval(&self, i: usize) -> crate::force::SpringEval {
        let s = &self.model.springs[i];
        s.eval(&self.frame(s.i), &self.frame(s.j), &self.state.vel)
    }

    /// Length of spring-damper `i` [m].
    pub fn spring_length(&self, i: usize) -> f64 {
        self.spring_eval(i).length
    }

    /// Rate of change of the length of spring-damper `i` [m/s].
    pub fn spring_rate(&self, i: usize) -> f64 {
        self.spring_eval(i).rate
    }

    /// Force of spring-damper `i` [N], positive = tension.
    pub fn spring_force(&self, i: usize) -> f64 {
        self.spring_eval(i).force
    }

    /// Coordinate of joint `i`: translation along z_i [m] for a prismatic, the unwrapped angle
    /// [rad] for a revolute, 0 for other joints.
    pub fn joint_coordinate(&self, i: usize) -> f64 {
        let j = &self.model.joints[i];
        match j.kind {
            JointType::Revolute => self.state.angles[i],
            _ => j.coordinate(&self.frame(j.i), &self.frame(j.j)),
        }
    }

    /// Reaction of joint `i` (driver included): the force [N] and the torque about the origin
    /// of marker j [N m] that the body of marker i exerts on the body of marker j, world frame.
    pub fn joint_reaction(&self, i: usize) -> ([f64; 3], [f64; 3]) {
        let j = &self.model.joints[i];
        let o = self.cons.offsets[i];
        let rows = self.rows();
        let pj = self.frame(j.j).p;
        // Generalized constraint force on a body: −Σ (∂Φ/∂q)ᵀ λ.
        let side = |on_j: bool| -> Option<(Vector3<f64>, Vector3<f64>)> {
            let b = if on_j { self.model.markers[j.j].body.index()? } else { self.model.markers[j.i].body.index()? };
            let mut g = [0.0; 6];
            for r in o..o + j.n_rows() {
                let d = if on_j { rows[r].d[1] } else { rows[r].d[0] };
                for c in 0..6 {
                    g[c] -= d[c] * self.state.lambda[r];
                }
            }
            let pose = &self.state.poses[b];
            let f = Vector3::new(g[0], g[1], g[2]);
            let t_com = pose.q * Vector3::new(g[3], g[4], g[5]);
            Some((f, t_com - (pj - pose.r).cross(&f)))
        };
        let (f, t) = match side(true) {
            Some(x) => x,
            None => side(false).map(|(f, t)| (-f, -t)).unwrap_or_default(),
        };
        (f.into(), t.into())
    }

    /// Force [N] or torque [N m] the driver of joint `i` applies on the body of marker j along
    /// (about) z_i; `None` for an undriven joint.
    pub fn driver_effort(&self, i: usize) -> Option<f64> {
        let j = &self.model.joints[i];
        j.driver.as_ref().map(|_| -self.state.lambda[self.cons.offsets[i] + j.n_rows() - 1])
    }

    fn rows(&self) -> Vec<crate::joint::Row> {
        let mut rows = Vec::new();
        self.cons.eval(
            &self.model,
            &Kin::new(&self.state.poses),
            self.state.time,
            &self.state.drives,
            &self.state.angles,
            &mut rows,
        );
        rows
    }

    /// The generalized forces coupler `i` applies on its input and output joint coordinates:
    /// torques [N m] on revolutes, a force [N] on a prismatic (positive along the coordinate,
    /// on the body of marker j). Without losses T_in = −f' T_out.
    pub fn coupler_efforts(&self, i: usize) -> (f64, f64) {
        let c = &self.model.couplers[i];
        let l = self.state.lambda[self.cons.coupler_rows[i]];
        let sc = c.scales(self.state.flow[i]);
        if let Some((a_in, a_out)) = self.coupler_levers(i) {
            return (l * a_in * sc[0], -l * a_out * sc[2]);
        }
        let j = &self.model.joints[c.input];
        let cin = j.coordinate_row(&self.frame(j.i), &self.frame(j.j), self.state.angles[c.input]).phi;
        (l * c.ratio_at(cin) * sc[0], -l * sc[2])
    }

    /// The levers (a_in, a_out) of a velocity-form coupler at the current pose (see `coupler`).
    fn coupler_levers(&self, i: usize) -> Option<(f64, f64)> {
        let c = &self.model.couplers[i];
        let cv = c.cv?;
        let (a, b) = (&self.model.joints[c.input], &self.model.joints[c.output]);
        Some(c.levers(&self.model.joints, &self.frame(a.i), &self.frame(b.i), &self.frame(cv)))
    }

    /// The current ratio f' = d c_out / d c_in of coupler `i` (velocity form: a_in/a_out).
    pub fn coupler_ratio(&self, i: usize) -> f64 {
        if let Some((a_in, a_out)) = self.coupler_levers(i) {
            return a_in / a_out;
        }
        let c = &self.model.couplers[i];
        let j = &self.model.joints[c.input];
        c.ratio_at(j.coordinate_row(&self.frame(j.i), &self.frame(j.j), self.state.angles[c.input]).phi)
    }

    /// Torque of torsion spring `i` on the body of its joint's marker j about z_i [N m].
    pub fn torsion_torque(&self, i: usize) -> f64 {
        let s = &self.model.torsion_springs[i];
        let j = &self.model.joints[s.joint];
        s.eval(&self.model, &self.frame(j.i), &self.frame(j.j), &self.state.vel, self.state.angles[s.joint]).torque
    }

    /// Force [N] and torque [N m] of bushing `i` on the body of marker j, world frame.
    pub fn bushing_load(&self, i: usize) -> ([f64; 3], [f64; 3]) {
        let b = &self.model.bushings[i];
        let fi = self.frame(b.i);
        let ev = b.eval(&fi, &self.frame(b.j), &self.state.vel);
        ((fi.axes_w * ev.force).into(), (fi.axes_w * ev.torque).into())
    }

    fn road_eval(&self, i: usize) -> crate::force::RoadEval {
        let r = &self.model.roads[i];
        let ft = self.frame(r.travel_marker().unwrap_or(r.marker));
        r.eval(&self.frame(r.marker), &ft, &self.state.vel, self.state.time)
    }

    /// Index of the road contact named `name`.
    pub fn road_index(&self, name: &str) -> Option<usize> {
        self.model.road_index(name)
    }

    /// Travel distance s of road contact `i` [m].
    pub fn road_distance(&self, i: usize) -> f64 {
        self.road_eval(i).distance
    }

    /// Road height h(s) under the wheel of road contact `i` [m].
    pub fn road_height(&self, i: usize) -> f64 {
        self.road_eval(i).height
    }

    /// Vertical contact force of road contact `i` on its wheel [N] (positive up).
    pub fn road_force(&self, i: usize) -> f64 {
        self.road_eval(i).force
    }

    /// Largest constraint violation |Φ| over all rows, redundant ones included [m or rad].
    pub fn constraint_drift(&self) -> f64 {
        self.rows().iter().fold(0.0, |m, r| m.max(r.phi.abs()))
    }

    /// Largest velocity-constraint violation |B v + Φ_t| [m/s or rad/s] (index-3 integration
    /// satisfies it only to the order of the method).
    pub fn velocity_drift(&self) -> f64 {
        let rows = self.rows();
        let all: Vec<usize> = (0..rows.len()).collect();
        let b = self.cons.jacobian(&self.model, &rows, &all, self.model.bodies.len(), None);
        let bv = b * nalgebra::DVector::from_column_slice(&self.state.vel);
        rows.iter().zip(bv.iter()).fold(0.0, |m, (r, v)| m.max((v + r.dt).abs()))
    }

    /// Kinetic, gravitational and spring energy [J].
    pub fn energy_parts(&self) -> Energy {
        let st = &self.state;
        crate::energy::mechanical(&self.model, &st.poses, &st.vel, st.time, &st.angles)
    }

    /// Total mechanical energy: kinetic + gravitational + spring [J].
    pub fn energy(&self) -> f64 {
        self.energy_parts().total()
    }

    /// Overrides a parameter during the run (see [`Model::param_names`]). A driver speed change
    /// keeps the driven coordinate continuous; other changes act from the next step on.
    pub fn set_param(&mut self, name: &str, value: f64) -> Result<(), MbdError> {
        let t = self.state.time;
        let before = self.model.clone();
        self.model.set_param(name, value)?;
        for k in 0..self.model.joints.len() {
            if self.model.joints[k].driver != before.joints[k].driver {
                if let Some((s, _)) = Constraints::target(&before, k, &self.state.drives, t) {
                    self.state.drives[k] = DriveState { s_ref: s, t_ref: t };
                }
            }
        }
        Ok(())
    }

    /// Serializes the state and the parameter values (postcard).
    pub fn save_state(&self) -> Result<Vec<u8>, MbdError> {
        let snap =
            Snapshot { state: self.state.clone(), params: self.model.param_names().iter().map(|p| p.value).collect() };
        postcard::to_allocvec(&snap).map_err(|e| MbdError::State(e.to_string()))
    }

    /// Restores a state saved by [`System::save_state`] of a system of the same model.
    pub fn restore_state(&mut self, bytes: &[u8]) -> Result<(), MbdError> {
        let snap: Snapshot = postcard::from_bytes(bytes).map_err(|e| MbdError::State(e.to_string()))?;
        let s = &snap.state;
        let nb = self.model.bodies.len();
        let names = self.model.param_names();
        if s.poses.len() != nb
            || s.vel.len() != 6 * nb
            || s.acc.len() != 6 * nb
            || s.alg.len() != 6 * nb
            || s.ext.len() != nb
            || s.lambda.len() != self.cons.len()
            || s.previous.as_ref().is_some_and(|(_, a, l)| a.len() != 6 * nb || l.len() != self.cons.len())
            || s.drives.len() != self.model.joints.len()
            || s.angles.len() != self.model.joints.len()
            || s.flow.len() != self.model.couplers.len()
            || s.newton.as_ref().is_some_and(|n| n.values.len() != self.structure.layout.nvalues())
            || s.reconcile.as_ref().is_some_and(|v| v.len() != self.structure.layout.nvalues())
            || snap.params.len() != names.len()
        {
            return Err(MbdError::State(format!(
                "the saved state is of another model (bodies {} here {nb}, rows {} here {})",
                s.poses.len(),
                s.lambda.len(),
                self.cons.len()
            )));
        }
        for (p, v) in names.iter().zip(&snap.params) {
            if p.value.to_bits() != v.to_bits() {
                self.model.set_param(&p.name, *v)?;
            }
        }
        self.state = snap.state;
        self.factor = None;
        self.rfactor = None;
        for p in &mut self.state.poses {
            p.q = UnitQuaternion::new_unchecked(*p.q.quaternion());
        }
        Ok(())
    }
}
