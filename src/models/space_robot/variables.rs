//! Every variable of the robot FMU, in the order of their value references, as tables written
//! once: where the planar and the 3D FMU differ, a row says for which it is declared and with
//! which description ([`Texts`]). The names the tables give are also the names the simulator's
//! refusals use ([`VariableNames`]). Imports the model (`super`), `robot_parameters`, the
//! dynamics' signal types and the FMI declarations.

use super::exchange::StateMap;
use super::{DRIVE_SERVO, DRIVE_VOLTAGE, SpaceRobot};
use crate::dynamics::{
    BasePose, Input, JointOutputs, Outputs, Setting, Signal, SignalNames, StateLayout, TipOutputs,
};
use crate::fmi::Declaration;
use crate::models::general_planner::joint_variable;
use crate::models::robot_parameters;
use crate::robot::Robot;

type D = Declaration<SpaceRobot>;

/// A variable's description on a planar and on a 3D robot, `[planar, spatial]`; `None`: not
/// declared on that kind of robot.
type Texts = [Option<&'static str>; 2];

const fn both(text: &'static str) -> Texts {
    [Some(text), Some(text)]
}
const fn planar(text: &'static str) -> Texts {
    [Some(text), None]
}
const fn spatial(text: &'static str) -> Texts {
    [None, Some(text)]
}
const fn each(planar: &'static str, spatial: &'static str) -> Texts {
    [Some(planar), Some(spatial)]
}

/// The description of a row on this kind of robot, if the row is declared on it.
fn text(texts: Texts, planar: bool) -> Option<&'static str> {
    texts[usize::from(!planar)]
}

/// The key of a joint's angle, `<arm>.q[i]` (its start value and output).
const ANGLE: &str = "q";
const RATE: &str = "dq";
/// The lock parameters' key (declared by `robot_parameters::locks`).
const LOCK: &str = "lock";

type SettingField = fn(&mut SpaceRobot) -> &mut f64;

/// The settings of the simulator: name, unit, description.
const SETTINGS: [(Setting, &str, &str, &str, SettingField); 7] = [
    (
        Setting::Kp,
        "servo.kp",
        "1/s2",
        "servo position gain",
        |m| &mut m.gains.kp,
    ),
    (Setting::Kd, "servo.kd", "1/s", "servo rate gain", |m| {
        &mut m.gains.kd
    }),
    (
        Setting::CurrentGain,
        "servo.kc",
        "1/s",
        "servo current-loop bandwidth: V = R i_d + K N dq + L kc (i_d - i)",
        |m| &mut m.gains.current_gain,
    ),
    (
        Setting::VMax,
        "V_max",
        "V",
        "motor voltage limit (servo drive)",
        |m| &mut m.gains.v_max,
    ),
    (
        Setting::ReferenceTolerance,
        "servo.ref_tol",
        "1",
        "servo: new references that part from the extrapolation of those in use by at most ref_tol (1 rad + |q_ref|) over 4 ms continue the integrator's step; 0 = only references held bit for bit do",
        |m| &mut m.gains.reference_tolerance,
    ),
    (
        Setting::Rtol,
        "solver.rtol",
        "1",
        "relative tolerance of the integrator; 0 = the fmi2SetupExperiment tolerance if defined, else 1e-10",
        |m| &mut m.tol.rtol,
    ),
    (
        Setting::Atol,
        "solver.atol",
        "1",
        "absolute tolerance of the integrator (state units)",
        |m| &mut m.tol.atol,
    ),
];

/// The start pose of the base (outputs with initial="exact"): name, unit, description, the
/// part of the pose (position 0..3, ZYX angle 3..6).
const BASE_START: [(&str, &str, Texts, usize); 6] = [
    ("base.x", "m", both("base CM x (inertial)"), 0),
    ("base.y", "m", both("base CM y (inertial)"), 1),
    ("base.z", "m", spatial("base CM z (inertial)"), 2),
    (
        "base.roll",
        "rad",
        spatial("base attitude: roll of the ZYX angles"),
        3,
    ),
    (
        "base.pitch",
        "rad",
        spatial("base attitude: pitch of the ZYX angles"),
        4,
    ),
    (
        "base.theta",
        "rad",
        each(
            "base attitude about z",
            "base attitude: yaw of the ZYX angles (about z)",
        ),
        5,
    ),
];

/// The per-joint inputs, `<arm>.<key>[i]`: key, unit, description.
const INPUTS: [(Input, &str, &str, &str); 6] = [
    (Input::Voltage, "V", "V", "motor voltage (voltage drive)"),
    (
        Input::QRef,
        "q_ref",
        "rad",
        "reference joint angle (servo drive)",
    ),
    (
        Input::DqRef,
        "dq_ref",
        "rad/s",
        "reference joint rate (servo drive)",
    ),
    (
        Input::DdqRef,
        "ddq_ref",
        "rad/s2",
        "reference joint acceleration (servo drive)",
    ),
    (
        Input::DddqRef,
        "dddq_ref",
        "rad/s3",
        "reference joint jerk (servo drive)",
    ),
    (
        Input::DdddqRef,
        "ddddq_ref",
        "rad/s4",
        "reference joint snap (servo drive)",
    ),
];

type Out = fn(&Outputs) -> f64;

/// The outputs of the whole robot: name, unit, descriptions, value.
const SYSTEM: [(&str, &str, Texts, Out); 19] = [
    // planar: base.z is an output (and a Model Exchange state), not a start value
    ("base.z", "m", planar("base CM z (inertial)"), |o| {
        o.base_position.z
    }),
    (
        "base.quaternion.w",
        "1",
        spatial("base attitude quaternion (base to inertial), w"),
        |o| o.base_quaternion[0],
    ),
    (
        "base.quaternion.x",
        "1",
        spatial("base attitude quaternion, x"),
        |o| o.base_quaternion[1],
    ),
    (
        "base.quaternion.y",
        "1",
        spatial("base attitude quaternion, y"),
        |o| o.base_quaternion[2],
    ),
    (
        "base.quaternion.z",
        "1",
        spatial("base attitude quaternion, z"),
        |o| o.base_quaternion[3],
    ),
    (
        "base.omega",
        "rad/s",
        planar("base angular rate about z"),
        |o| o.base_omega.z,
    ),
    (
        "base.omega.x",
        "rad/s",
        spatial("base angular velocity (inertial) x"),
        |o| o.base_omega.x,
    ),
    (
        "base.omega.y",
        "rad/s",
        spatial("base angular velocity (inertial) y"),
        |o| o.base_omega.y,
    ),
    (
        "base.omega.z",
        "rad/s",
        spatial("base angular velocity (inertial) z"),
        |o| o.base_omega.z,
    ),
    ("system.cm.x", "m", both("system CM x"), |o| o.cm.x),
    ("system.cm.y", "m", both("system CM y"), |o| o.cm.y),
    ("system.cm.z", "m", spatial("system CM z"), |o| o.cm.z),
    ("system.p.x", "kg.m/s", both("linear momentum x"), |o| {
        o.momentum.x
    }),
    ("system.p.y", "kg.m/s", both("linear momentum y"), |o| {
        o.momentum.y
    }),
    ("system.p.z", "kg.m/s", spatial("linear momentum z"), |o| {
        o.momentum.z
    }),
    (
        "system.L.x",
        "kg.m2/s",
        spatial("angular momentum about the system CM, rotors included, x"),
        |o| o.angular_momentum.x,
    ),
    (
        "system.L.y",
        "kg.m2/s",
        spatial("angular momentum about the system CM, y"),
        |o| o.angular_momentum.y,
    ),
    (
        "system.L.z",
        "kg.m2/s",
        each(
            "angular momentum about the system CM, rotors included, z",
            "angular momentum about the system CM, z",
        ),
        |o| o.angular_momentum.z,
    ),
    (
        "system.energy",
        "J",
        both("kinetic energy, rotors included"),
        |o| o.energy,
    ),
];

type JointOut = fn(&JointOutputs) -> f64;

/// The per-joint outputs, `<arm>.<key>[i]`: key, unit, descriptions, value.
const JOINT_OUTPUTS: [(&str, &str, Texts, JointOut); 4] = [
    (
        "theta",
        "rad",
        planar("absolute link angle from the inertial x axis"),
        |j| j.theta,
    ),
    ("current", "A", both("armature current"), |j| j.current),
    (
        "torque",
        "N.m",
        both(
            "joint torque on the link (motor through the gear, minus rotor friction; constraint torque when locked)",
        ),
        |j| j.torque,
    ),
    ("voltage", "V", both("voltage applied to the motor"), |j| {
        j.voltage
    }),
];

type TipOut = fn(&TipOutputs) -> f64;

/// The per-arm outputs, `<arm>.<key>`: key, unit, descriptions, value.
const TIPS: [(&str, &str, Texts, TipOut); 6] = [
    (
        "tip.x",
        "m",
        each(
            "tip (distal end of the last link) x",
            "tip (the arm's end point) x, inertial",
        ),
        |t| t.position.x,
    ),
    ("tip.y", "m", both("tip y"), |t| t.position.y),
    ("tip.z", "m", spatial("tip z"), |t| t.position.z),
    ("tip.vx", "m/s", both("tip velocity x"), |t| t.velocity.x),
    ("tip.vy", "m/s", both("tip velocity y"), |t| t.velocity.y),
    ("tip.vz", "m/s", spatial("tip velocity z"), |t| t.velocity.z),
];

/// The Model Exchange states that are no outputs, the attitude quaternion as integrated and
/// the base twist in the base frame: name, unit, description, element of the simulator's
/// state.
const LOCALS: [(&str, &str, &str, usize); 10] = [
    (
        "base.attitude.w",
        "1",
        "base attitude quaternion (base to inertial) as integrated, w (the outputs use it normalized)",
        StateLayout::QUAT,
    ),
    (
        "base.attitude.x",
        "1",
        "base attitude quaternion as integrated, x",
        StateLayout::QUAT + 1,
    ),
    (
        "base.attitude.y",
        "1",
        "base attitude quaternion as integrated, y",
        StateLayout::QUAT + 2,
    ),
    (
        "base.attitude.z",
        "1",
        "base attitude quaternion as integrated, z",
        StateLayout::QUAT + 3,
    ),
    (
        "base.body.omega.x",
        "rad/s",
        "base angular velocity in the base frame, x",
        StateLayout::OMEGA,
    ),
    (
        "base.body.omega.y",
        "rad/s",
        "base angular velocity in the base frame, y",
        StateLayout::OMEGA + 1,
    ),
    (
        "base.body.omega.z",
        "rad/s",
        "base angular velocity in the base frame, z",
        StateLayout::OMEGA + 2,
    ),
    (
        "base.body.v.x",
        "m/s",
        "velocity of the base CM in the base frame, x",
        StateLayout::VEL,
    ),
    (
        "base.body.v.y",
        "m/s",
        "velocity of the base CM in the base frame, y",
        StateLayout::VEL + 1,
    ),
    (
        "base.body.v.z",
        "m/s",
        "velocity of the base CM in the base frame, z",
        StateLayout::VEL + 2,
    ),
];

/// A declaration that is continuous state `index`, if any.
fn state_if(d: D, index: Option<usize>) -> D {
    match index {
        Some(i) => d.state(i),
        None => d,
    }
}

/// Position (0..3) or ZYX angle (3..6) of a base pose.
fn base_pose_part(b: &mut BasePose, k: usize) -> &mut f64 {
    if k < 3 {
        &mut b.position[k]
    } else {
        &mut b.rpy[k - 3]
    }
}

/// How an output is read from the simulator's [`Outputs`]: the one reading its value and its
/// directional derivatives (read from the outputs' tangent) use.
#[derive(Clone, Copy)]
pub(super) enum Reading {
    System(Out),
    Joint(usize, JointOut),
    Tip(usize, TipOut),
    /// Position (0..3) or ZYX angle (3..6) of the base pose.
    Pose(usize),
}

impl Reading {
    pub fn read(self, o: &Outputs) -> f64 {
        match self {
            Reading::System(read) => read(o),
            Reading::Joint(k, read) => read(&o.joints[k]),
            Reading::Tip(a, read) => read(&o.tips[a]),
            Reading::Pose(k) => match k {
                0..=2 => o.base_position[k],
                3 => o.base_roll,
                4 => o.base_pitch,
                _ => o.base_theta,
            },
        }
    }
}

/// What an input or output is to the simulator.
#[derive(Clone, Copy)]
pub(super) enum Role {
    Input(Input, usize),
    Output(Reading),
}

/// The robot FMU's variables, and by name what each input and output is to the simulator.
pub(super) struct Tables {
    pub variables: Vec<D>,
    pub roles: Vec<(String, Role)>,
}

impl Tables {
    fn push(&mut self, d: D) {
        self.variables.push(d);
    }

    fn extend(&mut self, ds: impl IntoIterator<Item = D>) {
        self.variables.extend(ds);
    }

    /// Declares `d`, an input or output that is `role`.
    fn with_role(&mut self, d: D, role: Role) {
        self.roles.push((d.name.clone(), role));
        self.variables.push(d);
    }

    fn output(&mut self, d: D, reading: Reading) {
        self.with_role(d, Role::Output(reading));
    }
}

/// An output read by `reading`.
fn output(name: impl Into<String>, reading: Reading) -> D {
    D::output(name, move |m: &mut SpaceRobot| {
        Ok(reading.read(m.outputs()?))
    })
}

fn robot(m: &mut SpaceRobot) -> &mut Robot {
    &mut m.robot
}

/// Every variable of the robot FMU, in the order of their value references.
pub(super) fn declarations(robot_desc: &Robot) -> Tables {
    let planar = robot_desc.is_planar();
    let n = robot_desc.joints().count();
    let layout = StateLayout::of(n);
    let locks: Vec<bool> = robot_desc.joints().map(|j| j.lock).collect();
    let states = StateMap::new(layout, &locks);
    let joint = |k: usize, key: &str| joint_variable(robot_desc, k, key);
    let mut v = Tables {
        variables: Vec::new(),
        roles: Vec::new(),
    };

    // Parameters.
    v.extend(robot_parameters::inertial(robot_desc, robot));
    v.extend(robot_parameters::mounts(robot_desc, robot));
    v.extend(robot_parameters::motors(
        robot_desc,
        robot,
        robot_parameters::MOTOR,
    ));
    v.extend(robot_parameters::locks(robot_desc, robot));
    v.push(
        D::parameter("drive", |m: &mut SpaceRobot| &mut m.drive)
            .describe(
                "1 = voltage drive (inputs V), 2 = servo drive (inputs q_ref, dq_ref, ddq_ref)",
            )
            .min(DRIVE_VOLTAGE as f64)
            .max(DRIVE_SERVO as f64),
    );
    for (_, name, unit, text, field) in SETTINGS {
        v.push(D::parameter(name, field).unit(unit).describe(text).min(0.0));
    }

    // Start state (outputs with initial="exact").
    for (name, unit, texts, k) in BASE_START {
        let Some(text) = text(texts, planar) else {
            continue;
        };
        let reading = Reading::Pose(k);
        let d = D::start_output(
            name,
            move |m: &mut SpaceRobot| base_pose_part(&mut m.start.base, k),
            move |m: &mut SpaceRobot| Ok(reading.read(m.outputs()?)),
        )
        .unit(unit)
        .describe(text);
        let element = (k < 3).then_some(StateLayout::POS + k);
        v.output(
            state_if(d, element.and_then(|i| states.state_of(i))),
            reading,
        );
    }
    for k in 0..n {
        let reading = Reading::Joint(k, |j| j.q);
        let d = D::start_output(
            joint(k, ANGLE),
            move |m: &mut SpaceRobot| &mut m.start.q[k],
            move |m: &mut SpaceRobot| Ok(reading.read(m.outputs()?)),
        )
        .unit("rad")
        .describe(if planar {
            "joint angle: link 1 to the base x axis, link 2 to link 1 (the URDF joint's coordinate)"
        } else {
            "joint angle (the URDF joint's coordinate)"
        });
        v.output(state_if(d, states.state_of(layout.q() + k)), reading);
    }
    for k in 0..n {
        let reading = Reading::Joint(k, |j| j.dq);
        let d = D::start_output(
            joint(k, RATE),
            move |m: &mut SpaceRobot| &mut m.start.dq[k],
            move |m: &mut SpaceRobot| Ok(reading.read(m.outputs()?)),
        )
        .unit("rad/s")
        .describe("joint rate");
        v.output(state_if(d, states.state_of(layout.dq() + k)), reading);
    }

    // Inputs.
    for (input, key, unit, text) in INPUTS {
        for k in 0..n {
            let d = D::input(joint(k, key), move |m: &mut SpaceRobot| {
                &mut m.inputs.signal_mut(input)[k]
            });
            v.with_role(d.unit(unit).describe(text), Role::Input(input, k));
        }
    }

    // Outputs.
    for (name, unit, texts, read) in SYSTEM {
        let Some(text) = text(texts, planar) else {
            continue;
        };
        let reading = Reading::System(read);
        let d = output(name, reading).unit(unit).describe(text);
        let element = (name == "base.z").then_some(StateLayout::POS + 2);
        v.output(
            state_if(d, element.and_then(|i| states.state_of(i))),
            reading,
        );
    }
    for (key, unit, texts, read) in JOINT_OUTPUTS {
        let Some(text) = text(texts, planar) else {
            continue;
        };
        for k in 0..n {
            let reading = Reading::Joint(k, read);
            let mut d = output(joint(k, key), reading).unit(unit).describe(text);
            // The applied voltage is computed from the inputs at the communication point
            // (servo: from every joint's references): direct feedthrough.
            if key == "voltage" {
                d = d.feedthrough();
            }
            if key == "current" {
                d = state_if(d, states.state_of(layout.current() + k));
            }
            v.output(d, reading);
        }
    }
    for (a, arm) in robot_desc.arms.iter().enumerate() {
        for (key, unit, texts, read) in TIPS {
            let Some(text) = text(texts, planar) else {
                continue;
            };
            let reading = Reading::Tip(a, read);
            let d = output(format!("{}.{key}", arm.name), reading);
            v.output(d.unit(unit).describe(text), reading);
        }
    }

    for (name, unit, text, element) in LOCALS {
        let index = states
            .state_of(element)
            .expect("the base is in every state vector");
        v.push(
            D::local(name, move |m: &mut SpaceRobot| m.state_x(element))
                .unit(unit)
                .describe(text)
                .state(index),
        );
    }
    v
}

/// The simulator's quantities by the variable names of these tables (for its refusals).
pub(super) struct VariableNames<'a>(pub &'a Robot);

impl SignalNames for VariableNames<'_> {
    fn name(&self, signal: Signal) -> String {
        let joint = |k: usize, key: &str| joint_variable(self.0, k, key);
        let input_key = |input: Input| {
            INPUTS
                .iter()
                .find(|row| row.0 == input)
                .map(|row| row.1)
                .expect("every input is declared")
        };
        match signal {
            Signal::StartAngle(k) => joint(k, ANGLE),
            Signal::StartRate(k) => joint(k, RATE),
            Signal::Lock(k) => joint(k, LOCK),
            Signal::Input(input, k) => joint(k, input_key(input)),
            Signal::Inputs(input) => input_key(input).to_string(),
            Signal::Setting(setting) => SETTINGS
                .iter()
                .find(|row| row.0 == setting)
                .map(|row| row.1)
                .expect("every setting is declared")
                .to_string(),
        }
    }
}
