//! The arena scene (`predator_cga::scene`), checked for what it draws: both robots at
//! the recorded poses with their headings, trails through every pose so far, each
//! sensor lit exactly when the model says it detects something, the prey's hazard
//! where its nearest reading ends, the perception zone the predator is in, the step
//! and the capture in words; and the SVG holding the same shapes.
#![cfg(not(target_arch = "wasm32"))]

use predator_cga::cga::operators::random_chromosome;
use predator_cga::cga::random::trial_rng;
use predator_cga::scene::arena::{scene, Options};
use predator_cga::scene::svg::to_svg;
use predator_cga::scene::{Geometry, Part, Scene, Shape};
use predator_cga::world::episode::replay::Recording;
use predator_cga::world::episode::PreyController;
use predator_cga::world::geometry::Vec2;
use predator_cga::world::perception::{Percept, Situation};
use predator_cga::world::sensors::{PREDATOR_SENSORS, PREY_SENSORS};
use predator_cga::{Config, Model};

/// Episodes from random predators and starts: the first that ends in a capture, and
/// the first that does not.
fn episodes(model: &Model) -> (Recording, Recording) {
    let mut rng = trial_rng(21);
    let (mut caught, mut free) = (None, None);
    while caught.is_none() || free.is_none() {
        let c = random_chromosome(&mut rng);
        let start = model.draw_start(&mut rng);
        let r = Recording::new(model, &c, PreyController::Rule, &start);
        let slot = if r.captured_at().is_some() {
            &mut caught
        } else {
            &mut free
        };
        slot.get_or_insert(r);
    }
    (caught.unwrap(), free.unwrap())
}

fn parts<'s>(scene: &'s Scene, want: impl Fn(&Part) -> bool + 's) -> Vec<&'s Shape> {
    scene.shapes().filter(|s| want(&s.part)).collect()
}

fn close(a: Vec2, b: Vec2) -> bool {
    a.distance(b) < 1e-9
}

/// Checks one frame's scene against the model and the recording.
fn check_frame(model: &Model, rec: &Recording, frame: u32, options: &Options) -> Scene {
    let s = scene(model, rec, frame, options);
    let sight = rec.sight(model, frame);
    let (predator, prey) = rec.poses(frame);
    for (is_prey, pose) in [(false, predator), (true, prey)] {
        let bodies = parts(&s, |p| *p == Part::Body { prey: is_prey });
        assert_eq!(bodies.len(), 1, "one body for each robot");
        match &bodies[0].geometry {
            Geometry::Ellipse { centre, angle, .. } => {
                assert!(
                    close(*centre, pose.position),
                    "the body is at the robot's centre"
                );
                assert!((angle.cos() - pose.heading.x).abs() < 1e-9);
                assert!(
                    (angle.sin() - pose.heading.y).abs() < 1e-9,
                    "and faces its heading"
                );
            }
            g => panic!("a body is an ellipse, not {g:?}"),
        }
        let trails = parts(&s, |p| *p == Part::Trail { prey: is_prey });
        match &trails[0].geometry {
            Geometry::Lines(lines) => {
                let points = &lines[0];
                let shown = (frame as usize).min(rec.steps.len());
                assert_eq!(points.len(), shown + 1, "a trail point per frame so far");
                assert!(close(*points.last().unwrap(), pose.position));
                let start = if is_prey {
                    rec.start.prey
                } else {
                    rec.start.predator
                };
                assert!(close(points[0], start.position));
            }
            g => panic!("a trail is a line, not {g:?}"),
        }
    }
    // Each wedge sensor is lit exactly when it sees the other robot.
    for (is_prey, table, readings, on) in [
        (
            false,
            &PREDATOR_SENSORS[..],
            &sight.predator_readings[..],
            options.predator_sensors,
        ),
        (
            true,
            &PREY_SENSORS[..],
            &sight.prey_readings[..],
            options.prey_sensors,
        ),
    ] {
        let drawn = parts(
            &s,
            |p| matches!(p, Part::Sensor { prey, .. } if *prey == is_prey),
        );
        if !on {
            assert!(drawn.is_empty(), "sensors hidden when turned off");
            continue;
        }
        for (i, (spec, r)) in table.iter().zip(readings).enumerate() {
            let mine: Vec<_> = drawn
                .iter()
                .filter(|s| matches!(s.part, Part::Sensor { index, .. } if index == i))
                .collect();
            assert!(!mine.is_empty(), "sensor {i} is drawn");
            let lit = match mine[0].part {
                Part::Sensor { lit, .. } => lit,
                _ => unreachable!(),
            };
            if spec.half_fov > 0.0 {
                assert_eq!(
                    lit,
                    r.robot.is_finite(),
                    "wedge {i} lit iff it sees the robot"
                );
                let fill = mine[0].fill.map_or(0.0, |f| f.alpha);
                assert_eq!(fill > 0.1, lit, "a lit wedge is filled strongly");
            } else {
                assert_eq!(lit, r.wall.is_finite(), "ray {i} lit iff it reads a wall");
                assert_eq!(mine.len(), if lit { 2 } else { 1 });
            }
        }
    }
    // The prey's hazard: where its nearest reading ends, when nearer than its hazard.
    let nearest = sight
        .prey_readings
        .iter()
        .map(|r| r.nearest())
        .fold(f64::INFINITY, f64::min);
    let hazard = parts(&s, |p| *p == Part::Hazard);
    let flees = nearest < model.prey_hazard && options.prey_sensors;
    assert_eq!(
        hazard.len(),
        usize::from(flees),
        "a hazard mark iff the prey flees"
    );
    if let Some(Geometry::Lines(l)) = hazard.first().map(|h| &h.geometry) {
        let mid = l[0][0] + (l[0][1] - l[0][0]).scale(0.5);
        assert!((mid.distance(prey.position) - nearest).abs() < 1e-9);
    }
    // The words: the step shown, and the capture once it shows.
    let texts: Vec<_> = s.labels.iter().map(|l| l.text.as_str()).collect();
    let shown = (frame as usize).min(rec.steps.len());
    assert!(
        texts.contains(&format!("step {shown} of {}", model.steps).as_str()),
        "{texts:?}"
    );
    let banner = rec.captured_at().filter(|_| rec.is_last(frame));
    let said = texts.iter().any(|t| t.starts_with("Captured at step"));
    assert_eq!(said, banner.is_some(), "{texts:?}");
    assert_eq!(
        parts(&s, |p| *p == Part::Flash).len(),
        usize::from(banner.is_some())
    );
    s
}

#[test]
fn the_scene_draws_what_the_model_senses_at_every_frame() {
    let model = Model::new(&Config::default());
    let (caught, free) = episodes(&model);
    for rec in [&caught, &free] {
        for frame in 0..=rec.frames() + 3 {
            check_frame(&model, rec, frame, &Options::default());
        }
    }
    let hidden = Options {
        predator_sensors: false,
        prey_sensors: false,
        ..Options::default()
    };
    check_frame(&model, &caught, 1, &hidden);
}

/// With the zones on, the zone and the bands the predator perceives itself in are
/// outlined and named, and no other is.
#[test]
fn the_current_perception_zones_are_the_predators_situation() {
    let model = Model::new(&Config::default());
    let (caught, free) = episodes(&model);
    let zones = Options {
        zones: true,
        ..Options::default()
    };
    let mut named = 0;
    for rec in [&caught, &free] {
        for frame in 0..rec.frames() {
            let s = check_frame(&model, rec, frame, &zones);
            let percept = Percept::from_state(usize::from(rec.frame(frame).state));
            let (p, q) = rec.poses(frame);
            assert_eq!(model.sense_predator(&p, &q).1, percept);
            let current: Vec<_> = s
                .shapes()
                .filter_map(|x| match x.part {
                    Part::Zone {
                        situation,
                        current: true,
                    } => Some((true, situation)),
                    Part::Band {
                        situation,
                        current: true,
                    } => Some((false, situation)),
                    _ => None,
                })
                .collect();
            let targets: Vec<_> = current.iter().filter(|c| c.0).collect();
            assert_eq!(
                targets.len(),
                usize::from(percept.target != Situation::None)
            );
            assert!(targets.iter().all(|t| t.1 == percept.target));
            let bands: Vec<_> = current.iter().filter(|c| !c.0).collect();
            assert_eq!(
                !bands.is_empty(),
                percept.obstacle != Situation::None,
                "{percept:?}"
            );
            assert!(bands.iter().all(|b| b.1 == percept.obstacle));
            let texts: Vec<_> = s.labels.iter().map(|l| l.text.clone()).collect();
            if percept.target != Situation::None {
                assert!(texts.contains(&format!("target {}", percept.target.plain())));
                named += 1;
            }
            if percept.obstacle != Situation::None {
                assert!(texts.contains(&format!("obstacle {}", percept.obstacle.plain())));
            }
            // The zones are named in plain words, never the code's (`near_right`).
            assert!(texts.iter().all(|t| !t.contains('_')), "{texts:?}");
            assert_eq!(parts(&s, |p| matches!(p, Part::Zone { .. })).len(), 7);
        }
    }
    assert!(named > 0, "some frame sees the prey");
}

/// The SVG holds the scene: one element per shape with its part as class, the robots'
/// bodies where the scene has them, the labels as text, and the capture's flash.
#[test]
fn the_svg_holds_the_scenes_shapes() {
    let model = Model::new(&Config::default());
    let (caught, _) = episodes(&model);
    let last = caught.frames() - 1;
    let s = scene(&model, &caught, last, &Options::default());
    let svg = to_svg(&s);
    assert!(
        svg.starts_with("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"600\" height=\"600\"")
    );
    assert!(svg.trim_end().ends_with("</svg>"));
    assert_eq!(svg.matches("<g").count(), svg.matches("</g>").count());
    let elements = [
        "<rect class",
        "<circle class",
        "<ellipse class",
        "<path class",
    ];
    let drawn: usize = elements.iter().map(|e| svg.matches(e).count()).sum();
    let boxes = svg.matches("<rect class=\"label-box\"").count();
    assert_eq!(boxes, s.labels.len(), "every label here has a box");
    assert_eq!(drawn - boxes, s.shapes().count(), "one element per shape");
    assert_eq!(svg.matches("class=\"body predator\"").count(), 1);
    assert_eq!(svg.matches("class=\"body prey\"").count(), 1);
    let lit = s
        .shapes()
        .filter(|x| matches!(x.part, Part::Sensor { lit: true, .. }))
        .count();
    assert_eq!(svg.matches(" lit\"").count(), lit);
    assert_eq!(svg.matches("class=\"flash\"").count(), 1);
    let (p, _) = caught.poses(last);
    let at = format!("cx=\"{:.3}", p.position.x);
    let body = svg.lines().find(|l| l.contains("body predator")).unwrap();
    assert!(
        body.contains(at.trim_end_matches('0').trim_end_matches('.')),
        "{body}"
    );
    let t = caught.captured_at().unwrap();
    assert!(svg.contains(&format!(">Captured at step {t}!</text>")));
    assert_eq!(svg.matches("<text").count(), s.labels.len());
}

/// The still view (a start before anything moves) shows both robots and step 0.
#[test]
fn a_still_start_shows_both_robots_at_step_zero() {
    let model = Model::new(&Config::default());
    let start = model.draw_start(&mut trial_rng(5));
    let rec = Recording::still(&model, &start);
    let s = check_frame(&model, &rec, 0, &Options::default());
    assert!(s.labels.iter().any(|l| l.text == "step 0 of 100"));
}

/// The text scale makes the scene's words and the boxes behind them larger, from the
/// same corners, and leaves every shape as it was; 1 is the scene as it always was.
#[test]
fn the_text_scale_makes_the_words_larger_and_only_them() {
    let model = Model::new(&Config::default());
    let (caught, _) = episodes(&model);
    let frame = caught.frames() - 1;
    let at = |text_scale: f64| {
        let options = Options {
            zones: true,
            text_scale,
            ..Options::default()
        };
        scene(&model, &caught, frame, &options)
    };
    let (plain, large) = (at(1.0), at(1.85));
    assert_eq!(plain.shapes().count(), large.shapes().count());
    assert!(
        plain.shapes().zip(large.shapes()).all(|(a, b)| a == b),
        "the shapes are unchanged"
    );
    assert_eq!(plain.labels.len(), large.labels.len());
    assert!(
        plain.labels.len() >= 2,
        "the step and the capture, at least"
    );
    for (a, b) in plain.labels.iter().zip(&large.labels) {
        assert_eq!(a.text, b.text);
        assert!(
            (b.size / a.size - 1.85).abs() < 1e-9,
            "{} → {}",
            a.size,
            b.size
        );
    }
    let smallest = large
        .labels
        .iter()
        .map(|l| l.size)
        .fold(f64::INFINITY, f64::min);
    assert!(
        smallest >= 20.0,
        "the smallest text at 1.85 is {smallest} px"
    );
    assert_eq!(at(f64::NAN), plain, "a scale that is no number is 1");
}
