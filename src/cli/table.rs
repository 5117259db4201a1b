//! A table of typed columns, written as CSV or as Parquet from the same columns, so the two
//! files hold the same values.

use std::path::Path;
use std::sync::Arc;

use parquet::basic::{Compression, LogicalType, Repetition, Type as Physical};
use parquet::data_type::{BoolType, ByteArray, ByteArrayType, DoubleType, Int64Type};
use parquet::file::properties::WriterProperties;
use parquet::file::writer::SerializedFileWriter;
use parquet::schema::types::Type;
use ridefmu_core::error::{Error, Result};

/// One column's cells, a cell a row.
pub enum Cells {
    Index(Vec<i64>),
    Number(Vec<f64>),
    /// `None` where there is no value: an empty CSV cell, a Parquet null.
    MaybeNumber(Vec<Option<f64>>),
    /// `1` or `0` in the CSV.
    Flag(Vec<bool>),
    MaybeText(Vec<Option<String>>),
}

pub struct Column {
    pub name: String,
    pub cells: Cells,
}

impl Column {
    pub fn new(name: impl Into<String>, cells: Cells) -> Column {
        Column { name: name.into(), cells }
    }

    /// Row `i` as CSV text; numbers in shortest round-trip decimals, `inf` and `NaN` as such.
    fn text(&self, i: usize) -> String {
        match &self.cells {
            Cells::Index(v) => v[i].to_string(),
            Cells::Number(v) => v[i].to_string(),
            Cells::MaybeNumber(v) => v[i].map(|x| x.to_string()).unwrap_or_default(),
            Cells::Flag(v) => u8::from(v[i]).to_string(),
            Cells::MaybeText(v) => v[i].clone().unwrap_or_default(),
        }
    }
}

fn rows(columns: &[Column]) -> usize {
    columns.first().map_or(0, |c| match &c.cells {
        Cells::Index(v) => v.len(),
        Cells::Number(v) => v.len(),
        Cells::MaybeNumber(v) => v.len(),
        Cells::Flag(v) => v.len(),
        Cells::MaybeText(v) => v.len(),
    })
}

pub fn write_csv(path: &Path, columns: &[Column]) -> Result<()> {
    let io = |e: csv::Error| Error::Invalid(format!("{}: {e}", path.display()));
    let mut w = csv::Writer::from_path(path).map_err(io)?;
    w.write_record(columns.iter().map(|c| &c.name)).map_err(io)?;
    for i in 0..rows(columns) {
        w.write_record(columns.iter().map(|c| c.text(i))).map_err(io)?;
    }
    w.flush().map_err(|e| Error::io(path, e))
}

/// One row group, Snappy-compressed: INT64, DOUBLE and BOOLEAN columns, the `Maybe` ones
/// OPTIONAL (null where the CSV cell is empty), text as UTF-8 strings.
pub fn write_parquet(path: &Path, columns: &[Column]) -> Result<()> {
    let invalid = |e: parquet::errors::ParquetError| Error::Invalid(format!("{}: {e}", path.display()));
    let fields = columns
        .iter()
        .map(|c| {
            let (physical, repetition, logical) = match c.cells {
                Cells::Index(_) => (Physical::INT64, Repetition::REQUIRED, None),
                Cells::Number(_) => (Physical::DOUBLE, Repetition::REQUIRED, None),
                Cells::MaybeNumber(_) => (Physical::DOUBLE, Repetition::OPTIONAL, None),
                Cells::Flag(_) => (Physical::BOOLEAN, Repetition::REQUIRED, None),
                Cells::MaybeText(_) => (Physical::BYTE_ARRAY, Repetition::OPTIONAL, Some(LogicalType::String)),
            };
            let field = Type::primitive_type_builder(&c.name, physical).with_repetition(repetition).with_logical_type(logical).build();
            field.map(Arc::new).map_err(invalid)
        })
        .collect::<Result<Vec<_>>>()?;
    let schema = Arc::new(Type::group_type_builder("schema").with_fields(fields).build().map_err(invalid)?);
    let properties = Arc::new(WriterProperties::builder().set_compression(Compression::SNAPPY).build());
    let file = std::fs::File::create(path).map_err(|e| Error::io(path, e))?;
    let mut writer = SerializedFileWriter::new(file, schema, properties).map_err(invalid)?;
    let mut group = writer.next_row_group().map_err(invalid)?;
    for column in columns {
        let mut w = group.next_column().map_err(invalid)?.expect("a writer for each column of the schema");
        match &column.cells {
            Cells::Index(v) => w.typed::<Int64Type>().write_batch(v, None, None),
            Cells::Number(v) => w.typed::<DoubleType>().write_batch(v, None, None),
            Cells::MaybeNumber(v) => {
                let (values, levels) = present(v, |x| *x);
                w.typed::<DoubleType>().write_batch(&values, Some(&levels), None)
            }
            Cells::Flag(v) => w.typed::<BoolType>().write_batch(v, None, None),
            Cells::MaybeText(v) => {
                let (values, levels) = present(v, |s| ByteArray::from(s.as_str()));
                w.typed::<ByteArrayType>().write_batch(&values, Some(&levels), None)
            }
        }
        .map_err(invalid)?;
        w.close().map_err(invalid)?;
    }
    group.close().map_err(invalid)?;
    writer.close().map_err(invalid)?;
    Ok(())
}

/// An OPTIONAL column as Parquet takes it: the values present, and a definition level a row
/// (1 present, 0 null).
fn present<T, V>(cells: &[Option<T>], value: impl Fn(&T) -> V) -> (Vec<V>, Vec<i16>) {
    let values = cells.iter().flatten().map(value).collect();
    let levels = cells.iter().map(|c| i16::from(c.is_some())).collect();
    (values, levels)
}
