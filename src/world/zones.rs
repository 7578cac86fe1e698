//! Where the predator's situations lie around it (docs/model.md section 4): the zones
//! its perception ([`crate::world::perception`]) divides its surroundings into, so the
//! page can draw them. They are derived from the same sensor table and thresholds the
//! perception reads, and `tests/perception_zones.rs` checks that a prey or a wall
//! inside each zone is perceived as that zone's situation.
//!
//! - The **target** channel sees the prey's LEDs: the two light sensors' fields overlap
//!   in front (near_front, medium_front), each covers its own side beyond the overlap
//!   (near/far left and right), split at `target_near`; further ahead, within the
//!   SONAR's field, only the SONAR sees it (far_ahead).
//! - The **obstacle** channel measures walls along the axes of the SONAR, the infra-red
//!   sensors and the antennas; each axis is split where a wall there would be near,
//!   medium or far (`obstacle_near`, `obstacle_medium`). The nearest wall wins, so a
//!   band is what that one sensor would report.

use crate::world::perception::{Percept, Situation, Thresholds};
use crate::world::sensors::{predator as p, Reading, Sensor, PREDATOR_SENSORS};

/// A wedge of the predator's surroundings where the prey is perceived as `situation`:
/// bearings `from..to` (degrees, relative to the heading, positive to the left) and
/// distances `inner..outer` from the predator's centre.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TargetZone {
    pub situation: Situation,
    pub from: f64,
    pub to: f64,
    pub inner: f64,
    pub outer: f64,
}

/// A stretch of one sensor's axis (`sensor`, an index of [`PREDATOR_SENSORS`]) where a
/// wall, if it were the nearest, would be perceived as `situation`: distances
/// `from..to` from the predator's centre.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ObstacleBand {
    pub situation: Situation,
    pub sensor: usize,
    pub from: f64,
    pub to: f64,
}

impl TargetZone {
    /// Whether the predator perceives the prey in this zone.
    pub fn holds(&self, percept: &Percept) -> bool {
        self.situation == percept.target
    }
}

impl ObstacleBand {
    /// Whether this band is the predator's obstacle situation: the situation it
    /// perceives, with its sensor's wall reading inside the band.
    pub fn holds(&self, percept: &Percept, readings: &[Reading; 7]) -> bool {
        let wall = readings[self.sensor].wall;
        self.situation == percept.obstacle && wall >= self.from && wall <= self.to
    }
}

/// The sensor's field as bearings (low, high).
fn field(s: &Sensor) -> (f64, f64) {
    (s.bearing - s.half_fov, s.bearing + s.half_fov)
}

/// The seven zones of the target channel (every situation but none), near before far.
pub fn target_zones(t: &Thresholds) -> [TargetZone; 7] {
    let left = &PREDATOR_SENSORS[p::LIGHT_LEFT];
    let right = &PREDATOR_SENSORS[p::LIGHT_RIGHT];
    let sonar = &PREDATOR_SENSORS[p::SONAR];
    let ((left_lo, left_hi), (right_lo, right_hi)) = (field(left), field(right));
    let range = left.range.min(right.range);
    let near = t.target_near.clamp(0.0, range);
    let (sonar_lo, sonar_hi) = field(sonar);
    let zone = |situation, from, to, inner, outer| TargetZone {
        situation,
        from,
        to,
        inner,
        outer,
    };
    [
        zone(Situation::NearFront, left_lo, right_hi, 0.0, near),
        zone(Situation::MediumFront, left_lo, right_hi, near, range),
        zone(Situation::NearLeft, right_hi, left_hi, 0.0, near),
        zone(Situation::FarLeft, right_hi, left_hi, near, range),
        zone(Situation::NearRight, right_lo, left_lo, 0.0, near),
        zone(Situation::FarRight, right_lo, left_lo, near, range),
        zone(
            Situation::FarAhead,
            sonar_lo,
            sonar_hi,
            range.min(sonar.range),
            sonar.range,
        ),
    ]
}

/// The nine bands of the obstacle channel: three along the SONAR's axis, two along
/// each infra-red sensor's, one along each antenna.
pub fn obstacle_bands(t: &Thresholds) -> [ObstacleBand; 9] {
    let band = |situation, sensor: usize, from: f64, to: f64| {
        let range = PREDATOR_SENSORS[sensor].range;
        ObstacleBand {
            situation,
            sensor,
            from: from.clamp(0.0, range),
            to: to.clamp(0.0, range),
        }
    };
    let (near, medium) = (t.obstacle_near, t.obstacle_medium.max(t.obstacle_near));
    [
        band(Situation::NearFront, p::SONAR, 0.0, near),
        band(Situation::MediumFront, p::SONAR, near, medium),
        band(Situation::FarAhead, p::SONAR, medium, f64::INFINITY),
        band(Situation::NearLeft, p::IR_LEFT, 0.0, near),
        band(Situation::FarLeft, p::IR_LEFT, near, f64::INFINITY),
        band(Situation::NearRight, p::IR_RIGHT, 0.0, near),
        band(Situation::FarRight, p::IR_RIGHT, near, f64::INFINITY),
        band(Situation::NearLeft, p::ANTENNA_LEFT, 0.0, f64::INFINITY),
        band(Situation::NearRight, p::ANTENNA_RIGHT, 0.0, f64::INFINITY),
    ]
}
