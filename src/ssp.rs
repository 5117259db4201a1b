//! Ready-to-run co-simulations: a car on the road unit, as an SSP 1.0 archive
//! (`<Model>OnRoad.ssp`) with both FMUs inside, every wheel's road connected, the parameters in
//! SSV files and a default experiment; the same closed by one suspension controller per corner
//! (`<Model>Skyhook.ssp`); and the wiring of road outputs to car inputs, and of a corner to its
//! controller, that `ridefmu simulate` uses as well.
//!
//! One archive serves libcosim, ecos and fmpy: every connection runs from element to element
//! (libcosim refuses connectors on the system), and each component declares only the
//! connectors that are connected or read (fmpy's SSP runner fails on a declared input that no
//! connection feeds, and records exactly the declared connectors). Parameter values are bound
//! per component from an SSV file, as libcosim reads them; both files hold a parameter set of
//! the same name, [`PARAMETER_SET`], which is how ecos applies sets (by name, at
//! initialization); fmpy parses the bindings but leaves applying them to its caller.

use std::io::Write;
use std::path::{Path, PathBuf};

use quick_xml::Writer;
use quick_xml::events::{BytesDecl, Event};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

use ridefmu_core::control::{self, Law};
use ridefmu_core::error::{Error, Result};
use ridefmu_core::model::Model;
use ridefmu_runtime::fmu::xml::{DEFAULT_START_TIME, DEFAULT_STOP_TIME};
use ridefmu_runtime::fmu::{Causality, Definition, Start, Type};

/// Which road output feeds which car road input: `(road wheel, car road)` prefixes, e.g.
/// `("front.left", "left.road")`. The road has two axles and two tracks: a car's foremost road
/// contacts ride on its front axle, any behind them on its rear one, the car's first track on
/// the road's left and a second on its right. So a quarter car rides on the front left wheel's
/// road, a bicycle car's axles on the left track, a half car's sides on the front axle, a full
/// car's corners on their own. A car with more axles or tracks than that has no road unit to
/// ride on.
pub fn wiring(model: &Model) -> Result<Vec<(String, String)>> {
    let parameters = model.defaults();
    let positions: Vec<f64> = model.roads.iter().map(|r| r.position.value(&parameters)).collect();
    let mut axles = positions.clone();
    axles.sort_by(|a, b| b.total_cmp(a));
    axles.dedup();
    let tracks = model.roads.iter().map(|r| r.track).max().map_or(0, |t| t + 1);
    if axles.len() > 2 || tracks > 2 {
        return Err(Error::Invalid(format!(
            "{} has {} axles and {tracks} tracks: the road unit carries two axles (front, rear) and two tracks (left, right)",
            model.name,
            axles.len()
        )));
    }
    Ok(model
        .roads
        .iter()
        .zip(&positions)
        .map(|(road, position)| {
            let axle = if *position == axles[0] { "front" } else { "rear" };
            let side = if road.track == 0 { "left" } else { "right" };
            (format!("{axle}.{side}"), road.name.clone())
        })
        .collect())
}

/// The component name of the controller at the corner `prefix` (`controller`, or e.g.
/// `controller_front_left`: libcosim and ecos address variables as `component.variable`).
pub fn controller_name(prefix: &str) -> String {
    if prefix.is_empty() { "controller".to_string() } else { format!("controller_{}", prefix.trim_end_matches('.').replace('.', "_")) }
}

/// The road's wheelbase for a car: from its foremost to its rearmost road contact, if it has
/// more than one axle.
pub fn wheelbase(model: &Model, parameters: &[f64]) -> Option<f64> {
    let positions: Vec<f64> = model.roads.iter().map(|r| r.position.value(parameters)).collect();
    let (lo, hi) = positions.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &p| (lo.min(p), hi.max(p)));
    (hi > lo).then_some(hi - lo)
}

/// The system's name for a car model, open or closed by controllers.
pub fn system_name(model: &str, closed: bool) -> String {
    format!("{model}{}", if closed { "Skyhook" } else { "OnRoad" })
}

/// The name of the parameter sets every system binds.
pub const PARAMETER_SET: &str = "default";

const SSD: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
const SSC: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
const SSV: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";

/// A parameter value of an SSV file.
fn parameter_value(w: &mut Writer<Vec<u8>>, name: &str, value: &Start) -> std::io::Result<()> {
    let (element, text) = match value {
        Start::Real(x) => ("ssv:Real", format!("{x:?}")),
        Start::Integer(k) => ("ssv:Integer", k.to_string()),
        Start::String(s) => ("ssv:String", s.clone()),
    };
    w.create_element("ssv:Parameter").with_attribute(("name", name)).write_inner_content(|w| {
        w.create_element(element).with_attribute(("value", text.as_str())).write_empty()?;
        Ok(())
    })?;
    Ok(())
}

/// An SSV parameter set.
fn ssv(values: &[(String, Start)]) -> String {
    let name = PARAMETER_SET;
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    let written: std::io::Result<()> = (|| {
        w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
        w.create_element("ssv:ParameterSet")
            .with_attributes([("xmlns:ssv", SSV), ("version", "1.0"), ("name", name)])
            .write_inner_content(|w| {
                w.create_element("ssv:Parameters").write_inner_content(|w| {
                    for (n, v) in values {
                        parameter_value(w, n, v)?;
                    }
                    Ok(())
                })?;
                Ok(())
            })?;
        Ok(())
    })();
    written.expect("writing to memory cannot fail");
    String::from_utf8(w.into_inner()).expect("quick-xml writes UTF-8") + "\n"
}

/// A component of the system: name, FMU file in the archive, connectors `(name, kind)`, its
/// SSV file and the parameter values it binds.
struct Component {
    name: String,
    source: String,
    connectors: Vec<(String, &'static str)>,
    parameters: String,
    values: Values,
}

impl Component {
    fn new(name: &str, unit: &str, connectors: Vec<(String, &'static str)>, values: Values) -> Component {
        Component {
            name: name.into(),
            source: format!("resources/{unit}.fmu"),
            connectors,
            parameters: format!("resources/{name}.ssv"),
            values,
        }
    }
}

/// A connection from `(element, connector)` to `(element, connector)`.
type Connection = ((String, String), (String, String));

fn ssd(name: &str, components: &[Component], connections: &[Connection]) -> String {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    let written: std::io::Result<()> = (|| {
        w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
        w.create_element("ssd:SystemStructureDescription")
            .with_attributes([("xmlns:ssd", SSD), ("xmlns:ssc", SSC), ("xmlns:ssv", SSV), ("version", "1.0"), ("name", name)])
            .write_inner_content(|w| {
                w.create_element("ssd:System").with_attribute(("name", name)).write_inner_content(|w| {
                    w.create_element("ssd:Elements").write_inner_content(|w| {
                        for c in components {
                            w.create_element("ssd:Component")
                                .with_attributes([
                                    ("name", c.name.as_str()),
                                    ("type", "application/x-fmu-sharedlibrary"),
                                    ("source", c.source.as_str()),
                                ])
                                .write_inner_content(|w| {
                                    w.create_element("ssd:Connectors").write_inner_content(|w| {
                                        for (connector, kind) in &c.connectors {
                                            let connector = connector.as_str();
                                            w.create_element("ssd:Connector")
                                                .with_attributes([("name", connector), ("kind", *kind)])
                                                .write_inner_content(|w| {
                                                    w.create_element("ssc:Real").write_empty()?;
                                                    Ok(())
                                                })?;
                                        }
                                        Ok(())
                                    })?;
                                    w.create_element("ssd:ParameterBindings").write_inner_content(|w| {
                                        w.create_element("ssd:ParameterBinding")
                                            .with_attributes([
                                                ("type", "application/x-ssp-parameter-set"),
                                                ("source", c.parameters.as_str()),
                                            ])
                                            .write_empty()?;
                                        Ok(())
                                    })?;
                                    Ok(())
                                })?;
                        }
                        Ok(())
                    })?;
                    w.create_element("ssd:Connections").write_inner_content(|w| {
                        for ((from, output), (to, input)) in connections {
                            w.create_element("ssd:Connection")
                                .with_attributes([
                                    ("startElement", from.as_str()),
                                    ("startConnector", output.as_str()),
                                    ("endElement", to.as_str()),
                                    ("endConnector", input.as_str()),
                                ])
                                .write_empty()?;
                        }
                        Ok(())
                    })?;
                    Ok(())
                })?;
                w.create_element("ssd:DefaultExperiment")
                    .with_attributes([
                        ("startTime", DEFAULT_START_TIME.to_string().as_str()),
                        ("stopTime", DEFAULT_STOP_TIME.to_string().as_str()),
                    ])
                    .write_empty()?;
                Ok(())
            })?;
        Ok(())
    })();
    written.expect("writing to memory cannot fail");
    String::from_utf8(w.into_inner()).expect("quick-xml writes UTF-8") + "\n"
}

/// Parameter values by name.
type Values = Vec<(String, Start)>;

/// The parameter values a car's system binds: the road's profile choice and its geometry from
/// the car (wheelbase and track width), and the car's physical parameters at their defaults (there to be edited).
fn bindings(car: &Definition, road: &Definition) -> (Values, Values) {
    let model = car.model().expect("a car");
    let start =
        |d: &Definition, name: &str| d.table.variables[d.table.variable(name).expect("a road variable")].start.clone().expect("a start");
    let mut road_values: Vec<(String, Start)> =
        ["profile", "iso8608.class", "seed", "tracks"].iter().map(|n| (n.to_string(), start(road, n))).collect();
    if let Some(b) = wheelbase(model, &model.defaults()) {
        road_values.push(("wheelbase".into(), Start::Real(b)));
    }
    if let Some(width) = model.track_width(&model.defaults()) {
        road_values.push(("track".into(), Start::Real(width)));
    }
    let car_values = car
        .table
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Parameter && v.ty == Type::Real && !v.name.starts_with("start."))
        .map(|v| (v.name.clone(), v.start.clone().expect("parameters have starts")))
        .collect();
    (road_values, car_values)
}

/// Writes `<out>/<Model>OnRoad.ssp` from the packaged car and road FMUs, or with `controller`
/// `<out>/<Model>Skyhook.ssp`, the car closed by one controller per corner (bound to the ideal
/// skyhook, the law with an exact closed loop to compare with), and returns its path.
pub fn write(
    car: &Definition,
    road: &Definition,
    controller: Option<&Definition>,
    fmus: &[(&Definition, &Path)],
    out: &Path,
) -> Result<PathBuf> {
    let model = car.model().ok_or_else(|| Error::Invalid(format!("{} is not a car", car.name())))?;
    let name = system_name(car.name(), controller.is_some());
    let pairs = wiring(model)?;
    let corners = if controller.is_some() { control::corners(model)? } else { Vec::new() };
    let road_connectors = pairs
        .iter()
        .flat_map(|(wheel, _)| [format!("{wheel}.z"), format!("{wheel}.v")])
        .chain(["distance".to_string()])
        .map(|c| (c, "output"))
        .collect();
    let car_connectors = pairs
        .iter()
        .flat_map(|(_, input)| [format!("{input}.z"), format!("{input}.v")])
        .chain(corners.iter().map(|c| format!("{}suspension.force", c.prefix)))
        .map(|c| (c, "input"))
        .chain(car.table.variables.iter().filter(|v| v.causality == Causality::Output).map(|v| (v.name.clone(), "output")))
        .collect();
    let mut connections: Vec<Connection> = pairs
        .iter()
        .flat_map(|(wheel, input)| ["z", "v"].map(|s| (("road".into(), format!("{wheel}.{s}")), ("car".into(), format!("{input}.{s}")))))
        .collect();
    let (road_values, car_values) = bindings(car, road);
    let mut components = vec![
        Component::new("road", road.name(), road_connectors, road_values),
        Component::new("car", car.name(), car_connectors, car_values),
    ];
    if let Some(controller) = controller {
        let values: Values = controller
            .table
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Parameter)
            .map(|v| {
                (
                    v.name.clone(),
                    if v.name == "law" { Start::Integer(Law::Skyhook as i32) } else { v.start.clone().expect("parameters have starts") },
                )
            })
            .collect();
        for corner in &corners {
            let name = controller_name(&corner.prefix);
            for (input, output) in &corner.measured {
                connections.push((("car".into(), output.clone()), (name.clone(), input.to_string())));
            }
            connections.push(((name.clone(), "force".into()), ("car".into(), format!("{}suspension.force", corner.prefix))));
            let connectors = corner
                .measured
                .iter()
                .map(|(input, _)| (input.to_string(), "input"))
                .chain(["force", "damping"].map(|o| (o.to_string(), "output")))
                .collect();
            components.push(Component::new(&name, controller.name(), connectors, values.clone()));
        }
    }
    let read = |unit: &str| -> Result<Vec<u8>> {
        let (_, p) = fmus.iter().find(|(d, _)| d.name() == unit).ok_or_else(|| Error::Invalid(format!("{unit} is not packaged")))?;
        std::fs::read(p).map_err(|e| Error::io(p, e))
    };
    let mut entries: Vec<(String, Vec<u8>)> = vec![("SystemStructure.ssd".into(), ssd(&name, &components, &connections).into_bytes())];
    for c in &components {
        entries.push((c.parameters.clone(), ssv(&c.values).into_bytes()));
        if !entries.iter().any(|(path, _)| *path == c.source) {
            let unit = c.source.trim_start_matches("resources/").trim_end_matches(".fmu");
            entries.push((c.source.clone(), read(unit)?));
        }
    }
    std::fs::create_dir_all(out).map_err(|e| Error::io(out, e))?;
    let target = out.join(format!("{name}.ssp"));
    let partial = out.join(format!(".{name}.ssp.partial"));
    let zip = || -> std::result::Result<(), Box<dyn std::error::Error>> {
        let mut zip = ZipWriter::new(std::fs::File::create(&partial)?);
        for (path, bytes) in &entries {
            // FMUs are archives already.
            let method = if path.ends_with(".fmu") { CompressionMethod::Stored } else { CompressionMethod::Deflated };
            zip.start_file(path.as_str(), SimpleFileOptions::default().compression_method(method).last_modified_time(DateTime::default()))?;
            zip.write_all(bytes)?;
        }
        zip.finish()?;
        std::fs::rename(&partial, &target)?;
        Ok(())
    };
    zip().map_err(|e| {
        let _ = std::fs::remove_file(&partial);
        Error::io(&target, e)
    })?;
    Ok(target)
}
