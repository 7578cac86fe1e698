//! One episode: a predator controlled by a program chases the prey for up to 100
//! steps from a start position (paper sections 3 and 4; docs/model.md section 6). The
//! prey follows the rule of section 5 or, to evolve it (section 10), a program of its
//! own read through its 64 states ([`PreyController`]).
//!
//! One concept per file: the [`Model`] prepared once from a configuration
//! ([`model`]), where an episode begins ([`start`]), who moves the prey
//! ([`prey_policy`]), the episode in progress ([`simulation`]) and its steps recorded
//! for a replay ([`replay`]). Here: the fast runs a generation's evaluation makes, which
//! stop as soon as the outcome is final.

pub mod model;
pub mod prey_policy;
pub mod replay;
pub mod simulation;
pub mod start;

pub use model::Model;
pub use prey_policy::{EvolvedPrey, PreyController, PreyPolicy, RulePrey};
pub use replay::{trace_episode, trace_match};
pub use simulation::{EpisodeOutcome, Simulation, Snapshot, StepRecord};
pub use start::{fixed_start, fixed_to_evaluate, FixedStartError, Start};

use crate::world::program::Program;

/// Runs a whole episode and scores it.
#[inline]
pub fn run_episode(model: &Model, controller: &Program, start: &Start) -> EpisodeOutcome {
    run_episode_visits(model, controller, start).0
}

/// Runs a whole episode; also returns the set of states it visited (bit s = state s).
/// The episode depends on the chromosome only through those states' blocks, so any
/// chromosome that agrees on them would run it identically (see `EpisodeMemo`).
#[inline]
pub fn run_episode_visits(
    model: &Model,
    controller: &Program,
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
    predator: &Program,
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
