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
pub use batch::{result_fields, start_fields, Batch, BatchEvaluator};
pub use ciao::CiaoGrid;
pub use link::{comparison_link, predator_link, run_link, Link};
pub use params::Params;
pub use plot::{draw_figure5, figure5_numbers, figure5_svg};
pub use policy::{
    predator_action_names, prey_action_names, prey_band_names, prey_sector_names,
    prey_state_reachable, situation_names, situation_plain_names, Policy,
};
pub use run::{file_bytes, paper_generations, FileBuilder, Run};
pub use saving::SavedParts;
pub use trial::TrialRunner;
pub use world::{Replay, Score, World};

use crate::cga::coevolution::Mode;
use crate::cga::side::Role;
use wasm_bindgen::prelude::wasm_bindgen;
use wasm_bindgen::JsError;

/// What a run can evolve, by name (`Run.mode()`, a link's `mode=`), in the order the
/// page offers them: `predator`, `prey`, `coevolve`.
#[wasm_bindgen]
pub fn mode_names() -> Vec<String> {
    Mode::names().map(String::from).to_vec()
}

/// The most Web Workers the page evaluates with (a link's `workers=` too).
#[wasm_bindgen]
pub fn max_workers() -> u32 {
    crate::formats::link::MAX_WORKERS
}

/// Whether `text` is a run fingerprint's text form (16 lower-case hex digits).
#[wasm_bindgen]
pub fn is_fingerprint(text: &str) -> bool {
    crate::cga::fingerprint::is_hex(text)
}

/// Untrusted `text` as a message shows it: control characters escaped, and past
/// `limit` characters cut (see [`crate::quote`]).
#[wasm_bindgen]
pub fn shown_within(text: &str, limit: usize) -> String {
    crate::quote::shown_within(text, limit)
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

/// Untrusted text (an opened file's name) as the page shows it: control and invisible
/// characters (a right-to-left override) written as `\u{..}` and a long text cut, the
/// way every message of the core quotes ([`crate::quote::shown_within`]).
#[wasm_bindgen::prelude::wasm_bindgen]
pub fn shown_text(text: &str) -> String {
    crate::quote::shown_within(text, 200)
}

/// The most bytes a run file may have (50 MiB): the page refuses a larger file before
/// reading it, and no run may start whose file could be larger.
#[wasm_bindgen::prelude::wasm_bindgen]
pub fn max_run_file_bytes() -> f64 {
    crate::formats::run_size::MAX_RUN_FILE_BYTES as f64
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
