//! The mean over trials (the paper's section 5 and Figure 5: "averaged over five
//! trials"): the one rule by which the run's summary, the `cga` command's report and
//! Figure 5's thick lines average the trials' fixed evaluations.
//!
//! A mean is taken at each generation every trial has reached, so a trial still in
//! progress shortens the mean instead of making it jump, and the trials are summed in
//! trial order, so every caller gets the same bits.

use crate::cga::record::{GenerationRecord, PopulationStats};

/// One value of each fixed evaluation of `history`: `(generation, value(stats))`, in
/// generation order.
pub fn fixed_series(
    history: &[GenerationRecord],
    value: impl Fn(&PopulationStats) -> f64,
) -> Vec<(u32, f64)> {
    history
        .iter()
        .filter_map(|r| r.fixed.as_ref().map(|s| (r.generation, value(s))))
        .collect()
}

/// The mean over trials of one value of the fixed evaluations of `histories` (one per
/// trial): [`mean_over_trials`] of their [`fixed_series`].
pub fn fixed_mean(
    histories: &[&[GenerationRecord]],
    value: impl Fn(&PopulationStats) -> f64 + Copy,
) -> Vec<(u32, f64)> {
    let series: Vec<_> = histories.iter().map(|h| fixed_series(h, value)).collect();
    mean_over_trials(&series)
}

/// The mean over `series` (one per trial, each `(generation, value)` in generation
/// order) at each generation of the first that every series has.
///
/// One pass with a cursor per series finds each generation's points: linear in the
/// points, where a search per point was quadratic (2 trials of 30,001 points took 0.6 s
/// a draw of Figure 5). A series out of order gives a shorter mean, never a slow one.
pub fn mean_over_trials(series: &[Vec<(u32, f64)>]) -> Vec<(u32, f64)> {
    mean_over_trials_reading(series, &mut 0)
}

/// [`mean_over_trials`], counting in `reads` the points it looks at: at most two reads
/// a point.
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
    fn the_mean_stops_where_a_trial_stops() {
        let s = vec![vec![(0, 1.0), (10, 3.0)], vec![(0, 3.0)]];
        assert_eq!(mean_over_trials(&s), vec![(0, 2.0)]);
        assert!(mean_over_trials(&[]).is_empty());
        // A generation one trial skipped is left out; the others still count.
        let s = vec![
            vec![(0, 1.0), (10, 3.0), (20, 5.0)],
            vec![(0, 3.0), (20, 7.0)],
        ];
        assert_eq!(mean_over_trials(&s), vec![(0, 2.0), (20, 6.0)]);
    }

    /// Two trials of 30,001 points each: the points read grow linearly with the points
    /// (the quadratic search read about 450 million here, 0.6 s a draw in release).
    #[test]
    fn the_mean_is_linear_in_the_points() {
        let trial = |k: f64| (0..=30_000u32).map(|g| (g, k + f64::from(g))).collect();
        let s: Vec<Vec<(u32, f64)>> = vec![trial(0.0), trial(2.0)];
        let mut reads = 0;
        let mean = mean_over_trials_reading(&s, &mut reads);
        assert!(reads <= 3 * 2 * 30_001, "{reads} reads");
        assert_eq!(mean, mean_over_trials(&s));
        assert_eq!(mean.len(), 30_001);
        assert_eq!(mean[30_000], (30_000, 30_001.0));
    }

    #[test]
    fn a_fixed_mean_averages_only_the_fixed_evaluations() {
        let stats = |mean: f64| PopulationStats {
            mean,
            best: mean,
            best_index: 0,
            capture_rate: mean / 1000.0,
            best_capture_rate: 0.0,
            mean_steps_to_capture: None,
        };
        let record = |g: u32, fixed: Option<f64>| GenerationRecord {
            generation: g,
            stats: stats(1.0),
            best_chromosome: crate::cga::chromosome::Chromosome::uniform(0),
            fixed: fixed.map(stats),
            fixed_best: None,
        };
        let a = [
            record(0, Some(300.0)),
            record(1, None),
            record(2, Some(500.0)),
        ];
        let b = [record(0, Some(100.0)), record(1, None)];
        assert_eq!(fixed_mean(&[&a, &b], |s| s.mean), [(0, 200.0)]);
        assert_eq!(fixed_mean(&[&a], |s| s.capture_rate), [(0, 0.3), (2, 0.5)]);
    }
}
