//! Shareable links (`docs/url-format.md`): [`formats::Link`] and the three link writers;
//! the core parses, checks and reports every problem of a link.

use super::{js_error, prey_of, Params, Policy};
use crate::formats::{self, Origin};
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

    /// What the link asks of the page, as one plain object ([`formats::LinkView`]:
    /// chromosomes as 64 digits).
    pub fn view(&self) -> Result<JsValue, JsError> {
        super::plain(&self.0.view())
    }

    /// The seed and parameters (the paper's settings where the link names none).
    pub fn params(&self) -> Params {
        Params(self.0.params().clone())
    }
}

/// The link that reproduces a run of `params` (`#seed=…&` and the changed parameters),
/// evolving `mode` (`prey` against the fixed predator `against`, or `coevolve`).
#[wasm_bindgen]
pub fn run_link(
    params: &Params,
    mode: Option<String>,
    against: Option<String>,
) -> Result<String, JsError> {
    Ok(formats::run_link_of(
        &params.0,
        &super::setup(mode, against)?,
    ))
}

/// The link that opens `policy` from fixed start `start` (1-based; undefined: random) in
/// `params`' world; against the evolved prey `prey`, named the best of `generation` of `trial`.
#[wasm_bindgen]
pub fn predator_link(
    policy: &Policy,
    params: &Params,
    start: Option<u32>,
    prey: Option<String>,
    generation: Option<u32>,
    trial: Option<u32>,
) -> Result<String, JsError> {
    let origin = generation
        .zip(trial)
        .map(|(generation, trial)| Origin { generation, trial });
    let link = formats::pair_link(&policy.0, prey_of(prey)?.as_ref(), start.into(), &params.0);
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
    formats::comparison_link(&policy.0, &versus.0, start.into(), &params.0)
}
