//! The servo drive: free-floating computed torque plus PD feedback, turned into motor voltages
//! by a current loop through each motor's inductance, saturated at `V_max`.
//!
//! With the references extrapolated from the instant they were sampled (`τ` = time since
//! then), `q_r = q_ref + dq_ref τ + ddq_ref τ²/2`, `dq_r = dq_ref + ddq_ref τ`, the desired
//! acceleration is `q̈_d = ddq_ref + kd (dq_r - dq) + kp (q_r - q)`; the base is unactuated, so
//! `τ_d` solves `H [a_base; q̈_d] + C = [0; τ_d]`. The current loop:
//! `i_d = (τ_d / N + b N dq) / K`, `V = R i_d + K N dq + L kc (i_d - i)`, clamped to
//! `±V_max`, so that in the linear range `di/dt = (kc + R/L) (i_d - i)`. Locked joints' motors
//! get 0 V.

use super::algorithms::inverse_free_floating;
use super::data::MultibodyData;
use super::model::MultibodyModel;
use super::plant::MotorModel;
use super::simulator::Inputs;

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
    pub fn check(&self) -> Result<(), String> {
        for (name, v) in [
            ("kp", self.kp),
            ("kd", self.kd),
            ("current_gain", self.current_gain),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(format!("{name} = {v}: must be finite and >= 0"));
            }
        }
        if !(self.v_max.is_finite() && self.v_max > 0.0) {
            return Err(format!("V_max = {}: must be finite and > 0", self.v_max));
        }
        Ok(())
    }
}

/// The servo and its workspace.
pub(crate) struct Servo {
    gains: ServoGains,
    /// Generalized force of the reference acceleration alone (with the bias), and of the PD
    /// correction on top of it.
    tau_ff: Vec<f64>,
    tau_fb: Vec<f64>,
    qdd_ff: Vec<f64>,
    qdd_fb: Vec<f64>,
    /// Per joint, the bound of the feedback current: what the voltage limit can slew at the
    /// position loop's bandwidth, `V_max / (L √kp)`.
    i_fb_max: Vec<f64>,
}

impl Servo {
    pub fn new(gains: ServoGains, motors: &[MotorModel]) -> Self {
        let n = motors.len();
        Servo {
            gains,
            tau_ff: vec![0.0; n],
            tau_fb: vec![0.0; n],
            qdd_ff: vec![0.0; n],
            qdd_fb: vec![0.0; n],
            i_fb_max: motors
                .iter()
                .map(|m| gains.v_max / (m.l * gains.kp.sqrt().max(1e-9)))
                .collect(),
        }
    }

    /// The motor voltages at `(q, dq, current)`, `age` seconds after the references were
    /// sampled. Needs `crba` and `rnea_bias` at this state.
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
        let g = &self.gains;
        // Feedforward: the free-floating inverse dynamics of the reference acceleration;
        // feedback: the computed torque of the PD correction on top of it. The inverse
        // dynamics is affine in q̈, so both come from one solve.
        for (k, joint) in model.joints.iter().enumerate() {
            (self.qdd_ff[k], self.qdd_fb[k]) = if joint.locked {
                (0.0, 0.0)
            } else {
                let acc = inputs.ddq_ref[k];
                let rate_ref = inputs.dq_ref[k] + acc * age;
                let pos_ref = inputs.q_ref[k] + (inputs.dq_ref[k] + 0.5 * acc * age) * age;
                (acc, g.kd * (rate_ref - dq[k]) + g.kp * (pos_ref - q[k]))
            };
        }
        inverse_free_floating(
            model,
            data,
            &self.qdd_ff,
            &self.qdd_fb,
            &mut self.tau_ff,
            &mut self.tau_fb,
        )?;
        for (k, (joint, m)) in model.joints.iter().zip(motors).enumerate() {
            voltage[k] = if joint.locked {
                0.0
            } else {
                let rotor_rate = m.gear * dq[k];
                // Beyond this bound a large error (a reference step) would make the loop
                // oscillate with growing amplitude; within it the error decays at a bounded
                // torque.
                let i_fb_max = self.i_fb_max[k];
                let i_fb = (self.tau_fb[k] / (m.gear * m.k)).clamp(-i_fb_max, i_fb_max);
                let i_d = (self.tau_ff[k] / m.gear + m.b * rotor_rate) / m.k + i_fb;
                let v = m.r * i_d + m.k * rotor_rate + m.l * g.current_gain * (i_d - current[k]);
                v.clamp(-g.v_max, g.v_max)
            };
        }
        Ok(())
    }
}
