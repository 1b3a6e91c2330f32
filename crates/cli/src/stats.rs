//! `kinetics2d stats FILE`: a recording's own consistency, to choose the noise bounds of
//! `verify` from the data (docs/verification.md, "Verifying a recorded dataset").
//!
//! Per transition (consecutive states of a track, interval `T`), with `v` the recorded
//! velocities (`speed` along `heading`, or `vx`, `vy`):
//! - `|Δp − (v₀ + v₁) T/2|`, m: positions against velocities (the trapezoid of a held
//!   acceleration; what the position noise of both ends and the speed noise must cover);
//! - `|| Δp/T | − (|v₀| + |v₁|)/2|`, m/s: the mean speed the positions imply against the
//!   recorded speeds;
//! - the direction of travel `angle(Δp)` against the mean heading `φ₀ + Δφ/2`, rad (only where
//!   `|Δp| ≥ 1 cm`; the single-track models' slip angle is part of it);
//! - `|Δv|/T`, m/s²: the implied longitudinal acceleration;
//! - `2 |Δp − v₀ T|/T²`, m/s²: the acceleration the positions imply from the start velocity
//!   (what the point mass's `accel` check compares);
//!
//! and the recorded speeds and intervals. Each is summarised by p50, p90, p99 and the maximum.
//! The percentiles come from a histogram of 200 logarithmic bins per decade (1e-9 to 1e9), so
//! a file of any length streams in constant memory; each is the upper edge of its bin (at most
//! 1.2 % above the exact value). The last line suggests a starting noise: half the p99 of the
//! first quantity for `position`, the p99 of the direction for `heading` and the p90 of the
//! speed quantity for `speed`.

use std::io::Write;

use kinetics2d::state::State;
use kinetics2d::verify::{fold_angle, heading_change};

use crate::dataset::{self, Derive, DocumentTracks, TimeUnit, TrackSource};
use crate::scenario::{self, Recorded, TrackId, VerifyFile};
use crate::{CliError, InputFormat};

/// Bins per decade of [`Quantiles`].
const PER_DECADE: f64 = 200.0;
/// The smallest value binned (smaller ones count in the first bin).
const LOWEST: f64 = 1e-9;
/// Decades binned.
const DECADES: usize = 18;

/// Percentiles of a stream of non-negative values, in constant memory.
#[derive(Debug, Clone)]
pub struct Quantiles {
    bins: Vec<u64>,
    count: u64,
    max: f64,
}

impl Default for Quantiles {
    fn default() -> Self {
        Self {
            bins: vec![0; DECADES * 200 + 2],
            count: 0,
            max: 0.0,
        }
    }
}

impl Quantiles {
    /// Counts `value` (NaN is skipped).
    pub fn add(&mut self, value: f64) {
        if value.is_nan() {
            return;
        }
        let v = value.abs();
        let bin = if v <= LOWEST {
            0
        } else {
            #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
            let b = ((v / LOWEST).log10() * PER_DECADE).ceil() as usize;
            b.min(self.bins.len() - 1)
        };
        self.bins[bin] += 1;
        self.count += 1;
        self.max = self.max.max(v);
    }

    /// Values counted.
    #[must_use]
    pub fn count(&self) -> u64 {
        self.count
    }

    /// The `q` quantile (0 to 1): the upper edge of the bin holding it (the maximum for the
    /// last bin and for `q = 1`); `None` without values.
    #[must_use]
    pub fn quantile(&self, q: f64) -> Option<f64> {
        if self.count == 0 {
            return None;
        }
        #[allow(
            clippy::cast_possible_truncation,
            clippy::cast_sign_loss,
            clippy::cast_precision_loss
        )]
        let rank = ((q * self.count as f64).ceil() as u64).clamp(1, self.count);
        let mut seen = 0;
        for (i, &n) in self.bins.iter().enumerate() {
            seen += n;
            if seen >= rank {
                let edge = LOWEST * 10f64.powf(i as f64 / PER_DECADE);
                return Some(edge.min(self.max));
            }
        }
        Some(self.max)
    }
}

/// What `stats` reads.
#[derive(Debug, Clone, Copy, Default)]
pub struct StatsOptions<'a> {
    /// The input's name (for errors and [`InputFormat::Auto`]).
    pub name: &'a str,
    /// The input's format.
    pub format: InputFormat,
    /// CSV: `--columns`.
    pub columns: Option<&'a str>,
    /// CSV: the time column's unit.
    pub time_unit: TimeUnit,
    /// Make headings and speeds from the positions first.
    pub derive: bool,
}

/// The statistics of a recording.
#[derive(Debug, Clone, Default)]
pub struct Stats {
    /// Tracks read.
    pub tracks: u64,
    /// States read.
    pub states: u64,
    /// `|Δp − (v₀ + v₁) T/2|`, m.
    pub position: Quantiles,
    /// `||Δp/T| − (|v₀| + |v₁|)/2|`, m/s.
    pub speed: Quantiles,
    /// Direction of travel against the mean heading, rad.
    pub direction: Quantiles,
    /// `|Δv|/T`, m/s².
    pub speed_change: Quantiles,
    /// `2 |Δp − v₀ T|/T²`, m/s².
    pub implied_accel: Quantiles,
    /// Recorded speeds, m/s.
    pub speeds: Quantiles,
    /// Intervals, ms.
    pub intervals: Quantiles,
}

impl Stats {
    /// Counts one track's transitions.
    pub fn add_track(&mut self, states: &[State]) {
        self.tracks += 1;
        self.states += states.len() as u64;
        for s in states {
            self.speeds.add(s.speed.abs());
        }
        for pair in states.windows(2) {
            let (a, b) = (&pair[0], &pair[1]);
            let ms = b.frame - a.frame;
            let t = ms as f64 / 1000.0;
            self.intervals.add(ms as f64);
            let dp = b.position - a.position;
            self.position
                .add((dp - (a.velocity + b.velocity) * (0.5 * t)).length());
            self.speed
                .add((dp.length() / t - 0.5 * (a.velocity.length() + b.velocity.length())).abs());
            if dp.length() >= 0.01 {
                let mean = a.heading + 0.5 * heading_change(a.heading, b.heading);
                self.direction
                    .add(fold_angle(dp.y.atan2(dp.x) - mean).abs());
            }
            self.speed_change.add((b.speed - a.speed).abs() / t);
            self.implied_accel
                .add(2.0 * (dp - a.velocity * t).length() / (t * t));
        }
    }
}

/// Reads every track of `input` and returns its statistics.
///
/// # Errors
/// A [`CliError`] for bad input, as `verify` names it.
pub fn collect<R: std::io::Read>(input: R, options: &StatsOptions<'_>) -> Result<Stats, CliError> {
    let (name, format, columns) = dataset::input(options.name, options.format, options.columns)?;
    let derive = Derive(options.derive);
    let mut stats = Stats::default();
    let mut add = |source: &mut dyn TrackSource| -> Result<(), CliError> {
        while let Some(mut t) = source.next_track()? {
            if options.derive {
                let _ = kinetics2d::verify::derive::derive_states(
                    &mut t.states,
                    &kinetics2d::verify::derive::DeriveOptions::default(),
                );
            } else {
                dataset::hold_velocity_headings(&mut t.states, &t.from_velocity);
            }
            stats.add_track(&t.states);
        }
        Ok(())
    };
    match format {
        InputFormat::Jsonl | InputFormat::Csv => add(dataset::stream(
            input,
            name,
            format == InputFormat::Csv,
            &columns,
            options.time_unit,
            derive,
        )?
        .as_mut())?,
        InputFormat::Json | InputFormat::Auto => {
            let mut file: VerifyFile = scenario::read_document(input, name)?;
            let list = match file.take_recorded("give either `states` or `tracks`, not both")? {
                Recorded::States(states) => {
                    let mut all: Vec<_> = file.initial_state.into_iter().collect();
                    all.extend(states);
                    vec![(TrackId::Text("states".into()), "states".to_owned(), all)]
                }
                Recorded::Tracks(list) => list,
            };
            add(&mut DocumentTracks::new(list, derive))?;
        }
    }
    if stats.states == 0 {
        return Err(CliError::new(name, "no tracks: the input holds no state"));
    }
    Ok(stats)
}

/// A number for the table: 3 significant digits.
fn fmt(v: Option<f64>) -> String {
    match v {
        None => "-".to_owned(),
        Some(0.0) => "0".to_owned(),
        Some(v) if v.abs() >= 1e4 || v.abs() < 1e-3 => format!("{v:.2e}"),
        Some(v) => {
            #[allow(clippy::cast_possible_truncation)]
            let digits = (2 - v.abs().log10().floor() as i32).max(0);
            format!("{v:.*}", usize::try_from(digits).unwrap_or(0))
        }
    }
}

/// `kinetics2d stats`: the statistics of `input` as a table on `out`.
///
/// # Errors
/// As [`collect`], and an output error.
pub fn run_stats<R: std::io::Read, W: Write>(
    input: R,
    options: &StatsOptions<'_>,
    mut out: W,
) -> Result<(), CliError> {
    let s = collect(input, options)?;
    let io = |e: std::io::Error| CliError::new("output", e.to_string());
    let transitions = s.intervals.count();
    writeln!(
        out,
        "{} tracks, {} states, {transitions} transitions; intervals p50 {} ms, max {} ms",
        s.tracks,
        s.states,
        fmt(s.intervals.quantile(0.5)),
        fmt(s.intervals.quantile(1.0)),
    )
    .map_err(io)?;
    writeln!(
        out,
        "{:<44} {:>9} {:>9} {:>9} {:>9}",
        "quantity", "p50", "p90", "p99", "max"
    )
    .map_err(io)?;
    for (label, q) in [
        ("|dp - (v0+v1) T/2|, m", &s.position),
        ("| |dp|/T - (|v0|+|v1|)/2 |, m/s", &s.speed),
        ("direction of travel - mean heading, rad", &s.direction),
        ("|dv|/T (speed change), m/s2", &s.speed_change),
        ("2 |dp - v0 T|/T2 (implied accel), m/s2", &s.implied_accel),
        ("speed, m/s", &s.speeds),
    ] {
        writeln!(
            out,
            "{label:<44} {:>9} {:>9} {:>9} {:>9}",
            fmt(q.quantile(0.5)),
            fmt(q.quantile(0.9)),
            fmt(q.quantile(0.99)),
            fmt(q.quantile(1.0)),
        )
        .map_err(io)?;
    }
    let half = |q: &Quantiles, p: f64| q.quantile(p).map(|v| v / 2.0);
    writeln!(
        out,
        "a starting noise (docs/verification.md): --noise-position {} --noise-heading {} \
         --noise-speed {}",
        fmt(half(&s.position, 0.99)),
        fmt(s.direction.quantile(0.99)),
        fmt(s.speed.quantile(0.9)),
    )
    .map_err(io)?;
    out.flush().map_err(io)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantiles_are_within_the_bin_width() {
        let mut q = Quantiles::default();
        for i in 1..=1000 {
            q.add(f64::from(i) * 0.01);
        }
        for (p, exact) in [(0.5, 5.0), (0.9, 9.0), (0.99, 9.9)] {
            let got = q.quantile(p).unwrap();
            assert!(got >= exact && got <= exact * 1.012, "{p}: {got}");
        }
        assert_eq!(q.quantile(1.0), Some(10.0));
        q.add(0.0);
        assert_eq!(Quantiles::default().quantile(0.5), None);
    }

    #[test]
    fn a_consistent_walk_has_no_residual() {
        let states: Vec<State> = (0..5)
            .map(|k| State::new(400 * k, 0.4 * k as f64, 0.0, 0.0, 1.0))
            .collect();
        let mut s = Stats::default();
        s.add_track(&states);
        assert!(s.position.quantile(1.0).unwrap() < 1e-12);
        assert_eq!(s.intervals.quantile(0.5).map(f64::round), Some(400.0));
    }
}
