//! What a number read from outside can be: the ranges an evaluation's results and a
//! generation's statistics lie in for a configuration, checked wherever such numbers
//! come in from outside: results handed back by a worker (batch acceptance), a saved
//! run (`ExperimentState`, `TrialState`) and an opened run file.
//!
//! The bounds follow from the model (docs/model.md sections 6 to 8):
//! - a fitness is a mean of episode scores, each in 0 ..= [`max_fitness`]: a step
//!   scores D_max − d ≥ 0, at most doubled by the time bonus (s + s/t², t ≥ 1) and
//!   multiplied by `capture_multiplier` on a capture;
//! - an episode captures at most once, at a step in 1 ..= `steps`;
//! - a rate is in [0, 1], and a mean capture step exists exactly when a capture does;
//! - a generation has a fixed evaluation exactly when [`fixed_due`] says so.
//!
//! A value outside these ranges cannot come from a run of the configuration, so it is
//! refused with the field and the reason, and nothing downstream (Figure 5, the next
//! generation's roulette wheel) ever sees it.

use crate::cga::evaluation::Evaluation;
use crate::cga::record::{GenerationRecord, PopulationStats};
use crate::config::{Config, D_MAX};

/// The largest fitness any episode (hence any mean of episodes) can score under
/// `config`: 2·D_max·max(1, capture_multiplier), 2,545.6 for the paper's ×3.
pub fn max_fitness(config: &Config) -> f64 {
    2.0 * D_MAX * config.capture_multiplier.max(1.0)
}

/// Whether generation `generation` of a trial of `config` is evaluated on the fixed
/// positions: every `fixed_interval`th and the last (docs/model.md section 8). The one
/// rule the trial follows and the whole run's work count ([`crate::summary`]) counts
/// by; an interval of 0, which no checked configuration has, counts as 1.
pub fn fixed_due(config: &Config, generation: u32) -> bool {
    config.fixed_positions > 0
        && (generation % config.fixed_interval.max(1) == 0 || generation == config.generations)
}

fn in_range(what: &str, v: f64, lo: f64, hi: f64) -> Result<(), String> {
    if v.is_finite() && v >= lo && v <= hi {
        Ok(())
    } else {
        Err(format!(
            "{what} {} is outside {} to {}",
            crate::quote::number(v),
            crate::quote::number(lo),
            crate::quote::number(hi)
        ))
    }
}

/// Checks that `e` could be the result of `episodes` episodes of `config`.
pub fn check_evaluation(e: &Evaluation, episodes: usize, config: &Config) -> Result<(), String> {
    if e.episodes as usize != episodes {
        return Err(format!("it is for {} episodes, not {episodes}", e.episodes));
    }
    if e.captures > e.episodes {
        return Err(format!(
            "it has {} captures in {} episodes",
            e.captures, e.episodes
        ));
    }
    let steps = u64::from(config.steps);
    let (lo, hi) = (u64::from(e.captures), u64::from(e.captures) * steps);
    if e.capture_steps < lo || e.capture_steps > hi {
        return Err(format!(
            "its {} captures took {} steps in all, outside {lo} to {hi} ({steps} steps an episode)",
            e.captures, e.capture_steps
        ));
    }
    in_range("its fitness", e.fitness, 0.0, max_fitness(config))
}

/// Checks that `s` could be a population's statistics under `config`.
pub fn check_stats(s: &PopulationStats, config: &Config) -> Result<(), String> {
    let top = max_fitness(config);
    in_range("the mean fitness", s.mean, 0.0, top)?;
    in_range("the best fitness", s.best, 0.0, top)?;
    // A mean of values none above the best; the sum's rounding is far below 1e-9.
    if s.mean > s.best * (1.0 + 1e-9) {
        return Err(format!(
            "the mean fitness {} is above the best, {}",
            s.mean, s.best
        ));
    }
    if s.best_index >= config.population {
        return Err(format!(
            "the best individual is number {} of a population of {}",
            s.best_index, config.population
        ));
    }
    in_range("the capture rate", s.capture_rate, 0.0, 1.0)?;
    in_range(
        "the best individual's capture rate",
        s.best_capture_rate,
        0.0,
        1.0,
    )?;
    if s.best_capture_rate > 0.0 && s.capture_rate == 0.0 {
        return Err("the best individual captured, but the population did not".into());
    }
    match s.mean_steps_to_capture {
        Some(t) => {
            in_range("the mean capture step", t, 1.0, f64::from(config.steps))?;
            if s.capture_rate == 0.0 {
                return Err("it has a mean capture step but no captures".into());
            }
        }
        None if s.capture_rate > 0.0 => {
            return Err("it has captures but no mean capture step".into());
        }
        None => {}
    }
    Ok(())
}

/// Checks a trial's records under `config`: record g is for generation g, at most one
/// per generation, each one's statistics possible, and each with a fixed evaluation
/// exactly when one was due, except that the last record of a trial whose fixed
/// evaluation is still running (`open_last`) may lack its own. Messages name the
/// generation.
pub fn check_history(
    history: &[GenerationRecord],
    config: &Config,
    open_last: bool,
) -> Result<(), String> {
    if history.len() > config.generations as usize + 1 {
        return Err(format!(
            "it has {} generation records, more than the {} of its configuration",
            history.len(),
            u64::from(config.generations) + 1
        ));
    }
    for (g, r) in history.iter().enumerate() {
        if r.generation as usize != g {
            return Err(format!(
                "record {} is for generation {}, expected {g}",
                g + 1,
                r.generation
            ));
        }
        check_stats(&r.stats, config).map_err(|e| format!("generation {g}: {e}"))?;
        let due = fixed_due(config, r.generation);
        match &r.fixed {
            Some(f) if due => check_stats(f, config)
                .map_err(|e| format!("generation {g}, fixed positions: {e}"))?,
            Some(_) => {
                return Err(format!(
                    "generation {g} has a fixed evaluation, which only generations 0, {}, {}, … and the last have",
                    config.fixed_interval,
                    2 * u64::from(config.fixed_interval)
                ))
            }
            None if due && !(open_last && g + 1 == history.len()) => {
                return Err(format!("generation {g} lacks its fixed evaluation"))
            }
            None => {}
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fixed_evaluations_fall_every_interval_and_on_the_last_generation() {
        let due = |interval: u32, positions: usize| -> Vec<u32> {
            let c = Config {
                generations: 7,
                fixed_interval: interval,
                fixed_positions: positions,
                ..Config::default()
            };
            (0..=9).filter(|&g| fixed_due(&c, g)).collect()
        };
        assert_eq!(due(3, 5), [0, 3, 6, 7, 9]);
        assert_eq!(due(10, 5), [0, 7]);
        assert_eq!(due(1, 5), [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]);
        // No fixed positions, no fixed evaluation; an unchecked interval of 0 counts as 1.
        assert!(due(3, 0).is_empty());
        assert_eq!(due(0, 5), due(1, 5));
    }

    #[test]
    fn evaluations_outside_their_ranges_are_refused() {
        let c = Config::default();
        let ok = Evaluation {
            fitness: 1200.0,
            captures: 3,
            capture_steps: 150,
            episodes: 10,
        };
        assert!(check_evaluation(&ok, 10, &c).is_ok());
        assert!(check_evaluation(&ok, 11, &c).is_err());
        for bad in [
            Evaluation {
                fitness: -1e300,
                ..ok
            },
            Evaluation {
                fitness: 1.75e308,
                ..ok
            },
            Evaluation {
                fitness: 2546.0,
                ..ok
            },
            Evaluation {
                fitness: f64::NAN,
                ..ok
            },
            Evaluation { captures: 11, ..ok },
            Evaluation {
                capture_steps: 2,
                ..ok
            },
            Evaluation {
                capture_steps: 301,
                ..ok
            },
            Evaluation { captures: 0, ..ok },
        ] {
            assert!(check_evaluation(&bad, 10, &c).is_err(), "{bad:?}");
        }
        assert!((max_fitness(&c) - 6.0 * D_MAX).abs() < 1e-9);
    }

    #[test]
    fn statistics_must_agree_with_themselves() {
        let c = Config::default();
        let ok = PopulationStats {
            mean: 300.0,
            best: 900.0,
            best_index: 3,
            capture_rate: 0.2,
            best_capture_rate: 0.5,
            mean_steps_to_capture: Some(40.0),
        };
        assert!(check_stats(&ok, &c).is_ok());
        for bad in [
            PopulationStats {
                mean: 1.75e308,
                ..ok
            },
            PopulationStats { mean: 901.0, ..ok },
            PopulationStats {
                best_index: 256,
                ..ok
            },
            PopulationStats {
                capture_rate: 1.5,
                ..ok
            },
            PopulationStats {
                mean_steps_to_capture: Some(0.5),
                ..ok
            },
            PopulationStats {
                mean_steps_to_capture: None,
                ..ok
            },
            PopulationStats {
                capture_rate: 0.0,
                best_capture_rate: 0.0,
                ..ok
            },
        ] {
            assert!(check_stats(&bad, &c).is_err(), "{bad:?}");
        }
    }
}
