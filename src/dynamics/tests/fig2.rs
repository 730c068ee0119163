//! Paper Fig. 2, the validation case: base 400 kg and 300 kg m², both elbows locked straight,
//! the same voltage step on both shoulder motors. The paper: "the two end effectors ... plot a
//! circular trajectory ... with radius equal to the summation of their dynamic link lengths".
//!
//! # Geometry (virtual manipulator, Vafa & Dubowsky)
//! With the elbow locked straight, arm A is one rigid link of length `L_A = a1 + a2` at
//! absolute angle `θ_A`, mass `M_A = m1 + m2`, first moment `M_A l_A = m1 l1 + m2 (a1 + l2)`
//! about its shoulder. The rotors are massless, so with zero momentum the system CM `r_cm` is
//! fixed, and eliminating the base position from the CM definition gives, exactly,
//!   `tip_A = r_cm + R(θ0) w_A + D_A u(θ_A) - k_B u(θ_B)`,
//!   `w_A = s_A (1 - M_A/m_T) - s_B M_B/m_T`,  `D_A = L_A - M_A l_A/m_T`,  `k_B = M_B l_B/m_T`,
//! with `u(θ) = (cos θ, sin θ)` and `s_A, s_B` the shoulder mounts. `D_A` is the sum of the arm's
//! virtual (dynamic) link lengths `a1 - m1 l1/m_T` and `a2 - m2 (a1 + l2)/m_T`: the paper's
//! radius, which is `M_A l_A/m_T` (0.55 mm) shorter than `a1 + a2`.
//!
//! # The bound about a fixed centre
//! The virtual ground `g_A = r_cm + R(θ0) w_A - k_B u(θ_B)` moves with the base attitude and
//! with the other arm. About the fixed centre `c_A = g_A(0)`:
//!   `tip_A - c_A = D_A u(θ_A) + δ`,  `δ = (R(θ0) - R(θ0(0))) w_A - k_B (u(θ_B) - u(θ_B(0))) + Δr_cm`,
//! so `| |tip_A - c_A| - D_A | <= |δ| <= 2 |w_A| |sin(Δθ0/2)| + 2 k_B |sin(Δθ_B/2)| + |Δr_cm|`
//! (`|R(a) - R(b)| w = 2 |sin((a - b)/2)| |w|`, the same for `u`): the deviation from the circle of
//! radius `D_A` about the initial virtual ground is bounded by the base's rotation and the
//! other arm's swing. The base's rotation is itself predicted from angular momentum (below),
//! so the bound rests on the dynamics, not on the simulator's output alone. Tighter, with
//! `δ_r = u(θ_A)·δ` and `δ_t² = |δ|² - δ_r²`: `|tip_A - c_A| - D_A ∈ [δ_r, δ_r + δ_t²/(2 (D_A + δ_r))]`
//! (a bracket 2 µm wide here). The deviation stays a factor 4 below the simple bound because
//! the radial part of the base term partly cancels the other arm's term.
//!
//! # The base rotation from angular momentum
//! The case is point-symmetric about the base CM (mounts `±s0`, arm B at `θ_A + π`, equal
//! voltages), so the motion stays symmetric, the system CM is the base CM and the base does not
//! translate. Summing the angular momenta about the base CM (base `I0 ω0`; per arm: the links
//! `m_i p_i × ṗ_i + I_i θ̇_A` with `p_i = R(θ0) s + d_i u(θ_A)`, `d_1 = l1`, `d_2 = a1 + l2`;
//! the shoulder rotor on the base `J (ω0 + N q̇)`; the locked elbow rotor `J θ̇_A`) and setting
//! the total to zero gives, with `q = θ_A - θ0`,
//!   `dθ0/dq = -2 (N J + A + F s0 cos q) / (I0 + 2 (J + A + M s0² + 2 F s0 cos q))`,
//!   `A = I1 + I2 + J_elbow + m1 d1² + m2 d2²`,  `F = m1 d1 + m2 d2`,  `M = m1 + m2`,
//! integrated here by quadrature over the simulated shoulder angle.
//!
//! # Remark
//! By the point symmetry `u(θ_B) = -u(θ_A)`, so the virtual ground moves with the arm's own
//! angle, and the path is also, within the base-rotation term `2 s0 |sin(Δθ0/2)|`, the circle
//! of radius `a1 + a2` about the initial shoulder. The test checks that too, and that the
//! dynamic radius about the initial virtual ground is nevertheless the closer fixed circle
//! (0.71 mm against 1.35 mm over a 144° sweep).

// Index loops over the two arms read closer to the formulas than zipped iterators.
#![allow(clippy::needless_range_loop)]

use nalgebra::{Rotation3, Vector3};

use super::{DEG, base, simulator};
use crate::dynamics::*;
use crate::robot::tests::paper;
use crate::robot::{Arm, Base, Inertia, Robot};

/// What the validation case needs of one arm (two links, elbow locked straight along the
/// link frames' x axes, as in the paper robot).
struct ArmTerms {
    /// Shoulder mount in the base frame.
    mount: Vector3<f64>,
    /// `a1 + a2`.
    length: f64,
    /// The virtual (dynamic) link lengths `a1 - m1 l1/m_T`, `a2 - m2 (a1 + l2)/m_T`.
    virtual_links: [f64; 2],
    mass: f64,
    /// `m1 l1 + m2 (a1 + l2)` about the shoulder.
    first_moment: f64,
    /// `Σ m_i d_i²` plus the links' own inertias and the locked elbow rotor's `J`: the rigid
    /// arm's inertia about its shoulder.
    inertia: f64,
    /// The shoulder rotor's `J` and gear ratio.
    rotor: (f64, f64),
}

fn arm_terms(arm: &Arm, m_total: f64) -> ArmTerms {
    let (j1, j2) = (&arm.joints[0], &arm.joints[1]);
    let (a1, a2) = (j2.origin.xyz[0], arm.tip[0]);
    let (m1, m2) = (j1.link.mass, j2.link.mass);
    let (d1, d2) = (j1.link.cm[0], a1 + j2.link.cm[0]);
    ArmTerms {
        mount: j1.origin.translation(),
        length: a1 + a2,
        virtual_links: [a1 - m1 * d1 / m_total, a2 - m2 * d2 / m_total],
        mass: m1 + m2,
        first_moment: m1 * d1 + m2 * d2,
        inertia: j1.link.inertia.zz + j2.link.inertia.zz + j2.motor.J + m1 * d1 * d1 + m2 * d2 * d2,
        rotor: (j1.motor.J, j1.motor.N),
    }
}

fn u(theta: f64) -> Vector3<f64> {
    Vector3::new(theta.cos(), theta.sin(), 0.0)
}

/// `∫ f` over `[a, b]` by composite Simpson on 64 intervals (the integrand is smooth and
/// `b - a` is one communication step's worth of shoulder angle: error far below 1e-15).
fn simpson(f: impl Fn(f64) -> f64, a: f64, b: f64) -> f64 {
    let n = 64;
    let h = (b - a) / n as f64;
    let inner: f64 = (1..n)
        .map(|i| f(a + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 })
        .sum();
    (f(a) + f(b) + inner) * h / 3.0
}

#[test]
fn fig2_tips_stay_near_the_dynamic_radius_circle_about_the_initial_virtual_ground() {
    let mut robot = Robot {
        base: Base {
            mass: 400.0,
            inertia: Inertia::diagonal(300.0, 300.0, 300.0),
        },
        ..paper()
    };
    for arm in &mut robot.arms {
        arm.joints[1].lock = true;
    }
    let m_total = robot.total_mass();
    let terms = [
        arm_terms(&robot.arms[0], m_total),
        arm_terms(&robot.arms[1], m_total),
    ];

    // The radius from the masses and lengths, and the paper's claim about it: the sum of the
    // dynamic link lengths, shorter than a1 + a2 by (m1 l1 + m2 (a1 + l2))/m_T
    // = 0.2942 (0.2 + 0.55) / 401.1768 = 5.500069e-4 m for Table 2 on the 400 kg base.
    let radius = |a: usize| terms[a].virtual_links[0] + terms[a].virtual_links[1];
    for a in 0..2 {
        let shortening = terms[a].length - radius(a);
        assert!(
            (shortening - 5.500_068_797_6e-4).abs() < 1e-12,
            "radius {} m: a1 + a2 - radius = {shortening:e} m",
            radius(a)
        );
        assert!((radius(a) - 0.699_449_993_12).abs() < 1e-10);
    }

    let mut sim = simulator(&robot, Drive::Voltage);
    let q0 = [0.0, 0.0, std::f64::consts::PI, 0.0];
    let mut state = sim
        .initial_state(&base(0.0, 0.0, 0.0), &q0, &[0.0; 4])
        .unwrap();
    let mut inputs = Inputs::zeros(4);
    inputs.voltage.copy_from_slice(&[0.2, 0.0, 0.2, 0.0]);

    let other_term = |b: usize| terms[b].first_moment / m_total;
    let w = |a: usize| {
        let b = 1 - a;
        terms[a].mount * (1.0 - terms[a].mass / m_total)
            - terms[b].mount * (terms[b].mass / m_total)
    };
    let ground = |out: &Outputs, a: usize| {
        let b = 1 - a;
        let rot = Rotation3::from_axis_angle(&Vector3::z_axis(), out.base_theta);
        out.cm + rot * w(a) - u(out.joints[2 * b].theta) * other_term(b)
    };
    let out0 = sim.outputs(&state, &inputs).unwrap().clone();
    let centre = [ground(&out0, 0), ground(&out0, 1)];

    // dθ0/dq of the point-symmetric motion (module comment)
    let (i0, arm) = (robot.base.inertia.zz, &terms[0]);
    let (s0, (rotor_j, gear)) = (arm.mount.norm(), arm.rotor);
    let base_rate = |q: f64| {
        let coupling = arm.first_moment * s0 * q.cos();
        -2.0 * (gear * rotor_j + arm.inertia + coupling)
            / (i0 + 2.0 * (rotor_j + arm.inertia + arm.mass * s0 * s0 + 2.0 * coupling))
    };
    let mut predicted_turn = 0.0;
    let mut q_prev = q0[0];

    let (mut worst_dev, mut worst_bound, mut worst_ratio) = ([0.0f64; 2], [0.0f64; 2], 0.0f64);
    let (mut worst_turn_err, mut worst_turn, mut worst_symmetry) = (0.0f64, 0.0f64, 0.0f64);
    let (mut worst_moving, mut worst_shoulder, mut worst_second_order) = (0.0f64, 0.0f64, 0.0f64);
    let mut wrong_radius_caught = [0usize; 2];
    let mut samples = 0;
    for step in 0..200 {
        sim.advance(&mut state, step as f64 * 0.05, 0.05, &inputs)
            .unwrap();
        let out = sim.outputs(&state, &inputs).unwrap();
        samples += 1;
        for a in 0..2 {
            assert_eq!(out.joints[2 * a + 1].q, 0.0, "locked elbow moved");
        }
        // symmetric motion, base CM at rest (what the momentum prediction assumes)
        let q = out.joints[0].q;
        worst_symmetry = worst_symmetry
            .max((out.joints[2].q - std::f64::consts::PI - q).abs())
            .max((out.base_position - out0.base_position).norm());
        // the base rotation: simulated vs predicted from angular momentum
        predicted_turn += simpson(base_rate, q_prev, q);
        q_prev = q;
        let turn = out.base_theta - out0.base_theta;
        worst_turn_err = worst_turn_err.max((turn - predicted_turn).abs());
        worst_turn = worst_turn.max(turn.abs());
        let cm_drift = (out.cm - out0.cm).norm();
        for a in 0..2 {
            let b = 1 - a;
            let tip = out.tips[a].position;
            let distance = (tip - centre[a]).norm();
            let dev = (distance - radius(a)).abs();
            let swing = out.joints[2 * b].theta - out0.joints[2 * b].theta;
            // the base rotation as predicted from angular momentum (it equals the simulated
            // one to rounding, asserted below)
            let bound = 2.0 * w(a).norm() * (0.5 * predicted_turn).sin().abs()
                + 2.0 * other_term(b) * (0.5 * swing).sin().abs()
                + cm_drift;
            assert!(
                dev <= bound + 1e-12,
                "t = {:.2} s, arm {a}: {dev:e} m off the circle about the initial virtual \
                 ground, bound {bound:e} m",
                (step + 1) as f64 * 0.05
            );
            // tighter: to second order the deviation is the radial part of the centre's
            // displacement, `|tip - c| - D ∈ [δ_r, δ_r + δ_t²/(2 (D + δ_r))]`
            let rot = Rotation3::from_axis_angle(&Vector3::z_axis(), out.base_theta);
            let rot0 = Rotation3::from_axis_angle(&Vector3::z_axis(), out0.base_theta);
            let delta = (rot * w(a) - rot0 * w(a))
                - (u(out.joints[2 * b].theta) - u(out0.joints[2 * b].theta)) * other_term(b)
                + (out.cm - out0.cm);
            let radial = u(out.joints[2 * a].theta).dot(&delta);
            let tangential2 = delta.norm_squared() - radial * radial;
            let signed = distance - radius(a);
            assert!(
                signed >= radial - 1e-12
                    && signed <= radial + tangential2 / (2.0 * (radius(a) + radial)) + 1e-12,
                "arm {a}: deviation {signed:e} m, radial displacement of the centre {radial:e} m"
            );
            worst_second_order = worst_second_order.max(tangential2 / (2.0 * radius(a)));
            worst_dev[a] = worst_dev[a].max(dev);
            worst_bound[a] = worst_bound[a].max(bound);
            worst_ratio = worst_ratio.max(dev / bound);
            // the same check with the radius a1 + a2 fails: the test resolves the 0.55 mm
            if (distance - terms[a].length).abs() > bound {
                wrong_radius_caught[a] += 1;
            }
            // kinematic consistency (exact by forward kinematics for any motion, so not a
            // test of the dynamics): radius D about the virtual ground moving with the base
            // and the other arm
            worst_moving = worst_moving.max(((tip - ground(out, a)).norm() - radius(a)).abs());
            // Remark (point symmetry): the virtual ground then moves with the arm's own angle
            // (u(θ_B) = -u(θ_A)), and the same path is also the circle of radius a1 + a2
            // about the initial shoulder, within the base-rotation term alone.
            let shoulder0 = out0.base_position + rot0 * terms[a].mount;
            let dev_shoulder = ((tip - shoulder0).norm() - terms[a].length).abs();
            let bound_shoulder = 2.0 * s0 * (0.5 * turn).sin().abs()
                + (out.base_position - out0.base_position).norm();
            assert!(dev_shoulder <= bound_shoulder + 1e-12);
            worst_shoulder = worst_shoulder.max(dev_shoulder);
        }
    }
    let out = sim.outputs(&state, &inputs).unwrap();
    let sweep = out.joints[0].q - q0[0];
    println!(
        "radius {:.9} m = a1 + a2 - {:.4e} m; shoulder swept {:.1} deg, base turned {:.4} deg \
         (momentum prediction off by {worst_turn_err:.1e} rad); deviation about the initial \
         virtual ground: mission {:.3e} m (bound {:.3e}), balance {:.3e} m (bound {:.3e}), \
         worst dev/bound {worst_ratio:.2}; radius a1 + a2 violates the bound at {:?} of \
         {samples} samples; symmetry {worst_symmetry:.1e}; moving ground {worst_moving:.1e} m; \
         radial bracket width {worst_second_order:.1e} m; circle of radius a1 + a2 about the initial \
         shoulder {worst_shoulder:.3e} m",
        radius(0),
        terms[0].length - radius(0),
        sweep / DEG,
        worst_turn / DEG,
        worst_dev[0],
        worst_bound[0],
        worst_dev[1],
        worst_bound[1],
        wrong_radius_caught,
    );
    assert!(sweep > 1.0, "the shoulder must actually turn");
    assert!(worst_symmetry < 1e-12, "symmetry lost: {worst_symmetry:e}");
    assert!(
        worst_turn_err < 1e-9 * worst_turn,
        "base rotation {worst_turn:e} rad differs from the momentum prediction by \
         {worst_turn_err:e}"
    );
    for a in 0..2 {
        // not trivially far below the bound: the bound is what the deviation is made of (the
        // gap, 0.71 mm against 2.69 mm, is the cancellation the radial bracket resolves)
        assert!(
            worst_dev[a] > 0.2 * worst_bound[a],
            "arm {a}: deviation {:e} m, bound {:e} m",
            worst_dev[a],
            worst_bound[a]
        );
        assert!(
            wrong_radius_caught[a] > 0,
            "the bound does not resolve a1 + a2 from the dynamic radius"
        );
    }
    // the dynamic radius about the initial virtual ground describes the path better than the
    // naive circle of radius a1 + a2 about the initial shoulder
    assert!(worst_dev[0].max(worst_dev[1]) < 0.6 * worst_shoulder);
    assert!(
        worst_moving < 1e-12,
        "tip off the moving circle by {worst_moving:e} m"
    );
}
