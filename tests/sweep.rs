//! `ridefmu sweep --parquet`: the Parquet file holds the CSV's table, typed, value for value,
//! bad designs included; an unwritable path is refused by name.

mod common;

use std::process::{Command, Output};

use parquet::basic::{LogicalType, Repetition, Type as Physical};
use parquet::file::reader::{FileReader, SerializedFileReader};
use parquet::record::Field;

const ROAD: [&str; 7] = ["--road-class", "C", "--speed", "50km/h", "--white", "--set", "rayleigh.beta=0"];

fn sweep(args: &[&std::ffi::OsStr]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_ridefmu")).arg("sweep").arg("QuarterCar2DOF").args(ROAD).args(args).output().unwrap()
}

#[test]
fn the_parquet_file_is_the_csv_typed_value_for_value() {
    let dir = common::scratch_dir("parquet");
    let designs = dir.join("designs.csv");
    // Two bad designs: a negative mass (not physical) and a value that is not a number.
    std::fs::write(&designs, "body.mass,suspension.damping\n300,1500\n-5,1500\n300,abc\n400,800\n250,1000\n").unwrap();
    let (csv_path, parquet_path) = (dir.join("sweep.csv"), dir.join("sweep.parquet"));
    let done =
        sweep(&["--designs".as_ref(), designs.as_ref(), "--out".as_ref(), csv_path.as_ref(), "--parquet".as_ref(), parquet_path.as_ref()]);
    assert!(done.status.success(), "{}", String::from_utf8_lossy(&done.stderr));

    let mut csv = csv::Reader::from_path(&csv_path).unwrap();
    let header: Vec<String> = csv.headers().unwrap().iter().map(String::from).collect();
    let table: Vec<csv::StringRecord> = csv.records().map(Result::unwrap).collect();
    assert_eq!(table.len(), 5);

    let reader = SerializedFileReader::new(std::fs::File::open(&parquet_path).unwrap()).unwrap();
    let schema = reader.metadata().file_metadata().schema_descr_ptr();
    let names: Vec<&str> = schema.columns().iter().map(|c| c.name()).collect();
    assert_eq!(names, header);
    // The types follow from the CSV's columns: the index, the two varied parameters (always a
    // value), the metrics and objectives (empty for a bad design), the flag, the error text.
    // The metrics and the three objectives.
    let measured = header.len() - 5;
    for (k, column) in schema.columns().iter().enumerate() {
        let expected = match k {
            0 => (Physical::INT64, Repetition::REQUIRED, None),
            1 | 2 => (Physical::DOUBLE, Repetition::REQUIRED, None),
            k if k < 3 + measured => (Physical::DOUBLE, Repetition::OPTIONAL, None),
            k if k == header.len() - 2 => (Physical::BOOLEAN, Repetition::REQUIRED, None),
            _ => (Physical::BYTE_ARRAY, Repetition::OPTIONAL, Some(LogicalType::String)),
        };
        let repetition = column.self_type().get_basic_info().repetition();
        assert_eq!((column.physical_type(), repetition, column.logical_type_ref().cloned()), expected, "{}", column.name());
    }

    let rows: Vec<parquet::record::Row> = reader.into_iter().map(Result::unwrap).collect();
    assert_eq!(rows.len(), table.len());
    let (mut nulls, mut numbers) = (0, 0);
    for (i, (row, record)) in rows.iter().zip(&table).enumerate() {
        assert_eq!(row.len(), record.len());
        for ((name, field), cell) in row.get_column_iter().zip(record) {
            let at = format!("row {i}, {name}: {field:?} against {cell:?}");
            match field {
                Field::Long(v) => assert_eq!(v.to_string(), cell, "{at}"),
                // The CSV prints shortest round-trip decimals (and `NaN`, `inf`), so parsing
                // gives the very bits back; NaN carries no payload in the text.
                Field::Double(v) => {
                    let parsed: f64 = cell.parse().unwrap_or_else(|_| panic!("{at}"));
                    assert!(v.to_bits() == parsed.to_bits() || (v.is_nan() && parsed.is_nan()), "{at}");
                    numbers += 1;
                }
                Field::Bool(v) => assert_eq!(if *v { "1" } else { "0" }, cell, "{at}"),
                Field::Str(v) => assert!(!v.is_empty() && v == cell, "{at}"),
                Field::Null => {
                    assert_eq!(cell, "", "{at}");
                    nulls += 1;
                }
                _ => panic!("{at}: an unexpected type"),
            }
        }
    }
    // The bad designs have every metric and objective null, and their reasons.
    assert_eq!(nulls, 2 * measured + 3, "the good rows' error is null too");
    assert_eq!(numbers, 3 * measured + 5 * 2, "the good rows' values and every row's parameters");
    let error = |i: usize| &table[i][header.len() - 1];
    assert!(error(1).contains("body.mass = -5") && error(2).contains("\"abc\" is not a number"), "{table:?}");
    assert_eq!(&table[2][2], "NaN", "a value that is not a number is NaN in both files");
    assert!(table.iter().any(|r| &r[header.len() - 2] == "1"), "some design is on the front");
}

#[test]
fn an_unwritable_parquet_path_is_refused_by_name() {
    let missing = common::scratch_dir("unwritable").join("no-such-folder").join("sweep.parquet");
    let done = sweep(&[
        "--vary".as_ref(),
        "suspension.damping=500..3000".as_ref(),
        "--grid".as_ref(),
        "3".as_ref(),
        "--parquet".as_ref(),
        missing.as_ref(),
    ]);
    assert!(!done.status.success());
    let stderr = String::from_utf8_lossy(&done.stderr);
    assert!(stderr.contains(&missing.display().to_string()), "{stderr}");
}
