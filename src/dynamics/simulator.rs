//! The simulator: the plant integrated over communication steps, with its continuation state.

use nalgebra::UnitQuaternion;
#[cfg(test)]
use nalgebra::{DMatrix, DVector, Vector3};
use serde::{Deserialize, Serialize};

use super::algorithms::{crba, kinematics, zero_momentum_base_twist};
#[cfg(test)]
use super::algorithms::{
    dense_mass_matrix, forward_dynamics, inverse_free_floating, momentum, quadratic_form, rnea_bias,
};
use super::cpu::CpuPath;
use super::error::{Setting, Signal, SimError};
use super::integrator::{AdvanceStats, DormandPrince, Ode, Span, Step, Tolerance};
use super::plant::{Plant, StateLayout, base_pose_rates, normalize_quaternion, wrap_pi, yaw_of};
use super::real::{Lanes, Real};
use super::servo::{MAX_STEP, ServoGains, references_parting};
use super::signals::{Drive, Input, Inputs, Outputs};
#[cfg(test)]
use super::spatial::Motion;
use crate::robot::{JointNames, Robot};

/// The continuous state plus what else determines the continuation (the step-size guess, the
/// branch of the unwrapped base yaw, the integrator's current step and its inputs). Restoring
/// a clone gives a bit-identical continuation.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct State {
    /// See the layout in [`super::plant`].
    pub x: Vec<f64>,
    /// Next integrator step size.
    pub h_guess: f64,
    /// The unwrapped base yaw of `x`, used to unwrap `base_theta` continuously.
    pub theta_branch: f64,
    /// The integrator's last accepted step (in its integrated variable, see [`Driven`]), `x`
    /// being its dense output `elapsed` after its start (its end when `elapsed == step.h`).
    /// With the inputs held or continued, `advance` continues it across communication points.
    /// None (`step.h == 0`) at the start and after an error.
    pub(super) step: Step,
    pub(super) elapsed: f64,
    /// The inputs of the last `advance` (`age` as at the start of `step`), and the age with
    /// which the next call's references count as held (the same references, sampled as long
    /// ago as the time that has passed).
    inputs: Inputs,
    next_age: f64,
}

/// The start pose of the base: CM position (inertial) and ZYX angles (roll, pitch, yaw).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct BasePose {
    pub position: [f64; 3],
    pub rpy: [f64; 3],
}

/// The plant driven by fixed inputs, as the integrator sees it. In servo drive the
/// integrated variable is the state's deviation from the reference motion, `y = x - r(t)`
/// ([`Plant::reference_offset`]: the joints' reference angles and rates and the feedforward
/// current). The same solution, but what the integrator's steps must resolve is the small
/// tracking error rather than the motion the fast current loop is forced along: steps of
/// milliseconds instead of a fraction of one at the same tolerance.
struct Driven<'a> {
    plant: &'a mut Plant,
    inputs: &'a Inputs,
    deviation: Option<&'a mut Deviation>,
}

/// The servo drive's reference motion as a state vector, and the state it gives.
struct Deviation {
    /// `r(t)` and `dr/dt`, zero outside the joints' parts.
    offset: Vec<f64>,
    rate: Vec<f64>,
    /// `x = y + r(t)`.
    x: Vec<f64>,
}

impl Deviation {
    fn new(len: usize) -> Self {
        Deviation {
            offset: vec![0.0; len],
            rate: vec![0.0; len],
            x: vec![0.0; len],
        }
    }
}

impl Ode for Driven<'_> {
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), String> {
        let Some(d) = self.deviation.as_deref_mut() else {
            return self.plant.rhs(t, y, self.inputs, dy);
        };
        self.plant
            .reference_offset(t, self.inputs, &mut d.offset, &mut d.rate)?;
        for ((x, y), r) in d.x.iter_mut().zip(y).zip(&d.offset) {
            *x = y + r;
        }
        self.plant.rhs(t, &d.x, self.inputs, dy)?;
        for (dy, dr) in dy.iter_mut().zip(&d.rate) {
            *dy -= dr;
        }
        Ok(())
    }

    fn offset(&mut self, t: f64, r: &mut [f64]) -> Result<bool, String> {
        let Some(d) = self.deviation.as_deref_mut() else {
            return Ok(false);
        };
        self.plant
            .reference_offset(t, self.inputs, r, &mut d.rate)?;
        Ok(true)
    }

    /// Only the base pose rates depend on the quaternion: recomputed after normalizing, the
    /// last stage is exactly `f(y)`.
    fn project(&mut self, y: &mut [f64], dy: &mut [f64]) {
        normalize_quaternion(y);
        base_pose_rates(y, dy);
    }
}

/// The robot with its motors and drive, and the integrator workspace. Built once; `advance`,
/// `rhs`, `outputs` and their tangents do not allocate.
pub struct Simulator {
    plant: Plant,
    integrator: DormandPrince,
    /// The integrated variable, and (servo drive) the reference motion it deviates from.
    y: Vec<f64>,
    deviation: Option<Deviation>,
    /// [`ServoGains::reference_tolerance`].
    reference_tolerance: f64,
    /// Scratch for the right-hand side the outputs need.
    dx: Vec<f64>,
    out: Outputs,
    /// The same plant in dual numbers, for directional derivatives, with its scratch.
    tangent: Plant<Lanes>,
    tangent_out: Outputs<Lanes>,
}

impl Simulator {
    /// Checks the robot (`Robot::validate`), the gains and the tolerance, and builds the
    /// simulator.
    pub fn new(
        robot: &Robot,
        drive: Drive,
        gains: ServoGains,
        tol: Tolerance,
    ) -> Result<Self, SimError> {
        robot
            .validate(&JointNames(robot))
            .map_err(SimError::Robot)?;
        gains.check()?;
        for (setting, value) in [(Setting::Rtol, tol.rtol), (Setting::Atol, tol.atol)] {
            if !(value.is_finite() && value > 0.0) {
                return Err(SimError::Setting { setting, value });
            }
        }
        let plant = Plant::new(robot, drive, gains);
        let mut integrator = DormandPrince::new(plant.layout.state_len(), tol);
        if drive == Drive::Servo {
            integrator.h_max = MAX_STEP;
        }
        let (n, len) = (plant.layout.n_joints(), plant.layout.state_len());
        let n_tips = plant.model.tips.len();
        let deviation = (drive == Drive::Servo).then(|| Deviation::new(len));
        Ok(Simulator {
            plant,
            integrator,
            y: vec![0.0; len],
            deviation,
            reference_tolerance: gains.reference_tolerance,
            dx: vec![0.0; len],
            out: Outputs::zeros(n, n_tips),
            tangent: Plant::new(robot, drive, gains),
            tangent_out: Outputs::zeros(n, n_tips),
        })
    }

    pub fn n_joints(&self) -> usize {
        self.plant.model.n
    }

    pub fn state_len(&self) -> usize {
        self.plant.layout.state_len()
    }

    pub fn drive(&self) -> Drive {
        self.plant.drive
    }

    /// The code path of the right-hand side (at first [`CpuPath::detected`]).
    pub fn cpu_path(&self) -> CpuPath {
        self.plant.cpu_path
    }

    /// Evaluates the right-hand side (and its tangent) on `path` from now on, if this CPU
    /// runs it; otherwise returns false and keeps the path.
    pub fn set_cpu_path(&mut self, path: CpuPath) -> bool {
        let runs = path.runs_here();
        if runs {
            self.plant.cpu_path = path;
            self.tangent.cpu_path = path;
        }
        runs
    }

    /// Steps and right-hand-side evaluations of the last `advance`.
    pub fn last_advance_stats(&self) -> AdvanceStats {
        self.integrator.stats
    }

    /// The state at base pose `base`, joint angles `q` and rates `dq` (all joints, arm order
    /// then joint order), zero currents, and the base twist that makes the total linear and
    /// angular momentum zero.
    pub fn initial_state(
        &mut self,
        base: &BasePose,
        q: &[f64],
        dq: &[f64],
    ) -> Result<State, SimError> {
        let n = self.plant.model.n;
        if q.len() != n || dq.len() != n {
            return Err(SimError::StartLengths {
                joints: n,
                angles: q.len(),
                rates: dq.len(),
            });
        }
        let mut pose = base.position.iter().chain(&base.rpy);
        if let Some(&v) = pose.find(|v| !v.is_finite()) {
            return Err(SimError::StartPose(v));
        }
        for (k, joint) in self.plant.model.joints.iter().enumerate() {
            let not_finite = |signal, value| SimError::NotFinite { signal, value };
            if !q[k].is_finite() {
                return Err(not_finite(Signal::StartAngle(k), q[k]));
            }
            if !dq[k].is_finite() {
                return Err(not_finite(Signal::StartRate(k), dq[k]));
            }
            if joint.locked && dq[k] != 0.0 {
                return Err(SimError::LockedJointMoves {
                    joint: k,
                    rate: dq[k],
                });
            }
        }
        let lay = self.plant.layout;
        let mut x = vec![0.0; lay.state_len()];
        x[StateLayout::POS..StateLayout::POS + 3].copy_from_slice(&base.position);
        let [roll, pitch, yaw] = base.rpy;
        let quat = UnitQuaternion::from_euler_angles(roll, pitch, yaw);
        x[StateLayout::QUAT] = quat.w;
        x[StateLayout::QUAT + 1] = quat.i;
        x[StateLayout::QUAT + 2] = quat.j;
        x[StateLayout::QUAT + 3] = quat.k;
        x[lay.q()..lay.q() + n].copy_from_slice(q);
        x[lay.dq()..lay.dq() + n].copy_from_slice(dq);
        let plant = &mut self.plant;
        kinematics(&plant.model, &mut plant.data, q);
        crba(&plant.model, &mut plant.data);
        let v0 =
            zero_momentum_base_twist(&plant.model, &plant.data, dq).map_err(SimError::Numerical)?;
        x[StateLayout::OMEGA..StateLayout::VEL + 3].copy_from_slice(&v0);
        Ok(State {
            x,
            h_guess: 1e-3,
            theta_branch: yaw,
            step: Step::none(lay.state_len()),
            elapsed: 0.0,
            inputs: Inputs::zeros(n),
            next_age: 0.0,
        })
    }

    fn check_inputs<T: Real>(&self, inputs: &Inputs<T>) -> Result<(), SimError> {
        let n = self.plant.model.n;
        for input in Input::ALL {
            let values = inputs.signal(input);
            if values.len() != n {
                return Err(SimError::InputLength {
                    input,
                    joints: n,
                    got: values.len(),
                });
            }
            if let Some(k) = values.iter().position(|v| !v.value().is_finite()) {
                return Err(SimError::NotFinite {
                    signal: Signal::Input(input, k),
                    value: values[k].value(),
                });
            }
        }
        if !(inputs.age.is_finite() && inputs.age >= 0.0) {
            return Err(SimError::InputAge(inputs.age));
        }
        Ok(())
    }

    /// Checks that `state` (restored from bytes, say) belongs to this simulator.
    pub fn check_state(&self, state: &State) -> Result<(), SimError> {
        let (len, n) = (self.plant.layout.state_len(), self.plant.model.n);
        let step = &state.step;
        let [p1, p2, p3, p4, p5] = &step.dense;
        let vectors = [&state.x, &step.y0, &step.y1, &step.f1, p1, p2, p3, p4, p5];
        let inputs = &state.inputs;
        let per_joint = [
            &inputs.voltage,
            &inputs.q_ref,
            &inputs.dq_ref,
            &inputs.ddq_ref,
            &inputs.dddq_ref,
            &inputs.ddddq_ref,
        ];
        if vectors.iter().any(|v| v.len() != len)
            || per_joint.iter().any(|v| v.len() != n)
            || !(step.h >= 0.0 && (0.0..=step.h).contains(&state.elapsed))
        {
            return Err(SimError::ForeignState);
        }
        if let Some(index) = state.x.iter().position(|v| !v.is_finite()) {
            return Err(SimError::StateNotFinite {
                index,
                value: state.x[index],
            });
        }
        if !state.theta_branch.is_finite() {
            return Err(SimError::YawBranchNotFinite);
        }
        Ok(())
    }

    /// Right-hand side `dx/dt` at state vector `x`, `tau` seconds after the start of the
    /// communication step whose inputs are `inputs`. Does not allocate.
    pub fn rhs(
        &mut self,
        tau: f64,
        x: &[f64],
        inputs: &Inputs,
        dx: &mut [f64],
    ) -> Result<(), SimError> {
        let len = self.plant.layout.state_len();
        if x.len() != len || dx.len() != len {
            return Err(SimError::RhsLength(len));
        }
        self.check_inputs(inputs)?;
        self.plant
            .rhs(tau, x, inputs, dx)
            .map_err(SimError::Numerical)
    }

    /// Integrates from `t` to `t + h` with the inputs held (the servo extrapolates its
    /// references from `inputs.age`), adaptive Dormand–Prince 5(4) under the tolerance, the
    /// quaternion normalized after every accepted step, the step-size guess carried in the
    /// state. The system is autonomous: `t` only labels messages.
    ///
    /// When the inputs are those of the previous call (bit for bit; the servo's references
    /// also sampled `h` longer ago), or the servo's new references continue the motion of
    /// those the kept step follows (within the reference tolerance, see [`ServoGains`]), the
    /// integrator's steps ignore the communication points: the step that reaches past `t + h`
    /// is kept in the state and `x` is its dense output there (quaternion normalized); the
    /// steps after it follow the new references. Otherwise that step is first ended exactly
    /// at `t` (re-integrated from its start with its own inputs, so that every state the
    /// dynamics continue from is an integrated one, not an interpolated one) and the new
    /// inputs are integrated to land exactly on `t + h`, as inputs that just changed will
    /// likely change again. On error `x` is an integrated point and no step is kept.
    pub fn advance(
        &mut self,
        state: &mut State,
        t: f64,
        h: f64,
        inputs: &Inputs,
    ) -> Result<(), SimError> {
        if !(h.is_finite() && h > 0.0 && t.is_finite()) {
            return Err(SimError::StepArguments { t, h });
        }
        self.check_state(state)?;
        self.check_inputs(inputs)?;
        self.integrator.stats = AdvanceStats::default();
        let result = if self.held(state, inputs) {
            self.step_across(state, t, h, inputs.age, None)
        } else if self.continued(state, inputs) {
            let age = state.inputs.age + state.elapsed;
            self.step_across(state, t, h, age, Some(inputs))
        } else {
            self.end_step(state, t).and_then(|()| {
                self.enter(&state.x, 0.0, inputs)?;
                self.first_stage(0.0, inputs)?;
                let start = self.integrate(state, t, 0.0, h, inputs, false)?;
                state.inputs.copy_from(inputs);
                state.inputs.age = inputs.age + start;
                Ok(())
            })
        };
        state.next_age = inputs.age + h;
        result.map_err(|e| SimError::Numerical(format!("advance: {e}")))
    }

    /// The inputs the drive uses are those `state` was advanced with last.
    fn held(&self, state: &State, inputs: &Inputs) -> bool {
        let last = &state.inputs;
        match self.plant.drive {
            Drive::Voltage => same_bits(&last.voltage, &inputs.voltage),
            Drive::Servo => {
                inputs.age.to_bits() == state.next_age.to_bits()
                    && same_bits(&last.q_ref, &inputs.q_ref)
                    && same_bits(&last.dq_ref, &inputs.dq_ref)
                    && same_bits(&last.ddq_ref, &inputs.ddq_ref)
                    && same_bits(&last.dddq_ref, &inputs.dddq_ref)
                    && same_bits(&last.ddddq_ref, &inputs.ddddq_ref)
            }
        }
    }

    /// The servo's new references continue the motion the kept step follows (its references
    /// extrapolated to `t`, `elapsed` after the step's start): they part from it by at most
    /// the reference tolerance ([`references_parting`]).
    fn continued(&self, state: &State, inputs: &Inputs) -> bool {
        let tol = self.reference_tolerance;
        let in_use = (&state.inputs, state.inputs.age + state.elapsed);
        self.plant.drive == Drive::Servo
            && tol > 0.0
            && references_parting(&self.plant.model.joints, in_use, inputs) <= tol
    }

    /// Held or continued inputs: the kept step's own inputs go on, their references `age` old
    /// at `t`. Interpolates in the kept step if it reaches past `t + h`, else continues from
    /// its end with steps across `t + h`, with the inputs `next` if given (re-anchored).
    fn step_across(
        &mut self,
        state: &mut State,
        t: f64,
        h: f64,
        age: f64,
        next: Option<&Inputs>,
    ) -> Result<(), String> {
        let mut inputs = std::mem::take(&mut state.inputs);
        let result = if state.step.h > 0.0 && state.step.h - state.elapsed > h {
            state.elapsed += h;
            self.interpolate(state, &inputs, state.elapsed)
        } else {
            let step_age = inputs.age;
            inputs.age = age;
            let result = self.continue_step(state, t, h, &mut inputs, next);
            match result {
                Ok(Some(start)) => inputs.age += start,
                _ => inputs.age = step_age,
            }
            result.map(|_| ())
        };
        state.inputs = inputs;
        result
    }

    /// From the kept step's end (or, with none, from `x` at `t`) steps across `t + h` with
    /// `inputs` (at `t`), or with `next` copied into them; returns the last step's local
    /// start, None if the kept step ends at `t + h`.
    fn continue_step(
        &mut self,
        state: &mut State,
        t: f64,
        h: f64,
        inputs: &mut Inputs,
        next: Option<&Inputs>,
    ) -> Result<Option<f64>, String> {
        let kept = state.step.h > 0.0;
        let from = if kept {
            state.step.h - state.elapsed
        } else {
            0.0
        };
        if kept {
            self.y.copy_from_slice(&state.step.y1);
            state.theta_branch += wrap_pi(yaw_of(&self.y) - state.theta_branch);
            if from >= h {
                state.elapsed = state.step.h;
                self.leave(h, inputs, &mut state.x)?;
                return Ok(None);
            }
        }
        match next {
            None if kept => self.integrator.set_first_stage(&state.step.f1),
            _ => {
                if kept {
                    // the kept step's end as a state, entered again with the new references
                    self.leave(from, inputs, &mut state.x)?;
                }
                if let Some(next) = next {
                    inputs.copy_from(next);
                }
                self.enter(&state.x, from, inputs)?;
                self.first_stage(from, inputs)?;
            }
        }
        self.integrate(state, t, from, h, inputs, true).map(Some)
    }

    /// Brings `x` exactly to the communication point inside the current step, if it is inside:
    /// re-integrated from the step's start with the inputs of that step.
    fn end_step(&mut self, state: &mut State, t: f64) -> Result<(), String> {
        if state.elapsed >= state.step.h {
            return Ok(());
        }
        self.y.copy_from_slice(&state.step.y0);
        let inputs = std::mem::take(&mut state.inputs);
        let elapsed = state.elapsed;
        let result = self
            .first_stage(0.0, &inputs)
            .and_then(|()| self.integrate(state, t - elapsed, 0.0, elapsed, &inputs, false));
        state.inputs = inputs;
        result.map(|_| ())
    }

    /// The integrated variable for the state vector `x`, `tau` into the communication step
    /// whose inputs are `inputs`, into `y`.
    fn enter(&mut self, x: &[f64], tau: f64, inputs: &Inputs) -> Result<(), String> {
        self.y.copy_from_slice(x);
        shift_by_reference(
            &mut self.plant,
            &mut self.deviation,
            tau,
            inputs,
            -1.0,
            &mut self.y,
        )
    }

    /// The state vector for the integrated variable `y`, `tau` into the communication step
    /// whose inputs are `inputs`.
    fn leave(&mut self, tau: f64, inputs: &Inputs, x: &mut [f64]) -> Result<(), String> {
        x.copy_from_slice(&self.y);
        shift_by_reference(&mut self.plant, &mut self.deviation, tau, inputs, 1.0, x)
    }

    /// The integrator's first stage at `y`, `tau` into the communication step.
    fn first_stage(&mut self, tau: f64, inputs: &Inputs) -> Result<(), String> {
        let mut driven = Driven {
            plant: &mut self.plant,
            inputs,
            deviation: self.deviation.as_mut(),
        };
        self.integrator.first_stage(&mut driven, tau, &self.y)
    }

    /// `x` at `elapsed` on the kept step, `tau` into the communication step whose inputs are
    /// `inputs`: its dense output, with the quaternion normalized (as at every integrated
    /// point) and the yaw branch carried along.
    fn interpolate(&mut self, state: &mut State, inputs: &Inputs, tau: f64) -> Result<(), String> {
        let step = &state.step;
        step.interpolate(state.elapsed / step.h, &mut self.y);
        normalize_quaternion(&mut self.y);
        self.leave(tau, inputs, &mut state.x)?;
        state.theta_branch += wrap_pi(yaw_of(&state.x) - state.theta_branch);
        Ok(())
    }

    /// Integrates `y` from local time `from` to `to` (the first stage set), `across` or
    /// landing on `to`, records the last step in the state and `x` at `to`; returns the step's
    /// local start time (the caller records the inputs). On error `x` stays where it was and
    /// no step is kept.
    fn integrate(
        &mut self,
        state: &mut State,
        t: f64,
        from: f64,
        to: f64,
        inputs: &Inputs,
        across: bool,
    ) -> Result<f64, String> {
        let State {
            h_guess,
            theta_branch,
            step,
            ..
        } = state;
        let branch = *theta_branch;
        step.h = 0.0;
        state.elapsed = 0.0;
        let mut driven = Driven {
            plant: &mut self.plant,
            inputs,
            deviation: self.deviation.as_mut(),
        };
        let span = Span {
            label: t,
            from,
            to,
            across,
        };
        let start = self
            .integrator
            .advance(&mut driven, &mut self.y, h_guess, span, step, |y| {
                *theta_branch += wrap_pi(yaw_of(y) - *theta_branch);
            })
            .inspect_err(|_| state.theta_branch = branch)?;
        state.elapsed = to - start;
        if state.elapsed < state.step.h {
            let refined = self
                .integrator
                .refine_dense_output(&mut driven, start, &mut state.step);
            if let Err(e) = refined {
                state.step.h = 0.0;
                state.elapsed = 0.0;
                state.theta_branch = branch;
                return Err(e);
            }
            return self.interpolate(state, inputs, to).map(|()| start);
        }
        self.leave(to, inputs, &mut state.x)?;
        Ok(start)
    }

    /// The outputs computed by the last [`Simulator::outputs`].
    pub fn last_outputs(&self) -> &Outputs {
        &self.out
    }

    /// All outputs at `state` with `inputs` (the servo's voltage is the one at `inputs.age`).
    /// Consistent at any state; does not allocate.
    pub fn outputs(&mut self, state: &State, inputs: &Inputs) -> Result<&Outputs, SimError> {
        self.check_state(state)?;
        self.check_inputs(inputs)?;
        self.plant
            .rhs(0.0, &state.x, inputs, &mut self.dx)
            .map_err(SimError::Numerical)?;
        self.plant
            .outputs(&state.x, state.theta_branch, &mut self.out);
        Ok(&self.out)
    }

    /// The directional derivatives of [`Simulator::rhs`] (at `tau = 0`): the state and the
    /// inputs carry the point in their values and up to [`LANES`](super::LANES) directions in
    /// their derivative parts, and so does `dx` (exact: forward-mode automatic differentiation of the same code, with
    /// the servo's voltage limits and feedback bound as branches, their derivative zero where
    /// they hold). Does not allocate.
    pub fn rhs_tangent(
        &mut self,
        x: &[Lanes],
        inputs: &Inputs<Lanes>,
        dx: &mut [Lanes],
    ) -> Result<(), SimError> {
        let len = self.plant.layout.state_len();
        if x.len() != len || dx.len() != len {
            return Err(SimError::RhsLength(len));
        }
        self.check_inputs(inputs)?;
        if let Some(index) = x.iter().position(|v| !v.re.is_finite()) {
            return Err(SimError::StateNotFinite {
                index,
                value: x[index].re,
            });
        }
        self.tangent
            .rhs(0.0, x, inputs, dx)
            .map_err(SimError::Numerical)
    }

    /// The directional derivatives of [`Simulator::outputs`] at state vector `x` (the directions
    /// in the derivative parts, as in [`Simulator::rhs_tangent`]) whose yaw branch is
    /// `theta_branch`, and into `dx` those of the right-hand side there (the outputs need it).
    /// Does not allocate.
    pub fn outputs_tangent(
        &mut self,
        x: &[Lanes],
        theta_branch: f64,
        inputs: &Inputs<Lanes>,
        dx: &mut [Lanes],
    ) -> Result<&Outputs<Lanes>, SimError> {
        self.rhs_tangent(x, inputs, dx)?;
        self.tangent.outputs(x, theta_branch, &mut self.tangent_out);
        Ok(&self.tangent_out)
    }

    /// Generalized inertia matrix `H(q)` for `ν = [ω_base, v_base (base frame), dq]`.
    #[cfg(test)]
    pub(crate) fn mass_matrix(&mut self, q: &[f64]) -> DMatrix<f64> {
        let p = &mut self.plant;
        kinematics(&p.model, &mut p.data, q);
        crba(&p.model, &mut p.data);
        dense_mass_matrix(&p.model, &mut p.data);
        DMatrix::from_row_slice(p.model.dim, p.model.dim, &p.data.h)
    }

    /// Bias force `C(q, ν)` (Coriolis, centrifugal and gyroscopic terms, rotors included), so
    /// that `H ν̇ + C = [0; τ]`.
    #[cfg(test)]
    pub(crate) fn bias_force(&mut self, q: &[f64], nu: &[f64]) -> DVector<f64> {
        let p = &mut self.plant;
        kinematics(&p.model, &mut p.data, q);
        let v0 = Motion::new(
            Vector3::new(nu[0], nu[1], nu[2]),
            Vector3::new(nu[3], nu[4], nu[5]),
        );
        rnea_bias(&p.model, &mut p.data, &v0, &nu[6..]);
        DVector::from_column_slice(&p.data.c)
    }

    /// The spatial momentum `[L; p]` the outputs report and `νᵀ H ν` at `(q, ν)`.
    #[cfg(test)]
    pub(crate) fn momentum_and_twice_energy(&mut self, q: &[f64], nu: &[f64]) -> ([f64; 6], f64) {
        self.mass_matrix(q);
        let p = &self.plant;
        let h = momentum(&p.model, &p.data, &nu[..6], &nu[6..]);
        let two_t = quadratic_form(&p.model, &p.data, &nu[..6], &nu[6..]);
        (
            [h.ang.x, h.ang.y, h.ang.z, h.lin.x, h.lin.y, h.lin.z],
            two_t,
        )
    }

    /// `ν̇` for joint torques `tau` at `(q, ν)` (free joints; the core's forward solve).
    #[cfg(test)]
    pub(crate) fn accelerations(&mut self, q: &[f64], nu: &[f64], tau: &[f64]) -> Vec<f64> {
        self.bias_force(q, nu);
        let p = &mut self.plant;
        crba(&p.model, &mut p.data);
        forward_dynamics(&p.model, &mut p.data, tau).unwrap();
        p.data.nu_dot.clone()
    }

    /// Free-floating inverse dynamics at `(q, ν)`: the joint torques for joint accelerations
    /// `qdd` with the base floating (the servo's feedforward; `with_bias = false` its linear
    /// part).
    #[cfg(test)]
    pub(crate) fn free_floating_torques(
        &mut self,
        q: &[f64],
        nu: &[f64],
        qdd: &[f64],
        with_bias: bool,
    ) -> Vec<f64> {
        self.bias_force(q, nu);
        let p = &mut self.plant;
        crba(&p.model, &mut p.data);
        let mut tau = vec![0.0; p.model.n];
        inverse_free_floating(&p.model, &p.data, qdd, with_bias, &mut tau).unwrap();
        tau
    }

    /// For a wrapper whose importer integrates [`Simulator::rhs`] itself (FMI Model
    /// Exchange): where the parts of [`State::x`] start; the same as
    /// [`StateLayout::of`]`(n_joints)`, for a wrapper that needs it before a simulator exists.
    pub fn state_offsets(&self) -> StateLayout {
        self.plant.layout
    }

    /// For such a wrapper, at every step its importer accepts: carry the branch of the
    /// unwrapped base yaw to the state's attitude, as `advance` does after every accepted
    /// step.
    pub fn accept_state(&self, state: &mut State) {
        state.theta_branch += wrap_pi(yaw_of(&state.x) - state.theta_branch);
    }
}

/// Adds `sign` (±1) times the servo's reference motion `tau` into the communication step
/// whose inputs are `inputs` to `v` (`r(t)` of [`Driven`]); nothing outside servo drive.
fn shift_by_reference(
    plant: &mut Plant,
    deviation: &mut Option<Deviation>,
    tau: f64,
    inputs: &Inputs,
    sign: f64,
    v: &mut [f64],
) -> Result<(), String> {
    if let Some(d) = deviation {
        plant.reference_offset(tau, inputs, &mut d.offset, &mut d.rate)?;
        for (v, r) in v.iter_mut().zip(&d.offset) {
            *v += sign * r;
        }
    }
    Ok(())
}

fn same_bits(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
}
