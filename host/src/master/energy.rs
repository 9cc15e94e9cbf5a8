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

/// The interface values at the two ends (t, t + h) of one step of a bond.
#[derive(Clone, Copy, Debug)]
struct StepEnds {
    /// Force input the master set on the velocity side \[N\] (or torque \[N·m\]).
    f_in: (f64, f64),
    /// Velocity output of the velocity side \[m/s\] (or \[rad/s\]).
    v: (f64, f64),
    /// Velocity input the master set on the force side.
    v_in: (f64, f64),
    /// Force output of the force side (for an averaged bond only the end value counts).
    f: (f64, f64),
}

impl StepEnds {
    /// (received, sent, transferred) over a step of `h` \[s\], by the module's formulas \[J\].
    fn energies(&self, h: f64, averaged: bool) -> (f64, f64, f64) {
        let received = 0.5 * h * (self.f_in.0 * self.v.0 + self.f_in.1 * self.v.1);
        let sent = if averaged {
            h * self.f.1 * 0.5 * (self.v_in.0 + self.v_in.1)
        } else {
            0.5 * h * (self.f.0 * self.v_in.0 + self.f.1 * self.v_in.1)
        };
        let transferred = 0.5 * h * ((self.f_in.0 * self.v.0).abs() + (self.f_in.1 * self.v.1).abs());
        (received, sent, transferred)
    }
}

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
        let v_in = &p.feeds[self.v_feed.1];
        let ends = StepEnds {
            f_in: (f_in.value, f_in.value + f_in.derivative * h),
            v: (q.start[self.v_src.1], q.values[self.v_src.1]),
            v_in: (v_in.value, v_in.value + v_in.derivative * h),
            f: (p.start[self.f_src.1], p.values[self.f_src.1]),
        };
        let (received, sent, transferred) = ends.energies(h, self.averaged);
        self.received += received;
        self.sent += sent;
        self.transferred += transferred;
    }

    /// received − sent \[J\].
    pub fn residual(&self) -> f64 {
        self.received - self.sent
    }
}

#[cfg(test)]
mod tests {
    use super::StepEnds;

    /// A force that is the exact mean of F(t) = a + b t over the step, acting on a velocity that
    /// is linear in time, v(t) = c + d t: the averaged formula gives h·F̄·v̄, which is the exact
    /// work ∫F v dt less b·d·h³/12 (the covariance of the two linear functions); with constant
    /// force (b = 0) it is exact. Only the step's end value of the force side counts (the
    /// start value `a` is the previous step's average and must not enter).
    #[test]
    fn averaged_bond_charges_the_work_of_the_mean_force() {
        let h = 0.01;
        let (c, d) = (0.3, -2.0);
        let v = |t: f64| c + d * t;
        for (a, b) in [(5.0, 0.0), (5.0, 400.0)] {
            let mean_f = a + b * h / 2.0;
            let exact = a * (c * h + d * h * h / 2.0) + b * (c * h * h / 2.0 + d * h.powi(3) / 3.0);
            let ends = StepEnds { f_in: (mean_f, mean_f), v: (v(0.0), v(h)), v_in: (v(0.0), v(h)), f: (a, mean_f) };
            let (received, sent, _) = ends.energies(h, true);
            let covariance = b * d * h.powi(3) / 12.0;
            assert!((sent - (exact - covariance)).abs() < 1e-15, "sent {sent} vs {}", exact - covariance);
            // Both sides see the same held force and velocity: the bond closes.
            assert!((received - sent).abs() < 1e-15, "residual {}", received - sent);
            if b == 0.0 {
                assert!((sent - exact).abs() < 1e-15);
            }
        }
    }

    /// Point values: the trapezoid of F·v over the step, exact for a product that is linear in
    /// time (constant force, linear velocity), and `transferred` counts |F·v| so that power of
    /// either sign adds up.
    #[test]
    fn point_bond_is_the_trapezoid_of_power() {
        let h = 0.02;
        let ends = StepEnds { f_in: (2.0, 2.0), v: (1.0, -3.0), v_in: (1.0, -3.0), f: (2.0, 2.0) };
        let (received, sent, transferred) = ends.energies(h, false);
        let exact = 2.0 * (1.0 - 3.0) / 2.0 * h;
        assert!((received - exact).abs() < 1e-15 && (sent - exact).abs() < 1e-15);
        assert!((transferred - 0.5 * h * (2.0 + 6.0)).abs() < 1e-15);
        // A force side that saw another velocity than the one the body had: a residual equal to
        // the work difference.
        let skewed = StepEnds { v_in: (1.5, -2.5), ..ends };
        let (r, s, _) = skewed.energies(h, false);
        assert!(((r - s) - (-0.5 * h * (2.0 * 0.5 + 2.0 * 0.5))).abs() < 1e-15);
    }
}
