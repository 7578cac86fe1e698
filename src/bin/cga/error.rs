//! The command line's one error type: a sentence for the user and the exit code.
//!
//! Bad input (a value out of range, a malformed chromosome or starts file) exits with
//! 2, like clap's own usage errors; a failure to read or write a file exits with 1.
//! `main` prints the message as a single `error: …` line, never a panic.

use std::fmt;

/// A failure of a command, as the user sees it.
#[derive(Debug)]
pub struct CliError {
    pub message: String,
    pub code: i32,
}

impl CliError {
    /// The user gave a value the command cannot use (exit 2).
    pub fn usage(message: impl Into<String>) -> Self {
        CliError {
            message: message.into(),
            code: 2,
        }
    }

    /// Reading or writing a file failed (exit 1).
    pub fn io(message: impl Into<String>) -> Self {
        CliError {
            message: message.into(),
            code: 1,
        }
    }

    /// A write to standard output failed. A closed pipe (`cga replay … | head`) is
    /// the reader's choice, not an error: it ends the command quietly.
    pub fn stdout(e: std::io::Error) -> Self {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            CliError {
                message: String::new(),
                code: 0,
            }
        } else {
            CliError::io(format!("cannot write to standard output: {e}"))
        }
    }

    /// A write to `what` failed.
    pub fn write(what: &std::path::Path, e: std::io::Error) -> Self {
        let what = predator_cga::quote::shown_within(&what.display().to_string(), 200);
        CliError::io(format!("cannot write {what}: {e}"))
    }
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl From<predator_cga::ConfigError> for CliError {
    fn from(e: predator_cga::ConfigError) -> Self {
        CliError::usage(e.to_string())
    }
}
