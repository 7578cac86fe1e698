//! An episode's steps recorded, for everything that shows one rather than scores it:
//! `cga replay`'s trace, the page's replay and its arena, the count of states visited
//! over a trial's fixed start positions, and the traces the tests compare with the fast
//! runs. They all step through [`Steps`], so they all show the same episode, and the
//! same episode the evaluation scores (the fast runs stop early only once the outcome is
//! final; `tests/episode_runs.rs` checks that the two agree).
//!
//! A [`Recording`] is the whole episode as frames: frame 0 is the start, frame t the
//! poses after step t. At each frame a robot's state is what it senses at those poses
//! and its action the movement it makes next, so the last frame too says what each
//! robot would do.

use crate::world::episode::model::Model;
use crate::world::episode::prey_policy::{PreyController, PreyPolicy, RulePrey};
use crate::world::episode::simulation::{Simulation, StepRecord};
use crate::world::episode::start::Start;
use crate::world::geometry::Pose;
use crate::world::prey_perception::prey_state;
use crate::world::program::{Program, BLOCKS};
use crate::world::sensors::Reading;
use serde::Serialize;

/// An episode's steps as it runs, one [`StepRecord`] each, until the capture or the
/// last step.
#[derive(Clone, Debug)]
pub struct Steps<'m, P: PreyPolicy> {
    model: &'m Model,
    predator: Program,
    sim: Simulation<P>,
}

impl<'m, P: PreyPolicy> Steps<'m, P> {
    /// The episode of `predator` against `prey` from `start`.
    pub fn new(model: &'m Model, predator: &Program, prey: P, start: &Start) -> Self {
        Steps {
            model,
            predator: *predator,
            sim: Simulation::against(model, start, prey),
        }
    }

    /// The episode where it stands (after the steps taken so far).
    pub fn simulation(&self) -> &Simulation<P> {
        &self.sim
    }
}

impl<P: PreyPolicy> Iterator for Steps<'_, P> {
    type Item = StepRecord;

    fn next(&mut self) -> Option<StepRecord> {
        (!self.sim.finished(self.model)).then(|| self.sim.step(self.model, &self.predator))
    }
}

/// Runs an episode against the rule prey and collects every step (allocates).
pub fn trace_episode(model: &Model, controller: &Program, start: &Start) -> Vec<StepRecord> {
    trace_match(model, controller, RulePrey, start)
}

/// Runs an episode of `controller` against `prey` and collects every step (allocates).
pub fn trace_match<P: PreyPolicy>(
    model: &Model,
    controller: &Program,
    prey: P,
    start: &Start,
) -> Vec<StepRecord> {
    let mut out = Vec::with_capacity(model.steps as usize);
    out.extend(Steps::new(model, controller, prey, start));
    out
}

/// How often each of the 64 states of the predator (`of_prey` false) or of the prey
/// (true) is acted in over the episodes from `starts`.
pub fn state_visits(
    model: &Model,
    predator: &Program,
    prey: PreyController,
    starts: &[Start],
    of_prey: bool,
) -> [u32; BLOCKS] {
    let mut visits = [0u32; BLOCKS];
    for s in starts {
        for r in Steps::new(model, predator, prey, s) {
            visits[if of_prey {
                r.prey_state
            } else {
                r.percept.state()
            }] += 1;
        }
    }
    visits
}

/// What each robot does at one frame of a [`Recording`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Frame {
    /// The predator's state (8·obstacle + target) at the frame's poses.
    pub state: u8,
    /// The predator's next movement code.
    pub action: u8,
    /// The prey's state (8·sector + band, docs/model.md section 10).
    pub prey_state: u8,
    /// The prey's next movement code.
    pub prey_action: u8,
}

/// One frame as the page shows it beside the arena: what each robot does (a
/// [`Frame`]), the score so far, the centre distance, whether the episode is over
/// there, and both poses as `[predator x, y, heading, prey x, y, heading]` (degrees).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct FrameView {
    pub state: u8,
    pub action: u8,
    pub prey_state: u8,
    pub prey_action: u8,
    pub score: f64,
    pub distance: f64,
    pub last: bool,
    pub poses: [f64; 6],
}

/// What both robots sense at one frame's poses (the arena draws it).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sight {
    pub predator: Pose,
    pub prey: Pose,
    pub predator_readings: [Reading; 7],
    pub prey_readings: [Reading; 8],
}

/// One recorded episode, frame by frame.
#[derive(Clone, Debug, PartialEq)]
pub struct Recording {
    pub start: Start,
    pub predator: Program,
    pub prey: PreyController,
    /// Every step taken, in order.
    pub steps: Vec<StepRecord>,
    /// One per frame: the start and every step.
    frames: Vec<Frame>,
    visits: [u32; BLOCKS],
    prey_visits: [u32; BLOCKS],
}

impl Recording {
    /// Records `predator`'s episode against `prey` from `start`.
    pub fn new(model: &Model, predator: &Program, prey: PreyController, start: &Start) -> Self {
        let mut run = Steps::new(model, predator, prey, start);
        let mut steps = Vec::with_capacity(model.steps as usize);
        let mut frames = Vec::with_capacity(model.steps as usize + 1);
        let (mut visits, mut prey_visits) = ([0u32; BLOCKS], [0u32; BLOCKS]);
        for r in run.by_ref() {
            visits[r.percept.state()] += 1;
            prey_visits[r.prey_state] += 1;
            frames.push(Frame {
                state: r.percept.state() as u8,
                action: r.predator_action,
                prey_state: r.prey_state as u8,
                prey_action: r.prey_action,
            });
            steps.push(r);
        }
        // The last frame: what each robot would sense and do next.
        let sim = run.simulation();
        let (_, percept) = model.sense_predator(&sim.predator, &sim.prey);
        let (prey_readings, rule_action) = model.sense_prey(&sim.prey, &sim.predator);
        let last_prey_state = prey_state(&prey_readings);
        frames.push(Frame {
            state: percept.state() as u8,
            action: predator.action(percept.state()),
            prey_state: last_prey_state as u8,
            prey_action: match prey {
                PreyController::Rule => rule_action,
                PreyController::Evolved(program) => program.action(last_prey_state),
            },
        });
        Recording {
            start: *start,
            predator: *predator,
            prey,
            steps,
            frames,
            visits,
            prey_visits,
        }
    }

    /// The robots standing at `start` before anything moves: one frame, no step.
    pub fn still(model: &Model, start: &Start) -> Self {
        let mut stopped = model.clone();
        stopped.steps = 0;
        Recording::new(&stopped, &Program::uniform(0), PreyController::Rule, start)
    }

    /// Frames to show: the start plus one per step taken.
    pub fn frames(&self) -> u32 {
        self.frames.len() as u32
    }

    /// `frame`, or the last frame when it is past the end.
    fn clamp(&self, frame: u32) -> usize {
        (frame as usize).min(self.steps.len())
    }

    /// What each robot does at `frame`.
    pub fn frame(&self, frame: u32) -> Frame {
        self.frames[self.clamp(frame)]
    }

    /// `frame` as the page shows it ([`FrameView`]).
    pub fn view(&self, frame: u32) -> FrameView {
        let Frame {
            state,
            action,
            prey_state,
            prey_action,
        } = self.frame(frame);
        let (predator, prey) = self.poses(frame);
        FrameView {
            state,
            action,
            prey_state,
            prey_action,
            score: self.score_at(frame),
            distance: predator.position.distance(prey.position),
            last: self.is_last(frame),
            poses: Start { predator, prey }.to_degrees(),
        }
    }

    /// Whether `frame` is the last one (the episode is over there).
    pub fn is_last(&self, frame: u32) -> bool {
        self.clamp(frame) == self.steps.len()
    }

    /// The predator's and the prey's poses at `frame`.
    pub fn poses(&self, frame: u32) -> (Pose, Pose) {
        match self.clamp(frame) {
            0 => (self.start.predator, self.start.prey),
            f => (self.steps[f - 1].predator, self.steps[f - 1].prey),
        }
    }

    /// Both poses at every frame up to `frame`, for the trails.
    pub fn trail(&self, frame: u32) -> impl Iterator<Item = (Pose, Pose)> + '_ {
        let end = self.clamp(frame);
        std::iter::once((self.start.predator, self.start.prey))
            .chain(self.steps[..end].iter().map(|r| (r.predator, r.prey)))
    }

    /// What both robots sense at `frame`.
    pub fn sight(&self, model: &Model, frame: u32) -> Sight {
        let (predator, prey) = self.poses(frame);
        let (predator_readings, _) = model.sense_predator(&predator, &prey);
        let (prey_readings, _) = model.sense_prey(&prey, &predator);
        Sight {
            predator,
            prey,
            predator_readings,
            prey_readings,
        }
    }

    /// The step of the capture, if the predator caught the prey.
    pub fn captured_at(&self) -> Option<u32> {
        self.steps.last().filter(|r| r.captured).map(|r| r.t)
    }

    /// Whether `frame` shows the capture: the last frame of an episode that ended in one.
    pub fn shows_capture(&self, frame: u32) -> bool {
        self.captured_at().is_some() && self.is_last(frame)
    }

    /// The episode's score so far at `frame` (0 at the start).
    pub fn score_at(&self, frame: u32) -> f64 {
        match self.clamp(frame) {
            0 => 0.0,
            f => self.steps[f - 1].score,
        }
    }

    /// How often the predator acted in each of its 64 states.
    pub fn visits(&self) -> &[u32; BLOCKS] {
        &self.visits
    }

    /// How often the prey acted in each of its 64 states.
    pub fn prey_visits(&self) -> &[u32; BLOCKS] {
        &self.prey_visits
    }
}
