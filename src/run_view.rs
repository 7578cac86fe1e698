//! A run as a person looks at it: the paper's experiment evolving live, or a run
//! opened from an exported [run file](crate::formats::RunFile) (read-only). The page
//! shows either the same way, so everything it reads is answered here once for both:
//! where the run stands ([`RunStatus`]), its records by trial and population, which
//! generations to offer for replay, and which pair of robots a generation's replay
//! shows (in a co-evolution, the prey that generation's predators faced).
//! [`RunStatus`] is in `status.rs`; a live run saved in parts ([`SavedParts`]) in
//! `saved.rs`.

use crate::cga::chromosome::Chromosome;
use crate::cga::coevolution::Setup;
use crate::cga::experiment::{
    trial_seed, Experiment, ExperimentSpec, ExperimentState, PAPER_GENERATIONS,
};
use crate::cga::fingerprint::hex;
use crate::cga::record::GenerationRecord;
use crate::cga::side::Role;
use crate::cga::trial::TrialState;
use crate::config::Config;
use crate::figure5::Figure5Data;
use crate::formats::{self, RunFile};
use crate::quote::shown_within;
use crate::summary::{self, Summary, Work};
use crate::world::episode::Start;
use std::fmt;

/// A live or loaded run.
#[derive(Clone, Debug)]
pub enum RunView {
    /// An experiment evolving here.
    Live(Box<Experiment>),
    /// A run file, every trial of it finished.
    Loaded(Box<RunFile>),
}

/// Why a run cannot answer, as a sentence.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum RunViewError {
    /// Evaluation was asked of an opened file.
    NotEvaluated,
    /// Saving was asked of an opened file.
    NotSaved,
    /// A save asked for from a mark the run has not reached.
    NotSaving(String),
    /// A population the run does not have.
    NoPopulation(Role),
    /// A trial (0-based) that has not started: `started` have.
    TrialNotStarted { trial: u32, started: usize },
    /// A generation not evaluated yet in a trial (0-based).
    GenerationNotEvaluated { trial: u32, generation: u32 },
    /// In a co-evolution, a trial (0-based) whose prey have no record yet.
    PreyNotEvaluated { trial: u32 },
    /// A trial (0-based) past the run's `trials`.
    NoTrial { trial: u32, trials: u32 },
    /// A saved run that does not read as one (the parser's message, cut and escaped).
    SavedUnreadable(String),
    /// A saved run that reads but does not hold together.
    SavedRefused(String),
    /// A CIAO matrix asked of a run that is not a co-evolution.
    NotCoevolution,
}

impl fmt::Display for RunViewError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RunViewError::NotEvaluated => write!(f, "A run opened from a file is not evaluated."),
            RunViewError::NotSaved => write!(
                f,
                "A run opened from a file cannot be continued, so it is not saved."
            ),
            RunViewError::NotSaving(e) => write!(f, "The run cannot be saved: {e}"),
            RunViewError::NoPopulation(role) => write!(f, "This run evolves no {}.", role.name()),
            RunViewError::TrialNotStarted { trial, started } => write!(
                f,
                "Trial {} has not started yet ({started} so far).",
                trial + 1
            ),
            RunViewError::GenerationNotEvaluated { trial, generation } => write!(
                f,
                "Generation {generation} of trial {} has not been evaluated yet.",
                trial + 1
            ),
            RunViewError::PreyNotEvaluated { trial } => write!(
                f,
                "The prey of trial {} have not been evaluated yet.",
                trial + 1
            ),
            RunViewError::NoTrial { trial, trials } => write!(
                f,
                "Trial {} does not exist: this run has {trials}.",
                trial + 1
            ),
            RunViewError::SavedUnreadable(e) => write!(f, "The saved run cannot be read: {e}"),
            RunViewError::SavedRefused(e) => write!(f, "The saved run cannot be restored: {e}"),
            RunViewError::NotCoevolution => write!(f, "Only a co-evolution has a CIAO matrix"),
        }
    }
}

impl std::error::Error for RunViewError {}

impl RunView {
    /// A live experiment.
    pub fn live(exp: Experiment) -> RunView {
        RunView::Live(Box::new(exp))
    }

    /// An opened run file.
    pub fn loaded(file: RunFile) -> RunView {
        RunView::Loaded(Box::new(file))
    }

    /// A live run saved by [`RunView::state_json`], continuing exactly where it stopped.
    pub fn restore(state_json: &str) -> Result<RunView, RunViewError> {
        let state: ExperimentState = serde_json::from_str(state_json).map_err(|e| {
            // The parser's message may quote the saved text (an unknown variant).
            RunViewError::SavedUnreadable(shown_within(&e.to_string(), 200))
        })?;
        Experiment::from_state(state)
            .map(RunView::live)
            .map_err(|e| RunViewError::SavedRefused(e.to_string()))
    }

    /// The experiment, if the run is live.
    pub fn experiment(&self) -> Option<&Experiment> {
        match self {
            RunView::Live(e) => Some(e),
            RunView::Loaded(_) => None,
        }
    }

    /// The experiment to evaluate further; refused for an opened file.
    pub fn experiment_mut(&mut self) -> Result<&mut Experiment, RunViewError> {
        match self {
            RunView::Live(e) => Ok(e),
            RunView::Loaded(_) => Err(RunViewError::NotEvaluated),
        }
    }

    /// Evaluates one individual at a time for about `budget_ms` milliseconds of
    /// `clock`, or until `max_generations` generations have completed; returns how many
    /// completed (none for an opened file). A clock that reads 0 (no clock) allows one
    /// individual.
    pub fn advance_within(
        &mut self,
        budget_ms: f64,
        max_generations: u32,
        clock: impl Fn() -> f64,
    ) -> u32 {
        let Ok(exp) = self.experiment_mut() else {
            return 0;
        };
        let t0 = clock();
        let mut generations = 0u32;
        while generations < max_generations && !exp.is_done() {
            generations += exp.advance(1).generations;
            if t0 == 0.0 || clock() - t0 >= budget_ms {
                break;
            }
        }
        generations
    }

    pub fn config(&self) -> &Config {
        match self {
            RunView::Live(e) => e.config(),
            RunView::Loaded(f) => &f.config,
        }
    }

    pub fn seed(&self) -> u64 {
        match self {
            RunView::Live(e) => e.seed(),
            RunView::Loaded(f) => f.seed,
        }
    }

    /// What the run evolves.
    pub fn setup(&self) -> Setup {
        match self {
            RunView::Live(e) => *e.setup(),
            RunView::Loaded(f) => f.setup,
        }
    }

    /// The run's configuration and seed.
    pub fn params(&self) -> formats::Params {
        formats::Params {
            config: self.config().clone(),
            seed: self.seed(),
        }
    }

    /// Whether this run was opened from a file.
    pub fn is_loaded(&self) -> bool {
        matches!(self, RunView::Loaded(_))
    }

    /// Whether every trial has finished (always true for an opened file).
    pub fn is_done(&self) -> bool {
        self.experiment().is_none_or(Experiment::is_done)
    }

    /// Whether any evaluation has been done here (there is something to lose).
    pub fn has_progress(&self) -> bool {
        self.experiment().is_some_and(|e| {
            self.latest().is_some() || e.current().is_some_and(|t| t.generation_progress() > 0.0)
        })
    }

    /// Trials finished (all of an opened file's).
    pub fn trials_finished(&self) -> u32 {
        match self {
            RunView::Live(e) => e.finished().len() as u32,
            RunView::Loaded(f) => f.trials.len() as u32,
        }
    }

    /// Every trial's records so far, in trial order (the trial in progress last,
    /// possibly empty): of its one population, or of a co-evolution's predators.
    pub fn histories(&self) -> Vec<&[GenerationRecord]> {
        self.histories_of(self.setup().roles()[0])
    }

    /// Like [`RunView::histories`], of the population of `role` (none if the run has none).
    pub fn histories_of(&self, role: Role) -> Vec<&[GenerationRecord]> {
        let setup = self.setup();
        let Some(p) = setup.population_of(role) else {
            return Vec::new();
        };
        match self {
            RunView::Live(e) => e
                .finished()
                .iter()
                .map(|t| if p == 0 { &t.history } else { &t.prey_history }.as_slice())
                .chain(e.current().and_then(|t| t.history_of(role)))
                .collect(),
            RunView::Loaded(f) => f
                .trials
                .iter()
                .map(|t| if p == 0 { &t.history } else { &t.prey_history }.as_slice())
                .collect(),
        }
    }

    /// The most recent record of the first population and its trial (0-based).
    pub fn latest(&self) -> Option<(usize, &GenerationRecord)> {
        latest_of(&self.histories())
    }

    /// Figure 5's panels, one per population (a co-evolution's predators, then its
    /// prey): every trial's fixed-position mean and capture rate, and the per-generation
    /// best and mean of the latest trial.
    pub fn figure5(&self) -> Vec<Figure5Data> {
        Figure5Data::panels(
            &self.setup(),
            self.config().generations,
            |role| self.histories_of(role),
            self.latest().map(|(k, _)| k),
        )
    }

    /// The record of `generation` in `trial` (0-based) of the population of `role`.
    pub fn record_of(
        &self,
        role: Role,
        trial: u32,
        generation: u32,
    ) -> Result<&GenerationRecord, RunViewError> {
        if self.setup().population_of(role).is_none() {
            return Err(RunViewError::NoPopulation(role));
        }
        let h = self.histories_of(role);
        let started = h.len();
        let history = h
            .get(trial as usize)
            .copied()
            .ok_or(RunViewError::TrialNotStarted { trial, started })?;
        history
            .get(generation as usize)
            .ok_or(RunViewError::GenerationNotEvaluated { trial, generation })
    }

    /// The record of `generation` in `trial` of the run's first population.
    pub fn record(&self, trial: u32, generation: u32) -> Result<&GenerationRecord, RunViewError> {
        self.record_of(self.setup().roles()[0], trial, generation)
    }

    /// Generations recorded in `trial` (0-based) for the population of `role` (0 if
    /// the run has none).
    pub fn history_len_of(&self, role: Role, trial: u32) -> u32 {
        self.histories_of(role)
            .get(trial as usize)
            .map_or(0, |h| h.len() as u32)
    }

    /// Generations recorded in `trial` (0-based) of the first population.
    pub fn history_len(&self, trial: u32) -> u32 {
        self.history_len_of(self.setup().roles()[0], trial)
    }

    /// The trial in progress, 1-based (the last one when done).
    pub fn trial_number(&self) -> u32 {
        match self {
            RunView::Live(e) => (e.trial_index() + 1).min(e.config().trials),
            RunView::Loaded(f) => f.trials.len() as u32,
        }
    }

    /// The generation being evaluated in the trial in progress.
    pub fn current_generation(&self) -> u32 {
        match self {
            RunView::Live(e) => e
                .current()
                .map_or(e.config().generations, |t| t.generation()),
            RunView::Loaded(f) => f
                .trials
                .last()
                .map_or(0, |t| t.history.len().saturating_sub(1) as u32),
        }
    }

    /// How much of the current generation's evaluation is done, 0..1.
    pub fn progress(&self) -> f64 {
        self.experiment()
            .and_then(Experiment::current)
            .map_or(1.0, |t| t.generation_progress())
    }

    /// The run fingerprint, 16 hex digits: the same as `cga experiment` prints for the
    /// same seed and settings at the same point.
    pub fn fingerprint(&self) -> String {
        match self {
            RunView::Live(e) => hex(e.fingerprint()),
            RunView::Loaded(f) => f.fingerprint.clone(),
        }
    }

    /// How much of the experiment's evaluation is done, in episodes.
    pub fn work(&self) -> Work {
        match self {
            RunView::Live(e) => Work::of(e),
            RunView::Loaded(_) => {
                let c = self.config();
                let total = summary::trial_episodes(c) as f64 * f64::from(c.trials);
                Work { done: total, total }
            }
        }
    }

    /// What the finished trials `trials` (0-based; all finished ones when empty) show
    /// (see [`crate::summary`]); trials not finished are left out.
    pub fn summary(&self, trials: &[u32], find_best: bool) -> Summary {
        let finished = self.trials_finished();
        let trials: Vec<u32> = if trials.is_empty() {
            (0..finished).collect()
        } else {
            trials.iter().copied().filter(|&k| k < finished).collect()
        };
        summary::summarize(
            self.config(),
            self.seed(),
            &self.histories(),
            &trials,
            find_best,
        )
    }

    /// The run file: an opened one as it was, a live run's as `cga experiment` writes it.
    pub fn export(&self) -> RunFile {
        match self {
            RunView::Live(e) => RunFile::of(e),
            RunView::Loaded(f) => (**f).clone(),
        }
    }

    /// The whole state of a live run as JSON (to save and restore).
    pub fn state_json(&self) -> Result<String, RunViewError> {
        let e = self.experiment().ok_or(RunViewError::NotSaved)?;
        Ok(serde_json::to_string(&e.state()).expect("a state always serialises"))
    }

    /// What fixes any of the run's trials, to run one elsewhere.
    pub fn trial_spec(&self) -> Result<ExperimentSpec, RunViewError> {
        self.experiment()
            .map(Experiment::spec)
            .ok_or(RunViewError::NotEvaluated)
    }

    /// The state of the trial in progress (None when every trial has finished, or for
    /// an opened file).
    pub fn trial_state(&self) -> Option<&TrialState> {
        self.experiment()?.current().map(|t| t.state())
    }

    /// The generations of `trial` to offer for replay: the paper's 1, 50, 130 and 270
    /// first (those that exist), then every other one in order.
    pub fn replay_generations(&self, trial: u32) -> Vec<u32> {
        let n = self.history_len(trial);
        let mut out: Vec<u32> = PAPER_GENERATIONS
            .iter()
            .copied()
            .filter(|&g| g < n)
            .collect();
        out.extend((0..n).filter(|g| !PAPER_GENERATIONS.contains(g)));
        out
    }

    /// The seed of `trial` (0-based).
    pub fn trial_seed(&self, trial: u32) -> u64 {
        trial_seed(self.seed(), trial)
    }

    /// `trial` (0-based), if the run has it, with its fixed start positions when they
    /// are at hand (those of the trial in progress; others are drawn again from the
    /// trial's seed).
    pub fn trial_starts(&self, trial: u32) -> Result<Option<&[Start]>, RunViewError> {
        let trials = self.config().trials;
        if trial >= trials {
            return Err(RunViewError::NoTrial { trial, trials });
        }
        Ok(self.experiment().and_then(|e| {
            e.current()
                .filter(|_| e.trial_index() == trial)
                .map(|t| t.fixed_starts())
        }))
    }

    /// The predator a replay of `generation` of `trial` (0-based) shows: the best of
    /// that generation in a predator run or a co-evolution (its predator champion),
    /// the fixed predator in a prey run.
    pub fn predator_of(&self, trial: u32, generation: u32) -> Result<Chromosome, RunViewError> {
        let setup = self.setup();
        match setup.against() {
            Some(against) => self.record(trial, generation).map(|_| against),
            None => self
                .record_of(Role::Predator, trial, generation)
                .map(|r| r.best_chromosome),
        }
    }

    /// The prey a replay of `generation` of `trial` (0-based) shows: none in a
    /// predator run (the rule prey), the best of that generation in a prey run, and in
    /// a co-evolution its prey champion (while the prey of the generation in progress
    /// are not evaluated yet, the previous generation's, which the predators of this
    /// one face).
    pub fn prey_of(&self, trial: u32, generation: u32) -> Result<Option<Chromosome>, RunViewError> {
        match self.setup() {
            Setup::Coevolution => {
                let n = self.history_len_of(Role::Prey, trial);
                if n == 0 {
                    return Err(RunViewError::PreyNotEvaluated { trial });
                }
                let g = generation.min(n - 1);
                self.record_of(Role::Prey, trial, g)
                    .map(|r| Some(r.best_chromosome))
            }
            setup if setup.population_of(Role::Prey).is_some() => self
                .record(trial, generation)
                .map(|r| Some(r.best_chromosome)),
            _ => Ok(None),
        }
    }
}

/// The latest record of `histories` and its trial (0-based).
fn latest_of<'a>(histories: &[&'a [GenerationRecord]]) -> Option<(usize, &'a GenerationRecord)> {
    histories
        .iter()
        .enumerate()
        .rev()
        .find_map(|(k, h)| h.last().map(|r| (k, r)))
}

mod constants;
mod saved;
mod status;
#[cfg(test)]
mod tests;
mod world;

pub use constants::Constants;
pub use saved::SavedParts;
pub use status::RunStatus;
pub use world::TrialWorld;
