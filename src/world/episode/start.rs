//! Where an episode begins: both robots' poses, drawn uniformly in the arena with the
//! centres at least `start_min_sep` apart (docs/model.md section 6), or read from a
//! file or a link.

use crate::draw::uniform;
use crate::world::episode::model::Model;
use crate::world::geometry::Pose;
use rand::RngCore;
use serde::{Deserialize, Serialize};

/// Where an episode begins.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Start {
    pub predator: Pose,
    pub prey: Pose,
}

impl Start {
    /// From `[px, py, ph, qx, qy, qh]`, headings in degrees.
    pub fn from_degrees(v: [f64; 6]) -> Self {
        Start {
            predator: Pose::from_degrees(v[0], v[1], v[2]),
            prey: Pose::from_degrees(v[3], v[4], v[5]),
        }
    }

    /// As `[px, py, ph, qx, qy, qh]`, headings in degrees.
    pub fn to_degrees(&self) -> [f64; 6] {
        [
            self.predator.position.x,
            self.predator.position.y,
            self.predator.heading_degrees(),
            self.prey.position.x,
            self.prey.position.y,
            self.prey.heading_degrees(),
        ]
    }
}

impl Model {
    /// At most this many starts are drawn for one. The configuration keeps
    /// `start_min_sep` at most the side s of the square the centres are drawn in, and
    /// two uniform points in a square of side s lie s or more apart with probability
    /// 13/6 − π + 1 ≈ 0.0251 (and more likely at any smaller separation). So all
    /// 10,000 draws fail with a probability below 0.975^10000 < 2^-365: the bound
    /// changes no result of any run. It is there for a source that is not random.
    pub const START_DRAWS: u32 = 10_000;

    /// Draws a start position (docs/model.md section 6): predator x, y, heading, then
    /// prey x, y, heading, all six redrawn while the centres are closer than
    /// `start_min_sep`, at most [`Model::START_DRAWS`] times; then the last draw's
    /// robots are put in opposite corners, which are far enough apart.
    pub fn draw_start(&self, rng: &mut impl RngCore) -> Start {
        let (lo, hi) = (self.radius, self.arena.size - self.radius);
        let mut headings = (0.0, 0.0);
        for _ in 0..Self::START_DRAWS {
            let px = uniform(rng, lo, hi);
            let py = uniform(rng, lo, hi);
            let ph = uniform(rng, 0.0, 360.0);
            let qx = uniform(rng, lo, hi);
            let qy = uniform(rng, lo, hi);
            let qh = uniform(rng, 0.0, 360.0);
            let start = Start::from_degrees([px, py, ph, qx, qy, qh]);
            if start.predator.position.distance(start.prey.position) >= self.start_min_sep {
                return start;
            }
            headings = (ph, qh);
        }
        Start::from_degrees([lo, lo, headings.0, hi, hi, headings.1])
    }

    /// Whether a start has both robots legally placed.
    pub fn start_is_legal(&self, s: &Start) -> bool {
        self.arena.contains(s.predator.position, self.radius)
            && self.arena.contains(s.prey.position, self.radius)
    }
}

/// Why a trial's fixed start position cannot be had.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FixedStartError {
    /// The trial has none (`fixed_positions` is 0): nothing to replay from, or nothing
    /// to evaluate on when `evaluating`.
    None { evaluating: bool },
    /// There is no fixed start `start` (1-based) among `count`.
    Missing { start: usize, count: usize },
}

impl std::fmt::Display for FixedStartError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            FixedStartError::None { evaluating } => write!(
                f,
                "This run has no fixed start positions (fixed_positions is 0){}",
                if *evaluating {
                    " to evaluate on."
                } else {
                    "; choose a random start."
                }
            ),
            FixedStartError::Missing { start, count } => write!(
                f,
                "Start position {start} does not exist: choose 1 to {count}."
            ),
        }
    }
}

impl std::error::Error for FixedStartError {}

/// Fixed start `start` (1-based) of a trial's `fixed` start positions.
pub fn fixed_start(fixed: &[Start], start: usize) -> Result<&Start, FixedStartError> {
    if fixed.is_empty() {
        return Err(FixedStartError::None { evaluating: false });
    }
    start
        .checked_sub(1)
        .and_then(|i| fixed.get(i))
        .ok_or(FixedStartError::Missing {
            start,
            count: fixed.len(),
        })
}

/// A trial's `fixed` start positions to evaluate on: an error when there are none.
pub fn fixed_to_evaluate(fixed: &[Start]) -> Result<&[Start], FixedStartError> {
    if fixed.is_empty() {
        Err(FixedStartError::None { evaluating: true })
    } else {
        Ok(fixed)
    }
}
