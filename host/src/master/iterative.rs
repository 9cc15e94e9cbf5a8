//! Iterative (implicit) coupling: a fixed-point iteration on the interface over each step, in
//! the manner of waveform relaxation, with rollback through fmi2GetFMUstate/SetFMUstate.
//!
//! 1. Save every member's FMU state at t.
//! 2. Predictor pass: an explicit pass (Gauss–Seidel in `order`, or Jacobi) with the configured
//!    extrapolation; it gives end values y⁽⁰⁾(t+h) of every connected output.
//! 3. Corrector passes i = 1, 2, …: restore the states at t; each input follows the line from
//!    y(t) to the latest iterate y⁽ⁱ⁻¹⁾(t+h) (value y(t), derivative (y⁽ⁱ⁻¹⁾ − y(t))/h through
//!    fmi2SetRealInputDerivatives) — in a Gauss–Seidel sweep the iterate of a source already
//!    stepped in this pass is the fresh one. A receiver without canInterpolateInputs holds the
//!    mean ½(y(t) + y⁽ⁱ⁻¹⁾(t+h)), which has the same impulse over the step. An input fed by a
//!    component listed in `averaged` (one whose outputs are averages over the step they end,
//!    as the DEM's contact force is) holds the iterate's end value y⁽ⁱ⁻¹⁾(t+h): that is the
//!    average over this very step, so the receiver gets the impulse the source delivered and
//!    the converged exchange conserves the interface energy; a line from the previous step's
//!    average would lag it by half a step.
//! 4. Stop when max |y⁽ⁱ⁾ − y⁽ⁱ⁻¹⁾| / (atol + rtol·|y⁽ⁱ⁾|) ≤ 1 over the connected outputs, or
//!    after `max_iterations` passes (the step is then accepted as not converged, and counted).
//!
//! The converged fixed point couples the members through the trapezoidal-like linear
//! interpolation of their outputs over the step: second order in h, without the explicit
//! schemes' delay. Each pass costs one DoStep per member, plus one GetFMUstate per member per
//! step and one SetFMUstate per member per corrector pass.

use super::algorithm::{Algorithm, Needs, Step};
use super::extrapolation::{Extrapolation, InputValue};
use super::gauss_seidel::{check_order, gauss_seidel_pass};
use super::jacobi::jacobi_pass;
use super::world::World;
use super::MasterError;

/// How the members are visited within one pass.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Sweep {
    /// One after another in the order, each with the newest iterate (faster convergence).
    #[default]
    GaussSeidel,
    /// All from the previous iterate.
    Jacobi,
}

/// The iterative algorithm.
#[derive(Clone, Debug)]
pub struct Iterative {
    /// Member indices in stepping order (empty: system order).
    pub order: Vec<usize>,
    /// How members are visited within a pass.
    pub sweep: Sweep,
    /// The predictor's extrapolation.
    pub extrapolation: Extrapolation,
    /// Relative convergence tolerance.
    pub tolerance: f64,
    /// Absolute convergence tolerance \[output units\].
    pub absolute_tolerance: f64,
    /// Largest number of passes per step (predictor included), ≥ 1.
    pub max_iterations: usize,
    /// Components whose outputs are averages over the step they end (the DEM's contact force
    /// and torque): inputs fed from them hold the latest iterate's end value over the step —
    /// the average the source delivered — instead of following a line to it.
    pub averaged: Vec<String>,
}

impl Default for Iterative {
    fn default() -> Self {
        Self {
            order: Vec::new(),
            sweep: Sweep::GaussSeidel,
            extrapolation: Extrapolation::Linear,
            tolerance: 1e-6,
            absolute_tolerance: 1e-6,
            max_iterations: 10,
            averaged: Vec::new(),
        }
    }
}

/// The end values of every member's observed slots.
fn ends(world: &World) -> Vec<Vec<f64>> {
    world.members.iter().map(|m| m.values.clone()).collect()
}

impl Iterative {
    fn pass(&self, world: &mut World, t: f64, h: f64, last: Option<&[Vec<f64>]>) -> Result<(), MasterError> {
        match last {
            None => match self.sweep {
                Sweep::GaussSeidel => gauss_seidel_pass(world, &self.order, t, h, self.extrapolation),
                Sweep::Jacobi => jacobi_pass(world, t, h, self.extrapolation),
            },
            Some(last) => {
                let order: Vec<usize> = match self.sweep {
                    Sweep::GaussSeidel => self.order.clone(),
                    Sweep::Jacobi => (0..world.members.len()).collect(),
                };
                let gs = self.sweep == Sweep::GaussSeidel;
                if !gs {
                    for &m in &order {
                        self.set_corrected(world, m, h, last, false)?;
                    }
                }
                for &m in &order {
                    if gs {
                        self.set_corrected(world, m, h, last, true)?;
                    }
                    world.do_step(m, t, h)?;
                }
                Ok(())
            }
        }
    }

    /// Sets member `m`'s inputs along the line from y(t) to the latest iterate of each source.
    fn set_corrected(
        &self,
        world: &mut World,
        m: usize,
        h: f64,
        last: &[Vec<f64>],
        fresh: bool,
    ) -> Result<(), MasterError> {
        let feeds: Vec<(usize, usize)> = world.members[m].feeds.iter().map(|f| (f.source, f.slot)).collect();
        let averaged: Vec<bool> = feeds.iter().map(|&(s, _)| self.averaged.contains(&world.members[s].name)).collect();
        let ends: Vec<f64> = feeds
            .iter()
            .map(
                |&(s, k)| {
                    if fresh && world.members[s].advanced.is_some() {
                        world.members[s].values[k]
                    } else {
                        last[s][k]
                    }
                },
            )
            .collect();
        let mut k = 0usize;
        world.set_inputs_by(m, None, |view, interpolates| {
            let (end, averaged) = (ends[k], averaged[k]);
            k += 1;
            if averaged {
                InputValue::held(end)
            } else if interpolates {
                InputValue::line(view.start, (end - view.start) / h)
            } else {
                InputValue::held(0.5 * (view.start + end))
            }
        })
    }

    fn change(&self, world: &World, last: &[Vec<f64>]) -> f64 {
        let mut worst = 0.0f64;
        for (m, k) in world.connected_outputs() {
            let now = world.value(m, k);
            let e = (now - last[m][k]).abs() / (self.absolute_tolerance + self.tolerance * now.abs());
            worst = worst.max(if e.is_nan() { f64::INFINITY } else { e });
        }
        worst
    }
}

impl Algorithm for Iterative {
    fn name(&self) -> String {
        "iterative".into()
    }

    fn order(&self, world: &World) -> Vec<usize> {
        if self.order.is_empty() {
            (0..world.members.len()).collect()
        } else {
            self.order.clone()
        }
    }

    fn needs(&self) -> Needs {
        Needs { rollback: self.max_iterations > 1, variable_step: false }
    }

    fn init(&mut self, world: &mut World) -> Result<(), MasterError> {
        check_order(&self.order, world.members.len(), "iterative")?;
        let tolerances_ok = self.tolerance > 0.0 && self.absolute_tolerance >= 0.0;
        if self.max_iterations == 0 || !tolerances_ok {
            return Err(MasterError::Plan(format!(
                "iterative coupling needs max_iterations ≥ 1 (got {}), tolerance > 0 (got {}) and absolute_tolerance ≥ 0 (got {})",
                self.max_iterations, self.tolerance, self.absolute_tolerance
            )));
        }
        self.order = self.order(world);
        if let Some(name) = self.averaged.iter().find(|n| world.index(n).is_none()) {
            return Err(MasterError::Plan(format!("iterative: averaged names no component '{name}'")));
        }
        Ok(())
    }

    fn step(&mut self, world: &mut World, t: f64, h: f64) -> Result<Step, MasterError> {
        if self.max_iterations == 1 {
            // One pass is the explicit predictor alone.
            self.pass(world, t, h, None)?;
            return Ok(Step::taken(h));
        }
        let states = world.save_states()?;
        let result = (|| {
            self.pass(world, t, h, None)?;
            let mut last = ends(world);
            let mut passes = 1;
            loop {
                world.restore_states(&states)?;
                self.pass(world, t, h, Some(&last))?;
                passes += 1;
                let change = self.change(world, &last);
                if change <= 1.0 || passes >= self.max_iterations {
                    return Ok(Step { iterations: passes, converged: change <= 1.0, ..Step::taken(h) });
                }
                last = ends(world);
            }
        })();
        world.free_states(states);
        result
    }
}
