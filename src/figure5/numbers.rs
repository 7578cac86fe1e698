//! The numbers Figure 5 draws, for the page's text alternative and its table: per panel
//! (one population's), every trial's fixed-position evaluations and their mean over
//! trials, each with the rate the panel draws (a predator's capture rate, a prey's
//! escape rate). The same series the chart draws, so the table and the lines agree.

use super::data::Figure5Data;
use super::style::rate_name;
use crate::cga::over_trials::mean_over_trials;
use serde::Serialize;

/// One point of Figure 5: a fixed-position evaluation.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct FixedPoint {
    pub generation: u32,
    pub mean: f64,
    pub capture_rate: f64,
    /// The rate the panel draws: the capture rate for predators, the escape rate for prey.
    pub rate: f64,
}

/// The numbers of one panel: one population's.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PanelNumbers {
    /// `predator` or `prey`.
    pub role: &'static str,
    /// What `rate` is: `capture rate` or `escape rate`.
    pub rate_name: &'static str,
    /// Per trial, its fixed-position evaluations.
    pub trials: Vec<Vec<FixedPoint>>,
    /// Their mean, where every trial has one (the thick line).
    pub mean: Vec<FixedPoint>,
}

/// The numbers Figure 5 draws: `{ generations, panels: [{ role, rate_name, trials:
/// [[{ generation, mean, capture_rate, rate }]], mean: [...] }] }`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Figure5Numbers {
    pub generations: u32,
    /// One per panel, in the panels' order (a co-evolution's predators, then its prey).
    pub panels: Vec<PanelNumbers>,
}

impl Figure5Numbers {
    /// The numbers of `panels`, a run of `generations` generations.
    pub fn of(generations: u32, panels: &[Figure5Data]) -> Self {
        let panels = panels
            .iter()
            .map(|data| PanelNumbers {
                role: data.role.name(),
                rate_name: rate_name(data.role).0,
                trials: data
                    .trials
                    .iter()
                    .zip(&data.capture_rate)
                    .map(|(m, r)| points(data, m, r))
                    .collect(),
                mean: points(
                    data,
                    &mean_over_trials(&data.trials),
                    &mean_over_trials(&data.capture_rate),
                ),
            })
            .collect();
        Figure5Numbers {
            generations,
            panels,
        }
    }
}

/// The points of one series of means and its capture rates, generation by generation.
fn points(data: &Figure5Data, means: &[(u32, f64)], rates: &[(u32, f64)]) -> Vec<FixedPoint> {
    means
        .iter()
        .zip(rates)
        .map(|(&(generation, mean), &(_, capture_rate))| FixedPoint {
            generation,
            mean,
            capture_rate,
            rate: data.shown_rate(capture_rate),
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cga::side::Role;

    #[test]
    fn a_panel_lists_each_trial_and_their_mean_with_the_rate_it_draws() {
        let predators = Figure5Data {
            generations: 10,
            trials: vec![vec![(0, 300.0), (10, 500.0)], vec![(0, 400.0)]],
            capture_rate: vec![vec![(0, 0.25), (10, 0.5)], vec![(0, 0.25)]],
            ..Figure5Data::default()
        };
        let prey = predators.clone().of_role(Role::Prey);
        let n = Figure5Numbers::of(10, &[predators, prey]);
        assert_eq!(n.generations, 10);
        let [p, q] = &n.panels[..] else {
            panic!("two panels: {n:?}")
        };
        assert_eq!((p.role, p.rate_name), ("predator", "capture rate"));
        assert_eq!((q.role, q.rate_name), ("prey", "escape rate"));
        assert_eq!(p.trials.len(), 2);
        assert_eq!(p.trials[0][1].generation, 10);
        assert_eq!(p.trials[0][1].rate, 0.5);
        // The mean only where both trials have a point: generation 0.
        let mean = FixedPoint {
            generation: 0,
            mean: 350.0,
            capture_rate: 0.25,
            rate: 0.25,
        };
        assert_eq!(p.mean, [mean]);
        // A prey's rate is the escape rate, 1 − the capture rate.
        assert_eq!(q.trials[0][1].rate, 0.5);
        assert_eq!(q.trials[1][0].rate, 0.75);
        assert_eq!(q.mean[0].rate, 0.75);
    }
}
