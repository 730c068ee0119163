//! Exact partial derivatives of the robot FMU (`fmi2GetDirectionalDerivative`,
//! `fmi3GetDirectionalDerivative`): the seed goes into the derivative parts of dual numbers,
//! the simulator evaluates its right-hand side and outputs in them
//! ([`Simulator::rhs_tangent`], [`Simulator::outputs_tangent`]), and the sensitivities are
//! read from the derivative parts. Model Exchange adds the quaternion's norm-restoring term
//! and reads the outputs at the normalized quaternion, as its values do. Imports the dynamics,
//! the FMI description and the sibling `exchange` and `variables`.

use num_dual::Dual64;

use super::exchange::{StateMap, restore_quaternion_norm};
use super::variables::{Reading, Role, Tables};
use crate::dynamics::{Input, Inputs, Outputs, SimError, Simulator, State, normalize_quaternion};
use crate::fmi::{Interface, ModelDescription, VarType};

/// A known of a directional derivative, by Real value reference.
#[derive(Clone, Copy)]
enum Known {
    /// Element of the simulator's state.
    State(usize),
    Input(Input, usize),
}

/// An unknown of a directional derivative, by Real value reference.
#[derive(Clone, Copy)]
enum Unknown {
    /// The rate of this element of the simulator's state.
    Derivative(usize),
    Output(Reading),
}

/// What each Real value reference is to the derivatives.
#[derive(Default)]
pub(super) struct Roles {
    known: Vec<Option<Known>>,
    unknown: Vec<Option<Unknown>>,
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
            known: vec![None; len],
            unknown: vec![None; len],
        };
        let vr = |name: &str| {
            let v = description.variables.iter().find(|v| v.name == name);
            v.expect("a declared variable").vr as usize
        };
        for (name, role) in &tables.roles {
            match *role {
                Role::Input(input, k) => roles.known[vr(name)] = Some(Known::Input(input, k)),
                Role::Output(reading) => roles.unknown[vr(name)] = Some(Unknown::Output(reading)),
            }
        }
        for (k, (state, derivative)) in description.continuous_states().into_iter().enumerate() {
            let element = states.element(k);
            let (state, derivative) = (
                &description.variables[state],
                &description.variables[derivative],
            );
            roles.known[state.vr as usize] = Some(Known::State(element));
            // a state that is also an output keeps its role as an output
            roles.unknown[derivative.vr as usize] = Some(Unknown::Derivative(element));
        }
        roles
    }
}

/// The dual-number workspace of the derivatives, sized once.
pub(super) struct Partials {
    x: Vec<Dual64>,
    dx: Vec<Dual64>,
    inputs: Inputs<Dual64>,
    /// The derivative parts of the outputs.
    outputs: Outputs,
}

impl Partials {
    pub fn new(sim: &Simulator, n_tips: usize) -> Self {
        let n = sim.n_joints();
        let len = sim.state_len();
        Partials {
            x: vec![Dual64::from(0.0); len],
            dx: vec![Dual64::from(0.0); len],
            inputs: Inputs::zeros(n),
            outputs: Outputs::zeros(n, n_tips),
        }
    }

    /// `sensitivity = Σ_j ∂unknowns/∂knowns[j] seed[j]` at `state` with `inputs` (value
    /// references the layer has checked: unknowns are outputs or derivatives, knowns inputs
    /// or, in Model Exchange, states).
    /// `word` words the simulator's refusals.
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
        let missing =
            |vr: u32| format!("value reference {vr} has no role in the robot's derivatives");
        let known = |vr: u32| {
            roles
                .known
                .get(vr as usize)
                .copied()
                .flatten()
                .ok_or_else(|| missing(vr))
        };
        let unknown = |vr: u32| {
            roles
                .unknown
                .get(vr as usize)
                .copied()
                .flatten()
                .ok_or_else(|| missing(vr))
        };
        for (d, &v) in self.x.iter_mut().zip(&state.x) {
            *d = Dual64::from(v);
        }
        for input in Input::ALL {
            let values = inputs.signal(input);
            for (d, &v) in self.inputs.signal_mut(input).iter_mut().zip(values) {
                *d = Dual64::from(v);
            }
        }
        self.inputs.age = inputs.age;
        for (&vr, &s) in knowns.iter().zip(seed) {
            match known(vr)? {
                Known::State(i) => self.x[i].eps += s,
                Known::Input(input, k) => self.inputs.signal_mut(input)[k].eps += s,
            }
        }
        let mut derivatives = false;
        let mut outputs = false;
        for &vr in unknowns {
            match unknown(vr)? {
                Unknown::Derivative(_) => derivatives = true,
                Unknown::Output(_) => outputs = true,
            }
        }
        let model_exchange = interface == Interface::ModelExchange;
        if derivatives {
            sim.rhs_tangent(&self.x, &self.inputs, &mut self.dx)
                .map_err(&word)?;
            if model_exchange {
                restore_quaternion_norm(&self.x, &mut self.dx);
            }
        }
        if outputs {
            if model_exchange {
                normalize_quaternion(&mut self.x);
            }
            let tangent = sim
                .outputs_tangent(&self.x, state.theta_branch, &self.inputs)
                .map_err(&word)?;
            tangent.map_into(|d| d.eps, &mut self.outputs);
        }
        for (&vr, out) in unknowns.iter().zip(sensitivity) {
            *out = match unknown(vr)? {
                Unknown::Derivative(i) => self.dx[i].eps,
                Unknown::Output(reading) => reading.read(&self.outputs),
            };
        }
        Ok(())
    }
}
