//! The evolved prey's fast state (docs/model.md section 10, "What a co-evolution
//! generation costs"): what an episode computes through `Model::prey_state` (the walls'
//! nearest reading kept while the prey keeps its pose, the predator looked for only
//! where it can be nearest) is `prey_state` of the prey's full readings, over random
//! poses and the places where a shortcut could slip: the predator on the seam of two
//! SONARs, at a band's edge or just inside it, as near as a wall (exactly, with
//! whole-numbered poses facing along an axis), nearer than the clearance by a hair, two
//! walls equally near, antennas at a wall, headings whose length rounding has moved off
//! 1; and one prey memory carried across a sequence of poses, so that a kept reading is
//! used where it is still valid and read again where it is not.
#![cfg(not(target_arch = "wasm32"))]

mod common;

use common::model;
use predator_cga::world::geometry::{Pose, Vec2};
use predator_cga::world::prey_perception::{prey_state, PreyWalls, BAND_EDGES};
use predator_cga::Model;
use proptest::prelude::*;

/// Headings exactly along an axis: the SONARs at 90° and 270° then meet the walls at
/// whole distances from a whole-numbered centre, which a predator can match exactly.
const AXES: [(f64, f64); 4] = [(1.0, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.0, -1.0)];

/// A coordinate for a whole-numbered centre: the middle (equal walls on both sides), a
/// band's edge from either wall, or anything legal.
fn whole() -> impl Strategy<Value = f64> {
    let edges: Vec<f64> = BAND_EDGES
        .iter()
        .flat_map(|&e| [e, 300.0 - e])
        .filter(|&v| (6.0..=294.0).contains(&v))
        .collect();
    prop_oneof![
        Just(150.0),
        proptest::sample::select(edges),
        (6u32..=294).prop_map(f64::from),
    ]
}

fn prey_pose() -> impl Strategy<Value = Pose> {
    let near_wall = prop_oneof![6.0..18.0f64, 282.0..=294.0f64];
    prop_oneof![
        (6.0..=294.0f64, 6.0..=294.0f64, 0.0..360.0f64)
            .prop_map(|(x, y, h)| Pose::from_degrees(x, y, h)),
        (whole(), whole(), 0..4usize).prop_map(|(x, y, k)| Pose {
            position: Vec2::new(x, y),
            heading: Vec2::new(AXES[k].0, AXES[k].1),
        }),
        // Near a wall (or in a corner): antennas and short SONAR readings.
        (near_wall, 6.0..=294.0f64, 0.0..360.0f64, any::<bool>()).prop_map(|(a, b, h, swap)| {
            let (x, y) = if swap { (b, a) } else { (a, b) };
            Pose::from_degrees(x, y, h)
        }),
        // A SONAR or antenna axis exactly on a multiple of 15°, at any place.
        (6.0..=294.0f64, 6.0..=294.0f64, 0..24u32).prop_map(|(x, y, k)| Pose::from_degrees(
            x,
            y,
            15.0 * f64::from(k)
        )),
    ]
    .prop_flat_map(|p| {
        // Rounding drifts a heading's length after many turns: far more here than
        // 100,000 steps could.
        prop_oneof![Just(1.0), Just(1.0 + 1e-10), Just(1.0 - 1e-10)].prop_map(move |k| Pose {
            heading: p.heading.scale(k),
            ..p
        })
    })
}

/// A pose the prey may move to from `p`: anywhere, or turned on the spot (as by a
/// rotation), or shifted along its heading without turning.
fn moved(p: Pose) -> impl Strategy<Value = Pose> {
    prop_oneof![
        prey_pose(),
        (0.0..360.0f64).prop_map(move |h| Pose {
            heading: Vec2::from_degrees(h),
            ..p
        }),
        (-3.0..3.0f64).prop_map(move |k| Pose {
            position: p.position + p.heading.scale(k),
            ..p
        }),
    ]
}

/// Where the predator is put, relative to the prey.
#[derive(Clone, Debug)]
enum Place {
    /// Anywhere in the arena.
    At(f64, f64),
    /// At `distance` and a bearing of `degrees` from the prey's heading.
    Bearing(f64, f64),
    /// As far as the prey's nearest wall reading, times `1 + k·1e-12`, at a bearing.
    AsFarAsTheWall(i32, f64),
    /// At a whole-numbered offset along an axis (exact for whole-numbered prey): one
    /// of the prey's four gaps to the walls, or a band's edge.
    Along(usize, usize),
}

fn place() -> impl Strategy<Value = Place> {
    let seams = (0..12u32).prop_map(|k| 30.0 * f64::from(k));
    let jitter = prop_oneof![
        Just(0.0),
        Just(1e-9),
        Just(-1e-9),
        Just(1e-6),
        Just(-1e-6),
        -0.5..0.5f64,
    ];
    let bearing = prop_oneof![(seams, jitter).prop_map(|(s, j)| s + j), 0.0..360.0f64,];
    let edge = proptest::sample::select(BAND_EDGES.to_vec());
    let distance = prop_oneof![
        (
            edge,
            prop_oneof![Just(0.0), Just(-1e-9), Just(1e-9), Just(-1e-12)]
        )
            .prop_map(|(e, d)| e + d),
        19.26..200.0f64,
        0.0..19.26f64,
    ];
    prop_oneof![
        (0.0..=300.0f64, 0.0..=300.0f64).prop_map(|(x, y)| Place::At(x, y)),
        (distance, bearing.clone()).prop_map(|(d, b)| Place::Bearing(d, b)),
        (-3..=3i32, bearing).prop_map(|(k, b)| Place::AsFarAsTheWall(k, b)),
        (0..4usize, 0..12usize).prop_map(|(axis, gap)| Place::Along(axis, gap)),
    ]
}

fn predator_at(m: &Model, prey: &Pose, place: &Place) -> Pose {
    let toward = |distance: f64, bearing: f64| {
        let world = prey.heading_degrees() + bearing;
        let u = Vec2::from_degrees(world);
        Pose::from_degrees(
            prey.position.x + distance * u.x,
            prey.position.y + distance * u.y,
            0.0,
        )
    };
    match *place {
        Place::At(x, y) => Pose::from_degrees(x, y, 0.0),
        Place::Bearing(d, b) => toward(d, b),
        Place::AsFarAsTheWall(k, b) => {
            let nearest = m
                .sense_prey(prey, &Pose::from_degrees(-1e6, -1e6, 0.0))
                .0
                .iter()
                .map(|r| r.wall)
                .fold(f64::INFINITY, f64::min);
            let d = if nearest.is_finite() { nearest } else { 150.0 };
            toward(d * (1.0 + f64::from(k) * 1e-12), b)
        }
        Place::Along(axis, gap) => {
            let p = prey.position;
            let gaps = [p.x, p.y, 300.0 - p.x, 300.0 - p.y];
            let d = if gap < 4 {
                gaps[gap]
            } else {
                BAND_EDGES[gap - 4]
            };
            let (ux, uy) = AXES[axis];
            Pose::from_degrees(p.x + d * ux, p.y + d * uy, 0.0)
        }
    }
}

fn plain(m: &Model, prey: &Pose, predator: &Pose) -> usize {
    prey_state(&m.sense_prey(prey, predator).0)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(3000))]

    /// One place: the fast state, from an empty memory and from one holding this very
    /// pose, is the plain state.
    #[test]
    fn the_fast_state_is_the_plain_state(prey in prey_pose(), place in place()) {
        let m = model();
        let predator = predator_at(&m, &prey, &place);
        let want = plain(&m, &prey, &predator);
        let mut walls = PreyWalls::default();
        prop_assert_eq!(m.prey_state(&prey, &predator, &mut walls), want, "fresh");
        prop_assert_eq!(m.prey_state(&prey, &predator, &mut walls), want, "kept");
    }

    /// A sequence: the prey at one of two poses (kept for several steps, then moved:
    /// anywhere, turned on the spot, or shifted without turning), the predator anywhere,
    /// one memory carried through as an episode carries it.
    #[test]
    fn a_carried_memory_gives_the_plain_state(
        poses in prey_pose().prop_flat_map(|p| (Just(p), moved(p))),
        steps in proptest::collection::vec((any::<bool>(), place()), 1..12),
    ) {
        let m = model();
        let mut walls = PreyWalls::default();
        for (second, place) in &steps {
            let prey = if *second { poses.1 } else { poses.0 };
            let predator = predator_at(&m, &prey, place);
            prop_assert_eq!(
                m.prey_state(&prey, &predator, &mut walls),
                plain(&m, &prey, &predator),
                "prey {:?}, predator {:?}", prey, predator
            );
        }
    }
}

/// The strategies reach the cases the shortcuts turn on (so the properties above are
/// not passing vacuously): exact ties between a wall and the predator, ties between
/// two walls, and predators on a seam seen by two SONARs.
#[test]
fn the_places_include_exact_ties() {
    let m = model();
    // Whole-numbered prey facing +y: the 90° SONAR meets the left wall x away; the
    // predator x below it is on the seam of the 150° and 210° SONARs, exactly as far.
    let prey = Pose {
        position: Vec2::new(40.0, 200.0),
        heading: Vec2::new(0.0, 1.0),
    };
    let predator = predator_at(&m, &prey, &Place::Along(3, 0));
    let (readings, _) = m.sense_prey(&prey, &predator);
    assert_eq!(readings[1].wall, 40.0);
    assert_eq!(readings[2].robot, 40.0);
    assert_eq!(readings[3].robot, 40.0);
    assert_eq!(plain(&m, &prey, &predator), 8 * 2 + 4);
    assert_eq!(
        m.prey_state(&prey, &predator, &mut PreyWalls::default()),
        8 * 2 + 4
    );
}
