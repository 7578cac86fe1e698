//! An experiment's saved state ([`ExperimentState`]): its configuration, seed and
//! setup, its finished trials' records and the trial in progress, which reads back
//! only if it could have come from a run of that configuration (every trial's number,
//! seed, records and fingerprint checked, the trial in progress at its place).

use super::{trial_seed, Experiment, TrialRecord};
use crate::cga::bounds;
use crate::cga::coevolution::Setup;
use crate::cga::trial::{Trial, TrialState};
use crate::config::{Config, ConfigError};
use serde::{Deserialize, Serialize};

/// The saveable state of an [`Experiment`].
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct ExperimentState {
    pub config: Config,
    pub seed: u64,
    /// What every trial evolves; left out where it is the paper's experiment.
    #[serde(default, skip_serializing_if = "Setup::is_paper")]
    pub setup: Setup,
    pub finished: Vec<TrialRecord>,
    pub current: Option<TrialState>,
}

impl Experiment {
    /// The experiment's state, to save and resume.
    pub fn state(&self) -> ExperimentState {
        ExperimentState {
            config: self.config.clone(),
            seed: self.seed,
            setup: self.setup,
            finished: self.finished.clone(),
            current: self.current.as_ref().map(|t| t.state().clone()),
        }
    }

    /// The experiment saved as `s`, checked: an error names what could not come from a
    /// run of its configuration.
    pub fn from_state(s: ExperimentState) -> Result<Self, ConfigError> {
        s.config.validate()?;
        let current = s.current.map(Trial::from_state).transpose()?;
        let bad = |what: &str| Err(ConfigError::new("saved run", what.to_string()));
        if let Some(t) = &current {
            if t.config() != &s.config {
                return bad("the trial's configuration differs from the run's");
            }
            // A finished trial is moved to `finished` at once, so one in progress that
            // says it is done would never move again.
            if t.is_done() {
                return bad("its trial in progress says it is done, but a finished trial is never left in progress");
            }
            if t.setup() != &s.setup {
                return Err(ConfigError::new(
                    "saved run",
                    "the trial evolves something other than the run does",
                ));
            }
        }
        let done = s.finished.len() as u64;
        match &current {
            Some(_) if done >= u64::from(s.config.trials) => {
                return bad("it has a trial in progress after all its trials finished")
            }
            None if done != u64::from(s.config.trials) => {
                return bad("it has no trial in progress, but not all its trials finished")
            }
            Some(t) if t.seed() != trial_seed(s.seed, done as u32) => {
                return bad("the trial in progress does not have the seed its position gives")
            }
            _ => {}
        }
        for (k, t) in s.finished.iter().enumerate() {
            if u64::from(t.trial) != k as u64 || t.seed != trial_seed(s.seed, k as u32) {
                return bad("a finished trial's number or seed does not match its position");
            }
            let message = |what: String| {
                ConfigError::new("saved run", format!("finished trial {}: {what}", k + 1))
            };
            if t.history.len() != s.config.generations as usize + 1 {
                return Err(message(format!(
                    "it has {} generation records, not the {} of a finished trial",
                    t.history.len(),
                    u64::from(s.config.generations) + 1
                )));
            }
            bounds::check_history(&t.history, &s.config, false).map_err(message)?;
            if !crate::cga::fingerprint::is_hex(&t.fingerprint) {
                return Err(message("its fingerprint is not 16 hex digits".into()));
            }
        }
        let coevolving = s.setup == Setup::Coevolution;
        if s.finished
            .iter()
            .any(|t| t.prey_history.is_empty() == coevolving)
        {
            return bad("a finished trial's records do not match what the run evolves");
        }
        Ok(Experiment {
            config: s.config,
            seed: s.seed,
            setup: s.setup,
            finished: s.finished,
            current,
            issued: None,
            prefix: std::sync::OnceLock::new(),
        })
    }
}
