//! A live run saved in parts for the page's IndexedDB store (www/run-store.js): the
//! core's [`RunView`] saving ([`crate::run_view::SavedParts`]), delegated.

use super::{js_error, Run};
use crate::run_view::RunView;
use wasm_bindgen::prelude::*;

#[wasm_bindgen]
impl Run {
    /// What fixes the run (configuration, seed, setup): the store's header, as JSON.
    pub fn save_header(&self) -> Result<String, JsError> {
        self.0.save_header().map_err(js_error)
    }

    /// What a save adds to a store at the mark `since` (undefined: an empty store), as a
    /// plain object ([`SavedParts`](crate::run_view::SavedParts)): `records`, the parts to append
    /// in order; `current`, the trial in progress replacing the stored one (undefined once
    /// all finished); `mark`, the store's mark after it (the next save's `since`).
    pub fn save_delta(&self, since: Option<String>) -> Result<JsValue, JsError> {
        let parts = self.0.save_delta(since.as_deref()).map_err(js_error)?;
        super::plain(&parts)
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
