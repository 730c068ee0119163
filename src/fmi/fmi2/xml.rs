//! The FMI 2.0 modelDescription.xml of a [`ModelDescription`], one file for both interfaces
//! (`<ModelExchange>` and `<CoSimulation>`, one binary), written with quick-xml in the element
//! order of fmi2ModelDescription.xsd (fmi-schema's own writer orders elements in a way the XSD
//! rejects). The description is checked first against the rules of the standard that the XSD
//! cannot express ([`crate::fmi::xml::check_description`]), so a bad variable table fails at
//! generation time, in the model's own tests.

use std::collections::HashMap;

use quick_xml::Writer;
#[cfg(test)]
use quick_xml::events::BytesStart;
use quick_xml::events::{BytesDecl, Event};

use crate::fmi::guid;
use crate::fmi::model::{Causality, ModelDescription, Value, VarType, Variable};
use crate::fmi::xml::*;

use super::{CS_CAPABILITIES, ME_CAPABILITIES, type_name};

/// The modelDescription.xml of `desc`.
///
/// # Panics
/// If the description breaks a rule of the standard or uses a unit the writer does not know;
/// the message lists every problem. Use [`try_model_description_xml`] to get them as an error.
pub fn model_description_xml(desc: &ModelDescription) -> String {
    try_model_description_xml(desc).unwrap_or_else(|problems| {
        panic!(
            "the description of {} is not a valid FMI 2.0 model description:\n{problems}",
            desc.model_identifier
        )
    })
}

/// The modelDescription.xml of `desc`, or every problem found in it, one per line.
pub fn try_model_description_xml(desc: &ModelDescription) -> Result<String, String> {
    let problems = check_description(desc);
    if !problems.is_empty() {
        return Err(problems.join("\n"));
    }
    Ok(write_description(desc))
}

fn write_description(desc: &ModelDescription) -> String {
    let mut out = XmlOut {
        writer: Writer::new_with_indent(Vec::new(), b' ', 2),
    };
    out.event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)));

    let mut root: Attrs = vec![
        ("fmiVersion", "2.0".into()),
        ("modelName", desc.model_name.clone()),
        ("guid", guid(desc)),
    ];
    if !desc.description.is_empty() {
        root.push(("description", desc.description.clone()));
    }
    if !desc.version.is_empty() {
        root.push(("version", desc.version.clone()));
    }
    root.extend([
        ("license", env!("CARGO_PKG_LICENSE").to_owned()),
        (
            "generationTool",
            concat!(env!("CARGO_PKG_NAME"), " ", env!("CARGO_PKG_VERSION")).to_owned(),
        ),
        ("variableNamingConvention", "structured".into()),
        ("numberOfEventIndicators", "0".into()),
    ]);
    out.start("fmiModelDescription", &root);

    for (element, flags) in [
        ("ModelExchange", ME_CAPABILITIES),
        ("CoSimulation", CS_CAPABILITIES),
    ] {
        out.empty(element, &capability_attributes(desc, flags));
    }

    write_units(&mut out, desc);
    write_log_categories(&mut out, desc);
    write_default_experiment(&mut out, desc);

    let index_of: HashMap<&str, usize> = desc
        .variables
        .iter()
        .enumerate()
        .map(|(i, v)| (v.name.as_str(), i + 1))
        .collect();
    out.start("ModelVariables", &vec![]);
    for (i, v) in desc.variables.iter().enumerate() {
        let derivative = v.derivative_of.as_deref().map(|s| index_of[s]);
        write_variable(&mut out, i + 1, v, derivative);
    }
    out.end("ModelVariables");

    write_structure(&mut out, desc);

    out.end("fmiModelDescription");
    let mut xml = String::from_utf8(out.writer.into_inner()).expect("quick-xml writes UTF-8");
    xml.push('\n');
    xml
}

/// One `<ScalarVariable>`; `derivative`: the 1-based index of the state it is the
/// derivative of.
fn write_variable(out: &mut XmlOut, index: usize, v: &Variable, derivative: Option<usize>) {
    let mut attrs: Attrs = vec![
        ("name", v.name.clone()),
        ("valueReference", v.vr.to_string()),
    ];
    if !v.description.is_empty() {
        attrs.push(("description", v.description.clone()));
    }
    attrs.push(("causality", causality_name(v.causality).into()));
    attrs.push(("variability", variability_name(v.variability).into()));
    if let Some(i) = v.initial {
        attrs.push(("initial", initial_name(i).into()));
    }
    out.event(Event::Comment(quick_xml::events::BytesText::from_escaped(
        format!(" index {index} "),
    )));
    out.start("ScalarVariable", &attrs);

    let mut typed: Attrs = Vec::new();
    if let Some(d) = derivative {
        typed.push(("derivative", d.to_string()));
    }
    if let Some(u) = v.unit {
        typed.push(("unit", u.into()));
    }
    if let Some(du) = v.display_unit {
        typed.push(("displayUnit", du.into()));
    }
    if let Some(nominal) = v.nominal {
        typed.push(("nominal", format_real(nominal)));
    }
    let bound = |x: f64| match v.ty {
        // Checked integral and within i32 before writing.
        VarType::Integer => format!("{}", x as i32),
        _ => format_real(x),
    };
    if let Some(min) = v.min {
        typed.push(("min", bound(min)));
    }
    if let Some(max) = v.max {
        typed.push(("max", bound(max)));
    }
    if let Some(start) = &v.start {
        let text = match start {
            Value::Real(x) => format_real(*x),
            Value::Integer(i) => i.to_string(),
            Value::Boolean(b) => b.to_string(),
            Value::String(s) => s.clone(),
        };
        typed.push(("start", text));
    }
    out.empty(type_name(v.ty), &typed);
    out.end("ScalarVariable");
}

/// Outputs and Derivatives (the state vector's order) with their dependencies (inputs and
/// continuous states; FMI 2.0 2.2.8; no attribute: all knowns); InitialUnknowns (outputs, states and derivatives whose
/// `initial` is approx or calculated, and calculated parameters), in ascending index order,
/// without a dependencies attribute, i.e. depending on all knowns.
fn write_structure(out: &mut XmlOut, desc: &ModelDescription) {
    let outputs: Vec<(usize, &Variable)> = desc
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, v)| (i + 1, v))
        .collect();
    let derivatives: Vec<(usize, &Variable)> = desc
        .continuous_states()
        .iter()
        .map(|&(_, d)| (d + 1, &desc.variables[d]))
        .collect();
    let states = state_indices(desc);
    let initial_unknowns: Vec<usize> = (0..desc.variables.len())
        .filter(|&i| is_initial_unknown(desc, &states, i))
        .map(|i| i + 1)
        .collect();

    if outputs.is_empty() && derivatives.is_empty() && initial_unknowns.is_empty() {
        out.empty("ModelStructure", &vec![]);
        return;
    }
    out.start("ModelStructure", &vec![]);
    if !outputs.is_empty() {
        out.start("Outputs", &vec![]);
        for (index, v) in outputs {
            write_unknown(out, desc, index, v);
        }
        out.end("Outputs");
    }
    if !derivatives.is_empty() {
        out.start("Derivatives", &vec![]);
        for (index, v) in derivatives {
            write_unknown(out, desc, index, v);
        }
        out.end("Derivatives");
    }
    if !initial_unknowns.is_empty() {
        out.start("InitialUnknowns", &vec![]);
        for index in initial_unknowns {
            out.empty("Unknown", &vec![("index", index.to_string())]);
        }
        out.end("InitialUnknowns");
    }
    out.end("ModelStructure");
}

/// An `<Unknown>` with its 1-based index and dependencies.
fn write_unknown(out: &mut XmlOut, desc: &ModelDescription, index: usize, v: &Variable) {
    let mut attrs: Attrs = vec![("index", index.to_string())];
    if let Some(deps) = dependency_indices(desc, v) {
        let list: Vec<String> = deps.iter().map(|i| (i + 1).to_string()).collect();
        attrs.push(("dependencies", list.join(" ")));
    }
    out.empty("Unknown", &attrs);
}

#[cfg(test)]
mod tests;
