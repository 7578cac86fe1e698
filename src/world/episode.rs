//! One episode: a predator controlled by a chromosome chases the prey for up to 100
//! steps from a start position (paper sections 3 and 4; docs/model.md section 6). The
//! prey follows the rule of section 5 or, to evolve it (section 11), a chromosome of
//! its own read through its 64 states ([`PreyController`]).
//!
//! Each step both robots sense from the poses at the start of the step, both decide,
//! both move (simultaneous update); then the centre distance is scored and a capture
//! ends the episode. [`Model`] is the world prepared once from a [`Config`]; nothing
//! here allocates, so the hot loop of a generation's evaluation runs in place.

use crate::cga::chromosome::Chromosome;
use crate::cga::random::uniform;
use crate::config::{Config, FitnessVariant, ARENA_SIZE, D_MAX};
use crate::world::arena::Arena;
use crate::world::fitness::EpisodeScore;
use crate::world::geometry::{min, Pose, Vec2};
use crate::world::movement::{prepare, Move, WAIT};
use crate::world::perception::{perceive, state_at, Percept, Thresholds};
use crate::world::prey;
use crate::world::prey_perception::{fast_prey_state, prey_state, PreyWalls};
use crate::world::sensors::{Reading, SensorArray, PREDATOR_SENSORS, PREY_SENSORS};
use rand::RngCore;
use serde::{Deserialize, Serialize};

/// The world and both robots, prepared from a [`Config`] for fast stepping.
#[derive(Clone, Debug)]
pub struct Model {
    pub arena: Arena,
    pub radius: f64,
    pub steps: u32,
    pub predator_moves: [Move; 8],
    pub prey_moves: [Move; 8],
    pub predator_sensors: SensorArray<7>,
    pub prey_sensors: SensorArray<8>,
    pub thresholds: Thresholds,
    pub prey_hazard: f64,
    pub start_min_sep: f64,
    pub fitness: FitnessVariant,
    pub capture_score: f64,
    pub capture_multiplier: f64,
    /// At least the most the centre distance can shrink in one step: the longest of the
    /// predator's moves plus the longest of the prey's, widened by a margin far above
    /// the rounding of a step ([`Simulation::settled`]).
    pub closing_reach: f64,
    /// An episode can settle only from this step on: the centres are never `D_MAX`
    /// apart, so the distance can exceed the closest by the most the steps left can
    /// close only when fewer than `D_MAX / closing_reach` steps are left.
    pub settle_from: u32,
}

/// The longest displacement of any of `moves`.
fn longest(moves: &[crate::config::Movement; 8]) -> f64 {
    moves
        .iter()
        .map(|m| m.forward.hypot(m.left))
        .fold(0.0, f64::max)
}

impl Model {
    pub fn new(c: &Config) -> Self {
        let closing_reach =
            (longest(&c.predator_moves) + longest(&c.prey_moves)) * (1.0 + 1e-9) + 1e-9;
        Model {
            arena: Arena::new(ARENA_SIZE),
            radius: c.robot_radius,
            steps: c.steps,
            predator_moves: prepare(&c.predator_moves),
            prey_moves: prepare(&c.prey_moves),
            predator_sensors: SensorArray::new(PREDATOR_SENSORS),
            prey_sensors: SensorArray::new(PREY_SENSORS),
            thresholds: Thresholds {
                obstacle_near: c.obstacle_near,
                obstacle_medium: c.obstacle_medium,
                target_near: c.target_near,
            },
            prey_hazard: c.prey_hazard,
            start_min_sep: c.start_min_sep,
            fitness: c.fitness,
            capture_score: c.capture_score,
            capture_multiplier: c.capture_multiplier,
            closing_reach,
            settle_from: (c.steps + 1)
                .saturating_sub((D_MAX / closing_reach).ceil().min(f64::from(u32::MAX)) as u32),
        }
    }

    /// At most this many starts are drawn for one. The configuration keeps
    /// `start_min_sep` at most the side s of the square the centres are drawn in, and
    /// two uniform points in a square of side s lie s or more apart with probability
    /// 13/6 − π + 1 ≈ 0.0251 (and more likely at any smaller separation). So all
    /// 10,000 draws fail with a probability below 0.975^10000 < 2^-365: the bound
    /// changes no result of any run. It is there for a source that is not random.
    pub const START_DRAWS: u32 = 10_000;

    /// Draws a start position (docs/model.md section 6): predator x, y, heading, then
    /// prey x, y, heading, all six redrawn while the centres are closer than
    /// `start_min_sep`, at most [`Model::START_DRAWS`] times; then the last draw's
    /// robots are put in opposite corners, which are far enough apart.
    pub fn draw_start(&self, rng: &mut impl RngCore) -> Start {
        let (lo, hi) = (self.radius, self.arena.size - self.radius);
        let mut headings = (0.0, 0.0);
        for _ in 0..Self::START_DRAWS {
            let px = uniform(rng, lo, hi);
            let py = uniform(rng, lo, hi);
            let ph = uniform(rng, 0.0, 360.0);
            let qx = uniform(rng, lo, hi);
            let qy = uniform(rng, lo, hi);
            let qh = uniform(rng, 0.0, 360.0);
            let start = Start::from_degrees([px, py, ph, qx, qy, qh]);
            if start.predator.position.distance(start.prey.position) >= self.start_min_sep {
                return start;
            }
            headings = (ph, qh);
        }
        Start::from_degrees([lo, lo, headings.0, hi, hi, headings.1])
    }

    /// The predator's readings and situation at these poses.
    #[inline]
    pub fn sense_predator(&self, predator: &Pose, prey: &Pose) -> ([Reading; 7], Percept) {
        let rel = prey.position - predator.position;
        self.sense_predator_at(predator, rel, rel.length())
    }

    // Always inlined, like the rest of a step: LLVM's wasm32 inliner leaves it out of
    // line, and the readings then round-trip through linear memory every step.
    #[inline(always)]
    fn sense_predator_at(&self, predator: &Pose, rel: Vec2, dist: f64) -> ([Reading; 7], Percept) {
        let mut r = [Reading::NOTHING; 7];
        self.predator_sensors
            .read_within(&self.arena, predator, rel, dist, f64::INFINITY, &mut r);
        (r, perceive(&self.thresholds, &r))
    }

    /// The predator's state at these poses: [`Percept::state`] of
    /// [`Model::sense_predator`], bit for bit, reading only what the state needs.
    pub fn predator_state(&self, predator: &Pose, prey: &Pose) -> usize {
        let rel = prey.position - predator.position;
        self.predator_state_at(predator, rel, rel.length())
    }

    /// [`Model::predator_state`], with `rel` the prey's offset and `dist` its length.
    #[inline(always)]
    fn predator_state_at(&self, predator: &Pose, rel: Vec2, dist: f64) -> usize {
        state_at(
            &self.thresholds,
            &self.predator_sensors,
            &self.arena,
            predator,
            rel,
            dist,
        )
    }

    /// The prey's full readings (every sensor to its range) and chosen movement.
    pub fn sense_prey(&self, prey: &Pose, predator: &Pose) -> ([Reading; 8], u8) {
        let mut r = [Reading::NOTHING; 8];
        self.prey_sensors
            .read(&self.arena, prey, predator.position, &mut r);
        (r, self.prey_decide(prey, &r))
    }

    /// The prey's movement, with `rel` the predator's offset from it and `dist` its
    /// length. Only readings nearer than the hazard distance can change the decision,
    /// so far from every wall and from the predator it waits without reading at all.
    #[inline(always)]
    fn prey_action_at(&self, prey: &Pose, rel: Vec2, dist: f64) -> u8 {
        self.prey_action_calm(prey, rel, dist, &mut None)
    }

    /// [`Model::prey_action_at`], remembering in `calm` a pose at which the prey found
    /// every wall at or beyond the hazard distance and waited. The walls' readings are
    /// a function of the prey's pose alone, so at that pose, with the predator at the
    /// hazard distance or farther, it waits again without reading.
    #[inline(always)]
    fn prey_action_calm(&self, prey: &Pose, rel: Vec2, dist: f64, calm: &mut Option<Pose>) -> u8 {
        if dist >= self.prey_hazard {
            // A wall along any axis is at least as far as the nearest wall.
            if self.arena.clearance(prey.position) >= self.prey_hazard || *calm == Some(*prey) {
                return WAIT;
            }
            // The predator, at the hazard distance or farther, reads at least that far
            // (or not at all), so it cannot be the nearest reading under the hazard
            // distance: the walls alone decide.
            let mut r = [Reading::NOTHING; 8];
            self.prey_sensors
                .read_walls_within(&self.arena, prey, self.prey_hazard, &mut r);
            let action = self.prey_decide(prey, &r);
            if action == WAIT {
                *calm = Some(*prey);
            }
            return action;
        }
        let mut r = [Reading::NOTHING; 8];
        self.prey_sensors
            .read_within(&self.arena, prey, rel, dist, self.prey_hazard, &mut r);
        self.prey_decide(prey, &r)
    }

    /// An evolved prey's state and movement, with `rel` the predator's offset from it
    /// and `dist` its length.
    #[inline(always)]
    fn evolved_prey_action_at(
        &self,
        program: &Chromosome,
        prey: &Pose,
        rel: Vec2,
        dist: f64,
        walls: &mut PreyWalls,
    ) -> (u8, u64) {
        let state = self.prey_state_at(prey, rel, dist, walls);
        (program.action(state), 1 << state)
    }

    /// The prey's state (docs/model.md section 11) at these poses: `prey_state` of
    /// [`Model::sense_prey`]'s readings, computed by the fast path of
    /// [`fast_prey_state`], with `walls` the prey's nearest wall reading kept from
    /// earlier calls (a new `PreyWalls` for none).
    pub fn prey_state(&self, prey: &Pose, predator: &Pose, walls: &mut PreyWalls) -> usize {
        let rel = predator.position - prey.position;
        self.prey_state_at(prey, rel, rel.length(), walls)
    }

    /// [`Model::prey_state`], with `rel` the predator's offset from the prey and `dist`
    /// its length.
    #[inline(always)]
    fn prey_state_at(&self, prey: &Pose, rel: Vec2, dist: f64, walls: &mut PreyWalls) -> usize {
        fast_prey_state(&self.prey_sensors, &self.arena, prey, rel, dist, walls)
    }

    #[inline(always)]
    fn prey_decide(&self, prey: &Pose, r: &[Reading; 8]) -> u8 {
        prey::decide(
            &self.prey_sensors,
            &self.prey_moves,
            &self.arena,
            self.radius,
            self.prey_hazard,
            prey,
            r,
        )
    }

    /// Whether a start has both robots legally placed.
    pub fn start_is_legal(&self, s: &Start) -> bool {
        self.arena.contains(s.predator.position, self.radius)
            && self.arena.contains(s.prey.position, self.radius)
    }
}

/// Where an episode begins.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Start {
    pub predator: Pose,
    pub prey: Pose,
}

impl Start {
    /// From `[px, py, ph, qx, qy, qh]`, headings in degrees.
    pub fn from_degrees(v: [f64; 6]) -> Self {
        Start {
            predator: Pose::from_degrees(v[0], v[1], v[2]),
            prey: Pose::from_degrees(v[3], v[4], v[5]),
        }
    }

    /// As `[px, py, ph, qx, qy, qh]`, headings in degrees.
    pub fn to_degrees(&self) -> [f64; 6] {
        [
            self.predator.position.x,
            self.predator.position.y,
            self.predator.heading_degrees(),
            self.prey.position.x,
            self.prey.position.y,
            self.prey.heading_degrees(),
        ]
    }
}

/// Who moves the prey.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum PreyController {
    /// The fixed rule of docs/model.md section 5 (the paper's prey).
    #[default]
    Rule,
    /// An evolved program: one movement code (Table 1's prey column) per prey state
    /// ([`crate::world::prey_perception`]).
    Evolved(Chromosome),
}

/// How a prey decides, as the episode's inner loop calls it. Generic, so that the loop
/// against the rule prey is compiled on its own, with no branch on the kind of prey.
pub trait PreyPolicy: Copy {
    /// What the prey keeps from step to step to decide faster: the rule prey, a pose
    /// where every wall was beyond its hazard distance and it waited (section 6, "A
    /// calm prey"); an evolved prey, its nearest wall reading ([`PreyWalls`]). It never
    /// changes a decision.
    type Memory: Copy + Default + std::fmt::Debug;
    /// The prey's movement code at `prey`, with `rel` the predator's offset from it and
    /// `dist` its length, and the bit of the prey state it acted in (0 without states).
    fn act(
        &self,
        model: &Model,
        prey: &Pose,
        rel: Vec2,
        dist: f64,
        memory: &mut Self::Memory,
    ) -> (u8, u64);
}

/// The rule prey of docs/model.md section 5.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct RulePrey;

impl PreyPolicy for RulePrey {
    type Memory = Option<Pose>;

    #[inline(always)]
    fn act(
        &self,
        model: &Model,
        prey: &Pose,
        rel: Vec2,
        dist: f64,
        calm: &mut Option<Pose>,
    ) -> (u8, u64) {
        (model.prey_action_calm(prey, rel, dist, calm), 0)
    }
}

/// An evolved prey: its chromosome read through its 64 states.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct EvolvedPrey(pub Chromosome);

impl PreyPolicy for EvolvedPrey {
    type Memory = PreyWalls;

    #[inline(always)]
    fn act(
        &self,
        model: &Model,
        prey: &Pose,
        rel: Vec2,
        dist: f64,
        walls: &mut PreyWalls,
    ) -> (u8, u64) {
        model.evolved_prey_action_at(&self.0, prey, rel, dist, walls)
    }
}

/// Either prey, as a replay or a trace runs it; its memory is an evolved prey's (the
/// rule prey decides here without one, which gives the same moves).
impl PreyPolicy for PreyController {
    type Memory = PreyWalls;

    #[inline(always)]
    fn act(
        &self,
        model: &Model,
        prey: &Pose,
        rel: Vec2,
        dist: f64,
        walls: &mut PreyWalls,
    ) -> (u8, u64) {
        match self {
            PreyController::Rule => (model.prey_action_at(prey, rel, dist), 0),
            PreyController::Evolved(program) => {
                EvolvedPrey(*program).act(model, prey, rel, dist, walls)
            }
        }
    }
}

/// Everything that happened in one step, for replays and traces.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepRecord {
    /// The step number, 1-based.
    pub t: u32,
    /// What the predator sensed before moving.
    pub predator_readings: [Reading; 7],
    pub percept: Percept,
    pub predator_action: u8,
    pub prey_readings: [Reading; 8],
    /// The prey's state (docs/model.md section 11), whoever moves it.
    pub prey_state: usize,
    pub prey_action: u8,
    /// The poses after the move.
    pub predator: Pose,
    pub prey: Pose,
    pub distance: f64,
    /// Score of the episode so far (after this step).
    pub score: f64,
    pub captured: bool,
}

/// An episode in progress.
#[derive(Clone, Copy, Debug)]
pub struct Simulation<P: PreyPolicy = RulePrey> {
    pub predator: Pose,
    pub prey: Pose,
    /// Who moves the prey.
    pub prey_policy: P,
    /// What the prey keeps from step to step ([`PreyPolicy::Memory`]).
    pub prey_memory: P::Memory,
    pub t: u32,
    pub score: EpisodeScore,
    pub captured: bool,
    /// The centre distance now (after the last step, or at the start).
    pub distance: f64,
    /// The smallest centre distance after any step so far (the start is not scored).
    pub closest: f64,
}

impl Simulation<RulePrey> {
    /// An episode against the rule prey.
    pub fn new(model: &Model, start: &Start) -> Self {
        Simulation::against(model, start, RulePrey)
    }
}

impl<P: PreyPolicy> Simulation<P> {
    /// An episode against the prey `prey_policy`.
    pub fn against(model: &Model, start: &Start, prey_policy: P) -> Self {
        Simulation {
            predator: start.predator,
            prey: start.prey,
            prey_policy,
            prey_memory: P::Memory::default(),
            t: 0,
            score: EpisodeScore::new(model.fitness, model.capture_score, model.capture_multiplier),
            captured: false,
            distance: start.predator.position.distance(start.prey.position),
            closest: f64::INFINITY,
        }
    }

    /// Whether the episode has ended (capture or last step).
    #[inline]
    pub fn finished(&self, model: &Model) -> bool {
        self.captured || self.t >= model.steps
    }

    /// Runs one step and says what happened (for replays and traces).
    pub fn step(&mut self, model: &Model, controller: &Chromosome) -> StepRecord {
        let rel = self.prey.position - self.predator.position;
        let (predator_readings, percept) =
            model.sense_predator_at(&self.predator, rel, self.distance);
        let (prey_readings, _) = model.sense_prey(&self.prey, &self.predator);
        let (predator_action, prey_action, _) = self.act(model, controller, percept.state(), rel);
        StepRecord {
            t: self.t,
            predator_readings,
            percept,
            predator_action,
            prey_readings,
            prey_state: prey_state(&prey_readings),
            prey_action,
            predator: self.predator,
            prey: self.prey,
            distance: self.distance,
            score: self.score.value(),
            captured: self.captured,
        }
    }

    /// Runs one step: both robots sense from the current poses, decide, then move.
    /// Returns the predator's and the prey's movement codes.
    #[inline]
    pub fn advance(&mut self, model: &Model, controller: &Chromosome) -> (u8, u8) {
        let (_, predator_action, prey_action, _) = self.advance_state(model, controller);
        (predator_action, prey_action)
    }

    /// [`Simulation::advance`], also returning the predator's state in the step and the
    /// bit of the prey's state (0 for the rule prey).
    #[inline(always)]
    fn advance_state(&mut self, model: &Model, controller: &Chromosome) -> (usize, u8, u8, u64) {
        let rel = self.prey.position - self.predator.position;
        let state = model.predator_state_at(&self.predator, rel, self.distance);
        let (predator_action, prey_action, prey_visit) = self.act(model, controller, state, rel);
        (state, predator_action, prey_action, prey_visit)
    }

    /// The rest of a step once the predator knows its state.
    // Always inlined (see `Model::sense_predator_at`).
    #[inline(always)]
    fn act(
        &mut self,
        model: &Model,
        controller: &Chromosome,
        state: usize,
        rel: Vec2,
    ) -> (u8, u8, u64) {
        let predator_action = controller.action(state);
        let (prey_action, prey_visit) = self.prey_policy.act(
            model,
            &self.prey,
            rel.scale(-1.0),
            self.distance,
            &mut self.prey_memory,
        );
        self.predator = model.predator_moves[predator_action as usize].apply_checked(
            &self.predator,
            &model.arena,
            model.radius,
        );
        self.prey = model.prey_moves[prey_action as usize].apply_checked(
            &self.prey,
            &model.arena,
            model.radius,
        );
        self.t += 1;
        self.distance = self.predator.position.distance(self.prey.position);
        self.closest = min(self.closest, self.distance);
        self.captured = self.score.observe(self.t, self.distance);
        (predator_action, prey_action, prey_visit)
    }

    pub fn outcome(&self) -> EpisodeOutcome {
        EpisodeOutcome {
            score: self.score.value(),
            captured_at: self.score.captured_at(),
            closest: self.closest,
        }
    }
}

/// An episode between two steps, before it ended: everything that changes as it runs,
/// without the prey's policy. A tree of episodes (`EpisodeMemo`) keeps one where
/// episodes part, and resumes from it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Snapshot {
    pub predator: Pose,
    pub prey: Pose,
    pub t: u32,
    /// The episode's score so far ([`EpisodeScore::value`]); there was no capture.
    pub best: f64,
    pub closest: f64,
}

impl<P: PreyPolicy> Simulation<P> {
    /// Where the episode stands. Only an episode that has not finished is resumed, so a
    /// capture is not kept.
    #[inline(always)]
    pub fn snapshot(&self) -> Snapshot {
        debug_assert!(!self.captured);
        Snapshot {
            predator: self.predator,
            prey: self.prey,
            t: self.t,
            best: self.score.value(),
            closest: self.closest,
        }
    }

    /// The episode of `snapshot`, against `prey_policy`: it runs on as the episode it
    /// was taken from would have, bit for bit.
    #[inline(always)]
    pub fn resume(model: &Model, snapshot: &Snapshot, prey_policy: P) -> Self {
        let score = EpisodeScore::new(model.fitness, model.capture_score, model.capture_multiplier);
        Simulation {
            predator: snapshot.predator,
            prey: snapshot.prey,
            prey_policy,
            prey_memory: P::Memory::default(),
            t: snapshot.t,
            score: score.resumed_at(snapshot.best),
            captured: false,
            // What the step that led here computed, from the same poses.
            distance: snapshot.predator.position.distance(snapshot.prey.position),
            closest: snapshot.closest,
        }
    }

    /// Whether the last step moved neither robot: a step is a function of the two poses
    /// alone, so every later step would repeat it and the episode's outcome is already
    /// final (see [`run_match`]).
    #[inline(always)]
    pub fn froze(&self, before: (Pose, Pose)) -> bool {
        self.predator == before.0 && self.prey == before.1
    }

    /// Whether the last two steps led back to `earlier`, the pose pair (every bit of both
    /// poses) the step before the last started from: a step is a function of the two
    /// poses alone, so the episode would repeat those two steps forever. Their distances
    /// would come again in the same order, so no capture can come (none came the first
    /// time), the closest distance stays, and neither fitness variant's maximum can grow
    /// (the same step scores at later steps, or smaller time bonuses): the outcome is
    /// already final. A frozen episode is the cycle of one step ([`Simulation::froze`]);
    /// longer cycles are rarer still (docs/model.md section 6, "A two-step cycle").
    #[inline(always)]
    pub fn returned_to(&self, earlier: &(Pose, Pose)) -> bool {
        self.predator.same_bits(&earlier.0) && self.prey.same_bits(&earlier.1)
    }

    /// Whether the robots are too far apart to come any nearer than the closest they
    /// have been, however they move in the steps left: then no capture can come, and
    /// neither fitness variant's maximum nor the closest distance can change, so the
    /// episode's outcome is already final (see [`Model::closing_reach`]).
    #[inline(always)]
    pub fn settled(&self, model: &Model) -> bool {
        self.t >= model.settle_from
            && self.distance - model.closing_reach * f64::from(model.steps.saturating_sub(self.t))
                > self.closest + 1e-9
    }
}

/// The robot whose program is being evaluated, as a tree of episodes steps it
/// (`EpisodeMemo`): its state at the current poses is read first, so that the tree can
/// see where individuals that chose differently in that state part; then the step is
/// run with the individual's movement for it. Stepping this way gives the same episode
/// as [`run_match`], bit for bit.
pub trait Player: Copy {
    /// Who moves the prey in the simulation.
    type Prey: PreyPolicy;
    /// What reading the state computed that the step reuses.
    type Sensed: Copy;
    /// Whether a tree of episodes looks for two-step cycles in this player's episodes
    /// ([`Simulation::returned_to`]). A predator's do (it turns one way, then back,
    /// while the prey rests); an evolving prey's seldom do (0.7% of the plain steps of
    /// the co-evolution benchmark's generation 51), and there the check costs more than
    /// it saves (docs/model.md section 6, "A two-step cycle").
    const CYCLES: bool;
    /// The prey's policy for a simulation of this player.
    fn prey_policy(&self) -> Self::Prey;
    /// The player's state at the simulation's poses (the simulation's prey memory may
    /// learn from it).
    fn sense(&self, model: &Model, sim: &mut Simulation<Self::Prey>) -> (usize, Self::Sensed);
    /// One step in which the player acts in `state` (from [`Player::sense`] at the
    /// current poses) with `individual`'s movement for it.
    fn step(
        &self,
        model: &Model,
        sim: &mut Simulation<Self::Prey>,
        individual: &Chromosome,
        state: usize,
        sensed: Self::Sensed,
    );
}

/// A predator individual, chasing the prey `P`.
#[derive(Clone, Copy, Debug)]
pub struct PredatorPlayer<P: PreyPolicy>(pub P);

impl<P: PreyPolicy> Player for PredatorPlayer<P> {
    const CYCLES: bool = true;
    type Prey = P;
    type Sensed = Vec2;

    #[inline(always)]
    fn prey_policy(&self) -> P {
        self.0
    }

    #[inline(always)]
    fn sense(&self, model: &Model, sim: &mut Simulation<P>) -> (usize, Vec2) {
        let rel = sim.prey.position - sim.predator.position;
        (
            model.predator_state_at(&sim.predator, rel, sim.distance),
            rel,
        )
    }

    #[inline(always)]
    fn step(
        &self,
        model: &Model,
        sim: &mut Simulation<P>,
        individual: &Chromosome,
        state: usize,
        rel: Vec2,
    ) {
        sim.act(model, individual, state, rel);
    }
}

/// A prey individual, fleeing the predator program it holds.
#[derive(Clone, Copy, Debug)]
pub struct PreyPlayer(pub Chromosome);

/// A prey whose movement for the coming step is already chosen ([`PreyPlayer`] reads
/// its state before the step).
#[derive(Clone, Copy, Debug, Default)]
pub struct ChosenPrey(u8);

impl PreyPolicy for ChosenPrey {
    /// The nearest wall reading of the prey whose state [`PreyPlayer`] reads.
    type Memory = PreyWalls;

    #[inline(always)]
    fn act(&self, _: &Model, _: &Pose, _: Vec2, _: f64, _: &mut PreyWalls) -> (u8, u64) {
        (self.0, 0)
    }
}

impl Player for PreyPlayer {
    const CYCLES: bool = false;
    type Prey = ChosenPrey;
    type Sensed = Vec2;

    #[inline(always)]
    fn prey_policy(&self) -> ChosenPrey {
        ChosenPrey::default()
    }

    #[inline(always)]
    fn sense(&self, model: &Model, sim: &mut Simulation<ChosenPrey>) -> (usize, Vec2) {
        let rel = sim.prey.position - sim.predator.position;
        // What `EvolvedPrey` reads in the step, from the same offset and distance.
        let state = model.prey_state_at(
            &sim.prey,
            rel.scale(-1.0),
            sim.distance,
            &mut sim.prey_memory,
        );
        (state, rel)
    }

    #[inline(always)]
    fn step(
        &self,
        model: &Model,
        sim: &mut Simulation<ChosenPrey>,
        individual: &Chromosome,
        state: usize,
        rel: Vec2,
    ) {
        let predator_state = model.predator_state_at(&sim.predator, rel, sim.distance);
        sim.prey_policy = ChosenPrey(individual.action(state));
        sim.act(model, &self.0, predator_state, rel);
    }
}

/// How an episode ended.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct EpisodeOutcome {
    pub score: f64,
    /// The capture step, if the predator caught the prey.
    pub captured_at: Option<u32>,
    /// The smallest centre distance after any step (what the prey's fitness counts).
    pub closest: f64,
}

/// Runs a whole episode and scores it.
#[inline]
pub fn run_episode(model: &Model, controller: &Chromosome, start: &Start) -> EpisodeOutcome {
    run_episode_visits(model, controller, start).0
}

/// Runs a whole episode; also returns the set of states it visited (bit s = state s).
/// The episode depends on the chromosome only through those states' blocks, so any
/// chromosome that agrees on them would run it identically (see `EpisodeMemo`).
#[inline]
pub fn run_episode_visits(
    model: &Model,
    controller: &Chromosome,
    start: &Start,
) -> (EpisodeOutcome, u64) {
    let (outcome, visits) = run_match(model, controller, RulePrey, start);
    (outcome, visits.predator)
}

/// The states an episode visited, one bit per state, for each robot.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Visits {
    pub predator: u64,
    /// Always 0 against the rule prey, which has no states.
    pub prey: u64,
}

/// Runs a whole episode of `predator` against `prey` and says which states of each it
/// visited: an episode depends on either chromosome only through its visited states'
/// blocks (see `EpisodeMemo`).
#[inline]
pub fn run_match<P: PreyPolicy>(
    model: &Model,
    predator: &Chromosome,
    prey: P,
    start: &Start,
) -> (EpisodeOutcome, Visits) {
    let mut sim = Simulation::against(model, start, prey);
    let mut visits = Visits::default();
    let mut earlier = None;
    while !sim.finished(model) {
        let (predator_pose, prey_pose) = (sim.predator, sim.prey);
        let (state, _, _, prey_visit) = sim.advance_state(model, predator);
        visits.predator |= 1 << state;
        visits.prey |= prey_visit;
        // A step is a function of the two poses alone. When neither robot could move
        // (a predator pushing into a wall, a prey at rest), every later step repeats
        // this one: the distance stays, so neither variant's maximum can change and no
        // capture can come. The rest of the episode is known without running it, and so
        // it is when the last two steps led back to where the one before started.
        if sim.froze((predator_pose, prey_pose)) || earlier.is_some_and(|e| sim.returned_to(&e)) {
            break;
        }
        earlier = Some((predator_pose, prey_pose));
    }
    (sim.outcome(), visits)
}

/// Runs an episode and collects every step (for replays; allocates).
pub fn trace_episode(model: &Model, controller: &Chromosome, start: &Start) -> Vec<StepRecord> {
    trace_match(model, controller, RulePrey, start)
}

/// Runs an episode of `predator` against `prey` and collects every step (allocates).
pub fn trace_match<P: PreyPolicy>(
    model: &Model,
    controller: &Chromosome,
    prey: P,
    start: &Start,
) -> Vec<StepRecord> {
    let mut sim = Simulation::against(model, start, prey);
    let mut out = Vec::with_capacity(model.steps as usize);
    while !sim.finished(model) {
        out.push(sim.step(model, controller));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cga::operators::random_chromosome;
    use crate::cga::random::trial_rng;

    /// The traced step (replays, `cga replay`) and the fast step (evaluation, with its
    /// calm-prey and frozen-episode shortcuts) are the same episode.
    #[test]
    fn traces_and_fast_runs_agree() {
        let model = Model::new(&Config::default());
        let mut rng = trial_rng(11);
        for _ in 0..300 {
            let c = random_chromosome(&mut rng);
            let start = model.draw_start(&mut rng);
            let fast = run_episode(&model, &c, &start);
            let trace = trace_episode(&model, &c, &start);
            let last = trace.last().expect("at least one step");
            assert_eq!(fast.score.to_bits(), last.score.to_bits());
            assert_eq!(fast.captured_at, last.captured.then_some(last.t));
            let mut sim = Simulation::new(&model, &start);
            for r in &trace {
                let (a, b) = sim.advance(&model, &c);
                assert_eq!((a, b), (r.predator_action, r.prey_action));
                assert_eq!((sim.predator, sim.prey), (r.predator, r.prey));
            }
        }
    }

    /// Against an evolved prey too, traces and fast runs are the same episode; the
    /// enum controller gives the same bits as the generic policies; a prey that always
    /// Waits never moves; and the closest distance is the smallest traced one.
    #[test]
    fn evolved_prey_episodes_agree_and_record_their_states() {
        let model = Model::new(&Config::default());
        let mut rng = trial_rng(12);
        let waits = Chromosome::uniform(WAIT);
        for _ in 0..200 {
            let predator = random_chromosome(&mut rng);
            let program = random_chromosome(&mut rng);
            let start = model.draw_start(&mut rng);
            let (fast, visits) = run_match(&model, &predator, EvolvedPrey(program), &start);
            let (same, same_visits) =
                run_match(&model, &predator, PreyController::Evolved(program), &start);
            assert_eq!(fast, same);
            assert_eq!(visits, same_visits);
            let trace = trace_match(&model, &predator, EvolvedPrey(program), &start);
            let last = trace.last().expect("at least one step");
            assert_eq!(fast.score.to_bits(), last.score.to_bits());
            let closest = trace
                .iter()
                .map(|r| r.distance)
                .fold(f64::INFINITY, f64::min);
            assert_eq!(fast.closest.to_bits(), closest.to_bits());
            let traced: u64 = trace.iter().fold(0, |v, r| v | 1 << r.prey_state);
            assert_eq!(
                visits.prey & !traced,
                0,
                "every visited prey state was traced"
            );
            assert!(trace
                .iter()
                .all(|r| r.prey_action == program.action(r.prey_state)));
            let rule = run_match(&model, &predator, RulePrey, &start);
            assert_eq!(
                rule,
                run_match(&model, &predator, PreyController::Rule, &start)
            );
            assert_eq!(rule.1.prey, 0, "the rule prey has no states");
            let still = trace_match(&model, &predator, EvolvedPrey(waits), &start);
            assert!(still.iter().all(|r| r.prey == start.prey));
        }
    }
}
