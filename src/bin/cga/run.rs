//! `cga experiment`: the paper's section 5 experiment, written to a directory.
//!
//! The trials run one generation at a time, or side by side on `--threads` threads
//! ([`run_to_end`]). The two CSV files are written as generations (on more threads:
//! trials, in order) finish, so an interrupted run keeps what it did;
//! `figure5.svg` and `run.json` are written at the end.
//! `run.json` is the page's run file ([`RunFile`]): the configuration, the seeds, every
//! generation's statistics and best chromosome, and the fingerprints; it opens in the page.
//! Trial k (from 0) uses seed `seed + k`, as the core's [`Experiment`] does.

use crate::csv::PopulationCsv;
use crate::driver::run_to_end;
use crate::error::CliError;
use plotters::prelude::{IntoDrawingArea, SVGBackend};
use predator_cga::cga::coevolution::Setup;
use predator_cga::cga::experiment::{trial_seed, TrialRecord};
use predator_cga::cga::fingerprint::hex;
use predator_cga::cga::over_trials::fixed_mean;
use predator_cga::cga::record::GenerationRecord;
use predator_cga::cga::side::Role;
use predator_cga::figure5::{self, Figure5Data};
use predator_cga::formats::run_size::start_run;
use predator_cga::formats::RunFile;
use predator_cga::{Config, Experiment};
use serde_json::{json, Value};
use std::path::Path;

/// The generations the summary reports when they were evaluated: the paper's
/// milestones (start, end of the steep rise, the plateau, the end), plus the last.
const MILESTONES: [u32; 4] = [0, 50, 170, 300];

/// One fixed-evaluation generation averaged over the trials that reached it.
pub struct FixedSummary {
    pub generation: u32,
    pub mean: f64,
    pub capture_rate: f64,
    pub best_capture_rate: f64,
    pub trials: usize,
}

/// The fixed evaluations of one population per trial (`histories`), averaged over
/// trials ([`fixed_mean`]), at every generation all trials have.
pub fn fixed_summary(histories: &[&[GenerationRecord]]) -> Vec<FixedSummary> {
    let mean = fixed_mean(histories, |s| s.mean);
    let capture_rate = fixed_mean(histories, |s| s.capture_rate);
    let best_capture_rate = fixed_mean(histories, |s| s.best_capture_rate);
    mean.iter()
        .zip(&capture_rate)
        .zip(&best_capture_rate)
        .map(
            |((&(generation, mean), &(_, capture_rate)), &(_, best_capture_rate))| FixedSummary {
                generation,
                mean,
                capture_rate,
                best_capture_rate,
                trials: histories.len(),
            },
        )
        .collect()
}

/// Runs the experiment and writes `out/{fixed.csv,generations.csv,figure5.svg,run.json}`;
/// returns the summary for standard output.
pub fn experiment(
    config: Config,
    seed: u64,
    out: &Path,
    threads: usize,
) -> Result<String, CliError> {
    let mut exp = start_run(config.clone(), seed, Setup::default())?;
    let Finished {
        elapsed,
        fingerprint,
        summary,
    } = run_one_population(&mut exp, Role::Predator, out, threads)?;
    // The page's run file, so the run opens in the page (Open run file…).
    let run_path = out.join("run.json");
    let text = RunFile::of(&exp).to_json();
    std::fs::write(&run_path, text + "\n").map_err(|e| CliError::write(&run_path, e))?;

    Ok(report(&config, seed, &fingerprint, &summary, out, elapsed))
}

/// What [`run_one_population`] reports of a finished run.
pub struct Finished {
    pub elapsed: std::time::Duration,
    /// The run's fingerprint, 16 hex digits.
    pub fingerprint: String,
    /// The fixed evaluations averaged over the trials.
    pub summary: Vec<FixedSummary>,
}

/// Runs `exp`, whose one population is `role`'s, to its end: generations.csv and
/// fixed.csv in `out` grow as generations finish, figure5.svg is drawn at the end.
pub fn run_one_population(
    exp: &mut Experiment,
    role: Role,
    out: &Path,
    threads: usize,
) -> Result<Finished, CliError> {
    create_dir(out)?;
    // Opening the files first fails fast on an unwritable directory, not after a run.
    let mut files = PopulationCsv::create(
        role,
        out.join("generations.csv"),
        Some(out.join("fixed.csv")),
    )?;
    let elapsed = run_to_end(exp, threads, |exp| files.catch_up(exp), progress_message)?;
    files.flush()?;
    let histories: Vec<&[GenerationRecord]> = exp
        .finished()
        .iter()
        .map(|t| t.history.as_slice())
        .collect();
    draw_figure5(&out.join("figure5.svg"), exp)?;
    Ok(Finished {
        elapsed,
        fingerprint: hex(exp.fingerprint()),
        summary: fixed_summary(&histories),
    })
}

/// Creates the output directory (and its parents) if missing.
pub fn create_dir(out: &Path) -> Result<(), CliError> {
    std::fs::create_dir_all(out)
        .map_err(|e| CliError::io(format!("cannot create {}: {e}", out.display())))
}

/// Draws Figure 5 of `exp`'s finished trials into an SVG file, as the page draws it:
/// a panel per population (a co-evolution's predators above its prey), 560 px tall each.
pub fn draw_figure5(path: &Path, exp: &Experiment) -> Result<(), CliError> {
    let setup = exp.setup();
    let panels = Figure5Data::panels(
        setup,
        exp.config().generations,
        |role| {
            exp.finished()
                .iter()
                .filter_map(|t| t.history_of(setup, role))
                .collect()
        },
        None,
    );
    let height = 560 * panels.len().max(1) as u32;
    let root = SVGBackend::new(path, (900, height)).into_drawing_area();
    figure5::draw_panels(&root, &panels)
        .map_err(|e| CliError::io(format!("{}: {e}", path.display())))
}

/// A run.json: the program, `seed`, `fingerprint` and `config`, and the fields of
/// `rest` (an object).
pub fn run_json(seed: u64, fingerprint: &str, config: &Config, rest: Value) -> Value {
    let mut run = json!({
        "program": format!("cga {}", env!("CARGO_PKG_VERSION")),
        "seed": seed,
        "fingerprint": fingerprint,
        "config": config,
    });
    merge(&mut run, rest);
    run
}

/// A finished trial's entry in a run.json: its number, seed and fingerprint, and the
/// fields of `rest` (an object).
pub fn trial_json(t: &TrialRecord, rest: Value) -> Value {
    let mut entry = json!({"trial": t.trial, "seed": t.seed, "fingerprint": t.fingerprint});
    merge(&mut entry, rest);
    entry
}

fn merge(into: &mut Value, from: Value) {
    if let (Value::Object(a), Value::Object(b)) = (into, from) {
        a.extend(b);
    }
}

/// Writes `value` as pretty JSON with a final line break.
pub fn write_json(path: &Path, value: &Value) -> Result<(), CliError> {
    let name = path.file_name().unwrap_or_default().to_string_lossy();
    let text = serde_json::to_string_pretty(value)
        .map_err(|e| CliError::io(format!("cannot encode {name}: {e}")))?;
    std::fs::write(path, text + "\n").map_err(|e| CliError::write(path, e))
}

/// The progress bar's text: the trial and its last generation's mean and best.
pub fn progress_message(exp: &Experiment) -> Option<String> {
    let r = exp.current()?.history().last()?;
    Some(format!(
        "· trial {}/{} gen {}: mean {:.1} best {:.1}",
        exp.trial_index() + 1,
        exp.config().trials,
        r.generation,
        r.stats.mean,
        r.stats.best
    ))
}

/// The few lines printed at the end: the fingerprint first (scripts read it), then
/// the Figure 5 numbers at the paper's milestones.
fn report(
    config: &Config,
    seed: u64,
    fingerprint: &str,
    summary: &[FixedSummary],
    out: &Path,
    elapsed: std::time::Duration,
) -> String {
    let mut s = format!("fingerprint {fingerprint}\n");
    let last_seed = trial_seed(seed, config.trials - 1);
    s += &format!(
        "{} trial(s) × {} generations, population {}, fitness {}, seeds {seed}..={last_seed}, {:.1} s\n",
        config.trials,
        config.generations,
        config.population,
        config.fitness.name(),
        elapsed.as_secs_f64()
    );
    if summary.is_empty() {
        s += "no fixed evaluation (fixed_positions is 0)\n";
    } else {
        s += &format!(
            "on the {} fixed positions, mean over trials:\n generation  mean fitness  capture rate\n",
            config.fixed_positions
        );
        let last = summary.last().map(|f| f.generation);
        for f in summary
            .iter()
            .filter(|f| MILESTONES.contains(&f.generation) || Some(f.generation) == last)
        {
            s += &format!(
                " {:>10}  {:>12.1}  {:>11.1}%\n",
                f.generation,
                f.mean,
                100.0 * f.capture_rate
            );
        }
        if let Some(f) = summary.last() {
            s += &format!(
                "best individual at generation {} (fittest on the fixed positions): capture rate {:.1}%\n",
                f.generation,
                100.0 * f.best_capture_rate
            );
        }
    }
    s += &format!(
        "wrote {}/{{fixed.csv,generations.csv,figure5.svg,run.json}}\n",
        out.display()
    );
    s
}
