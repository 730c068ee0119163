//! Real polynomials in the monomial basis: evaluation with derivatives (allocation-free, for
//! sampling), products, and every real root in an interval (for exact ranges and `T_min`).

use crate::planner::numerics::bisect_boundary;

/// `Σ c[k] x^k`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Poly(pub Vec<f64>);

impl Poly {
    pub fn constant(c: f64) -> Poly {
        Poly(vec![c])
    }

    /// `a + b x`.
    pub fn linear(a: f64, b: f64) -> Poly {
        Poly(vec![a, b])
    }

    pub fn eval(&self, x: f64) -> f64 {
        self.0.iter().rev().fold(0.0, |acc, c| acc * x + c)
    }

    /// The value and the first `M − 1` derivatives at `x` (Horner with derivative carries).
    pub fn derivatives<const M: usize>(&self, x: f64) -> [f64; M] {
        let mut d = [0.0; M];
        for &c in self.0.iter().rev() {
            for j in (1..M).rev() {
                d[j] = d[j] * x + d[j - 1];
            }
            d[0] = d[0] * x + c;
        }
        let mut factorial = 1.0;
        for (j, v) in d.iter_mut().enumerate().skip(1) {
            factorial *= j as f64;
            *v *= factorial;
        }
        d
    }

    pub fn derivative(&self) -> Poly {
        Poly(
            self.0
                .iter()
                .enumerate()
                .skip(1)
                .map(|(k, c)| k as f64 * c)
                .collect(),
        )
    }

    pub fn mul(&self, other: &Poly) -> Poly {
        if self.0.is_empty() || other.0.is_empty() {
            return Poly::default();
        }
        let mut out = vec![0.0; self.0.len() + other.0.len() - 1];
        for (i, a) in self.0.iter().enumerate() {
            for (j, b) in other.0.iter().enumerate() {
                out[i + j] += a * b;
            }
        }
        Poly(out)
    }

    /// `self + s · other`.
    pub fn add_scaled(&mut self, other: &Poly, s: f64) {
        if self.0.len() < other.0.len() {
            self.0.resize(other.0.len(), 0.0);
        }
        for (a, b) in self.0.iter_mut().zip(&other.0) {
            *a += s * b;
        }
    }

    fn degree(&self) -> Option<usize> {
        self.0.iter().rposition(|&c| c != 0.0)
    }

    /// Every real root in `[lo, hi]`, ascending: the critical points (roots of the derivative,
    /// recursively) split the interval into monotone pieces, each with at most one root,
    /// found by bisection to the last bit (the last point of the first sign). The zero polynomial has none.
    pub fn roots_in(&self, lo: f64, hi: f64) -> Vec<f64> {
        let Some(degree) = self.degree() else {
            return Vec::new();
        };
        if degree == 0 {
            return Vec::new();
        }
        if degree == 1 {
            let r = -self.0[0] / self.0[1];
            return if (lo..=hi).contains(&r) {
                vec![r]
            } else {
                Vec::new()
            };
        }
        let mut points = vec![lo];
        points.extend(self.derivative().roots_in(lo, hi));
        points.push(hi);
        let mut roots: Vec<f64> = Vec::new();
        let push = |r: f64, roots: &mut Vec<f64>| {
            if roots.last() != Some(&r) {
                roots.push(r);
            }
        };
        for pair in points.windows(2) {
            let (a, b) = (pair[0], pair[1]);
            let (fa, fb) = (self.eval(a), self.eval(b));
            if fa == 0.0 {
                push(a, &mut roots);
            } else if fa.signum() != fb.signum() && fb != 0.0 {
                let sign = fa.signum();
                push(
                    bisect_boundary(|x| self.eval(x).signum() == sign, a, b),
                    &mut roots,
                );
            }
        }
        if self.eval(hi) == 0.0 {
            push(hi, &mut roots);
        }
        roots
    }

    /// `(min, max)` of the polynomial on `[lo, hi]`, exact to rounding (ends and critical
    /// points).
    pub fn range_on(&self, lo: f64, hi: f64) -> (f64, f64) {
        let mut points = vec![lo, hi];
        points.extend(self.derivative().roots_in(lo, hi));
        points
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
                let v = self.eval(x);
                (a.min(v), b.max(v))
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn roots_and_ranges_are_exact() {
        // (x − 0.1)(x − 0.5)(x − 0.9)(x + 2)(x − 1.5): two roots outside
        let p = [0.1, 0.5, 0.9, -2.0, 1.5]
            .iter()
            .fold(Poly::constant(1.0), |acc, r| {
                acc.mul(&Poly::linear(-r, 1.0))
            });
        let roots = p.roots_in(0.0, 1.0);
        assert_eq!(roots.len(), 3, "{roots:?}");
        for (r, want) in roots.iter().zip([0.1, 0.5, 0.9]) {
            assert!((r - want).abs() < 1e-15, "{r} for {want}");
        }
        let (lo, hi) = p.range_on(0.0, 1.0);
        let sampled = (0..=100_000).map(|i| p.eval(f64::from(i) / 1e5));
        let (slo, shi) = sampled.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
        assert!(lo <= slo && hi >= shi && slo - lo < 1e-9 && hi - shi < 1e-9);
        let d: [f64; 5] = p.derivatives(0.3);
        let mut q = p.clone();
        for (k, v) in d.iter().enumerate() {
            assert!((v - q.eval(0.3)).abs() < 1e-12, "derivative {k}");
            q = q.derivative();
        }
    }
}
