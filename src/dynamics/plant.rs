//! The robot with its motors and drive as an ODE, the state layout, and the outputs computed
//! from a state.
//!
//! State `x = [r_base (3, inertial), quaternion w x y z (base → inertial), ω_base (3, base
//! frame), v_base (3, velocity of the base CM in base frame), q (n), dq (n), current (n)]`.
//! Motors, eq. (26) with gear ratio `N`: `L di/dt = V - R i - K N dq`; generalized force on
//! `q`: `N (K i - b N dq)`. Locked joints: `q` stays at its start value exactly (`dq = 0`,
//! `q̈ = 0`); the motor current still evolves (no back-EMF, rotor locked).

// Index loops over parallel per-joint arrays read closer to the equations than zipped iterators.
#![allow(clippy::needless_range_loop)]

use nalgebra::{Matrix3, Vector3};

use super::algorithms::{
    crba, dense_mass_matrix, first_moment, forward_dynamics, kinematics, momentum, quadratic_form,
    rnea_bias,
};
use super::cpu::CpuPath;
use super::data::MultibodyData;
use super::model::{MotorModel, MultibodyModel};
use super::real::{Real, clamp};
use super::servo::Servo;
use super::signals::{Drive, Inputs, JointOutputs, Outputs};
use super::spatial::Motion;
use crate::robot::Robot;

/// Where the parts of the state vector start (see the module documentation): the one
/// definition of the layout, for the plant and for a wrapper that exchanges the state
/// ([`Simulator::state_offsets`](super::Simulator::state_offsets)).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StateLayout {
    n: usize,
}

impl StateLayout {
    pub const POS: usize = 0;
    pub const QUAT: usize = 3;
    pub const OMEGA: usize = 7;
    pub const VEL: usize = 10;
    /// The base part's length: where the joint parts start.
    const BASE: usize = Self::VEL + 3;

    pub fn of(n_joints: usize) -> Self {
        StateLayout { n: n_joints }
    }
    pub fn n_joints(self) -> usize {
        self.n
    }
    pub fn q(self) -> usize {
        Self::BASE
    }
    pub fn dq(self) -> usize {
        Self::BASE + self.n
    }
    pub fn current(self) -> usize {
        Self::BASE + 2 * self.n
    }
    pub fn state_len(self) -> usize {
        Self::BASE + 3 * self.n
    }
}

/// In the number type `T`: `f64` to simulate, a dual number for directional derivatives.
pub(crate) struct Plant<T = f64> {
    pub model: MultibodyModel<T>,
    pub data: MultibodyData<T>,
    pub motors: Vec<MotorModel>,
    pub layout: StateLayout,
    pub drive: Drive,
    servo: Servo<T>,
    /// Per joint: the yaw of its origin, so that planar absolute link angles are
    /// `parent + yaw + q`.
    origin_yaw: Vec<f64>,
    /// Per-joint motor voltage and generalized motor force of the last evaluation.
    pub voltage: Vec<T>,
    pub tau: Vec<T>,
    /// The code path of [`Plant::rhs`]: only ever one this CPU runs.
    pub cpu_path: CpuPath,
}

impl<T: Real> Plant<T> {
    pub fn new(robot: &Robot, drive: Drive, servo: super::ServoGains) -> Self {
        let model = MultibodyModel::new(robot).cast::<T>();
        let data = MultibodyData::new(&model);
        let motors: Vec<MotorModel> = robot.joints().map(|j| MotorModel::of(&j.motor)).collect();
        let n = model.n;
        Plant {
            servo: Servo::new(servo, &model, &motors),
            origin_yaw: robot.joints().map(|j| j.origin.rpy[2]).collect(),
            motors,
            layout: StateLayout::of(n),
            drive,
            voltage: vec![T::zero(); n],
            tau: vec![T::zero(); n],
            cpu_path: CpuPath::detected(),
            model,
            data,
        }
    }

    /// `dx/dt` at `x`, `tau` seconds into the communication step whose inputs are `inputs`,
    /// on the plant's [`CpuPath`].
    pub fn rhs(
        &mut self,
        tau: f64,
        x: &[T],
        inputs: &Inputs<T>,
        dx: &mut [T],
    ) -> Result<(), String> {
        match self.cpu_path {
            #[cfg(target_arch = "x86_64")]
            // SAFETY: `cpu_path` is only ever a path this CPU runs (`CpuPath::runs_here`).
            CpuPath::Avx2Fma => unsafe { self.rhs_avx2_fma(tau, x, inputs, dx) },
            _ => self.rhs_inlined(tau, x, inputs, dx),
        }
    }

    /// [`Plant::rhs`] compiled for AVX2 and FMA: the algorithms it calls are inlined into
    /// it, so they are compiled for them too.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    fn rhs_avx2_fma(
        &mut self,
        tau: f64,
        x: &[T],
        inputs: &Inputs<T>,
        dx: &mut [T],
    ) -> Result<(), String> {
        self.rhs_inlined(tau, x, inputs, dx)
    }

    #[inline(always)]
    fn rhs_inlined(
        &mut self,
        tau: f64,
        x: &[T],
        inputs: &Inputs<T>,
        dx: &mut [T],
    ) -> Result<(), String> {
        let n = self.layout.n;
        // the per-joint parts, each exactly `n` long (no bounds checks in the loops below)
        let (q, dq, current) = joint_parts(x, n);
        let (model, data) = (&self.model, &mut self.data);
        let (motors, tau_motor) = (&self.motors[..n], &mut self.tau[..n]);
        let [omega, vel] = base_twist(x);
        kinematics(model, data, q);
        crba(model, data);
        rnea_bias(model, data, &Motion::new(omega, vel), dq);
        match self.drive {
            Drive::Voltage => self.voltage.copy_from_slice(&inputs.voltage),
            Drive::Servo => self.servo.voltages(
                model,
                data,
                motors,
                q,
                dq,
                current,
                inputs,
                inputs.age + tau,
                &mut self.voltage,
            )?,
        }
        for k in 0..n {
            let m = &motors[k];
            tau_motor[k] = (current[k] * m.k - dq[k] * (m.b * m.gear)) * m.gear;
        }
        forward_dynamics(model, data, tau_motor)?;
        base_pose_rates(x, dx);
        let (nu_base, q_dd) = data.nu_dot.split_at(6);
        dx[StateLayout::OMEGA..StateLayout::VEL + 3].copy_from_slice(nu_base);
        let (dx_q, dx_dq, dx_current) = joint_parts_mut(dx, n);
        let (joints, voltage, q_dd) = (&model.joints[..n], &self.voltage[..n], &q_dd[..n]);
        for k in 0..n {
            let m = &motors[k];
            dx_q[k] = if joints[k].locked { T::zero() } else { dq[k] };
            dx_dq[k] = q_dd[k];
            dx_current[k] = (voltage[k] - current[k] * m.r - dq[k] * (m.k * m.gear)) / m.l;
        }
        Ok(())
    }

    /// Servo drive: the reference motion as a state vector `tau` seconds into the
    /// communication step whose inputs are `inputs` ([`Servo::reference_state`] in the joint
    /// parts, which alone it writes), and its rate.
    pub fn reference_offset(
        &mut self,
        tau: f64,
        inputs: &Inputs<T>,
        offset: &mut [T],
        rate: &mut [T],
    ) -> Result<(), String> {
        let n = self.layout.n;
        let (q, dq, current) = joint_parts_mut(offset, n);
        let (dq_rate, ddq_rate, current_rate) = joint_parts_mut(rate, n);
        self.servo.reference_state(
            &self.model,
            &self.motors,
            inputs,
            inputs.age + tau,
            [q, dq, current],
            [dq_rate, ddq_rate, current_rate],
        )
    }

    /// Everything published about state `x` whose yaw branch is `theta_branch`; `rhs` must
    /// have just been evaluated at `x` (servo voltages, constraint torques).
    pub fn outputs(&mut self, x: &[T], theta_branch: f64, out: &mut Outputs<T>) {
        dense_mass_matrix(&self.model, &mut self.data);
        let lay = self.layout;
        let n = lay.n;
        let (model, data) = (&self.model, &self.data);
        let quat = quaternion(x);
        let rot = quat_matrix(quat);
        let r0 = Vector3::from_column_slice(&x[StateLayout::POS..StateLayout::POS + 3]);
        let [omega, vel] = base_twist(x);
        out.base_position = r0;
        out.base_quaternion = quat;
        out.base_velocity = rot * vel;
        out.base_omega = rot * omega;
        let yaw = rot[(1, 0)].atan2(rot[(0, 0)]);
        let turn = yaw - theta_branch;
        out.base_theta = turn
            - std::f64::consts::TAU * (turn.value() / std::f64::consts::TAU).round()
            + theta_branch;
        out.base_pitch = clamp(-rot[(2, 0)], -T::one(), T::one()).asin();
        out.base_roll = rot[(2, 1)].atan2(rot[(2, 2)]);
        let dim = model.dim;
        for k in 0..n {
            let joint = &model.joints[k];
            let parent_theta = if joint.parent == 0 {
                out.base_theta
            } else {
                out.joints[joint.parent - 1].theta
            };
            let torque = if joint.locked {
                let row = &data.h[(6 + k) * dim..(7 + k) * dim];
                let inertial = row.iter().zip(&data.nu_dot);
                inertial.fold(T::zero(), |sum, (a, b)| sum + *a * *b) + data.c[6 + k]
            } else {
                self.tau[k]
            };
            out.joints[k] = JointOutputs {
                q: x[lay.q() + k],
                dq: x[lay.dq() + k],
                theta: parent_theta + self.origin_yaw[k] + x[lay.q() + k],
                current: x[lay.current() + k],
                torque,
                voltage: self.voltage[k],
            };
        }
        for (tip, &(body, local)) in out.tips.iter_mut().zip(&model.tips) {
            let b = &data.bodies[body];
            let p = b.pos + b.rot * local;
            tip.position = r0 + rot * p;
            tip.velocity = rot * b.vel.point_velocity(&p);
        }
        let c = first_moment(model, data) / model.total_mass();
        out.cm = r0 + rot * c;
        let mut nu_buf = [T::zero(); 6];
        nu_buf.copy_from_slice(&x[StateLayout::OMEGA..StateLayout::VEL + 3]);
        let dq = &x[lay.dq()..lay.dq() + n];
        let hb = momentum(model, data, &nu_buf, dq);
        out.momentum = rot * hb.lin;
        // About the system CM the angular momentum does not depend on the base velocity (a
        // common translation of every body): computed without it, not even by rounding.
        nu_buf[3..6].fill(T::zero());
        let spin = momentum(model, data, &nu_buf, dq);
        out.angular_momentum = rot * (spin.ang - c.cross(&spin.lin));
        nu_buf.copy_from_slice(&x[StateLayout::OMEGA..StateLayout::VEL + 3]);
        out.energy = quadratic_form(model, data, &nu_buf, dq) * 0.5;
    }
}

/// `q`, `dq` and `current` of a state with `n` joints.
fn joint_parts<T>(x: &[T], n: usize) -> (&[T], &[T], &[T]) {
    let lay = StateLayout::of(n);
    let (q, rest) = x[lay.q()..lay.state_len()].split_at(n);
    let (dq, current) = rest.split_at(n);
    (q, dq, current)
}

fn joint_parts_mut<T>(x: &mut [T], n: usize) -> (&mut [T], &mut [T], &mut [T]) {
    let lay = StateLayout::of(n);
    let (q, rest) = x[lay.q()..lay.state_len()].split_at_mut(n);
    let (dq, current) = rest.split_at_mut(n);
    (q, dq, current)
}

/// The attitude quaternion `[w, x, y, z]` of a state (not necessarily of unit norm).
fn quaternion<T: Real>(x: &[T]) -> [T; 4] {
    let q = &x[StateLayout::QUAT..StateLayout::QUAT + 4];
    [q[0], q[1], q[2], q[3]]
}

/// `[ω, v]` of the base, in the base frame.
fn base_twist<T: Real>(x: &[T]) -> [Vector3<T>; 2] {
    let nu = &x[StateLayout::OMEGA..StateLayout::VEL + 3];
    [
        Vector3::new(nu[0], nu[1], nu[2]),
        Vector3::new(nu[3], nu[4], nu[5]),
    ]
}

/// The rates of the base position and quaternion (`dx[0..7]`), the only part of the
/// right-hand side that depends on the quaternion (and nothing depends on the position).
pub(crate) fn base_pose_rates<T: Real>(x: &[T], dx: &mut [T]) {
    let [omega, vel] = base_twist(x);
    let q = quaternion(x);
    let rot = quat_matrix(q);
    let dr = rot * vel;
    dx[StateLayout::POS..StateLayout::POS + 3].copy_from_slice(dr.as_slice());
    let (w, v) = (q[0], Vector3::new(q[1], q[2], q[3]));
    dx[StateLayout::QUAT] = v.dot(&omega) * -0.5;
    let dv = (omega * w + v.cross(&omega)) * T::from(0.5);
    dx[StateLayout::QUAT + 1..StateLayout::QUAT + 4].copy_from_slice(dv.as_slice());
}

/// Scales the state's attitude quaternion to unit norm.
pub fn normalize_quaternion<T: Real>(x: &mut [T]) {
    let q = &mut x[StateLayout::QUAT..StateLayout::QUAT + 4];
    let norm = q.iter().fold(T::zero(), |sum, v| sum + *v * *v).sqrt();
    q.iter_mut().for_each(|v| *v /= norm);
}

/// Yaw (rotation about z, ZYX convention) of the state's quaternion.
pub(crate) fn yaw_of(x: &[f64]) -> f64 {
    let [w, qx, qy, qz] = quaternion(x);
    (2.0 * (w * qz + qx * qy)).atan2(1.0 - 2.0 * (qy * qy + qz * qz))
}

/// Rotation matrix of a (not necessarily unit) quaternion `(w, x, y, z)`.
pub(crate) fn quat_matrix<T: Real>([w, x, y, z]: [T; 4]) -> Matrix3<T> {
    let s = T::from(2.0) / (w * w + x * x + y * y + z * z);
    let one = T::one();
    Matrix3::new(
        one - s * (y * y + z * z),
        s * (x * y - w * z),
        s * (x * z + w * y),
        s * (x * y + w * z),
        one - s * (x * x + z * z),
        s * (y * z - w * x),
        s * (x * z - w * y),
        s * (y * z + w * x),
        one - s * (x * x + y * y),
    )
}

pub(crate) fn wrap_pi(a: f64) -> f64 {
    a - std::f64::consts::TAU * (a / std::f64::consts::TAU).round()
}
