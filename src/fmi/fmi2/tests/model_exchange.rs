//! Model Exchange through the FMI 2.0 functions: the oscillator's states and derivatives
//! against its equations, the call sequence of an importer's solver, refusals.

use super::*;

fn me_oscillator() -> Fmu {
    Fmu::of_type(oscillator::ENTRY, fmi2ModelExchange, false)
}

/// setupExperiment, initialization, the event iteration, Continuous-Time Mode.
fn to_continuous_time(fmu: &Fmu) {
    let mut info = fmi2EventInfo {
        newDiscreteStatesNeeded: 1,
        ..fmi2EventInfo::default()
    };
    unsafe {
        assert_eq!(fmi2SetupExperiment(fmu.c, 0, 0.0, 0.0, 1, 10.0), Status::OK);
        assert_eq!(fmi2EnterInitializationMode(fmu.c), Status::OK);
        assert_eq!(fmi2ExitInitializationMode(fmu.c), Status::OK);
        assert_eq!(fmu.state(), Mode::EventMode);
        assert_eq!(fmi2NewDiscreteStates(fmu.c, &mut info), Status::OK);
        assert_eq!(
            info,
            fmi2EventInfo::default(),
            "no event iteration, no time event"
        );
        assert_eq!(fmi2EnterContinuousTimeMode(fmu.c), Status::OK);
    }
    assert_eq!(fmu.state(), Mode::ContinuousTimeMode);
}

#[test]
fn states_derivatives_and_nominals_follow_the_equations() {
    let fmu = me_oscillator();
    let mut nominals = [0.0; 2];
    unsafe {
        assert_eq!(
            fmi2GetNominalsOfContinuousStates(fmu.c, nominals.as_mut_ptr(), 2),
            Status::OK
        );
    }
    assert_eq!(nominals, [1.0, 1.0]);
    assert_eq!(fmu.set_r(&[oscillator::VR_X0], &[0.5]), Status::OK);
    to_continuous_time(&fmu);
    let (mut x, mut dx) = ([0.0; 2], [0.0; 2]);
    unsafe {
        assert_eq!(
            fmi2GetContinuousStates(fmu.c, x.as_mut_ptr(), 2),
            Status::OK
        );
        assert_eq!(x, [0.5, 0.0]);
        assert_eq!(fmi2SetTime(fmu.c, 0.1), Status::OK);
        assert_eq!(fmu.set_r(&[oscillator::VR_F], &[2.0]), Status::OK);
        let y = [0.25, -1.0];
        assert_eq!(fmi2SetContinuousStates(fmu.c, y.as_ptr(), 2), Status::OK);
        assert_eq!(fmi2GetDerivatives(fmu.c, dx.as_mut_ptr(), 2), Status::OK);
    }
    // m = 1, c = 0.5, k = 4: dv = F - c v - k x = 2 + 0.5 - 1.
    assert_eq!(dx, [-1.0, 1.5]);
    assert_eq!(fmu.get_r(oscillator::VR_X), 0.25);
    // der(v) is a variable too.
    let der_v = fmu
        .inst()
        .factory
        .description()
        .variables
        .iter()
        .find(|v| v.name == "der(v)")
        .unwrap()
        .vr;
    assert_eq!(fmu.get_r(der_v), 1.5);
    // A state set as a variable in Continuous-Time Mode goes into the state vector.
    assert_eq!(fmu.set_r(&[oscillator::VR_V], &[0.0]), Status::OK);
    unsafe {
        assert_eq!(
            fmi2GetContinuousStates(fmu.c, x.as_mut_ptr(), 2),
            Status::OK
        );
    }
    assert_eq!(x, [0.25, 0.0]);
    let (mut enter, mut terminate) = (7, 7);
    unsafe {
        assert_eq!(
            fmi2CompletedIntegratorStep(fmu.c, 1, &mut enter, &mut terminate),
            Status::OK
        );
        assert_eq!((enter, terminate), (fmi2False, fmi2False));
        assert_eq!(fmi2EnterEventMode(fmu.c), Status::OK);
        assert_eq!(fmi2Terminate(fmu.c), Status::OK);
    }
}

#[test]
fn an_euler_loop_through_the_abi_follows_the_closed_form() {
    let fmu = me_oscillator();
    to_continuous_time(&fmu);
    let (mut x, mut dx) = ([0.0; 2], [0.0; 2]);
    let h = 1e-4;
    unsafe {
        fmi2GetContinuousStates(fmu.c, x.as_mut_ptr(), 2);
        for n in 1..=10_000 {
            fmi2GetDerivatives(fmu.c, dx.as_mut_ptr(), 2);
            x[0] += h * dx[0];
            x[1] += h * dx[1];
            assert_eq!(fmi2SetTime(fmu.c, n as f64 * h), Status::OK);
            assert_eq!(fmi2SetContinuousStates(fmu.c, x.as_ptr(), 2), Status::OK);
        }
    }
    let (gamma, wd, t) = (0.25f64, (4.0f64 - 0.0625).sqrt(), 1.0f64);
    let exact = (-gamma * t).exp() * ((wd * t).cos() + gamma / wd * (wd * t).sin());
    assert!((x[0] - exact).abs() < 1e-3, "{} vs {exact}", x[0]);
}

#[test]
fn bad_vectors_times_and_states_are_refused_with_a_message() {
    let cases: [(&str, &str); 6] = [
        ("nx = 3", "nx = 3, but this model has 2 continuous states"),
        ("NaN state", "x[1] = NaN (state \"v\") is not finite"),
        ("NULL x", "x is NULL but its length is 2"),
        ("time NaN", "time NaN is not finite"),
        (
            "time back",
            "is before 0.5, the last completed integrator step or event",
        ),
        (
            "event indicators",
            "ni = 1, but this model has no event indicators",
        ),
    ];
    for (what, words) in cases {
        let fmu = me_oscillator();
        to_continuous_time(&fmu);
        let mut x = [0.0, f64::NAN];
        let status = unsafe {
            match what {
                "nx = 3" => fmi2GetContinuousStates(fmu.c, x.as_mut_ptr(), 3),
                "NaN state" => fmi2SetContinuousStates(fmu.c, x.as_ptr(), 2),
                "NULL x" => fmi2SetContinuousStates(fmu.c, null(), 2),
                "time NaN" => fmi2SetTime(fmu.c, f64::NAN),
                "time back" => {
                    let (mut e, mut t) = (0, 0);
                    fmi2SetTime(fmu.c, 0.5);
                    fmi2CompletedIntegratorStep(fmu.c, 1, &mut e, &mut t);
                    fmi2SetTime(fmu.c, 0.25)
                }
                _ => fmi2GetEventIndicators(fmu.c, x.as_mut_ptr(), 1),
            }
        };
        assert_eq!(status, Status::Error, "{what}");
        assert!(
            fmu.last_message().contains(words),
            "{what}: {}",
            fmu.last_message()
        );
        assert_eq!(fmu.state(), Mode::Error, "{what}");
    }
    // Event Mode: no fmi2SetTime for an FMU with continuous-time behaviour (condition 8).
    let fmu = me_oscillator();
    to_continuous_time(&fmu);
    unsafe {
        assert_eq!(fmi2EnterEventMode(fmu.c), Status::OK);
        assert_eq!(fmi2SetTime(fmu.c, 1.0), Status::Error);
    }
    assert!(fmu.last_message().contains("condition 8"));
}

#[test]
fn co_simulation_functions_are_refused_in_a_model_exchange_instance_and_back() {
    let fmu = me_oscillator();
    to_continuous_time(&fmu);
    assert_eq!(fmu.step(0.0, 0.1), Status::Error);
    assert_eq!(
        fmu.last_message(),
        "fmi2DoStep: illegal call sequence: a Co-Simulation function, but this is a Model Exchange instance"
    );
    let fmu = Fmu::osc();
    fmu.init();
    assert_eq!(unsafe { fmi2SetTime(fmu.c, 0.1) }, Status::Error);
    assert_eq!(
        fmu.last_message(),
        "fmi2SetTime: illegal call sequence: a Model Exchange function, but this is a Co-Simulation instance"
    );
}

#[test]
fn a_model_exchange_state_restores_bit_identically_and_not_into_co_simulation() {
    let fmu = me_oscillator();
    to_continuous_time(&fmu);
    let y = [0.3, 0.7];
    unsafe {
        fmi2SetTime(fmu.c, 0.2);
        fmi2SetContinuousStates(fmu.c, y.as_ptr(), 2);
    }
    let saved = fmu.get_state();
    let bytes = fmu.serialize(saved);
    let other = me_oscillator();
    let (status, restored) = other.deserialize(&bytes);
    assert_eq!(status, Status::OK);
    assert_eq!(unsafe { fmi2SetFMUstate(other.c, restored) }, Status::OK);
    assert_eq!(other.state(), Mode::ContinuousTimeMode);
    assert_eq!(other.inst().time, 0.2);
    let (mut a, mut b) = ([0.0; 2], [0.0; 2]);
    unsafe {
        fmi2GetDerivatives(fmu.c, a.as_mut_ptr(), 2);
        fmi2GetDerivatives(other.c, b.as_mut_ptr(), 2);
    }
    assert_eq!(a.map(f64::to_bits), b.map(f64::to_bits));
    other.free_state(restored);
    fmu.free_state(saved);

    let cs = Fmu::osc();
    let (status, _) = cs.deserialize(&bytes);
    assert_eq!(status, Status::Error);
    assert!(
        cs.last_message().contains(
            "FMU state in state continuousTimeMode cannot be restored into a Co-Simulation instance"
        ),
        "{}",
        cs.last_message()
    );
}

fn directional(fmu: &Fmu, unknowns: &[u32], knowns: &[u32], seed: &[f64]) -> (Status, Vec<f64>) {
    let mut out = vec![f64::NAN; unknowns.len()];
    let status = unsafe {
        fmi2GetDirectionalDerivative(
            fmu.c,
            unknowns.as_ptr(),
            unknowns.len(),
            knowns.as_ptr(),
            knowns.len(),
            seed.as_ptr(),
            out.as_mut_ptr(),
        )
    };
    (status, out)
}

/// The oscillator's Jacobian through fmi2GetDirectionalDerivative against central
/// differences of its own fmi2GetReal of `der(x)`, `der(v)` and the outputs, for several seeds.
#[test]
fn directional_derivatives_match_central_differences_of_the_derivatives() {
    use oscillator::{VR_DER_V, VR_DER_X, VR_F, VR_V, VR_X};
    let fmu = me_oscillator();
    assert_eq!(
        fmu.set_r(&[oscillator::VR_M, VR_F], &[2.0, 1.5]),
        Status::OK
    );
    to_continuous_time(&fmu);
    let (x0, f0) = ([0.3, -0.2], 1.5);
    let unknowns = [VR_DER_X, VR_DER_V, VR_X, VR_V];
    let knowns = [VR_X, VR_V, VR_F];
    let values = |x: [f64; 2], f: f64| {
        unsafe { fmi2SetContinuousStates(fmu.c, x.as_ptr(), 2) };
        assert_eq!(fmu.set_r(&[VR_F], &[f]), Status::OK);
        unknowns.map(|vr| fmu.get_r(vr))
    };
    for seed in [
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
        [0.7, -1.3, 2.1],
    ] {
        let h = 1e-6;
        let plus = values([x0[0] + h * seed[0], x0[1] + h * seed[1]], f0 + h * seed[2]);
        let minus = values([x0[0] - h * seed[0], x0[1] - h * seed[1]], f0 - h * seed[2]);
        values(x0, f0);
        let (status, exact) = directional(&fmu, &unknowns, &knowns, &seed);
        assert_eq!(status, Status::OK, "{}", fmu.last_message());
        for i in 0..unknowns.len() {
            let central = (plus[i] - minus[i]) / (2.0 * h);
            assert!(
                (exact[i] - central).abs() <= 1e-6 * central.abs().max(1.0),
                "seed {seed:?}, unknown {}: {} vs {central}",
                unknowns[i],
                exact[i]
            );
        }
    }
    // The closed form: der(v) = (F - c v - k x) / m with m = 2, c = 0.5, k = 4.
    let (_, row) = directional(&fmu, &[VR_DER_V], &knowns, &[1.0, 10.0, 100.0]);
    assert_eq!(row, [-4.0 / 2.0 - 0.5 / 2.0 * 10.0 + 100.0 / 2.0]);
}

/// Co-Simulation: outputs with respect to the input only (no feedthrough: 0); every argument
/// checked, with a message; a model that provides no derivatives refuses.
#[test]
fn directional_derivative_arguments_are_checked() {
    use oscillator::{VR_DER_X, VR_F, VR_M, VR_V, VR_X};
    let fmu = Fmu::osc();
    fmu.init();
    let (status, out) = directional(&fmu, &[VR_X, VR_V], &[VR_F], &[1.0]);
    assert_eq!((status, out), (Status::OK, vec![0.0, 0.0]));
    let refusals: [(&[u32], &[u32], &str); 4] = [
        (&[VR_X], &[VR_X], "known vr 6 (\"x\") is no input"),
        (
            &[VR_M],
            &[VR_F],
            "unknown vr 0 (\"m\") is neither an output nor a state derivative",
        ),
        (&[VR_X], &[VR_M], "known vr 0 (\"m\") is no input"),
        (&[77], &[VR_F], "no Real variable with value reference 77"),
    ];
    for (unknowns, knowns, words) in refusals {
        fmu.inst().mode = Mode::StepComplete;
        let (status, _) = directional(&fmu, unknowns, knowns, &[1.0]);
        assert_eq!(status, Status::Error);
        assert!(fmu.last_message().contains(words), "{}", fmu.last_message());
    }
    fmu.inst().mode = Mode::StepComplete;
    let mut out = [0.0];
    let status = unsafe {
        fmi2GetDirectionalDerivative(fmu.c, &VR_X, 1, &VR_F, 1, null(), out.as_mut_ptr())
    };
    assert_eq!(status, Status::Error);
    assert!(
        fmu.last_message().contains("seed is NULL"),
        "{}",
        fmu.last_message()
    );

    let me = me_oscillator();
    to_continuous_time(&me);
    let (status, out) = directional(&me, &[VR_DER_X], &[VR_V], &[2.0]);
    assert_eq!((status, out), (Status::OK, vec![2.0]));

    let test = Fmu::test();
    test.init();
    let (status, _) = directional(&test, &[R_Y], &[R_U], &[1.0]);
    assert_eq!(status, Status::Error);
    assert_eq!(
        test.last_message(),
        "fmi2GetDirectionalDerivative: not supported (providesDirectionalDerivative=\"false\")"
    );
}
