//! A checked run file as compact bytes, so the page can take in a run that a Web Worker
//! has read and checked without parsing its JSON again, a chunk at a time.
//!
//! [`to_binary`] writes a [`RunFile`] as a short header (its configuration, seed,
//! fingerprints and each trial's record counts, as JSON of a few hundred bytes) and
//! then every record as [`RECORD_BYTES`] fixed-width bytes: each trial's history, then
//! its prey history, framed as [`super::framed`] says. [`RunBuilder`] reads those bytes
//! back, cut anywhere, pushed a chunk at a time; its finish runs the same checks as
//! [`RunFile::parse`], so the bytes give the run the file gives, or an error: they are
//! untrusted too.
//!
//! A record: the generation (u32), a flag byte, the statistics of its own starts and
//! of the fixed positions (5 × f64 and the best index as u64 each), the best chromosome
//! and the fixed best (64 movement codes each), all little-endian; f64s as their bits.

use super::framed::{Contents, Framing, Reader};
use super::run_file::{RunFile, RunFileError, TrialFile, FORMAT, VERSION};
use super::run_size::MAX_RUN_FILE_BYTES;
use crate::cga::chromosome::{Chromosome, BLOCKS};
use crate::cga::coevolution::Setup;
use crate::cga::record::{GenerationRecord, PopulationStats};
use crate::config::Config;
use serde::{Deserialize, Serialize};

/// What the bytes begin with.
pub const MAGIC: &[u8; 8] = b"pcga-rb1";
/// The bytes of one record.
pub const RECORD_BYTES: usize = 4 + 1 + 2 * STATS_BYTES + 2 * BLOCKS;
const STATS_BYTES: usize = 6 * 8;
/// The run's framing: its header of at most 4 MiB (the JSON of a configuration and of
/// each trial's seed, fingerprints and counts is far shorter), then its records.
pub const FRAMING: Framing = Framing {
    magic: MAGIC,
    item_bytes: RECORD_BYTES,
    max_header_bytes: 1 << 22,
    not_begun: "they do not begin as a parsed run does",
    header_unread: "its header does not read",
    ends_early: "they end before their last record",
};
/// The most records a run file of [`MAX_RUN_FILE_BYTES`] can hold: a record's JSON is
/// longer than its best chromosome's 64 digits.
const MAX_RECORDS: u64 = MAX_RUN_FILE_BYTES / BLOCKS as u64;

const HAS_STEPS: u8 = 1;
const HAS_FIXED: u8 = 2;
const HAS_FIXED_STEPS: u8 = 4;
const HAS_FIXED_BEST: u8 = 8;

/// The run file without its records: what the bytes' header holds.
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Header {
    config: Config,
    seed: u64,
    fingerprint: String,
    complete: bool,
    setup: Setup,
    trials: Vec<TrialHeader>,
}

/// A trial without its records, and how many of each it has.
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct TrialHeader {
    trial: u32,
    seed: u64,
    fingerprint: String,
    records_digest: String,
    complete: bool,
    history: u32,
    prey_history: u32,
    prey_records_digest: Option<String>,
}

/// A checked run file as bytes (see the module's description).
pub fn to_binary(file: &RunFile) -> Vec<u8> {
    let header = Header {
        config: file.config.clone(),
        seed: file.seed,
        fingerprint: file.fingerprint.clone(),
        complete: file.complete,
        setup: file.setup,
        trials: file
            .trials
            .iter()
            .map(|t| TrialHeader {
                trial: t.trial,
                seed: t.seed,
                fingerprint: t.fingerprint.clone(),
                records_digest: t.records_digest.clone(),
                complete: t.complete,
                history: t.history.len() as u32,
                prey_history: t.prey_history.len() as u32,
                prey_records_digest: t.prey_records_digest.clone(),
            })
            .collect(),
    };
    let records = file
        .trials
        .iter()
        .map(|t| t.history.len() + t.prey_history.len())
        .sum();
    FRAMING.write(&header, records, |out| {
        for t in &file.trials {
            for r in t.history.iter().chain(&t.prey_history) {
                write_record(out, r);
            }
        }
    })
}

fn write_stats(out: &mut Vec<u8>, s: Option<&PopulationStats>) {
    let s = s.copied().unwrap_or(PopulationStats {
        mean: 0.0,
        best: 0.0,
        best_index: 0,
        capture_rate: 0.0,
        best_capture_rate: 0.0,
        mean_steps_to_capture: None,
    });
    for v in [
        s.mean,
        s.best,
        s.capture_rate,
        s.best_capture_rate,
        s.mean_steps_to_capture.unwrap_or(0.0),
    ] {
        out.extend_from_slice(&v.to_bits().to_le_bytes());
    }
    out.extend_from_slice(&(s.best_index as u64).to_le_bytes());
}

fn write_record(out: &mut Vec<u8>, r: &GenerationRecord) {
    let mut flags = 0;
    for (on, flag) in [
        (r.stats.mean_steps_to_capture.is_some(), HAS_STEPS),
        (r.fixed.is_some(), HAS_FIXED),
        (
            r.fixed.is_some_and(|f| f.mean_steps_to_capture.is_some()),
            HAS_FIXED_STEPS,
        ),
        (r.fixed_best.is_some(), HAS_FIXED_BEST),
    ] {
        if on {
            flags |= flag;
        }
    }
    out.extend_from_slice(&r.generation.to_le_bytes());
    out.push(flags);
    write_stats(out, Some(&r.stats));
    write_stats(out, r.fixed.as_ref());
    out.extend_from_slice(r.best_chromosome.blocks());
    out.extend_from_slice(r.fixed_best.as_ref().unwrap_or(&r.best_chromosome).blocks());
}

/// Reads fixed-width fields off the front of a record.
struct Fields<'a>(&'a [u8]);

impl Fields<'_> {
    fn take<const N: usize>(&mut self) -> [u8; N] {
        let (head, rest) = self.0.split_at(N);
        self.0 = rest;
        head.try_into().expect("N bytes")
    }
    fn f64(&mut self) -> f64 {
        f64::from_bits(u64::from_le_bytes(self.take()))
    }
    fn stats(&mut self, has_steps: bool) -> Result<PopulationStats, String> {
        let [mean, best, capture_rate, best_capture_rate, steps] = [(); 5].map(|()| self.f64());
        let best_index = usize::try_from(u64::from_le_bytes(self.take()))
            .map_err(|_| "a best index out of range".to_string())?;
        Ok(PopulationStats {
            mean,
            best,
            best_index,
            capture_rate,
            best_capture_rate,
            mean_steps_to_capture: has_steps.then_some(steps),
        })
    }
    fn chromosome(&mut self) -> Result<Chromosome, String> {
        Chromosome::from_blocks(self.take()).map_err(|e| e.to_string())
    }
}

fn read_record(bytes: &[u8]) -> Result<GenerationRecord, String> {
    let mut f = Fields(bytes);
    let generation = u32::from_le_bytes(f.take());
    let [flags] = f.take();
    if flags & !(HAS_STEPS | HAS_FIXED | HAS_FIXED_STEPS | HAS_FIXED_BEST) != 0 {
        return Err(format!("a record's flags are {flags}"));
    }
    let stats = f.stats(flags & HAS_STEPS != 0)?;
    let fixed = f.stats(flags & HAS_FIXED_STEPS != 0)?;
    let best_chromosome = f.chromosome()?;
    let fixed_best = f.chromosome()?;
    Ok(GenerationRecord {
        generation,
        stats,
        best_chromosome,
        fixed: (flags & HAS_FIXED != 0).then_some(fixed),
        fixed_best: (flags & HAS_FIXED_BEST != 0).then_some(fixed_best),
    })
}

/// Why bytes are not a whole run.
fn broken(reason: impl Into<String>) -> RunFileError {
    RunFileError::Binary {
        reason: reason.into(),
    }
}

/// A run's bytes as they are read: the header, and the trials read so far, the last one
/// filling.
pub struct RunContents {
    header: Header,
    trials: Vec<TrialFile>,
}

/// Takes in a run's bytes a chunk at a time (cut anywhere), then checks it whole.
pub type RunBuilder = Reader<RunContents>;

impl Contents for RunContents {
    const FRAMING: &'static Framing = &FRAMING;
    type Header = Header;
    type Whole = RunFile;
    type Error = RunFileError;

    fn broken(reason: String) -> RunFileError {
        broken(reason)
    }

    fn begin(header: Header) -> Result<RunContents, RunFileError> {
        let records: u64 = header
            .trials
            .iter()
            .map(|t| u64::from(t.history) + u64::from(t.prey_history))
            .sum();
        if records > MAX_RECORDS {
            return Err(broken(format!(
                "{records} records, more than a run file holds"
            )));
        }
        let mut run = RunContents {
            header,
            trials: Vec::new(),
        };
        run.next_trial();
        Ok(run)
    }

    /// Adds one record where it is due.
    fn add(&mut self, bytes: &[u8]) -> Result<(), RunFileError> {
        let k = self.trials.len().wrapping_sub(1);
        let (Some(t), Some(h)) = (self.trials.last_mut(), self.header.trials.get(k)) else {
            return Err(broken("more records than its header counts"));
        };
        let record = read_record(bytes).map_err(|e| broken(format!("trial {}: {e}", k + 1)))?;
        if t.history.len() < h.history as usize {
            t.history.push(record);
        } else if t.prey_history.len() < h.prey_history as usize {
            t.prey_history.push(record);
        } else {
            return Err(broken("more records than its header counts"));
        }
        if t.history.len() == h.history as usize && t.prey_history.len() == h.prey_history as usize
        {
            self.next_trial();
        }
        Ok(())
    }

    fn is_whole(&self) -> bool {
        self.trials.len() == self.header.trials.len()
            && self.trials.iter().zip(&self.header.trials).all(|(t, h)| {
                t.history.len() == h.history as usize
                    && t.prey_history.len() == h.prey_history as usize
            })
    }

    /// The run, checked as [`RunFile::parse`] checks a file's.
    fn finish(self) -> Result<RunFile, RunFileError> {
        let header = self.header;
        let file = RunFile {
            format: FORMAT.to_string(),
            version: VERSION,
            config: header.config,
            seed: header.seed,
            fingerprint: header.fingerprint,
            complete: header.complete,
            setup: header.setup,
            trials: self.trials,
        };
        file.check()?;
        Ok(file)
    }
}

impl RunContents {
    /// Starts the next trial the header names that has records to come, if any.
    fn next_trial(&mut self) {
        while let Some(t) = self.header.trials.get(self.trials.len()) {
            self.trials.push(TrialFile {
                trial: t.trial,
                seed: t.seed,
                fingerprint: t.fingerprint.clone(),
                records_digest: t.records_digest.clone(),
                complete: t.complete,
                history: Vec::with_capacity(t.history as usize),
                prey_history: Vec::with_capacity(t.prey_history as usize),
                prey_records_digest: t.prey_records_digest.clone(),
            });
            if t.history > 0 || t.prey_history > 0 {
                return;
            }
        }
    }
}

/// The run in `bytes` (all of them at once), checked.
pub fn from_binary(bytes: &[u8]) -> Result<RunFile, RunFileError> {
    RunBuilder::read(bytes)
}
