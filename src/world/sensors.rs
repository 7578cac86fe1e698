//! Sensors as data: every sensor has a kind, a bearing, a field of view and a range
//! (paper section 3: "every sensor has its angle of visibility, type, and value").
//!
//! One generic routine, [`SensorArray::read`], serves every sensor of both robots: a
//! wall is measured along the sensor's axis; the other robot is seen when its bearing
//! lies inside the field of view and its centre within range. Every edge is inclusive.
//! The tables below are the paper's robots (Figures 2 and 3); the light sensors' split
//! fields follow the separator described for the predator.

use crate::world::arena::Arena;
use crate::world::geometry::{min, min_positive, Pose, Vec2};

/// What a sensor is, as the paper names it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SensorKind {
    Sonar,
    Antenna,
    InfraRed,
    Light,
}

/// One sensor's specification, in the robot's frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sensor {
    pub name: &'static str,
    pub kind: SensorKind,
    /// The axis, in degrees relative to the heading, positive to the left.
    pub bearing: f64,
    /// Half of the field of view in degrees (0 for a sensor that looks along its axis).
    pub half_fov: f64,
    /// The farthest wall or robot it reports.
    pub range: f64,
    /// Measures the wall along its axis.
    pub walls: bool,
    /// Sees the other robot in its field of view.
    pub robot: bool,
}

const fn sensor(
    name: &'static str,
    kind: SensorKind,
    bearing: f64,
    half_fov: f64,
    range: f64,
    walls: bool,
    robot: bool,
) -> Sensor {
    Sensor {
        name,
        kind,
        bearing,
        half_fov,
        range,
        walls,
        robot,
    }
}

/// The light sensors see 7.5° past the heading on the far side of the separator and
/// 45° on their own side: the left one [-7.5°, 45°], the right one [-45°, 7.5°].
const LIGHT_OVERLAP: f64 = 7.5;
const LIGHT_OUTER: f64 = 45.0;
const LIGHT_AXIS: f64 = (LIGHT_OUTER - LIGHT_OVERLAP) / 2.0;
const LIGHT_HALF: f64 = (LIGHT_OUTER + LIGHT_OVERLAP) / 2.0;

/// Index of each predator sensor in [`PREDATOR_SENSORS`].
pub mod predator {
    pub const SONAR: usize = 0;
    pub const ANTENNA_LEFT: usize = 1;
    pub const ANTENNA_RIGHT: usize = 2;
    pub const IR_LEFT: usize = 3;
    pub const IR_RIGHT: usize = 4;
    pub const LIGHT_LEFT: usize = 5;
    pub const LIGHT_RIGHT: usize = 6;
}

/// The predator (Figure 3): one SONAR, two antennas, two infra-red, two light sensors.
pub const PREDATOR_SENSORS: [Sensor; 7] = [
    sensor("sonar", SensorKind::Sonar, 0.0, 30.0, 150.0, true, true),
    sensor(
        "antenna left",
        SensorKind::Antenna,
        25.0,
        0.0,
        9.5,
        true,
        false,
    ),
    sensor(
        "antenna right",
        SensorKind::Antenna,
        -25.0,
        0.0,
        9.5,
        true,
        false,
    ),
    sensor(
        "infra-red left",
        SensorKind::InfraRed,
        30.0,
        0.0,
        50.0,
        true,
        false,
    ),
    sensor(
        "infra-red right",
        SensorKind::InfraRed,
        -30.0,
        0.0,
        50.0,
        true,
        false,
    ),
    sensor(
        "light left",
        SensorKind::Light,
        LIGHT_AXIS,
        LIGHT_HALF,
        60.0,
        false,
        true,
    ),
    sensor(
        "light right",
        SensorKind::Light,
        -LIGHT_AXIS,
        LIGHT_HALF,
        60.0,
        false,
        true,
    ),
];

/// The prey (Figure 2): six SONARs 60° apart and two antennas.
pub const PREY_SENSORS: [Sensor; 8] = [
    sensor(
        "sonar 30°",
        SensorKind::Sonar,
        30.0,
        30.0,
        150.0,
        true,
        true,
    ),
    sensor(
        "sonar 90°",
        SensorKind::Sonar,
        90.0,
        30.0,
        150.0,
        true,
        true,
    ),
    sensor(
        "sonar 150°",
        SensorKind::Sonar,
        150.0,
        30.0,
        150.0,
        true,
        true,
    ),
    sensor(
        "sonar 210°",
        SensorKind::Sonar,
        -150.0,
        30.0,
        150.0,
        true,
        true,
    ),
    sensor(
        "sonar 270°",
        SensorKind::Sonar,
        -90.0,
        30.0,
        150.0,
        true,
        true,
    ),
    sensor(
        "sonar 330°",
        SensorKind::Sonar,
        -30.0,
        30.0,
        150.0,
        true,
        true,
    ),
    sensor(
        "antenna 45°",
        SensorKind::Antenna,
        45.0,
        0.0,
        10.0,
        true,
        false,
    ),
    sensor(
        "antenna 315°",
        SensorKind::Antenna,
        -45.0,
        0.0,
        10.0,
        true,
        false,
    ),
];

/// What one sensor reports this step. A distance is `INFINITY` when nothing is sensed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reading {
    /// The wall along the axis, if the sensor measures walls and it is within range.
    pub wall: f64,
    /// The other robot's centre distance, if it is in the field of view and range.
    pub robot: f64,
}

impl Reading {
    pub const NOTHING: Reading = Reading {
        wall: f64::INFINITY,
        robot: f64::INFINITY,
    };

    /// The nearer of the two: what a sensor that cannot tell them apart reports.
    #[inline]
    pub fn nearest(&self) -> f64 {
        min(self.wall, self.robot)
    }

    pub fn detects(&self) -> bool {
        self.nearest().is_finite()
    }
}

/// Rounding slack for the inclusive field-of-view edge (a robot placed exactly on
/// the edge with `libm` trigonometry is seen).
const FOV_EPS: f64 = 1e-9;

/// A robot's sensor table prepared for reading: axes as unit vectors, field-of-view
/// edges as cosines, and each sensor's kinds folded into its ranges.
#[derive(Clone, Copy, Debug)]
pub struct SensorArray<const N: usize> {
    pub specs: [Sensor; N],
    axis: [Vec2; N],
    cos_half: [f64; N],
    /// The range for walls, or -∞ for a sensor that measures none: one comparison
    /// with the clearance says whether a wall may be in range.
    wall_range: [f64; N],
    /// The range for the other robot, or -∞ for a sensor that sees none.
    robot_range: [f64; N],
    /// For each sensor, the largest wall range of the others (-∞ for none).
    others_wall_range: [f64; N],
}

impl<const N: usize> SensorArray<N> {
    pub fn new(specs: [Sensor; N]) -> Self {
        let wall_range: [f64; N] = std::array::from_fn(|i| {
            if specs[i].walls {
                specs[i].range
            } else {
                f64::NEG_INFINITY
            }
        });
        SensorArray {
            specs,
            axis: std::array::from_fn(|i| Vec2::from_degrees(specs[i].bearing)),
            cos_half: std::array::from_fn(|i| libm::cos(specs[i].half_fov.to_radians())),
            wall_range,
            robot_range: std::array::from_fn(|i| {
                if specs[i].robot {
                    specs[i].range
                } else {
                    f64::NEG_INFINITY
                }
            }),
            others_wall_range: std::array::from_fn(|i| {
                (0..N)
                    .filter(|&j| j != i)
                    .map(|j| wall_range[j])
                    .fold(f64::NEG_INFINITY, f64::max)
            }),
        }
    }

    /// Whether sensor `i` is the only one that can read a wall for a robot whose
    /// nearest wall is `clearance` away: every other sensor's wall range falls short of
    /// it, so [`SensorArray::wall`] is infinite for all of them, whatever the axes.
    #[inline(always)]
    pub fn only_wall_reader(&self, i: usize, clearance: f64) -> bool {
        self.others_wall_range[i] < clearance
    }

    /// Sensor `i`'s wall reading as [`SensorArray::read`] gives it, for a robot at
    /// `pose` whose nearest wall is `clearance` away: one sensor alone, for a reader
    /// that needs only some of them (the predator's state).
    #[inline(always)]
    pub fn wall(&self, i: usize, arena: &Arena, pose: &Pose, clearance: f64) -> f64 {
        self.wall_within(i, arena, pose, clearance, f64::INFINITY)
    }

    /// Sensor `i`'s reading of the other robot as [`SensorArray::read`] gives it, with
    /// `rel` the other robot's offset and `dist` its length.
    #[inline(always)]
    pub fn robot(&self, i: usize, pose: &Pose, rel: Vec2, dist: f64) -> f64 {
        self.robot_within(i, pose, rel, dist, f64::INFINITY)
    }

    /// [`SensorArray::wall`] within `limit` as well as the sensor's range.
    #[inline(always)]
    fn wall_within(&self, i: usize, arena: &Arena, pose: &Pose, clearance: f64, limit: f64) -> f64 {
        // Along any axis a wall is at least as far as the nearest wall, so a sensor
        // whose range falls short of that clearance sees no wall, whatever its axis.
        if self.wall_range[i] >= clearance && limit >= clearance {
            let range = min_positive(self.specs[i].range, limit);
            arena.ray_to_wall_within(pose.position, self.axis(i, pose), range)
        } else {
            f64::INFINITY
        }
    }

    /// [`SensorArray::robot`] within `limit` as well as the sensor's range.
    #[inline(always)]
    fn robot_within(&self, i: usize, pose: &Pose, rel: Vec2, dist: f64, limit: f64) -> f64 {
        let seen = dist <= self.robot_range[i]
            && dist <= limit
            && rel.dot(self.axis(i, pose)) >= (self.cos_half[i] - FOV_EPS) * dist;
        if seen {
            dist
        } else {
            f64::INFINITY
        }
    }

    /// The world direction of sensor `i`'s axis for a robot at `pose`.
    #[inline]
    pub fn axis(&self, i: usize, pose: &Pose) -> Vec2 {
        pose.heading.rotate(self.axis[i])
    }

    /// Reads every sensor of a robot at `pose`, with the other robot at `other`.
    #[inline]
    pub fn read(&self, arena: &Arena, pose: &Pose, other: Vec2, out: &mut [Reading; N]) {
        let rel = other - pose.position;
        self.read_within(arena, pose, rel, rel.length(), f64::INFINITY, out);
    }

    /// Reads every sensor, reporting only what lies within `limit` (each sensor's own
    /// range still applies). `rel` is the other robot's offset and `dist` its length.
    /// A reader that only cares about near things (the prey's hazard check) passes a
    /// small limit and skips most of the work.
    // Always inlined, like the rest of a step: LLVM's wasm32 inliner leaves it out of
    // line, and the readings then round-trip through linear memory every step.
    #[inline(always)]
    pub fn read_within(
        &self,
        arena: &Arena,
        pose: &Pose,
        rel: Vec2,
        dist: f64,
        limit: f64,
        out: &mut [Reading; N],
    ) {
        // Walls first, then the other robot: two short loops that LLVM unrolls, where
        // one long loop stays a loop in WebAssembly (each reading is the same either way).
        self.read_walls_within(arena, pose, limit, out);
        for (i, r) in out.iter_mut().enumerate() {
            r.robot = self.robot_within(i, pose, rel, dist, limit);
        }
    }

    /// The wall readings of [`SensorArray::read_within`] alone; the robot readings are
    /// left as they are.
    #[inline(always)]
    pub fn read_walls_within(
        &self,
        arena: &Arena,
        pose: &Pose,
        limit: f64,
        out: &mut [Reading; N],
    ) {
        let clearance = arena.clearance(pose.position);
        for (i, r) in out.iter_mut().enumerate() {
            r.wall = self.wall_within(i, arena, pose, clearance, limit);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn light_fields_split_at_the_separator() {
        assert_eq!(LIGHT_AXIS - LIGHT_HALF, -7.5);
        assert_eq!(LIGHT_AXIS + LIGHT_HALF, 45.0);
    }

    #[test]
    fn prey_sonars_cover_all_round() {
        let covered: f64 = PREY_SENSORS[..6].iter().map(|s| 2.0 * s.half_fov).sum();
        assert_eq!(covered, 360.0);
    }
}
