//! A trial's phase shared between two evaluators: the protocol by which a Web Worker
//! with no trial of its own left helps another's (the page's "As fast as possible").
//!
//! The trial hands out the first individuals due in its current phase
//! ([`SharedTrial::share`], a [`Batch`] for the helper), evaluates the rest itself
//! ([`SharedTrial::evaluate_rest`]) and takes both in, the helper's first and its own
//! after, in population order ([`SharedTrial::complete_shared`]): the same bits as
//! evaluating the whole phase in place, since evaluation draws nothing. The helper's
//! reply is untrusted: results that are not as many as were shared, or not the ones
//! due, are refused and change nothing.

use super::Trial;
use crate::cga::batch::{Batch, BatchError, BatchKey};
use crate::cga::evaluation::Evaluation;
use std::fmt;

/// Trial `index` of a run, whose phases can be shared with a helper.
#[derive(Clone, Debug)]
pub struct SharedTrial {
    index: u32,
    trial: Trial,
    /// The phase being shared: how many individuals went to the helper, and the
    /// results of the rest, evaluated here.
    shared: usize,
    own: Vec<Evaluation>,
}

/// Why a shared phase's results were refused.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ShareError {
    /// The helper sent another number of results than individuals were shared.
    Count { sent: usize, shared: usize },
    /// Every generation is done.
    Finished,
    /// Results that are not the ones due.
    Refused(BatchError),
}

impl fmt::Display for ShareError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ShareError::Count { sent, shared } => {
                write!(
                    f,
                    "The helper sent {sent} results for {shared} individuals."
                )
            }
            ShareError::Finished => write!(f, "The trial has already finished."),
            ShareError::Refused(e) => write!(f, "The shared phase was not taken: {e}."),
        }
    }
}

impl std::error::Error for ShareError {}

impl SharedTrial {
    /// Trial `index` (0-based) of its run, nothing shared yet.
    pub fn new(index: u32, trial: Trial) -> SharedTrial {
        SharedTrial {
            index,
            trial,
            shared: 0,
            own: Vec::new(),
        }
    }

    /// The trial's index in its run, 0-based.
    pub fn index(&self) -> u32 {
        self.index
    }

    pub fn trial(&self) -> &Trial {
        &self.trial
    }

    /// The trial, to run on by itself.
    pub fn trial_mut(&mut self) -> &mut Trial {
        &mut self.trial
    }

    /// Individuals of the current phase not yet evaluated (0 once done).
    pub fn phase_left(&self) -> usize {
        self.trial
            .pending(usize::MAX)
            .map_or(0, |p| p.individuals.len())
    }

    /// The first `count` individuals due in the current phase, for the helper; None
    /// when the trial is done.
    pub fn share(&mut self, count: usize) -> Option<Batch<'_>> {
        let due = self.trial.pending(count)?;
        self.shared = due.individuals.len();
        Some(Batch {
            key: BatchKey {
                trial: self.index,
                generation: self.trial.generation(),
                role: due.side.role(),
                fixed: due.fixed,
                first: due.first,
                len: due.individuals.len(),
            },
            side: due.side,
            individuals: due.individuals,
            starts: due.starts,
        })
    }

    /// Evaluates here the rest of the current phase, past the `count` individuals
    /// shared (0: the whole phase), keeping the results for
    /// [`SharedTrial::complete_shared`].
    pub fn evaluate_rest(&mut self, count: usize) {
        self.shared = count;
        self.own = self.trial.evaluate_after(count).unwrap_or_default();
    }

    /// Takes in the helper's results for the individuals shared, then this trial's
    /// for the rest; true when they complete the generation. Results that are not
    /// those due are refused, changing nothing.
    pub fn complete_shared(&mut self, helper: &[Evaluation]) -> Result<bool, ShareError> {
        if helper.len() != self.shared {
            return Err(ShareError::Count {
                sent: helper.len(),
                shared: self.shared,
            });
        }
        let Some(due) = self.trial.pending(1) else {
            return Err(ShareError::Finished);
        };
        let (role, fixed, first) = (due.side.role(), due.fixed, due.first);
        let mut done = false;
        if !helper.is_empty() {
            done = self
                .trial
                .deliver(role, fixed, first, helper)
                .map_err(ShareError::Refused)?;
        }
        let own = std::mem::take(&mut self.own);
        if !own.is_empty() {
            done = self
                .trial
                .deliver(role, fixed, first + helper.len(), &own)
                .map_err(ShareError::Refused)?;
        }
        self.shared = 0;
        Ok(done)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cga::batch::BatchEvaluator;
    use crate::cga::coevolution::Setup;
    use crate::Config;

    fn config() -> Config {
        Config {
            population: 10,
            generations: 3,
            starts_per_generation: 2,
            steps: 25,
            fixed_positions: 3,
            fixed_interval: 2,
            ..Config::default()
        }
    }

    /// Every phase shared, a few individuals to the helper and the rest evaluated
    /// here, gives the trial of evaluating in place, bit for bit, in both setups.
    #[test]
    fn a_trial_shared_phase_by_phase_is_the_trial_run_in_place() {
        for setup in [Setup::default(), Setup::Coevolution] {
            let mut alone = Trial::with_setup(config(), 9, setup).unwrap();
            alone.run(|_| {});
            let mut shared = SharedTrial::new(0, Trial::with_setup(config(), 9, setup).unwrap());
            let mut helper = BatchEvaluator::new(&config()).unwrap();
            let mut generations = 0;
            for count in (1..).map(|k| k % 4) {
                let Some(batch) = shared.share(count) else {
                    break;
                };
                let results = helper.evaluate_batch(&batch).to_vec();
                shared.evaluate_rest(results.len());
                generations += u32::from(shared.complete_shared(&results).unwrap());
            }
            assert!(shared.trial().is_done());
            assert_eq!(generations, 4);
            assert_eq!(shared.trial().fingerprint(), alone.fingerprint());
            assert_eq!(shared.phase_left(), 0);
            assert_eq!(shared.complete_shared(&[]), Err(ShareError::Finished));
        }
    }

    #[test]
    fn a_reply_of_another_count_or_other_results_is_refused_and_changes_nothing() {
        let mut shared = SharedTrial::new(2, Trial::new(config(), 4).unwrap());
        let before = shared.trial().fingerprint();
        let batch = shared.share(3).unwrap();
        assert_eq!((batch.key.trial, batch.key.first, batch.key.len), (2, 0, 3));
        let mut results = BatchEvaluator::new(&config())
            .unwrap()
            .evaluate_batch(&batch)
            .to_vec();
        shared.evaluate_rest(3);
        assert_eq!(
            shared
                .complete_shared(&results[..2])
                .unwrap_err()
                .to_string(),
            "The helper sent 2 results for 3 individuals."
        );
        results[0].episodes += 1;
        let e = shared.complete_shared(&results).unwrap_err().to_string();
        assert!(e.starts_with("The shared phase was not taken: "), "{e}");
        assert_eq!(shared.trial().fingerprint(), before);
        assert_eq!(shared.phase_left(), 10);
    }
}
