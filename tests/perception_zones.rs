//! The perception zones the page draws (src/world/zones.rs) are the perception's own
//! rule: a prey placed inside a target zone, anywhere in it, is perceived as that zone's
//! situation by the real sensors and perception (`Model::sense_predator`), a prey
//! outside every zone as none; a wall inside an obstacle band, read by that band's
//! sensor alone, is perceived as the band's situation. Checked at the paper's
//! thresholds and at others, so a zone that ignored a threshold would be caught.

use predator_cga::world::geometry::{Pose, Vec2};
use predator_cga::world::perception::{perceive, Situation, Thresholds};
use predator_cga::world::sensors::Reading;
use predator_cga::world::zones::{obstacle_bands, target_zones};
use predator_cga::{Config, Model};

/// The paper's settings with these thresholds.
fn model(obstacle_near: f64, obstacle_medium: f64, target_near: f64) -> Model {
    let mut c = Config::paper();
    c.obstacle_near = obstacle_near;
    c.obstacle_medium = obstacle_medium;
    c.target_near = target_near;
    c.validate().expect("valid thresholds");
    Model::new(&c)
}

const SETTINGS: [(f64, f64, f64); 3] =
    [(25.0, 75.0, 30.0), (10.0, 40.0, 45.0), (40.0, 120.0, 15.0)];

/// The target situation of a prey at `distance` and `bearing` (degrees, positive left)
/// from a predator in the middle of the arena, facing 20°.
fn target_at(m: &Model, distance: f64, bearing: f64) -> Situation {
    let predator = Pose::from_degrees(150.0, 150.0, 20.0);
    let dir = Vec2::from_degrees(20.0 + bearing);
    let prey = Pose::from_degrees(150.0 + distance * dir.x, 150.0 + distance * dir.y, 0.0);
    m.sense_predator(&predator, &prey).1.target
}

#[test]
fn a_prey_inside_a_target_zone_is_perceived_as_that_zone() {
    for (on, om, tn) in SETTINGS {
        let m = model(on, om, tn);
        let zones = target_zones(&m.thresholds);
        for z in &zones {
            assert!(z.from < z.to && z.inner < z.outer, "{z:?} is not empty");
            for i in 1..8 {
                for j in 1..8 {
                    let b = z.from + (z.to - z.from) * f64::from(i) / 8.0;
                    let d = z.inner + (z.outer - z.inner) * f64::from(j) / 8.0;
                    assert_eq!(
                        target_at(&m, d, b),
                        z.situation,
                        "{z:?} at {d}, {b}° (thresholds {on}, {om}, {tn})"
                    );
                }
            }
        }
        // The near zones end at target_near, where the far ones begin.
        let near = zones
            .iter()
            .find(|z| z.situation == Situation::NearFront)
            .unwrap();
        assert_eq!(near.outer, tn);
    }
}

#[test]
fn a_prey_outside_every_target_zone_is_perceived_as_none() {
    let m = model(25.0, 75.0, 30.0);
    let zones = target_zones(&m.thresholds);
    for (d, b) in [
        (30.0, 90.0),
        (170.0, 0.0),
        (100.0, 40.0),
        (100.0, -40.0),
        (20.0, 180.0),
        (55.0, -60.0),
    ] {
        let inside = zones
            .iter()
            .any(|z| (z.from..=z.to).contains(&b) && (z.inner..=z.outer).contains(&d));
        assert!(!inside, "({d}, {b}°) lies in no zone");
        assert_eq!(target_at(&m, d, b), Situation::None, "({d}, {b}°)");
    }
}

#[test]
fn a_wall_inside_an_obstacle_band_is_perceived_as_that_band() {
    for (on, om, tn) in SETTINGS {
        let m = model(on, om, tn);
        for band in obstacle_bands(&m.thresholds) {
            assert!(band.from < band.to, "{band:?} is not empty");
            for k in 1..8 {
                let d = band.from + (band.to - band.from) * f64::from(k) / 8.0;
                let mut r = [Reading::NOTHING; 7];
                r[band.sensor].wall = d;
                assert_eq!(
                    perceive(&m.thresholds, &r).obstacle,
                    band.situation,
                    "{band:?} at {d}"
                );
            }
        }
    }
}

#[test]
fn the_bands_split_each_axis_at_the_thresholds() {
    let t = Thresholds {
        obstacle_near: 20.0,
        obstacle_medium: 60.0,
        target_near: 30.0,
    };
    let bands = obstacle_bands(&t);
    let along = |sensor: usize| {
        bands
            .iter()
            .filter(|b| b.sensor == sensor)
            .map(|b| (b.from, b.to))
            .collect::<Vec<_>>()
    };
    use predator_cga::world::sensors::predator as p;
    assert_eq!(along(p::SONAR), [(0.0, 20.0), (20.0, 60.0), (60.0, 150.0)]);
    assert_eq!(along(p::IR_LEFT), [(0.0, 20.0), (20.0, 50.0)]);
    assert_eq!(along(p::ANTENNA_RIGHT), [(0.0, 9.5)]);
}
