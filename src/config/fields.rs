//! Fields by name: the `--set NAME=VALUE` of the CLI, the browser's parameter panel
//! and its share links all change one field of [`Config`] by its dotted name
//! (`population`, `fitness`, `predator_moves.0.forward`), from text.
//!
//! A name walks the configuration's JSON form, so every field (and every movement
//! table entry) has a name without a list to keep in step with the struct, and the
//! value is read as that field's type: a whole number, a number or a word.

use super::{Config, ConfigError};
use crate::quote::quoted;

impl Config {
    /// Sets one field by its dotted name (`population`, `fitness`,
    /// `predator_moves.0.forward`) from its text form, then validates the result.
    /// On error `self` is left unchanged.
    pub fn set(&mut self, name: &str, value: &str) -> Result<(), ConfigError> {
        let mut next = self.clone();
        next.assign(name, value)?;
        next.validate()?;
        *self = next;
        Ok(())
    }

    /// Like [`Config::set`], but checks only the value's type, not its range, so that
    /// several related fields (`obstacle_near` ≤ `obstacle_medium`) can be changed in
    /// any order before one [`Config::validate`]. On error `self` is left unchanged.
    pub fn assign(&mut self, name: &str, value: &str) -> Result<(), ConfigError> {
        let mut tree = serde_json::to_value(&*self).expect("a Config always serialises");
        let node = Config::field_mut(&mut tree, name)?;
        *node = match node {
            serde_json::Value::Number(n) if n.is_u64() => {
                let text = value.trim();
                match text.parse::<u64>() {
                    Ok(v) => serde_json::Value::from(v),
                    // `-0` is 0 here as for every other number (a count keeps no sign).
                    Err(_) if text.parse::<f64>() == Ok(0.0) && !underflows(text) => {
                        serde_json::Value::from(0u64)
                    }
                    Err(_) if text.parse::<f64>().is_ok() => {
                        // A negative or fractional number: refused with the range a value
                        // out of it gets, so -4 and 0 get one message.
                        let why = match self.counts().iter().find(|c| c.0 == name) {
                            Some(&(_, _, lo, hi)) if text.starts_with('-') => {
                                format!("{} is out of range (allowed {lo} to {hi})", quoted(value))
                            }
                            Some(&(_, _, lo, hi)) => format!(
                                "{} is not a whole number (allowed {lo} to {hi})",
                                quoted(value)
                            ),
                            None => {
                                format!("{} must be a whole number of 0 or more", quoted(value))
                            }
                        };
                        return Err(ConfigError::new(name, why));
                    }
                    Err(_) => {
                        return Err(ConfigError::new(
                            name,
                            format!("{} is not a number", quoted(value)),
                        ))
                    }
                }
            }
            serde_json::Value::Number(_) => {
                let v: f64 = value.trim().parse().map_err(|_| {
                    ConfigError::new(name, format!("{} is not a number", quoted(value)))
                })?;
                if underflows(value.trim()) {
                    return Err(ConfigError::new(
                        name,
                        format!(
                            "{} is too small to tell from 0 (numbers are 64-bit floats); write 0",
                            quoted(value)
                        ),
                    ));
                }
                serde_json::Number::from_f64(v)
                    .map(serde_json::Value::Number)
                    .ok_or_else(|| {
                        ConfigError::new(name, format!("{} is not finite", quoted(value)))
                    })?
            }
            serde_json::Value::String(_) => serde_json::Value::String(value.trim().to_string()),
            _ => return Err(ConfigError::new(name, "is a group, not a single value")),
        };
        *self = Config::from_json_value(tree).map_err(|e| ConfigError::new(name, e.message))?;
        Ok(())
    }

    /// The value of one field by its dotted name, in the JSON form (a number, or a
    /// string for `fitness`; a group such as `predator_moves` as an object or array).
    pub fn get(&self, name: &str) -> Result<serde_json::Value, ConfigError> {
        let mut tree = serde_json::to_value(self).expect("a Config always serialises");
        Config::field_mut(&mut tree, name).map(|v| v.take())
    }

    /// The node of the JSON form that a dotted name designates.
    fn field_mut<'a>(
        tree: &'a mut serde_json::Value,
        name: &str,
    ) -> Result<&'a mut serde_json::Value, ConfigError> {
        let mut node = tree;
        for part in name.split('.') {
            node = match node {
                serde_json::Value::Object(map) => map.get_mut(part),
                serde_json::Value::Array(items) => {
                    part.parse::<usize>().ok().and_then(|i| items.get_mut(i))
                }
                _ => None,
            }
            .ok_or_else(|| ConfigError::new(crate::quote::shown(name), "no such parameter"))?;
        }
        Ok(node)
    }

    /// Every settable field's dotted name, for help texts and error messages. Found
    /// once from the JSON form (every link and `--set` checks names against it).
    pub fn parameter_names() -> Vec<String> {
        static NAMES: std::sync::OnceLock<Vec<String>> = std::sync::OnceLock::new();
        NAMES.get_or_init(Config::find_parameter_names).clone()
    }

    fn find_parameter_names() -> Vec<String> {
        fn walk(prefix: &str, v: &serde_json::Value, out: &mut Vec<String>) {
            match v {
                serde_json::Value::Object(map) => {
                    for (k, v) in map {
                        let p = if prefix.is_empty() {
                            k.clone()
                        } else {
                            format!("{prefix}.{k}")
                        };
                        walk(&p, v, out);
                    }
                }
                serde_json::Value::Array(items) => {
                    for (i, v) in items.iter().enumerate() {
                        walk(&format!("{prefix}.{i}"), v, out);
                    }
                }
                _ => out.push(prefix.to_string()),
            }
        }
        let mut out = Vec::new();
        walk(
            "",
            &serde_json::to_value(Config::default()).expect("serialises"),
            &mut out,
        );
        out
    }
}

/// Whether a number's text names a value other than zero that a 64-bit float reads as
/// zero (`1e-400`): some digit of its mantissa is not 0, yet it parses to ±0.
pub fn underflows(text: &str) -> bool {
    let mantissa = text.split(['e', 'E']).next().unwrap_or("");
    text.parse::<f64>() == Ok(0.0) && mantissa.bytes().any(|b| (b'1'..=b'9').contains(&b))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::FitnessVariant;

    #[test]
    fn set_changes_one_field_and_validates() {
        let mut c = Config::default();
        c.set("population", "64").unwrap();
        assert_eq!(c.population, 64);
        c.set("predator_moves.0.forward", "5.5").unwrap();
        assert_eq!(c.predator_moves[0].forward, 5.5);
        c.set("fitness", "literal").unwrap();
        assert_eq!(c.fitness, FitnessVariant::Literal);

        let before = c.clone();
        let e = c.set("populaton", "3").unwrap_err();
        assert_eq!(e.message, "no such parameter");
        let e = c.set("population", "1").unwrap_err();
        assert!(e.message.contains("out of range"), "{e}");
        let e = c.set("population", "12.5").unwrap_err();
        assert!(e.message.contains("whole number"), "{e}");
        let e = c.set("mutation_rate", "abc").unwrap_err();
        assert!(e.message.contains("not a number"), "{e}");
        let e = c.set("fitness", "best").unwrap_err();
        assert!(e.message.contains("unknown variant"), "{e}");
        let e = c.set("predator_moves", "1").unwrap_err();
        assert!(e.message.contains("group"), "{e}");
        assert_eq!(c, before);

        // Related fields can be assigned in any order, then validated once.
        let mut c = Config::default();
        assert!(c.clone().set("obstacle_near", "80").is_err());
        c.assign("obstacle_near", "80").unwrap();
        c.assign("obstacle_medium", "100").unwrap();
        c.validate().unwrap();
        assert!(c.assign("obstacle_near", "x").is_err());
        assert_eq!(c.get("obstacle_medium").unwrap(), serde_json::json!(100.0));
        assert_eq!(c.get("fitness").unwrap(), serde_json::json!("paper"));
        assert_eq!(c.get("population").unwrap(), serde_json::json!(256));
        assert_eq!(c.get("popsize").unwrap_err().message, "no such parameter");
    }
}
