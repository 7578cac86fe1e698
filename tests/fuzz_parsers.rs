//! Every parser of untrusted input on 2,000 generated inputs each (`FUZZ_CASES` to
//! change it), so the normal test suite runs the fuzzing harness that `npm run fuzz`
//! runs at a million (tests/fuzz/mod.rs): no panic, no input slow to parse, and no
//! accepted input that its next step (plotting, resuming, applying) cannot handle.
#![cfg(not(target_arch = "wasm32"))]

mod fuzz;

#[test]
fn every_parser_survives_generated_inputs() {
    let cases = fuzz::cases_from_env(2_000);
    let tallies = fuzz::run_all(cases, fuzz::seed_from_env(), 2);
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
