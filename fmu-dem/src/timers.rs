//! Per-stage wall-clock timers of the step pipeline (neighbour list, contact forces,
//! accumulation, integration), for profiling; not part of the saved state.

use std::time::{Duration, Instant};

/// Accumulated time per stage since the world was created or restored.
#[derive(Clone, Debug, Default)]
pub struct StageTimers {
    /// Neighbour-list rebuilds (grid, candidates, history remap).
    pub neighbours: Duration,
    /// Parallel per-contact force evaluation.
    pub contacts: Duration,
    /// Sequential accumulation into particles and bodies.
    pub accumulate: Duration,
    /// Parallel integration and checks.
    pub integrate: Duration,
    /// Steps timed.
    pub steps: u64,
}

impl StageTimers {
    pub(crate) fn lap(start: &mut Instant, into: &mut Duration) {
        let now = Instant::now();
        *into += now - *start;
        *start = now;
    }

    /// Total time over all stages.
    #[must_use]
    pub fn total(&self) -> Duration {
        self.neighbours + self.contacts + self.accumulate + self.integrate
    }
}

impl std::fmt::Display for StageTimers {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let t = self.total().as_secs_f64().max(1e-300);
        let pct = |d: Duration| 100.0 * d.as_secs_f64() / t;
        write!(
            f,
            "{} steps, {:.3} s: neighbours {:.1} %, contacts {:.1} %, accumulate {:.1} %, integrate {:.1} %",
            self.steps,
            t,
            pct(self.neighbours),
            pct(self.contacts),
            pct(self.accumulate),
            pct(self.integrate)
        )
    }
}
