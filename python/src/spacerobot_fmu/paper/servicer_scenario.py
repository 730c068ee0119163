"""The 3D example's scenario (robots/example3d.toml): ServicerPlanner.fmu plans the joint paths,
Servicer.fmu follows them in servo drive.

The planner's default parameters (the [planner] section of robots/example3d.toml) are the
scenario: T = 20 s from t_start = 0, the base turns 10 deg about (1, 2, 2)/3 (the ZYX targets
base.roll_final, base.pitch_final, base.theta_final), the grapple and tool arms move to their
q_final, the boom stays. The planner solves its polynomial joint paths at
fmi2ExitInitializationMode so that the zero-momentum base rotation ends on the target; its
outputs <arm>.q_ref[i] ... ddddq_ref[i] feed the robot's servo inputs of the same names
(CoSimulation connects them by name), communication step 1 ms, run to T plus SETTLE seconds.
The robot starts where the planner starts (joint angles and base attitude taken from the
planner's parameters) and gets the planner's V_max.

Nothing here is specific to the Servicer but the FMU names: the arms and joints are read from
the planner's outputs. The summary for `make demo` is here too (demo.py calls run_servicer_case
and servicer_summary_text); servicer_plots.py draws the case.
"""

from __future__ import annotations

import math
import re
import textwrap
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..cosim import CoSimulation
from ..fmu import Slave
from ..fmu_file import start_value as _declared_start
from ..fmu_file import variables as _variables
from ..paths import instance_paths
from .scenario import DEG, STEP, progress_printer

#: The 3D example's instances and their FMU files (dist/, `make fmus`).
FMU_FILES = {"planner": "ServicerPlanner.fmu", "robot": "Servicer.fmu"}
SETTLE = 2.0  # s run after the motion ends
SERVO_DRIVE = 2

ANGLES = ("roll", "pitch", "theta")  # the ZYX angles as the FMUs name them (theta: yaw)
ANGLE_LABELS = {"roll": "roll", "pitch": "pitch", "theta": "yaw"}
QUAT = ("w", "x", "y", "z")

CSV_FILE = "servicer_case.csv"


def fmu_paths(fmu_dir: str | Path | None = None) -> dict[str, Path]:
    return instance_paths(FMU_FILES, fmu_dir)


# ---- rotations (quaternions w, x, y, z; base to inertial) ----------------------------------------


def zyx_quaternion(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """R = Rz(yaw) Ry(pitch) Rx(roll) as a unit quaternion (w, x, y, z)."""
    cr, sr = math.cos(roll / 2), math.sin(roll / 2)
    cp, sp = math.cos(pitch / 2), math.sin(pitch / 2)
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
    return np.array([
        cr * cp * cy + sr * sp * sy,
        sr * cp * cy - cr * sp * sy,
        cr * sp * cy + sr * cp * sy,
        cr * cp * sy - sr * sp * cy,
    ])


def rotation_angle(q1: np.ndarray, q2: np.ndarray) -> np.ndarray:
    """The angle (rad) of the rotation between attitudes q1 and q2 ((..., 4) arrays, w first,
    normalised here): 2 atan2(|vec(q1* q2)|, |w(q1* q2)|), accurate for small angles."""
    q1 = np.asarray(q1, dtype=float)
    q2 = np.asarray(q2, dtype=float)
    q1 = q1 / np.linalg.norm(q1, axis=-1, keepdims=True)
    q2 = q2 / np.linalg.norm(q2, axis=-1, keepdims=True)
    w1, v1 = q1[..., 0], q1[..., 1:]
    w2, v2 = q2[..., 0], q2[..., 1:]
    w = w1 * w2 + np.sum(v1 * v2, axis=-1)
    v = w1[..., None] * v2 - w2[..., None] * v1 - np.cross(v1, v2)
    return 2.0 * np.arctan2(np.linalg.norm(v, axis=-1), np.abs(w))


def axis_angle(q: np.ndarray) -> tuple[float, np.ndarray]:
    q = np.asarray(q, dtype=float) / np.linalg.norm(q)
    if q[0] < 0:
        q = -q
    s = np.linalg.norm(q[1:])
    return 2.0 * math.atan2(s, q[0]), (q[1:] / s if s > 0 else np.array([0.0, 0.0, 1.0]))


# ---- the case -------------------------------------------------------------------------------------


def arm_joints(planner_variables: dict) -> dict[str, list[int]]:
    """arm -> its joint indices, from the planner's outputs <arm>.q_ref[i] (model order)."""
    out: dict[str, list[int]] = {}
    for name, v in planner_variables.items():
        m = re.fullmatch(r"(\w+)\.q_ref\[(\d+)\]", name)
        if m and v.causality == "output":
            out.setdefault(m.group(1), []).append(int(m.group(2)))
    return out


def _value(variables: dict, overrides: dict, name: str):
    return overrides[name] if name in overrides else _declared_start(variables[name])


def servicer_parameters(fmu_dir: str | Path, planner_overrides: dict | None = None) -> dict:
    """Per-instance parameters: the planner's defaults (plus overrides); the robot in servo
    drive, starting at the planner's start joint angles and base attitude, with its V_max."""
    paths = fmu_paths(fmu_dir)
    pv, rv = _variables(paths["planner"]), _variables(paths["robot"])
    planner = dict(planner_overrides or {})
    robot: dict = {"drive": SERVO_DRIVE, "V_max": _value(pv, planner, "V_max")}
    for arm, joints in arm_joints(pv).items():
        for i in joints:
            robot[f"{arm}.q[{i}]"] = _value(pv, planner, f"{arm}.q_start[{i}]")
    robot["base.roll"] = _value(pv, planner, "base.roll_start")
    robot["base.pitch"] = _value(pv, planner, "base.pitch_start")
    robot["base.theta"] = _value(pv, planner, "base.theta_start")
    missing = [n for n in robot if n not in rv]
    if missing:
        raise KeyError(f"{paths['robot'].name} has no variables {missing}")
    return {"planner": planner, "robot": robot}


def record_list(arms: dict[str, list[int]], robot_vars: dict, planner_vars: dict) -> list[str]:
    robot = [f"base.quaternion.{c}" for c in QUAT] + [f"base.{a}" for a in ANGLES]
    robot += [f"base.{c}" for c in "xyz"]
    robot += [f"base.omega.{c}" for c in "xyz"] + [f"system.L.{c}" for c in "xyz"] + [f"system.p.{c}" for c in "xyz"]
    planner = [f"base.quaternion_plan.{c}" for c in QUAT] + [f"base.{a}_plan" for a in ANGLES]
    for arm, joints in arms.items():
        for i in joints:
            robot += [f"{arm}.{n}[{i}]" for n in ("q", "dq", "voltage", "current")]
            planner += [f"{arm}.{n}[{i}]" for n in ("q_ref", "dq_ref")]
    return ([f"robot.{n}" for n in robot if n in robot_vars]
            + [f"planner.{n}" for n in planner if n in planner_vars])


@dataclass
class ServicerCase:
    """The co-simulated Servicer case and what the planner reported."""

    parameters: dict
    results: np.ndarray
    arms: dict[str, list[int]]
    t_start: float
    T: float
    target: dict  # roll, pitch, theta (rad) of the final attitude the planner aimed at
    q_final: dict  # "<arm>.q[i]" -> the planner's final angle (q_final_used)
    calculated: dict
    V_max: float
    planning_time: float  # s, fmi2ExitInitializationMode of a planner instance (measure_planning)
    cosim_planner_init: float  # s, the co-simulation's planner initialization (all its FMI calls)
    wall_time: float  # s, the co-simulation (instantiation to the last step)
    plan_message: str = ""  # the planner's log line about its plan
    step: float = STEP
    derived: dict = field(default_factory=dict)

    def __getitem__(self, key: str) -> np.ndarray:
        return self.results[key]

    @property
    def target_quaternion(self) -> np.ndarray:
        return zyx_quaternion(*(self.target[a] for a in ANGLES))

    def quaternions(self, which: str) -> np.ndarray:
        """(n, 4) base attitude quaternions: which = 'robot' or 'planner'."""
        key = "robot.base.quaternion" if which == "robot" else "planner.base.quaternion_plan"
        return np.stack([self[f"{key}.{c}"] for c in QUAT], axis=1)

    def index_at(self, t: float) -> int:
        return int(np.argmin(np.abs(self["time"] - t)))

    @property
    def t_end(self) -> float:
        return self.t_start + self.T


def measure_planning(planner_fmu: Path, parameters: dict, stop_time: float) -> tuple[float, str]:
    """Wall time (s) of fmi2ExitInitializationMode of a planner instance of its own, no output
    read before it (the planner plans at exit, or at the first output read in initialization
    mode if that comes first, as in the co-simulation), and its log line about the plan."""
    with Slave(planner_fmu, "planner_timing", logging_on=True) as slave:
        slave.setupExperiment(startTime=0.0, stopTime=stop_time)
        slave.set_values(parameters)
        slave.enterInitializationMode()
        t0 = time.perf_counter()
        slave.exitInitializationMode()
        elapsed = time.perf_counter() - t0
        plan = [m.text.strip() for m in slave.messages if "plan" in m.text and not m.text.startswith("fmi2")]
    return elapsed, (plan[-1] if plan else "")


def run_servicer_case(fmu_dir: str | Path, planner_overrides: dict | None = None, settle: float = SETTLE,
                      step: float = STEP, progress: bool = True) -> ServicerCase:
    paths = fmu_paths(fmu_dir)
    pv, rv = _variables(paths["planner"]), _variables(paths["robot"])
    params = servicer_parameters(fmu_dir, planner_overrides)
    pp = params["planner"]
    arms = arm_joints(pv)
    t_start, T = _value(pv, pp, "t_start"), _value(pv, pp, "T")
    stop = t_start + T + settle
    planning_time, plan_message = measure_planning(paths["planner"], params["planner"], stop)
    t0 = time.perf_counter()
    with CoSimulation(paths, parameters=params, record=record_list(arms, rv, pv), stop_time=stop) as sim:
        cosim_init = sim.initialization_times["planner"]
        calculated = {n: sim.get(("planner", n)) for n, v in pv.items() if v.causality == "calculatedParameter"}
        sim.run(stop, step, progress=progress_printer("Servicer (3D, 10 joints)") if progress else None)
        results = sim.results()
    wall = time.perf_counter() - t0
    q_final = {f"{arm}.q[{i}]": calculated.get(f"{arm}.q_final_used[{i}]", _value(pv, pp, f"{arm}.q_final[{i}]"))
               for arm, joints in arms.items() for i in joints}
    target = {a: _value(pv, pp, f"base.{a}_final") for a in ANGLES}
    return ServicerCase(params, results, arms, t_start, T, target, q_final, calculated,
                        float(params["robot"]["V_max"]), planning_time, cosim_init, wall, plan_message, step)


# ---- numbers ----------------------------------------------------------------------------------


def attitude_misses(case: ServicerCase) -> dict:
    """Angle (rad) to the target of the planned attitude at the end of the motion and of the
    robot's at the end of the motion and of the run; largest angle between robot and plan."""
    target = case.target_quaternion
    robot, plan = case.quaternions("robot"), case.quaternions("planner")
    k_end = case.index_at(case.t_end)
    gap = rotation_angle(robot, plan)
    return {
        "plan": float(rotation_angle(plan[k_end], target)),
        "robot_T": float(rotation_angle(robot[k_end], target)),
        "robot_final": float(rotation_angle(robot[-1], target)),
        "robot_vs_plan_max": float(gap.max()),
        "robot_vs_plan": gap,
    }


def joint_table(case: ServicerCase) -> list[dict]:
    rows = []
    for arm, joints in case.arms.items():
        for i in joints:
            q = case[f"robot.{arm}.q[{i}]"]
            q_ref = case[f"planner.{arm}.q_ref[{i}]"]
            v = case[f"robot.{arm}.voltage[{i}]"]
            rows.append({
                "joint": f"{arm}[{i}]", "q_start": float(q[0]), "q_final": case.q_final[f"{arm}.q[{i}]"],
                "q_end": float(q[-1]), "miss": float(q[-1] - case.q_final[f"{arm}.q[{i}]"]),
                "track": float(np.abs(q - q_ref).max()), "V": float(np.abs(v).max()),
            })
    return rows


def servicer_summary_text(case: ServicerCase) -> str:
    lines: list[str] = []
    add = lines.append
    misses = attitude_misses(case)
    rows = joint_table(case)
    c = case.calculated
    t_end, t_run = case.t_end, float(case["time"][-1])
    k_end = case.index_at(t_end)
    angle, axis = axis_angle(case.target_quaternion)
    add(f"Servicer (robots/example3d.toml, 3D, {sum(map(len, case.arms.values()))} joints): ServicerPlanner -> "
        f"Servicer (servo drive), fmpy, {case.step * 1e3:g} ms, {t_run:g} s")
    add(f"Target: the base turns {angle / DEG:.4f} deg about ({', '.join(f'{a:.4f}' for a in axis)}) in T = "
        f"{case.T:g} s; grapple and tool to q_final, boom still")
    add(f"Planner: planning time {case.planning_time * 1e3:.0f} ms (fmi2ExitInitializationMode), planner.iterations "
        f"{int(c.get('planner.iterations', -1))}, T_min {c.get('T_min', math.nan):.3f} s,")
    add(f"  planner.residual {c.get('planner.residual', math.nan):.2e} rad, planner.sigma_min "
        f"{c.get('planner.sigma_min', math.nan):.4g} rad; its whole initialization in the co-simulation "
        f"{case.cosim_planner_init * 1e3:.0f} ms")
    if case.plan_message:
        lines.extend(textwrap.wrap(f"Planner log: {case.plan_message}", 100, subsequent_indent="    "))
    add("")
    add(f"{'base attitude (ZYX)':<26s}{'roll':>10s}{'pitch':>10s}{'yaw':>10s}{'miss':>11s}{'miss':>11s}")
    add(f"{'':<26s}{'deg':>10s}{'deg':>10s}{'deg':>10s}{'deg':>11s}{'rad':>11s}")
    target_row = [case.target[a] for a in ANGLES]
    plan_row = [case[f"planner.base.{a}_plan"][k_end] for a in ANGLES]
    robot_t = [case[f"robot.base.{a}"][k_end] for a in ANGLES]
    robot_f = [case[f"robot.base.{a}"][-1] for a in ANGLES]
    for label, vals, miss in (("target", target_row, None), (f"planned, t = {t_end:g} s", plan_row, misses["plan"]),
                              (f"robot, t = {t_end:g} s", robot_t, misses["robot_T"]),
                              (f"robot, t = {t_run:g} s (final)", robot_f, misses["robot_final"])):
        tail = "" if miss is None else f"{miss / DEG:11.2e}{miss:11.2e}"
        add(f"{label:<26s}" + "".join(f"{v / DEG:10.5f}" for v in vals) + tail)
    add("  miss: angle of the rotation between that attitude and the target (quaternions);")
    add(f"  robot vs plan along the run: at most {misses['robot_vs_plan_max'] / DEG:.2e} deg")
    add("")
    add(f"{'joint':<13s}{'q start':>10s}{'q_final':>10s}{'q final':>10s}{'miss':>11s}{'max track':>11s}"
        f"{'|voltage|':>11s}")
    add(f"{'':<13s}{'deg':>10s}{'deg':>10s}{'deg':>10s}{'rad':>11s}{'err rad':>11s}{'max V':>11s}")
    for r in rows:
        add(f"{r['joint']:<13s}{r['q_start'] / DEG:10.4f}{r['q_final'] / DEG:10.4f}{r['q_end'] / DEG:10.4f}"
            f"{r['miss']:11.2e}{r['track']:11.2e}{r['V']:11.4g}")
    worst = max(rows, key=lambda r: abs(r["miss"]))
    loudest = max(rows, key=lambda r: r["V"])
    add(f"  joint miss (max |q - q_final| at t = {t_run:g} s): {abs(worst['miss']):.2e} rad ({worst['joint']}); "
        f"max |voltage| {loudest['V']:.4g} V ({loudest['joint']}) of V_max {case.V_max:g} V")
    if "robot.system.L.x" in case.results.dtype.names:
        L = np.stack([case[f"robot.system.L.{c}"] for c in "xyz"], axis=1)
        add(f"  angular momentum drift (max |L - L(0)|): {np.abs(L - L[0]).max():.2e} kg m^2/s")
    add(f"Wall time: {t_run:g} s co-simulation (Servicer) {case.wall_time:.1f} s")
    return "\n".join(lines) + "\n"
