//! What a run file's text says it is, read first so that other JSON gets a plain answer
//! ([`RunFile::parse`](super::RunFile::parse)): its `"format"` and `"version"`, whatever
//! JSON they hold, and nothing else kept. The rest of the text is checked as JSON but not
//! built into values, so a hostile text of 26 million array elements or 17 million empty
//! objects costs no memory and is refused in a fraction of the time.

use serde::de::{Deserialize, Deserializer, IgnoredAny, MapAccess, SeqAccess, Visitor};
use serde_json::Value;
use std::borrow::Cow;
use std::fmt;

/// The `"format"` and `"version"` of a JSON object (none for any other JSON).
#[derive(Debug, Default, PartialEq)]
pub(super) struct Head {
    pub format: Option<Value>,
    pub version: Option<Value>,
}

impl<'de> Deserialize<'de> for Head {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Head, D::Error> {
        d.deserialize_any(HeadVisitor)
    }
}

struct HeadVisitor;

impl<'de> Visitor<'de> for HeadVisitor {
    type Value = Head;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "any JSON value")
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Head, A::Error> {
        let mut head = Head::default();
        // A repeated key: the last one counts, as when the text is read into values.
        while let Some(key) = map.next_key::<Cow<'de, str>>()? {
            match key.as_ref() {
                "format" => head.format = Some(map.next_value()?),
                "version" => head.version = Some(map.next_value()?),
                _ => {
                    map.next_value::<IgnoredAny>()?;
                }
            }
        }
        Ok(head)
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Head, A::Error> {
        while seq.next_element::<IgnoredAny>()?.is_some() {}
        Ok(Head::default())
    }

    fn visit_bool<E>(self, _: bool) -> Result<Head, E> {
        Ok(Head::default())
    }
    fn visit_i64<E>(self, _: i64) -> Result<Head, E> {
        Ok(Head::default())
    }
    fn visit_u64<E>(self, _: u64) -> Result<Head, E> {
        Ok(Head::default())
    }
    fn visit_f64<E>(self, _: f64) -> Result<Head, E> {
        Ok(Head::default())
    }
    fn visit_str<E>(self, _: &str) -> Result<Head, E> {
        Ok(Head::default())
    }
    fn visit_unit<E>(self) -> Result<Head, E> {
        Ok(Head::default())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn head(text: &str) -> Result<Head, String> {
        serde_json::from_str(text).map_err(|e| e.to_string())
    }

    #[test]
    fn it_reads_the_format_and_version_of_an_object_and_nothing_else() {
        let h =
            head(r#"{"trials": [[1, {"a": null}]], "version": 2, "format": "x", "format": "y"}"#);
        assert_eq!(
            h,
            Ok(Head {
                format: Some(Value::from("y")),
                version: Some(Value::from(2)),
            })
        );
        for other in ["[0, 0, {}]", "3", "\"text\"", "null", "true", "{}"] {
            assert_eq!(head(other), Ok(Head::default()), "{other}");
        }
        let e = head("{\"format\": ").unwrap_err();
        assert!(e.starts_with("EOF while parsing a value"), "{e}");
        assert!(head("[0, 0,]").is_err(), "still checked as JSON");
    }
}
