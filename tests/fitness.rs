//! Episode scoring (docs/model.md sections 6 and 7): s_t = D_max − d_t after each step;
//! s_t > 405 is a capture and ends the episode. `paper`: without capture max_t s_t,
//! with a capture at t_c 3·s_c + 3·s_c/t_c². `literal`: max over t of s'_t + s'_t/t²
//! with s' tripled at the capture step. Then whole episodes through `run_episode` whose
//! every step is worked out by hand, and an individual's fitness as the mean over its
//! starts.

mod common;

use common::{assert_close, pose};
use predator_cga::cga::chromosome::Chromosome;
use predator_cga::cga::evaluation::evaluate;
use predator_cga::config::D_MAX;
use predator_cga::world::episode::{run_episode, trace_episode, Start};
use predator_cga::world::fitness::EpisodeScore;
use predator_cga::world::perception::Situation;
use predator_cga::{Config, FitnessVariant, Model};

const TOL: f64 = 1e-9;

/// Feeds `distances` as steps 1, 2, …; returns the score, the capture step and what
/// each `observe` returned.
fn score(variant: FitnessVariant, distances: &[f64]) -> (f64, Option<u32>, Vec<bool>) {
    let mut s = EpisodeScore::new(variant, 405.0, 3.0);
    let flags = distances
        .iter()
        .enumerate()
        .map(|(i, &d)| s.observe(i as u32 + 1, d))
        .collect();
    (s.value(), s.captured_at(), flags)
}

#[test]
fn d_max_is_300_root_2() {
    assert_close(D_MAX, 300.0 * 2f64.sqrt(), 1e-12, "D_max");
    assert_close(D_MAX, 424.264_068_711_928_5, 1e-12, "D_max");
}

#[test]
fn paper_without_capture_is_the_best_step_score() {
    // s = D_max − d = 124.264, 174.264, 224.264, 324.264, 374.264.
    let d = [300.0, 250.0, 200.0, 100.0, 50.0];
    let (v, cap, flags) = score(FitnessVariant::Paper, &d);
    assert_close(v, D_MAX - 50.0, TOL, "paper");
    assert_eq!(cap, None);
    assert_eq!(flags, vec![false; 5]);
    // The best need not be the last step.
    let (v, _, _) = score(FitnessVariant::Paper, &[100.0, 200.0, 150.0]);
    assert_close(v, D_MAX - 100.0, TOL, "paper, best first");
}

#[test]
fn literal_without_capture_is_the_best_of_s_plus_s_over_t_squared() {
    // s + s/t²: 248.53, 217.83, 249.18, 344.53, 389.23 → the last.
    let (v, cap, _) = score(FitnessVariant::Literal, &[300.0, 250.0, 200.0, 100.0, 50.0]);
    assert_close(v, (D_MAX - 50.0) * (1.0 + 1.0 / 25.0), TOL, "literal");
    assert_eq!(cap, None);
    // Step 1 alone is worth 2·s_1, a floor later steps rarely beat: 648.53 here.
    let (v, _, _) = score(FitnessVariant::Literal, &[100.0, 120.0, 140.0]);
    assert_close(v, 2.0 * (D_MAX - 100.0), TOL, "literal step-1 floor");
    let (v, _, _) = score(FitnessVariant::Paper, &[100.0, 120.0, 140.0]);
    assert_close(v, D_MAX - 100.0, TOL, "paper has no floor");
}

#[test]
fn a_capture_scores_three_s_plus_three_s_over_t_squared() {
    // d = 15 at step 3: s = 409.264 > 405.
    let d = [200.0, 100.0, 15.0];
    let s = D_MAX - 15.0;
    let want = 3.0 * s + 3.0 * s / 9.0;
    let (v, cap, flags) = score(FitnessVariant::Paper, &d);
    assert_close(v, want, TOL, "paper capture");
    assert_eq!(cap, Some(3));
    assert_eq!(flags, vec![false, false, true]);
    // Literal: the earlier steps (448.5, 405.3) are far below the capture's 1364.2.
    let (v, cap, _) = score(FitnessVariant::Literal, &d);
    assert_close(v, want, TOL, "literal capture");
    assert_close(v, 1_364.213_562_373_095, 1e-6, "by hand");
    assert_eq!(cap, Some(3));
    // A capture at step 1 is worth 6·s.
    let (v, cap, _) = score(FitnessVariant::Paper, &[10.0]);
    assert_close(v, 6.0 * (D_MAX - 10.0), TOL, "capture at 1");
    assert_eq!(cap, Some(1));
    // A capture at step 10 is worth 3.03·s.
    let mut d = vec![100.0; 9];
    d.push(5.0);
    let (v, cap, _) = score(FitnessVariant::Paper, &d);
    assert_close(v, 3.03 * (D_MAX - 5.0), TOL, "capture at 10");
    assert_eq!(cap, Some(10));
}

#[test]
fn the_capture_threshold_is_strictly_above_405() {
    // d = D_max − 405 (exact in floating point): s = 405 is not a capture.
    let d = D_MAX - 405.0;
    assert_eq!(D_MAX - d, 405.0);
    let (v, cap, flags) = score(FitnessVariant::Paper, &[d]);
    assert_eq!(flags, vec![false]);
    assert_eq!(cap, None);
    assert_close(v, 405.0, TOL, "s = 405");
    // 19.2640 vs 19.2641: a hair closer is a capture.
    let (v, cap, _) = score(FitnessVariant::Paper, &[d - 1e-9]);
    assert_eq!(cap, Some(1));
    assert_close(v, 6.0 * (405.0 + 1e-9), 1e-6, "s just above 405");
}

#[test]
fn capture_score_and_multiplier_are_parameters() {
    let mut s = EpisodeScore::new(FitnessVariant::Paper, 300.0, 2.0);
    assert!(!s.observe(1, 130.0)); // s = 294.26
    assert!(s.observe(2, 120.0)); // s = 304.26 > 300
    let want = 2.0 * (D_MAX - 120.0) * (1.0 + 1.0 / 4.0);
    assert_close(s.value(), want, TOL, "multiplier 2, threshold 300");
}

/// The prey pinned against the right wall, the predator 25 behind it:
/// predator (269, 150) facing +x, prey (294, 150) facing +x.
fn pinned_prey() -> Start {
    Start {
        predator: pose(269.0, 150.0, 0.0),
        prey: pose(294.0, 150.0, 0.0),
    }
}

#[test]
fn an_episode_that_captures_at_step_1() {
    // Step 1, sensing from the start poses:
    // - the predator's SONAR meets the wall at 31 (medium_front; its IR at 35.8 and
    //   antennas at 34.2 are farther or untouched) and the lights see the prey at 25 on
    //   the axis (near_front): state 8·6 + 5 = 53; the all-Forwards program moves it to
    //   (275, 149.9).
    // - the prey's 30° SONAR meets the wall at 6/cos 30° = 6.93, its nearest reading:
    //   H = (300, 153.46). Forwards, Right- and Left-Forward would cross x = 294;
    //   Backup-Right ends at (291.62, 151.11), 8.70 from H; Backup-Left at
    //   (291.62, 148.89), 9.55: Backup-Left.
    // d_1 = |(275, 149.9) − (291.62, 148.89)| = √(16.62² + 1.01²) = 16.651 < 19.264:
    // a capture at step 1, worth 3s + 3s/1² = 6s.
    let model = Model::new(&Config::default());
    let all_forwards = Chromosome::uniform(0);
    let d1 = (16.62f64 * 16.62 + 1.01 * 1.01).sqrt();
    let want = 6.0 * (D_MAX - d1);

    let outcome = run_episode(&model, &all_forwards, &pinned_prey());
    assert_eq!(outcome.captured_at, Some(1));
    assert_close(outcome.score, want, TOL, "score");

    let trace = trace_episode(&model, &all_forwards, &pinned_prey());
    assert_eq!(trace.len(), 1, "the capture ends the episode");
    let r = &trace[0];
    assert_eq!(r.t, 1);
    assert_eq!(r.percept.obstacle, Situation::MediumFront);
    assert_eq!(r.percept.target, Situation::NearFront);
    assert_eq!(r.percept.state(), 53);
    assert_eq!(r.predator_action, 0);
    assert_eq!(r.prey_action, 7, "Backup-Left");
    assert_close(r.predator.position.x, 275.0, TOL, "predator x");
    assert_close(r.predator.position.y, 149.9, TOL, "predator y");
    assert_close(r.prey.position.x, 291.62, TOL, "prey x");
    assert_close(r.prey.position.y, 148.89, TOL, "prey y");
    assert_close(r.distance, d1, TOL, "d_1");
    assert!(r.captured);
    assert_close(r.score, want, TOL, "record score");

    // Literal scores a step-1 capture the same: 3s + 3s/1.
    let literal = Model::new(&Config {
        fitness: FitnessVariant::Literal,
        ..Config::default()
    });
    let outcome = run_episode(&literal, &all_forwards, &pinned_prey());
    assert_close(outcome.score, want, TOL, "literal");
}

#[test]
fn an_episode_that_captures_at_step_2() {
    // A prey that never flees (prey_hazard 0) 31 ahead; the all-Forwards predator:
    // step 1 to (106, 149.9), heading −1.5°, d_1 = √(25² + 0.1²) = 25.0002 (s = 399.26);
    // step 2 from heading −1.5° by docs/model.md's formula (section 2), d_2 = 19.008:
    // a capture.
    let cfg = Config {
        prey_hazard: 0.0,
        ..Config::default()
    };
    let start = Start {
        predator: pose(100.0, 150.0, 0.0),
        prey: pose(131.0, 150.0, 0.0),
    };
    let h = (-1.5f64).to_radians();
    let (x2, y2) = (
        106.0 + 6.0 * h.cos() + 0.1 * h.sin(),
        149.9 + 6.0 * h.sin() - 0.1 * h.cos(),
    );
    let d1 = (25.0f64 * 25.0 + 0.1 * 0.1).sqrt();
    let d2 = ((131.0 - x2).powi(2) + (150.0 - y2).powi(2)).sqrt();
    assert_close(d2, 19.008, 1e-3, "d_2 by hand");
    let s1 = D_MAX - d1;
    let s2 = D_MAX - d2;

    let model = Model::new(&cfg);
    let outcome = run_episode(&model, &Chromosome::uniform(0), &start);
    assert_eq!(outcome.captured_at, Some(2));
    assert_close(outcome.score, 3.0 * s2 + 3.0 * s2 / 4.0, TOL, "paper");

    let trace = trace_episode(&model, &Chromosome::uniform(0), &start);
    assert_eq!(trace.len(), 2);
    assert_close(trace[0].distance, d1, TOL, "d_1");
    assert!(!trace[0].captured);
    assert_close(trace[0].score, s1, TOL, "score after step 1");

    let literal = Model::new(&Config {
        fitness: FitnessVariant::Literal,
        ..cfg
    });
    let outcome = run_episode(&literal, &Chromosome::uniform(0), &start);
    // max(2·s_1 = 798.5, 3.75·s_2 = 1519.7).
    assert_close(outcome.score, 3.75 * s2, TOL, "literal");
}

#[test]
fn an_episode_without_capture_runs_all_100_steps() {
    // An all-Rotate-Right predator never leaves (100, 150); the prey 100 away in open
    // ground (nearest reading 100 ≥ 40) waits. d_t = 100 for t = 1..100.
    let model = Model::new(&Config::default());
    let start = Start {
        predator: pose(100.0, 150.0, 0.0),
        prey: pose(200.0, 150.0, 0.0),
    };
    let spinner = Chromosome::uniform(4);
    let trace = trace_episode(&model, &spinner, &start);
    assert_eq!(trace.len(), 100);
    assert_eq!(trace.last().map(|r| r.t), Some(100));
    assert!(trace.iter().all(|r| r.prey_action == 1 && !r.captured));
    let outcome = run_episode(&model, &spinner, &start);
    assert_eq!(outcome.captured_at, None);
    assert_close(outcome.score, D_MAX - 100.0, TOL, "paper");
    let literal = Model::new(&Config {
        fitness: FitnessVariant::Literal,
        ..Config::default()
    });
    let outcome = run_episode(&literal, &spinner, &start);
    assert_close(outcome.score, 2.0 * (D_MAX - 100.0), TOL, "literal: 2·s_1");
}

#[test]
fn fitness_is_the_mean_over_the_starts() {
    // The capture at step 1 (6·s) and a predator driving away from a waiting prey:
    // facing −x from (100, 150) it reaches (94, 150.1) at step 1, d_1 = √(156² + 0.1²),
    // and only gets farther until the left wall stops it, so its score is s_1.
    let model = Model::new(&Config::default());
    let away = Start {
        predator: pose(100.0, 150.0, 180.0),
        prey: pose(250.0, 150.0, 0.0),
    };
    let all_forwards = Chromosome::uniform(0);
    let s_away = D_MAX - (156.0f64 * 156.0 + 0.01).sqrt();
    let outcome = run_episode(&model, &all_forwards, &away);
    assert_eq!(outcome.captured_at, None);
    assert_close(outcome.score, s_away, TOL, "driving away");

    let s_capture = 6.0 * (D_MAX - (16.62f64 * 16.62 + 1.01 * 1.01).sqrt());
    let e = evaluate(&model, &all_forwards, &[pinned_prey(), away]);
    assert_close(e.fitness, (s_capture + s_away) / 2.0, TOL, "mean");
    assert_eq!(e.episodes, 2);
    assert_eq!(e.captures, 1);
    assert_eq!(e.capture_steps, 1);
    assert_eq!(e.capture_rate(), 0.5);
    assert_eq!(e.mean_steps_to_capture(), Some(1.0));
    let score = e.score();
    assert_eq!(
        (score.fitness, score.captures, score.episodes),
        (e.fitness, 1, 2)
    );
    assert_eq!(
        (score.capture_rate, score.mean_steps_to_capture),
        (0.5, Some(1.0))
    );
    let e = evaluate(&model, &all_forwards, &[away]);
    assert_eq!(e.mean_steps_to_capture(), None);
    assert_eq!(e.capture_rate(), 0.0);
    assert_eq!(e.score().mean_steps_to_capture, None);
}
