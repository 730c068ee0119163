//! The path family of the general planner: per joint
//! `q(ξ) = q_start + (q_final − q_start) p(ξ) + Σ_k c_k b_k(ξ)`, with `p` the rest-to-rest
//! quintic and `b_k(ξ) = 64 ξ³ (1 − ξ)³ P_k(2ξ − 1)` (`P_k` Legendre) shapes that vanish with
//! their first two derivatives at both ends; the path parameter follows the paper's quintic
//! time law `ξ = p((t − t_start) / T)`. Every time derivative of `q` up to the fourth is then
//! zero at both ends, whatever the coefficients: the references join the rest before and after
//! the motion smoothly (C⁴).

use super::polynomial::Poly;
use crate::planner::numerics::faa_di_bruno;

/// `10x³ − 15x⁴ + 6x⁵`: 0 → 1 with zero first and second derivatives at both ends.
pub fn rest_to_rest() -> Poly {
    Poly(vec![0.0, 0.0, 0.0, 10.0, -15.0, 6.0])
}

/// The shape `b_k` (k from 0): `64 ξ³ (1 − ξ)³ P_k(2ξ − 1)`, 1 at the middle for `k = 0`.
pub fn shape(k: usize) -> Poly {
    let bump = Poly(vec![0.0, 0.0, 0.0, 64.0, -192.0, 192.0, -64.0]);
    let y = Poly::linear(-1.0, 2.0);
    // Bonnet: (k + 1) P_{k+1} = (2k + 1) y P_k − k P_{k−1}
    let (mut previous, mut legendre) = (Poly::constant(0.0), Poly::constant(1.0));
    for j in 0..k {
        let j = j as f64;
        let mut next = y.mul(&legendre);
        next.0
            .iter_mut()
            .for_each(|c| *c *= (2.0 * j + 1.0) / (j + 1.0));
        next.add_scaled(&previous, -j / (j + 1.0));
        previous = std::mem::replace(&mut legendre, next);
    }
    bump.mul(&legendre)
}

/// What one unknown of the solve changes: joint `joint`'s path by `shape` per unit.
#[derive(Clone, Debug, PartialEq)]
pub struct Column {
    pub joint: usize,
    pub shape: Poly,
    pub shape_rate: Poly,
}

impl Column {
    pub fn new(joint: usize, shape: Poly) -> Column {
        let shape_rate = shape.derivative();
        Column {
            joint,
            shape,
            shape_rate,
        }
    }
}

/// Every joint's path in `ξ` for the unknowns `x` (one per column), and its rate.
#[derive(Clone, Debug, PartialEq)]
pub struct JointPaths {
    pub q: Vec<Poly>,
    pub rate: Vec<Poly>,
}

impl JointPaths {
    pub fn new(q_start: &[f64], q_final: &[f64], columns: &[Column], x: &[f64]) -> JointPaths {
        let p = rest_to_rest();
        let mut q: Vec<Poly> = q_start
            .iter()
            .zip(q_final)
            .map(|(&a, &b)| {
                let mut path = Poly::constant(a);
                path.add_scaled(&p, b - a);
                path
            })
            .collect();
        for (column, &value) in columns.iter().zip(x) {
            q[column.joint].add_scaled(&column.shape, value);
        }
        let rate = q.iter().map(Poly::derivative).collect();
        JointPaths { q, rate }
    }

    /// Joint angles and rates (in `ξ`) at `xi`, into `q` and `dq`.
    pub fn at(&self, xi: f64, q: &mut [f64], dq: &mut [f64]) {
        for ((path, rate), (q, dq)) in self.q.iter().zip(&self.rate).zip(q.iter_mut().zip(dq)) {
            *q = path.eval(xi);
            *dq = rate.eval(xi);
        }
    }
}

/// The time law `ξ(t)` and its first four time derivatives; `ξ` holds 0 before the motion and
/// 1 after it.
pub fn time_law(t: f64, t_start: f64, duration: f64) -> [f64; 5] {
    let tau = (t - t_start) / duration;
    if tau <= 0.0 {
        return [0.0; 5];
    }
    if tau >= 1.0 {
        return [1.0, 0.0, 0.0, 0.0, 0.0];
    }
    let d: [f64; 5] = rest_to_rest().derivatives(tau);
    let mut scale = 1.0;
    let mut out = [0.0; 5];
    for (o, v) in out.iter_mut().zip(d) {
        *o = v * scale;
        scale /= duration;
    }
    out
}

/// Time derivatives of `q(ξ(t))` from the path's `ξ` derivatives `d` and the time law `s`.
pub fn chain(d: &[f64; 5], s: &[f64; 5]) -> [f64; 5] {
    faa_di_bruno(*d, [s[1], s[2], s[3], s[4]])
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The shapes vanish with two derivatives at both ends, are Legendre-weighted bumps, and
    /// the chain rule reproduces the composed polynomial's derivatives.
    #[test]
    fn shapes_rest_at_both_ends_and_the_chain_rule_is_exact() {
        for k in 0..4 {
            let b = shape(k);
            for x in [0.0, 1.0] {
                let d: [f64; 4] = b.derivatives(x);
                assert!(
                    d[..3].iter().all(|v| v.abs() < 1e-12),
                    "b_{k} at {x}: {d:?}"
                );
            }
        }
        assert!((shape(0).eval(0.5) - 1.0).abs() < 1e-15);
        // P_2(y) = (3y² − 1)/2 at y = 2·0.8 − 1 = 0.6
        let bump = 64.0 * 0.8f64.powi(3) * 0.2f64.powi(3);
        let want = bump * (3.0 * 0.36 - 1.0) / 2.0;
        assert!(
            (shape(2).eval(0.8) - want).abs() < 1e-12,
            "{} vs {want}",
            shape(2).eval(0.8)
        );
        // q(ξ) = ξ² + 3ξ⁴ along the time law: derivatives against the composed polynomial
        let q = Poly(vec![0.0, 0.0, 1.0, 0.0, 3.0]);
        let duration: f64 = 2.0;
        let composed = {
            // p(t / T) as a polynomial in t
            let p = rest_to_rest();
            let scaled = Poly(
                p.0.iter()
                    .enumerate()
                    .map(|(k, c)| c / duration.powi(k as i32))
                    .collect(),
            );
            q.0.iter()
                .enumerate()
                .fold(Poly::default(), |mut acc, (k, c)| {
                    let power = (0..k).fold(Poly::constant(1.0), |a, _| a.mul(&scaled));
                    acc.add_scaled(&power, *c);
                    acc
                })
        };
        for t in [0.3, 1.0, 1.7] {
            let got = chain(
                &q.derivatives(time_law(t, 0.0, duration)[0]),
                &time_law(t, 0.0, duration),
            );
            let want: [f64; 5] = composed.derivatives(t);
            for (g, w) in got.iter().zip(want) {
                assert!(
                    (g - w).abs() < 1e-9 * (1.0 + w.abs()),
                    "{got:?} vs {want:?}"
                );
            }
        }
    }
}
