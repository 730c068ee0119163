//! Tests of the planner's small exact tools written for the mutation run (`make mutants`),
//! each against an independent computation.

use rand::{Rng, SeedableRng, rngs::StdRng};

use crate::planner::math::{Deltas, ElbowBranch, EndpointCubic, forward, inverse, quadratic_roots};
use crate::planner::numerics::{feasible_interval, golden_min};
use crate::planner::refusal::{Arm, ArmRefusal, Refusal};

/// `(min, max)` of the cubic over `[0, 1]` by brute force: the ends and a dense grid. The
/// grid misses an interior extreme by `O(step²)` (the slope is zero there).
fn sampled_range(c: &EndpointCubic) -> (f64, f64) {
    let n = 20_000;
    (0..=n)
        .map(|i| {
            let xi = i as f64 / n as f64;
            // the cubic's definition, not `eval`
            c.c0 + c.dc * xi + xi * (1.0 - xi) * (c.alpha + c.beta * xi)
        })
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        })
}

/// The exact range of the planner's `c(ξ)` cubic is what a dense sampling finds: on random
/// cubics (extremes inside and at either end) and on monotone ones (extremes at the ends,
/// `α = β = 0`, either sign of `Δc`).
#[test]
fn the_cubic_range_matches_dense_sampling() {
    let mut rng = StdRng::seed_from_u64(12);
    let mut cubics: Vec<EndpointCubic> = (0..300)
        .map(|_| EndpointCubic {
            c0: rng.random_range(-1.0..1.0),
            dc: rng.random_range(-1.5..1.5),
            alpha: rng.random_range(-4.0..4.0),
            beta: rng.random_range(-6.0..6.0),
        })
        .collect();
    for (c0, dc) in [(0.3, 0.5), (0.3, -0.9), (-0.8, 1.2)] {
        cubics.push(EndpointCubic {
            c0,
            dc,
            alpha: 0.0,
            beta: 0.0,
        });
    }
    for c in &cubics {
        let (lo, hi) = c.range();
        let (s_lo, s_hi) = sampled_range(c);
        // exact extremes bound every sample and are found by the grid to O(step²)
        assert!(
            lo <= s_lo + 1e-14 && hi >= s_hi - 1e-14,
            "{c:?}: {lo}, {hi} vs {s_lo}, {s_hi}"
        );
        assert!(
            s_lo - lo < 1e-7 && hi - s_hi < 1e-7,
            "{c:?}: {lo}, {hi} vs {s_lo}, {s_hi}"
        );
    }
}

/// `quadratic_roots` promises roots without cancellation: on equations whose roots differ by
/// many orders of magnitude (where the schoolbook formula loses the small root) both roots
/// are accurate to a few ulps of themselves, and the degenerate cases are right.
#[test]
fn quadratic_roots_are_accurate_without_cancellation() {
    for (r1, r2, a) in [
        (-1e-8, -1e8, 1.0),
        (3e-9, 2e7, -2.0),
        (1.5, -2.5, 0.5),
        (-0.25, -0.25, 4.0),
    ] {
        // a (x - r1)(x - r2)
        let (b, c) = (-a * (r1 + r2), a * r1 * r2);
        let roots = quadratic_roots(a, b, c);
        let mut got: Vec<f64> = roots.iter().flatten().copied().collect();
        got.sort_by(f64::total_cmp);
        let mut want = [r1, r2];
        want.sort_by(f64::total_cmp);
        assert_eq!(got.len(), 2, "{a} (x - {r1})(x - {r2}): {roots:?}");
        for (g, w) in got.iter().zip(&want) {
            assert!(
                (g - w).abs() <= 1e-14 * w.abs(),
                "{a} (x - {r1})(x - {r2}): {roots:?}"
            );
        }
    }
    // no real roots, a linear equation, no equation, the double root at 0
    assert_eq!(quadratic_roots(1.0, 0.0, 1.0), [None, None]);
    assert_eq!(quadratic_roots(0.0, 2.0, -3.0), [Some(1.5), None]);
    assert_eq!(quadratic_roots(0.0, 0.0, 1.0), [None, None]);
    assert_eq!(quadratic_roots(2.0, 0.0, 0.0), [Some(0.0), None]);
}

/// `feasible_interval` finds where `violation ≤ tol`, the bound included: a convex violation
/// that equals `tol` exactly on `[−1, 2]` (a path touching the constraint's rounding
/// allowance) is feasible there, and one that stays above `tol` is refused with its least
/// value.
#[test]
fn the_feasible_interval_includes_the_tolerance_itself() {
    let tol = 1e-12;
    let flat = |x: f64| tol + (x - 2.0).max(0.0) + (-1.0 - x).max(0.0);
    let (lo, hi) = feasible_interval(flat, -5.0, 7.0, tol).expect("violation = tol is feasible");
    assert!(
        (lo + 1.0).abs() < 1e-12 && (hi - 2.0).abs() < 1e-12,
        "[{lo}, {hi}]"
    );
    let above = |x: f64| 2.0 * tol + (x - 0.5).abs();
    let (x, least) = feasible_interval(above, -5.0, 7.0, tol).unwrap_err();
    assert!(
        (x - 0.5).abs() < 1e-9 && (least - 2.0 * tol).abs() < 1e-9,
        "{x}, {least}"
    );
}

/// `golden_min` finds the minimum of a convex function to the resolution its values allow
/// (about `sqrt(ε)` of the bracket for a smooth minimum, far better at a kink), at an end of
/// the bracket too, and returns the function's value there; each step shrinks the bracket by
/// the golden ratio, so it collapses to floating-point resolution in 70 to 90 evaluations
/// (one per step after the first two).
#[test]
fn golden_section_finds_smooth_kinked_and_end_minima() {
    let ln2 = std::f64::consts::LN_2;
    // (f, bracket, minimizer, tolerance relative to the bracket)
    type Case = (fn(f64) -> f64, f64, f64, f64, f64);
    let cases: [Case; 5] = [
        (|x| (x - 0.3) * (x - 0.3), -1.0, 2.0, 0.3, 1e-7),
        (|x| x.exp() - 2.0 * x, -3.0, 4.0, ln2, 1e-7),
        (|x| (x - 0.7).abs(), 0.0, 1.0, 0.7, 1e-14),
        (
            |x| 2.0 * (x - 0.123_456).abs() + 0.5,
            -10.0,
            10.0,
            0.123_456,
            1e-12,
        ),
        (|x| x, 1.0, 3.0, 1.0, 1e-12),
    ];
    for (f, lo, hi, x_min, tol) in cases {
        let evaluations = std::cell::Cell::new(0);
        let counted = |x: f64| {
            evaluations.set(evaluations.get() + 1);
            f(x)
        };
        let (x, fx) = golden_min(counted, lo, hi);
        assert!(
            (x - x_min).abs() <= tol * (hi - lo),
            "[{lo}, {hi}]: {x} for {x_min}"
        );
        assert_eq!(fx, f(x));
        assert!(fx <= f(x_min) + 1e-14, "[{lo}, {hi}]: {fx} > {}", f(x_min));
        let n = evaluations.get();
        assert!((70..=90).contains(&n), "[{lo}, {hi}]: {n} evaluations");
    }
}

/// The planar planner's Δ's refuse what they cannot model, each condition alone: a joint axis
/// off +z, a joint frame rolled or pitched, an arm of three joints, a link-2 CM on the elbow
/// (Δ3 = 0), an arm index past the robot's.
#[test]
fn the_deltas_refuse_each_non_planar_or_degenerate_arm() {
    let paper = crate::robot::tests::paper();
    assert!(Deltas::of_arm(&paper, 1).is_ok());
    let refused = |change: &dyn Fn(&mut crate::robot::Robot), needle: &str| {
        let mut robot = paper.clone();
        change(&mut robot);
        match Deltas::of_arm(&robot, 1).expect_err(needle) {
            Refusal::Model(m) => assert!(m.contains(needle), "{m:?} lacks {needle:?}"),
            other => panic!("{other:?}: not the robot's refusal {needle:?}"),
        }
    };
    refused(
        &|r| r.arms[1].joints[1].axis = [1.0, 0.0, 0.0],
        "every joint axis along +z",
    );
    refused(&|r| r.arms[1].joints[0].origin.rpy[0] = 0.1, "roll 0.1");
    refused(&|r| r.arms[1].joints[1].origin.rpy[1] = -0.2, "pitch -0.2");
    refused(
        &|r| {
            let extra = r.arms[1].joints[1].clone();
            r.arms[1].joints.push(extra);
        },
        "exactly 2 joints per arm, the robot has 3",
    );
    let mut on_elbow = paper.clone();
    on_elbow.arms[1].joints[1].link.cm[0] = 0.0;
    match Deltas::of_arm(&on_elbow, 1) {
        Err(Refusal::Arms(arms)) => assert!(
            matches!(&arms[..], [Arm { arm: 1, refusal: ArmRefusal::Deltas(d) }] if d[3] == 0.0),
            "{arms:?}"
        ),
        other => panic!("Δ3 = 0 must be refused: {other:?}"),
    }
    match Deltas::of_arm(&paper, 2) {
        Err(Refusal::Model(m)) => assert!(m.contains("the robot has 2 arms"), "{m}"),
        other => panic!("{other:?}"),
    }
}

/// The inverse transform refuses only `|c| > 1`: at `c = ±1` exactly (the stretched and the
/// folded arm) it gives the configuration, and the forward transform takes it back.
#[test]
fn the_inverse_transform_accepts_the_stretched_and_folded_arm() {
    // binary constants, so that c = (v − Δ1)/(2Δ3) is exactly ±1
    let d = Deltas {
        d0: 1.0,
        d1: 2.0,
        d2: 0.5,
        d3: 0.25,
    };
    let branch = ElbowBranch::of(0.0, 0.5).unwrap();
    for (v, elbow) in [(2.5, 0.0), (1.5, std::f64::consts::PI)] {
        let [theta0, theta1, theta2] = inverse(&d, branch, 0.7, v, 0.3).unwrap();
        assert_eq!(theta1, 0.3);
        assert!((theta2 - theta1 - elbow).abs() < 1e-15, "{theta2}");
        let [u, v_back, w] = forward(&d, theta0, theta1, theta2);
        assert!((u - 0.7).abs() < 1e-15 && (v_back - v).abs() < 1e-15 && w == 0.3);
    }
    assert!(inverse(&d, branch, 0.7, 2.5 + 1e-15, 0.3).is_err());
}
