//! What the command line refuses of what it is given (issue 20): text given as `--link`
//! that is no link, starts files over their bounds or breaking the start rules, a run
//! whose file the page could not open, and numbers that would make a long message or
//! silently become 0. Each is one `error: …` line, exit 2, no panic.
#![cfg(not(target_arch = "wasm32"))]

mod common;

use common::cli::{cga, fails_with};
use predator_cga::formats::{Link, LinkProblem, Params};
use predator_cga::Config;

const FORWARDS: &str = "0000000000000000000000000000000000000000000000000000000000000000";

#[test]
fn text_that_is_no_link_is_refused_by_link() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().display().to_string();
    let long = "x".repeat(7_999);
    let percent = "%".repeat(300);
    for text in ["seed42", "seed:42", "#main", "", "v=1", &long, &percent] {
        let args = ["experiment", "--out", &out, "--link", text];
        fails_with(&args, "--link:");
    }
    fails_with(
        &["experiment", "--out", &out, "--link", "seed42"],
        "'seed42' is not a link",
    );
    // The page keeps reading its own anchor as no link at all.
    assert!(Link::parse("#main").expect("no link").is_empty());
    assert!(Link::parse_required("#seed=42").is_ok());
}

#[test]
fn present_is_a_flag_once() {
    let e = Link::parse("#present=1").unwrap_err();
    assert!(
        matches!(
            e.problems(),
            [LinkProblem::FlagWithValue { key: "present" }]
        ),
        "{e}"
    );
    assert!(
        e.to_string().contains("takes no value: write &present"),
        "{e}"
    );
    let e = Link::parse("#present&present").unwrap_err();
    assert_eq!(e.to_string(), "parameter 'present' appears twice");
    assert!(Link::parse("#seed=3&present").unwrap().present());
}

#[test]
fn starts_files_are_bounded_and_follow_the_start_rules() {
    let dir = tempfile::tempdir().unwrap();
    let write = |name: &str, text: &str| {
        let path = dir.path().join(name);
        std::fs::write(&path, text).unwrap();
        path.display().to_string()
    };
    let evaluate =
        |file: &str| ["evaluate", "--chromosome", FORWARDS, "--starts", file].map(String::from);
    let same_spot = write(
        "same.csv",
        "px,py,ph,qx,qy,qh\n50,50,0,250,250,0\n100,100,0,100,100,90\n",
    );
    let args = evaluate(&same_spot);
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    fails_with(&args, "same.csv line 3: the centres are 0 apart");
    let rows = "50,50,0,250,250,0\n".repeat(10_001);
    let many = write("many.csv", &format!("px,py,ph,qx,qy,qh\n{rows}"));
    let args = evaluate(&many);
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    fails_with(
        &args,
        "many.csv line 10002: more than 10000 start positions",
    );
    // /dev/zero is read up to the cap, not until memory runs out.
    let args = evaluate("/dev/zero");
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    fails_with(&args, "/dev/zero is larger than");
    // 10,000 starts of 101 steps: over the limit of one evaluation, as --positions.
    let rows = "50,50,0,250,250,0\n".repeat(10_000);
    let work = write("work.csv", &format!("px,py,ph,qx,qy,qh\n{rows}"));
    let mut args: Vec<String> = evaluate(&work).to_vec();
    args.extend(["--set".into(), "steps=101".into()]);
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    fails_with(&args, "more than the limit of 1000000");
}

#[test]
fn a_run_whose_file_the_page_could_not_open_is_refused_at_its_start() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().display().to_string();
    let tiny = [
        "--set",
        "population=4",
        "--set",
        "starts_per_generation=1",
        "--set",
        "fixed_positions=0",
        "--set",
        "steps=5",
    ];
    let mut args = vec![
        "experiment",
        "--trials",
        "2",
        "--generations",
        "100000",
        "--out",
        &out,
    ];
    args.extend(tiny);
    fails_with(&args, "a run file may be; with 2 trials at most");
    let link = "#seed=1&trials=1000&generations=100000";
    fails_with(
        &["experiment", "--link", link, "--out", &out],
        "1000 trials × 100000 generations make a run file of up to",
    );
    assert!(
        std::fs::read_dir(dir.path()).unwrap().next().is_none(),
        "nothing is written"
    );
}

#[test]
fn numbers_in_messages_are_short_and_none_silently_becomes_zero() {
    let e = fails_with_message(&[
        "replay",
        "--chromosome",
        FORWARDS,
        "--start",
        "1e308,50,0,200,200,0",
    ]);
    assert!(e.contains("(1e308, 50)") && e.len() < 160, "{e}");
    let mut p = Params::paper();
    let e = p.assign("robot_radius", "1e308").and_then(|_| p.validate());
    let e = e.unwrap_err().to_string();
    assert!(e.contains("1e308 is out of range") && e.len() < 120, "{e}");
    let mut p = Params::paper();
    let e = p.assign("mutation_rate", "1e-400").unwrap_err().to_string();
    assert!(e.contains("too small to tell from 0"), "{e}");
    // -0 is 0 for a count as for any number.
    let mut c = Config::default();
    c.assign("elitism", "-0").unwrap();
    assert_eq!(c.elitism, 0);
    c.assign("mutation_rate", "-0").unwrap();
}

/// The one line `cga args…` fails with.
fn fails_with_message(args: &[&str]) -> String {
    let out = cga().args(args).assert().failure();
    let text = String::from_utf8_lossy(&out.get_output().stderr).into_owned();
    assert_eq!(text.lines().count(), 1, "{text}");
    text
}

#[test]
fn a_version_written_as_text_is_told_apart_from_the_number() {
    let e = predator_cga::formats::RunFile::parse(r#"{"format":"predator-cga run","version":"2"}"#)
        .unwrap_err()
        .to_string();
    assert_eq!(
        e,
        "its version is the text \"2\", not a number: this page reads version 2"
    );
}
