//! The URDF tree: every link's `<inertial>` checked as typed, fixed joints merged into the
//! moving body they hang on (their inertials combined about the body's CM, fixed leaves kept
//! as tip candidates), moving joints with their frames in the parent body's frame. Imports
//! the robot's value types and the error locations.

use std::collections::{HashMap, HashSet};

use nalgebra::{Isometry3, Matrix3, Translation3, UnitQuaternion, Vector3};

use super::place::Place;
use crate::robot::{Inertia, Pose, triangle_fix};

/// A URDF link's inertial in some body frame: mass, CM and inertia about that CM.
#[derive(Clone, Copy)]
pub(super) struct Mass {
    pub m: f64,
    pub cm: Vector3<f64>,
    pub inertia: Matrix3<f64>,
    /// The inertial as written, when no transform touched it (kept bit for bit).
    pub exact: Option<([f64; 3], Inertia)>,
}

/// A moving body of the merged tree: a root or moving-joint child link plus every link fixed
/// to it.
pub(super) struct Body {
    /// The URDF link whose frame is the body frame.
    pub link: String,
    pub masses: Vec<Mass>,
    /// Fixed-joint descendants without children: `(link, position in the body frame)`.
    pub leaves: Vec<(String, Vector3<f64>)>,
}

/// A moving joint of the merged tree.
pub(super) struct MovingJoint {
    pub name: String,
    pub parent_body: usize,
    pub child_body: usize,
    /// The joint frame in the parent body frame, and the URDF origin when it is that.
    pub origin: Isometry3<f64>,
    pub exact_origin: Option<Pose>,
    pub axis: [f64; 3],
    /// A revolute joint's `<limit lower upper>` (none for continuous joints, or `lower >= upper`).
    pub limits: Option<[f64; 2]>,
}

/// The merged tree: its moving bodies (the root link's first) and the moving joints between them.
pub(super) struct Tree {
    pub bodies: Vec<Body>,
    pub joints: Vec<MovingJoint>,
}

fn pose(p: &urdf_rs::Pose) -> Pose {
    Pose {
        xyz: p.xyz.0,
        rpy: p.rpy.0,
    }
}

fn isometry(p: &Pose) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::from(p.translation()),
        UnitQuaternion::from_rotation_matrix(&p.rotation()),
    )
}

fn inertial_mass(link: &urdf_rs::Link, in_body: &Isometry3<f64>, identity: bool) -> Mass {
    let i = &link.inertial;
    let tensor = Inertia {
        xx: i.inertia.ixx,
        yy: i.inertia.iyy,
        zz: i.inertia.izz,
        xy: i.inertia.ixy,
        xz: i.inertia.ixz,
        yz: i.inertia.iyz,
    };
    let origin = pose(&i.origin);
    let untouched = identity && origin.rpy == [0.0; 3];
    let frame = in_body * isometry(&origin);
    let rot = frame.rotation.to_rotation_matrix();
    Mass {
        m: i.mass.value,
        cm: if untouched {
            Vector3::from(origin.xyz)
        } else {
            frame.translation.vector
        },
        inertia: if untouched {
            tensor.matrix()
        } else {
            rot.matrix() * tensor.matrix() * rot.matrix().transpose()
        },
        exact: untouched.then_some((origin.xyz, tensor)),
    }
}

/// Every link's `<inertial>` as typed, before any merging: a fixed child's mass or tensor
/// would otherwise hide inside its parent's.
fn check_inertial(link: &urdf_rs::Link, urdf: &Place) -> Result<(), String> {
    let i = &link.inertial;
    let here = urdf.element("link", &link.name);
    let m = i.mass.value;
    if !(m.is_finite() && m >= 0.0) {
        return Err(format!(
            "{here}: link {}: <mass value=\"{m}\">: must be finite and >= 0",
            link.name
        ));
    }
    let t = &i.inertia;
    let typed = Inertia {
        xx: t.ixx,
        yy: t.iyy,
        zz: t.izz,
        xy: t.ixy,
        xz: t.ixz,
        yz: t.iyz,
    };
    typed.check().map_err(|rule| {
        let parts = ["ixx", "iyy", "izz", "ixy", "ixz", "iyz"].map(String::from);
        format!(
            "{here}: link {}: <inertia ixx=\"{}\" iyy=\"{}\" izz=\"{}\" ixy=\"{}\" ixz=\"{}\" \
             iyz=\"{}\">: {rule}; e.g. {}",
            link.name,
            t.ixx,
            t.iyy,
            t.izz,
            t.ixy,
            t.ixz,
            t.iyz,
            triangle_fix(&typed, &parts)
        )
    })
}

/// Mass, CM and inertia about the CM of several inertials in one frame.
pub(super) fn combine(masses: &[Mass]) -> (f64, [f64; 3], Inertia) {
    let present: Vec<&Mass> = masses
        .iter()
        .filter(|m| m.m != 0.0 || m.inertia != Matrix3::zeros())
        .collect();
    if let [only] = present.as_slice()
        && let Some((cm, inertia)) = only.exact
    {
        return (only.m, cm, inertia);
    }
    if present.is_empty() {
        return (0.0, [0.0; 3], Inertia::diagonal(0.0, 0.0, 0.0));
    }
    let m: f64 = present.iter().map(|p| p.m).sum();
    let cm = if m > 0.0 {
        present.iter().map(|p| p.cm * p.m).sum::<Vector3<f64>>() / m
    } else {
        Vector3::zeros()
    };
    let inertia = present
        .iter()
        .map(|p| p.inertia + parallel_axis(p.m, &(p.cm - cm)))
        .sum::<Matrix3<f64>>();
    (m, cm.into(), Inertia::from_matrix(&inertia))
}

/// Steiner's term: what a mass `m` at `d` from a point adds to the inertia about that point,
/// `m (|d|² 1 − d dᵀ)`.
fn parallel_axis(m: f64, d: &Vector3<f64>) -> Matrix3<f64> {
    (Matrix3::identity() * d.norm_squared() - d * d.transpose()) * m
}

impl Tree {
    /// Checks the URDF's tree and merges fixed joints into moving bodies.
    pub fn new(robot: &urdf_rs::Robot, urdf: &Place) -> Result<Tree, String> {
        let mut links: HashMap<&str, &urdf_rs::Link> = HashMap::new();
        for link in &robot.links {
            if links.insert(&link.name, link).is_some() {
                return Err(format!(
                    "{}: link {:?} is defined twice: link names must be unique",
                    urdf.element("link", &link.name),
                    link.name
                ));
            }
            check_inertial(link, urdf)?;
        }
        let mut children: HashMap<&str, Vec<&urdf_rs::Joint>> = HashMap::new();
        let mut parent_of: HashMap<&str, &str> = HashMap::new();
        let mut joint_names = HashSet::new();
        for joint in &robot.joints {
            let here = urdf.element("joint", &joint.name);
            if !joint_names.insert(joint.name.as_str()) {
                return Err(format!(
                    "{here}: joint {:?} is defined twice: joint names must be unique",
                    joint.name
                ));
            }
            for (role, link) in [("parent", &joint.parent.link), ("child", &joint.child.link)] {
                if !links.contains_key(link.as_str()) {
                    return Err(format!(
                        "{here}: joint {}: {role} link {link:?} is not defined in the URDF",
                        joint.name
                    ));
                }
            }
            use urdf_rs::JointType::*;
            match joint.joint_type {
                Revolute | Continuous | Fixed => {}
                ref other => {
                    return Err(format!(
                        "{here}: joint {}: type {:?} is not supported: every joint must be \
                         revolute, continuous or fixed (the free-flying base is the root link \
                         itself, it needs no floating joint)",
                        joint.name,
                        format!("{other:?}").to_lowercase()
                    ));
                }
            }
            if let Some(previous) = parent_of.insert(&joint.child.link, &joint.name) {
                return Err(format!(
                    "{here}: link {:?} is the child of joints {previous} and {}: the URDF must be \
                     a tree (a loop or a second parent is not allowed)",
                    joint.child.link, joint.name
                ));
            }
            children.entry(&joint.parent.link).or_default().push(joint);
        }
        let roots: Vec<&str> = robot
            .links
            .iter()
            .map(|l| l.name.as_str())
            .filter(|l| !parent_of.contains_key(l))
            .collect();
        let root = match roots.as_slice() {
            [root] => *root,
            [] => {
                return Err(format!(
                    "{}: every link is some joint's child: the joints form a loop; the URDF must \
                     be a tree whose root link is the base",
                    urdf.file
                ));
            }
            many => {
                return Err(format!(
                    "{}: links {} have no parent joint: the URDF must have exactly one root link \
                     (the free-flying base); connect the others with joints",
                    urdf.element("link", many[1]),
                    many.join(", ")
                ));
            }
        };
        let mut tree = Tree {
            bodies: Vec::new(),
            joints: Vec::new(),
        };
        tree.add_body(root, &links, &children);
        let visited: usize = tree.bodies.iter().map(|b| b.masses.len()).sum();
        if visited != robot.links.len() {
            return Err(format!(
                "{}: some links are not reachable from the root link {root}: the joints form a loop",
                urdf.file
            ));
        }
        Ok(tree)
    }

    /// Adds the body of `link` (and recursively what hangs on it); returns its index.
    fn add_body(
        &mut self,
        link: &str,
        links: &HashMap<&str, &urdf_rs::Link>,
        children: &HashMap<&str, Vec<&urdf_rs::Joint>>,
    ) -> usize {
        let index = self.bodies.len();
        self.bodies.push(Body {
            link: link.to_string(),
            masses: Vec::new(),
            leaves: Vec::new(),
        });
        // (link, its frame in the body frame, frame is the body frame itself)
        let mut stack = vec![(link.to_string(), Isometry3::identity(), true)];
        while let Some((name, frame, identity)) = stack.pop() {
            let urdf_link = links[name.as_str()];
            self.bodies[index]
                .masses
                .push(inertial_mass(urdf_link, &frame, identity));
            let kids = children
                .get(name.as_str())
                .map_or(&[][..], |v| v.as_slice());
            if kids.is_empty() && !identity {
                self.bodies[index]
                    .leaves
                    .push((name.clone(), frame.translation.vector));
            }
            for joint in kids {
                let origin = pose(&joint.origin);
                let in_body = frame * isometry(&origin);
                if joint.joint_type == urdf_rs::JointType::Fixed {
                    stack.push((joint.child.link.clone(), in_body, false));
                } else {
                    let child = self.add_body(&joint.child.link, links, children);
                    self.joints.push(MovingJoint {
                        name: joint.name.clone(),
                        parent_body: index,
                        child_body: child,
                        origin: in_body,
                        exact_origin: identity.then_some(origin),
                        axis: joint.axis.xyz.0,
                        limits: (joint.joint_type == urdf_rs::JointType::Revolute
                            && joint.limit.lower < joint.limit.upper)
                            .then_some([joint.limit.lower, joint.limit.upper]),
                    });
                }
            }
        }
        index
    }
}
