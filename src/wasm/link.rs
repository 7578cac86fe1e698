//! Shareable links: the part of the URL after `#` (documented in `docs/url-format.md`).
//!
//! - `#c=<64 octal digits>[&start=<k>|random]` opens a predator straight into its
//!   replay and policy table;
//! - `#seed=<n>[&<parameter>=<value>…]` sets up a run that reproduces exactly (the same
//!   fingerprint), naming only the parameters that differ from the paper's settings.
//!
//! Either may end in `&present`, which opens the page in presentation mode.
//!
//! Both may carry the other's keys: a predator link may name the seed and parameters
//! whose fixed start positions it is replayed from. A link is untrusted text: every
//! key is checked against the known names and every value parsed by the same code that
//! checks the parameters form; all problems are reported together, and a link with any
//! problem is not used at all (the page then opens normally).

use super::params::DEFAULT_SEED;
use super::{js_error, Params, Policy};
use crate::cga::chromosome::Chromosome;
use crate::config::Config;
use wasm_bindgen::prelude::*;

/// Longer fragments are refused outright.
const MAX_LINK: usize = 8_000;

/// Where a shared predator is replayed from.
#[derive(Clone, Copy, Debug, PartialEq)]
enum StartChoice {
    Fixed(u32),
    Random,
}

/// A parsed link.
#[wasm_bindgen]
#[derive(Clone, Debug, Default)]
pub struct Link {
    params: Params,
    /// Whether the link names a seed or any parameter.
    names_run: bool,
    chromosome: Option<Chromosome>,
    start: Option<StartChoice>,
    /// `present`: open in presentation mode.
    present: bool,
}

fn percent_decode(s: &str) -> Result<String, String> {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        match bytes[i] {
            b'%' => {
                let hex = bytes
                    .get(i + 1..i + 3)
                    .and_then(|h| std::str::from_utf8(h).ok())
                    .and_then(|h| u8::from_str_radix(h, 16).ok())
                    .ok_or_else(|| format!("'{s}' has a broken %-escape"))?;
                out.push(hex);
                i += 3;
            }
            b'+' => {
                out.push(b' ');
                i += 1;
            }
            b => {
                out.push(b);
                i += 1;
            }
        }
    }
    String::from_utf8(out).map_err(|_| format!("'{s}' is not valid text once decoded"))
}

fn percent_encode(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for b in s.bytes() {
        if b.is_ascii_alphanumeric() || b"-._~".contains(&b) {
            out.push(char::from(b));
        } else {
            out.push_str(&format!("%{b:02X}"));
        }
    }
    out
}

/// Shortens a value for an error message, so a tampered link cannot flood the page.
fn shown(v: &str) -> String {
    if v.chars().count() > 40 {
        format!("{}…", v.chars().take(40).collect::<String>())
    } else {
        v.to_string()
    }
}

impl Link {
    fn parse_text(hash: &str) -> Result<Link, Vec<String>> {
        let text = hash.strip_prefix('#').unwrap_or(hash);
        if text.len() > MAX_LINK {
            return Err(vec![format!(
                "the link is {} characters long, more than the {MAX_LINK} a link of this page can be",
                text.len()
            )]);
        }
        let known = Params::names();
        let mut link = Link::default();
        let mut errors = Vec::new();
        let mut seen: Vec<String> = Vec::new();
        for piece in text.split('&').filter(|p| !p.is_empty()) {
            if piece == "present" {
                link.present = true;
                continue;
            }
            let Some((key, value)) = piece.split_once('=') else {
                errors.push(format!(
                    "'{}' has no value (expected name=value)",
                    shown(piece)
                ));
                continue;
            };
            let (key, value) = match (percent_decode(key), percent_decode(value)) {
                (Ok(k), Ok(v)) => (k, v),
                (Err(e), _) | (_, Err(e)) => {
                    errors.push(e);
                    continue;
                }
            };
            if seen.contains(&key) {
                errors.push(format!("parameter '{}' appears twice", shown(&key)));
                continue;
            }
            seen.push(key.clone());
            match key.as_str() {
                "v" if value == "1" => {}
                "v" => errors.push(format!(
                    "link version '{}' is not known (this page reads version 1)",
                    shown(&value)
                )),
                "c" => match Chromosome::parse(&value) {
                    Ok(c) => link.chromosome = Some(c),
                    Err(e) => errors.push(format!("parameter 'c' (the chromosome): {e}")),
                },
                "start" if value == "random" => link.start = Some(StartChoice::Random),
                "start" => match value.parse::<u32>() {
                    Ok(k) if k >= 1 => link.start = Some(StartChoice::Fixed(k)),
                    _ => errors.push(format!(
                        "parameter 'start': '{}' is not a start position (1, 2, … or random)",
                        shown(&value)
                    )),
                },
                k if known.iter().any(|n| n == k) => {
                    link.names_run = true;
                    if let Err(e) = link.params.try_set(k, &value) {
                        errors.push(format!("parameter {e}"));
                    }
                }
                k => errors.push(format!(
                    "'{}' is not a parameter of this page (known: c, start, present, seed, and the parameter names such as population or mutation_rate)",
                    shown(k)
                )),
            }
        }
        if let (Some(StartChoice::Fixed(k)), true) = (link.start, errors.is_empty()) {
            let n = link.params.config().fixed_positions;
            if k as usize > n {
                errors.push(format!(
                    "parameter 'start': {k} is past the last of the {n} fixed start positions"
                ));
            }
        }
        if link.start.is_some() && link.chromosome.is_none() {
            errors.push("parameter 'start' needs a chromosome ('c') to replay".to_string());
        }
        if errors.is_empty() {
            Ok(link)
        } else {
            Err(errors)
        }
    }
}

#[wasm_bindgen]
impl Link {
    /// Parses `location.hash` (with or without the `#`). An empty one is an empty link.
    pub fn parse(hash: &str) -> Result<Link, JsError> {
        Link::parse_text(hash).map_err(|errors| {
            let s = if errors.len() == 1 { "" } else { "s" };
            js_error(format!(
                "This link was not used ({} problem{s}): {}.",
                errors.len(),
                errors.join("; ")
            ))
        })
    }

    /// Whether the link says nothing at all.
    pub fn is_empty(&self) -> bool {
        !self.names_run && self.chromosome.is_none()
    }

    /// Whether it names a seed or parameters.
    pub fn names_run(&self) -> bool {
        self.names_run
    }

    /// The seed and parameters (the paper's settings where the link names none).
    pub fn params(&self) -> Params {
        self.params.clone()
    }

    /// The shared predator, if any.
    pub fn policy(&self) -> Option<Policy> {
        self.chromosome.map(Policy::of)
    }

    /// The fixed start (1-based) to replay from, if the link names one.
    pub fn start(&self) -> Option<u32> {
        match self.start {
            Some(StartChoice::Fixed(k)) => Some(k),
            _ => None,
        }
    }

    /// Whether the link asks for presentation mode (`&present`).
    pub fn present(&self) -> bool {
        self.present
    }

    /// Whether the link asks for a random start.
    pub fn random_start(&self) -> bool {
        self.start == Some(StartChoice::Random)
    }
}

fn run_part(params: &Params, always_seed: bool) -> Vec<String> {
    let mut parts = Vec::new();
    if always_seed || params.seed != DEFAULT_SEED || params.config() != &Config::paper() {
        parts.push(format!("seed={}", params.seed));
    }
    for (k, v) in params.changed_fields() {
        parts.push(format!("{}={}", percent_encode(&k), percent_encode(&v)));
    }
    parts
}

/// The link that reproduces a run of `params`: `#seed=…&` and the changed parameters.
#[wasm_bindgen]
pub fn run_link(params: &Params) -> String {
    format!("#{}", run_part(params, true).join("&"))
}

/// The link that opens `policy` in the replay, from fixed start `start` (1-based) or
/// a random one (undefined), in the world of `params`.
#[wasm_bindgen]
pub fn predator_link(policy: &Policy, params: &Params, start: Option<u32>) -> String {
    let mut parts = vec![format!("c={}", policy.chromosome)];
    parts.push(match start {
        Some(k) => format!("start={k}"),
        None => "start=random".to_string(),
    });
    parts.extend(run_part(params, false));
    format!("#{}", parts.join("&"))
}
