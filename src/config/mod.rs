//! Every tunable number of the model and of the CGA, in one place.
//!
//! Values tagged [paper] in docs/model.md (population 256, 10 starts, 100 steps,
//! mutation 1/300, 300 generations, 100 fixed positions every 10th generation, the
//! capture score 405 and its ×3 reward) have the paper's defaults here; values tagged
//! [chosen] (the robot radius, start separation, perception thresholds, prey hazard
//! distance, movement tables, docs/model.md sections 1 to 6) are this project's
//! reading, explained there. The struct is serde-ready: the browser edits and shares
//! it, the CLI changes it with `--set NAME=VALUE` ([`Config::set`]), and
//! [`Config::validate`] refuses out-of-range values with a sentence naming the field.

mod fields;
mod schema;

pub use schema::{Field, FieldSchema, Kind, Tag, FIELDS};

use serde::{Deserialize, Serialize};
use std::fmt;

/// How an episode's per-step scores become its fitness (docs/model.md section 7).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum FitnessVariant {
    /// Without capture the best step score; a capture at step t scores 3s + 3s/t².
    Paper,
    /// The paper's Eq. 2 read literally: the maximum over steps of s' + s'/t².
    Literal,
}

impl FitnessVariant {
    pub const fn name(self) -> &'static str {
        match self {
            FitnessVariant::Paper => "paper",
            FitnessVariant::Literal => "literal",
        }
    }
}

impl std::str::FromStr for FitnessVariant {
    type Err = ConfigError;
    fn from_str(s: &str) -> Result<Self, ConfigError> {
        match s {
            "paper" => Ok(FitnessVariant::Paper),
            "literal" => Ok(FitnessVariant::Literal),
            _ => Err(ConfigError::new(
                "fitness",
                format!(
                    "unknown fitness variant {} (expected 'paper' or 'literal')",
                    crate::quote::quoted(s)
                ),
            )),
        }
    }
}

/// One movement in the robot's own frame, taken from its heading before the move.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Movement {
    /// Distance along the initial heading.
    pub forward: f64,
    /// Distance perpendicular to it, positive to the left.
    pub left: f64,
    /// Change of heading in degrees, positive counter-clockwise (left).
    pub turn: f64,
}

const fn mv(forward: f64, left: f64, turn: f64) -> Movement {
    Movement {
        forward,
        left,
        turn,
    }
}

/// The prey's table, indexed by the 3-bit code of the paper's Table 1.
pub const PREY_MOVES: [Movement; 8] = [
    mv(5.00, 0.05, 4.6),    // 000 Forwards [paper]
    mv(0.0, 0.0, 0.0),      // 001 Wait
    mv(2.38, -1.11, -39.0), // 010 Right-Forward [paper]
    mv(2.38, 1.11, 39.0),   // 011 Left-Forward
    mv(0.0, 0.0, -45.0),    // 100 Rotate-Right
    mv(0.0, 0.0, 45.0),     // 101 Rotate-Left
    mv(-2.38, 1.11, -39.0), // 110 Backup-Right
    mv(-2.38, -1.11, 39.0), // 111 Backup-Left
];

/// The predator's table [chosen], indexed by the 3-bit code of the paper's Table 1.
pub const PREDATOR_MOVES: [Movement; 8] = [
    mv(6.00, -0.10, -1.5),  // 000 Forwards
    mv(-4.00, 0.0, 0.0),    // 001 Backwards
    mv(3.00, -1.20, -35.0), // 010 Right-Forward
    mv(3.00, 1.20, 35.0),   // 011 Left-Forward
    mv(0.0, 0.0, -40.0),    // 100 Rotate-Right
    mv(0.0, 0.0, 40.0),     // 101 Rotate-Left
    mv(-3.00, 1.20, -35.0), // 110 Backup-Right
    mv(-3.00, -1.20, 35.0), // 111 Backup-Left
];

/// The whole configuration of a run: world, robots, fitness and CGA.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Config {
    // --- CGA [paper] ---
    /// Individuals per generation.
    pub population: usize,
    /// Rounds of breeding after the random generation 0.
    pub generations: u32,
    /// Random start positions drawn per generation, shared by every individual.
    pub starts_per_generation: usize,
    /// Steps per episode.
    pub steps: u32,
    /// Probability that a child's bit flips.
    pub mutation_rate: f64,
    /// Start positions drawn once per trial for the fixed evaluation.
    pub fixed_positions: usize,
    /// The fixed evaluation runs at generations 0, k, 2k, …
    pub fixed_interval: u32,
    /// Independent trials (seeds `seed`, `seed + 1`, …).
    pub trials: u32,
    /// Fittest individuals copied unchanged into the next generation [chosen: 0].
    pub elitism: usize,
    /// How episodes are scored.
    pub fitness: FitnessVariant,
    /// A step score above this is a capture [paper: 405].
    pub capture_score: f64,
    /// A capturing score is multiplied by this [paper: 3].
    pub capture_multiplier: f64,

    // --- world [chosen] ---
    /// Robot radius for the movement check.
    pub robot_radius: f64,
    /// Start centres are redrawn while closer than this.
    pub start_min_sep: f64,

    // --- predator perception thresholds [chosen] ---
    /// An obstacle closer than this is near (IR and SONAR).
    pub obstacle_near: f64,
    /// A SONAR wall closer than this (and not near) is medium_front; else far_ahead.
    pub obstacle_medium: f64,
    /// A target closer than this is near (light sensors).
    pub target_near: f64,

    // --- prey behaviour [chosen] ---
    /// The prey flees when its nearest reading is below this; otherwise it waits.
    pub prey_hazard: f64,

    // --- movement tables, indexed by Table 1's code ---
    pub predator_moves: [Movement; 8],
    pub prey_moves: [Movement; 8],
}

impl Default for Config {
    fn default() -> Self {
        Config {
            population: 256,
            generations: 300,
            starts_per_generation: 10,
            steps: 100,
            mutation_rate: 1.0 / 300.0,
            fixed_positions: 100,
            fixed_interval: 10,
            trials: 5,
            elitism: 0,
            fitness: FitnessVariant::Paper,
            capture_score: 405.0,
            capture_multiplier: 3.0,
            robot_radius: 6.0,
            start_min_sep: 100.0,
            obstacle_near: 25.0,
            obstacle_medium: 75.0,
            target_near: 30.0,
            prey_hazard: 40.0,
            predator_moves: PREDATOR_MOVES,
            prey_moves: PREY_MOVES,
        }
    }
}

/// The side of the square arena [paper].
pub const ARENA_SIZE: f64 = 300.0;

/// The largest possible centre distance, 300·√2 [paper].
pub const D_MAX: f64 = 424.264_068_711_928_5;

/// The most steps one individual's evaluation may take: episodes × `steps`, on a
/// generation's own starts or on the fixed positions. It bounds the work of one call
/// that cannot be split (the page's Evaluate, a worker's share of one individual):
/// about 0.1 s in WebAssembly. The paper's settings take 1,000 and 10,000.
pub const MAX_STEPS_PER_EVALUATION: u64 = 1_000_000;

/// The most steps one generation's evaluation may take, on its own starts or on the
/// fixed positions: `population` × episodes × `steps`. It bounds a generation to
/// seconds natively and keeps a worker's generation finite; the paper's settings take
/// 256,000 and 2,560,000.
pub const MAX_STEPS_PER_GENERATION: u64 = 100_000_000;

/// A configuration value that is missing, malformed or out of range.
#[derive(Clone, Debug, PartialEq)]
pub struct ConfigError {
    /// The field, as named in `--set` and in the JSON form (`predator_moves.2.turn`).
    pub field: String,
    pub message: String,
}

impl ConfigError {
    pub fn new(field: impl Into<String>, message: impl Into<String>) -> Self {
        ConfigError {
            field: field.into(),
            message: message.into(),
        }
    }
}

impl fmt::Display for ConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.field, self.message)
    }
}

impl std::error::Error for ConfigError {}

fn check_range(field: &str, v: f64, lo: f64, hi: f64) -> Result<(), ConfigError> {
    if v.is_finite() && v >= lo && v <= hi {
        Ok(())
    } else {
        Err(ConfigError::new(
            field,
            format!(
                "{} is out of range (allowed {} to {})",
                crate::quote::number(v),
                crate::quote::number(lo),
                crate::quote::number(hi)
            ),
        ))
    }
}

fn check_count(field: &str, v: u64, lo: u64, hi: u64) -> Result<(), ConfigError> {
    if v >= lo && v <= hi {
        Ok(())
    } else {
        Err(ConfigError::new(
            field,
            format!("{v} is out of range (allowed {lo} to {hi})"),
        ))
    }
}

impl Config {
    /// The paper's settings with this project's [chosen] defaults.
    pub fn paper() -> Self {
        Config::default()
    }

    /// The whole-number fields with their values and allowed ranges, in the order
    /// [`Config::validate`] checks them (the elitism's bound follows the population).
    pub(crate) fn counts(&self) -> [(&'static str, u64, u64, u64); 8] {
        [
            ("population", self.population as u64, 2, 10_000),
            ("generations", self.generations.into(), 0, 100_000),
            (
                "starts_per_generation",
                self.starts_per_generation as u64,
                1,
                1_000,
            ),
            ("steps", self.steps.into(), 1, 100_000),
            ("fixed_positions", self.fixed_positions as u64, 0, 10_000),
            ("fixed_interval", self.fixed_interval.into(), 1, 100_000),
            ("trials", self.trials.into(), 1, 1_000),
            (
                "elitism",
                self.elitism as u64,
                0,
                (self.population as u64).saturating_sub(1),
            ),
        ]
    }

    /// The single-number fields (not the movement tables) with their values and
    /// allowed ranges, in the order [`Config::validate`] checks them (some bounds
    /// follow other fields).
    pub(crate) fn numbers(&self) -> [(&'static str, f64, f64, f64); 9] {
        [
            ("mutation_rate", self.mutation_rate, 0.0, 1.0),
            ("capture_score", self.capture_score, 0.0, D_MAX),
            ("capture_multiplier", self.capture_multiplier, 0.0, 1_000.0),
            ("robot_radius", self.robot_radius, 0.0, 50.0),
            // Far enough apart is still likely enough that drawing a start ends quickly.
            (
                "start_min_sep",
                self.start_min_sep,
                0.0,
                ARENA_SIZE - 2.0 * self.robot_radius,
            ),
            ("obstacle_near", self.obstacle_near, 0.0, 150.0),
            (
                "obstacle_medium",
                self.obstacle_medium,
                self.obstacle_near,
                150.0,
            ),
            ("target_near", self.target_near, 0.0, 60.0),
            ("prey_hazard", self.prey_hazard, 0.0, 150.0),
        ]
    }

    /// Checks every field; the first offending one is named in the error.
    pub fn validate(&self) -> Result<(), ConfigError> {
        for (field, v, lo, hi) in self.counts() {
            check_count(field, v, lo, hi)?;
        }
        for (field, v, lo, hi) in self.numbers() {
            check_range(field, v, lo, hi)?;
        }
        for (table, moves) in [
            ("predator_moves", &self.predator_moves),
            ("prey_moves", &self.prey_moves),
        ] {
            for (code, m) in moves.iter().enumerate() {
                check_range(&format!("{table}.{code}.forward"), m.forward, -50.0, 50.0)?;
                check_range(&format!("{table}.{code}.left"), m.left, -50.0, 50.0)?;
                check_range(&format!("{table}.{code}.turn"), m.turn, -180.0, 180.0)?;
            }
        }
        self.check_work()
    }

    /// Checks that neither evaluation of a generation (on its own starts, on the fixed
    /// positions) exceeds [`MAX_STEPS_PER_EVALUATION`] for one individual or
    /// [`MAX_STEPS_PER_GENERATION`] for the population: each value may be inside its
    /// own range while their product would keep the page or a worker busy for minutes.
    fn check_work(&self) -> Result<(), ConfigError> {
        let steps = u64::from(self.steps);
        let population = self.population as u64;
        let evaluations = [
            (
                "starts_per_generation",
                "starts",
                self.starts_per_generation as u64,
            ),
            (
                "fixed_positions",
                "fixed positions",
                self.fixed_positions as u64,
            ),
        ];
        for (name, what, episodes) in evaluations {
            let one = episodes * steps;
            if one > MAX_STEPS_PER_EVALUATION {
                return Err(ConfigError::new(
                    format!("{name} × steps"),
                    format!(
                        "{episodes} {what} × {steps} steps = {one} steps for one individual, \
                         more than the limit of {MAX_STEPS_PER_EVALUATION}"
                    ),
                ));
            }
        }
        for (name, what, episodes) in evaluations {
            let all = population * episodes * steps;
            if all > MAX_STEPS_PER_GENERATION {
                return Err(ConfigError::new(
                    format!("population × {name} × steps"),
                    format!(
                        "{population} individuals × {episodes} {what} × {steps} steps = {all} \
                         steps for one generation, more than the limit of \
                         {MAX_STEPS_PER_GENERATION}"
                    ),
                ));
            }
        }
        Ok(())
    }

    fn from_json_value(tree: serde_json::Value) -> Result<Config, ConfigError> {
        serde_json::from_value(tree).map_err(|e| {
            let text = e.to_string();
            // The parser's message may quote the input (an unknown variant, a string
            // where a number goes), so it is cut and escaped like any quoted text.
            let text = if text.contains("invalid type: floating point") {
                "must be a whole number".to_string()
            } else {
                crate::quote::shown_within(&text, 200)
            };
            ConfigError::new("config", text)
        })
    }

    /// Parses and validates the JSON form (missing fields take their defaults).
    pub fn from_json(text: &str) -> Result<Config, ConfigError> {
        let tree: serde_json::Value = serde_json::from_str(text).map_err(|e| {
            let e = crate::quote::shown_within(&e.to_string(), 200);
            ConfigError::new("config", format!("not valid JSON: {e}"))
        })?;
        let cfg = Config::from_json_value(tree)?;
        cfg.validate()?;
        Ok(cfg)
    }

    /// The canonical JSON form (field order fixed), also hashed into fingerprints.
    pub fn to_json(&self) -> String {
        serde_json::to_string(self).expect("a Config always serialises")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_valid_and_paper_like() {
        let c = Config::default();
        c.validate().unwrap();
        assert_eq!(c.population, 256);
        assert_eq!(c.steps, 100);
        assert!((D_MAX - 300.0 * 2f64.sqrt()).abs() < 1e-12);
    }

    /// Values each inside their range can multiply into minutes of work for one call
    /// (10,000 fixed positions × 100,000 steps blocked the page's Evaluate for 81 s):
    /// the product is refused, naming it and the limit.
    #[test]
    fn the_work_of_one_evaluation_and_one_generation_is_bounded() {
        let refused = |c: Config| c.validate().unwrap_err().to_string();
        let e = refused(Config {
            fixed_positions: 10_000,
            steps: 100_000,
            ..Config::default()
        });
        assert_eq!(
            e,
            "fixed_positions × steps: 10000 fixed positions × 100000 steps = 1000000000 \
             steps for one individual, more than the limit of 1000000"
        );
        let e = refused(Config {
            population: 10_000,
            starts_per_generation: 1_000,
            steps: 1_000,
            ..Config::default()
        });
        assert!(
            e.starts_with("population × starts_per_generation × steps: 10000 individuals")
                && e.contains("limit of 100000000"),
            "{e}"
        );
        // The edges are allowed.
        Config {
            population: 10_000,
            fixed_positions: 10_000,
            steps: 1,
            starts_per_generation: 1_000,
            ..Config::default()
        }
        .validate()
        .unwrap();
        Config {
            population: 1_000,
            fixed_positions: 100,
            starts_per_generation: 10,
            steps: 1_000,
            ..Config::default()
        }
        .validate()
        .unwrap();
    }

    #[test]
    fn json_round_trip_and_unknown_fields() {
        let c = Config::default();
        assert_eq!(Config::from_json(&c.to_json()).unwrap(), c);
        assert!(Config::from_json(r#"{"popsize": 3}"#).is_err());
        assert!(Config::from_json(r#"{"population": 1}"#).is_err());
        assert_eq!(
            Config::from_json(r#"{"population": 32}"#)
                .unwrap()
                .population,
            32
        );
        assert!(Config::parameter_names().contains(&"prey_moves.7.turn".to_string()));
    }
}
