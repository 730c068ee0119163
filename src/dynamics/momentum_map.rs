//! The zero-momentum map of a robot: with no external force and zero total momentum, the
//! base twist is a linear function of the joint rates, `ν_b = −H_bb⁻¹ H_bq(q) dq`. The base
//! rotation along a joint path therefore depends on the path's geometry alone (what the
//! planner integrates).

use super::algorithms::{
    crba, kinematics, zero_momentum_base_twist, zero_momentum_inverse_dynamics,
    zero_momentum_twist_derivatives,
};
use super::data::MultibodyData;
use super::model::MultibodyModel;
use crate::robot::{JointNames, Robot};

pub struct MomentumMap {
    model: MultibodyModel,
    data: MultibodyData,
}

impl MomentumMap {
    /// The map of `robot` (checked with `Robot::validate`; locks are ignored: every joint
    /// moves).
    pub fn new(robot: &Robot) -> Result<Self, String> {
        robot.validate(&JointNames(robot))?;
        let mut free = robot.clone();
        for joint in free.arms.iter_mut().flat_map(|a| a.joints.iter_mut()) {
            joint.lock = false;
        }
        let model = MultibodyModel::new(&free);
        let data = MultibodyData::new(&model);
        Ok(MomentumMap { model, data })
    }

    /// The base twist `(ω, v)` in the base frame for joint angles `q` and rates `dq` (arm
    /// order, then joint order) at zero total momentum. Does not allocate.
    pub fn base_twist(&mut self, q: &[f64], dq: &[f64]) -> Result<[f64; 6], String> {
        let mut out = [[0.0; 6]];
        self.base_twists(q, &[dq], &mut out)?;
        Ok(out[0])
    }

    /// [`MomentumMap::base_twist`] for several rate vectors at the same angles (the map is
    /// linear in the rates: one kinematics pass serves them all).
    pub fn base_twists(
        &mut self,
        q: &[f64],
        rates: &[&[f64]],
        out: &mut [[f64; 6]],
    ) -> Result<(), String> {
        let n = self.model.n;
        if q.len() != n || rates.iter().any(|dq| dq.len() != n) || out.len() != rates.len() {
            return Err(format!("momentum map: {n} joint angles and rates expected"));
        }
        kinematics(&self.model, &mut self.data, q);
        crba(&self.model, &mut self.data);
        for (twist, dq) in out.iter_mut().zip(rates) {
            *twist = zero_momentum_base_twist(&self.model, &self.data, dq)?;
        }
        Ok(())
    }

    /// The base twist of [`MomentumMap::base_twist`] and its derivative in each joint angle at
    /// fixed rates, `d[j] = ∂ν_b/∂q_j` (exact, see the algorithm). Does not allocate.
    pub fn base_twist_derivatives(
        &mut self,
        q: &[f64],
        dq: &[f64],
        d: &mut [[f64; 6]],
    ) -> Result<[f64; 6], String> {
        let n = self.model.n;
        if q.len() != n || dq.len() != n || d.len() != n {
            return Err(format!("momentum map: {n} joint angles and rates expected"));
        }
        kinematics(&self.model, &mut self.data, q);
        crba(&self.model, &mut self.data);
        let twist = zero_momentum_base_twist(&self.model, &self.data, dq)?;
        zero_momentum_twist_derivatives(&self.model, &mut self.data, dq, &twist, d)?;
        Ok(twist)
    }

    /// The joint torques of the reference motion `(q, dq, ddq)` at zero momentum (what the
    /// servo feeds forward), into `tau`. Does not allocate.
    pub fn inverse_dynamics(
        &mut self,
        q: &[f64],
        dq: &[f64],
        ddq: &[f64],
        tau: &mut [f64],
    ) -> Result<(), String> {
        let n = self.model.n;
        if [q.len(), dq.len(), ddq.len(), tau.len()] != [n; 4] {
            return Err(format!(
                "momentum map: {n} joint angles, rates and accelerations expected"
            ));
        }
        zero_momentum_inverse_dynamics(&self.model, &mut self.data, (q, dq, ddq), tau)
    }
}
