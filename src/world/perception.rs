//! The predator's 64 states: 8 obstacle situations × 8 target situations (Table 2).
//!
//! The paper turns raw sensor data into "8 categories of the robot's situation
//! relative to both the nearest obstacle and the target"; the nearer of two obstacles
//! wins. The obstacle channel sees walls only (the prey's LEDs let the predator tell it
//! from a wall); the target channel sees the prey only. The distance thresholds are
//! [chosen] values of [`crate::config::Config`].

use crate::world::arena::Arena;
use crate::world::geometry::{Pose, Vec2};
use crate::world::sensors::{predator as p, Reading, SensorArray};
use serde::{Deserialize, Serialize};

/// One situation of Table 2. The same eight names index both channels.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[repr(u8)]
pub enum Situation {
    None = 0,
    NearRight = 1,
    FarRight = 2,
    NearLeft = 3,
    FarLeft = 4,
    NearFront = 5,
    MediumFront = 6,
    FarAhead = 7,
}

impl Situation {
    pub const ALL: [Situation; 8] = [
        Situation::None,
        Situation::NearRight,
        Situation::FarRight,
        Situation::NearLeft,
        Situation::FarLeft,
        Situation::NearFront,
        Situation::MediumFront,
        Situation::FarAhead,
    ];

    /// The paper's name (`none`, `near_right`, …).
    pub fn name(self) -> &'static str {
        SITUATION_NAMES[self as usize]
    }

    /// Its name in words a student knows ("nothing", "near, on the right", …): what the
    /// arena's zone labels and the page's table headings say.
    pub fn plain(self) -> &'static str {
        SITUATION_PLAIN[self as usize]
    }
}

/// The paper's names, by index.
pub const SITUATION_NAMES: [&str; 8] = [
    "none",
    "near_right",
    "far_right",
    "near_left",
    "far_left",
    "near_front",
    "medium_front",
    "far_ahead",
];

/// The paper's names in plain words, by index (the CLI and the files keep the paper's).
pub const SITUATION_PLAIN: [&str; 8] = [
    "nothing",
    "near, on the right",
    "far, on the right",
    "near, on the left",
    "far, on the left",
    "near, in front",
    "medium distance, in front",
    "far ahead",
];

/// The predator's situation: nearest obstacle and target.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Percept {
    pub obstacle: Situation,
    pub target: Situation,
}

impl Percept {
    /// The block of the chromosome that controls this situation: 8·obstacle + target.
    #[inline]
    pub fn state(&self) -> usize {
        8 * self.obstacle as usize + self.target as usize
    }

    pub fn from_state(state: usize) -> Percept {
        Percept {
            obstacle: Situation::ALL[(state / 8) % 8],
            target: Situation::ALL[state % 8],
        }
    }
}

/// The distance thresholds that split near from far.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Thresholds {
    pub obstacle_near: f64,
    pub obstacle_medium: f64,
    pub target_near: f64,
}

/// Turns the predator's seven readings into its situation.
#[inline(always)]
pub fn perceive(t: &Thresholds, r: &[Reading; 7]) -> Percept {
    Percept {
        obstacle: nearest_obstacle(t, |i| r[i].wall),
        target: target(t, |i| r[i].robot),
    }
}

/// The predator's state ([`Percept::state`]) at `pose`, with `rel` the prey's offset
/// and `dist` its length: what [`perceive`] makes of the readings of
/// [`SensorArray::read`], bit for bit, reading only what the situation needs. The
/// walls' readings serve the obstacle, the prey's the target, and the SONAR's view of
/// the prey is read only when neither light sensor sees it.
#[inline(always)]
pub fn state_at(
    t: &Thresholds,
    sensors: &SensorArray<7>,
    arena: &Arena,
    pose: &Pose,
    rel: Vec2,
    dist: f64,
) -> usize {
    let clearance = arena.clearance(pose.position);
    let wall = |i| sensors.wall(i, arena, pose, clearance);
    // More than 50 from every wall (most steps) only the SONAR can read one, and the
    // others' infinite readings would offer nothing: its own reading decides, without
    // the comparisons that would lengthen the step's chain of dependent operations.
    let obstacle = if sensors.only_wall_reader(p::SONAR, clearance) {
        sonar_obstacle(t, wall(p::SONAR))
    } else {
        nearest_obstacle(t, wall)
    };
    Percept {
        obstacle,
        target: target(t, |i| sensors.robot(i, pose, rel, dist)),
    }
    .state()
}

/// What the SONAR's wall reading `sonar` offers: none, far ahead, medium or near front.
#[inline(always)]
fn sonar_situation(t: &Thresholds, sonar: f64) -> Situation {
    if sonar < t.obstacle_near {
        Situation::NearFront
    } else if sonar < t.obstacle_medium {
        Situation::MediumFront
    } else {
        Situation::FarAhead
    }
}

/// The nearest obstacle when the SONAR alone reads walls ([`nearest_obstacle`] with
/// every other reading infinite).
#[inline(always)]
fn sonar_obstacle(t: &Thresholds, sonar: f64) -> Situation {
    if sonar < f64::INFINITY {
        sonar_situation(t, sonar)
    } else {
        Situation::None
    }
}

/// The nearest obstacle, from each sensor's wall reading (`wall(i)` for sensor i).
// Always inlined (see `Model::sense_predator_at`).
#[inline(always)]
fn nearest_obstacle(t: &Thresholds, wall: impl Fn(usize) -> f64) -> Situation {
    let mut best = (f64::INFINITY, Situation::None);
    let mut offer = |d: f64, s: Situation| {
        // Strictly nearer only: candidates come front, left, right, so ties keep that order.
        if d < best.0 {
            best = (d, s);
        }
    };
    let sonar = wall(p::SONAR);
    offer(sonar, sonar_situation(t, sonar));
    for (antenna, ir, near, far) in [
        (
            p::ANTENNA_LEFT,
            p::IR_LEFT,
            Situation::NearLeft,
            Situation::FarLeft,
        ),
        (
            p::ANTENNA_RIGHT,
            p::IR_RIGHT,
            Situation::NearRight,
            Situation::FarRight,
        ),
    ] {
        offer(wall(antenna), near);
        let d = wall(ir);
        offer(d, if d < t.obstacle_near { near } else { far });
    }
    best.1
}

/// The target, from each sensor's reading of the prey (`robot(i)` for sensor i).
#[inline(always)]
fn target(t: &Thresholds, robot: impl Fn(usize) -> f64) -> Situation {
    let left = robot(p::LIGHT_LEFT);
    let right = robot(p::LIGHT_RIGHT);
    let near = |d: f64| d < t.target_near;
    match (left.is_finite(), right.is_finite()) {
        (true, true) if near(left) => Situation::NearFront,
        (true, true) => Situation::MediumFront,
        (true, false) if near(left) => Situation::NearLeft,
        (true, false) => Situation::FarLeft,
        (false, true) if near(right) => Situation::NearRight,
        (false, true) => Situation::FarRight,
        (false, false) if robot(p::SONAR).is_finite() => Situation::FarAhead,
        (false, false) => Situation::None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn state_index_round_trips() {
        for s in 0..64 {
            assert_eq!(Percept::from_state(s).state(), s);
        }
        let block0 = Percept {
            obstacle: Situation::None,
            target: Situation::None,
        };
        assert_eq!(block0.state(), 0);
    }
}
