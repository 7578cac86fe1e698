//! `npm run fuzz`: every parser of untrusted input on generated inputs, natively (see
//! `tests/fuzz/mod.rs` for the parsers, the inputs and what each case checks).
//!
//! ```sh
//! cargo run --release --example fuzz                 # 1,000,000 inputs per parser
//! FUZZ_CASES=20000 FUZZ_SEED=7 cargo run --release --example fuzz
//! ```
//!
//! Prints one line per parser, `PARSER: N inputs, P panics, slowest T ms (A accepted)`,
//! then any failure with its input, and exits with 1 when there is one: a panic, an
//! input slower than 100 ms to parse, or an accepted input whose next step (plotting
//! it, resuming one generation, applying the reply, …) takes longer in one call or
//! finds it inconsistent. `FUZZ_THREADS` sets the threads (default: the cores).

#[path = "../tests/fuzz/mod.rs"]
mod fuzz;

fn main() {
    let cases = fuzz::cases_from_env(1_000_000);
    let seed = fuzz::seed_from_env();
    let threads = std::env::var("FUZZ_THREADS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    if cfg!(debug_assertions) {
        eprintln!(
            "note: a debug build; the time limit is 2 s a call (run with --release for 100 ms)"
        );
    }
    let t = std::time::Instant::now();
    // What a person waits, as the issue's limit says (the test suite times CPU instead).
    let tallies = fuzz::run_all(cases, seed, threads, fuzz::Timing::Wall);
    let ok = fuzz::report(&tallies);
    println!(
        "{} parsers, {cases} inputs each (seed {seed}), {:.0} s on {threads} threads: {}",
        tallies.len(),
        t.elapsed().as_secs_f64(),
        if ok { "all passed" } else { "FAILED" }
    );
    if !ok {
        std::process::exit(1);
    }
}
