//! The run file: one JSON document with a run's configuration, seed, every trial's
//! per-generation records (statistics, best chromosome, fixed evaluation) and its
//! fingerprints. The page exports and opens it; `cga experiment` writes it as `run.json`.
//!
//! An opened file is untrusted. It is parsed with serde into typed values (unknown
//! fields refused), its configuration validated, its trials and generations checked for
//! order and count, every statistic checked against what a run of its configuration
//! can give ([`bounds`](crate::cga::bounds): a fitness in 0 to 2·D_max·multiplier, a
//! rate in [0, 1], a capture step in 1 to `steps`, a fixed evaluation exactly where
//! one is due), and two things recomputed from it:
//! - each trial's **records digest** ([`records_digest`](super::records_digest)), over
//!   every bit of its records, so a statistic or best chromosome changed by hand is
//!   caught and its trial named;
//! - the **run fingerprint**, from the configuration, the seed and the trial
//!   fingerprints, the way [`Experiment::fingerprint`] makes it (docs/model.md section
//!   8). A trial fingerprint also covers the final population, which the file does not
//!   hold, so it cannot be recomputed; the records digest covers what the file holds.

use super::records_digest::records_digest;
use crate::cga::bounds::check_history;
use crate::cga::coevolution::Setup;
use crate::cga::consistency::check_records;
use crate::cga::experiment::{run_fingerprint, trial_seed, Experiment};
use crate::cga::fingerprint::hex;
use crate::cga::record::GenerationRecord;
use crate::cga::side::Role;
use crate::config::{Config, ConfigError};
use crate::quote::{quoted, shown, shown_within};
use serde::{Deserialize, Serialize};
use std::fmt;

/// The `format` value of a run file.
pub const FORMAT: &str = "predator-cga run";
/// The version this code writes and reads. Version 1 (before the records digest) is
/// refused: it cannot tell a hand-edited statistic from a recorded one.
pub const VERSION: u32 = 2;

/// A whole run, as exported.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunFile {
    pub format: String,
    pub version: u32,
    pub config: Config,
    pub seed: u64,
    /// The run fingerprint when exported, 16 hex digits.
    pub fingerprint: String,
    /// Whether every trial had finished.
    pub complete: bool,
    /// What the run evolves (docs/model.md section 10); left out for the paper's
    /// experiment, so its files read as before.
    #[serde(default, skip_serializing_if = "Setup::is_paper")]
    pub setup: Setup,
    pub trials: Vec<TrialFile>,
}

/// One trial of a run file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrialFile {
    /// 0-based.
    pub trial: u32,
    pub seed: u64,
    /// The trial's fingerprint (so far, when it had not finished).
    pub fingerprint: String,
    /// [`records_digest`] of this trial, 16 hex digits.
    pub records_digest: String,
    pub complete: bool,
    /// The records of the trial's one population (in a co-evolution: its predators').
    pub history: Vec<GenerationRecord>,
    /// In a co-evolution, the records of its prey population; left out otherwise.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub prey_history: Vec<GenerationRecord>,
    /// In a co-evolution, [`prey_records_digest`] of `prey_history`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub prey_records_digest: Option<String>,
}

/// The digest of a co-evolution trial's prey records: [`records_digest`] bound to the
/// prey's side (its fingerprint argument names it), so the two populations' records
/// cannot be swapped unnoticed.
pub fn prey_records_digest(
    config: &Config,
    seed: u64,
    fingerprint: &str,
    history: &[GenerationRecord],
) -> String {
    records_digest(config, seed, &format!("{fingerprint} prey"), history)
}

/// Why a run file cannot be opened. Trials are numbered from 1 in messages.
#[derive(Clone, Debug, PartialEq)]
pub enum RunFileError {
    NotJson {
        reason: String,
    },
    NotARun,
    Version {
        found: Option<String>,
    },
    Malformed {
        reason: String,
    },
    Config(ConfigError),
    TooManyTrials {
        found: usize,
        configured: u32,
    },
    TrialNumber {
        trial: usize,
        numbered: u32,
    },
    TrialSeed {
        trial: usize,
        seed: u64,
        run_seed: u64,
        expected: u64,
    },
    UnfinishedBeforeLast {
        trial: usize,
    },
    TooManyGenerations {
        trial: usize,
        found: usize,
        configured: usize,
    },
    Unfinished {
        trial: usize,
        found: usize,
        configured: usize,
    },
    GenerationNumber {
        trial: usize,
        record: usize,
        generation: u32,
    },
    /// Records no run of the configuration could make (a fitness, rate or step out
    /// of its range, statistics that contradict each other, a fixed evaluation where
    /// none is due or missing where one is).
    ImpossibleRecords {
        trial: usize,
        reason: String,
    },
    NotHex {
        trial: Option<usize>,
        value: String,
    },
    CompleteFlag,
    /// The prey records of a trial do not fit what the run evolves: missing in a
    /// co-evolution, present otherwise, or not one per generation of the predators'.
    PreyRecords {
        trial: usize,
    },
    RecordsChanged {
        trial: usize,
        stored: String,
        computed: String,
    },
    FingerprintChanged {
        stored: String,
        computed: String,
    },
}

impl fmt::Display for RunFileError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use RunFileError as E;
        match self {
            E::NotJson { reason } => {
                write!(f, "it is not valid JSON ({})", shown_within(reason, 200))
            }
            E::NotARun => write!(
                f,
                "it is not a predator-cga run (its \"format\" is not \"{FORMAT}\")"
            ),
            E::Version { found: Some(v) } if v == "1" => write!(
                f,
                "it is a version 1 run file, written before run files carried a digest of \
                 their records, so a change made by hand cannot be told apart; this page \
                 reads version {VERSION}: run it again from its seed and settings, and \
                 export that"
            ),
            E::Version { found: Some(v) } if v.starts_with('"') => write!(
                f,
                "its version is the text {}, not a number: this page reads version {VERSION}",
                shown(v)
            ),
            E::Version { found } => write!(
                f,
                "its version is {}, this page reads version {VERSION}",
                found.as_deref().map_or("missing".into(), shown)
            ),
            E::Malformed { reason } => write!(f, "{}", shown_within(reason, 200)),
            E::Config(e) => write!(f, "its configuration is not valid: {e}"),
            E::TooManyTrials { found, configured } => write!(
                f,
                "it has {found} trials but its configuration has {configured}"
            ),
            E::TrialNumber { trial, numbered } => {
                write!(f, "trial {trial} is numbered {}", numbered + 1)
            }
            E::TrialSeed { trial, seed, run_seed, expected } => write!(
                f,
                "trial {trial} has seed {seed}, but trial {trial} of a run with seed {run_seed} has seed {expected}"
            ),
            E::UnfinishedBeforeLast { trial } => {
                write!(f, "trial {trial} is unfinished but later trials exist")
            }
            E::TooManyGenerations { trial, found, configured } => write!(
                f,
                "trial {trial} has {found} generations, more than the {configured} configured"
            ),
            E::Unfinished { trial, found, configured } => write!(
                f,
                "trial {trial} is marked finished but has {found} of its {configured} generations"
            ),
            E::GenerationNumber { trial, record, generation } => write!(
                f,
                "trial {trial}: record {record} is for generation {generation}, expected {}",
                record - 1
            ),
            E::ImpossibleRecords { trial, reason } => write!(
                f,
                "trial {trial} holds records no run of its configuration could make: {reason}"
            ),
            E::NotHex { trial: Some(t), value } => {
                write!(f, "trial {t}: its fingerprint {} is not 16 hex digits", quoted(value))
            }
            E::NotHex { trial: None, value } => {
                write!(f, "its fingerprint {} is not 16 hex digits", quoted(value))
            }
            E::CompleteFlag => write!(f, "its \"complete\" flag does not match its trials"),
            E::RecordsChanged { trial, stored, computed } => write!(
                f,
                "the records of trial {trial} (its statistics, best chromosomes or fixed \
                 evaluations) were changed after export: they give the digest {computed}, \
                 the file says {}",
                shown(stored)
            ),
            E::PreyRecords { trial } => write!(
                f,
                "trial {trial}: its prey records do not fit what the run evolves (a co-evolution \
                 has one prey record per predator record and a prey digest, any other run none)"
            ),
            E::FingerprintChanged { stored, computed } => write!(
                f,
                "its fingerprint {stored} does not match its contents (they give {computed}): it was changed after export"
            ),
        }
    }
}

impl std::error::Error for RunFileError {}

impl From<ConfigError> for RunFileError {
    fn from(e: ConfigError) -> Self {
        RunFileError::Config(e)
    }
}

impl TrialFile {
    fn new(
        config: &Config,
        trial: u32,
        seed: u64,
        fingerprint: String,
        complete: bool,
        history: Vec<GenerationRecord>,
        prey_history: Vec<GenerationRecord>,
    ) -> TrialFile {
        let prey_records_digest = (!prey_history.is_empty())
            .then(|| prey_records_digest(config, seed, &fingerprint, &prey_history));
        TrialFile {
            trial,
            seed,
            records_digest: records_digest(config, seed, &fingerprint, &history),
            fingerprint,
            complete,
            history,
            prey_history,
            prey_records_digest,
        }
    }
}

impl RunFile {
    /// The file for `exp` as it stands.
    pub fn of(exp: &Experiment) -> RunFile {
        let config = exp.config();
        let mut trials: Vec<TrialFile> = exp
            .finished()
            .iter()
            .map(|t| {
                let fp = t.fingerprint.clone();
                let (h, q) = (t.history.clone(), t.prey_history.clone());
                TrialFile::new(config, t.trial, t.seed, fp, true, h, q)
            })
            .collect();
        if let Some(t) = exp.current() {
            let fp = hex(t.fingerprint());
            let history = t.history().to_vec();
            let prey_history = match exp.setup() {
                Setup::Coevolution => t.history_of(Role::Prey).unwrap_or_default().to_vec(),
                Setup::One(_) => Vec::new(),
            };
            trials.push(TrialFile::new(
                config,
                exp.trial_index(),
                t.seed(),
                fp,
                false,
                history,
                prey_history,
            ));
        }
        RunFile {
            format: FORMAT.to_string(),
            version: VERSION,
            config: config.clone(),
            seed: exp.seed(),
            fingerprint: hex(exp.fingerprint()),
            complete: exp.is_done(),
            setup: *exp.setup(),
            trials,
        }
    }

    /// The file's text: indented JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("a run file always serialises")
    }

    /// Parses and checks a file's text.
    pub fn parse(text: &str) -> Result<RunFile, RunFileError> {
        // Read the header first, so a different kind of JSON gets a plain answer.
        let head: serde_json::Value =
            serde_json::from_str(text).map_err(|e| RunFileError::NotJson {
                reason: e.to_string(),
            })?;
        if head.get("format").and_then(|f| f.as_str()) != Some(FORMAT) {
            return Err(RunFileError::NotARun);
        }
        let version = head.get("version");
        if version.and_then(|v| v.as_u64()) != Some(u64::from(VERSION)) {
            return Err(RunFileError::Version {
                found: version.map(|v| v.to_string()),
            });
        }
        // Parsed again from the text, so an error names its line and column.
        drop(head);
        let file: RunFile = serde_json::from_str(text).map_err(|e| RunFileError::Malformed {
            reason: e.to_string(),
        })?;
        file.check()?;
        Ok(file)
    }

    fn check(&self) -> Result<(), RunFileError> {
        use RunFileError as E;
        self.config.validate()?;
        let c = &self.config;
        let generations = c.generations as usize + 1;
        if self.trials.len() > c.trials as usize {
            return Err(E::TooManyTrials {
                found: self.trials.len(),
                configured: c.trials,
            });
        }
        for (k, t) in self.trials.iter().enumerate() {
            let trial = k + 1;
            if t.trial as usize != k {
                return Err(E::TrialNumber {
                    trial,
                    numbered: t.trial,
                });
            }
            let expected = trial_seed(self.seed, k as u32);
            if t.seed != expected {
                return Err(E::TrialSeed {
                    trial,
                    seed: t.seed,
                    run_seed: self.seed,
                    expected,
                });
            }
            if !t.complete && trial != self.trials.len() {
                return Err(E::UnfinishedBeforeLast { trial });
            }
            let found = t.history.len();
            if found > generations {
                return Err(E::TooManyGenerations {
                    trial,
                    found,
                    configured: generations,
                });
            }
            if t.complete && found != generations {
                return Err(E::Unfinished {
                    trial,
                    found,
                    configured: generations,
                });
            }
            for (g, r) in t.history.iter().enumerate() {
                if r.generation as usize != g {
                    return Err(E::GenerationNumber {
                        trial,
                        record: g + 1,
                        generation: r.generation,
                    });
                }
            }
            check_hex(&t.fingerprint, Some(trial))?;
            let computed = records_digest(c, t.seed, &t.fingerprint, &t.history);
            if computed != t.records_digest {
                return Err(E::RecordsChanged {
                    trial,
                    stored: t.records_digest.clone(),
                    computed,
                });
            }
            // The digest is no seal (anyone can recompute it), so every number is also
            // checked against what a run can give: Figure 5 and the replay list draw
            // from these records.
            check_history(&t.history, c, !t.complete)
                .and_then(|()| check_records(&t.history, c, self.first_role(), &self.setup))
                .map_err(|reason| E::ImpossibleRecords { trial, reason })?;
            self.check_prey(trial, t)?;
        }
        check_hex(&self.fingerprint, None)?;
        let complete =
            self.trials.len() == c.trials as usize && self.trials.iter().all(|t| t.complete);
        if self.complete != complete {
            return Err(E::CompleteFlag);
        }
        let computed = hex(run_fingerprint(
            &self.config,
            self.seed,
            self.trials.iter().map(|t| t.fingerprint.as_str()),
        ));
        if computed != self.fingerprint {
            return Err(E::FingerprintChanged {
                stored: self.fingerprint.clone(),
                computed,
            });
        }
        Ok(())
    }
}

/// A fingerprint's text: 16 hex digits.
fn check_hex(s: &str, trial: Option<usize>) -> Result<(), RunFileError> {
    if crate::cga::fingerprint::is_hex(s) {
        Ok(())
    } else {
        Err(RunFileError::NotHex {
            trial,
            value: s.chars().take(40).collect(),
        })
    }
}
