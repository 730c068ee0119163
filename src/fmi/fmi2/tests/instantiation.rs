//! Instantiation: refusals with a logged reason, the model by GUID, resource locations.

use super::*;

#[test]
fn instantiate_refuses_with_a_logged_reason() {
    let good = guid(&test_description());
    let cases: [(Option<&str>, fmi2Type, Option<&str>, &str); 5] = [
        (
            Some("x"),
            fmi2CoSimulation,
            Some("{00000000-0000-0000-0000-000000000000}"),
            "GUID mismatch",
        ),
        (Some("x"), 7, Some(&good), "unknown fmuType 7"),
        (
            Some(""),
            fmi2CoSimulation,
            Some(&good),
            "instanceName is empty",
        ),
        (None, fmi2CoSimulation, Some(&good), "instanceName is NULL"),
        (Some("x"), fmi2CoSimulation, None, "fmuGUID is NULL"),
    ];
    for (name, ty, id, words) in cases {
        let (sink, messages) = recording_sink();
        let made = instantiate_with_sink(REGISTRY, name, ty, id, None, false, false, sink);
        assert!(made.is_none(), "{words}");
        let messages = messages.lock().unwrap();
        assert_eq!(messages.len(), 1);
        assert_eq!(messages[0].0, Status::Error);
        assert!(messages[0].2.contains(words), "{:?}", messages[0]);
    }
    // The mismatch message lists what the binary serves.
    let (sink, messages) = recording_sink();
    instantiate_with_sink(
        REGISTRY,
        Some("x"),
        fmi2CoSimulation,
        Some("{x}"),
        None,
        false,
        false,
        sink,
    );
    let text = messages.lock().unwrap()[0].2.clone();
    assert!(text.contains(&good) && text.contains(&guid(&oscillator::description())));

    // Through the exported symbol: NULL callbacks, NULL logger.
    let name = c"x".as_ptr();
    let id = CString::new(guid(&oscillator::description())).unwrap();
    let made =
        unsafe { crate::models::fmi2Instantiate(name, 1, id.as_ptr(), null(), null(), 0, 0) };
    assert!(made.is_null());
    let no_logger = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: null_mut(),
    };
    let made =
        unsafe { crate::models::fmi2Instantiate(name, 1, id.as_ptr(), null(), &no_logger, 0, 0) };
    assert!(made.is_null());
}

#[test]
fn instantiate_picks_the_model_by_guid_and_keeps_the_resource_path() {
    let fmu = Fmu::osc();
    assert_eq!(fmu.inst().guid, guid(&oscillator::description()));
    // The oscillator has no Boolean variables: the table came from its own description.
    assert!(fmu.inst().var(VarType::Boolean, 0).is_err());
    assert!(fmu.inst().var(VarType::Real, oscillator::VR_X).is_ok());
    assert_eq!(
        fmu.inst().resource_location.as_deref(),
        Some(std::path::Path::new("/tmp/resources"))
    );
}

#[test]
fn resource_locations_with_one_three_or_four_slashes_and_percent_encoding() {
    use std::path::PathBuf;
    for (uri, path) in [
        ("file:///tmp/fmu/resources", "/tmp/fmu/resources"),
        ("file:////tmp/fmu/resources/", "/tmp/fmu/resources/"),
        ("file:/tmp/fmu/resources", "/tmp/fmu/resources"),
        ("file://localhost/tmp/a", "/tmp/a"),
        ("FILE:///tmp/with%20space/%C3%A9", "/tmp/with space/é"),
    ] {
        assert_eq!(
            parse_resource_location(uri),
            Ok(PathBuf::from(path)),
            "{uri}"
        );
    }
    for uri in [
        "http://x/y",
        "file://otherhost/x",
        "file:///tmp/%zz",
        "file:///tmp/%4",
        "file:relative",
        "",
    ] {
        assert!(parse_resource_location(uri).is_err(), "{uri}");
    }
}

fn panicky_description() -> ModelDescription {
    ModelDescription {
        model_name: "Panicky".into(),
        ..test_description()
    }
}

fn panicky_create() -> Box<dyn Model> {
    panic!("this model cannot be created")
}

#[test]
fn a_model_that_panics_on_creation_is_refused_with_a_logged_reason() {
    let entry = ModelEntry {
        name: "Panicky",
        load: |_| {
            Ok(Arc::new(Fixed {
                description: panicky_description(),
                create: panicky_create,
            }))
        },
    };
    let (sink, messages) = recording_sink();
    let id = guid(&panicky_description());
    let made = instantiate_with_sink(
        &[entry],
        Some("p"),
        fmi2CoSimulation,
        Some(&id),
        None,
        false,
        false,
        sink,
    );
    assert!(made.is_none());
    let messages = messages.lock().unwrap();
    assert!(messages[0].2.contains("cannot be created"), "{messages:?}");
}
