//! Where a key of a scene file is: key paths and their line numbers.
//!
//! Errors found after parsing (an unknown texture name, a missing file, a
//! value out of range) carry the [`KeyPath`] of the offending value; the
//! line is found by walking the same path through a span-keeping parse of
//! the file (`toml::de::DeTable`).

use std::fmt;
use std::path::Path;

use crate::error::{Error, Location};

/// One step of a key path.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Segment {
    Key(String),
    Index(usize),
}

/// A path such as `objects[0].blocks[1].texture`.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct KeyPath(Vec<Segment>);

impl KeyPath {
    pub fn root() -> Self {
        KeyPath(Vec::new())
    }

    /// This path extended by key `k`.
    pub fn key(&self, k: &str) -> Self {
        let mut p = self.clone();
        p.0.push(Segment::Key(k.to_string()));
        p
    }

    /// This path extended by index `i`.
    pub fn index(&self, i: usize) -> Self {
        let mut p = self.clone();
        p.0.push(Segment::Index(i));
        p
    }

    pub fn segments(&self) -> &[Segment] {
        &self.0
    }

    pub(crate) fn from_serde(path: &serde_path_to_error::Path) -> Self {
        use serde_path_to_error::Segment as S;
        KeyPath(
            path.iter()
                .filter_map(|s| match s {
                    S::Seq { index } => Some(Segment::Index(*index)),
                    S::Map { key } => Some(Segment::Key(key.clone())),
                    S::Enum { variant } => Some(Segment::Key(variant.clone())),
                    S::Unknown => None,
                })
                .collect(),
        )
    }
}

impl fmt::Display for KeyPath {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, s) in self.0.iter().enumerate() {
            match s {
                Segment::Key(k) if i == 0 => write!(f, "{k}")?,
                Segment::Key(k) => write!(f, ".{k}")?,
                Segment::Index(n) => write!(f, "[{n}]")?,
            }
        }
        Ok(())
    }
}

/// A scene file's text, for turning key paths and byte offsets into lines.
pub struct Source<'a> {
    pub file: &'a Path,
    pub text: &'a str,
}

impl Source<'_> {
    /// The 1-based line of byte offset `at`.
    pub fn line_of(&self, at: usize) -> usize {
        let at = at.min(self.text.len());
        self.text.as_bytes()[..at]
            .iter()
            .filter(|&&b| b == b'\n')
            .count()
            + 1
    }

    /// The line where the value at `path` is written, or the nearest
    /// enclosing key that exists.
    pub fn line_of_path(&self, path: &KeyPath) -> Option<usize> {
        let doc = toml::de::DeTable::parse(self.text).ok()?;
        let mut span = doc.span();
        let mut table = Some(doc.get_ref());
        let mut value: Option<&toml::Spanned<toml::de::DeValue<'_>>> = None;
        for seg in path.segments() {
            let next = match (seg, table, value) {
                (Segment::Key(k), Some(t), _) => t.get(k.as_str()),
                (Segment::Index(i), _, Some(v)) => v.get_ref().get(*i),
                _ => None,
            };
            let Some(next) = next else { break };
            span = next.span();
            value = Some(next);
            table = next.get_ref().as_table();
        }
        Some(self.line_of(span.start))
    }

    /// An error at `path` with `message`.
    pub fn error(&self, path: &KeyPath, message: impl Into<String>) -> Error {
        let key = path.to_string();
        Error::Scene {
            location: Location {
                file: self.file.to_path_buf(),
                line: self.line_of_path(path),
                key: (!key.is_empty()).then_some(key),
            },
            message: message.into(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_find_their_lines() {
        let text = "[output]\nsize = [1, 2]\n\n[[objects]]\ntexture = \"a\"\n[[objects]]\n\
                    blocks = [\n  { primitive = \"quads\" },\n  { primitive = \"x\" },\n]\n";
        let src = Source {
            file: Path::new("s.toml"),
            text,
        };
        let p = KeyPath::root().key("output").key("size");
        assert_eq!(src.line_of_path(&p), Some(2));
        let p = KeyPath::root()
            .key("objects")
            .index(1)
            .key("blocks")
            .index(1)
            .key("primitive");
        assert_eq!(p.to_string(), "objects[1].blocks[1].primitive");
        assert_eq!(src.line_of_path(&p), Some(9));
        // A key that is not there: the nearest enclosing one.
        let p = KeyPath::root().key("objects").index(0).key("cube");
        assert_eq!(src.line_of_path(&p), Some(4));
    }
}
