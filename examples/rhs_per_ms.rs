//! Right-hand-side evaluations per millisecond of `Simulator::advance` at 1 ms communication
//! steps over 1 s of the paper robot: voltage drive with held voltages, with new voltages every
//! step, and the servo with new references every step (a quintic), and the error of the joint
//! angles and base attitude at the end against the same run at rtol 1e-13.

use spacerobot_fmu::dynamics::{BasePose, Drive, Inputs, ServoGains, Simulator, Tolerance};
use spacerobot_fmu::robot::description::{load, shipped};

/// `(RHS per ms, [q; base_theta] at the end)`.
fn run(drive: Drive, new_inputs: bool, rtol: f64) -> (f64, Vec<f64>) {
    let robot = load(&shipped("paper.toml")).unwrap().robot;
    let tol = Tolerance {
        rtol,
        ..Tolerance::default()
    };
    let mut sim = Simulator::new(&robot, drive, ServoGains::default(), tol).unwrap();
    let q0: Vec<f64> = robot.joints().map(|j| j.q0).collect();
    let n = q0.len();
    let mut state = sim
        .initial_state(&BasePose::default(), &q0, &vec![0.0; n])
        .unwrap();
    let mut inputs = Inputs::zeros(n);
    inputs.q_ref.copy_from_slice(&q0);
    inputs.voltage.iter_mut().for_each(|v| *v = 2.0);
    let (steps, dt) = (1000, 1e-3);
    let mut rhs = 0u64;
    for step in 0..steps {
        let t = step as f64 * dt;
        if new_inputs {
            for (k, &q) in q0.iter().enumerate() {
                inputs.voltage[k] = 2.0 * (3.0 * t + k as f64).sin();
                // a quintic rest-to-rest motion of 0.2 rad over 1 s, and its derivatives
                let s = t;
                let p = s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
                let v = 30.0 * s * s * (1.0 - s) * (1.0 - s);
                let a = 60.0 * s * (1.0 - s) * (1.0 - 2.0 * s);
                let j = 60.0 * (1.0 - 6.0 * s + 6.0 * s * s);
                inputs.q_ref[k] = q + 0.2 * p;
                inputs.dq_ref[k] = 0.2 * v;
                inputs.ddq_ref[k] = 0.2 * a;
                inputs.dddq_ref[k] = 0.2 * j;
            }
            inputs.age = 0.0;
        }
        sim.advance(&mut state, t, dt, &inputs).unwrap();
        rhs += u64::from(sim.last_advance_stats().rhs_evaluations);
        inputs.age += dt;
    }
    let out = sim.outputs(&state, &inputs).unwrap();
    let mut end: Vec<f64> = out.joints.iter().map(|j| j.q).collect();
    end.push(out.base_theta);
    (rhs as f64 / steps as f64, end)
}

fn main() {
    for (name, drive, new_inputs) in [
        ("voltage held", Drive::Voltage, false),
        ("voltage new", Drive::Voltage, true),
        ("servo new", Drive::Servo, true),
    ] {
        let (per_ms, end) = run(drive, new_inputs, 1e-10);
        let (_, reference) = run(drive, new_inputs, 1e-13);
        let error = end
            .iter()
            .zip(&reference)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        println!("{name}: {per_ms:.2} RHS/ms, error vs rtol 1e-13: {error:.1e} rad");
    }
}
