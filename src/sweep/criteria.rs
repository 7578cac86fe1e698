//! Each setting of an experiment sweep against the paper's Figure 5, by its text and
//! its axis (docs/model.md section 11):
//!
//! 1. the mean at generation 0 in 250–300;
//! 2. at least 60 % of the rise from generation 0 to 300 done by generation 50 (the
//!    mean rose "vigorously in the first 50 generations");
//! 3. under 3 % change from generation 170 to 300 ("did not improve significantly
//!    after the 170th");
//! 4. the final mean in 420–490;
//! 5. every trial's curve inside 250–490 (the paper's axis).
//!
//! 1–4 are read on the setting's median curve over seeds, 5 on every trial of every
//! run. A setting's distance from the paper sums each criterion's miss as a share of
//! its scale (50, 0.6, 3 %, 70 and 240), so the closest setting can be named when none
//! meets all five.

use super::plan::{Command, Plan};
use super::runs::SettingData;
use super::stats::median;
use std::fmt::Write;

/// One criterion's value, whether it is met, and by how much it misses (a share of its
/// scale; 0 when met).
#[derive(Clone, Debug, PartialEq)]
pub struct Criterion {
    pub value: String,
    pub met: bool,
    pub miss: f64,
}

fn outside(v: f64, lo: f64, hi: f64) -> f64 {
    (lo - v).max(v - hi).max(0.0)
}

/// The five criteria of one setting, or `None` when its runs lack generation 0, 50,
/// 170 or 300.
pub fn criteria(setting: &SettingData) -> Option<[Criterion; 5]> {
    let runs = &setting.runs;
    let generations = &runs.first()?.generations;
    let at = |g: u32| -> Option<f64> {
        let k = generations.iter().position(|&x| x == g)?;
        Some(median(&runs.iter().map(|r| r.mean[k]).collect::<Vec<_>>()))
    };
    let (m0, m50, m170, m300) = (at(0)?, at(50)?, at(170)?, at(300)?);
    let share = (m50 - m0) / (m300 - m0);
    let change = (m300 - m170).abs() / m170;
    let (lo, hi) = runs
        .iter()
        .flat_map(|r| r.trials.iter().flatten())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| {
            (lo.min(v), hi.max(v))
        });
    let c = |value: String, miss: f64| Criterion {
        value,
        met: miss <= 0.0,
        miss: miss.max(0.0),
    };
    Some([
        c(format!("{m0:.1}"), outside(m0, 250.0, 300.0) / 50.0),
        c(
            format!("{:.0}%", 100.0 * share),
            if share.is_finite() {
                (0.6 - share) / 0.6
            } else {
                1.0
            },
        ),
        c(
            format!("{:.1}%", 100.0 * change),
            if change < 0.03 {
                0.0
            } else {
                (change - 0.03) / 0.03 + 1e-9
            },
        ),
        c(format!("{m300:.1}"), outside(m300, 420.0, 490.0) / 70.0),
        c(
            format!("{lo:.0}–{hi:.0}"),
            (outside(lo, 250.0, 490.0) + outside(hi, 250.0, 490.0)) / 240.0,
        ),
    ])
}

/// The summary's section: a line per setting, then the best (or closest) setting.
pub fn section(plan: &Plan, settings: &[SettingData]) -> String {
    let mut s = String::from("\nAgainst the paper's Figure 5 (docs/model.md section 11): 1 gen 0 in 250–300, 2 at least 60% of the\n\
        rise 0→300 by gen 50, 3 under 3% change 170→300, 4 final in 420–490 (1–4 on the median curve), 5 every\n\
        trial's curve inside 250–490.\n");
    if plan.command != Command::Experiment || plan.generations != 300 {
        s += "  (only for an experiment of 300 generations)\n";
        return s;
    }
    let _ = writeln!(
        s,
        "{:>4}  {:<58} {:>9} {:>9} {:>9} {:>9} {:>11}  met  distance",
        "#", "setting", "1 gen 0", "2 by 50", "3 170→300", "4 final", "5 range"
    );
    let mut best: Option<(usize, usize, f64)> = None;
    for (k, set) in settings.iter().enumerate() {
        let Some(c) = criteria(set) else { continue };
        let met = c.iter().filter(|c| c.met).count();
        let distance: f64 = c.iter().map(|c| c.miss).sum();
        let mark = |c: &Criterion| format!("{}{}", c.value, if c.met { "✓" } else { "✗" });
        let _ = writeln!(
            s,
            "{k:>4}  {:<58} {:>9} {:>9} {:>9} {:>9} {:>11}  {met}/5  {distance:.3}",
            set.label(),
            mark(&c[0]),
            mark(&c[1]),
            mark(&c[2]),
            mark(&c[3]),
            mark(&c[4])
        );
        if best.is_none_or(|(_, m, d)| met > m || (met == m && distance < d)) {
            best = Some((k, met, distance));
        }
    }
    if let Some((k, met, distance)) = best {
        let verdict = if met == 5 {
            "meets all five"
        } else {
            "is the closest"
        };
        let _ = writeln!(
            s,
            "Setting #{k} ({}) {verdict}: {met}/5 met, distance {distance:.3}.",
            settings[k].label()
        );
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sweep::runs::RunData;

    fn setting(curve: &[(u32, f64)]) -> SettingData {
        let run = RunData {
            seed: 1,
            generations: curve.iter().map(|p| p.0).collect(),
            mean: curve.iter().map(|p| p.1).collect(),
            trials: vec![curve.iter().map(|p| p.1).collect()],
            final_best_rate: 0.5,
        };
        SettingData {
            index: 0,
            values: vec![],
            runs: vec![run],
        }
    }

    #[test]
    fn a_paper_like_curve_meets_all_five() {
        let c = criteria(&setting(&[
            (0, 270.0),
            (50, 400.0),
            (170, 440.0),
            (300, 450.0),
        ]))
        .unwrap();
        assert!(c.iter().all(|c| c.met), "{c:?}");
        // Today's curve: a late rise to 880.
        let c = criteria(&setting(&[
            (0, 290.0),
            (50, 420.0),
            (170, 800.0),
            (300, 880.0),
        ]))
        .unwrap();
        let met: Vec<bool> = c.iter().map(|c| c.met).collect();
        assert_eq!(met, [true, false, false, false, false]);
        assert_eq!(c[1].value, "22%");
        assert!((c[3].miss - 390.0 / 70.0).abs() < 1e-12);
        assert!(criteria(&setting(&[(0, 1.0), (10, 2.0)])).is_none());
    }
}
