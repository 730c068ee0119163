//! Tests of the generic FMI layer through the same bodies the exported C symbols call, with a
//! Rust closure as the log sink (a variadic C logger cannot be written in stable Rust; the
//! Python tests exercise that path through fmpy).

use std::ffi::{CString, c_char};
use std::ptr::{null, null_mut};
use std::sync::{Arc, Mutex};

use serde::{Deserialize, Serialize};

use super::abi::*;
use super::instance::{ALL_STATES, Instance, State};
use super::log::LogSink;
use super::*;
use crate::models::oscillator;

// ---------------------------------------------------------------------------------------
// A tiny model with one variable of every kind the settability rules distinguish.

const R_P_FIXED: u32 = 0;
const R_P_TUNABLE: u32 = 1;
const R_U: u32 = 2;
const R_Y: u32 = 3;
const R_CALC: u32 = 4;
const R_LOC: u32 = 5;
const R_TIME: u32 = 6;
const R_X_EXACT: u32 = 7;
const I_N: u32 = 0;
const I_MODE: u32 = 1;
const B_FLAG: u32 = 0;
const S_LABEL: u32 = 0;

/// `mode` values that make the model misbehave on purpose.
const MODE_PANIC: i32 = 99;
const MODE_WARN: i32 = 98;

fn test_description() -> ModelDescription {
    use Causality::*;
    use Variability::*;
    let real = |name: &str, vr, causality, variability, start: Option<f64>| Variable {
        start: start.map(Value::Real),
        ..Variable::new(name, vr, VarType::Real, causality, variability)
    };
    ModelDescription {
        model_name: "LayerTest".into(),
        model_identifier: "LayerTest".into(),
        description: "test model of the FMI layer".into(),
        version: "1".into(),
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 1.0,
            tolerance: 1e-6,
            step_size: 0.1,
        },
        log_categories: vec![("logModel".into(), "model messages".into())],
        identity: String::new(),
        variables: vec![
            Variable {
                min: Some(-10.0),
                max: Some(10.0),
                ..real("p_fixed", R_P_FIXED, Parameter, Fixed, Some(1.0))
            },
            real("p_tunable", R_P_TUNABLE, Parameter, Tunable, Some(2.0)),
            real("u", R_U, Input, Continuous, Some(0.0)),
            real("y", R_Y, Output, Continuous, None),
            real("calc", R_CALC, CalculatedParameter, Fixed, None),
            real("loc", R_LOC, Local, Continuous, None),
            real("time", R_TIME, Independent, Continuous, None),
            Variable {
                initial: Some(Initial::Exact),
                ..real("x_exact", R_X_EXACT, Output, Continuous, Some(0.0))
            },
            Variable {
                start: Some(Value::Integer(3)),
                min: Some(0.0),
                max: Some(100.0),
                ..Variable::new("n", I_N, VarType::Integer, Parameter, Fixed)
            },
            Variable {
                start: Some(Value::Integer(0)),
                ..Variable::new("mode", I_MODE, VarType::Integer, Input, Discrete)
            },
            Variable {
                start: Some(Value::Boolean(false)),
                ..Variable::new("flag", B_FLAG, VarType::Boolean, Parameter, Tunable)
            },
            Variable {
                start: Some(Value::String("a".into())),
                ..Variable::new("label", S_LABEL, VarType::String, Parameter, Fixed)
            },
        ],
    }
}

#[derive(Clone, Debug, Default, Serialize, Deserialize)]
struct TestModel {
    p_fixed: f64,
    p_tunable: f64,
    u: f64,
    y: f64,
    x_exact: f64,
    n: i32,
    mode: i32,
    flag: bool,
    label: String,
    t: f64,
}

fn test_create() -> Box<dyn Model> {
    Box::new(TestModel {
        p_fixed: 1.0,
        p_tunable: 2.0,
        n: 3,
        label: "a".into(),
        ..Default::default()
    })
}

/// A model type with a fixed description (the layer's tests need no declarations).
struct Fixed {
    description: ModelDescription,
    create: fn() -> Box<dyn Model>,
}

impl ModelFactory for Fixed {
    fn description(&self) -> &ModelDescription {
        &self.description
    }
    fn create(&self) -> Box<dyn Model> {
        (self.create)()
    }
}

const TEST_ENTRY: ModelEntry = ModelEntry {
    name: "LayerTest",
    load: |_| {
        Ok(Arc::new(Fixed {
            description: test_description(),
            create: test_create,
        }))
    },
};

/// Two models behind one "binary", as the real cdylib serves several.
const REGISTRY: &[ModelEntry] = &[TEST_ENTRY, oscillator::ENTRY];

impl Model for TestModel {
    fn get_real(&mut self, vr: u32) -> Result<f64, String> {
        Ok(match vr {
            R_P_FIXED => self.p_fixed,
            R_P_TUNABLE => self.p_tunable,
            R_U => self.u,
            R_Y => self.y,
            R_CALC => 2.0 * self.p_fixed,
            R_LOC => self.y - self.u,
            R_TIME => self.t,
            R_X_EXACT => self.x_exact,
            _ => return Err(format!("bad vr {vr}")),
        })
    }
    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), String> {
        match vr {
            R_P_FIXED => self.p_fixed = value,
            R_P_TUNABLE => self.p_tunable = value,
            R_U => self.u = value,
            R_X_EXACT => self.x_exact = value,
            _ => return Err(format!("layer let through vr {vr}")),
        }
        Ok(())
    }
    fn get_integer(&mut self, vr: u32) -> Result<i32, String> {
        match vr {
            I_N => Ok(self.n),
            I_MODE => Ok(self.mode),
            _ => Err(format!("bad vr {vr}")),
        }
    }
    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), String> {
        match vr {
            I_N => self.n = value,
            I_MODE => self.mode = value,
            _ => return Err(format!("bad vr {vr}")),
        }
        Ok(())
    }
    fn get_boolean(&mut self, _vr: u32) -> Result<bool, String> {
        Ok(self.flag)
    }
    fn set_boolean(&mut self, _vr: u32, value: bool) -> Result<(), String> {
        self.flag = value;
        Ok(())
    }
    fn get_string(&mut self, _vr: u32) -> Result<String, String> {
        Ok(self.label.clone())
    }
    fn set_string(&mut self, _vr: u32, value: &str) -> Result<(), String> {
        self.label = value.into();
        Ok(())
    }
    fn setup_experiment(&mut self, _tolerance: Option<f64>, start_time: f64) {
        self.t = start_time;
    }
    fn exit_initialization(&mut self, _log: &mut dyn Log) -> Result<(), String> {
        if self.p_fixed == 7.0 {
            return Err("p_fixed = 7 is refused by the model".into());
        }
        self.y = self.x_exact;
        Ok(())
    }
    fn do_step(&mut self, t: f64, h: f64, log: &mut dyn Log) -> Result<(), String> {
        if self.mode == MODE_PANIC {
            panic!("test model panics on purpose");
        }
        if self.mode == MODE_WARN {
            log.log(Severity::Warning, "logModel", "mode 98 warns");
        }
        if self.u < -100.0 {
            return Err("input u below -100 is refused by the model".into());
        }
        self.y += (self.u + self.p_tunable) * h;
        self.t = t + h;
        Ok(())
    }
    fn save_state(&mut self) -> Vec<u8> {
        postcard::to_stdvec(self).unwrap()
    }
    fn restore_state(&mut self, bytes: &[u8]) -> Result<(), String> {
        *self = postcard::from_bytes(bytes).map_err(|e| e.to_string())?;
        Ok(())
    }
}

// ---------------------------------------------------------------------------------------
// Harness.

type Messages = Arc<Mutex<Vec<(Status, String, String)>>>;

fn recording_sink() -> (LogSink, Messages) {
    let messages: Messages = Arc::default();
    let m = messages.clone();
    let sink: LogSink = Box::new(move |status, category, message| {
        m.lock()
            .unwrap()
            .push((status, category.to_string(), message.to_string()))
    });
    (sink, messages)
}

struct Fmu {
    c: fmi2Component,
    messages: Messages,
}

// SAFETY: an instance may be used from any thread, one at a time (FMI 2.0); tests move it.
unsafe impl Send for Fmu {}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { free_instance(self.c) };
    }
}

impl Fmu {
    fn new(entry: ModelEntry, logging_on: bool) -> Fmu {
        let (sink, messages) = recording_sink();
        let id = guid((entry.load)(None).unwrap().description());
        let inst = instantiate_with_sink(
            REGISTRY,
            Some("test"),
            fmi2CoSimulation,
            Some(&id),
            Some("file:///tmp/resources"),
            false,
            logging_on,
            sink,
        )
        .expect("instantiates");
        Fmu {
            c: Box::into_raw(inst) as fmi2Component,
            messages,
        }
    }
    fn test() -> Fmu {
        Fmu::new(TEST_ENTRY, false)
    }
    fn osc() -> Fmu {
        Fmu::new(oscillator::ENTRY, false)
    }
    /// A test instance forced into `state` (to test the masks of states the FMU never enters).
    fn in_state(state: State) -> Fmu {
        let fmu = Fmu::test();
        fmu.inst().state = state;
        fmu
    }
    #[allow(clippy::mut_from_ref)]
    fn inst(&self) -> &mut Instance {
        unsafe { &mut *(self.c as *mut Instance) }
    }
    fn state(&self) -> State {
        self.inst().state
    }
    fn last(&self) -> (Status, String, String) {
        self.messages
            .lock()
            .unwrap()
            .last()
            .cloned()
            .expect("a message")
    }
    fn last_message(&self) -> String {
        self.last().2
    }
    fn count(&self) -> usize {
        self.messages.lock().unwrap().len()
    }
    fn setup(&self, stop: Option<f64>) -> Status {
        unsafe {
            setup_experiment(
                self.c,
                0,
                0.0,
                0.0,
                stop.is_some() as i32,
                stop.unwrap_or(0.0),
            )
        }
    }
    fn init(&self) {
        assert_eq!(self.setup(None), Status::OK);
        assert_eq!(unsafe { enter_initialization_mode(self.c) }, Status::OK);
        assert_eq!(unsafe { exit_initialization_mode(self.c) }, Status::OK);
    }
    fn step(&self, t: f64, h: f64) -> Status {
        unsafe { do_step(self.c, t, h, 0) }
    }
    fn set_r(&self, vr: &[u32], v: &[f64]) -> Status {
        unsafe { set_real(self.c, vr.as_ptr(), vr.len(), v.as_ptr()) }
    }
    fn get_r(&self, vr: u32) -> f64 {
        let mut v = f64::NAN;
        assert_eq!(unsafe { get_real(self.c, &vr, 1, &mut v) }, Status::OK);
        v
    }
    fn get_state(&self) -> fmi2FMUstate {
        let mut s = null_mut();
        assert_eq!(unsafe { get_fmu_state(self.c, &mut s) }, Status::OK);
        s
    }
    fn serialize(&self, s: fmi2FMUstate) -> Vec<u8> {
        let mut size = 0;
        assert_eq!(
            unsafe { serialized_fmu_state_size(self.c, s, &mut size) },
            Status::OK
        );
        let mut bytes = vec![0u8; size];
        let status =
            unsafe { serialize_fmu_state(self.c, s, bytes.as_mut_ptr() as *mut c_char, size) };
        assert_eq!(status, Status::OK);
        bytes
    }
    fn deserialize(&self, bytes: &[u8]) -> (Status, fmi2FMUstate) {
        let mut s = null_mut();
        let status = unsafe {
            deserialize_fmu_state(self.c, bytes.as_ptr() as *const c_char, bytes.len(), &mut s)
        };
        (status, s)
    }
    fn free_state(&self, mut s: fmi2FMUstate) {
        assert_eq!(unsafe { free_fmu_state(self.c, &mut s) }, Status::OK);
        assert!(s.is_null());
    }
}

/// Call an entry point by name with plausible arguments (`c` may be NULL).
unsafe fn call_by_name(name: &str, c: fmi2Component, time: f64, own_state: &[u8]) -> Status {
    let vr0: u32 = 0;
    let mut real = 0.0;
    let mut int = 0;
    let mut boolean = 0;
    let mut string: fmi2String = null();
    let mut status = Status::OK;
    let mut size = 0usize;
    let mut new_state: fmi2FMUstate = null_mut();
    let state_box = Box::into_raw(Box::new(FmuState {
        bytes: own_state.to_vec(),
    })) as fmi2FMUstate;
    let label = c"b".as_ptr();
    let mut buffer = vec![0u8; own_state.len()];
    let result = unsafe {
        match name {
            "fmi2SetDebugLogging" => set_debug_logging(c, 1, 0, null()),
            "fmi2SetupExperiment" => setup_experiment(c, 0, 0.0, 0.0, 0, 0.0),
            "fmi2EnterInitializationMode" => enter_initialization_mode(c),
            "fmi2ExitInitializationMode" => exit_initialization_mode(c),
            "fmi2Terminate" => terminate(c),
            "fmi2Reset" => reset(c),
            "fmi2GetReal" => get_real(c, &vr0, 1, &mut real),
            "fmi2GetInteger" => get_integer(c, &vr0, 1, &mut int),
            "fmi2GetBoolean" => get_boolean(c, &vr0, 1, &mut boolean),
            "fmi2GetString" => get_string(c, &vr0, 1, &mut string),
            "fmi2SetReal" => set_real(c, &R_U, 1, &1.0),
            "fmi2SetInteger" => set_integer(c, &I_MODE, 1, &0),
            "fmi2SetBoolean" => set_boolean(c, &B_FLAG, 1, &1),
            "fmi2SetString" => set_string(c, &S_LABEL, 1, &label),
            "fmi2GetFMUstate" => get_fmu_state(c, &mut new_state),
            "fmi2SetFMUstate" => set_fmu_state(c, state_box),
            "fmi2FreeFMUstate" => free_fmu_state(c, &mut new_state),
            "fmi2SerializedFMUstateSize" => serialized_fmu_state_size(c, state_box, &mut size),
            "fmi2SerializeFMUstate" => serialize_fmu_state(
                c,
                state_box,
                buffer.as_mut_ptr() as *mut c_char,
                buffer.len(),
            ),
            "fmi2DeSerializeFMUstate" => deserialize_fmu_state(
                c,
                own_state.as_ptr() as *const c_char,
                own_state.len(),
                &mut new_state,
            ),
            "fmi2GetDirectionalDerivative" => {
                get_directional_derivative(c, null(), 0, null(), 0, null(), null_mut())
            }
            "fmi2SetRealInputDerivatives" => {
                set_real_input_derivatives(c, null(), 0, null(), null())
            }
            "fmi2GetRealOutputDerivatives" => {
                get_real_output_derivatives(c, null(), 0, null(), null_mut())
            }
            "fmi2DoStep" => do_step(c, time, 0.1, 0),
            "fmi2CancelStep" => cancel_step(c),
            "fmi2GetStatus" => get_status(c, fmi2DoStepStatus, &mut status),
            "fmi2GetRealStatus" => get_real_status(c, fmi2LastSuccessfulTime, &mut real),
            "fmi2GetIntegerStatus" => get_integer_status(c, fmi2LastSuccessfulTime, &mut int),
            "fmi2GetBooleanStatus" => get_boolean_status(c, fmi2Terminated, &mut boolean),
            "fmi2GetStringStatus" => get_string_status(c, fmi2PendingStatus, &mut string),
            other => panic!("no dispatch for {other}"),
        }
    };
    unsafe {
        drop(Box::from_raw(state_box as *mut FmuState));
        if !new_state.is_null() {
            drop(Box::from_raw(new_state as *mut FmuState));
        }
    }
    result
}

// ---------------------------------------------------------------------------------------
// State machine.

#[test]
fn every_function_refuses_every_state_it_is_illegal_in() {
    let mut refused = 0;
    for &(func, mask) in MASKS {
        for state in ALL_STATES {
            let fmu = Fmu::in_state(state);
            let own = fmu.inst().snapshot();
            let time = fmu.inst().time;
            let before = fmu.count();
            let status = unsafe { call_by_name(func, fmu.c, time, &own) };
            let illegal = format!("{func}: illegal call sequence (state is {})", state.name());
            let logged: Vec<String> = fmu.messages.lock().unwrap()[before..]
                .iter()
                .map(|m| m.2.clone())
                .collect();
            if mask.contains(state) {
                assert!(
                    logged.iter().all(|m| !m.contains("illegal call sequence")),
                    "{func} in {state}: {logged:?}"
                );
            } else {
                refused += 1;
                assert_eq!(status, Status::Error, "{func} in {state}");
                assert!(
                    logged.iter().any(|m| m.starts_with(&illegal)),
                    "{func} in {state}: {logged:?}"
                );
                let expected = if state == State::Fatal {
                    State::Fatal
                } else {
                    State::Error
                };
                assert_eq!(fmu.state(), expected, "{func} in {state}");
            }
        }
    }
    // Counted by hand from the standard's table: 30 functions x 9 states minus allowed pairs.
    assert_eq!(refused, 131);
}

#[test]
fn every_function_with_a_null_component_returns_error_without_crashing() {
    for &(func, _) in MASKS {
        assert_eq!(
            unsafe { call_by_name(func, null_mut(), 0.0, &[]) },
            Status::Error,
            "{func}"
        );
    }
    unsafe { free_instance(null_mut()) };
}

#[test]
fn lifecycle_through_every_reachable_state() {
    let fmu = Fmu::test();
    assert_eq!(fmu.state(), State::Instantiated);
    assert_eq!(fmu.setup(Some(1.0)), Status::OK);
    assert_eq!(unsafe { enter_initialization_mode(fmu.c) }, Status::OK);
    assert_eq!(fmu.state(), State::InitializationMode);
    assert_eq!(fmu.set_r(&[R_X_EXACT], &[0.5]), Status::OK);
    assert_eq!(unsafe { exit_initialization_mode(fmu.c) }, Status::OK);
    assert_eq!(fmu.state(), State::StepComplete);
    assert_eq!(fmu.get_r(R_Y), 0.5);
    assert_eq!(fmu.step(0.0, 0.25), Status::OK);
    // y' = u + p_tunable = 2
    assert_eq!(fmu.get_r(R_Y), 1.0);
    let mut t = 0.0;
    assert_eq!(
        unsafe { get_real_status(fmu.c, fmi2LastSuccessfulTime, &mut t) },
        Status::OK
    );
    assert_eq!(t, 0.25);
    assert_eq!(unsafe { terminate(fmu.c) }, Status::OK);
    assert_eq!(fmu.state(), State::Terminated);
    assert_eq!(fmu.get_r(R_Y), 1.0);
    assert_eq!(unsafe { reset(fmu.c) }, Status::OK);
    assert_eq!(fmu.state(), State::Instantiated);
    fmu.init();
    assert_eq!(fmu.get_r(R_Y), 0.0, "reset recreates the model");
}

#[test]
fn model_errors_go_to_the_error_state_and_reset_recovers() {
    let fmu = Fmu::test();
    assert_eq!(fmu.set_r(&[R_P_FIXED], &[7.0]), Status::OK);
    assert_eq!(fmu.setup(None), Status::OK);
    assert_eq!(unsafe { enter_initialization_mode(fmu.c) }, Status::OK);
    assert_eq!(unsafe { exit_initialization_mode(fmu.c) }, Status::Error);
    assert_eq!(
        fmu.last_message(),
        "fmi2ExitInitializationMode: p_fixed = 7 is refused by the model"
    );
    assert_eq!(fmu.last().0, Status::Error);
    assert_eq!(fmu.state(), State::Error);
    assert_eq!(fmu.step(0.0, 0.1), Status::Error);
    assert_eq!(unsafe { reset(fmu.c) }, Status::OK);
    fmu.init();
    assert_eq!(fmu.set_r(&[R_U], &[-200.0]), Status::OK);
    assert_eq!(fmu.step(0.0, 0.1), Status::Error);
    assert!(fmu.last_message().contains("below -100"));
    assert_eq!(fmu.state(), State::Error);
}

// ---------------------------------------------------------------------------------------
// Variables.

#[test]
fn unknown_value_references_wrong_types_and_null_arrays_are_errors() {
    let fmu = Fmu::test();
    fmu.init();
    let mut v = 0.0;
    assert_eq!(unsafe { get_real(fmu.c, &42, 1, &mut v) }, Status::Error);
    assert_eq!(
        fmu.last_message(),
        "fmi2GetReal: no Real variable with value reference 42"
    );

    let fmu = Fmu::test();
    fmu.init();
    let mut i = 0;
    assert_eq!(
        unsafe { get_integer(fmu.c, &R_X_EXACT, 1, &mut i) },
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
                0 => get_real(fmu.c, null(), 1, &mut v),
                1 => get_real(fmu.c, &R_Y, 1, null_mut()),
                2 => set_real(fmu.c, null(), 2, &1.0),
                3 => set_string(fmu.c, &S_LABEL, 1, null()),
                _ => set_debug_logging(fmu.c, 1, 1, null()),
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
        unsafe { set_string(fmu.c, &S_LABEL, 1, strings.as_ptr()) },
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
        unsafe { get_real(fmu.c, null(), 0, null_mut()) },
        Status::OK
    );
    assert_eq!(unsafe { set_real(fmu.c, null(), 0, null()) }, Status::OK);
}

#[test]
fn every_type_round_trips_through_get_and_set() {
    let fmu = Fmu::test();
    let label = CString::new("hello").unwrap();
    unsafe {
        assert_eq!(set_integer(fmu.c, &I_N, 1, &42), Status::OK);
        assert_eq!(set_boolean(fmu.c, &B_FLAG, 1, &1), Status::OK);
        assert_eq!(set_string(fmu.c, &S_LABEL, 1, &label.as_ptr()), Status::OK);
    }
    fmu.init();
    let (mut i, mut b, mut s) = (0, 0, null());
    unsafe {
        assert_eq!(get_integer(fmu.c, &I_N, 1, &mut i), Status::OK);
        assert_eq!(get_boolean(fmu.c, &B_FLAG, 1, &mut b), Status::OK);
        assert_eq!(get_string(fmu.c, &S_LABEL, 1, &mut s), Status::OK);
        assert_eq!((i, b), (42, fmi2True));
        assert_eq!(std::ffi::CStr::from_ptr(s).to_str().unwrap(), "hello");
    }
    let vrs = [R_P_FIXED, R_P_TUNABLE, R_CALC];
    let mut values = [0.0; 3];
    assert_eq!(
        unsafe { get_real(fmu.c, vrs.as_ptr(), 3, values.as_mut_ptr()) },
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
            State::Instantiated,
            State::InitializationMode,
            State::StepComplete,
        ]
        .into_iter()
        .enumerate()
        {
            let fmu = Fmu::test();
            if state != State::Instantiated {
                assert_eq!(fmu.setup(None), Status::OK);
                assert_eq!(unsafe { enter_initialization_mode(fmu.c) }, Status::OK);
            }
            if state == State::StepComplete {
                assert_eq!(unsafe { exit_initialization_mode(fmu.c) }, Status::OK);
            }
            let status = unsafe {
                match ty {
                    VarType::Real => set_real(fmu.c, &vr, 1, &1.5),
                    VarType::Integer => set_integer(fmu.c, &vr, 1, &5),
                    VarType::Boolean => set_boolean(fmu.c, &vr, 1, &1),
                    VarType::String => set_string(fmu.c, &vr, 1, &label),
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
    assert_eq!(unsafe { set_integer(fmu.c, &I_N, 1, &101) }, Status::Error);
    assert!(
        fmu.last_message()
            .contains("\"n\" (vr 0) is above its max 100")
    );
}

// ---------------------------------------------------------------------------------------
// Stepping.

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
            enter_initialization_mode(fmu.c);
            exit_initialization_mode(fmu.c);
        }
        assert_eq!(fmu.step(t, h), Status::Error, "t={t} h={h}");
        assert!(fmu.last_message().contains(words), "{}", fmu.last_message());
        assert_eq!(fmu.inst().time, 0.0);
    }
    // Variable steps, a master's rounding of t, and landing on the stop time by rounding.
    let fmu = Fmu::test();
    assert_eq!(fmu.setup(Some(1.0)), Status::OK);
    unsafe {
        enter_initialization_mode(fmu.c);
        exit_initialization_mode(fmu.c);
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
        unsafe { get_integer(fmu.c, &oscillator::VR_STEPS, 1, &mut steps) },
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
    unsafe { enter_initialization_mode(fmu.c) };
    assert_eq!(unsafe { exit_initialization_mode(fmu.c) }, Status::Error);
    assert!(fmu.last_message().contains("mass m = 0 must be > 0"));
}

#[test]
fn status_queries_and_missing_capabilities() {
    let fmu = Fmu::test();
    fmu.init();
    let (mut status, mut b, mut i, mut s) = (Status::OK, 7, 0, null());
    unsafe {
        assert_eq!(
            get_boolean_status(fmu.c, fmi2Terminated, &mut b),
            Status::OK
        );
        assert_eq!(b, fmi2False);
        assert_eq!(
            get_status(fmu.c, fmi2DoStepStatus, &mut status),
            Status::Discard
        );
        assert_eq!(
            get_string_status(fmu.c, fmi2PendingStatus, &mut s),
            Status::Discard
        );
        assert_eq!(
            fmu.state(),
            State::StepComplete,
            "fmi2Discard changes no state"
        );
        assert_eq!(
            get_integer_status(fmu.c, fmi2LastSuccessfulTime, &mut i),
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
    assert_eq!(unsafe { get_real_status(fmu.c, 17, &mut r) }, Status::Error);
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
    assert_eq!(text(get_types_platform()), "default");
    assert_eq!(text(get_version()), "2.0");
}

// ---------------------------------------------------------------------------------------
// Logging.

#[test]
fn logging_filters_by_category_but_always_delivers_errors() {
    let fmu = Fmu::test();
    fmu.init();
    unsafe { set_integer(fmu.c, &I_MODE, 1, &MODE_WARN) };
    assert_eq!(
        fmu.step(0.0, 0.1),
        Status::Warning,
        "the model's warning is the worst status"
    );
    assert_eq!(fmu.count(), 0, "logging is off");

    let on = [c"logModel".as_ptr(), c"logCalls".as_ptr()];
    assert_eq!(
        unsafe { set_debug_logging(fmu.c, 1, 2, on.as_ptr()) },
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
        unsafe { set_debug_logging(fmu.c, 1, 1, bad.as_ptr()) },
        Status::Error
    );
    assert!(
        fmu.last_message()
            .contains("unknown log category \"logNoSuchThing\"")
    );

    // Everything off: errors still arrive.
    let fmu = Fmu::new(TEST_ENTRY, true);
    assert_eq!(
        unsafe { set_debug_logging(fmu.c, 0, 0, null()) },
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
    unsafe { set_integer(fmu.c, &I_MODE, 1, &MODE_PANIC) };
    assert_eq!(fmu.step(0.0, 0.1), Status::Fatal);
    assert_eq!(fmu.state(), State::Fatal);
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
    assert_eq!(unsafe { get_real(fmu.c, &R_Y, 1, &mut v) }, Status::Error);
    assert!(
        fmu.last_message()
            .contains("illegal call sequence (state is fatal)")
    );
}

// ---------------------------------------------------------------------------------------
// Instantiation.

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
        (
            Some("x"),
            fmi2ModelExchange,
            Some(&good),
            "Co-Simulation only",
        ),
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

// ---------------------------------------------------------------------------------------
// FMU state.

fn run_x(fmu: &Fmu, from: usize, n: usize) -> Vec<u64> {
    (from..from + n)
        .map(|k| {
            let t = k as f64 * 0.01;
            // A varying input, so the continuation depends on the restored time and state.
            assert_eq!(
                fmu.set_r(&[oscillator::VR_F], &[(3.0 * t).sin()]),
                Status::OK
            );
            assert_eq!(fmu.step(fmu.inst().time, 0.01), Status::OK);
            fmu.get_r(oscillator::VR_X).to_bits()
        })
        .collect()
}

#[test]
fn get_and_set_fmu_state_rewind_bit_identically() {
    let fmu = Fmu::osc();
    fmu.init();
    run_x(&fmu, 0, 10);
    let time_saved = fmu.inst().time;
    let saved = fmu.get_state();
    let first = run_x(&fmu, 10, 20);
    assert_ne!(fmu.inst().time, time_saved);
    assert_eq!(unsafe { set_fmu_state(fmu.c, saved) }, Status::OK);
    assert_eq!(fmu.inst().time.to_bits(), time_saved.to_bits());
    let again = run_x(&fmu, 10, 20);
    assert_eq!(first, again);

    // GetFMUstate with an existing state overwrites it in place.
    let mut reused = saved;
    assert_eq!(unsafe { get_fmu_state(fmu.c, &mut reused) }, Status::OK);
    assert_eq!(reused, saved);
    fmu.free_state(saved);
    let mut null_state: fmi2FMUstate = null_mut();
    assert_eq!(
        unsafe { free_fmu_state(fmu.c, &mut null_state) },
        Status::OK
    );
}

#[test]
fn serialized_state_restores_in_a_fresh_instance_and_continues_bit_identically() {
    let a = Fmu::osc();
    a.init();
    run_x(&a, 0, 15);
    let s = a.get_state();
    let bytes = a.serialize(s);
    a.free_state(s);
    let continued = run_x(&a, 15, 25);

    let b = Fmu::osc();
    let (status, restored) = b.deserialize(&bytes);
    assert_eq!(status, Status::OK);
    assert_eq!(unsafe { set_fmu_state(b.c, restored) }, Status::OK);
    assert_eq!(b.state(), State::StepComplete);
    assert_eq!(run_x(&b, 15, 25), continued);
    b.free_state(restored);

    // The size must match.
    let s = b.get_state();
    let mut buf = vec![0u8; bytes.len() + 1];
    let status = unsafe { serialize_fmu_state(b.c, s, buf.as_mut_ptr() as *mut c_char, buf.len()) };
    assert_eq!(status, Status::Error);
    assert!(
        b.last_message()
            .contains("differs from fmi2SerializedFMUstateSize")
    );
}

#[test]
fn bad_state_bytes_are_refused_and_change_nothing() {
    let a = Fmu::osc();
    a.init();
    run_x(&a, 0, 5);
    let s = a.get_state();
    let bytes = a.serialize(s);
    a.free_state(s);

    let foreign = {
        let t = Fmu::test();
        t.init();
        let s = t.get_state();
        let bytes = t.serialize(s);
        t.free_state(s);
        bytes
    };
    let mut cases: Vec<(String, Vec<u8>)> = vec![
        ("empty".into(), vec![]),
        ("foreign GUID".into(), foreign),
        ("trailing byte".into(), [bytes.clone(), vec![0]].concat()),
    ];
    for n in [1, 8, 20, bytes.len() / 2, bytes.len() - 1] {
        cases.push((format!("truncated to {n}"), bytes[..n].to_vec()));
    }
    for i in [0, 9, 20, bytes.len() / 2, bytes.len() - 5, bytes.len() - 1] {
        let mut b = bytes.clone();
        b[i] ^= 0x10;
        cases.push((format!("bit flip at {i}"), b));
    }

    for (what, bad) in &cases {
        let fmu = Fmu::osc();
        fmu.init();
        run_x(&fmu, 0, 3);
        let good = fmu.get_state();
        let x_before = fmu.get_r(oscillator::VR_X);
        let time_before = fmu.inst().time;

        // DeSerialize refuses and makes no state.
        let (status, made) = fmu.deserialize(bad);
        assert_eq!(status, Status::Error, "{what}");
        assert!(made.is_null(), "{what}");
        // SetFMUstate with the same bytes (smuggled into a state object) refuses too.
        let smuggled = Box::into_raw(Box::new(FmuState { bytes: bad.clone() })) as fmi2FMUstate;
        assert_eq!(
            unsafe { set_fmu_state(fmu.c, smuggled) },
            Status::Error,
            "{what}"
        );
        unsafe { drop(Box::from_raw(smuggled as *mut FmuState)) };

        // Nothing changed but the standard's error state, from which a good state recovers.
        assert_eq!(fmu.state(), State::Error);
        assert_eq!(
            fmu.get_r(oscillator::VR_X).to_bits(),
            x_before.to_bits(),
            "{what}"
        );
        assert_eq!(fmu.inst().time, time_before, "{what}");
        assert_eq!(unsafe { set_fmu_state(fmu.c, good) }, Status::OK);
        assert_eq!(fmu.state(), State::StepComplete);
        assert_eq!(run_x(&fmu, 3, 1).len(), 1);
        fmu.free_state(good);
    }
}

// ---------------------------------------------------------------------------------------
// Concurrency.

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

// ---------------------------------------------------------------------------------------
// The exported C symbols with a true variadic C logger: fmi-sys (a dev-dependency) compiles
// one from C (it formats with vsnprintf and forwards to the `log` crate, a no-op here).

mod c_logger {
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
            let inst = &*(c as *const Instance);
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
}

// ---------------------------------------------------------------------------------------
// Serialized state across processes: the test binary runs itself as the second process.

const CHILD_ENV: &str = "SPACEROBOT_FMU_STATE_FILE";

#[test]
fn serialized_state_continues_bit_identically_in_another_process() {
    let a = Fmu::osc();
    a.init();
    run_x(&a, 0, 15);
    let s = a.get_state();
    let bytes = a.serialize(s);
    a.free_state(s);
    let expected = run_x(&a, 15, 25);

    let path = std::env::temp_dir().join(format!("fmu-state-{}.bin", std::process::id()));
    std::fs::write(&path, &bytes).unwrap();
    let output = std::process::Command::new(std::env::current_exe().unwrap())
        .args([
            "--exact",
            "fmi2::tests::fmu_state_child_process",
            "--ignored",
            "--test-threads=1",
        ])
        .env(CHILD_ENV, &path)
        .output()
        .unwrap();
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stdout)
    );
    let written = std::fs::read(path.with_extension("out")).unwrap();
    let _ = std::fs::remove_file(&path);
    let _ = std::fs::remove_file(path.with_extension("out"));
    let continued: Vec<u64> = written
        .chunks_exact(8)
        .map(|c| u64::from_le_bytes(c.try_into().unwrap()))
        .collect();
    assert_eq!(continued, expected);
}

/// The second process of the test above (does nothing unless it started it).
#[test]
#[ignore]
fn fmu_state_child_process() {
    let Ok(path) = std::env::var(CHILD_ENV) else {
        return;
    };
    let path = std::path::PathBuf::from(path);
    let bytes = std::fs::read(&path).unwrap();
    let b = Fmu::osc();
    let (status, restored) = b.deserialize(&bytes);
    assert_eq!(status, Status::OK);
    assert_eq!(unsafe { set_fmu_state(b.c, restored) }, Status::OK);
    b.free_state(restored);
    let out: Vec<u8> = run_x(&b, 15, 25)
        .iter()
        .flat_map(|x| x.to_le_bytes())
        .collect();
    std::fs::write(path.with_extension("out"), out).unwrap();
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

#[test]
fn instances_are_send() {
    fn assert_send<T: Send>() {}
    assert_send::<Instance>();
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
