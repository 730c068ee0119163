//! The exported C symbols with a true variadic C logger: fmi-sys (a dev-dependency) compiles
//! one from C (it formats with vsnprintf and forwards to the `log` crate, a no-op here).

use super::*;

unsafe extern "C" {
    /// fmi-sys's C logger, declared with this layer's C types (the same C ABI).
    fn callback_logger_handler(
        env: *mut std::ffi::c_void,
        instance_name: fmi2String,
        status: Status,
        category: fmi2String,
        message: fmi2String,
        ...
    );
}

fn callbacks() -> fmi2CallbackFunctions {
    // Keeps fmi-sys (and its static C library) linked into the test binary.
    let _linked = fmi::fmi2::binding::logger::callback_logger_handler as *const ();
    fmi2CallbackFunctions {
        logger: Some(callback_logger_handler),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: null_mut(),
    }
}

#[test]
fn callback_struct_has_the_c_layout() {
    use fmi::fmi2::binding::fmi2CallbackFunctions as C;
    use std::mem::{offset_of, size_of};
    assert_eq!(size_of::<fmi2CallbackFunctions>(), size_of::<C>());
    assert_eq!(
        offset_of!(fmi2CallbackFunctions, logger),
        offset_of!(C, logger)
    );
    assert_eq!(
        offset_of!(fmi2CallbackFunctions, stepFinished),
        offset_of!(C, stepFinished)
    );
    assert_eq!(
        offset_of!(fmi2CallbackFunctions, componentEnvironment),
        offset_of!(C, componentEnvironment)
    );
    assert_eq!(
        size_of::<Status>(),
        size_of::<fmi::fmi2::binding::fmi2Status>()
    );
}

#[test]
fn exported_symbols_run_a_simulation_with_a_variadic_logger() {
    use crate::models as dll;
    let functions = callbacks();
    let id = CString::new(guid(&oscillator::description())).unwrap();
    let resources = c"file:///tmp/x%20y/";
    unsafe {
        // Refusal: logged through the C logger, NULL returned.
        let bad = dll::fmi2Instantiate(
            c"osc".as_ptr(),
            1,
            c"{nope}".as_ptr(),
            null(),
            &functions,
            0,
            1,
        );
        assert!(bad.is_null());

        let c = dll::fmi2Instantiate(
            c"osc".as_ptr(),
            1,
            id.as_ptr(),
            resources.as_ptr(),
            &functions,
            0,
            1,
        );
        assert!(!c.is_null());
        let inst = &*(c as *const Fmi2Instance);
        assert_eq!(
            inst.resource_location.as_deref(),
            Some(std::path::Path::new("/tmp/x y/"))
        );
        // A message full of printf directives must reach the logger as data ("%s").
        let nasty = [c"%s%s%n%n%s".as_ptr()];
        assert_eq!(
            dll::fmi2SetDebugLogging(c, 1, 1, nasty.as_ptr()),
            Status::Error
        );
        // Recover from the error state the standard requires, then simulate with logCalls on.
        assert_eq!(dll::fmi2Reset(c), Status::OK);
        assert_eq!(dll::fmi2SetDebugLogging(c, 1, 0, null()), Status::OK);
        assert_eq!(
            dll::fmi2SetupExperiment(c, 1, 1e-9, 0.0, 1, 1.0),
            Status::OK
        );
        assert_eq!(dll::fmi2EnterInitializationMode(c), Status::OK);
        assert_eq!(dll::fmi2ExitInitializationMode(c), Status::OK);
        for n in 0..100 {
            assert_eq!(dll::fmi2DoStep(c, n as f64 * 0.01, 0.01, 1), Status::OK);
        }
        let mut x = 0.0;
        assert_eq!(
            dll::fmi2GetReal(c, &oscillator::VR_X, 1, &mut x),
            Status::OK
        );
        let direct = Fmu::osc();
        direct.init();
        for n in 0..100 {
            direct.step(n as f64 * 0.01, 0.01);
        }
        assert_eq!(x.to_bits(), direct.get_r(oscillator::VR_X).to_bits());
        assert_eq!(
            dll::fmi2DoStep(c, 1.0, 0.01, 1),
            Status::Error,
            "past the stop time"
        );
        dll::fmi2FreeInstance(c);
    }
}
