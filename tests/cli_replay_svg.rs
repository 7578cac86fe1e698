//! `cga replay … --svg FILE` draws the arena at the episode's end as the page does: the
//! file is the core's scene of the last frame as SVG, byte for byte, holding both robots
//! and both paths; the trace still goes to standard output; a file that cannot be
//! written ends with one `error: …` line naming it.
#![cfg(not(target_arch = "wasm32"))]

use predator_cga::scene::arena::{scene, Options};
use predator_cga::scene::svg::to_svg;
use predator_cga::world::episode::replay::Recording;
use predator_cga::world::episode::PreyController;
use predator_cga::{Chromosome, Config, Model, Start};

mod common;
use common::cli::{cga, fails_with};
use common::FIGURE_4;

const START: &str = "50,50,45,250,250,0";

#[test]
fn replay_writes_the_arena_as_the_page_draws_it() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("arena.svg");
    let out = cga()
        .args([
            "replay",
            "--chromosome",
            FIGURE_4,
            "--start",
            START,
            "--svg",
        ])
        .arg(&path)
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let trace = String::from_utf8(out).unwrap();
    assert!(
        trace.starts_with("t,px,py"),
        "the trace is printed as before"
    );
    let svg = std::fs::read_to_string(&path).unwrap();
    let model = Model::new(&Config::default());
    let c: Chromosome = FIGURE_4.parse().unwrap();
    let start = Start::from_degrees([50.0, 50.0, 45.0, 250.0, 250.0, 0.0]);
    let rec = Recording::new(&model, &c, PreyController::Rule, &start);
    let last = rec.frames() - 1;
    assert_eq!(svg, to_svg(&scene(&model, &rec, last, &Options::default())));
    assert_eq!(
        trace.lines().count() as u32,
        rec.frames(),
        "a line per step and a header"
    );
    for part in ["body predator", "body prey", "trail predator", "trail prey"] {
        assert!(
            svg.contains(&format!("class=\"{part}\"")),
            "the picture has the {part}"
        );
    }
    assert!(svg.contains(&format!("step {} of 100", rec.steps.len())));
}

#[test]
fn an_unwritable_svg_file_is_named() {
    let code = fails_with(
        &[
            "replay",
            "--chromosome",
            FIGURE_4,
            "--start",
            START,
            "--svg",
            "/nonexistent-dir/arena.svg",
        ],
        "cannot write /nonexistent-dir/arena.svg",
    );
    assert_ne!(code, Some(0));
}
