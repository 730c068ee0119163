//! Tests of the servo drive written for the mutation run (`make mutants`): the reference
//! extrapolation against exact polynomials, and the feedforward with a snap reference.

use crate::dynamics::servo::{DEFAULT_REFERENCE_TOLERANCE, extrapolate};
use crate::dynamics::*;

/// A quartic in time, `q(t) = Σ c_i t^i`: its value and first three derivatives at `t`,
/// written out term by term (not as a Taylor series about another point).
fn quartic(c: [f64; 5], t: f64) -> (f64, f64, f64, f64) {
    let [c0, c1, c2, c3, c4] = c;
    (
        c0 + c1 * t + c2 * t.powi(2) + c3 * t.powi(3) + c4 * t.powi(4),
        c1 + 2.0 * c2 * t + 3.0 * c3 * t.powi(2) + 4.0 * c4 * t.powi(3),
        2.0 * c2 + 6.0 * c3 * t + 12.0 * c4 * t.powi(2),
        6.0 * c3 + 24.0 * c4 * t,
    )
}

/// The servo extrapolates its references with their first four derivatives: for a quartic
/// motion sampled at `t0` this is exact, so `(q, dq, ddq, dddq)` at `t0 + τ` must be the
/// quartic's own, for every joint and every term (each coefficient and τ of order one, so no
/// term hides below the others).
#[test]
fn extrapolation_is_exact_for_quartic_references() {
    let coefficients = [
        [0.3, -1.1, 0.7, 1.9, -0.8],
        [-2.0, 0.4, -1.3, 0.6, 1.7],
        [1.0, 0.0, 0.0, 0.0, 2.5],
    ];
    let t0 = 0.6;
    let mut inputs = Inputs::zeros(coefficients.len());
    for (k, &c) in coefficients.iter().enumerate() {
        let (q, dq, ddq, dddq) = quartic(c, t0);
        inputs.q_ref[k] = q;
        inputs.dq_ref[k] = dq;
        inputs.ddq_ref[k] = ddq;
        inputs.dddq_ref[k] = dddq;
        inputs.ddddq_ref[k] = 24.0 * c[4];
    }
    for (k, &c) in coefficients.iter().enumerate() {
        for tau in [0.0, 0.35, 1.3, -0.7] {
            let got = extrapolate(&inputs, k, tau);
            let want = quartic(c, t0 + tau);
            for (g, w) in [
                (got.0, want.0),
                (got.1, want.1),
                (got.2, want.2),
                (got.3, want.3),
            ] {
                assert!(
                    (g - w).abs() <= 1e-12 * (1.0 + w.abs()),
                    "joint {k}, τ = {tau}: extrapolated {got:?}, exact {want:?}"
                );
            }
        }
    }
}

/// A reference step of 20° on the mission shoulder from rest, the references held: the
/// position error is far beyond what the loop can slew, so the feedback current saturates at
/// its design bound `V_max / (L √kp)` (DESIGN: the current `V_max` can slew at the position
/// loop's bandwidth; 24 V / (0.5 H · 10 /s) = 4.8 A on the paper's motors). The motor current
/// must reach that bound and not exceed it by more than the feedforward's viscous part and
/// the current loop's lag (observed: 4.8056 A).
#[test]
fn a_reference_step_saturates_the_feedback_current_at_its_design_bound() {
    let params = crate::robot::tests::paper();
    let gains = ServoGains::default();
    let motor = &params.arms[0].joints[0].motor;
    let bound = gains.v_max / (motor.L * gains.kp.sqrt());
    let mut sim = super::simulator(&params, Drive::Servo);
    let q0 = [
        0.0,
        30f64.to_radians(),
        180f64.to_radians(),
        -30f64.to_radians(),
    ];
    let mut state = sim
        .initial_state(&super::base(0.0, 0.0, 0.0), &q0, &[0.0; 4])
        .unwrap();
    let mut inputs = Inputs::zeros(4);
    inputs.q_ref.copy_from_slice(&q0);
    inputs.q_ref[0] += 20f64.to_radians();
    let dt = 1e-2;
    let mut peak = 0.0f64;
    for i in 0..300 {
        sim.advance(&mut state, i as f64 * dt, dt, &inputs).unwrap();
        let out = sim.outputs(&state, &inputs).unwrap();
        peak = peak.max(out.joints[0].current.abs());
    }
    println!("20° step: peak current {peak:.6} A, design bound {bound:.6} A");
    assert!(
        peak > 0.99 * bound && peak < 1.005 * bound,
        "peak {peak} A, bound {bound} A"
    );
}

/// The error of the designed feedback loop from `e(0) = 1`, `e'(0) = e''(0) = 0`: the
/// computed torque makes `q̈ = u = −kd e' − kp e` at the commanded current, and the current
/// follows its command with the rate `p = kc + R/L` (from `L di/dt = V − R i − K N dq` and
/// the servo's `V = R i_d + K N dq + L (di_ff/dt + kc (i_d − i))`), so `e''' = p (u − e'')`.
/// Integrated by RK4 at 10 µs: `e(t)` at each of `times`.
fn designed_error(kp: f64, kd: f64, p: f64, times: &[f64]) -> Vec<f64> {
    let f = |y: [f64; 3]| [y[1], y[2], p * (-kd * y[1] - kp * y[0] - y[2])];
    let add =
        |y: [f64; 3], k: [f64; 3], s: f64| [y[0] + s * k[0], y[1] + s * k[1], y[2] + s * k[2]];
    let h = 1e-5;
    let (mut y, mut t) = ([1.0, 0.0, 0.0], 0.0);
    let mut out = Vec::new();
    for &target in times {
        while t < target - 0.5 * h {
            let k1 = f(y);
            let k2 = f(add(y, k1, 0.5 * h));
            let k3 = f(add(y, k2, 0.5 * h));
            let k4 = f(add(y, k3, h));
            for i in 0..3 {
                y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
            t += h;
        }
        out.push(y[0]);
    }
    out
}

/// Small offsets from held references on the paper robot with geared, viscous motors: every
/// joint's error must follow the designed loop (critically damped `kp = 100`, `kd = 20`
/// behind the current loop's lag; observed deviation 1.6e-5 of the offset), so a wrong gain,
/// gear or motor constant in the feedback path or the current loop shows. The offsets keep
/// the servo linear (no saturation).
#[test]
fn small_errors_decay_as_the_designed_feedback_loop() {
    let params = super::geared_paper();
    let gains = ServoGains::default();
    let motor = params.arms[0].joints[0].motor.clone();
    let p = gains.current_gain + motor.R / motor.L;
    let mut sim = super::simulator(&params, Drive::Servo);
    let q_ref = [
        0.0,
        30f64.to_radians(),
        180f64.to_radians(),
        -30f64.to_radians(),
    ];
    let e0 = [1e-5, -0.7e-5, 0.5e-5, -1.2e-5];
    let q0: Vec<f64> = (0..4).map(|k| q_ref[k] + e0[k]).collect();
    let mut state = sim
        .initial_state(&super::base(0.0, 0.0, 0.0), &q0, &[0.0; 4])
        .unwrap();
    let mut inputs = Inputs::zeros(4);
    inputs.q_ref.copy_from_slice(&q_ref);
    let times = [0.05, 0.1, 0.2, 0.4, 0.7];
    let want = designed_error(gains.kp, gains.kd, p, &times);
    // the largest voltage is the first: the whole feedback current is commanded at once
    let first = sim.outputs(&state, &inputs).unwrap();
    let mut peak_v = first
        .joints
        .iter()
        .map(|j| j.voltage.abs())
        .fold(0.0, f64::max);
    let (mut t, mut worst) = (0.0, 0.0f64);
    for (&target, &g) in times.iter().zip(&want) {
        sim.advance(&mut state, t, target - t, &inputs).unwrap();
        t = target;
        let out = sim.outputs(&state, &inputs).unwrap();
        for k in 0..4 {
            let ratio = (out.joints[k].q - q_ref[k]) / e0[k];
            worst = worst.max((ratio - g).abs());
            peak_v = peak_v.max(out.joints[k].voltage.abs());
        }
    }
    println!("designed loop {want:?}: worst deviation {worst:.2e} (of e0), peak |V| {peak_v:.3} V");
    assert!(peak_v < gains.v_max);
    assert!(
        worst < 1e-4,
        "the error leaves the designed response by {worst:e} of e0"
    );
}

/// The servo's voltage is a function of the state, the references and their age alone: the
/// cache of feedforward segments must never leak one set of references into another. From a
/// moving state, the voltages for references `R2` after `R1` was used must equal bit for bit
/// those of a fresh servo that sees `R2` only, for `R2` differing from `R1` in one derivative
/// at a time (in one joint) and in every entry at once.
#[test]
fn servo_voltages_do_not_depend_on_earlier_references() {
    let params = crate::robot::tests::paper();
    let q0 = [0.1, 0.5, 3.0, -0.4];
    let dq0 = [0.02, -0.03, 0.01, 0.04];
    let base = super::base(0.0, 0.0, 0.0);
    let voltages = |sim: &mut Simulator, inputs: &Inputs| -> Vec<f64> {
        let state = sim.initial_state(&base, &q0, &dq0).unwrap();
        let out = sim.outputs(&state, inputs).unwrap();
        out.joints.iter().map(|j| j.voltage).collect()
    };
    let mut r1 = Inputs::zeros(4);
    for k in 0..4 {
        r1.q_ref[k] = q0[k] + 1e-3 * (k as f64 + 1.0);
        r1.dq_ref[k] = dq0[k] + 2e-3;
        r1.ddq_ref[k] = 0.01 * (k as f64 - 1.5);
        r1.dddq_ref[k] = 0.02;
        r1.ddddq_ref[k] = -0.03;
    }
    r1.age = 1.5e-3;
    let mut variants: Vec<Inputs> = Vec::new();
    for which in 0..5 {
        let mut r2 = r1.clone();
        let v = [
            &mut r2.q_ref,
            &mut r2.dq_ref,
            &mut r2.ddq_ref,
            &mut r2.dddq_ref,
            &mut r2.ddddq_ref,
        ];
        v.into_iter().nth(which).unwrap()[which % 4] += 0.05;
        variants.push(r2);
    }
    let mut all = r1.clone();
    for v in [
        &mut all.q_ref,
        &mut all.dq_ref,
        &mut all.ddq_ref,
        &mut all.dddq_ref,
        &mut all.ddddq_ref,
    ] {
        v.iter_mut().for_each(|x| *x += 0.05);
    }
    variants.push(all);
    for (i, r2) in variants.iter().enumerate() {
        let mut used = super::simulator(&params, Drive::Servo);
        let before = voltages(&mut used, &r1);
        let after = voltages(&mut used, r2);
        let fresh = voltages(&mut super::simulator(&params, Drive::Servo), r2);
        assert_ne!(before, fresh, "variant {i}: the references must matter");
        assert!(
            after
                .iter()
                .zip(&fresh)
                .all(|(a, b)| a.to_bits() == b.to_bits()),
            "variant {i}: after other references {after:?}, fresh {fresh:?}"
        );
    }
}

/// A rest-to-rest quintic of `amplitude` over `duration` from `q0`, per joint, sampled at `t`
/// with all five references (`age` 0).
fn quintic_references(q0: &[f64], amplitude: f64, duration: f64, t: f64) -> Inputs {
    let s = (t / duration).clamp(0.0, 1.0);
    let derivatives = [
        s * s * s * (10.0 - 15.0 * s + 6.0 * s * s),
        30.0 * s * s * (1.0 - s) * (1.0 - s),
        60.0 * s * (1.0 - s) * (1.0 - 2.0 * s),
        60.0 * (1.0 - 6.0 * s + 6.0 * s * s),
        360.0 * (2.0 * s - 1.0),
    ];
    let mut inputs = Inputs::zeros(q0.len());
    for (k, &q) in q0.iter().enumerate() {
        let a = amplitude * (1.0 + 0.5 * k as f64);
        for (order, d) in derivatives.iter().enumerate() {
            let value = a * d / duration.powi(order as i32);
            let input = [
                Input::QRef,
                Input::DqRef,
                Input::DdqRef,
                Input::DddqRef,
                Input::DdddqRef,
            ][order];
            inputs.signal_mut(input)[k] = value + if order == 0 { q } else { 0.0 };
        }
    }
    inputs
}

const Q_START: [f64; 4] = [0.1, 0.5, 3.0, -0.4];
/// A reference tolerance at which a 2 s quintic's samples continue the step.
const CONTINUING: f64 = 1e-12;
const DT: f64 = 1e-3;

fn servo_with_reference_tolerance(tolerance: f64) -> Simulator {
    let gains = ServoGains {
        reference_tolerance: tolerance,
        ..ServoGains::default()
    };
    let robot = crate::robot::tests::paper();
    Simulator::new(&robot, Drive::Servo, gains, Tolerance::default()).unwrap()
}

/// `steps` communication steps from step `first` on, new references of the quintic every
/// step; returns how many kept an integrator step across their end.
fn follow(
    sim: &mut Simulator,
    state: &mut State,
    first: usize,
    steps: usize,
    duration: f64,
) -> usize {
    let mut kept = 0;
    for i in first..first + steps {
        let t = i as f64 * DT;
        let inputs = quintic_references(&Q_START, 0.3, duration, t);
        sim.advance(state, t, DT, &inputs).unwrap();
        kept += usize::from(state.elapsed < state.step.h);
    }
    kept
}

/// Follows the quintic (2 s) for at least `warm_up` steps, until a step is kept across the
/// communication point; returns the next step's index.
fn first_kept_step(sim: &mut Simulator, state: &mut State, warm_up: usize) -> usize {
    for i in 0..warm_up + 100 {
        if follow(sim, state, i, 1, 2.0) > 0 && i >= warm_up {
            return i + 1;
        }
    }
    panic!(
        "no step kept across a communication point in {} steps",
        warm_up + 100
    );
}

/// Bit for bit, everything the state carries.
fn same_state(a: &State, b: &State) -> bool {
    postcard::to_stdvec(a).unwrap() == postcard::to_stdvec(b).unwrap()
}

/// Samples of one smooth motion (the paper's duration, 10 s) every 1 ms: with the default
/// reference tolerance most communication steps keep the integrator's step (with
/// `ref_tol = 0` none does), and after 1 s the angles agree with the bit-exact rule's to
/// 1e-10 rad (they move because a kept step follows references up to 4 ms old).
#[test]
fn references_that_continue_the_motion_continue_the_step() {
    let base = super::base(0.0, 0.0, 0.0);
    let (steps, duration) = (1000, 10.0);
    let last = quintic_references(&Q_START, 0.3, duration, steps as f64 * DT);
    let run = |reference_tolerance: f64| -> (usize, Vec<f64>) {
        let mut sim = servo_with_reference_tolerance(reference_tolerance);
        let mut state = sim.initial_state(&base, &Q_START, &[0.0; 4]).unwrap();
        let kept = follow(&mut sim, &mut state, 0, steps, duration);
        let out = sim.outputs(&state, &last).unwrap();
        let angles = out.joints.iter().map(|j| j.q).chain([out.base_theta]);
        (kept, angles.collect())
    };
    let (kept, continued) = run(DEFAULT_REFERENCE_TOLERANCE);
    println!("{kept} of {steps} continued");
    let (kept_exact, exact) = run(0.0);
    assert_eq!(kept_exact, 0);
    assert!(kept > steps / 2, "only {kept} of {steps} steps continued");
    let apart = continued
        .iter()
        .zip(&exact)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max);
    println!("{apart:e} rad apart");
    assert!(
        apart < 1e-10,
        "continued {continued:?}, exact {exact:?}: {apart:e} rad apart"
    );
    assert!(
        exact[1] - Q_START[1] > 1e-3,
        "the joints must move: {exact:?}"
    );
}

/// From inside a continued step, references that depart from the motion (a step in one
/// `q_ref`, the motion with a new duration) end it exactly at the communication point: the
/// continuation, with these references held afterwards, is bit for bit the one of the
/// bit-exact rule.
#[test]
fn references_that_depart_end_the_step_at_the_communication_point() {
    let mut continued = servo_with_reference_tolerance(CONTINUING);
    let mut exact = servo_with_reference_tolerance(0.0);
    let base = super::base(0.0, 0.0, 0.0);
    let mut inside = continued.initial_state(&base, &Q_START, &[0.0; 4]).unwrap();
    let first = first_kept_step(&mut continued, &mut inside, 150);
    let t = first as f64 * DT;
    let mut stepped = quintic_references(&Q_START, 0.3, 2.0, t);
    stepped.q_ref[1] += 1e-3;
    let slower = quintic_references(&Q_START, 0.3, 2.5, t);
    for (label, mut departed) in [("q_ref step", stepped), ("new T", slower)] {
        let (mut a, mut b) = (inside.clone(), inside.clone());
        for i in 0..30 {
            let t = (first + i) as f64 * DT;
            continued.advance(&mut a, t, DT, &departed).unwrap();
            exact.advance(&mut b, t, DT, &departed).unwrap();
            if i == 0 {
                assert_eq!(a.elapsed, a.step.h, "{label}: the step must end at t + h");
            }
            assert!(
                same_state(&a, &b),
                "{label}: step {i} differs from the bit-exact rule"
            );
            departed.age += DT;
        }
    }
}

/// A state saved inside a continued step (through its bytes) continues bit for bit in a
/// fresh simulator.
#[test]
fn a_state_saved_inside_a_continued_step_continues_bit_for_bit() {
    let mut sim = servo_with_reference_tolerance(CONTINUING);
    let base = super::base(0.0, 0.0, 0.0);
    let mut state = sim.initial_state(&base, &Q_START, &[0.0; 4]).unwrap();
    let first = first_kept_step(&mut sim, &mut state, 100);
    let bytes = postcard::to_stdvec(&state).unwrap();
    let mut restored: State = postcard::from_bytes(&bytes).unwrap();
    let mut fresh = servo_with_reference_tolerance(CONTINUING);
    let kept = follow(&mut sim, &mut state, first, 40, 2.0);
    assert_eq!(follow(&mut fresh, &mut restored, first, 40, 2.0), kept);
    assert!(kept > 0);
    assert!(same_state(&state, &restored));
}

/// References at rest compute one inverse dynamics for all their feedforward nodes (the
/// posture is the same at every reference time). Rates of `-0.0` are at rest to the physics
/// but not to that bit-for-bit check, so they take the node-by-node path: 0.1 s of held
/// references, crossing 50 feedforward segments, must give the same state and voltages bit
/// for bit.
#[test]
fn references_at_rest_give_the_node_by_node_feedforward_bit_for_bit() {
    let params = crate::robot::tests::paper();
    let q0 = [0.1, 0.5, 3.0, -0.4];
    let run = |rate: f64| {
        let mut sim = super::simulator(&params, Drive::Servo);
        let mut state = sim
            .initial_state(&super::base(0.0, 0.0, 0.2), &q0, &[0.01, -0.02, 0.0, 0.03])
            .unwrap();
        let mut inputs = Inputs::zeros(4);
        for k in 0..4 {
            inputs.q_ref[k] = q0[k] + 0.01 * (k as f64 - 1.5);
            inputs.dq_ref[k] = rate;
            inputs.ddq_ref[k] = rate;
            inputs.dddq_ref[k] = rate;
            inputs.ddddq_ref[k] = rate;
        }
        let mut voltages = Vec::new();
        for step in 0..100 {
            sim.advance(&mut state, step as f64 * 1e-3, 1e-3, &inputs)
                .unwrap();
            inputs.age += 1e-3;
            let out = sim.outputs(&state, &inputs).unwrap();
            voltages.extend(out.joints.iter().map(|j| j.voltage.to_bits()));
        }
        (state, voltages)
    };
    let (at_rest, at_rest_voltages) = run(0.0);
    let (node_by_node, node_by_node_voltages) = run(-0.0);
    // (the states differ in the references they hold, the signs of their zeros)
    let bits = |s: &State| s.x.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&at_rest), bits(&node_by_node));
    assert_eq!(at_rest_voltages, node_by_node_voltages);
    assert!(
        at_rest_voltages
            .iter()
            .any(|&v| f64::from_bits(v).abs() > 1e-3)
    );
}
