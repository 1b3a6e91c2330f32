//! A progress bar on stderr for long work (indicatif), shown only when it helps: when the
//! caller enables it (the binary does when stderr is a terminal and `--quiet` is not given)
//! and the work has run for [`DEFAULT_DELAY`] (about a second) without finishing. Pipes and CI
//! logs never get one, and neither does a short run.
//!
//! The delay can be changed with the environment variable `KINETICS2D_PROGRESS_DELAY_MS`
//! (whole milliseconds; the tests use 0).

use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

/// How long work runs before its bar appears.
pub const DEFAULT_DELAY: Duration = Duration::from_secs(1);

/// Items between two looks at the clock (a look costs tens of nanoseconds; a step, more).
const CHECK_EVERY: u64 = 64;

/// Progress of one phase of work (`simulate` steps, `verify` transitions).
#[derive(Debug)]
pub struct Progress {
    enabled: bool,
    label: &'static str,
    total: u64,
    start: Instant,
    delay: Duration,
    next_check: u64,
    bar: Option<ProgressBar>,
}

impl Progress {
    /// Progress over `total` items called `label` (`steps`, `transitions`), the work started
    /// now; nothing is ever drawn unless `enabled`.
    #[must_use]
    pub fn new(label: &'static str, total: usize, enabled: bool) -> Self {
        Self::since(label, total, enabled, Instant::now())
    }

    /// Progress of a phase of work that started at `start` (an earlier phase of the same run
    /// counts towards the delay, so a run of several phases shows its bar after a second
    /// however the time is split).
    #[must_use]
    pub fn since(label: &'static str, total: usize, enabled: bool, start: Instant) -> Self {
        let delay = std::env::var("KINETICS2D_PROGRESS_DELAY_MS")
            .ok()
            .and_then(|v| v.trim().parse::<u64>().ok())
            .map_or(DEFAULT_DELAY, Duration::from_millis);
        Self {
            enabled,
            label,
            total: total as u64,
            start,
            delay,
            next_check: 0,
            bar: None,
        }
    }

    /// Progress that never draws.
    #[must_use]
    pub fn hidden() -> Self {
        Self::new("items", 0, false)
    }

    /// Whether the bar has been drawn.
    #[must_use]
    pub fn shown(&self) -> bool {
        self.bar.is_some()
    }

    /// `done` items of the total are finished.
    #[inline]
    pub fn set(&mut self, done: usize) {
        let done = done as u64;
        if !self.enabled || done < self.next_check {
            return;
        }
        self.next_check = done + CHECK_EVERY;
        if let Some(bar) = &self.bar {
            bar.set_position(done);
        } else if self.start.elapsed() >= self.delay {
            let bar = ProgressBar::with_draw_target(Some(self.total), ProgressDrawTarget::stderr())
                .with_elapsed(self.start.elapsed());
            let template = format!(
                "{{elapsed_precise}} [{{wide_bar}}] {{human_pos}}/{{human_len}} {} ({{per_sec}}, {{eta}} left)",
                self.label
            );
            if let Ok(style) = ProgressStyle::with_template(&template) {
                bar.set_style(style.progress_chars("=> "));
            }
            bar.set_position(done);
            self.bar = Some(bar);
        }
    }

    /// Removes the bar (if drawn), so that what follows on stderr starts on a clean line.
    pub fn finish(&mut self) {
        if let Some(bar) = self.bar.take() {
            bar.finish_and_clear();
        }
    }
}

impl Drop for Progress {
    fn drop(&mut self) {
        self.finish();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_bar_waits_for_the_delay_and_needs_enabling() {
        if std::env::var_os("KINETICS2D_PROGRESS_DELAY_MS").is_some() {
            return;
        }
        let mut quick = Progress::new("steps", 1000, true);
        for i in 0..1000 {
            quick.set(i);
        }
        assert!(!quick.shown(), "a run shorter than a second has no bar");
        let Some(long_ago) = Instant::now().checked_sub(Duration::from_millis(1500)) else {
            return;
        };
        let mut slow = Progress::since("steps", 1000, true, long_ago);
        slow.set(0);
        assert!(slow.shown(), "a run past a second shows its bar");
        slow.finish();
        assert!(!slow.shown());
        let mut quiet = Progress::since("steps", 1000, false, long_ago);
        quiet.set(0);
        assert!(!quiet.shown(), "a disabled bar never shows");
    }
}
