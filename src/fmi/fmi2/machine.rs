//! The FMI 2.0 state machine: its modes (Co-Simulation, standard section 4.2.4, and Model
//! Exchange, 3.2.3, in one enum: an instance only enters the modes of its interface), the
//! function rules built from them, and which variables `fmi2SetXXX` may set in which mode.

use std::fmt;

use crate::fmi::instance::{self, VarInfo};
use crate::fmi::model::{Causality, Initial, Interface, VarType, Variability};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    Instantiated,
    InitializationMode,
    StepComplete,
    /// Never entered: fmi2DoStep is synchronous. Kept so the rules read like the standard.
    StepInProgress,
    /// Never entered: no step returns fmi2Discard.
    StepFailed,
    /// Never entered: there is nothing to cancel.
    StepCanceled,
    Terminated,
    Error,
    Fatal,
    /// Model Exchange.
    EventMode,
    /// Model Exchange.
    ContinuousTimeMode,
}

/// Every mode, in the order of their FMU-state codes.
pub const ALL_MODES: [Mode; 11] = [
    Mode::Instantiated,
    Mode::InitializationMode,
    Mode::StepComplete,
    Mode::StepInProgress,
    Mode::StepFailed,
    Mode::StepCanceled,
    Mode::Terminated,
    Mode::Error,
    Mode::Fatal,
    Mode::EventMode,
    Mode::ContinuousTimeMode,
];

impl Mode {
    /// The state's name in the standard's tables.
    pub fn name(self) -> &'static str {
        match self {
            Mode::Instantiated => "instantiated",
            Mode::InitializationMode => "initializationMode",
            Mode::StepComplete => "stepComplete",
            Mode::StepInProgress => "stepInProgress",
            Mode::StepFailed => "stepFailed",
            Mode::StepCanceled => "stepCanceled",
            Mode::Terminated => "terminated",
            Mode::Error => "error",
            Mode::Fatal => "fatal",
            Mode::EventMode => "eventMode",
            Mode::ContinuousTimeMode => "continuousTimeMode",
        }
    }
}

impl fmt::Display for Mode {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl instance::Mode for Mode {
    type Version = super::Fmi2;
    const INSTANTIATED: Self = Mode::Instantiated;
    const FATAL: Self = Mode::Fatal;

    fn after_error(self) -> Self {
        match self {
            Mode::Fatal => Mode::Fatal,
            _ => Mode::Error,
        }
    }

    /// The position in [`ALL_MODES`]: the Co-Simulation codes 0..8 are those of the FMU-state
    /// format before Model Exchange existed.
    fn code(self) -> u8 {
        self as u8
    }

    fn from_code(code: u8) -> Option<Self> {
        ALL_MODES.get(code as usize).copied()
    }

    fn possible(self, interface: Interface) -> bool {
        use Mode::*;
        match self {
            Instantiated | InitializationMode | Terminated | Error => true,
            StepComplete | StepFailed | StepCanceled => interface == Interface::CoSimulation,
            EventMode | ContinuousTimeMode => interface == Interface::ModelExchange,
            StepInProgress | Fatal => false,
        }
    }
}

use Mode::*;

/// Every mode but fatal (and stepInProgress, outside "modelSetableFMUstate").
pub const SETTABLE_FMU_STATE: &[Mode] = &[
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
    EventMode,
    ContinuousTimeMode,
];
pub const ANY_BUT_FATAL: &[Mode] = &[
    Instantiated,
    InitializationMode,
    StepComplete,
    StepInProgress,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
    EventMode,
    ContinuousTimeMode,
];
/// fmi2GetXXX: the CS table's cells 2, x, 8, 7, x, 7 and the ME table's 2, x, x, x, 7.
pub const GET_VALUES: &[Mode] = &[
    InitializationMode,
    StepComplete,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
    EventMode,
    ContinuousTimeMode,
];
/// fmi2SetReal: instantiated (1), initializationMode (3), stepComplete (6), eventMode (4),
/// continuousTimeMode (5).
pub const SET_REAL: &[Mode] = &[
    Instantiated,
    InitializationMode,
    StepComplete,
    EventMode,
    ContinuousTimeMode,
];
/// fmi2SetInteger/Boolean/String: as SetReal but not in continuousTimeMode.
pub const SET_OTHER: &[Mode] = &[Instantiated, InitializationMode, StepComplete, EventMode];
/// The Model Exchange queries of the model equations (Initialization, Event, Continuous-Time
/// Mode, terminated, error).
pub const ME_QUERIES: &[Mode] = &[
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    Terminated,
    Error,
];

/// May this variable be set in `mode`? (FMI 2.0 calling-sequence tables, fmi2SetXXX
/// conditions: instantiated 1 — not constant and initial exact/approx, or an input (accepted
/// as importers do it); initializationMode 3 — not constant and initial exact, or an input;
/// stepComplete 6 and eventMode 4 — inputs and tunable parameters; continuousTimeMode 5 —
/// continuous Real inputs and continuous-time states.)
pub fn settable(info: &VarInfo, mode: Mode) -> bool {
    let input = info.causality == Causality::Input;
    let not_constant = info.variability != Variability::Constant;
    let tunable =
        info.causality == Causality::Parameter && info.variability == Variability::Tunable;
    match mode {
        Instantiated => {
            not_constant
                && (matches!(info.initial, Some(Initial::Exact | Initial::Approx)) || input)
        }
        InitializationMode => not_constant && (info.initial == Some(Initial::Exact) || input),
        StepComplete | EventMode => input || tunable,
        ContinuousTimeMode => {
            (input && info.variability == Variability::Continuous && info.ty == VarType::Real)
                || info.state.is_some()
        }
        _ => false,
    }
}
