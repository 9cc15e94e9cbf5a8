//! The executor: the stages of a run — initialization, the fixed-step loop with recording,
//! termination — around any [`Algorithm`].
//!
//! Communication points are `t_k = start + k·h` (computed, not accumulated, as `k / N` when
//! `h = 1/N` for a whole N, which rounds best); when `stop − start`
//! is not a whole number of steps the last step is shortened, which needs every FMU to declare
//! `canHandleVariableCommunicationStepSize`.

use crate::fmu::Fmu;
use crate::results::Run;
use crate::system::System;

use super::algorithm::Algorithm;
use super::world::World;
use super::MasterError;

/// The time grid of a run.
#[derive(Clone, Debug, PartialEq)]
pub struct Plan {
    /// Start time \[s\].
    pub start: f64,
    /// Stop time \[s\].
    pub stop: f64,
    /// Communication step \[s\].
    pub step: f64,
    /// Tolerance for fmi2SetupExperiment.
    pub tolerance: Option<f64>,
    /// Number of communication steps.
    pub steps: usize,
    /// Whether the last step is shorter than `step`.
    pub short_last: bool,
    /// Record every this many steps (and always after the last).
    pub record_every: usize,
}

/// Relative tolerance for "a whole number of steps".
const WHOLE: f64 = 1e-9;

impl Plan {
    /// A plan from start, stop, step and recording interval \[s\].
    pub fn new(start: f64, stop: f64, step: f64, interval: Option<f64>) -> Result<Self, MasterError> {
        if step.is_nan() || step <= 0.0 || !step.is_finite() || !start.is_finite() || !stop.is_finite() || stop < start {
            return Err(MasterError::Plan(format!(
                "cannot step from {start} s to {stop} s with step {step} s"
            )));
        }
        let ratio = (stop - start) / step;
        let whole = ratio.round();
        let (steps, short_last) = if (ratio - whole).abs() <= WHOLE * ratio.max(1.0) {
            (whole as usize, false)
        } else {
            (ratio.floor() as usize + 1, true)
        };
        let record_every = match interval {
            None => 1,
            Some(i) => {
                let r = i / step;
                if i.is_nan() || r.round() < 1.0 || (r - r.round()).abs() > WHOLE * r.max(1.0) {
                    return Err(MasterError::Plan(format!(
                        "the output interval {i} s is not a whole multiple of the step {step} s"
                    )));
                }
                r.round() as usize
            }
        };
        Ok(Self {
            start,
            stop,
            step,
            tolerance: None,
            steps,
            short_last,
            record_every,
        })
    }

    /// The plan of a system's experiment, checked against its FMUs' capabilities.
    pub fn of(system: &System, fmus: &[Fmu]) -> Result<Self, MasterError> {
        let e = &system.experiment;
        let mut plan = Self::new(e.start, e.stop, e.step, system.output.interval)?;
        plan.tolerance = e.tolerance;
        if plan.short_last {
            for (c, f) in system.components.iter().zip(fmus) {
                if !f.model_description().cs().can_handle_variable_communication_step_size {
                    return Err(MasterError::Plan(format!(
                        "stop − start = {} s is not a whole number of steps of {} s, and component '{}' cannot take a shorter last step (canHandleVariableCommunicationStepSize=\"false\")",
                        e.stop - e.start,
                        e.step,
                        c.name
                    )));
                }
            }
        }
        Ok(plan)
    }

    /// The communication point `t_k` \[s\] (`t_steps` is the stop time).
    pub fn time(&self, k: usize) -> f64 {
        if k >= self.steps {
            self.stop
        } else {
            // With h = 1/N for a whole N (1e-3, 0.25, 0.1, …), k/N is the double nearest to the
            // exact k·h (0.009, not 9 × 0.001 = 0.009000000000000001).
            let per_second = 1.0 / self.step;
            let whole = per_second.round();
            let k = k as f64;
            if whole >= 1.0 && (per_second - whole).abs() <= WHOLE * whole {
                self.start + k / whole
            } else {
                self.start + k * self.step
            }
        }
    }
}

/// The initialization stage: parameters, fmi2SetupExperiment, fmi2EnterInitializationMode, one
/// propagation of outputs to inputs in `order`, fmi2ExitInitializationMode, and a reading of
/// every observed value at the start time.
pub fn initialize(world: &mut World, plan: &Plan, order: &[usize]) -> Result<(), MasterError> {
    let n = world.members.len();
    for m in 0..n {
        let member = &mut world.members[m];
        let params: Vec<(String, f64)> = member.parameters.iter().map(|(k, v)| (k.clone(), *v)).collect();
        for (name, value) in params {
            member.slave.set(&name, value).map_err(|source| MasterError::Component {
                component: member.name.clone(),
                source,
            })?;
        }
    }
    for member in &mut world.members {
        let r = member
            .slave
            .setup_experiment(plan.tolerance, plan.start, Some(plan.stop))
            .and_then(|()| member.slave.enter_initialization_mode());
        r.map_err(|source| MasterError::Component {
            component: member.name.clone(),
            source,
        })?;
    }
    for &m in order {
        world.observe(m)?;
        for target in 0..n {
            if world.feeds(target, m) {
                world.set_inputs(target, Some(m))?;
            }
        }
    }
    for member in &mut world.members {
        member.slave.exit_initialization_mode().map_err(|source| MasterError::Component {
            component: member.name.clone(),
            source,
        })?;
    }
    for m in 0..n {
        world.observe(m)?;
    }
    Ok(())
}

/// Runs `algorithm` on an instantiated world along `plan`, recording into `run` (rows, times,
/// steps). Stops at the first error, leaving in `run` what was recorded until then.
pub fn execute(world: &mut World, algorithm: &mut dyn Algorithm, plan: &Plan, run: &mut Run) -> Result<(), MasterError> {
    let order = algorithm.order(world);
    initialize(world, plan, &order)?;
    run.times.push(plan.start);
    run.rows.push(world.sample());
    if let Err(e) = algorithm.init(world) {
        let _ = algorithm.finish(world);
        return Err(e);
    }
    for k in 0..plan.steps {
        let t = plan.time(k);
        let h = if k + 1 == plan.steps && plan.short_last {
            plan.stop - t
        } else {
            plan.step
        };
        if let Err(e) = algorithm.step(world, t, h) {
            let _ = algorithm.finish(world);
            return Err(e);
        }
        run.steps = k + 1;
        if (k + 1) % plan.record_every == 0 || k + 1 == plan.steps {
            run.times.push(plan.time(k + 1));
            run.rows.push(world.sample());
        }
    }
    algorithm.finish(world)?;
    for member in &mut world.members {
        member.slave.terminate().map_err(|source| MasterError::Component {
            component: member.name.clone(),
            source,
        })?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn whole_and_short_plans() {
        let p = Plan::new(0.0, 0.5, 1e-3, None).unwrap();
        assert_eq!((p.steps, p.short_last), (500, false));
        assert_eq!(p.time(500), 0.5);
        let p = Plan::new(0.0, 0.3, 0.1, Some(0.2)).unwrap();
        assert_eq!((p.steps, p.short_last, p.record_every), (3, false, 2));
        let p = Plan::new(0.0, 0.25, 0.1, None).unwrap();
        assert_eq!((p.steps, p.short_last), (3, true));
        assert!(Plan::new(0.0, 1.0, 0.1, Some(0.15)).is_err());
        assert!(Plan::new(0.0, 1.0, 0.0, None).is_err());
        let p = Plan::new(0.0, 0.0, 0.1, None).unwrap();
        assert_eq!(p.steps, 0);
        let p = Plan::new(0.0, 0.5, 1e-3, None).unwrap();
        assert_eq!((p.time(9), p.time(123)), (0.009, 0.123));
        let p = Plan::new(0.0, 1.0, 0.3, None).unwrap();
        assert_eq!((p.steps, p.time(2), p.time(4)), (4, 0.6, 1.0));
    }
}
