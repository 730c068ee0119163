//! [`Fmi2`], what the neutral layer takes from FMI 2.0, agrees with the XML and the C
//! functions; the functions written once for both versions spell their messages the FMI 2.0
//! way.

use super::*;
use crate::fmi::fmi2::Fmi2;
use crate::fmi::version::Version;

#[test]
fn the_version_agrees_with_the_model_description() {
    let desc = oscillator::description();
    let xml = Fmi2::try_model_description_xml(&desc).unwrap();
    for (i, v) in desc.variables.iter().enumerate() {
        let start = format!(
            "<ScalarVariable name=\"{}\" valueReference=\"{}\"",
            v.name,
            Fmi2::value_reference(i, v)
        );
        let at = xml.find(&start).unwrap_or_else(|| panic!("{start}"));
        let typed = xml[at..].lines().nth(1).unwrap().trim_start();
        assert!(
            typed.starts_with(&format!("<{}", Fmi2::type_name(v.ty))),
            "{typed}"
        );
    }
    assert_eq!(Fmi2::TIME_VR, None);
    // The oscillator provides partial derivatives: those flags say "true".
    let flags = Fmi2::model_exchange_capabilities()
        .into_iter()
        .chain(Fmi2::co_simulation_capabilities())
        .collect::<Vec<_>>();
    let attributes = crate::fmi::xml::capability_attributes(&desc, &flags);
    for (flag, value) in &attributes[1..] {
        let derivatives = flag.starts_with("provides") && flag.contains("Derivative");
        assert_eq!(
            value == "true",
            derivatives || flags.contains(&(flag, "true")),
            "{flag}"
        );
        assert!(xml.contains(&format!("{flag}=\"{value}\"")), "{flag}");
    }
    assert!(xml.contains(&format!("guid=\"{}\"", guid(&desc))));
}

#[test]
fn shared_functions_use_the_fmi2_spellings() {
    let fmu = Fmu::new(oscillator::ENTRY, true);
    fmu.init();
    unsafe {
        assert_eq!(fmi2GetFMUstate(fmu.c, null_mut()), Status::Error);
        assert_eq!(fmu.last_message(), "fmi2GetFMUstate: FMUstate is NULL");
        assert_eq!(fmi2FreeFMUstate(fmu.c, null_mut()), Status::Error);
        assert_eq!(fmu.last_message(), "fmi2FreeFMUstate: FMUstate is NULL");
        assert_eq!(
            fmi2DeSerializeFMUstate(fmu.c, null(), 0, null_mut()),
            Status::Error
        );
        assert_eq!(
            fmu.last_message(),
            "fmi2DeSerializeFMUstate: FMUstate is NULL"
        );
        fmu.inst().mode = Mode::StepComplete;
        let (m, mut out) = (oscillator::VR_M, 0.0);
        assert_eq!(
            fmi2GetDirectionalDerivative(fmu.c, &m, 1, &m, 1, &1.0, &mut out),
            Status::Error
        );
        assert_eq!(
            fmu.last_message(),
            "fmi2GetDirectionalDerivative: unknown vr 0 (\"m\") is neither an output nor a state derivative"
        );
    }
    let messages = fmu.messages.clone();
    drop(fmu);
    assert_eq!(
        messages.lock().unwrap().last().unwrap().2,
        "fmi2FreeInstance()"
    );
}
