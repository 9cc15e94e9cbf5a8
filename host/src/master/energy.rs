//! The energy residual of a force–velocity connection pair (a power bond), a coupling-quality
//! figure after Sadjina et al., "Energy conservation in power-bond co-simulation" (2017).
//!
//! Member P outputs a force F (on a body of member Q) and receives Q's velocity v; member Q
//! outputs v and receives F. Both see the power F·v flowing into Q's body, each from its own
//! interface values:
//!
//! ```text
//!   received (by Q) = Σ_steps h/2 · [ F_in(t)·v(t)     + F_in(t+h)·v(t+h)    ]
//!   sent     (by P) = Σ_steps h/2 · [ F(t)·v_in(t)     + F(t+h)·v_in(t+h)    ]
//! ```
//!
//! where F_in, v_in are the input functions the master set on Q and P for the step (their
//! value at t, and at t + h through the derivative if one was set) and F, v the outputs at the
//! step's ends (trapezoidal rule). A monolithic solution has received = sent; the difference
//! `residual = received − sent` is energy the coupling created (> 0) or destroyed (< 0). It goes
//! to zero with the step for a consistent scheme; its size relative to the energy that crossed
//! the interface, `transferred = ∫|F_in·v| dt`, is the figure reported.
//!
//! A force that is an average over the step it ends — the DEM's contact force and torque of a
//! `[[coupling]]` (DESIGN.md) — is not a point value: the work it did on the velocity the
//! force side was given is F(t+h)·∫v_in dt, so for such a bond
//!
//! ```text
//!   sent (by P) = Σ_steps h · F(t+h) · ½ [ v_in(t) + v_in(t+h) ]
//! ```
//!
//! (the trapezoid between two successive averages would charge the force side with the noise
//! of its step-to-step changes). The received side is unchanged: it is what the master set.
//!
//! Bonds come from every `[[coupling]]` (force·vel and torque·omega per axis, averaged) and
//! every `[[power_bond]]` of the system file (point values).

use super::world::Member;

/// One power bond and its integrated energies.
#[derive(Clone, Debug, PartialEq)]
pub struct Bond {
    /// The force output, `component.variable`.
    pub force: String,
    /// The velocity output, `component.variable`.
    pub velocity: String,
    /// Force source (member, slot).
    f_src: (usize, usize),
    /// Force receiver (member, feed index).
    f_feed: (usize, usize),
    /// Velocity source (member, slot).
    v_src: (usize, usize),
    /// Velocity receiver (member, feed index).
    v_feed: (usize, usize),
    /// Energy received by the velocity side \[J\].
    pub received: f64,
    /// Energy sent by the force side \[J\].
    pub sent: f64,
    /// ∫|F_in·v| dt \[J\].
    pub transferred: f64,
    /// The force is an average over the step it ends (a coupling's load), not a point value.
    pub averaged: bool,
}

impl Bond {
    pub(crate) fn new(
        label: (String, String),
        f_src: (usize, usize),
        f_feed: (usize, usize),
        v_src: (usize, usize),
        v_feed: (usize, usize),
        averaged: bool,
    ) -> Self {
        Self {
            force: label.0,
            velocity: label.1,
            f_src,
            f_feed,
            v_src,
            v_feed,
            received: 0.0,
            sent: 0.0,
            transferred: 0.0,
            averaged,
        }
    }

    /// Adds the step every member has just taken (before it is committed).
    pub(crate) fn accumulate(&mut self, members: &[Member]) {
        let q = &members[self.v_src.0];
        let p = &members[self.f_src.0];
        let Some(h) = q.advanced.filter(|h| *h > 0.0) else {
            return;
        };
        let f_in = &q.feeds[self.f_feed.1];
        let (f_in0, f_in1) = (f_in.value, f_in.value + f_in.derivative * h);
        let (v0, v1) = (q.start[self.v_src.1], q.values[self.v_src.1]);
        let v_in = &p.feeds[self.v_feed.1];
        let (v_in0, v_in1) = (v_in.value, v_in.value + v_in.derivative * h);
        let (f0, f1) = (p.start[self.f_src.1], p.values[self.f_src.1]);
        self.received += 0.5 * h * (f_in0 * v0 + f_in1 * v1);
        self.sent += if self.averaged { h * f1 * 0.5 * (v_in0 + v_in1) } else { 0.5 * h * (f0 * v_in0 + f1 * v_in1) };
        self.transferred += 0.5 * h * ((f_in0 * v0).abs() + (f_in1 * v1).abs());
    }

    /// received − sent \[J\].
    pub fn residual(&self) -> f64 {
        self.received - self.sent
    }
}
