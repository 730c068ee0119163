//! The base attitude along a joint path at zero momentum, in SO(3).
//!
//! In the base frame the zero-momentum base rate depends on the joint angles and rates only,
//! `ω(ξ) = A(q(ξ)) q'(ξ)` ([`MomentumMap`]: every arm coupled, mounts, CM offsets, rotors and
//! gears), so the attitude solves `R' = R [ω]×` with a known `ω(ξ)`: a fourth-order Magnus
//! step on two Gauss points, `R_{n+1} = R_n exp([h/2 (ω₁ + ω₂) + √3/12 h² ω₁ × ω₂]×)`, on a
//! uniform grid of `ξ`, Richardson-extrapolated from half as many steps (the step's error is
//! `O(h⁴)`), the grid doubled until doubling changes the result by at most [`TOLERANCE`] plus
//! the rounding of that many steps ([`ROUNDING`] each). The path parameter carries no time:
//! the attitude does not depend on the motion's duration.
//!
//! The derivative of the final attitude in the unknowns is the variational equation's
//! solution `η(1) = ∫ R(1)ᵀ R(ξ) δω(ξ) dξ` (`δR(1) = R(1) [η]×`), with `δω` from the exact
//! derivatives of the momentum map ([`MomentumMap::base_twist_derivatives`]) and the same
//! quadrature.

use nalgebra::{DMatrix, Quaternion, UnitQuaternion, Vector3};

use super::path::{Column, JointPaths};
use crate::dynamics::MomentumMap;

/// The final attitude's integration error (rad), beyond the rounding of the steps.
pub const TOLERANCE: f64 = 1e-13;
/// The rounding one step adds to the attitude (rad): a few units of the last place.
const ROUNDING: f64 = 4.0 * f64::EPSILON;
const FIRST_STEPS: usize = 32;
const MAX_STEPS: usize = 1 << 15;

/// Gauss–Legendre points on [0, 1].
const GAUSS: [f64; 2] = [0.5 - 0.288_675_134_594_812_9, 0.5 + 0.288_675_134_594_812_9];

/// The workspace of the integration.
pub struct Integrator<'a> {
    map: &'a mut MomentumMap,
    q: Vec<f64>,
    dq: Vec<f64>,
    units: Vec<Vec<f64>>,
    unit_twists: Vec<[f64; 6]>,
    derivatives: Vec<[f64; 6]>,
}

/// The attitude at the grid's nodes and the base rate there, for sampling.
#[derive(Clone, Debug, PartialEq)]
pub struct Trajectory {
    /// `(w, x, y, z)` per node `ξ_n = n / steps`, sign-continuous.
    pub quaternions: Vec<[f64; 4]>,
    /// `ω(ξ_n)`, base frame.
    pub rates: Vec<[f64; 3]>,
}

impl<'a> Integrator<'a> {
    pub fn new(map: &'a mut MomentumMap, n: usize) -> Self {
        let units = (0..n)
            .map(|i| (0..n).map(|j| f64::from(u8::from(i == j))).collect())
            .collect();
        Integrator {
            map,
            q: vec![0.0; n],
            dq: vec![0.0; n],
            units,
            unit_twists: vec![[0.0; 6]; n],
            derivatives: vec![[0.0; 6]; n],
        }
    }

    /// `ω(ξ)`.
    pub fn rate(&mut self, paths: &JointPaths, xi: f64) -> Result<Vector3<f64>, String> {
        paths.at(xi, &mut self.q, &mut self.dq);
        let t = self.map.base_twist(&self.q, &self.dq)?;
        Ok(Vector3::new(t[0], t[1], t[2]))
    }

    /// `ω(ξ)` and `∂ω/∂x` for every column, into `jac` (3 × columns).
    fn rate_and_derivatives(
        &mut self,
        paths: &JointPaths,
        columns: &[Column],
        xi: f64,
        jac: &mut DMatrix<f64>,
    ) -> Result<Vector3<f64>, String> {
        paths.at(xi, &mut self.q, &mut self.dq);
        let units: Vec<&[f64]> = self.units.iter().map(Vec::as_slice).collect();
        self.map
            .base_twists(&self.q, &units, &mut self.unit_twists)?;
        let t = self
            .map
            .base_twist_derivatives(&self.q, &self.dq, &mut self.derivatives)?;
        for (c, column) in columns.iter().enumerate() {
            let (s, ds) = (column.shape.eval(xi), column.shape_rate.eval(xi));
            let (d, e) = (
                &self.derivatives[column.joint],
                &self.unit_twists[column.joint],
            );
            for r in 0..3 {
                jac[(r, c)] = s * d[r] + ds * e[r];
            }
        }
        Ok(Vector3::new(t[0], t[1], t[2]))
    }

    /// The final attitude from `start` on `steps` steps, with the Jacobian of its rotation
    /// vector in the end frame (3 × columns) if `columns` is given.
    pub fn final_attitude(
        &mut self,
        paths: &JointPaths,
        start: UnitQuaternion<f64>,
        steps: usize,
        columns: Option<&[Column]>,
    ) -> Result<(UnitQuaternion<f64>, Option<DMatrix<f64>>), String> {
        let h = 1.0 / steps as f64;
        let mut attitude = start;
        let m = columns.map_or(0, <[Column]>::len);
        let mut sum = DMatrix::<f64>::zeros(3, m);
        let mut local = DMatrix::<f64>::zeros(3, m);
        for step in 0..steps {
            let a = step as f64 * h;
            let mut w = [Vector3::zeros(); 2];
            for (g, frac) in GAUSS.iter().enumerate() {
                let xi = a + frac * h;
                w[g] = match columns {
                    Some(columns) => {
                        let w = self.rate_and_derivatives(paths, columns, xi, &mut local)?;
                        // R(ξ_g) to second order: enough for a Newton direction
                        let r = attitude * UnitQuaternion::from_scaled_axis(w * (frac * h));
                        let rot = r.to_rotation_matrix();
                        let rot = rot.matrix();
                        for c in 0..m {
                            for i in 0..3 {
                                let v: f64 = (0..3).map(|k| rot[(i, k)] * local[(k, c)]).sum();
                                sum[(i, c)] += v * (0.5 * h);
                            }
                        }
                        w
                    }
                    None => self.rate(paths, xi)?,
                };
            }
            attitude *= magnus_step(&w, h);
        }
        let jacobian = columns.map(|_| {
            let end = attitude.to_rotation_matrix().matrix().transpose();
            DMatrix::from_fn(3, m, |r, c| (0..3).map(|i| end[(r, i)] * sum[(i, c)]).sum())
        });
        Ok((attitude, jacobian))
    }

    /// The final attitude on `steps` steps, Richardson-extrapolated with half as many: with
    /// the step's `O(h⁴)` error, `R ≈ R_fine exp(log(R_coarseᵀ R_fine) / 15)`.
    pub fn extrapolated_attitude(
        &mut self,
        paths: &JointPaths,
        start: UnitQuaternion<f64>,
        steps: usize,
    ) -> Result<UnitQuaternion<f64>, String> {
        let (coarse, _) = self.final_attitude(paths, start, steps / 2, None)?;
        let (fine, _) = self.final_attitude(paths, start, steps, None)?;
        let correction = (coarse.inverse() * fine).scaled_axis() / 15.0;
        Ok(fine * UnitQuaternion::from_scaled_axis(correction))
    }

    /// The number of steps, from `steps` up by doubling, whose extrapolated final attitude
    /// agrees with that of twice as many to [`TOLERANCE`] plus their rounding.
    pub fn converged_steps(
        &mut self,
        paths: &JointPaths,
        start: UnitQuaternion<f64>,
        mut steps: usize,
    ) -> Result<usize, String> {
        let mut coarse = self.extrapolated_attitude(paths, start, steps)?;
        loop {
            let fine = self.extrapolated_attitude(paths, start, 2 * steps)?;
            let rounding = ROUNDING * (2 * steps) as f64;
            if coarse.angle_to(&fine) <= TOLERANCE + rounding || steps >= MAX_STEPS {
                return Ok(steps);
            }
            coarse = fine;
            steps *= 2;
        }
    }

    pub fn first_steps() -> usize {
        FIRST_STEPS
    }

    /// The attitude and the base rate at every node of the grid.
    pub fn trajectory(
        &mut self,
        paths: &JointPaths,
        start: UnitQuaternion<f64>,
        steps: usize,
    ) -> Result<Trajectory, String> {
        let h = 1.0 / steps as f64;
        let mut attitude = start;
        let mut out = Trajectory {
            quaternions: Vec::with_capacity(steps + 1),
            rates: Vec::with_capacity(steps + 1),
        };
        for step in 0..=steps {
            let a = step as f64 * h;
            let q = attitude.quaternion();
            out.quaternions.push([q.w, q.i, q.j, q.k]);
            out.rates.push(self.rate(paths, a)?.into());
            if step < steps {
                let w = [
                    self.rate(paths, a + GAUSS[0] * h)?,
                    self.rate(paths, a + GAUSS[1] * h)?,
                ];
                attitude *= magnus_step(&w, h);
            }
        }
        Ok(out)
    }
}

/// The fourth-order Magnus step for `R' = R [ω]×` from the rates at the two Gauss points.
fn magnus_step(w: &[Vector3<f64>; 2], h: f64) -> UnitQuaternion<f64> {
    let phi = (w[0] + w[1]) * (0.5 * h) + w[0].cross(&w[1]) * (h * h * 3f64.sqrt() / 12.0);
    UnitQuaternion::from_scaled_axis(phi)
}

impl Trajectory {
    /// The attitude `(w, x, y, z)` at `xi` in [0, 1]: cubic Hermite on the nodes with the
    /// rates `Q' = ½ Q ⊗ (0, ω)`, normalized.
    pub fn attitude(&self, xi: f64) -> [f64; 4] {
        let steps = self.quaternions.len() - 1;
        let x = xi.clamp(0.0, 1.0) * steps as f64;
        let n = (x.floor() as usize).min(steps - 1);
        let u = x - n as f64;
        let h = 1.0 / steps as f64;
        let node = |i: usize| {
            let [w, a, b, c] = self.quaternions[i];
            let q = Quaternion::new(w, a, b, c);
            let [p, r, s] = self.rates[i];
            let rate = q * Quaternion::new(0.0, p, r, s) * 0.5;
            (q, rate)
        };
        let ((q0, d0), (q1, d1)) = (node(n), node(n + 1));
        let (u2, u3) = (u * u, u * u * u);
        let h00 = 2.0 * u3 - 3.0 * u2 + 1.0;
        let h10 = u3 - 2.0 * u2 + u;
        let h01 = -2.0 * u3 + 3.0 * u2;
        let h11 = u3 - u2;
        let q = q0 * h00 + d0 * (h10 * h) + q1 * h01 + d1 * (h11 * h);
        let q = q / q.norm();
        [q.w, q.i, q.j, q.k]
    }
}
