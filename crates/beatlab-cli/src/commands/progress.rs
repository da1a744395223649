//! The progress bar of long commands (`map`, `sweep`): on stderr, drawn
//! only when stderr is a terminal, `--quiet` is not given, and the run has
//! lasted over a second.

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::IsTerminal;
use std::sync::atomic::Ordering;
use std::time::{Duration, Instant};

/// A progress bar on stderr, drawn only when stderr is a terminal, `--quiet`
/// is not given, and the run has lasted over a second.
pub struct Progress {
    bar: Option<ProgressBar>,
    start: Instant,
    shown: std::sync::atomic::AtomicBool,
}

impl Progress {
    /// A bar of `len` steps called `unit` (`rows`, `points`).
    pub fn new(len: u64, unit: &str, quiet: bool) -> Self {
        let bar = (!quiet && std::io::stderr().is_terminal()).then(|| {
            let bar = ProgressBar::with_draw_target(Some(len), ProgressDrawTarget::hidden());
            let template = format!("{{bar:40}} {{pos}}/{{len}} {unit}  {{elapsed}} (eta {{eta}})");
            if let Ok(style) = ProgressStyle::with_template(&template) {
                bar.set_style(style);
            }
            bar
        });
        Self {
            bar,
            start: Instant::now(),
            shown: std::sync::atomic::AtomicBool::new(false),
        }
    }

    /// `steps` more done.
    pub fn advance(&self, steps: u64) {
        if let Some(bar) = &self.bar {
            if !self.shown.load(Ordering::Relaxed) && self.start.elapsed() > Duration::from_secs(1)
            {
                bar.set_draw_target(ProgressDrawTarget::stderr());
                self.shown.store(true, Ordering::Relaxed);
            }
            bar.inc(steps);
        }
    }

    /// Clears the bar.
    pub fn finish(&self) {
        if let Some(bar) = &self.bar {
            bar.finish_and_clear();
        }
    }
}
