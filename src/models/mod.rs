//! The FMUs this library serves: each declares its variables once and maps them onto a core.
//! The robot FMUs read their robot from the FMU's `resources/robot.toml`.

use std::path::Path;

use crate::fmi::{DefaultExperiment, ModelEntry};
use crate::robot::description::RESOURCE_FILE;
use description::RobotDescription;

pub mod description;
pub mod general_planner;
pub mod oscillator;
pub mod polynomial_planner;
pub mod robot_parameters;
pub mod space_robot;

/// Every model the cdylib serves; fmi2Instantiate and fmi3Instantiate* pick one by GUID.
pub const ALL: &[ModelEntry] = &[
    space_robot::ENTRY,
    polynomial_planner::ENTRY,
    general_planner::ENTRY,
    oscillator::ENTRY,
];

crate::export_fmi2!(crate::models::ALL);
crate::export_fmi3!(crate::models::ALL);

/// The robot description in an FMU's unpacked `resources/` folder.
pub fn robot_description(resources: Option<&Path>) -> Result<RobotDescription, String> {
    let folder = resources.ok_or_else(|| {
        format!(
            "needs resources/{RESOURCE_FILE}, but the importer gave no usable resource location (fmuResourceLocation, resourcePath)"
        )
    })?;
    let path = folder.join(RESOURCE_FILE);
    let text = std::fs::read_to_string(&path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    RobotDescription::from_resource(&text).map_err(|e| format!("{}: {e}", path.display()))
}

/// The description's default experiment.
fn experiment(desc: &RobotDescription) -> DefaultExperiment {
    let e = &desc.experiment;
    DefaultExperiment {
        start_time: e.start,
        stop_time: e.stop,
        tolerance: e.tolerance,
        step_size: e.step,
    }
}

/// The planner FMU of a description: the paper's (`PolynomialPlanner`, planning models 1 to 3)
/// for a robot that suits it, the general planner for every other.
pub fn planner_description(
    desc: &RobotDescription,
) -> Result<crate::fmi::ModelDescription, String> {
    use crate::fmi::ModelFactory;
    match polynomial_planner::factory(desc) {
        Ok(paper) => Ok(paper.description().clone()),
        Err(_) => general_planner::factory(desc).map(|g| g.description().clone()),
    }
}

/// A planner FMU's clock: its outputs are closed-form functions of the time, and the FMU state
/// is the time alone (the plan is rebuilt from the parameters, deterministically).
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub(crate) struct PlanClock {
    pub time: f64,
    /// The model's sample belongs to `time`.
    #[serde(skip)]
    pub fresh: bool,
}

impl PlanClock {
    pub fn set(&mut self, time: f64) {
        self.time = time;
        self.fresh = false;
    }

    /// A communication step, refused before the plan exists.
    pub fn step(&mut self, planned: bool, t: f64, h: f64) -> Result<(), String> {
        if !planned {
            return Err("doStep before initialization".into());
        }
        self.set(t + h);
        Ok(())
    }

    pub fn save(&self) -> Vec<u8> {
        postcard::to_stdvec(self).expect("always serializes")
    }

    pub fn restore(&mut self, bytes: &[u8], model: &str) -> Result<(), String> {
        let restored: PlanClock =
            postcard::from_bytes(bytes).map_err(|e| format!("{model} state: {e}"))?;
        self.set(restored.time);
        Ok(())
    }
}
