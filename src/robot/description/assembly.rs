//! Robot assembly: the merged URDF tree and the user's `[arms]`, `[motor]` and `[joint.*]`
//! become a [`Robot`]: each arm the chain of moving joints from its first, its tip the fixed
//! leaf at its end, the base frame moved to the base CM, every link's inertials combined.
//! Imports the robot's types, the user keys, the URDF tree and the error locations.

use std::collections::HashMap;

use nalgebra::Vector3;

use super::place::Place;
use super::urdf::{Tree, combine};
use super::user::{MotorSettings, RobotKeys};
use crate::robot::{Arm, Base, Joint, Link, Motor, Pose, Robot};

/// The robot of the tree: arms as `[arms]` names them, unvalidated (the caller validates it with
/// the files' names).
pub(super) fn assemble(
    user: &RobotKeys,
    tree: &Tree,
    parsed: &urdf_rs::Robot,
    settings: &Place,
    urdf: &Place,
) -> Result<Robot, String> {
    // The base frame is the root frame moved to the base CM.
    let (base_mass, base_cm, base_inertia) = combine(&tree.bodies[0].masses);
    let base_cm = Vector3::from(base_cm);
    let moving: HashMap<&str, usize> = tree
        .joints
        .iter()
        .enumerate()
        .map(|(i, j)| (j.name.as_str(), i))
        .collect();
    if user.arms.is_empty() {
        return Err(format!(
            "{}: [arms] is empty: name at least one arm, e.g. `mission = \"<first joint of its chain>\"`",
            settings.file
        ));
    }
    let mut used = vec![false; tree.joints.len()];
    let mut arms = Vec::new();
    for (arm_name, value) in &user.arms {
        let here = settings.key(arm_name);
        let Some(start) = value.as_str() else {
            return Err(format!(
                "{here}: arms.{arm_name} = {value}: must be the name of the URDF joint that starts the arm"
            ));
        };
        let Some(&first) = moving.get(start) else {
            let fixed = parsed.joints.iter().any(|j| j.name == start);
            return Err(if fixed {
                format!(
                    "{here}: arms.{arm_name} = {start:?}: that joint is fixed; an arm starts at a \
                     revolute or continuous joint"
                )
            } else {
                let on_base: Vec<&str> = tree
                    .joints
                    .iter()
                    .filter(|j| j.parent_body == 0)
                    .map(|j| j.name.as_str())
                    .collect();
                format!(
                    "{here}: arms.{arm_name} = {start:?}: {} has no joint of that name; the moving \
                     joints on the base, where an arm can start: {}",
                    urdf.file,
                    on_base.join(", ")
                )
            });
        };
        if tree.joints[first].parent_body != 0 {
            return Err(format!(
                "{here}: arms.{arm_name} = {start:?}: its parent link {} is not on the base (root \
                 link {}): an arm starts at a joint on the base",
                tree.bodies[tree.joints[first].parent_body].link, tree.bodies[0].link
            ));
        }
        let mut chain = vec![first];
        loop {
            let last = tree.joints[*chain.last().expect("non-empty")].child_body;
            let next: Vec<usize> = (0..tree.joints.len())
                .filter(|&k| tree.joints[k].parent_body == last)
                .collect();
            match next.as_slice() {
                [] => break,
                [k] => chain.push(*k),
                many => {
                    let names: Vec<&str> =
                        many.iter().map(|&k| tree.joints[k].name.as_str()).collect();
                    return Err(format!(
                        "{}: link {} of arm {arm_name} carries several moving joints ({}): an arm \
                         is a chain; branched arms are not supported (start every arm on the base)",
                        urdf.element("link", &tree.bodies[last].link),
                        tree.bodies[last].link,
                        names.join(", ")
                    ));
                }
            }
        }
        for &k in &chain {
            if used[k] {
                return Err(format!(
                    "{here}: arms.{arm_name}: joint {} already belongs to another arm",
                    tree.joints[k].name
                ));
            }
            used[k] = true;
        }
        let last_body = &tree.bodies[tree.joints[*chain.last().expect("non-empty")].child_body];
        let tip = match last_body.leaves.as_slice() {
            [] => [0.0; 3],
            [(_, at)] => (*at).into(),
            many => {
                let names: Vec<&str> = many.iter().map(|(n, _)| n.as_str()).collect();
                return Err(format!(
                    "{}: the tip of arm {arm_name} is ambiguous: link {} carries several fixed \
                     leaf links ({}); keep one fixed leaf to mark the tip",
                    urdf.element("link", &last_body.link),
                    last_body.link,
                    names.join(", ")
                ));
            }
        };
        let mut joints = Vec::new();
        for &k in &chain {
            joints.push(build_joint(user, tree, k, base_cm, settings, urdf)?);
        }
        arms.push(Arm {
            name: arm_name.clone(),
            joints,
            tip,
        });
    }
    // the unused joint nearest the base: the one to add to [arms]
    let depth = |mut k: usize| {
        let mut d = 0;
        while let Some(parent) = (0..tree.joints.len())
            .find(|&p| tree.joints[p].child_body == tree.joints[k].parent_body)
        {
            k = parent;
            d += 1;
        }
        d
    };
    if let Some(k) = (0..tree.joints.len())
        .filter(|&k| !used[k])
        .min_by_key(|&k| depth(k))
    {
        let name = &tree.joints[k].name;
        return Err(format!(
            "{}: joint {name} belongs to no arm: every revolute or continuous joint must be in \
             an arm's chain; add the first joint of its chain to [arms] in {}",
            urdf.element("joint", name),
            settings.file
        ));
    }
    for name in user.joint.keys() {
        if !moving.contains_key(name.as_str()) {
            let fixed = parsed.joints.iter().any(|j| &j.name == name);
            return Err(format!(
                "{}: [joint.{name}]: {}",
                settings.at(&[&format!("[joint.{name}]")]),
                if fixed {
                    "that joint is fixed; start angles, locks and motors belong to moving joints"
                        .to_string()
                } else {
                    format!("{} has no joint of that name", urdf.file)
                }
            ));
        }
    }
    Ok(Robot {
        base: Base {
            mass: base_mass,
            inertia: base_inertia,
        },
        arms,
    })
}

/// Joint `k` of the tree with its child body's combined inertial and its motor constants.
fn build_joint(
    user: &RobotKeys,
    tree: &Tree,
    k: usize,
    base_cm: Vector3<f64>,
    settings: &Place,
    urdf: &Place,
) -> Result<Joint, String> {
    let mj = &tree.joints[k];
    let here = urdf.element("joint", &mj.name);
    let axis = Vector3::from(mj.axis);
    let norm = axis.norm();
    if !(norm.is_finite() && norm > 0.0) {
        return Err(format!(
            "{here}: joint {}: axis {:?} must be a non-zero vector",
            mj.name, mj.axis
        ));
    }
    let axis: [f64; 3] = if norm == 1.0 {
        mj.axis
    } else {
        (axis / norm).into()
    };
    let mut origin = mj.exact_origin.unwrap_or_else(|| {
        let (r, p, y) = mj.origin.rotation.euler_angles();
        Pose {
            xyz: mj.origin.translation.vector.into(),
            rpy: [r, p, y],
        }
    });
    if mj.parent_body == 0 {
        origin.xyz = (Vector3::from(origin.xyz) - base_cm).into();
    }
    let (mass, cm, inertia) = combine(&tree.bodies[mj.child_body].masses);
    let set = user.joint.get(&mj.name);
    let pick = |key: &'static str, of: fn(&MotorSettings) -> Option<f64>| {
        set.and_then(|s| of(&s.motor()))
            .or_else(|| of(&user.motor))
            .ok_or_else(|| {
                format!(
                    "{}: joint {}: motor constant {key} is missing: give it in [motor] (every \
                     joint) or [joint.{}]",
                    settings.file, mj.name, mj.name
                )
            })
    };
    let motor = Motor {
        J: pick("J", |m| m.J)?,
        b: pick("b", |m| m.b)?,
        K: pick("K", |m| m.K)?,
        R: pick("R", |m| m.R)?,
        L: pick("L", |m| m.L)?,
        N: pick("N", |m| m.N)?,
    };
    Ok(Joint {
        name: mj.name.clone(),
        origin,
        axis,
        link: Link { mass, cm, inertia },
        motor,
        q0: set.and_then(|s| s.q0).unwrap_or(0.0),
        lock: set.and_then(|s| s.lock).unwrap_or(false),
        limits: mj.limits,
    })
}
