//! Sampling a paper plan: the references at any instant, closed form and allocation-free.

use super::exact::ArmGeometry;
use super::math::{quintic, sin_of_acos};
use super::numerics::faa_di_bruno;
use super::plan::{ArmPath, MovingPath, Plan};

/// One arm's references at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ArmSample {
    /// Relative joint angles for the robot: `q[1] = θ1 − base.theta_plan − ψ1`,
    /// `q[2] = θ2 − θ1 − ψ2` (`ψ` the joint origins' yaws; 0 for the paper's robot).
    pub q_ref: [f64; 2],
    pub dq_ref: [f64; 2],
    pub ddq_ref: [f64; 2],
    pub dddq_ref: [f64; 2],
    pub ddddq_ref: [f64; 2],
    /// Absolute link angles `[θ1, θ2]` and their first four rates.
    pub theta_ref: [f64; 2],
    pub dtheta_ref: [f64; 2],
    pub ddtheta_ref: [f64; 2],
    pub dddtheta_ref: [f64; 2],
    pub ddddtheta_ref: [f64; 2],
    /// This arm's contribution to the base attitude since the start, and its rates: in
    /// planning model 1 its share in the paper's model of it alone, in model 2 its part of the
    /// exact rotation (the base rate its joint rates cause through the coupled momentum map).
    pub share: f64,
    pub dshare: f64,
    pub ddshare: f64,
    pub dddshare: f64,
    pub ddddshare: f64,
    /// The argument of `acos` in eq. (24)/(25), `(v − Δ1)/(2Δ3) = cos(θ2 − θ1)`, as the
    /// polynomial gives it (within [`C_TOLERANCE`](super::C_TOLERANCE) of [−1, 1]).
    pub c: f64,
}

/// The references of every arm at one instant.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Sample {
    /// The planned base attitude and its first four rates.
    pub base_theta_plan: f64,
    pub base_omega_plan: f64,
    pub base_alpha_plan: f64,
    pub base_jerk_plan: f64,
    pub base_snap_plan: f64,
    /// In the robot's arm order.
    pub arms: Vec<ArmSample>,
}

impl Plan {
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
    /// zero rates (a NaN `t` counts as before the start). Jerk and snap, which jump at both
    /// ends, are the right-hand limits: at `t_start` the motion's, at `t_start + T` zero.
    ///
    /// Where the path touches `|c| = 1` inside the motion (allowed: (23) is `|c| ≤ 1`) the
    /// elbow reaches the stretched/folded singularity and, on the kept branch, turns back
    /// there: the elbow rate changes sign abruptly and the acceleration is impulsive, large
    /// near that instant. Exactly at `sqrt(1 − c²) = 0` the `acos` rate terms are set to 0
    /// (the mean of the one-sided limits) so the outputs stay finite.
    pub fn sample_into(&self, t: f64, out: &mut Sample) {
        out.arms.resize(self.paths.len(), ArmSample::default());
        let tau = (t - self.t_start) / self.duration;
        // jerk and snap jump at both ends: give the right-hand limits, what the step from `t` sees
        let moving = (0.0..1.0).contains(&tau);
        let tau = if tau.is_nan() {
            0.0
        } else {
            tau.clamp(0.0, 1.0)
        };
        let (p, dp, ddp) = quintic(tau);
        let xi_rate = dp / self.duration;
        let xi_acc = ddp / (self.duration * self.duration);
        // p''' = 60 (1 − 6τ + 6τ²) and p'''' = 360 (2τ − 1) during the motion, 0 outside it
        let (xi_jerk, xi_snap) = if moving {
            let t3 = self.duration * self.duration * self.duration;
            (
                60.0 * (1.0 + tau * (-6.0 + 6.0 * tau)) / t3,
                360.0 * (2.0 * tau - 1.0) / (t3 * self.duration),
            )
        } else {
            (0.0, 0.0)
        };
        let xi_dot = [xi_rate, xi_acc, xi_jerk, xi_snap];
        let mut total = [0.0; 5];
        for (a, (path, s)) in self.paths.iter().zip(out.arms.iter_mut()).enumerate() {
            match path {
                ArmPath::Still { theta, c } => {
                    *s = ArmSample {
                        theta_ref: *theta,
                        c: *c,
                        ..ArmSample::default()
                    };
                }
                ArmPath::Moving(m) => m.sample(p, xi_dot, s),
            }
            if let Some(exact) = &self.exact {
                [s.share, s.dshare, s.ddshare, s.dddshare, s.ddddshare] =
                    faa_di_bruno(exact.share(a, p), xi_dot);
            }
            let shares = [s.share, s.dshare, s.ddshare, s.dddshare, s.ddddshare];
            for (sum, share) in total.iter_mut().zip(shares) {
                *sum += share;
            }
        }
        let base = match &self.exact {
            None => {
                total[0] += self.base_theta_start;
                total
            }
            Some(exact) => faa_di_bruno(exact.base(p), xi_dot),
        };
        [
            out.base_theta_plan,
            out.base_omega_plan,
            out.base_alpha_plan,
            out.base_jerk_plan,
            out.base_snap_plan,
        ] = base;
        for (s, [psi1, psi2]) in out.arms.iter_mut().zip(&self.yaw) {
            s.q_ref = [
                s.theta_ref[0] - out.base_theta_plan - psi1,
                s.theta_ref[1] - s.theta_ref[0] - psi2,
            ];
            s.dq_ref = [
                s.dtheta_ref[0] - out.base_omega_plan,
                s.dtheta_ref[1] - s.dtheta_ref[0],
            ];
            s.ddq_ref = [
                s.ddtheta_ref[0] - out.base_alpha_plan,
                s.ddtheta_ref[1] - s.ddtheta_ref[0],
            ];
            s.dddq_ref = [
                s.dddtheta_ref[0] - out.base_jerk_plan,
                s.dddtheta_ref[1] - s.dddtheta_ref[0],
            ];
            s.ddddq_ref = [
                s.ddddtheta_ref[0] - out.base_snap_plan,
                s.ddddtheta_ref[1] - s.ddddtheta_ref[0],
            ];
        }
    }
}

impl ArmGeometry for ArmPath {
    fn geometry(&self, xi: f64) -> ([f64; 2], [f64; 2]) {
        match self {
            ArmPath::Still { theta, .. } => (*theta, [0.0; 2]),
            ArmPath::Moving(m) => {
                let mut s = ArmSample::default();
                m.sample(xi, [1.0, 0.0, 0.0, 0.0], &mut s);
                (s.theta_ref, s.dtheta_ref)
            }
        }
    }
}

impl MovingPath {
    /// Absolute angles, share and their rates at `ξ = xi` moving with `[ξ', ξ'', ξ''', ξ'''']`:
    /// the inverse transform with the chain rule, no finite differences.
    fn sample(&self, xi: f64, [v, a, j, snap]: [f64; 4], s: &mut ArmSample) {
        let p = &self.problem;
        let d = &p.deltas;
        let sigma = p.branch.sigma();
        // c is a cubic in ξ: c''' = −6β, c'''' = 0
        let (c, c1, c2) = self.cubic.eval(xi);
        let c3 = -6.0 * self.cubic.beta;
        let c_dot = [
            c1 * v,
            c2 * v * v + c1 * a,
            c3 * v * v * v + 3.0 * c2 * v * a + c1 * j,
            6.0 * c3 * v * v * a + c2 * (3.0 * a * a + 4.0 * v * j) + c1 * snap,
        ];
        // |c| ≤ 1 + C_TOLERANCE was proven at initialization: this only absorbs rounding
        let c_in = c.clamp(-1.0, 1.0);
        let elbow = c_in.acos();
        let sin_elbow = sin_of_acos(c_in);
        let e_dot = if sin_elbow > 0.0 {
            elbow_rates(c_in, sin_elbow, c_dot)
        } else {
            [0.0; 4]
        };
        let w = p.w_start + p.h * xi;
        let w_dot = [p.h * v, p.h * a, p.h * j, p.h * snap];
        let theta2 = w + sigma * elbow + p.branch.winding();
        let theta2_dot: [f64; 4] = std::array::from_fn(|k| w_dot[k] + sigma * e_dot[k]);
        // u − u_start = −h ∫ v dξ, and θ0 = (u − Δ2 θ2 − σ Δ3 sqrt(1 − c²))/Δ0
        let du = -p.h * (d.d1 * xi + 2.0 * d.d3 * self.cubic.integral(xi));
        let share = (du
            - d.d2 * (p.h * xi + sigma * (elbow - p.acos_start))
            - sigma * d.d3 * (sin_elbow - p.sin_start))
            / d.d0;
        // rates from the momentum constraint (18), which the transform satisfies exactly:
        // Δ0 θ0' = −(D1 w' + D2 θ2'), D1 and D2 affine in c with slope Δ3; g = w' + θ2'
        let (d1, d2) = d.d1_d2(c_in);
        let g: [f64; 4] = std::array::from_fn(|k| w_dot[k] + theta2_dot[k]);
        let coupling = [
            0.0,
            d.d3 * c_dot[0] * g[0],
            d.d3 * (2.0 * c_dot[0] * g[1] + c_dot[1] * g[0]),
            d.d3 * (3.0 * c_dot[0] * g[2] + 3.0 * c_dot[1] * g[1] + c_dot[2] * g[0]),
        ];
        let share_dot: [f64; 4] =
            std::array::from_fn(|k| -(d1 * w_dot[k] + d2 * theta2_dot[k] + coupling[k]) / d.d0);
        s.theta_ref = [w, theta2];
        [s.dtheta_ref, s.ddtheta_ref, s.dddtheta_ref, s.ddddtheta_ref] =
            std::array::from_fn(|k| [w_dot[k], theta2_dot[k]]);
        s.share = share;
        [s.dshare, s.ddshare, s.dddshare, s.ddddshare] = share_dot;
        s.c = c;
    }
}

/// The elbow angle `e = acos(c)`'s first four time derivatives from `c`'s, `sin e > 0`:
/// `c = cos e` differentiated four times, each solved for the highest derivative of `e`.
fn elbow_rates(cos_e: f64, sin_e: f64, [c1, c2, c3, c4]: [f64; 4]) -> [f64; 4] {
    let e1 = -c1 / sin_e;
    let e2 = -(c2 + cos_e * e1 * e1) / sin_e;
    let e3 = (sin_e * e1 * e1 * e1 - 3.0 * cos_e * e1 * e2 - c3) / sin_e;
    let e4 = (cos_e * e1.powi(4) + 6.0 * sin_e * e1 * e1 * e2
        - 3.0 * cos_e * e2 * e2
        - 4.0 * cos_e * e1 * e3
        - c4)
        / sin_e;
    [e1, e2, e3, e4]
}
