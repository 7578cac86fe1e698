//! Which instructions the native evaluation may use (docs/model.md section 6, "The
//! processor's own instructions").
//!
//! A native build targets the baseline x86-64 of 2003 (SSE2), which every x86-64
//! processor runs. Most processors since 2013 have the level its software calls
//! x86-64-v3 (AVX2, BMI1/2, FMA, …), and many servers and some laptops since 2017 the
//! level x86-64-v4 (AVX-512, with twice the vector registers). With them, the tree of
//! episodes' loop ([`crate::cga::memo::EpisodeMemo`]) compiles to fewer instructions
//! (three-operand arithmetic, fewer register copies, comparisons into mask registers).
//! So the loop is compiled once for each [`Level`], and the processor's own features,
//! read once, choose which copy runs.
//!
//! The results are the same bits whichever copy runs: Rust never fuses a multiplication
//! and an addition unless told to (`mul_add`, which the model does not use), and the
//! arithmetic every copy uses (+, −, ×, ÷, √, comparisons) is IEEE 754's, exactly
//! rounded on every processor. `tests/processor.rs` checks each copy the processor can
//! run against the baseline one; WebAssembly has one copy (V8 picks its own
//! instructions).

use std::sync::atomic::{AtomicU8, Ordering};
use std::sync::OnceLock;

/// A copy of the evaluation's loop, by the instructions it is compiled for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
#[repr(u8)]
pub enum Level {
    /// Any x86-64 processor (SSE2), and every other processor.
    Baseline = 0,
    /// AVX, AVX2, BMI1, BMI2, F16C, FMA, LZCNT, MOVBE.
    X86_64V3 = 1,
    /// x86-64-v3 and AVX-512 F, BW, CD, DQ, VL.
    X86_64V4 = 2,
}

impl Level {
    /// Every level, lowest first.
    pub const ALL: [Level; 3] = [Level::Baseline, Level::X86_64V3, Level::X86_64V4];

    /// The name `CGA_CPU` takes: `baseline`, `x86-64-v3`, `x86-64-v4`.
    pub fn name(self) -> &'static str {
        match self {
            Level::Baseline => "baseline",
            Level::X86_64V3 => "x86-64-v3",
            Level::X86_64V4 => "x86-64-v4",
        }
    }
}

/// The highest copy allowed to run ([`limit`]); by default every one.
static LIMIT: AtomicU8 = AtomicU8::new(Level::X86_64V4 as u8);

/// Allows the native evaluation copies up to `level` (the default is every one): for
/// comparing them, as `CGA_CPU` does for the `cga` command. Never changes a result.
pub fn limit(level: Level) {
    LIMIT.store(level as u8, Ordering::Relaxed);
}

/// The environment variable that sets the highest copy allowed ([`apply_environment`]).
pub const VARIABLE: &str = "CGA_CPU";

/// Applies [`VARIABLE`] if it is set, as the `cga` command, the examples and the
/// benchmarks do at start-up ([`apply_setting`]). Unset, every copy is allowed.
pub fn apply_environment() -> Result<(), String> {
    match std::env::var(VARIABLE) {
        Ok(value) => apply_setting(&value),
        Err(_) => Ok(()),
    }
}

/// Applies a setting of [`VARIABLE`]: `auto` (the default: the highest copy the
/// processor runs) or a level's name, the highest copy allowed ([`limit`]). An error
/// names the value refused.
pub fn apply_setting(value: &str) -> Result<(), String> {
    let level = match value {
        "auto" => Level::X86_64V4,
        _ => *Level::ALL
            .iter()
            .find(|l| l.name() == value)
            .ok_or_else(|| {
                format!(
                    "{VARIABLE} must be auto, baseline, x86-64-v3 or x86-64-v4, not {}",
                    crate::quote::quoted(value)
                )
            })?,
    };
    limit(level);
    Ok(())
}

/// The highest level this processor has (read once).
pub fn supported() -> Level {
    static SUPPORTED: OnceLock<Level> = OnceLock::new();
    *SUPPORTED.get_or_init(detect)
}

/// The copy that runs: the processor's highest level, at most the [`limit`].
#[inline]
pub fn level() -> Level {
    supported().min(Level::ALL[usize::from(LIMIT.load(Ordering::Relaxed))])
}

#[cfg(target_arch = "x86_64")]
fn detect() -> Level {
    use std::arch::is_x86_feature_detected as has;
    let v3 = has!("avx")
        && has!("avx2")
        && has!("bmi1")
        && has!("bmi2")
        && has!("f16c")
        && has!("fma")
        && has!("lzcnt")
        && has!("movbe");
    let v4 = v3
        && has!("avx512f")
        && has!("avx512bw")
        && has!("avx512cd")
        && has!("avx512dq")
        && has!("avx512vl");
    match (v3, v4) {
        (_, true) => Level::X86_64V4,
        (true, false) => Level::X86_64V3,
        _ => Level::Baseline,
    }
}

#[cfg(not(target_arch = "x86_64"))]
fn detect() -> Level {
    Level::Baseline
}
