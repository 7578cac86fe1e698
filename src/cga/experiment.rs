//! Generations, trials and the experiment of the paper's section 5.
//!
//! A [`Trial`] is one run of the CGA from one seed. It draws, in this order: the 100
//! fixed start positions; the random generation 0; then for every generation its 10
//! starts, and for every child its two roulette spins, its two cuts and its 192
//! mutation draws. Evaluation draws nothing, so it can be split over animation frames
//! ([`Trial::advance`]) or spread over cores (feature `parallel`) without changing a
//! single bit of the result. Every `fixed_interval`th generation the whole population
//! also runs from the fixed positions (the paper's Figure 5). An [`Experiment`] runs
//! `trials` trials with seeds `seed`, `seed + 1`, …
//!
//! Evaluation can also be handed out: [`Experiment::next_batch`] describes a share of
//! the current phase (individuals and starts), a [`BatchEvaluator`] anywhere else (the
//! page's Web Worker) evaluates it, and [`Experiment::complete_batch`] takes the
//! results back, completing generations and breeding exactly as evaluating in place.

use crate::cga::chromosome::Chromosome;
use crate::cga::fingerprint::{hex, Fingerprint};
use crate::cga::operators::{breed, random_chromosome, Roulette};
use crate::cga::random::{trial_rng, TrialRng};
use crate::config::{Config, ConfigError};
use crate::world::episode::{run_episode, run_episode_visits, EpisodeOutcome, Model, Start};
use serde::{Deserialize, Serialize};

/// One individual's results over a set of starts.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Evaluation {
    /// The mean episode score: the individual's fitness.
    pub fitness: f64,
    /// Episodes that ended in a capture.
    pub captures: u32,
    /// The sum of the capture steps over those episodes.
    pub capture_steps: u64,
    /// Episodes run.
    pub episodes: u32,
}

impl Evaluation {
    pub fn capture_rate(&self) -> f64 {
        if self.episodes == 0 {
            0.0
        } else {
            f64::from(self.captures) / f64::from(self.episodes)
        }
    }

    /// The mean step of capture, over capturing episodes only.
    pub fn mean_steps_to_capture(&self) -> Option<f64> {
        (self.captures > 0).then(|| self.capture_steps as f64 / f64::from(self.captures))
    }
}

/// Runs `controller` from every start.
pub fn evaluate(model: &Model, controller: &Chromosome, starts: &[Start]) -> Evaluation {
    Evaluation::of(starts.iter().map(|s| run_episode(model, controller, s)))
}

impl Evaluation {
    /// Sums episode outcomes in order (the order fixes the floating-point sum).
    pub fn of(outcomes: impl IntoIterator<Item = EpisodeOutcome>) -> Evaluation {
        let mut e = Evaluation::default();
        let mut total = 0.0;
        for o in outcomes {
            total += o.score;
            e.episodes += 1;
            if let Some(t) = o.captured_at {
                e.captures += 1;
                e.capture_steps += u64::from(t);
            }
        }
        if e.episodes > 0 {
            e.fitness = total / f64::from(e.episodes);
        }
        e
    }
}

/// Remembers the episodes already run from one start position.
///
/// An episode depends on the chromosome only through the blocks of the states it
/// visits (each step's pose pair fixes the state, the state's block fixes the move).
/// So a chromosome that agrees with an earlier one on every state that earlier
/// episode visited would run it step for step: its outcome is known without running
/// it. In an evolving population many individuals share those few blocks (half of a
/// generation's episodes after 50 generations, a quarter even in a random one), and
/// the result is exactly what running them would give.
#[derive(Clone, Debug, Default)]
pub struct EpisodeMemo {
    /// Every episode from a start begins in the same state, so the movement an
    /// individual makes there sorts the remembered episodes into eight buckets, and a
    /// lookup searches one of them.
    first_state: Option<usize>,
    buckets: [MemoBucket; 8],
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

    /// Forgets every episode (for a new start position).
    pub fn clear(&mut self) {
        self.first_state = None;
        for b in &mut self.buckets {
            b.entries.clear();
            b.next = 0;
        }
    }

    /// The outcome of `controller` (whose [`Chromosome::planes`] are `planes`) from
    /// `start`, run or remembered. A memo serves one start until it is cleared.
    #[inline]
    pub fn run(
        &mut self,
        model: &Model,
        controller: &Chromosome,
        planes: &[u64; 3],
        start: &Start,
    ) -> EpisodeOutcome {
        let first = *self
            .first_state
            .get_or_insert_with(|| model.sense_predator(&start.predator, &start.prey).1.state());
        let bucket = &mut self.buckets[controller.action(first) as usize];
        let p = planes;
        for e in &bucket.entries {
            if ((e.planes[0] ^ p[0]) | (e.planes[1] ^ p[1]) | (e.planes[2] ^ p[2])) & e.visited == 0
            {
                return e.outcome;
            }
        }
        let (outcome, visited) = run_episode_visits(model, controller, start);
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

/// What a population did over a set of starts.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PopulationStats {
    pub mean: f64,
    pub best: f64,
    /// Index of the fittest individual (the first among equals).
    pub best_index: usize,
    /// Captures over all episodes of the population.
    pub capture_rate: f64,
    /// The fittest individual's capture rate.
    pub best_capture_rate: f64,
    /// Mean capture step over all capturing episodes of the population.
    pub mean_steps_to_capture: Option<f64>,
}

impl PopulationStats {
    pub fn of(evals: &[Evaluation]) -> Self {
        let mut best_index = 0;
        let (mut sum, mut captures, mut steps, mut episodes) = (0.0, 0u64, 0u64, 0u64);
        for (i, e) in evals.iter().enumerate() {
            if e.fitness > evals[best_index].fitness {
                best_index = i;
            }
            sum += e.fitness;
            captures += u64::from(e.captures);
            steps += e.capture_steps;
            episodes += u64::from(e.episodes);
        }
        PopulationStats {
            mean: sum / evals.len() as f64,
            best: evals[best_index].fitness,
            best_index,
            capture_rate: if episodes == 0 {
                0.0
            } else {
                captures as f64 / episodes as f64
            },
            best_capture_rate: evals[best_index].capture_rate(),
            mean_steps_to_capture: (captures > 0).then(|| steps as f64 / captures as f64),
        }
    }

    fn hash_into(&self, h: &mut Fingerprint) {
        h.f64(self.mean)
            .f64(self.best)
            .u64(self.best_index as u64)
            .f64(self.capture_rate)
            .f64(self.best_capture_rate)
            .f64(self.mean_steps_to_capture.unwrap_or(-1.0));
    }
}

/// One generation as selection saw it (its own random starts).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct GenerationRecord {
    pub generation: u32,
    pub stats: PopulationStats,
    /// The fittest individual on this generation's starts, kept for replay.
    pub best_chromosome: Chromosome,
    /// The population on the fixed positions, when this generation had that evaluation.
    pub fixed: Option<PopulationStats>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
enum Phase {
    /// Evaluating the population on the generation's own starts.
    Selection,
    /// Evaluating it on the fixed positions.
    Fixed,
    Done,
}

/// Everything that defines a trial in progress; serialisable, so a run can be saved
/// and resumed with the same results as an uninterrupted one.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct TrialState {
    pub config: Config,
    pub seed: u64,
    #[serde(with = "crate::cga::random::state_as_text")]
    rng: TrialRng,
    fixed_starts: Vec<Start>,
    starts: Vec<Start>,
    population: Vec<Chromosome>,
    generation: u32,
    phase: Phase,
    /// The next individual to evaluate in the current phase.
    cursor: usize,
    selection: Vec<Evaluation>,
    fixed: Vec<Evaluation>,
    history: Vec<GenerationRecord>,
}

/// One run of the CGA.
#[derive(Clone, Debug)]
pub struct Trial {
    state: TrialState,
    model: Model,
    // Scratch, rebuilt every generation.
    wheel: Roulette,
    offspring: Vec<Chromosome>,
    order: Vec<usize>,
    /// Remembers episodes from this generation's own starts (forgotten every generation).
    evaluator: Evaluator,
    /// Remembers episodes from the fixed positions, which never change in a trial, so
    /// what one fixed evaluation ran still serves the next ones.
    fixed_evaluator: Evaluator,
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
        let n = config.population;
        let state = TrialState {
            seed,
            rng,
            fixed_starts,
            starts,
            population,
            generation: 0,
            phase: Phase::Selection,
            cursor: 0,
            selection: vec![Evaluation::default(); n],
            fixed: vec![Evaluation::default(); n],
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
            evaluator: Evaluator::default(),
            fixed_evaluator: Evaluator::default(),
            state,
            model,
        }
    }

    /// Restores a saved trial, checking that its parts fit its configuration.
    pub fn from_state(state: TrialState) -> Result<Self, ConfigError> {
        state.config.validate()?;
        let c = &state.config;
        let bad = |what: &str| {
            ConfigError::new(
                "saved run",
                format!("{what} does not match its configuration"),
            )
        };
        if state.population.len() != c.population
            || state.selection.len() != c.population
            || state.fixed.len() != c.population
        {
            return Err(bad("population size"));
        }
        if state.starts.len() != c.starts_per_generation
            || state.fixed_starts.len() != c.fixed_positions
        {
            return Err(bad("number of start positions"));
        }
        if state.generation > c.generations
            || state.cursor > c.population
            || state.history.len() > state.generation as usize + 1
        {
            return Err(bad("generation counter"));
        }
        let model = Model::new(c);
        if !state
            .starts
            .iter()
            .chain(&state.fixed_starts)
            .all(|s| model.start_is_legal(s))
        {
            return Err(bad("a start position"));
        }
        Ok(Trial::with_model(state, model))
    }

    /// The saveable state (clone it or serialise it).
    pub fn state(&self) -> &TrialState {
        &self.state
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
        &self.state.fixed_starts
    }

    /// The current generation's own starts.
    pub fn starts(&self) -> &[Start] {
        &self.state.starts
    }

    /// One record per completed generation (and for the current one once selection has
    /// evaluated it).
    pub fn history(&self) -> &[GenerationRecord] {
        &self.state.history
    }

    /// Fraction of the current generation's evaluation that is done, in [0, 1].
    pub fn generation_progress(&self) -> f64 {
        let s = &self.state;
        let n = s.config.population as f64;
        let sel = s.starts.len() as f64;
        let fix = if self.fixed_due() {
            s.fixed_starts.len() as f64
        } else {
            0.0
        };
        let done = match s.phase {
            Phase::Selection => s.cursor as f64 * sel,
            Phase::Fixed => n * sel + s.cursor as f64 * fix,
            Phase::Done => return 1.0,
        };
        done / (n * (sel + fix))
    }

    fn fixed_due(&self) -> bool {
        let s = &self.state;
        s.config.fixed_positions > 0
            && (s.generation % s.config.fixed_interval == 0 || s.generation == s.config.generations)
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
        while self.state.phase != Phase::Done
            && (p.episodes < episode_budget || p.episodes == 0)
            && !(one_generation && p.generations > 0)
        {
            let per = match self.state.phase {
                Phase::Selection => self.state.starts.len(),
                _ => self.state.fixed_starts.len(),
            } as u64;
            let left = episode_budget.saturating_sub(p.episodes);
            let individuals = (left / per.max(1)).max(1) as usize;
            p.episodes += self.evaluate_some(individuals) as u64 * per;
            if self.state.cursor == self.state.config.population && self.end_phase() {
                p.generations += 1;
            }
        }
        p
    }

    /// Runs the trial to its end, calling `on_generation` after each generation.
    pub fn run(&mut self, mut on_generation: impl FnMut(&Trial)) {
        while !self.is_done() {
            self.step_generation();
            on_generation(self);
        }
    }

    /// Evaluates up to `count` individuals of the current phase; returns how many.
    fn evaluate_some(&mut self, count: usize) -> usize {
        let s = &mut self.state;
        let lo = s.cursor;
        let hi = (lo + count).min(s.config.population);
        let (starts, out, evaluator) = match s.phase {
            Phase::Selection => {
                if lo == 0 {
                    self.evaluator.forget(s.starts.len());
                }
                (&s.starts, &mut s.selection, &mut self.evaluator)
            }
            Phase::Fixed => (&s.fixed_starts, &mut s.fixed, &mut self.fixed_evaluator),
            Phase::Done => return 0,
        };
        evaluator.evaluate(&self.model, &s.population[lo..hi], starts, &mut out[lo..hi]);
        s.cursor = hi;
        hi - lo
    }

    /// Up to `count` individuals of the current phase from the cursor, and their
    /// starts: `(fixed, first, individuals, starts)`; None when the trial is done.
    fn pending(&self, count: usize) -> Option<(bool, usize, &[Chromosome], &[Start])> {
        let s = &self.state;
        let (fixed, starts) = match s.phase {
            Phase::Selection => (false, &s.starts),
            Phase::Fixed => (true, &s.fixed_starts),
            Phase::Done => return None,
        };
        let hi = (s.cursor + count.max(1)).min(s.config.population);
        Some((fixed, s.cursor, &s.population[s.cursor..hi], starts))
    }

    /// Takes the results of individuals `first..` of the current phase, evaluated
    /// elsewhere; true when they complete the generation. Results that are not the ones
    /// due, or could not come from these starts, are refused and change nothing.
    fn deliver(
        &mut self,
        fixed: bool,
        first: usize,
        results: &[Evaluation],
    ) -> Result<bool, BatchError> {
        let s = &self.state;
        let (phase, starts) = match s.phase {
            Phase::Selection => ("its own starts", s.starts.len()),
            Phase::Fixed => ("the fixed positions", s.fixed_starts.len()),
            Phase::Done => return Err(BatchError::new("the trial has already finished")),
        };
        if fixed != (s.phase == Phase::Fixed) || first != s.cursor {
            return Err(BatchError::new(format!(
                "generation {} is due for individuals {}.. from {phase}",
                s.generation, s.cursor
            )));
        }
        if results.is_empty() || first + results.len() > s.config.population {
            return Err(BatchError::new(format!(
                "{} results do not fit a population of {} from individual {first}",
                results.len(),
                s.config.population
            )));
        }
        let possible = |e: &Evaluation| {
            e.episodes as usize == starts
                && e.captures <= e.episodes
                && e.fitness.is_finite()
                && (e.captures > 0 || e.capture_steps == 0)
        };
        if !results.iter().all(possible) {
            return Err(BatchError::new(format!(
                "a result is not one of {starts} episodes"
            )));
        }
        let out = match self.state.phase {
            Phase::Selection => &mut self.state.selection,
            _ => &mut self.state.fixed,
        };
        out[first..first + results.len()].copy_from_slice(results);
        self.state.cursor = first + results.len();
        Ok(self.state.cursor == self.state.config.population && self.end_phase())
    }

    /// Closes the phase whose evaluation just finished; true when the generation is done.
    fn end_phase(&mut self) -> bool {
        self.state.cursor = 0;
        match self.state.phase {
            Phase::Selection => {
                let stats = PopulationStats::of(&self.state.selection);
                let record = GenerationRecord {
                    generation: self.state.generation,
                    best_chromosome: self.state.population[stats.best_index],
                    stats,
                    fixed: None,
                };
                self.state.history.push(record);
                if self.fixed_due() {
                    self.state.phase = Phase::Fixed;
                    return false;
                }
            }
            Phase::Fixed => {
                let fixed = PopulationStats::of(&self.state.fixed);
                if let Some(last) = self.state.history.last_mut() {
                    last.fixed = Some(fixed);
                }
            }
            Phase::Done => return false,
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
        self.wheel
            .rebuild_with(s.selection.iter().map(|e| e.fitness));
        self.offspring.clear();
        if s.config.elitism > 0 {
            let order = &mut self.order;
            order.clear();
            order.extend(0..s.population.len());
            // Fittest first; equal fitness keeps the lower index (stable sort).
            order.sort_by(|&a, &b| s.selection[b].fitness.total_cmp(&s.selection[a].fitness));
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
        for start in s.starts.iter_mut() {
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
            h.u64(r.generation.into());
            r.stats.hash_into(&mut h);
            h.bytes(r.best_chromosome.blocks());
            if let Some(f) = &r.fixed {
                f.hash_into(&mut h);
            }
        }
        for c in &s.population {
            h.bytes(c.blocks());
        }
        h.finish()
    }
}

/// Evaluates a population start by start, remembering episodes ([`EpisodeMemo`]); its
/// buffers are kept and reused, so evaluating allocates nothing once they have grown.
#[derive(Clone, Debug, Default)]
pub struct Evaluator {
    memos: Vec<EpisodeMemo>,
    /// Outcomes, one row per start.
    outcomes: Vec<EpisodeOutcome>,
    /// Each individual's [`Chromosome::planes`].
    planes: Vec<[u64; 3]>,
    /// Stay on the calling thread even where the `parallel` feature is on.
    single_threaded: bool,
}

impl Evaluator {
    /// An evaluator that never uses other cores (for benchmarks of one core).
    pub fn single_threaded() -> Self {
        Evaluator {
            single_threaded: true,
            ..Evaluator::default()
        }
    }

    /// Forgets remembered episodes: the next evaluation is from new start positions.
    pub fn forget(&mut self, starts: usize) {
        self.memos
            .resize_with(starts.max(self.memos.len()), EpisodeMemo::default);
        self.memos.iter_mut().for_each(EpisodeMemo::clear);
    }

    /// Evaluates `population` on `starts` into `out` (same length). Calls with the same
    /// starts may share remembered episodes; call [`Evaluator::forget`] before other
    /// starts. Natively (feature `parallel`) the starts run on all cores; each
    /// individual's outcomes are then summed in start order, as [`evaluate`] does, so
    /// the result is the same bit for bit.
    pub fn evaluate(
        &mut self,
        model: &Model,
        population: &[Chromosome],
        starts: &[Start],
        out: &mut [Evaluation],
    ) {
        let n = population.len();
        if self.memos.len() < starts.len() {
            self.memos.resize_with(starts.len(), EpisodeMemo::default);
        }
        self.outcomes.clear();
        self.outcomes
            .resize(n * starts.len(), EpisodeOutcome::default());
        self.planes.clear();
        self.planes
            .extend(population.iter().map(Chromosome::planes));
        let planes = &self.planes;
        let run_start =
            |(row, (memo, start)): (&mut [EpisodeOutcome], (&mut EpisodeMemo, &Start))| {
                for ((o, c), p) in row.iter_mut().zip(population).zip(planes) {
                    *o = memo.run(model, c, p, start);
                }
            };
        #[cfg(all(feature = "parallel", not(target_arch = "wasm32")))]
        if !self.single_threaded {
            use rayon::prelude::*;
            self.outcomes
                .par_chunks_mut(n.max(1))
                .zip(self.memos.par_iter_mut().zip(starts.par_iter()))
                .for_each(run_start);
        }
        if cfg!(not(all(feature = "parallel", not(target_arch = "wasm32")))) || self.single_threaded
        {
            self.outcomes
                .chunks_mut(n.max(1))
                .zip(self.memos.iter_mut().zip(starts.iter()))
                .for_each(run_start);
        }
        let outcomes = &self.outcomes;
        for (i, e) in out.iter_mut().enumerate() {
            *e = Evaluation::of((0..starts.len()).map(|j| outcomes[j * n + i]));
        }
    }
}

/// Which share of which generation a batch is (see [`Experiment::next_batch`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct BatchKey {
    /// The trial, 0-based.
    pub trial: u32,
    pub generation: u32,
    /// From the trial's fixed positions (else from the generation's own starts).
    pub fixed: bool,
    /// The first individual's index in the population.
    pub first: usize,
    /// How many individuals, in population order.
    pub len: usize,
}

/// A share of a generation's evaluation, to be evaluated elsewhere.
#[derive(Clone, Copy, Debug)]
pub struct Batch<'a> {
    pub key: BatchKey,
    pub individuals: &'a [Chromosome],
    pub starts: &'a [Start],
}

/// Why results handed back to [`Experiment::complete_batch`] were refused.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BatchError(String);

impl BatchError {
    fn new(message: impl Into<String>) -> Self {
        BatchError(message.into())
    }
}

impl std::fmt::Display for BatchError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "these results are not the ones due: {}", self.0)
    }
}

impl std::error::Error for BatchError {}

/// Evaluates batches away from their experiment (the page's Web Worker),
/// remembering episodes ([`EpisodeMemo`]) as a trial does: those from the fixed
/// positions across batches and generations, those from a generation's own starts
/// across its batches. What it remembers changes its speed, never its results.
#[derive(Clone, Debug)]
pub struct BatchEvaluator {
    model: Model,
    own: MemoOfStarts,
    fixed: MemoOfStarts,
    out: Vec<Evaluation>,
}

/// An evaluator and the starts its memo is for.
#[derive(Clone, Debug, Default)]
struct MemoOfStarts {
    starts: Vec<Start>,
    evaluator: Evaluator,
}

impl BatchEvaluator {
    /// An evaluator for experiments of `config`.
    pub fn new(config: &Config) -> Result<Self, ConfigError> {
        config.validate()?;
        Ok(BatchEvaluator {
            model: Model::new(config),
            own: MemoOfStarts::default(),
            fixed: MemoOfStarts::default(),
            out: Vec::new(),
        })
    }

    /// Evaluates `individuals` on `starts` (a batch's), one result per individual.
    pub fn evaluate(
        &mut self,
        fixed: bool,
        individuals: &[Chromosome],
        starts: &[Start],
    ) -> &[Evaluation] {
        let memo = if fixed {
            &mut self.fixed
        } else {
            &mut self.own
        };
        if memo.starts != starts {
            memo.starts.clear();
            memo.starts.extend_from_slice(starts);
            memo.evaluator.forget(starts.len());
        }
        self.out.clear();
        self.out.resize(individuals.len(), Evaluation::default());
        memo.evaluator
            .evaluate(&self.model, individuals, starts, &mut self.out);
        &self.out
    }
}

/// A finished trial, as reported.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrialRecord {
    pub trial: u32,
    pub seed: u64,
    pub history: Vec<GenerationRecord>,
    /// 16 hex digits.
    pub fingerprint: String,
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
    finished: Vec<TrialRecord>,
    current: Option<Trial>,
}

/// A run's fingerprint from its configuration, base seed and its trials' fingerprints
/// (16 hex digits each, in trial order): what [`Experiment::fingerprint`] gives, and
/// what a saved run file is checked against.
pub fn run_fingerprint<'a>(
    config: &Config,
    seed: u64,
    trial_fingerprints: impl IntoIterator<Item = &'a str>,
) -> u64 {
    let mut h = Fingerprint::default();
    h.str(&config.to_json()).u64(seed);
    for t in trial_fingerprints {
        h.str(t);
    }
    h.finish()
}

/// The saveable state of an [`Experiment`].
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct ExperimentState {
    pub config: Config,
    pub seed: u64,
    pub finished: Vec<TrialRecord>,
    pub current: Option<TrialState>,
}

impl Experiment {
    pub fn new(config: Config, seed: u64) -> Result<Self, ConfigError> {
        let first = Trial::new(config.clone(), seed)?;
        Ok(Experiment {
            config,
            seed,
            finished: Vec::new(),
            current: Some(first),
        })
    }

    pub fn config(&self) -> &Config {
        &self.config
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
    pub fn next_batch(&self, max_individuals: usize) -> Option<Batch<'_>> {
        let trial = self.current.as_ref()?;
        let (fixed, first, individuals, starts) = trial.pending(max_individuals)?;
        Some(Batch {
            key: BatchKey {
                trial: self.trial_index(),
                generation: trial.generation(),
                fixed,
                first,
                len: individuals.len(),
            },
            individuals,
            starts,
        })
    }

    /// Takes back the results of the batch `key` (one evaluation per individual, in
    /// order), as if it had been evaluated here, and moves on to the next trial when
    /// the trial ends. Results for any other batch than the one due are refused.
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
        let done = trial.deliver(key.fixed, key.first, results)?;
        let episodes = results.iter().map(|e| u64::from(e.episodes)).sum();
        if trial.is_done() {
            self.finish_trial();
        }
        Ok(Progress {
            generations: u32::from(done),
            episodes,
        })
    }

    fn finish_trial(&mut self) {
        let Some(trial) = self.current.take() else {
            return;
        };
        let k = self.finished.len() as u32;
        self.finished.push(TrialRecord {
            trial: k,
            seed: trial.seed(),
            fingerprint: hex(trial.fingerprint()),
            history: trial.state.history,
        });
        if k + 1 < self.config.trials {
            let seed = trial_seed(self.seed, k + 1);
            self.current = Some(Trial::new(self.config.clone(), seed).expect("validated config"));
        }
    }

    /// The run's fingerprint: configuration, seed and every trial's fingerprint (the
    /// trial in progress counts with its state so far).
    pub fn fingerprint(&self) -> u64 {
        let current = self.current.as_ref().map(|t| hex(t.fingerprint()));
        run_fingerprint(
            &self.config,
            self.seed,
            self.finished
                .iter()
                .map(|t| t.fingerprint.as_str())
                .chain(current.as_deref()),
        )
    }

    pub fn state(&self) -> ExperimentState {
        ExperimentState {
            config: self.config.clone(),
            seed: self.seed,
            finished: self.finished.clone(),
            current: self.current.as_ref().map(|t| t.state().clone()),
        }
    }

    pub fn from_state(s: ExperimentState) -> Result<Self, ConfigError> {
        s.config.validate()?;
        let current = s.current.map(Trial::from_state).transpose()?;
        if let Some(t) = &current {
            if t.config() != &s.config {
                return Err(ConfigError::new(
                    "saved run",
                    "the trial's configuration differs from the run's",
                ));
            }
        }
        let bad = |what: &str| Err(ConfigError::new("saved run", what.to_string()));
        let done = s.finished.len() as u64;
        match &current {
            Some(_) if done >= u64::from(s.config.trials) => {
                return bad("it has a trial in progress after all its trials finished")
            }
            None if done != u64::from(s.config.trials) => {
                return bad("it has no trial in progress, but not all its trials finished")
            }
            Some(t) if t.seed() != trial_seed(s.seed, done as u32) => {
                return bad("the trial in progress does not have the seed its position gives")
            }
            _ => {}
        }
        for (k, t) in s.finished.iter().enumerate() {
            if u64::from(t.trial) != k as u64 || t.seed != trial_seed(s.seed, k as u32) {
                return bad("a finished trial's number or seed does not match its position");
            }
        }
        Ok(Experiment {
            config: s.config,
            seed: s.seed,
            finished: s.finished,
            current,
        })
    }
}
