//! Errors quote untrusted input bounded and escaped (src/quote.rs): at most about 80
//! characters of any value, control characters as `\u{..}`, so a 2 MB field gives a
//! short line and an ESC sequence never reaches a terminal or the page raw. Checked
//! for every format's errors (links, parameters, chromosomes, starts, run files, the
//! configuration's JSON) and the command line's, and a link's problems are capped.
#![cfg(not(target_arch = "wasm32"))]

use assert_cmd::Command;
use predator_cga::formats::{parse_start, parse_starts, Link, Params, RunFile};
use predator_cga::{Chromosome, Config, Model};

const ESC: &str = "\u{1b}[31m";

/// A message is short, one line, and holds no control character.
#[track_caller]
fn bounded(message: &str, at_most: usize) {
    assert!(
        message.chars().count() <= at_most,
        "{} characters: {}…",
        message.chars().count(),
        message.chars().take(300).collect::<String>()
    );
    assert!(
        !message.chars().any(char::is_control),
        "a control character in {message:?}"
    );
}

fn big(c: char) -> String {
    std::iter::repeat_n(c, 2_000_000).collect()
}

#[test]
fn parameters_quote_their_values_bounded_and_escaped() {
    let mut p = Params::paper();
    for (name, value) in [
        ("population", big('9')),
        ("population", big('x')),
        ("mutation_rate", big('x')),
        ("mutation_rate", format!("1/{}", big('x'))),
        ("fitness", big('x')),
        ("seed", big('x')),
        ("population", format!("{ESC}3")),
        ("fitness", format!("{ESC}paper\nerror: forged")),
    ] {
        let e = p.set(name, &value).unwrap_err().to_string();
        bounded(&e, 300);
    }
    let e = p.set(&big('n'), "3").unwrap_err().to_string();
    bounded(&e, 200);
    let e = p
        .set_movement_tables(&format!("{{\"{}\": 1}}", big('k')))
        .unwrap_err();
    bounded(&e.to_string(), 300);
    let e = Config::from_json(&format!("{{\"fitness\": \"{}\"}}", big('f'))).unwrap_err();
    bounded(&e.to_string(), 300);
    let e = Config::from_json(&format!("{{\"{ESC}\": 1}}")).unwrap_err();
    bounded(&e.to_string(), 300);
}

#[test]
fn chromosomes_and_starts_quote_their_text() {
    let e = Chromosome::parse(&format!("{ESC}{}", "0".repeat(60))).unwrap_err();
    bounded(&e.to_string(), 200);
    let model = Model::new(&Config::default());
    let e = parse_start(&model, &format!("{},1,1,1,1,1", big('x'))).unwrap_err();
    bounded(&e.to_string(), 200);
    let e = parse_start(&model, &format!("{ESC},1,1,1,1,1")).unwrap_err();
    bounded(&e.to_string(), 200);
    let e = parse_starts(&model, &big('h'), "f.csv").unwrap_err();
    bounded(&e.to_string(), 300);
    let e = parse_starts(
        &model,
        "px,py,ph,qx,qy,qh\n1,2,3\n",
        &format!("{ESC}{}", big('p')),
    )
    .unwrap_err();
    bounded(&e.to_string(), 400);
}

#[test]
fn run_files_quote_what_they_hold() {
    let head = r#"{"format": "predator-cga run", "version": 2"#;
    for text in [
        format!(
            r#"{{"format": "predator-cga run", "version": "{}"}}"#,
            big('v')
        ),
        format!(r#"{head}, "{}": 1}}"#, big('k')),
        format!(r#"{head}, "{ESC}": 1}}"#),
        format!(r#"{head}, "config": {{"fitness": "{}"}}}}"#, big('f')),
        format!("{{\"{}", big('j')),
        format!(
            r#"{{"format": "predator-cga run", "version": 2, "config": {{}}, "seed": 1, "fingerprint": "{}", "complete": false, "trials": []}}"#,
            big('h')
        ),
    ] {
        let e = RunFile::parse(&text).unwrap_err().to_string();
        bounded(&e, 400);
    }
}

#[test]
fn links_quote_bounded_and_cap_their_problems() {
    // %1B decodes to ESC; 3,999 pieces without a value; a value of 7,000 characters.
    for link in [
        format!("#population=%1B%5B31m{}", "9".repeat(7_000)),
        format!("#%1B%5B31m{}=1", "k".repeat(7_000)),
        "x&".repeat(3_999),
        format!("#v={}", "%0A".repeat(2_000)),
        format!("#c={}", "%E2%80%AE".repeat(800)),
        format!("#start={}", "x".repeat(7_000)),
    ] {
        let e = Link::parse(&link).unwrap_err();
        bounded(&e.to_string(), 2_500);
        assert!(e.problems().len() <= 11, "{} listed", e.problems().len());
    }
    let e = Link::parse(&"x=1&".repeat(1_999)).unwrap_err();
    assert_eq!(e.count(), 1_999);
    let text = e.to_string();
    assert!(text.ends_with("; and 1989 more problems"), "{text}");
}

fn cga() -> Command {
    Command::cargo_bin("cga").expect("the cga binary is built")
}

/// The CLI's error line for `args`.
fn cli_error(args: &[&str]) -> String {
    let out = cga().args(args).assert().failure().get_output().clone();
    String::from_utf8_lossy(&out.stderr).into_owned()
}

#[test]
fn the_command_line_quotes_bounded_and_escaped() {
    // An argument may be up to 128 KiB on Linux.
    let long = "9".repeat(100_000);
    let set = format!("population={long}");
    let esc = format!("{ESC}population=3");
    let link = format!("#{}", "x&".repeat(3_999));
    let seed = format!("{ESC}{long}");
    for args in [
        vec!["link", "--set", &set],
        vec!["link", "--set", &esc],
        vec!["link", "--set", &long],
        vec!["experiment", "--out", "o", "--link", &link],
        vec!["link", "--seed", &seed],
        vec!["link", "--chromosome", &seed],
        vec!["link", "--chromosome", &"0".repeat(64), "--start", &seed],
        vec!["replay", "--chromosome", &"0".repeat(64), "--start", &seed],
        vec![&esc],
    ] {
        let what: Vec<String> = args.iter().map(|a| predator_cga::quote::shown(a)).collect();
        let e = cli_error(&args);
        assert_eq!(
            e.lines().count(),
            1,
            "{what:?}: {}",
            predator_cga::quote::shown(&e)
        );
        let line = e.trim_end();
        bounded(line, 2_200);
        assert!(line.starts_with("error: "), "{what:?}");
        assert!(!line.contains(&long[..200]), "{what:?}: the value is cut");
    }
    let e = cli_error(&["link", "--set", &esc]);
    assert!(e.contains("\\u{1b}[31mpopulation"), "{e}");
}
