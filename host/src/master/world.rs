//! The state of a coupled run, apart from the algorithm that steps it: the instantiated slaves,
//! the connections resolved to value references, and each slave's observed values.
//!
//! Every slave's connected outputs and recorded signals are read right after its fmi2DoStep
//! (and after initialization), before any Set on it, into a cache; inputs are set from the
//! caches immediately before a DoStep. So no FMU is ever read between a Set and its next DoStep
//! (FMI 2.0.5 §4.2.4), whatever the order an algorithm steps the slaves in.

use std::collections::BTreeMap;
use std::time::{Duration, Instant};

use crate::fmu::Slave;

use super::MasterError;

/// One input fed by a connection: the target value reference and where its value comes from.
#[derive(Clone, Debug)]
struct Feed {
    vr: u32,
    source: usize,
    slot: usize,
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
    values: Vec<f64>,
    feeds: Vec<Feed>,
    /// fmi2DoStep calls made.
    pub do_steps: usize,
    /// Wall time spent in fmi2DoStep.
    pub do_step_wall: Duration,
}

impl Member {
    /// A member with nothing observed yet.
    pub fn new(name: impl Into<String>, slave: Slave, parameters: BTreeMap<String, f64>) -> Self {
        Self {
            name: name.into(),
            slave,
            parameters,
            observed: Vec::new(),
            values: Vec::new(),
            feeds: Vec::new(),
            do_steps: 0,
            do_step_wall: Duration::ZERO,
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

    /// The cached value of an observed value reference.
    pub fn observed(&self, vr: u32) -> Option<f64> {
        self.observed.iter().position(|v| *v == vr).map(|k| self.values[k])
    }
}

/// The slaves of a run and how they are connected.
pub struct World {
    /// The components, in system order.
    pub members: Vec<Member>,
    signals: Vec<(usize, usize)>,
    /// Recorded signal names, `component.variable`.
    pub signal_names: Vec<String>,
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
            members[w.to].feeds.push(Feed {
                vr: w.to_vr,
                source: w.from,
                slot,
            });
        }
        let signals = recorded.iter().map(|(m, vr, _)| (*m, members[*m].slot(*vr))).collect();
        Self {
            members,
            signals,
            signal_names: recorded.iter().map(|r| r.2.clone()).collect(),
        }
    }

    /// The index of a member by name.
    pub fn index(&self, name: &str) -> Option<usize> {
        self.members.iter().position(|m| m.name == name)
    }

    fn fail(&self, m: usize, source: crate::fmu::FmuError) -> MasterError {
        MasterError::Component {
            component: self.members[m].name.clone(),
            source,
        }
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

    /// Sets member `m`'s connected inputs from the caches (only those fed by `only_from`, if
    /// given).
    pub fn set_inputs(&mut self, m: usize, only_from: Option<usize>) -> Result<(), MasterError> {
        let (vrs, vals): (Vec<u32>, Vec<f64>) = self.members[m]
            .feeds
            .iter()
            .filter(|f| only_from.is_none_or(|s| s == f.source))
            .map(|f| (f.vr, self.members[f.source].values[f.slot]))
            .unzip();
        if vrs.is_empty() {
            return Ok(());
        }
        let r = self.members[m].slave.set_real(&vrs, &vals);
        r.map_err(|e| self.fail(m, e))
    }

    /// Whether member `m` has connected inputs fed by member `source`.
    pub fn feeds(&self, m: usize, source: usize) -> bool {
        self.members[m].feeds.iter().any(|f| f.source == source)
    }

    /// fmi2DoStep of member `m` from `t` over `h` \[s\], timed, then reads its observed values.
    pub fn do_step(&mut self, m: usize, t: f64, h: f64) -> Result<(), MasterError> {
        let start = Instant::now();
        let r = self.members[m].slave.do_step(t, h);
        let member = &mut self.members[m];
        member.do_step_wall += start.elapsed();
        member.do_steps += 1;
        r.map_err(|e| self.fail(m, e))?;
        self.observe(m)
    }

    /// The recorded signals' current values.
    pub fn sample(&self) -> Vec<f64> {
        self.signals.iter().map(|(m, k)| self.members[*m].values[*k]).collect()
    }
}
