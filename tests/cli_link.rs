//! The command line reads the page's links: `--link` gives `experiment`, `evaluate` and
//! `replay` the seed, parameters, chromosome and start a link names, with the same code
//! the page uses (`predator_cga::formats::link`); `cga experiment --link L` prints the
//! fingerprint the core's `Experiment` gives for L's parameters, which is the one the
//! page shows for L after Start. `cga link` prints the link for given settings. A flag
//! that gives what the link also gives, or a bad link, is one `error: …` line naming
//! both, with exit 2.
#![cfg(not(target_arch = "wasm32"))]

use predator_cga::cga::fingerprint::hex;
use predator_cga::cga::trial::Trial;
use predator_cga::formats::{Link, Params};
use predator_cga::world::episode::trace_episode;
use predator_cga::{Chromosome, Experiment, Model};

const FORWARDS: &str = "0000000000000000000000000000000000000000000000000000000000000000";

/// The configuration pinned by `golden_fingerprint_small_config` (tests/determinism.rs),
/// as the page's e2e tests spell it.
const GOLDEN_LINK: &str = "#seed=42&population=24&generations=6&starts_per_generation=4&fixed_positions=8&fixed_interval=3&trials=2";

mod common;
use common::cli::{cga, stdout_of};

/// Runs `cga args…`, which must fail with exit 2 and one `error: …` line holding every
/// one of `needles`.
fn refused(args: &[&str], needles: &[&str]) {
    let assert = cga().args(args).assert().code(2);
    let stderr = String::from_utf8_lossy(&assert.get_output().stderr).into_owned();
    assert_eq!(
        stderr.lines().count(),
        1,
        "{args:?}: one line, got {stderr:?}"
    );
    assert!(stderr.starts_with("error: "), "{stderr}");
    for n in needles {
        assert!(stderr.contains(n), "{args:?}: expected {n:?} in {stderr:?}");
    }
}

/// The fingerprint `experiment --link link` prints.
fn experiment_fingerprint(link: &str) -> String {
    let dir = tempfile::tempdir().unwrap();
    let out = stdout_of(&[
        "experiment",
        "--link",
        link,
        "--out",
        dir.path().to_str().unwrap(),
    ]);
    out.lines()
        .find_map(|l| l.strip_prefix("fingerprint "))
        .unwrap_or_else(|| panic!("no fingerprint in {out}"))
        .to_string()
}

/// What the core gives for a link's parameters: the page's `Run` is this `Experiment`.
fn core_fingerprint(link: &str) -> String {
    let p = Link::parse(link).expect("a valid link").params().clone();
    let mut exp = Experiment::new(p.config, p.seed).expect("a valid configuration");
    while !exp.is_done() {
        exp.step_generation();
    }
    hex(exp.fingerprint())
}

#[test]
fn experiment_with_a_link_prints_the_fingerprint_of_the_links_run() {
    assert_eq!(experiment_fingerprint(GOLDEN_LINK), "eb2b0abb4499c314");
    for link in [
        // A fraction, parameters in the alphabetical order Share writes, a whole address.
        "#seed=9&generations=3&mutation_rate=1%2F100&population=12&trials=1&fixed_positions=3",
        "seed=5&generations=2&obstacle_medium=20&obstacle_near=10&population=10&trials=1",
        "http://127.0.0.1:8080/#seed=3&generations=2&population=8&trials=2&fitness=literal",
    ] {
        assert_eq!(
            experiment_fingerprint(link),
            core_fingerprint(link),
            "{link}"
        );
    }
}

#[test]
fn cga_link_prints_the_link_that_sets_up_the_same_run() {
    let printed = stdout_of(&[
        "link",
        "--seed",
        "42",
        "--trials",
        "2",
        "--generations",
        "6",
        "--set",
        "population=24",
        "--set",
        "starts_per_generation=4",
        "--set",
        "fixed_positions=8",
        "--set",
        "fixed_interval=3",
    ]);
    let link = printed.trim_end();
    assert_eq!(printed.lines().count(), 1);
    assert_eq!(
        link,
        "#seed=42&fixed_interval=3&fixed_positions=8&generations=6&population=24&starts_per_generation=4&trials=2"
    );
    assert_eq!(
        Link::parse(link).unwrap().params(),
        Link::parse(GOLDEN_LINK).unwrap().params()
    );
    assert_eq!(stdout_of(&["link"]), "#seed=1\n");
    let m = stdout_of(&["link", "--set", "mutation_rate=1/150"]);
    let p = Link::parse(&m).unwrap().params().clone();
    assert_eq!(p.config.mutation_rate, 1.0 / 150.0);
}

#[test]
fn cga_link_with_a_chromosome_prints_the_predator_link() {
    let link = stdout_of(&["link", "--chromosome", FORWARDS, "--start", "3"]);
    assert_eq!(link, format!("#c={FORWARDS}&start=3\n"));
    let link = stdout_of(&["link", "--chromosome", FORWARDS, "--seed", "7"]);
    assert_eq!(link, format!("#c={FORWARDS}&start=1&seed=7\n"));
    let link = stdout_of(&["link", "--chromosome", FORWARDS, "--start", "random"]);
    assert_eq!(link, format!("#c={FORWARDS}&start=random\n"));
    refused(
        &[
            "link",
            "--chromosome",
            FORWARDS,
            "--start",
            "9",
            "--set",
            "fixed_positions=8",
        ],
        &["--start", "9", "fixed_positions=8"],
    );
    refused(
        &["link", "--chromosome", FORWARDS, "--start", "x"],
        &["--start", "'x'"],
    );
    refused(
        &["link", "--chromosome", "12"],
        &["--chromosome", "64 octal digits"],
    );
}

#[test]
fn replay_with_a_predator_link_replays_from_the_links_fixed_start() {
    let link = format!("#c={FORWARDS}&start=3&seed=5&fixed_positions=4");
    let from_link = stdout_of(&["replay", "--link", &link]);
    // The episode of fixed start 3 of seed 5's first trial, as the page replays it.
    let p = Link::parse(&link).unwrap().params().clone();
    let model = Model::new(&p.config);
    let start = Trial::new(p.config, p.seed).unwrap().fixed_starts()[2];
    let trace = trace_episode(&model, &Chromosome::uniform(0), &start);
    assert_eq!(from_link.lines().count(), 1 + trace.len());
    let first: Vec<&str> = from_link.lines().nth(1).unwrap().split(',').collect();
    assert_eq!(first[1], trace[0].predator.position.x.to_string());
    assert_eq!(first[8], trace[0].prey.position.x.to_string());
    let last: Vec<&str> = from_link.lines().last().unwrap().split(',').collect();
    assert_eq!(last[12], trace.last().unwrap().distance.to_string());
    // Without a start the page replays from fixed start 1, and so does the CLI.
    let first = stdout_of(&["replay", "--link", &format!("#c={FORWARDS}&seed=5")]);
    let one = stdout_of(&["replay", "--link", &format!("#c={FORWARDS}&seed=5&start=1")]);
    assert_eq!(first, one);
}

#[test]
fn evaluate_with_a_link_uses_its_chromosome_seed_and_parameters() {
    let link = format!("#c={FORWARDS}&start=2&seed=5&steps=30");
    let from_link = stdout_of(&["evaluate", "--link", &link, "--positions", "4"]);
    let by_hand = stdout_of(&[
        "evaluate",
        "--chromosome",
        FORWARDS,
        "--seed",
        "5",
        "--set",
        "steps=30",
        "--positions",
        "4",
    ]);
    assert_eq!(from_link, by_hand);
}

#[test]
fn a_flag_that_gives_what_the_link_gives_is_refused_naming_both() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let out = out.to_str().unwrap();
    let run = "#seed=42&population=24&trials=1";
    refused(
        &["experiment", "--link", run, "--seed", "3", "--out", out],
        &["--seed 3", "--link", "seed=42"],
    );
    refused(
        &[
            "experiment",
            "--link",
            run,
            "--set",
            "population=30",
            "--out",
            out,
        ],
        &["--set population=30", "--link", "population=24"],
    );
    refused(
        &["experiment", "--link", run, "--trials", "2", "--out", out],
        &["--trials 2", "--link", "trials=1"],
    );
    let predator = format!("#c={FORWARDS}&start=2");
    refused(
        &["replay", "--link", &predator, "--chromosome", FORWARDS],
        &["--chromosome", "--link"],
    );
    refused(
        &[
            "replay",
            "--link",
            &predator,
            "--start",
            "50,50,0,200,200,0",
        ],
        &["--start", "--link", "start=2"],
    );
    assert!(!std::path::Path::new(out).exists(), "nothing is written");
    // What the link does not name, a flag may add.
    let more = stdout_of(&[
        "evaluate",
        "--link",
        &predator,
        "--set",
        "steps=10",
        "--positions",
        "1",
    ]);
    assert!(more.contains("# fitness"), "{more}");
}

#[test]
fn a_bad_link_is_refused_naming_each_problem() {
    refused(
        &[
            "experiment",
            "--link",
            "#population=1&seed=x",
            "--out",
            "/nonexistent/x",
        ],
        &["--link", "population: 1 is out of range", "seed: 'x'"],
    );
    refused(
        &["replay", "--link", "#c=123"],
        &["--link", "the chromosome", "64 octal digits"],
    );
    refused(
        &["replay", "--link", &format!("#c={FORWARDS}&start=random")],
        &["start=random", "--start"],
    );
    refused(&["replay", "--link", "#seed=3"], &["--chromosome"]);
    refused(
        &["evaluate", "--link", "#colour=red", "--positions", "1"],
        &["--link", "'colour' is not a parameter"],
    );
}

#[test]
fn set_reads_parameters_as_links_do() {
    // The same text for the same parameter, link or --set.
    let mut p = Params::paper();
    p.assign("mutation_rate", "1/300").unwrap();
    let link = Link::parse("#mutation_rate=1/300").unwrap();
    assert_eq!(link.params().config, p.config);
    refused(
        &["link", "--set", "mutation_rate=1/x"],
        &["--set mutation_rate=1/x", "fraction like 1/300"],
    );
    refused(&["link", "--set", "seed=4"], &["--set seed=4", "--seed"]);
}

#[test]
fn a_comparison_link_replays_or_evaluates_the_predator_pick_names() {
    const ROTATE: &str = "4444444444444444444444444444444444444444444444444444444444444444";
    let pair = format!("#c={FORWARDS}&vs={ROTATE}&start=2&seed=5");
    // Each pick is the replay of that predator's own link.
    for (pick, digits) in [("c", FORWARDS), ("vs", ROTATE)] {
        let picked = stdout_of(&["replay", "--link", &pair, "--pick", pick]);
        let alone = stdout_of(&["replay", "--link", &format!("#c={digits}&start=2&seed=5")]);
        assert_eq!(picked, alone, "--pick {pick}");
        let scored = stdout_of(&[
            "evaluate",
            "--link",
            &pair,
            "--pick",
            pick,
            "--positions",
            "3",
        ]);
        let by_hand = stdout_of(&[
            "evaluate",
            "--chromosome",
            digits,
            "--seed",
            "5",
            "--positions",
            "3",
        ]);
        assert_eq!(scored, by_hand, "--pick {pick}");
    }
    // Two predators and no pick: refused, not the first one silently.
    refused(&["replay", "--link", &pair], &["--pick c", "--pick vs"]);
    refused(
        &["evaluate", "--link", &pair, "--positions", "3"],
        &["--pick"],
    );
    // A pick without two predators to pick from.
    refused(
        &[
            "replay",
            "--link",
            &format!("#c={FORWARDS}"),
            "--pick",
            "vs",
        ],
        &["--pick vs", "comparison link"],
    );
}
