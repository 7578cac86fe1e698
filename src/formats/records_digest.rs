//! A trial's records digest: what makes a run file tamper-evident (docs/model.md section
//! 8). The trial fingerprint also hashes the final population, which a run file does not
//! hold, so it cannot be recomputed on open; this digest covers exactly what the file
//! holds of a trial, bound to its configuration, seed and fingerprint so records cannot
//! be moved between trials or runs unnoticed.

use crate::cga::fingerprint::{hex, Fingerprint};
use crate::cga::record::{GenerationRecord, PopulationStats};
use crate::config::Config;

fn hash_stats(h: &mut Fingerprint, s: &PopulationStats) {
    h.f64(s.mean)
        .f64(s.best)
        .u64(s.best_index as u64)
        .f64(s.capture_rate)
        .f64(s.best_capture_rate);
    match s.mean_steps_to_capture {
        Some(v) => h.u64(1).f64(v),
        None => h.u64(0),
    };
}

/// The digest of one trial's records: FNV-1a over the canonical configuration, the
/// trial's seed and fingerprint, then per generation its number, every statistic's
/// IEEE-754 bits, the best chromosome and the fixed evaluation (or its absence).
pub fn records_digest(
    config: &Config,
    seed: u64,
    fingerprint: &str,
    history: &[GenerationRecord],
) -> String {
    let mut h = Fingerprint::default();
    h.str(&config.to_json()).u64(seed).str(fingerprint);
    for r in history {
        h.u64(r.generation.into());
        hash_stats(&mut h, &r.stats);
        h.bytes(r.best_chromosome.blocks());
        match &r.fixed {
            Some(f) => hash_stats(h.u64(1), f),
            None => {
                h.u64(0);
            }
        }
    }
    hex(h.finish())
}
