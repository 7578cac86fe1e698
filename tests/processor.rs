//! The native evaluation's two versions of its loop (`cga::cpu`: the baseline x86-64
//! one and the one compiled for x86-64-v3) give the same bits: every outcome of a
//! generation on each side, and whole trials of the paper's experiment and of a
//! co-evolution, fingerprint for fingerprint. On a processor without x86-64-v3 both
//! runs take the baseline version (the test says which ran); this machine and CI's have it.
// The subject is the native build; WebAssembly has one version of the loop.
#![cfg(not(target_arch = "wasm32"))]

use predator_cga::cga::coevolution::Setup;
use predator_cga::cga::cpu;
use predator_cga::cga::evaluation::{Evaluation, Evaluator};
use predator_cga::cga::operators::{mutate, random_chromosome};
use predator_cga::cga::random::trial_rng;
use predator_cga::cga::side::Side;
use predator_cga::world::episode::PreyController;
use predator_cga::{Chromosome, Config, Model, Start, Trial};
use std::sync::Mutex;

mod common;

/// The switch is the process's: the tests that flip it take turns.
static SWITCH: Mutex<()> = Mutex::new(());

/// `f` with the x86-64-v3 version allowed, then with the baseline version only; the
/// version each ran, and what each returned.
fn both_ways<T>(mut f: impl FnMut() -> T) -> ((&'static str, T), (&'static str, T)) {
    let _turn = SWITCH.lock().unwrap_or_else(|e| e.into_inner());
    cpu::use_extensions(true);
    let fast = (cpu::version(), f());
    cpu::use_extensions(false);
    let baseline = (cpu::version(), f());
    cpu::use_extensions(true);
    (fast, baseline)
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
fn both_versions_give_every_outcome_bit_for_bit_on_either_side() {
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
        let (fast, baseline) = both_ways(|| {
            let mut out = vec![Evaluation::default(); individuals.len()];
            let mut evaluator = Evaluator::single_threaded();
            evaluator.evaluate_as(&model, &side, &individuals, &starts, &mut out);
            bits(&out)
        });
        assert_eq!(baseline.0, "baseline");
        eprintln!("{side:?}: {} against {}", fast.0, baseline.0);
        assert_eq!(fast.1, baseline.1, "{side:?}");
    }
}

#[test]
fn both_versions_give_the_same_trials() {
    let config = Config {
        population: 64,
        generations: 30,
        ..Config::default()
    };
    for setup in [Setup::default(), Setup::Coevolution] {
        let (fast, baseline) = both_ways(|| {
            let mut trial = Trial::with_setup(config.clone(), 7, setup).expect("valid");
            trial.run(|_| {});
            trial.fingerprint()
        });
        assert_eq!(
            fast.1, baseline.1,
            "{setup:?}: {} against {}",
            fast.0, baseline.0
        );
    }
}

/// `cga` takes the setting from `CGA_CPU`: `baseline` prints what `auto` (and no
/// setting) prints, fingerprint included, but the time taken; anything else is refused
/// in one line naming the variable, before any work.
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
    assert_eq!(printed(Some("auto")), default);
    assert_eq!(printed(Some("baseline")), default);
    let out = common::cli::cga()
        .env("CGA_CPU", "sse9")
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
        "error: CGA_CPU must be auto or baseline, not 'sse9'"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
