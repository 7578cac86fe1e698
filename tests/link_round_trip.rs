//! Links round-trip: for random valid configurations, seeds and chromosomes, reading
//! back the link the page writes gives exactly what was written. `parse(run_link(p))`
//! is `p`, and `parse(predator_link(c, start, p))` is `(c, start, p)`, compared by the
//! configuration's canonical JSON and the run fingerprint it starts from, so a `-0`
//! (shared as `-0`) must come back as `-0`, not `0`. Beyond the paper (docs/model.md
//! section 10) `parse(run_link_of(p, setup))` is `(p, setup)` for a prey run against
//! any predator and a co-evolution, and `parse(pair_link(c, prey, start, p))` gives the
//! prey back. Fields that bound each other
//! (`elitism` < `population`, `obstacle_near` ≤ `obstacle_medium`, `start_min_sep` ≤
//! 300 − 2·`robot_radius`) are drawn together, edges and `-0` included, and so are
//! the counts whose product the work limits bound (`steps` is cut to fit them).
#![cfg(not(target_arch = "wasm32"))]

use predator_cga::cga::chromosome::BLOCKS;
use predator_cga::cga::coevolution::Setup;
use predator_cga::cga::experiment::run_fingerprint;
use predator_cga::config::{
    Movement, ARENA_SIZE, D_MAX, MAX_STEPS_PER_EVALUATION, MAX_STEPS_PER_GENERATION,
};
use predator_cga::formats::{
    comparison_link, pair_link, predator_link, run_link, run_link_of, with_origin, Link,
    LinkProblem, Origin, Params, StartChoice,
};
use predator_cga::{Chromosome, Config, FitnessVariant};
use proptest::prelude::*;

/// A float in `lo..=hi`, often one of its edges, `-0` (where 0 is allowed) or `usual`.
fn float(lo: f64, hi: f64, usual: f64) -> BoxedStrategy<f64> {
    let mut specials = vec![lo, hi, usual];
    if lo <= 0.0 && hi >= 0.0 {
        specials.extend([0.0, -0.0]);
    }
    prop_oneof![
        3 => (lo..=hi).boxed(),
        1 => proptest::sample::select(specials).boxed(),
        // Small magnitudes, whose shortest text is in exponent form.
        1 => (-12i32..=-1, 1.0f64..10.0)
            .prop_map(move |(e, m)| (m * 10f64.powi(e)).clamp(lo, hi))
            .boxed(),
    ]
    .boxed()
}

/// A count in `lo..=hi`, often `usual` or an edge.
fn count(lo: u64, hi: u64, usual: u64) -> BoxedStrategy<u64> {
    prop_oneof![
        2 => (lo..=hi).boxed(),
        1 => proptest::sample::select(vec![lo, hi, usual]).boxed(),
    ]
    .boxed()
}

fn movement() -> impl Strategy<Value = Movement> {
    (
        float(-50.0, 50.0, 3.0),
        float(-50.0, 50.0, 0.0),
        float(-180.0, 180.0, 35.0),
    )
        .prop_map(|(forward, left, turn)| Movement {
            forward,
            left,
            turn,
        })
}

/// A valid configuration, every field drawn, related fields drawn within each other's
/// bounds.
fn config() -> impl Strategy<Value = Config> {
    let d = Config::paper();
    let cga = (
        count(2, 10_000, 256),
        count(0, 100_000, 300),
        count(1, 1_000, 10),
        count(1, 100_000, 100),
        float(0.0, 1.0, d.mutation_rate),
        count(0, 10_000, 100),
        count(1, 100_000, 10),
        count(1, 1_000, 5),
        0.0f64..1.0,
        any::<bool>(),
    );
    let world = (
        float(0.0, D_MAX, 405.0),
        float(0.0, 1_000.0, 3.0),
        float(0.0, 50.0, 6.0),
        0.0f64..=1.0,
        float(0.0, 150.0, 25.0),
        0.0f64..=1.0,
        float(0.0, 60.0, 30.0),
        float(0.0, 150.0, 40.0),
    );
    let moves = (
        proptest::array::uniform8(movement()),
        proptest::array::uniform8(movement()),
    );
    (cga, world, moves).prop_map(|(c, w, (predator_moves, prey_moves))| {
        let (population, generations, starts, steps, mutation_rate, fixed, interval, trials) =
            (c.0, c.1, c.2, c.3, c.4, c.5, c.6, c.7);
        let (capture_score, capture_multiplier, robot_radius, sep, near, medium) =
            (w.0, w.1, w.2, w.3, w.4, w.5);
        // Within the other field's bound: 0 and the bound itself are reachable.
        let within = |lo: f64, hi: f64, u: f64| (lo + u * (hi - lo)).clamp(lo, hi);
        let max_sep = ARENA_SIZE - 2.0 * robot_radius;
        // Steps within the work limits of one individual and one generation.
        let episodes = starts.max(fixed).max(1);
        let steps = steps
            .min(MAX_STEPS_PER_EVALUATION / episodes)
            .min(MAX_STEPS_PER_GENERATION / (episodes * population))
            .max(1);
        let mut c = Config {
            population: population as usize,
            generations: generations as u32,
            starts_per_generation: starts as usize,
            steps: steps as u32,
            mutation_rate,
            fixed_positions: fixed as usize,
            fixed_interval: interval as u32,
            trials: trials as u32,
            elitism: ((c.8 * population as f64) as usize).min(population as usize - 1),
            fitness: if c.9 {
                FitnessVariant::Literal
            } else {
                FitnessVariant::Paper
            },
            capture_score,
            capture_multiplier,
            robot_radius,
            start_min_sep: if sep == 1.0 {
                max_sep
            } else {
                within(0.0, max_sep, sep)
            },
            obstacle_near: near,
            obstacle_medium: if medium == 0.0 {
                near
            } else {
                within(near, 150.0, medium)
            },
            target_near: w.6,
            prey_hazard: w.7,
            predator_moves,
            prey_moves,
        };
        // Generations within the run-file bound (src/formats/run_size.rs): halved until it fits.
        while c.generations > 1
            && predator_cga::formats::run_size::check_run_size(&c, &Default::default()).is_err()
        {
            c.generations /= 2;
        }
        c
    })
}

/// Parameters: a random configuration (or the paper's), any seed (or the default).
fn params() -> impl Strategy<Value = Params> {
    let config = prop_oneof![1 => Just(Config::paper()), 4 => config()];
    let seed = prop_oneof![1 => Just(1u64), 1 => Just(u64::MAX), 4 => any::<u64>()];
    (config, seed).prop_map(|(config, seed)| Params { config, seed })
}

fn chromosome() -> impl Strategy<Value = Chromosome> {
    proptest::array::uniform::<_, BLOCKS>(0u8..8)
        .prop_map(|b| Chromosome::from_blocks(b).expect("codes 0-7"))
}

/// The same parameters, bit for bit: the canonical JSON every fingerprint hashes.
fn assert_same(back: &Params, p: &Params, link: &str) {
    assert_eq!(back.seed, p.seed, "{link}");
    assert_eq!(back.config.to_json(), p.config.to_json(), "{link}");
    assert_eq!(
        run_fingerprint(&back.config, back.seed, []),
        run_fingerprint(&p.config, p.seed, []),
        "{link}"
    );
}

/// A start a link of `p` may name: random, or the fixed start `pick` of the way
/// through its fixed start positions (random when it has none).
fn start_of(p: &Params, pick: f64, random: bool) -> StartChoice {
    let n = p.config.fixed_positions as u32;
    if random || n == 0 {
        StartChoice::Random
    } else {
        StartChoice::Fixed(1 + ((pick * f64::from(n)) as u32).min(n - 1))
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn a_run_link_reads_back_as_its_parameters(p in params()) {
        prop_assert!(p.config.validate().is_ok(), "the strategy draws valid configurations");
        let link = run_link(&p);
        let back = Link::parse(&link).unwrap_or_else(|e| panic!("{link} is refused: {e}"));
        prop_assert!(back.names_run());
        prop_assert!(back.chromosome().is_none() && back.start().is_none());
        assert_same(back.params(), &p, &link);
    }

    #[test]
    fn a_predator_link_reads_back_as_its_predator_start_and_world(
        p in params(),
        c in chromosome(),
        pick in 0.0f64..1.0,
        random in any::<bool>(),
    ) {
        let start = start_of(&p, pick, random);
        let link = predator_link(&c, start, &p);
        let back = Link::parse(&link).unwrap_or_else(|e| panic!("{link} is refused: {e}"));
        prop_assert_eq!(back.chromosome(), Some(c));
        prop_assert_eq!(back.versus(), None);
        prop_assert_eq!(back.start(), Some(start));
        assert_same(back.params(), &p, &link);
    }

    /// A comparison (`#c=…&vs=…&start=…`) reads back as both predators, the start they
    /// share and their world.
    #[test]
    fn a_comparison_link_reads_back_as_both_predators_their_start_and_world(
        p in params(),
        c in chromosome(),
        vs in chromosome(),
        pick in 0.0f64..1.0,
        random in any::<bool>(),
    ) {
        let start = start_of(&p, pick, random);
        let link = comparison_link(&c, &vs, start, &p);
        let back = Link::parse(&link).unwrap_or_else(|e| panic!("{link} is refused: {e}"));
        prop_assert_eq!(back.chromosome(), Some(c));
        prop_assert_eq!(back.versus(), Some(vs));
        prop_assert_eq!(back.start(), Some(start));
        assert_same(back.params(), &p, &link);
    }

    #[test]
    fn a_run_link_of_any_setup_reads_back_as_its_parameters_and_setup(
        p in params(),
        against in chromosome(),
        which in 0u8..3,
    ) {
        let setup = match which {
            0 => Setup::default(),
            1 => Setup::prey_against(against),
            _ => Setup::Coevolution,
        };
        let link = run_link_of(&p, &setup);
        let back = Link::parse(&link).unwrap_or_else(|e| panic!("{link} is refused: {e}"));
        prop_assert!(back.names_run());
        // The paper's experiment is written without a mode, and read as none.
        let expected = (which > 0).then_some(setup);
        prop_assert_eq!(back.setup(), expected, "{}", link);
        assert_same(back.params(), &p, &link);
    }

    #[test]
    fn a_pair_link_reads_back_as_its_predator_and_prey(
        p in params(),
        c in chromosome(),
        prey in chromosome(),
    ) {
        let start = StartChoice::Random;
        let link = pair_link(&c, Some(&prey), start, &p);
        let back = Link::parse(&link).unwrap_or_else(|e| panic!("{link} is refused: {e}"));
        prop_assert_eq!(back.chromosome(), Some(c));
        prop_assert_eq!(back.prey(), Some(prey));
        prop_assert_eq!(back.start(), Some(start));
        prop_assert_eq!(back.setup(), None);
        assert_same(back.params(), &p, &link);
    }
}

/// The comparison link's form, as docs/url-format.md gives it.
#[test]
fn a_comparison_link_names_both_predators_then_the_start() {
    let c = Chromosome::parse(&"1573146".repeat(10)[..64]).unwrap();
    let vs = Chromosome::uniform(1);
    let link = comparison_link(&c, &vs, StartChoice::Fixed(3), &Params::paper());
    assert_eq!(link, format!("#c={c}&vs={vs}&start=3"));
    let mut p = Params::paper();
    p.set("seed", "7").unwrap();
    let link = comparison_link(&c, &vs, StartChoice::Random, &p);
    assert_eq!(link, format!("#c={c}&vs={vs}&start=random&seed=7"));
}

/// `vs` without `c`, or one that is not a chromosome, refuses the link, saying why.
#[test]
fn a_comparison_needs_two_chromosomes() {
    let vs = Chromosome::uniform(1);
    let e = Link::parse(&format!("#vs={vs}&start=2")).unwrap_err();
    assert!(
        e.problems().contains(&LinkProblem::VersusWithoutChromosome),
        "{e}"
    );
    assert!(
        e.to_string().contains("'vs' needs a chromosome ('c')"),
        "{e}"
    );
    let e = Link::parse(&format!("#c={vs}&vs=12x")).unwrap_err();
    assert!(matches!(e.problems(), [LinkProblem::Versus(_)]), "{e}");
    assert!(
        e.to_string()
            .starts_with("parameter 'vs' (the predator compared with)"),
        "{e}"
    );
}

#[test]
fn a_mode_needs_what_it_names() {
    let c = "1573146157314615731461573146157314615731461573146157314615731461";
    let refused = |link: &str, needle: &str| {
        let e = Link::parse(link).expect_err(link).to_string();
        assert!(e.contains(needle), "{link}: {e}");
    };
    refused("#mode=prey", "against=64 digits");
    refused(&format!("#against={c}"), "needs mode=prey");
    refused(&format!("#mode=coevolve&against={c}"), "needs mode=prey");
    refused(&format!("#prey={c}"), "needs a predator ('c')");
    refused("#mode=hunt", "'hunt' is not a mode");
    refused(
        &format!("#mode=prey&against={}", &c[..10]),
        "parameter 'against'",
    );
    let ok = Link::parse(&format!("#mode=prey&against={c}&seed=4")).unwrap();
    assert_eq!(ok.setup(), Some(Setup::prey_against(c.parse().unwrap())));
    assert_eq!(ok.params().seed, 4);
    assert_eq!(
        Link::parse("#mode=coevolve").unwrap().setup(),
        Some(Setup::Coevolution)
    );
}

/// Two predators are compared against the rule prey: a comparison link naming a prey is
/// refused, saying why, rather than showing a prey the comparison does not use.
#[test]
fn a_comparison_names_no_prey() {
    let c = Chromosome::uniform(0);
    let vs = Chromosome::uniform(1);
    let e = Link::parse(&format!("#c={c}&vs={vs}&prey={vs}")).unwrap_err();
    assert_eq!(e.problems(), &[LinkProblem::VersusWithPrey], "{e}");
    assert!(e.to_string().contains("against the rule prey"), "{e}");
}

#[test]
fn negative_zero_is_shared_as_minus_zero() {
    let mut p = Params::paper();
    // The paper's predator table has a forward distance of 0 for Rotate-Right (code 4).
    p.set("predator_moves.4.forward", "-0").unwrap();
    p.set("capture_score", "-0").unwrap();
    let link = run_link(&p);
    assert_eq!(link, "#seed=1&capture_score=-0&predator_moves.4.forward=-0");
    let back = Link::parse(&link).unwrap();
    let config = &back.params().config;
    assert!(config.capture_score.is_sign_negative());
    assert!(config.predator_moves[4].forward.is_sign_negative());
    assert_same(back.params(), &p, &link);
    // And it is a change: a link of the paper's settings does not name it.
    assert_eq!(run_link(&Params::paper()), "#seed=1");
}

/// Fields that bound each other read back in any order: the link names them
/// alphabetically, so `elitism` (which must be below `population`) comes first.
#[test]
fn related_fields_read_back_in_the_links_order() {
    let link = "#elitism=300&population=400";
    let back = Link::parse(link).unwrap_or_else(|e| panic!("{link} is refused: {e}"));
    let config = &back.params().config;
    assert_eq!((config.elitism, config.population), (300, 400));
    assert_eq!(
        run_link(back.params()),
        "#seed=1&elitism=300&population=400"
    );
    let again = Link::parse(&run_link(back.params())).unwrap();
    assert_same(again.params(), back.params(), link);
    // And the other way round.
    let swapped = Link::parse("#population=400&elitism=300").unwrap();
    assert_same(swapped.params(), back.params(), link);
}

/// A link to a run's best predator says whose best it was (`generation=4&trial=1`), and
/// reads back with that name; one half of it, one without a `c` or one past the run's
/// end is refused, saying why.
#[test]
fn a_predator_link_keeps_the_generation_and_trial_it_names() {
    let c = Chromosome::uniform(3);
    let origin = Origin {
        generation: 4,
        trial: 1,
    };
    let link = with_origin(
        predator_link(&c, StartChoice::Fixed(3), &Params::default()),
        Some(origin),
    );
    assert_eq!(link, format!("#c={c}&start=3&generation=4&trial=1"));
    let back = Link::parse(&link).expect(&link);
    assert_eq!(back.origin(), Some(origin));
    assert_eq!(back.chromosome(), Some(c));
    assert_eq!(
        origin.to_string(),
        "the best predator of generation 4, trial 1"
    );
    assert_eq!(Link::parse(&format!("#c={c}")).unwrap().origin(), None);
    let refused = |link: &str, problem: LinkProblem, needle: &str| {
        let e = Link::parse(link).expect_err(link);
        assert_eq!(e.problems(), &[problem], "{link}: {e}");
        assert!(e.to_string().contains(needle), "{link}: {e}");
    };
    refused(
        &format!("#c={c}&generation=4"),
        LinkProblem::OriginHalf,
        "give both or neither",
    );
    refused(
        "#generation=4&trial=1",
        LinkProblem::OriginWithoutChromosome,
        "need the chromosome",
    );
    refused(
        &format!("#c={c}&generation=301&trial=1"),
        LinkProblem::OriginPastEnd {
            generation: 301,
            trial: 1,
            generations: 300,
            trials: 5,
        },
        "not in a run of 5 trials of 300 generations",
    );
    refused(
        &format!("#c={c}&generation=four&trial=1"),
        LinkProblem::OriginNumber {
            key: "generation",
            value: "four".into(),
        },
        "'four' is not a whole number",
    );
}
