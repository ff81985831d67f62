//! The library's error type.
//!
//! Errors are typed here and friendly in the CLI: every variant's `Display`
//! is one sentence that names what went wrong and where (a file, a line, a
//! key path), so the command-line program can print it as it is.

use std::fmt;
use std::path::PathBuf;

/// Where in a scene file something went wrong.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Location {
    /// The scene file.
    pub file: PathBuf,
    /// 1-based line, when known.
    pub line: Option<usize>,
    /// Dotted key path such as `objects[0].texture`, when known.
    pub key: Option<String>,
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.file.display())?;
        if let Some(line) = self.line {
            write!(f, ", line {line}")?;
        }
        if let Some(key) = &self.key {
            write!(f, ", key `{key}`")?;
        }
        Ok(())
    }
}

/// Everything that can go wrong in baft.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A file could not be read or written.
    #[error("{}: {source}", path.display())]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    /// An image file could not be decoded or encoded.
    #[error("{}: {message}", path.display())]
    Image { path: PathBuf, message: String },
    /// A model file (OBJ, MTL, glTF) is malformed; `at` is a line (`line 12`)
    /// or a JSON path (`meshes[0].primitives[1]`) when known.
    #[error("{}{}: {message}", path.display(), at.as_ref().map(|a| format!(", {a}")).unwrap_or_default())]
    Mesh {
        path: PathBuf,
        at: Option<String>,
        message: String,
    },
    /// A scene file is malformed or refers to something that does not exist.
    #[error("{location}: {message}")]
    Scene { location: Location, message: String },
    /// A request exceeds a limit (image size, texture size, mip levels).
    #[error("{0}")]
    Limits(String),
    /// A parameter is out of its valid range (a GL `INVALID_VALUE`).
    #[error("{0}")]
    Parameter(String),
}

impl Error {
    pub(crate) fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Error::Io {
            path: path.into(),
            source,
        }
    }

    pub(crate) fn image(path: impl Into<PathBuf>, message: impl Into<String>) -> Self {
        Error::Image {
            path: path.into(),
            message: message.into(),
        }
    }
}

/// `Result` with baft's [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
