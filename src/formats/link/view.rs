//! A parsed link as the page reads it: one plain object ([`LinkView`]), the chromosomes
//! as their 64 digits, so the page asks nothing more of the link than its parameters.

use super::{Link, StartChoice};
use serde::Serialize;

/// What a link asks of the page; each field is left out (`None`, `false`) when the link
/// does not say.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize)]
pub struct LinkView {
    /// Whether it names a seed, a parameter or what the run evolves: a run to start.
    pub names_run: bool,
    /// What the run evolves (`predator`, `prey`, `coevolve`), and a prey run's fixed
    /// predator.
    pub mode: Option<&'static str>,
    pub against: Option<String>,
    /// The shared predator, the one it is compared with (`vs=`) and the evolved prey it
    /// is replayed against (`prey=`).
    pub predator: Option<String>,
    pub versus: Option<String>,
    pub prey: Option<String>,
    /// Where to replay from: a fixed start (1-based), or `random_start`.
    pub start: Option<u32>,
    pub random_start: bool,
    /// Whose best the shared predator was: "the best predator of generation 4, trial 1".
    pub origin: Option<String>,
    /// Page settings, not the run's: the worker count and presentation mode.
    pub workers: Option<u32>,
    pub present: bool,
}

impl Link {
    /// The link as the page reads it.
    pub fn view(&self) -> LinkView {
        let digits = |c: Option<crate::cga::chromosome::Chromosome>| c.map(|c| c.to_string());
        let setup = self.setup();
        LinkView {
            names_run: self.names_run(),
            mode: setup.map(|s| s.mode().name()),
            against: digits(setup.and_then(|s| s.against())),
            predator: digits(self.chromosome()),
            versus: digits(self.versus()),
            prey: digits(self.prey()),
            start: match self.start() {
                Some(StartChoice::Fixed(k)) => Some(k),
                _ => None,
            },
            random_start: self.start() == Some(StartChoice::Random),
            origin: self.origin().map(|o| o.to_string()),
            workers: self.workers(),
            present: self.present(),
        }
    }
}
