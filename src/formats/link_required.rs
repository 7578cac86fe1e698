//! A link where one is required (`cga … --link`): the page reads text that is no link
//! at all (its own `#main` anchor) as no link, the command line refuses it.

use super::link::{Link, LinkError, LinkProblem};

impl Link {
    /// Parses text given where a link is required (`cga … --link`): as [`Link::parse`],
    /// but what it reads as no link at all (an empty text, the page's own `#main`,
    /// `seed42`, `seed:42`) is refused, as is a link that names neither a run nor a
    /// predator.
    pub fn parse_required(text: &str) -> Result<Link, LinkError> {
        let link = Link::parse(text)?;
        if link.is_empty() {
            let fragment = text.split_once('#').map_or(text, |(_, after)| after);
            return Err(LinkError(vec![LinkProblem::NotALink {
                text: fragment.to_string(),
            }]));
        }
        Ok(link)
    }
}
