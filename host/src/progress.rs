//! The progress bar of `seedsim run` (indicatif): the share of the simulated span done, the
//! current simulated time, the accepted steps, elapsed time (initialization included) and ETA
//! (from the rate of the steps). Drawn on stderr, only when
//! stderr is a terminal (and not with `--quiet`); fed by the master's step observer
//! ([`crate::master::StepObserver`]), so it works the same under every algorithm.

use std::io::IsTerminal;
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

use crate::master::{StepEvent, StepObserver};

/// Ticks of the bar per simulated second (the bar counts simulated microseconds).
const TICKS_PER_SECOND: f64 = 1e6;
/// The message is rewritten at most this often.
const REFRESH: Duration = Duration::from_millis(100);

/// A run's progress bar.
#[derive(Debug)]
pub struct RunProgress {
    bar: ProgressBar,
    start: f64,
    stop: f64,
    last: Option<Instant>,
    stepping: bool,
}

impl RunProgress {
    /// A bar for the run of `name` from `start` to `stop` \[s\], drawn on stderr when `visible`.
    pub fn new(name: &str, start: f64, stop: f64, visible: bool) -> Self {
        let ticks = ((stop - start).max(0.0) * TICKS_PER_SECOND).round() as u64;
        let bar = if visible {
            let bar = ProgressBar::with_draw_target(Some(ticks.max(1)), ProgressDrawTarget::stderr());
            bar.set_style(
                ProgressStyle::with_template(
                    "{spinner} {prefix} [{elapsed_precise}] {wide_bar:.cyan/blue} {msg} ETA {eta}",
                )
                .expect("a valid template")
                .progress_chars("=> "),
            );
            bar.set_prefix(name.to_owned());
            bar.set_message("initializing");
            bar.enable_steady_tick(Duration::from_millis(200));
            bar
        } else {
            ProgressBar::hidden()
        };
        Self { bar, start, stop, last: None, stepping: false }
    }

    /// A visible bar when stderr is a terminal, else `None`.
    pub fn on_terminal(name: &str, start: f64, stop: f64) -> Option<Self> {
        std::io::stderr().is_terminal().then(|| Self::new(name, start, stop, true))
    }

    /// The message for simulated time `t` after `steps` steps.
    pub fn message(&self, t: f64, steps: usize) -> String {
        format!("t = {t:.6}/{} s, {steps} steps", self.stop)
    }

    /// The bar's position for simulated time `t` \[s\].
    pub fn position(&self, t: f64) -> u64 {
        (((t - self.start).max(0.0)) * TICKS_PER_SECOND).round() as u64
    }

    /// Whether it draws anything.
    pub fn is_hidden(&self) -> bool {
        self.bar.is_hidden()
    }
}

impl StepObserver for RunProgress {
    fn stepped(&mut self, e: &StepEvent) {
        if !self.stepping {
            // The rate of the ETA is that of the steps, not of the initialization before them.
            self.stepping = true;
            self.bar.reset_eta();
        }
        let now = Instant::now();
        let due = self.last.is_none_or(|l| now.duration_since(l) >= REFRESH) || e.time >= self.stop;
        if due {
            self.last = Some(now);
            self.bar.set_position(self.position(e.time));
            self.bar.set_message(self.message(e.time, e.steps));
        }
    }

    fn finished(&mut self) {
        self.bar.finish_and_clear();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn position_counts_simulated_microseconds() {
        let p = RunProgress::new("x", 0.5, 1.0, false);
        assert!(p.is_hidden());
        assert_eq!(p.position(0.5), 0);
        assert_eq!(p.position(0.75), 250_000);
        assert_eq!(p.position(1.0), 500_000);
        assert_eq!(p.message(0.75, 3), "t = 0.750000/1 s, 3 steps");
    }
}
