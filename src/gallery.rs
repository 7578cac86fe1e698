//! The paper's predators, for the page's gallery: the best individual of the generations
//! that the paper's section 5 describes (1, 50, 130 and 270) and of the last one, in one
//! trial, each with how it does on that trial's fixed start positions.
//!
//! `cga gallery` prints this as JSON; the page ships the output for seed 1, trial 1 as
//! `www/gallery.json`, and an end-to-end test checks that the file is what the command
//! prints, so the gallery can always be made again from the code.

use crate::cga::evaluation::evaluate;
use crate::cga::experiment::trial_seed;
use crate::cga::fingerprint::hex;
use crate::cga::trial::Trial;
use crate::config::{Config, ConfigError};
use serde::Serialize;

/// The generations of the gallery: the paper's four and the last of the paper's run.
pub const GALLERY_GENERATIONS: [u32; 5] = [1, 50, 130, 270, 300];

/// One predator of the gallery.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct GalleryPredator {
    pub generation: u32,
    /// 64 octal digits.
    pub chromosome: String,
    /// On the trial's fixed start positions.
    pub fitness: f64,
    pub capture_rate: f64,
    pub mean_steps_to_capture: Option<f64>,
}

/// The best predators of chosen generations of one trial.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Gallery {
    /// The run's base seed, and the trial (1-based) with its own seed.
    pub seed: u64,
    pub trial: u32,
    pub trial_seed: u64,
    /// The trial's fingerprint after its last generation in the gallery.
    pub fingerprint: String,
    pub predators: Vec<GalleryPredator>,
}

/// Runs trial `trial` (1-based) of a run of `config` with base `seed` up to the last of
/// `generations` and collects their best individuals. A generation past the
/// configuration's last is an error.
pub fn gallery(
    config: &Config,
    seed: u64,
    trial: u32,
    generations: &[u32],
) -> Result<Gallery, ConfigError> {
    if trial == 0 || trial > config.trials {
        return Err(ConfigError::new(
            "trial",
            format!(
                "{trial} is not a trial of this run (1 to {})",
                config.trials
            ),
        ));
    }
    if let Some(&g) = generations.iter().find(|&&g| g > config.generations) {
        return Err(ConfigError::new(
            "generations",
            format!(
                "{g} is past the run's last generation ({})",
                config.generations
            ),
        ));
    }
    let last = generations.iter().copied().max().unwrap_or(0);
    let seed_k = trial_seed(seed, trial - 1);
    let mut t = Trial::new(config.clone(), seed_k)?;
    while t.history().len() <= last as usize && !t.is_done() {
        t.step_generation();
    }
    let model = t.model().clone();
    let predators = generations
        .iter()
        .filter_map(|&g| t.history().get(g as usize))
        .map(|r| {
            let e = evaluate(&model, &r.best_chromosome, t.fixed_starts());
            GalleryPredator {
                generation: r.generation,
                chromosome: r.best_chromosome.to_string(),
                fitness: e.fitness,
                capture_rate: e.capture_rate(),
                mean_steps_to_capture: e.mean_steps_to_capture(),
            }
        })
        .collect();
    Ok(Gallery {
        seed,
        trial,
        trial_seed: seed_k,
        fingerprint: hex(t.fingerprint()),
        predators,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_gallery_holds_the_best_of_each_generation_asked_for() {
        let mut c = Config::paper();
        c.population = 8;
        c.generations = 6;
        c.starts_per_generation = 2;
        c.fixed_positions = 3;
        c.trials = 2;
        let g = gallery(&c, 4, 2, &[1, 5]).unwrap();
        assert_eq!((g.trial, g.trial_seed), (2, 5));
        let mut t = Trial::new(c.clone(), 5).unwrap();
        for _ in 0..=5 {
            t.step_generation();
        }
        let gens: Vec<u32> = g.predators.iter().map(|p| p.generation).collect();
        assert_eq!(gens, [1, 5]);
        assert_eq!(
            g.predators[1].chromosome,
            t.history()[5].best_chromosome.to_string()
        );
        assert!(gallery(&c, 4, 3, &[1]).is_err(), "the run has 2 trials");
        assert!(
            gallery(&c, 4, 1, &[7]).is_err(),
            "generation 7 is past its last"
        );
    }
}
