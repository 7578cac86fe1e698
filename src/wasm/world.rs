//! One trial's world for watching any predator, the core's [`TrialWorld`]: recorded
//! episodes ([`Replay`]) and evaluations against the rule prey or an evolved one.

use super::{js_error, options_of, plain, prey_of, Params, Policy};
use crate::run_view::TrialWorld;
use crate::scene::arena::scene;
use crate::scene::svg::to_svg;
use crate::world::episode::replay::Recording;
use crate::world::episode::{Model, PreyController, Start};
use wasm_bindgen::prelude::*;

/// A trial's model and fixed start positions.
#[wasm_bindgen]
#[derive(Clone, Debug)]
pub struct World(pub(crate) TrialWorld);

/// The prey a predator faces: the evolved prey of these 64 digits, else the rule prey.
fn opponent(prey: Option<String>) -> Result<PreyController, JsError> {
    Ok(prey_of(prey)?.map_or(PreyController::Rule, PreyController::Evolved))
}

impl World {
    fn record(
        &self,
        policy: &Policy,
        prey: Option<String>,
        start: &Start,
    ) -> Result<Replay, JsError> {
        let recording = self.0.record(&policy.0, opponent(prey)?, start);
        Ok(Replay::of(self.0.model(), recording))
    }
}

#[wasm_bindgen]
impl World {
    /// The world of the first trial of these parameters.
    #[wasm_bindgen(constructor)]
    pub fn new(params: &Params) -> World {
        World(TrialWorld::new(&params.0.config, params.0.seed, None))
    }

    /// How many fixed start positions there are.
    pub fn fixed_count(&self) -> usize {
        self.0.fixed_starts().len()
    }

    /// Records `policy`'s episode from fixed start `start` (1-based), against the rule
    /// prey or the evolved prey `prey`: the pair a prey run or a co-evolution replays.
    pub fn replay(
        &self,
        policy: &Policy,
        start: usize,
        prey: Option<String>,
    ) -> Result<Replay, JsError> {
        self.record(policy, prey, self.0.fixed_start(start).map_err(js_error)?)
    }

    /// [`World::replay`] from a random start seeded by `draw` (one number, one start).
    pub fn replay_random(
        &self,
        policy: &Policy,
        draw: u32,
        prey: Option<String>,
    ) -> Result<Replay, JsError> {
        self.record(policy, prey, &self.0.random_start(draw))
    }

    /// The robots standing at fixed start `start` (1-based), before anything moves.
    pub fn still(&self, start: usize) -> Result<Replay, JsError> {
        let start = self.0.fixed_start(start).map_err(js_error)?;
        Ok(Replay::of(
            self.0.model(),
            Recording::still(self.0.model(), start),
        ))
    }

    /// `policy`'s fitness and captures over the fixed starts against the rule prey or
    /// `prey`, as a plain object ([`Score`](crate::cga::evaluation::Score)).
    pub fn evaluate(&self, policy: &Policy, prey: Option<String>) -> Result<JsValue, JsError> {
        let score = self.0.evaluate(&policy.0, opponent(prey)?);
        plain(&score.map_err(js_error)?)
    }

    /// How often `policy` (`of_prey` false) or the prey it faces (true) is in each of the
    /// 64 states over all fixed starts (a `Uint32Array`, counting the states acted in).
    pub fn fixed_visits(
        &self,
        policy: &Policy,
        prey: Option<String>,
        of_prey: bool,
    ) -> Result<Vec<u32>, JsError> {
        let prey = opponent(prey)?;
        Ok(self.0.fixed_visits(&policy.0, prey, of_prey).to_vec())
    }
}

/// One recorded episode and its model: frame 0 is the start, frame t the poses after step
/// t, with the situation sensed there and the movement made next.
#[wasm_bindgen]
#[derive(Clone, Debug)]
pub struct Replay {
    pub(crate) model: Model,
    pub(crate) recording: Recording,
}

impl Replay {
    fn of(model: &Model, recording: Recording) -> Replay {
        let model = model.clone();
        Replay { model, recording }
    }
}

#[wasm_bindgen]
impl Replay {
    /// Frames to show: the start plus one per step taken.
    pub fn frames(&self) -> u32 {
        self.recording.frames()
    }

    /// The step of the capture, if the predator caught the prey.
    pub fn captured_at(&self) -> Option<u32> {
        self.recording.captured_at()
    }

    /// `frame` as the page shows it: `{state, action, prey_state, prey_action, score,
    /// distance, last, poses}` ([`FrameView`](crate::world::episode::replay::FrameView)).
    pub fn frame(&self, frame: u32) -> Result<JsValue, JsError> {
        plain(&self.recording.view(frame))
    }

    /// How often each of the predator's (`of_prey` false) or the prey's 64 states was
    /// acted in during this episode (`Uint32Array`).
    pub fn visits(&self, of_prey: bool) -> Vec<u32> {
        let visits = if of_prey {
            self.recording.prey_visits()
        } else {
            self.recording.visits()
        };
        visits.to_vec()
    }

    /// The episode one step per line, as `cga replay` prints it (with `--prey` for an
    /// evolved prey), so a page's episode can be compared with the CLI's step for step.
    pub fn trace_csv(&self) -> String {
        crate::formats::trace::trace_csv(&self.recording.steps, self.recording.prey)
    }

    /// The arena at `frame` as an SVG document, as the canvas draws it with `options`
    /// (and `side`, its pixels), as `cga replay --svg` writes it.
    pub fn arena_svg(&self, frame: u32, options: JsValue) -> Result<String, JsError> {
        let options = options_of(options)?;
        Ok(to_svg(&scene(
            &self.model,
            &self.recording,
            frame,
            &options,
        )))
    }
}
