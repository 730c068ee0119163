//! Spatial (6D) vectors and rigid-body inertias after Featherstone, all expressed in one
//! common frame (the base frame) about its origin (the base CM). Motion vectors are
//! `(angular velocity, velocity of the point at the origin)`, force vectors are
//! `(moment about the origin, force)`. Angular part first, as in RBDA.

use nalgebra::{Matrix3, Vector3};
use std::ops::{Add, AddAssign, Mul, Sub};

use super::real::Real;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Motion<T = f64> {
    pub ang: Vector3<T>,
    pub lin: Vector3<T>,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Force<T = f64> {
    pub ang: Vector3<T>,
    pub lin: Vector3<T>,
}

impl<T: Real> Motion<T> {
    #[inline]
    pub fn zero() -> Self {
        Motion {
            ang: Vector3::zeros(),
            lin: Vector3::zeros(),
        }
    }

    #[inline]
    pub fn new(ang: Vector3<T>, lin: Vector3<T>) -> Self {
        Motion { ang, lin }
    }

    /// Unit twist of a revolute joint with unit axis `axis` through the point `at`.
    #[inline]
    pub fn revolute(axis: Vector3<T>, at: Vector3<T>) -> Self {
        Motion {
            ang: axis,
            lin: at.cross(&axis),
        }
    }

    /// Motion cross product `self × m` (rate of change of `m` carried by a body moving with `self`).
    #[inline]
    pub fn cross(&self, m: &Motion<T>) -> Motion<T> {
        Motion {
            ang: self.ang.cross(&m.ang),
            lin: self.ang.cross(&m.lin) + self.lin.cross(&m.ang),
        }
    }

    /// Force cross product `self ×* f` (rate of change of the momentum `f` carried by a body
    /// moving with `self`).
    #[inline]
    pub fn cross_force(&self, f: &Force<T>) -> Force<T> {
        Force {
            ang: self.ang.cross(&f.ang) + self.lin.cross(&f.lin),
            lin: self.ang.cross(&f.lin),
        }
    }

    /// Power pairing `self · f`.
    #[inline]
    pub fn dot(&self, f: &Force<T>) -> T {
        self.ang.dot(&f.ang) + self.lin.dot(&f.lin)
    }

    /// Velocity of the point `p` of a body moving with this twist.
    #[inline]
    pub fn point_velocity(&self, p: &Vector3<T>) -> Vector3<T> {
        self.lin + self.ang.cross(p)
    }
}

impl<T: Real> Add for Motion<T> {
    type Output = Motion<T>;
    #[inline]
    fn add(self, o: Motion<T>) -> Motion<T> {
        Motion {
            ang: self.ang + o.ang,
            lin: self.lin + o.lin,
        }
    }
}

impl<T: Real> Mul<T> for Motion<T> {
    type Output = Motion<T>;
    #[inline]
    fn mul(self, s: T) -> Motion<T> {
        Motion {
            ang: self.ang * s,
            lin: self.lin * s,
        }
    }
}

impl<T: Real> Force<T> {
    #[inline]
    pub fn zero() -> Self {
        Force {
            ang: Vector3::zeros(),
            lin: Vector3::zeros(),
        }
    }
}

impl<T: Real> Add for Force<T> {
    type Output = Force<T>;
    #[inline]
    fn add(self, o: Force<T>) -> Force<T> {
        Force {
            ang: self.ang + o.ang,
            lin: self.lin + o.lin,
        }
    }
}

impl<T: Real> Sub for Force<T> {
    type Output = Force<T>;
    #[inline]
    fn sub(self, o: Force<T>) -> Force<T> {
        Force {
            ang: self.ang - o.ang,
            lin: self.lin - o.lin,
        }
    }
}

impl<T: Real> Mul<T> for Force<T> {
    type Output = Force<T>;
    #[inline]
    fn mul(self, s: T) -> Force<T> {
        Force {
            ang: self.ang * s,
            lin: self.lin * s,
        }
    }
}

impl<T: Real> AddAssign for Force<T> {
    #[inline]
    fn add_assign(&mut self, o: Force<T>) {
        self.ang += o.ang;
        self.lin += o.lin;
    }
}

/// Spatial inertia about the common origin: mass `m`, first moment `h = m c` (`c` the CM) and
/// rotational inertia `ibar` about the origin. The 6×6 matrix is `[[ibar, h×], [-h×, m E]]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inertia<T = f64> {
    pub m: T,
    pub h: Vector3<T>,
    pub ibar: Matrix3<T>,
}

impl<T: Real> Inertia<T> {
    #[inline]
    pub fn zero() -> Self {
        Inertia {
            m: T::zero(),
            h: Vector3::zeros(),
            ibar: Matrix3::zeros(),
        }
    }

    /// A body of mass `m` with CM at `c` and rotational inertia `ic` about its CM.
    #[inline]
    pub fn from_cm(m: T, c: Vector3<T>, ic: Matrix3<T>) -> Self {
        Inertia {
            m,
            h: c * m,
            ibar: ic + (Matrix3::identity() * c.norm_squared() - c * c.transpose()) * m,
        }
    }

    /// A body whose inertia about its CM is isotropic, `i_cm E3` (the links of RobotParams).
    #[inline]
    pub fn isotropic(m: T, c: Vector3<T>, i_cm: T) -> Self {
        let ibar =
            Matrix3::from_diagonal_element(i_cm + m * c.norm_squared()) - c * c.transpose() * m;
        Inertia { m, h: c * m, ibar }
    }

    /// Momentum `I v`.
    #[inline]
    pub fn apply(&self, v: &Motion<T>) -> Force<T> {
        Force {
            ang: self.ibar * v.ang + self.h.cross(&v.lin),
            lin: v.lin * self.m - self.h.cross(&v.ang),
        }
    }
}

impl<T: Real> AddAssign for Inertia<T> {
    #[inline]
    fn add_assign(&mut self, o: Inertia<T>) {
        self.m += o.m;
        self.h += o.h;
        self.ibar += o.ibar;
    }
}

/// Skew-symmetric matrix `[v]×` with `[v]× w = v × w`.
#[inline]
pub fn skew<T: Real>(v: &Vector3<T>) -> Matrix3<T> {
    let o = T::zero();
    Matrix3::new(o, -v.z, v.y, v.z, o, -v.x, -v.y, v.x, o)
}

/// Rotation by `angle` about the unit `axis` (Rodrigues), given `axis axisᵀ` and `[axis]×`.
#[inline]
pub fn axis_rotation<T: Real>(aat: &Matrix3<T>, ax: &Matrix3<T>, angle: T) -> Matrix3<T> {
    let (s, c) = angle.sin_cos();
    Matrix3::from_diagonal_element(c) + aat * (T::one() - c) + ax * s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inertia_matches_its_6x6_matrix_and_is_symmetric_in_power() {
        let ic = Matrix3::new(2.0, 0.1, 0.2, 0.1, 3.0, -0.3, 0.2, -0.3, 4.0);
        let inertia = Inertia::from_cm(1.5, Vector3::new(0.3, -0.2, 0.5), ic);
        let v = Motion::new(Vector3::new(0.1, 0.2, -0.3), Vector3::new(-1.0, 0.5, 2.0));
        let w = Motion::new(Vector3::new(-0.7, 0.4, 0.9), Vector3::new(0.3, -0.5, 0.1));
        // vᵀ I w = wᵀ I v for a symmetric 6×6 inertia
        assert!((v.dot(&inertia.apply(&w)) - w.dot(&inertia.apply(&v))).abs() < 1e-14);
        // kinetic energy of the body computed classically
        let c = Vector3::new(0.3, -0.2, 0.5);
        let vc = v.point_velocity(&c);
        let ke = 0.5 * 1.5 * vc.norm_squared() + 0.5 * v.ang.dot(&(ic * v.ang));
        assert!((0.5 * v.dot(&inertia.apply(&v)) - ke).abs() < 1e-14);
        let iso = Inertia::isotropic(1.5, c, 0.7);
        let full = Inertia::from_cm(1.5, c, Matrix3::from_diagonal_element(0.7));
        assert!((iso.ibar - full.ibar).norm() < 1e-15);
    }

    #[test]
    fn rodrigues_is_a_rotation_about_the_axis() {
        let a = Vector3::new(1.0, 2.0, -0.5).normalize();
        let r = axis_rotation(&(a * a.transpose()), &skew(&a), 0.8);
        let expect = nalgebra::Rotation3::from_axis_angle(&nalgebra::Unit::new_normalize(a), 0.8);
        assert!((r - expect.matrix()).norm() < 1e-15);
    }
}
