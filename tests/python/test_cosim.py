"""Unit tests of the generic co-simulation master (spacerobot_fmu.cosim) and the SSP path
(spacerobot_fmu.ssp) with the Oscillator test FMU (damped spring-mass: parameters m, c, k, start
values x0, v0, input F, outputs x, v)."""

import csv
import os
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from spacerobot_fmu import cosim, ssp


@pytest.fixture(scope="module")
def osc(request):
    """dist/Oscillator.fmu (conftest's oscillator_fmu), or $COSIM_OSCILLATOR_FMU."""
    override = os.environ.get("COSIM_OSCILLATOR_FMU")
    return Path(override) if override else Path(request.getfixturevalue("oscillator_fmu"))

# a: k = 2, released from x = 1; b: at rest at 0, more damping; each one's x pushes the other
PARAMETERS = {"a": {"k": 2.0, "c": 0.1, "x0": 1.0}, "b": {"k": 1.0, "c": 0.3, "x0": 0.0}}
COUPLING = [("a.x", "b.F"), ("b.x", "a.F")]
RECORD = ["a.x", "a.v", "b.x", "b.v"]


def coupled(osc, **kwargs):
    kw = dict(parameters=PARAMETERS, connections=COUPLING, connect_by_name=False, record=RECORD)
    kw.update(kwargs)
    return cosim.CoSimulation({"a": osc, "b": osc}, **kw)


def exact_coupled(t):
    """The coupled linear system solved exactly (state x_a, v_a, x_b, v_b; m = 1)."""
    (ka, ca), (kb, cb) = [(PARAMETERS[i]["k"], PARAMETERS[i]["c"]) for i in "ab"]
    a = np.array([[0, 1, 0, 0], [-ka, -ca, 1, 0], [0, 0, 0, 1], [1, 0, -kb, -cb]], dtype=float)
    w, v = np.linalg.eig(a)
    x0 = np.array([1.0, 0.0, 0.0, 0.0])
    coef = np.linalg.solve(v, x0)
    return np.real((v * np.exp(np.outer(t, w))[:, None, :]) @ coef)


def as_matrix(results):
    return results.view(np.float64).reshape(len(results), -1)


def test_single_oscillator_matches_the_damped_solution(osc):
    with cosim.CoSimulation({"o": osc}, parameters={"o": {"k": 4.0, "c": 0.0, "x0": 0.5}}) as sim:
        sim.run(3.0, 0.01)
        r = sim.results()
    assert r.dtype.names[:3] == ("time", "o.x", "o.v")  # default: every output
    assert len(r) == 301 and r["time"][-1] == pytest.approx(3.0, abs=1e-12)
    np.testing.assert_allclose(r["o.x"], 0.5 * np.cos(2.0 * r["time"]), atol=1e-8)
    np.testing.assert_allclose(r["o.v"], -1.0 * np.sin(2.0 * r["time"]), atol=1e-8)


def test_explicit_connections_converge_to_the_coupled_solution_at_first_order(osc):
    errors = []
    for h in (2e-3, 1e-3):
        with coupled(osc) as sim:
            sim.run(5.0, h)
            r = sim.results()
        exact = exact_coupled(r["time"])
        errors.append(np.abs(as_matrix(r)[:, 1:] - exact).max())
    # the coupling really acts (b is driven away from rest) and Jacobi's delay is O(h)
    assert errors[1] < 2e-3
    assert 1.7 < errors[0] / errors[1] < 2.3


def test_csv_round_trips_the_recorded_values(osc, tmp_path):
    with coupled(osc) as sim:
        sim.run(0.5, 1e-3)
        r = sim.results()
        path = sim.write_csv(tmp_path / "out" / "coupled.csv")
    with path.open() as f:
        rows = list(csv.reader(f))
    assert rows[0] == ["time", *RECORD]
    values = np.array([[float(x) for x in row] for row in rows[1:]])
    assert np.array_equal(values, as_matrix(r))


def test_varying_step_hits_every_requested_point_and_agrees_with_fixed_steps(osc):
    def step(t):
        return 1e-3 if t < 1.0 else 2.5e-3

    with coupled(osc) as sim:
        sim.run(2.0, step)
        r = sim.results()
    t = r["time"]
    assert t[-1] == pytest.approx(2.0, abs=1e-12)
    np.testing.assert_allclose(np.diff(t)[:999], 1e-3, rtol=1e-6)
    np.testing.assert_allclose(np.diff(t)[-10:], 2.5e-3, rtol=1e-6)
    assert len(t) == 1 + 1000 + 400
    exact = exact_coupled(t)
    assert np.abs(as_matrix(r)[:, 1:] - exact).max() < 5e-3


def test_save_restore_replays_bit_identically(osc):
    with coupled(osc) as sim:
        sim.run(1.0, 1e-3)
        state = sim.save_state()
        sim.run(2.0, 1e-3)
        first = sim.results().copy()
        sim.restore_state(state)
        assert sim.time == 1.0
        sim.run(2.0, 1e-3)
        second = sim.results()
        sim.free_state(state)
    assert len(first) == len(second) == 2001
    assert np.array_equal(as_matrix(first), as_matrix(second))
    # and an uninterrupted run gives the same numbers
    with coupled(osc) as sim:
        sim.run(2.0, 1e-3)
        assert np.array_equal(as_matrix(sim.results()), as_matrix(second))


def _md(*variables):
    return SimpleNamespace(
        modelVariables=[SimpleNamespace(name=n, causality=c, type=t) for n, c, t in variables]
    )


def test_connections_by_name_and_explicit_override():
    mds = {
        "planner": _md(("arm.q_ref[1]", "output", "Real"), ("x", "output", "Real")),
        "robot": _md(("arm.q_ref[1]", "input", "Real"), ("F", "input", "Real"), ("x", "output", "Real")),
        "probe": _md(("x", "input", "Real")),
    }
    with pytest.raises(ValueError, match="several instances"):
        cosim.resolve_connections(mds)
    links = cosim.resolve_connections(mds, [("robot.x", "probe.x")])
    assert sorted(map(str, links)) == ["planner.arm.q_ref[1] -> robot.arm.q_ref[1]", "robot.x -> probe.x"]
    links = cosim.resolve_connections(mds, [("planner.x", "robot.F"), ("robot.x", "probe.x")])
    assert "planner.x -> robot.F" in map(str, links)
    with pytest.raises(ValueError, match="causality"):
        cosim.resolve_connections(mds, [("robot.F", "probe.x")])


def test_unknown_names_are_reported(osc):
    with pytest.raises(KeyError, match="no variable 'spring'"):
        cosim.CoSimulation({"o": osc}, parameters={"o": {"spring": 1.0}})
    with pytest.raises(KeyError, match="no instance"):
        cosim.CoSimulation({"o": osc}, record=["p.x"])


def test_libcosim_runs_the_ssp_and_agrees_with_the_fmpy_master(osc, tmp_path):
    path = ssp.write_ssp(
        tmp_path / "Coupled.ssp",
        {"a": osc, "b": osc},
        parameters=PARAMETERS,
        connections=COUPLING,
        connect_by_name=False,
        step_size=1e-3,
        stop_time=2.0,
    )
    theirs = ssp.run_ssp_subprocess(path, 2.0, RECORD, step_size=1e-3)
    with coupled(osc) as sim:
        sim.run(2.0, 1e-3)
        ours = sim.results()[1:]
    assert theirs.dtype.names == ours.dtype.names
    assert len(theirs) == len(ours) == 2000
    assert np.abs(as_matrix(theirs) - as_matrix(ours)).max() < 1e-12
