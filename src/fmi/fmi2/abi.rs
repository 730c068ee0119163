//! The FMI 2.0 C functions, Model Exchange and Co-Simulation (44 with `fmi2Instantiate`,
//! which [`crate::export_fmi2!`] emits with the library's model registry). Each function is
//! spelled once: its symbol, and beside it its [`Rule`](crate::fmi::instance::Rule)
//! (interfaces and the modes of the standard's calling-sequence tables it is legal in). A
//! function whose work is the same in FMI 3.0 calls the one definition in
//! [`crate::fmi::functions`].
//!
//! Every body runs inside [`call`]: null component check, `catch_unwind` (a panic becomes
//! `fmi2Fatal` and the instance goes to `fatal`), the interface and call-sequence check,
//! optional `logCalls` logging, and the standard's rule that after `fmi2Error` the instance
//! is in the `error` state (recoverable with fmi2SetFMUstate or fmi2Reset).
//!
//! Safety (for every `unsafe fn` here): the arguments must satisfy the FMI 2.0 C API contract:
//! a component is NULL or a pointer returned by `fmi2Instantiate` and not yet freed, used by
//! one thread at a time; arrays hold at least the given number of elements; strings are
//! NUL-terminated; an FMU state is NULL or one made by this library.
#![allow(clippy::missing_safety_doc, non_snake_case, non_upper_case_globals)]

use std::ffi::{CStr, c_char};
use std::fmt;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::PathBuf;

use super::machine::{self, Mode, Mode::*, settable};
use super::types::*;
use crate::fmi::calls::{
    apply_experiment, check_experiment, completed_integrator_step, do_step, set_time,
};
use crate::fmi::entry::{self, VrList, c_str, out_ref, set_checked, slice, slice_mut};
use crate::fmi::functions::{self, PartialsCall, Product, StateVector::*};
use crate::fmi::instance::{self, Instance, VarInfo, common, cs, me};
use crate::fmi::log::{self, Environment, LogSink};
use crate::fmi::model::*;
use crate::fmi::status::Status;

/// An FMI 2.0 instance.
pub type Fmi2Instance = Instance<Mode>;

/// Where an FMI 2.0 function may be called.
type Rule = instance::Rule<Mode>;

unsafe fn call(
    c: fmi2Component,
    rule: &Rule,
    args: fmt::Arguments<'_>,
    body: impl FnOnce(&mut Fmi2Instance) -> Result<Status, String>,
) -> Status {
    unsafe { entry::call::<Mode>(c, rule, args, body) }
}

// ---------------------------------------------------------------------------------------
// Functions without an instance.

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// Parse `fmuResourceLocation`: a `file:` URI with one, three or four slashes (or
/// `//localhost/`), percent-encoded, into a local path.
pub fn parse_resource_location(uri: &str) -> Result<PathBuf, String> {
    let rest = match uri.get(..5) {
        Some(scheme) if scheme.eq_ignore_ascii_case("file:") => &uri[5..],
        _ => return Err(format!("resource location \"{uri}\" is not a file: URI")),
    };
    let path = if let Some(after) = rest.strip_prefix("//") {
        // An authority: empty (file:///x, file:////x) or localhost.
        let (host, path) = match after.find('/') {
            Some(i) => after.split_at(i),
            None => (after, ""),
        };
        if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
            return Err(format!(
                "resource location \"{uri}\" names a remote host \"{host}\""
            ));
        }
        path
    } else {
        rest
    };
    if !path.starts_with('/') {
        return Err(format!("resource location \"{uri}\" has no absolute path"));
    }
    let decoded = percent_decode(path).ok_or(format!(
        "resource location \"{uri}\" has a bad percent-encoding"
    ))?;
    // "file:////x" leaves "//x": one leading slash is the path's own.
    let mut start = 0;
    while decoded.len() > start + 1 && decoded[start + 1] == b'/' {
        start += 1;
    }
    let bytes = &decoded[start..];
    #[cfg(unix)]
    {
        use std::os::unix::ffi::OsStrExt;
        Ok(PathBuf::from(std::ffi::OsStr::from_bytes(bytes)))
    }
    #[cfg(not(unix))]
    {
        // "/C:/dir" on Windows: the drive letter follows the slash.
        let text = String::from_utf8(bytes.to_vec())
            .map_err(|_| format!("resource location \"{uri}\" is not UTF-8"))?;
        let text = match text.as_bytes() {
            [b'/', _, b':', ..] => text[1..].to_string(),
            _ => text,
        };
        Ok(PathBuf::from(text))
    }
}

fn percent_decode(text: &str) -> Option<Vec<u8>> {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = text.get(i + 1..i + 3)?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    Some(out)
}

/// The Rust side of fmi2Instantiate: pick the model by GUID, check the arguments, make the
/// instance. Every refusal is logged through `sink`.
#[allow(clippy::too_many_arguments)]
pub fn instantiate_with_sink(
    registry: &[ModelEntry],
    instance_name: Option<&str>,
    fmu_type: fmi2Type,
    guid: Option<&str>,
    resource_location: Option<&str>,
    visible: bool,
    logging_on: bool,
    sink: LogSink,
) -> Option<Box<Fmi2Instance>> {
    let interface = match fmu_type {
        fmi2CoSimulation => Interface::CoSimulation,
        fmi2ModelExchange => Interface::ModelExchange,
        other => {
            sink(
                Status::Error,
                log::CATEGORY_ERROR,
                &format!("fmi2Instantiate: unknown fmuType {other}"),
            );
            return None;
        }
    };
    // A resource location that cannot be read leaves the models that need resources
    // unable to load; the refusal then says so.
    let resources = resource_location.map(parse_resource_location);
    entry::instantiate(
        "fmi2Instantiate",
        registry,
        interface,
        instance_name,
        guid,
        resources,
        visible,
        logging_on,
        sink,
    )
}

/// A sink calling the importer's variadic C logger with a fixed `"%s"` format, so that no
/// message text is ever interpreted as a format string.
pub fn c_sink(
    logger: fmi2CallbackLogger,
    env: fmi2ComponentEnvironment,
    instance_name: &CStr,
) -> LogSink {
    let name = instance_name.to_owned();
    let env = Environment(env);
    Box::new(move |status, category, message| {
        let category = log::to_cstring(category);
        let message = log::to_cstring(message);
        // SAFETY: the importer gave us this logger for this environment; every string is a
        // valid NUL-terminated C string that outlives the call.
        unsafe {
            logger(
                env.get(),
                name.as_ptr(),
                status,
                category.as_ptr(),
                c"%s".as_ptr(),
                message.as_ptr(),
            )
        }
    })
}

/// fmi2Instantiate: the C argument handling around [`instantiate_with_sink`].
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate(
    registry: &[ModelEntry],
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    let result = catch_unwind(AssertUnwindSafe(|| {
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        // SAFETY: the importer promises a valid callback struct.
        let functions = unsafe { &*functions };
        let Some(logger) = functions.logger else {
            return std::ptr::null_mut();
        };
        // SAFETY: NUL-terminated strings or NULL, as the standard requires.
        let read = |p: fmi2String| (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) });
        let name_c = read(instance_name);
        let sink = c_sink(
            logger,
            functions.componentEnvironment,
            name_c.unwrap_or(c""),
        );
        let text = |s: Option<&CStr>| s.map(|s| s.to_string_lossy().into_owned());
        let name = text(name_c);
        let guid = text(read(guid));
        let resources = text(read(resource_location));
        match instantiate_with_sink(
            registry,
            name.as_deref(),
            fmu_type,
            guid.as_deref(),
            resources.as_deref(),
            visible != fmi2False,
            logging_on != fmi2False,
            sink,
        ) {
            Some(instance) => Box::into_raw(instance) as fmi2Component,
            None => std::ptr::null_mut(),
        }
    }));
    result.unwrap_or(std::ptr::null_mut())
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    unsafe { functions::free_instance::<Mode>(c) }
}

// ---------------------------------------------------------------------------------------
// Logging, experiment, state transitions.

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n_categories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    const RULE: Rule = common("fmi2SetDebugLogging", machine::ANY_BUT_FATAL);
    unsafe {
        functions::set_debug_logging(
            c,
            &RULE,
            format_args!("loggingOn={logging_on}, nCategories={n_categories}"),
            logging_on != fmi2False,
            n_categories,
            categories,
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    const RULE: Rule = common("fmi2SetupExperiment", &[Instantiated]);
    unsafe {
        call(
            c,
            &RULE,
            format_args!(
                "toleranceDefined={tolerance_defined}, tolerance={tolerance}, startTime={start_time}, stopTimeDefined={stop_time_defined}, stopTime={stop_time}"
            ),
            |inst| {
                let tolerance = (tolerance_defined != fmi2False).then_some(tolerance);
                let stop = (stop_time_defined != fmi2False).then_some(stop_time);
                check_experiment(tolerance, start_time, stop)?;
                apply_experiment(inst, tolerance, start_time, stop);
                Ok(Status::OK)
            },
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    const RULE: Rule = common("fmi2EnterInitializationMode", &[Instantiated]);
    unsafe {
        call(c, &RULE, format_args!(""), |inst| {
            inst.mode = InitializationMode;
            Ok(Status::OK)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    const RULE: Rule = common("fmi2ExitInitializationMode", &[InitializationMode]);
    unsafe { functions::exit_initialization(c, &RULE, StepComplete, EventMode) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    const RULE: Rule = common(
        "fmi2Terminate",
        &[StepComplete, StepFailed, EventMode, ContinuousTimeMode],
    );
    unsafe {
        call(c, &RULE, format_args!(""), |inst| {
            inst.mode = Terminated;
            Ok(Status::OK)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    const RULE: Rule = common("fmi2Reset", machine::SETTABLE_FMU_STATE);
    unsafe { functions::reset(c, &RULE) }
}

// ---------------------------------------------------------------------------------------
// Getting and setting variables.

#[allow(clippy::too_many_arguments)]
unsafe fn get_values<T>(
    c: fmi2Component,
    rule: &Rule,
    ty: VarType,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    get: impl Fn(&mut Fmi2Instance, u32) -> Result<T, String>,
) -> Status {
    unsafe {
        call(
            c,
            rule,
            format_args!("nvr={nvr}, vr=[{}]", VrList(vr, nvr)),
            |inst| {
                let vrs = slice(vr, nvr, "vr")?;
                let values = slice_mut(value, nvr, "value")?;
                for (&r, out) in vrs.iter().zip(values.iter_mut()) {
                    inst.var(ty, r)?;
                    *out = get(inst, r).map_err(|e| format!("vr {r}: {e}"))?;
                }
                Ok(Status::OK)
            },
        )
    }
}

/// Check every value (existence, type, settability now, finiteness and bounds) before setting
/// any, then set them in order (a continuous state in Continuous-Time Mode into the state
/// vector).
#[allow(clippy::too_many_arguments)]
unsafe fn set_values<T: Copy + fmt::Debug>(
    c: fmi2Component,
    rule: &Rule,
    ty: VarType,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const T,
    check: impl Fn(&VarInfo, T) -> Result<(), String>,
    to_real: impl Fn(T) -> f64 + Copy,
    set: impl Fn(&mut dyn Model, u32, T) -> Result<(), String> + Copy,
) -> Status {
    unsafe {
        call(
            c,
            rule,
            format_args!("nvr={nvr}, vr=[{}]", VrList(vr, nvr)),
            |inst| {
                let vrs = slice(vr, nvr, "vr")?;
                let values = slice(value, nvr, "value")?;
                for (&r, &v) in vrs.iter().zip(values) {
                    let info = inst.var(ty, r)?;
                    if !settable(info, inst.mode) {
                        return Err(info.not_settable(inst.mode));
                    }
                    check(info, v)?;
                }
                let initialized = matches!(inst.mode, EventMode | ContinuousTimeMode);
                for (&r, &v) in vrs.iter().zip(values) {
                    let state = inst.var(ty, r)?.state;
                    set_checked(inst, state, initialized, r, r, v, to_real, set)?;
                }
                Ok(Status::OK)
            },
        )
    }
}

const GET_REAL: Rule = common("fmi2GetReal", machine::GET_VALUES);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        get_values(c, &GET_REAL, VarType::Real, vr, nvr, value, |inst, r| {
            inst.model.get_real(r)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    const RULE: Rule = common("fmi2GetInteger", machine::GET_VALUES);
    unsafe {
        get_values(c, &RULE, VarType::Integer, vr, nvr, value, |inst, r| {
            inst.model.get_integer(r)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    const RULE: Rule = common("fmi2GetBoolean", machine::GET_VALUES);
    unsafe {
        get_values(c, &RULE, VarType::Boolean, vr, nvr, value, |inst, r| {
            inst.model
                .get_boolean(r)
                .map(|b| if b { fmi2True } else { fmi2False })
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    const RULE: Rule = common("fmi2GetString", machine::GET_VALUES);
    unsafe {
        call(c, &RULE, format_args!("nvr={nvr}"), |inst| {
            let vrs = slice(vr, nvr, "vr")?;
            let values = slice_mut(value, nvr, "value")?;
            // The strings stay valid until the next fmi2GetString on this instance.
            let mut strings = Vec::with_capacity(nvr);
            for &r in vrs {
                inst.var(VarType::String, r)?;
                let s = inst
                    .model
                    .get_string(r)
                    .map_err(|e| format!("vr {r}: {e}"))?;
                strings.push(log::to_cstring(&s));
            }
            for (out, s) in values.iter_mut().zip(&strings) {
                *out = s.as_ptr();
            }
            inst.string_buffer = strings;
            Ok(Status::OK)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    const RULE: Rule = common("fmi2SetReal", machine::SET_REAL);
    unsafe {
        set_values(
            c,
            &RULE,
            VarType::Real,
            vr,
            nvr,
            value,
            |info, v| info.check_real(v),
            |v| v,
            |model, r, v| model.set_real(r, v),
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    const RULE: Rule = common("fmi2SetInteger", machine::SET_OTHER);
    unsafe {
        set_values(
            c,
            &RULE,
            VarType::Integer,
            vr,
            nvr,
            value,
            |info, v| info.check_bounds(v as f64),
            |v| v as f64,
            |model, r, v| model.set_integer(r, v),
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    const RULE: Rule = common("fmi2SetBoolean", machine::SET_OTHER);
    unsafe {
        set_values(
            c,
            &RULE,
            VarType::Boolean,
            vr,
            nvr,
            value,
            |_, _| Ok(()),
            |v| v as f64,
            |model, r, v| model.set_boolean(r, v != fmi2False),
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    const RULE: Rule = common("fmi2SetString", machine::SET_OTHER);
    unsafe {
        set_values(
            c,
            &RULE,
            VarType::String,
            vr,
            nvr,
            value,
            |info, p| {
                c_str(p, &format!("value for \"{}\" (vr {})", info.name, info.vr)).map(|_| ())
            },
            |_| f64::NAN,
            |model, r, p| model.set_string(r, c_str(p, "value")?),
        )
    }
}

// ---------------------------------------------------------------------------------------
// FMU state.

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    const RULE: Rule = common("fmi2GetFMUstate", machine::SETTABLE_FMU_STATE);
    unsafe { functions::get_fmu_state(c, &RULE, state) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    const RULE: Rule = common("fmi2SetFMUstate", machine::SETTABLE_FMU_STATE);
    unsafe { functions::set_fmu_state(c, &RULE, state) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    const RULE: Rule = common("fmi2FreeFMUstate", machine::SETTABLE_FMU_STATE);
    unsafe { functions::free_fmu_state(c, &RULE, state) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    const RULE: Rule = common("fmi2SerializedFMUstateSize", machine::SETTABLE_FMU_STATE);
    unsafe { functions::serialized_fmu_state_size(c, &RULE, state, size) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    state: fmi2FMUstate,
    serialized_state: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    const RULE: Rule = common("fmi2SerializeFMUstate", machine::SETTABLE_FMU_STATE);
    unsafe { functions::serialize_fmu_state(c, &RULE, state, serialized_state as *mut u8, size) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serialized_state: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    const RULE: Rule = common("fmi2DeSerializeFMUstate", machine::SETTABLE_FMU_STATE);
    unsafe {
        functions::deserialize_fmu_state(c, &RULE, serialized_state as *const u8, size, state)
    }
}

// ---------------------------------------------------------------------------------------
// Partial derivatives.

#[allow(clippy::too_many_arguments)]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    unknown: *const fmi2ValueReference,
    n_unknown: usize,
    known: *const fmi2ValueReference,
    n_known: usize,
    dv_known: *const fmi2Real,
    dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    const RULE: Rule = common("fmi2GetDirectionalDerivative", machine::GET_VALUES);
    let call = PartialsCall {
        unknowns: unknown,
        n_unknowns: n_unknown,
        knowns: known,
        n_knowns: n_known,
        seed: dv_known,
        n_seed: n_known,
        sensitivity: dv_unknown,
        n_sensitivity: n_unknown,
    };
    let flag = "providesDirectionalDerivative";
    unsafe { functions::partial_derivatives(c, &RULE, flag, Product::Directional, call) }
}

// ---------------------------------------------------------------------------------------
// Capabilities this FMU does not have (see CS_CAPABILITIES and ME_CAPABILITIES).

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    const RULE: Rule = cs(
        "fmi2SetRealInputDerivatives",
        &[Instantiated, InitializationMode, StepComplete],
    );
    unsafe {
        functions::refuse(
            c,
            &RULE,
            format_args!(""),
            "not supported (canInterpolateInputs=\"false\")",
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    const RULE: Rule = cs(
        "fmi2GetRealOutputDerivatives",
        &[StepComplete, StepFailed, StepCanceled, Terminated, Error],
    );
    unsafe {
        functions::refuse(
            c,
            &RULE,
            format_args!(""),
            "not supported (maxOutputDerivativeOrder=\"0\")",
        )
    }
}

// ---------------------------------------------------------------------------------------
// Co-Simulation: stepping and status.

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    current_communication_point: fmi2Real,
    communication_step_size: fmi2Real,
    no_set_fmu_state_prior: fmi2Boolean,
) -> fmi2Status {
    const RULE: Rule = cs("fmi2DoStep", &[StepComplete]);
    let (t, h) = (current_communication_point, communication_step_size);
    unsafe {
        call(
            c,
            &RULE,
            format_args!(
                "currentCommunicationPoint={t}, communicationStepSize={h}, noSetFMUStatePriorToCurrentPoint={no_set_fmu_state_prior}"
            ),
            |inst| do_step(inst, t, h),
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    const RULE: Rule = Rule {
        hint: ": fmi2DoStep is synchronous, no step is ever in progress to cancel",
        ..cs("fmi2CancelStep", &[StepInProgress])
    };
    unsafe {
        functions::refuse(
            c,
            &RULE,
            format_args!(""),
            "fmi2DoStep is synchronous, no step is ever in progress to cancel",
        )
    }
}

/// The fmi2GetXXXStatus functions: stepComplete, stepInProgress, stepFailed, terminated
/// (the table's stepCanceled cell is blank).
const STATUS: &[Mode] = &[StepComplete, StepInProgress, StepFailed, Terminated];

/// The status kinds that exist only for asynchronous steps: the standard answers fmi2Discard.
fn async_status(inst: &Fmi2Instance, func: &str, kind: fmi2StatusKind) -> Status {
    let name = if kind == fmi2DoStepStatus {
        "fmi2DoStepStatus"
    } else {
        "fmi2PendingStatus"
    };
    inst.logger.log(
        Status::Discard,
        log::CATEGORY_WARNING,
        &format!("{func}: {name} is only available after fmi2DoStep returned fmi2Pending, which this FMU never does"),
    );
    Status::Discard
}

fn kind_error(func: &str, kind: fmi2StatusKind) -> String {
    let name = match kind {
        fmi2DoStepStatus => "fmi2DoStepStatus",
        fmi2PendingStatus => "fmi2PendingStatus",
        fmi2LastSuccessfulTime => "fmi2LastSuccessfulTime",
        fmi2Terminated => "fmi2Terminated",
        _ => return format!("unknown fmi2StatusKind {kind}"),
    };
    format!("{name} is not a status kind of {func}")
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    const RULE: Rule = cs("fmi2GetStatus", STATUS);
    unsafe {
        call(c, &RULE, format_args!("s={kind}"), |inst| {
            out_ref(value, "value")?;
            match kind {
                fmi2DoStepStatus => Ok(async_status(inst, "fmi2GetStatus", kind)),
                _ => Err(kind_error("fmi2GetStatus", kind)),
            }
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    const RULE: Rule = cs("fmi2GetRealStatus", STATUS);
    unsafe {
        call(c, &RULE, format_args!("s={kind}"), |inst| {
            let out = out_ref(value, "value")?;
            match kind {
                fmi2LastSuccessfulTime => {
                    *out = inst.time;
                    Ok(Status::OK)
                }
                _ => Err(kind_error("fmi2GetRealStatus", kind)),
            }
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    const RULE: Rule = cs("fmi2GetIntegerStatus", STATUS);
    unsafe {
        call(c, &RULE, format_args!("s={kind}"), |_| {
            out_ref(value, "value")?;
            Err(kind_error("fmi2GetIntegerStatus", kind))
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    const RULE: Rule = cs("fmi2GetBooleanStatus", STATUS);
    unsafe {
        call(c, &RULE, format_args!("s={kind}"), |_| {
            let out = out_ref(value, "value")?;
            match kind {
                // The slave never asks to end the simulation.
                fmi2Terminated => {
                    *out = fmi2False;
                    Ok(Status::OK)
                }
                _ => Err(kind_error("fmi2GetBooleanStatus", kind)),
            }
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    const RULE: Rule = cs("fmi2GetStringStatus", STATUS);
    unsafe {
        call(c, &RULE, format_args!("s={kind}"), |inst| {
            out_ref(value, "value")?;
            match kind {
                fmi2PendingStatus => Ok(async_status(inst, "fmi2GetStringStatus", kind)),
                _ => Err(kind_error("fmi2GetStringStatus", kind)),
            }
        })
    }
}

// ---------------------------------------------------------------------------------------
// Model Exchange.

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
    const RULE: Rule = me("fmi2EnterEventMode", &[EventMode, ContinuousTimeMode]);
    unsafe {
        call(c, &RULE, format_args!(""), |inst| {
            inst.mode = EventMode;
            inst.time_floor = inst.time;
            Ok(Status::OK)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2NewDiscreteStates(
    c: fmi2Component,
    event_info: *mut fmi2EventInfo,
) -> fmi2Status {
    const RULE: Rule = me("fmi2NewDiscreteStates", &[EventMode]);
    unsafe {
        call(c, &RULE, format_args!(""), |_| {
            // No discrete states, no time events, no state re-initialization.
            *out_ref(event_info, "fmi2eventInfo")? = fmi2EventInfo::default();
            Ok(Status::OK)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
    const RULE: Rule = me("fmi2EnterContinuousTimeMode", &[EventMode]);
    unsafe {
        call(c, &RULE, format_args!(""), |inst| {
            inst.mode = ContinuousTimeMode;
            Ok(Status::OK)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
    c: fmi2Component,
    no_set_fmu_state_prior: fmi2Boolean,
    enter_event_mode: *mut fmi2Boolean,
    terminate_simulation: *mut fmi2Boolean,
) -> fmi2Status {
    const RULE: Rule = me("fmi2CompletedIntegratorStep", &[ContinuousTimeMode]);
    unsafe {
        call(
            c,
            &RULE,
            format_args!("noSetFMUStatePriorToCurrentPoint={no_set_fmu_state_prior}"),
            |inst| {
                let enter = out_ref(enter_event_mode, "enterEventMode")?;
                let terminate = out_ref(terminate_simulation, "terminateSimulation")?;
                completed_integrator_step(inst)?;
                inst.time_floor = inst.time;
                *enter = fmi2False;
                *terminate = fmi2False;
                Ok(Status::OK)
            },
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, time: fmi2Real) -> fmi2Status {
    const RULE: Rule = me("fmi2SetTime", &[EventMode, ContinuousTimeMode]);
    unsafe {
        call(c, &RULE, format_args!("time={time}"), |inst| {
            if inst.mode == EventMode {
                return Err(
                    "in Event Mode only a pure discrete-time FMU may set the time of its next event (condition 8); this FMU has continuous-time behaviour".into(),
                );
            }
            let floor = inst.time_floor;
            set_time(inst, time, floor)?;
            Ok(Status::OK)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetContinuousStates(
    c: fmi2Component,
    x: *const fmi2Real,
    nx: usize,
) -> fmi2Status {
    const RULE: Rule = me("fmi2SetContinuousStates", &[ContinuousTimeMode]);
    unsafe { functions::set_state_vector(c, &RULE, ("nx", "x"), x, nx) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDerivatives(
    c: fmi2Component,
    derivatives: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    const RULE: Rule = me("fmi2GetDerivatives", machine::ME_QUERIES);
    let names = ("nx", "derivatives");
    unsafe { functions::get_state_vector(c, &RULE, Derivatives, names, derivatives, nx) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetEventIndicators(
    c: fmi2Component,
    _event_indicators: *mut fmi2Real,
    ni: usize,
) -> fmi2Status {
    const RULE: Rule = me("fmi2GetEventIndicators", machine::ME_QUERIES);
    unsafe {
        call(c, &RULE, format_args!("ni={ni}"), |_| {
            if ni != 0 {
                return Err(format!(
                    "ni = {ni}, but this model has no event indicators (numberOfEventIndicators=\"0\")"
                ));
            }
            Ok(Status::OK)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetContinuousStates(
    c: fmi2Component,
    x: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    const RULE: Rule = me("fmi2GetContinuousStates", machine::ME_QUERIES);
    unsafe { functions::get_state_vector(c, &RULE, States, ("nx", "x"), x, nx) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
    c: fmi2Component,
    x_nominal: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    const RULE: Rule = me(
        "fmi2GetNominalsOfContinuousStates",
        &[
            Instantiated,
            InitializationMode,
            EventMode,
            ContinuousTimeMode,
            Terminated,
            Error,
        ],
    );
    let names = ("nx", "x_nominal");
    unsafe { functions::get_state_vector(c, &RULE, Nominals, names, x_nominal, nx) }
}
