//! Breeding a trial's populations (docs/model.md section 8): each population's next
//! generation from its selection fitness, the elite first if any, then children by
//! roulette-wheel selection, two-point crossover and mutation, drawn from the trial's
//! generator in the documented order. A co-evolution (section 10) breeds its
//! predators, then its prey, with the same scratch.

use super::state::{Lineage, OWN};
use crate::cga::chromosome::Chromosome;
use crate::cga::operators::{breed, Roulette};
use crate::cga::random::TrialRng;
use crate::config::Config;

/// The scratch of breeding, rebuilt for every population of every generation.
#[derive(Clone, Debug, Default)]
pub(super) struct Breeder {
    wheel: Roulette,
    offspring: Vec<Chromosome>,
    order: Vec<usize>,
}

impl Breeder {
    /// Scratch for populations of `n`.
    pub(super) fn with_capacity(n: usize) -> Self {
        Breeder {
            wheel: Roulette::default(),
            offspring: Vec::with_capacity(n),
            order: Vec::with_capacity(n),
        }
    }

    /// Replaces `lineage`'s population by its children: the elite if any, then by
    /// roulette, two-point crossover and mutation.
    pub(super) fn breed(&mut self, config: &Config, lineage: &mut Lineage, rng: &mut TrialRng) {
        let selection = &lineage.results[OWN];
        self.wheel.rebuild_with(selection.iter().map(|e| e.fitness));
        self.offspring.clear();
        if config.elitism > 0 {
            let order = &mut self.order;
            order.clear();
            order.extend(0..lineage.population.len());
            // Fittest first; equal fitness keeps the lower index (stable sort).
            order.sort_by(|&a, &b| selection[b].fitness.total_cmp(&selection[a].fitness));
            self.offspring.extend(
                order
                    .iter()
                    .take(config.elitism)
                    .map(|&i| lineage.population[i]),
            );
        }
        while self.offspring.len() < config.population {
            let child = breed(&lineage.population, &self.wheel, config.mutation_rate, rng);
            self.offspring.push(child);
        }
        std::mem::swap(&mut lineage.population, &mut self.offspring);
    }
}
