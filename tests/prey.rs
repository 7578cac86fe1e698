//! The prey's fixed behaviour (docs/model.md section 5): it waits unless its nearest
//! reading is below `prey_hazard` (40); then it estimates the hazard at the end of that
//! sensor's axis and makes the legal non-Wait movement that ends farthest from it,
//! breaking ties by the heading that points most directly away. It cannot tell the
//! predator from a wall, and a cornered prey turns instead of freezing.
//!
//! Every chosen move below is worked out by hand in the comment above it: positions
//! from x' = x + f·cos h − l·sin h, y' = y + f·sin h + l·cos h, distances to the
//! estimated hazard H.

mod common;

use common::{assert_close, model, pose, pose_toward};
use predator_cga::world::geometry::Pose;
use predator_cga::world::movement::{PREY_ACTIONS, WAIT};
use predator_cga::world::sensors::Reading;

const FORWARDS: u8 = 0;
const ROTATE_RIGHT: u8 = 4;
const ROTATE_LEFT: u8 = 5;
const BACKUP_RIGHT: u8 = 6;
const BACKUP_LEFT: u8 = 7;

fn decide(prey: Pose, predator: Pose) -> ([Reading; 8], u8) {
    model().sense_prey(&prey, &predator)
}

#[track_caller]
fn assert_action(got: u8, want: u8) {
    assert_eq!(
        got, want,
        "expected {}, chose {}",
        PREY_ACTIONS[want as usize], PREY_ACTIONS[got as usize]
    );
}

#[test]
fn waits_when_nothing_is_near() {
    // Centre of the arena: the nearest readings are the 90°/270° walls at 150 and the
    // predator at 100.
    let (r, action) = decide(pose(150.0, 150.0, 0.0), pose(150.0, 250.0, 0.0));
    assert_close(r[1].nearest(), 100.0, 1e-9, "SONAR 90°");
    assert_action(action, WAIT);
    // Nothing sensed at all is also a Wait: (150, 150) facing 45° sees no wall within
    // 150 along any axis, and the predator is out of range.
    let (r, action) = decide(pose(150.0, 150.0, 45.0), pose(10.0, 10.0, 0.0));
    assert!(r.iter().all(|x| !x.detects()), "{r:?}");
    assert_action(action, WAIT);
}

#[test]
fn waits_at_exactly_40_and_flees_below_it() {
    // A wall at exactly 40 below the 270° SONAR: at least 40 → Wait.
    let far = pose(150.0, 280.0, 0.0);
    let (r, action) = decide(pose(150.0, 40.0, 0.0), far);
    assert_eq!(r[4].wall, 40.0);
    assert_action(action, WAIT);
    // 39.9 → flee.
    let (_, action) = decide(pose(150.0, 39.9, 0.0), far);
    assert_ne!(action, WAIT);
    // The same edge with the predator as the hazard.
    let (_, action) = decide(pose(150.0, 150.0, 0.0), pose(150.0, 190.0, 0.0));
    assert_action(action, WAIT);
    let (_, action) = decide(pose(150.0, 150.0, 0.0), pose(150.0, 189.9, 0.0));
    assert_ne!(action, WAIT);
}

#[test]
fn flees_from_the_predator_along_the_farthest_move() {
    // Prey at (150, 150) facing +x; the predator at bearing 30°, distance 20, on the
    // 30° SONAR's axis, so H = the predator's centre = (167.3205, 160). The moves
    // (dx = f, dy = l at heading 0) end at, and that far from H:
    //   Forwards      (155.00, 150.05)  15.84
    //   Right-Forward (152.38, 148.89)  18.62
    //   Left-Forward  (152.38, 151.11)  17.39
    //   Rotations     (150.00, 150.00)  20.00
    //   Backup-Right  (147.62, 151.11)  21.61
    //   Backup-Left   (147.62, 148.89)  22.62  ← farthest
    let (r, action) = decide(
        pose(150.0, 150.0, 0.0),
        pose_toward(150.0, 150.0, 30.0, 20.0),
    );
    assert_close(r[0].robot, 20.0, 1e-9, "SONAR 30°");
    assert_action(action, BACKUP_LEFT);
}

#[test]
fn flees_from_a_wall_along_the_farthest_move() {
    // Prey at (150, 25) facing 280°. The 330° SONAR (world 250°) meets the bottom wall
    // at 25 / sin 70° = 26.604, the nearest reading (the 30° SONAR, world 310°, reads
    // 32.6; the antennas 30.5 and 43.6 are beyond their length 10). H = (140.90, 0).
    // With cos 280° = 0.17365, sin 280° = −0.98481:
    //   Forwards      (150.92, 20.08)  22.44
    //   Right-Forward (149.32, 22.46)  23.99
    //   Left-Forward  (151.51, 22.85)  25.19
    //   Rotations     (150.00, 25.00)  26.60
    //   Backup-Right  (150.68, 27.54)  29.22  ← farthest
    //   Backup-Left   (148.49, 27.15)  28.19
    let (r, action) = decide(pose(150.0, 25.0, 280.0), pose(150.0, 250.0, 0.0));
    assert_close(
        r[5].wall,
        25.0 / 70f64.to_radians().sin(),
        1e-9,
        "SONAR 330°",
    );
    assert_action(action, BACKUP_RIGHT);
}

#[test]
fn the_predator_is_a_hazard_like_a_wall() {
    // The wall case above, moved to the open: the predator sits where the 330° SONAR's
    // axis met the wall, 26.604 away. The prey cannot tell them apart: same H relative
    // to itself, same choice.
    let d = 25.0 / 70f64.to_radians().sin();
    let prey = pose(150.0, 150.0, 280.0);
    let (r, action) = decide(prey, pose_toward(150.0, 150.0, 250.0, d));
    assert_close(r[5].robot, d, 1e-9, "SONAR 330° sees the predator");
    assert_eq!(r[5].wall, f64::INFINITY);
    assert_action(action, BACKUP_RIGHT);
}

#[test]
fn a_prey_facing_open_ground_flees_forwards() {
    // Predator straight behind at 25 (bearing 180°, on the edge of the 150° and 210°
    // SONARs; the 150° one comes first): H = (125, 150) + 25·(cos 150°, sin 150°)
    // = (103.35, 162.5). From (125, 150) facing +x:
    //   Forwards (130, 150.05) 29.41 ← farthest; Right-Forward 27.62; Left-Forward 26.59.
    let (_, action) = decide(pose(125.0, 150.0, 0.0), pose(100.0, 150.0, 0.0));
    assert_action(action, FORWARDS);
}

#[test]
fn a_cornered_prey_turns_away_instead_of_freezing() {
    // Prey at (8, 8) facing into the bottom-left corner (225°), the predator right
    // behind it at 7 (world 40°, relative 175°: only the 150° SONAR sees it). The walls
    // read 8 (antennas) and 8.28 (SONARs 30°/330°), so the predator is the hazard:
    // H = (8, 8) + 7·(cos 15°, sin 15°) = (14.76, 9.81).
    // Forwards, Right-Forward and Left-Forward run into the walls (x' or y' < 6);
    // Backup-Right ends at (10.47, 8.90), 4.39 from H, and Backup-Left at
    // (8.90, 10.47), 5.90: both closer than staying (7). The rotations stay at 7; the
    // tie is broken by the heading: away from H is (−0.966, −0.259), Rotate-Right
    // faces 180° (cosine 0.966), Rotate-Left 270° (cosine 0.259).
    let prey = pose(8.0, 8.0, 225.0);
    let (r, action) = decide(prey, pose_toward(8.0, 8.0, 40.0, 7.0));
    assert_close(r[2].robot, 7.0, 1e-9, "SONAR 150°");
    assert_eq!(r[3].robot, f64::INFINITY, "175° is outside the 210° field");
    assert_close(r[6].wall, 8.0, 1e-9, "antenna 45°");
    assert_action(action, ROTATE_RIGHT);

    // The mirror image: the predator at world 50° (relative −175°, the 210° SONAR,
    // world axis 75°): H = (9.81, 14.76); away from H is (−0.259, −0.966), so
    // Rotate-Left (270°) points more directly away.
    let (r, action) = decide(prey, pose_toward(8.0, 8.0, 50.0, 7.0));
    assert_close(r[3].robot, 7.0, 1e-9, "SONAR 210°");
    assert_action(action, ROTATE_LEFT);
}

#[test]
fn the_chosen_move_always_passes_the_movement_check() {
    // Over a grid of poses near the walls with the predator close, the chosen move is
    // never Wait while a reading is below 40, and never leaves the arena.
    let m = model();
    for x in [6.0, 7.5, 10.0, 20.0, 150.0, 280.0, 292.5, 294.0] {
        for y in [6.0, 9.0, 30.0, 150.0, 285.0, 294.0] {
            for h in (0..360).step_by(15) {
                let prey = pose(x, y, f64::from(h));
                let predator = pose_toward(x, y, f64::from(h) + 170.0, 15.0);
                let (r, action) = m.sense_prey(&prey, &predator);
                let nearest = r.iter().map(Reading::nearest).fold(f64::INFINITY, f64::min);
                if nearest < 40.0 {
                    assert_ne!(action, WAIT, "({x}, {y}, {h}°) reading {nearest}");
                } else {
                    assert_eq!(action, WAIT, "({x}, {y}, {h}°) reading {nearest}");
                }
                let after = m.prey_moves[action as usize].apply(&prey);
                assert!(
                    m.arena.contains(after.position, m.radius),
                    "({x}, {y}, {h}°) chose illegal {}",
                    PREY_ACTIONS[action as usize]
                );
            }
        }
    }
}

/// In an episode, where the simulation remembers a calm pose and lets the walls alone
/// decide with the predator far, the prey moves as its full readings say, every step;
/// and a still move (Wait) leaves the pose exactly as moving by it does.
#[test]
fn the_prey_in_an_episode_moves_as_its_full_readings_say() {
    use predator_cga::cga::operators::random_chromosome;
    use predator_cga::cga::random::trial_rng;
    use predator_cga::world::episode::Simulation;
    let m = model();
    let mut rng = trial_rng(21);
    let (mut calm_waits, mut flights) = (0, 0);
    for _ in 0..400 {
        let c = random_chromosome(&mut rng);
        let start = m.draw_start(&mut rng);
        let mut sim = Simulation::new(&m, &start);
        while !sim.finished(&m) {
            let (_, want) = m.sense_prey(&sim.prey, &sim.predator);
            let remembered = sim.prey_memory == Some(sim.prey);
            let prey = sim.prey;
            let (_, got) = sim.advance(&m, &c);
            assert_eq!(got, want, "at step {} of {start:?}", sim.t);
            if got == WAIT {
                let moved = m.prey_moves[usize::from(WAIT)].apply(&prey);
                let moved = if m.arena.contains(moved.position, m.radius) {
                    moved
                } else {
                    prey
                };
                assert_eq!(format!("{:?}", sim.prey), format!("{moved:?}"));
                calm_waits += usize::from(remembered);
            } else {
                flights += 1;
            }
        }
    }
    assert!(calm_waits > 1000 && flights > 100, "{calm_waits} {flights}");
}
