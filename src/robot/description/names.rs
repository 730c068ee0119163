//! The `Names` vocabularies of a description: how refusals name a robot quantity in the user's
//! files (URDF element or TOML table, with its line) and in the normalized resource file.
//! Imports the robot's `Names`, the error locations and the URDF tree.

use std::fmt::Write as _;

use super::RESOURCE_FILE;
use super::place::Place;
use super::urdf::Tree;
use crate::robot::{Names, Quantity, Robot};

/// Names in the user's files, for the exporter's refusals.
pub(super) struct FileNames<'a> {
    pub urdf: &'a Place<'a>,
    pub settings: &'a Place<'a>,
    pub tree: &'a Tree,
    pub robot: &'a Robot,
}

impl FileNames<'_> {
    fn link(&self, a: usize, j: usize) -> String {
        let joint = &self.robot.arms[a].joints[j].name;
        let body = self
            .tree
            .joints
            .iter()
            .find(|m| &m.name == joint)
            .map_or(joint.as_str(), |m| {
                self.tree.bodies[m.child_body].link.as_str()
            });
        format!("{}: link {body}", self.urdf.element("link", body))
    }

    fn joint(&self, a: usize, j: usize) -> String {
        let joint = &self.robot.arms[a].joints[j].name;
        format!("{}: joint {joint}", self.urdf.element("joint", joint))
    }
}

impl Names for FileNames<'_> {
    fn name(&self, q: Quantity) -> String {
        let base = &self.tree.bodies[0].link;
        match q {
            Quantity::BaseMass => format!(
                "{}: base link {base}: mass",
                self.urdf.element("link", base)
            ),
            Quantity::BaseInertia => {
                format!(
                    "{}: base link {base}: inertia",
                    self.urdf.element("link", base)
                )
            }
            Quantity::Mount(a) => format!("{}: origin", self.joint(a, 0)),
            Quantity::Origin(a, j) => format!("{}: origin", self.joint(a, j)),
            Quantity::Axis(a, j) => format!("{}: axis", self.joint(a, j)),
            Quantity::LinkMass(a, j) => format!("{}: mass", self.link(a, j)),
            Quantity::LinkCm(a, j) => format!("{}: inertial origin", self.link(a, j)),
            Quantity::LinkInertia(a, j) => format!("{}: inertia", self.link(a, j)),
            Quantity::Motor(a, j, key) => {
                let joint = &self.robot.arms[a].joints[j].name;
                let mut s = self.settings.at(&[&format!("[joint.{joint}]")]);
                if s == self.settings.file {
                    s = self.settings.at(&["[motor]"]);
                }
                let _ = write!(s, ": joint {joint}: motor {key}");
                s
            }
            Quantity::Tip(a) => format!("{}: arm {} tip", self.urdf.file, self.robot.arms[a].name),
            Quantity::StartAngle(a, j) => {
                let joint = &self.robot.arms[a].joints[j].name;
                format!(
                    "{}: [joint.{joint}] q0",
                    self.settings.at(&[&format!("[joint.{joint}]")])
                )
            }
        }
    }

    fn tensor_parts(&self, _: Quantity) -> Vec<String> {
        ["ixx", "iyy", "izz"].map(String::from).to_vec()
    }

    fn hint(&self, quantity: Quantity) -> String {
        match quantity {
            Quantity::LinkMass(..) => " (a massless frame belongs to a fixed joint)".into(),
            _ => String::new(),
        }
    }
}

/// Names in the normalized resource file (messages of an FMU whose resource is bad).
pub(super) struct ResourceNames<'a>(pub &'a Robot);

impl Names for ResourceNames<'_> {
    fn name(&self, q: Quantity) -> String {
        let joint = |a: usize, j: usize| {
            format!(
                "{RESOURCE_FILE}: arm {} joint {}",
                self.0.arms[a].name, self.0.arms[a].joints[j].name
            )
        };
        match q {
            Quantity::BaseMass => format!("{RESOURCE_FILE}: base mass"),
            Quantity::BaseInertia => format!("{RESOURCE_FILE}: base inertia"),
            Quantity::Mount(a) | Quantity::Origin(a, 0) => format!("{} origin", joint(a, 0)),
            Quantity::Origin(a, j) => format!("{} origin", joint(a, j)),
            Quantity::Axis(a, j) => format!("{} axis", joint(a, j)),
            Quantity::LinkMass(a, j) => format!("{} link mass", joint(a, j)),
            Quantity::LinkCm(a, j) => format!("{} link cm", joint(a, j)),
            Quantity::LinkInertia(a, j) => format!("{} link inertia", joint(a, j)),
            Quantity::Motor(a, j, key) => format!("{} motor {key}", joint(a, j)),
            Quantity::Tip(a) => format!("{RESOURCE_FILE}: arm {} tip", self.0.arms[a].name),
            Quantity::StartAngle(a, j) => format!("{} q0", joint(a, j)),
        }
    }

    fn tensor_parts(&self, _: Quantity) -> Vec<String> {
        ["xx", "yy", "zz"].map(String::from).to_vec()
    }
}
