//! What a trial evolves, and who faces whom (docs/model.md section 10): one population
//! against a fixed opponent (the paper's predators against the rule prey, or prey
//! against a fixed predator), or predators and prey together.
//!
//! A co-evolution is the CGA of section 8 run on two populations of the same size from
//! one trial generator, drawn in this order: the fixed positions, the predator
//! population, the prey population, then per generation its own starts (shared by both
//! populations), and once both are evaluated the predator children, then the prey
//! children. Each generation every predator is evaluated on the generation's starts
//! against the prey population's champion (its best on its own starts) of the previous
//! generation, and every prey against the predator population's champion of the
//! previous generation; in generation 0 the predators face the rule prey of section 5
//! and the prey face the champion of those predators. A fixed evaluation (every
//! `fixed_interval`th generation) faces the same opponent as that generation's
//! selection. Only the opponents differ from a single-population trial: the
//! chromosomes, the operators, the trial, its memo and its batches are the same.

use crate::cga::chromosome::Chromosome;
use crate::cga::named;
use crate::cga::side::{Role, Side};
use crate::world::episode::PreyController;
use serde::{Deserialize, Serialize};

/// What a trial evolves.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Setup {
    /// One population on one side, against a fixed opponent: the paper's predators
    /// against the rule prey (the default), or prey against a fixed predator.
    One(Side),
    /// Predators and prey together, each facing the other population's last champion.
    Coevolution,
}

impl Default for Setup {
    /// The paper's experiment.
    fn default() -> Self {
        Setup::One(Side::default())
    }
}

/// What a run evolves, by name: the one spelling of the modes that links (`mode=`), the
/// command line (`--mode`) and the page share.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// The paper's experiment: predators against the rule prey.
    Predator,
    /// Prey against a fixed predator.
    Prey,
    /// Predators and prey together.
    Coevolve,
}

impl Mode {
    /// Every mode, in the order the page offers them.
    pub const ALL: [Mode; 3] = [Mode::Predator, Mode::Prey, Mode::Coevolve];

    /// `predator`, `prey` or `coevolve`.
    pub fn name(self) -> &'static str {
        match self {
            Mode::Predator => "predator",
            Mode::Prey => "prey",
            Mode::Coevolve => "coevolve",
        }
    }

    /// Every mode's name, in [`Mode::ALL`]'s order.
    pub fn names() -> [&'static str; 3] {
        Mode::ALL.map(Mode::name)
    }

    /// The setup of this mode; a prey run needs the predator it evolves against.
    pub fn setup(self, against: Option<Chromosome>) -> Option<Setup> {
        match self {
            Mode::Predator => Some(Setup::default()),
            Mode::Prey => against.map(Setup::prey_against),
            Mode::Coevolve => Some(Setup::Coevolution),
        }
    }
}

/// A mode's name that is none of [`Mode::names`], quoted for the message.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ModeError(String);

impl std::fmt::Display for ModeError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let names = named::listed(Mode::names());
        write!(f, "{} is not a mode ({names})", self.0)
    }
}

impl std::error::Error for ModeError {}

impl std::str::FromStr for Mode {
    type Err = ModeError;
    fn from_str(s: &str) -> Result<Mode, ModeError> {
        named::parse(&Mode::ALL, Mode::name, s).map_err(ModeError)
    }
}

/// In a co-evolution, the index of the predator population (evaluated and bred first).
pub const PREDATORS: usize = 0;
/// In a co-evolution, the index of the prey population.
pub const PREY: usize = 1;

impl Setup {
    /// Prey evolving against the fixed predator `predator`.
    pub fn prey_against(predator: Chromosome) -> Self {
        Setup::One(Side::Prey { against: predator })
    }

    /// What this setup evolves, by name.
    pub fn mode(&self) -> Mode {
        match self {
            Setup::One(side) if side.role() == Role::Predator => Mode::Predator,
            Setup::One(_) => Mode::Prey,
            Setup::Coevolution => Mode::Coevolve,
        }
    }

    /// The fixed predator a prey run evolves against, if this is one.
    pub fn against(&self) -> Option<Chromosome> {
        match self {
            Setup::One(Side::Prey { against }) => Some(*against),
            _ => None,
        }
    }

    /// Whether this is the paper's experiment (predators against the rule prey).
    pub fn is_paper(&self) -> bool {
        *self == Setup::default()
    }

    /// The roles of the trial's populations, in the order they are drawn, evaluated
    /// and bred.
    pub fn roles(&self) -> &'static [Role] {
        match self {
            Setup::One(side) => match side.role() {
                Role::Predator => &[Role::Predator],
                Role::Prey => &[Role::Prey],
            },
            Setup::Coevolution => &[Role::Predator, Role::Prey],
        }
    }

    /// The index of the population of `role`, if the trial has one.
    pub fn population_of(&self, role: Role) -> Option<usize> {
        self.roles().iter().position(|&r| r == role)
    }

    /// The side population `p` is on in `generation`, where `champion(q, g)` is the
    /// champion of population q in generation g if it is recorded yet: None when a
    /// champion it needs is not (a saved state that does not hold together).
    pub(crate) fn side(
        &self,
        p: usize,
        generation: u32,
        champion: impl Fn(usize, u32) -> Option<Chromosome>,
    ) -> Option<Side> {
        if let Setup::One(side) = self {
            return Some(*side);
        }
        let previous = generation.checked_sub(1);
        if p == PREDATORS {
            let against = match previous {
                None => PreyController::Rule,
                Some(g) => PreyController::Evolved(champion(PREY, g)?),
            };
            Some(Side::Predator { against })
        } else {
            // In generation 0 the predators of the same generation, evaluated first.
            let against = champion(PREDATORS, previous.unwrap_or(0))?;
            Some(Side::Prey { against })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_opponents_of_a_coevolution_are_the_last_champions() {
        let champion = |q: usize, g: u32| Some(Chromosome::uniform((q as u8) * 4 + g as u8));
        let c = Setup::Coevolution;
        assert_eq!(
            c.side(PREDATORS, 0, champion),
            Some(Side::Predator {
                against: PreyController::Rule
            })
        );
        assert_eq!(
            c.side(PREY, 0, champion),
            Some(Side::Prey {
                against: Chromosome::uniform(0)
            })
        );
        assert_eq!(
            c.side(PREDATORS, 3, champion),
            Some(Side::Predator {
                against: PreyController::Evolved(Chromosome::uniform(6))
            })
        );
        assert_eq!(
            c.side(PREY, 3, champion),
            Some(Side::Prey {
                against: Chromosome::uniform(2)
            })
        );
        assert_eq!(c.side(PREY, 3, |_, _| None), None);
        assert_eq!(c.roles(), &[Role::Predator, Role::Prey]);
        let prey = Setup::prey_against(Chromosome::uniform(1));
        assert_eq!(prey.roles(), &[Role::Prey]);
        assert_eq!(prey.population_of(Role::Predator), None);
        assert!(Setup::default().is_paper() && !prey.is_paper());
    }

    #[test]
    fn modes_read_back_their_names_and_refuse_others() {
        for m in Mode::ALL {
            assert_eq!(m.name().parse::<Mode>(), Ok(m));
        }
        let prey = Setup::prey_against(Chromosome::uniform(1));
        assert_eq!(prey.mode(), Mode::Prey);
        assert_eq!(Setup::default().mode(), Mode::Predator);
        assert_eq!(Setup::Coevolution.mode(), Mode::Coevolve);
        assert_eq!(Mode::Prey.setup(prey.against()), Some(prey));
        assert_eq!(Mode::Prey.setup(None), None);
        assert_eq!(
            "coevolution".parse::<Mode>().unwrap_err().to_string(),
            "'coevolution' is not a mode (predator, prey or coevolve)"
        );
        assert_eq!(
            "wolf".parse::<Role>().unwrap_err().to_string(),
            "'wolf' is not a side: it is predator or prey"
        );
        assert_eq!("prey".parse::<Role>(), Ok(Role::Prey));
    }
}
