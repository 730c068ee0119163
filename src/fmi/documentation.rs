//! `documentation/index.html` of an FMU: the model's own introduction (static HTML written by
//! hand), then what the layer knows: the variable table, the default experiment, the
//! capabilities, and how to simulate the FMU with fmpy.

use std::fmt::Write as _;

// Everything generated is element text, where only <, > and & need escaping.
use quick_xml::escape::partial_escape as escape;

use super::model::{Causality, ModelDescription, Value, VarType, Variable};
use super::units::unit_definition;
use super::version::Version;
use super::xml::{causality_name, format_real, variability_name};
use super::{LAYER_LOG_CATEGORIES, guid};

/// The HTML page of `desc` in version `V`. `intro_html` (what the model is) and `about_html`
/// (references, licence) are trusted HTML fragments inserted as they are; everything from
/// `desc` is escaped.
pub fn documentation_html<V: Version>(
    desc: &ModelDescription,
    intro_html: &str,
    about_html: &str,
) -> String {
    let mut h = String::new();
    let title = escape(desc.model_name.as_str());
    // Writing to a String cannot fail; the results of write! are ignored for that reason.
    let _ = write!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <title>{title}</title>\n<style>\n{STYLE}</style>\n</head>\n<body>\n<h1>{title}</h1>\n"
    );
    if !desc.description.is_empty() {
        let _ = writeln!(
            h,
            "<p class=\"lead\">{}</p>",
            escape(desc.description.as_str())
        );
    }
    let _ = writeln!(
        h,
        "<section id=\"intro\">\n{}\n</section>",
        intro_html.trim()
    );

    h.push_str(
        "<h2 id=\"variables\">Variables</h2>\n<p>Values are exchanged in the unit shown; \
         the display unit, if any, is in parentheses.</p>\n<table>\n<thead><tr><th>Name</th>\
         <th>Causality</th><th>Variability</th><th>Type</th><th>Unit</th><th>Start</th>\
         <th>Range</th><th>Value reference</th><th>Description</th></tr></thead>\n<tbody>\n",
    );
    if let Some(time_vr) = V::TIME_VR {
        let _ = writeln!(
            h,
            "<tr><td><code>time</code></td><td>independent</td><td>continuous</td><td>{}</td>\
             <td>s</td><td></td><td></td><td>{time_vr}</td><td>Simulation time</td></tr>",
            V::type_name(VarType::Real)
        );
    }
    for (i, v) in desc.variables.iter().enumerate() {
        let ty = V::type_name(v.ty);
        let causality = causality_name(v.causality);
        let variability = variability_name(v.variability);
        let vr = V::value_reference(i, v);
        let unit = match (v.unit, v.display_unit) {
            (Some(u), Some(d)) => format!("{u} ({d})"),
            (Some(u), None) => u.to_owned(),
            _ => String::new(),
        };
        let range = match (v.min, v.max) {
            (None, None) => String::new(),
            (lo, hi) => format!(
                "[{}, {}]",
                lo.map_or("-&infin;".into(), |x| shown(v, x)),
                hi.map_or("&infin;".into(), |x| shown(v, x))
            ),
        };
        let _ = writeln!(
            h,
            "<tr><td><code>{}</code></td><td>{causality}</td><td>{variability}</td><td>{ty}</td>\
             <td>{}</td><td>{}</td><td>{range}</td><td>{}</td><td>{}</td></tr>",
            escape(v.name.as_str()),
            escape(unit.as_str()),
            start_text(v),
            vr,
            escape(v.description.as_str()),
        );
    }
    h.push_str("</tbody>\n</table>\n");

    let e = &desc.default_experiment;
    let _ = writeln!(
        h,
        "<h2 id=\"experiment\">Default experiment</h2>\n<p>From {} s to {} s, communication \
         step {} s, tolerance {}.</p>",
        format_real(e.start_time),
        format_real(e.stop_time),
        format_real(e.step_size),
        format_real(e.tolerance)
    );

    let token = V::TOKEN;
    let _ = writeln!(
        h,
        "<h2 id=\"usage\">Simulating it</h2>\n<p>An {} FMU for Co-Simulation and Model \
         Exchange (<code>modelIdentifier=\"{}\"</code>, {token} <code>{}</code>). With \
         <a href=\"https://github.com/CATIA-Systems/FMPy\">FMPy</a> (Model Exchange: \
         <code>fmi_type='ModelExchange'</code>, FMPy's solver integrates the model):</p>\n\
         <pre><code>{}</code></pre>",
        V::NAME,
        escape(desc.model_identifier.as_str()),
        escape(guid(desc).as_str()),
        escape(fmpy_example(desc).as_str())
    );

    h.push_str("<h2 id=\"capabilities\">Capabilities</h2>\n");
    let elements = [
        ("ModelExchange", V::model_exchange_capabilities()),
        ("CoSimulation", V::co_simulation_capabilities()),
    ];
    for (element, flags) in elements {
        let _ = writeln!(h, "<h3><code>&lt;{element}&gt;</code></h3>\n<ul>");
        for (flag, value) in flags {
            let _ = writeln!(h, "<li><code>{flag}=\"{value}\"</code></li>");
        }
        h.push_str("</ul>\n");
    }
    h.push_str("<h3>Log categories</h3>\n<ul>\n");
    let categories = LAYER_LOG_CATEGORIES.iter().map(|(n, d)| (*n, *d)).chain(
        desc.log_categories
            .iter()
            .map(|(n, d)| (n.as_str(), d.as_str())),
    );
    for (name, description) in categories {
        let _ = writeln!(
            h,
            "<li><code>{}</code>: {}</li>",
            escape(name),
            escape(description)
        );
    }
    h.push_str("</ul>\n");

    let _ = writeln!(
        h,
        "<section id=\"about\">\n{}\n</section>",
        about_html.trim()
    );
    h.push_str("</body>\n</html>\n");
    h
}

const STYLE: &str = "body { font-family: sans-serif; max-width: 70em; margin: 2em auto; \
                     padding: 0 1em; line-height: 1.4; }\n\
                     table { border-collapse: collapse; font-size: 0.9em; }\n\
                     th, td { border: 1px solid #bbb; padding: 0.2em 0.5em; text-align: left; \
                     vertical-align: top; }\n\
                     th { background: #eee; }\n\
                     pre { background: #f5f5f5; padding: 0.8em; overflow-x: auto; }\n";

/// A value in the variable's unit, followed by its display-unit value when there is one.
fn shown(v: &Variable, x: f64) -> String {
    let display = v.unit.and_then(unit_definition).and_then(|def| {
        def.display_units
            .iter()
            .find(|d| Some(d.name) == v.display_unit)
    });
    match display {
        Some(d) => format!(
            "{} ({:.6} {})",
            format_real(x),
            d.factor * x + d.offset,
            d.name
        ),
        None => format_real(x),
    }
}

fn start_text(v: &Variable) -> String {
    match &v.start {
        None => String::new(),
        Some(Value::Real(x)) => escape(shown(v, *x).as_str()).into_owned(),
        Some(Value::Integer(i)) => i.to_string(),
        Some(Value::Boolean(b)) => b.to_string(),
        Some(Value::String(s)) => format!("\"{}\"", escape(s.as_str())),
    }
}

/// A runnable fmpy call: the default experiment, one parameter set to its start value to show
/// the syntax, and the first few outputs recorded.
fn fmpy_example(desc: &ModelDescription) -> String {
    let e = &desc.default_experiment;
    let mut py = format!(
        "from fmpy import simulate_fmu\n\nresult = simulate_fmu(\n    '{}.fmu',\n    \
         fmi_type='CoSimulation',\n    stop_time={},\n    output_interval={},\n",
        desc.model_identifier,
        format_real(e.stop_time),
        format_real(e.step_size)
    );
    let parameter = desc
        .variables
        .iter()
        .find(|v| v.causality == Causality::Parameter && matches!(v.start, Some(Value::Real(_))));
    if let Some(p) = parameter
        && let Some(Value::Real(x)) = p.start
    {
        let _ = writeln!(
            py,
            "    start_values={{'{}': {}}},",
            p.name.replace('\'', "\\'"),
            format_real(x)
        );
    }
    let outputs: Vec<String> = desc
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .take(3)
        .map(|v| format!("'{}'", v.name.replace('\'', "\\'")))
        .collect();
    if !outputs.is_empty() {
        let _ = writeln!(py, "    output=[{}],", outputs.join(", "));
    }
    py.push_str(")\n");
    if let Some(first) = desc
        .variables
        .iter()
        .find(|v| v.causality == Causality::Output)
    {
        let _ = write!(
            py,
            "print(result['time'][-1], result['{}'][-1])",
            first.name
        );
    }
    py
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::model::{DefaultExperiment, Variability};
    use crate::fmi::version::TestVersion;

    fn desc() -> ModelDescription {
        ModelDescription {
            identity: String::new(),
            provides_derivatives: false,
            model_name: "Pendulum <test>".into(),
            model_identifier: "Pendulum".into(),
            description: "A & B".into(),
            version: "1".into(),
            default_experiment: DefaultExperiment {
                start_time: 0.0,
                stop_time: 3.0,
                tolerance: 1e-6,
                step_size: 0.05,
            },
            log_categories: vec![],
            variables: vec![
                Variable {
                    unit: Some("rad"),
                    display_unit: Some("deg"),
                    start: Some(Value::Real(std::f64::consts::FRAC_PI_6)),
                    description: "initial angle <phi0>".into(),
                    ..Variable::new(
                        "phi0",
                        0,
                        VarType::Real,
                        Causality::Parameter,
                        Variability::Fixed,
                    )
                },
                Variable {
                    unit: Some("rad"),
                    ..Variable::new(
                        "phi",
                        1,
                        VarType::Real,
                        Causality::Output,
                        Variability::Continuous,
                    )
                },
            ],
        }
    }

    #[test]
    fn page_has_intro_table_usage_and_about() {
        let html = documentation_html::<TestVersion>(&desc(), "<p>INTRO</p>", "<p>ABOUT</p>");
        assert!(html.starts_with("<!DOCTYPE html>"));
        assert!(html.contains("<title>Pendulum &lt;test&gt;</title>"));
        assert!(html.contains("<p class=\"lead\">A &amp; B</p>"));
        let intro = html.find("<p>INTRO</p>").unwrap();
        let table = html.find("<h2 id=\"variables\">").unwrap();
        let about = html.find("<p>ABOUT</p>").unwrap();
        assert!(intro < table && table < about);
        // The start in rad with its value in degrees, the description escaped.
        let start = format!("{:?} (30.000000 deg)", std::f64::consts::FRAC_PI_6);
        assert!(html.contains(&start), "{html}");
        assert!(html.contains("initial angle &lt;phi0&gt;"));
        assert!(html.contains(
            "<td><code>phi</code></td><td>output</td><td>continuous</td><td>Scalar</td>"
        ));
        assert!(html.contains("<li><code>canGetAndSetFMUstate=\"true\"</code></li>"));
        assert!(html.contains("An FMI test FMU"));
        assert!(html.contains(&guid(&desc())));
    }

    #[test]
    fn fmpy_snippet_uses_the_models_names() {
        let py = fmpy_example(&desc());
        assert!(py.contains("'Pendulum.fmu'"));
        assert!(py.contains("stop_time=3.0"));
        let start = format!("start_values={{'phi0': {:?}}}", std::f64::consts::FRAC_PI_6);
        assert!(py.contains(&start), "{py}");
        assert!(py.contains("output=['phi']"));
    }
}
