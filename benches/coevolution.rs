//! A co-evolution generation against a predator generation (docs/model.md section
//! 11), on one core: a generation of the paper's trial evaluates 256 predators × 10
//! starts against the rule prey and breeds them; one of a co-evolution evaluates 256
//! predators against the prey champion and 256 prey against the predator champion,
//! then breeds both. The target is at most 2.2× the predator generation's time.
//!
//! Each is measured at generation 1 (random populations) and at generation 51 (after
//! 50 generations of breeding), neither of them a fixed evaluation's generation. A
//! sample restores the saved state of the trial at that generation (not timed) and
//! runs one generation through `Trial::step_generation`, the trial's own evaluators
//! and memos included, as a run does. Evaluation stays on one core (a one-thread
//! rayon pool). On a shared machine whose speed drifts, `COEVOLUTION_RATIO=1` skips
//! criterion and times the two generations alternately instead (30 pairs at each
//! generation), printing the median of the pairs' ratios, which the drift cancels.

use criterion::{criterion_group, BatchSize, Criterion};
use predator_cga::cga::coevolution::Setup;
use predator_cga::cga::trial::TrialState;
use predator_cga::{Config, Trial};
use std::hint::black_box;

/// The trial of `setup` (seed 1, the paper's settings) saved at the start of
/// `generation`.
fn saved_at(setup: Setup, generation: u32) -> TrialState {
    let mut trial = Trial::with_setup(Config::default(), 1, setup).expect("valid");
    while trial.generation() < generation {
        trial.step_generation();
    }
    trial.state().clone()
}

fn generation(c: &mut Criterion) {
    let mut group = c.benchmark_group("coevolution");
    group.sample_size(20);
    for at in [1, 51] {
        for (name, setup) in [
            ("predator", Setup::default()),
            ("coevolution", Setup::Coevolution),
        ] {
            let state = saved_at(setup, at);
            group.bench_function(format!("{name}_generation_{at}"), |b| {
                b.iter_batched(
                    || Trial::from_state(state.clone()).expect("a saved trial"),
                    |mut trial| {
                        trial.step_generation();
                        black_box(trial)
                    },
                    BatchSize::LargeInput,
                )
            });
        }
    }
    group.finish();
}

/// The time of one generation from `state`, in milliseconds.
fn one_generation(state: &TrialState) -> f64 {
    let mut trial = Trial::from_state(state.clone()).expect("a saved trial");
    let t = std::time::Instant::now();
    trial.step_generation();
    black_box(&trial);
    t.elapsed().as_secs_f64() * 1e3
}

/// Alternating timings and the median ratio of each pair (`COEVOLUTION_RATIO=1`).
fn ratios() {
    let median = |mut v: Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    for at in [1, 51] {
        let predator = saved_at(Setup::default(), at);
        let coevolution = saved_at(Setup::Coevolution, at);
        let pairs: Vec<(f64, f64)> = (0..30)
            .map(|_| (one_generation(&predator), one_generation(&coevolution)))
            .collect();
        println!(
            "generation {at}: predator {:.2} ms, co-evolution {:.2} ms (medians), ratio {:.2} (median of 30 pairs)",
            median(pairs.iter().map(|p| p.0).collect()),
            median(pairs.iter().map(|p| p.1).collect()),
            median(pairs.iter().map(|p| p.1 / p.0).collect())
        );
    }
}

criterion_group!(benches, generation);

fn main() {
    #[cfg(all(feature = "parallel", not(target_arch = "wasm32")))]
    rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build_global()
        .expect("the global pool is built once, before any evaluation");
    if std::env::var_os("COEVOLUTION_RATIO").is_some() {
        ratios();
        return;
    }
    benches();
    criterion::Criterion::default()
        .configure_from_args()
        .final_summary();
}
