//! Shareable links, mirrored for JavaScript: [`formats::Link`] and the three link writers
//! (documented in `docs/url-format.md`). Every method delegates to the core, which
//! parses, checks and reports every problem of a link.

use super::{js_error, Params, Policy};
use crate::cga::chromosome::Chromosome;
use crate::cga::coevolution::Mode;
use crate::formats::{self, StartChoice};
use wasm_bindgen::prelude::*;

/// A parsed link.
#[wasm_bindgen]
#[derive(Clone, Debug)]
pub struct Link(pub(crate) formats::Link);

#[wasm_bindgen]
impl Link {
    /// Parses `location.hash` (with or without the `#`). An empty one is an empty link.
    pub fn parse(hash: &str) -> Result<Link, JsError> {
        formats::Link::parse(hash).map(Link).map_err(|e| {
            let n = e.count();
            let s = if n == 1 { "" } else { "s" };
            js_error(format!("This link was not used ({n} problem{s}): {e}."))
        })
    }

    /// Whether the link says nothing at all.
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }

    /// How many Web Workers the page should evaluate with, if the link says.
    pub fn workers(&self) -> Option<u32> {
        self.0.workers()
    }

    /// Whether it names a seed or parameters.
    pub fn names_run(&self) -> bool {
        self.0.names_run()
    }

    /// The seed and parameters (the paper's settings where the link names none).
    pub fn params(&self) -> Params {
        Params(self.0.params().clone())
    }

    /// The shared predator, if any.
    pub fn policy(&self) -> Option<Policy> {
        self.0.chromosome().map(Policy::of)
    }

    /// The predator the shared one is compared with (`vs=`), if any.
    pub fn versus_policy(&self) -> Option<Policy> {
        self.0.versus().map(Policy::of)
    }

    /// The fixed start (1-based) to replay from, if the link names one.
    pub fn start(&self) -> Option<u32> {
        match self.0.start() {
            Some(StartChoice::Fixed(k)) => Some(k),
            _ => None,
        }
    }

    /// Whether the link asks for presentation mode (`&present`).
    pub fn present(&self) -> bool {
        self.0.present()
    }

    /// What the run evolves, if the link says (`mode=`): `predator`, `prey` or
    /// `coevolve`.
    pub fn mode(&self) -> Option<String> {
        self.0.setup().map(|s| s.mode().name().to_string())
    }

    /// The fixed predator of a prey run (`against=`, 64 digits), if the link gives one.
    pub fn against(&self) -> Option<String> {
        self.0.setup()?.against().map(|c| c.to_string())
    }

    /// The evolved prey the shared predator is replayed against (`prey=`), if any.
    pub fn prey_policy(&self) -> Option<Policy> {
        self.0.prey().map(Policy::of)
    }

    /// Whether the link asks for a random start.
    pub fn random_start(&self) -> bool {
        self.0.start() == Some(StartChoice::Random)
    }

    /// The shared predator's name when the link says whose best it was
    /// (`generation=…&trial=…`): "the best predator of generation 4, trial 1".
    pub fn origin_name(&self) -> Option<String> {
        self.0.origin().map(|o| o.to_string())
    }
}

/// The link that reproduces a run of `params`: `#seed=…&` and the changed parameters;
/// with `mode` (`prey`, with the fixed predator `against`, or `coevolve`) also what it
/// evolves.
#[wasm_bindgen]
pub fn run_link(
    params: &Params,
    mode: Option<String>,
    against: Option<String>,
) -> Result<String, JsError> {
    let mode: Mode = match mode.as_deref() {
        None => Mode::Predator,
        Some(name) => name.parse().map_err(|e| js_error(format!("{e}.")))?,
    };
    let against = match mode {
        Mode::Prey => Some(super::run::against(against.as_deref().unwrap_or_default())?),
        _ => None,
    };
    let setup = mode.setup(against).unwrap_or_default();
    Ok(formats::run_link_of(&params.0, &setup))
}

/// The link that opens `policy` in the replay, from fixed start `start` (1-based) or
/// a random one (undefined), in the world of `params`.
/// With `prey` (64 digits) the link replays the predator against that evolved prey; with
/// `generation` and `trial` (1-based) it says whose best the predator was.
#[wasm_bindgen]
pub fn predator_link(
    policy: &Policy,
    params: &Params,
    start: Option<u32>,
    prey: Option<String>,
    generation: Option<u32>,
    trial: Option<u32>,
) -> Result<String, JsError> {
    let start = start.map_or(StartChoice::Random, StartChoice::Fixed);
    let prey = prey
        .as_deref()
        .map(Chromosome::parse)
        .transpose()
        .map_err(|e| js_error(format!("The prey is not a chromosome: {e}.")))?;
    let origin = generation
        .zip(trial)
        .map(|(generation, trial)| formats::Origin { generation, trial });
    let link = formats::pair_link(&policy.chromosome, prey.as_ref(), start, &params.0);
    Ok(formats::with_origin(link, origin))
}

/// The link that opens `policy` and `versus` side by side, both from fixed start
/// `start` (1-based) or the same random one (undefined), in the world of `params`.
#[wasm_bindgen]
pub fn comparison_link(
    policy: &Policy,
    versus: &Policy,
    params: &Params,
    start: Option<u32>,
) -> String {
    let start = start.map_or(StartChoice::Random, StartChoice::Fixed);
    formats::comparison_link(&policy.chromosome, &versus.chromosome, start, &params.0)
}
