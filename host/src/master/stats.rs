//! The coupling statistics of a run, written into run.json as `coupling`: how the interface was
//! treated (algorithm settings, inputs that fell back to a zero-order hold), what the step
//! control did (accepted and rejected steps, iterations, step sizes, error estimates) and the
//! energy residual of every power bond ([`super::energy`]).

use serde::{Deserialize, Serialize};

use super::algorithm::Step;
use super::world::World;

/// The energy balance of one force–velocity pair over the run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct EnergyResidual {
    /// The force (or torque) output, `component.variable`.
    pub force: String,
    /// The velocity (or angular velocity) output, `component.variable`.
    pub velocity: String,
    /// Energy the velocity side received, ∫F_in·v dt \[J\].
    pub received_j: f64,
    /// Energy the force side sent, ∫F·v_in dt \[J\].
    pub sent_j: f64,
    /// received − sent \[J\]: energy the coupling created (> 0) or destroyed (< 0).
    pub residual_j: f64,
    /// Energy that crossed the interface, ∫|F_in·v| dt \[J\].
    pub transferred_j: f64,
    /// |residual| / transferred (0 when nothing was transferred).
    pub relative: f64,
    /// The force is an average over the step it ends (a coupling's load; sent = h·F·mean v_in).
    #[serde(default)]
    pub averaged: bool,
}

/// How the coupling went.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct CouplingStats {
    /// Input extrapolation: `constant` or `linear`.
    pub extrapolation: String,
    /// `fixed`, `adaptive` (with rollback) or `variable` (adapted without rollback).
    pub step_control: String,
    /// Inputs held constant although the extrapolation is linear (or the scheme iterative),
    /// because their component does not declare canInterpolateInputs; one line per component.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub zero_order_hold_fallbacks: Vec<String>,
    /// Accepted communication steps.
    pub accepted_steps: usize,
    /// Attempts rejected and rolled back.
    pub rejected_steps: usize,
    /// Passes over the members (DoStep rounds), rejected attempts included.
    pub iterations: usize,
    /// The most passes one accepted step took.
    pub max_iterations_per_step: usize,
    /// Steps an iterative scheme accepted without meeting its tolerance.
    pub unconverged_steps: usize,
    /// Steps accepted with an error estimate above 1 (at the minimum step, or without rollback).
    pub forced_steps: usize,
    /// Smallest accepted step \[s\].
    pub min_step_s: f64,
    /// Largest accepted step \[s\].
    pub max_step_s: f64,
    /// Mean accepted step \[s\].
    pub mean_step_s: f64,
    /// Largest normalized interface error estimate of an accepted step (adaptive only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_error_estimate: Option<f64>,
    /// The energy residual of every power bond.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub energy: Vec<EnergyResidual>,
    /// Σ|residual| / Σ transferred over all bonds: the coupling-quality figure (0 is perfect).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub energy_residual_relative: Option<f64>,
}

impl CouplingStats {
    /// Empty statistics for the given settings.
    pub fn new(extrapolation: &str, step_control: &str) -> Self {
        Self { extrapolation: extrapolation.to_owned(), step_control: step_control.to_owned(), ..Self::default() }
    }

    /// Adds an accepted step.
    pub fn record(&mut self, s: &Step) {
        let total = self.mean_step_s * self.accepted_steps as f64 + s.h;
        self.accepted_steps += 1;
        self.mean_step_s = total / self.accepted_steps as f64;
        self.rejected_steps += s.rejected;
        self.iterations += s.iterations;
        self.max_iterations_per_step = self.max_iterations_per_step.max(s.iterations);
        self.unconverged_steps += usize::from(!s.converged);
        self.forced_steps += usize::from(s.forced);
        self.min_step_s = if self.accepted_steps == 1 { s.h } else { self.min_step_s.min(s.h) };
        self.max_step_s = self.max_step_s.max(s.h);
        if let Some(e) = s.error {
            self.max_error_estimate = Some(self.max_error_estimate.map_or(e, |m| m.max(e)));
        }
    }

    /// Copies the energy balances from the world's bonds.
    pub fn energies(&mut self, world: &World) {
        self.energy = world
            .bonds()
            .iter()
            .map(|b| {
                let residual = b.residual();
                EnergyResidual {
                    force: b.force.clone(),
                    velocity: b.velocity.clone(),
                    received_j: b.received,
                    sent_j: b.sent,
                    residual_j: residual,
                    transferred_j: b.transferred,
                    relative: if b.transferred > 0.0 { residual.abs() / b.transferred } else { 0.0 },
                    averaged: b.averaged,
                }
            })
            .collect();
        let transferred: f64 = self.energy.iter().map(|e| e.transferred_j).sum();
        let residual: f64 = self.energy.iter().map(|e| e.residual_j.abs()).sum();
        self.energy_residual_relative =
            (!self.energy.is_empty()).then(|| if transferred > 0.0 { residual / transferred } else { 0.0 });
    }
}
