//! The multibody algorithms over a [`MultibodyModel`] and its [`MultibodyData`] (Featherstone,
//! RBDA): forward kinematics, the composite-rigid-body algorithm (`crba`) for the generalized
//! inertia matrix `H`, the recursive Newton–Euler algorithm (`rnea_bias`) for the bias force
//! `C`, the forward solve by arms (`forward_dynamics`), free-floating inverse dynamics and the
//! momentum quantities. Everything is expressed in the base frame about the base CM, which at
//! each instant is treated as the inertial frame it momentarily coincides with; the base
//! velocity is the base twist in base coordinates, so the base acceleration of the solve is
//! the time derivative of those coordinates.
//!
//! Generalized velocity `ν = [ω_base (3), v_base (3), dq (n)]` (base body frame).

// Index loops over parallel per-joint arrays read closer to the equations than zipped iterators.
#![allow(clippy::needless_range_loop)]

use nalgebra::{Matrix3, Vector3};

use super::data::MultibodyData;
use super::model::{CmInertia, MultibodyModel};
use super::real::Real;
use super::solve::{InertiaSolver, cholesky_in_place, inertia_lower, inertia_matrix, ldl6, solve6};
use super::spatial::{Force, Inertia, Motion, axis_rotation};

/// `frame · R_axis(angle)` for a coordinate axis, given `(sin, cos)` of the angle: the two
/// other columns rotate into each other.
#[inline]
fn turn_about_coordinate_axis<T: Real>(
    frame: &Matrix3<T>,
    axis: usize,
    (sn, cs): (T, T),
) -> Matrix3<T> {
    let (x, y, z) = (frame.column(0), frame.column(1), frame.column(2));
    match axis {
        0 => Matrix3::from_columns(&[x.into_owned(), y * cs + z * sn, z * cs - y * sn]),
        1 => Matrix3::from_columns(&[x * cs - z * sn, y.into_owned(), z * cs + x * sn]),
        _ => Matrix3::from_columns(&[x * cs + y * sn, y * cs - x * sn, z.into_owned()]),
    }
}

/// Poses of all bodies, joint twists and body inertias (into `comp`, which [`crba`]
/// accumulates), all in base coordinates.
#[inline(always)]
pub(crate) fn kinematics<T: Real>(model: &MultibodyModel<T>, data: &mut MultibodyData<T>, q: &[T]) {
    let q = &q[..model.n];
    let (bodies, cols) = (&mut data.bodies[..model.n + 1], &mut data.cols[..model.n]);
    for (k, ((joint, &qk), col)) in model.joints.iter().zip(q).zip(cols).enumerate() {
        let parent = &bodies[joint.parent];
        let pos = parent.pos + parent.rot * joint.offset;
        let frame = match &joint.origin_rotation {
            Some(r) => parent.rot * r,
            None => parent.rot,
        };
        let (rot, axis) = match joint.coordinate_axis {
            Some(i) => (
                turn_about_coordinate_axis(&frame, i, qk.sin_cos()),
                frame.column(i).into_owned(),
            ),
            None => (
                frame * axis_rotation(&joint.axis_outer, &joint.axis_skew, qk),
                frame * joint.axis,
            ),
        };
        let cm = pos + rot * joint.cm;
        col.s = Motion::revolute(axis, pos);
        let body = &mut bodies[k + 1];
        body.rot = rot;
        body.pos = pos;
        body.cm = cm;
        let mass = T::from(joint.mass);
        body.comp = match joint.inertia {
            CmInertia::Isotropic(i) => Inertia::isotropic(mass, cm, i),
            CmInertia::Full(ic) => {
                body.cm_inertia = rot * ic * rot.transpose();
                Inertia::from_cm(mass, cm, body.cm_inertia)
            }
        };
    }
}

/// CRBA: the compact `H` (base block in the base body's composite inertia, the base columns
/// and diagonal in `cols`, the arm blocks in `block_h`); needs [`kinematics`] just before (it
/// accumulates the body inertias in place). [`dense_mass_matrix`] expands it into the dense `h`.
#[inline(always)]
pub(crate) fn crba<T: Real>(model: &MultibodyModel<T>, data: &mut MultibodyData<T>) {
    data.bodies[0].comp = model.base;
    // Children have higher indices than their parents: one backward sweep accumulates.
    for k in (0..model.n).rev() {
        let joint = &model.joints[k];
        let mut subtree = data.bodies[k + 1].comp;
        if joint.rotor_j != 0.0 {
            // rotor k sits on the parent: axial J, transverse J/2, i.e. (J/2) (E + a aᵀ)
            let a = data.cols[k].s.ang;
            subtree.ibar +=
                (Matrix3::identity() + a * a.transpose()) * T::from(0.5 * joint.rotor_j);
        }
        data.bodies[joint.parent].comp += subtree;
    }
    for k in 0..model.n {
        let joint = &model.joints[k];
        let s = data.cols[k].s;
        let mut f = data.bodies[k + 1].comp.apply(&s);
        let hkk = s.dot(&f) + joint.gear2_j;
        // rotor k (on the parent) couples q_k to every DOF supporting the parent
        f.ang += s.ang * T::from(joint.gear_j);
        data.cols[k].f = f;
        data.cols[k].hkk = hkk;
        if let Some((r, row)) = joint.free {
            data.block_h[row + r] = hkk;
            let mut j = joint.parent;
            while j != 0 {
                let ancestor = &model.joints[j - 1];
                if let Some((c, _)) = ancestor.free {
                    data.block_h[row + c] = data.cols[j - 1].s.dot(&f);
                }
                j = ancestor.parent;
            }
        }
    }
}

/// The dense `H` from the compact one of [`crba`] (every entry that can be non-zero is
/// written; entries between different arms stay zero).
pub(crate) fn dense_mass_matrix<T: Real>(model: &MultibodyModel<T>, data: &mut MultibodyData<T>) {
    let dim = model.dim;
    let hbb = inertia_matrix(&data.bodies[0].comp);
    for r in 0..6 {
        for c in 0..6 {
            data.h[r * dim + c] = hbb[(r, c)];
        }
    }
    for k in 0..model.n {
        let f = data.cols[k].f;
        let col = [f.ang.x, f.ang.y, f.ang.z, f.lin.x, f.lin.y, f.lin.z];
        for (r, v) in col.iter().enumerate() {
            data.h[r * dim + 6 + k] = *v;
            data.h[(6 + k) * dim + r] = *v;
        }
        data.h[(6 + k) * dim + 6 + k] = data.cols[k].hkk;
        let mut j = model.joints[k].parent;
        while j != 0 {
            let hkj = data.cols[j - 1].s.dot(&f);
            data.h[(6 + k) * dim + 5 + j] = hkj;
            data.h[(5 + j) * dim + 6 + k] = hkj;
            j = model.joints[j - 1].parent;
        }
    }
}

/// RNEA with `dν/dt = 0`: fills `c` and the body twists `vel` (needs [`kinematics`]).
#[inline(always)]
pub(crate) fn rnea_bias<T: Real>(
    model: &MultibodyModel<T>,
    data: &mut MultibodyData<T>,
    v0: &Motion<T>,
    dq: &[T],
) {
    let dq = &dq[..model.n];
    let base = &mut data.bodies[0];
    base.vel = *v0;
    base.acc = Motion::zero();
    // the base frame sits at the base CM: I v = (I_c ω, m v), so v ×* I v = (ω × I_c ω, m ω × v)
    let (w, v) = (v0.ang, v0.lin);
    base.force = Force {
        ang: w.cross(&(model.base.ibar * w)),
        lin: w.cross(&v) * model.base.m,
    };
    for (k, (joint, &rate)) in model.joints.iter().zip(dq).enumerate() {
        let s = data.cols[k].s;
        let parent = &data.bodies[joint.parent];
        let (vp, ap) = (parent.vel, parent.acc);
        let vj = s * rate;
        let v = vp + vj;
        let a = ap + v.cross(&vj);
        let body = &mut data.bodies[k + 1];
        body.vel = v;
        body.acc = a;
        // I a + v ×* (I v) as Newton–Euler about the CM (fewest cross products): with the CM's
        // velocity v_c = v + ω × c, the force m (a + α × c + ω × v_c) acts at c, plus the
        // moment I_c α + ω × (I_c ω) (zero gyroscopic part for an isotropic I_c)
        let (w, c) = (v.ang, body.cm);
        let v_c = v.lin + w.cross(&c);
        let force = (a.lin + a.ang.cross(&c) + w.cross(&v_c)) * T::from(joint.mass);
        let moment = match joint.inertia {
            CmInertia::Isotropic(i) => a.ang * i,
            CmInertia::Full(_) => {
                let ic = &body.cm_inertia;
                ic * a.ang + w.cross(&(ic * w))
            }
        };
        body.force = Force {
            ang: c.cross(&force) + moment,
            lin: force,
        };
        // the rotor (massless, so only its angular part matters) spins on the parent
        data.c[6 + k] = if joint.rotor_j != 0.0 {
            // w = ω_p + a σ, α = α_p + (ω_p × a) σ; with I_r = (J/2) (E + a aᵀ) and |a| = 1,
            // I_r α + w × (I_r w) = (J/2) (α + a (a·α) + (a·w) (ω_p × a)), and its axial
            // part, the generalized force on q_k, is N J a·α_p.
            let axis = s.ang;
            let spin = rate * joint.gear;
            let turn = vp.ang.cross(&axis);
            let alpha = ap.ang + turn * spin;
            let moment = (alpha + axis * axis.dot(&alpha) + turn * (axis.dot(&vp.ang) + spin))
                * T::from(0.5 * joint.rotor_j);
            // its bearing load on the parent
            data.bodies[joint.parent].force.ang += moment;
            axis.dot(&ap.ang) * joint.gear_j
        } else {
            T::zero()
        };
    }
    for k in (0..model.n).rev() {
        let f = data.bodies[k + 1].force;
        data.c[6 + k] += data.cols[k].s.dot(&f);
        data.bodies[model.joints[k].parent].force += f;
    }
    let f0 = data.bodies[0].force;
    data.c[..3].copy_from_slice(f0.ang.as_slice());
    data.c[3..6].copy_from_slice(f0.lin.as_slice());
}

/// Forward dynamics `H ν̇ + C = [0; tau]` over the free DOF (locked joints: `q̈ = 0`).
/// Needs [`crba`] and [`rnea_bias`]; fills `nu_dot`. `H` has no entries between arms, so with
/// each arm's free block `A`, coupling `H_ab` and `r_a = tau_a - C_a`, the base solves
/// `(H_bb - Σ H_ba A⁻¹ H_ab) a_b = -C_b - Σ H_ba A⁻¹ r_a` (a 6×6 Schur complement) and then
/// `q̈_a = A⁻¹ (r_a - H_ab a_b)`: linear in the number of arms.
#[inline(always)]
pub(crate) fn forward_dynamics<T: Real>(
    model: &MultibodyModel<T>,
    data: &mut MultibodyData<T>,
    tau: &[T],
) -> Result<(), String> {
    let tau = &tau[..model.n];
    let mut schur = inertia_lower(&data.bodies[0].comp);
    let mut rb = [T::zero(); 6];
    for (r, v) in rb.iter_mut().enumerate() {
        *v = -data.c[r];
    }
    // With A = L Lᵀ and [W | w] = L⁻¹ [H_ab | r_a]: H_ba A⁻¹ H_ab = Wᵀ W (lower triangle
    // only) and H_ba A⁻¹ r_a = Wᵀ w.
    for &(start, m, offset) in &model.arm_free {
        let joints = &model.free_joints[start..start + m];
        let l = &mut data.block_l[offset..offset + m * m];
        l.copy_from_slice(&data.block_h[offset..offset + m * m]);
        let inv_diag = &mut data.block_inv_diag[start..start + m];
        cholesky_in_place(l, m, inv_diag)?;
        let rows = &mut data.arm_rows[start..start + m];
        for (r, &k) in joints.iter().enumerate() {
            let f = data.cols[k].f;
            let mut row = [
                f.ang.x,
                f.ang.y,
                f.ang.z,
                f.lin.x,
                f.lin.y,
                f.lin.z,
                tau[k] - data.c[6 + k],
            ];
            let (done, rest) = rows.split_at_mut(r);
            // row r of L left of its diagonal
            let l_row = &l[r * m..r * m + r];
            for (&factor, prev) in l_row.iter().zip(done.iter()) {
                for (v, p) in row.iter_mut().zip(prev) {
                    *v -= factor * *p;
                }
            }
            let inv = inv_diag[r];
            row.iter_mut().for_each(|v| *v *= inv);
            rest[0] = row;
            // the whole square (fixed trip counts vectorize; only the lower half is read)
            for a in 0..6 {
                for b in 0..6 {
                    schur[a][b] -= row[a] * row[b];
                }
                rb[a] -= row[a] * row[6];
            }
        }
    }
    let inv_d = ldl6(&mut schur)?;
    solve6(&schur, &inv_d, &mut rb);
    data.nu_dot.fill(T::zero());
    data.nu_dot[..6].copy_from_slice(&rb);
    // q̈_a = L⁻ᵀ (w - W a_b)
    for &(start, m, offset) in &model.arm_free {
        let joints = &model.free_joints[start..start + m];
        let l = &data.block_l[offset..offset + m * m];
        let rows = &data.arm_rows[start..start + m];
        let inv_diag = &data.block_inv_diag[start..start + m];
        for r in (0..m).rev() {
            let row = &rows[r];
            let mut t = row[6] - (0..6).map(|c| row[c] * rb[c]).fold(T::zero(), |a, b| a + b);
            for p in r + 1..m {
                t -= l[p * m + r] * data.nu_dot[6 + joints[p]];
            }
            data.nu_dot[6 + joints[r]] = t * inv_diag[r];
        }
    }
    Ok(())
}

/// Free-floating inverse dynamics: the joint torques `tau` for joint accelerations `qdd` with
/// the base floating, `H [a_b; qdd] + C = [0; tau]` (`a_b` unknown), for the free joints
/// (locked ones: `qdd = 0`, `tau` = 0 here). `with_bias = false` leaves `C` out: the map is
/// then linear in `qdd` (the servo's feedback part). Needs [`crba`], and [`rnea_bias`] when
/// `with_bias` (it reads the unfactored blocks, so it may run before or after
/// [`forward_dynamics`]).
#[inline(always)]
pub(crate) fn inverse_free_floating<T: Real>(
    model: &MultibodyModel<T>,
    data: &MultibodyData<T>,
    qdd: &[T],
    with_bias: bool,
    tau: &mut [T],
) -> Result<(), String> {
    let hbb = InertiaSolver::new(&data.bodies[0].comp)?;
    let mut a_base = [T::zero(); 6];
    if with_bias {
        for (a, c) in a_base.iter_mut().zip(&data.c) {
            *a = -*c;
        }
    }
    for &k in &model.free_joints {
        let f = &data.cols[k].f;
        let col = [f.ang.x, f.ang.y, f.ang.z, f.lin.x, f.lin.y, f.lin.z];
        for (a, v) in a_base.iter_mut().zip(col) {
            *a -= v * qdd[k];
        }
    }
    hbb.solve(&mut a_base);
    tau[..model.n].fill(T::zero());
    for &(start, m, offset) in &model.arm_free {
        let joints = &model.free_joints[start..start + m];
        let block = &data.block_h[offset..offset + m * m];
        for (r, &k) in joints.iter().enumerate() {
            let f = &data.cols[k].f;
            let a_ang = Vector3::new(a_base[0], a_base[1], a_base[2]);
            let a_lin = Vector3::new(a_base[3], a_base[4], a_base[5]);
            let mut sum = f.ang.dot(&a_ang) + f.lin.dot(&a_lin);
            if with_bias {
                sum += data.c[6 + k];
            }
            // the symmetric block from its lower triangle
            for (c, &j) in joints.iter().enumerate() {
                let hkj = if c <= r {
                    block[r * m + c]
                } else {
                    block[c * m + r]
                };
                sum += hkj * qdd[j];
            }
            tau[k] = sum;
        }
    }
    Ok(())
}

/// Base twist giving zero total momentum for joint rates `dq`: `H_bb v0 = -H_bq dq`, solved
/// through the base's composite inertia (needs [`crba`]).
pub(crate) fn zero_momentum_base_twist<T: Real>(
    model: &MultibodyModel<T>,
    data: &MultibodyData<T>,
    dq: &[T],
) -> Result<[T; 6], String> {
    let hbb = InertiaSolver::new(&data.bodies[0].comp)?;
    let mut v0 = [T::zero(); 6];
    for (k, col) in data.cols.iter().enumerate().take(model.n) {
        let f = &col.f;
        for (v, h) in v0
            .iter_mut()
            .zip([f.ang.x, f.ang.y, f.ang.z, f.lin.x, f.lin.y, f.lin.z])
        {
            *v -= h * dq[k];
        }
    }
    hbb.solve(&mut v0);
    Ok(v0)
}

/// The derivatives of the zero-momentum base twist `ν_b = −H_bb⁻¹ H_bq dq` in each joint
/// angle at fixed rates `dq`, into `out[j] = ∂ν_b/∂q_j`; `twist` is `ν_b` itself (from
/// [`zero_momentum_base_twist`]). Needs [`crba`]; overwrites the body twists and forces.
///
/// Turning joint `j` carries its subtree (links and the rotors on them) with the joint twist
/// `S_j`, so with the rates held the total momentum changes by
/// `∂h/∂q_j = S_j ×* h_j − I_j (S_j × v_λ(j))` (`h_j`, `I_j` the subtree's momentum and composite
/// inertia, `v_λ(j)` the twist of the joint's parent body), and `H_bb ∂ν_b/∂q_j = −∂h/∂q_j`
/// keeps it zero. Exact (no differencing): the planner's Jacobian.
pub(crate) fn zero_momentum_twist_derivatives<T: Real>(
    model: &MultibodyModel<T>,
    data: &mut MultibodyData<T>,
    dq: &[T],
    twist: &[T; 6],
    out: &mut [[T; 6]],
) -> Result<(), String> {
    let n = model.n;
    let hbb = InertiaSolver::new(&data.bodies[0].comp)?;
    data.bodies[0].vel = Motion::new(
        Vector3::new(twist[0], twist[1], twist[2]),
        Vector3::new(twist[3], twist[4], twist[5]),
    );
    for k in 0..n {
        let parent = model.joints[k].parent;
        data.bodies[k + 1].vel = data.bodies[parent].vel + data.cols[k].s * dq[k];
        // `Σ f_i dq_i` over the subtree of k, accumulated below
        data.bodies[k + 1].force = data.cols[k].f * dq[k];
    }
    for k in (0..n).rev() {
        let parent = model.joints[k].parent;
        if parent != 0 {
            let below = data.bodies[k + 1].force;
            data.bodies[parent].force += below;
        }
    }
    for (k, column) in out.iter_mut().enumerate().take(n) {
        let joint = &model.joints[k];
        let s = data.cols[k].s;
        let v_parent = data.bodies[joint.parent].vel;
        let comp = &data.bodies[k + 1].comp;
        // the subtree's momentum: its bodies at the parent's twist, plus every joint rate in
        // it (f_i includes rotor i's spin, which sits on the parent of k for i = k: not ours)
        let own_spin = Force {
            ang: s.ang * (dq[k] * joint.gear_j),
            lin: Vector3::zeros(),
        };
        let momentum = comp.apply(&v_parent) + data.bodies[k + 1].force - own_spin;
        let dh = s.cross_force(&momentum) - comp.apply(&s.cross(&v_parent));
        let mut d = [
            -dh.ang.x, -dh.ang.y, -dh.ang.z, -dh.lin.x, -dh.lin.y, -dh.lin.z,
        ];
        hbb.solve(&mut d);
        *column = d;
    }
    Ok(())
}

/// The joint torques of a reference motion `(q, dq, ddq)` of the free-floating robot at zero
/// momentum (the base twist from [`zero_momentum_base_twist`], the base acceleration free):
/// what the servo feeds forward. Runs [`kinematics`], [`crba`] and [`rnea_bias`] on `data`.
pub(crate) fn zero_momentum_inverse_dynamics<T: Real>(
    model: &MultibodyModel<T>,
    data: &mut MultibodyData<T>,
    (q, dq, ddq): (&[T], &[T], &[T]),
    tau: &mut [T],
) -> Result<(), String> {
    kinematics(model, data, q);
    crba(model, data);
    let v0 = zero_momentum_base_twist(model, data, dq)?;
    let base = Motion::new(
        Vector3::new(v0[0], v0[1], v0[2]),
        Vector3::new(v0[3], v0[4], v0[5]),
    );
    rnea_bias(model, data, &base, dq);
    inverse_free_floating(model, data, ddq, true, tau)
}

/// `Σ a_i b_i`.
fn dot<T: Real>(a: &[T], b: &[T]) -> T {
    a.iter().zip(b).fold(T::zero(), |sum, (x, y)| sum + *x * *y)
}

/// `(H ν)_r` for `ν = [nu_base; dq]` (needs the dense `H`).
fn h_row_times<T: Real>(
    model: &MultibodyModel<T>,
    data: &MultibodyData<T>,
    r: usize,
    nu_base: &[T],
    dq: &[T],
) -> T {
    let row = &data.h[r * model.dim..(r + 1) * model.dim];
    let base = dot(&row[..6], nu_base);
    base + dot(&row[6..], dq)
}

/// Total spatial momentum `H_b ν` about the base CM in base coordinates, rotors included
/// (needs the dense `H`).
pub(crate) fn momentum<T: Real>(
    model: &MultibodyModel<T>,
    data: &MultibodyData<T>,
    nu_base: &[T],
    dq: &[T],
) -> Force<T> {
    let m = |r| h_row_times(model, data, r, nu_base, dq);
    Force {
        ang: Vector3::new(m(0), m(1), m(2)),
        lin: Vector3::new(m(3), m(4), m(5)),
    }
}

/// `νᵀ H ν`, twice the kinetic energy (needs the dense `H`).
pub(crate) fn quadratic_form<T: Real>(
    model: &MultibodyModel<T>,
    data: &MultibodyData<T>,
    nu_base: &[T],
    dq: &[T],
) -> T {
    let base = (0..6).fold(T::zero(), |sum, r| {
        sum + nu_base[r] * h_row_times(model, data, r, nu_base, dq)
    });
    (0..model.n).fold(base, |sum, k| {
        sum + dq[k] * h_row_times(model, data, 6 + k, nu_base, dq)
    })
}

/// First moment `Σ m c` of all bodies about the base CM (base coordinates; needs
/// [`kinematics`]).
pub(crate) fn first_moment<T: Real>(
    model: &MultibodyModel<T>,
    data: &MultibodyData<T>,
) -> Vector3<T> {
    let links = model.joints.iter().zip(&data.bodies[1..]);
    links.fold(Vector3::zeros(), |sum, (joint, body)| {
        sum + body.cm * T::from(joint.mass)
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::spatial::skew;

    /// The coordinate-axis shortcut of [`kinematics`] is the general axis–angle rotation
    /// (Rodrigues) about `e_x`, `e_y` and `e_z`, in a turned parent frame.
    #[test]
    fn coordinate_axis_turns_are_the_general_rotation() {
        let tilt = Vector3::new(0.3, -0.5, 0.8).normalize();
        let frame = axis_rotation(&(tilt * tilt.transpose()), &skew(&tilt), 0.9);
        for i in 0..3 {
            let e = Vector3::ith(i, 1.0);
            for q in [-2.1, -0.4, 0.3, 1.7, 3.0] {
                let general = frame * axis_rotation(&(e * e.transpose()), &skew(&e), q);
                let shortcut = turn_about_coordinate_axis(&frame, i, q.sin_cos());
                let error = (general - shortcut).abs().max();
                assert!(error < 1e-15, "axis {i}, q {q}: {error:e}");
            }
        }
    }
}
