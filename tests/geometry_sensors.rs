//! The sensors on hand-built poses (docs/model.md sections 3 and 4): walls along each
//! axis, the other robot inside a field of view, every edge inclusive, and the
//! predator's eight obstacle and eight target situations as the readings decide them.
//!
//! Every expected number is worked out from docs/model.md's geometry (sections 1 and 3)
//! in the comment beside it; the arena is [0, 300]², headings are counter-clockwise
//! from +x.

mod common;

use common::{assert_close, model, pose, pose_toward};
use predator_cga::world::geometry::{Pose, Vec2};
use predator_cga::world::perception::{Percept, Situation};
use predator_cga::world::sensors::{predator as p, Reading};

const INF: f64 = f64::INFINITY;
const TOL: f64 = 1e-9;

fn sense(predator: Pose, prey: Pose) -> ([Reading; 7], Percept) {
    model().sense_predator(&predator, &prey)
}

fn obstacle_at(x: f64, y: f64, heading: f64) -> Situation {
    // The obstacle channel sees walls only, so where the prey is does not matter.
    let (_, percept) = sense(pose(x, y, heading), pose(10.0, 10.0, 0.0));
    percept.obstacle
}

/// The predator in open ground: at (100, 150) facing +x the SONAR's wall is 200 away,
/// each IR axis (±30°) reaches the front wall at 200/cos 30° = 230.9 or a side wall
/// at 150/sin 30° = 300, and each antenna axis is as far. No prey in any field.
fn open_predator() -> Pose {
    pose(100.0, 150.0, 0.0)
}

/// The prey at `distance` and `bearing` (positive left) from the open predator.
fn prey_at(bearing: f64, distance: f64) -> Pose {
    pose_toward(100.0, 150.0, bearing, distance)
}

fn target(bearing: f64, distance: f64) -> Situation {
    let (_, percept) = sense(open_predator(), prey_at(bearing, distance));
    percept.target
}

#[test]
fn pose_bearings_are_positive_to_the_left() {
    let me = pose(100.0, 100.0, 0.0);
    assert_close(me.bearing_to(Vec2::new(100.0, 150.0)), 90.0, TOL, "left");
    assert_close(me.bearing_to(Vec2::new(100.0, 50.0)), -90.0, TOL, "right");
    assert_close(me.bearing_to(Vec2::new(50.0, 100.0)), -180.0, TOL, "behind");
    let me = pose(100.0, 100.0, 217.0);
    // A point at world 247° is 30° to the left of a heading of 217°.
    let q = pose_toward(100.0, 100.0, 247.0, 10.0).position;
    assert_close(me.bearing_to(q), 30.0, 1e-9, "heading 217");
}

#[test]
fn nothing_in_reach_reads_infinity_everywhere() {
    // Prey straight behind at 80: outside the SONAR's ±30° and the lights' ±45°.
    let (r, percept) = sense(open_predator(), pose(20.0, 150.0, 0.0));
    assert_eq!(r, [Reading::NOTHING; 7]);
    assert_eq!(r[p::SONAR].wall, INF);
    assert_eq!(percept.obstacle, Situation::None);
    assert_eq!(percept.target, Situation::None);
    assert_eq!(percept.state(), 0, "block 0 is (none, none)");
}

#[test]
fn obstacle_none() {
    assert_eq!(obstacle_at(100.0, 150.0, 0.0), Situation::None);
}

#[test]
fn obstacle_near_front_beats_farther_sides() {
    // (280, 150) facing +x: SONAR wall 20; each IR axis meets the front wall at
    // 20 / cos 30° = 23.094 (both ≤ 50, so near_left and near_right candidates at 23.094);
    // antennas at 20 / cos 25° = 22.07 > 9.5 are not touched. Front 20 is the nearest.
    let (r, percept) = sense(pose(280.0, 150.0, 0.0), pose(150.0, 150.0, 0.0));
    assert_eq!(r[p::SONAR].wall, 20.0);
    assert_close(r[p::IR_LEFT].wall, 40.0 / 3f64.sqrt(), TOL, "IR left");
    assert_close(r[p::IR_RIGHT].wall, 40.0 / 3f64.sqrt(), TOL, "IR right");
    assert_eq!(r[p::ANTENNA_LEFT].wall, INF);
    assert_eq!(r[p::ANTENNA_RIGHT].wall, INF);
    assert_eq!(percept.obstacle, Situation::NearFront);
}

#[test]
fn obstacle_medium_front() {
    // (250, 150) facing +x: SONAR 50 (25 ≤ 50 < 75); IR 50 / cos 30° = 57.7 > 50.
    let (r, percept) = sense(pose(250.0, 150.0, 0.0), pose(100.0, 150.0, 0.0));
    assert_eq!(r[p::SONAR].wall, 50.0);
    assert_eq!(r[p::IR_LEFT].wall, INF);
    assert_eq!(r[p::IR_RIGHT].wall, INF);
    assert_eq!(percept.obstacle, Situation::MediumFront);
}

#[test]
fn obstacle_far_ahead_and_the_sonar_range_edge() {
    // SONAR 100 → far_ahead.
    assert_eq!(obstacle_at(200.0, 150.0, 0.0), Situation::FarAhead);
    // SONAR exactly 150 is in range (inclusive); 150.1 is not.
    let (r, percept) = sense(pose(150.0, 150.0, 0.0), pose(50.0, 150.0, 0.0));
    assert_eq!(r[p::SONAR].wall, 150.0);
    assert_eq!(percept.obstacle, Situation::FarAhead);
    let (r, percept) = sense(pose(149.9, 150.0, 0.0), pose(50.0, 150.0, 0.0));
    assert_eq!(r[p::SONAR].wall, INF);
    assert_eq!(percept.obstacle, Situation::None);
}

#[test]
fn obstacle_sonar_thresholds_25_and_75() {
    // SONAR exactly 75 is far_ahead (medium needs < 75); 74.9 is medium_front.
    assert_eq!(obstacle_at(225.0, 150.0, 0.0), Situation::FarAhead);
    assert_eq!(obstacle_at(225.1, 150.0, 0.0), Situation::MediumFront);
    // SONAR exactly 25 is medium_front; the IR axes meet the wall at 25 / cos 30° = 28.9,
    // a far_left/far_right candidate, but farther than the SONAR.
    assert_eq!(obstacle_at(275.0, 150.0, 0.0), Situation::MediumFront);
    assert_eq!(obstacle_at(275.1, 150.0, 0.0), Situation::NearFront);
}

#[test]
fn obstacle_near_and_far_on_each_side() {
    // Facing +x at y = 10: the right IR axis (−30°) meets the bottom wall at
    // 10 / sin 30° = 20 < 25 → near_right; the right antenna at 10 / sin 25° = 23.7
    // is not touched; the SONAR (200 to the front wall) is out of range.
    let (r, percept) = sense(pose(100.0, 10.0, 0.0), pose(100.0, 150.0, 0.0));
    assert_close(r[p::IR_RIGHT].wall, 20.0, TOL, "IR right");
    assert_eq!(r[p::ANTENNA_RIGHT].wall, INF);
    assert_eq!(r[p::IR_LEFT].wall, INF);
    assert_eq!(r[p::SONAR].wall, INF);
    assert_eq!(percept.obstacle, Situation::NearRight);
    // y = 20: IR right 40 (≥ 25, ≤ 50) → far_right.
    let (r, percept) = sense(pose(100.0, 20.0, 0.0), pose(100.0, 150.0, 0.0));
    assert_close(r[p::IR_RIGHT].wall, 40.0, TOL, "IR right");
    assert_eq!(percept.obstacle, Situation::FarRight);
    // The mirror images at the top wall.
    let (r, percept) = sense(pose(100.0, 290.0, 0.0), pose(100.0, 150.0, 0.0));
    assert_close(r[p::IR_LEFT].wall, 20.0, TOL, "IR left");
    assert_eq!(r[p::IR_RIGHT].wall, INF);
    assert_eq!(percept.obstacle, Situation::NearLeft);
    let (r, percept) = sense(pose(100.0, 280.0, 0.0), pose(100.0, 150.0, 0.0));
    assert_close(r[p::IR_LEFT].wall, 40.0, TOL, "IR left");
    assert_eq!(percept.obstacle, Situation::FarLeft);
}

#[test]
fn ir_range_edge_at_exactly_50_and_a_nearer_side_beats_a_farther_front() {
    // Heading 30° at (250, 150): the right IR axis points along +x, 50 from the wall,
    // exactly at its range: far_right at 50. The SONAR axis (30°) meets the right wall
    // at 50 / cos 30° = 57.7 (medium_front candidate), farther, so the side wins.
    // The left IR (60°) meets the right wall at 100 > 50.
    let (r, percept) = sense(pose(250.0, 150.0, 30.0), pose(50.0, 150.0, 0.0));
    assert_eq!(r[p::IR_RIGHT].wall, 50.0);
    assert_close(r[p::SONAR].wall, 100.0 / 3f64.sqrt(), TOL, "SONAR");
    assert_eq!(r[p::IR_LEFT].wall, INF);
    assert_eq!(percept.obstacle, Situation::FarRight);
    // 0.1 farther the IR reads nothing and the front wall is the only obstacle.
    let (r, percept) = sense(pose(249.9, 150.0, 30.0), pose(50.0, 150.0, 0.0));
    assert_eq!(r[p::IR_RIGHT].wall, INF);
    assert_eq!(percept.obstacle, Situation::MediumFront);
}

#[test]
fn ir_near_threshold_at_exactly_25() {
    // Heading 30° at (275, 150): right IR exactly 25 → far (near needs < 25); the SONAR
    // at 25 / cos 30° = 28.9 is farther.
    let (r, percept) = sense(pose(275.0, 150.0, 30.0), pose(50.0, 150.0, 0.0));
    assert_eq!(r[p::IR_RIGHT].wall, 25.0);
    assert_eq!(percept.obstacle, Situation::FarRight);
    let (_, percept) = sense(pose(275.1, 150.0, 30.0), pose(50.0, 150.0, 0.0));
    assert_eq!(percept.obstacle, Situation::NearRight);
}

#[test]
fn antenna_touches_at_exactly_9_5() {
    // Heading 25° at (290.5, 150): the right antenna (−25°) points along +x and meets
    // the wall at exactly 9.5, its length: touched, reading 9.5. The left antenna (50°)
    // meets it at 9.5 / cos 50° = 14.8: not touched. The nearest obstacle is the
    // touched antenna, so near_right.
    let (r, percept) = sense(pose(290.5, 150.0, 25.0), pose(50.0, 150.0, 0.0));
    assert_eq!(r[p::ANTENNA_RIGHT].wall, 9.5);
    assert_eq!(r[p::ANTENNA_LEFT].wall, INF);
    assert_eq!(r[p::ANTENNA_RIGHT].robot, INF, "antennas report walls only");
    assert_eq!(percept.obstacle, Situation::NearRight);
    // 0.1 farther it is not touched.
    let (r, _) = sense(pose(290.4, 150.0, 25.0), pose(50.0, 150.0, 0.0));
    assert_eq!(r[p::ANTENNA_RIGHT].wall, INF);
    // The mirror image with the left antenna.
    let (r, percept) = sense(pose(290.5, 150.0, -25.0), pose(50.0, 150.0, 0.0));
    assert_eq!(r[p::ANTENNA_LEFT].wall, 9.5);
    assert_eq!(r[p::ANTENNA_RIGHT].wall, INF);
    assert_eq!(percept.obstacle, Situation::NearLeft);
}

#[test]
fn the_obstacle_channel_ignores_the_prey() {
    // The prey 50 ahead is in the SONAR's field: the SONAR sees it as a robot, but the
    // obstacle channel (walls only) stays none; the lights see it: medium_front.
    let (r, percept) = sense(open_predator(), prey_at(0.0, 50.0));
    assert_eq!(r[p::SONAR].wall, INF);
    assert_close(r[p::SONAR].robot, 50.0, TOL, "SONAR robot");
    assert_eq!(percept.obstacle, Situation::None);
    assert_eq!(percept.target, Situation::MediumFront);
    // Infra-red and antennas never see the prey, even right beside them.
    let (r, _) = sense(open_predator(), prey_at(30.0, 10.0));
    for i in [p::IR_LEFT, p::IR_RIGHT, p::ANTENNA_LEFT, p::ANTENNA_RIGHT] {
        assert_eq!(r[i].robot, INF, "sensor {i}");
    }
}

#[test]
fn target_none_behind_and_out_of_range() {
    assert_eq!(target(180.0, 50.0), Situation::None);
    assert_eq!(target(90.0, 20.0), Situation::None);
    assert_eq!(target(0.0, 150.5), Situation::None);
}

#[test]
fn target_far_ahead_at_exactly_150() {
    let (r, percept) = sense(open_predator(), pose(250.0, 150.0, 0.0));
    assert_eq!(r[p::SONAR].robot, 150.0);
    assert_eq!(r[p::LIGHT_LEFT].robot, INF);
    assert_eq!(percept.target, Situation::FarAhead);
}

#[test]
fn target_sonar_field_edge_at_30_degrees() {
    // At 100 the lights (range 60) are out; only the SONAR's ±30° decides.
    assert_eq!(target(30.0, 100.0), Situation::FarAhead);
    assert_eq!(target(-30.0, 100.0), Situation::FarAhead);
    assert_eq!(target(30.5, 100.0), Situation::None);
    assert_eq!(target(-30.5, 100.0), Situation::None);
    let (r, _) = sense(open_predator(), prey_at(30.0, 100.0));
    assert_close(r[p::SONAR].robot, 100.0, TOL, "SONAR at its edge");
}

#[test]
fn target_seen_by_both_lights_is_front() {
    // +5° is within 7.5° of the heading: both lights see it.
    let (r, percept) = sense(open_predator(), prey_at(5.0, 40.0));
    assert_close(r[p::LIGHT_LEFT].robot, 40.0, TOL, "left light");
    assert_close(r[p::LIGHT_RIGHT].robot, 40.0, TOL, "right light");
    assert_eq!(percept.target, Situation::MediumFront);
    assert_eq!(target(5.0, 20.0), Situation::NearFront);
    assert_eq!(target(-5.0, 20.0), Situation::NearFront);
    // The overlap's edges ±7.5° are inclusive; 8° is the left light's alone.
    assert_eq!(target(7.5, 40.0), Situation::MediumFront);
    assert_eq!(target(-7.5, 40.0), Situation::MediumFront);
    assert_eq!(target(8.0, 40.0), Situation::FarLeft);
    assert_eq!(target(-8.0, 40.0), Situation::FarRight);
}

#[test]
fn target_seen_by_one_light_is_a_side() {
    let (r, percept) = sense(open_predator(), prey_at(10.0, 40.0));
    assert_close(r[p::LIGHT_LEFT].robot, 40.0, TOL, "left light");
    assert_eq!(r[p::LIGHT_RIGHT].robot, INF);
    assert_eq!(percept.target, Situation::FarLeft);
    assert_eq!(target(10.0, 20.0), Situation::NearLeft);
    let (r, percept) = sense(open_predator(), prey_at(-10.0, 40.0));
    assert_eq!(r[p::LIGHT_LEFT].robot, INF);
    assert_close(r[p::LIGHT_RIGHT].robot, 40.0, TOL, "right light");
    assert_eq!(percept.target, Situation::FarRight);
    assert_eq!(target(-10.0, 20.0), Situation::NearRight);
}

#[test]
fn target_light_outer_edges_at_45_degrees() {
    assert_eq!(target(45.0, 40.0), Situation::FarLeft);
    assert_eq!(target(45.0, 20.0), Situation::NearLeft);
    assert_eq!(target(-45.0, 40.0), Situation::FarRight);
    assert_eq!(target(-45.0, 20.0), Situation::NearRight);
    // Just outside, and outside the SONAR's ±30° too: nothing.
    assert_eq!(target(45.5, 40.0), Situation::None);
    assert_eq!(target(-45.5, 40.0), Situation::None);
}

#[test]
fn target_light_range_60_and_near_threshold_30() {
    // Exactly 60 is in the lights' range; beyond it only the SONAR sees the prey.
    assert_eq!(target(0.0, 60.0), Situation::MediumFront);
    assert_eq!(target(0.0, 60.5), Situation::FarAhead);
    assert_eq!(target(5.0, 70.0), Situation::FarAhead);
    // Beyond 60 at ±40°: the lights would, the SONAR (±30°) does not.
    assert_eq!(target(40.0, 70.0), Situation::None);
    // Near needs d < 30.
    assert_eq!(target(0.0, 30.0), Situation::MediumFront);
    assert_eq!(target(0.0, 29.9), Situation::NearFront);
    assert_eq!(target(10.0, 30.0), Situation::FarLeft);
    assert_eq!(target(10.0, 29.9), Situation::NearLeft);
    assert_eq!(target(-10.0, 30.0), Situation::FarRight);
    assert_eq!(target(-10.0, 29.9), Situation::NearRight);
}

#[test]
fn state_combines_obstacle_and_target() {
    // (280, 150) facing +x: near_front wall (5); the prey 20 ahead: near_front (5).
    let (_, percept) = sense(pose(280.0, 150.0, 0.0), pose(295.0, 150.0, 0.0));
    assert_eq!(percept.obstacle, Situation::NearFront);
    assert_eq!(percept.target, Situation::NearFront);
    assert_eq!(percept.state(), 8 * 5 + 5);
    // Far_left wall (4) and prey at −10°, 40: far_right (2).
    let (_, percept) = sense(
        pose(100.0, 280.0, 0.0),
        pose_toward(100.0, 280.0, -10.0, 40.0),
    );
    assert_eq!(percept.state(), 8 * 4 + 2);
}

// --- the prey's sensors ---

const PREY_SONAR_30: usize = 0;
const PREY_SONAR_90: usize = 1;
const PREY_SONAR_150: usize = 2;
const PREY_SONAR_210: usize = 3;
const PREY_SONAR_270: usize = 4;
const PREY_SONAR_330: usize = 5;
const PREY_ANTENNA_45: usize = 6;
const PREY_ANTENNA_315: usize = 7;

fn sense_prey(prey: Pose, predator: Pose) -> [Reading; 8] {
    model().sense_prey(&prey, &predator).0
}

#[test]
fn prey_sonar_walls_along_each_axis() {
    // At the centre facing +x: the 90° and 270° axes meet walls at exactly 150 (in
    // range, inclusive); the diagonal axes at 150 / cos 30° = 173.2 (out of range).
    // The predator at 100 at bearing 90° is in the 90° SONAR's field [60°, 120°] only.
    let r = sense_prey(pose(150.0, 150.0, 0.0), pose(150.0, 250.0, 0.0));
    assert_eq!(r[PREY_SONAR_90].wall, 150.0);
    assert_close(r[PREY_SONAR_90].robot, 100.0, TOL, "predator");
    assert_close(r[PREY_SONAR_90].nearest(), 100.0, TOL, "reading = min");
    assert_eq!(r[PREY_SONAR_270].wall, 150.0);
    assert_eq!(r[PREY_SONAR_270].robot, INF);
    for i in [
        PREY_SONAR_30,
        PREY_SONAR_150,
        PREY_SONAR_210,
        PREY_SONAR_330,
    ] {
        assert_eq!(r[i], Reading::NOTHING, "sensor {i}");
    }
    for i in [PREY_ANTENNA_45, PREY_ANTENNA_315] {
        assert_eq!(r[i], Reading::NOTHING, "antenna {i}");
    }
}

#[test]
fn prey_sonar_reading_is_the_nearer_of_wall_and_predator() {
    // Predator nearer than the wall: prey at (150, 50) facing +x, the 270° axis meets
    // the bottom wall at 50, the predator 30 below it is in that field.
    let r = sense_prey(pose(150.0, 50.0, 0.0), pose(150.0, 20.0, 0.0));
    assert_eq!(r[PREY_SONAR_270].wall, 50.0);
    assert_close(r[PREY_SONAR_270].robot, 30.0, TOL, "predator");
    assert_close(r[PREY_SONAR_270].nearest(), 30.0, TOL, "reading");
    // Wall nearer than the predator: prey at (150, 100), predator at 105, bearing −62°
    // (inside [−120°, −60°]), legally placed at y = 100 − 105 sin 62° = 7.3.
    let r = sense_prey(
        pose(150.0, 100.0, 0.0),
        pose_toward(150.0, 100.0, -62.0, 105.0),
    );
    assert_eq!(r[PREY_SONAR_270].wall, 100.0);
    assert_close(r[PREY_SONAR_270].robot, 105.0, TOL, "predator");
    assert_eq!(r[PREY_SONAR_330].robot, INF, "−62° is outside [−60°, 0°]");
    assert_close(r[PREY_SONAR_270].nearest(), 100.0, TOL, "reading");
}

#[test]
fn prey_sonar_sees_the_predator_within_150_and_30_degrees() {
    // Prey at (150, 100) facing +x; predator straight left (bearing 90°).
    let r = sense_prey(pose(150.0, 100.0, 0.0), pose(150.0, 250.0, 0.0));
    assert_eq!(r[PREY_SONAR_90].robot, 150.0, "exactly at range");
    let r = sense_prey(pose(150.0, 100.0, 0.0), pose(150.0, 260.0, 0.0));
    assert_eq!(
        r[PREY_SONAR_90],
        Reading::NOTHING,
        "160 is out of range, wall 200"
    );
    // At bearing 60° the predator is on the edge of both the 30° and 90° fields.
    let r = sense_prey(
        pose(150.0, 100.0, 0.0),
        pose_toward(150.0, 100.0, 60.0, 50.0),
    );
    assert_close(r[PREY_SONAR_30].robot, 50.0, TOL, "edge of 30°");
    assert_close(r[PREY_SONAR_90].robot, 50.0, TOL, "edge of 90°");
    assert_eq!(r[PREY_SONAR_150].robot, INF);
}

#[test]
fn prey_antennas_see_walls_only() {
    // The predator 7.07 away at bearing 45°, right on the 45° antenna's axis: the
    // antenna ignores it; the 30° SONAR (field [0°, 60°]) sees it.
    let r = sense_prey(pose(150.0, 150.0, 0.0), pose(155.0, 155.0, 0.0));
    assert_eq!(r[PREY_ANTENNA_45], Reading::NOTHING);
    assert_close(r[PREY_SONAR_30].robot, 50f64.sqrt(), TOL, "SONAR 30°");
    // Heading 45° at (290, 150): the 315° antenna points along +x and meets the wall at
    // exactly 10, its length: touched. The 45° antenna points along +y: 150 away.
    let r = sense_prey(pose(290.0, 150.0, 45.0), pose(100.0, 150.0, 0.0));
    assert_eq!(r[PREY_ANTENNA_315].wall, 10.0);
    assert_eq!(r[PREY_ANTENNA_45].wall, INF);
    let r = sense_prey(pose(289.9, 150.0, 45.0), pose(100.0, 150.0, 0.0));
    assert_eq!(r[PREY_ANTENNA_315].wall, INF);
}
