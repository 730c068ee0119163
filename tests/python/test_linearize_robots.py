"""The robot FMUs' directional derivatives and linear models (issue 20), through FMPy and
spacerobot_fmu.linearize.

- Every directional derivative (derivatives and outputs w.r.t. states and inputs) against
  Richardson-extrapolated central differences of the FMU's own fmi2GetDerivatives /
  fmi3GetContinuousStateDerivatives and outputs, at random states and inputs: the paper robot,
  the Servicer and a random URDF robot, voltage and servo drive, FMI 2.0 and 3.0, each entry
  within 1e-6 of its row's largest; seeds with several directions at once, and FMI 3.0's
  adjoint (Jᵀ w).
- Against Pinocchio: rotor inertia 0, voltage drive, random states: the joint and base
  accelerations w.r.t. the joint angles, rates and motor currents equal
  `pin.computeABADerivatives` of the same URDF (torque N (K i - b N dq)) to 1e-8 of each row.
- Physics at rest: the servo's closed loop, the current of a locked joint, the zero
  eigenvalues (counted and explained where they are asserted).
- A running co-simulation's operating point, and the README's "Linearize" example.
"""

from __future__ import annotations

import re
import shutil
import subprocess
import sys

import numpy as np
import pinocchio as pin
import pytest

from conftest import DIST, ROOT, export_robot
from pinocchio_reference import ReferenceModel
from robots import load_robot, write_random_robot
from spacerobot_fmu.fmu import MODEL_EXCHANGE, Slave
from spacerobot_fmu.linearize import (
    OperatingPoint,
    continuous_states,
    linearize,
    provides_directional_derivatives,
    set_continuous_states,
    state_derivatives,
)
from test_pinocchio_comparison import planar_robot_from_fmu

PAPER, SERVICER = "SpaceRobot.fmu", "Servicer.fmu"
FMI = {2: DIST, 3: DIST / "fmi3"}
#: no saturation near the random operating points: every derivative is the smooth one
V_MAX = 1e6


ROBOT_FMUS = [FMI[v] / n for n in (PAPER, SERVICER) for v in FMI]
if all(p.is_file() for p in ROBOT_FMUS) and not all(map(provides_directional_derivatives, ROBOT_FMUS)):
    pytest.skip("the robot FMUs in dist/ declare no directional derivatives (issue 20 items 1-2 not in this build)",
                allow_module_level=True)


def fmu_path(name: str, version: int):
    path = FMI[version] / name
    if not path.is_file():
        pytest.fail(f"{path} is missing: run `make fmus` first")
    return path


@pytest.fixture(scope="module")
def random_robot(exporter, tmp_path_factory):
    """A random URDF robot (3 arms of 2, 3, 4 links, geared motors, no rotors): its FMI 2.0
    FMU and its description."""
    directory = tmp_path_factory.mktemp("linearize_random")
    toml_path = write_random_robot(directory / "robot", 301, 3, (2, 3, 4), geared=True, rotor_j=0.0)
    robot = load_robot(toml_path)
    return export_robot(exporter, toml_path, directory / "out", robot.model), robot


class Evaluator:
    """A Model Exchange instance in Continuous-Time Mode: the right-hand side and the outputs
    at any state and input vector."""

    def __init__(self, fmu, parameters):
        self.slave = Slave(fmu, "check", interface=MODEL_EXCHANGE)
        try:
            self.slave.initialize(parameters)
        except BaseException:
            self.slave.close()
            raise
        self.slave._update_discrete_states()
        self.slave.enterContinuousTimeMode()
        md = self.slave.model_description
        self.states = [u.variable.derivative.name for u in md.derivatives]
        self.derivatives = [u.variable.name for u in md.derivatives]
        self.inputs = [v.name for v in md.modelVariables if v.causality == "input" and v.type in ("Real", "Float64")]
        self.outputs = [v.name for v in md.modelVariables if v.causality == "output" and v.type in ("Real", "Float64")]
        self.input_vrs = self.slave.value_references(self.inputs)
        self.output_vrs = self.slave.value_references(self.outputs)
        self.float_access = self.slave.access[self.slave.FLOAT]

    def __call__(self, x, u) -> np.ndarray:
        """[dx/dt; y] at state x, inputs u."""
        set_continuous_states(self.slave, x)
        getattr(self.slave, self.float_access[1])(self.input_vrs, list(map(float, u)))
        y = getattr(self.slave, self.float_access[0])(self.output_vrs)
        return np.concatenate([state_derivatives(self.slave), y])

    def central_differences(self, x, u) -> np.ndarray:
        """d[dx/dt; y]/d[x; u]: central differences at h and h/2, Richardson-extrapolated
        (error O(h⁴)), h = 1e-4 (1 + |value|)."""
        z0 = np.concatenate([x, u])
        n_x = len(x)
        columns = []
        for j in range(len(z0)):
            h = 1e-4 * (1.0 + abs(z0[j]))

            def diff(step):
                plus, minus = z0.copy(), z0.copy()
                plus[j] += step
                minus[j] -= step
                return (self(plus[:n_x], plus[n_x:]) - self(minus[:n_x], minus[n_x:])) / (2 * step)

            columns.append((4 * diff(h / 2) - diff(h)) / 3)
        self(x, u)
        return np.array(columns).T

    def close(self):
        self.slave.close()


def random_point(evaluator: Evaluator, rng, drive: int):
    """Random states (a unit quaternion, rates and currents of order 1) and inputs (voltages,
    or references near the state in servo drive)."""
    x = continuous_states(evaluator.slave)
    names = evaluator.states
    scales = {"q": np.pi, "dq": 0.5, "current": 1.0, "omega": 0.3, "v": 0.3}
    for k, name in enumerate(names):
        if name in ("base.x", "base.y", "base.z"):
            x[k] = rng.normal()
        elif not name.startswith("base.attitude."):
            kind = re.sub(r"\[\d+\]$", "", name).split(".")[-1 if "[" in name else -2]
            x[k] = rng.uniform(-1, 1) * scales[kind]
    quaternion = rng.normal(size=4)
    for c, value in zip("wxyz", quaternion / np.linalg.norm(quaternion)):
        x[names.index(f"base.attitude.{c}")] = value
    u = np.zeros(len(evaluator.inputs))
    for k, name in enumerate(evaluator.inputs):
        kind = name.split(".")[-1].split("[")[0]
        if kind == "V":
            u[k] = rng.uniform(-2, 2)
        elif kind == "q_ref":
            u[k] = x[names.index(name.replace("q_ref", "q"))] + rng.uniform(-0.2, 0.2)
        else:
            u[k] = rng.uniform(-1, 1)
    return x, u


def assert_rows_close(actual, expected, rel, what):
    """Each entry within `rel` of its row's largest entry of `expected` (a zero row exactly)."""
    scale = np.abs(expected).max(axis=1, keepdims=True)
    err = np.abs(actual - expected)
    worst = np.unravel_index(np.argmax(err / np.where(scale > 0, scale, 1.0)), err.shape)
    ratio = (err / np.where(scale > 0, scale, 1.0)).max()
    assert np.all(err <= rel * scale), f"{what}: entry {worst} off by {ratio:.2e} of its row (allowed {rel})"
    return ratio


# ---- directional derivatives against central differences -----------------------------------------

DERIVATIVE_CASES = [(PAPER, 2, 1), (PAPER, 2, 2), (PAPER, 3, 1), (PAPER, 3, 2), (SERVICER, 2, 2), (SERVICER, 3, 1)]


def check_against_central_differences(fmu, drive, seed):
    parameters = {"drive": drive, "V_max": V_MAX}
    evaluator = Evaluator(fmu, parameters)
    try:
        rng = np.random.default_rng(seed)
        worst = 0.0
        for _ in range(2):
            x, u = random_point(evaluator, rng, drive)
            expected = evaluator.central_differences(x, u)
            at = OperatingPoint(0.0, {**parameters, **dict(zip(evaluator.states, x)), **dict(zip(evaluator.inputs, u))})
            lin = linearize(fmu, at)
            assert lin.states == evaluator.states and lin.inputs == evaluator.inputs
            assert lin.outputs == evaluator.outputs
            jacobian = np.block([[lin.A, lin.B], [lin.C, lin.D]])
            worst = max(worst, assert_rows_close(jacobian, expected, 1e-6, f"{fmu.name} drive {drive}"))
            # several directions at once, and (FMI 3.0) the adjoint, on the instance at this point
            slave = evaluator.slave
            evaluator(x, u)
            unknowns = slave.value_references(evaluator.derivatives) + evaluator.output_vrs
            knowns = slave.value_references(evaluator.states) + evaluator.input_vrs
            seed_vector = rng.normal(size=len(knowns))
            along = np.array(slave.getDirectionalDerivative(unknowns, knowns, list(seed_vector)))
            np.testing.assert_allclose(along, jacobian @ seed_vector, rtol=1e-12,
                                       atol=1e-12 * np.abs(jacobian).max() * np.abs(seed_vector).sum())
            if slave.fmi_version == 3:
                weights = rng.normal(size=len(unknowns))
                adjoint = np.array(slave.getAdjointDerivative(unknowns, knowns, list(weights), len(knowns)))
                np.testing.assert_allclose(adjoint, jacobian.T @ weights, rtol=1e-12,
                                           atol=1e-12 * np.abs(jacobian).max() * np.abs(weights).sum())
        print(f"{fmu.parent.name}/{fmu.name} drive {drive}: worst entry {worst:.1e} of its row")
    finally:
        evaluator.close()


@pytest.mark.parametrize("name,version,drive", DERIVATIVE_CASES,
                         ids=[f"{n[:-4]}-fmi{v}-{'voltage' if d == 1 else 'servo'}" for n, v, d in DERIVATIVE_CASES])
def test_directional_derivatives_match_central_differences(name, version, drive):
    check_against_central_differences(fmu_path(name, version), drive, seed=17 * version + drive)


@pytest.mark.parametrize("drive", [1, 2], ids=["voltage", "servo"])
def test_random_robot_directional_derivatives_match_central_differences(random_robot, drive):
    check_against_central_differences(random_robot[0], drive, seed=40 + drive)


# ---- against Pinocchio ---------------------------------------------------------------------------


def pinocchio_block(robot, model, lever, state: dict):
    """d[base.body.omega, base.body.v, dq]/dt w.r.t. [q, dq, current] of every joint from
    pin.computeABADerivatives at the FMU state `state` (names -> values)."""
    data = model.createData()
    q = pin.neutral(model)
    quat = np.array([state[f"base.attitude.{c}"] for c in "wxyz"])
    quat /= np.linalg.norm(quat)
    q[3:7] = [quat[1], quat[2], quat[3], quat[0]]
    omega = np.array([state[f"base.body.omega.{c}"] for c in "xyz"])
    v_cm = np.array([state[f"base.body.v.{c}"] for c in "xyz"])
    v = np.zeros(model.nv)
    v[0:3], v[3:6] = v_cm - np.cross(omega, lever), omega  # Pinocchio: the root frame origin's velocity
    tau = np.zeros(model.nv)
    columns = []
    for arm, chain in robot.arms.items():
        for i, joint in enumerate(chain):
            jid = model.getJointId(joint)
            iq, iv = model.idx_qs[jid], model.idx_vs[jid]
            angle, rate = state[f"{arm}.q[{i + 1}]"], state[f"{arm}.dq[{i + 1}]"]
            q[iq:iq + model.nqs[jid]] = [angle] if model.nqs[jid] == 1 else [np.cos(angle), np.sin(angle)]
            v[iv] = rate
            m = robot.motors[joint]
            tau[iv] = m["N"] * (m["K"] * state[f"{arm}.current[{i + 1}]"] - m["b"] * m["N"] * rate)
            columns.append((iv, m))
    ddq_dq, ddq_dv, minv = (np.array(a) for a in pin.computeABADerivatives(model, data, q, v, tau))
    minv = np.triu(minv) + np.triu(minv, 1).T  # Pinocchio fills the upper triangle
    joint_rows = [iv for iv, _ in columns]
    rows = np.vstack([np.eye(model.nv)[3:6], np.eye(model.nv)[0:3] - pin.skew(lever) @ np.eye(model.nv)[3:6],
                      np.eye(model.nv)[joint_rows]])  # d(v_cm)/dt = dv_o/dt + dω/dt × lever
    by_q = [ddq_dq[:, iv] for iv, _ in columns]
    by_dq = [ddq_dv[:, iv] - minv[:, iv] * m["b"] * m["N"] ** 2 for iv, m in columns]
    by_current = [minv[:, iv] * m["N"] * m["K"] for iv, m in columns]
    return rows @ np.column_stack(by_q + by_dq + by_current)


def check_against_pinocchio(fmu, robot, seed):
    parameters = {"drive": 1}
    for arm, chain in robot.arms.items():
        for i, joint in enumerate(chain):
            robot.motors[joint]["J"] = 0.0
            parameters[f"{arm}.motor.J[{i + 1}]"] = 0.0
    evaluator = Evaluator(fmu, parameters)
    try:
        x, u = random_point(evaluator, np.random.default_rng(seed), 1)
        states = dict(zip(evaluator.states, x))
    finally:
        evaluator.close()
    lin = linearize(fmu, {**parameters, **states})
    joints = [f"{arm}.{{}}[{i + 1}]" for arm, chain in robot.arms.items() for i in range(len(chain))]
    rows = [f"der(base.body.{k}.{c})" for k in ("omega", "v") for c in "xyz"] + [f"der({j.format('dq')})" for j in joints]
    columns = [j.format(k) for k in ("q", "dq", "current") for j in joints]
    block = lin.A[np.ix_([lin.derivatives.index(r) for r in rows], [lin.states.index(c) for c in columns])]
    model = pin.buildModelFromUrdf(str(robot.urdf_path), pin.JointModelFreeFlyer())
    model.gravity = pin.Motion.Zero()
    lever = np.array(model.inertias[1].lever)
    expected = pinocchio_block(robot, model, lever, states)
    ratio = assert_rows_close(block, expected, 1e-8, f"{fmu.name} against computeABADerivatives")
    print(f"{fmu.name}: {block.shape} block, worst entry {ratio:.1e} of its row")


def test_paper_robot_matches_pinocchio_aba_derivatives(tmp_path):
    fmu = fmu_path(PAPER, 2)
    check_against_pinocchio(fmu, planar_robot_from_fmu(fmu, tmp_path / "robot"), seed=5)


def test_random_robot_matches_pinocchio_aba_derivatives(random_robot):
    fmu, robot = random_robot
    check_against_pinocchio(fmu, robot, seed=6)


# ---- physics at rest -----------------------------------------------------------------------------


def at_rest(name, drive, **parameters):
    """A robot at its start pose, at rest, the references on it (servo drive); the outputs:
    the momentum components the FMU has (a planar robot: p.x, p.y, L.z)."""
    fmu = fmu_path(name, 2)
    evaluator = Evaluator(fmu, {})
    q = {n: evaluator.slave.get(n) for n in evaluator.states if ".q[" in n}
    momentum = [n for n in evaluator.outputs if re.fullmatch(r"system\.[pL]\.[xyz]", n)]
    evaluator.close()
    at = {"drive": drive, **parameters, **{n.replace(".q[", ".q_ref["): v for n, v in q.items()}}
    return linearize(fmu, at, outputs=momentum)


def paper_at_rest(drive, **parameters):
    return at_rest(PAPER, drive, **parameters)


def joint_states(lin):
    return [s for s in lin.states if re.search(r"\.(q|dq|current)\[", s)]


def servo_roots(kp, kd, kc, r_over_l):
    """The servo's closed loop per joint at rest with b = 0 (src/dynamics/servo.rs): the
    feedback torque H q̈_fb with q̈_fb = kp e + kd ė, the current loop di/dt = (R/L + kc)
    (i_d - i) (the back-EMF fed forward, the reference current's rate fed forward but not the
    feedback current's). With ε = N K (i - i_d): q̈ = q̈_fb + H⁻¹ε, and ε̇ = -a ε + H (kp ė +
    kd ë), a = R/L + kc; H drops out in η = H⁻¹ε, leaving per joint
    s³ + a s² + a kd s + a kp = 0 (for a → ∞ the PD's s² + kd s + kp)."""
    a = r_over_l + kc
    return np.roots([1.0, a, a * kd, a * kp])


@pytest.mark.parametrize("gains", [(100.0, 20.0, 200.0), (400.0, 30.0, 150.0)], ids=["default", "stiff"])
def test_servo_at_rest_has_the_designed_closed_loop_roots(gains):
    kp, kd, kc = gains
    no_friction = {f"{arm}.motor.b[{i}]": 0.0 for arm in ("mission", "balance") for i in (1, 2)}
    lin = paper_at_rest(2, **{"servo.kp": kp, "servo.kd": kd, "servo.kc": kc}, **no_friction)
    eigenvalues = np.linalg.eigvals(lin.subsystem(joint_states(lin)))
    roots = servo_roots(kp, kd, kc, 0.1 / 0.5)  # Table 1: R = 0.1 Ω, L = 0.5 H, every joint
    nearest = np.abs(eigenvalues[:, None] - roots[None, :]).argmin(axis=1)
    assert np.bincount(nearest, minlength=3).tolist() == [4, 4, 4]  # each root once per joint
    error = np.abs(eigenvalues - roots[nearest]) / np.abs(roots[nearest])
    assert error.max() <= 1e-8, (eigenvalues, roots)
    print(f"servo roots {roots}: eigenvalues within {error.max():.1e}")


@pytest.mark.parametrize("name", [PAPER, SERVICER])
def test_servo_at_rest_zero_eigenvalues(name):
    """12 zero eigenvalues, the quaternion's norm at -2k, the rest the joints' servo. Zero: the base position (3: nothing depends on where the robot is), the attitude's
    tangent (3: no gravity, nothing depends on how it is turned), and the linear and angular
    momentum (6: conserved, so their gradients are left null vectors of A). Each set is asserted
    as what it is (the momentum components the FMU outputs), then the count of A's eigenvalues
    near 0."""
    lin = at_rest(name, 2)
    A = lin.A
    scale = np.abs(A).max()
    position = [lin.states.index(f"base.{c}") for c in "xyz"]
    assert np.all(A[:, position] == 0.0)
    quaternion = np.array([1.0, 0.0, 0.0, 0.0])  # the start attitude (base.theta 0)
    attitude = [lin.states.index(f"base.attitude.{c}") for c in "wxyz"]
    tangent = np.zeros((len(lin.states), 3))
    for k in range(3):
        tangent[attitude, k] = np.eye(4)[k + 1]  # perpendicular to the quaternion
    assert np.abs(A @ tangent).max() <= 1e-14 * scale
    along = np.zeros(len(lin.states))
    along[attitude] = quaternion
    np.testing.assert_allclose(A @ along, -2.0 * along, atol=1e-14 * scale)  # k = 1/s: norm error decays at 2k
    momentum = lin.C  # system.p and system.L: d/dt (C dx) = C A dx = 0
    assert np.linalg.matrix_rank(momentum) == len(lin.outputs) >= 3
    assert np.abs(momentum @ A).max() <= 1e-12 * np.abs(momentum).max() * scale
    eigenvalues = lin.eigenvalues()
    near_zero = np.abs(eigenvalues) <= 1e-6 * scale  # a Jordan pair (velocity -> pose) spreads as √ε
    assert near_zero.sum() == 12, eigenvalues
    assert np.isclose(eigenvalues[~near_zero], -2.0, rtol=1e-12).sum() == 1
    assert len(eigenvalues) == 13 + len(joint_states(lin))


def test_voltage_drive_at_rest_zero_eigenvalues():
    """Voltage drive at rest: besides the servo case's 12 zeros, the joint angles (4): with
    no current there is no torque, and without a servo nothing pulls an angle back."""
    lin = paper_at_rest(1)
    angles = [lin.states.index(s) for s in lin.states if ".q[" in s]
    assert np.all(lin.A[:, angles] == 0.0)
    eigenvalues = lin.eigenvalues()
    small = np.sort(np.abs(eigenvalues))
    assert small[15] <= 1e-6 * np.abs(lin.A).max() < small[16] / 100, small[:18]


@pytest.fixture(scope="module")
def locked_paper_robot(exporter, tmp_path_factory):
    """The paper robot with its mission elbow locked (in the TOML: a lock fixes the states)."""
    directory = tmp_path_factory.mktemp("linearize_locked")
    shutil.copy(ROOT / "robots" / "paper.urdf", directory / "paper.urdf")
    text = (ROOT / "robots" / "paper.toml").read_text()
    text = text.replace('model = "SpaceRobot"', 'model = "LockedRobot"')
    text = text.replace("[joint.mission_elbow]\n", "[joint.mission_elbow]\nlock = true\n")
    text = text.replace('model = "PolynomialPlanner"', 'model = "LockedPlanner"')
    (directory / "locked.toml").write_text(text)
    return export_robot(exporter, directory / "locked.toml", directory / "out", "LockedRobot")


def test_locked_joint_current_decays_at_minus_r_over_l(locked_paper_robot):
    """Voltage drive: a locked joint's rotor does not turn (no back-EMF) and its torque goes
    into the lock, so its current is a first-order circuit alone: the eigenvalue -R/L, with
    nothing else in its row or column but its voltage (1/L)."""
    lin = linearize(locked_paper_robot, {"drive": 1, "mission.motor.R[2]": 0.3, "mission.motor.L[2]": 0.4})
    k = lin.states.index("mission.current[2]")
    assert "mission.q[2]" not in lin.states
    assert lin.A[k, k] == pytest.approx(-0.3 / 0.4, rel=1e-14)
    assert np.count_nonzero(lin.A[k]) == 1 and np.count_nonzero(lin.A[:, k]) == 1
    assert lin.B[k, lin.inputs.index("mission.V[2]")] == pytest.approx(1 / 0.4, rel=1e-14)
    assert np.count_nonzero(lin.B[k]) == 1
    assert np.isclose(lin.eigenvalues(), -0.75, rtol=1e-12).sum() == 1


# ---- the running co-simulation -------------------------------------------------------------------


def test_linearize_a_running_cosimulation_at_its_current_time():
    """operating_point(sim, "robot") reads the running instance; the linear model there equals
    one at the same states, inputs and parameters given by hand."""
    from spacerobot_fmu import CoSimulation
    from spacerobot_fmu.linearize import operating_point

    fmu = fmu_path(PAPER, 2)
    with CoSimulation({"robot": fmu}, parameters={"robot": {"mission.V[1]": 0.5, "balance.V[2]": -0.3}},
                      record=["robot.mission.q[1]"]) as sim:
        sim.run(0.5, 0.01)
        point = operating_point(sim, "robot")
        x = {n: sim.get(f"robot.{n}") for n in ("mission.dq[1]", "base.body.omega.z", "mission.current[1]")}
    assert point.time == pytest.approx(0.5) and abs(x["mission.dq[1]"]) > 1e-3
    lin = linearize(fmu, point)
    assert all(point.values[n] == v for n, v in x.items())
    again = linearize(fmu, {n: point.values[n] for n in point.values}, time=0.5)
    np.testing.assert_array_equal(lin.A, again.A)
    assert lin.A[lin.states.index("base.x"), lin.states.index("base.attitude.w")] != 0.0  # it moves: not at rest


def test_readme_linearize_example_runs_as_printed():
    """README "Linearize": the shapes, the joint poles at the servo's closed loop, gain 1."""
    from test_readme_snippets import python_block_after

    run = subprocess.run([sys.executable, "-c", python_block_after("## Linearize")], cwd=ROOT, capture_output=True,
                         text=True, timeout=300)
    assert run.returncode == 0, run.stderr
    shapes, poles, gain = run.stdout.strip().splitlines()[-3:]
    assert shapes == "(25, 25) (25, 1) (2, 25) (2, 1)"
    printed = np.array([float(v) for v in poles.strip("[]").split(",")])
    np.testing.assert_allclose(printed, np.repeat(np.sort(servo_roots(100.0, 20.0, 200.0, 0.2).real), 4), atol=1e-2)
    assert abs(float(gain.split()[-1]) - 1.0) < 1e-10
