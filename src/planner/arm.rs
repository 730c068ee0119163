//! One moving arm's planning problem and its exact feasibility analysis.
//!
//! With `ξ = (w − w_start)/h ∈ [0, 1]` (`h = w_final − w_start`), the quartic
//! `u = g(w)` and `v = −g'(w)` give `c = (v − Δ1)/(2Δ3)` as a cubic in ξ that matches the
//! start and final elbow angles at the ends. Written as
//! `c(ξ) = c_s + (c_f − c_s) ξ + ξ(1 − ξ)(α + β ξ)` (see [`EndpointCubic`]), the two free
//! coefficients are affine in `(b4, share)`:
//!
//! ```text
//! β = 2 h³ b4 / Δ3
//! α = −3 (Δu/h + Δ1)/Δ3 − 3 (c_s + c_f) − h³ b4 / Δ3,   Δu = Δ0 share + Δu_joints
//! ```
//!
//! (`Δu = u_final − u_start`; `b4` is the `w⁴` coefficient of `g`, unchanged by the shift
//! to ξ). So for every ξ the constraint (23) `|c(ξ)| ≤ 1` is a strip in the `(b4, share)`
//! plane and the feasible set is their intersection: convex and compact. The share interval
//! at a fixed `b4`, the `b4` interval at a fixed share, and both projections are therefore
//! intervals, found by convex minimization of the exact path violation
//! `max_ξ |c(ξ)| − 1` (closed-form cubic extremes) and bisection to floating-point resolution.
//! The length of the share interval is concave in `b4`, so the paper's rule for `b4` (the
//! widest range of final base attitudes) is a 1-D concave maximization.

use super::math::{Deltas, ElbowBranch, EndpointCubic, sin_of_acos};
use super::numerics::{bisect_boundary, feasible_interval, golden_min};
use super::refusal::MotionRefusal;

/// Rounding allowance on constraint (23): a plan is accepted when `max |c| ≤ 1 + C_TOLERANCE`
/// along its whole path (computed exactly from the cubic), and the sampled `acos` argument is
/// then limited to `[−1, 1]`. That limit never moves `c` by more than this rounding allowance:
/// it is not a clipped infeasible `acos`.
pub const C_TOLERANCE: f64 = 1e-12;

/// A closed interval `(lo, hi)`.
pub type Interval = (f64, f64);

/// The planning problem of one arm whose shoulder angle moves: everything its start and final
/// joint angles fix. What remains free is `(b4, share)`.
#[derive(Clone, Debug, PartialEq)]
pub struct ArmProblem {
    pub deltas: Deltas,
    pub branch: ElbowBranch,
    pub(crate) w_start: f64,
    pub(crate) h: f64,
    pub(crate) c_start: f64,
    pub(crate) c_final: f64,
    /// `acos(c_start)` and `sqrt(1 − c_start²)`, computed as the path sampling does so the
    /// share is exactly 0 at the start.
    pub(crate) acos_start: f64,
    pub(crate) sin_start: f64,
    /// `u_final − u_start − Δ0 share`: the joints' part of Δu.
    pub(crate) du_joints: f64,
}

impl ArmProblem {
    /// The problem of an arm going from absolute link angles `theta_start` to `theta_final`
    /// (`[θ1, θ2]`). Requires `θ1` to change and the elbow branch to be kept; the caller
    /// ([`super::plan`]) words the refusals.
    pub(crate) fn new(
        deltas: Deltas,
        branch: ElbowBranch,
        theta_start: [f64; 2],
        theta_final: [f64; 2],
    ) -> Self {
        let c_start = (theta_start[1] - theta_start[0]).cos();
        let c_final = (theta_final[1] - theta_final[0]).cos();
        let h = theta_final[0] - theta_start[0];
        let sigma = branch.sigma();
        let (acos_start, acos_final) = (c_start.acos(), c_final.acos());
        let (sin_start, sin_final) = (sin_of_acos(c_start), sin_of_acos(c_final));
        // u = Δ0 θ0 + Δ2 θ2 + σ Δ3 sin(acos c), θ2 = w + σ acos c + 2π turns
        let du_joints = deltas.d2 * (h + sigma * (acos_final - acos_start))
            + sigma * deltas.d3 * (sin_final - sin_start);
        ArmProblem {
            deltas,
            branch,
            w_start: theta_start[0],
            h,
            c_start,
            c_final,
            acos_start,
            sin_start,
            du_joints,
        }
    }

    /// The path's `c(ξ)` for `(b4, share)`.
    pub(crate) fn cubic(&self, b4: f64, share: f64) -> EndpointCubic {
        let d = &self.deltas;
        let h3 = self.h * self.h * self.h;
        let du = d.d0 * share + self.du_joints;
        EndpointCubic {
            c0: self.c_start,
            dc: self.c_final - self.c_start,
            alpha: -3.0 * (du / self.h + d.d1) / d.d3
                - 3.0 * (self.c_start + self.c_final)
                - h3 * b4 / d.d3,
            beta: 2.0 * h3 * b4 / d.d3,
        }
    }

    /// `(min, max)` of `c` along the whole path for `(b4, share)`, exactly.
    pub fn c_range(&self, b4: f64, share: f64) -> Interval {
        self.cubic(b4, share).range()
    }

    /// `max |c| − 1` along the path: ≤ 0 exactly when constraint (23) holds everywhere.
    pub fn violation(&self, b4: f64, share: f64) -> f64 {
        let (lo, hi) = self.c_range(b4, share);
        (hi - 1.0).max(-1.0 - lo)
    }

    pub fn is_feasible(&self, b4: f64, share: f64) -> bool {
        self.violation(b4, share) <= C_TOLERANCE
    }

    /// Shares outside this interval violate (23) for every `b4` (at ξ = ½ the `b4` term
    /// vanishes and `|c(½)| ≤ 1` bounds the share); widened so its ends are strictly
    /// infeasible.
    fn share_bracket(&self) -> Interval {
        let d = &self.deltas;
        let (cs, cf) = (self.c_start, self.c_final);
        // c(½) = cs + (cf − cs)/2 + (α + β/2)/4 and α + β/2 does not depend on b4
        let share_at = |c_half: f64| {
            let alpha_half = 4.0 * (c_half - 0.5 * (cs + cf));
            let du = self.h * (-d.d3 * (alpha_half + 3.0 * (cs + cf)) / 3.0 - d.d1);
            (du - self.du_joints) / d.d0
        };
        widen(share_at(-1.0), share_at(1.0))
    }

    /// `b4` outside this interval violates (23) for every share (`c(¾) − c(¼)` does not
    /// depend on the share and must lie in [−2, 2]); widened to strictly infeasible ends.
    fn b4_bracket(&self) -> Interval {
        let dc = self.c_final - self.c_start;
        let h3 = self.h * self.h * self.h;
        // c(¾) − c(¼) = dc/2 + 3β/32
        let b4_at = |diff: f64| (diff - 0.5 * dc) * 32.0 / 3.0 * self.deltas.d3 / (2.0 * h3);
        widen(b4_at(-2.0), b4_at(2.0))
    }

    /// Feasible shares at a fixed `b4`; `Err` with the least violation `max|c| − 1` there.
    pub fn share_interval(&self, b4: f64) -> Result<Interval, f64> {
        let (lo, hi) = self.share_bracket();
        feasible_interval(|s| self.violation(b4, s), lo, hi, C_TOLERANCE).map_err(|(_, v)| v)
    }

    /// Feasible `b4` at a fixed share; `Err` with the least violation there.
    pub fn b4_interval(&self, share: f64) -> Result<Interval, f64> {
        let (lo, hi) = self.b4_bracket();
        feasible_interval(|b| self.violation(b, share), lo, hi, C_TOLERANCE).map_err(|(_, v)| v)
    }

    /// The least violation over all shares at this `b4` (convex in `b4`).
    fn least_violation_at_b4(&self, b4: f64) -> f64 {
        let (lo, hi) = self.share_bracket();
        golden_min(|s| self.violation(b4, s), lo, hi).1
    }

    /// The least violation over all `b4` at this share (convex in the share).
    fn least_violation_at_share(&self, share: f64) -> f64 {
        let (lo, hi) = self.b4_bracket();
        golden_min(|b| self.violation(b, share), lo, hi).1
    }

    /// Every `b4` that is feasible with some share; `Err` with the least violation over all
    /// `(b4, share)` when none is.
    pub fn b4_range(&self) -> Result<Interval, f64> {
        let (lo, hi) = self.b4_bracket();
        feasible_interval(|b| self.least_violation_at_b4(b), lo, hi, C_TOLERANCE)
            .map_err(|(_, v)| v)
    }

    /// Every share that is feasible with some `b4`.
    pub fn share_range(&self) -> Result<Interval, f64> {
        let (lo, hi) = self.share_bracket();
        feasible_interval(|s| self.least_violation_at_share(s), lo, hi, C_TOLERANCE)
            .map_err(|(_, v)| v)
    }

    /// The paper's rule: the `b4` in `b4_range` with the widest share interval (the widest
    /// range of allowable final base attitudes), and that interval. The width is concave in
    /// `b4`; where it is flat at its maximum, the middle of the flat stretch is taken so the
    /// choice is unique.
    pub fn paper_b4(&self, b4_range: Interval) -> (f64, Interval) {
        let width = |b: f64| self.share_interval(b).map_or(0.0, |(lo, hi)| hi - lo);
        let (b_best, neg_width) = golden_min(|b| -width(b), b4_range.0, b4_range.1);
        let widest = -neg_width;
        // the flat top, to rounding of the interval ends
        let flat = |b: f64| width(b) >= widest * (1.0 - 1e-12);
        let lo = bisect_boundary(flat, b_best, b4_range.0);
        let hi = bisect_boundary(flat, b_best, b4_range.1);
        let b4 = 0.5 * (lo + hi);
        let interval = self
            .share_interval(b4)
            .or_else(|_| self.share_interval(b_best))
            .expect("the widest share interval is not empty");
        (b4, interval)
    }

    /// `b4` with the largest margin at a given share: the middle of the feasible `b4`
    /// interval there.
    pub fn centred_b4(&self, share: f64) -> Result<f64, f64> {
        self.b4_interval(share).map(|(lo, hi)| 0.5 * (lo + hi))
    }
}

fn widen(a: f64, b: f64) -> Interval {
    let (lo, hi) = (a.min(b), a.max(b));
    let pad = 0.1 * (hi - lo) + 1e-9 * (1.0 + lo.abs().max(hi.abs()));
    (lo - pad, hi + pad)
}

/// The problem of one arm from its joint angles: `None` for an arm that stays still; refuses
/// elbow-only motion and singular or changing elbow branches.
pub(crate) fn arm_problem(
    d: Deltas,
    start: [f64; 2],
    end: [f64; 2],
) -> Result<Option<ArmProblem>, MotionRefusal> {
    if start == end {
        return Ok(None);
    }
    if start[0] == end[0] {
        return Err(MotionRefusal::ElbowOnly {
            theta1: start[0],
            theta2: [start[1], end[1]],
        });
    }
    let elbow = [start[1] - start[0], end[1] - end[0]];
    let Some(branch) = ElbowBranch::of(start[0], start[1]) else {
        return Err(MotionRefusal::SingularStartElbow(elbow[0]));
    };
    if ElbowBranch::of(end[0], end[1]) != Some(branch) {
        return Err(MotionRefusal::BranchChange {
            elbow,
            sigma: branch.sigma,
        });
    }
    Ok(Some(ArmProblem::new(d, branch, start, end)))
}

#[cfg(test)]
mod tests;
