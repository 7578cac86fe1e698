//! The prey's fitness on crafted episodes (docs/model.md section 10): a prey that
//! escapes scores the closest the predator came; one that is caught at step t scores
//! 19.26 · t / 100; an individual's fitness is the mean over its starts, and its
//! captures give the escape rate. The same episode scored for the predator keeps the
//! predator's fitness of section 7.

use predator_cga::cga::evaluation::{evaluate, evaluate_as};
use predator_cga::cga::side::{capture_distance, Side};
use predator_cga::config::D_MAX;
use predator_cga::world::episode::{trace_match, EvolvedPrey, PreyController};
use predator_cga::{Chromosome, Start};

mod common;
use common::model;

/// Table 1's 001: Backwards for the predator, Wait for the prey.
const CODE_001: u8 = 1;

/// The predator faces the prey 150 away along +x.
fn facing() -> Start {
    Start::from_degrees([100.0, 150.0, 0.0, 250.0, 150.0, 0.0])
}

/// The predator faces the prey 50 away along +x (closer than a drawn start).
fn close() -> Start {
    Start::from_degrees([200.0, 150.0, 0.0, 250.0, 150.0, 0.0])
}

#[test]
fn an_escape_scores_the_closest_approach() {
    let m = model();
    let backs_away = Chromosome::uniform(CODE_001);
    let waits = Chromosome::uniform(CODE_001);
    let side = Side::Prey {
        against: backs_away,
    };
    // Backwards moves the predator 4 away per step (cos 0 = 1 exactly) until the wall
    // stops it: the closest it ever is, after step 1, is 154.
    let e = evaluate_as(&m, &side, &waits, &[facing()]);
    assert_eq!((e.fitness, e.captures, e.episodes), (154.0, 0, 1));
    let trace = trace_match(&m, &backs_away, EvolvedPrey(waits), &facing());
    assert_eq!(trace[0].distance, 154.0);
    assert!(trace.iter().all(|r| r.distance >= 154.0 && !r.captured));
}

#[test]
fn a_capture_scores_the_capture_distance_times_the_share_of_steps_survived() {
    let m = model();
    let forwards = Chromosome::uniform(0);
    let waits = Chromosome::uniform(CODE_001);
    let trace = trace_match(&m, &forwards, EvolvedPrey(waits), &close());
    let last = trace.last().expect("steps");
    assert!(last.captured, "a waiting prey dead ahead is caught");
    let t = last.t;
    assert!(t > 1 && t < 10, "caught at step {t}");
    let e = evaluate_as(&m, &Side::Prey { against: forwards }, &waits, &[close()]);
    let expected = (D_MAX - 405.0) * f64::from(t) / 100.0;
    assert_eq!(capture_distance(&m), D_MAX - 405.0);
    assert_eq!(e.fitness.to_bits(), expected.to_bits());
    assert_eq!((e.captures, e.capture_steps), (1, u64::from(t)));
    // Any escape beats any capture: even one where the predator came within capture
    // distance plus a hair would score more.
    assert!(e.fitness < capture_distance(&m));
}

#[test]
fn fitness_is_the_mean_over_starts_and_captures_give_the_escape_rate() {
    let m = model();
    let forwards = Chromosome::uniform(0);
    let waits = Chromosome::uniform(CODE_001);
    // Dead ahead (caught), and behind the predator (never seen: it drives away).
    let behind = Start::from_degrees([150.0, 150.0, 0.0, 30.0, 150.0, 0.0]);
    let side = Side::Prey { against: forwards };
    let caught = evaluate_as(&m, &side, &waits, &[close()]);
    let escaped = evaluate_as(&m, &side, &waits, &[behind]);
    assert_eq!((caught.captures, escaped.captures), (1, 0));
    let both = evaluate_as(&m, &side, &waits, &[close(), behind]);
    assert_eq!(both.fitness, (caught.fitness + escaped.fitness) / 2.0);
    assert_eq!((both.captures, both.episodes), (1, 2));
    assert_eq!(1.0 - both.capture_rate(), 0.5, "escape rate");
}

#[test]
fn the_same_episode_scored_for_the_predator_keeps_its_fitness() {
    let m = model();
    let forwards = Chromosome::uniform(0);
    let waits = Chromosome::uniform(CODE_001);
    let as_predator = Side::Predator {
        against: PreyController::Evolved(waits),
    };
    let p = evaluate_as(&m, &as_predator, &forwards, &[close()]);
    let q = evaluate_as(&m, &Side::Prey { against: forwards }, &waits, &[close()]);
    assert_eq!(q.captures, 1);
    assert_eq!((p.captures, p.capture_steps), (q.captures, q.capture_steps));
    // A capture scores 3s + 3s/t² for the predator (well above 1,000).
    assert!(p.fitness > 1000.0, "{}", p.fitness);
    // Against the rule prey the predator's side is the paper's evaluation.
    let rule = evaluate_as(&m, &Side::default(), &forwards, &[close(), facing()]);
    assert_eq!(rule, evaluate(&m, &forwards, &[close(), facing()]));
}
