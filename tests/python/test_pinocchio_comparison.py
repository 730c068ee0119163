"""The robot FMUs of `spacerobot-fmu export` against the Pinocchio reference (issue 8).

For random URDF trees (3 or 4 arms, 2 to 5 links, random axes, origins and inertias, geared
motors) and the shipped 3D example: rotor inertia 0, random piecewise-constant voltages
changed exactly at communication points (step 0.01 s), the FMU at solver.rtol 1e-12 against
Pinocchio's ABA plus the motor equations integrated at rtol 1e-12: joint angles and base
position (base CM) over 5 s agree to 1e-8 rad and 1e-8 m. Attitude, tips, rates and
currents are compared too. With rotors (J > 0) and gears: momentum and CM conservation
through the FMU's system.* outputs, and the trajectories against the reference with each
rotor a massless axisymmetric body on the joint's parent.

The exporter is `<repo>/target/release/spacerobot-fmu` (or under $CARGO_TARGET_DIR); these
tests skip only when that binary does not exist. One more case needs no exporter and runs now:
dist/SpaceRobot.fmu (the paper's planar robot, with and without its rotors) against the
reference of a URDF built from the FMU's own parameters.
"""

import re
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
from fmpy import extract, read_model_description

from conftest import DIST, export_robot
from spacerobot_fmu import Slave
from pinocchio_reference import ReferenceModel, random_schedule, simulate_robot
from robots import Robot, load_robot, write_random_robot

ROOT = Path(__file__).resolve().parents[2]
EXAMPLE_3D = ROOT / "robots" / "example3d.toml"
T_END, H = 5.0, 0.01
TOL_ANGLE, TOL_LENGTH = 1e-8, 1e-8

#: (seed, arms, links per arm, start pose): pose None = root frame at the identity pose
RANDOM_CASES = [
    (101, 3, (2, 3, 4), None),
    (102, 3, (5, 5, 2), ([0.3, -0.1, 0.2], [0.4, -0.7, 1.9])),
    (103, 4, (2, 2, 3, 5), None),
    (104, 4, (4, 3, 5, 2), ([-0.2, 0.5, -0.3], [-2.5, 0.9, -0.4])),
    (105, 3, (3, 3, 3), ([0.0, 0.0, 0.0], [1.2, 0.3, 3.0])),
    (106, 4, (5, 4, 2, 3), None),
]
#: (seed, arms, links, rotor J, TOML-locked joints)
ROTOR_CASES = [
    (201, 3, (3, 2, 4), 2e-5, ()),
    (202, 4, (2, 5, 3, 2), 1e-5, ("arm2_joint3",)),
]


def export(exporter, toml_path, out):
    return export_robot(exporter, toml_path, out, load_robot(toml_path).model)


class Fmu:
    """One FMU instance with name-based access (spacerobot_fmu.Slave)."""

    def __init__(self, fmu, unzipdir, name="robot"):
        self.slave = Slave(fmu, name, unzip_dir=extract(str(fmu), unzipdir=str(unzipdir)))
        self.vars = self.slave.variables
        self.slave.setupExperiment(startTime=0.0, stopTime=T_END)

    def has(self, name):
        return name in self.vars

    def settable(self, name):
        v = self.vars.get(name)
        return v is not None and (v.causality in ("parameter", "input") or v.initial == "exact")

    def set(self, values):
        for name, value in values.items():
            v = self.vars[name]
            if v.type == "Boolean":
                self.slave.setBoolean([v.valueReference], [bool(value)])
            elif v.type == "Integer":
                self.slave.setInteger([v.valueReference], [int(value)])
            else:
                self.slave.setReal([v.valueReference], [float(value)])

    def get(self, names):
        return np.array(self.slave.getReal([self.vars[n].valueReference for n in names]))

    def close(self):
        self.slave.terminate()
        self.slave.freeInstance()


POSE_NAMES = ["base.x", "base.y", "base.z", "base.roll", "base.pitch", "base.theta"]


def run_fmu(fmu_path, unzipdir, robot, schedule, base_cm, base_rpy, parameters=None):
    """Voltage drive at solver.rtol 1e-12, the schedule's voltages set exactly at the
    communication points, step H. Returns ({name: samples at k H, k = 0..T_END/H}, the base
    pose the FMU started from: base CM, ZYX angles)."""
    fmu = Fmu(fmu_path, unzipdir)
    required = robot.fmu_names("q") + robot.fmu_names("V") + ["base.x", "base.y", "base.z", "solver.rtol", "drive"]
    missing = [n for n in required + list(parameters or {}) if not fmu.has(n)]
    assert not missing, f"{fmu_path.name} lacks the contract's variables {missing}"
    start = dict(zip(POSE_NAMES, list(base_cm) + list(base_rpy)))
    fmu.set({"solver.rtol": 1e-12, "drive": 1, **(parameters or {})})
    fmu.set({n: v for n, v in start.items() if fmu.settable(n)})
    fmu.slave.enterInitializationMode()
    fmu.slave.exitInitializationMode()
    # the pose actually used (a planar FMU cannot set z, roll, pitch: the reference follows)
    pose = {n: (fmu.get([n])[0] if fmu.has(n) else 0.0) for n in POSE_NAMES}
    for n, v in start.items():
        if fmu.settable(n):
            assert abs(pose[n] - v) < 1e-14, f"{n} starts at {pose[n]}, set to {v}"

    q_names, volt_names = robot.fmu_names("q"), robot.fmu_names("V")
    outputs = list(q_names) + ["base.x", "base.y", "base.z"]
    optional = robot.fmu_names("dq") + robot.fmu_names("current")
    optional += [f"base.quaternion.{c}" for c in "wxyz"] + ["base.roll", "base.pitch", "base.theta"]
    optional += [f"{arm}.tip.{c}" for arm in robot.arms for c in "xyz"]
    optional += [f"system.{k}.{c}" for k in ("p", "L", "cm") for c in "xyz"]
    outputs += [n for n in optional if fmu.has(n)]
    switches = {round(t / H): v for t, v in schedule}
    n_steps = round(T_END / H)
    samples = [fmu.get(outputs)]
    for k in range(n_steps):
        if k in switches:
            fmu.set(dict(zip(volt_names, switches[k])))
        fmu.slave.doStep(k * H, H)
        samples.append(fmu.get(outputs))
    fmu.close()
    samples = np.array(samples)
    base_pose = ([pose["base.x"], pose["base.y"], pose["base.z"]], [pose["base.roll"], pose["base.pitch"], pose["base.theta"]])
    return {n: samples[:, i] for i, n in enumerate(outputs)}, base_pose


def compare(robot, fmu_out, ref):
    """{quantity: max abs error} over the communication points, for every quantity the FMU
    offers (joint angles, base CM, attitude, tips, rates, currents)."""
    errors = {}

    def err(name, a, b):
        errors[name] = float(np.abs(np.asarray(a) - np.asarray(b)).max())

    err("q", np.column_stack([fmu_out[n] for n in robot.fmu_names("q")]), ref.q)
    err("base.xyz", np.column_stack([fmu_out[f"base.{c}"] for c in "xyz"]), ref.base_cm)
    if "base.quaternion.w" in fmu_out:
        quat = np.column_stack([fmu_out[f"base.quaternion.{c}"] for c in "wxyz"])
        sign = np.sign(np.sum(quat * ref.base_quat, axis=1))[:, None]
        err("base.quaternion", quat * sign, ref.base_quat)
    angles = [n for n in ("base.roll", "base.pitch", "base.theta") if n in fmu_out]
    if angles:
        rpy = np.array([pin.rpy.matrixToRpy(pin.Quaternion(w, x, y, z).matrix()) for w, x, y, z in ref.base_quat])
        for n in angles:
            diff = fmu_out[n] - rpy[:, ("base.roll", "base.pitch", "base.theta").index(n)]
            errors[n] = float(np.abs((diff + np.pi) % (2 * np.pi) - np.pi).max())
    for c, axis in zip("xyz", range(3)):
        names = [f"{arm}.tip.{c}" for arm in robot.arms]
        if all(n in fmu_out for n in names):
            err(f"tip.{c}", np.column_stack([fmu_out[n] for n in names]), ref.tips[:, :, axis])
    if all(n in fmu_out for n in robot.fmu_names("dq")):
        err("dq", np.column_stack([fmu_out[n] for n in robot.fmu_names("dq")]), ref.dq)
    if all(n in fmu_out for n in robot.fmu_names("current")):
        err("current", np.column_stack([fmu_out[n] for n in robot.fmu_names("current")]), ref.current)
    return errors


def _report(errors):
    return ", ".join(f"{k} {v:.2e}" for k, v in errors.items())


def check_against_reference(robot, fmu_out, ref):
    errors = compare(robot, fmu_out, ref)
    print(f"{robot.model}: {_report(errors)}")
    assert np.ptp(ref.q, axis=0).max() > 0.3, "the robot should really move"
    # the requirement: joint angles and base position
    assert errors["q"] <= TOL_ANGLE and errors["base.xyz"] <= TOL_LENGTH, _report(errors)
    # the rest of the state the FMU reports, to the same precision
    assert all(v <= 1e-8 for v in errors.values()), _report(errors)


def _case_id(case):
    return f"seed{case[0]}-{case[1]}arms-" + "".join(map(str, case[2]))


@pytest.mark.parametrize("case", RANDOM_CASES, ids=_case_id)
def test_random_robot_matches_pinocchio(exporter, tmp_path, case):
    seed, arms, links, pose = case
    toml_path = write_random_robot(tmp_path / "robot", seed, arms, links, geared=True, rotor_j=0.0)
    robot = load_robot(toml_path)
    fmu = export(exporter, toml_path, tmp_path / "out")
    schedule = random_schedule(np.random.default_rng(seed), len(robot.joints), T_END, step=H)
    if pose is None:  # root frame at the identity pose: the base CM is the root's inertial origin
        pose = (ReferenceModel(robot.urdf_path, robot.motors, q0=robot.q0).base_lever, [0.0, 0.0, 0.0])
    fmu_out, (base_cm, base_rpy) = run_fmu(fmu, tmp_path / "unzip", robot, schedule, *pose)
    ref = simulate_robot(robot, schedule, T_END, np.arange(round(T_END / H) + 1) * H, base_cm=base_cm, base_rpy=base_rpy)
    check_against_reference(robot, fmu_out, ref)


def test_shipped_3d_example_matches_pinocchio(exporter, tmp_path):
    if not EXAMPLE_3D.is_file():
        pytest.skip(f"{EXAMPLE_3D} is not shipped (yet)")
    robot = load_robot(EXAMPLE_3D)
    fmu = export(exporter, EXAMPLE_3D, tmp_path / "out")
    # rotor inertia 0 (the case), in the FMU by parameter, in the reference directly
    rotor_params = {}
    for arm, chain in robot.arms.items():
        for i, j in enumerate(chain):
            robot.motors[j]["J"] = 0.0
            rotor_params[f"{arm}.motor.J[{i + 1}]"] = 0.0
    schedule = random_schedule(np.random.default_rng(3), len(robot.joints), T_END, step=H, amplitude=0.5)
    fmu_out, (base_cm, base_rpy) = run_fmu(
        fmu, tmp_path / "unzip", robot, schedule, [0.1, -0.2, 0.3], [0.2, -0.3, 0.4], parameters=rotor_params
    )
    ref = simulate_robot(robot, schedule, T_END, np.arange(round(T_END / H) + 1) * H, base_cm=base_cm, base_rpy=base_rpy)
    check_against_reference(robot, fmu_out, ref)


def _lock_in_toml(toml_path, joints):
    text = toml_path.read_text()
    for j in joints:
        text, n = re.subn(rf"(\[joint\.{re.escape(j)}\]\n)", r"\1lock = true\n", text)
        assert n == 1
    toml_path.write_text(text)


@pytest.fixture(scope="module")
def rotor_runs(exporter, tmp_path_factory):
    """The rotor cases, each run once through the FMU and the reference (rotors included)."""
    runs = {}
    for seed, arms, links, rotor_j, locks in ROTOR_CASES:
        directory = tmp_path_factory.mktemp(f"rotor{seed}")
        toml_path = write_random_robot(directory / "robot", seed, arms, links, geared=True, rotor_j=rotor_j)
        _lock_in_toml(toml_path, locks)
        robot = load_robot(toml_path)
        assert [j for j, v in robot.lock.items() if v] == list(locks)
        fmu = export(exporter, toml_path, directory / "out")
        schedule = random_schedule(np.random.default_rng(seed), len(robot.joints), T_END, step=H)
        fmu_out, (base_cm, base_rpy) = run_fmu(fmu, directory / "unzip", robot, schedule, [0.2, 0.1, -0.1], [0.5, 0.6, -0.7])
        ref = simulate_robot(robot, schedule, T_END, np.arange(round(T_END / H) + 1) * H, base_cm=base_cm, base_rpy=base_rpy)
        runs[seed] = robot, fmu_out, ref
    return runs


@pytest.mark.parametrize("seed", [c[0] for c in ROTOR_CASES])
def test_momentum_and_cm_are_conserved_with_rotors(rotor_runs, seed):
    """system.p and system.L (about the CM, rotors included) stay zero to 1e-10 of their
    natural scale (sum of m |v| and of |I w| + m |r x v| over the bodies, rotors included,
    from the reference); system.cm stays put to 1e-10 m."""
    robot, out, ref = rotor_runs[seed]
    p = np.column_stack([out[f"system.p.{c}"] for c in "xyz"])
    L = np.column_stack([out[f"system.L.{c}"] for c in "xyz"])
    cm = np.column_stack([out[f"system.cm.{c}"] for c in "xyz"])
    p_scale, l_scale = ref.p_scale.max(), ref.L_scale.max()
    print(f"{robot.model}: |p| {np.abs(p).max():.1e} of {p_scale:.3f}, |L| {np.abs(L).max():.1e} of {l_scale:.3f}, "
          f"cm drift {np.abs(cm - cm[0]).max():.1e} m")
    assert np.abs(p).max() <= 1e-10 * p_scale
    assert np.abs(L).max() <= 1e-10 * l_scale
    assert np.abs(cm - cm[0]).max() <= 1e-10
    assert np.abs(cm[0] - ref.com[0]).max() <= 1e-10  # and it is the system CM


@pytest.mark.parametrize("seed", [c[0] for c in ROTOR_CASES])
def test_rotor_robot_matches_pinocchio(rotor_runs, seed):
    """With rotors (massless, axial J, transverse J/2, spinning at N dq on the joint's
    parent) and, in one case, a joint locked in the TOML."""
    robot, out, ref = rotor_runs[seed]
    check_against_reference(robot, out, ref)


def planar_robot_from_fmu(fmu, directory):
    """The URDF of a planar FMU with the names of docs/design.md section 2 (SpaceRobot.fmu), built
    from its parameters: base CM at the base frame origin, shoulders at <arm>.mount, links
    along their x axis (length a, CM at l, inertia I times the identity), joint axes +z,
    the tip a massless fixed link at the end of link 2."""
    md = read_model_description(str(fmu))
    start = {v.name: v.start for v in md.modelVariables}
    real = lambda name: float(start[name])  # noqa: E731
    arms = [n[: -len(".mount.x")] for n in start if n.endswith(".mount.x")]
    f = lambda *v: " ".join(repr(float(x)) for x in v)  # noqa: E731

    def inertial(m, x, ixx, iyy, izz):
        return (
            f'<inertial><origin xyz="{f(x, 0, 0)}" rpy="0 0 0"/><mass value="{m!r}"/>'
            f'<inertia ixx="{ixx!r}" ixy="0" ixz="0" iyy="{iyy!r}" iyz="0" izz="{izz!r}"/></inertial>'
        )

    urdf = ['<robot name="planar">']
    urdf.append(f'<link name="base">{inertial(real("base.m"), 0.0, *(real(f"base.I.{c}") for c in ("xx", "yy", "zz")))}</link>')
    chains, motors, q0 = {}, {}, {}
    for arm in arms:
        parent, origin, chains[arm], i = "base", (real(f"{arm}.mount.x"), real(f"{arm}.mount.y"), 0.0), [], 1
        while f"{arm}.m[{i}]" in start:
            joint, link = f"{arm}_joint{i}", f"{arm}_link{i}"
            urdf.append(
                f'<joint name="{joint}" type="continuous"><parent link="{parent}"/><child link="{link}"/>'
                f'<origin xyz="{f(*origin)}" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>'
            )
            inertia = real(f"{arm}.I[{i}]")
            urdf.append(f'<link name="{link}">{inertial(real(f"{arm}.m[{i}]"), real(f"{arm}.l[{i}]"), inertia, inertia, inertia)}</link>')
            chains[arm].append(joint)
            motors[joint] = {k: real(f"{arm}.motor.{k}[{i}]") for k in ("J", "b", "K", "R", "L", "N")}
            q0[joint] = real(f"{arm}.q[{i}]")
            parent, origin, i = link, (real(f"{arm}.a[{i}]"), 0.0, 0.0), i + 1
        urdf.append(
            f'<joint name="{arm}_tip_joint" type="fixed"><parent link="{parent}"/><child link="{arm}_tip"/>'
            f'<origin xyz="{f(*origin)}" rpy="0 0 0"/></joint><link name="{arm}_tip"/>'
        )
    urdf.append("</robot>")
    directory.mkdir(parents=True, exist_ok=True)
    urdf_path = directory / "planar.urdf"
    urdf_path.write_text("\n".join(urdf))
    lock = {j: False for j in motors}
    return Robot(md.coSimulation.modelIdentifier, directory / "none.toml", urdf_path, chains, motors, q0, lock, {a: f"{a}_tip" for a in arms})


@pytest.mark.parametrize("rotor", ["rotors", "no-rotors"])
def test_paper_space_robot_fmu_matches_pinocchio(tmp_path, rotor):
    """dist/SpaceRobot.fmu (the paper's planar robot, Table 1 motors with their rotors, or
    rotor inertia 0) against the reference of its URDF: this needs no exporter."""
    fmu = DIST / "SpaceRobot.fmu"
    if not fmu.is_file():
        pytest.fail(f"{fmu} is missing: run `make fmus` first")
    robot = planar_robot_from_fmu(fmu, tmp_path / "robot")
    parameters = {}
    if rotor == "no-rotors":
        for arm, chain in robot.arms.items():
            for i, j in enumerate(chain):
                robot.motors[j]["J"] = 0.0
                parameters[f"{arm}.motor.J[{i + 1}]"] = 0.0
    schedule = random_schedule(np.random.default_rng(8), len(robot.joints), T_END, step=H, amplitude=0.5)
    fmu_out, (base_cm, base_rpy) = run_fmu(fmu, tmp_path / "unzip", robot, schedule, [0.1, -0.2, 0.0], [0.0, 0.0, 0.3], parameters)
    ref = simulate_robot(robot, schedule, T_END, np.arange(round(T_END / H) + 1) * H, base_cm=base_cm, base_rpy=base_rpy)
    check_against_reference(robot, fmu_out, ref)
