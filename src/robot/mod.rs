//! The robot: a free-flying base carrying arms, each a chain of revolute joints with a link and
//! an armature-controlled DC motor. Shared by the dynamics, the planner and both FMUs so that
//! the planner's model and the simulated robot cannot drift apart. No FMI here.
//!
//! Holds the robot's types and physical rules (this file) and its description from URDF + TOML
//! ([`description`]). Imports nalgebra, serde and the parsing crates only: no other room.
//!
//! Frames and conventions (docs/design.md §1, §5):
//! - The base frame is the root link's frame moved to the base CM (same orientation); the base
//!   inertia is the full tensor about that CM in the base frame.
//! - A joint's `origin` is its frame in the parent body's frame (the base frame for an arm's
//!   first joint: the mount); its `axis` is a unit vector in its own frame. The child link's
//!   frame is the joint frame rotated by the joint angle `q` about the axis (URDF convention).
//! - A link's CM and inertia tensor (about the CM) are in the link frame.
//! - An arm's `tip` is a point in its last link's frame.
//!
//! [`Robot::validate`] holds every physical rule; the caller names the quantities (FMI
//! variable names in an FMU, file and element in the exporter) through [`Names`].

pub mod description;

use nalgebra::{Matrix3, Rotation3, SymmetricEigen, Vector3};
use serde::{Deserialize, Serialize};

/// A rigid-body inertia tensor (symmetric), components in some body frame.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Inertia {
    pub xx: f64,
    pub yy: f64,
    pub zz: f64,
    pub xy: f64,
    pub xz: f64,
    pub yz: f64,
}

/// A frame in its parent frame: translation, then URDF roll-pitch-yaw (fixed axes x, y, z).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Pose {
    pub xyz: [f64; 3],
    pub rpy: [f64; 3],
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Base {
    pub mass: f64,
    pub inertia: Inertia,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Link {
    pub mass: f64,
    pub cm: [f64; 3],
    pub inertia: Inertia,
}

/// Armature-controlled DC motor with gearbox, eq. (26) of the paper:
/// `L di/dt = V - R i - K N dq`, rotor torque `K i`, viscous loss `b` on the rotor, rotor
/// (axial inertia `J`, transverse `J/2`) spinning at `N dq` relative to the parent link.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(non_snake_case)]
pub struct Motor {
    pub J: f64,
    pub b: f64,
    pub K: f64,
    pub R: f64,
    pub L: f64,
    pub N: f64,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Joint {
    /// The joint's name in the robot description (URDF).
    pub name: String,
    pub origin: Pose,
    pub axis: [f64; 3],
    pub link: Link,
    pub motor: Motor,
    /// Start angle.
    pub q0: f64,
    /// Held rigidly at its start angle.
    pub lock: bool,
    /// `[lower, upper]` angle the planner's paths keep to (a URDF revolute joint's limits);
    /// `None`: no limit.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub limits: Option<[f64; 2]>,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Arm {
    /// `mission`, `balance`, ...: the prefix of the arm's FMI variable names.
    pub name: String,
    pub joints: Vec<Joint>,
    pub tip: [f64; 3],
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Robot {
    pub base: Base,
    pub arms: Vec<Arm>,
}

/// A physical quantity of the robot, for messages (see [`Names`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quantity {
    BaseMass,
    BaseInertia,
    Mount(usize),
    /// Arm, joint (0-based).
    Origin(usize, usize),
    Axis(usize, usize),
    LinkMass(usize, usize),
    LinkCm(usize, usize),
    LinkInertia(usize, usize),
    /// Arm, joint, motor constant (`"J"`, `"b"`, ...).
    Motor(usize, usize, &'static str),
    Tip(usize),
    StartAngle(usize, usize),
}

/// How messages name a [`Quantity`] and say how to change it: an FMU names its variables, the
/// exporter names the URDF element or TOML key.
pub trait Names {
    fn name(&self, quantity: Quantity) -> String;
    /// Which settable parameters make up an inertia tensor, for the advice in a refusal
    /// (e.g. `["base.I.xx", "base.I.yy", "base.I.zz"]`).
    fn tensor_parts(&self, quantity: Quantity) -> Vec<String>;
    /// A hint to add to a refusal of `quantity` (e.g. where in the user's files it comes from);
    /// none by default.
    fn hint(&self, _quantity: Quantity) -> String {
        String::new()
    }
}

/// Names quantities after the robot's own joints: the cores' safety net (an FMU validates
/// with its variable names first, the exporter with file names).
pub struct JointNames<'a>(pub &'a Robot);

impl Names for JointNames<'_> {
    fn name(&self, q: Quantity) -> String {
        let joint = |a: usize, j: usize| {
            self.0.arms[a]
                .joints
                .get(j)
                .map_or("?", |joint| joint.name.as_str())
                .to_string()
        };
        match q {
            Quantity::BaseMass => "base mass".into(),
            Quantity::BaseInertia => "base inertia".into(),
            Quantity::Mount(a) => format!("origin of joint {}", joint(a, 0)),
            Quantity::Origin(a, j) => format!("origin of joint {}", joint(a, j)),
            Quantity::Axis(a, j) => format!("axis of joint {}", joint(a, j)),
            Quantity::LinkMass(a, j) => format!("mass of the link of joint {}", joint(a, j)),
            Quantity::LinkCm(a, j) => format!("CM of the link of joint {}", joint(a, j)),
            Quantity::LinkInertia(a, j) => format!("inertia of the link of joint {}", joint(a, j)),
            Quantity::Motor(a, j, key) => format!("motor {key} of joint {}", joint(a, j)),
            Quantity::Tip(a) => format!("tip of arm {}", self.0.arms[a].name),
            Quantity::StartAngle(a, j) => format!("start angle of joint {}", joint(a, j)),
        }
    }

    fn tensor_parts(&self, _: Quantity) -> Vec<String> {
        Vec::new()
    }
}

impl Inertia {
    pub fn diagonal(xx: f64, yy: f64, zz: f64) -> Self {
        Inertia {
            xx,
            yy,
            zz,
            xy: 0.0,
            xz: 0.0,
            yz: 0.0,
        }
    }

    pub fn matrix(&self) -> Matrix3<f64> {
        Matrix3::new(
            self.xx, self.xy, self.xz, self.xy, self.yy, self.yz, self.xz, self.yz, self.zz,
        )
    }

    pub fn from_matrix(m: &Matrix3<f64>) -> Self {
        // symmetrized: rotations of a symmetric tensor are symmetric up to rounding
        let s = |a: usize, b: usize| 0.5 * (m[(a, b)] + m[(b, a)]);
        Inertia {
            xx: m[(0, 0)],
            yy: m[(1, 1)],
            zz: m[(2, 2)],
            xy: s(0, 1),
            xz: s(0, 2),
            yz: s(1, 2),
        }
    }

    /// `xx = yy = zz` and no products: the same about every axis through the CM.
    pub fn is_isotropic(&self) -> bool {
        self.xx == self.yy
            && self.yy == self.zz
            && self.xy == 0.0
            && self.xz == 0.0
            && self.yz == 0.0
    }

    /// `Ok` for a physical tensor: finite, principal moments `>= 0` and each at most the sum
    /// of the other two (to rounding); otherwise what is wrong.
    pub(crate) fn check(&self) -> Result<(), String> {
        let all = [self.xx, self.yy, self.zz, self.xy, self.xz, self.yz];
        if !all.iter().all(|v| v.is_finite()) {
            return Err("must be finite".into());
        }
        let eigen = SymmetricEigen::new(self.matrix()).eigenvalues;
        let scale = eigen.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        let slack = 1e-12 * scale;
        let [a, b, c] = [eigen[0], eigen[1], eigen[2]];
        if a < -slack || b < -slack || c < -slack {
            return Err(format!(
                "principal moments {a:.6e}, {b:.6e}, {c:.6e}: must be >= 0 (positive semi-definite)"
            ));
        }
        if a > b + c + slack || b > a + c + slack || c > a + b + slack {
            return Err(format!(
                "principal moments {a:.6e}, {b:.6e}, {c:.6e}: each must be at most the sum of \
                 the other two (triangle inequality of a rigid body)"
            ));
        }
        Ok(())
    }
}

/// How to mend a tensor that breaks the triangle inequality, in the names `parts` (`xx`, `yy`,
/// `zz`, then the products if settable): the moment that exceeds the sum of the other two
/// with those two, or the products when the moments alone are a rigid body's.
pub(crate) fn triangle_fix(inertia: &Inertia, parts: &[String]) -> String {
    let moments = [inertia.xx, inertia.yy, inertia.zz];
    let sum: f64 = moments.iter().sum();
    let excess = |i: usize| moments[i] - (sum - moments[i]);
    let big = (0..3)
        .max_by(|&a, &b| excess(a).total_cmp(&excess(b)))
        .unwrap_or(2);
    let [a, b] = match big {
        0 => [1, 2],
        1 => [0, 2],
        _ => [0, 1],
    };
    if excess(big) > 0.0 {
        format!(
            "raise {} and {} with {}, or lower {}",
            parts[a], parts[b], parts[big], parts[big]
        )
    } else if parts.len() > 3 {
        format!("lower the products {}", parts[3..].join(", "))
    } else {
        format!("raise {} and {} with {}", parts[a], parts[b], parts[big])
    }
}

impl Pose {
    pub fn rotation(&self) -> Rotation3<f64> {
        let [r, p, y] = self.rpy;
        Rotation3::from_euler_angles(r, p, y)
    }

    pub fn translation(&self) -> Vector3<f64> {
        Vector3::from(self.xyz)
    }
}

impl Joint {
    /// The rotation axis in the parent frame (the joint frame's axis is unit by `validate`).
    pub fn axis_in_parent(&self) -> Vector3<f64> {
        self.origin.rotation() * Vector3::from(self.axis)
    }
}

impl Arm {
    /// Why the paper's planner cannot model this arm, or `None`: it needs exactly two joints,
    /// each turning about +z of an origin rotated about z only.
    pub fn paper_planner_unsuitability(&self) -> Option<String> {
        if self.joints.len() != 2 {
            return Some(format!(
                "{}: the paper's planner needs exactly 2 joints per arm, the robot has {}",
                self.name,
                self.joints.len()
            ));
        }
        self.joints.iter().enumerate().find_map(|(k, joint)| {
            let [roll, pitch, _] = joint.origin.rpy;
            (roll != 0.0 || pitch != 0.0 || joint.axis != [0.0, 0.0, 1.0]).then(|| {
                format!(
                    "{}: joint {} ({}) turns about {:?} in a frame with roll {roll} and pitch \
                     {pitch}: the paper's planner needs every joint axis along +z",
                    self.name,
                    k + 1,
                    joint.name,
                    joint.axis
                )
            })
        })
    }
}

impl Robot {
    pub fn n_joints(&self) -> usize {
        self.arms.iter().map(|a| a.joints.len()).sum()
    }

    /// `(arm index, joint index)` of every joint, arm by arm from the base outwards: the
    /// order of every per-joint vector of the dynamics and the FMUs.
    pub fn joint_indices(&self) -> impl Iterator<Item = (usize, usize)> + '_ {
        self.arms
            .iter()
            .enumerate()
            .flat_map(|(a, arm)| (0..arm.joints.len()).map(move |j| (a, j)))
    }

    pub fn joints(&self) -> impl Iterator<Item = &Joint> {
        self.arms.iter().flat_map(|a| &a.joints)
    }

    /// Total mass of base and links (rotors are massless).
    pub fn total_mass(&self) -> f64 {
        self.base.mass + self.joints().map(|j| j.link.mass).sum::<f64>()
    }

    /// Every joint axis, in the base frame at `q = 0`, with the rotation of each link frame:
    /// `(axis, link rotation)` per joint in [`Robot::joint_indices`] order.
    fn axes_at_zero(&self) -> Vec<(Vector3<f64>, Rotation3<f64>)> {
        let mut out = Vec::with_capacity(self.n_joints());
        for arm in &self.arms {
            let mut rot = Rotation3::identity();
            for joint in &arm.joints {
                rot *= joint.origin.rotation();
                out.push((rot * Vector3::from(joint.axis), rot));
            }
        }
        out
    }

    /// Planar: every joint axis is parallel to the base z axis and every body's inertia has no
    /// xz, yz products in base-aligned axes, so a motion that starts in the base's x-y plane
    /// stays in it (no out-of-plane moment arises). Planar robots have the FMI names of
    /// docs/design.md §2.
    pub fn is_planar(&self) -> bool {
        let tiny = |v: f64, scale: f64| v.abs() <= 1e-12 * scale.max(f64::MIN_POSITIVE);
        let b = &self.base.inertia;
        if !(tiny(b.xz, b.zz) && tiny(b.yz, b.zz)) {
            return false;
        }
        self.axes_at_zero()
            .iter()
            .zip(self.joints())
            .all(|((axis, rot), joint)| {
                let i = rot.matrix() * joint.link.inertia.matrix() * rot.matrix().transpose();
                tiny(axis.x, 1.0)
                    && tiny(axis.y, 1.0)
                    && tiny(i[(0, 2)], i[(2, 2)])
                    && tiny(i[(1, 2)], i[(2, 2)])
            })
    }

    /// Why the paper's planner (section 3) cannot plan for this robot, or `None`: it needs a
    /// planar robot whose arms have exactly two joints, each turning about +z with an origin
    /// turned about z only (so absolute link angles are sums of joint angles and mount yaws).
    pub fn planner_unsuitability(&self) -> Option<String> {
        if !self.is_planar() {
            return Some(
                "the robot is not planar: the paper's planner needs every joint axis parallel to \
                 the base z axis and no xz, yz products of inertia"
                    .into(),
            );
        }
        self.arms.iter().find_map(Arm::paper_planner_unsuitability)
    }

    /// Every physical rule on the robot; the message names the quantity through `names`, says
    /// the rule and how to satisfy it.
    pub fn validate(&self, names: &dyn Names) -> Result<(), String> {
        let finite = |q: Quantity, values: &[f64]| {
            if values.iter().all(|v| v.is_finite()) {
                Ok(())
            } else {
                Err(format!("{}: must be finite, got {values:?}", names.name(q)))
            }
        };
        let positive = |q: Quantity, v: f64, why: &str| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(format!(
                    "{} = {v}: must be finite and > 0{why}",
                    names.name(q)
                ))
            }
        };
        let non_negative = |q: Quantity, v: f64| {
            if v.is_finite() && v >= 0.0 {
                Ok(())
            } else {
                Err(format!("{} = {v}: must be finite and >= 0", names.name(q)))
            }
        };
        let tensor = |q: Quantity, inertia: &Inertia| {
            inertia.check().map_err(|rule| {
                let parts = names.tensor_parts(q);
                let values = |i: &Inertia| {
                    format!(
                        "xx {}, yy {}, zz {}, xy {}, xz {}, yz {}",
                        i.xx, i.yy, i.zz, i.xy, i.xz, i.yz
                    )
                };
                let advice = match parts.as_slice() {
                    [] => String::new(),
                    [only] => format!("; {only}"),
                    [first, last] => format!("; change {first} and {last} together"),
                    // the moments xx, yy, zz first, then any products
                    [moments @ .., _] if moments.len() >= 2 => {
                        format!(
                            "; change {} together so that each principal moment is at most the \
                             sum of the other two (e.g. {})",
                            parts.join(", "),
                            triangle_fix(inertia, &parts)
                        )
                    }
                    _ => String::new(),
                };
                format!("{} ({}): {rule}{advice}", names.name(q), values(inertia))
            })
        };
        positive(Quantity::BaseMass, self.base.mass, "")?;
        tensor(Quantity::BaseInertia, &self.base.inertia)?;
        if self.arms.is_empty() {
            return Err("the robot has no arm".into());
        }
        for (a, arm) in self.arms.iter().enumerate() {
            if arm.joints.is_empty() {
                return Err(format!("arm {}: has no joint", arm.name));
            }
            finite(Quantity::Tip(a), &arm.tip)?;
            for (j, joint) in arm.joints.iter().enumerate() {
                let origin = if j == 0 {
                    Quantity::Mount(a)
                } else {
                    Quantity::Origin(a, j)
                };
                finite(origin, &joint.origin.xyz)?;
                finite(origin, &joint.origin.rpy)?;
                let n = Vector3::from(joint.axis).norm();
                if !(n.is_finite() && (n - 1.0).abs() < 1e-9) {
                    return Err(format!(
                        "{} = {:?}: the joint axis must be a unit vector",
                        names.name(Quantity::Axis(a, j)),
                        joint.axis
                    ));
                }
                let link = &joint.link;
                positive(
                    Quantity::LinkMass(a, j),
                    link.mass,
                    &names.hint(Quantity::LinkMass(a, j)),
                )?;
                finite(Quantity::LinkCm(a, j), &link.cm)?;
                tensor(Quantity::LinkInertia(a, j), &link.inertia)?;
                let m = &joint.motor;
                let motor = |key| Quantity::Motor(a, j, key);
                non_negative(motor("J"), m.J)?;
                non_negative(motor("b"), m.b)?;
                positive(motor("K"), m.K, "")?;
                positive(motor("R"), m.R, "")?;
                positive(motor("L"), m.L, "")?;
                positive(motor("N"), m.N, "")?;
                finite(Quantity::StartAngle(a, j), &[joint.q0])?;
            }
        }
        Ok(())
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// The shipped paper robot (`robots/paper.toml`).
    pub(crate) fn paper() -> Robot {
        description::load(&description::shipped("paper.toml"))
            .expect("robots/paper.toml loads")
            .robot
    }

    struct Plain;
    impl Names for Plain {
        fn name(&self, q: Quantity) -> String {
            format!("{q:?}")
        }
        fn tensor_parts(&self, _: Quantity) -> Vec<String> {
            vec!["xx".into(), "yy".into(), "zz".into()]
        }
    }

    #[test]
    fn the_paper_robot_is_table2_planar_and_valid() {
        let p = paper();
        p.validate(&Plain).unwrap();
        assert!(p.is_planar());
        assert_eq!(p.planner_unsuitability(), None);
        assert_eq!(p.arms.len(), 2);
        assert!((p.total_mass() - (4.0 + 4.0 * 0.2942)).abs() < 1e-12);
        assert_eq!(p.arms[1].joints[0].origin.xyz, [-0.5, 0.0, 0.0]);
    }

    #[test]
    fn non_physical_values_are_refused_by_name() {
        let mut p = paper();
        p.arms[1].joints[0].link.mass = 0.0;
        assert!(
            p.validate(&Plain)
                .unwrap_err()
                .starts_with("LinkMass(1, 0) = 0")
        );
        let mut p = paper();
        p.arms[0].joints[1].motor.b = -1.0;
        assert!(
            p.validate(&Plain)
                .unwrap_err()
                .starts_with("Motor(0, 1, \"b\")")
        );
        let mut p = paper();
        p.base.inertia.zz = 300.0;
        let msg = p.validate(&Plain).unwrap_err();
        assert!(msg.contains("triangle inequality"), "{msg}");
        assert!(msg.contains("raise xx and yy"), "{msg}");
        let mut p = paper();
        p.base.inertia.xy = 1.0;
        assert!(
            p.validate(&Plain)
                .unwrap_err()
                .contains("positive semi-definite")
        );
    }

    #[test]
    fn rotated_inertia_keeps_its_principal_moments() {
        let i = Inertia {
            xx: 2.0,
            yy: 3.0,
            zz: 4.0,
            xy: 0.1,
            xz: -0.2,
            yz: 0.3,
        };
        let r = Rotation3::from_euler_angles(0.3, -0.7, 1.1);
        let rotated = Inertia::from_matrix(&(r.matrix() * i.matrix() * r.matrix().transpose()));
        let e = |x: &Inertia| {
            let mut v: Vec<f64> = SymmetricEigen::new(x.matrix())
                .eigenvalues
                .iter()
                .copied()
                .collect();
            v.sort_by(f64::total_cmp);
            v
        };
        for (a, b) in e(&i).iter().zip(e(&rotated)) {
            assert!((a - b).abs() < 1e-14);
        }
    }
}
