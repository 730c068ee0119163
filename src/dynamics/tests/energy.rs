//! The geared DC motors of eq. (26) as the dynamics core implements them
//! (`L di/dt = V - R i - K N dq`, generalized force `N (K i - b N dq)`, rotor of axial inertia
//! `J` spinning at `N dq` on the parent link), tested where the gear ratio matters:
//! - the energy balance of the whole robot with real motors (`N ≠ 1`, non-trivial `K, R, L,
//!   b, J` on every joint): electrical work in = kinetic energy gained (rotors included) +
//!   magnetic energy + resistive + viscous losses;
//! - one geared joint against an independent closed-form solution of the same motor model;
//! - momentum and CM conservation of random 3D robots with the motors on and geared.
//!
//! What each one can see: the balance catches a wrong factor in the back-EMF or the motor
//! torque (the two sides of the electromechanical conversion disagree). It cannot see terms
//! that do no work (a gyroscopic moment) or an inertia left out of `H` and of the energy alike
//! (a consistent, wrong mechanical system): the naive kinetic energy, the closed-form geared
//! joint (reflected inertia `N² J`) and the momentum tests (gyroscopic rotor moment) do.

// Index loops over parallel per-joint arrays read closer to the equations than zipped iterators.
#![allow(clippy::needless_range_loop)]

use nalgebra::{Matrix4, Vector4};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};

use super::{base, momentum_scales, naive_kinetic_energy, random_robot, random_vec, simulator};
use crate::dynamics::integrator::{DormandPrince, Ode, Span, Step};
use crate::dynamics::plant::{base_pose_rates, normalize_quaternion};
use crate::dynamics::*;
use crate::robot::tests::paper;
use crate::robot::{Arm, Base, Inertia, Joint, Link, Motor, Pose, Robot};

/// A geared motor with every constant non-trivial: `N` in [3, 50], the viscous constant near
/// `K²/R` so that viscous and electrical damping are of the same size, `L/R` between 25 ms
/// and 1 s.
fn random_motor(rng: &mut StdRng) -> Motor {
    let (k, r): (f64, f64) = (rng.random_range(0.02..0.1), rng.random_range(0.5..2.0));
    Motor {
        J: rng.random_range(1e-5..1e-3),
        b: k * k / r * rng.random_range(0.2..2.0),
        K: k,
        R: r,
        L: rng.random_range(0.05..0.5),
        N: rng.random_range(3.0..50.0),
    }
}

fn motors(robot: &Robot) -> Vec<Motor> {
    robot.joints().map(|j| j.motor.clone()).collect()
}

/// Number of power integrals carried after the robot's state.
const POWERS: usize = 4;

/// The robot's ODE (voltage drive) augmented with the power integrals, so that they are
/// integrated by the same Dormand–Prince stages, from the same right-hand-side evaluations and
/// under the same error control as the state itself (their quadrature is as accurate as the
/// state: 5th order, local error within the tolerance):
/// `[∫ Σ V i, ∫ Σ R i², ∫ Σ b (N dq)², ∫ Σ K N i dq]` (electrical work in, resistive and
/// viscous losses, electromechanical conversion).
struct Bookkeeping<'a> {
    sim: &'a mut Simulator,
    inputs: &'a Inputs,
    motors: &'a [Motor],
    len: usize,
}

impl Ode for Bookkeeping<'_> {
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), String> {
        let (x, dx) = (&y[..self.len], &mut dy[..self.len]);
        self.sim
            .rhs(t, x, self.inputs, dx)
            .map_err(|e| e.to_string())?;
        let n = self.motors.len();
        let mut power = [0.0; POWERS];
        for k in 0..n {
            let (m, dq, i) = (&self.motors[k], x[13 + n + k], x[13 + 2 * n + k]);
            power[0] += self.inputs.voltage[k] * i;
            power[1] += m.R * i * i;
            power[2] += m.b * (m.N * dq).powi(2);
            power[3] += m.K * m.N * i * dq;
        }
        dy[self.len..].copy_from_slice(&power);
        Ok(())
    }

    /// As the simulator's own ODE: the quaternion back to unit norm, its rate recomputed.
    fn project(&mut self, y: &mut [f64], dy: &mut [f64]) {
        normalize_quaternion(&mut y[..self.len]);
        base_pose_rates(&y[..self.len], &mut dy[..self.len]);
    }
}

/// The energy account of one run, all in J.
#[derive(Debug)]
struct Account {
    work_in: f64,
    kinetic_gained: f64,
    /// The final kinetic energy summed naively over bodies and rotors
    /// (`naive_kinetic_energy`, independent of `H`).
    kinetic_naive: f64,
    magnetic: f64,
    resistive: f64,
    viscous: f64,
    conversion: f64,
}

impl Account {
    /// `|W_in - (ΔT + ½ Σ L i² + W_R + W_b)| / W_in` (from rest and zero current, every term
    /// on the right is >= 0, so `W_in` is their sum, no cancellation).
    fn balance_error(&self) -> f64 {
        (self.work_in - (self.kinetic_gained + self.magnetic + self.resistive + self.viscous)).abs()
            / self.work_in
    }
    /// Electrical side: `W_in - W_R - ΔE_mag` is the back-EMF work `∫ K N dq i`.
    fn electrical_error(&self) -> f64 {
        (self.work_in - self.resistive - self.magnetic - self.conversion).abs() / self.work_in
    }
    /// Mechanical side: `∫ N K i dq` goes into kinetic energy and viscous loss.
    fn mechanical_error(&self) -> f64 {
        (self.conversion - self.kinetic_gained - self.viscous).abs() / self.work_in
    }
}

/// Runs `robot` from rest at `q` (zero currents) under random piecewise-constant voltages
/// (`segments` intervals of `segment` s, uniform in ±`v_max`), integrating the power terms
/// alongside, and returns the account. The kinetic energy is the simulator's output
/// (`Outputs::energy`, rotors included); the naive sum over the bodies and rotors at the end
/// goes with it.
fn energy_account(
    robot: &Robot,
    q: &[f64],
    rng: &mut StdRng,
    segments: usize,
    segment: f64,
    v_max: f64,
    tol: Tolerance,
) -> Account {
    let mut sim = simulator(robot, Drive::Voltage);
    let n = sim.n_joints();
    let len = sim.state_len();
    let state = sim
        .initial_state(&base(0.1, -0.2, 0.3), q, &vec![0.0; n])
        .unwrap();
    let mut inputs = Inputs::zeros(n);
    let kinetic0 = sim.outputs(&state, &inputs).unwrap().energy;
    assert_eq!(kinetic0, 0.0);
    let motors = motors(robot);
    let mut y = state.x.clone();
    y.extend([0.0; POWERS]);
    let mut integrator = DormandPrince::new(len + POWERS, tol);
    let mut h_guess = 1e-3;
    let mut last = Step::none(len + POWERS);
    for s in 0..segments {
        for v in inputs.voltage.iter_mut() {
            *v = rng.random_range(-v_max..v_max);
        }
        let mut ode = Bookkeeping {
            sim: &mut sim,
            inputs: &inputs,
            motors: &motors,
            len,
        };
        let span = Span {
            label: s as f64 * segment,
            from: 0.0,
            to: segment,
            across: false,
        };
        integrator.first_stage(&mut ode, 0.0, &y).unwrap();
        integrator
            .advance(&mut ode, &mut y, &mut h_guess, span, &mut last, |_| {})
            .unwrap();
    }
    let mut end = state;
    end.x.copy_from_slice(&y[..len]);
    let kinetic = sim.outputs(&end, &inputs).unwrap().energy;
    let mut nu = end.x[7..13].to_vec();
    nu.extend_from_slice(&end.x[13 + n..13 + 2 * n]);
    let naive = naive_kinetic_energy(robot, &end.x[13..13 + n], &nu);
    let current = &end.x[13 + 2 * n..13 + 3 * n];
    let w = &y[len..];
    Account {
        work_in: w[0],
        kinetic_gained: kinetic - kinetic0,
        kinetic_naive: naive,
        magnetic: (0..n).map(|k| 0.5 * motors[k].L * current[k].powi(2)).sum(),
        resistive: w[1],
        viscous: w[2],
        conversion: w[3],
    }
}

fn check_account(label: &str, account: &Account) {
    let (total, electrical, mechanical) = (
        account.balance_error(),
        account.electrical_error(),
        account.mechanical_error(),
    );
    println!(
        "{label}: W_in {:.6e} J = ΔT {:.4e} + E_mag {:.4e} + W_R {:.4e} + W_b {:.4e}; \
         relative error {total:.2e} (electrical side {electrical:.2e}, mechanical side \
         {mechanical:.2e})",
        account.work_in,
        account.kinetic_gained,
        account.magnetic,
        account.resistive,
        account.viscous
    );
    assert!(total < 1e-9, "{label}: energy balance off by {total:e}");
    assert!(
        electrical < 1e-9,
        "{label}: electrical side off by {electrical:e}"
    );
    assert!(
        mechanical < 1e-9,
        "{label}: mechanical side off by {mechanical:e}"
    );
    // the balance holds for any consistent inertia matrix: the kinetic energy must also be
    // the robot's (a reflected inertia N² J missing from H and from the energy alike)
    let (kinetic, naive) = (account.kinetic_gained, account.kinetic_naive);
    assert!(
        (kinetic - naive).abs() <= 1e-12 * naive,
        "{label}: kinetic energy output {kinetic} J differs from the naive sum {naive} J"
    );
    // every term is a real part of the account, so that no wrong factor hides in a small one
    for (name, term) in [
        ("kinetic", account.kinetic_gained),
        ("magnetic", account.magnetic),
        ("resistive", account.resistive),
        ("viscous", account.viscous),
    ] {
        assert!(
            term > 1e-3 * account.work_in,
            "{label}: the {name} term {term:e} J is a negligible part of {:e} J",
            account.work_in
        );
    }
    assert!(
        account.conversion > 0.05 * account.work_in,
        "{label}: the motors must do real mechanical work"
    );
}

/// Electrical work in = kinetic energy gained (rotors included) + ½ Σ L i² + ∫ Σ R i² +
/// ∫ Σ b (N dq)², to 1e-9 relative, over 4 s of random piecewise-constant voltages, for the
/// paper robot with geared motors and for random 3D robots, every motor geared (N in [3, 50])
/// with non-trivial K, R, L, b and J.
#[test]
fn electrical_work_equals_kinetic_magnetic_and_dissipated_energy_with_geared_motors() {
    let mut rng = StdRng::seed_from_u64(12);
    let mut robot = paper();
    for joint in robot.arms.iter_mut().flat_map(|a| a.joints.iter_mut()) {
        joint.motor = random_motor(&mut rng);
    }
    let q = [0.0, 0.5, std::f64::consts::PI, -0.5];
    let account = energy_account(
        &robot,
        &q,
        &mut rng.clone(),
        20,
        0.2,
        1.0,
        Tolerance::default(),
    );
    check_account("paper robot, geared", &account);
    // what is left is the integration error: it goes with the tolerance (1e-8: 3e-9,
    // 1e-10: 1e-11, 1e-12: 2e-14), so the balance itself is exact
    let tight = Tolerance {
        rtol: 1e-12,
        atol: 1e-14,
    };
    let account = energy_account(&robot, &q, &mut rng, 20, 0.2, 1.0, tight);
    let error = account.balance_error();
    println!("paper robot, geared, rtol 1e-12: relative error {error:.2e}");
    assert!(
        error < 1e-12,
        "energy balance at rtol 1e-12 off by {error:e}"
    );
    for case in 0..3 {
        let mut robot = random_robot(&mut rng);
        for joint in robot.arms.iter_mut().flat_map(|a| a.joints.iter_mut()) {
            joint.motor = random_motor(&mut rng);
        }
        let q = random_vec(&mut rng, robot.n_joints(), 3.0);
        let account = energy_account(&robot, &q, &mut rng, 20, 0.2, 1.0, Tolerance::default());
        check_account(&format!("random 3D robot {case}"), &account);
    }
}

/// One joint about z at the base CM, its link's CM 0.3 m off the axis, on a base of the given
/// mass and inertia.
fn geared_joint_robot(base_mass: f64, base_inertia: f64, motor: Motor) -> Robot {
    Robot {
        base: Base {
            mass: base_mass,
            inertia: Inertia::diagonal(base_inertia, base_inertia, base_inertia),
        },
        arms: vec![Arm {
            name: "arm".into(),
            joints: vec![Joint {
                name: "joint".into(),
                origin: Pose::default(),
                axis: [0.0, 0.0, 1.0],
                link: Link {
                    mass: 1.5,
                    cm: [0.3, 0.0, 0.0],
                    inertia: Inertia::diagonal(0.05, 0.05, 0.05),
                },
                motor,
                q0: 0.0,
                lock: false,
                limits: None,
            }],
            tip: [0.6, 0.0, 0.0],
        }],
    }
}

/// One geared joint about z at the base CM, its link's CM `l` off the axis: with zero momentum
/// the base attitude is cyclic, and (Routh) the joint sees the constant inertia
///   `I_eff = I' + N² J - (I' + N J)² / (I0 + I' + J)`,  `I' = I1 + μ l²`,  `μ = m0 m / (m0 + m)`,
/// from `T = ½ I0 ω0² + ½ I' (ω0 + dq)² + ½ J (ω0 + N dq)²` (base translation eliminated by the
/// fixed CM). With the motor, the linear ODE
///   `I_eff q̈ = N (K i - b N dq)`,  `L di/dt = V - R i - K N dq`,
/// and `θ0 = θ0(0) - (I' + N J)/(I0 + I' + J) q`. Solved here in closed form (matrix exponential
/// over each constant-voltage interval), independently of the simulator. On a very heavy base
/// `I_eff` is the textbook `I1 + m l² + N² J`; on a light one the rotor's coupling `N J` to
/// the base matters as well.
#[test]
fn geared_joint_matches_the_closed_form_solution_of_the_motor_model() {
    let motor = Motor {
        J: 5e-4,
        b: 1e-3,
        K: 0.05,
        R: 1.0,
        L: 0.02,
        N: 20.0,
    };
    let voltages = [2.0, -0.5, 1.5, 0.0, -2.0, 1.0];
    let (segment, dt): (f64, f64) = (0.5, 0.05);
    // a very heavy base, then a light one
    for (m0, i0) in [(1e9, 1e9), (4.0, 0.4)] {
        let robot = geared_joint_robot(m0, i0, motor.clone());
        let (m, l, i1) = (1.5, 0.3, 0.05);
        let (n, j) = (motor.N, motor.J);
        let i_prime = i1 + m0 * m / (m0 + m) * l * l;
        let i_eff = i_prime + n * n * j - (i_prime + n * j).powi(2) / (i0 + i_prime + j);
        let base_ratio = (i_prime + n * j) / (i0 + i_prime + j);
        let textbook = i1 + m * l * l + n * n * j;
        println!("base {m0} kg: I_eff {i_eff:.9} kg m², textbook I1 + m l² + N² J {textbook:.9}");
        let mut sim = simulator(&robot, Drive::Voltage);
        let mut state = sim
            .initial_state(&base(0.0, 0.0, 0.0), &[0.0], &[0.0])
            .unwrap();
        let mut inputs = Inputs::zeros(1);
        // reference state (q, dq, i, 1)
        let mut z = Vector4::new(0.0, 0.0, 0.0, 1.0);
        let (mut worst_q, mut worst_dq, mut worst_i, mut worst_base) =
            (0.0f64, 0.0f64, 0.0f64, 0.0f64);
        let (mut scale_q, mut scale_dq, mut scale_i) = (0.0f64, 0.0f64, 0.0f64);
        let steps = (segment / dt).round() as usize;
        for (s, &v) in voltages.iter().enumerate() {
            inputs.voltage[0] = v;
            #[rustfmt::skip]
            let a = Matrix4::new(
                0.0, 1.0, 0.0, 0.0,
                0.0, -motor.b * n * n / i_eff, n * motor.K / i_eff, 0.0,
                0.0, -motor.K * n / motor.L, -motor.R / motor.L, v / motor.L,
                0.0, 0.0, 0.0, 0.0,
            );
            let step = (a * dt).exp();
            for k in 0..steps {
                let t = (s * steps + k) as f64 * dt;
                sim.advance(&mut state, t, dt, &inputs).unwrap();
                z = step * z;
                let out = sim.outputs(&state, &inputs).unwrap();
                let joint = &out.joints[0];
                worst_q = worst_q.max((joint.q - z[0]).abs());
                worst_dq = worst_dq.max((joint.dq - z[1]).abs());
                worst_i = worst_i.max((joint.current - z[2]).abs());
                worst_base = worst_base.max((out.base_theta + base_ratio * z[0]).abs());
                scale_q = scale_q.max(z[0].abs());
                scale_dq = scale_dq.max(z[1].abs());
                scale_i = scale_i.max(z[2].abs());
            }
        }
        let (eq, edq, ei) = (worst_q / scale_q, worst_dq / scale_dq, worst_i / scale_i);
        let eb = worst_base / (base_ratio * scale_q);
        println!(
            "base {m0} kg: max |q| {scale_q:.3} rad, |dq| {scale_dq:.3} rad/s, |i| {scale_i:.3} A; \
             relative errors q {eq:.1e}, dq {edq:.1e}, i {ei:.1e}, base attitude {eb:.1e}"
        );
        assert!(scale_q > 1.0 && scale_i > 0.1, "the joint must really move");
        assert!(eq < 1e-8 && edq < 1e-8 && ei < 1e-8, "geared joint differs");
        assert!(eb < 1e-8, "base attitude differs");
    }
}

/// Zero external force with the motors on and geared: random 3D robots from rest under random
/// voltages (every joint N in [3, 50], non-trivial K, R, L, b, J), through the simulator's
/// own `advance`, keep zero linear and angular momentum and a fixed CM.
#[test]
fn momentum_and_cm_are_conserved_for_random_3d_robots_with_geared_motors_driven() {
    let mut rng = StdRng::seed_from_u64(26);
    for case in 0..3 {
        let mut robot = random_robot(&mut rng);
        for joint in robot.arms.iter_mut().flat_map(|a| a.joints.iter_mut()) {
            joint.motor = random_motor(&mut rng);
        }
        let mut sim = simulator(&robot, Drive::Voltage);
        let n = sim.n_joints();
        let q = random_vec(&mut rng, n, 3.0);
        let mut state = sim
            .initial_state(&base(0.1, 0.2, 0.3), &q, &vec![0.0; n])
            .unwrap();
        let mut inputs = Inputs::zeros(n);
        let cm0 = sim.outputs(&state, &inputs).unwrap().cm;
        let (mut worst_p, mut worst_l, mut worst_cm, mut peak_torque) =
            (0.0f64, 0.0f64, 0.0f64, 0.0f64);
        for step in 0..40 {
            if step % 5 == 0 {
                for v in inputs.voltage.iter_mut() {
                    *v = rng.random_range(-1.0..1.0);
                }
            }
            sim.advance(&mut state, step as f64 * 0.1, 0.1, &inputs)
                .unwrap();
            let out = sim.outputs(&state, &inputs).unwrap().clone();
            let (sp, sl) = momentum_scales(&mut sim, &state, out.energy);
            worst_p = worst_p.max(out.momentum.norm() / sp);
            worst_l = worst_l.max(out.angular_momentum.norm() / sl);
            worst_cm = worst_cm.max((out.cm - cm0).norm());
            peak_torque = out
                .joints
                .iter()
                .fold(peak_torque, |a, j| a.max(j.torque.abs()));
        }
        let out = sim.outputs(&state, &inputs).unwrap();
        println!(
            "3D geared, driven {case}: {n} joints, energy {:.3e} J, peak torque {peak_torque:.3} \
             N m; |p| {worst_p:.1e}, |L| {worst_l:.1e}, CM {worst_cm:.1e} m",
            out.energy
        );
        assert!(
            out.energy > 1e-4 && peak_torque > 0.01,
            "the motors must drive"
        );
        assert!(worst_p < 1e-10, "linear momentum {worst_p:e}");
        assert!(worst_l < 1e-10, "angular momentum {worst_l:e}");
        assert!(worst_cm < 1e-10, "CM drift {worst_cm:e} m");
    }
}
