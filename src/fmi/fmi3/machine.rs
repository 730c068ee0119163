//! The FMI 3.0 state machine (standard 3.0.2, sections 3.2 and 4.2: the "Allowed Function
//! Calls" of every state): its modes (Model Exchange and Co-Simulation in one enum: an
//! instance only enters the modes of its interface), the mode lists of the function rules, and
//! which variables `fmi3SetXXX` may set in which mode.
//!
//! An error always ends in Terminated (FMI 3.0 has no error state); an illegal call is an
//! error, so it does too. Configuration, Reconfiguration and Intermediate Update Mode are
//! never entered (no structural parameters, no intermediate update), and neither is Event
//! Mode in Co-Simulation (`hasEventMode="false"`).

use std::fmt;

use crate::fmi::instance::{self, VarInfo};
use crate::fmi::model::{Causality, Initial, Interface, VarType, Variability};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    Instantiated,
    ConfigurationMode,
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    StepMode,
    IntermediateUpdateMode,
    ReconfigurationMode,
    Terminated,
    Fatal,
}

/// Every mode, in the order of their FMU-state codes.
pub const ALL_MODES: [Mode; 10] = [
    Mode::Instantiated,
    Mode::ConfigurationMode,
    Mode::InitializationMode,
    Mode::EventMode,
    Mode::ContinuousTimeMode,
    Mode::StepMode,
    Mode::IntermediateUpdateMode,
    Mode::ReconfigurationMode,
    Mode::Terminated,
    Mode::Fatal,
];

/// FMI 3.0 FMU-state mode codes start here (FMI 2.0's are 0..10).
const CODE_BASE: u8 = 0x30;

impl Mode {
    /// The state's name in the standard.
    pub fn name(self) -> &'static str {
        match self {
            Mode::Instantiated => "Instantiated",
            Mode::ConfigurationMode => "Configuration Mode",
            Mode::InitializationMode => "Initialization Mode",
            Mode::EventMode => "Event Mode",
            Mode::ContinuousTimeMode => "Continuous-Time Mode",
            Mode::StepMode => "Step Mode",
            Mode::IntermediateUpdateMode => "Intermediate Update Mode",
            Mode::ReconfigurationMode => "Reconfiguration Mode",
            Mode::Terminated => "Terminated",
            Mode::Fatal => "fatal",
        }
    }
}

impl fmt::Display for Mode {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl instance::Mode for Mode {
    type Version = super::Fmi3;
    const INSTANTIATED: Self = Mode::Instantiated;
    const FATAL: Self = Mode::Fatal;

    fn after_error(self) -> Self {
        match self {
            Mode::Fatal => Mode::Fatal,
            _ => Mode::Terminated,
        }
    }

    fn code(self) -> u8 {
        CODE_BASE + self as u8
    }

    fn from_code(code: u8) -> Option<Self> {
        ALL_MODES
            .get(code.checked_sub(CODE_BASE)? as usize)
            .copied()
    }

    fn possible(self, interface: Interface) -> bool {
        use Mode::*;
        match self {
            Instantiated | InitializationMode | Terminated => true,
            EventMode | ContinuousTimeMode => interface == Interface::ModelExchange,
            StepMode => interface == Interface::CoSimulation,
            ConfigurationMode | IntermediateUpdateMode | ReconfigurationMode | Fatal => false,
        }
    }
}

use Mode::*;

/// The super state "FMU State Settable" (SetDebugLogging, Reset, the FMU-state functions):
/// Instantiated, Initialization Mode, Initialized (Event, Continuous-Time, Step Mode) and
/// Terminated.
pub const SETTABLE_FMU_STATE: &[Mode] = &[
    Instantiated,
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    StepMode,
    Terminated,
];
/// fmi3GetXXX: Instantiated (start values), Initialization, Event, Continuous-Time and Step
/// Mode, Terminated.
pub const GET_VALUES: &[Mode] = SETTABLE_FMU_STATE;
/// fmi3SetXXX: every mode but Terminated (the conditions decide per variable).
pub const SET_VALUES: &[Mode] = &[
    Instantiated,
    ConfigurationMode,
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    StepMode,
    IntermediateUpdateMode,
    ReconfigurationMode,
];
/// Initialized: Event, Continuous-Time and Step Mode.
pub const INITIALIZED: &[Mode] = &[EventMode, ContinuousTimeMode, StepMode];
/// No restriction stated (the variable-dependency functions).
pub const ANY_BUT_FATAL: &[Mode] = &[
    Instantiated,
    ConfigurationMode,
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    StepMode,
    IntermediateUpdateMode,
    ReconfigurationMode,
    Terminated,
];
/// The Model Exchange queries of the model equations.
pub const ME_QUERIES: &[Mode] = &[
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    Terminated,
];

/// May this variable be set in `mode`? (FMI 3.0, 3.2.x / 4.2.x conditions: Instantiated —
/// not constant and initial exact or approx, inputs included (their default initial is
/// exact); Initialization Mode — not constant and initial exact, inputs included; Event Mode
/// — inputs, tunable parameters and (Model Exchange) continuous-time states; Continuous-Time
/// Mode — continuous inputs and continuous-time states; Step Mode — inputs and tunable
/// parameters; never in Terminated. Configuration and Reconfiguration Mode would take
/// structural parameters, of which this FMU has none.)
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
        EventMode => input || tunable || info.state.is_some(),
        ContinuousTimeMode => {
            (input && info.variability == Variability::Continuous && info.ty == VarType::Real)
                || info.state.is_some()
        }
        StepMode => input || tunable,
        _ => false,
    }
}
