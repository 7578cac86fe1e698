//! `cga`: the command line of the reproduction of Parker & Gulcu's predator CGA.
//!
//! - `cga experiment` runs the paper's section 5 experiment (5 trials × 300
//!   generations) and writes its CSV files, Figure 5 as SVG and `run.json`, the page's
//!   run file (it opens in the page, and carries the fingerprint that proves a rerun
//!   reproduces).
//! - `cga evaluate` scores one chromosome from given or drawn start positions.
//! - `cga replay` prints one episode step by step (`--svg FILE` also draws its arena).
//! - `cga link` prints the page's link for a run or a predator.
//!
//! Each of the first three also takes `--link`, a link of the page, for its seed,
//! parameters, chromosome and start (see `setup.rs`).
//! - Beyond the paper (docs/model.md section 10): `cga evolve-prey` evolves the prey
//!   against a fixed predator, `cga coevolve` evolves both together; `evaluate` and
//!   `replay` take `--prey` to face an evolved prey instead of the rule prey.
//! - `cga gallery` prints the best predators of the paper's generations in one trial
//!   as JSON (the page's `www/gallery.json` is its output for seed 1, trial 1).
//!
//! Every bad argument ends with one `error: …` line naming the problem and a non-zero
//! exit (2 for bad input, as clap does for usage errors; 1 for file failures).

use crate::args::{ExperimentArgs, ModelArgs, LINK_HELP};
use crate::error::CliError;
use crate::setup::{Flags, Pick, Setup};
use crate::{coevolve, evolve_prey, input, inspect, run};
use clap::builder::TypedValueParser as _;
use clap::{Args, Parser, Subcommand};
use predator_cga::cga::coevolution::{Mode, Setup as Evolves};
use predator_cga::cga::cpu::{self, Choice};
use predator_cga::cga::random::trial_rng;
use predator_cga::formats::link::check_start;
use predator_cga::formats::{pair_link, run_link_of, StartChoice};
use predator_cga::gallery::{gallery, GALLERY_GENERATIONS};
use predator_cga::quote::{quoted, shown, shown_within};
use predator_cga::Model;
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
    /// and run.json (the page's run file) into a directory.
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
    /// Print the page's link (#seed=…&…) for a run of these settings (with --mode, of
    /// what it evolves), or with --chromosome the link (#c=…) that opens that predator
    /// in the page's replay (with --prey, against that evolved prey).
    Link(LinkArgs),
    /// Evolve the prey against a fixed predator and write fixed.csv, generations.csv,
    /// figure5.svg and run.json into a directory (docs/model.md section 10).
    EvolvePrey(evolve_prey::EvolvePreyArgs),
    /// Evolve predators and prey together and write both populations' generations,
    /// the CIAO matrix (ciao.csv, ciao.svg), the master tournament (master.csv) and
    /// run.json into a directory (docs/model.md section 10).
    Coevolve(ExperimentArgs),
    /// Print the best predators of chosen generations of one trial as JSON.
    ///
    /// Each with its fitness, capture rate and mean steps to capture on the trial's
    /// fixed start positions. `cga gallery > www/gallery.json` makes the page's gallery.
    Gallery(GalleryArgs),
    /// Run many settings × seeds of one command from a TOML plan, here or on a
    /// scheduler, and report medians with bands and tests between settings
    /// (docs/sweeps.md).
    Sweep(crate::sweep::SweepArgs),
}

#[derive(Args)]
#[command(group(clap::ArgGroup::new("source").required(true).args(["starts", "positions"])))]
struct EvaluateArgs {
    /// The controller: 64 octal digits, digit i the movement code for state i.
    #[arg(long, value_name = "DIGITS", required_unless_present = "link")]
    chromosome: Option<String>,
    /// A CSV file with the header px,py,ph,qx,qy,qh (headings in degrees).
    #[arg(long, value_name = "FILE.csv")]
    starts: Option<PathBuf>,
    /// Draw N start positions instead, from the generator of --seed (the first N are a
    /// trial's fixed start positions when N is at most fixed_positions). N is 1 to
    /// 10000, and N × steps at most 1000000, the limits of fixed_positions.
    #[arg(long, value_name = "N", allow_negative_numbers = true)]
    positions: Option<u32>,
    /// The seed for --positions [default: 1].
    #[arg(long, allow_negative_numbers = true, conflicts_with = "starts")]
    seed: Option<u64>,
    #[arg(long, value_name = "LINK", allow_hyphen_values = true, long_help = LINK_HELP)]
    link: Option<String>,
    /// An evolved prey to face: 64 octal digits, digit i its movement in prey state i
    /// [default: the rule prey].
    #[arg(long, value_name = "DIGITS")]
    prey: Option<String>,
    /// Which predator of a comparison link (`c=…&vs=…`, two predators side by side in
    /// the page) to use: c (the shared one) or vs (the one compared with). A comparison
    /// link needs it; another link or --chromosome has one predator and refuses it.
    #[arg(long, value_enum, value_name = "c|vs")]
    pick: Option<Pick>,
    #[command(flatten)]
    model: ModelArgs,
}

#[derive(Args)]
struct ReplayArgs {
    /// The controller: 64 octal digits, digit i the movement code for state i.
    #[arg(long, value_name = "DIGITS", required_unless_present = "link")]
    chromosome: Option<String>,
    /// The start: predator x,y,heading then prey x,y,heading (degrees).
    #[arg(
        long,
        value_name = "px,py,ph,qx,qy,qh",
        allow_hyphen_values = true,
        required_unless_present = "link"
    )]
    start: Option<String>,
    #[arg(long, value_name = "LINK", allow_hyphen_values = true, long_help = LINK_HELP)]
    link: Option<String>,
    /// An evolved prey to face: 64 octal digits, digit i its movement in prey state i
    /// [default: the rule prey]. The trace then ends with the prey's state.
    #[arg(long, value_name = "DIGITS")]
    prey: Option<String>,
    /// Which predator of a comparison link (`c=…&vs=…`, two predators side by side in
    /// the page) to use: c (the shared one) or vs (the one compared with). A comparison
    /// link needs it; another link or --chromosome has one predator and refuses it.
    #[arg(long, value_enum, value_name = "c|vs")]
    pick: Option<Pick>,
    /// Also write the arena at the episode's end as an SVG picture to FILE: both paths,
    /// both robots and their sensors, as the page draws it.
    #[arg(long, value_name = "FILE")]
    svg: Option<std::path::PathBuf>,
    #[command(flatten)]
    model: ModelArgs,
}

#[derive(Args)]
struct LinkArgs {
    /// Independent trials [default: 5].
    #[arg(long, value_name = "N", allow_negative_numbers = true)]
    trials: Option<u32>,
    /// Rounds of breeding after the random generation 0 [default: 300].
    #[arg(long, value_name = "N", allow_negative_numbers = true)]
    generations: Option<u32>,
    /// The base seed (for a predator link: the seed of the trial whose world it is
    /// replayed in) [default: 1].
    #[arg(long, allow_negative_numbers = true)]
    seed: Option<u64>,
    /// A predator to link to instead of a run: 64 octal digits.
    #[arg(long, value_name = "DIGITS")]
    chromosome: Option<String>,
    /// Where the predator link replays from: fixed start position K (1 to
    /// fixed_positions) or random [default: 1].
    #[arg(long, value_name = "K|random", requires = "chromosome")]
    start: Option<String>,
    /// With --chromosome: an evolved prey to replay the predator against (64 octal
    /// digits; the link's prey=…).
    #[arg(long, value_name = "DIGITS", requires = "chromosome")]
    prey: Option<String>,
    /// What the linked run evolves: predator (the paper's experiment), prey (against
    /// --against) or coevolve (the link's mode=…) [default: predator].
    #[arg(long, value_parser = mode_parser(), conflicts_with = "chromosome")]
    mode: Option<Mode>,
    /// With --mode prey: the predator the prey evolve against (64 octal digits).
    #[arg(long, value_name = "DIGITS")]
    against: Option<String>,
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

/// Prints a command's report on standard output.
fn print(report: &str) -> Result<(), CliError> {
    let mut out = stdout();
    out.write_all(report.as_bytes())
        .and_then(|()| out.flush())
        .map_err(CliError::stdout)
}

/// Runs one `cga experiment|evolve-prey|coevolve …` command line (`args` after `cga`)
/// and returns what it prints: a sweep's run is exactly that command.
fn run_line(args: &[String]) -> Result<String, CliError> {
    let cli = Cli::try_parse_from(std::iter::once("cga").chain(args.iter().map(String::as_str)))
        .map_err(|e| CliError::usage(usage_line(&e)))?;
    match cli.command {
        Command::Experiment(a) => {
            let setup = Setup::new(&a.flags())?;
            let p = setup.params;
            run::experiment(p.config, p.seed, &a.out, a.threads())
        }
        Command::EvolvePrey(a) => evolve_prey::run(&a),
        Command::Coevolve(a) => coevolve::run(&a),
        _ => Err(CliError::usage(
            "a sweep runs experiment, evolve-prey or coevolve",
        )),
    }
}

fn run(cli: Cli) -> Result<(), CliError> {
    match cli.command {
        Command::Sweep(a) => crate::sweep::run(&a, run_line),
        Command::Experiment(a) => {
            let setup = Setup::new(&a.flags())?;
            setup.check_mode("cga experiment", Some(Evolves::default()))?;
            let p = setup.params;
            print(&run::experiment(p.config, p.seed, &a.out, a.threads())?)
        }
        Command::EvolvePrey(a) => print(&evolve_prey::run(&a)?),
        Command::Coevolve(a) => print(&coevolve::run(&a)?),
        Command::Evaluate(a) => {
            let setup = Setup::new(&Flags {
                link: a.link.as_deref(),
                seed: a.seed,
                set: &a.model.set,
                fitness: a.model.fitness.as_deref(),
                trials: None,
                generations: None,
            })?;
            let controller = setup.chromosome(a.chromosome.as_deref(), a.pick)?;
            let prey = setup.prey(a.prey.as_deref())?;
            let model = Model::new(&setup.params.config);
            let starts = match (&a.starts, a.positions) {
                (Some(path), _) => input::starts_file(&model, path)?,
                (None, Some(n)) => {
                    let n = input::positions(n, &setup.params.config)?;
                    let mut rng = trial_rng(setup.params.seed);
                    (0..n).map(|_| model.draw_start(&mut rng)).collect()
                }
                // clap's required group rules this out; say so rather than panic.
                (None, None) => {
                    return Err(CliError::usage("give --starts FILE or --positions N"));
                }
            };
            let mut out = stdout();
            inspect::evaluate_starts(&mut out, &model, &controller, prey, &starts)?;
            out.flush().map_err(CliError::stdout)
        }
        Command::Replay(a) => {
            let setup = Setup::new(&Flags {
                link: a.link.as_deref(),
                seed: None,
                set: &a.model.set,
                fitness: a.model.fitness.as_deref(),
                trials: None,
                generations: None,
            })?;
            let controller = setup.chromosome(a.chromosome.as_deref(), a.pick)?;
            let prey = setup.prey(a.prey.as_deref())?;
            let model = Model::new(&setup.params.config);
            let start = setup.replay_start(&model, a.start.as_deref())?;
            let mut out = stdout();
            inspect::replay(&mut out, &model, &controller, prey, &start)?;
            if let Some(path) = &a.svg {
                inspect::replay_svg(path, &model, &controller, prey, &start)?;
            }
            out.flush().map_err(CliError::stdout)
        }
        Command::Link(a) => {
            let setup = Setup::new(&Flags {
                link: None,
                seed: a.seed,
                set: &a.model.set,
                fitness: a.model.fitness.as_deref(),
                trials: a.trials,
                generations: a.generations,
            })?;
            let p = &setup.params;
            let evolves = match (a.mode.unwrap_or(Mode::Predator), &a.against) {
                (Mode::Prey, Some(text)) => Evolves::prey_against(input::chromosome(text)?),
                (Mode::Prey, None) => {
                    return Err(CliError::usage(
                        "--mode prey: give --against DIGITS, the predator the prey evolve against",
                    ))
                }
                (_, Some(_)) => return Err(CliError::usage(
                    "--against is the predator a prey run evolves against: it needs --mode prey",
                )),
                (mode, None) => mode.setup(None).unwrap_or_default(),
            };
            let link = match &a.chromosome {
                None => run_link_of(p, &evolves),
                Some(text) => {
                    let chromosome = input::chromosome(text)?;
                    let start = link_start(a.start.as_deref().unwrap_or("1"))?;
                    check_start(start, &p.config).map_err(|_| {
                        CliError::usage(format!(
                            "--start: there is no fixed start {} in a run with fixed_positions={}",
                            shown(a.start.as_deref().unwrap_or("1")),
                            p.config.fixed_positions
                        ))
                    })?;
                    let prey = a.prey.as_deref().map(input::chromosome).transpose()?;
                    pair_link(&chromosome, prey.as_ref(), start, p)
                }
            };
            let mut out = stdout();
            writeln!(out, "{link}")
                .and_then(|()| out.flush())
                .map_err(CliError::stdout)
        }
        Command::Gallery(a) => {
            let config = Setup::new(&Flags {
                link: None,
                seed: None,
                set: &a.model.set,
                fitness: a.model.fitness.as_deref(),
                trials: None,
                generations: None,
            })?
            .params
            .config;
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

/// `cga link --start`: a fixed start position K or `random`.
fn link_start(text: &str) -> Result<StartChoice, CliError> {
    match text.trim() {
        "random" => Ok(StartChoice::Random),
        t => match t.parse::<u32>() {
            Ok(k) if k >= 1 => Ok(StartChoice::Fixed(k)),
            _ => Err(CliError::usage(format!(
                "--start: {} is not a start position (1, 2, … or random)",
                quoted(text)
            ))),
        },
    }
}

/// The most characters of an error line: its quoted values are cut already (see
/// [`predator_cga::quote`]); this bounds what any message could add up to.
const MAX_ERROR_LINE: usize = 2_000;

/// Prints `message` as the one `error: …` line the README promises, control
/// characters escaped, and exits with `code`.
fn fail(message: &str, code: i32) -> ! {
    if !message.is_empty() {
        eprintln!("error: {}", shown_within(message, MAX_ERROR_LINE));
    }
    std::process::exit(code)
}

/// clap's error as one line: its first paragraph joined, without clap's own
/// `error: ` (clap prints the usage and a tip after it, on lines of their own), and
/// each text it quotes (the argument or value given, in single quotes) cut and
/// escaped as [`shown`] does; then a pointer to the help.
/// `--mode`: one of the core's [`Mode::names`], read by its `FromStr`.
fn mode_parser() -> impl clap::builder::TypedValueParser<Value = Mode> {
    clap::builder::PossibleValuesParser::new(Mode::names())
        .map(|name| name.parse::<Mode>().expect("one of Mode::names"))
}

fn usage_line(e: &clap::Error) -> String {
    let rendered = e.render().to_string();
    let first: Vec<&str> = rendered
        .lines()
        .take_while(|l| !l.trim().is_empty())
        .map(str::trim)
        .collect();
    let first = first.join(" ");
    let line = first.strip_prefix("error: ").unwrap_or(&first);
    // Between quotes (odd pieces) is what the user typed; outside is clap's wording.
    let pieces: Vec<String> = line
        .split('\'')
        .enumerate()
        .map(|(i, piece)| {
            if i % 2 == 1 {
                shown(piece)
            } else {
                shown_within(piece, 200)
            }
        })
        .collect();
    format!("{} (see cga --help)", pieces.join("'"))
}

pub fn main() {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) if !e.use_stderr() => e.exit(), // --help and --version, on stdout
        Err(e) => fail(&usage_line(&e), 2),
    };
    // The highest copy of the evaluation's loop allowed (docs/model.md section 6).
    match std::env::var("CGA_CPU").map_or(Ok(Choice::Auto), |v| v.parse()) {
        Ok(choice) => cpu::choose(choice),
        Err(e) => fail(&format!("CGA_CPU {e}"), 2),
    }
    if let Err(e) = run(cli) {
        fail(&e.message, e.code);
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
