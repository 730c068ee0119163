//! The planner for any robot (docs/design.md §4b): polynomial joint paths ([`path`]) whose
//! coefficients are solved ([`solve`]) so that the exact zero-momentum map of the whole robot,
//! integrated in SO(3) ([`attitude`]), ends on the target base attitude; joint limits kept
//! exactly on the polynomials, `T_min` from the feedforward voltage ([`voltage`]), refusals as
//! [`Refusal`] values that the FMU turns into messages with its variable names.
//!
//! What is minimized: among the coefficient vectors that reach the target, the one with the
//! least weighted deviation from the straight path, `∫ Σ_i w_i (q_i(ξ) − q_i,straight(ξ))² dξ`
//! (`w_i = 1`, raised 16-fold on a joint whose limit the path would cross, which is replanned
//! from the solution without that joint's deviation): the motion stays as close as it can to
//! the joint-space straight line the user asked for. The minimum-norm refinement runs once the
//! limits hold and is kept if they still hold.

mod attitude;
mod path;
mod polynomial;
mod solve;
mod voltage;

use nalgebra::{DMatrix, DVector, UnitQuaternion};

use crate::dynamics::MomentumMap;
use crate::robot::Robot;
use attitude::Trajectory;
use path::{Column, JointPaths, chain, rest_to_rest, shape, time_law};
use polynomial::Poly;

/// Fewest and most shape terms per joint.
pub const TERMS: std::ops::RangeInclusive<usize> = 2..=4;
/// The largest final attitude error a plan may have (rad).
pub const MAX_RESIDUAL: f64 = 1e-10;
/// How often one joint's weight is raised to keep it within its limits.
const LIMIT_ROUNDS: usize = 8;
const LIMIT_WEIGHT_FACTOR: f64 = 16.0;

/// What to plan. Angles in rad; attitudes as ZYX angles `[roll, pitch, yaw]` of the base
/// (base to inertial, `R = Rz(yaw) Ry(pitch) Rx(roll)`), joints in the robot's order.
#[derive(Clone, Debug, PartialEq)]
pub struct GeneralSpec {
    pub t_start: f64,
    pub duration: f64,
    /// Shape terms per joint (`K`, in [`TERMS`]).
    pub terms: i32,
    pub attitude_start: [f64; 3],
    pub attitude_final: [f64; 3],
    pub q_start: Vec<f64>,
    pub q_final: Vec<f64>,
    /// Joints whose final angle is left to the solver (reaction wheels).
    pub free: Vec<bool>,
    /// The servo's voltage limit, for `T_min`.
    pub v_max: f64,
}

/// Why a plan is refused; joints by index in the robot's order.
#[derive(Clone, Debug, PartialEq)]
pub enum Refusal {
    /// A parameter is NaN or infinite.
    NotFinite(&'static str),
    Terms(i32),
    Duration(f64),
    VMax(f64),
    /// A locked joint asked to move (or left free).
    LockedJointMoves(usize),
    /// A start or final angle outside the joint's limits.
    OutsideLimits {
        joint: usize,
        end: &'static str,
        value: f64,
        limits: [f64; 2],
    },
    /// No path of the family keeps this joint within its limits and reaches the target.
    LimitsCannotBeKept {
        joint: usize,
        range: (f64, f64),
        limits: [f64; 2],
    },
    /// The target attitude is not reached.
    Unreachable {
        residual: f64,
        sigma_min: f64,
        iterations: usize,
    },
    /// `T` below `T_min` (the feedforward voltage would exceed `V_max`).
    TooFast {
        duration: f64,
        t_min: f64,
        joint: usize,
        v_max: f64,
    },
    /// The robot or the momentum map refused.
    Model(String),
}

/// A number for a message: six significant digits, exponent form when very large or small.
fn num(v: f64) -> String {
    if v != 0.0 && !(1e-3..1e6).contains(&v.abs()) {
        format!("{v:.6e}")
    } else {
        format!("{v:.6}")
    }
}

impl Refusal {
    /// The refusal as a message; `joint(*k)` names joint `k`, `parameter(key)` a parameter
    /// (`"T"`, `"terms"`, `"V_max"`, ...).
    pub fn message(
        &self,
        joint: &dyn Fn(usize) -> String,
        parameter: &dyn Fn(&str) -> String,
    ) -> String {
        match self {
            Refusal::NotFinite(what) => {
                format!("{}: every angle and time must be finite", parameter(what))
            }
            Refusal::Terms(k) => format!(
                "{} = {k}: must be {} to {} (shape terms per joint)",
                parameter("terms"),
                TERMS.start(),
                TERMS.end()
            ),
            Refusal::Duration(t) => {
                format!("{} = {}: must be finite and > 0", parameter("T"), num(*t))
            }
            Refusal::VMax(v) => format!(
                "{} = {}: must be finite and > 0",
                parameter("V_max"),
                num(*v)
            ),
            Refusal::LockedJointMoves(k) => format!(
                "{} is locked: its final angle must equal its start angle and it cannot be free",
                joint(*k)
            ),
            Refusal::OutsideLimits {
                joint: k,
                end,
                value,
                limits,
            } => format!(
                "{} {end} angle {value} rad is outside the joint's limits [{}, {}] rad (URDF <limit>): \
                 choose one inside",
                joint(*k),
                limits[0],
                limits[1]
            ),
            Refusal::LimitsCannotBeKept {
                joint: k,
                range,
                limits,
            } => format!(
                "no plan keeps {} within its limits [{}, {}] rad: the path reaching the target spans \
                 [{:.6}, {:.6}] rad even with its deviation weighted {}x; choose a smaller base \
                 attitude change, other joint targets, more {}, or a free joint (a reaction wheel)",
                joint(*k),
                limits[0],
                limits[1],
                range.0,
                range.1,
                LIMIT_WEIGHT_FACTOR.powi(LIMIT_ROUNDS as i32),
                parameter("terms")
            ),
            Refusal::Unreachable {
                residual,
                sigma_min,
                iterations,
            } => format!(
                "the target base attitude is not reachable with these joint motions: residual \
                 {residual:.3e} rad after {iterations} iterations (at most {MAX_RESIDUAL:e} \
                 allowed), smallest singular value of the attitude Jacobian {sigma_min:.3e}; choose \
                 a smaller or other attitude change, longer joint motions, more {} (up to {}), or \
                 declare a joint free (a reaction wheel)",
                parameter("terms"),
                TERMS.end()
            ),
            Refusal::TooFast {
                duration,
                t_min,
                joint: k,
                v_max,
            } => format!(
                "{} = {} s is shorter than {} = {} s: the feedforward voltage of {} would exceed \
                 {} = {} V; choose {} >= {} s",
                parameter("T"),
                num(*duration),
                parameter("T_min"),
                num(*t_min),
                joint(*k),
                parameter("V_max"),
                num(*v_max),
                parameter("T"),
                num(*t_min)
            ),
            Refusal::Model(m) => m.clone(),
        }
    }
}

/// What the solve found.
#[derive(Clone, Debug, PartialEq)]
pub struct Report {
    /// Final attitude error of the plan (rad).
    pub residual: f64,
    /// Gauss–Newton iterations, all stages and limit rounds together.
    pub iterations: usize,
    /// Singular values of the weighted attitude Jacobian at the solution, descending (a zero:
    /// an axis the joints cannot turn the base about, e.g. roll and pitch of a planar robot).
    pub singular_values: [f64; 3],
    pub t_min: f64,
    /// Integration steps of `ξ` on the final grid.
    pub steps: usize,
    /// The final joint angles of the plan (free joints: the solver's).
    pub q_final: Vec<f64>,
}

/// A feasible plan, ready to sample.
#[derive(Clone, Debug)]
pub struct GeneralPlan {
    t_start: f64,
    duration: f64,
    paths: Vec<Poly>,
    /// Per joint, the angles before and after the motion, exactly (the polynomials give them
    /// only to the rounding of their coefficients).
    ends: Vec<[f64; 2]>,
    trajectory: Trajectory,
    /// The yaw at each node, unwrapped from the start's.
    yaw: Vec<f64>,
    report: Report,
}

/// The references at one instant.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct GeneralSample {
    /// Per joint: angle and its first four time derivatives.
    pub joints: Vec<[f64; 5]>,
    /// Planned base attitude `(w, x, y, z)`, base to inertial.
    pub quaternion: [f64; 4],
    /// ZYX angles of it, the yaw unwrapped continuously from the start's.
    pub rpy: [f64; 3],
}

fn attitude_of(rpy: [f64; 3]) -> UnitQuaternion<f64> {
    UnitQuaternion::from_euler_angles(rpy[0], rpy[1], rpy[2])
}

/// `a` moved by whole turns next to `reference`.
fn unwrap_near(a: f64, reference: f64) -> f64 {
    let tau = std::f64::consts::TAU;
    a - tau * ((a - reference) / tau).round()
}

/// The weighted Gram matrix of the columns' shapes, `∫ w s_a s_b dξ` (block diagonal per
/// joint), by 10-point Gauss–Legendre (exact to degree 19).
fn gram(columns: &[Column], weights: &[f64]) -> DMatrix<f64> {
    const X: [f64; 5] = [
        0.148_874_338_981_631_2,
        0.433_395_394_129_247_2,
        0.679_409_568_299_024_4,
        0.865_063_366_688_984_5,
        0.973_906_528_517_171_7,
    ];
    const W: [f64; 5] = [
        0.295_524_224_714_752_9,
        0.269_266_719_309_996_4,
        0.219_086_362_515_982,
        0.149_451_349_150_580_6,
        0.066_671_344_308_688_1,
    ];
    let m = columns.len();
    let mut g = DMatrix::zeros(m, m);
    for a in 0..m {
        for b in 0..m {
            if columns[a].joint != columns[b].joint {
                continue;
            }
            let mut sum = 0.0;
            for (x, w) in X.iter().zip(W) {
                for xi in [0.5 * (1.0 - x), 0.5 * (1.0 + x)] {
                    sum += 0.5 * w * columns[a].shape.eval(xi) * columns[b].shape.eval(xi);
                }
            }
            g[(a, b)] = sum * weights[columns[a].joint];
        }
    }
    g
}

/// Plans `spec` for `robot`, or says why not.
pub fn plan_general(robot: &Robot, spec: &GeneralSpec) -> Result<GeneralPlan, Refusal> {
    let n = robot.n_joints();
    check(robot, spec)?;
    let mut map = MomentumMap::new(robot).map_err(Refusal::Model)?;
    let locked: Vec<bool> = robot.joints().map(|j| j.lock).collect();
    let limits: Vec<Option<[f64; 2]>> = robot.joints().map(|j| j.limits).collect();
    let moves = (0..n).any(|k| spec.free[k] || spec.q_final[k] != spec.q_start[k])
        || spec.attitude_final != spec.attitude_start;
    let mut columns = Vec::new();
    for k in (0..n).filter(|&k| !locked[k]) {
        if moves {
            columns.extend((0..spec.terms as usize).map(|t| Column::new(k, shape(t))));
        }
        if spec.free[k] {
            columns.push(Column::new(k, rest_to_rest()));
        }
    }
    let start = attitude_of(spec.attitude_start);
    let target = attitude_of(spec.attitude_final);
    let mut weights = vec![1.0; n];
    let mut x = DVector::zeros(columns.len());
    let mut iterations = 0;
    let mut integrator = attitude::Integrator::new(&mut map, n);
    let mut steps = attitude::Integrator::first_steps();
    let (outcome, paths) = 'rounds: {
        let mut raises = vec![0; n];
        loop {
            let l = gram(&columns, &weights)
                .cholesky()
                .ok_or_else(|| Refusal::Model("the path's weight matrix is singular".into()))?
                .l();
            let mut solver = solve::Solver {
                integrator,
                problem: solve::Problem {
                    q_start: &spec.q_start,
                    q_final: &spec.q_final,
                    columns: &columns,
                    l,
                    start,
                },
                steps,
                iterations: 0,
            };
            let model = |e: String| Refusal::Model(e);
            solver.refine_grid(&x).map_err(model)?;
            let mut outcome = solver
                .solve_with_continuation(x.clone(), &target)
                .map_err(model)?;
            // the grid at the solution, and the solution on it
            solver.refine_grid(&outcome.x).map_err(model)?;
            if outcome.converged {
                outcome = solver.solve(outcome.x.clone(), &target).map_err(model)?;
            }
            iterations += solver.iterations;
            let paths_of = |x: &DVector<f64>| {
                JointPaths::new(&spec.q_start, &spec.q_final, &columns, x.as_slice())
            };
            let crossing = |paths: &JointPaths| {
                (0..n).find_map(|k| {
                    let [lo, hi] = limits[k]?;
                    let range = paths.q[k].range_on(0.0, 1.0);
                    (range.0 < lo - 1e-12 || range.1 > hi + 1e-12).then_some((k, range, [lo, hi]))
                })
            };
            let final_paths = paths_of(&outcome.x);
            if !outcome.converged {
                steps = solver.steps;
                integrator = solver.integrator;
                break 'rounds (outcome, final_paths);
            }
            match crossing(&final_paths) {
                None => {
                    // the minimum-norm refinement, kept if it stays within the limits
                    solver.iterations = 0;
                    let refined = solver
                        .minimize_norm(outcome.clone(), &target)
                        .map_err(model)?;
                    iterations += solver.iterations;
                    steps = solver.steps;
                    integrator = solver.integrator;
                    let refined_paths = paths_of(&refined.x);
                    break 'rounds if refined.converged && crossing(&refined_paths).is_none() {
                        (refined, refined_paths)
                    } else {
                        (outcome, final_paths)
                    };
                }
                Some((joint, range, limits)) => {
                    steps = solver.steps;
                    integrator = solver.integrator;
                    raises[joint] += 1;
                    if raises[joint] > LIMIT_ROUNDS {
                        return Err(Refusal::LimitsCannotBeKept {
                            joint,
                            range,
                            limits,
                        });
                    }
                    weights[joint] *= LIMIT_WEIGHT_FACTOR;
                    // from the solution, with this joint's deviation taken out
                    x = outcome.x;
                    for (value, column) in x.iter_mut().zip(&columns) {
                        if column.joint == joint {
                            *value = 0.0;
                        }
                    }
                }
            }
        }
    };
    let sigma_min = outcome.singular_values[2.min(outcome.singular_values.len() - 1)];
    if !outcome.converged {
        // the residual to the target itself (a continuation may have stopped short of it)
        let end = integrator
            .extrapolated_attitude(&paths, start, steps)
            .map_err(Refusal::Model)?;
        return Err(Refusal::Unreachable {
            residual: (target.inverse() * end).angle(),
            sigma_min,
            iterations,
        });
    }
    let end = integrator
        .extrapolated_attitude(&paths, start, steps)
        .map_err(Refusal::Model)?;
    let residual = (target.inverse() * end).angle();
    if residual > MAX_RESIDUAL {
        return Err(Refusal::Unreachable {
            residual,
            sigma_min,
            iterations,
        });
    }
    // the nodes for sampling on four times the grid (unextrapolated, their error 1/256 of its)
    let trajectory = integrator
        .trajectory(&paths, start, 4 * steps)
        .map_err(Refusal::Model)?;
    let (t_min, limiting) =
        voltage::shortest_duration(robot, &mut map, &paths, spec.v_max).map_err(Refusal::Model)?;
    if let Some(joint) = limiting.filter(|_| spec.duration < t_min) {
        return Err(Refusal::TooFast {
            duration: spec.duration,
            t_min,
            joint,
            v_max: spec.v_max,
        });
    }
    let mut yaw = Vec::with_capacity(trajectory.quaternions.len());
    let mut previous = spec.attitude_start[2];
    for q in &trajectory.quaternions {
        let (_, _, y) =
            UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(q[0], q[1], q[2], q[3]))
                .euler_angles();
        previous = unwrap_near(y, previous);
        yaw.push(previous);
    }
    let ends: Vec<[f64; 2]> = (0..n)
        .map(|k| {
            let end = if spec.free[k] {
                paths.q[k].eval(1.0)
            } else {
                spec.q_final[k]
            };
            [spec.q_start[k], end]
        })
        .collect();
    let s = &outcome.singular_values;
    let report = Report {
        residual,
        iterations,
        singular_values: [s[0], s[1], s[2]],
        t_min,
        steps: 4 * steps,
        q_final: ends.iter().map(|e| e[1]).collect(),
    };
    Ok(GeneralPlan {
        t_start: spec.t_start,
        duration: spec.duration,
        paths: paths.q,
        ends,
        trajectory,
        yaw,
        report,
    })
}

fn check(robot: &Robot, spec: &GeneralSpec) -> Result<(), Refusal> {
    let n = robot.n_joints();
    if spec.q_start.len() != n || spec.q_final.len() != n || spec.free.len() != n {
        return Err(Refusal::Model(format!(
            "the plan needs {n} start and final joint angles"
        )));
    }
    for (what, values) in [
        ("t_start", &[spec.t_start][..]),
        ("attitude_start", &spec.attitude_start[..]),
        ("attitude_final", &spec.attitude_final[..]),
        ("q_start", &spec.q_start[..]),
        ("q_final", &spec.q_final[..]),
    ] {
        if !values.iter().all(|v| v.is_finite()) {
            return Err(Refusal::NotFinite(what));
        }
    }
    if !usize::try_from(spec.terms).is_ok_and(|t| TERMS.contains(&t)) {
        return Err(Refusal::Terms(spec.terms));
    }
    if !(spec.duration.is_finite() && spec.duration > 0.0) {
        return Err(Refusal::Duration(spec.duration));
    }
    if !(spec.v_max.is_finite() && spec.v_max > 0.0) {
        return Err(Refusal::VMax(spec.v_max));
    }
    for (k, joint) in robot.joints().enumerate() {
        if joint.lock && (spec.free[k] || spec.q_final[k] != spec.q_start[k]) {
            return Err(Refusal::LockedJointMoves(k));
        }
        if let Some(limits) = joint.limits {
            let ends = [("start", spec.q_start[k]), ("final", spec.q_final[k])];
            for (end, value) in ends.into_iter().take(if spec.free[k] { 1 } else { 2 }) {
                if value < limits[0] || value > limits[1] {
                    return Err(Refusal::OutsideLimits {
                        joint: k,
                        end,
                        value,
                        limits,
                    });
                }
            }
        }
    }
    Ok(())
}

impl GeneralPlan {
    pub fn report(&self) -> &Report {
        &self.report
    }

    pub fn new_sample(&self) -> GeneralSample {
        GeneralSample {
            joints: vec![[0.0; 5]; self.paths.len()],
            ..GeneralSample::default()
        }
    }

    /// The references at time `t`, closed form (polynomials and the stored attitude nodes);
    /// does not allocate.
    pub fn sample_into(&self, t: f64, out: &mut GeneralSample) {
        let s = time_law(t, self.t_start, self.duration);
        let at_rest = match s[0] {
            0.0 => Some(0),
            1.0 => Some(1),
            _ => None,
        };
        for ((path, ends), joint) in self.paths.iter().zip(&self.ends).zip(out.joints.iter_mut()) {
            *joint = match at_rest {
                Some(end) => [ends[end], 0.0, 0.0, 0.0, 0.0],
                None => chain(&path.derivatives(s[0]), &s),
            };
        }
        let q = self.trajectory.attitude(s[0]);
        out.quaternion = q;
        let (roll, pitch, yaw) =
            UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(q[0], q[1], q[2], q[3]))
                .euler_angles();
        let steps = self.yaw.len() - 1;
        let node = ((s[0] * steps as f64).round() as usize).min(steps);
        out.rpy = [roll, pitch, unwrap_near(yaw, self.yaw[node])];
    }

    /// One line for the initialization log.
    pub fn summary(&self) -> String {
        let r = &self.report;
        format!(
            "general plan: final attitude error {:.3e} rad after {} Gauss-Newton iterations, \
             singular values of the attitude Jacobian {:.3e} {:.3e} {:.3e}, T_min {:.6} s, {} \
             integration steps",
            r.residual,
            r.iterations,
            r.singular_values[0],
            r.singular_values[1],
            r.singular_values[2],
            r.t_min,
            r.steps
        )
    }
}

#[cfg(test)]
mod tests;
