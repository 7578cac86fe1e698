//! One generation of the benchmark of `benches/coevolution.rs`, for counting its
//! instructions, which the load of a shared machine does not move:
//!
//!     cargo build --release --example coevolution_generation
//!     valgrind --tool=callgrind --toggle-collect='*one_generation*' \
//!         target/release/examples/coevolution_generation coevolution 51
//!
//! The trial of seed 1 (`predator`: the paper's; `coevolution`: both populations) is
//! stepped to the start of the generation given, on one core, then one generation is
//! run in `one_generation`, the only function the count above collects.
//! `CGA_CPU=baseline` (or `x86-64-v3`) sets the highest copy of the loop allowed
//! (`cga::cpu`).

use predator_cga::cga::coevolution::Setup;
use predator_cga::cga::cpu::{self, Choice};
use predator_cga::{Config, Trial};
use std::hint::black_box;

#[inline(never)]
fn one_generation(trial: &mut Trial) {
    trial.step_generation();
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let (setup, generation) = match (args.get(1).map(String::as_str), args.get(2)) {
        (Some("predator"), Some(g)) => (Setup::default(), g),
        (Some("coevolution"), Some(g)) => (Setup::Coevolution, g),
        _ => {
            eprintln!("usage: coevolution_generation predator|coevolution GENERATION");
            std::process::exit(2);
        }
    };
    let Ok(generation) = generation.parse::<u32>() else {
        eprintln!("coevolution_generation: '{generation}' is not a generation");
        std::process::exit(2);
    };
    #[cfg(all(feature = "parallel", not(target_arch = "wasm32")))]
    rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build_global()
        .expect("the global pool is built once, before any evaluation");
    let choice = std::env::var("CGA_CPU").map_or(Ok(Choice::Auto), |v| v.parse());
    cpu::choose(choice.unwrap_or_else(|e| panic!("CGA_CPU {e}")));
    let mut trial = Trial::with_setup(Config::default(), 1, setup).expect("valid");
    while trial.generation() < generation {
        trial.step_generation();
    }
    // As the benchmark does: from the saved state, with fresh evaluators.
    let mut trial = Trial::from_state(trial.state().clone()).expect("a saved trial");
    one_generation(&mut trial);
    black_box(&trial);
}
