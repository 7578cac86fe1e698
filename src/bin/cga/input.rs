//! Turning the command line's untrusted text into typed values: `--set NAME=VALUE`
//! assignments, chromosomes, and start positions (one on the command line, or a CSV
//! file of them). Every failure is a [`CliError`] whose message names the offending
//! argument, file line or field, so the user can fix it without reading code.

use crate::error::CliError;
use predator_cga::{Chromosome, Config, Model, Start};
use std::path::Path;

/// The header a starts file must begin with: predator x, y, heading, prey x, y,
/// heading (headings in degrees), the order `Start::from_degrees` takes.
pub const STARTS_HEADER: &str = "px,py,ph,qx,qy,qh";
const FIELDS: [&str; 6] = ["px", "py", "ph", "qx", "qy", "qh"];

/// Applies one `--set NAME=VALUE` through [`Config::set`] (which validates).
pub fn apply_set(config: &mut Config, assignment: &str) -> Result<(), CliError> {
    let Some((name, value)) = assignment.split_once('=') else {
        return Err(CliError::usage(format!(
            "--set expects NAME=VALUE, got '{assignment}'"
        )));
    };
    let name = name.trim();
    config.assign(name, value).map_err(|e| {
        if e.message == "no such parameter" {
            CliError::usage(format!(
                "--set {assignment}: there is no parameter '{name}'{}",
                suggestion(name)
            ))
        } else {
            CliError::usage(format!("--set {assignment}: {e}"))
        }
    })
}

/// " (did you mean 'x'?)" for the closest parameter name, plus where to find the list.
fn suggestion(name: &str) -> String {
    let names = Config::parameter_names();
    let best = names
        .iter()
        .map(|n| (edit_distance(name, n), n))
        .min_by_key(|(d, _)| *d);
    let hint = match best {
        // Beyond a third of the name the "closest" name is a guess, not a typo fix.
        Some((d, n)) if d <= (name.len() / 3).max(2) => format!("; did you mean '{n}'?"),
        _ => String::new(),
    };
    format!("{hint} (the names are listed by `cga experiment --help`)")
}

/// Levenshtein distance, for typo hints on a few dozen short names.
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

/// The text for `--set`'s long help: every settable name, movement tables folded.
pub fn parameter_help() -> String {
    let mut names: Vec<String> = Config::parameter_names()
        .into_iter()
        .filter(|n| !n.contains('.'))
        .collect();
    names.push("predator_moves.CODE.{forward,left,turn}".into());
    names.push("prey_moves.CODE.{forward,left,turn}".into());
    format!(
        "Change one configuration value (repeatable; applied in order, each checked). \
         CODE is a movement's 3-bit code 0-7 from the paper's Table 1.\n\nNames: {}",
        names.join(", ")
    )
}

/// Parses `--chromosome`: 64 octal digits.
pub fn chromosome(text: &str) -> Result<Chromosome, CliError> {
    Chromosome::parse(text).map_err(|e| CliError::usage(format!("--chromosome: {e}")))
}

/// Parses six comma-separated numbers into a legal start; `place` prefixes messages.
fn start_fields(model: &Model, fields: &[&str], place: &str) -> Result<Start, CliError> {
    if fields.len() != 6 {
        return Err(CliError::usage(format!(
            "{place}: expected 6 numbers ({STARTS_HEADER}), found {}",
            fields.len()
        )));
    }
    let mut v = [0.0; 6];
    for (k, (slot, text)) in v.iter_mut().zip(fields).enumerate() {
        let text = text.trim();
        *slot = text
            .parse::<f64>()
            .ok()
            .filter(|x| x.is_finite())
            .ok_or_else(|| {
                CliError::usage(format!(
                    "{place}: {} is '{text}', which is not a finite number",
                    FIELDS[k]
                ))
            })?;
    }
    let start = Start::from_degrees(v);
    if !model.start_is_legal(&start) {
        let (lo, hi) = (model.radius, model.arena.size - model.radius);
        let who = if model.arena.contains(start.predator.position, model.radius) {
            format!("the prey's centre ({}, {})", v[3], v[4])
        } else {
            format!("the predator's centre ({}, {})", v[0], v[1])
        };
        return Err(CliError::usage(format!(
            "{place}: {who} is outside the arena (x and y must be within {lo} to {hi})"
        )));
    }
    Ok(start)
}

/// Parses `--start px,py,ph,qx,qy,qh`.
pub fn start_argument(model: &Model, text: &str) -> Result<Start, CliError> {
    let fields: Vec<&str> = text.split(',').collect();
    start_fields(model, &fields, "--start")
}

/// Reads a starts file: the header [`STARTS_HEADER`], then one start per line (blank
/// lines are skipped). Messages name the file and the 1-based line.
pub fn starts_file(model: &Model, path: &Path) -> Result<Vec<Start>, CliError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| CliError::io(format!("cannot read starts file {}: {e}", path.display())))?;
    parse_starts(model, &text, &path.display().to_string())
}

/// The body of [`starts_file`], separate so it can be tested without files.
pub fn parse_starts(model: &Model, text: &str, name: &str) -> Result<Vec<Start>, CliError> {
    let mut lines = text.lines().enumerate();
    let header = lines
        .next()
        .map(|(_, l)| l.trim_start_matches('\u{feff}').trim())
        .unwrap_or("");
    if header != STARTS_HEADER {
        return Err(CliError::usage(format!(
            "{name} line 1: the header must be exactly {STARTS_HEADER}, found '{header}'"
        )));
    }
    let mut starts = Vec::new();
    for (i, line) in lines {
        if line.trim().is_empty() {
            continue;
        }
        let fields: Vec<&str> = line.split(',').collect();
        starts.push(start_fields(
            model,
            &fields,
            &format!("{name} line {}", i + 1),
        )?);
    }
    if starts.is_empty() {
        return Err(CliError::usage(format!(
            "{name} holds no start positions after its header"
        )));
    }
    Ok(starts)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn model() -> Model {
        Model::new(&Config::default())
    }

    #[test]
    fn starts_parse_and_report_lines() {
        let m = model();
        let ok = parse_starts(&m, "px,py,ph,qx,qy,qh\n10,20,90,200,200,0\n\n", "f").unwrap();
        assert_eq!(ok.len(), 1);
        assert_eq!(ok[0].to_degrees()[0], 10.0);

        let e = parse_starts(&m, "x,y\n1,2", "f").unwrap_err();
        assert!(e.message.contains("line 1") && e.message.contains("header"));
        let e =
            parse_starts(&m, "px,py,ph,qx,qy,qh\n10,20,90,200,200,0\n1,2,3\n", "f").unwrap_err();
        assert!(e.message.contains("f line 3") && e.message.contains("found 3"));
        let e = parse_starts(&m, "px,py,ph,qx,qy,qh\n10,20,90,abc,200,0\n", "f").unwrap_err();
        assert!(e.message.contains("qx is 'abc'"), "{}", e.message);
        let e = parse_starts(&m, "px,py,ph,qx,qy,qh\n10,20,90,200,NaN,0\n", "f").unwrap_err();
        assert!(e.message.contains("qy"), "{}", e.message);
        let e = parse_starts(&m, "px,py,ph,qx,qy,qh\n2,20,90,200,200,0\n", "f").unwrap_err();
        assert!(e.message.contains("predator's centre"), "{}", e.message);
        let e = parse_starts(&m, "px,py,ph,qx,qy,qh\n", "f").unwrap_err();
        assert!(e.message.contains("no start positions"));
        let e = parse_starts(&m, "", "f").unwrap_err();
        assert!(e.message.contains("header"));
    }

    #[test]
    fn set_names_the_problem_and_hints() {
        let mut c = Config::default();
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
        // Ranges are checked once all assignments are made (see ModelArgs::config).
        apply_set(&mut c, "mutation_rate=2").unwrap();
        assert!(c.validate().unwrap_err().message.contains("out of range"));
        assert_eq!(edit_distance("kitten", "sitting"), 3);
    }
}
