//! The state of a coupled run, apart from the algorithm that steps it: the instantiated slaves,
//! the connections resolved to value references, each slave's observed values with their
//! history (the committed values at the current and the previous communication point, for
//! extrapolation and error estimates), the FMU states of a rollback, and the power bonds whose
//! energy residual is integrated.
//!
//! Every slave's connected outputs and recorded signals are read right after its fmi2DoStep
//! (and after initialization), before any Set on it, into a cache; inputs are set from the
//! caches immediately before a DoStep. So no FMU is ever read between a Set and its next DoStep
//! (FMI 2.0.5 §4.2.4), whatever the order an algorithm steps the slaves in, and however often a
//! step is rolled back (fmi2SetFMUstate also ends that rule: the slave is back at the point its
//! state was taken, and its cache is rewound to the values observed there). States are only
//! ever restored to the start of the step in progress, never to an earlier communication point,
//! so the host's fmi2DoStep argument noSetFMUStatePriorToCurrentPoint = fmi2True stays true.

use std::collections::BTreeMap;
use std::time::{Duration, Instant};

use crate::fmu::{FmuState, Slave};

use super::energy::Bond;
use super::extrapolation::{Extrapolation, InputValue, SourceView};
use super::isolate::Journal;
use super::observer::StepObserver;
use super::MasterError;

/// One input fed by a connection: the target value reference, where its value comes from, and
/// the input function last set on it.
#[derive(Clone, Debug)]
pub(crate) struct Feed {
    pub(crate) vr: u32,
    pub(crate) source: usize,
    pub(crate) slot: usize,
    /// The value last set \[input unit\].
    pub(crate) value: f64,
    /// The first derivative last set with it (0 when none was) \[input unit/s\].
    pub(crate) derivative: f64,
}

/// One component of the run.
pub struct Member {
    /// Component name.
    pub name: String,
    /// Its instance.
    pub slave: Slave,
    /// Parameter values set before initialization.
    pub parameters: BTreeMap<String, f64>,
    observed: Vec<u32>,
    /// The latest observed values (at `time`).
    pub(crate) values: Vec<f64>,
    /// The committed values at the start of the current step (at `start_time`).
    pub(crate) start: Vec<f64>,
    /// The committed values at the communication point before (at `prev_time`).
    pub(crate) prev: Vec<f64>,
    /// The largest committed |value| of each observed slot so far (its nominal size).
    pub(crate) peak: Vec<f64>,
    pub(crate) time: f64,
    /// The step it took since the last commit or rewind, if it took one \[s\].
    pub(crate) advanced: Option<f64>,
    pub(crate) start_time: f64,
    pub(crate) prev_time: Option<f64>,
    pub(crate) feeds: Vec<Feed>,
    /// The FMU declares canInterpolateInputs.
    pub(crate) interpolates: bool,
    /// fmi2DoStep calls made.
    pub do_steps: usize,
    /// Wall time spent in fmi2DoStep.
    pub do_step_wall: Duration,
    /// Simulated time stepped over by fmi2DoStep \[s\], rejected and repeated steps included
    /// (the work a fixed-substep FMU did, in its own steps: this over its substep).
    pub do_step_time: f64,
}

impl Member {
    /// A member with nothing observed yet.
    pub fn new(name: impl Into<String>, slave: Slave, parameters: BTreeMap<String, f64>) -> Self {
        let interpolates = slave.model_description().cs().can_interpolate_inputs;
        Self {
            name: name.into(),
            slave,
            parameters,
            observed: Vec::new(),
            values: Vec::new(),
            start: Vec::new(),
            prev: Vec::new(),
            peak: Vec::new(),
            time: 0.0,
            advanced: None,
            start_time: 0.0,
            prev_time: None,
            feeds: Vec::new(),
            interpolates,
            do_steps: 0,
            do_step_wall: Duration::ZERO,
            do_step_time: 0.0,
        }
    }

    fn slot(&mut self, vr: u32) -> usize {
        match self.observed.iter().position(|v| *v == vr) {
            Some(k) => k,
            None => {
                self.observed.push(vr);
                self.values.push(f64::NAN);
                self.observed.len() - 1
            }
        }
    }

    pub(crate) fn slot_of(&self, vr: u32) -> Option<usize> {
        self.observed.iter().position(|v| *v == vr)
    }

    /// The cached value of an observed value reference.
    pub fn observed(&self, vr: u32) -> Option<f64> {
        self.observed.iter().position(|v| *v == vr).map(|k| self.values[k])
    }

    /// The name of one of its variables by value reference (for messages).
    pub(crate) fn variable_name(&self, vr: u32) -> String {
        let md = self.slave.model_description();
        let name = md
            .model_variables
            .variables
            .iter()
            .find(|v| v.value_reference == vr && v.real.is_some())
            .map_or_else(|| format!("vr {vr}"), |v| v.name.clone());
        format!("{}.{name}", self.name)
    }

    /// The communication point its observed values belong to \[s\].
    pub fn time(&self) -> f64 {
        self.time
    }
}

/// The slaves of a run and how they are connected.
pub struct World {
    /// The components, in system order.
    pub members: Vec<Member>,
    signals: Vec<(usize, usize)>,
    /// Recorded signal names, `component.variable`.
    pub signal_names: Vec<String>,
    pub(crate) bonds: Vec<Bond>,
    /// The journal of a run in a child process (`seedsim run --isolate`).
    pub journal: Option<Journal>,
    /// Told about every accepted step by the executor (a progress bar).
    pub observer: Option<Box<dyn StepObserver>>,
}

/// A connection between two members, by value reference.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Wire {
    /// Source member index.
    pub from: usize,
    /// Source output value reference.
    pub from_vr: u32,
    /// Target member index.
    pub to: usize,
    /// Target input value reference.
    pub to_vr: u32,
}

impl World {
    /// A world of `members` with the given connections and recorded signals
    /// (`(member, value reference, name)`).
    pub fn new(mut members: Vec<Member>, wires: &[Wire], recorded: &[(usize, u32, String)]) -> Self {
        for w in wires {
            let slot = members[w.from].slot(w.from_vr);
            members[w.to].feeds.push(Feed { vr: w.to_vr, source: w.from, slot, value: f64::NAN, derivative: 0.0 });
        }
        let signals = recorded.iter().map(|(m, vr, _)| (*m, members[*m].slot(*vr))).collect();
        Self {
            members,
            signals,
            signal_names: recorded.iter().map(|r| r.2.clone()).collect(),
            bonds: Vec::new(),
            journal: None,
            observer: None,
        }
    }

    /// The index of a member by name.
    pub fn index(&self, name: &str) -> Option<usize> {
        self.members.iter().position(|m| m.name == name)
    }

    /// Notes in the journal, if one is kept, the FMI call about to be made on member `m`.
    pub fn note(&self, m: usize, call: &str, time: Option<f64>) {
        if let Some(j) = &self.journal {
            j.note(&self.members[m].name, call, time);
        }
    }

    pub(crate) fn fail(&self, m: usize, source: crate::fmu::FmuError) -> MasterError {
        MasterError::Component { component: self.members[m].name.clone(), source }
    }

    /// Reads member `m`'s observed values into its cache.
    pub fn observe(&mut self, m: usize) -> Result<(), MasterError> {
        let member = &mut self.members[m];
        if member.observed.is_empty() {
            return Ok(());
        }
        let r = member.slave.get_real(&member.observed, &mut member.values);
        r.map_err(|e| self.fail(m, e))
    }

    /// Sets member `m`'s connected inputs from the caches, held constant (only those fed by
    /// `only_from`, if given).
    pub fn set_inputs(&mut self, m: usize, only_from: Option<usize>) -> Result<(), MasterError> {
        self.set_inputs_by(m, only_from, |s, _| InputValue::held(s.current))
    }

    /// Sets member `m`'s connected inputs (only those fed by `only_from`, if given) to what
    /// `rule` makes of each source's history; the `bool` says whether `m` declares
    /// canInterpolateInputs. Derivatives go through fmi2SetRealInputDerivatives (order 1), and
    /// only to an FMU that declares canInterpolateInputs; to any other the value alone is set.
    pub fn set_inputs_by(
        &mut self,
        m: usize,
        only_from: Option<usize>,
        mut rule: impl FnMut(&SourceView, bool) -> InputValue,
    ) -> Result<(), MasterError> {
        let interpolates = self.members[m].interpolates;
        let mut chosen = Vec::new();
        for (k, f) in self.members[m].feeds.iter().enumerate() {
            if only_from.is_some_and(|s| s != f.source) {
                continue;
            }
            let view = self.view(f.source, f.slot);
            let mut input = rule(&view, interpolates);
            if !interpolates {
                input.derivative = None;
            }
            chosen.push((k, input));
        }
        if chosen.is_empty() {
            return Ok(());
        }
        let member = &mut self.members[m];
        let vrs: Vec<u32> = chosen.iter().map(|(k, _)| member.feeds[*k].vr).collect();
        let vals: Vec<f64> = chosen.iter().map(|(_, i)| i.value).collect();
        for (k, i) in &chosen {
            member.feeds[*k].value = i.value;
            member.feeds[*k].derivative = i.derivative.unwrap_or(0.0);
        }
        member.slave.set_real(&vrs, &vals).map_err(|e| self.fail(m, e))?;
        let with: Vec<&(usize, InputValue)> = chosen.iter().filter(|(_, i)| i.derivative.is_some()).collect();
        if !with.is_empty() {
            let member = &mut self.members[m];
            let vrs: Vec<u32> = with.iter().map(|(k, _)| member.feeds[*k].vr).collect();
            let orders = vec![1; vrs.len()];
            let ders: Vec<f64> = with.iter().map(|(_, i)| i.derivative.unwrap_or(0.0)).collect();
            member.slave.set_real_input_derivatives(&vrs, &orders, &ders).map_err(|e| self.fail(m, e))?;
        }
        Ok(())
    }

    /// Sets member `m`'s inputs by the explicit rule of `extrapolation`
    /// ([`Extrapolation::input`]).
    pub fn set_inputs_extrapolated(&mut self, m: usize, extrapolation: Extrapolation) -> Result<(), MasterError> {
        self.set_inputs_by(m, None, |s, interpolates| extrapolation.input(s, interpolates))
    }

    /// What is known of one observed value of member `source`.
    pub fn view(&self, source: usize, slot: usize) -> SourceView {
        let s = &self.members[source];
        SourceView {
            current: s.values[slot],
            ahead: s.advanced,
            start: s.start.get(slot).copied().unwrap_or(s.values[slot]),
            start_time: s.start_time,
            prev: s.prev_time.and_then(|t| s.prev.get(slot).map(|v| (t, *v))),
        }
    }

    /// Whether member `m` has connected inputs fed by member `source`.
    pub fn feeds(&self, m: usize, source: usize) -> bool {
        self.members[m].feeds.iter().any(|f| f.source == source)
    }

    /// fmi2DoStep of member `m` from `t` over `h` \[s\], timed, then reads its observed values.
    pub fn do_step(&mut self, m: usize, t: f64, h: f64) -> Result<(), MasterError> {
        self.note(m, "fmi2DoStep", Some(t));
        let start = Instant::now();
        let r = self.members[m].slave.do_step(t, h);
        let member = &mut self.members[m];
        member.do_step_wall += start.elapsed();
        member.do_steps += 1;
        member.do_step_time += h;
        r.map_err(|e| self.fail(m, e))?;
        self.members[m].time = t + h;
        self.members[m].advanced = Some(h);
        self.observe(m)
    }

    /// The recorded signals' current values.
    pub fn sample(&self) -> Vec<f64> {
        self.signals.iter().map(|(m, k)| self.members[*m].values[*k]).collect()
    }

    /// Starts the history at the start time `t0` \[s\], after initialization.
    pub fn begin(&mut self, t0: f64) {
        for m in &mut self.members {
            m.time = t0;
            m.advanced = None;
            m.start_time = t0;
            m.prev_time = None;
            m.start = m.values.clone();
            m.prev = m.values.clone();
            m.peak = m.values.iter().map(|v| v.abs()).collect();
        }
    }

    /// Accepts the step every member has just taken, to the communication point `t` \[s\]:
    /// integrates the power bonds over it, then its end values become the start of the next
    /// step (and its start the previous point).
    pub fn commit(&mut self, t: f64) {
        let members = &self.members;
        for b in &mut self.bonds {
            b.accumulate(members);
        }
        for m in &mut self.members {
            m.prev = std::mem::replace(&mut m.start, m.values.clone());
            for (p, v) in m.peak.iter_mut().zip(&m.values) {
                *p = p.max(v.abs());
            }
            m.prev_time = Some(m.start_time);
            m.start_time = t;
            m.time = t;
            m.advanced = None;
        }
    }

    /// Puts member `m`'s cache back to the start of the current step (after its FMU state was
    /// restored there).
    pub fn rewind(&mut self, m: usize) {
        let member = &mut self.members[m];
        member.values.clone_from(&member.start);
        member.time = member.start_time;
        member.advanced = None;
    }

    /// fmi2GetFMUstate of every member (at the start of a step).
    pub fn save_states(&mut self) -> Result<Vec<FmuState>, MasterError> {
        let mut states = Vec::with_capacity(self.members.len());
        for m in 0..self.members.len() {
            self.note(m, "fmi2GetFMUstate", Some(self.members[m].time));
            match self.members[m].slave.get_state() {
                Ok(s) => states.push(s),
                Err(e) => {
                    let err = self.fail(m, e);
                    self.free_states(states);
                    return Err(err);
                }
            }
        }
        Ok(states)
    }

    /// fmi2SetFMUstate of every member from [`World::save_states`], and their caches rewound.
    pub fn restore_states(&mut self, states: &[FmuState]) -> Result<(), MasterError> {
        for (m, s) in states.iter().enumerate() {
            self.note(m, "fmi2SetFMUstate", Some(self.members[m].start_time));
            self.members[m].slave.set_state(s).map_err(|e| self.fail(m, e))?;
            self.rewind(m);
        }
        Ok(())
    }

    /// fmi2FreeFMUstate of states from [`World::save_states`] (best effort: a state a slave
    /// cannot free any more, after fmi2Fatal, stays with the slave, which never calls it again).
    pub fn free_states(&mut self, states: Vec<FmuState>) {
        for (m, s) in states.into_iter().enumerate() {
            let _ = self.members[m].slave.free_state(s);
        }
    }

    /// Every distinct connected output, as (member, slot).
    pub fn connected_outputs(&self) -> Vec<(usize, usize)> {
        let mut out: Vec<(usize, usize)> =
            self.members.iter().flat_map(|m| m.feeds.iter().map(|f| (f.source, f.slot))).collect();
        out.sort_unstable();
        out.dedup();
        out
    }

    /// The connected outputs that `entries` name, as (member, slot): an entry `component`
    /// stands for all its connected outputs, `component.variable` for that one. `Err` names an
    /// entry that is no component or no connected output of one.
    pub fn estimate_outputs(&self, entries: &[String]) -> Result<Vec<(usize, usize)>, String> {
        let connected = self.connected_outputs();
        let mut out = Vec::new();
        for e in entries {
            let (component, variable) = match e.split_once('.') {
                Some((c, v)) => (c, Some(v)),
                None => (e.as_str(), None),
            };
            let m = self
                .members
                .iter()
                .position(|x| x.name == component)
                .ok_or_else(|| format!("estimate_from entry \"{e}\": no component named '{component}'"))?;
            match variable {
                None => out.extend(connected.iter().copied().filter(|(cm, _)| *cm == m)),
                Some(v) => {
                    let slot = self.members[m]
                        .slave
                        .model_description()
                        .variable(v)
                        .and_then(|var| self.members[m].slot_of(var.value_reference))
                        .filter(|k| connected.contains(&(m, *k)))
                        .ok_or_else(|| {
                            format!("estimate_from entry \"{e}\": not a connected output of '{component}'")
                        })?;
                    out.push((m, slot));
                }
            }
        }
        out.sort_unstable();
        out.dedup();
        if out.is_empty() {
            return Err(format!("estimate_from = {entries:?} names no connected output"));
        }
        Ok(out)
    }

    /// The current value of an observed slot.
    pub fn value(&self, member: usize, slot: usize) -> f64 {
        self.members[member].values[slot]
    }

    /// The interface error estimate of the step just taken: for every connected output the
    /// difference between its actual end-of-step value and the value `extrapolation` predicts
    /// from the committed history, over `atol + rtol·peak`, peak the largest |value| the output
    /// has had so far (its end value included) — each output is measured against its own size,
    /// so a force that passes through zero or an output fed through from an input (whose
    /// change over a step carries the other side's defect times a stiffness) is judged on its
    /// scale; the largest of them (≤ 1 meets the tolerance). Also the order q of the estimate in
    /// h (error ∝ h^q): 1 for constant extrapolation, 2 for linear once a previous point
    /// exists.
    /// `only`: the (member, slot) outputs to judge (from [`World::estimate_outputs`]); `None`:
    /// every connected output.
    pub fn interface_error(
        &self,
        extrapolation: Extrapolation,
        rtol: f64,
        atol: f64,
        only: Option<&[(usize, usize)]>,
    ) -> (f64, u32) {
        let mut worst = 0.0f64;
        let mut order = extrapolation.estimate_order();
        let outputs = only.map_or_else(|| self.connected_outputs(), <[(usize, usize)]>::to_vec);
        for (m, k) in outputs {
            let s = self.view(m, k);
            let h = s.ahead.unwrap_or(0.0);
            let predicted = match (extrapolation, s.prev) {
                (Extrapolation::Linear, Some((tp, vp))) if s.start_time > tp => {
                    s.start + (s.start - vp) / (s.start_time - tp) * h
                }
                _ => {
                    order = 1;
                    s.start
                }
            };
            let peak = self.members[m].peak.get(k).copied().unwrap_or(0.0);
            let scale = atol + rtol * peak.max(s.start.abs()).max(s.current.abs());
            let e = (s.current - predicted).abs() / scale;
            worst = worst.max(if e.is_nan() { f64::INFINITY } else { e });
        }
        (worst, order)
    }

    /// Adds a power bond (see [`super::energy`]): `force` = (member, value reference) of a
    /// force or torque output, `velocity` the (linear or angular) velocity output of the member
    /// it acts on; each must feed the other's member; `averaged`: the force is an average over
    /// the step it ends (a coupling's load). `Err` says which connection is missing.
    pub fn add_bond(
        &mut self,
        force: (usize, u32),
        velocity: (usize, u32),
        label: (String, String),
        averaged: bool,
    ) -> Result<(), String> {
        let (fm, fvr) = force;
        let (vm, vvr) = velocity;
        let fslot = self.members[fm].slot_of(fvr).ok_or_else(|| format!("{} is not a connected output", label.0))?;
        let vslot = self.members[vm].slot_of(vvr).ok_or_else(|| format!("{} is not a connected output", label.1))?;
        let force_feed = self.members[vm]
            .feeds
            .iter()
            .position(|f| f.source == fm && f.slot == fslot)
            .ok_or_else(|| format!("{} feeds no input of component '{}'", label.0, self.members[vm].name))?;
        let velocity_feed = self.members[fm]
            .feeds
            .iter()
            .position(|f| f.source == vm && f.slot == vslot)
            .ok_or_else(|| format!("{} feeds no input of component '{}'", label.1, self.members[fm].name))?;
        self.bonds.push(Bond::new(label, (fm, fslot), (vm, force_feed), (vm, vslot), (fm, velocity_feed), averaged));
        Ok(())
    }

    /// The power bonds and their integrated energies.
    pub fn bonds(&self) -> &[Bond] {
        &self.bonds
    }

    /// The inputs that a linear input function cannot reach: members that do not declare
    /// canInterpolateInputs, each with its connected inputs (`component.variable`).
    pub fn held_inputs(&self) -> Vec<(String, Vec<String>)> {
        self.members
            .iter()
            .filter(|m| !m.interpolates && !m.feeds.is_empty())
            .map(|m| (m.name.clone(), m.feeds.iter().map(|f| m.variable_name(f.vr)).collect()))
            .collect()
    }
}
