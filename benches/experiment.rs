//! The experiment end to end, through the `cga` binary as a user runs it (all cores,
//! files written, Figure 5 drawn).
//!
//! The default benchmark is one trial of 300 generations (`experiment_1x300`, about
//! a fifth of the paper's experiment): ten samples of the full five-trial run take
//! several minutes on a small machine, which makes `cargo bench` too slow to run
//! often. Set `CGA_BENCH_FULL=1` to also measure the whole 5 × 300 experiment.

use criterion::{criterion_group, criterion_main, Criterion, SamplingMode};
use std::process::Command;
use std::time::Duration;

fn run_cga(trials: u32, out: &std::path::Path) {
    let status = Command::new(env!("CARGO_BIN_EXE_cga"))
        .args(["experiment", "--generations", "300", "--seed", "1"])
        .args(["--trials", &trials.to_string()])
        .arg("--out")
        .arg(out)
        .stdout(std::process::Stdio::null())
        .status()
        .expect("the cga binary runs");
    assert!(status.success(), "cga experiment failed: {status}");
}

fn experiment(c: &mut Criterion) {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let mut group = c.benchmark_group("experiment");
    // One run per sample: a run takes seconds, so criterion's growing batches
    // (1, 2, … 10 runs per sample) would only multiply the time spent.
    group.sampling_mode(SamplingMode::Flat);
    group.sample_size(10);
    group.warm_up_time(Duration::from_secs(1));
    group.measurement_time(Duration::from_secs(100));
    group.bench_function("experiment_1x300", |b| b.iter(|| run_cga(1, dir.path())));
    if std::env::var_os("CGA_BENCH_FULL").is_some() {
        group.measurement_time(Duration::from_secs(300));
        group.bench_function("experiment_5x300", |b| b.iter(|| run_cga(5, dir.path())));
    }
    group.finish();
}

criterion_group!(benches, experiment);
criterion_main!(benches);
