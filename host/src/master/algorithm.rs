//! The co-simulation master algorithm as a trait, after argmin's solvers: one required method
//! doing one communication step, and defaulted `init`/`finish`. The executor
//! ([`super::execute`]) owns the loop, the recording, the history of exchanged values and the
//! statistics; an algorithm reports what it did in a [`Step`].
//!
//! Algorithms compose: [`super::Jacobi`] and [`super::GaussSeidel`] are explicit one-pass
//! schemes, [`super::Iterative`] repeats a step with rollback until the interface converges, and
//! [`super::Adaptive`] wraps any of them with step rejection and a PI step-size controller.

use super::world::World;
use super::MasterError;

/// What an algorithm needs from every FMU, checked before the run starts
/// ([`super::require`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Needs {
    /// It saves and restores FMU states (`canGetAndSetFMUstate`): step rejection, iteration.
    pub rollback: bool,
    /// It changes the communication step (`canHandleVariableCommunicationStepSize`).
    pub variable_step: bool,
}

impl Needs {
    /// Both sets of needs.
    #[must_use]
    pub fn and(self, other: Needs) -> Needs {
        Needs { rollback: self.rollback || other.rollback, variable_step: self.variable_step || other.variable_step }
    }
}

/// What one call of [`Algorithm::step`] did.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Step {
    /// The step actually taken \[s\]: the one asked for, or less after rejections.
    pub h: f64,
    /// The step the algorithm proposes next \[s\] (variable-step algorithms).
    pub next: Option<f64>,
    /// Passes over the members (DoStep rounds) that went into the accepted step.
    pub iterations: usize,
    /// Attempts rejected and rolled back before the accepted one.
    pub rejected: usize,
    /// Whether an iterative scheme met its tolerance (true for explicit schemes).
    pub converged: bool,
    /// The normalized interface error estimate of the accepted step (≤ 1 meets the tolerance).
    pub error: Option<f64>,
    /// Accepted although the error estimate exceeded the tolerance (at the minimum step, or
    /// without rollback).
    pub forced: bool,
}

impl Step {
    /// A plain step of `h` \[s\]: one pass, nothing rejected.
    pub fn taken(h: f64) -> Self {
        Self { h, next: None, iterations: 1, rejected: 0, converged: true, error: None, forced: false }
    }
}

/// A co-simulation algorithm.
pub trait Algorithm {
    /// Name recorded in run.json, e.g. `jacobi`.
    fn name(&self) -> String {
        "custom".into()
    }

    /// The order in which members are visited, as member indices (used for the one
    /// output→input propagation during initialization mode, and by Gauss–Seidel for stepping).
    fn order(&self, world: &World) -> Vec<usize> {
        (0..world.members.len()).collect()
    }

    /// What it needs from the FMUs (checked up front, before initialization).
    fn needs(&self) -> Needs {
        Needs::default()
    }

    /// Called once after initialization, before the first step.
    fn init(&mut self, world: &mut World) -> Result<(), MasterError> {
        let _ = world;
        Ok(())
    }

    /// Advances every member from `t` by at most `h` \[s\] and says by how much. On return each
    /// member's observed values are those at the new time (use [`World::do_step`], which reads
    /// them right after the step); the executor then commits them ([`World::commit`]).
    fn step(&mut self, world: &mut World, t: f64, h: f64) -> Result<Step, MasterError>;

    /// Called once after the last step (also after a failed one).
    fn finish(&mut self, world: &mut World) -> Result<(), MasterError> {
        let _ = world;
        Ok(())
    }
}
