//! Which side a population evolves on, and the fixed opponent its individuals face
//! (docs/model.md section 10: the paper's section 6 names evolving the prey, then
//! predator and prey together, as its next steps).
//!
//! The CGA is the same for either side (section 8): a chromosome of 64 blocks, one
//! movement code per state. Only three things depend on the side, and they are all
//! here: which robot the chromosome drives (the predator through its 64 states of
//! section 4, the prey through its own 64 of section 10), what an episode scores for
//! it (the predator's fitness of section 7, the prey's `prey_score`), and which of the
//! two robots' visited states an episode depends on, which is what the episode memo
//! keys on (section 6, "Remembered episodes").

use crate::cga::chromosome::Chromosome;
use crate::cga::named;
use crate::config::D_MAX;
use crate::world::episode::{
    run_match, EpisodeOutcome, EvolvedPrey, Model, PreyController, RulePrey, Start,
};
use crate::world::fitness::prey_score;
use serde::{Deserialize, Serialize};

/// Which robot a chromosome drives.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Role {
    /// The paper's side: the hexapod predator.
    #[default]
    Predator,
    /// The prey, with the states of docs/model.md section 10.
    Prey,
}

impl Role {
    /// `predator` or `prey`, as the CLI's files and messages name it.
    pub fn name(self) -> &'static str {
        match self {
            Role::Predator => "predator",
            Role::Prey => "prey",
        }
    }

    /// Both roles, in the order a co-evolution draws, evaluates and breeds them.
    pub const ALL: [Role; 2] = [Role::Predator, Role::Prey];

    /// The index of this role's evaluators and memos: 0 for the predator, 1 for the prey.
    pub(crate) fn index(self) -> usize {
        usize::from(self == Role::Prey)
    }
}

/// A role's name that is neither `predator` nor `prey`, quoted for the message.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RoleError(String);

impl std::fmt::Display for RoleError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let names = named::listed(Role::ALL.map(Role::name));
        write!(f, "{} is not a side: it is {names}", self.0)
    }
}

impl std::error::Error for RoleError {}

impl std::str::FromStr for Role {
    type Err = RoleError;
    /// `predator` or `prey`, the names of [`Role::name`].
    fn from_str(s: &str) -> Result<Role, RoleError> {
        named::parse(&Role::ALL, Role::name, s).map_err(RoleError)
    }
}

/// The side a population evolves on and the opponent each of its individuals faces.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Side {
    /// Predators, each chasing the prey `against` (the paper: the rule prey of
    /// section 5).
    Predator { against: PreyController },
    /// Prey, each fleeing the predator `against`.
    Prey { against: Chromosome },
}

impl Default for Side {
    /// The paper's experiment: predators against the rule prey.
    fn default() -> Self {
        Side::Predator {
            against: PreyController::Rule,
        }
    }
}

impl Side {
    /// Which robot the population's chromosomes drive.
    pub fn role(&self) -> Role {
        match self {
            Side::Predator { .. } => Role::Predator,
            Side::Prey { .. } => Role::Prey,
        }
    }

    /// Whether this is the paper's side (predators against the rule prey).
    pub fn is_paper(&self) -> bool {
        *self == Side::default()
    }

    /// Runs `individual` on this side from `start`: the episode's outcome, scored for
    /// this side (its `score` is the predator's fitness of section 7 or the prey's
    /// [`prey_score`]), and the set of this side's states it visited (bit s = state s).
    /// The episode depends on `individual` only through those states' blocks.
    #[inline]
    pub fn run(
        &self,
        model: &Model,
        individual: &Chromosome,
        start: &Start,
    ) -> (EpisodeOutcome, u64) {
        match self {
            // The paper's case first, compiled on its own as before (see `PreyPolicy`).
            Side::Predator {
                against: PreyController::Rule,
            } => {
                let (o, v) = run_match(model, individual, RulePrey, start);
                (o, v.predator)
            }
            Side::Predator {
                against: PreyController::Evolved(prey),
            } => {
                let (o, v) = run_match(model, individual, EvolvedPrey(*prey), start);
                (o, v.predator)
            }
            Side::Prey { against } => {
                let (o, v) = run_match(model, against, EvolvedPrey(*individual), start);
                (for_prey(model, o), v.prey)
            }
        }
    }
}

/// The capture distance: a predator nearer than this has caught the prey (D_MAX minus
/// the capture score, 19.26 with the paper's 405).
pub fn capture_distance(model: &Model) -> f64 {
    D_MAX - model.capture_score
}

/// An episode's outcome with its score replaced by the prey's (docs/model.md section
/// 11): the closest approach if it escaped, else `capture_distance · t_c / steps`.
pub fn for_prey(model: &Model, o: EpisodeOutcome) -> EpisodeOutcome {
    EpisodeOutcome {
        score: prey_score(
            o.captured_at,
            o.closest,
            model.steps,
            capture_distance(model),
        ),
        ..o
    }
}
