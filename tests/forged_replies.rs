//! A worker's reply is untrusted: one that does not match the batch handed out exactly
//! (more or fewer results, another batch, results no evaluation of it could give) is
//! refused as a whole and changes nothing, even when it carries the right batch key.
//! The page's worker replies through `Run::complete_batch`, which builds the key's
//! length from the reply itself, so the count is checked against the batch that
//! `next_batch` handed out, not against the reply.

use predator_cga::cga::batch::{BatchEvaluator, BatchKey};
use predator_cga::cga::evaluation::Evaluation;
use predator_cga::Experiment;

mod common;
use common::small;

const SEED: u64 = 11;

/// An experiment with a batch of 5 handed out, the honest results for it, and a worker.
fn handed_out() -> (Experiment, BatchKey, Vec<Evaluation>, BatchEvaluator) {
    let config = small();
    let mut e = Experiment::new(config.clone(), SEED).unwrap();
    let mut worker = BatchEvaluator::new(&config).unwrap();
    let batch = e.next_batch(5).expect("a batch");
    let key = batch.key;
    assert_eq!((key.first, key.len), (0, 5));
    let results = worker
        .evaluate(key.fixed, batch.individuals, batch.starts)
        .to_vec();
    (e, key, results, worker)
}

/// Asserts that `reply` (as the page would send it: the key of the batch, the length
/// of the reply) is refused and leaves `e` as it was.
#[track_caller]
fn refused(e: &mut Experiment, key: &BatchKey, reply: &[Evaluation], what: &str) -> String {
    let before = (e.fingerprint(), e.current().unwrap().generation_progress());
    let sent = BatchKey {
        len: reply.len(),
        ..*key
    };
    let err = e.complete_batch(&sent, reply).expect_err(what).to_string();
    assert!(err.contains("not the ones due"), "{what}: {err}");
    let after = (e.fingerprint(), e.current().unwrap().generation_progress());
    assert_eq!(after, before, "{what}: a refused reply changes nothing");
    err
}

#[test]
fn a_reply_with_more_or_fewer_results_than_the_batch_is_refused() {
    let (mut e, key, results, mut worker) = handed_out();
    // 20 results for a batch of 5: the first 20 individuals, honestly evaluated.
    let twenty = worker
        .evaluate(
            key.fixed,
            &e.current().unwrap().population()[..16],
            e.current().unwrap().starts(),
        )
        .to_vec();
    let err = refused(&mut e, &key, &twenty, "16 for 5");
    assert!(err.contains("individuals 0..5"), "{err}");
    refused(&mut e, &key, &results[..3], "3 for 5");
    refused(&mut e, &key, &results[..1], "1 for 5");
    // The batch's own results are still taken afterwards.
    e.complete_batch(&key, &results).expect("the batch due");
    assert_eq!(e.next_batch(100).unwrap().key.first, 5);
}

#[test]
fn a_reply_with_impossible_numbers_is_refused_as_a_whole() {
    let (mut e, key, results, _) = handed_out();
    let forged = |f: &dyn Fn(&mut Evaluation)| {
        let mut r = results.clone();
        f(&mut r[2]);
        r
    };
    let cases: [(&str, Vec<Evaluation>); 8] = [
        ("fitness -1e300", forged(&|r| r.fitness = -1e300)),
        ("fitness 1.75e308", forged(&|r| r.fitness = 1.75e308)),
        ("fitness past 6·D_max", forged(&|r| r.fitness = 2546.0)),
        ("fitness NaN", forged(&|r| r.fitness = f64::NAN)),
        ("more captures than episodes", forged(&|r| r.captures = 4)),
        (
            "capture steps past the steps",
            forged(&|r| {
                r.captures = 1;
                r.capture_steps = 101;
            }),
        ),
        (
            "a capture in 0 steps",
            forged(&|r| {
                r.captures = 2;
                r.capture_steps = 1;
            }),
        ),
        ("episodes of another batch", forged(&|r| r.episodes = 10)),
    ];
    for (what, reply) in &cases {
        let err = refused(&mut e, &key, reply, what);
        assert!(err.contains("individual 2"), "{what}: {err}");
    }
    e.complete_batch(&key, &results).expect("the batch due");
}

#[test]
fn a_reply_to_no_batch_or_an_earlier_one_is_refused() {
    let config = small();
    let mut e = Experiment::new(config.clone(), SEED).unwrap();
    let mut worker = BatchEvaluator::new(&config).unwrap();
    let (key, results) = {
        let b = e.next_batch(4).unwrap();
        let r = worker
            .evaluate(b.key.fixed, b.individuals, b.starts)
            .to_vec();
        (b.key, r)
    };
    // Asked again for more: the newer batch is the one due.
    let bigger = e.next_batch(8).unwrap().key;
    assert_eq!(bigger.len, 8);
    refused(&mut e, &key, &results, "the earlier batch of 4");
    // Evaluated in place meanwhile: nothing handed out is due any more.
    e.next_batch(4);
    e.advance(1);
    let err = e.complete_batch(&key, &results).unwrap_err().to_string();
    assert!(err.contains("not the ones due"), "{err}");
}
