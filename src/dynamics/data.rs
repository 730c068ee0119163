//! The workspace the multibody algorithms fill (Pinocchio's `Data`), sized once for a
//! [`MultibodyModel`]; no algorithm allocates.

use nalgebra::{Matrix3, Vector3};

use super::model::MultibodyModel;
use super::spatial::{Force, Inertia, Motion};

/// Per-body quantities, all in base coordinates about the base CM (body 0 is the base).
#[derive(Clone, Copy, Debug)]
pub(crate) struct BodyData {
    pub rot: Matrix3<f64>,
    pub pos: Vector3<f64>,
    /// CM, and the inertia about it for a body with a full inertia tensor (isotropic ones
    /// need no rotation: RNEA reads them from the model).
    pub cm: Vector3<f64>,
    pub cm_inertia: Matrix3<f64>,
    /// The body's spatial inertia from `kinematics`, which `crba` turns into the composite
    /// inertia of the subtree, rotors on it included.
    pub comp: Inertia,
    pub vel: Motion,
    pub acc: Motion,
    pub force: Force,
}

impl Default for BodyData {
    fn default() -> Self {
        BodyData {
            rot: Matrix3::identity(),
            pos: Vector3::zeros(),
            cm: Vector3::zeros(),
            cm_inertia: Matrix3::zeros(),
            comp: Inertia::default(),
            vel: Motion::default(),
            acc: Motion::default(),
            force: Force::default(),
        }
    }
}

/// Per-joint results of the CRBA.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct JointColumn {
    /// Joint twist in base coordinates.
    pub s: Motion,
    /// Column of `H` coupling the joint to the base (its rotor's reaction included).
    pub f: Force,
    /// Diagonal entry of `H`.
    pub hkk: f64,
}

#[derive(Clone, Debug)]
pub(crate) struct MultibodyData {
    pub bodies: Vec<BodyData>,
    pub cols: Vec<JointColumn>,
    /// Dense `H`, row-major `dim × dim`, filled only by `dense_mass_matrix` (outputs and
    /// analysis); the right-hand side works on the compact `cols` and `block_h`.
    pub h: Vec<f64>,
    /// Bias `C(q, ν)`.
    pub c: Vec<f64>,
    /// Each arm's free block of `H` (lower triangle, row-major) and its Cholesky factor.
    pub block_h: Vec<f64>,
    pub block_l: Vec<f64>,
    /// Per free joint (in `free_joints` order): the inverse diagonal of its arm's factor.
    pub block_inv_diag: Vec<f64>,
    /// Per free joint (in `free_joints` order): its row of `L⁻¹ [H_ab | r_a]` (6 base columns
    /// and the right-hand side).
    pub arm_rows: Vec<[f64; 7]>,
    /// `dν/dt` of the last forward solve (zero for locked joints).
    pub nu_dot: Vec<f64>,
}

impl MultibodyData {
    pub fn new(model: &MultibodyModel) -> Self {
        let (n, dim) = (model.n, model.dim);
        let n_free = model.free_joints.len();
        MultibodyData {
            bodies: vec![BodyData::default(); n + 1],
            cols: vec![JointColumn::default(); n],
            h: vec![0.0; dim * dim],
            c: vec![0.0; dim],
            block_h: vec![0.0; model.block_len],
            block_l: vec![0.0; model.block_len],
            block_inv_diag: vec![0.0; n_free],
            arm_rows: vec![[0.0; 7]; n_free],
            nu_dot: vec![0.0; dim],
        }
    }
}
