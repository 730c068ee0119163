//! The FMI 3.0 modelDescription.xml of a [`ModelDescription`] (Model Exchange and
//! Co-Simulation, one binary), from the same description as FMI 2.0's and checked by the same
//! rules ([`crate::fmi::xml::check_description`]), in the element order of
//! fmi3ModelDescription.xsd 3.0.2.
//!
//! Differences from FMI 2.0 that shape the file:
//! - value references are unique across types ([`super::value_reference`]), and the
//!   independent variable `time` (value reference 0) is declared;
//! - units, display units and nominals sit on a `<Float64Type>` per unit that the variable
//!   names with `declaredType` (rust-fmi's strict reader refuses `unit` on `<Float64>`; the
//!   standard allows either);
//! - `derivative` and the ModelStructure refer to value references; an output's dependencies
//!   are its declared inputs, every continuous state and `time`.

use std::collections::BTreeMap;

use quick_xml::Writer;
use quick_xml::events::{BytesDecl, Event};

use super::{TIME_VR, cs_capabilities, me_capabilities, type_name, value_reference};
use crate::fmi::guid;
use crate::fmi::model::{Causality, ModelDescription, Value, VarType, Variable};
use crate::fmi::xml::*;

/// The FMI 3.0 modelDescription.xml of `desc`.
///
/// # Panics
/// If the description breaks a rule of the standard; see [`try_model_description_xml`].
pub fn model_description_xml(desc: &ModelDescription) -> String {
    try_model_description_xml(desc).unwrap_or_else(|problems| {
        panic!(
            "the description of {} is not a valid FMI 3.0 model description:\n{problems}",
            desc.model_identifier
        )
    })
}

/// The FMI 3.0 modelDescription.xml of `desc`, or every problem found in it, one per line.
pub fn try_model_description_xml(desc: &ModelDescription) -> Result<String, String> {
    let problems = check_description(desc);
    if !problems.is_empty() {
        return Err(problems.join("\n"));
    }
    Ok(write_description(desc))
}

/// The name of the `<Float64Type>` of a variable with a unit.
fn declared_type(v: &Variable) -> Option<String> {
    let unit = v.unit?;
    Some(match v.nominal {
        None => unit.to_string(),
        Some(n) => format!("{unit}, nominal {}", format_real(n)),
    })
}

fn write_description(desc: &ModelDescription) -> String {
    let mut out = XmlOut {
        writer: Writer::new_with_indent(Vec::new(), b' ', 2),
    };
    out.event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)));

    let mut root: Attrs = vec![
        ("fmiVersion", "3.0".into()),
        ("modelName", desc.model_name.clone()),
        ("instantiationToken", guid(desc)),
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
    ]);
    out.start("fmiModelDescription", &root);

    for (element, flags) in [
        ("ModelExchange", me_capabilities()),
        ("CoSimulation", cs_capabilities()),
    ] {
        out.empty(element, &capability_attributes(desc, &flags));
    }

    write_units(&mut out, desc);
    write_types(&mut out, desc);
    write_log_categories(&mut out, desc);
    write_default_experiment(&mut out, desc);

    out.start("ModelVariables", &vec![]);
    out.empty(
        "Float64",
        &vec![
            ("name", "time".into()),
            ("valueReference", TIME_VR.to_string()),
            ("description", "Simulation time".into()),
            ("causality", "independent".into()),
            ("variability", "continuous".into()),
        ],
    );
    for (i, v) in desc.variables.iter().enumerate() {
        let derivative = v.derivative_of.as_deref().map(|state| {
            let s = desc
                .variables
                .iter()
                .position(|s| s.name == state)
                .expect("checked: the state exists");
            value_reference(s)
        });
        write_variable(&mut out, value_reference(i), v, derivative);
    }
    out.end("ModelVariables");

    write_structure(&mut out, desc);

    out.end("fmiModelDescription");
    let mut xml = String::from_utf8(out.writer.into_inner()).expect("quick-xml writes UTF-8");
    xml.push('\n');
    xml
}

/// One `<Float64Type>` per unit (and nominal) the variables use, sorted by name.
fn write_types(out: &mut XmlOut, desc: &ModelDescription) {
    let types: BTreeMap<String, &Variable> = desc
        .variables
        .iter()
        .filter_map(|v| declared_type(v).map(|name| (name, v)))
        .collect();
    if types.is_empty() {
        return;
    }
    out.start("TypeDefinitions", &vec![]);
    for (name, v) in types {
        let mut attrs: Attrs = vec![("name", name)];
        attrs.extend(v.unit.map(|u| ("unit", u.to_owned())));
        attrs.extend(v.display_unit.map(|d| ("displayUnit", d.to_owned())));
        attrs.extend(v.nominal.map(|n| ("nominal", format_real(n))));
        out.empty("Float64Type", &attrs);
    }
    out.end("TypeDefinitions");
}

fn write_variable(out: &mut XmlOut, vr: u32, v: &Variable, derivative: Option<u32>) {
    let mut attrs: Attrs = vec![("name", v.name.clone()), ("valueReference", vr.to_string())];
    if !v.description.is_empty() {
        attrs.push(("description", v.description.clone()));
    }
    attrs.push(("causality", causality_name(v.causality).into()));
    attrs.push(("variability", variability_name(v.variability).into()));
    if let Some(i) = v.initial {
        attrs.push(("initial", initial_name(i).into()));
    }
    attrs.extend(declared_type(v).map(|t| ("declaredType", t)));
    if let Some(d) = derivative {
        attrs.push(("derivative", d.to_string()));
    }
    let bound = |x: f64| match v.ty {
        // Checked integral and within i32 before writing.
        VarType::Integer => format!("{}", x as i32),
        _ => format_real(x),
    };
    attrs.extend(v.min.map(|min| ("min", bound(min))));
    attrs.extend(v.max.map(|max| ("max", bound(max))));
    let element = type_name(v.ty);
    match &v.start {
        Some(Value::String(s)) => {
            out.start(element, &attrs);
            out.empty("Start", &vec![("value", s.clone())]);
            out.end(element);
        }
        start => {
            if let Some(start) = start {
                let text = match start {
                    Value::Real(x) => format_real(*x),
                    Value::Integer(i) => i.to_string(),
                    Value::Boolean(b) => b.to_string(),
                    Value::String(_) => unreachable!("written above"),
                };
                attrs.push(("start", text));
            }
            out.empty(element, &attrs);
        }
    }
}

/// Outputs and the continuous-state derivatives (in the order of the state vector) with their
/// dependencies (inputs, continuous states and, for an output of time itself, `time`; no
/// attribute: all knowns), and the initial unknowns (the set of both standards), each in
/// ascending value reference.
/// A ModelStructure element for variable `i` with its dependencies.
fn write_unknown(out: &mut XmlOut, desc: &ModelDescription, element: &str, i: usize) {
    let v = &desc.variables[i];
    let mut attrs: Attrs = vec![("valueReference", value_reference(i).to_string())];
    if let Some(deps) = dependency_indices(desc, v) {
        let time = v.explicit_time.then_some(TIME_VR);
        let list: Vec<String> = time
            .into_iter()
            .chain(deps.into_iter().map(value_reference))
            .map(|vr| vr.to_string())
            .collect();
        attrs.push(("dependencies", list.join(" ")));
    }
    out.empty(element, &attrs);
}

fn write_structure(out: &mut XmlOut, desc: &ModelDescription) {
    out.start("ModelStructure", &vec![]);
    for (i, v) in desc.variables.iter().enumerate() {
        if v.causality == Causality::Output {
            write_unknown(out, desc, "Output", i);
        }
    }
    for (_, d) in desc.continuous_states() {
        write_unknown(out, desc, "ContinuousStateDerivative", d);
    }
    let states = state_indices(desc);
    for i in (0..desc.variables.len()).filter(|&i| is_initial_unknown(desc, &states, i)) {
        out.empty(
            "InitialUnknown",
            &vec![("valueReference", value_reference(i).to_string())],
        );
    }
    out.end("ModelStructure");
}
