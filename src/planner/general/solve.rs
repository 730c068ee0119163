//! The coefficients that put the base on its target attitude: Gauss–Newton in a weighted norm.
//!
//! The residual is the rotation vector `r = log(R_targetᵀ R(1))` (end frame). The norm is
//! `‖x‖²_W = xᵀ W x = ∫ Σ_i w_i (q_i − q_i,straight)² dξ`, the deviation from the straight path
//! `q_start + Δq p(ξ)` (`W = L Lᵀ`), and `J̃ = J_r⁻¹(r) J L⁻ᵀ` the Jacobian in its coordinates
//! `y = Lᵀ x`. [`Solver::solve`] takes the smallest correction that zeroes the linearized
//! residual, `Δy = −J̃⁺ r` (halved while it does not lower `|r|`): from the straight path
//! (`x = 0`) it lands next to the minimum-norm solution. [`Solver::minimize_norm`] then moves
//! to the smallest `x` on the tangent of the solution set and back onto it while that lowers
//! `‖x‖_W`: the minimum-norm solution's first-order condition `W x ∈ range(Jᵀ)`. Directions the
//! robot cannot turn the base about (`σ ≈ 0`, e.g. roll and pitch of a planar robot) are left out
//! of the pseudo-inverse; a residual along them is what makes a target unreachable. If the
//! direct solve fails, the target is approached by continuation along the geodesic from the
//! straight path's own final attitude.

use nalgebra::{DMatrix, DVector, Matrix3, UnitQuaternion, Vector3};

use super::attitude::Integrator;
use super::path::{Column, JointPaths};

/// The minimum-norm refinement stops when a round lowers `‖x‖_W` by less than this fraction.
const NORM_GAIN: f64 = 1e-8;
const NORM_ROUNDS: usize = 16;
/// Accepted residual (rad).
pub const RESIDUAL: f64 = 1e-11;
const MAX_ITERATIONS: usize = 40;
/// Singular values below this fraction of the largest are directions the base cannot turn
/// about.
const RANK_CUTOFF: f64 = 1e-9;

/// The problem the solve works on.
pub struct Problem<'p> {
    pub q_start: &'p [f64],
    pub q_final: &'p [f64],
    pub columns: &'p [Column],
    /// `L` of `W = L Lᵀ`.
    pub l: DMatrix<f64>,
    pub start: UnitQuaternion<f64>,
}

/// Where a solve ended.
#[derive(Clone, Debug)]
pub struct Outcome {
    pub x: DVector<f64>,
    /// Singular values of `J̃` at the end, descending.
    pub singular_values: Vec<f64>,
    pub converged: bool,
}

/// `J_r⁻¹(φ)`: `log(exp(φ) exp(η)) = φ + J_r⁻¹(φ) η + O(η²)`.
fn right_jacobian_inverse(phi: &Vector3<f64>) -> Matrix3<f64> {
    let theta = phi.norm();
    let k = nalgebra::Matrix3::new(0.0, -phi.z, phi.y, phi.z, 0.0, -phi.x, -phi.y, phi.x, 0.0);
    let c = if theta < 1e-6 {
        1.0 / 12.0 + theta * theta / 720.0
    } else {
        1.0 / (theta * theta) - (1.0 + theta.cos()) / (2.0 * theta * theta.sin())
    };
    Matrix3::identity() + k * 0.5 + k * k * c
}

pub struct Solver<'a, 'p> {
    pub integrator: Integrator<'a>,
    pub problem: Problem<'p>,
    pub steps: usize,
    pub iterations: usize,
}

impl Solver<'_, '_> {
    /// The grid of the Jacobian: a sixteenth of the residual's (its error, `O(h⁴)`, slows the
    /// Newton steps' convergence by a factor near 1e-6 only).
    fn jacobian_steps(&self) -> usize {
        (self.steps / 16).max(32)
    }

    /// `J̃ = J L⁻ᵀ` (from `L J̃ᵀ = Jᵀ`): the Jacobian in the coordinates `y = Lᵀ x`.
    fn weighted(&self, j: &DMatrix<f64>) -> Result<DMatrix<f64>, String> {
        Ok(self
            .problem
            .l
            .solve_lower_triangular(&j.transpose())
            .ok_or("the path's weight matrix is singular")?
            .transpose())
    }

    fn paths(&self, x: &DVector<f64>) -> JointPaths {
        JointPaths::new(
            self.problem.q_start,
            self.problem.q_final,
            self.problem.columns,
            x.as_slice(),
        )
    }

    fn residual_of(&self, end: &UnitQuaternion<f64>, target: &UnitQuaternion<f64>) -> Vector3<f64> {
        (target.inverse() * end).scaled_axis()
    }

    /// The final attitude for `x`, on the current grid.
    pub fn end(&mut self, x: &DVector<f64>) -> Result<UnitQuaternion<f64>, String> {
        let paths = self.paths(x);
        let start = self.problem.start;
        self.integrator
            .extrapolated_attitude(&paths, start, self.steps)
    }

    /// Refines the grid at `x` until two grids agree.
    pub fn refine_grid(&mut self, x: &DVector<f64>) -> Result<(), String> {
        let paths = self.paths(x);
        let start = self.problem.start;
        let steps = self.integrator.converged_steps(&paths, start, self.steps)?;
        self.steps = steps;
        Ok(())
    }

    /// Gauss–Newton from `x` to `target` with the smallest correction at each step.
    pub fn solve(
        &mut self,
        mut x: DVector<f64>,
        target: &UnitQuaternion<f64>,
    ) -> Result<Outcome, String> {
        let m = x.len();
        let lt = self.problem.l.transpose();
        let mut end = self.end(&x)?;
        for iteration in 0..=MAX_ITERATIONS {
            let paths = self.paths(&x);
            let start = self.problem.start;
            let columns = self.problem.columns;
            // the Jacobian (a Newton direction) on a coarser grid
            let (_, jacobian) = self.integrator.final_attitude(
                &paths,
                start,
                self.jacobian_steps(),
                (m > 0).then_some(columns),
            )?;
            let r = self.residual_of(&end, target);
            let residual = r.norm();
            if m == 0 {
                // nothing to solve for: the path is the straight one
                return Ok(Outcome {
                    x,
                    singular_values: vec![0.0; 3],
                    converged: residual <= RESIDUAL,
                });
            }
            let j = match jacobian {
                Some(j) => {
                    let jr = right_jacobian_inverse(&r);
                    DMatrix::from_fn(3, m, |a, c| (0..3).map(|i| jr[(a, i)] * j[(i, c)]).sum())
                }
                None => DMatrix::zeros(3, 0),
            };
            let jt = self.weighted(&j)?;
            let svd = jt.clone().svd(true, true);
            let singular_values = {
                let mut s: Vec<f64> = svd.singular_values.iter().copied().collect();
                s.sort_by(|a, b| b.total_cmp(a));
                s.resize(3, 0.0);
                s
            };
            if residual <= RESIDUAL || iteration == MAX_ITERATIONS {
                self.iterations += iteration;
                return Ok(Outcome {
                    x,
                    singular_values,
                    converged: residual <= RESIDUAL,
                });
            }
            let largest = singular_values[0];
            // the smallest correction that zeroes the linearized residual
            let dy = svd
                .pseudo_inverse(RANK_CUTOFF * largest.max(f64::MIN_POSITIVE))
                .map_err(|e| e.to_string())?
                * DVector::from_column_slice(r.as_slice());
            let x_new = &x
                - lt.solve_upper_triangular(&dy)
                    .ok_or("the path's weight matrix is singular")?;
            // halve a step that does not lower the residual
            let mut alpha = 1.0;
            let mut accepted = None;
            for _ in 0..12 {
                let trial = &x + (&x_new - &x) * alpha;
                let trial_end = self.end(&trial)?;
                let r_trial = self.residual_of(&trial_end, target).norm();
                if r_trial < residual || r_trial <= RESIDUAL {
                    accepted = Some(trial);
                    end = trial_end;
                    break;
                }
                alpha *= 0.5;
            }
            match accepted {
                Some(next) => x = next,
                None => {
                    self.iterations += iteration;
                    return Ok(Outcome {
                        x,
                        singular_values,
                        converged: false,
                    });
                }
            }
        }
        unreachable!("the loop returns at MAX_ITERATIONS")
    }

    /// From a solution `x`, the minimum-norm one: the smallest `x` on the tangent of the
    /// solution set (`Lᵀ x_p = J̃⁺ (J̃ Lᵀ x)`, the same residual to first order), taken back
    /// onto the solution set by [`Solver::solve`], while that lowers `‖x‖_W` (halved if the
    /// way back fails).
    pub fn minimize_norm(
        &mut self,
        mut best: Outcome,
        target: &UnitQuaternion<f64>,
    ) -> Result<Outcome, String> {
        if best.x.is_empty() {
            return Ok(best);
        }
        let lt = self.problem.l.transpose();
        let norm = |x: &DVector<f64>| (&lt * x).norm();
        for _ in 0..NORM_ROUNDS {
            let (_, jacobian) = {
                let paths = self.paths(&best.x);
                let (start, columns) = (self.problem.start, self.problem.columns);
                let steps = self.jacobian_steps();
                self.integrator
                    .final_attitude(&paths, start, steps, Some(columns))?
            };
            let Some(j) = jacobian else { break };
            let jt = self.weighted(&j)?;
            let svd = jt.clone().svd(true, true);
            let largest = svd.singular_values.max();
            let y = &lt * &best.x;
            let projected = svd
                .pseudo_inverse(RANK_CUTOFF * largest.max(f64::MIN_POSITIVE))
                .map_err(|e| e.to_string())?
                * (&jt * &y);
            let toward = lt
                .solve_upper_triangular(&projected)
                .ok_or("the path's weight matrix is singular")?;
            let mut improved = None;
            let mut alpha = 1.0;
            for _ in 0..4 {
                let trial = &best.x + (&toward - &best.x) * alpha;
                let outcome = self.solve(trial, target)?;
                if outcome.converged && norm(&outcome.x) < norm(&best.x) {
                    improved = Some(outcome);
                    break;
                }
                alpha *= 0.5;
            }
            match improved {
                Some(next) => {
                    let gain = norm(&best.x) - norm(&next.x);
                    best = next;
                    if gain <= NORM_GAIN * norm(&best.x) {
                        break;
                    }
                }
                None => break,
            }
        }
        Ok(best)
    }

    /// [`Solver::solve`], and if it fails, continuation along the geodesic from the final
    /// attitude of `x` to `target`, each stage solved from the one before.
    pub fn solve_with_continuation(
        &mut self,
        x: DVector<f64>,
        target: &UnitQuaternion<f64>,
    ) -> Result<Outcome, String> {
        let direct = self.solve(x.clone(), target)?;
        if direct.converged {
            return Ok(direct);
        }
        let origin = self.end(&x)?;
        let path = (origin.inverse() * target).scaled_axis();
        let (mut done, mut stride) = (0.0f64, 0.25f64);
        let mut current = x;
        let mut last = direct;
        while done < 1.0 && stride >= 1.0 / 256.0 {
            let next = (done + stride).min(1.0);
            let stage = origin * UnitQuaternion::from_scaled_axis(path * next);
            let outcome = self.solve(current.clone(), &stage)?;
            if outcome.converged {
                done = next;
                current = outcome.x.clone();
                stride *= 1.5;
                last = outcome;
            } else {
                stride *= 0.5;
                if next >= 1.0 {
                    last = outcome;
                }
            }
        }
        if done < 1.0 {
            last.converged = false;
        }
        Ok(last)
    }
}
