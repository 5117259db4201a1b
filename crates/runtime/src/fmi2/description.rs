//! The FMI 2.0 `modelDescription.xml` of a unit, written from the same variable table the FMI
//! layer serves, so the two cannot disagree. The output is byte-for-byte reproducible (no date).

use std::collections::BTreeSet;

use super::{CAPABILITIES, LOG_CATEGORIES};
use crate::fmu::structure::{Dependencies, Kind, LinearDependencies, Rows, initial_dependencies, linear_dependencies};
use crate::fmu::xml::{
    XmlWriter, causality, document, flag, initial, start, variability, write_categories, write_default_experiment, write_units,
};
use crate::fmu::{Causality, Definition, Type, Variable};
use ridefmu_core::error::Result;

/// Space-separated 1-based variable indices.
fn indices(variables: impl IntoIterator<Item = usize>) -> String {
    variables.into_iter().map(|v| (v + 1).to_string()).collect::<Vec<_>>().join(" ")
}

/// The modelDescription.xml, or why the model's structure could not be found (see
/// [`crate::fmu::structure`]).
pub fn model_description(definition: &Definition) -> Result<String> {
    let structure = Structure {
        outputs: linear_dependencies(definition, Rows::Outputs)?,
        derivatives: linear_dependencies(definition, Rows::Derivatives)?,
        initial: initial_dependencies(definition)?,
    };
    Ok(document(|w| write(w, definition, &structure)))
}

/// The dependencies the ModelStructure lists.
struct Structure<'a> {
    outputs: LinearDependencies,
    derivatives: LinearDependencies,
    initial: &'a Dependencies,
}

fn write(w: &mut XmlWriter, definition: &Definition, structure: &Structure) -> std::io::Result<()> {
    let table = &definition.table;
    let generation_tool = format!("ridefmu {}", env!("CARGO_PKG_VERSION"));
    let event_indicators = table.event_indicators().to_string();
    w.create_element("fmiModelDescription")
        .with_attributes([
            ("fmiVersion", "2.0"),
            ("modelName", table.name.as_str()),
            ("guid", table.guid.as_str()),
            ("description", table.description.as_str()),
            ("generationTool", generation_tool.as_str()),
            ("variableNamingConvention", "structured"),
            ("numberOfEventIndicators", event_indicators.as_str()),
        ])
        .write_inner_content(|w| {
            let c = &CAPABILITIES;
            let own = &table.capabilities;
            let max_order = own.max_output_derivative_order.to_string();
            // Both interface elements: identifier first, then their own flags, then these.
            let shared = [
                ("canBeInstantiatedOnlyOncePerProcess", "false"),
                ("canNotUseMemoryManagementFunctions", "true"),
                ("canGetAndSetFMUstate", flag(c.can_get_and_set_fmu_state)),
                ("canSerializeFMUstate", flag(c.can_serialize_fmu_state)),
                ("providesDirectionalDerivative", flag(own.provides_directional_derivative)),
            ];
            let mut interface = |element: &str, own: &[(&str, &str)]| {
                w.create_element(element)
                    .with_attributes([("modelIdentifier", table.name.as_str()), ("needsExecutionTool", "false")])
                    .with_attributes(own.iter().copied())
                    .with_attributes(shared)
                    .write_empty()
                    .map(|_| ())
            };
            if c.model_exchange {
                interface("ModelExchange", &[("completedIntegratorStepNotNeeded", "true")])?;
            }
            interface(
                "CoSimulation",
                &[
                    ("canHandleVariableCommunicationStepSize", flag(c.can_handle_variable_communication_step_size)),
                    ("canInterpolateInputs", flag(own.can_interpolate_inputs)),
                    ("maxOutputDerivativeOrder", max_order.as_str()),
                    ("canRunAsynchronuously", "false"),
                ],
            )?;
            write_units(w, table.variables.iter().filter_map(|v| v.unit).collect::<BTreeSet<_>>())?;
            write_categories(w, &LOG_CATEGORIES)?;
            write_default_experiment(w)?;
            write_variables(w, &table.variables)?;
            write_structure(w, definition, structure)
        })?;
    Ok(())
}

fn write_variables(w: &mut XmlWriter, variables: &[Variable]) -> std::io::Result<()> {
    w.create_element("ModelVariables").write_inner_content(|w| {
        for (vr, v) in variables.iter().enumerate() {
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
            let start = v.start.as_ref().map(start);
            let min = v.min.map(|m| m.to_string());
            let max = v.max.map(|m| m.to_string());
            let derivative = v.derivative.map(|d| (d + 1).to_string());
            w.create_element("ScalarVariable").with_attributes(attributes).write_inner_content(|w| {
                let mut typed = Vec::new();
                typed.extend(v.unit.map(|u| ("unit", u.name())));
                typed.extend(start.as_deref().map(|s| ("start", s)));
                typed.extend(min.as_deref().map(|m| ("min", m)));
                typed.extend(max.as_deref().map(|m| ("max", m)));
                typed.extend(derivative.as_deref().map(|d| ("derivative", d)));
                let element = match v.ty {
                    Type::Real => "Real",
                    Type::Integer => "Integer",
                    Type::String => "String",
                };
                w.create_element(element).with_attributes(typed).write_empty()?;
                Ok(())
            })?;
        }
        Ok(())
    })?;
    Ok(())
}

/// `<Unknown>` elements for the variables that satisfy `selected`, with their dependencies.
fn write_unknowns(
    w: &mut XmlWriter,
    variables: &[Variable],
    selected: impl Fn(&Variable) -> bool,
    dependencies: &[Vec<(usize, Kind)>],
) -> std::io::Result<()> {
    let variables = variables.iter().enumerate().filter(|(_, v)| selected(v));
    for ((index, _), deps) in variables.zip(dependencies) {
        let list = indices(deps.iter().map(|&(v, _)| v));
        let kinds = deps.iter().map(|(_, k)| k.name()).collect::<Vec<_>>().join(" ");
        let index = (index + 1).to_string();
        let mut attributes = vec![("index", index.as_str()), ("dependencies", list.as_str())];
        if !deps.is_empty() {
            attributes.push(("dependenciesKind", kinds.as_str()));
        }
        w.create_element("Unknown").with_attributes(attributes).write_empty()?;
    }
    Ok(())
}

fn write_structure(w: &mut XmlWriter, definition: &Definition, structure: &Structure) -> std::io::Result<()> {
    let variables = &definition.table.variables;
    let Structure { outputs, derivatives, initial } = structure;
    w.create_element("ModelStructure").write_inner_content(|w| {
        w.create_element("Outputs").write_inner_content(|w| write_unknowns(w, variables, |v| v.causality == Causality::Output, outputs))?;
        // The schema wants at least one Unknown in a Derivatives element: none without states.
        if !derivatives.is_empty() {
            w.create_element("Derivatives")
                .write_inner_content(|w| write_unknowns(w, variables, |v| v.derivative.is_some(), derivatives))?;
        }
        w.create_element("InitialUnknowns").write_inner_content(|w| {
            for (variable, deps) in initial.iter() {
                let index = (variable + 1).to_string();
                let list = indices(deps.iter().copied());
                w.create_element("Unknown").with_attributes([("index", index.as_str()), ("dependencies", list.as_str())]).write_empty()?;
            }
            Ok(())
        })?;
        Ok(())
    })?;
    Ok(())
}
