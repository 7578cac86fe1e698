//! Shareable links: the part of the page's URL after `#` (documented in
//! `docs/url-format.md`), read and written the same way by the page and by `cga`.
//!
//! - `#seed=<n>[&<parameter>=<value>…]` sets up a run that reproduces exactly (the same
//!   fingerprint, docs/model.md section 8), naming only the parameters that differ from
//!   the paper's settings;
//! - `#c=<64 octal digits>[&start=<k>|random]` opens a predator in its replay, in the
//!   world of the seed and parameters the link may also name; with `&prey=<64 digits>`
//!   it replays that predator against an evolved prey (docs/model.md section 10);
//!   `&generation=<g>&trial=<t>` says it is the best predator of generation g of trial t
//!   of the run that shared it (`link/origin.rs`), and the page names it so;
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
//! `obstacle_near`). Every problem is reported ([`LinkProblem`], `link/problem.rs`), and
//! a link with any is not used at all. Links are written by [`run_link`],
//! [`predator_link`] and their kin (`link/write.rs`), and read back the same.

mod origin;
mod problem;
mod view;
mod write;

pub use origin::Origin;
pub use problem::{LinkError, LinkProblem, MAX_LISTED};
pub use view::LinkView;
pub use write::{comparison_link, pair_link, predator_link, run_link, run_link_of, with_origin};

use super::params::Params;
use crate::cga::chromosome::Chromosome;
use crate::cga::coevolution::{Mode, Setup};
use crate::config::Config;
use percent_encoding::percent_decode_str;

/// Longer fragments are refused outright.
pub const MAX_LINK: usize = 8_000;

/// The link format's version (`v=1`).
pub const VERSION: &str = "1";

/// Where a shared predator is replayed from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StartChoice {
    /// A fixed start position of the trial, 1-based.
    Fixed(u32),
    /// A start drawn at random when the link is opened.
    Random,
}

impl From<Option<u32>> for StartChoice {
    /// A fixed start (1-based) when one is given, else a random one.
    fn from(start: Option<u32>) -> StartChoice {
        start.map_or(StartChoice::Random, StartChoice::Fixed)
    }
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
    /// `generation` and `trial` as given, read into `origin` once all keys are in.
    generation: Option<u32>,
    trial: Option<u32>,
    /// The generation and trial the predator `c` was the best of, if the link says.
    origin: Option<Origin>,
}

/// The most Web Workers a link may ask for: each compiles the wasm and holds its memory,
/// and 64 of them kept the page's thread busy about 2 s as they started.
pub const MAX_WORKERS: u32 = 16;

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
                "c",
                "start",
                "generation",
                "trial",
                "vs",
                "v",
                "workers",
                "present",
                "embed",
                "mode",
                "against",
                "prey",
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
        // (A `generation` or `trial` that is no number is reported once, as that.)
        if !problems
            .iter()
            .any(|p| matches!(p, LinkProblem::OriginNumber { .. }))
        {
            match Origin::read(
                link.generation,
                link.trial,
                link.chromosome.is_some(),
                &link.params.config,
            ) {
                Ok(origin) => link.origin = origin,
                Err(p) => problems.push(p),
            }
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
                self.mode = Some(value.parse().map_err(LinkProblem::Mode)?);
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
            "generation" => {
                self.generation = Some(Origin::number("generation", value)?);
                Ok(())
            }
            "trial" => {
                self.trial = Some(Origin::number("trial", value)?);
                Ok(())
            }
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
        self.mode?.setup(self.against)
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

    /// The generation and trial the shared predator was the best of, if the link says.
    pub fn origin(&self) -> Option<Origin> {
        self.origin
    }
}
