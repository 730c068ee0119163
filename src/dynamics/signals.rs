//! What drives the plant and what it publishes: the drive, the inputs held over a
//! communication step, the outputs at a state.

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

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
pub struct Inputs {
    pub voltage: Vec<f64>,
    pub q_ref: Vec<f64>,
    pub dq_ref: Vec<f64>,
    pub ddq_ref: Vec<f64>,
    pub dddq_ref: Vec<f64>,
    pub ddddq_ref: Vec<f64>,
    /// Time since the references were sampled (0 when they were just set): the servo
    /// extrapolates them over `age + τ`, so references held over several steps describe one
    /// continuous motion.
    pub age: f64,
}

impl Inputs {
    pub fn zeros(n_joints: usize) -> Self {
        Inputs {
            voltage: vec![0.0; n_joints],
            q_ref: vec![0.0; n_joints],
            dq_ref: vec![0.0; n_joints],
            ddq_ref: vec![0.0; n_joints],
            dddq_ref: vec![0.0; n_joints],
            ddddq_ref: vec![0.0; n_joints],
            age: 0.0,
        }
    }

    /// The values of one input, per joint.
    pub fn signal(&self, input: Input) -> &[f64] {
        match input {
            Input::Voltage => &self.voltage,
            Input::QRef => &self.q_ref,
            Input::DqRef => &self.dq_ref,
            Input::DdqRef => &self.ddq_ref,
            Input::DddqRef => &self.dddq_ref,
            Input::DdddqRef => &self.ddddq_ref,
        }
    }

    pub fn signal_mut(&mut self, input: Input) -> &mut [f64] {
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
    pub(crate) fn copy_from(&mut self, src: &Inputs) {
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
pub struct JointOutputs {
    pub q: f64,
    pub dq: f64,
    /// Absolute link angle `base_theta + Σ (origin yaw + q)` along the chain (meaningful for
    /// planar robots).
    pub theta: f64,
    pub current: f64,
    /// Torque the joint delivers to its link: `N (K i - b N dq)` for a free joint, the
    /// constraint torque (motor included) for a locked joint.
    pub torque: f64,
    /// Applied motor voltage (after saturation in servo mode).
    pub voltage: f64,
}

#[derive(Clone, Debug, Default, PartialEq)]
pub struct TipOutputs {
    pub position: Vector3<f64>,
    pub velocity: Vector3<f64>,
}

/// Everything the wrapper publishes; all vectors inertial.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Outputs {
    /// Base CM.
    pub base_position: Vector3<f64>,
    pub base_velocity: Vector3<f64>,
    /// Base attitude (base → inertial), `[w, x, y, z]`.
    pub base_quaternion: [f64; 4],
    /// ZYX angles of the attitude; the yaw `base_theta` is unwrapped continuously.
    pub base_theta: f64,
    pub base_pitch: f64,
    pub base_roll: f64,
    /// Inertial angular velocity of the base.
    pub base_omega: Vector3<f64>,
    pub joints: Vec<JointOutputs>,
    pub tips: Vec<TipOutputs>,
    pub cm: Vector3<f64>,
    /// Linear momentum.
    pub momentum: Vector3<f64>,
    /// Angular momentum about the system CM, rotors included.
    pub angular_momentum: Vector3<f64>,
    /// Kinetic energy, rotors included.
    pub energy: f64,
}
