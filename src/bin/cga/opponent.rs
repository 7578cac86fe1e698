//! The opponents a command is given (docs/model.md section 10): `--against`, the fixed
//! predator a prey population evolves against, and `--prey`, an evolved prey for
//! `evaluate` and `replay` instead of the rule prey.
//!
//! A predator is 64 octal digits, or a page link that holds one (`…#c=DIGITS&…`, the
//! form of docs/url-format.md); only its `c` is read here, the rest of a link (its
//! start and world) is the page's.

use crate::error::CliError;
use predator_cga::world::episode::PreyController;
use predator_cga::Chromosome;

/// Parses `--against`: 64 octal digits, or a link with `c=` after its `#`.
pub fn predator(text: &str) -> Result<Chromosome, CliError> {
    let bad = |what: String| CliError::usage(format!("--against: {what}"));
    let digits = match link_fragment(text) {
        None => text.to_string(),
        Some(fragment) => {
            let c = fragment
                .split('&')
                .find_map(|pair| pair.strip_prefix("c="))
                .ok_or_else(
                    || bad("the link holds no predator (no c=… after its #)".to_string()),
                )?;
            // A link writes the paper's spaces as + or %20.
            c.replace('+', " ").replace("%20", " ")
        }
    };
    Chromosome::parse(&digits).map_err(|e| bad(e.to_string()))
}

/// The part of `text` after its `#`, if it is a link: it has a `#`, or it starts
/// with `c=` (a fragment without its `#`).
fn link_fragment(text: &str) -> Option<&str> {
    let text = text.trim();
    match text.split_once('#') {
        Some((_, fragment)) => Some(fragment),
        None => text.starts_with("c=").then_some(text),
    }
}

/// Parses `--prey`: none is the rule prey of section 5; 64 octal digits are an evolved
/// prey, digit i its movement code (Table 1's prey column) in prey state i.
pub fn prey(text: Option<&str>) -> Result<PreyController, CliError> {
    match text {
        None => Ok(PreyController::Rule),
        Some(t) => Chromosome::parse(t)
            .map(PreyController::Evolved)
            .map_err(|e| CliError::usage(format!("--prey: {e}"))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const DIGITS: &str = "1573146157314615731461573146157314615731461573146157314615731461";

    #[test]
    fn a_predator_is_digits_or_a_link() {
        let c = Chromosome::parse(DIGITS).unwrap();
        assert_eq!(predator(DIGITS).unwrap(), c);
        assert_eq!(
            predator(&format!("http://127.0.0.1:8080/#c={DIGITS}&start=3")).unwrap(),
            c
        );
        assert_eq!(predator(&format!("#start=2&c={DIGITS}")).unwrap(), c);
        assert_eq!(predator(&format!("c={DIGITS}")).unwrap(), c);
        let spaced = DIGITS
            .chars()
            .map(String::from)
            .collect::<Vec<_>>()
            .join("+");
        assert_eq!(predator(&format!("#c={spaced}")).unwrap(), c);
        let e = predator("#seed=3").unwrap_err();
        assert!(e.message.starts_with("--against: ") && e.message.contains("c="));
        let e = predator("123").unwrap_err();
        assert!(e.message.contains("64 octal digits"), "{}", e.message);
        assert_eq!(e.code, 2);
    }

    #[test]
    fn a_prey_is_the_rule_or_digits() {
        assert_eq!(prey(None).unwrap(), PreyController::Rule);
        assert!(matches!(prey(Some(DIGITS)), Ok(PreyController::Evolved(_))));
        let e = prey(Some("9")).unwrap_err();
        assert!(e.message.starts_with("--prey: "), "{}", e.message);
    }
}
