//! The sub-step schedule: `interval / delta_t` sub-steps of `delta_t`, then the remainder.

#[cfg(doc)]
use kinetics2d_state::Error;
use kinetics2d_state::{
    Action, PhysicsModel, Result, State, advance_frame, check_milliseconds, normalize_delta_t,
    resolve_interval,
};

/// What every model's step does before it moves anything: `state` and `action` checked (naming
/// the field) and the interval resolved against the model's default, giving the output frame
/// and the sub-step schedule.
///
/// # Errors
/// [`Error::NonFinite`] for a non-finite number in the state or the action,
/// [`Error::InvalidMilliseconds`] for a zero interval, [`Error::FrameOverflow`].
pub fn begin_step<M: PhysicsModel>(
    model: &M,
    state: &State,
    action: &M::Action,
    interval: Option<u32>,
) -> Result<(i64, Schedule)> {
    state.validate()?;
    action.validate()?;
    let interval = resolve_interval(interval, model.interval())?;
    let frame = advance_frame(state.frame, interval)?;
    Ok((frame, Schedule::with_delta_t(interval, model.delta_t())?))
}

/// How one step of `interval` ms is cut into sub-steps.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Schedule {
    interval_ms: u32,
    delta_t_ms: u32,
}

impl Schedule {
    /// The schedule of an `interval` ms step with a requested sub-step `delta_t` (normalised
    /// by [`normalize_delta_t`]).
    ///
    /// # Errors
    /// [`Error::InvalidMilliseconds`] for an interval of 0 ms.
    pub fn new(interval: u32, delta_t: Option<i64>) -> Result<Self> {
        Ok(Self {
            interval_ms: check_milliseconds("interval", interval)?,
            delta_t_ms: normalize_delta_t(delta_t, interval),
        })
    }

    /// The schedule of an `interval` ms step with an already normalised sub-step.
    ///
    /// # Errors
    /// [`Error::InvalidMilliseconds`] for an interval or a sub-step of 0 ms.
    pub fn with_delta_t(interval: u32, delta_t: u32) -> Result<Self> {
        Ok(Self {
            interval_ms: check_milliseconds("interval", interval)?,
            delta_t_ms: check_milliseconds("delta_t", delta_t)?,
        })
    }

    /// The step's interval, ms.
    #[must_use]
    pub fn interval_ms(self) -> u32 {
        self.interval_ms
    }

    /// The full sub-step, ms.
    #[must_use]
    pub fn delta_t_ms(self) -> u32 {
        self.delta_t_ms
    }

    /// Number of full sub-steps, `interval / delta_t`.
    #[must_use]
    pub fn full_steps(self) -> u32 {
        self.interval_ms / self.delta_t_ms
    }

    /// The remainder sub-step, ms (0 when `delta_t` divides the interval).
    #[must_use]
    pub fn remainder_ms(self) -> u32 {
        self.interval_ms % self.delta_t_ms
    }

    /// Number of sub-steps, the remainder included.
    #[must_use]
    pub fn len(self) -> u32 {
        self.full_steps() + u32::from(self.remainder_ms() > 0)
    }

    /// Whether the schedule has no sub-step (never: the interval is at least 1 ms).
    #[must_use]
    pub fn is_empty(self) -> bool {
        self.len() == 0
    }

    /// The step's interval, s.
    #[must_use]
    pub fn seconds(self) -> f64 {
        f64::from(self.interval_ms) / 1000.0
    }

    /// The longest sub-step, s: the full sub-step (`delta_t ≤ interval`, so there is one).
    #[must_use]
    pub fn max_h(self) -> f64 {
        f64::from(self.delta_t_ms) / 1000.0
    }

    /// The shortest sub-step, s: the remainder when there is one, else the full sub-step.
    #[must_use]
    pub fn min_h(self) -> f64 {
        match self.remainder_ms() {
            0 => self.max_h(),
            r => f64::from(r) / 1000.0,
        }
    }

    /// The sub-steps in runs of at most `size` of equal length: `(first, h, count)` with the
    /// index of the run's first sub-step, the length in seconds and the number of sub-steps.
    /// The full sub-steps come in runs starting at 0, `size`, `2 size`, ..., then the remainder
    /// as a run of one. A `size` of 0 is taken as 1.
    ///
    /// ```
    /// use kinetics2d_integrate::Schedule;
    /// let runs: Vec<_> = Schedule::new(103, None).unwrap().chunks(16).collect();
    /// assert_eq!(runs, [(0, 0.005, 16), (16, 0.005, 4), (20, 0.003, 1)]);
    /// ```
    #[must_use]
    pub fn chunks(self, size: usize) -> Chunks {
        Chunks {
            size: size.max(1),
            next: 0,
            full: self.full_steps() as usize,
            h: self.max_h(),
            remainder: f64::from(self.remainder_ms()) / 1000.0,
        }
    }

    /// The sub-step lengths in seconds, in order: the full ones, then the remainder.
    #[must_use]
    pub fn iter(self) -> SubSteps {
        SubSteps {
            full_left: self.full_steps(),
            h: f64::from(self.delta_t_ms) / 1000.0,
            remainder: f64::from(self.remainder_ms()) / 1000.0,
        }
    }
}

impl IntoIterator for Schedule {
    type Item = f64;
    type IntoIter = SubSteps;
    fn into_iter(self) -> SubSteps {
        self.iter()
    }
}

/// Iterator over a [`Schedule`]'s sub-step lengths, s.
#[derive(Debug, Clone)]
pub struct SubSteps {
    full_left: u32,
    h: f64,
    remainder: f64,
}

impl Iterator for SubSteps {
    type Item = f64;
    #[inline]
    fn next(&mut self) -> Option<f64> {
        if self.full_left > 0 {
            self.full_left -= 1;
            Some(self.h)
        } else if self.remainder > 0.0 {
            let r = self.remainder;
            self.remainder = 0.0;
            Some(r)
        } else {
            None
        }
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        let n = self.full_left as usize + usize::from(self.remainder > 0.0);
        (n, Some(n))
    }
}

impl ExactSizeIterator for SubSteps {}

/// Iterator over a [`Schedule`]'s runs of equal sub-steps ([`Schedule::chunks`]).
#[derive(Debug, Clone)]
pub struct Chunks {
    size: usize,
    next: usize,
    full: usize,
    h: f64,
    remainder: f64,
}

impl Iterator for Chunks {
    type Item = (usize, f64, usize);
    #[inline]
    fn next(&mut self) -> Option<(usize, f64, usize)> {
        let first = self.next;
        if first < self.full {
            let count = self.size.min(self.full - first);
            self.next += count;
            Some((first, self.h, count))
        } else if self.remainder > 0.0 {
            let r = self.remainder;
            self.remainder = 0.0;
            self.next += 1;
            Some((first, r, 1))
        } else {
            None
        }
    }
}
