//! A saved run is untrusted (docs/model.md section 8): a state no run could be in is
//! refused with the reason when it is restored, rather than resumed into a run that
//! never moves, never ends or draws numbers no run has. Each case edits one field of
//! a genuine saved state (as `serde_json::Value`, the way a hand edit or a damaged
//! save would) and is refused, while the genuine state still restores.
//!
//! - the generator: a state it cannot be in (even; 0 and 2^127 make it constant);
//! - the phase against the rest: a trial in progress that says it is done, a fixed
//!   evaluation where none is due, a history that does not fit the generation;
//! - the numbers: every statistic and every result still to be used within what a
//!   run can give (a mean of 1.75e308 once froze Figure 5);
//! - the starts: the fixed positions are the seed's, headings are unit vectors.

use predator_cga::cga::experiment::ExperimentState;
use predator_cga::cga::random::GeneratorState;
use predator_cga::cga::trial::TrialState;
use predator_cga::{Experiment, Trial};
use serde_json::Value;

mod common;
use common::small;

const SEED: u64 = 5;

/// A state of `small()` saved after `episodes` episodes of evaluation in place.
fn saved_trial(episodes: u64) -> Value {
    let mut t = Trial::new(small(), SEED).unwrap();
    let mut done = 0;
    while done < episodes {
        done += t.advance(episodes - done).episodes;
    }
    serde_json::to_value(t.state()).unwrap()
}

fn restore_trial(v: Value) -> Result<Trial, String> {
    let state: TrialState = serde_json::from_value(v).map_err(|e| format!("parse: {e}"))?;
    Trial::from_state(state).map_err(|e| format!("restore: {e}"))
}

/// Trial 1 finished, trial 2 inside generation 1's selection.
fn saved_experiment() -> Value {
    let mut e = Experiment::new(small(), SEED).unwrap();
    e.advance(6 * 48 + 2 * 80 + 128 + 20);
    assert_eq!(e.finished().len(), 1);
    serde_json::to_value(e.state()).unwrap()
}

fn restore_experiment(v: Value) -> Result<Experiment, String> {
    let state: ExperimentState = serde_json::from_value(v).map_err(|e| format!("parse: {e}"))?;
    Experiment::from_state(state).map_err(|e| format!("restore: {e}"))
}

#[track_caller]
fn refused_trial(v: Value, words: &str) {
    let e = restore_trial(v).expect_err(words);
    assert!(e.contains(words), "expected {words:?} in: {e}");
}

#[track_caller]
fn refused_experiment(v: Value, words: &str) {
    let e = restore_experiment(v).expect_err(words);
    assert!(e.contains(words), "expected {words:?} in: {e}");
}

#[test]
fn genuine_states_restore_at_every_point() {
    // Inside selection, inside the fixed evaluation (generation 0: 48 + 80), at the
    // boundary, done.
    for episodes in [0, 20, 48, 48 + 30, 128, 128 + 48 + 10, 448] {
        restore_trial(saved_trial(episodes)).unwrap_or_else(|e| panic!("{episodes}: {e}"));
    }
    let mut done = Trial::new(small(), SEED).unwrap();
    done.run(|_| {});
    restore_trial(serde_json::to_value(done.state()).unwrap()).expect("a finished trial");
    restore_experiment(saved_experiment()).expect("the experiment");
}

#[test]
fn a_generator_state_it_cannot_be_in_is_refused() {
    let two_127 = (1u128 << 127).to_string();
    for rng in ["0", "2", two_127.as_str()] {
        let mut v = saved_trial(20);
        v["rng"] = Value::from(rng);
        refused_trial(v, "even");
        let mut v = saved_experiment();
        v["current"]["rng"] = Value::from(rng);
        refused_experiment(v, "even");
    }
    // An odd state is one the generator can be in.
    let mut v = saved_trial(20);
    v["rng"] = Value::from("12345");
    restore_trial(v).expect("an odd state");
    assert!(serde_json::from_str::<GeneratorState>("\"1\"").is_ok());
}

#[test]
fn a_trial_in_progress_that_says_it_is_done_is_refused() {
    let mut v = saved_experiment();
    v["current"]["phase"] = Value::from("Done");
    refused_experiment(v.clone(), "says it is done");
    // Even when every other field of the trial agrees that it is done.
    let mut done = Trial::new(small(), SEED + 1).unwrap();
    done.run(|_| {});
    v["current"] = serde_json::to_value(done.state()).unwrap();
    refused_experiment(v, "says it is done");
    // A trial alone that says it is done must have every generation.
    let mut v = saved_trial(20);
    v["phase"] = Value::from("Done");
    refused_trial(v, "says it is done");
}

#[test]
fn a_phase_the_history_contradicts_is_refused() {
    // In selection of generation 0 with a record of generation 0 already made.
    let mut v = saved_trial(48 + 30);
    v["phase"] = Value::from("Selection");
    refused_trial(v, "should be recorded");
    // In the fixed evaluation of generation 1, where none is due (every 5th of 5).
    let mut v = saved_trial(128 + 20);
    v["phase"] = Value::from("Fixed");
    refused_trial(v, "not due");
    // A generation counter the history does not reach.
    let mut v = saved_trial(128 + 20);
    v["generation"] = Value::from(3);
    refused_trial(v, "should be recorded");
    // A record removed.
    let mut v = saved_trial(128 + 48 + 10);
    v["history"].as_array_mut().unwrap().pop();
    refused_trial(v, "should be recorded");
    // The record of the generation whose fixed evaluation runs already has its result.
    let mut v = saved_trial(48 + 30);
    v["history"][0]["fixed"] = v["history"][0]["stats"].clone();
    refused_trial(v, "not what its results give");
    // Its statistics edited.
    let mut v = saved_trial(48 + 30);
    v["history"][0]["stats"]["best_index"] = Value::from(3);
    refused_trial(v, "not what its results give");
    // A cursor at the end of the population (a phase is closed as soon as it is).
    let mut v = saved_trial(20);
    v["cursor"] = Value::from(16);
    refused_trial(v, "generation counter");
}

#[test]
fn numbers_no_run_can_give_are_refused() {
    // A recorded mean of 1.75e308: Figure 5 would never return.
    let mut v = saved_trial(128 + 20);
    v["history"][0]["stats"]["mean"] = Value::from(1.75e308);
    refused_trial(v, "mean fitness");
    let mut v = saved_trial(128 + 20);
    v["history"][0]["fixed"]["mean"] = Value::from(1.75e308);
    refused_trial(v, "mean fitness");
    let mut v = saved_trial(128 + 20);
    v["history"][0]["stats"]["capture_rate"] = Value::from(1.5);
    refused_trial(v, "capture rate");
    let mut v = saved_trial(128 + 20);
    v["history"][0]["stats"]["mean_steps_to_capture"] = Value::from(100_000.0);
    refused_trial(v, "");
    // A result already evaluated, which the roulette wheel would spin on.
    let mut v = saved_trial(20);
    v["selection"][1]["fitness"] = Value::from(-1e300);
    refused_trial(v, "fitness");
    let mut v = saved_trial(20);
    v["selection"][1]["captures"] = Value::from(4);
    refused_trial(v, "captures");
    // The same in a finished trial of an experiment.
    let mut v = saved_experiment();
    v["finished"][0]["history"][5]["fixed"]["mean"] = Value::from(1.75e308);
    refused_experiment(v, "finished trial 1");
    let mut v = saved_experiment();
    v["finished"][0]["history"].as_array_mut().unwrap().pop();
    refused_experiment(v, "finished trial 1");
    let mut v = saved_experiment();
    v["finished"][0]["fingerprint"] = Value::from("\u{1b}[31mred");
    refused_experiment(v, "16 hex digits");
}

#[test]
fn starts_no_run_draws_are_refused() {
    // A fixed position moved, still inside the arena.
    let mut v = saved_trial(20);
    let x = v["fixed_starts"][2]["predator"]["position"]["x"]
        .as_f64()
        .unwrap();
    v["fixed_starts"][2]["predator"]["position"]["x"] =
        Value::from(x + 0.5_f64.copysign(150.0 - x));
    refused_trial(v, "not the ones seed 5 draws");
    // A heading that is not a unit vector.
    let mut v = saved_trial(20);
    v["starts"][0]["prey"]["heading"]["x"] = Value::from(1e300);
    refused_trial(v, "start position");
}
