"""The general planner FMU `<model>Planner` (docs/design.md section 4b) against an independent
reference, for random URDF robots and the shipped Servicer.

The planner moves every joint along a polynomial in a path parameter xi = s(t) (quintic time
law over [t_start, t_start + T]) and solves the polynomials' free coefficients so that the
base attitude that follows from zero total momentum ends exactly on the target. These tests do
not trust its attitude: they sample its joint references q_ref(t), dq_ref(t) through FMI 2.0
Model Exchange (time set to whatever the integrator asks for), get the base angular velocity
from Pinocchio's centroidal momentum matrix of the same URDF (free-flyer root; rotors as in
pinocchio_reference.py), integrate the attitude quaternion with scipy's DOP853 at rtol 1e-12
and require it to end on the target to 1e-8 rad. Then: the plan is a path, so the duration T
does not change the final attitude; unreachable targets and too short durations are refused
at exitInitializationMode with a message; fuzzed parameters give a refusal or finite outputs,
never NaN.

Random robots are exported into a temporary directory with `spacerobot-fmu export` (the
binary at target/release, as test_pinocchio_comparison.py does; those cases skip when it is
not built); the Servicer's planner is the shipped dist/ServicerPlanner.fmu.
"""

from __future__ import annotations

import ctypes
import math
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Model, FMU2Slave
from scipy.integrate import solve_ivp

from conftest import DIST, export_robot
from interfaces import DIST3
from pinocchio_reference import ReferenceModel
from robots import load_robot, write_random_robot
from spacerobot_fmu.fmu_file import extracted, model_description
from spacerobot_fmu.fmu_log import callbacks_for, claim_logger

ROOT = Path(__file__).resolve().parents[2]
EXAMPLE_3D = ROOT / "robots" / "example3d.toml"
SERVICER_PLANNER = DIST / "ServicerPlanner.fmu"
SERVICER_PLANNER_FMI3 = DIST3 / "ServicerPlanner.fmu"
DEG = math.pi / 180.0

#: The attitude the reference integrates must end on the target to this (rad): the planner's
#: residual is <= 1e-10 and the reference's DOP853 at rtol = atol = 1e-12 (steps of at most
#: T/40) agrees with its rtol 1e-13 result to ~1e-16 rad (without the step bound, ~1e-10), so
#: 1e-8 is far above both sides' integration and roundoff (the errors seen are ~1e-12) and
#: still far below any modelling difference
#: (leaving out the Servicer's rotors moves its final attitude by ~6e-5 rad, see
#: test_the_servicers_rotors_matter).
TOL_ATTITUDE = 1e-8
RTOL = ATOL = 1e-12

#: (seed, arms, links per arm) of the random robots (rotor J = 0, geared).
RANDOM_CASES = [
    (301, 3, (2, 3, 4)),
    (302, 4, (5, 2, 3, 2)),
    (303, 3, (5, 4, 3)),
]


# --------------------------------------------------------------------------- rotations


def rotation_about(axis, angle):
    axis = np.asarray(axis, dtype=float)
    return pin.exp3(angle * axis / np.linalg.norm(axis))


def rpy_matrix(rpy):
    """ZYX angles (roll, pitch, yaw) -> R = Rz(yaw) Ry(pitch) Rx(roll)."""
    return pin.rpy.rpyToMatrix(*map(float, rpy))


def quat_wxyz_to_matrix(q):
    w, x, y, z = np.asarray(q) / np.linalg.norm(q)
    return pin.Quaternion(w, x, y, z).matrix()


def matrix_to_quat_wxyz(r):
    c = pin.Quaternion(np.asarray(r)).coeffs()  # x, y, z, w
    return np.array([c[3], c[0], c[1], c[2]])


def rotation_angle(r_a, r_b):
    """The angle of R_a^T R_b (rad), accurate near 0."""
    return float(np.linalg.norm(pin.log3(np.asarray(r_a).T @ np.asarray(r_b))))


def quat_product(a, b):
    """Hamilton product of (w, x, y, z) quaternions."""
    aw, av = a[0], a[1:4]
    bw, bv = b[0], b[1:4]
    return np.concatenate([[aw * bw - av @ bv], aw * bv + bw * av + np.cross(av, bv)])


# --------------------------------------------------------------------------- the FMU


class Planner:
    """One planner instance, FMI 2.0 Model Exchange ("ME") or Co-Simulation ("CS"), with its
    log messages (status, category, text) in `messages` (errors reach them even with logging
    off)."""

    def __init__(self, path, interface="ME", name="planner"):
        self.path = Path(path)
        self.interface = interface
        md = model_description(self.path)
        self.md = md
        self.vars = {v.name: v for v in md.modelVariables}
        cls, kind = (FMU2Model, md.modelExchange) if interface == "ME" else (FMU2Slave, md.coSimulation)
        assert kind is not None, f"{self.path.name} has no {interface} interface"
        self.fmu = cls(guid=md.guid, unzipDirectory=str(extracted(self.path)), modelIdentifier=kind.modelIdentifier,
                       instanceName=name)
        self.messages = []
        self._callbacks = callbacks_for(self.messages)  # kept alive with the instance
        self.fmu.instantiate(callbacks=self._callbacks, loggingOn=False)
        self.time = 0.0
        self._buffers = {}

    def has(self, name):
        return name in self.vars

    def set(self, values):
        for name, value in values.items():
            v = self.vars.get(name)
            assert v is not None, f"{self.path.name} has no variable {name!r}"
            if v.type == "Integer":
                self.fmu.setInteger([v.valueReference], [int(value)])
            elif v.type == "Boolean":
                self.fmu.setBoolean([v.valueReference], [bool(value)])
            else:
                self.fmu.setReal([v.valueReference], [float(value)])

    def initialize(self, parameters, start_time=0.0):
        """Set the parameters and leave initialization (raises FMICallException if refused)."""
        claim_logger()  # messages to this module's logger even if other code took FMPy's proxy
        self.fmu.setupExperiment(startTime=start_time)
        try:
            self.set(parameters)
            self.fmu.enterInitializationMode()
            self.fmu.exitInitializationMode()
        except FMICallException as e:  # the FMU's own words in the exception
            e.args = (f"{e}: " + " | ".join(self.errors()),)
            raise
        self.time = start_time
        if self.interface == "ME":
            while self.fmu.newDiscreteStates()[0]:
                pass
            self.fmu.enterContinuousTimeMode()

    def get(self, names):
        """Real values by name (one fmi2GetReal call, preallocated buffers)."""
        key = tuple(names)
        if key not in self._buffers:
            n = len(names)
            vrs = (ctypes.c_uint * n)(*[self.vars[x].valueReference for x in names])
            self._buffers[key] = (vrs, n, (ctypes.c_double * n)())
        vrs, n, out = self._buffers[key]
        self.fmu.fmi2GetReal(self.fmu.component, vrs, n, out)
        return np.frombuffer(out, dtype=np.float64).copy()

    def get_integer(self, name):
        return self.fmu.getInteger([self.vars[name].valueReference])[0]

    def at(self, t, names):
        """Model Exchange: the outputs `names` at time t (no integrator step is ever completed,
        so t may go back and forth)."""
        self.fmu.fmi2SetTime(self.fmu.component, float(t))
        return self.get(names)

    def step_to(self, t):
        """Co-Simulation: one doStep from the current time to t."""
        if t > self.time:
            self.fmu.doStep(currentCommunicationPoint=self.time, communicationStepSize=t - self.time)
            self.time = t

    def errors(self):
        return [text for status, _, text in self.messages if status >= 3]

    def free(self):
        try:
            self.fmu.terminate()
        except FMICallException:
            pass
        self.fmu.freeInstance()


QUAT_PLAN = [f"base.quaternion_plan.{c}" for c in "wxyz"]
RPY_PLAN = ["base.roll_plan", "base.pitch_plan", "base.theta_plan"]


def attitude_parameters(rpy_start, rpy_final):
    names = ("roll", "pitch", "theta")
    out = {f"base.{n}_start": float(v) for n, v in zip(names, rpy_start)}
    out.update({f"base.{n}_final": float(v) for n, v in zip(names, rpy_final)})
    return out


def joint_parameters(robot, q_start, q_final):
    out = dict(zip(robot.fmu_names("q_start"), map(float, q_start)))
    out.update(zip(robot.fmu_names("q_final"), map(float, q_final)))
    return out


# --------------------------------------------------------------------------- the reference


class ZeroMomentumMap:
    """The base angular velocity of a free-floating robot at zero total momentum, from
    Pinocchio: with the centroidal momentum matrix A_g (6 x nv of the full model, rotors as
    extra joints tied to their joints by the gear, v_full = T v), A_g T [v_base; dq] = 0, so
    v_base = -(A_g T)_base^-1 (A_g T)_joints dq. v_base is Pinocchio's free-flyer velocity
    (root linear and angular velocity in root coordinates); the base is the root link as in
    the robot FMU. A_g at the CM in world-aligned axes rotates with the base as a whole, so
    the solution in root coordinates does not depend on the base pose: it is evaluated at the
    identity pose."""

    def __init__(self, robot, rotor_j_zero=False):
        motors = {j: dict(m) for j, m in robot.motors.items()}
        if rotor_j_zero:
            for m in motors.values():
                m["J"] = 0.0
        self.ref = ReferenceModel(robot.urdf_path, motors, q0=robot.q0)
        self.n = len(self.ref.names)
        self.evaluations = 0

    def omega(self, q, dq):
        """Base angular velocity (root coordinates) at joint angles q and rates dq (FMU
        order)."""
        self.evaluations += 1
        ref = self.ref
        y = np.concatenate([np.zeros(3), [0.0, 0.0, 0.0, 1.0], q])
        config = ref.configuration(y)
        ag = pin.computeCentroidalMap(ref.model, ref.data, config) @ ref.T
        v_base = -np.linalg.solve(ag[:, 0:6], ag[:, 6:] @ np.asarray(dq))
        return v_base[3:6]


def integrate_attitude(zero_momentum, joints, t0, t1, rpy_start, t_eval=None):
    """The base attitude quaternion (w, x, y, z) from R(rpy_start) at t0 to t1 under the
    joint motion joints(t) -> (q, dq): q' = 1/2 q (x) (0, omega_base), plus the joint angles
    integrated from their rates (a check that dq_ref is q_ref's derivative). DOP853 at
    rtol = atol = 1e-12, steps of at most (t1 - t0)/40 (so the plan is sampled densely),
    calling joints() at its own stages. Returns solve_ivp's result."""
    q0 = joints(t0)[0]

    def rhs(t, y):
        q, dq = joints(t)
        w = zero_momentum.omega(q, dq)
        return np.concatenate([0.5 * quat_product(y[0:4], np.concatenate([[0.0], w])), dq])

    y0 = np.concatenate([matrix_to_quat_wxyz(rpy_matrix(rpy_start)), q0])
    sol = solve_ivp(rhs, (t0, t1), y0, method="DOP853", rtol=RTOL, atol=ATOL, t_eval=t_eval,
                    max_step=(t1 - t0) / 40)
    assert sol.status == 0, sol.message
    return sol


def planner_joints(planner, robot):
    """joints(t) -> (q_ref, dq_ref) of a Model Exchange planner instance."""
    names = robot.fmu_names("q_ref") + robot.fmu_names("dq_ref")
    n = len(robot.joints)

    def joints(t):
        v = planner.at(t, names)
        return v[:n], v[n:]

    return joints


# --------------------------------------------------------------------------- exporting


def export_planner(exporter, toml_path, out):
    """Export the robot of toml_path into `out`; the path of its FMI 2.0 planner FMU."""
    return export_robot(exporter, toml_path, out, f"{load_robot(toml_path).model}Planner")


@pytest.fixture(scope="session")
def servicer_planner():
    if not SERVICER_PLANNER.is_file():
        pytest.fail(f"{SERVICER_PLANNER} is missing: run `make fmus` first")
    return SERVICER_PLANNER


@pytest.fixture(scope="session")
def servicer():
    return load_robot(EXAMPLE_3D)


# --------------------------------------------------------------------------- the plans


def plan_case(robot, seed, t_start=0.5, duration=4.0):
    """A deterministic 3D target for `robot`: start attitude ZYX (0.2, -0.3, 0.4) rad, the
    target that attitude turned by 4 degrees about the non-principal axis (1, -2, 0.7) (in
    base coordinates), joints from the TOML's q0 to q0 plus offsets of 0.15..0.35 rad of
    either sign. Returns the planner parameters and (R_start, R_target)."""
    rng = np.random.default_rng([seed, 4242])
    rpy_start = np.array([0.2, -0.3, 0.4])
    r_start = rpy_matrix(rpy_start)
    r_target = r_start @ rotation_about([1.0, -2.0, 0.7], 4.0 * DEG)
    rpy_final = pin.rpy.matrixToRpy(r_target)
    q_start = np.array([robot.q0[j] for j in robot.joints])
    n = len(q_start)
    q_final = q_start + rng.choice([-1.0, 1.0], size=n) * rng.uniform(0.15, 0.35, size=n)
    parameters = {"T": duration, "t_start": t_start, "planner.terms": 3}
    parameters.update(attitude_parameters(rpy_start, rpy_final))
    parameters.update(joint_parameters(robot, q_start, q_final))
    return parameters, rpy_start, r_target, q_start, q_final


def check_plan_against_pinocchio(fmu_path, robot, parameters, rpy_start, r_target, q_start, q_final,
                                 rotor_j_zero=False):
    """Run one plan through Model Exchange and the Pinocchio reference; assert and return the
    numbers: (final attitude error of the reference, max difference of the planner's own
    attitude from the reference along the motion, planner.residual)."""
    planner = Planner(fmu_path, "ME")
    try:
        planner.initialize(parameters)
        t0, duration = parameters["t_start"], parameters["T"]
        t1 = t0 + duration
        residual, t_min, sigma_min = planner.get(["planner.residual", "T_min", "planner.sigma_min"])
        iterations = planner.get_integer("planner.iterations")
        assert residual <= 1e-10, f"planner.residual {residual}"
        assert 0.0 < t_min <= duration and sigma_min > 0.0, (t_min, sigma_min)

        # the joint references start and end where they were told to, at rest
        joint_names = robot.fmu_names("q_ref")
        rates = [robot.fmu_names(k) for k in ("dq_ref", "ddq_ref")]
        for t, q_expected in ((0.0, q_start), (t0, q_start), (t1, q_final), (t1 + 1.0, q_final)):
            q_error = np.abs(planner.at(t, joint_names) - q_expected).max()
            assert q_error <= 1e-10, (t, q_error)  # roundoff of the shape terms at xi = 1
            for names in rates:
                assert np.abs(planner.at(t, names)).max() <= 1e-12, (t, names[0])

        zero_momentum = ZeroMomentumMap(robot, rotor_j_zero)
        samples = np.linspace(t0, t1, 41)
        sol = integrate_attitude(zero_momentum, planner_joints(planner, robot), t0, t1, rpy_start, t_eval=samples)
        quat_ref = sol.y[0:4].T
        assert abs(np.linalg.norm(quat_ref[-1]) - 1.0) < 1e-10
        r_final = quat_wxyz_to_matrix(quat_ref[-1])
        error = rotation_angle(r_target, r_final)

        # the integrated joint angles: dq_ref is the derivative of q_ref
        q_integrated = sol.y[4:, -1]
        assert np.abs(q_integrated - q_final).max() <= 1e-9, np.abs(q_integrated - q_final).max()

        # the planner's own attitude along the motion against the reference
        along = 0.0
        for t, q_r in zip(samples, quat_ref):
            qp = planner.at(t, QUAT_PLAN)
            assert abs(np.linalg.norm(qp) - 1.0) <= 1e-12, (t, qp)
            along = max(along, rotation_angle(quat_wxyz_to_matrix(qp), quat_wxyz_to_matrix(q_r)))
            rpy = planner.at(t, RPY_PLAN)
            assert rotation_angle(rpy_matrix(rpy), quat_wxyz_to_matrix(qp)) <= 1e-12, (t, rpy)
        # before the motion the plan holds the start attitude, after it the target
        assert rotation_angle(quat_wxyz_to_matrix(planner.at(0.0, QUAT_PLAN)), rpy_matrix(rpy_start)) <= 1e-13
        planned_end = quat_wxyz_to_matrix(planner.at(t1 + 1.0, QUAT_PLAN))
        assert rotation_angle(planned_end, r_target) <= 1e-10

        moved = rotation_angle(rpy_matrix(rpy_start), r_final)
        print(f"\n{robot.model}{' (J = 0)' if rotor_j_zero else ''}: {len(robot.joints)} joints, planner "
              f"{iterations} iterations, residual {residual:.1e}, sigma_min {sigma_min:.2e}, T_min {t_min:.3f} s; "
              f"reference ({zero_momentum.evaluations} map evaluations): final attitude error {error:.2e} rad "
              f"(base turned {moved / DEG:.2f} deg), planner vs reference along the motion {along:.2e} rad")
        assert error <= TOL_ATTITUDE, f"final attitude {error:.3e} rad from the target"
        assert along <= TOL_ATTITUDE, f"the planner's attitude is {along:.3e} rad from the reference"
        return error, along, residual
    finally:
        planner.free()


# --------------------------------------------------------------------------- 1. Pinocchio


@pytest.mark.parametrize("case", RANDOM_CASES, ids=lambda c: f"seed{c[0]}-{c[1]}arms-" + "".join(map(str, c[2])))
def test_random_robot_plan_ends_on_the_target_by_pinocchio(exporter, tmp_path, case):
    """A random 3D robot (3 or 4 arms of 2 to 5 links, random axes and origins, full
    inertias, rotor J = 0): the base turns 4 degrees about a non-principal axis while every
    joint moves 0.15..0.35 rad. The reference attitude, integrated from the planner's own
    q_ref and dq_ref through Pinocchio's centroidal momentum matrix, ends on the target to
    1e-8 rad, and the planner's base.quaternion_plan follows it to 1e-8 rad all along."""
    seed, arms, links = case
    toml_path = write_random_robot(tmp_path / "robot", seed, arms, links, geared=True, rotor_j=0.0)
    robot = load_robot(toml_path)
    fmu = export_planner(exporter, toml_path, tmp_path / "out")
    parameters, rpy_start, r_target, q_start, q_final = plan_case(robot, seed)
    # weak random motors (N down to 1): the shortest plan within V_max = 24 V takes up to ~45 s
    parameters["T"] = 60.0
    check_plan_against_pinocchio(fmu, robot, parameters, rpy_start, r_target, q_start, q_final)


@pytest.mark.parametrize("rotors", ["rotors", "J=0"])
def test_servicer_plan_ends_on_the_target_by_pinocchio(servicer_planner, servicer, rotors):
    """The shipped Servicer (10 joints, 50:1 and 100:1 gears): with its rotors (J = 5e-5,
    each a massless axisymmetric body on the joint's parent, axial J, transverse J/2, spinning
    at N dq relative to it, in the reference as in pinocchio_reference.py) and with
    `<arm>.motor.J[i] = 0` set on the planner (and J = 0 in the reference). Same target kind
    and tolerance as the random robots."""
    parameters, rpy_start, r_target, q_start, q_final = plan_case(servicer, 7, t_start=0.25, duration=6.0)
    zero = rotors == "J=0"
    if zero:
        parameters.update({n: 0.0 for n in servicer.fmu_names("motor.J")})
    check_plan_against_pinocchio(servicer_planner, servicer, parameters, rpy_start, r_target, q_start, q_final,
                                 rotor_j_zero=zero)


def test_the_servicers_rotors_matter(servicer_planner, servicer):
    """The comparison above can tell the rotors: the rotor plan's joint motion, mapped
    without rotors, misses the target by far more than 1e-8 rad (so the planner models
    them, and the 1e-8 agreement with them is not an accident)."""
    parameters, rpy_start, r_target, *_ = plan_case(servicer, 7, t_start=0.25, duration=6.0)
    planner = Planner(servicer_planner, "ME")
    try:
        planner.initialize(parameters)
        t1 = parameters["t_start"] + parameters["T"]
        sol = integrate_attitude(ZeroMomentumMap(servicer, rotor_j_zero=True), planner_joints(planner, servicer),
                                 parameters["t_start"], t1, rpy_start)
    finally:
        planner.free()
    miss = rotation_angle(r_target, quat_wxyz_to_matrix(sol.y[0:4, -1]))
    print(f"\nServicer: the rotor plan mapped without rotors misses the target by {miss:.2e} rad")
    assert miss > 1e-5


# --------------------------------------------------------------------------- 2. time scaling


def test_the_duration_does_not_change_the_planned_attitude(servicer_planner, servicer):
    """The zero-momentum map is a relation between differentials (no time in it), and the
    plan is one path in xi run at different speeds: T = 5, 10 and 20 s give the same final
    planned attitude to 1e-10 rad (the planner's own convergence is 1e-10), the same joint
    path (q_ref at the same fraction of T to 1e-12 rad, dq_ref scaling as 1/T) and the same
    attitude along the path to 1e-8 rad (interpolation of the planner's attitude integral)."""
    fractions = np.linspace(0.0, 1.0, 21)
    runs = {}
    for duration in (5.0, 10.0, 20.0):
        parameters, *_ = plan_case(servicer, 11, t_start=1.0, duration=duration)
        planner = Planner(servicer_planner, "ME")
        try:
            planner.initialize(parameters)
            ts = 1.0 + fractions * duration
            q = np.array([planner.at(t, servicer.fmu_names("q_ref")) for t in ts])
            dq = np.array([planner.at(t, servicer.fmu_names("dq_ref")) for t in ts]) * duration
            quat = np.array([planner.at(t, QUAT_PLAN) for t in ts])
            runs[duration] = q, dq, quat
        finally:
            planner.free()
    q5, dq5, quat5 = runs[5.0]
    for duration in (10.0, 20.0):
        q, dq, quat = runs[duration]
        final = rotation_angle(quat_wxyz_to_matrix(quat[-1]), quat_wxyz_to_matrix(quat5[-1]))
        along = max(rotation_angle(quat_wxyz_to_matrix(a), quat_wxyz_to_matrix(b)) for a, b in zip(quat, quat5))
        print(f"\nT = {duration:g} s vs 5 s: final planned attitude {final:.2e} rad, along the path {along:.2e} rad, "
              f"q_ref {np.abs(q - q5).max():.1e} rad, T dq_ref {np.abs(dq - dq5).max():.1e} rad")
        assert final <= 1e-10
        assert along <= 1e-8
        assert np.abs(q - q5).max() <= 1e-12
        assert np.abs(dq - dq5).max() <= 1e-11


def test_fmi3_plans_as_fmi2(servicer_planner, servicer):
    """dist/fmi3/ServicerPlanner.fmu (Co-Simulation) plans the same as the FMI 2.0 FMU: the
    final planned attitude and joint angles agree to 1e-14."""
    if not SERVICER_PLANNER_FMI3.is_file():
        pytest.fail(f"{SERVICER_PLANNER_FMI3} is missing: run `make fmus` first")
    import fmi_versions as fv

    parameters, *_ = plan_case(servicer, 7, t_start=0.25, duration=6.0)
    names = QUAT_PLAN + servicer.fmu_names("q_ref")
    t1 = parameters["t_start"] + parameters["T"]
    fmi3 = fv.Instance("ServicerPlanner", 3, "CS")
    try:
        fmi3.initialize(parameters)
        fmi3.step(0.0, t1)
        got3 = fmi3.reader(names)()
    finally:
        fmi3.free()
    planner = Planner(servicer_planner, "CS")
    try:
        planner.initialize(parameters)
        planner.step_to(t1)
        got2 = planner.get(names)
    finally:
        planner.free()
    assert np.abs(got3 - got2).max() <= 1e-14, np.abs(got3 - got2).max()


# --------------------------------------------------------------------------- 3. refusals


def refused(fmu_path, parameters):
    """exitInitializationMode of a fresh Co-Simulation instance with `parameters`: it must
    fail; the error messages it logged."""
    planner = Planner(fmu_path, "CS")
    try:
        with pytest.raises(FMICallException) as info:
            planner.initialize(parameters)
        assert info.value.status >= 3
        errors = planner.errors()
        assert errors, "refused without an error message"
        return "\n".join(errors)
    finally:
        planner.free()


def test_an_unreachable_attitude_is_refused(servicer_planner, servicer):
    """170 degrees about x with joint motions of 0.01 rad and two polynomial terms per joint:
    the family cannot turn the 150 kg bus that far (30 degrees already take shoulder sweeps of
    4-5 rad), so exitInitializationMode refuses it with a message saying so, never
    approximates it."""
    q_start = np.array([servicer.q0[j] for j in servicer.joints])
    parameters = {"T": 10.0, "t_start": 0.0, "planner.terms": 2}
    parameters.update(attitude_parameters([0.0, 0.0, 0.0], [170 * DEG, 0.0, 0.0]))
    parameters.update(joint_parameters(servicer, q_start, q_start + 0.01))
    errors = refused(servicer_planner, parameters)
    print(f"\nrefusal of 170 deg about x: {errors}")
    assert "not reachable" in errors, errors  # refused for the attitude, not for T_min or a panic


def test_a_duration_below_t_min_is_refused_with_t_min_in_the_message(servicer_planner, servicer):
    """T_min is the shortest duration within V_max; a fresh instance with T = 0.5 T_min is
    refused at exitInitializationMode and the message names T_min."""
    parameters, *_ = plan_case(servicer, 7, t_start=0.0, duration=10.0)
    planner = Planner(servicer_planner, "CS")
    try:
        planner.initialize(parameters)
        t_min = float(planner.get(["T_min"])[0])
    finally:
        planner.free()
    assert 0.0 < t_min < 10.0, t_min
    errors = refused(servicer_planner, {**parameters, "T": 0.5 * t_min})
    print(f"\nT_min = {t_min:.4f} s; T = {0.5 * t_min:.4f} s refused: {errors}")
    assert "T_min" in errors, errors
    # and T a little above T_min is accepted
    planner = Planner(servicer_planner, "CS")
    try:
        planner.initialize({**parameters, "T": 1.01 * t_min})
    finally:
        planner.free()


# --------------------------------------------------------------------------- 4. fuzzing


def fuzz_parameters(rng, robot):
    """Random targets and durations: any start attitude (pitch within +-1.2 rad), the target
    turned from it by up to 0.2 rad about a random axis, joints started up to 0.5 rad from
    the TOML's q0 and moved up to 0.6 rad (some beyond the URDF limits), T in 0.3..30 s
    (log-uniform: many below T_min), t_start in 0..2 s, planner.terms 2..4. (Turns of 20-30
    degrees are planned too, but take the planner 10-25 s each: kept out of this test's budget.)"""
    n = len(robot.joints)
    q_start = np.array([robot.q0[j] for j in robot.joints]) + rng.uniform(-0.5, 0.5, size=n)
    q_final = q_start + rng.uniform(-0.6, 0.6, size=n) * rng.uniform(0.0, 1.0)
    rpy_start = rng.uniform(-1.0, 1.0, size=3) * np.array([math.pi, 1.2, math.pi])
    r_final = rpy_matrix(rpy_start) @ rotation_about(rng.normal(size=3), rng.uniform(0.0, 0.2))
    parameters = {"T": float(10 ** rng.uniform(-0.5, 1.5)), "t_start": float(rng.uniform(0.0, 2.0)),
                  "planner.terms": int(rng.integers(2, 5))}
    parameters.update(attitude_parameters(rpy_start, pin.rpy.matrixToRpy(r_final)))
    parameters.update(joint_parameters(robot, q_start, q_final))
    return parameters


def edge_cases(robot):
    """Hand-made corner cases: (name, parameters)."""
    q0 = np.array([robot.q0[j] for j in robot.joints])
    n = len(q0)

    def case(T=10.0, t_start=0.0, terms=3, rpy_start=(0.0, 0.0, 0.0), rpy_final=(0.0, 0.0, 0.0), dq=0.0, **extra):
        out = {"T": T, "t_start": t_start, "planner.terms": terms}
        out.update(attitude_parameters(rpy_start, rpy_final))
        out.update(joint_parameters(robot, q0, q0 + dq))
        out.update(extra)
        return out

    small = dict(rpy_final=(0.01, 0.0, 0.0), dq=np.full(n, 0.1))
    return [
        ("nothing moves", case()),
        ("nothing moves, tilted", case(rpy_start=(0.3, -0.2, 0.1), rpy_final=(0.3, -0.2, 0.1))),
        ("the base turns, the joints end where they start", case(rpy_final=(0.01, 0.0, 0.0))),
        ("pitch exactly pi/2 at both ends", case(rpy_start=(0.1, math.pi / 2, 0.2), rpy_final=(0.1, math.pi / 2, 0.2),
                                                 dq=np.full(n, 0.05))),
        ("180 degrees about x", case(rpy_final=(math.pi, 0.0, 0.0), dq=np.full(n, 0.3))),
        ("T = 1e-300", case(T=1e-300, **small)),
        ("T = 1e9", case(T=1e9, **small)),
        ("t_start = 1e12", case(t_start=1e12, **small)),
        ("angles of 1e6 rad", case(rpy_start=(1e6, 0.0, 0.0), rpy_final=(1e6, 0.0, 0.01), dq=np.full(n, 0.1))),
        ("V_max = 1e-300", case(V_max=1e-300, **small)),
        ("V_max = 1e300", case(V_max=1e300, **small)),
        ("every joint free", case(**small, **{name: True for name in robot.fmu_names("free")})),
    ]


def check_refused_or_finite(fmu_path, robot, label, parameters):
    """One parameter set through Model Exchange: refused at initialization with an error
    message (a proper refusal, not a caught panic), or every output finite before, during and
    after the motion, a unit quaternion, residual <= 1e-10, q_ref ending on q_final_used (=
    q_final for joints that are not free). Returns "accepted" or "refused"."""
    outputs = [v.name for v in model_description(fmu_path).modelVariables if v.causality == "output"]
    calculated = ["planner.residual", "planner.sigma_min", "T_min"] + robot.fmu_names("q_final_used")
    planner = Planner(fmu_path, "ME")
    try:
        try:
            planner.initialize(parameters, start_time=min(0.0, parameters["t_start"]))
        except FMICallException:
            errors = " | ".join(planner.errors())
            assert errors, f"{label}: refused without a message ({parameters})"
            assert "panic" not in errors, f"{label}: {errors}"
            return "refused"
        values = planner.get(calculated)
        assert np.isfinite(values).all(), (label, dict(zip(calculated, values)))
        assert values[0] <= 1e-10, (label, values[0])
        t0, duration = parameters["t_start"], parameters["T"]
        times = np.concatenate([[min(0.0, t0)], t0 + duration * np.linspace(0.0, 1.0, 23), [t0 + 2.0 * duration]])
        for t in times:
            out = planner.at(t, outputs)
            bad = [n for n, v in zip(outputs, out) if not np.isfinite(v)]
            assert not bad, f"{label} at t = {t}: non-finite {bad}"
            assert abs(np.linalg.norm(planner.get(QUAT_PLAN)) - 1.0) <= 1e-12, (label, t)
        q_end = planner.at(t0 + duration, robot.fmu_names("q_ref"))
        q_used = values[3:]
        assert np.abs(q_end - q_used).max() <= 1e-10, label  # roundoff of the shape terms
        for name, used, free in zip(robot.fmu_names("q_final"), q_used, robot.fmu_names("free")):
            if not parameters.get(free, False):
                assert abs(used - parameters[name]) <= 1e-10, (label, name)
        return "accepted"
    finally:
        planner.free()


def test_fuzzed_parameters_are_refused_or_give_finite_outputs(servicer_planner, servicer):
    """16 seeded random parameter sets and 12 corner cases (nothing moves, gimbal lock at both
    ends, 180 degrees, T of 1e-300 and 1e9 s, t_start 1e12 s, angles of 1e6 rad, V_max of
    1e-300 and 1e300, every joint free) on the Servicer: each is refused with a proper
    message or plans finite outputs everywhere (check_refused_or_finite). Never NaN, never a
    panic."""
    rng = np.random.default_rng(20240611)
    cases = [(f"random {k}", fuzz_parameters(rng, servicer)) for k in range(16)] + edge_cases(servicer)
    found, failures = {"accepted": [], "refused": []}, []
    for label, parameters in cases:
        try:
            found[check_refused_or_finite(servicer_planner, servicer, label, parameters)].append(label)
        except AssertionError as e:
            failures.append(str(e).splitlines()[0])
    print(f"\nfuzzing: {len(found['accepted'])} accepted, {len(found['refused'])} refused: {found['refused']}")
    assert not failures, failures
    assert len(found["accepted"]) >= 3 and len(found["refused"]) >= 3, found
