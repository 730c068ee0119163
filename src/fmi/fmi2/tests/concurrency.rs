//! Instances on several threads.

use super::fmu_state::run_x;
use super::*;

#[test]
fn many_instances_on_several_threads_match_sequential_runs() {
    let configure = |fmu: &Fmu, k: usize| {
        assert_eq!(
            fmu.set_r(
                &[oscillator::VR_C, oscillator::VR_X0],
                &[0.1 * k as f64, 1.0 + k as f64]
            ),
            Status::OK
        );
        fmu.init();
    };
    let sequential: Vec<Vec<u64>> = (0..8)
        .map(|k| {
            let fmu = Fmu::osc();
            configure(&fmu, k);
            run_x(&fmu, 0, 300)
        })
        .collect();
    // Created here, used on other threads.
    let fmus: Vec<Fmu> = (0..8)
        .map(|k| {
            let fmu = Fmu::osc();
            configure(&fmu, k);
            fmu
        })
        .collect();
    let parallel: Vec<Vec<u64>> = std::thread::scope(|scope| {
        let handles: Vec<_> = fmus
            .into_iter()
            .map(|fmu| scope.spawn(move || run_x(&fmu, 0, 300)))
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    assert_eq!(parallel, sequential);
    assert_ne!(sequential[0], sequential[1]);
}

#[test]
fn instances_are_send() {
    fn assert_send<T: Send>() {}
    assert_send::<Fmi2Instance>();
}

/// The declared capability flags and the behaviour must agree.
#[test]
fn capability_flags_match_behaviour() {
    let flag = |name: &str| {
        CS_CAPABILITIES
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, v)| *v)
            .unwrap()
    };
    let works = |func: &str| {
        let fmu = Fmu::test();
        fmu.init();
        let own = fmu.inst().snapshot();
        unsafe { call_by_name(func, fmu.c, 0.0, &own) == Status::OK }
    };
    assert_eq!(
        flag("canInterpolateInputs") == "true",
        works("fmi2SetRealInputDerivatives")
    );
    assert_eq!(
        flag("maxOutputDerivativeOrder") != "0",
        works("fmi2GetRealOutputDerivatives")
    );
    assert_eq!(
        flag("providesDirectionalDerivative") == "true",
        works("fmi2GetDirectionalDerivative")
    );
    assert_eq!(
        flag("canRunAsynchronuously") == "true",
        works("fmi2CancelStep")
    );
    for func in ["fmi2GetFMUstate", "fmi2SetFMUstate", "fmi2FreeFMUstate"] {
        assert_eq!(
            flag("canGetAndSetFMUstate") == "true",
            works(func),
            "{func}"
        );
    }
    for func in [
        "fmi2SerializedFMUstateSize",
        "fmi2SerializeFMUstate",
        "fmi2DeSerializeFMUstate",
    ] {
        assert_eq!(
            flag("canSerializeFMUstate") == "true",
            works(func),
            "{func}"
        );
    }
    // Variable steps: covered by do_step_checks_time_step_size_and_stop_time.
    assert_eq!(flag("canHandleVariableCommunicationStepSize"), "true");
}
