"""The system a study runs, for any exported robot: the robot FMU `<model>.fmu`, its planner (the
model its own resources/robot.toml names in [planner]), whether it is planar (the paper's
PolynomialPlanner, one base angle) or 3D (the general planner, a base attitude), and the nominal
parameters of each instance. Imports the library's fmu_file, paths and paper scenarios.
"""

from __future__ import annotations

import tomllib
import zipfile
from dataclasses import dataclass
from pathlib import Path

from ..fmu_file import start_value, variables
from ..paper import scenario, servicer_scenario
from ..paths import default_fmu_dir, require

DEFAULT_ROBOT = "SpaceRobot"  # the paper's robot


def planner_model(robot_fmu: Path) -> str:
    """The planner's model identifier, from the robot FMU's resources/robot.toml."""
    with zipfile.ZipFile(robot_fmu) as archive:
        description = tomllib.loads(archive.read("resources/robot.toml").decode())
    try:
        return description["planner"]["model"]
    except KeyError:
        raise ValueError(f"{robot_fmu.name} describes no planner ([planner] model in its robot.toml)") from None


def fmu_paths(fmu_dir: str | Path | None = None, robot: str = DEFAULT_ROBOT) -> dict[str, Path]:
    """Instance -> FMU file: robot <robot>.fmu and the planner its description names."""
    d = Path(fmu_dir) if fmu_dir is not None else default_fmu_dir()
    robot_fmu = d / f"{robot}.fmu"
    require([robot_fmu])
    planner_fmu = d / f"{planner_model(robot_fmu)}.fmu"
    require([planner_fmu])
    return {"planner": planner_fmu, "robot": robot_fmu}


def is_attitude_planner(planner_vars: dict) -> bool:
    """The general planner aims at a 3D base attitude (ZYX angles); the paper's at one angle."""
    return {"base.roll_final", "base.pitch_final", "base.theta_final"} <= planner_vars.keys()


@dataclass
class System:
    paths: dict[str, Path]
    attitude: bool  # a 3D base attitude target (general planner) rather than one base angle
    planner: dict  # nominal planner parameters
    robot: dict  # nominal robot parameters (servo drive, the planner's start state)
    stop_time: float  # the end of the motion, t_start + T


def general_parameters(paths: dict[str, Path], planner_overrides: dict) -> tuple[dict, dict]:
    """The general planner's defaults plus overrides; the robot in servo drive at the planner's
    start joint angles and base attitude, with its V_max."""
    pv, rv = variables(paths["planner"]), variables(paths["robot"])
    planner = dict(planner_overrides)

    def value(name):
        return planner[name] if name in planner else start_value(pv[name])

    robot: dict = {"drive": servicer_scenario.SERVO_DRIVE, "V_max": value("V_max")}
    for arm, joints in servicer_scenario.arm_joints(pv).items():
        for i in joints:
            robot[f"{arm}.q[{i}]"] = value(f"{arm}.q_start[{i}]")
    for angle in servicer_scenario.ANGLES:
        robot[f"base.{angle}"] = value(f"base.{angle}_start")
    missing = [n for n in robot if n not in rv]
    if missing:
        raise KeyError(f"{paths['robot'].name} has no variables {missing}")
    return planner, robot


def nominal_system(fmu_dir: str | Path | None, robot: str = DEFAULT_ROBOT, planner_params: dict | None = None,
                   shared_params: dict | None = None) -> System:
    """The nominal system: for the paper's robot the demo's scenario (its planner parameters and
    base target unless planner_params set base.theta_final); for a 3D robot its planner's
    defaults. planner_params go to the planner, shared_params (robot description names) to every
    FMU that declares them."""
    paths = fmu_paths(fmu_dir, robot)
    fmu_vars = {inst: variables(p) for inst, p in paths.items()}
    planner_params = dict(planner_params or {})
    for name in planner_params:
        if name not in fmu_vars["planner"]:
            raise KeyError(f"{paths['planner'].name} declares no parameter {name!r}")
    shared = scenario.shared_robot_overrides(shared_params or {}, fmu_vars)
    if is_attitude_planner(fmu_vars["planner"]):
        planner, robot_params = general_parameters(paths, shared["planner"] | planner_params)
        robot_params |= shared["robot"]
        attitude = True
    else:
        params, _, _ = scenario.scenario_parameters(paths["planner"].parent, shared_params or {},
                                                    base_target=planner_params.get("base.theta_final"))
        planner, robot_params = params["planner"] | planner_params, params["robot"]
        attitude = False
    pv = fmu_vars["planner"]
    t_start = float(planner.get("t_start", start_value(pv["t_start"])))
    duration = float(planner.get("T", start_value(pv["T"])))
    return System(paths, attitude, planner, robot_params, t_start + duration)
