//! The exact base rotation along a planned path (planning model 2).
//!
//! With zero momentum the base rotation along a joint path depends on the path's geometry
//! only: with the path parameter `ξ ∈ [0, 1]` (the normalized shoulder angle `w` of the
//! paper's transform, the same for every arm), the absolute link angles `θ_a(ξ)` are fixed by
//! the paper's polynomials and the base attitude `θ0(ξ)` solves
//!
//! ```text
//! θ0' = Σ_a A_a / (1 + B),   A_a = ω_z(q, r_a),   B = ω_z(q, e)
//! ```
//!
//! where `ω_z(q, ·)` is the base yaw rate of the full robot's zero-momentum map (both arms
//! coupled, shoulder mounts, link CM offsets, rotors with their gears: [`MomentumMap`]) for
//! joint rates `·`, `q` the relative joint angles (`q_a1 = θ_a1 − θ0 − ψ_a1`,
//! `q_a2 = θ_a2 − θ_a1 − ψ_a2`, `ψ` the origins' yaws), `r_a` arm `a`'s rates with the base
//! held (`θ_a1'`, `θ_a2' − θ_a1'`) and `e` one on every arm's first joint (the base's own
//! turn carries the shoulders). `A_a / (1 + B)` is arm `a`'s share of the rotation.
//!
//! The ODE is integrated by Chebyshev–Picard iteration on adaptive segments of `ξ`: on each
//! segment `θ0'` is a Chebyshev series on 16 Lobatto nodes, iterated to a fixed point and
//! accepted when its tail coefficients are below [`TOLERANCE`] (else the segment is halved).
//! The result is smooth in `ξ` to all orders the outputs need, closed-form to evaluate, and
//! independent of the motion's duration.

use crate::dynamics::MomentumMap;

/// Nodes per segment.
pub(super) const N: usize = 16;
/// Accepted size of a segment's last two Chebyshev coefficients of `θ0'` (rad).
pub const TOLERANCE: f64 = 1e-13;
const MIN_WIDTH: f64 = 1e-7;
const MAX_SEGMENTS: usize = 2000;
const PICARD_ITERATIONS: usize = 60;

/// Coefficients of one quantity on a segment, in `x ∈ [-1, 1]`: its integral (the quantity
/// itself from the segment's start), and its rate with the rate's first three derivatives.
#[derive(Clone, Debug)]
struct Series {
    value: [f64; N + 1],
    rate: [[f64; N + 1]; 4],
}

impl Series {
    fn of(rate: &[f64; N]) -> Series {
        let mut derivatives = [[0.0; N + 1]; 4];
        derivatives[0][..N].copy_from_slice(rate);
        for k in 1..4 {
            derivatives[k] = derivative(&derivatives[k - 1]);
        }
        Series {
            value: integral(rate),
            rate: derivatives,
        }
    }
}

/// One segment `[a, b]` of `ξ`: the values at `a` and the series, for the base (`[0]`) and
/// each arm's share (`[1 + arm]`).
#[derive(Clone, Debug)]
struct Segment {
    a: f64,
    b: f64,
    start: Vec<f64>,
    series: Vec<Series>,
}

/// `θ0(ξ)` and each arm's share `s_a(ξ)` (with `θ0 = θ0(0) + Σ s_a`) along the whole path.
#[derive(Clone, Debug)]
pub struct ExactRotation {
    segments: Vec<Segment>,
}

/// A function of `ξ` and its first four derivatives in `ξ`.
pub type Derivatives = [f64; 5];

/// Chebyshev–Lobatto nodes on [-1, 1] in ascending order and `T_k(x_j)`.
pub(super) struct Basis {
    pub x: [f64; N],
    t: [[f64; N]; N],
}

impl Basis {
    pub fn new() -> Basis {
        let mut x = [0.0; N];
        let mut t = [[0.0; N]; N];
        for j in 0..N {
            let angle = std::f64::consts::PI * (1.0 - j as f64 / (N - 1) as f64);
            x[j] = angle.cos();
            for (k, row) in t.iter_mut().enumerate() {
                row[j] = (k as f64 * angle).cos();
            }
        }
        Basis { x, t }
    }

    /// Chebyshev coefficients of the polynomial through `values` at the nodes (DCT-I).
    pub fn coefficients(&self, values: &[f64; N]) -> [f64; N] {
        let mut c = [0.0; N];
        for (k, ck) in c.iter_mut().enumerate() {
            let mut sum = 0.0;
            for (j, (value, t)) in values.iter().zip(&self.t[k]).enumerate() {
                let w = if j == 0 || j == N - 1 { 0.5 } else { 1.0 };
                sum += w * value * t;
            }
            *ck = sum * 2.0 / (N - 1) as f64;
        }
        c[0] *= 0.5;
        c[N - 1] *= 0.5;
        c
    }
}

/// Coefficients (degree `N`, one more) of `∫_{-1}^x f` for `f = Σ c_k T_k`.
fn integral(c: &[f64; N]) -> [f64; N + 1] {
    let at = |k: usize| if k < N { c[k] } else { 0.0 };
    let mut out = [0.0; N + 1];
    out[1] = at(0) - 0.5 * at(2);
    for (k, o) in out.iter_mut().enumerate().skip(2) {
        *o = (at(k - 1) - at(k + 1)) / (2.0 * k as f64);
    }
    // the constant makes the integral vanish at x = -1 (T_k(-1) = (-1)^k)
    out[0] = -(1..=N)
        .map(|k| if k % 2 == 0 { out[k] } else { -out[k] })
        .sum::<f64>();
    out
}

/// Coefficients of `df/dx` for `f = Σ c_k T_k`.
pub(super) fn derivative(c: &[f64; N + 1]) -> [f64; N + 1] {
    let mut d = [0.0; N + 1];
    for k in (1..=N).rev() {
        let next = if k < N { d[k + 1] } else { 0.0 };
        d[k - 1] = next + 2.0 * k as f64 * c[k];
    }
    d[0] *= 0.5;
    d
}

/// `Σ c_k T_k(x)` by Clenshaw's recurrence.
pub(super) fn clenshaw(c: &[f64], x: f64) -> f64 {
    let (mut b1, mut b2) = (0.0, 0.0);
    for &ck in c.iter().skip(1).rev() {
        let b0 = 2.0 * x * b1 - b2 + ck;
        b2 = b1;
        b1 = b0;
    }
    x * b1 - b2 + c[0]
}

/// One arm's path as the integration needs it: its absolute link angles and their `ξ`
/// derivatives at path parameter `ξ`.
pub(crate) trait ArmGeometry {
    fn geometry(&self, xi: f64) -> ([f64; 2], [f64; 2]);
}

/// What the integration evaluates along the path: the joint angles at `(ξ, θ0)` and the
/// momentum map's yaw rates.
pub(crate) struct Path<'a, A: ArmGeometry> {
    pub arms: &'a [A],
    /// Per arm, the yaws `ψ` of the two joints' origins.
    pub yaw: &'a [[f64; 2]],
    pub map: &'a mut MomentumMap,
    q: Vec<f64>,
    rates: Vec<Vec<f64>>,
    twists: Vec<[f64; 6]>,
}

impl<'a, A: ArmGeometry> Path<'a, A> {
    pub fn new(arms: &'a [A], yaw: &'a [[f64; 2]], map: &'a mut MomentumMap) -> Self {
        let n = 2 * arms.len();
        Path {
            arms,
            yaw,
            map,
            q: vec![0.0; n],
            rates: vec![vec![0.0; n]; arms.len() + 1],
            twists: vec![[0.0; 6]; arms.len() + 1],
        }
    }

    /// The base rate `θ0'` and each arm's share rate at `(ξ, θ0)`, into `out`
    /// (`out[0]` the base, `out[1 + a]` arm `a`).
    fn rates(&mut self, xi: f64, theta0: f64, out: &mut [f64]) -> Result<(), String> {
        let n_arms = self.arms.len();
        for r in &mut self.rates {
            r.fill(0.0);
        }
        for (a, path) in self.arms.iter().enumerate() {
            let (theta, dtheta) = path.geometry(xi);
            let [psi1, psi2] = self.yaw[a];
            self.q[2 * a] = theta[0] - theta0 - psi1;
            self.q[2 * a + 1] = theta[1] - theta[0] - psi2;
            self.rates[a][2 * a] = dtheta[0];
            self.rates[a][2 * a + 1] = dtheta[1] - dtheta[0];
            self.rates[n_arms][2 * a] = 1.0;
        }
        let rates: Vec<&[f64]> = self.rates.iter().map(Vec::as_slice).collect();
        self.map.base_twists(&self.q, &rates, &mut self.twists)?;
        let denominator = 1.0 + self.twists[n_arms][2];
        if !(denominator.is_finite() && denominator > 0.0) {
            return Err(format!(
                "the zero-momentum map is singular at ξ = {xi} (1 + B = {denominator})"
            ));
        }
        out[0] = 0.0;
        for a in 0..n_arms {
            let share = self.twists[a][2] / denominator;
            out[1 + a] = share;
            out[0] += share;
        }
        Ok(())
    }
}

impl ExactRotation {
    /// Integrates `θ0(ξ)` from `theta0_start` along `path`.
    pub(crate) fn integrate(
        path: &mut Path<impl ArmGeometry>,
        theta0_start: f64,
    ) -> Result<Self, String> {
        let basis = Basis::new();
        let n_arms = path.arms.len();
        let mut segments: Vec<Segment> = Vec::new();
        let mut pending: Vec<(f64, f64)> = (0..8)
            .rev()
            .map(|i| (i as f64 / 8.0, (i + 1) as f64 / 8.0))
            .collect();
        let mut start = vec![0.0; n_arms + 1];
        start[0] = theta0_start;
        let mut values = vec![[0.0; N]; n_arms + 1];
        let mut out = vec![0.0; n_arms + 1];
        while let Some((a, b)) = pending.pop() {
            let half = 0.5 * (b - a);
            let mid = 0.5 * (a + b);
            // Picard iteration for θ0 at the nodes
            let mut theta = [start[0]; N];
            let mut converged = false;
            for _ in 0..PICARD_ITERATIONS {
                for j in 0..N {
                    path.rates(mid + half * basis.x[j], theta[j], &mut out)?;
                    for (v, o) in values.iter_mut().zip(&out) {
                        v[j] = *o;
                    }
                }
                let c = basis.coefficients(&values[0]);
                let big = integral(&c);
                let mut change = 0.0f64;
                for (x, theta) in basis.x.iter().zip(theta.iter_mut()) {
                    let next = start[0] + half * clenshaw(&big, *x);
                    change = change.max((next - *theta).abs());
                    *theta = next;
                }
                if change <= 1e-15 * (1.0 + start[0].abs()) {
                    converged = true;
                    break;
                }
            }
            // the rates at the converged nodes
            for j in 0..N {
                path.rates(mid + half * basis.x[j], theta[j], &mut out)?;
                for (v, o) in values.iter_mut().zip(&out) {
                    v[j] = *o;
                }
            }
            let rates: Vec<[f64; N]> = values.iter().map(|v| basis.coefficients(v)).collect();
            let tail = rates[0][N - 1].abs() + rates[0][N - 2].abs();
            let series = rates.iter().map(Series::of).collect();
            let width = b - a;
            let accurate = converged && tail * width <= TOLERANCE;
            if !accurate && width > MIN_WIDTH && segments.len() + pending.len() < MAX_SEGMENTS {
                pending.push((mid, b));
                pending.push((a, mid));
                continue;
            }
            let segment = Segment {
                a,
                b,
                start: start.clone(),
                series,
            };
            for (i, s) in start.iter_mut().enumerate() {
                *s = segment.value(i, b)[0];
            }
            segments.push(segment);
        }
        Ok(ExactRotation { segments })
    }

    fn segment(&self, xi: f64) -> &Segment {
        let i = self
            .segments
            .partition_point(|s| s.b < xi)
            .min(self.segments.len() - 1);
        &self.segments[i]
    }

    /// `θ0` and its first four `ξ` derivatives at `xi` (clamped to [0, 1]).
    pub fn base(&self, xi: f64) -> Derivatives {
        let xi = xi.clamp(0.0, 1.0);
        self.segment(xi).value(0, xi)
    }

    /// Arm `arm`'s share of the rotation since the start, and its `ξ` derivatives.
    pub fn share(&self, arm: usize, xi: f64) -> Derivatives {
        let xi = xi.clamp(0.0, 1.0);
        self.segment(xi).value(1 + arm, xi)
    }

    pub fn final_attitude(&self) -> f64 {
        self.base(1.0)[0]
    }

    pub fn segments(&self) -> usize {
        self.segments.len()
    }
}

impl Segment {
    /// Quantity `i` (0 the base, 1 + arm a share) and its derivatives at `xi` in the segment.
    fn value(&self, i: usize, xi: f64) -> Derivatives {
        let half = 0.5 * (self.b - self.a);
        let x = ((xi - self.a) / half - 1.0).clamp(-1.0, 1.0);
        let s = &self.series[i];
        let mut out = [
            self.start[i] + half * clenshaw(&s.value, x),
            0.0,
            0.0,
            0.0,
            0.0,
        ];
        let mut scale = 1.0;
        for (k, coefficients) in s.rate.iter().enumerate() {
            out[k + 1] = clenshaw(coefficients, x) / scale;
            scale *= half;
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn chebyshev_tools_are_exact_on_polynomials() {
        let basis = Basis::new();
        // f(x) = 3x^3 - x + 2: derivative 9x^2 - 1, integral from -1: 3x^4/4 - x^2/2 + 2x + c
        let f = |x: f64| 3.0 * x * x * x - x + 2.0;
        let c = basis.coefficients(&basis.x.map(f));
        let big = integral(&c);
        let s = Series::of(&c);
        let d = s.rate[1];
        for x in [-1.0, -0.3, 0.2, 0.9, 1.0] {
            assert!((clenshaw(&c, x) - f(x)).abs() < 1e-14);
            let err = (clenshaw(&d, x) - (9.0 * x * x - 1.0)).abs();
            assert!(err < 1e-12, "{x}: {err:e}");
            let exact = |x: f64| 0.75 * x.powi(4) - 0.5 * x * x + 2.0 * x;
            assert!((clenshaw(&big, x) - (exact(x) - exact(-1.0))).abs() < 1e-14);
        }
    }

    /// A straight joint path: absolute link angles linear in `ξ`.
    struct Straight {
        from: [f64; 2],
        to: [f64; 2],
    }

    impl ArmGeometry for Straight {
        fn geometry(&self, xi: f64) -> ([f64; 2], [f64; 2]) {
            let d = [self.to[0] - self.from[0], self.to[1] - self.from[1]];
            ([self.from[0] + xi * d[0], self.from[1] + xi * d[1]], d)
        }
    }

    /// The base attitude along straight paths of both paper arms from `theta0`, with every
    /// angle turned by `offset`: by Chebyshev–Picard and by classical RK4 on the same ODE.
    fn integrate_both(offset: f64) -> (ExactRotation, f64) {
        let robot = crate::robot::tests::paper();
        let mut map = MomentumMap::new(&robot).unwrap();
        let arms = [
            Straight {
                from: [0.0, 0.5],
                to: [0.6, 1.2],
            },
            Straight {
                from: [3.1, 2.6],
                to: [2.4, 1.7],
            },
        ]
        .map(|a| Straight {
            from: a.from.map(|t| t + offset),
            to: a.to.map(|t| t + offset),
        });
        let yaw = [[0.0, 0.0], [0.0, 0.0]];
        let mut path = Path::new(&arms, &yaw, &mut map);
        let theta0 = 0.2 + offset;
        let picard = ExactRotation::integrate(&mut path, theta0).unwrap();
        let mut out = [0.0; 3];
        let mut rate = |xi: f64, theta: f64| {
            path.rates(xi, theta, &mut out).unwrap();
            out[0]
        };
        let n = 4000;
        let h = 1.0 / f64::from(n);
        let mut theta = theta0;
        for i in 0..n {
            let xi = f64::from(i) * h;
            let k1 = rate(xi, theta);
            let k2 = rate(xi + 0.5 * h, theta + 0.5 * h * k1);
            let k3 = rate(xi + 0.5 * h, theta + 0.5 * h * k2);
            let k4 = rate(xi + h, theta + h * k3);
            theta += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        }
        (picard, theta)
    }

    /// The Chebyshev–Picard integral agrees with RK4 on a fine grid, accepts its eight initial
    /// segments on this smooth path without halving, and does not see whole base turns: eight turns
    /// on, the rotation is the same to the rounding of a 50 rad attitude on as many segments
    /// (the iteration's stop is relative to the attitude's size).
    #[test]
    fn chebyshev_picard_agrees_with_rk4_and_ignores_whole_turns() {
        let (home, rk4) = integrate_both(0.0);
        let rotation = home.final_attitude() - 0.2;
        assert!(
            (home.final_attitude() - rk4).abs() < 1e-12,
            "{} vs RK4 {rk4}",
            home.final_attitude()
        );
        assert!(rotation.abs() > 0.01, "{rotation}");
        assert_eq!(
            home.segments(),
            8,
            "the eight initial segments need no halving here"
        );
        let offset = 16.0 * std::f64::consts::PI;
        let (turned, _) = integrate_both(offset);
        let turned_rotation = turned.final_attitude() - 0.2 - offset;
        assert!(
            (turned_rotation - rotation).abs() < 1e-13,
            "{turned_rotation} vs {rotation}"
        );
        assert_eq!(turned.segments(), home.segments());
    }

    /// The DCT-I at the nodes inverts the Chebyshev series of every degree up to `N − 1`,
    /// the ends of the spectrum (`T_0`, `T_{N−1}`, halved weights) included.
    #[test]
    fn chebyshev_coefficients_invert_the_series_of_full_degree() {
        let basis = Basis::new();
        let c: [f64; N] = std::array::from_fn(|k| ((k * 7 + 3) % 11) as f64 / 5.0 - 1.0);
        let back = basis.coefficients(&basis.x.map(|x| clenshaw(&c, x)));
        for (k, (got, want)) in back.iter().zip(&c).enumerate() {
            assert!((got - want).abs() < 1e-14, "T_{k}: {got} for {want}");
        }
    }
}
