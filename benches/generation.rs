//! One generation's evaluation, single-threaded: 256 individuals × 10 starts × 100
//! steps, the work the CGA repeats 301 times per trial (paper section 4).
//!
//! Two populations, because their cost differs: a random one (generation 0) rarely
//! sees the prey and seldom goes after it, while an evolved one (150 generations of a
//! default trial, the plateau of Figure 5) chases and often captures early; the
//! setup prints how many of the episodes capture.
//!
//! `<population>` evaluates each individual with `evaluation::evaluate` in a plain
//! loop: every episode is simulated, so it measures the simulation itself.
//! `<population>_memo` is what a trial does: `evaluation::Evaluator`, which remembers
//! episodes per start and reuses the outcome for individuals that agree on the
//! visited states, kept on one thread (`Evaluator::single_threaded`).

use criterion::{criterion_group, Criterion, Throughput};
use predator_cga::cga::cpu::{self, Choice};
use predator_cga::cga::evaluation::{evaluate, Evaluation, Evaluator};
use predator_cga::{Chromosome, Config, Model, Start, Trial};
use std::hint::black_box;

/// Generations of breeding for the evolved population: past the steep rise of
/// Figure 5, where the capture rate has levelled off.
const EVOLVED_GENERATIONS: u32 = 150;

fn evaluate_all(
    model: &Model,
    population: &[Chromosome],
    starts: &[Start],
    out: &mut [Evaluation],
) {
    for (o, c) in out.iter_mut().zip(population) {
        *o = evaluate(model, c, starts);
    }
}

/// Generation 0 of a trial of seed 1 without fixed positions: the default model, a
/// random population and the generation's starts, drawn as a trial draws them. It is
/// the same work as the browser benchmark's wasm generation (a `Run` of seed 1 with
/// `fixed_positions` 0), and both report their captures to show it.
fn random_generation(config: &Config) -> (Model, Vec<Chromosome>, Vec<Start>) {
    let config = Config {
        fixed_positions: 0,
        ..config.clone()
    };
    let trial = Trial::new(config, 1).expect("the default configuration is valid");
    (
        trial.model().clone(),
        trial.population().to_vec(),
        trial.starts().to_vec(),
    )
}

fn generation(c: &mut Criterion) {
    let config = Config::default();
    let (model, random, starts) = random_generation(&config);

    // A real trial, so the population is what the CGA actually produces (~2 s). A
    // trial configured to stop at generation 150 draws exactly what the first 150
    // generations of a 300-generation trial draw (the generation count changes no
    // draw), so running it to its end gives that population without depending on
    // how finely `step_generation` steps.
    let short = Config {
        generations: EVOLVED_GENERATIONS,
        ..config.clone()
    };
    let mut trial = Trial::new(short, 1).expect("the default configuration is valid");
    trial.run(|_| {});
    assert_eq!(trial.generation(), EVOLVED_GENERATIONS);
    let evolved = trial.population().to_vec();

    let mut out = vec![Evaluation::default(); config.population];
    let mut group = c.benchmark_group("generation");
    // Throughput in episodes, so the report also reads as episodes per second.
    group.throughput(Throughput::Elements(
        (config.population * config.starts_per_generation) as u64,
    ));
    for (name, population) in [("random", &random), ("evolved_150", &evolved)] {
        evaluate_all(&model, population, &starts, &mut out);
        let captures: u32 = out.iter().map(|e| e.captures).sum();
        eprintln!(
            "{name}: {captures} captures in {} episodes on the benchmark's starts",
            config.population * config.starts_per_generation
        );
        group.bench_function(name, |b| {
            b.iter(|| {
                evaluate_all(&model, black_box(population), black_box(&starts), &mut out);
                black_box(&out);
            })
        });
        let mut evaluator = Evaluator::single_threaded();
        group.bench_function(format!("{name}_memo"), |b| {
            b.iter(|| {
                // A new generation's starts: nothing remembered yet.
                evaluator.forget(starts.len());
                evaluator.evaluate(&model, black_box(population), black_box(&starts), &mut out);
                black_box(&out);
            })
        });
    }
    group.finish();
}

/// With `GENERATION_RAW=1` the bench skips criterion and serves raw timings of
/// `generation/random_memo` (the same population, starts and memo use) for the browser
/// benchmark (`npm run bench:browser`): for each number n read from standard input it
/// runs n generations and prints their times in milliseconds on one line. The browser
/// benchmark alternates blocks of these with blocks of wasm timings, so that both see
/// the same machine: this VM's speed drifts by up to 1.5× within minutes. It takes
/// `CGA_CPU` as `cga` does, and its first line names the copy of the loop that runs
/// (`copy x86-64-v3`; `predator_cga::cga::cpu`), so that the ratio says what it is against.
fn raw_timings() {
    use std::io::{BufRead, Write};
    use std::time::Instant;
    let choice = std::env::var("CGA_CPU").map_or(Ok(Choice::Auto), |v| v.parse());
    cpu::choose(choice.unwrap_or_else(|e| panic!("CGA_CPU {e}")));
    let config = Config::default();
    let (model, population, starts) = random_generation(&config);
    let mut out = vec![Evaluation::default(); config.population];
    let mut evaluator = Evaluator::single_threaded();
    let mut stdout = std::io::stdout().lock();
    writeln!(stdout, "copy {}", cpu::level().name()).expect("stdout");
    stdout.flush().expect("stdout");
    for line in std::io::stdin().lock().lines() {
        let Ok(n) = line.unwrap_or_default().trim().parse::<usize>() else {
            break;
        };
        let times: Vec<String> = (0..n)
            .map(|_| {
                let t = Instant::now();
                evaluator.forget(starts.len());
                evaluator.evaluate(&model, black_box(&population), black_box(&starts), &mut out);
                black_box(&out);
                format!("{:.4}", t.elapsed().as_secs_f64() * 1e3)
            })
            .collect();
        let captures: u32 = out.iter().map(|e| e.captures).sum();
        writeln!(stdout, "{captures} {}", times.join(" ")).expect("stdout");
        stdout.flush().expect("stdout");
    }
}

criterion_group!(benches, generation);

fn main() {
    if std::env::var_os("GENERATION_RAW").is_some() {
        raw_timings();
        return;
    }
    benches();
    Criterion::default().configure_from_args().final_summary();
}
