"""Inertia tensors and centre-of-mass offsets of a 3D robot, perturbed so that they stay physical:
the check of physicality, the perturbation and the FMU names of a tensor. Imports numpy and scipy only.

A tensor is perturbed through the body's principal second moments of mass (a, b, c >= 0 along its
principal axes, I1 = b + c, I2 = a + c, I3 = a + b): each is scaled by a positive factor, so the
principal moments stay non-negative and satisfy the triangle inequality whatever the factors;
the principal axes then turn by a small rotation. A CM offset is scaled in length and turned the
same way.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation

TENSOR_COMPONENTS = ("xx", "yy", "zz", "xy", "xz", "yz")
VECTOR_COMPONENTS = ("x", "y", "z")
# relative rounding the triangle inequality may miss by (a tensor rebuilt from its eigenvectors)
PHYSICAL_RTOL = 1e-12


def tensor_names(prefix: str) -> list[str]:
    """'base.I' -> ['base.I.xx', ..., 'base.I.yz'] (the FMUs' names of a tensor's components)."""
    return [f"{prefix}.{c}" for c in TENSOR_COMPONENTS]


def tensor(values) -> np.ndarray:
    """The 3 x 3 symmetric matrix of (xx, yy, zz, xy, xz, yz)."""
    xx, yy, zz, xy, xz, yz = (float(v) for v in values)
    return np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])


def components(matrix: np.ndarray) -> list[float]:
    """(xx, yy, zz, xy, xz, yz) of a symmetric 3 x 3 matrix (its symmetric part)."""
    m = 0.5 * (matrix + matrix.T)
    return [float(m[0, 0]), float(m[1, 1]), float(m[2, 2]), float(m[0, 1]), float(m[0, 2]), float(m[1, 2])]


def is_physical_inertia(matrix: np.ndarray, rtol: float = PHYSICAL_RTOL) -> bool:
    """Whether a 3 x 3 matrix is the inertia tensor of a rigid body: finite, symmetric, principal
    moments >= 0 and each at most the sum of the other two (to rtol of the trace)."""
    m = np.asarray(matrix, dtype=float)
    if m.shape != (3, 3) or not np.isfinite(m).all():
        return False
    scale = max(float(np.trace(m)), np.finfo(float).tiny)
    if np.abs(m - m.T).max() > rtol * scale:
        return False
    moments = np.linalg.eigvalsh(0.5 * (m + m.T))
    slack = rtol * scale
    return bool(moments.min() >= -slack and moments.max() <= moments.sum() - moments.max() + slack)


def rotation(rotation_vector) -> np.ndarray:
    """The rotation matrix of a rotation vector (axis times angle, rad)."""
    return Rotation.from_rotvec(np.asarray(rotation_vector, dtype=float)).as_matrix()


def perturbed_inertia(matrix: np.ndarray, factors, rotation_vector) -> np.ndarray:
    """The tensor with its principal second moments of mass scaled by factors (3, > 0) and its
    principal axes turned by rotation_vector: physical if the nominal is."""
    moments, axes = np.linalg.eigh(0.5 * (matrix + matrix.T))
    second = 0.5 * moments.sum() - moments  # a, b, c: I_k = (sum of the others' second moments)
    second = np.maximum(second, 0.0) * np.asarray(factors, dtype=float)
    new_moments = second.sum() - second
    frame = rotation(rotation_vector) @ axes
    return frame @ np.diag(new_moments) @ frame.T


def perturbed_offset(vector, factor: float, rotation_vector) -> np.ndarray:
    """A CM offset scaled in length by factor and turned by rotation_vector."""
    return float(factor) * (rotation(rotation_vector) @ np.asarray(vector, dtype=float))
