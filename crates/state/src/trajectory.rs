//! A sequence of states ordered by strictly increasing frame.

use crate::error::{Error, Result};
use crate::state::State;

/// States ordered by strictly increasing frame (ms).
///
/// A trajectory may have gaps (uneven frame steps); [`Trajectory::frame_step`] tells whether
/// its frequency is stable.
#[derive(Debug, Clone, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(try_from = "Vec<State>", into = "Vec<State>"))]
pub struct Trajectory {
    states: Vec<State>,
    /// `Some(step)` while every consecutive frame difference equals `step`; `None` once they
    /// differ or while fewer than two states are stored.
    step: Option<i64>,
    stable: bool,
}

impl Trajectory {
    /// An empty trajectory.
    #[must_use]
    pub fn new() -> Self {
        Self {
            states: Vec::new(),
            step: None,
            stable: true,
        }
    }

    /// An empty trajectory with room for `capacity` states.
    #[must_use]
    pub fn with_capacity(capacity: usize) -> Self {
        Self {
            states: Vec::with_capacity(capacity),
            step: None,
            stable: true,
        }
    }

    /// Builds a trajectory from states already in frame order.
    ///
    /// # Errors
    /// [`Error::NonIncreasingFrame`] at the first state whose frame does not increase.
    pub fn from_states(states: Vec<State>) -> Result<Self> {
        let mut trajectory = Self::with_capacity(states.len());
        for state in states {
            trajectory.push(state)?;
        }
        Ok(trajectory)
    }

    /// Appends a state.
    ///
    /// # Errors
    /// [`Error::NonIncreasingFrame`] if its frame is not greater than the last one's; the
    /// trajectory is unchanged then.
    pub fn push(&mut self, state: State) -> Result<()> {
        if let Some(last) = self.states.last() {
            if state.frame <= last.frame {
                return Err(Error::NonIncreasingFrame {
                    index: self.states.len(),
                    frame: state.frame,
                    previous: last.frame,
                });
            }
            // Frames increase strictly, so the difference is positive; it cannot overflow
            // unless the frames span more than i64::MAX ms, which saturates harmlessly.
            let step = state.frame.saturating_sub(last.frame);
            match self.step {
                None if self.states.len() == 1 => self.step = Some(step),
                Some(s) if s != step => self.stable = false,
                _ => {}
            }
        }
        self.states.push(state);
        Ok(())
    }

    /// The states, in frame order.
    #[must_use]
    pub fn states(&self) -> &[State] {
        &self.states
    }

    /// Number of states.
    #[must_use]
    pub fn len(&self) -> usize {
        self.states.len()
    }

    /// Whether there is no state.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.states.is_empty()
    }

    /// The first state.
    #[must_use]
    pub fn first(&self) -> Option<&State> {
        self.states.first()
    }

    /// The last state.
    #[must_use]
    pub fn last(&self) -> Option<&State> {
        self.states.last()
    }

    /// The state at `frame`, if there is one (binary search).
    #[must_use]
    pub fn at_frame(&self, frame: i64) -> Option<&State> {
        self.states
            .binary_search_by_key(&frame, |s| s.frame)
            .ok()
            .map(|i| &self.states[i])
    }

    /// Whether every consecutive frame difference is the same (true for fewer than 3 states).
    #[must_use]
    pub fn is_stable_frequency(&self) -> bool {
        self.stable
    }

    /// The common frame difference in ms when the frequency is stable and there are at least
    /// two states.
    #[must_use]
    pub fn frame_step(&self) -> Option<i64> {
        if self.stable { self.step } else { None }
    }

    /// Frames per second when the frequency is stable (`1000 / frame_step`).
    #[must_use]
    pub fn fps(&self) -> Option<f64> {
        self.frame_step().map(|step| 1000.0 / step as f64)
    }

    /// Consecutive pairs `(previous, next)`, in frame order.
    #[must_use]
    pub fn pairs(&self) -> Pairs<'_> {
        Pairs {
            inner: self.states.windows(2),
        }
    }

    /// Iterates over the states in frame order.
    pub fn iter(&self) -> core::slice::Iter<'_, State> {
        self.states.iter()
    }

    /// Consumes the trajectory and returns its states.
    #[must_use]
    pub fn into_states(self) -> Vec<State> {
        self.states
    }
}

impl TryFrom<Vec<State>> for Trajectory {
    type Error = Error;
    fn try_from(states: Vec<State>) -> Result<Self> {
        Self::from_states(states)
    }
}

impl From<Trajectory> for Vec<State> {
    fn from(trajectory: Trajectory) -> Self {
        trajectory.states
    }
}

impl<'a> IntoIterator for &'a Trajectory {
    type Item = &'a State;
    type IntoIter = core::slice::Iter<'a, State>;
    fn into_iter(self) -> Self::IntoIter {
        self.states.iter()
    }
}

/// Iterator over consecutive `(previous, next)` state pairs of a [`Trajectory`].
#[derive(Debug, Clone)]
pub struct Pairs<'a> {
    inner: core::slice::Windows<'a, State>,
}

impl<'a> Iterator for Pairs<'a> {
    type Item = (&'a State, &'a State);
    fn next(&mut self) -> Option<Self::Item> {
        self.inner.next().map(|w| (&w[0], &w[1]))
    }
    fn size_hint(&self) -> (usize, Option<usize>) {
        self.inner.size_hint()
    }
}

impl ExactSizeIterator for Pairs<'_> {}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(frame: i64) -> State {
        State::new(frame, frame as f64, 0.0, 0.0, 1.0)
    }

    #[test]
    fn refuses_non_increasing_frames() {
        let mut t = Trajectory::new();
        t.push(at(0)).unwrap();
        t.push(at(100)).unwrap();
        assert_eq!(
            t.push(at(100)),
            Err(Error::NonIncreasingFrame {
                index: 2,
                frame: 100,
                previous: 100
            })
        );
        assert!(t.push(at(50)).is_err());
        assert_eq!(t.len(), 2);
        assert!(Trajectory::from_states(vec![at(10), at(5)]).is_err());
    }

    #[test]
    fn stable_frequency() {
        let t = Trajectory::from_states(vec![at(0), at(100), at(200)]).unwrap();
        assert!(t.is_stable_frequency());
        assert_eq!(t.frame_step(), Some(100));
        assert_eq!(t.fps(), Some(10.0));
        let t = Trajectory::from_states(vec![at(0), at(100), at(250)]).unwrap();
        assert!(!t.is_stable_frequency());
        assert_eq!(t.frame_step(), None);
        let t = Trajectory::from_states(vec![at(0)]).unwrap();
        assert!(t.is_stable_frequency());
        assert_eq!(t.frame_step(), None);
    }

    #[test]
    fn pairs_walk_consecutive_states() {
        let t = Trajectory::from_states(vec![at(0), at(100), at(250)]).unwrap();
        let frames: Vec<_> = t.pairs().map(|(a, b)| (a.frame, b.frame)).collect();
        assert_eq!(frames, vec![(0, 100), (100, 250)]);
        assert_eq!(t.pairs().len(), 2);
        assert_eq!(Trajectory::new().pairs().count(), 0);
        assert_eq!(t.at_frame(100).map(State::x), Some(100.0));
        assert!(t.at_frame(101).is_none());
    }
}
