//! The native evaluation's copies of its loop (`cga::cpu`: the baseline x86-64 one and
//! the one compiled for x86-64-v3) give the same bits: every outcome of a generation on
//! each side, and whole trials of the paper's experiment and of a co-evolution,
//! fingerprint for fingerprint. Each copy the processor can run is checked against the
//! baseline one (the test says which ran); this 2026 AMD EPYC runs both. The `cga`
//! command takes the copy allowed from `CGA_CPU`.
// The subject is the native build; WebAssembly has one copy of the loop.
#![cfg(not(target_arch = "wasm32"))]

use predator_cga::cga::coevolution::Setup;
use predator_cga::cga::cpu::{self, Level};
use predator_cga::cga::evaluation::{Evaluation, Evaluator};
use predator_cga::cga::operators::{mutate, random_chromosome};
use predator_cga::cga::random::trial_rng;
use predator_cga::cga::side::Side;
use predator_cga::world::episode::PreyController;
use predator_cga::{Chromosome, Config, Model, Start, Trial};
use std::sync::Mutex;

mod common;

/// The limit is the process's: the tests that set it take turns.
static LIMIT: Mutex<()> = Mutex::new(());

/// What `f` returns with each copy the processor runs, the baseline first, each with
/// the copy that ran.
fn every_copy<T>(mut f: impl FnMut() -> T) -> Vec<(Level, T)> {
    let _turn = LIMIT.lock().unwrap_or_else(|e| e.into_inner());
    let out = Level::ALL
        .into_iter()
        .filter(|&l| l <= cpu::supported())
        .map(|l| {
            cpu::limit(l);
            assert_eq!(cpu::level(), l);
            (l, f())
        })
        .collect();
    cpu::limit(Level::HIGHEST);
    out
}

/// Every copy's result equals the baseline copy's.
fn all_equal<T: PartialEq + std::fmt::Debug>(what: &str, results: &[(Level, T)]) {
    let (_, baseline) = &results[0];
    for (level, r) in results {
        eprintln!("{what}: {} checked", level.name());
        assert_eq!(r, baseline, "{what}: {} against baseline", level.name());
    }
}

/// Random chromosomes and near-copies of a few (as selection makes them: long shared
/// paths in the tree of episodes, then parting).
fn population(seed: u64) -> Vec<Chromosome> {
    let mut rng = trial_rng(seed);
    let parents: Vec<Chromosome> = (0..4).map(|_| random_chromosome(&mut rng)).collect();
    let mut out: Vec<Chromosome> = (0..64).map(|_| random_chromosome(&mut rng)).collect();
    out.extend((0..192).map(|i| {
        let mut c = parents[i % parents.len()];
        mutate(&mut c, 0.02, &mut rng);
        c
    }));
    out
}

fn bits(e: &[Evaluation]) -> Vec<(u64, Evaluation)> {
    e.iter().map(|e| (e.fitness.to_bits(), *e)).collect()
}

#[test]
fn every_copy_gives_every_outcome_bit_for_bit_on_either_side() {
    let model = Model::new(&Config::default());
    let mut rng = trial_rng(11);
    let starts: Vec<Start> = (0..10).map(|_| model.draw_start(&mut rng)).collect();
    let individuals = population(3);
    let opponent = random_chromosome(&mut rng);
    let sides = [
        Side::default(),
        Side::Predator {
            against: PreyController::Evolved(opponent),
        },
        Side::Prey { against: opponent },
    ];
    for side in sides {
        let results = every_copy(|| {
            let mut out = vec![Evaluation::default(); individuals.len()];
            let mut evaluator = Evaluator::single_threaded();
            evaluator.evaluate_as(&model, &side, &individuals, &starts, &mut out);
            bits(&out)
        });
        all_equal(&format!("{side:?}"), &results);
    }
}

#[test]
fn every_copy_gives_the_same_trials() {
    let config = Config {
        population: 64,
        generations: 30,
        ..Config::default()
    };
    for setup in [Setup::default(), Setup::Coevolution] {
        let results = every_copy(|| {
            let mut trial = Trial::with_setup(config.clone(), 7, setup).expect("valid");
            trial.run(|_| {});
            trial.fingerprint()
        });
        all_equal(&format!("{setup:?}"), &results);
    }
}

/// `cga` takes the setting from `CGA_CPU`: each level prints what `auto` (and no setting)
/// prints, fingerprint included, but the time taken; anything else is refused in one
/// line naming the variable, before any work.
#[test]
fn the_command_line_takes_the_setting_from_cga_cpu() {
    let dir = std::env::temp_dir().join(format!("cga-cpu-{}", std::process::id()));
    let printed = |setting: Option<&str>| {
        let mut command = common::cli::cga();
        command.args(["experiment", "--trials", "1", "--generations", "5"]);
        command.args(["--set", "population=32", "--set", "fixed_positions=5"]);
        command.arg("--out").arg(&dir);
        match setting {
            Some(value) => command.env("CGA_CPU", value),
            None => command.env_remove("CGA_CPU"),
        };
        let out = command.assert().success().get_output().stdout.clone();
        let text = String::from_utf8(out).expect("utf-8 output");
        // The time taken (", 0.0 s" at the end of the run's line) may differ.
        text.lines()
            .map(|l| match l.rsplit_once(", ") {
                Some((head, time)) if time.ends_with(" s") => head,
                _ => l,
            })
            .collect::<Vec<_>>()
            .join("\n")
    };
    let default = printed(None);
    assert!(default.contains("fingerprint"), "{default}");
    for setting in ["auto", "baseline", "x86-64-v3"] {
        assert_eq!(printed(Some(setting)), default, "CGA_CPU={setting}");
    }
    // x86-64-v4 (AVX-512) has no copy of its own any more, so it is refused too.
    for refused in ["sse9", "x86-64-v4"] {
        let out = common::cli::cga()
            .env("CGA_CPU", refused)
            .args(["experiment", "--trials", "1", "--generations", "1", "--out"])
            .arg(&dir)
            .assert()
            .failure()
            .code(2)
            .get_output()
            .stderr
            .clone();
        let stderr = String::from_utf8_lossy(&out);
        assert_eq!(
            stderr.trim_end(),
            format!("error: CGA_CPU must be auto, baseline or x86-64-v3, not '{refused}'")
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}
