//! Watching a run as it goes: the executor ([`super::execute`]) tells a [`StepObserver`] about
//! every accepted communication step, whatever the algorithm, so a progress display (the
//! `seedsim run` bar, [`crate::progress::RunProgress`]) or a caller's own hook sees the
//! simulated time advance.

/// What the executor reports after each accepted communication step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepEvent {
    /// The simulated time reached \[s\].
    pub time: f64,
    /// Start time of the run \[s\].
    pub start: f64,
    /// Stop time of the run \[s\].
    pub stop: f64,
    /// Communication steps accepted so far.
    pub steps: usize,
    /// The step just taken \[s\].
    pub h: f64,
}

/// Something told about every accepted step of a run (set on [`super::World::observer`]).
pub trait StepObserver {
    /// Called after each accepted step, once its values are committed.
    fn stepped(&mut self, event: &StepEvent);

    /// Called once when the run ends (completed or failed).
    fn finished(&mut self) {}
}

/// Any closure taking a [`StepEvent`] is an observer.
impl<F: FnMut(&StepEvent)> StepObserver for F {
    fn stepped(&mut self, event: &StepEvent) {
        self(event);
    }
}
