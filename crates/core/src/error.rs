//! The library's error type. Its messages are what the FMI log and the command line print, so
//! each names the thing that was wrong and, where it helps, what to change.

use std::ops::Range;

#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum Error {
    /// A parameter value outside its physical range.
    #[error("{name} = {value} is not physical: it must be finite and {bound}")]
    NotPhysical { name: String, value: f64, bound: &'static str },
    /// A value that must be finite and is not.
    #[error("{what} = {value} is not finite")]
    NotFinite { what: String, value: f64 },
    /// A parameter set whose system matrices are not finite (e.g. a mass that underflows).
    #[error("{0} gives a system matrix that is not finite")]
    SingularSystem(String),
    /// A step that cannot be taken to full accuracy, or whose result is not finite.
    #[error("{0}")]
    Step(String),
    /// A model file that cannot be made into an FMU: where, and what to change.
    #[error("{}", .0.render())]
    ModelFile(Box<Diagnostic>),
    /// An analysis that has no finite answer for this model.
    #[error("{0}")]
    NoSolution(String),
    /// A file that cannot be read or written.
    #[error("{path}: {message}")]
    Io { path: String, message: String },
    /// An argument or a call that is not allowed; the message says which and why.
    #[error("{0}")]
    Invalid(String),
    /// A unit's function (an FMU's C function) that failed. Boxed: a `Result` of this type is
    /// what the FMU's per-step calls return, and its `Ok` stays a one-byte tag that way.
    #[error("{0}")]
    Call(Box<FailedCall>),
}

/// A failed call of a unit's function: the unit, the function, the status it returned (none
/// when it made no instance) and what the unit logged.
#[derive(Clone, Debug, PartialEq)]
pub struct FailedCall {
    pub unit: String,
    pub function: String,
    pub status: Option<u32>,
    pub message: String,
}

impl std::fmt::Display for FailedCall {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        let FailedCall { unit, function, status, message } = self;
        match status {
            Some(status) => write!(f, "{unit} {function} returned status {status}: {message}"),
            None => write!(f, "{unit}: {function} failed: {message}"),
        }
    }
}

pub type Result<T, E = Error> = std::result::Result<T, E>;

impl Error {
    pub fn io(path: impl AsRef<std::path::Path>, error: impl std::fmt::Display) -> Error {
        Error::Io { path: path.as_ref().display().to_string(), message: error.to_string() }
    }
}

impl From<String> for Error {
    fn from(message: String) -> Error {
        Error::Invalid(message)
    }
}

impl From<&str> for Error {
    fn from(message: &str) -> Error {
        Error::Invalid(message.to_string())
    }
}

/// A problem at a place in a text file, reported as `file:line:column: message` with the line
/// and a caret under the place.
#[derive(Clone, Debug, PartialEq)]
pub struct Diagnostic {
    pub file: String,
    pub line: usize,
    pub column: usize,
    pub message: String,
    /// The text of the line, shown with a caret under the place.
    pub excerpt: String,
}

impl Diagnostic {
    /// The diagnostic at byte `span` of `text` (1-based line and character column).
    pub fn at(file: &str, text: &str, span: Option<Range<usize>>, message: impl Into<String>) -> Diagnostic {
        let offset = span.map_or(0, |s| s.start.min(text.len()));
        let before = &text[..offset];
        let line = before.matches('\n').count() + 1;
        let line_start = before.rfind('\n').map_or(0, |i| i + 1);
        let column = text[line_start..offset].chars().count() + 1;
        let excerpt = text[line_start..].lines().next().unwrap_or("").to_string();
        Diagnostic { file: file.to_string(), line, column, message: message.into(), excerpt }
    }

    fn render(&self) -> String {
        let caret = format!("{}^", " ".repeat(self.column.saturating_sub(1)));
        format!("{}:{}:{}: {}\n    {}\n    {caret}", self.file, self.line, self.column, self.message, self.excerpt)
    }
}
