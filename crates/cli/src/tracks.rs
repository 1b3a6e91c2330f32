//! `verify` over many tracks: a document's `tracks`, JSON Lines or CSV, streamed in chunks of
//! tracks, each chunk verified across the cores (rayon) and written in the input's order, then
//! the summary.
//!
//! The output, one line: `{"tracks": [{"id", "valid", "transitions": [{"frame", "valid",
//! "decided_by", "inferred", "violations"}]}], "summary": {"tracks", "valid_tracks",
//! "transitions", "accepted", "rejected", "by_decision": {"reproduced", "outer_bounds",
//! "rejected"}, "by_check": {"frame", "speed", ...}, "worst_tracks": [{"id", "rejected",
//! "transitions"}]}, "valid": bool}` (`--summary-only` leaves out `tracks`). `valid` comes last
//! because it is known last.
//!
//! Nothing reaches the writer until [`HOLD_BYTES`] of output have accumulated or the input
//! ends, so bad input in a file whose output is smaller than that leaves stdout empty, as
//! everywhere else; past it, the document streams, and bad input found later ends it
//! unfinished (not valid JSON) with the one error line on stderr and exit code 2.

use std::collections::HashMap;
use std::io::Write;

use kinetics2d::state::{State, Trajectory};
use kinetics2d_verify::derive::{DeriveOptions, derive_states};
use kinetics2d_verify::{Check, Decision, Noise, Summary, Track, WORST_TRACKS, WorstTracks};
use serde::Serialize;
use serde::ser::{SerializeStruct, Serializer};

use crate::CliError;
use crate::dataset::{HOLD_SPEED, RawTrack, TrackSource, hold_velocity_headings};
use crate::models::{Model, Transition, model_error};
use crate::progress::Progress;
use crate::scenario::TrackId;

/// Output held back before it streams, bytes (16 MiB).
pub const HOLD_BYTES: usize = 16 << 20;

/// Tracks are verified in chunks of at most this many states (or [`CHUNK_TRACKS`] tracks).
pub const CHUNK_STATES: usize = 1 << 16;

/// The most tracks of one chunk.
pub const CHUNK_TRACKS: usize = 4096;

/// How a run treats its tracks.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Settings {
    /// The dataset's measurement noise.
    pub noise: Noise,
    /// Make headings and speeds from the positions (`--derive`), with this bound on the
    /// participant's `|p''|` (m/s², `--derive-accel`; `None`: the model's own).
    pub derive: Option<Option<f64>>,
    /// Leave the tracks out of the output (`--summary-only`).
    pub summary_only: bool,
}

/// What preparing a track needs, resolved once per run.
#[derive(Debug, Clone, Copy)]
pub struct Prepared {
    noise: Noise,
    derive: Option<DeriveOptions>,
    direction_offset: f64,
}

impl Prepared {
    /// Resolves `settings` for `model`; a warning when the derivation uses the model's own
    /// (loose) acceleration bound of a single-track model.
    ///
    /// # Errors
    /// A [`CliError`] at `--derive` when neither the model nor `--derive-accel` bounds the
    /// acceleration.
    pub fn new(
        model: &Model,
        settings: &Settings,
        warnings: &mut Vec<String>,
    ) -> Result<Self, CliError> {
        let bounds = model.motion_bounds();
        let derive = match settings.derive {
            None => None,
            Some(accel) => {
                let options = DeriveOptions::for_model(bounds, settings.noise.position, accel);
                if !options.accel.is_finite() {
                    return Err(CliError::new(
                        "--derive",
                        format!(
                            "{} bounds no acceleration of its path (it needs an accel_range, or \
                             give --derive-accel M/S2: the participant's largest acceleration, \
                             lateral included)",
                            model.name()
                        ),
                    ));
                }
                if accel.is_none() && !matches!(model, Model::PointMass(_)) {
                    warnings.push(format!(
                        "warning: --derive: the noise of derived speeds uses the model's own \
                         acceleration bound, {:.0} m/s² (lateral at its top speed); \
                         --derive-accel with the participant's is sharper",
                        options.accel
                    ));
                }
                Some(options)
            }
        };
        Ok(Self {
            noise: settings.noise,
            derive,
            direction_offset: bounds.direction_offset.unwrap_or(f64::INFINITY),
        })
    }

    /// The dataset's noise.
    #[must_use]
    pub fn noise(&self) -> Noise {
        self.noise
    }

    /// The per-state noise of `states`: derived from the positions (replacing heading, speed
    /// and velocity), or for headings made from velocities, or none.
    #[must_use]
    pub fn state_noise(&self, states: &mut [State], from_velocity: &[bool]) -> Option<Vec<Noise>> {
        if let Some(options) = &self.derive {
            return Some(derive_states(states, options));
        }
        if !from_velocity.contains(&true) {
            return None;
        }
        hold_velocity_headings(states, from_velocity);
        let dv = self.noise.speed;
        Some(
            states
                .iter()
                .zip(from_velocity)
                .map(|(s, &made)| {
                    let v = s.velocity.length();
                    let heading = if !made {
                        0.0
                    } else if v >= HOLD_SPEED && v > dv {
                        (dv / v).asin() + self.direction_offset
                    } else {
                        f64::INFINITY
                    };
                    Noise {
                        heading,
                        ..Noise::NONE
                    }
                })
                .collect(),
        )
    }

    /// The track to verify.
    ///
    /// # Errors
    /// A [`CliError`] at the track's origin (the readers check frames, so none is expected).
    pub fn track(&self, raw: RawTrack) -> Result<(Track<TrackId>, String), CliError> {
        let RawTrack {
            id,
            origin,
            mut states,
            from_velocity,
        } = raw;
        let state_noise = self.state_noise(&mut states, &from_velocity);
        let trajectory = Trajectory::from_states(states).map_err(|e| model_error(&origin, &e))?;
        Ok((
            Track {
                id,
                trajectory,
                state_noise,
            },
            origin,
        ))
    }
}

/// Output held in memory until [`HOLD_BYTES`], then streamed.
pub struct Held<W: Write> {
    inner: std::io::BufWriter<W>,
    buffer: Vec<u8>,
    spilled: bool,
}

impl<W: Write> Held<W> {
    /// Holds what is written for `inner`.
    pub fn new(inner: W) -> Self {
        Self {
            inner: std::io::BufWriter::with_capacity(1 << 16, inner),
            buffer: Vec::new(),
            spilled: false,
        }
    }

    /// Writes what is held and flushes.
    ///
    /// # Errors
    /// The writer's I/O error.
    pub fn finish(mut self) -> std::io::Result<()> {
        self.inner.write_all(&self.buffer)?;
        self.inner.flush()
    }
}

impl<W: Write> Write for Held<W> {
    fn write(&mut self, data: &[u8]) -> std::io::Result<usize> {
        if self.spilled {
            return self.inner.write(data);
        }
        self.buffer.extend_from_slice(data);
        if self.buffer.len() >= HOLD_BYTES {
            self.inner.write_all(&self.buffer)?;
            self.buffer = Vec::new();
            self.spilled = true;
        }
        Ok(data.len())
    }

    fn flush(&mut self) -> std::io::Result<()> {
        if self.spilled {
            self.inner.flush()
        } else {
            Ok(())
        }
    }
}

/// One track of the output.
#[derive(Serialize)]
struct TrackOut<'a> {
    id: &'a TrackId,
    valid: bool,
    transitions: &'a [Transition],
}

/// One of the worst tracks.
#[derive(Serialize)]
struct WorstOut<'a> {
    id: &'a TrackId,
    rejected: u64,
    transitions: u64,
}

/// Counts per name, an object in the list's order.
struct Counts(Vec<(&'static str, u64)>);

impl Serialize for Counts {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.collect_map(self.0.iter().copied())
    }
}

/// The `summary` object.
pub struct SummaryOut<'a> {
    /// The counts.
    pub summary: &'a Summary,
    /// The worst tracks: id, rejected transitions, transitions.
    pub worst: &'a [(TrackId, u64, u64)],
}

impl Serialize for SummaryOut<'_> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let s = self.summary;
        let mut out = serializer.serialize_struct("Summary", 8)?;
        out.serialize_field("tracks", &s.tracks)?;
        out.serialize_field("valid_tracks", &s.valid_tracks)?;
        out.serialize_field("transitions", &s.transitions)?;
        out.serialize_field("accepted", &s.accepted)?;
        out.serialize_field("rejected", &s.rejected)?;
        let decisions = [
            Decision::Reproduced,
            Decision::OuterBounds,
            Decision::Rejected,
        ];
        out.serialize_field(
            "by_decision",
            &Counts(
                decisions
                    .iter()
                    .map(|d| (d.name(), s.decided(*d)))
                    .collect(),
            ),
        )?;
        out.serialize_field(
            "by_check",
            &Counts(
                Check::ALL
                    .iter()
                    .map(|c| (c.name(), s.rejected_by(*c)))
                    .collect(),
            ),
        )?;
        let worst: Vec<WorstOut<'_>> = self
            .worst
            .iter()
            .map(|(id, rejected, transitions)| WorstOut {
                id,
                rejected: *rejected,
                transitions: *transitions,
            })
            .collect();
        out.serialize_field("worst_tracks", &worst)?;
        out.end()
    }
}

/// Verifies every track of `source` under `model` and writes the document to `out`; returns
/// whether every transition is valid. `position` tells the progress how far the input is read
/// (bytes).
///
/// # Errors
/// A [`CliError`] for bad input (at the line, row, column or field) or an output error.
pub fn run<S: TrackSource + ?Sized, W: Write>(
    model: &Model,
    source: &mut S,
    prepared: &Prepared,
    summary_only: bool,
    out: W,
    progress: &mut Progress,
    position: &dyn Fn() -> usize,
) -> Result<bool, CliError> {
    let io = |e: std::io::Error| CliError::new("output", e.to_string());
    let json = |e: serde_json::Error| CliError::new("output", e.to_string());
    let mut out = Held::new(out);
    if summary_only {
        out.write_all(b"{").map_err(io)?;
    } else {
        out.write_all(b"{\"tracks\":[").map_err(io)?;
    }
    let mut summary = Summary::default();
    let mut worst = WorstTracks::new(WORST_TRACKS);
    let mut worst_ids: HashMap<usize, TrackId> = HashMap::new();
    let mut index = 0usize;
    let mut end = false;
    while !end {
        let mut chunk = Vec::new();
        let mut origins = Vec::new();
        let mut states = 0;
        while states < CHUNK_STATES && chunk.len() < CHUNK_TRACKS {
            let Some(raw) = source.next_track()? else {
                end = true;
                break;
            };
            let (track, origin) = prepared.track(raw)?;
            states += track.trajectory.len();
            chunk.push(track);
            origins.push(origin);
        }
        let verdicts = model
            .verify_tracks(&chunk, &prepared.noise)
            .map_err(|(i, e)| model_error(&origins[i], &e))?;
        for (track, verdict) in chunk.iter().zip(&verdicts) {
            summary.merge(&verdict.summary);
            let rejected = verdict.summary.rejected;
            worst.offer(index, rejected, verdict.summary.transitions);
            if worst.entries().iter().any(|e| e.0 == index) {
                worst_ids.insert(index, track.id.clone());
                worst_ids.retain(|i, _| worst.entries().iter().any(|e| e.0 == *i));
            }
            if !summary_only {
                if index > 0 {
                    out.write_all(b",").map_err(io)?;
                }
                serde_json::to_writer(
                    &mut out,
                    &TrackOut {
                        id: &track.id,
                        valid: rejected == 0,
                        transitions: &verdict.transitions,
                    },
                )
                .map_err(json)?;
            }
            index += 1;
        }
        progress.set(position());
    }
    if index == 0 {
        return Err(CliError::new(
            source.name(),
            "no tracks: the input holds no state",
        ));
    }
    let worst: Vec<(TrackId, u64, u64)> = worst
        .entries()
        .iter()
        .filter_map(|&(i, r, t)| worst_ids.get(&i).map(|id| (id.clone(), r, t)))
        .collect();
    out.write_all(if summary_only {
        b"\"summary\":"
    } else {
        b"],\"summary\":"
    })
    .map_err(io)?;
    serde_json::to_writer(
        &mut out,
        &SummaryOut {
            summary: &summary,
            worst: &worst,
        },
    )
    .map_err(json)?;
    let valid = summary.rejected == 0;
    writeln!(out, ",\"valid\":{valid}}}").map_err(io)?;
    out.finish().map_err(io)?;
    Ok(valid)
}
