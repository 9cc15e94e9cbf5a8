//! Gauss–Seidel (serial) coupling: members step one after another in a fixed order, each from
//! `t` with the newest outputs of the others — those of members earlier in the order are
//! already at `t + h`.
//!
//! For the order [A, B] and connections y_A → u_B, y_B → u_A: A steps with u_A = y_B(t_k), then
//! B steps with u_B = y_A(t_{k+1}). The usual DEM–MBD choice is MBD first (motion), then DEM
//! with the new motion, whose loads the MBD gets at the next step.

use super::algorithm::Algorithm;
use super::world::World;
use super::MasterError;

/// The Gauss–Seidel algorithm; `order` lists member indices (empty: system order).
#[derive(Clone, Debug, Default)]
pub struct GaussSeidel {
    /// Member indices in stepping order.
    pub order: Vec<usize>,
}

impl GaussSeidel {
    /// Gauss–Seidel in the given order of member indices.
    pub fn new(order: Vec<usize>) -> Self {
        Self { order }
    }
}

impl Algorithm for GaussSeidel {
    fn name(&self) -> String {
        "gauss-seidel".into()
    }

    fn order(&self, world: &World) -> Vec<usize> {
        if self.order.is_empty() {
            (0..world.members.len()).collect()
        } else {
            self.order.clone()
        }
    }

    fn init(&mut self, world: &mut World) -> Result<(), MasterError> {
        let mut seen = vec![false; world.members.len()];
        for &m in &self.order {
            if m >= seen.len() || std::mem::replace(&mut seen[m], true) {
                return Err(MasterError::Plan(format!(
                    "Gauss–Seidel order {:?} is not a permutation of the {} components",
                    self.order,
                    seen.len()
                )));
            }
        }
        if !self.order.is_empty() && seen.iter().any(|s| !s) {
            return Err(MasterError::Plan(format!(
                "Gauss–Seidel order {:?} does not list every one of the {} components",
                self.order,
                seen.len()
            )));
        }
        self.order = self.order(world);
        Ok(())
    }

    fn step(&mut self, world: &mut World, t: f64, h: f64) -> Result<(), MasterError> {
        for &m in &self.order {
            world.set_inputs(m, None)?;
            world.do_step(m, t, h)?;
        }
        Ok(())
    }
}
