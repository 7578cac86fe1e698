//! `cga sweep report`: every finished run of a plan read back, and `DIR/report/`
//! written from them (docs/sweeps.md):
//!
//! - `bands.csv`: per setting and fixed-evaluation generation, the median over seeds of
//!   the Figure 5 mean (a run's population mean on the fixed positions, averaged over
//!   its trials) with a bootstrap 95 % band ([`stats::median_bands`]);
//! - `bands.json`: the same, as the page's Open run file… reads it ([`Bands`]);
//! - `bands.svg`: Figure 5 with one band per setting, drawn by [`crate::figure5`];
//! - `tests.csv`: pairwise two-sided Mann–Whitney U tests between settings on the final
//!   generation's fitness and best capture rate (a prey's: escape rate), with
//!   Vargha–Delaney A and Holm's adjustment;
//! - `summary.txt`: the same in words, and each setting against the paper's Figure 5
//!   ([`super::criteria`]'s five criteria, for an experiment of 300 generations).
//!
//! Runs are read in the plan's order and nothing reads a wall time, so the same runs give
//! the same bytes whatever order they finished in, on whatever machines.

use super::bands::{Bands, SettingBands, KIND};
use super::plan::Plan;
use super::runs::{read_runs, RunData, SettingData};
use super::stats::{self, BOOTSTRAP_RESAMPLES, BOOTSTRAP_SEED};
use crate::figure5;
use plotters::prelude::{IntoDrawingArea, SVGBackend};
use std::fmt::Write;
use std::path::Path;

/// The report: the runs found and missing, and the files' bytes by name.
pub struct Report {
    pub found: u64,
    /// `(index, why)` of each run not finished.
    pub missing: Vec<(u64, String)>,
    pub files: Vec<(&'static str, Vec<u8>)>,
}

/// A CSV field: as it is, or quoted when it holds a comma or a quote.
fn field(text: &str) -> String {
    if text.contains([',', '"', '\n']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_string()
    }
}

/// Builds the report of `plan`'s runs in `out`.
pub fn build(plan: &Plan, out: &Path) -> Result<Report, String> {
    let (settings, missing) = read_runs(plan, out)?;
    let found = settings.iter().map(|s| s.runs.len() as u64).sum();
    if found == 0 {
        return Err(format!(
            "no run of the plan has finished in {}",
            out.join("runs").display()
        ));
    }
    let bands = bands_of(plan, &settings);
    let mut svg = String::new();
    {
        let rows = bands.settings.len().div_ceil(2) as u32;
        let backend = SVGBackend::with_string(&mut svg, (900, 560 + 18 * rows));
        figure5::draw(&backend.into_drawing_area(), &bands.figure5())?;
    }
    let tests = tests_csv(plan, &settings);
    let summary = summary(plan, &settings, &missing, &tests.1);
    Ok(Report {
        found,
        missing,
        files: vec![
            ("bands.csv", bands_csv(plan, &bands).into_bytes()),
            ("bands.json", bands.to_json().into_bytes()),
            ("bands.svg", (svg + "\n").into_bytes()),
            ("tests.csv", tests.0.into_bytes()),
            ("summary.txt", summary.into_bytes()),
        ],
    })
}

fn bands_of(plan: &Plan, settings: &[SettingData]) -> Bands {
    Bands {
        kind: KIND.into(),
        command: plan.command.name().into(),
        generations: plan.generations,
        statistic: format!(
            "median over seeds of the population mean on the fixed positions (averaged over a run's \
             trials), bootstrap 95% percentile band ({BOOTSTRAP_RESAMPLES} resamples, seed {BOOTSTRAP_SEED:#x})"
        ),
        settings: settings
            .iter()
            .filter(|s| !s.runs.is_empty())
            .map(|s| {
                let rows: Vec<Vec<f64>> = s.runs.iter().map(|r| r.mean.clone()).collect();
                let generations = &s.runs[0].generations;
                SettingBands {
                    label: s.label(),
                    values: s.values.iter().map(|(n, v)| [n.clone(), v.clone()]).collect(),
                    seeds: s.runs.iter().map(|r| r.seed).collect(),
                    points: generations
                        .iter()
                        .zip(stats::median_bands(&rows))
                        .map(|(&g, (m, lo, hi))| (g, m, lo, hi))
                        .collect(),
                }
            })
            .collect(),
    }
}

fn bands_csv(plan: &Plan, bands: &Bands) -> String {
    let names: Vec<String> = plan.vary.iter().map(|(n, _)| field(n)).collect();
    let mut out = String::from("setting,");
    for n in &names {
        out += n;
        out += ",";
    }
    out += "generation,seeds,median,low_95,high_95\n";
    for (k, s) in bands.settings.iter().enumerate() {
        let values: String = s.values.iter().map(|[_, v]| field(v) + ",").collect();
        for &(g, m, lo, hi) in &s.points {
            let _ = writeln!(out, "{k},{values}{g},{},{m},{lo},{hi}", s.seeds.len());
        }
    }
    out
}

/// One test of the report.
pub struct Test {
    pub measure: String,
    pub a: usize,
    pub b: usize,
    pub median_a: f64,
    pub median_b: f64,
    pub test: stats::MannWhitney,
    pub p_holm: f64,
}

/// tests.csv, and its tests for the summary.
fn tests_csv(plan: &Plan, settings: &[SettingData]) -> (String, Vec<Test>) {
    let rate = format!("final_best_{}", plan.command.rate());
    let of = |f: fn(&RunData) -> f64| -> Vec<Vec<f64>> {
        settings
            .iter()
            .map(|s| s.runs.iter().map(f).collect())
            .collect()
    };
    let measures = [
        ("final_fitness".to_string(), of(RunData::final_fitness)),
        (rate, of(|r| r.final_best_rate)),
    ];
    let mut tests = Vec::new();
    for (name, values) in &measures {
        for a in 0..settings.len() {
            for b in a + 1..settings.len() {
                let (x, y) = (&values[a], &values[b]);
                if let Some(test) = stats::mann_whitney(x, y) {
                    tests.push(Test {
                        measure: name.clone(),
                        a,
                        b,
                        median_a: stats::median(x),
                        median_b: stats::median(y),
                        test,
                        p_holm: 1.0,
                    });
                }
            }
        }
    }
    let adjusted = stats::holm(&tests.iter().map(|t| t.test.p).collect::<Vec<_>>());
    for (t, p) in tests.iter_mut().zip(adjusted) {
        t.p_holm = p;
    }
    let mut out = String::from(
        "measure,setting_a,setting_b,label_a,label_b,seeds_a,seeds_b,median_a,median_b,u,p,p_holm,vargha_delaney_a,method\n",
    );
    for t in &tests {
        let (sa, sb) = (&settings[t.a], &settings[t.b]);
        let _ = writeln!(
            out,
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            t.measure,
            t.a,
            t.b,
            field(&sa.label()),
            field(&sb.label()),
            sa.runs.len(),
            sb.runs.len(),
            t.median_a,
            t.median_b,
            t.test.u,
            t.test.p,
            t.p_holm,
            t.test.a,
            if t.test.exact { "exact" } else { "normal" }
        );
    }
    (out, tests)
}

fn summary(
    plan: &Plan,
    settings: &[SettingData],
    missing: &[(u64, String)],
    tests: &[Test],
) -> String {
    let mut s = String::new();
    let found: usize = settings.iter().map(|s| s.runs.len()).sum();
    let _ = writeln!(
        s,
        "Sweep of cga {}: {} settings × {} seeds = {} runs, {} trial(s) × {} generations each; {found} finished, {} missing.",
        plan.command.name(),
        plan.setting_count(),
        plan.seeds.len(),
        plan.run_count(),
        plan.trials,
        plan.generations,
        missing.len()
    );
    for (index, why) in missing.iter().take(20) {
        let _ = writeln!(s, "  missing run {index}: {why}");
    }
    if missing.len() > 20 {
        let _ = writeln!(s, "  … and {} more", missing.len() - 20);
    }
    let rate = plan.command.rate().replace('_', " ");
    let _ = writeln!(
        s,
        "\nPer setting: the median over seeds of the Figure 5 mean (population mean fitness on the fixed positions)\n\
         with its bootstrap 95% band ({BOOTSTRAP_RESAMPLES} resamples, seed {BOOTSTRAP_SEED:#x}), and of the best individual's {rate}.\n"
    );
    let _ = writeln!(
        s,
        "{:>4}  {:<58} {:>5}  {:>8}  {:>26}  {:>9}",
        "#", "setting", "seeds", "gen 0", "final [95% band]", "best rate"
    );
    for (k, set) in settings.iter().enumerate() {
        if set.runs.is_empty() {
            let _ = writeln!(s, "{k:>4}  {:<58} {:>5}", set.label(), 0);
            continue;
        }
        let rows: Vec<Vec<f64>> = set.runs.iter().map(|r| r.mean.clone()).collect();
        let b = stats::median_bands(&rows);
        let (first, last) = (b[0], b[b.len() - 1]);
        let best = stats::median(
            &set.runs
                .iter()
                .map(|r| r.final_best_rate)
                .collect::<Vec<_>>(),
        );
        let band = format!("{:.1} [{:.1}, {:.1}]", last.0, last.1, last.2);
        let _ = writeln!(
            s,
            "{k:>4}  {:<58} {:>5}  {:>8.1}  {band:>26}  {:>8.1}%",
            set.label(),
            set.runs.len(),
            first.0,
            100.0 * best
        );
    }
    let significant: Vec<&Test> = tests.iter().filter(|t| t.p_holm < 0.05).collect();
    let _ = writeln!(
        s,
        "\nMann–Whitney U (two-sided) between every two settings on the final generation: {} tests, {} with p < 0.05\n\
         after Holm's adjustment (tests.csv has them all, with Vargha–Delaney A: 0.5 no effect, ≥ 0.71 or ≤ 0.29 large).",
        tests.len(),
        significant.len()
    );
    for t in significant.iter().take(40) {
        let _ = writeln!(
            s,
            "  {}: #{} vs #{}: medians {:.3} vs {:.3}, U = {}, p = {:.2e} (Holm {:.2e}), A = {:.2}",
            t.measure, t.a, t.b, t.median_a, t.median_b, t.test.u, t.test.p, t.p_holm, t.test.a
        );
    }
    if significant.len() > 40 {
        let _ = writeln!(s, "  … and {} more", significant.len() - 40);
    }
    s += &super::criteria::section(plan, settings);
    s
}
