//! The traced step (replays, `cga replay`, the page's arena) and the fast step (the
//! evaluation, with its calm-prey and frozen-episode shortcuts) run the same episode,
//! against the rule prey and an evolved one, and a recording's frames are that trace.

use predator_cga::cga::operators::random_chromosome;
use predator_cga::cga::random::trial_rng;
use predator_cga::world::episode::replay::{state_visits, Recording};
use predator_cga::world::episode::{
    run_episode, run_match, trace_episode, trace_match, EvolvedPrey, PreyController, RulePrey,
    Simulation, Start,
};
use predator_cga::world::movement::WAIT;
use predator_cga::{Chromosome, Config, Model};

/// The traced step (replays, `cga replay`) and the fast step (evaluation, with its
/// calm-prey and frozen-episode shortcuts) are the same episode.
#[test]
fn traces_and_fast_runs_agree() {
    let model = Model::new(&Config::default());
    let mut rng = trial_rng(11);
    for _ in 0..300 {
        let c = random_chromosome(&mut rng);
        let start = model.draw_start(&mut rng);
        let fast = run_episode(&model, &c, &start);
        let trace = trace_episode(&model, &c, &start);
        let last = trace.last().expect("at least one step");
        assert_eq!(fast.score.to_bits(), last.score.to_bits());
        assert_eq!(fast.captured_at, last.captured.then_some(last.t));
        let mut sim = Simulation::new(&model, &start);
        for r in &trace {
            let (a, b) = sim.advance(&model, &c);
            assert_eq!((a, b), (r.predator_action, r.prey_action));
            assert_eq!((sim.predator, sim.prey), (r.predator, r.prey));
        }
    }
}

/// Against an evolved prey too, traces and fast runs are the same episode; the
/// enum controller gives the same bits as the generic policies; a prey that always
/// Waits never moves; and the closest distance is the smallest traced one.
#[test]
fn evolved_prey_episodes_agree_and_record_their_states() {
    let model = Model::new(&Config::default());
    let mut rng = trial_rng(12);
    let waits = Chromosome::uniform(WAIT);
    for _ in 0..200 {
        let predator = random_chromosome(&mut rng);
        let program = random_chromosome(&mut rng);
        let start = model.draw_start(&mut rng);
        let (fast, visits) = run_match(&model, &predator, EvolvedPrey(program), &start);
        let (same, same_visits) =
            run_match(&model, &predator, PreyController::Evolved(program), &start);
        assert_eq!(fast, same);
        assert_eq!(visits, same_visits);
        let trace = trace_match(&model, &predator, EvolvedPrey(program), &start);
        let last = trace.last().expect("at least one step");
        assert_eq!(fast.score.to_bits(), last.score.to_bits());
        let closest = trace
            .iter()
            .map(|r| r.distance)
            .fold(f64::INFINITY, f64::min);
        assert_eq!(fast.closest.to_bits(), closest.to_bits());
        let traced: u64 = trace.iter().fold(0, |v, r| v | 1 << r.prey_state);
        assert_eq!(
            visits.prey & !traced,
            0,
            "every visited prey state was traced"
        );
        assert!(trace
            .iter()
            .all(|r| r.prey_action == program.action(r.prey_state)));
        let rule = run_match(&model, &predator, RulePrey, &start);
        assert_eq!(
            rule,
            run_match(&model, &predator, PreyController::Rule, &start)
        );
        assert_eq!(rule.1.prey, 0, "the rule prey has no states");
        let still = trace_match(&model, &predator, EvolvedPrey(waits), &start);
        assert!(still.iter().all(|r| r.prey == start.prey));
    }
}

/// A recording is the trace frame by frame: its steps are `trace_match`'s, frame t's
/// poses are those after step t, each frame's action is the program's for its state,
/// the last frame says what each robot would do next, and its visits are the states
/// `state_visits` counts over that one start.
#[test]
fn a_recording_is_the_trace_frame_by_frame() {
    let model = Model::new(&Config::default());
    let mut rng = trial_rng(13);
    for _ in 0..100 {
        let predator = random_chromosome(&mut rng);
        let program = random_chromosome(&mut rng);
        let start = model.draw_start(&mut rng);
        for prey in [PreyController::Rule, PreyController::Evolved(program)] {
            let rec = Recording::new(&model, &predator, prey, &start);
            let trace = trace_match(&model, &predator, prey, &start);
            assert_eq!(rec.steps, trace);
            assert_eq!(rec.frames() as usize, trace.len() + 1);
            assert_eq!(rec.poses(0), (start.predator, start.prey));
            for (t, r) in trace.iter().enumerate() {
                let f = rec.frame(t as u32);
                assert_eq!(usize::from(f.state), r.percept.state());
                assert_eq!(f.action, r.predator_action);
                assert_eq!(f.prey_action, r.prey_action);
                assert_eq!(usize::from(f.prey_state), r.prey_state);
                assert_eq!(rec.poses(t as u32 + 1), (r.predator, r.prey));
                // The page's view of the frame after this step: its score, distance, poses.
                let v = rec.view(t as u32 + 1);
                assert_eq!(v.score, r.score);
                assert_eq!(v.distance, r.predator.position.distance(r.prey.position));
                let after = Start {
                    predator: r.predator,
                    prey: r.prey,
                };
                assert_eq!(v.poses, after.to_degrees());
                assert_eq!(v.last, t + 1 == trace.len());
                let next = rec.frame(t as u32 + 1);
                assert_eq!((v.state, v.action), (next.state, next.action));
                assert_eq!(
                    (v.prey_state, v.prey_action),
                    (next.prey_state, next.prey_action)
                );
            }
            let first = rec.view(0);
            assert_eq!((first.score, first.last), (0.0, trace.is_empty()));
            assert_eq!(first.poses, start.to_degrees());
            let last = rec.frame(rec.frames() - 1);
            let (p, q) = rec.poses(rec.frames() - 1);
            let state = model.predator_state(&p, &q);
            assert_eq!(usize::from(last.state), state);
            assert_eq!(last.action, predator.action(state));
            assert!(
                rec.is_last(rec.frames() + 5),
                "a frame past the end is the last"
            );
            assert_eq!(rec.trail(rec.frames()).count(), trace.len() + 1);
            assert_eq!(
                rec.shows_capture(rec.frames() - 1),
                trace.last().is_some_and(|r| r.captured)
            );
            let visits = state_visits(&model, &predator, prey, &[start], false);
            assert_eq!(rec.visits(), &visits);
            let prey_visits = state_visits(&model, &predator, prey, &[start], true);
            assert_eq!(rec.prey_visits(), &prey_visits);
            assert_eq!(visits.iter().sum::<u32>() as usize, trace.len());
        }
    }
}

/// The still recording is the start alone, whatever the episode length.
#[test]
fn a_still_recording_has_one_frame() {
    let model = Model::new(&Config::default());
    let start = model.draw_start(&mut trial_rng(3));
    let still = Recording::still(&model, &start);
    assert_eq!(still.frames(), 1);
    assert!(still.steps.is_empty());
    assert_eq!(still.poses(7), (start.predator, start.prey));
    assert_eq!(still.captured_at(), None);
}

/// A missing fixed start is refused with one sentence: none at all (to replay or to
/// evaluate on), or a number past the last.
#[test]
fn fixed_starts_are_looked_up_or_refused() {
    use predator_cga::world::episode::{fixed_start, fixed_to_evaluate};
    let model = Model::new(&Config::default());
    let mut rng = trial_rng(4);
    let fixed: Vec<_> = (0..3).map(|_| model.draw_start(&mut rng)).collect();
    assert_eq!(fixed_start(&fixed, 2), Ok(&fixed[1]));
    assert_eq!(
        fixed_start(&fixed, 0).unwrap_err().to_string(),
        "Start position 0 does not exist: choose 1 to 3."
    );
    assert_eq!(
        fixed_start(&fixed, 4).unwrap_err().to_string(),
        "Start position 4 does not exist: choose 1 to 3."
    );
    assert_eq!(
        fixed_start(&[], 1).unwrap_err().to_string(),
        "This run has no fixed start positions (fixed_positions is 0); choose a random start."
    );
    assert_eq!(fixed_to_evaluate(&fixed).map(<[_]>::len), Ok(3));
    assert_eq!(
        fixed_to_evaluate(&[]).unwrap_err().to_string(),
        "This run has no fixed start positions (fixed_positions is 0) to evaluate on."
    );
}
