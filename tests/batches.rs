//! Evaluation handed out in batches (what the page does with its Web Worker): an
//! experiment whose every individual is evaluated by a separate `BatchEvaluator`, in
//! batches of any size, mixed with evaluation in place, ends with the same
//! fingerprint and history as one stepped in place. Results for a batch other than the
//! one due, or results that no evaluation could give, are refused and change nothing.

use predator_cga::cga::batch::{BatchEvaluator, BatchKey};
use predator_cga::cga::evaluation::Evaluation;
use predator_cga::{Config, Experiment};

mod common;
use common::small;

const SEED: u64 = 11;

fn stepped(config: &Config) -> Experiment {
    let mut e = Experiment::new(config.clone(), SEED).unwrap();
    while !e.is_done() {
        e.step_generation();
    }
    e
}

/// Evaluates the next batch of at most `max` individuals elsewhere and hands it back;
/// returns the key and the generations completed.
fn one_batch(e: &mut Experiment, worker: &mut BatchEvaluator, max: usize) -> (BatchKey, u32) {
    let batch = e.next_batch(max).expect("a batch is due");
    let key = batch.key;
    let results = worker
        .evaluate(key.fixed, batch.individuals, batch.starts)
        .to_vec();
    let p = e
        .complete_batch(&key, &results)
        .expect("the results are due");
    (key, p.generations)
}

#[test]
fn batches_of_any_size_give_the_same_run_as_stepping_in_place() {
    let config = small();
    let expected = stepped(&config);
    for max in [1, 3, 7, 16, 1000] {
        let mut e = Experiment::new(config.clone(), SEED).unwrap();
        let mut worker = BatchEvaluator::new(&config).unwrap();
        let (mut generations, mut fixed_batches) = (0, 0);
        while !e.is_done() {
            let (key, done) = one_batch(&mut e, &mut worker, max);
            assert!(key.len <= max && key.len >= 1, "{key:?}");
            fixed_batches += u32::from(key.fixed);
            generations += done;
        }
        assert_eq!(
            generations,
            2 * 6,
            "batches of {max}: every generation completes once"
        );
        assert!(
            fixed_batches >= 4,
            "the fixed evaluations go out in batches too"
        );
        assert_eq!(e.fingerprint(), expected.fingerprint(), "batches of {max}");
        assert_eq!(e.finished(), expected.finished(), "batches of {max}");
        assert!(e.next_batch(max).is_none(), "nothing is due once done");
    }
}

#[test]
fn batches_and_evaluation_in_place_mix() {
    let config = small();
    let expected = stepped(&config);
    let mut e = Experiment::new(config.clone(), SEED).unwrap();
    let mut worker = BatchEvaluator::new(&config).unwrap();
    let mut turn = 0;
    while !e.is_done() {
        if turn % 3 == 0 {
            e.advance(20);
        } else {
            one_batch(&mut e, &mut worker, 5);
        }
        turn += 1;
    }
    assert_eq!(e.fingerprint(), expected.fingerprint());
}

#[test]
fn results_for_another_batch_are_refused_and_change_nothing() {
    let config = small();
    let mut e = Experiment::new(config.clone(), SEED).unwrap();
    let mut worker = BatchEvaluator::new(&config).unwrap();
    let batch = e.next_batch(4).unwrap();
    let key = batch.key;
    assert_eq!(
        (key.trial, key.generation, key.fixed, key.first, key.len),
        (0, 0, false, 0, 4)
    );
    let results = worker
        .evaluate(key.fixed, batch.individuals, batch.starts)
        .to_vec();
    let before = e.fingerprint();
    let wrong = [
        BatchKey { first: 4, ..key },
        BatchKey {
            generation: 1,
            ..key
        },
        BatchKey { trial: 1, ..key },
        BatchKey { fixed: true, ..key },
        BatchKey { len: 3, ..key },
    ];
    for k in wrong {
        let err = e.complete_batch(&k, &results).unwrap_err();
        assert!(err.to_string().contains("not the ones due"), "{k:?}: {err}");
    }
    let mut impossible = results.clone();
    impossible[0].episodes += 1;
    assert!(e.complete_batch(&key, &impossible).is_err());
    impossible = results.clone();
    impossible[1].fitness = f64::NAN;
    assert!(e.complete_batch(&key, &impossible).is_err());
    impossible = results.clone();
    impossible[2] = Evaluation {
        captures: 9,
        ..impossible[2]
    };
    assert!(e.complete_batch(&key, &impossible).is_err());
    assert_eq!(e.fingerprint(), before, "refused results change nothing");
    assert_eq!(e.current().unwrap().generation_progress(), 0.0);

    // The right results are still taken, and the same ones a second time are not.
    e.complete_batch(&key, &results).unwrap();
    assert!(e.complete_batch(&key, &results).is_err());
    assert_eq!(e.next_batch(100).unwrap().key.first, 4);
}

#[test]
fn the_worker_memo_follows_the_starts_it_is_given() {
    // One worker serving two experiments in turn (different seeds, so different starts)
    // still gives each the results of a fresh evaluation.
    let config = small();
    let mut worker = BatchEvaluator::new(&config).unwrap();
    let mut a = Experiment::new(config.clone(), SEED).unwrap();
    let mut b = Experiment::new(config.clone(), SEED + 100).unwrap();
    while !a.is_done() || !b.is_done() {
        if !a.is_done() {
            one_batch(&mut a, &mut worker, 6);
        }
        if !b.is_done() {
            one_batch(&mut b, &mut worker, 6);
        }
    }
    assert_eq!(a.fingerprint(), stepped(&config).fingerprint());
    let mut reference = Experiment::new(config.clone(), SEED + 100).unwrap();
    while !reference.is_done() {
        reference.step_generation();
    }
    assert_eq!(b.fingerprint(), reference.fingerprint());
}

#[test]
fn a_worker_refuses_an_invalid_configuration() {
    let bad = Config {
        population: 0,
        ..small()
    };
    assert!(BatchEvaluator::new(&bad).is_err());
}
