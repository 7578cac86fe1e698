//! What a generation leaves behind: the statistics of its evaluation on its own starts
//! (what selection saw) and, every `fixed_interval`th generation, on the trial's fixed
//! positions, the paper's Figure 5 (docs/model.md section 8: "Fixed evaluation", "Best
//! of a generation").
//!
//! Records are what the CLI writes to `generations.csv` and `fixed.csv`, what Figure 5
//! draws and what a trial's fingerprint hashes, so every field is a plain number.

use crate::cga::chromosome::Chromosome;
use crate::cga::evaluation::Evaluation;
use crate::cga::fingerprint::Fingerprint;
use serde::{Deserialize, Serialize};

/// What a population did over a set of starts.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PopulationStats {
    pub mean: f64,
    pub best: f64,
    /// Index of the fittest individual (the first among equals).
    pub best_index: usize,
    /// Captures over all episodes of the population.
    pub capture_rate: f64,
    /// The fittest individual's capture rate.
    pub best_capture_rate: f64,
    /// Mean capture step over all capturing episodes of the population.
    pub mean_steps_to_capture: Option<f64>,
}

impl PopulationStats {
    pub fn of(evals: &[Evaluation]) -> Self {
        let mut best_index = 0;
        let (mut sum, mut captures, mut steps, mut episodes) = (0.0, 0u64, 0u64, 0u64);
        for (i, e) in evals.iter().enumerate() {
            if e.fitness > evals[best_index].fitness {
                best_index = i;
            }
            sum += e.fitness;
            captures += u64::from(e.captures);
            steps += e.capture_steps;
            episodes += u64::from(e.episodes);
        }
        PopulationStats {
            mean: sum / evals.len() as f64,
            best: evals[best_index].fitness,
            best_index,
            capture_rate: if episodes == 0 {
                0.0
            } else {
                captures as f64 / episodes as f64
            },
            best_capture_rate: evals[best_index].capture_rate(),
            mean_steps_to_capture: (captures > 0).then(|| steps as f64 / captures as f64),
        }
    }

    /// For a population of prey (docs/model.md section 10): the share of its episodes
    /// in which it escaped, `1 − capture_rate`.
    pub fn escape_rate(&self) -> f64 {
        1.0 - self.capture_rate
    }

    /// For a population of prey: the fittest prey's escape rate.
    pub fn best_escape_rate(&self) -> f64 {
        1.0 - self.best_capture_rate
    }

    /// Adds every statistic, as IEEE-754 bits, to a fingerprint.
    pub(crate) fn hash_into(&self, h: &mut Fingerprint) {
        h.f64(self.mean)
            .f64(self.best)
            .u64(self.best_index as u64)
            .f64(self.capture_rate)
            .f64(self.best_capture_rate)
            .f64(self.mean_steps_to_capture.unwrap_or(-1.0));
    }
}

/// One generation as selection saw it (its own random starts).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct GenerationRecord {
    pub generation: u32,
    pub stats: PopulationStats,
    /// The fittest individual on this generation's starts, kept for replay.
    pub best_chromosome: Chromosome,
    /// The population on the fixed positions, when this generation had that evaluation.
    pub fixed: Option<PopulationStats>,
    /// The fittest individual on the fixed positions, when this generation had that
    /// evaluation, in the trials of docs/model.md section 10 (evolving prey,
    /// co-evolution), where it is a steadier champion than the best on 10 starts. The
    /// paper's trial leaves it out, so its records and saved runs stay as they were.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fixed_best: Option<Chromosome>,
}

impl GenerationRecord {
    /// Adds the record to a trial's fingerprint.
    pub(crate) fn hash_into(&self, h: &mut Fingerprint) {
        h.u64(self.generation.into());
        self.stats.hash_into(h);
        h.bytes(self.best_chromosome.blocks());
        if let Some(f) = &self.fixed {
            f.hash_into(h);
        }
        if let Some(c) = &self.fixed_best {
            h.bytes(c.blocks());
        }
    }
}
