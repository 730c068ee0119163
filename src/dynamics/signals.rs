//! What drives the plant and what it publishes: the drive, the inputs held over a
//! communication step, the outputs at a state.

use nalgebra::{Scalar, Vector3};
use serde::{Deserialize, Serialize};

use super::real::Real;

/// How the motor voltages are produced.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Drive {
    /// The `voltage` inputs go straight to the motors (no saturation).
    Voltage,
    /// The servo tracks `q_ref` with its first four derivatives and produces voltages within
    /// `v_max`.
    Servo,
}

/// One of the per-joint [`Inputs`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Input {
    Voltage,
    QRef,
    DqRef,
    DdqRef,
    DddqRef,
    DdddqRef,
}

impl Input {
    pub const ALL: [Input; 6] = [
        Input::Voltage,
        Input::QRef,
        Input::DqRef,
        Input::DdqRef,
        Input::DddqRef,
        Input::DdddqRef,
    ];

    /// The field of [`Inputs`] that holds it.
    pub fn field(self) -> &'static str {
        match self {
            Input::Voltage => "voltage",
            Input::QRef => "q_ref",
            Input::DqRef => "dq_ref",
            Input::DdqRef => "ddq_ref",
            Input::DddqRef => "dddq_ref",
            Input::DdddqRef => "ddddq_ref",
        }
    }
}

/// Inputs held over a communication step, one entry per joint (arm order, then joint order).
/// `voltage` is used by [`Drive::Voltage`], the references by [`Drive::Servo`].
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Inputs<T = f64> {
    pub voltage: Vec<T>,
    pub q_ref: Vec<T>,
    pub dq_ref: Vec<T>,
    pub ddq_ref: Vec<T>,
    pub dddq_ref: Vec<T>,
    pub ddddq_ref: Vec<T>,
    /// Time since the references were sampled (0 when they were just set): the servo
    /// extrapolates them over `age + τ`, so references held over several steps describe one
    /// continuous motion.
    pub age: f64,
}

impl<T: Real> Inputs<T> {
    pub fn zeros(n_joints: usize) -> Self {
        let zeros = || vec![T::zero(); n_joints];
        Inputs {
            voltage: zeros(),
            q_ref: zeros(),
            dq_ref: zeros(),
            ddq_ref: zeros(),
            dddq_ref: zeros(),
            ddddq_ref: zeros(),
            age: 0.0,
        }
    }

    /// The values of one input, per joint.
    pub fn signal(&self, input: Input) -> &[T] {
        match input {
            Input::Voltage => &self.voltage,
            Input::QRef => &self.q_ref,
            Input::DqRef => &self.dq_ref,
            Input::DdqRef => &self.ddq_ref,
            Input::DddqRef => &self.dddq_ref,
            Input::DdddqRef => &self.ddddq_ref,
        }
    }

    pub fn signal_mut(&mut self, input: Input) -> &mut [T] {
        match input {
            Input::Voltage => &mut self.voltage,
            Input::QRef => &mut self.q_ref,
            Input::DqRef => &mut self.dq_ref,
            Input::DdqRef => &mut self.ddq_ref,
            Input::DddqRef => &mut self.dddq_ref,
            Input::DdddqRef => &mut self.ddddq_ref,
        }
    }

    /// `self = src` without allocating (same lengths).
    pub(crate) fn copy_from(&mut self, src: &Inputs<T>) {
        for (dst, src) in [
            (&mut self.voltage, &src.voltage),
            (&mut self.q_ref, &src.q_ref),
            (&mut self.dq_ref, &src.dq_ref),
            (&mut self.ddq_ref, &src.ddq_ref),
            (&mut self.dddq_ref, &src.dddq_ref),
            (&mut self.ddddq_ref, &src.ddddq_ref),
        ] {
            dst.copy_from_slice(src);
        }
        self.age = src.age;
    }
}

#[derive(Clone, Debug, Default, PartialEq)]
pub struct JointOutputs<T = f64> {
    pub q: T,
    pub dq: T,
    /// Absolute link angle `base_theta + Σ (origin yaw + q)` along the chain (meaningful for
    /// planar robots).
    pub theta: T,
    pub current: T,
    /// Torque the joint delivers to its link: `N (K i - b N dq)` for a free joint, the
    /// constraint torque (motor included) for a locked joint.
    pub torque: T,
    /// Applied motor voltage (after saturation in servo mode).
    pub voltage: T,
}

#[derive(Clone, Debug, Default, PartialEq)]
pub struct TipOutputs<T: Scalar = f64> {
    pub position: Vector3<T>,
    pub velocity: Vector3<T>,
}

/// Everything the wrapper publishes; all vectors inertial.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Outputs<T: Scalar = f64> {
    /// Base CM.
    pub base_position: Vector3<T>,
    pub base_velocity: Vector3<T>,
    /// Base attitude (base → inertial), `[w, x, y, z]`.
    pub base_quaternion: [T; 4],
    /// ZYX angles of the attitude; the yaw `base_theta` is unwrapped continuously.
    pub base_theta: T,
    pub base_pitch: T,
    pub base_roll: T,
    /// Inertial angular velocity of the base.
    pub base_omega: Vector3<T>,
    pub joints: Vec<JointOutputs<T>>,
    pub tips: Vec<TipOutputs<T>>,
    pub cm: Vector3<T>,
    /// Linear momentum.
    pub momentum: Vector3<T>,
    /// Angular momentum about the system CM, rotors included.
    pub angular_momentum: Vector3<T>,
    /// Kinetic energy, rotors included.
    pub energy: T,
}

impl<T: Real> Outputs<T> {
    /// Zero outputs of a robot with `n_joints` joints and `n_tips` arms.
    pub fn zeros(n_joints: usize, n_tips: usize) -> Self {
        let o = T::zero();
        let v = Vector3::zeros();
        let joint = JointOutputs {
            q: o,
            dq: o,
            theta: o,
            current: o,
            torque: o,
            voltage: o,
        };
        Outputs {
            base_position: v,
            base_velocity: v,
            base_quaternion: [o; 4],
            base_theta: o,
            base_pitch: o,
            base_roll: o,
            base_omega: v,
            joints: vec![joint; n_joints],
            tips: vec![
                TipOutputs {
                    position: v,
                    velocity: v,
                };
                n_tips
            ],
            cm: v,
            momentum: v,
            angular_momentum: v,
            energy: o,
        }
    }

    /// `out` with every number of `self` mapped by `f` (same sizes; does not allocate).
    pub fn map_into(&self, f: impl Fn(T) -> f64, out: &mut Outputs) {
        let v = |v: &Vector3<T>| v.map(&f);
        out.base_position = v(&self.base_position);
        out.base_velocity = v(&self.base_velocity);
        out.base_quaternion = self.base_quaternion.map(&f);
        out.base_theta = f(self.base_theta);
        out.base_pitch = f(self.base_pitch);
        out.base_roll = f(self.base_roll);
        out.base_omega = v(&self.base_omega);
        for (o, j) in out.joints.iter_mut().zip(&self.joints) {
            *o = JointOutputs {
                q: f(j.q),
                dq: f(j.dq),
                theta: f(j.theta),
                current: f(j.current),
                torque: f(j.torque),
                voltage: f(j.voltage),
            };
        }
        for (o, t) in out.tips.iter_mut().zip(&self.tips) {
            o.position = v(&t.position);
            o.velocity = v(&t.velocity);
        }
        out.cm = v(&self.cm);
        out.momentum = v(&self.momentum);
        out.angular_momentum = v(&self.angular_momentum);
        out.energy = f(self.energy);
    }
}
