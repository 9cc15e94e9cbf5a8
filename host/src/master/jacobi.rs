//! Jacobi (parallel) coupling: every member steps from `t` with input functions made from what
//! its sources had at `t`; outputs computed during the step reach the other members only at the
//! next step.
//!
//! For a connection y_A → u_B this is u_B(t_k + τ) = y_A(t_k) (constant extrapolation) or
//! y_A(t_k) + τ·(y_A(t_k) − y_A(t_{k−1}))/(t_k − t_{k−1}) (linear, through
//! fmi2SetRealInputDerivatives): B lags A by one step whatever the order. The members are
//! stepped one after another here, but none sees another's new outputs.

use super::algorithm::{Algorithm, Step};
use super::extrapolation::Extrapolation;
use super::world::World;
use super::MasterError;

/// The Jacobi algorithm.
#[derive(Clone, Debug, Default)]
pub struct Jacobi {
    /// How inputs are extrapolated over a step.
    pub extrapolation: Extrapolation,
}

impl Jacobi {
    /// Jacobi with the given extrapolation.
    pub fn new(extrapolation: Extrapolation) -> Self {
        Self { extrapolation }
    }
}

/// One Jacobi pass: all inputs first, from the caches at `t`; then every DoStep.
pub(crate) fn jacobi_pass(world: &mut World, t: f64, h: f64, extrapolation: Extrapolation) -> Result<(), MasterError> {
    let n = world.members.len();
    for m in 0..n {
        world.set_inputs_extrapolated(m, extrapolation)?;
    }
    for m in 0..n {
        world.do_step(m, t, h)?;
    }
    Ok(())
}

impl Algorithm for Jacobi {
    fn name(&self) -> String {
        "jacobi".into()
    }

    fn step(&mut self, world: &mut World, t: f64, h: f64) -> Result<Step, MasterError> {
        jacobi_pass(world, t, h, self.extrapolation)?;
        Ok(Step::taken(h))
    }
}
