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
    let q_final = q_start.iter().zip(dq.iter().chain(std::iter::repeat(&0.0))).map(|(a, b)| a + b).collect();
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

#[test]
fn explore() {
    let robot = servicer();
    let spec = spec_for(&robot, [0.03, -0.04, 0.05], &[0.3, -0.2, 0.4, 0.0, 0.2, 0.1, -0.1]);
    let t = Instant::now();
    let plan = plan_general(&robot, &spec);
    match &plan {
        Ok(p) => println!("{} in {:?}", p.summary(), t.elapsed()),
        Err(e) => println!("{e:?} in {:?}", t.elapsed()),
    }
    let robot = paper();
    let mut spec = spec_for(&robot, [0.0, 0.0, 5f64.to_radians()], &[0.5235987755982988, 0.5235987755982988, -0.6981317007977318, -0.6981317007977318 + 0.0]);
    spec.duration = 10.0;
    spec.v_max = 24.0;
    let t = Instant::now();
    let plan = plan_general(&robot, &spec);
    match &plan {
        Ok(p) => println!("{} in {:?}", p.summary(), t.elapsed()),
        Err(e) => println!("{e:?} in {:?}", t.elapsed()),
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
    let columns: Vec<Column> = (0..n).flat_map(|k| (0..2).map(move |t| Column::new(k, shape(t)))).collect();
    let x: Vec<f64> = (0..columns.len()).map(|i| 0.1 * ((i * 7 % 5) as f64 - 2.0)).collect();
    let mut map = MomentumMap::new(&robot).unwrap();
    let mut integrator = attitude::Integrator::new(&mut map, n);
    let start = attitude_of([0.1, -0.2, 0.3]);
    let steps = 512;
    let paths = JointPaths::new(&spec.q_start, &spec.q_final, &columns, &x);
    let (end, jac) = integrator.final_attitude(&paths, start, steps, Some(&columns)).unwrap();
    let jac = jac.unwrap();
    let h = 1e-6;
    let mut worst = 0.0f64;
    for c in 0..columns.len() {
        let mut at = |s: f64| {
            let mut y = x.clone();
            y[c] += s;
            let paths = JointPaths::new(&spec.q_start, &spec.q_final, &columns, &y);
            let (e, _) = integrator.final_attitude(&paths, start, steps, None).unwrap();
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

#[test]
fn timing_probe() {
    let robot = servicer();
    let n = robot.n_joints();
    let spec = spec_for(&robot, [0.0; 3], &[0.3, -0.2, 0.4, 0.0, 0.2, 0.1, -0.1]);
    let columns: Vec<Column> = (0..n).flat_map(|k| (0..3).map(move |t| Column::new(k, shape(t)))).collect();
    let x: Vec<f64> = (0..columns.len()).map(|i| 0.1 * ((i * 7 % 5) as f64 - 2.0)).collect();
    let mut map = MomentumMap::new(&robot).unwrap();
    let mut integrator = attitude::Integrator::new(&mut map, n);
    let start = attitude_of([0.1, -0.2, 0.3]);
    let paths = JointPaths::new(&spec.q_start, &spec.q_final, &columns, &x);
    let mut previous = None;
    for steps in [32, 64, 128, 256, 512, 1024, 2048, 4096] {
        let t = Instant::now();
        let (end, _) = integrator.final_attitude(&paths, start, steps, None).unwrap();
        let plain = t.elapsed();
        let t = Instant::now();
        let _ = integrator.final_attitude(&paths, start, steps, Some(&columns)).unwrap();
        let jac = t.elapsed();
        let diff = previous.map(|p: UnitQuaternion<f64>| p.angle_to(&end));
        println!("{steps}: plain {plain:?} jacobian {jac:?} change {diff:?}");
        previous = Some(end);
    }
}
