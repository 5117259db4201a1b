//! Measured road profiles read from files: CSV (`distance,left[,right]` in m, an optional header
//! line, `#` comments) and ASAM OpenCRG in its formatted text layouts (`LRFI`, `LDFI` and their
//! packed `KRFI`, `KDFI` forms) with a straight reference line. Every problem is reported with
//! the file and line.
//!
//! OpenCRG is read here rather than with the `opencrg` crate: that crate keeps elevations in
//! f32 (a 7-digit profile would not reproduce an LDFI file's values, nor a CSV's), fills missing
//! values silently by default, and is at version 0.0.2. The part needed — a header of
//! `key = value` blocks and fixed-width records — is short; curved reference lines, binary
//! layouts and the modifier blocks are refused with a message rather than half supported.

use std::path::Path;
use std::sync::Arc;

use super::{Grid, Samples};
use crate::error::{Error, Result, quoted};

/// A measured surface: elevations along the road (`u`) at one or more lateral positions.
#[derive(Clone, Debug, PartialEq)]
pub struct Measured {
    pub distances: Grid,
    /// Lateral position of each long section, m, positive to the left, ascending; a CSV's
    /// left and right columns have none and are taken as they are.
    pub lateral: Option<Vec<f64>>,
    /// One elevation column per long section (CSV: left, then right if given).
    pub sections: Vec<Vec<f64>>,
}

fn at(path: &Path, line: usize, message: impl std::fmt::Display) -> Error {
    Error::Invalid(format!("{}:{line}: {message}", path.display()))
}

/// The largest road file, in bytes: 100 km at 1 cm is about 2.5 GB in CSV, so a file this size
/// is a long measured road, not a mistake to fill the memory with.
pub const MAX_FILE: u64 = 1 << 30;
/// The longest line, in bytes: a CSV row or an OpenCRG record line holds a few dozen.
pub const MAX_LINE: usize = 10_000;
/// The most elevations in a file, over all its long sections (10⁸: 80 MB of f64 per 10⁷).
pub const MAX_VALUES: usize = 100_000_000;

impl Measured {
    /// Reads an OpenCRG file (its first non-blank line starts with `$`) or a CSV file.
    pub fn read(path: &Path) -> Result<Measured> {
        let size = std::fs::metadata(path).map_err(|e| Error::io(path, e))?.len();
        if size > MAX_FILE {
            return Err(Error::io(path, format!("{size} bytes: a road file has at most {MAX_FILE} (1 GiB)")));
        }
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        if let Some(k) = text.split('\n').position(|l| l.len() > MAX_LINE) {
            return Err(at(path, k + 1, format!("this line is longer than {MAX_LINE} bytes, the most a road file's line has")));
        }
        if text.lines().find(|l| !l.trim().is_empty()).is_some_and(|l| l.starts_with('$')) { crg(path, &text) } else { csv(path, &text) }
    }

    /// The left and right track profiles of a car whose wheels are `track` apart, centred on
    /// the reference line (OpenCRG) or on the file's two columns (CSV).
    pub fn profiles(&self, track: f64) -> (Arc<Samples>, Arc<Samples>) {
        let profile = |values: Vec<f64>| Arc::new(Samples { distances: self.distances.clone(), values, periodic: false });
        match &self.lateral {
            None => {
                let left = profile(self.sections[0].clone());
                let right = self.sections.get(1).map_or_else(|| left.clone(), |r| profile(r.clone()));
                (left, right)
            }
            Some(v) => (profile(self.across(v, 0.5 * track)), profile(self.across(v, -0.5 * track))),
        }
    }

    /// The long section at lateral position `y`, linear between the measured ones and level
    /// beyond the outermost (so a single one is the whole surface).
    fn across(&self, v: &[f64], y: f64) -> Vec<f64> {
        if v.len() == 1 {
            return self.sections[0].clone();
        }
        let k = v.partition_point(|&x| x <= y).clamp(1, v.len() - 1);
        let w = ((y - v[k - 1]) / (v[k] - v[k - 1])).clamp(0.0, 1.0);
        self.sections[k - 1].iter().zip(&self.sections[k]).map(|(a, b)| a + w * (b - a)).collect()
    }
}

/// Distances that rise strictly, checked row by row.
fn check_rising(path: &Path, distances: &[f64], lines: &[usize]) -> Result<()> {
    for (k, pair) in distances.windows(2).enumerate() {
        if pair[1] <= pair[0] {
            return Err(at(
                path,
                lines[k + 1],
                format!("distance {} does not exceed the previous {}: distances must rise", pair[1], pair[0]),
            ));
        }
    }
    Ok(())
}

fn csv(path: &Path, text: &str) -> Result<Measured> {
    let mut reader = ::csv::ReaderBuilder::new()
        .has_headers(false)
        .comment(Some(b'#'))
        .flexible(true)
        .trim(::csv::Trim::All)
        .from_reader(text.as_bytes());
    let (mut distances, mut left, mut right, mut lines) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for (k, record) in reader.records().enumerate() {
        let record = record.map_err(|e| at(path, e.position().map_or(0, |p| p.line() as usize), e))?;
        let line = record.position().map_or(0, |p| p.line() as usize);
        if record.iter().all(str::is_empty) {
            continue;
        }
        let numbers: Vec<Option<f64>> = record.iter().map(|f| f.parse::<f64>().ok().filter(|v| v.is_finite())).collect();
        // A first line of names is a header.
        if k == 0 && numbers.iter().all(Option::is_none) {
            continue;
        }
        if !(2..=3).contains(&record.len()) {
            return Err(at(path, line, format!("{} columns: expected distance,left or distance,left,right", record.len())));
        }
        if let Some(bad) = numbers.iter().position(Option::is_none) {
            return Err(at(path, line, format!("{} is not a finite number (column {})", quoted(&record[bad]), bad + 1)));
        }
        if !right.is_empty() && record.len() == 2 || right.is_empty() && record.len() == 3 && !left.is_empty() {
            return Err(at(path, line, "every row must have the same columns (a right track on all of them or on none)"));
        }
        if (distances.len() + 1) * record.len().saturating_sub(1) > MAX_VALUES {
            return Err(at(path, line, format!("more than {MAX_VALUES} elevations: a road file has at most {MAX_VALUES}")));
        }
        distances.push(numbers[0].expect("checked"));
        left.push(numbers[1].expect("checked"));
        if let Some(r) = numbers.get(2) {
            right.push(r.expect("checked"));
        }
        lines.push(line);
    }
    if distances.len() < 2 {
        return Err(at(path, lines.last().copied().unwrap_or(1), "a profile needs at least two rows of distance,left[,right]"));
    }
    check_rising(path, &distances, &lines)?;
    let mut sections = vec![left];
    if !right.is_empty() {
        sections.push(right);
    }
    Ok(Measured { distances: Grid::Listed(distances), lateral: None, sections })
}

/// A channel of an OpenCRG data record.
enum Channel {
    Distance,
    /// A long section at a lateral position, or numbered from the right.
    Section(SectionAt),
}

enum SectionAt {
    Position(f64),
    Number(usize),
}

/// How a data record is laid out: an L (long) record starts on a new line and fills whole
/// lines; fields are `width` characters (10 for single, 20 for double precision).
#[derive(Clone, Copy)]
struct DataLayout {
    long: bool,
    width: usize,
}

/// What the header blocks before the `$$$$` line define.
#[derive(Default)]
struct Header {
    /// The `$ROAD_CRG` values: key in upper case, value and line.
    values: Vec<(String, f64, usize)>,
    layout: Option<DataLayout>,
    /// The `D:` channels, in the order of a record's fields.
    channels: Vec<Channel>,
    /// The reference line's `u` of a `U:` channel, not in the records.
    independent: Option<Grid>,
}

/// A data record's values and the line it starts on.
type Record = (Vec<f64>, usize);

fn crg(path: &Path, text: &str) -> Result<Measured> {
    let lines: Vec<&str> = text.lines().collect();
    let (header, data_start) = header(path, &lines)?;
    let data_start = data_start.ok_or_else(|| at(path, lines.len(), "no $$$$ line before the data records"))?;
    let layout = header.layout.ok_or_else(|| at(path, data_start, "no #:LRFI (or LDFI, KRFI, KDFI) layout in $KD_Definition"))?;
    let sections = header.sections(path, data_start)?;
    let records = records(path, &lines, data_start, layout, header.channels.len())?;
    let distances = header.distances(path, data_start, &records)?;
    let lateral = sections.iter().map(|s| s.0).collect();
    let sections = sections.iter().map(|&(_, c)| records.iter().map(|r| r.0[c]).collect()).collect();
    Ok(Measured { distances, lateral: Some(lateral), sections })
}

/// The header blocks, and the index of the first line after `$$$$` if there is one.
fn header(path: &Path, lines: &[&str]) -> Result<(Header, Option<usize>)> {
    let mut header = Header::default();
    let mut block = "";
    for (k, raw) in lines.iter().enumerate() {
        let line = k + 1;
        if raw.starts_with("$$$$") {
            return Ok((header, Some(k + 1)));
        }
        if raw.starts_with('$') {
            block = raw.strip_prefix('$').and_then(|b| b.split_whitespace().next()).unwrap_or("");
            continue;
        }
        // `!` starts a comment in the header, `*` a comment line.
        let content = raw.split('!').next().unwrap_or("").trim();
        if content.is_empty() || content.starts_with('*') {
            continue;
        }
        match block.to_ascii_uppercase().as_str() {
            "ROAD_CRG" => header.values.push(road_value(path, line, content)?),
            "KD_DEFINITION" => header.define(path, line, content)?,
            "ROAD_CRG_MODS" | "ROAD_CRG_OPTS" | "ROAD_CRG_FILE" | "ROAD_CRG_MPRO" => {
                return Err(at(path, line, format!("the ${block} block is not supported: give the final elevations")));
            }
            _ => {}
        }
    }
    Ok((header, None))
}

/// A `KEY = VALUE` line of `$ROAD_CRG`.
fn road_value(path: &Path, line: usize, content: &str) -> Result<(String, f64, usize)> {
    let (key, value) =
        content.split_once('=').ok_or_else(|| at(path, line, format!("expected KEY = VALUE in $ROAD_CRG, found {}", quoted(content))))?;
    let value: f64 = value
        .trim()
        .parse()
        .ok()
        .filter(|v: &f64| v.is_finite())
        .ok_or_else(|| at(path, line, format!("{} is not a finite number", quoted(value.trim()))))?;
    Ok((key.trim().to_ascii_uppercase(), value, line))
}

/// The data records after `$$$$`, `fields` values each; at least two.
fn records(path: &Path, lines: &[&str], data_start: usize, layout: DataLayout, fields: usize) -> Result<Vec<Record>> {
    let DataLayout { long, width } = layout;
    let mut records: Vec<Record> = Vec::new();
    let mut pending: Vec<f64> = Vec::new();
    let mut record_line = data_start + 1;
    for (k, raw) in lines.iter().enumerate().skip(data_start) {
        let line = k + 1;
        let raw = raw.trim_end_matches('\r');
        if raw.trim().is_empty() {
            continue;
        }
        if pending.is_empty() {
            record_line = line;
        }
        let bytes = raw.as_bytes();
        for chunk in bytes.chunks(width) {
            let field = std::str::from_utf8(chunk).unwrap_or("");
            if field.trim().is_empty() && chunk.len() < width {
                continue;
            }
            let number = field.trim().replace(['d', 'D'], "e");
            let v: f64 = number.parse().ok().filter(|v: &f64| v.is_finite()).ok_or_else(|| {
                at(
                    path,
                    line,
                    format!("{} is not a finite elevation (missing values are not filled here: complete the file)", quoted(field.trim())),
                )
            })?;
            pending.push(v);
            if (records.len() + 1) * fields > MAX_VALUES {
                return Err(at(path, line, format!("more than {MAX_VALUES} values: a road file has at most {MAX_VALUES}")));
            }
            if pending.len() == fields {
                records.push((std::mem::take(&mut pending), record_line));
                if long {
                    break;
                }
            }
        }
        if long && !pending.is_empty() && !pending.len().is_multiple_of(80 / width) {
            return Err(at(path, line, format!("a record line of the L layout holds {} fields of {width} characters", 80 / width)));
        }
    }
    if !pending.is_empty() {
        return Err(at(path, lines.len(), format!("the last record has {} of {fields} values", pending.len())));
    }
    if records.len() < 2 {
        return Err(at(path, lines.len(), "a profile needs at least two records"));
    }
    Ok(records)
}

impl Header {
    /// A line of `$KD_Definition`: the data layout or a channel.
    fn define(&mut self, path: &Path, line: usize, content: &str) -> Result<()> {
        if let Some(code) = content.strip_prefix("#:") {
            let code = code.trim().get(..4).unwrap_or(code.trim()).to_ascii_uppercase();
            let (long, width) = match code.as_str() {
                "LRFI" => (true, 10),
                "LDFI" => (true, 20),
                "KRFI" => (false, 10),
                "KDFI" => (false, 20),
                other => {
                    return Err(at(
                        path,
                        line,
                        format!("data layout #:{other} is not read: use the formatted text layouts LRFI, LDFI, KRFI or KDFI"),
                    ));
                }
            };
            self.layout = Some(DataLayout { long, width });
        } else if let Some(definition) = content.strip_prefix("D:") {
            self.channels.push(channel(path, line, definition)?);
        } else if let Some(definition) = content.strip_prefix("U:") {
            self.independent = Some(uniform(path, line, definition)?);
        } else {
            return Err(at(
                path,
                line,
                format!("expected #:LAYOUT, D:channel,unit or U:channel,unit,start,increment in $KD_Definition, found {}", quoted(content)),
            ));
        }
        Ok(())
    }

    /// A `$ROAD_CRG` value and its line.
    fn value(&self, key: &str) -> Option<(f64, usize)> {
        self.values.iter().find(|(k, _, _)| k == key).map(|(_, v, l)| (*v, *l))
    }

    /// The lateral positions of the long sections, ascending, with their fields in a record.
    fn sections(&self, path: &Path, data_start: usize) -> Result<Vec<(f64, usize)>> {
        let mut sections: Vec<(f64, usize)> = Vec::new();
        for (column, c) in self.channels.iter().enumerate() {
            if let Channel::Section(at_v) = c {
                let v = match at_v {
                    SectionAt::Position(v) => *v,
                    SectionAt::Number(n) => {
                        let right = self
                            .value("LONG_SECTION_V_RIGHT")
                            .ok_or_else(|| at(path, data_start, "numbered long sections need LONG_SECTION_V_RIGHT"))?
                            .0;
                        let increment = self
                            .value("LONG_SECTION_V_INCREMENT")
                            .ok_or_else(|| at(path, data_start, "numbered long sections need LONG_SECTION_V_INCREMENT"))?
                            .0;
                        right + (*n as f64 - 1.0) * increment
                    }
                };
                sections.push((v, column));
            }
        }
        if sections.is_empty() {
            return Err(at(path, data_start, "no long section (D:long section ...) is defined"));
        }
        sections.sort_by(|a, b| a.0.total_cmp(&b.0));
        if sections.windows(2).any(|w| w[1].0 <= w[0].0) {
            return Err(at(path, data_start, "two long sections share a lateral position"));
        }
        Ok(sections)
    }

    /// The distances along the reference line: a `U:` channel's, the records' `u` field's, or
    /// the uniform grid of `REFERENCE_LINE_INCREMENT`.
    fn distances(&self, path: &Path, data_start: usize, records: &[Record]) -> Result<Grid> {
        let distance_column = self.channels.iter().position(|c| matches!(c, Channel::Distance));
        match (distance_column, &self.independent) {
            (_, Some(grid)) => Ok(grid.clone()),
            (Some(c), None) => {
                let d: Vec<f64> = records.iter().map(|r| r.0[c]).collect();
                let record_lines: Vec<usize> = records.iter().map(|r| r.1).collect();
                check_rising(path, &d, &record_lines)?;
                Ok(Grid::Listed(d))
            }
            (None, None) => {
                let (spacing, line) = self
                    .value("REFERENCE_LINE_INCREMENT")
                    .ok_or_else(|| at(path, data_start, "no reference line u channel and no REFERENCE_LINE_INCREMENT"))?;
                if !(spacing.is_finite() && spacing > 0.0) {
                    return Err(at(path, line, format!("REFERENCE_LINE_INCREMENT = {spacing} must be > 0")));
                }
                Ok(Grid::Uniform { start: self.value("REFERENCE_LINE_START_U").map_or(0.0, |v| v.0), spacing })
            }
        }
    }
}

/// A `U:` channel, the reference line's `u` given by its start and increment rather than in the
/// records: `reference line u,m,START,INCREMENT`.
fn uniform(path: &Path, line: usize, definition: &str) -> Result<Grid> {
    let fields: Vec<&str> = definition.split(',').map(str::trim).collect();
    let number = |k: usize| fields.get(k).and_then(|f| f.parse::<f64>().ok()).filter(|v| v.is_finite());
    match (fields.first().map(|f| f.to_ascii_lowercase()), fields.get(1), number(2), number(3)) {
        (Some(name), Some(&"m"), Some(start), Some(spacing)) if name == "reference line u" && spacing > 0.0 => {
            Ok(Grid::Uniform { start, spacing })
        }
        _ => Err(at(path, line, format!("expected U:reference line u,m,START,INCREMENT (increment > 0), found {}", quoted(definition)))),
    }
}

/// A `D:` channel definition: `reference line u,m`, `long section at v = 0.5,m` or
/// `long section 3,m`.
fn channel(path: &Path, line: usize, definition: &str) -> Result<Channel> {
    let (name, unit) =
        definition.rsplit_once(',').ok_or_else(|| at(path, line, format!("channel {} has no unit (NAME,UNIT)", quoted(definition))))?;
    let (name, unit) = (name.trim().to_ascii_lowercase(), unit.trim());
    if name.starts_with("reference line") && name != "reference line u" {
        return Err(at(
            path,
            line,
            format!("channel {}: only a straight reference line is supported (no phi, x or y channels)", quoted(&name)),
        ));
    }
    if unit != "m" {
        return Err(at(path, line, format!("channel {} is in {}: lengths must be in m", quoted(&name), quoted(unit))));
    }
    if name == "reference line u" {
        return Ok(Channel::Distance);
    }
    if let Some(rest) = name.strip_prefix("long section") {
        let rest = rest.trim();
        if let Some(position) = rest.strip_prefix("at v") {
            let v = position.trim().trim_start_matches('=').trim();
            return v
                .parse()
                .ok()
                .filter(|v: &f64| v.is_finite())
                .map(|v| Channel::Section(SectionAt::Position(v)))
                .ok_or_else(|| at(path, line, format!("{} is not a lateral position", quoted(v))));
        }
        return rest
            .parse()
            .map(|n| Channel::Section(SectionAt::Number(n)))
            .map_err(|_| at(path, line, format!("{} is not a long section number", quoted(rest))));
    }
    Err(at(path, line, format!("unknown channel {}", quoted(&name))))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn read(name: &str, text: &str) -> Result<Measured> {
        let path = std::env::temp_dir().join(format!("ridefmu-measured-{}-{name}", std::process::id()));
        std::fs::write(&path, text).unwrap();
        let result = Measured::read(&path);
        std::fs::remove_file(&path).unwrap();
        result.map_err(|e| Error::Invalid(e.to_string().replace(&path.display().to_string(), name)))
    }

    #[test]
    fn a_single_long_section_is_the_whole_surface() {
        let text =
            "$ROAD_CRG\nREFERENCE_LINE_INCREMENT = 1.0\n$\n$KD_Definition\n#:LDFI\nD:long section at v = 0.3,m\n$\n$$$$\n0.01\n0.02\n";
        let (left, right) = read("one.crg", text).unwrap().profiles(1.5);
        assert_eq!((left.values.clone(), right.values.clone()), (vec![0.01, 0.02], vec![0.01, 0.02]));
    }

    #[test]
    fn csv_with_header_and_comments() {
        let m = read("a.csv", "distance,left\n# note\n0, 0.0\n\n2, 0.01\n").unwrap();
        assert_eq!(m.distances, Grid::Listed(vec![0.0, 2.0]));
        assert_eq!(m.sections, vec![vec![0.0, 0.01]]);
        let e = read("b.csv", "0,0,0\n1,0\n").unwrap_err().to_string();
        assert!(e.starts_with("b.csv:2:") && e.contains("same columns"), "{e}");
        let e = read("c.csv", "0,0\n").unwrap_err().to_string();
        assert!(e.contains("at least two rows"), "{e}");
    }

    #[test]
    fn opencrg_with_positions_and_a_listed_u() {
        let text = "$ROAD_CRG\nREFERENCE_LINE_INCREMENT = 1.0\n$\n$KD_Definition\n#:KRFI\nD:reference line u,m\nD:long section at v = 0.5,m\nD:long section at v = -0.5,m\n$\n$$$$\n       0.0      0.01      0.02       1.0      0.03      0.04\n";
        let m = read("a.crg", text).unwrap();
        assert_eq!(m.distances, Grid::Listed(vec![0.0, 1.0]));
        assert_eq!(m.lateral, Some(vec![-0.5, 0.5]));
        assert_eq!(m.sections, vec![vec![0.02, 0.04], vec![0.01, 0.03]]);
        let (left, right) = m.profiles(0.5);
        assert!((left.at(0.0).z - 0.0125).abs() < 1e-15 && (right.at(0.0).z - 0.0175).abs() < 1e-15);
        let curved = text.replace("D:reference line u,m", "D:reference line phi,rad");
        let e = read("b.crg", &curved).unwrap_err().to_string();
        assert!(e.starts_with("b.crg:6:") && e.contains("straight reference line"), "{e}");
        let missing = text.replace("      0.04", "       NaN");
        let e = read("c.crg", &missing).unwrap_err().to_string();
        assert!(e.starts_with("c.crg:11:") && e.contains("not a finite elevation"), "{e}");
    }
}
