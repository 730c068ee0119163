//! Logging by category, errors always delivered, panics become fatal.

use super::*;

#[test]
fn logging_filters_by_category_but_always_delivers_errors() {
    let fmu = Fmu::test();
    fmu.init();
    unsafe { fmi2SetInteger(fmu.c, &I_MODE, 1, &MODE_WARN) };
    assert_eq!(
        fmu.step(0.0, 0.1),
        Status::Warning,
        "the model's warning is the worst status"
    );
    assert_eq!(fmu.count(), 0, "logging is off");

    let on = [c"logModel".as_ptr(), c"logCalls".as_ptr()];
    assert_eq!(
        unsafe { fmi2SetDebugLogging(fmu.c, 1, 2, on.as_ptr()) },
        Status::OK
    );
    assert_eq!(fmu.step(0.1, 0.1), Status::Warning);
    let messages = fmu.messages.lock().unwrap().clone();
    assert!(
        messages[0]
            .2
            .starts_with("fmi2DoStep(currentCommunicationPoint=0.1"),
        "{messages:?}"
    );
    assert_eq!(
        messages[1],
        (Status::Warning, "logModel".into(), "mode 98 warns".into())
    );

    let bad = [c"logNoSuchThing".as_ptr()];
    assert_eq!(
        unsafe { fmi2SetDebugLogging(fmu.c, 1, 1, bad.as_ptr()) },
        Status::Error
    );
    assert!(
        fmu.last_message()
            .contains("unknown log category \"logNoSuchThing\"")
    );

    // Everything off: errors still arrive.
    let fmu = Fmu::new(TEST_ENTRY, true);
    assert_eq!(
        unsafe { fmi2SetDebugLogging(fmu.c, 0, 0, null()) },
        Status::OK
    );
    let before = fmu.count();
    fmu.init();
    assert_eq!(fmu.count(), before);
    assert_eq!(fmu.step(5.0, 0.1), Status::Error);
    assert_eq!(fmu.last().1, "logStatusError");
}

#[test]
fn a_panicking_model_gives_fatal_without_unwinding() {
    let fmu = Fmu::test();
    fmu.init();
    unsafe { fmi2SetInteger(fmu.c, &I_MODE, 1, &MODE_PANIC) };
    assert_eq!(fmu.step(0.0, 0.1), Status::Fatal);
    assert_eq!(fmu.state(), Mode::Fatal);
    let (status, category, message) = fmu.last();
    assert_eq!(
        (status, category.as_str()),
        (Status::Fatal, "logStatusFatal")
    );
    assert!(
        message.contains("fmi2DoStep") && message.contains("panics on purpose"),
        "{message}"
    );
    let mut v = 0.0;
    assert_eq!(
        unsafe { fmi2GetReal(fmu.c, &R_Y, 1, &mut v) },
        Status::Error
    );
    assert!(
        fmu.last_message()
            .contains("illegal call sequence (state is fatal)")
    );
}
