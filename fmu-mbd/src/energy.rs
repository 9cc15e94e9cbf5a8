//! Mechanical energy E = T + V (kinetic; gravity and the elastic potentials of springs,
//! torsion springs, bushings and road contacts), the power P of the non-conservative forces
//! (dampers, constant and external loads, coupler losses, road contacts whose profile moves
//! under the wheel), and the energy-consistent velocity correction of the integrator.
//!
//! Energy-consistent option (`[solver] energy_consistent = true`): generalized-α conserves or
//! dissipates energy only to O(h²), so a damped mechanism's energy oscillates by that much about
//! its decay and single steps can gain energy (the stiff flyball governor, IFToMM A05, gains in
//! about half of its 1 ms steps at any ρ∞). After each step the velocities are scaled,
//! v_{n+1} ← s v_{n+1}, so that the discrete energy balance
//!
//! ```text
//!   E(q_{n+1}, s v_{n+1}) = E(q_n, v_n) + h/2 (P_n + P_{n+1})
//! ```
//!
//! holds (trapezoidal rule for the work of the non-conservative forces; s from s² T = E* − V,
//! iterated three times for P_{n+1}'s dependence on s). With only dissipative non-conservative
//! forces P ≤ 0, so E is non-increasing step by step. Scaling v keeps B v = 0, so the option
//! requires scleronomic constraints (no drivers; checked when the model is read). It is the
//! standard projection onto the energy balance (Hairer, Lubich & Wanner, Geometric Numerical
//! Integration, §IV.4) along the direction of v, the smallest change in the kinetic-energy norm;
//! the relative change of s per step is of the size of the integrator's energy error (1e-8 for
//! A05 at 1 ms), and it changes momenta by the same relative amount.

use nalgebra::Vector3;

use crate::body::{Frame, PoseSource};
use crate::constraint::Constraints;
use crate::force::ExternalLoad;
use crate::joint::Row;
use crate::model::Model;

/// Mechanical energy and its parts [J].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Energy {
    /// Kinetic energy Σ ½ m v² + ½ ωᵀ J ω [J].
    pub kinetic: f64,
    /// Gravitational potential −Σ m g·r [J].
    pub gravity: f64,
    /// Elastic potential of the translational springs (Σ ½ k (L − L0)² + F0 (L − L0), or the
    /// integral of the force table), torsion springs, bushings and road contacts [J].
    pub spring: f64,
}

impl Energy {
    /// Total [J].
    pub fn total(&self) -> f64 {
        self.kinetic + self.gravity + self.spring
    }
}

fn body_vel(vel: &[f64], b: usize) -> (Vector3<f64>, Vector3<f64>) {
    (
        Vector3::new(vel[6 * b], vel[6 * b + 1], vel[6 * b + 2]),
        Vector3::new(vel[6 * b + 3], vel[6 * b + 4], vel[6 * b + 5]),
    )
}

/// The kinetic energy [J].
pub(crate) fn kinetic(model: &Model, vel: &[f64]) -> f64 {
    let mut t = 0.0;
    for (b, body) in model.bodies.iter().enumerate() {
        let (v, w) = body_vel(vel, b);
        t += 0.5 * body.mass * v.norm_squared() + 0.5 * w.dot(&(body.inertia * w));
    }
    t
}

/// Kinetic, gravitational and elastic energy at poses `p`, velocities `vel` (v world, ω body
/// axes), time `t` [s]; `angles` are the unwrapped joint angles [rad].
pub(crate) fn mechanical<P: PoseSource + ?Sized>(model: &Model, p: &P, vel: &[f64], t: f64, angles: &[f64]) -> Energy {
    let frame = |m: usize| Frame::of(&model.markers[m], p);
    let mut gravity = 0.0;
    for (b, body) in model.bodies.iter().enumerate() {
        gravity -= body.mass * model.gravity.dot(&p.pose(b).r);
    }
    let mut spring = 0.0;
    for s in &model.springs {
        spring += s.potential(s.eval(&frame(s.i), &frame(s.j), vel).length);
    }
    for s in &model.torsion_springs {
        let j = &model.joints[s.joint];
        spring += s.potential(s.eval(model, &frame(j.i), &frame(j.j), vel, angles[s.joint]).angle);
    }
    for b in &model.bushings {
        spring += b.potential(&b.eval(&frame(b.i), &frame(b.j), vel));
    }
    for r in &model.roads {
        let ft = frame(r.travel_marker().unwrap_or(r.marker));
        spring += r.potential(&r.eval(&frame(r.marker), &ft, vel, t));
    }
    Energy { kinetic: kinetic(model, vel), gravity, spring }
}

/// Power of the non-conservative applied forces [W]: −c L̇² of the dampers of springs, torsion
/// springs and bushings, F·v + T·ω of constant and external loads, and of road contacts
/// F ż + k δ (h' ṡ − ż) (the rate of their energy not stored in the contact); the constraint
/// forces are workless (scleronomic rows) except for coupler losses, which `coupler_loss` adds.
pub(crate) fn applied_power<P: PoseSource + ?Sized>(
    model: &Model,
    p: &P,
    vel: &[f64],
    t: f64,
    ext: &[ExternalLoad],
    angles: &[f64],
) -> f64 {
    let frame = |m: usize| Frame::of(&model.markers[m], p);
    let mut pw = 0.0;
    for (b, e) in ext.iter().enumerate() {
        let (f, tq) = e.at(t);
        let (v, w) = body_vel(vel, b);
        pw += f.dot(&v) + tq.dot(&(p.rot(b) * w));
    }
    for l in &model.loads {
        let f = frame(l.marker);
        pw += l.force.dot(&f.velocity(vel)) + l.torque.dot(&f.omega(vel));
    }
    for s in &model.springs {
        let ev = s.eval(&frame(s.i), &frame(s.j), vel);
        pw -= s.damping * ev.rate * ev.rate;
    }
    for s in &model.torsion_springs {
        let j = &model.joints[s.joint];
        let ev = s.eval(model, &frame(j.i), &frame(j.j), vel, angles[s.joint]);
        pw -= s.damping * ev.rate * ev.rate;
    }
    for b in &model.bushings {
        let (fi, fj) = (frame(b.i), frame(b.j));
        let ai = fi.axes_w;
        let vrel = ai.transpose() * (fj.velocity(vel) - fi.point_velocity(vel, &fj.p));
        let wrel = ai.transpose() * (fj.omega(vel) - fi.omega(vel));
        pw -= vrel.dot(&b.damping.component_mul(&vrel)) + wrel.dot(&b.torsional_damping.component_mul(&wrel));
    }
    for r in &model.roads {
        let fw = frame(r.marker);
        let ev = r.eval(&fw, &frame(r.travel_marker().unwrap_or(r.marker)), vel, t);
        let zdot = fw.velocity(vel).z;
        pw += ev.force * zdot;
        if r.potential(&ev) > 0.0 {
            pw += r.stiffness * ev.penetration * ev.penetration_rate;
        }
    }
    pw
}

/// Power of the constraint forces of lossy couplers, −λ Σ_s (η_s − 1) d_s·v [W] (≤ 0: the
/// ideal part −λ Σ_s d_s·v is workless).
pub(crate) fn coupler_loss(
    cons: &Constraints,
    model: &Model,
    flow: &[bool],
    rows: &[Row],
    lambda: &[f64],
    vel: &[f64],
) -> f64 {
    let mut pw = 0.0;
    for (k, &r) in cons.coupler_rows.iter().enumerate() {
        let sc = model.couplers[k].scales(flow[k]);
        for s in 0..4 {
            if let Some(b) = cons.info[r].bodies[s] {
                for c in 0..6 {
                    pw -= lambda[r] * (sc[s] - 1.0) * rows[r].d[s][c] * vel[6 * b + c];
                }
            }
        }
    }
    pw
}

/// The energy-consistent correction (see the module header): scales `vel` so that the energy
/// at (`kin`, `vel`, `t`) equals `e0` + h/2 (`p0` + P(vel)), where `power` gives P at a velocity.
/// Leaves `vel` unchanged when the system is at rest or the balance cannot be met by scaling.
#[allow(clippy::too_many_arguments)]
pub(crate) fn balance<P: PoseSource + ?Sized>(
    model: &Model,
    kin: &P,
    vel: &mut [f64],
    t: f64,
    angles: &[f64],
    e0: f64,
    p0: f64,
    h: f64,
    power: &dyn Fn(&[f64]) -> f64,
) {
    let e = mechanical(model, kin, vel, t, angles);
    let potential = e.gravity + e.spring;
    if e.kinetic.is_nan() || e.kinetic <= 0.0 {
        return;
    }
    let base = vel.to_vec();
    let mut s = 1.0;
    for _ in 0..3 {
        let scaled: Vec<f64> = base.iter().map(|v| v * s).collect();
        let target = e0 + 0.5 * h * (p0 + power(&scaled));
        let t_need = target - potential;
        if t_need.is_nan() || t_need < 0.0 {
            return;
        }
        s = (t_need / e.kinetic).sqrt();
    }
    for (v, b) in vel.iter_mut().zip(&base) {
        *v = b * s;
    }
}
