//! A damped spring-mass oscillator `m x'' + c x' + k x = F`: the small test model of the FMI
//! layer. Each step is solved exactly for the input held constant over the step, so results
//! are analytic and do not depend on the step size (up to rounding). In Model Exchange its
//! continuous states are `x` and `v` (`der(x) = v`, `der(v) = (F - c v - k x) / m`), and
//! `steps` stays 0 (there are no communication steps).

use std::sync::Arc;

use serde::{Deserialize, Serialize};

use crate::fmi::*;

pub const VR_M: u32 = 0;
pub const VR_C: u32 = 1;
pub const VR_K: u32 = 2;
pub const VR_X0: u32 = 3;
pub const VR_V0: u32 = 4;
pub const VR_F: u32 = 5;
pub const VR_X: u32 = 6;
pub const VR_V: u32 = 7;
/// Model Exchange: the derivatives of the states `x` and `v` (added after the declarations).
pub const VR_DER_X: u32 = 8;
pub const VR_DER_V: u32 = 9;
/// Integer output: the number of steps taken.
pub const VR_STEPS: u32 = 0;

pub const ENTRY: ModelEntry = ModelEntry {
    name: "Oscillator",
    load: |_| Ok(factory() as Arc<dyn ModelFactory>),
};

/// The Oscillator's model type (it needs no resources).
pub fn factory() -> Arc<DeclaredFactory<Oscillator>> {
    Arc::new(DeclaredFactory::new(
        meta(),
        declarations(),
        Oscillator::default,
    ))
}

pub fn description() -> ModelDescription {
    factory().description().clone()
}

fn meta() -> ModelDescription {
    ModelDescription {
        model_name: "Oscillator".into(),
        model_identifier: "Oscillator".into(),
        description: "Damped spring-mass oscillator m x'' + c x' + k x = F, solved exactly over each communication step".into(),
        version: "1.0".into(),
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 10.0,
            tolerance: 1e-9,
            step_size: 0.01,
        },
        log_categories: vec![],
        variables: vec![],
        identity: String::new(),
        provides_derivatives: true,
    }
}

fn declarations() -> Vec<Declaration<Oscillator>> {
    type D = Declaration<Oscillator>;
    // Outputs: no direct feedthrough (they are states of the step, not functions of F); before
    // initialization they follow their start values x0 and v0.
    vec![
        D::parameter("m", |o: &mut Oscillator| &mut o.m)
            .unit("kg")
            .min(0.0)
            .describe("Mass (> 0)"),
        D::parameter("c", |o: &mut Oscillator| &mut o.c)
            .unit("N.s/m")
            .min(0.0)
            .variability(Variability::Tunable)
            .describe("Viscous damping (>= 0)"),
        D::parameter("k", |o: &mut Oscillator| &mut o.k)
            .unit("N/m")
            .min(0.0)
            .describe("Spring stiffness (> 0)"),
        D::parameter("x0", |o: &mut Oscillator| &mut o.x0)
            .unit("m")
            .describe("Initial position"),
        D::parameter("v0", |o: &mut Oscillator| &mut o.v0)
            .unit("m/s")
            .describe("Initial velocity"),
        D::input("F", |o: &mut Oscillator| &mut o.force)
            .unit("N")
            .describe("External force, held constant over each step"),
        calculated_output(
            D::output("x", |o: &mut Oscillator| Ok(o.current().0))
                .unit("m")
                .describe("Position")
                .state(0),
        ),
        calculated_output(
            D::output("v", |o: &mut Oscillator| Ok(o.current().1))
                .unit("m/s")
                .describe("Velocity")
                .state(1),
        ),
        calculated_output(
            D::output("steps", |o: &mut Oscillator| Ok(o.steps))
                .variability(Variability::Discrete)
                .describe("Number of communication steps taken"),
        ),
    ]
}

fn calculated_output(d: Declaration<Oscillator>) -> Declaration<Oscillator> {
    d.initial(Initial::Calculated)
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Oscillator {
    m: f64,
    c: f64,
    k: f64,
    x0: f64,
    v0: f64,
    force: f64,
    x: f64,
    v: f64,
    steps: i32,
    initialized: bool,
}

impl Default for Oscillator {
    fn default() -> Self {
        Oscillator {
            m: 1.0,
            c: 0.5,
            k: 4.0,
            x0: 1.0,
            v0: 0.0,
            force: 0.0,
            x: 1.0,
            v: 0.0,
            steps: 0,
            initialized: false,
        }
    }
}

impl Oscillator {
    /// Position and velocity (their start values before initialization).
    fn current(&self) -> (f64, f64) {
        if self.initialized {
            (self.x, self.v)
        } else {
            (self.x0, self.v0)
        }
    }
}

/// The part of the state the declared variables do not hold.
#[derive(Serialize, Deserialize)]
struct Dynamics {
    x: f64,
    v: f64,
    steps: i32,
}

/// The exact solution of `m x'' + c x' + k x = F` over `h` for constant `F` (`k > 0`):
/// with `y = x - F/k`, `γ = c/2m`, `ω² = k/m`, `D = γ² - ω²`,
/// `y(h) = e^{-γh} [y0 C + (v0 + γ y0) S]`, `v(h) = e^{-γh} [v0 C - (ω² y0 + γ v0) S]`,
/// where `C = cos(√-D h)`, `S = sin(√-D h)/√-D` (under-damped), `cosh`/`sinh` (over-damped),
/// `C = 1`, `S = h` (critical). Near `D h² = 0` a series keeps all three one formula.
pub fn exact_step(m: f64, c: f64, k: f64, force: f64, x: f64, v: f64, h: f64) -> (f64, f64) {
    let gamma = c / (2.0 * m);
    let omega2 = k / m;
    let d = gamma * gamma - omega2;
    let z = d * h * h;
    let y0 = x - force / k;
    // e^{-γh} C and e^{-γh} S.
    let (ec, es) = if z.abs() < 1e-3 {
        let decay = (-gamma * h).exp();
        let c_series = 1.0 + z / 2.0 + z * z / 24.0 + z * z * z / 720.0;
        let s_series = h * (1.0 + z / 6.0 + z * z / 120.0 + z * z * z / 5040.0);
        (decay * c_series, decay * s_series)
    } else if d < 0.0 {
        let wd = (-d).sqrt();
        let decay = (-gamma * h).exp();
        (decay * (wd * h).cos(), decay * (wd * h).sin() / wd)
    } else {
        // Over-damped: both modes relative to the slow one, e^{r1 h}, with r1 = γ - s written
        // as -ω²/(γ + s) (no cancellation) and q = 1 - e^{-2sh} (no overflow for large h).
        let s = d.sqrt();
        let slow = (-omega2 / (gamma + s) * h).exp();
        let q = -(-2.0 * s * h).exp_m1();
        (slow * (1.0 - q / 2.0), slow * q / (2.0 * s))
    };
    let y = y0 * ec + (v + gamma * y0) * es;
    let v_new = v * ec - (omega2 * y0 + gamma * v) * es;
    (y + force / k, v_new)
}

impl Oscillator {
    /// The partial derivative of the Real `unknown` with respect to the Real `known` (a state or
    /// the input): `der(x) = v`, `der(v) = (F - c v - k x) / m`; the outputs `x` and `v` are
    /// the states, functions of no input at the same instant.
    fn partial(&self, unknown: u32, known: u32) -> Result<f64, String> {
        let by_itself = f64::from(u8::from(unknown == known));
        match (unknown, known) {
            (VR_X | VR_V, VR_X | VR_V | VR_F) => Ok(by_itself),
            (VR_DER_X, VR_X | VR_F) => Ok(0.0),
            (VR_DER_X, VR_V) => Ok(1.0),
            (VR_DER_V, VR_X) => Ok(-self.k / self.m),
            (VR_DER_V, VR_V) => Ok(-self.c / self.m),
            (VR_DER_V, VR_F) => Ok(1.0 / self.m),
            _ => Err(format!(
                "no partial derivative of vr {unknown} with respect to vr {known}"
            )),
        }
    }
}

impl DeclaredModel for Oscillator {
    fn changed(&mut self, _causality: Causality) {}

    fn save_dynamics(&self) -> Vec<u8> {
        let d = Dynamics {
            x: self.x,
            v: self.v,
            steps: self.steps,
        };
        postcard::to_stdvec(&d).expect("plain data serializes")
    }

    fn restore_dynamics(&mut self, bytes: &[u8], initialized: bool) -> Result<(), String> {
        let (d, rest): (Dynamics, _) = postcard::take_from_bytes(bytes)
            .map_err(|e| format!("Oscillator state does not decode: {e}"))?;
        if !rest.is_empty() {
            return Err(format!(
                "{} trailing bytes after the Oscillator state",
                rest.len()
            ));
        }
        self.x = d.x;
        self.v = d.v;
        self.steps = d.steps;
        self.initialized = initialized;
        Ok(())
    }
}

impl Behaviour for Oscillator {
    fn setup_experiment(&mut self, _tolerance: Option<f64>, _start_time: f64) {}

    fn exit_initialization(&mut self, _log: &mut dyn Log) -> Result<(), String> {
        if self.m.is_nan() || self.m <= 0.0 {
            return Err(format!("mass m = {} must be > 0", self.m));
        }
        if self.k.is_nan() || self.k <= 0.0 {
            return Err(format!("stiffness k = {} must be > 0", self.k));
        }
        self.x = self.x0;
        self.v = self.v0;
        self.steps = 0;
        self.initialized = true;
        Ok(())
    }

    fn do_step(&mut self, _t: f64, h: f64, _log: &mut dyn Log) -> Result<(), String> {
        let (x, v) = exact_step(self.m, self.c, self.k, self.force, self.x, self.v, h);
        self.x = x;
        self.v = v;
        self.steps = self.steps.saturating_add(1);
        Ok(())
    }

    fn get_continuous_states(&mut self, x: &mut [f64]) -> Result<(), String> {
        let (p, v) = self.current();
        x.copy_from_slice(&[p, v]);
        Ok(())
    }

    fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), String> {
        self.x = x[0];
        self.v = x[1];
        Ok(())
    }

    fn get_derivatives(&mut self, dx: &mut [f64]) -> Result<(), String> {
        if self.m.is_nan() || self.m <= 0.0 {
            return Err(format!("mass m = {} must be > 0", self.m));
        }
        let (x, v) = self.current();
        dx.copy_from_slice(&[v, (self.force - self.c * v - self.k * x) / self.m]);
        Ok(())
    }

    fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        sensitivity: &mut [f64],
    ) -> Result<(), String> {
        for (out, &unknown) in sensitivity.iter_mut().zip(unknowns) {
            *out = 0.0;
            for (&known, &s) in knowns.iter().zip(seed) {
                *out += self.partial(unknown, known)? * s;
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Integrate the ODE with a fine classical RK4 as an independent reference.
    fn rk4(m: f64, c: f64, k: f64, f: f64, mut x: f64, mut v: f64, t: f64) -> (f64, f64) {
        let n = 20_000;
        let h = t / n as f64;
        let acc = |x: f64, v: f64| (f - c * v - k * x) / m;
        for _ in 0..n {
            let (k1x, k1v) = (v, acc(x, v));
            let (k2x, k2v) = (v + 0.5 * h * k1v, acc(x + 0.5 * h * k1x, v + 0.5 * h * k1v));
            let (k3x, k3v) = (v + 0.5 * h * k2v, acc(x + 0.5 * h * k2x, v + 0.5 * h * k2v));
            let (k4x, k4v) = (v + h * k3v, acc(x + h * k3x, v + h * k3v));
            x += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
            v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        }
        (x, v)
    }

    #[test]
    fn exact_step_matches_rk4_in_every_damping_regime() {
        // Under-damped, critically damped (c = 2 sqrt(km) = 4), near-critical, over-damped.
        for c in [0.0, 0.5, 4.0, 4.0 + 1e-7, 4.0 - 1e-7, 9.0] {
            let (x, v) = exact_step(1.0, c, 4.0, 1.5, 1.0, -0.3, 2.0);
            let (xr, vr) = rk4(1.0, c, 4.0, 1.5, 1.0, -0.3, 2.0);
            assert!(
                (x - xr).abs() < 1e-10 && (v - vr).abs() < 1e-10,
                "c={c}: {x} {v} vs {xr} {vr}"
            );
        }
    }

    #[test]
    fn result_does_not_depend_on_the_step_size() {
        let one = exact_step(2.0, 1.0, 3.0, 0.7, 0.2, 0.1, 1.0);
        let mut s = (0.2, 0.1);
        for _ in 0..1000 {
            s = exact_step(2.0, 1.0, 3.0, 0.7, s.0, s.1, 1e-3);
        }
        assert!((one.0 - s.0).abs() < 1e-12 && (one.1 - s.1).abs() < 1e-12);
    }

    #[test]
    fn strongly_over_damped_long_step_stays_finite() {
        let (x, v) = exact_step(1.0, 1e4, 1.0, 2.0, 1.0, 0.0, 1e3);
        assert!(x.is_finite() && v.is_finite());
        // Slow mode: time constant c/k = 1e4 s, so after 1e3 s x - F/k decays by e^{-0.1}.
        assert!((x - (2.0 - (-0.1f64).exp())).abs() < 1e-6, "{x}");
    }

    #[test]
    fn state_round_trips_and_rejects_garbage() {
        let f = factory();
        let mut a = f.create();
        a.set_real(VR_X0, 0.25).unwrap();
        a.exit_initialization(&mut NoLog).unwrap();
        a.do_step(0.0, 0.5, &mut NoLog).unwrap();
        let bytes = a.save_state();
        let mut b = f.create();
        b.restore_state(&bytes).unwrap();
        assert_eq!(a.get_real(VR_X).unwrap(), b.get_real(VR_X).unwrap());
        assert_eq!(b.get_integer(VR_STEPS).unwrap(), 1);
        let mut longer = bytes.clone();
        longer.push(1);
        assert!(a.restore_state(&longer).is_err());
        assert!(a.restore_state(&bytes[..bytes.len() - 1]).is_err());
        a.restore_state(&bytes).unwrap();
    }

    struct NoLog;
    impl Log for NoLog {
        fn log(&mut self, _: Severity, _: &str, _: &str) {}
    }
}
