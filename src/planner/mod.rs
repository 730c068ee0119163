//! The paper's polynomial path planner (section 3, after Papadopoulos et al. 2005), for every
//! two-link planar arm of a [`Robot`](crate::robot::Robot). Imports the robot and dynamics
//! cores (the exact model integrates the whole robot's momentum map); no FMI names: refusals
//! are typed ([`Refusal`]) and worded through the caller's [`PlanNames`].
//!
//! Per arm, in absolute link angles θ1, θ2 (from the inertial x axis) and base attitude θ0:
//! the momentum constraint (18) `Δ0 dθ0 + D1 dθ1 + D2 dθ2 = 0` ([`Deltas`], eq. 16/17)
//! becomes `du + v dw = 0` under the forward transform (20) ([`forward`]). The planner moves
//! `w = θ1` on a rest-to-rest quintic over `[t_start, t_start + T]`, sets `u = g(w)` to a
//! quartic with the `w⁴` coefficient `b4` and `b0..b3` from `u` and `v = −g'(w)` at both ends,
//! and returns through the inverse transform (24)/(25) ([`inverse`]) on the elbow branch of
//! the start ([`ElbowBranch`], `σ = sign(θ2 − θ1)`; eq. (25) as printed has the wrong sign
//! for the balance arm).
//!
//! Two planning models choose how much base rotation the paths carry
//! ([`PlanningModel`]):
//! - **1, the paper's**: each arm is planned for its own share of the base rotation in its
//!   model of the base with that arm alone, shoulder at the base CM, no rotors; the shares
//!   add up: `base.theta_plan = base.theta_start + Σ_arms share_arm(t)`. On the real robot
//!   the base then misses the target (the README gives the numbers).
//! - **2, exact** (the default): the same polynomial family and transform, with the nominal
//!   total rotation handed to them solved for (Brent's method) so that the base rotation of
//!   the full robot's zero-momentum map along the paths ([`ExactRotation`]: both arms
//!   coupled, mounts, CM offsets, rotors and gears) ends on the target; `base.theta_plan` is
//!   that exact rotation along the motion.
//!
//! The joint references are the robot's relative angles `q[1] = θ1 − base.theta_plan − ψ1`,
//! `q[2] = θ2 − θ1 − ψ2` (`ψ` the joint origins' yaws) with four analytic rates.
//!
//! Feasibility is exact: `c = (v − Δ1)/(2Δ3)` is a cubic along the path, its extremes are in
//! closed form, and the feasible `(b4, share)` pairs of an arm form a convex set
//! ([`ArmProblem`]). An infeasible plan is refused with a [`Refusal`] that names the arm, the
//! violated condition and what would be feasible; outputs are never NaN and `acos` is never
//! clipped. The planner spells no parameter name: its messages and log name them through
//! [`PlanNames`], which the caller implements (the FMU with its variable names).
//!
//! Decisions (each is tested):
//! - `mT` in the Δ's is the whole robot's mass and `m0` the base mass, as in the paper and
//!   docs/design.md §4 (see [`Deltas`]).
//! - Constraint (23) is `|c| ≤ 1` (with [`C_TOLERANCE`] = 1e-12 for rounding): a path that
//!   touches `c = ±1` inside the motion is accepted. There the elbow reaches the stretched
//!   (`c = 1`) or folded (`c = −1`) configuration and turns back on its branch: the elbow rate
//!   reverses abruptly and the acceleration is impulsive; the outputs stay finite (see
//!   [`Plan::sample_into`]).
//! - The elbow branch is `σ = sign(θ2 − θ1)` at the start; the start elbow angle must not be 0
//!   or ±180° (no sign), and the final one must have the same sign and the same winding
//!   (absolute angles may differ by whole turns, e.g. θ2 − θ1 = 330° is the branch of −30°).
//! - An arm whose start and final angles are equal stays still with share 0; an arm whose θ1
//!   stays but whose θ2 changes is refused (`w = θ1` is the path parameter).
//! - `b4` not given: the paper's rule, the `b4` with the widest share interval (the middle of
//!   the widest stretch if several `b4` tie). If that `b4` cannot reach the arm's share but
//!   another can, the middle of the feasible `b4` interval at the share is used
//!   ([`B4Choice::CentredAtShare`]; on the configurations tried the paper's `b4` already
//!   reaches every feasible share).
//! - Shares not given: the arms without a given share split the rest of the desired rotation
//!   so that each sits at the same relative position `λ` in its feasible share interval; this
//!   maximizes the smallest relative margin `min(λ, 1 − λ)`.
//!
//! ```
//! use spacerobot_fmu::planner::{ArmSpec, PlanSpec, PlanningModel, plan};
//! use spacerobot_fmu::robot::description::{load, shipped};
//!
//! let params = load(&shipped("paper.toml")).unwrap().robot;
//! let deg = |a: [f64; 2]| a.map(f64::to_radians);
//! let arm = |start, end| ArmSpec { theta_start: deg(start), theta_final: deg(end), b4: None, share: None };
//! let spec = PlanSpec { // the paper's joint motion, base to 5° on the real robot
//!     model: PlanningModel::Exact,
//!     t_start: 0.0,
//!     duration: 10.0,
//!     base_theta_start: 0.0,
//!     base_theta_final: 5f64.to_radians(),
//!     arms: vec![arm([0.0, 30.0], [30.0, 60.0]), arm([180.0, 150.0], [140.0, 100.0])],
//! };
//! let plan = plan(&params, &spec).unwrap();
//! assert!((plan.exact().unwrap().final_attitude() - spec.base_theta_final).abs() < 1e-10);
//! println!("{:?}", plan.arms());
//! let mut sample = plan.new_sample();
//! plan.sample_into(5.0, &mut sample);
//! let mission = &sample.arms[0];
//! assert!(mission.c.abs() <= 1.0);
//! ```

pub(crate) mod arm;
mod exact;
pub mod general;
mod math;
mod numerics;
mod plan;
mod refusal;
mod sample;
mod spec;
#[cfg(test)]
mod tests;

pub use arm::{ArmProblem, C_TOLERANCE, Interval};
pub use exact::ExactRotation;
pub use math::{Deltas, ElbowBranch, forward, inverse};
pub use plan::{Plan, plan};
pub use refusal::{
    Arm, ArmRefusal, FreeArm, MotionRefusal, Parameter, PlanNames, Refusal, Setting,
};
pub use sample::{ArmSample, Sample};
pub use spec::{ArmReport, ArmSpec, B4Choice, PlanSpec, PlanningModel};
