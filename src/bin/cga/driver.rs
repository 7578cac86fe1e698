//! Running an experiment to its end from the command line: one generation at a time
//! (each generation's evaluation already uses every core with the `parallel`
//! feature), with a progress bar, handing each population's new records to the
//! command's files as they appear.

use crate::error::CliError;
use indicatif::{ProgressBar, ProgressStyle};
use predator_cga::cga::record::GenerationRecord;
use predator_cga::cga::side::Role;
use predator_cga::Experiment;
use std::time::Duration;

/// Steps `exp` to its end, calling `after` after every generation and `message` for
/// the progress bar's text; returns the time it took.
pub fn run_to_end(
    exp: &mut Experiment,
    mut after: impl FnMut(&Experiment) -> Result<(), CliError>,
    message: impl Fn(&Experiment) -> Option<String>,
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
    while !exp.is_done() {
        exp.step_generation();
        bar.inc(1);
        after(exp)?;
        if let Some(m) = message(exp) {
            bar.set_message(m);
        }
    }
    bar.finish_and_clear();
    Ok(started.elapsed())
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
