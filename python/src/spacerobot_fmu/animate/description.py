"""The robot an animation draws: the normalized robot an FMU carries in resources/robot.toml
(the exporter's; base frame at the base CM, fixed joints merged), each body's visuals from the
URDF's <visual> elements where a URDF is given and has them, else shapes drawn from the
kinematics (a capsule from joint to next joint or tip per link, the base as the box of its
inertia). Also checks that a given URDF is the robot the FMU was exported from.

May import: numpy, the standard library, .errors. Knows nothing of recordings or pages.
"""

from __future__ import annotations

import base64
import math
import os
import shutil
import subprocess
import tempfile
import tomllib
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import numpy as np

from ..paths import repository_root
from .errors import AnimationInputError

# a URDF agrees with the FMU's robot when its joint frames match to this (m, and rotation
# matrix entries)
MATCH_TOLERANCE = 1e-9
# capsule radius as a fraction of the median link length
CAPSULE_RADIUS_FRACTION = 0.12
MESH_FORMATS = {".stl": "stl", ".obj": "obj"}


def normalized_robot_of_fmu(fmu: Path) -> dict:
    """The [robot] table and model name of the robot.toml in an FMU's resources/."""
    try:
        with zipfile.ZipFile(fmu) as z:
            text = z.read("resources/robot.toml").decode()
    except KeyError:
        raise AnimationInputError(f"{fmu} has no resources/robot.toml: not a robot FMU of spacerobot-fmu") from None
    document = tomllib.loads(text)
    return {"model": document["model"], **document["robot"]}


def _exporter() -> Path:
    root = repository_root()
    if root is not None:
        built = root / os.environ.get("CARGO_TARGET_DIR", "target") / "release" / "spacerobot-fmu"
        if built.is_file():
            return built
    found = shutil.which("spacerobot-fmu")
    if found is None:
        raise AnimationInputError("the exporter spacerobot-fmu is needed to read a robot TOML: build it (make fmus)")
    return Path(found)


def normalized_robot_of_toml(toml: Path) -> dict:
    """The normalized robot of a robot TOML (+ its URDF), as the exporter writes it into the
    FMU: exported into a temporary directory and read back, so that the page draws exactly the
    FMU's kinematics."""
    with tempfile.TemporaryDirectory() as out:
        run = subprocess.run([str(_exporter()), "export", str(toml), "--out", out], capture_output=True, text=True)
        if run.returncode != 0:
            raise AnimationInputError(f"{toml}: the exporter refused it: {run.stderr.strip()}")
        return normalized_robot_of_fmu(Path(out) / f"{tomllib.loads(toml.read_text())['model']}.fmu")


def urdf_of_toml(toml: Path) -> Path | None:
    name = tomllib.loads(toml.read_text()).get("urdf")
    return (toml.parent / name) if name else None


# ---- frames -------------------------------------------------------------------------------------


def rpy_matrix(rpy) -> np.ndarray:
    """URDF rpy: Rz(yaw) Ry(pitch) Rx(roll)."""
    r, p, y = rpy
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return np.array([
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ])


def matrix_rpy(m: np.ndarray) -> list[float]:
    """The URDF rpy of a rotation matrix (inverse of rpy_matrix away from pitch = ±90°)."""
    pitch = -math.asin(max(-1.0, min(1.0, m[2, 0])))
    return [math.atan2(m[2, 1], m[2, 2]), pitch, math.atan2(m[1, 0], m[0, 0])]


def transform(xyz, rpy) -> np.ndarray:
    t = np.eye(4)
    t[:3, :3] = rpy_matrix(rpy)
    t[:3, 3] = xyz
    return t


def _origin(element) -> np.ndarray:
    origin = element.find("origin") if element is not None else None
    if origin is None:
        return np.eye(4)
    xyz = [float(v) for v in origin.get("xyz", "0 0 0").split()]
    rpy = [float(v) for v in origin.get("rpy", "0 0 0").split()]
    return transform(xyz, rpy)


# ---- the URDF against the FMU's robot ------------------------------------------------------------


def _body_of_joint(robot: dict) -> dict[str, tuple[int, int]]:
    return {j["name"]: (a, k) for a, arm in enumerate(robot["arms"]) for k, j in enumerate(arm["joints"])}


def urdf_link_frames(robot: dict, urdf: Path) -> dict[str, tuple[tuple | None, np.ndarray]]:
    """Each URDF link -> (the body it belongs to: None for the base, (arm, joint) for a link,
    its frame in that body's frame), after checking that the URDF's movable joints are the
    FMU robot's with the same frames and axes. Raises AnimationInputError naming what differs."""
    root_element = ET.parse(urdf).getroot()
    joints = root_element.findall("joint")
    children = {j.find("child").get("link") for j in joints}
    roots = [link.get("name") for link in root_element.findall("link") if link.get("name") not in children]
    if len(roots) != 1:
        raise AnimationInputError(f"{urdf}: expected one root link, found {roots}")
    bodies = _body_of_joint(robot)
    movable = {j.get("name") for j in joints if j.get("type") != "fixed"}
    problems = [f"joint {n} is not in the URDF" for n in bodies if n not in movable]
    problems += [f"URDF joint {n} is not in the FMU's robot" for n in sorted(movable - set(bodies))]
    if problems:
        raise AnimationInputError(f"{urdf} does not match the FMU's robot: " + "; ".join(problems))

    frames: dict[str, tuple[tuple | None, np.ndarray]] = {roots[0]: (None, np.eye(4))}
    base_shift = None  # the base CM in the root link frame: the FMU's base frame origin
    pending = list(joints)
    while pending:
        ready = [j for j in pending if j.find("parent").get("link") in frames]
        if not ready:
            break
        for j in ready:
            pending.remove(j)
            parent_body, parent_frame = frames[j.find("parent").get("link")]
            child = j.find("child").get("link")
            origin = parent_frame @ _origin(j)
            if j.get("type") == "fixed":
                frames[child] = (parent_body, origin)
                continue
            a, k = bodies[j.get("name")]
            expected_parent = None if k == 0 else (a, k - 1)
            name = j.get("name")
            fmu_joint = robot["arms"][a]["joints"][k]
            if parent_body != expected_parent:
                problems.append(f"joint {name} hangs from another body than in the FMU's robot")
                continue
            if parent_body is None:
                shift = origin[:3, 3] - np.array(fmu_joint["origin"]["xyz"])
                base_shift = shift if base_shift is None else base_shift
                origin = origin.copy()
                origin[:3, 3] -= base_shift
            if not np.allclose(origin, transform(fmu_joint["origin"]["xyz"], fmu_joint["origin"]["rpy"]),
                               atol=MATCH_TOLERANCE, rtol=0):
                problems.append(f"joint {name}'s origin differs")
            axis_element = j.find("axis")
            axis = np.array([float(v) for v in axis_element.get("xyz").split()]) if axis_element is not None else np.array([1.0, 0, 0])
            if not np.allclose(axis / np.linalg.norm(axis), fmu_joint["axis"], atol=MATCH_TOLERANCE, rtol=0):
                problems.append(f"joint {name}'s axis differs")
            frames[child] = ((a, k), np.eye(4))
    if problems:
        raise AnimationInputError(f"{urdf} does not match the FMU's robot: " + "; ".join(problems))
    if base_shift is not None:
        shift = np.eye(4)
        shift[:3, 3] = -base_shift
        frames = {name: (body, shift @ f if body is None else f) for name, (body, f) in frames.items()}
    return frames


def _mesh_file(filename: str, urdf: Path) -> Path:
    relative = filename.split("://", 1)[1].split("/", 1)[1] if "://" in filename else filename
    for candidate in (urdf.parent / relative, urdf.parent / Path(relative).name):
        if candidate.is_file():
            return candidate
    raise AnimationInputError(f"{urdf}: mesh {filename} not found next to the URDF")


def _visual(element, frame: np.ndarray, urdf: Path) -> dict:
    placement = frame @ _origin(element)
    where = {"xyz": placement[:3, 3].tolist(), "rpy": matrix_rpy(placement[:3, :3])}
    geometry = element.find("geometry")
    shape = geometry[0] if geometry is not None and len(geometry) else None
    if shape is None:
        raise AnimationInputError(f"{urdf}: a <visual> without geometry")
    if shape.tag == "box":
        return {"type": "box", "size": [float(v) for v in shape.get("size").split()], **where}
    if shape.tag == "sphere":
        return {"type": "sphere", "radius": float(shape.get("radius")), **where}
    if shape.tag == "cylinder":
        return {"type": "cylinder", "radius": float(shape.get("radius")), "length": float(shape.get("length")), **where}
    if shape.tag == "mesh":
        path = _mesh_file(shape.get("filename"), urdf)
        fmt = MESH_FORMATS.get(path.suffix.lower())
        if fmt is None:
            raise AnimationInputError(f"{urdf}: mesh {path.name}: only {sorted(MESH_FORMATS)} meshes are drawn")
        scale = [float(v) for v in shape.get("scale", "1 1 1").split()]
        return {"type": "mesh", "format": fmt, "data": base64.b64encode(path.read_bytes()).decode(), "scale": scale,
                **where}
    raise AnimationInputError(f"{urdf}: unknown visual geometry <{shape.tag}>")


def urdf_visuals(robot: dict, urdf: Path) -> dict[tuple | None, list[dict]]:
    """The URDF's visuals per body (None: the base), in the FMU's body frames."""
    frames = urdf_link_frames(robot, urdf)
    visuals: dict[tuple | None, list[dict]] = {}
    for link in ET.parse(urdf).getroot().findall("link"):
        body, frame = frames[link.get("name")]
        for element in link.findall("visual"):
            visuals.setdefault(body, []).append(_visual(element, frame, urdf))
    return visuals


# ---- shapes from the kinematics ------------------------------------------------------------------


def inertia_box(mass: float, inertia: dict) -> dict:
    """The box of uniform density with the base's mass and inertia, along its principal axes."""
    i = inertia
    tensor = np.array([[i["xx"], i["xy"], i["xz"]], [i["xy"], i["yy"], i["yz"]], [i["xz"], i["yz"], i["zz"]]])
    moments, axes = np.linalg.eigh(tensor)
    if np.linalg.det(axes) < 0:
        axes[:, 2] = -axes[:, 2]
    total = moments.sum()
    size = [math.sqrt(max(6.0 * (total - 2.0 * m) / mass, 1e-6)) for m in moments]
    return {"type": "box", "size": size, "xyz": [0.0, 0.0, 0.0], "rpy": matrix_rpy(axes)}


def link_segments(robot: dict) -> dict[tuple, tuple[list, list]]:
    """Each link's segment in its own frame: from its joint to the next joint or the tip."""
    segments = {}
    for a, arm in enumerate(robot["arms"]):
        joints = arm["joints"]
        for k in range(len(joints)):
            end = joints[k + 1]["origin"]["xyz"] if k + 1 < len(joints) else arm["tip"]
            segments[(a, k)] = ([0.0, 0.0, 0.0], list(end))
    return segments


def capsule_radius(segments) -> float:
    lengths = [float(np.linalg.norm(end)) for _, end in segments.values()]
    lengths = [length for length in lengths if length > 0] or [1.0]
    return CAPSULE_RADIUS_FRACTION * float(np.median(lengths))


def is_planar(robot: dict) -> bool:
    """Every joint turns about ±z with its frame turned about z only: the robot stays in its
    base's xy plane (the paper robot)."""
    return all(
        abs(j["axis"][2]) == 1.0 and j["origin"]["rpy"][0] == 0.0 and j["origin"]["rpy"][1] == 0.0
        for arm in robot["arms"] for j in arm["joints"]
    )


def page_robot(robot: dict, urdf: Path | None) -> dict:
    """The robot as the page reads it: kinematics, masses and each body's visuals."""
    visuals = urdf_visuals(robot, urdf) if urdf is not None else {}
    segments = link_segments(robot)
    radius = capsule_radius(segments)
    base = robot["base"]
    arms = []
    for a, arm in enumerate(robot["arms"]):
        joints = []
        for k, j in enumerate(arm["joints"]):
            start, end = segments[(a, k)]
            shapes = visuals.get((a, k)) or [{"type": "capsule", "from": start, "to": end, "radius": radius}]
            joints.append({"name": j["name"], "axis": j["axis"], "xyz": j["origin"]["xyz"], "rpy": j["origin"]["rpy"],
                           "mass": j["link"]["mass"], "cm": j["link"]["cm"], "visuals": shapes})
        arms.append({"name": arm["name"], "tip": arm["tip"], "joints": joints})
    return {
        "model": robot["model"],
        "planar": is_planar(robot),
        "base": {"mass": base["mass"], "visuals": visuals.get(None) or [inertia_box(base["mass"], base["inertia"])]},
        "arms": arms,
    }
