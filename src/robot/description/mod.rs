//! A robot's description: what the exporter reads (a URDF file for the mechanical tree plus
//! the robot's keys of a small TOML file for what URDF cannot say) and the check of the
//! normalized robot an FMU carries in its `resources/` and reads back at instantiation.
//!
//! [`load`] turns `ROBOT.toml` + its URDF into a validated [`Robot`]; every refusal is one line
//! naming the file (and line where one is known), the element, the rule and the fix.
//! [`validate_resource`] checks a robot read back from [`RESOURCE_FILE`], naming its entries.
//!
//! URDF rules (docs/design.md §5): the root link is the free-flying base; non-fixed joints must
//! be `revolute` or `continuous` (a revolute joint's `<limit lower upper>` is kept for the
//! planner, whose paths stay within it; the dynamics have no joint stops); `fixed` joints are
//! merged into their parent body, and a fixed leaf at the end of an arm marks its tip (without
//! one the tip is the last link's frame origin). Each arm is a chain starting on the base.
//!
//! Rooms: `user` the robot's TOML keys and loading, `urdf` the merged URDF tree, `assembly`
//! the robot built from both, `names` the refusals' vocabularies, `place` the error locations.
//! Imports the robot core and the parsing crates; no FMI and no FMU settings (those are
//! `crate::models::description`'s).

mod assembly;
mod names;
mod place;
mod urdf;
mod user;

#[cfg(test)]
mod tests;

use std::path::{Path, PathBuf};

use super::Robot;
pub(crate) use place::{Place, toml_error};
pub use user::{UserRobot, load, parse};

/// The file name of the normalized description inside an FMU's `resources/`.
pub const RESOURCE_FILE: &str = "robot.toml";

/// A robot shipped with the project, `robots/<file>`.
pub fn shipped(file: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("robots")
        .join(file)
}

/// Every physical rule on a robot read back from [`RESOURCE_FILE`], its entries named as there.
pub fn validate_resource(robot: &Robot) -> Result<(), String> {
    robot.validate(&names::ResourceNames(robot))
}
