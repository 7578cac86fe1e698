//! Turning the command line's untrusted text into typed values: `--set NAME=VALUE`
//! assignments, chromosomes, and start positions (one on the command line, or a CSV
//! file of them). The formats themselves are the core's ([`predator_cga::formats`]),
//! the same code the page reads its links and parameters form with; this file only
//! names the argument at fault in each [`CliError`] and offers typo hints.

use crate::error::CliError;
use predator_cga::config::MAX_STEPS_PER_EVALUATION;
use predator_cga::formats::{self, Params, ParamsError};
use predator_cga::quote::{did_you_mean, quoted, shown, shown_within};
use predator_cga::{Chromosome, Config, Model, Start};
use std::path::Path;

/// Assigns one `--set NAME=VALUE` through [`Params::assign`] (its type only: ranges are
/// checked once every flag is in, so related values may come in any order). `VALUE` may
/// be a fraction such as `1/300`, as in a link.
pub fn apply_set(params: &mut Params, assignment: &str) -> Result<(), CliError> {
    let Some((name, value)) = assignment.split_once('=') else {
        return Err(CliError::usage(format!(
            "--set expects NAME=VALUE, got {}",
            quoted(assignment)
        )));
    };
    let name = name.trim();
    let flag = format!("--set {}", shown(assignment));
    if name == "seed" {
        return Err(CliError::usage(format!(
            "{flag}: the seed is given with --seed"
        )));
    }
    params.assign(name, value).map_err(|e| match e {
        ParamsError::Unknown { .. } => CliError::usage(format!(
            "{flag}: there is no parameter {}{}",
            quoted(name),
            suggestion(name)
        )),
        e => CliError::usage(format!("{flag}: {e}")),
    })
}

/// "; did you mean 'x'?" for the closest parameter name, plus where to find the list.
fn suggestion(name: &str) -> String {
    let hint = did_you_mean(name, &Config::parameter_names());
    format!("{hint} (the names are listed by `cga experiment --help`)")
}

/// The text for `--set`'s long help: every settable name, movement tables folded.
pub fn parameter_help() -> String {
    let mut names: Vec<String> = Config::parameter_names()
        .into_iter()
        .filter(|n| !n.contains('.'))
        .collect();
    names.push("predator_moves.CODE.{forward,left,turn}".into());
    names.push("prey_moves.CODE.{forward,left,turn}".into());
    format!(
        "Change one configuration value (repeatable; applied in order, then checked \
         together, so related values may come in any order). VALUE is a number, a fraction \
         such as 1/300, or a name (fitness: paper or literal). CODE is a movement's 3-bit \
         code 0-7 from the paper's Table 1.\n\nNames: {}",
        names.join(", ")
    )
}

/// The most start positions `--positions` draws: as many as `fixed_positions` may be.
pub const MAX_POSITIONS: u32 = 10_000;

/// Checks `--positions N` against the limits of a fixed evaluation: 1 to
/// [`MAX_POSITIONS`] starts, and N × steps within [`MAX_STEPS_PER_EVALUATION`], so a
/// few digits cannot ask for gigabytes of starts or hours of episodes.
pub fn positions(n: u32, config: &Config) -> Result<usize, CliError> {
    if n == 0 || n > MAX_POSITIONS {
        return Err(CliError::usage(format!(
            "--positions {n} is out of range (allowed 1 to {MAX_POSITIONS})"
        )));
    }
    let work = u64::from(n) * u64::from(config.steps);
    if work > MAX_STEPS_PER_EVALUATION {
        return Err(CliError::usage(format!(
            "--positions {n}: {n} positions × {} steps = {work} steps, more than the limit of \
             {MAX_STEPS_PER_EVALUATION}",
            config.steps
        )));
    }
    Ok(n as usize)
}

/// Parses `--chromosome`: 64 octal digits.
pub fn chromosome(text: &str) -> Result<Chromosome, CliError> {
    Chromosome::parse(text).map_err(|e| CliError::usage(format!("--chromosome: {e}")))
}

/// Parses `--start px,py,ph,qx,qy,qh`.
pub fn start_argument(model: &Model, text: &str) -> Result<Start, CliError> {
    formats::parse_start(model, text).map_err(|e| CliError::usage(format!("--start: {e}")))
}

/// Reads a starts file (see [`formats::starts`]): at most [`formats::starts::MAX_STARTS_BYTES`]
/// are read, and its starts × `steps` must lie within [`MAX_STEPS_PER_EVALUATION`], as
/// for `--positions`; messages name the file and the line.
pub fn starts_file(model: &Model, path: &Path) -> Result<Vec<Start>, CliError> {
    use std::io::Read;
    let name = path.display().to_string();
    let cannot = |e: std::io::Error| {
        CliError::io(format!(
            "cannot read starts file {}: {e}",
            shown_within(&name, 200)
        ))
    };
    let mut bytes = Vec::new();
    std::fs::File::open(path)
        .and_then(|f| {
            f.take(formats::starts::MAX_STARTS_BYTES + 1)
                .read_to_end(&mut bytes)
        })
        .map_err(cannot)?;
    let text = String::from_utf8(bytes).map_err(|_| {
        cannot(std::io::Error::new(
            std::io::ErrorKind::InvalidData,
            "it is not UTF-8 text",
        ))
    })?;
    let starts =
        formats::parse_starts(model, &text, &name).map_err(|e| CliError::usage(e.to_string()))?;
    let (n, steps) = (starts.len() as u64, u64::from(model.steps));
    if n * steps > MAX_STEPS_PER_EVALUATION {
        return Err(CliError::usage(format!(
            "--starts {}: {n} starts × {steps} steps = {} steps, more than the limit of \
             {MAX_STEPS_PER_EVALUATION}",
            shown_within(&name, 200),
            n * steps
        )));
    }
    Ok(starts)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn set_names_the_problem_and_hints() {
        let mut c = Params::paper();
        let e = apply_set(&mut c, "populaton=3").unwrap_err();
        assert!(
            e.message.contains("did you mean 'population'"),
            "{}",
            e.message
        );
        let e = apply_set(&mut c, "zzzzzzzzzz=3").unwrap_err();
        assert!(!e.message.contains("did you mean"), "{}", e.message);
        let e = apply_set(&mut c, "population").unwrap_err();
        assert!(e.message.contains("NAME=VALUE"));
        // Ranges are checked once all assignments are made (see Setup::new).
        apply_set(&mut c, "mutation_rate=2").unwrap();
        assert!(c
            .validate()
            .unwrap_err()
            .to_string()
            .contains("out of range"));
        apply_set(&mut c, "mutation_rate=1/300").unwrap();
        assert_eq!(c.config.mutation_rate, 1.0 / 300.0);
        let e = apply_set(&mut c, "seed=3").unwrap_err();
        assert!(e.message.contains("--seed"), "{}", e.message);
    }
}
