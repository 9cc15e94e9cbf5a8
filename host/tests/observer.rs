//! The executor's step observer: told about every accepted step, under a fixed step (at every
//! communication point of the grid) and under the adaptive step (once per accepted step, none
//! for a rejected attempt), and once more when the run ends.

mod coupling;

use std::sync::{Arc, Mutex};

use coupling::{fmus, Oscillator};
use host::master::{run_system_with, RunOptions, StepEvent, StepObserver};

/// Collects the events into a shared list.
struct Recorder {
    events: Arc<Mutex<Vec<StepEvent>>>,
    finished: Arc<Mutex<usize>>,
}

impl StepObserver for Recorder {
    fn stepped(&mut self, e: &StepEvent) {
        self.events.lock().unwrap().push(*e);
    }
    fn finished(&mut self) {
        *self.finished.lock().unwrap() += 1;
    }
}

fn observed(experiment: &str) -> (host::results::Run, Vec<StepEvent>, usize) {
    let dir = tempfile::tempdir().unwrap();
    let f = fmus();
    let sys = coupling::load(dir.path(), &Oscillator::default().system(experiment, &f.a, &f.b, "", ""));
    let events = Arc::new(Mutex::new(Vec::new()));
    let finished = Arc::new(Mutex::new(0));
    let rec = Recorder { events: events.clone(), finished: finished.clone() };
    let run = run_system_with(&sys, &RunOptions::default(), Some(Box::new(rec))).unwrap();
    let e = events.lock().unwrap().clone();
    let n = *finished.lock().unwrap();
    (run, e, n)
}

#[test]
fn the_observer_sees_every_fixed_step_at_its_grid_time() {
    let (run, events, finished) = observed("stop = 0.5\nstep = 0.01\nalgorithm = \"jacobi\"");
    assert!(run.complete);
    assert_eq!(events.len(), 50);
    assert_eq!(finished, 1);
    for (k, e) in events.iter().enumerate() {
        assert_eq!(e.steps, k + 1);
        // The recorded row after step k is at the same time the observer was told.
        assert_eq!(e.time, run.times[k + 1]);
        assert_eq!((e.start, e.stop, e.h), (0.0, 0.5, 0.01));
    }
}

#[test]
fn under_the_adaptive_step_it_sees_accepted_steps_only() {
    let exp = "stop = 0.5\nstep = 0.05\n[experiment.adaptive]\ntolerance = 1e-4\nmin_step = 1e-4\nmax_step = 0.05";
    let (run, events, finished) = observed(exp);
    let c = run.coupling.as_ref().unwrap();
    assert!(c.rejected_steps > 0, "the test needs rejections: {c:?}");
    assert_eq!(events.len(), c.accepted_steps);
    assert_eq!(finished, 1);
    let mut t = 0.0;
    for e in &events {
        t += e.h;
        assert!((e.time - t).abs() < 1e-12, "{} vs {t}", e.time);
    }
    assert_eq!(events.last().unwrap().time, 0.5);
}
