//! Running an experiment to its end from the command line, with a progress bar,
//! handing each population's new records to the command's files as they appear.
//!
//! On one thread the trials run one generation at a time, in order (each generation's
//! evaluation still spreads its starts over the cores with the `parallel` feature). On
//! more, the trials, which are independent, run side by side in a rayon pool of that
//! many threads: a thread whose trials are done steals the starts of a trial still
//! running, so the last trial does not leave cores idle. Each finished trial joins the
//! experiment in trial order ([`Experiment::complete_trial`]), so every record, file
//! and fingerprint is the same, byte for byte, whatever the number of threads; only
//! the files then grow a trial at a time instead of a generation at a time.

use crate::error::CliError;
use indicatif::{ProgressBar, ProgressStyle};
use predator_cga::cga::record::GenerationRecord;
use predator_cga::cga::side::Role;
use predator_cga::{Experiment, Trial};
use std::time::Duration;

/// The threads a run uses unless `--threads` says otherwise: one per core.
pub fn default_threads() -> usize {
    std::thread::available_parallelism().map_or(1, usize::from)
}

/// Steps `exp` to its end on `threads` threads, calling `after` after every
/// generation (one thread) or every finished trial (more), and `message` for the
/// progress bar's text; returns the time it took.
pub fn run_to_end(
    exp: &mut Experiment,
    threads: usize,
    after: impl FnMut(&Experiment) -> Result<(), CliError> + Send,
    message: impl Fn(&Experiment) -> Option<String> + Send,
) -> Result<Duration, CliError> {
    let config = exp.config();
    let total = u64::from(config.trials) * (u64::from(config.generations) + 1);
    let bar = ProgressBar::new(total);
    if let Ok(style) = ProgressStyle::with_template(
        // wide_msg is cut to the terminal width, so the bar never wraps onto two lines.
        "{spinner} [{elapsed_precise}] {bar:20} {pos}/{len} gen, eta {eta} {wide_msg}",
    ) {
        bar.set_style(style.progress_chars("=> "));
    }
    let started = std::time::Instant::now();
    #[cfg(feature = "parallel")]
    {
        // Every thread of the run, the evaluation's included, is one of the pool's.
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .map_err(|e| CliError::io(format!("cannot start {threads} threads: {e}")))?;
        if threads > 1 && exp.config().trials > exp.trial_index() + 1 {
            side_by_side(exp, &pool, &bar, after)?;
        } else {
            pool.install(|| one_by_one(exp, &bar, after, message))?;
        }
    }
    #[cfg(not(feature = "parallel"))]
    {
        let _ = threads;
        one_by_one(exp, &bar, after, message)?;
    }
    bar.finish_and_clear();
    Ok(started.elapsed())
}

/// Runs the trials one generation at a time, in order.
fn one_by_one(
    exp: &mut Experiment,
    bar: &ProgressBar,
    mut after: impl FnMut(&Experiment) -> Result<(), CliError>,
    message: impl Fn(&Experiment) -> Option<String>,
) -> Result<(), CliError> {
    while !exp.is_done() {
        exp.step_generation();
        bar.inc(1);
        after(exp)?;
        if let Some(m) = message(exp) {
            bar.set_message(m);
        }
    }
    Ok(())
}

/// Runs the trials still due side by side in `pool`, each to its end, and hands them
/// to `exp` in trial order as they finish, calling `after` for each.
#[cfg(feature = "parallel")]
fn side_by_side(
    exp: &mut Experiment,
    pool: &rayon::ThreadPool,
    bar: &ProgressBar,
    mut after: impl FnMut(&Experiment) -> Result<(), CliError>,
) -> Result<(), CliError> {
    use rayon::prelude::*;
    use std::sync::atomic::{AtomicBool, Ordering};
    let first = exp.trial_index();
    let trials: Vec<(u32, Trial)> = (first..exp.config().trials)
        .filter_map(|k| Some((k, exp.new_trial(k)?)))
        .collect();
    let stop = AtomicBool::new(false);
    let (done, finished) = std::sync::mpsc::channel::<(u32, Trial)>();
    std::thread::scope(|scope| {
        let stop = &stop;
        scope.spawn(move || {
            pool.install(|| {
                trials
                    .into_par_iter()
                    .for_each_with(done, |done, (k, mut trial)| {
                        while !trial.is_done() && !stop.load(Ordering::Relaxed) {
                            trial.step_generation();
                            bar.inc(1);
                        }
                        // The receiver is gone only when the run has already failed.
                        let _ = done.send((k, trial));
                    });
            });
        });
        // Trials finish in any order; they join the experiment in trial order.
        let mut waiting = std::collections::BTreeMap::new();
        let result = (|| {
            for (k, trial) in finished.iter() {
                waiting.insert(k, trial);
                while let Some(trial) = waiting.remove(&exp.trial_index()) {
                    exp.complete_trial(trial)
                        .map_err(|e| CliError::io(format!("a trial run on a thread: {e}")))?;
                    after(exp)?;
                    bar.set_message(format!(
                        "· {}/{} trials finished",
                        exp.trial_index(),
                        exp.config().trials
                    ));
                }
                if exp.is_done() {
                    return Ok(());
                }
            }
            Err(CliError::io("a thread stopped before its trials finished"))
        })();
        if result.is_err() {
            stop.store(true, Ordering::Relaxed);
        }
        drop(finished);
        result
    })
}

/// Where the records of one population of an experiment have been handed out up to.
#[derive(Debug)]
pub struct NewRecords {
    role: Role,
    /// The trial whose records are being handed out, and how many of them are out.
    trial: usize,
    written: usize,
}

impl NewRecords {
    /// From the start, for the population of `role`.
    pub fn of(role: Role) -> Self {
        NewRecords {
            role,
            trial: 0,
            written: 0,
        }
    }

    /// Calls `f(trial, seed, record)` for every record of the population that was not
    /// handed out yet, in order.
    pub fn catch_up(
        &mut self,
        exp: &Experiment,
        mut f: impl FnMut(usize, u64, &GenerationRecord) -> Result<(), CliError>,
    ) -> Result<(), CliError> {
        let setup = *exp.setup();
        loop {
            let (history, seed, finished) = match exp.finished().get(self.trial) {
                Some(t) => (t.history_of(&setup, self.role), t.seed, true),
                None => match exp.current() {
                    Some(t) => (t.history_of(self.role), t.seed(), false),
                    None => return Ok(()),
                },
            };
            let history = history.unwrap_or_default();
            for r in &history[self.written.min(history.len())..] {
                f(self.trial, seed, r)?;
            }
            self.written = history.len();
            if !finished {
                return Ok(());
            }
            self.trial += 1;
            self.written = 0;
        }
    }
}
