//! The prey's 64 states from crafted poses (docs/model.md section 10): the predator
//! on each SONAR's axis at every band's edges, a wall square ahead of each SONAR and of
//! each antenna, nothing sensed, an antenna past its length, and equal nearest
//! readings going to the lowest sector, whether the lower one is a wall or the
//! predator. The readings are the episode's own (`Model::sense_prey`), so these pin
//! the mapping from poses, not only from readings; each state is also the episode's
//! fast path's (`Model::prey_state`).

use predator_cga::world::geometry::Pose;
use predator_cga::world::prey_perception::{prey_state, PreyWalls, BAND_EDGES};
use predator_cga::Model;

mod common;
use common::{model, pose, pose_toward};

/// The SONARs' bearings, by sector 1..6.
const SONARS: [f64; 6] = [30.0, 90.0, 150.0, 210.0, 270.0, 330.0];

/// The state from the full readings, checked against the episode's fast path
/// (`Model::prey_state`; tests/prey_fast_state.rs tries it on random poses).
fn state(m: &Model, prey: &Pose, predator: &Pose) -> usize {
    let plain = prey_state(&m.sense_prey(prey, predator).0);
    let fast = m.prey_state(prey, predator, &mut PreyWalls::default());
    assert_eq!(fast, plain, "the fast path at {prey:?}, {predator:?}");
    plain
}

/// Far from the prey in a corner, outside every SONAR's range from the centre.
fn far_predator() -> Pose {
    pose(10.0, 10.0, 0.0)
}

#[test]
fn nothing_sensed_is_state_0() {
    let m = model();
    // At the centre, turned so that no SONAR axis meets a wall within 150.
    assert_eq!(state(&m, &pose(150.0, 150.0, 15.0), &far_predator()), 0);
}

#[test]
fn the_predator_on_each_sonar_axis_at_every_band_edge() {
    let m = model();
    // Distances exactly on the band edges and just below them, and inside each band.
    let mut distances = vec![19.26, 149.999];
    for &edge in &BAND_EDGES[..7] {
        distances.extend([edge - 1e-9, edge, edge + 0.5]);
    }
    for (k, bearing) in SONARS.iter().enumerate() {
        // The prey turned so that this SONAR looks straight up the arena: the predator
        // above it is exactly `d` away (exact in binary), on the axis.
        let prey = pose(150.0, 150.0, 90.0 - bearing);
        for &d in &distances {
            let predator = pose(150.0, 150.0 + d, 0.0);
            let band = BAND_EDGES.iter().position(|&e| d < e).unwrap_or(7);
            assert_eq!(
                state(&m, &prey, &predator),
                8 * (k + 1) + band,
                "SONAR {bearing}°, predator at {d}"
            );
        }
    }
}

#[test]
fn a_wall_ahead_of_each_sonar() {
    let m = model();
    // The gap to the right wall, inside each band (legal poses: at least the radius).
    let gaps = [8.0, 15.0, 25.0, 35.0, 50.0, 75.0, 105.0, 135.0];
    for (k, bearing) in SONARS.iter().enumerate() {
        for (band, &gap) in gaps.iter().enumerate() {
            // This SONAR points along +x at the right wall; its neighbours meet it at
            // twice the gap, every other wall is beyond 150 along its axis.
            let prey = pose(300.0 - gap, 150.0, -bearing);
            assert_eq!(
                state(&m, &prey, &far_predator()),
                8 * (k + 1) + band,
                "SONAR {bearing}°, wall at {gap}"
            );
        }
    }
}

#[test]
fn an_antenna_touching_a_wall_is_sector_7_and_not_past_its_length() {
    let m = model();
    for antenna in [45.0, -45.0] {
        // The antenna points at the right wall 8 away; the nearest SONAR axis is 15°
        // off it, so that SONAR reads 8 / cos 15° = 8.28: the antenna is nearer.
        let prey = pose(292.0, 150.0, -antenna);
        assert_eq!(state(&m, &prey, &far_predator()), 56, "antenna {antenna}°");
        // 10.5 away the antenna (length 10) feels nothing; the SONAR 15° off reads
        // 10.87, band 1 of its own sector.
        let prey = pose(289.5, 150.0, -antenna);
        let sonar = if antenna > 0.0 { 1 } else { 6 };
        assert_eq!(
            state(&m, &prey, &far_predator()),
            8 * sonar + 1,
            "{antenna}°"
        );
    }
}

#[test]
fn equal_walls_go_to_the_lowest_sector() {
    let m = model();
    // At the centre facing +x, the 90° and 270° SONARs both meet a wall at 150: the
    // 90° one (sector 2) wins, in band 7 (the SONARs' range is inclusive).
    assert_eq!(
        state(&m, &pose(150.0, 150.0, 0.0), &far_predator()),
        8 * 2 + 7
    );
}

#[test]
fn a_wall_and_the_predator_equally_near_go_to_the_lowest_sector() {
    let m = model();
    // The lower sector is the wall's: the 90° SONAR meets the top wall 50 away, the
    // 270° one sees the predator 50 away below.
    let prey = pose(150.0, 250.0, 0.0);
    assert_eq!(state(&m, &prey, &pose(150.0, 200.0, 0.0)), 8 * 2 + 4);
    // The lower sector is the predator's: the 90° SONAR sees it 50 away above, the
    // 270° one meets the bottom wall 50 away.
    let prey = pose(150.0, 50.0, 0.0);
    assert_eq!(state(&m, &prey, &pose(150.0, 100.0, 0.0)), 8 * 2 + 4);
    // Without the tie, the nearer one wins whatever its sector.
    assert_eq!(state(&m, &prey, &pose(150.0, 101.0, 0.0)), 8 * 5 + 4);
}

#[test]
fn a_predator_on_the_seam_of_two_sonars_goes_to_the_lower_sector() {
    let m = model();
    let prey = pose(150.0, 150.0, 15.0);
    // Seams at 0° (SONARs 330° and 30°), 60° (30° and 90°), 180° (150° and 210°):
    // both SONARs see it, the lower sector wins.
    for (seam, sector) in [(0.0, 1), (60.0, 1), (180.0, 3), (240.0, 4)] {
        let predator = pose_toward(150.0, 150.0, 15.0 + seam, 70.0);
        assert_eq!(
            state(&m, &prey, &predator),
            8 * sector + 5,
            "predator on the seam at {seam}°"
        );
    }
}
