//! The robots in the arena scene: each sensor drawn from the sensor table the
//! simulation reads (bearing, field of view, range), a wedge for a sensor with a field
//! of view and a ray for one that looks along its axis, strong when it detects
//! something, with a dot where its axis meets the wall it measures; the prey's hazard;
//! the predator's perception zones ([`crate::world::zones`]); the capture distance; and
//! both hexapods with their headings.

use super::palette::{line, paint, shape, PREDATOR, PREDATOR_DARK, PREY, PREY_DARK};
use super::{Align, Baseline, Cap, Fit, Geometry, Join, Label, Part, Shape, Stroke};
use crate::config::D_MAX;
use crate::world::episode::replay::Sight;
use crate::world::episode::Model;
use crate::world::geometry::{Pose, Vec2};
use crate::world::perception::{Percept, Situation};
use crate::world::prey;
use crate::world::sensors::{Reading, Sensor, SensorKind, PREDATOR_SENSORS};
use crate::world::zones::{obstacle_bands, target_zones};

const LED: &str = "#a8ff3e";

/// How each kind of sensor is coloured: (idle, detecting).
fn palette(kind: SensorKind, prey: bool) -> (&'static str, &'static str) {
    match (kind, prey) {
        (SensorKind::Sonar, false) => ("rgb(0, 128, 128)", "rgb(0, 150, 136)"),
        (SensorKind::Sonar, true) => ("rgb(31, 95, 168)", "rgb(21, 101, 192)"),
        (SensorKind::InfraRed, _) => ("rgb(156, 39, 176)", "rgb(156, 39, 176)"),
        (SensorKind::Antenna, _) => ("rgb(121, 85, 72)", "rgb(230, 81, 0)"),
        (SensorKind::Light, _) => ("rgb(200, 150, 0)", "rgb(245, 180, 0)"),
    }
}

/// A point given in a robot's frame (x along its heading, y to its left).
fn at(pose: &Pose, x: f64, y: f64) -> Vec2 {
    pose.position + pose.heading.scale(x) + pose.heading.left().scale(y)
}

/// The robot's heading as an angle, radians.
fn angle(pose: &Pose) -> f64 {
    pose.heading.y.atan2(pose.heading.x)
}

/// A stroke whose corners are round (the trails' and everything drawn after them).
fn round(colour: &'static str, alpha: f64, width: f64, dash: Option<[f64; 2]>) -> Stroke {
    Stroke {
        dash,
        join: Join::Round,
        ..line(colour, alpha, width)
    }
}

/// Every sensor of one robot.
pub(super) fn sensors(
    out: &mut Vec<Shape>,
    pose: &Pose,
    specs: &[Sensor],
    readings: &[Reading],
    prey: bool,
    u: f64,
) {
    for (index, (s, r)) in specs.iter().zip(readings).enumerate() {
        let (idle, hot) = palette(s.kind, prey);
        let axis = s.bearing.to_radians();
        let dir = pose.heading.rotate(Vec2::new(axis.cos(), axis.sin()));
        let sees_robot = r.robot.is_finite();
        let sees_wall = r.wall.is_finite();
        if s.half_fov > 0.0 {
            let (centre, half) = (angle(pose) + axis, s.half_fov.to_radians());
            let wedge = Geometry::Sector {
                centre: pose.position,
                inner: 0.0,
                outer: s.range,
                from: centre - half,
                to: centre + half,
            };
            let fill_alpha = match (sees_robot, prey) {
                (true, false) => 0.30,
                (true, true) => 0.16,
                (false, false) => 0.06,
                (false, true) => 0.0,
            };
            let colour = if sees_robot { hot } else { idle };
            let stroke = match (sees_robot, prey) {
                (true, _) => round(hot, 0.95, 1.6 * u, None),
                (false, false) => round(idle, 0.45, 0.8 * u, Some([2.0, 2.0])),
                (false, true) => round(idle, 0.22, 0.8 * u, Some([2.0, 2.0])),
            };
            let fill = if fill_alpha > 0.0 {
                paint(colour, fill_alpha)
            } else {
                None
            };
            let part = Part::Sensor {
                prey,
                index,
                lit: sees_robot,
            };
            out.push(shape(part, wedge, fill, Some(stroke)));
        } else {
            // A ray: drawn to its range, strong up to the wall it touches.
            let ray = |length: f64| {
                Geometry::Lines(vec![vec![pose.position, pose.position + dir.scale(length)]])
            };
            let part = |lit| Part::Sensor { prey, index, lit };
            let dashed = round(idle, 0.45, 0.9 * u, Some([4.0, 3.0]));
            out.push(shape(part(sees_wall), ray(s.range), None, Some(dashed)));
            if sees_wall {
                let strong = round(hot, 0.95, 2.2 * u, None);
                out.push(shape(part(true), ray(r.wall), None, Some(strong)));
            }
        }
        if sees_wall && s.walls {
            let dot = Geometry::Circle {
                centre: pose.position + dir.scale(r.wall),
                radius: 2.2 * u,
            };
            let fill = paint(hot, if prey { 0.6 } else { 0.9 });
            out.push(shape(Part::WallMark { prey, index }, dot, fill, None));
        }
    }
}

/// The prey's estimate of the hazard it flees from, marked ×, when it flees
/// ([`prey::estimate`], the rule the prey follows).
pub(super) fn prey_hazard(model: &Model, sight: &Sight, u: f64) -> Option<Shape> {
    let sensors = &model.prey_sensors;
    let h = prey::estimate(
        sensors,
        model.prey_hazard,
        &sight.prey,
        &sight.prey_readings,
    )?
    .at;
    let a = 4.0 * u;
    let cross = Geometry::Lines(vec![
        vec![h + Vec2::new(-a, -a), h + Vec2::new(a, a)],
        vec![h + Vec2::new(-a, a), h + Vec2::new(a, -a)],
    ]);
    Some(shape(
        Part::Hazard,
        cross,
        None,
        Some(round(PREY, 1.0, 2.0 * u, None)),
    ))
}

/// The predator's perception zones, the ones it perceives the frame in strong, and
/// their names (their text `k` times its usual size).
pub(super) fn perception_zones(
    model: &Model,
    sight: &Sight,
    percept: &Percept,
    u: f64,
    k: f64,
) -> (Vec<Shape>, Vec<Label>) {
    let (pose, t) = (&sight.predator, &model.thresholds);
    let heading = angle(pose);
    let along = |bearing: f64, d: f64| {
        let b = bearing.to_radians();
        at(pose, b.cos() * d, b.sin() * d)
    };
    let mut shapes = Vec::new();
    let mut names = Vec::new();
    for z in target_zones(t) {
        let current = z.holds(percept);
        let near = matches!(
            z.situation,
            Situation::NearFront | Situation::NearLeft | Situation::NearRight
        );
        let base = match (z.situation, near) {
            (Situation::FarAhead, _) => 0.07,
            (_, true) => 0.30,
            (_, false) => 0.14,
        };
        let sector = Geometry::Sector {
            centre: pose.position,
            inner: z.inner,
            outer: z.outer,
            from: heading + z.from.to_radians(),
            to: heading + z.to.to_radians(),
        };
        let fill = paint("rgb(230, 160, 0)", if current { base + 0.25 } else { base });
        let stroke = match current {
            true => line("rgb(140, 90, 0)", 0.95, 2.2 * u),
            false => line("rgb(140, 90, 0)", 0.35, 0.7 * u),
        };
        let part = Part::Zone {
            situation: z.situation,
            current,
        };
        shapes.push(shape(part, sector, fill, Some(stroke)));
        if current {
            let mid = along((z.from + z.to) / 2.0, (z.inner + z.outer) / 2.0);
            names.push(zone_name(
                format!("target {}", z.situation.plain()),
                mid,
                "#6b4400",
                k,
            ));
        }
    }
    for b in obstacle_bands(t) {
        let current = b.holds(percept, &sight.predator_readings);
        let bearing = PREDATOR_SENSORS[b.sensor].bearing;
        let colour = match b.situation {
            Situation::NearFront | Situation::NearLeft | Situation::NearRight => PREDATOR,
            Situation::MediumFront => "rgb(230, 120, 0)",
            _ => "rgb(110, 100, 80)",
        };
        let stroke = match current {
            true => line(colour, 0.95, 6.0 * u),
            false => line(colour, 0.5, 3.0 * u),
        };
        let segment = Geometry::Lines(vec![vec![along(bearing, b.from), along(bearing, b.to)]]);
        let part = Part::Band {
            situation: b.situation,
            current,
        };
        shapes.push(shape(part, segment, None, Some(stroke)));
        if current {
            let mid = along(bearing, (b.from + b.to) / 2.0) - Vec2::new(0.0, 14.0 * k * u);
            names.push(zone_name(
                format!("obstacle {}", b.situation.plain()),
                mid,
                PREDATOR_DARK,
                k,
            ));
        }
    }
    (shapes, names)
}

/// A zone's name, on a light box that stays in the view, `k` times its usual size.
fn zone_name(text: String, at: Vec2, colour: &'static str, k: f64) -> Label {
    Label {
        text,
        at,
        size: 11.0 * k,
        weight: 600,
        colour,
        align: Align::Centre,
        baseline: Baseline::Middle,
        backdrop: Some((
            "rgba(255, 255, 255, 0.88)",
            Fit::Text {
                pad: 8.0 * k,
                height: 16.0 * k,
            },
        )),
    }
}

/// The capture distance around the predator and, at `flash` (a phase 0..1), the
/// capture's expanding ring between the two robots.
pub(super) fn capture(
    out: &mut Vec<Shape>,
    model: &Model,
    sight: &Sight,
    flash: Option<f64>,
    u: f64,
) {
    let reach = (D_MAX - model.capture_score).max(0.0);
    let ring = Geometry::Circle {
        centre: sight.predator.position,
        radius: reach,
    };
    let stroke = Stroke {
        dash: Some([2.0, 2.0]),
        ..line("rgba(179, 38, 30, 0.35)", 1.0, 0.8 * u)
    };
    out.push(shape(Part::Reach, ring, None, Some(stroke)));
    if let Some(phase) = flash {
        let (a, b) = (sight.predator.position, sight.prey.position);
        let ring = Geometry::Circle {
            centre: a + (b - a).scale(0.5),
            radius: reach + 6.0 + 24.0 * phase,
        };
        let stroke = line("rgb(255, 111, 0)", 0.9 * (1.0 - phase), 3.0 * u);
        out.push(shape(Part::Flash, ring, None, Some(stroke)));
    }
}

/// A six-legged body, nose forward, drawn a little larger than the disc so the legs can
/// be seen at arena scale; the prey carries the two LEDs that let the predator tell it
/// from a wall.
pub(super) fn hexapod(out: &mut Vec<Shape>, pose: &Pose, radius: f64, prey: bool, u: f64) {
    let r = 1.3 * radius.max(3.0);
    let (body, dark) = if prey {
        (PREY, PREY_DARK)
    } else {
        (PREDATOR, PREDATOR_DARK)
    };
    let disc = Geometry::Circle {
        centre: pose.position,
        radius,
    };
    let outline = line("rgba(0, 0, 0, 0.25)", 1.0, 0.8 * u);
    out.push(shape(Part::Disc { prey }, disc, None, Some(outline)));
    let mut legs = Vec::new();
    for side in [-1.0, 1.0] {
        for i in [-1.0, 0.0, 1.0] {
            legs.push(vec![
                at(pose, 0.55 * i * r, side * 0.35 * r),
                at(pose, 0.7 * i * r + 0.05 * r, side * 0.85 * r),
                at(pose, 0.95 * i * r + 0.1 * r, side * 1.2 * r),
            ]);
        }
    }
    let leg_stroke = Stroke {
        cap: Cap::Round,
        ..line(dark, 1.0, (0.16 * r).max(1.4 * u))
    };
    out.push(shape(
        Part::Legs { prey },
        Geometry::Lines(legs),
        None,
        Some(leg_stroke),
    ));
    let ellipse = Geometry::Ellipse {
        centre: pose.position,
        radii: Vec2::new(0.95 * r, 0.5 * r),
        angle: angle(pose),
    };
    out.push(shape(Part::Body { prey }, ellipse, paint(body, 1.0), None));
    let nose = Geometry::Polygon(vec![
        at(pose, 1.35 * r, 0.0),
        at(pose, 0.65 * r, 0.33 * r),
        at(pose, 0.65 * r, -0.33 * r),
    ]);
    out.push(shape(Part::Nose { prey }, nose, paint(dark, 1.0), None));
    if prey {
        for y in [-0.22 * r, 0.22 * r] {
            let centre = at(pose, 0.1 * r, y);
            for (radius, colour) in [(0.32 * r, "rgba(168, 255, 62, 0.35)"), (0.16 * r, LED)] {
                let dot = Geometry::Circle { centre, radius };
                out.push(shape(Part::Led, dot, paint(colour, 1.0), None));
            }
        }
    }
}
