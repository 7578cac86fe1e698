//! One trial's world for watching a predator: its fixed start positions, recorded
//! episodes ([`Replay`], over the core's [`Recording`]) and evaluations ([`Score`]) of
//! any chromosome, evolved or edited by hand.
//!
//! A trial's fixed positions are the first draws of its seed's generator (see
//! [`crate::cga::trial`]), so a world can be rebuilt from a configuration and a seed
//! alone: an exported run file or a shared link finds the same 100 starts again.

use super::{js_error, Params, Policy};
use crate::cga::chromosome::Chromosome;
use crate::cga::evaluation::evaluate_as;
use crate::cga::random::trial_rng;
use crate::cga::side::Side;
use crate::cga::trial::Trial;
use crate::config::{Config, ConfigError};
use crate::scene::arena::{scene, Options};
use crate::scene::svg::to_svg;
use crate::world::episode::replay::{state_visits, Recording};
use crate::world::episode::{fixed_start, fixed_to_evaluate, Model, PreyController, Start};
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

    fn record(
        &self,
        policy: &Policy,
        prey: Option<String>,
        start: &Start,
    ) -> Result<Replay, JsError> {
        let recording = Recording::new(&self.model, &policy.chromosome, opponent(prey)?, start);
        Ok(Replay::of(&self.model, recording))
    }

    fn start(&self, start: usize) -> Result<&Start, JsError> {
        fixed_start(&self.fixed, start).map_err(js_error)
    }
}

/// The prey a predator faces: the evolved prey of these 64 digits, else the rule prey.
fn opponent(prey: Option<String>) -> Result<PreyController, JsError> {
    let parse = |digits: String| Chromosome::parse(&digits).map(PreyController::Evolved);
    let prey = prey.map(parse).transpose();
    let prey = prey.map_err(|e| js_error(format!("The prey is not a chromosome: {e}.")))?;
    Ok(prey.unwrap_or(PreyController::Rule))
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

    /// Fixed start `start` (1-based) as `[predator x, y, heading, prey x, y, heading]`.
    pub fn start_values(&self, start: usize) -> Result<Vec<f64>, JsError> {
        Ok(self.start(start)?.to_degrees().to_vec())
    }

    /// Records `policy`'s episode from fixed start `start` (1-based), against the rule
    /// prey or the evolved prey `prey` (64 digits): the pair a prey run or a
    /// co-evolution replays (docs/model.md section 10).
    pub fn replay(
        &self,
        policy: &Policy,
        start: usize,
        prey: Option<String>,
    ) -> Result<Replay, JsError> {
        self.record(policy, prey, self.start(start)?)
    }

    /// [`World::replay`] from a random start, drawn from its own generator seeded with
    /// `draw` (so the same number gives the same start again).
    pub fn replay_random(
        &self,
        policy: &Policy,
        draw: u32,
        prey: Option<String>,
    ) -> Result<Replay, JsError> {
        let start = self.model.draw_start(&mut trial_rng(u64::from(draw)));
        self.record(policy, prey, &start)
    }

    /// The robots standing at fixed start `start` (1-based), before anything moves.
    pub fn still(&self, start: usize) -> Result<Replay, JsError> {
        let recording = Recording::still(&self.model, self.start(start)?);
        Ok(Replay::of(&self.model, recording))
    }

    /// `policy`'s fitness and captures over the fixed start positions against the rule
    /// prey or the evolved prey `prey`, scored for the predator: a plain object
    /// ([`Score`](crate::cga::evaluation::Score)).
    pub fn evaluate(&self, policy: &Policy, prey: Option<String>) -> Result<JsValue, JsError> {
        let fixed = fixed_to_evaluate(&self.fixed).map_err(js_error)?;
        let side = Side::Predator {
            against: opponent(prey)?,
        };
        let e = evaluate_as(&self.model, &side, &policy.chromosome, fixed);
        serde_wasm_bindgen::to_value(&e.score()).map_err(js_error)
    }

    /// How often the predator `policy` (`of_prey` false) or the prey it faces (true) is
    /// in each of the 64 states over all fixed starts (a `Uint32Array`, counting the
    /// states acted in).
    pub fn fixed_visits(
        &self,
        policy: &Policy,
        prey: Option<String>,
        of_prey: bool,
    ) -> Result<Vec<u32>, JsError> {
        let against = opponent(prey)?;
        let visits = state_visits(
            &self.model,
            &policy.chromosome,
            against,
            &self.fixed,
            of_prey,
        );
        Ok(visits.to_vec())
    }
}

/// One recorded episode and the model it ran in. Frame 0 is the start; frame t shows
/// the poses after step t. At each frame the predator's situation is what it senses at
/// those poses, and its action is the movement it makes next.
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

    /// Steps taken (fewer than the episode length when the prey was caught).
    pub fn steps(&self) -> u32 {
        self.recording.steps.len() as u32
    }

    /// The step of the capture, if the predator caught the prey.
    pub fn captured_at(&self) -> Option<u32> {
        self.recording.captured_at()
    }

    /// `frame` as the page shows it: `{state, action, prey_state, prey_action, score,
    /// distance, last, poses}` ([`FrameView`](crate::world::episode::replay::FrameView)).
    pub fn frame(&self, frame: u32) -> Result<JsValue, JsError> {
        serde_wasm_bindgen::to_value(&self.recording.view(frame)).map_err(js_error)
    }

    /// How often each of the 64 states was acted in during this episode (`Uint32Array`).
    pub fn visits(&self) -> Vec<u32> {
        self.recording.visits().to_vec()
    }

    /// How often each of the prey's 64 states was acted in during this episode.
    pub fn prey_visits(&self) -> Vec<u32> {
        self.recording.prey_visits().to_vec()
    }

    /// The predator being replayed.
    pub fn policy(&self) -> Policy {
        Policy::of(self.recording.predator)
    }

    /// The evolved prey being replayed (undefined for the rule prey).
    pub fn prey_policy(&self) -> Option<Policy> {
        match self.recording.prey {
            PreyController::Rule => None,
            PreyController::Evolved(c) => Some(Policy::of(c)),
        }
    }

    /// The episode one step per line, as `cga replay` prints it (with `--prey` for an
    /// evolved prey): the same columns, so a page's episode can be compared with the
    /// command line's step for step.
    pub fn trace_csv(&self) -> String {
        crate::formats::trace::trace_csv(&self.recording.steps, self.recording.prey)
    }

    /// The arena at `frame` as an SVG document `side` pixels square, as the canvas
    /// draws it with these options (`cga replay --svg` writes the last frame).
    pub fn arena_svg(
        &self,
        frame: u32,
        side: f64,
        zones: bool,
        predator: bool,
        prey: bool,
    ) -> String {
        let options = Options {
            side,
            zones,
            predator_sensors: predator,
            prey_sensors: prey,
            now_ms: 0.0,
            text_scale: 1.0,
        };
        to_svg(&scene(&self.model, &self.recording, frame, &options))
    }
}
