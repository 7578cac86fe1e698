//! What a command runs, from its flags and a `--link`: the seed and parameters, the
//! chromosome and the start.
//!
//! A link (the part of the page's address after `#`, or the whole address) is read by
//! the same code as the page's ([`predator_cga::formats::link`]), and it supplies what
//! it names: `seed`, any parameter, `c` (the chromosome) and `start` (a fixed start
//! position of its world). Flags may add what the link does not name; a flag that gives
//! something the link names too is refused with both named, so a link always means what
//! it means in the page. Keys a command has no use for are not used: `experiment` runs
//! the link's world whatever predator it names, and `evaluate` scores from `--starts`
//! or `--positions`, not from the link's start.

use crate::error::CliError;
use crate::input;
use predator_cga::cga::coevolution::Setup as Evolves;
use predator_cga::cga::side::Side;
use predator_cga::cga::trial::Trial;
use predator_cga::formats::{Link, Params, StartChoice};
use predator_cga::quote::shown;
use predator_cga::world::episode::PreyController;
use predator_cga::{Chromosome, Model, Start};

/// The flags that make up a run's parameters.
pub struct Flags<'a> {
    pub link: Option<&'a str>,
    pub seed: Option<u64>,
    pub set: &'a [String],
    pub fitness: Option<&'a str>,
    pub trials: Option<u32>,
    pub generations: Option<u32>,
}

/// Which predator of a comparison link a command takes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Pick {
    /// The shared predator (`c=`).
    C,
    /// The predator it is compared with (`vs=`).
    Vs,
}

impl Pick {
    fn name(self) -> &'static str {
        match self {
            Pick::C => "c",
            Pick::Vs => "vs",
        }
    }
}

/// The parameters a command runs with, and the link they came from.
pub struct Setup {
    pub params: Params,
    pub link: Option<Link>,
}

fn conflict(flag: &str, what: &str, link_has: &str) -> CliError {
    CliError::usage(format!(
        "{flag} and --link both give {what} (the link has {link_has}); give only one of them"
    ))
}

impl Setup {
    /// The link's parameters (the paper's settings without one), then `--set` in order,
    /// `--fitness`, `--trials`, `--generations` and `--seed`, validated once as a whole.
    pub fn new(flags: &Flags) -> Result<Setup, CliError> {
        let link = flags
            .link
            .map(|text| {
                Link::parse_required(text).map_err(|e| CliError::usage(format!("--link: {e}")))
            })
            .transpose()?;
        let mut params = link
            .as_ref()
            .map_or_else(Params::paper, |l| l.params().clone());
        let named = |key: &str| -> Option<String> {
            let link = link.as_ref().filter(|l| l.names(key))?;
            Some(format!(
                "{key}={}",
                link.params().get(key).unwrap_or_default()
            ))
        };
        for assignment in flags.set {
            let name = assignment.split_once('=').map(|(n, _)| n.trim());
            if let Some(has) = name.and_then(named) {
                let what = name.unwrap_or_default();
                return Err(conflict(
                    &format!("--set {}", shown(assignment)),
                    what,
                    &has,
                ));
            }
            input::apply_set(&mut params, assignment)?;
        }
        let overrides = [
            ("--fitness", "fitness", flags.fitness.map(str::to_string)),
            ("--trials", "trials", flags.trials.map(|n| n.to_string())),
            (
                "--generations",
                "generations",
                flags.generations.map(|n| n.to_string()),
            ),
        ];
        for (flag, key, value) in &overrides {
            let Some(value) = value else { continue };
            if let Some(has) = named(key) {
                return Err(conflict(&format!("{flag} {value}"), key, &has));
            }
            params
                .assign(key, value)
                .map_err(|e| CliError::usage(format!("{flag} {value}: {e}")))?;
        }
        if let Some(seed) = flags.seed {
            if let Some(has) = named("seed") {
                return Err(conflict(&format!("--seed {seed}"), "the seed", &has));
            }
            params.seed = seed;
        }
        params.validate().map_err(|e| {
            let field = e.field();
            let by_set = flags.set.iter().find(|a| {
                a.split_once('=')
                    .is_some_and(|(name, _)| name.trim() == field)
            });
            let by_flag = overrides
                .iter()
                .find(|(_, key, value)| *key == field && value.is_some());
            match (by_set, by_flag) {
                (_, Some((flag, _, Some(value)))) => {
                    CliError::usage(format!("{flag} {value}: {e}"))
                }
                (Some(a), _) => CliError::usage(format!("--set {}: {e}", shown(a))),
                _ => CliError::usage(e.to_string()),
            }
        })?;
        Ok(Setup { params, link })
    }

    /// What the link's run evolves (`mode=`), checked against the command that runs it
    /// (`command` names it, `wanted` is what it evolves: `None` for the prey against
    /// any predator): a link for another command is refused, naming the right one.
    pub fn check_mode(&self, command: &str, wanted: Option<Evolves>) -> Result<(), CliError> {
        let Some(linked) = self.link.as_ref().and_then(Link::setup) else {
            return Ok(());
        };
        let matches = match wanted {
            Some(w) => linked == w,
            None => matches!(linked, Evolves::One(Side::Prey { .. })),
        };
        if matches {
            return Ok(());
        }
        let right = match linked {
            Evolves::Coevolution => "cga coevolve",
            Evolves::One(Side::Prey { .. }) => "cga evolve-prey",
            Evolves::One(Side::Predator { .. }) => "cga experiment",
        };
        Err(CliError::usage(format!(
            "--link: the link's run is for {right} (its mode), not {command}"
        )))
    }

    /// The fixed predator of `--against` or of the link's `against` (with `mode=prey`).
    pub fn against(&self, flag: Option<&str>) -> Result<Chromosome, CliError> {
        let linked = match self.link.as_ref().and_then(Link::setup) {
            Some(Evolves::One(Side::Prey { against })) => Some(against),
            _ => None,
        };
        match (flag, linked) {
            (Some(_), Some(c)) => Err(conflict(
                "--against",
                "the predator to evolve against",
                &format!("against={c}"),
            )),
            (Some(text), None) => crate::opponent::predator(text),
            (None, Some(c)) => Ok(c),
            (None, None) => Err(CliError::usage(
                "give --against DIGITS, or a --link that names one (mode=prey&against=…)",
            )),
        }
    }

    /// The prey of `--prey` or of the link's `prey` (the rule prey without either).
    pub fn prey(&self, flag: Option<&str>) -> Result<PreyController, CliError> {
        let linked = self.link.as_ref().and_then(Link::prey);
        match (flag, linked) {
            (Some(_), Some(c)) => Err(conflict("--prey", "the prey", &format!("prey={c}"))),
            (None, Some(c)) => Ok(PreyController::Evolved(c)),
            (flag, None) => crate::opponent::prey(flag),
        }
    }

    /// The chromosome of `--chromosome` or of the link's `c`; of a comparison link
    /// (`c=…&vs=…`), the one `--pick` names.
    pub fn chromosome(
        &self,
        flag: Option<&str>,
        pick: Option<Pick>,
    ) -> Result<Chromosome, CliError> {
        let link = self.link.as_ref();
        let linked = link.and_then(Link::chromosome);
        match (link.and_then(Link::versus), pick) {
            (Some(_), None) => {
                return Err(CliError::usage(
                    "--link compares two predators (c=… and vs=…); add --pick c or --pick vs \
                     to say which one",
                ))
            }
            (Some(vs), Some(Pick::Vs)) => return Ok(vs),
            (None, Some(p)) => {
                return Err(CliError::usage(format!(
                    "--pick {}: only a comparison link (c=…&vs=…) has two predators to pick from",
                    p.name()
                )))
            }
            _ => {}
        }
        match (flag, linked) {
            (Some(_), Some(c)) => Err(conflict(
                "--chromosome",
                "the chromosome",
                &format!("c={c}"),
            )),
            (Some(text), None) => input::chromosome(text),
            (None, Some(c)) => Ok(c),
            (None, None) => Err(CliError::usage(
                "give --chromosome DIGITS, or a --link that names one (c=…)",
            )),
        }
    }

    /// The start of `--start px,py,ph,qx,qy,qh`, or the link's fixed start `k` (the k-th
    /// fixed start position of the first trial of its seed and parameters, as the page
    /// replays it), or fixed start 1 when a link names none (as the page does).
    pub fn replay_start(&self, model: &Model, flag: Option<&str>) -> Result<Start, CliError> {
        let linked = self.link.as_ref().map(|l| l.start());
        let k = match (flag, linked) {
            (Some(_), Some(Some(StartChoice::Fixed(k)))) => {
                return Err(conflict("--start", "the start", &format!("start={k}")))
            }
            (Some(text), _) => return input::start_argument(model, text),
            (None, Some(Some(StartChoice::Random))) => {
                return Err(CliError::usage(
                    "--link: start=random names no particular start (the page draws one as it \
                     opens the link); give --start px,py,ph,qx,qy,qh",
                ))
            }
            (None, Some(Some(StartChoice::Fixed(k)))) => k,
            (None, Some(None)) => 1,
            (None, None) => {
                return Err(CliError::usage(
                    "give --start px,py,ph,qx,qy,qh, or a --link that names a start (start=K)",
                ))
            }
        };
        let config = &self.params.config;
        let trial = Trial::new(config.clone(), self.params.seed)?;
        trial
            .fixed_starts()
            .get(k as usize - 1)
            .copied()
            .ok_or_else(|| {
                // Only a link naming no start gets here: Link::parse checks a named one.
                CliError::usage(format!(
                    "--link names no start and its world has no fixed start {k} \
                     (fixed_positions={}); give --start px,py,ph,qx,qy,qh",
                    config.fixed_positions
                ))
            })
    }
}
