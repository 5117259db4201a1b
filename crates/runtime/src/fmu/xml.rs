//! What the FMI 2.0 and FMI 3.0 modelDescriptions write alike: attribute values of the table's
//! enums, `UnitDefinitions`, `LogCategories` and `DefaultExperiment`. The output is
//! byte-for-byte reproducible (no date).

use std::collections::BTreeSet;

use quick_xml::Writer;
use quick_xml::events::{BytesDecl, Event};

use super::{Causality, Initial, Start, Variability};
use ridefmu_core::si::Unit as SiUnit;

pub const DEFAULT_START_TIME: f64 = 0.0;
pub const DEFAULT_STOP_TIME: f64 = 10.0;
pub const DEFAULT_STEP_SIZE: f64 = 0.001;

pub type XmlWriter = Writer<Vec<u8>>;

/// A document written by `body`, with its declaration and a final newline.
pub fn document(body: impl FnOnce(&mut XmlWriter) -> std::io::Result<()>) -> String {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None))).expect("writing to memory cannot fail");
    body(&mut w).expect("writing to memory cannot fail");
    let mut xml = String::from_utf8(w.into_inner()).expect("quick-xml writes UTF-8");
    xml.push('\n');
    xml
}

pub fn flag(b: bool) -> &'static str {
    if b { "true" } else { "false" }
}

pub fn causality(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
    }
}

pub fn variability(v: Variability) -> &'static str {
    match v {
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Continuous => "continuous",
    }
}

pub fn initial(i: Initial) -> &'static str {
    match i {
        Initial::Exact => "exact",
        Initial::Calculated => "calculated",
    }
}

pub fn start(s: &Start) -> String {
    match s {
        Start::Real(x) => x.to_string(),
        Start::Integer(k) => k.to_string(),
        Start::String(s) => s.clone(),
    }
}

pub fn write_units(w: &mut XmlWriter, units: BTreeSet<SiUnit>) -> std::io::Result<()> {
    w.create_element("UnitDefinitions").write_inner_content(|w| {
        for unit in units {
            let b = unit.base();
            let exponents: Vec<(&str, String)> = [("kg", b.kg), ("m", b.m), ("s", b.s), ("rad", b.rad)]
                .into_iter()
                .filter(|&(_, e)| e != 0)
                .map(|(name, e)| (name, e.to_string()))
                .collect();
            w.create_element("Unit").with_attribute(("name", unit.name())).write_inner_content(|w| {
                w.create_element("BaseUnit").with_attributes(exponents.iter().map(|(n, e)| (*n, e.as_str()))).write_empty()?;
                Ok(())
            })?;
        }
        Ok(())
    })?;
    Ok(())
}

pub fn write_categories(w: &mut XmlWriter, categories: &[(&str, &str)]) -> std::io::Result<()> {
    w.create_element("LogCategories").write_inner_content(|w| {
        for &(name, description) in categories {
            w.create_element("Category").with_attributes([("name", name), ("description", description)]).write_empty()?;
        }
        Ok(())
    })?;
    Ok(())
}

pub fn write_default_experiment(w: &mut XmlWriter) -> std::io::Result<()> {
    w.create_element("DefaultExperiment")
        .with_attributes([
            ("startTime", DEFAULT_START_TIME.to_string().as_str()),
            ("stopTime", DEFAULT_STOP_TIME.to_string().as_str()),
            ("stepSize", DEFAULT_STEP_SIZE.to_string().as_str()),
        ])
        .write_empty()?;
    Ok(())
}
