//! A trial's saveable state: everything that fixes how it goes on (docs/model.md
//! section 8, "Randomness and reproducibility"), so that a run saved anywhere, even in
//! the middle of a generation's evaluation, resumes with the same results as an
//! uninterrupted one.
//!
//! A generation is evaluated in phases, in order: each population on the generation's
//! own starts (what selection uses), then, when due, each on the trial's fixed positions
//! (Figure 5). The paper's trial has one population, a co-evolution two (docs/model.md
//! section 10). [`TrialState::round`] is the one place that says which evaluation and
//! which population the current phase runs; the shares of evaluation handed out
//! ([`TrialState::pending`]) and taken back ([`TrialState::accept`]) follow from it,
//! whether they are evaluated in place or elsewhere. Its saved form is in `saved`.

use crate::cga::batch::BatchError;
use crate::cga::bounds::{check_evaluation, check_history, fixed_due};
use crate::cga::chromosome::Chromosome;
use crate::cga::coevolution::Setup;
use crate::cga::evaluation::Evaluation;
use crate::cga::random::{trial_rng, TrialRng};
use crate::cga::record::{GenerationRecord, PopulationStats};
use crate::cga::side::{Role, Side};
use crate::config::{Config, ConfigError};
use crate::world::episode::{Model, Start};
use serde::{Deserialize, Serialize};

/// Where a trial's evaluation stands.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub(super) enum Phase {
    /// Evaluating a population on the generation's own starts.
    Selection,
    /// Evaluating it on the fixed positions.
    Fixed,
    Done,
}

/// The index in [`TrialState::starts`] and [`Lineage::results`] of the evaluation on a
/// generation's own starts.
pub(super) const OWN: usize = 0;
/// The index of the evaluation on the fixed positions: `usize::from(fixed)`, as
/// [`Evaluators`](crate::cga::evaluation::Evaluators) indexes its memos.
pub(super) const FIXED: usize = 1;

/// One population of a trial and what the trial has recorded of it.
#[derive(Clone, Debug)]
pub(super) struct Lineage {
    pub(super) population: Vec<Chromosome>,
    /// Each individual's results so far on the generation's starts ([`OWN`]) and on the
    /// fixed positions ([`FIXED`]).
    pub(super) results: [Vec<Evaluation>; 2],
    /// One record per generation evaluated on its own starts.
    pub(super) history: Vec<GenerationRecord>,
}

/// The share of evaluation that is due: up to a requested number of individuals of
/// the current phase, from the cursor, with the side they are on and their starts.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Pending<'a> {
    pub(crate) side: Side,
    pub(crate) fixed: bool,
    pub(crate) first: usize,
    pub(crate) individuals: &'a [Chromosome],
    pub(crate) starts: &'a [Start],
}

/// Everything that defines a trial in progress; serialisable, so a run can be saved
/// and resumed with the same results as an uninterrupted one.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(from = "super::saved::SavedTrial", into = "super::saved::SavedTrial")]
pub struct TrialState {
    pub config: Config,
    pub seed: u64,
    /// What the trial evolves: one population (the paper's, by default) or two.
    pub(super) setup: Setup,
    pub(super) rng: TrialRng,
    pub(super) generation: u32,
    pub(super) phase: Phase,
    /// The population the current phase evaluates: an index into `lineages`.
    pub(super) evaluating: usize,
    /// The next individual to evaluate in the current phase.
    pub(super) cursor: usize,
    /// The generation's own starts ([`OWN`]) and the trial's fixed positions
    /// ([`FIXED`]), shared by every population.
    pub(super) starts: [Vec<Start>; 2],
    /// One per role of the setup, in its order.
    pub(super) lineages: Vec<Lineage>,
}

impl TrialState {
    /// The evaluation the current phase runs, as `(round, population)`: an index into
    /// `starts` and each lineage's `results` ([`OWN`] or [`FIXED`]), and one into
    /// `lineages`; None when the trial is done. The one place that says, phase by
    /// phase, which starts are run, which results they fill and (through
    /// `fixed = round == FIXED` and the population's side) which evaluator and memo
    /// serve them.
    pub(super) fn round(&self) -> Option<(usize, usize)> {
        match self.phase {
            Phase::Selection => Some((OWN, self.evaluating)),
            Phase::Fixed => Some((FIXED, self.evaluating)),
            Phase::Done => None,
        }
    }

    /// How far the trial has got, in the order its evaluation goes: generation, phase
    /// (selection, fixed, done), population, individual. A later state of the same
    /// trial is never lower.
    pub(super) fn position(&self) -> (u32, u8, usize, usize) {
        let phase = match self.phase {
            Phase::Selection => 0,
            Phase::Fixed => 1,
            Phase::Done => 2,
        };
        (self.generation, phase, self.evaluating, self.cursor)
    }

    /// Whether every population's records here begin with `earlier`'s, as they do in a
    /// later state of the same trial.
    pub(super) fn extends(&self, earlier: &TrialState) -> bool {
        self.lineages.len() == earlier.lineages.len()
            && self
                .lineages
                .iter()
                .zip(&earlier.lineages)
                .all(|(l, e)| l.history.starts_with(&e.history))
    }

    /// The role of population `p`.
    pub(super) fn role(&self, p: usize) -> Role {
        self.setup.roles()[p]
    }

    /// The side population `p` is on in the current generation (its opponent);
    /// None only in a state that does not hold together, which `check` refuses.
    pub(super) fn side(&self, p: usize) -> Option<Side> {
        self.setup.side(p, self.generation, |q, g| {
            let record = self.lineages.get(q)?.history.get(g as usize)?;
            Some(record.best_chromosome)
        })
    }

    /// Up to `count` individuals of the current phase from the cursor, and their
    /// side and starts; None when the trial is done.
    pub(super) fn pending(&self, count: usize) -> Option<Pending<'_>> {
        let (r, p) = self.round()?;
        let hi = (self.cursor + count.max(1)).min(self.config.population);
        Some(Pending {
            side: self.side(p)?,
            fixed: r == FIXED,
            first: self.cursor,
            individuals: &self.lineages[p].population[self.cursor..hi],
            starts: &self.starts[r],
        })
    }

    /// Stores the results of individuals `first..` of the current phase (of the
    /// population of `role`); true when they complete it. Results that are not the ones
    /// due, or could not come from these starts, are refused and change nothing.
    pub(super) fn accept(
        &mut self,
        role: Role,
        fixed: bool,
        first: usize,
        results: &[Evaluation],
    ) -> Result<bool, BatchError> {
        let Some((r, p)) = self.round() else {
            return Err(BatchError::new("the trial has already finished"));
        };
        if fixed != (r == FIXED) || first != self.cursor || role != self.role(p) {
            let phase = ["its own starts", "the fixed positions"][r];
            let whose = match self.setup {
                Setup::Coevolution => format!("the {} population's ", self.role(p).name()),
                Setup::One(_) => String::new(),
            };
            return Err(BatchError::new(format!(
                "generation {} is due for {whose}individuals {}.. from {phase}",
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
        let episodes = self.starts[r].len();
        for (i, e) in results.iter().enumerate() {
            check_evaluation(e, episodes, &self.config).map_err(|why| {
                BatchError::new(format!(
                    "the result for individual {} is not possible: {why}",
                    first + i
                ))
            })?;
        }
        self.lineages[p].results[r][first..first + results.len()].copy_from_slice(results);
        self.cursor = first + results.len();
        Ok(self.cursor == n)
    }

    /// Checks that the parts of a saved state fit its configuration (which is valid),
    /// its setup and its `model`.
    pub(super) fn check(&self, model: &Model) -> Result<(), ConfigError> {
        let c = &self.config;
        let bad = |what: &str| {
            ConfigError::new(
                "saved run",
                format!("{what} does not match its configuration"),
            )
        };
        if self.lineages.len() != self.setup.roles().len() || self.evaluating >= self.lineages.len()
        {
            return Err(bad("the number of populations"));
        }
        for l in &self.lineages {
            if l.population.len() != c.population
                || l.results.iter().any(|r| r.len() != c.population)
            {
                return Err(bad("population size"));
            }
        }
        let [own, fixed] = &self.starts;
        if own.len() != c.starts_per_generation || fixed.len() != c.fixed_positions {
            return Err(bad("number of start positions"));
        }
        let g = self.generation as usize;
        if self.generation > c.generations
            || self.cursor >= c.population
            || self.lineages.iter().any(|l| l.history.len() > g + 1)
        {
            return Err(bad("generation counter"));
        }
        // With two populations the opponents come from the records, so they must be
        // exactly those the phase has made: one per generation so far, and this
        // generation's for the populations evaluated on their own starts already.
        if self.lineages.len() > 1 {
            for (p, l) in self.lineages.iter().enumerate() {
                let done = self.phase != Phase::Selection || p < self.evaluating;
                if l.history.len() != g + usize::from(done)
                    || l.history
                        .iter()
                        .enumerate()
                        .any(|(k, r)| r.generation as usize != k)
                {
                    return Err(bad("a population's records"));
                }
            }
        }
        if !own
            .iter()
            .chain(fixed)
            .all(|s| model.start_is_legal(s) && unit_headings(s))
        {
            return Err(bad("a start position"));
        }
        let refused = |what: String| ConfigError::new("saved run", what);
        let mut rng = trial_rng(self.seed);
        if !fixed.iter().all(|s| *s == model.draw_start(&mut rng)) {
            return Err(refused(format!(
                "its fixed start positions are not the ones seed {} draws",
                self.seed
            )));
        }
        if self.phase == Phase::Fixed && !fixed_due(c, self.generation) {
            return Err(refused(format!(
                "it is evaluating generation {g} on the fixed positions, which are not due then"
            )));
        }
        if self.lineages.len() == 1 {
            let recorded = self.lineages[0].history.len();
            match self.phase {
                Phase::Selection if recorded != g => {
                    return Err(refused(format!(
                        "it is evaluating generation {g} on its own starts, so {g} generations \
                         should be recorded (those before it), but {recorded} are"
                    )))
                }
                Phase::Fixed if recorded != g + 1 => {
                    return Err(refused(format!(
                        "it is evaluating generation {g} on the fixed positions, so {} \
                         generations should be recorded (it and those before it), but \
                         {recorded} are",
                        g + 1
                    )))
                }
                Phase::Done
                    if g != c.generations as usize || recorded != g + 1 || self.cursor != 0 =>
                {
                    return Err(refused(format!(
                        "it says it is done at generation {g} of {} with {recorded} generations \
                         recorded",
                        c.generations
                    )))
                }
                _ => {}
            }
            // In the fixed phase, the current generation's record is what its own results give.
            let l = &self.lineages[0];
            if self.phase == Phase::Fixed {
                let stats = PopulationStats::of(&l.results[0]);
                let last = &l.history[g];
                if last.fixed.is_some()
                    || last.stats != stats
                    || last.best_chromosome != l.population[stats.best_index]
                {
                    return Err(refused(format!(
                        "the record of generation {g} is not what its results give"
                    )));
                }
            }
        }
        // A population's last record may still wait for its fixed evaluation: in the
        // fixed phase, and in a co-evolution whenever the populations are part-way through
        // a generation (each is recorded when its own evaluation ends).
        let open_last = self.phase == Phase::Fixed || self.lineages.len() > 1;
        for l in &self.lineages {
            check_history(&l.history, c, open_last).map_err(refused)?;
        }
        // The results already taken in the phase under way must be possible ones.
        let r = usize::from(self.phase == Phase::Fixed);
        if let (Some(l), false) = (
            self.lineages.get(self.evaluating),
            self.phase == Phase::Done,
        ) {
            for (i, e) in l.results[r][..self.cursor].iter().enumerate() {
                check_evaluation(e, self.starts[r].len(), c)
                    .map_err(|why| refused(format!("the result of individual {i}: {why}")))?;
            }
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
