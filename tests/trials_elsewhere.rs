//! Trials run elsewhere (`Experiment::new_trial`, `Experiment::complete_trial`, what
//! `cga --threads` uses): handed back in trial order, they give the experiment run in
//! place, bit for bit; an unfinished trial, or one that is not the trial in progress,
//! is refused and changes nothing.

use predator_cga::{Config, Experiment};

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
