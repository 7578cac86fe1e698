//! `cga`: the native command line (experiment, evaluate, replay); see `cga/cli.rs`.
//!
//! It is native only (clap, indicatif, files, threads). On wasm32 this binary is an
//! empty stub, so that `cargo test --target wasm32-unknown-unknown` can build every
//! target of the package.

#[cfg(not(target_arch = "wasm32"))]
#[path = "cga/cli.rs"]
mod cli;

#[cfg(not(target_arch = "wasm32"))]
fn main() {
    cli::main()
}

#[cfg(target_arch = "wasm32")]
fn main() {}
