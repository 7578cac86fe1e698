//! `cga`: the command line of the reproduction of Parker & Gulcu's predator CGA.
//!
//! - `cga experiment` runs the paper's section 5 experiment (5 trials × 300
//!   generations) and writes its CSV files, Figure 5 as SVG and a `run.json` with the
//!   configuration, the seeds and the fingerprint that proves a rerun reproduces.
//! - `cga evaluate` scores one chromosome from given or drawn start positions.
//! - `cga replay` prints one episode step by step.
//! - `cga gallery` prints the best predators of the paper's generations in one trial
//!   as JSON (the page's `www/gallery.json` is its output for seed 1, trial 1).
//!
//! Every bad argument ends with one `error: …` line naming the problem and a non-zero
//! exit (2 for bad input, as clap does for usage errors; 1 for file failures).

use crate::error::CliError;
use crate::{input, inspect, run};
use clap::{Args, Parser, Subcommand};
use predator_cga::cga::random::trial_rng;
use predator_cga::gallery::{gallery, GALLERY_GENERATIONS};
use predator_cga::{Config, FitnessVariant, Model};
use std::io::Write;
use std::path::PathBuf;

#[derive(Parser)]
#[command(
    name = "cga",
    version,
    about = "Evolve a hexapod predator's 64-state control program with a Cyclic Genetic \
             Algorithm (Parker & Gulcu), score it, or replay it"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run the paper's experiment and write fixed.csv, generations.csv, figure5.svg
    /// and run.json into a directory.
    Experiment(ExperimentArgs),
    /// Score one chromosome from a starts file or from N drawn start positions.
    ///
    /// Prints `start,captured,steps,score` per start, then the fitness (the mean score),
    /// the capture rate and the mean steps to capture as `#` comment lines.
    Evaluate(EvaluateArgs),
    /// Print one episode as a per-step CSV trace.
    ///
    /// One line per step t = 1, 2, …: the predator's pose after the step, the obstacle
    /// and target situations it sensed before moving (Table 2), its state 8·obstacle +
    /// target and the action that state chose (Table 1), the prey's pose and action,
    /// the centre distance and whether this step captured. Headings are in degrees.
    Replay(ReplayArgs),
    /// Print the best predators of chosen generations of one trial as JSON.
    ///
    /// Each with its fitness, capture rate and mean steps to capture on the trial's
    /// fixed start positions. `cga gallery > www/gallery.json` makes the page's gallery.
    Gallery(GalleryArgs),
}

/// Configuration options shared by every command.
#[derive(Args)]
struct ModelArgs {
    /// How episodes are scored: `paper` keeps the best step score and triples a capture;
    /// `literal` reads the paper's Eq. 2 literally.
    #[arg(long, value_name = "VARIANT", value_parser = ["paper", "literal"])]
    fitness: Option<String>,
    /// Change a configuration value, e.g. population=64 (repeatable; --help lists names).
    #[arg(long = "set", value_name = "NAME=VALUE", long_help = input::parameter_help())]
    set: Vec<String>,
}

impl ModelArgs {
    /// The default configuration with `--set` applied in order, then `--fitness`, then
    /// validated as a whole (so related values may be given in any order).
    fn config(&self) -> Result<Config, CliError> {
        let mut config = Config::default();
        for assignment in &self.set {
            input::apply_set(&mut config, assignment)?;
        }
        if let Some(f) = &self.fitness {
            config.fitness = f.parse::<FitnessVariant>()?;
        }
        config.validate().map_err(|e| {
            let given = self
                .set
                .iter()
                .find(|a| a.split('=').next().map(str::trim) == Some(e.field.as_str()));
            match given {
                Some(a) => CliError::usage(format!("--set {a}: {e}")),
                None => CliError::usage(e.to_string()),
            }
        })?;
        Ok(config)
    }
}

#[derive(Args)]
struct ExperimentArgs {
    /// Independent trials; trial k (from 0) uses seed SEED + k [default: 5].
    #[arg(long, value_name = "N", allow_negative_numbers = true)]
    trials: Option<u32>,
    /// Rounds of breeding after the random generation 0 [default: 300].
    #[arg(long, value_name = "N", allow_negative_numbers = true)]
    generations: Option<u32>,
    /// The base seed.
    #[arg(long, default_value_t = 1, allow_negative_numbers = true)]
    seed: u64,
    /// The directory to write into (created if missing; files in it are replaced).
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
    #[command(flatten)]
    model: ModelArgs,
}

#[derive(Args)]
#[command(group(clap::ArgGroup::new("source").required(true).args(["starts", "positions"])))]
struct EvaluateArgs {
    /// The controller: 64 octal digits, digit i the movement code for state i.
    #[arg(long, value_name = "DIGITS")]
    chromosome: String,
    /// A CSV file with the header px,py,ph,qx,qy,qh (headings in degrees).
    #[arg(long, value_name = "FILE.csv")]
    starts: Option<PathBuf>,
    /// Draw N start positions instead, from the generator of --seed.
    #[arg(long, value_name = "N", allow_negative_numbers = true)]
    positions: Option<u32>,
    /// The seed for --positions.
    #[arg(
        long,
        default_value_t = 1,
        allow_negative_numbers = true,
        conflicts_with = "starts"
    )]
    seed: u64,
    #[command(flatten)]
    model: ModelArgs,
}

#[derive(Args)]
struct ReplayArgs {
    /// The controller: 64 octal digits, digit i the movement code for state i.
    #[arg(long, value_name = "DIGITS")]
    chromosome: String,
    /// The start: predator x,y,heading then prey x,y,heading (degrees).
    #[arg(long, value_name = "px,py,ph,qx,qy,qh", allow_hyphen_values = true)]
    start: String,
    #[command(flatten)]
    model: ModelArgs,
}

#[derive(Args)]
struct GalleryArgs {
    /// The run's base seed (trial k uses SEED + k - 1).
    #[arg(long, default_value_t = 1, allow_negative_numbers = true)]
    seed: u64,
    /// The trial, from 1.
    #[arg(long, default_value_t = 1, allow_negative_numbers = true)]
    trial: u32,
    /// The generations, comma-separated.
    #[arg(long, value_name = "G,G,…", value_delimiter = ',', default_values_t = GALLERY_GENERATIONS)]
    generations: Vec<u32>,
    #[command(flatten)]
    model: ModelArgs,
}

/// Standard output, buffered: a trace of 100 lines is one write, not 100.
fn stdout() -> std::io::BufWriter<std::io::StdoutLock<'static>> {
    std::io::BufWriter::new(std::io::stdout().lock())
}

fn run(cli: Cli) -> Result<(), CliError> {
    match cli.command {
        Command::Experiment(a) => {
            let mut config = a.model.config()?;
            // The flags win over `--set trials=…`, being the more specific spelling.
            if let Some(n) = a.trials {
                config.trials = n;
            }
            if let Some(n) = a.generations {
                config.generations = n;
            }
            config.validate()?;
            let report = run::experiment(config, a.seed, &a.out)?;
            let mut out = stdout();
            out.write_all(report.as_bytes())
                .and_then(|()| out.flush())
                .map_err(CliError::stdout)
        }
        Command::Evaluate(a) => {
            let config = a.model.config()?;
            let controller = input::chromosome(&a.chromosome)?;
            let model = Model::new(&config);
            let starts = match (&a.starts, a.positions) {
                (Some(path), _) => input::starts_file(&model, path)?,
                (None, Some(0)) => {
                    return Err(CliError::usage("--positions must be at least 1"));
                }
                (None, Some(n)) => {
                    let mut rng = trial_rng(a.seed);
                    (0..n).map(|_| model.draw_start(&mut rng)).collect()
                }
                // clap's required group rules this out; say so rather than panic.
                (None, None) => {
                    return Err(CliError::usage("give --starts FILE or --positions N"));
                }
            };
            let mut out = stdout();
            inspect::evaluate_starts(&mut out, &model, &controller, &starts)?;
            out.flush().map_err(CliError::stdout)
        }
        Command::Replay(a) => {
            let config = a.model.config()?;
            let controller = input::chromosome(&a.chromosome)?;
            let model = Model::new(&config);
            let start = input::start_argument(&model, &a.start)?;
            let mut out = stdout();
            inspect::replay(&mut out, &model, &controller, &start)?;
            out.flush().map_err(CliError::stdout)
        }
        Command::Gallery(a) => {
            let config = a.model.config()?;
            let g = gallery(&config, a.seed, a.trial, &a.generations)?;
            let text = serde_json::to_string_pretty(&g)
                .map_err(|e| CliError::io(format!("cannot encode the gallery: {e}")))?;
            let mut out = stdout();
            writeln!(out, "{text}")
                .and_then(|()| out.flush())
                .map_err(CliError::stdout)
        }
    }
}

pub fn main() {
    // clap prints its own `error: …` with the usage and exits 2 (0 for --help).
    let cli = Cli::try_parse().unwrap_or_else(|e| e.exit());
    if let Err(e) = run(cli) {
        if !e.message.is_empty() {
            eprintln!("error: {e}");
        }
        std::process::exit(e.code);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::CommandFactory;

    #[test]
    fn the_command_line_is_consistent() {
        Cli::command().debug_assert();
    }
}
