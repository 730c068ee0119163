//! Getting and setting: value references, types, NULL arrays, settability, finiteness, bounds.

use super::*;

#[test]
fn unknown_value_references_wrong_types_and_null_arrays_are_errors() {
    let fmu = Fmu::test();
    fmu.init();
    let mut v = 0.0;
    assert_eq!(unsafe { fmi2GetReal(fmu.c, &42, 1, &mut v) }, Status::Error);
    assert_eq!(
        fmu.last_message(),
        "fmi2GetReal: no Real variable with value reference 42"
    );

    let fmu = Fmu::test();
    fmu.init();
    let mut i = 0;
    assert_eq!(
        unsafe { fmi2GetInteger(fmu.c, &R_X_EXACT, 1, &mut i) },
        Status::Error
    );
    assert!(
        fmu.last_message()
            .contains("value reference 7 (7 is the Real variable \"x_exact\")")
    );

    for case in 0..5 {
        let fmu = Fmu::test();
        fmu.init();
        let status = unsafe {
            match case {
                0 => fmi2GetReal(fmu.c, null(), 1, &mut v),
                1 => fmi2GetReal(fmu.c, &R_Y, 1, null_mut()),
                2 => fmi2SetReal(fmu.c, null(), 2, &1.0),
                3 => fmi2SetString(fmu.c, &S_LABEL, 1, null()),
                _ => fmi2SetDebugLogging(fmu.c, 1, 1, null()),
            }
        };
        assert_eq!(status, Status::Error, "case {case}");
        assert!(
            fmu.last_message().contains("is NULL"),
            "case {case}: {}",
            fmu.last_message()
        );
    }

    // A NULL string inside the array, in instantiated where label is settable.
    let fmu = Fmu::test();
    let strings: [fmi2String; 1] = [null()];
    assert_eq!(
        unsafe { fmi2SetString(fmu.c, &S_LABEL, 1, strings.as_ptr()) },
        Status::Error
    );
    assert!(
        fmu.last_message().contains("\"label\" (vr 0) is NULL"),
        "{}",
        fmu.last_message()
    );

    // Empty arrays may be NULL.
    let fmu = Fmu::test();
    fmu.init();
    assert_eq!(
        unsafe { fmi2GetReal(fmu.c, null(), 0, null_mut()) },
        Status::OK
    );
    assert_eq!(unsafe { fmi2SetReal(fmu.c, null(), 0, null()) }, Status::OK);
}

#[test]
fn every_type_round_trips_through_get_and_set() {
    let fmu = Fmu::test();
    let label = CString::new("hello").unwrap();
    unsafe {
        assert_eq!(fmi2SetInteger(fmu.c, &I_N, 1, &42), Status::OK);
        assert_eq!(fmi2SetBoolean(fmu.c, &B_FLAG, 1, &1), Status::OK);
        assert_eq!(
            fmi2SetString(fmu.c, &S_LABEL, 1, &label.as_ptr()),
            Status::OK
        );
    }
    fmu.init();
    let (mut i, mut b, mut s) = (0, 0, null());
    unsafe {
        assert_eq!(fmi2GetInteger(fmu.c, &I_N, 1, &mut i), Status::OK);
        assert_eq!(fmi2GetBoolean(fmu.c, &B_FLAG, 1, &mut b), Status::OK);
        assert_eq!(fmi2GetString(fmu.c, &S_LABEL, 1, &mut s), Status::OK);
        assert_eq!((i, b), (42, fmi2True));
        assert_eq!(std::ffi::CStr::from_ptr(s).to_str().unwrap(), "hello");
    }
    let vrs = [R_P_FIXED, R_P_TUNABLE, R_CALC];
    let mut values = [0.0; 3];
    assert_eq!(
        unsafe { fmi2GetReal(fmu.c, vrs.as_ptr(), 3, values.as_mut_ptr()) },
        Status::OK
    );
    assert_eq!(values, [1.0, 2.0, 2.0]);
}

#[test]
fn settability_follows_causality_variability_initial_and_state() {
    // (type, vr, settable in [instantiated, initializationMode, stepComplete])
    let table: &[(VarType, u32, [bool; 3])] = &[
        (VarType::Real, R_P_FIXED, [true, true, false]),
        (VarType::Real, R_P_TUNABLE, [true, true, true]),
        (VarType::Real, R_U, [true, true, true]),
        (VarType::Real, R_Y, [false, false, false]),
        (VarType::Real, R_CALC, [false, false, false]),
        (VarType::Real, R_LOC, [false, false, false]),
        (VarType::Real, R_TIME, [false, false, false]),
        (VarType::Real, R_X_EXACT, [true, true, false]),
        (VarType::Integer, I_N, [true, true, false]),
        (VarType::Integer, I_MODE, [true, true, true]),
        (VarType::Boolean, B_FLAG, [true, true, true]),
        (VarType::String, S_LABEL, [true, true, false]),
    ];
    let label = c"z".as_ptr();
    for &(ty, vr, expected) in table {
        for (k, state) in [
            Mode::Instantiated,
            Mode::InitializationMode,
            Mode::StepComplete,
        ]
        .into_iter()
        .enumerate()
        {
            let fmu = Fmu::test();
            if state != Mode::Instantiated {
                assert_eq!(fmu.setup(None), Status::OK);
                assert_eq!(unsafe { fmi2EnterInitializationMode(fmu.c) }, Status::OK);
            }
            if state == Mode::StepComplete {
                assert_eq!(unsafe { fmi2ExitInitializationMode(fmu.c) }, Status::OK);
            }
            let status = unsafe {
                match ty {
                    VarType::Real => fmi2SetReal(fmu.c, &vr, 1, &1.5),
                    VarType::Integer => fmi2SetInteger(fmu.c, &vr, 1, &5),
                    VarType::Boolean => fmi2SetBoolean(fmu.c, &vr, 1, &1),
                    VarType::String => fmi2SetString(fmu.c, &vr, 1, &label),
                }
            };
            let want = if expected[k] {
                Status::OK
            } else {
                Status::Error
            };
            assert_eq!(status, want, "{ty:?} vr {vr} in {state}");
            if !expected[k] {
                assert!(
                    fmu.last_message()
                        .contains(&format!("cannot be set in state {state}"))
                );
            }
        }
    }
}

#[test]
fn reals_must_be_finite_and_within_bounds_and_nothing_is_set_on_refusal() {
    for (value, words) in [
        (f64::NAN, "not finite"),
        (f64::INFINITY, "not finite"),
        (f64::NEG_INFINITY, "not finite"),
        (-10.5, "below its min -10"),
        (10.5, "above its max 10"),
    ] {
        let fmu = Fmu::test();
        // The first value is fine, the second bad: neither may be applied.
        assert_eq!(
            fmu.set_r(&[R_P_TUNABLE, R_P_FIXED], &[9.0, value]),
            Status::Error
        );
        let message = fmu.last_message();
        assert!(
            message.contains("\"p_fixed\" (vr 0)") && message.contains(words),
            "{message}"
        );
        assert_eq!(fmu.inst().model.get_real(R_P_TUNABLE).unwrap(), 2.0);
    }
    let fmu = Fmu::test();
    assert_eq!(
        fmu.set_r(&[R_P_FIXED], &[10.0]),
        Status::OK,
        "bounds are inclusive"
    );
    assert_eq!(
        unsafe { fmi2SetInteger(fmu.c, &I_N, 1, &101) },
        Status::Error
    );
    assert!(
        fmu.last_message()
            .contains("\"n\" (vr 0) is above its max 100")
    );
}
