//! Model Exchange: the continuous states as a view of the simulator's state (the module
//! documentation of `space_robot` gives the layout), the derivatives with the quaternion's
//! norm-restoring term, and the state with a unit quaternion for the outputs. Imports only
//! the dynamics.

use crate::dynamics::{
    Inputs, Real, SimError, Simulator, State, StateLayout, normalize_quaternion,
};

/// Model Exchange: the gain `k` (1/s) of the norm-restoring term of the quaternion's rate.
pub const QUATERNION_GAIN: f64 = 1.0;

/// Model Exchange: the largest `| |q| − 1 |` `fmi*SetContinuousStates` accepts.
pub const QUATERNION_TOLERANCE: f64 = 1e-2;

/// Which elements of the simulator's state are continuous states: the base part, the angle
/// and rate of every free joint, every current (a locked joint's angle and rate are none).
pub(super) struct StateMap {
    /// Continuous state `k` is `State::x[elements[k]]`.
    elements: Vec<usize>,
}

impl StateMap {
    pub fn new(layout: StateLayout, locks: &[bool]) -> Self {
        let free: Vec<usize> = (0..locks.len()).filter(|&k| !locks[k]).collect();
        let elements = (0..layout.q())
            .chain(free.iter().map(|k| layout.q() + k))
            .chain(free.iter().map(|k| layout.dq() + k))
            .chain((0..locks.len()).map(|k| layout.current() + k))
            .collect();
        StateMap { elements }
    }

    /// The continuous state that is element `i` of the simulator's state, if any.
    pub fn state_of(&self, i: usize) -> Option<usize> {
        self.elements.iter().position(|&e| e == i)
    }

    /// The element of the simulator's state that is continuous state `k`.
    pub fn element(&self, k: usize) -> usize {
        self.elements[k]
    }
}

/// Adds the norm-restoring term `k (1 − |q|²) q` to the quaternion's rate in `dx` (the full
/// right-hand side at `x`).
pub(super) fn restore_quaternion_norm<T: Real>(x: &[T], dx: &mut [T]) {
    let q = &x[StateLayout::QUAT..StateLayout::QUAT + 4];
    let square = q.iter().fold(T::zero(), |sum, v| sum + *v * *v);
    let restore = (T::one() - square) * QUATERNION_GAIN;
    let rate = &mut dx[StateLayout::QUAT..StateLayout::QUAT + 4];
    for (d, v) in rate.iter_mut().zip(q) {
        *d += restore * *v;
    }
}

/// The Model Exchange view of a running simulator; in Co-Simulation it gives the `der(...)`
/// variables at the communication point.
pub(super) struct Exchange {
    map: StateMap,
    /// Where the quaternion starts in the continuous states.
    quat: usize,
    /// The right-hand side in full coordinates, and the derivatives computed from it.
    dx_full: Vec<f64>,
    dx: Vec<f64>,
    /// `dx` belongs to the current state and inputs.
    pub dx_fresh: bool,
    /// The state with a unit quaternion, for the outputs.
    normalized: State,
}

fn norm4(q: &[f64]) -> f64 {
    q.iter().map(|v| v * v).sum::<f64>().sqrt()
}

impl Exchange {
    pub fn new(sim: &Simulator, state: &State, locks: &[bool]) -> Self {
        let map = StateMap::new(sim.state_offsets(), locks);
        Exchange {
            quat: map
                .state_of(StateLayout::QUAT)
                .expect("the base is in every state vector"),
            dx: vec![0.0; map.elements.len()],
            map,
            dx_full: vec![0.0; state.x.len()],
            dx_fresh: false,
            normalized: state.clone(),
        }
    }

    pub fn get_states(&self, state: &State, x: &mut [f64]) {
        for (xi, &j) in x.iter_mut().zip(&self.map.elements) {
            *xi = state.x[j];
        }
    }

    /// Sets `state` from the continuous states `x`, refusing a quaternion off the unit sphere
    /// by more than [`QUATERNION_TOLERANCE`].
    pub fn set_states(&mut self, state: &mut State, x: &[f64]) -> Result<(), String> {
        let quat = self.quat;
        let norm = norm4(&x[quat..quat + 4]);
        let off_unit = (norm - 1.0).abs();
        if off_unit.is_nan() || off_unit > QUATERNION_TOLERANCE {
            return Err(format!(
                "the base attitude quaternion (states {}..{}: base.attitude.w, x, y, z) has norm {norm}, more than {QUATERNION_TOLERANCE} from 1: refused (a quaternion is not renormalized silently)",
                quat,
                quat + 3
            ));
        }
        for (&xi, &j) in x.iter().zip(&self.map.elements) {
            state.x[j] = xi;
        }
        self.dx_fresh = false;
        Ok(())
    }

    /// The derivatives of the continuous states: the simulator's right-hand side (the servo's
    /// references of `inputs.age`, no extrapolation in Model Exchange) with
    /// `k (1 − |q|²) q` added to the quaternion's rate.
    pub fn derivatives(
        &mut self,
        sim: &mut Simulator,
        state: &State,
        inputs: &Inputs,
        dx: &mut [f64],
    ) -> Result<(), SimError> {
        if !self.dx_fresh {
            sim.rhs(0.0, &state.x, inputs, &mut self.dx_full)?;
            restore_quaternion_norm(&state.x, &mut self.dx_full);
            for (d, &j) in self.dx.iter_mut().zip(&self.map.elements) {
                *d = self.dx_full[j];
            }
            self.dx_fresh = true;
        }
        dx.copy_from_slice(&self.dx);
        Ok(())
    }

    /// `state` with its quaternion normalized (what the outputs are computed from).
    pub fn normalized(&mut self, state: &State) -> &State {
        let normalized = &mut self.normalized;
        normalized.x.copy_from_slice(&state.x);
        normalized.theta_branch = state.theta_branch;
        normalize_quaternion(&mut normalized.x);
        normalized
    }
}
