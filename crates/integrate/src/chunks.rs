//! Cutting a structure-of-arrays batch into chunks of agents, serially or across threads.

/// A batch of agents, stored as columns, that can be cut at an agent index.
///
/// Every model's batch view implements it by splitting each of its columns at the same index, so
/// a chunk is again a batch of consecutive agents.
pub trait Columns: Sized + Send {
    /// The number of agents.
    fn len(&self) -> usize;

    /// Whether there is no agent.
    fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Agents `[0, mid)` and `[mid, len)`.
    #[must_use]
    fn split_at(self, mid: usize) -> (Self, Self);
}

/// Agents per chunk of a parallel batch: big enough that a chunk's work (about 40 µs for a
/// kinematic RK4 step of 256 agents) dwarfs rayon's cost of a task, small enough that 4096 agents
/// make sixteen chunks, which two threads share evenly (with four chunks of 1024, two threads
/// gave 1.15x to 1.4x on a batch of 4096, with sixteen 1.8x).
pub const PARALLEL_CHUNK: usize = 256;

/// Runs `f` on chunks of `batch` that together cover it, in parallel on the current rayon pool.
///
/// The batch is halved recursively (`rayon::join`) at multiples of `chunk` until a piece has at
/// most `chunk` agents. Which chunk an agent lands in depends only on its index, `chunk` and the
/// batch length, never on the number of threads; and the models compute every agent
/// independently of the others, so the results are the same on any number of threads.
#[cfg(feature = "parallel")]
pub fn par_for_each_chunk<C, F>(batch: C, chunk: usize, f: &F)
where
    C: Columns,
    F: Fn(C) + Sync,
{
    let chunk = chunk.max(1);
    let n = batch.len();
    if n <= chunk {
        f(batch);
        return;
    }
    // Half the chunks (rounded up) to the left.
    let mid = n.div_ceil(chunk).div_ceil(2) * chunk;
    let (left, right) = batch.split_at(mid);
    rayon::join(
        || par_for_each_chunk(left, chunk, f),
        || par_for_each_chunk(right, chunk, f),
    );
}

#[cfg(all(test, feature = "parallel"))]
mod tests {
    use super::*;
    use std::sync::Mutex;

    struct Span(usize, usize);

    impl Columns for Span {
        fn len(&self) -> usize {
            self.1 - self.0
        }
        fn split_at(self, mid: usize) -> (Self, Self) {
            (Span(self.0, self.0 + mid), Span(self.0 + mid, self.1))
        }
    }

    #[test]
    fn chunks_cover_the_batch_at_chunk_boundaries() {
        for n in [0, 1, 5, 1024, 1025, 4096, 5000] {
            let seen = Mutex::new(Vec::new());
            par_for_each_chunk(Span(0, n), 1024, &|s: Span| {
                seen.lock().unwrap().push((s.0, s.1));
            });
            let mut seen = seen.into_inner().unwrap();
            seen.sort_unstable();
            let mut next = 0;
            for (start, end) in seen {
                assert_eq!(start, next);
                assert!(start % 1024 == 0 && end - start <= 1024);
                next = end;
            }
            assert_eq!(next, n);
        }
    }
}
