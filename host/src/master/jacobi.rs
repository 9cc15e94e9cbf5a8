//! Jacobi (parallel) coupling: every member steps from `t` with the inputs its sources had at
//! `t`; outputs computed during the step reach the other members only at the next step.
//!
//! For a connection y_A → u_B this is u_B(t_k) = y_A(t_k): B lags A by one step whatever the
//! order. The members are stepped one after another here, but none sees another's new outputs.

use super::algorithm::Algorithm;
use super::world::World;
use super::MasterError;

/// The Jacobi algorithm.
#[derive(Clone, Debug, Default)]
pub struct Jacobi;

impl Algorithm for Jacobi {
    fn name(&self) -> String {
        "jacobi".into()
    }

    fn step(&mut self, world: &mut World, t: f64, h: f64) -> Result<(), MasterError> {
        let n = world.members.len();
        // All inputs first, from the caches at t; then every DoStep.
        for m in 0..n {
            world.set_inputs(m, None)?;
        }
        for m in 0..n {
            world.do_step(m, t, h)?;
        }
        Ok(())
    }
}
