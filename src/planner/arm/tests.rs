//! The promises of the feasibility analysis's search brackets and `b4` rules, each checked
//! against an independent computation from the cubic's definition. Wrong brackets that still
//! enclose the feasible set leave every plan unchanged, so the plan tests cannot see them.

use rand::{Rng, SeedableRng, rngs::StdRng};

use super::*;

/// `c(ξ)` from the definition of the endpoint cubic, not from `EndpointCubic::eval`.
fn c_at(problem: &ArmProblem, b4: f64, share: f64, xi: f64) -> f64 {
    let c = problem.cubic(b4, share);
    c.c0 + c.dc * xi + xi * (1.0 - xi) * (c.alpha + c.beta * xi)
}

/// The root of the affine `f` where it equals `target`, from its values at 0 and 1.
fn affine_solve(f: impl Fn(f64) -> f64, target: f64) -> f64 {
    let (f0, f1) = (f(0.0), f(1.0));
    (target - f0) / (f1 - f0)
}

/// Random one-arm problems of the paper robot's mission arm: start and final shoulder and
/// elbow angles on one elbow branch.
fn random_problems(seed: u64, n: usize) -> Vec<ArmProblem> {
    let d = Deltas::of_arm(&crate::robot::tests::paper(), 0).unwrap();
    let mut rng = StdRng::seed_from_u64(seed);
    (0..n)
        .map(|_| {
            let t1s = rng.random_range(-3.0..3.0);
            let t1f =
                t1s + rng.random_range(0.2..1.5) * if rng.random_bool(0.5) { 1.0 } else { -1.0 };
            let sign = if rng.random_bool(0.5) { 1.0 } else { -1.0 };
            let (es, ef) = (
                sign * rng.random_range(0.1..3.0),
                sign * rng.random_range(0.1..3.0),
            );
            let branch = ElbowBranch::of(t1s, t1s + es).unwrap();
            ArmProblem::new(d, branch, [t1s, t1s + es], [t1f, t1f + ef])
        })
        .collect()
}

fn assert_close(got: Interval, want: Interval, what: &str) {
    let tol = 1e-9 * (want.1 - want.0).abs().max(want.0.abs()).max(1e-300);
    assert!(
        (got.0 - want.0).abs() <= tol && (got.1 - want.1).abs() <= tol,
        "{what}: {got:?}, expected {want:?}"
    );
}

/// A tenth of the width on each side plus 1e-9 relative, whatever the order of the ends; a
/// point still gets a strictly positive pad.
#[test]
fn widen_pads_by_a_tenth_of_the_width_plus_a_relative_1e_9() {
    let (lo, hi) = widen(3.0, 1.0);
    let pad = 0.2 + 1e-9 * 4.0;
    assert!(
        (lo - (1.0 - pad)).abs() < 1e-15 && (hi - (3.0 + pad)).abs() < 1e-15,
        "{lo} {hi}"
    );
    let (lo, hi) = widen(-5.0, -5.0);
    let pad = 1e-9 * 6.0;
    assert!(
        (lo - (-5.0 - pad)).abs() < 1e-15 && (hi - (-5.0 + pad)).abs() < 1e-15,
        "{lo} {hi}"
    );
}

/// Where the affine `f` satisfies `|f| ≤ bound`, as `(lo, hi)`.
fn strip(f: impl Fn(f64) -> f64, bound: f64) -> Interval {
    let (a, b) = (affine_solve(&f, -bound), affine_solve(&f, bound));
    (a.min(b), a.max(b))
}

/// Both ends of `bracket` are infeasible at 21 values of the other variable across `other`.
fn assert_ends_infeasible(bracket: Interval, other: Interval, feasible: impl Fn(f64, f64) -> bool) {
    for i in 0..=20 {
        let x = other.0 + (other.1 - other.0) * f64::from(i) / 20.0;
        assert!(
            !feasible(bracket.0, x) && !feasible(bracket.1, x),
            "{bracket:?} at {x}"
        );
    }
}

/// The share bracket is the strip `|c(½)| ≤ 1` (the one constraint that does not depend on
/// `b4`), widened: its ends are infeasible for every `b4`, and it is no wider than that strip.
#[test]
fn the_share_bracket_is_the_b4_free_strip_at_the_middle_of_the_path() {
    for problem in &random_problems(21, 40) {
        let at = |b4: f64| strip(|s| c_at(problem, b4, s, 0.5), 1.0);
        assert_close(at(-3.7), at(0.0), "the strip does not depend on b4");
        let bracket = problem.share_bracket();
        assert_close(bracket, widen(at(0.0).0, at(0.0).1), "share bracket");
        assert_ends_infeasible(bracket, problem.b4_bracket(), |s, b4| {
            problem.is_feasible(b4, s)
        });
    }
}

/// The `b4` bracket is the strip `|c(¾) − c(¼)| ≤ 2` (which does not depend on the share),
/// widened: its ends are infeasible for every share.
#[test]
fn the_b4_bracket_is_the_share_free_strip_of_the_quarter_difference() {
    for problem in &random_problems(22, 40) {
        let diff = |share: f64| {
            move |b4: f64| c_at(problem, b4, share, 0.75) - c_at(problem, b4, share, 0.25)
        };
        let at = |share: f64| strip(diff(share), 2.0);
        assert_close(at(0.9), at(0.0), "the strip does not depend on the share");
        let bracket = problem.b4_bracket();
        assert_close(bracket, widen(at(0.0).0, at(0.0).1), "b4 bracket");
        assert_ends_infeasible(bracket, problem.share_bracket(), |b4, s| {
            problem.is_feasible(b4, s)
        });
    }
}

/// The paper's rule finds the `b4` of the widest share interval to 1e-9 of the `b4` range:
/// the vertex of the parabola through the widths at `b4` and `b4 ± 3e-6` of the range (the
/// width is smooth and concave at its maximum) lies there. A golden-section search alone is
/// about ten times less precise on the flat top.
#[test]
fn the_paper_rule_finds_the_widest_share_interval_precisely() {
    let mut checked = 0;
    for problem in &random_problems(23, 60) {
        let Ok(range) = problem.b4_range() else {
            continue;
        };
        let (b4, slice) = problem.paper_b4(range);
        let width = |b: f64| problem.share_interval(b).map_or(0.0, |(lo, hi)| hi - lo);
        let r = range.1 - range.0;
        let d = 3e-6 * r;
        let (w_lo, w_mid, w_hi) = (width(b4 - d), width(b4), width(b4 + d));
        assert_eq!(w_mid, slice.1 - slice.0);
        let vertex = b4 + d * (w_hi - w_lo) / (2.0 * (2.0 * w_mid - w_lo - w_hi));
        assert!(
            (b4 - vertex).abs() <= 1e-9 * r,
            "b4 {b4} vertex {vertex}: {:.2e} of the range",
            (b4 - vertex) / r
        );
        checked += 1;
    }
    assert!(checked > 30, "{checked}");
}

/// At a given share without a given `b4`, the planner's `b4` has the same margin to both
/// ends of the feasible `b4` interval there, and those ends are the edges of feasibility.
#[test]
fn the_centred_b4_has_equal_margins_to_both_edges() {
    let mut checked = 0;
    for problem in &random_problems(24, 40) {
        let Ok(shares) = problem.share_range() else {
            continue;
        };
        let share = shares.0 + 0.3 * (shares.1 - shares.0);
        let (lo, hi) = problem.b4_interval(share).unwrap();
        let b4 = problem.centred_b4(share).unwrap();
        let eps = 1e-9 * (hi - lo);
        assert!(problem.is_feasible(lo, share) && problem.is_feasible(hi, share));
        assert!(!problem.is_feasible(lo - eps, share) && !problem.is_feasible(hi + eps, share));
        assert!(
            ((b4 - lo) - (hi - b4)).abs() <= 1e-12 * (hi - lo),
            "{lo} {b4} {hi}"
        );
        checked += 1;
    }
    assert!(checked > 10);
}

/// The refusals carry the elbow angle `θ2 − θ1` they are about, and the start's branch.
#[test]
fn the_elbow_refusals_carry_the_elbow_angles() {
    let d = Deltas::of_arm(&crate::robot::tests::paper(), 0).unwrap();
    assert_eq!(
        arm_problem(d, [0.3, 0.3], [0.5, 0.9]),
        Err(MotionRefusal::SingularStartElbow(0.0))
    );
    assert_eq!(
        arm_problem(d, [0.2, 0.7], [0.4, 0.1]),
        Err(MotionRefusal::BranchChange {
            elbow: [0.7 - 0.2, 0.1 - 0.4],
            sigma: 1
        })
    );
}
