//! Remembered episodes: the evaluation shortcut of docs/model.md section 6 ("Shortcuts
//! that cannot change a result").
//!
//! An episode depends on the chromosome only through the blocks of the states it
//! visits: each step's pose pair fixes the state, the state's block fixes the move. So a
//! chromosome that agrees with an earlier one on every state that earlier episode
//! visited would run it step for step, and its outcome is known without running it. In
//! an evolving population many individuals share those few blocks (half of a
//! generation's episodes after 50 generations, a quarter even in a random one), and the
//! outcome is exactly what running them would give, bit for bit.
//!
//! The same holds for an evolving prey (docs/model.md section 11) through its own
//! visited states: a memo serves one [`Side`], which says whose states it keys on.

use crate::cga::chromosome::Chromosome;
use crate::cga::side::Side;
use crate::world::episode::{EpisodeOutcome, Model, Start};

/// Remembers the episodes already run from one start position.
#[derive(Clone, Debug, Default)]
pub struct EpisodeMemo {
    /// Every episode from a start begins in the same state, so the movement an
    /// individual makes there sorts the remembered episodes into eight buckets, and a
    /// lookup searches one of them.
    first_state: Option<usize>,
    buckets: [MemoBucket; 8],
    /// Episodes answered from memory rather than run, since the memo was made.
    hits: u64,
}

#[derive(Clone, Debug, Default)]
struct MemoBucket {
    entries: Vec<MemoEntry>,
    /// Where the next episode goes once `entries` is full (the oldest is replaced).
    next: usize,
}

#[derive(Clone, Copy, Debug)]
struct MemoEntry {
    visited: u64,
    planes: [u64; 3],
    outcome: EpisodeOutcome,
}

impl EpisodeMemo {
    /// At most this many episodes are remembered per bucket (the oldest give way),
    /// which bounds both the memory and the cost of a lookup.
    const BUCKET_CAPACITY: usize = 128;

    /// Forgets every episode (for a new start position); [`EpisodeMemo::hits`] keeps
    /// counting.
    pub fn clear(&mut self) {
        self.first_state = None;
        for b in &mut self.buckets {
            b.entries.clear();
            b.next = 0;
        }
    }

    /// How many episodes this memo has answered from memory instead of running them,
    /// since it was made: what it saved, for tests and measurements.
    pub fn hits(&self) -> u64 {
        self.hits
    }

    /// The outcome of `controller` (whose [`Chromosome::planes`] are `planes`) from
    /// `start` against the rule prey, run or remembered. A memo serves one start until
    /// it is cleared.
    #[inline]
    pub fn run(
        &mut self,
        model: &Model,
        controller: &Chromosome,
        planes: &[u64; 3],
        start: &Start,
    ) -> EpisodeOutcome {
        self.run_as(model, &Side::default(), controller, planes, start)
    }

    /// The outcome of `individual` (whose [`Chromosome::planes`] are `planes`) on
    /// `side` from `start`, scored for that side ([`Side::run`]), run or remembered. A
    /// memo serves one start and one side until it is cleared.
    #[inline]
    pub fn run_as(
        &mut self,
        model: &Model,
        side: &Side,
        individual: &Chromosome,
        planes: &[u64; 3],
        start: &Start,
    ) -> EpisodeOutcome {
        let first = *self
            .first_state
            .get_or_insert_with(|| side.first_state(model, start));
        let bucket = &mut self.buckets[individual.action(first) as usize];
        let p = planes;
        for e in &bucket.entries {
            if ((e.planes[0] ^ p[0]) | (e.planes[1] ^ p[1]) | (e.planes[2] ^ p[2])) & e.visited == 0
            {
                self.hits += 1;
                return e.outcome;
            }
        }
        let (outcome, visited) = side.run(model, individual, start);
        let entry = MemoEntry {
            visited,
            planes: *p,
            outcome,
        };
        if bucket.entries.len() < Self::BUCKET_CAPACITY {
            bucket.entries.push(entry);
        } else {
            bucket.entries[bucket.next] = entry;
            bucket.next = (bucket.next + 1) % Self::BUCKET_CAPACITY;
        }
        outcome
    }
}
