//! One trial's world for watching a predator: its fixed start positions, recorded
//! episodes ([`Replay`]) and evaluations ([`Score`]) of any chromosome, evolved or
//! edited by hand.
//!
//! A trial's fixed positions are the first draws of its seed's generator (see
//! [`crate::cga::trial`]), so a world can be rebuilt from a configuration and a seed
//! alone: an exported run file or a shared link finds the same 100 starts again.

use super::{js_error, Params, Policy};
use crate::cga::chromosome::{Chromosome, BLOCKS};
use crate::cga::evaluation::{evaluate, Evaluation};
use crate::cga::random::trial_rng;
use crate::cga::side::Side;
use crate::cga::trial::Trial;
use crate::config::{Config, ConfigError};
use crate::world::episode::{Model, PreyController, Simulation, Start, StepRecord};
use crate::world::geometry::Pose;
use crate::world::prey_perception::prey_state;
use crate::world::sensors::Reading;
use wasm_bindgen::prelude::*;

/// A trial's model and fixed start positions.
#[wasm_bindgen]
#[derive(Clone, Debug)]
pub struct World {
    model: Model,
    seed: u64,
    fixed: Vec<Start>,
}

impl World {
    /// The world of the trial with `seed`; `fixed` when the caller already has the
    /// trial's fixed starts, else they are drawn again from the seed.
    pub(crate) fn for_trial(
        config: &Config,
        seed: u64,
        fixed: Option<&[Start]>,
    ) -> Result<World, ConfigError> {
        let fixed = match fixed {
            Some(f) => f.to_vec(),
            None => Trial::new(config.clone(), seed)?.fixed_starts().to_vec(),
        };
        Ok(World {
            model: Model::new(config),
            seed,
            fixed,
        })
    }

    /// The trial's fixed start positions.
    pub(crate) fn fixed_starts(&self) -> &[Start] {
        &self.fixed
    }

    fn start(&self, start: usize) -> Result<&Start, JsError> {
        if self.fixed.is_empty() {
            return Err(js_error(
                "This run has no fixed start positions (fixed_positions is 0); choose a random start.",
            ));
        }
        start
            .checked_sub(1)
            .and_then(|i| self.fixed.get(i))
            .ok_or_else(|| {
                js_error(format!(
                    "Start position {start} does not exist: choose 1 to {}.",
                    self.fixed.len()
                ))
            })
    }
}

#[wasm_bindgen]
impl World {
    /// The world of the first trial of these parameters.
    #[wasm_bindgen(constructor)]
    pub fn new(params: &Params) -> Result<World, JsError> {
        World::for_trial(&params.0.config, params.0.seed, None).map_err(js_error)
    }

    /// The trial's seed, as decimal text.
    pub fn seed(&self) -> String {
        self.seed.to_string()
    }

    /// How many fixed start positions there are.
    pub fn fixed_count(&self) -> usize {
        self.fixed.len()
    }

    /// Steps per episode.
    pub fn steps(&self) -> u32 {
        self.model.steps
    }

    /// Fixed start `start` (1-based) as `[predator x, y, heading, prey x, y, heading]`.
    pub fn start_values(&self, start: usize) -> Result<Vec<f64>, JsError> {
        Ok(self.start(start)?.to_degrees().to_vec())
    }

    /// Records `policy`'s episode from fixed start `start` (1-based).
    pub fn replay(&self, policy: &Policy, start: usize) -> Result<Replay, JsError> {
        let s = *self.start(start)?;
        Ok(Replay::record(
            &self.model,
            policy.chromosome,
            PreyController::Rule,
            s,
            StartKind::Fixed(start as u32),
        ))
    }

    /// Records `policy`'s episode against the evolved prey `prey` from fixed start
    /// `start` (1-based): the pair a prey run or a co-evolution replays
    /// (docs/model.md section 11).
    pub fn replay_against(
        &self,
        policy: &Policy,
        prey: &Policy,
        start: usize,
    ) -> Result<Replay, JsError> {
        let s = *self.start(start)?;
        Ok(Replay::record(
            &self.model,
            policy.chromosome,
            PreyController::Evolved(prey.chromosome),
            s,
            StartKind::Fixed(start as u32),
        ))
    }

    /// [`World::replay_against`] from a random start (as [`World::replay_random`]).
    pub fn replay_random_against(&self, policy: &Policy, prey: &Policy, draw: u32) -> Replay {
        let mut rng = trial_rng(u64::from(draw));
        let s = self.model.draw_start(&mut rng);
        Replay::record(
            &self.model,
            policy.chromosome,
            PreyController::Evolved(prey.chromosome),
            s,
            StartKind::Random(draw),
        )
    }

    /// `policy` against the evolved prey `prey` over the fixed start positions,
    /// scored for the predator (its capture rate is the pair's).
    pub fn evaluate_against(&self, policy: &Policy, prey: &Policy) -> Result<Score, JsError> {
        if self.fixed.is_empty() {
            return Err(js_error(
                "This run has no fixed start positions (fixed_positions is 0) to evaluate on.",
            ));
        }
        let side = Side::Predator {
            against: PreyController::Evolved(prey.chromosome),
        };
        Ok(Score(crate::cga::evaluation::evaluate_as(
            &self.model,
            &side,
            &policy.chromosome,
            &self.fixed,
        )))
    }

    /// The prey `prey` against the predator `predator` over the fixed start
    /// positions, scored for the prey (docs/model.md section 11: its fitness is the
    /// closest approach, or less when caught; one minus its capture rate is its
    /// escape rate).
    pub fn evaluate_prey(&self, prey: &Policy, predator: &Policy) -> Result<Score, JsError> {
        if self.fixed.is_empty() {
            return Err(js_error(
                "This run has no fixed start positions (fixed_positions is 0) to evaluate on.",
            ));
        }
        let side = Side::Prey {
            against: predator.chromosome,
        };
        Ok(Score(crate::cga::evaluation::evaluate_as(
            &self.model,
            &side,
            &prey.chromosome,
            &self.fixed,
        )))
    }

    /// Records `policy`'s episode from a random start, drawn from its own generator
    /// seeded with `draw` (so the same number gives the same start again).
    pub fn replay_random(&self, policy: &Policy, draw: u32) -> Replay {
        let mut rng = trial_rng(u64::from(draw));
        let s = self.model.draw_start(&mut rng);
        Replay::record(
            &self.model,
            policy.chromosome,
            PreyController::Rule,
            s,
            StartKind::Random(draw),
        )
    }

    /// The robots standing at fixed start `start` (1-based), before anything moves.
    pub fn still(&self, start: usize) -> Result<Replay, JsError> {
        let s = *self.start(start)?;
        let mut model = self.model.clone();
        model.steps = 0;
        let mut r = Replay::record(
            &model,
            Chromosome::uniform(0),
            PreyController::Rule,
            s,
            StartKind::Fixed(start as u32),
        );
        r.model.steps = self.model.steps;
        Ok(r)
    }

    /// `policy`'s fitness and captures over the fixed start positions.
    pub fn evaluate(&self, policy: &Policy) -> Result<Score, JsError> {
        if self.fixed.is_empty() {
            return Err(js_error(
                "This run has no fixed start positions (fixed_positions is 0) to evaluate on.",
            ));
        }
        Ok(Score(evaluate(
            &self.model,
            &policy.chromosome,
            &self.fixed,
        )))
    }

    /// How often `policy` is in each of the 64 states over all fixed starts (a
    /// `Uint32Array`, counting the states it acted in).
    pub fn fixed_visits(&self, policy: &Policy) -> Vec<u32> {
        self.fixed_visits_of(policy.chromosome, PreyController::Rule, false)
    }

    /// How often the pair `policy` (predator) and `prey` is in each of the 64 states
    /// of the predator (`of_prey` false) or of the prey (true) over all fixed starts.
    pub fn fixed_visits_against(&self, policy: &Policy, prey: &Policy, of_prey: bool) -> Vec<u32> {
        self.fixed_visits_of(
            policy.chromosome,
            PreyController::Evolved(prey.chromosome),
            of_prey,
        )
    }
}

impl World {
    fn fixed_visits_of(
        &self,
        predator: Chromosome,
        prey: PreyController,
        of_prey: bool,
    ) -> Vec<u32> {
        let mut visits = vec![0u32; BLOCKS];
        for s in &self.fixed {
            let mut sim = Simulation::against(&self.model, s, prey);
            while !sim.finished(&self.model) {
                let r = sim.step(&self.model, &predator);
                let state = if of_prey {
                    r.prey_state
                } else {
                    r.percept.state()
                };
                visits[state] += 1;
            }
        }
        visits
    }
}

/// An evaluation as the page reports it.
#[wasm_bindgen]
#[derive(Clone, Copy, Debug)]
pub struct Score(Evaluation);

#[wasm_bindgen]
impl Score {
    /// The mean episode score.
    pub fn fitness(&self) -> f64 {
        self.0.fitness
    }
    pub fn captures(&self) -> u32 {
        self.0.captures
    }
    pub fn episodes(&self) -> u32 {
        self.0.episodes
    }
    /// Captures per episode, 0..1.
    pub fn capture_rate(&self) -> f64 {
        self.0.capture_rate()
    }
    /// The mean capture step over capturing episodes (undefined without captures).
    pub fn mean_steps_to_capture(&self) -> Option<f64> {
        self.0.mean_steps_to_capture()
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum StartKind {
    Fixed(u32),
    Random(u32),
}

/// One recorded episode. Frame 0 is the start; frame t shows the poses after step t.
/// At each frame the predator's situation is what it senses at those poses, and its
/// action is the movement it makes next.
#[wasm_bindgen]
#[derive(Clone, Debug)]
pub struct Replay {
    pub(crate) model: Model,
    chromosome: Chromosome,
    prey: PreyController,
    start: Start,
    kind: StartKind,
    trace: Vec<StepRecord>,
    /// Per frame: state, predator action, prey action.
    states: Vec<u8>,
    actions: Vec<u8>,
    prey_actions: Vec<u8>,
    /// Per frame: the prey's state (docs/model.md section 11).
    prey_states: Vec<u8>,
    visits: [u32; BLOCKS],
    prey_visits: [u32; BLOCKS],
}

/// What the arena shows at one frame.
pub(crate) struct FrameView {
    pub predator: Pose,
    pub prey: Pose,
    pub predator_readings: [Reading; 7],
    pub prey_readings: [Reading; 8],
}

impl Replay {
    fn record(
        model: &Model,
        chromosome: Chromosome,
        prey: PreyController,
        start: Start,
        kind: StartKind,
    ) -> Replay {
        let mut sim = Simulation::against(model, &start, prey);
        let steps = model.steps as usize;
        let mut trace = Vec::with_capacity(steps);
        let (mut states, mut actions, mut prey_actions) = (
            Vec::with_capacity(steps + 1),
            Vec::with_capacity(steps + 1),
            Vec::with_capacity(steps + 1),
        );
        let mut prey_states = Vec::with_capacity(steps + 1);
        let mut visits = [0u32; BLOCKS];
        let mut prey_visits = [0u32; BLOCKS];
        while !sim.finished(model) {
            let r = sim.step(model, &chromosome);
            let state = r.percept.state();
            visits[state] += 1;
            prey_visits[r.prey_state] += 1;
            states.push(state as u8);
            actions.push(r.predator_action);
            prey_actions.push(r.prey_action);
            prey_states.push(r.prey_state as u8);
            trace.push(r);
        }
        // The last frame: what each robot would sense and do next.
        let (_, percept) = model.sense_predator(&sim.predator, &sim.prey);
        let (prey_readings, rule_action) = model.sense_prey(&sim.prey, &sim.predator);
        let last_prey_state = prey_state(&prey_readings);
        states.push(percept.state() as u8);
        actions.push(chromosome.action(percept.state()));
        prey_actions.push(match prey {
            PreyController::Rule => rule_action,
            PreyController::Evolved(program) => program.action(last_prey_state),
        });
        prey_states.push(last_prey_state as u8);
        Replay {
            model: model.clone(),
            chromosome,
            prey,
            start,
            kind,
            trace,
            states,
            actions,
            prey_actions,
            prey_states,
            visits,
            prey_visits,
        }
    }

    fn clamp(&self, frame: u32) -> usize {
        (frame as usize).min(self.trace.len())
    }

    pub(crate) fn poses(&self, frame: u32) -> (Pose, Pose) {
        match self.clamp(frame) {
            0 => (self.start.predator, self.start.prey),
            f => (self.trace[f - 1].predator, self.trace[f - 1].prey),
        }
    }

    /// The predator's centre at each step up to `frame`, for its trail.
    pub(crate) fn trail(&self, frame: u32) -> impl Iterator<Item = (Pose, Pose)> + '_ {
        let end = self.clamp(frame);
        std::iter::once((self.start.predator, self.start.prey))
            .chain(self.trace[..end].iter().map(|r| (r.predator, r.prey)))
    }

    pub(crate) fn view(&self, frame: u32) -> FrameView {
        let (predator, prey) = self.poses(frame);
        let (predator_readings, _) = self.model.sense_predator(&predator, &prey);
        let (prey_readings, _) = self.model.sense_prey(&prey, &predator);
        FrameView {
            predator,
            prey,
            predator_readings,
            prey_readings,
        }
    }

    pub(crate) fn capture_step(&self) -> Option<u32> {
        self.trace.last().filter(|r| r.captured).map(|r| r.t)
    }
}

#[wasm_bindgen]
impl Replay {
    /// Frames to show: the start plus one per step taken.
    pub fn frames(&self) -> u32 {
        self.trace.len() as u32 + 1
    }

    /// Steps taken (fewer than the episode length when the prey was caught).
    pub fn steps(&self) -> u32 {
        self.trace.len() as u32
    }

    /// The step of the capture, if the predator caught the prey.
    pub fn captured_at(&self) -> Option<u32> {
        self.capture_step()
    }

    /// The episode's score (its fitness contribution).
    pub fn score(&self) -> f64 {
        self.trace.last().map_or(0.0, |r| r.score)
    }

    /// The score so far at `frame` (0 at the start).
    pub fn score_at(&self, frame: u32) -> f64 {
        match self.clamp(frame) {
            0 => 0.0,
            f => self.trace[f - 1].score,
        }
    }

    /// The centre distance at `frame`.
    pub fn distance_at(&self, frame: u32) -> f64 {
        let (a, b) = self.poses(frame);
        a.position.distance(b.position)
    }

    /// The predator's state (8·obstacle + target) at `frame`.
    pub fn state_at(&self, frame: u32) -> u8 {
        self.states[self.clamp(frame)]
    }

    /// The predator's next movement code at `frame`.
    pub fn action_at(&self, frame: u32) -> u8 {
        self.actions[self.clamp(frame)]
    }

    /// The prey's next movement code at `frame`.
    pub fn prey_action_at(&self, frame: u32) -> u8 {
        self.prey_actions[self.clamp(frame)]
    }

    /// Whether `frame` is the last one (the episode is over there).
    pub fn is_last(&self, frame: u32) -> bool {
        self.clamp(frame) == self.trace.len()
    }

    /// `[predator x, y, heading, prey x, y, heading]` at `frame`.
    pub fn poses_at(&self, frame: u32) -> Vec<f64> {
        let (a, b) = self.poses(frame);
        vec![
            a.position.x,
            a.position.y,
            a.heading_degrees(),
            b.position.x,
            b.position.y,
            b.heading_degrees(),
        ]
    }

    /// The prey's state (8·sector + band, docs/model.md section 11) at `frame`.
    pub fn prey_state_at(&self, frame: u32) -> u8 {
        self.prey_states[self.clamp(frame)]
    }

    /// How often each of the prey's 64 states was acted in during this episode.
    pub fn prey_visits(&self) -> Vec<u32> {
        self.prey_visits.to_vec()
    }

    /// The evolved prey being replayed (undefined for the rule prey).
    pub fn prey_policy(&self) -> Option<Policy> {
        match self.prey {
            PreyController::Rule => None,
            PreyController::Evolved(c) => Some(Policy::of(c)),
        }
    }

    /// The episode one step per line, as `cga replay` prints it (with `--prey` for an
    /// evolved prey): the same columns, so a page's episode can be compared with the
    /// command line's step for step.
    pub fn trace_csv(&self) -> String {
        crate::formats::trace::trace_csv(&self.trace, self.prey)
    }

    /// How often each of the 64 states was acted in during this episode (`Uint32Array`).
    pub fn visits(&self) -> Vec<u32> {
        self.visits.to_vec()
    }

    /// The fixed start position (1-based), if it was one.
    pub fn start_index(&self) -> Option<u32> {
        match self.kind {
            StartKind::Fixed(i) => Some(i),
            StartKind::Random(_) => None,
        }
    }

    /// The random start's draw number, if it was one.
    pub fn random_draw(&self) -> Option<u32> {
        match self.kind {
            StartKind::Random(d) => Some(d),
            StartKind::Fixed(_) => None,
        }
    }

    /// The predator being replayed.
    pub fn policy(&self) -> Policy {
        Policy::of(self.chromosome)
    }
}
