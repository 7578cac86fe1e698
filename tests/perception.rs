//! The predator's 64 states from its readings (docs/model.md section 4): the
//! nearest-obstacle rule with its tie order (front, then left, then right), the
//! distance thresholds, the target channel from the two light sensors and the SONAR,
//! and state = 8·obstacle + target. Readings here are built by hand, so every case is
//! exact.

mod common;

use predator_cga::world::perception::{perceive, Percept, Situation, Thresholds, SITUATION_NAMES};
use predator_cga::world::sensors::{predator as p, Reading, PREDATOR_SENSORS};
use predator_cga::{Config, Model};

const INF: f64 = f64::INFINITY;

fn defaults() -> Thresholds {
    let c = Config::default();
    Thresholds {
        obstacle_near: c.obstacle_near,
        obstacle_medium: c.obstacle_medium,
        target_near: c.target_near,
    }
}

fn wall(d: f64) -> Reading {
    Reading {
        wall: d,
        robot: INF,
    }
}

fn robot(d: f64) -> Reading {
    Reading {
        wall: INF,
        robot: d,
    }
}

/// Readings with the given walls (sensor index, distance) and nothing else.
fn walls(list: &[(usize, f64)]) -> [Reading; 7] {
    let mut r = [Reading::NOTHING; 7];
    for &(i, d) in list {
        r[i] = wall(d);
    }
    r
}

fn obstacle(list: &[(usize, f64)]) -> Situation {
    perceive(&defaults(), &walls(list)).obstacle
}

fn target(left: f64, right: f64, sonar: f64) -> Situation {
    let mut r = [Reading::NOTHING; 7];
    r[p::LIGHT_LEFT] = robot(left);
    r[p::LIGHT_RIGHT] = robot(right);
    r[p::SONAR] = robot(sonar);
    perceive(&defaults(), &r).target
}

#[test]
fn the_default_thresholds_are_the_specs() {
    let t = defaults();
    assert_eq!(
        (t.obstacle_near, t.obstacle_medium, t.target_near),
        (25.0, 75.0, 30.0)
    );
}

#[test]
fn situations_are_in_table_2_order() {
    assert_eq!(
        SITUATION_NAMES,
        [
            "none",
            "near_right",
            "far_right",
            "near_left",
            "far_left",
            "near_front",
            "medium_front",
            "far_ahead"
        ]
    );
    for (i, s) in Situation::ALL.iter().enumerate() {
        assert_eq!(*s as usize, i);
        assert_eq!(s.name(), SITUATION_NAMES[i]);
    }
}

#[test]
fn state_is_eight_obstacle_plus_target() {
    for o in Situation::ALL {
        for t in Situation::ALL {
            let percept = Percept {
                obstacle: o,
                target: t,
            };
            let s = percept.state();
            assert_eq!(s, 8 * (o as usize) + t as usize);
            assert_eq!(Percept::from_state(s), percept);
        }
    }
    let last = Percept {
        obstacle: Situation::FarAhead,
        target: Situation::FarAhead,
    };
    assert_eq!(last.state(), 63);
    let far = Percept::from_state(8 * 2 + 6);
    assert_eq!(far.obstacle, Situation::FarRight);
    assert_eq!(far.target, Situation::MediumFront);
}

#[test]
fn no_candidate_is_none() {
    assert_eq!(obstacle(&[]), Situation::None);
    assert_eq!(perceive(&defaults(), &[Reading::NOTHING; 7]).state(), 0);
}

#[test]
fn sonar_wall_classes() {
    assert_eq!(obstacle(&[(p::SONAR, 0.0)]), Situation::NearFront);
    assert_eq!(obstacle(&[(p::SONAR, 24.999)]), Situation::NearFront);
    assert_eq!(obstacle(&[(p::SONAR, 25.0)]), Situation::MediumFront);
    assert_eq!(obstacle(&[(p::SONAR, 74.999)]), Situation::MediumFront);
    assert_eq!(obstacle(&[(p::SONAR, 75.0)]), Situation::FarAhead);
    assert_eq!(obstacle(&[(p::SONAR, 150.0)]), Situation::FarAhead);
}

#[test]
fn infra_red_classes() {
    assert_eq!(obstacle(&[(p::IR_LEFT, 24.999)]), Situation::NearLeft);
    assert_eq!(obstacle(&[(p::IR_LEFT, 25.0)]), Situation::FarLeft);
    assert_eq!(obstacle(&[(p::IR_LEFT, 50.0)]), Situation::FarLeft);
    assert_eq!(obstacle(&[(p::IR_RIGHT, 24.999)]), Situation::NearRight);
    assert_eq!(obstacle(&[(p::IR_RIGHT, 25.0)]), Situation::FarRight);
    assert_eq!(obstacle(&[(p::IR_RIGHT, 50.0)]), Situation::FarRight);
}

#[test]
fn a_touched_antenna_is_near() {
    assert_eq!(obstacle(&[(p::ANTENNA_LEFT, 9.5)]), Situation::NearLeft);
    assert_eq!(obstacle(&[(p::ANTENNA_RIGHT, 9.5)]), Situation::NearRight);
    // The touched antenna (9) is nearer than the same side's IR (40, far).
    assert_eq!(
        obstacle(&[(p::ANTENNA_LEFT, 9.0), (p::IR_LEFT, 40.0)]),
        Situation::NearLeft
    );
}

#[test]
fn the_nearest_candidate_wins() {
    // A nearer side wall beats a farther front wall, and vice versa.
    assert_eq!(
        obstacle(&[(p::SONAR, 31.0), (p::IR_RIGHT, 30.0)]),
        Situation::FarRight
    );
    assert_eq!(
        obstacle(&[(p::SONAR, 29.0), (p::IR_RIGHT, 30.0)]),
        Situation::MediumFront
    );
    assert_eq!(
        obstacle(&[(p::SONAR, 100.0), (p::IR_LEFT, 45.0)]),
        Situation::FarLeft
    );
    assert_eq!(
        obstacle(&[(p::SONAR, 10.0), (p::IR_LEFT, 12.0), (p::IR_RIGHT, 11.0)]),
        Situation::NearFront
    );
    // Left against right: the nearer side.
    assert_eq!(
        obstacle(&[(p::IR_LEFT, 40.0), (p::IR_RIGHT, 39.0)]),
        Situation::FarRight
    );
    assert_eq!(
        obstacle(&[(p::IR_LEFT, 39.0), (p::IR_RIGHT, 40.0)]),
        Situation::FarLeft
    );
    // Distance decides, not the class: the SONAR at 8 beats a touched antenna at 9,
    // and a touched antenna at 9 beats a far SONAR wall.
    assert_eq!(
        obstacle(&[(p::SONAR, 8.0), (p::ANTENNA_RIGHT, 9.0)]),
        Situation::NearFront
    );
    assert_eq!(
        obstacle(&[(p::SONAR, 100.0), (p::ANTENNA_RIGHT, 9.0)]),
        Situation::NearRight
    );
}

#[test]
fn ties_prefer_front_then_left_then_right() {
    // Front and left tie → front.
    assert_eq!(
        obstacle(&[(p::SONAR, 30.0), (p::IR_LEFT, 30.0)]),
        Situation::MediumFront
    );
    // Front and right tie → front.
    assert_eq!(
        obstacle(&[(p::SONAR, 9.0), (p::ANTENNA_RIGHT, 9.0)]),
        Situation::NearFront
    );
    // Left and right tie → left, whichever sensors they come from.
    assert_eq!(
        obstacle(&[(p::IR_LEFT, 20.0), (p::IR_RIGHT, 20.0)]),
        Situation::NearLeft
    );
    assert_eq!(
        obstacle(&[(p::IR_LEFT, 40.0), (p::IR_RIGHT, 40.0)]),
        Situation::FarLeft
    );
    assert_eq!(
        obstacle(&[(p::ANTENNA_RIGHT, 9.0), (p::IR_LEFT, 9.0)]),
        Situation::NearLeft
    );
    // All three tie → front.
    assert_eq!(
        obstacle(&[(p::SONAR, 40.0), (p::IR_LEFT, 40.0), (p::IR_RIGHT, 40.0)]),
        Situation::MediumFront
    );
}

#[test]
fn the_prey_on_the_sonar_is_not_an_obstacle() {
    let mut r = [Reading::NOTHING; 7];
    r[p::SONAR] = robot(20.0);
    let percept = perceive(&defaults(), &r);
    assert_eq!(percept.obstacle, Situation::None);
    assert_eq!(percept.target, Situation::FarAhead);
    // A wall and the prey on the SONAR: the wall is the obstacle, the prey the target.
    r[p::SONAR] = Reading {
        wall: 60.0,
        robot: 20.0,
    };
    let percept = perceive(&defaults(), &r);
    assert_eq!(percept.obstacle, Situation::MediumFront);
    assert_eq!(percept.target, Situation::FarAhead);
}

#[test]
fn target_channel() {
    // Both lights → front; only one → that side; near needs d < 30.
    assert_eq!(target(29.9, 29.9, 29.9), Situation::NearFront);
    assert_eq!(target(30.0, 30.0, 30.0), Situation::MediumFront);
    assert_eq!(target(29.9, INF, 29.9), Situation::NearLeft);
    assert_eq!(target(30.0, INF, 30.0), Situation::FarLeft);
    assert_eq!(target(60.0, INF, INF), Situation::FarLeft);
    assert_eq!(target(INF, 29.9, 29.9), Situation::NearRight);
    assert_eq!(target(INF, 30.0, INF), Situation::FarRight);
    // The lights take precedence over the SONAR; the SONAR alone is far_ahead.
    assert_eq!(target(INF, INF, 150.0), Situation::FarAhead);
    assert_eq!(target(INF, INF, 5.0), Situation::FarAhead);
    assert_eq!(target(INF, INF, INF), Situation::None);
}

#[test]
fn the_thresholds_come_from_the_configuration() {
    let t = Thresholds {
        obstacle_near: 10.0,
        obstacle_medium: 50.0,
        target_near: 15.0,
    };
    let mut r = walls(&[(p::SONAR, 20.0)]);
    r[p::LIGHT_LEFT] = robot(20.0);
    r[p::LIGHT_RIGHT] = robot(20.0);
    let percept = perceive(&t, &r);
    assert_eq!(percept.obstacle, Situation::MediumFront);
    assert_eq!(percept.target, Situation::MediumFront);
    let percept = perceive(&defaults(), &r);
    assert_eq!(percept.obstacle, Situation::NearFront);
    assert_eq!(percept.target, Situation::NearFront);

    // Through the model: SONAR exactly 25 at (275, 150) facing +x is medium_front by
    // default, near_front when obstacle_near is 30 (the IR at 28.9 is then near_left,
    // but farther than the SONAR).
    let mut cfg = Config::default();
    let predator = common::pose(275.0, 150.0, 0.0);
    let prey = common::pose(100.0, 150.0, 0.0);
    let (_, percept) = Model::new(&cfg).sense_predator(&predator, &prey);
    assert_eq!(percept.obstacle, Situation::MediumFront);
    cfg.obstacle_near = 30.0;
    let (_, percept) = Model::new(&cfg).sense_predator(&predator, &prey);
    assert_eq!(percept.obstacle, Situation::NearFront);
}

/// The state the evaluation reads (`Model::predator_state`, which reads only the
/// sensors the situation needs) is the state of the full readings, for poses all over
/// the arena, near the walls and the prey, and on the sensors' edges.
#[test]
fn the_state_read_alone_is_the_state_of_the_full_readings() {
    use predator_cga::world::geometry::{Pose, Vec2};
    let m = Model::new(&Config::default());
    let mut k = 0x9E37_79B9_7F4A_7C15u64;
    let mut next = || {
        k = k
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (k >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut states = std::collections::HashSet::new();
    // Poses where the SONAR alone can read a wall (its reading decides the obstacle)
    // and poses where the others can too: both ways of reading are compared.
    let mut sonar_alone = [0u32; 2];
    for i in 0..200_000 {
        let (lo, hi) = (6.0, 294.0);
        // Half of the predators hug a wall, so that every short sensor reads one.
        let x = if i % 2 == 0 {
            lo + 20.0 * next()
        } else {
            lo + (hi - lo) * next()
        };
        let predator = Pose::from_degrees(x, lo + (hi - lo) * next(), 360.0 * next());
        // The prey near the predator, at a sensor's edge or anywhere.
        let prey = match i % 3 {
            0 => {
                let b = [0.0, 30.0, -30.0, 45.0, -45.0, 7.5, -7.5][i % 7];
                let d = [29.999, 30.0, 59.0, 60.0, 149.0, 150.0, 151.0][(i / 7) % 7];
                let dir = predator.heading.rotate(Vec2::from_degrees(b));
                Pose {
                    position: predator.position + dir.scale(d),
                    heading: predator.heading,
                }
            }
            1 => Pose::from_degrees(
                predator.position.x + 120.0 * (next() - 0.5),
                predator.position.y + 120.0 * (next() - 0.5),
                0.0,
            ),
            _ => Pose::from_degrees(lo + (hi - lo) * next(), lo + (hi - lo) * next(), 0.0),
        };
        let side_reach = PREDATOR_SENSORS[1..]
            .iter()
            .filter(|s| s.walls)
            .map(|s| s.range)
            .fold(0.0, f64::max);
        sonar_alone[usize::from(m.arena.clearance(predator.position) > side_reach)] += 1;
        let full = m.sense_predator(&predator, &prey).1.state();
        assert_eq!(
            m.predator_state(&predator, &prey),
            full,
            "{predator:?} {prey:?}"
        );
        states.insert(full);
    }
    assert!(states.len() >= 40, "only {} states met", states.len());
    assert!(sonar_alone.iter().all(|&n| n > 20_000), "{sonar_alone:?}");
}
