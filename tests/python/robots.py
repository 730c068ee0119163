"""Robot descriptions (URDF + TOML, /work/notes/robot-format.md) for the reference tests.

- `random_robot(seed, n_arms, links_per_arm, ...)`: a seeded random free-flying robot tree,
  returned as (urdf_text, toml_text). Same arguments, same text.
- `write_robot(directory, urdf_text, toml_text)` / `write_random_robot(directory, seed, ...)`:
  write both files, return the TOML path.
- `load_robot(toml_path)`: read a description back the way the exporter must (arms in [arms]
  order, joints from the base outwards, [motor] defaults overridden per [joint.X]), giving the
  joint order of the FMU variables and everything the Pinocchio reference needs.

No pytest code here: this is a plain module.
"""

from __future__ import annotations

import math
import tomllib
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

#: Motor keys of [motor] / [joint.X] and the defaults of robot-format.md (eq. 26, Table 1).
MOTOR_DEFAULTS = {"J": 0.01, "b": 0.0001, "K": 0.01, "R": 0.1, "L": 0.5, "N": 1.0}
MOTOR_KEYS = tuple(MOTOR_DEFAULTS)


# --------------------------------------------------------------------------- random robots


def _f(x: float) -> str:
    """Shortest round-trip decimal of a float (so the text carries the exact double)."""
    return repr(float(x))


def _vec(v) -> str:
    return " ".join(_f(x) for x in v)


def _rotation_matrix_rpy(rpy) -> np.ndarray:
    """URDF rpy: R = Rz(yaw) Ry(pitch) Rx(roll) (fixed-axis roll, pitch, yaw)."""
    r, p, y = rpy
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return rz @ ry @ rx


def _random_rotation(rng) -> np.ndarray:
    q = rng.normal(size=4)
    w, x, y, z = q / np.linalg.norm(q)
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


def _random_rpy(rng):
    return (rng.uniform(-math.pi, math.pi), rng.uniform(-1.4, 1.4), rng.uniform(-math.pi, math.pi))


def _random_axis(rng) -> np.ndarray:
    """A unit axis with every component at least 0.15 in size: aligned with no coordinate
    axis and lying in no coordinate plane."""
    while True:
        a = rng.normal(size=3)
        a /= np.linalg.norm(a)
        if np.abs(a).min() >= 0.15:
            return a


def _random_inertia(rng, mass, radius_range) -> np.ndarray:
    """A physical inertia tensor about the CM: principal moments from three positive second
    moments s_i = m r_i^2 (I1 = s2 + s3, ...), so the triangle inequality holds strictly
    (I1 + I2 - I3 = 2 s3 > 0), then rotated by a random rotation (full products of inertia)."""
    s = mass * rng.uniform(*radius_range, size=3) ** 2
    principal = np.array([s[1] + s[2], s[0] + s[2], s[0] + s[1]])
    q = _random_rotation(rng)
    inertia = q @ np.diag(principal) @ q.T
    return 0.5 * (inertia + inertia.T)


def _inertial_xml(mass, xyz, rpy, inertia, indent="    ") -> str:
    i = inertia
    return (
        f"{indent}<inertial>\n"
        f'{indent}  <origin xyz="{_vec(xyz)}" rpy="{_vec(rpy)}"/>\n'
        f'{indent}  <mass value="{_f(mass)}"/>\n'
        f'{indent}  <inertia ixx="{_f(i[0, 0])}" ixy="{_f(i[0, 1])}" ixz="{_f(i[0, 2])}" '
        f'iyy="{_f(i[1, 1])}" iyz="{_f(i[1, 2])}" izz="{_f(i[2, 2])}"/>\n'
        f"{indent}</inertial>\n"
    )


def random_robot(seed, n_arms, links_per_arm, geared=True, rotor_j=0.0):
    """A random free-flying robot: (urdf_text, toml_text), a pure function of the arguments.

    Root link `base` (2..10 kg, full random inertia, inertial origin offset and rotated);
    `n_arms` arms `arm1`, `arm2`, ... each a chain of `links_per_arm` moving links (an int, or
    one int per arm, for arm1, arm2, ...; the arms are written to the URDF and listed in [arms]
    in two different shuffled orders) on revolute and continuous joints (both types in every robot) with random
    unit axes off every coordinate axis/plane, random origins (|xyz| components <= 0.4 m, any
    rpy), links of 0.2..2 kg with random CM offset, inertial rpy and full inertia. Some arms
    end in a fixed joint to a tip link, some of those massive, some massless. Motors: random
    K, R, L, b in [motor], J = rotor_j, N = 1 in [motor]; with `geared` every joint gets its
    own N in [1, 50]; a few joints override K, R or b; every joint gets q0 in [-1, 1].
    The URDF file name in the TOML is `random<seed>.urdf`, the model `Random<seed>`.
    """
    rng = np.random.default_rng([int(seed), int(n_arms), 8128])
    if isinstance(links_per_arm, int):
        links = [links_per_arm] * n_arms
    else:
        links = [int(n) for n in links_per_arm]
        if len(links) != n_arms:
            raise ValueError("links_per_arm: one count per arm")
    model = f"Random{seed}"

    joint_names = []  # (arm, joint name) in FMU order
    urdf = [f'<?xml version="1.0"?>\n<robot name="{model}">\n']
    base_mass = rng.uniform(2.0, 10.0)
    urdf.append('  <link name="base">\n')
    urdf.append(
        _inertial_xml(
            base_mass,
            rng.uniform(-0.15, 0.15, size=3),
            _random_rpy(rng),
            _random_inertia(rng, base_mass, (0.15, 0.4)),
        )
    )
    urdf.append("  </link>\n")

    n_total = sum(links)
    types = rng.choice(["revolute", "continuous"], size=n_total)
    types[0], types[-1] = "revolute", "continuous"  # both kinds in every robot
    tips = rng.permutation(n_arms)  # arm index order used to choose tips
    tip_kind = {}  # arm index -> "mass" | "massless"; arms absent have no tip link
    for rank, arm in enumerate(tips):
        if rank % 3 == 0:
            tip_kind[arm] = "mass"
        elif rank % 3 == 1:
            tip_kind[arm] = "massless"

    # The arms appear in the URDF in one order and in [arms] in another, neither sorted by
    # name, so the FMU's joint order (that of [arms]) differs from the file's and from
    # Pinocchio's (which visits a link's child joints in its own order).
    identity = list(range(n_arms))
    file_order = [int(a) for a in rng.permutation(n_arms)]
    while True:
        toml_order = [int(a) for a in rng.permutation(n_arms)]
        if n_arms < 3 or (toml_order != identity and toml_order != file_order):
            break

    k = 0
    for a in file_order:
        arm = f"arm{a + 1}"
        parent = "base"
        for i in range(links[a]):
            jname, lname = f"{arm}_joint{i + 1}", f"{arm}_link{i + 1}"
            joint_names.append((arm, jname))
            axis = _random_axis(rng)
            xyz = rng.uniform(-0.4, 0.4, size=3)
            rpy = _random_rpy(rng)
            jtype = str(types[k])
            k += 1
            urdf.append(f'  <joint name="{jname}" type="{jtype}">\n')
            urdf.append(f'    <parent link="{parent}"/>\n    <child link="{lname}"/>\n')
            urdf.append(f'    <origin xyz="{_vec(xyz)}" rpy="{_vec(rpy)}"/>\n')
            urdf.append(f'    <axis xyz="{_vec(axis)}"/>\n')
            if jtype == "revolute":  # limits are ignored by the exporter
                urdf.append('    <limit lower="-2.0" upper="2.0" effort="10.0" velocity="10.0"/>\n')
            urdf.append("  </joint>\n")
            mass = rng.uniform(0.2, 2.0)
            urdf.append(f'  <link name="{lname}">\n')
            urdf.append(
                _inertial_xml(
                    mass,
                    rng.uniform(-0.2, 0.2, size=3),
                    _random_rpy(rng),
                    _random_inertia(rng, mass, (0.05, 0.25)),
                )
            )
            urdf.append("  </link>\n")
            parent = lname
        if a in tip_kind:
            tname = f"{arm}_tip"
            urdf.append(f'  <joint name="{arm}_tip_joint" type="fixed">\n')
            urdf.append(f'    <parent link="{parent}"/>\n    <child link="{tname}"/>\n')
            urdf.append(f'    <origin xyz="{_vec(rng.uniform(-0.3, 0.3, size=3))}" rpy="{_vec(_random_rpy(rng))}"/>\n')
            urdf.append("  </joint>\n")
            if tip_kind[a] == "mass":
                tmass = rng.uniform(0.05, 0.3)
                urdf.append(f'  <link name="{tname}">\n')
                urdf.append(
                    _inertial_xml(
                        tmass,
                        rng.uniform(-0.05, 0.05, size=3),
                        _random_rpy(rng),
                        _random_inertia(rng, tmass, (0.02, 0.06)),
                    )
                )
                urdf.append("  </link>\n")
            else:
                urdf.append(f'  <link name="{tname}"/>\n')
    urdf.append("</robot>\n")

    motor = {
        "J": float(rotor_j),
        "b": rng.uniform(0.0, 1e-4),
        "K": rng.uniform(0.003, 0.01),
        "R": rng.uniform(0.5, 2.0),
        "L": rng.uniform(0.05, 0.5),
        "N": 1.0,
    }
    toml = [
        f'model = "{model}"\n',
        f'urdf = "random{seed}.urdf"\n',
        f'description = "random robot: seed {seed}, {n_arms} arms of {links} links, '
        f'geared {bool(geared)}, rotor J {_f(rotor_j)}"\n',
        "\n[arms]\n",
    ]
    for a in toml_order:
        toml.append(f'arm{a + 1} = "arm{a + 1}_joint1"\n')
    toml.append("\n[motor]\n")
    for key in MOTOR_KEYS:
        toml.append(f"{key} = {_f(motor[key])}\n")
    joint_names.sort(key=lambda aj: toml_order.index(int(aj[0][3:]) - 1))  # FMU order
    for _, jname in joint_names:
        toml.append(f"\n[joint.{jname}]\n")
        toml.append(f"q0 = {_f(rng.uniform(-1.0, 1.0))}\n")
        if geared:
            toml.append(f"N = {_f(rng.uniform(1.0, 50.0))}\n")
        override = rng.uniform()
        if override < 0.15:
            toml.append(f"K = {_f(rng.uniform(0.003, 0.01))}\n")
        elif override < 0.25:
            toml.append(f"R = {_f(rng.uniform(0.5, 2.0))}\n")
        elif override < 0.35:
            toml.append(f"b = {_f(rng.uniform(0.0, 1e-4))}\n")
    return "".join(urdf), "".join(toml)


def write_robot(directory, urdf_text, toml_text) -> Path:
    """Write the TOML (as `<model>.toml`) and the URDF it names into `directory`; return the
    TOML path."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    doc = tomllib.loads(toml_text)
    (directory / doc["urdf"]).write_text(urdf_text)
    toml_path = directory / f"{doc['model']}.toml"
    toml_path.write_text(toml_text)
    return toml_path


def write_random_robot(directory, seed, n_arms, links_per_arm, geared=True, rotor_j=0.0) -> Path:
    return write_robot(directory, *random_robot(seed, n_arms, links_per_arm, geared, rotor_j))


# --------------------------------------------------------------------------- loading


@dataclass
class Robot:
    """A robot description read back: what the FMU's names and the reference need."""

    model: str
    toml_path: Path
    urdf_path: Path
    arms: dict  # arm name -> [joint names from the base outwards]
    motors: dict  # joint name -> {J, b, K, R, L, N}, in FMU order
    q0: dict  # joint name -> start angle
    lock: dict  # joint name -> bool
    tips: dict = field(default_factory=dict)  # arm -> name of the fixed tip link, or None

    @property
    def joints(self):
        """Joint names in FMU order: arm by arm as in [arms], from the base outwards."""
        return [j for chain in self.arms.values() for j in chain]

    def tip_frames(self):
        """Per arm, the link whose frame origin is the tip: the fixed tip link if the arm has
        one, else the last moving link."""
        out = []
        for arm, chain in self.arms.items():
            tip = self.tips.get(arm)
            out.append(tip if tip is not None else urdf_joints(self.urdf_path)[chain[-1]][2])
        return out

    def fmu_names(self, kind):
        """`<arm>.<kind>[i]` in FMU order, e.g. fmu_names("q")."""
        return [f"{arm}.{kind}[{i + 1}]" for arm, chain in self.arms.items() for i in range(len(chain))]


def urdf_joints(urdf_path):
    """{joint name: (type, parent link, child link)} of a URDF file, in file order."""
    root = ET.parse(urdf_path).getroot()
    joints = {}
    for j in root.findall("joint"):
        joints[j.get("name")] = (j.get("type"), j.find("parent").get("link"), j.find("child").get("link"))
    return joints


def load_robot(toml_path) -> Robot:
    toml_path = Path(toml_path)
    doc = tomllib.loads(toml_path.read_text())
    urdf_path = (toml_path.parent / doc["urdf"]).resolve()
    joints = urdf_joints(urdf_path)
    moving = {n: j for n, j in joints.items() if j[0] in ("revolute", "continuous")}
    arms, tips = {}, {}
    for arm, first in doc["arms"].items():
        chain = [first]
        while True:
            child = moving[chain[-1]][2]
            nxt = [n for n, j in moving.items() if j[1] == child]
            if len(nxt) > 1:
                raise ValueError(f"link {child} has two moving child joints")
            if not nxt:
                fixed = [j[2] for j in joints.values() if j[0] == "fixed" and j[1] == child]
                tips[arm] = fixed[0] if fixed else None
                break
            chain.append(nxt[0])
        arms[arm] = chain
    defaults = dict(MOTOR_DEFAULTS)
    defaults.update({k: float(v) for k, v in doc.get("motor", {}).items()})
    per_joint = doc.get("joint", {})
    motors, q0, lock = {}, {}, {}
    for chain in arms.values():
        for j in chain:
            spec = per_joint.get(j, {})
            motors[j] = {k: float(spec.get(k, defaults[k])) for k in MOTOR_KEYS}
            q0[j] = float(spec.get("q0", 0.0))
            lock[j] = bool(spec.get("lock", False))
    return Robot(doc["model"], toml_path, urdf_path, arms, motors, q0, lock, tips)
