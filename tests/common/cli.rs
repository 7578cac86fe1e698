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
