//! A run file's digest is no seal: anyone can recompute it. So an opened file's records
//! must also agree with themselves and with what the run evolves (issue 20): a file whose
//! records were changed and whose digests were then recomputed ("re-signed") is refused
//! when its statistics contradict each other, its rates are no count of episodes, its
//! fitness is more than its side can score, the two histories of a co-evolution are
//! swapped, or its setup contradicts its records. Real runs of every setup open.
#![cfg(not(target_arch = "wasm32"))]

use predator_cga::cga::coevolution::Setup;
use predator_cga::formats::records_digest::records_digest;
use predator_cga::formats::run_file::prey_records_digest;
use predator_cga::formats::RunFile;
use predator_cga::{Chromosome, Experiment};

mod common;

const PREDATOR: &str = "0520303055404121303002537201435356071646716505675500016031240200";

fn whole_run(setup: Setup) -> RunFile {
    let mut exp = Experiment::with_setup(common::small(), 42, setup).expect("valid");
    while !exp.is_done() {
        exp.step_generation();
    }
    RunFile::of(&exp)
}

fn prey_run() -> Setup {
    Setup::prey_against(Chromosome::parse(PREDATOR).unwrap())
}

/// The digests recomputed after a change, as someone forging a file would.
fn resigned(mut f: RunFile) -> RunFile {
    for t in &mut f.trials {
        t.records_digest = records_digest(&f.config, t.seed, &t.fingerprint, &t.history);
        if t.prey_records_digest.is_some() {
            t.prey_records_digest = Some(prey_records_digest(
                &f.config,
                t.seed,
                &t.fingerprint,
                &t.prey_history,
            ));
        }
    }
    f
}

fn refused(f: RunFile) -> String {
    RunFile::parse(&resigned(f).to_json())
        .expect_err("refused")
        .to_string()
}

#[test]
fn real_runs_of_every_setup_open() {
    for setup in [Setup::default(), prey_run(), Setup::Coevolution] {
        let f = whole_run(setup);
        assert_eq!(RunFile::parse(&f.to_json()).expect("opens"), f);
        // Re-signing alone changes nothing.
        assert_eq!(RunFile::parse(&resigned(f.clone()).to_json()).unwrap(), f);
    }
}

#[test]
fn statistics_that_contradict_each_other_are_refused() {
    let mut f = whole_run(Setup::default());
    let s = &mut f.trials[0].history[3].stats;
    s.best = 313.0;
    s.mean = 0.0;
    let e = refused(f);
    assert!(
        e.contains("the mean fitness 0 is below the best, 313"),
        "{e}"
    );

    let mut f = whole_run(Setup::default());
    let s = &mut f.trials[1].history[2].stats;
    s.best = 2545.5;
    s.best_capture_rate = 0.0;
    let e = refused(f);
    assert!(
        e.contains("trial 2")
            && e.contains("more than a predator can score with a capture rate of 0"),
        "{e}"
    );

    let mut f = whole_run(Setup::default());
    let s = &mut f.trials[0].history[1].stats;
    (s.capture_rate, s.mean_steps_to_capture) = (0.5, Some(10.0)); // 24 of 16 × 3 episodes
    s.best_capture_rate = 0.5; // of 3 starts: 0, 1/3, 2/3 or 1
    let e = refused(f);
    assert!(
        e.contains("no count of captures over its 3 episodes"),
        "{e}"
    );
}

#[test]
fn a_co_evolution_with_its_histories_swapped_is_refused() {
    let mut f = whole_run(Setup::Coevolution);
    for t in &mut f.trials {
        std::mem::swap(&mut t.history, &mut t.prey_history);
    }
    let e = refused(f);
    assert!(
        e.contains("more than a") || e.contains("less than a prey"),
        "{e}"
    );
}

#[test]
fn a_setup_that_contradicts_the_records_is_refused() {
    let mut f = whole_run(prey_run());
    f.setup = Setup::default();
    let e = refused(f);
    assert!(e.contains("records a fixed_best"), "{e}");

    let mut f = whole_run(Setup::default());
    f.setup = prey_run();
    let e = refused(f);
    assert!(e.contains("without its fixed_best"), "{e}");
}
