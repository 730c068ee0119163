//! The planners' numerical tools: golden-section minimization, bisection of a boundary, the
//! feasible interval of a convex violation, Brent's root finder and the chain rule to the
//! fourth order.

/// Minimizes a convex (or unimodal) `f` on `[lo, hi]` by golden-section search down to the
/// floating-point resolution of the interval. Returns `(x, f(x))` of the best point seen.
/// For a convex `f` equal values at the two probes mean a minimizer lies between them, so
/// flat stretches are handled.
pub(crate) fn golden_min(f: impl Fn(f64) -> f64, lo: f64, hi: f64) -> (f64, f64) {
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let (mut a, mut b) = (lo, hi);
    let mut x1 = b - g * (b - a);
    let mut x2 = a + g * (b - a);
    let (mut f1, mut f2) = (f(x1), f(x2));
    for _ in 0..300 {
        if !(x1 > a && x2 > x1 && b > x2) {
            break;
        }
        if f1 <= f2 {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - g * (b - a);
            f1 = f(x1);
        } else {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + g * (b - a);
            f2 = f(x2);
        }
    }
    if f1 <= f2 { (x1, f1) } else { (x2, f2) }
}

/// The boundary between `inside` (where `feasible` holds) and `outside` (where it does not)
/// of a set that is an interval, by bisection to floating-point resolution. Returns the last
/// feasible point, so the result itself is feasible.
pub(crate) fn bisect_boundary(
    feasible: impl Fn(f64) -> bool,
    mut inside: f64,
    mut outside: f64,
) -> f64 {
    for _ in 0..1100 {
        let mid = 0.5 * (inside + outside);
        if mid == inside || mid == outside {
            break;
        }
        if feasible(mid) {
            inside = mid;
        } else {
            outside = mid;
        }
    }
    inside
}

/// The interval where the convex `violation ≤ tol` inside `[lo, hi]` (whose ends must be
/// infeasible). `Err((x, violation(x)))` with the least violating point when it is empty.
pub(crate) fn feasible_interval(
    violation: impl Fn(f64) -> f64,
    lo: f64,
    hi: f64,
    tol: f64,
) -> Result<(f64, f64), (f64, f64)> {
    let (best, least) = golden_min(&violation, lo, hi);
    if least.is_nan() || least > tol {
        return Err((best, least));
    }
    let ok = |x: f64| violation(x) <= tol;
    Ok((bisect_boundary(ok, best, lo), bisect_boundary(ok, best, hi)))
}

/// A root of the continuous `f` in `[lo, hi]` where `f(lo)` and `f(hi)` have opposite signs
/// (Brent's method: bisection safeguarding secant and inverse quadratic steps), to `x_tol`.
/// `f`'s errors pass through; a bracket without a sign change is refused as one of them.
pub(crate) fn brent<E: From<String>>(
    mut f: impl FnMut(f64) -> Result<f64, E>,
    lo: f64,
    hi: f64,
    (f_lo, f_hi): (f64, f64),
    x_tol: f64,
) -> Result<f64, E> {
    let (mut a, mut b, mut fa, mut fb) = (lo, hi, f_lo, f_hi);
    if fa == 0.0 {
        return Ok(a);
    }
    if fb == 0.0 {
        return Ok(b);
    }
    if fa.signum() == fb.signum() {
        return Err(E::from(
            "brent: the interval does not bracket a root".to_string(),
        ));
    }
    let (mut c, mut fc) = (a, fa);
    let mut d = b - a;
    let mut e = d;
    for _ in 0..200 {
        if fb.signum() == fc.signum() {
            c = a;
            fc = fa;
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        let tol = 2.0 * f64::EPSILON * b.abs() + 0.5 * x_tol;
        let m = 0.5 * (c - b);
        if m.abs() <= tol || fb == 0.0 {
            return Ok(b);
        }
        if e.abs() >= tol && fa.abs() > fb.abs() {
            let s = fb / fa;
            let (mut p, mut q);
            if a == c {
                p = 2.0 * m * s;
                q = 1.0 - s;
            } else {
                let qa = fa / fc;
                let r = fb / fc;
                p = s * (2.0 * m * qa * (qa - r) - (b - a) * (r - 1.0));
                q = (qa - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if p > 0.0 {
                q = -q;
            } else {
                p = -p;
            }
            if 2.0 * p < (3.0 * m * q - (tol * q).abs()).min((e * q).abs()) {
                e = d;
                d = p / q;
            } else {
                d = m;
                e = m;
            }
        } else {
            d = m;
            e = m;
        }
        a = b;
        fa = fb;
        b += if d.abs() > tol { d } else { tol * m.signum() };
        fb = f(b)?;
    }
    Ok(b)
}

/// The value and first four time derivatives of `f(ξ(t))` from `f`'s `ξ` derivatives and
/// `ξ`'s time derivatives `[ξ', ξ'', ξ''', ξ'''']` (Faà di Bruno).
pub(crate) fn faa_di_bruno(f: [f64; 5], [v, a, j, s]: [f64; 4]) -> [f64; 5] {
    [
        f[0],
        f[1] * v,
        f[2] * v * v + f[1] * a,
        f[3] * v * v * v + 3.0 * f[2] * v * a + f[1] * j,
        f[4] * v * v * v * v
            + 6.0 * f[3] * v * v * a
            + f[2] * (3.0 * a * a + 4.0 * v * j)
            + f[1] * s,
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn brent_finds_roots() {
        let f = |x: f64| Ok::<_, String>(x.cos() - x);
        let r = brent(f, 0.0, 1.0, (1.0, 1f64.cos() - 1.0), 1e-15).unwrap();
        assert!((r.cos() - r).abs() < 1e-15);
    }

    /// Brent's method finds each root to its tolerance (`2ε|x| + x_tol/2`) from either
    /// orientation of the bracket, in no more evaluations than this implementation of Brent's
    /// algorithm (1973) needs: a handful on smooth simple roots where bisection alone needs
    /// about 50, more on a triple root (where interpolation gains little). A change in its
    /// step selection or its tolerance that costs evaluations shows as a higher count; the
    /// degenerate brackets are checked after.
    #[test]
    fn brent_converges_superlinearly_on_smooth_roots() {
        // (f, bracket, root, most evaluations)
        type Case = (fn(f64) -> f64, f64, f64, f64, usize);
        let cases: [Case; 8] = [
            (|x| x.cos() - x, 0.0, 1.0, 0.739_085_133_215_160_6, 6),
            (
                |x| x * x * x - 2.0 * x - 5.0,
                2.0,
                3.0,
                2.094_551_481_542_326_6,
                6,
            ),
            (|x| x.exp() - 2.0, -4.0, 3.0, std::f64::consts::LN_2, 10),
            (|x| (x - 0.3) * (1.0 + x * x), -2.0, 5.0, 0.3, 11),
            (
                |x| (x / 1e6).ln() - 1.2,
                3e6,
                4e6,
                3_320_116.922_736_547_4,
                6,
            ),
            (|x| (x - 1.0).powi(3), 0.0, 3.5, 1.0, 143),
            (|x| 1.0 / x - 2.0, 0.1, 1.0, 0.5, 2),
            (|x| (10.0 * (x - 0.2)).atan(), -1.0, 4.0, 0.2, 8),
        ];
        for (f, lo, hi, root, most) in cases {
            for (a, b) in [(lo, hi), (hi, lo)] {
                let mut evaluations = 0;
                let g = |x: f64| {
                    evaluations += 1;
                    Ok::<_, String>(f(x))
                };
                let r = brent(g, a, b, (f(a), f(b)), 1e-14).unwrap();
                let tol = 2.0 * f64::EPSILON * root.abs() + 1e-14;
                assert!((r - root).abs() <= tol, "{a}..{b}: {r} for {root}");
                assert!(evaluations <= most, "{a}..{b}: {evaluations} evaluations");
            }
        }
        let never = |_: f64| -> Result<f64, String> { panic!("no evaluation needed") };
        assert_eq!(brent(never, 1.0, 2.0, (0.0, 3.0), 1e-12), Ok(1.0));
        assert_eq!(brent(never, 1.0, 2.0, (-3.0, 0.0), 1e-12), Ok(2.0));
        assert!(brent(never, 1.0, 2.0, (1.0, 3.0), 1e-12).is_err());
    }
}
