//! The paper's Figure 5: the population's mean fitness on the 100 fixed start
//! positions against the generation, each trial thin and the mean over trials thick.
//!
//! Beyond the paper (docs/model.md section 11) a population of prey is drawn the same
//! way, its dashed line the rate at which it escapes; a co-evolution draws both
//! populations, each in a panel of its own ([`draw_panels`]), because the prey's
//! fitness has a scale of its own (at most 424, any escape above any capture) and
//! sharing an axis with the predator's (up to about 1,230 a capture) would flatten it.
//!
//! The paper plots only fitness (rising from about 260–290 to about 430 in the first
//! ~50 generations, then slowly). Under its ×3 capture reward a population that
//! captures often scores well above the paper's level (docs/model.md section 9), so
//! this chart also shows the fixed-position capture rate on a secondary axis (0–100 %,
//! dashed), which is the plain number behind the fitness. The fitness axis starts at
//! 250 like the paper's, or lower when the data does, and extends to fit the data.
//!
//! [`draw`] works on any plotters backend: the CLI draws into an SVG file, the browser
//! onto a canvas. It needs no font files: the SVG backend writes `<text>` elements and
//! the canvas draws text itself, while plotters' built-in estimate lays the labels out.
//! The legend is a strip of its own below the chart, sized from those estimates with a
//! margin, so it covers no line at any width.
//!
//! This module holds what the figure shows ([`Figure5Data`]); `chart` draws it and
//! `legend` lays out and draws its legend.

mod bands;
mod chart;
mod legend;

pub use bands::Band;
pub use chart::{draw, draw_panels};

use crate::cga::coevolution::Setup;
use crate::cga::record::{GenerationRecord, PopulationStats};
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

impl Figure5Data {
    /// The fixed-evaluation series of each trial's history (the records whose `fixed`
    /// is set); the per-generation series are left empty.
    pub fn from_records(generations: u32, histories: &[&[GenerationRecord]]) -> Self {
        let fixed = |h: &[GenerationRecord], f: fn(&PopulationStats) -> f64| {
            h.iter()
                .filter_map(|r| r.fixed.as_ref().map(|s| (r.generation, f(s))))
                .collect::<Vec<_>>()
        };
        Figure5Data {
            generations,
            trials: histories.iter().map(|h| fixed(h, |s| s.mean)).collect(),
            capture_rate: histories
                .iter()
                .map(|h| fixed(h, |s| s.capture_rate))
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

    /// The mean over trials at each generation that every trial has reached, so a
    /// trial still in progress shortens the mean instead of making it jump.
    ///
    /// Series are in generation order, so one pass with a cursor per series finds
    /// each generation's points: linear in the points, where a search per point was
    /// quadratic (2 trials of 30,001 points took 0.6 s a draw). A series out of order
    /// gives a shorter mean, never a slow one.
    pub fn mean_over_trials(series: &[Vec<(u32, f64)>]) -> Vec<(u32, f64)> {
        mean_over_trials_reading(series, &mut 0)
    }
}

/// [`Figure5Data::mean_over_trials`], counting in `reads` the points it looks at: one
/// pass with a cursor per series, so at most two reads a point (where a search per
/// generation read a number quadratic in the points).
fn mean_over_trials_reading(series: &[Vec<(u32, f64)>], reads: &mut usize) -> Vec<(u32, f64)> {
    let Some(first) = series.first() else {
        return Vec::new();
    };
    let mut cursors = vec![0usize; series.len()];
    let mut out = Vec::with_capacity(first.len());
    let mut read = |s: &[(u32, f64)], c: usize| {
        *reads += 1;
        s.get(c).copied()
    };
    for &(g, _) in first {
        let mut sum = 0.0;
        let mut everywhere = true;
        for (s, c) in series.iter().zip(cursors.iter_mut()) {
            while read(s, *c).is_some_and(|p| p.0 < g) {
                *c += 1;
            }
            match read(s, *c) {
                Some(p) if p.0 == g => sum += p.1,
                _ => everywhere = false,
            }
        }
        if everywhere {
            out.push((g, sum / series.len() as f64));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mean_over_trials_stops_where_a_trial_stops() {
        let s = vec![vec![(0, 1.0), (10, 3.0)], vec![(0, 3.0)]];
        assert_eq!(Figure5Data::mean_over_trials(&s), vec![(0, 2.0)]);
        assert!(Figure5Data::mean_over_trials(&[]).is_empty());
        // A generation one trial skipped is left out; the others still count.
        let s = vec![
            vec![(0, 1.0), (10, 3.0), (20, 5.0)],
            vec![(0, 3.0), (20, 7.0)],
        ];
        assert_eq!(Figure5Data::mean_over_trials(&s), vec![(0, 2.0), (20, 6.0)]);
    }

    /// Two trials of 30,001 points each: the points read grow linearly with the points
    /// (the quadratic search read about 450 million here, 0.6 s a draw in release).
    #[test]
    fn mean_over_trials_is_linear_in_the_points() {
        let trial = |k: f64| (0..=30_000u32).map(|g| (g, k + f64::from(g))).collect();
        let s: Vec<Vec<(u32, f64)>> = vec![trial(0.0), trial(2.0)];
        let mut reads = 0;
        let mean = mean_over_trials_reading(&s, &mut reads);
        assert!(reads <= 3 * 2 * 30_001, "{reads} reads");
        assert_eq!(mean, Figure5Data::mean_over_trials(&s));
        assert_eq!(mean.len(), 30_001);
        assert_eq!(mean[30_000], (30_000, 30_001.0));
    }
}
