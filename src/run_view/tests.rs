//! The run view answers the same for a live run and for its exported file, and names
//! the pair a replay shows by the rule the co-evolution evaluates by.

use super::*;
use crate::cga::side::Side;
use crate::world::episode::PreyController;

fn small() -> Config {
    Config {
        population: 8,
        generations: 4,
        starts_per_generation: 2,
        steps: 20,
        fixed_positions: 3,
        fixed_interval: 2,
        trials: 2,
        ..Config::default()
    }
}

#[test]
fn a_live_run_and_its_opened_file_report_the_same_records() {
    let mut live = RunView::live(Experiment::new(small(), 7).unwrap());
    let s = live.status();
    assert_eq!(
        (s.latest_generation, s.best, s.trials_started),
        (None, None, 1)
    );
    assert!(!s.done && !s.loaded && !s.has_progress && s.progress == 0.0);
    assert_eq!((s.mode, s.trial_number, s.work_done), ("predator", 1, 0.0));
    assert_eq!(s.against, None, "only a prey run has a fixed predator");
    let e = live.experiment_mut().unwrap();
    while !e.is_done() {
        e.step_generation();
    }
    let s = live.status();
    assert!(s.done && s.has_progress && s.work_done == s.work_total);
    assert_eq!((s.latest_trial, s.latest_generation), (Some(1), Some(4)));
    let last = live.record(1, 4).unwrap();
    assert_eq!(s.best, Some(last.stats.best));

    let mut opened = RunView::loaded(RunFile::parse(&live.export().to_json()).unwrap());
    let o = opened.status();
    assert!(o.loaded && o.done && !o.has_progress);
    assert_eq!(
        RunStatus {
            loaded: false,
            has_progress: true,
            ..o
        },
        s
    );
    assert_eq!(opened.record(1, 4).unwrap(), last);
    assert_eq!(opened.summary(&[], false), live.summary(&[], false));
    assert_eq!(
        opened.experiment_mut().unwrap_err(),
        RunViewError::NotEvaluated
    );
    assert_eq!(
        opened.state_json().unwrap_err().to_string(),
        "A run opened from a file cannot be continued, so it is not saved."
    );
    assert!(opened.trial_state().is_none() && opened.trial_spec().is_err());
}

#[test]
fn the_paper_generations_are_offered_first_for_replay() {
    let config = Config {
        generations: 140,
        population: 4,
        starts_per_generation: 1,
        steps: 5,
        fixed_positions: 1,
        fixed_interval: 50,
        trials: 1,
        ..Config::default()
    };
    let mut run = RunView::live(Experiment::new(config, 1).unwrap());
    let e = run.experiment_mut().unwrap();
    while !e.is_done() {
        e.step_generation();
    }
    let order = run.replay_generations(0);
    assert_eq!(order.len(), 141);
    assert_eq!(order[..4], [1, 50, 130, 0]);
    assert_eq!(order[4..6], [2, 3]);
    assert!(run.replay_generations(1).is_empty());
}

/// In a co-evolution's generation in progress, the prey a replay shows is the champion
/// the predators of that generation are evaluated against: the previous generation's.
#[test]
fn a_coevolution_replays_each_predator_against_the_prey_it_faced() {
    let mut run = RunView::live(Experiment::with_setup(small(), 3, Setup::Coevolution).unwrap());
    assert_eq!(
        run.prey_of(0, 0).unwrap_err().to_string(),
        "The prey of trial 1 have not been evaluated yet."
    );
    for _ in 0..3 {
        run.experiment_mut().unwrap().step_generation();
    }
    let faced = match run.experiment_mut().unwrap().next_batch(1).unwrap().side {
        Side::Predator {
            against: PreyController::Evolved(c),
        } => c,
        other => panic!("predators first, against a prey champion: {other:?}"),
    };
    assert_eq!(run.prey_of(0, 3).unwrap(), Some(faced));
    assert_eq!(
        run.prey_of(0, 2).unwrap(),
        Some(run.record_of(Role::Prey, 0, 2).unwrap().best_chromosome)
    );
    assert_eq!(
        run.predator_of(0, 2).unwrap(),
        run.record_of(Role::Predator, 0, 2).unwrap().best_chromosome
    );
    assert_eq!(
        run.predator_of(0, 3).unwrap_err().to_string(),
        "Generation 3 of trial 1 has not been evaluated yet."
    );
    assert_eq!(run.status().mode, "coevolve");
    assert!(run.status().prey_best.is_some());
}

#[test]
fn a_prey_run_replays_its_fixed_predator_and_names_what_it_lacks() {
    let predator = Chromosome::uniform(0);
    let mut run =
        RunView::live(Experiment::with_setup(small(), 2, Setup::prey_against(predator)).unwrap());
    run.experiment_mut().unwrap().step_generation();
    assert_eq!(run.status().against, Some(predator.to_string()));
    assert_eq!(run.predator_of(0, 0), Ok(predator));
    let best = run.record(0, 0).unwrap().best_chromosome;
    assert_eq!(run.prey_of(0, 0), Ok(Some(best)));
    assert_eq!(
        run.record_of(Role::Predator, 0, 0).unwrap_err().to_string(),
        "This run evolves no predator."
    );
    assert_eq!(
        run.record(1, 0).unwrap_err().to_string(),
        "Trial 2 has not started yet (1 so far)."
    );
    assert_eq!(
        run.trial_starts(2).unwrap_err().to_string(),
        "Trial 3 does not exist: this run has 2."
    );
    assert!(run.trial_starts(0).unwrap().is_some());
    assert_eq!(run.trial_starts(1), Ok(None));
    assert_eq!(run.status().mode, "prey");
    assert_eq!(run.history_len_of(Role::Predator, 0), 0);
    assert_eq!(run.history_len(0), 1);
}

/// A time budget changes how far a call gets, never the results: a clock that moves 1 ms
/// a reading stops each call after the budget, the limit of generations stops it
/// sooner, and no clock (0) allows one individual; an opened file never advances.
#[test]
fn advancing_within_a_budget_stops_on_time_and_keeps_the_results() {
    let mut stepped = RunView::live(Experiment::new(small(), 9).unwrap());
    while !stepped.is_done() {
        stepped.experiment_mut().unwrap().step_generation();
    }
    let mut paced = RunView::live(Experiment::new(small(), 9).unwrap());
    let ms = std::cell::Cell::new(1.0);
    let clock = || {
        ms.set(ms.get() + 1.0);
        ms.get()
    };
    let population = small().population as f64;
    let mut calls = 0;
    while !paced.is_done() {
        let before = ms.get();
        let g = paced.advance_within(3.0, 10, clock);
        calls += 1;
        // Three individuals a call at most (a reading each), so a generation is never whole in one.
        assert!(ms.get() - before <= 4.0 && g <= 1, "call {calls}: {g}");
    }
    assert!(f64::from(calls) >= population, "{calls} calls");
    assert_eq!(paced.fingerprint(), stepped.fingerprint());
    let mut once = RunView::live(Experiment::new(small(), 9).unwrap());
    assert_eq!(once.advance_within(1e9, 1, || 0.0), 0);
    assert!(once.progress() > 0.0, "one individual was evaluated");
    let mut fast = RunView::live(Experiment::new(small(), 9).unwrap());
    assert_eq!(
        fast.advance_within(1e9, 2, clock),
        2,
        "stopped by the limit"
    );
    let mut opened = RunView::loaded(RunFile::parse(&stepped.export().to_json()).unwrap());
    assert_eq!(opened.advance_within(1e9, 5, clock), 0);
}

#[test]
fn a_trial_evolved_elsewhere_counts_the_work_of_its_generations() {
    let mut run = RunView::live(Experiment::new(small(), 7).unwrap());
    let c = small();
    // Generation 0 runs own starts and the fixed positions; generation 1 own starts only.
    let g0 = (c.population * (c.starts_per_generation + c.fixed_positions)) as u64;
    let g1 = (c.population * c.starts_per_generation) as u64;
    assert_eq!(run.trial_work(0, false), 0);
    assert_eq!(run.trial_work(1, false), g0);
    assert_eq!(run.trial_work(2, false), g0 + g1);
    let whole = run.trial_work(0, true);
    assert_eq!(whole, run.trial_work(c.generations + 1, false));
    // A whole trial is the run's work over its trials.
    while !run.is_done() {
        run.experiment_mut().unwrap().step_generation();
    }
    let work = run.work();
    assert_eq!(work.done, work.total);
    assert_eq!(work.total, whole as f64 * f64::from(c.trials));
}
