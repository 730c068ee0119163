//! Tests of the layer's FMI 3.0 functions, called as Rust functions on the Oscillator (the
//! layer's test model) with a Rust closure as the log sink. The calling-sequence tables of the
//! standard are checked on the packed FMUs by tests/python/test_fmi3_state_machine.py.

use std::ffi::CStr;
use std::ptr::{null, null_mut};
use std::sync::{Arc, Mutex};

use super::abi::*;
use super::machine::Mode;
use super::types::*;
use super::{TIME_VR, value_reference};
use crate::fmi::*;
use crate::models::oscillator;

type Messages = Arc<Mutex<Vec<(Status, String, String)>>>;

struct Fmu {
    c: fmi3Instance,
    messages: Messages,
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi3FreeInstance(self.c) };
    }
}

/// The FMI 3.0 value reference of an Oscillator variable.
fn vr(name: &str) -> u32 {
    let desc = oscillator::description();
    value_reference(desc.variables.iter().position(|v| v.name == name).unwrap())
}

impl Fmu {
    fn new(interface: Interface) -> Fmu {
        let messages: Messages = Arc::default();
        let m = messages.clone();
        let sink: crate::fmi::log::LogSink =
            Box::new(move |s, c, t| m.lock().unwrap().push((s, c.to_string(), t.to_string())));
        let func = match interface {
            Interface::ModelExchange => "fmi3InstantiateModelExchange",
            Interface::CoSimulation => "fmi3InstantiateCoSimulation",
        };
        let inst = new_instance(
            func,
            crate::models::ALL,
            interface,
            Some("t"),
            Some(&guid(&oscillator::description())),
            None,
            false,
            false,
            None,
            sink,
        )
        .expect("instantiates");
        Fmu {
            c: Box::into_raw(inst) as fmi3Instance,
            messages,
        }
    }
    fn inst(&self) -> &Fmi3Instance {
        unsafe { &*(self.c as *const Fmi3Instance) }
    }
    fn mode(&self) -> Mode {
        self.inst().mode
    }
    fn last(&self) -> String {
        self.messages.lock().unwrap().last().unwrap().2.clone()
    }
    fn init(&self) {
        unsafe {
            assert_eq!(
                fmi3EnterInitializationMode(self.c, false, 0.0, 0.0, true, 10.0),
                fmi3Status::OK
            );
            assert_eq!(fmi3ExitInitializationMode(self.c), fmi3Status::OK);
        }
    }
    fn get(&self, name: &str) -> f64 {
        let mut v = f64::NAN;
        let r = vr(name);
        assert_eq!(
            unsafe { fmi3GetFloat64(self.c, &r, 1, &mut v, 1) },
            fmi3Status::OK
        );
        v
    }
    fn step(&self, t: f64, h: f64) -> fmi3Status {
        let (mut e, mut term, mut early, mut last) = (true, true, true, -1.0);
        let status =
            unsafe { fmi3DoStep(self.c, t, h, true, &mut e, &mut term, &mut early, &mut last) };
        if status == fmi3Status::OK {
            assert!(!e && !term && !early);
            assert!((last - (t + h)).abs() < 1e-12, "{last}");
        }
        status
    }
}

#[test]
fn version_and_layouts() {
    let text = unsafe { CStr::from_ptr(fmi3GetVersion()) };
    assert_eq!(text.to_str().unwrap(), "3.0");
    assert_eq!(std::mem::size_of::<fmi3Boolean>(), 1);
    assert_eq!(std::mem::size_of::<fmi3Status>(), 4);
    use fmi::fmi3::binding as b;
    assert_eq!(
        std::mem::size_of::<fmi3Status>(),
        std::mem::size_of::<b::fmi3Status>()
    );
}

#[test]
fn co_simulation_steps_the_closed_form_and_reads_time() {
    let fmu = Fmu::new(Interface::CoSimulation);
    fmu.init();
    assert_eq!(fmu.mode(), Mode::StepMode);
    for n in 0..100 {
        assert_eq!(fmu.step(n as f64 * 0.01, 0.01), fmi3Status::OK);
    }
    let (gamma, wd, t) = (0.25f64, (4.0f64 - 0.0625).sqrt(), 1.0f64);
    let x = (-gamma * t).exp() * ((wd * t).cos() + gamma / wd * (wd * t).sin());
    assert!((fmu.get("x") - x).abs() < 1e-12);
    let (mut time, r) = (0.0, TIME_VR);
    unsafe { fmi3GetFloat64(fmu.c, &r, 1, &mut time, 1) };
    assert!((time - 1.0).abs() < 1e-12);
    let mut steps = 0;
    let s = vr("steps");
    assert_eq!(
        unsafe { fmi3GetInt32(fmu.c, &s, 1, &mut steps, 1) },
        fmi3Status::OK
    );
    assert_eq!(steps, 100);
    // The same refusals as FMI 2.0, with the same messages.
    assert_eq!(fmu.step(1.5, 0.01), fmi3Status::Error);
    assert!(
        fmu.last().starts_with(
            "fmi3DoStep: currentCommunicationPoint 1.5 differs from the instance time 1"
        ),
        "{}",
        fmu.last()
    );
    assert_eq!(fmu.mode(), Mode::Terminated, "an error ends in Terminated");
    assert_eq!(fmu.step(1.0, 0.01), fmi3Status::Error);
    assert!(
        fmu.last()
            .contains("illegal call sequence (state is Terminated)")
    );
}

#[test]
fn value_references_are_unique_and_types_are_checked() {
    let fmu = Fmu::new(Interface::CoSimulation);
    let (x, steps) = (vr("x"), vr("steps"));
    let mut b = [0u8; 1];
    let mut i = 0i8;
    unsafe {
        assert_eq!(fmi3GetInt8(fmu.c, &x, 1, &mut i, 1), fmi3Status::Error);
    }
    assert_eq!(
        fmu.last(),
        format!("fmi3GetInt8: vr {x} is the Float64 variable \"x\", not an Int8")
    );
    let fmu = Fmu::new(Interface::CoSimulation);
    unsafe {
        assert_eq!(
            fmi3GetBoolean(fmu.c, &steps, 1, b.as_mut_ptr() as *mut bool, 1),
            fmi3Status::Error
        );
    }
    assert!(
        fmu.last()
            .contains("is the Int32 variable \"steps\", not a Boolean")
    );
    let fmu = Fmu::new(Interface::CoSimulation);
    let (mut v, no) = (0.0, 999);
    unsafe {
        assert_eq!(fmi3GetFloat64(fmu.c, &no, 1, &mut v, 1), fmi3Status::Error);
    }
    assert!(fmu.last().ends_with("no variable with value reference 999"));
    // Zero value references of an unused type are fine; nValues must match.
    let fmu = Fmu::new(Interface::CoSimulation);
    unsafe {
        assert_eq!(
            fmi3GetUInt64(fmu.c, null(), 0, null_mut(), 0),
            fmi3Status::OK
        );
        assert_eq!(fmi3GetFloat64(fmu.c, &x, 1, &mut v, 2), fmi3Status::Error);
    }
    assert!(fmu.last().contains("nValues = 2"));
    // time cannot be set, a NaN is refused with the FMI 2.0 message.
    let fmu = Fmu::new(Interface::CoSimulation);
    let t = TIME_VR;
    unsafe {
        assert_eq!(fmi3SetFloat64(fmu.c, &t, 1, &1.0, 1), fmi3Status::Error);
    }
    assert!(fmu.last().contains("independent variable"));
    let fmu = Fmu::new(Interface::CoSimulation);
    let m = vr("m");
    unsafe {
        assert_eq!(
            fmi3SetFloat64(fmu.c, &m, 1, &f64::NAN, 1),
            fmi3Status::Error
        );
    }
    assert_eq!(
        fmu.last(),
        format!("fmi3SetFloat64: value NaN for \"m\" (vr {m}) is not finite")
    );
}

#[test]
fn model_exchange_runs_the_equations() {
    let fmu = Fmu::new(Interface::ModelExchange);
    let mut n = 7;
    unsafe {
        assert_eq!(
            fmi3GetNumberOfContinuousStates(fmu.c, &mut n),
            fmi3Status::OK
        );
    }
    assert_eq!(n, 2);
    fmu.init();
    assert_eq!(fmu.mode(), Mode::EventMode);
    let mut flags = [1u8; 5];
    let mut next = 1.0;
    unsafe {
        let p = flags.as_mut_ptr() as *mut bool;
        assert_eq!(
            fmi3UpdateDiscreteStates(fmu.c, p, p.add(1), p.add(2), p.add(3), p.add(4), &mut next),
            fmi3Status::OK
        );
        assert_eq!(flags, [0; 5]);
        assert_eq!(fmi3EnterContinuousTimeMode(fmu.c), fmi3Status::OK);
        let y = [0.5, 1.0];
        let mut dx = [0.0; 2];
        assert_eq!(fmi3SetTime(fmu.c, 0.25), fmi3Status::OK);
        assert_eq!(
            fmi3SetContinuousStates(fmu.c, y.as_ptr(), 2),
            fmi3Status::OK
        );
        assert_eq!(
            fmi3GetContinuousStateDerivatives(fmu.c, dx.as_mut_ptr(), 2),
            fmi3Status::OK
        );
        assert_eq!(dx, [1.0, -0.5 - 2.0]);
        let (mut enter, mut term) = (true, true);
        assert_eq!(
            fmi3CompletedIntegratorStep(fmu.c, true, &mut enter, &mut term),
            fmi3Status::OK
        );
        assert!(!enter && !term);
        assert_eq!(fmi3EnterEventMode(fmu.c), fmi3Status::OK);
        assert_eq!(fmi3Terminate(fmu.c), fmi3Status::OK);
    }
    assert_eq!(fmu.get("x"), 0.5);
    // Co-Simulation functions are refused.
    let fmu = Fmu::new(Interface::ModelExchange);
    fmu.init();
    assert_eq!(fmu.step(0.0, 0.1), fmi3Status::Error);
    assert!(
        fmu.last()
            .contains("a Co-Simulation function, but this is a Model Exchange instance")
    );
}

#[test]
fn fmu_states_do_not_cross_fmi_versions_or_interfaces() {
    let cs = Fmu::new(Interface::CoSimulation);
    cs.init();
    cs.step(0.0, 0.1);
    let mut s: fmi3FMUState = null_mut();
    unsafe { assert_eq!(fmi3GetFMUState(cs.c, &mut s), fmi3Status::OK) };
    let mut size = 0;
    unsafe { fmi3SerializedFMUStateSize(cs.c, s, &mut size) };
    let mut bytes = vec![0u8; size];
    unsafe {
        assert_eq!(
            fmi3SerializeFMUState(cs.c, s, bytes.as_mut_ptr(), size),
            fmi3Status::OK
        );
        fmi3FreeFMUState(cs.c, &mut s);
    }
    assert!(s.is_null());
    // Into a fresh CS instance: continues bit-identically.
    let other = Fmu::new(Interface::CoSimulation);
    let mut restored: fmi3FMUState = null_mut();
    unsafe {
        assert_eq!(
            fmi3DeserializeFMUState(other.c, bytes.as_ptr(), size, &mut restored),
            fmi3Status::OK
        );
        assert_eq!(fmi3SetFMUState(other.c, restored), fmi3Status::OK);
        fmi3FreeFMUState(other.c, &mut restored);
    }
    assert_eq!(other.mode(), Mode::StepMode);
    assert_eq!(cs.step(0.1, 0.1), fmi3Status::OK);
    assert_eq!(other.step(0.1, 0.1), fmi3Status::OK);
    assert_eq!(cs.get("x").to_bits(), other.get("x").to_bits());
    // Not into Model Exchange.
    let me = Fmu::new(Interface::ModelExchange);
    unsafe {
        assert_eq!(
            fmi3DeserializeFMUState(me.c, bytes.as_ptr(), size, &mut restored),
            fmi3Status::Error
        );
    }
    assert!(
        me.last()
            .contains("cannot be restored into a Model Exchange instance")
    );
    // An FMI 2.0 state of the same model is refused: another state machine.
    let layer = crate::fmi::fmu_state::LayerState {
        mode: 2,
        time: 0.0,
        start_time: 0.0,
        stop_time: None,
        tolerance: None,
    };
    let mut model = oscillator::factory().create();
    let fmi2 = crate::fmi::fmu_state::encode(
        &guid(&oscillator::description()),
        &layer,
        &model.save_state(),
    );
    let fresh = Fmu::new(Interface::CoSimulation);
    unsafe {
        assert_eq!(
            fmi3DeserializeFMUState(fresh.c, fmi2.as_ptr(), fmi2.len(), &mut restored),
            fmi3Status::Error
        );
    }
    assert!(
        fresh.last().contains("saved by another FMI version"),
        "{}",
        fresh.last()
    );
}

/// `sensitivity` of fmi3GetDirectionalDerivative (`Directional`) or fmi3GetAdjointDerivative.
fn partials(
    fmu: &Fmu,
    adjoint: bool,
    unknowns: &[&str],
    knowns: &[&str],
    seed: &[f64],
) -> (fmi3Status, Vec<f64>) {
    let (u, k): (Vec<u32>, Vec<u32>) = (
        unknowns.iter().map(|n| vr(n)).collect(),
        knowns.iter().map(|n| vr(n)).collect(),
    );
    let n_out = if adjoint { k.len() } else { u.len() };
    let mut out = vec![f64::NAN; n_out];
    let f = if adjoint {
        fmi3GetAdjointDerivative
    } else {
        fmi3GetDirectionalDerivative
    };
    let status = unsafe {
        f(
            fmu.c,
            u.as_ptr(),
            u.len(),
            k.as_ptr(),
            k.len(),
            seed.as_ptr(),
            seed.len(),
            out.as_mut_ptr(),
            n_out,
        )
    };
    (status, out)
}

/// Model Exchange at the start state (x = 1, v = 0, m = 1, c = 0.5, k = 4): the Jacobian of
/// (der(x), der(v)) with respect to (x, v, F), forward and as its transpose; wrong lengths
/// and knowns that are no state or input are refused.
#[test]
fn directional_and_adjoint_derivatives_are_the_jacobian_and_its_transpose() {
    let fmu = Fmu::new(Interface::ModelExchange);
    fmu.init();
    let (unknowns, knowns) = (["der(x)", "der(v)"], ["x", "v", "F"]);
    let jacobian = [[0.0, 1.0, 0.0], [-4.0, -0.5, 1.0]];
    let seed = [0.3, -1.1, 2.0];
    let (status, forward) = partials(&fmu, false, &unknowns, &knowns, &seed);
    assert_eq!(status, fmi3Status::OK, "{}", fmu.last());
    for (row, value) in jacobian.iter().zip(&forward) {
        assert_eq!(
            *value,
            row.iter().zip(&seed).map(|(j, s)| j * s).sum::<f64>()
        );
    }
    let (status, adjoint) = partials(&fmu, true, &unknowns, &knowns, &[2.0, -3.0]);
    assert_eq!(status, fmi3Status::OK, "{}", fmu.last());
    for (j, value) in adjoint.iter().enumerate() {
        assert_eq!(*value, 2.0 * jacobian[0][j] - 3.0 * jacobian[1][j]);
    }
    let mut out = [0.0; 2];
    let r = [vr("der(x)"), vr("x")];
    let status = unsafe {
        fmi3GetDirectionalDerivative(
            fmu.c,
            r.as_ptr(),
            1,
            r[1..].as_ptr(),
            1,
            seed.as_ptr(),
            2,
            out.as_mut_ptr(),
            1,
        )
    };
    assert_eq!(status, fmi3Status::Error);
    assert!(
        fmu.last()
            .contains("nSeed = 2 and nSensitivity = 1 must be 1 and 1"),
        "{}",
        fmu.last()
    );
    let fmu = Fmu::new(Interface::ModelExchange);
    fmu.init();
    let (status, _) = partials(&fmu, true, &["der(v)"], &["k"], &[1.0]);
    assert_eq!(status, fmi3Status::Error);
    assert!(fmu.last().contains("fmi3GetAdjointDerivative: known vr 3 (\"k\") is neither an input nor a continuous state"), "{}", fmu.last());
}

#[test]
fn unsupported_capabilities_say_why() {
    for (what, words) in [
        ("clock", "has no clocks"),
        ("dependencies", "providesPerElementDependencies"),
        ("configuration", "no structural parameters"),
        ("event mode", "no Event Mode in Co-Simulation"),
        ("output derivatives", "maxOutputDerivativeOrder"),
        ("partition", "Scheduled Execution"),
    ] {
        let fmu = Fmu::new(Interface::CoSimulation);
        let r = 1;
        let status = unsafe {
            match what {
                "clock" => {
                    fmi3EnterInitializationMode(fmu.c, false, 0.0, 0.0, false, 0.0);
                    fmi3GetClock(fmu.c, &r, 1, null_mut())
                }
                "dependencies" => fmi3GetNumberOfVariableDependencies(fmu.c, 1, null_mut()),
                "configuration" => fmi3EnterConfigurationMode(fmu.c),
                "event mode" => {
                    fmu.init();
                    fmi3EnterEventMode(fmu.c)
                }
                "output derivatives" => {
                    fmu.init();
                    fmi3GetOutputDerivatives(fmu.c, &r, 1, null(), null_mut(), 1)
                }
                _ => fmi3ActivateModelPartition(fmu.c, 0, 0.0),
            }
        };
        assert_eq!(status, fmi3Status::Error, "{what}");
        assert!(fmu.last().contains(words), "{what}: {}", fmu.last());
    }
    let se = unsafe {
        fmi3InstantiateScheduledExecution(
            c"x".as_ptr(),
            c"{x}".as_ptr(),
            null(),
            false,
            false,
            null_mut(),
            None,
            None,
            None,
            None,
        )
    };
    assert!(se.is_null());
}

#[test]
fn instantiate_refuses_with_a_logged_reason() {
    let good = guid(&oscillator::description());
    for (token, refusal, words) in [
        (
            Some("{nope}"),
            None,
            "instantiationToken mismatch: got {nope}",
        ),
        (None, None, "instantiationToken is NULL"),
        (
            Some(good.as_str()),
            Some("eventModeUsed = true, but".to_string()),
            "eventModeUsed",
        ),
    ] {
        let messages: Messages = Arc::default();
        let m = messages.clone();
        let sink: crate::fmi::log::LogSink =
            Box::new(move |s, c, t| m.lock().unwrap().push((s, c.to_string(), t.to_string())));
        let made = new_instance(
            "fmi3InstantiateCoSimulation",
            crate::models::ALL,
            Interface::CoSimulation,
            Some("t"),
            token,
            Some("/tmp/resources/"),
            false,
            false,
            refusal,
            sink,
        );
        assert!(made.is_none());
        let messages = messages.lock().unwrap();
        assert!(messages[0].2.contains(words), "{messages:?}");
        assert_eq!(messages[0].1, "logStatusError");
    }
}

/// The FMU-state functions and FreeInstance, written once for both versions, spell their
/// messages the FMI 3.0 way.
#[test]
fn shared_functions_use_the_fmi3_spellings() {
    let fmu = Fmu::new(Interface::CoSimulation);
    fmu.init();
    let mut s: fmi3FMUState = null_mut();
    unsafe {
        assert_eq!(fmi3GetFMUState(fmu.c, null_mut()), fmi3Status::Error);
        assert_eq!(fmu.last(), "fmi3GetFMUState: FMUState is NULL");
        // Error ends in Terminated, where the FMU-state functions are still legal.
        assert_eq!(fmu.mode(), Mode::Terminated);
        assert_eq!(fmi3GetFMUState(fmu.c, &mut s), fmi3Status::OK);
        let mut size = 0;
        assert_eq!(
            fmi3SerializedFMUStateSize(fmu.c, s, &mut size),
            fmi3Status::OK
        );
        let mut bytes = vec![0u8; size + 1];
        assert_eq!(
            fmi3SerializeFMUState(fmu.c, s, bytes.as_mut_ptr(), size + 1),
            fmi3Status::Error
        );
        assert_eq!(
            fmu.last(),
            format!(
                "fmi3SerializeFMUState: size {} differs from fmi3SerializedFMUStateSize {size}",
                size + 1
            )
        );
        assert_eq!(fmi3FreeFMUState(fmu.c, &mut s), fmi3Status::OK);
        assert!(s.is_null());
        assert_eq!(fmi3SetDebugLogging(fmu.c, true, 0, null()), fmi3Status::OK);
    }
    let messages = fmu.messages.clone();
    drop(fmu);
    assert_eq!(
        messages.lock().unwrap().last().unwrap().2,
        "fmi3FreeInstance()"
    );
}

/// What the neutral layer takes from [`Fmi3`] (for the documentation and the instances) is
/// what the modelDescription.xml says.
#[test]
fn the_version_agrees_with_the_model_description() {
    use crate::fmi::fmi3::Fmi3;
    use crate::fmi::version::Version;
    let desc = oscillator::description();
    let xml = Fmi3::try_model_description_xml(&desc).unwrap();
    for (i, v) in desc.variables.iter().enumerate() {
        let element = format!(
            "<{} name=\"{}\" valueReference=\"{}\"",
            Fmi3::type_name(v.ty),
            v.name,
            Fmi3::value_reference(i, v)
        );
        assert!(xml.contains(&element), "{element}");
    }
    let time = format!(
        "name=\"time\" valueReference=\"{}\"",
        Fmi3::TIME_VR.unwrap()
    );
    assert!(xml.contains(&time));
    // The oscillator provides partial derivatives: those flags say "true".
    let flags = Fmi3::model_exchange_capabilities()
        .into_iter()
        .chain(Fmi3::co_simulation_capabilities())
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
    assert!(xml.contains(&format!("{}=\"{}\"", Fmi3::TOKEN, guid(&desc))));
}

/// `time` is listed among an output's dependencies exactly when the output is a function of
/// time itself (OMSimulator reads a listed value reference 0 as a bad index).
#[test]
fn only_outputs_of_time_itself_list_time() {
    use crate::fmi::fmi3::Fmi3;
    use crate::fmi::version::Version;
    let mut desc = oscillator::description();
    let v = desc.variables.iter_mut().find(|v| v.name == "v").unwrap();
    v.explicit_time = true;
    let xml = Fmi3::try_model_description_xml(&desc).unwrap();
    let output = |name: &str| {
        let line = format!("<Output valueReference=\"{}\"", vr(name));
        xml.lines().find(|l| l.contains(&line)).unwrap().to_string()
    };
    assert!(
        output("x").contains("dependencies=\"7 8\""),
        "{}",
        output("x")
    );
    assert!(
        output("v").contains("dependencies=\"0 7 8\""),
        "{}",
        output("v")
    );
    let local = desc.variables.iter_mut().find(|v| v.name == "x0").unwrap();
    local.explicit_time = true;
    let problems = Fmi3::try_model_description_xml(&desc).unwrap_err();
    assert!(problems.contains("only an output is declared a function of time itself"));
}
