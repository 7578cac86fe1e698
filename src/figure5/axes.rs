//! Figure 5's axes: the fitness axis's range, from the paper's 250 (a prey's from 0)
//! up past the data, and the values as drawn on either axis, finite whatever a damaged
//! or forged run holds.

use super::data::Figure5Data;
use crate::cga::side::Role;

/// The paper's fitness axis starts here; the chart goes lower only if the data does.
const PAPER_Y_MIN: f64 = 250.0;
/// A prey's fitness axis starts here (its fitness is never negative: docs/model.md
/// section 10, a capture at step t scores 19.26·t/100).
const PREY_Y_MIN: f64 = 0.0;

/// No fitness of any configuration comes near this (the largest possible is
/// 2·D_max·1000, about 850,000); values beyond it, which only a damaged or forged run
/// could hold, are drawn at this edge. It keeps the axis range, its span and its tick
/// computation finite for any input, where plotters would loop forever on an infinite
/// span (a value of 1.72e308 or more gives one through the headroom below).
const AXIS_LIMIT: f64 = 1e7;

/// `v` within the axis limits (0 for what is not a number, which is never drawn).
pub(super) fn on_axis(v: f64) -> f64 {
    if v.is_nan() {
        0.0
    } else {
        v.clamp(-AXIS_LIMIT, AXIS_LIMIT)
    }
}

/// A rate as drawn on the secondary axis: a percentage in 0..=100.
pub(super) fn percent(rate: f64) -> f64 {
    if rate.is_nan() {
        0.0
    } else {
        100.0 * rate.clamp(0.0, 1.0)
    }
}

/// The fitness axis range: from 250 (a prey's: from 0; or lower, to a multiple of 50)
/// up past the largest value with a little headroom, at least 100 units tall; finite
/// and within ±[`AXIS_LIMIT`] (plus headroom) whatever the data.
pub(super) fn fitness_range(data: &Figure5Data) -> (f64, f64) {
    let floor = match data.role {
        Role::Predator => PAPER_Y_MIN,
        Role::Prey => PREY_Y_MIN,
    };
    let values = data
        .trials
        .iter()
        .flatten()
        .chain(&data.generation_best)
        .chain(&data.generation_mean)
        .copied()
        .chain(data.band_values())
        .map(|p| p.1)
        .filter(|v| v.is_finite())
        .map(on_axis);
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
        (lo.min(v), hi.max(v))
    });
    if !lo.is_finite() {
        return (floor, floor + 250.0);
    }
    let lo = floor.min((lo / 50.0).floor() * 50.0);
    let hi = ((hi + 0.05 * (hi - lo).max(1.0)) / 50.0).ceil() * 50.0;
    (lo, hi.max(lo + 100.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Figure5Data {
        Figure5Data {
            generations: 300,
            trials: vec![vec![(0, 270.0), (300, 470.0)], vec![(0, 280.0)]],
            generation_best: (0..=300).map(|g| (g, 400.0 + f64::from(g))).collect(),
            ..Figure5Data::default()
        }
    }

    #[test]
    fn range_starts_at_250_and_fits_captures() {
        let mut d = sample();
        assert_eq!(fitness_range(&d), (250.0, 750.0));
        d.generation_best.push((300, 1230.0));
        let (lo, hi) = fitness_range(&d);
        assert_eq!(lo, 250.0);
        assert!(hi >= 1230.0);
        d.trials[0][0].1 = 180.0;
        assert_eq!(fitness_range(&d).0, 150.0);
    }

    #[test]
    fn a_prey_axis_starts_at_zero() {
        let d = Figure5Data {
            trials: vec![vec![(0, 20.0), (10, 220.0)]],
            ..Figure5Data::default()
        }
        .of_role(Role::Prey);
        assert_eq!(fitness_range(&d).0, 0.0);
        assert_eq!(fitness_range(&Figure5Data::default()), (250.0, 500.0));
    }

    #[test]
    fn values_are_drawn_within_the_axes() {
        assert_eq!(on_axis(f64::NAN), 0.0);
        assert_eq!(on_axis(f64::INFINITY), AXIS_LIMIT);
        assert_eq!(on_axis(-1e300), -AXIS_LIMIT);
        assert_eq!(on_axis(431.5), 431.5);
        assert_eq!(percent(0.25), 25.0);
        assert_eq!(percent(1.5), 100.0);
        assert_eq!(percent(f64::NAN), 0.0);
    }
}
