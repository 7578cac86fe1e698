//! The parameters form's model, [`formats::Params`]: a configuration and a seed changed a
//! field at a time; the core decides what is allowed and says why, naming the field.

use super::js_error;
use crate::formats;
use wasm_bindgen::prelude::*;

/// A configuration and a seed: what the next run will use.
#[wasm_bindgen]
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Params(pub(crate) formats::Params);

#[wasm_bindgen]
impl Params {
    /// The paper's settings with the project's [chosen] values, seed 1.
    #[wasm_bindgen(constructor)]
    pub fn new() -> Params {
        Params::default()
    }

    /// A copy (JavaScript handles are moved into calls that take them by value).
    #[wasm_bindgen(js_name = clone)]
    pub fn duplicate(&self) -> Params {
        self.clone()
    }

    /// Whether both hold the same configuration and seed.
    pub fn equals(&self, other: &Params) -> bool {
        self == other
    }

    /// Sets one field (`population`, `fitness`, `predator_moves.0.forward`, or `seed`)
    /// from its text. Refused values leave everything unchanged and say why.
    pub fn set(&mut self, name: &str, value: &str) -> Result<(), JsError> {
        self.0.set(name, value).map_err(js_error)
    }

    /// One field's current value as text (`mutation_rate` reads `1/300` when it is).
    pub fn get(&self, name: &str) -> Result<String, JsError> {
        self.0.get(name).map_err(js_error)
    }

    /// The seed as decimal text (it is a 64-bit number, beyond JavaScript's exact range).
    pub fn seed(&self) -> String {
        self.0.seed.to_string()
    }

    /// The parameters form's fields (`name`, `label`, `tag`, `hint`, `kind`, `options`,
    /// `min`, `max`: [`crate::config::FieldSchema`]), with their ranges in these settings.
    pub fn schema(&self) -> Result<JsValue, JsError> {
        super::plain(&self.0.config.schema())
    }

    /// The two movement tables as indented JSON, for the advanced text area.
    pub fn movement_tables(&self) -> String {
        self.0.movement_tables()
    }

    /// Replaces both movement tables from that JSON, validated like every field.
    pub fn set_movement_tables(&mut self, json: &str) -> Result<(), JsError> {
        self.0.set_movement_tables(json).map_err(js_error)
    }

    /// A one-line summary: "population 256 · 300 generations · 5 trials · seed 1".
    pub fn summary(&self) -> String {
        self.0.summary()
    }
}
