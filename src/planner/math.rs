//! The per-arm mathematics of the planner: the inertial constants of eq. (17), the forward and
//! inverse transforms (20)/(21) and (24)/(25), the elbow branch, the rest-to-rest quintic and the
//! small exact 1-D tools (cubic extremes, convex minimization, bisection) the feasibility
//! analysis is built from.

use std::f64::consts::PI;

use super::refusal::{Arm, ArmRefusal, Refusal};
use crate::robot::Robot;

/// The inertial constants Δ0..Δ3 of eq. (17) for one two-link planar arm.
///
/// The planner's model of an arm is the base with that arm alone, the shoulder at the base CM
/// (it ignores the mount offset `s0` and the other arm, as the paper does). Its angular momentum
/// about the system CM is `Δ0 θ0' + D1 θ1' + D2 θ2'` with `D1 = Δ1 + Δ3 cos(θ1 - θ2)`,
/// `D2 = Δ2 + Δ3 cos(θ1 - θ2)` (eq. 16), θ's absolute, and (pairwise-mass form of the
/// barycentric momentum, `r1 = a1 - l1` the link-1 CM to elbow distance)
///
/// ```text
/// Δ0 = I0                               (base inertia about z)
/// Δ1 = I1 + (m0 m1 l1² + m0 m2 a1² + m1 m2 r1²) / mT
/// Δ2 = I2 + m2 (m0 + m1) l2² / mT
/// Δ3 = (m0 m2 a1 l2 + m1 m2 r1 l2) / mT
/// ```
///
/// As in the paper (and docs/design.md §4), `mT` is the total mass of the whole robot
/// ([`Robot::total_mass`], both arms) and `m0` the base mass alone. For the isolated
/// base + one arm system the exact pairwise formula would use `m0 + m1 + m2` instead; the
/// difference is part of the planner's model error, like the ignored `s0`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Deltas {
    pub d0: f64,
    pub d1: f64,
    pub d2: f64,
    pub d3: f64,
}

impl Deltas {
    /// The Δ's of arm `arm` of `params`. Refuses arms the planar planner cannot model: not
    /// exactly two joints, a joint axis other than +z, or `l[2] = 0` (then Δ3 = 0 and the elbow
    /// drops out of the momentum, eq. (23) is undefined). Does not run
    /// [`Robot::validate`]; [`super::plan`] does.
    pub fn of_arm(robot: &Robot, arm: usize) -> Result<Self, Refusal> {
        let spec = robot.arms.get(arm).ok_or_else(|| {
            Refusal::Model(format!(
                "arm index {arm}: the robot has {} arms",
                robot.arms.len()
            ))
        })?;
        if let Some(why) = spec.paper_planner_unsuitability() {
            return Err(Refusal::Model(why));
        }
        let (link1, link2) = (&spec.joints[0].link, &spec.joints[1].link);
        let m0 = robot.base.mass;
        let mt = robot.total_mass();
        let (m1, m2) = (link1.mass, link2.mass);
        // the paper's link geometry: the elbow and the CMs on the links' x axes
        let (a1, l1, l2) = (spec.joints[1].origin.xyz[0], link1.cm[0], link2.cm[0]);
        let r1 = a1 - l1;
        let deltas = Deltas {
            d0: robot.base.inertia.zz,
            d1: link1.inertia.zz + (m0 * m1 * l1 * l1 + m0 * m2 * a1 * a1 + m1 * m2 * r1 * r1) / mt,
            d2: link2.inertia.zz + m2 * (m0 + m1) * l2 * l2 / mt,
            d3: (m0 * m2 * a1 * l2 + m1 * m2 * r1 * l2) / mt,
        };
        let all = [deltas.d0, deltas.d1, deltas.d2, deltas.d3];
        if !all.iter().all(|d| d.is_finite() && *d > 0.0) {
            return Err(Refusal::Arms(vec![Arm {
                arm,
                refusal: ArmRefusal::Deltas(all),
            }]));
        }
        Ok(deltas)
    }

    /// `(D1, D2)` of eq. (16) at `c = cos(θ1 - θ2)`.
    pub fn d1_d2(&self, c: f64) -> (f64, f64) {
        (self.d1 + self.d3 * c, self.d2 + self.d3 * c)
    }
}

/// Forward transform (20)/(21): `(θ0, θ1, θ2) → (u, v, w)` with
/// `u = Δ0 θ0 + Δ2 θ2 − Δ3 sin(θ1 − θ2)`, `v = Δ1 + 2 Δ3 cos(θ1 − θ2)`, `w = θ1`.
/// Along any path `du + v dw = Δ0 dθ0 + D1 dθ1 + D2 dθ2`, so the momentum constraint (18)
/// becomes `du + v dw = 0`.
pub fn forward(d: &Deltas, theta0: f64, theta1: f64, theta2: f64) -> [f64; 3] {
    let e = theta1 - theta2;
    [
        d.d0 * theta0 + d.d2 * theta2 - d.d3 * e.sin(),
        d.d1 + 2.0 * d.d3 * e.cos(),
        theta1,
    ]
}

/// Which of the two inverse transforms a configuration lies on: the elbow angle
/// `θ2 − θ1 = σ acos(c) + 2π turns` with `σ = ±1`.
///
/// Eq. (24)/(25) as printed take σ = +1; the paper's balance arm has θ2 − θ1 = −30°, σ = −1.
/// An elbow angle ≡ 0 (stretched) or ≡ 180° (folded) has no sign: no branch.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ElbowBranch {
    pub sigma: i8,
    pub turns: i32,
}

impl ElbowBranch {
    /// The branch of absolute link angles `(θ1, θ2)`; `None` at the singular elbow angles
    /// 0 and ±180° (mod 360°).
    pub fn of(theta1: f64, theta2: f64) -> Option<Self> {
        let e = theta2 - theta1;
        if !e.is_finite() {
            return None;
        }
        // turns so that e - 2π turns lies in (-π, π]
        let turns = ((e - PI) / (2.0 * PI)).ceil();
        let reduced = e - 2.0 * PI * turns;
        if reduced == 0.0 || reduced.abs() >= PI {
            return None;
        }
        Some(ElbowBranch {
            sigma: if reduced > 0.0 { 1 } else { -1 },
            turns: turns as i32,
        })
    }

    pub fn sigma(&self) -> f64 {
        f64::from(self.sigma)
    }

    /// `2π turns`, the offset added to `σ acos(c)`.
    pub fn winding(&self) -> f64 {
        2.0 * PI * f64::from(self.turns)
    }
}

/// Inverse transform (24)/(25) on `branch`: `c = (v − Δ1)/(2Δ3)`, `θ1 = w`,
/// `θ2 = w + σ acos(c) + 2π turns`, `θ0 = (u − Δ2 θ2 − σ Δ3 sqrt(1 − c²))/Δ0`
/// (from `−sin(θ1 − θ2) = σ sqrt(1 − c²)`; eq. (24) as printed writes `Δ2 w + Δ2 acos`, the
/// same for σ = +1). Refuses `|c| > 1` instead of clipping.
pub fn inverse(
    d: &Deltas,
    branch: ElbowBranch,
    u: f64,
    v: f64,
    w: f64,
) -> Result<[f64; 3], String> {
    let c = (v - d.d1) / (2.0 * d.d3);
    if c.is_nan() || c.abs() > 1.0 {
        return Err(format!(
            "c = (v - Δ1)/(2 Δ3) = {c}: outside [-1, 1], no configuration has this v (eq. 23)"
        ));
    }
    let sigma = branch.sigma();
    let theta2 = w + sigma * c.acos() + branch.winding();
    let theta0 = (u - d.d2 * theta2 - sigma * d.d3 * sin_of_acos(c)) / d.d0;
    Ok([theta0, w, theta2])
}

/// `sqrt(1 − c²) = sin(acos c)` for `|c| ≤ 1`, accurate near `c = ±1`.
pub(crate) fn sin_of_acos(c: f64) -> f64 {
    ((1.0 - c) * (1.0 + c)).max(0.0).sqrt()
}

/// The rest-to-rest quintic `p(τ) = 10τ³ − 15τ⁴ + 6τ⁵` and its first two derivatives in τ:
/// `p(0) = 0`, `p(1) = 1`, `p' = p'' = 0` at both ends (exactly, in floating point too).
pub(crate) fn quintic(tau: f64) -> (f64, f64, f64) {
    let one_minus = 1.0 - tau;
    (
        tau * tau * tau * (10.0 + tau * (-15.0 + 6.0 * tau)),
        30.0 * tau * tau * one_minus * one_minus,
        60.0 * tau * one_minus * (1.0 - 2.0 * tau),
    )
}

/// The cubic `c(ξ) = c0 + dc ξ + ξ (1 − ξ)(α + β ξ)` on `ξ ∈ [0, 1]`: the planner's `c` along
/// one arm's path (`ξ` the normalized `w`). This basis gives `c(0) = c0`, `c(1) = c0 + dc`
/// whatever `α, β`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct EndpointCubic {
    pub c0: f64,
    pub dc: f64,
    pub alpha: f64,
    pub beta: f64,
}

impl EndpointCubic {
    /// `(c, dc/dξ, d²c/dξ²)` at `xi`.
    pub fn eval(&self, xi: f64) -> (f64, f64, f64) {
        let r = xi * (1.0 - xi);
        let m = self.alpha + self.beta * xi;
        let r1 = 1.0 - 2.0 * xi;
        (
            self.c0 + self.dc * xi + r * m,
            self.dc + r1 * m + r * self.beta,
            -2.0 * m + 2.0 * r1 * self.beta,
        )
    }

    /// `∫₀^ξ c`, used for `u − u_start = −h ∫ v dξ`.
    pub fn integral(&self, xi: f64) -> f64 {
        let (a, b) = (self.alpha, self.beta);
        // ξ(1−ξ)(α+βξ) = αξ + (β−α)ξ² − βξ³
        xi * (self.c0 + xi * (0.5 * (self.dc + a) + xi * ((b - a) / 3.0 - 0.25 * b * xi)))
    }

    /// `(min, max)` of `c` over `[0, 1]`, exactly: the endpoints and the real roots of the
    /// quadratic `c'(ξ)` inside the interval.
    pub fn range(&self) -> (f64, f64) {
        let (start, end) = (self.c0, self.c0 + self.dc);
        let (mut lo, mut hi) = (start.min(end), start.max(end));
        // c' = (dc + α) + 2(β − α) ξ − 3β ξ²
        let roots = quadratic_roots(
            -3.0 * self.beta,
            2.0 * (self.beta - self.alpha),
            self.dc + self.alpha,
        );
        for xi in roots.into_iter().flatten() {
            if xi > 0.0 && xi < 1.0 {
                let c = self.eval(xi).0;
                lo = lo.min(c);
                hi = hi.max(c);
            }
        }
        (lo, hi)
    }
}

/// Real roots of `a x² + b x + c = 0` (the degenerate linear case included), computed
/// without cancellation.
pub(crate) fn quadratic_roots(a: f64, b: f64, c: f64) -> [Option<f64>; 2] {
    if a == 0.0 {
        return if b == 0.0 {
            [None, None]
        } else {
            [Some(-c / b), None]
        };
    }
    let disc = b * b - 4.0 * a * c;
    if disc < 0.0 {
        return [None, None];
    }
    let q = -0.5 * (b + b.signum() * disc.sqrt());
    if q == 0.0 {
        // b = 0 and c = 0: a double root at 0
        return [Some(0.0), None];
    }
    [Some(q / a), Some(c / q)]
}
