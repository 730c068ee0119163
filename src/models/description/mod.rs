//! What an FMU's robot is: the robot (`robot::description`) and the defaults of everything
//! else its FMUs declare (modelIdentifiers, servo, solver, experiment, planner). This is the
//! normalized description the exporter writes into every FMU's `resources/robot.toml` and
//! the FMUs read back at instantiation.
//!
//! [`load`] reads a user's `ROBOT.toml`: its FMU settings here (`user`, `settings`,
//! `planner`), its robot through `robot::description`. Names that become FMI names (arms,
//! modelIdentifiers) are checked here (`identifiers`). Imports the robot core.

mod identifiers;
mod planner;
mod settings;
mod user;

#[cfg(test)]
mod tests;

use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::robot::Robot;
use crate::robot::description::{self as robot_description, Place, RESOURCE_FILE, toml_error};
pub use planner::{DEFAULT_TERMS, Planner};
pub use settings::{DriveKind, Experiment, Servo, Solver};

/// What an FMU's robot is: the robot and the defaults of everything else its FMUs declare.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobotDescription {
    /// modelIdentifier of the robot FMU.
    pub model: String,
    pub description: String,
    pub robot: Robot,
    pub servo: Servo,
    pub solver: Solver,
    pub experiment: Experiment,
    /// The planner FMU, for robots that suit the paper's planner.
    pub planner: Option<Planner>,
}

/// Reads `ROBOT.toml` and the URDF it names; refuses anything the exporter cannot honour,
/// in one line naming the file (and line where one is known), the element, the rule and the
/// fix.
pub fn load(toml_path: &Path) -> Result<RobotDescription, String> {
    let toml_name = toml_path.display().to_string();
    let text =
        std::fs::read_to_string(toml_path).map_err(|e| format!("{toml_name}: cannot read: {e}"))?;
    let user: user::UserSettings =
        toml::from_str(&text).map_err(|e| toml_error(&toml_name, &text, &e))?;
    let settings = Place {
        file: &toml_name,
        text: &text,
    };
    for arm_name in user.arms.keys() {
        identifiers::check_arm_name(arm_name)
            .map_err(|e| format!("{}: {e}", settings.key(arm_name)))?;
    }
    let loaded = robot_description::parse(toml_path, &text)?;
    let robot = loaded.robot;
    let planner = planner::build(user.planner.as_ref(), &user.model, &robot, &settings)?;
    let desc = RobotDescription {
        model: user.model,
        description: user.description.unwrap_or_else(|| {
            format!(
                "Free-flying robot {} ({} arms, {} joints) with armature-controlled DC motors",
                loaded.name,
                robot.arms.len(),
                robot.n_joints()
            )
        }),
        robot,
        servo: user.servo,
        solver: user.solver,
        experiment: user.experiment,
        planner,
    };
    desc.check_settings()
        .map_err(|e| format!("{}: {e}", settings.file))?;
    Ok(desc)
}

impl RobotDescription {
    /// The normalized TOML for `resources/robot.toml`.
    pub fn to_resource(&self) -> String {
        toml::to_string(self).expect("a robot description always serializes")
    }

    /// Reads a normalized description back and checks it.
    pub fn from_resource(text: &str) -> Result<Self, String> {
        let desc: RobotDescription =
            toml::from_str(text).map_err(|e| toml_error(RESOURCE_FILE, text, &e))?;
        desc.check_settings()?;
        robot_description::validate_resource(&desc.robot)?;
        Ok(desc)
    }

    /// The rules on the FMU settings.
    fn check_settings(&self) -> Result<(), String> {
        identifiers::check_identifier("model", &self.model)?;
        settings::check(&self.servo, &self.solver, &self.experiment)?;
        for arm in &self.robot.arms {
            identifiers::check_arm_name(&arm.name)?;
        }
        if let Some(p) = &self.planner {
            planner::check(p, &self.model, &self.robot)?;
        }
        Ok(())
    }
}
