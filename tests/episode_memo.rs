//! Remembered episodes (`experiment::EpisodeMemo`, `Evaluator`) change no result: an
//! individual that agrees with an earlier one on every state that earlier episode
//! visited gets exactly the outcome that simulating it would give, including once the
//! memory is full and old episodes give way, and across evaluations that share starts.

use predator_cga::cga::evaluation::{evaluate, Evaluation, Evaluator};
use predator_cga::cga::operators::{mutate, random_chromosome};
use predator_cga::cga::random::trial_rng;
use predator_cga::{Chromosome, Config, Model, Start};

/// A population of near-copies of a few parents, as selection makes: many episodes
/// are shared, many are not.
fn related_population(n: usize, seed: u64) -> Vec<Chromosome> {
    let mut rng = trial_rng(seed);
    let parents: Vec<Chromosome> = (0..4).map(|_| random_chromosome(&mut rng)).collect();
    (0..n)
        .map(|i| {
            let mut c = parents[i % parents.len()];
            mutate(&mut c, 0.02, &mut rng);
            c
        })
        .collect()
}

fn check(model: &Model, population: &[Chromosome], starts: &[Start], ev: &mut Evaluator) {
    let plain: Vec<Evaluation> = population
        .iter()
        .map(|c| evaluate(model, c, starts))
        .collect();
    let mut out = vec![Evaluation::default(); population.len()];
    ev.evaluate(model, population, starts, &mut out);
    for (i, (a, b)) in plain.iter().zip(&out).enumerate() {
        assert_eq!(a, b, "individual {i}");
        assert_eq!(a.fitness.to_bits(), b.fitness.to_bits(), "individual {i}");
    }
}

#[test]
fn remembered_outcomes_equal_simulated_ones() {
    let model = Model::new(&Config::default());
    let mut rng = trial_rng(5);
    let starts: Vec<Start> = (0..4).map(|_| model.draw_start(&mut rng)).collect();
    for seed in 0..3 {
        let pop = related_population(200, seed);
        // Single- and multi-threaded, fresh and with episodes kept from the last call.
        for ev in [&mut Evaluator::single_threaded(), &mut Evaluator::default()] {
            ev.forget(starts.len());
            check(&model, &pop, &starts, ev);
            check(&model, &related_population(150, seed + 10), &starts, ev);
        }
    }
}

#[test]
fn a_full_memory_still_gives_exact_outcomes() {
    // More distinct episodes than one start remembers (1024), in pieces, as the
    // browser evaluates them.
    let model = Model::new(&Config::default());
    let mut rng = trial_rng(9);
    let starts = vec![model.draw_start(&mut rng)];
    let pop: Vec<Chromosome> = (0..2500).map(|_| random_chromosome(&mut rng)).collect();
    let mut ev = Evaluator::single_threaded();
    ev.forget(1);
    for chunk in pop.chunks(300) {
        check(&model, chunk, &starts, &mut ev);
    }
    // The first chunk again: some of its episodes were replaced, some are remembered.
    check(&model, &pop[..300], &starts, &mut ev);
}
