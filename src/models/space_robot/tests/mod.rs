//! Unit tests of the robot FMU's model below the FMI functions: the Model Exchange derivatives
//! against the simulator's right-hand side, the FMU state's round trip, the refusals' names.

mod fmu_state;
mod messages;
mod model_exchange;
mod partials;

use super::*;
use crate::fmi::{Model, Variable};
use crate::models::description::load;
use crate::robot::description::shipped;

fn shipped_robot(file: &str) -> RobotDescription {
    load(&shipped(file)).expect("a shipped robot loads")
}

/// The paper robot (planar), the 3D example, and the 3D example with its second joint locked
/// (a state vector without that joint's angle and rate).
fn robots() -> Vec<(&'static str, RobotDescription)> {
    let mut locked = shipped_robot("example3d.toml");
    locked.robot.arms[0].joints[1].lock = true;
    vec![
        ("paper", shipped_robot("paper.toml")),
        ("example3d", shipped_robot("example3d.toml")),
        ("example3d, joint 2 locked", locked),
    ]
}

struct Quiet;

impl Log for Quiet {
    fn log(&mut self, _: Severity, _: &str, _: &str) {}
}

fn variable<'a>(variables: &'a [Variable], name: &str) -> &'a Variable {
    variables
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("no variable {name}"))
}

/// `<arm>.<key>[i]` of every joint, in the simulator's joint order.
fn joint_names(robot: &Robot, key: &str) -> Vec<String> {
    robot
        .joint_indices()
        .map(|(a, j)| format!("{}.{key}[{}]", robot.arms[a].name, j + 1))
        .collect()
}

/// An instance of the robot's FMU model in `interface`, with voltages on every joint,
/// initialized.
fn initialized(desc: &RobotDescription, interface: Interface, voltages: &[f64]) -> Box<dyn Model> {
    let factory = factory(desc);
    let variables = &factory.description().variables;
    let mut model = factory.create();
    model.set_interface(interface);
    for (name, &v) in joint_names(&desc.robot, "V").iter().zip(voltages) {
        model.set_real(variable(variables, name).vr, v).unwrap();
    }
    model.setup_experiment(None, 0.0);
    model.exit_initialization(&mut Quiet).unwrap();
    model
}
