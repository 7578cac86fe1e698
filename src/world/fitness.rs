//! Scoring an episode (paper Eqs. 1 and 2, read as docs/model.md section 7 explains).
//!
//! After each step t the score is s_t = D_max − d_t (Eq. 1); a score above 405 is a
//! capture and ends the episode, and a capturing score is tripled. The `paper` variant
//! keeps the best step score and gives a capture at step t_c the value 3s + 3s/t_c²
//! (the time bonus rewards fast captures); `literal` keeps the maximum of s' + s'/t²
//! over all steps, which makes step 1 alone worth 2·s_1.

use crate::config::{FitnessVariant, D_MAX};
use crate::world::geometry::max;

/// Accumulates one episode's fitness step by step.
#[derive(Clone, Copy, Debug)]
pub struct EpisodeScore {
    variant: FitnessVariant,
    capture_score: f64,
    multiplier: f64,
    best: f64,
    captured_at: Option<u32>,
}

impl EpisodeScore {
    pub fn new(variant: FitnessVariant, capture_score: f64, multiplier: f64) -> Self {
        EpisodeScore {
            variant,
            capture_score,
            multiplier,
            best: 0.0,
            captured_at: None,
        }
    }

    /// Records step `t` (1-based) ending at centre distance `distance`; returns true on
    /// a capture, after which the episode ends.
    #[inline]
    pub fn observe(&mut self, t: u32, distance: f64) -> bool {
        let s = D_MAX - distance;
        let captured = s > self.capture_score;
        let t2 = f64::from(t) * f64::from(t);
        let value = match (self.variant, captured) {
            (FitnessVariant::Paper, false) => s,
            (_, true) => {
                let s3 = self.multiplier * s;
                s3 + s3 / t2
            }
            (FitnessVariant::Literal, false) => s + s / t2,
        };
        if captured && self.variant == FitnessVariant::Paper {
            self.best = value;
        } else {
            self.best = max(self.best, value);
        }
        if captured {
            self.captured_at = Some(t);
        }
        captured
    }

    /// This score with its best so far set to `best` and no capture: an episode
    /// resumed from a snapshot taken before it ended ([`crate::world::episode::Snapshot`]).
    #[inline]
    pub fn resumed_at(self, best: f64) -> Self {
        EpisodeScore {
            best,
            captured_at: None,
            ..self
        }
    }

    /// The episode's fitness so far.
    pub fn value(&self) -> f64 {
        self.best
    }

    /// The step of the capture, if any.
    pub fn captured_at(&self) -> Option<u32> {
        self.captured_at
    }
}

/// The prey's score for one episode (docs/model.md section 10): if it was never
/// captured, the closest the predator came (`closest`, at least `capture_distance`);
/// if captured at step `t_c` of `steps`, `capture_distance · t_c / steps`. So surviving
/// longer is better, and any escape beats any capture.
#[inline]
pub fn prey_score(
    captured_at: Option<u32>,
    closest: f64,
    steps: u32,
    capture_distance: f64,
) -> f64 {
    match captured_at {
        None => closest,
        Some(t) => capture_distance * f64::from(t) / f64::from(steps.max(1)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn any_escape_beats_any_capture_and_later_captures_beat_earlier() {
        let d = D_MAX - 405.0;
        assert_eq!(prey_score(None, 200.0, 100, d), 200.0);
        assert!(prey_score(None, d, 100, d) >= prey_score(Some(100), d, 100, d));
        assert!(prey_score(Some(90), d, 100, d) > prey_score(Some(10), d, 100, d));
        assert!((prey_score(Some(50), d, 100, d) - d / 2.0).abs() < 1e-12);
    }
}
