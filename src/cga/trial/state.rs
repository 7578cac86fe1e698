//! A trial's saveable state: everything that fixes how it goes on (docs/model.md
//! section 8, "Randomness and reproducibility"), so that a run saved anywhere, even in
//! the middle of a generation's evaluation, resumes with the same results as an
//! uninterrupted one.
//!
//! A generation is evaluated twice, in order: on its own starts (what selection uses)
//! and, when due, on the trial's fixed positions (Figure 5). [`TrialState::round`] is
//! the one place that says which of the two the current phase runs; the shares of
//! evaluation handed out ([`TrialState::pending`]) and taken back
//! ([`TrialState::accept`]) follow from it, whether they are evaluated in place or
//! elsewhere.

use crate::cga::batch::BatchError;
use crate::cga::bounds::{check_evaluation, check_history, fixed_due};
use crate::cga::chromosome::Chromosome;
use crate::cga::evaluation::Evaluation;
use crate::cga::random::{trial_rng, GeneratorState, TrialRng};
use crate::cga::record::{GenerationRecord, PopulationStats};
use crate::config::{Config, ConfigError};
use crate::world::episode::{Model, Start};
use serde::{Deserialize, Serialize};

/// Where a trial's evaluation stands.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub(super) enum Phase {
    /// Evaluating the population on the generation's own starts.
    Selection,
    /// Evaluating it on the fixed positions.
    Fixed,
    Done,
}

/// The index in [`TrialState::rounds`] of the evaluation on a generation's own starts.
pub(super) const OWN: usize = 0;
/// The index of the evaluation on the fixed positions: `usize::from(fixed)`, as
/// [`Evaluators`](crate::cga::evaluation::Evaluators) indexes its memos.
pub(super) const FIXED: usize = 1;

/// One of a generation's two evaluations: its starts and each individual's results
/// on them so far.
#[derive(Clone, Debug)]
pub(super) struct Round {
    pub(super) starts: Vec<Start>,
    pub(super) results: Vec<Evaluation>,
}

/// Everything that defines a trial in progress; serialisable, so a run can be saved
/// and resumed with the same results as an uninterrupted one.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(from = "SavedTrial", into = "SavedTrial")]
pub struct TrialState {
    pub config: Config,
    pub seed: u64,
    pub(super) rng: TrialRng,
    pub(super) population: Vec<Chromosome>,
    pub(super) generation: u32,
    pub(super) phase: Phase,
    /// The next individual to evaluate in the current phase.
    pub(super) cursor: usize,
    /// The generation's evaluations: [`OWN`], then [`FIXED`].
    pub(super) rounds: [Round; 2],
    pub(super) history: Vec<GenerationRecord>,
}

impl TrialState {
    /// The evaluation the current phase runs, as an index into `rounds` ([`OWN`] or
    /// [`FIXED`]); None when the trial is done. The one place that says, phase by
    /// phase, which starts are run, which results they fill and (through
    /// `fixed = round == FIXED`) which evaluator and memo serve them.
    pub(super) fn round(&self) -> Option<usize> {
        match self.phase {
            Phase::Selection => Some(OWN),
            Phase::Fixed => Some(FIXED),
            Phase::Done => None,
        }
    }

    /// Up to `count` individuals of the current phase from the cursor, and their
    /// starts: `(fixed, first, individuals, starts)`; None when the trial is done.
    pub(super) fn pending(&self, count: usize) -> Option<(bool, usize, &[Chromosome], &[Start])> {
        let r = self.round()?;
        let hi = (self.cursor + count.max(1)).min(self.config.population);
        let individuals = &self.population[self.cursor..hi];
        Some((r == FIXED, self.cursor, individuals, &self.rounds[r].starts))
    }

    /// Stores the results of individuals `first..` of the current phase; true when
    /// they complete it. Results that are not the ones due, or could not come from
    /// these starts, are refused and change nothing.
    pub(super) fn accept(
        &mut self,
        fixed: bool,
        first: usize,
        results: &[Evaluation],
    ) -> Result<bool, BatchError> {
        let Some(r) = self.round() else {
            return Err(BatchError::new("the trial has already finished"));
        };
        if fixed != (r == FIXED) || first != self.cursor {
            let phase = ["its own starts", "the fixed positions"][r];
            return Err(BatchError::new(format!(
                "generation {} is due for individuals {}.. from {phase}",
                self.generation, self.cursor
            )));
        }
        let n = self.config.population;
        if results.is_empty() || first + results.len() > n {
            return Err(BatchError::new(format!(
                "{} results do not fit a population of {n} from individual {first}",
                results.len(),
            )));
        }
        let round = &mut self.rounds[r];
        let episodes = round.starts.len();
        for (i, e) in results.iter().enumerate() {
            check_evaluation(e, episodes, &self.config).map_err(|why| {
                BatchError::new(format!(
                    "the result for individual {} is not possible: {why}",
                    first + i
                ))
            })?;
        }
        round.results[first..first + results.len()].copy_from_slice(results);
        self.cursor = first + results.len();
        Ok(self.cursor == n)
    }

    /// Checks that the parts of a saved state fit its configuration (which is valid),
    /// its `model` and each other, so that a state no run could be in is refused with
    /// the reason instead of running on in a way no run would (or not at all: a trial
    /// that says it is done but has generations left never moves).
    ///
    /// - Sizes: the population, both evaluations' results and starts.
    /// - The fixed positions are the ones the seed draws (they are drawn first).
    /// - Every start lies in the arena, its headings unit vectors.
    /// - Counters: the generation within the run, the cursor inside the population.
    /// - The phase and the history agree: while selection runs, generations
    ///   0..generation are recorded; while the fixed evaluation runs, the current one
    ///   is recorded too, without its fixed statistics, and only when one is due, its
    ///   record being exactly what its own results give; a finished trial has every
    ///   generation, and nothing left to evaluate.
    /// - Every record and every result the trial will still use is possible
    ///   ([`bounds`](crate::cga::bounds)).
    pub(super) fn check(&self, model: &Model) -> Result<(), ConfigError> {
        let c = &self.config;
        let bad = |what: String| ConfigError::new("saved run", what);
        let mismatch = |what: &str| bad(format!("{what} does not match its configuration"));
        let [own, fixed] = &self.rounds;
        if self.population.len() != c.population
            || own.results.len() != c.population
            || fixed.results.len() != c.population
        {
            return Err(mismatch("population size"));
        }
        if own.starts.len() != c.starts_per_generation || fixed.starts.len() != c.fixed_positions {
            return Err(mismatch("number of start positions"));
        }
        if self.generation > c.generations || self.cursor >= c.population {
            return Err(mismatch("generation counter"));
        }
        if !own
            .starts
            .iter()
            .chain(&fixed.starts)
            .all(|s| model.start_is_legal(s) && unit_headings(s))
        {
            return Err(mismatch("a start position"));
        }
        let mut rng = trial_rng(self.seed);
        if !fixed
            .starts
            .iter()
            .all(|s| *s == model.draw_start(&mut rng))
        {
            return Err(bad(format!(
                "its fixed start positions are not the ones seed {} draws",
                self.seed
            )));
        }
        let g = self.generation as usize;
        let recorded = self.history.len();
        let open_last = self.phase == Phase::Fixed;
        match self.phase {
            Phase::Selection if recorded != g => {
                return Err(bad(format!(
                    "it is evaluating generation {g} on its own starts, so generations 0 to {} \
                     should be recorded, but {recorded} are",
                    g as i64 - 1
                )))
            }
            Phase::Fixed if !fixed_due(c, self.generation) => {
                return Err(bad(format!(
                    "it is evaluating generation {g} on the fixed positions, which are not due then"
                )))
            }
            Phase::Fixed if recorded != g + 1 => {
                return Err(bad(format!(
                    "it is evaluating generation {g} on the fixed positions, so generations 0 \
                     to {g} should be recorded, but {recorded} are"
                )))
            }
            Phase::Done if g != c.generations as usize || recorded != g + 1 || self.cursor != 0 => {
                return Err(bad(format!(
                    "it says it is done at generation {g} of {} with {recorded} generations \
                     recorded",
                    c.generations
                )))
            }
            _ => {}
        }
        check_history(&self.history, c, open_last).map_err(bad)?;
        let used = |r: &Round, n: usize| -> Result<(), ConfigError> {
            for (i, e) in r.results[..n].iter().enumerate() {
                check_evaluation(e, r.starts.len(), c)
                    .map_err(|why| bad(format!("the result of individual {i}: {why}")))?;
            }
            Ok(())
        };
        match self.phase {
            Phase::Selection => used(own, self.cursor)?,
            Phase::Fixed => {
                used(own, c.population)?;
                used(fixed, self.cursor)?;
                // The current generation's record is what its own results give.
                let stats = PopulationStats::of(&own.results);
                let last = &self.history[g];
                if last.fixed.is_some()
                    || last.stats != stats
                    || last.best_chromosome != self.population[stats.best_index]
                {
                    return Err(bad(format!(
                        "the record of generation {g} is not what its results give"
                    )));
                }
            }
            Phase::Done => {}
        }
        Ok(())
    }
}

/// Whether both of a start's headings are unit vectors, as every drawn or typed start
/// has (a saved one could hold any two numbers).
fn unit_headings(s: &Start) -> bool {
    [s.predator.heading, s.prey.heading]
        .iter()
        .all(|h| (h.x * h.x + h.y * h.y - 1.0).abs() < 1e-9)
}

/// A trial's state as every saved run holds it: each evaluation's starts and results
/// under their own names, and the generator as its [`GeneratorState`].
#[derive(Clone, Serialize, Deserialize)]
struct SavedTrial {
    config: Config,
    seed: u64,
    rng: GeneratorState,
    fixed_starts: Vec<Start>,
    starts: Vec<Start>,
    population: Vec<Chromosome>,
    generation: u32,
    phase: Phase,
    cursor: usize,
    selection: Vec<Evaluation>,
    fixed: Vec<Evaluation>,
    history: Vec<GenerationRecord>,
}

impl From<TrialState> for SavedTrial {
    fn from(s: TrialState) -> Self {
        let [own, fixed] = s.rounds;
        SavedTrial {
            config: s.config,
            seed: s.seed,
            rng: GeneratorState::of(&s.rng),
            fixed_starts: fixed.starts,
            starts: own.starts,
            population: s.population,
            generation: s.generation,
            phase: s.phase,
            cursor: s.cursor,
            selection: own.results,
            fixed: fixed.results,
            history: s.history,
        }
    }
}

impl From<SavedTrial> for TrialState {
    fn from(s: SavedTrial) -> Self {
        TrialState {
            config: s.config,
            seed: s.seed,
            rng: s.rng.generator(),
            population: s.population,
            generation: s.generation,
            phase: s.phase,
            cursor: s.cursor,
            rounds: [
                Round {
                    starts: s.starts,
                    results: s.selection,
                },
                Round {
                    starts: s.fixed_starts,
                    results: s.fixed,
                },
            ],
            history: s.history,
        }
    }
}
