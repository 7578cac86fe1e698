//! What Figure 5 shows ([`Figure5Data`]): per trial, the population's mean fitness and
//! capture rate on the fixed positions; the per-generation series of the trial in
//! progress; whose population it is. Built from a run's records, a panel per population.

use crate::cga::coevolution::Setup;
use crate::cga::over_trials::fixed_series;
use crate::cga::record::GenerationRecord;
use crate::cga::side::Role;

/// What Figure 5 shows. Each series is `(generation, value)` in generation order.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Figure5Data {
    /// The x axis runs from 0 to this.
    pub generations: u32,
    /// Per trial: the population mean on the fixed positions.
    pub trials: Vec<Vec<(u32, f64)>>,
    /// Per trial: the population's capture rate on the fixed positions, 0..1.
    pub capture_rate: Vec<Vec<(u32, f64)>>,
    /// The best fitness of each generation of the current trial on its own starts
    /// (what selection saw); drawn faint, may be empty.
    pub generation_best: Vec<(u32, f64)>,
    /// The mean fitness of each generation of the current trial on its own starts;
    /// drawn faint, may be empty.
    pub generation_mean: Vec<(u32, f64)>,
    /// Whose population it is: a predator's rate is its capture rate, a prey's the
    /// rate at which it escapes (`1 − capture_rate`); the prey's fitness axis starts at 0.
    pub role: Role,
    /// A sweep's bands, one per setting (`cga sweep report`'s bands.svg); may be empty.
    pub bands: Vec<Band>,
}

/// One setting's band: `(generation, median, low, high)` in generation order.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Band {
    /// The setting's parameters, e.g. "prey_hazard=30 start_min_sep=100".
    pub label: String,
    pub points: Vec<(u32, f64, f64, f64)>,
}

impl Figure5Data {
    /// Every value the bands draw, for the fitness axis's range.
    pub(super) fn band_values(&self) -> impl Iterator<Item = (u32, f64)> + '_ {
        self.bands
            .iter()
            .flat_map(|b| &b.points)
            .flat_map(|&(g, m, lo, hi)| [(g, m), (g, lo), (g, hi)])
    }

    /// The fixed-evaluation series of each trial's history (the records whose `fixed`
    /// is set); the per-generation series are left empty.
    pub fn from_records(generations: u32, histories: &[&[GenerationRecord]]) -> Self {
        Figure5Data {
            generations,
            trials: histories
                .iter()
                .map(|h| fixed_series(h, |s| s.mean))
                .collect(),
            capture_rate: histories
                .iter()
                .map(|h| fixed_series(h, |s| s.capture_rate))
                .collect(),
            generation_best: Vec::new(),
            generation_mean: Vec::new(),
            role: Role::Predator,
            bands: Vec::new(),
        }
    }

    /// Figure 5's panels for a run of `setup`, one per population in its order (a
    /// co-evolution's predators, then its prey): `histories(role)` gives that
    /// population's records, trial by trial; with `latest` (a trial's index) the
    /// per-generation series of that trial are added.
    pub fn panels<'a>(
        setup: &Setup,
        generations: u32,
        histories: impl Fn(Role) -> Vec<&'a [GenerationRecord]>,
        latest: Option<usize>,
    ) -> Vec<Figure5Data> {
        setup
            .roles()
            .iter()
            .map(|&role| {
                let h = histories(role);
                let current = latest.and_then(|k| h.get(k).copied()).unwrap_or(&[]);
                Figure5Data::from_records(generations, &h)
                    .of_role(role)
                    .with_generation_series(current)
            })
            .collect()
    }

    /// The same data as the population of `role`'s.
    pub fn of_role(mut self, role: Role) -> Self {
        self.role = role;
        self
    }

    /// The rate the chart draws for a capture rate: the capture rate itself for
    /// predators, the escape rate for prey.
    pub fn shown_rate(&self, capture_rate: f64) -> f64 {
        match self.role {
            Role::Predator => capture_rate,
            Role::Prey => 1.0 - capture_rate,
        }
    }

    /// Adds the per-generation best and mean of `history` (typically the trial in
    /// progress), as selection saw them.
    pub fn with_generation_series(mut self, history: &[GenerationRecord]) -> Self {
        self.generation_best = history
            .iter()
            .map(|r| (r.generation, r.stats.best))
            .collect();
        self.generation_mean = history
            .iter()
            .map(|r| (r.generation, r.stats.mean))
            .collect();
        self
    }
}
