//! Physics tests of the dynamics core. The long ones integrate 10 s; they are meant for
//! `cargo test --release` but stay within seconds in debug too.

// Index loops over parallel per-joint arrays read closer to the equations than zipped iterators.
#![allow(clippy::needless_range_loop)]

mod cpu;
mod energy;
mod fig2;
mod servo;
mod step;

use super::*;
use crate::robot::tests::paper;
use crate::robot::{Arm, Base, Inertia, Joint, Link, Motor, Pose, Robot};
use nalgebra::{DMatrix, DVector, Matrix3, Rotation3, Unit, Vector3};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};

pub(super) const DEG: f64 = std::f64::consts::PI / 180.0;
/// The paper's start configuration (docs/design.md §1): mission (0°, 30°), balance (180°, -30°).
pub(super) const Q_PAPER: [f64; 4] = [0.0, 30.0 * DEG, 180.0 * DEG, -30.0 * DEG];

/// A base pose in the plane: position `(x, y, 0)`, rotated by `theta` about z.
pub(super) fn base(x: f64, y: f64, theta: f64) -> BasePose {
    BasePose {
        position: [x, y, 0.0],
        rpy: [0.0, 0.0, theta],
    }
}

pub(super) fn simulator(params: &Robot, drive: Drive) -> Simulator {
    Simulator::new(params, drive, ServoGains::default(), Tolerance::default()).unwrap()
}

/// Kinetic energy from body velocities computed the naive way (nalgebra rotations, geometric
/// Jacobian columns `axis × (point - joint)`), independent of the spatial-vector code.
/// `nu = [ω_base, v_base (base frame), dq]`.
pub(super) fn naive_kinetic_energy(p: &Robot, q: &[f64], nu: &[f64]) -> f64 {
    let w0 = Vector3::new(nu[0], nu[1], nu[2]);
    let v0 = Vector3::new(nu[3], nu[4], nu[5]);
    let mut ke =
        0.5 * p.base.mass * v0.norm_squared() + 0.5 * w0.dot(&(p.base.inertia.matrix() * w0));
    let mut k = 0;
    for arm in &p.arms {
        let mut rot = Rotation3::identity();
        let mut origin = Vector3::zeros();
        let mut omega = w0;
        let mut columns: Vec<(Vector3<f64>, Vector3<f64>, f64)> = Vec::new();
        for joint in &arm.joints {
            let dq = nu[6 + k];
            origin += rot * joint.origin.translation();
            let frame = rot * joint.origin.rotation();
            let axis = frame * Vector3::from(joint.axis);
            let rotor_w = omega + axis * (joint.motor.N * dq);
            let rotor_i = (Matrix3::identity() + axis * axis.transpose()) * (joint.motor.J / 2.0);
            ke += 0.5 * rotor_w.dot(&(rotor_i * rotor_w));
            columns.push((axis, origin, dq));
            rot = frame
                * Rotation3::from_axis_angle(&Unit::new_normalize(Vector3::from(joint.axis)), q[k]);
            omega += axis * dq;
            let cm = origin + rot * Vector3::from(joint.link.cm);
            let mut v = v0 + w0.cross(&cm);
            for (a, at, rate) in &columns {
                v += a.cross(&(cm - at)) * *rate;
            }
            let i_world = rot.matrix() * joint.link.inertia.matrix() * rot.matrix().transpose();
            ke += 0.5 * joint.link.mass * v.norm_squared() + 0.5 * omega.dot(&(i_world * omega));
            k += 1;
        }
    }
    ke
}

fn unit_vector(rng: &mut StdRng) -> Vector3<f64> {
    loop {
        let v = Vector3::new(
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
        );
        if v.norm() > 0.2 && v.norm() < 1.0 {
            return v.normalize();
        }
    }
}

/// A random physical inertia tensor: principal moments satisfying the triangle inequality
/// strictly, in random principal axes.
fn random_inertia(rng: &mut StdRng, scale: f64) -> Inertia {
    let (a, b): (f64, f64) = (rng.random_range(0.5..1.0), rng.random_range(0.5..1.0));
    let c: f64 = rng.random_range(f64::abs(a - b) + 0.1..a + b - 0.1);
    let r = Rotation3::from_scaled_axis(unit_vector(rng) * rng.random_range(0.0..3.0));
    let m = r.matrix()
        * Matrix3::from_diagonal(&Vector3::new(a, b, c))
        * scale
        * r.matrix().transpose();
    Inertia::from_matrix(&m)
}

fn random_pose(rng: &mut StdRng, reach: f64) -> Pose {
    Pose {
        xyz: std::array::from_fn(|_| rng.random_range(-reach..reach)),
        rpy: std::array::from_fn(|_| rng.random_range(-3.0..3.0)),
    }
}

/// A random 3D robot: 1–3 arms of 1–4 links, random origins (with rotations), axes, CMs,
/// inertia tensors (full, isotropic on second links), masses and gear ratios.
pub(super) fn random_robot(rng: &mut StdRng) -> Robot {
    let table1 = paper().arms[0].joints[0].motor.clone();
    let arms = (0..rng.random_range(1..=3))
        .map(|a| {
            let joints = (0..rng.random_range(1..=4))
                .map(|j| Joint {
                    name: format!("arm{a}_joint{j}"),
                    origin: random_pose(rng, 0.6),
                    axis: unit_vector(rng).into(),
                    link: Link {
                        mass: rng.random_range(0.2..2.0),
                        cm: std::array::from_fn(|_| rng.random_range(-0.3..0.3)),
                        inertia: {
                            let scale = rng.random_range(0.01..0.2);
                            let full = random_inertia(rng, scale);
                            // the second links isotropic (the algorithms' shortcut for them)
                            let mean = (full.xx + full.yy + full.zz) / 3.0;
                            if j == 1 {
                                Inertia::diagonal(mean, mean, mean)
                            } else {
                                full
                            }
                        },
                    },
                    motor: Motor {
                        J: rng.random_range(0.0..0.02),
                        N: rng.random_range(1.0..50.0),
                        ..table1.clone()
                    },
                    q0: 0.0,
                    lock: false,
                    limits: None,
                })
                .collect();
            Arm {
                name: format!("arm{a}"),
                joints,
                tip: std::array::from_fn(|_| rng.random_range(-0.5..0.5)),
            }
        })
        .collect();
    Robot {
        base: Base {
            mass: rng.random_range(2.0..10.0),
            inertia: {
                let scale = rng.random_range(1.0..2.0);
                random_inertia(rng, scale)
            },
        },
        arms,
    }
}

/// The paper robot with a different gear ratio on every joint and rotor friction, so that
/// every motor term matters.
pub(super) fn geared_paper() -> Robot {
    let mut params = paper();
    for (k, joint) in params
        .arms
        .iter_mut()
        .flat_map(|a| a.joints.iter_mut())
        .enumerate()
    {
        joint.motor.N = [3.0, 7.0, 20.0, 50.0][k];
        joint.motor.b = 2e-4;
    }
    params
}

/// Servo gains with every feedback gain 0: pure feedforward.
pub(super) fn feedforward_only() -> ServoGains {
    ServoGains {
        kp: 0.0,
        kd: 0.0,
        current_gain: 0.0,
        ..ServoGains::default()
    }
}

pub(super) fn random_vec(rng: &mut StdRng, n: usize, range: f64) -> Vec<f64> {
    (0..n).map(|_| rng.random_range(-range..range)).collect()
}

fn max_abs(m: &DMatrix<f64>) -> f64 {
    m.iter().fold(0.0, |a, v| a.max(v.abs()))
}

#[test]
fn mass_matrix_is_the_hessian_of_the_naive_kinetic_energy() {
    let mut rng = StdRng::seed_from_u64(3);
    for _ in 0..5 {
        let params = random_robot(&mut rng);
        let mut sim = simulator(&params, Drive::Voltage);
        let n = sim.n_joints();
        let dim = 6 + sim.n_joints();
        let q = random_vec(&mut rng, n, 3.0);
        let h = sim.mass_matrix(&q);
        let ke = |nu: &[f64]| naive_kinetic_energy(&params, &q, nu);
        let mut hessian = DMatrix::zeros(dim, dim);
        let unit = |i: usize| {
            let mut e = vec![0.0; dim];
            e[i] = 1.0;
            e
        };
        // T is quadratic in ν: these differences are exact up to rounding
        for i in 0..dim {
            hessian[(i, i)] = 2.0 * ke(&unit(i));
            for j in 0..i {
                let mut e = unit(i);
                e[j] = 1.0;
                let hij = ke(&e) - ke(&unit(i)) - ke(&unit(j));
                hessian[(i, j)] = hij;
                hessian[(j, i)] = hij;
            }
        }
        let err = max_abs(&(&h - &hessian)) / max_abs(&h);
        assert!(
            err < 1e-9,
            "H differs from the Hessian by {err:e} (relative)"
        );
        // a random ν: ½ νᵀ H ν is the naive energy
        let nu = random_vec(&mut rng, dim, 1.0);
        let e = 0.5 * DVector::from_column_slice(&nu).dot(&(&h * DVector::from_column_slice(&nu)));
        assert!((e - ke(&nu)).abs() <= 1e-12 * e);
    }
}

/// The spatial momentum the outputs report (`H_b ν` about the base CM, base coordinates) is
/// the gradient of the naive kinetic energy in the base twist, and `νᵀ H ν` twice that energy,
/// at random motions with non-zero momentum.
#[test]
fn momentum_is_the_gradient_of_the_naive_kinetic_energy() {
    let mut rng = StdRng::seed_from_u64(9);
    for _ in 0..5 {
        let params = random_robot(&mut rng);
        let mut sim = simulator(&params, Drive::Voltage);
        let n = sim.n_joints();
        let q = random_vec(&mut rng, n, 3.0);
        let nu = random_vec(&mut rng, 6 + n, 1.0);
        let (h, two_t) = sim.momentum_and_twice_energy(&q, &nu);
        let ke = |v: &[f64]| naive_kinetic_energy(&params, &q, v);
        let scale = h.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        assert!(scale > 0.1, "{h:?}");
        for i in 0..6 {
            // T is quadratic: the central difference is exact up to rounding
            let (mut up, mut down) = (nu.clone(), nu.clone());
            up[i] += 1.0;
            down[i] -= 1.0;
            let gradient = 0.5 * (ke(&up) - ke(&down));
            assert!(
                (h[i] - gradient).abs() <= 1e-12 * scale,
                "{i}: {} vs {gradient}",
                h[i]
            );
        }
        assert!((two_t - 2.0 * ke(&nu)).abs() <= 1e-12 * two_t);
    }
}

#[test]
fn bias_force_matches_christoffel_symbols_of_the_mass_matrix() {
    // Base on SE(3) with body twist (Euler–Poincaré), joints by Lagrange:
    // C_base = Ḣ_b ν + v0 ×* (H_b ν),  C_k = (Ḣ ν)_k - ½ νᵀ (∂H/∂q_k) ν.
    let mut rng = StdRng::seed_from_u64(4);
    for _ in 0..5 {
        let params = random_robot(&mut rng);
        let mut sim = simulator(&params, Drive::Voltage);
        let n = sim.n_joints();
        let dim = 6 + sim.n_joints();
        let q = random_vec(&mut rng, n, 3.0);
        let nu = DVector::from_vec(random_vec(&mut rng, dim, 1.0));
        // ∂H/∂q_j by the 4th-order central difference
        let step = 1e-3;
        let dh: Vec<DMatrix<f64>> = (0..n)
            .map(|j| {
                let mut at = |s: f64| {
                    let mut qs = q.clone();
                    qs[j] += s * step;
                    sim.mass_matrix(&qs)
                };
                (at(-2.0) - at(2.0) + (at(1.0) - at(-1.0)) * 8.0) / (12.0 * step)
            })
            .collect();
        let h = sim.mass_matrix(&q);
        let mut h_dot = DMatrix::zeros(dim, dim);
        for (j, d) in dh.iter().enumerate() {
            h_dot += d * nu[6 + j];
        }
        let mut expected = &h_dot * &nu;
        let hb = &h * &nu;
        let (w, v) = (nu.fixed_rows::<3>(0), nu.fixed_rows::<3>(3));
        let (m, f) = (hb.fixed_rows::<3>(0), hb.fixed_rows::<3>(3));
        let ang = w.cross(&m) + v.cross(&f);
        let lin = w.cross(&f);
        for r in 0..3 {
            expected[r] += ang[r];
            expected[3 + r] += lin[r];
        }
        for (k, d) in dh.iter().enumerate() {
            expected[6 + k] -= 0.5 * nu.dot(&(d * &nu));
        }
        let c = sim.bias_force(&q, nu.as_slice());
        let scale = c.amax().max(expected.amax());
        let err = (&c - &expected).amax() / scale;
        assert!(
            err < 1e-9,
            "C differs from the Christoffel form by {err:e} (relative)"
        );
    }
}

/// The forward solve (Schur complement over the arms) satisfies `H ν̇ + C = [0; τ]` with the
/// dense `H` and `C`, and the free-floating inverse dynamics inverts it: the torques for the
/// joint accelerations it gives are `τ` again, and without the bias they are the linear part.
#[test]
fn forward_and_free_floating_inverse_dynamics_invert_each_other() {
    let mut rng = StdRng::seed_from_u64(8);
    let mut longest_arm = 0;
    for _ in 0..8 {
        let params = random_robot(&mut rng);
        longest_arm = longest_arm.max(params.arms.iter().map(|a| a.joints.len()).max().unwrap());
        let mut sim = simulator(&params, Drive::Voltage);
        let n = sim.n_joints();
        let q = random_vec(&mut rng, n, 3.0);
        let nu = random_vec(&mut rng, 6 + n, 1.0);
        let tau = random_vec(&mut rng, n, 2.0);
        let acc = sim.accelerations(&q, &nu, &tau);
        let residual =
            sim.mass_matrix(&q) * DVector::from_column_slice(&acc) + sim.bias_force(&q, &nu);
        let scale = residual.amax().max(1.0);
        let wrench = [0.0; 6].iter().chain(&tau);
        for (r, (got, want)) in residual.iter().zip(wrench).enumerate() {
            assert!(
                (got - want).abs() <= 1e-10 * scale,
                "row {r}: {got} for {want}"
            );
        }
        let qdd = &acc[6..];
        let back = sim.free_floating_torques(&q, &nu, qdd, true);
        let linear = sim.free_floating_torques(&q, &nu, qdd, false);
        let bias = sim.free_floating_torques(&q, &nu, &vec![0.0; n], true);
        for k in 0..n {
            assert!(
                (back[k] - tau[k]).abs() <= 1e-10 * scale,
                "joint {k}: {}",
                back[k]
            );
            assert!(
                (linear[k] + bias[k] - tau[k]).abs() <= 1e-10 * scale,
                "joint {k}"
            );
        }
    }
    assert!(longest_arm >= 3, "{longest_arm}");
}

#[test]
fn planar_mass_matrix_has_the_structure_of_the_papers_eq_8() {
    let params = paper();
    let mut sim = simulator(&params, Drive::Voltage);
    let h = sim.mass_matrix(&Q_PAPER);
    let m_total = params.total_mass();
    // M_base translational block = m_T E3
    for r in 0..3 {
        for c in 0..3 {
            let expect = if r == c { m_total } else { 0.0 };
            assert!((h[(3 + r, 3 + c)] - expect).abs() < 1e-12);
        }
    }
    // planar: the joints (axes +z) do not couple to ωx, ωy, vz
    for k in 0..4 {
        for r in [0, 1, 5] {
            assert_eq!(h[(r, 6 + k)], 0.0);
        }
    }
    // the two arms do not couple directly (M_Arms block-diagonal by arm)
    assert_eq!(h[(6, 8)], 0.0);
    assert_eq!(h[(7, 9)], 0.0);
    // elbow row: I2 + m2 l2² + N² J (rotor 2 on link 1, N = 1)
    let link = &params.arms[0].joints[1].link;
    let j = params.arms[0].joints[1].motor.J;
    let l = link.cm[0];
    assert!((h[(7, 7)] - (link.inertia.zz + link.mass * l * l + j)).abs() < 1e-12);
}

/// Natural scales of the momenta: √(2 m_T E) and √(2 E tr I_cm) (with I_cm the system's
/// rotational inertia about its CM), the magnitudes the momenta would have if all the kinetic
/// energy were in translation or in rigid rotation.
pub(super) fn momentum_scales(sim: &mut Simulator, state: &State, energy: f64) -> (f64, f64) {
    let n = sim.n_joints();
    let q = &state.x[13..13 + n];
    let h = sim.mass_matrix(q);
    let m = h[(3, 3)];
    let hv = Vector3::new(h[(2, 4)], h[(0, 5)], h[(1, 3)]);
    let ibar = h.fixed_view::<3, 3>(0, 0).into_owned();
    let i_cm = ibar - (Matrix3::identity() * hv.norm_squared() - hv * hv.transpose()) / m;
    (
        (2.0 * m * energy).sqrt(),
        (2.0 * energy * i_cm.trace()).sqrt(),
    )
}

#[test]
fn momentum_is_conserved_and_cm_fixed_under_random_voltages() {
    let params = paper();
    let mut sim = simulator(&params, Drive::Voltage);
    let mut rng = StdRng::seed_from_u64(1);
    let mut state = sim
        .initial_state(&base(0.3, -0.2, 0.4), &Q_PAPER, &[0.0; 4])
        .unwrap();
    let mut inputs = Inputs::zeros(4);
    let cm0 = sim.outputs(&state, &inputs).unwrap().cm;
    let (mut worst_p, mut worst_l, mut worst_cm) = (0.0f64, 0.0f64, 0.0f64);
    // 100 ms communication steps: the integrator works at its tolerance, not at the step cap
    let dt = 0.1;
    for step in 0..100 {
        if step % 5 == 0 {
            for v in inputs.voltage.iter_mut() {
                *v = rng.random_range(-0.5..0.5);
            }
        }
        sim.advance(&mut state, step as f64 * dt, dt, &inputs)
            .unwrap();
        let out = sim.outputs(&state, &inputs).unwrap().clone();
        let (sp, sl) = momentum_scales(&mut sim, &state, out.energy);
        worst_p = worst_p.max(out.momentum.norm() / sp);
        worst_l = worst_l.max(out.angular_momentum.norm() / sl);
        worst_cm = worst_cm.max((out.cm - cm0).norm());
    }
    let out = sim.outputs(&state, &inputs).unwrap();
    assert!(out.energy > 1e-3, "the test must actually move the robot");
    println!("relative |p| {worst_p:e}, relative |L| {worst_l:e}, CM drift {worst_cm:e} m");
    assert!(worst_p < 1e-10, "linear momentum {worst_p:e}");
    assert!(worst_l < 1e-10, "angular momentum {worst_l:e}");
    assert!(worst_cm < 1e-10, "CM drift {worst_cm:e}");
}

#[test]
fn momentum_and_energy_are_conserved_for_random_3d_robots_with_gears() {
    let mut rng = StdRng::seed_from_u64(7);
    for _ in 0..3 {
        let mut params = random_robot(&mut rng);
        // lossless and nearly uncoupled motors for the energy check
        for joint in params.arms.iter_mut().flat_map(|a| a.joints.iter_mut()) {
            joint.motor.b = 0.0;
            joint.motor.K = 1e-12;
        }
        let mut sim = simulator(&params, Drive::Voltage);
        let n = sim.n_joints();
        let dq = random_vec(&mut rng, n, 1.0);
        let q = random_vec(&mut rng, n, 3.0);
        let mut state = sim.initial_state(&base(0.1, 0.2, 0.3), &q, &dq).unwrap();
        let inputs = Inputs::zeros(n);
        let out0 = sim.outputs(&state, &inputs).unwrap().clone();
        let (mut worst_p, mut worst_l, mut worst_e, mut worst_cm) =
            (0.0f64, 0.0f64, 0.0f64, 0.0f64);
        for step in 0..20 {
            sim.advance(&mut state, step as f64 * 0.1, 0.1, &inputs)
                .unwrap();
            let out = sim.outputs(&state, &inputs).unwrap().clone();
            let (sp, sl) = momentum_scales(&mut sim, &state, out.energy);
            worst_p = worst_p.max(out.momentum.norm() / sp);
            worst_l = worst_l.max(out.angular_momentum.norm() / sl);
            worst_e = worst_e.max((out.energy - out0.energy).abs() / out0.energy);
            worst_cm = worst_cm.max((out.cm - out0.cm).norm());
        }
        println!("3D: |p| {worst_p:e}, |L| {worst_l:e}, energy {worst_e:e}, CM {worst_cm:e} m");
        assert!(worst_p < 1e-10 && worst_l < 1e-10 && worst_cm < 1e-10);
        assert!(worst_e < 1e-9);
    }
}

#[test]
fn energy_is_conserved_in_free_motion() {
    let mut params = paper();
    for joint in params.arms.iter_mut().flat_map(|a| a.joints.iter_mut()) {
        // motors practically disconnected (validate wants K > 0), no friction
        joint.motor.K = 1e-12;
        joint.motor.b = 0.0;
    }
    let mut sim = simulator(&params, Drive::Voltage);
    let mut state = sim
        .initial_state(&base(0.0, 0.0, 0.0), &Q_PAPER, &[0.5, -1.0, 0.8, 1.5])
        .unwrap();
    let inputs = Inputs::zeros(4);
    let e0 = sim.outputs(&state, &inputs).unwrap().energy;
    let mut worst = 0.0f64;
    for step in 0..100 {
        sim.advance(&mut state, step as f64 * 0.1, 0.1, &inputs)
            .unwrap();
        let e = sim.outputs(&state, &inputs).unwrap().energy;
        worst = worst.max((e - e0).abs() / e0);
    }
    println!("relative energy error {worst:e}");
    assert!(worst < 1e-9, "energy drift {worst:e}");
}

#[test]
fn default_robot_stays_in_its_plane() {
    let params = paper();
    let mut sim = simulator(&params, Drive::Voltage);
    let mut state = sim
        .initial_state(&base(0.0, 0.0, 0.2), &Q_PAPER, &[0.1, -0.2, 0.3, 0.0])
        .unwrap();
    let mut inputs = Inputs::zeros(4);
    inputs.voltage.copy_from_slice(&[0.3, -0.2, 0.1, 0.4]);
    for step in 0..50 {
        sim.advance(&mut state, step as f64 * 0.1, 0.1, &inputs)
            .unwrap();
        let out = sim.outputs(&state, &inputs).unwrap();
        for v in [
            out.base_position.z,
            out.base_roll,
            out.base_pitch,
            out.base_velocity.z,
            out.base_omega.x,
            out.base_omega.y,
            out.momentum.z,
            out.angular_momentum.x,
            out.angular_momentum.y,
        ] {
            assert!(v.abs() < 1e-12, "out of plane: {v:e}");
        }
    }
}

/// A locked elbow is exactly a rigid link: compare with the robot whose two links are merged
/// into one body (planar, so only the z inertia matters; the locked rotor 2 adds its axial J).
#[test]
fn locked_joint_behaves_as_one_rigid_link() {
    let mut locked = paper();
    locked.arms[0].joints[1].lock = true;
    let mut merged = locked.clone();
    let (l1, l2) = (
        locked.arms[0].joints[0].link.clone(),
        locked.arms[0].joints[1].link.clone(),
    );
    let (a1, a2) = (
        locked.arms[0].joints[1].origin.xyz[0],
        locked.arms[0].tip[0],
    );
    let m = l1.mass + l2.mass;
    let l = (l1.mass * l1.cm[0] + l2.mass * (a1 + l2.cm[0])) / m;
    // planar: only the z inertia matters; the locked rotor 2 adds its axial J
    let inertia = l1.inertia.zz
        + l1.mass * (l - l1.cm[0]).powi(2)
        + l2.inertia.zz
        + l2.mass * (a1 + l2.cm[0] - l).powi(2)
        + locked.arms[0].joints[1].motor.J;
    merged.arms[0].joints.truncate(1);
    merged.arms[0].joints[0].link = Link {
        mass: m,
        cm: [l, 0.0, 0.0],
        inertia: Inertia::diagonal(inertia, inertia, inertia),
    };
    merged.arms[0].tip = [a1 + a2, 0.0, 0.0];
    let mut sim_locked = simulator(&locked, Drive::Voltage);
    let mut sim_merged = simulator(&merged, Drive::Voltage);
    let mut s_locked = sim_locked
        .initial_state(
            &base(0.0, 0.0, 0.0),
            &[0.2, 0.0, 3.0, -0.5],
            &[0.1, 0.0, 0.2, -0.3],
        )
        .unwrap();
    let mut s_merged = sim_merged
        .initial_state(&base(0.0, 0.0, 0.0), &[0.2, 3.0, -0.5], &[0.1, 0.2, -0.3])
        .unwrap();
    let mut in_locked = Inputs::zeros(4);
    in_locked.voltage.copy_from_slice(&[0.3, 0.5, -0.2, 0.1]);
    let mut in_merged = Inputs::zeros(3);
    in_merged.voltage.copy_from_slice(&[0.3, -0.2, 0.1]);
    for step in 0..50 {
        let t = step as f64 * 0.1;
        sim_locked
            .advance(&mut s_locked, t, 0.1, &in_locked)
            .unwrap();
        sim_merged
            .advance(&mut s_merged, t, 0.1, &in_merged)
            .unwrap();
    }
    let a = sim_locked.outputs(&s_locked, &in_locked).unwrap().clone();
    let b = sim_merged.outputs(&s_merged, &in_merged).unwrap().clone();
    assert_eq!(a.joints[1].q, 0.0);
    assert_eq!(a.joints[1].dq, 0.0);
    assert!((a.base_theta - b.base_theta).abs() < 1e-8);
    assert!((a.joints[0].q - b.joints[0].q).abs() < 1e-8);
    assert!((a.joints[3].q - b.joints[2].q).abs() < 1e-8);
    assert!((a.tips[0].position - b.tips[0].position).norm() < 1e-8);
    // the locked motor still has current (no back-EMF), and the lock carries a torque
    assert!(a.joints[1].current > 0.0);
    assert!(a.joints[1].torque.abs() > 1e-6);
}

/// The rest-to-rest quintic from `q0` to `q1` over `duration`: `(q, dq, ddq, dddq, ddddq)`
/// at `t`.
fn quintic(q0: f64, q1: f64, t: f64, duration: f64) -> (f64, f64, f64, f64, f64) {
    let s = (t / duration).clamp(0.0, 1.0);
    let d = q1 - q0;
    let (p, v, a, j, snap) = if t >= duration {
        (1.0, 0.0, 0.0, 0.0, 0.0)
    } else {
        (
            s * s * s * (10.0 - 15.0 * s + 6.0 * s * s),
            30.0 * s * s * (1.0 - s) * (1.0 - s) / duration,
            60.0 * s * (1.0 - s) * (1.0 - 2.0 * s) / duration.powi(2),
            60.0 * (1.0 - 6.0 * s + 6.0 * s * s) / duration.powi(3),
            360.0 * (2.0 * s - 1.0) / duration.powi(4),
        )
    };
    (q0 + d * p, d * v, d * a, d * j, d * snap)
}

/// The servo on the paper robot following quintics of every joint over 10 s at 1 ms
/// communication steps: `(max tracking error, final error, peak |V|, max voltage jump at
/// the communication points)`, angles in rad.
fn servo_run(gains: ServoGains) -> (f64, f64, f64, f64) {
    let params = paper();
    let mut sim = Simulator::new(&params, Drive::Servo, gains, Tolerance::default()).unwrap();
    let q_final = [30.0 * DEG, 30.0 * DEG, 140.0 * DEG, -40.0 * DEG];
    let mut state = sim
        .initial_state(&base(0.0, 0.0, 0.0), &Q_PAPER, &[0.0; 4])
        .unwrap();
    let mut inputs = Inputs::zeros(4);
    let (duration, dt) = (10.0, 1e-3);
    let (mut worst, mut worst_v, mut worst_jump) = (0.0f64, 0.0f64, 0.0f64);
    let set_refs = |inputs: &mut Inputs, t: f64| {
        for k in 0..4 {
            (
                inputs.q_ref[k],
                inputs.dq_ref[k],
                inputs.ddq_ref[k],
                inputs.dddq_ref[k],
                inputs.ddddq_ref[k],
            ) = quintic(Q_PAPER[k], q_final[k], t, duration);
        }
        inputs.age = 0.0;
    };
    // a second past the motion: the robot must come to rest on the target
    let steps = ((duration + 1.0) / dt).round() as usize;
    for step in 0..steps {
        let t = step as f64 * dt;
        set_refs(&mut inputs, t);
        let v = sim.outputs(&state, &inputs).unwrap().joints.iter();
        worst_v = v.fold(worst_v, |a, j| a.max(j.voltage.abs()));
        sim.advance(&mut state, t, dt, &inputs).unwrap();
        // the voltage applied at the end of the step is the one the next step starts with
        inputs.age = dt;
        let v_end: Vec<f64> = sim
            .outputs(&state, &inputs)
            .unwrap()
            .joints
            .iter()
            .map(|j| j.voltage)
            .collect();
        set_refs(&mut inputs, t + dt);
        let out = sim.outputs(&state, &inputs).unwrap();
        for k in 0..4 {
            // the quintic's jerk jumps at its start and end: there the voltage must jump
            if t > 0.0 && t + dt < duration {
                worst_jump = worst_jump.max((out.joints[k].voltage - v_end[k]).abs());
            }
            worst = worst.max((out.joints[k].q - inputs.q_ref[k]).abs());
        }
    }
    let out = sim.outputs(&state, &inputs).unwrap();
    let final_err = (0..4)
        .map(|k| (out.joints[k].q - q_final[k]).abs())
        .fold(0.0, f64::max);
    assert!(out.base_theta.abs() > 1.0 * DEG, "the base must react");
    (worst, final_err, worst_v, worst_jump)
}

#[test]
#[cfg_attr(debug_assertions, ignore = "11 s at 1 ms steps: run with --release")]
fn servo_tracks_a_quintic_rest_to_rest_motion() {
    let (worst, final_err, worst_v, worst_jump) = servo_run(ServoGains::default());
    println!(
        "servo: max error {worst:.2e} rad, final {final_err:.2e} rad, peak |V| {worst_v:.3} V, \
         V jump at communication points {worst_jump:.1e} V"
    );
    // observed: 8.2e-13 rad, 4.9e-15 rad, 0.33 V, 2.1e-8 V (with the references' snap)
    assert!(worst < 1e-11, "tracking error {worst:e} rad");
    assert!(final_err < 1e-13, "final error {final_err:e} rad");
    assert!(worst_v <= ServoGains::default().v_max);
    // The references are extrapolated with their snap and the current's rate is fed forward,
    // so the voltage is continuous across communication points but for the jerk's change
    // over a step the extrapolation misses (h²/2·q⁽⁵⁾), which the current's rate carries.
    assert!(
        worst_jump < 1e-6,
        "servo voltage jumps by {worst_jump:e} V between steps"
    );
}

/// With every feedback gain 0 the servo is pure feedforward: on the exact model and from rest
/// it must follow the references by itself, so that any missing feedforward term (back-EMF,
/// the rotor's viscous loss, the reference acceleration, the current's rate, the gears)
/// shows. The references are a cubic motion from rest set once and held for 10 s, so the
/// servo's extrapolation of them is exact (observed error 1.7e-14 rad).
#[test]
#[cfg_attr(debug_assertions, ignore = "10 s at 1 ms steps: run with --release")]
fn feedforward_alone_tracks_the_exact_model() {
    let params = geared_paper();
    let gains = feedforward_only();
    let mut sim = Simulator::new(&params, Drive::Servo, gains, Tolerance::default()).unwrap();
    let mut state = sim
        .initial_state(&base(0.0, 0.0, 0.0), &Q_PAPER, &[0.0; 4])
        .unwrap();
    let jerk = [1.8e-3, -1.2e-3, 0.9e-3, 1.5e-3];
    let mut inputs = Inputs::zeros(4);
    inputs.q_ref.copy_from_slice(&Q_PAPER);
    inputs.dddq_ref.copy_from_slice(&jerk);
    let dt = 1e-3;
    let mut worst = 0.0f64;
    for step in 0..10_000 {
        let t = step as f64 * dt;
        sim.advance(&mut state, t, dt, &inputs).unwrap();
        inputs.age += dt;
        let t = t + dt;
        let out = sim.outputs(&state, &inputs).unwrap();
        for k in 0..4 {
            let q_ref = Q_PAPER[k] + jerk[k] * t * t * t / 6.0;
            worst = worst.max((out.joints[k].q - q_ref).abs());
        }
    }
    let moved = jerk[0] * 1000.0 / 6.0;
    println!("feedforward only: max error {worst:.2e} rad over a {moved:.2} rad motion");
    assert!(worst < 1e-13, "{worst:e}");
}

fn run_voltage_schedule(sim: &mut Simulator, state: &mut State, dt: f64, t_end: f64) {
    let mut inputs = Inputs::zeros(4);
    let steps = (t_end / dt).round() as usize;
    for step in 0..steps {
        let t = step as f64 * dt;
        // piecewise constant on 100 ms intervals, the same for both step sizes
        let interval = (t / 0.1 + 1e-9).floor();
        for (k, v) in inputs.voltage.iter_mut().enumerate() {
            *v = 0.3 * (0.7 * interval + k as f64).sin();
        }
        sim.advance(state, t, dt, &inputs).unwrap();
    }
}

#[test]
#[cfg_attr(debug_assertions, ignore = "10 s at 1 ms steps: run with --release")]
fn results_do_not_depend_on_the_communication_step() {
    let params = paper();
    let mut sim = simulator(&params, Drive::Voltage);
    let start = sim
        .initial_state(&base(0.0, 0.0, 0.0), &Q_PAPER, &[0.0; 4])
        .unwrap();
    let mut fine = start.clone();
    run_voltage_schedule(&mut sim, &mut fine, 1e-3, 10.0);
    let mut coarse = start;
    run_voltage_schedule(&mut sim, &mut coarse, 0.1, 10.0);
    let diff = (0..4)
        .map(|k| (fine.x[13 + k] - coarse.x[13 + k]).abs())
        .fold(0.0, f64::max);
    let base = (sim.outputs(&fine, &Inputs::zeros(4)).unwrap().base_theta
        - sim.outputs(&coarse, &Inputs::zeros(4)).unwrap().base_theta)
        .abs();
    println!("1 ms vs 100 ms: max joint difference {diff:e} rad, base {base:e} rad");
    assert!(fine.x[13].abs() > 0.1, "the robot must move");
    assert!(diff < 1e-8 && base < 1e-8);
}

#[test]
fn restored_state_replays_bit_identically() {
    let params = paper();
    let mut sim = simulator(&params, Drive::Servo);
    let mut state = sim
        .initial_state(&base(0.0, 0.0, 0.0), &Q_PAPER, &[0.0; 4])
        .unwrap();
    let mut inputs = Inputs::zeros(4);
    let run = |sim: &mut Simulator, state: &mut State, inputs: &mut Inputs, from: usize| {
        for step in from..from + 200 {
            let t = step as f64 * 0.01;
            for k in 0..4 {
                (
                    inputs.q_ref[k],
                    inputs.dq_ref[k],
                    inputs.ddq_ref[k],
                    inputs.dddq_ref[k],
                    inputs.ddddq_ref[k],
                ) = quintic(Q_PAPER[k], Q_PAPER[k] + 0.3, t, 4.0);
            }
            sim.advance(state, t, 0.01, inputs).unwrap();
        }
    };
    run(&mut sim, &mut state, &mut inputs, 0);
    let saved = postcard::to_allocvec(&state).unwrap();
    let snapshot = state.clone();
    run(&mut sim, &mut state, &mut inputs, 200);
    let mut restored: State = postcard::from_bytes(&saved).unwrap();
    assert_eq!(restored, snapshot);
    run(&mut sim, &mut restored, &mut inputs, 200);
    assert_eq!(restored, state, "replay differs");
    assert!(
        restored
            .x
            .iter()
            .zip(&state.x)
            .all(|(a, b)| a.to_bits() == b.to_bits())
    );
}

#[test]
fn bad_parameters_and_inputs_are_refused() {
    let params = paper();
    let gains = ServoGains::default();
    let tol = Tolerance::default();
    let bad_vmax = ServoGains {
        v_max: 0.0,
        ..gains
    };
    assert!(Simulator::new(&params, Drive::Servo, bad_vmax, tol).is_err());
    let bad_kp = ServoGains { kp: -1.0, ..gains };
    assert!(Simulator::new(&params, Drive::Servo, bad_kp, tol).is_err());
    let bad_tol = Tolerance { rtol: 0.0, ..tol };
    assert!(Simulator::new(&params, Drive::Voltage, gains, bad_tol).is_err());
    let mut bad_params = params.clone();
    bad_params.arms[0].joints[0].link.mass = -1.0;
    assert!(Simulator::new(&bad_params, Drive::Voltage, gains, tol).is_err());

    let mut locked = params.clone();
    locked.arms[1].joints[1].lock = true;
    let mut sim = simulator(&locked, Drive::Voltage);
    let err = sim
        .initial_state(&base(0.0, 0.0, 0.0), &Q_PAPER, &[0.0, 0.0, 0.0, 0.1])
        .unwrap_err();
    assert_eq!(
        err,
        SimError::LockedJointMoves {
            joint: 3,
            rate: 0.1
        }
    );
    assert!(
        sim.initial_state(&base(f64::NAN, 0.0, 0.0), &Q_PAPER, &[0.0; 4])
            .is_err()
    );
    assert!(
        sim.initial_state(&base(0.0, 0.0, 0.0), &Q_PAPER[..3], &[0.0; 3])
            .is_err()
    );

    let mut state = sim
        .initial_state(&base(0.0, 0.0, 0.0), &Q_PAPER, &[0.0; 4])
        .unwrap();
    let before = state.clone();
    let mut inputs = Inputs::zeros(4);
    inputs.voltage[2] = f64::NAN;
    assert!(sim.advance(&mut state, 0.0, 0.01, &inputs).is_err());
    assert!(sim.outputs(&state, &inputs).is_err());
    inputs.voltage[2] = 0.0;
    assert!(sim.advance(&mut state, 0.0, 0.0, &inputs).is_err());
    assert!(
        sim.advance(&mut state, 0.0, f64::INFINITY, &inputs)
            .is_err()
    );
    assert_eq!(state, before);
    assert!(
        sim.advance(&mut state, 0.0, 0.01, &Inputs::zeros(3))
            .is_err()
    );
}

#[test]
fn outputs_at_the_start_are_consistent() {
    let params = paper();
    let mut sim = simulator(&params, Drive::Voltage);
    let state = sim
        .initial_state(
            &base(1.0, 2.0, 10.0 * DEG),
            &Q_PAPER,
            &[0.2, 0.0, -0.1, 0.3],
        )
        .unwrap();
    let inputs = Inputs::zeros(4);
    let out = sim.outputs(&state, &inputs).unwrap();
    assert!((out.base_theta - 10.0 * DEG).abs() < 1e-15);
    assert!(out.momentum.norm() < 1e-14 && out.angular_momentum.norm() < 1e-14);
    // mission tip at zero base rotation would be (1 + 0.5 + 0.4 + 0.3 cos 30°, ...) rotated
    let rot = Rotation3::from_axis_angle(&Vector3::z_axis(), 10.0 * DEG);
    let tip = Vector3::new(1.0, 2.0, 0.0)
        + rot
            * Vector3::new(
                0.9 + 0.3 * (30.0 * DEG).cos(),
                0.3 * (30.0 * DEG).sin(),
                0.0,
            );
    assert!((out.tips[0].position - tip).norm() < 1e-14);
    assert!((out.joints[1].theta - 40.0 * DEG).abs() < 1e-15);
    assert!((out.joints[3].theta - 160.0 * DEG).abs() < 1e-14);
    // joint torque of a free joint: N (K i - b N dq)
    let motor = &params.arms[1].joints[1].motor;
    assert!((out.joints[3].torque + motor.b * 0.3).abs() < 1e-18);
}

#[test]
fn arms_without_free_joints_are_handled() {
    let mut params = paper();
    for joint in params.arms.iter_mut().flat_map(|a| a.joints.iter_mut()) {
        joint.lock = true;
    }
    let mut sim = simulator(&params, Drive::Servo);
    let q = [0.3, 0.2, 1.0, 0.5];
    let mut state = sim
        .initial_state(&base(0.0, 0.0, 0.0), &q, &[0.0; 4])
        .unwrap();
    let inputs = Inputs::zeros(4);
    let tip0 = sim.outputs(&state, &inputs).unwrap().tips[0].position;
    sim.advance(&mut state, 0.0, 0.5, &inputs).unwrap();
    let out = sim.outputs(&state, &inputs).unwrap();
    // a rigid robot at rest stays at rest
    assert_eq!(out.tips[0].position, tip0);
    assert_eq!(out.joints[2].q, 1.0);
    assert!(out.energy == 0.0);
}

/// The constraint torque reported for a locked joint is the torque that holds it: applied as
/// a motor torque to the same robot with the joint free, it gives the same accelerations and
/// zero acceleration of that joint.
#[test]
fn locked_joint_torque_is_the_holding_torque() {
    let mut locked = paper();
    locked.arms[0].joints[1].lock = true;
    let mut free = locked.clone();
    free.arms[0].joints[1].lock = false;
    let mut sim_locked = simulator(&locked, Drive::Voltage);
    let mut sim_free = simulator(&free, Drive::Voltage);
    let mut state = sim_locked
        .initial_state(&base(0.0, 0.0, 0.3), &Q_PAPER, &[0.4, 0.0, -0.2, 0.6])
        .unwrap();
    let mut inputs = Inputs::zeros(4);
    inputs.voltage.copy_from_slice(&[0.3, 0.2, -0.2, 0.1]);
    sim_locked.advance(&mut state, 0.0, 0.5, &inputs).unwrap();
    let hold = sim_locked.outputs(&state, &inputs).unwrap().joints[1].torque;
    assert!(hold.abs() > 1e-4);
    let motor = &locked.arms[0].joints[1].motor;
    let mut x_free = state.x.clone();
    x_free[13 + 2 * 4 + 1] = hold / (motor.N * motor.K); // current giving N K i = hold (dq = 0)
    let mut dx_locked = vec![0.0; state.x.len()];
    let mut dx_free = vec![0.0; state.x.len()];
    sim_locked
        .rhs(0.0, &state.x, &inputs, &mut dx_locked)
        .unwrap();
    sim_free.rhs(0.0, &x_free, &inputs, &mut dx_free).unwrap();
    let scale = dx_locked[7..21].iter().fold(0.0f64, |a, v| a.max(v.abs()));
    assert!(
        dx_free[13 + 4 + 1].abs() < 1e-12 * scale,
        "elbow accelerates"
    );
    for i in 7..21 {
        assert!(
            (dx_free[i] - dx_locked[i]).abs() < 1e-12 * scale,
            "component {i}"
        );
    }
}

/// The exact derivatives of the zero-momentum base twist in the joint angles equal central
/// differences of the twist itself on random 3D robots with rotors and gears (the planner's
/// Jacobian rests on them).
#[test]
fn zero_momentum_twist_derivatives_match_central_differences() {
    let mut rng = StdRng::seed_from_u64(1807);
    for _ in 0..12 {
        let robot = random_robot(&mut rng);
        let n = robot.n_joints();
        let mut map = MomentumMap::new(&robot).unwrap();
        let q = random_vec(&mut rng, n, 2.0);
        let dq = random_vec(&mut rng, n, 1.0);
        let mut d = vec![[0.0; 6]; n];
        let twist = map.base_twist_derivatives(&q, &dq, &mut d).unwrap();
        assert_eq!(twist, map.base_twist(&q, &dq).unwrap());
        let scale = twist.iter().fold(1e-3f64, |a, v| a.max(v.abs()));
        let h = 1e-5;
        for j in 0..n {
            let (mut plus, mut minus) = (q.clone(), q.clone());
            plus[j] += h;
            minus[j] -= h;
            let (tp, tm) = (
                map.base_twist(&plus, &dq).unwrap(),
                map.base_twist(&minus, &dq).unwrap(),
            );
            for r in 0..6 {
                let fd = (tp[r] - tm[r]) / (2.0 * h);
                let err = (fd - d[j][r]).abs();
                assert!(
                    err < 1e-8 * scale,
                    "joint {j}, row {r}: {} vs {fd} ({err:e})",
                    d[j][r]
                );
            }
        }
    }
}

/// The dual-number tangents of the right-hand side and the outputs: their values are the f64
/// evaluation's (the same code), their derivative parts the central differences of it, in random directions of the state and the inputs, random robots in both drives.
#[test]
fn rhs_and_outputs_tangents_match_central_differences() {
    use super::real::{Lanes, add_to_lane, constant, lane};
    let mut rng = StdRng::seed_from_u64(2026);
    for case in 0..8 {
        let robot = random_robot(&mut rng);
        let n = robot.n_joints();
        let drive = if case % 2 == 0 {
            Drive::Voltage
        } else {
            Drive::Servo
        };
        let gains = ServoGains {
            v_max: 1e9,
            ..ServoGains::default()
        };
        let mut sim = Simulator::new(&robot, drive, gains, Tolerance::default()).unwrap();
        let q = random_vec(&mut rng, n, 2.0);
        let dq = random_vec(&mut rng, n, 0.5);
        let mut state = sim.initial_state(&BasePose::default(), &q, &dq).unwrap();
        let len = state.x.len();
        for (v, r) in state.x.iter_mut().zip(random_vec(&mut rng, len, 0.3)) {
            *v += r;
        }
        normalize_quaternion(&mut state.x);
        let mut inputs = Inputs::zeros(n);
        for input in Input::ALL {
            inputs
                .signal_mut(input)
                .copy_from_slice(&random_vec(&mut rng, n, 0.5));
        }
        let x_dir = random_vec(&mut rng, len, 1.0);
        let mut u_dir = Inputs::zeros(n);
        for input in Input::ALL {
            u_dir
                .signal_mut(input)
                .copy_from_slice(&random_vec(&mut rng, n, 1.0));
        }
        // the direction in lane 3 (the others zero)
        let dual = |v: &[f64], d: &[f64]| -> Vec<Lanes> {
            let with = |(&v, &d): (&f64, &f64)| {
                let mut x = constant(v);
                add_to_lane(&mut x, 3, d);
                x
            };
            v.iter().zip(d).map(with).collect()
        };
        let x_dual = dual(&state.x, &x_dir);
        let mut u_dual = Inputs::<Lanes>::zeros(n);
        for input in Input::ALL {
            let values = dual(inputs.signal(input), u_dir.signal(input));
            u_dual.signal_mut(input).copy_from_slice(&values);
        }
        let mut dx_dual = vec![constant(0.0); len];
        sim.rhs_tangent(&x_dual, &u_dual, &mut dx_dual).unwrap();
        let mut outputs = Outputs::zeros(n, robot.arms.len());
        let mut tangent = Outputs::zeros(n, robot.arms.len());
        let mut dx_again = vec![constant(0.0); len];
        let out = sim
            .outputs_tangent(&x_dual, state.theta_branch, &u_dual, &mut dx_again)
            .unwrap();
        out.map_into(|d| d.re, &mut outputs);
        out.map_into(|d| lane(&d, 3), &mut tangent);
        let same = |a: &Lanes, b: &Lanes| a.same(*b);
        assert!(
            dx_again.iter().zip(&dx_dual).all(|(a, b)| same(a, b)),
            "case {case}"
        );
        // the values: the f64 code's (to rounding: a dual quotient multiplies by the inverse)
        let mut dx = vec![0.0; len];
        sim.rhs(0.0, &state.x, &inputs, &mut dx).unwrap();
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * (1.0 + b.abs());
        assert!(
            dx_dual.iter().zip(&dx).all(|(d, v)| close(d.re, *v)),
            "case {case}"
        );
        let values = sim.outputs(&state, &inputs).unwrap().clone();
        // the derivative parts: central differences along the direction
        let at = |sim: &mut Simulator, h: f64| {
            let mut s = state.clone();
            for (v, d) in s.x.iter_mut().zip(&x_dir) {
                *v += h * d;
            }
            let mut u = inputs.clone();
            for input in Input::ALL {
                for (v, d) in u.signal_mut(input).iter_mut().zip(u_dir.signal(input)) {
                    *v += h * d;
                }
            }
            let mut dx = vec![0.0; len];
            sim.rhs(0.0, &s.x, &u, &mut dx).unwrap();
            let out = sim.outputs(&s, &u).unwrap().clone();
            (dx, out)
        };
        let h = 1e-6;
        let ((dx_p, out_p), (dx_m, out_m)) = (at(&mut sim, h), at(&mut sim, -h));
        let scale = dx_dual.iter().fold(1.0f64, |m, d| m.max(lane(d, 3).abs()));
        for i in 0..len {
            let fd = (dx_p[i] - dx_m[i]) / (2.0 * h);
            let err = (fd - lane(&dx_dual[i], 3)).abs();
            assert!(
                err < 1e-6 * scale,
                "case {case}, dx[{i}]: {} vs {fd}",
                lane(&dx_dual[i], 3)
            );
        }
        let fields = |o: &Outputs| {
            let mut v: Vec<f64> = [
                o.base_position,
                o.base_velocity,
                o.base_omega,
                o.cm,
                o.momentum,
                o.angular_momentum,
            ]
            .iter()
            .flat_map(|v| v.iter().copied())
            .collect();
            v.extend(o.base_quaternion);
            v.extend([o.base_theta, o.base_pitch, o.base_roll, o.energy]);
            for j in &o.joints {
                v.extend([j.q, j.dq, j.theta, j.current, j.torque, j.voltage]);
            }
            for t in &o.tips {
                v.extend(t.position.iter().chain(t.velocity.iter()));
            }
            v
        };
        let (re, f64_values) = (fields(&outputs), fields(&values));
        assert!(
            re.iter().zip(&f64_values).all(|(a, b)| close(*a, *b)),
            "case {case}"
        );
        let (p, m, t) = (fields(&out_p), fields(&out_m), fields(&tangent));
        let scale = t.iter().fold(1.0f64, |a, v| a.max(v.abs()));
        for (i, ((p, m), t)) in p.iter().zip(&m).zip(&t).enumerate() {
            let fd = (p - m) / (2.0 * h);
            assert!(
                (fd - t).abs() < 1e-6 * scale,
                "case {case}, output {i}: {t} vs {fd}"
            );
        }
    }
}
