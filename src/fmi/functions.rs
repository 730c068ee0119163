//! The C functions whose whole work is the same in both FMI versions, generic over the
//! version's [`Mode`]: freeing an instance, setting debug logging, ending initialization,
//! reset, the Model Exchange state vectors, the six FMU-state functions over the FMU-state
//! objects behind `fmi2FMUstate` / `fmi3FMUState` pointers, and the refusal of a function
//! this FMU does not support. Each version's `abi.rs` keeps the symbol and its
//! [`Rule`] and calls one of these; the version's spellings come from its [`Version`]. Imports
//! the neutral layer only.
//!
//! Safety (for every `unsafe fn` here): as for [`super::entry`]; an FMU state is NULL or one
//! made by this library.
#![allow(clippy::missing_safety_doc)]

use std::ffi::{c_char, c_void};
use std::fmt;
use std::panic::{AssertUnwindSafe, catch_unwind};

use super::calls::{check_nx, set_continuous_states};
use super::entry::{VrList, c_str, call, out_ref, slice, slice_mut};
use super::instance::{Instance, Mode, PartialsScratch, Rule};
use super::log::{self, ModelLog};
use super::model::{Causality, Interface, VarType};
use super::status::Status;
use super::version::Version;

/// fmi2FreeInstance / fmi3FreeInstance: NULL is ignored, a panic is swallowed.
pub unsafe fn free_instance<S: Mode>(c: *mut c_void) {
    if c.is_null() {
        return;
    }
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `c` came from instantiate and is freed exactly once (the importer's duty).
        let instance = unsafe { Box::from_raw(c as *mut Instance<S>) };
        instance.logger.log(
            Status::OK,
            log::CATEGORY_CALLS,
            &format!("{}FreeInstance()", S::Version::PREFIX),
        );
        drop(instance);
    }));
}

/// fmi2SetDebugLogging / fmi3SetDebugLogging; `args` is the call as `logCalls` shows it.
pub unsafe fn set_debug_logging<S: Mode>(
    c: *mut c_void,
    rule: &Rule<S>,
    args: fmt::Arguments<'_>,
    logging_on: bool,
    n_categories: usize,
    categories: *const *const c_char,
) -> Status {
    unsafe {
        call(c, rule, args, |inst| {
            let pointers = slice(categories, n_categories, "categories")?;
            let names = pointers
                .iter()
                .enumerate()
                .map(|(i, &p)| c_str(p, &format!("categories[{i}]")))
                .collect::<Result<Vec<_>, _>>()?;
            inst.logger.set_debug_logging(logging_on, &names)?;
            Ok(Status::OK)
        })
    }
}

/// fmi2ExitInitializationMode / fmi3ExitInitializationMode: the model checks its parameters
/// and start values; the instance goes to `co_simulation` or `model_exchange`, the mode its
/// version's state machine enters after initialization for its interface.
pub unsafe fn exit_initialization<S: Mode>(
    c: *mut c_void,
    rule: &Rule<S>,
    co_simulation: S,
    model_exchange: S,
) -> Status {
    unsafe {
        call(c, rule, format_args!(""), |inst| {
            let mut log = ModelLog::new(&inst.logger);
            inst.model.exit_initialization(&mut log)?;
            let worst = log.worst;
            inst.mode = match inst.interface {
                Interface::CoSimulation => co_simulation,
                Interface::ModelExchange => model_exchange,
            };
            inst.time_floor = inst.time;
            Ok(worst)
        })
    }
}

/// fmi2Reset / fmi3Reset.
pub unsafe fn reset<S: Mode>(c: *mut c_void, rule: &Rule<S>) -> Status {
    unsafe {
        call(c, rule, format_args!(""), |inst| {
            inst.reset();
            Ok(Status::OK)
        })
    }
}

/// How a state-vector function of a version names its arguments (length, array), for
/// `logCalls` and messages.
pub type VectorNames = (&'static str, &'static str);

/// fmi2SetContinuousStates / fmi3SetContinuousStates.
pub unsafe fn set_state_vector<S: Mode>(
    c: *mut c_void,
    rule: &Rule<S>,
    (n_name, x_name): VectorNames,
    x: *const f64,
    n: usize,
) -> Status {
    unsafe {
        call(c, rule, format_args!("{n_name}={n}"), |inst| {
            check_nx(inst, n_name, n)?;
            set_continuous_states(inst, slice(x, n, x_name)?)?;
            Ok(Status::OK)
        })
    }
}

/// The state vectors an instance gives to the importer.
#[derive(Clone, Copy)]
pub enum StateVector {
    /// fmi2GetContinuousStates / fmi3GetContinuousStates.
    States,
    /// fmi2GetDerivatives / fmi3GetContinuousStateDerivatives.
    Derivatives,
    /// fmi2GetNominalsOfContinuousStates / fmi3GetNominalsOfContinuousStates.
    Nominals,
}

/// The state-vector getters: `vector` into `x[..n]`.
pub unsafe fn get_state_vector<S: Mode>(
    c: *mut c_void,
    rule: &Rule<S>,
    vector: StateVector,
    (n_name, x_name): VectorNames,
    x: *mut f64,
    n: usize,
) -> Status {
    unsafe {
        call(c, rule, format_args!("{n_name}={n}"), |inst| {
            check_nx(inst, n_name, n)?;
            let out = slice_mut(x, n, x_name)?;
            match vector {
                StateVector::States => inst.model.get_continuous_states(out)?,
                StateVector::Derivatives => inst.model.get_derivatives(out)?,
                StateVector::Nominals => out.copy_from_slice(&inst.nominals),
            }
            Ok(Status::OK)
        })
    }
}

/// Which product of the Jacobian `J` (of unknowns with respect to knowns) a call asks for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Product {
    /// `sensitivity = J seed` (fmi2GetDirectionalDerivative, fmi3GetDirectionalDerivative).
    Directional,
    /// `sensitivity = seed^T J` (fmi3GetAdjointDerivative), column by column of `J`.
    Adjoint,
}

/// The arguments of a partial-derivative call: value references (the version's), seed and
/// sensitivity with their lengths.
pub struct PartialsCall {
    pub unknowns: *const u32,
    pub n_unknowns: usize,
    pub knowns: *const u32,
    pub n_knowns: usize,
    pub seed: *const f64,
    pub n_seed: usize,
    pub sensitivity: *mut f64,
    pub n_sensitivity: usize,
}

/// fmi2GetDirectionalDerivative, fmi3GetDirectionalDerivative, fmi3GetAdjointDerivative:
/// refused unless the model provides derivatives (`flag` names the capability); every unknown
/// must be a Real output or state derivative, every known a Real input or (Model Exchange) a
/// continuous state; the seed and sensitivity lengths must fit.
pub unsafe fn partial_derivatives<S: Mode>(
    c: *mut c_void,
    rule: &Rule<S>,
    flag: &str,
    product: Product,
    a: PartialsCall,
) -> Status {
    let args = (
        VrList(a.unknowns, a.n_unknowns),
        VrList(a.knowns, a.n_knowns),
    );
    unsafe {
        call(
            c,
            rule,
            format_args!(
                "nUnknowns={}, unknowns=[{}], nKnowns={}, knowns=[{}]",
                a.n_unknowns, args.0, a.n_knowns, args.1
            ),
            |inst| {
                if !inst.factory.description().provides_derivatives {
                    return Err(format!("not supported ({flag}=\"false\")"));
                }
                let (seed_length, sensitivity_length) = match product {
                    Product::Directional => (a.n_knowns, a.n_unknowns),
                    Product::Adjoint => (a.n_unknowns, a.n_knowns),
                };
                if a.n_seed != seed_length || a.n_sensitivity != sensitivity_length {
                    return Err(format!(
                        "nSeed = {} and nSensitivity = {} must be {seed_length} and {sensitivity_length} (nKnowns = {}, nUnknowns = {}; every variable is a scalar)",
                        a.n_seed, a.n_sensitivity, a.n_knowns, a.n_unknowns
                    ));
                }
                let unknowns = slice(a.unknowns, a.n_unknowns, "unknowns")?;
                let knowns = slice(a.knowns, a.n_knowns, "knowns")?;
                let seed = slice(a.seed, a.n_seed, "seed")?;
                let sensitivity = slice_mut(a.sensitivity, a.n_sensitivity, "sensitivity")?;
                let mut scratch = std::mem::take(&mut inst.partials);
                let result = model_partials(inst, &mut scratch, unknowns, knowns).and_then(|()| {
                    let (u, k) = (&scratch.unknowns, &scratch.knowns);
                    match product {
                        Product::Directional => {
                            inst.model.directional_derivative(u, k, seed, sensitivity)
                        }
                        Product::Adjoint => {
                            scratch.column.resize(u.len(), 0.0);
                            for (j, out) in sensitivity.iter_mut().enumerate() {
                                let column = &mut scratch.column;
                                let one_known = &k[j..j + 1];
                                inst.model
                                    .directional_derivative(u, one_known, &[1.0], column)?;
                                *out = column.iter().zip(seed).map(|(c, s)| c * s).sum();
                            }
                            Ok(())
                        }
                    }
                });
                inst.partials = scratch;
                result?;
                Ok(Status::OK)
            },
        )
    }
}

/// The model's value references of the unknowns and knowns into `scratch`, each checked.
fn model_partials<S: Mode>(
    inst: &Instance<S>,
    scratch: &mut PartialsScratch,
    unknowns: &[u32],
    knowns: &[u32],
) -> Result<(), String> {
    scratch.unknowns.clear();
    for &vr in unknowns {
        let info = inst.var(VarType::Real, vr)?;
        if info.causality != Causality::Output && info.derivative.is_none() {
            return Err(format!(
                "unknown vr {vr} (\"{}\") is neither an output nor a state derivative",
                info.name
            ));
        }
        scratch.unknowns.push(info.model_vr);
    }
    scratch.knowns.clear();
    let model_exchange = inst.interface == Interface::ModelExchange;
    for &vr in knowns {
        let info = inst.var(VarType::Real, vr)?;
        let state = model_exchange && info.state.is_some();
        if info.causality != Causality::Input && !state {
            let what = if model_exchange {
                "neither an input nor a continuous state"
            } else {
                "no input (a Co-Simulation FMU's knowns are its inputs)"
            };
            return Err(format!("known vr {vr} (\"{}\") is {what}", info.name));
        }
        scratch.knowns.push(info.model_vr);
    }
    Ok(())
}

/// A function this FMU does not support: the call is checked against its rule like any other,
/// then refused with `reason`.
pub unsafe fn refuse<S: Mode>(
    c: *mut c_void,
    rule: &Rule<S>,
    args: fmt::Arguments<'_>,
    reason: &str,
) -> Status {
    unsafe { call(c, rule, args, |_| Err(reason.into())) }
}

/// An FMU state behind an FMU-state pointer: the framed bytes of [`super::fmu_state`].
pub struct FmuState {
    pub bytes: Vec<u8>,
}

unsafe fn fmu_state<'a>(state: *mut c_void) -> Result<&'a mut FmuState, String> {
    if state.is_null() {
        return Err("FMUstate is NULL".into());
    }
    // SAFETY: the importer passes only states made by this library.
    Ok(unsafe { &mut *(state as *mut FmuState) })
}

/// Put `bytes` into `*slot`, reusing the state already there (the standards let an importer
/// pass a previous state to be overwritten).
unsafe fn store_state(slot: &mut *mut c_void, bytes: Vec<u8>) {
    if slot.is_null() {
        *slot = Box::into_raw(Box::new(FmuState { bytes })) as *mut c_void;
    } else {
        // SAFETY: a non-NULL slot holds a state made by this library.
        unsafe { (*(*slot as *mut FmuState)).bytes = bytes };
    }
}

/// fmi2GetFMUstate / fmi3GetFMUState.
pub unsafe fn get_fmu_state<S: Mode>(
    c: *mut c_void,
    rule: &Rule<S>,
    state: *mut *mut c_void,
) -> Status {
    unsafe {
        call(c, rule, format_args!(""), |inst| {
            let slot = out_ref(state, S::Version::FMU_STATE)?;
            store_state(slot, inst.snapshot());
            Ok(Status::OK)
        })
    }
}

/// fmi2SetFMUstate / fmi3SetFMUState.
pub unsafe fn set_fmu_state<S: Mode>(c: *mut c_void, rule: &Rule<S>, state: *mut c_void) -> Status {
    unsafe {
        call(c, rule, format_args!(""), |inst| {
            let saved = fmu_state(state)?;
            inst.restore(&saved.bytes)?;
            Ok(Status::OK)
        })
    }
}

/// fmi2FreeFMUstate / fmi3FreeFMUState: frees the state in `*state` (if any) and clears it.
pub unsafe fn free_fmu_state<S: Mode>(
    c: *mut c_void,
    rule: &Rule<S>,
    state: *mut *mut c_void,
) -> Status {
    unsafe {
        call(c, rule, format_args!(""), |_| {
            let slot = out_ref(state, S::Version::FMU_STATE)?;
            if !slot.is_null() {
                // SAFETY: made by `store_state`, freed once: the slot is cleared.
                drop(Box::from_raw(*slot as *mut FmuState));
                *slot = std::ptr::null_mut();
            }
            Ok(Status::OK)
        })
    }
}

/// fmi2SerializedFMUstateSize / fmi3SerializedFMUStateSize.
pub unsafe fn serialized_fmu_state_size<S: Mode>(
    c: *mut c_void,
    rule: &Rule<S>,
    state: *mut c_void,
    size: *mut usize,
) -> Status {
    unsafe {
        call(c, rule, format_args!(""), |_| {
            let saved = fmu_state(state)?;
            *out_ref(size, "size")? = saved.bytes.len();
            Ok(Status::OK)
        })
    }
}

/// fmi2SerializeFMUstate / fmi3SerializeFMUState: `size` must be the serialized size.
pub unsafe fn serialize_fmu_state<S: Mode>(
    c: *mut c_void,
    rule: &Rule<S>,
    state: *mut c_void,
    serialized_state: *mut u8,
    size: usize,
) -> Status {
    unsafe {
        call(c, rule, format_args!("size={size}"), |_| {
            let saved = fmu_state(state)?;
            if size != saved.bytes.len() {
                return Err(format!(
                    "size {size} differs from {}Serialized{}Size {}",
                    S::Version::PREFIX,
                    S::Version::FMU_STATE,
                    saved.bytes.len()
                ));
            }
            slice_mut(serialized_state, size, "serializedState")?.copy_from_slice(&saved.bytes);
            Ok(Status::OK)
        })
    }
}

/// fmi2DeSerializeFMUstate / fmi3DeserializeFMUState: the frame is checked completely before
/// the state is stored.
pub unsafe fn deserialize_fmu_state<S: Mode>(
    c: *mut c_void,
    rule: &Rule<S>,
    serialized_state: *const u8,
    size: usize,
    state: *mut *mut c_void,
) -> Status {
    unsafe {
        call(c, rule, format_args!("size={size}"), |inst| {
            let bytes = slice(serialized_state, size, "serializedState")?;
            let slot = out_ref(state, S::Version::FMU_STATE)?;
            inst.check_frame(bytes)?;
            store_state(slot, bytes.to_vec());
            Ok(Status::OK)
        })
    }
}
