"""FMI 3.0 Co-Simulation through FMPy's FMU3Slave gives the FMI 2.0 results bit for bit (the
same model behind the same integrator): make demo's planner -> robot co-simulation (servo
drive, 1 ms, 10 s, an FMPy master loop), and FMPy's own simulate_fmu loop on every FMU."""

import numpy as np
import pytest
from fmpy import simulate_fmu

import fmi_versions as fv


def first_difference(a, b, names):
    row, col = np.argwhere(a.view(np.uint64) != b.view(np.uint64))[0]
    return f"t = {a[row, 0]}: {names[col]} {a[row, col]!r} (FMI 2.0) vs {b[row, col]!r} (FMI 3.0)"


def test_the_paper_scenario_with_fmi3_fmus_is_bit_identical_to_fmi2():
    rows2, names = fv.paper_scenario(2)
    rows3, names3 = fv.paper_scenario(3)
    assert names3 == names
    assert rows2.shape == rows3.shape == (fv.N_STEPS + 1, len(names))
    if not np.array_equal(rows2.view(np.uint64), rows3.view(np.uint64)):
        pytest.fail(first_difference(rows2, rows3, names))
    # it is the demo's motion: every joint reaches its target, momentum stays zero
    final = rows3[-1]
    for arm, i in ((a, i) for a in fv.ARMS for i in fv.JOINTS):
        target = final[names.index(f"planner.{arm}.q_ref[{i}]")]
        assert abs(final[names.index(f"robot.{arm}.q[{i}]")] - target) < 1e-3
    for n in fv.MOMENTUM:
        assert np.abs(fv.column((rows3, names), f"robot.{n}")).max() < 1e-12
    print(f"\n{len(names)} columns x {len(rows3)} points bit-identical; final base attitude "
          f"{final[names.index('robot.base.theta')] / fv.DEG:.4f} deg")


CASES = {
    "Oscillator": dict(start_values={"F": 1.0, "c": 0.3}, output=["x", "v", "steps"]),
    "SpaceRobot": dict(start_values={"mission.V[1]": 0.5, "balance.V[2]": -0.2},
                       output=["base.theta", "mission.q[2]", "mission.tip.x", "system.L.z", "mission.voltage[1]"]),
    "Servicer": dict(start_values={"grapple.V[1]": 2.0, "boom.V[2]": -1.0},
                     output=["base.theta", "base.quaternion.x", "grapple.q[1]", "boom.tip.z", "system.L.x"]),
    "PolynomialPlanner": dict(start_values=fv.PLANNER_PARAMETERS,
                              output=["mission.q_ref[1]", "balance.ddq_ref[2]", "base.theta_plan"]),
}


@pytest.mark.parametrize("name", sorted(CASES))
def test_simulate_fmu_gives_the_same_bits_in_both_versions(name):
    kwargs = dict(fmi_type="CoSimulation", stop_time=2.0, output_interval=2e-3, **CASES[name])
    r2 = simulate_fmu(str(fv.fmu_path(name, 2)), **kwargs)
    r3 = simulate_fmu(str(fv.fmu_path(name, 3)), **kwargs)
    assert len(r2) == len(r3) == 1001
    for out in CASES[name]["output"]:
        a, b = np.asarray(r2[out], dtype=np.float64), np.asarray(r3[out], dtype=np.float64)
        assert np.array_equal(a.view(np.uint64), b.view(np.uint64)), out
    assert np.abs(np.asarray(r3[CASES[name]["output"][0]], dtype=float)).max() > 0
