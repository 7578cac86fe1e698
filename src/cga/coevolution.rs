//! What a trial evolves, and who faces whom (docs/model.md section 11): one population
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

/// In a co-evolution, the index of the predator population (evaluated and bred first).
pub const PREDATORS: usize = 0;
/// In a co-evolution, the index of the prey population.
pub const PREY: usize = 1;

impl Setup {
    /// Prey evolving against the fixed predator `predator`.
    pub fn prey_against(predator: Chromosome) -> Self {
        Setup::One(Side::Prey { against: predator })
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
}
