//! Shareable links: the part of the page's URL after `#` (documented in
//! `docs/url-format.md`), read and written the same way by the page and by `cga`.
//!
//! - `#seed=<n>[&<parameter>=<value>…]` sets up a run that reproduces exactly (the same
//!   fingerprint, docs/model.md section 8), naming only the parameters that differ from
//!   the paper's settings;
//! - `#c=<64 octal digits>[&start=<k>|random]` opens a predator in its replay, in the
//!   world of the seed and parameters the link may also name; with `&prey=<64 digits>`
//!   it replays that predator against an evolved prey (docs/model.md section 11);
//! - `#c=<64 digits>&vs=<64 digits>[&start=…]` opens two predators side by side, both
//!   from the same start, to compare them (against the rule prey);
//! - `mode=prey&against=<64 digits>` or `mode=coevolve` beside a run's keys says what
//!   the run evolves (prey against that fixed predator, or both together); without
//!   `mode` it is the paper's experiment.
//!
//! A link is untrusted text: keys and values are percent-decoded, every key is checked
//! against the known names and every value parsed by [`Params::assign`]. All values are
//! assigned before the configuration is validated once, so related parameters may come
//! in any order (a link names them alphabetically: `obstacle_medium` before
//! `obstacle_near`). Every problem is reported, and a link with any is not used at all.

use super::params::{Params, ParamsError, DEFAULT_SEED};
use crate::cga::chromosome::{Chromosome, ChromosomeError};
use crate::cga::coevolution::Setup;
use crate::cga::side::Side;
use crate::config::Config;
use crate::quote::{quoted, shown_within};
use percent_encoding::{percent_decode_str, utf8_percent_encode, AsciiSet, NON_ALPHANUMERIC};
use std::fmt;

/// Longer fragments are refused outright.
pub const MAX_LINK: usize = 8_000;

/// The link format's version (`v=1`).
pub const VERSION: &str = "1";

/// Everything but RFC 3986's unreserved characters is escaped, so a value never ends a
/// pair (`&`, `=`) or the fragment, and reads back unchanged.
const ESCAPED: &AsciiSet = &NON_ALPHANUMERIC
    .remove(b'-')
    .remove(b'.')
    .remove(b'_')
    .remove(b'~');

/// Where a shared predator is replayed from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StartChoice {
    /// A fixed start position of the trial, 1-based.
    Fixed(u32),
    /// A start drawn at random when the link is opened.
    Random,
}

/// A parsed link.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Link {
    params: Params,
    /// The run keys (`seed` and parameter names) the link names, in its order.
    named: Vec<String>,
    chromosome: Option<Chromosome>,
    /// The predator `c` is compared with (`vs=`), if any.
    versus: Option<Chromosome>,
    start: Option<StartChoice>,
    /// The page's worker count (`workers=`), if the link sets it.
    workers: Option<u32>,
    /// `present`: open the page in presentation mode.
    present: bool,
    /// `embed`: open the page's view for a frame (www/embed.js).
    embed: bool,
    /// `mode`: what the run evolves, if the link says (`against` is read into it).
    mode: Option<Mode>,
    /// `against`: the fixed predator of a prey run.
    against: Option<Chromosome>,
    /// `prey`: the evolved prey the predator `c` is replayed against.
    prey: Option<Chromosome>,
}

/// The `mode` values.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Mode {
    Predator,
    Prey,
    Coevolve,
}

/// The most Web Workers a link may ask for: each compiles the wasm and holds its memory,
/// and 64 of them kept the page's thread busy about 2 s as they started.
pub const MAX_WORKERS: u32 = 16;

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
    Mode { value: String },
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
    /// [`Link::parse_required`]).
    NotALink { text: String },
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
                "{} is not a parameter of this page (known: c, start, seed, vs, workers, present, embed, prey, mode, against, and parameters such as population)",
                quoted(name)
            ),
            // Its values are quoted already; the bound is for the message as a whole.
            LinkProblem::Parameter(e) => {
                write!(f, "parameter {}", shown_within(&e.to_string(), 300))
            }
            LinkProblem::Unknown { key } => write!(
                f,
                "{} is not a parameter of this page (known: c, start, seed, vs, workers, present, embed, prey, mode, against, and parameters such as population)",
                quoted(key)
            ),
            LinkProblem::Mode { value } => write!(
                f,
                "parameter 'mode': {} is not a mode (predator, prey or coevolve)",
                quoted(value)
            ),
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

/// A key or value as a query string spells it: `+` is a space, `%XX` a byte.
fn decode(s: &str) -> Result<String, LinkProblem> {
    let spaced = s.replace('+', " ");
    percent_decode_str(&spaced)
        .decode_utf8()
        .map(|c| c.into_owned())
        .map_err(|_| LinkProblem::NotText {
            text: s.to_string(),
        })
}

fn encode(s: &str) -> String {
    utf8_percent_encode(s, ESCAPED).to_string()
}

/// Checks that a start exists in a configuration's world.
pub fn check_start(start: StartChoice, config: &Config) -> Result<(), LinkProblem> {
    match start {
        StartChoice::Fixed(k) if k as usize > config.fixed_positions || k == 0 => {
            Err(LinkProblem::StartPastEnd {
                start: k,
                fixed: config.fixed_positions,
            })
        }
        _ => Ok(()),
    }
}

impl Link {
    /// Parses a link: the fragment with or without its `#`, or a whole address, whose
    /// part after the first `#` is read. An empty one is an empty link, and so is a
    /// fragment that is not `name=value` pairs at all (no `=`, no `&`, and not a name
    /// this format knows), such as the page's own `#main` anchor: it is no link.
    pub fn parse(text: &str) -> Result<Link, LinkError> {
        let text = text.split_once('#').map_or(text, |(_, after)| after);
        if text.len() > MAX_LINK {
            return Err(LinkError(vec![LinkProblem::TooLong { len: text.len() }]));
        }
        let names = Params::names();
        if !text.contains(['=', '&']) {
            let key = decode(text).unwrap_or_default();
            let known = [
                "c", "start", "vs", "v", "workers", "present", "embed", "mode", "against", "prey",
            ]
            .contains(&key.as_str())
                || names.contains(&key);
            if !known {
                return Ok(Link::default());
            }
        }
        let mut link = Link::default();
        let mut problems = Vec::new();
        let mut seen: Vec<String> = Vec::new();
        for piece in text.split('&').filter(|p| !p.is_empty()) {
            if piece == "present" {
                if link.present {
                    problems.push(LinkProblem::Twice { key: piece.into() });
                }
                link.present = true;
                continue;
            }
            if piece == "embed" {
                link.embed = true;
                continue;
            }
            let Some((key, value)) = piece.split_once('=') else {
                problems.push(LinkProblem::NoValue {
                    piece: piece.to_string(),
                });
                continue;
            };
            let (key, value) = match (decode(key), decode(value)) {
                (Ok(k), Ok(v)) => (k, v),
                (Err(e), _) | (_, Err(e)) => {
                    problems.push(e);
                    continue;
                }
            };
            if seen.contains(&key) {
                problems.push(LinkProblem::Twice { key });
                continue;
            }
            seen.push(key.clone());
            if let Err(p) = link.take(&key, &value, &names) {
                problems.push(p);
            }
        }
        // Validated once all values are in, so related ones may come in any order.
        if link.names_run() {
            if let Err(e) = link.params.validate() {
                problems.push(LinkProblem::Parameter(e));
            }
        }
        if link.versus.is_some() && link.chromosome.is_none() {
            problems.push(LinkProblem::VersusWithoutChromosome);
        }
        if link.versus.is_some() && link.prey.is_some() {
            problems.push(LinkProblem::VersusWithPrey);
        }
        match (link.mode, link.against) {
            (Some(Mode::Prey), None) => problems.push(LinkProblem::AgainstMissing),
            (Some(Mode::Predator | Mode::Coevolve) | None, Some(_)) => {
                problems.push(LinkProblem::AgainstWithoutPrey)
            }
            _ => {}
        }
        if link.prey.is_some() && link.chromosome.is_none() {
            problems.push(LinkProblem::PreyWithoutChromosome);
        }
        match (link.start, &link.chromosome) {
            (Some(_), None) => problems.push(LinkProblem::StartWithoutChromosome),
            (Some(s), Some(_)) if problems.is_empty() => {
                if let Err(p) = check_start(s, &link.params.config) {
                    problems.push(p);
                }
            }
            _ => {}
        }
        if problems.is_empty() {
            Ok(link)
        } else {
            if problems.len() > MAX_LISTED {
                let count = problems.len() - MAX_LISTED;
                problems.truncate(MAX_LISTED);
                problems.push(LinkProblem::More { count });
            }
            Err(LinkError(problems))
        }
    }

    /// Takes one decoded pair.
    fn take(&mut self, key: &str, value: &str, names: &[String]) -> Result<(), LinkProblem> {
        match key {
            "present" => Err(LinkProblem::FlagWithValue { key: "present" }),
            "v" if value == VERSION => Ok(()),
            "v" => Err(LinkProblem::Version {
                value: value.to_string(),
            }),
            "c" => {
                self.chromosome = Some(Chromosome::parse(value).map_err(LinkProblem::Chromosome)?);
                Ok(())
            }
            "vs" => {
                self.versus = Some(Chromosome::parse(value).map_err(LinkProblem::Versus)?);
                Ok(())
            }
            "mode" => {
                self.mode = Some(match value {
                    "predator" => Mode::Predator,
                    "prey" => Mode::Prey,
                    "coevolve" => Mode::Coevolve,
                    _ => {
                        return Err(LinkProblem::Mode {
                            value: value.to_string(),
                        })
                    }
                });
                Ok(())
            }
            "against" | "prey" => {
                let key = if key == "prey" { "prey" } else { "against" };
                let c = Chromosome::parse(value)
                    .map_err(|error| LinkProblem::Opponent { key, error })?;
                if key == "prey" {
                    self.prey = Some(c);
                } else {
                    self.against = Some(c);
                }
                Ok(())
            }
            "start" if value == "random" => {
                self.start = Some(StartChoice::Random);
                Ok(())
            }
            "start" => match value.parse::<u32>() {
                Ok(k) if k >= 1 => {
                    self.start = Some(StartChoice::Fixed(k));
                    Ok(())
                }
                _ => Err(LinkProblem::Start {
                    value: value.to_string(),
                }),
            },
            "workers" => match value.parse::<u32>() {
                Ok(n) if (1..=MAX_WORKERS).contains(&n) => {
                    self.workers = Some(n);
                    Ok(())
                }
                _ => Err(LinkProblem::Workers {
                    value: value.to_string(),
                }),
            },
            k if names.iter().any(|n| n == k) => {
                self.named.push(k.to_string());
                self.params.assign(k, value).map_err(LinkProblem::Parameter)
            }
            k => Err(LinkProblem::Unknown { key: k.to_string() }),
        }
    }

    /// Whether the link says nothing at all.
    pub fn is_empty(&self) -> bool {
        !self.names_run() && self.chromosome.is_none() && self.workers.is_none()
    }

    /// How many Web Workers the page should evaluate with, if the link says: a setting
    /// of the page, not of the run, so it never enters the parameters, a written link
    /// or a fingerprint.
    pub fn workers(&self) -> Option<u32> {
        self.workers
    }

    /// Whether the link asks for presentation mode (`&present`): a setting of the page,
    /// like `workers`.
    pub fn present(&self) -> bool {
        self.present
    }

    /// Whether the link asks for the view that fits a frame (`&embed`): a setting of the
    /// page, like `present`.
    pub fn embed(&self) -> bool {
        self.embed
    }

    /// Whether it names a seed, any parameter or what the run evolves.
    pub fn names_run(&self) -> bool {
        !self.named.is_empty() || self.mode.is_some()
    }

    /// What the run evolves, if the link says (`mode=`): the paper's experiment, prey
    /// against the fixed predator `against`, or a co-evolution.
    pub fn setup(&self) -> Option<Setup> {
        Some(match self.mode? {
            Mode::Predator => Setup::default(),
            Mode::Prey => Setup::prey_against(self.against?),
            Mode::Coevolve => Setup::Coevolution,
        })
    }

    /// The evolved prey the shared predator is replayed against (`prey=`), if any.
    pub fn prey(&self) -> Option<Chromosome> {
        self.prey
    }

    /// The run keys it names (`seed` and parameter names), in its order.
    pub fn named(&self) -> &[String] {
        &self.named
    }

    /// Whether it names `key` (`seed` or a parameter name).
    pub fn names(&self, key: &str) -> bool {
        self.named.iter().any(|n| n == key)
    }

    /// The seed and parameters (the paper's settings where the link names none).
    pub fn params(&self) -> &Params {
        &self.params
    }

    /// The shared predator, if any.
    pub fn chromosome(&self) -> Option<Chromosome> {
        self.chromosome
    }

    /// The predator the shared one is compared with (`vs=`), if any: both are replayed
    /// side by side from the same start.
    pub fn versus(&self) -> Option<Chromosome> {
        self.versus
    }

    /// Where to replay the predator from, if the link says.
    pub fn start(&self) -> Option<StartChoice> {
        self.start
    }
}

/// `seed=…` (when asked, or when anything differs from the page's opening run) and the
/// changed parameters.
fn run_part(params: &Params, always_seed: bool) -> Vec<String> {
    let changed = params.changed_fields();
    let mut parts = Vec::new();
    if always_seed || params.seed != DEFAULT_SEED || !changed.is_empty() {
        parts.push(format!("seed={}", params.seed));
    }
    for (k, v) in changed {
        parts.push(format!("{}={}", encode(&k), encode(&v)));
    }
    parts
}

/// The link that reproduces a run of `params`: `#seed=…&` and the changed parameters.
pub fn run_link(params: &Params) -> String {
    run_link_of(params, &Setup::default())
}

/// The link that reproduces a run of `params` evolving `setup`: `#seed=…`, then
/// `mode=prey&against=<64 digits>` or `mode=coevolve` (nothing for the paper's
/// experiment), then the changed parameters.
pub fn run_link_of(params: &Params, setup: &Setup) -> String {
    let mut parts = run_part(params, true);
    let mode = match setup {
        Setup::One(Side::Predator { .. }) => None,
        Setup::One(Side::Prey { against }) => Some(format!("mode=prey&against={against}")),
        Setup::Coevolution => Some("mode=coevolve".to_string()),
    };
    if let Some(m) = mode {
        parts.insert(1, m);
    }
    format!("#{}", parts.join("&"))
}

/// The link that opens `chromosome` in the replay from `start`, in the world of `params`.
pub fn predator_link(chromosome: &Chromosome, start: StartChoice, params: &Params) -> String {
    pair_link(chromosome, None, start, params)
}

/// The link that opens `chromosome` and `versus` side by side, both replayed from
/// `start` against the rule prey, in the world of `params`.
pub fn comparison_link(
    chromosome: &Chromosome,
    versus: &Chromosome,
    start: StartChoice,
    params: &Params,
) -> String {
    predator_parts(
        vec![format!("c={chromosome}"), format!("vs={versus}")],
        start,
        params,
    )
}

/// The link that opens `chromosome` in the replay against the evolved prey `prey`
/// (the rule prey when None) from `start`, in the world of `params`.
pub fn pair_link(
    chromosome: &Chromosome,
    prey: Option<&Chromosome>,
    start: StartChoice,
    params: &Params,
) -> String {
    let mut parts = vec![format!("c={chromosome}")];
    if let Some(p) = prey {
        parts.push(format!("prey={p}"));
    }
    predator_parts(parts, start, params)
}

/// `parts`, then the start and the world's seed and changed parameters.
fn predator_parts(mut parts: Vec<String>, start: StartChoice, params: &Params) -> String {
    parts.push(match start {
        StartChoice::Fixed(k) => format!("start={k}"),
        StartChoice::Random => "start=random".to_string(),
    });
    parts.extend(run_part(params, false));
    format!("#{}", parts.join("&"))
}
