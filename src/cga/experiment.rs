//! The paper's experiment (its section 5; docs/model.md sections 8 and 9): `trials`
//! independent trials of the CGA, trial k from seed [`trial_seed`]`(seed, k)`, and the
//! run's fingerprint over them all.
//!
//! An [`Experiment`] runs its trials one after the other, evaluating in place
//! ([`Experiment::advance`], [`Experiment::step_generation`]) or handing its evaluation
//! out in batches ([`Experiment::next_batch`], [`Experiment::complete_batch`], see
//! [`crate::cga::batch`]); either way gives the same bits. Its state, the finished
//! trials' records and the trial in progress, can be saved and resumed anywhere
//! ([`ExperimentState`], checked as it reads back: `experiment/saved.rs`), whole or in
//! parts that a save appends to ([`SaveDelta`]: `experiment/parts.rs`).
//!
//! The same experiment runs trials of any [`Setup`] (docs/model.md section 10): prey
//! evolving against a fixed predator, or predators and prey co-evolving.

mod parts;
mod saved;

pub use parts::{CurrentPart, RecordsPart, SaveDelta, SaveMark};
pub use saved::ExperimentState;

use crate::cga::batch::{Batch, BatchError, BatchKey};
use crate::cga::coevolution::Setup;
use crate::cga::evaluation::Evaluation;
use crate::cga::fingerprint::{hex, Fingerprint};
use crate::cga::record::GenerationRecord;
use crate::cga::side::Role;
use crate::cga::trial::{Progress, Trial, TrialState};
use crate::config::{Config, ConfigError};
use serde::{Deserialize, Serialize};

/// A finished trial, as reported.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrialRecord {
    pub trial: u32,
    pub seed: u64,
    /// The records of the trial's population (in a co-evolution: of its predators).
    pub history: Vec<GenerationRecord>,
    /// 16 hex digits.
    pub fingerprint: String,
    /// In a co-evolution, the records of its prey population; empty otherwise.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub prey_history: Vec<GenerationRecord>,
}

impl TrialRecord {
    /// The records of the population of `role` in a trial of `setup`, if it has one.
    pub fn history_of(&self, setup: &Setup, role: Role) -> Option<&[GenerationRecord]> {
        match setup.population_of(role)? {
            0 => Some(&self.history),
            _ => Some(&self.prey_history),
        }
    }
}

/// The seed of trial `k` (0-based) of a run with base seed `seed`: `seed + k`, wrapping
/// past `u64::MAX`. The one place this rule is written.
pub fn trial_seed(seed: u64, k: u32) -> u64 {
    seed.wrapping_add(u64::from(k))
}

/// The generations whose best individuals the paper's section 5 describes.
pub const PAPER_GENERATIONS: [u32; 4] = [1, 50, 130, 270];

/// The paper's experiment: `trials` trials, trial k with [`trial_seed`]`(seed, k)`.
#[derive(Clone, Debug)]
pub struct Experiment {
    config: Config,
    seed: u64,
    setup: Setup,
    finished: Vec<TrialRecord>,
    current: Option<Trial>,
    /// The batch last handed out by [`Experiment::next_batch`] and not yet completed:
    /// the only results [`Experiment::complete_batch`] takes.
    issued: Option<BatchKey>,
    /// The fingerprint's start (configuration and base seed), hashed once: the page
    /// reads the fingerprint with every status.
    prefix: std::sync::OnceLock<Fingerprint>,
}

/// A run fingerprint's start: its configuration and base seed.
fn run_prefix(config: &Config, seed: u64) -> Fingerprint {
    let mut h = Fingerprint::default();
    h.str(&config.to_json()).u64(seed);
    h
}

/// A run fingerprint from its start and its trials' fingerprints.
fn run_fingerprint_after<'a>(
    mut h: Fingerprint,
    trial_fingerprints: impl IntoIterator<Item = &'a str>,
) -> u64 {
    for t in trial_fingerprints {
        h.str(t);
    }
    h.finish()
}

/// A run's fingerprint from its configuration, base seed and its trials' fingerprints
/// (16 hex digits each, in trial order): what [`Experiment::fingerprint`] gives, and
/// what a saved run file is checked against.
pub fn run_fingerprint<'a>(
    config: &Config,
    seed: u64,
    trial_fingerprints: impl IntoIterator<Item = &'a str>,
) -> u64 {
    run_fingerprint_after(run_prefix(config, seed), trial_fingerprints)
}

/// What fixes every trial of an experiment: its configuration, base seed and setup.
/// Enough to make any of its trials elsewhere ([`Experiment::new_trial`],
/// [`Experiment::resume_trial`]) without its records.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct ExperimentSpec {
    pub config: Config,
    pub seed: u64,
    #[serde(default, skip_serializing_if = "Setup::is_paper")]
    pub setup: Setup,
}

impl Experiment {
    /// The paper's experiment.
    pub fn new(config: Config, seed: u64) -> Result<Self, ConfigError> {
        Experiment::with_setup(config, seed, Setup::default())
    }

    /// An experiment whose every trial evolves `setup`.
    pub fn with_setup(config: Config, seed: u64, setup: Setup) -> Result<Self, ConfigError> {
        config.validate()?;
        let first = Trial::with_setup(config.clone(), seed, setup)?;
        Ok(Experiment {
            config,
            seed,
            setup,
            finished: Vec::new(),
            current: Some(first),
            issued: None,
            prefix: std::sync::OnceLock::new(),
        })
    }

    pub fn config(&self) -> &Config {
        &self.config
    }

    /// An experiment of `spec`, at its beginning.
    pub fn from_spec(spec: ExperimentSpec) -> Result<Self, ConfigError> {
        Experiment::with_setup(spec.config, spec.seed, spec.setup)
    }

    /// What fixes its trials.
    pub fn spec(&self) -> ExperimentSpec {
        ExperimentSpec {
            config: self.config.clone(),
            seed: self.seed,
            setup: self.setup,
        }
    }

    /// What every trial evolves.
    pub fn setup(&self) -> &Setup {
        &self.setup
    }

    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// The trial in progress (None when all are done).
    pub fn current(&self) -> Option<&Trial> {
        self.current.as_ref()
    }

    /// Finished trials, in order.
    pub fn finished(&self) -> &[TrialRecord] {
        &self.finished
    }

    pub fn is_done(&self) -> bool {
        self.current.is_none()
    }

    /// The index (0-based) of the trial in progress, or the number of trials when done.
    pub fn trial_index(&self) -> u32 {
        self.finished.len() as u32
    }

    /// Runs about `episode_budget` episodes, moving on to the next trial as each ends.
    pub fn advance(&mut self, episode_budget: u64) -> Progress {
        // What was handed out is evaluated here instead: its results are no longer due.
        self.issued = None;
        let mut p = Progress::default();
        while let Some(trial) = self.current.as_mut() {
            if p.episodes >= episode_budget && p.episodes > 0 {
                break;
            }
            let q = trial.advance(episode_budget.saturating_sub(p.episodes).max(1));
            p.generations += q.generations;
            p.episodes += q.episodes;
            if trial.is_done() {
                self.finish_trial();
            }
        }
        p
    }

    /// Completes one generation of the current trial.
    pub fn step_generation(&mut self) -> Progress {
        self.issued = None;
        let Some(trial) = self.current.as_mut() else {
            return Progress::default();
        };
        let p = trial.step_generation();
        if trial.is_done() {
            self.finish_trial();
        }
        p
    }

    /// The next share of evaluation: at most `max_individuals` individuals of the
    /// current phase (fewer when fewer are left in it); None when the experiment is done.
    /// It is remembered as the batch due: [`Experiment::complete_batch`] takes the
    /// results of exactly this batch (asking again hands out the same individuals, and
    /// the last answer is the one due).
    pub fn next_batch(&mut self, max_individuals: usize) -> Option<Batch<'_>> {
        let trial_index = self.trial_index();
        let trial = self.current.as_ref()?;
        let due = trial.pending(max_individuals)?;
        let key = BatchKey {
            trial: trial_index,
            generation: trial.generation(),
            role: due.side.role(),
            fixed: due.fixed,
            first: due.first,
            len: due.individuals.len(),
        };
        self.issued = Some(key);
        Some(Batch {
            key,
            side: due.side,
            individuals: due.individuals,
            starts: due.starts,
        })
    }

    /// Takes back the results of the batch `key` (one evaluation per individual, in
    /// order), as if it had been evaluated here, and moves on to the next trial when
    /// the trial ends. Results for any other batch than the one last handed out by
    /// [`Experiment::next_batch`] are refused, as are more or fewer results than it
    /// had individuals, and results that no evaluation of it could give
    /// ([`bounds::check_evaluation`]); a refusal changes nothing.
    pub fn complete_batch(
        &mut self,
        key: &BatchKey,
        results: &[Evaluation],
    ) -> Result<Progress, BatchError> {
        let Some(trial) = self.current.as_mut() else {
            return Err(BatchError::new("every trial has finished"));
        };
        if key.trial != self.finished.len() as u32 || key.generation != trial.generation() {
            return Err(BatchError::new(format!(
                "they are for trial {}, generation {}, but trial {}, generation {} is due",
                key.trial + 1,
                key.generation,
                self.finished.len() + 1,
                trial.generation()
            )));
        }
        if key.len != results.len() {
            return Err(BatchError::new(format!(
                "the batch had {} individuals, the results are for {}",
                key.len,
                results.len()
            )));
        }
        match &self.issued {
            Some(due) if due == key => {}
            Some(due) => {
                let whose = |k: &BatchKey| match self.setup {
                    Setup::Coevolution => format!("the {} population's ", k.role.name()),
                    Setup::One(_) => String::new(),
                };
                return Err(BatchError::new(format!(
                    "the batch handed out is {}individuals {}..{} of generation {} from {}, \
                     these are {} results for {}individuals from {} of generation {} from {}",
                    whose(due),
                    due.first,
                    due.first + due.len,
                    due.generation,
                    starts_name(due.fixed),
                    results.len(),
                    whose(key),
                    key.first,
                    key.generation,
                    starts_name(key.fixed),
                )));
            }
            None => {
                return Err(BatchError::new(
                    "no batch has been handed out since the last one was completed",
                ))
            }
        }
        let done = trial.deliver(key.role, key.fixed, key.first, results)?;
        self.issued = None;
        let episodes = results.iter().map(|e| u64::from(e.episodes)).sum();
        if trial.is_done() {
            self.finish_trial();
        }
        Ok(Progress {
            generations: u32::from(done),
            episodes,
        })
    }

    /// Trial `k` of this experiment as it begins, to be run to its end elsewhere (on
    /// another thread, say: trials are independent) and handed back, in trial order,
    /// to [`Experiment::complete_trial`]. None past the last trial.
    pub fn new_trial(&self, k: u32) -> Option<Trial> {
        (k < self.config.trials).then(|| {
            Trial::with_setup(self.config.clone(), trial_seed(self.seed, k), self.setup)
                .expect("validated config")
        })
    }

    /// Takes back the trial in progress run to its end elsewhere (from
    /// [`Experiment::new_trial`]), as if it had been run here: the experiment moves on
    /// to the next trial, with the same bits. A trial that is not finished, or is not
    /// the one in progress (another seed, configuration or setup), is refused and
    /// changes nothing.
    pub fn complete_trial(&mut self, trial: Trial) -> Result<(), BatchError> {
        if self.current.is_none() {
            return Err(BatchError::new("every trial has finished"));
        }
        if !trial.is_done() {
            return Err(BatchError::new("the trial has not finished"));
        }
        self.check_is_trial(self.trial_index(), &trial)?;
        self.current = Some(trial);
        self.finish_trial();
        Ok(())
    }

    /// Trial `k` of this experiment continued from `state` (saved, or sent back from
    /// where it was run: [`Experiment::adopt_trial`]), to be run on elsewhere. A state
    /// of another trial (seed, configuration or setup), or one that does not hold
    /// together, is refused.
    pub fn resume_trial(&self, k: u32, state: TrialState) -> Result<Trial, BatchError> {
        if k >= self.config.trials {
            return Err(BatchError::new(format!(
                "trial {} does not exist: the run has {}",
                k + 1,
                self.config.trials
            )));
        }
        let trial = Trial::from_state(state).map_err(|e| BatchError::new(e.to_string()))?;
        self.check_is_trial(k, &trial)?;
        Ok(trial)
    }

    /// Takes the trial in progress as it was run further elsewhere (from
    /// [`Experiment::new_trial`] or [`Experiment::resume_trial`]; its state, sent
    /// back at any point): it replaces the trial in progress, and when it has finished
    /// the experiment moves on to the next trial, as with
    /// [`Experiment::complete_trial`]. Returns the generations this completed. A state
    /// that is not of the trial in progress (seed, configuration, setup), that goes
    /// back, whose records do not begin with those already taken, or that does not
    /// hold together is refused and changes nothing.
    pub fn adopt_trial(&mut self, state: TrialState) -> Result<u32, BatchError> {
        let Some(current) = self.current.as_ref() else {
            return Err(BatchError::new("every trial has finished"));
        };
        let trial = self.resume_trial(self.trial_index(), state)?;
        current
            .check_continued_by(&trial)
            .map_err(BatchError::new)?;
        let generations = trial.generation() - current.generation() + u32::from(trial.is_done());
        self.issued = None;
        let done = trial.is_done();
        self.current = Some(trial);
        if done {
            self.finish_trial();
        }
        Ok(generations)
    }

    /// Refuses `trial` unless it is trial `k` of this experiment: its seed,
    /// configuration and setup.
    fn check_is_trial(&self, k: u32, trial: &Trial) -> Result<(), BatchError> {
        let seed = trial_seed(self.seed, k);
        if trial.seed() != seed {
            return Err(BatchError::new(format!(
                "the trial has seed {}, but trial {} has seed {seed}",
                trial.seed(),
                k + 1,
            )));
        }
        if trial.config() != &self.config {
            return Err(BatchError::new(
                "the trial's configuration differs from the run's",
            ));
        }
        if trial.setup() != &self.setup {
            return Err(BatchError::new(
                "the trial evolves something other than the run does",
            ));
        }
        Ok(())
    }

    fn finish_trial(&mut self) {
        self.issued = None;
        let Some(trial) = self.current.take() else {
            return;
        };
        let k = self.finished.len() as u32;
        let (seed, fingerprint) = (trial.seed(), hex(trial.fingerprint()));
        let mut histories = trial.into_histories().into_iter();
        self.finished.push(TrialRecord {
            trial: k,
            seed,
            fingerprint,
            history: histories.next().unwrap_or_default(),
            prey_history: histories.next().unwrap_or_default(),
        });
        if k + 1 < self.config.trials {
            let seed = trial_seed(self.seed, k + 1);
            let next = Trial::with_setup(self.config.clone(), seed, self.setup);
            self.current = Some(next.expect("validated config"));
        }
    }

    /// The run's fingerprint: configuration, seed and every trial's fingerprint (the
    /// trial in progress counts with its state so far).
    pub fn fingerprint(&self) -> u64 {
        let current = self.current.as_ref().map(|t| hex(t.fingerprint()));
        let prefix = *self
            .prefix
            .get_or_init(|| run_prefix(&self.config, self.seed));
        run_fingerprint_after(
            prefix,
            self.finished
                .iter()
                .map(|t| t.fingerprint.as_str())
                .chain(current.as_deref()),
        )
    }
}

/// Which starts a batch runs from, for messages.
fn starts_name(fixed: bool) -> &'static str {
    if fixed {
        "the fixed positions"
    } else {
        "its own starts"
    }
}
