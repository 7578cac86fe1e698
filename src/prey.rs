//! The prey's fixed behaviour (paper section 2: "If there is a nearby obstacle, it
//! moves away from it. Otherwise, it stays where it is.").
//!
//! It cannot tell the predator from a wall. Its nearest reading of eight (six SONARs,
//! two antennas) decides: at `prey_hazard` or farther it waits; nearer, it estimates
//! the hazard at the end of that sensor's axis and makes the legal movement that ends
//! farthest from it, breaking ties by the heading that points most directly away, then
//! by table order. It never waits while fleeing, so a cornered prey turns away.

use crate::arena::Arena;
use crate::geometry::{Pose, Vec2};
use crate::movement::{Move, WAIT};
use crate::sensors::{Reading, SensorArray};

/// Chooses the prey's movement code from its readings this step.
// Always inlined (see `Model::sense_predator_at`).
#[inline(always)]
pub fn decide(
    sensors: &SensorArray<8>,
    moves: &[Move; 8],
    arena: &Arena,
    radius: f64,
    hazard: f64,
    pose: &Pose,
    readings: &[Reading; 8],
) -> u8 {
    let mut nearest = (f64::INFINITY, 0);
    for (i, r) in readings.iter().enumerate() {
        let d = r.nearest();
        if d < nearest.0 {
            nearest = (d, i);
        }
    }
    if nearest.0 >= hazard {
        return WAIT;
    }
    let h = pose.position + sensors.axis(nearest.1, pose).scale(nearest.0);
    let mut best: Option<(u8, f64, f64)> = None;
    for (code, m) in moves.iter().enumerate() {
        if code as u8 == WAIT {
            continue;
        }
        let next = m.apply(pose);
        if !arena.contains(next.position, radius) {
            continue;
        }
        let away = next.position - h;
        let dist = away.length();
        let better = match best {
            None => true,
            Some((_, bd, ba)) => {
                dist > bd || (dist == bd && alignment(next.heading, away, dist) > ba)
            }
        };
        if better {
            best = Some((code as u8, dist, alignment(next.heading, away, dist)));
        }
    }
    // Rotations are always legal, so there is always a candidate.
    best.map_or(WAIT, |b| b.0)
}

/// The cosine between a heading and the direction away from the hazard.
#[inline]
fn alignment(heading: Vec2, away: Vec2, dist: f64) -> f64 {
    if dist > 0.0 {
        heading.dot(away) / dist
    } else {
        0.0
    }
}
