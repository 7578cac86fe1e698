//! The parameters form's model: a configuration and a seed, changed one field at a time.
//!
//! Every change goes through [`Config::set`], which parses and validates it, so the
//! page never decides on its own what is allowed; a refused value leaves the
//! parameters as they were and comes back as a sentence naming the field.

use super::js_error;
use crate::config::{Config, ConfigError, Movement};
use serde::{Deserialize, Serialize};
use wasm_bindgen::prelude::*;

/// The seed of the paper-settings run the page opens with.
pub const DEFAULT_SEED: u64 = 1;

/// A configuration and a seed: what the next run will use.
#[wasm_bindgen]
#[derive(Clone, Debug, PartialEq)]
pub struct Params {
    pub(crate) config: Config,
    pub(crate) seed: u64,
}

/// The movement tables as the advanced text area shows them.
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct MovementTables {
    predator_moves: [Movement; 8],
    prey_moves: [Movement; 8],
}

impl Default for Params {
    fn default() -> Self {
        Params {
            config: Config::paper(),
            seed: DEFAULT_SEED,
        }
    }
}

impl Params {
    pub(crate) fn from_parts(config: Config, seed: u64) -> Self {
        Params { config, seed }
    }

    pub(crate) fn config(&self) -> &Config {
        &self.config
    }

    /// Sets one field from text, as a typed error (for link parsing).
    pub(crate) fn try_set(&mut self, name: &str, value: &str) -> Result<(), ConfigError> {
        if name == "seed" {
            self.seed = parse_seed(value)?;
            return Ok(());
        }
        let value = value.trim();
        // "1/300" reads like the paper; Config::set wants the number itself.
        if let Some((a, b)) = value.split_once('/') {
            let (a, b) = (a.trim().parse::<f64>(), b.trim().parse::<f64>());
            return match (a, b) {
                (Ok(a), Ok(b)) if b != 0.0 => self.config.set(name, &format!("{}", a / b)),
                _ => Err(ConfigError::new(
                    name,
                    format!("'{value}' is not a number or a fraction like 1/300"),
                )),
            };
        }
        self.config.set(name, value)
    }

    /// The non-default fields as (dotted name, text value), in the configuration's order.
    pub(crate) fn changed_fields(&self) -> Vec<(String, String)> {
        let (Ok(now), Ok(paper)) = (
            serde_json::to_value(&self.config),
            serde_json::to_value(Config::paper()),
        ) else {
            return Vec::new();
        };
        let mut out = Vec::new();
        diff("", &now, &paper, &mut out);
        out
    }
}

fn diff(
    prefix: &str,
    a: &serde_json::Value,
    b: &serde_json::Value,
    out: &mut Vec<(String, String)>,
) {
    use serde_json::Value;
    let join = |k: &str| {
        if prefix.is_empty() {
            k.to_string()
        } else {
            format!("{prefix}.{k}")
        }
    };
    match (a, b) {
        (Value::Object(x), Value::Object(y)) => {
            for (k, v) in x {
                diff(&join(k), v, y.get(k).unwrap_or(&Value::Null), out);
            }
        }
        (Value::Array(x), Value::Array(y)) => {
            for (i, v) in x.iter().enumerate() {
                diff(
                    &join(&i.to_string()),
                    v,
                    y.get(i).unwrap_or(&Value::Null),
                    out,
                );
            }
        }
        _ if a != b => out.push((prefix.to_string(), text_of(a))),
        _ => {}
    }
}

/// A JSON leaf as the text a person types (numbers in their shortest exact form).
fn text_of(v: &serde_json::Value) -> String {
    match v {
        serde_json::Value::String(s) => s.clone(),
        serde_json::Value::Number(n) => match (n.as_u64(), n.as_f64()) {
            (Some(u), _) => u.to_string(),
            (None, Some(f)) => format!("{f}"),
            _ => n.to_string(),
        },
        other => other.to_string(),
    }
}

fn parse_seed(value: &str) -> Result<u64, ConfigError> {
    value.trim().parse::<u64>().map_err(|_| {
        ConfigError::new(
            "seed",
            format!("'{value}' is not a whole number from 0 to {}", u64::MAX),
        )
    })
}

#[wasm_bindgen]
impl Params {
    /// The paper's settings with the project's [chosen] values, seed 1.
    #[wasm_bindgen(constructor)]
    pub fn new() -> Params {
        Params::default()
    }

    /// The same as `new()`: the "Paper settings" preset.
    pub fn paper() -> Params {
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
        self.try_set(name, value).map_err(js_error)
    }

    /// One field's current value as text (`mutation_rate` reads `1/300` when it is).
    pub fn get(&self, name: &str) -> Result<String, JsError> {
        if name == "seed" {
            return Ok(self.seed.to_string());
        }
        let node = &self.config.get(name).map_err(js_error)?;
        if let Some(v) = node.as_f64().filter(|v| *v > 0.0 && *v < 1.0) {
            let n = (1.0 / v).round();
            if n <= 1e9 && 1.0 / n == v {
                return Ok(format!("1/{n}"));
            }
        }
        Ok(text_of(node))
    }

    /// The seed as decimal text (it is a 64-bit number, beyond JavaScript's exact range).
    pub fn seed(&self) -> String {
        self.seed.to_string()
    }

    /// Every settable field's dotted name.
    pub fn names() -> Vec<String> {
        let mut names = Config::parameter_names();
        names.push("seed".to_string());
        names
    }

    /// The two movement tables as indented JSON, for the advanced text area.
    pub fn movement_tables(&self) -> Result<String, JsError> {
        let t = MovementTables {
            predator_moves: self.config.predator_moves,
            prey_moves: self.config.prey_moves,
        };
        serde_json::to_string_pretty(&t).map_err(js_error)
    }

    /// Replaces both movement tables from that JSON, validated like every field.
    pub fn set_movement_tables(&mut self, json: &str) -> Result<(), JsError> {
        let t: MovementTables = serde_json::from_str(json)
            .map_err(|e| js_error(format!("movement tables: not valid: {e}")))?;
        let mut next = self.config.clone();
        next.predator_moves = t.predator_moves;
        next.prey_moves = t.prey_moves;
        next.validate().map_err(js_error)?;
        self.config = next;
        Ok(())
    }

    /// The whole configuration as canonical JSON.
    pub fn config_json(&self) -> String {
        self.config.to_json()
    }

    /// The fields that differ from the paper's settings, as `name=value` texts.
    pub fn changes(&self) -> Vec<String> {
        self.changed_fields()
            .into_iter()
            .map(|(k, v)| format!("{k}={v}"))
            .collect()
    }

    /// A one-line summary: "population 256 · 300 generations · 5 trials · seed 1".
    pub fn summary(&self) -> String {
        let c = &self.config;
        format!(
            "population {} · {} generations · {} trials · {} starts × {} steps · seed {}",
            c.population, c.generations, c.trials, c.starts_per_generation, c.steps, self.seed
        )
    }
}
