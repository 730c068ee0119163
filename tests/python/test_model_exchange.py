"""Model Exchange under FMPy's CVODE, FMI 2.0 and FMI 3.0, against Co-Simulation.

The robot: the voltages the servo applies in the paper scenario (planner -> robot, make demo's
co-simulation, recorded at every 1 ms communication point) drive the robot in voltage drive,
held piecewise constant. FMI 2.0 Co-Simulation gets them at its communication points; FMPy's
Model Exchange loop gets them as input events (an input table with a step at each change:
FMPy stops CVODE there, enters Event Mode and restarts the solver; an input that changes
without an event would be seen late, since CVODE integrates past its output points). Joint
angles and base attitude agree to 1e-6 rad over 10 s with the voltages held 20 ms; with 1 ms
holds the 10 000 CVODE restarts cost accuracy at rtol 1e-10 (about 5e-6 rad; 5e-8 rad at 1e-12). The
Co-Simulation integrator is exact to ~1e-13 here (one Dormand-Prince step per millisecond on
these slow dynamics), so the differences are CVODE's. Momentum stays zero to the solver's
tolerance. Plus the Oscillator against its closed form, the planner's closed-form outputs
against Co-Simulation, the 3D servicer, and the quaternion's norm under CVODE."""

import numpy as np
import pytest
from fmpy import simulate_fmu

import fmi_versions as fv
from conftest import oscillator_exact

RTOL = 1e-10


def held_table(every: int):
    """The paper voltages of every `every`-th communication point, each held `every` ms, as an
    FMPy input table with a step (an input event) at each change."""
    V = fv.paper_voltages()
    ks = np.arange(0, fv.N_STEPS, every)
    table = np.zeros(2 * len(ks), dtype=V.dtype)
    table["time"][0::2] = V["time"][ks]
    table["time"][1::2] = V["time"][np.minimum(ks + every, fv.N_STEPS)]
    for v in fv.VOLTAGES:
        table[v][0::2] = V[v][ks]
        table[v][1::2] = V[v][ks]
    return table


def co_simulation(version: int, every: int, names):
    """The robot in voltage drive through Co-Simulation, 1 ms steps, the voltages held `every`
    ms: `names` at every millisecond."""
    V = fv.paper_voltages()
    robot = fv.Instance("SpaceRobot", version, "CS")
    robot.initialize(fv.VOLTAGE_DRIVE, stop_time=fv.T_MOTION)
    put, read = robot.writer(fv.VOLTAGES), robot.reader(names)
    rows = [read()]
    for k in range(fv.N_STEPS):
        if k % every == 0:
            put([V[v][k] for v in fv.VOLTAGES])
        t, t_next = fv.time_at(k), fv.time_at(k + 1)
        robot.step(t, t_next - t)
        rows.append(read())
    robot.free()
    return np.array(rows)


def model_exchange(version: int, every: int, names, rtol: float = RTOL):
    result = simulate_fmu(
        str(fv.fmu_path("SpaceRobot", version)), fmi_type="ModelExchange", solver="CVode",
        relative_tolerance=rtol, stop_time=fv.T_MOTION, output_interval=fv.STEP,
        start_values=fv.VOLTAGE_DRIVE, input=held_table(every), output=names, record_events=False)
    times, first = np.unique(result["time"], return_index=True)
    assert len(times) == fv.N_STEPS + 1
    return np.array([result[n][first] for n in names]).T


NAMES = fv.ANGLES + fv.MOMENTUM + ["base.attitude.w", "base.attitude.x", "base.attitude.y", "base.attitude.z"]
N_ANGLES, N_MOMENTUM = len(fv.ANGLES), len(fv.MOMENTUM)


@pytest.fixture(scope="module")
def reference():
    return {every: co_simulation(2, every, NAMES[: N_ANGLES + N_MOMENTUM]) for every in (1, 20)}


@pytest.mark.parametrize("version", [2, 3])
def test_robot_under_cvode_agrees_with_co_simulation_to_1e_6_rad(reference, version, record_property):
    me = model_exchange(version, 20, NAMES)
    cs = reference[20]
    angles = np.abs(me[:, :N_ANGLES] - cs[:, :N_ANGLES]).max(axis=0)
    record_property("max angle difference", float(angles.max()))
    print(f"\nFMI {version}.0 ME (CVODE, rtol {RTOL}) vs FMI 2.0 CS, voltages held 20 ms: "
          + ", ".join(f"{n} {d:.2e}" for n, d in zip(fv.ANGLES, angles)) + " rad")
    assert angles.max() < 1e-6, dict(zip(fv.ANGLES, angles))
    # the robot really moves
    assert np.abs(cs[-1, :N_ANGLES] - cs[0, :N_ANGLES]).max() > 0.5
    momentum = me[:, N_ANGLES:N_ANGLES + N_MOMENTUM]
    drift = np.abs(momentum - momentum[0]).max(axis=0)
    print("momentum drift: " + ", ".join(f"{n} {d:.1e}" for n, d in zip(fv.MOMENTUM, drift)))
    # zero momentum to the solver's tolerance (the base alone carries ~400 kg x 0.05 m/s)
    assert drift.max() < 1e-7
    assert np.abs(cs[:, N_ANGLES:] - cs[0, N_ANGLES:]).max() < 1e-12
    # the integrated quaternion stays a rotation without events (norm-restoring term)
    q = me[:, N_ANGLES + N_MOMENTUM:]
    assert np.abs(np.linalg.norm(q, axis=1) - 1.0).max() < 1e-9


def test_one_millisecond_holds_cost_cvode_restarts(reference):
    """The paper scenario's own 1 ms voltages: at rtol 1e-10 CVODE's 10 000 restarts leave
    4.9e-6 rad; at 1e-12 the difference drops a hundredfold (4.8e-8 rad), so it is CVODE's
    tolerance, not the model: Model Exchange follows the real inputs to 1e-7 rad."""
    differences = {}
    for rtol in (RTOL, 1e-12):
        me = model_exchange(2, 1, NAMES[:N_ANGLES], rtol)
        differences[rtol] = np.abs(me - reference[1][:, :N_ANGLES]).max()
    print("\nvoltages held 1 ms (10 000 input events): max angle difference "
          + ", ".join(f"{d:.2e} rad at rtol {r:g}" for r, d in differences.items()))
    assert differences[RTOL] < 1e-5
    assert differences[1e-12] < 1e-7


@pytest.mark.parametrize("version", [2, 3])
def test_oscillator_under_cvode_and_euler_follows_the_closed_form(version):
    path = str(fv.fmu_path("Oscillator", version))
    m, c, k, x0, v0, force = 2.0, 0.8, 18.0, -0.3, 1.5, 2.0
    start = {"m": m, "c": c, "k": k, "x0": x0, "v0": v0, "F": force}
    # FMPy's Euler takes one step per output interval
    for solver, interval, tol in (("CVode", 1e-2, 1e-8), ("Euler", 1e-3, 2e-2)):
        result = simulate_fmu(path, fmi_type="ModelExchange", solver=solver, relative_tolerance=RTOL,
                              stop_time=2.0, output_interval=interval, start_values=start,
                              output=["x", "v", "der(x)", "der(v)"])
        exact = np.array([oscillator_exact(m, c, k, force, x0, v0, t) for t in result["time"]])
        assert np.abs(result["x"] - exact[:, 0]).max() < tol, solver
        assert np.abs(result["v"] - exact[:, 1]).max() < 10 * tol, solver
        # the derivative variables are the right-hand side
        np.testing.assert_allclose(result["der(x)"], result["v"], rtol=0, atol=1e-12)
        np.testing.assert_allclose(result["der(v)"], (force - c * result["v"] - k * result["x"]) / m, atol=1e-9)


@pytest.mark.parametrize("version", [2, 3])
def test_planner_outputs_are_closed_form_functions_of_time(version):
    names = [f"{arm}.{kind}[{i}]" for kind in ("q_ref", "dq_ref", "ddq_ref") for arm in fv.ARMS for i in fv.JOINTS]
    names.append("base.theta_plan")
    me = simulate_fmu(str(fv.fmu_path("PolynomialPlanner", version)), fmi_type="ModelExchange",
                      stop_time=fv.T_MOTION, output_interval=0.05, start_values=fv.PLANNER_PARAMETERS,
                      output=names)
    cs = fv.paper_scenario(2)
    for name in names:
        expected = np.interp(me["time"], fv.column(cs, "time"), fv.column(cs, f"planner.{name}"))
        # the Co-Simulation rows are at multiples of 1 ms, so 0.05 s falls on them
        assert np.abs(me[name] - expected).max() < 1e-12, name
    assert np.abs(me["base.theta_plan"][-1] - 5.0 * fv.DEG) < 1e-12


@pytest.mark.parametrize("version", [2, 3])
def test_the_3d_servicer_under_cvode_agrees_with_co_simulation(version):
    start = {"grapple.V[1]": 2.0, "boom.V[2]": -1.0, "base.roll": 0.1}
    names = ["base.theta", "base.roll", "base.pitch", "grapple.q[1]", "boom.q[2]", "system.L.x", "system.L.z",
             "base.quaternion.w"]
    kwargs = dict(stop_time=2.0, output_interval=1e-2, start_values=start, output=names)
    me = simulate_fmu(str(fv.fmu_path("Servicer", version)), fmi_type="ModelExchange", solver="CVode",
                      relative_tolerance=RTOL, **kwargs)
    cs = simulate_fmu(str(fv.fmu_path("Servicer", 2)), fmi_type="CoSimulation", **kwargs)
    for name in names[:5]:
        assert np.abs(me[name] - cs[name]).max() < 1e-6, name
    assert np.abs(cs["grapple.q[1]"][-1] - cs["grapple.q[1]"][0]) > 0.1
    for name in ("system.L.x", "system.L.z"):
        assert np.abs(me[name]).max() < 1e-7, name
