//! The progress bar of a sweep (indicatif): runs done of the runs to do, elapsed time, ETA, how
//! many are running and failed, and the simulated end time of the last run finished. Drawn on
//! stderr, and hidden with `--quiet` or when stdout is not a terminal. A run that fails is
//! reported above the bar as it happens (and in the sweep's summary in any case).

use std::io::IsTerminal;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::Duration;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

use super::pool::RunStatus;

/// A sweep's progress display.
#[derive(Debug)]
pub struct Progress {
    bar: ProgressBar,
    running: AtomicUsize,
    failed: AtomicUsize,
    last: Mutex<Option<String>>,
    width: usize,
}

impl Progress {
    /// Whether a bar should be drawn: not `quiet`, and stdout is a terminal.
    pub fn wanted(quiet: bool) -> bool {
        !quiet && std::io::stdout().is_terminal()
    }

    /// A bar over `total` runs, drawn when `visible`; run numbers shown `width` digits wide.
    pub fn new(total: usize, visible: bool, width: usize) -> Self {
        let bar = if visible {
            let bar = ProgressBar::with_draw_target(Some(total as u64), ProgressDrawTarget::stderr());
            bar.set_style(
                ProgressStyle::with_template(
                    "{spinner} [{elapsed_precise}] {bar:30.cyan/blue} {pos}/{len} runs, ETA {eta}  {msg}",
                )
                .expect("a valid template")
                .progress_chars("=> "),
            );
            bar.enable_steady_tick(Duration::from_millis(200));
            bar
        } else {
            ProgressBar::hidden()
        };
        Self { bar, running: AtomicUsize::new(0), failed: AtomicUsize::new(0), last: Mutex::new(None), width }
    }

    /// A display that shows nothing.
    pub fn hidden() -> Self {
        Self::new(0, false, 3)
    }

    fn message(&self, last: Option<String>) {
        let mut kept = self.last.lock().unwrap_or_else(|e| e.into_inner());
        if last.is_some() {
            *kept = last;
        }
        let mut m = format!("{} running", self.running.load(Ordering::SeqCst));
        let failed = self.failed.load(Ordering::SeqCst);
        if failed > 0 {
            m.push_str(&format!(", {failed} failed"));
        }
        if let Some(l) = kept.as_ref() {
            m.push_str(&format!("; {l}"));
        }
        self.bar.set_message(m);
    }

    pub(crate) fn started(&self, _run: usize) {
        self.running.fetch_add(1, Ordering::SeqCst);
        self.message(None);
    }

    pub(crate) fn finished(&self, run: usize, status: &RunStatus) {
        self.running.fetch_sub(1, Ordering::SeqCst);
        let w = self.width;
        let last = match status {
            RunStatus::Complete { end_time } => format!("run {run:0w$} done at t = {end_time} s"),
            RunStatus::Failed { reason } => {
                self.failed.fetch_add(1, Ordering::SeqCst);
                if !self.bar.is_hidden() {
                    self.bar.suspend(|| eprintln!("warning: run {run:0w$} failed: {reason}"));
                }
                format!("run {run:0w$} failed")
            }
        };
        self.message(Some(last));
        self.bar.inc(1);
    }

    /// Removes the bar.
    pub fn finish(&self) {
        self.bar.finish_and_clear();
    }
}
