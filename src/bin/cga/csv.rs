//! The CSV files the commands write, row by row as generations finish, so that an
//! interrupted run keeps what it did.

use crate::driver::NewRecords;
use crate::error::CliError;
use predator_cga::cga::record::PopulationStats;
use predator_cga::cga::side::Role;
use predator_cga::Experiment;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::PathBuf;

/// A CSV file being written row by row.
pub struct Csv {
    path: PathBuf,
    out: BufWriter<File>,
}

impl Csv {
    pub fn create(path: PathBuf, header: &str) -> Result<Self, CliError> {
        let file = File::create(&path).map_err(|e| CliError::write(&path, e))?;
        let mut csv = Csv {
            path,
            out: BufWriter::new(file),
        };
        csv.row(format_args!("{header}"))?;
        Ok(csv)
    }

    pub fn row(&mut self, line: std::fmt::Arguments<'_>) -> Result<(), CliError> {
        writeln!(self.out, "{line}").map_err(|e| CliError::write(&self.path, e))
    }

    pub fn flush(&mut self) -> Result<(), CliError> {
        self.out.flush().map_err(|e| CliError::write(&self.path, e))
    }
}

/// `{}` of an f64 is the shortest text that reads back to the same bits; a missing
/// value is an empty field.
pub fn opt(v: Option<f64>) -> String {
    v.map(|v| v.to_string()).unwrap_or_default()
}

/// The per-generation and fixed-evaluation files of one population of an experiment,
/// written as its records appear. A predator population's rates are capture rates; a
/// prey population's are escape rates (docs/model.md section 10), one minus the rate
/// at which its predator caught it.
pub struct PopulationCsv {
    role: Role,
    generations: Csv,
    fixed: Option<Csv>,
    records: NewRecords,
}

/// The per-generation CSV's header for a population of `role`.
pub fn generations_header(role: Role) -> String {
    format!("trial,generation,mean,best,{},best_chromosome", rate(role))
}

/// The fixed-evaluation CSV's header for a population of `role`.
pub fn fixed_header(role: Role) -> String {
    let r = rate(role);
    format!("trial,seed,generation,mean,best,{r},best_{r},mean_steps_to_capture")
}

fn rate(role: Role) -> &'static str {
    match role {
        Role::Predator => "capture_rate",
        Role::Prey => "escape_rate",
    }
}

impl PopulationCsv {
    /// Creates the files (a fixed-evaluation one only where `fixed` names it), so that
    /// an unwritable directory fails before the run, not after it.
    pub fn create(
        role: Role,
        generations: PathBuf,
        fixed: Option<PathBuf>,
    ) -> Result<Self, CliError> {
        Ok(PopulationCsv {
            role,
            generations: Csv::create(generations, &generations_header(role))?,
            fixed: fixed
                .map(|path| Csv::create(path, &fixed_header(role)))
                .transpose()?,
            records: NewRecords::of(role),
        })
    }

    /// Writes every record of the population not written yet.
    pub fn catch_up(&mut self, exp: &Experiment) -> Result<(), CliError> {
        let (role, generations, fixed) = (self.role, &mut self.generations, &mut self.fixed);
        self.records.catch_up(exp, |trial, seed, r| {
            let s = &r.stats;
            generations.row(format_args!(
                "{trial},{},{},{},{},{}",
                r.generation,
                s.mean,
                s.best,
                rates(role, s).0,
                r.best_chromosome
            ))?;
            if let (Some(csv), Some(f)) = (fixed.as_mut(), &r.fixed) {
                let (population, best) = rates(role, f);
                csv.row(format_args!(
                    "{trial},{seed},{},{},{},{population},{best},{}",
                    r.generation,
                    f.mean,
                    f.best,
                    opt(f.mean_steps_to_capture)
                ))?;
            }
            Ok(())
        })
    }

    pub fn flush(&mut self) -> Result<(), CliError> {
        self.generations.flush()?;
        self.fixed.as_mut().map_or(Ok(()), Csv::flush)
    }
}

/// The population's and its best individual's rate, as the role counts it.
fn rates(role: Role, s: &PopulationStats) -> (f64, f64) {
    match role {
        Role::Predator => (s.capture_rate, s.best_capture_rate),
        Role::Prey => (s.escape_rate(), s.best_escape_rate()),
    }
}
