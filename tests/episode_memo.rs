//! Remembered episodes (`memo::EpisodeMemo`, through `evaluation::Evaluator`) change no
//! result, and are really used: an individual that agrees with an earlier one on every
//! state that earlier episode visited gets exactly the outcome that simulating it would
//! give, including once the tree is full and grown again, and across evaluations that
//! share starts; one that parts from an earlier episode part-way simulates only the
//! steps after it parts; and in a population of near-copies, or a second pass over the
//! same population, the memo does answer (docs/model.md section 6, "Remembered
//! episodes").

use predator_cga::cga::evaluation::{evaluate, evaluate_as, Evaluation, Evaluator};
use predator_cga::cga::memo::EpisodeMemo;
use predator_cga::cga::operators::{mutate, random_chromosome};
use predator_cga::cga::random::trial_rng;
use predator_cga::cga::side::{for_prey, Side};
use predator_cga::config::FitnessVariant;
use predator_cga::world::episode::{
    run_episode, run_match, trace_episode, EpisodeOutcome, EvolvedPrey, PreyController, PreyPolicy,
    RulePrey, Simulation,
};
use predator_cga::world::geometry::Pose;
use predator_cga::{Chromosome, Config, Model, Start};
use rand::RngCore;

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

/// Evaluates `population` with `ev` and checks every result against plain
/// simulation, bit for bit; returns how many episodes the memo answered.
fn check(model: &Model, population: &[Chromosome], starts: &[Start], ev: &mut Evaluator) -> u64 {
    let plain: Vec<Evaluation> = population
        .iter()
        .map(|c| evaluate(model, c, starts))
        .collect();
    let mut out = vec![Evaluation::default(); population.len()];
    let before = ev.memo_hits();
    ev.evaluate(model, population, starts, &mut out);
    for (i, (a, b)) in plain.iter().zip(&out).enumerate() {
        assert_eq!(a, b, "individual {i}");
        assert_eq!(a.fitness.to_bits(), b.fitness.to_bits(), "individual {i}");
    }
    ev.memo_hits() - before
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
            let hits = check(&model, &pop, &starts, ev);
            // 50 near-copies of each parent share most of their episodes.
            let episodes = (pop.len() * starts.len()) as u64;
            assert!(
                hits >= episodes / 2,
                "seed {seed}: {hits} of {episodes} remembered"
            );
            check(&model, &related_population(150, seed + 10), &starts, ev);
        }
    }
}

#[test]
fn a_second_pass_is_answered_from_memory() {
    // Fewer individuals than a bucket holds, so nothing gives way: every episode of the
    // second pass was remembered by the first.
    let model = Model::new(&Config::default());
    let mut rng = trial_rng(11);
    let starts: Vec<Start> = (0..3).map(|_| model.draw_start(&mut rng)).collect();
    let pop: Vec<Chromosome> = (0..100).map(|_| random_chromosome(&mut rng)).collect();
    for ev in [&mut Evaluator::single_threaded(), &mut Evaluator::default()] {
        ev.forget(starts.len());
        let first = check(&model, &pop, &starts, ev);
        assert!(first < 300);
        assert_eq!(check(&model, &pop, &starts, ev), 300);
        // Forgetting starts over: the first pass is run again as it was.
        ev.forget(starts.len());
        assert_eq!(check(&model, &pop, &starts, ev), first);
    }
}

#[test]
fn a_full_memory_still_gives_exact_outcomes() {
    // More episodes than one start's tree keeps, in pieces, as the browser evaluates
    // them: the tree is forgotten and grown again, and every outcome stays exact.
    let model = Model::new(&Config::default());
    let mut rng = trial_rng(9);
    let starts = vec![model.draw_start(&mut rng)];
    let pop: Vec<Chromosome> = (0..2500).map(|_| random_chromosome(&mut rng)).collect();
    let mut ev = Evaluator::single_threaded();
    ev.forget(1);
    for chunk in pop.chunks(300) {
        check(&model, chunk, &starts, &mut ev);
    }
    check(&model, &pop[..300], &starts, &mut ev);
    // The same through one memo, watching its size.
    let mut memo = EpisodeMemo::default();
    let (mut regrown, mut last) = (0, 0);
    let more: Vec<Chromosome> = (0..4000).map(|_| random_chromosome(&mut rng)).collect();
    for c in pop.iter().chain(&more) {
        let o = memo.run(&model, c, &starts[0]);
        let plain = run_episode(&model, c, &starts[0]);
        assert_eq!(o, plain);
        assert_eq!(o.score.to_bits(), plain.score.to_bits());
        assert!(memo.nodes() <= EpisodeMemo::NODE_CAPACITY + 64);
        regrown += usize::from(memo.nodes() < last);
        last = memo.nodes();
    }
    assert!(regrown > 0, "the tree never filled up ({last} nodes)");
}

/// The steps at which `c`'s episode from `start` first meets each state, in order
/// (0-based: the step acts in that state).
fn first_visits(model: &Model, c: &Chromosome, start: &Start) -> Vec<(usize, u32)> {
    let mut seen = 0u64;
    let mut out = Vec::new();
    for r in trace_episode(model, c, start) {
        let s = r.percept.state();
        if seen & (1 << s) == 0 {
            seen |= 1 << s;
            out.push((s, r.t - 1));
        }
    }
    out
}

#[test]
fn an_individual_that_parts_late_runs_only_the_rest() {
    // Two individuals that agree on the states an episode meets up to step t run the
    // same first t steps: the second resumes the first's episode there (the tree of
    // episodes), simulating only its own rest, and still gets the exact outcome.
    let model = Model::new(&Config::default());
    let mut rng = trial_rng(21);
    let mut checked = 0;
    while checked < 40 {
        let a = random_chromosome(&mut rng);
        let start = model.draw_start(&mut rng);
        let visits = first_visits(&model, &a, &start);
        let Some(&(state, t)) = visits.get(2) else {
            continue;
        };
        let mut b = a;
        b.set_action(
            state,
            (a.action(state) + 1 + (rng.next_u32() % 7) as u8) % 8,
        );
        let mut alone = EpisodeMemo::default();
        alone.run(&model, &b, &start);
        let mut memo = EpisodeMemo::default();
        memo.run(&model, &a, &start);
        let before = memo.steps();
        let o = memo.run(&model, &b, &start);
        assert_eq!(o, run_episode(&model, &b, &start));
        assert_eq!(memo.steps() - before, alone.steps() - u64::from(t));
        assert_eq!(memo.hits(), 0);
        // And each is now remembered whole.
        memo.run(&model, &a, &start);
        memo.run(&model, &b, &start);
        assert_eq!(memo.hits(), 2);
        checked += 1;
    }
}

#[test]
fn remembered_outcomes_are_exact_on_either_side() {
    // Predators against an evolved prey, and prey against a predator: the tree branches
    // on the evolving side's own states, and its outcomes equal plain simulation.
    let model = Model::new(&Config::default());
    let mut rng = trial_rng(31);
    let starts: Vec<Start> = (0..3).map(|_| model.draw_start(&mut rng)).collect();
    let opponent = random_chromosome(&mut rng);
    for side in [
        Side::Predator {
            against: PreyController::Evolved(opponent),
        },
        Side::Prey { against: opponent },
    ] {
        let pop = related_population(120, 40);
        let plain: Vec<Evaluation> = pop
            .iter()
            .map(|c| evaluate_as(&model, &side, c, &starts))
            .collect();
        let mut ev = Evaluator::single_threaded();
        ev.forget(starts.len());
        let mut out = vec![Evaluation::default(); pop.len()];
        ev.evaluate_as(&model, &side, &pop, &starts, &mut out);
        for (i, (a, b)) in plain.iter().zip(&out).enumerate() {
            assert_eq!(a, b, "{side:?} individual {i}");
            assert_eq!(a.fitness.to_bits(), b.fitness.to_bits());
        }
        assert!(ev.memo_hits() > 0);
    }
}

/// A predator that always backs away from a prey that turns on the spot: the predator
/// reaches the wall and stays there, the prey never keeps its pose (so the episode never
/// freezes), and from some step on the two are too far apart to come nearer than their
/// closest in the steps left (`Simulation::settled`). The tree stops there, on either
/// side, with the outcome the whole episode reaches, bit for bit.
#[test]
fn a_settled_episode_stops_early_with_the_whole_episodes_outcome() {
    let model = Model::new(&Config::default());
    let backs = Chromosome::uniform(1); // Backwards, in every state
    let turns = Chromosome::uniform(5); // Rotate-Left
    let start = Start::from_degrees([110.0, 150.0, 0.0, 215.0, 150.0, 90.0]);
    let (whole, _) = run_match(&model, &backs, EvolvedPrey(turns), &start);
    assert_eq!(whole.captured_at, None);
    // Plain, it runs every step.
    let mut sim = Simulation::against(&model, &start, EvolvedPrey(turns));
    let mut settled_at = None;
    while !sim.finished(&model) {
        let before = (sim.predator, sim.prey);
        sim.advance(&model, &backs);
        assert!(!sim.froze(before));
        if settled_at.is_none() && sim.settled(&model) {
            settled_at = Some(sim.t);
        }
    }
    assert_eq!(sim.t, model.steps);
    let settled_at = settled_at.expect("the episode settles before its last step");
    assert!(settled_at < model.steps);
    for (side, individual) in [
        (
            Side::Predator {
                against: PreyController::Evolved(turns),
            },
            backs,
        ),
        (Side::Prey { against: backs }, turns),
    ] {
        let mut memo = EpisodeMemo::default();
        let o = memo.run_as(&model, &side, &individual, &start);
        let (plain, _) = side.run(&model, &individual, &start);
        assert_eq!(o, plain, "{side:?}");
        assert_eq!(o.score.to_bits(), plain.score.to_bits(), "{side:?}");
        assert_eq!(o.closest.to_bits(), whole.closest.to_bits(), "{side:?}");
        assert_eq!(memo.steps(), u64::from(settled_at), "{side:?}");
    }
}

/// Once an episode is settled, nothing after it changes its outcome: on random
/// predators and prey from random starts, run on to the last step, the closest
/// distance and the score keep their bits and no capture comes. Also with moves four
/// times as long (fewer steps left are needed to settle) and with the literal fitness.
#[test]
fn nothing_changes_after_an_episode_settles() {
    let mut settled = 0;
    for (scale, fitness) in [
        (1.0, FitnessVariant::Paper),
        (4.0, FitnessVariant::Paper),
        (1.0, FitnessVariant::Literal),
    ] {
        let mut config = Config::default();
        for m in config
            .predator_moves
            .iter_mut()
            .chain(config.prey_moves.iter_mut())
        {
            m.forward *= scale;
            m.left *= scale;
        }
        config.fitness = fitness;
        let model = Model::new(&config);
        let mut rng = trial_rng(77);
        for _ in 0..400 {
            let predator = random_chromosome(&mut rng);
            let prey = random_chromosome(&mut rng);
            let start = model.draw_start(&mut rng);
            let mut sim = Simulation::against(&model, &start, EvolvedPrey(prey));
            let mut at = None;
            while !sim.finished(&model) {
                sim.advance(&model, &predator);
                match at {
                    None if sim.settled(&model) => {
                        at = Some((sim.score.value().to_bits(), sim.closest.to_bits()));
                        settled += 1;
                    }
                    Some(o) => {
                        assert!(!sim.captured);
                        assert_eq!((sim.score.value().to_bits(), sim.closest.to_bits()), o);
                    }
                    None => {}
                }
            }
        }
    }
    assert!(settled > 100, "only {settled} episodes settled");
}

/// Two robots driving straight at each other are not settled while they could still
/// come nearer than their closest in the steps left, however little.
#[test]
fn robots_that_can_still_close_in_are_not_settled() {
    let model = Model::new(&Config::default());
    let start = Start::from_degrees([40.0, 150.0, 0.0, 260.0, 150.0, 180.0]);
    let mut sim = Simulation::against(&model, &start, EvolvedPrey(Chromosome::uniform(0)));
    // Both drive Forwards from 220 apart; the closest so far is the distance now.
    sim.t = model.steps - 20;
    sim.closest = sim.distance;
    assert!(!sim.settled(&model));
    // Farther than the closest by just under the most 20 steps can close: not settled.
    let most = 20.0 * (6.0f64.hypot(0.1) + 5.0f64.hypot(0.05));
    sim.closest = sim.distance - most + 1e-3;
    assert!(!sim.settled(&model));
    // By a little more than that (the margin is far below 1e-3): settled.
    sim.closest = sim.distance - most - 1e-3;
    assert!(sim.settled(&model));
    // With one step more left, not.
    sim.t -= 1;
    assert!(!sim.settled(&model));
}

/// Runs the episode of `predator` against `prey` from `start` to its last step, with
/// no shortcut, and returns the step after which it first led back to the pose pair of
/// two steps before, bit for bit (the cycle of `Simulation::returned_to`), if that came
/// before the episode froze or settled, and the whole episode's outcome. Nothing
/// changes after that step: no capture comes, and the score and the closest distance
/// keep their bits.
fn two_step_cycle<P: PreyPolicy>(
    model: &Model,
    predator: &Chromosome,
    prey: P,
    start: &Start,
) -> (Option<u32>, EpisodeOutcome) {
    let same = |a: &(Pose, Pose), b: &(Pose, Pose)| a.0.same_bits(&b.0) && a.1.same_bits(&b.1);
    let mut sim = Simulation::against(model, start, prey);
    let mut poses = vec![(sim.predator, sim.prey)];
    let mut cycle: Option<(u32, (u64, u64))> = None;
    let mut ended_before = false;
    while !sim.finished(model) {
        sim.advance(model, predator);
        poses.push((sim.predator, sim.prey));
        let n = poses.len();
        let now = (sim.score.value().to_bits(), sim.closest.to_bits());
        match cycle {
            Some((_, then)) => {
                assert!(!sim.captured);
                assert_eq!(now, then);
            }
            None if ended_before => {}
            None if sim.froze(poses[n - 2]) || sim.settled(model) => ended_before = true,
            None if n >= 3 && same(&poses[n - 1], &poses[n - 3]) => cycle = Some((sim.t, now)),
            None => {}
        }
    }
    (cycle.map(|c| c.0), sim.outcome())
}

/// An episode that leads back to the poses of two steps before (a predator turning
/// left, then right by as much, back to its heading's very bits, while the prey rests:
/// one random episode in seven) repeats those two steps to its end. A predator's tree
/// stops at that step, against the rule prey and an evolved one, with the outcome the
/// whole episode reaches, bit for bit. The tree of an evolving prey does not look for
/// these cycles (`Player::CYCLES`: they are rare in its episodes) and runs on to the
/// same outcome.
#[test]
fn a_two_step_cycle_stops_the_tree_with_the_whole_episodes_outcome() {
    let model = Model::new(&Config::default());
    let mut rng = trial_rng(3);
    let mut cycles = [0; 2];
    for _ in 0..300 {
        let predator = random_chromosome(&mut rng);
        let prey = random_chromosome(&mut rng);
        let start = model.draw_start(&mut rng);
        let rule = two_step_cycle(&model, &predator, RulePrey, &start);
        let evolved = two_step_cycle(&model, &predator, EvolvedPrey(prey), &start);
        for (k, (side, individual, (at, whole))) in [
            (
                Side::Predator {
                    against: PreyController::Rule,
                },
                predator,
                rule,
            ),
            (
                Side::Predator {
                    against: PreyController::Evolved(prey),
                },
                predator,
                evolved,
            ),
            (
                Side::Prey { against: predator },
                prey,
                (evolved.0, for_prey(&model, evolved.1)),
            ),
        ]
        .into_iter()
        .enumerate()
        {
            let Some(at) = at else { continue };
            cycles[k.min(1)] += 1;
            let mut memo = EpisodeMemo::default();
            let o = memo.run_as(&model, &side, &individual, &start);
            assert_eq!(o, whole, "{side:?}");
            assert_eq!(o.score.to_bits(), whole.score.to_bits(), "{side:?}");
            assert_eq!(o.closest.to_bits(), whole.closest.to_bits(), "{side:?}");
            let stops = !matches!(side, Side::Prey { .. });
            assert_eq!(memo.steps() == u64::from(at), stops, "{side:?}");
            assert_eq!(side.run(&model, &individual, &start).0, whole, "{side:?}");
        }
    }
    // Against the rule prey, and both ways against an evolved prey.
    assert!(cycles[0] > 20 && cycles[1] > 10, "{cycles:?}");
}
