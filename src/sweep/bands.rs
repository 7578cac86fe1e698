//! The report's bands file (`DIR/report/bands.json`): per setting and fixed-evaluation
//! generation, the median over seeds of the Figure 5 mean and its bootstrap 95 % band.
//! `cga sweep report` writes it; the page's Open run file… reads it and draws it on
//! Figure 5 ([`Bands::figure5`]), as bands.svg draws it.

use crate::cga::side::Role;
use crate::figure5::{Band, Figure5Data};
use serde::{Deserialize, Serialize};

/// The `kind` that marks a bands file.
pub const KIND: &str = "cga sweep bands";

/// One setting's curve.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SettingBands {
    /// "prey_hazard=30 start_min_sep=100".
    pub label: String,
    /// The varied parameters' values, `[name, value]`.
    pub values: Vec<[String; 2]>,
    /// The seeds whose runs are in it.
    pub seeds: Vec<u64>,
    /// `[generation, median, low, high]`.
    pub points: Vec<(u32, f64, f64, f64)>,
}

/// A sweep's bands.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Bands {
    pub kind: String,
    /// The runs' command: experiment, evolve-prey or coevolve.
    pub command: String,
    pub generations: u32,
    /// What the band is: "median over seeds, bootstrap 95% percentile band (…)".
    pub statistic: String,
    pub settings: Vec<SettingBands>,
}

/// The most settings a bands file may hold (the page draws each).
pub const MAX_SETTINGS: usize = 1_000;

impl Bands {
    /// Reads a bands file; the error is one sentence.
    pub fn from_json(text: &str) -> Result<Bands, String> {
        let value: serde_json::Value =
            serde_json::from_str(text).map_err(|e| format!("not JSON: {e}"))?;
        if value.get("kind").and_then(|k| k.as_str()) != Some(KIND) {
            return Err(format!(
                "not a sweep's bands file (its kind is not '{KIND}')"
            ));
        }
        let bands: Bands = serde_json::from_value(value)
            .map_err(|e| crate::quote::shown_within(&format!("a bands file: {e}"), 200))?;
        if bands.settings.len() > MAX_SETTINGS {
            return Err(format!(
                "a bands file of {} settings, more than {MAX_SETTINGS}",
                bands.settings.len()
            ));
        }
        Ok(bands)
    }

    /// Whether `text` looks like a bands file (its `kind`), so the page can tell it from
    /// a run file before reading it.
    pub fn is_bands(text: &str) -> bool {
        text.contains(&format!("\"kind\": \"{KIND}\""))
            || text.contains(&format!("\"kind\":\"{KIND}\""))
    }

    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("bands always serialise") + "\n"
    }

    /// Figure 5 of the bands: one band per setting, no trials (an evolve-prey sweep's
    /// in the prey's panel).
    pub fn figure5(&self) -> Figure5Data {
        let role = if self.command == "evolve-prey" {
            Role::Prey
        } else {
            Role::Predator
        };
        Figure5Data {
            generations: self.generations,
            bands: self
                .settings
                .iter()
                .map(|s| Band {
                    label: format!("{} (median, {} seeds)", s.label, s.seeds.len()),
                    points: s.points.clone(),
                })
                .collect(),
            ..Figure5Data::default()
        }
        .of_role(role)
    }
}
