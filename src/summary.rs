//! The run as a whole, as a class follows it: how far the whole experiment is, and
//! what a finished trial or run shows in the numbers that the paper's section 5 and
//! Figure 5 quote.
//!
//! - [`Work`] counts the experiment in episodes: every trial's generations, each with
//!   its own starts, plus the fixed-position evaluation every `fixed_interval`
//!   generations (at the paper's settings ten times a generation's own work), so a
//!   progress bar moves evenly and an estimate of the time left holds.
//! - [`Summary`] gives the population mean on the fixed positions at generation 0 and
//!   50 (the paper's "about 260–290" and "about 430"), its change from generation 170
//!   to the last (the paper's plateau), the best individual's capture rate, and the best
//!   predator of the trials summarised: the generation best that does best on its
//!   trial's fixed positions.

use crate::cga::bounds::fixed_due;
use crate::cga::evaluation::{evaluate, Evaluation};
use crate::cga::experiment::Experiment;
use crate::cga::over_trials::fixed_mean;
use crate::cga::record::{GenerationRecord, PopulationStats};
use crate::cga::trial::Trial;
use crate::config::Config;
use crate::world::episode::Model;
use serde::Serialize;

/// The generations the summary quotes: the start, the end of the paper's steep rise,
/// and the start of its plateau (which runs to the last generation).
pub const RISE_GENERATION: u32 = 50;
pub const PLATEAU_GENERATION: u32 = 170;

/// Episodes that generation `g` of a trial runs, its fixed evaluation included.
pub fn generation_episodes(config: &Config, g: u32) -> u64 {
    let per_individual = config.starts_per_generation as u64
        + if fixed_due(config, g) {
            config.fixed_positions as u64
        } else {
            0
        };
    config.population as u64 * per_individual
}

/// Episodes in one whole trial.
pub fn trial_episodes(config: &Config) -> u64 {
    episodes_before(config, config.generations + 1)
}

/// Episodes a trial has run once its generations before `g` are complete (the work
/// of a trial evolved elsewhere, whose latest state is at generation `g`).
pub fn episodes_before(config: &Config, g: u32) -> u64 {
    (0..g.min(config.generations + 1))
        .map(|h| generation_episodes(config, h))
        .sum()
}

/// How much of an experiment's evaluation is done, in episodes.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Work {
    pub done: f64,
    pub total: f64,
}

impl Work {
    /// The work of `exp` so far: its finished trials, the generations of the trial in
    /// progress before the current one, and the share of the current one that is done.
    pub fn of(exp: &Experiment) -> Work {
        let config = exp.config();
        let per_trial = trial_episodes(config) as f64;
        let total = per_trial * f64::from(config.trials);
        let mut done = per_trial * exp.finished().len() as f64;
        if let Some(t) = exp.current() {
            let g = t.generation().min(config.generations);
            done += episodes_before(config, g) as f64;
            if !t.is_done() {
                done += t.generation_progress() * generation_episodes(config, g) as f64;
            }
        }
        Work {
            done: done.min(total),
            total,
        }
    }

    /// The share done, 0..1.
    pub fn fraction(&self) -> f64 {
        if self.total > 0.0 {
            (self.done / self.total).clamp(0.0, 1.0)
        } else {
            1.0
        }
    }
}

/// The population mean on the fixed positions at one generation, over the trials.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Milestone {
    pub generation: u32,
    pub mean: f64,
    pub capture_rate: f64,
}

/// The change of the fixed-position mean over the plateau.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Plateau {
    pub from: Milestone,
    pub to: Milestone,
    /// `to.mean / from.mean - 1`, as a percentage.
    pub change_percent: f64,
}

/// The best predator of the trials summarised.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct BestPredator {
    /// 0-based.
    pub trial: u32,
    pub generation: u32,
    /// 64 octal digits.
    pub chromosome: String,
    /// On its trial's fixed positions.
    pub fitness: f64,
    pub capture_rate: f64,
}

/// What a finished trial, or the whole run, shows.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Summary {
    /// The trials summarised, 0-based.
    pub trials: Vec<u32>,
    pub generations: u32,
    /// Generation 0, 50 and the plateau, where every trial summarised has them.
    pub start: Option<Milestone>,
    pub rise: Option<Milestone>,
    pub plateau: Option<Plateau>,
    /// The highest capture rate of a generation's fittest individual on the fixed
    /// positions, over the trials summarised.
    pub best_capture_rate: Option<f64>,
    pub best: Option<BestPredator>,
}

/// The fixed-position milestone at `g`, averaged over `histories` (None unless every
/// one has a fixed evaluation there).
fn milestone(histories: &[&[GenerationRecord]], g: u32) -> Option<Milestone> {
    let at = |value: fn(&PopulationStats) -> f64| {
        let mean = fixed_mean(histories, value);
        mean.into_iter().find(|p| p.0 == g).map(|p| p.1)
    };
    Some(Milestone {
        generation: g,
        mean: at(|s| s.mean)?,
        capture_rate: at(|s| s.capture_rate)?,
    })
}

/// Summarises the trials `trials` (0-based) of a run of `config` and base `seed`,
/// whose records are `histories` (one per trial, in trial order). With `find_best`,
/// the best predator is looked for among the best individuals of the generations with
/// a fixed evaluation, each evaluated on its trial's fixed positions (a few thousand
/// episodes a trial at the paper's settings); without, `best` is None (a caller that
/// has each trial's best already picks among those).
pub fn summarize(
    config: &Config,
    seed: u64,
    histories: &[&[GenerationRecord]],
    trials: &[u32],
    find_best: bool,
) -> Summary {
    let chosen: Vec<&[GenerationRecord]> = trials
        .iter()
        .filter_map(|&k| histories.get(k as usize).copied())
        .collect();
    let last = config.generations;
    let start = milestone(&chosen, 0);
    let rise = (RISE_GENERATION <= last)
        .then(|| milestone(&chosen, RISE_GENERATION))
        .flatten();
    let plateau = (PLATEAU_GENERATION < last)
        .then(|| {
            let from = milestone(&chosen, PLATEAU_GENERATION)?;
            let to = milestone(&chosen, last)?;
            Some(Plateau {
                from,
                to,
                change_percent: 100.0 * (to.mean / from.mean - 1.0),
            })
        })
        .flatten();
    let best_capture_rate = chosen
        .iter()
        .flat_map(|h| {
            h.iter()
                .filter_map(|r| r.fixed.map(|f| f.best_capture_rate))
        })
        .reduce(f64::max);

    let model = Model::new(config);
    let mut best: Option<(BestPredator, Evaluation)> = None;
    for &k in trials.iter().filter(|_| find_best) {
        let Some(history) = histories.get(k as usize) else {
            continue;
        };
        let Ok(trial) = Trial::new(config.clone(), crate::cga::experiment::trial_seed(seed, k))
        else {
            continue;
        };
        let fixed = trial.fixed_starts();
        if fixed.is_empty() {
            continue;
        }
        for r in history.iter().filter(|r| r.fixed.is_some()) {
            let e = evaluate(&model, &r.best_chromosome, fixed);
            if best.as_ref().is_none_or(|(_, b)| e.fitness > b.fitness) {
                best = Some((
                    BestPredator {
                        trial: k,
                        generation: r.generation,
                        chromosome: r.best_chromosome.to_string(),
                        fitness: e.fitness,
                        capture_rate: e.capture_rate(),
                    },
                    e,
                ));
            }
        }
    }
    Summary {
        trials: trials.to_vec(),
        generations: last,
        start,
        rise,
        plateau,
        best_capture_rate,
        best: best.map(|(b, _)| b),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn small() -> Config {
        let mut c = Config::paper();
        c.population = 8;
        c.generations = 7;
        c.starts_per_generation = 2;
        c.fixed_positions = 3;
        c.fixed_interval = 3;
        c.trials = 2;
        c
    }

    #[test]
    fn a_trial_counts_its_fixed_evaluations() {
        let c = small();
        // Generations 0, 3, 6 and the last (7) run the 3 fixed starts as well.
        let fixed: Vec<u32> = (0..=7).filter(|&g| fixed_due(&c, g)).collect();
        assert_eq!(fixed, [0, 3, 6, 7]);
        assert_eq!(trial_episodes(&c), 8 * (8 * 2 + 4 * 3));
    }

    #[test]
    fn work_goes_from_nothing_to_everything() {
        let c = small();
        let mut exp = Experiment::new(c.clone(), 3).unwrap();
        let w = Work::of(&exp);
        assert_eq!(w.done, 0.0);
        assert_eq!(w.total, 2.0 * trial_episodes(&c) as f64);
        let mut last = 0.0;
        while !exp.is_done() {
            exp.advance(5);
            let w = Work::of(&exp);
            assert!(w.done >= last, "work never goes back ({last} → {})", w.done);
            last = w.done;
        }
        assert_eq!(Work::of(&exp).fraction(), 1.0);
    }
}
