//! The arguments several commands share: the model's (`--fitness`, `--set`), a page
//! link's help, and a run's (`cga experiment`, `evolve-prey`, `coevolve`). Each
//! command's module reads them from here, so no command imports another's.

use crate::input;
use crate::setup::Flags;
use clap::Args;
use std::path::PathBuf;

/// Configuration options shared by every command.
#[derive(Args)]
pub(crate) struct ModelArgs {
    /// How episodes are scored: `paper` keeps the best step score and triples a capture;
    /// `literal` reads the paper's Eq. 2 literally.
    #[arg(long, value_name = "VARIANT", value_parser = ["paper", "literal"])]
    pub(crate) fitness: Option<String>,
    /// Change a configuration value, e.g. population=64 or mutation_rate=1/300
    /// (repeatable; --help lists names).
    #[arg(long = "set", value_name = "NAME=VALUE", long_help = input::parameter_help())]
    pub(crate) set: Vec<String>,
}

pub(crate) const LINK_HELP: &str =
    "A link of the page: the part after '#' (or the whole address). \
    It gives the seed, the parameters, the chromosome (c=…) and the start (start=K) it \
    names, the rest keeping the paper's settings; a flag that gives the same thing again \
    is refused. Keys this command does not use are ignored.";

#[derive(Args)]
pub(crate) struct ExperimentArgs {
    /// Independent trials; trial k (from 0) uses seed SEED + k [default: 5].
    #[arg(long, value_name = "N", allow_negative_numbers = true)]
    trials: Option<u32>,
    /// Rounds of breeding after the random generation 0 [default: 300].
    #[arg(long, value_name = "N", allow_negative_numbers = true)]
    generations: Option<u32>,
    /// The base seed [default: 1].
    #[arg(long, allow_negative_numbers = true)]
    pub(crate) seed: Option<u64>,
    /// The directory to write into (created if missing; files in it are replaced).
    #[arg(long, value_name = "DIR")]
    pub(crate) out: PathBuf,
    #[arg(long, value_name = "LINK", allow_hyphen_values = true, long_help = LINK_HELP)]
    pub(crate) link: Option<String>,
    /// Threads to run on [default: one per core]. Trials run side by side, each
    /// finished trial joining the files in trial order; every file and the fingerprint
    /// are the same, byte for byte, with any number of threads.
    #[arg(
        long,
        value_name = "N",
        allow_negative_numbers = true,
        value_parser = clap::value_parser!(u16).range(1..=1024)
    )]
    threads: Option<u16>,
    #[command(flatten)]
    pub(crate) model: ModelArgs,
}

impl ExperimentArgs {
    /// The threads to run on: `--threads`, or one per core.
    pub(crate) fn threads(&self) -> usize {
        self.threads
            .map_or_else(crate::driver::default_threads, usize::from)
    }

    /// The seed and configuration flags: a link's, then `--seed`, `--set`, `--fitness`,
    /// `--trials` and `--generations` (see `setup.rs`).
    pub(crate) fn flags(&self) -> Flags<'_> {
        Flags {
            link: self.link.as_deref(),
            seed: self.seed,
            set: &self.model.set,
            fitness: self.model.fitness.as_deref(),
            trials: self.trials,
            generations: self.generations,
        }
    }
}
