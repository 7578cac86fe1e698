//! Quoting untrusted text in messages. Every error of a format (`src/formats/`), of
//! the configuration's fields and of the command line that repeats what it was given
//! quotes it through [`quoted`] (or [`shown`]): at most [`QUOTED_CHARS`] characters,
//! then `…` and how long the text was, with control characters (an ESC that would
//! recolour a terminal, a newline that would forge a second line, bidirectional
//! overrides that would reorder the message) written as `\u{..}`. So a 2 MB field
//! gives a line of about a hundred characters, and a message is one line of plain
//! text whatever it quotes.

/// The most characters of a quoted text a message shows.
pub const QUOTED_CHARS: usize = 80;

/// Whether `c` is written as an escape: control characters, and the invisible ones
/// that change how the text around them reads (line and paragraph separators,
/// bidirectional marks, embeddings, overrides and isolates, the byte-order mark).
fn hidden(c: char) -> bool {
    c.is_control()
        || matches!(
            c,
            '\u{200b}'..='\u{200f}' | '\u{2028}'..='\u{202e}' | '\u{2060}'..='\u{2069}' | '\u{feff}'
        )
}

/// `text` as a message shows it, without quotes: control and invisible characters as
/// `\u{..}`, and past [`QUOTED_CHARS`] characters of that, `…` and the text's length.
pub fn shown(text: &str) -> String {
    shown_within(text, QUOTED_CHARS)
}

/// [`shown`] with another limit, for texts that are messages themselves (a JSON
/// parser's, which may quote its input in turn).
pub fn shown_within(text: &str, limit: usize) -> String {
    let mut out = String::new();
    let mut used = 0;
    for (i, c) in text.chars().enumerate() {
        let piece = if hidden(c) {
            format!("\\u{{{:x}}}", u32::from(c))
        } else {
            c.to_string()
        };
        let width = piece.chars().count();
        if used + width > limit {
            let total = text.chars().count();
            out.push_str(&format!("… ({} more of {total} characters)", total - i));
            return out;
        }
        used += width;
        out.push_str(&piece);
    }
    out
}

/// `text` in single quotes, as [`shown`] writes it: `'abc'`, `'\u{1b}[31m'`,
/// `'xxxx…… (1999920 more of 2000000 characters)'`.
pub fn quoted(text: &str) -> String {
    format!("'{}'", shown(text))
}

/// The most characters [`number`] writes a number in plainly; longer ones are written
/// in exponent form.
pub const NUMBER_CHARS: usize = 20;

/// A number as a message shows it: as `{}` writes it when that is at most
/// [`NUMBER_CHARS`] characters, else in exponent form (`1e308`, not 309 digits), so a
/// number read from outside never makes a message long.
pub fn number(x: f64) -> String {
    let plain = format!("{x}");
    if plain.len() <= NUMBER_CHARS {
        plain
    } else {
        format!("{x:e}")
    }
}

/// "; did you mean 'x'?" for the name of `names` closest to a misspelt `name`, or
/// nothing when the closest is more than a third of the name away (a guess, not a typo fix).
pub fn did_you_mean<S: AsRef<str>>(name: &str, names: &[S]) -> String {
    let best = names
        .iter()
        .map(|n| (edit_distance(name, n.as_ref()), n.as_ref()))
        .min_by_key(|(d, _)| *d);
    match best {
        Some((d, n)) if d <= (name.len() / 3).max(2) => format!("; did you mean '{n}'?"),
        _ => String::new(),
    }
}

/// Levenshtein distance, for typo hints on a few dozen short names.
fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut diag = row[0];
        row[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let next = (diag + usize::from(ca != cb))
                .min(row[j] + 1)
                .min(row[j + 1] + 1);
            diag = row[j + 1];
            row[j + 1] = next;
        }
    }
    row[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_typo_is_hinted_and_a_guess_is_not() {
        assert_eq!(edit_distance("kitten", "sitting"), 3);
        assert_eq!(
            did_you_mean("populaton", &["population", "seed"]),
            "; did you mean 'population'?"
        );
        assert_eq!(did_you_mean("xyz", &["population"]), "");
    }

    #[test]
    fn numbers_are_short() {
        assert_eq!(number(2.5), "2.5");
        assert_eq!(number(-0.0), "-0");
        assert_eq!(number(1e308), "1e308");
        assert_eq!(number(-1.7976931348623157e308), "-1.7976931348623157e308");
        assert_eq!(number(1e-300), "1e-300");
        assert!(number(f64::MIN_POSITIVE).len() <= 24);
    }

    #[test]
    fn short_text_is_quoted_as_it_is() {
        assert_eq!(quoted("abc"), "'abc'");
        assert_eq!(quoted(""), "''");
        assert_eq!(quoted("Grüße, 北京"), "'Grüße, 北京'");
    }

    #[test]
    fn control_and_invisible_characters_are_escaped() {
        assert_eq!(quoted("\u{1b}[31mred"), "'\\u{1b}[31mred'");
        assert_eq!(quoted("a\nb\r\t"), "'a\\u{a}b\\u{d}\\u{9}'");
        assert_eq!(quoted("\u{202e}abc"), "'\\u{202e}abc'");
        assert_eq!(quoted("\u{0}"), "'\\u{0}'");
    }

    #[test]
    fn long_text_is_cut_to_the_limit() {
        let big = "x".repeat(2_000_000);
        let q = quoted(&big);
        assert!(q.chars().count() < 140, "{q}");
        assert!(q.contains("1999920 more of 2000000 characters"), "{q}");
        // Escapes count by what they show.
        let escapes = "\u{1b}".repeat(100);
        assert!(shown(&escapes).chars().count() < 130);
        assert_eq!(shown(&"y".repeat(80)), "y".repeat(80));
    }
}
