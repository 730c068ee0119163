//! The generic bodies of the 34 FMI 2.0 Co-Simulation functions. [`crate::export_fmi2!`]
//! emits the `#[no_mangle]` C symbols, each forwarding here with the library's registry.
//!
//! Every body runs inside [`call`]: null component check, `catch_unwind` (a panic becomes
//! `fmi2Fatal` and the instance goes to `fatal`), the call-sequence check against the state
//! mask of the function, optional `logCalls` logging, and the standard's rule that after
//! `fmi2Error` the instance is in the `error` state (recoverable with fmi2SetFMUstate or
//! fmi2Reset).
//!
//! Safety (for every `unsafe fn` here): the arguments must satisfy the FMI 2.0 C API contract:
//! a component is NULL or a pointer returned by [`instantiate`] and not yet freed, used by one
//! thread at a time; arrays hold at least the given number of elements; strings are
//! NUL-terminated; an FMU state is NULL or one made by this instance's library.
#![allow(clippy::missing_safety_doc)]
#![allow(non_camel_case_types, non_upper_case_globals)]

use std::ffi::{CStr, c_char, c_int, c_uint, c_void};
use std::fmt;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::PathBuf;

use super::instance::{Instance, State, States};
use super::log::{self, LogSink, Logger, ModelLog};
use super::model::*;

pub type fmi2Component = *mut c_void;
pub type fmi2ComponentEnvironment = *mut c_void;
pub type fmi2FMUstate = *mut c_void;
pub type fmi2ValueReference = c_uint;
pub type fmi2Real = f64;
pub type fmi2Integer = c_int;
pub type fmi2Boolean = c_int;
pub type fmi2String = *const c_char;
pub type fmi2Byte = c_char;
/// `fmi2Type`, taken as a plain int: an out-of-range value must not be undefined behaviour.
pub type fmi2Type = c_int;
/// `fmi2StatusKind`, taken as a plain int for the same reason.
pub type fmi2StatusKind = c_int;

pub const fmi2True: fmi2Boolean = 1;
pub const fmi2False: fmi2Boolean = 0;
pub const fmi2ModelExchange: fmi2Type = 0;
pub const fmi2CoSimulation: fmi2Type = 1;
pub const fmi2DoStepStatus: fmi2StatusKind = 0;
pub const fmi2PendingStatus: fmi2StatusKind = 1;
pub const fmi2LastSuccessfulTime: fmi2StatusKind = 2;
pub const fmi2Terminated: fmi2StatusKind = 3;

/// `fmi2Status`; ordered by severity so that `max` gives the worst.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Status {
    OK = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
    Pending = 5,
}

pub type fmi2Status = Status;

pub type fmi2CallbackLogger = unsafe extern "C" fn(
    fmi2ComponentEnvironment,
    fmi2String,
    fmi2Status,
    fmi2String,
    fmi2String,
    ...
);

#[repr(C)]
#[allow(non_snake_case)]
pub struct fmi2CallbackFunctions {
    pub logger: Option<fmi2CallbackLogger>,
    pub allocateMemory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    pub freeMemory: Option<unsafe extern "C" fn(*mut c_void)>,
    pub stepFinished: Option<unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2Status)>,
    pub componentEnvironment: fmi2ComponentEnvironment,
}

/// An FMU state behind an `fmi2FMUstate` pointer: the framed bytes of [`super::state`].
pub struct FmuState {
    pub bytes: Vec<u8>,
}

// ---------------------------------------------------------------------------------------
// State masks (FMI 2.0 CS calling-sequence table).

use State::*;

const ANY_BUT_FATAL: States = States::of(&[
    Instantiated,
    InitializationMode,
    StepComplete,
    StepInProgress,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
]);
const FREE_RESET_STATE: States = States::of(&[
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
]);
const GET_VALUES: States = States::of(&[
    InitializationMode,
    StepComplete,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
]);
const SET_VALUES: States = States::of(&[Instantiated, InitializationMode, StepComplete]);
const TERMINATE: States = States::of(&[StepComplete, StepFailed]);
const OUTPUT_DERIVATIVES: States =
    States::of(&[StepComplete, StepFailed, StepCanceled, Terminated, Error]);
const STATUS: States = States::of(&[
    StepComplete,
    StepInProgress,
    StepFailed,
    StepCanceled,
    Terminated,
]);

/// The state mask of each function with a component (for tests and documentation).
pub const MASKS: &[(&str, States)] = &[
    ("fmi2SetDebugLogging", ANY_BUT_FATAL),
    ("fmi2SetupExperiment", States::of(&[Instantiated])),
    ("fmi2EnterInitializationMode", States::of(&[Instantiated])),
    (
        "fmi2ExitInitializationMode",
        States::of(&[InitializationMode]),
    ),
    ("fmi2Terminate", TERMINATE),
    ("fmi2Reset", FREE_RESET_STATE),
    ("fmi2GetReal", GET_VALUES),
    ("fmi2GetInteger", GET_VALUES),
    ("fmi2GetBoolean", GET_VALUES),
    ("fmi2GetString", GET_VALUES),
    ("fmi2SetReal", SET_VALUES),
    ("fmi2SetInteger", SET_VALUES),
    ("fmi2SetBoolean", SET_VALUES),
    ("fmi2SetString", SET_VALUES),
    ("fmi2GetFMUstate", FREE_RESET_STATE),
    ("fmi2SetFMUstate", FREE_RESET_STATE),
    ("fmi2FreeFMUstate", FREE_RESET_STATE),
    ("fmi2SerializedFMUstateSize", FREE_RESET_STATE),
    ("fmi2SerializeFMUstate", FREE_RESET_STATE),
    ("fmi2DeSerializeFMUstate", FREE_RESET_STATE),
    ("fmi2GetDirectionalDerivative", GET_VALUES),
    ("fmi2SetRealInputDerivatives", SET_VALUES),
    ("fmi2GetRealOutputDerivatives", OUTPUT_DERIVATIVES),
    ("fmi2DoStep", States::of(&[StepComplete])),
    ("fmi2CancelStep", States::of(&[StepInProgress])),
    ("fmi2GetStatus", STATUS),
    ("fmi2GetRealStatus", STATUS),
    ("fmi2GetIntegerStatus", STATUS),
    ("fmi2GetBooleanStatus", STATUS),
    ("fmi2GetStringStatus", STATUS),
];

/// The mask of a function, looked up at compile time (`const { mask("fmi2X") }`).
const fn mask(func: &str) -> States {
    const fn same(a: &[u8], b: &[u8]) -> bool {
        if a.len() != b.len() {
            return false;
        }
        let mut i = 0;
        while i < a.len() {
            if a[i] != b[i] {
                return false;
            }
            i += 1;
        }
        true
    }
    let mut i = 0;
    while i < MASKS.len() {
        if same(MASKS[i].0.as_bytes(), func.as_bytes()) {
            return MASKS[i].1;
        }
        i += 1;
    }
    panic!("every function with a component has a mask")
}

// ---------------------------------------------------------------------------------------
// The common frame of every entry point.

fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        s.to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "(no message)".into()
    }
}

/// Run `body` on the instance behind `c` with all the checks every entry point needs.
/// `body` returns the worst non-error status of its work, or `Err(message)` for fmi2Error.
unsafe fn call(
    c: fmi2Component,
    func: &'static str,
    allowed: States,
    args: fmt::Arguments<'_>,
    body: impl FnOnce(&mut Instance) -> Result<Status, String>,
) -> Status {
    if c.is_null() {
        // Nothing to log through: the logger lives in the instance.
        return Status::Error;
    }
    let ptr = c as *mut Instance;
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: the caller promises `c` came from `instantiate` and is not shared.
        let inst = unsafe { &mut *ptr };
        if inst.logger.enabled(log::CATEGORY_CALLS) {
            inst.logger
                .log(Status::OK, log::CATEGORY_CALLS, &format!("{func}({args})"));
        }
        if !allowed.contains(inst.state) {
            let hint = if func == "fmi2CancelStep" {
                ": fmi2DoStep is synchronous, no step is ever in progress to cancel"
            } else {
                ""
            };
            return Err(format!(
                "illegal call sequence (state is {}){hint}",
                inst.state
            ));
        }
        body(inst)
    }));
    // SAFETY: as above; the borrow inside the closure has ended.
    let inst = unsafe { &mut *ptr };
    match outcome {
        Ok(Ok(status)) => status,
        Ok(Err(message)) => {
            inst.logger.error(&format!("{func}: {message}"));
            if inst.state != State::Fatal {
                inst.state = State::Error;
            }
            Status::Error
        }
        Err(payload) => {
            inst.state = State::Fatal;
            let text = panic_text(payload.as_ref());
            // The logger itself might panic (a broken sink); never unwind into C.
            let _ = catch_unwind(AssertUnwindSafe(|| {
                inst.logger
                    .fatal(&format!("{func}: internal error (panic): {text}"));
            }));
            Status::Fatal
        }
    }
}

/// A slice from a C array; NULL is fine only for an empty array.
unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], String> {
    if n == 0 {
        Ok(&[])
    } else if p.is_null() {
        Err(format!("{what} is NULL but its length is {n}"))
    } else {
        // SAFETY: the caller promises `n` readable elements.
        Ok(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

unsafe fn slice_mut<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T], String> {
    if n == 0 {
        Ok(&mut [])
    } else if p.is_null() {
        Err(format!("{what} is NULL but its length is {n}"))
    } else {
        // SAFETY: the caller promises `n` writable elements.
        Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

unsafe fn out_ref<'a, T>(p: *mut T, what: &str) -> Result<&'a mut T, String> {
    if p.is_null() {
        Err(format!("{what} is NULL"))
    } else {
        // SAFETY: the caller promises a writable `T`.
        Ok(unsafe { &mut *p })
    }
}

unsafe fn c_str<'a>(p: *const c_char, what: &str) -> Result<&'a str, String> {
    if p.is_null() {
        return Err(format!("{what} is NULL"));
    }
    // SAFETY: the caller promises a NUL-terminated string.
    unsafe { CStr::from_ptr(p) }
        .to_str()
        .map_err(|_| format!("{what} is not valid UTF-8"))
}

// ---------------------------------------------------------------------------------------
// Functions without an instance.

pub fn get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

pub fn get_version() -> *const c_char {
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
) -> Option<Box<Instance>> {
    let refuse = |message: String| {
        sink(
            Status::Error,
            log::CATEGORY_ERROR,
            &format!("fmi2Instantiate: {message}"),
        );
        None
    };
    // A resource location that cannot be read leaves the models that need resources
    // unable to load; the refusal below then says so.
    let resources = resource_location.map(parse_resource_location);
    let outcome = catch_unwind(AssertUnwindSafe(|| -> Result<_, String> {
        let name = match instance_name {
            None => return Err("instanceName is NULL".into()),
            Some("") => return Err("instanceName is empty".into()),
            Some(name) => name,
        };
        match fmu_type {
            fmi2CoSimulation => {}
            fmi2ModelExchange => {
                return Err(
                    "fmi2ModelExchange requested; this FMU supports Co-Simulation only".into(),
                );
            }
            other => return Err(format!("unknown fmuType {other}")),
        }
        let guid = guid.ok_or("fmuGUID is NULL")?;
        let folder = match &resources {
            Some(Ok(path)) => Some(path.as_path()),
            _ => None,
        };
        let mut served = Vec::new();
        for entry in registry {
            match (entry.load)(folder) {
                Ok(factory) => {
                    let id = super::guid(factory.description());
                    if id == guid {
                        return Ok((name.to_string(), factory, id));
                    }
                    served.push(format!("{} {id}", factory.description().model_identifier));
                }
                Err(reason) => served.push(format!("{}: {reason}", entry.name)),
            }
        }
        let location = match &resources {
            None => "no fmuResourceLocation given".to_string(),
            Some(Ok(path)) => format!("resources at {}", path.display()),
            Some(Err(message)) => message.clone(),
        };
        Err(format!(
            "GUID mismatch: got {guid}; with {location} this binary serves: {}",
            served.join("; ")
        ))
    }));
    let (name, factory, id) = match outcome {
        Ok(Ok(found)) => found,
        Ok(Err(message)) => return refuse(message),
        Err(payload) => {
            return refuse(format!(
                "internal error (panic): {}",
                panic_text(payload.as_ref())
            ));
        }
    };
    let logger = Logger::new(sink, &factory.description().log_categories, logging_on);
    let model = match catch_unwind(AssertUnwindSafe(|| factory.create())) {
        Ok(model) => model,
        Err(payload) => {
            logger.log(
                Status::Error,
                log::CATEGORY_ERROR,
                &format!(
                    "fmi2Instantiate: internal error (panic): {}",
                    panic_text(payload.as_ref())
                ),
            );
            return None;
        }
    };
    let resources = resources.and_then(Result::ok);
    Some(Box::new(Instance::new(
        factory, model, id, name, resources, visible, logger,
    )))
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
        let sink = log::c_sink(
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

pub unsafe fn free_instance(c: fmi2Component) {
    if c.is_null() {
        return;
    }
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `c` came from `instantiate` and is freed exactly once (the importer's duty).
        let instance = unsafe { Box::from_raw(c as *mut Instance) };
        instance
            .logger
            .log(Status::OK, log::CATEGORY_CALLS, "fmi2FreeInstance()");
        drop(instance);
    }));
}

// ---------------------------------------------------------------------------------------
// Logging, experiment, state transitions.

pub unsafe fn set_debug_logging(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n_categories: usize,
    categories: *const fmi2String,
) -> Status {
    unsafe {
        call(
            c,
            "fmi2SetDebugLogging",
            const { mask("fmi2SetDebugLogging") },
            format_args!("loggingOn={logging_on}, nCategories={n_categories}"),
            |inst| {
                let pointers = slice(categories, n_categories, "categories")?;
                let names = pointers
                    .iter()
                    .enumerate()
                    .map(|(i, &p)| c_str(p, &format!("categories[{i}]")))
                    .collect::<Result<Vec<_>, _>>()?;
                inst.logger
                    .set_debug_logging(logging_on != fmi2False, &names)?;
                Ok(Status::OK)
            },
        )
    }
}

pub unsafe fn setup_experiment(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> Status {
    unsafe {
        call(
            c,
            "fmi2SetupExperiment",
            const { mask("fmi2SetupExperiment") },
            format_args!(
                "toleranceDefined={tolerance_defined}, tolerance={tolerance}, startTime={start_time}, stopTimeDefined={stop_time_defined}, stopTime={stop_time}"
            ),
            |inst| {
                let tolerance = (tolerance_defined != fmi2False).then_some(tolerance);
                if let Some(tol) = tolerance.filter(|t| !(t.is_finite() && *t > 0.0)) {
                    return Err(format!("tolerance {tol} must be finite and > 0"));
                }
                if !start_time.is_finite() {
                    return Err(format!("startTime {start_time} is not finite"));
                }
                let stop = (stop_time_defined != fmi2False).then_some(stop_time);
                if let Some(stop) = stop.filter(|s| !s.is_finite() || *s < start_time) {
                    return Err(format!(
                        "stopTime {stop} must be finite and >= startTime {start_time}"
                    ));
                }
                inst.tolerance = tolerance;
                inst.start_time = start_time;
                inst.time = start_time;
                inst.stop_time = stop;
                inst.model.setup_experiment(tolerance, start_time);
                Ok(Status::OK)
            },
        )
    }
}

pub unsafe fn enter_initialization_mode(c: fmi2Component) -> Status {
    unsafe {
        call(
            c,
            "fmi2EnterInitializationMode",
            const { mask("fmi2EnterInitializationMode") },
            format_args!(""),
            |inst| {
                inst.state = State::InitializationMode;
                Ok(Status::OK)
            },
        )
    }
}

pub unsafe fn exit_initialization_mode(c: fmi2Component) -> Status {
    unsafe {
        call(
            c,
            "fmi2ExitInitializationMode",
            const { mask("fmi2ExitInitializationMode") },
            format_args!(""),
            |inst| {
                let mut log = ModelLog::new(&inst.logger);
                inst.model.exit_initialization(&mut log)?;
                let worst = log.worst;
                inst.state = State::StepComplete;
                Ok(worst)
            },
        )
    }
}

pub unsafe fn terminate(c: fmi2Component) -> Status {
    unsafe {
        call(
            c,
            "fmi2Terminate",
            const { mask("fmi2Terminate") },
            format_args!(""),
            |inst| {
                inst.state = State::Terminated;
                Ok(Status::OK)
            },
        )
    }
}

pub unsafe fn reset(c: fmi2Component) -> Status {
    unsafe {
        call(
            c,
            "fmi2Reset",
            const { mask("fmi2Reset") },
            format_args!(""),
            |inst| {
                inst.reset();
                Ok(Status::OK)
            },
        )
    }
}

// ---------------------------------------------------------------------------------------
// Getting and setting variables.

/// The value references of a call for `logCalls`, read only if that category is on.
struct VrList(*const fmi2ValueReference, usize);

impl fmt::Display for VrList {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        const SHOWN: usize = 16;
        // SAFETY: the same array the entry point reads; NULL with n > 0 is shown as such.
        match unsafe { slice(self.0, self.1, "vr") } {
            Ok(vrs) => {
                for (i, vr) in vrs.iter().take(SHOWN).enumerate() {
                    if i > 0 {
                        f.write_str(",")?;
                    }
                    write!(f, "{vr}")?;
                }
                if vrs.len() > SHOWN {
                    f.write_str(",...")?;
                }
                Ok(())
            }
            Err(_) => f.write_str("NULL"),
        }
    }
}

#[allow(clippy::too_many_arguments)]
unsafe fn get_values<T>(
    c: fmi2Component,
    func: &'static str,
    allowed: States,
    ty: VarType,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    get: impl Fn(&mut Instance, u32) -> Result<T, String>,
) -> Status {
    unsafe {
        call(
            c,
            func,
            allowed,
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
/// any, then set them in order.
#[allow(clippy::too_many_arguments)]
unsafe fn set_values<T: Copy + fmt::Debug>(
    c: fmi2Component,
    func: &'static str,
    allowed: States,
    ty: VarType,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const T,
    check: impl Fn(&super::instance::VarInfo, T) -> Result<(), String>,
    set: impl Fn(&mut dyn Model, u32, T) -> Result<(), String>,
) -> Status {
    unsafe {
        call(
            c,
            func,
            allowed,
            format_args!("nvr={nvr}, vr=[{}]", VrList(vr, nvr)),
            |inst| {
                let vrs = slice(vr, nvr, "vr")?;
                let values = slice(value, nvr, "value")?;
                for (&r, &v) in vrs.iter().zip(values) {
                    let info = inst.var(ty, r)?;
                    info.check_settable(inst.state)?;
                    check(info, v)?;
                }
                for (&r, &v) in vrs.iter().zip(values) {
                    set(inst.model.as_mut(), r, v).map_err(|e| format!("vr {r}: {e}"))?;
                }
                Ok(Status::OK)
            },
        )
    }
}

pub unsafe fn get_real(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> Status {
    unsafe {
        get_values(
            c,
            "fmi2GetReal",
            const { mask("fmi2GetReal") },
            VarType::Real,
            vr,
            nvr,
            value,
            |inst, r| inst.model.get_real(r),
        )
    }
}

pub unsafe fn get_integer(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> Status {
    unsafe {
        get_values(
            c,
            "fmi2GetInteger",
            const { mask("fmi2GetInteger") },
            VarType::Integer,
            vr,
            nvr,
            value,
            |inst, r| inst.model.get_integer(r),
        )
    }
}

pub unsafe fn get_boolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> Status {
    unsafe {
        get_values(
            c,
            "fmi2GetBoolean",
            const { mask("fmi2GetBoolean") },
            VarType::Boolean,
            vr,
            nvr,
            value,
            |inst, r| {
                inst.model
                    .get_boolean(r)
                    .map(|b| if b { fmi2True } else { fmi2False })
            },
        )
    }
}

pub unsafe fn get_string(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> Status {
    unsafe {
        call(
            c,
            "fmi2GetString",
            const { mask("fmi2GetString") },
            format_args!("nvr={nvr}"),
            |inst| {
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
            },
        )
    }
}

pub unsafe fn set_real(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> Status {
    unsafe {
        set_values(
            c,
            "fmi2SetReal",
            const { mask("fmi2SetReal") },
            VarType::Real,
            vr,
            nvr,
            value,
            |info, v| info.check_real(v),
            |model, r, v| model.set_real(r, v),
        )
    }
}

pub unsafe fn set_integer(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> Status {
    unsafe {
        set_values(
            c,
            "fmi2SetInteger",
            const { mask("fmi2SetInteger") },
            VarType::Integer,
            vr,
            nvr,
            value,
            |info, v| info.check_bounds(v as f64),
            |model, r, v| model.set_integer(r, v),
        )
    }
}

pub unsafe fn set_boolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> Status {
    unsafe {
        set_values(
            c,
            "fmi2SetBoolean",
            const { mask("fmi2SetBoolean") },
            VarType::Boolean,
            vr,
            nvr,
            value,
            |_, _| Ok(()),
            |model, r, v| model.set_boolean(r, v != fmi2False),
        )
    }
}

pub unsafe fn set_string(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> Status {
    unsafe {
        set_values(
            c,
            "fmi2SetString",
            const { mask("fmi2SetString") },
            VarType::String,
            vr,
            nvr,
            value,
            |info, p| {
                c_str(p, &format!("value for \"{}\" (vr {})", info.name, info.vr)).map(|_| ())
            },
            |model, r, p| model.set_string(r, c_str(p, "value")?),
        )
    }
}

// ---------------------------------------------------------------------------------------
// FMU state.

unsafe fn fmu_state<'a>(state: fmi2FMUstate) -> Result<&'a mut FmuState, String> {
    if state.is_null() {
        return Err("FMUstate is NULL".into());
    }
    // SAFETY: the importer passes only states made by this library.
    Ok(unsafe { &mut *(state as *mut FmuState) })
}

/// Put `bytes` into `*slot`, reusing the state already there (the standard lets an importer
/// pass a previous state to be overwritten).
unsafe fn store_state(slot: &mut fmi2FMUstate, bytes: Vec<u8>) {
    if slot.is_null() {
        *slot = Box::into_raw(Box::new(FmuState { bytes })) as fmi2FMUstate;
    } else {
        // SAFETY: a non-NULL slot holds a state made by this library.
        unsafe { (*(*slot as *mut FmuState)).bytes = bytes };
    }
}

pub unsafe fn get_fmu_state(c: fmi2Component, state: *mut fmi2FMUstate) -> Status {
    unsafe {
        call(
            c,
            "fmi2GetFMUstate",
            const { mask("fmi2GetFMUstate") },
            format_args!(""),
            |inst| {
                let slot = out_ref(state, "FMUstate")?;
                store_state(slot, inst.snapshot());
                Ok(Status::OK)
            },
        )
    }
}

pub unsafe fn set_fmu_state(c: fmi2Component, state: fmi2FMUstate) -> Status {
    unsafe {
        call(
            c,
            "fmi2SetFMUstate",
            const { mask("fmi2SetFMUstate") },
            format_args!(""),
            |inst| {
                let saved = fmu_state(state)?;
                inst.restore(&saved.bytes)?;
                Ok(Status::OK)
            },
        )
    }
}

pub unsafe fn free_fmu_state(c: fmi2Component, state: *mut fmi2FMUstate) -> Status {
    unsafe {
        call(
            c,
            "fmi2FreeFMUstate",
            const { mask("fmi2FreeFMUstate") },
            format_args!(""),
            |_| {
                let slot = out_ref(state, "FMUstate")?;
                if !slot.is_null() {
                    // SAFETY: made by `store_state`, freed once: the slot is cleared.
                    drop(Box::from_raw(*slot as *mut FmuState));
                    *slot = std::ptr::null_mut();
                }
                Ok(Status::OK)
            },
        )
    }
}

pub unsafe fn serialized_fmu_state_size(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> Status {
    unsafe {
        call(
            c,
            "fmi2SerializedFMUstateSize",
            const { mask("fmi2SerializedFMUstateSize") },
            format_args!(""),
            |_| {
                let saved = fmu_state(state)?;
                *out_ref(size, "size")? = saved.bytes.len();
                Ok(Status::OK)
            },
        )
    }
}

pub unsafe fn serialize_fmu_state(
    c: fmi2Component,
    state: fmi2FMUstate,
    serialized_state: *mut fmi2Byte,
    size: usize,
) -> Status {
    unsafe {
        call(
            c,
            "fmi2SerializeFMUstate",
            const { mask("fmi2SerializeFMUstate") },
            format_args!("size={size}"),
            |_| {
                let saved = fmu_state(state)?;
                if size != saved.bytes.len() {
                    return Err(format!(
                        "size {size} differs from fmi2SerializedFMUstateSize {}",
                        saved.bytes.len()
                    ));
                }
                let out = slice_mut(serialized_state as *mut u8, size, "serializedState")?;
                out.copy_from_slice(&saved.bytes);
                Ok(Status::OK)
            },
        )
    }
}

pub unsafe fn deserialize_fmu_state(
    c: fmi2Component,
    serialized_state: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> Status {
    unsafe {
        call(
            c,
            "fmi2DeSerializeFMUstate",
            const { mask("fmi2DeSerializeFMUstate") },
            format_args!("size={size}"),
            |inst| {
                let bytes = slice(serialized_state as *const u8, size, "serializedState")?;
                let slot = out_ref(state, "FMUstate")?;
                inst.check_frame(bytes)?;
                store_state(slot, bytes.to_vec());
                Ok(Status::OK)
            },
        )
    }
}

// ---------------------------------------------------------------------------------------
// Capabilities this FMU does not have (see CS_CAPABILITIES).

#[allow(clippy::too_many_arguments)]
pub unsafe fn get_directional_derivative(
    c: fmi2Component,
    _unknown: *const fmi2ValueReference,
    _n_unknown: usize,
    _known: *const fmi2ValueReference,
    _n_known: usize,
    _dv_known: *const fmi2Real,
    _dv_unknown: *mut fmi2Real,
) -> Status {
    unsafe {
        call(
            c,
            "fmi2GetDirectionalDerivative",
            const { mask("fmi2GetDirectionalDerivative") },
            format_args!(""),
            |_| Err("not supported (providesDirectionalDerivative=\"false\")".into()),
        )
    }
}

pub unsafe fn set_real_input_derivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> Status {
    unsafe {
        call(
            c,
            "fmi2SetRealInputDerivatives",
            const { mask("fmi2SetRealInputDerivatives") },
            format_args!(""),
            |_| Err("not supported (canInterpolateInputs=\"false\")".into()),
        )
    }
}

pub unsafe fn get_real_output_derivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> Status {
    unsafe {
        call(
            c,
            "fmi2GetRealOutputDerivatives",
            const { mask("fmi2GetRealOutputDerivatives") },
            format_args!(""),
            |_| Err("not supported (maxOutputDerivativeOrder=\"0\")".into()),
        )
    }
}

// ---------------------------------------------------------------------------------------
// Stepping and status.

/// Equal up to the rounding a master's own time bookkeeping may accumulate.
pub fn same_time(a: f64, b: f64) -> bool {
    let scale = a.abs().max(b.abs()).max(1.0);
    (a - b).abs() <= 1e-9 * scale + 4.0 * f64::EPSILON * scale
}

pub unsafe fn do_step(
    c: fmi2Component,
    current_communication_point: fmi2Real,
    communication_step_size: fmi2Real,
    no_set_fmu_state_prior: fmi2Boolean,
) -> Status {
    let (t, h) = (current_communication_point, communication_step_size);
    unsafe {
        call(
            c,
            "fmi2DoStep",
            const { mask("fmi2DoStep") },
            format_args!(
                "currentCommunicationPoint={t}, communicationStepSize={h}, noSetFMUStatePriorToCurrentPoint={no_set_fmu_state_prior}"
            ),
            |inst| {
                if !(h.is_finite() && h > 0.0) {
                    return Err(format!("communicationStepSize {h} must be finite and > 0"));
                }
                if !(t.is_finite() && same_time(t, inst.time)) {
                    return Err(format!(
                        "currentCommunicationPoint {t} differs from the instance time {}",
                        inst.time
                    ));
                }
                let end = inst.time + h;
                if let Some(stop) = inst
                    .stop_time
                    .filter(|&stop| end > stop && !same_time(end, stop))
                {
                    return Err(format!("step to {end} goes past the stop time {stop}"));
                }
                let mut log = ModelLog::new(&inst.logger);
                inst.model.do_step(inst.time, h, &mut log)?;
                let worst = log.worst;
                inst.time = end;
                Ok(worst)
            },
        )
    }
}

pub unsafe fn cancel_step(c: fmi2Component) -> Status {
    unsafe {
        call(
            c,
            "fmi2CancelStep",
            const { mask("fmi2CancelStep") },
            format_args!(""),
            |_| Err("fmi2DoStep is synchronous, no step is ever in progress to cancel".into()),
        )
    }
}

/// The status kinds that exist only for asynchronous steps: the standard answers fmi2Discard.
fn async_status(inst: &Instance, func: &str, kind: fmi2StatusKind) -> Status {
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

pub unsafe fn get_status(c: fmi2Component, kind: fmi2StatusKind, value: *mut fmi2Status) -> Status {
    unsafe {
        call(
            c,
            "fmi2GetStatus",
            const { mask("fmi2GetStatus") },
            format_args!("s={kind}"),
            |inst| {
                out_ref(value, "value")?;
                match kind {
                    fmi2DoStepStatus => Ok(async_status(inst, "fmi2GetStatus", kind)),
                    _ => Err(kind_error("fmi2GetStatus", kind)),
                }
            },
        )
    }
}

pub unsafe fn get_real_status(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Real,
) -> Status {
    unsafe {
        call(
            c,
            "fmi2GetRealStatus",
            const { mask("fmi2GetRealStatus") },
            format_args!("s={kind}"),
            |inst| {
                let out = out_ref(value, "value")?;
                match kind {
                    fmi2LastSuccessfulTime => {
                        *out = inst.time;
                        Ok(Status::OK)
                    }
                    _ => Err(kind_error("fmi2GetRealStatus", kind)),
                }
            },
        )
    }
}

pub unsafe fn get_integer_status(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> Status {
    unsafe {
        call(
            c,
            "fmi2GetIntegerStatus",
            const { mask("fmi2GetIntegerStatus") },
            format_args!("s={kind}"),
            |_| {
                out_ref(value, "value")?;
                Err(kind_error("fmi2GetIntegerStatus", kind))
            },
        )
    }
}

pub unsafe fn get_boolean_status(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> Status {
    unsafe {
        call(
            c,
            "fmi2GetBooleanStatus",
            const { mask("fmi2GetBooleanStatus") },
            format_args!("s={kind}"),
            |_| {
                let out = out_ref(value, "value")?;
                match kind {
                    // The slave never asks to end the simulation.
                    fmi2Terminated => {
                        *out = fmi2False;
                        Ok(Status::OK)
                    }
                    _ => Err(kind_error("fmi2GetBooleanStatus", kind)),
                }
            },
        )
    }
}

pub unsafe fn get_string_status(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2String,
) -> Status {
    unsafe {
        call(
            c,
            "fmi2GetStringStatus",
            const { mask("fmi2GetStringStatus") },
            format_args!("s={kind}"),
            |inst| {
                out_ref(value, "value")?;
                match kind {
                    fmi2PendingStatus => Ok(async_status(inst, "fmi2GetStringStatus", kind)),
                    _ => Err(kind_error("fmi2GetStringStatus", kind)),
                }
            },
        )
    }
}
