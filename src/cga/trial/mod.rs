//! One trial of the CGA from one seed (docs/model.md section 8): generations evaluated
//! on their own starts and, every `fixed_interval`th, on the fixed positions (the
//! paper's Figure 5), then bred by roulette, two-point crossover and mutation.
//!
//! A [`Trial`] draws, in this order: the 100 fixed start positions; the random
//! generation 0; then for every generation its 10 starts, and for every child its two
//! roulette spins, its two cuts and its 192 mutation draws. Evaluation draws nothing,
//! so it can be split over animation frames ([`Trial::advance`]), spread over cores
//! (feature `parallel`) or handed out in batches
//! ([`Experiment::next_batch`](crate::cga::experiment::Experiment::next_batch))
//! without changing a single bit of the result. Evaluating in place takes the same
//! path as a batch: the share due ([`TrialState`]'s `pending`) is evaluated by the
//! trial's own `Evaluators`, with their memos, and delivered back like a batch's
//! results.

mod state;

pub use state::TrialState;

use crate::cga::batch::BatchError;
use crate::cga::bounds;
use crate::cga::chromosome::Chromosome;
use crate::cga::evaluation::{Evaluation, Evaluators};
use crate::cga::fingerprint::Fingerprint;
use crate::cga::operators::{breed, random_chromosome, Roulette};
use crate::cga::random::trial_rng;
use crate::cga::record::{GenerationRecord, PopulationStats};
use crate::config::{Config, ConfigError};
use crate::world::episode::{Model, Start};
use state::{Phase, Round, FIXED, OWN};

/// One run of the CGA.
#[derive(Clone, Debug)]
pub struct Trial {
    state: TrialState,
    model: Model,
    // Scratch, rebuilt every generation.
    wheel: Roulette,
    offspring: Vec<Chromosome>,
    order: Vec<usize>,
    /// Remember episodes from this generation's own starts (forgotten every
    /// generation) and from the fixed positions, which never change in a trial, so
    /// what one fixed evaluation ran still serves the next ones.
    evaluators: Evaluators,
}

/// What a call to [`Trial::advance`] got done.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct Progress {
    /// Generations completed by this call.
    pub generations: u32,
    /// Episodes run by this call.
    pub episodes: u64,
}

impl Trial {
    /// A new trial: draws the fixed positions, generation 0 and its starts.
    pub fn new(config: Config, seed: u64) -> Result<Self, ConfigError> {
        config.validate()?;
        let model = Model::new(&config);
        let mut rng = trial_rng(seed);
        let fixed_starts = (0..config.fixed_positions)
            .map(|_| model.draw_start(&mut rng))
            .collect();
        let population = (0..config.population)
            .map(|_| random_chromosome(&mut rng))
            .collect();
        let starts = (0..config.starts_per_generation)
            .map(|_| model.draw_start(&mut rng))
            .collect();
        let round = |starts| Round {
            starts,
            results: vec![Evaluation::default(); config.population],
        };
        let state = TrialState {
            seed,
            rng,
            population,
            generation: 0,
            phase: Phase::Selection,
            cursor: 0,
            rounds: [round(starts), round(fixed_starts)],
            history: Vec::with_capacity(config.generations as usize + 1),
            config,
        };
        Ok(Trial::with_model(state, model))
    }

    fn with_model(state: TrialState, model: Model) -> Self {
        let n = state.config.population;
        Trial {
            wheel: Roulette::default(),
            offspring: Vec::with_capacity(n),
            order: Vec::with_capacity(n),
            evaluators: Evaluators::default(),
            state,
            model,
        }
    }

    /// Restores a saved trial, checking that its parts fit its configuration.
    pub fn from_state(state: TrialState) -> Result<Self, ConfigError> {
        state.config.validate()?;
        let model = Model::new(&state.config);
        state.check(&model)?;
        Ok(Trial::with_model(state, model))
    }

    /// The saveable state (clone it or serialise it).
    pub fn state(&self) -> &TrialState {
        &self.state
    }

    /// The trial's records, once it is no longer needed.
    pub(crate) fn into_history(self) -> Vec<GenerationRecord> {
        self.state.history
    }

    pub fn config(&self) -> &Config {
        &self.state.config
    }

    pub fn model(&self) -> &Model {
        &self.model
    }

    pub fn seed(&self) -> u64 {
        self.state.seed
    }

    /// The generation now being evaluated (or the last one, when done).
    pub fn generation(&self) -> u32 {
        self.state.generation
    }

    pub fn is_done(&self) -> bool {
        self.state.phase == Phase::Done
    }

    /// The current population.
    pub fn population(&self) -> &[Chromosome] {
        &self.state.population
    }

    /// The fixed start positions of this trial.
    pub fn fixed_starts(&self) -> &[Start] {
        &self.state.rounds[FIXED].starts
    }

    /// The current generation's own starts.
    pub fn starts(&self) -> &[Start] {
        &self.state.rounds[OWN].starts
    }

    /// One record per completed generation (and for the current one once selection has
    /// evaluated it).
    pub fn history(&self) -> &[GenerationRecord] {
        &self.state.history
    }

    /// Fraction of the current generation's evaluation that is done, in [0, 1].
    pub fn generation_progress(&self) -> f64 {
        let s = &self.state;
        let Some(r) = s.round() else {
            return 1.0;
        };
        let n = s.config.population as f64;
        let episodes = |k: usize| {
            if k == FIXED && !self.fixed_due() {
                0.0
            } else {
                s.rounds[k].starts.len() as f64
            }
        };
        let done = (OWN..r).map(|k| n * episodes(k)).sum::<f64>() + s.cursor as f64 * episodes(r);
        done / (n * (episodes(OWN) + episodes(FIXED)))
    }

    fn fixed_due(&self) -> bool {
        bounds::fixed_due(&self.state.config, self.state.generation)
    }

    /// Runs evaluation until about `episode_budget` episodes have run (at least one
    /// individual), completing generations and breeding as they finish. Results do not
    /// depend on how the work is split.
    pub fn advance(&mut self, episode_budget: u64) -> Progress {
        self.work(episode_budget, false)
    }

    /// Completes the current generation (and breeds the next one).
    pub fn step_generation(&mut self) -> Progress {
        self.work(u64::MAX, true)
    }

    /// Evaluates until the budget is spent, the trial ends or, with `one_generation`,
    /// a generation completes.
    fn work(&mut self, episode_budget: u64, one_generation: bool) -> Progress {
        let mut p = Progress::default();
        while (p.episodes < episode_budget || p.episodes == 0)
            && !(one_generation && p.generations > 0)
        {
            let Some(q) = self.evaluate_some(episode_budget.saturating_sub(p.episodes)) else {
                break;
            };
            p.generations += q.generations;
            p.episodes += q.episodes;
        }
        p
    }

    /// Evaluates here the share of the current phase that about `episode_budget`
    /// episodes allow (at least one individual), and delivers it as a batch's results
    /// are delivered; None when the trial is done.
    fn evaluate_some(&mut self, episode_budget: u64) -> Option<Progress> {
        let r = self.state.round()?;
        let per = self.state.rounds[r].starts.len() as u64;
        let count = (episode_budget / per.max(1)).max(1) as usize;
        let (fixed, first, individuals, starts) = self.state.pending(count)?;
        let results = self
            .evaluators
            .evaluate(&self.model, fixed, individuals, starts);
        let episodes = results.len() as u64 * per;
        let phase_done = self
            .state
            .accept(fixed, first, results)
            .expect("the share due, evaluated here");
        let generations = u32::from(phase_done && self.end_phase());
        Some(Progress {
            generations,
            episodes,
        })
    }

    /// Runs the trial to its end, calling `on_generation` after each generation.
    pub fn run(&mut self, mut on_generation: impl FnMut(&Trial)) {
        while !self.is_done() {
            self.step_generation();
            on_generation(self);
        }
    }

    /// Up to `count` individuals of the current phase from the cursor, and their
    /// starts: `(fixed, first, individuals, starts)`; None when the trial is done.
    pub(crate) fn pending(&self, count: usize) -> Option<(bool, usize, &[Chromosome], &[Start])> {
        self.state.pending(count)
    }

    /// Takes the results of individuals `first..` of the current phase, evaluated
    /// elsewhere; true when they complete the generation. Results that are not the ones
    /// due, or could not come from these starts, are refused and change nothing.
    pub(crate) fn deliver(
        &mut self,
        fixed: bool,
        first: usize,
        results: &[Evaluation],
    ) -> Result<bool, BatchError> {
        Ok(self.state.accept(fixed, first, results)? && self.end_phase())
    }

    /// Closes the phase whose evaluation just finished; true when the generation is done.
    fn end_phase(&mut self) -> bool {
        let s = &mut self.state;
        let Some(r) = s.round() else {
            return false;
        };
        s.cursor = 0;
        let stats = PopulationStats::of(&s.rounds[r].results);
        if r == OWN {
            s.history.push(GenerationRecord {
                generation: s.generation,
                best_chromosome: s.population[stats.best_index],
                stats,
                fixed: None,
            });
            if self.fixed_due() {
                self.state.phase = Phase::Fixed;
                return false;
            }
        } else if let Some(last) = s.history.last_mut() {
            last.fixed = Some(stats);
        }
        self.next_generation();
        true
    }

    /// Breeds the next generation from the selection fitness, or ends the trial.
    fn next_generation(&mut self) {
        let s = &mut self.state;
        if s.generation >= s.config.generations {
            s.phase = Phase::Done;
            return;
        }
        let selection = &s.rounds[OWN].results;
        self.wheel.rebuild_with(selection.iter().map(|e| e.fitness));
        self.offspring.clear();
        if s.config.elitism > 0 {
            let order = &mut self.order;
            order.clear();
            order.extend(0..s.population.len());
            // Fittest first; equal fitness keeps the lower index (stable sort).
            order.sort_by(|&a, &b| selection[b].fitness.total_cmp(&selection[a].fitness));
            self.offspring.extend(
                order
                    .iter()
                    .take(s.config.elitism)
                    .map(|&i| s.population[i]),
            );
        }
        while self.offspring.len() < s.config.population {
            let child = breed(
                &s.population,
                &self.wheel,
                s.config.mutation_rate,
                &mut s.rng,
            );
            self.offspring.push(child);
        }
        std::mem::swap(&mut s.population, &mut self.offspring);
        s.generation += 1;
        for start in s.rounds[OWN].starts.iter_mut() {
            *start = self.model.draw_start(&mut s.rng);
        }
        s.phase = Phase::Selection;
    }

    /// The trial's fingerprint: configuration, seed, every record and the population.
    pub fn fingerprint(&self) -> u64 {
        let s = &self.state;
        let mut h = Fingerprint::default();
        h.str(&s.config.to_json()).u64(s.seed);
        for r in &s.history {
            r.hash_into(&mut h);
        }
        for c in &s.population {
            h.bytes(c.blocks());
        }
        h.finish()
    }
}
