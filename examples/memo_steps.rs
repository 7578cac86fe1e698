//! How many steps one generation's evaluation simulates (docs/model.md section 6,
//! "Remembered episodes"): every step of every episode (plain), with whole episodes
//! remembered (an individual that agrees with an earlier one on every state that
//! episode visited reuses its outcome), and with the tree of episodes of
//! `EpisodeMemo`, which also shares the steps before two individuals part.
//!
//! For the benchmark's generation (`benches/generation.rs`): a random population and
//! the evolved one of generation 150, on generation 0's starts of a trial of seed 1.
//! `cargo run --release --example memo_steps`.

use predator_cga::cga::memo::EpisodeMemo;
use predator_cga::world::episode::Simulation;
use predator_cga::{Chromosome, Config, Model, Start, Trial};
use std::collections::HashSet;

/// The steps of `c`'s episode from `start`, and its movements in the states it visited,
/// in the order it met them.
fn episode(model: &Model, c: &Chromosome, start: &Start) -> (u32, Vec<(usize, u8)>) {
    let mut sim = Simulation::new(model, start);
    let mut known = 0u64;
    let mut met = Vec::new();
    while !sim.finished(model) {
        let s = model.sense_predator(&sim.predator, &sim.prey).1.state();
        if known & (1 << s) == 0 {
            known |= 1 << s;
            met.push((s, c.action(s)));
        }
        let before = (sim.predator, sim.prey);
        sim.advance(model, c);
        if sim.froze(before) {
            break;
        }
    }
    (sim.t, met)
}

fn count(name: &str, model: &Model, population: &[Chromosome], starts: &[Start]) {
    let (mut plain, mut whole, mut tree) = (0u64, 0u64, 0u64);
    for start in starts {
        let mut seen = HashSet::new();
        let mut memo = EpisodeMemo::default();
        for c in population {
            let (steps, met) = episode(model, c, start);
            plain += u64::from(steps);
            if seen.insert(met) {
                whole += u64::from(steps);
            }
            memo.run(model, c, start);
        }
        tree += memo.steps();
    }
    let pc = |n: u64| 100.0 * n as f64 / plain as f64;
    println!(
        "{name}: {plain} steps plain, {whole} ({:.1}%) with whole episodes remembered, {tree} ({:.1}%) with the tree",
        pc(whole),
        pc(tree)
    );
}

fn main() {
    let config = Config::default();
    let first = Trial::new(
        Config {
            fixed_positions: 0,
            ..config.clone()
        },
        1,
    )
    .expect("the default configuration is valid");
    count("random", first.model(), first.population(), first.starts());
    let mut evolved = Trial::new(
        Config {
            generations: 150,
            ..config
        },
        1,
    )
    .expect("the default configuration is valid");
    evolved.run(|_| {});
    count(
        "evolved (generation 150)",
        first.model(),
        evolved.population(),
        first.starts(),
    );
}
