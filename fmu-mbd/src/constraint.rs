//! The constraint set of a model: the rows of every joint and driver stacked in model order,
//! the driver targets s(t), the Jacobian B = ∂Φ/∂q in tangent coordinates (per body: 3
//! translations world, 3 rotations body axes), and the constraint forces Bᵀλ.

use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};

use crate::body::{Frame, Pose};
use crate::joint::Row;
use crate::model::Model;

/// Reference point of a driver's motion: s(t) = s_ref + speed · (G(t) − G(t_ref)), where G is
/// the integral of the ramp profile; re-based when the speed is changed during a run so the
/// prescribed coordinate stays continuous.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct DriveState {
    /// Joint coordinate at `t_ref` [m or rad].
    pub s_ref: f64,
    /// Reference time [s].
    pub t_ref: f64,
}

/// Description of one constraint row.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct RowInfo {
    pub joint: usize,
    pub bi: Option<usize>,
    pub bj: Option<usize>,
    pub label: String,
}

/// Row layout of a model's constraints.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Constraints {
    pub info: Vec<RowInfo>,
    pub offsets: Vec<usize>,
}

impl Constraints {
    pub fn new(model: &Model) -> Self {
        let mut info = Vec::new();
        let mut offsets = Vec::new();
        for (k, j) in model.joints.iter().enumerate() {
            offsets.push(info.len());
            let bi = model.markers[j.i].body.index();
            let bj = model.markers[j.j].body.index();
            for l in j.kind.row_labels() {
                info.push(RowInfo { joint: k, bi, bj, label: format!("joint '{}': {l}", j.name) });
            }
            if j.driver.is_some() {
                info.push(RowInfo { joint: k, bi, bj, label: format!("joint '{}': driver", j.name) });
            }
        }
        Self { info, offsets }
    }

    pub fn len(&self) -> usize {
        self.info.len()
    }

    /// The driver target (s, ṡ) of joint `k` at time `t`.
    pub fn target(model: &Model, k: usize, drives: &[DriveState], t: f64) -> Option<(f64, f64)> {
        model.joints[k].driver.as_ref().map(|d| {
            let (g, r, _) = d.profile(t);
            let (g0, _, _) = d.profile(drives[k].t_ref);
            (drives[k].s_ref + d.speed * (g - g0), d.speed * r)
        })
    }

    /// Evaluates every row at `poses` and time `t` into `rows` (resized).
    pub fn eval(&self, model: &Model, poses: &[Pose], t: f64, drives: &[DriveState], rows: &mut Vec<Row>) {
        rows.resize(self.len(), Row::default());
        for (k, j) in model.joints.iter().enumerate() {
            let fi = Frame::of(&model.markers[j.i], poses);
            let fj = Frame::of(&model.markers[j.j], poses);
            let o = self.offsets[k];
            j.eval(&fi, &fj, Self::target(model, k, drives, t), &mut rows[o..o + j.n_rows()]);
        }
    }

    /// Dense Jacobian of the rows `sel` (nsel × 6·bodies).
    pub fn jacobian(&self, rows: &[Row], sel: &[usize], nbodies: usize) -> DMatrix<f64> {
        let mut b = DMatrix::zeros(sel.len(), 6 * nbodies);
        for (r, &k) in sel.iter().enumerate() {
            let inf = &self.info[k];
            if let Some(bi) = inf.bi {
                for c in 0..6 {
                    b[(r, 6 * bi + c)] += rows[k].di[c];
                }
            }
            if let Some(bj) = inf.bj {
                for c in 0..6 {
                    b[(r, 6 * bj + c)] += rows[k].dj[c];
                }
            }
        }
        b
    }

    /// out += Bᵀ λ over all rows (λ has one entry per row).
    pub fn add_bt_lambda(&self, rows: &[Row], lambda: &[f64], out: &mut [f64]) {
        for (k, inf) in self.info.iter().enumerate() {
            let l = lambda[k];
            if l == 0.0 {
                continue;
            }
            if let Some(bi) = inf.bi {
                for c in 0..6 {
                    out[6 * bi + c] += rows[k].di[c] * l;
                }
            }
            if let Some(bj) = inf.bj {
                for c in 0..6 {
                    out[6 * bj + c] += rows[k].dj[c] * l;
                }
            }
        }
    }
}
