//! The committed golden files modelDescription/<modelIdentifier>.xml (FMI 2.0) and
//! modelDescription/fmi3/<modelIdentifier>.xml (FMI 3.0) are what the generator writes today
//! for every model the library serves, and the rust-fmi schema reads each back with the same
//! variables, value references, types, start values and structure.

use std::collections::HashMap;
use std::path::PathBuf;

use fmi_schema::fmi2::{Fmi2ModelDescription, ScalarVariableElement};
use fmi_schema::fmi3::Fmi3ModelDescription;
use fmi_schema::traits::FmiModelDescription;
use spacerobot_fmu::export::fmu_descriptions;
use spacerobot_fmu::fmi::fmi2::Fmi2;
use spacerobot_fmu::fmi::fmi2::xml::model_description_xml;
use spacerobot_fmu::fmi::fmi3::Fmi3;
use spacerobot_fmu::fmi::version::Version;
use spacerobot_fmu::fmi::xml::effective_initial;
use spacerobot_fmu::fmi::{Causality, Initial, ModelDescription, Value, VarType, guid};
use spacerobot_fmu::models::description::load;
use spacerobot_fmu::models::oscillator;
use spacerobot_fmu::robot::description::shipped;

/// The robots whose FMUs' descriptions are committed (the Makefile's GOLDEN_ROBOTS).
const GOLDEN_ROBOTS: &[&str] = &["paper.toml", "example3d.toml"];

fn descriptions() -> Vec<ModelDescription> {
    let mut out: Vec<ModelDescription> = GOLDEN_ROBOTS
        .iter()
        .flat_map(|file| fmu_descriptions(&load(&shipped(file)).expect("a shipped robot loads")))
        .collect();
    out.push(oscillator::description());
    out
}

#[test]
fn golden_files_are_up_to_date() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("modelDescription");
    let mut stale = Vec::new();
    type Writer = fn(&ModelDescription) -> Result<String, String>;
    let versions: [(Writer, PathBuf); 2] = [
        (Fmi2::try_model_description_xml, root.clone()),
        (Fmi3::try_model_description_xml, root.join("fmi3")),
    ];
    for (try_model_description_xml, dir) in versions {
        for desc in descriptions() {
            let path = dir.join(format!("{}.xml", desc.model_identifier));
            let generated = try_model_description_xml(&desc).unwrap();
            match std::fs::read_to_string(&path) {
                Ok(committed) if committed == generated => {}
                Ok(_) => stale.push(format!("{} differs", path.display())),
                Err(e) => stale.push(format!("{}: {e}", path.display())),
            }
        }
    }
    assert!(
        stale.is_empty(),
        "the generated modelDescription.xml changed; review the change, then run \
         `make model-descriptions` and commit the result:\n{}",
        stale.join("\n")
    );
}

#[test]
fn model_identifiers_and_guids_are_unique() {
    let descs = descriptions();
    let mut ids: Vec<&str> = descs.iter().map(|d| d.model_identifier.as_str()).collect();
    let mut guids: Vec<String> = descs.iter().map(guid).collect();
    ids.sort_unstable();
    ids.dedup();
    guids.sort_unstable();
    guids.dedup();
    assert_eq!(ids.len(), descs.len(), "two models share a modelIdentifier");
    assert_eq!(guids.len(), descs.len(), "two models share a GUID");
}

#[test]
fn rust_fmi_schema_reads_every_description_back() {
    for desc in descriptions() {
        let id = &desc.model_identifier;
        let md: Fmi2ModelDescription = model_description_xml(&desc)
            .parse()
            .unwrap_or_else(|e| panic!("{id}: fmi-schema cannot parse it: {e}"));
        assert_eq!(md.fmi_version, "2.0");
        assert_eq!(md.guid, guid(&desc), "{id}");
        assert_eq!(md.model_name, desc.model_name, "{id}");
        assert_eq!(
            md.model_exchange
                .as_ref()
                .map(|me| me.model_identifier.as_str()),
            Some(id.as_str())
        );
        assert_eq!(
            md.co_simulation
                .as_ref()
                .map(|cs| cs.model_identifier.as_str()),
            Some(id.as_str())
        );
        let experiment = md.default_experiment.as_ref().unwrap();
        assert_eq!(
            experiment.step_size,
            Some(desc.default_experiment.step_size)
        );
        assert_eq!(
            experiment.stop_time,
            Some(desc.default_experiment.stop_time)
        );

        assert_eq!(md.num_variables(), desc.variables.len(), "{id}");
        for (sv, v) in md.get_model_variables().zip(&desc.variables) {
            assert_eq!(sv.name, v.name, "{id}");
            assert_eq!(sv.value_reference, v.vr, "{id}: {}", v.name);
            let start_ok = match (&sv.elem, v.ty, &v.start) {
                (ScalarVariableElement::Real(r), VarType::Real, Some(Value::Real(x))) => {
                    r.start.map(f64::to_bits) == Some(x.to_bits())
                }
                (ScalarVariableElement::Real(r), VarType::Real, None) => r.start.is_none(),
                (ScalarVariableElement::Integer(i), VarType::Integer, start) => {
                    i.start
                        == start.as_ref().and_then(|s| match s {
                            Value::Integer(n) => Some(*n),
                            _ => None,
                        })
                }
                (ScalarVariableElement::Boolean(b), VarType::Boolean, start) => {
                    b.start
                        == start.as_ref().and_then(|s| match s {
                            Value::Boolean(x) => Some(*x),
                            _ => None,
                        })
                }
                (ScalarVariableElement::String, VarType::String, _) => true,
                _ => false,
            };
            assert!(start_ok, "{id}: {} type or start value differs", v.name);
        }

        // Units: every unit a variable names is defined exactly once.
        let defined: Vec<&str> = md
            .unit_definitions
            .as_ref()
            .map(|u| u.units.iter().map(|u| u.name.as_str()).collect())
            .unwrap_or_default();
        for v in &desc.variables {
            if let Some(unit) = v.unit {
                let count = defined.iter().filter(|d| **d == unit).count();
                assert_eq!(count, 1, "{id}: unit {unit} of {}", v.name);
            }
        }

        // Structure: outputs and derivatives in order with their dependencies as 1-based
        // indices.
        let states = desc.continuous_states();
        let index: HashMap<&str, u32> = desc
            .variables
            .iter()
            .enumerate()
            .map(|(i, v)| (v.name.as_str(), i as u32 + 1))
            .collect();
        let outputs: Vec<_> = desc
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Output)
            .collect();
        let unknowns = &md.model_structure.outputs.unknowns;
        assert_eq!(unknowns.len(), outputs.len(), "{id}");
        for (u, v) in unknowns.iter().zip(&outputs) {
            assert_eq!(u.index, index[v.name.as_str()], "{id}: {}", v.name);
            if let Some(deps) = &v.dependencies {
                let mut expected: Vec<u32> = deps.iter().map(|d| index[d.as_str()]).collect();
                expected.sort_unstable();
                assert_eq!(u.dependencies, expected, "{id}: {}", v.name);
            }
        }
        for (u, &(_, d)) in md.model_structure.derivatives.unknowns.iter().zip(&states) {
            let v = &desc.variables[d];
            if let Some(deps) = &v.dependencies {
                let mut expected: Vec<u32> = deps.iter().map(|d| index[d.as_str()]).collect();
                expected.sort_unstable();
                assert_eq!(u.dependencies, expected, "{id}: {}", v.name);
            }
        }
        // Derivatives: the state vector's order, each naming its state.
        let derivatives: Vec<u32> = md
            .model_structure
            .derivatives
            .unknowns
            .iter()
            .map(|u| u.index)
            .collect();
        let expected: Vec<u32> = states.iter().map(|&(_, d)| d as u32 + 1).collect();
        assert_eq!(derivatives, expected, "{id}");
        let expected_initial: Vec<u32> = desc
            .variables
            .iter()
            .filter(|v| {
                let initial = effective_initial(v.causality, v.variability, v.initial).unwrap();
                let state = states
                    .iter()
                    .any(|&(s, _)| desc.variables[s].name == v.name);
                v.causality == Causality::CalculatedParameter
                    || ((v.causality == Causality::Output || state || v.derivative_of.is_some())
                        && matches!(initial, Some(Initial::Approx | Initial::Calculated)))
            })
            .map(|v| index[v.name.as_str()])
            .collect();
        let initial: Vec<u32> = md
            .model_structure
            .initial_unknowns
            .unknowns
            .iter()
            .map(|u| u.index)
            .collect();
        assert_eq!(initial, expected_initial, "{id}");
    }
}

#[test]
fn rust_fmi_schema_reads_every_fmi3_description_back() {
    for desc in descriptions() {
        let id = &desc.model_identifier;
        let xml = Fmi3::try_model_description_xml(&desc).unwrap();
        // fmi-schema 0.8 spells the BaseUnit exponents of ampere and kelvin "a" and "k"; the
        // standard's XSD (fmi3Unit.xsd), which FMPy validates against, has "A" and "K".
        let xml = xml.replace(" A=\"", " a=\"");
        let md = Fmi3ModelDescription::deserialize(&xml)
            .unwrap_or_else(|e| panic!("{id}: fmi-schema cannot parse it: {e}"));
        assert_eq!(md.fmi_version, "3.0");
        assert_eq!(md.instantiation_token, guid(&desc), "{id}");
        assert_eq!(md.model_name, desc.model_name, "{id}");
        assert!(
            md.model_exchange.is_some() && md.co_simulation.is_some(),
            "{id}"
        );

        // time (0), then the description's variables from 1, every value reference once.
        let vars: Vec<(&str, u32)> = md
            .model_variables
            .iter_abstract()
            .map(|v| (v.name(), v.value_reference()))
            .collect();
        let mut expected: Vec<(&str, u32)> = vec![("time", 0)];
        expected.extend(
            desc.variables
                .iter()
                .enumerate()
                .map(|(i, v)| (v.name.as_str(), i as u32 + 1)),
        );
        let mut sorted = vars.clone();
        sorted.sort_by_key(|v| v.1);
        assert_eq!(sorted, expected, "{id}");

        let states = desc.continuous_states();
        let derivatives: Vec<u32> = md
            .model_structure
            .continuous_state_derivatives()
            .map(|u| u.value_reference)
            .collect();
        let expected: Vec<u32> = states.iter().map(|&(_, d)| d as u32 + 1).collect();
        assert_eq!(derivatives, expected, "{id}");
        let outputs = md.model_structure.outputs().count();
        let declared = desc
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Output)
            .count();
        assert_eq!(outputs, declared, "{id}");
        assert!(md.model_structure.event_indicators().next().is_none());
        let initial: Vec<u32> = md
            .model_structure
            .initial_unknowns()
            .map(|u| u.value_reference)
            .collect();
        assert!(initial.windows(2).all(|w| w[0] < w[1]), "{id}: ascending");
        assert!(
            expected.iter().all(|d| initial.contains(d)),
            "{id}: every derivative is an initial unknown"
        );
    }
}

/// Every per-joint variable (`<arm>.<key>[i]`) of every FMU of the shipped robots names its
/// URDF joint in its description, and only the right one (a `der(...)` names its state).
#[test]
fn every_per_joint_variable_names_its_urdf_joint() {
    for file in GOLDEN_ROBOTS {
        let desc = load(&shipped(file)).unwrap();
        let mut checked = 0;
        for md in fmu_descriptions(&desc) {
            for v in &md.variables {
                if v.name.starts_with("der(") {
                    assert!(
                        v.description.starts_with("time derivative of "),
                        "{}",
                        v.name
                    );
                    continue;
                }
                let Some((arm, rest)) = v.name.split_once('.') else {
                    continue;
                };
                let Some(arm) = desc.robot.arms.iter().find(|a| a.name == arm) else {
                    continue;
                };
                let Some((_, tail)) = rest.split_once('[') else {
                    continue;
                };
                let i: usize = tail.split_once(']').unwrap().0.parse().unwrap();
                let joint = &arm.joints[i - 1].name;
                let expected = format!("URDF joint {joint}");
                assert!(
                    v.description.ends_with(&expected),
                    "{}: {} of {}: {:?}",
                    file,
                    v.name,
                    md.model_identifier,
                    v.description
                );
                checked += 1;
            }
        }
        assert!(checked > 50, "{file}: {checked} per-joint variables");
    }
}
