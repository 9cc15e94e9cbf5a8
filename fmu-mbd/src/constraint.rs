//! The constraint set of a model: the rows of every joint and driver stacked in model order,
//! then one row per coupler; the driver targets s(t); the Jacobian B = ∂Φ/∂q in tangent
//! coordinates (per body: 3 translations world, 3 rotations body axes); and the constraint
//! forces Gᵀλ, where the force Jacobian G equals B except on the rows of couplers with an
//! efficiency below one (see `coupler`), whose slots are scaled per power-flow direction. Rows of
//! velocity-form couplers are velocity-level (g = d·v + dt = 0, Φ = 0): the integrator imposes
//! them on the velocities, assembly and drift reports see Φ = 0.

use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};

use crate::body::{Frame, PoseSource};
use crate::joint::Row;
use crate::model::Model;

/// Reference point of a velocity driver's motion: s(t) = s_ref + scale · (F(t) − F(t_ref));
/// re-based when the scale is changed during a run so the prescribed coordinate stays continuous.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct DriveState {
    /// Joint coordinate at `t_ref` [m or rad].
    pub s_ref: f64,
    /// Reference time [s].
    pub t_ref: f64,
}

/// What a constraint row belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Owner {
    Joint(usize),
    Coupler(usize),
}

/// Description of one constraint row.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct RowInfo {
    pub owner: Owner,
    /// The body of each slot of the row's Jacobian (see [`Row`]).
    pub bodies: [Option<usize>; 4],
    pub label: String,
    /// A velocity-level row g = d·v + dt = 0 (velocity-form coupler; its Φ is 0).
    pub velocity: bool,
}

/// Row layout of a model's constraints.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Constraints {
    pub info: Vec<RowInfo>,
    /// First row of each joint.
    pub offsets: Vec<usize>,
    /// Row of each coupler.
    pub coupler_rows: Vec<usize>,
}

/// Forward power flow for every coupler (the state a run starts from).
pub(crate) fn initial_flow(model: &Model) -> Vec<bool> {
    vec![true; model.couplers.len()]
}

impl Constraints {
    pub fn new(model: &Model) -> Self {
        let mut info = Vec::new();
        let mut offsets = Vec::new();
        let body = |m: usize| model.markers[m].body.index();
        for (k, j) in model.joints.iter().enumerate() {
            offsets.push(info.len());
            let bodies = [body(j.i), body(j.j), None, None];
            for l in j.kind.row_labels() {
                info.push(RowInfo {
                    owner: Owner::Joint(k),
                    bodies,
                    label: format!("joint '{}': {l}", j.name),
                    velocity: false,
                });
            }
            if j.driver.is_some() {
                info.push(RowInfo {
                    owner: Owner::Joint(k),
                    bodies,
                    label: format!("joint '{}': driver", j.name),
                    velocity: false,
                });
            }
        }
        let mut coupler_rows = Vec::new();
        for (k, c) in model.couplers.iter().enumerate() {
            coupler_rows.push(info.len());
            let (a, b) = (&model.joints[c.input], &model.joints[c.output]);
            info.push(RowInfo {
                owner: Owner::Coupler(k),
                bodies: [body(a.i), body(a.j), body(b.i), body(b.j)],
                label: format!("coupler '{}'", c.name),
                velocity: c.cv.is_some(),
            });
        }
        Self { info, offsets, coupler_rows }
    }

    pub fn len(&self) -> usize {
        self.info.len()
    }

    /// The driver target (s, ṡ) of joint `k` at time `t`.
    pub fn target(model: &Model, k: usize, drives: &[DriveState], t: f64) -> Option<(f64, f64)> {
        model.joints[k].driver.as_ref().map(|d| d.target(t, drives[k].s_ref, drives[k].t_ref))
    }

    /// Evaluates the rows of joint `k` into `out`.
    pub fn eval_joint<P: PoseSource + ?Sized>(
        model: &Model,
        k: usize,
        poses: &P,
        t: f64,
        drives: &[DriveState],
        out: &mut [Row],
    ) {
        let j = &model.joints[k];
        let fi = Frame::of(&model.markers[j.i], poses);
        let fj = Frame::of(&model.markers[j.j], poses);
        j.eval(&fi, &fj, Self::target(model, k, drives, t), out);
    }

    /// The row of coupler `k`; `angles` are the unwrapped joint angles near which its revolute
    /// coordinates are taken [rad].
    pub fn eval_coupler<P: PoseSource + ?Sized>(model: &Model, k: usize, poses: &P, angles: &[f64]) -> Row {
        let c = &model.couplers[k];
        let (a, b) = (&model.joints[c.input], &model.joints[c.output]);
        let m = &model.markers;
        let f = [
            Frame::of(&m[a.i], poses),
            Frame::of(&m[a.j], poses),
            Frame::of(&m[b.i], poses),
            Frame::of(&m[b.j], poses),
        ];
        match c.cv {
            Some(cv) => c.eval_velocity([&f[0], &f[1], &f[2], &f[3]], &Frame::of(&m[cv], poses)),
            None => c.eval(&model.joints, [&f[0], &f[1], &f[2], &f[3]], (angles[c.input], angles[c.output])),
        }
    }

    /// The rate d·v + dt of row `k` at velocities `vel` (the residual of a velocity row).
    pub fn rate(&self, k: usize, row: &Row, vel: &[f64]) -> f64 {
        let mut g = row.dt;
        for s in 0..4 {
            if let Some(b) = self.info[k].bodies[s] {
                for c in 0..6 {
                    g += row.d[s][c] * vel[6 * b + c];
                }
            }
        }
        g
    }

    /// Evaluates every row at `poses` and time `t` into `rows` (resized).
    pub fn eval<P: PoseSource + ?Sized>(
        &self,
        model: &Model,
        poses: &P,
        t: f64,
        drives: &[DriveState],
        angles: &[f64],
        rows: &mut Vec<Row>,
    ) {
        rows.resize(self.len(), Row::default());
        for (k, j) in model.joints.iter().enumerate() {
            let o = self.offsets[k];
            Self::eval_joint(model, k, poses, t, drives, &mut rows[o..o + j.n_rows()]);
        }
        for k in 0..model.couplers.len() {
            rows[self.coupler_rows[k]] = Self::eval_coupler(model, k, poses, angles);
        }
    }

    /// Force scale of each slot of row `r` for the couplers' power flow `flow`.
    pub fn scale(&self, model: &Model, flow: &[bool], r: usize) -> [f64; 4] {
        match self.info[r].owner {
            Owner::Coupler(k) => model.couplers[k].scales(flow[k]),
            Owner::Joint(_) => [1.0; 4],
        }
    }

    /// Dense Jacobian of the rows `sel` (nsel × 6·bodies); with `flow`, the force Jacobian G.
    pub fn jacobian(
        &self,
        model: &Model,
        rows: &[Row],
        sel: &[usize],
        nbodies: usize,
        flow: Option<&[bool]>,
    ) -> DMatrix<f64> {
        let mut b = DMatrix::zeros(sel.len(), 6 * nbodies);
        for (r, &k) in sel.iter().enumerate() {
            let sc = flow.map_or([1.0; 4], |f| self.scale(model, f, k));
            for s in 0..4 {
                if let Some(body) = self.info[k].bodies[s] {
                    for c in 0..6 {
                        b[(r, 6 * body + c)] += rows[k].d[s][c] * sc[s];
                    }
                }
            }
        }
        b
    }

    /// out += Gᵀ λ over all rows (λ has one entry per row).
    pub fn add_gt_lambda(&self, model: &Model, flow: &[bool], rows: &[Row], lambda: &[f64], out: &mut [f64]) {
        for (k, inf) in self.info.iter().enumerate() {
            let l = lambda[k];
            if l == 0.0 {
                continue;
            }
            let (sc, slots) = match inf.owner {
                Owner::Joint(_) => ([1.0; 4], 2),
                Owner::Coupler(c) => (model.couplers[c].scales(flow[c]), 4),
            };
            for s in 0..slots {
                if let Some(b) = inf.bodies[s] {
                    let f = l * sc[s];
                    let o = &mut out[6 * b..6 * b + 6];
                    for c in 0..6 {
                        o[c] += rows[k].d[s][c] * f;
                    }
                }
            }
        }
    }

    /// The power flow of every coupler after a step: forward when the output receives power
    /// (−λ ċ_out > 0 with the ideal law); kept when the power is zero.
    pub fn update_flow(&self, rows: &[Row], lambda: &[f64], vel: &[f64], flow: &mut [bool]) {
        for (k, &r) in self.coupler_rows.iter().enumerate() {
            let mut cout_rate = 0.0;
            for s in 2..4 {
                if let Some(b) = self.info[r].bodies[s] {
                    for c in 0..6 {
                        cout_rate += rows[r].d[s][c] * vel[6 * b + c];
                    }
                }
            }
            let p_out = -lambda[r] * cout_rate;
            if p_out != 0.0 && p_out.is_finite() {
                flow[k] = p_out > 0.0;
            }
        }
    }
}
