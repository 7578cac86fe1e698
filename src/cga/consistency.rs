//! What a trial's records must agree on beyond each number's range
//! ([`bounds`](super::bounds) checks those): the statistics of one evaluation agree
//! with each other and with the side that was scored, and the records with what the run
//! evolves. A run file's digest can be recomputed by anyone, so an opened file is also
//! checked this way (`src/formats/run_file.rs`); no run of the configuration can make
//! records that fail here (docs/model.md sections 7, 8 and 11):
//! - a rate is a count over the episodes: the best individual's over `episodes`, the
//!   population's over `population × episodes`, and a mean capture step is a whole
//!   number of steps over the captures;
//! - the population's mean is at least the best over `population` (no fitness is
//!   below 0) and at most the best;
//! - a fitness is a mean of episode scores, each at most what an episode with or
//!   without a capture can score on its side: a predator's `2 · multiplier · D_max`
//!   with a capture and `capture_score` without (twice that for the literal fitness); a
//!   prey's `D_max − capture_score` (the capture distance) when caught and `D_max` when
//!   it escapes, and an escape scores at least the capture distance;
//! - `fixed_best` is recorded exactly where a fixed evaluation is, in every run but the
//!   paper's, which never records it.

use crate::cga::coevolution::Setup;
use crate::cga::record::{GenerationRecord, PopulationStats};
use crate::cga::side::Role;
use crate::config::{Config, FitnessVariant, D_MAX};
use crate::quote::number;

/// Relative slack for sums of floats (far above their rounding, far below any real
/// difference).
const SLACK: f64 = 1e-9;

/// Whether `x · n` is a whole number (a rate over `n` episodes).
fn whole(x: f64, n: f64) -> bool {
    let k = x * n;
    (k - k.round()).abs() <= 1e-6 * n.max(1.0)
}

/// What one episode can score on `role`'s side: (with a capture, without one).
fn episode_tops(config: &Config, role: Role) -> (f64, f64) {
    match role {
        Role::Predator => {
            let escape = match config.fitness {
                FitnessVariant::Paper => config.capture_score,
                FitnessVariant::Literal => 2.0 * config.capture_score,
            };
            (2.0 * config.capture_multiplier * D_MAX, escape)
        }
        Role::Prey => (D_MAX - config.capture_score, D_MAX),
    }
}

/// Checks that `s` can be the statistics of `config.population` individuals scored on
/// `role`'s side over `episodes` episodes each.
pub fn check_consistent(
    s: &PopulationStats,
    config: &Config,
    role: Role,
    episodes: usize,
) -> Result<(), String> {
    let one = episodes as f64;
    let all = one * config.population as f64;
    if !whole(s.best_capture_rate, one) {
        return Err(format!(
            "the best individual's capture rate {} is no count of captures over its {episodes} episodes",
            number(s.best_capture_rate)
        ));
    }
    if !whole(s.capture_rate, all) {
        return Err(format!(
            "the capture rate {} is no count of captures over the population's {all} episodes",
            number(s.capture_rate)
        ));
    }
    if let Some(t) = s.mean_steps_to_capture {
        if !whole(t, (s.capture_rate * all).round()) {
            return Err(format!(
                "the mean capture step {} is no whole number of steps over {} captures",
                number(t),
                (s.capture_rate * all).round()
            ));
        }
    }
    if s.mean * (config.population as f64) < s.best * (1.0 - SLACK) - SLACK {
        return Err(format!(
            "the mean fitness {} is below the best, {}, over the {} individuals",
            number(s.mean),
            number(s.best),
            config.population
        ));
    }
    let (caught, free) = episode_tops(config, role);
    let top = |rate: f64| (rate * caught + (1.0 - rate) * free) * (1.0 + SLACK) + SLACK;
    let side = match role {
        Role::Predator => "a predator",
        Role::Prey => "a prey",
    };
    for (what, fitness, rate) in [
        ("best", s.best, s.best_capture_rate),
        ("mean", s.mean, s.capture_rate),
    ] {
        if fitness > top(rate) {
            return Err(format!(
                "the {what} fitness {} is more than {side} can score with a capture rate of {} (at most {})",
                number(fitness),
                number(rate),
                number(top(rate))
            ));
        }
    }
    if role == Role::Prey {
        let least = (1.0 - s.capture_rate) * caught * (1.0 - SLACK) - SLACK;
        if s.mean < least {
            return Err(format!(
                "the mean fitness {} is less than a prey escaping {} of its episodes scores (at least {})",
                number(s.mean),
                number(1.0 - s.capture_rate),
                number(least)
            ));
        }
    }
    Ok(())
}

/// Checks a trial's records of `role`'s population in a run evolving `setup` (after
/// [`check_history`](super::bounds::check_history)): each generation's statistics
/// consistent, and `fixed_best` where the setup records it. Messages name the
/// generation.
pub fn check_records(
    history: &[GenerationRecord],
    config: &Config,
    role: Role,
    setup: &Setup,
) -> Result<(), String> {
    for r in history {
        let g = r.generation;
        check_consistent(&r.stats, config, role, config.starts_per_generation)
            .map_err(|e| format!("generation {g}: {e}"))?;
        if let Some(f) = &r.fixed {
            check_consistent(f, config, role, config.fixed_positions)
                .map_err(|e| format!("generation {g}, fixed positions: {e}"))?;
        }
        if setup.is_paper() && r.fixed_best.is_some() {
            return Err(format!(
                "generation {g} records a fixed_best, which only runs evolving prey or \
                 co-evolving record: the file says it is the paper's experiment"
            ));
        }
        if !setup.is_paper() && r.fixed.is_some() != r.fixed_best.is_some() {
            return Err(format!(
                "generation {g} has a fixed evaluation without its fixed_best, which runs \
                 evolving prey or co-evolving record: the file says it is one"
            ));
        }
    }
    Ok(())
}
