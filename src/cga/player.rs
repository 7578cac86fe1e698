//! The players of a tree of episodes ([`crate::cga::memo::EpisodeMemo`]): the robot
//! whose program is being evaluated, a predator or an evolving prey, stepped so that
//! the tree sees each state before the step that acts in it.

use crate::cga::chromosome::Chromosome;
use crate::world::episode::{Model, PreyPolicy, Simulation};
use crate::world::geometry::{Pose, Vec2};
use crate::world::prey_perception::PreyWalls;

/// The robot whose program is being evaluated, as a tree of episodes steps it
/// (`EpisodeMemo`): its state at the current poses is read first, so that the tree can
/// see where individuals that chose differently in that state part; then the step is
/// run with the individual's movement for it. Stepping this way gives the same episode
/// as [`crate::world::episode::run_match`], bit for bit.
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
