//! Floating-base multibody dynamics of the robot with its DC motors (docs/design.md §3), as plain
//! Rust (no FMI here). Imports the robot core ([`crate::robot`]), nalgebra and serde only.
//!
//! # Model
//! - Base: 6 DOF, position of its CM and a unit quaternion in the state (never Euler angles);
//!   its velocity is the twist `(ω, v_CM)` in the base frame.
//! - Arms: chains of revolute joints from a [`Robot`](crate::robot::Robot) (URDF frames: a
//!   joint's origin in its parent frame, the axis in the joint frame, link CM and full
//!   inertia tensor in the link frame).
//! - Motors, eq. (26) with gear ratio `N`: `L di/dt = V - R i - K N dq`; generalized force on
//!   `q`: `N (K i - b N dq)`. The rotor is a massless axisymmetric body (axial `J`, transverse
//!   `J/2`) on the parent link spinning at `N dq` relative to it; it is in `H`, `C`, the
//!   momentum and the energy.
//! - Locked joints (`Joint.lock`): reduced coordinates, `q` stays at its start value exactly
//!   (`dq = 0`, `q̈ = 0`); the constraint torque is an output. The motor current still evolves
//!   (no back-EMF, rotor locked).
//!
//! # Layout
//! - `model` / `data`: the multibody model (constants) and its workspace, Pinocchio's
//!   model/data split; `algorithms`: `kinematics`, `crba`, `rnea_bias`, `forward_dynamics`
//!   (the solve by arms: `H` has no entries between arms, so each arm's free block is
//!   factored on its own and eliminated onto a 6×6 Schur complement for the base, cost linear
//!   in the number of arms), `inverse_free_floating`, the momentum quantities; `solve`: the
//!   small dense solves; `spatial`: 6D algebra. All of it, the plant and the servo are generic
//!   over `real::Real`: `f64` to simulate, dual numbers ([`Lanes`]) for exact derivatives.
//! - `plant`: robot + motors + drive as an ODE and the outputs of a state; `servo`: the
//!   servo drive; `integrator`: Dormand–Prince 5(4) with its dense output; `signals`: the
//!   drive, inputs and outputs; `simulator`: all of it over communication steps; `error`:
//!   the simulator's refusals as data ([`SimError`]); `cpu`: the right-hand side's code
//!   paths ([`CpuPath`]: baseline x86-64, or AVX2+FMA where the CPU has them).
//!
//! Runtime sizes: the number of arms and joints comes from the robot description, so every
//! buffer is allocated once in [`Simulator::new`]; `rhs`, `advance`, `outputs` and their
//! tangents (`rhs_tangent`, `outputs_tangent`: up to [`LANES`] directional derivatives in one
//! evaluation) never allocate (tested in `tests/no_alloc.rs`). Fixed-size types are used where sizes
//! are fixed (3D/6D spatial algebra, the 6×6 base solve).
//!
//! # Drives
//! - [`Drive::Voltage`]: the `voltage` inputs go to the motors unchanged.
//! - [`Drive::Servo`]: free-floating computed torque, see `servo`. It is evaluated inside
//!   the right-hand side, so the integrator sees a continuous system. Defaults in
//!   [`ServoGains`].
//!
//! # Integration
//! [`Simulator::advance`] integrates one communication step with adaptive Dormand–Prince 5(4)
//! (FSAL) under [`Tolerance`] (default `rtol = 1e-10`, `atol = 1e-12`), normalizes the
//! quaternion after every accepted step and keeps the step-size guess and the current step in
//! the [`State`], so results hardly depend on the communication step and a restored clone of
//! a `State` continues bit-identically. New inputs are integrated to land exactly on `t + h`;
//! held ones (bit for bit the previous call's) continue the integrator's current step across
//! communication points and answer from its dense output, so a 1 ms step with held inputs
//! costs a fraction of one step; a change ends that step exactly at the communication point.
//!
//! # Use (what the FMU wrapper needs)
//! ```
//! use spacerobot_fmu::dynamics::{BasePose, Drive, Inputs, ServoGains, Simulator, Tolerance};
//! use spacerobot_fmu::robot::description::{load, shipped};
//! let robot = load(&shipped("paper.toml")).unwrap().robot;
//! let mut sim = Simulator::new(&robot, Drive::Voltage, ServoGains::default(),
//!                              Tolerance::default()).unwrap();
//! let q: Vec<f64> = robot.joints().map(|j| j.q0).collect();
//! let mut state = sim.initial_state(&BasePose::default(), &q, &[0.0; 4]).unwrap();
//! let mut inputs = Inputs::zeros(sim.n_joints());
//! inputs.voltage[0] = 0.1;
//! sim.advance(&mut state, 0.0, 0.01, &inputs).unwrap();
//! let out = sim.outputs(&state, &inputs).unwrap();
//! assert!(out.joints[0].dq > 0.0);
//! ```
//! Per-joint slices (`q`, `dq`, inputs, `Outputs::joints`) are in arm order, then joint
//! order; `Outputs::tips` has one entry per arm.
//!
//! Notes for the wrapper:
//! - [`Simulator::new`] runs `Robot::validate` (validate first with your own names for better
//!   messages) and checks gains (`>= 0`), `v_max > 0` and the tolerance (`> 0`);
//!   [`Simulator::initial_state`] refuses non-finite values and a locked joint with a non-zero
//!   start rate.
//! - `advance`, `outputs` and `rhs` return `Err` for non-finite or wrongly sized inputs or
//!   states, and never produce NaN silently. Refusals are [`SimError`]s naming joints by
//!   index: word them with your own names through [`SignalNames`] (no FMI names here). After an `Err` from `advance` the state is at the
//!   last accepted integrator step (treat it as fatal: fmi2Error).
//! - [`State`] is the whole continuation state (serde; postcard round-trips it bit-exactly).
//! - Base-frame angles for outputs are ZYX Euler angles of the quaternion, computed for output
//!   only; the yaw `base_theta` is unwrapped continuously (the branch is part of the state).

mod algorithms;
mod cpu;
mod data;
mod error;
mod integrator;
mod model;
mod momentum_map;
mod plant;
mod real;
mod servo;
mod signals;
mod simulator;
mod solve;
mod spatial;
#[cfg(test)]
mod tests;

pub use cpu::CpuPath;
pub use error::{FieldNames, Setting, Signal, SignalNames, SimError};
pub use integrator::{AdvanceStats, Tolerance};
pub use momentum_map::MomentumMap;
pub use plant::{StateLayout, normalize_quaternion};
pub use real::{LANES, Lanes, Real, add_to_lane, constant, lane};
pub use servo::{ServoGains, feedforward_voltage};
pub use signals::{Drive, Input, Inputs, JointOutputs, Outputs, TipOutputs};
pub use simulator::{BasePose, Simulator, State};
