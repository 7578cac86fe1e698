//! Writing links: the run link (`#seed=…`, the mode and the changed parameters) and
//! the predator links (`#c=…`, with a prey or a predator to compare with, and the
//! start), each reading back as the same [`super::Link`].

use super::{Origin, StartChoice};
use crate::cga::chromosome::Chromosome;
use crate::cga::coevolution::Setup;
use crate::cga::side::Side;
use crate::formats::params::{Params, DEFAULT_SEED};
use percent_encoding::{utf8_percent_encode, AsciiSet, NON_ALPHANUMERIC};

/// Everything but RFC 3986's unreserved characters is escaped, so a value never ends a
/// pair (`&`, `=`) or the fragment, and reads back unchanged.
const ESCAPED: &AsciiSet = &NON_ALPHANUMERIC
    .remove(b'-')
    .remove(b'.')
    .remove(b'_')
    .remove(b'~');

fn encode(s: &str) -> String {
    utf8_percent_encode(s, ESCAPED).to_string()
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
    let mode = setup.mode().name();
    match setup {
        Setup::One(Side::Predator { .. }) => {}
        Setup::One(Side::Prey { against }) => {
            parts.insert(1, format!("mode={mode}&against={against}"))
        }
        Setup::Coevolution => parts.insert(1, format!("mode={mode}")),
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

/// `link` (a predator link) with the generation and trial its predator was the best of.
pub fn with_origin(link: String, origin: Option<Origin>) -> String {
    match origin {
        Some(o) => format!("{link}&{}", o.part()),
        None => link,
    }
}
