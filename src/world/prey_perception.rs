//! The prey's 64 states, for an evolved prey (docs/model.md section 10; the paper's
//! section 6 names evolving the prey as its next step).
//!
//! The prey cannot tell the predator from a wall [paper]: over its eight readings (six
//! SONARs, two antennas; the predator counts where a SONAR sees it, as for the rule
//! prey of section 5) it takes the nearest. Its state is 8·sector + band: the sector
//! is 0 when nothing is sensed, 1–6 for the SONAR at 30°, 90°, 150°, 210°, 270°, 330°
//! and 7 for either antenna; the band is the nearest distance's band (edges in
//! [`BAND_EDGES`]). Equal nearest readings go to the lowest sector. With nothing sensed
//! the state is 0, so states 1–7 and 57–63 never run: 50 states are reachable.

use crate::world::arena::Arena;
use crate::world::geometry::{Pose, Vec2};
use crate::world::sensors::{Reading, SensorArray};

/// The upper edges of the distance bands 0..7: [0,10), [10,20), [20,30), [30,40),
/// [40,60), [60,90), [90,120), [120,150]. The last is inclusive: a SONAR's range is 150.
pub const BAND_EDGES: [f64; 8] = [10.0, 20.0, 30.0, 40.0, 60.0, 90.0, 120.0, 150.0];

/// The sectors' names, by index: what the prey's state rows are called.
pub const SECTOR_NAMES: [&str; 8] = [
    "nothing",
    "sonar 30°",
    "sonar 90°",
    "sonar 150°",
    "sonar 210°",
    "sonar 270°",
    "sonar 330°",
    "antenna",
];

/// The bands' names, by index: what the prey's state columns are called.
pub const BAND_NAMES: [&str; 8] = [
    "0–10",
    "10–20",
    "20–30",
    "30–40",
    "40–60",
    "60–90",
    "90–120",
    "120–150",
];

/// The sector of reading `i` of the prey's sensor table (six SONARs, then two antennas).
#[inline]
fn sector_of(i: usize) -> usize {
    (i + 1).min(7)
}

/// The band of a nearest distance (at most 150, the SONARs' range).
#[inline]
pub fn band_of(distance: f64) -> usize {
    BAND_EDGES[..7]
        .iter()
        .position(|&edge| distance < edge)
        .unwrap_or(7)
}

/// The prey's state from its eight readings (every sensor read to its own range).
#[inline]
pub fn prey_state(readings: &[Reading; 8]) -> usize {
    let mut nearest = (f64::INFINITY, 0);
    for (i, r) in readings.iter().enumerate() {
        let d = r.nearest();
        // Strictly nearer: an equal reading of a later sensor keeps the lower sector.
        if d < nearest.0 {
            nearest = (d, i);
        }
    }
    if nearest.0.is_finite() {
        8 * sector_of(nearest.1) + band_of(nearest.0)
    } else {
        0
    }
}

/// The nearest of the prey's wall readings at one pose, kept while the prey stays
/// there: the walls' part of every reading depends on the prey's pose alone, and a
/// prey that Waits (or whose move the walls block) keeps its pose, often for many
/// steps. An episode holds one ([`fast_prey_state`]); a new one matches no pose.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PreyWalls {
    /// The pose read, as the bits of x, y and the heading's two components. A pose's
    /// numbers are never NaN, so the empty cache's all-ones bits match none.
    at: [u64; 4],
    /// The nearest wall reading (`INFINITY` when no sensor reads a wall).
    nearest: f64,
    /// The first sensor that reads `nearest`.
    sensor: u8,
}

impl Default for PreyWalls {
    fn default() -> Self {
        PreyWalls {
            at: [u64::MAX; 4],
            nearest: f64::INFINITY,
            sensor: 0,
        }
    }
}

impl PreyWalls {
    /// The nearest wall reading at `pose` and the first sensor reading it, read again
    /// only when `pose` is not the pose last read (bit for bit).
    #[inline(always)]
    fn at(
        &mut self,
        sensors: &SensorArray<8>,
        arena: &Arena,
        pose: &Pose,
        clearance: f64,
    ) -> (f64, usize) {
        let at = [
            pose.position.x.to_bits(),
            pose.position.y.to_bits(),
            pose.heading.x.to_bits(),
            pose.heading.y.to_bits(),
        ];
        if at != self.at {
            let mut nearest = (f64::INFINITY, 0);
            for i in 0..8 {
                let d = sensors.wall(i, arena, pose, clearance);
                // Strictly nearer: the first sensor keeps a tie, as in `prey_state`.
                if d < nearest.0 {
                    nearest = (d, i);
                }
            }
            *self = PreyWalls {
                at,
                nearest: nearest.0,
                sensor: nearest.1 as u8,
            };
        }
        (self.nearest, usize::from(self.sensor))
    }
}

/// A wall reading is the gap to a wall (at least the clearance) divided by one
/// component of a unit axis. Rounding can leave a heading's length a little off 1
/// after many turns (about 1e-16 a step); a predator nearer than the clearance by this
/// factor is nearer than every wall reading whatever the axes.
const CLEARANCE_MARGIN: f64 = 1.0 + 1e-6;

/// The prey's state at `prey`, with `rel` the predator's offset from it and `dist` its
/// length: [`prey_state`] of the readings `sensors.read_within(arena, prey, rel, dist,
/// INFINITY, ..)` gives, bit for bit, computing only the readings that can be nearest
/// (docs/model.md section 10, "What a co-evolution generation costs"). The walls'
/// nearest reading comes from `walls` while the prey keeps its pose; the predator is
/// looked for only where it is within reach (a SONAR's field holds it) and no farther
/// than the nearest wall; and a predator nearer than the clearance wins without any
/// wall being read.
#[inline(always)]
pub fn fast_prey_state(
    sensors: &SensorArray<8>,
    arena: &Arena,
    prey: &Pose,
    rel: Vec2,
    dist: f64,
    walls: &mut PreyWalls,
) -> usize {
    // The first sensor that sees the predator, if one does: the lowest sector wins a tie.
    let seen_by = || (0..8).find(|&i| sensors.robot(i, prey, rel, dist).is_finite());
    let clearance = arena.clearance(prey.position);
    if dist * CLEARANCE_MARGIN < clearance {
        if let Some(i) = seen_by() {
            return 8 * sector_of(i) + band_of(dist);
        }
    }
    let (wall, wall_sensor) = walls.at(sensors, arena, prey, clearance);
    if dist <= wall {
        if let Some(i) = seen_by() {
            // On a tie with the wall, the lower sensor's sector.
            let i = if dist < wall { i } else { i.min(wall_sensor) };
            return 8 * sector_of(i) + band_of(dist);
        }
    }
    if wall.is_finite() {
        8 * sector_of(wall_sensor) + band_of(wall)
    } else {
        0
    }
}

/// Whether the prey's state can occur by its definition: 0 (nothing sensed) and 8–56.
/// States 1–7 (sector 0 with a band) and 57–63 (an antenna beyond 10) never run, so
/// their blocks drift freely and the page greys them out.
pub fn prey_state_reachable(state: usize) -> bool {
    state == 0 || (8..=56).contains(&state)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn readings(values: [(f64, f64); 8]) -> [Reading; 8] {
        values.map(|(wall, robot)| Reading { wall, robot })
    }

    const NONE: (f64, f64) = (f64::INFINITY, f64::INFINITY);

    #[test]
    fn nothing_sensed_is_state_0() {
        assert_eq!(prey_state(&[Reading::NOTHING; 8]), 0);
    }

    #[test]
    fn the_nearest_reading_gives_sector_and_band() {
        let mut r = [NONE; 8];
        r[1] = (35.0, f64::INFINITY); // the 90° SONAR's wall: sector 2, band 3
        r[4] = (f64::INFINITY, 61.0);
        assert_eq!(prey_state(&readings(r)), 8 * 2 + 3);
        r[4] = (f64::INFINITY, 19.3); // the predator at 270°: sector 5, band 1
        assert_eq!(prey_state(&readings(r)), 8 * 5 + 1);
        r[7] = (4.0, f64::INFINITY); // an antenna touching a wall: sector 7, band 0
        assert_eq!(prey_state(&readings(r)), 8 * 7);
    }

    #[test]
    fn equal_readings_go_to_the_lowest_sector() {
        let mut r = [NONE; 8];
        r[2] = (f64::INFINITY, 50.0);
        r[1] = (f64::INFINITY, 50.0);
        assert_eq!(prey_state(&readings(r)), 8 * 2 + 4);
    }

    #[test]
    fn band_edges_are_half_open_but_the_last() {
        assert_eq!(band_of(0.0), 0);
        assert_eq!(band_of(9.999), 0);
        assert_eq!(band_of(10.0), 1);
        assert_eq!(band_of(39.999), 3);
        assert_eq!(band_of(40.0), 4);
        assert_eq!(band_of(60.0), 5);
        assert_eq!(band_of(90.0), 6);
        assert_eq!(band_of(120.0), 7);
        assert_eq!(band_of(150.0), 7);
    }

    #[test]
    fn fifty_states_are_reachable() {
        assert_eq!((0..64).filter(|&s| prey_state_reachable(s)).count(), 50);
    }
}
