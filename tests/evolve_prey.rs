//! Evolving the prey against a fixed predator (docs/model.md section 10): the same
//! CGA as the paper's, its individuals prey scored by `prey_score` against that
//! predator. One seed fixes the run and its fingerprint, another predator or seed
//! gives another; every record is what evaluating its champion against the predator
//! gives; a run saved as JSON anywhere (inside selection, inside a fixed evaluation,
//! between trials) resumes to the same fingerprint; one small pinned run has a golden
//! fingerprint (also checked in WebAssembly, tests/web.rs).

use predator_cga::cga::coevolution::Setup;
use predator_cga::cga::evaluation::evaluate_as;
use predator_cga::cga::experiment::ExperimentState;
use predator_cga::cga::fingerprint::hex;
use predator_cga::cga::side::{Role, Side};
use predator_cga::cga::trial::TrialState;
use predator_cga::{Chromosome, Config, Experiment, Trial};

mod common;
use common::{small, FIGURE_4};

/// The golden fingerprint of `pinned()`; tests/web.rs holds the same value.
const GOLDEN_PREY: &str = "cacc44284553621c";

fn predator() -> Chromosome {
    Chromosome::parse(FIGURE_4).unwrap()
}

fn setup() -> Setup {
    Setup::prey_against(predator())
}

fn finish(mut e: Experiment) -> Experiment {
    while !e.is_done() {
        e.advance(37);
    }
    e
}

fn pinned() -> Experiment {
    finish(Experiment::with_setup(small(), 3, setup()).unwrap())
}

#[test]
fn a_seed_fixes_the_run_and_its_fingerprint() {
    let a = pinned();
    let b = pinned();
    assert_eq!(a.fingerprint(), b.fingerprint());
    assert_eq!(a.finished(), b.finished());
    assert_eq!(hex(a.fingerprint()), GOLDEN_PREY, "the pinned prey run");
    let other_seed = finish(Experiment::with_setup(small(), 4, setup()).unwrap());
    assert_ne!(other_seed.fingerprint(), a.fingerprint());
    let other_predator = Setup::prey_against(Chromosome::uniform(0));
    let other = finish(Experiment::with_setup(small(), 3, other_predator).unwrap());
    assert_ne!(other.fingerprint(), a.fingerprint());
    // The paper's experiment of the same seed draws the same starts, but is another run.
    let paper = finish(Experiment::new(small(), 3).unwrap());
    assert_ne!(paper.fingerprint(), a.fingerprint());
}

#[test]
fn records_are_the_prey_champions_against_the_predator() {
    let mut t = Trial::with_setup(small(), 9, setup()).unwrap();
    assert_eq!(t.setup().roles(), &[Role::Prey]);
    assert!(t.history_of(Role::Predator).is_none());
    let side = Side::Prey {
        against: predator(),
    };
    while !t.is_done() {
        let starts = t.starts().to_vec();
        t.step_generation();
        let r = t.history().last().unwrap();
        let e = evaluate_as(t.model(), &side, &r.best_chromosome, &starts);
        assert_eq!(
            e.fitness.to_bits(),
            r.stats.best.to_bits(),
            "generation {}",
            r.generation
        );
        assert_eq!(e.capture_rate(), r.stats.best_capture_rate);
        match (&r.fixed, &r.fixed_best) {
            (Some(f), Some(best)) => {
                let e = evaluate_as(t.model(), &side, best, t.fixed_starts());
                assert_eq!(e.fitness.to_bits(), f.best.to_bits());
                assert_eq!(1.0 - e.capture_rate(), f.best_escape_rate());
            }
            (None, None) => {}
            _ => panic!("a fixed evaluation records its best: {r:?}"),
        }
    }
    // A prey's fitness is a distance: at most D_MAX, and above the capture distance
    // for a prey that always escapes.
    assert!(t.history().iter().all(|r| r.stats.best <= 424.27));
}

fn resumed(e: &Experiment) -> Experiment {
    let json = serde_json::to_string(&e.state()).unwrap();
    assert!(
        json.contains("\"setup\""),
        "a prey run says what it evolves"
    );
    let state: ExperimentState = serde_json::from_str(&json).unwrap();
    let back = Experiment::from_state(state).unwrap();
    assert_eq!(serde_json::to_string(&back.state()).unwrap(), json);
    back
}

#[test]
fn a_run_saved_anywhere_resumes_to_the_same_fingerprint() {
    let reference = pinned();
    // 16 × 3 selection episodes, then 16 × 5 fixed: budgets that stop inside each
    // phase and between trials.
    for budget in [20, 60, 130, 447, 470, 1000] {
        let mut e = Experiment::with_setup(small(), 3, setup()).unwrap();
        let mut done = 0;
        while done < budget && !e.is_done() {
            done += e.advance(budget - done).episodes;
        }
        let back = finish(resumed(&e));
        assert_eq!(
            back.fingerprint(),
            reference.fingerprint(),
            "saved after {budget}"
        );
        assert_eq!(back.finished(), reference.finished());
    }
    // A trial's own state, too.
    let mut t = Trial::with_setup(small(), 3, setup()).unwrap();
    t.advance(100);
    let json = serde_json::to_string(t.state()).unwrap();
    let mut back = Trial::from_state(serde_json::from_str::<TrialState>(&json).unwrap()).unwrap();
    t.run(|_| {});
    back.run(|_| {});
    assert_eq!(back.fingerprint(), t.fingerprint());
}

#[test]
fn a_saved_run_of_another_setup_is_refused() {
    let e = Experiment::with_setup(small(), 3, setup()).unwrap();
    let mut state = e.state();
    state.setup = Setup::default();
    let err = Experiment::from_state(state).unwrap_err();
    assert!(err.to_string().contains("evolves"), "{err}");
    // Prey of a population that does not fit the configuration are refused too.
    let config = Config {
        population: 8,
        ..small()
    };
    let mut state = e.state();
    state.config = config.clone();
    if let Some(t) = state.current.as_mut() {
        t.config = config;
    }
    assert!(Experiment::from_state(state).is_err());
}
