//! The arena at one frame of a recorded episode (paper section 2's 300×300 colony
//! space), as the page shows it: the floor divided into 1-foot squares (12 units), the
//! walls and the origin; the perception zones on demand; both trails; each robot's
//! sensors; the capture distance; both hexapods; the step and the capture in words.
//! The robots' parts are in [`super::robots`].

use super::palette::{line, paint, shape, FLOOR, GRID, GRID_5, OUTSIDE, PREDATOR, PREY, WALL};
use super::robots::{capture, hexapod, perception_zones, prey_hazard, sensors};
use super::{Align, Baseline, Fit, Geometry, Join, Label, Part, Scene, Shape, Stroke};
use super::{MARGIN, SPAN};
use crate::config::ARENA_SIZE;
use crate::world::episode::replay::Recording;
use crate::world::episode::Model;
use crate::world::geometry::Vec2;
use crate::world::perception::Percept;
use crate::world::sensors::{PREDATOR_SENSORS, PREY_SENSORS};

/// One foot of the paper's lab in arena units.
const FOOT: f64 = 12.0;

/// What to show besides the robots, and how large (read from a page's plain object too:
/// fields left out keep their defaults).
#[derive(Clone, Copy, Debug, PartialEq, serde::Deserialize)]
#[serde(default)]
pub struct Options {
    /// The view's side in CSS pixels.
    pub side: f64,
    /// The predator's perception zones.
    pub zones: bool,
    pub predator_sensors: bool,
    pub prey_sensors: bool,
    /// A clock in milliseconds, which animates the capture's flash.
    pub now_ms: f64,
    /// How large the text is: its sizes (and the boxes behind it) times this, the rest
    /// of the picture as it is. The page asks for more in presentation mode, so a
    /// projector's back row reads it; 1 elsewhere.
    pub text_scale: f64,
}

impl Options {
    /// The text scale, made sane: 1 unless finite, and within 0.5 to 3.
    fn text(&self) -> f64 {
        if self.text_scale.is_finite() {
            self.text_scale.clamp(0.5, 3.0)
        } else {
            1.0
        }
    }
}

impl Default for Options {
    /// A 600-pixel view with both robots' sensors and no zones (the page's defaults).
    fn default() -> Self {
        Options {
            side: 600.0,
            zones: false,
            predator_sensors: true,
            prey_sensors: true,
            now_ms: 0.0,
            text_scale: 1.0,
        }
    }
}

/// The arena at `frame` of `recording`, an episode of `model`.
pub fn scene(model: &Model, recording: &Recording, frame: u32, options: &Options) -> Scene {
    let side = if options.side.is_finite() && options.side > 0.0 {
        options.side
    } else {
        600.0
    };
    let mut scene = Scene {
        side,
        floor: Vec::new(),
        inside: Vec::new(),
        over: Vec::new(),
        labels: Vec::new(),
    };
    let u = scene.unit();
    floor(&mut scene.floor, u);
    let sight = recording.sight(model, frame);
    if options.zones {
        let percept = Percept::from_state(usize::from(recording.frame(frame).state));
        let (shapes, labels) = perception_zones(model, &sight, &percept, u, options.text());
        scene.inside.extend(shapes);
        scene.labels.extend(labels);
    }
    trails(&mut scene.inside, recording, frame, u);
    if options.prey_sensors {
        sensors(
            &mut scene.inside,
            &sight.prey,
            &PREY_SENSORS,
            &sight.prey_readings,
            true,
            u,
        );
        scene.inside.extend(prey_hazard(model, &sight, u));
    }
    if options.predator_sensors {
        let (pose, readings) = (&sight.predator, &sight.predator_readings);
        sensors(
            &mut scene.inside,
            pose,
            &PREDATOR_SENSORS,
            readings,
            false,
            u,
        );
    }
    let flash = recording
        .shows_capture(frame)
        .then(|| (options.now_ms / 600.0).fract());
    capture(&mut scene.over, model, &sight, flash, u);
    hexapod(&mut scene.over, &sight.prey, model.radius, true, u);
    hexapod(&mut scene.over, &sight.predator, model.radius, false, u);
    let captions = captions(&scene, model, recording, frame, options.text());
    scene.labels.extend(captions);
    scene
}

/// The floor beyond and within the walls, the grid of feet (every fifth stronger), the
/// walls and the origin, as the paper places it.
fn floor(out: &mut Vec<Shape>, u: f64) {
    let square = |at: f64, side: f64| Geometry::Rect {
        min: Vec2::new(at, at),
        size: Vec2::new(side, side),
    };
    out.push(shape(
        Part::Outside,
        square(-MARGIN, SPAN),
        paint(OUTSIDE, 1.0),
        None,
    ));
    out.push(shape(
        Part::Floor,
        square(0.0, ARENA_SIZE),
        paint(FLOOR, 1.0),
        None,
    ));
    for (every, colour) in [(1, GRID), (5, GRID_5)] {
        let mut lines = Vec::new();
        let mut i = every;
        while f64::from(i) * FOOT < ARENA_SIZE {
            let v = f64::from(i) * FOOT;
            lines.push(vec![Vec2::new(v, 0.0), Vec2::new(v, ARENA_SIZE)]);
            lines.push(vec![Vec2::new(0.0, v), Vec2::new(ARENA_SIZE, v)]);
            i += every;
        }
        out.push(shape(
            Part::Grid,
            Geometry::Lines(lines),
            None,
            Some(line(colour, 1.0, u)),
        ));
    }
    out.push(shape(
        Part::Wall,
        square(0.0, ARENA_SIZE),
        None,
        Some(line(WALL, 1.0, 3.0 * u)),
    ));
    let origin = Geometry::Circle {
        centre: Vec2::new(0.0, 0.0),
        radius: 3.0 * u,
    };
    out.push(shape(Part::Origin, origin, paint(WALL, 1.0), None));
}

/// Both robots' paths up to `frame`, and hollow rings where they started.
fn trails(out: &mut Vec<Shape>, recording: &Recording, frame: u32, u: f64) {
    let round = |colour, width| Stroke {
        join: Join::Round,
        ..line(colour, 1.0, width)
    };
    for (prey, colour) in [
        (false, "rgba(179, 38, 30, 0.55)"),
        (true, "rgba(31, 95, 168, 0.55)"),
    ] {
        let points = recording
            .trail(frame)
            .map(|(a, b)| if prey { b.position } else { a.position })
            .collect();
        let path = Geometry::Lines(vec![points]);
        out.push(shape(
            Part::Trail { prey },
            path,
            None,
            Some(round(colour, 1.6 * u)),
        ));
    }
    let (a, b) = recording.poses(0);
    for (prey, p, colour) in [(false, a.position, PREDATOR), (true, b.position, PREY)] {
        let ring = Geometry::Circle {
            centre: p,
            radius: 3.0,
        };
        out.push(shape(
            Part::StartMark { prey },
            ring,
            None,
            Some(round(colour, 1.2 * u)),
        ));
    }
}

/// The step shown, top left, and the capture, top centre, once the episode shows it;
/// their text and boxes `k` times their usual size, from the same top-left corner and
/// top centre.
fn captions(scene: &Scene, model: &Model, recording: &Recording, frame: u32, k: f64) -> Vec<Label> {
    let u = scene.unit();
    let shown = frame.min(recording.steps.len() as u32);
    let text = format!("step {shown} of {}", model.steps);
    let width = (7.0 * text.len() as f64 + 8.0) * k;
    let mut labels = vec![Label {
        text,
        at: scene.from_view(10.0 + 4.0 * k, 10.0 + 3.0 * k),
        size: 12.0 * k,
        weight: 600,
        colour: WALL,
        align: Align::Start,
        baseline: Baseline::Top,
        backdrop: Some((
            "rgba(255, 255, 255, 0.8)",
            Fit::Box {
                min: scene.from_view(10.0, 10.0 + 18.0 * k),
                size: Vec2::new(width * u, 18.0 * k * u),
            },
        )),
    }];
    if let (Some(t), true) = (recording.captured_at(), recording.is_last(frame)) {
        let mid = scene.side / 2.0;
        labels.push(Label {
            text: format!("Captured at step {t}!"),
            at: scene.from_view(mid, 34.0 + 5.0 * k),
            size: 16.0 * k,
            weight: 700,
            colour: "#ffffff",
            align: Align::Centre,
            baseline: Baseline::Top,
            backdrop: Some((
                "rgba(255, 111, 0, 0.92)",
                Fit::Box {
                    min: scene.from_view(mid - 95.0 * k, 34.0 + 26.0 * k),
                    size: Vec2::new(190.0 * k * u, 26.0 * k * u),
                },
            )),
        });
    }
    labels
}
