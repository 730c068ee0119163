"""The studies (spacerobot_fmu.studies) on the paper's FMUs: the same seeded study gives the same
table serially and on LocalClusters of 1 and 2 workers; a killed study resumes to the same
table; a worker that dies is replaced without duplicate rows; refused samples carry the FMU's
message; zero spread reproduces the nominal run and the demo; the reachability map at the paper's
robot is the planner's own range."""

import math
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pyarrow.parquet as pq
import pytest

from conftest import assert_bit_identical
from spacerobot_fmu.paper import scenario
from spacerobot_fmu.studies import engine, reachability, runner, uncertainty
from spacerobot_fmu.studies.__main__ import main as studies_main

ROOT = Path(__file__).resolve().parents[2]
FMU_DIR = Path(os.environ.get("COSIM_FMU_DIR", ROOT / "dist"))
DEG = math.pi / 180
SEEDED = dict(samples=16, spread=0.05, seed=7)


@pytest.fixture(scope="module")
def study():
    return uncertainty.make_study(FMU_DIR, chunk_size=4, **SEEDED)


@pytest.fixture(scope="module")
def serial(study, tmp_path_factory):
    """The seeded 16-sample study run serially in this process (the reference table)."""
    return engine.run_study(study, tmp_path_factory.mktemp("serial"), workers=0, progress=False).table


def test_the_seeded_study_is_a_real_spread(study, serial):
    df = serial.to_pandas()
    assert df["error"].isna().all(), df["error"].dropna().tolist()
    assert df["sample"].tolist() == list(range(16))
    # every sample is another robot, and the base really ends elsewhere
    assert df["base.m"].nunique() == 16 and df["balance.motor.J[2]"].nunique() == 16
    assert (df["base.I.xx"] == df["base.I.yy"]).all()
    assert df["base.theta_error"].std() > 1e-3
    rel = df["mission.m[2]"] / study.config["nominal"]["mission.m[2]"] - 1
    assert 0.02 < rel.std() < 0.1


@pytest.mark.parametrize("workers", [1, 2])
def test_local_clusters_give_the_serial_table_bit_for_bit(study, serial, workers, tmp_path):
    info = engine.run_study(study, tmp_path, workers=workers, progress=False)
    assert info.engine == f"LocalCluster({workers} workers)"
    assert_bit_identical(info.table, serial)
    assert_bit_identical(pq.read_table(tmp_path / "results.parquet"), serial)
    assert len(list((tmp_path / "chunks").glob("chunk-*.parquet"))) == 4


def test_a_killed_study_resumes_to_the_uninterrupted_table(serial, tmp_path):
    out = tmp_path / "study"
    args = ["uncertainty", "--samples", "16", "--spread", "0.05", "--seed", "7", "--chunk-size", "2",
            "--workers", "0", "--fmus", str(FMU_DIR), "--out", str(out), "--no-plots", "--no-progress"]
    child = subprocess.Popen([sys.executable, "-m", "spacerobot_fmu.studies", *args],
                             stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    deadline = time.monotonic() + 120
    while len(list(out.glob("chunks/chunk-*.parquet"))) < 2:
        assert child.poll() is None, child.stderr.read().decode()
        assert time.monotonic() < deadline
        time.sleep(0.01)
    child.send_signal(signal.SIGKILL)
    child.wait()
    done = sorted(out.glob("chunks/chunk-*.parquet"))
    assert 2 <= len(done) < 8, "the study was not interrupted"
    before = {p.name: p.stat().st_mtime_ns for p in done}
    assert not (out / "results.parquet").exists()
    # the same command without --resume refuses to clobber it
    assert studies_main(args) == 2
    assert studies_main(args + ["--resume"]) == 0
    after = {p.name: p.stat().st_mtime_ns for p in out.glob("chunks/chunk-*.parquet")}
    assert len(after) == 8
    assert all(after[n] == t for n, t in before.items()), "finished chunks were run again"
    resumed = pq.read_table(out / "results.parquet")
    assert resumed.column("sample").to_pylist() == list(range(16))
    assert_bit_identical(resumed, serial)


def test_a_dying_worker_is_replaced_and_its_chunk_rerun_once(study, serial, tmp_path, monkeypatch):
    marker = tmp_path / "crashed"
    monkeypatch.setenv(runner.CRASH_ENV, f"2:{marker}")  # inherited by the cluster's workers
    info = engine.run_study(study, tmp_path / "out", workers=2, progress=False)
    assert marker.exists(), "no worker died"
    assert int(marker.read_text()) != os.getpid()
    assert_bit_identical(info.table, serial)


def test_refused_samples_carry_the_fmus_message_and_the_study_completes(study, serial, tmp_path):
    bad = uncertainty.make_study(FMU_DIR, chunk_size=4, **SEEDED)
    bad.samples[5]["mission.I[2]"] = 0.05  # above ixx + iyy = 0.04 of the link: not a rigid body
    df = engine.run_study(bad, tmp_path / "bad", workers=0, progress=False).table.to_pandas()
    ref = serial.to_pandas()
    assert df.loc[5, "error"].startswith("robot: fmi2")  # the instance, then the FMU's own words
    assert "mission.I[2]" in df.loc[5, "error"] and "at most the sum of the other two" in df.loc[5, "error"]
    assert math.isnan(df.loc[5, "base.theta_error"])
    others = df.index != 5
    assert df.loc[others, "error"].isna().all()
    # the instance refused, was reset and went on: the next samples are the reference's
    np.testing.assert_array_equal(df.loc[others, "base.theta_error"], ref.loc[others, "base.theta_error"])

    far = uncertainty.make_study(FMU_DIR, samples=3, chunk_size=2, planner_params={"base.theta_final": 20 * DEG})
    df = engine.run_study(far, tmp_path / "far", workers=0, progress=False).table.to_pandas()
    assert len(df) == 3
    for message in df["error"]:
        assert message.startswith("planner: fmi2")
        assert "out of reach" in message and "reachable" in message


def test_zero_spread_gives_the_nominal_run_and_the_demos_attitude_error(tmp_path):
    # at the demo's step (the studies' default is coarser)
    nominal_study = uncertainty.make_study(FMU_DIR, samples=4, spread=0.0, chunk_size=2, step=scenario.STEP)
    df = engine.run_study(nominal_study, tmp_path, workers=0, progress=False).table.to_pandas()
    nominal = uncertainty.nominal_row(nominal_study)
    for name, value in nominal_study.config["nominal"].items():
        assert (df[name] == value).all(), name
    for name, value in nominal.items():
        if name not in ("sample", "error"):
            assert (df[name] == value).all(), name
    # the demo's paper case, bit for bit: the exact planner's plan against the real robot
    case = scenario.run_planned_case("demo", FMU_DIR, progress=False)
    demo_error = case["robot.base.theta"][-1] - case["planner.base.theta_plan"][-1]
    assert nominal["base.theta_error"] == demo_error
    assert 0 < abs(demo_error) < 1e-11  # the servo's residue, not a default value


def test_reachability_at_the_papers_robot_is_the_planners_range(tmp_path):
    st = reachability.make_study(FMU_DIR, masses=[0.0, 4.0, 10.0], inertias=[0.4, 1.0], chunk_size=4)
    df = engine.run_study(st, tmp_path, workers=0, progress=False).table.to_pandas().set_index(["base.m", "base.I"])
    planner = scenario.fmu_paths(FMU_DIR)["planner"]
    paper = df.loc[(4.0, 0.4)]
    lo, hi = scenario.reachable_base_range(planner, scenario.planner_parameters())
    assert (paper["theta_final_min"], paper["theta_final_max"]) == (lo, hi)
    assert paper["target_reachable"] and paper["range_from"] == "calculated"
    # Fig. 9's heavy base cannot reach 5 deg: the range comes from the planner's refusal, exactly
    heavy = df.loc[(10.0, 1.0)]
    assert not heavy["target_reachable"]
    params = scenario.planner_parameters() | {"base.m": 10.0, "base.I.xx": 1.0, "base.I.yy": 1.0, "base.I.zz": 1.0}
    named = scenario.reachable_base_range(planner, params)  # the refusal's 9 decimals
    np.testing.assert_allclose([heavy["theta_final_min"], heavy["theta_final_max"]], named, rtol=0, atol=1e-9)
    inside = scenario.probe_planner(planner, params | {"base.theta_final": sum(named) / 2})
    assert inside.accepted
    assert heavy["theta_final_min"] == inside.calculated["base.theta_final_min"]
    assert heavy["theta_final_max"] == inside.calculated["base.theta_final_max"]
    assert heavy["theta_final_max"] < 5 * DEG
    # an impossible robot is a row with the planner's message
    for inertia in (0.4, 1.0):
        message = df.loc[(0.0, inertia), "error"]
        assert message.startswith("planner: fmi2") and "base.m = 0: must be finite and > 0" in message


def test_an_existing_cluster_from_the_environment_variable(study, serial, tmp_path, monkeypatch):
    from dask.distributed import LocalCluster

    with LocalCluster(n_workers=1, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        monkeypatch.setenv(engine.SCHEDULER_ENV, cluster.scheduler_address)
        info = engine.run_study(study, tmp_path, workers=0, progress=False)  # the address wins
        assert info.engine == f"scheduler {cluster.scheduler_address}"
    assert_bit_identical(info.table, serial)


def test_command_line_values_take_the_declared_types_and_unknown_names_are_refused():
    from spacerobot_fmu.studies.arguments import assignments, grid

    planner = scenario.fmu_paths(FMU_DIR)["planner"]
    values = assignments(["split_auto=false", "T=8", "mission.b4=0.25"], planner, "--planner-param")
    assert values == {"split_auto": False, "T": 8.0, "mission.b4": 0.25}
    assert type(values["split_auto"]) is bool and type(values["T"]) is float
    with pytest.raises(SystemExit, match="declares no such variable"):
        assignments(["planning_modle=2"], planner, "--planner-param")
    with pytest.raises(SystemExit, match="expected NAME=VALUE"):
        assignments(["T"], planner, "--planner-param")
    assert grid("1,2.5") == [1.0, 2.5]
    assert grid("1:100:3") == [1.0, 10.0, 100.0]
