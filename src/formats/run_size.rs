//! One bound on a run's size, the same everywhere: a run the page or `cga` may start is
//! one whose run file, written in full, is at most [`MAX_RUN_FILE_BYTES`], the most the
//! page opens. The bound is computed from the configuration and what the run evolves:
//! its trials × (generations + 1) records (two per generation in a co-evolution), each
//! counted at the most bytes a record of that kind can take in the file (every number
//! as long as JSON can write it, a fixed evaluation where one is due), so it holds for
//! any run of those settings, and a run over it is refused at its start
//! ([`start_run`], the one way the page and `cga` start a run) and where parameters are
//! read ([`Params::validate`](super::Params::validate)), naming the limit.

use super::records_digest::records_digest;
use super::run_file::{RunFile, TrialFile, FORMAT, VERSION};
use crate::cga::bounds::fixed_due;
use crate::cga::coevolution::Setup;
use crate::cga::experiment::Experiment;
use crate::cga::record::{GenerationRecord, PopulationStats};
use crate::config::{Config, ConfigError};
use crate::Chromosome;

/// The most bytes a run file may have: the page refuses larger files before reading
/// them, and no run may be started whose file could be larger.
pub const MAX_RUN_FILE_BYTES: u64 = 50 * 1024 * 1024;

/// The longest text JSON writes an f64 as (`2.2250738585072014e-308`).
const LONGEST_F64: f64 = 2.225_073_858_507_201_4e-308;

fn widest_stats(config: &Config) -> PopulationStats {
    PopulationStats {
        mean: LONGEST_F64,
        best: LONGEST_F64,
        best_index: config.population.saturating_sub(1).max(1_000),
        capture_rate: LONGEST_F64,
        best_capture_rate: LONGEST_F64,
        mean_steps_to_capture: Some(LONGEST_F64),
    }
}

fn widest_record(config: &Config, setup: &Setup, fixed: bool) -> GenerationRecord {
    let c = Chromosome::parse(&"7".repeat(64)).expect("64 octal digits");
    GenerationRecord {
        generation: config.generations,
        stats: widest_stats(config),
        best_chromosome: c,
        fixed: fixed.then(|| widest_stats(config)),
        fixed_best: (fixed && !setup.is_paper()).then_some(c),
    }
}

/// The bytes of a file of `trials` trials of `records` records each.
fn file_bytes(config: &Config, setup: &Setup, trials: usize, records: &[GenerationRecord]) -> u64 {
    let coevolution = *setup == Setup::Coevolution;
    let trial = |k: usize| TrialFile {
        trial: k as u32,
        seed: u64::MAX,
        fingerprint: "f".repeat(16),
        records_digest: records_digest(config, 0, "", &[]),
        complete: true,
        history: records.to_vec(),
        prey_history: if coevolution {
            records.to_vec()
        } else {
            Vec::new()
        },
        prey_records_digest: coevolution.then(|| "f".repeat(16)),
    };
    let file = RunFile {
        format: FORMAT.to_string(),
        version: VERSION,
        config: config.clone(),
        seed: u64::MAX,
        fingerprint: "f".repeat(16),
        complete: true,
        setup: *setup,
        trials: (0..trials).map(trial).collect(),
    };
    file.to_json().len() as u64
}

/// The most bytes the run file of a whole run of `config` evolving `setup` can take.
pub fn max_run_file_bytes(config: &Config, setup: &Setup) -> u64 {
    let generations = u64::from(config.generations) + 1;
    let fixed = (0..=config.generations)
        .filter(|&g| fixed_due(config, g))
        .count() as u64;
    let plain = widest_record(config, setup, false);
    let with_fixed = widest_record(config, setup, true);
    // What one more record (its separator included) and one more trial add.
    let one = file_bytes(config, setup, 1, std::slice::from_ref(&plain));
    let per_plain = file_bytes(config, setup, 1, &[plain.clone(), plain.clone()]) - one;
    let per_fixed = file_bytes(config, setup, 1, &[plain.clone(), with_fixed]) - one;
    let per_trial = file_bytes(config, setup, 2, std::slice::from_ref(&plain)) - one;
    let sides = if *setup == Setup::Coevolution { 2 } else { 1 };
    let per_trial_records = sides * ((generations - fixed) * per_plain + fixed * per_fixed);
    let trials = u64::from(config.trials);
    // The first trial's one record is in `one`; each record may take its widest.
    one + trials.saturating_sub(1) * per_trial + trials * per_trial_records
}

/// Checks that a whole run of `config` evolving `setup` makes a run file the page opens:
/// at most [`MAX_RUN_FILE_BYTES`]. The message names trials × generations, the size and
/// the limit, and how many generations per trial these settings allow.
pub fn check_run_size(config: &Config, setup: &Setup) -> Result<(), ConfigError> {
    let bytes = max_run_file_bytes(config, setup);
    if bytes <= MAX_RUN_FILE_BYTES {
        return Ok(());
    }
    let mut fewer = config.clone();
    let (mut lo, mut hi) = (0u32, config.generations);
    while lo < hi {
        let mid = lo + (hi - lo).div_ceil(2);
        fewer.generations = mid;
        if max_run_file_bytes(&fewer, setup) <= MAX_RUN_FILE_BYTES {
            lo = mid;
        } else {
            hi = mid - 1;
        }
    }
    let sides = if *setup == Setup::Coevolution {
        " × 2 populations"
    } else {
        ""
    };
    Err(ConfigError::new(
        "trials × generations",
        format!(
            "{} trials × {} generations{sides} make a run file of up to {:.1} MB, more than the \
             limit of {} MB ({MAX_RUN_FILE_BYTES} bytes) a run file may be; with {} trials at \
             most {lo} generations fit",
            config.trials,
            config.generations,
            bytes as f64 / 1e6,
            MAX_RUN_FILE_BYTES / (1024 * 1024),
            config.trials,
        ),
    ))
}

/// A new run of `config` evolving `setup` from `seed`, if its run file will fit
/// ([`check_run_size`]): how the page and `cga` start every run.
pub fn start_run(config: Config, seed: u64, setup: Setup) -> Result<Experiment, ConfigError> {
    // The experiment validates the configuration first, so the bound is computed only
    // for values in their ranges.
    let experiment = Experiment::with_setup(config, seed, setup)?;
    check_run_size(experiment.config(), &setup)?;
    Ok(experiment)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::formats::Params;

    fn tiny() -> Config {
        Config {
            population: 4,
            starts_per_generation: 1,
            fixed_positions: 1,
            fixed_interval: 1,
            steps: 5,
            trials: 2,
            generations: 3,
            ..Config::default()
        }
    }

    #[test]
    fn the_bound_holds_for_a_real_run_file() {
        for setup in [Setup::default(), Setup::Coevolution] {
            let c = tiny();
            let mut exp = Experiment::with_setup(c.clone(), 7, setup).unwrap();
            while !exp.is_done() {
                exp.step_generation();
            }
            let real = RunFile::of(&exp).to_json().len() as u64;
            let bound = max_run_file_bytes(&c, &setup);
            assert!(real <= bound, "{setup:?}: {real} > {bound}");
            // Not far above it either: numbers are at most 23 characters, these short.
            assert!(bound < 3 * real, "{setup:?}: {bound} vs {real}");
        }
    }

    #[test]
    fn runs_over_the_bound_are_refused_with_the_limit() {
        let paper = Config::default();
        assert!(check_run_size(&paper, &Setup::default()).is_ok());
        assert!(check_run_size(&paper, &Setup::Coevolution).is_ok());
        let big = Config {
            trials: 1_000,
            generations: 100_000,
            ..Config::default()
        };
        let e = check_run_size(&big, &Setup::default()).unwrap_err();
        assert_eq!(e.field, "trials × generations");
        assert!(e.to_string().contains("limit of 50 MB"), "{e}");
        // Parameters read from a link, the form or `--set` hold the paper's kind of run to
        // the bound; a co-evolution's two records a generation are checked when it starts.
        let params = |config: Config| Params { config, seed: 1 };
        assert!(big.validate().is_ok(), "each value is in its range");
        let e = params(big.clone()).validate().unwrap_err();
        assert!(e.to_string().contains("limit of 50 MB"), "{e}");
        assert!(start_run(big, 1, Setup::default()).is_err());
        let between = (1..=20)
            .map(|k| Config {
                trials: 1,
                generations: k * 5_000,
                ..Config::default()
            })
            .find(|c| {
                params(c.clone()).validate().is_ok()
                    && check_run_size(c, &Setup::Coevolution).is_err()
            })
            .expect("a run that fits alone but not co-evolving");
        let e = start_run(between.clone(), 1, Setup::Coevolution).unwrap_err();
        assert!(e.to_string().contains("× 2 populations"), "{e}");
        assert!(start_run(between, 1, Setup::default()).is_ok());
    }
}
