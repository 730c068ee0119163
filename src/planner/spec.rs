//! What the paper's planner is asked to plan, and what it reports per arm.

use super::arm::Interval;
use super::math::Deltas;
use super::refusal::{Parameter, Refusal};
use crate::robot::Robot;

/// Which model of the robot the plan is made with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PlanningModel {
    /// The paper's eq. (17): each arm alone with its shoulder at the base CM, no rotors. The
    /// real robot's base then misses the planned attitude.
    Paper,
    /// The full robot's zero-momentum map (both arms coupled, mounts, CM offsets, rotors and
    /// gears): the paper's polynomial family with its nominal base rotation solved so that
    /// the exact final base attitude is the target.
    Exact,
}

/// What to plan. Angles in rad, absolute (from the inertial x axis) as in the paper.
#[derive(Clone, Debug, PartialEq)]
pub struct PlanSpec {
    pub model: PlanningModel,
    /// Start of the motion; before it the references hold the start values.
    pub t_start: f64,
    /// Motion duration `T > 0`; after `t_start + T` the references hold the final values.
    pub duration: f64,
    pub base_theta_start: f64,
    /// The desired base attitude at the end.
    pub base_theta_final: f64,
    /// One per arm of the robot, in the robot's order.
    pub arms: Vec<ArmSpec>,
}

/// One arm's part of a [`PlanSpec`].
#[derive(Clone, Debug, PartialEq)]
pub struct ArmSpec {
    /// Absolute link angles `[θ1, θ2]` at the start.
    pub theta_start: [f64; 2],
    /// Absolute link angles `[θ1, θ2]` at the end.
    pub theta_final: [f64; 2],
    /// The `w⁴` coefficient of `g`; `None`: chosen by the paper's rule (widest range of final
    /// base attitudes), or, if that `b4` cannot reach this arm's share, the middle of the
    /// feasible `b4` interval at the share.
    pub b4: Option<f64>,
    /// This arm's share of the base rotation in the paper's model (planning model 1 only);
    /// `None`: the arms without a given share split the rest of the rotation so that each
    /// sits at the same relative position in its feasible share interval (this maximizes the
    /// smallest relative margin).
    pub share: Option<f64>,
}

/// How an arm's `b4` was chosen.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum B4Choice {
    /// Given in the [`ArmSpec`].
    Given,
    /// The paper's rule: the widest share interval.
    PaperRule,
    /// The paper's `b4` cannot reach this arm's share: the middle of the `b4` interval there.
    CentredAtShare,
    /// The arm does not move; `b4` plays no part.
    Stationary,
}

/// What the planner found for one arm (for the initialization log and for tests).
#[derive(Clone, Debug, PartialEq)]
pub struct ArmReport {
    pub name: String,
    pub deltas: Deltas,
    /// `false`: start = final, the arm stays still with share 0.
    pub moving: bool,
    /// The `b4` used (0 for a stationary arm) and how it was chosen.
    pub b4: f64,
    pub b4_choice: B4Choice,
    /// The `b4` of the paper's rule, if the arm moves and some `b4` is feasible.
    pub paper_b4: Option<f64>,
    /// This arm's share of the base rotation in the paper's model (the nominal one handed to
    /// the transform).
    pub share: f64,
    /// Feasible `b4` at the share used (`(−∞, ∞)` for a stationary arm).
    pub b4_interval_at_share: Interval,
    /// Feasible shares at the `b4` used.
    pub share_interval_at_b4: Interval,
    /// Every `b4` feasible with some share (`(−∞, ∞)` for a stationary arm).
    pub b4_range: Interval,
    /// Every share feasible with some `b4`.
    pub share_range: Interval,
    /// `(min, max)` of `c` along the planned path.
    pub c_range: Interval,
}

/// Refuses non-finite numbers, a duration that is not positive and a plan for another
/// number of arms than the robot has.
pub(super) fn check_spec(params: &Robot, spec: &PlanSpec) -> Result<(), Refusal> {
    let finite = |parameter: Parameter, v: f64| {
        if v.is_finite() {
            Ok(())
        } else {
            Err(Refusal::NotFinite(parameter, v))
        }
    };
    if !(spec.duration.is_finite() && spec.duration > 0.0) {
        return Err(Refusal::Duration(spec.duration));
    }
    finite(Parameter::TStart, spec.t_start)?;
    finite(Parameter::BaseThetaStart, spec.base_theta_start)?;
    finite(Parameter::BaseThetaFinal, spec.base_theta_final)?;
    if spec.arms.len() != params.arms.len() {
        return Err(Refusal::ArmCount {
            given: spec.arms.len(),
            robot: params.arms.len(),
        });
    }
    for (a, arm) in spec.arms.iter().enumerate() {
        for link in 1..=2 {
            finite(Parameter::ThetaStart(a, link), arm.theta_start[link - 1])?;
            finite(Parameter::ThetaFinal(a, link), arm.theta_final[link - 1])?;
        }
        if let Some(b4) = arm.b4 {
            finite(Parameter::B4(a), b4)?;
        }
        if let Some(share) = arm.share {
            finite(Parameter::Share(a), share)?;
        }
    }
    Ok(())
}
