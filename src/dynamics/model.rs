//! The multibody model: the constant description of the floating-base tree the algorithms
//! run on (Pinocchio's `Model`); the workspace they fill is [`super::data::MultibodyData`]. The
//! motors' electrical and gear constants sit beside it ([`MotorModel`]).
//!
//! Body `b = k + 1` is the link of joint `k`; body 0 is the base, whose frame sits at its CM.
//! Rotor `k` is a massless axisymmetric body on the parent of joint `k` (axial inertia `J`,
//! transverse `J/2`) spinning at `N_k dq_k` relative to it.

use nalgebra::{Matrix3, Vector3};

use super::real::Real;
use super::spatial::{Inertia, skew};
use crate::robot::Robot;

/// A body's inertia about its CM in its own frame; isotropic tensors (the paper's links) skip
/// the rotation into the base frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum CmInertia<T = f64> {
    Isotropic(T),
    Full(Matrix3<T>),
}

/// The geometry and inertia in the number type `T` the algorithms run in; the rotor and gear
/// constants are `f64`.
#[derive(Clone, Debug)]
pub(crate) struct JointModel<T = f64> {
    /// Parent body (0 = base).
    pub parent: usize,
    /// Joint position in the parent frame, and the rotation of the joint frame in the parent
    /// frame (`None`: identity, the common case).
    pub offset: Vector3<T>,
    pub origin_rotation: Option<Matrix3<T>>,
    /// Unit axis in the joint frame, with its outer product and skew matrix.
    pub axis: Vector3<T>,
    pub axis_outer: Matrix3<T>,
    pub axis_skew: Matrix3<T>,
    /// `Some(i)` if the axis is the coordinate axis `e_i` (the planar robot's `+z`): the
    /// rotation then mixes two columns of the parent's rotation only.
    pub coordinate_axis: Option<usize>,
    /// Link mass, CM in the link frame and inertia about the CM.
    pub mass: f64,
    pub cm: Vector3<T>,
    pub inertia: CmInertia<T>,
    pub rotor_j: f64,
    pub gear: f64,
    /// `N J` (rotor coupling to the parent's DOF) and `N² J` (reflected rotor inertia).
    pub gear_j: f64,
    pub gear2_j: f64,
    pub locked: bool,
    /// Free joints: index among its arm's free joints and where its row starts in the arm
    /// blocks of `H`.
    pub free: Option<(usize, usize)>,
}

#[derive(Clone, Debug)]
pub(crate) struct MultibodyModel<T = f64> {
    pub n: usize,
    /// Number of generalized velocities, `6 + n`.
    pub dim: usize,
    /// The base's spatial inertia about its CM.
    pub base: Inertia<T>,
    pub joints: Vec<JointModel<T>>,
    /// Per arm: body carrying the tip and the tip point in that body's frame.
    pub tips: Vec<(usize, Vector3<T>)>,
    /// Unlocked joints, arm by arm, and each arm's `(start, count, offset)`: its range in
    /// `free_joints` and the offset of its block in the arm blocks. `H` has no entries between
    /// different arms, so the solve eliminates the arms one by one (a Schur complement onto
    /// the base) instead of factoring the whole matrix.
    pub free_joints: Vec<usize>,
    pub arm_free: Vec<(usize, usize, usize)>,
    /// Total length of the arm blocks.
    pub block_len: usize,
}

impl MultibodyModel {
    /// The tree of `robot` (assumed validated).
    pub fn new(robot: &Robot) -> Self {
        let mut joints = Vec::new();
        let mut tips = Vec::new();
        for arm in &robot.arms {
            let mut parent = 0;
            for joint in &arm.joints {
                let axis = Vector3::from(joint.axis);
                let rotation = joint.origin.rotation();
                let (gear, rotor_j) = (joint.motor.N, joint.motor.J);
                let link = &joint.link;
                joints.push(JointModel {
                    parent,
                    offset: joint.origin.translation(),
                    origin_rotation: (joint.origin.rpy != [0.0; 3]).then(|| rotation.into_inner()),
                    axis,
                    axis_outer: axis * axis.transpose(),
                    axis_skew: skew(&axis),
                    coordinate_axis: (0..3).find(|&i| axis == Vector3::ith(i, 1.0)),
                    mass: link.mass,
                    cm: Vector3::from(link.cm),
                    inertia: if link.inertia.is_isotropic() {
                        CmInertia::Isotropic(link.inertia.xx)
                    } else {
                        CmInertia::Full(link.inertia.matrix())
                    },
                    rotor_j,
                    gear,
                    gear_j: gear * rotor_j,
                    gear2_j: gear * (gear * rotor_j),
                    locked: joint.lock,
                    free: None,
                });
                parent = joints.len();
            }
            tips.push((parent, Vector3::from(arm.tip)));
        }
        let n = joints.len();
        let mut free_joints = Vec::new();
        let mut arm_free = Vec::new();
        let (mut first, mut block_len) = (0, 0);
        for arm in &robot.arms {
            let start = free_joints.len();
            free_joints.extend((first..first + arm.joints.len()).filter(|&k| !joints[k].locked));
            let count = free_joints.len() - start;
            for (r, &k) in free_joints[start..].iter().enumerate() {
                joints[k].free = Some((r, block_len + r * count));
            }
            arm_free.push((start, count, block_len));
            block_len += count * count;
            first += arm.joints.len();
        }
        MultibodyModel {
            n,
            dim: 6 + n,
            base: Inertia::from_cm(
                robot.base.mass,
                Vector3::zeros(),
                robot.base.inertia.matrix(),
            ),
            joints,
            tips,
            free_joints,
            arm_free,
            block_len,
        }
    }

    /// The same model in the number type `U`.
    pub fn cast<U: Real>(&self) -> MultibodyModel<U> {
        let v = |v: &Vector3<f64>| v.map(U::from);
        let m = |m: &Matrix3<f64>| m.map(U::from);
        MultibodyModel {
            n: self.n,
            dim: self.dim,
            base: Inertia {
                m: U::from(self.base.m),
                h: v(&self.base.h),
                ibar: m(&self.base.ibar),
            },
            joints: self
                .joints
                .iter()
                .map(|j| JointModel {
                    parent: j.parent,
                    offset: v(&j.offset),
                    origin_rotation: j.origin_rotation.as_ref().map(m),
                    axis: v(&j.axis),
                    axis_outer: m(&j.axis_outer),
                    axis_skew: m(&j.axis_skew),
                    coordinate_axis: j.coordinate_axis,
                    mass: j.mass,
                    cm: v(&j.cm),
                    inertia: match &j.inertia {
                        CmInertia::Isotropic(i) => CmInertia::Isotropic(U::from(*i)),
                        CmInertia::Full(i) => CmInertia::Full(m(i)),
                    },
                    rotor_j: j.rotor_j,
                    gear: j.gear,
                    gear_j: j.gear_j,
                    gear2_j: j.gear2_j,
                    locked: j.locked,
                    free: j.free,
                })
                .collect(),
            tips: self.tips.iter().map(|(b, p)| (*b, v(p))).collect(),
            free_joints: self.free_joints.clone(),
            arm_free: self.arm_free.clone(),
            block_len: self.block_len,
        }
    }
}

impl<T: Real> MultibodyModel<T> {
    /// Total mass of the bodies (rotors are massless).
    pub fn total_mass(&self) -> T {
        self.base.m + self.joints.iter().map(|j| j.mass).sum::<f64>()
    }
}

/// The electrical and gear constants of one joint's motor (the rotor's inertia is in the
/// multibody model).
#[derive(Clone, Copy, Debug)]
pub(crate) struct MotorModel {
    pub k: f64,
    pub b: f64,
    pub r: f64,
    pub l: f64,
    pub gear: f64,
}

impl MotorModel {
    pub fn of(motor: &crate::robot::Motor) -> Self {
        MotorModel {
            k: motor.K,
            b: motor.b,
            r: motor.R,
            l: motor.L,
            gear: motor.N,
        }
    }
}
