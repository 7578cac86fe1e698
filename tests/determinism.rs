//! Reproducibility (docs/model.md section 8, "Randomness and reproducibility"): one
//! seed fixes a whole run, bit for bit. The same seed gives the same fingerprint and
//! history; another seed or any other configuration value gives another fingerprint;
//! how the evaluation is split (`advance` budgets, `step_generation`) changes nothing;
//! and one small pinned run has a golden fingerprint.

use predator_cga::cga::fingerprint::hex;
use predator_cga::cga::record::GenerationRecord;
use predator_cga::{Config, Experiment, FitnessVariant, Trial};

mod common;
use common::small;

/// Smaller still, for the test that runs once per configuration field.
fn tiny() -> Config {
    Config {
        population: 4,
        generations: 1,
        starts_per_generation: 2,
        fixed_positions: 2,
        steps: 20,
        trials: 1,
        ..Config::default()
    }
}

fn run_trial(cfg: &Config, seed: u64) -> Trial {
    let mut t = Trial::new(cfg.clone(), seed).expect("valid config");
    t.run(|_| {});
    assert!(t.is_done());
    t
}

fn run_experiment(cfg: &Config, seed: u64) -> Experiment {
    let mut e = Experiment::new(cfg.clone(), seed).expect("valid config");
    while !e.is_done() {
        e.step_generation();
    }
    e
}

fn histories(e: &Experiment) -> Vec<Vec<GenerationRecord>> {
    e.finished().iter().map(|t| t.history.clone()).collect()
}

#[test]
fn same_seed_same_run() {
    let a = run_trial(&small(), 7);
    let b = run_trial(&small(), 7);
    assert_eq!(a.fingerprint(), b.fingerprint());
    assert_eq!(a.history(), b.history());
    assert_eq!(a.population(), b.population());
    assert_eq!(a.fixed_starts(), b.fixed_starts());
    // One record per generation 0..=5; the fixed evaluation at 0 and at the last.
    assert_eq!(a.history().len(), 6);
    let fixed: Vec<u32> = a
        .history()
        .iter()
        .filter(|r| r.fixed.is_some())
        .map(|r| r.generation)
        .collect();
    assert_eq!(fixed, vec![0, 5]);

    let x = run_experiment(&small(), 7);
    let y = run_experiment(&small(), 7);
    assert_eq!(x.fingerprint(), y.fingerprint());
    assert_eq!(histories(&x), histories(&y));
    assert_eq!(x.finished().len(), 2);
}

#[test]
fn an_experiments_trials_are_trials_of_seed_plus_k() {
    let e = run_experiment(&small(), 40);
    for (k, record) in e.finished().iter().enumerate() {
        let t = run_trial(&small(), 40 + k as u64);
        assert_eq!(record.seed, 40 + k as u64);
        assert_eq!(record.fingerprint, hex(t.fingerprint()), "trial {k}");
        assert_eq!(&record.history[..], t.history(), "trial {k}");
    }
}

#[test]
fn another_seed_another_run() {
    let a = run_trial(&small(), 7);
    let b = run_trial(&small(), 8);
    assert_ne!(a.fingerprint(), b.fingerprint());
    // Not only the hashed seed: the draws differ.
    assert_ne!(a.fixed_starts(), b.fixed_starts());
    assert_ne!(a.history(), b.history());
    assert_ne!(
        run_experiment(&small(), 7).fingerprint(),
        run_experiment(&small(), 8).fingerprint()
    );
}

/// A different valid text value for the field `name` whose current JSON value is `v`.
fn changed(name: &str, v: &serde_json::Value) -> String {
    match v {
        serde_json::Value::String(s) => {
            assert_eq!(name, "fitness");
            if s == "paper" { "literal" } else { "paper" }.to_string()
        }
        serde_json::Value::Number(n) if n.is_u64() => (n.as_u64().unwrap() + 1).to_string(),
        serde_json::Value::Number(n) => (n.as_f64().unwrap() + 0.5).to_string(),
        other => panic!("{name}: unexpected {other}"),
    }
}

#[test]
fn changing_any_configuration_value_changes_the_fingerprint() {
    let base_cfg = tiny();
    let base = run_trial(&base_cfg, 3).fingerprint();
    let base_run = run_experiment(&base_cfg, 3).fingerprint();
    let tree = serde_json::to_value(&base_cfg).unwrap();
    let names = Config::parameter_names();
    assert!(names.len() > 60, "{} parameters", names.len());
    for name in names {
        let mut node = &tree;
        for part in name.split('.') {
            node = match node {
                serde_json::Value::Array(items) => &items[part.parse::<usize>().unwrap()],
                _ => &node[part],
            };
        }
        let mut cfg = base_cfg.clone();
        let value = changed(&name, node);
        cfg.set(&name, &value)
            .unwrap_or_else(|e| panic!("{name} = {value}: {e}"));
        assert_ne!(cfg, base_cfg, "{name}");
        assert_ne!(
            run_trial(&cfg, 3).fingerprint(),
            base,
            "trial with {name} = {value}"
        );
        assert_ne!(
            run_experiment(&cfg, 3).fingerprint(),
            base_run,
            "experiment with {name} = {value}"
        );
    }
}

#[test]
fn model_values_change_the_results_not_only_the_hash() {
    let base = run_trial(&small(), 11);
    let mut variants: Vec<(&str, Config)> = Vec::new();
    let mut c = small();
    c.mutation_rate = 0.05;
    variants.push(("mutation_rate", c));
    let mut c = small();
    c.prey_hazard = 80.0;
    variants.push(("prey_hazard", c));
    let mut c = small();
    c.predator_moves[0].forward = 4.0;
    variants.push(("predator Forwards", c));
    let mut c = small();
    c.robot_radius = 10.0;
    variants.push(("robot_radius", c));
    let mut c = small();
    c.start_min_sep = 200.0;
    variants.push(("start_min_sep", c));
    let mut c = small();
    c.fitness = FitnessVariant::Literal;
    variants.push(("fitness", c));
    for (what, cfg) in variants {
        let t = run_trial(&cfg, 11);
        assert_ne!(t.history(), base.history(), "{what}");
    }
}

#[test]
fn the_evaluation_split_does_not_matter() {
    let reference = run_trial(&small(), 21);
    // The whole run is 16·3·6 + 16·5·2 = 448 episodes: budget 1000 does it in one call.
    for budget in [1u64, 7, 100, 1000] {
        let mut t = Trial::new(small(), 21).unwrap();
        let mut calls = 0;
        while !t.is_done() {
            let p = t.advance(budget);
            assert!(p.episodes > 0, "an advance always makes progress");
            calls += 1;
        }
        assert_eq!(calls > 1, budget < 448, "budget {budget}: {calls} calls");
        assert_eq!(t.fingerprint(), reference.fingerprint(), "budget {budget}");
        assert_eq!(t.history(), reference.history(), "budget {budget}");
        assert_eq!(t.population(), reference.population(), "budget {budget}");
    }
    let mut t = Trial::new(small(), 21).unwrap();
    let mut generations = 0;
    while !t.is_done() {
        generations += t.step_generation().generations;
    }
    assert_eq!(generations, 6, "generations 0..=5");
    assert_eq!(t.fingerprint(), reference.fingerprint(), "step_generation");
    assert_eq!(t.history(), reference.history(), "step_generation");

    // The same for a whole experiment.
    let reference = run_experiment(&small(), 21);
    for budget in [1u64, 7, 1000, u64::MAX] {
        let mut e = Experiment::new(small(), 21).unwrap();
        while !e.is_done() {
            e.advance(budget);
        }
        assert_eq!(e.fingerprint(), reference.fingerprint(), "budget {budget}");
        assert_eq!(histories(&e), histories(&reference), "budget {budget}");
    }
}

#[test]
fn step_generation_completes_exactly_one_generation() {
    // Generation 0 of `small()` is 16·3 selection episodes and 16·5 fixed ones.
    let mut t = Trial::new(small(), 21).unwrap();
    let p = t.step_generation();
    assert_eq!((p.generations, p.episodes), (1, 128));
    assert_eq!(t.generation(), 1);
    assert_eq!(t.history().len(), 1);
    let p = t.step_generation();
    assert_eq!((p.generations, p.episodes), (1, 48));
    // `run` reports after each generation.
    let mut t = Trial::new(small(), 21).unwrap();
    let mut seen = Vec::new();
    t.run(|t| seen.push(t.history().len()));
    assert_eq!(seen, vec![1, 2, 3, 4, 5, 6]);
    // And an experiment steps one generation of its current trial.
    let mut e = Experiment::new(small(), 21).unwrap();
    assert_eq!(e.step_generation().generations, 1);
    assert_eq!(e.trial_index(), 0);
    assert_eq!(e.current().map(|t| t.history().len()), Some(1));
}

/// The pinned configuration of the golden fingerprint.
fn golden_config() -> Config {
    Config {
        population: 24,
        generations: 6,
        starts_per_generation: 4,
        fixed_positions: 8,
        fixed_interval: 3,
        trials: 2,
        ..Config::default()
    }
}

/// The fingerprint of `Experiment::new(golden_config(), 42)` run to its end.
///
/// It changes only when the model (sensing, perception, prey, movement, scoring) or the
/// order of the random draws changes on purpose; then update it here, and say why in
/// the commit. An accidental change (an optimisation that moves a draw or a rounding)
/// is exactly what this test is for.
const GOLDEN_FINGERPRINT: &str = "eb2b0abb4499c314";

#[test]
fn golden_fingerprint_small_config() {
    let e = run_experiment(&golden_config(), 42);
    assert_eq!(e.finished().len(), 2);
    assert_eq!(hex(e.fingerprint()), GOLDEN_FINGERPRINT);
}

/// A fingerprint read while the run goes on is the one its state hashes to right then
/// (the trial keeps it between the ends of phases, the experiment its start), so the
/// page's status, which reads it at every refresh, never shows a stale one; a coevolution
/// too, and past the end of each trial.
#[test]
fn a_fingerprint_read_mid_run_is_the_state_as_it_is() {
    use predator_cga::cga::coevolution::Setup;
    for setup in [Setup::default(), Setup::Coevolution] {
        let mut e = Experiment::with_setup(small(), 5, setup).unwrap();
        let mut reads = 0;
        while !e.is_done() {
            let read = e.fingerprint();
            let fresh = Experiment::from_state(e.state()).unwrap();
            assert_eq!(read, fresh.fingerprint(), "{setup:?} after {reads} reads");
            assert_eq!(e.fingerprint(), read, "a second read agrees");
            e.advance(37);
            reads += 1;
        }
        let fresh = Experiment::from_state(e.state()).unwrap();
        assert_eq!(e.fingerprint(), fresh.fingerprint(), "{setup:?} at the end");
        assert!(reads > 20, "{reads} reads");
    }
}
