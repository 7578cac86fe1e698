//! The prey's tie rule (docs/model.md section 5): flee moves within 1e-9 of the
//! farthest from the estimated hazard H are equally far; among them the one whose
//! heading points most directly away from H wins, then table order. Rounding must not
//! decide a tie: with H abeam, Right-Forward and Backup-Left (H at 90°) or Left-Forward
//! and Backup-Right (H at 270°) end exactly equally far in exact arithmetic, and the
//! forward move, which turns away from the hazard, must win.
#![cfg(not(target_arch = "wasm32"))]

mod common;

use common::{model, pose, pose_toward};
use predator_cga::world::geometry::Pose;
use predator_cga::world::movement::{PREY_ACTIONS, WAIT};
use predator_cga::world::prey::{flee_choice, Flight, FLEE_TIE};
use predator_cga::world::sensors::Reading;
use predator_cga::Model;
use proptest::prelude::*;

const RIGHT_FORWARD: u8 = 2;
const LEFT_FORWARD: u8 = 3;

#[track_caller]
fn assert_action(got: u8, want: u8, what: &str) {
    assert_eq!(
        got, want,
        "{what}: expected {}, chose {}",
        PREY_ACTIONS[want as usize], PREY_ACTIONS[got as usize]
    );
}

/// Every legal flee move from `prey` with the hazard estimated from the nearest of
/// `readings`, recomputed here from the model's tables (not through `prey::decide`).
fn flights(m: &Model, prey: &Pose, readings: &[Reading; 8]) -> Vec<Flight> {
    let (i, d) =
        readings
            .iter()
            .map(Reading::nearest)
            .enumerate()
            .fold(
                (0, f64::INFINITY),
                |b, (i, d)| if d < b.1 { (i, d) } else { b },
            );
    let axis = m.prey_sensors.axis(i, prey);
    let h = prey.position + axis.scale(d);
    (0..8u8)
        .filter(|&c| c != WAIT)
        .filter_map(|c| {
            let next = m.prey_moves[c as usize].apply(prey);
            m.arena.contains(next.position, m.radius).then(|| Flight {
                code: c,
                distance: (next.position - h).length(),
                away: next.heading.dot(axis.scale(-1.0)),
            })
        })
        .collect()
}

#[test]
fn a_predator_abeam_on_the_left_sends_the_prey_right_forward() {
    let m = model();
    for heading in [0.0, 17.0, 90.0, 135.0, 200.0, 333.0] {
        for d in [20.0, 25.0, 30.0, 35.0, 39.0] {
            let prey = pose(150.0, 150.0, heading);
            let predator = pose_toward(150.0, 150.0, heading + 90.0, d);
            let (r, action) = m.sense_prey(&prey, &predator);
            assert!(
                (r[1].robot - d).abs() < 1e-9,
                "the 90° SONAR sees it: {r:?}"
            );
            let f = flights(&m, &prey, &r);
            let rf = f.iter().find(|f| f.code == RIGHT_FORWARD).unwrap();
            let bl = f.iter().find(|f| f.code == 7).unwrap();
            assert!(
                (rf.distance - bl.distance).abs() <= FLEE_TIE,
                "a tie: {f:?}"
            );
            assert_action(
                action,
                RIGHT_FORWARD,
                &format!("heading {heading}, distance {d}"),
            );
        }
    }
}

#[test]
fn a_predator_abeam_on_the_right_sends_the_prey_left_forward() {
    let m = model();
    for heading in [0.0, 17.0, 90.0, 135.0, 200.0, 333.0] {
        for d in [20.0, 25.0, 30.0, 35.0, 39.0] {
            let prey = pose(150.0, 150.0, heading);
            let predator = pose_toward(150.0, 150.0, heading + 270.0, d);
            let (r, action) = m.sense_prey(&prey, &predator);
            assert!(
                (r[4].robot - d).abs() < 1e-9,
                "the 270° SONAR sees it: {r:?}"
            );
            assert_action(
                action,
                LEFT_FORWARD,
                &format!("heading {heading}, distance {d}"),
            );
        }
    }
}

#[test]
fn a_wall_abeam_sends_the_prey_forward_and_away() {
    let m = model();
    let far = pose(150.0, 280.0, 0.0);
    for y in [12.0, 20.0, 25.0, 30.0, 39.0] {
        // The bottom wall abeam on the right (heading 0, SONAR 270°).
        let (r, action) = m.sense_prey(&pose(150.0, y, 0.0), &far);
        assert_eq!(r[4].wall, y, "SONAR 270° reads the wall");
        assert_action(action, LEFT_FORWARD, &format!("wall on the right at {y}"));
        // The same wall abeam on the left (heading 180°, SONAR 90°).
        let (r, action) = m.sense_prey(&pose(150.0, y, 180.0), &far);
        assert!(
            (r[1].wall - y).abs() < 1e-9,
            "SONAR 90° reads the wall: {r:?}"
        );
        assert_action(action, RIGHT_FORWARD, &format!("wall on the left at {y}"));
    }
}

#[test]
fn the_tie_rule_itself() {
    let f = |code, distance, away| Flight {
        code,
        distance,
        away,
    };
    // Farthest wins outright.
    assert_eq!(flee_choice(&[f(0, 10.0, 1.0), f(1, 11.0, -1.0)]), Some(1));
    // Within the tolerance: the heading decides, whichever is a hair farther.
    assert_eq!(
        flee_choice(&[f(2, 10.0 + 1e-12, 0.6), f(7, 10.0, -0.6)]),
        Some(2)
    );
    assert_eq!(
        flee_choice(&[f(2, 10.0, 0.6), f(7, 10.0 + 1e-12, -0.6)]),
        Some(2)
    );
    // Just past the tolerance: distance decides again.
    assert_eq!(
        flee_choice(&[f(2, 10.0, 0.6), f(7, 10.0 + 2e-9, -0.6)]),
        Some(7)
    );
    // Equal distance and heading: table order (the order given).
    assert_eq!(flee_choice(&[f(4, 7.0, 0.5), f(5, 7.0, 0.5)]), Some(4));
    // A near-tie below the farthest does not count when another is clearly farthest.
    assert_eq!(
        flee_choice(&[f(1, 5.0, 1.0), f(3, 5.0, 0.0), f(6, 9.0, -1.0)]),
        Some(6)
    );
    assert_eq!(flee_choice(&[]), None);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    /// Over random poses: when the prey flees, its move is within 1e-9 of the farthest
    /// legal one, and no equally far move points more directly away from the hazard.
    #[test]
    fn the_chosen_move_is_farthest_and_best_turned(
        px in 6.0..294.0f64, py in 6.0..294.0f64, ph in 0.0..360.0f64,
        bearing in 0.0..360.0f64, d in 19.3..60.0f64,
    ) {
        let m = model();
        let prey = pose(px, py, ph);
        let predator = pose_toward(px, py, bearing, d);
        let (r, action) = m.sense_prey(&prey, &predator);
        let nearest = r.iter().map(Reading::nearest).fold(f64::INFINITY, f64::min);
        prop_assume!(nearest < m.prey_hazard);
        let f = flights(&m, &prey, &r);
        let farthest = f.iter().map(|f| f.distance).fold(f64::NEG_INFINITY, f64::max);
        let chosen = f.iter().find(|f| f.code == action);
        prop_assert!(chosen.is_some(), "chose {action}, not a legal flee move: {f:?}");
        let chosen = chosen.unwrap();
        prop_assert!(chosen.distance >= farthest - FLEE_TIE, "{chosen:?} in {f:?}");
        for other in f.iter().filter(|o| o.distance >= farthest - FLEE_TIE) {
            prop_assert!(other.away <= chosen.away, "{other:?} beats {chosen:?}");
            if other.away == chosen.away {
                prop_assert!(other.code >= chosen.code, "table order: {other:?} before {chosen:?}");
            }
        }
    }
}
