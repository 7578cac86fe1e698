//! Saving and resuming a run (docs/model.md section 8, "Randomness and
//! reproducibility"): a trial's or an experiment's state, serialised to JSON at any
//! point (inside the selection phase, inside the fixed evaluation, at a generation or
//! trial boundary) and restored, runs to the same fingerprint and history as an
//! uninterrupted run. A tampered state is refused with an error, never a panic.
//!
//! Each scenario runs twice: through JSON, and through a clone of the state (the resume
//! logic alone). The JSON runs need serde_json's `float_roundtrip` (see Cargo.toml):
//! without it a parsed f64 can differ from the saved one in its last bit, and the
//! resumed run diverges.

use predator_cga::cga::experiment::ExperimentState;
use predator_cga::cga::trial::TrialState;
use predator_cga::{Experiment, Trial};
use serde_json::Value;

mod common;
use common::small;

const SEED: u64 = 5;

/// Episodes to the end of generation k of `small()`: generation 0 is 48 + 80, 1..=4 are
/// 48 each, 5 is 48 + 80.
const BOUNDARY: [u64; 7] = [0, 128, 176, 224, 272, 320, 448];

/// How a state travels between save and restore.
#[derive(Clone, Copy, Debug)]
enum Via {
    /// `serde_json::to_string` then `from_str`: what a saved file or a browser does.
    Json,
    /// A clone of the state: the resume logic without the serialisation.
    Clone,
}

fn finish_trial(mut t: Trial) -> Trial {
    while !t.is_done() {
        t.advance(50);
    }
    t
}

fn finish_experiment(mut e: Experiment) -> Experiment {
    while !e.is_done() {
        e.advance(50);
    }
    e
}

/// Runs `t` on by exactly `episodes` (the budget lands on whole individuals here).
fn advance_exactly(t: &mut Trial, episodes: u64) {
    let mut done = 0;
    while done < episodes {
        done += t.advance(episodes - done).episodes;
    }
    assert_eq!(done, episodes, "the budget is met exactly");
}

fn save_trial(t: &Trial) -> String {
    serde_json::to_string(t.state()).expect("a trial state serialises")
}

fn load_trial(json: &str) -> Trial {
    let state: TrialState = serde_json::from_str(json).expect("a saved state parses");
    Trial::from_state(state).expect("a saved state restores")
}

fn save_experiment(e: &Experiment) -> String {
    serde_json::to_string(&e.state()).expect("an experiment state serialises")
}

fn load_experiment(json: &str) -> Experiment {
    let state: ExperimentState = serde_json::from_str(json).expect("a saved state parses");
    Experiment::from_state(state).expect("a saved state restores")
}

fn resume_trial(t: &Trial, via: Via) -> Trial {
    match via {
        Via::Json => {
            let json = save_trial(t);
            let restored = load_trial(&json);
            assert_eq!(
                save_trial(&restored),
                json,
                "the restored state saves as the saved one"
            );
            restored
        }
        Via::Clone => Trial::from_state(t.state().clone()).expect("a state restores"),
    }
}

fn resume_experiment(e: &Experiment, via: Via) -> Experiment {
    match via {
        Via::Json => {
            let json = save_experiment(e);
            let restored = load_experiment(&json);
            assert_eq!(
                save_experiment(&restored),
                json,
                "the restored state saves as the saved one"
            );
            restored
        }
        Via::Clone => Experiment::from_state(e.state()).expect("a state restores"),
    }
}

/// Restores `t`, runs both to the end and compares them with the uninterrupted
/// reference.
#[track_caller]
fn assert_trial_resumes(t: Trial, via: Via, reference: &Trial, what: &str) {
    let restored = resume_trial(&t, via);
    assert_eq!(restored.generation(), t.generation(), "{what}");
    assert_eq!(
        restored.generation_progress(),
        t.generation_progress(),
        "{what}"
    );
    assert_eq!(
        restored.fingerprint(),
        t.fingerprint(),
        "{what}: before running"
    );
    let restored = finish_trial(restored);
    let original = finish_trial(t);
    for (name, run) in [("restored", &restored), ("original", &original)] {
        assert_eq!(
            run.fingerprint(),
            reference.fingerprint(),
            "{what}: {name} fingerprint"
        );
        assert_eq!(run.history(), reference.history(), "{what}: {name} history");
        assert_eq!(
            run.population(),
            reference.population(),
            "{what}: {name} population"
        );
    }
}

fn reference_trial() -> Trial {
    finish_trial(Trial::new(small(), SEED).unwrap())
}

fn inside_the_selection_phase(via: Via) {
    let reference = reference_trial();
    let mut t = Trial::new(small(), SEED).unwrap();
    // 7 episodes of 3 per individual: 2 individuals, then 1 more (at least one).
    let p = t.advance(7);
    assert_eq!((p.episodes, p.generations), (9, 0));
    assert!(t.history().is_empty());
    // 3 of 16 individuals × 3 starts, of 16 × (3 + 5) episodes in generation 0.
    assert_eq!(t.generation_progress(), 9.0 / 128.0);
    assert_trial_resumes(t, via, &reference, "generation 0, selection");

    // Inside the selection of a later generation (no fixed evaluation at 2).
    let mut t = Trial::new(small(), SEED).unwrap();
    advance_exactly(&mut t, BOUNDARY[2] + 21);
    assert_eq!(t.generation(), 2);
    assert_eq!(t.history().len(), 2);
    assert_eq!(t.generation_progress(), 21.0 / 48.0);
    assert_trial_resumes(t, via, &reference, "generation 2, selection");
}

fn inside_the_fixed_evaluation(via: Via) {
    let reference = reference_trial();
    let mut t = Trial::new(small(), SEED).unwrap();
    // Selection of generation 0 is 48 episodes; then 2 individuals × 5 fixed positions.
    assert_eq!(t.advance(48).episodes, 48);
    assert_eq!(t.history().len(), 1, "selection recorded generation 0");
    assert!(t.history()[0].fixed.is_none());
    assert_eq!(t.advance(10).episodes, 10);
    assert_eq!(t.generation(), 0);
    assert_eq!(t.generation_progress(), 58.0 / 128.0);
    assert!(
        t.history()[0].fixed.is_none(),
        "the fixed evaluation is unfinished"
    );
    assert_trial_resumes(t, via, &reference, "generation 0, fixed evaluation");

    // Inside the last generation's fixed evaluation.
    let mut t = Trial::new(small(), SEED).unwrap();
    advance_exactly(&mut t, BOUNDARY[5] + 48 + 25);
    assert_eq!(t.generation(), 5);
    assert!(!t.is_done());
    assert_eq!(t.history().len(), 6);
    assert!(t.history()[5].fixed.is_none());
    assert_trial_resumes(t, via, &reference, "generation 5, fixed evaluation");
}

fn at_generation_boundaries(via: Via) {
    let reference = reference_trial();
    for (k, &episodes) in BOUNDARY.iter().enumerate() {
        let mut t = Trial::new(small(), SEED).unwrap();
        advance_exactly(&mut t, episodes);
        assert_eq!(t.history().len(), k);
        assert_eq!(t.is_done(), k == 6);
        if k < 6 {
            assert_eq!(t.generation(), k as u32);
            assert_eq!(t.generation_progress(), 0.0);
        }
        assert_trial_resumes(t, via, &reference, &format!("after {k} generations"));
    }
}

fn after_many_saves(via: Via) {
    let reference = reference_trial();
    let mut t = Trial::new(small(), SEED).unwrap();
    let mut saves = 0;
    while !t.is_done() {
        t.advance(37);
        t = resume_trial(&t, via);
        saves += 1;
    }
    assert!(saves > 10);
    assert_eq!(t.fingerprint(), reference.fingerprint());
    assert_eq!(t.history(), reference.history());
}

fn an_experiment_anywhere(via: Via) {
    let reference = finish_experiment(Experiment::new(small(), SEED).unwrap());
    assert_eq!(reference.finished().len(), 2);
    // Inside trial 0's selection, at a generation boundary of trial 0, exactly at the
    // start of trial 1, inside trial 1's fixed evaluation, and at the end.
    let one = BOUNDARY[6];
    let points: [(u64, &str); 5] = [
        (9, "inside trial 0"),
        (BOUNDARY[2], "generation boundary in trial 0"),
        (one, "start of trial 1"),
        (one + 48 + 30, "trial 1, fixed evaluation"),
        (2 * one, "done"),
    ];
    for (episodes, what) in points {
        let mut e = Experiment::new(small(), SEED).unwrap();
        let mut done = 0;
        while done < episodes {
            done += e.advance(episodes - done).episodes;
        }
        assert_eq!(done, episodes, "{what}: the budget is met exactly");
        match what {
            "start of trial 1" => {
                assert_eq!(e.trial_index(), 1);
                assert_eq!(e.current().map(|t| t.generation_progress()), Some(0.0));
            }
            "done" => assert!(e.is_done()),
            _ => assert!(!e.is_done()),
        }
        let restored = resume_experiment(&e, via);
        assert_eq!(
            restored.fingerprint(),
            e.fingerprint(),
            "{what}: before running"
        );
        for (name, run) in [
            ("restored", finish_experiment(restored)),
            ("original", finish_experiment(e)),
        ] {
            assert_eq!(run.fingerprint(), reference.fingerprint(), "{what}: {name}");
            assert_eq!(run.finished(), reference.finished(), "{what}: {name}");
        }
    }
}

#[test]
fn json_keeps_every_f64_bit_for_bit() {
    // The narrowest form of the contract: every start position survives JSON exactly.
    let t = Trial::new(small(), SEED).unwrap();
    let back: TrialState = serde_json::from_str(&save_trial(&t)).unwrap();
    let restored = Trial::from_state(back).unwrap();
    for (a, b) in t.fixed_starts().iter().zip(restored.fixed_starts()) {
        assert_eq!(a, b);
    }
    assert_eq!(restored.starts(), t.starts());
}

#[test]
fn json_a_trial_resumes_inside_the_selection_phase() {
    inside_the_selection_phase(Via::Json);
}

#[test]
fn json_a_trial_resumes_inside_the_fixed_evaluation() {
    inside_the_fixed_evaluation(Via::Json);
}

#[test]
fn json_a_trial_resumes_at_generation_boundaries() {
    at_generation_boundaries(Via::Json);
}

#[test]
fn json_a_trial_resumes_after_many_saves() {
    after_many_saves(Via::Json);
}

#[test]
fn json_an_experiment_resumes_anywhere() {
    an_experiment_anywhere(Via::Json);
}

#[test]
fn cloned_a_trial_resumes_inside_the_selection_phase() {
    inside_the_selection_phase(Via::Clone);
}

#[test]
fn cloned_a_trial_resumes_inside_the_fixed_evaluation() {
    inside_the_fixed_evaluation(Via::Clone);
}

#[test]
fn cloned_a_trial_resumes_at_generation_boundaries() {
    at_generation_boundaries(Via::Clone);
}

#[test]
fn cloned_a_trial_resumes_after_many_saves() {
    after_many_saves(Via::Clone);
}

#[test]
fn cloned_an_experiment_resumes_anywhere() {
    an_experiment_anywhere(Via::Clone);
}

/// A run saved by the code before trial.rs held its two evaluations as a pair (commit
/// d34c1e2): `small()`, seed 5, inside trial 1's fixed evaluation of generation 5
/// (320 + 48 + 25 episodes), and the fingerprint that run reaches uninterrupted.
const SAVED_BEFORE_THE_SPLIT: &str = include_str!("fixtures/saved-run-before-the-split.json");
const SAVED_BEFORE_THE_SPLIT_FINGERPRINT: u64 = 0x0e04_e694_3449_4776;

#[test]
fn a_run_saved_by_earlier_code_resumes_to_the_same_fingerprint() {
    let state: ExperimentState = serde_json::from_str(SAVED_BEFORE_THE_SPLIT).unwrap();
    let e = finish_experiment(Experiment::from_state(state).unwrap());
    assert_eq!(e.fingerprint(), SAVED_BEFORE_THE_SPLIT_FINGERPRINT);
    // And the same run from the start gets there too, saving as it does today.
    let fresh = finish_experiment(Experiment::new(small(), SEED).unwrap());
    assert_eq!(fresh.fingerprint(), SAVED_BEFORE_THE_SPLIT_FINGERPRINT);
    // Saved again, the state has the same form: the same JSON text as before.
    let mut e = Experiment::new(small(), SEED).unwrap();
    let mut done = 0;
    while done < 320 + 48 + 25 {
        done += e.advance(320 + 48 + 25 - done).episodes;
    }
    assert_eq!(
        serde_json::to_string(&e.state()).unwrap(),
        SAVED_BEFORE_THE_SPLIT
    );
}

// --- tampered states ---
//
// States are edited as `serde_json::Value`. The generator's 128-bit state is saved as a
// decimal string, so it passes through a `Value` (which has no u128) unchanged.

fn editable(json: &str) -> Value {
    serde_json::from_str(json).unwrap()
}

fn saved_trial_value() -> Value {
    let mut t = Trial::new(small(), SEED).unwrap();
    t.advance(100);
    editable(&save_trial(&t))
}

fn restore_trial(v: Value) -> Result<Trial, String> {
    let state: TrialState = serde_json::from_value(v).map_err(|e| format!("parse: {e}"))?;
    Trial::from_state(state).map_err(|e| format!("restore: {e}"))
}

fn restore_experiment(v: Value) -> Result<Experiment, String> {
    let state: ExperimentState = serde_json::from_value(v).map_err(|e| format!("parse: {e}"))?;
    Experiment::from_state(state).map_err(|e| format!("restore: {e}"))
}

#[test]
fn the_untampered_state_restores() {
    assert!(restore_trial(saved_trial_value()).is_ok());
}

#[test]
fn a_changed_population_length_is_refused() {
    let mut v = saved_trial_value();
    v["population"].as_array_mut().unwrap().pop();
    let e = restore_trial(v).expect_err("refused");
    assert!(e.contains("population"), "{e}");
    // One too many.
    let mut v = saved_trial_value();
    let first = v["population"][0].clone();
    v["population"].as_array_mut().unwrap().push(first);
    assert!(restore_trial(v).is_err());
    // The configuration says 17 while 16 are stored.
    let mut v = saved_trial_value();
    v["config"]["population"] = Value::from(17);
    assert!(restore_trial(v).is_err());
    // A shortened evaluation buffer.
    let mut v = saved_trial_value();
    v["selection"].as_array_mut().unwrap().pop();
    assert!(restore_trial(v).is_err());
}

#[test]
fn a_chromosome_with_a_9_is_refused() {
    let mut v = saved_trial_value();
    let text = v["population"][3].as_str().unwrap().to_string();
    assert_eq!(text.len(), 64);
    v["population"][3] = Value::from(format!("{}9{}", &text[..10], &text[11..]));
    let e = restore_trial(v).expect_err("refused");
    assert!(e.contains("'9'") && e.contains("11"), "{e}");
    // The same in a recorded best individual.
    let mut v = saved_trial_value();
    let text = v["history"][0]["best_chromosome"]
        .as_str()
        .unwrap()
        .to_string();
    v["history"][0]["best_chromosome"] = Value::from(format!("9{}", &text[1..]));
    assert!(restore_trial(v).is_err());
    // A chromosome one digit short.
    let mut v = saved_trial_value();
    v["population"][0] = Value::from("0".repeat(63));
    assert!(restore_trial(v).is_err());
}

#[test]
fn other_inconsistent_trial_states_are_refused() {
    // An invalid configuration.
    let mut v = saved_trial_value();
    v["config"]["mutation_rate"] = Value::from(2.0);
    assert!(restore_trial(v).is_err());
    // A cursor past the population.
    let mut v = saved_trial_value();
    v["cursor"] = Value::from(17);
    assert!(restore_trial(v).is_err());
    // A generation past the last.
    let mut v = saved_trial_value();
    v["generation"] = Value::from(6);
    assert!(restore_trial(v).is_err());
    // A start position outside the arena.
    let mut v = saved_trial_value();
    v["starts"][0]["prey"]["position"]["x"] = Value::from(-5.0);
    let e = restore_trial(v).expect_err("refused");
    assert!(e.contains("start"), "{e}");
    // Missing starts.
    let mut v = saved_trial_value();
    v["fixed_starts"].as_array_mut().unwrap().pop();
    assert!(restore_trial(v).is_err());
    // Not a phase.
    let mut v = saved_trial_value();
    v["phase"] = Value::from("Breeding");
    assert!(restore_trial(v).is_err());
    // Not JSON at all.
    assert!(serde_json::from_str::<TrialState>("{\"config\": ").is_err());
}

fn saved_experiment_value() -> Value {
    let mut e = Experiment::new(small(), SEED).unwrap();
    e.advance(6 * 48 + 2 * 80 + 20);
    assert_eq!(e.finished().len(), 1);
    editable(&save_experiment(&e))
}

#[test]
fn tampered_experiment_states_are_refused() {
    assert!(restore_experiment(saved_experiment_value()).is_ok());
    // The current trial's population shortened.
    let mut v = saved_experiment_value();
    v["current"]["population"].as_array_mut().unwrap().pop();
    assert!(restore_experiment(v).is_err());
    // A '9' in a finished trial's record.
    let mut v = saved_experiment_value();
    let text = v["finished"][0]["history"][2]["best_chromosome"]
        .as_str()
        .unwrap()
        .to_string();
    v["finished"][0]["history"][2]["best_chromosome"] = Value::from(format!("{}9", &text[..63]));
    let e = restore_experiment(v).expect_err("refused");
    assert!(e.contains("'9'"), "{e}");
    // The current trial's configuration differs from the run's.
    let mut v = saved_experiment_value();
    v["current"]["config"]["prey_hazard"] = Value::from(41.0);
    assert!(restore_experiment(v).is_err());
    // More finished trials than configured.
    let mut v = saved_experiment_value();
    let record = v["finished"][0].clone();
    let list = v["finished"].as_array_mut().unwrap();
    list.push(record.clone());
    list.push(record);
    assert!(restore_experiment(v).is_err());
}

#[test]
fn inconsistent_experiment_progress_is_refused() {
    // Saved with trial 0 finished and trial 1 (seed 6) in progress, of 2 trials.
    // Two finished trials and one still running: three trials of a two-trial run.
    let mut v = saved_experiment_value();
    let record = v["finished"][0].clone();
    v["finished"].as_array_mut().unwrap().push(record);
    assert!(
        restore_experiment(v).is_err(),
        "2 finished + 1 current of 2"
    );
    // No trial running although only one of two has finished: it would read as done.
    let mut v = saved_experiment_value();
    v["current"] = Value::Null;
    assert!(
        restore_experiment(v).is_err(),
        "1 finished, none current, of 2"
    );
    // The running trial's seed is not seed + 1.
    let mut v = saved_experiment_value();
    v["current"]["seed"] = Value::from(999);
    assert!(restore_experiment(v).is_err(), "current trial seed 999");
}
