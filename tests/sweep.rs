//! `cga sweep` as a user meets it (docs/sweeps.md): the issue's plan printed, run with
//! `--all --jobs 2`, through GNU parallel and one `--index` (or scheduler variable) at a
//! time in another order, with byte-identical reports; a sweep killed half way run again
//! finishing only what is missing; the Slurm script and the Kubernetes manifest; bad
//! plans refused in one line naming the field.
#![cfg(not(target_arch = "wasm32"))]

mod common;
use common::cli::{cga, fails_with, stdout_of};
use std::path::{Path, PathBuf};

/// The issue's plan, as written there.
const ISSUE_PLAN: &str = "command = \"experiment\"
seeds = [1, 2, 3]
trials = 1
generations = 10
[set]
population = 24
fixed_positions = 10
[vary]
prey_hazard = [30, 40]
";

fn write_plan(dir: &Path, text: &str) -> PathBuf {
    let path = dir.join("plan.toml");
    std::fs::write(&path, text).unwrap();
    path
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// The report's files, by name.
fn report_of(plan: &Path, out: &Path) -> Vec<(String, Vec<u8>)> {
    stdout_of(&["sweep", "report", s(plan), "--out", s(out)]);
    let names = [
        "bands.csv",
        "bands.json",
        "bands.svg",
        "tests.csv",
        "summary.txt",
    ];
    names
        .iter()
        .map(|n| {
            (
                n.to_string(),
                std::fs::read(out.join("report").join(n)).unwrap(),
            )
        })
        .collect()
}

#[test]
fn the_plan_prints_its_runs() {
    let dir = tempfile::tempdir().unwrap();
    let plan = write_plan(dir.path(), ISSUE_PLAN);
    assert_eq!(
        stdout_of(&["sweep", "plan", s(&plan)]),
        "0\tprey_hazard=30 seed=1\n1\tprey_hazard=30 seed=2\n2\tprey_hazard=30 seed=3\n\
         3\tprey_hazard=40 seed=1\n4\tprey_hazard=40 seed=2\n5\tprey_hazard=40 seed=3\n"
    );
}

/// `--all --jobs 2`, GNU parallel, and one index at a time backwards (some through
/// SLURM_ARRAY_TASK_ID and JOB_COMPLETION_INDEX) write the same report, byte for byte;
/// and each run is the plain `cga experiment` its record names (same fingerprint).
#[test]
fn every_way_of_running_gives_the_same_report() {
    let dir = tempfile::tempdir().unwrap();
    let plan = write_plan(dir.path(), ISSUE_PLAN);
    let all = dir.path().join("all");
    let printed = stdout_of(&[
        "sweep",
        "run",
        s(&plan),
        "--out",
        s(&all),
        "--all",
        "--jobs",
        "2",
    ]);
    assert!(
        printed.starts_with("0 of 6 runs finished already; running 6\n"),
        "{printed}"
    );
    let reference = report_of(&plan, &all);

    // GNU parallel, as docs/sweeps.md gives it.
    let par = dir.path().join("parallel");
    std::fs::create_dir_all(&par).unwrap();
    let cga = assert_cmd::cargo::cargo_bin("cga");
    let line = format!(
        "'{cga}' sweep plan '{plan}' | cut -f1 | parallel --joblog '{par}/joblog' \
         '{cga}' sweep run '{plan}' --out '{par}' --index {{}}",
        cga = cga.display(),
        plan = plan.display(),
        par = par.display()
    );
    let status = std::process::Command::new("bash")
        .args(["-c", &line])
        .status();
    let status = status.expect("bash runs");
    assert!(
        status.success(),
        "GNU parallel (Debian's `parallel`; scripts/setup.sh installs it) failed: {line}"
    );
    let joblog = std::fs::read_to_string(par.join("joblog")).unwrap();
    assert_eq!(joblog.lines().count(), 7, "{joblog}");
    assert_eq!(
        report_of(&plan, &par),
        reference,
        "GNU parallel's report differs"
    );

    // One index at a time, last first; two of them told by a scheduler's variable.
    let one = dir.path().join("one");
    for i in (0..6).rev() {
        let mut c = cga_with_out(&plan, &one);
        match i {
            4 => c.env("SLURM_ARRAY_TASK_ID", "4"),
            1 => c.env("JOB_COMPLETION_INDEX", "1"),
            _ => c.args(["--index", &i.to_string()]),
        };
        let out = c.assert().success().get_output().stdout.clone();
        let out = String::from_utf8(out).unwrap();
        assert!(out.starts_with(&format!("run {i}: ")), "{out}");
    }
    assert_eq!(
        report_of(&plan, &one),
        reference,
        "the report depends on the runs' order"
    );
    // A finished run is not run again.
    let again = cga_with_out(&plan, &one)
        .args(["--index", "3"])
        .assert()
        .success();
    let again = String::from_utf8(again.get_output().stdout.clone()).unwrap();
    assert!(
        again.starts_with("run 3: finished already (prey_hazard=40 seed=1), fingerprint "),
        "{again}"
    );

    // Run 3 is the command line its record gives.
    let record: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(all.join("runs/3/sweep-run.json")).unwrap())
            .unwrap();
    let args: Vec<String> = record["arguments"]
        .as_array()
        .unwrap()
        .iter()
        .map(|a| a.as_str().unwrap().to_string())
        .collect();
    let alone = dir.path().join("alone");
    let out = common::cli::cga()
        .args(&args)
        .arg("--out")
        .arg(&alone)
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let out = String::from_utf8(out).unwrap();
    assert_eq!(
        out.lines().next().unwrap(),
        format!("fingerprint {}", record["fingerprint"].as_str().unwrap())
    );

    let summary = String::from_utf8(reference[4].1.clone()).unwrap();
    assert!(summary.contains("6 finished, 0 missing"), "{summary}");
    let tests = String::from_utf8(reference[3].1.clone()).unwrap();
    assert!(tests.starts_with("measure,setting_a,setting_b,"), "{tests}");
    assert_eq!(tests.lines().count(), 3, "{tests}");
    let bands = String::from_utf8(reference[0].1.clone()).unwrap();
    assert!(
        bands.starts_with("setting,prey_hazard,generation,seeds,median,low_95,high_95\n0,30,0,3,"),
        "{bands}"
    );
    assert_eq!(bands.lines().count(), 1 + 2 * 2, "{bands}");
}

fn cga_with_out(plan: &Path, out: &Path) -> assert_cmd::Command {
    let mut c = cga();
    c.args(["sweep", "run", s(plan), "--out", s(out)]);
    for v in [
        "SLURM_ARRAY_TASK_ID",
        "JOB_COMPLETION_INDEX",
        "PBS_ARRAY_INDEX",
        "AWS_BATCH_JOB_ARRAY_INDEX",
        "CGA_SWEEP_INDEX",
    ] {
        c.env_remove(v);
    }
    c
}

/// A plan whose runs take long enough to kill the sweep between two of them.
const SLOWER_PLAN: &str = "command = \"experiment\"
seeds = [1, 2, 3, 4]
trials = 1
generations = 30
[set]
population = 32
fixed_positions = 10
[vary]
prey_hazard = [30, 40]
";

fn records(out: &Path, runs: u64) -> Vec<Option<String>> {
    (0..runs)
        .map(|i| std::fs::read_to_string(out.join(format!("runs/{i}/sweep-run.json"))).ok())
        .collect()
}

/// Killed (SIGKILL) after its first run, a sweep run again runs only the runs without a
/// record; so does one with a half-written run (files, no record) and one whose run.json
/// was changed since its record. The finished records stay as they were, wall times
/// included, and the report equals that of a sweep never stopped.
#[test]
fn a_killed_sweep_finishes_only_what_is_missing() {
    let dir = tempfile::tempdir().unwrap();
    let plan = write_plan(dir.path(), SLOWER_PLAN);
    let out = dir.path().join("killed");
    let mut child = std::process::Command::new(assert_cmd::cargo::cargo_bin("cga"))
        .args([
            "sweep",
            "run",
            s(&plan),
            "--out",
            s(&out),
            "--all",
            "--jobs",
            "1",
        ])
        .stdout(std::process::Stdio::null())
        .spawn()
        .unwrap();
    while records(&out, 1)[0].is_none() {
        assert!(
            child.try_wait().unwrap().is_none(),
            "the sweep ended before it could be killed"
        );
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    let before = records(&out, 8);
    let done = before.iter().filter(|r| r.is_some()).count();
    assert!(
        (1..8).contains(&done),
        "{done} of 8 runs finished when killed"
    );

    let printed = stdout_of(&["sweep", "run", s(&plan), "--out", s(&out), "--all"]);
    assert!(
        printed.starts_with(&format!(
            "{done} of 8 runs finished already; running {}\n",
            8 - done
        )),
        "{printed}"
    );
    let after = records(&out, 8);
    for (b, a) in before.iter().zip(&after) {
        assert!(a.is_some());
        if b.is_some() {
            assert_eq!(b, a, "a finished run was run again");
        }
    }

    // A half-written run 5 (its record gone, fixed.csv cut short) and a changed run.json
    // of run 6 are run again, and only they.
    std::fs::remove_file(out.join("runs/5/sweep-run.json")).unwrap();
    std::fs::write(out.join("runs/5/fixed.csv"), "trial,seed,generation\n").unwrap();
    let run6 = out.join("runs/6/run.json");
    let text = std::fs::read_to_string(&run6).unwrap();
    std::fs::write(
        &run6,
        text.replacen("\"fingerprint\": \"", "\"fingerprint\": \"0", 1),
    )
    .unwrap();
    let report = stdout_of(&["sweep", "report", s(&plan), "--out", s(&out)]);
    assert!(report.starts_with("6 of 8 runs"), "{report}");
    let printed = stdout_of(&["sweep", "run", s(&plan), "--out", s(&out), "--all"]);
    assert!(
        printed.starts_with("6 of 8 runs finished already; running 2\n"),
        "{printed}"
    );
    let ran: Vec<&str> = printed
        .lines()
        .skip(1)
        .map(|l| l.split(':').next().unwrap())
        .collect();
    assert_eq!(ran, ["run 5", "run 6"]);
    let again = records(&out, 8);
    for i in [0, 1, 2, 3, 4, 7] {
        assert_eq!(again[i], after[i]);
    }

    let clean = dir.path().join("clean");
    stdout_of(&[
        "sweep",
        "run",
        s(&plan),
        "--out",
        s(&clean),
        "--all",
        "--jobs",
        "2",
    ]);
    assert_eq!(report_of(&plan, &out), report_of(&plan, &clean));
}

/// The Slurm script: an array over every run, the report after it with afterok, each
/// task the same `cga sweep run` line without --index; bash reads it.
#[test]
fn the_slurm_script_is_a_job_array_with_the_report_after_it() {
    let dir = tempfile::tempdir().unwrap();
    let plan = write_plan(dir.path(), ISSUE_PLAN);
    let out = dir.path().join("sweep");
    let script = stdout_of(&["sweep", "slurm", s(&plan), "--out", s(&out)]);
    assert!(script.starts_with("#!/bin/bash\n"));
    assert!(script.contains("\n#SBATCH --array=0-5\n"), "{script}");
    assert!(script.contains("--dependency=afterok:"), "{script}");
    assert!(script.contains(" sweep report "), "{script}");
    let task = script.lines().last().unwrap();
    assert!(
        task.starts_with("exec ") && task.contains(" sweep run ") && !task.contains("--index"),
        "{task}"
    );
    let path = dir.path().join("sweep.sh");
    std::fs::write(&path, &script).unwrap();
    let checked = std::process::Command::new("bash")
        .arg("-n")
        .arg(&path)
        .status()
        .unwrap();
    assert!(checked.success());
    fails_with(
        &["sweep", "slurm", s(&plan), "--out", "/tmp/a b"],
        "cannot hold a path",
    );
}

/// The Kubernetes manifest's shape: a ConfigMap with the plan and an Indexed Job with
/// one completion per run, each pod running `cga sweep run` on the plan without --index.
#[test]
fn the_kubernetes_manifest_is_an_indexed_job() {
    let dir = tempfile::tempdir().unwrap();
    let plan = write_plan(dir.path(), ISSUE_PLAN);
    let text = stdout_of(&[
        "sweep",
        "k8s",
        s(&plan),
        "--out",
        "/sweep/one",
        "--parallelism",
        "4",
    ]);
    let list: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(
        (list["apiVersion"].as_str(), list["kind"].as_str()),
        (Some("v1"), Some("List"))
    );
    let items = list["items"].as_array().unwrap();
    let config_map = items.iter().find(|i| i["kind"] == "ConfigMap").unwrap();
    assert_eq!(config_map["data"]["plan.toml"], ISSUE_PLAN);
    let job = items.iter().find(|i| i["kind"] == "Job").unwrap();
    assert_eq!(job["apiVersion"], "batch/v1");
    let spec = &job["spec"];
    assert_eq!(spec["completionMode"], "Indexed");
    assert_eq!(spec["completions"], 6);
    assert_eq!(spec["parallelism"], 4);
    let pod = &spec["template"]["spec"];
    assert_eq!(pod["restartPolicy"], "Never");
    let container = &pod["containers"][0];
    let command: Vec<&str> = container["command"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c.as_str().unwrap())
        .collect();
    assert_eq!(
        command,
        [
            "cga",
            "sweep",
            "run",
            "/plan/plan.toml",
            "--out",
            "/sweep/one"
        ]
    );
    let mounts: Vec<&str> = container["volumeMounts"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m["mountPath"].as_str().unwrap())
        .collect();
    assert_eq!(mounts, ["/plan", "/sweep/one"]);
    let volumes = pod["volumes"].as_array().unwrap();
    assert_eq!(
        volumes[0]["configMap"]["name"],
        config_map["metadata"]["name"]
    );
    assert!(volumes[1]["persistentVolumeClaim"]["claimName"].is_string());
}

#[test]
fn bad_plans_and_indices_get_one_line_naming_the_field() {
    let dir = tempfile::tempdir().unwrap();
    let bad = |text: &str, needle: &str| {
        let plan = write_plan(dir.path(), text);
        assert_eq!(fails_with(&["sweep", "plan", s(&plan)], needle), Some(2));
    };
    let head = "command = \"experiment\"\nseeds = [1]\n";
    bad(
        &format!("{head}[vary]\nprey_hazrd = [30]"),
        "vary.prey_hazrd: there is no parameter 'prey_hazrd'; did you mean 'prey_hazard'?",
    );
    bad(
        &format!("{head}[vary]\nprey_hazard = []"),
        "vary.prey_hazard: an empty list",
    );
    bad(
        &format!("{head}[set]\npopulation = 1"),
        "set.population = 1: population: 1 is out of range",
    );
    let seeds: Vec<String> = (0..1001).map(|i| i.to_string()).collect();
    let big = format!(
        "command = \"experiment\"\nseeds = [{}]\n[vary]\nprey_hazard = [{}]",
        seeds.join(","),
        (0..100)
            .map(|i| i.to_string())
            .collect::<Vec<_>>()
            .join(",")
    );
    bad(&big, "vary: the plan has 100100 runs (100 settings × 1001 seeds), more than 100000; pass --force");
    let plan = write_plan(dir.path(), &big);
    let first = stdout_of(&["sweep", "plan", s(&plan), "--force"]);
    assert_eq!(first.lines().count(), 100_100);

    let plan = write_plan(dir.path(), ISSUE_PLAN);
    let out = dir.path().join("o");
    fails_with(
        &["sweep", "run", s(&plan), "--out", s(&out), "--index", "6"],
        "--index 6: the plan has runs 0 to 5",
    );
    let no_index = cga_with_out(&plan, &out).assert().failure();
    let stderr = String::from_utf8_lossy(&no_index.get_output().stderr).to_string();
    assert!(
        stderr.starts_with(
            "error: give --index N or --all, or run it as a scheduler's task (SLURM_ARRAY_TASK_ID"
        ),
        "{stderr}"
    );
    assert_eq!(stderr.lines().count(), 1);
    let bad_env = cga_with_out(&plan, &out)
        .env("JOB_COMPLETION_INDEX", "x")
        .assert()
        .failure();
    let stderr = String::from_utf8_lossy(&bad_env.get_output().stderr).to_string();
    assert_eq!(
        stderr,
        "error: JOB_COMPLETION_INDEX=x: not a run's index (0, 1, …)\n"
    );
    fails_with(
        &["sweep", "report", s(&plan), "--out", s(&out)],
        "no run of the plan has finished",
    );
}
