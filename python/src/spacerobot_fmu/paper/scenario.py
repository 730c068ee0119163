"""The paper's scenario (Rathee & Pathak 2015, section 4): its parameters, the planner probe and
the co-simulated cases.

PolynomialPlanner.fmu plans the dual-arm motion (T = 10 s, the paper's start and final joint
configurations) and SpaceRobot.fmu follows it in servo drive with the Table 1 motors; the planner's
outputs <arm>.q_ref[i], dq_ref[i], ddq_ref[i], dddq_ref[i] feed the robot's inputs of the same
name (CoSimulation connects them by name), communication step 1 ms. Each case runs with both
planning models: 2, exact (the default: the real robot's base ends on the target), and 1, the
paper's simplified model (its base misses the target).

The paper's printed plan (b4 = 20, base to 5 deg) violates constraint (23) and the planner
refuses it; the demo shows that refusal. With b4 and the split between the arms chosen by the
planner (the paper's rule), the planner reports the range of reachable final base attitudes
(base.theta_final_min/max) in its planning model. The target used is the paper's 5 deg if both
planning models reach it, else the value nearest 5 deg that both reach with a margin of
MARGIN_FRACTION of the common range from either end (at the ends c of eq. (23) reaches +-1 somewhere
on the path: the elbow stretches or folds, a singular configuration where the elbow rate turns
abruptly).

Also the validation case of Fig. 2 (SpaceRobot alone in voltage drive, heavy base, elbows
locked straight, equal voltage steps on both shoulders) and the heavy-base case of Fig. 9.
analysis.py post-processes the cases, plots.py draws them, demo.py is `make demo`. This package
(spacerobot_fmu.paper) is the paper's application of the library (fmu, cosim, ssp, paths); the
library never imports it.
"""

from __future__ import annotations

import math
import re
import sys
import time
from dataclasses import dataclass, field
from enum import IntEnum
from pathlib import Path

import numpy as np

from ..paths import instance_paths
from ..cosim import CoSimulation
from ..fmu import FMUError, Slave
from ..fmu_file import start_value as _declared_start
from ..fmu_file import variables as _variables

ARMS = ("mission", "balance")
JOINTS = (1, 2)
DEG = math.pi / 180.0

T_MOTION = 10.0
STEP = 1e-3
PAPER_BASE_TARGET = 5.0 * DEG
MARGIN_FRACTION = 0.1

# The paper's configurations (absolute link angles, as the planner takes them).
THETA_START = {"mission": (0.0, 30.0), "balance": (180.0, 150.0)}
THETA_FINAL = {"mission": (30.0, 60.0), "balance": (140.0, 100.0)}
HEAVY_BASE = {"base.m": 10.0, "base.I.xx": 1.0, "base.I.yy": 1.0, "base.I.zz": 1.0}

# Validation case (Fig. 2).
VALIDATION_BASE = {"base.m": 400.0, "base.I.xx": 300.0, "base.I.yy": 300.0, "base.I.zz": 300.0}
VALIDATION_VOLTAGE = 0.15  # V on both shoulder motors
VALIDATION_TIME = 15.0
VALIDATION_STEP = 5e-3


#: The paper system's instances and their FMU files (dist/, `make fmus`).
FMU_FILES = {"planner": "PolynomialPlanner.fmu", "robot": "SpaceRobot.fmu"}


def fmu_paths(fmu_dir: str | Path | None = None) -> dict[str, Path]:
    """The paper system's instances (planner, robot) -> their FMU files in fmu_dir."""
    return instance_paths(FMU_FILES, fmu_dir)


def variable_names(fmu: Path) -> dict:
    """Variable name -> fmpy ScalarVariable of an FMU."""
    return _variables(fmu)


def start_value(variables: dict, name: str) -> float:
    v = variables[name]
    if v.start is None:
        raise ValueError(f"{name} has no start value")
    return _declared_start(v)


# ---- parameters ---------------------------------------------------------------------------------


class PlanningModel(IntEnum):
    """PolynomialPlanner.fmu's planning_model: which zero-momentum map the plan is made with."""

    PAPER = 1  # eq. (17): each arm alone at the base CM, no rotors
    EXACT = 2  # the full robot's map: the real robot's base ends on the target


def planner_parameters(base_target: float = PAPER_BASE_TARGET,
                       planning_model: PlanningModel = PlanningModel.EXACT) -> dict:
    p = {
        "planning_model": planning_model,
        "T": T_MOTION,
        "t_start": 0.0,
        "base.theta_start": 0.0,
        "base.theta_final": base_target,
        "split_auto": True,
    }
    for arm in ARMS:
        p[f"{arm}.b4_auto"] = True
        for i in JOINTS:
            p[f"{arm}.theta_start[{i}]"] = THETA_START[arm][i - 1] * DEG
            p[f"{arm}.theta_final[{i}]"] = THETA_FINAL[arm][i - 1] * DEG
    return p


def robot_parameters() -> dict:
    """Servo drive, the paper's start state (relative angles, docs/design.md section 1)."""
    p = {"drive": 2, "base.theta": 0.0}
    for arm in ARMS:
        q1 = THETA_START[arm][0]
        q2 = THETA_START[arm][1] - THETA_START[arm][0]
        p[f"{arm}.q[1]"] = q1 * DEG
        p[f"{arm}.q[2]"] = q2 * DEG
    return p


def shared_robot_overrides(overrides: dict, variables: dict[str, dict]) -> dict[str, dict]:
    """Give each robot-description override (base.m, <arm>.m[i], ...) to every instance that
    has a variable of that name, so the planner's model and the robot stay the same."""
    out: dict[str, dict] = {inst: {} for inst in variables}
    for name, value in overrides.items():
        holders = [inst for inst, vs in variables.items() if name in vs]
        if not holders:
            raise KeyError(f"no FMU has a variable {name!r}")
        for inst in holders:
            out[inst][name] = value
    return out


# ---- choosing the base target -------------------------------------------------------------------


@dataclass
class PlannerProbe:
    """What a planner instance said about a set of parameters: whether it initialized, its
    log messages and (if it initialized) its calculated parameters."""

    accepted: bool
    messages: list[str]
    calculated: dict
    errors: list[str] = field(default_factory=list)  # messages logged with status error or worse


def probe_planner(planner_fmu: Path, parameters: dict) -> PlannerProbe:
    """Instantiate the planner alone with these parameters and initialize it, collecting its
    log (a refused plan is reported there, with the reachable range). The log is this
    instance's own (spacerobot_fmu.fmu's process-wide logger routes each message to the
    instance it came from), so the probe runs in this process."""
    calculated = {}
    accepted = False
    with Slave(planner_fmu, "planner_probe", logging_on=True) as slave:
        try:
            slave.initialize(parameters)
            accepted = True
            for name, v in slave.variables.items():
                if v.causality == "calculatedParameter" and v.type == "Real":
                    calculated[name] = slave.get(name)
        except FMUError:
            pass
        messages = [m.text for m in slave.messages]
        errors = slave.error_messages()
    return PlannerProbe(accepted, messages, calculated, errors)


_REACHABLE = re.compile(r"reachable: base\.theta_final in \[\s*([-+0-9.eE]+) rad[^,]*,\s*([-+0-9.eE]+) rad")


def reachable_base_range(planner_fmu: Path, parameters: dict) -> tuple[float, float]:
    """The planner's reachable final base attitudes for these parameters (b4 and split as the
    parameters say): its calculated parameters base.theta_final_min/max when it accepts the
    target, else the range named in its refusal."""
    probe = probe_planner(planner_fmu, parameters)
    if probe.accepted:
        lo, hi = probe.calculated["base.theta_final_min"], probe.calculated["base.theta_final_max"]
    else:
        found = [m for m in map(_REACHABLE.search, probe.messages) if m]
        if not found:
            raise RuntimeError("planner refused the plan without naming a reachable range:\n" + "\n".join(probe.messages))
        lo, hi = float(found[-1].group(1)), float(found[-1].group(2))
    if not (math.isfinite(lo) and math.isfinite(hi) and lo <= hi):
        raise RuntimeError(f"planner reports an empty reachable range [{lo}, {hi}]")
    return lo, hi


def paper_printed_example(planner_fmu: Path) -> PlannerProbe:
    """The paper's printed plan: b4 = 20 for both arms, base to 5 deg."""
    p = planner_parameters(PAPER_BASE_TARGET)
    for arm in ARMS:
        p[f"{arm}.b4_auto"] = False
        p[f"{arm}.b4"] = 20.0
    return probe_planner(planner_fmu, p)


def choose_base_target(lo: float, hi: float, wanted: float = PAPER_BASE_TARGET) -> float:
    """`wanted` if reachable, else the reachable value nearest it kept MARGIN_FRACTION of the
    range inside it."""
    if lo <= wanted <= hi:
        return wanted
    margin = MARGIN_FRACTION * (hi - lo)
    return min(max(wanted, lo + margin), hi - margin)


# ---- running ------------------------------------------------------------------------------------


def record_list(variables: dict[str, dict]) -> list[str]:
    """Every output worth plotting that the FMUs have (names not present are skipped)."""
    robot = ["base.theta", "base.omega", "base.x", "base.y"]
    robot += ["system.p.x", "system.p.y", "system.L.z", "system.cm.x", "system.cm.y", "system.energy"]
    planner = ["base.theta_plan"]
    for arm in ARMS:
        for i in JOINTS:
            for n in ("q", "dq", "theta", "torque", "current", "voltage"):
                robot.append(f"{arm}.{n}[{i}]")
            for n in ("q_ref", "dq_ref", "ddq_ref", "dddq_ref", "theta_ref"):
                planner.append(f"{arm}.{n}[{i}]")
        robot += [f"{arm}.tip.{c}" for c in ("x", "y", "vx", "vy")]
        planner += [f"{arm}.theta0_share", f"{arm}.c"]
    out = []
    for inst, names in (("robot", robot), ("planner", planner)):
        if inst in variables:
            out += [f"{inst}.{n}" for n in names if n in variables[inst]]
    return out


@dataclass
class Case:
    """One co-simulated case: its parameters, results and what the planner decided."""

    name: str
    planning_model: PlanningModel | None  # None: no planner (the validation case)
    parameters: dict
    results: np.ndarray
    reachable: tuple[float, float] | None = None
    target: float | None = None
    calculated: dict = field(default_factory=dict)
    wall_time: float = 0.0
    derived: dict = field(default_factory=dict)  # post-processed series, e.g. V from eq. (26)

    def __getitem__(self, key: str) -> np.ndarray:
        return self.results[key]


def progress_printer(label: str, stream=sys.stdout):
    last = [-1]

    def report(fraction: float) -> None:
        pct = int(round(100 * fraction))
        if pct != last[0]:
            last[0] = pct
            stream.write(f"\r  {label:<28s} {pct:3d}%")
            stream.flush()
            if pct >= 100:
                stream.write("\n")

    return report


def scenario_parameters(
    fmu_dir: str | Path,
    robot_overrides: dict | None = None,
    base_target: float | None = None,
    planning_model: PlanningModel = PlanningModel.EXACT,
) -> tuple[dict, tuple[float, float] | None, float]:
    """Per-instance parameters of the planned case. robot_overrides (robot description names,
    e.g. base.m) go to both FMUs where they exist. base_target None: chosen from what both
    planning models reach (the range reported is this planning model's)."""
    paths = fmu_paths(fmu_dir)
    variables = {inst: variable_names(p) for inst, p in paths.items()}
    shared = shared_robot_overrides(robot_overrides or {}, variables)
    planner = planner_parameters(planning_model=planning_model) | shared["planner"]
    reachable = reachable_base_range(paths["planner"], planner)
    if base_target is None:
        ranges = [reachable_base_range(paths["planner"], planner | {"planning_model": m})
                  for m in (PlanningModel.PAPER, PlanningModel.EXACT)]
        base_target = choose_base_target(max(r[0] for r in ranges), min(r[1] for r in ranges))
    planner["base.theta_final"] = base_target
    params = {"planner": planner, "robot": robot_parameters() | shared["robot"]}
    return params, reachable, base_target


def run_planned_case(
    name: str,
    fmu_dir: str | Path,
    robot_overrides: dict | None = None,
    base_target: float | None = None,
    stop_time: float = T_MOTION,
    step: float = STEP,
    progress: bool = True,
    planning_model: PlanningModel = PlanningModel.EXACT,
) -> Case:
    params, reachable, target = scenario_parameters(fmu_dir, robot_overrides, base_target, planning_model)
    paths = fmu_paths(fmu_dir)
    variables = {inst: variable_names(p) for inst, p in paths.items()}
    t0 = time.perf_counter()
    with CoSimulation(paths, parameters=params, record=record_list(variables), stop_time=stop_time) as sim:
        calculated = {}
        for n, v in variables["planner"].items():
            if v.causality == "calculatedParameter":
                calculated[n] = sim.get(("planner", n))
        sim.run(stop_time, step, progress=progress_printer(name) if progress else None)
        results = sim.results()
    return Case(name, PlanningModel(planning_model), params, results, reachable, target, calculated, time.perf_counter() - t0)


def validation_parameters(voltage: float = VALIDATION_VOLTAGE) -> dict:
    p = {"drive": 1, "base.theta": 0.0} | VALIDATION_BASE
    for arm, q1 in (("mission", 0.0), ("balance", math.pi)):
        p[f"{arm}.q[1]"] = q1
        p[f"{arm}.q[2]"] = 0.0
        p[f"{arm}.lock[2]"] = True
        p[f"{arm}.V[1]"] = voltage
        p[f"{arm}.V[2]"] = 0.0
    return p


def run_validation_case(fmu_dir, progress: bool = True) -> Case:
    robot_fmu = fmu_paths(fmu_dir)["robot"]
    variables = {"robot": variable_names(robot_fmu)}
    params = {"robot": validation_parameters()}
    t0 = time.perf_counter()
    with CoSimulation({"robot": robot_fmu}, parameters=params, record=record_list(variables)) as sim:
        sim.run(VALIDATION_TIME, VALIDATION_STEP, progress=progress_printer("validation (Fig. 2)") if progress else None)
        results = sim.results()
    return Case("validation", None, params, results, wall_time=time.perf_counter() - t0)


