//! What can be wrong with a link: one [`LinkProblem`] per fault, each a sentence that
//! names the key at fault and quotes what was given, and the [`LinkError`] that lists
//! them all (at most [`MAX_LISTED`], the rest counted).

use super::{MAX_LINK, MAX_WORKERS, VERSION};
use crate::cga::chromosome::ChromosomeError;
use crate::cga::coevolution::ModeError;
use crate::formats::params::ParamsError;
use crate::quote::{quoted, shown_within};
use std::fmt;

/// One thing wrong with a link.
#[derive(Clone, Debug, PartialEq)]
pub enum LinkProblem {
    /// The fragment is longer than [`MAX_LINK`].
    TooLong { len: usize },
    /// A piece without `=`.
    NoValue { piece: String },
    /// A key or value that is not UTF-8 once percent-decoded.
    NotText { text: String },
    /// A key given more than once.
    Twice { key: String },
    /// A `v` other than [`VERSION`].
    Version { value: String },
    /// The `c` value is not a chromosome.
    Chromosome(ChromosomeError),
    /// The `vs` value is not a chromosome.
    Versus(ChromosomeError),
    /// A `vs` without a `c` to compare it with.
    VersusWithoutChromosome,
    /// A `vs` beside a `prey`: two predators are compared against the rule prey.
    VersusWithPrey,
    /// The `start` value is neither a positive number nor `random`.
    Start { value: String },
    /// A fixed start past the last fixed start position of the link's configuration.
    StartPastEnd { start: u32, fixed: usize },
    /// A `start` without a `c` to replay.
    StartWithoutChromosome,
    /// A `workers` value that is not 1 to [`MAX_WORKERS`].
    Workers { value: String },
    /// A seed or parameter value refused, or the configuration out of range as a whole.
    Parameter(ParamsError),
    /// A `mode` other than predator, prey or coevolve.
    Mode(ModeError),
    /// The `against` or `prey` value is not a chromosome.
    Opponent {
        key: &'static str,
        error: ChromosomeError,
    },
    /// `mode=prey` without the predator to evolve against.
    AgainstMissing,
    /// `against` without `mode=prey`.
    AgainstWithoutPrey,
    /// `prey` without a predator (`c`) to replay against it.
    PreyWithoutChromosome,
    /// A key that is none of the above.
    Unknown { key: String },
    /// `present=…`: a flag, written without a value.
    FlagWithValue { key: &'static str },
    /// Text given as a link that holds no `name=value` pair at all (see
    /// [`Link::parse_required`](super::Link::parse_required)).
    NotALink { text: String },
    /// A `generation` or `trial` value that is not a whole number.
    OriginNumber { key: &'static str, value: String },
    /// A `generation` without a `trial`, or the other way round.
    OriginHalf,
    /// A `generation` and `trial` without a `c` they name.
    OriginWithoutChromosome,
    /// A `generation` or `trial` past the last of the link's configuration.
    OriginPastEnd {
        generation: u32,
        trial: u32,
        generations: u32,
        trials: u32,
    },
    /// How many more problems there were past the [`MAX_LISTED`] listed.
    More { count: usize },
}

/// At most this many problems are listed; the rest are counted
/// ([`LinkProblem::More`]), so a link of 4,000 bad pieces gives a short message.
pub const MAX_LISTED: usize = 10;

impl fmt::Display for LinkProblem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            LinkProblem::TooLong { len } => write!(
                f,
                "the link is {len} characters long, more than the {MAX_LINK} a link of this page can be"
            ),
            LinkProblem::NoValue { piece } => {
                write!(f, "{} has no value (expected name=value)", quoted(piece))
            }
            LinkProblem::NotText { text } => {
                write!(f, "{} is not valid text once decoded", quoted(text))
            }
            LinkProblem::Twice { key } => write!(f, "parameter {} appears twice", quoted(key)),
            LinkProblem::Version { value } => write!(
                f,
                "link version {} is not known (this page reads version {VERSION})",
                quoted(value)
            ),
            LinkProblem::Chromosome(e) => write!(f, "parameter 'c' (the chromosome): {e}"),
            LinkProblem::Versus(e) => {
                write!(f, "parameter 'vs' (the predator compared with): {e}")
            }
            LinkProblem::VersusWithoutChromosome => {
                write!(f, "parameter 'vs' needs a chromosome ('c') to compare it with")
            }
            LinkProblem::VersusWithPrey => write!(
                f,
                "parameters 'vs' and 'prey': two predators are compared against the rule prey, \
                 so a comparison link cannot name a prey"
            ),
            LinkProblem::Start { value } => write!(
                f,
                "parameter 'start': {} is not a start position (1, 2, … or random)",
                quoted(value)
            ),
            LinkProblem::StartPastEnd { start, fixed } => write!(
                f,
                "parameter 'start': {start} is past the last of the {fixed} fixed start positions"
            ),
            LinkProblem::StartWithoutChromosome => {
                write!(f, "parameter 'start' needs a chromosome ('c') to replay")
            }
            LinkProblem::Workers { value } => write!(
                f,
                "parameter 'workers': {} is not a number of workers (1 to {MAX_WORKERS})",
                quoted(value)
            ),
            LinkProblem::Parameter(ParamsError::Unknown { name }) => write!(
                f,
                "{} is not a parameter of this page (known: c, start, seed, vs, workers, present, embed, prey, mode, against, generation, trial, and parameters such as population)",
                quoted(name)
            ),
            // Its values are quoted already; the bound is for the message as a whole.
            LinkProblem::Parameter(e) => {
                write!(f, "parameter {}", shown_within(&e.to_string(), 300))
            }
            LinkProblem::Unknown { key } => write!(
                f,
                "{} is not a parameter of this page (known: c, start, seed, vs, workers, present, embed, prey, mode, against, generation, trial, and parameters such as population)",
                quoted(key)
            ),
            LinkProblem::Mode(e) => write!(f, "parameter 'mode': {e}"),
            LinkProblem::Opponent { key, error } => write!(f, "parameter '{key}': {error}"),
            LinkProblem::AgainstMissing => write!(
                f,
                "parameter 'mode': prey evolve against a fixed predator, which the link must give (against=64 digits)"
            ),
            LinkProblem::AgainstWithoutPrey => write!(
                f,
                "parameter 'against' is the predator a prey run evolves against: it needs mode=prey"
            ),
            LinkProblem::PreyWithoutChromosome => write!(
                f,
                "parameter 'prey' needs a predator ('c') to replay against it"
            ),
            LinkProblem::FlagWithValue { key } => write!(
                f,
                "parameter '{key}' takes no value: write &{key} (it opens the page in presentation mode)"
            ),
            LinkProblem::NotALink { text } => write!(
                f,
                "{} is not a link: a link is the part after '#' of the page's address, name=value \
                 pairs such as seed=42&population=100 or c=<64 digits>",
                quoted(text)
            ),
            LinkProblem::OriginNumber { key, value } => write!(
                f,
                "parameter '{key}': {} is not a whole number",
                quoted(value)
            ),
            LinkProblem::OriginHalf => write!(
                f,
                "parameters 'generation' and 'trial' name a predator's generation and trial together: give both or neither"
            ),
            LinkProblem::OriginWithoutChromosome => write!(
                f,
                "parameters 'generation' and 'trial' need the chromosome ('c') they name"
            ),
            LinkProblem::OriginPastEnd {
                generation,
                trial,
                generations,
                trials,
            } => write!(
                f,
                "parameters 'generation' and 'trial': generation {generation} of trial {trial} is not in a run of {trials} trials of {generations} generations"
            ),
            LinkProblem::More { count } => {
                let s = if *count == 1 { "" } else { "s" };
                write!(f, "and {count} more problem{s}")
            }
        }
    }
}

/// Every problem of a refused link, in the order they were found.
#[derive(Clone, Debug, PartialEq)]
pub struct LinkError(pub Vec<LinkProblem>);

impl LinkError {
    /// The problems listed: at most [`MAX_LISTED`], then [`LinkProblem::More`].
    pub fn problems(&self) -> &[LinkProblem] {
        &self.0
    }

    /// How many problems the link has, listed or not.
    pub fn count(&self) -> usize {
        self.0
            .iter()
            .map(|p| match p {
                LinkProblem::More { count } => *count,
                _ => 1,
            })
            .sum()
    }
}

impl fmt::Display for LinkError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, p) in self.0.iter().enumerate() {
            if i > 0 {
                f.write_str("; ")?;
            }
            write!(f, "{p}")?;
        }
        Ok(())
    }
}

impl std::error::Error for LinkError {}
