//! Who moves the prey in an episode, as its inner loop asks: the rule of docs/model.md
//! section 5 ([`RulePrey`]) or an evolved program read through the prey's 64 states
//! (section 10, [`EvolvedPrey`]), and [`PreyController`], either one as a value.

use crate::world::episode::model::Model;
use crate::world::geometry::{Pose, Vec2};
use crate::world::prey_perception::PreyWalls;
use crate::world::program::Program;
use serde::{Deserialize, Serialize};

/// Who moves the prey.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum PreyController {
    /// The fixed rule of docs/model.md section 5 (the paper's prey).
    #[default]
    Rule,
    /// An evolved program: one movement code (Table 1's prey column) per prey state
    /// ([`crate::world::prey_perception`]).
    Evolved(Program),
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
pub struct EvolvedPrey(pub Program);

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
        let state = model.prey_state_at(prey, rel, dist, walls);
        (self.0.action(state), 1 << state)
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
