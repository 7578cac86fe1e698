//! Where a co-evolution generation's time goes (docs/model.md section 10, "What a
//! co-evolution generation costs"): for the benchmark's generations
//! (`benches/coevolution.rs`: 1 and 51 of seed 1), the steps each evaluation simulates
//! with the tree of episodes against every step of every episode (plain), for the
//! paper's predators against the rule prey and for both populations of a co-evolution;
//! and, over the plain episodes with an evolved prey, how often the prey's state is
//! read at a pose it already had in the step before (it waited, or pushed into a wall),
//! and how often the predator is within a SONAR's range; and, over the plain episodes of
//! each start, the distinct snapshots (what sharing every transposition would leave),
//! the episodes that enter a cycle of period 2 or more, and the steps after an episode
//! settles. `cargo run --release --example coevolution_steps`.

use predator_cga::cga::coevolution::Setup;
use predator_cga::cga::memo::EpisodeMemo;
use predator_cga::cga::side::{Role, Side};
use predator_cga::world::episode::{EvolvedPrey, PreyController, PreyPolicy, Simulation};
use predator_cga::world::movement::WAIT;
use predator_cga::{Chromosome, Config, Model, Start, Trial};
use std::collections::HashSet;

/// Counts over the plain episodes of one evaluation.
#[derive(Default)]
struct Counts {
    plain: u64,
    tree: u64,
    /// Steps with an evolved prey at the pose it had the step before.
    prey_still: u64,
    /// Steps with the predator within 150 of an evolved prey.
    predator_near: u64,
    /// Steps in which a move of the prey (not Wait) or of the predator (any) was
    /// blocked by a wall, leaving the robot where it was.
    prey_blocked: u64,
    predator_blocked: u64,
    /// Times a tree was forgotten at its capacity, and the most nodes one held.
    clears: u64,
    most_nodes: usize,
    /// Distinct snapshots (both poses, step, score, closest distance, bit for bit) over
    /// the plain episodes of each start: what a tree that shared every transposition
    /// (two paths to the same snapshot) would simulate at best.
    distinct: u64,
    /// Plain episodes whose pose pair repeats one of its earlier ones two or more steps
    /// back (a cycle of period 2 or more; period 1 is a frozen episode), and the steps
    /// they run after the first repeat.
    cycles: u64,
    after_cycle: u64,
    /// Plain steps after the episode is settled (`Simulation::settled`: too far apart to
    /// come nearer than the closest so far in the steps left).
    after_settled: u64,
}

/// A snapshot's bits.
type Key = ([u64; 8], u32, u64, u64);

fn poses<P: PreyPolicy>(sim: &Simulation<P>) -> [u64; 8] {
    let mut key = [0; 8];
    for (k, pose) in key.chunks_mut(4).zip([sim.predator, sim.prey]) {
        let (p, h) = (pose.position, pose.heading);
        k.copy_from_slice(&[p.x, p.y, h.x, h.y].map(f64::to_bits));
    }
    key
}

fn plain<P: PreyPolicy>(
    model: &Model,
    predator: &Chromosome,
    prey: P,
    start: &Start,
    evolved: bool,
    c: &mut Counts,
    seen: &mut HashSet<Key>,
) {
    let mut sim = Simulation::against(model, start, prey);
    let mut last = None;
    let mut history = vec![poses(&sim)];
    let (mut cycled, mut settled) = (false, false);
    while !sim.finished(model) {
        c.after_cycle += u64::from(cycled);
        c.after_settled += u64::from(settled);
        let before = (sim.predator, sim.prey);
        if evolved {
            c.prey_still += u64::from(last == Some(sim.prey));
            c.predator_near += u64::from(sim.distance <= 150.0);
        }
        last = Some(sim.prey);
        let (_, prey_action) = sim.advance(model, predator);
        c.plain += 1;
        c.prey_blocked += u64::from(prey_action != WAIT && sim.prey == before.1);
        // The predator has no Wait: not moving is always a blocked move.
        c.predator_blocked += u64::from(sim.predator == before.0);
        if sim.froze(before) {
            break;
        }
        let now = poses(&sim);
        if !cycled && history[..history.len() - 1].contains(&now) {
            cycled = true;
            c.cycles += 1;
        }
        history.push(now);
        settled |= sim.settled(model);
        let key = (
            now,
            sim.t,
            sim.score.value().to_bits(),
            sim.closest.to_bits(),
        );
        c.distinct += u64::from(seen.insert(key));
    }
}

fn count(name: &str, model: &Model, side: &Side, population: &[Chromosome], starts: &[Start]) {
    let mut c = Counts::default();
    for start in starts {
        let mut memo = EpisodeMemo::default();
        let mut seen = HashSet::new();
        for individual in population {
            let before = memo.nodes();
            memo.run_as(model, side, individual, start);
            c.clears += u64::from(memo.nodes() < before);
            c.most_nodes = c.most_nodes.max(memo.nodes());
            match side {
                Side::Predator {
                    against: PreyController::Rule,
                } => plain(
                    model,
                    individual,
                    PreyController::Rule,
                    start,
                    false,
                    &mut c,
                    &mut seen,
                ),
                Side::Predator {
                    against: PreyController::Evolved(prey),
                } => plain(
                    model,
                    individual,
                    EvolvedPrey(*prey),
                    start,
                    true,
                    &mut c,
                    &mut seen,
                ),
                Side::Prey { against } => plain(
                    model,
                    against,
                    EvolvedPrey(*individual),
                    start,
                    true,
                    &mut c,
                    &mut seen,
                ),
            }
        }
        c.tree += memo.steps();
    }
    let pc = |n: u64, of: u64| 100.0 * n as f64 / of.max(1) as f64;
    println!(
        "{name}: {} steps plain, {} ({:.1}%) with the tree; evolved prey still in {:.1}% of the plain steps, predator within 150 in {:.1}%; {} trees forgotten at capacity, at most {} nodes; moves blocked: prey {:.1}%, predator {:.1}%",
        c.plain,
        c.tree,
        pc(c.tree, c.plain),
        pc(c.prey_still, c.plain),
        pc(c.predator_near, c.plain),
        c.clears,
        c.most_nodes,
        pc(c.prey_blocked, c.plain),
        pc(c.predator_blocked, c.plain),
    );
    println!(
        "  distinct snapshots {} ({:.1}% of the tree's steps); cycles of period 2+ in {} episodes, {} ({:.1}%) plain steps after them; {} ({:.1}%) plain steps after settling",
        c.distinct,
        pc(c.distinct, c.tree),
        c.cycles,
        c.after_cycle,
        pc(c.after_cycle, c.plain),
        c.after_settled,
        pc(c.after_settled, c.plain),
    );
}

fn at(setup: Setup, generation: u32) -> Trial {
    let mut trial = Trial::with_setup(Config::default(), 1, setup).expect("valid");
    while trial.generation() < generation {
        trial.step_generation();
    }
    trial
}

fn main() {
    for g in [1, 51] {
        let paper = at(Setup::default(), g);
        count(
            &format!("generation {g}, predators against the rule prey"),
            paper.model(),
            &Side::default(),
            paper.population(),
            paper.starts(),
        );
        let co = at(Setup::Coevolution, g);
        let champion =
            |role| co.history_of(role).expect("both populations")[g as usize - 1].best_chromosome;
        let (predator, prey) = (champion(Role::Predator), champion(Role::Prey));
        count(
            &format!("generation {g}, co-evolution's predators against the prey champion"),
            co.model(),
            &Side::Predator {
                against: PreyController::Evolved(prey),
            },
            co.population_of(Role::Predator).expect("predators"),
            co.starts(),
        );
        count(
            &format!("generation {g}, co-evolution's prey against the predator champion"),
            co.model(),
            &Side::Prey { against: predator },
            co.population_of(Role::Prey).expect("prey"),
            co.starts(),
        );
    }
}
