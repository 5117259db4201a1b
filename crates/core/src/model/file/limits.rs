//! How large a model file may be: each limit is checked before the file is read further, so no
//! file makes the reader exhaust memory or a small stack, and each is refused with its number.

use std::io::Read;
use std::ops::Range;
use std::path::Path;

use super::{Builder, File};
use crate::error::{Error, Result};

/// The largest model file, in bytes: a 1000-mass model is a few hundred kB.
pub const MAX_FILE: usize = 4 << 20;
/// The longest line, in bytes: a 1000-point table written on one line is about 20 kB.
pub const MAX_LINE: usize = 100_000;
/// The most coordinates: the exact engine works with dense matrices of twice as many states.
pub const MAX_COORDINATES: usize = 1000;
/// The most entries of each list: elements, points, parameters, roads.
pub const MAX_ENTRIES: usize = 10_000;
/// The most points of a force table.
pub const MAX_TABLE_POINTS: usize = 1000;

/// The text of the model file at `path`, read no further than [`MAX_FILE`].
pub fn read(path: &Path) -> Result<String> {
    let mut bytes = Vec::new();
    std::fs::File::open(path).and_then(|f| f.take(MAX_FILE as u64 + 1).read_to_end(&mut bytes)).map_err(|e| Error::io(path, e))?;
    if bytes.len() > MAX_FILE {
        return Err(Error::io(path, format!("larger than {MAX_FILE} bytes (4 MiB), the most a model file has")));
    }
    String::from_utf8(bytes).map_err(|e| Error::io(path, format!("not UTF-8 text: {e}")))
}

impl Builder<'_> {
    /// The file's size and each line's length within their limits, before TOML reads it.
    pub(super) fn check_text(&self) -> Result<()> {
        if self.text.len() > MAX_FILE {
            return Err(self.fail(None, format!("the file is {} bytes: a model file has at most {MAX_FILE} (4 MiB)", self.text.len())));
        }
        let mut line_start = 0;
        for line in self.text.split_inclusive('\n') {
            if line.len() > MAX_LINE {
                let end = line_start + line.floor_char_boundary(MAX_LINE);
                return Err(self.fail(Some(end..end), format!("this line is {} bytes: lines have at most {MAX_LINE}", line.len())));
            }
            line_start += line.len();
        }
        Ok(())
    }

    /// Each list within its limit, refused at its first entry beyond it.
    pub(super) fn check_sizes(&self, file: &File) -> Result<()> {
        let beyond = |what: &str, count: usize, limit: usize, span: Option<Range<usize>>| match count > limit {
            true => Err(self.fail(span, format!("{count} {what}: a model has at most {limit}"))),
            false => Ok(()),
        };
        beyond("[[coordinates]]", file.coordinates.len(), MAX_COORDINATES, file.coordinates.get(MAX_COORDINATES).map(|c| c.body.span()))?;
        beyond("[[elements]]", file.elements.len(), MAX_ENTRIES, file.elements.get(MAX_ENTRIES).map(|e| e.name.span()))?;
        beyond("[[parameters]]", file.parameters.len(), MAX_ENTRIES, file.parameters.get(MAX_ENTRIES).map(|p| p.name.span()))?;
        beyond("[[points]]", file.points.len(), MAX_ENTRIES, file.points.get(MAX_ENTRIES).map(|p| p.name.span()))?;
        beyond("[[roads]]", file.roads.len(), MAX_ENTRIES, file.roads.get(MAX_ENTRIES).map(|r| r.name.span()))
    }
}
