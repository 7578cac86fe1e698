//! One episode in progress (paper sections 3 and 4; docs/model.md section 6): each
//! step both robots sense from the poses at the start of the step, both decide, both
//! move (simultaneous update); then the centre distance is scored and a capture ends
//! the episode. A [`Snapshot`] is an episode between two steps, to resume from; the
//! checks that an episode's outcome is already final live here too.

use crate::world::episode::model::Model;
use crate::world::episode::prey_policy::{PreyPolicy, RulePrey};
use crate::world::episode::start::Start;
use crate::world::fitness::EpisodeScore;
use crate::world::geometry::{min, Pose, Vec2};
use crate::world::perception::Percept;
use crate::world::prey_perception::prey_state;
use crate::world::program::Program;
use crate::world::sensors::Reading;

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
    /// The prey's state (docs/model.md section 10), whoever moves it.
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
    pub fn step(&mut self, model: &Model, controller: &Program) -> StepRecord {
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
    pub fn advance(&mut self, model: &Model, controller: &Program) -> (u8, u8) {
        let (_, predator_action, prey_action, _) = self.advance_state(model, controller);
        (predator_action, prey_action)
    }

    /// [`Simulation::advance`], also returning the predator's state in the step and the
    /// bit of the prey's state (0 for the rule prey).
    #[inline(always)]
    pub(crate) fn advance_state(
        &mut self,
        model: &Model,
        controller: &Program,
    ) -> (usize, u8, u8, u64) {
        let rel = self.prey.position - self.predator.position;
        let state = model.predator_state_at(&self.predator, rel, self.distance);
        let (predator_action, prey_action, prey_visit) = self.act(model, controller, state, rel);
        (state, predator_action, prey_action, prey_visit)
    }

    /// The rest of a step once the predator knows its state.
    // Always inlined (see `Model::sense_predator_at`).
    #[inline(always)]
    pub(crate) fn act(
        &mut self,
        model: &Model,
        controller: &Program,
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
    /// final (see `run_match`).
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

/// How an episode ended.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct EpisodeOutcome {
    pub score: f64,
    /// The capture step, if the predator caught the prey.
    pub captured_at: Option<u32>,
    /// The smallest centre distance after any step (what the prey's fitness counts).
    pub closest: f64,
}
