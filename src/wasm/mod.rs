//! The browser binding: a thin facade over the core for the JavaScript shell in `www/`.
//! Each handle wraps a core type and delegates to it, turning its errors into sentences;
//! what it reads comes as one plain object of a core type (`Run.status()`, `Link.view()`,
//! `constants()`). The rules, formats and checks are the core's, where native tests, the
//! CLI and `npm run fuzz` reach them; what only the browser has stays here: its clock
//! (the time budgets of `Run.advance`, `CiaoGrid.advance`), its random seed, its canvas.
//! - [`Params`], [`Link`]: a configuration and seed being edited; a shareable link;
//! - [`Run`] ([`crate::run_view::RunView`]): a live or opened run, evaluated in Web
//!   Workers ([`Batch`], [`BatchEvaluator`], [`TrialRunner`]) and saved in parts;
//! - [`World`], [`Replay`], [`Policy`], [`CiaoGrid`]: a trial's fixed starts, an episode,
//!   a chromosome as the paper's 8×8 states, a co-evolution's CIAO matrix;
//! - [`ArenaView`] paints the core's arena scene; [`draw_figure5`], [`CiaoGrid::draw`]
//!   and [`SweepBands`] draw with plotters-canvas.

mod arena_view;
mod bands;
mod batch;
mod ciao;
mod link;
mod params;
mod plot;
mod policy;
mod run;
mod trial;
mod world;

pub use arena_view::ArenaView;
pub use bands::SweepBands;
pub use batch::{Batch, BatchEvaluator};
pub use ciao::CiaoGrid;
pub use link::{comparison_link, predator_link, run_link, Link};
pub use params::Params;
pub use plot::{draw_figure5, figure5_numbers, figure5_svg};
pub use policy::Policy;
pub use run::{file_bytes, FileBuilder, Run};
pub use trial::TrialRunner;
pub use world::{Replay, World};

use crate::cga::chromosome::Chromosome;
use crate::cga::coevolution::{Mode, Setup};
use crate::cga::side::Role;
use wasm_bindgen::prelude::{wasm_bindgen, JsValue};
use wasm_bindgen::JsError;

/// The names and limits the page's controls are written from, as one plain object
/// ([`Constants`](crate::run_view::Constants)).
#[wasm_bindgen]
pub fn constants() -> Result<JsValue, JsError> {
    plain(&crate::run_view::Constants::default())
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

/// A fresh seed (decimal text: a u64 is past JavaScript's numbers) from the browser's
/// secure random numbers: only the seed is random, the run it starts is fixed by it.
#[wasm_bindgen]
pub fn random_seed() -> Result<String, JsError> {
    let mut bytes = [0u8; 8];
    getrandom::fill(&mut bytes)
        .map_err(|e| js_error(format!("No random seed is available here: {e}.")))?;
    Ok(u64::from_le_bytes(bytes).to_string())
}

/// A population's role as the page names it (`predator` when left out).
fn role(name: Option<&str>) -> Result<Role, JsError> {
    let role = name.map_or(Ok(Role::Predator), str::parse);
    role.map_err(|e| js_error(format!("{e}.")))
}

/// What a run evolves, by the page's names: `mode` (`predator` when left out) and a
/// prey run's fixed predator `against` (64 digits).
fn setup(mode: Option<String>, against: Option<String>) -> Result<Setup, JsError> {
    let mode = mode.as_deref().map_or(Ok(Mode::Predator), str::parse);
    let mode: Mode = mode.map_err(|e| js_error(format!("{e}.")))?;
    let digits = against.as_deref().unwrap_or_default();
    let against = match mode {
        Mode::Prey => Some(Chromosome::parse(digits).map_err(|e| {
            js_error(format!(
                "The predator to evolve against is not a chromosome: {e}."
            ))
        })?),
        _ => None,
    };
    Ok(mode.setup(against).unwrap_or_default())
}

/// An evolved prey from its 64 digits, when given.
fn prey_of(digits: Option<String>) -> Result<Option<Chromosome>, JsError> {
    let prey = digits.map(|d| Chromosome::parse(&d)).transpose();
    prey.map_err(|e| js_error(format!("The prey is not a chromosome: {e}.")))
}

/// The arena's drawing options from the page's plain object ([`Options`](crate::scene::arena::Options)).
fn options_of(options: JsValue) -> Result<crate::scene::arena::Options, JsError> {
    let options = serde_wasm_bindgen::from_value(options);
    options.map_err(|e| js_error(format!("The arena's options cannot be read: {e}.")))
}

/// A core value as a plain JavaScript object.
fn plain(value: &impl serde::Serialize) -> Result<JsValue, JsError> {
    serde_wasm_bindgen::to_value(value).map_err(js_error)
}

/// A readable JavaScript error from anything that displays.
fn js_error(message: impl std::fmt::Display) -> JsError {
    JsError::new(&message.to_string())
}

/// Milliseconds from the page's clock (0 outside a window: no time budget there).
fn now_ms() -> f64 {
    web_sys::window()
        .and_then(|w| w.performance())
        .map_or(0.0, |p| p.now())
}
