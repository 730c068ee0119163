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
//!   reference time (four Chebyshev–Lobatto nodes per [`SEGMENT`], the end node shared with
//!   the next segment) and interpolated with its derivative: 1.5 inverse dynamics per
//!   millisecond of reference time, whatever the integrator does (one in all for references
//!   at rest).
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
use super::model::{JointModel, MotorModel, MultibodyModel};
use super::real::{Real, clamp, same_slices};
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
    /// How far new references may part from the extrapolation of those in use and still
    /// continue the integrator's step (`references_parting`); 0: only references held bit
    /// for bit do. Default `DEFAULT_REFERENCE_TOLERANCE`.
    pub reference_tolerance: f64,
}

/// Default of [`ServoGains::reference_tolerance`]: a hundredth of the integrator's default
/// `rtol` (1e-10) and its `atol` (1e-12, rad for the angles), ten thousand times the rounding
/// of a reference sample of order 1 rad.
pub const DEFAULT_REFERENCE_TOLERANCE: f64 = 1e-14;

impl Default for ServoGains {
    fn default() -> Self {
        ServoGains {
            kp: 100.0,
            kd: 20.0,
            current_gain: 200.0,
            v_max: 24.0,
            reference_tolerance: DEFAULT_REFERENCE_TOLERANCE,
        }
    }
}

impl ServoGains {
    pub fn check(&self) -> Result<(), SimError> {
        let gains = [
            (Setting::Kp, self.kp),
            (Setting::Kd, self.kd),
            (Setting::CurrentGain, self.current_gain),
            (Setting::ReferenceTolerance, self.reference_tolerance),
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

/// Length of reference time over which the feedforward is one cubic (s): short enough that
/// the cubic's rate, which the voltage feeds forward through the inductance, is the torque's
/// rate to about 1e-6 V on the paper's motions.
pub const SEGMENT: f64 = 2e-3;

/// The longest integrator step in servo drive (s): the feedforward is only C⁰ where its
/// cubics join, and the error estimate of a step across many joins would miss their kinks.
pub const MAX_STEP: f64 = 4e-3;

/// How many feedforward segments are kept: an integrator step may span several, and the
/// dense output goes back inside the last.
const SEGMENTS_KEPT: usize = 4;

/// Chebyshev–Lobatto nodes of a segment, as fractions of it: `(1 - cos(kπ/3)) / 2`.
const NODES: [f64; 4] = [0.0, 0.25, 0.75, 1.0];

/// The references of one joint extrapolated `tau` after they were sampled:
/// `(q, dq, ddq, dddq)`.
pub fn extrapolate<T: Real>(inputs: &Inputs<T>, k: usize, tau: f64) -> (T, T, T, T) {
    let (q, dq, a, j, s) = (
        inputs.q_ref[k],
        inputs.dq_ref[k],
        inputs.ddq_ref[k],
        inputs.dddq_ref[k],
        inputs.ddddq_ref[k],
    );
    (
        q + (dq + (a * 0.5 + (j / 6.0 + s * tau / 24.0) * tau) * tau) * tau,
        dq + (a + (j * 0.5 + s * tau / 6.0) * tau) * tau,
        a + (j + s * (0.5 * tau)) * tau,
        j + s * tau,
    )
}

/// How far references `new` part from the motion of `old` (sampled `old_age` before `new`
/// was), relative to the mixed scale of the integrator's error norm: the largest over the
/// joints of `Σ_k |Δ_k| H^k / k! / (1 rad + |q_ref|)`, a bound on how far their extrapolated
/// angles part over the longest servo step `H` = [`MAX_STEP`] (`Δ_k` the difference of the
/// `k`-th derivatives at the instant `new` describes). A locked joint holds `q_ref`
/// unextrapolated: its `q_ref` counts alone.
pub(crate) fn references_parting(
    joints: &[JointModel],
    (old, old_age): (&Inputs, f64),
    new: &Inputs,
) -> f64 {
    const H: f64 = MAX_STEP;
    const WEIGHTS: [f64; 5] = [1.0, H, H * H / 2.0, H * H * H / 6.0, H * H * H * H / 24.0];
    let parting = |k: usize, joint: &JointModel| {
        let scale = 1.0 + new.q_ref[k].abs();
        if joint.locked {
            return (new.q_ref[k] - old.q_ref[k]).abs() / scale;
        }
        let (q0, dq0, ddq0, dddq0) = extrapolate(old, k, old_age);
        let (q1, dq1, ddq1, dddq1) = extrapolate(new, k, new.age);
        let differences = [
            q1 - q0,
            dq1 - dq0,
            ddq1 - ddq0,
            dddq1 - dddq0,
            new.ddddq_ref[k] - old.ddddq_ref[k],
        ];
        let bound: f64 = (0..5).map(|i| WEIGHTS[i] * differences[i].abs()).sum();
        bound / scale
    };
    let per_joint = joints
        .iter()
        .enumerate()
        .map(|(k, joint)| parting(k, joint));
    per_joint.fold(0.0, f64::max)
}

/// The feedforward torque on one segment of reference time: its value at the nodes, per joint.
struct Segment<T> {
    index: i64,
    /// `[joint][node]`, flattened.
    torque: Vec<T>,
}

/// The feedforward segments of one set of references.
struct Segments<T> {
    references: Inputs<T>,
    kept: [Segment<T>; SEGMENTS_KEPT],
    /// When they were last used (a count of [`Servo::feedforward`] calls).
    last_use: u64,
}

/// The servo and its workspace.
pub(crate) struct Servo<T = f64> {
    gains: ServoGains,
    /// The reference motion's own multibody workspace (the feedforward is evaluated on it).
    reference: MultibodyData<T>,
    /// The feedforward segments of the two references used last: continued references are
    /// integrated with those of the kept step while their outputs are read with their own.
    segments: [Segments<T>; 2],
    uses: u64,
    q_r: Vec<T>,
    dq_r: Vec<T>,
    ddq_r: Vec<T>,
    /// The feedforward torque and its rate at the current reference time.
    ff_torque: Vec<T>,
    ff_rate: Vec<T>,
    qdd_fb: Vec<T>,
    tau_fb: Vec<T>,
    /// The reference motion's inverse dynamics at one node.
    node_torque: Vec<T>,
    /// Per joint, the bound of the feedback current: what the voltage limit can slew at the
    /// position loop's bandwidth, `V_max / (L √kp)`.
    i_fb_max: Vec<f64>,
}

impl<T: Real> Servo<T> {
    pub fn new(gains: ServoGains, model: &MultibodyModel<T>, motors: &[MotorModel]) -> Self {
        let n = motors.len();
        let zeros = || vec![T::zero(); n];
        let segment = || Segment {
            index: i64::MIN,
            torque: vec![T::zero(); 4 * n],
        };
        Servo {
            gains,
            reference: MultibodyData::new(model),
            segments: std::array::from_fn(|_| Segments {
                references: Inputs::zeros(n),
                kept: std::array::from_fn(|_| segment()),
                last_use: 0,
            }),
            uses: 0,
            q_r: zeros(),
            dq_r: zeros(),
            ddq_r: zeros(),
            ff_torque: zeros(),
            ff_rate: zeros(),
            qdd_fb: zeros(),
            tau_fb: zeros(),
            node_torque: zeros(),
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
        model: &MultibodyModel<T>,
        inputs: &Inputs<T>,
        tau: f64,
    ) -> Result<(), String> {
        for k in 0..model.n {
            let locked = model.joints[k].locked;
            let (q, dq, ddq, _) = extrapolate(inputs, k, tau);
            self.q_r[k] = if locked { inputs.q_ref[k] } else { q };
            self.dq_r[k] = if locked { T::zero() } else { dq };
            self.ddq_r[k] = if locked { T::zero() } else { ddq };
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
        model: &MultibodyModel<T>,
        inputs: &Inputs<T>,
        tau: f64,
    ) -> Result<(), String> {
        let set = match (0..2).find(|&c| same_references(&self.segments[c].references, inputs)) {
            Some(set) => set,
            None => {
                let set = usize::from(self.segments[1].last_use < self.segments[0].last_use);
                let Segments {
                    references, kept, ..
                } = &mut self.segments[set];
                for s in kept {
                    s.index = i64::MIN;
                }
                references.copy_from(inputs);
                set
            }
        };
        self.uses += 1;
        self.segments[set].last_use = self.uses;
        let index = (tau / SEGMENT).floor() as i64;
        let kept = self.segments[set]
            .kept
            .iter()
            .position(|s| s.index == index);
        let slot = match kept {
            Some(slot) => slot,
            None => self.compute_segment(model, inputs, set, index)?,
        };
        // cubic Lagrange interpolation on the nodes, and its derivative
        let x = tau / SEGMENT - index as f64;
        let (weights, slopes) = lagrange(x);
        let nodes = self.segments[set].kept[slot].torque.chunks_exact(4);
        for ((values, torque), rate) in nodes.zip(&mut self.ff_torque).zip(&mut self.ff_rate) {
            let at = |w: &[f64; 4]| (0..4).fold(T::zero(), |sum, i| sum + values[i] * w[i]);
            *torque = at(&weights);
            *rate = at(&slopes) / SEGMENT;
        }
        Ok(())
    }

    /// Computes segment `index` of the references of `set` in the slot of its kept segment
    /// farthest from it; a node it shares with a kept neighbour (the same reference time) is
    /// copied, not recomputed, and references at rest are one posture at every reference
    /// time, so all their nodes are one inverse dynamics.
    fn compute_segment(
        &mut self,
        model: &MultibodyModel<T>,
        inputs: &Inputs<T>,
        set: usize,
        index: i64,
    ) -> Result<usize, String> {
        let distance = |s: &Segment<T>| s.index.abs_diff(index);
        let kept = &self.segments[set].kept;
        let slot = (0..SEGMENTS_KEPT)
            .max_by_key(|&slot| distance(&kept[slot]))
            .expect("segments are kept");
        let n = model.n;
        if at_rest(model, inputs) {
            match kept.iter().position(|s| s.index != i64::MIN) {
                Some(from) => {
                    for k in 0..n {
                        self.node_torque[k] = kept[from].torque[4 * k];
                    }
                }
                None => self.reference_torque(model, inputs, index as f64 * SEGMENT)?,
            }
            let segment = &mut self.segments[set].kept[slot];
            for k in 0..n {
                segment.torque[4 * k..4 * k + 4].fill(self.node_torque[k]);
            }
            segment.index = index;
            return Ok(slot);
        }
        let neighbour = |after: i64| kept.iter().position(|s| s.index == index + after);
        let shared = [(0, neighbour(-1), 3), (3, neighbour(1), 0)];
        for (node, frac) in NODES.iter().enumerate() {
            let copied = shared
                .iter()
                .find(|(at, from, _)| *at == node && from.is_some());
            if let Some(&(_, Some(from), from_node)) = copied {
                let kept = &mut self.segments[set].kept;
                for k in 0..n {
                    kept[slot].torque[4 * k + node] = kept[from].torque[4 * k + from_node];
                }
                continue;
            }
            self.reference_torque(model, inputs, (index as f64 + frac) * SEGMENT)?;
            for k in 0..n {
                self.segments[set].kept[slot].torque[4 * k + node] = self.node_torque[k];
            }
        }
        self.segments[set].kept[slot].index = index;
        Ok(slot)
    }

    /// The reference motion as joint states `age` after the references were sampled, for
    /// the integrator's deviation coordinates: per unlocked joint its angle, rate and
    /// feedforward current `(τ_ff / N + b N dq_r) / K`, with their rates; 0 for a locked one.
    pub fn reference_state(
        &mut self,
        model: &MultibodyModel<T>,
        motors: &[MotorModel],
        inputs: &Inputs<T>,
        age: f64,
        [q, dq, current]: [&mut [T]; 3],
        [dq_rate, ddq_rate, current_rate]: [&mut [T]; 3],
    ) -> Result<(), String> {
        self.feedforward(model, inputs, age)?;
        for k in 0..model.n {
            let ((q_r, dq_r, ddq_r), (i, di)) = if model.joints[k].locked {
                let zero = T::zero();
                ((zero, zero, zero), (zero, zero))
            } else {
                let (q_r, dq_r, ddq_r, _) = extrapolate(inputs, k, age);
                let torque = (self.ff_torque[k], self.ff_rate[k]);
                let current = feedforward_current(&motors[k], torque, (dq_r, ddq_r));
                ((q_r, dq_r, ddq_r), current)
            };
            (q[k], dq[k], current[k]) = (q_r, dq_r, i);
            (dq_rate[k], ddq_rate[k], current_rate[k]) = (dq_r, ddq_r, di);
        }
        Ok(())
    }

    /// The motor voltages at `(q, dq, current)`, `age` seconds after the references were
    /// sampled. Needs `crba` at this state in `data`.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    pub fn voltages(
        &mut self,
        model: &MultibodyModel<T>,
        data: &MultibodyData<T>,
        motors: &[MotorModel],
        q: &[T],
        dq: &[T],
        current: &[T],
        inputs: &Inputs<T>,
        age: f64,
        voltage: &mut [T],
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
                T::zero()
            } else {
                let (q_r, dq_r, ddq_r, _) = extrapolate(inputs, k, age);
                ddq_ref[k] = ddq_r;
                (dq_r - dq[k]) * g.kd + (q_r - q[k]) * g.kp
            };
        }
        inverse_free_floating(model, data, qdd_fb, false, &mut self.tau_fb)?;
        let (tau_fb, i_fb_max) = (&self.tau_fb[..n], &self.i_fb_max[..n]);
        let (ff_torque, ff_rate) = (&self.ff_torque[..n], &self.ff_rate[..n]);
        for k in 0..n {
            let m = &motors[k];
            voltage[k] = if joints[k].locked {
                T::zero()
            } else {
                let rotor_rate = dq[k] * m.gear;
                // Beyond this bound a large error (a reference step) would make the loop
                // oscillate with growing amplitude; within it the error decays at a bounded
                // torque.
                let bound = T::from(i_fb_max[k]);
                let i_fb = clamp(tau_fb[k] / (m.gear * m.k), -bound, bound);
                let (i_ff, i_ff_rate) =
                    feedforward_current(m, (ff_torque[k], ff_rate[k]), (dq[k], ddq_ref[k]));
                let i_d = i_ff + i_fb;
                let v = i_d * m.r
                    + rotor_rate * m.k
                    + (i_ff_rate + (i_d - current[k]) * g.current_gain) * m.l;
                clamp(v, T::from(-g.v_max), T::from(g.v_max))
            };
        }
        Ok(())
    }
}

/// The motor current that produces the joint torque `τ` at joint rate `dq`, and its rate for
/// `τ̇` and `q̈`: `i = (τ / N + b N dq) / K`, `di/dt = (τ̇ / N + b N q̈) / K`.
fn feedforward_current<T: Real>(
    m: &MotorModel,
    (torque, torque_rate): (T, T),
    (dq, ddq): (T, T),
) -> (T, T) {
    (
        (torque / m.gear + dq * m.gear * m.b) / m.k,
        (torque_rate / m.gear + ddq * (m.b * m.gear)) / m.k,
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

/// Whether `inputs` hold every unlocked joint at rest: all its reference rates are `+0.0`
/// (compared bit for bit, so that the extrapolated posture is `q_ref` at every
/// non-negative reference time exactly).
fn at_rest<T: Real>(model: &MultibodyModel<T>, inputs: &Inputs<T>) -> bool {
    let rates = [
        &inputs.dq_ref,
        &inputs.ddq_ref,
        &inputs.dddq_ref,
        &inputs.ddddq_ref,
    ];
    (0..model.n).all(|k| model.joints[k].locked || rates.iter().all(|r| r[k].same(T::zero())))
}

fn same_references<T: Real>(a: &Inputs<T>, b: &Inputs<T>) -> bool {
    let same = same_slices::<T>;
    same(&a.q_ref, &b.q_ref)
        && same(&a.dq_ref, &b.dq_ref)
        && same(&a.ddq_ref, &b.ddq_ref)
        && same(&a.dddq_ref, &b.dddq_ref)
        && same(&a.ddddq_ref, &b.ddddq_ref)
}
