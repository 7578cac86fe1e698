//! The exported run: one JSON file with the configuration, the seed, every trial's
//! per-generation statistics and best chromosome, and the fingerprints; and the same
//! statistics as CSV.
//!
//! An imported file is untrusted: it is parsed with serde into typed values (unknown
//! fields refused), its configuration validated, its trials and generations checked
//! for order and count, and its run fingerprint recomputed from the configuration,
//! the seed and the trial fingerprints the same way [`Experiment::fingerprint`] does,
//! so a file edited by hand is told apart from one the app wrote.

use crate::cga::experiment::{run_fingerprint, trial_seed, Experiment};
use crate::cga::fingerprint::hex;
use crate::cga::record::GenerationRecord;
use crate::config::{Config, ConfigError};
use serde::{Deserialize, Serialize};
use std::fmt::Write;

/// The `format` value of a run file.
pub const FORMAT: &str = "predator-cga run";
/// The version this code writes and reads.
pub const VERSION: u32 = 1;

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
    pub complete: bool,
    pub history: Vec<GenerationRecord>,
}

impl RunFile {
    /// The file for `exp` as it stands.
    pub fn of(exp: &Experiment) -> RunFile {
        let mut trials: Vec<TrialFile> = exp
            .finished()
            .iter()
            .map(|t| TrialFile {
                trial: t.trial,
                seed: t.seed,
                fingerprint: t.fingerprint.clone(),
                complete: true,
                history: t.history.clone(),
            })
            .collect();
        if let Some(t) = exp.current() {
            trials.push(TrialFile {
                trial: exp.trial_index(),
                seed: t.seed(),
                fingerprint: hex(t.fingerprint()),
                complete: false,
                history: t.history().to_vec(),
            });
        }
        RunFile {
            format: FORMAT.to_string(),
            version: VERSION,
            config: exp.config().clone(),
            seed: exp.seed(),
            fingerprint: hex(exp.fingerprint()),
            complete: exp.is_done(),
            trials,
        }
    }

    /// Parses and checks a file's text.
    pub fn parse(text: &str) -> Result<RunFile, ConfigError> {
        let bad = |m: String| ConfigError::new("run file", m);
        // Read the header first, so a different kind of JSON gets a plain answer.
        let head: serde_json::Value =
            serde_json::from_str(text).map_err(|e| bad(format!("it is not valid JSON ({e})")))?;
        if head.get("format").and_then(|f| f.as_str()) != Some(FORMAT) {
            return Err(bad(format!(
                "it is not a predator-cga run (its \"format\" is not \"{FORMAT}\")"
            )));
        }
        if head.get("version").and_then(|v| v.as_u64()) != Some(u64::from(VERSION)) {
            return Err(bad(format!(
                "its version is {}, this page reads version {VERSION}",
                head.get("version")
                    .map_or("missing".to_string(), |v| v.to_string())
            )));
        }
        // Parsed again from the text, so an error names its line and column.
        drop(head);
        let file: RunFile = serde_json::from_str(text).map_err(|e| bad(e.to_string()))?;
        file.check()?;
        Ok(file)
    }

    fn check(&self) -> Result<(), ConfigError> {
        let bad = |m: String| ConfigError::new("run file", m);
        self.config.validate()?;
        let c = &self.config;
        if self.trials.len() > c.trials as usize {
            return Err(bad(format!(
                "it has {} trials but its configuration has {}",
                self.trials.len(),
                c.trials
            )));
        }
        for (k, t) in self.trials.iter().enumerate() {
            let n = k + 1;
            if t.trial as usize != k {
                return Err(bad(format!("trial {n} is numbered {}", t.trial + 1)));
            }
            if t.seed != trial_seed(self.seed, k as u32) {
                return Err(bad(format!(
                    "trial {n} has seed {}, but trial {n} of a run with seed {} has seed {}",
                    t.seed,
                    self.seed,
                    trial_seed(self.seed, k as u32)
                )));
            }
            let last = k + 1 == self.trials.len();
            if !t.complete && !last {
                return Err(bad(format!(
                    "trial {n} is unfinished but later trials exist"
                )));
            }
            if t.history.len() > c.generations as usize + 1 {
                return Err(bad(format!(
                    "trial {n} has {} generations, more than the {} configured",
                    t.history.len(),
                    c.generations as usize + 1
                )));
            }
            if t.complete && t.history.len() != c.generations as usize + 1 {
                return Err(bad(format!(
                    "trial {n} is marked finished but has {} of its {} generations",
                    t.history.len(),
                    c.generations as usize + 1
                )));
            }
            for (g, r) in t.history.iter().enumerate() {
                if r.generation as usize != g {
                    return Err(bad(format!(
                        "trial {n}: record {} is for generation {}, expected {g}",
                        g + 1,
                        r.generation
                    )));
                }
                let s = &r.stats;
                let finite = [s.mean, s.best, s.capture_rate, s.best_capture_rate]
                    .iter()
                    .all(|v| v.is_finite());
                if !finite || s.best_index >= c.population {
                    return Err(bad(format!(
                        "trial {n}, generation {g}: its statistics are not possible"
                    )));
                }
            }
            check_hex(&t.fingerprint).map_err(|m| bad(format!("trial {n}: {m}")))?;
        }
        check_hex(&self.fingerprint).map_err(bad)?;
        let complete =
            self.trials.len() == c.trials as usize && self.trials.iter().all(|t| t.complete);
        if self.complete != complete {
            return Err(bad(
                "its \"complete\" flag does not match its trials".to_string()
            ));
        }
        let expected = self.expected_fingerprint();
        if expected != self.fingerprint {
            return Err(bad(format!(
                "its fingerprint {} does not match its contents (they give {expected}): it was changed after export",
                self.fingerprint
            )));
        }
        Ok(())
    }

    /// The run fingerprint from the configuration, the seed and the trial fingerprints.
    fn expected_fingerprint(&self) -> String {
        hex(run_fingerprint(
            &self.config,
            self.seed,
            self.trials.iter().map(|t| t.fingerprint.as_str()),
        ))
    }

    /// The statistics as CSV, one row per trial and generation.
    pub fn csv(&self) -> String {
        let mut out = String::from(
            "trial,seed,generation,best,mean,capture_rate,best_capture_rate,mean_steps_to_capture,\
             fixed_mean,fixed_best,fixed_capture_rate,fixed_best_capture_rate,best_chromosome\n",
        );
        let opt = |v: Option<f64>| v.map_or(String::new(), |v| v.to_string());
        for t in &self.trials {
            for r in &t.history {
                let s = &r.stats;
                let f = r.fixed.as_ref();
                // Writing to a String cannot fail.
                let _ = writeln!(
                    out,
                    "{},{},{},{},{},{},{},{},{},{},{},{},{}",
                    t.trial + 1,
                    t.seed,
                    r.generation,
                    s.best,
                    s.mean,
                    s.capture_rate,
                    s.best_capture_rate,
                    opt(s.mean_steps_to_capture),
                    opt(f.map(|f| f.mean)),
                    opt(f.map(|f| f.best)),
                    opt(f.map(|f| f.capture_rate)),
                    opt(f.map(|f| f.best_capture_rate)),
                    r.best_chromosome,
                );
            }
        }
        out
    }
}

fn check_hex(s: &str) -> Result<(), String> {
    if s.len() == 16
        && s.bytes()
            .all(|b| b.is_ascii_digit() || (b'a'..=b'f').contains(&b))
    {
        Ok(())
    } else {
        Err(format!("its fingerprint '{s}' is not 16 hex digits"))
    }
}
