"""Tests of the trusted side: the random robot generator and the Pinocchio reference
(pinocchio_reference.py) against independent computations and exact solutions. These need no
FMU."""

import math
import tomllib
import xml.etree.ElementTree as ET

import numpy as np
import pinocchio as pin
import pytest
from scipy.linalg import expm

from pinocchio_reference import (
    ReferenceModel,
    quat_to_matrix,
    random_schedule,
    rpy_to_quat_xyzw,
    simulate_reference,
    simulate_robot,
)
from robots import MOTOR_KEYS, load_robot, random_robot, write_random_robot, write_robot

# ----------------------------------------------------------------------------- helpers


def rpy_matrix(rpy):
    r, p, y = rpy
    rx = np.array([[1, 0, 0], [0, math.cos(r), -math.sin(r)], [0, math.sin(r), math.cos(r)]])
    ry = np.array([[math.cos(p), 0, math.sin(p)], [0, 1, 0], [-math.sin(p), 0, math.cos(p)]])
    rz = np.array([[math.cos(y), -math.sin(y), 0], [math.sin(y), math.cos(y), 0], [0, 0, 1]])
    return rz @ ry @ rx


def axis_angle(axis, angle):
    a = np.asarray(axis) / np.linalg.norm(axis)
    k = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * k @ k


def _floats(text):
    return np.array([float(x) for x in text.split()])


class NumpyUrdf:
    """An independent reading of a URDF (no Pinocchio): rigid bodies with their inertial
    frames, joints with origin and axis; forward kinematics by plain rotation matrices."""

    def __init__(self, path):
        root = ET.parse(path).getroot()
        self.links = {}
        for link in root.findall("link"):
            inertial = link.find("inertial")
            if inertial is None:
                self.links[link.get("name")] = None
                continue
            origin = inertial.find("origin")
            i = {k: float(v) for k, v in inertial.find("inertia").attrib.items()}
            tensor = np.array(
                [[i["ixx"], i["ixy"], i["ixz"]], [i["ixy"], i["iyy"], i["iyz"]], [i["ixz"], i["iyz"], i["izz"]]]
            )
            self.links[link.get("name")] = (
                float(inertial.find("mass").get("value")),
                _floats(origin.get("xyz")),
                rpy_matrix(_floats(origin.get("rpy"))),
                tensor,
            )
        self.joints = {}
        for j in root.findall("joint"):
            origin = j.find("origin")
            axis = j.find("axis")
            self.joints[j.get("name")] = dict(
                type=j.get("type"),
                parent=j.find("parent").get("link"),
                child=j.find("child").get("link"),
                xyz=_floats(origin.get("xyz")),
                rot=rpy_matrix(_floats(origin.get("rpy", "0 0 0"))),
                axis=None if axis is None else _floats(axis.get("xyz")) / np.linalg.norm(_floats(axis.get("xyz"))),
            )
        children = {j["child"] for j in self.joints.values()}
        (self.root,) = [name for name in self.links if name not in children]

    def poses(self, base_p, base_r, angles):
        """{link: (R, p)} in the inertial frame; `angles` {joint: angle} for moving joints."""
        poses = {self.root: (base_r, np.asarray(base_p))}
        pending = list(self.joints.items())
        while pending:
            rest = []
            for name, j in pending:
                if j["parent"] not in poses:
                    rest.append((name, j))
                    continue
                r, p = poses[j["parent"]]
                rc = r @ j["rot"]
                if j["type"] != "fixed":
                    rc = rc @ axis_angle(j["axis"], angles[name])
                poses[j["child"]] = (rc, p + r @ j["xyz"])
            pending = rest
        return poses

    def bodies(self, poses):
        """[(link, m, CM, inertia about the CM)] in the inertial frame."""
        out = []
        for name, spec in self.links.items():
            if spec is None:
                continue
            m, xyz, r_in, tensor = spec
            r, p = poses[name]
            ri = r @ r_in
            out.append((name, m, p + r @ xyz, ri @ tensor @ ri.T))
        return out


def random_state(ref, rng, wide=True):
    """A random state vector y of a ReferenceModel (angles beyond +-pi when `wide`)."""
    n, nf = len(ref.names), ref.nf
    quat = rng.normal(size=4)
    quat /= np.linalg.norm(quat)
    span = 6.0 if wide else 1.0
    return np.concatenate(
        [rng.uniform(-1, 1, 3), quat, rng.uniform(-span, span, nf), rng.normal(size=6 + nf), rng.normal(size=n)]
    )


@pytest.fixture(scope="module")
def robot_dir(tmp_path_factory):
    return tmp_path_factory.mktemp("robots")


def _robot(robot_dir, seed, arms, links, **kw):
    return load_robot(write_random_robot(robot_dir / f"s{seed}", seed, arms, links, **kw))


# ----------------------------------------------------------------------------- generator


def test_generator_is_deterministic():
    a = random_robot(11, 3, (2, 3, 5), geared=True, rotor_j=1e-5)
    assert a == random_robot(11, 3, (2, 3, 5), geared=True, rotor_j=1e-5)
    assert a[0] != random_robot(12, 3, (2, 3, 5))[0]
    assert random_robot(11, 4, 2)[0] != random_robot(11, 3, 2)[0]


@pytest.mark.parametrize("seed,arms,links,geared", [(1, 3, (2, 3, 5), True), (2, 4, 4, False), (3, 4, (5, 2, 3, 4), True)])
def test_generated_robots_follow_the_format(robot_dir, seed, arms, links, geared):
    urdf_text, toml_text = random_robot(seed, arms, links, geared=geared, rotor_j=2e-5)
    path = write_robot(robot_dir / f"fmt{seed}", urdf_text, toml_text)
    doc = tomllib.loads(toml_text)
    assert set(doc) == {"model", "urdf", "description", "arms", "motor", "joint"}
    assert doc["model"].isidentifier()
    assert set(doc["motor"]) == set(MOTOR_KEYS) and doc["motor"]["J"] == 2e-5
    robot = load_robot(path)
    counts = [links] * arms if isinstance(links, int) else list(links)
    assert sorted(robot.arms) == [f"arm{a + 1}" for a in range(arms)]
    assert list(robot.arms) != sorted(robot.arms)  # [arms] order is not the name order
    assert [len(robot.arms[f"arm{a + 1}"]) for a in range(arms)] == counts
    file_arms = [j.get("name")[:4] for j in ET.fromstring(urdf_text).findall("joint") if j.get("name").endswith("_joint1")]
    assert file_arms != list(robot.arms)  # nor the file's order
    urdf = NumpyUrdf(robot.urdf_path)
    assert urdf.root == "base"
    assert 2.0 <= urdf.links["base"][0] <= 10.0
    assert np.linalg.norm(urdf.links["base"][1]) > 0.01  # inertial origin offset from the link frame
    types = {urdf.joints[j]["type"] for j in robot.joints}
    assert types == {"revolute", "continuous"}
    for j in robot.joints:
        spec = urdf.joints[j]
        assert abs(np.linalg.norm(_floats(ET.fromstring(urdf_text).find(f"joint[@name='{j}']/axis").get("xyz"))) - 1) < 1e-15
        assert np.abs(spec["axis"]).min() >= 0.15  # off every coordinate axis and plane
        assert np.abs(spec["xyz"]).max() <= 0.4
        m, xyz, r_in, tensor = urdf.links[spec["child"]]
        assert 0.2 <= m <= 2.0 and np.linalg.norm(xyz) > 0
        assert not np.allclose(r_in, np.eye(3))
        moments = np.linalg.eigvalsh(tensor)
        assert moments.min() > 0 and moments[0] + moments[1] > moments[2] * (1 + 1e-6)
        assert np.abs(tensor - np.diag(np.diag(tensor))).max() > 1e-6  # products of inertia
        assert -1 <= robot.q0[j] <= 1
        n_gear = robot.motors[j]["N"]
        assert (1.0 <= n_gear <= 50.0) if geared else n_gear == 1.0
        assert robot.motors[j]["J"] == 2e-5
    tips = [robot.tips[a] for a in robot.arms]
    kinds = {None if t is None else (urdf.links[t] is not None) for t in tips}
    assert kinds == {None, True, False}  # no tip, a massive tip, a massless tip


# ----------------------------------------------------------------------------- model reading


@pytest.mark.parametrize("rotor_j", [0.0, 3e-4])
def test_pinocchio_reads_the_urdf_like_an_independent_parser(robot_dir, rotor_j):
    """CM, centroidal inertia, kinetic energy and momentum of Pinocchio's model (rotors
    included) against plain numpy forward kinematics of the URDF text, at random states with
    continuous joints beyond +-pi; velocities by central differences along pin.integrate."""
    robot = _robot(robot_dir, 21, 3, (2, 4, 3), rotor_j=rotor_j)
    ref = ReferenceModel(robot.urdf_path, robot.motors, q0=robot.q0)
    urdf = NumpyUrdf(robot.urdf_path)
    model, data = ref.model, ref.data
    rng = np.random.default_rng(5)
    for _ in range(3):
        y = random_state(ref, rng)
        q = ref.configuration(y)
        v, _ = ref.split(y)
        v_full = ref.T @ v
        angles = dict(zip(ref.names, y[7 : 7 + ref.nf]))

        def bodies_at(s):
            qs = pin.integrate(model, q, s * v_full)
            rs = quat_to_matrix(qs[3:7])
            a = {j: angles[j] + s * v[6 + k] for k, j in enumerate(ref.names)}
            return urdf.poses(qs[0:3], rs, a)

        poses = bodies_at(0.0)
        bodies = urdf.bodies(poses)
        mass = sum(b[1] for b in bodies)
        com = sum(b[1] * b[2] for b in bodies) / mass
        assert np.abs(pin.centerOfMass(model, data, q) - com).max() < 1e-14
        assert abs(pin.computeTotalMass(model) - mass) < 1e-13
        inertia = sum(b[3] + b[1] * (np.dot(b[2] - com, b[2] - com) * np.eye(3) - np.outer(b[2] - com, b[2] - com)) for b in bodies)
        # the rotors: massless, axial J, transverse J/2 on the joint's parent
        rotor_axes = {j: poses[urdf.joints[j]["parent"]][0] @ urdf.joints[j]["rot"] @ urdf.joints[j]["axis"] for j in ref.names}
        for j in ref.names:
            a = rotor_axes[j]
            inertia = inertia + 0.5 * robot.motors[j]["J"] * (np.eye(3) + np.outer(a, a))
        pin.ccrba(model, data, q, v_full)
        assert np.abs(data.Ig.inertia - inertia).max() < 1e-13 * np.abs(inertia).max()

        h = 1e-5
        plus, minus = bodies_at(h), bodies_at(-h)
        ke, p_lin, l_cm = 0.0, np.zeros(3), np.zeros(3)
        omegas = {}
        for link in plus:
            rp, pp = plus[link]
            rm, pm = minus[link]
            omegas[link] = pin.log3(rp @ rm.T) / (2 * h)
        for name, m, c, tensor in bodies:
            spec = urdf.links[name]
            cp = plus[name][1] + plus[name][0] @ spec[1]
            cm = minus[name][1] + minus[name][0] @ spec[1]
            vc = (cp - cm) / (2 * h)
            w = omegas[name]
            ke += 0.5 * m * vc @ vc + 0.5 * w @ tensor @ w
            p_lin += m * vc
            l_cm += tensor @ w + m * np.cross(c - com, vc)
        for k, j in enumerate(ref.names):
            a = rotor_axes[j]
            w = omegas[urdf.joints[j]["parent"]] + a * robot.motors[j]["N"] * v[6 + k]
            i_rotor = 0.5 * robot.motors[j]["J"] * (np.eye(3) + np.outer(a, a))
            ke += 0.5 * w @ i_rotor @ w
            l_cm += i_rotor @ w
        pin_ke = pin.computeKineticEnergy(model, data, q, v_full)
        assert abs(pin_ke - ke) < 1e-8 * ke
        obs = ref.observe(y)
        scale = np.abs(p_lin).max() + np.abs(l_cm).max()
        assert np.abs(obs["p"] - p_lin).max() < 1e-8 * scale
        assert np.abs(obs["L"] - l_cm).max() < 1e-8 * scale
        assert abs(obs["energy"] - ke) < 1e-8 * ke
        # the base CM and the tips as the contract defines them
        rb, pb = poses["base"]
        assert np.abs(obs["base_cm"] - (pb + rb @ urdf.links["base"][1])).max() < 1e-14
        for tip, frame in zip(obs["tips"], robot.tip_frames()):
            assert np.abs(tip - poses[frame][1]).max() < 1e-14


def test_joint_axes_and_order(robot_dir):
    robot = _robot(robot_dir, 22, 4, (3, 2, 2, 4))
    ref = ReferenceModel(robot.urdf_path, robot.motors, q0=robot.q0)
    urdf = NumpyUrdf(robot.urdf_path)
    assert ref.names == robot.joints
    counts = dict(zip(("arm1", "arm2", "arm3", "arm4"), (3, 2, 2, 4)))
    assert robot.joints == [f"{arm}_joint{i}" for arm in robot.arms for i in range(1, counts[arm] + 1)]
    assert robot.fmu_names("q")[0] == f"{next(iter(robot.arms))}.q[1]"
    # the FMU order is not Pinocchio's: the state's velocity is mapped by joint name
    assert list(ref.iv) != sorted(ref.iv)
    for j, axis in zip(ref.names, ref.axes):
        assert np.abs(axis - urdf.joints[j]["axis"]).max() < 1e-15
    y = random_state(ref, np.random.default_rng(2))
    q = ref.configuration(y)
    for f, j in enumerate(ref.names):
        jid = ref.model.getJointId(j)
        iq = ref.model.idx_qs[jid]
        if urdf.joints[j]["type"] == "continuous":
            assert ref.model.nqs[jid] == 2
            assert q[iq] == math.cos(y[7 + f]) and q[iq + 1] == math.sin(y[7 + f])
        else:
            assert ref.model.nqs[jid] == 1 and q[iq] == y[7 + f]


def test_base_cm_is_the_centre_of_mass_of_the_base_alone(robot_dir):
    robot = _robot(robot_dir, 23, 3, 3)
    ref = ReferenceModel(robot.urdf_path, robot.motors, q0=robot.q0)
    y = random_state(ref, np.random.default_rng(3))
    massless = ref.model.copy()
    for j in range(2, massless.njoints):
        massless.inertias[j] = pin.Inertia.Zero()
    com = pin.centerOfMass(massless, massless.createData(), ref.configuration(y))
    assert np.abs(ref.observe(y)["base_cm"] - com).max() < 1e-15
    assert np.abs(com - ref.observe(y)["com"]).max() > 1e-3  # the arms do move the system CM


# ----------------------------------------------------------------------------- dynamics


def test_aba_agrees_with_crba_and_rnea(robot_dir):
    robot = _robot(robot_dir, 24, 4, 5)
    ref = ReferenceModel(robot.urdf_path, robot.motors, q0=robot.q0)
    model, data = ref.model, ref.data
    rng = np.random.default_rng(4)
    worst = 0.0
    for _ in range(20):
        y = random_state(ref, rng)
        q = ref.configuration(y)
        v, _ = ref.split(y)
        tau = np.concatenate([np.zeros(6), rng.normal(size=ref.nf)])
        a = pin.aba(model, data, q, v, tau)
        mass = pin.crba(model, data, q)
        mass = np.triu(mass) + np.triu(mass, 1).T
        a2 = np.linalg.solve(mass, tau - pin.rnea(model, data, q, v, np.zeros(model.nv)))
        worst = max(worst, np.abs(a - a2).max() / np.abs(a2).max())
        # the reduced (rotor) path of ReferenceModel.acceleration is the same solve
        assert np.abs(mass @ a + pin.nle(model, data, q, v) - tau).max() < 1e-11 * np.abs(tau).max()
    assert worst < 1e-12


@pytest.mark.parametrize("rotor_j", [0.0, 1e-4])
def test_reference_acceleration_in_fmu_order(robot_dir, rotor_j):
    """ReferenceModel.acceleration (ABA, or the gear-reduced CRBA with rotors), whose
    velocities are in FMU order, against the mass matrix and bias of the joint-space
    equations built here in Pinocchio's order and permuted by joint name."""
    robot = _robot(robot_dir, 30, 4, (2, 3, 2, 3), rotor_j=rotor_j)
    ref = ReferenceModel(robot.urdf_path, robot.motors, q0=robot.q0)
    model, data = ref.model, ref.data
    rng = np.random.default_rng(30)
    for _ in range(5):
        y = random_state(ref, rng)
        q = ref.configuration(y)
        v, _ = ref.split(y)
        tau = rng.normal(size=ref.nf)
        # velocity of every Pinocchio DOF, rotors at N times their joint's rate
        v_pin = np.zeros(model.nv)
        v_pin[0:6] = v[0:6]
        for f, j in enumerate(ref.names):
            v_pin[model.idx_vs[model.getJointId(j)]] = v[6 + f]
            if rotor_j:
                v_pin[model.idx_vs[model.getJointId(f"rotor_{j}")]] = robot.motors[j]["N"] * v[6 + f]
        assert np.array_equal(v_pin, ref.T @ v)
        a = ref.acceleration(q, v, tau)
        # check: the reduced equations T^T (M T a + C) = (0, tau), T from the names
        mass = pin.crba(model, data, q)
        mass = np.triu(mass) + np.triu(mass, 1).T
        bias = pin.nle(model, data, q, v_pin)
        a_pin = np.zeros(model.nv)
        a_pin[0:6] = a[0:6]
        for f, j in enumerate(ref.names):
            a_pin[model.idx_vs[model.getJointId(j)]] = a[6 + f]
            if rotor_j:
                a_pin[model.idx_vs[model.getJointId(f"rotor_{j}")]] = robot.motors[j]["N"] * a[6 + f]
        residual = mass @ a_pin + bias
        assert np.abs(residual[0:6]).max() < 1e-11 * np.abs(tau).max()
        for f, j in enumerate(ref.names):
            r = residual[model.idx_vs[model.getJointId(j)]]
            if rotor_j:
                r += robot.motors[j]["N"] * residual[model.idx_vs[model.getJointId(f"rotor_{j}")]]
            assert abs(r - tau[f]) < 1e-11 * np.abs(tau).max()


def test_configuration_rates_match_pin_integrate(robot_dir):
    """p' = R v_lin, quat' = q (x) (omega, 0) / 2: the derivative of pin.integrate(q, s v)."""
    robot = _robot(robot_dir, 25, 3, 2)
    ref = ReferenceModel(robot.urdf_path, robot.motors, q0=robot.q0)
    rng = np.random.default_rng(6)
    for _ in range(5):
        y = random_state(ref, rng)
        q = ref.configuration(y)
        v, _ = ref.split(y)
        dy = ref.rhs(0.0, y, np.zeros(len(ref.names)), False)
        h = 1e-6
        qp = pin.integrate(ref.model, q, h * v)
        qm = pin.integrate(ref.model, q, -h * v)
        assert np.abs((qp[0:7] - qm[0:7]) / (2 * h) - dy[0:7]).max() < 1e-8
        assert abs(dy[3:7] @ y[3:7]) < 1e-15  # the quaternion's norm is invariant


def test_momentum_and_cm_are_conserved(robot_dir):
    """A random robot under random voltages from a random pose: linear momentum and angular
    momentum about the CM stay zero, the CM stays put; the quaternion stays normalized."""
    robot = _robot(robot_dir, 26, 4, (2, 5, 3, 4))
    rng = np.random.default_rng(26)
    schedule = random_schedule(rng, len(robot.joints), 3.0)
    t = np.arange(31) * 0.1
    res = simulate_robot(robot, schedule, 3.0, t, base_cm=[0.3, -0.2, 0.1], base_rpy=[0.4, -0.9, 2.5])
    assert np.ptp(res.q, axis=0).max() > 0.5  # it really moves
    assert np.abs(res.base_cm[0] - [0.3, -0.2, 0.1]).max() < 1e-15
    assert np.abs(res.base_cm - res.base_cm[0]).max() > 1e-3
    assert np.abs(res.p).max() < 1e-12 * res.p_scale.max()
    assert np.abs(res.L).max() < 1e-12 * res.L_scale.max()
    assert np.abs(res.com - res.com[0]).max() < 1e-13
    assert res.quat_norm_error < 1e-13
    print(f"|p| {np.abs(res.p).max():.1e} of {res.p_scale.max():.2f}, |L| {np.abs(res.L).max():.1e} "
          f"of {res.L_scale.max():.2f}, cm {np.abs(res.com - res.com[0]).max():.1e} m")


@pytest.mark.parametrize("rotor_j", [0.0, 1e-5])
def test_energy_balance_closes(robot_dir, rotor_j):
    """work in = kinetic + magnetic energy + resistive and viscous losses (the integrals are
    part of the integrated state)."""
    robot = _robot(robot_dir, 27, 3, (3, 4, 2), rotor_j=rotor_j)
    for j in robot.joints[::2]:
        robot.motors[j]["b"] = 2e-4  # viscous loss on some joints (b = 0 on none is also fine)
    rng = np.random.default_rng(27)
    res = simulate_robot(robot, random_schedule(rng, len(robot.joints), 3.0), 3.0, np.arange(31) * 0.1)
    balance = res.work_in - res.energy - res.magnetic - res.loss_r - res.loss_b
    scale = np.abs(res.work_in).max()
    assert res.energy.max() > 1e-3 * scale and res.loss_b.max() > 1e-6 * scale
    assert np.abs(balance).max() < 1e-10 * scale
    print(f"energy balance {np.abs(balance).max():.1e} of {scale:.2f} J")


def _fixed_urdf(robot, locked, path, rotors=True):
    """The robot's URDF with the `locked` joints fixed at q0; with `rotors` each one's rotor
    (massless, inertia (J/2)(E + a a^T) in the joint frame) as a fixed massless link on the
    joint's parent, where a locked rotor sits (Pinocchio merges fixed links into their parent)."""
    tree = ET.parse(robot.urdf_path)
    root = tree.getroot()
    for j in locked:
        node = root.find(f"joint[@name='{j}']")
        origin = node.find("origin")
        axis = _floats(node.find("axis").get("xyz"))
        axis /= np.linalg.norm(axis)
        jm = robot.motors[j]["J"]
        if rotors and jm != 0.0:
            parent = node.find("parent").get("link")
            inertia = 0.5 * jm * (np.eye(3) + np.outer(axis, axis))
            root.append(ET.fromstring(
                f'<link name="rotor_of_{j}"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0"/>'
                f"{_inertia_xml(inertia)}</inertial></link>"
            ))
            root.append(ET.fromstring(
                f'<joint name="rotor_of_{j}_joint" type="fixed"><parent link="{parent}"/><child link="rotor_of_{j}"/>'
                f'<origin xyz="{origin.get("xyz")}" rpy="{origin.get("rpy", "0 0 0")}"/></joint>'
            ))
        rot = rpy_matrix(_floats(origin.get("rpy"))) @ axis_angle(axis, robot.q0[j])
        origin.set("rpy", " ".join(repr(float(x)) for x in pin.rpy.matrixToRpy(rot)))
        node.set("type", "fixed")
        for tag in ("axis", "limit"):
            if node.find(tag) is not None:
                node.remove(node.find(tag))
    tree.write(path)
    return path


def _without(robot, locked):
    """Motors and q0 of the joints not in `locked`, FMU order, and their indices."""
    keep = [k for k, j in enumerate(robot.joints) if j not in locked]
    motors = {robot.joints[k]: robot.motors[robot.joints[k]] for k in keep}
    return motors, [robot.q0[robot.joints[k]] for k in keep], keep


def test_locked_joint_is_a_fixed_joint(robot_dir, tmp_path):
    """A locked joint behaves exactly as the URDF with that joint fixed at q0."""
    robot = _robot(robot_dir, 28, 3, (3, 2, 3))
    locked = ["arm1_joint2", "arm3_joint1"]
    for j in locked:
        robot.lock[j] = True
    fixed_urdf = _fixed_urdf(robot, locked, tmp_path / "fixed.urdf")
    rng = np.random.default_rng(28)
    schedule = random_schedule(rng, len(robot.joints), 2.0)
    t = np.arange(21) * 0.1
    res = simulate_robot(robot, schedule, 2.0, t)
    motors, q0, keep = _without(robot, locked)
    schedule2 = [(ts, np.asarray(v)[keep]) for ts, v in schedule]
    res2 = simulate_reference(fixed_urdf, motors, q0, schedule2, 2.0, sample_times=t)
    for k, j in enumerate(robot.joints):
        if j in locked:
            assert np.all(res.q[:, k] == robot.q0[j])
    assert np.abs(res.q[:, keep] - res2.q).max() < 1e-11
    # the root link moves the same; its CM is not the fixed version's base CM (a URDF fixed
    # child of the base is part of the base body, a locked joint's link is not)
    assert np.abs(res.base_origin - res2.base_origin).max() < 1e-11
    assert np.abs(res.base_quat - res2.base_quat).max() < 1e-11
    assert np.abs(res.com - res2.com).max() < 1e-11
    assert np.ptp(res.q[:, keep], axis=0).max() > 0.3


def test_locked_joints_with_rotors_are_fixed_joints(robot_dir, tmp_path):
    """With rotors and gears, locked joints (a revolute one inside an arm, a continuous one
    at an arm's end) are constraints of the full model (rate and acceleration zero, the
    rotor at rest on the joint's parent): the right-hand side at random states equals, to
    1e-12, that of the URDF with the joints fixed at q0 and their rotors as fixed massless
    links on the parents, and so do momentum, energy, CMs and tips. Over a trajectory the
    locked angles stay at q0, the trajectories agree to 1e-12 and momentum stays zero."""
    robot = _robot(robot_dir, 33, 3, (3, 2, 4), rotor_j=3e-4)
    locked = ["arm3_joint2", "arm2_joint2"]
    kinds = {ET.parse(robot.urdf_path).getroot().find(f"joint[@name='{j}']").get("type") for j in locked}
    assert kinds == {"revolute", "continuous"}
    for j in locked:
        robot.lock[j] = True
    ref = ReferenceModel(robot.urdf_path, robot.motors, locks=robot.lock, q0=robot.q0, tip_frames=robot.tip_frames())
    assert ref.nf == len(robot.joints) - 2 and ref.model.nv == 6 + 2 * len(robot.joints)  # every joint and rotor kept
    motors, q0, keep = _without(robot, locked)
    fixed = ReferenceModel(_fixed_urdf(robot, locked, tmp_path / "fixed.urdf"), motors, q0=q0, tip_frames=robot.tip_frames())
    bare = ReferenceModel(_fixed_urdf(robot, locked, tmp_path / "bare.urdf", rotors=False), motors, q0=q0)
    assert fixed.names == [ref.names[k] for k in ref.free]
    n, nf = len(robot.joints), ref.nf
    rng = np.random.default_rng(33)
    for _ in range(5):
        y = random_state(ref, rng)
        y_fixed = np.concatenate([y[: 13 + 2 * nf], y[13 + 2 * nf :][keep]])
        volts = rng.normal(size=n)
        dy = ref.rhs(0.0, y, volts, False)
        dy_fixed = fixed.rhs(0.0, y_fixed, volts[keep], False)
        dy_bare = bare.rhs(0.0, y_fixed, volts[keep], False)
        dv, dv_fixed = dy[7 + nf : 13 + 2 * nf], dy_fixed[7 + nf : 13 + 2 * nf]
        assert np.abs(dv - dv_fixed).max() < 1e-12 * np.abs(dv_fixed).max()
        assert np.abs(dy[: 13 + 2 * nf] - dy_fixed[: 13 + 2 * nf]).max() < 1e-12 * np.abs(dy_fixed).max()
        assert np.abs(dy[13 + 2 * nf :][keep] - dy_fixed[13 + 2 * nf :]).max() < 1e-12 * np.abs(dy_fixed).max()
        # the locked rotors' inertia matters at this precision
        assert np.abs(dy_bare[7 + nf : 13 + 2 * nf] - dv_fixed).max() > 1e-6 * np.abs(dv_fixed).max()
        obs, obs_fixed = ref.observe(y), fixed.observe(y_fixed)
        assert np.array_equal(obs["q"][[robot.joints.index(j) for j in locked]], [robot.q0[j] for j in locked])
        assert np.all(obs["dq"][[robot.joints.index(j) for j in locked]] == 0.0)
        for key in ("p", "L", "energy", "com", "base_cm", "base_origin", "tips", "tip_velocity"):
            scale = max(1.0, np.abs(obs_fixed[key]).max())
            assert np.abs(obs[key] - obs_fixed[key]).max() < 1e-12 * scale, key

    schedule = random_schedule(rng, n, 2.0)
    t = np.arange(21) * 0.1
    pose = dict(base_cm=[0.1, -0.3, 0.2], base_rpy=[-0.6, 0.4, 1.3])
    res = simulate_robot(robot, schedule, 2.0, t, **pose)
    res_fixed = simulate_reference(
        tmp_path / "fixed.urdf", motors, q0, [(ts, np.asarray(v)[keep]) for ts, v in schedule], 2.0, sample_times=t,
        tip_frames=robot.tip_frames(), **pose,
    )
    for j in locked:
        k = robot.joints.index(j)
        assert np.all(res.q[:, k] == robot.q0[j]) and np.all(res.dq[:, k] == 0.0)
    assert np.ptp(res.q[:, keep], axis=0).max() > 0.3
    assert np.abs(res.q[:, keep] - res_fixed.q).max() < 1e-12
    assert np.abs(res.dq[:, keep] - res_fixed.dq).max() < 1e-12
    for key in ("base_cm", "base_quat", "com", "tips"):
        assert np.abs(getattr(res, key) - getattr(res_fixed, key)).max() < 1e-12, key
    assert np.abs(res.p).max() < 1e-12 * res.p_scale.max()
    assert np.abs(res.L).max() < 1e-12 * res.L_scale.max()
    assert np.abs(res.com - res.com[0]).max() < 1e-13
    print(f"locked vs fixed: q {np.abs(res.q[:, keep] - res_fixed.q).max():.1e} rad, "
          f"|p| {np.abs(res.p).max():.1e} of {res.p_scale.max():.2f}, |L| {np.abs(res.L).max():.1e} of {res.L_scale.max():.2f}")


def test_integration_has_converged(robot_dir):
    """rtol 1e-12 against rtol 1e-14 with steps of at most 1 ms, and against Radau."""
    robot = _robot(robot_dir, 29, 3, (2, 3, 2), rotor_j=1e-5)
    rng = np.random.default_rng(29)
    schedule = random_schedule(rng, len(robot.joints), 1.0, segment=(0.1, 0.3))
    t = np.arange(11) * 0.1
    pose = dict(base_cm=[0.1, 0.2, 0.3], base_rpy=[1.0, 0.2, -0.3])
    a = simulate_robot(robot, schedule, 1.0, t, **pose)
    b = simulate_robot(robot, schedule, 1.0, t, rtol=2.3e-14, atol=1e-14, max_step=1e-3, **pose)
    c = simulate_robot(robot, schedule, 1.0, t, method="Radau", with_energy=False, **pose)
    for other, tol in ((b, 1e-12), (c, 1e-11)):
        assert np.abs(a.q - other.q).max() < tol
        assert np.abs(a.base_cm - other.base_cm).max() < tol
        assert np.abs(a.base_quat - other.base_quat).max() < tol


# ----------------------------------------------------------------------------- exact solution


def _frame_with_third_axis(axis, rng):
    """A rotation matrix whose third column is `axis`."""
    a = axis / np.linalg.norm(axis)
    t = rng.normal(size=3)
    e1 = t - (t @ a) * a
    e1 /= np.linalg.norm(e1)
    return np.column_stack([e1, np.cross(a, e1), a])


def _inertia_xml(tensor):
    i = [[float(x) for x in row] for row in tensor]
    return (
        f'<inertia ixx="{i[0][0]!r}" ixy="{i[0][1]!r}" ixz="{i[0][2]!r}" '
        f'iyy="{i[1][1]!r}" iyz="{i[1][2]!r}" izz="{i[2][2]!r}"/>'
    )


def coaxial_robot(rng):
    """A base and one link whose joint axis passes through both CMs and is a principal axis
    of both central inertias (every frame and tensor otherwise random): the motion is a pure
    rotation of both bodies about that fixed axis. Returns (urdf, I_base, I_link) with the
    moments of inertia about the axis."""
    u = rng.normal(size=3)
    u /= np.linalg.norm(u)
    c_b = rng.uniform(-0.2, 0.2, 3)
    rpy_b = rng.uniform(-1, 1, 3)
    s = rng.uniform(0.05, 0.2, 3) ** 2 * 5.0
    moments_b = np.array([s[1] + s[2], s[0] + s[2], s[0] + s[1]])
    qb = _frame_with_third_axis(u, rng)
    ib_base = qb @ np.diag(moments_b) @ qb.T
    rb = rpy_matrix(rpy_b)
    ib_local = rb.T @ ib_base @ rb
    rpy_j = rng.uniform(-1, 1, 3)
    rj = rpy_matrix(rpy_j)
    a_j = rj.T @ u
    xyz_j = c_b + 0.37 * u
    s = rng.uniform(0.03, 0.1, 3) ** 2 * 0.8
    moments_l = np.array([s[1] + s[2], s[0] + s[2], s[0] + s[1]])
    ql = _frame_with_third_axis(a_j, rng)
    il_joint = ql @ np.diag(moments_l) @ ql.T
    rpy_l = rng.uniform(-1, 1, 3)
    rl = rpy_matrix(rpy_l)
    il_local = rl.T @ il_joint @ rl
    f = lambda v: " ".join(repr(float(x)) for x in v)  # noqa: E731
    urdf = f"""<robot name="coaxial">
  <link name="base"><inertial><origin xyz="{f(c_b)}" rpy="{f(rpy_b)}"/><mass value="5.0"/>{_inertia_xml(ib_local)}</inertial></link>
  <joint name="j" type="continuous"><parent link="base"/><child link="l"/>
    <origin xyz="{f(xyz_j)}" rpy="{f(rpy_j)}"/><axis xyz="{f(a_j)}"/></joint>
  <link name="l"><inertial><origin xyz="{f(0.21 * a_j)}" rpy="{f(rpy_l)}"/><mass value="0.8"/>{_inertia_xml(il_local)}</inertial></link>
</robot>
"""
    return urdf, u, moments_b[2], moments_l[2]


@pytest.mark.parametrize("rotor_j,gear", [(0.0, 1.0), (2e-4, 7.0)])
def test_exact_solution_of_a_coaxial_robot(tmp_path, rotor_j, gear):
    """Both bodies (and the rotor on the base) turn about the common axis: with psi the base
    angle, the momentum about the axis (I_b + J + I_l) psi' + (J N + I_l) q' = 0 gives
    I_eff q'' = N (K i - b N q'), I_eff = J N^2 + I_l - (J N + I_l)^2 / I_t, a linear ODE
    with the motor: solved by the matrix exponential on each constant-voltage segment."""
    rng = np.random.default_rng(31)
    urdf, u, i_b, i_l = coaxial_robot(rng)
    path = tmp_path / "coaxial.urdf"
    path.write_text(urdf)
    motor = dict(K=0.02, R=0.8, L=0.1, b=5e-5, N=gear, J=rotor_j)
    q0, t_end = 0.3, 2.0
    schedule = [(0.0, [1.5]), (0.7, [-2.0]), (1.3, [0.4])]
    t = np.arange(21) * 0.1
    base_cm, base_rpy = np.array([0.1, -0.4, 0.25]), np.array([0.3, -0.2, 1.1])
    res = simulate_reference(path, {"j": motor}, [q0], schedule, t_end, sample_times=t, base_cm=base_cm, base_rpy=base_rpy)

    i_t = i_b + rotor_j + i_l
    coupling = rotor_j * gear + i_l
    i_eff = rotor_j * gear**2 + i_l - coupling**2 / i_t
    K, R, L, b, N = (motor[k] for k in "KRLbN")
    x = np.array([q0, 0.0, 0.0, 1.0])
    exact, t_prev, seg = [], 0.0, 0
    for tk in t:
        while seg + 1 < len(schedule) and schedule[seg + 1][0] <= tk:
            V = schedule[seg][1][0]
            x = expm(_motor_matrix(V, K, R, L, b, N, i_eff) * (schedule[seg + 1][0] - t_prev)) @ x
            t_prev, seg = schedule[seg + 1][0], seg + 1
        V = schedule[seg][1][0]
        exact.append(expm(_motor_matrix(V, K, R, L, b, N, i_eff) * (tk - t_prev)) @ x)
    exact = np.array(exact)
    assert np.ptp(exact[:, 0]) > 0.5
    assert np.abs(res.q[:, 0] - exact[:, 0]).max() < 1e-11
    assert np.abs(res.dq[:, 0] - exact[:, 1]).max() < 1e-11
    assert np.abs(res.current[:, 0] - exact[:, 2]).max() < 1e-11
    assert np.abs(res.base_cm - base_cm).max() < 1e-12
    r0 = quat_to_matrix(rpy_to_quat_xyzw(base_rpy))
    u_world = r0 @ u
    for k in range(len(t)):
        psi = -coupling / i_t * (exact[k, 0] - q0)
        w, xq, yq, zq = res.base_quat[k]
        r = quat_to_matrix([xq, yq, zq, w])
        assert np.abs(r - axis_angle(u_world, psi) @ r0).max() < 1e-11
        assert np.abs(res.base_omega[k] - u_world * (-coupling / i_t * exact[k, 1])).max() < 1e-11


def _motor_matrix(V, K, R, L, b, N, i_eff):
    return np.array(
        [
            [0, 1, 0, 0],
            [0, -b * N * N / i_eff, N * K / i_eff, 0],
            [0, -K * N / L, -R / L, V / L],
            [0, 0, 0, 0],
        ]
    )
