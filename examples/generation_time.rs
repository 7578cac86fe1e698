//! Times one generation's evaluation as a trial runs it (one core, tree of episodes),
//! for paired comparisons of two builds: `generation_time random|evolved N` prints the
//! median and the range of N generations in milliseconds. `CGA_CPU=baseline` (or
//! `x86-64-v3`) sets the highest copy of the loop allowed, as for `cga` (`cga::cpu`).
use predator_cga::cga::cpu::{self, Choice};
use predator_cga::cga::evaluation::{Evaluation, Evaluator};
use predator_cga::{Config, Trial};
use std::hint::black_box;
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let which = args.get(1).map(String::as_str).unwrap_or("random");
    let n: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(50);
    let choice = std::env::var("CGA_CPU").map_or(Ok(Choice::Auto), |v| v.parse());
    cpu::choose(choice.unwrap_or_else(|e| panic!("CGA_CPU {e}")));
    let config = Config::default();
    let first = Trial::new(
        Config {
            fixed_positions: 0,
            ..config.clone()
        },
        1,
    )
    .expect("valid");
    let population = if which == "evolved" {
        let mut t = Trial::new(
            Config {
                generations: 150,
                ..config.clone()
            },
            1,
        )
        .expect("valid");
        t.run(|_| {});
        t.population().to_vec()
    } else {
        first.population().to_vec()
    };
    let (model, starts) = (first.model(), first.starts());
    let mut out = vec![Evaluation::default(); population.len()];
    let mut evaluator = Evaluator::single_threaded();
    let mut times: Vec<f64> = (0..n)
        .map(|_| {
            let t = Instant::now();
            evaluator.forget(starts.len());
            evaluator.evaluate(model, black_box(&population), black_box(starts), &mut out);
            black_box(&out);
            t.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    times.sort_by(f64::total_cmp);
    println!(
        "{which} {:.3} {:.3} {:.3}",
        times[n / 2],
        times[0],
        times[n - 1]
    );
}
