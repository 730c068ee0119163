//! The FMI 3.0 C functions: all 75 of `fmi3Functions.h` (the two instantiate functions that
//! need the model registry come from [`crate::export_fmi3!`]), Model Exchange and
//! Co-Simulation implemented, Scheduled Execution, clocks, structural parameters, directional
//! and adjoint derivatives, per-element dependencies and output derivatives declared
//! unsupported: their functions log why and return `fmi3Error` (the instantiate function of
//! Scheduled Execution returns NULL). Each function is spelled once, its
//! [`Rule`](crate::fmi::instance::Rule) beside it; a function whose work is the same in FMI 2.0
//! calls the one definition in [`crate::fmi::functions`].
//!
//! Value references are unique across types: `time` is 0, the description's variables follow
//! from 1 in their order ([`super::value_reference`]). The variables of the models are
//! Float64, Int32, Boolean and String; the getters and setters of the other types work for
//! zero value references and name the value reference otherwise.
//!
//! Safety (for every `unsafe fn` here): the arguments must satisfy the FMI 3.0 C API contract:
//! an instance is NULL or a pointer returned by this library's fmi3Instantiate* and not yet
//! freed, used by one thread at a time; arrays hold at least the given number of elements;
//! strings are NUL-terminated; an FMU state is NULL or one made by this library.
#![allow(clippy::missing_safety_doc, non_snake_case, clippy::too_many_arguments)]

use std::ffi::{CStr, c_char};
use std::fmt;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::PathBuf;

use super::machine::{self, Mode, Mode::*, settable};
use super::types::*;
use super::{TIME_VR, type_name};
use crate::fmi::calls::{
    apply_experiment, check_experiment, completed_integrator_step, do_step, set_time,
};
use crate::fmi::entry::{self, VrList, c_str, out_ref, set_checked, slice, slice_mut};
use crate::fmi::functions::{self, PartialsCall, Product, StateVector::*};
use crate::fmi::instance::{self, Instance, VarInfo, common, cs, me};
use crate::fmi::log::{self, Environment, LogSink};
use crate::fmi::model::*;
use crate::fmi::status::Status;

/// An FMI 3.0 instance.
pub type Fmi3Instance = Instance<Mode>;

/// Where an FMI 3.0 function may be called.
type Rule = instance::Rule<Mode>;

unsafe fn call(
    instance: fmi3Instance,
    rule: &Rule,
    args: fmt::Arguments<'_>,
    body: impl FnOnce(&mut Fmi3Instance) -> Result<Status, String>,
) -> fmi3Status {
    unsafe { entry::call::<Mode>(instance, rule, args, body) }.into()
}

// ---------------------------------------------------------------------------------------
// Functions without an instance, instantiation.

#[unsafe(no_mangle)]
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

/// A sink calling the importer's `logMessage` (none: messages are dropped). The message is
/// final text (`#` is written `##`, the standard's escape of variable references).
pub fn log_message_sink(
    log_message: fmi3LogMessageCallback,
    env: fmi3InstanceEnvironment,
) -> LogSink {
    let env = Environment(env);
    match log_message {
        None => Box::new(|_, _, _| {}),
        Some(callback) => Box::new(move |status, category, message| {
            let category = log::to_cstring(category);
            let message = log::to_cstring(&message.replace('#', "##"));
            // SAFETY: the importer gave us this callback for this environment; the strings
            // are valid NUL-terminated C strings that outlive the call.
            unsafe {
                callback(
                    env.get(),
                    status.into(),
                    category.as_ptr(),
                    message.as_ptr(),
                )
            }
        }),
    }
}

/// The Rust side of fmi3InstantiateModelExchange / fmi3InstantiateCoSimulation: the checks
/// of the interface's own arguments (`refusal`), the model by instantiation token, the
/// instance. Every refusal is logged through `sink`.
#[allow(clippy::too_many_arguments)]
pub fn new_instance(
    func: &str,
    registry: &[ModelEntry],
    interface: Interface,
    instance_name: Option<&str>,
    token: Option<&str>,
    resource_path: Option<&str>,
    visible: bool,
    logging_on: bool,
    refusal: Option<String>,
    sink: LogSink,
) -> Option<Box<Fmi3Instance>> {
    if let Some(message) = refusal {
        sink(
            Status::Error,
            log::CATEGORY_ERROR,
            &format!("{func}: {message}"),
        );
        return None;
    }
    // A native path, with or without the trailing separator.
    let resources = resource_path.map(|p| Ok(PathBuf::from(p)));
    entry::instantiate(
        func,
        registry,
        interface,
        instance_name,
        token,
        resources,
        visible,
        logging_on,
        sink,
    )
}

/// The C argument handling of both instantiate functions.
#[allow(clippy::too_many_arguments)]
unsafe fn instantiate(
    func: &str,
    registry: &[ModelEntry],
    interface: Interface,
    instance_name: fmi3String,
    token: fmi3String,
    resource_path: fmi3String,
    visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    env: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    refusal: Option<String>,
) -> fmi3Instance {
    let result = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: NUL-terminated strings or NULL, as the standard requires.
        let read = |p: fmi3String| {
            (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
        };
        let sink = log_message_sink(log_message, env);
        match new_instance(
            func,
            registry,
            interface,
            read(instance_name).as_deref(),
            read(token).as_deref(),
            read(resource_path).as_deref(),
            visible,
            logging_on,
            refusal,
            sink,
        ) {
            Some(instance) => Box::into_raw(instance) as fmi3Instance,
            None => std::ptr::null_mut(),
        }
    }));
    result.unwrap_or(std::ptr::null_mut())
}

/// fmi3InstantiateModelExchange (the symbol comes from [`crate::export_fmi3!`]).
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate_model_exchange(
    registry: &[ModelEntry],
    instance_name: fmi3String,
    token: fmi3String,
    resource_path: fmi3String,
    visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    env: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    unsafe {
        instantiate(
            "fmi3InstantiateModelExchange",
            registry,
            Interface::ModelExchange,
            instance_name,
            token,
            resource_path,
            visible,
            logging_on,
            env,
            log_message,
            None,
        )
    }
}

/// fmi3InstantiateCoSimulation (the symbol comes from [`crate::export_fmi3!`]). Event Mode and
/// intermediate variables are refused (`hasEventMode="false"`, no variable has
/// `intermediateUpdate="true"`); `earlyReturnAllowed` is accepted and never used.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate_co_simulation(
    registry: &[ModelEntry],
    instance_name: fmi3String,
    token: fmi3String,
    resource_path: fmi3String,
    visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    event_mode_used: fmi3Boolean,
    _early_return_allowed: fmi3Boolean,
    _required_intermediate_variables: *const fmi3ValueReference,
    n_required_intermediate_variables: usize,
    env: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    _intermediate_update: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    let refusal = if event_mode_used {
        Some(
            "eventModeUsed = true, but this FMU has no Event Mode in Co-Simulation (hasEventMode=\"false\")"
                .to_string(),
        )
    } else if n_required_intermediate_variables > 0 {
        Some(format!(
            "{n_required_intermediate_variables} requiredIntermediateVariables, but no variable of this FMU has intermediateUpdate=\"true\""
        ))
    } else {
        None
    };
    unsafe {
        instantiate(
            "fmi3InstantiateCoSimulation",
            registry,
            Interface::CoSimulation,
            instance_name,
            token,
            resource_path,
            visible,
            logging_on,
            env,
            log_message,
            refusal,
        )
    }
}

/// Scheduled Execution is not supported: logs why (if the importer gave a logger and logging
/// is on or not: errors are always logged) and returns NULL.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    _instance_name: fmi3String,
    _token: fmi3String,
    _resource_path: fmi3String,
    _visible: fmi3Boolean,
    _logging_on: fmi3Boolean,
    env: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    _clock_update: fmi3ClockUpdateCallback,
    _lock_preemption: fmi3LockPreemptionCallback,
    _unlock_preemption: fmi3UnlockPreemptionCallback,
) -> fmi3Instance {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        log_message_sink(log_message, env)(
            Status::Error,
            log::CATEGORY_ERROR,
            "fmi3InstantiateScheduledExecution: Scheduled Execution is not supported by this FMU (no <ScheduledExecution> in modelDescription.xml)",
        );
    }));
    std::ptr::null_mut()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
    unsafe { functions::free_instance::<Mode>(instance) }
}

// ---------------------------------------------------------------------------------------
// Logging and the transitions of both interfaces.

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    instance: fmi3Instance,
    logging_on: fmi3Boolean,
    n_categories: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    const RULE: Rule = common("fmi3SetDebugLogging", machine::SETTABLE_FMU_STATE);
    unsafe {
        functions::set_debug_logging(
            instance,
            &RULE,
            format_args!("loggingOn={logging_on}, nCategories={n_categories}"),
            logging_on,
            n_categories,
            categories,
        )
    }
    .into()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    instance: fmi3Instance,
    tolerance_defined: fmi3Boolean,
    tolerance: fmi3Float64,
    start_time: fmi3Float64,
    stop_time_defined: fmi3Boolean,
    stop_time: fmi3Float64,
) -> fmi3Status {
    const RULE: Rule = common("fmi3EnterInitializationMode", &[Instantiated]);
    unsafe {
        call(
            instance,
            &RULE,
            format_args!(
                "toleranceDefined={tolerance_defined}, tolerance={tolerance}, startTime={start_time}, stopTimeDefined={stop_time_defined}, stopTime={stop_time}"
            ),
            |inst| {
                let tolerance = tolerance_defined.then_some(tolerance);
                let stop = stop_time_defined.then_some(stop_time);
                check_experiment(tolerance, start_time, stop)?;
                apply_experiment(inst, tolerance, start_time, stop);
                inst.mode = InitializationMode;
                Ok(Status::OK)
            },
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3ExitInitializationMode(instance: fmi3Instance) -> fmi3Status {
    const RULE: Rule = common("fmi3ExitInitializationMode", &[InitializationMode]);
    unsafe { functions::exit_initialization(instance, &RULE, StepMode, EventMode) }.into()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterEventMode(instance: fmi3Instance) -> fmi3Status {
    const RULE: Rule = common("fmi3EnterEventMode", &[ContinuousTimeMode, StepMode]);
    unsafe {
        call(instance, &RULE, format_args!(""), |inst| {
            if inst.interface == Interface::CoSimulation {
                return Err(
                    "this FMU has no Event Mode in Co-Simulation (hasEventMode=\"false\", eventModeUsed must be false)"
                        .into(),
                );
            }
            inst.mode = EventMode;
            inst.time_floor = inst.time;
            inst.last_step_time = inst.time;
            Ok(Status::OK)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3Terminate(instance: fmi3Instance) -> fmi3Status {
    const RULE: Rule = common("fmi3Terminate", machine::INITIALIZED);
    unsafe {
        call(instance, &RULE, format_args!(""), |inst| {
            inst.mode = Terminated;
            Ok(Status::OK)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3Reset(instance: fmi3Instance) -> fmi3Status {
    const RULE: Rule = common("fmi3Reset", machine::SETTABLE_FMU_STATE);
    unsafe { functions::reset(instance, &RULE) }.into()
}

// ---------------------------------------------------------------------------------------
// Getting and setting variables.

/// The variable with FMI 3.0 value reference `vr` (`None`: the independent variable).
fn lookup(inst: &Fmi3Instance, vr: u32) -> Result<Option<&VarInfo>, String> {
    if vr == TIME_VR {
        return Ok(None);
    }
    inst.var_at(vr as usize - 1)
        .map(Some)
        .ok_or_else(|| format!("no variable with value reference {vr}"))
}

/// "a Float64" / "an Int8".
fn article(type_name: &str) -> &'static str {
    if type_name.starts_with(['I', 'U']) {
        "an"
    } else {
        "a"
    }
}

fn wrong_type(vr: u32, info: Option<&VarInfo>, want: &str) -> String {
    let (ty, name) = match info {
        Some(info) => (type_name(info.ty), info.name.as_str()),
        None => ("Float64", "time"),
    };
    format!(
        "vr {vr} is the {ty} variable \"{name}\", not {} {want}",
        article(want)
    )
}

fn check_n_values(n_value_references: usize, n_values: usize) -> Result<(), String> {
    if n_values != n_value_references {
        return Err(format!(
            "nValues = {n_values}, but the {n_value_references} value references name scalar variables (no arrays): nValues must be {n_value_references}"
        ));
    }
    Ok(())
}

/// fmi3GetXXX: `ty` is the base type of `want` (`None`: a type the models do not use).
#[allow(clippy::too_many_arguments)]
unsafe fn get_values<T>(
    instance: fmi3Instance,
    rule: &Rule,
    want: &'static str,
    ty: Option<VarType>,
    vr: *const fmi3ValueReference,
    n_value_references: usize,
    values: *mut T,
    n_values: usize,
    time: Option<fn(f64) -> T>,
    get: impl Fn(&mut Fmi3Instance, u32) -> Result<T, String>,
) -> fmi3Status {
    let nvr = n_value_references;
    unsafe {
        call(
            instance,
            rule,
            format_args!(
                "nValueReferences={nvr}, valueReferences=[{}]",
                VrList(vr, nvr)
            ),
            |inst| {
                check_n_values(nvr, n_values)?;
                let vrs = slice(vr, nvr, "valueReferences")?;
                let out = slice_mut(values, nvr, "values")?;
                for (&r, o) in vrs.iter().zip(out.iter_mut()) {
                    let target = lookup(inst, r)?;
                    match (target, time) {
                        (None, Some(time)) => *o = time(inst.time),
                        (Some(info), _) if Some(info.ty) == ty => {
                            let model_vr = info.model_vr;
                            *o = get(inst, model_vr).map_err(|e| format!("vr {r}: {e}"))?;
                        }
                        (info, _) => return Err(wrong_type(r, info, want)),
                    }
                }
                Ok(Status::OK)
            },
        )
    }
}

/// fmi3SetXXX: every value checked (existence, type, settability now, finiteness and
/// bounds) before any is set.
#[allow(clippy::too_many_arguments)]
unsafe fn set_values<T: Copy>(
    instance: fmi3Instance,
    rule: &Rule,
    want: &'static str,
    ty: Option<VarType>,
    vr: *const fmi3ValueReference,
    n_value_references: usize,
    values: *const T,
    n_values: usize,
    check: impl Fn(&VarInfo, T) -> Result<(), String>,
    to_real: impl Fn(T) -> f64 + Copy,
    set: impl Fn(&mut dyn Model, u32, T) -> Result<(), String> + Copy,
) -> fmi3Status {
    let nvr = n_value_references;
    unsafe {
        call(
            instance,
            rule,
            format_args!(
                "nValueReferences={nvr}, valueReferences=[{}]",
                VrList(vr, nvr)
            ),
            |inst| {
                check_n_values(nvr, n_values)?;
                let vrs = slice(vr, nvr, "valueReferences")?;
                let values = slice(values, nvr, "values")?;
                for (&r, &v) in vrs.iter().zip(values) {
                    match lookup(inst, r)? {
                        None if ty == Some(VarType::Real) => {
                            return Err(format!(
                                "\"time\" (vr {r}) is the independent variable and cannot be set"
                            ));
                        }
                        Some(info) if Some(info.ty) == ty => {
                            if !settable(info, inst.mode) {
                                return Err(info.not_settable(inst.mode));
                            }
                            check(info, v)?;
                        }
                        info => return Err(wrong_type(r, info, want)),
                    }
                }
                let initialized = matches!(inst.mode, EventMode | ContinuousTimeMode);
                for (&r, &v) in vrs.iter().zip(values) {
                    let info = lookup(inst, r)?.expect("checked above");
                    let (state, model_vr) = (info.state, info.model_vr);
                    set_checked(inst, state, initialized, r, model_vr, v, to_real, set)?;
                }
                Ok(Status::OK)
            },
        )
    }
}

const GET: &[Mode] = machine::GET_VALUES;
const SET: &[Mode] = machine::SET_VALUES;

/// A getter and a setter of a type the models have no variable of.
macro_rules! unused_type {
    ($get:ident, $set:ident, $t:ty, $name:literal) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $get(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: *mut $t,
            n_values: usize,
        ) -> fmi3Status {
            const RULE: Rule = common(stringify!($get), GET);
            unsafe {
                get_values(
                    instance,
                    &RULE,
                    $name,
                    None,
                    vr,
                    nvr,
                    values,
                    n_values,
                    None,
                    |_, _| unreachable!("no variable has this type"),
                )
            }
        }

        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $set(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: *const $t,
            n_values: usize,
        ) -> fmi3Status {
            const RULE: Rule = common(stringify!($set), SET);
            unsafe {
                set_values(
                    instance,
                    &RULE,
                    $name,
                    None,
                    vr,
                    nvr,
                    values,
                    n_values,
                    |_, _| Ok(()),
                    |_| f64::NAN,
                    |_, _, _| unreachable!("no variable has this type"),
                )
            }
        }
    };
}

unused_type!(fmi3GetFloat32, fmi3SetFloat32, fmi3Float32, "Float32");
unused_type!(fmi3GetInt8, fmi3SetInt8, fmi3Int8, "Int8");
unused_type!(fmi3GetUInt8, fmi3SetUInt8, fmi3UInt8, "UInt8");
unused_type!(fmi3GetInt16, fmi3SetInt16, fmi3Int16, "Int16");
unused_type!(fmi3GetUInt16, fmi3SetUInt16, fmi3UInt16, "UInt16");
unused_type!(fmi3GetUInt32, fmi3SetUInt32, fmi3UInt32, "UInt32");
unused_type!(fmi3GetInt64, fmi3SetInt64, fmi3Int64, "Int64");
unused_type!(fmi3GetUInt64, fmi3SetUInt64, fmi3UInt64, "UInt64");

const GET_FLOAT64: Rule = common("fmi3GetFloat64", GET);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetFloat64(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    unsafe {
        get_values(
            instance,
            &GET_FLOAT64,
            "Float64",
            Some(VarType::Real),
            vr,
            nvr,
            values,
            n_values,
            Some(|t| t),
            |inst, r| inst.model.get_real(r),
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetFloat64(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    const RULE: Rule = common("fmi3SetFloat64", SET);
    unsafe {
        set_values(
            instance,
            &RULE,
            "Float64",
            Some(VarType::Real),
            vr,
            nvr,
            values,
            n_values,
            |info, v| info.check_real(v),
            |v| v,
            |model, r, v| model.set_real(r, v),
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetInt32(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut fmi3Int32,
    n_values: usize,
) -> fmi3Status {
    const RULE: Rule = common("fmi3GetInt32", GET);
    unsafe {
        get_values(
            instance,
            &RULE,
            "Int32",
            Some(VarType::Integer),
            vr,
            nvr,
            values,
            n_values,
            None,
            |inst, r| inst.model.get_integer(r),
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetInt32(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3Int32,
    n_values: usize,
) -> fmi3Status {
    const RULE: Rule = common("fmi3SetInt32", SET);
    unsafe {
        set_values(
            instance,
            &RULE,
            "Int32",
            Some(VarType::Integer),
            vr,
            nvr,
            values,
            n_values,
            |info, v| info.check_bounds(v as f64),
            |v| v as f64,
            |model, r, v| model.set_integer(r, v),
        )
    }
}

/// `fmi3Boolean` arrays are read and written as bytes (see [`super::types`]).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetBoolean(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut fmi3Boolean,
    n_values: usize,
) -> fmi3Status {
    const RULE: Rule = common("fmi3GetBoolean", GET);
    unsafe {
        get_values(
            instance,
            &RULE,
            "Boolean",
            Some(VarType::Boolean),
            vr,
            nvr,
            values as *mut u8,
            n_values,
            None,
            |inst, r| inst.model.get_boolean(r).map(u8::from),
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetBoolean(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3Boolean,
    n_values: usize,
) -> fmi3Status {
    const RULE: Rule = common("fmi3SetBoolean", SET);
    unsafe {
        set_values(
            instance,
            &RULE,
            "Boolean",
            Some(VarType::Boolean),
            vr,
            nvr,
            values as *const u8,
            n_values,
            |_, _| Ok(()),
            |v| v as f64,
            |model, r, v| model.set_boolean(r, v != 0),
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetString(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut fmi3String,
    n_values: usize,
) -> fmi3Status {
    const RULE: Rule = common("fmi3GetString", GET);
    unsafe {
        call(
            instance,
            &RULE,
            format_args!("nValueReferences={nvr}"),
            |inst| {
                check_n_values(nvr, n_values)?;
                let vrs = slice(vr, nvr, "valueReferences")?;
                let out = slice_mut(values, nvr, "values")?;
                // The strings stay valid until the next fmi3GetString on this instance.
                let mut strings = Vec::with_capacity(nvr);
                for &r in vrs {
                    let info = lookup(inst, r)?;
                    let model_vr = match info {
                        Some(info) if info.ty == VarType::String => info.model_vr,
                        info => return Err(wrong_type(r, info, "String")),
                    };
                    let s = inst
                        .model
                        .get_string(model_vr)
                        .map_err(|e| format!("vr {r}: {e}"))?;
                    strings.push(log::to_cstring(&s));
                }
                for (o, s) in out.iter_mut().zip(&strings) {
                    *o = s.as_ptr();
                }
                inst.string_buffer = strings;
                Ok(Status::OK)
            },
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetString(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3String,
    n_values: usize,
) -> fmi3Status {
    const RULE: Rule = common("fmi3SetString", SET);
    unsafe {
        set_values(
            instance,
            &RULE,
            "String",
            Some(VarType::String),
            vr,
            nvr,
            values,
            n_values,
            |info, p| {
                c_str(p, &format!("value for \"{}\" (vr {})", info.name, info.vr)).map(|_| ())
            },
            |_| f64::NAN,
            |model, r, p| model.set_string(r, c_str(p, "value")?),
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetBinary(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    _value_sizes: *mut usize,
    values: *mut fmi3Binary,
    n_values: usize,
) -> fmi3Status {
    const RULE: Rule = common("fmi3GetBinary", GET);
    unsafe {
        get_values(
            instance,
            &RULE,
            "Binary",
            None,
            vr,
            nvr,
            values,
            n_values,
            None,
            |_, _| unreachable!("no variable has this type"),
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetBinary(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    _value_sizes: *const usize,
    values: *const fmi3Binary,
    n_values: usize,
) -> fmi3Status {
    const RULE: Rule = common("fmi3SetBinary", SET);
    unsafe {
        set_values(
            instance,
            &RULE,
            "Binary",
            None,
            vr,
            nvr,
            values,
            n_values,
            |_, _| Ok(()),
            |_| f64::NAN,
            |_, _, _| unreachable!("no variable has this type"),
        )
    }
}

// ---------------------------------------------------------------------------------------
// Clocks: none.

/// The answer of every clock function: nothing to do for no value references, else there is
/// no clock to name.
fn no_clocks(nvr: usize) -> Result<Status, String> {
    if nvr == 0 {
        Ok(Status::OK)
    } else {
        Err(format!(
            "{nvr} value references given, but this FMU has no clocks"
        ))
    }
}

/// A clock function; `$modes`: where the standard allows it for clocked variables.
macro_rules! clock_function {
    ($name:ident, $modes:expr, ($($arg:ident: $t:ty),*)) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(
            instance: fmi3Instance,
            _vr: *const fmi3ValueReference,
            nvr: usize,
            $($arg: $t),*
        ) -> fmi3Status {
            const RULE: Rule = common(stringify!($name), $modes);
            $(let _ = $arg;)*
            unsafe { call(instance, &RULE, format_args!("nValueReferences={nvr}"), |_| no_clocks(nvr)) }
        }
    };
}

clock_function!(fmi3GetClock, &[InitializationMode, EventMode], (values: *mut fmi3Clock));
clock_function!(fmi3SetClock, &[InitializationMode, EventMode], (values: *const fmi3Clock));
clock_function!(
    fmi3GetIntervalDecimal,
    &[InitializationMode, EventMode],
    (intervals: *mut fmi3Float64, qualifiers: *mut fmi3IntervalQualifier)
);
clock_function!(
    fmi3GetIntervalFraction,
    &[InitializationMode, EventMode],
    (
        counters: *mut fmi3UInt64,
        resolutions: *mut fmi3UInt64,
        qualifiers: *mut fmi3IntervalQualifier
    )
);
clock_function!(
    fmi3GetShiftDecimal,
    &[InitializationMode],
    (shifts: *mut fmi3Float64)
);
clock_function!(
    fmi3GetShiftFraction,
    &[InitializationMode],
    (counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64)
);
clock_function!(
    fmi3SetIntervalDecimal,
    &[InitializationMode],
    (intervals: *const fmi3Float64)
);
clock_function!(
    fmi3SetIntervalFraction,
    &[InitializationMode],
    (counters: *const fmi3UInt64, resolutions: *const fmi3UInt64)
);
clock_function!(
    fmi3SetShiftDecimal,
    &[InitializationMode],
    (shifts: *const fmi3Float64)
);
clock_function!(
    fmi3SetShiftFraction,
    &[InitializationMode],
    (counters: *const fmi3UInt64, resolutions: *const fmi3UInt64)
);

// ---------------------------------------------------------------------------------------
// Capabilities this FMU does not have (see cs_capabilities and me_capabilities).

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
    instance: fmi3Instance,
    value_reference: fmi3ValueReference,
    _n_dependencies: *mut usize,
) -> fmi3Status {
    const RULE: Rule = common(
        "fmi3GetNumberOfVariableDependencies",
        machine::ANY_BUT_FATAL,
    );
    unsafe {
        functions::refuse(
            instance,
            &RULE,
            format_args!("valueReference={value_reference}"),
            "not supported (providesPerElementDependencies=\"false\"; see <ModelStructure>)",
        )
    }
    .into()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetVariableDependencies(
    instance: fmi3Instance,
    dependent: fmi3ValueReference,
    _element_indices_of_dependent: *mut usize,
    _independents: *mut fmi3ValueReference,
    _element_indices_of_independents: *mut usize,
    _dependency_kinds: *mut fmi3DependencyKind,
    _n_dependencies: usize,
) -> fmi3Status {
    const RULE: Rule = common("fmi3GetVariableDependencies", machine::ANY_BUT_FATAL);
    unsafe {
        functions::refuse(
            instance,
            &RULE,
            format_args!("dependent={dependent}"),
            "not supported (providesPerElementDependencies=\"false\"; see <ModelStructure>)",
        )
    }
    .into()
}

const DERIVATIVES: &[Mode] = &[
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    StepMode,
    Terminated,
];

#[allow(clippy::too_many_arguments)]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
    instance: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    n_unknowns: usize,
    knowns: *const fmi3ValueReference,
    n_knowns: usize,
    seed: *const fmi3Float64,
    n_seed: usize,
    sensitivity: *mut fmi3Float64,
    n_sensitivity: usize,
) -> fmi3Status {
    const RULE: Rule = common("fmi3GetDirectionalDerivative", DERIVATIVES);
    let call = PartialsCall {
        unknowns,
        n_unknowns,
        knowns,
        n_knowns,
        seed,
        n_seed,
        sensitivity,
        n_sensitivity,
    };
    let flag = "providesDirectionalDerivatives";
    unsafe { functions::partial_derivatives(instance, &RULE, flag, Product::Directional, call) }
        .into()
}

#[allow(clippy::too_many_arguments)]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetAdjointDerivative(
    instance: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    n_unknowns: usize,
    knowns: *const fmi3ValueReference,
    n_knowns: usize,
    seed: *const fmi3Float64,
    n_seed: usize,
    sensitivity: *mut fmi3Float64,
    n_sensitivity: usize,
) -> fmi3Status {
    const RULE: Rule = common("fmi3GetAdjointDerivative", DERIVATIVES);
    let call = PartialsCall {
        unknowns,
        n_unknowns,
        knowns,
        n_knowns,
        seed,
        n_seed,
        sensitivity,
        n_sensitivity,
    };
    let flag = "providesAdjointDerivatives";
    unsafe { functions::partial_derivatives(instance, &RULE, flag, Product::Adjoint, call) }.into()
}

/// The refusal of the Configuration and Reconfiguration Mode functions.
const NO_CONFIGURATION: &str =
    "this FMU has no structural parameters, so no Configuration or Reconfiguration Mode";

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterConfigurationMode(instance: fmi3Instance) -> fmi3Status {
    const RULE: Rule = common(
        "fmi3EnterConfigurationMode",
        &[Instantiated, EventMode, StepMode],
    );
    unsafe { functions::refuse(instance, &RULE, format_args!(""), NO_CONFIGURATION) }.into()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3ExitConfigurationMode(instance: fmi3Instance) -> fmi3Status {
    const RULE: Rule = common(
        "fmi3ExitConfigurationMode",
        &[ConfigurationMode, ReconfigurationMode],
    );
    unsafe { functions::refuse(instance, &RULE, format_args!(""), NO_CONFIGURATION) }.into()
}

// ---------------------------------------------------------------------------------------
// FMU state.

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetFMUState(
    instance: fmi3Instance,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    const RULE: Rule = common("fmi3GetFMUState", machine::SETTABLE_FMU_STATE);
    unsafe { functions::get_fmu_state(instance, &RULE, state) }.into()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetFMUState(
    instance: fmi3Instance,
    state: fmi3FMUState,
) -> fmi3Status {
    const RULE: Rule = common("fmi3SetFMUState", machine::SETTABLE_FMU_STATE);
    unsafe { functions::set_fmu_state(instance, &RULE, state) }.into()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3FreeFMUState(
    instance: fmi3Instance,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    const RULE: Rule = common("fmi3FreeFMUState", machine::SETTABLE_FMU_STATE);
    unsafe { functions::free_fmu_state(instance, &RULE, state) }.into()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
    instance: fmi3Instance,
    state: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    const RULE: Rule = common("fmi3SerializedFMUStateSize", machine::SETTABLE_FMU_STATE);
    unsafe { functions::serialized_fmu_state_size(instance, &RULE, state, size) }.into()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SerializeFMUState(
    instance: fmi3Instance,
    state: fmi3FMUState,
    serialized_state: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    const RULE: Rule = common("fmi3SerializeFMUState", machine::SETTABLE_FMU_STATE);
    unsafe { functions::serialize_fmu_state(instance, &RULE, state, serialized_state, size) }.into()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3DeserializeFMUState(
    instance: fmi3Instance,
    serialized_state: *const fmi3Byte,
    size: usize,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    const RULE: Rule = common("fmi3DeserializeFMUState", machine::SETTABLE_FMU_STATE);
    unsafe { functions::deserialize_fmu_state(instance, &RULE, serialized_state, size, state) }
        .into()
}

// ---------------------------------------------------------------------------------------
// Event Mode (Model Exchange).

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(instance: fmi3Instance) -> fmi3Status {
    const RULE: Rule = common("fmi3EvaluateDiscreteStates", &[EventMode]);
    // providesEvaluateDiscreteStates="false": the standard says the call is ignored.
    unsafe { call(instance, &RULE, format_args!(""), |_| Ok(Status::OK)) }
}

/// Writes `value` through `p` unless `p` is NULL (the Reference FMUs' convention).
unsafe fn write_if<T>(p: *mut T, value: T) {
    if !p.is_null() {
        // SAFETY: the importer promises a writable `T` where it passes one.
        unsafe { *p = value };
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
    instance: fmi3Instance,
    discrete_states_need_update: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    nominals_of_continuous_states_changed: *mut fmi3Boolean,
    values_of_continuous_states_changed: *mut fmi3Boolean,
    next_event_time_defined: *mut fmi3Boolean,
    next_event_time: *mut fmi3Float64,
) -> fmi3Status {
    const RULE: Rule = common("fmi3UpdateDiscreteStates", &[EventMode]);
    unsafe {
        call(instance, &RULE, format_args!(""), |_| {
            // No discrete states, no time events, no state re-initialization.
            write_if(discrete_states_need_update as *mut u8, 0);
            write_if(terminate_simulation as *mut u8, 0);
            write_if(nominals_of_continuous_states_changed as *mut u8, 0);
            write_if(values_of_continuous_states_changed as *mut u8, 0);
            write_if(next_event_time_defined as *mut u8, 0);
            write_if(next_event_time, 0.0);
            Ok(Status::OK)
        })
    }
}

// ---------------------------------------------------------------------------------------
// Model Exchange.

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(instance: fmi3Instance) -> fmi3Status {
    const RULE: Rule = me("fmi3EnterContinuousTimeMode", &[EventMode]);
    unsafe {
        call(instance, &RULE, format_args!(""), |inst| {
            inst.mode = ContinuousTimeMode;
            Ok(Status::OK)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
    instance: fmi3Instance,
    no_set_fmu_state_prior: fmi3Boolean,
    enter_event_mode: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
) -> fmi3Status {
    const RULE: Rule = me("fmi3CompletedIntegratorStep", &[ContinuousTimeMode]);
    unsafe {
        call(
            instance,
            &RULE,
            format_args!("noSetFMUStatePriorToCurrentPoint={no_set_fmu_state_prior}"),
            |inst| {
                let enter = out_ref(enter_event_mode as *mut u8, "enterEventMode")?;
                let terminate = out_ref(terminate_simulation as *mut u8, "terminateSimulation")?;
                completed_integrator_step(inst)?;
                // The importer may go back to the step before this one.
                inst.time_floor = inst.last_step_time;
                inst.last_step_time = inst.time;
                *enter = 0;
                *terminate = 0;
                Ok(Status::OK)
            },
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetTime(instance: fmi3Instance, time: fmi3Float64) -> fmi3Status {
    const RULE: Rule = me("fmi3SetTime", &[ContinuousTimeMode]);
    unsafe {
        call(instance, &RULE, format_args!("time={time}"), |inst| {
            let floor = inst.time_floor;
            set_time(inst, time, floor)?;
            Ok(Status::OK)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetContinuousStates(
    instance: fmi3Instance,
    continuous_states: *const fmi3Float64,
    n_continuous_states: usize,
) -> fmi3Status {
    const RULE: Rule = me("fmi3SetContinuousStates", &[ContinuousTimeMode]);
    let (names, n) = (
        ("nContinuousStates", "continuousStates"),
        n_continuous_states,
    );
    unsafe { functions::set_state_vector(instance, &RULE, names, continuous_states, n) }.into()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
    instance: fmi3Instance,
    derivatives: *mut fmi3Float64,
    n_continuous_states: usize,
) -> fmi3Status {
    const RULE: Rule = me("fmi3GetContinuousStateDerivatives", machine::ME_QUERIES);
    let (names, n) = (("nContinuousStates", "derivatives"), n_continuous_states);
    unsafe { functions::get_state_vector(instance, &RULE, Derivatives, names, derivatives, n) }
        .into()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetEventIndicators(
    instance: fmi3Instance,
    _event_indicators: *mut fmi3Float64,
    n_event_indicators: usize,
) -> fmi3Status {
    const RULE: Rule = me("fmi3GetEventIndicators", machine::ME_QUERIES);
    let n = n_event_indicators;
    unsafe {
        call(
            instance,
            &RULE,
            format_args!("nEventIndicators={n}"),
            |_| {
                if n != 0 {
                    return Err(format!(
                        "nEventIndicators = {n}, but this model has no event indicators (no <EventIndicator>)"
                    ));
                }
                Ok(Status::OK)
            },
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetContinuousStates(
    instance: fmi3Instance,
    continuous_states: *mut fmi3Float64,
    n_continuous_states: usize,
) -> fmi3Status {
    const RULE: Rule = me("fmi3GetContinuousStates", machine::ME_QUERIES);
    let (names, n) = (
        ("nContinuousStates", "continuousStates"),
        n_continuous_states,
    );
    unsafe { functions::get_state_vector(instance, &RULE, States, names, continuous_states, n) }
        .into()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
    instance: fmi3Instance,
    nominals: *mut fmi3Float64,
    n_continuous_states: usize,
) -> fmi3Status {
    const RULE: Rule = me("fmi3GetNominalsOfContinuousStates", machine::ME_QUERIES);
    let (names, n) = (("nContinuousStates", "nominals"), n_continuous_states);
    unsafe { functions::get_state_vector(instance, &RULE, Nominals, names, nominals, n) }.into()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
    instance: fmi3Instance,
    n_event_indicators: *mut usize,
) -> fmi3Status {
    const RULE: Rule = me("fmi3GetNumberOfEventIndicators", &[Instantiated, EventMode]);
    unsafe {
        call(instance, &RULE, format_args!(""), |_| {
            *out_ref(n_event_indicators, "nEventIndicators")? = 0;
            Ok(Status::OK)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
    instance: fmi3Instance,
    n_continuous_states: *mut usize,
) -> fmi3Status {
    const RULE: Rule = me(
        "fmi3GetNumberOfContinuousStates",
        &[Instantiated, EventMode],
    );
    unsafe {
        call(instance, &RULE, format_args!(""), |inst| {
            *out_ref(n_continuous_states, "nContinuousStates")? = inst.nx();
            Ok(Status::OK)
        })
    }
}

// ---------------------------------------------------------------------------------------
// Co-Simulation.

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterStepMode(instance: fmi3Instance) -> fmi3Status {
    const RULE: Rule = Rule {
        hint: ": Co-Simulation instances of this FMU never enter Event Mode (hasEventMode=\"false\")",
        ..cs("fmi3EnterStepMode", &[EventMode])
    };
    unsafe { call(instance, &RULE, format_args!(""), |_| Ok(Status::OK)) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetOutputDerivatives(
    instance: fmi3Instance,
    _vr: *const fmi3ValueReference,
    nvr: usize,
    _orders: *const fmi3Int32,
    _values: *mut fmi3Float64,
    _n_values: usize,
) -> fmi3Status {
    const RULE: Rule = cs(
        "fmi3GetOutputDerivatives",
        &[StepMode, IntermediateUpdateMode, Terminated],
    );
    unsafe {
        functions::refuse(
            instance,
            &RULE,
            format_args!("nValueReferences={nvr}"),
            "not supported (maxOutputDerivativeOrder=\"0\")",
        )
    }
    .into()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3DoStep(
    instance: fmi3Instance,
    current_communication_point: fmi3Float64,
    communication_step_size: fmi3Float64,
    no_set_fmu_state_prior: fmi3Boolean,
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut fmi3Float64,
) -> fmi3Status {
    const RULE: Rule = cs("fmi3DoStep", &[StepMode]);
    let (t, h) = (current_communication_point, communication_step_size);
    unsafe {
        call(
            instance,
            &RULE,
            format_args!(
                "currentCommunicationPoint={t}, communicationStepSize={h}, noSetFMUStatePriorToCurrentPoint={no_set_fmu_state_prior}"
            ),
            |inst| {
                let event = out_ref(event_handling_needed as *mut u8, "eventHandlingNeeded")?;
                let terminate = out_ref(terminate_simulation as *mut u8, "terminateSimulation")?;
                let early = out_ref(early_return as *mut u8, "earlyReturn")?;
                let last = out_ref(last_successful_time, "lastSuccessfulTime")?;
                let result = do_step(inst, t, h);
                *last = inst.time;
                let status = result?;
                *event = 0;
                *terminate = 0;
                *early = 0;
                Ok(status)
            },
        )
    }
}

// ---------------------------------------------------------------------------------------
// Scheduled Execution: not supported.

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3ActivateModelPartition(
    instance: fmi3Instance,
    clock_reference: fmi3ValueReference,
    activation_time: fmi3Float64,
) -> fmi3Status {
    const RULE: Rule = Rule {
        model_exchange: false,
        co_simulation: false,
        ..common("fmi3ActivateModelPartition", &[])
    };
    unsafe {
        functions::refuse(
            instance,
            &RULE,
            format_args!("clockReference={clock_reference}, activationTime={activation_time}"),
            "Scheduled Execution is not supported",
        )
    }
    .into()
}
