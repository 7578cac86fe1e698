//! Parameters as text: a configuration and a seed, read and written one named field at
//! a time, the way the page's parameters form, its links and the command line's
//! `--set NAME=VALUE` all spell them.
//!
//! [`Config`] owns what a value may be ([`Config::assign`] its type, [`Config::validate`]
//! its range); this file adds only what text needs on top: the seed (not a field of the
//! configuration), fractions such as `1/300` (the paper's mutation rate, docs/model.md
//! section 8), the shortest exact text of every value, and the list of fields that differ
//! from the paper's settings. A value that is `-0` stays `-0`: the configuration's JSON,
//! hashed into every fingerprint, tells it apart from `0`.

use super::run_size::check_run_size;
use crate::cga::coevolution::Setup;
use crate::config::{Config, ConfigError, Movement};
use crate::quote::{quoted, shown, shown_within};
use serde::{Deserialize, Serialize};
use std::fmt;

/// The seed of the paper-settings run the page opens with, and the command line's default.
pub const DEFAULT_SEED: u64 = 1;

/// A configuration and a seed: what a run will use.
#[derive(Clone, Debug, PartialEq)]
pub struct Params {
    pub config: Config,
    pub seed: u64,
}

/// Why a parameter's text was refused; every variant names the parameter.
#[derive(Clone, Debug, PartialEq)]
pub enum ParamsError {
    /// No field of the configuration (nor `seed`) has this name.
    Unknown { name: String },
    /// The seed is not a whole number in range.
    Seed { value: String },
    /// A value with a `/` that is not a fraction of two numbers.
    Fraction { name: String, value: String },
    /// A value of the wrong type or out of range, as the configuration says.
    Config(ConfigError),
    /// The movement tables' JSON does not read as two tables of eight movements.
    MovementTables { reason: String },
}

impl ParamsError {
    /// The parameter the error is about, as named in links and `--set`.
    pub fn field(&self) -> &str {
        match self {
            ParamsError::Unknown { name } | ParamsError::Fraction { name, .. } => name,
            ParamsError::Seed { .. } => "seed",
            ParamsError::Config(e) => &e.field,
            ParamsError::MovementTables { .. } => "movement tables",
        }
    }
}

impl fmt::Display for ParamsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ParamsError::Unknown { name } => {
                write!(f, "there is no parameter {}", quoted(name))
            }
            ParamsError::Seed { value } => write!(
                f,
                "seed: {} is not a whole number from 0 to {}",
                quoted(value),
                u64::MAX
            ),
            ParamsError::Fraction { name, value } => write!(
                f,
                "{}: {} is not a number or a fraction like 1/300",
                shown(name),
                quoted(value)
            ),
            ParamsError::Config(e) => write!(f, "{e}"),
            ParamsError::MovementTables { reason } => {
                write!(
                    f,
                    "movement tables: not valid: {}",
                    shown_within(reason, 200)
                )
            }
        }
    }
}

impl std::error::Error for ParamsError {}

impl From<ConfigError> for ParamsError {
    fn from(e: ConfigError) -> Self {
        ParamsError::Config(e)
    }
}

/// The movement tables as the page's advanced text area shows them.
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

/// Assigns one configuration field from its text, checking its type but not its range
/// (see [`Config::assign`]); `a/b` is read as the number a ÷ b.
pub fn assign_config(config: &mut Config, name: &str, value: &str) -> Result<(), ParamsError> {
    // Asked first, so a misspelt name is told apart from a bad value.
    if config.get(name).is_err() {
        return Err(ParamsError::Unknown {
            name: name.to_string(),
        });
    }
    let value = value.trim();
    let Some((a, b)) = value.split_once('/') else {
        return Ok(config.assign(name, value)?);
    };
    match (a.trim().parse::<f64>(), b.trim().parse::<f64>()) {
        // `{}` is the shortest text that reads back to the same bits.
        (Ok(a), Ok(b)) if b != 0.0 => Ok(config.assign(name, &format!("{}", a / b))?),
        _ => Err(ParamsError::Fraction {
            name: name.to_string(),
            value: value.to_string(),
        }),
    }
}

/// Reads a seed: a whole number from 0 to 2⁶⁴ − 1.
pub fn parse_seed(value: &str) -> Result<u64, ParamsError> {
    value.trim().parse::<u64>().map_err(|_| ParamsError::Seed {
        value: value.to_string(),
    })
}

impl Params {
    /// The paper's settings with the project's chosen values (docs/model.md), seed 1.
    pub fn paper() -> Params {
        Params::default()
    }

    /// Every settable name: the configuration's dotted field names, then `seed`.
    pub fn names() -> Vec<String> {
        let mut names = Config::parameter_names();
        names.push("seed".to_string());
        names
    }

    /// Assigns `seed` or one configuration field from its text, checking its type only,
    /// so that related fields (`obstacle_near` ≤ `obstacle_medium`, `elitism` <
    /// `population`) can be given in any order before one [`Params::validate`].
    pub fn assign(&mut self, name: &str, value: &str) -> Result<(), ParamsError> {
        if name == "seed" {
            self.seed = parse_seed(value)?;
            Ok(())
        } else {
            assign_config(&mut self.config, name, value)
        }
    }

    /// Checks the whole configuration, and that a run of the paper's kind makes a run
    /// file the page opens ([`check_run_size`]: a co-evolution, with two records a
    /// generation, is checked when it starts); the first offending field is named.
    pub fn validate(&self) -> Result<(), ParamsError> {
        self.config.validate()?;
        Ok(check_run_size(&self.config, &Setup::default())?)
    }

    /// Sets one field and validates the result (the parameters form's single change).
    /// A refused value leaves everything as it was.
    pub fn set(&mut self, name: &str, value: &str) -> Result<(), ParamsError> {
        let mut next = self.clone();
        next.assign(name, value)?;
        next.validate()?;
        *self = next;
        Ok(())
    }

    /// One field's current value as text: the shortest exact form, and `mutation_rate`
    /// (or any value strictly between 0 and 1) as `1/n` when it is exactly that.
    pub fn get(&self, name: &str) -> Result<String, ParamsError> {
        if name == "seed" {
            return Ok(self.seed.to_string());
        }
        let node = self.config.get(name).map_err(|_| ParamsError::Unknown {
            name: name.to_string(),
        })?;
        if let Some(v) = node.as_f64().filter(|v| *v > 0.0 && *v < 1.0) {
            let n = (1.0 / v).round();
            if n <= 1e9 && 1.0 / n == v {
                return Ok(format!("1/{n}"));
            }
        }
        Ok(text_of(&node))
    }

    /// The fields that differ from the paper's settings, as (dotted name, text value), in
    /// the order of [`Config::parameter_names`]. Values are compared by their text, so a
    /// `-0` where the paper has `0` counts as a change.
    pub fn changed_fields(&self) -> Vec<(String, String)> {
        let tree = |c: &Config| serde_json::to_value(c).expect("a Config always serialises");
        let (now, paper) = (tree(&self.config), tree(&Config::paper()));
        Config::parameter_names()
            .into_iter()
            .filter_map(|name| {
                let pointer = format!("/{}", name.replace('.', "/"));
                let now = text_of(now.pointer(&pointer)?);
                let was = text_of(paper.pointer(&pointer)?);
                (now != was).then_some((name, now))
            })
            .collect()
    }

    /// The two movement tables as indented JSON, for the page's advanced text area.
    pub fn movement_tables(&self) -> String {
        let t = MovementTables {
            predator_moves: self.config.predator_moves,
            prey_moves: self.config.prey_moves,
        };
        serde_json::to_string_pretty(&t).expect("movement tables always serialise")
    }

    /// Replaces both movement tables from that JSON, validated like every field.
    pub fn set_movement_tables(&mut self, json: &str) -> Result<(), ParamsError> {
        let t: MovementTables =
            serde_json::from_str(json).map_err(|e| ParamsError::MovementTables {
                reason: e.to_string(),
            })?;
        let mut next = self.config.clone();
        next.predator_moves = t.predator_moves;
        next.prey_moves = t.prey_moves;
        next.validate()?;
        self.config = next;
        Ok(())
    }

    /// A one-line summary: "population 256 · 300 generations · 5 trials · … · seed 1".
    pub fn summary(&self) -> String {
        let c = &self.config;
        format!(
            "population {} · {} generations · {} trials · {} starts × {} steps · seed {}",
            c.population, c.generations, c.trials, c.starts_per_generation, c.steps, self.seed
        )
    }
}

/// A JSON leaf as the text a person types: whole numbers as such, other numbers in their
/// shortest exact form (`-0` included), strings as they are.
fn text_of(v: &serde_json::Value) -> String {
    match v {
        serde_json::Value::String(s) => s.clone(),
        serde_json::Value::Number(n) => match (n.as_u64(), n.as_f64()) {
            (Some(u), _) => u.to_string(),
            (None, Some(f)) => shortest(f),
            _ => n.to_string(),
        },
        other => other.to_string(),
    }
}

/// The shortest text that reads back to the same bits: `{}` (`6`, `0.5`, `-0`) unless
/// `{:?}`'s exponent form is shorter (`1e-7` rather than `0.0000001`), so no value can
/// stretch a link to hundreds of digits.
fn shortest(f: f64) -> String {
    let (plain, exponent) = (format!("{f}"), format!("{f:?}"));
    if exponent.len() < plain.len() {
        exponent
    } else {
        plain
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fractions_seeds_and_unknown_names() {
        let mut p = Params::paper();
        p.set("mutation_rate", "1/150").unwrap();
        assert_eq!(p.config.mutation_rate, 1.0 / 150.0);
        assert_eq!(p.get("mutation_rate").unwrap(), "1/150");
        assert!(matches!(
            p.set("mutation_rate", "1/0"),
            Err(ParamsError::Fraction { .. })
        ));
        p.set("seed", "18446744073709551615").unwrap();
        assert_eq!(p.seed, u64::MAX);
        let e = p.set("seed", "-1").unwrap_err();
        assert_eq!(e.field(), "seed");
        let e = p.set("populaton", "3").unwrap_err();
        assert_eq!(e.to_string(), "there is no parameter 'populaton'");
        let e = p.set("predator_moves", "3").unwrap_err();
        assert!(e.to_string().contains("group"), "{e}");
    }

    #[test]
    fn changed_fields_keep_negative_zero() {
        let mut p = Params::paper();
        assert!(p.changed_fields().is_empty());
        p.set("predator_moves.4.forward", "-0").unwrap();
        assert_eq!(
            p.changed_fields(),
            [("predator_moves.4.forward".to_string(), "-0".to_string())]
        );
    }

    #[test]
    fn numbers_read_in_their_shortest_exact_form() {
        let mut p = Params::paper();
        for (value, text) in [
            ("7", "7"),
            ("2.5", "2.5"),
            ("1e-7", "1e-7"),
            ("5e-324", "5e-324"),
        ] {
            p.set("robot_radius", value).unwrap();
            assert_eq!(
                p.changed_fields(),
                [("robot_radius".to_string(), text.to_string())]
            );
        }
        p.set("mutation_rate", "0.000001").unwrap();
        assert_eq!(p.get("mutation_rate").unwrap(), "1/1000000");
        p.set("mutation_rate", "0.7").unwrap();
        assert_eq!(p.get("mutation_rate").unwrap(), "0.7");
    }
}
