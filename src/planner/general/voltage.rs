//! `T_min`: the shortest duration at which the servo's feedforward voltage stays within
//! `V_max` along the path.
//!
//! With no gravity, a path run in time `T` has rates `∝ u = 1/T`, accelerations and the
//! free-floating torque `τ = u² τ₁(σ)` (`τ₁` the torque at `T = 1`, `σ` normalized time), its
//! rate `u³ τ₁'(σ)`. The feedforward voltage of eq. (26) ([`feedforward_voltage`]) is then a
//! cubic in `u` without constant term at every instant, `V = c₁ u + c₂ u² + c₃ u³`; the largest
//! `u` that keeps `|V| ≤ V_max` from 0 up is its smallest positive root of `|V| = V_max`, and
//! `T_min = 1 / min_σ u*(σ)`. `τ₁` is computed at Chebyshev–Lobatto nodes (16 per segment of
//! σ) and `τ₁'` from its Chebyshev series; `min_σ` is taken over the nodes.

use super::path::{JointPaths, chain, time_law};
use super::polynomial::Poly;
use crate::dynamics::{MomentumMap, feedforward_voltage};
use crate::planner::exact::{Basis, N, clenshaw, derivative};
use crate::robot::Robot;

const SEGMENTS: usize = 16;

/// `T_min` (0 for a path without motion) and the joint (robot order) that sets it.
pub fn shortest_duration(
    robot: &Robot,
    map: &mut MomentumMap,
    paths: &JointPaths,
    v_max: f64,
) -> Result<(f64, Option<usize>), String> {
    let n = robot.n_joints();
    let motors: Vec<_> = robot.joints().map(|j| j.motor.clone()).collect();
    let locked: Vec<bool> = robot.joints().map(|j| j.lock).collect();
    let basis = Basis::new();
    let (mut q, mut dq, mut ddq, mut tau) =
        (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let mut torque = vec![[0.0; N]; n];
    let mut motion = vec![[[0.0; 2]; N]; n];
    let mut best: (f64, Option<usize>) = (f64::INFINITY, None);
    for segment in 0..SEGMENTS {
        let (a, b) = (
            segment as f64 / SEGMENTS as f64,
            (segment + 1) as f64 / SEGMENTS as f64,
        );
        let half = 0.5 * (b - a);
        for (node, x) in basis.x.iter().enumerate() {
            let sigma = a + half * (x + 1.0);
            let s = time_law(sigma, 0.0, 1.0);
            for k in 0..n {
                let d: [f64; 5] = paths.q[k].derivatives(s[0]);
                let m = chain(&d, &s);
                q[k] = m[0];
                dq[k] = m[1];
                ddq[k] = m[2];
                motion[k][node] = [m[1], m[2]];
            }
            map.inverse_dynamics(&q, &dq, &ddq, &mut tau)?;
            for k in 0..n {
                torque[k][node] = tau[k];
            }
        }
        for k in (0..n).filter(|&k| !locked[k]) {
            let c = basis.coefficients(&torque[k]);
            let mut padded = [0.0; N + 1];
            padded[..N].copy_from_slice(&c);
            let rate = derivative(&padded);
            for (node, x) in basis.x.iter().enumerate() {
                let tau_rate = clenshaw(&rate, *x) / half;
                let [v1, a1] = motion[k][node];
                let voltage = |u: f64| {
                    feedforward_voltage(
                        &motors[k],
                        (u * u * torque[k][node], u * u * u * tau_rate),
                        (u * v1, u * u * a1),
                    )
                };
                // the cubic's coefficients from three exact evaluations
                let (p1, m1, p2) = (voltage(1.0), voltage(-1.0), voltage(2.0));
                let c2 = 0.5 * (p1 + m1);
                let odd = 0.5 * (p1 - m1);
                let c3 = (p2 - 4.0 * c2 - 2.0 * odd) / 6.0;
                let c1 = odd - c3;
                let u = smallest_positive_root([c1, c2, c3], v_max);
                if u < best.0 {
                    best = (u, Some(k));
                }
            }
        }
    }
    Ok(if best.0.is_finite() {
        (1.0 / best.0, best.1)
    } else {
        (0.0, None)
    })
}

/// The smallest `u > 0` with `|c₁ u + c₂ u² + c₃ u³| = v_max` (∞ if none).
fn smallest_positive_root(c: [f64; 3], v_max: f64) -> f64 {
    let lead = c.iter().rposition(|v| *v != 0.0);
    let Some(lead) = lead else {
        return f64::INFINITY;
    };
    // Cauchy's bound on the roots' magnitude
    let bound = 1.0
        + c[..lead]
            .iter()
            .chain([&v_max])
            .map(|v| (v / c[lead]).abs())
            .fold(0.0, f64::max);
    [v_max, -v_max]
        .iter()
        .flat_map(|target| {
            Poly(vec![-target, c[0], c[1], c[2]])
                .roots_in(0.0, bound)
                .into_iter()
                .filter(|u| *u > 0.0)
        })
        .fold(f64::INFINITY, f64::min)
}
