//! The browser binding: a thin facade over the core for the JavaScript shell in `www/`,
//! mirroring its types. Each handle wraps a core type, delegates to it and turns its
//! errors into sentences a person can read; the rules, formats and checks are the
//! core's, where native tests, the CLI and `npm run fuzz` reach them. What only the
//! browser has stays here: its clock (the time budgets of [`Run::advance`] and
//! [`CiaoGrid::advance`]), its random seed, and its canvas.
//! - [`Params`]: [`formats::Params`](crate::formats::Params), a configuration and a seed
//!   being edited, with the form's [schema](crate::config::FIELDS);
//! - [`Run`]: [`RunView`](crate::run_view::RunView), a live experiment or an opened run
//!   file; evaluated in Web Workers batch by batch ([`Batch`], [`BatchEvaluator`]: the
//!   [worker wire format](crate::formats::batch)) or a whole trial in each
//!   ([`TrialRunner`]: [`SharedTrial`](crate::cga::trial::SharedTrial)); saved in
//!   parts ([`SavedParts`]) as it runs;
//! - [`World`] and [`Replay`]: one trial's fixed start positions and a recorded
//!   episode of one predator, for the arena view and the policy table;
//! - [`Policy`]: a chromosome read and edited as the 8×8 table of the paper's states;
//! - [`CiaoGrid`]: [`GrowingCiao`](crate::cga::ciao::GrowingCiao), a co-evolution's CIAO
//!   matrix growing cell by cell;
//! - [`Link`]: [`formats::Link`](crate::formats::Link), the shareable `#…` URL forms
//!   (see `docs/url-format.md`).
//!
//! Rendering lives apart from simulation: [`ArenaView`] draws a replay frame with
//! `CanvasRenderingContext2d`, [`draw_figure5`] draws [`crate::figure5`] on a canvas,
//! and [`SweepBands`] a sweep's bands file on the same canvas.
//! Bulk data crosses to JavaScript as typed arrays (`Vec<u8>`/`Vec<u32>` become
//! `Uint8Array`/`Uint32Array`) or plain numbers, never as JSON per frame.

mod arena_view;
mod bands;
mod batch;
mod ciao;
mod link;
mod params;
mod plot;
mod policy;
mod run;
mod saving;
mod trial;
mod work;
mod world;

pub use arena_view::ArenaView;
pub use bands::SweepBands;
pub use batch::{Batch, BatchEvaluator};
pub use ciao::CiaoGrid;
pub use link::{comparison_link, predator_link, run_link, Link};
pub use params::Params;
pub use plot::{draw_figure5, figure5_numbers, figure5_svg};
pub use policy::Policy;
pub use run::{run_file_bytes, Run, RunBuilder};
pub use saving::SavedParts;
pub use trial::TrialRunner;
pub use world::{Replay, World};

use crate::cga::side::Role;
use wasm_bindgen::prelude::{wasm_bindgen, JsValue};
use wasm_bindgen::JsError;

/// The names and limits the page's controls are written from, as one plain object
/// ([`Constants`](crate::run_view::Constants)).
#[wasm_bindgen]
pub fn constants() -> Result<JsValue, JsError> {
    serde_wasm_bindgen::to_value(&crate::run_view::Constants::default()).map_err(js_error)
}

/// Whether `text` is a run fingerprint's text form (16 lower-case hex digits).
#[wasm_bindgen]
pub fn is_fingerprint(text: &str) -> bool {
    crate::cga::fingerprint::is_hex(text)
}

/// Untrusted text (a file's name, a saved note) as a message shows it: control and
/// invisible characters written as `\u{..}`, and past `limit` (200) characters cut.
#[wasm_bindgen]
pub fn shown_within(text: &str, limit: Option<usize>) -> String {
    crate::quote::shown_within(text, limit.unwrap_or(200))
}

/// A population's role as the page names it (`predator` when left out).
fn role(name: Option<&str>) -> Result<Role, JsError> {
    name.map_or(Ok(Role::Predator), |n| {
        n.parse().map_err(|e| js_error(format!("{e}.")))
    })
}

/// A fresh seed for a new run, from the browser's secure random numbers (decimal text:
/// a u64 does not fit a JavaScript number). Only this choice of seed is random; the
/// run it starts is fixed by it, bit for bit.
#[wasm_bindgen]
pub fn random_seed() -> Result<String, JsError> {
    let mut bytes = [0u8; 8];
    getrandom::fill(&mut bytes)
        .map_err(|e| js_error(format!("No random seed is available here: {e}.")))?;
    Ok(u64::from_le_bytes(bytes).to_string())
}

/// A readable JavaScript error from anything that displays.
fn js_error(message: impl std::fmt::Display) -> JsError {
    JsError::new(&message.to_string())
}

/// Milliseconds from the page's high-resolution clock (0 outside a window, so a test
/// harness without one still runs, just without a time budget).
fn now_ms() -> f64 {
    web_sys::window()
        .and_then(|w| w.performance())
        .map_or(0.0, |p| p.now())
}
