//! One FMU instance: the chosen model, its cached variable table, the interface (Model
//! Exchange or Co-Simulation), the mode of its FMI version's state machine, time and
//! experiment settings, and the logger. Everything an instance needs lives here (no global
//! mutable state), so many instances can run in one process, each on whichever thread the
//! importer calls it from.
//!
//! Three kinds of state, three names: the *mode* is where the instance is in the FMI state
//! machine ([`Mode`], one enum per FMI version); the *FMU state* is what `fmi*GetFMUstate`
//! saves (framed by [`super::fmu_state`]); the model's own continuation is whatever its
//! `save_state` writes.

use std::ffi::CString;
use std::fmt;
use std::path::PathBuf;

use super::fmu_state::{self, LayerState};
use super::log::Logger;
use super::model::*;
use super::version::Version;

/// The modes of one FMI version's state machine.
pub trait Mode: Copy + Eq + fmt::Display + fmt::Debug + Send + 'static {
    /// The FMI version whose state machine this is.
    type Version: Version;
    /// After instantiation and reset.
    const INSTANTIATED: Self;
    /// After a panic: every call but FreeInstance is refused.
    const FATAL: Self;
    /// The mode after a call returned an error (FMI 2.0: `error`; FMI 3.0: Terminated).
    fn after_error(self) -> Self;
    /// Stable code in the FMU-state bytes; the codes of different FMI versions differ.
    fn code(self) -> u8;
    fn from_code(code: u8) -> Option<Self>;
    /// May an instance of this interface be in this mode (and an FMU state saved in it be
    /// restored into such an instance)?
    fn possible(self, interface: Interface) -> bool;
}

/// Where a function may be called: its name (for messages), the interfaces it belongs to and
/// the modes `S` of its version's state machine it is legal in. Written once, next to the
/// function, with [`common`], [`cs`] or [`me`].
pub struct Rule<S: 'static> {
    pub name: &'static str,
    pub model_exchange: bool,
    pub co_simulation: bool,
    /// The modes the function is legal in.
    pub modes: &'static [S],
    /// Added to the "illegal call sequence" message.
    pub hint: &'static str,
}

/// The rule of a function of both interfaces.
pub const fn common<S>(name: &'static str, modes: &'static [S]) -> Rule<S> {
    Rule {
        name,
        model_exchange: true,
        co_simulation: true,
        modes,
        hint: "",
    }
}

/// The rule of a Co-Simulation function.
pub const fn cs<S>(name: &'static str, modes: &'static [S]) -> Rule<S> {
    Rule {
        model_exchange: false,
        ..common(name, modes)
    }
}

/// The rule of a Model Exchange function.
pub const fn me<S>(name: &'static str, modes: &'static [S]) -> Rule<S> {
    Rule {
        co_simulation: false,
        ..common(name, modes)
    }
}

/// What the layer checks about a variable, cached from the description.
#[derive(Clone, Debug)]
pub struct VarInfo {
    pub name: String,
    /// The value reference in the instance's FMI version.
    pub vr: u32,
    /// The value reference the model knows (FMI 2.0's, unique per base type).
    pub model_vr: u32,
    pub ty: VarType,
    pub causality: Causality,
    pub variability: Variability,
    /// The effective FMI 2.0 `initial`: the given one or the standard's default for the
    /// combination (`None` for inputs and the independent variable).
    pub initial: Option<Initial>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// Model Exchange: this variable is the continuous state `x[k]`.
    pub state: Option<usize>,
    /// This variable is the time derivative of the continuous state `x[k]`.
    pub derivative: Option<usize>,
}

/// The default of `initial` for a causality/variability combination (FMI 2.0, table in
/// section 2.2.7); `None` where the standard defines no `initial` (inputs, independent).
pub fn default_initial(causality: Causality, variability: Variability) -> Option<Initial> {
    use Causality as C;
    use Variability as V;
    match (causality, variability) {
        (C::Parameter, _) => Some(Initial::Exact),
        (C::CalculatedParameter, _) => Some(Initial::Calculated),
        (C::Input | C::Independent, _) => None,
        (C::Output | C::Local, V::Constant) => Some(Initial::Exact),
        (C::Output | C::Local, _) => Some(Initial::Calculated),
    }
}

impl VarInfo {
    fn new(v: &Variable, vr: u32, state: Option<usize>, derivative: Option<usize>) -> Self {
        VarInfo {
            name: v.name.clone(),
            vr,
            model_vr: v.vr,
            ty: v.ty,
            causality: v.causality,
            variability: v.variability,
            initial: v.initial.or(default_initial(v.causality, v.variability)),
            min: v.min,
            max: v.max,
            state,
            derivative,
        }
    }

    /// The refusal of a set that the state machine does not allow for this variable.
    pub fn not_settable(&self, mode: impl fmt::Display) -> String {
        let initial = match self.initial {
            Some(i) => format!(", initial {i:?}"),
            None => String::new(),
        };
        format!(
            "variable \"{}\" (vr {}) cannot be set in state {mode} (causality {:?}, variability {:?}{initial})",
            self.name, self.vr, self.causality, self.variability
        )
    }

    pub fn check_real(&self, value: f64) -> Result<(), String> {
        if !value.is_finite() {
            return Err(format!(
                "value {value} for \"{}\" (vr {}) is not finite",
                self.name, self.vr
            ));
        }
        self.check_bounds(value)
    }

    pub fn check_bounds(&self, value: f64) -> Result<(), String> {
        if let Some(min) = self.min.filter(|&min| value < min) {
            return Err(format!(
                "value {value} for \"{}\" (vr {}) is below its min {min}",
                self.name, self.vr
            ));
        }
        if let Some(max) = self.max.filter(|&max| value > max) {
            return Err(format!(
                "value {value} for \"{}\" (vr {}) is above its max {max}",
                self.name, self.vr
            ));
        }
        Ok(())
    }
}

pub struct Instance<S> {
    pub factory: std::sync::Arc<dyn ModelFactory>,
    pub guid: String,
    pub name: String,
    pub model: Box<dyn Model>,
    pub logger: Logger,
    pub interface: Interface,
    pub mode: S,
    pub time: f64,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
    pub resource_location: Option<PathBuf>,
    pub visible: bool,
    /// One per variable of the description, in its order.
    vars: Vec<VarInfo>,
    /// Per base type, by value reference (in this FMI version): the index in `vars`, or
    /// `usize::MAX`. A table, not a map: every get and set looks each value reference up.
    by_vr: [Vec<usize>; VarType::COUNT],
    /// Keeps the strings returned by fmi*GetString alive until the next call.
    pub string_buffer: Vec<CString>,
    /// Model Exchange: the nominal of every continuous state, in the order of `x`.
    pub nominals: Vec<f64>,
    /// Model Exchange: the names of the continuous states, in the order of `x`.
    pub state_names: Vec<String>,
    /// Model Exchange: scratch for a state vector (a set of one state variable).
    pub x: Vec<f64>,
    /// Model Exchange: the earliest time the importer may set (the last completed
    /// integrator step or event).
    pub time_floor: f64,
    /// FMI 3.0: the time of the last completed integrator step (the floor is the one before).
    pub last_step_time: f64,
    /// Scratch of the partial-derivative functions (kept to allocate only on the first call).
    pub partials: PartialsScratch,
}

/// The model's value references of a partial-derivative call and one column of the Jacobian
/// (the adjoint's).
#[derive(Default)]
pub struct PartialsScratch {
    pub unknowns: Vec<u32>,
    pub knowns: Vec<u32>,
    pub column: Vec<f64>,
}

impl<S: Mode> Instance<S> {
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        factory: std::sync::Arc<dyn ModelFactory>,
        mut model: Box<dyn Model>,
        interface: Interface,
        guid: String,
        name: String,
        resource_location: Option<PathBuf>,
        visible: bool,
        logger: Logger,
    ) -> Self {
        let description = factory.description();
        let states = description.continuous_states();
        let state_of = |i: usize| states.iter().position(|&(s, _)| s == i);
        let derivative_of = |i: usize| states.iter().position(|&(_, d)| d == i);
        let vars: Vec<VarInfo> = description
            .variables
            .iter()
            .enumerate()
            .map(|(i, v)| {
                let vr = S::Version::value_reference(i, v);
                VarInfo::new(v, vr, state_of(i), derivative_of(i))
            })
            .collect();
        let mut by_vr: [Vec<usize>; VarType::COUNT] = Default::default();
        for (i, info) in vars.iter().enumerate() {
            let table = &mut by_vr[info.ty.index()];
            let vr = info.vr as usize;
            if table.len() <= vr {
                table.resize(vr + 1, usize::MAX);
            }
            table[vr] = i;
        }
        let nominals = states
            .iter()
            .map(|&(s, _)| description.variables[s].nominal.unwrap_or(1.0))
            .collect();
        let state_names = states
            .iter()
            .map(|&(s, _)| description.variables[s].name.clone())
            .collect();
        model.set_interface(interface);
        Instance {
            factory,
            guid,
            name,
            model,
            logger,
            interface,
            mode: S::INSTANTIATED,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            tolerance: None,
            resource_location,
            visible,
            vars,
            by_vr,
            string_buffer: Vec::new(),
            x: vec![0.0; states.len()],
            nominals,
            state_names,
            time_floor: 0.0,
            last_step_time: 0.0,
            partials: PartialsScratch::default(),
        }
    }

    /// The number of continuous states (Model Exchange).
    pub fn nx(&self) -> usize {
        self.nominals.len()
    }

    /// The variable of this base type with this value reference, or a message that names the
    /// value reference (and the variable of another type that has it, if any).
    pub fn var(&self, ty: VarType, vr: u32) -> Result<&VarInfo, String> {
        let index = |ty: VarType| {
            let i = *self.by_vr[ty.index()].get(vr as usize)?;
            (i != usize::MAX).then_some(i)
        };
        if let Some(i) = index(ty) {
            return Ok(&self.vars[i]);
        }
        let other = [
            VarType::Real,
            VarType::Integer,
            VarType::Boolean,
            VarType::String,
        ]
        .into_iter()
        .filter(|&t| t != ty)
        .find_map(|t| index(t).map(|i| &self.vars[i]));
        Err(match other {
            Some(o) => format!(
                "no {ty:?} variable with value reference {vr} ({vr} is the {:?} variable \"{}\")",
                o.ty, o.name
            ),
            None => format!("no {ty:?} variable with value reference {vr}"),
        })
    }

    /// The variable at this position of the description.
    pub fn var_at(&self, index: usize) -> Option<&VarInfo> {
        self.vars.get(index)
    }

    /// fmi*Reset: a fresh model from the entry, back to instantiated; logging settings stay.
    pub fn reset(&mut self) {
        self.model = self.factory.create();
        self.model.set_interface(self.interface);
        self.mode = S::INSTANTIATED;
        self.time = 0.0;
        self.start_time = 0.0;
        self.stop_time = None;
        self.tolerance = None;
        self.time_floor = 0.0;
        self.last_step_time = 0.0;
        self.string_buffer.clear();
    }

    fn layer_state(&self) -> LayerState {
        LayerState {
            mode: self.mode.code(),
            time: self.time,
            start_time: self.start_time,
            stop_time: self.stop_time,
            tolerance: self.tolerance,
        }
    }

    /// The complete state as framed bytes.
    pub fn snapshot(&mut self) -> Vec<u8> {
        fmu_state::encode(&self.guid, &self.layer_state(), &self.model.save_state())
    }

    /// Check a frame completely without touching the instance; the mode it was saved in.
    fn check(&self, bytes: &[u8]) -> Result<(S, LayerState), String> {
        let (layer, _) = fmu_state::decode(&self.guid, bytes)?;
        let mode = S::from_code(layer.mode).ok_or_else(|| {
            format!(
                "FMU state has mode code {}, which is no state of this {} instance (saved by another FMI version?)",
                layer.mode,
                S::Version::NAME
            )
        })?;
        if !mode.possible(self.interface) {
            return Err(format!(
                "FMU state in state {mode} cannot be restored into a {} instance",
                self.interface.name()
            ));
        }
        Ok((mode, layer))
    }

    /// Restore from framed bytes; everything is checked before anything changes (the model
    /// promises all-or-nothing in `restore_state`, and the layer part is applied last).
    pub fn restore(&mut self, bytes: &[u8]) -> Result<(), String> {
        let (mode, layer) = self.check(bytes)?;
        let (_, model_bytes) = fmu_state::decode(&self.guid, bytes)?;
        self.model.restore_state(model_bytes)?;
        self.mode = mode;
        self.time = layer.time;
        self.start_time = layer.start_time;
        self.stop_time = layer.stop_time;
        self.tolerance = layer.tolerance;
        self.time_floor = layer.time;
        self.last_step_time = layer.time;
        Ok(())
    }

    /// Validate a frame without touching the instance (fmi*DeserializeFMUstate).
    pub fn check_frame(&self, bytes: &[u8]) -> Result<(), String> {
        self.check(bytes).map(|_| ())
    }
}
