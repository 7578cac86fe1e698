//! Helpers shared by the integration tests: the default model, poses in the paper's
//! form, points placed by bearing and distance, and float comparisons.
#![allow(dead_code)]

/// The CLI tests' helpers (assert_cmd is native only).
#[cfg(not(target_arch = "wasm32"))]
pub mod cli;

use predator_cga::world::geometry::Pose;
use predator_cga::{Config, Model};

/// A run small enough for debug builds: 16 individuals, 5 breeding rounds, 3 starts
/// (48 selection episodes a generation), 5 fixed positions (evaluated at generations 0
/// and 5, 80 episodes each), 2 trials.
pub fn small() -> Config {
    Config {
        population: 16,
        generations: 5,
        starts_per_generation: 3,
        fixed_positions: 5,
        trials: 2,
        ..Config::default()
    }
}

/// The model of the default configuration (the paper's values and this project's
/// [chosen] ones).
pub fn model() -> Model {
    Model::new(&Config::default())
}

/// A pose from centre and heading in degrees.
pub fn pose(x: f64, y: f64, heading: f64) -> Pose {
    Pose::from_degrees(x, y, heading)
}

/// The point at `distance` from `(x, y)` in world direction `degrees`, computed with
/// std trigonometry (independent of the crate's `libm` path).
pub fn toward(x: f64, y: f64, degrees: f64, distance: f64) -> (f64, f64) {
    let r = degrees.to_radians();
    (x + distance * r.cos(), y + distance * r.sin())
}

/// A pose (heading 0) at `distance` and world direction `degrees` from `(x, y)`.
pub fn pose_toward(x: f64, y: f64, degrees: f64, distance: f64) -> Pose {
    let (px, py) = toward(x, y, degrees, distance);
    pose(px, py, 0.0)
}

#[track_caller]
pub fn assert_close(actual: f64, expected: f64, tol: f64, what: &str) {
    assert!(
        (actual - expected).abs() <= tol,
        "{what}: expected {expected}, got {actual} (tolerance {tol})"
    );
}

/// The smallest absolute difference between two headings in degrees.
pub fn angle_diff(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(360.0);
    d.min(360.0 - d)
}

/// A fixed predator for the prey to evolve against in tests: the paper's Figure 4
/// reading (`1 5 7 3 1 4 6 …`), repeated.
pub const FIGURE_4: &str = "1573146157314615731461573146157314615731461573146157314615731461";

/// [`small`] with a fixed evaluation every 2nd generation (0, 2, 4 and the last, 5), so
/// that a co-evolution's CIAO matrix has four champions a side.
pub fn small_every_2() -> Config {
    Config {
        fixed_interval: 2,
        ..small()
    }
}

/// The pinned co-evolution of the CIAO golden value (tests/ciao.rs, natively, and
/// tests/web_coevolution.rs, in WebAssembly): seed [`CIAO_SEED`], 2 trials of 24 predators and 24
/// prey, 12 generations of 5 starts, 20 fixed positions evaluated every 4th generation.
pub const CIAO_SEED: u64 = 21;

/// The configuration of that co-evolution.
pub fn ciao_pinned() -> Config {
    Config {
        population: 24,
        generations: 12,
        starts_per_generation: 5,
        fixed_positions: 20,
        fixed_interval: 4,
        trials: 2,
        ..Config::default()
    }
}

/// Its CIAO matrices: captures out of the 20 fixed positions, predator champion of
/// generation 0, 4, 8, 12 (rows) against prey champion of the same generations
/// (columns), trials 1 and 2.
pub const GOLDEN_CIAO: [[[u32; 4]; 4]; 2] = [
    [[0, 0, 0, 0], [1, 1, 0, 0], [2, 2, 1, 1], [2, 1, 0, 0]],
    [[1, 3, 2, 2], [0, 1, 0, 0], [4, 4, 3, 4], [0, 4, 3, 2]],
];
