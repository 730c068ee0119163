//! The robot's keys of a user's `ROBOT.toml` (`urdf`, `[arms]`, `[motor]`, `[joint.<name>]`)
//! and loading them with the URDF they name into a validated [`Robot`]. The file's other keys
//! are the FMUs' settings: `crate::models::description` reads them, and refuses unknown keys.
//! Imports the robot, the error locations, the URDF tree, the assembly and the names.

use std::collections::BTreeMap;
use std::path::Path;

use serde::Deserialize;

use super::assembly::assemble;
use super::names::FileNames;
use super::place::{Place, toml_error, xml_error_line};
use super::urdf::Tree;
use crate::robot::Robot;

/// The robot's part of `ROBOT.toml` (see the README's "Export your own robot").
#[derive(Deserialize)]
pub(super) struct RobotKeys {
    pub urdf: String,
    /// Arm name → the URDF joint that starts its chain.
    pub arms: toml::Table,
    #[serde(default)]
    pub motor: MotorSettings,
    #[serde(default)]
    pub joint: BTreeMap<String, JointSettings>,
}

/// Motor constants; `[motor]` gives every joint's, `[joint.<name>]` overrides one joint's.
#[derive(Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(non_snake_case)]
pub(super) struct MotorSettings {
    pub J: Option<f64>,
    pub b: Option<f64>,
    pub K: Option<f64>,
    pub R: Option<f64>,
    pub L: Option<f64>,
    pub N: Option<f64>,
}

/// `[joint.<name>]`: a moving joint's start angle, lock and motor constants.
#[derive(Default, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(non_snake_case)]
pub(super) struct JointSettings {
    pub q0: Option<f64>,
    pub lock: Option<bool>,
    pub J: Option<f64>,
    pub b: Option<f64>,
    pub K: Option<f64>,
    pub R: Option<f64>,
    pub L: Option<f64>,
    pub N: Option<f64>,
}

impl JointSettings {
    pub fn motor(&self) -> MotorSettings {
        MotorSettings {
            J: self.J,
            b: self.b,
            K: self.K,
            R: self.R,
            L: self.L,
            N: self.N,
        }
    }
}

/// The robot of a user's `ROBOT.toml` and its URDF.
#[derive(Clone, Debug, PartialEq)]
pub struct UserRobot {
    pub robot: Robot,
    /// The URDF's `<robot name>`.
    pub name: String,
}

/// Reads `ROBOT.toml` and the URDF it names; refuses anything the exporter cannot honour.
pub fn load(toml_path: &Path) -> Result<UserRobot, String> {
    let text = std::fs::read_to_string(toml_path)
        .map_err(|e| format!("{}: cannot read: {e}", toml_path.display()))?;
    parse(toml_path, &text)
}

/// The robot of `text`, the contents of `toml_path` (its `urdf` key is relative to it).
pub fn parse(toml_path: &Path, text: &str) -> Result<UserRobot, String> {
    let toml_name = toml_path.display().to_string();
    let user: RobotKeys = toml::from_str(text).map_err(|e| toml_error(&toml_name, text, &e))?;
    let settings = Place {
        file: &toml_name,
        text,
    };
    let urdf_path = toml_path
        .parent()
        .unwrap_or(Path::new("."))
        .join(&user.urdf);
    let urdf_name = urdf_path.display().to_string();
    let urdf_text = std::fs::read_to_string(&urdf_path).map_err(|e| {
        format!(
            "{}: urdf = {:?}: cannot read {urdf_name}: {e}",
            settings.key("urdf"),
            user.urdf
        )
    })?;
    let urdf = Place {
        file: &urdf_name,
        text: &urdf_text,
    };
    let parsed = urdf_rs::read_from_string(&urdf_text).map_err(|e| {
        let line = xml_error_line(&urdf_text).map_or(String::new(), |l| format!(":{l}"));
        format!(
            "{urdf_name}{line}: not a valid URDF: {} (the URDF format: http://wiki.ros.org/urdf/XML)",
            e.to_string().replace('\n', " ")
        )
    })?;
    let tree = Tree::new(&parsed, &urdf)?;
    let robot = assemble(&user, &tree, &parsed, &settings, &urdf)?;
    robot.validate(&FileNames {
        urdf: &urdf,
        settings: &settings,
        tree: &tree,
        robot: &robot,
    })?;
    Ok(UserRobot {
        robot,
        name: parsed.name,
    })
}
