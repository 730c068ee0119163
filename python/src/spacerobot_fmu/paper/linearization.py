"""The demo's linearization row: the paper robot in servo drive linearized with
spacerobot_fmu.linearize (the FMU's exact directional derivatives) at rest and mid-motion (the
paper case co-simulated to T/2), its joint poles against the servo's designed closed loop, and
a pole plot. Imports the library (linearize, CoSimulation, plotting) and this package's scenario.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .. import plotting
from ..cosim import CoSimulation
from ..fmu_file import start_value, variables
from ..linearize import Linearization, linearize, operating_point, provides_directional_derivatives
from .plots import DPI
from .scenario import ARMS, JOINTS, T_MOTION, fmu_paths

PLOT_FILE = "servo_poles.png"


@dataclass(frozen=True)
class ServoDesign:
    """The servo's gains and the motors' R/L (the paper's are all alike): what its closed loop
    should be."""

    kp: float
    kd: float
    kc: float
    r_over_l: float

    def pd_roots(self) -> np.ndarray:
        """The position loop alone, q̈ = kp e + kd ė: s² + kd s + kp = 0."""
        return np.sort_complex(np.roots([1.0, self.kd, self.kp]))

    def current_root(self) -> float:
        """The current loop alone, di/dt = (R/L + kc)(i_d - i)."""
        return -(self.r_over_l + self.kc)

    def closed_loop_roots(self) -> np.ndarray:
        """Both loops per joint at rest without friction (src/dynamics/servo.rs): the
        feedback current's own rate is not fed forward, so with a = R/L + kc and
        ε = N K (i - i_d) the joint error obeys s³ + a s² + a kd s + a kp = 0, for any inertia
        (it drops out: the feedback is computed torque through the free-floating inertia)."""
        a = -self.current_root()
        return np.sort(np.roots([1.0, a, a * self.kd, a * self.kp]).real)


@dataclass
class PoleCase:
    """One linearization: its name, time, the joint subsystem's and all eigenvalues."""

    name: str
    lin: Linearization
    joint_poles: np.ndarray
    poles: np.ndarray


@dataclass
class ServoPoles:
    """The design and the linearizations; none if the robot FMU declares no directional
    derivatives (`missing` says so)."""

    design: ServoDesign
    cases: list[PoleCase]
    missing: str = ""


def joint_states(lin: Linearization) -> list[str]:
    return [s for s in lin.states if re.search(r"\.(q|dq|current)\[\d+\]$", s)]


def _case(name: str, lin: Linearization) -> PoleCase:
    return PoleCase(name, lin, np.sort(np.linalg.eigvals(lin.subsystem(joint_states(lin)))), lin.eigenvalues())


def servo_poles(fmu_dir: str | Path, parameters: dict) -> ServoPoles:
    """The paper case's robot (parameters: the case's per-instance parameters) linearized at
    rest (references on the start pose; also with the friction b = 0) and mid-motion (planner
    and robot co-simulated to T/2, the robot's state and references read there)."""
    paths = fmu_paths(fmu_dir)
    robot = dict(parameters["robot"])
    value = {n: start_value(v) for n, v in variables(paths["robot"]).items()} | robot
    design = ServoDesign(value["servo.kp"], value["servo.kd"], value["servo.kc"],
                         value["mission.motor.R[1]"] / value["mission.motor.L[1]"])
    if not provides_directional_derivatives(paths["robot"]):
        return ServoPoles(design, [], f"{paths['robot'].name} declares no directional derivatives")
    at_rest = robot | {f"{arm}.q_ref[{i}]": robot.get(f"{arm}.q[{i}]", 0.0) for arm in ARMS for i in JOINTS}
    no_friction = {f"{arm}.motor.b[{i}]": 0.0 for arm in ARMS for i in JOINTS}
    cases = [_case("at rest, b = 0", linearize(paths["robot"], at_rest | no_friction)),
             _case("at rest", linearize(paths["robot"], at_rest))]
    with CoSimulation(paths, parameters=parameters, record=[], stop_time=T_MOTION) as sim:
        sim.run(T_MOTION / 2, 1e-3)
        point = operating_point(sim, "robot")
    cases.append(_case(f"mid-motion, t = {point.time:g} s", linearize(paths["robot"], point)))
    return ServoPoles(design, cases)


def _deviation(case: PoleCase, roots: np.ndarray) -> float:
    """The largest distance of a joint pole from its designed root (the poles grouped by
    real part: each root holds one pole per joint)."""
    per_root = len(case.joint_poles) // len(roots)
    ordered = case.joint_poles[np.argsort(case.joint_poles.real)]
    return float(max(np.abs(ordered[k * per_root:(k + 1) * per_root] - r).max() for k, r in enumerate(roots)))


def _coupling(case: PoleCase, roots: np.ndarray) -> float:
    """How far the whole robot's poles near the design are from the joint subsystem's alone:
    the base's share in them (0 where the base states do not feed back into the joints)."""
    near = case.poles[np.abs(case.poles[:, None] - roots[None, :]).min(axis=1) < 0.5 * np.abs(roots).min()]
    return float(np.abs(near[:, None] - case.joint_poles[None, :]).min(axis=1).max())


def _other_poles(case: PoleCase, roots: np.ndarray) -> tuple[int, list[complex]]:
    """The number of zero poles (to 1e-6 of A's largest entry) and the poles neither zero nor
    near the design."""
    scale = np.abs(case.lin.A).max()
    zero = np.abs(case.poles) <= 1e-6 * scale
    near = np.abs(case.poles[:, None] - roots[None, :]).min(axis=1) < 0.5 * np.abs(roots).min()
    return int(zero.sum()), [complex(p) for p in case.poles[~zero & ~near]]


def summary_text(poles: ServoPoles) -> str:
    d = poles.design
    roots = d.closed_loop_roots()
    if poles.missing:
        return f"Not linearized: {poles.missing} (spacerobot_fmu.linearize uses exact derivatives only)\n"
    lines = ["Linearized (spacerobot_fmu.linearize, the FMU's exact directional derivatives): SpaceRobot, servo drive",
             f"  designed: PD s^2 + {d.kd:g} s + {d.kp:g} -> {', '.join(f'{r.real:g}' for r in d.pd_roots())};"
             f" current loop -(R/L + kc) = {d.current_root():g}; both per joint",
             f"  s^3 + a s^2 + a kd s + a kp (a = R/L + kc) -> {', '.join(f'{r:.6g}' for r in roots)} /s",
             "",
             f"{'case':<22s}{'joint poles, mean per root':>30s}{'off design':>12s}{'coupling':>10s}"
             f"{'zero':>6s}  other"]
    for case in poles.cases:
        groups = ", ".join(f"{r:.6g}" for r in _group_means(case, len(roots)))
        zeros, others = _other_poles(case, roots)
        lines.append(f"{case.name:<22s}{groups:>30s}{_deviation(case, roots):>12.2e}{_coupling(case, roots):>10.1e}"
                     f"{zeros:>6d}  " + ", ".join(_complex(p) for p in others))
    lines += ["  off design: the largest distance of a joint pole (of the joints' states alone) from its root;",
              "  b = 0 is the design itself, the friction b N^2 moves the roots through the free-floating inertia,",
              "  mid-motion the rates and the turning base move them; coupling: the whole robot's poles against",
              "  the joints' alone (at rest the base does not act back); zero: base pose (6) and momentum (6);",
              "  other: the quaternion's norm, -2k"]
    return "\n".join(lines) + "\n"


def _group_means(case: PoleCase, n_roots: int) -> np.ndarray:
    per_root = len(case.joint_poles) // n_roots
    ordered = np.sort(case.joint_poles.real)
    return ordered.reshape(n_roots, per_root).mean(axis=1)


def _complex(z: complex) -> str:
    return f"{z.real:.4g}" if abs(z.imag) < 1e-12 * max(1.0, abs(z)) else f"{z.real:.4g}{z.imag:+.4g}j"


def plot_poles(poles: ServoPoles, path: Path) -> Path:
    """The joint poles of each case against the designed roots, on a symmetric-log real axis
    (only the design if there are no cases)."""
    plt = plotting.pyplot()
    fig, ax = plt.subplots(figsize=(8, 3.6))
    d = poles.design
    ax.plot(d.pd_roots().real, d.pd_roots().imag, "s", mfc="none", ms=11, color="0.5", label="PD alone")
    ax.plot([d.current_root()], [0.0], "D", mfc="none", ms=11, color="0.5", label="current loop alone")
    roots = d.closed_loop_roots()
    ax.plot(roots, np.zeros_like(roots), "x", ms=14, mew=2, color="k", label="designed closed loop")
    for case, (marker, size) in zip(poles.cases, (("o", 5), ("^", 9), ("v", 9))):
        ax.plot(case.joint_poles.real, case.joint_poles.imag, marker, ms=size, mfc="none", label=case.name)
    reach = max([0.3] + [1.5 * np.abs(c.joint_poles.imag).max() for c in poles.cases])
    ax.set_xscale("symlog", linthresh=1.0)
    ax.set_ylim(-reach, reach)
    ax.set_xlabel("Re s (1/s, symmetric log)")
    ax.set_ylabel("Im s (1/s)")
    ax.set_title("SpaceRobot in servo drive: joint poles from the FMU's exact Jacobian")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8, loc="upper left")
    return plotting.save(fig, path, DPI)
