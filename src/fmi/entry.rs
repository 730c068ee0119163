//! What every C entry point of either FMI version does around its work: [`call`] checks the
//! instance pointer, the interface and the mode against the function's [`Rule`], catches
//! panics (a panic becomes fatal, never an unwind across the C boundary), logs the call under
//! `logCalls`, logs a refusal with the function's name and applies the version's rule for the
//! mode after an error. Plus the argument helpers (C arrays and strings) and the model lookup
//! by GUID shared by both versions' instantiate functions.
//!
//! Safety (for every `unsafe fn` here): the arguments must satisfy the FMI C API contract: an
//! instance is NULL or a pointer returned by this library's instantiate function of the same
//! FMI version and not yet freed, used by one thread at a time; arrays hold at least the given
//! number of elements; strings are NUL-terminated; an FMU state is NULL or one made by this
//! library.
#![allow(clippy::missing_safety_doc)]

use std::ffi::{CStr, c_char, c_void};
use std::fmt;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::Path;
use std::sync::Arc;

use super::guid;
use super::instance::{Instance, Mode, Rule, VarInfo};
use super::log::{self, LogSink};
use super::model::*;
use super::status::Status;
use super::version::Version;

pub fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        s.to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "(no message)".into()
    }
}

/// Run `body` on the instance behind `c` with all the checks every entry point needs.
/// `body` returns the worst non-error status of its work, or `Err(message)` for an error.
pub unsafe fn call<S: Mode>(
    c: *mut c_void,
    rule: &Rule<S>,
    args: fmt::Arguments<'_>,
    body: impl FnOnce(&mut Instance<S>) -> Result<Status, String>,
) -> Status {
    if c.is_null() {
        // Nothing to log through: the logger lives in the instance.
        return Status::Error;
    }
    let ptr = c as *mut Instance<S>;
    let func = rule.name;
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: the caller promises `c` came from instantiate and is not shared.
        let inst = unsafe { &mut *ptr };
        if inst.logger.enabled(log::CATEGORY_CALLS) {
            inst.logger
                .log(Status::OK, log::CATEGORY_CALLS, &format!("{func}({args})"));
        }
        let interface_ok = match inst.interface {
            Interface::ModelExchange => rule.model_exchange,
            Interface::CoSimulation => rule.co_simulation,
        };
        if !interface_ok {
            let owner = match (rule.model_exchange, rule.co_simulation) {
                (true, _) => Interface::ModelExchange.name(),
                (_, true) => Interface::CoSimulation.name(),
                _ => "Scheduled Execution, which this FMU does not support,",
            };
            return Err(format!(
                "illegal call sequence: a {owner} function, but this is a {} instance",
                inst.interface.name()
            ));
        }
        if !rule.modes.contains(&inst.mode) {
            return Err(format!(
                "illegal call sequence (state is {}){}",
                inst.mode, rule.hint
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
            inst.mode = inst.mode.after_error();
            Status::Error
        }
        Err(payload) => {
            inst.mode = S::FATAL;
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
pub unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], String> {
    if n == 0 {
        Ok(&[])
    } else if p.is_null() {
        Err(format!("{what} is NULL but its length is {n}"))
    } else {
        // SAFETY: the caller promises `n` readable elements.
        Ok(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

pub unsafe fn slice_mut<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T], String> {
    if n == 0 {
        Ok(&mut [])
    } else if p.is_null() {
        Err(format!("{what} is NULL but its length is {n}"))
    } else {
        // SAFETY: the caller promises `n` writable elements.
        Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

pub unsafe fn out_ref<'a, T>(p: *mut T, what: &str) -> Result<&'a mut T, String> {
    if p.is_null() {
        Err(format!("{what} is NULL"))
    } else {
        // SAFETY: the caller promises a writable `T`.
        Ok(unsafe { &mut *p })
    }
}

pub unsafe fn c_str<'a>(p: *const c_char, what: &str) -> Result<&'a str, String> {
    if p.is_null() {
        return Err(format!("{what} is NULL"));
    }
    // SAFETY: the caller promises a NUL-terminated string.
    unsafe { CStr::from_ptr(p) }
        .to_str()
        .map_err(|_| format!("{what} is not valid UTF-8"))
}

/// The value references of a call for `logCalls`, read only if that category is on.
pub struct VrList(pub *const u32, pub usize);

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

/// Equal up to the rounding a master's own time bookkeeping may accumulate.
pub fn same_time(a: f64, b: f64) -> bool {
    let scale = a.abs().max(b.abs()).max(1.0);
    (a - b).abs() <= 1e-9 * scale + 4.0 * f64::EPSILON * scale
}

// ---------------------------------------------------------------------------------------
// Getting and setting through the model.

/// Set one checked value of a variable: a continuous state after initialization goes into
/// the state vector (Model Exchange), anything else to the model's variable.
#[allow(clippy::too_many_arguments)]
pub fn set_checked<S: Mode, T>(
    inst: &mut Instance<S>,
    info_state: Option<usize>,
    initialized: bool,
    r: u32,
    model_vr: u32,
    value: T,
    to_real: impl Fn(T) -> f64,
    set: impl Fn(&mut dyn Model, u32, T) -> Result<(), String>,
) -> Result<(), String> {
    match info_state {
        Some(k) if initialized => {
            let mut x = std::mem::take(&mut inst.x);
            let result = inst.model.get_continuous_states(&mut x).and_then(|()| {
                x[k] = to_real(value);
                inst.model.set_continuous_states(&x)
            });
            inst.x = x;
            result.map_err(|e| format!("vr {r}: {e}"))
        }
        _ => set(inst.model.as_mut(), model_vr, value).map_err(|e| format!("vr {r}: {e}")),
    }
}

/// The finiteness check of a state vector the importer sets, naming the state.
pub fn check_states(names: &[String], x: &[f64]) -> Result<(), String> {
    match x.iter().position(|v| !v.is_finite()) {
        Some(k) => Err(format!(
            "x[{k}] = {} (state \"{}\") is not finite",
            x[k], names[k]
        )),
        None => Ok(()),
    }
}

/// The check of a settable variable's value shared by both versions.
pub fn check_value(info: &VarInfo, real: Option<f64>) -> Result<(), String> {
    match real {
        Some(v) if info.ty == VarType::Real => info.check_real(v),
        Some(v) => info.check_bounds(v),
        None => Ok(()),
    }
}

// ---------------------------------------------------------------------------------------
// Instantiation: the model by GUID.

/// The model type of `registry` whose GUID (FMI 3.0: instantiation token) is `guid`, for the
/// resources at `resources`; `Err` lists what this binary serves instead. `what` names the
/// argument in the message ("GUID" or "instantiationToken").
pub fn find_model(
    registry: &[ModelEntry],
    guid_given: &str,
    what: &str,
    resources: Option<&Path>,
    location: &str,
) -> Result<(Arc<dyn ModelFactory>, String), String> {
    let mut served = Vec::new();
    for entry in registry {
        match (entry.load)(resources) {
            Ok(factory) => {
                let id = guid(factory.description());
                if id == guid_given {
                    return Ok((factory, id));
                }
                served.push(format!("{} {id}", factory.description().model_identifier));
            }
            Err(reason) => served.push(format!("{}: {reason}", entry.name)),
        }
    }
    Err(format!(
        "{what} mismatch: got {guid_given}; with {location} this binary serves: {}",
        served.join("; ")
    ))
}

/// The checks and the model lookup of an instantiate function, then the instance. Every
/// refusal is logged through `sink` with the function's name.
#[allow(clippy::too_many_arguments)]
pub fn instantiate<S: Mode>(
    func: &str,
    registry: &[ModelEntry],
    interface: Interface,
    instance_name: Option<&str>,
    guid: Option<&str>,
    resources: Option<Result<std::path::PathBuf, String>>,
    visible: bool,
    logging_on: bool,
    sink: LogSink,
) -> Option<Box<Instance<S>>> {
    let refuse = |message: String| {
        sink(
            Status::Error,
            log::CATEGORY_ERROR,
            &format!("{func}: {message}"),
        );
        None
    };
    let outcome = catch_unwind(AssertUnwindSafe(|| -> Result<_, String> {
        let name = match instance_name {
            None => return Err("instanceName is NULL".into()),
            Some("") => return Err("instanceName is empty".into()),
            Some(name) => name,
        };
        let guid = guid.ok_or(format!("{} is NULL", S::Version::TOKEN_ARGUMENT))?;
        let folder = match &resources {
            Some(Ok(path)) => Some(path.as_path()),
            _ => None,
        };
        let location = match &resources {
            None => format!("no {} given", S::Version::RESOURCES_ARGUMENT),
            Some(Ok(path)) => format!("resources at {}", path.display()),
            Some(Err(message)) => message.clone(),
        };
        let (factory, id) = find_model(registry, guid, S::Version::TOKEN, folder, &location)?;
        Ok((name.to_string(), factory, id))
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
    let logger = log::Logger::new(sink, &factory.description().log_categories, logging_on);
    let model = match catch_unwind(AssertUnwindSafe(|| factory.create())) {
        Ok(model) => model,
        Err(payload) => {
            logger.log(
                Status::Error,
                log::CATEGORY_ERROR,
                &format!(
                    "{func}: internal error (panic): {}",
                    panic_text(payload.as_ref())
                ),
            );
            return None;
        }
    };
    let resources = resources.and_then(Result::ok);
    let made = catch_unwind(AssertUnwindSafe(|| {
        Instance::new(
            factory, model, interface, id, name, resources, visible, logger,
        )
    }));
    made.ok().map(Box::new)
}
