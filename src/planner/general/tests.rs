//! Tests of the general planner against independent computations.

use std::time::Instant;

use super::*;
use crate::robot::description::{load, shipped};

fn servicer() -> Robot {
    load(&shipped("example3d.toml")).unwrap().robot
}

fn paper() -> Robot {
    load(&shipped("paper.toml")).unwrap().robot
}

pub(super) fn spec_for(robot: &Robot, attitude_final: [f64; 3], dq: &[f64]) -> GeneralSpec {
    let q_start: Vec<f64> = robot.joints().map(|j| j.q0).collect();
    let q_final = q_start
        .iter()
        .zip(dq.iter().chain(std::iter::repeat(&0.0)))
        .map(|(a, b)| a + b)
        .collect();
    GeneralSpec {
        t_start: 0.0,
        duration: 20.0,
        terms: 3,
        attitude_start: [0.0; 3],
        attitude_final,
        q_start,
        q_final,
        free: vec![false; robot.n_joints()],
        v_max: 48.0,
    }
}

/// The Jacobian of the final attitude (variational equation on the exact momentum-map
/// derivatives) against central differences of the integrated attitude, on the Servicer with
/// its rotors and gears.
#[test]
fn attitude_jacobian_matches_central_differences() {
    let robot = servicer();
    let n = robot.n_joints();
    let spec = spec_for(&robot, [0.0; 3], &[0.3, -0.2, 0.4, 0.0, 0.2, 0.1, -0.1]);
    let columns: Vec<Column> = (0..n)
        .flat_map(|k| (0..2).map(move |t| Column::new(k, shape(t))))
        .collect();
    let x: Vec<f64> = (0..columns.len())
        .map(|i| 0.1 * ((i * 7 % 5) as f64 - 2.0))
        .collect();
    let mut map = MomentumMap::new(&robot).unwrap();
    let mut integrator = attitude::Integrator::new(&mut map, n);
    let start = attitude_of([0.1, -0.2, 0.3]);
    let steps = 512;
    let paths = JointPaths::new(&spec.q_start, &spec.q_final, &columns, &x);
    let (end, jac) = integrator
        .final_attitude(&paths, start, steps, Some(&columns))
        .unwrap();
    let jac = jac.unwrap();
    let h = 1e-6;
    let mut worst = 0.0f64;
    for c in 0..columns.len() {
        let mut at = |s: f64| {
            let mut y = x.clone();
            y[c] += s;
            let paths = JointPaths::new(&spec.q_start, &spec.q_final, &columns, &y);
            let (e, _) = integrator
                .final_attitude(&paths, start, steps, None)
                .unwrap();
            (end.inverse() * e).scaled_axis()
        };
        let fd = (at(h) - at(-h)) / (2.0 * h);
        for r in 0..3 {
            worst = worst.max((fd[r] - jac[(r, c)]).abs());
        }
    }
    let scale = jac.abs().max();
    assert!(worst < 1e-4 * scale, "worst {worst:e} of {scale:e}");
    println!("jacobian: worst {worst:e} of {scale:e}");
}

/// The Servicer's grapple arm and tool arm moving while the base turns by `angle` about a
/// non-principal axis.
pub(super) fn servicer_spec(robot: &Robot, angle: f64) -> GeneralSpec {
    let axis = nalgebra::Unit::new_normalize(nalgebra::Vector3::new(1.0, 2.0, 2.0));
    let (roll, pitch, yaw) = UnitQuaternion::from_axis_angle(&axis, angle).euler_angles();
    spec_for(
        robot,
        [roll, pitch, yaw],
        &[0.3, -0.2, 0.4, 0.0, 0.2, 0.1, -0.1],
    )
}

fn sample_finite(s: &GeneralSample) -> bool {
    s.joints
        .iter()
        .flatten()
        .chain(&s.quaternion)
        .chain(&s.rpy)
        .all(|v| v.is_finite())
}

/// The plan's own references, sampled in time and run through the momentum map with classical
/// RK4 on the quaternion (an integration in t, independent of the planner's in ξ), end on the
/// target; the plan's sampled attitude agrees along the way.
#[test]
fn servicer_references_turn_the_base_onto_a_3d_target() {
    let robot = servicer();
    let spec = servicer_spec(&robot, 4f64.to_radians());
    let start = Instant::now();
    let plan = plan_general(&robot, &spec).unwrap();
    println!("{} in {:?}", plan.summary(), start.elapsed());
    assert!(plan.report().residual <= MAX_RESIDUAL);
    let mut map = MomentumMap::new(&robot).unwrap();
    let mut sample = plan.new_sample();
    let n = robot.n_joints();
    let mut rate = |t: f64, sample: &mut GeneralSample| {
        plan.sample_into(t, sample);
        let q: Vec<f64> = sample.joints.iter().map(|j| j[0]).collect();
        let dq: Vec<f64> = sample.joints.iter().map(|j| j[1]).collect();
        let w = map.base_twist(&q, &dq).unwrap();
        nalgebra::Vector3::new(w[0], w[1], w[2])
    };
    let mut attitude = attitude_of(spec.attitude_start);
    let steps = 4000;
    let h = spec.duration / f64::from(steps);
    let mut worst_along = 0.0f64;
    for i in 0..steps {
        let t = f64::from(i) * h;
        let quat = |q: &UnitQuaternion<f64>, w: nalgebra::Vector3<f64>| {
            q.quaternion() * nalgebra::Quaternion::from_imag(w) * 0.5
        };
        let k1 = quat(&attitude, rate(t, &mut sample));
        let a2 = UnitQuaternion::new_normalize(attitude.quaternion() + k1 * (0.5 * h));
        let k2 = quat(&a2, rate(t + 0.5 * h, &mut sample));
        let a3 = UnitQuaternion::new_normalize(attitude.quaternion() + k2 * (0.5 * h));
        let k3 = quat(&a3, rate(t + 0.5 * h, &mut sample));
        let a4 = UnitQuaternion::new_normalize(attitude.quaternion() + k3 * h);
        let k4 = quat(&a4, rate(t + h, &mut sample));
        attitude = UnitQuaternion::new_normalize(
            attitude.quaternion() + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0),
        );
        plan.sample_into(t + h, &mut sample);
        let [w, x, y, z] = sample.quaternion;
        let planned = UnitQuaternion::new_normalize(nalgebra::Quaternion::new(w, x, y, z));
        worst_along = worst_along.max(planned.angle_to(&attitude));
    }
    let target = attitude_of(spec.attitude_final);
    let miss = attitude.angle_to(&target);
    println!("RK4 in time: miss {miss:e} rad, plan vs RK4 along the motion {worst_along:e} rad");
    assert!(miss < 1e-9, "{miss:e}");
    assert!(worst_along < 1e-9, "{worst_along:e}");
    assert_eq!(n, sample.joints.len());
}

/// On the paper robot the general method reaches the target of planning model 2 (its exact
/// rotation of the paper's polynomials) with the same start and final joint angles.
#[test]
fn paper_robot_general_method_reaches_model_2s_target() {
    use crate::planner::{ArmSpec, PlanSpec, PlanningModel, plan};
    let robot = paper();
    let deg = |a: [f64; 2]| a.map(f64::to_radians);
    let arm = |start, end| ArmSpec {
        theta_start: deg(start),
        theta_final: deg(end),
        b4: None,
        share: None,
    };
    let base_final = 5f64.to_radians();
    let spec2 = PlanSpec {
        model: PlanningModel::Exact,
        t_start: 0.0,
        duration: 20.0,
        base_theta_start: 0.0,
        base_theta_final: base_final,
        arms: vec![
            arm([0.0, 30.0], [30.0, 60.0]),
            arm([180.0, 150.0], [140.0, 100.0]),
        ],
    };
    let model2 = plan(&robot, &spec2).unwrap();
    let q = |t1: f64, t2: f64, base: f64| [t1 - base, t2 - t1];
    let mut q_final = Vec::new();
    for a in &spec2.arms {
        q_final.extend(q(a.theta_final[0], a.theta_final[1], base_final));
    }
    let mut spec = spec_for(&robot, [0.0, 0.0, base_final], &[]);
    spec.q_final = q_final;
    spec.v_max = 24.0;
    let start = Instant::now();
    let general = plan_general(&robot, &spec).unwrap();
    println!("{} in {:?}", general.summary(), start.elapsed());
    let mut sample = general.new_sample();
    general.sample_into(spec.duration, &mut sample);
    let exact2 = model2.exact().unwrap().final_attitude();
    assert!((exact2 - base_final).abs() < 1e-8, "model 2: {exact2}");
    assert!(
        (sample.rpy[2] - base_final).abs() < 1e-8,
        "general: {}",
        sample.rpy[2]
    );
    assert!(sample.rpy[0].abs() < 1e-12 && sample.rpy[1].abs() < 1e-12);
    for (k, joint) in sample.joints.iter().enumerate() {
        assert!((joint[0] - spec.q_final[k]).abs() < 1e-12);
        assert!(
            joint[1..].iter().all(|v| v.abs() < 1e-12),
            "at rest at the end"
        );
    }
    // roll and pitch are not actuated on a planar robot
    assert!(general.report().singular_values[1] < 1e-12 * general.report().singular_values[0]);
}

/// The attitude does not depend on the motion's duration: 5, 10 and 20 s end on the same
/// attitude (the path is planned in ξ; the time law only stretches it).
#[test]
fn duration_does_not_change_the_final_attitude() {
    let robot = servicer();
    let ends: Vec<[f64; 4]> = [5.0, 10.0, 20.0]
        .iter()
        .map(|&duration| {
            let mut spec = servicer_spec(&robot, 2f64.to_radians());
            spec.duration = duration;
            spec.v_max = 1e4;
            let plan = plan_general(&robot, &spec).unwrap();
            let mut s = plan.new_sample();
            plan.sample_into(duration + 1.0, &mut s);
            s.quaternion
        })
        .collect();
    for e in &ends[1..] {
        let d = e
            .iter()
            .zip(&ends[0])
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(d < 1e-10, "{ends:?}");
    }
}

/// `T_min` against a brute-force scan: the peak feedforward voltage over a dense grid of the
/// motion (torque rate by central differences in time) crosses `V_max` at `T_min`.
#[test]
fn t_min_is_where_the_peak_feedforward_voltage_reaches_v_max() {
    let robot = servicer();
    let mut spec = servicer_spec(&robot, 2f64.to_radians());
    spec.duration = 100.0;
    let plan = plan_general(&robot, &spec).unwrap();
    let t_min = plan.report().t_min;
    let n = robot.n_joints();
    let mut map = MomentumMap::new(&robot).unwrap();
    let motors: Vec<_> = robot.joints().map(|j| j.motor.clone()).collect();
    let mut peak = |duration: f64| {
        let mut sample = plan.new_sample();
        let mut torque_at = |t: f64, sample: &mut GeneralSample| {
            let s = time_law(t, 0.0, duration);
            for (path, joint) in plan.paths.iter().zip(sample.joints.iter_mut()) {
                *joint = chain(&path.derivatives(s[0]), &s);
            }
            let col = |i: usize| sample.joints.iter().map(|j| j[i]).collect::<Vec<f64>>();
            let mut tau = vec![0.0; n];
            map.inverse_dynamics(&col(0), &col(1), &col(2), &mut tau)
                .unwrap();
            (tau, col(1), col(2))
        };
        let mut worst = 0.0f64;
        let points = 3000;
        for i in 1..points {
            let t = duration * f64::from(i) / f64::from(points);
            let dt = duration * 1e-5;
            let (tau, dq, ddq) = torque_at(t, &mut sample);
            let (plus, _, _) = torque_at(t + dt, &mut sample);
            let (minus, _, _) = torque_at(t - dt, &mut sample);
            for k in 0..n {
                let rate = (plus[k] - minus[k]) / (2.0 * dt);
                let v = crate::dynamics::feedforward_voltage(
                    &motors[k],
                    (tau[k], rate),
                    (dq[k], ddq[k]),
                );
                worst = worst.max(v.abs());
            }
        }
        worst
    };
    let (mut lo, mut hi) = (0.5 * t_min, 2.0 * t_min);
    assert!(peak(lo) > spec.v_max && peak(hi) < spec.v_max);
    for _ in 0..30 {
        let mid = 0.5 * (lo + hi);
        if peak(mid) > spec.v_max {
            lo = mid
        } else {
            hi = mid
        }
    }
    println!("T_min {t_min} s, scan {hi} s");
    assert!(
        (hi - t_min).abs() < 2e-3 * t_min,
        "T_min {t_min} vs scan {hi}"
    );
}

/// A joint whose limits the minimum-norm path crosses is kept inside them (checked on the
/// polynomial and on a dense sample), and the target is still reached.
#[test]
fn joint_limits_are_kept_on_paths_that_would_cross_them() {
    let mut robot = servicer();
    let spec = servicer_spec(&robot, 4f64.to_radians());
    let free_plan = plan_general(&robot, &spec).unwrap();
    // the joint that strays farthest beyond its straight range, given limits just outside that range
    let (k, excess) = (0..robot.n_joints())
        .map(|k| {
            let (lo, hi) = free_plan.paths[k].range_on(0.0, 1.0);
            let (a, b) = (
                spec.q_start[k].min(spec.q_final[k]),
                spec.q_start[k].max(spec.q_final[k]),
            );
            (k, (a - lo).max(hi - b))
        })
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .unwrap();
    assert!(
        excess > 1e-3,
        "the unconstrained path stays in its straight range"
    );
    let (a, b) = (
        spec.q_start[k].min(spec.q_final[k]),
        spec.q_start[k].max(spec.q_final[k]),
    );
    let limits = [a - 0.7 * excess, b + 0.7 * excess];
    let joint = robot
        .arms
        .iter_mut()
        .flat_map(|arm| arm.joints.iter_mut())
        .nth(k)
        .unwrap();
    joint.limits = Some(limits);
    let plan = plan_general(&robot, &spec).unwrap();
    let (lo, hi) = plan.paths[k].range_on(0.0, 1.0);
    assert!(
        lo >= limits[0] - 1e-12 && hi <= limits[1] + 1e-12,
        "{lo} {hi} in {limits:?}"
    );
    let mut s = plan.new_sample();
    for i in 0..=1000 {
        plan.sample_into(spec.duration * f64::from(i) / 1000.0, &mut s);
        assert!(s.joints[k][0] >= limits[0] - 1e-12 && s.joints[k][0] <= limits[1] + 1e-12);
    }
    assert!(plan.report().residual <= MAX_RESIDUAL);
    // limits no path keeps: every joint of the paper robot held to its straight range
    let mut robot = paper();
    let mut spec = spec_for(&robot, [0.0, 0.0, 0.2], &[0.3, 0.2, -0.3, 0.1]);
    spec.v_max = 24.0;
    for (k, joint) in robot
        .arms
        .iter_mut()
        .flat_map(|arm| arm.joints.iter_mut())
        .enumerate()
    {
        let (a, b) = (
            spec.q_start[k].min(spec.q_final[k]),
            spec.q_start[k].max(spec.q_final[k]),
        );
        joint.limits = Some([a - 1e-9, b + 1e-9]);
    }
    let refusal = plan_general(&robot, &spec).unwrap_err();
    let message = refusal.message(&|k| format!("joint {k}"), &|p| p.to_string());
    assert!(
        matches!(
            refusal,
            Refusal::LimitsCannotBeKept { .. } | Refusal::Unreachable { .. }
        ) && message.contains("free"),
        "{message}"
    );
}

/// Refusals: a roll target on a planar robot, a duration below `T_min`, a start outside a limit.
#[test]
fn unreachable_targets_short_durations_and_bad_starts_are_refused() {
    let robot = paper();
    let mut spec = spec_for(&robot, [0.1, 0.0, 0.0], &[0.3, 0.2, -0.3, 0.1]);
    spec.v_max = 24.0;
    match plan_general(&robot, &spec).unwrap_err() {
        Refusal::Unreachable {
            residual,
            sigma_min,
            ..
        } => {
            assert!(
                residual > 0.09 && sigma_min < 1e-12,
                "{residual} {sigma_min}"
            );
        }
        other => panic!("{other:?}"),
    }
    let robot = servicer();
    let mut spec = servicer_spec(&robot, 2f64.to_radians());
    spec.duration = 100.0;
    let t_min = plan_general(&robot, &spec).unwrap().report().t_min;
    spec.duration = 0.9 * t_min;
    let refusal = plan_general(&robot, &spec).unwrap_err();
    assert!(
        matches!(refusal, Refusal::TooFast { t_min: t, .. } if (t - t_min).abs() < 1e-9 * t_min),
        "{refusal:?}"
    );
    let message = refusal.message(&|k| format!("joint {k}"), &|p| p.to_string());
    assert!(
        message.contains("T_min") && message.contains(&format!("{t_min:.6}")),
        "{message}"
    );
    let mut limited = robot.clone();
    limited.arms[0].joints[1].limits = Some([0.0, 1.0]);
    assert!(matches!(
        plan_general(&limited, &spec),
        Err(Refusal::OutsideLimits {
            joint: 1,
            end: "start",
            ..
        })
    ));
}

/// Random targets, durations and term counts: a plan with finite references everywhere, or a
/// refusal; never NaN.
#[test]
fn fuzzed_specifications_plan_or_refuse_but_never_give_nan() {
    use rand::rngs::StdRng;
    use rand::{Rng, SeedableRng};
    let robot = servicer();
    let mut rng = StdRng::seed_from_u64(18);
    let (mut planned, mut refused) = (0, 0);
    for _ in 0..6 {
        let mut spec = servicer_spec(&robot, rng.random_range(-0.2..0.2));
        spec.terms = rng.random_range(2..=4);
        spec.duration = rng.random_range(0.5..40.0);
        for q in &mut spec.q_final {
            *q += rng.random_range(-0.3..0.3);
        }
        match plan_general(&robot, &spec) {
            Ok(plan) => {
                planned += 1;
                let mut s = plan.new_sample();
                for i in 0..=200 {
                    plan.sample_into(spec.duration * (f64::from(i) / 180.0 - 0.05), &mut s);
                    assert!(sample_finite(&s));
                }
            }
            Err(r) => {
                refused += 1;
                assert!(
                    !r.message(&|k| k.to_string(), &|p| p.to_string())
                        .contains("NaN"),
                    "{r:?}"
                );
            }
        }
    }
    println!("{planned} planned, {refused} refused");
}

/// The shipped Servicer's own `[planner]` scenario (the demo's) plans (its targets are FMU
/// settings, read by the models' loader).
#[test]
fn the_servicer_demo_scenario_plans() {
    let desc = crate::models::description::load(&shipped("example3d.toml")).unwrap();
    let p = desc.planner.as_ref().unwrap();
    let spec = GeneralSpec {
        t_start: p.t_start,
        duration: p.T,
        terms: p.terms,
        attitude_start: [0.0; 3],
        attitude_final: [p.base_roll_final, p.base_pitch_final, p.base_theta_final],
        q_start: desc.robot.joints().map(|j| j.q0).collect(),
        q_final: p.q_final.clone(),
        free: vec![false; desc.robot.n_joints()],
        v_max: desc.servo.V_max,
    };
    let start = Instant::now();
    let plan = plan_general(&desc.robot, &spec);
    match &plan {
        Ok(plan) => println!("{} in {:?}", plan.summary(), start.elapsed()),
        Err(r) => println!("{r:?}"),
    }
    assert!(plan.unwrap().report().residual <= MAX_RESIDUAL);
}
