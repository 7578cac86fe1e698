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
/// The most points, over all its settings, a bands file may hold: the page takes them in
/// ([`super::bands_binary`]'s bytes, 28 a point) and draws them in a task of its own
/// (a sweep's Figure 5 has a few hundred a setting: 1,000 settings of 31 in the paper's).
pub const MAX_POINTS: usize = 50_000;
/// The most bytes its text may take besides the points (its labels, parameter values,
/// seeds and statistic, as [`Bands::without_points`]' JSON): the page reads it at once.
pub const MAX_TEXT_BYTES: usize = 1 << 20;

/// The refusal of a bands file of `points` points, more than [`MAX_POINTS`].
fn too_many_points(points: usize) -> String {
    format!("a bands file of {points} points, more than the {MAX_POINTS} the page takes")
}

/// The points of a bands file's settings, counted without building them (`None` when
/// its settings do not read as such: the whole reading says why).
fn count_points(text: &str) -> Option<usize> {
    #[derive(Deserialize)]
    struct Count {
        settings: Vec<Setting>,
    }
    #[derive(Deserialize)]
    struct Setting {
        /// Each point skipped unread: a vector of nothing takes no memory.
        points: Vec<serde::de::IgnoredAny>,
    }
    let count: Count = serde_json::from_str(text).ok()?;
    Some(count.settings.iter().map(|s| s.points.len()).sum())
}

impl Bands {
    /// Reads a bands file; the error is one sentence. Its `kind` is read first, the rest
    /// skipped, so other JSON is refused without being built into values; then the
    /// bands themselves, straight into their types.
    pub fn from_json(text: &str) -> Result<Bands, String> {
        /// A file's `kind`, all else skipped.
        #[derive(Deserialize)]
        struct Head {
            kind: Option<serde_json::Value>,
        }
        let not_bands = || format!("not a sweep's bands file (its kind is not '{KIND}')");
        match serde_json::from_str::<Head>(text) {
            Ok(head) if head.kind.as_ref().and_then(|k| k.as_str()) == Some(KIND) => {}
            Err(e) if e.classify() != serde_json::error::Category::Data => {
                return Err(format!("not JSON: {e}"))
            }
            _ => return Err(not_bands()),
        }
        // Counted before they are built: a file of millions of points is refused without
        // taking their memory (the worker's, let go, cost the page a long task).
        if let Some(points) = count_points(text).filter(|&n| n > MAX_POINTS) {
            return Err(too_many_points(points));
        }
        let bands: Bands = serde_json::from_str(text)
            .map_err(|e| crate::quote::shown_within(&format!("a bands file: {e}"), 200))?;
        bands.check()?;
        Ok(bands)
    }

    /// Whether these are bands a file may hold: of the bands' `kind`, with at most
    /// [`MAX_SETTINGS`] settings, [`MAX_POINTS`] points (each a finite number) and
    /// [`MAX_TEXT_BYTES`] of text.
    pub fn check(&self) -> Result<(), String> {
        if self.kind != KIND {
            return Err(format!(
                "not a sweep's bands file (its kind is not '{KIND}')"
            ));
        }
        let settings = self.settings.len();
        if settings > MAX_SETTINGS {
            return Err(format!(
                "a bands file of {settings} settings, more than {MAX_SETTINGS}"
            ));
        }
        let points: usize = self.settings.iter().map(|s| s.points.len()).sum();
        if points > MAX_POINTS {
            return Err(too_many_points(points));
        }
        // A file's numbers are finite (JSON has no others); bytes could say otherwise.
        let finite =
            |&(_, m, lo, hi): &(u32, f64, f64, f64)| [m, lo, hi].iter().all(|v| v.is_finite());
        if let Some(s) = self.settings.iter().find(|s| !s.points.iter().all(finite)) {
            return Err(format!(
                "{}: a point that is not a finite number",
                crate::quote::shown_within(&s.label, 80)
            ));
        }
        let text = serde_json::to_vec(&self.without_points())
            .expect("bands always serialise")
            .len();
        if text > MAX_TEXT_BYTES {
            return Err(format!(
                "a bands file whose labels, values and seeds take {text} bytes, more than the {MAX_TEXT_BYTES} the page takes"
            ));
        }
        Ok(())
    }

    /// The bands with every setting's points left out (the rest is their text).
    pub fn without_points(&self) -> Bands {
        Bands {
            kind: self.kind.clone(),
            command: self.command.clone(),
            generations: self.generations,
            statistic: self.statistic.clone(),
            settings: self
                .settings
                .iter()
                .map(|s| SettingBands {
                    label: s.label.clone(),
                    values: s.values.clone(),
                    seeds: s.seeds.clone(),
                    points: Vec::new(),
                })
                .collect(),
        }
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
        self.clone().into_figure5()
    }

    /// [`Self::figure5`], the points moved rather than copied.
    pub fn into_figure5(self) -> Figure5Data {
        let role = if self.command == "evolve-prey" {
            Role::Prey
        } else {
            Role::Predator
        };
        Figure5Data {
            generations: self.generations,
            bands: self
                .settings
                .into_iter()
                .map(|s| Band {
                    label: format!("{} (median, {} seeds)", s.label, s.seeds.len()),
                    points: s.points,
                })
                .collect(),
            ..Figure5Data::default()
        }
        .of_role(role)
    }

    /// The figure in words, for screen readers: each setting's median at its first and
    /// last generation with the band there.
    pub fn summary(&self) -> String {
        let parts: Vec<String> = self
            .settings
            .iter()
            .filter_map(|s| {
                let (first, last) = (s.points.first()?, s.points.last()?);
                Some(format!(
                    "{}: median {:.1} at generation {} to {:.1} at generation {} (95% band {:.1} to {:.1}), {} seeds",
                    s.label, first.1, first.0, last.1, last.0, last.2, last.3, s.seeds.len()
                ))
            })
            .collect();
        format!(
            "Figure 5 of a sweep of cga {}, {} settings: {}.",
            self.command,
            self.settings.len(),
            parts.join("; ")
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn file(points: usize, settings: &str) -> String {
        let points = vec!["[0,1,0,2]"; points].join(",");
        format!(
            r#"{{"kind":"{KIND}","command":"experiment","generations":10,"statistic":"","settings":[{{"label":"a","values":[],"seeds":[1],"points":[{points}]}}{settings}]}}"#
        )
    }

    #[test]
    fn too_many_points_are_counted_and_refused_before_they_are_built() {
        assert_eq!(count_points(&file(3, "")), Some(3));
        let e = Bands::from_json(&file(MAX_POINTS + 1, "")).unwrap_err();
        assert_eq!(e, too_many_points(MAX_POINTS + 1));
        assert!(Bands::from_json(&file(MAX_POINTS, "")).is_ok());
        // Settings that do not read as such are not counted: the whole reading says why.
        let odd = file(2, r#",{"label":"b"}"#);
        assert_eq!(count_points(&odd), None);
        let e = Bands::from_json(&odd).unwrap_err();
        assert!(e.contains("missing field"), "{e}");
    }
}
