//! The FMU settings' keys of a user's `ROBOT.toml` (`model`, `description`, `[servo]`,
//! `[solver]`, `[experiment]`, `[planner]`). The robot's keys are `robot::description`'s; they
//! are named here too so that a key neither knows is refused. Imports the settings' types.

use serde::Deserialize;
use serde::de::IgnoredAny;

use super::planner::UserPlanner;
use super::settings::{Experiment, Servo, Solver};

/// `ROBOT.toml` as written by a user (see the README's "Export your own robot"), read for the
/// FMU settings; `_`-fields are the robot's, read by `robot::description`.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct UserSettings {
    pub model: String,
    #[serde(rename = "urdf")]
    _urdf: IgnoredAny,
    #[serde(default)]
    pub description: Option<String>,
    /// Arm name → its first joint; the names become the arms' FMI variable prefixes.
    pub arms: toml::Table,
    #[serde(default, rename = "motor")]
    _motor: IgnoredAny,
    #[serde(default, rename = "joint")]
    _joint: IgnoredAny,
    #[serde(default)]
    pub servo: Servo,
    #[serde(default)]
    pub solver: Solver,
    #[serde(default)]
    pub experiment: Experiment,
    #[serde(default)]
    pub planner: Option<UserPlanner>,
}
