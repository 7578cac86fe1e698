//! Running the `cga` binary from the native CLI tests.

use assert_cmd::Command;

/// The `cga` binary of this build.
pub fn cga() -> Command {
    Command::cargo_bin("cga").expect("the cga binary is built")
}

/// What `cga args…` prints, asserting that it succeeds.
pub fn stdout_of(args: &[&str]) -> String {
    let out = cga()
        .args(args)
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    String::from_utf8(out).expect("utf-8 output")
}

/// Runs `cga args…` and checks the failure: a non-zero exit, one `error: …` line (as
/// the README promises, clap's usage errors included) naming `needle`, no panic.
/// Returns the exit code (2 for bad input, 1 for a file that cannot be used).
pub fn fails_with(args: &[&str], needle: &str) -> Option<i32> {
    let assert = cga().args(args).assert().failure();
    let out = assert.get_output();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains(needle),
        "{args:?}: expected {needle:?} in {stderr:?}"
    );
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert_ne!(out.status.code(), Some(0));
    assert_eq!(stderr.lines().count(), 1, "{args:?}: {stderr:?}");
    assert!(stderr.starts_with("error: "), "{stderr:?}");
    out.status.code()
}
