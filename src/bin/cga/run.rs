//! `cga experiment`: the paper's section 5 experiment, written to a directory.
//!
//! The trials run through [`Experiment::step_generation`], one generation at a time
//! (each generation's evaluation already uses every core with the `parallel`
//! feature). The two CSV files are written as generations finish, so an interrupted
//! run keeps what it did; `figure5.svg` and `run.json` are written at the end.
//! `run.json` is the page's run file ([`RunFile`]): the configuration, the seeds, every
//! generation's statistics and best chromosome, and the fingerprints.
//! Trial k (from 0) uses seed `seed + k`, as the core's [`Experiment`] does.

use crate::error::CliError;
use indicatif::{ProgressBar, ProgressStyle};
use plotters::prelude::{IntoDrawingArea, SVGBackend};
use predator_cga::cga::experiment::{trial_seed, TrialRecord};
use predator_cga::cga::fingerprint::hex;
use predator_cga::cga::record::{GenerationRecord, PopulationStats};
use predator_cga::figure5::{self, Figure5Data};
use predator_cga::formats::RunFile;
use predator_cga::{Config, Experiment};
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

/// The fixed-evaluation CSV's header.
pub const FIXED_HEADER: &str =
    "trial,seed,generation,mean,best,capture_rate,best_capture_rate,mean_steps_to_capture";
/// The per-generation CSV's header.
pub const GENERATIONS_HEADER: &str = "trial,generation,mean,best,capture_rate,best_chromosome";

/// The generations the summary reports when they were evaluated: the paper's
/// milestones (start, end of the steep rise, the plateau, the end), plus the last.
const MILESTONES: [u32; 4] = [0, 50, 170, 300];

/// A CSV file being written row by row.
struct Csv {
    path: PathBuf,
    out: BufWriter<File>,
}

impl Csv {
    fn create(path: PathBuf, header: &str) -> Result<Self, CliError> {
        let file = File::create(&path).map_err(|e| CliError::write(&path, e))?;
        let mut csv = Csv {
            path,
            out: BufWriter::new(file),
        };
        csv.row(format_args!("{header}"))?;
        Ok(csv)
    }

    fn row(&mut self, line: std::fmt::Arguments<'_>) -> Result<(), CliError> {
        writeln!(self.out, "{line}").map_err(|e| CliError::write(&self.path, e))
    }

    fn flush(&mut self) -> Result<(), CliError> {
        self.out.flush().map_err(|e| CliError::write(&self.path, e))
    }
}

/// `{}` of an f64 is the shortest text that reads back to the same bits; a missing
/// value is an empty field.
fn opt(v: Option<f64>) -> String {
    v.map(|v| v.to_string()).unwrap_or_default()
}

/// Writes the records of every trial that were not written yet.
struct Writer {
    fixed: Csv,
    generations: Csv,
    /// The trial whose records are being written, and how many of them are out.
    trial: usize,
    written: usize,
}

impl Writer {
    fn catch_up(&mut self, exp: &Experiment) -> Result<(), CliError> {
        loop {
            let (history, seed, finished) = match exp.finished().get(self.trial) {
                Some(t) => (t.history.as_slice(), t.seed, true),
                None => match exp.current() {
                    Some(t) => (t.history(), t.seed(), false),
                    None => return Ok(()),
                },
            };
            for r in &history[self.written.min(history.len())..] {
                self.record(self.trial, seed, r)?;
            }
            self.written = history.len();
            if !finished {
                return Ok(());
            }
            self.trial += 1;
            self.written = 0;
        }
    }

    fn record(&mut self, trial: usize, seed: u64, r: &GenerationRecord) -> Result<(), CliError> {
        let s = &r.stats;
        self.generations.row(format_args!(
            "{trial},{},{},{},{},{}",
            r.generation, s.mean, s.best, s.capture_rate, r.best_chromosome
        ))?;
        if let Some(f) = &r.fixed {
            self.fixed.row(format_args!(
                "{trial},{seed},{},{},{},{},{},{}",
                r.generation,
                f.mean,
                f.best,
                f.capture_rate,
                f.best_capture_rate,
                opt(f.mean_steps_to_capture)
            ))?;
        }
        Ok(())
    }
}

/// One fixed-evaluation generation averaged over the trials that reached it.
struct FixedSummary {
    generation: u32,
    mean: f64,
    capture_rate: f64,
    best_capture_rate: f64,
}

/// The fixed evaluations averaged over trials, at every generation all trials have.
fn fixed_summary(trials: &[TrialRecord]) -> Vec<FixedSummary> {
    let fixed = |t: &TrialRecord| -> Vec<(u32, PopulationStats)> {
        t.history
            .iter()
            .filter_map(|r| r.fixed.map(|f| (r.generation, f)))
            .collect()
    };
    let per_trial: Vec<_> = trials.iter().map(fixed).collect();
    let Some(first) = per_trial.first() else {
        return Vec::new();
    };
    first
        .iter()
        .filter_map(|&(g, _)| {
            let at: Vec<&PopulationStats> = per_trial
                .iter()
                .map(|t| t.iter().find(|p| p.0 == g).map(|p| &p.1))
                .collect::<Option<_>>()?;
            let n = at.len() as f64;
            Some(FixedSummary {
                generation: g,
                mean: at.iter().map(|s| s.mean).sum::<f64>() / n,
                capture_rate: at.iter().map(|s| s.capture_rate).sum::<f64>() / n,
                best_capture_rate: at.iter().map(|s| s.best_capture_rate).sum::<f64>() / n,
            })
        })
        .collect()
}

/// Runs the experiment and writes `out/{fixed.csv,generations.csv,figure5.svg,run.json}`;
/// returns the summary for standard output.
pub fn experiment(config: Config, seed: u64, out: &Path) -> Result<String, CliError> {
    let mut exp = Experiment::new(config.clone(), seed)?;
    std::fs::create_dir_all(out)
        .map_err(|e| CliError::io(format!("cannot create {}: {e}", out.display())))?;
    // Opening the files first fails fast on an unwritable directory, not after a run.
    let mut writer = Writer {
        fixed: Csv::create(out.join("fixed.csv"), FIXED_HEADER)?,
        generations: Csv::create(out.join("generations.csv"), GENERATIONS_HEADER)?,
        trial: 0,
        written: 0,
    };

    let total = u64::from(config.trials) * (u64::from(config.generations) + 1);
    let bar = ProgressBar::new(total);
    if let Ok(style) = ProgressStyle::with_template(
        // wide_msg is cut to the terminal width, so the bar never wraps onto two lines.
        "{spinner} [{elapsed_precise}] {bar:20} {pos}/{len} gen, eta {eta} {wide_msg}",
    ) {
        bar.set_style(style.progress_chars("=> "));
    }
    let started = std::time::Instant::now();
    while !exp.is_done() {
        exp.step_generation();
        bar.inc(1);
        writer.catch_up(&exp)?;
        if let Some(t) = exp.current() {
            if let Some(r) = t.history().last() {
                bar.set_message(format!(
                    "· trial {}/{} gen {}: mean {:.1} best {:.1}",
                    exp.trial_index() + 1,
                    config.trials,
                    r.generation,
                    r.stats.mean,
                    r.stats.best
                ));
            }
        }
    }
    bar.finish_and_clear();
    writer.fixed.flush()?;
    writer.generations.flush()?;
    let elapsed = started.elapsed();

    let trials = exp.finished();
    let histories: Vec<&[GenerationRecord]> = trials.iter().map(|t| t.history.as_slice()).collect();
    let figure = out.join("figure5.svg");
    {
        let root = SVGBackend::new(&figure, (900, 560)).into_drawing_area();
        figure5::draw(
            &root,
            &Figure5Data::from_records(config.generations, &histories),
        )
        .map_err(|e| CliError::io(format!("{}: {e}", figure.display())))?;
    }

    let fingerprint = hex(exp.fingerprint());
    let summary = fixed_summary(trials);
    // The page's run file, so the run opens in the page (Open run file…).
    let run_path = out.join("run.json");
    let text = RunFile::of(&exp).to_json();
    std::fs::write(&run_path, text + "\n").map_err(|e| CliError::write(&run_path, e))?;

    Ok(report(&config, seed, &fingerprint, &summary, out, elapsed))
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
