//! `cga sweep slurm` on a real one-node Slurm (scripts/slurm-one-node.sh starts it):
//! the printed script, run with bash, submits the job array and the report after it
//! (`--dependency=afterok`); the report equals that of `--all`, byte for byte.
//!
//! It needs the Slurm daemons: with `CGA_SLURM=1` (scripts/check.sh sets it after
//! starting them as root) it fails when they are not there; without, it says so and
//! checks nothing.
#![cfg(not(target_arch = "wasm32"))]

mod common;
use common::cli::stdout_of;
use std::process::Command;

fn slurm_up() -> bool {
    Command::new("sinfo")
        .args(["-h", "-o", "%T"])
        .output()
        .is_ok_and(|o| {
            let states = String::from_utf8_lossy(&o.stdout).to_string();
            o.status.success()
                && (states.contains("idle") || states.contains("mixed") || states.contains("alloc"))
        })
}

#[test]
fn a_slurm_job_array_gives_the_report_of_all() {
    if !slurm_up() {
        assert!(
            std::env::var_os("CGA_SLURM").is_none(),
            "CGA_SLURM is set but no Slurm node is up (bash scripts/slurm-one-node.sh)"
        );
        eprintln!("no Slurm node is up: start one with `bash scripts/slurm-one-node.sh` and set CGA_SLURM=1");
        return;
    }
    // Slurm's tasks run as this user, on this machine: the directory must outlive the test's
    // tasks, so it is removed only at the end.
    let dir = tempfile::tempdir().unwrap();
    let plan = dir.path().join("plan.toml");
    std::fs::write(
        &plan,
        "command = \"experiment\"\nseeds = [1, 2]\ntrials = 1\ngenerations = 6\n[set]\npopulation = 16\nfixed_positions = 5\n[vary]\nprey_hazard = [30, 40]\n",
    )
    .unwrap();
    let p = plan.to_str().unwrap();
    let slurm = dir.path().join("slurm");
    let script = stdout_of(&[
        "sweep",
        "slurm",
        p,
        "--out",
        slurm.to_str().unwrap(),
        "--job-name",
        "cga-test",
    ]);
    let path = dir.path().join("sweep.sh");
    std::fs::write(&path, &script).unwrap();
    let submitted = Command::new("bash").arg(&path).output().unwrap();
    let said = String::from_utf8_lossy(&submitted.stdout).to_string();
    assert!(
        submitted.status.success(),
        "{said} {}",
        String::from_utf8_lossy(&submitted.stderr)
    );
    assert!(said.starts_with("submitted array "), "{said}");
    // The report job is the last to end; wait for it (a queue, not a timing).
    let report = slurm.join("report/summary.txt");
    for _ in 0..1200 {
        let queue = Command::new("squeue")
            .args(["-h", "-n", "cga-test,cga-test-report"])
            .output()
            .unwrap();
        if queue.stdout.is_empty() && report.exists() {
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(500));
    }
    assert!(report.exists(), "Slurm wrote no report: {said}");
    let all = dir.path().join("all");
    stdout_of(&["sweep", "run", p, "--out", all.to_str().unwrap(), "--all"]);
    stdout_of(&["sweep", "report", p, "--out", all.to_str().unwrap()]);
    for name in [
        "bands.csv",
        "bands.json",
        "bands.svg",
        "tests.csv",
        "summary.txt",
    ] {
        let a = std::fs::read(slurm.join("report").join(name)).unwrap();
        let b = std::fs::read(all.join("report").join(name)).unwrap();
        assert!(a == b, "{name} differs between Slurm and --all");
    }
    let logs = std::fs::read_dir(slurm.join("slurm")).unwrap().count();
    assert_eq!(logs, 5, "a log per task and the report's");
}
