//! A trial's state as every saved run holds it (docs/model.md section 8, "Randomness
//! and reproducibility"): each evaluation's starts and results under their own names,
//! and the generator as its [`GeneratorState`].
//!
//! The paper's trial is saved exactly as before populations other than its own
//! existed, byte for byte: what a trial of docs/model.md section 10 adds (its setup,
//! the population being evaluated, a co-evolution's prey population) is written only
//! where it differs from the paper's, so every run saved so far still reads back.

use super::state::{Lineage, Phase, TrialState, FIXED, OWN};
use crate::cga::chromosome::Chromosome;
use crate::cga::coevolution::Setup;
use crate::cga::evaluation::Evaluation;
use crate::cga::random::GeneratorState;
use crate::cga::record::GenerationRecord;
use crate::config::Config;
use crate::world::episode::Start;
use serde::{Deserialize, Serialize};

#[derive(Clone, Serialize, Deserialize)]
pub(super) struct SavedTrial {
    config: Config,
    seed: u64,
    rng: GeneratorState,
    fixed_starts: Vec<Start>,
    starts: Vec<Start>,
    /// The first population: the only one, or a co-evolution's predators.
    population: Vec<Chromosome>,
    generation: u32,
    phase: Phase,
    cursor: usize,
    selection: Vec<Evaluation>,
    fixed: Vec<Evaluation>,
    history: Vec<GenerationRecord>,
    #[serde(default, skip_serializing_if = "Setup::is_paper")]
    setup: Setup,
    /// The population the phase evaluates, when it is not the first.
    #[serde(default, skip_serializing_if = "is_zero")]
    evaluating: usize,
    /// A co-evolution's prey population.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    prey: Option<SavedLineage>,
}

fn is_zero(n: &usize) -> bool {
    *n == 0
}

/// A population other than the first, under the first one's names.
#[derive(Clone, Serialize, Deserialize)]
pub(super) struct SavedLineage {
    population: Vec<Chromosome>,
    selection: Vec<Evaluation>,
    fixed: Vec<Evaluation>,
    history: Vec<GenerationRecord>,
}

impl From<Lineage> for SavedLineage {
    fn from(l: Lineage) -> Self {
        let [selection, fixed] = l.results;
        SavedLineage {
            population: l.population,
            selection,
            fixed,
            history: l.history,
        }
    }
}

impl From<SavedLineage> for Lineage {
    fn from(l: SavedLineage) -> Self {
        Lineage {
            population: l.population,
            results: [l.selection, l.fixed],
            history: l.history,
        }
    }
}

impl From<TrialState> for SavedTrial {
    fn from(s: TrialState) -> Self {
        let mut lineages = s.lineages.into_iter();
        let first = lineages.next().map(SavedLineage::from);
        let prey = lineages.next().map(SavedLineage::from);
        let first = first.unwrap_or_else(|| SavedLineage {
            population: Vec::new(),
            selection: Vec::new(),
            fixed: Vec::new(),
            history: Vec::new(),
        });
        let [own, fixed_starts] = s.starts;
        SavedTrial {
            config: s.config,
            seed: s.seed,
            rng: GeneratorState::of(&s.rng),
            fixed_starts,
            starts: own,
            population: first.population,
            generation: s.generation,
            phase: s.phase,
            cursor: s.cursor,
            selection: first.selection,
            fixed: first.fixed,
            history: first.history,
            setup: s.setup,
            evaluating: s.evaluating,
            prey,
        }
    }
}

impl From<SavedTrial> for TrialState {
    fn from(s: SavedTrial) -> Self {
        let first = Lineage {
            population: s.population,
            results: [s.selection, s.fixed],
            history: s.history,
        };
        let mut starts = [Vec::new(), Vec::new()];
        starts[OWN] = s.starts;
        starts[FIXED] = s.fixed_starts;
        TrialState {
            config: s.config,
            seed: s.seed,
            setup: s.setup,
            rng: s.rng.generator(),
            generation: s.generation,
            phase: s.phase,
            evaluating: s.evaluating,
            cursor: s.cursor,
            starts,
            lineages: std::iter::once(first)
                .chain(s.prey.map(Lineage::from))
                .collect(),
        }
    }
}

/// A trial's records kept apart from the rest of its state, as a saved run in parts
/// keeps them (`cga/experiment/parts.rs`): appended as they settle, while the rest,
/// whose size does not grow, is overwritten.
impl TrialState {
    /// Each population's records, in the setup's order.
    pub fn records(&self) -> impl Iterator<Item = &[GenerationRecord]> {
        self.lineages.iter().map(|l| l.history.as_slice())
    }

    /// This state without each population's first `before[p]` records (fewer where it
    /// has fewer); its other parts are copied, its records are not.
    pub(crate) fn without_records(&self, before: &[usize]) -> TrialState {
        let lineages = self.lineages.iter().enumerate().map(|(p, l)| {
            let skip = before.get(p).copied().unwrap_or(0).min(l.history.len());
            Lineage {
                population: l.population.clone(),
                results: l.results.clone(),
                history: l.history[skip..].to_vec(),
            }
        });
        TrialState {
            config: self.config.clone(),
            seed: self.seed,
            setup: self.setup,
            rng: self.rng.clone(),
            generation: self.generation,
            phase: self.phase,
            evaluating: self.evaluating,
            cursor: self.cursor,
            starts: self.starts.clone(),
            lineages: lineages.collect(),
        }
    }

    /// This state with `earlier[p]` put back before each population's records (the
    /// inverse of [`TrialState::without_records`]); records for a population it does
    /// not have are dropped, and [`Trial::from_state`](super::Trial::from_state)
    /// checks what comes of it.
    pub(crate) fn with_records_before(mut self, earlier: Vec<Vec<GenerationRecord>>) -> TrialState {
        for (l, mut before) in self.lineages.iter_mut().zip(earlier) {
            before.append(&mut l.history);
            l.history = before;
        }
        self
    }
}
