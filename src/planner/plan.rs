//! The dual-arm plan: specification, checks and refusals, the choice of `b4` and of the split
//! of the base rotation, the exact base rotation of planning model 2, and allocation-free
//! sampling of the joint references.

use std::fmt::Write as _;

use super::arm::{ArmProblem, Interval, arm_problem};
use super::exact::{ExactRotation, Path};
use super::math::{Deltas, EndpointCubic};
use super::numerics::brent;
use super::refusal::{
    Arm, ArmRefusal, FreeArm, MotionRefusal, Parameter, PlanNames, Refusal, Setting, fmt_angle,
    fmt_interval, fmt_plain,
};
use super::spec::{ArmReport, ArmSpec, B4Choice, PlanSpec, PlanningModel, check_spec};
use crate::dynamics::MomentumMap;
use crate::robot::{JointNames, Robot};

/// A feasible plan, ready to sample.
#[derive(Clone, Debug)]
pub struct Plan {
    pub(super) model: PlanningModel,
    pub(super) t_start: f64,
    pub(super) duration: f64,
    pub(super) base_theta_start: f64,
    pub(super) paths: Vec<ArmPath>,
    /// Per arm, the yaws of the two joints' origins: `q1 = θ1 − θ0 − ψ1`, `q2 = θ2 − θ1 − ψ2`.
    pub(super) yaw: Vec<[f64; 2]>,
    pub(super) reports: Vec<ArmReport>,
    /// The total base rotation reachable in the plan's model, and in the paper's model (at
    /// every `b4` the planner may choose, and at the `b4` used).
    pub(super) reachable_total: Interval,
    pub(super) reachable_nominal: Interval,
    reachable_nominal_at_b4: Interval,
    /// Planning model 2: the exact base rotation along the path, and the nominal total
    /// rotation handed to the paper's transform that makes it end on the target.
    pub(super) exact: Option<ExactRotation>,
    pub(super) nominal_total: f64,
}

#[derive(Clone, Debug)]
pub(crate) enum ArmPath {
    Still { theta: [f64; 2], c: f64 },
    Moving(MovingPath),
}

#[derive(Clone, Debug)]
pub(crate) struct MovingPath {
    pub(super) problem: ArmProblem,
    pub(super) cubic: EndpointCubic,
}

/// Plans the motion of `spec` for the robot `params`, or refuses it naming the arm, the
/// violated condition and what would be feasible.
pub fn plan(params: &Robot, spec: &PlanSpec) -> Result<Plan, Refusal> {
    Plan::new(params, spec)
}

/// The per-arm analysis before the split.
struct Analysis {
    problem: ArmProblem,
    b4_range: Interval,
    share_range: Interval,
    paper: Option<(f64, Interval)>,
    /// Feasible shares at the `b4` the arm would use without adapting it (given or paper);
    /// `Err(least violation)` for a given `b4` that no share makes feasible.
    slice: Result<Interval, f64>,
}

/// Everything the split and the paths need about the arms.
struct Arms<'a> {
    params: &'a Robot,
    spec: &'a PlanSpec,
    deltas: Vec<Deltas>,
    /// `None`: the arm stays still.
    analyses: Vec<Option<Analysis>>,
}

impl Arms<'_> {
    fn name(&self, k: usize) -> &str {
        &self.params.arms[k].name
    }

    /// An arm's feasible shares: at its own `b4` (given or paper), or over every `b4` where the
    /// planner chooses it (`b4_free`).
    fn interval(&self, k: usize, b4_free: bool) -> Interval {
        match &self.analyses[k] {
            None => (0.0, 0.0),
            Some(a) if b4_free && self.spec.arms[k].b4.is_none() => a.share_range,
            Some(a) => a.slice.unwrap_or(a.share_range),
        }
    }

    fn sum(&self, ks: &[usize], b4_free: bool) -> Interval {
        ks.iter().fold((0.0, 0.0), |acc, &k| {
            let i = self.interval(k, b4_free);
            (acc.0 + i.0, acc.1 + i.1)
        })
    }

    /// The total rotation every arm together reaches in the paper's model.
    fn reachable(&self) -> Interval {
        let all: Vec<usize> = (0..self.spec.arms.len()).collect();
        self.sum(&all, true)
    }

    /// The final base attitudes of the total rotations `r`.
    fn final_attitudes(&self, r: Interval) -> Interval {
        let t0 = self.spec.base_theta_start;
        (t0 + r.0, t0 + r.1)
    }
}

impl Plan {
    pub fn new(params: &Robot, spec: &PlanSpec) -> Result<Plan, Refusal> {
        params
            .validate(&JointNames(params))
            .map_err(Refusal::Model)?;
        check_spec(params, spec)?;
        let arms = analyse_arms(params, spec)?;
        let yaw: Vec<[f64; 2]> = params
            .arms
            .iter()
            .map(|a| [a.joints[0].origin.rpy[2], a.joints[1].origin.rpy[2]])
            .collect();
        let target = spec.base_theta_final - spec.base_theta_start;
        let reachable_nominal = arms.reachable();
        let (paths, reports, exact, reachable_total, nominal_total) = match spec.model {
            PlanningModel::Paper => {
                let (paths, reports) = nominal_paths(&arms, target, true)?;
                (paths, reports, None, reachable_nominal, target)
            }
            PlanningModel::Exact => {
                let s = solve_exact(&arms, &yaw, target)?;
                (s.paths, s.reports, Some(s.exact), s.range, s.nominal_total)
            }
        };
        let reachable_nominal_at_b4 = reports.iter().fold((0.0, 0.0), |acc, r| {
            (
                acc.0 + r.share_interval_at_b4.0,
                acc.1 + r.share_interval_at_b4.1,
            )
        });
        Ok(Plan {
            model: spec.model,
            t_start: spec.t_start,
            duration: spec.duration,
            base_theta_start: spec.base_theta_start,
            paths,
            yaw,
            reports,
            reachable_total,
            reachable_nominal,
            reachable_nominal_at_b4,
            exact,
            nominal_total,
        })
    }

    /// Per arm, in the robot's order.
    pub fn arms(&self) -> &[ArmReport] {
        &self.reports
    }

    /// The total base rotation reachable in the plan's model: in the paper's model the sum of
    /// each arm's share interval at its given `b4`, or over all `b4` where the planner chooses
    /// it; in the exact model the rotation the real robot makes at the ends of that range.
    pub fn reachable_total(&self) -> Interval {
        self.reachable_total
    }

    /// Planning model 2: the exact base rotation along the path.
    pub fn exact(&self) -> Option<&ExactRotation> {
        self.exact.as_ref()
    }

    /// A few lines for the initialization log: per arm the Δ's, `b4`, share, their feasible
    /// intervals and the range of `c`; the reachable final base attitudes.
    pub fn summary(&self, names: &dyn PlanNames) -> String {
        let mut s = String::new();
        for r in &self.reports {
            let d = &r.deltas;
            let _ = write!(
                s,
                "{}: Δ0..Δ3 = {:.6}, {:.6}, {:.6}, {:.6}; ",
                r.name, d.d0, d.d1, d.d2, d.d3
            );
            if r.moving {
                let _ = writeln!(
                    s,
                    "b4 = {:.6} ({:?}; paper rule {}), b4 feasible at this share {}, b4 feasible for some \
                     share {}; share {}, shares feasible at this b4 {}, with any b4 {}; c in [{:.6}, {:.6}]",
                    r.b4,
                    r.b4_choice,
                    r.paper_b4.map_or("-".into(), |b| format!("{b:.6}")),
                    fmt_plain(r.b4_interval_at_share),
                    fmt_plain(r.b4_range),
                    fmt_angle(r.share),
                    fmt_interval(r.share_interval_at_b4),
                    fmt_interval(r.share_range),
                    r.c_range.0,
                    r.c_range.1
                );
            } else {
                let _ = writeln!(s, "start = final, stays still (share 0)");
            }
        }
        let t0 = self.base_theta_start;
        let (a, b) = self.reachable_nominal;
        let (c, d) = self.reachable_nominal_at_b4;
        let final_attitude = names.parameter(Parameter::BaseThetaFinal);
        let _ = write!(
            s,
            "reachable {final_attitude}: {} ({} at the b4 used)",
            fmt_interval((t0 + a, t0 + b)),
            fmt_interval((t0 + c, t0 + d))
        );
        if let Some(exact) = &self.exact {
            let (a, b) = self.reachable_total;
            let _ = write!(
                s,
                " in the paper's model;\nexact model ({}): reachable {final_attitude} {}; nominal \
                 rotation {} for the target; exact final attitude {} ({} segments)",
                names.setting(Setting::ExactModel),
                fmt_interval((t0 + a, t0 + b)),
                fmt_angle(self.nominal_total),
                fmt_angle(exact.final_attitude()),
                exact.segments()
            );
        }
        s
    }

    pub fn model(&self) -> PlanningModel {
        self.model
    }

    #[cfg(test)]
    pub(crate) fn t_start(&self) -> f64 {
        self.t_start
    }

    #[cfg(test)]
    pub(crate) fn duration(&self) -> f64 {
        self.duration
    }

    #[cfg(test)]
    pub(crate) fn t_end(&self) -> f64 {
        self.t_start + self.duration
    }
}

/// The paper's paths for the nominal total rotation `total`: split over the arms, `b4` by the
/// paper's rule.
fn nominal_paths(
    arms: &Arms,
    total: f64,
    intervals: bool,
) -> Result<(Vec<ArmPath>, Vec<ArmReport>), Refusal> {
    let shares = split(arms, total)?;
    arm_paths(arms, &shares, intervals)
}

/// A planning-model-2 solution: the paper's paths for the nominal total that ends on target.
struct ExactSolution {
    paths: Vec<ArmPath>,
    reports: Vec<ArmReport>,
    exact: ExactRotation,
    /// The exact rotations reachable over the paper model's reachable totals.
    range: Interval,
    nominal_total: f64,
}

/// Planning model 2: the nominal total rotation `S` handed to the paper's transform (split
/// and `b4` by the paper's rules, so every path keeps the paper's feasibility guarantees)
/// whose exact final rotation is `target`. Brent's method on `S ↦ θ0_exact(S) − target` over
/// the totals the paper's model reaches, after checking the map is monotone there (ends and
/// middle) and the target inside its range.
fn solve_exact(arms: &Arms, yaw: &[[f64; 2]], target: f64) -> Result<ExactSolution, Refusal> {
    let (params, spec) = (arms.params, arms.spec);
    let reachable_nominal = arms.reachable();
    if let Some(k) = spec.arms.iter().position(|a| a.share.is_some()) {
        return Err(Refusal::Arms(vec![Arm {
            arm: k,
            refusal: ArmRefusal::ShareInExactModel,
        }]));
    }
    let mut map = MomentumMap::new(params).map_err(Refusal::Model)?;
    // The exact final attitude of the paper's plan for the nominal total `s`.
    let mut exact_plan = |s: f64, intervals: bool| {
        let (paths, reports) = nominal_paths(arms, s, intervals)?;
        let mut path = Path::new(&paths, yaw, &mut map);
        let exact =
            ExactRotation::integrate(&mut path, spec.base_theta_start).map_err(Refusal::Model)?;
        Ok::<_, Refusal>((paths, reports, exact))
    };
    let (lo, hi) = reachable_nominal;
    let f_lo = exact_plan(lo, false)?.2.final_attitude() - spec.base_theta_start;
    let f_hi = exact_plan(hi, false)?.2.final_attitude() - spec.base_theta_start;
    let f_mid = exact_plan(0.5 * (lo + hi), false)?.2.final_attitude() - spec.base_theta_start;
    let range = (f_lo.min(f_hi), f_lo.max(f_hi));
    if f_mid < range.0 || f_mid > range.1 {
        return Err(Refusal::NotMonotone {
            ends: [f_lo, f_hi],
            middle: f_mid,
        });
    }
    let slack = 1e-12 * (1.0 + range.0.abs().max(range.1.abs()));
    if target < range.0 - slack || target > range.1 + slack {
        return Err(Refusal::OutOfReachExact {
            target: spec.base_theta_final,
            reachable_final: arms.final_attitudes(range),
            paper_final: arms.final_attitudes(reachable_nominal),
        });
    }
    let s = brent(
        |s| {
            let exact = exact_plan(s, false)?.2;
            Ok::<_, Refusal>(exact.final_attitude() - spec.base_theta_start - target)
        },
        lo,
        hi,
        (f_lo - target, f_hi - target),
        1e-15,
    )?;
    let (paths, reports, exact) = exact_plan(s, true)?;
    Ok(ExactSolution {
        paths,
        reports,
        exact,
        range,
        nominal_total: s,
    })
}

/// Per arm: the model, its motion and its feasible sets; refuses arms that cannot be planned
/// and given `b4` that no share makes feasible.
fn analyse_arms<'a>(params: &'a Robot, spec: &'a PlanSpec) -> Result<Arms<'a>, Refusal> {
    let mut arms = Arms {
        params,
        spec,
        deltas: Vec::with_capacity(spec.arms.len()),
        analyses: Vec::with_capacity(spec.arms.len()),
    };
    let mut errors = Vec::new();
    for (k, arm) in spec.arms.iter().enumerate() {
        let d = Deltas::of_arm(params, k)?;
        arms.deltas.push(d);
        match analyse_arm(d, arm) {
            Ok(a) => arms.analyses.push(a),
            Err(refusal) => {
                errors.push(Arm {
                    arm: k,
                    refusal: ArmRefusal::Motion(refusal),
                });
                arms.analyses.push(None);
            }
        }
    }
    if !errors.is_empty() {
        return Err(Refusal::Arms(errors));
    }
    // What the arms reach when the planner chooses every b4.
    let free_b4_total = arms.analyses.iter().flatten().fold((0.0, 0.0), |acc, a| {
        (acc.0 + a.share_range.0, acc.1 + a.share_range.1)
    });
    for (k, a) in arms.analyses.iter().enumerate() {
        if let (Some(a), Some(b4)) = (a, spec.arms[k].b4)
            && let Err(least) = a.slice
        {
            let refusal = b4_refusal(
                a,
                b4,
                least,
                spec.arms[k].share,
                arms.final_attitudes(free_b4_total),
            );
            errors.push(Arm { arm: k, refusal });
        }
    }
    if !errors.is_empty() {
        return Err(Refusal::Arms(errors));
    }
    Ok(arms)
}

/// Each arm's share of the nominal `total` rotation: stationary arms 0, given shares as
/// given, the others split the rest at the same relative position in their feasible share
/// intervals (at their own `b4` if that reaches, else with `b4` free).
fn split(arms: &Arms, total: f64) -> Result<Vec<f64>, Refusal> {
    let spec = arms.spec;
    let mut shares: Vec<Option<f64>> = spec.arms.iter().map(|a| a.share).collect();
    for (k, a) in arms.analyses.iter().enumerate() {
        if a.is_none() {
            match shares[k] {
                Some(s) if s != 0.0 => {
                    return Err(Refusal::Arms(vec![Arm {
                        arm: k,
                        refusal: ArmRefusal::StillArmShare(s),
                    }]));
                }
                _ => shares[k] = Some(0.0),
            }
        }
    }
    let free: Vec<usize> = (0..spec.arms.len())
        .filter(|&k| shares[k].is_none())
        .collect();
    let given_sum: f64 = shares.iter().flatten().sum();
    let remaining = total - given_sum;
    let reachable_total = arms.reachable();
    if free.is_empty() {
        if (remaining).abs() > 1e-9 * (1.0 + total.abs()) {
            return Err(Refusal::SharesDoNotAdd {
                given_sum,
                total,
                reachable_final: arms.final_attitudes(reachable_total),
            });
        }
    } else {
        let mut split = None;
        for b4_free in [false, true] {
            let (lo, hi) = arms.sum(&free, b4_free);
            // a target set to a reported end must not fail on the last bit
            let slack = 1e-12 * (1.0 + lo.abs().max(hi.abs()));
            if remaining >= lo - slack && remaining <= hi + slack {
                split = Some(b4_free);
                break;
            }
        }
        let Some(b4_free) = split else {
            return Err(Refusal::OutOfReach {
                target: spec.base_theta_start + total,
                needed: remaining,
                free: free
                    .iter()
                    .map(|&k| FreeArm {
                        arm: k,
                        shares: arms.interval(k, true),
                        given_b4: spec.arms[k].b4,
                    })
                    .collect(),
                free_reach: arms.sum(&free, true),
                given_sum,
                reachable_final: arms.final_attitudes(reachable_total),
            });
        };
        let (lo, hi) = arms.sum(&free, b4_free);
        // the same relative position λ in every free arm's interval
        let lambda = if hi > lo {
            ((remaining - lo) / (hi - lo)).clamp(0.0, 1.0)
        } else {
            0.5
        };
        for &k in &free {
            let (a, b) = arms.interval(k, b4_free);
            shares[k] = Some(a + lambda * (b - a));
        }
    }
    Ok(shares
        .into_iter()
        .map(|s| s.expect("every share is set"))
        .collect())
}

/// Each arm's `b4`, the final checks of (23) and the paths, for these shares; with
/// `intervals` the reports also get the feasible intervals around the plan (they cost more
/// than the plan: the exact planner asks for them only for its final plan).
fn arm_paths(
    arms: &Arms,
    shares: &[f64],
    intervals: bool,
) -> Result<(Vec<ArmPath>, Vec<ArmReport>), Refusal> {
    let spec = arms.spec;
    let reachable_total = arms.reachable();
    let mut errors = Vec::new();
    let mut paths = Vec::with_capacity(spec.arms.len());
    let mut reports = Vec::with_capacity(spec.arms.len());
    for (k, arm) in spec.arms.iter().enumerate() {
        let name = arms.name(k);
        let share = shares[k];
        let Some(a) = &arms.analyses[k] else {
            let c = (arm.theta_start[1] - arm.theta_start[0]).cos();
            paths.push(ArmPath::Still {
                theta: arm.theta_start,
                c,
            });
            reports.push(ArmReport {
                name: name.to_string(),
                deltas: arms.deltas[k],
                moving: false,
                b4: 0.0,
                b4_choice: B4Choice::Stationary,
                paper_b4: None,
                share: 0.0,
                b4_interval_at_share: (f64::NEG_INFINITY, f64::INFINITY),
                share_interval_at_b4: (0.0, 0.0),
                b4_range: (f64::NEG_INFINITY, f64::INFINITY),
                share_range: (0.0, 0.0),
                c_range: (c, c),
            });
            continue;
        };
        let p = &a.problem;
        let (b4, choice) = match (arm.b4, a.paper) {
            (Some(b4), _) => (b4, B4Choice::Given),
            (None, Some((b4, slice))) if share >= slice.0 && share <= slice.1 => {
                (b4, B4Choice::PaperRule)
            }
            (None, _) => match p.centred_b4(share) {
                Ok(b4) => (b4, B4Choice::CentredAtShare),
                Err(least) => {
                    let refusal = ArmRefusal::ShareInfeasible {
                        share,
                        least,
                        share_range: a.share_range,
                        reachable_final: arms.final_attitudes(reachable_total),
                    };
                    errors.push(Arm { arm: k, refusal });
                    continue;
                }
            },
        };
        if !p.is_feasible(b4, share) {
            let refusal = refusal_at(a, b4, share, arms.final_attitudes(reachable_total));
            errors.push(Arm { arm: k, refusal });
            continue;
        }
        let (b4_at_share, share_at_b4) = if intervals {
            (
                p.b4_interval(share).unwrap_or((b4, b4)),
                p.share_interval(b4).unwrap_or((share, share)),
            )
        } else {
            ((b4, b4), (share, share))
        };
        let cubic = p.cubic(b4, share);
        reports.push(ArmReport {
            name: name.to_string(),
            deltas: arms.deltas[k],
            moving: true,
            b4,
            b4_choice: choice,
            paper_b4: a.paper.map(|(b, _)| b),
            share,
            b4_interval_at_share: b4_at_share,
            share_interval_at_b4: share_at_b4,
            b4_range: a.b4_range,
            share_range: a.share_range,
            c_range: cubic.range(),
        });
        paths.push(ArmPath::Moving(MovingPath {
            problem: p.clone(),
            cubic,
        }));
    }
    if !errors.is_empty() {
        return Err(Refusal::Arms(errors));
    }
    Ok((paths, reports))
}

/// `None` for an arm that stays still; refuses what [`arm_problem`] refuses and arms for which
/// no `(b4, share)` (or no share at a given `b4`) is feasible.
fn analyse_arm(d: Deltas, arm: &ArmSpec) -> Result<Option<Analysis>, MotionRefusal> {
    let Some(problem) = arm_problem(d, arm.theta_start, arm.theta_final)? else {
        return Ok(None);
    };
    let b4_range = problem
        .b4_range()
        .map_err(|least| MotionRefusal::NoFeasiblePair { least })?;
    let share_range = problem.share_range().unwrap_or((0.0, 0.0));
    let paper = if arm.b4.is_none() {
        Some(problem.paper_b4(b4_range))
    } else {
        None
    };
    let slice = match (arm.b4, paper) {
        (Some(b4), _) => problem.share_interval(b4),
        (None, Some((_, slice))) => Ok(slice),
        (None, None) => unreachable!("auto b4 has a paper value"),
    };
    Ok(Some(Analysis {
        problem,
        b4_range,
        share_range,
        paper,
        slice,
    }))
}

/// The refusal of a given `b4` that violates (23) for every share.
fn b4_refusal(
    a: &Analysis,
    b4: f64,
    least: f64,
    share: Option<f64>,
    reachable_final: Interval,
) -> ArmRefusal {
    let p = &a.problem;
    ArmRefusal::GivenB4Infeasible {
        b4,
        least,
        b4_range: a.b4_range,
        paper_b4: p.paper_b4(a.b4_range).0,
        given_share: share.map(|share| (share, p.b4_interval(share).ok())),
        share_range: a.share_range,
        reachable_final,
    }
}

/// The refusal of a `(b4, share)` pair that violates (23) for an arm with a feasible set.
fn refusal_at(a: &Analysis, b4: f64, share: f64, reachable_final: Interval) -> ArmRefusal {
    let p = &a.problem;
    ArmRefusal::PairInfeasible {
        b4,
        share,
        c_range: p.c_range(b4, share),
        b4_at_share: p.b4_interval(share).ok(),
        share_at_b4: p.share_interval(b4).ok(),
        b4_range: a.b4_range,
        share_range: a.share_range,
        reachable_final,
    }
}
