//! The world and both robots prepared once from a [`Config`] (docs/model.md sections
//! 1-5): the arena, the movement tables, the sensor arrays and thresholds, and how each
//! robot senses and the rule prey decides at a pair of poses. Nothing here allocates,
//! so the hot loop of a generation's evaluation runs in place.

use crate::config::{Config, FitnessVariant, ARENA_SIZE, D_MAX};
use crate::world::arena::Arena;
use crate::world::geometry::{Pose, Vec2};
use crate::world::movement::{prepare, Move, WAIT};
use crate::world::perception::{perceive, state_at, Percept, Thresholds};
use crate::world::prey;
use crate::world::prey_perception::{fast_prey_state, PreyWalls};
use crate::world::sensors::{Reading, SensorArray, PREDATOR_SENSORS, PREY_SENSORS};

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
    /// the rounding of a step (`Simulation::settled`).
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

    /// The predator's readings and situation at these poses.
    #[inline]
    pub fn sense_predator(&self, predator: &Pose, prey: &Pose) -> ([Reading; 7], Percept) {
        let rel = prey.position - predator.position;
        self.sense_predator_at(predator, rel, rel.length())
    }

    // Always inlined, like the rest of a step: LLVM's wasm32 inliner leaves it out of
    // line, and the readings then round-trip through linear memory every step.
    #[inline(always)]
    pub(crate) fn sense_predator_at(
        &self,
        predator: &Pose,
        rel: Vec2,
        dist: f64,
    ) -> ([Reading; 7], Percept) {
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
    pub(crate) fn predator_state_at(&self, predator: &Pose, rel: Vec2, dist: f64) -> usize {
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
    pub(crate) fn prey_action_at(&self, prey: &Pose, rel: Vec2, dist: f64) -> u8 {
        self.prey_action_calm(prey, rel, dist, &mut None)
    }

    /// [`Model::prey_action_at`], remembering in `calm` a pose at which the prey found
    /// every wall at or beyond the hazard distance and waited. The walls' readings are
    /// a function of the prey's pose alone, so at that pose, with the predator at the
    /// hazard distance or farther, it waits again without reading.
    #[inline(always)]
    pub(crate) fn prey_action_calm(
        &self,
        prey: &Pose,
        rel: Vec2,
        dist: f64,
        calm: &mut Option<Pose>,
    ) -> u8 {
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

    /// The prey's state (docs/model.md section 10) at these poses: `prey_state` of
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
    pub(crate) fn prey_state_at(
        &self,
        prey: &Pose,
        rel: Vec2,
        dist: f64,
        walls: &mut PreyWalls,
    ) -> usize {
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
}
