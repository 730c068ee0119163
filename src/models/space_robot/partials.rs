//! Exact partial derivatives of the robot FMU (`fmi2GetDirectionalDerivative`,
//! `fmi3GetDirectionalDerivative`): seeds go into the derivative parts of dual numbers, the
//! simulator evaluates its right-hand side and outputs in them ([`Simulator::rhs_tangent`],
//! [`Simulator::outputs_tangent`]), and the sensitivities are read from the derivative parts.
//! Model Exchange adds the quaternion's norm-restoring term and reads the outputs at the
//! normalized quaternion, as its values do.
//!
//! Importers ask for a Jacobian one column per call at one point. The first call at a point
//! is one evaluation with its seed; from a second call at the same point (the same state,
//! inputs and branch, bit for bit) on, the calls are products with the Jacobian there, whose
//! columns are computed as they are asked for, [`LANES`] per evaluation, the rows of the
//! derivatives and of the outputs each only if asked for. Imports the dynamics, the FMI
//! description and the sibling `exchange` and `variables`.

use super::exchange::{StateMap, restore_quaternion_norm};
use super::variables::{Reading, Role, Tables};
use crate::dynamics::{
    Input, Inputs, LANES, Lanes, Outputs, SimError, Simulator, State, add_to_lane, constant, lane,
    normalize_quaternion,
};
use crate::fmi::{Interface, ModelDescription, VarType};

/// A known of a directional derivative.
#[derive(Clone, Copy)]
enum Known {
    /// Element of the simulator's state.
    State(usize),
    Input(Input, usize),
}

/// An unknown of a directional derivative.
#[derive(Clone, Copy)]
enum Unknown {
    /// The rate of this element of the simulator's state.
    Derivative(usize),
    Output(Reading),
}

/// Every known and unknown of the robot, and where each Real value reference is among them.
#[derive(Default)]
pub(super) struct Roles {
    knowns: Vec<Known>,
    unknowns: Vec<Unknown>,
    known_of: Vec<Option<usize>>,
    unknown_of: Vec<Option<usize>>,
}

impl Roles {
    /// From the robot FMU's description (value references, states and derivatives) and its
    /// tables (what each input and output is).
    pub fn new(description: &ModelDescription, tables: &Tables, states: &StateMap) -> Self {
        let reals = description
            .variables
            .iter()
            .filter(|v| v.ty == VarType::Real);
        let len = reals.map(|v| v.vr as usize + 1).max().unwrap_or(0);
        let mut roles = Roles {
            known_of: vec![None; len],
            unknown_of: vec![None; len],
            ..Roles::default()
        };
        let vr = |name: &str| {
            let v = description.variables.iter().find(|v| v.name == name);
            v.expect("a declared variable").vr as usize
        };
        for (name, role) in &tables.roles {
            match *role {
                Role::Input(input, k) => roles.add_known(vr(name), Known::Input(input, k)),
                Role::Output(reading) => roles.add_unknown(vr(name), Unknown::Output(reading)),
            }
        }
        for (k, (state, derivative)) in description.continuous_states().into_iter().enumerate() {
            let element = states.element(k);
            let vrs = (
                description.variables[state].vr,
                description.variables[derivative].vr,
            );
            roles.add_known(vrs.0 as usize, Known::State(element));
            roles.add_unknown(vrs.1 as usize, Unknown::Derivative(element));
        }
        roles
    }

    fn add_known(&mut self, vr: usize, known: Known) {
        self.known_of[vr] = Some(self.knowns.len());
        self.knowns.push(known);
    }

    fn add_unknown(&mut self, vr: usize, unknown: Unknown) {
        self.unknown_of[vr] = Some(self.unknowns.len());
        self.unknowns.push(unknown);
    }

    fn index(table: &[Option<usize>], vr: u32) -> Result<usize, String> {
        table
            .get(vr as usize)
            .copied()
            .flatten()
            .ok_or_else(|| format!("value reference {vr} has no role in the robot's derivatives"))
    }
}

/// The point derivatives were last asked at.
struct Point {
    x: Vec<f64>,
    inputs: Inputs,
    theta_branch: f64,
    interface: Interface,
    /// Per block of [`LANES`] columns: whether `jacobian` holds its rows of the derivatives
    /// and of the outputs at this point.
    filled: Vec<(bool, bool)>,
}

/// The dual-number workspace of the derivatives and the Jacobian at the last point, sized
/// once.
pub(super) struct Partials {
    x: Vec<Lanes>,
    dx: Vec<Lanes>,
    /// The right-hand side the outputs need where it is not the derivatives'.
    scratch: Vec<Lanes>,
    inputs: Inputs<Lanes>,
    /// Per lane, the derivative parts of the outputs.
    outputs: Vec<Outputs>,
    point: Point,
    /// Row-major, unknowns × knowns in the order of [`Roles`].
    jacobian: Vec<f64>,
}

impl Partials {
    pub fn new(sim: &Simulator, n_tips: usize, roles: &Roles) -> Self {
        let (n, len) = (sim.n_joints(), sim.state_len());
        Partials {
            x: vec![constant(0.0); len],
            dx: vec![constant(0.0); len],
            scratch: vec![constant(0.0); len],
            inputs: Inputs::zeros(n),
            outputs: vec![Outputs::zeros(n, n_tips); LANES],
            point: Point {
                x: vec![f64::NAN; len],
                inputs: Inputs::zeros(n),
                theta_branch: f64::NAN,
                interface: Interface::CoSimulation,
                filled: vec![(false, false); roles.knowns.len().div_ceil(LANES)],
            },
            jacobian: vec![0.0; roles.unknowns.len() * roles.knowns.len()],
        }
    }

    /// `sensitivity = Σ_j ∂unknowns/∂knowns[j] seed[j]` at `state` with `inputs` (value
    /// references the layer has checked: unknowns are outputs or derivatives, knowns inputs
    /// or, in Model Exchange, states). `word` words the simulator's refusals.
    #[allow(clippy::too_many_arguments)]
    pub fn directional(
        &mut self,
        roles: &Roles,
        (sim, state, inputs): (&mut Simulator, &State, &Inputs),
        interface: Interface,
        (unknowns, knowns): (&[u32], &[u32]),
        seed: &[f64],
        sensitivity: &mut [f64],
        word: impl Fn(SimError) -> String,
    ) -> Result<(), String> {
        let n_knowns = roles.knowns.len();
        let mut needs = (false, false);
        for &u in unknowns {
            match roles.unknowns[Roles::index(&roles.unknown_of, u)?] {
                Unknown::Derivative(_) => needs.0 = true,
                Unknown::Output(_) => needs.1 = true,
            }
        }
        if self.at_point(state, inputs, interface) {
            for &k in knowns {
                let block = Roles::index(&roles.known_of, k)? / LANES;
                let (has_derivatives, has_outputs) = self.point.filled[block];
                let missing = (needs.0 && !has_derivatives, needs.1 && !has_outputs);
                if missing.0 || missing.1 {
                    self.fill_block(
                        roles,
                        block,
                        (sim, state, inputs),
                        interface,
                        missing,
                        &word,
                    )?;
                }
            }
            for (&u, out) in unknowns.iter().zip(sensitivity.iter_mut()) {
                let row = Roles::index(&roles.unknown_of, u)? * n_knowns;
                *out = 0.0;
                for (&k, &s) in knowns.iter().zip(seed) {
                    *out += self.jacobian[row + Roles::index(&roles.known_of, k)?] * s;
                }
            }
            return Ok(());
        }
        self.remember(state, inputs, interface);
        self.load(state, inputs);
        for (&k, &s) in knowns.iter().zip(seed) {
            self.seed(roles.knowns[Roles::index(&roles.known_of, k)?], 0, s);
        }
        self.evaluate(sim, state.theta_branch, interface, needs, &word)?;
        for (&u, out) in unknowns.iter().zip(sensitivity.iter_mut()) {
            *out = self.read(roles.unknowns[Roles::index(&roles.unknown_of, u)?], 0);
        }
        Ok(())
    }

    /// Whether the derivatives were last asked at this point, bit for bit.
    fn at_point(&self, state: &State, inputs: &Inputs, interface: Interface) -> bool {
        let same = |a: &[f64], b: &[f64]| a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits());
        let p = &self.point;
        p.interface == interface
            && p.theta_branch.to_bits() == state.theta_branch.to_bits()
            && p.inputs.age.to_bits() == inputs.age.to_bits()
            && same(&p.x, &state.x)
            && Input::ALL
                .iter()
                .all(|&i| same(p.inputs.signal(i), inputs.signal(i)))
    }

    fn remember(&mut self, state: &State, inputs: &Inputs, interface: Interface) {
        let p = &mut self.point;
        p.x.copy_from_slice(&state.x);
        p.inputs.copy_from(inputs);
        p.theta_branch = state.theta_branch;
        p.interface = interface;
        p.filled.fill((false, false));
    }

    /// The point into the dual numbers, no direction yet.
    fn load(&mut self, state: &State, inputs: &Inputs) {
        for (d, &v) in self.x.iter_mut().zip(&state.x) {
            *d = constant(v);
        }
        for input in Input::ALL {
            let values = inputs.signal(input);
            for (d, &v) in self.inputs.signal_mut(input).iter_mut().zip(values) {
                *d = constant(v);
            }
        }
        self.inputs.age = inputs.age;
    }

    fn seed(&mut self, known: Known, l: usize, s: f64) {
        match known {
            Known::State(i) => add_to_lane(&mut self.x[i], l, s),
            Known::Input(input, k) => add_to_lane(&mut self.inputs.signal_mut(input)[k], l, s),
        }
    }

    /// The right-hand side (`needs.0`) and the outputs (`needs.1`) in the loaded directions.
    /// In Co-Simulation both are at the same state, and the outputs' evaluation gives the
    /// right-hand side too; Model Exchange reads the outputs at the normalized quaternion.
    fn evaluate(
        &mut self,
        sim: &mut Simulator,
        theta_branch: f64,
        interface: Interface,
        (derivatives, outputs): (bool, bool),
        word: &impl Fn(SimError) -> String,
    ) -> Result<(), String> {
        let model_exchange = interface == Interface::ModelExchange;
        if derivatives && (model_exchange || !outputs) {
            sim.rhs_tangent(&self.x, &self.inputs, &mut self.dx)
                .map_err(word)?;
            if model_exchange {
                restore_quaternion_norm(&self.x, &mut self.dx);
            }
        }
        if outputs {
            if model_exchange {
                normalize_quaternion(&mut self.x);
            }
            // Model Exchange: the outputs' right-hand side (at the normalized quaternion) is
            // not the derivatives'; it goes to the scratch the next load overwrites anyway
            let dx = if model_exchange {
                &mut self.scratch
            } else {
                &mut self.dx
            };
            let tangent = sim
                .outputs_tangent(&self.x, theta_branch, &self.inputs, dx)
                .map_err(word)?;
            for (l, out) in self.outputs.iter_mut().enumerate() {
                tangent.map_into(|d| lane(&d, l), out);
            }
        }
        Ok(())
    }

    fn read(&self, unknown: Unknown, l: usize) -> f64 {
        match unknown {
            Unknown::Derivative(i) => lane(&self.dx[i], l),
            Unknown::Output(reading) => reading.read(&self.outputs[l]),
        }
    }

    /// Block `block` of [`LANES`] columns at the remembered point, in one evaluation: its rows
    /// of the derivatives and of the outputs as `rows` asks.
    fn fill_block(
        &mut self,
        roles: &Roles,
        block: usize,
        (sim, state, inputs): (&mut Simulator, &State, &Inputs),
        interface: Interface,
        rows: (bool, bool),
        word: &impl Fn(SimError) -> String,
    ) -> Result<(), String> {
        let n_knowns = roles.knowns.len();
        let columns = block * LANES..((block + 1) * LANES).min(n_knowns);
        self.load(state, inputs);
        for (l, j) in columns.clone().enumerate() {
            self.seed(roles.knowns[j], l, 1.0);
        }
        self.evaluate(sim, state.theta_branch, interface, rows, word)?;
        for (i, &unknown) in roles.unknowns.iter().enumerate() {
            let asked = match unknown {
                Unknown::Derivative(_) => rows.0,
                Unknown::Output(_) => rows.1,
            };
            if asked {
                for (l, j) in columns.clone().enumerate() {
                    self.jacobian[i * n_knowns + j] = self.read(unknown, l);
                }
            }
        }
        let filled = &mut self.point.filled[block];
        filled.0 |= rows.0;
        filled.1 |= rows.1;
        Ok(())
    }
}
