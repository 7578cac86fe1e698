//! Which instructions the native evaluation may use (docs/model.md section 6, "The
//! processor's own instructions").
//!
//! A native build targets the baseline x86-64 of 2003 (SSE2), which every x86-64
//! processor runs. Most processors since 2013 have the level its software calls
//! x86-64-v3 (AVX2, BMI1/2, FMA, …), with which the tree of episodes' loop
//! ([`crate::cga::memo::EpisodeMemo`]) compiles to fewer instructions (three-operand
//! arithmetic, fewer register copies). So the loop is compiled once for each [`Level`],
//! and the processor's own features, read once, choose which copy runs; a program may
//! allow fewer ([`choose`]). The library reads no environment: the `cga` command, the
//! examples and the benchmarks take the choice from `CGA_CPU` and parse it as a
//! [`Choice`].
//!
//! The results are the same bits whichever copy runs: Rust never fuses a multiplication
//! and an addition unless told to (`mul_add`, which the model does not use), and the
//! arithmetic every copy uses (+, −, ×, ÷, √, comparisons) is IEEE 754's, exactly
//! rounded on every processor. `tests/processor.rs` checks each copy the processor can
//! run against the baseline one; WebAssembly has one copy (V8 picks its own
//! instructions).

use crate::cga::named;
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
}

impl Level {
    /// Every level, lowest first.
    pub const ALL: [Level; 2] = [Level::Baseline, Level::X86_64V3];

    /// The highest level.
    pub const HIGHEST: Level = Level::X86_64V3;

    /// Its name: `baseline`, `x86-64-v3`.
    pub fn name(self) -> &'static str {
        match self {
            Level::Baseline => "baseline",
            Level::X86_64V3 => "x86-64-v3",
        }
    }
}

/// Which copies a program allows: every one the processor runs, or those up to a level.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Choice {
    /// The highest copy the processor runs (the default).
    #[default]
    Auto,
    /// At most this copy.
    AtMost(Level),
}

/// A [`Choice`]'s text that is none, quoted: its message reads after the setting's
/// name ("CGA_CPU must be …").
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ChoiceError(String);

impl std::fmt::Display for ChoiceError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let names = named::listed(std::iter::once("auto").chain(Level::ALL.map(Level::name)));
        write!(f, "must be {names}, not {}", self.0)
    }
}

impl std::error::Error for ChoiceError {}

impl std::str::FromStr for Choice {
    type Err = ChoiceError;

    /// `auto`, or a level's [`name`](Level::name).
    fn from_str(text: &str) -> Result<Choice, ChoiceError> {
        match text {
            "auto" => Ok(Choice::Auto),
            _ => named::parse(&Level::ALL, Level::name, text)
                .map(Choice::AtMost)
                .map_err(ChoiceError),
        }
    }
}

/// The highest copy allowed to run ([`limit`]); by default every one.
static LIMIT: AtomicU8 = AtomicU8::new(Level::HIGHEST as u8);

/// Allows the native evaluation copies up to `level` (the default is every one): for
/// comparing them. Never changes a result.
pub fn limit(level: Level) {
    LIMIT.store(level as u8, Ordering::Relaxed);
}

/// Applies a program's [`Choice`]: [`limit`] to its level, or to none but the processor's.
pub fn choose(choice: Choice) {
    limit(match choice {
        Choice::Auto => Level::HIGHEST,
        Choice::AtMost(level) => level,
    });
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
    if v3 {
        Level::X86_64V3
    } else {
        Level::Baseline
    }
}

#[cfg(not(target_arch = "x86_64"))]
fn detect() -> Level {
    Level::Baseline
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_choice_is_auto_or_a_level_by_name() {
        assert_eq!("auto".parse(), Ok(Choice::Auto));
        assert_eq!("baseline".parse(), Ok(Choice::AtMost(Level::Baseline)));
        assert_eq!("x86-64-v3".parse(), Ok(Choice::AtMost(Level::X86_64V3)));
        for refused in ["x86-64-v4", "", "Auto", "sse9"] {
            assert!(refused.parse::<Choice>().is_err(), "{refused:?}");
        }
        let e = "sse9".parse::<Choice>().unwrap_err();
        assert_eq!(
            e.to_string(),
            "must be auto, baseline or x86-64-v3, not 'sse9'"
        );
    }
}
