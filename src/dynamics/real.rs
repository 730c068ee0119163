//! The number type the dynamics compute in: `f64` to simulate, a dual number
//! ([`num_dual::Dual64`]) to carry one directional derivative through the very same code
//! (forward-mode automatic differentiation: exact derivatives, no differencing).

use std::ops::{Add, AddAssign, Div, Mul, MulAssign, Sub, SubAssign};

use nalgebra::RealField;
use num_dual::Dual64;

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

impl Real for Dual64 {
    #[inline]
    fn value(self) -> f64 {
        self.re
    }
    #[inline]
    fn same(self, other: Dual64) -> bool {
        self.re.to_bits() == other.re.to_bits() && self.eps.to_bits() == other.eps.to_bits()
    }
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
