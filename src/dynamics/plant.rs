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
use super::data::MultibodyData;
use super::model::{MotorModel, MultibodyModel};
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

pub(crate) struct Plant {
    pub model: MultibodyModel,
    pub data: MultibodyData,
    pub motors: Vec<MotorModel>,
    pub layout: StateLayout,
    pub drive: Drive,
    servo: Servo,
    /// Per joint: the yaw of its origin, so that planar absolute link angles are
    /// `parent + yaw + q`.
    origin_yaw: Vec<f64>,
    /// Per-joint motor voltage and generalized motor force of the last evaluation.
    pub voltage: Vec<f64>,
    pub tau: Vec<f64>,
}

impl Plant {
    pub fn new(robot: &Robot, drive: Drive, servo: super::ServoGains) -> Self {
        let model = MultibodyModel::new(robot);
        let data = MultibodyData::new(&model);
        let motors: Vec<MotorModel> = robot.joints().map(|j| MotorModel::of(&j.motor)).collect();
        let n = model.n;
        Plant {
            servo: Servo::new(servo, &model, &motors),
            origin_yaw: robot.joints().map(|j| j.origin.rpy[2]).collect(),
            motors,
            layout: StateLayout::of(n),
            drive,
            voltage: vec![0.0; n],
            tau: vec![0.0; n],
            model,
            data,
        }
    }

    /// `dx/dt` at `x`, `tau` seconds into the communication step whose inputs are `inputs`.
    pub fn rhs(
        &mut self,
        tau: f64,
        x: &[f64],
        inputs: &Inputs,
        dx: &mut [f64],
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
            tau_motor[k] = m.gear * (m.k * current[k] - m.b * m.gear * dq[k]);
        }
        forward_dynamics(model, data, tau_motor)?;
        base_pose_rates(x, dx);
        let (nu_base, q_dd) = data.nu_dot.split_at(6);
        dx[StateLayout::OMEGA..StateLayout::VEL + 3].copy_from_slice(nu_base);
        let (dx_q, dx_dq, dx_current) = joint_parts_mut(dx, n);
        let (joints, voltage, q_dd) = (&model.joints[..n], &self.voltage[..n], &q_dd[..n]);
        for k in 0..n {
            let m = &motors[k];
            dx_q[k] = if joints[k].locked { 0.0 } else { dq[k] };
            dx_dq[k] = q_dd[k];
            dx_current[k] = (voltage[k] - m.r * current[k] - m.k * m.gear * dq[k]) / m.l;
        }
        Ok(())
    }

    /// Everything published about state `x` whose yaw branch is `theta_branch`; `rhs` must
    /// have just been evaluated at `x` (servo voltages, constraint torques).
    pub fn outputs(&mut self, x: &[f64], theta_branch: f64, out: &mut Outputs) {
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
        out.base_theta = theta_branch + wrap_pi(yaw - theta_branch);
        out.base_pitch = (-rot[(2, 0)]).clamp(-1.0, 1.0).asin();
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
                row.iter()
                    .zip(&data.nu_dot)
                    .map(|(a, b)| a * b)
                    .sum::<f64>()
                    + data.c[6 + k]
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
        let mut nu_buf = [0.0; 6];
        nu_buf.copy_from_slice(&x[StateLayout::OMEGA..StateLayout::VEL + 3]);
        let dq = &x[lay.dq()..lay.dq() + n];
        let hb = momentum(model, data, &nu_buf, dq);
        out.momentum = rot * hb.lin;
        out.angular_momentum = rot * (hb.ang - c.cross(&hb.lin));
        out.energy = 0.5 * quadratic_form(model, data, &nu_buf, dq);
    }
}

/// `q`, `dq` and `current` of a state with `n` joints.
fn joint_parts(x: &[f64], n: usize) -> (&[f64], &[f64], &[f64]) {
    let lay = StateLayout::of(n);
    let (q, rest) = x[lay.q()..lay.state_len()].split_at(n);
    let (dq, current) = rest.split_at(n);
    (q, dq, current)
}

fn joint_parts_mut(x: &mut [f64], n: usize) -> (&mut [f64], &mut [f64], &mut [f64]) {
    let lay = StateLayout::of(n);
    let (q, rest) = x[lay.q()..lay.state_len()].split_at_mut(n);
    let (dq, current) = rest.split_at_mut(n);
    (q, dq, current)
}

/// The attitude quaternion `[w, x, y, z]` of a state (not necessarily of unit norm).
fn quaternion(x: &[f64]) -> [f64; 4] {
    let q = &x[StateLayout::QUAT..StateLayout::QUAT + 4];
    [q[0], q[1], q[2], q[3]]
}

/// `[ω, v]` of the base, in the base frame.
fn base_twist(x: &[f64]) -> [Vector3<f64>; 2] {
    let nu = &x[StateLayout::OMEGA..StateLayout::VEL + 3];
    [
        Vector3::new(nu[0], nu[1], nu[2]),
        Vector3::new(nu[3], nu[4], nu[5]),
    ]
}

/// The rates of the base position and quaternion (`dx[0..7]`), the only part of the
/// right-hand side that depends on the quaternion (and nothing depends on the position).
pub(crate) fn base_pose_rates(x: &[f64], dx: &mut [f64]) {
    let [omega, vel] = base_twist(x);
    let q = quaternion(x);
    let rot = quat_matrix(q);
    let dr = rot * vel;
    dx[StateLayout::POS..StateLayout::POS + 3].copy_from_slice(dr.as_slice());
    let (w, v) = (q[0], Vector3::new(q[1], q[2], q[3]));
    dx[StateLayout::QUAT] = -0.5 * v.dot(&omega);
    let dv = (omega * w + v.cross(&omega)) * 0.5;
    dx[StateLayout::QUAT + 1..StateLayout::QUAT + 4].copy_from_slice(dv.as_slice());
}

pub(crate) fn normalize_quaternion(x: &mut [f64]) {
    let q = &mut x[StateLayout::QUAT..StateLayout::QUAT + 4];
    let norm = q.iter().map(|v| v * v).sum::<f64>().sqrt();
    q.iter_mut().for_each(|v| *v /= norm);
}

/// Yaw (rotation about z, ZYX convention) of the state's quaternion.
pub(crate) fn yaw_of(x: &[f64]) -> f64 {
    let [w, qx, qy, qz] = quaternion(x);
    (2.0 * (w * qz + qx * qy)).atan2(1.0 - 2.0 * (qy * qy + qz * qz))
}

/// Rotation matrix of a (not necessarily unit) quaternion `(w, x, y, z)`.
pub(crate) fn quat_matrix([w, x, y, z]: [f64; 4]) -> Matrix3<f64> {
    let s = 2.0 / (w * w + x * x + y * y + z * z);
    Matrix3::new(
        1.0 - s * (y * y + z * z),
        s * (x * y - w * z),
        s * (x * z + w * y),
        s * (x * y + w * z),
        1.0 - s * (x * x + z * z),
        s * (y * z - w * x),
        s * (x * z - w * y),
        s * (y * z + w * x),
        1.0 - s * (x * x + y * y),
    )
}

pub(crate) fn wrap_pi(a: f64) -> f64 {
    a - std::f64::consts::TAU * (a / std::f64::consts::TAU).round()
}
