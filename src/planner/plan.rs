//! The dual-arm plan: specification, checks and refusals, the choice of `b4` and of the split
//! of the base rotation, and allocation-free sampling of the joint references.

use std::fmt::Write as _;

use super::arm::{ArmProblem, Interval};
use super::math::{Deltas, ElbowBranch, EndpointCubic, quintic, sin_of_acos};
use crate::robot::{JointNames, Robot};

/// What to plan. Angles in rad, absolute (from the inertial x axis) as in the paper.
#[derive(Clone, Debug, PartialEq)]
pub struct PlanSpec {
    /// Start of the motion; before it the references hold the start values.
    pub t_start: f64,
    /// Motion duration `T > 0`; after `t_start + T` the references hold the final values.
    pub duration: f64,
    pub base_theta_start: f64,
    /// The desired base attitude at the end: `base_theta_final − base_theta_start` is split
    /// between the arms (see [`ArmSpec::share`]).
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
    /// This arm's share of the base rotation (its `θ0` goes from `base_theta_start` to
    /// `base_theta_start + share` in its own planning model); `None`: the arms without a given
    /// share split the rest of the rotation so that each sits at the same relative position
    /// in its feasible share interval (this maximizes the smallest relative margin).
    pub share: Option<f64>,
}

impl PlanSpec {
    /// The paper's section 4 example: mission (0°, 30°) → (30°, 60°), balance
    /// (180°, 150°) → (140°, 100°), base from 0°, T = 10 s from t = 0, `b4` and split chosen by
    /// the planner.
    pub fn paper(base_theta_final: f64) -> Self {
        let deg = f64::to_radians;
        let arm = |start: [f64; 2], end: [f64; 2]| ArmSpec {
            theta_start: start.map(deg),
            theta_final: end.map(deg),
            b4: None,
            share: None,
        };
        PlanSpec {
            t_start: 0.0,
            duration: 10.0,
            base_theta_start: 0.0,
            base_theta_final,
            arms: vec![
                arm([0.0, 30.0], [30.0, 60.0]),
                arm([180.0, 150.0], [140.0, 100.0]),
            ],
        }
    }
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
    /// This arm's share of the base rotation.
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

/// A feasible plan, ready to sample.
#[derive(Clone, Debug)]
pub struct Plan {
    t_start: f64,
    duration: f64,
    base_theta_start: f64,
    paths: Vec<ArmPath>,
    reports: Vec<ArmReport>,
    reachable_total: Interval,
    reachable_total_at_b4: Interval,
}

#[derive(Clone, Debug)]
enum ArmPath {
    Still { theta: [f64; 2], c: f64 },
    Moving(MovingPath),
}

#[derive(Clone, Debug)]
struct MovingPath {
    problem: ArmProblem,
    cubic: EndpointCubic,
}

/// One arm's references at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ArmSample {
    /// Relative joint angles for the robot: `q[1] = θ1 − base.theta_plan`, `q[2] = θ2 − θ1`.
    pub q_ref: [f64; 2],
    pub dq_ref: [f64; 2],
    pub ddq_ref: [f64; 2],
    /// Absolute link angles `[θ1, θ2]` and their rates.
    pub theta_ref: [f64; 2],
    pub dtheta_ref: [f64; 2],
    pub ddtheta_ref: [f64; 2],
    /// This arm's planned contribution to the base attitude, `θ0_arm(t) − θ0_arm(t_start)`,
    /// and its rates.
    pub share: f64,
    pub dshare: f64,
    pub ddshare: f64,
    /// The argument of `acos` in eq. (24)/(25), `(v − Δ1)/(2Δ3) = cos(θ2 − θ1)`, as the
    /// polynomial gives it (within [`C_TOLERANCE`](super::C_TOLERANCE) of [−1, 1]).
    pub c: f64,
}

/// The references of every arm at one instant.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Sample {
    /// `base.theta_start + Σ shares` and its rates.
    pub base_theta_plan: f64,
    pub base_omega_plan: f64,
    pub base_alpha_plan: f64,
    /// In the robot's arm order.
    pub arms: Vec<ArmSample>,
}

/// Plans the motion of `spec` for the robot `params`, or refuses it with a message that names
/// the arm, the violated condition and what would be feasible.
pub fn plan(params: &Robot, spec: &PlanSpec) -> Result<Plan, String> {
    Plan::new(params, spec)
}

/// The initialization log text: the plan's [`Plan::summary`] or the refusal.
pub fn feasibility_report(params: &Robot, spec: &PlanSpec) -> String {
    match plan(params, spec) {
        Ok(plan) => plan.summary(),
        Err(refusal) => format!("refused: {refusal}"),
    }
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

impl Plan {
    pub fn new(params: &Robot, spec: &PlanSpec) -> Result<Plan, String> {
        params.validate(&JointNames(params))?;
        check_spec(params, spec)?;
        let total = spec.base_theta_final - spec.base_theta_start;
        let reachable_final = |r: Interval| {
            format!(
                "base.theta_final in {}",
                fmt_interval((spec.base_theta_start + r.0, spec.base_theta_start + r.1))
            )
        };

        // Per arm: the model, its motion and its feasible sets.
        let mut deltas = Vec::with_capacity(spec.arms.len());
        let mut analyses: Vec<Option<Analysis>> = Vec::with_capacity(spec.arms.len());
        let mut errors = Vec::new();
        for (k, arm) in spec.arms.iter().enumerate() {
            let name = &params.arms[k].name;
            let d = Deltas::of_arm(params, k)?;
            deltas.push(d);
            match analyse_arm(name, d, arm) {
                Ok(a) => analyses.push(a),
                Err(e) => {
                    errors.push(e);
                    analyses.push(None);
                }
            }
        }
        if !errors.is_empty() {
            return Err(errors.join("\n"));
        }
        // What the arms reach when the planner chooses every b4.
        let free_b4_total = analyses.iter().flatten().fold((0.0, 0.0), |acc, a| {
            (acc.0 + a.share_range.0, acc.1 + a.share_range.1)
        });
        for (k, a) in analyses.iter().enumerate() {
            if let (Some(a), Some(b4)) = (a, spec.arms[k].b4)
                && let Err(least) = a.slice
            {
                errors.push(b4_refusal(
                    &params.arms[k].name,
                    a,
                    b4,
                    least,
                    spec.arms[k].share,
                    &reachable_final(free_b4_total),
                ));
            }
        }
        if !errors.is_empty() {
            return Err(errors.join("\n"));
        }

        // Shares: stationary arms 0, given shares as given, the others split the rest.
        let mut shares: Vec<Option<f64>> = spec.arms.iter().map(|a| a.share).collect();
        for (k, a) in analyses.iter().enumerate() {
            if a.is_none() {
                match shares[k] {
                    Some(s) if s != 0.0 => {
                        return Err(format!(
                            "{}: start = final configuration, the arm stays still and its share of \
                             the base rotation is 0, not {}",
                            params.arms[k].name,
                            fmt_angle(s)
                        ));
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

        // Reachable totals: at the arms' own b4 (given or paper), and with auto b4 free.
        let interval_of = |k: usize, b4_free: bool| -> Interval {
            match &analyses[k] {
                None => (0.0, 0.0),
                Some(a) if b4_free && spec.arms[k].b4.is_none() => a.share_range,
                Some(a) => a.slice.unwrap_or(a.share_range),
            }
        };
        let sum_intervals = |ks: &[usize], b4_free: bool| {
            ks.iter().fold((0.0, 0.0), |acc, &k| {
                let i = interval_of(k, b4_free);
                (acc.0 + i.0, acc.1 + i.1)
            })
        };
        let all: Vec<usize> = (0..spec.arms.len()).collect();
        let reachable_total = sum_intervals(&all, true);

        if free.is_empty() {
            if (remaining).abs() > 1e-9 * (1.0 + total.abs()) {
                return Err(format!(
                    "the given shares add up to {} but base.theta_final - base.theta_start = {}; \
                     reachable: {}",
                    fmt_angle(given_sum),
                    fmt_angle(total),
                    reachable_final(reachable_total)
                ));
            }
        } else {
            let mut split = None;
            for b4_free in [false, true] {
                let (lo, hi) = sum_intervals(&free, b4_free);
                // a target set to a reported end must not fail on the last bit
                let slack = 1e-12 * (1.0 + lo.abs().max(hi.abs()));
                if remaining >= lo - slack && remaining <= hi + slack {
                    split = Some(b4_free);
                    break;
                }
            }
            let Some(b4_free) = split else {
                let mut msg = format!(
                    "base.theta_final = {}: out of reach, the base rotation {} needed from the \
                     arms {} is outside the reachable {} (given shares: {}); reachable: {}",
                    fmt_angle(spec.base_theta_final),
                    fmt_angle(remaining),
                    free.iter()
                        .map(|&k| params.arms[k].name.as_str())
                        .collect::<Vec<_>>()
                        .join(" + "),
                    fmt_interval(sum_intervals(&free, true)),
                    fmt_angle(given_sum),
                    reachable_final(reachable_total)
                );
                for &k in &free {
                    let _ = write!(
                        msg,
                        "; {}: shares in {}",
                        params.arms[k].name,
                        fmt_interval(interval_of(k, true))
                    );
                    if let Some(b4) = spec.arms[k].b4 {
                        let _ = write!(msg, " at the given b4 = {b4}");
                    }
                }
                return Err(msg);
            };
            let (lo, hi) = sum_intervals(&free, b4_free);
            // the same relative position λ in every free arm's interval
            let lambda = if hi > lo {
                ((remaining - lo) / (hi - lo)).clamp(0.0, 1.0)
            } else {
                0.5
            };
            for &k in &free {
                let (a, b) = interval_of(k, b4_free);
                shares[k] = Some(a + lambda * (b - a));
            }
        }

        // b4 per arm, final checks, the paths.
        let mut paths = Vec::with_capacity(spec.arms.len());
        let mut reports = Vec::with_capacity(spec.arms.len());
        for (k, arm) in spec.arms.iter().enumerate() {
            let name = &params.arms[k].name;
            let share = shares[k].expect("every share is set");
            let Some(a) = &analyses[k] else {
                let c = (arm.theta_start[1] - arm.theta_start[0]).cos();
                paths.push(ArmPath::Still {
                    theta: arm.theta_start,
                    c,
                });
                reports.push(ArmReport {
                    name: name.clone(),
                    deltas: deltas[k],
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
                        errors.push(format!(
                            "{name}: share {}: constraint (23) -1 <= c <= 1 fails for every b4 (at \
                             best max|c| = {:.6}); feasible shares for {name}: {}; reachable: {}",
                            fmt_angle(share),
                            1.0 + least,
                            fmt_interval(a.share_range),
                            reachable_final(reachable_total)
                        ));
                        continue;
                    }
                },
            };
            if !p.is_feasible(b4, share) {
                errors.push(refusal_at(
                    name,
                    p,
                    a,
                    b4,
                    share,
                    &reachable_final(reachable_total),
                ));
                continue;
            }
            let b4_at_share = p.b4_interval(share).unwrap_or((b4, b4));
            let share_at_b4 = p.share_interval(b4).unwrap_or((share, share));
            let cubic = p.cubic(b4, share);
            reports.push(ArmReport {
                name: name.clone(),
                deltas: deltas[k],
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
            return Err(errors.join("\n"));
        }
        let reachable_total_at_b4 = reports.iter().fold((0.0, 0.0), |acc, r| {
            (
                acc.0 + r.share_interval_at_b4.0,
                acc.1 + r.share_interval_at_b4.1,
            )
        });
        Ok(Plan {
            t_start: spec.t_start,
            duration: spec.duration,
            base_theta_start: spec.base_theta_start,
            paths,
            reports,
            reachable_total,
            reachable_total_at_b4,
        })
    }

    pub fn t_start(&self) -> f64 {
        self.t_start
    }

    /// The motion duration `T`.
    pub fn duration(&self) -> f64 {
        self.duration
    }

    pub fn t_end(&self) -> f64 {
        self.t_start + self.duration
    }

    /// Per arm, in the robot's order.
    pub fn arms(&self) -> &[ArmReport] {
        &self.reports
    }

    /// The total base rotation the arms can reach: the sum of each arm's share interval at its
    /// given `b4`, or over all `b4` where `b4` is chosen by the planner.
    pub fn reachable_total(&self) -> Interval {
        self.reachable_total
    }

    /// The sum of each arm's share interval at the `b4` it uses.
    pub fn reachable_total_at_b4(&self) -> Interval {
        self.reachable_total_at_b4
    }

    /// A few lines for the initialization log: per arm the Δ's, `b4`, share, their feasible
    /// intervals and the range of `c`; the reachable final base attitudes.
    pub fn summary(&self) -> String {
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
        let (a, b) = self.reachable_total;
        let (c, d) = self.reachable_total_at_b4;
        let _ = write!(
            s,
            "reachable base.theta_final: {} ({} at the b4 used)",
            fmt_interval((t0 + a, t0 + b)),
            fmt_interval((t0 + c, t0 + d))
        );
        s
    }

    /// A [`Sample`] sized for this plan (the only allocation; reuse it with
    /// [`Plan::sample_into`]).
    pub fn new_sample(&self) -> Sample {
        Sample {
            arms: vec![ArmSample::default(); self.paths.len()],
            ..Sample::default()
        }
    }

    pub fn sample(&self, t: f64) -> Sample {
        let mut s = self.new_sample();
        self.sample_into(t, &mut s);
        s
    }

    /// The references at time `t`, without allocating when `out` came from
    /// [`Plan::new_sample`]. Before `t_start` and after `t_start + T` the end values hold with
    /// zero rates (a NaN `t` counts as before the start).
    ///
    /// Where the path touches `|c| = 1` inside the motion (allowed: (23) is `|c| ≤ 1`) the
    /// elbow reaches the stretched/folded singularity and, on the kept branch, turns back
    /// there: the elbow rate changes sign abruptly and the acceleration is impulsive, large
    /// near that instant. Exactly at `sqrt(1 − c²) = 0` the `acos` rate terms are set to 0
    /// (the mean of the one-sided limits) so the outputs stay finite.
    pub fn sample_into(&self, t: f64, out: &mut Sample) {
        out.arms.resize(self.paths.len(), ArmSample::default());
        let tau = (t - self.t_start) / self.duration;
        let tau = if tau.is_nan() {
            0.0
        } else {
            tau.clamp(0.0, 1.0)
        };
        let (p, dp, ddp) = quintic(tau);
        let xi_rate = dp / self.duration;
        let xi_acc = ddp / (self.duration * self.duration);
        let (mut total, mut total_rate, mut total_acc) = (0.0, 0.0, 0.0);
        for (path, s) in self.paths.iter().zip(out.arms.iter_mut()) {
            match path {
                ArmPath::Still { theta, c } => {
                    *s = ArmSample {
                        theta_ref: *theta,
                        c: *c,
                        ..ArmSample::default()
                    };
                }
                ArmPath::Moving(m) => m.sample(p, xi_rate, xi_acc, s),
            }
            total += s.share;
            total_rate += s.dshare;
            total_acc += s.ddshare;
        }
        out.base_theta_plan = self.base_theta_start + total;
        out.base_omega_plan = total_rate;
        out.base_alpha_plan = total_acc;
        for s in out.arms.iter_mut() {
            s.q_ref = [
                s.theta_ref[0] - out.base_theta_plan,
                s.theta_ref[1] - s.theta_ref[0],
            ];
            s.dq_ref = [
                s.dtheta_ref[0] - total_rate,
                s.dtheta_ref[1] - s.dtheta_ref[0],
            ];
            s.ddq_ref = [
                s.ddtheta_ref[0] - total_acc,
                s.ddtheta_ref[1] - s.ddtheta_ref[0],
            ];
        }
    }
}

impl MovingPath {
    /// Absolute angles, share and their rates at `ξ = xi` moving at `ξ' = xi_rate`,
    /// `ξ'' = xi_acc`: the inverse transform with the chain rule, no finite differences.
    fn sample(&self, xi: f64, xi_rate: f64, xi_acc: f64, s: &mut ArmSample) {
        let p = &self.problem;
        let d = &p.deltas;
        let sigma = p.branch.sigma();
        let (c, c_xi, c_xixi) = self.cubic.eval(xi);
        let c_rate = c_xi * xi_rate;
        let c_acc = c_xixi * xi_rate * xi_rate + c_xi * xi_acc;
        // |c| ≤ 1 + C_TOLERANCE was proven at initialization: this only absorbs rounding
        let c_in = c.clamp(-1.0, 1.0);
        let elbow = c_in.acos();
        let sin_elbow = sin_of_acos(c_in);
        let (elbow_rate, elbow_acc) = if sin_elbow > 0.0 {
            // c = cos(e): c' = −sin(e) e', c'' = −cos(e) e'² − sin(e) e''
            let rate = -c_rate / sin_elbow;
            (rate, -(c_acc + c_in * rate * rate) / sin_elbow)
        } else {
            (0.0, 0.0)
        };
        let w = p.w_start + p.h * xi;
        let (w_rate, w_acc) = (p.h * xi_rate, p.h * xi_acc);
        let theta2 = w + sigma * elbow + p.branch.winding();
        let theta2_rate = w_rate + sigma * elbow_rate;
        let theta2_acc = w_acc + sigma * elbow_acc;
        // u − u_start = −h ∫ v dξ, and θ0 = (u − Δ2 θ2 − σ Δ3 sqrt(1 − c²))/Δ0
        let du = -p.h * (d.d1 * xi + 2.0 * d.d3 * self.cubic.integral(xi));
        let share = (du
            - d.d2 * (p.h * xi + sigma * (elbow - p.acos_start))
            - sigma * d.d3 * (sin_elbow - p.sin_start))
            / d.d0;
        // rates from the momentum constraint (18), which the transform satisfies exactly
        let (d1, d2) = d.d1_d2(c_in);
        let share_rate = -(d1 * w_rate + d2 * theta2_rate) / d.d0;
        let share_acc =
            -(d1 * w_acc + d2 * theta2_acc + d.d3 * c_rate * (w_rate + theta2_rate)) / d.d0;
        s.theta_ref = [w, theta2];
        s.dtheta_ref = [w_rate, theta2_rate];
        s.ddtheta_ref = [w_acc, theta2_acc];
        s.share = share;
        s.dshare = share_rate;
        s.ddshare = share_acc;
        s.c = c;
    }
}

fn check_spec(params: &Robot, spec: &PlanSpec) -> Result<(), String> {
    fn finite(name: &str, v: f64) -> Result<(), String> {
        if v.is_finite() {
            Ok(())
        } else {
            Err(format!("{name} = {v}: must be finite"))
        }
    }
    if !(spec.duration.is_finite() && spec.duration > 0.0) {
        return Err(format!(
            "T = {}: the motion duration must be finite and > 0",
            spec.duration
        ));
    }
    finite("t_start", spec.t_start)?;
    finite("base.theta_start", spec.base_theta_start)?;
    finite("base.theta_final", spec.base_theta_final)?;
    if spec.arms.len() != params.arms.len() {
        return Err(format!(
            "the plan specifies {} arms but the robot has {}",
            spec.arms.len(),
            params.arms.len()
        ));
    }
    for (arm, robot_arm) in spec.arms.iter().zip(&params.arms) {
        let n = &robot_arm.name;
        for i in 0..2 {
            finite(&format!("{n}.theta_start[{}]", i + 1), arm.theta_start[i])?;
            finite(&format!("{n}.theta_final[{}]", i + 1), arm.theta_final[i])?;
        }
        if let Some(b4) = arm.b4 {
            finite(&format!("{n}.b4"), b4)?;
        }
        if let Some(share) = arm.share {
            finite(&format!("{n}.share"), share)?;
        }
    }
    Ok(())
}

/// The problem of one arm from its joint angles: `None` for an arm that stays still; refuses
/// elbow-only motion and singular or changing elbow branches.
pub(crate) fn arm_problem(
    name: &str,
    d: Deltas,
    start: [f64; 2],
    end: [f64; 2],
) -> Result<Option<ArmProblem>, String> {
    if start == end {
        return Ok(None);
    }
    if start[0] == end[0] {
        return Err(format!(
            "{name}: only the elbow moves (theta[1] stays at {}, theta[2] goes {} -> {}): w = \
             theta[1] is the path parameter of the planner, an elbow-only motion cannot be planned",
            fmt_angle(start[0]),
            fmt_angle(start[1]),
            fmt_angle(end[1])
        ));
    }
    let elbow = |t: [f64; 2]| fmt_angle(t[1] - t[0]);
    let Some(branch) = ElbowBranch::of(start[0], start[1]) else {
        return Err(format!(
            "{name}: the start elbow angle theta[2] - theta[1] = {} is singular (0: stretched, \
             ±180°: folded): the elbow branch of the inverse transform (24)/(25) is undefined",
            elbow(start)
        ));
    };
    if ElbowBranch::of(end[0], end[1]) != Some(branch) {
        return Err(format!(
            "{name}: elbow branch change: theta[2] - theta[1] goes {} -> {}; the inverse transform \
             keeps the branch sign(theta[2] - theta[1]) = {:+} of the start, so the final elbow angle \
             must have the same sign, not be 0 or ±180°, and not wind by a full turn",
            elbow(start),
            elbow(end),
            branch.sigma
        ));
    }
    Ok(Some(ArmProblem::new(d, branch, start, end)))
}

/// `None` for an arm that stays still; refuses what [`arm_problem`] refuses and arms for which
/// no `(b4, share)` (or no share at a given `b4`) is feasible.
fn analyse_arm(name: &str, d: Deltas, arm: &ArmSpec) -> Result<Option<Analysis>, String> {
    let Some(problem) = arm_problem(name, d, arm.theta_start, arm.theta_final)? else {
        return Ok(None);
    };
    let b4_range = problem.b4_range().map_err(|least| {
        format!(
            "{name}: constraint (23) -1 <= c <= 1 fails for every b4 and every share (at best \
             max|c| = {:.6} along the path): these start and final joint angles cannot be planned",
            1.0 + least
        )
    })?;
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
    name: &str,
    a: &Analysis,
    b4: f64,
    least: f64,
    share: Option<f64>,
    reachable: &str,
) -> String {
    let p = &a.problem;
    let mut msg = format!(
        "{name}: b4 = {b4}: constraint (23) -1 <= c <= 1 fails for every share of the base \
         rotation (at best max|c| = {:.6} along the path); feasible b4 for {name}: {} (paper's \
         rule: {:.6})",
        1.0 + least,
        fmt_plain(a.b4_range),
        p.paper_b4(a.b4_range).0
    );
    if let Some(share) = share {
        let _ = write!(msg, "; at the given share {}: ", fmt_angle(share));
        match p.b4_interval(share) {
            Ok(i) => {
                let _ = write!(msg, "b4 in {}", fmt_plain(i));
            }
            Err(_) => {
                let _ = write!(msg, "no b4 is feasible");
            }
        }
    }
    let _ = write!(
        msg,
        "; with b4 free {name} reaches shares {}; with every b4 free, reachable: {reachable}",
        fmt_interval(a.share_range)
    );
    msg
}

/// The refusal of a `(b4, share)` pair that violates (23) for an arm with a feasible set.
fn refusal_at(
    name: &str,
    p: &ArmProblem,
    a: &Analysis,
    b4: f64,
    share: f64,
    reachable: &str,
) -> String {
    let (lo, hi) = p.c_range(b4, share);
    let mut msg = format!(
        "{name}: b4 = {b4}, share {}: constraint (23) -1 <= c <= 1 violated, c ranges over \
         [{lo:.9}, {hi:.9}] along the path",
        fmt_angle(share)
    );
    match p.b4_interval(share) {
        Ok(i) => {
            let _ = write!(msg, "; at this share feasible b4: {}", fmt_plain(i));
        }
        Err(_) => {
            let _ = write!(msg, "; no b4 is feasible at this share");
        }
    }
    if let Ok(i) = p.share_interval(b4) {
        let _ = write!(msg, "; at this b4 feasible shares: {}", fmt_interval(i));
    }
    let _ = write!(
        msg,
        "; feasible b4 for some share: {}; shares with some b4: {}; reachable: {reachable}",
        fmt_plain(a.b4_range),
        fmt_interval(a.share_range)
    );
    msg
}

fn fmt_angle(x: f64) -> String {
    format!("{x:.9} rad ({:.4}°)", x.to_degrees())
}

fn fmt_interval((a, b): Interval) -> String {
    format!("[{}, {}]", fmt_angle(a), fmt_angle(b))
}

fn fmt_plain((a, b): Interval) -> String {
    format!("[{a:.6}, {b:.6}]")
}
