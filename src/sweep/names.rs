//! The names a plan may vary or set, and a hint for a misspelt one.

use super::MOVE_SCALE;
use crate::config::Config;
use crate::quote::quoted;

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
    let best = names
        .iter()
        .map(|n| (edit_distance(name, n), n))
        .min_by_key(|p| p.0);
    match best {
        Some((d, n)) if d <= (name.len() / 3).max(2) => format!("; did you mean '{n}'?"),
        _ => String::new(),
    }
}

fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut diag = row[0];
        row[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let next = (diag + usize::from(ca != cb))
                .min(row[j] + 1)
                .min(row[j + 1] + 1);
            diag = row[j + 1];
            row[j + 1] = next;
        }
    }
    row[b.len()]
}
