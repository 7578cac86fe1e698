//! The wasm build's profile (docs/model.md section 6, "WebAssembly against native: the
//! build's flags"): `scripts/build-wasm.sh` builds the page's wasm with the `wasm-release`
//! profile, the release profile at opt-level "s", which V8 runs in about 9% fewer
//! instructions than opt-level 3 (`scripts/wasm-instructions.sh`). A timing cannot be a
//! test, so this checks that the build still asks for it.
#![cfg(not(target_arch = "wasm32"))]

/// The lines of `[name]` in a TOML file, up to the next table.
fn table<'a>(toml: &'a str, name: &str) -> Vec<&'a str> {
    let header = format!("[{name}]");
    toml.lines()
        .skip_while(|l| l.trim() != header)
        .skip(1)
        .take_while(|l| !l.trim_start().starts_with('['))
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
        .collect()
}

#[test]
fn the_wasm_release_profile_is_release_at_opt_level_s() {
    let lines = table(include_str!("../Cargo.toml"), "profile.wasm-release");
    assert!(lines.contains(&"inherits = \"release\""), "{lines:?}");
    assert!(lines.contains(&"opt-level = \"s\""), "{lines:?}");
    // Natively the release profile stays at opt-level 3.
    let release = table(include_str!("../Cargo.toml"), "profile.release");
    assert!(release.contains(&"opt-level = 3"), "{release:?}");
}

#[test]
fn build_wasm_builds_and_binds_the_wasm_release_profile() {
    let script = include_str!("../scripts/build-wasm.sh");
    let commands: Vec<&str> = script
        .lines()
        .map(str::trim)
        .filter(|l| !l.starts_with('#'))
        .collect();
    assert!(
        commands.iter().any(|l| l.starts_with("cargo build")
            && l.contains("--profile wasm-release")
            && l.contains("--target wasm32-unknown-unknown")),
        "{commands:?}"
    );
    assert!(
        commands.iter().any(|l| l.starts_with("wasm-bindgen")
            && l.contains("wasm32-unknown-unknown/wasm-release/predator_cga.wasm")),
        "{commands:?}"
    );
}
