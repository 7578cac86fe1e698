//! The prey's fixed behaviour (paper section 2: "If there is a nearby obstacle, it
//! moves away from it. Otherwise, it stays where it is."), as docs/model.md section 5
//! reads it.
//!
//! It cannot tell the predator from a wall. Its nearest reading of eight (six SONARs,
//! two antennas) decides: at `prey_hazard` or farther it waits; nearer, it estimates
//! the hazard at the end of that sensor's axis and makes the legal movement that ends
//! farthest from it ([`flee_choice`] holds the tie rule). It never waits while fleeing,
//! so a cornered prey turns away.

use crate::world::arena::Arena;
use crate::world::geometry::{max, Pose, Vec2};
use crate::world::movement::{Move, WAIT};
use crate::world::sensors::{Reading, SensorArray};

/// Two flee moves whose distances from the hazard lie within this of each other are
/// equally far. Mirror-image moves (Right-Forward and Backup-Left when the hazard is
/// abeam) end exactly as far away in exact arithmetic, but rounding separates them by
/// about 1e-14; a tolerance far above rounding and far below any real difference in a
/// move (hundredths of a unit) keeps rounding from deciding.
pub const FLEE_TIE: f64 = 1e-9;

/// One legal flee move, as the tie rule weighs it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Flight {
    /// The movement code (Table 1).
    pub code: u8,
    /// The distance of the move's resulting centre from the estimated hazard.
    pub distance: f64,
    /// How directly the move's resulting heading points away from the hazard: its dot
    /// product with the unit direction from the hazard to the prey's current centre.
    pub away: f64,
}

/// The tie rule: the farthest flight, where every flight within [`FLEE_TIE`] of the
/// farthest counts as equally far; among those, the one whose heading points most
/// directly away from the hazard (largest `away`); then the first in `flights`' order
/// (table order). None when there is no flight.
#[inline(always)]
pub fn flee_choice(flights: &[Flight]) -> Option<u8> {
    let farthest = flights
        .iter()
        .fold(f64::NEG_INFINITY, |m, f| max(m, f.distance));
    let mut best: Option<&Flight> = None;
    for f in flights.iter().filter(|f| f.distance >= farthest - FLEE_TIE) {
        if best.is_none_or(|b| f.away > b.away) {
            best = Some(f);
        }
    }
    best.map(|f| f.code)
}

/// Where the prey believes the hazard it flees from is: at the end of its nearest
/// reading's axis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hazard {
    /// The estimated hazard, in arena coordinates.
    pub at: Vec2,
    /// The unit axis of the sensor that reads it, from the prey's centre.
    pub axis: Vec2,
}

/// The hazard the prey flees from at `pose` with these `readings`: its nearest reading
/// (the first of equals) when nearer than the `hazard` distance, else none (it waits).
#[inline(always)]
pub fn estimate(
    sensors: &SensorArray<8>,
    hazard: f64,
    pose: &Pose,
    readings: &[Reading; 8],
) -> Option<Hazard> {
    let mut nearest = (f64::INFINITY, 0);
    for (i, r) in readings.iter().enumerate() {
        let d = r.nearest();
        if d < nearest.0 {
            nearest = (d, i);
        }
    }
    if nearest.0 >= hazard {
        return None;
    }
    let axis = sensors.axis(nearest.1, pose);
    Some(Hazard {
        at: pose.position + axis.scale(nearest.0),
        axis,
    })
}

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
    let Some(Hazard { at: h, axis }) = estimate(sensors, hazard, pose, readings) else {
        return WAIT;
    };
    let away_from_hazard = axis.scale(-1.0);
    let mut flights = [Flight {
        code: WAIT,
        distance: 0.0,
        away: 0.0,
    }; 8];
    let mut n = 0;
    for (code, m) in moves.iter().enumerate() {
        if code as u8 == WAIT {
            continue;
        }
        let next = m.apply(pose);
        if !arena.contains(next.position, radius) {
            continue;
        }
        flights[n] = Flight {
            code: code as u8,
            distance: (next.position - h).length(),
            away: next.heading.dot(away_from_hazard),
        };
        n += 1;
    }
    // Rotations are always legal, so there is always a flight.
    flee_choice(&flights[..n]).unwrap_or(WAIT)
}
