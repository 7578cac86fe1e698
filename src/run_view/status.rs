//! Where a run stands, in one object the page reads once per refresh.

use super::{latest_of, RunView};
use crate::cga::coevolution::Setup;
use crate::cga::record::GenerationRecord;
use crate::cga::side::Role;
use crate::summary;
use serde::Serialize;

/// Where a run stands, read by the page once per refresh: one object instead of a call
/// per number. Optional fields are absent before anything has been evaluated.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RunStatus {
    pub trials: u32,
    pub generations: u32,
    /// The trial in progress, 1-based (the last one when done).
    pub trial_number: u32,
    pub trials_started: u32,
    /// The generation being evaluated in the trial in progress, and how much of it is done (0..1).
    pub current_generation: u32,
    pub progress: f64,
    /// The latest evaluated generation and its trial (0-based), with its statistics on
    /// its own starts.
    pub latest_trial: Option<u32>,
    pub latest_generation: Option<u32>,
    pub best: Option<f64>,
    pub mean: Option<f64>,
    pub capture_rate: Option<f64>,
    pub best_capture_rate: Option<f64>,
    pub starts_per_generation: u32,
    pub fixed_positions: u32,
    /// Episodes of the whole experiment done and in all (fixed evaluations included).
    pub work_done: f64,
    pub work_total: f64,
    /// Trials finished (all of them for an opened file).
    pub trials_finished: u32,
    pub done: bool,
    pub loaded: bool,
    pub has_progress: bool,
    pub fingerprint: String,
    /// What the run evolves: a [`Mode`](crate::cga::coevolution::Mode)'s name.
    pub mode: &'static str,
    /// The fixed predator a prey run evolves against (64 digits), if it is one.
    pub against: Option<String>,
    /// In a co-evolution, the latest prey record's best and mean fitness and capture
    /// rate (the predators' are `best`, `mean` and `capture_rate`).
    pub prey_best: Option<f64>,
    pub prey_mean: Option<f64>,
    pub prey_capture_rate: Option<f64>,
    /// In a co-evolution, the capture rate of the latest prey champion (one minus its
    /// escape rate).
    pub prey_best_capture_rate: Option<f64>,
}

impl RunView {
    /// Where the run stands.
    pub fn status(&self) -> RunStatus {
        let c = self.config();
        let latest = self.latest();
        let prey_histories = match self.setup() {
            Setup::Coevolution => self.histories_of(Role::Prey),
            Setup::One(_) => Vec::new(),
        };
        let prey = latest_of(&prey_histories).map(|(_, r)| r);
        let work = self.work();
        let stat = |f: fn(&GenerationRecord) -> f64| latest.map(|(_, r)| f(r));
        let prey_stat = |f: fn(&GenerationRecord) -> f64| prey.map(f);
        RunStatus {
            trials: c.trials,
            generations: c.generations,
            trial_number: self.trial_number(),
            trials_started: self.histories().len() as u32,
            current_generation: self.current_generation(),
            progress: self.progress(),
            latest_trial: latest.map(|(k, _)| k as u32),
            latest_generation: latest.map(|(_, r)| r.generation),
            best: stat(|r| r.stats.best),
            mean: stat(|r| r.stats.mean),
            capture_rate: stat(|r| r.stats.capture_rate),
            best_capture_rate: stat(|r| r.stats.best_capture_rate),
            starts_per_generation: c.starts_per_generation as u32,
            fixed_positions: c.fixed_positions as u32,
            work_done: work.done,
            work_total: work.total,
            trials_finished: self.trials_finished(),
            done: self.is_done(),
            loaded: self.is_loaded(),
            has_progress: self.has_progress(),
            fingerprint: self.fingerprint(),
            mode: self.setup().mode().name(),
            against: self.setup().against().map(|c| c.to_string()),
            prey_best: prey_stat(|r| r.stats.best),
            prey_mean: prey_stat(|r| r.stats.mean),
            prey_capture_rate: prey_stat(|r| r.stats.capture_rate),
            prey_best_capture_rate: prey_stat(|r| r.stats.best_capture_rate),
        }
    }

    /// The episodes (the unit of [`RunStatus::work_done`]) of one trial whose generations
    /// before `generation` are complete, or of the whole trial when `done`: how a trial
    /// evolved elsewhere (a Web Worker's) counts before its state is taken in.
    pub fn trial_work(&self, generation: u32, done: bool) -> u64 {
        let config = self.config();
        if done {
            summary::trial_episodes(config)
        } else {
            summary::episodes_before(config, generation)
        }
    }
}
