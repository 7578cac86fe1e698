//! Where a shared predator came from: `generation=<g>&trial=<t>` beside `c=` says it is
//! the best predator of generation g of trial t (1-based) of the run that shared it, so
//! the page that opens the link names it so, as the page that shared it did.

use super::LinkProblem;
use crate::config::Config;
use std::fmt;

/// The generation and trial (1-based) a shared predator was the best of.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Origin {
    pub generation: u32,
    pub trial: u32,
}

impl Origin {
    /// The link's keys for it: `generation=<g>&trial=<t>`.
    pub fn part(&self) -> String {
        format!("generation={}&trial={}", self.generation, self.trial)
    }

    /// An origin from the link's `generation` and `trial` values (both or neither), checked
    /// against the run's configuration and the presence of a chromosome to name.
    pub(super) fn read(
        generation: Option<u32>,
        trial: Option<u32>,
        chromosome: bool,
        config: &Config,
    ) -> Result<Option<Origin>, LinkProblem> {
        let (generation, trial) = match (generation, trial) {
            (None, None) => return Ok(None),
            (Some(generation), Some(trial)) => (generation, trial),
            _ => return Err(LinkProblem::OriginHalf),
        };
        if !chromosome {
            return Err(LinkProblem::OriginWithoutChromosome);
        }
        if generation > config.generations || trial == 0 || trial > config.trials {
            return Err(LinkProblem::OriginPastEnd {
                generation,
                trial,
                generations: config.generations,
                trials: config.trials,
            });
        }
        Ok(Some(Origin { generation, trial }))
    }

    /// A `generation` or `trial` value: a whole number.
    pub(super) fn number(key: &'static str, value: &str) -> Result<u32, LinkProblem> {
        value.parse().map_err(|_| LinkProblem::OriginNumber {
            key,
            value: value.to_string(),
        })
    }
}

/// Its name, as captions give it: "the best predator of generation 4, trial 1".
impl fmt::Display for Origin {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "the best predator of generation {}, trial {}",
            self.generation, self.trial
        )
    }
}
