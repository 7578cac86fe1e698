//! Which instructions the native evaluation may use (docs/model.md section 6, "The
//! processor's own instructions").
//!
//! A native build targets the baseline x86-64 of 2003 (SSE2), which every x86-64
//! processor runs. Most processors since 2013 have the level its software calls
//! x86-64-v3 (AVX2, BMI1/2, FMA, …): with it, the tree of episodes' loop
//! ([`crate::cga::memo::EpisodeMemo`]) compiles to about a fifth fewer instructions
//! (three-operand arithmetic, no register copies). So the loop is compiled twice, and
//! the processor's own features, read once, choose which one runs.
//!
//! The results are the same bits either way: Rust never fuses a multiplication and an
//! addition unless told to (`mul_add`, which the model does not use), and the
//! arithmetic both versions use (+, −, ×, ÷, √, comparisons) is IEEE 754's, exactly
//! rounded on every processor. `tests/processor.rs` checks the two versions against
//! each other; WebAssembly has one version (V8 picks its own instructions).

use std::sync::atomic::{AtomicBool, Ordering};

/// Whether the x86-64-v3 version may run where the processor has it (the default).
static EXTENSIONS: AtomicBool = AtomicBool::new(true);

/// Lets the native evaluation use the processor's extensions (`true`, the default) or
/// keeps it to the baseline version (`false`: for comparing the two, as `CGA_CPU=baseline`
/// does for the `cga` command). Never changes a result.
pub fn use_extensions(allowed: bool) {
    EXTENSIONS.store(allowed, Ordering::Relaxed);
}

/// Applies a setting of the versions: `auto` (the default: the processor's
/// extensions where it has them) or `baseline` ([`use_extensions`]). The `cga` command
/// and the examples take it from the environment variable `CGA_CPU`; an error names the
/// value refused.
pub fn apply_setting(value: &str) -> Result<(), String> {
    match value {
        "auto" => use_extensions(true),
        "baseline" => use_extensions(false),
        other => {
            return Err(format!(
                "CGA_CPU must be auto or baseline, not {}",
                crate::quote::quoted(other)
            ))
        }
    }
    Ok(())
}

/// The version of the evaluation's loop that runs here: `"x86-64-v3"` or `"baseline"`.
pub fn version() -> &'static str {
    if x86_64_v3() {
        "x86-64-v3"
    } else {
        "baseline"
    }
}

/// Whether the x86-64-v3 version runs: it is allowed ([`use_extensions`]) and the
/// processor has every feature it is compiled for ([`X86_64_V3`]).
#[inline]
pub(crate) fn x86_64_v3() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        EXTENSIONS.load(Ordering::Relaxed)
            && std::arch::is_x86_feature_detected!("avx")
            && std::arch::is_x86_feature_detected!("avx2")
            && std::arch::is_x86_feature_detected!("bmi1")
            && std::arch::is_x86_feature_detected!("bmi2")
            && std::arch::is_x86_feature_detected!("f16c")
            && std::arch::is_x86_feature_detected!("fma")
            && std::arch::is_x86_feature_detected!("lzcnt")
            && std::arch::is_x86_feature_detected!("movbe")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}
