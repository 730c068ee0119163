//! The number type the dynamics compute in: `f64` to simulate, a dual number with [`LANES`]
//! derivative parts ([`Lanes`]) to carry that many directional derivatives at once through the
//! very same code (forward-mode automatic differentiation: exact derivatives, no differencing).

use std::ops::{Add, AddAssign, Div, Mul, MulAssign, Sub, SubAssign};

use nalgebra::{RealField, SVector};
use num_dual::{Derivative, DualSVec64};

/// Directions one evaluation carries.
pub const LANES: usize = 8;

/// A dual number with [`LANES`] derivative parts.
pub type Lanes = DualSVec64<LANES>;

/// A real number of the dynamics: nalgebra's `RealField`, plus arithmetic with plain `f64`
/// constants (the gains, the motor constants and literals stay `f64`).
pub trait Real:
    RealField
    + Copy
    + From<f64>
    + Add<f64, Output = Self>
    + Sub<f64, Output = Self>
    + Mul<f64, Output = Self>
    + Div<f64, Output = Self>
    + AddAssign<f64>
    + SubAssign<f64>
    + MulAssign<f64>
{
    /// The value (a dual number's real part).
    fn value(self) -> f64;
    /// The same number bit for bit, every part (`==` on a dual number compares values only).
    fn same(self, other: Self) -> bool;
}

impl Real for f64 {
    #[inline]
    fn value(self) -> f64 {
        self
    }
    #[inline]
    fn same(self, other: f64) -> bool {
        self.to_bits() == other.to_bits()
    }
}

impl Real for Lanes {
    #[inline]
    fn value(self) -> f64 {
        self.re
    }
    #[inline]
    fn same(self, other: Lanes) -> bool {
        let parts = |d: &Lanes| d.eps.0.unwrap_or_else(SVector::zeros);
        let (a, b) = (parts(&self), parts(&other));
        self.re.to_bits() == other.re.to_bits()
            && a.iter()
                .zip(b.iter())
                .all(|(x, y)| x.to_bits() == y.to_bits())
    }
}

/// The value `re` with no derivative part.
#[inline]
pub fn constant(re: f64) -> Lanes {
    Lanes::new(re, Derivative::none())
}

/// Derivative part `l` of `d`.
#[inline]
pub fn lane(d: &Lanes, l: usize) -> f64 {
    d.eps.0.map_or(0.0, |v| v[l])
}

/// Adds `s` to derivative part `l` of `d`.
#[inline]
pub fn add_to_lane(d: &mut Lanes, l: usize, s: f64) {
    let mut v = d.eps.0.unwrap_or_else(SVector::zeros);
    v[l] += s;
    d.eps = Derivative::some(v);
}

/// `x` clamped to `[lo, hi]` (`f64::clamp` for any [`Real`]; NaN stays NaN).
#[inline]
pub(crate) fn clamp<T: Real>(x: T, lo: T, hi: T) -> T {
    if x < lo {
        lo
    } else if x > hi {
        hi
    } else {
        x
    }
}

/// Every element the same number bit for bit.
pub(crate) fn same_slices<T: Real>(a: &[T], b: &[T]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.same(*y))
}
