//! `--threads`: the trials of `cga experiment`, `evolve-prey` and `coevolve` run side
//! by side, and every file they write and everything they print but the time taken
//! (on standard output and in `elapsed_seconds` of `run.json` and `summary.json`) is the same, byte for
//! byte, as on one thread (docs/model.md section 6; README
//! "Performance").
#![cfg(not(target_arch = "wasm32"))]

use std::collections::BTreeMap;
use std::path::Path;

mod common;
use common::cli::{cga, fails_with};

const FORWARDS: &str = "0000000000000000000000000000000000000000000000000000000000000000";

/// Runs `cga args… --threads N --out DIR` and returns its standard output, with the
/// time taken and the directory cut out, and every file it wrote, by name.
fn run(args: &[&str], threads: u32, out: &Path) -> (String, BTreeMap<String, Vec<u8>>) {
    let assert = cga()
        .args(args)
        .args(["--threads", &threads.to_string()])
        .arg("--out")
        .arg(out)
        .assert()
        .success();
    let stdout = String::from_utf8(assert.get_output().stdout.clone()).expect("utf-8");
    let stdout = stdout
        .replace(&out.display().to_string(), "OUT")
        .lines()
        .map(|l| match l.rsplit_once(", ") {
            Some((head, time)) if time.ends_with(" s") => format!("{head}, TIME"),
            _ => l.to_string(),
        })
        .collect::<Vec<_>>()
        .join("\n");
    let files = std::fs::read_dir(out)
        .expect("the output directory")
        .map(|e| {
            let e = e.expect("a directory entry");
            let name = e.file_name().to_string_lossy().into_owned();
            let mut bytes = std::fs::read(e.path()).expect("a written file");
            if name == "run.json" || name == "summary.json" {
                // The one field that is not a result: how long the run took.
                let text = String::from_utf8(bytes).expect("utf-8");
                bytes = text
                    .lines()
                    .filter(|l| !l.trim_start().starts_with("\"elapsed_seconds\""))
                    .collect::<Vec<_>>()
                    .join("\n")
                    .into_bytes();
            }
            (name, bytes)
        })
        .collect();
    (stdout, files)
}

/// The same command on 1, 2 and 4 threads gives the same bytes.
fn same_on_any_threads(args: &[&str], files: usize) {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let (stdout, written) = run(args, 1, &dir.path().join("one"));
    assert_eq!(written.len(), files, "{args:?}: {:?}", written.keys());
    assert!(stdout.contains("TIME"), "{stdout}");
    for threads in [2, 4] {
        let (s, w) = run(args, threads, &dir.path().join(format!("t{threads}")));
        assert_eq!(s, stdout, "{args:?} on {threads} threads");
        assert_eq!(
            w.keys().collect::<Vec<_>>(),
            written.keys().collect::<Vec<_>>()
        );
        for (name, bytes) in &written {
            assert!(
                w[name] == *bytes,
                "{args:?}: {name} differs on {threads} threads"
            );
        }
    }
}

const SMALL: [&str; 8] = [
    "--trials",
    "3",
    "--generations",
    "6",
    "--set",
    "population=16",
    "--set",
    "fixed_positions=5",
];

#[test]
fn an_experiment_is_the_same_on_any_number_of_threads() {
    let args: Vec<&str> = ["experiment", "--seed", "7"]
        .into_iter()
        .chain(SMALL)
        .collect();
    same_on_any_threads(&args, 4);
}

#[test]
fn evolving_the_prey_is_the_same_on_any_number_of_threads() {
    let args: Vec<&str> = ["evolve-prey", "--against", FORWARDS, "--seed", "3"]
        .into_iter()
        .chain(SMALL)
        .collect();
    same_on_any_threads(&args, 5);
}

#[test]
fn a_coevolution_is_the_same_on_any_number_of_threads() {
    let args: Vec<&str> = ["coevolve", "--seed", "2"]
        .into_iter()
        .chain(SMALL)
        .collect();
    same_on_any_threads(&args, 10);
}

#[test]
fn a_thread_count_out_of_range_is_named() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let out = dir.path().to_string_lossy().into_owned();
    for bad in ["0", "1025", "-1", "two"] {
        let code = fails_with(
            &["experiment", "--threads", bad, "--out", &out],
            "--threads",
        );
        assert_eq!(code, Some(2), "--threads {bad}");
    }
}
