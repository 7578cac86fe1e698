//! Co-evolution (docs/model.md section 10): two populations from one trial generator,
//! drawn in the documented order; each generation the predators face the prey's
//! champion of the previous generation and the prey the predators' (in generation 0 the
//! rule prey, and the champion of those predators); one seed fixes the run and its
//! fingerprint (golden for one small pinned run, also checked in WebAssembly,
//! tests/web.rs); a run saved as JSON inside any phase resumes to the same fingerprint;
//! a saved state whose records do not hold together is refused.

use predator_cga::cga::coevolution::Setup;
use predator_cga::cga::evaluation::evaluate_as;
use predator_cga::cga::experiment::ExperimentState;
use predator_cga::cga::fingerprint::hex;
use predator_cga::cga::operators::random_chromosome;
use predator_cga::cga::random::trial_rng;
use predator_cga::cga::side::{Role, Side};
use predator_cga::cga::trial::TrialState;
use predator_cga::world::episode::PreyController;
use predator_cga::{Chromosome, Experiment, Start, Trial};

mod common;
use common::small;

/// The golden fingerprint of `pinned()`; tests/web.rs holds the same value.
const GOLDEN_COEVOLUTION: &str = "913a641afe183ac9";

fn finish(mut e: Experiment) -> Experiment {
    while !e.is_done() {
        e.advance(41);
    }
    e
}

fn pinned() -> Experiment {
    finish(Experiment::with_setup(small(), 3, Setup::Coevolution).unwrap())
}

#[test]
fn a_seed_fixes_the_run_and_its_fingerprint() {
    let a = pinned();
    assert_eq!(a.fingerprint(), pinned().fingerprint());
    assert_eq!(
        hex(a.fingerprint()),
        GOLDEN_COEVOLUTION,
        "the pinned co-evolution"
    );
    let t = &a.finished()[0];
    assert_eq!((t.history.len(), t.prey_history.len()), (6, 6));
    let b = finish(Experiment::with_setup(small(), 4, Setup::Coevolution).unwrap());
    assert_ne!(b.fingerprint(), a.fingerprint());
}

#[test]
fn draws_follow_the_documented_order() {
    let config = small();
    let t = Trial::with_setup(config.clone(), 8, Setup::Coevolution).unwrap();
    let m = t.model();
    let mut rng = trial_rng(8);
    let fixed: Vec<Start> = (0..config.fixed_positions)
        .map(|_| m.draw_start(&mut rng))
        .collect();
    let predators: Vec<Chromosome> = (0..config.population)
        .map(|_| random_chromosome(&mut rng))
        .collect();
    let prey: Vec<Chromosome> = (0..config.population)
        .map(|_| random_chromosome(&mut rng))
        .collect();
    let starts: Vec<Start> = (0..config.starts_per_generation)
        .map(|_| m.draw_start(&mut rng))
        .collect();
    assert_eq!(t.fixed_starts(), fixed);
    assert_eq!(t.population_of(Role::Predator), Some(&predators[..]));
    assert_eq!(t.population_of(Role::Prey), Some(&prey[..]));
    assert_eq!(t.starts(), starts);
    // The paper's trial of the same seed shares the fixed positions and generation 0.
    let paper = Trial::new(config, 8).unwrap();
    assert_eq!(paper.fixed_starts(), t.fixed_starts());
    assert_eq!(paper.population(), t.population());
}

#[test]
fn each_side_faces_the_other_sides_last_champion() {
    let mut t = Trial::with_setup(small(), 5, Setup::Coevolution).unwrap();
    while !t.is_done() {
        let starts = t.starts().to_vec();
        t.step_generation();
        let g = t.history().len() - 1;
        let predators = t.history_of(Role::Predator).unwrap();
        let prey = t.history_of(Role::Prey).unwrap();
        let (p, q) = (&predators[g], &prey[g]);
        assert_eq!((p.generation, q.generation), (g as u32, g as u32));
        let (against_prey, against_predator) = if g == 0 {
            (PreyController::Rule, p.best_chromosome)
        } else {
            let last = g - 1;
            (
                PreyController::Evolved(prey[last].best_chromosome),
                predators[last].best_chromosome,
            )
        };
        let m = t.model();
        let side = Side::Predator {
            against: against_prey,
        };
        let e = evaluate_as(m, &side, &p.best_chromosome, &starts);
        assert_eq!(
            e.fitness.to_bits(),
            p.stats.best.to_bits(),
            "predators, {g}"
        );
        let side = Side::Prey {
            against: against_predator,
        };
        let e = evaluate_as(m, &side, &q.best_chromosome, &starts);
        assert_eq!(e.fitness.to_bits(), q.stats.best.to_bits(), "prey, {g}");
        // The fixed evaluation faces the same opponent, and records its best.
        if let (Some(f), Some(best)) = (&q.fixed, &q.fixed_best) {
            let e = evaluate_as(m, &side, best, t.fixed_starts());
            assert_eq!(e.fitness.to_bits(), f.best.to_bits(), "prey fixed, {g}");
        }
        assert_eq!(p.fixed.is_some(), p.fixed_best.is_some());
    }
}

fn resume(e: &Experiment) -> Experiment {
    let json = serde_json::to_string(&e.state()).unwrap();
    let state: ExperimentState = serde_json::from_str(&json).unwrap();
    let back = Experiment::from_state(state).unwrap();
    assert_eq!(serde_json::to_string(&back.state()).unwrap(), json);
    back
}

#[test]
fn a_run_saved_in_any_phase_resumes_to_the_same_fingerprint() {
    let reference = pinned();
    // Per generation 16 × 3 episodes per population; generations 0 and 5 add 16 × 5
    // fixed episodes per population. These stop inside the predators' and the prey's
    // selection, inside each fixed evaluation, and inside the second trial.
    for budget in [20, 60, 100, 200, 300, 1000, 1290] {
        let mut e = Experiment::with_setup(small(), 3, Setup::Coevolution).unwrap();
        let mut done = 0;
        while done < budget && !e.is_done() {
            done += e.advance(budget - done).episodes;
        }
        let progress = e.current().map(Trial::generation_progress);
        let back = resume(&e);
        assert_eq!(back.current().map(Trial::generation_progress), progress);
        let back = finish(back);
        assert_eq!(
            back.fingerprint(),
            reference.fingerprint(),
            "saved after {budget}"
        );
        assert_eq!(
            back.finished(),
            reference.finished(),
            "saved after {budget}"
        );
    }
}

#[test]
fn generation_progress_counts_both_populations() {
    let mut t = Trial::with_setup(small(), 3, Setup::Coevolution).unwrap();
    // Generation 0: 2 populations × 16 × (3 + 5) episodes; the first 8 individuals of
    // the predators' selection are 24 of them.
    t.advance(24);
    assert_eq!(t.generation_progress(), 24.0 / 256.0);
    t.advance(24);
    assert_eq!(t.generation_progress(), 48.0 / 256.0);
    assert!(t.history_of(Role::Predator).unwrap().len() == 1);
    assert!(t.history_of(Role::Prey).unwrap().is_empty());
}

#[test]
fn a_saved_state_that_does_not_hold_together_is_refused() {
    let mut t = Trial::with_setup(small(), 3, Setup::Coevolution).unwrap();
    t.advance(200);
    let json = serde_json::to_string(t.state()).unwrap();
    let mut v: serde_json::Value = serde_json::from_str(&json).unwrap();
    // The prey's champions are the predators' opponents: dropping one is refused.
    v["prey"]["history"].as_array_mut().unwrap().pop();
    let state: TrialState = serde_json::from_value(v).unwrap();
    let err = Trial::from_state(state).unwrap_err();
    assert!(err.to_string().contains("records"), "{err}");
    // A co-evolution without its prey population is refused.
    let mut v: serde_json::Value = serde_json::from_str(&json).unwrap();
    v.as_object_mut().unwrap().remove("prey");
    let state: TrialState = serde_json::from_value(v).unwrap();
    assert!(Trial::from_state(state).is_err());
}
