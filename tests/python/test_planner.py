"""PolynomialPlanner.fmu under FMPy: the paper's configurations planned with the automatic b4
and split match the Rust planner core, the boundary conditions hold, and the paper's printed
example (b4 = 20) is refused at initialization with a message that says what is feasible."""

import json
import math
import subprocess

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException

from conftest import DIST, ROOT
from spacerobot_fmu import Slave

FMU = DIST / "PolynomialPlanner.fmu"
DEG = math.pi / 180.0
TIMES = [0.0, 0.5, 2.5, 5.0, 7.25, 9.9, 10.0, 12.0]


@pytest.fixture(scope="module")
def planner(tmp_path_factory):
    if not FMU.is_file():
        pytest.fail(f"{FMU} is missing: run `make fmus` first")
    md = read_model_description(str(FMU))
    unzipdir = extract(str(FMU), unzipdir=str(tmp_path_factory.mktemp("planner")))
    return md, unzipdir


def instantiate(planner):
    """A planner instance, its value references and its log messages ((status, category,
    text) tuples, this instance's only)."""
    md, unzipdir = planner
    slave = Slave(FMU, "planner", unzip_dir=unzipdir, logging_on=True)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    return slave, vr, slave.messages


def core_reference(times):
    """The Rust planner core's samples (cargo example), keyed by output name."""
    out = subprocess.run(
        ["cargo", "run", "--release", "--quiet", "--example", "plan_samples", "--"]
        + [repr(t) for t in times],
        cwd=ROOT,
        check=True,
        capture_output=True,
        text=True,
    ).stdout
    return [json.loads(line) for line in out.splitlines()]


def test_paper_plan_through_fmpy_matches_the_core(planner):
    md, _ = planner
    slave, vr, messages = instantiate(planner)
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    assert any("reachable" in m for _, _, m in messages), messages
    reference = core_reference(TIMES)
    names = [n for n in reference[0] if n != "t"]
    t = 0.0
    for ref in reference:
        h = ref["t"] - t
        if h > 0:
            slave.doStep(t, h)
            t = ref["t"]
        got = slave.getReal([vr[n] for n in names])
        for name, value in zip(names, got):
            assert value == ref[name], (ref["t"], name, value, ref[name])
    final = dict(zip(names, slave.getReal([vr[n] for n in names])))
    # The robot reaches the paper's final joint configuration and the base the 5° target.
    assert abs(final["mission.theta_ref[1]"] - 30 * DEG) < 1e-12
    assert abs(final["balance.theta_ref[2]"] - 100 * DEG) < 1e-12
    assert abs(final["base.theta_plan"] - 5 * DEG) < 1e-12
    lo, hi = slave.getReal([vr["base.theta_final_min"], vr["base.theta_final_max"]])
    assert lo < 5 * DEG < hi
    slave.terminate()
    slave.freeInstance()


def test_c_stays_within_its_bounds_along_the_plan(planner):
    slave, vr, _ = instantiate(planner)
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    worst = 0.0
    for k in range(1000):
        slave.doStep(k * 0.01, 0.01)
        c = slave.getReal([vr["mission.c"], vr["balance.c"]])
        assert all(np.isfinite(c))
        worst = max(worst, *map(abs, c))
    assert worst <= 1.0
    slave.freeInstance()


def test_papers_printed_example_is_refused_with_what_is_feasible(planner):
    slave, vr, messages = instantiate(planner)
    slave.setupExperiment(startTime=0.0)
    for arm in ("mission", "balance"):
        slave.setBoolean([vr[f"{arm}.b4_auto"]], [False])
        slave.setReal([vr[f"{arm}.b4"]], [20.0])
    slave.setReal([vr["base.theta_final"]], [5 * DEG])
    slave.enterInitializationMode()
    with pytest.raises(FMICallException) as info:
        slave.exitInitializationMode()
    assert info.value.status >= 3
    errors = "\n".join(m for status, _, m in messages if status >= 3)
    for expected in ("mission: b4 = 20", "balance: b4 = 20", "constraint (23)", "feasible b4 for mission", "reachable"):
        assert expected in errors, errors
    slave.freeInstance()


def test_unreachable_base_target_is_refused(planner):
    slave, vr, messages = instantiate(planner)
    slave.setupExperiment(startTime=0.0)
    slave.setReal([vr["base.theta_final"]], [20 * DEG])
    slave.enterInitializationMode()
    with pytest.raises(FMICallException):
        slave.exitInitializationMode()
    errors = "\n".join(m for status, _, m in messages if status >= 3)
    assert "out of reach" in errors and "reachable" in errors, errors
    slave.freeInstance()


@pytest.mark.parametrize("name,value", [("T", 0.0), ("T", -1.0), ("mission.m[1]", 0.0)])
def test_impossible_parameters_are_refused(planner, name, value):
    slave, vr, _ = instantiate(planner)
    slave.setupExperiment(startTime=0.0)
    try:
        slave.setReal([vr[name]], [value])
    except FMICallException:
        slave.freeInstance()  # refused already at the set (min/max)
        return
    slave.enterInitializationMode()
    with pytest.raises(FMICallException):
        slave.exitInitializationMode()
    slave.freeInstance()


def test_the_papers_planning_model_reproduces_the_previous_planner_bit_for_bit(planner):
    """planning_model = 1 is the paper's model exactly as the planner was before the exact model
    came: every output and calculated parameter of the previous PolynomialPlanner.fmu (recorded in
    tests/python/data/planner_paper_model_reference.json) at the same times, bit for bit."""
    reference = json.loads((ROOT / "tests/python/data/planner_paper_model_reference.json").read_text())
    slave, vr, _ = instantiate(planner)
    slave.setupExperiment(startTime=0.0)
    slave.setInteger([vr["planning_model"]], [1])
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    names = [n for n in reference[0] if n != "t"]
    t = 0.0
    for row in reference:
        target = float(row["t"])
        if target > t:
            slave.doStep(t, target - t)
            t = target
        for name in names:
            assert repr(slave.getReal([vr[name]])[0]) == row[name], (t, name)
    slave.freeInstance()


def test_the_exact_model_ends_the_plan_on_the_target_and_reports_its_range(planner):
    slave, vr, messages = instantiate(planner)
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    lo, hi = slave.getReal([vr["base.theta_final_min"], vr["base.theta_final_max"]])
    # the exact model's range, narrower than the paper's [0.32°, 6.92°]
    assert 0.9 * DEG < lo < 1.2 * DEG and 5.2 * DEG < hi < 5.5 * DEG, (lo / DEG, hi / DEG)
    assert any("exact model (planning_model = 2)" in m for _, _, m in messages), messages
    slave.doStep(0.0, 10.0)
    assert abs(slave.getReal([vr["base.theta_plan"]])[0] - 5 * DEG) < 1e-12
    slave.freeInstance()
