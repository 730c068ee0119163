use super::*;
use crate::fmi::LAYER_LOG_CATEGORIES;
use crate::fmi::model::{DefaultExperiment, Initial, Variability, Variable};

/// A small element tree read back with quick-xml, to test what was written.
#[derive(Debug)]
pub(crate) struct Node {
    pub name: String,
    pub attrs: Vec<(String, String)>,
    pub children: Vec<Node>,
}

impl Node {
    pub fn parse(xml: &str) -> Node {
        use quick_xml::Reader;
        let mut reader = Reader::from_str(xml);
        let mut stack: Vec<Node> = vec![Node::new("#document", &BytesStart::new("doc"))];
        loop {
            match reader.read_event().expect("well-formed XML") {
                Event::Start(e) => stack.push(Node::new(e.name().as_ref(), &e)),
                Event::Empty(e) => {
                    let node = Node::new(e.name().as_ref(), &e);
                    stack.last_mut().unwrap().children.push(node);
                }
                Event::End(_) => {
                    let node = stack.pop().unwrap();
                    stack.last_mut().unwrap().children.push(node);
                }
                Event::Eof => break,
                _ => {}
            }
        }
        assert_eq!(stack.len(), 1, "unbalanced elements");
        let mut doc = stack.pop().unwrap();
        assert_eq!(doc.children.len(), 1, "exactly one root element");
        doc.children.pop().unwrap()
    }

    fn new(name: &str, e: &BytesStart<'_>) -> Node {
        let attrs = e
            .attributes()
            .map(|a| {
                let a = a.expect("well-formed attribute");
                (
                    a.key.as_ref().to_owned(),
                    a.normalized_value(quick_xml::XmlVersion::Explicit1_0)
                        .expect("valid escapes")
                        .into_owned(),
                )
            })
            .collect();
        Node {
            name: name.to_owned(),
            attrs,
            children: Vec::new(),
        }
    }

    pub fn attr(&self, key: &str) -> Option<&str> {
        self.attrs
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.as_str())
    }

    pub fn child(&self, name: &str) -> &Node {
        self.children
            .iter()
            .find(|c| c.name == name)
            .unwrap_or_else(|| panic!("<{}> has no <{name}>", self.name))
    }

    pub fn children_named<'a>(&'a self, name: &'a str) -> impl Iterator<Item = &'a Node> + 'a {
        self.children.iter().filter(move |c| c.name == name)
    }

    pub fn child_names(&self) -> Vec<&str> {
        self.children.iter().map(|c| c.name.as_str()).collect()
    }
}

const TRICKY: &str = "a <b> & \"c\" 'd'\nnew line\ttab";

fn real(name: &str, vr: u32, causality: Causality, variability: Variability) -> Variable {
    Variable::new(name, vr, VarType::Real, causality, variability)
}

/// A description touching every feature of the writer.
fn sample() -> ModelDescription {
    use Causality as C;
    use Variability as V;
    ModelDescription {
        identity: String::new(),
        provides_derivatives: false,
        model_name: "Sample model".into(),
        model_identifier: "Sample".into(),
        description: TRICKY.into(),
        version: "1.2.3".into(),
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 2.5,
            tolerance: 1e-8,
            step_size: 0.01,
        },
        log_categories: vec![("logPhysics".into(), "Physics messages".into())],
        variables: vec![
            real("time", 0, C::Independent, V::Continuous),
            Variable {
                description: "joint angle".into(),
                unit: Some("rad"),
                display_unit: Some("deg"),
                start: Some(Value::Real(0.1 + 0.2)),
                min: Some(-std::f64::consts::PI),
                max: Some(std::f64::consts::PI),
                ..real("arm.q_start[1]", 1, C::Parameter, V::Fixed)
            },
            Variable {
                unit: Some("N.m"),
                start: Some(Value::Real(0.0)),
                ..real("arm.torque_in", 2, C::Input, V::Continuous)
            },
            Variable {
                unit: Some("rad"),
                display_unit: Some("deg"),
                dependencies: Some(vec![]),
                ..real("arm.q[1]", 3, C::Output, V::Continuous)
            },
            Variable {
                unit: Some("rad/s"),
                dependencies: Some(vec!["arm.torque_in".into(), "time".into()]),
                ..real("arm.dq[1]", 4, C::Output, V::Continuous)
            },
            Variable {
                initial: Some(Initial::Exact),
                start: Some(Value::Real(1e-300)),
                ..real("arm.exact_out", 5, C::Output, V::Continuous)
            },
            Variable {
                unit: Some("kg.m2"),
                ..real("arm.I_total", 6, C::CalculatedParameter, V::Fixed)
            },
            Variable {
                start: Some(Value::Integer(2)),
                min: Some(1.0),
                max: Some(2.0),
                ..Variable::new("drive", 0, VarType::Integer, C::Parameter, V::Fixed)
            },
            Variable {
                start: Some(Value::Boolean(true)),
                ..Variable::new("arm.lock[2]", 0, VarType::Boolean, C::Parameter, V::Fixed)
            },
            Variable {
                start: Some(Value::String(TRICKY.into())),
                ..Variable::new("label", 0, VarType::String, C::Parameter, V::Fixed)
            },
            real("arm.hidden", 7, C::Local, V::Continuous),
        ],
    }
}

fn index_of(desc: &ModelDescription, name: &str) -> usize {
    desc.variables.iter().position(|v| v.name == name).unwrap() + 1
}

#[test]
fn top_level_elements_follow_the_xsd_order() {
    let root = Node::parse(&model_description_xml(&sample()));
    assert_eq!(root.name, "fmiModelDescription");
    assert_eq!(
        root.child_names(),
        [
            "ModelExchange",
            "CoSimulation",
            "UnitDefinitions",
            "LogCategories",
            "DefaultExperiment",
            "ModelVariables",
            "ModelStructure"
        ]
    );
    assert_eq!(
        root.child("ModelStructure").child_names(),
        ["Outputs", "InitialUnknowns"]
    );
}

#[test]
fn root_attributes() {
    let desc = sample();
    let root = Node::parse(&model_description_xml(&desc));
    assert_eq!(root.attr("fmiVersion"), Some("2.0"));
    assert_eq!(root.attr("modelName"), Some("Sample model"));
    assert_eq!(root.attr("guid"), Some(guid(&desc).as_str()));
    assert_eq!(root.attr("version"), Some("1.2.3"));
    assert_eq!(root.attr("variableNamingConvention"), Some("structured"));
    assert_eq!(root.attr("numberOfEventIndicators"), Some("0"));
    assert!(
        root.attr("generationTool")
            .unwrap()
            .starts_with("spacerobot-fmu ")
    );
}

#[test]
fn special_characters_are_escaped_and_read_back() {
    let xml = model_description_xml(&sample());
    // No raw newline or quote inside any attribute: every attribute line is intact.
    assert!(!xml.contains("<b>"));
    let root = Node::parse(&xml);
    assert_eq!(root.attr("description"), Some(TRICKY));
    let label = root
        .child("ModelVariables")
        .children_named("ScalarVariable")
        .find(|v| v.attr("name") == Some("label"))
        .unwrap();
    assert_eq!(label.child("String").attr("start"), Some(TRICKY));
}

#[test]
fn co_simulation_flags_are_the_layers() {
    let root = Node::parse(&model_description_xml(&sample()));
    let cs = root.child("CoSimulation");
    assert_eq!(cs.attr("modelIdentifier"), Some("Sample"));
    assert_eq!(cs.attrs.len(), CS_CAPABILITIES.len() + 1);
    for (flag, value) in CS_CAPABILITIES {
        assert_eq!(cs.attr(flag), Some(*value), "{flag}");
    }
}

#[test]
fn only_used_units_with_their_display_units() {
    let root = Node::parse(&model_description_xml(&sample()));
    let units: Vec<&Node> = root
        .child("UnitDefinitions")
        .children_named("Unit")
        .collect();
    let names: Vec<&str> = units.iter().map(|u| u.attr("name").unwrap()).collect();
    // Table order, each once, nothing unused (e.g. no "m").
    assert_eq!(names, ["rad", "rad/s", "kg.m2", "N.m"]);

    let rad = units[0];
    assert_eq!(rad.child("BaseUnit").attrs, [("rad".into(), "1".into())]);
    let deg = rad.child("DisplayUnit");
    assert_eq!(deg.attr("name"), Some("deg"));
    let factor: f64 = deg.attr("factor").unwrap().parse().unwrap();
    assert_eq!(factor, 180.0 / std::f64::consts::PI);
    assert_eq!(deg.attr("offset"), None);

    let torque = units[3].child("BaseUnit");
    assert_eq!(torque.attr("kg"), Some("1"));
    assert_eq!(torque.attr("m"), Some("2"));
    assert_eq!(torque.attr("s"), Some("-2"));
    assert_eq!(torque.attrs.len(), 3);
}

#[test]
fn log_categories_layer_first() {
    let root = Node::parse(&model_description_xml(&sample()));
    let names: Vec<&str> = root
        .child("LogCategories")
        .children_named("Category")
        .map(|c| c.attr("name").unwrap())
        .collect();
    let mut expected: Vec<&str> = LAYER_LOG_CATEGORIES.iter().map(|(n, _)| *n).collect();
    expected.push("logPhysics");
    assert_eq!(names, expected);
}

#[test]
fn variables_in_order_with_attributes_and_exact_starts() {
    let desc = sample();
    let root = Node::parse(&model_description_xml(&desc));
    let vars: Vec<&Node> = root
        .child("ModelVariables")
        .children_named("ScalarVariable")
        .collect();
    assert_eq!(vars.len(), desc.variables.len());
    for (node, v) in vars.iter().zip(&desc.variables) {
        assert_eq!(node.attr("name"), Some(v.name.as_str()));
        assert_eq!(node.attr("valueReference"), Some(v.vr.to_string().as_str()));
        assert_eq!(node.children.len(), 1);
        assert_eq!(node.children[0].name, type_name(v.ty));
    }
    let q = vars[1];
    assert_eq!(q.attr("causality"), Some("parameter"));
    assert_eq!(q.attr("variability"), Some("fixed"));
    assert_eq!(
        q.attr("initial"),
        None,
        "left out when the model leaves it out"
    );
    assert_eq!(q.attr("description"), Some("joint angle"));
    let r = q.child("Real");
    assert_eq!(r.attr("unit"), Some("rad"));
    assert_eq!(r.attr("displayUnit"), Some("deg"));
    assert_eq!(r.attr("start").unwrap().parse::<f64>().unwrap(), 0.1 + 0.2);
    assert_eq!(
        r.attr("min").unwrap().parse::<f64>().unwrap(),
        -std::f64::consts::PI
    );
    assert_eq!(vars[5].attr("initial"), Some("exact"));
    assert_eq!(
        vars[5].child("Real").attr("start").unwrap().parse::<f64>(),
        Ok(1e-300)
    );
    let drive = vars[7].child("Integer");
    assert_eq!(
        (drive.attr("start"), drive.attr("min"), drive.attr("max")),
        (Some("2"), Some("1"), Some("2"))
    );
    assert_eq!(vars[8].child("Boolean").attr("start"), Some("true"));
}

#[test]
fn real_formatting_round_trips() {
    for x in [
        0.1 + 0.2,
        1e-300,
        f64::MIN_POSITIVE,
        5e-324,
        f64::MAX,
        -123_456_789.123_456_79,
        std::f64::consts::PI,
        0.0,
        -0.0,
        1e21,
    ] {
        let text = format_real(x);
        let back: f64 = text.parse().unwrap();
        assert_eq!(back.to_bits(), x.to_bits(), "{x} -> {text}");
        assert!(!text.contains("inf") && !text.contains('N'), "{text}");
    }
    assert_eq!(format_real(f64::INFINITY), "INF");
    assert_eq!(format_real(f64::NEG_INFINITY), "-INF");
}

#[test]
fn outputs_list_dependencies_as_sorted_indices() {
    let desc = sample();
    let root = Node::parse(&model_description_xml(&desc));
    let outputs: Vec<&Node> = root
        .child("ModelStructure")
        .child("Outputs")
        .children_named("Unknown")
        .collect();
    let q = index_of(&desc, "arm.q[1]").to_string();
    let dq = index_of(&desc, "arm.dq[1]").to_string();
    let exact = index_of(&desc, "arm.exact_out").to_string();
    assert_eq!(outputs.len(), 3);
    assert_eq!(outputs[0].attr("index"), Some(q.as_str()));
    assert_eq!(
        outputs[0].attr("dependencies"),
        Some(""),
        "depends on nothing"
    );
    assert_eq!(outputs[1].attr("index"), Some(dq.as_str()));
    // "arm.torque_in" (3) was named before "time" (1): written in ascending order.
    let expected = format!(
        "{} {}",
        index_of(&desc, "time"),
        index_of(&desc, "arm.torque_in")
    );
    assert_eq!(outputs[1].attr("dependencies"), Some(expected.as_str()));
    assert_eq!(outputs[2].attr("index"), Some(exact.as_str()));
    assert_eq!(
        outputs[2].attr("dependencies"),
        None,
        "depends on all knowns"
    );
}

#[test]
fn initial_unknowns_are_calculated_outputs_and_calculated_parameters() {
    let desc = sample();
    let root = Node::parse(&model_description_xml(&desc));
    let unknowns: Vec<&Node> = root
        .child("ModelStructure")
        .child("InitialUnknowns")
        .children_named("Unknown")
        .collect();
    let indices: Vec<String> = unknowns
        .iter()
        .map(|u| u.attr("index").unwrap().to_owned())
        .collect();
    // Not arm.exact_out (initial="exact"), not the local, not inputs or parameters.
    let expected: Vec<String> = ["arm.q[1]", "arm.dq[1]", "arm.I_total"]
        .iter()
        .map(|n| index_of(&desc, n).to_string())
        .collect();
    assert_eq!(indices, expected);
    assert!(unknowns.iter().all(|u| u.attr("dependencies").is_none()));
}

#[test]
fn default_experiment_round_trips() {
    let root = Node::parse(&model_description_xml(&sample()));
    let e = root.child("DefaultExperiment");
    assert_eq!(e.attr("startTime"), Some("0.0"));
    assert_eq!(e.attr("stopTime"), Some("2.5"));
    assert_eq!(e.attr("tolerance"), Some("1e-8"));
    assert_eq!(e.attr("stepSize"), Some("0.01"));
}

#[test]
fn output_is_deterministic() {
    assert_eq!(
        model_description_xml(&sample()),
        model_description_xml(&sample())
    );
}

fn problems_with(change: impl FnOnce(&mut ModelDescription)) -> String {
    let mut desc = sample();
    change(&mut desc);
    try_model_description_xml(&desc).expect_err("should be rejected")
}

fn var<'a>(desc: &'a mut ModelDescription, name: &str) -> &'a mut Variable {
    desc.variables.iter_mut().find(|v| v.name == name).unwrap()
}

#[test]
fn the_sample_is_valid() {
    assert_eq!(check_description(&sample()), Vec::<String>::new());
}

#[test]
fn rejects_unknown_units_and_foreign_display_units() {
    let p = problems_with(|d| var(d, "arm.q[1]").unit = Some("furlong"));
    assert!(p.contains("unknown unit \"furlong\""), "{p}");
    let p = problems_with(|d| var(d, "arm.dq[1]").display_unit = Some("deg"));
    assert!(
        p.contains("display unit \"deg\" is not defined for unit \"rad/s\""),
        "{p}"
    );
    let p = problems_with(|d| var(d, "drive").unit = Some("1"));
    assert!(p.contains("only Real variables have units"), "{p}");
}

#[test]
#[should_panic(expected = "unknown unit")]
fn model_description_xml_panics_on_an_unknown_unit() {
    let mut desc = sample();
    var(&mut desc, "arm.q[1]").unit = Some("parsec");
    model_description_xml(&desc);
}

#[test]
fn rejects_illegal_causality_variability_initial() {
    let p = problems_with(|d| var(d, "arm.torque_in").variability = Variability::Fixed);
    assert!(
        p.contains("causality Input with variability Fixed is not allowed"),
        "{p}"
    );
    let p = problems_with(|d| var(d, "arm.q_start[1]").initial = Some(Initial::Calculated));
    assert!(p.contains("initial Calculated is not allowed"), "{p}");
    let p = problems_with(|d| var(d, "arm.torque_in").initial = Some(Initial::Exact));
    assert!(p.contains("initial Exact is not allowed"), "{p}");
    let p = problems_with(|d| var(d, "drive").variability = Variability::Continuous);
    assert!(p.contains("cannot be continuous"), "{p}");
}

#[test]
fn rejects_missing_and_forbidden_start_values() {
    let p = problems_with(|d| var(d, "arm.q_start[1]").start = None);
    assert!(p.contains("\"arm.q_start[1]\": needs a start value"), "{p}");
    let p = problems_with(|d| var(d, "arm.torque_in").start = None);
    assert!(p.contains("needs a start value"), "{p}");
    let p = problems_with(|d| var(d, "arm.q[1]").start = Some(Value::Real(1.0)));
    assert!(p.contains("must not have a start value"), "{p}");
    let p = problems_with(|d| var(d, "time").start = Some(Value::Real(0.0)));
    assert!(p.contains("must not have a start value"), "{p}");
    let p = problems_with(|d| var(d, "drive").start = Some(Value::Real(2.0)));
    assert!(p.contains("is not of type Integer"), "{p}");
    let p = problems_with(|d| var(d, "arm.q_start[1]").start = Some(Value::Real(f64::NAN)));
    assert!(p.contains("not finite"), "{p}");
    let p = problems_with(|d| var(d, "arm.q_start[1]").start = Some(Value::Real(4.0)));
    assert!(p.contains("outside"), "{p}");
    let p = problems_with(|d| var(d, "drive").max = Some(2.5));
    assert!(p.contains("not a finite Integer"), "{p}");
}

#[test]
fn rejects_bad_dependencies() {
    let p = problems_with(|d| var(d, "arm.q[1]").dependencies = Some(vec!["nope".into()]));
    assert!(
        p.contains("depends on \"nope\", which is not a variable"),
        "{p}"
    );
    let p =
        problems_with(|d| var(d, "arm.q[1]").dependencies = Some(vec!["arm.q_start[1]".into()]));
    assert!(
        p.contains("not an input, the independent variable or a continuous state"),
        "{p}"
    );
    let p = problems_with(|d| var(d, "arm.I_total").dependencies = Some(vec![]));
    assert!(
        p.contains("only written for outputs and state derivatives"),
        "{p}"
    );
}

#[test]
fn rejects_duplicates_and_bad_identifiers() {
    let p = problems_with(|d| var(d, "arm.dq[1]").name = "arm.q[1]".into());
    assert!(p.contains("\"arm.q[1]\" is not unique"), "{p}");
    let p = problems_with(|d| var(d, "arm.dq[1]").vr = 3);
    assert!(p.contains("Real value reference 3"), "{p}");
    // Same number, other base type: allowed (value references are unique per type).
    let mut desc = sample();
    var(&mut desc, "drive").vr = 3;
    assert!(try_model_description_xml(&desc).is_ok());
    let p = problems_with(|d| d.model_identifier = "my model".into());
    assert!(p.contains("must be a C identifier"), "{p}");
    let p = problems_with(|d| d.log_categories.push(("logCalls".into(), String::new())));
    assert!(p.contains("\"logCalls\" is declared twice"), "{p}");
    let p = problems_with(|d| d.default_experiment.step_size = 0.0);
    assert!(p.contains("DefaultExperiment"), "{p}");
}

#[test]
fn structured_names() {
    for good in [
        "x",
        "base.I.xx",
        "mission.q[1]",
        "a[1,2].b_3[10]",
        "der(x)",
        "der(arm.q[1],2)",
        "der(a[1,2])",
        "'a b'.c",
        "'it\\'s'",
        "_hidden",
    ] {
        assert!(is_structured_name(good), "{good}");
    }
    for bad in [
        "", "1x", "a..b", "a.", ".a", "a[]", "a[1", "a[x]", "q 1", "a-b", "der(x", "der(x,)", "''",
        "a[1]b",
    ] {
        assert!(!is_structured_name(bad), "{bad}");
    }
    let p = problems_with(|d| var(d, "drive").name = "drive mode".into());
    assert!(
        p.contains("does not follow variableNamingConvention"),
        "{p}"
    );
}

#[test]
fn effective_initial_defaults() {
    use Causality as C;
    use Variability as V;
    assert_eq!(
        effective_initial(C::Parameter, V::Fixed, None),
        Ok(Some(Initial::Exact))
    );
    assert_eq!(
        effective_initial(C::Output, V::Continuous, None),
        Ok(Some(Initial::Calculated))
    );
    assert_eq!(
        effective_initial(C::CalculatedParameter, V::Tunable, None),
        Ok(Some(Initial::Calculated))
    );
    assert_eq!(effective_initial(C::Input, V::Continuous, None), Ok(None));
    assert_eq!(
        effective_initial(C::Output, V::Constant, None),
        Ok(Some(Initial::Exact))
    );
    assert!(effective_initial(C::Independent, V::Fixed, None).is_err());
    assert!(effective_initial(C::Parameter, V::Continuous, None).is_err());
}

/// fmi-schema (the rust-fmi importer's parser) reads what we write.
#[test]
fn fmi_schema_parses_it_back() {
    use fmi_schema::fmi2::{self as s, Fmi2ModelDescription};
    let desc = sample();
    let md: Fmi2ModelDescription = model_description_xml(&desc).parse().unwrap();
    assert_eq!(md.fmi_version, "2.0");
    assert_eq!(md.guid, guid(&desc));
    assert_eq!(md.model_name, desc.model_name);
    assert_eq!(md.description.as_deref(), Some(TRICKY));
    let cs = md.co_simulation.as_ref().unwrap();
    assert_eq!(cs.model_identifier, "Sample");
    assert_eq!(cs.can_get_and_set_fmu_state, Some(true));
    assert_eq!(cs.can_interpolate_inputs, Some(false));
    assert_eq!(md.num_variables(), desc.variables.len());
    for (sv, v) in md.get_model_variables().zip(&desc.variables) {
        assert_eq!(sv.name, v.name);
        assert_eq!(sv.value_reference, v.vr);
        assert_eq!(sv.causality.to_string(), causality_name(v.causality));
        match (&sv.elem, &v.start) {
            (s::ScalarVariableElement::Real(r), start) => {
                let expected = match start {
                    Some(Value::Real(x)) => Some(*x),
                    _ => None,
                };
                assert_eq!(r.start, expected, "{}", v.name);
            }
            (s::ScalarVariableElement::Integer(i), Some(Value::Integer(n))) => {
                assert_eq!(i.start, Some(*n))
            }
            (s::ScalarVariableElement::Boolean(b), Some(Value::Boolean(x))) => {
                assert_eq!(b.start, Some(*x))
            }
            (s::ScalarVariableElement::String, Some(Value::String(_))) => {}
            (elem, start) => panic!("{}: {elem:?} with start {start:?}", v.name),
        }
    }
    let units = &md.unit_definitions.as_ref().unwrap().units;
    assert_eq!(units.len(), 4);
    assert_eq!(units[0].name, "rad");
    assert_eq!(units[0].base_unit.as_ref().unwrap().rad, Some(1));
    assert_eq!(
        units[0].display_unit[0].factor,
        Some(180.0 / std::f64::consts::PI)
    );

    let outputs = &md.model_structure.outputs.unknowns;
    let q = index_of(&desc, "arm.q[1]") as u32;
    let dq = index_of(&desc, "arm.dq[1]") as u32;
    assert_eq!(outputs[0].index, q);
    assert!(outputs[0].dependencies.is_empty());
    assert_eq!(outputs[1].index, dq);
    assert_eq!(
        outputs[1].dependencies,
        [
            index_of(&desc, "time") as u32,
            index_of(&desc, "arm.torque_in") as u32
        ]
    );
    let initial: Vec<u32> = md
        .model_structure
        .initial_unknowns
        .unknowns
        .iter()
        .map(|u| u.index)
        .collect();
    assert_eq!(initial, [q, dq, index_of(&desc, "arm.I_total") as u32]);
    let categories = &md.log_categories.as_ref().unwrap().categories;
    assert_eq!(categories.len(), LAYER_LOG_CATEGORIES.len() + 1);
    assert_eq!(md.default_experiment.as_ref().unwrap().stop_time, Some(2.5));
}
