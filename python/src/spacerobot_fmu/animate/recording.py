"""A run's recording as the animation's frames: the columns of a CSV written by
CoSimulation.write_csv (or of CoSimulation.results()), the robot's instance among them, and per
frame the base pose (base.x|y|z and base.quaternion.*, or a planar robot's base.theta), each
arm's joint angles and the planned base attitude where the run has one. A recording that lacks
any of it is refused with the names of what is missing.

May import: numpy, the standard library, .errors. Knows nothing of pages or FMU files.
"""

from __future__ import annotations

import csv
import math
from pathlib import Path

import numpy as np

from .errors import AnimationInputError

# frames kept per simulated second: a page plays smoothly and stays a few MB for long runs
FRAMES_PER_SECOND = 50
QUATERNION = ("w", "x", "y", "z")


def recording_columns(recording) -> dict[str, np.ndarray]:
    """name -> values of a CSV path, a numpy structured array or a CoSimulation (its results)."""
    if isinstance(recording, (str, Path)):
        path = Path(recording)
        with path.open(newline="") as f:
            names = next(csv.reader(f))
        data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
        return {name: data[:, i] for i, name in enumerate(names)}
    if hasattr(recording, "results"):
        recording = recording.results()
    return {name: np.asarray(recording[name], dtype=float) for name in recording.dtype.names}


def robot_instances(columns) -> list[str]:
    """The prefixes ('<instance>.' or '') of the columns that hold a base attitude."""
    found = []
    for name in columns:
        for suffix in ("base.quaternion.w", "base.theta"):
            if name.endswith(suffix) and (name == suffix or name[: -len(suffix)].endswith(".")):
                prefix = name[: -len(suffix)]
                if prefix not in found:
                    found.append(prefix)
    return found


def robot_prefix(columns, instance: str | None) -> str:
    if instance is not None:
        return f"{instance}."
    found = robot_instances(columns)
    if len(found) == 1:
        return found[0]
    if not found:
        raise AnimationInputError("the recording lacks the base attitude (base.quaternion.w|x|y|z or base.theta)")
    raise AnimationInputError(f"the recording has several robots {[p.rstrip('.') for p in found]}: name the instance")


def frame_indices(time: np.ndarray) -> np.ndarray:
    """The recorded points the page shows: the first one in each 1/FRAMES_PER_SECOND s, and the
    last one."""
    slot = np.floor((time - time[0]) * FRAMES_PER_SECOND + 1e-9)
    keep = np.flatnonzero(np.diff(slot, prepend=-1.0) > 0)
    return np.union1d(keep, [len(time) - 1])


def _plan_quaternions(columns, rows) -> list | None:
    """The planned base attitude of any instance (a planner's base.quaternion_plan.* or
    base.theta_plan), as quaternions."""
    for name in columns:
        if name.endswith("base.quaternion_plan.w"):
            stem = name[: -len("w")]
            return np.stack([columns[stem + c][rows] for c in QUATERNION], axis=1).tolist()
    for name in columns:
        if name.endswith("base.theta_plan"):
            return [[math.cos(t / 2), 0.0, 0.0, math.sin(t / 2)] for t in columns[name][rows]]
    return None


def needed_columns(robot: dict, prefix: str, planar: bool) -> list[str]:
    """The columns the page needs: the base position and attitude (a planar robot's yaw), each
    joint angle. A planar robot's base.z may be absent: it stays in the plane z = 0."""
    base = ["base.x", "base.y"] + (["base.theta"] if planar else
                                   ["base.z"] + [f"base.quaternion.{c}" for c in QUATERNION])
    joints = [f"{arm['name']}.q[{k + 1}]" for arm in robot["arms"] for k in range(len(arm["joints"]))]
    return [prefix + name for name in base + joints]


def page_frames(columns, robot: dict, instance: str | None = None) -> dict:
    """The frames of the recording for `robot` (a page_robot): times, base positions and
    quaternions, joint angles per arm, the planned attitude if recorded. Raises
    AnimationInputError naming every missing column."""
    if "time" not in columns:
        raise AnimationInputError("the recording lacks the time column")
    prefix = robot_prefix(columns, instance)
    planar = robot["planar"] and not all(f"{prefix}base.quaternion.{c}" in columns for c in QUATERNION)
    needed = needed_columns(robot, prefix, planar)
    missing = [c for c in needed if c not in columns]
    if missing:
        what = "a planar robot's base pose" if planar else "the base pose"
        raise AnimationInputError(
            f"the recording lacks {', '.join(missing)} (the animation needs {what} and every joint angle of "
            f"{robot['model']})")
    not_finite = [c for c in ["time"] + needed if not np.all(np.isfinite(columns[c]))]
    if not_finite:
        raise AnimationInputError(f"the recording has non-finite values in {', '.join(not_finite)}")

    def col(name: str) -> str:
        return prefix + name

    joint_columns = {arm["name"]: [col(f"{arm['name']}.q[{k + 1}]") for k in range(len(arm["joints"]))]
                     for arm in robot["arms"]}
    time = columns["time"]
    if len(time) == 0:
        raise AnimationInputError("the recording has no rows")
    rows = frame_indices(time)
    z = columns[col("base.z")][rows] if col("base.z") in columns else np.zeros(len(rows))
    position = np.stack([columns[col("base.x")][rows], columns[col("base.y")][rows], z], axis=1)
    if planar:
        theta = columns[col("base.theta")][rows]
        quaternion = np.stack([np.cos(theta / 2), 0 * theta, 0 * theta, np.sin(theta / 2)], axis=1)
    else:
        quaternion = np.stack([columns[col(f"base.quaternion.{c}")][rows] for c in QUATERNION], axis=1)
    return {
        "time": time[rows].tolist(),
        "base_position": position.tolist(),
        "base_quaternion": quaternion.tolist(),
        "plan_quaternion": _plan_quaternions(columns, rows),
        "q": {arm: np.stack([columns[c][rows] for c in cols], axis=1).tolist() for arm, cols in joint_columns.items()},
    }
