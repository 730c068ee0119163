//! One FMU instance: the chosen model, its cached variable table, the FMI 2.0 Co-Simulation
//! state machine, time and experiment settings, and the logger. Everything an instance needs
//! lives here (no global mutable state), so many instances can run in one process, each on
//! whichever thread the importer calls it from.

use std::collections::HashMap;
use std::ffi::CString;
use std::fmt;
use std::path::PathBuf;

use super::log::Logger;
use super::model::*;
use super::state::{self, LayerState};

/// The states of the FMI 2.0 Co-Simulation state machine (standard, section 4.2.4).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum State {
    Instantiated,
    InitializationMode,
    StepComplete,
    /// Never entered: fmi2DoStep is synchronous. Kept so the masks read like the standard.
    StepInProgress,
    /// Never entered: no step returns fmi2Discard.
    StepFailed,
    /// Never entered: there is nothing to cancel.
    StepCanceled,
    Terminated,
    Error,
    Fatal,
}

pub const ALL_STATES: [State; 9] = [
    State::Instantiated,
    State::InitializationMode,
    State::StepComplete,
    State::StepInProgress,
    State::StepFailed,
    State::StepCanceled,
    State::Terminated,
    State::Error,
    State::Fatal,
];

impl State {
    pub fn name(self) -> &'static str {
        match self {
            State::Instantiated => "instantiated",
            State::InitializationMode => "initializationMode",
            State::StepComplete => "stepComplete",
            State::StepInProgress => "stepInProgress",
            State::StepFailed => "stepFailed",
            State::StepCanceled => "stepCanceled",
            State::Terminated => "terminated",
            State::Error => "error",
            State::Fatal => "fatal",
        }
    }

    /// Stable code for the FMU state byte format.
    pub fn code(self) -> u8 {
        ALL_STATES.iter().position(|&s| s == self).expect("listed") as u8
    }

    pub fn from_code(code: u8) -> Option<State> {
        ALL_STATES.get(code as usize).copied()
    }

    const fn bit(self) -> u16 {
        1 << (self as u16)
    }
}

impl fmt::Display for State {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A set of states: the states a function may be called in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct States(u16);

impl States {
    pub const fn of(states: &[State]) -> States {
        let mut bits = 0;
        let mut i = 0;
        while i < states.len() {
            bits |= states[i].bit();
            i += 1;
        }
        States(bits)
    }

    pub const fn contains(self, state: State) -> bool {
        self.0 & state.bit() != 0
    }
}

/// What the layer checks about a variable, cached from the description.
#[derive(Clone, Debug)]
pub struct VarInfo {
    pub name: String,
    pub vr: u32,
    pub ty: VarType,
    pub causality: Causality,
    pub variability: Variability,
    /// The effective `initial`: the given one or the standard's default for the combination.
    pub initial: Option<Initial>,
    pub min: Option<f64>,
    pub max: Option<f64>,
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
    fn new(v: &Variable) -> Self {
        VarInfo {
            name: v.name.clone(),
            vr: v.vr,
            ty: v.ty,
            causality: v.causality,
            variability: v.variability,
            initial: v.initial.or(default_initial(v.causality, v.variability)),
            min: v.min,
            max: v.max,
        }
    }

    /// May this variable be set in `state`? (FMI 2.0 CS calling-sequence table, fmi2SetXXX
    /// conditions: instantiated — not constant and initial exact/approx or an input;
    /// initializationMode — not constant and initial exact or an input; stepComplete —
    /// tunable parameters and inputs.)
    pub fn settable_in(&self, state: State) -> bool {
        let input = self.causality == Causality::Input;
        let not_constant = self.variability != Variability::Constant;
        match state {
            State::Instantiated => {
                not_constant
                    && (matches!(self.initial, Some(Initial::Exact | Initial::Approx)) || input)
            }
            State::InitializationMode => {
                not_constant && (self.initial == Some(Initial::Exact) || input)
            }
            State::StepComplete => {
                input
                    || (self.causality == Causality::Parameter
                        && self.variability == Variability::Tunable)
            }
            _ => false,
        }
    }

    pub fn check_settable(&self, state: State) -> Result<(), String> {
        if self.settable_in(state) {
            return Ok(());
        }
        let initial = match self.initial {
            Some(i) => format!(", initial {i:?}"),
            None => String::new(),
        };
        Err(format!(
            "variable \"{}\" (vr {}) cannot be set in state {state} (causality {:?}, variability {:?}{initial})",
            self.name, self.vr, self.causality, self.variability
        ))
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

pub struct Instance {
    pub factory: std::sync::Arc<dyn ModelFactory>,
    pub guid: String,
    pub name: String,
    pub model: Box<dyn Model>,
    pub logger: Logger,
    pub state: State,
    pub time: f64,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
    pub resource_location: Option<PathBuf>,
    pub visible: bool,
    vars: HashMap<(VarType, u32), VarInfo>,
    /// Keeps the strings returned by fmi2GetString alive until the next call (FMI 2.0).
    pub string_buffer: Vec<CString>,
}

impl Instance {
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        factory: std::sync::Arc<dyn ModelFactory>,
        model: Box<dyn Model>,
        guid: String,
        name: String,
        resource_location: Option<PathBuf>,
        visible: bool,
        logger: Logger,
    ) -> Self {
        let vars = factory
            .description()
            .variables
            .iter()
            .map(|v| ((v.ty, v.vr), VarInfo::new(v)))
            .collect();
        Instance {
            factory,
            guid,
            name,
            model,
            logger,
            state: State::Instantiated,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            tolerance: None,
            resource_location,
            visible,
            vars,
            string_buffer: Vec::new(),
        }
    }

    /// The variable of this base type with this value reference, or a message that names the
    /// value reference (and the variable of another type that has it, if any).
    pub fn var(&self, ty: VarType, vr: u32) -> Result<&VarInfo, String> {
        if let Some(info) = self.vars.get(&(ty, vr)) {
            return Ok(info);
        }
        let other = [
            VarType::Real,
            VarType::Integer,
            VarType::Boolean,
            VarType::String,
        ]
        .into_iter()
        .filter(|&t| t != ty)
        .find_map(|t| self.vars.get(&(t, vr)));
        Err(match other {
            Some(o) => format!(
                "no {ty:?} variable with value reference {vr} ({vr} is the {:?} variable \"{}\")",
                o.ty, o.name
            ),
            None => format!("no {ty:?} variable with value reference {vr}"),
        })
    }

    /// fmi2Reset: a fresh model from the entry, back to instantiated; logging settings stay.
    pub fn reset(&mut self) {
        self.model = self.factory.create();
        self.state = State::Instantiated;
        self.time = 0.0;
        self.start_time = 0.0;
        self.stop_time = None;
        self.tolerance = None;
        self.string_buffer.clear();
    }

    fn layer_state(&self) -> LayerState {
        LayerState {
            state: self.state,
            time: self.time,
            start_time: self.start_time,
            stop_time: self.stop_time,
            tolerance: self.tolerance,
        }
    }

    /// The complete state as framed bytes.
    pub fn snapshot(&mut self) -> Vec<u8> {
        state::encode(&self.guid, &self.layer_state(), &self.model.save_state())
    }

    /// Restore from framed bytes; everything is checked before anything changes (the model
    /// promises all-or-nothing in `restore_state`, and the layer part is applied last).
    pub fn restore(&mut self, bytes: &[u8]) -> Result<(), String> {
        let (layer, model_bytes) = state::decode(&self.guid, bytes)?;
        if matches!(layer.state, State::Fatal | State::StepInProgress) {
            return Err(format!(
                "FMU state in state {} cannot be restored",
                layer.state
            ));
        }
        self.model.restore_state(model_bytes)?;
        self.state = layer.state;
        self.time = layer.time;
        self.start_time = layer.start_time;
        self.stop_time = layer.stop_time;
        self.tolerance = layer.tolerance;
        Ok(())
    }

    /// Validate a frame without touching the instance (fmi2DeSerializeFMUstate).
    pub fn check_frame(&self, bytes: &[u8]) -> Result<(), String> {
        state::decode(&self.guid, bytes).map(|_| ())
    }
}
