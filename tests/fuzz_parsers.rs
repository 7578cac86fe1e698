//! Every parser of untrusted input on 2,000 generated inputs each (`FUZZ_CASES` to
//! change it), so the normal test suite runs the fuzzing harness that `npm run fuzz`
//! runs at a million (tests/fuzz/mod.rs): no panic, no input slow to parse, and no
//! accepted input that its next step (plotting, resuming, applying) cannot handle.
//! "Slow" is in CPU time here (`Timing::Cpu`): the suite runs on shared machines, whose
//! other work stretches wall-clock time but not what a parser costs.
#![cfg(not(target_arch = "wasm32"))]

mod fuzz;

/// The tests of this file run one at a time: CPU time is the whole process's.
static ONE_AT_A_TIME: std::sync::Mutex<()> = std::sync::Mutex::new(());

#[test]
fn every_parser_survives_generated_inputs() {
    let _alone = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let cases = fuzz::cases_from_env(2_000);
    let tallies = fuzz::run_all(cases, fuzz::seed_from_env(), 2, fuzz::Timing::Cpu);
    let ok = fuzz::report(&tallies);
    for (name, t) in &tallies {
        assert_eq!(t.inputs, cases, "{name}");
        assert!(
            t.accepted > 0,
            "{name}: some inputs are accepted, so the next step runs"
        );
        assert!(
            t.accepted < cases,
            "{name}: some inputs are refused, so the checks run"
        );
    }
    assert!(ok, "a parser failed (see above)");
}

/// A parser that takes `cost` to parse anything, spent on the CPU (`spin`) or waiting,
/// as a thread does while other work has the cores.
struct Slow {
    cost: std::time::Duration,
    spin: bool,
}

impl fuzz::Target for Slow {
    type Input = u64;
    type Accepted = ();
    fn name(&self) -> &'static str {
        "slow"
    }
    fn generate(&self, g: &mut fuzz::Gen) -> u64 {
        rand::RngCore::next_u64(g)
    }
    fn show(&self, input: &u64) -> String {
        input.to_string()
    }
    fn parse(&self, input: &u64) -> Option<()> {
        if self.spin {
            let from = fuzz::thread_cpu().expect("a CPU clock");
            let mut x = *input;
            while fuzz::thread_cpu().expect("a CPU clock") - from < self.cost {
                x = std::hint::black_box(x.wrapping_mul(6364136223846793005).wrapping_add(1));
            }
        } else {
            std::thread::sleep(self.cost);
        }
        Some(())
    }
    fn next(&self, _: (), _: &mut fuzz::Clock) -> Result<(), String> {
        Ok(())
    }
}

#[test]
#[cfg(unix)]
fn cpu_timing_fails_a_parser_slow_on_its_own_and_not_one_kept_waiting() {
    let _alone = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    use fuzz::Timing::{Cpu, Wall};
    let limit = std::time::Duration::from_millis(20);
    let cost = std::time::Duration::from_millis(60);
    let failed = |spin, timing| {
        let t = fuzz::run_within(&Slow { cost, spin }, 1, 1, timing, limit);
        assert_eq!(t.inputs, 1);
        !t.failures.is_empty()
    };
    assert!(
        failed(true, Cpu),
        "60 ms on the CPU is over a 20 ms CPU limit"
    );
    assert!(failed(true, Wall), "and over a 20 ms wall-clock limit");
    assert!(
        !failed(false, Cpu),
        "60 ms of waiting costs no CPU time: a busy machine does not fail the suite"
    );
    assert!(failed(false, Wall), "but it is 60 ms that a person waits");
}
