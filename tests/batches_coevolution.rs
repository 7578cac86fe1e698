//! Batches beyond the paper (docs/model.md section 10): a prey experiment and a
//! co-evolution evaluated wholly by a separate `BatchEvaluator`, in batches of any
//! size and mixed with evaluation in place, end with the same fingerprint and records
//! as stepped in place. Each batch's key names its population's role and the batch
//! carries the side (the opponent) it is evaluated on; results for the other
//! population are refused.

use predator_cga::cga::batch::{BatchEvaluator, BatchKey};
use predator_cga::cga::coevolution::Setup;
use predator_cga::cga::side::{Role, Side};
use predator_cga::world::episode::PreyController;
use predator_cga::{Chromosome, Experiment};

mod common;
use common::{small, FIGURE_4};

const SEED: u64 = 13;

fn setups() -> [Setup; 2] {
    [
        Setup::prey_against(Chromosome::parse(FIGURE_4).unwrap()),
        Setup::Coevolution,
    ]
}

fn stepped(setup: Setup) -> Experiment {
    let mut e = Experiment::with_setup(small(), SEED, setup).unwrap();
    while !e.is_done() {
        e.step_generation();
    }
    e
}

/// Evaluates the next batch of at most `max` individuals elsewhere and hands it back.
fn one_batch(e: &mut Experiment, worker: &mut BatchEvaluator, max: usize) -> BatchKey {
    let batch = e.next_batch(max).expect("a batch is due");
    let key = batch.key;
    assert_eq!(key.role, batch.side.role());
    let results = worker.evaluate_batch(&batch).to_vec();
    e.complete_batch(&key, &results)
        .expect("the results are due");
    key
}

#[test]
fn batches_of_any_size_give_the_same_run_as_stepping_in_place() {
    for setup in setups() {
        let expected = stepped(setup);
        for max in [1, 5, 16, 1000] {
            let mut e = Experiment::with_setup(small(), SEED, setup).unwrap();
            let mut worker = BatchEvaluator::new(&small()).unwrap();
            let mut roles = Vec::new();
            while !e.is_done() {
                let key = one_batch(&mut e, &mut worker, max);
                if roles.last() != Some(&key.role) {
                    roles.push(key.role);
                }
            }
            let what = format!("{setup:?}, batches of {max}");
            assert_eq!(e.fingerprint(), expected.fingerprint(), "{what}");
            assert_eq!(e.finished(), expected.finished(), "{what}");
            match setup {
                // Predators and prey take turns, phase by phase.
                Setup::Coevolution => assert!(roles.len() > 20, "{what}: {roles:?}"),
                Setup::One(_) => assert_eq!(roles, [Role::Prey], "{what}"),
            }
        }
    }
}

#[test]
fn batches_and_evaluation_in_place_mix() {
    for setup in setups() {
        let expected = stepped(setup);
        let mut e = Experiment::with_setup(small(), SEED, setup).unwrap();
        let mut worker = BatchEvaluator::new(&small()).unwrap();
        let mut turn = 0;
        while !e.is_done() {
            if turn % 3 == 0 {
                e.advance(20);
            } else {
                one_batch(&mut e, &mut worker, 7);
            }
            turn += 1;
        }
        assert_eq!(e.fingerprint(), expected.fingerprint(), "{setup:?}");
    }
}

#[test]
fn a_coevolutions_batches_say_whose_they_are_and_whom_they_face() {
    let mut e = Experiment::with_setup(small(), SEED, Setup::Coevolution).unwrap();
    let mut worker = BatchEvaluator::new(&small()).unwrap();
    let first = e.next_batch(100).unwrap();
    assert_eq!(first.key.role, Role::Predator);
    assert_eq!(
        first.side,
        Side::Predator {
            against: PreyController::Rule
        },
        "generation 0's predators face the rule prey"
    );
    let predators = one_batch(&mut e, &mut worker, 100);
    assert_eq!((predators.role, predators.len), (Role::Predator, 16));
    let champion = e.current().unwrap().history()[0].best_chromosome;
    let batch = e.next_batch(100).unwrap();
    assert_eq!(batch.key.role, Role::Prey);
    assert_eq!(batch.side, Side::Prey { against: champion });
    // The prey's results handed back as the predators' are refused, and change nothing.
    let key = batch.key;
    let results = worker.evaluate_batch(&batch).to_vec();
    let before = e.fingerprint();
    let wrong = BatchKey {
        role: Role::Predator,
        ..key
    };
    let err = e.complete_batch(&wrong, &results).unwrap_err();
    assert!(err.to_string().contains("prey population"), "{err}");
    assert_eq!(e.fingerprint(), before);
    e.complete_batch(&key, &results).unwrap();
}

#[test]
fn a_key_without_a_role_reads_as_the_predators() {
    // Keys saved or sent before populations had roles are the paper's predators.
    let key: BatchKey =
        serde_json::from_str(r#"{"trial":0,"generation":3,"fixed":false,"first":0,"len":4}"#)
            .unwrap();
    assert_eq!(key.role, Role::Predator);
}
