//! The robot parameters both FMUs declare, each spelled once: a parameter of SpaceRobot and
//! the same-named parameter of PolynomialPlanner are the same field of [`Robot`].
//!
//! Naming rule (README "Interface"): a planar robot (every joint axis along the base z axis)
//! has docs/design.md §2's names: `base.m`, `base.I.xx|yy|zz`, `<arm>.mount.x|y`, per link
//! `<arm>.m[i]`, `<arm>.a[i]` (x of the next joint, or of the tip, in the link frame),
//! `<arm>.l[i]` (x of the CM in the link frame), `<arm>.I[i]` (the moment about the joint
//! axis through the CM); a 3D robot has the full vectors and tensors: `base.I.xx..yz`,
//! `<arm>.mount.x|y|z|roll|pitch|yaw`, `<arm>.cm[i].x|y|z`, `<arm>.I[i].xx..yz`. Motors
//! `<arm>.motor.J|b|K|R|L|N[i]` and locks `<arm>.lock[i]` for both.

/// Every motor constant.
pub const MOTOR: &[&str] = &["J", "b", "K", "R", "L", "N"];
/// The motor constants that shape the zero-momentum map: the rotor and its gear.
pub const ROTOR: &[&str] = &["J", "N"];

use crate::fmi::{Causality, Declaration};
use crate::robot::{Inertia, Names, Quantity, Robot};

/// A planner's variables: its declarations with the joints named. A planner has no states, its
/// outputs sample the plan at the current time, so each one depends on time itself.
pub fn planner_variables<M: 'static>(
    robot: &Robot,
    declarations: Vec<Declaration<M>>,
) -> Vec<Declaration<M>> {
    let mut variables: Vec<_> = declarations
        .into_iter()
        .map(|d| match d.causality {
            Causality::Output => d.explicit_time(),
            _ => d,
        })
        .collect();
    name_joints(robot, &mut variables);
    variables
}

/// Appends to the description of every per-joint variable (`<arm>.<key>[i]...`) the URDF joint
/// it belongs to, so that a tool's variable browser says which joint `grapple.q[2]` is.
pub fn name_joints<M>(robot: &Robot, declarations: &mut [Declaration<M>]) {
    for d in declarations {
        let Some((arm, rest)) = d.name.split_once('.') else {
            continue;
        };
        let Some(arm) = robot.arms.iter().find(|a| a.name == arm) else {
            continue;
        };
        let index = rest
            .split_once('[')
            .and_then(|(_, tail)| tail.split_once(']'))
            .and_then(|(i, _)| i.parse::<usize>().ok());
        if let Some(joint) = index.and_then(|i| arm.joints.get(i.checked_sub(1)?)) {
            let sep = if d.description.is_empty() { "" } else { "; " };
            d.description = format!("{}{sep}URDF joint {}", d.description, joint.name);
        }
    }
}

/// A lens from a model to its robot.
pub type Lens<M> = fn(&mut M) -> &mut Robot;

const TENSOR: [&str; 6] = ["xx", "yy", "zz", "xy", "xz", "yz"];
const PLANAR_BASE_TENSOR: [&str; 3] = ["xx", "yy", "zz"];
const VECTOR: [&str; 3] = ["x", "y", "z"];
const ANGLES: [&str; 3] = ["roll", "pitch", "yaw"];

fn component<'a>(i: &'a mut Inertia, key: &str) -> &'a mut f64 {
    match key {
        "xx" => &mut i.xx,
        "yy" => &mut i.yy,
        "zz" => &mut i.zz,
        "xy" => &mut i.xy,
        "xz" => &mut i.xz,
        _ => &mut i.yz,
    }
}

/// The point at the far end of link `j` of arm `a`: the next joint's origin or the tip.
fn distal(robot: &mut Robot, a: usize, j: usize) -> &mut [f64; 3] {
    let arm = &mut robot.arms[a];
    if j + 1 < arm.joints.len() {
        &mut arm.joints[j + 1].origin.xyz
    } else {
        &mut arm.tip
    }
}

/// The inertial parameters (base, links) of `robot`, read and written through `lens`.
pub fn inertial<M: 'static>(robot: &Robot, lens: Lens<M>) -> Vec<Declaration<M>> {
    let planar = robot.is_planar();
    let mut out = vec![
        Declaration::parameter("base.m", move |m: &mut M| &mut lens(m).base.mass)
            .unit("kg")
            .describe("base mass"),
    ];
    let base_keys: &[&str] = if planar { &PLANAR_BASE_TENSOR } else { &TENSOR };
    for &key in base_keys {
        out.push(
            Declaration::parameter(format!("base.I.{key}"), move |m: &mut M| {
                component(&mut lens(m).base.inertia, key)
            })
            .unit("kg.m2")
            .describe(
                if key.len() == 2 && key.as_bytes()[0] == key.as_bytes()[1] {
                    "base moment of inertia about its CM, base frame"
                } else {
                    "base product of inertia about its CM, base frame"
                },
            ),
        );
    }
    for (a, arm) in robot.arms.iter().enumerate() {
        for j in 0..arm.joints.len() {
            let name = |key: &str| format!("{}.{key}[{}]", arm.name, j + 1);
            out.push(
                Declaration::parameter(name("m"), move |m: &mut M| {
                    &mut lens(m).arms[a].joints[j].link.mass
                })
                .unit("kg")
                .describe("link mass"),
            );
            if planar {
                out.push(
                    Declaration::parameter(name("a"), move |m: &mut M| {
                        &mut distal(lens(m), a, j)[0]
                    })
                    .unit("m")
                    .describe("link length: x of the next joint (or the tip) in the link frame"),
                );
                out.push(
                    Declaration::parameter(name("l"), move |m: &mut M| {
                        &mut lens(m).arms[a].joints[j].link.cm[0]
                    })
                    .unit("m")
                    .describe(
                        "x of the link CM in the link frame (distance from its proximal joint)",
                    ),
                );
                out.push(
                    Declaration::parameter(name("I"), move |m: &mut M| {
                        &mut lens(m).arms[a].joints[j].link.inertia.zz
                    })
                    .unit("kg.m2")
                    .describe("link moment of inertia about its CM about the joint axis"),
                );
            } else {
                for (c, key) in VECTOR.iter().enumerate() {
                    out.push(
                        Declaration::parameter(
                            format!("{}.cm[{}].{key}", arm.name, j + 1),
                            move |m: &mut M| &mut lens(m).arms[a].joints[j].link.cm[c],
                        )
                        .unit("m")
                        .describe("link CM in the link frame"),
                    );
                }
                for key in TENSOR {
                    out.push(
                        Declaration::parameter(
                            format!("{}.I[{}].{key}", arm.name, j + 1),
                            move |m: &mut M| {
                                component(&mut lens(m).arms[a].joints[j].link.inertia, key)
                            },
                        )
                        .unit("kg.m2")
                        .describe("link inertia tensor about its CM, link frame"),
                    );
                }
            }
        }
    }
    out
}

/// The arms' mount poses on the base (the first joint's origin, relative to the base CM).
pub fn mounts<M: 'static>(robot: &Robot, lens: Lens<M>) -> Vec<Declaration<M>> {
    let planar = robot.is_planar();
    let mut out = Vec::new();
    for (a, arm) in robot.arms.iter().enumerate() {
        let axes = if planar { &VECTOR[..2] } else { &VECTOR[..] };
        for (c, key) in axes.iter().enumerate() {
            out.push(
                Declaration::parameter(format!("{}.mount.{key}", arm.name), move |m: &mut M| {
                    &mut lens(m).arms[a].joints[0].origin.xyz[c]
                })
                .unit("m")
                .describe("shoulder joint position in the base frame, from the base CM"),
            );
        }
        if !planar {
            for (c, key) in ANGLES.iter().enumerate() {
                out.push(
                    Declaration::parameter(
                        format!("{}.mount.{key}", arm.name),
                        move |m: &mut M| &mut lens(m).arms[a].joints[0].origin.rpy[c],
                    )
                    .unit("rad")
                    .describe("shoulder joint frame orientation in the base frame (URDF rpy)"),
                );
            }
        }
    }
    out
}

/// The motor constants of every joint (`keys`: which of `J b K R L N`, in that order).
pub fn motors<M: 'static>(robot: &Robot, lens: Lens<M>, keys: &[&str]) -> Vec<Declaration<M>> {
    type Field = fn(&mut crate::robot::Motor) -> &mut f64;
    let constants: [(&str, &'static str, &str, Field); 6] = [
        (
            "J",
            "kg.m2",
            "rotor moment of inertia about its axis",
            |m| &mut m.J,
        ),
        ("b", "N.m.s/rad", "viscous friction on the rotor", |m| {
            &mut m.b
        }),
        ("K", "N.m/A", "torque constant = back-EMF constant", |m| {
            &mut m.K
        }),
        ("R", "Ohm", "armature resistance", |m| &mut m.R),
        ("L", "H", "armature inductance", |m| &mut m.L),
        ("N", "1", "gear ratio: rotor rate / joint rate", |m| {
            &mut m.N
        }),
    ];
    let mut out = Vec::new();
    for (a, arm) in robot.arms.iter().enumerate() {
        for j in 0..arm.joints.len() {
            for (key, unit, text, field) in constants {
                if !keys.contains(&key) {
                    continue;
                }
                out.push(
                    Declaration::parameter(
                        format!("{}.motor.{key}[{}]", arm.name, j + 1),
                        move |m: &mut M| field(&mut lens(m).arms[a].joints[j].motor),
                    )
                    .unit(unit)
                    .describe(text),
                );
            }
        }
    }
    out
}

/// The joint locks.
pub fn locks<M: 'static>(robot: &Robot, lens: Lens<M>) -> Vec<Declaration<M>> {
    robot
        .joint_indices()
        .map(|(a, j)| {
            Declaration::parameter(
                format!("{}.lock[{}]", robot.arms[a].name, j + 1),
                move |m: &mut M| &mut lens(m).arms[a].joints[j].lock,
            )
            .describe("hold this joint rigidly at its start angle")
        })
        .collect()
}

/// The robot's quantities by their FMI variable names (for refusals at initialization).
pub struct FmiNames<'a>(pub &'a Robot);

impl Names for FmiNames<'_> {
    fn name(&self, q: Quantity) -> String {
        let robot = self.0;
        let planar = robot.is_planar();
        let arm = |a: usize| robot.arms[a].name.as_str();
        match q {
            Quantity::BaseMass => "base.m".into(),
            Quantity::BaseInertia => "base.I".into(),
            Quantity::Mount(a) => format!("{}.mount", arm(a)),
            Quantity::Origin(a, j) if planar => format!("{}.a[{j}]", arm(a)),
            Quantity::Origin(a, j) => format!(
                "origin of joint {} of {} (fixed by the robot description)",
                j + 1,
                arm(a)
            ),
            Quantity::Axis(a, j) => format!(
                "axis of joint {} of {} (fixed by the robot description)",
                j + 1,
                arm(a)
            ),
            Quantity::LinkMass(a, j) => format!("{}.m[{}]", arm(a), j + 1),
            Quantity::LinkCm(a, j) if planar => format!("{}.l[{}]", arm(a), j + 1),
            Quantity::LinkCm(a, j) => format!("{}.cm[{}]", arm(a), j + 1),
            Quantity::LinkInertia(a, j) => format!("{}.I[{}]", arm(a), j + 1),
            Quantity::Motor(a, j, key) => format!("{}.motor.{key}[{}]", arm(a), j + 1),
            Quantity::Tip(a) if planar => format!("{}.a[{}]", arm(a), robot.arms[a].joints.len()),
            Quantity::Tip(a) => format!("tip of {} (fixed by the robot description)", arm(a)),
            Quantity::StartAngle(a, j) => format!("{}.q[{}]", arm(a), j + 1),
        }
    }

    fn tensor_parts(&self, q: Quantity) -> Vec<String> {
        let planar = self.0.is_planar();
        match q {
            Quantity::BaseInertia if planar => PLANAR_BASE_TENSOR
                .iter()
                .map(|k| format!("base.I.{k}"))
                .collect(),
            Quantity::BaseInertia => TENSOR.iter().map(|k| format!("base.I.{k}")).collect(),
            Quantity::LinkInertia(a, j) if planar => vec![format!(
                "ixx and iyy of this link come from the robot description: raise them there to \
                 allow a larger {}.I[{}]",
                self.0.arms[a].name,
                j + 1
            )],
            Quantity::LinkInertia(a, j) => TENSOR
                .iter()
                .map(|k| format!("{}.I[{}].{k}", self.0.arms[a].name, j + 1))
                .collect(),
            _ => Vec::new(),
        }
    }
}
