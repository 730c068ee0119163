"""servo.ref_tol: the robot FMU's servo keeps its integrator step when new references continue the
extrapolation of those in use. Where that lets the results move, they are measured: the paper's
scenario (PolynomialPlanner -> SpaceRobot, 1 ms, T = 10 s) and the Servicer's (ServicerPlanner ->
Servicer, T = 20 s and 2 s of settling) end with the same base attitude and joint angles with the
default servo.ref_tol (samples of the planner's motion continue the step) and with servo.ref_tol
= 0 (the bit-exact rule: every new reference ends the step), to 1e-10 rad."""

import os
from pathlib import Path

import pytest

from spacerobot_fmu import CoSimulation
from spacerobot_fmu.fmu_file import start_value, variables
from spacerobot_fmu.paper import scenario as ps
from spacerobot_fmu.paper import servicer_scenario as ss

ROOT = Path(__file__).resolve().parents[2]
FMU_DIR = Path(os.environ.get("COSIM_FMU_DIR", ROOT / "dist"))
ATTITUDE = [f"base.quaternion.{c}" for c in "wxyz"] + ["base.theta"]

DEFAULT = 1e-14  # the default servo.ref_tol


def final_angles(paths: dict, params: dict, stop: float, ref_tol: float | None) -> dict:
    """Joint angles and base attitude at `stop`, the robot's servo.ref_tol set (None: default)."""
    robot = params["robot"] | ({} if ref_tol is None else {"servo.ref_tol": ref_tol})
    names = [n for n, v in variables(paths["robot"]).items()
             if v.causality == "output" and (n in ATTITUDE or n.endswith("]") and ".q[" in n)]
    with CoSimulation(paths, parameters=params | {"robot": robot}, record=[], stop_time=stop) as sim:
        sim.run(stop, 1e-3)
        return {n: sim.get(("robot", n)) for n in names}


def assert_agree(paths: dict, params: dict, stop: float) -> float:
    assert start_value(variables(paths["robot"])["servo.ref_tol"]) == DEFAULT
    exact, continued = (final_angles(paths, params, stop, tol) for tol in (0.0, None))
    assert len(exact) >= 5
    apart = {n: abs(continued[n] - exact[n]) for n in exact}
    assert max(apart.values()) < 1e-10, apart
    return max(apart.values())


def test_paper_scenario_ends_the_same_with_and_without_reference_continuation():
    params, _, _ = ps.scenario_parameters(FMU_DIR, base_target=ps.PAPER_BASE_TARGET)
    apart = assert_agree(ps.fmu_paths(FMU_DIR), params, ps.T_MOTION)
    print(f"paper: {apart:.2g} rad apart")


def test_servicer_scenario_ends_the_same_with_and_without_reference_continuation():
    paths = ss.fmu_paths(FMU_DIR)
    params = ss.servicer_parameters(FMU_DIR)
    pv = variables(paths["planner"])
    stop = start_value(pv["t_start"]) + start_value(pv["T"]) + ss.SETTLE
    apart = assert_agree(paths, params, stop)
    print(f"servicer: {apart:.2g} rad apart")
