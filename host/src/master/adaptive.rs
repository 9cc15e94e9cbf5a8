//! Adaptive communication step: any [`Algorithm`] wrapped with an interface error estimate,
//! step rejection through FMU state, and a PI step-size controller.
//!
//! Each attempt from t over h:
//! 1. save every member's FMU state (fmi2GetFMUstate; only with `rollback`);
//! 2. run the inner algorithm's step;
//! 3. estimate the interface error ([`World::interface_error`]): for every connected output the
//!    difference between its actual end-of-step value and the value the extrapolation predicts
//!    from the exchanged history (constant: y(t); linear: the line through y(t_prev), y(t)),
//!    over `absolute_tolerance + tolerance·|y|`; the largest, err. It is of order q in h
//!    (q = 1 constant, 2 linear). For Jacobi it is exactly the input defect the receivers
//!    suffered at the step's end; for Gauss–Seidel and iterative coupling it bounds it.
//! 4. err ≤ 1 (and, for an iterative inner algorithm, converged): accept. Otherwise, with
//!    rollback and h above `min_step`, restore the states and retry with
//!    h·max(0.2, safety·err^(−1/q)) (h/2 after an fmi2Discard or a failed iteration). At the
//!    minimum step, or without rollback, the step is accepted and counted as forced; so is a
//!    retry whose error did not fall below 0.9 times the rejected attempt's: that part of the
//!    estimate does not come from this step (a defect of earlier steps seen through an output
//!    fed through from an input), and shrinking the step cannot remove it.
//!
//! After an accepted step the next one is the PI controller's (Gustafsson 1991, in the form of
//! Hairer–Wanner II §IV.2): h_next = h·clamp((safety/err)^(0.3/q)·(err_prev/err)^(0.4/q), 0.2,
//! 5), not growing right after a rejection, then bounded to [min_step, max_step]; in a steady
//! state err settles at `safety`. err is floored at 1e-10 so a step with no interface change
//! grows by the full factor 5.
//!
//! `estimate_from` restricts step 3 to the outputs it names: on a DEM–MBD interface the
//! DEM's step-averaged contact force jumps from step to step with the particle contacts
//! whatever the step, so an estimate on it rejects steps that no smaller step would make
//! smoother; the MBD's pose and velocity, which integrate that force, carry the coupling error
//! without the noise.
//!
//! An fmi2Discard from a member's DoStep (the FMU could not complete the step) is answered the
//! same way: roll back and halve the step.

use crate::fmu::FmuError;
use fmu_core::types::fmi2Status;

use super::algorithm::{Algorithm, Needs, Step};
use super::extrapolation::Extrapolation;
use super::world::World;
use super::MasterError;

/// The controller's settings (`[experiment.adaptive]`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AdaptiveSettings {
    /// Relative tolerance of the interface error.
    pub tolerance: f64,
    /// Absolute tolerance \[output units\].
    pub absolute_tolerance: f64,
    /// Smallest step \[s\].
    pub min_step: f64,
    /// Largest step \[s\].
    pub max_step: f64,
    /// Safety factor of the controller, in (0, 1].
    pub safety: f64,
    /// Reject and retry through FMU state; `false`: only adapt the next step (no
    /// canGetAndSetFMUstate needed).
    pub rollback: bool,
}

impl AdaptiveSettings {
    /// Smallest factor a step may shrink by at once.
    pub const FAC_MIN: f64 = 0.2;
    /// Largest factor a step may grow by at once.
    pub const FAC_MAX: f64 = 5.0;
    /// PI controller's integral gain numerator (k_I = 0.3/q).
    pub const K_I: f64 = 0.3;
    /// PI controller's proportional gain numerator (k_P = 0.4/q).
    pub const K_P: f64 = 0.4;
    /// A retry whose error is not below this fraction of the rejected one's is accepted.
    pub const NO_PROGRESS: f64 = 0.9;

    /// Checks the settings.
    pub fn check(&self) -> Result<(), String> {
        let ok = self.tolerance > 0.0
            && self.absolute_tolerance >= 0.0
            && self.min_step > 0.0
            && self.max_step >= self.min_step
            && self.max_step.is_finite()
            && self.safety > 0.0
            && self.safety <= 1.0;
        if ok {
            Ok(())
        } else {
            Err(format!(
                "adaptive step control needs tolerance > 0 (got {}), absolute_tolerance ≥ 0 (got {}), 0 < min_step ≤ max_step < ∞ (got {} and {}) and 0 < safety ≤ 1 (got {})",
                self.tolerance, self.absolute_tolerance, self.min_step, self.max_step, self.safety
            ))
        }
    }
}

/// Which connected outputs the error estimate judges: every one (empty), or those named
/// (`[experiment.adaptive] estimate_from`: `component` for all of its connected outputs,
/// `component.variable` for one).
pub type EstimateFrom = Vec<String>;

/// An algorithm with adaptive communication steps.
pub struct Adaptive {
    inner: Box<dyn Algorithm>,
    /// The controller's settings.
    pub settings: AdaptiveSettings,
    /// The extrapolation the error estimate predicts with (that of the inner algorithm).
    pub extrapolation: Extrapolation,
    /// The outputs the error estimate judges (empty: every connected output).
    pub estimate_from: EstimateFrom,
    outputs: Option<Vec<(usize, usize)>>,
    err_prev: Option<f64>,
}

fn is_discard(e: &MasterError) -> bool {
    matches!(e, MasterError::Component { source: FmuError::Call(c), .. } if c.status == fmi2Status::fmi2Discard)
}

impl Adaptive {
    /// `inner` with step-size control.
    pub fn new(inner: Box<dyn Algorithm>, settings: AdaptiveSettings, extrapolation: Extrapolation) -> Self {
        Self { inner, settings, extrapolation, estimate_from: Vec::new(), outputs: None, err_prev: None }
    }

    /// The same, judging only the outputs `entries` name (see [`EstimateFrom`]).
    #[must_use]
    pub fn estimating_from(mut self, entries: EstimateFrom) -> Self {
        self.estimate_from = entries;
        self
    }

    fn shrink(&self, h: f64, err: f64, q: u32) -> f64 {
        let s = &self.settings;
        let fac = if err.is_finite() {
            (s.safety * err.powf(-1.0 / f64::from(q))).clamp(AdaptiveSettings::FAC_MIN, 1.0)
        } else {
            AdaptiveSettings::FAC_MIN
        };
        (h * fac).max(s.min_step)
    }

    fn propose(&mut self, h: f64, err: f64, q: u32, after_rejection: bool) -> f64 {
        let s = &self.settings;
        let q = f64::from(q);
        let e = err.max(1e-10);
        let e_prev = self.err_prev.unwrap_or(e).max(1e-10);
        let mut fac = (s.safety / e).powf(AdaptiveSettings::K_I / q) * (e_prev / e).powf(AdaptiveSettings::K_P / q);
        fac = if fac.is_finite() {
            fac.clamp(AdaptiveSettings::FAC_MIN, AdaptiveSettings::FAC_MAX)
        } else {
            AdaptiveSettings::FAC_MIN
        };
        if after_rejection {
            fac = fac.min(1.0);
        }
        self.err_prev = Some(e);
        (h * fac).clamp(s.min_step, s.max_step)
    }

    /// Whether `h` is at the minimum step (with a little slack for rounding).
    fn at_minimum(&self, h: f64) -> bool {
        h <= self.settings.min_step * (1.0 + 1e-9)
    }
}

impl Algorithm for Adaptive {
    fn name(&self) -> String {
        self.inner.name()
    }

    fn order(&self, world: &World) -> Vec<usize> {
        self.inner.order(world)
    }

    fn needs(&self) -> Needs {
        self.inner.needs().and(Needs { rollback: self.settings.rollback, variable_step: true })
    }

    fn init(&mut self, world: &mut World) -> Result<(), MasterError> {
        self.settings.check().map_err(MasterError::Plan)?;
        self.outputs = if self.estimate_from.is_empty() {
            None
        } else {
            Some(world.estimate_outputs(&self.estimate_from).map_err(MasterError::Plan)?)
        };
        self.inner.init(world)
    }

    fn step(&mut self, world: &mut World, t: f64, h: f64) -> Result<Step, MasterError> {
        let mut h = h.clamp(self.settings.min_step.min(h), self.settings.max_step);
        let mut rejected = 0usize;
        let mut iterations = 0usize;
        let mut last_err = f64::INFINITY;
        loop {
            let states = if self.settings.rollback { Some(world.save_states()?) } else { None };
            let attempt = self.inner.step(world, t, h);
            let retry = |this: &Self,
                         world: &mut World,
                         states: Option<Vec<crate::fmu::FmuState>>,
                         new_h: f64|
             -> Result<Option<f64>, MasterError> {
                let Some(states) = states else { return Ok(None) };
                if this.at_minimum(h) {
                    world.free_states(states);
                    return Ok(None);
                }
                let r = world.restore_states(&states);
                world.free_states(states);
                r?;
                Ok(Some(new_h))
            };
            let s = match attempt {
                Err(e) if is_discard(&e) && states.is_some() && !self.at_minimum(h) => {
                    iterations += 1;
                    if let Some(new_h) = retry(self, world, states, (0.5 * h).max(self.settings.min_step))? {
                        rejected += 1;
                        h = new_h;
                        continue;
                    }
                    return Err(e);
                }
                Err(e) => {
                    if let Some(states) = states {
                        world.free_states(states);
                    }
                    return Err(e);
                }
                Ok(s) => s,
            };
            iterations += s.iterations;
            let (err, q) = world.interface_error(
                self.extrapolation,
                self.settings.tolerance,
                self.settings.absolute_tolerance,
                self.outputs.as_deref(),
            );
            let progress = err < AdaptiveSettings::NO_PROGRESS * last_err;
            last_err = err;
            if (err > 1.0 && progress) || !s.converged {
                let new_h = if s.converged { self.shrink(h, err, q) } else { (0.5 * h).max(self.settings.min_step) };
                if let Some(new_h) = retry(self, world, states, new_h)? {
                    rejected += 1;
                    h = new_h;
                    continue;
                }
            } else if let Some(states) = states {
                world.free_states(states);
            }
            let next = self.propose(s.h, err, q, rejected > 0);
            return Ok(Step {
                h: s.h,
                next: Some(next),
                iterations,
                rejected,
                converged: s.converged,
                error: Some(err),
                forced: err > 1.0 || !s.converged,
            });
        }
    }

    fn finish(&mut self, world: &mut World) -> Result<(), MasterError> {
        self.inner.finish(world)
    }
}
