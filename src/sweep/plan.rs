//! A sweep's plan: a small TOML file naming the command, the seeds, the trials and
//! generations, fixed `--set` values and the parameters that vary (docs/sweeps.md).
//!
//! ```toml
//! command = "experiment"
//! seeds = [1, 2, 3]
//! trials = 1
//! generations = 10
//! [set]
//! population = 24
//! [vary]
//! prey_hazard = [30, 40]
//! ```
//!
//! Every combination of the varied values is a *setting*; every setting runs once per
//! seed. Runs are numbered from 0, setting by setting (the parameters taken in the
//! alphabetical order of their names, the last changing fastest), seeds in the plan's
//! order within a setting. A run is the command
//! line `cga COMMAND --seed S --trials T --generations G --set NAME=VALUE …`, so any
//! run can be repeated alone. Every error is one line naming the field at fault.

use super::names::check_name;
use super::MOVE_SCALE;
use crate::formats::Params;
use crate::quote::{quoted, shown};
use toml::{Table, Value};

/// The most runs a plan may have without `--force`.
pub const MAX_RUNS: u64 = 100_000;
/// The most runs a plan may have at all (each setting is checked when the plan is read).
pub const MAX_RUNS_FORCED: u64 = 10_000_000;

/// What each run of the sweep runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Command {
    Experiment,
    EvolvePrey,
    Coevolve,
}

impl Command {
    /// The `cga` subcommand.
    pub fn name(self) -> &'static str {
        match self {
            Command::Experiment => "experiment",
            Command::EvolvePrey => "evolve-prey",
            Command::Coevolve => "coevolve",
        }
    }

    /// The run's file of the fixed evaluations of the population the report reads: the
    /// predators' in an experiment or a co-evolution, the prey's in `evolve-prey`.
    pub fn fixed_file(self) -> &'static str {
        match self {
            Command::Experiment | Command::EvolvePrey => "fixed.csv",
            Command::Coevolve => "predator_fixed.csv",
        }
    }

    /// The rate the report tests: a predator's capture rate, a prey's escape rate.
    pub fn rate(self) -> &'static str {
        match self {
            Command::EvolvePrey => "escape_rate",
            _ => "capture_rate",
        }
    }
}

/// A plan, read and checked.
#[derive(Clone, Debug, PartialEq)]
pub struct Plan {
    pub command: Command,
    pub seeds: Vec<u64>,
    pub trials: u32,
    pub generations: u32,
    /// `evolve-prey`'s fixed predator (its `--against`).
    pub against: Option<String>,
    /// The fixed values, `(name, value)` by name.
    pub set: Vec<(String, String)>,
    /// The varied parameters by name, and their values in the plan's order.
    pub vary: Vec<(String, Vec<String>)>,
}

/// One run of a plan.
#[derive(Clone, Debug, PartialEq)]
pub struct Run {
    pub index: u64,
    /// Its setting's number (from 0).
    pub setting: u64,
    pub seed: u64,
    /// The varied parameters' values of its setting.
    pub values: Vec<(String, String)>,
}

impl Run {
    /// "prey_hazard=30 seed=1": the setting's values, then the seed.
    pub fn label(&self) -> String {
        let mut parts: Vec<String> = self
            .values
            .iter()
            .map(|(n, v)| format!("{n}={v}"))
            .collect();
        parts.push(format!("seed={}", self.seed));
        parts.join(" ")
    }
}

/// "prey_hazard=30 start_min_sep=100" (or "all runs" when nothing varies).
pub fn setting_label(values: &[(String, String)]) -> String {
    if values.is_empty() {
        return "all runs".to_string();
    }
    let parts: Vec<String> = values.iter().map(|(n, v)| format!("{n}={v}")).collect();
    parts.join(" ")
}

const FIELDS: &str = "command, seeds, trials, generations, against, set, vary";

fn err(field: &str, message: impl std::fmt::Display) -> String {
    format!("{field}: {message}")
}

/// A TOML value as the text `--set` takes: a number, or a word (`fitness = "literal"`).
fn value_text(field: &str, v: &Value) -> Result<String, String> {
    match v {
        Value::Integer(i) => Ok(i.to_string()),
        // `{}` is the shortest text that reads back to the same bits.
        Value::Float(f) if f.is_finite() => Ok(format!("{f}")),
        Value::String(s) => Ok(s.clone()),
        Value::Float(f) => Err(err(field, format!("{f} is not a finite number"))),
        other => Err(err(
            field,
            format!("expected a number or a word, got {}", other.type_str()),
        )),
    }
}

fn whole(field: &str, v: &Value, lo: i64, hi: i64) -> Result<i64, String> {
    match v {
        Value::Integer(i) if (lo..=hi).contains(i) => Ok(*i),
        Value::Integer(i) => Err(err(
            field,
            format!("{i} is out of range (allowed {lo} to {hi})"),
        )),
        other => Err(err(
            field,
            format!("expected a whole number, got {}", other.type_str()),
        )),
    }
}

/// The one-line form of a TOML syntax error: its line and column, and its message.
fn syntax_error(text: &str, e: &toml::de::Error) -> String {
    let message = e
        .message()
        .lines()
        .next()
        .unwrap_or("not valid TOML")
        .trim();
    match e.span() {
        Some(span) => {
            let before = &text[..span.start.min(text.len())];
            let line = before.matches('\n').count() + 1;
            let column = before.len() - before.rfind('\n').map_or(0, |i| i + 1) + 1;
            format!("line {line}, column {column}: {message}")
        }
        None => message.to_string(),
    }
}

impl Plan {
    /// Reads a plan from its TOML text and checks every setting (each value's name, type
    /// and range, as `--set` would) and its size: more than [`MAX_RUNS`] runs need
    /// `force`. The error is one line naming the field at fault.
    pub fn parse(text: &str, force: bool) -> Result<Plan, String> {
        let table: Table = text.parse().map_err(|e| syntax_error(text, &e))?;
        if let Some(key) = table.keys().find(|k| !FIELDS.split(", ").any(|f| f == *k)) {
            return Err(err(
                &shown(key),
                format!("not a field of a plan (the fields: {FIELDS})"),
            ));
        }
        let command = match table.get("command") {
            None => {
                return Err(err(
                    "command",
                    "missing (experiment, evolve-prey or coevolve)",
                ))
            }
            Some(Value::String(s)) => match s.as_str() {
                "experiment" => Command::Experiment,
                "evolve-prey" => Command::EvolvePrey,
                "coevolve" => Command::Coevolve,
                _ => {
                    return Err(err(
                        "command",
                        format!("{} is not experiment, evolve-prey or coevolve", quoted(s)),
                    ))
                }
            },
            Some(other) => {
                return Err(err(
                    "command",
                    format!("expected a word, got {}", other.type_str()),
                ))
            }
        };
        let seeds = match table.get("seeds") {
            None => {
                return Err(err(
                    "seeds",
                    "missing (a list of seeds, e.g. seeds = [1, 2, 3])",
                ))
            }
            Some(Value::Array(items)) if items.is_empty() => {
                return Err(err("seeds", "an empty list"))
            }
            Some(Value::Array(items)) => items
                .iter()
                .enumerate()
                .map(|(i, v)| whole(&format!("seeds[{i}]"), v, 0, i64::MAX).map(|s| s as u64))
                .collect::<Result<Vec<u64>, String>>()?,
            Some(other) => {
                return Err(err(
                    "seeds",
                    format!("expected a list, got {}", other.type_str()),
                ))
            }
        };
        if let Some(i) = (1..seeds.len()).find(|&i| seeds[..i].contains(&seeds[i])) {
            return Err(err(
                &format!("seeds[{i}]"),
                format!("{} is given twice", seeds[i]),
            ));
        }
        let count = |name: &str, default: u32, lo: i64, hi: i64| -> Result<u32, String> {
            table
                .get(name)
                .map_or(Ok(default), |v| whole(name, v, lo, hi).map(|n| n as u32))
        };
        let trials = count("trials", 1, 1, 1_000)?;
        let generations = count("generations", 300, 0, 100_000)?;
        let against = match table.get("against") {
            None => None,
            Some(Value::String(s)) => Some(s.clone()),
            Some(other) => {
                return Err(err(
                    "against",
                    format!(
                        "expected 64 octal digits as a word, got {}",
                        other.type_str()
                    ),
                ))
            }
        };
        match (command, &against) {
            (Command::EvolvePrey, None) => {
                return Err(err(
                    "against",
                    "missing: evolve-prey needs the predator the prey evolve against",
                ))
            }
            (Command::Experiment | Command::Coevolve, Some(_)) => {
                return Err(err(
                    "against",
                    "only evolve-prey evolves against a fixed predator",
                ))
            }
            _ => {}
        }
        let group = |name: &str| -> Result<Vec<(String, Value)>, String> {
            match table.get(name) {
                None => Ok(Vec::new()),
                Some(Value::Table(t)) => {
                    Ok(t.iter().map(|(k, v)| (k.clone(), v.clone())).collect())
                }
                Some(other) => Err(err(
                    name,
                    format!("expected a table ([{name}]), got {}", other.type_str()),
                )),
            }
        };
        let set = group("set")?
            .into_iter()
            .map(|(k, v)| {
                let field = format!("set.{}", shown(&k));
                check_name(&field, &k)?;
                Ok((k, value_text(&field, &v)?))
            })
            .collect::<Result<Vec<_>, String>>()?;
        let vary = group("vary")?
            .into_iter()
            .map(|(k, v)| {
                let field = format!("vary.{}", shown(&k));
                check_name(&field, &k)?;
                if set.iter().any(|(n, _)| *n == k) {
                    return Err(err(&field, "is in [set] too; give it in one of them"));
                }
                let values = match v {
                    Value::Array(items) if items.is_empty() => {
                        return Err(err(&field, "an empty list"))
                    }
                    Value::Array(items) => items
                        .iter()
                        .enumerate()
                        .map(|(i, v)| value_text(&format!("{field}[{i}]"), v))
                        .collect::<Result<Vec<_>, String>>()?,
                    other => {
                        return Err(err(
                            &field,
                            format!("expected a list of values, got {}", other.type_str()),
                        ))
                    }
                };
                if let Some(i) = (1..values.len()).find(|&i| values[..i].contains(&values[i])) {
                    return Err(err(
                        &format!("{field}[{i}]"),
                        format!("{} is given twice", values[i]),
                    ));
                }
                Ok((k, values))
            })
            .collect::<Result<Vec<_>, String>>()?;
        let plan = Plan {
            command,
            seeds,
            trials,
            generations,
            against,
            set,
            vary,
        };
        let runs = plan.run_count();
        if runs > MAX_RUNS_FORCED || (runs > MAX_RUNS && !force) {
            let limit = if force { MAX_RUNS_FORCED } else { MAX_RUNS };
            let more = if force {
                ""
            } else {
                "; pass --force to run it all the same"
            };
            return Err(err(
                "vary",
                format!(
                    "the plan has {runs} runs ({} settings × {} seeds), more than {limit}{more}",
                    plan.setting_count(),
                    plan.seeds.len()
                ),
            ));
        }
        for s in 0..plan.setting_count() {
            plan.params(s, plan.seeds[0])?;
        }
        Ok(plan)
    }

    /// The number of settings: the product of the varied lists' lengths (saturating).
    pub fn setting_count(&self) -> u64 {
        self.vary
            .iter()
            .fold(1u64, |n, (_, v)| n.saturating_mul(v.len() as u64))
    }

    /// The number of runs: settings × seeds (saturating).
    pub fn run_count(&self) -> u64 {
        self.setting_count().saturating_mul(self.seeds.len() as u64)
    }

    /// The varied values of setting `s`: the last parameter changes fastest.
    pub fn setting(&self, s: u64) -> Vec<(String, String)> {
        let mut rest = s;
        let mut out = vec![(String::new(), String::new()); self.vary.len()];
        for (k, (name, values)) in self.vary.iter().enumerate().rev() {
            let n = values.len() as u64;
            out[k] = (name.clone(), values[(rest % n) as usize].clone());
            rest /= n;
        }
        out
    }

    /// Run `index`, or `None` past the last.
    pub fn run(&self, index: u64) -> Option<Run> {
        if index >= self.run_count() {
            return None;
        }
        let n = self.seeds.len() as u64;
        let setting = index / n;
        Some(Run {
            index,
            setting,
            seed: self.seeds[(index % n) as usize],
            values: self.setting(setting),
        })
    }

    /// The `--set NAME=VALUE` assignments of setting `s`: the fixed ones, then the varied
    /// ones, each by name; [`MOVE_SCALE`] becomes the predator's eight moves'
    /// forward and sideways components, scaled from the table the other assignments give.
    pub fn assignments(&self, s: u64) -> Result<Vec<String>, String> {
        let all: Vec<(String, String)> = self.set.iter().cloned().chain(self.setting(s)).collect();
        let mut out = Vec::new();
        let mut scale = None;
        for (name, value) in &all {
            if name == MOVE_SCALE {
                let field = self.field_of(name);
                let f: f64 = value
                    .trim()
                    .parse()
                    .map_err(|_| err(&field, format!("{} is not a number", quoted(value))))?;
                if !(f.is_finite() && f > 0.0 && f <= 8.0) {
                    return Err(err(
                        &field,
                        format!("{value} is out of range (allowed above 0 to 8)"),
                    ));
                }
                scale = Some(f);
            } else {
                out.push(format!("{name}={value}"));
            }
        }
        if let Some(f) = scale {
            let params = self.params_of(&out)?;
            for (code, m) in params.config.predator_moves.iter().enumerate() {
                out.push(format!("predator_moves.{code}.forward={}", m.forward * f));
                out.push(format!("predator_moves.{code}.left={}", m.left * f));
            }
        }
        Ok(out)
    }

    /// Where a parameter is given in the plan: `set.NAME` or `vary.NAME`.
    fn field_of(&self, name: &str) -> String {
        if self.set.iter().any(|(n, _)| n == name) {
            format!("set.{name}")
        } else {
            format!("vary.{name}")
        }
    }

    /// The parameters of `assignments` applied to the paper's settings, checked.
    fn params_of(&self, assignments: &[String]) -> Result<Params, String> {
        let mut params = Params::paper();
        params.config.trials = self.trials;
        params.config.generations = self.generations;
        for a in assignments {
            let (name, value) = a.split_once('=').unwrap_or((a, ""));
            params
                .assign(name, value)
                .map_err(|e| self.value_error(name, value, &e.to_string()))?;
        }
        params.validate().map_err(|e| {
            let name = e.field().to_string();
            let value = params.get(&name).unwrap_or_default();
            self.value_error(&name, &value, &e.to_string())
        })?;
        Ok(params)
    }

    /// "vary.NAME = VALUE: …": a value the scale made is blamed on the scale.
    fn value_error(&self, name: &str, value: &str, e: &str) -> String {
        let given =
            |n: &str| self.set.iter().any(|p| p.0 == n) || self.vary.iter().any(|p| p.0 == n);
        let name = if name.starts_with("predator_moves.") && !given(name) && given(MOVE_SCALE) {
            MOVE_SCALE
        } else {
            name
        };
        format!("{} = {value}: {e}", self.field_of(name))
    }

    /// The checked parameters of setting `s` with `seed`.
    pub fn params(&self, s: u64, seed: u64) -> Result<Params, String> {
        let mut p = self.params_of(&self.assignments(s)?)?;
        p.seed = seed;
        Ok(p)
    }

    /// The command line of `run` after `cga`, less the `--out DIR` it writes into.
    pub fn arguments(&self, run: &Run) -> Result<Vec<String>, String> {
        let mut args = vec![
            self.command.name().to_string(),
            "--seed".into(),
            run.seed.to_string(),
            "--trials".into(),
            self.trials.to_string(),
            "--generations".into(),
            self.generations.to_string(),
        ];
        if let Some(a) = &self.against {
            args.extend(["--against".to_string(), a.clone()]);
        }
        for a in self.assignments(run.setting)? {
            args.extend(["--set".to_string(), a]);
        }
        Ok(args)
    }
}
