//! The co-simulation master algorithm as a trait, after argmin's solvers: one required method
//! doing one communication step, and defaulted `init`/`finish`. The executor
//! ([`super::execute`]) owns the loop, the recording and the statistics.

use super::world::World;
use super::MasterError;

/// A fixed-step co-simulation algorithm.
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

    /// Called once after initialization, before the first step.
    fn init(&mut self, world: &mut World) -> Result<(), MasterError> {
        let _ = world;
        Ok(())
    }

    /// Advances every member from `t` to `t + h` \[s\]. On return each member's observed values
    /// are those at `t + h` (use [`World::do_step`], which reads them right after the step).
    fn step(&mut self, world: &mut World, t: f64, h: f64) -> Result<(), MasterError>;

    /// Called once after the last step (also after a failed one).
    fn finish(&mut self, world: &mut World) -> Result<(), MasterError> {
        let _ = world;
        Ok(())
    }
}
