//! A live run saved in parts for the page's IndexedDB store (www/run-store.js): the
//! core's [`RunView`] saving ([`crate::run_view::SavedParts`]), delegated.

use super::{js_error, Run};
use crate::run_view::{self, RunView};
use wasm_bindgen::prelude::*;

/// What a save adds to the store: records parts to append, the trial in progress to
/// replace the stored one (undefined: every trial has finished), and the new mark.
#[wasm_bindgen]
pub struct SavedParts(run_view::SavedParts);

#[wasm_bindgen]
impl SavedParts {
    /// The records parts to append, in order (JSON texts, kept as they are).
    pub fn records(&self) -> Vec<String> {
        self.0.records.clone()
    }

    /// The trial in progress, replacing the stored one (undefined once all finished).
    pub fn current(&self) -> Option<String> {
        self.0.current.clone()
    }

    /// The store's mark after this save: the next save's `since`.
    pub fn mark(&self) -> String {
        self.0.mark.clone()
    }
}

#[wasm_bindgen]
impl Run {
    /// What fixes the run (configuration, seed, setup): the store's header, as JSON.
    pub fn save_header(&self) -> Result<String, JsError> {
        self.0.save_header().map_err(js_error)
    }

    /// What a save adds to a store at the mark `since` (undefined: an empty store).
    pub fn save_delta(&self, since: Option<String>) -> Result<SavedParts, JsError> {
        self.0
            .save_delta(since.as_deref())
            .map(SavedParts)
            .map_err(js_error)
    }

    /// A run saved in parts (header, records parts in order, trial in progress),
    /// continuing exactly where it stopped.
    pub fn restore_parts(
        header: &str,
        records: Vec<String>,
        current: Option<String>,
    ) -> Result<Run, JsError> {
        RunView::restore_parts(header, &records, current.as_deref())
            .map(Run)
            .map_err(js_error)
    }
}
