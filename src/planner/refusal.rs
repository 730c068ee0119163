//! Why the paper's planner refuses a plan, as data, and the sentences that explain it. Every
//! parameter a sentence mentions is named by the caller through [`PlanNames`] (an FMU names
//! its variables), so the planner spells no parameter name itself. Imports the planner's
//! interval type and the robot's naming rules only.

use super::arm::Interval;
use crate::robot::{Names, Quantity, Robot};

/// A parameter of the plan that a message names.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Parameter {
    /// The motion duration `T`.
    Duration,
    TStart,
    BaseThetaStart,
    BaseThetaFinal,
    /// Arm, link (1-based): an absolute link angle at the start.
    ThetaStart(usize, usize),
    /// Arm, link (1-based): an absolute link angle at the end.
    ThetaFinal(usize, usize),
    /// Arm: a given `b4`.
    B4(usize),
    /// Arm: a given share of the base rotation.
    Share(usize),
}

/// A setting that a refusal proposes instead of what was asked.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Setting {
    /// Let the planner split the base rotation between the arms.
    SplitAuto,
    /// Plan with the paper's simplified model (planning model 1).
    PaperModel,
    /// Plan with the exact model of the robot (planning model 2).
    ExactModel,
}

/// How the planner's messages name its parameters and settings, and the robot's quantities.
pub trait PlanNames: Names {
    fn parameter(&self, parameter: Parameter) -> String;
    /// The setting as an assignment the user can make (an FMU: a variable and its value).
    fn setting(&self, setting: Setting) -> String;
}

/// Why a plan was refused.
#[derive(Clone, Debug, PartialEq)]
pub enum Refusal {
    /// A parameter is NaN or infinite, with its value.
    NotFinite(Parameter, f64),
    /// The motion duration is not finite and positive.
    Duration(f64),
    /// The plan has `given` arms, the robot `robot`.
    ArmCount { given: usize, robot: usize },
    /// One or more arms cannot be planned as asked, in the robot's order.
    Arms(Vec<Arm>),
    /// Planning model 2: the exact final attitude is not monotone in the nominal rotation
    /// (the exact rotations at both ends of the nominal range and in its middle).
    NotMonotone { ends: [f64; 2], middle: f64 },
    /// Planning model 2: the target lies outside the final attitudes the exact model reaches
    /// (`reachable_final`); the paper's model would claim `paper_final`.
    OutOfReachExact {
        target: f64,
        reachable_final: Interval,
        paper_final: Interval,
    },
    /// Every share is given and they do not add up to the desired rotation `total`.
    SharesDoNotAdd {
        given_sum: f64,
        total: f64,
        reachable_final: Interval,
    },
    /// The arms without a given share cannot make the rotation `needed` (they reach
    /// `free_reach` together).
    OutOfReach {
        target: f64,
        needed: f64,
        free: Vec<FreeArm>,
        free_reach: Interval,
        given_sum: f64,
        reachable_final: Interval,
    },
    /// The robot or its momentum map refused (their messages name what they refuse).
    Model(String),
}

/// One arm's refusal.
#[derive(Clone, Debug, PartialEq)]
pub struct Arm {
    pub arm: usize,
    pub refusal: ArmRefusal,
}

/// An arm that had to take part of the rotation in [`Refusal::OutOfReach`].
#[derive(Clone, Debug, PartialEq)]
pub struct FreeArm {
    pub arm: usize,
    /// Its feasible shares (at its given `b4`, or with `b4` free).
    pub shares: Interval,
    pub given_b4: Option<f64>,
}

/// Why one arm cannot be planned. `least` is the least violation `max|c| − 1` of constraint
/// (23) found; `reachable_final` the final base attitudes the whole plan reaches.
#[derive(Clone, Debug, PartialEq)]
pub enum ArmRefusal {
    /// The start and final joint angles cannot be planned, whatever `b4` and share.
    Motion(MotionRefusal),
    /// Δ0..Δ3 not finite and positive (Δ3 = 0 when the link-2 CM is on the elbow).
    Deltas([f64; 4]),
    /// A given `b4` that no share makes feasible.
    GivenB4Infeasible {
        b4: f64,
        least: f64,
        b4_range: Interval,
        paper_b4: f64,
        /// The given share and the feasible `b4` there (`None`: none).
        given_share: Option<(f64, Option<Interval>)>,
        share_range: Interval,
        reachable_final: Interval,
    },
    /// A share that no `b4` makes feasible.
    ShareInfeasible {
        share: f64,
        least: f64,
        share_range: Interval,
        reachable_final: Interval,
    },
    /// A `(b4, share)` pair that violates (23) while others are feasible.
    PairInfeasible {
        b4: f64,
        share: f64,
        c_range: Interval,
        b4_at_share: Option<Interval>,
        share_at_b4: Option<Interval>,
        b4_range: Interval,
        share_range: Interval,
        reachable_final: Interval,
    },
    /// An arm that stays still was given a nonzero share.
    StillArmShare(f64),
    /// Planning model 2 was given a share.
    ShareInExactModel,
}

/// A message of the robot or the dynamics.
impl From<String> for Refusal {
    fn from(message: String) -> Self {
        Refusal::Model(message)
    }
}

/// Why an arm's start and final joint angles cannot be planned.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum MotionRefusal {
    /// `θ1` stays at `theta1` while `θ2` goes `theta2[0] → theta2[1]`.
    ElbowOnly { theta1: f64, theta2: [f64; 2] },
    /// The start elbow angle `θ2 − θ1` is 0 or ±180°.
    SingularStartElbow(f64),
    /// The elbow angle goes `elbow[0] → elbow[1]` off the start's branch `sigma`.
    BranchChange { elbow: [f64; 2], sigma: i8 },
    /// No `(b4, share)` is feasible; `least` the least violation `max|c| − 1` of (23).
    NoFeasiblePair { least: f64 },
}

impl Refusal {
    /// The refusal as a message; arms are named after the robot's arms.
    pub fn message(&self, robot: &Robot, names: &dyn PlanNames) -> String {
        let parameter = |p| names.parameter(p);
        let reachable = |r: &Interval| reachable_final(names, *r);
        match self {
            Refusal::NotFinite(p, v) => format!("{} = {v}: must be finite", parameter(*p)),
            Refusal::Duration(t) => format!(
                "{} = {t}: the motion duration must be finite and > 0",
                parameter(Parameter::Duration)
            ),
            Refusal::ArmCount { given, robot } => {
                format!("the plan specifies {given} arms but the robot has {robot}")
            }
            Refusal::Arms(arms) => arms
                .iter()
                .map(|a| a.message(robot, names))
                .collect::<Vec<_>>()
                .join("\n"),
            Refusal::NotMonotone { ends, middle } => format!(
                "planning model 2: the exact final attitude is not monotone in the nominal \
                 rotation for this motion (ends {} and {}, middle {}); plan it with the \
                 paper's model ({})",
                fmt_angle(ends[0]),
                fmt_angle(ends[1]),
                fmt_angle(*middle),
                names.setting(Setting::PaperModel)
            ),
            Refusal::OutOfReachExact {
                target,
                reachable_final,
                paper_final,
            } => format!(
                "{} = {}: out of reach of the exact model of the robot; reachable: {} with the \
                 paper's polynomials (the paper's simplified model would claim {})",
                parameter(Parameter::BaseThetaFinal),
                fmt_angle(*target),
                reachable(reachable_final),
                fmt_interval(*paper_final)
            ),
            Refusal::SharesDoNotAdd {
                given_sum,
                total,
                reachable_final,
            } => format!(
                "the given shares add up to {} but {} - {} = {}; reachable: {}",
                fmt_angle(*given_sum),
                parameter(Parameter::BaseThetaFinal),
                parameter(Parameter::BaseThetaStart),
                fmt_angle(*total),
                reachable(reachable_final)
            ),
            Refusal::OutOfReach {
                target,
                needed,
                free,
                free_reach,
                given_sum,
                reachable_final,
            } => {
                let arm_names: Vec<&str> = free
                    .iter()
                    .map(|f| robot.arms[f.arm].name.as_str())
                    .collect();
                let mut msg = format!(
                    "{} = {}: out of reach, the base rotation {} needed from the arms {} is \
                     outside the reachable {} (given shares: {}); reachable: {}",
                    parameter(Parameter::BaseThetaFinal),
                    fmt_angle(*target),
                    fmt_angle(*needed),
                    arm_names.join(" + "),
                    fmt_interval(*free_reach),
                    fmt_angle(*given_sum),
                    reachable(reachable_final)
                );
                for (f, name) in free.iter().zip(arm_names) {
                    let shares = fmt_interval(f.shares);
                    msg += &format!("; {name}: shares in {shares}");
                    if let Some(b4) = f.given_b4 {
                        msg += &format!(" at the given b4 = {b4}");
                    }
                }
                msg
            }
            Refusal::Model(m) => m.clone(),
        }
    }
}

impl Arm {
    fn message(&self, robot: &Robot, names: &dyn PlanNames) -> String {
        let name = &robot.arms[self.arm].name;
        let reachable = |r: &Interval| reachable_final(names, *r);
        let elbow_angles = "theta[2] - theta[1]";
        match &self.refusal {
            ArmRefusal::Motion(MotionRefusal::ElbowOnly { theta1, theta2 }) => format!(
                "{name}: only the elbow moves (theta[1] stays at {}, theta[2] goes {} -> {}): w = \
                 theta[1] is the path parameter of the planner, an elbow-only motion cannot be planned",
                fmt_angle(*theta1),
                fmt_angle(theta2[0]),
                fmt_angle(theta2[1])
            ),
            ArmRefusal::Motion(MotionRefusal::SingularStartElbow(elbow)) => format!(
                "{name}: the start elbow angle {elbow_angles} = {} is singular (0: stretched, \
                 ±180°: folded): the elbow branch of the inverse transform (24)/(25) is undefined",
                fmt_angle(*elbow)
            ),
            ArmRefusal::Motion(MotionRefusal::BranchChange { elbow, sigma }) => format!(
                "{name}: elbow branch change: {elbow_angles} goes {} -> {}; the inverse transform \
                 keeps the branch sign({elbow_angles}) = {sigma:+} of the start, so the final elbow \
                 angle must have the same sign, not be 0 or ±180°, and not wind by a full turn",
                fmt_angle(elbow[0]),
                fmt_angle(elbow[1])
            ),
            ArmRefusal::Deltas(deltas) => format!(
                "{name}: Δ0..Δ3 = {deltas:?} must be finite and > 0 (Δ3 = 0 when {} = 0: the \
                 planner needs the link-2 CM off the elbow)",
                names.name(Quantity::LinkCm(self.arm, 1))
            ),
            ArmRefusal::Motion(MotionRefusal::NoFeasiblePair { least }) => format!(
                "{name}: constraint (23) -1 <= c <= 1 fails for every b4 and every share (at best \
                 max|c| = {:.6} along the path): these start and final joint angles cannot be planned",
                1.0 + least
            ),
            ArmRefusal::GivenB4Infeasible {
                b4,
                least,
                b4_range,
                paper_b4,
                given_share,
                share_range,
                reachable_final,
            } => {
                let mut msg = format!(
                    "{name}: b4 = {b4}: constraint (23) -1 <= c <= 1 fails for every share of the \
                     base rotation (at best max|c| = {:.6} along the path); feasible b4 for {name}: \
                     {} (paper's rule: {paper_b4:.6})",
                    1.0 + least,
                    fmt_plain(*b4_range)
                );
                if let Some((share, b4_at_share)) = given_share {
                    msg += &format!("; at the given share {}: ", fmt_angle(*share));
                    msg += &b4_at_share.map_or("no b4 is feasible".into(), |i| {
                        format!("b4 in {}", fmt_plain(i))
                    });
                }
                msg + &format!(
                    "; with b4 free {name} reaches shares {}; with every b4 free, reachable: {}",
                    fmt_interval(*share_range),
                    reachable(reachable_final)
                )
            }
            ArmRefusal::ShareInfeasible {
                share,
                least,
                share_range,
                reachable_final,
            } => format!(
                "{name}: share {}: constraint (23) -1 <= c <= 1 fails for every b4 (at best \
                 max|c| = {:.6}); feasible shares for {name}: {}; reachable: {}",
                fmt_angle(*share),
                1.0 + least,
                fmt_interval(*share_range),
                reachable(reachable_final)
            ),
            ArmRefusal::PairInfeasible {
                b4,
                share,
                c_range: (lo, hi),
                b4_at_share,
                share_at_b4,
                b4_range,
                share_range,
                reachable_final,
            } => {
                let mut msg = format!(
                    "{name}: b4 = {b4}, share {}: constraint (23) -1 <= c <= 1 violated, c ranges \
                     over [{lo:.9}, {hi:.9}] along the path",
                    fmt_angle(*share)
                );
                msg += &b4_at_share.map_or("; no b4 is feasible at this share".into(), |i| {
                    format!("; at this share feasible b4: {}", fmt_plain(i))
                });
                if let Some(i) = share_at_b4 {
                    msg += &format!("; at this b4 feasible shares: {}", fmt_interval(*i));
                }
                msg + &format!(
                    "; feasible b4 for some share: {}; shares with some b4: {}; reachable: {}",
                    fmt_plain(*b4_range),
                    fmt_interval(*share_range),
                    reachable(reachable_final)
                )
            }
            ArmRefusal::StillArmShare(share) => format!(
                "{name}: start = final configuration, the arm stays still and its share of the \
                 base rotation is 0, not {}",
                fmt_angle(*share)
            ),
            ArmRefusal::ShareInExactModel => format!(
                "{name}: a given share: planning model 2 (exact) chooses the split of the base \
                 rotation itself; let it ({}) or plan with the paper's model ({})",
                names.setting(Setting::SplitAuto),
                names.setting(Setting::PaperModel)
            ),
        }
    }
}

/// `<final attitude> in [a, b]`: the final base attitudes a plan reaches.
fn reachable_final(names: &dyn PlanNames, r: Interval) -> String {
    format!(
        "{} in {}",
        names.parameter(Parameter::BaseThetaFinal),
        fmt_interval(r)
    )
}

pub(crate) fn fmt_angle(x: f64) -> String {
    format!("{x:.9} rad ({:.4}°)", x.to_degrees())
}

pub(crate) fn fmt_interval((a, b): Interval) -> String {
    format!("[{}, {}]", fmt_angle(a), fmt_angle(b))
}

pub(crate) fn fmt_plain((a, b): Interval) -> String {
    format!("[{a:.6}, {b:.6}]")
}
