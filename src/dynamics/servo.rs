//! The servo drive: feedforward from the reference motion, free-floating computed-torque
//! feedback, and a current loop through each motor's inductance, saturated at `V_max`.
//!
//! The references are extrapolated from the instant they were sampled (`τ` = time since then)
//! with their first four derivatives (rate, acceleration, jerk, snap):
//! `q_r = q_ref + dq_ref τ + ddq_ref τ²/2 + dddq_ref τ³/6 + ddddq_ref τ⁴/24` and its derivatives,
//! so that references held over several steps describe one continuous motion and sampled ones
//! join with an error of `O(h⁵)` in position, `O(h²)` in the jerk the voltage carries.
//! - Feedforward: `τ_ff(τ)`, the free-floating inverse dynamics of the reference motion
//!   (`H(q_r) [a_b; q̈_r] + C(q_r, ν_r) = [0; τ_ff]`, the base twist of `ν_r` the zero-momentum
//!   one for `dq_r`), and its rate `τ̇_ff`: the motor current that produces it,
//!   `i_ff = (τ_ff / N + b N dq) / K`, and its rate `di_ff/dt = (τ̇_ff / N + b N q̈_r) / K`.
//!   `τ_ff` is a function of the reference time alone, so it is evaluated on a grid of
//!   reference time (four Chebyshev–Lobatto nodes per [`SEGMENT`]) and interpolated with its
//!   derivative: one inverse dynamics per millisecond, whatever the integrator does.
//! - Feedback: `q̈_fb = kd (dq_r - dq) + kp (q_r - q)` through the free-floating inverse
//!   dynamics at the actual state (the linear part, no bias), as a current `i_fb` bounded by
//!   what `V_max` can slew at the position loop's bandwidth.
//! - Current loop: `V = R i_d + K N dq + L (di_ff/dt + kc (i_d - i))`, `i_d = i_ff + i_fb`,
//!   clamped to `±V_max`. With exact references and model and `kp = kd = kc = 0` this is pure
//!   feedforward and the robot follows the references exactly.
//!
//! Locked joints' motors get 0 V.

use super::algorithms::{inverse_free_floating, zero_momentum_inverse_dynamics};
use super::data::MultibodyData;
use super::error::{Setting, SimError};
use super::model::{MotorModel, MultibodyModel};
use super::signals::Inputs;

/// Servo gains.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ServoGains {
    /// Position gain (1/s²); default 100 (with `kd`: ω_n = 10 rad/s, critically damped).
    pub kp: f64,
    /// Rate gain (1/s); default 20.
    pub kd: f64,
    /// Current-loop bandwidth (1/s); default 200 (much faster than the position loop, slow
    /// enough not to make the ODE stiff for the explicit integrator).
    pub current_gain: f64,
    /// Voltage limit in V; default 24.
    pub v_max: f64,
}

impl Default for ServoGains {
    fn default() -> Self {
        ServoGains {
            kp: 100.0,
            kd: 20.0,
            current_gain: 200.0,
            v_max: 24.0,
        }
    }
}

impl ServoGains {
    pub fn check(&self) -> Result<(), SimError> {
        let gains = [
            (Setting::Kp, self.kp),
            (Setting::Kd, self.kd),
            (Setting::CurrentGain, self.current_gain),
        ];
        for (setting, value) in gains {
            if !(value.is_finite() && value >= 0.0) {
                return Err(SimError::Setting { setting, value });
            }
        }
        if !(self.v_max.is_finite() && self.v_max > 0.0) {
            return Err(SimError::Setting {
                setting: Setting::VMax,
                value: self.v_max,
            });
        }
        Ok(())
    }
}

/// Length of reference time over which the feedforward is one cubic (s).
pub const SEGMENT: f64 = 4e-3;

/// Chebyshev–Lobatto nodes of a segment, as fractions of it: `(1 - cos(kπ/3)) / 2`.
const NODES: [f64; 4] = [0.0, 0.25, 0.75, 1.0];

/// The references of one joint extrapolated `tau` after they were sampled:
/// `(q, dq, ddq, dddq)`.
pub fn extrapolate(inputs: &Inputs, k: usize, tau: f64) -> (f64, f64, f64, f64) {
    let (q, dq, a, j, s) = (
        inputs.q_ref[k],
        inputs.dq_ref[k],
        inputs.ddq_ref[k],
        inputs.dddq_ref[k],
        inputs.ddddq_ref[k],
    );
    (
        q + tau * (dq + tau * (0.5 * a + tau * (j / 6.0 + tau * s / 24.0))),
        dq + tau * (a + tau * (0.5 * j + tau * s / 6.0)),
        a + tau * (j + 0.5 * tau * s),
        j + tau * s,
    )
}

/// The feedforward torque on one segment of reference time: its value at the nodes, per joint.
struct Segment {
    index: i64,
    /// `[joint][node]`, flattened.
    torque: Vec<f64>,
}

/// The servo and its workspace.
pub(crate) struct Servo {
    gains: ServoGains,
    /// The reference motion's own multibody workspace (the feedforward is evaluated on it).
    reference: MultibodyData,
    /// The two most recent feedforward segments, and the references they were computed for.
    segments: [Segment; 2],
    computed_for: Inputs,
    q_r: Vec<f64>,
    dq_r: Vec<f64>,
    ddq_r: Vec<f64>,
    /// The feedforward torque and its rate at the current reference time.
    ff_torque: Vec<f64>,
    ff_rate: Vec<f64>,
    qdd_fb: Vec<f64>,
    tau_fb: Vec<f64>,
    /// The reference motion's inverse dynamics at one node.
    node_torque: Vec<f64>,
    /// Per joint, the bound of the feedback current: what the voltage limit can slew at the
    /// position loop's bandwidth, `V_max / (L √kp)`.
    i_fb_max: Vec<f64>,
}

impl Servo {
    pub fn new(gains: ServoGains, model: &MultibodyModel, motors: &[MotorModel]) -> Self {
        let n = motors.len();
        let segment = || Segment {
            index: i64::MIN,
            torque: vec![0.0; 4 * n],
        };
        Servo {
            gains,
            reference: MultibodyData::new(model),
            segments: [segment(), segment()],
            computed_for: Inputs::zeros(n),
            q_r: vec![0.0; n],
            dq_r: vec![0.0; n],
            ddq_r: vec![0.0; n],
            ff_torque: vec![0.0; n],
            ff_rate: vec![0.0; n],
            qdd_fb: vec![0.0; n],
            tau_fb: vec![0.0; n],
            node_torque: vec![0.0; n],
            i_fb_max: motors
                .iter()
                .map(|m| gains.v_max / (m.l * gains.kp.sqrt().max(1e-9)))
                .collect(),
        }
    }

    /// The free-floating inverse dynamics of the reference motion at reference time `tau`,
    /// into `node_torque`.
    fn reference_torque(
        &mut self,
        model: &MultibodyModel,
        inputs: &Inputs,
        tau: f64,
    ) -> Result<(), String> {
        for k in 0..model.n {
            let locked = model.joints[k].locked;
            let (q, dq, ddq, _) = extrapolate(inputs, k, tau);
            self.q_r[k] = if locked { inputs.q_ref[k] } else { q };
            self.dq_r[k] = if locked { 0.0 } else { dq };
            self.ddq_r[k] = if locked { 0.0 } else { ddq };
        }
        zero_momentum_inverse_dynamics(
            model,
            &mut self.reference,
            (&self.q_r, &self.dq_r, &self.ddq_r),
            &mut self.node_torque,
        )
    }

    /// The feedforward torque and its rate at reference time `tau`, per joint, into
    /// `ff_torque` and `ff_rate`, through the cached segment that holds `tau` (computed if
    /// needed).
    fn feedforward(
        &mut self,
        model: &MultibodyModel,
        inputs: &Inputs,
        tau: f64,
    ) -> Result<(), String> {
        if !same_references(&self.computed_for, inputs) {
            for s in &mut self.segments {
                s.index = i64::MIN;
            }
            for (dst, src) in [
                (&mut self.computed_for.q_ref, &inputs.q_ref),
                (&mut self.computed_for.dq_ref, &inputs.dq_ref),
                (&mut self.computed_for.ddq_ref, &inputs.ddq_ref),
                (&mut self.computed_for.dddq_ref, &inputs.dddq_ref),
                (&mut self.computed_for.ddddq_ref, &inputs.ddddq_ref),
            ] {
                dst.copy_from_slice(src);
            }
        }
        let index = (tau / SEGMENT).floor() as i64;
        let slot = match self.segments.iter().position(|s| s.index == index) {
            Some(slot) => slot,
            None => {
                // replace the older one: the other is the segment just before or after
                let slot = usize::from(self.segments[0].index > self.segments[1].index);
                let n = model.n;
                for (node, frac) in NODES.iter().enumerate() {
                    self.reference_torque(model, inputs, (index as f64 + frac) * SEGMENT)?;
                    for k in 0..n {
                        self.segments[slot].torque[4 * k + node] = self.node_torque[k];
                    }
                }
                self.segments[slot].index = index;
                slot
            }
        };
        // cubic Lagrange interpolation on the nodes, and its derivative
        let x = tau / SEGMENT - index as f64;
        let (weights, slopes) = lagrange(x);
        let nodes = self.segments[slot].torque.chunks_exact(4);
        for ((values, torque), rate) in nodes.zip(&mut self.ff_torque).zip(&mut self.ff_rate) {
            *torque = (0..4).map(|i| weights[i] * values[i]).sum();
            *rate = (0..4).map(|i| slopes[i] * values[i]).sum::<f64>() / SEGMENT;
        }
        Ok(())
    }

    /// The motor voltages at `(q, dq, current)`, `age` seconds after the references were
    /// sampled. Needs `crba` at this state in `data`.
    #[allow(clippy::too_many_arguments)]
    pub fn voltages(
        &mut self,
        model: &MultibodyModel,
        data: &MultibodyData,
        motors: &[MotorModel],
        q: &[f64],
        dq: &[f64],
        current: &[f64],
        inputs: &Inputs,
        age: f64,
        voltage: &mut [f64],
    ) -> Result<(), String> {
        self.feedforward(model, inputs, age)?;
        let g = self.gains;
        // every per-joint slice exactly `n` long: no bounds checks in the loops
        let n = model.n;
        let (joints, motors, q, dq) = (&model.joints[..n], &motors[..n], &q[..n], &dq[..n]);
        let (current, voltage) = (&current[..n], &mut voltage[..n]);
        let (qdd_fb, ddq_ref) = (&mut self.qdd_fb[..n], &mut self.ddq_r[..n]);
        for k in 0..n {
            qdd_fb[k] = if joints[k].locked {
                0.0
            } else {
                let (q_r, dq_r, ddq_r, _) = extrapolate(inputs, k, age);
                ddq_ref[k] = ddq_r;
                g.kd * (dq_r - dq[k]) + g.kp * (q_r - q[k])
            };
        }
        inverse_free_floating(model, data, qdd_fb, false, &mut self.tau_fb)?;
        let (tau_fb, i_fb_max) = (&self.tau_fb[..n], &self.i_fb_max[..n]);
        let (ff_torque, ff_rate) = (&self.ff_torque[..n], &self.ff_rate[..n]);
        for k in 0..n {
            let m = &motors[k];
            voltage[k] = if joints[k].locked {
                0.0
            } else {
                let rotor_rate = m.gear * dq[k];
                // Beyond this bound a large error (a reference step) would make the loop
                // oscillate with growing amplitude; within it the error decays at a bounded
                // torque.
                let i_fb = (tau_fb[k] / (m.gear * m.k)).clamp(-i_fb_max[k], i_fb_max[k]);
                let (i_ff, i_ff_rate) =
                    feedforward_current(m, (ff_torque[k], ff_rate[k]), (dq[k], ddq_ref[k]));
                let i_d = i_ff + i_fb;
                let v = m.r * i_d
                    + m.k * rotor_rate
                    + m.l * (i_ff_rate + g.current_gain * (i_d - current[k]));
                v.clamp(-g.v_max, g.v_max)
            };
        }
        Ok(())
    }
}

/// The motor current that produces the joint torque `τ` at joint rate `dq`, and its rate for
/// `τ̇` and `q̈`: `i = (τ / N + b N dq) / K`, `di/dt = (τ̇ / N + b N q̈) / K`.
fn feedforward_current(
    m: &MotorModel,
    (torque, torque_rate): (f64, f64),
    (dq, ddq): (f64, f64),
) -> (f64, f64) {
    (
        (torque / m.gear + m.b * (m.gear * dq)) / m.k,
        (torque_rate / m.gear + m.b * m.gear * ddq) / m.k,
    )
}

/// The voltage the servo feeds forward on an exactly tracked reference (`i = i_ff`, no
/// feedback): `V = R i + K N dq + L di/dt` with [`feedforward_current`]; before the `V_max`
/// clamp. The planner's `T_min` keeps it within `V_max`.
pub fn feedforward_voltage(
    motor: &crate::robot::Motor,
    torque: (f64, f64),
    motion: (f64, f64),
) -> f64 {
    let m = MotorModel::of(motor);
    let (i, di) = feedforward_current(&m, torque, motion);
    m.r * i + m.k * m.gear * motion.0 + m.l * di
}

/// The three nodes other than each node.
const OTHERS: [[usize; 3]; 4] = [[1, 2, 3], [0, 2, 3], [0, 1, 3], [0, 1, 2]];

/// `1 / Π_{j≠i} (x_i - x_j)` per node `i` of [`NODES`].
const INVERSE_DENOMINATORS: [f64; 4] = {
    let mut out = [0.0; 4];
    let mut i = 0;
    while i < 4 {
        let [a, b, c] = OTHERS[i];
        out[i] = 1.0 / ((NODES[i] - NODES[a]) * (NODES[i] - NODES[b]) * (NODES[i] - NODES[c]));
        i += 1;
    }
    out
};

/// Cubic Lagrange weights on [`NODES`] at `x` in [0, 1], and their derivatives:
/// `w_i = Π_{j≠i} (x - x_j) / Π_{j≠i} (x_i - x_j)`.
fn lagrange(x: f64) -> ([f64; 4], [f64; 4]) {
    let d = NODES.map(|xj| x - xj);
    let mut w = [0.0; 4];
    let mut slope = [0.0; 4];
    for i in 0..4 {
        let [a, b, c] = OTHERS[i].map(|j| d[j]);
        w[i] = a * b * c * INVERSE_DENOMINATORS[i];
        slope[i] = (a * b + a * c + b * c) * INVERSE_DENOMINATORS[i];
    }
    (w, slope)
}

fn same_references(a: &Inputs, b: &Inputs) -> bool {
    let same = |x: &[f64], y: &[f64]| x.iter().zip(y).all(|(p, q)| p.to_bits() == q.to_bits());
    same(&a.q_ref, &b.q_ref)
        && same(&a.dq_ref, &b.dq_ref)
        && same(&a.ddq_ref, &b.ddq_ref)
        && same(&a.dddq_ref, &b.dddq_ref)
        && same(&a.ddddq_ref, &b.ddddq_ref)
}
