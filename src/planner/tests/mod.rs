//! Tests of the paper planner: plans, refusals, the exact model (`math` the transform and the
//! numerics; the search brackets of `arm` are tested in `arm/tests.rs`, beside their privates).

mod math;

use std::f64::consts::PI;

use nalgebra::{Matrix4, Vector2, Vector4};
use rand::{Rng, SeedableRng, rngs::StdRng};

use super::*;
use crate::robot::Robot;

fn deg(x: f64) -> f64 {
    x.to_radians()
}

fn params() -> Robot {
    crate::robot::tests::paper()
}

/// The paper's section 4 example in the paper's planning model: mission (0°, 30°) → (30°,
/// 60°), balance (180°, 150°) → (140°, 100°), base from 0°, T = 10 s from t = 0, `b4` and
/// split chosen by the planner.
fn paper_spec(base_theta_final: f64) -> PlanSpec {
    let arm = |start: [f64; 2], end: [f64; 2]| ArmSpec {
        theta_start: start.map(deg),
        theta_final: end.map(deg),
        b4: None,
        share: None,
    };
    PlanSpec {
        model: PlanningModel::Paper,
        t_start: 0.0,
        duration: 10.0,
        base_theta_start: 0.0,
        base_theta_final,
        arms: vec![
            arm([0.0, 30.0], [30.0, 60.0]),
            arm([180.0, 150.0], [140.0, 100.0]),
        ],
    }
}

/// The paper's joint motion with the given b4 and share per arm and a matching base target.
fn spec_with(b4: [Option<f64>; 2], share: [Option<f64>; 2], base_final: f64) -> PlanSpec {
    let mut spec = paper_spec(base_final);
    for (k, arm) in spec.arms.iter_mut().enumerate() {
        arm.b4 = b4[k];
        arm.share = share[k];
    }
    spec
}

/// Only `moving` moves (the other arm stays at its start), with the given b4 and share.
fn single_arm_spec(moving: usize, b4: f64, share: f64) -> PlanSpec {
    let mut spec = paper_spec(share);
    let other = 1 - moving;
    spec.arms[other].theta_final = spec.arms[other].theta_start;
    spec.arms[moving].b4 = Some(b4);
    spec.arms[moving].share = Some(share);
    spec
}

fn finite_sample(s: &Sample) -> bool {
    let mut all = vec![s.base_theta_plan, s.base_omega_plan, s.base_alpha_plan];
    for a in &s.arms {
        all.extend(a.q_ref.iter().chain(&a.dq_ref).chain(&a.ddq_ref));
        all.extend(
            a.theta_ref
                .iter()
                .chain(&a.dtheta_ref)
                .chain(&a.ddtheta_ref),
        );
        all.extend([a.share, a.dshare, a.ddshare, a.c]);
    }
    all.iter().all(|v| v.is_finite())
}

/// max and min of each arm's sampled c over the motion: a dense grid, refined by golden
/// section around the best grid point (so a touching extreme is resolved to rounding).
fn sampled_c_extremes(plan: &Plan, arm: usize) -> ((f64, f64), (f64, f64)) {
    let (t0, t1) = (plan.t_start(), plan.t_end());
    let n = 2000;
    let c_at = |t: f64| plan.sample(t).arms[arm].c;
    let mut result = [(0.0, 0.0); 2];
    for (slot, sign) in [(0, -1.0), (1, 1.0)] {
        let (mut best_t, mut best) = (t0, f64::NEG_INFINITY);
        for i in 0..=n {
            let t = t0 + (t1 - t0) * i as f64 / n as f64;
            let v = sign * c_at(t);
            if v > best {
                (best_t, best) = (t, v);
            }
        }
        let dt = (t1 - t0) / n as f64;
        let (lo, hi) = ((best_t - dt).max(t0), (best_t + dt).min(t1));
        let (t_ref, neg) = super::numerics::golden_min(|t| -sign * c_at(t), lo, hi);
        let refined = if -neg > best {
            (t_ref, -neg)
        } else {
            (best_t, best)
        };
        result[slot] = (refined.0, sign * refined.1);
    }
    // ((t_min, c_min), (t_max, c_max))
    (result[0], result[1])
}

/// The arm refusals in a refusal, in the robot's order of arms.
fn arm_refusals(refusal: &Refusal) -> Vec<(usize, &ArmRefusal)> {
    match refusal {
        Refusal::Arms(arms) => arms.iter().map(|a| (a.arm, &a.refusal)).collect(),
        _ => Vec::new(),
    }
}

/// The refusal of a single arm, or a panic naming what was refused instead.
fn only_arm_refusal(refusal: &Refusal) -> (usize, &ArmRefusal) {
    match arm_refusals(refusal)[..] {
        [one] => one,
        _ => panic!("not one arm refused: {refusal:?}"),
    }
}

/// An arm refused because constraint (23) fails.
fn violates_constraint_23(refusal: &ArmRefusal) -> bool {
    matches!(
        refusal,
        ArmRefusal::Motion(MotionRefusal::NoFeasiblePair { .. })
            | ArmRefusal::GivenB4Infeasible { .. }
            | ArmRefusal::ShareInfeasible { .. }
            | ArmRefusal::PairInfeasible { .. }
    )
}

/// The message of the robot or the momentum map inside a refusal.
fn model_message(refusal: &Refusal) -> &str {
    match refusal {
        Refusal::Model(m) => m,
        other => panic!("not the robot's refusal: {other:?}"),
    }
}

/// A refused arm of a refusal because constraint (23) fails.
fn refused_by_constraint_23(refusal: &Refusal, arm: usize) -> bool {
    arm_refusals(refusal)
        .iter()
        .any(|&(k, r)| k == arm && violates_constraint_23(r))
}

// ---- 1. boundary conditions ----

#[test]
fn boundary_values_and_rest_at_both_ends() {
    let p = params();
    let mut cases = vec![spec_with([None, None], [None, None], deg(5.0))];
    // given b4 and shares, a later start, a base that does not start at 0
    let mut s = spec_with(
        [Some(0.1), Some(-0.05)],
        [Some(deg(-8.0)), Some(deg(12.0))],
        deg(14.0),
    );
    s.t_start = 2.5;
    s.duration = 4.0;
    s.base_theta_start = deg(10.0);
    cases.push(s);
    // elbow angles beyond ±180° in absolute terms (a full winding), negative branch
    let mut s = spec_with([None, None], [None, None], deg(6.0));
    s.arms[1].theta_start = [deg(180.0), deg(150.0 + 360.0)];
    s.arms[1].theta_final = [deg(140.0), deg(100.0 + 360.0)];
    cases.push(s);
    for spec in &cases {
        let plan = plan(&p, spec).unwrap_or_else(|e| panic!("{e:?}"));
        let total_final = spec.base_theta_final;
        let ends = [
            (plan.t_start(), spec.base_theta_start, false),
            (plan.t_end(), total_final, true),
        ];
        for (t, base, at_end) in ends {
            for probe in [t, if at_end { t + 3.0 } else { t - 3.0 }] {
                let s = plan.sample(probe);
                assert!(
                    (s.base_theta_plan - base).abs() < 1e-12,
                    "{probe}: {}",
                    s.base_theta_plan
                );
                assert!(s.base_omega_plan.abs() < 1e-12 && s.base_alpha_plan.abs() < 1e-12);
                for (k, a) in s.arms.iter().enumerate() {
                    let th = if at_end {
                        spec.arms[k].theta_final
                    } else {
                        spec.arms[k].theta_start
                    };
                    let q = [th[0] - base, th[1] - th[0]];
                    for i in 0..2 {
                        assert!(
                            (a.theta_ref[i] - th[i]).abs() < 1e-12,
                            "arm {k} theta[{i}] at {probe}"
                        );
                        assert!(
                            (a.q_ref[i] - q[i]).abs() < 1e-12,
                            "arm {k} q[{i}] at {probe}"
                        );
                        for v in [a.dq_ref[i], a.ddq_ref[i], a.dtheta_ref[i], a.ddtheta_ref[i]] {
                            assert!(v.abs() < 1e-12, "arm {k} rate at {probe}: {v}");
                        }
                    }
                    let share = if at_end { plan.arms()[k].share } else { 0.0 };
                    assert!((a.share - share).abs() < 1e-12, "arm {k} share at {probe}");
                    assert!(a.dshare.abs() < 1e-12 && a.ddshare.abs() < 1e-12);
                }
            }
        }
        // the shares reach the target and the motion is not trivially held in between
        let sum: f64 = plan.arms().iter().map(|a| a.share).sum();
        assert!((spec.base_theta_start + sum - total_final).abs() < 1e-12);
        let mid = plan.sample(0.5 * (plan.t_start() + plan.t_end()));
        assert!(mid.arms.iter().all(|a| a.dtheta_ref[0].abs() > 1e-3));
    }
}

// ---- 2. the planner's own model: the momentum constraint (18) ----

#[test]
fn integrating_the_momentum_constraint_reproduces_each_share() {
    let p = params();
    for spec in [
        spec_with([None, None], [None, None], deg(5.0)),
        spec_with(
            [Some(0.3), Some(-0.2)],
            [Some(deg(-7.0)), Some(deg(11.0))],
            deg(4.0),
        ),
    ] {
        let plan = plan(&p, &spec).unwrap();
        for (k, report) in plan.arms().iter().enumerate() {
            let d = report.deltas;
            // θ0' = −(D1 θ1' + D2 θ2')/Δ0 with D's from the sampled absolute angles
            let rate = |t: f64| {
                let a = plan.sample(t).arms[k];
                let c = (a.theta_ref[0] - a.theta_ref[1]).cos();
                let (d1, d2) = (d.d1 + d.d3 * c, d.d2 + d.d3 * c);
                -(d1 * a.dtheta_ref[0] + d2 * a.dtheta_ref[1]) / d.d0
            };
            let n = 4000;
            let dt = (plan.t_end() - plan.t_start()) / n as f64;
            let mut theta0 = 0.0;
            let mut worst: f64 = 0.0;
            for i in 0..n {
                let t = plan.t_start() + i as f64 * dt;
                let (k1, k2, k4) = (rate(t), rate(t + 0.5 * dt), rate(t + dt));
                theta0 += dt / 6.0 * (k1 + 4.0 * k2 + k4);
                worst = worst.max((theta0 - plan.sample(t + dt).arms[k].share).abs());
            }
            assert!(
                worst < 1e-8,
                "arm {k}: integrated θ0 departs from the share by {worst}"
            );
            assert!((theta0 - report.share).abs() < 1e-8);
        }
    }
}

#[test]
fn deltas_match_the_barycentric_momentum_of_base_and_one_arm() {
    // With the other arm weightless and the shoulder at the base CM, mT = m0 + m1 + m2 and
    // (18) is exactly the angular momentum of base + arm about their CM.
    let mut p = params();
    for j in &mut p.arms[1].joints {
        j.link.mass = 1e-300;
    }
    p.arms[0].joints[0].link.cm[0] = 0.13; // l ≠ a/2 to tell l from a − l
    p.arms[0].joints[1].link.cm[0] = 0.21;
    let d = Deltas::of_arm(&p, 0).unwrap();
    let (m0, i0) = (p.base.mass, p.base.inertia.zz);
    let (l1, l2) = (&p.arms[0].joints[0].link, &p.arms[0].joints[1].link);
    let a1 = p.arms[0].joints[1].origin.xyz[0];
    let mut rng = StdRng::seed_from_u64(7);
    for _ in 0..20 {
        let th: [f64; 3] = std::array::from_fn(|_| rng.random_range(-PI..PI));
        let om: [f64; 3] = std::array::from_fn(|_| rng.random_range(-1.0..1.0));
        let e = |a: f64| Vector2::new(a.cos(), a.sin());
        let ep = |a: f64, w: f64| Vector2::new(-a.sin(), a.cos()) * w;
        let bodies = [
            (m0, Vector2::zeros(), Vector2::zeros()),
            (l1.mass, e(th[1]) * l1.cm[0], ep(th[1], om[1]) * l1.cm[0]),
            (
                l2.mass,
                e(th[1]) * a1 + e(th[2]) * l2.cm[0],
                ep(th[1], om[1]) * a1 + ep(th[2], om[2]) * l2.cm[0],
            ),
        ];
        let m: f64 = bodies.iter().map(|b| b.0).sum();
        let rc = bodies.iter().map(|b| b.1 * b.0).sum::<Vector2<f64>>() / m;
        let vc = bodies.iter().map(|b| b.2 * b.0).sum::<Vector2<f64>>() / m;
        let orbital: f64 = bodies
            .iter()
            .map(|(mi, r, v)| mi * (r - rc).perp(&(v - vc)))
            .sum();
        let spin = i0 * om[0] + l1.inertia.zz * om[1] + l2.inertia.zz * om[2];
        let (d1, d2) = d.d1_d2((th[1] - th[2]).cos());
        let model = d.d0 * om[0] + d1 * om[1] + d2 * om[2];
        assert!(
            (orbital + spin - model).abs() < 1e-14,
            "{} vs {model}",
            orbital + spin
        );
    }
}

// ---- 3. analytic derivatives ----

#[test]
fn analytic_rates_match_central_differences() {
    let p = params();
    for spec in [
        spec_with([None, None], [None, None], deg(5.0)),
        spec_with(
            [Some(0.5), Some(0.2)],
            [Some(deg(-7.5)), Some(deg(12.0))],
            deg(4.5),
        ),
    ] {
        let plan = plan(&p, &spec).unwrap();
        let n = 200;
        let times: Vec<f64> = (1..n)
            .map(|i| plan.t_start() + plan.duration() * i as f64 / n as f64)
            .collect();
        let h = 1e-4;
        type Get = fn(&Sample, usize, usize) -> f64;
        // (value, its analytic derivative)
        let channels: [(&str, Get, Get); 11] = [
            (
                "q",
                |s, k, i| s.arms[k].q_ref[i],
                |s, k, i| s.arms[k].dq_ref[i],
            ),
            (
                "dq",
                |s, k, i| s.arms[k].dq_ref[i],
                |s, k, i| s.arms[k].ddq_ref[i],
            ),
            (
                "ddq",
                |s, k, i| s.arms[k].ddq_ref[i],
                |s, k, i| s.arms[k].dddq_ref[i],
            ),
            (
                "dddq",
                |s, k, i| s.arms[k].dddq_ref[i],
                |s, k, i| s.arms[k].ddddq_ref[i],
            ),
            (
                "dddtheta",
                |s, k, i| s.arms[k].dddtheta_ref[i],
                |s, k, i| s.arms[k].ddddtheta_ref[i],
            ),
            (
                "theta",
                |s, k, i| s.arms[k].theta_ref[i],
                |s, k, i| s.arms[k].dtheta_ref[i],
            ),
            (
                "dtheta",
                |s, k, i| s.arms[k].dtheta_ref[i],
                |s, k, i| s.arms[k].ddtheta_ref[i],
            ),
            (
                "share",
                |s, k, _| s.arms[k].share,
                |s, k, _| s.arms[k].dshare,
            ),
            (
                "dshare",
                |s, k, _| s.arms[k].dshare,
                |s, k, _| s.arms[k].ddshare,
            ),
            (
                "ddshare",
                |s, k, _| s.arms[k].ddshare,
                |s, k, _| s.arms[k].dddshare,
            ),
            (
                "dddshare",
                |s, k, _| s.arms[k].dddshare,
                |s, k, _| s.arms[k].ddddshare,
            ),
        ];
        for (name, value, derivative) in channels {
            for k in 0..2 {
                for i in 0..2 {
                    let analytic: Vec<f64> = times
                        .iter()
                        .map(|&t| derivative(&plan.sample(t), k, i))
                        .collect();
                    let scale = analytic.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                    assert!(scale > 1e-6, "{name} arm {k}[{i}] does not move");
                    for (&t, &an) in times.iter().zip(&analytic) {
                        let fd = (value(&plan.sample(t + h), k, i)
                            - value(&plan.sample(t - h), k, i))
                            / (2.0 * h);
                        assert!(
                            (fd - an).abs() <= 1e-6 * scale,
                            "d{name} arm {k}[{i}] at t = {t}: analytic {an}, central difference {fd}"
                        );
                    }
                }
            }
        }
        // base.theta_plan too
        for &t in &times {
            let s = plan.sample(t);
            let fd = (plan.sample(t + h).base_theta_plan - plan.sample(t - h).base_theta_plan)
                / (2.0 * h);
            let fd2 = (plan.sample(t + h).base_omega_plan - plan.sample(t - h).base_omega_plan)
                / (2.0 * h);
            assert!(
                (fd - s.base_omega_plan).abs() < 1e-8 && (fd2 - s.base_alpha_plan).abs() < 1e-8
            );
        }
    }
}

// ---- 4. transforms ----

#[test]
fn forward_then_inverse_is_the_identity_on_both_branches() {
    let d = Deltas::of_arm(&params(), 0).unwrap();
    let mut rng = StdRng::seed_from_u64(11);
    let mut seen = [false; 2];
    for _ in 0..2000 {
        let sigma = if rng.random_bool(0.5) { 1.0 } else { -1.0 };
        let turns = rng.random_range(-1..=1) as f64;
        let elbow = sigma * rng.random_range(0.05..PI - 0.05) + 2.0 * PI * turns;
        let theta0 = rng.random_range(-PI..PI);
        let theta1 = rng.random_range(-2.0 * PI..2.0 * PI);
        let theta2 = theta1 + elbow;
        let branch = ElbowBranch::of(theta1, theta2).unwrap();
        assert_eq!(branch.sigma(), sigma);
        seen[usize::from(sigma > 0.0)] = true;
        let [u, v, w] = forward(&d, theta0, theta1, theta2);
        let back = inverse(&d, branch, u, v, w).unwrap();
        for (a, b) in back.iter().zip([theta0, theta1, theta2]) {
            assert!(
                (a - b).abs() < 1e-12,
                "{back:?} vs {:?}",
                [theta0, theta1, theta2]
            );
        }
        // and the other way round
        let again = forward(&d, back[0], back[1], back[2]);
        for (a, b) in again.iter().zip([u, v, w]) {
            assert!((a - b).abs() < 1e-12);
        }
    }
    assert_eq!(seen, [true, true]);
    // no configuration has |c| > 1: refused, not clipped
    let v = d.d1 + 2.0 * d.d3 * (1.0 + 1e-9);
    assert!(inverse(&d, ElbowBranch::of(0.0, 0.5).unwrap(), 0.0, v, 0.0).is_err());
    // singular elbows have no branch
    assert!(ElbowBranch::of(0.3, 0.3).is_none());
    assert!(ElbowBranch::of(0.3, 0.3 + PI).is_none());
    assert!(ElbowBranch::of(0.3, 0.3 - PI).is_none());
}

#[test]
fn forward_transform_turns_the_constraint_into_du_plus_v_dw() {
    let d = Deltas::of_arm(&params(), 1).unwrap();
    let mut rng = StdRng::seed_from_u64(3);
    for _ in 0..50 {
        let x: [f64; 3] = std::array::from_fn(|_| rng.random_range(-3.0..3.0));
        let dx: [f64; 3] = std::array::from_fn(|_| rng.random_range(-1.0..1.0));
        let h = 1e-6;
        let at = |s: f64| forward(&d, x[0] + s * dx[0], x[1] + s * dx[1], x[2] + s * dx[2]);
        let (plus, minus, here) = (at(h), at(-h), at(0.0));
        let du = (plus[0] - minus[0]) / (2.0 * h);
        let dw = (plus[2] - minus[2]) / (2.0 * h);
        let (d1, d2) = d.d1_d2((x[1] - x[2]).cos());
        let constraint = d.d0 * dx[0] + d1 * dx[1] + d2 * dx[2];
        assert!((du + here[1] * dw - constraint).abs() < 1e-9);
    }
}

// ---- 5. exact feasibility ----

/// The paper's construction, independently: b0..b3 of `g(w)` in plain w from the 4×4 linear
/// system of u and v = −g'(w) at both ends, then c = (v − Δ1)/(2Δ3) along w.
fn paper_c(d: &Deltas, arm: &ArmSpec, b4: f64, share: f64) -> impl Fn(f64) -> f64 {
    let [ws, wf] = [arm.theta_start[0], arm.theta_final[0]];
    let [us, vs, _] = forward(d, 0.0, arm.theta_start[0], arm.theta_start[1]);
    let [uf, vf, _] = forward(d, share, arm.theta_final[0], arm.theta_final[1]);
    let row = |w: f64| [1.0, w, w * w, w * w * w];
    let drow = |w: f64| [0.0, 1.0, 2.0 * w, 3.0 * w * w];
    let m = Matrix4::from_rows(&[
        row(ws).into(),
        row(wf).into(),
        drow(ws).into(),
        drow(wf).into(),
    ]);
    let rhs = Vector4::new(
        us - b4 * ws.powi(4),
        uf - b4 * wf.powi(4),
        -vs - 4.0 * b4 * ws.powi(3),
        -vf - 4.0 * b4 * wf.powi(3),
    );
    let b = m.lu().solve(&rhs).unwrap();
    let d = *d;
    move |w: f64| {
        let v = -(4.0 * b4 * w.powi(3) + 3.0 * b[3] * w * w + 2.0 * b[2] * w + b[1]);
        (v - d.d1) / (2.0 * d.d3)
    }
}

#[test]
fn path_c_agrees_with_the_papers_quartic_and_stays_in_bounds_for_every_accepted_plan() {
    let p = params();
    let mut accepted = 0;
    let mut refused = 0;
    for arm in 0..2 {
        let auto = plan(&p, &spec_with([None, None], [None, None], deg(5.0))).unwrap();
        let r = &auto.arms()[arm];
        let d = r.deltas;
        let (b_lo, b_hi) = r.b4_range;
        let (s_lo, s_hi) = r.share_range;
        for i in 0..=7 {
            for j in 0..=7 {
                let b4 = b_lo - 0.2 * (b_hi - b_lo) + 1.4 * (b_hi - b_lo) * i as f64 / 7.0;
                let share = s_lo - 0.2 * (s_hi - s_lo) + 1.4 * (s_hi - s_lo) * j as f64 / 7.0;
                let spec = single_arm_spec(arm, b4, share);
                let a = &spec.arms[arm];
                let grid: Vec<f64> = (0..=400)
                    .map(|n| {
                        a.theta_start[0] + (a.theta_final[0] - a.theta_start[0]) * n as f64 / 400.0
                    })
                    .collect();
                let c_of_w = paper_c(&d, a, b4, share);
                let independent_max = grid.iter().map(|&w| c_of_w(w).abs()).fold(0.0, f64::max);
                match plan(&p, &spec) {
                    Ok(plan) => {
                        accepted += 1;
                        assert!(
                            independent_max <= 1.0 + 1e-9,
                            "accepted but |c| = {independent_max}"
                        );
                        for n in 0..=300 {
                            let t = plan.t_start() + plan.duration() * n as f64 / 300.0;
                            let s = plan.sample(t);
                            assert!(finite_sample(&s));
                            let c = s.arms[arm].c;
                            assert!(c.abs() <= 1.0 + C_TOLERANCE, "c = {c}");
                            let w = s.arms[arm].theta_ref[0];
                            assert!((c - c_of_w(w)).abs() < 1e-9);
                        }
                    }
                    Err(e) => {
                        refused += 1;
                        // the refusal is real: the paper's own quartic leaves [-1, 1]
                        assert!(
                            independent_max > 1.0,
                            "refused but |c| <= {independent_max}: {e:?}"
                        );
                        assert!(refused_by_constraint_23(&e, arm), "{e:?}");
                    }
                }
            }
        }
    }
    assert!(
        accepted > 20 && refused > 20,
        "{accepted} accepted, {refused} refused"
    );
}

#[test]
fn touching_c_bound_is_accepted_and_exceeding_by_1e_6_is_refused() {
    let p = params();
    for arm in 0..2 {
        let auto = plan(&p, &spec_with([None, None], [None, None], deg(5.0))).unwrap();
        let r = auto.arms()[arm].clone();
        let b4 = r.b4;
        // the four edges: both ends of the share interval at this b4 and of the b4 interval at
        // the share
        let s_mid = 0.5 * (r.share_interval_at_b4.0 + r.share_interval_at_b4.1);
        let b4_at_mid =
            plan(&p, &single_arm_spec(arm, b4, s_mid)).unwrap().arms()[arm].b4_interval_at_share;
        let edges = [
            (b4, r.share_interval_at_b4.0, (0.0, -1.0)),
            (b4, r.share_interval_at_b4.1, (0.0, 1.0)),
            (b4_at_mid.0, s_mid, (-1.0, 0.0)),
            (b4_at_mid.1, s_mid, (1.0, 0.0)),
        ];
        for (b4, share, outward) in edges {
            let at_edge =
                plan(&p, &single_arm_spec(arm, b4, share)).unwrap_or_else(|e| panic!("{e:?}"));
            let ((t_min, c_min), (t_max, c_max)) = sampled_c_extremes(&at_edge, arm);
            let (t_touch, c_touch) = if c_max.abs() > c_min.abs() {
                (t_max, c_max)
            } else {
                (t_min, c_min)
            };
            assert!(
                (c_touch.abs() - 1.0).abs() <= 1e-9 && c_touch.abs() <= 1.0 + C_TOLERANCE,
                "arm {arm} edge ({b4}, {share}): |c| reaches {c_touch}"
            );
            assert!(finite_sample(&at_edge.sample(t_touch)));
            // c is affine in (b4, share) at a fixed instant: from an inner plan, the step that
            // pushes the touching extreme 1e-6 beyond the bound
            let dir = (
                outward.0 * (b4_at_mid.1 - b4_at_mid.0),
                outward.1 * (r.share_interval_at_b4.1 - r.share_interval_at_b4.0),
            );
            let eps = 1e-3;
            let inner = plan(
                &p,
                &single_arm_spec(arm, b4 - eps * dir.0, share - eps * dir.1),
            )
            .unwrap();
            let slope = (c_touch.abs() - inner.sample(t_touch).arms[arm].c.abs()) / eps;
            assert!(slope > 0.0);
            let step = 1e-6 / slope;
            let out = single_arm_spec(arm, b4 + step * dir.0, share + step * dir.1);
            let err = plan(&p, &out).expect_err("exceeding by 1e-6 must be refused");
            assert!(refused_by_constraint_23(&err, arm), "{err:?}");
            // and the same step inward is fine
            let back = single_arm_spec(arm, b4 - step * dir.0, share - step * dir.1);
            assert!(plan(&p, &back).is_ok());
        }
    }
}

// ---- 6. the paper's configurations ----

#[test]
fn paper_configuration_plans_with_automatic_b4_and_refuses_the_printed_example() {
    let p = params();
    let plan = plan(&p, &paper_spec(deg(5.0))).unwrap();
    eprintln!(
        "paper configuration, base 0° -> 5°, automatic b4 and split:\n{:?}",
        plan.arms()
    );
    let reach = plan.reachable_total();
    assert!(reach.0 < deg(5.0) && deg(5.0) < reach.1);
    let s = plan.sample(plan.t_end());
    assert!((s.base_theta_plan - deg(5.0)).abs() < 1e-12);
    for (k, r) in plan.arms().iter().enumerate() {
        assert_eq!(r.b4_choice, B4Choice::PaperRule);
        let (lo, hi) = r.b4_range;
        assert!(lo < r.b4 && r.b4 < hi);
        // the paper's rule: no b4 in the range gives a wider share interval
        let arm_spec = &paper_spec(0.0).arms[k];
        let [th1, th2] = arm_spec.theta_start;
        let auto = ArmProblem::new(
            r.deltas,
            ElbowBranch::of(th1, th2).unwrap(),
            arm_spec.theta_start,
            arm_spec.theta_final,
        );
        let width = |b: f64| auto.share_interval(b).map_or(0.0, |(a, b)| b - a);
        let best = width(r.b4);
        for i in 0..=50 {
            let b = lo + (hi - lo) * i as f64 / 50.0;
            assert!(
                width(b) <= best * (1.0 + 1e-9),
                "arm {k}: b4 = {b} is wider than the rule's"
            );
        }
        assert!(r.share > r.share_interval_at_b4.0 && r.share < r.share_interval_at_b4.1);
        // the same relative position in both intervals (largest smallest margin)
        let rel = (r.share - r.share_interval_at_b4.0)
            / (r.share_interval_at_b4.1 - r.share_interval_at_b4.0);
        let r0 = &plan.arms()[0];
        let rel0 = (r0.share - r0.share_interval_at_b4.0)
            / (r0.share_interval_at_b4.1 - r0.share_interval_at_b4.0);
        assert!((rel - rel0).abs() < 1e-9);
    }

    // The printed example: b4 = 20 for both arms, base 0° -> 5° per arm (each arm's θ0 to 5°).
    let per_arm = spec_with(
        [Some(20.0), Some(20.0)],
        [Some(deg(5.0)), Some(deg(5.0))],
        deg(10.0),
    );
    let err = super::plan(&p, &per_arm).unwrap_err();
    eprintln!("the paper's printed example (b4 = 20, 5° per arm):\n{err:?}");
    let refused = arm_refusals(&err);
    assert_eq!(refused.len(), 2, "{err:?}");
    for (k, refusal) in refused {
        let r = &plan.arms()[k];
        let ArmRefusal::GivenB4Infeasible {
            b4,
            b4_range,
            given_share,
            reachable_final,
            ..
        } = refusal
        else {
            panic!("{refusal:?}");
        };
        assert_eq!(*b4, 20.0);
        assert_eq!(*b4_range, r.b4_range);
        // no b4 is feasible at the given share
        assert_eq!(*given_share, Some((deg(5.0), None)));
        assert_eq!(*reachable_final, plan.reachable_total());
    }
    // b4 = 20 with the total 5° split by the planner: refused the same way
    let total = spec_with([Some(20.0), Some(20.0)], [None, None], deg(5.0));
    let err = super::plan(&p, &total).unwrap_err();
    let refused = arm_refusals(&err);
    assert_eq!(refused.iter().map(|r| r.0).collect::<Vec<_>>(), [0, 1]);
    for (_, refusal) in refused {
        assert!(
            matches!(refusal, ArmRefusal::GivenB4Infeasible { b4, .. } if *b4 == 20.0),
            "{refusal:?}"
        );
    }
    // 5° per arm with automatic b4: the mission arm cannot turn the base positively
    let auto_b4 = spec_with([None, None], [Some(deg(5.0)), Some(deg(5.0))], deg(10.0));
    let err = super::plan(&p, &auto_b4).unwrap_err();
    eprintln!("5° per arm, automatic b4:\n{err:?}");
    let refused = arm_refusals(&err);
    assert_eq!(refused.iter().map(|r| r.0).collect::<Vec<_>>(), [0, 1]);
    for (k, refusal) in refused {
        let ArmRefusal::ShareInfeasible {
            share, share_range, ..
        } = refusal
        else {
            panic!("{refusal:?}");
        };
        assert_eq!(*share, deg(5.0));
        assert_eq!(*share_range, plan.arms()[k].share_range);
    }
}

// ---- 7. refusals ----

#[test]
fn refusals_name_the_arm_the_condition_and_what_is_feasible() {
    let p = params();
    let ok = spec_with([None, None], [None, None], deg(5.0));
    let refuse = |spec: &PlanSpec, params: &Robot| plan(params, spec).expect_err("must be refused");
    for t in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let mut s = ok.clone();
        s.duration = t;
        let err = refuse(&s, &p);
        assert!(
            matches!(err, Refusal::Duration(d) if d.to_bits() == t.to_bits()),
            "{err:?}"
        );
    }
    let not_finite = |err: Refusal, parameter: Parameter| {
        assert!(
            matches!(err, Refusal::NotFinite(q, v) if q == parameter && v.is_nan()),
            "{err:?}"
        );
    };
    let mut s = ok.clone();
    s.arms[1].theta_final[0] = f64::NAN;
    not_finite(refuse(&s, &p), Parameter::ThetaFinal(1, 1));
    let mut s = ok.clone();
    s.arms[0].b4 = Some(f64::NAN);
    not_finite(refuse(&s, &p), Parameter::B4(0));
    let mut s = ok.clone();
    s.base_theta_final = f64::NAN;
    not_finite(refuse(&s, &p), Parameter::BaseThetaFinal);
    // elbow-only motion
    let mut s = ok.clone();
    s.arms[0].theta_final = [s.arms[0].theta_start[0], deg(60.0)];
    let err = refuse(&s, &p);
    assert_eq!(
        only_arm_refusal(&err),
        (
            0,
            &ArmRefusal::Motion(MotionRefusal::ElbowOnly {
                theta1: s.arms[0].theta_start[0],
                theta2: [s.arms[0].theta_start[1], deg(60.0)]
            })
        )
    );
    // branch change: the balance elbow from -30° to +30°
    let mut s = ok.clone();
    s.arms[1].theta_final = [deg(140.0), deg(170.0)];
    let err = refuse(&s, &p);
    let (k, refusal) = only_arm_refusal(&err);
    assert_eq!(k, 1);
    assert!(
        matches!(
            refusal,
            ArmRefusal::Motion(MotionRefusal::BranchChange { sigma: -1, .. })
        ),
        "{refusal:?}"
    );
    // a full winding of the elbow
    let mut s = ok.clone();
    s.arms[0].theta_final = [deg(30.0), deg(60.0 + 360.0)];
    let err = refuse(&s, &p);
    let (k, refusal) = only_arm_refusal(&err);
    assert_eq!(k, 0);
    assert!(
        matches!(
            refusal,
            ArmRefusal::Motion(MotionRefusal::BranchChange { sigma: 1, .. })
        ),
        "{refusal:?}"
    );
    // singular start elbows: stretched and folded
    for e in [0.0, 180.0, -180.0] {
        let mut s = ok.clone();
        s.arms[0].theta_start = [0.0, deg(e)];
        let err = refuse(&s, &p);
        assert_eq!(
            only_arm_refusal(&err),
            (
                0,
                &ArmRefusal::Motion(MotionRefusal::SingularStartElbow(deg(e)))
            )
        );
    }
    // out of range totals, both sides, with the reachable range and each arm's shares
    let auto = plan(&p, &ok).unwrap();
    let reach = auto.reachable_total();
    for target in [reach.1 + deg(0.5), reach.0 - deg(0.5), deg(20.0)] {
        let mut s = ok.clone();
        s.base_theta_final = target;
        let err = refuse(&s, &p);
        let Refusal::OutOfReach {
            target: refused_target,
            free,
            reachable_final,
            ..
        } = &err
        else {
            panic!("{err:?}");
        };
        assert_eq!(*refused_target, target);
        assert_eq!(*reachable_final, reach);
        let free_shares: Vec<_> = free.iter().map(|f| (f.arm, f.shares)).collect();
        let arm_shares: Vec<_> = (0..2).map(|k| (k, auto.arms()[k].share_range)).collect();
        assert_eq!(free_shares, arm_shares);
    }
    // the reachable ends themselves are accepted
    for target in [reach.0, reach.1] {
        let mut s = ok.clone();
        s.base_theta_final = target;
        let plan = plan(&p, &s).unwrap_or_else(|e| panic!("{e:?}"));
        assert!((plan.sample(plan.t_end()).base_theta_plan - target).abs() < 1e-12);
    }
    // a still arm cannot take a share; given shares must add up
    let mut s = ok.clone();
    s.arms[1].theta_final = s.arms[1].theta_start;
    s.arms[1].share = Some(deg(1.0));
    let err = refuse(&s, &p);
    assert_eq!(
        only_arm_refusal(&err),
        (1, &ArmRefusal::StillArmShare(deg(1.0)))
    );
    let s = spec_with([None, None], [Some(deg(-8.0)), Some(deg(12.0))], deg(5.0));
    let err = refuse(&s, &p);
    assert!(
        matches!(
            err,
            Refusal::SharesDoNotAdd { given_sum, total, reachable_final }
                if given_sum == deg(-8.0) + deg(12.0)
                    && total == deg(5.0)
                    && reachable_final == reach
        ),
        "{err:?}"
    );
    // a given share out of reach for the given b4
    let s = spec_with([Some(0.0), None], [Some(deg(-6.0)), None], deg(5.0));
    let err = refuse(&s, &p);
    let (k, refusal) = only_arm_refusal(&err);
    assert_eq!(k, 0);
    assert!(
        matches!(
            refusal,
            ArmRefusal::PairInfeasible { b4: 0.0, share, share_at_b4: Some(_), .. }
                if *share == deg(-6.0)
        ),
        "{refusal:?}"
    );
    // robot parameters: the robot's own messages
    let mut bad = p.clone();
    bad.arms[0].joints[1].link.mass = f64::NAN;
    let err = refuse(&ok, &bad);
    assert!(model_message(&err).contains("mass of the link of joint mission_elbow"));
    let mut bad = p.clone();
    bad.arms[1].joints[0].axis = [1.0, 0.0, 0.0];
    let err = refuse(&ok, &bad);
    let message = model_message(&err);
    assert!(message.contains("balance: joint 1") && message.contains("+z"));
    let mut bad = p.clone();
    let extra = bad.arms[0].joints[1].clone();
    bad.arms[0].joints.push(extra);
    let err = refuse(&ok, &bad);
    let message = model_message(&err);
    assert!(message.contains("mission") && message.contains("exactly 2 joints"));
    let mut bad = p.clone();
    bad.arms[0].joints[1].link.cm[0] = 0.0;
    let err = refuse(&ok, &bad);
    let (k, refusal) = only_arm_refusal(&err);
    assert_eq!(k, 0);
    assert!(
        matches!(refusal, ArmRefusal::Deltas(d) if d[3] == 0.0),
        "{refusal:?}"
    );
    let mut s = ok.clone();
    s.arms.pop();
    assert_eq!(refuse(&s, &p), Refusal::ArmCount { given: 1, robot: 2 });
}

// ---- behaviour around the motion ----

#[test]
fn a_still_arm_follows_the_base_and_the_other_arm_gets_the_whole_rotation() {
    let p = params();
    let mut spec = paper_spec(deg(-8.0));
    spec.arms[1].theta_final = spec.arms[1].theta_start;
    let plan = plan(&p, &spec).unwrap();
    assert!(!plan.arms()[1].moving && plan.arms()[1].share == 0.0);
    assert!((plan.arms()[0].share - deg(-8.0)).abs() < 1e-12);
    let mut s = plan.new_sample();
    let ptr = s.arms.as_ptr();
    for n in 0..=100 {
        plan.sample_into(plan.t_start() + plan.duration() * n as f64 / 100.0, &mut s);
        assert_eq!(s.arms.as_ptr(), ptr, "sample_into must not reallocate");
        let b = &s.arms[1];
        assert_eq!(b.theta_ref, spec.arms[1].theta_start);
        assert!((b.q_ref[0] - (b.theta_ref[0] - s.base_theta_plan)).abs() < 1e-15);
        assert!((b.dq_ref[0] + s.base_omega_plan).abs() < 1e-15);
        assert!((s.arms[0].share + spec.base_theta_start - s.base_theta_plan).abs() < 1e-15);
    }
    // NaN time: the start values, never NaN
    plan.sample_into(f64::NAN, &mut s);
    assert!(finite_sample(&s) && s.base_theta_plan == spec.base_theta_start);
}

#[test]
fn paper_rule_gives_the_widest_share_interval_on_random_configurations() {
    let d = Deltas::of_arm(&params(), 0).unwrap();
    let mut rng = StdRng::seed_from_u64(5);
    let (mut feasible, mut slice_is_whole_range) = (0, 0);
    for _ in 0..30 {
        let t1s = rng.random_range(-3.0..3.0);
        let t1f = t1s + rng.random_range(-1.5..1.5);
        let sign = if rng.random_bool(0.5) { 1.0 } else { -1.0 };
        let es = sign * rng.random_range(0.1..3.0);
        let ef = sign * rng.random_range(0.1..3.0);
        let branch = ElbowBranch::of(t1s, t1s + es).unwrap();
        let problem = ArmProblem::new(d, branch, [t1s, t1s + es], [t1f, t1f + ef]);
        let Ok(b4_range) = problem.b4_range() else {
            continue;
        };
        feasible += 1;
        let share_range = problem.share_range().unwrap();
        let (b4, slice) = problem.paper_b4(b4_range);
        assert!(share_range.0 <= slice.0 + 1e-15 && slice.1 <= share_range.1 + 1e-15);
        let width = |b: f64| problem.share_interval(b).map_or(0.0, |(lo, hi)| hi - lo);
        for i in 0..=20 {
            let b = b4_range.0 + (b4_range.1 - b4_range.0) * i as f64 / 20.0;
            assert!(
                width(b) <= (slice.1 - slice.0) * (1.0 + 1e-9) + 1e-15,
                "b4 {b} beats {b4}"
            );
        }
        // every point of the chosen slice is feasible, just outside is not
        assert!(problem.is_feasible(b4, slice.0) && problem.is_feasible(b4, slice.1));
        let pad = 1e-9 * (slice.1 - slice.0);
        assert!(!problem.is_feasible(b4, slice.0 - pad) && !problem.is_feasible(b4, slice.1 + pad));
        if (slice.0 - share_range.0).abs() < 1e-12 && (slice.1 - share_range.1).abs() < 1e-12 {
            slice_is_whole_range += 1;
        }
    }
    eprintln!(
        "{feasible} feasible configurations, {slice_is_whole_range} with the paper's slice = all shares"
    );
    assert!(feasible > 10);
}

#[test]
fn the_arm_problem_gives_the_plans_ranges() {
    let p = params();
    let spec = paper_spec(deg(5.0));
    let a = &spec.arms[1];
    let d = Deltas::of_arm(&p, 1).unwrap();
    let problem = arm::arm_problem(d, a.theta_start, a.theta_final)
        .unwrap()
        .unwrap();
    let plan = plan(&p, &spec).unwrap();
    assert_eq!(problem.b4_range().unwrap(), plan.arms()[1].b4_range);
    assert!(
        arm::arm_problem(d, a.theta_start, a.theta_start)
            .unwrap()
            .is_none()
    );
}

// ---- planning model 2: the exact base rotation ----

fn exact_spec(base_final: f64) -> PlanSpec {
    PlanSpec {
        model: PlanningModel::Exact,
        ..paper_spec(base_final)
    }
}

/// The robot of Fig. 9: a 10 kg base with 1 kg m².
fn heavy_base() -> Robot {
    let mut p = params();
    p.base.mass = 10.0;
    p.base.inertia = crate::robot::Inertia::diagonal(1.0, 1.0, 1.0);
    p
}

/// The paper robot with every joint origin turned about z (`q = θ − θ_parent − ψ`).
fn turned_origins() -> Robot {
    let mut p = params();
    for (arm, yaws) in p.arms.iter_mut().zip([[0.3, -0.2], [0.1, 0.25]]) {
        for (joint, yaw) in arm.joints.iter_mut().zip(yaws) {
            joint.origin.rpy[2] = yaw;
        }
    }
    p
}

/// The final base attitude of `plan` on the robot `p`, recomputed independently of the
/// planner's own integral: the dynamics core's zero-momentum map along the sampled planned
/// joint motion, `θ0(T) = θ0(0) + ∫ ω_z(q_ref, dq_ref) dt`, Simpson's rule on a fine grid.
fn base_rotation_along_samples(p: &Robot, plan: &Plan) -> f64 {
    let mut map = crate::dynamics::MomentumMap::new(p).unwrap();
    let mut rate = |t: f64| {
        let s = plan.sample(t);
        let q: Vec<f64> = s.arms.iter().flat_map(|a| a.q_ref).collect();
        let dq: Vec<f64> = s.arms.iter().flat_map(|a| a.dq_ref).collect();
        map.base_twist(&q, &dq).unwrap()[2]
    };
    let n = 4000;
    let h = plan.duration() / n as f64;
    let mut theta0 = plan.sample(plan.t_start()).base_theta_plan;
    for i in 0..n {
        let t = plan.t_start() + i as f64 * h;
        theta0 += h / 6.0 * (rate(t) + 4.0 * rate(t + 0.5 * h) + rate(t + h));
    }
    theta0
}

#[test]
fn the_exact_plan_ends_on_the_target_by_an_independent_integral() {
    let cases = [
        ("paper robot, 5°", params(), 5.0),
        ("paper robot, 2°", params(), 2.0),
        ("paper robot, 4.5°", params(), 4.5),
        ("Fig. 9 base, 2°", heavy_base(), 2.0),
        ("joint origins turned in yaw, 4°", turned_origins(), 4.0),
    ];
    for (name, p, target) in cases {
        let plan = plan(&p, &exact_spec(deg(target))).unwrap_or_else(|e| panic!("{name}: {e:?}"));
        let exact = plan.exact().unwrap().final_attitude();
        let independent = base_rotation_along_samples(&p, &plan);
        println!(
            "{name}: planner {:.3e} rad off, independent {:.3e} rad off",
            exact - deg(target),
            independent - deg(target)
        );
        assert!((exact - deg(target)).abs() < 1e-10, "{name}: {exact}");
        assert!(
            (independent - deg(target)).abs() < 1e-8,
            "{name}: {independent}"
        );
        assert_eq!(plan.sample(plan.t_end()).base_theta_plan, exact);
    }
}

#[test]
fn the_exact_base_rotation_does_not_depend_on_the_duration() {
    let p = params();
    let finals: Vec<f64> = [5.0, 10.0, 20.0]
        .iter()
        .map(|&duration| {
            let spec = PlanSpec {
                duration,
                ..exact_spec(deg(5.0))
            };
            plan(&p, &spec).unwrap().exact().unwrap().final_attitude()
        })
        .collect();
    for f in &finals {
        assert!((f - finals[0]).abs() < 1e-10, "{finals:?}");
    }
}

#[test]
fn the_exact_references_are_consistent_in_time_and_with_the_momentum_map() {
    // q_ref and its four rates and the base's must be derivatives of each other
    // (the servo's feedforward follows the references' own kinematics), and the planned
    // base rate the momentum map's at every instant
    let p = params();
    let plan = plan(&p, &exact_spec(deg(5.0))).unwrap();
    let mut map = crate::dynamics::MomentumMap::new(&p).unwrap();
    let h = 1e-4;
    // off the series' segment boundaries (dyadic ξ), where the highest rates jump by rounding
    for i in 0..40 {
        let t = plan.t_start() + plan.duration() * (i as f64 + 0.3) / 40.0;
        let (a, b, c) = (plan.sample(t - h), plan.sample(t), plan.sample(t + h));
        let d1 = |f: fn(&Sample) -> f64| (f(&c) - f(&a)) / (2.0 * h);
        for (name, value, rate) in [
            ("base rate", d1(|s| s.base_theta_plan), b.base_omega_plan),
            (
                "base acceleration",
                d1(|s| s.base_omega_plan),
                b.base_alpha_plan,
            ),
            ("base jerk", d1(|s| s.base_alpha_plan), b.base_jerk_plan),
            ("base snap", d1(|s| s.base_jerk_plan), b.base_snap_plan),
            ("dq", d1(|s| s.arms[0].q_ref[0]), b.arms[0].dq_ref[0]),
            ("ddq", d1(|s| s.arms[1].dq_ref[1]), b.arms[1].ddq_ref[1]),
            ("dddq", d1(|s| s.arms[0].ddq_ref[1]), b.arms[0].dddq_ref[1]),
            (
                "ddddq",
                d1(|s| s.arms[1].dddq_ref[0]),
                b.arms[1].ddddq_ref[0],
            ),
            ("ddddshare", d1(|s| s.arms[0].dddshare), b.arms[0].ddddshare),
            (
                "dshare",
                d1(|s| s.arms[1].theta0_share_value()),
                b.arms[1].dshare,
            ),
        ] {
            assert!(
                (value - rate).abs() < 1e-7 * (1.0 + rate.abs()),
                "{name} at t {t}: {value} vs {rate}"
            );
        }
        let q: Vec<f64> = b.arms.iter().flat_map(|a| a.q_ref).collect();
        let dq: Vec<f64> = b.arms.iter().flat_map(|a| a.dq_ref).collect();
        let omega = map.base_twist(&q, &dq).unwrap()[2];
        assert!(
            (omega - b.base_omega_plan).abs() < 1e-12,
            "t {t}: {omega} vs {}",
            b.base_omega_plan
        );
        let shares: f64 = b.arms.iter().map(|a| a.share).sum();
        assert!((shares - b.base_theta_plan).abs() < 1e-12);
    }
}

impl ArmSample {
    fn theta0_share_value(&self) -> f64 {
        self.share
    }
}

#[test]
fn targets_outside_the_exact_range_and_the_printed_example_are_refused() {
    let p = params();
    let err = plan(&p, &exact_spec(deg(6.0))).unwrap_err();
    let degrees = |(a, b): (f64, f64)| {
        (
            format!("{:.4}", a.to_degrees()),
            format!("{:.4}", b.to_degrees()),
        )
    };
    let Refusal::OutOfReachExact {
        target,
        reachable_final,
        paper_final,
    } = err
    else {
        panic!("{err:?}");
    };
    assert_eq!(target, deg(6.0));
    assert_eq!(degrees(reachable_final), ("1.0317".into(), "5.3231".into()));
    assert_eq!(degrees(paper_final).1, "6.9236");
    let printed = spec_with([Some(20.0), Some(20.0)], [None, None], deg(5.0));
    let printed = PlanSpec {
        model: PlanningModel::Exact,
        ..printed
    };
    let err = plan(&p, &printed).unwrap_err();
    let (k, refusal) = arm_refusals(&err)[0];
    assert_eq!(k, 0);
    assert!(
        matches!(
            refusal,
            ArmRefusal::GivenB4Infeasible { b4: 20.0, least, .. }
                if format!("{:.6}", 1.0 + least) == "19.542458"
        ),
        "{refusal:?}"
    );
    let given = PlanSpec {
        model: PlanningModel::Exact,
        ..spec_with([None, None], [Some(deg(-7.0)), Some(deg(12.0))], deg(5.0))
    };
    let err = plan(&p, &given).unwrap_err();
    assert_eq!(only_arm_refusal(&err), (0, &ArmRefusal::ShareInExactModel));
}
