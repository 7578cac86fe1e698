//! The fuzzing harness: every parser of untrusted input, run natively on generated
//! inputs, each followed by the step that would come next in the page or the CLI.
//!
//! Shared by `examples/fuzz.rs` (`npm run fuzz`: a million inputs per parser, release
//! build) and `tests/fuzz_parsers.rs` (2,000 per parser in the normal test suite).
//! Inputs are drawn from one seeded generator (`FUZZ_SEED`), so a run repeats exactly:
//! structured mutations of valid inputs (numbers swapped for huge, tiny, negative,
//! non-finite or malformed ones, unicode, control characters, percent escapes,
//! repeated keys and pieces, texts of 8,000 characters and more, states that
//! contradict themselves, forged digests) and plain random bytes.
//!
//! | parser | input | the next step, for an accepted input |
//! |---|---|---|
//! | `link` | a share link | start its run and evaluate one individual; or evaluate its predator on the fixed positions and trace its start; the link written back reads back the same |
//! | `chromosome` | 64 octal digits | its text reads back the same; one episode |
//! | `set` | `--set NAME=VALUE` (then validated, as `cga` does) | start the run and evaluate one individual; the value read back sets the same |
//! | `run_file` | an exported run | plot Figure 5 (SVG), its CSV, and its text reads back the same |
//! | `run_bytes` | a run as the worker that read its file hands it to the page (`formats::run_binary`), in chunks of any size | its file opens as the same run, and its bytes written again give it again |
//! | `bands_bytes` | a sweep's bands as the worker that read their file hands them to the page (`sweep::bands_binary`, through `opened::Builder`), in chunks of any size | their file opens as the same bands, their bytes written again give them again, and they draw as Figure 5 |
//! | `saved_run` | an `ExperimentState` | restore, plot, resume until one generation completes, one individual a call as the page does, and save again |
//! | `saved_parts` | a run saved in parts as the page's store keeps it (header, records parts, trial in progress; `saved_parts.rs`), a part changed, dropped, repeated, moved or from another store | restore, resume until one generation completes, plot, save what is new, and the store with it appended restores to the same run |
//! | `starts` | a starts file, and one `--start` | evaluate a predator from them |
//! | `worker_reply` | results for a batch of a small live experiment | applied or refused; refused changes nothing; then plot and the next batch |
//! | `worker_wire` | a batch's arrays as a Web Worker gets them (role, opponent, chromosomes, starts), and results' numbers as the page gets them back | evaluated: one result per chromosome, whose numbers read back as they were; results read back write the same numbers |
//!
//! A case fails on a panic, when parsing takes more than the time limit (100 ms in a
//! release build), when one call of its next step does, or when the next step finds
//! the accepted input inconsistent (a property above that does not hold).
//!
//! Time is measured in one of two ways ([`Timing`]): `npm run fuzz` times what a person
//! would wait (wall-clock time, the 100 ms); the normal test suite times the
//! CPU time the process spends, which other work on a shared machine does not inflate,
//! so a busy machine cannot fail it while a parser slow on its own still does.

#![allow(dead_code)]

mod bands_bytes;
mod framed_bytes;
mod saved_parts;

use plotters::prelude::*;
use predator_cga::cga::batch::{BatchEvaluator, BatchKey};
use predator_cga::cga::chromosome::Chromosome;
use predator_cga::cga::coevolution::Setup;
use predator_cga::cga::evaluation::{evaluate, Evaluation};
use predator_cga::cga::experiment::{run_fingerprint, ExperimentState};
use predator_cga::cga::random::trial_rng;
use predator_cga::cga::side::Role;
use predator_cga::figure5::{draw, Figure5Data};
use predator_cga::formats::batch::{
    decode_results, encode_results, side_of, WireBatch, WorkerEvaluator,
};
use predator_cga::formats::records_digest::records_digest;
use predator_cga::formats::run_binary;
use predator_cga::formats::{
    parse_start, parse_starts, predator_link, run_link, Link, Params, RunFile, StartChoice,
};
use predator_cga::quote::shown;
use predator_cga::world::episode::{run_episode, trace_episode};
use predator_cga::{Config, Experiment, Model, Start};
use rand::RngCore;
use rand_pcg::Pcg64Mcg;
use serde_json::Value;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::time::{Duration, Instant};

/// The generator of inputs.
pub type Gen = Pcg64Mcg;

fn below(g: &mut Gen, n: usize) -> usize {
    (g.next_u64() % n.max(1) as u64) as usize
}

fn chance(g: &mut Gen, percent: u64) -> bool {
    g.next_u64() % 100 < percent
}

fn pick<'a, T>(g: &mut Gen, items: &'a [T]) -> &'a T {
    &items[below(g, items.len())]
}

/// Numbers as text that break parsers: past f64 and u64, non-finite spellings, -0,
/// subnormals, signs, hex, fractions by zero, hundreds of digits.
const NUMBERS: &[&str] = &[
    "0",
    "-0",
    "1",
    "-1",
    "2",
    "3",
    "7",
    "8",
    "9",
    "10",
    "100",
    "255",
    "256",
    "1000",
    "10000",
    "10001",
    "100000",
    "1000000",
    "4294967295",
    "4294967296",
    "9007199254740993",
    "18446744073709551615",
    "18446744073709551616",
    "340282366920938463463374607431768211455",
    "170141183460469231731687303715884105728",
    "0.5",
    "-0.5",
    "1e-7",
    "5e-324",
    "1e-320",
    "2.2250738585072014e-308",
    "1e308",
    "1.75e308",
    "1.7976931348623157e308",
    "1e309",
    "-1e309",
    "-1e300",
    "NaN",
    "nan",
    "inf",
    "-inf",
    "infinity",
    "Infinity",
    "+5",
    " 5 ",
    "5 ",
    "0x10",
    "1_000",
    "1,5",
    "1/300",
    "1/0",
    "0/0",
    "-1/0",
    "1/3",
    "3/1",
    "1e3",
    "1E3",
    ".5",
    "5.",
    "1..2",
    "--1",
    "+-1",
    "424.2640687119285",
    "405",
    "405.0000001",
    "1230",
    "2545.6",
    "2546",
    "6",
    "50",
    "150",
    "180",
    "-180",
    "181",
    "288",
    "300",
    "1000000000000",
];

/// Text that breaks messages and decoders: unicode, controls, bidi overrides, escapes.
const STRINGS: &[&str] = &[
    "",
    " ",
    "é",
    "北京",
    "🦀",
    "\u{0}",
    "\u{1b}[31m",
    "\u{1b}]0;title\u{7}",
    "\n",
    "\r\n",
    "\t",
    "\u{202e}",
    "\u{2028}",
    "\u{feff}",
    "\u{fffd}",
    "'",
    "\"",
    "\\",
    "&",
    "=",
    "#",
    "?",
    "+",
    "%",
    "%2",
    "%ZZ",
    "%00",
    "%FF",
    "%E2%80%AE",
    "%1B",
    "%26",
    "%3D",
    "%25",
    "%2B",
    "%C3%A9",
    "%F0%9F%A6%80",
    "%ED%A0%80",
    ",",
    ";",
    "/",
    ":",
    "{",
    "}",
    "[",
    "]",
    "null",
    "true",
    "random",
    "paper",
    "literal",
    "Done",
    "Fixed",
    "Selection",
    "main",
    "c",
    "start",
    "seed",
    "v",
    "population",
    "steps",
    "fixed_positions",
    "predator_moves.0.forward",
    "prey_moves.7.turn",
    "predator_moves",
    "predator_moves.8.forward",
    "__proto__",
];

/// An interesting number, sometimes a random one.
fn number(g: &mut Gen) -> String {
    match below(g, 6) {
        0 => (g.next_u64() % 1000).to_string(),
        1 => format!("{}", f64::from_bits(g.next_u64())),
        2 => "9".repeat(1 + below(g, 400)),
        _ => pick(g, NUMBERS).to_string(),
    }
}

fn string(g: &mut Gen) -> String {
    pick(g, STRINGS).to_string()
}

/// Random bytes as text (lossy UTF-8), sometimes long.
fn random_text(g: &mut Gen) -> String {
    let len = if chance(g, 5) {
        8_000 + below(g, 4_000)
    } else {
        below(g, 200)
    };
    let bytes: Vec<u8> = (0..len)
        .map(|_| {
            if chance(g, 70) {
                0x20 + (g.next_u64() % 95) as u8
            } else {
                g.next_u64() as u8
            }
        })
        .collect();
    String::from_utf8_lossy(&bytes).into_owned()
}

fn char_boundary(s: &str, mut i: usize) -> usize {
    i = i.min(s.len());
    while !s.is_char_boundary(i) {
        i -= 1;
    }
    i
}

/// The byte ranges of `s`'s maximal runs of number characters.
fn number_tokens(s: &str) -> Vec<(usize, usize)> {
    let b = s.as_bytes();
    let is = |c: u8| c.is_ascii_digit() || matches!(c, b'.' | b'-' | b'e' | b'E' | b'+');
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        if b[i].is_ascii_digit() {
            let mut j = i;
            while j < b.len() && is(b[j]) {
                j += 1;
            }
            out.push((i, j));
            i = j;
        } else {
            i += 1;
        }
    }
    out
}

/// The pieces of `s` between separators (for duplicating and swapping).
fn pieces(s: &str) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut start = 0;
    for (i, c) in s.char_indices() {
        if matches!(c, '&' | '\n' | ',' | ' ') {
            out.push((start, i));
            start = i + c.len_utf8();
        }
    }
    out.push((start, s.len()));
    out
}

/// One to four structured mutations of `text`, or random bytes instead.
pub fn mutate_text(g: &mut Gen, text: &str) -> String {
    if chance(g, 8) {
        return random_text(g);
    }
    let mut s = text.to_string();
    for _ in 0..1 + below(g, 4) {
        match below(g, 10) {
            0..=2 => {
                let tokens = number_tokens(&s);
                if let Some(&(a, b)) = tokens.get(below(g, tokens.len())) {
                    s.replace_range(a..b, &number(g));
                }
            }
            3 => {
                let at = char_boundary(&s, below(g, s.len() + 1));
                s.insert_str(at, &string(g));
            }
            4 => {
                // Repeat a piece: repeated keys, extra values.
                let p = pieces(&s);
                let (a, b) = p[below(g, p.len())];
                let piece = s[a..b].to_string();
                let sep = pick(g, &["&", "\n", ",", ""]).to_string();
                for _ in 0..1 + below(g, 3) {
                    s.push_str(&sep);
                    s.push_str(&piece);
                }
            }
            5 => {
                // 8,000 characters and more.
                let p = pieces(&s);
                let (a, b) = p[below(g, p.len())];
                let piece = if b > a {
                    s[a..b].to_string()
                } else {
                    "x".into()
                };
                let sep = pick(g, &["&", "\n", ",", ""]).to_string();
                let target = 7_990 + below(g, 4_000);
                while s.len() < target {
                    s.push_str(&sep);
                    s.push_str(&piece);
                }
            }
            6 => {
                let a = char_boundary(&s, below(g, s.len() + 1));
                let b = char_boundary(&s, a + below(g, 20));
                s.replace_range(a..b, "");
            }
            7 => {
                let at = char_boundary(&s, below(g, s.len() + 1));
                s.truncate(at);
            }
            8 => {
                let at = char_boundary(&s, below(g, s.len() + 1));
                let c = char::from_u32((g.next_u64() % 0x11_0000) as u32).unwrap_or('\u{fffd}');
                s.insert(at, c);
            }
            _ => {
                let p = pieces(&s);
                if p.len() >= 2 {
                    let (i, j) = (below(g, p.len()), below(g, p.len()));
                    let (x, y) = (p[i.min(j)], p[i.max(j)]);
                    if x.1 <= y.0 {
                        let (a, b) = (s[x.0..x.1].to_string(), s[y.0..y.1].to_string());
                        s.replace_range(y.0..y.1, &a);
                        s.replace_range(x.0..x.1, &b);
                    }
                }
            }
        }
    }
    s
}

/// Every path to a node of `v`, as JSON pointers.
fn paths(v: &Value, at: String, out: &mut Vec<String>) {
    out.push(at.clone());
    match v {
        Value::Object(m) => {
            for (k, child) in m {
                paths(child, format!("{at}/{k}"), out);
            }
        }
        Value::Array(items) => {
            for (i, child) in items.iter().enumerate() {
                paths(child, format!("{at}/{i}"), out);
            }
        }
        _ => {}
    }
}

fn json_number(g: &mut Gen, old: Option<f64>) -> Value {
    let old = old.unwrap_or(1.0);
    let v: f64 = match below(g, 12) {
        0 => 1.75e308,
        1 => -1e300,
        2 => -0.0,
        3 => f64::MAX,
        4 => 5e-324,
        5 => old + 1.0,
        6 => old - 1.0,
        7 => old * 1000.0,
        8 => -old,
        9 => (g.next_u64() % 100_000) as f64,
        10 => {
            return Value::from(*pick(
                g,
                &[u64::MAX, 0, 1, 4_294_967_296, 9_007_199_254_740_993],
            ))
        }
        _ => old * 0.5,
    };
    serde_json::Number::from_f64(v).map_or(Value::Null, Value::Number)
}

fn json_string(g: &mut Gen) -> Value {
    let two_127 = (1u128 << 127).to_string();
    let s = match below(g, 8) {
        0 => "0".to_string(),
        1 => two_127,
        2 => (u128::from(g.next_u64()) << 64 | u128::from(g.next_u64())).to_string(),
        3 => "x".repeat(8_000 + below(g, 2_000)),
        4 => format!("{}9", "1".repeat(63)),
        _ => string(g),
    };
    Value::from(s)
}

/// A JSON tree to mutate, with the paths to its nodes (found once: a mutation that
/// removes a node just makes a later one miss).
pub struct Tree {
    pub value: Value,
    pub paths: Vec<String>,
}

impl Tree {
    pub fn new(value: Value) -> Tree {
        let mut paths_found = Vec::new();
        paths(&value, String::new(), &mut paths_found);
        Tree {
            value,
            paths: paths_found,
        }
    }
}

/// One to three mutations of a JSON tree (`all` the paths to its nodes): a node's value
/// changed, removed, duplicated, retyped; an unknown key added; state fields set to
/// contradict each other.
pub fn mutate_json(g: &mut Gen, v: &mut Value, all: &[String]) {
    for _ in 0..1 + below(g, 3) {
        let path = &all[below(g, all.len())];
        let Some(node) = v.pointer_mut(path) else {
            continue;
        };
        match below(g, 10) {
            0..=3 => {
                *node = match node {
                    Value::Number(n) => json_number(g, n.as_f64()),
                    Value::String(_) => json_string(g),
                    Value::Bool(b) => Value::Bool(!*b),
                    _ => json_number(g, None),
                }
            }
            4 => *node = Value::Null,
            5 => {
                *node = match below(g, 4) {
                    0 => json_string(g),
                    1 => Value::Array(vec![]),
                    2 => serde_json::json!({}),
                    _ => json_number(g, None),
                }
            }
            6 => match node {
                Value::Array(items) if !items.is_empty() => {
                    let i = below(g, items.len());
                    if chance(g, 50) {
                        items.remove(i);
                    } else {
                        let copy = items[i].clone();
                        items.insert(i, copy);
                    }
                }
                Value::Object(m) if !m.is_empty() => {
                    let keys: Vec<String> = m.keys().cloned().collect();
                    m.remove(pick(g, &keys));
                }
                _ => {}
            },
            7 => {
                if let Value::Object(m) = node {
                    m.insert(string(g), json_number(g, None));
                }
            }
            _ => {
                // A state field that contradicts the rest.
                let field = *pick(
                    g,
                    &[
                        "/current/phase",
                        "/current/generation",
                        "/current/cursor",
                        "/current/rng",
                        "/current/seed",
                        "/complete",
                        "/trials/0/complete",
                        "/seed",
                    ],
                );
                if let Some(n) = v.pointer_mut(field) {
                    *n = match n {
                        Value::String(_) => Value::from(*pick(
                            g,
                            &["Done", "Fixed", "Selection", "0", "2", "3", "12345"],
                        )),
                        Value::Number(x) => Value::from(
                            (x.as_u64().unwrap_or(0) as i64 + below(g, 5) as i64 - 2).max(0),
                        ),
                        Value::Bool(b) => Value::Bool(!*b),
                        _ => Value::Null,
                    };
                }
            }
        }
    }
}

/// How long one call may take: 100 ms in a release build, 20 times that in a debug
/// build (the normal test suite), where everything is slower.
pub fn time_limit() -> Duration {
    if cfg!(debug_assertions) {
        Duration::from_millis(2_000)
    } else {
        Duration::from_millis(100)
    }
}

/// What the time limit is measured in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Timing {
    /// Wall-clock time: how long a person waits (`npm run fuzz`). On a shared machine
    /// it includes the time the thread waited for a core, hence the retries in [`run`].
    Wall,
    /// The CPU time the whole process spends during the call (the normal test suite):
    /// what the parser costs, whatever else the machine runs. Every thread counts, so
    /// work handed to the evaluation's thread pool is not missed; so does the other
    /// harness thread's work in the meantime, which at most multiplies a call's own
    /// cost by the harness's threads. Wall-clock time where the platform has no such
    /// clock.
    Cpu,
}

/// A moment, as [`Timing`] measures it.
#[derive(Clone, Copy)]
pub struct Mark {
    wall: Instant,
    cpu: Option<Duration>,
}

impl Mark {
    pub fn now(timing: Timing) -> Mark {
        Mark {
            wall: Instant::now(),
            cpu: if timing == Timing::Cpu {
                process_cpu()
            } else {
                None
            },
        }
    }

    /// The wall-clock time since this mark.
    pub fn wall(&self) -> Duration {
        self.wall.elapsed()
    }

    /// The time since this mark: CPU time if it was taken with it, else wall-clock.
    pub fn elapsed(&self) -> Duration {
        match (self.cpu, process_cpu().filter(|_| self.cpu.is_some())) {
            (Some(then), Some(now)) => now.saturating_sub(then),
            _ => self.wall.elapsed(),
        }
    }
}

/// The CPU time this process has used so far, all its threads together.
pub fn process_cpu() -> Option<Duration> {
    #[cfg(unix)]
    return cpu_clock(libc::CLOCK_PROCESS_CPUTIME_ID);
    #[cfg(not(unix))]
    return None;
}

/// The CPU time the calling thread has used so far.
pub fn thread_cpu() -> Option<Duration> {
    #[cfg(unix)]
    return cpu_clock(libc::CLOCK_THREAD_CPUTIME_ID);
    #[cfg(not(unix))]
    return None;
}

#[cfg(unix)]
fn cpu_clock(clock: libc::clockid_t) -> Option<Duration> {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: clock_gettime only writes the one timespec it is given a pointer to,
    // which lives on this stack frame for the whole call.
    let ok = unsafe { libc::clock_gettime(clock, &mut ts) } == 0;
    let secs = u64::try_from(ts.tv_sec).ok()?;
    let nanos = u32::try_from(ts.tv_nsec).ok()?;
    ok.then(|| Duration::new(secs, nanos))
}

/// What went wrong with one input.
#[derive(Debug)]
pub struct Failure {
    pub parser: &'static str,
    pub what: String,
    pub input: String,
}

/// One parser's tally.
#[derive(Debug, Default)]
pub struct Tally {
    pub inputs: u64,
    pub accepted: u64,
    pub panics: u64,
    /// The slowest parse or next-step call, as [`Tally::timing`] measures.
    pub slowest: Duration,
    pub timing: Option<Timing>,
    pub failures: Vec<Failure>,
    /// The parser's whole run, input generation included.
    pub elapsed: Duration,
    /// Of which making inputs, parsing them and their next steps (`FUZZ_VERBOSE`).
    pub phases: [Duration; 3],
}

impl Tally {
    /// The line the harness prints for `name`.
    pub fn line(&self, name: &str) -> String {
        let verbose = if std::env::var_os("FUZZ_VERBOSE").is_some() {
            let [g, p, n] = self.phases.map(|d| d.as_secs_f64());
            format!(" [making {g:.1} s, parsing {p:.1} s, next steps {n:.1} s]")
        } else {
            String::new()
        };
        let line = format!(
            "{name}: {} inputs, {} panics, slowest {:.1} ms{} ({} accepted, {:.1} s)",
            self.inputs,
            self.panics,
            self.slowest.as_secs_f64() * 1e3,
            if self.timing == Some(Timing::Cpu) {
                " of CPU time"
            } else {
                ""
            },
            self.accepted,
            self.elapsed.as_secs_f64()
        );
        line + &verbose
    }
}

fn panic_text(p: Box<dyn std::any::Any + Send>) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "a panic".into())
}

/// A parser under test: how to make an input, parse it, and go on with what it gives.
pub trait Target: Sync {
    type Input;
    type Accepted;
    fn name(&self) -> &'static str;
    fn generate(&self, g: &mut Gen) -> Self::Input;
    /// The input as a failure report shows it.
    fn show(&self, input: &Self::Input) -> String;
    /// Parses `input`: Some when it is accepted.
    fn parse(&self, input: &Self::Input) -> Option<Self::Accepted>;
    /// The next step for an accepted input: Err when it finds the input inconsistent.
    /// `clock` times each call the page or the CLI would make, one at a time.
    fn next(&self, accepted: Self::Accepted, clock: &mut Clock) -> Result<(), String>;
}

/// Times the calls of a next step (as `timing` says); the slowest one counts.
pub struct Clock {
    timing: Timing,
    slowest: Duration,
}

impl Clock {
    pub fn new(timing: Timing) -> Clock {
        Clock {
            timing,
            slowest: Duration::ZERO,
        }
    }

    pub fn time<T>(&mut self, f: impl FnOnce() -> T) -> T {
        let t = Mark::now(self.timing);
        let out = f();
        self.slowest = self.slowest.max(t.elapsed());
        out
    }
}

/// What each harness thread is running, for the watchdog: the parser, the case and
/// when it began.
static RUNNING: std::sync::Mutex<Vec<(&'static str, u64, Instant)>> =
    std::sync::Mutex::new(Vec::new());

/// A case that runs this long has hung: the watchdog ends the process, since a call
/// that never returns cannot be timed.
const HUNG: Duration = Duration::from_secs(20);

/// Watches the harness threads (see [`RUNNING`]) until `stop`; on a hung case, names
/// it and exits with 1. `FUZZ_PRINT=parser:case` then prints its input.
fn watchdog(stop: &std::sync::atomic::AtomicBool, seed: u64) {
    while !stop.load(std::sync::atomic::Ordering::Relaxed) {
        std::thread::sleep(Duration::from_millis(200));
        let running = RUNNING.lock().map(|r| r.clone()).unwrap_or_default();
        for (parser, case, since) in running {
            if !parser.is_empty() && since.elapsed() > HUNG {
                println!(
                    "FAILED {parser}: case {case} has run for over {} s without returning \
                     (FUZZ_SEED={seed} FUZZ_PRINT={parser}:{case} prints its input)",
                    HUNG.as_secs()
                );
                std::process::exit(1);
            }
        }
    }
}

/// Notes that this thread now runs `case` of `parser`.
fn running(slot: usize, parser: &'static str, case: u64) {
    if let Ok(mut r) = RUNNING.lock() {
        if r.len() <= slot {
            r.resize(slot + 1, ("", 0, Instant::now()));
        }
        r[slot] = (parser, case, Instant::now());
    }
}

/// The `FUZZ_PRINT=parser:case` to print, if any.
fn to_print() -> Option<(String, u64)> {
    let v = std::env::var("FUZZ_PRINT").ok()?;
    let (p, c) = v.split_once(':')?;
    Some((p.to_string(), c.trim().parse().ok()?))
}

/// Which slot of [`RUNNING`] this thread reports in.
fn slot() -> usize {
    std::thread::current()
        .name()
        .and_then(|n| n.strip_prefix("fuzz "))
        .and_then(|k| k.parse().ok())
        .unwrap_or(0)
}

/// Runs `cases` inputs of `target` from the generator of `seed`, timed as `timing` says.
pub fn run<T: Target>(target: &T, cases: u64, seed: u64, timing: Timing) -> Tally {
    run_within(target, cases, seed, timing, time_limit())
}

/// [`run`] with a time limit of its own.
pub fn run_within<T: Target>(
    target: &T,
    cases: u64,
    seed: u64,
    timing: Timing,
    limit: Duration,
) -> Tally {
    let mut g = trial_rng(seed);
    let mut tally = Tally {
        timing: Some(timing),
        ..Tally::default()
    };
    let print = to_print()
        .filter(|(p, _)| p == target.name())
        .map(|(_, c)| c);
    let slot = slot();
    let began = Instant::now();
    for case in 0..cases {
        let made = Instant::now();
        let input = catch_unwind(AssertUnwindSafe(|| target.generate(&mut g)));
        tally.phases[0] += made.elapsed();
        let input = match input {
            Ok(input) => input,
            Err(p) => {
                tally.panics += 1;
                tally.failures.push(Failure {
                    parser: target.name(),
                    what: format!("panic while making input {case}: {}", panic_text(p)),
                    input: String::new(),
                });
                continue;
            }
        };
        tally.inputs += 1;
        if print == Some(case) {
            eprintln!("{} case {case}: {}", target.name(), target.show(&input));
        }
        if case % 64 == 0 || print.is_some() {
            running(slot, target.name(), case);
        }
        // A slow input is tried again, up to five times in all with a pause between,
        // and its fastest time kept, so a pause of this shared machine (other work on
        // its cores) is not taken for the parser's: a slow parser is slow every time.
        let mut best: Option<(Duration, Duration)> = None;
        for attempt in 0..5u32 {
            if attempt > 0 {
                std::thread::sleep(Duration::from_millis(25 * u64::from(attempt)));
            }
            let t = Mark::now(timing);
            let parsed = catch_unwind(AssertUnwindSafe(|| target.parse(&input)));
            let parse_time = t.elapsed();
            tally.phases[1] += t.wall();
            let accepted = match parsed {
                Err(p) => {
                    tally.panics += 1;
                    tally.failures.push(Failure {
                        parser: target.name(),
                        what: format!("panic while parsing: {}", panic_text(p)),
                        input: target.show(&input),
                    });
                    best = None;
                    break;
                }
                Ok(a) => a,
            };
            let mut clock = Clock::new(timing);
            let stepped = Instant::now();
            if let Some(a) = accepted {
                if best.is_none() {
                    tally.accepted += 1;
                }
                match catch_unwind(AssertUnwindSafe(|| target.next(a, &mut clock))) {
                    Err(p) => {
                        tally.panics += 1;
                        tally.failures.push(Failure {
                            parser: target.name(),
                            what: format!("panic in the next step: {}", panic_text(p)),
                            input: target.show(&input),
                        });
                        best = None;
                        break;
                    }
                    Ok(Err(why)) => {
                        tally.failures.push(Failure {
                            parser: target.name(),
                            what: format!("the next step failed: {why}"),
                            input: target.show(&input),
                        });
                        best = None;
                        break;
                    }
                    Ok(Ok(())) => {}
                }
            }
            tally.phases[2] += stepped.elapsed();
            let times = (parse_time, clock.slowest);
            best = Some(match best {
                None => times,
                Some(b) => (b.0.min(times.0), b.1.min(times.1)),
            });
            let b = best.expect("set above");
            if b.0 <= limit && b.1 <= limit {
                break;
            }
        }
        if let Some((parse_time, next_time)) = best {
            tally.slowest = tally.slowest.max(parse_time).max(next_time);
            if parse_time > limit || next_time > limit {
                let of = if timing == Timing::Cpu {
                    " of CPU time"
                } else {
                    ""
                };
                let what = if parse_time > limit {
                    format!("parsing took {:.1} ms{of}", parse_time.as_secs_f64() * 1e3)
                } else {
                    format!(
                        "the next step took {:.1} ms{of}",
                        next_time.as_secs_f64() * 1e3
                    )
                };
                tally.failures.push(Failure {
                    parser: target.name(),
                    what,
                    input: target.show(&input),
                });
            }
        }
    }
    tally.elapsed = began.elapsed();
    running(slot, "", 0);
    tally
}

/// The input as a report shows it: escaped, and cut to a few hundred characters.
fn show_text(s: &str) -> String {
    predator_cga::quote::shown_within(s, 300)
}

// --- the plot, the page's next step for anything with records ---

/// The Figures 5 drawn so far, by a hash of their numbers' bits: drawing is
/// deterministic, so the same numbers drawn once need not be drawn again (most
/// accepted mutations leave the numbers as they were, and drawing is most of a case).
static DRAWN: std::sync::Mutex<Option<std::collections::HashSet<u64>>> =
    std::sync::Mutex::new(None);

fn data_hash(data: &Figure5Data) -> u64 {
    let mut h = 0xcbf2_9ce4_8422_2325u64;
    let mut eat = |x: u64| {
        h ^= x;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    };
    eat(u64::from(data.generations));
    for series in data
        .trials
        .iter()
        .chain(&data.capture_rate)
        .chain([&data.generation_best, &data.generation_mean])
    {
        eat(series.len() as u64);
        for &(g, v) in series {
            eat(u64::from(g));
            eat(v.to_bits());
        }
    }
    h
}

/// The next steps done so far, by a hash of what they depend on.
static DONE: std::sync::Mutex<Option<std::collections::HashSet<(&'static str, u64)>>> =
    std::sync::Mutex::new(None);

/// Whether `what` is new to the `kind` of next step: a deterministic step done once
/// for the same input need not be done again (many accepted inputs mean the same).
fn first_time(kind: &'static str, what: &str) -> bool {
    let mut h = 0xcbf2_9ce4_8422_2325u64;
    for b in what.bytes() {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    DONE.lock()
        .map(|mut d| d.get_or_insert_with(Default::default).insert((kind, h)))
        .unwrap_or(true)
}

/// Draws `data` into an SVG string, as the CLI's figure5.svg, unless the same numbers
/// were drawn already.
fn plot(data: &Figure5Data) -> Result<(), String> {
    let h = data_hash(data);
    if let Ok(mut drawn) = DRAWN.lock() {
        if !drawn.get_or_insert_with(Default::default).insert(h) {
            return Ok(());
        }
    }
    draw_svg(data)
}

fn draw_svg(data: &Figure5Data) -> Result<(), String> {
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, (640, 400)).into_drawing_area();
        draw(&root, data)?;
    }
    if out.contains("FITNESS") {
        Ok(())
    } else {
        Err("the plot has no axes".into())
    }
}

/// Figure 5 of an experiment, as the page draws it.
fn experiment_plot(e: &Experiment) -> Figure5Data {
    let mut histories: Vec<&[predator_cga::cga::record::GenerationRecord]> =
        e.finished().iter().map(|t| t.history.as_slice()).collect();
    if let Some(t) = e.current() {
        histories.push(t.history());
    }
    let latest = histories.last().copied().unwrap_or(&[]);
    Figure5Data::from_records(e.config().generations, &histories).with_generation_series(latest)
}

/// The first call the page makes on a new run: one individual evaluated.
fn first_call(config: &Config, seed: u64, clock: &mut Clock) -> Result<(), String> {
    let mut e = clock
        .time(|| Experiment::new(config.clone(), seed))
        .map_err(|e| format!("a valid configuration does not start: {e}"))?;
    clock.time(|| e.advance(1));
    clock.time(|| plot(&experiment_plot(&e)))
}

// --- the parsers ---

/// Links: valid ones of every kind, mutated.
pub struct LinkTarget {
    corpus: Vec<String>,
}

impl LinkTarget {
    pub fn new() -> Self {
        let figure_4 = "1573146157314615731461573146157314615731461573146157314615731461";
        let c = Chromosome::parse(figure_4).expect("Figure 4");
        let mut p = Params::paper();
        let mut corpus = vec![
            run_link(&p),
            format!("#c={figure_4}"),
            format!("#c={figure_4}&start=12"),
            format!("#c={figure_4}&start=random&seed=3&population=64"),
            format!("#c={}&start=2", figure_4.chars().map(String::from).collect::<Vec<_>>().join("+")),
            "http://127.0.0.1:8080/index.html?x=1#seed=5&v=1".into(),
            "#main".into(),
            "#elitism=300&population=400".into(),
            "#seed=42&population=24&generations=40&starts_per_generation=4&fixed_positions=8&fixed_interval=3&trials=2".into(),
            "#seed=7&fitness=literal&mutation_rate=1%2F300&predator_moves.0.forward=5.5".into(),
            "#obstacle_medium=30&obstacle_near=30&start_min_sep=288&robot_radius=6".into(),
            "#capture_score=-0&predator_moves.4.forward=-0&steps=1000&fixed_positions=1000".into(),
        ];
        p.set("population", "32").unwrap();
        p.set("mutation_rate", "1/150").unwrap();
        p.set("prey_moves.3.turn", "-1e-7").unwrap();
        corpus.push(run_link(&p));
        corpus.push(predator_link(&c, StartChoice::Fixed(3), &p));
        corpus.push(predator_link(&c, StartChoice::Random, &p));
        LinkTarget { corpus }
    }
}

impl Target for LinkTarget {
    type Input = String;
    type Accepted = Link;
    fn name(&self) -> &'static str {
        "link"
    }
    fn generate(&self, g: &mut Gen) -> String {
        let base = pick(g, &self.corpus);
        if chance(g, 10) {
            base.clone()
        } else {
            mutate_text(g, base)
        }
    }
    fn show(&self, input: &String) -> String {
        show_text(input)
    }
    fn parse(&self, input: &String) -> Option<Link> {
        Link::parse(input).ok()
    }
    fn next(&self, link: Link, clock: &mut Clock) -> Result<(), String> {
        let p = link.params().clone();
        let json = p.config.to_json();
        let back =
            Link::parse(&run_link(&p)).map_err(|e| format!("its run link is refused: {e}"))?;
        if back.params().config.to_json() != json || back.params().seed != p.seed {
            return Err("its run link reads back as other parameters".into());
        }
        // What the page does with it depends only on these; it was done already if seen.
        let what = format!(
            "{json} {} {:?} {:?}",
            p.seed,
            link.chromosome(),
            link.start()
        );
        if !first_time("link", &what) {
            return Ok(());
        }
        let Some(c) = link.chromosome() else {
            return first_call(&p.config, p.seed, clock);
        };
        // The page opens the predator: its world's fixed starts, its replay, Evaluate.
        let model = Model::new(&p.config);
        let trial = clock
            .time(|| predator_cga::Trial::new(p.config.clone(), p.seed))
            .map_err(|e| e.to_string())?;
        let fixed = trial.fixed_starts();
        let start = match link.start() {
            Some(StartChoice::Fixed(k)) => *fixed
                .get(k as usize - 1)
                .ok_or("an accepted start is past the fixed positions")?,
            _ => clock.time(|| model.draw_start(&mut trial_rng(p.seed))),
        };
        clock.time(|| trace_episode(&model, &c, &start));
        clock.time(|| evaluate(&model, &c, fixed));
        Ok(())
    }
}

/// Chromosome texts.
pub struct ChromosomeTarget {
    corpus: Vec<String>,
    model: Model,
}

impl ChromosomeTarget {
    pub fn new() -> Self {
        let f4 = "1573146157314615731461573146157314615731461573146157314615731461";
        ChromosomeTarget {
            corpus: vec![
                f4.into(),
                f4.chars().map(String::from).collect::<Vec<_>>().join(" "),
                "0".repeat(64),
                "7".repeat(64),
                format!(" {f4}\n"),
                "001 101 111 011 001 100 110".into(),
            ],
            model: Model::new(&Config::default()),
        }
    }
}

impl Target for ChromosomeTarget {
    type Input = String;
    type Accepted = Chromosome;
    fn name(&self) -> &'static str {
        "chromosome"
    }
    fn generate(&self, g: &mut Gen) -> String {
        let base = pick(g, &self.corpus).clone();
        mutate_text(g, &base)
    }
    fn show(&self, input: &String) -> String {
        show_text(input)
    }
    fn parse(&self, input: &String) -> Option<Chromosome> {
        Chromosome::parse(input).ok()
    }
    fn next(&self, c: Chromosome, clock: &mut Clock) -> Result<(), String> {
        if Chromosome::parse(&c.to_string()) != Ok(c) {
            return Err("its text reads back as another chromosome".into());
        }
        let start = Start::from_degrees([50.0, 50.0, 45.0, 200.0, 220.0, 90.0]);
        clock.time(|| run_episode(&self.model, &c, &start));
        Ok(())
    }
}

/// `--set NAME=VALUE`: the core's part of it (`Params::assign`, then one validation).
pub struct SetTarget {
    corpus: Vec<String>,
}

impl SetTarget {
    pub fn new() -> Self {
        let p = Params::paper();
        let mut corpus: Vec<String> = Params::names()
            .into_iter()
            .filter(|n| n != "seed")
            .map(|n| format!("{n}={}", p.get(&n).unwrap_or_default()))
            .collect();
        corpus.extend(
            [
                "population=64",
                "mutation_rate=1/300",
                "fitness=literal",
                "predator_moves.0.forward=7",
                "steps=30",
                "elitism=3",
                "fixed_positions=1000",
            ]
            .map(String::from),
        );
        SetTarget { corpus }
    }
}

impl Target for SetTarget {
    type Input = String;
    type Accepted = Params;
    fn name(&self) -> &'static str {
        "set"
    }
    fn generate(&self, g: &mut Gen) -> String {
        let base = pick(g, &self.corpus).clone();
        mutate_text(g, &base)
    }
    fn show(&self, input: &String) -> String {
        show_text(input)
    }
    fn parse(&self, input: &String) -> Option<Params> {
        let (name, value) = input.split_once('=')?;
        let mut p = Params::paper();
        p.assign(name.trim(), value).ok()?;
        p.validate().ok()?;
        Some(p)
    }
    fn next(&self, p: Params, clock: &mut Clock) -> Result<(), String> {
        if !first_time("set", &p.config.to_json()) {
            return Ok(());
        }
        for (name, value) in p.changed_fields() {
            let mut again = Params::paper();
            again
                .set(&name, &value)
                .map_err(|e| format!("{name}={value} as read back is refused: {e}"))?;
            if again.config.to_json() != p.config.to_json() {
                return Err(format!("{name}={value} reads back as another value"));
            }
        }
        first_call(&p.config, p.seed, clock)
    }
}

/// Small runs for the run file and the saved run: what matters is their structure
/// (trials, generations with and without a fixed evaluation, both phases), and a small
/// one makes a case cheap, so a million of them take minutes.
fn small() -> Config {
    Config {
        population: 6,
        generations: 3,
        starts_per_generation: 2,
        fixed_positions: 2,
        fixed_interval: 2,
        trials: 2,
        steps: 40,
        ..Config::default()
    }
}

/// A small experiment after `episodes` episodes evaluated in place.
fn experiment_after(config: &Config, seed: u64, episodes: u64) -> Experiment {
    let mut e = Experiment::new(config.clone(), seed).expect("a valid configuration");
    let mut done = 0;
    while done < episodes && !e.is_done() {
        done += e.advance(episodes - done).episodes;
    }
    e
}

/// Points of a small run worth saving or exporting: inside selection, inside a fixed
/// evaluation, at a boundary, in the second trial, done.
fn experiments() -> Vec<Experiment> {
    let c = small();
    // A generation is 12 episodes on its own starts, 12 more on the fixed positions
    // at generations 0, 2 and 3.
    let mut out: Vec<Experiment> = [0, 5, 12 + 5, 24, 24 + 12 + 3, 84, 84 + 12 + 12 + 5, 10_000]
        .iter()
        .map(|&n| experiment_after(&c, 7, n))
        .collect();
    let literal = Config {
        fitness: predator_cga::FitnessVariant::Literal,
        trials: 1,
        ..c
    };
    out.push(experiment_after(&literal, 3, 40));
    out
}

/// Run files: exported small runs, mutated; half the time the forger's way, with every
/// records digest and the run fingerprint recomputed, so the checks behind them run.
pub struct RunFileTarget {
    corpus: Vec<Tree>,
}

impl RunFileTarget {
    pub fn new() -> Self {
        let corpus = experiments()
            .iter()
            .map(|e| Tree::new(serde_json::from_str(&RunFile::of(e).to_json()).expect("JSON")))
            .collect();
        RunFileTarget { corpus }
    }
}

/// Makes a mutated run file's digests and fingerprint match its contents again.
fn forge(v: &mut Value) {
    let Ok(file) = serde_json::from_value::<RunFile>(v.clone()) else {
        return;
    };
    for (k, t) in file.trials.iter().enumerate() {
        v["trials"][k]["records_digest"] = Value::from(records_digest(
            &file.config,
            t.seed,
            &t.fingerprint,
            &t.history,
        ));
    }
    let fp = run_fingerprint(
        &file.config,
        file.seed,
        file.trials.iter().map(|t| t.fingerprint.as_str()),
    );
    v["fingerprint"] = Value::from(predator_cga::cga::fingerprint::hex(fp));
}

/// A JSON text, sometimes changed as text after serialising (non-finite numbers, a
/// repeated key, a cut).
fn json_text(g: &mut Gen, v: &Value) -> String {
    let text = if chance(g, 50) {
        serde_json::to_string(v).expect("JSON")
    } else {
        serde_json::to_string_pretty(v).expect("JSON")
    };
    if chance(g, 85) {
        return text;
    }
    match below(g, 4) {
        0 => {
            // A repeated key: the first key of the text again, with another value.
            match text.find("\":") {
                Some(i) => {
                    let key_start = text[..i].rfind('"').unwrap_or(0);
                    let key = &text[key_start..i + 1];
                    format!("{{{key}: {}, {}", number(g), &text[1..])
                }
                None => text,
            }
        }
        _ => mutate_text(g, &text),
    }
}

impl Target for RunFileTarget {
    type Input = String;
    type Accepted = RunFile;
    fn name(&self) -> &'static str {
        "run_file"
    }
    fn generate(&self, g: &mut Gen) -> String {
        let tree = pick(g, &self.corpus);
        let mut v = tree.value.clone();
        if chance(g, 90) {
            mutate_json(g, &mut v, &tree.paths);
        }
        if chance(g, 50) {
            forge(&mut v);
        }
        json_text(g, &v)
    }
    fn show(&self, input: &String) -> String {
        show_text(input)
    }
    fn parse(&self, input: &String) -> Option<RunFile> {
        RunFile::parse(input).ok()
    }
    fn next(&self, file: RunFile, clock: &mut Clock) -> Result<(), String> {
        let histories: Vec<&[_]> = file.trials.iter().map(|t| t.history.as_slice()).collect();
        let latest = histories.last().copied().unwrap_or(&[]);
        let data = Figure5Data::from_records(file.config.generations, &histories)
            .with_generation_series(latest);
        clock.time(|| plot(&data))?;
        clock.time(|| file.csv());
        let again =
            RunFile::parse(&file.to_json()).map_err(|e| format!("it does not reopen: {e}"))?;
        if again != file {
            return Err("it reopens as another file".into());
        }
        Ok(())
    }
}

/// The bytes a reading worker hands the page for a run file (`formats::run_binary`),
/// pushed into a `RunBuilder` in chunks of any size: a small run's bytes with bytes
/// flipped, set to extremes, cut, repeated or added, or its header's fields changed; or
/// a run file mutated (and forged) as `run_file`'s are, then written as bytes, so the
/// checks of the whole run behind the reader run too.
pub struct RunBytesTarget {
    files: Vec<Tree>,
    bytes: Vec<Vec<u8>>,
}

impl RunBytesTarget {
    pub fn new() -> Self {
        let runs: Vec<RunFile> = experiments().iter().map(RunFile::of).collect();
        RunBytesTarget {
            files: runs
                .iter()
                .map(|f| Tree::new(serde_json::from_str(&f.to_json()).expect("JSON")))
                .collect(),
            bytes: runs.iter().map(run_binary::to_binary).collect(),
        }
    }
}

impl Target for RunBytesTarget {
    /// The bytes, and the size of the chunks they are pushed in.
    type Input = (Vec<u8>, usize);
    type Accepted = RunFile;
    fn name(&self) -> &'static str {
        "run_bytes"
    }
    fn generate(&self, g: &mut Gen) -> (Vec<u8>, usize) {
        let bytes = match below(g, 20) {
            0 => (0..below(g, 2_000)).map(|_| g.next_u64() as u8).collect(),
            1..=7 => {
                // A run file mutated as `run_file`'s are, written as bytes when it still reads.
                let tree = pick(g, &self.files);
                let mut v = tree.value.clone();
                mutate_json(g, &mut v, &tree.paths);
                if chance(g, 70) {
                    forge(&mut v);
                }
                match serde_json::from_value::<RunFile>(v) {
                    Ok(file) => run_binary::to_binary(&file),
                    Err(_) => pick(g, &self.bytes).clone(),
                }
            }
            _ => {
                let mut b = pick(g, &self.bytes).clone();
                // A record's two statistics, 6 words each.
                let numbers = framed_bytes::Numbers { at: 5, count: 12 };
                framed_bytes::mutate_framed(g, &mut b, &run_binary::FRAMING, &numbers);
                b
            }
        };
        let chunk = *pick(g, &[1, 3, 12, 100, run_binary::RECORD_BYTES, 4096, 1 << 20]);
        (bytes, chunk)
    }
    fn show(&self, input: &(Vec<u8>, usize)) -> String {
        framed_bytes::show_chunked(input)
    }
    fn parse(&self, (bytes, chunk): &(Vec<u8>, usize)) -> Option<RunFile> {
        let mut builder = run_binary::RunBuilder::new();
        for part in bytes.chunks((*chunk).max(1)) {
            builder.push(part).ok()?;
        }
        builder.finish().ok()
    }
    fn next(&self, file: RunFile, clock: &mut Clock) -> Result<(), String> {
        // The run the bytes gave is the one its file gives, and its bytes give it again.
        let text = clock.time(|| file.to_json());
        let parsed = RunFile::parse(&text).map_err(|e| format!("its file does not open: {e}"))?;
        if parsed != file {
            return Err("its file opens as another run".into());
        }
        let again = clock.time(|| run_binary::from_binary(&run_binary::to_binary(&file)));
        if again.as_ref() != Ok(&file) {
            return Err("its bytes written again give another run".into());
        }
        Ok(())
    }
}

/// Saved runs (`ExperimentState` JSON): small runs saved anywhere, mutated.
pub struct SavedRunTarget {
    corpus: Vec<Tree>,
}

impl SavedRunTarget {
    pub fn new() -> Self {
        let corpus = experiments()
            .iter()
            .map(|e| Tree::new(serde_json::to_value(e.state()).expect("JSON")))
            .collect();
        SavedRunTarget { corpus }
    }
}

impl Target for SavedRunTarget {
    type Input = String;
    type Accepted = Experiment;
    fn name(&self) -> &'static str {
        "saved_run"
    }
    fn generate(&self, g: &mut Gen) -> String {
        let tree = pick(g, &self.corpus);
        let mut v = tree.value.clone();
        if chance(g, 92) {
            mutate_json(g, &mut v, &tree.paths);
        }
        json_text(g, &v)
    }
    fn show(&self, input: &String) -> String {
        show_text(input)
    }
    fn parse(&self, input: &String) -> Option<Experiment> {
        let state: ExperimentState = serde_json::from_str(input).ok()?;
        Experiment::from_state(state).ok()
    }
    fn next(&self, mut e: Experiment, clock: &mut Clock) -> Result<(), String> {
        resume_one_generation(&mut e, clock)?;
        clock.time(|| plot(&experiment_plot(&e)))?;
        let saved = serde_json::to_string(&e.state()).map_err(|e| e.to_string())?;
        let state: ExperimentState = serde_json::from_str(&saved).map_err(|e| e.to_string())?;
        let back =
            Experiment::from_state(state).map_err(|e| format!("its next save is refused: {e}"))?;
        if back.fingerprint() != e.fingerprint() {
            return Err("its next save restores to another run".into());
        }
        Ok(())
    }
}

/// Resumes `e` until a generation completes, one individual a call, as the page does.
fn resume_one_generation(e: &mut Experiment, clock: &mut Clock) -> Result<(), String> {
    let n = e.config().population as u64;
    let mut calls = 0u64;
    while !e.is_done() {
        let p = clock.time(|| e.advance(1));
        calls += 1;
        if p.generations > 0 {
            break;
        }
        if calls > 2 * n + 2 {
            return Err(format!("{calls} calls and no generation completed"));
        }
    }
    Ok(())
}

/// Starts files (`cga evaluate --starts`) and single starts (`cga replay --start`).
pub struct StartsTarget {
    corpus: Vec<String>,
    model: Model,
    predator: Chromosome,
}

impl StartsTarget {
    pub fn new() -> Self {
        let model = Model::new(&Config::default());
        let mut rng = trial_rng(1);
        let rows: Vec<String> = (0..6)
            .map(|_| {
                let d = model.draw_start(&mut rng).to_degrees();
                d.map(|x| format!("{x}")).join(",")
            })
            .collect();
        let corpus = vec![
            format!("px,py,ph,qx,qy,qh\n{}\n", rows.join("\n")),
            format!(
                "\u{feff}px,py,ph,qx,qy,qh\r\n{}\r\n\r\n",
                rows[..2].join("\r\n")
            ),
            "px,py,ph,qx,qy,qh\n50,50,45,200,220,90\n".into(),
            "px,py,ph,qx,qy,qh\n6,6,0,294,294,359.999\n".into(),
            "50, 50, 45, 200, 220, 90".into(),
        ];
        StartsTarget {
            corpus,
            model,
            predator: Chromosome::parse(
                "1573146157314615731461573146157314615731461573146157314615731461",
            )
            .expect("Figure 4"),
        }
    }
}

impl Target for StartsTarget {
    type Input = String;
    type Accepted = Vec<Start>;
    fn name(&self) -> &'static str {
        "starts"
    }
    fn generate(&self, g: &mut Gen) -> String {
        let base = pick(g, &self.corpus).clone();
        mutate_text(g, &base)
    }
    fn show(&self, input: &String) -> String {
        show_text(input)
    }
    fn parse(&self, input: &String) -> Option<Vec<Start>> {
        let one = parse_start(&self.model, input).ok();
        match parse_starts(&self.model, input, "fuzz.csv") {
            Ok(mut starts) => {
                starts.extend(one);
                Some(starts)
            }
            Err(_) => one.map(|s| vec![s]),
        }
    }
    fn next(&self, starts: Vec<Start>, clock: &mut Clock) -> Result<(), String> {
        if let Some(s) = starts.iter().find(|s| !self.model.start_is_legal(s)) {
            return Err(format!("an accepted start is outside the arena: {s:?}"));
        }
        let e = clock.time(|| evaluate(&self.model, &self.predator, &starts));
        if !e.fitness.is_finite() {
            return Err(format!("its evaluation is not finite: {e:?}"));
        }
        Ok(())
    }
}

/// Worker replies: results for the batch due of a small live experiment, honest or
/// forged (more or fewer of them, numbers out of range, another batch's key).
pub struct ReplyTarget {
    bases: Vec<(Experiment, BatchEvaluator)>,
}

/// A reply and the experiment it goes to.
pub struct Reply {
    experiment: Experiment,
    key: BatchKey,
    results: Vec<Evaluation>,
    evaluator: BatchEvaluator,
}

impl ReplyTarget {
    pub fn new() -> Self {
        let bases = experiments()
            .into_iter()
            .filter(|e| !e.is_done())
            .map(|e| {
                let w = BatchEvaluator::new(e.config()).expect("a valid configuration");
                (e, w)
            })
            .collect();
        ReplyTarget { bases }
    }
}

fn forged_count(g: &mut Gen) -> u32 {
    *pick(g, &[0, 1, 2, 3, 4, 99, 100, 101, 1_000, u32::MAX])
}

impl Target for ReplyTarget {
    type Input = Reply;
    type Accepted = Reply;
    fn name(&self) -> &'static str {
        "worker_reply"
    }
    fn generate(&self, g: &mut Gen) -> Reply {
        let (base, worker) = pick(g, &self.bases);
        let mut experiment = base.clone();
        let mut evaluator = worker.clone();
        let max = 1 + below(g, 20);
        let (mut key, mut results) = {
            let batch = experiment.next_batch(max).expect("a live experiment");
            let results = evaluator
                .evaluate(batch.key.fixed, batch.individuals, batch.starts)
                .to_vec();
            (batch.key, results)
        };
        if chance(g, 20) {
            return Reply {
                experiment,
                key,
                results,
                evaluator,
            };
        }
        for _ in 0..1 + below(g, 3) {
            match below(g, 8) {
                0 => {
                    // More results: copies, as a forger would send.
                    let extra = 1 + below(g, 30);
                    let r = results.first().copied().unwrap_or_default();
                    results.extend(std::iter::repeat_n(r, extra));
                }
                1 => {
                    let keep = below(g, results.len() + 1);
                    results.truncate(keep);
                }
                2..=4 => {
                    if results.is_empty() {
                        continue;
                    }
                    let i = below(g, results.len());
                    let r = &mut results[i];
                    match below(g, 4) {
                        0 => {
                            r.fitness = *pick(
                                g,
                                &[
                                    -1e300,
                                    1.75e308,
                                    f64::NAN,
                                    f64::INFINITY,
                                    -0.0,
                                    2546.0,
                                    2545.0,
                                    -1.0,
                                    5e-324,
                                    r.fitness + 1.0,
                                ],
                            )
                        }
                        1 => r.captures = forged_count(g),
                        2 => r.capture_steps = u64::from(forged_count(g)) * 7,
                        _ => r.episodes = forged_count(g),
                    }
                }
                5 => key.first = below(g, 20),
                6 => {
                    key.generation = key
                        .generation
                        .wrapping_add(below(g, 3) as u32)
                        .wrapping_sub(1)
                }
                _ => key.fixed = !key.fixed,
            }
        }
        // The page takes the key's length from the reply itself.
        key.len = results.len();
        Reply {
            experiment,
            key,
            results,
            evaluator,
        }
    }
    fn show(&self, input: &Reply) -> String {
        show_text(&format!("{:?} with {:?}", input.key, input.results))
    }
    fn parse(&self, input: &Reply) -> Option<Reply> {
        let mut experiment = input.experiment.clone();
        let before = (
            experiment.fingerprint(),
            experiment.current().map(|t| t.generation_progress()),
        );
        match experiment.complete_batch(&input.key, &input.results) {
            Ok(_) => Some(Reply {
                experiment,
                key: input.key,
                results: input.results.clone(),
                evaluator: input.evaluator.clone(),
            }),
            Err(_) => {
                let after = (
                    experiment.fingerprint(),
                    experiment.current().map(|t| t.generation_progress()),
                );
                assert_eq!(before, after, "a refused reply changed the run");
                None
            }
        }
    }
    fn next(&self, mut r: Reply, clock: &mut Clock) -> Result<(), String> {
        clock.time(|| plot(&experiment_plot(&r.experiment)))?;
        let next = clock.time(|| {
            r.experiment.next_batch(8).map(|b| {
                let results = r
                    .evaluator
                    .evaluate(b.key.fixed, b.individuals, b.starts)
                    .to_vec();
                (b.key, results)
            })
        });
        if let Some((key, results)) = next {
            clock
                .time(|| r.experiment.complete_batch(&key, &results))
                .map_err(|e| format!("the honest next batch is refused: {e}"))?;
        }
        Ok(())
    }
}

/// The worker wire format (`src/formats/batch.rs`): honest batches of small live
/// experiments as arrays, mutated (roles that are no role, opponents and chromosomes of
/// the wrong length or with codes past 7, starts cut short, non-finite, huge, out of
/// the arena or with a zero heading), and results' numbers of every kind.
pub struct WireTarget {
    bases: Vec<(Config, WireBatch)>,
}

/// A batch as a worker receives it, and numbers as the page receives back.
pub struct WireInput {
    config: Config,
    role: String,
    fixed: bool,
    opponent: Vec<u8>,
    chromosomes: Vec<u8>,
    starts: Vec<f64>,
    results: Vec<f64>,
}

impl WireTarget {
    pub fn new() -> Self {
        let mut bases = Vec::new();
        for mut e in experiments().into_iter().filter(|e| !e.is_done()) {
            let config = e.config().clone();
            if let Some(b) = e.next_batch(1 + bases.len() % 6) {
                bases.push((config, WireBatch::of(&b)));
            }
        }
        let predator = Chromosome::uniform(3);
        let mut prey = Experiment::with_setup(small(), 2, Setup::prey_against(predator))
            .expect("a valid configuration");
        let b = prey.next_batch(4).expect("a live experiment");
        bases.push((small(), WireBatch::of(&b)));
        WireTarget { bases }
    }
}

fn wild_number(g: &mut Gen, old: f64) -> f64 {
    *pick(
        g,
        &[
            f64::NAN,
            f64::INFINITY,
            -f64::INFINITY,
            1e300,
            -1e300,
            -0.0,
            0.0,
            5e-324,
            -7.0,
            301.0,
            1e9,
            old * 2.0,
            old + 1.0,
            -old,
        ],
    )
}

impl Target for WireTarget {
    type Input = WireInput;
    type Accepted = (Vec<f64>, usize);
    fn name(&self) -> &'static str {
        "worker_wire"
    }
    fn generate(&self, g: &mut Gen) -> WireInput {
        let (config, b) = pick(g, &self.bases);
        let mut w = WireInput {
            config: config.clone(),
            role: b.key.role.name().to_string(),
            fixed: b.key.fixed,
            opponent: b.opponent.clone(),
            chromosomes: b.chromosomes.clone(),
            starts: b.starts.clone(),
            results: encode_results(&vec![Evaluation::default(); 1 + below(g, 4)]),
        };
        if chance(g, 15) {
            return w;
        }
        for _ in 0..1 + below(g, 4) {
            match below(g, 10) {
                0 => w.role = pick(g, &["predator", "prey", "Prey", "", "wolf"]).to_string(),
                1 => w.role = random_text(g).chars().take(40).collect(),
                2 => {
                    w.opponent = match below(g, 4) {
                        0 => Vec::new(),
                        1 => vec![below(g, 8) as u8; 64],
                        2 => vec![below(g, 256) as u8; 64],
                        _ => vec![0; below(g, 130)],
                    }
                }
                3 => {
                    let keep = below(g, w.chromosomes.len() + 2);
                    w.chromosomes.truncate(keep);
                }
                4 => {
                    if !w.chromosomes.is_empty() {
                        let i = below(g, w.chromosomes.len());
                        w.chromosomes[i] = below(g, 256) as u8;
                    }
                    let extra = below(g, 3) * 64;
                    w.chromosomes.extend((0..extra).map(|_| below(g, 8) as u8));
                }
                5 => {
                    let keep = below(g, w.starts.len() + 2);
                    w.starts.truncate(keep);
                }
                6 | 7 => {
                    if !w.starts.is_empty() {
                        let i = below(g, w.starts.len());
                        w.starts[i] = wild_number(g, w.starts[i]);
                    }
                }
                8 => {
                    // A heading of zero length, or a start repeated.
                    if w.starts.len() >= 8 {
                        let k = 8 * below(g, w.starts.len() / 8);
                        if chance(g, 50) {
                            w.starts[k + 2] = 0.0;
                            w.starts[k + 3] = 0.0;
                        } else {
                            let start: Vec<f64> = w.starts[k..k + 8].to_vec();
                            w.starts.extend(start);
                        }
                    }
                    w.fixed = !w.fixed;
                }
                _ => {
                    let n = below(g, 14);
                    w.results = (0..n)
                        .map(|_| {
                            let base = below(g, 1000) as f64;
                            if chance(g, 50) {
                                base
                            } else {
                                wild_number(g, base)
                            }
                        })
                        .collect();
                }
            }
        }
        w
    }
    fn show(&self, w: &WireInput) -> String {
        show_text(&format!(
            "role {:?}, fixed {}, opponent {:?}, chromosomes {:?}, starts {:?}, results {:?}",
            w.role, w.fixed, w.opponent, w.chromosomes, w.starts, w.results
        ))
    }
    fn parse(&self, w: &WireInput) -> Option<(Vec<f64>, usize)> {
        // The reply side: numbers read back as results write the same numbers.
        if let Ok(results) = decode_results(&w.results) {
            let again = encode_results(&results);
            let same = again.len() == w.results.len()
                && again
                    .iter()
                    .zip(&w.results)
                    .all(|(a, b)| a.to_bits() == b.to_bits() || a == b);
            assert!(same, "results read back write other numbers");
        }
        let role: Role = w.role.parse().ok()?;
        let side = side_of(role, Some(&w.opponent)).ok()?;
        let mut worker = WorkerEvaluator::new(&w.config).expect("a valid configuration");
        let numbers = worker
            .evaluate(&side, w.fixed, &w.chromosomes, &w.starts)
            .ok()?;
        Some((numbers, w.chromosomes.len() / 64))
    }
    fn next(
        &self,
        (numbers, individuals): (Vec<f64>, usize),
        clock: &mut Clock,
    ) -> Result<(), String> {
        let results = clock
            .time(|| decode_results(&numbers))
            .map_err(|e| format!("the worker's own results do not read back: {e}"))?;
        if results.len() != individuals {
            return Err(format!(
                "{} results for {individuals} chromosomes",
                results.len()
            ));
        }
        if encode_results(&results)
            .iter()
            .zip(&numbers)
            .any(|(a, b)| a.to_bits() != b.to_bits())
        {
            return Err("the worker's results read back as other numbers".into());
        }
        Ok(())
    }
}

/// Every parser's tally, in the order of the table above, run on `threads` threads and
/// timed as `timing` says.
pub fn run_all(
    cases: u64,
    seed: u64,
    threads: usize,
    timing: Timing,
) -> Vec<(&'static str, Tally)> {
    // The harness counts panics itself; the default hook would print each one. Only
    // panics on the harness's threads are silenced, so a failing test still reports.
    let hook = std::sync::Arc::new(std::panic::take_hook());
    let quiet = std::sync::Arc::clone(&hook);
    std::panic::set_hook(Box::new(move |info| {
        if !std::thread::current()
            .name()
            .is_some_and(|n| n.starts_with("fuzz "))
        {
            quiet(info);
        }
    }));
    type Job = Box<dyn FnOnce() -> (&'static str, Tally) + Send>;
    /// Parser `name`'s run, its target made on the thread that runs it.
    fn job<T: Target + 'static>(name: &'static str, make: fn() -> T, at: Settings) -> Job {
        Box::new(move || (name, run(&make(), at.0, at.1, at.2)))
    }
    type Settings = (u64, u64, Timing);
    let jobs: Vec<Job> = vec![
        job("link", LinkTarget::new, (cases, seed, timing)),
        job(
            "chromosome",
            ChromosomeTarget::new,
            (cases, seed + 1, timing),
        ),
        job("set", SetTarget::new, (cases, seed + 2, timing)),
        job("run_file", RunFileTarget::new, (cases, seed + 3, timing)),
        job("run_bytes", RunBytesTarget::new, (cases, seed + 8, timing)),
        job(
            "bands_bytes",
            bands_bytes::BandsBytesTarget::new,
            (cases, seed + 10, timing),
        ),
        job("saved_run", SavedRunTarget::new, (cases, seed + 4, timing)),
        job(
            "saved_parts",
            saved_parts::SavedPartsTarget::new,
            (cases, seed + 9, timing),
        ),
        job("starts", StartsTarget::new, (cases, seed + 5, timing)),
        job("worker_reply", ReplyTarget::new, (cases, seed + 6, timing)),
        job("worker_wire", WireTarget::new, (cases, seed + 7, timing)),
    ];
    // `FUZZ_ONLY=run_file,link` runs only those.
    let only = std::env::var("FUZZ_ONLY").ok();
    let names = [
        "link",
        "chromosome",
        "set",
        "run_file",
        "run_bytes",
        "bands_bytes",
        "saved_run",
        "saved_parts",
        "starts",
        "worker_reply",
        "worker_wire",
    ];
    let jobs: Vec<Job> = jobs
        .into_iter()
        .zip(names)
        .filter(|(_, name)| {
            only.as_deref()
                .is_none_or(|o| o.split(',').any(|x| x.trim() == *name))
        })
        .map(|(job, _)| job)
        .collect();
    let n = jobs.len();
    let queue = std::sync::Mutex::new(jobs.into_iter().enumerate().collect::<Vec<_>>());
    let done = std::sync::Mutex::new(Vec::with_capacity(n));
    let stop = std::sync::atomic::AtomicBool::new(false);
    std::thread::scope(|s| {
        s.spawn(|| watchdog(&stop, seed));
        let workers: Vec<_> = (0..threads.clamp(1, n))
            .map(|k| {
                std::thread::Builder::new()
                    .name(format!("fuzz {k}"))
                    .spawn_scoped(s, || loop {
                        let job = queue.lock().expect("queue").pop();
                        let Some((i, job)) = job else { break };
                        let out = job();
                        done.lock().expect("results").push((i, out));
                    })
                    .expect("a thread")
            })
            .collect();
        for w in workers {
            let _ = w.join();
        }
        stop.store(true, std::sync::atomic::Ordering::Relaxed);
    });
    let _ = std::panic::take_hook();
    if let Ok(hook) = std::sync::Arc::try_unwrap(hook) {
        std::panic::set_hook(hook);
    }
    let mut done = done.into_inner().expect("results");
    assert_eq!(
        done.len(),
        n,
        "a parser's run stopped with a panic of the harness"
    );
    done.sort_by_key(|(i, _)| *i);
    done.into_iter().map(|(_, t)| t).collect()
}

/// The count of inputs per parser: `FUZZ_CASES`, or `default`.
pub fn cases_from_env(default: u64) -> u64 {
    std::env::var("FUZZ_CASES")
        .ok()
        .and_then(|v| v.trim().replace('_', "").parse().ok())
        .unwrap_or(default)
}

/// The seed of the inputs: `FUZZ_SEED`, or 1.
pub fn seed_from_env() -> u64 {
    std::env::var("FUZZ_SEED")
        .ok()
        .and_then(|v| v.trim().parse().ok())
        .unwrap_or(1)
}

/// Prints the tallies and the first failures; true when every parser passed.
pub fn report(tallies: &[(&'static str, Tally)]) -> bool {
    let mut ok = true;
    for (name, t) in tallies {
        println!("{}", t.line(name));
    }
    for (_, t) in tallies {
        for f in t.failures.iter().take(5) {
            ok = false;
            println!(
                "FAILED {}: {}\n  input: {}",
                f.parser,
                shown(&f.what),
                f.input
            );
        }
        if t.failures.len() > 5 {
            println!(
                "  … and {} more failures of {}",
                t.failures.len() - 5,
                t.failures[0].parser
            );
        }
        ok &= t.failures.is_empty() && t.panics == 0;
    }
    ok
}
