//! The workspace the multibody algorithms fill (Pinocchio's `Data`), sized once for a
//! [`MultibodyModel`]; no algorithm allocates.

use nalgebra::{Matrix3, Vector3};

use super::model::MultibodyModel;
use super::real::Real;
use super::spatial::{Force, Inertia, Motion};

/// Per-body quantities, all in base coordinates about the base CM (body 0 is the base).
#[derive(Clone, Copy, Debug)]
pub(crate) struct BodyData<T = f64> {
    pub rot: Matrix3<T>,
    pub pos: Vector3<T>,
    /// CM, and the inertia about it for a body with a full inertia tensor (isotropic ones
    /// need no rotation: RNEA reads them from the model).
    pub cm: Vector3<T>,
    pub cm_inertia: Matrix3<T>,
    /// The body's spatial inertia from `kinematics`, which `crba` turns into the composite
    /// inertia of the subtree, rotors on it included.
    pub comp: Inertia<T>,
    pub vel: Motion<T>,
    pub acc: Motion<T>,
    pub force: Force<T>,
}

impl<T: Real> Default for BodyData<T> {
    fn default() -> Self {
        BodyData {
            rot: Matrix3::identity(),
            pos: Vector3::zeros(),
            cm: Vector3::zeros(),
            cm_inertia: Matrix3::zeros(),
            comp: Inertia::zero(),
            vel: Motion::zero(),
            acc: Motion::zero(),
            force: Force::zero(),
        }
    }
}

/// Per-joint results of the CRBA.
#[derive(Clone, Copy, Debug)]
pub(crate) struct JointColumn<T = f64> {
    /// Joint twist in base coordinates.
    pub s: Motion<T>,
    /// Column of `H` coupling the joint to the base (its rotor's reaction included).
    pub f: Force<T>,
    /// Diagonal entry of `H`.
    pub hkk: T,
}

#[derive(Clone, Debug)]
pub(crate) struct MultibodyData<T = f64> {
    pub bodies: Vec<BodyData<T>>,
    pub cols: Vec<JointColumn<T>>,
    /// Dense `H`, row-major `dim × dim`, filled only by `dense_mass_matrix` (outputs and
    /// analysis); the right-hand side works on the compact `cols` and `block_h`.
    pub h: Vec<T>,
    /// Bias `C(q, ν)`.
    pub c: Vec<T>,
    /// Each arm's free block of `H` (lower triangle, row-major) and its Cholesky factor.
    pub block_h: Vec<T>,
    pub block_l: Vec<T>,
    /// Per free joint (in `free_joints` order): the inverse diagonal of its arm's factor.
    pub block_inv_diag: Vec<T>,
    /// Per free joint (in `free_joints` order): its row of `L⁻¹ [H_ab | r_a]` (6 base columns
    /// and the right-hand side).
    pub arm_rows: Vec<[T; 7]>,
    /// `dν/dt` of the last forward solve (zero for locked joints).
    pub nu_dot: Vec<T>,
}

impl<T: Real> MultibodyData<T> {
    pub fn new(model: &MultibodyModel<T>) -> Self {
        let (n, dim) = (model.n, model.dim);
        let n_free = model.free_joints.len();
        let zero = T::zero();
        let column = JointColumn {
            s: Motion::zero(),
            f: Force::zero(),
            hkk: zero,
        };
        MultibodyData {
            bodies: vec![BodyData::default(); n + 1],
            cols: vec![column; n],
            h: vec![zero; dim * dim],
            c: vec![zero; dim],
            block_h: vec![zero; model.block_len],
            block_l: vec![zero; model.block_len],
            block_inv_diag: vec![zero; n_free],
            arm_rows: vec![[zero; 7]; n_free],
            nu_dot: vec![zero; dim],
        }
    }
}
