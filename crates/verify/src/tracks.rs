//! Many tracks in one run: a dataset's participants verified in parallel, with a summary.
//!
//! A [`Track`] is one participant's recorded trajectory, with an id of the caller's type and,
//! where its speeds and headings were derived from positions ([`crate::derive`]), the noise
//! each state carries beyond the dataset's. [`report_tracks_with`] verifies every track (in
//! parallel over rayon's threads with the `parallel` feature; the output is the same, in the
//! same order, either way) and returns one [`Report`] per track, the [`Summary`] over all of
//! them and the worst tracks ([`WorstTracks`]: the most rejected transitions first).
//! [`report_track_with`] is one track alone: the command line streams a dataset through it in
//! chunks of tracks.

use kinetics2d_state::{Error, Result, Trajectory, frame_interval};

use crate::noise::Noise;
use crate::report::{Report, Summary, Verifier};

/// One participant's recorded trajectory.
#[derive(Debug, Clone, PartialEq)]
pub struct Track<Id> {
    /// The participant's id, as the dataset names it.
    pub id: Id,
    /// Its states, frames increasing.
    pub trajectory: Trajectory,
    /// Per state, noise beyond the dataset's (the bounds of derived speeds and headings,
    /// [`crate::derive::derive_states`]); `None`: none. A transition is checked under the
    /// dataset's noise plus the larger of its two states' ([`Noise::plus`], [`Noise::max`]).
    pub state_noise: Option<Vec<Noise>>,
}

impl<Id> Track<Id> {
    /// A track without per-state noise.
    #[must_use]
    pub fn new(id: Id, trajectory: Trajectory) -> Self {
        Self {
            id,
            trajectory,
            state_noise: None,
        }
    }
}

/// The report of one track under `noise` (plus the track's per-state noise): as
/// [`crate::report_with`] of its trajectory.
///
/// # Errors
/// As [`crate::report_with`]; [`Error::BatchLength`] when `state_noise` does not hold one entry
/// per state.
pub fn report_track_with<V: Verifier, Id>(
    verifier: &V,
    track: &Track<Id>,
    noise: &Noise,
) -> Result<Report<V::Action>> {
    noise.validate()?;
    let states = track.trajectory.states();
    if let Some(extra) = &track.state_noise {
        if extra.len() != states.len() {
            return Err(Error::BatchLength {
                field: "state_noise",
                expected: states.len(),
                got: extra.len(),
            });
        }
    }
    let mut transitions = Vec::with_capacity(states.len().saturating_sub(1));
    let mut valid = true;
    for (k, pair) in states.windows(2).enumerate() {
        let (last, state) = (&pair[0], &pair[1]);
        let interval = frame_interval(last, state)?;
        let t = match &track.state_noise {
            Some(extra) => {
                let widened = noise.plus(&extra[k].max(&extra[k + 1]));
                verifier.check_transition_with(state, last, interval, &widened)?
            }
            None => verifier.check_transition_with(state, last, interval, noise)?,
        };
        valid &= t.valid;
        transitions.push(t);
    }
    Ok(Report { valid, transitions })
}

/// The worst tracks of a run: the `capacity` with the most rejected transitions (ties: the
/// earlier track first), kept while the tracks stream past.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct WorstTracks {
    capacity: usize,
    /// `(index, rejected, transitions)`, most rejected first.
    entries: Vec<(usize, u64, u64)>,
}

impl WorstTracks {
    /// Keeps the `capacity` worst.
    #[must_use]
    pub fn new(capacity: usize) -> Self {
        Self {
            capacity,
            entries: Vec::with_capacity(capacity + 1),
        }
    }

    /// Offers track `index` with `rejected` of its `transitions` rejected (tracks without a
    /// rejection are never worst).
    pub fn offer(&mut self, index: usize, rejected: u64, transitions: u64) {
        if rejected == 0 || self.capacity == 0 {
            return;
        }
        let at = self
            .entries
            .partition_point(|&(i, r, _)| r > rejected || (r == rejected && i < index));
        if at < self.capacity {
            self.entries.insert(at, (index, rejected, transitions));
            self.entries.truncate(self.capacity);
        }
    }

    /// Offers track `index` with its report.
    pub fn offer_report<A>(&mut self, index: usize, report: &Report<A>) {
        let rejected = report.transitions.iter().filter(|t| !t.valid).count() as u64;
        self.offer(index, rejected, report.transitions.len() as u64);
    }

    /// The worst tracks, most rejected first: `(index, rejected, transitions)`.
    #[must_use]
    pub fn entries(&self) -> &[(usize, u64, u64)] {
        &self.entries
    }
}

/// The verdicts over many tracks.
#[derive(Debug, Clone, PartialEq)]
pub struct TracksReport<A> {
    /// One report per track, in the tracks' order.
    pub reports: Vec<Report<A>>,
    /// The counts over every track.
    pub summary: Summary,
    /// The (at most ten) tracks with the most rejected transitions.
    pub worst: WorstTracks,
}

impl<A> TracksReport<A> {
    /// Whether every transition of every track is valid.
    #[must_use]
    pub fn valid(&self) -> bool {
        self.summary.rejected == 0
    }
}

/// The number of worst tracks [`report_tracks_with`] keeps.
pub const WORST_TRACKS: usize = 10;

/// The report of every track under `noise`, in parallel with the `parallel` feature (the
/// same reports in the same order as serially: each track's verdict depends on it alone).
///
/// ```
/// use kinetics2d_state::{State, Trajectory};
/// use kinetics2d_verify::{Noise, Track, report_tracks_with};
/// # use kinetics2d_verify::{Recorded, Violation, Verifier};
/// # struct Slow;
/// # impl Verifier for Slow {
/// #     type Action = ();
/// #     type Found = ();
/// #     fn bounds(&self, t: Recorded<'_>, out: &mut Vec<Violation>) -> Option<()> {
/// #         let d = (t.state.position - t.last.position).length();
/// #         let v = kinetics2d_verify::bound_violation(
/// #             kinetics2d_verify::Check::Displacement, d, 0.0, 1.0, 2.0 * t.noise.position);
/// #         let ok = v.is_none();
/// #         out.extend(v);
/// #         ok.then_some(())
/// #     }
/// # }
/// let track = |id: &str, xs: &[f64]| {
///     let states = xs.iter().enumerate().map(|(k, &x)| State::new(100 * k as i64, x, 0.0, 0.0, 0.0));
///     Track::new(id.to_owned(), Trajectory::from_states(states.collect()).unwrap())
/// };
/// // `Slow` moves at most 1 m per transition (plus twice the position noise).
/// let tracks = [track("a", &[0.0, 1.0, 2.0]), track("b", &[0.0, 1.1, 5.0])];
/// let r = report_tracks_with(&Slow, &tracks, &Noise::new(0.1, 0.0, 0.0)).unwrap();
/// assert_eq!((r.summary.tracks, r.summary.valid_tracks, r.summary.rejected), (2, 1, 1));
/// assert_eq!(r.worst.entries(), [(1, 1, 2)]);
/// assert!(!r.valid());
/// ```
///
/// # Errors
/// The first failing track's error (in track order) as [`Error::Agent`] with the track's
/// index: as [`report_track_with`].
pub fn report_tracks_with<V, Id>(
    verifier: &V,
    tracks: &[Track<Id>],
    noise: &Noise,
) -> Result<TracksReport<V::Action>>
where
    V: Verifier + Sync,
    V::Action: Send,
    Id: Sync,
{
    noise.validate()?;
    let one = |(index, track): (usize, &Track<Id>)| {
        report_track_with(verifier, track, noise).map_err(|source| Error::Agent {
            index,
            source: Box::new(source),
        })
    };
    #[cfg(feature = "parallel")]
    let reports: Vec<Report<V::Action>> = {
        use rayon::prelude::*;
        tracks
            .par_iter()
            .enumerate()
            .map(one)
            .collect::<Result<_>>()?
    };
    #[cfg(not(feature = "parallel"))]
    let reports: Vec<Report<V::Action>> =
        tracks.iter().enumerate().map(one).collect::<Result<_>>()?;
    let mut summary = Summary::default();
    let mut worst = WorstTracks::new(WORST_TRACKS);
    for (index, report) in reports.iter().enumerate() {
        summary.add_report(report);
        worst.offer_report(index, report);
    }
    Ok(TracksReport {
        reports,
        summary,
        worst,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn worst_tracks_keep_the_most_rejected_earliest_first() {
        let mut w = WorstTracks::new(3);
        for (i, r) in [(0, 2), (1, 0), (2, 5), (3, 2), (4, 1), (5, 5), (6, 3)] {
            w.offer(i, r, 10);
        }
        assert_eq!(w.entries(), [(2, 5, 10), (5, 5, 10), (6, 3, 10)]);
        let mut none = WorstTracks::new(0);
        none.offer(0, 3, 3);
        assert!(none.entries().is_empty());
    }
}
