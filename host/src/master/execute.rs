//! The executor: the stages of a run — the capability check, initialization, the step loop
//! with recording and statistics, termination — around any [`Algorithm`].
//!
//! Fixed step: communication points are `t_k = start + k·h` (computed, not accumulated, as
//! `k / N` when `h = 1/N` for a whole N, which rounds best); when `stop − start` is not a whole
//! number of steps the last step is shortened, which needs every FMU to declare
//! `canHandleVariableCommunicationStepSize`.
//!
//! Variable step (an algorithm whose [`Needs::variable_step`] is set, e.g. [`super::Adaptive`]):
//! the first step is the plan's; each next one is the algorithm's proposal, cut to end exactly
//! at the stop time and at every multiple of the output interval (a remainder shorter than a
//! millionth of the step is taken along rather than left as a sliver). Rows are recorded after
//! every accepted step, or at the output interval when one is given.

use crate::fmu::Fmu;
use crate::results::Run;
use crate::system::System;

use super::algorithm::{Algorithm, Needs};
use super::observer::StepEvent;
use super::stats::CouplingStats;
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
    /// The output interval \[s\], if one was given (variable steps end on its multiples).
    pub interval: Option<f64>,
}

/// Relative tolerance for "a whole number of steps".
const WHOLE: f64 = 1e-9;

impl Plan {
    /// A plan from start, stop, step and recording interval \[s\].
    pub fn new(start: f64, stop: f64, step: f64, interval: Option<f64>) -> Result<Self, MasterError> {
        if step.is_nan() || step <= 0.0 || !step.is_finite() || !start.is_finite() || !stop.is_finite() || stop < start
        {
            return Err(MasterError::Plan(format!("cannot step from {start} s to {stop} s with step {step} s")));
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
        Ok(Self { start, stop, step, tolerance: None, steps, short_last, record_every, interval })
    }

    /// The plan of a system's experiment, checked against its FMUs' capabilities.
    pub fn of(system: &System, fmus: &[Fmu]) -> Result<Self, MasterError> {
        let e = &system.experiment;
        let mut plan = Self::new(e.start, e.stop, e.step, system.output.interval)?;
        plan.tolerance = e.tolerance;
        if plan.short_last && e.adaptive.is_none() {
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
        world.note(m, "fmi2SetReal (parameters)", None);
        let member = &mut world.members[m];
        let params: Vec<(String, f64)> = member.parameters.iter().map(|(k, v)| (k.clone(), *v)).collect();
        for (name, value) in params {
            member
                .slave
                .set(&name, value)
                .map_err(|source| MasterError::Component { component: member.name.clone(), source })?;
        }
    }
    for m in 0..n {
        world.note(m, "fmi2SetupExperiment / fmi2EnterInitializationMode", Some(plan.start));
        let member = &mut world.members[m];
        let r = member
            .slave
            .setup_experiment(plan.tolerance, plan.start, Some(plan.stop))
            .and_then(|()| member.slave.enter_initialization_mode());
        r.map_err(|source| MasterError::Component { component: member.name.clone(), source })?;
    }
    for &m in order {
        world.note(m, "fmi2GetReal (initialization)", Some(plan.start));
        world.observe(m)?;
        for target in 0..n {
            if world.feeds(target, m) {
                world.set_inputs(target, Some(m))?;
            }
        }
    }
    for m in 0..n {
        world.note(m, "fmi2ExitInitializationMode", Some(plan.start));
        let member = &mut world.members[m];
        member
            .slave
            .exit_initialization_mode()
            .map_err(|source| MasterError::Component { component: member.name.clone(), source })?;
    }
    for m in 0..n {
        world.observe(m)?;
    }
    Ok(())
}

/// Checks what an algorithm needs against the FMUs' capability flags, before anything runs:
/// an FMU without canGetAndSetFMUstate is never asked to roll back, and one without
/// canHandleVariableCommunicationStepSize never gets a variable step. The message names every
/// offending component and what it rules out.
pub fn require<'a>(
    needs: Needs,
    algorithm: &str,
    components: impl IntoIterator<Item = (&'a str, &'a fmu_core::ModelDescription)>,
) -> Result<(), MasterError> {
    let mut problems = Vec::new();
    for (name, md) in components {
        let cs = md.cs();
        let model = &md.model_name;
        if needs.rollback && !cs.can_get_and_set_fmu_state {
            problems.push(format!(
                "component '{name}' (model '{model}') declares canGetAndSetFMUstate=\"false\": it can never be rolled back, which rules out step rejection ([experiment.adaptive] with rollback = true, the default) and iterative coupling (algorithm = \"iterative\"); with it use algorithm = \"jacobi\" or \"gauss-seidel\", at a fixed step or with [experiment.adaptive] rollback = false"
            ));
        }
        if needs.variable_step && !cs.can_handle_variable_communication_step_size {
            problems.push(format!(
                "component '{name}' (model '{model}') declares canHandleVariableCommunicationStepSize=\"false\": it cannot change its communication step, which rules out adaptive step control ([experiment.adaptive], with or without rollback); with it use a fixed step"
            ));
        }
    }
    if problems.is_empty() {
        Ok(())
    } else {
        Err(MasterError::Plan(format!("the algorithm '{algorithm}' cannot run this system: {}", problems.join("; "))))
    }
}

/// Runs `algorithm` on an instantiated world along `plan`, recording into `run` (rows, times,
/// steps, and the coupling statistics in `run.coupling`). Stops at the first error, leaving in
/// `run` what was recorded until then.
pub fn execute(
    world: &mut World,
    algorithm: &mut dyn Algorithm,
    plan: &Plan,
    run: &mut Run,
) -> Result<(), MasterError> {
    let needs = algorithm.needs();
    require(needs, &algorithm.name(), world.members.iter().map(|m| (m.name.as_str(), m.slave.model_description())))?;
    let order = algorithm.order(world);
    initialize(world, plan, &order)?;
    world.begin(plan.start);
    record(world, run, plan.start);
    let mut stats = run
        .coupling
        .take()
        .unwrap_or_else(|| CouplingStats::new("constant", if needs.variable_step { "variable" } else { "fixed" }));
    let result = match algorithm.init(world) {
        Err(e) => Err(e),
        Ok(()) if needs.variable_step => variable_steps(world, algorithm, plan, run, &mut stats),
        Ok(()) => fixed_steps(world, algorithm, plan, run, &mut stats),
    };
    stats.energies(world);
    run.coupling = Some(stats);
    if let Some(o) = world.observer.as_mut() {
        o.finished();
    }
    if let Err(e) = result {
        let _ = algorithm.finish(world);
        return Err(e);
    }
    algorithm.finish(world)?;
    for m in 0..world.members.len() {
        world.note(m, "fmi2Terminate", Some(world.members[m].time()));
        let member = &mut world.members[m];
        member.slave.terminate().map_err(|source| MasterError::Component { component: member.name.clone(), source })?;
    }
    Ok(())
}

fn fixed_steps(
    world: &mut World,
    algorithm: &mut dyn Algorithm,
    plan: &Plan,
    run: &mut Run,
    stats: &mut CouplingStats,
) -> Result<(), MasterError> {
    for k in 0..plan.steps {
        let t = plan.time(k);
        let h = if k + 1 == plan.steps && plan.short_last { plan.stop - t } else { plan.step };
        let s = algorithm.step(world, t, h)?;
        if (s.h - h).abs() > 1e-12 * h {
            return Err(MasterError::Plan(format!(
                "the algorithm '{}' took a step of {} s from t = {t} s on a fixed grid of {h} s",
                algorithm.name(),
                s.h
            )));
        }
        world.commit(plan.time(k + 1));
        stats.record(&s);
        run.steps = k + 1;
        observe(world, plan, k + 1, plan.time(k + 1), h);
        if (k + 1) % plan.record_every == 0 || k + 1 == plan.steps {
            record(world, run, plan.time(k + 1));
        }
    }
    Ok(())
}

fn variable_steps(
    world: &mut World,
    algorithm: &mut dyn Algorithm,
    plan: &Plan,
    run: &mut Run,
    stats: &mut CouplingStats,
) -> Result<(), MasterError> {
    let eps = 1e-12 * plan.stop.abs().max(plan.start.abs()).max(1.0);
    let mut t = plan.start;
    let mut h = plan.step;
    let mut outputs = 1usize;
    let next_output = |k: usize| plan.interval.map(|i| plan.start + k as f64 * i);
    while plan.stop - t > eps {
        let target = next_output(outputs).map_or(plan.stop, |o| o.min(plan.stop));
        let mut h_try = h.min(target - t);
        if target - (t + h_try) <= 1e-6 * h_try {
            h_try = target - t;
        }
        let s = algorithm.step(world, t, h_try)?;
        if !(s.h > 0.0 && s.h <= h_try * (1.0 + 1e-12)) {
            return Err(MasterError::Plan(format!(
                "the algorithm '{}' took a step of {} s from t = {t} s where at most {h_try} s was asked",
                algorithm.name(),
                s.h
            )));
        }
        t += s.h;
        world.commit(t);
        stats.record(&s);
        run.steps += 1;
        observe(world, plan, run.steps, t, s.h);
        let clipped = h_try < h && s.rejected == 0 && !s.forced;
        if let Some(next) = s.next {
            h = if clipped { h.max(next) } else { next };
        }
        let at_output = next_output(outputs).is_none_or(|o| t >= o - eps);
        if at_output || plan.stop - t <= eps {
            if plan.interval.is_some() {
                while next_output(outputs).is_some_and(|o| t >= o - eps) {
                    outputs += 1;
                }
            }
            record(world, run, t);
        }
    }
    Ok(())
}

/// Tells the world's observer, if it has one, about an accepted step.
fn observe(world: &mut World, plan: &Plan, steps: usize, time: f64, h: f64) {
    if let Some(o) = world.observer.as_mut() {
        o.stepped(&StepEvent { time, start: plan.start, stop: plan.stop, steps, h });
    }
}

/// Records a row at `t` \[s\] (and journals it).
fn record(world: &mut World, run: &mut Run, t: f64) {
    let row = world.sample();
    if let Some(j) = &mut world.journal {
        j.row(t, &row);
    }
    run.times.push(t);
    run.rows.push(row);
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
