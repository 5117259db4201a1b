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
    /// The line around the place, at most [`Diagnostic::EXCERPT`] characters of it, with `…`
    /// where it was cut.
    pub excerpt: String,
    /// The excerpt's character under which the caret goes (0-based).
    pub caret: usize,
}

impl Diagnostic {
    /// The most characters of the line a diagnostic shows: a line can be a whole file long.
    pub const EXCERPT: usize = 120;

    /// The diagnostic at byte `span` of `text` (1-based line and character column).
    pub fn at(file: &str, text: &str, span: Option<Range<usize>>, message: impl Into<String>) -> Diagnostic {
        let offset = text.floor_char_boundary(span.map_or(0, |s| s.start));
        let before = &text[..offset];
        let line = before.matches('\n').count() + 1;
        let line_start = before.rfind('\n').map_or(0, |i| i + 1);
        let column = text[line_start..offset].chars().count() + 1;
        let whole = text[line_start..].lines().next().unwrap_or("");
        let (excerpt, caret) = excerpt(whole, column - 1);
        Diagnostic { file: file.to_string(), line, column, message: abridged(message.into()), excerpt, caret }
    }

    fn render(&self) -> String {
        let caret = format!("{}^", " ".repeat(self.caret));
        format!("{}:{}:{}: {}\n    {}\n    {caret}", self.file, self.line, self.column, self.message, self.excerpt)
    }
}

/// At most [`Diagnostic::EXCERPT`] characters of `line` around its character `column`, marked
/// `…` where cut, and the column's place in them.
fn excerpt(line: &str, column: usize) -> (String, usize) {
    let length = line.chars().count();
    if length <= Diagnostic::EXCERPT {
        return (line.to_string(), column);
    }
    let first = column.saturating_sub(Diagnostic::EXCERPT / 2).min(length - Diagnostic::EXCERPT);
    let shown: String = line.chars().skip(first).take(Diagnostic::EXCERPT).collect();
    let before = if first > 0 { "…" } else { "" };
    let after = if first + Diagnostic::EXCERPT < length { "…" } else { "" };
    (format!("{before}{shown}{after}"), column - first + before.chars().count())
}

/// The most characters of a diagnostic's message: a parser's message may quote a value whole.
pub const MESSAGE: usize = 400;

/// `message`, its middle cut to keep it within [`MESSAGE`] characters: the start says what is
/// wrong, the end what was expected.
fn abridged(message: String) -> String {
    let length = message.chars().count();
    if length <= MESSAGE {
        return message;
    }
    let half = MESSAGE / 2 - 2;
    let head: String = message.chars().take(half).collect();
    let tail: String = message.chars().skip(length - half).collect();
    format!("{head} … {tail}")
}

/// `text` quoted for a message, cut to its first [`QUOTED`] characters when longer: a message
/// names a value, it does not repeat a file.
pub fn quoted(text: &str) -> String {
    match text.char_indices().nth(QUOTED) {
        None => format!("{text:?}"),
        Some((end, _)) => format!("{:?}… ({} characters)", &text[..end], text.chars().count()),
    }
}

/// The most characters of a value [`quoted`] shows.
pub const QUOTED: usize = 40;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_long_line_is_shown_around_the_place_with_the_caret_under_it() {
        let line = format!("x = {}oops{}", "1".repeat(500), "2".repeat(500));
        let text = format!("a = 1\n{line}\n");
        let at = text.find("oops").unwrap();
        let d = Diagnostic::at("f.toml", &text, Some(at..at + 4), "bad");
        assert_eq!((d.line, d.column), (2, 505));
        assert!(d.excerpt.starts_with('…') && d.excerpt.ends_with('…'), "{}", d.excerpt);
        assert_eq!(d.excerpt.chars().count(), Diagnostic::EXCERPT + 2);
        assert_eq!(d.excerpt.chars().skip(d.caret).take(4).collect::<String>(), "oops");
        let short = Diagnostic::at("f.toml", "a = §x\n", Some(6..7), "bad");
        assert_eq!((short.excerpt.as_str(), short.caret, short.column), ("a = §x", 5, 6));
        let end = Diagnostic::at("f.toml", &line, Some(line.len()..line.len()), "bad");
        assert!(end.excerpt.starts_with('…') && !end.excerpt.ends_with('…'));
        assert_eq!(end.caret, Diagnostic::EXCERPT + 1);
    }

    #[test]
    fn a_long_message_keeps_its_start_and_end() {
        let message = format!("invalid type: string \"{}\", expected f64", "(".repeat(10_000));
        let d = Diagnostic::at("f.toml", "x = 1\n", Some(4..5), message);
        assert!(d.message.starts_with("invalid type: string \"((") && d.message.ends_with("\", expected f64"), "{}", d.message);
        assert!(d.message.chars().count() <= MESSAGE);
    }

    #[test]
    fn a_quoted_value_is_cut() {
        assert_eq!(quoted("abc"), "\"abc\"");
        let long = quoted(&"é".repeat(1000));
        assert!(long.ends_with("… (1000 characters)") && long.chars().count() < 70, "{long}");
    }
}
