//! The names a plan may vary or set, and a hint for a misspelt one.

use super::MOVE_SCALE;
use crate::config::Config;
use crate::quote::{did_you_mean, quoted};

fn err(field: &str, message: impl std::fmt::Display) -> String {
    format!("{field}: {message}")
}

/// Checks a parameter's name: a field of the configuration or [`MOVE_SCALE`]; not the
/// seed, the trials or the generations, which the plan gives at its top.
pub(super) fn check_name(field: &str, name: &str) -> Result<(), String> {
    match name {
        "seed" => Err(err(field, "the seeds are the plan's seeds = [...]")),
        "trials" | "generations" => Err(err(field, format!("give {name} at the top of the plan"))),
        _ if name == MOVE_SCALE => Ok(()),
        _ if Config::parameter_names().iter().any(|n| n == name) => Ok(()),
        _ => Err(err(
            field,
            format!("there is no parameter {}{}", quoted(name), suggestion(name)),
        )),
    }
}

/// "; did you mean 'x'?" for a name one or two letters from a parameter's.
fn suggestion(name: &str) -> String {
    let mut names = Config::parameter_names();
    names.push(MOVE_SCALE.to_string());
    did_you_mean(name, &names)
}
