//! Adaptive Dormand–Prince 5(4) with FSAL over any [`Ode`], landing exactly on the end of the
//! interval or stepping across it with the last step kept for its dense output, with
//! preallocated stages (no allocation per step).

// The tableau loops index several arrays by stage, as the formulas do.
#![allow(clippy::needless_range_loop)]

use serde::{Deserialize, Serialize};

/// An ODE `dy/dt = f(t, y)` whose solution lives on a manifold the integrator steps off by
/// rounding (here: the unit quaternion of the base attitude).
pub(crate) trait Ode {
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), String>;
    /// After an accepted step: bring `y` back onto the manifold and `dy`, evaluated before,
    /// to `f(y)` again (exactly, so that the next step may start from it).
    fn project(&mut self, y: &mut [f64], dy: &mut [f64]);
    /// Where the integrated variable is `y = x - r(t)` for a known motion `r`: writes `r(t)`
    /// and returns true, so that the error is measured relative to `x`. False (the default):
    /// `y` is the state itself.
    fn offset(&mut self, _t: f64, _r: &mut [f64]) -> Result<bool, String> {
        Ok(false)
    }
}

/// Error control: a step is accepted when the RMS over the state of
/// `err_i / (atol + rtol max(|x_i|, |x_new_i|))` is at most 1 (`x = y + r(t)`, see
/// `Ode::offset`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tolerance {
    pub rtol: f64,
    pub atol: f64,
}

impl Default for Tolerance {
    fn default() -> Self {
        Tolerance {
            rtol: 1e-10,
            atol: 1e-12,
        }
    }
}

/// Work done by the last [`Simulator::advance`](super::Simulator::advance).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct AdvanceStats {
    pub accepted: u32,
    pub rejected: u32,
    pub rhs_evaluations: u32,
}

const MAX_STEPS_PER_ADVANCE: usize = 200_000;
const STAGES: usize = 7;

// Dormand–Prince 5(4) tableau.
const C: [f64; 7] = [0.0, 0.2, 0.3, 0.8, 8.0 / 9.0, 1.0, 1.0];
const A: [[f64; 6]; 7] = [
    [0.0; 6],
    [0.2, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];
/// 5th-order weights minus 4th-order weights.
const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];
/// Dormand and Prince's continuous extension of order 4 (Hairer, Nørsett & Wanner, Solving
/// ODEs I, II.6; `dopri5`'s `d`): the stage weights of its last coefficient.
const D: [f64; 7] = [
    -12715105075.0 / 11282082432.0,
    0.0,
    87487479700.0 / 32700410799.0,
    -10690763975.0 / 1880347072.0,
    701980252875.0 / 199316789632.0,
    -1453857185.0 / 822651844.0,
    69997945.0 / 29380423.0,
];

/// Where the quintic dense output takes the derivative, as fractions of the step.
const DENSE_NODES: [f64; 2] = [1.0 / 3.0, 2.0 / 3.0];

/// The quintic dense output `y(θh) = y0 + Σ_m p_m θ^m` with `p_1 = h f(0)` and `p_2..p_5`
/// from `[y1 - y0, h f(0), h f(θ1), h f(θ2), h f(1)]` by these weights (`θ1, θ2` =
/// [`DENSE_NODES`]): it matches both ends and the derivative at both ends and both nodes.
const DENSE_WEIGHTS: [[f64; 5]; 4] = [
    [30.0, -13.0 / 2.0, -27.0 / 4.0, -27.0 / 2.0, -13.0 / 4.0],
    [-110.0, 67.0 / 4.0, 135.0 / 4.0, 189.0 / 4.0, 49.0 / 4.0],
    [135.0, -18.0, -189.0 / 4.0, -54.0, -63.0 / 4.0],
    [-54.0, 27.0 / 4.0, 81.0 / 4.0, 81.0 / 4.0, 27.0 / 4.0],
];

/// One accepted step `[0, h]` of local time: its start, its end (projected) with the
/// right-hand side there (the next step's first stage), and, once
/// [`DormandPrince::refine_dense_output`] made it, its dense output.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Step {
    /// Step size; 0 for no step.
    pub h: f64,
    pub y0: Vec<f64>,
    pub y1: Vec<f64>,
    pub f1: Vec<f64>,
    /// `p_1..p_5` of the quintic dense output.
    pub dense: [Vec<f64>; 5],
}

impl Step {
    pub fn none(len: usize) -> Self {
        Step {
            h: 0.0,
            y0: vec![0.0; len],
            y1: vec![0.0; len],
            f1: vec![0.0; len],
            dense: std::array::from_fn(|_| vec![0.0; len]),
        }
    }

    /// The dense output at `θ h` into `y`.
    pub fn interpolate(&self, theta: f64, y: &mut [f64]) {
        let [p1, p2, p3, p4, p5] = &self.dense;
        for i in 0..y.len() {
            let p = p1[i] + theta * (p2[i] + theta * (p3[i] + theta * (p4[i] + theta * p5[i])));
            y[i] = self.y0[i] + theta * p;
        }
    }
}

/// Where [`DormandPrince::advance`] integrates: from local time `from` to `to` (`label` is
/// the global time of local 0, for messages). `across`: the last step keeps the size the
/// error control chose and may end past `to`, rather than being shortened to land on it.
#[derive(Clone, Copy, Debug)]
pub struct Span {
    pub label: f64,
    pub from: f64,
    pub to: f64,
    pub across: bool,
}

/// The integrator's workspace. `k[0]` holds `f` at the state the next step starts from.
pub(crate) struct DormandPrince {
    pub tol: Tolerance,
    /// The longest step.
    pub h_max: f64,
    k: [Vec<f64>; STAGES],
    y_stage: Vec<f64>,
    y_new: Vec<f64>,
    /// The last step's continuous extension of order 4, `r2..r5` of
    /// `y(θh) = y0 + θ (r2 + (1-θ) (r3 + θ (r4 + (1-θ) r5)))`.
    extension: [Vec<f64>; 4],
    /// [`Ode::offset`] at the start and the end of the step being tried.
    offsets: [Vec<f64>; 2],
    /// Accumulated until reset by the caller.
    pub stats: AdvanceStats,
}

impl DormandPrince {
    pub fn new(len: usize, tol: Tolerance) -> Self {
        DormandPrince {
            tol,
            h_max: f64::INFINITY,
            k: std::array::from_fn(|_| vec![0.0; len]),
            y_stage: vec![0.0; len],
            y_new: vec![0.0; len],
            extension: std::array::from_fn(|_| vec![0.0; len]),
            offsets: std::array::from_fn(|_| vec![0.0; len]),
            stats: AdvanceStats::default(),
        }
    }

    /// The first stage of the next step: `f(tau, y)`.
    pub fn first_stage(&mut self, ode: &mut impl Ode, tau: f64, y: &[f64]) -> Result<(), String> {
        self.stats.rhs_evaluations += 1;
        ode.rhs(tau, y, &mut self.k[0])
    }

    /// The first stage of the next step, known already (the end of a kept [`Step`]).
    pub fn set_first_stage(&mut self, f: &[f64]) {
        self.k[0].copy_from_slice(f);
    }

    /// Integrates `y` over `span` with the step-size guess `h_guess` (updated); the first
    /// stage must be set. Returns the local start time of the last step, which `last` then
    /// describes, with `y` at its end. `on_accept` sees each accepted state. On error `y` is
    /// the last accepted state and `last` is unchanged.
    pub fn advance(
        &mut self,
        ode: &mut impl Ode,
        y: &mut Vec<f64>,
        h_guess: &mut f64,
        span: Span,
        last: &mut Step,
        mut on_accept: impl FnMut(&[f64]),
    ) -> Result<f64, String> {
        let Span {
            label,
            from,
            to,
            across,
        } = span;
        let mut tau = from;
        let mut step = if h_guess.is_finite() && *h_guess > 0.0 {
            h_guess.min(self.h_max)
        } else {
            1e-3
        };
        let mut after_reject = false;
        for _ in 0..MAX_STEPS_PER_ADVANCE {
            let remaining = to - tau;
            // land exactly on `to` (unless across); don't leave a sliver behind
            let (hs, is_last) = if across {
                (step, step >= remaining)
            } else if step >= remaining * (1.0 - 1e-9) {
                (remaining, true)
            } else {
                (step, false)
            };
            if step <= 1e-14 * (to - from).max(1.0) {
                return Err(format!("step size underflow at t = {}", label + tau));
            }
            let err = self.try_step(ode, y, tau, hs)?;
            self.stats.rhs_evaluations += STAGES as u32 - 1;
            if err <= 1.0 {
                self.stats.accepted += 1;
                let mut factor = if err == 0.0 {
                    5.0
                } else {
                    (0.9 * err.powf(-0.2)).clamp(0.2, 5.0)
                };
                if after_reject {
                    factor = factor.min(1.0);
                }
                after_reject = false;
                if !self.y_new.iter().all(|v| v.is_finite()) {
                    return Err(format!(
                        "state became non-finite at t = {}",
                        label + tau + hs
                    ));
                }
                if is_last {
                    self.keep_step(y, hs, last);
                }
                std::mem::swap(y, &mut self.y_new);
                // FSAL: the last stage is the derivative at the new point, made exact again
                // after the projection.
                self.k.swap(0, STAGES - 1);
                ode.project(y, &mut self.k[0]);
                on_accept(y);
                let proposal = hs * factor;
                if is_last {
                    last.y1.copy_from_slice(y);
                    last.f1.copy_from_slice(&self.k[0]);
                    // a step shortened to land on `to` says nothing against the old guess
                    *h_guess = if hs < step {
                        proposal.max(step)
                    } else {
                        proposal
                    };
                    return Ok(tau);
                }
                tau += hs;
                step = proposal.min(self.h_max);
            } else {
                self.stats.rejected += 1;
                after_reject = true;
                step = hs * (0.9 * err.powf(-0.2)).clamp(0.2, 1.0);
            }
        }
        Err(format!(
            "more than {MAX_STEPS_PER_ADVANCE} integrator steps in [{}, {}]",
            label + from,
            label + to
        ))
    }

    /// The step of size `hs` from `y` just computed (end in `y_new`, stages in `k`): its
    /// start into `last` and its continuous extension.
    fn keep_step(&mut self, y: &[f64], hs: f64, last: &mut Step) {
        last.h = hs;
        last.y0.copy_from_slice(y);
        let [r2, r3, r4, r5] = &mut self.extension;
        let k = &self.k;
        for i in 0..y.len() {
            r2[i] = self.y_new[i] - y[i];
            r3[i] = hs * k[0][i] - r2[i];
            r4[i] = r2[i] - hs * k[STAGES - 1][i] - r3[i];
            r5[i] = hs * (0..STAGES).map(|s| D[s] * k[s][i]).sum::<f64>();
        }
    }

    /// The dense output of `last`, the last step of the `advance` just returned, which
    /// started at local time `tau`: a quintic through both ends with the derivative at both
    /// ends and at two nodes inside, where the order-4 continuous extension gives the state
    /// (two right-hand sides). Its error is of the step's own order (5), the extension's
    /// alone would be one order worse and, at the same tolerance, many times larger.
    pub fn refine_dense_output(
        &mut self,
        ode: &mut impl Ode,
        tau: f64,
        last: &mut Step,
    ) -> Result<(), String> {
        let h = last.h;
        // after `advance`: k[0] = f(1) and k[STAGES - 1] = f(0); k[1], k[2] are free
        for (j, &theta) in DENSE_NODES.iter().enumerate() {
            let s = 1.0 - theta;
            let [r2, r3, r4, r5] = &self.extension;
            for i in 0..last.y0.len() {
                self.y_stage[i] =
                    last.y0[i] + theta * (r2[i] + s * (r3[i] + theta * (r4[i] + s * r5[i])));
            }
            ode.rhs(tau + theta * h, &self.y_stage, &mut self.k[1 + j])?;
        }
        self.stats.rhs_evaluations += 2;
        let k = &self.k;
        for i in 0..last.y0.len() {
            let data = [
                last.y1[i] - last.y0[i],
                h * k[STAGES - 1][i],
                h * k[1][i],
                h * k[2][i],
                h * last.f1[i],
            ];
            last.dense[0][i] = data[1];
            for (m, w) in DENSE_WEIGHTS.iter().enumerate() {
                last.dense[1 + m][i] = w.iter().zip(&data).map(|(w, d)| w * d).sum();
            }
        }
        Ok(())
    }

    /// One step of size `hs` from `y` (with `k[0] = f(y)`): leaves the new state in `y_new`
    /// and its derivative in `k[6]`, returns the scaled error norm.
    fn try_step(
        &mut self,
        ode: &mut impl Ode,
        y: &[f64],
        tau: f64,
        hs: f64,
    ) -> Result<f64, String> {
        let len = y.len();
        // Stage sums stage by stage over whole vectors (zipped: no bounds checks, vectorized),
        // in the same order per element as the textbook `Σ_j a_sj k_j`.
        for s in 1..STAGES {
            let target = if s == STAGES - 1 {
                &mut self.y_new
            } else {
                &mut self.y_stage
            };
            for (t, k0) in target.iter_mut().zip(&self.k[0]) {
                *t = A[s][0] * k0;
            }
            for j in 1..s {
                let a = A[s][j];
                for (t, kj) in target.iter_mut().zip(&self.k[j]) {
                    *t += a * kj;
                }
            }
            for (t, yi) in target.iter_mut().zip(y) {
                *t = yi + hs * *t;
            }
            let stage_y = if s == STAGES - 1 {
                &self.y_new
            } else {
                &self.y_stage
            };
            ode.rhs(tau + C[s] * hs, stage_y, &mut self.k[s])?;
        }
        // the error estimate, in `y_stage` (free now)
        let e = &mut self.y_stage;
        for (e, k0) in e.iter_mut().zip(&self.k[0]) {
            *e = E[0] * k0;
        }
        for j in 1..STAGES {
            for (e, kj) in e.iter_mut().zip(&self.k[j]) {
                *e += E[j] * kj;
            }
        }
        let [r0, r1] = &mut self.offsets;
        let offset = ode.offset(tau, r0)? && ode.offset(tau + hs, r1)?;
        let mut sum = 0.0;
        let mut add = |e: f64, x0: f64, x1: f64| {
            let scale = self.tol.atol + self.tol.rtol * x0.abs().max(x1.abs());
            let r = hs * e / scale;
            sum += r * r;
        };
        if offset {
            for ((((e, yi), yn), r0), r1) in e.iter().zip(y).zip(&self.y_new).zip(&*r0).zip(&*r1) {
                add(*e, yi + r0, yn + r1);
            }
        } else {
            for ((e, yi), yn) in e.iter().zip(y).zip(&self.y_new) {
                add(*e, *yi, *yn);
            }
        }
        let err = (sum / len as f64).sqrt();
        Ok(if err.is_finite() { err } else { f64::INFINITY })
    }
}
