//! The prey's 64 states, for an evolved prey (docs/model.md section 11; the paper's
//! section 6 names evolving the prey as its next step).
//!
//! The prey cannot tell the predator from a wall [paper]: over its eight readings (six
//! SONARs, two antennas; the predator counts where a SONAR sees it, as for the rule
//! prey of section 5) it takes the nearest. Its state is 8·sector + band: the sector
//! is 0 when nothing is sensed, 1–6 for the SONAR at 30°, 90°, 150°, 210°, 270°, 330°
//! and 7 for either antenna; the band is the nearest distance's band (edges in
//! [`BAND_EDGES`]). Equal nearest readings go to the lowest sector. With nothing sensed
//! the state is 0, so states 1–7 and 57–63 never run: 50 states are reachable.

use crate::world::sensors::Reading;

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
