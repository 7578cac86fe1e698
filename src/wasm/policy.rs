//! A control program as the page shows it: a chromosome's 64 movement codes, one per
//! state (8 obstacle × 8 target situations, Table 2), as octal text, edited cell by cell.

use super::js_error;
use crate::cga::chromosome::Chromosome;
use wasm_bindgen::prelude::*;

/// A chromosome handle.
#[wasm_bindgen]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Policy(pub(crate) Chromosome);

#[wasm_bindgen]
impl Policy {
    /// Reads 64 octal digits (spaces allowed, as in the paper's Figure 4).
    pub fn parse(text: &str) -> Result<Policy, JsError> {
        Chromosome::parse(text)
            .map(Policy)
            .map_err(|e| js_error(format!("This is not a chromosome: {e}.")))
    }

    /// The 64 octal digits.
    pub fn text(&self) -> String {
        self.0.to_string()
    }

    /// The 64 movement codes, by state (a `Uint8Array`).
    pub fn blocks(&self) -> Vec<u8> {
        self.0.blocks().to_vec()
    }

    /// The movement code for `state` (8·obstacle + target).
    pub fn action(&self, state: usize) -> Result<u8, JsError> {
        self.0.checked_action(state).map_err(js_error)
    }

    /// Sets the movement for `state`.
    pub fn set_action(&mut self, state: usize, code: u8) -> Result<(), JsError> {
        self.0.edit(state, code).map_err(js_error)
    }

    /// Moves `state` to the next movement (`step` = 1) or the previous one (`step` =
    /// -1) in Table 1's order; returns the new code.
    pub fn cycle(&mut self, state: usize, step: i32) -> Result<u8, JsError> {
        self.0.cycle(state, step).map_err(js_error)
    }

    /// A copy.
    #[wasm_bindgen(js_name = clone)]
    pub fn duplicate(&self) -> Policy {
        *self
    }

    pub fn equals(&self, other: &Policy) -> bool {
        self == other
    }
}
