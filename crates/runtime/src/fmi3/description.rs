//! The FMI 3.0 `modelDescription.xml` of a unit, written from the same variable table the FMI
//! layers serve, so that ABI and XML cannot disagree; value references, names, units and start
//! values are the FMI 2.0 edition's. The output is byte-for-byte reproducible (no date).

use std::collections::BTreeSet;

use super::{CAPABILITIES, LOG_CATEGORIES, TIME, TYPE_NAMES};
use crate::fmu::structure::{
    Dependencies, Kind, LinearDependencies, Rows, ValueDependencies, initial_dependencies, linear_dependencies, value_dependencies,
};
use crate::fmu::xml::{
    XmlWriter, causality, document, flag, initial, start, variability, write_categories, write_default_experiment, write_units,
};
use crate::fmu::{Causality, Definition, Role, Type, Variability, Variable};
use ridefmu_core::error::Result;
use ridefmu_core::si::Unit as SiUnit;

/// What `recommendedIntermediateInputSmoothness` says: the exact step takes inputs that are
/// linear between the communication point and the intermediate update at the step's end, so
/// continuous (C⁰) inputs suffice.
pub const INTERMEDIATE_INPUT_SMOOTHNESS: u32 = 0;

/// The `Float64Type` that carries a unit: FMI 3.0 variables may name their unit themselves, but
/// importers built on fmi-schema (rust-fmi, fmi-sim) refuse a `unit` on a variable, so each
/// unit is a type definition, named for its quantity, that the variables declare.
pub fn quantity(unit: SiUnit) -> &'static str {
    match unit {
        SiUnit::M => "Length",
        SiUnit::MPerS => "Velocity",
        SiUnit::MPerS2 => "Acceleration",
        SiUnit::Rad => "Angle",
        SiUnit::RadPerS => "AngularVelocity",
        SiUnit::RadPerS2 => "AngularAcceleration",
        SiUnit::N => "Force",
        SiUnit::Kg => "Mass",
        SiUnit::KgM2 => "MomentOfInertia",
        SiUnit::NPerM => "TranslationalSpringConstant",
        SiUnit::NSPerM => "TranslationalDampingConstant",
        SiUnit::NMPerRad => "RotationalSpringConstant",
        SiUnit::PerS => "Rate",
        SiUnit::S => "Time",
        SiUnit::One => "DimensionlessRatio",
        SiUnit::M3 => "DisplacementSpectralDensity",
        SiUnit::PerM => "SpatialFrequency",
    }
}

/// The modelDescription.xml, or why the model's structure could not be found (see
/// [`crate::fmu::structure`]).
pub fn model_description(definition: &Definition) -> Result<String> {
    let rows = |rows| Ok::<_, ridefmu_core::error::Error>((linear_dependencies(definition, rows)?, value_dependencies(definition, rows)?));
    let structure =
        Structure { outputs: rows(Rows::Outputs)?, derivatives: rows(Rows::Derivatives)?, initial: initial_dependencies(definition)? };
    Ok(document(|w| write(w, definition, &structure)))
}

/// The dependencies the ModelStructure lists: of the outputs and the state derivatives, on the
/// states and inputs and on values (see [`value_dependencies`]), and of the initial unknowns.
struct Structure<'a> {
    outputs: (LinearDependencies, &'a ValueDependencies),
    derivatives: (LinearDependencies, &'a ValueDependencies),
    initial: &'a Dependencies,
}

/// Whether a variable can be set in Intermediate Update Mode: a continuous input of a unit that
/// interpolates its inputs.
pub fn intermediate(definition: &Definition, v: &Variable) -> bool {
    definition.table.capabilities.can_interpolate_inputs
        && v.causality == Causality::Input
        && v.ty == Type::Real
        && v.variability == Variability::Continuous
}

fn write(w: &mut XmlWriter, definition: &Definition, structure: &Structure) -> std::io::Result<()> {
    let table = &definition.table;
    let generation_tool = format!("ridefmu {}", env!("CARGO_PKG_VERSION"));
    w.create_element("fmiModelDescription")
        .with_attributes([
            ("fmiVersion", "3.0"),
            ("modelName", table.name.as_str()),
            ("instantiationToken", table.guid.as_str()),
            ("description", table.description.as_str()),
            ("generationTool", generation_tool.as_str()),
            ("variableNamingConvention", "structured"),
        ])
        .write_inner_content(|w| {
            let c = &CAPABILITIES;
            let own = &table.capabilities;
            let max_order = own.max_output_derivative_order.to_string();
            let smoothness = INTERMEDIATE_INPUT_SMOOTHNESS.to_string();
            // Both interface elements: identifier first, then these, then their own flags.
            let shared = [
                ("modelIdentifier", table.name.as_str()),
                ("needsExecutionTool", "false"),
                ("canBeInstantiatedOnlyOncePerProcess", "false"),
                ("canGetAndSetFMUState", flag(c.can_get_and_set_fmu_state)),
                ("canSerializeFMUState", flag(c.can_serialize_fmu_state)),
                ("providesDirectionalDerivatives", flag(own.provides_directional_derivative)),
                ("providesAdjointDerivatives", flag(own.provides_directional_derivative)),
                ("providesPerElementDependencies", "false"),
            ];
            w.create_element("ModelExchange")
                .with_attributes(shared)
                .with_attributes([("needsCompletedIntegratorStep", "false"), ("providesEvaluateDiscreteStates", "false")])
                .write_empty()?;
            let mut cosimulation = vec![
                ("canHandleVariableCommunicationStepSize", flag(c.can_handle_variable_communication_step_size)),
                ("maxOutputDerivativeOrder", max_order.as_str()),
                ("providesIntermediateUpdate", flag(own.can_interpolate_inputs)),
            ];
            if own.can_interpolate_inputs {
                cosimulation.push(("recommendedIntermediateInputSmoothness", smoothness.as_str()));
            }
            cosimulation.extend([
                ("mightReturnEarlyFromDoStep", "false"),
                ("canReturnEarlyAfterIntermediateUpdate", "false"),
                ("hasEventMode", flag(c.has_event_mode)),
            ]);
            w.create_element("CoSimulation").with_attributes(shared).with_attributes(cosimulation).write_empty()?;
            let mut units: BTreeSet<SiUnit> = table.variables.iter().filter_map(|v| v.unit).collect();
            units.insert(SiUnit::S);
            write_units(w, units.clone())?;
            w.create_element("TypeDefinitions").write_inner_content(|w| {
                for unit in units {
                    w.create_element("Float64Type")
                        .with_attributes([("name", quantity(unit)), ("quantity", quantity(unit)), ("unit", unit.name())])
                        .write_empty()?;
                }
                Ok(())
            })?;
            write_categories(w, &LOG_CATEGORIES)?;
            write_default_experiment(w)?;
            write_variables(w, definition)?;
            write_structure(w, definition, structure)
        })?;
    Ok(())
}

fn write_variables(w: &mut XmlWriter, definition: &Definition) -> std::io::Result<()> {
    let table = &definition.table;
    w.create_element("ModelVariables").write_inner_content(|w| {
        let time_vr = table.variables.len().to_string();
        w.create_element("Float64")
            .with_attributes([
                ("name", TIME),
                ("valueReference", time_vr.as_str()),
                ("description", "Simulation time"),
                ("causality", "independent"),
                ("variability", "continuous"),
                ("declaredType", quantity(SiUnit::S)),
            ])
            .write_empty()?;
        for (vr, v) in table.variables.iter().enumerate() {
            let vr = vr.to_string();
            let mut attributes = vec![
                ("name", v.name.as_str()),
                ("valueReference", vr.as_str()),
                ("description", v.description.as_str()),
                ("causality", causality(v.causality)),
                ("variability", variability(v.variability)),
            ];
            if let Some(i) = v.initial {
                attributes.push(("initial", initial(i)));
            }
            if intermediate(definition, v) {
                attributes.push(("intermediateUpdate", "true"));
            }
            attributes.extend(v.unit.map(|u| ("declaredType", quantity(u))));
            let start = v.start.as_ref().map(start);
            let min = v.min.map(|m| m.to_string());
            let max = v.max.map(|m| m.to_string());
            let derivative = v.derivative.map(|d| d.to_string());
            // A String's start is an element; the others' an attribute.
            if v.ty != Type::String {
                attributes.extend(start.as_deref().map(|s| ("start", s)));
            }
            attributes.extend(min.as_deref().map(|m| ("min", m)));
            attributes.extend(max.as_deref().map(|m| ("max", m)));
            attributes.extend(derivative.as_deref().map(|d| ("derivative", d)));
            let element = w.create_element(TYPE_NAMES[v.ty as usize]).with_attributes(attributes);
            match (&start, v.ty) {
                (Some(s), Type::String) => {
                    element.write_inner_content(|w| {
                        w.create_element("Start").with_attribute(("value", s.as_str())).write_empty()?;
                        Ok(())
                    })?;
                }
                _ => {
                    element.write_empty()?;
                }
            }
        }
        Ok(())
    })?;
    Ok(())
}

/// One `<Output>` or `<ContinuousStateDerivative>` element per unknown: the states and inputs
/// it depends on with the kind of their coefficient, and the parameters (and time) whose value
/// moves it, of no particular structure.
fn write_unknowns(
    w: &mut XmlWriter,
    element: &str,
    unknowns: &[usize],
    linear: &[Vec<(usize, Kind)>],
    values: &[(Vec<usize>, bool)],
    time_vr: usize,
) -> std::io::Result<()> {
    for ((&vr, linear), (parameters, on_time)) in unknowns.iter().zip(linear).zip(values) {
        let mut deps: Vec<(usize, &str)> = linear.iter().map(|&(v, k)| (v, k.name())).collect();
        deps.extend(parameters.iter().map(|&p| (p, "dependent")));
        if *on_time {
            deps.push((time_vr, "dependent"));
        }
        deps.sort_by_key(|d| d.0);
        let list = deps.iter().map(|d| d.0.to_string()).collect::<Vec<_>>().join(" ");
        let kinds = deps.iter().map(|d| d.1).collect::<Vec<_>>().join(" ");
        let vr = vr.to_string();
        let mut attributes = vec![("valueReference", vr.as_str()), ("dependencies", list.as_str())];
        if !deps.is_empty() {
            attributes.push(("dependenciesKind", kinds.as_str()));
        }
        w.create_element(element).with_attributes(attributes).write_empty()?;
    }
    Ok(())
}

fn write_structure(w: &mut XmlWriter, definition: &Definition, structure: &Structure) -> std::io::Result<()> {
    let table = &definition.table;
    let time_vr = table.variables.len();
    let outputs: Vec<usize> = (0..time_vr).filter(|&v| table.variables[v].causality == Causality::Output).collect();
    let derivatives: Vec<usize> =
        (0..table.states.len()).map(|j| table.with_role(Role::Derivative(j)).expect("every state has a derivative")).collect();
    w.create_element("ModelStructure").write_inner_content(|w| {
        let rows = [(&structure.outputs, "Output", &outputs), (&structure.derivatives, "ContinuousStateDerivative", &derivatives)];
        for ((linear, values), element, unknowns) in rows {
            write_unknowns(w, element, unknowns, linear, values, time_vr)?;
        }
        for (variable, deps) in structure.initial {
            let vr = variable.to_string();
            let list = deps.iter().map(|d| d.to_string()).collect::<Vec<_>>().join(" ");
            w.create_element("InitialUnknown")
                .with_attributes([("valueReference", vr.as_str()), ("dependencies", list.as_str())])
                .write_empty()?;
        }
        // In the order of fmi3GetEventIndicators; no dependencies attribute: any may depend on
        // every state and input.
        for k in 0..table.event_indicators() {
            let vr = table.with_role(Role::EventIndicator(k)).expect("every event indicator is a variable").to_string();
            w.create_element("EventIndicator").with_attribute(("valueReference", vr.as_str())).write_empty()?;
        }
        Ok(())
    })?;
    Ok(())
}
