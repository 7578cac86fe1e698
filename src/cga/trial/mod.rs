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
//!
//! The same trial evolves prey against a fixed predator, or predators and prey together
//! (its [`Setup`], docs/model.md section 10): every population is drawn after the
//! fixed positions in the setup's order, evaluated in that order in each phase, and
//! bred in that order before the next generation's starts are drawn.

mod breed;
mod saved;
mod share;
mod state;

pub use share::{ShareError, SharedTrial};
pub(crate) use state::Pending;
pub use state::TrialState;

use crate::cga::batch::BatchError;
use crate::cga::bounds;
use crate::cga::chromosome::Chromosome;
use crate::cga::coevolution::Setup;
use crate::cga::evaluation::{Evaluation, Evaluators};
use crate::cga::fingerprint::Fingerprint;
use crate::cga::operators::random_chromosome;
use crate::cga::random::{trial_rng, TrialRng};
use crate::cga::record::{GenerationRecord, PopulationStats};
use crate::cga::side::Role;
use crate::config::{Config, ConfigError};
use crate::world::episode::{Model, Start};
use breed::Breeder;
use state::{Lineage, Phase, FIXED, OWN};

/// One run of the CGA.
#[derive(Clone, Debug)]
pub struct Trial {
    state: TrialState,
    model: Model,
    breeder: Breeder,
    /// Remember episodes from this generation's own starts (forgotten every
    /// generation) and from the fixed positions, which never change in a trial, so
    /// what one fixed evaluation ran still serves the next ones.
    evaluators: Evaluators,
    /// The fingerprint of the state as it is, once asked for: the records and the
    /// populations it hashes change only when a phase ends ([`Trial::end_phase`]), which
    /// forgets it, and the page reads it with every status.
    fingerprint: std::sync::OnceLock<u64>,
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
    /// A new trial of the paper's experiment: draws the fixed positions, generation 0
    /// and its starts.
    pub fn new(config: Config, seed: u64) -> Result<Self, ConfigError> {
        Trial::with_setup(config, seed, Setup::default())
    }

    /// A new trial of `setup`: draws the fixed positions, each population's
    /// generation 0 in the setup's order, and the generation's starts.
    pub fn with_setup(config: Config, seed: u64, setup: Setup) -> Result<Self, ConfigError> {
        config.validate()?;
        let model = Model::new(&config);
        let (fixed_starts, mut rng) = draw_fixed_starts(&model, &config, seed);
        let lineages = setup
            .roles()
            .iter()
            .map(|_| Lineage {
                population: (0..config.population)
                    .map(|_| random_chromosome(&mut rng))
                    .collect(),
                results: [
                    vec![Evaluation::default(); config.population],
                    vec![Evaluation::default(); config.population],
                ],
                history: Vec::with_capacity(config.generations as usize + 1),
            })
            .collect();
        let starts = (0..config.starts_per_generation)
            .map(|_| model.draw_start(&mut rng))
            .collect();
        let state = TrialState {
            seed,
            setup,
            rng,
            generation: 0,
            phase: Phase::Selection,
            evaluating: 0,
            cursor: 0,
            starts: [starts, fixed_starts],
            lineages,
            config,
        };
        Ok(Trial::with_model(state, model))
    }

    fn with_model(state: TrialState, model: Model) -> Self {
        let n = state.config.population;
        Trial {
            breeder: Breeder::with_capacity(n),
            evaluators: Evaluators::default(),
            state,
            model,
            fingerprint: std::sync::OnceLock::new(),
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

    /// Each population's records, in the setup's order, once the trial is no longer
    /// needed.
    pub(crate) fn into_histories(self) -> Vec<Vec<GenerationRecord>> {
        self.state.lineages.into_iter().map(|l| l.history).collect()
    }

    /// What the trial evolves.
    pub fn setup(&self) -> &Setup {
        &self.state.setup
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

    /// The current population (the first, in a co-evolution: the predators).
    pub fn population(&self) -> &[Chromosome] {
        &self.state.lineages[0].population
    }

    /// The current population of `role`, if the trial evolves one.
    pub fn population_of(&self, role: Role) -> Option<&[Chromosome]> {
        let p = self.state.setup.population_of(role)?;
        Some(&self.state.lineages[p].population)
    }

    /// The fixed start positions of this trial.
    pub fn fixed_starts(&self) -> &[Start] {
        &self.state.starts[FIXED]
    }

    /// The current generation's own starts.
    pub fn starts(&self) -> &[Start] {
        &self.state.starts[OWN]
    }

    /// One record per completed generation (and for the current one once selection has
    /// evaluated it), of the first population (in a co-evolution: the predators).
    pub fn history(&self) -> &[GenerationRecord] {
        &self.state.lineages[0].history
    }

    /// The records of the population of `role`, if the trial evolves one.
    pub fn history_of(&self, role: Role) -> Option<&[GenerationRecord]> {
        let p = self.state.setup.population_of(role)?;
        Some(&self.state.lineages[p].history)
    }

    /// Why `later` is not this trial run further, if it is not: it must be at this
    /// point or past it, and every population's records must begin with these (the
    /// seed, configuration and setup are the caller's to compare).
    pub(crate) fn check_continued_by(&self, later: &Trial) -> Result<(), String> {
        let (now, then) = (self.state.position(), later.state.position());
        if then < now {
            return Err(format!(
                "it is at generation {}, before generation {} already reached",
                then.0, now.0
            ));
        }
        if !later.state.extends(&self.state) {
            return Err("its records do not begin with the records already taken".into());
        }
        Ok(())
    }

    /// Fraction of the current generation's evaluation that is done, in [0, 1].
    pub fn generation_progress(&self) -> f64 {
        let s = &self.state;
        let Some((r, p)) = s.round() else {
            return 1.0;
        };
        let n = s.config.population as f64;
        let populations = s.lineages.len() as f64;
        let episodes = |k: usize| {
            if k == FIXED && !self.fixed_due() {
                0.0
            } else {
                s.starts[k].len() as f64
            }
        };
        let done = (OWN..r).map(|k| populations * n * episodes(k)).sum::<f64>()
            + (p as f64 * n + s.cursor as f64) * episodes(r);
        done / (populations * n * (episodes(OWN) + episodes(FIXED)))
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
        let (r, _) = self.state.round()?;
        let per = self.state.starts[r].len() as u64;
        let count = (episode_budget / per.max(1)).max(1) as usize;
        let due = self.state.pending(count)?;
        let results = self.evaluators.evaluate(
            &self.model,
            &due.side,
            due.fixed,
            due.individuals,
            due.starts,
        );
        let episodes = results.len() as u64 * per;
        let (role, fixed, first) = (due.side.role(), due.fixed, due.first);
        let phase_done = self
            .state
            .accept(role, fixed, first, results)
            .expect("the share due, evaluated here");
        let generations = u32::from(phase_done && self.end_phase());
        Some(Progress {
            generations,
            episodes,
        })
    }

    /// Evaluates here, with the trial's own memos, the individuals of the current phase
    /// from `skip` past the cursor to the phase's end, without taking their results in:
    /// a phase shared with an evaluator elsewhere, which evaluates the first `skip`.
    /// Both are then [`Trial::deliver`]ed in order. None when the trial is done.
    pub(crate) fn evaluate_after(&mut self, skip: usize) -> Option<Vec<Evaluation>> {
        let due = self.state.pending(usize::MAX)?;
        let individuals = due.individuals.get(skip..).unwrap_or_default();
        if individuals.is_empty() {
            return Some(Vec::new());
        }
        let results =
            self.evaluators
                .evaluate(&self.model, &due.side, due.fixed, individuals, due.starts);
        Some(results.to_vec())
    }

    /// Runs the trial to its end, calling `on_generation` after each generation.
    pub fn run(&mut self, mut on_generation: impl FnMut(&Trial)) {
        while !self.is_done() {
            self.step_generation();
            on_generation(self);
        }
    }

    /// Up to `count` individuals of the current phase from the cursor, with their
    /// side and starts; None when the trial is done.
    pub(crate) fn pending(&self, count: usize) -> Option<Pending<'_>> {
        self.state.pending(count)
    }

    /// Takes the results of individuals `first..` of the current phase (of the
    /// population of `role`), evaluated elsewhere; true when they complete the
    /// generation. Results that are not the ones due, or could not come from these
    /// starts, are refused and change nothing.
    pub(crate) fn deliver(
        &mut self,
        role: Role,
        fixed: bool,
        first: usize,
        results: &[Evaluation],
    ) -> Result<bool, BatchError> {
        Ok(self.state.accept(role, fixed, first, results)? && self.end_phase())
    }

    /// Closes the phase whose evaluation just finished; true when the generation is done.
    fn end_phase(&mut self) -> bool {
        let s = &mut self.state;
        let Some((r, p)) = s.round() else {
            return false;
        };
        self.fingerprint.take();
        s.cursor = 0;
        let lineage = &mut s.lineages[p];
        let stats = PopulationStats::of(&lineage.results[r]);
        if r == OWN {
            lineage.history.push(GenerationRecord {
                generation: s.generation,
                best_chromosome: lineage.population[stats.best_index],
                stats,
                fixed: None,
                fixed_best: None,
            });
        } else if let Some(last) = lineage.history.last_mut() {
            last.fixed = Some(stats);
            if !s.setup.is_paper() {
                last.fixed_best = Some(lineage.population[stats.best_index]);
            }
        }
        // The next population in this phase, or the fixed evaluation, or breeding.
        if p + 1 < s.lineages.len() {
            s.evaluating = p + 1;
            return false;
        }
        s.evaluating = 0;
        if r == OWN && self.fixed_due() {
            self.state.phase = Phase::Fixed;
            return false;
        }
        self.next_generation();
        true
    }

    /// Breeds the next generation of every population (in the setup's order) from its
    /// selection fitness and draws the generation's starts, or ends the trial.
    fn next_generation(&mut self) {
        let s = &mut self.state;
        if s.generation >= s.config.generations {
            s.phase = Phase::Done;
            return;
        }
        for lineage in &mut s.lineages {
            self.breeder.breed(&s.config, lineage, &mut s.rng);
        }
        s.generation += 1;
        for start in s.starts[OWN].iter_mut() {
            *start = self.model.draw_start(&mut s.rng);
        }
        s.phase = Phase::Selection;
    }

    /// The trial's fingerprint: configuration, seed, every record and the population
    /// (and, beyond the paper's trial, its setup and every population's).
    pub fn fingerprint(&self) -> u64 {
        *self.fingerprint.get_or_init(|| self.hash_state())
    }

    fn hash_state(&self) -> u64 {
        let s = &self.state;
        let mut h = Fingerprint::default();
        h.str(&s.config.to_json()).u64(s.seed);
        if !s.setup.is_paper() {
            let setup = serde_json::to_string(&s.setup).expect("a setup always serialises");
            h.str(&setup);
        }
        for l in &s.lineages {
            for r in &l.history {
                r.hash_into(&mut h);
            }
            for c in &l.population {
                h.bytes(c.blocks());
            }
        }
        h.finish()
    }
}

/// The fixed positions a trial of `config` and `seed` draws first, and the generator
/// after them.
fn draw_fixed_starts(model: &Model, config: &Config, seed: u64) -> (Vec<Start>, TrialRng) {
    let mut rng = trial_rng(seed);
    let starts = (0..config.fixed_positions)
        .map(|_| model.draw_start(&mut rng))
        .collect();
    (starts, rng)
}

/// The fixed positions of the trial of `config` and `seed` (whatever it evolves): what
/// its fixed evaluations and its CIAO matrix run on, known without running it.
pub fn fixed_starts(config: &Config, seed: u64) -> Vec<Start> {
    draw_fixed_starts(&Model::new(config), config, seed).0
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cga::coevolution::Setup;

    /// A trial whose every phase is shared: the first part evaluated "elsewhere" (a
    /// [`crate::cga::batch::BatchEvaluator`], as a helping worker does), the rest by
    /// [`Trial::evaluate_after`], both delivered in order, ends as one run in place.
    #[test]
    fn a_trial_with_its_phases_shared_ends_as_one_run_in_place() {
        let config = Config {
            population: 20,
            generations: 4,
            starts_per_generation: 3,
            fixed_positions: 4,
            fixed_interval: 2,
            ..Config::default()
        };
        for setup in [Setup::default(), Setup::Coevolution] {
            let mut here = Trial::with_setup(config.clone(), 5, setup).unwrap();
            here.run(|_| {});
            let mut shared = Trial::with_setup(config.clone(), 5, setup).unwrap();
            let mut helper = crate::cga::batch::BatchEvaluator::new(&config).unwrap();
            let mut parts = [1usize, 7, 13, 0].into_iter().cycle();
            while !shared.is_done() {
                let h = parts.next().unwrap();
                let due = shared.pending(h.max(1)).unwrap();
                let (role, fixed, first) = (due.side.role(), due.fixed, due.first);
                let theirs = if h == 0 {
                    Vec::new()
                } else {
                    helper
                        .evaluate_as(&due.side, fixed, due.individuals, due.starts)
                        .to_vec()
                };
                let ours = shared.evaluate_after(theirs.len()).unwrap();
                if !theirs.is_empty() {
                    shared.deliver(role, fixed, first, &theirs).unwrap();
                }
                if !ours.is_empty() {
                    shared
                        .deliver(role, fixed, first + theirs.len(), &ours)
                        .unwrap();
                }
            }
            assert_eq!(shared.fingerprint(), here.fingerprint(), "{setup:?}");
        }
    }
}
