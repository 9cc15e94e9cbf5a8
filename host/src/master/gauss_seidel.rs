//! Gauss–Seidel (serial) coupling: members step one after another in a fixed order, each from
//! `t` with the newest outputs of the others — those of members earlier in the order are
//! already at `t + h`.
//!
//! For the order [A, B] and connections y_A → u_B, y_B → u_A: A steps with u_A = y_B(t_k), then
//! B steps with u_B = y_A(t_{k+1}). The usual DEM–MBD choice is MBD first (motion), then DEM
//! with the new motion, whose loads the MBD gets at the next step.
//!
//! With linear extrapolation ([`Extrapolation::Linear`]) A extrapolates y_B along its last two
//! values, and B follows the line through y_A(t_k) and y_A(t_{k+1}) (an interpolation).

use super::algorithm::{Algorithm, Step};
use super::extrapolation::Extrapolation;
use super::world::World;
use super::MasterError;

/// The Gauss–Seidel algorithm; `order` lists member indices (empty: system order).
#[derive(Clone, Debug, Default)]
pub struct GaussSeidel {
    /// Member indices in stepping order.
    pub order: Vec<usize>,
    /// How inputs are extrapolated over a step.
    pub extrapolation: Extrapolation,
}

impl GaussSeidel {
    /// Gauss–Seidel in the given order of member indices, inputs held constant.
    pub fn new(order: Vec<usize>) -> Self {
        Self { order, extrapolation: Extrapolation::Constant }
    }

    /// The same with the given extrapolation.
    #[must_use]
    pub fn with_extrapolation(mut self, extrapolation: Extrapolation) -> Self {
        self.extrapolation = extrapolation;
        self
    }
}

/// Checks that `order` is empty or a permutation of the `n` members.
pub(crate) fn check_order(order: &[usize], n: usize, what: &str) -> Result<(), MasterError> {
    let mut seen = vec![false; n];
    for &m in order {
        if m >= seen.len() || std::mem::replace(&mut seen[m], true) {
            return Err(MasterError::Plan(format!(
                "{what} order {order:?} is not a permutation of the {n} components"
            )));
        }
    }
    if !order.is_empty() && seen.iter().any(|s| !s) {
        return Err(MasterError::Plan(format!("{what} order {order:?} does not list every one of the {n} components")));
    }
    Ok(())
}

/// One Gauss–Seidel pass in `order`.
pub(crate) fn gauss_seidel_pass(
    world: &mut World,
    order: &[usize],
    t: f64,
    h: f64,
    extrapolation: Extrapolation,
) -> Result<(), MasterError> {
    for &m in order {
        world.set_inputs_extrapolated(m, extrapolation)?;
        world.do_step(m, t, h)?;
    }
    Ok(())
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
        check_order(&self.order, world.members.len(), "Gauss–Seidel")?;
        self.order = self.order(world);
        Ok(())
    }

    fn step(&mut self, world: &mut World, t: f64, h: f64) -> Result<Step, MasterError> {
        gauss_seidel_pass(world, &self.order, t, h, self.extrapolation)?;
        Ok(Step::taken(h))
    }
}
