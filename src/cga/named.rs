//! The closed sets of named values (a run's modes, a population's roles, the
//! processor's levels): one way to read a name back, and one way to list the names
//! a message offers instead.

/// The value of `all` whose `name` is `text`; else `text` quoted, for the message
/// that says which names there are.
pub fn parse<T: Copy>(all: &[T], name: fn(T) -> &'static str, text: &str) -> Result<T, String> {
    all.iter()
        .copied()
        .find(|&value| name(value) == text)
        .ok_or_else(|| crate::quote::quoted(text))
}

/// `names` as a sentence lists them: `predator or prey`, `predator, prey or coevolve`.
pub fn listed<'a>(names: impl IntoIterator<Item = &'a str>) -> String {
    let names: Vec<&str> = names.into_iter().collect();
    match names.split_last() {
        Some((last, [])) => last.to_string(),
        Some((last, rest)) => format!("{} or {last}", rest.join(", ")),
        None => String::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Clone, Copy, Debug, PartialEq)]
    enum Colour {
        Red,
        Green,
    }

    fn colour_name(c: Colour) -> &'static str {
        match c {
            Colour::Red => "red",
            Colour::Green => "green",
        }
    }

    #[test]
    fn a_name_reads_back_to_its_value_and_any_other_text_is_quoted() {
        let all = [Colour::Red, Colour::Green];
        assert_eq!(parse(&all, colour_name, "green"), Ok(Colour::Green));
        assert_eq!(parse(&all, colour_name, "Green"), Err("'Green'".into()));
        assert_eq!(parse(&all, colour_name, "\n"), Err("'\\u{a}'".into()));
    }

    #[test]
    fn names_are_listed_as_a_sentence_lists_them() {
        assert_eq!(listed([]), "");
        assert_eq!(listed(["auto"]), "auto");
        assert_eq!(listed(["predator", "prey"]), "predator or prey");
        assert_eq!(
            listed(["predator", "prey", "coevolve"]),
            "predator, prey or coevolve"
        );
    }
}
