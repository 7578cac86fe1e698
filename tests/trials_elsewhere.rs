//! Trials run elsewhere (`Experiment::new_trial`, `Experiment::complete_trial`, what
//! `cga --threads` uses): handed back in trial order, they give the experiment run in
//! place, bit for bit; an unfinished trial, or one that is not the trial in progress,
//! is refused and changes nothing. The same for a trial's state sent back as it goes
//! (`Experiment::adopt_trial`, what the page's workers send at full speed): adopted
//! generation by generation, or only now and then, the experiment is the one run in
//! place; a state of another trial, one that goes back, one whose records differ from
//! those already taken, or one that does not hold together is refused and changes
//! nothing.

use predator_cga::cga::trial::TrialState;
use predator_cga::{Config, Experiment, Trial};
use serde_json::Value;

fn small() -> Config {
    Config {
        trials: 3,
        generations: 3,
        population: 12,
        fixed_positions: 4,
        ..Config::default()
    }
}

#[test]
fn trials_run_elsewhere_give_the_same_experiment() {
    let mut here = Experiment::new(small(), 9).expect("valid");
    while !here.is_done() {
        here.step_generation();
    }
    let mut elsewhere = Experiment::new(small(), 9).expect("valid");
    // Run out of order, as threads finish them; handed back in order.
    let mut trials: Vec<_> = (0..3)
        .rev()
        .map(|k| {
            let mut t = elsewhere.new_trial(k).expect("a trial of the run");
            t.run(|_| {});
            t
        })
        .collect();
    trials.reverse();
    assert!(elsewhere.new_trial(3).is_none());
    for t in trials {
        elsewhere
            .complete_trial(t)
            .expect("the trial in progress, finished");
    }
    assert!(elsewhere.is_done());
    assert_eq!(elsewhere.fingerprint(), here.fingerprint());
    assert_eq!(elsewhere.finished(), here.finished());
}

#[test]
fn a_trial_that_is_not_due_is_refused() {
    let mut exp = Experiment::new(small(), 4).expect("valid");
    let before = exp.fingerprint();
    let unfinished = exp.new_trial(0).expect("trial 0");
    let e = exp.complete_trial(unfinished).expect_err("not finished");
    assert!(e.to_string().contains("not finished"), "{e}");
    let mut later = exp.new_trial(1).expect("trial 1");
    later.run(|_| {});
    let e = exp
        .complete_trial(later)
        .expect_err("not the trial in progress");
    assert!(e.to_string().contains("seed 5"), "{e}");
    assert_eq!(exp.fingerprint(), before);
    assert_eq!(exp.trial_index(), 0);
    let mut other = Experiment::new(small(), 40).expect("valid");
    let mut foreign = other.new_trial(0).expect("trial 0");
    foreign.run(|_| {});
    assert!(exp.complete_trial(foreign).is_err());
    while !other.is_done() {
        other.step_generation();
    }
    let mut extra = Experiment::new(small(), 40)
        .expect("valid")
        .new_trial(2)
        .expect("trial 2");
    extra.run(|_| {});
    assert!(
        other.complete_trial(extra).is_err(),
        "every trial has finished"
    );
}

/// The experiment of `small()` from `seed` run in place to its end.
fn run_here(seed: u64) -> Experiment {
    let mut here = Experiment::new(small(), seed).expect("valid");
    while !here.is_done() {
        here.step_generation();
    }
    here
}

/// A trial's state as a worker sends it, and read back as the page reads it.
fn sent(t: &Trial) -> TrialState {
    serde_json::from_str(&serde_json::to_string(t.state()).unwrap()).unwrap()
}

#[test]
fn trial_states_adopted_as_they_come_give_the_same_experiment() {
    let here = run_here(9);
    for every in [1u32, 2, 5] {
        let mut page = Experiment::new(small(), 9).expect("valid");
        // Every trial runs elsewhere (trial 1 from trial 0's state, half-way: a resume).
        let mut trials: Vec<Trial> = (0..3).map(|k| page.new_trial(k).unwrap()).collect();
        let mut adopted = 0;
        for (k, t) in trials.iter_mut().enumerate() {
            if k == 1 {
                t.step_generation();
                *t = page.resume_trial(1, sent(t)).expect("trial 1's own state");
            }
            let mut g = 0;
            while !t.is_done() {
                t.step_generation();
                g += 1;
                if g % every == 0 || t.is_done() {
                    adopted += page
                        .adopt_trial(sent(t))
                        .expect("the trial in progress, further");
                    assert_eq!(page.trial_index(), k as u32 + u32::from(t.is_done()));
                }
            }
        }
        assert!(page.is_done());
        assert_eq!(
            adopted,
            3 * (small().generations + 1),
            "every generation counted once"
        );
        assert_eq!(
            page.fingerprint(),
            here.fingerprint(),
            "adopted every {every}"
        );
        assert_eq!(page.finished(), here.finished());
    }
}

/// What a refusal must leave as it was: the fingerprint, the trial and its whole state.
fn snapshot(exp: &Experiment) -> (u64, u32, Option<String>) {
    let current = exp.state().current;
    (
        exp.fingerprint(),
        exp.trial_index(),
        current.map(|t| serde_json::to_string(&t).unwrap()),
    )
}

/// Asserts that `state` is refused by `exp` with a message containing `why`, changing nothing.
#[track_caller]
fn refused(exp: &mut Experiment, state: TrialState, why: &str) {
    let before = snapshot(exp);
    let e = exp.adopt_trial(state).expect_err(why).to_string();
    assert!(e.contains(why), "{why}: {e}");
    let after = snapshot(exp);
    assert_eq!(after, before, "{why}: a refused state changes nothing");
}

/// `state` with `edit` applied to its JSON.
fn forged(state: &TrialState, edit: impl FnOnce(&mut Value)) -> TrialState {
    let mut v = serde_json::to_value(state).unwrap();
    edit(&mut v);
    serde_json::from_value(v).expect("still a trial state")
}

#[test]
fn a_trial_state_that_is_not_the_trial_in_progress_run_further_is_refused() {
    let mut exp = Experiment::new(small(), 4).expect("valid");
    let mut t = exp.new_trial(0).unwrap();
    t.step_generation();
    t.step_generation();
    exp.adopt_trial(sent(&t)).expect("two generations further");
    // Another trial of the run, or another run's.
    let mut later = exp.new_trial(1).unwrap();
    later.step_generation();
    refused(&mut exp, sent(&later), "trial 1 has seed 4");
    let mut foreign = Experiment::new(small(), 40).unwrap().new_trial(0).unwrap();
    foreign.run(|_| {});
    refused(&mut exp, sent(&foreign), "seed 40");
    let other_config = Config {
        mutation_rate: 0.5,
        ..small()
    };
    let mut other = Experiment::new(other_config, 4)
        .unwrap()
        .new_trial(0)
        .unwrap();
    other.step_generation();
    refused(&mut exp, sent(&other), "configuration differs");
    // Going back: the state of one generation ago.
    let mut early = exp.new_trial(0).unwrap();
    early.step_generation();
    refused(&mut exp, sent(&early), "before generation 2");
    // Further along, with a record rewritten (a best fitness that was never reached).
    t.step_generation();
    let rewritten = forged(t.state(), |v| {
        v["history"][0]["stats"]["mean"] =
            Value::from(v["history"][0]["stats"]["mean"].as_f64().unwrap() + 0.5);
    });
    refused(&mut exp, rewritten, "records do not begin with");
    // A state that does not hold together: its fixed positions are not its seed's.
    let moved = forged(t.state(), |v| {
        let x = &mut v["fixed_starts"][0]["predator"]["position"]["x"];
        *x = Value::from(x.as_f64().unwrap() + 1.0);
    });
    let e = exp.adopt_trial(moved).expect_err("moved start");
    assert!(e.to_string().contains("start"), "{e}");
    // The honest state is still taken.
    assert_eq!(exp.adopt_trial(sent(&t)).expect("one further"), 1);
    // Once every trial has finished, nothing is.
    let mut done = run_here(4);
    let mut extra = done.new_trial(2).unwrap();
    extra.run(|_| {});
    assert!(
        done.adopt_trial(sent(&extra)).is_err(),
        "every trial has finished"
    );
}
