//! Tests of stepping across communication points: held inputs answer from the dense output of
//! the integrator's current step, a change ends that step exactly at the communication point,
//! and a state saved inside a step continues bit for bit.

use super::{DEG, Q_PAPER, base, feedforward_only, simulator};
use crate::dynamics::*;
use crate::robot::tests::paper;

/// Voltages piecewise constant on 50 ms intervals (bit-identical within one).
fn schedule(k: usize, t: f64) -> f64 {
    let interval = (t / 0.05 + 1e-9).floor();
    3.0 * (0.7 * interval + k as f64).sin()
}

/// 0.5 s of the paper robot under [`schedule`] at 1 ms communication steps, with tolerance
/// `rtol` (`atol` 1e-2 of it): the joint angles and base attitude at every communication
/// point, and the right-hand sides evaluated. `landing`: every other step perturbs one
/// voltage by an ulp, so that no input is ever held and every step lands on the
/// communication point (as before stepping across).
fn voltage_run(rtol: f64, landing: bool) -> (Vec<[f64; 5]>, u32) {
    let params = paper();
    let tol = Tolerance {
        rtol,
        atol: 1e-2 * rtol,
    };
    let mut sim = Simulator::new(&params, Drive::Voltage, ServoGains::default(), tol).unwrap();
    let mut state = sim
        .initial_state(&base(0.0, 0.0, 0.0), &Q_PAPER, &[0.0; 4])
        .unwrap();
    let mut inputs = Inputs::zeros(4);
    let (mut points, mut rhs) = (Vec::new(), 0);
    let dt = 1e-3;
    for step in 0..500 {
        let t = step as f64 * dt;
        for k in 0..4 {
            inputs.voltage[k] = schedule(k, t);
        }
        if landing && step % 2 == 1 {
            inputs.voltage[0] = inputs.voltage[0].next_up();
        }
        sim.advance(&mut state, t, dt, &inputs).unwrap();
        rhs += sim.last_advance_stats().rhs_evaluations;
        let out = sim.outputs(&state, &inputs).unwrap();
        let q = |k: usize| out.joints[k].q;
        points.push([q(0), q(1), q(2), q(3), out.base_theta]);
    }
    (points, rhs)
}

fn worst_difference(a: &[[f64; 5]], b: &[[f64; 5]]) -> f64 {
    a.iter()
        .zip(b)
        .flat_map(|(p, q)| p.iter().zip(q).map(|(x, y)| (x - y).abs()))
        .fold(0.0, f64::max)
}

/// Held voltages cost a fraction of a step per millisecond, and the states answered from the
/// dense output (and those the changes restart from) are as accurate as landing on every
/// communication point.
#[test]
fn held_inputs_step_across_communication_points() {
    let (reference, _) = voltage_run(1e-14, true);
    let (across, rhs_across) = voltage_run(1e-10, false);
    let (landing, rhs_landing) = voltage_run(1e-10, true);
    let (e_across, e_landing) = (
        worst_difference(&across, &reference),
        worst_difference(&landing, &reference),
    );
    println!(
        "across: {:.2} RHS/ms, max error {e_across:.2e} rad; landing: {:.2} RHS/ms, {e_landing:.2e} rad; moved {:.2e} rad",
        rhs_across as f64 / 500.0,
        rhs_landing as f64 / 500.0,
        across[499][0] - Q_PAPER[0]
    );
    assert!(
        (across[499][0] - Q_PAPER[0]).abs() > 0.01 * DEG,
        "the robot must move"
    );
    assert!(rhs_across * 4 < rhs_landing);
    assert!(e_across < 1e-9 && e_across < 10.0 * e_landing.max(1e-12));
}

/// The paper robot at rest and references for a cubic motion from there.
fn servo_state(sim: &mut Simulator) -> (State, Inputs) {
    let state = sim
        .initial_state(&base(0.1, 0.0, 0.2), &Q_PAPER, &[0.0; 4])
        .unwrap();
    let mut inputs = Inputs::zeros(4);
    inputs.q_ref.copy_from_slice(&Q_PAPER);
    inputs
        .dddq_ref
        .copy_from_slice(&[1.8e-3, -1.2e-3, 0.9e-3, 1.5e-3]);
    (state, inputs)
}

/// `steps` 1 ms steps from step `from`, held inputs but for a voltage change at step 40 and
/// new references at step 70 (servo).
fn run(sim: &mut Simulator, state: &mut State, inputs: &mut Inputs, from: usize, steps: usize) {
    for step in from..from + steps {
        if step == 40 {
            inputs.voltage[1] = 0.2;
        }
        if step == 70 {
            inputs.q_ref[0] += 1e-3;
            inputs.age = 0.0;
        }
        sim.advance(state, step as f64 * 1e-3, 1e-3, inputs)
            .unwrap();
        inputs.age += 1e-3;
    }
}

/// A state saved inside a step (serialized and restored into a fresh simulator, as an FMU
/// state is) continues bit for bit, through held inputs and changes.
#[test]
fn a_state_saved_inside_a_step_continues_bit_identically() {
    let params = paper();
    for drive in [Drive::Voltage, Drive::Servo] {
        let mut sim = simulator(&params, drive);
        let (mut state, mut inputs) = servo_state(&mut sim);
        inputs.voltage.copy_from_slice(&[0.3, -0.2, 0.1, 0.25]);
        run(&mut sim, &mut state, &mut inputs, 0, 27);
        assert!(
            state.elapsed < state.step.h,
            "{drive:?}: the state must lie inside a step"
        );
        let saved = postcard::to_allocvec(&state).unwrap();
        let saved_inputs = inputs.clone();
        run(&mut sim, &mut state, &mut inputs, 27, 100);

        let mut fresh = simulator(&params, drive);
        let mut restored: State = postcard::from_bytes(&saved).unwrap();
        let mut inputs = saved_inputs;
        fresh.check_state(&restored).unwrap();
        run(&mut fresh, &mut restored, &mut inputs, 27, 100);
        let bits = |s: &State| s.x.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&restored), bits(&state), "{drive:?}: replay differs");
        assert_eq!(restored, state);
    }
}

/// Held servo references (sampled once, `age` advancing) step across too, at most
/// [`SEGMENT`](crate::dynamics::servo::SEGMENT) at a time: the outputs at the communication points
/// follow the exact reference motion (pure feedforward on the exact model).
#[test]
fn held_servo_references_step_across() {
    let params = paper();
    let gains = feedforward_only();
    let mut sim = Simulator::new(&params, Drive::Servo, gains, Tolerance::default()).unwrap();
    let (mut state, mut inputs) = servo_state(&mut sim);
    let jerk = inputs.dddq_ref.clone();
    let (mut worst, mut rhs) = (0.0f64, 0);
    let dt = 1e-3;
    for step in 0..1000 {
        let t = step as f64 * dt;
        sim.advance(&mut state, t, dt, &inputs).unwrap();
        rhs += sim.last_advance_stats().rhs_evaluations;
        inputs.age += dt;
        let out = sim.outputs(&state, &inputs).unwrap();
        let t = t + dt;
        for k in 0..4 {
            let q_ref = Q_PAPER[k] + jerk[k] * t * t * t / 6.0;
            worst = worst.max((out.joints[k].q - q_ref).abs());
        }
    }
    println!(
        "held servo references: {:.2} RHS/ms, max error {worst:.2e} rad",
        rhs as f64 / 1000.0
    );
    assert!(rhs < 3 * 1000);
    assert!(worst < 1e-13, "{worst:e}");
}
