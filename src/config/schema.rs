//! The parameters a person sets, described once: each field's name, label, where its
//! default comes from (docs/model.md's [paper] and [chosen] tags), a one-line hint, the
//! kind of value it takes and its allowed range. The page's parameters form is built
//! from this table, and [`Config::validate`] checks the ranges it reports.

use super::{Config, FitnessVariant};
use serde::Serialize;

/// Where a default value comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Tag {
    /// The paper's value.
    Paper,
    /// This project's reading, explained in docs/model.md.
    Chosen,
}

impl Tag {
    pub fn name(self) -> &'static str {
        match self {
            Tag::Paper => "paper",
            Tag::Chosen => "chosen",
        }
    }
}

/// The kind of value a field takes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// A whole number.
    Count,
    /// Any number in range (a fraction like 1/300 too).
    Number,
    /// One of these words.
    Choice(&'static [&'static str]),
}

impl Kind {
    pub fn name(self) -> &'static str {
        match self {
            Kind::Count => "count",
            Kind::Number => "number",
            Kind::Choice(_) => "choice",
        }
    }
}

/// One field of the parameters form.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Field {
    /// Its dotted name, as links and `--set` spell it (`seed` is not in [`Config`]).
    pub name: &'static str,
    pub label: &'static str,
    /// None for the seed, which is neither.
    pub tag: Option<Tag>,
    pub hint: &'static str,
    pub kind: Kind,
}

const fn field(
    name: &'static str,
    label: &'static str,
    tag: Option<Tag>,
    kind: Kind,
    hint: &'static str,
) -> Field {
    Field {
        name,
        label,
        tag,
        hint,
        kind,
    }
}

const P: Option<Tag> = Some(Tag::Paper);
const C: Option<Tag> = Some(Tag::Chosen);
const FITNESS: &[&str] = &[FitnessVariant::Paper.name(), FitnessVariant::Literal.name()];

/// The parameters form's fields, in its order.
#[rustfmt::skip]
pub const FIELDS: [Field; 19] = [
    field(
        "population",
        "Population",
        P,
        Kind::Count,
        "Individuals per generation.",
    ),
    field(
        "generations",
        "Generations",
        P,
        Kind::Count,
        "Rounds of breeding after the random generation 0.",
    ),
    field(
        "starts_per_generation",
        "Starts per generation",
        P,
        Kind::Count,
        "Random start positions every individual runs from.",
    ),
    field(
        "steps",
        "Steps per episode",
        P,
        Kind::Count,
        "How long each chase lasts.",
    ),
    field(
        "mutation_rate",
        "Mutation rate",
        P,
        Kind::Number,
        "Chance that each bit of a child flips (a fraction like 1/300 is fine).",
    ),
    field(
        "fixed_positions",
        "Fixed start positions",
        P,
        Kind::Count,
        "Drawn once per trial, for the comparable evaluation of Figure 5.",
    ),
    field(
        "fixed_interval",
        "Fixed evaluation every",
        P,
        Kind::Count,
        "Generations between fixed evaluations.",
    ),
    field(
        "trials",
        "Trials",
        P,
        Kind::Count,
        "Independent runs with seeds seed, seed + 1, …",
    ),
    field(
        "fitness",
        "Fitness variant",
        C,
        Kind::Choice(FITNESS),
        "paper: best step score, a capture scores 3s + 3s/t²; literal: Eq. 2 taken literally.",
    ),
    field(
        "elitism",
        "Elitism",
        C,
        Kind::Count,
        "Fittest individuals copied unchanged into the next generation.",
    ),
    field(
        "seed",
        "Seed",
        None,
        Kind::Count,
        "One seed fixes a whole run, bit for bit.",
    ),
    field(
        "capture_score",
        "Capture score",
        P,
        Kind::Number,
        "A step score above this is a capture (405: closer than 19.26).",
    ),
    field(
        "capture_multiplier",
        "Capture reward (×)",
        P,
        Kind::Number,
        "A capturing score is multiplied by this.",
    ),
    field(
        "robot_radius",
        "Robot radius",
        C,
        Kind::Number,
        "Each robot is a disc this wide for the wall check.",
    ),
    field(
        "start_min_sep",
        "Start separation",
        C,
        Kind::Number,
        "Start positions closer than this are drawn again.",
    ),
    field(
        "obstacle_near",
        "Obstacle near below",
        C,
        Kind::Number,
        "An infra-red or SONAR wall closer than this is near.",
    ),
    field(
        "obstacle_medium",
        "Obstacle medium below",
        C,
        Kind::Number,
        "A SONAR wall closer than this (not near) is medium_front.",
    ),
    field(
        "target_near",
        "Target near below",
        C,
        Kind::Number,
        "A prey seen by the light sensors closer than this is near.",
    ),
    field(
        "prey_hazard",
        "Prey hazard distance",
        C,
        Kind::Number,
        "The prey flees from anything closer than this; otherwise it waits.",
    ),
];

/// A field as data for a form: its [`Field`] with the range it has in a configuration.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FieldSchema {
    pub name: &'static str,
    pub label: &'static str,
    /// `paper`, `chosen`, or empty for the seed.
    pub tag: &'static str,
    pub hint: &'static str,
    /// `count`, `number` or `choice`.
    pub kind: &'static str,
    /// The words a choice takes (empty for a number).
    pub options: &'static [&'static str],
    /// The allowed range (none for a choice).
    pub min: Option<f64>,
    pub max: Option<f64>,
}

impl Config {
    /// The parameters form's fields with their ranges in this configuration.
    pub fn schema(&self) -> Vec<FieldSchema> {
        FIELDS
            .iter()
            .map(|f| {
                let range = self.range(f.name);
                FieldSchema {
                    name: f.name,
                    label: f.label,
                    tag: f.tag.map_or("", Tag::name),
                    hint: f.hint,
                    kind: f.kind.name(),
                    options: match f.kind {
                        Kind::Choice(words) => words,
                        _ => &[],
                    },
                    min: range.map(|r| r.0),
                    max: range.map(|r| r.1),
                }
            })
            .collect()
    }

    /// The allowed range of the single-value field `name` in this configuration (some
    /// bounds follow other fields: the elitism the population, the medium obstacle
    /// threshold the near one); None for a word, a group or no such field.
    pub fn range(&self, name: &str) -> Option<(f64, f64)> {
        if name == "seed" {
            return Some((0.0, u64::MAX as f64));
        }
        let counts = self
            .counts()
            .map(|(n, _, lo, hi)| (n, lo as f64, hi as f64));
        let numbers = self.numbers().map(|(n, _, lo, hi)| (n, lo, hi));
        counts
            .into_iter()
            .chain(numbers)
            .find(|f| f.0 == name)
            .map(|(_, lo, hi)| (lo, hi))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every field of the form is a parameter (or the seed), every single-number
    /// parameter is in the form, and each number's range is the one validation applies.
    #[test]
    fn the_form_covers_every_single_value_and_its_ranges_are_validations() {
        let names = Config::parameter_names();
        for f in FIELDS {
            assert!(
                f.name == "seed" || names.iter().any(|n| n == f.name),
                "{}",
                f.name
            );
            assert_eq!(
                Config::default().range(f.name).is_some(),
                !matches!(f.kind, Kind::Choice(_)),
                "{}",
                f.name
            );
        }
        for n in names.iter().filter(|n| !n.contains('.')) {
            assert!(FIELDS.iter().any(|f| f.name == n), "{n} is not in the form");
        }
        let c = Config::default();
        for f in FIELDS
            .iter()
            .filter(|f| f.kind != Kind::Count && f.name != "fitness")
        {
            let (lo, hi) = c.range(f.name).expect("a number has a range");
            for (v, ok) in [
                (lo, true),
                (hi, true),
                (hi + 1e-6, false),
                (lo - 1e-6, false),
            ] {
                let mut d = c.clone();
                d.obstacle_medium = 150.0; // so that obstacle_near can reach its top
                d.assign(f.name, &v.to_string()).unwrap();
                assert_eq!(d.validate().is_ok(), ok, "{} = {v}", f.name);
            }
        }
        assert_eq!(c.range("elitism"), Some((0.0, 255.0)));
        assert_eq!(c.range("obstacle_medium"), Some((25.0, 150.0)));
        assert_eq!(c.range("predator_moves"), None);
        assert_eq!(FITNESS, ["paper", "literal"]);
        let schema = c.schema();
        assert_eq!(schema.len(), FIELDS.len());
        let fitness = &schema[8];
        assert_eq!(
            (fitness.kind, fitness.options, fitness.min),
            ("choice", FITNESS, None)
        );
        let seed = &schema[10];
        assert_eq!((seed.tag, seed.kind, seed.min), ("", "count", Some(0.0)));
        assert_eq!((schema[0].tag, schema[0].max), ("paper", Some(10_000.0)));
    }
}
