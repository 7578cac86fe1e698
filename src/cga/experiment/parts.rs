//! An experiment saved in parts, so that saving it as it runs costs the same at its
//! last trial as at its first: its [`ExperimentSpec`] (written once), its records
//! appended as they settle ([`RecordsPart`], one per trial a save reaches), and the
//! trial in progress without them ([`CurrentPart`], whose size does not grow:
//! populations, results, starts, the generator, at most one record per population).
//!
//! A [`SaveMark`] says how much a store holds; [`Experiment::save_delta`] gives what
//! a save adds to it, and [`Experiment::from_parts`] reads the parts back into the same
//! experiment, checked as [`Experiment::from_state`] checks a whole saved state, and
//! with every part in its place (no records missing, none twice, none of another trial).
//!
//! A record is appended only once it can no longer change: a population's last record
//! waits for its generation's fixed evaluation (docs/model.md section 8), so the trial
//! in progress keeps it in its own part until the next one is recorded.

use super::{trial_seed, Experiment, ExperimentSpec, ExperimentState, TrialRecord};
use crate::cga::record::GenerationRecord;
use crate::cga::trial::TrialState;
use crate::config::ConfigError;
use serde::{Deserialize, Serialize};

/// How much of a run a store holds: every trial before `trial` whole, and of trial
/// `trial` (0-based) the first `records[p]` records of each population. The default
/// mark holds nothing.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct SaveMark {
    pub trial: u32,
    pub records: Vec<u32>,
}

/// One trial's records appended by a save: each population's from record `first[p]`
/// on, and the trial's fingerprint (16 hex digits) when they are its last.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RecordsPart {
    pub trial: u32,
    pub first: Vec<u32>,
    pub records: Vec<Vec<GenerationRecord>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fingerprint: Option<String>,
}

/// The trial in progress (0-based `trial`) without its first `first[p]` records of
/// each population, which are in the records parts.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct CurrentPart {
    pub trial: u32,
    pub first: Vec<u32>,
    pub state: TrialState,
}

/// What a save adds to a store at some mark: the records since, the trial in progress
/// (which replaces the stored one; None when every trial has finished), and the mark
/// the store is at afterwards.
#[derive(Clone, Debug)]
pub struct SaveDelta {
    pub records: Vec<RecordsPart>,
    pub current: Option<CurrentPart>,
    pub mark: SaveMark,
}

fn refused(what: impl Into<String>) -> ConfigError {
    ConfigError::new("saved run", what.into())
}

impl Experiment {
    /// The mark of a store that holds this experiment as it is.
    pub fn save_mark(&self) -> SaveMark {
        match &self.current {
            Some(t) => SaveMark {
                trial: self.trial_index(),
                records: settled(t.state()),
            },
            None => SaveMark {
                trial: self.config.trials,
                records: Vec::new(),
            },
        }
    }

    /// What a save adds to a store at `since` (a mark this experiment has passed: one
    /// it gave before); a mark it has not reached is refused.
    pub fn save_delta(&self, since: &SaveMark) -> Result<SaveDelta, ConfigError> {
        let populations = self.setup.roles().len();
        let k0 = since.trial as usize;
        let ahead = || {
            refused(format!(
                "the store is at trial {}, records {:?}, which this run has not reached",
                since.trial + 1,
                since.records
            ))
        };
        if k0 > self.finished.len() || since.records.len() > populations {
            return Err(ahead());
        }
        // Where each population's records of trial k begin in this save.
        let first = |k: usize| -> Vec<usize> {
            (0..populations)
                .map(|p| match k == k0 {
                    true => since.records.get(p).map_or(0, |&n| n as usize),
                    false => 0,
                })
                .collect()
        };
        let mut records = Vec::new();
        for (k, t) in self.finished.iter().enumerate().skip(k0) {
            let histories = [&t.history, &t.prey_history];
            let from = first(k);
            if from.iter().zip(histories).any(|(&f, h)| f > h.len()) {
                return Err(ahead());
            }
            records.push(RecordsPart {
                trial: k as u32,
                first: from.iter().map(|&f| f as u32).collect(),
                records: from
                    .iter()
                    .zip(histories)
                    .map(|(&f, h)| h[f..].to_vec())
                    .collect(),
                fingerprint: Some(t.fingerprint.clone()),
            });
        }
        let Some(trial) = &self.current else {
            return Ok(SaveDelta {
                records,
                current: None,
                mark: self.save_mark(),
            });
        };
        let k = self.finished.len();
        let state = trial.state();
        let (from, to) = (first(k), settled(state));
        if from.iter().zip(&to).any(|(&f, &t)| f > t as usize) {
            return Err(ahead());
        }
        if from.iter().zip(&to).any(|(&f, &t)| f < t as usize) {
            records.push(RecordsPart {
                trial: k as u32,
                first: from.iter().map(|&f| f as u32).collect(),
                records: state
                    .records()
                    .zip(from.iter().zip(&to))
                    .map(|(h, (&f, &t))| h[f..t as usize].to_vec())
                    .collect(),
                fingerprint: None,
            });
        }
        let before: Vec<usize> = to.iter().map(|&t| t as usize).collect();
        Ok(SaveDelta {
            records,
            current: Some(CurrentPart {
                trial: k as u32,
                first: to.clone(),
                state: state.without_records(&before),
            }),
            mark: SaveMark {
                trial: k as u32,
                records: to,
            },
        })
    }

    /// The experiment of `spec` saved in parts: `records` in the order they were
    /// appended, then the trial in progress (None once every trial has finished).
    /// Parts out of place, and anything [`Experiment::from_state`] refuses, are refused
    /// with a message that names them.
    pub fn from_parts(
        spec: ExperimentSpec,
        records: Vec<RecordsPart>,
        current: Option<CurrentPart>,
    ) -> Result<Self, ConfigError> {
        let populations = spec.setup.roles().len();
        let mut finished: Vec<TrialRecord> = Vec::new();
        let mut open: Vec<Vec<GenerationRecord>> = vec![Vec::new(); populations];
        for part in records {
            let k = finished.len();
            if part.trial as usize != k {
                return Err(refused(format!(
                    "records of trial {} come where trial {}'s are due",
                    u64::from(part.trial) + 1,
                    k + 1
                )));
            }
            if part.records.len() != part.first.len() {
                return Err(refused(format!(
                    "records of trial {} have {} beginnings for {} populations",
                    k + 1,
                    part.first.len(),
                    part.records.len()
                )));
            }
            check_follows(k, &part.first, &open)?;
            for (have, new) in open.iter_mut().zip(part.records) {
                have.extend(new);
            }
            if let Some(fingerprint) = part.fingerprint {
                let mut histories =
                    std::mem::replace(&mut open, vec![Vec::new(); populations]).into_iter();
                finished.push(TrialRecord {
                    trial: k as u32,
                    seed: trial_seed(spec.seed, k as u32),
                    history: histories.next().unwrap_or_default(),
                    prey_history: histories.next().unwrap_or_default(),
                    fingerprint,
                });
            }
        }
        let current = match current {
            Some(c) => {
                if c.trial as usize != finished.len() {
                    return Err(refused(format!(
                        "its trial in progress is trial {}, but {} trials have finished",
                        u64::from(c.trial) + 1,
                        finished.len()
                    )));
                }
                check_follows(finished.len(), &c.first, &open)?;
                Some(c.state.with_records_before(open))
            }
            None if open.iter().any(|h| !h.is_empty()) => {
                return Err(refused(format!(
                    "trial {} has records but is neither finished nor in progress",
                    finished.len() + 1
                )))
            }
            None => None,
        };
        Experiment::from_state(ExperimentState {
            config: spec.config,
            seed: spec.seed,
            setup: spec.setup,
            finished,
            current,
        })
    }
}

/// The records of each population of `state` that can no longer change: all but the
/// last, which waits for its generation's fixed evaluation.
fn settled(state: &TrialState) -> Vec<u32> {
    state
        .records()
        .map(|h| h.len().saturating_sub(1) as u32)
        .collect()
}

/// Refuses records of trial `k` (0-based) that do not begin right after those `open`
/// holds already.
fn check_follows(
    k: usize,
    first: &[u32],
    open: &[Vec<GenerationRecord>],
) -> Result<(), ConfigError> {
    if first.len() != open.len() {
        return Err(refused(format!(
            "the records of trial {} are for {} populations, the run has {}",
            k + 1,
            first.len(),
            open.len()
        )));
    }
    for (p, (&f, have)) in first.iter().zip(open).enumerate() {
        if f as usize != have.len() {
            return Err(refused(format!(
                "records of trial {} (population {}) begin at record {f}, but {} are saved before them",
                k + 1,
                p + 1,
                have.len()
            )));
        }
    }
    Ok(())
}
