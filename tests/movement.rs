//! The eight movements of Table 1 for both robots (docs/model.md section 2):
//! `x' = x + f·cos h − l·sin h`, `y' = y + f·sin h + l·cos h`, `h' = h + turn`, and the
//! movement check (an illegal move leaves x, y and heading as they were; touching a
//! wall at exactly the radius 6 is allowed; pure rotations are always legal).
//!
//! The tables are typed here from docs/model.md, not read from the code, so a changed
//! default fails these tests.

mod common;

use common::{angle_diff, assert_close, model, pose};
use predator_cga::cga::chromosome::Chromosome;
use predator_cga::config::Movement;
use predator_cga::world::episode::{Simulation, Start};
use predator_cga::world::geometry::Pose;
use predator_cga::world::movement::{Move, PREDATOR_ACTIONS, PREY_ACTIONS, WAIT};
use predator_cga::{Config, Model};

/// (forward, left, turn) by code, from docs/model.md's prey table (section 2).
const PREY: [(f64, f64, f64); 8] = [
    (5.00, 0.05, 4.6),
    (0.0, 0.0, 0.0),
    (2.38, -1.11, -39.0),
    (2.38, 1.11, 39.0),
    (0.0, 0.0, -45.0),
    (0.0, 0.0, 45.0),
    (-2.38, 1.11, -39.0),
    (-2.38, -1.11, 39.0),
];

/// (forward, left, turn) by code, from docs/model.md's predator table (section 2).
const PREDATOR: [(f64, f64, f64); 8] = [
    (6.00, -0.10, -1.5),
    (-4.00, 0.0, 0.0),
    (3.00, -1.20, -35.0),
    (3.00, 1.20, 35.0),
    (0.0, 0.0, -40.0),
    (0.0, 0.0, 40.0),
    (-3.00, 1.20, -35.0),
    (-3.00, -1.20, 35.0),
];

const TOL: f64 = 1e-9;

/// docs/model.md's formula (section 2), with std trigonometry.
fn expected(x: f64, y: f64, h: f64, (f, l, turn): (f64, f64, f64)) -> (f64, f64, f64) {
    let r = h.to_radians();
    (
        x + f * r.cos() - l * r.sin(),
        y + f * r.sin() + l * r.cos(),
        (h + turn).rem_euclid(360.0),
    )
}

#[track_caller]
fn assert_pose(p: &Pose, (x, y, h): (f64, f64, f64), what: &str) {
    assert_close(p.position.x, x, TOL, &format!("{what}: x"));
    assert_close(p.position.y, y, TOL, &format!("{what}: y"));
    assert!(
        angle_diff(p.heading_degrees(), h) < TOL,
        "{what}: heading expected {h}, got {}",
        p.heading_degrees()
    );
}

#[test]
fn the_default_tables_are_the_specs() {
    let c = Config::default();
    for code in 0..8 {
        let (f, l, t) = PREY[code];
        assert_eq!(
            c.prey_moves[code],
            Movement {
                forward: f,
                left: l,
                turn: t
            },
            "prey {}",
            PREY_ACTIONS[code]
        );
        let (f, l, t) = PREDATOR[code];
        assert_eq!(
            c.predator_moves[code],
            Movement {
                forward: f,
                left: l,
                turn: t
            },
            "predator {}",
            PREDATOR_ACTIONS[code]
        );
    }
    assert_eq!(PREY_ACTIONS[WAIT as usize], "Wait");
    assert_eq!(PREDATOR_ACTIONS[1], "Backwards");
    // Table 1: the two columns differ only in code 001.
    assert_eq!(
        PREY_ACTIONS,
        [
            "Forwards",
            "Wait",
            "Right-Forward",
            "Left-Forward",
            "Rotate-Right",
            "Rotate-Left",
            "Backup-Right",
            "Backup-Left"
        ]
    );
}

#[test]
fn every_move_of_both_robots_follows_the_formula() {
    let m = model();
    let c = Config::default();
    for h in [0.0, 90.0, 217.0] {
        for code in 0..8 {
            let start = pose(150.0, 150.0, h);
            let what = format!("predator {} at {h}°", PREDATOR_ACTIONS[code]);
            let want = expected(150.0, 150.0, h, PREDATOR[code]);
            assert_pose(&m.predator_moves[code].apply(&start), want, &what);
            assert_pose(
                &Move::new(&c.predator_moves[code]).apply(&start),
                want,
                &what,
            );
            // Far from every wall the check changes nothing.
            assert_pose(
                &m.predator_moves[code].apply_checked(&start, &m.arena, m.radius),
                want,
                &what,
            );

            let what = format!("prey {} at {h}°", PREY_ACTIONS[code]);
            let want = expected(150.0, 150.0, h, PREY[code]);
            assert_pose(&m.prey_moves[code].apply(&start), want, &what);
            assert_pose(&Move::new(&c.prey_moves[code]).apply(&start), want, &what);
            assert_pose(
                &m.prey_moves[code].apply_checked(&start, &m.arena, m.radius),
                want,
                &what,
            );
        }
    }
}

#[test]
fn a_few_moves_worked_by_hand() {
    let m = model();
    // Predator Forwards facing +y from (100, 100): f = 6 along +y, l = −0.1 along −x.
    let p = m.predator_moves[0].apply(&pose(100.0, 100.0, 90.0));
    assert_pose(&p, (100.1, 106.0, 88.5), "predator Forwards at 90°");
    // Prey Right-Forward facing +x: 2.38 ahead, 1.11 to the right, turn −39°.
    let p = m.prey_moves[2].apply(&pose(100.0, 100.0, 0.0));
    assert_pose(&p, (102.38, 98.89, 321.0), "prey Right-Forward at 0°");
    // Predator Backup-Left facing −x: 3 back is +x, 1.2 to the right is +y.
    let p = m.predator_moves[7].apply(&pose(100.0, 100.0, 180.0));
    assert_pose(&p, (103.0, 101.2, 215.0), "predator Backup-Left at 180°");
    // Prey Backup-Right at 217°: cos 217° = −0.798636, sin 217° = −0.601815;
    // x' = 100 + (−2.38)(−0.798636) − 1.11(−0.601815) = 100 + 1.900754 + 0.668015,
    // y' = 100 + (−2.38)(−0.601815) + 1.11(−0.798636) = 100 + 1.432320 − 0.886486.
    let p = m.prey_moves[6].apply(&pose(100.0, 100.0, 217.0));
    assert_close(p.position.x, 102.568769, 1e-5, "x");
    assert_close(p.position.y, 100.545834, 1e-5, "y");
    assert_close(p.heading_degrees(), 178.0, 1e-9, "heading");
    // Prey Wait changes nothing.
    let start = pose(100.0, 100.0, 217.0);
    assert_eq!(
        m.prey_moves[WAIT as usize].apply(&start).position,
        start.position
    );
}

#[test]
fn touching_a_wall_at_exactly_the_radius_is_allowed() {
    let m = model();
    let fwd = &m.predator_moves[0];
    // Facing +x from x = 288: x' = 294 = 300 − 6, touching the right wall.
    let p = fwd.apply_checked(&pose(288.0, 150.0, 0.0), &m.arena, m.radius);
    assert_pose(&p, (294.0, 149.9, 358.5), "to the right wall");
    // Facing −x from x = 12: x' = 6, touching the left wall.
    let p = fwd.apply_checked(&pose(12.0, 150.0, 180.0), &m.arena, m.radius);
    assert_pose(&p, (6.0, 150.1, 178.5), "to the left wall");
    // Facing −y from y = 12: y' = 6; facing +y from y = 288: y' = 294.
    let p = fwd.apply_checked(&pose(150.0, 12.0, 270.0), &m.arena, m.radius);
    assert_pose(&p, (149.9, 6.0, 268.5), "to the bottom wall");
    let p = fwd.apply_checked(&pose(150.0, 288.0, 90.0), &m.arena, m.radius);
    assert_pose(&p, (150.1, 294.0, 88.5), "to the top wall");
    // Backwards facing +x from x = 10: x' = 6.
    let p = m.predator_moves[1].apply_checked(&pose(10.0, 150.0, 0.0), &m.arena, m.radius);
    assert_pose(&p, (6.0, 150.0, 0.0), "backing to the left wall");
}

#[test]
fn a_move_past_the_radius_is_not_made() {
    let m = model();
    let fwd = &m.predator_moves[0];
    for start in [
        pose(288.5, 150.0, 0.0),  // x' = 294.5 > 294
        pose(11.9, 150.0, 180.0), // x' = 5.9 < 6
        pose(150.0, 11.9, 270.0), // y' = 5.9
        pose(150.0, 288.1, 90.0), // y' = 294.1
    ] {
        let after = fwd.apply_checked(&start, &m.arena, m.radius);
        assert_eq!(after, start, "x, y and heading all stay");
    }
    // Backwards into the wall behind.
    let start = pose(9.9, 150.0, 0.0);
    assert_eq!(
        m.predator_moves[1].apply_checked(&start, &m.arena, m.radius),
        start
    );
    // A prey Right-Forward whose sideways drift (−1.11) crosses the bottom wall while
    // its forward part would be fine: y' = 7 − 1.11 = 5.89.
    let start = pose(150.0, 7.0, 0.0);
    assert_eq!(
        m.prey_moves[2].apply_checked(&start, &m.arena, m.radius),
        start
    );
    // The same move with room to drift is made.
    let start = pose(150.0, 7.2, 0.0);
    assert_ne!(
        m.prey_moves[2].apply_checked(&start, &m.arena, m.radius),
        start
    );
}

#[test]
fn in_a_corner_only_the_moves_out_of_it_are_made() {
    let m = model();
    // Facing into the bottom-left corner (225°) from (8, 8), with c = s = −0.7071:
    //   Forwards      x' = 8 + 6c − (−0.1)s = 3.69            illegal
    //   Right-Forward x' = 8 + 3c − (−1.2)s = 5.03            illegal
    //   Left-Forward  y' = 8 + 3s + 1.2c   = 5.03            illegal
    //   Backwards     (10.83, 10.83)                          legal
    //   Backup-Right  (8 + 2.97, 8 + 1.27)                    legal
    //   Backup-Left   (8 + 1.27, 8 + 2.97)                    legal
    let start = pose(8.0, 8.0, 225.0);
    for code in [0, 2, 3] {
        let after = m.predator_moves[code].apply_checked(&start, &m.arena, m.radius);
        assert_eq!(after, start, "{} into the corner", PREDATOR_ACTIONS[code]);
    }
    for code in [1, 6, 7] {
        let after = m.predator_moves[code].apply_checked(&start, &m.arena, m.radius);
        assert_pose(
            &after,
            expected(8.0, 8.0, 225.0, PREDATOR[code]),
            PREDATOR_ACTIONS[code],
        );
    }
    assert_close(
        m.predator_moves[6]
            .apply_checked(&start, &m.arena, m.radius)
            .position
            .x,
        8.0 + 4.2 / 2f64.sqrt(),
        TOL,
        "Backup-Right x",
    );
}

#[test]
fn pure_rotations_are_always_legal() {
    let m = model();
    for (x, y) in [
        (6.0, 6.0),
        (294.0, 6.0),
        (6.0, 294.0),
        (294.0, 294.0),
        (6.0, 150.0),
    ] {
        for h in [0.0, 45.0, 90.0, 217.0, 315.0] {
            let start = pose(x, y, h);
            for (moves, table, name) in [
                (&m.predator_moves, &PREDATOR, "predator"),
                (&m.prey_moves, &PREY, "prey"),
            ] {
                for code in [4, 5] {
                    let after = moves[code].apply_checked(&start, &m.arena, m.radius);
                    assert_eq!(
                        after.position, start.position,
                        "{name} {code} at ({x}, {y})"
                    );
                    assert!(
                        angle_diff(after.heading_degrees(), h + table[code].2) < TOL,
                        "{name} {code} at ({x}, {y}, {h}°) turned to {}",
                        after.heading_degrees()
                    );
                }
            }
        }
    }
}

#[test]
fn the_robots_do_not_block_each_other() {
    // A waiting prey (prey_hazard 0) 30 ahead of an all-Forwards predator that cannot
    // capture (capture_score = D_max): the predator drives through the prey's place.
    let cfg = Config {
        prey_hazard: 0.0,
        capture_score: predator_cga::config::D_MAX,
        ..Config::default()
    };
    let model = Model::new(&cfg);
    let start = Start {
        predator: pose(100.0, 150.0, 0.0),
        prey: pose(130.0, 150.0, 0.0),
    };
    let mut sim = Simulation::new(&model, &start);
    let controller = Chromosome::uniform(0);
    for _ in 0..10 {
        let rec = sim.step(&model, &controller);
        assert_eq!(rec.prey_action, WAIT);
        assert_eq!(rec.predator_action, 0);
    }
    assert_eq!(sim.prey, start.prey, "the waiting prey never moved");
    // Ten Forwards of 6 turning −1.5° each: x ≈ 100 + 6·Σcos(1.5k°) ≈ 159.
    assert!(sim.predator.position.x > 150.0, "{:?}", sim.predator);
    assert!(!sim.captured);
}
