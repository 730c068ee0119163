//! Adaptive Dormand–Prince 5(4) with FSAL over any [`Ode`], landing exactly on the end of the
//! interval, with preallocated stages (no allocation per step).

// The tableau loops index several arrays by stage, as the formulas do.
#![allow(clippy::needless_range_loop)]

/// An ODE `dy/dt = f(t, y)` whose solution lives on a manifold the integrator steps off by
/// rounding (here: the unit quaternion of the base attitude).
pub(crate) trait Ode {
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), String>;
    /// After an accepted step: bring `y` back onto the manifold and `dy`, evaluated before,
    /// to `f(y)` again (exactly, so that the next step may start from it).
    fn project(&mut self, y: &mut [f64], dy: &mut [f64]);
}

/// Error control: a step is accepted when the RMS over the state of
/// `err_i / (atol + rtol max(|y_i|, |y_new_i|))` is at most 1.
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

/// Work done by the last [`DormandPrince::advance`].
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

/// The integrator's workspace. `k[0]` holds `f` at the state the last `advance` ended on.
pub(crate) struct DormandPrince {
    pub tol: Tolerance,
    k: [Vec<f64>; STAGES],
    y_stage: Vec<f64>,
    y_new: Vec<f64>,
    pub stats: AdvanceStats,
}

impl DormandPrince {
    pub fn new(len: usize, tol: Tolerance) -> Self {
        DormandPrince {
            tol,
            k: std::array::from_fn(|_| vec![0.0; len]),
            y_stage: vec![0.0; len],
            y_new: vec![0.0; len],
            stats: AdvanceStats::default(),
        }
    }

    /// Integrates `y` over `[0, h]` (local time; `label` is the global start time, for
    /// messages) with the step-size guess `h_guess` (updated). `reuse_first_stage`: `k[0]` is
    /// already `f(0, y)` (FSAL from the previous call that ended at this `y`). `on_accept`
    /// sees each accepted state. On error `y` is the last accepted state.
    #[allow(clippy::too_many_arguments)] // the interval, the state and its step guess, FSAL
    pub fn advance(
        &mut self,
        ode: &mut impl Ode,
        y: &mut Vec<f64>,
        h_guess: &mut f64,
        label: f64,
        h: f64,
        reuse_first_stage: bool,
        mut on_accept: impl FnMut(&[f64]),
    ) -> Result<(), String> {
        let mut tau = 0.0;
        let mut step = if h_guess.is_finite() && *h_guess > 0.0 {
            *h_guess
        } else {
            1e-3
        };
        self.stats = AdvanceStats::default();
        if !reuse_first_stage {
            self.stats.rhs_evaluations = 1;
            ode.rhs(0.0, y, &mut self.k[0])?;
        }
        let mut after_reject = false;
        for _ in 0..MAX_STEPS_PER_ADVANCE {
            let remaining = h - tau;
            // land exactly on h; don't leave a sliver behind
            let (hs, last) = if step >= remaining * (1.0 - 1e-9) {
                (remaining, true)
            } else {
                (step, false)
            };
            if hs <= 1e-14 * h.max(1.0) {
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
                std::mem::swap(y, &mut self.y_new);
                // FSAL: the last stage is the derivative at the new point, made exact again
                // after the projection.
                self.k.swap(0, STAGES - 1);
                ode.project(y, &mut self.k[0]);
                if !y.iter().all(|v| v.is_finite()) {
                    std::mem::swap(y, &mut self.y_new);
                    return Err(format!(
                        "state became non-finite at t = {}",
                        label + tau + hs
                    ));
                }
                on_accept(y);
                let proposal = hs * factor;
                if last {
                    // a step shortened to land on h says nothing against the old guess
                    *h_guess = if hs < step {
                        proposal.max(step)
                    } else {
                        proposal
                    };
                    return Ok(());
                }
                tau += hs;
                step = proposal;
            } else {
                self.stats.rejected += 1;
                after_reject = true;
                step = hs * (0.9 * err.powf(-0.2)).clamp(0.2, 1.0);
            }
        }
        Err(format!(
            "more than {MAX_STEPS_PER_ADVANCE} integrator steps in [{label}, {}]",
            label + h
        ))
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
        let mut sum = 0.0;
        for ((e, yi), yn) in e.iter().zip(y).zip(&self.y_new) {
            let scale = self.tol.atol + self.tol.rtol * yi.abs().max(yn.abs());
            let r = hs * e / scale;
            sum += r * r;
        }
        let err = (sum / len as f64).sqrt();
        Ok(if err.is_finite() { err } else { f64::INFINITY })
    }
}
