//! Why the simulator refuses a configuration, a start state, its inputs or a state, as data:
//! joints by their index in the per-joint slices, quantities as [`Signal`]s. A wrapper words a
//! [`SimError`] with its own names through [`SignalNames`] (an FMU with its variable names);
//! `Display` uses the simulator's field names ([`FieldNames`]). Imports only `signals`.

use std::fmt;

use super::signals::Input;

/// A setting [`Simulator::new`](super::Simulator::new) checks.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Setting {
    Kp,
    Kd,
    CurrentGain,
    VMax,
    Rtol,
    Atol,
    ReferenceTolerance,
}

impl Setting {
    /// The rule the setting's value must keep (besides being finite).
    fn rule(self) -> &'static str {
        match self {
            Setting::Kp | Setting::Kd | Setting::CurrentGain | Setting::ReferenceTolerance => {
                ">= 0"
            }
            Setting::VMax | Setting::Rtol | Setting::Atol => "> 0",
        }
    }
}

/// A quantity a refusal names; joints by index (arm order, then joint order).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Signal {
    StartAngle(usize),
    StartRate(usize),
    Lock(usize),
    /// One joint's entry of an input.
    Input(Input, usize),
    /// An input as a whole (all joints).
    Inputs(Input),
    Setting(Setting),
}

/// How messages name a [`Signal`]: an FMU names its variables.
pub trait SignalNames {
    fn name(&self, signal: Signal) -> String;
}

/// The simulator's own names: the fields of its arguments, joints by slice index (`q[2]`,
/// `voltage[0]`, `kp`).
pub struct FieldNames;

impl SignalNames for FieldNames {
    fn name(&self, signal: Signal) -> String {
        match signal {
            Signal::StartAngle(k) => format!("q[{k}]"),
            Signal::StartRate(k) => format!("dq[{k}]"),
            Signal::Lock(k) => format!("lock[{k}]"),
            Signal::Input(input, k) => format!("{}[{k}]", input.field()),
            Signal::Inputs(input) => input.field().to_string(),
            Signal::Setting(setting) => match setting {
                Setting::Kp => "kp",
                Setting::Kd => "kd",
                Setting::CurrentGain => "current_gain",
                Setting::VMax => "v_max",
                Setting::Rtol => "rtol",
                Setting::Atol => "atol",
                Setting::ReferenceTolerance => "reference_tolerance",
            }
            .to_string(),
        }
    }
}

/// A refusal or failure of the [`Simulator`](super::Simulator).
#[derive(Clone, Debug, PartialEq)]
pub enum SimError {
    /// `Robot::validate` refused the robot (worded with the robot's joint names).
    Robot(String),
    /// A gain or tolerance that is not finite or breaks its rule.
    Setting {
        setting: Setting,
        value: f64,
    },
    /// `initial_state` got `angles` and `rates` values for `joints` joints.
    StartLengths {
        joints: usize,
        angles: usize,
        rates: usize,
    },
    /// A component of the base start pose is not finite.
    StartPose(f64),
    /// A start angle or rate, or an input entry, is not finite.
    NotFinite {
        signal: Signal,
        value: f64,
    },
    /// A locked joint's start rate is not zero.
    LockedJointMoves {
        joint: usize,
        rate: f64,
    },
    InputLength {
        input: Input,
        joints: usize,
        got: usize,
    },
    /// The inputs' age is negative or not finite.
    InputAge(f64),
    /// The state's vectors do not fit this simulator (restored for another robot, say).
    ForeignState,
    /// Element `index` of the state vector is not finite.
    StateNotFinite {
        index: usize,
        value: f64,
    },
    YawBranchNotFinite,
    /// `rhs` got vectors not of the state's length.
    RhsLength(usize),
    /// `advance` got a non-finite `t` or a non-positive `h`.
    StepArguments {
        t: f64,
        h: f64,
    },
    /// The dynamics or the integrator failed (a singular inertia, a step size underflow, ...);
    /// no variable to name.
    Numerical(String),
}

impl SimError {
    /// The error as a message, `names` naming its signals.
    pub fn message(&self, names: &dyn SignalNames) -> String {
        match self {
            SimError::Robot(m) | SimError::Numerical(m) => m.clone(),
            SimError::Setting { setting, value } => format!(
                "{} = {value}: must be finite and {}",
                names.name(Signal::Setting(*setting)),
                setting.rule()
            ),
            SimError::StartLengths {
                joints,
                angles,
                rates,
            } => format!(
                "initial_state: {joints} joint angles and rates expected, got {angles} and {rates}"
            ),
            SimError::StartPose(v) => format!("base start pose {v}: must be finite"),
            SimError::NotFinite { signal, value } => {
                format!("{} = {value}: must be finite", names.name(*signal))
            }
            SimError::LockedJointMoves { joint, rate } => format!(
                "{} = {rate}: a locked joint ({}) must start at rest",
                names.name(Signal::StartRate(*joint)),
                names.name(Signal::Lock(*joint))
            ),
            SimError::InputLength { input, joints, got } => format!(
                "{}: {joints} values expected, got {got}",
                names.name(Signal::Inputs(*input))
            ),
            SimError::InputAge(age) => format!("inputs age = {age}: must be finite and >= 0"),
            SimError::ForeignState => "state does not belong to this robot".to_string(),
            SimError::StateNotFinite { index, value } => {
                format!("state[{}] = {value}: must be finite", index + 1)
            }
            SimError::YawBranchNotFinite => "state: non-finite yaw branch".to_string(),
            SimError::RhsLength(len) => format!("rhs: state vectors of length {len} expected"),
            SimError::StepArguments { t, h } => {
                format!("advance: t = {t}, h = {h}: need finite t and h > 0")
            }
        }
    }
}

impl fmt::Display for SimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message(&FieldNames))
    }
}

impl std::error::Error for SimError {}
