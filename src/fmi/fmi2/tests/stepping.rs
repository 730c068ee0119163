//! Co-Simulation steps: time, step size, stop time, the oscillator against its closed form, status queries and missing capabilities.

use super::*;

#[test]
fn do_step_checks_time_step_size_and_stop_time() {
    for (t, h, words) in [
        (1e-6, 0.1, "differs from the instance time"),
        (f64::NAN, 0.1, "differs from the instance time"),
        (0.0, 0.0, "must be finite and > 0"),
        (0.0, -0.1, "must be finite and > 0"),
        (0.0, f64::INFINITY, "must be finite and > 0"),
        (0.0, 1.5, "past the stop time 1"),
    ] {
        let fmu = Fmu::test();
        assert_eq!(fmu.setup(Some(1.0)), Status::OK);
        unsafe {
            fmi2EnterInitializationMode(fmu.c);
            fmi2ExitInitializationMode(fmu.c);
        }
        assert_eq!(fmu.step(t, h), Status::Error, "t={t} h={h}");
        assert!(fmu.last_message().contains(words), "{}", fmu.last_message());
        assert_eq!(fmu.inst().time, 0.0);
    }
    // Variable steps, a master's rounding of t, and landing on the stop time by rounding.
    let fmu = Fmu::test();
    assert_eq!(fmu.setup(Some(1.0)), Status::OK);
    unsafe {
        fmi2EnterInitializationMode(fmu.c);
        fmi2ExitInitializationMode(fmu.c);
    }
    let mut t = 0.0;
    for h in [0.05, 0.15, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1] {
        assert_eq!(fmu.step(t * (1.0 + 1e-12), h), Status::OK);
        t += h;
    }
    assert_eq!(fmu.step(t, 0.1), Status::OK, "t = {t}");
    assert_eq!(fmu.step(t + 0.1, 0.1), Status::Error, "past the stop time");
}

#[test]
fn oscillator_through_the_abi_matches_the_closed_form() {
    let fmu = Fmu::osc();
    fmu.init();
    let h = 0.01;
    for n in 0..100 {
        assert_eq!(fmu.step(n as f64 * h, h), Status::OK);
    }
    // m = 1, c = 0.5, k = 4, x0 = 1, v0 = 0, F = 0: x = e^{-γt}(cos ωd t + γ/ωd sin ωd t).
    let (gamma, wd, t) = (0.25f64, (4.0f64 - 0.0625).sqrt(), 1.0f64);
    let x = (-gamma * t).exp() * ((wd * t).cos() + gamma / wd * (wd * t).sin());
    assert!((fmu.get_r(oscillator::VR_X) - x).abs() < 1e-12);
    let mut steps = 0;
    assert_eq!(
        unsafe { fmi2GetInteger(fmu.c, &oscillator::VR_STEPS, 1, &mut steps) },
        Status::OK
    );
    assert_eq!(steps, 100);

    let fmu = Fmu::osc();
    assert_eq!(
        fmu.set_r(&[oscillator::VR_M], &[0.0]),
        Status::OK,
        "min 0 is inclusive"
    );
    assert_eq!(fmu.setup(None), Status::OK);
    unsafe { fmi2EnterInitializationMode(fmu.c) };
    assert_eq!(unsafe { fmi2ExitInitializationMode(fmu.c) }, Status::Error);
    assert!(fmu.last_message().contains("mass m = 0 must be > 0"));
}

#[test]
fn status_queries_and_missing_capabilities() {
    let fmu = Fmu::test();
    fmu.init();
    let (mut status, mut b, mut i, mut s) = (Status::OK, 7, 0, null());
    unsafe {
        assert_eq!(
            fmi2GetBooleanStatus(fmu.c, fmi2Terminated, &mut b),
            Status::OK
        );
        assert_eq!(b, fmi2False);
        assert_eq!(
            fmi2GetStatus(fmu.c, fmi2DoStepStatus, &mut status),
            Status::Discard
        );
        assert_eq!(
            fmi2GetStringStatus(fmu.c, fmi2PendingStatus, &mut s),
            Status::Discard
        );
        assert_eq!(
            fmu.state(),
            Mode::StepComplete,
            "fmi2Discard changes no state"
        );
        assert_eq!(
            fmi2GetIntegerStatus(fmu.c, fmi2LastSuccessfulTime, &mut i),
            Status::Error
        );
        assert!(
            fmu.last_message()
                .contains("not a status kind of fmi2GetIntegerStatus")
        );
    }
    let fmu = Fmu::test();
    fmu.init();
    let mut r = 0.0;
    assert_eq!(
        unsafe { fmi2GetRealStatus(fmu.c, 17, &mut r) },
        Status::Error
    );
    assert!(fmu.last_message().contains("unknown fmi2StatusKind 17"));

    for (func, words) in [
        (
            "fmi2GetDirectionalDerivative",
            "providesDirectionalDerivative",
        ),
        ("fmi2SetRealInputDerivatives", "canInterpolateInputs"),
        ("fmi2GetRealOutputDerivatives", "maxOutputDerivativeOrder"),
        ("fmi2CancelStep", "synchronous"),
    ] {
        let fmu = Fmu::test();
        fmu.init();
        assert_eq!(
            unsafe { call_by_name(func, fmu.c, 0.0, &[]) },
            Status::Error
        );
        assert!(fmu.last_message().contains(words), "{}", fmu.last_message());
    }
    let text = |p: *const c_char| unsafe { std::ffi::CStr::from_ptr(p) }.to_str().unwrap();
    assert_eq!(text(fmi2GetTypesPlatform()), "default");
    assert_eq!(text(fmi2GetVersion()), "2.0");
}
