//! The `cga` command line as a user meets it: what `experiment` writes (file names,
//! CSV headers, row counts, a run.json whose fingerprint matches the printed one),
//! that a seed reproduces a run, what `evaluate` and `replay` print, and that every
//! kind of bad argument ends with a message naming the problem and a non-zero exit,
//! never a panic. `--set` reads values as the page's links do (`1/300`), and `run.json`
//! is the page's run file, so the page opens it.
#![cfg(not(target_arch = "wasm32"))]

use predator_cga::formats::RunFile;
use predicates::prelude::*;
use std::path::Path;

const FORWARDS: &str = "0000000000000000000000000000000000000000000000000000000000000000";

mod common;
use common::cli::{cga, fails_with};

/// A small experiment: 2 trials × 4 generations of 16 individuals, 5 fixed positions.
fn small_experiment(out: &Path, seed: u64) -> String {
    let assert = cga()
        .args(["experiment", "--trials", "2", "--generations", "4"])
        .args(["--seed", &seed.to_string()])
        .args(["--set", "population=16", "--set", "fixed_positions=5"])
        .arg("--out")
        .arg(out)
        .assert()
        .success();
    String::from_utf8(assert.get_output().stdout.clone()).expect("utf-8 output")
}

/// The 16 hex digits after "fingerprint " on standard output.
fn printed_fingerprint(stdout: &str) -> String {
    let line = stdout
        .lines()
        .find_map(|l| l.strip_prefix("fingerprint "))
        .unwrap_or_else(|| panic!("no fingerprint line in {stdout:?}"));
    line.trim().to_string()
}

fn is_hex16(s: &str) -> bool {
    s.len() == 16
        && s.chars()
            .all(|c| c.is_ascii_hexdigit() && !c.is_ascii_uppercase())
}

#[test]
fn experiment_writes_the_four_files() {
    let dir = tempfile::tempdir().unwrap();
    let stdout = small_experiment(dir.path(), 1);

    let fixed = std::fs::read_to_string(dir.path().join("fixed.csv")).unwrap();
    let mut lines = fixed.lines();
    assert_eq!(
        lines.next(),
        Some(
            "trial,seed,generation,mean,best,capture_rate,best_capture_rate,mean_steps_to_capture"
        )
    );
    // Fixed evaluations at generation 0 and at the last generation, per trial.
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 2 * 2, "{fixed}");
    assert!(rows.iter().all(|r| r.len() == 8));
    let keys: Vec<(&str, &str, &str)> = rows.iter().map(|r| (r[0], r[1], r[2])).collect();
    assert_eq!(
        keys,
        [
            ("0", "1", "0"),
            ("0", "1", "4"),
            ("1", "2", "0"),
            ("1", "2", "4")
        ],
        "trial k uses seed + k"
    );

    let generations = std::fs::read_to_string(dir.path().join("generations.csv")).unwrap();
    let mut lines = generations.lines();
    assert_eq!(
        lines.next(),
        Some("trial,generation,mean,best,capture_rate,best_chromosome")
    );
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 2 * 5, "generations 0..=4 of 2 trials");
    for r in &rows {
        assert_eq!(r.len(), 6);
        assert_eq!(r[5].len(), 64, "a chromosome is 64 octal digits");
        let mean: f64 = r[2].parse().unwrap();
        let best: f64 = r[3].parse().unwrap();
        assert!(mean <= best);
    }

    let svg = std::fs::read_to_string(dir.path().join("figure5.svg")).unwrap();
    assert!(svg.starts_with("<svg"));
    assert!(svg.contains("GENERATIONS") && svg.contains("FITNESS"));

    let run: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("run.json")).unwrap())
            .expect("run.json is JSON");
    let fingerprint = run["fingerprint"].as_str().expect("a fingerprint string");
    assert!(is_hex16(fingerprint), "{fingerprint}");
    assert_eq!(fingerprint, printed_fingerprint(&stdout));
    assert_eq!(run["seed"], 1);
    assert_eq!(run["config"]["population"], 16);
    assert_eq!(run["config"]["trials"], 2);
    assert_eq!(run["config"]["generations"], 4);
    let trials = run["trials"].as_array().unwrap();
    assert_eq!(trials.len(), 2);
    assert_eq!(trials[1]["seed"], 2);
    assert!(is_hex16(trials[1]["fingerprint"].as_str().unwrap()));

    assert!(stdout.contains("capture rate"), "{stdout}");
}

#[test]
fn a_seed_reproduces_a_run_and_another_seed_does_not() {
    let dir = tempfile::tempdir().unwrap();
    let a = printed_fingerprint(&small_experiment(&dir.path().join("a"), 7));
    let b = printed_fingerprint(&small_experiment(&dir.path().join("b"), 7));
    let c = printed_fingerprint(&small_experiment(&dir.path().join("c"), 8));
    assert_eq!(a, b);
    assert_ne!(a, c);
    let csv = |d: &str| std::fs::read_to_string(dir.path().join(d).join("generations.csv"));
    assert_eq!(csv("a").unwrap(), csv("b").unwrap());
}

#[test]
fn the_trials_flag_overrides_set() {
    let dir = tempfile::tempdir().unwrap();
    cga()
        .args(["experiment", "--trials", "1", "--generations", "1"])
        .args(["--set", "trials=3", "--set", "population=8"])
        .args(["--set", "fixed_positions=2", "--fitness", "literal"])
        .arg("--out")
        .arg(dir.path())
        .assert()
        .success();
    let run: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("run.json")).unwrap())
            .unwrap();
    assert_eq!(run["config"]["trials"], 1);
    assert_eq!(run["config"]["fitness"], "literal");
}

#[test]
fn set_takes_a_fraction_as_links_do() {
    let dir = tempfile::tempdir().unwrap();
    cga()
        .args(["experiment", "--trials", "1", "--generations", "1"])
        .args(["--set", "population=8", "--set", "fixed_positions=2"])
        .args([
            "--set",
            "mutation_rate=1/300",
            "--set",
            "predator_moves.4.forward=-0",
        ])
        .arg("--out")
        .arg(dir.path())
        .assert()
        .success();
    let run: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("run.json")).unwrap())
            .unwrap();
    assert_eq!(run["config"]["mutation_rate"], 1.0 / 300.0);
    let forward = run["config"]["predator_moves"][4]["forward"]
        .as_f64()
        .unwrap();
    assert!(forward == 0.0 && forward.is_sign_negative(), "-0 is kept");
}

#[test]
fn run_json_is_a_run_file_the_page_opens() {
    let dir = tempfile::tempdir().unwrap();
    let stdout = small_experiment(dir.path(), 3);
    let text = std::fs::read_to_string(dir.path().join("run.json")).unwrap();
    let file = RunFile::parse(&text).unwrap_or_else(|e| panic!("run.json does not open: {e}"));
    assert_eq!(file.fingerprint, printed_fingerprint(&stdout));
    assert!(file.complete);
    assert_eq!(file.trials.len(), 2);
    assert!(file.trials.iter().all(|t| t.history.len() == 5));
    // Its records are those of generations.csv.
    let csv = std::fs::read_to_string(dir.path().join("generations.csv")).unwrap();
    for row in csv.lines().skip(1) {
        let f: Vec<&str> = row.split(',').collect();
        let (t, g): (usize, usize) = (f[0].parse().unwrap(), f[1].parse().unwrap());
        assert_eq!(file.trials[t].history[g].best_chromosome.to_string(), f[5]);
    }
}

/// Summary lines of `evaluate` are `#` comments after the CSV.
fn evaluate_rows(stdout: &str) -> (Vec<&str>, Vec<&str>) {
    stdout.lines().partition(|l| !l.starts_with('#'))
}

#[test]
fn evaluate_from_drawn_positions() {
    let out = cga()
        .args([
            "evaluate",
            "--chromosome",
            FORWARDS,
            "--positions",
            "7",
            "--seed",
            "3",
        ])
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let out = String::from_utf8(out).unwrap();
    let (rows, summary) = evaluate_rows(&out);
    assert_eq!(rows[0], "start,captured,steps,score");
    assert_eq!(rows.len(), 1 + 7);
    for (i, r) in rows[1..].iter().enumerate() {
        let f: Vec<&str> = r.split(',').collect();
        assert_eq!(f[0], i.to_string());
        assert!(f[1] == "true" || f[1] == "false");
        let steps: u32 = f[2].parse().unwrap();
        assert!((1..=100).contains(&steps));
        let _: f64 = f[3].parse().unwrap();
    }
    let summary = summary.join("\n");
    for word in ["fitness", "capture rate", "mean steps to capture"] {
        assert!(summary.contains(word), "{summary}");
    }
}

#[test]
fn evaluate_from_a_starts_file() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("starts.csv");
    std::fs::write(
        &file,
        "px,py,ph,qx,qy,qh\n50,50,45,160,180,0\n150,150,0,250,250,180\n",
    )
    .unwrap();
    let out = cga()
        .args(["evaluate", "--chromosome", FORWARDS, "--starts"])
        .arg(&file)
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let out = String::from_utf8(out).unwrap();
    let (rows, summary) = evaluate_rows(&out);
    assert_eq!(rows.len(), 1 + 2, "{out}");
    assert!(summary.iter().any(|l| l.contains("of 2")), "{out}");
}

#[test]
fn replay_prints_a_trace() {
    let out = cga()
        .args(["replay", "--chromosome", FORWARDS])
        .args(["--start", "50,50,45,250,250,0"])
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let out = String::from_utf8(out).unwrap();
    let mut lines = out.lines();
    assert_eq!(
        lines.next(),
        Some("t,px,py,ph,obstacle,target,state,action,qx,qy,qh,prey_action,distance,captured")
    );
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert!(!rows.is_empty() && rows.len() <= 100, "{} rows", rows.len());
    for (i, r) in rows.iter().enumerate() {
        assert_eq!(r.len(), 14);
        assert_eq!(r[0], (i + 1).to_string());
        assert_eq!(r[7], "Forwards", "an all-Forwards controller");
        let heading: f64 = r[3].parse().unwrap();
        assert!((0.0..360.0).contains(&heading));
    }
}

#[test]
fn bad_arguments_are_named() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let out = out.to_str().unwrap();
    fails_with(&["experiment", "--out", out, "--bogus"], "--bogus");
    fails_with(&["experiment"], "--out");
    fails_with(
        &["experiment", "--out", out, "--set", "populaton=3"],
        "no parameter 'populaton'; did you mean 'population'",
    );
    fails_with(
        &["experiment", "--out", out, "--set", "population"],
        "NAME=VALUE",
    );
    fails_with(
        &["experiment", "--out", out, "--set", "population=1"],
        "population: 1 is out of range",
    );
    fails_with(
        &["experiment", "--out", out, "--set", "mutation_rate=x"],
        "not a number",
    );
    fails_with(
        &["experiment", "--out", out, "--trials", "0"],
        "trials: 0 is out of range",
    );
    fails_with(
        &["experiment", "--out", out, "--trials", "-1"],
        "invalid value '-1' for '--trials",
    );
    fails_with(&["experiment", "--out", out, "--fitness", "best"], "best");
    assert!(
        !Path::new(out).exists(),
        "nothing is written for a bad argument"
    );

    fails_with(
        &["evaluate", "--chromosome", "123", "--positions", "3"],
        "64 octal digits",
    );
    let bad_char = format!("{}8", &FORWARDS[..63]);
    fails_with(
        &["evaluate", "--chromosome", &bad_char, "--positions", "3"],
        "character 64 is '8'",
    );
    fails_with(&["evaluate", "--chromosome", FORWARDS], "--starts");
    fails_with(
        &["evaluate", "--chromosome", FORWARDS, "--positions", "0"],
        "--positions 0 is out of range (allowed 1 to 10000)",
    );
    // Bounded like fixed_positions: no allocation of gigabytes of starts.
    for n in ["4294967295", "50000000", "10001"] {
        fails_with(
            &["evaluate", "--chromosome", FORWARDS, "--positions", n],
            &format!("--positions {n} is out of range (allowed 1 to 10000)"),
        );
    }
    fails_with(
        &[
            "evaluate",
            "--chromosome",
            FORWARDS,
            "--positions",
            "200",
            "--set",
            "steps=5001",
            "--set",
            "fixed_positions=10",
        ],
        "200 positions × 5001 steps = 1000200 steps, more than the limit of 1000000",
    );
    // clap's own errors are one line too, with the code clap uses.
    let out = cga()
        .args(["experiment", "--bogus"])
        .assert()
        .code(2)
        .get_output()
        .clone();
    assert_eq!(
        String::from_utf8_lossy(&out.stderr),
        "error: unexpected argument '--bogus' found (see cga --help)\n"
    );
    fails_with(
        &["replay"],
        "required arguments were not provided: --chromosome",
    );
    fails_with(&["bogus"], "unrecognized subcommand 'bogus'");
    fails_with(
        &["replay", "--chromosome", FORWARDS, "--start", "1,2,3"],
        "--start: expected 6 numbers",
    );
    fails_with(
        &[
            "replay",
            "--chromosome",
            FORWARDS,
            "--start",
            "0,50,0,200,200,0",
        ],
        "outside the arena",
    );
}

#[test]
fn bad_starts_files_are_named_with_their_line() {
    let dir = tempfile::tempdir().unwrap();
    let missing = dir.path().join("missing.csv");
    let assert = cga()
        .args(["evaluate", "--chromosome", FORWARDS, "--starts"])
        .arg(&missing)
        .assert()
        .code(1);
    let stderr = String::from_utf8_lossy(&assert.get_output().stderr).into_owned();
    assert!(stderr.contains("cannot read starts file"), "{stderr}");
    assert!(stderr.contains("missing.csv"), "{stderr}");

    let cases = [
        (
            "x,y,h\n1,2,3\n",
            "line 1: the header must be exactly px,py,ph,qx,qy,qh",
        ),
        (
            "px,py,ph,qx,qy,qh\n50,50,0,200,200,0\n50,50,0,200\n",
            "line 3: expected 6 numbers",
        ),
        (
            "px,py,ph,qx,qy,qh\n50,50,0,200,abc,0\n",
            "line 2: qy is 'abc'",
        ),
        (
            "px,py,ph,qx,qy,qh\n50,50,0,200,299,0\n",
            "line 2: the prey's centre",
        ),
        ("px,py,ph,qx,qy,qh\n", "no start positions"),
    ];
    for (i, (text, needle)) in cases.iter().enumerate() {
        let file = dir.path().join(format!("bad{i}.csv"));
        std::fs::write(&file, text).unwrap();
        fails_with(
            &[
                "evaluate",
                "--chromosome",
                FORWARDS,
                "--starts",
                file.to_str().unwrap(),
            ],
            needle,
        );
    }
}

#[test]
fn help_names_the_commands_and_parameters() {
    cga()
        .arg("--help")
        .assert()
        .success()
        .stdout(predicate::str::contains("experiment").and(predicate::str::contains("replay")));
    cga()
        .args(["experiment", "--help"])
        .assert()
        .success()
        .stdout(predicate::str::contains("mutation_rate"));
}

#[test]
fn gallery_prints_the_best_of_the_generations_asked_for() {
    let small = [
        "--set",
        "population=16",
        "--set",
        "generations=4",
        "--set",
        "fixed_positions=5",
    ];
    let assert = cga()
        .args([
            "gallery",
            "--seed",
            "3",
            "--trial",
            "2",
            "--generations",
            "1,4",
        ])
        .args(small)
        .assert()
        .success();
    let out: serde_json::Value =
        serde_json::from_slice(&assert.get_output().stdout).expect("JSON on standard output");
    assert_eq!(out["trial_seed"], 4, "trial 2 of seed 3 has seed 4");
    let gens: Vec<_> = out["predators"]
        .as_array()
        .expect("predators")
        .iter()
        .map(|p| p["generation"].as_u64().unwrap())
        .collect();
    assert_eq!(gens, [1, 4]);
    assert_eq!(
        out["predators"][0]["chromosome"].as_str().map(str::len),
        Some(64)
    );
    cga()
        .args(["gallery", "--trial", "9"])
        .args(small)
        .assert()
        .failure()
        .stderr(predicate::str::contains("trial"));
    cga()
        .args(["gallery", "--generations", "1,9"])
        .args(small)
        .assert()
        .failure()
        .stderr(predicate::str::contains("9 is past"));
}
