"""The studies on the 3D example robot (robots/example3d.toml, Servicer.fmu and
ServicerPlanner.fmu), whose names the studies find in the FMUs: the perturbed inertia tensors
are physical (the check itself tested), the FMU accepts them, the nominal sample ends on the
nominal plan's final attitude; a reachability grid point reported reachable, planned and
co-simulated on its own, ends on its target, and a refused one carries the planner's message."""

import math
import os
from pathlib import Path

import numpy as np
import pytest

from spacerobot_fmu.paper import scenario, servicer_scenario
from spacerobot_fmu.studies import attitude_map, engine, inertia, uncertainty

ROOT = Path(__file__).resolve().parents[2]
FMU_DIR = Path(os.environ.get("COSIM_FMU_DIR", ROOT / "dist"))
DEG = math.pi / 180
ROBOT = "Servicer"


def tensors(study, sample):
    prefixes = [label for label, _, how in study.config["groups"] if how == "tensor"]
    return {p: inertia.tensor([sample[n] for n in inertia.tensor_names(p)]) for p in prefixes}


def test_the_physicality_check_refuses_what_no_rigid_body_has():
    turn = inertia.rotation([0.3, -0.2, 0.5])
    good = turn @ np.diag([1.0, 2.0, 2.9]) @ turn.T
    assert inertia.is_physical_inertia(good)
    assert inertia.is_physical_inertia(np.diag([1.0, 1.0, 2.0]))  # a flat plate: the limit
    assert not inertia.is_physical_inertia(turn @ np.diag([1.0, 2.0, 3.1]) @ turn.T)  # triangle broken
    assert not inertia.is_physical_inertia(np.diag([-0.1, 2.0, 2.0]))  # a negative moment
    skew = good.copy()
    skew[0, 1] += 1e-3
    assert not inertia.is_physical_inertia(skew)  # not symmetric
    assert not inertia.is_physical_inertia(np.full((3, 3), math.nan))


def test_every_samples_inertia_tensors_are_physical_and_really_perturbed():
    # a large spread, where scaling the principal moments themselves would break the triangle
    # inequality in many samples
    study = uncertainty.make_study(FMU_DIR, robot=ROBOT, samples=300, spread=0.3, seed=3)
    nominal = tensors(study, study.config["nominal"])
    assert "base.I" in nominal and "grapple.I[2]" in nominal and len(nominal) == 11
    turned = []
    for sample in study.samples:
        for prefix, t in tensors(study, sample).items():
            assert inertia.is_physical_inertia(t), (sample["sample"], prefix, np.linalg.eigvalsh(t))
            # the principal axes turn: the eigenvectors move
            turned.append(abs(np.linalg.eigh(t)[1][:, 0] @ np.linalg.eigh(nominal[prefix])[1][:, 0]))
        assert not sample["flat_base"]
    assert 0.5 < np.median(turned) < 0.999
    base = np.array([np.trace(tensors(study, s)["base.I"]) for s in study.samples]) / np.trace(nominal["base.I"])
    assert 0.1 < base.std() < 0.4
    # the CM offsets: their length scaled, the direction turned; the masses lognormal
    cm = np.array([[s[f"grapple.cm[2].{c}"] for c in "xyz"] for s in study.samples])
    cm0 = np.array([study.config["nominal"][f"grapple.cm[2].{c}"] for c in "xyz"])
    assert 0.1 < (np.linalg.norm(cm, axis=1) / np.linalg.norm(cm0)).std() < 0.4
    assert np.abs(cm[:, 2]).max() > 0.01  # nominal z = 0: turned out of the x-y plane
    masses = np.array([s["tool.m[1]"] for s in study.samples]) / study.config["nominal"]["tool.m[1]"]
    assert (masses > 0).all() and 0.2 < masses.std() < 0.4


@pytest.fixture(scope="module")
def nominal_servicer():
    """A 1 ms study of the Servicer at 5 % spread and its nominal robot's run."""
    study = uncertainty.make_study(FMU_DIR, robot=ROBOT, samples=2, spread=0.05, seed=1, step=1e-3)
    return study, uncertainty.nominal_row(study)


def test_the_fmu_accepts_the_perturbed_robots_and_the_base_ends_elsewhere(nominal_servicer, tmp_path):
    study, nominal = nominal_servicer
    coarse = uncertainty.make_study(FMU_DIR, robot=ROBOT, samples=2, spread=0.05, seed=1)
    df = engine.run_study(coarse, tmp_path, workers=0, progress=False).table.to_pandas()
    assert df["error"].isna().all(), df["error"].dropna().tolist()
    assert (df["base.attitude_error"] > 1e-3).all()  # a robot known to 5 % misses by a fraction of a degree
    axes = df[[f"base.attitude_error_axis.{c}" for c in "xyz"]].to_numpy()
    np.testing.assert_allclose(np.linalg.norm(axes, axis=1), 1.0, rtol=1e-12)


def test_the_nominal_sample_ends_on_the_nominal_plans_final_attitude(nominal_servicer):
    study, nominal = nominal_servicer
    assert nominal["error"] is None
    assert 0 < nominal["base.attitude_error"] < 1e-10
    # the same plan and robot co-simulated as the demo does: the same end, bit for bit
    case = servicer_scenario.run_servicer_case(FMU_DIR, settle=0.0, step=1e-3, progress=False)
    robot = case.quaternions("robot")[-1]
    plan = case.quaternions("planner")[-1]
    angle, axis = uncertainty.attitude_error(robot, plan)
    assert angle == nominal["base.attitude_error"]
    assert list(axis) == [nominal[f"base.attitude_error_axis.{c}"] for c in "xyz"]
    assert servicer_scenario.rotation_angle(plan, case.target_quaternion) < 1e-10


@pytest.fixture(scope="module")
def attitude_grid(tmp_path_factory):
    """Two targets at T = 5 s: level (T_min 4.3 s) and 20 deg pitch (T_min 5.2 s, refused)."""
    study = attitude_map.make_study(FMU_DIR, robot=ROBOT, rolls_deg=[0.0], pitches_deg=[0.0, 20.0], step=1e-3,
                                    planner_params={"T": 5.0}, chunk_size=1)
    table = engine.run_study(study, tmp_path_factory.mktemp("map"), workers=0, progress=False).table
    return study, table.to_pandas()


def test_a_reachable_grid_point_planned_and_run_on_its_own_ends_on_its_target(attitude_grid):
    study, df = attitude_grid
    row = df[df["reached"]].iloc[0]
    assert not isinstance(row["error"], str) and not isinstance(row["message"], str)
    target = {f"base.{a}_final": row[f"base.{a}_final"] for a in ("roll", "pitch", "theta")}
    case = servicer_scenario.run_servicer_case(FMU_DIR, {"T": 5.0} | target, settle=0.0, step=1e-3, progress=False)
    misses = servicer_scenario.attitude_misses(case)
    assert misses["robot_T"] < 1e-6
    assert row["final_attitude_miss"] == misses["robot_T"]
    peak = max(r["V"] for r in servicer_scenario.joint_table(case))
    assert row["peak_voltage"] == peak and 0 < peak < study.config["robot"]["V_max"]
    assert row["residual"] == case.calculated["planner.residual"] <= 1e-10
    assert row["iterations"] == case.calculated["planner.iterations"] > 0
    assert row["T_min"] == case.calculated["T_min"] < 5.0


def test_a_refused_grid_point_carries_the_planners_message(attitude_grid):
    study, df = attitude_grid
    row = df[~df["reached"]].iloc[0]
    assert not isinstance(row["error"], str) and math.isnan(row["peak_voltage"])
    planner = study.config["planner"] | {f"base.{a}_final": row[f"base.{a}_final"] for a in ("roll", "pitch", "theta")}
    alone = scenario.probe_planner(servicer_scenario.fmu_paths(FMU_DIR)["planner"], planner)
    assert not alone.accepted
    refusal = alone.errors[-1].split(": ", 1)[1]  # after the FMI function's name
    assert "shorter than T_min" in refusal and row["message"].endswith(refusal)
    t_min = float(refusal.split("T_min = ")[1].split(" s")[0])
    assert row["T_min"] == t_min > 5.0
    assert attitude_map.refusal_kind(row["message"]) == "T < T_min"
