//! Tests of the generic FMI layer's FMI 2.0 functions, called as Rust functions, with a Rust
//! closure as the log sink (a variadic C logger cannot be written in stable Rust; `c_logger`
//! uses fmi-sys's, and the Python tests exercise that path through fmpy), split by topic.

use std::ffi::{CString, c_char};
use std::ptr::{null, null_mut};
use std::sync::{Arc, Mutex};

use serde::{Deserialize, Serialize};

use super::CS_CAPABILITIES;
use super::abi::*;
use super::machine::{ALL_MODES, Mode};
use super::types::*;
use crate::fmi::functions::FmuState;
use crate::fmi::log::LogSink;
use crate::fmi::*;
use crate::models::oscillator;

mod c_logger;
mod concurrency;
mod fmu_state;
mod instantiation;
mod logging;
mod model_exchange;
mod state_machine;
mod stepping;
mod variables;
mod version;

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
        provides_derivatives: false,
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

    fn save_state(&mut self) -> Vec<u8> {
        postcard::to_stdvec(self).unwrap()
    }

    fn restore_state(&mut self, bytes: &[u8]) -> Result<(), String> {
        *self = postcard::from_bytes(bytes).map_err(|e| e.to_string())?;
        Ok(())
    }
}

impl Behaviour for TestModel {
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
}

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
        unsafe { fmi2FreeInstance(self.c) };
    }
}

impl Fmu {
    fn new(entry: ModelEntry, logging_on: bool) -> Fmu {
        Fmu::of_type(entry, fmi2CoSimulation, logging_on)
    }
    /// An instance of `fmu_type` (fmi2CoSimulation or fmi2ModelExchange).
    fn of_type(entry: ModelEntry, fmu_type: fmi2Type, logging_on: bool) -> Fmu {
        let (sink, messages) = recording_sink();
        let id = guid((entry.load)(None).unwrap().description());
        let inst = instantiate_with_sink(
            REGISTRY,
            Some("test"),
            fmu_type,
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
    /// A test instance of `fmu_type` forced into `mode` (to test the rules of modes the FMU
    /// never enters).
    fn in_mode(fmu_type: fmi2Type, mode: Mode) -> Fmu {
        let fmu = Fmu::of_type(TEST_ENTRY, fmu_type, false);
        fmu.inst().mode = mode;
        fmu
    }
    #[allow(clippy::mut_from_ref)]
    fn inst(&self) -> &mut Fmi2Instance {
        unsafe { &mut *(self.c as *mut Fmi2Instance) }
    }
    fn state(&self) -> Mode {
        self.inst().mode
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
            fmi2SetupExperiment(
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
        assert_eq!(unsafe { fmi2EnterInitializationMode(self.c) }, Status::OK);
        assert_eq!(unsafe { fmi2ExitInitializationMode(self.c) }, Status::OK);
    }
    fn step(&self, t: f64, h: f64) -> Status {
        unsafe { fmi2DoStep(self.c, t, h, 0) }
    }
    fn set_r(&self, vr: &[u32], v: &[f64]) -> Status {
        unsafe { fmi2SetReal(self.c, vr.as_ptr(), vr.len(), v.as_ptr()) }
    }
    fn get_r(&self, vr: u32) -> f64 {
        let mut v = f64::NAN;
        assert_eq!(unsafe { fmi2GetReal(self.c, &vr, 1, &mut v) }, Status::OK);
        v
    }
    fn get_state(&self) -> fmi2FMUstate {
        let mut s = null_mut();
        assert_eq!(unsafe { fmi2GetFMUstate(self.c, &mut s) }, Status::OK);
        s
    }
    fn serialize(&self, s: fmi2FMUstate) -> Vec<u8> {
        let mut size = 0;
        assert_eq!(
            unsafe { fmi2SerializedFMUstateSize(self.c, s, &mut size) },
            Status::OK
        );
        let mut bytes = vec![0u8; size];
        let status =
            unsafe { fmi2SerializeFMUstate(self.c, s, bytes.as_mut_ptr() as *mut c_char, size) };
        assert_eq!(status, Status::OK);
        bytes
    }
    fn deserialize(&self, bytes: &[u8]) -> (Status, fmi2FMUstate) {
        let mut s = null_mut();
        let status = unsafe {
            fmi2DeSerializeFMUstate(self.c, bytes.as_ptr() as *const c_char, bytes.len(), &mut s)
        };
        (status, s)
    }
    fn free_state(&self, mut s: fmi2FMUstate) {
        assert_eq!(unsafe { fmi2FreeFMUstate(self.c, &mut s) }, Status::OK);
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
    let mut x = [0.0; 2];
    let mut event_info = fmi2EventInfo::default();
    let (mut enter, mut terminate) = (0, 0);
    let result = unsafe {
        match name {
            "fmi2EnterEventMode" => fmi2EnterEventMode(c),
            "fmi2NewDiscreteStates" => fmi2NewDiscreteStates(c, &mut event_info),
            "fmi2EnterContinuousTimeMode" => fmi2EnterContinuousTimeMode(c),
            "fmi2CompletedIntegratorStep" => {
                fmi2CompletedIntegratorStep(c, 1, &mut enter, &mut terminate)
            }
            "fmi2SetTime" => fmi2SetTime(c, time),
            "fmi2SetContinuousStates" => fmi2SetContinuousStates(c, x.as_ptr(), 0),
            "fmi2GetDerivatives" => fmi2GetDerivatives(c, x.as_mut_ptr(), 0),
            "fmi2GetEventIndicators" => fmi2GetEventIndicators(c, x.as_mut_ptr(), 0),
            "fmi2GetContinuousStates" => fmi2GetContinuousStates(c, x.as_mut_ptr(), 0),
            "fmi2GetNominalsOfContinuousStates" => {
                fmi2GetNominalsOfContinuousStates(c, x.as_mut_ptr(), 0)
            }
            "fmi2SetDebugLogging" => fmi2SetDebugLogging(c, 1, 0, null()),
            "fmi2SetupExperiment" => fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
            "fmi2EnterInitializationMode" => fmi2EnterInitializationMode(c),
            "fmi2ExitInitializationMode" => fmi2ExitInitializationMode(c),
            "fmi2Terminate" => fmi2Terminate(c),
            "fmi2Reset" => fmi2Reset(c),
            "fmi2GetReal" => fmi2GetReal(c, &vr0, 1, &mut real),
            "fmi2GetInteger" => fmi2GetInteger(c, &vr0, 1, &mut int),
            "fmi2GetBoolean" => fmi2GetBoolean(c, &vr0, 1, &mut boolean),
            "fmi2GetString" => fmi2GetString(c, &vr0, 1, &mut string),
            "fmi2SetReal" => fmi2SetReal(c, &R_U, 1, &1.0),
            "fmi2SetInteger" => fmi2SetInteger(c, &I_MODE, 1, &0),
            "fmi2SetBoolean" => fmi2SetBoolean(c, &B_FLAG, 1, &1),
            "fmi2SetString" => fmi2SetString(c, &S_LABEL, 1, &label),
            "fmi2GetFMUstate" => fmi2GetFMUstate(c, &mut new_state),
            "fmi2SetFMUstate" => fmi2SetFMUstate(c, state_box),
            "fmi2FreeFMUstate" => fmi2FreeFMUstate(c, &mut new_state),
            "fmi2SerializedFMUstateSize" => fmi2SerializedFMUstateSize(c, state_box, &mut size),
            "fmi2SerializeFMUstate" => fmi2SerializeFMUstate(
                c,
                state_box,
                buffer.as_mut_ptr() as *mut c_char,
                buffer.len(),
            ),
            "fmi2DeSerializeFMUstate" => fmi2DeSerializeFMUstate(
                c,
                own_state.as_ptr() as *const c_char,
                own_state.len(),
                &mut new_state,
            ),
            "fmi2GetDirectionalDerivative" => {
                fmi2GetDirectionalDerivative(c, null(), 0, null(), 0, null(), null_mut())
            }
            "fmi2SetRealInputDerivatives" => {
                fmi2SetRealInputDerivatives(c, null(), 0, null(), null())
            }
            "fmi2GetRealOutputDerivatives" => {
                fmi2GetRealOutputDerivatives(c, null(), 0, null(), null_mut())
            }
            "fmi2DoStep" => fmi2DoStep(c, time, 0.1, 0),
            "fmi2CancelStep" => fmi2CancelStep(c),
            "fmi2GetStatus" => fmi2GetStatus(c, fmi2DoStepStatus, &mut status),
            "fmi2GetRealStatus" => fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut real),
            "fmi2GetIntegerStatus" => fmi2GetIntegerStatus(c, fmi2LastSuccessfulTime, &mut int),
            "fmi2GetBooleanStatus" => fmi2GetBooleanStatus(c, fmi2Terminated, &mut boolean),
            "fmi2GetStringStatus" => fmi2GetStringStatus(c, fmi2PendingStatus, &mut string),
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
