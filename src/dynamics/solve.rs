//! The small dense solves of the dynamics: a spatial inertia through its 3×3 structure, an
//! unrolled 6×6 `L D Lᵀ`, and an in-place Cholesky factor for the arm blocks.

// Index loops read closer to the factorization formulas than iterators.
#![allow(clippy::needless_range_loop)]

use nalgebra::{Matrix3, Matrix6, Vector3};

use super::real::Real;
use super::spatial::{Inertia, skew};

/// Solves with a spatial inertia `[[ibar, h×], [-h×, m E]]` (`m > 0`) through its 3×3
/// structure: `I [x; y] = [a; b]` gives `y = (b + h × x) / m` and `Ic x = a - h × b / m`
/// with `Ic = ibar - (|h|² E - h hᵀ) / m` the rotational inertia about the CM (one 3×3
/// Cholesky factor instead of a 6×6 one).
pub(crate) struct InertiaSolver<T = f64> {
    h: Vector3<T>,
    inv_m: T,
    /// Lower Cholesky factor of `Ic` (strictly lower part) and its inverse diagonal.
    l10: T,
    l20: T,
    l21: T,
    inv_diag: [T; 3],
}

/// A positive finite pivot (a pivot <= 0 or non-finite leaves a NaN, infinite or zero inverse).
#[inline]
fn positive<T: Real>(v: &T) -> bool {
    let v = v.value();
    v.is_finite() && v > 0.0
}

impl<T: Real> InertiaSolver<T> {
    pub fn new(i: &Inertia<T>) -> Result<Self, String> {
        let inv_m = T::one() / i.m;
        let h = i.h;
        let ic =
            i.ibar - (Matrix3::from_diagonal_element(h.norm_squared()) - h * h.transpose()) * inv_m;
        let d0 = ic[(0, 0)].sqrt();
        let (l10, l20) = (ic[(1, 0)] / d0, ic[(2, 0)] / d0);
        let d1 = (ic[(1, 1)] - l10 * l10).sqrt();
        let l21 = (ic[(2, 1)] - l20 * l10) / d1;
        let d2 = (ic[(2, 2)] - l20 * l20 - l21 * l21).sqrt();
        let one = T::one();
        let inv_diag = [one / d0, one / d1, one / d2];
        if positive(&inv_m) && inv_diag.iter().all(positive) {
            Ok(InertiaSolver {
                h,
                inv_m,
                l10,
                l20,
                l21,
                inv_diag,
            })
        } else {
            Err("articulated base inertia is not positive definite".to_string())
        }
    }

    /// `b ← I⁻¹ b` for `b = [angular; linear]`.
    pub fn solve(&self, b: &mut [T; 6]) {
        let lin = Vector3::new(b[3], b[4], b[5]);
        let r = Vector3::new(b[0], b[1], b[2]) - self.h.cross(&lin) * self.inv_m;
        let [i0, i1, i2] = self.inv_diag;
        // L z = r, then Lᵀ x = z
        let z0 = r.x * i0;
        let z1 = (r.y - self.l10 * z0) * i1;
        let z2 = (r.z - self.l20 * z0 - self.l21 * z1) * i2;
        let x2 = z2 * i2;
        let x1 = (z1 - self.l21 * x2) * i1;
        let x0 = (z0 - self.l10 * x1 - self.l20 * x2) * i0;
        let x = Vector3::new(x0, x1, x2);
        let y = (lin + self.h.cross(&x)) * self.inv_m;
        *b = [x.x, x.y, x.z, y.x, y.y, y.z];
    }
}

/// Lower triangle of the 6×6 matrix of a spatial inertia (what [`ldl6`] reads).
pub(crate) fn inertia_lower<T: Real>(i: &Inertia<T>) -> [[T; 6]; 6] {
    let (h, ib) = (&i.h, &i.ibar);
    let o = T::zero();
    // [[ibar, h×], [-h×, m E]]
    [
        [ib[(0, 0)], o, o, o, o, o],
        [ib[(1, 0)], ib[(1, 1)], o, o, o, o],
        [ib[(2, 0)], ib[(2, 1)], ib[(2, 2)], o, o, o],
        [o, h.z, -h.y, i.m, o, o],
        [-h.z, o, h.x, o, i.m, o],
        [h.y, -h.x, o, o, o, i.m],
    ]
}

/// The 6×6 matrix of a spatial inertia, `[[ibar, h×], [-h×, m E]]`.
pub(crate) fn inertia_matrix<T: Real>(i: &Inertia<T>) -> Matrix6<T> {
    let hx = skew(&i.h);
    let mut out = Matrix6::zeros();
    out.fixed_view_mut::<3, 3>(0, 0).copy_from(&i.ibar);
    out.fixed_view_mut::<3, 3>(0, 3).copy_from(&hx);
    out.fixed_view_mut::<3, 3>(3, 0).copy_from(&(-hx));
    out.fixed_view_mut::<3, 3>(3, 3)
        .copy_from(&Matrix3::from_diagonal_element(i.m));
    out
}

/// `L D Lᵀ` factor of a symmetric positive definite 6×6 matrix in place (the strictly lower
/// triangle receives the unit lower `L`; only the lower triangle is read); returns `D⁻¹` for
/// [`solve6`]. No square roots: the serial chain from column to column is one division. One
/// call per column with the column as a const parameter, so every loop has a fixed trip count
/// and unrolls into straight-line code.
pub(crate) fn ldl6<T: Real>(a: &mut [[T; 6]; 6]) -> Result<[T; 6], String> {
    let mut d = [T::zero(); 6];
    let mut inv_d = [T::zero(); 6];
    ldl6_column::<T, 0>(a, &mut d, &mut inv_d);
    ldl6_column::<T, 1>(a, &mut d, &mut inv_d);
    ldl6_column::<T, 2>(a, &mut d, &mut inv_d);
    ldl6_column::<T, 3>(a, &mut d, &mut inv_d);
    ldl6_column::<T, 4>(a, &mut d, &mut inv_d);
    ldl6_column::<T, 5>(a, &mut d, &mut inv_d);
    // Checked once here: a pivot <= 0 or non-finite leaves a negative, NaN (which
    // propagates), infinite or zero inverse.
    if inv_d.iter().all(positive) {
        Ok(inv_d)
    } else {
        Err("articulated base inertia is not positive definite".to_string())
    }
}

#[inline(always)]
fn ldl6_column<T: Real, const J: usize>(a: &mut [[T; 6]; 6], d: &mut [T; 6], inv_d: &mut [T; 6]) {
    // v_k = L_Jk d_k
    let mut v = [T::zero(); 6];
    let mut dj = a[J][J];
    for k in 0..J {
        v[k] = a[J][k] * d[k];
        dj -= a[J][k] * v[k];
    }
    d[J] = dj;
    let inv = T::one() / dj;
    inv_d[J] = inv;
    for i in J + 1..6 {
        let mut s = a[i][J];
        for k in 0..J {
            s -= a[i][k] * v[k];
        }
        a[i][J] = s * inv;
    }
}

/// Solves `L D Lᵀ x = b` in place with the factor and `D⁻¹` of [`ldl6`].
pub(crate) fn solve6<T: Real>(l: &[[T; 6]; 6], inv_d: &[T; 6], b: &mut [T; 6]) {
    solve6_forward::<T, 0>(l, b);
    solve6_forward::<T, 1>(l, b);
    solve6_forward::<T, 2>(l, b);
    solve6_forward::<T, 3>(l, b);
    solve6_forward::<T, 4>(l, b);
    solve6_forward::<T, 5>(l, b);
    for (x, inv) in b.iter_mut().zip(inv_d) {
        *x *= *inv;
    }
    solve6_backward::<T, 5>(l, b);
    solve6_backward::<T, 4>(l, b);
    solve6_backward::<T, 3>(l, b);
    solve6_backward::<T, 2>(l, b);
    solve6_backward::<T, 1>(l, b);
    solve6_backward::<T, 0>(l, b);
}

/// Row `I` of `L y = b` (unit `L`).
#[inline(always)]
fn solve6_forward<T: Real, const I: usize>(l: &[[T; 6]; 6], b: &mut [T; 6]) {
    let mut s = b[I];
    for k in 0..I {
        s -= l[I][k] * b[k];
    }
    b[I] = s;
}

/// Row `I` of `Lᵀ x = z` (unit `L`).
#[inline(always)]
fn solve6_backward<T: Real, const I: usize>(l: &[[T; 6]; 6], b: &mut [T; 6]) {
    let mut s = b[I];
    for k in I + 1..6 {
        s -= l[k][I] * b[k];
    }
    b[I] = s;
}

/// Lower Cholesky factor in place (row-major, the lower triangle is read and written), with
/// its inverse diagonal.
pub(crate) fn cholesky_in_place<T: Real>(
    a: &mut [T],
    m: usize,
    inv_diag: &mut [T],
) -> Result<(), String> {
    for j in 0..m {
        let mut d = a[j * m + j];
        for k in 0..j {
            d -= a[j * m + k] * a[j * m + k];
        }
        let d = d.sqrt();
        a[j * m + j] = d;
        let inv = T::one() / d;
        inv_diag[j] = inv;
        for i in j + 1..m {
            let mut s = a[i * m + j];
            for k in 0..j {
                s -= a[i * m + k] * a[j * m + k];
            }
            a[i * m + j] = s * inv;
        }
    }
    // checked once, as in `ldl6`: a bad pivot leaves a NaN, infinite or zero inverse
    if inv_diag[..m].iter().all(positive) {
        Ok(())
    } else {
        Err("generalized inertia matrix is not positive definite".to_string())
    }
}
