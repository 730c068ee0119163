"""spacerobot_fmu.fmu.Slave on the four kinds of FMU it takes: FMI 2.0 and 3.0, Co-Simulation and
Model Exchange, through the same calls (initialize, set/get by name, doStep). The FMI 2.0
Co-Simulation results of the same robot are the reference: FMI 3.0 Co-Simulation gives them bit
for bit (the same model behind the same integrator); Model Exchange, integrated by the slave with
FMPy's CVODE and restarted at every communication point, to the solver's tolerance."""

import math

import numpy as np
import pytest

from conftest import DIST
from interfaces import DIST3
from spacerobot_fmu.fmu import (
    CO_SIMULATION,
    MODEL_EXCHANGE,
    FMU2CoSimulationSlave,
    FMU2ModelExchangeSlave,
    FMU3CoSimulationSlave,
    FMU3ModelExchangeSlave,
    FMUError,
    Slave,
)
from spacerobot_fmu.paper.scenario import PlanningModel, planner_parameters

DEG = math.pi / 180.0
KINDS = [(2, CO_SIMULATION), (3, CO_SIMULATION), (2, MODEL_EXCHANGE), (3, MODEL_EXCHANGE)]
CLASSES = {(2, CO_SIMULATION): FMU2CoSimulationSlave, (3, CO_SIMULATION): FMU3CoSimulationSlave,
           (2, MODEL_EXCHANGE): FMU2ModelExchangeSlave, (3, MODEL_EXCHANGE): FMU3ModelExchangeSlave}

STEP, N_STEPS = 1e-2, 300
ROBOT_START = {"drive": 1, "base.theta": 0.0, "mission.q[2]": 30 * DEG, "balance.q[1]": 180 * DEG,
               "balance.q[2]": -30 * DEG}
ANGLES = ["base.theta", "mission.q[1]", "mission.q[2]", "balance.q[1]", "balance.q[2]"]
PLANNER = planner_parameters()  # the paper's plan, exact model, base to 5 deg
PLANNER_OUTPUTS = ["base.theta_plan", "mission.q_ref[1]", "mission.dq_ref[2]", "balance.ddq_ref[1]"]


def fmu_path(name: str, version: int):
    return (DIST if version == 2 else DIST3) / f"{name}.fmu"


def voltages(k: int) -> dict:
    """Voltage steps every 0.5 s on two motors, set at the communication points."""
    sign = (-1) ** (k // 50)
    return {"mission.V[1]": 0.3 * sign, "balance.V[2]": 0.2, "mission.V[2]": -0.1 * sign}


def run_robot(version: int, interface: str) -> np.ndarray:
    """The robot in voltage drive through one slave: ANGLES at every communication point."""
    with Slave(fmu_path("SpaceRobot", version), interface=interface) as robot:
        assert type(robot) is CLASSES[(version, interface)]
        robot.initialize(ROBOT_START, stop_time=N_STEPS * STEP)
        rows = [robot.get_many(ANGLES)]
        for k in range(N_STEPS):
            robot.set_values(voltages(k))
            robot.doStep(k * STEP, STEP)
            rows.append(robot.get_many(ANGLES))
    return np.array(rows)


@pytest.fixture(scope="module")
def reference():
    return run_robot(2, CO_SIMULATION)


def test_fmi3_co_simulation_gives_the_fmi2_results_bit_for_bit(reference):
    fmi3 = run_robot(3, CO_SIMULATION)
    assert np.array_equal(fmi3.view(np.uint64), reference.view(np.uint64))
    assert np.abs(reference[-1] - reference[0]).max() > 0.05  # the robot moves


@pytest.mark.parametrize("version", [2, 3])
def test_model_exchange_follows_co_simulation_to_the_solvers_tolerance(reference, version):
    me = run_robot(version, MODEL_EXCHANGE)
    difference = np.abs(me - reference).max(axis=0)
    print(f"\nFMI {version}.0 ME (CVODE) vs FMI 2.0 CS: " + ", ".join(f"{n} {d:.1e}" for n, d in zip(ANGLES, difference)))
    # observed 3e-7 rad; a slave that ignored an input set between steps, or integrated the
    # step twice or not at all, misses by far more than 1e-2 rad
    assert difference.max() < 1e-6, dict(zip(ANGLES, difference))


@pytest.mark.parametrize("version, interface", KINDS)
def test_the_planner_gives_the_same_plan_through_every_kind_of_slave(version, interface):
    """Parameters of every type (Int32/Integer, Boolean, Float64/Real) by name, outputs that are
    closed-form functions of time: each kind of slave gives the FMI 2.0 Co-Simulation values."""
    def plan(version, interface):
        with Slave(fmu_path("PolynomialPlanner", version), interface=interface) as planner:
            planner.initialize(PLANNER)
            assert planner.get("planning_model") == PlanningModel.EXACT and planner.get("split_auto") is True
            rows = []
            for k in range(40):
                planner.doStep(k * 0.25, 0.25)
                rows.append(planner.get_many(PLANNER_OUTPUTS))
        return np.array(rows)

    ours, theirs = plan(version, interface), plan(2, CO_SIMULATION)
    assert np.abs(ours - theirs).max() < 1e-12
    assert ours[-1, 0] == pytest.approx(5 * DEG, abs=1e-12)


@pytest.mark.parametrize("version, interface", KINDS)
def test_a_refusal_reaches_the_instances_messages_and_the_error(version, interface):
    with Slave(fmu_path("PolynomialPlanner", version), "refused", interface=interface) as planner:
        with pytest.raises(FMUError) as err:
            planner.initialize({"base.theta_final": 20 * DEG})
        assert "reachable: base.theta_final in [" in err.value.message
        assert planner.error_messages() and err.value.instance == "refused"


def test_a_slave_class_refuses_an_fmu_of_another_version():
    with pytest.raises(ValueError, match="FMI 3.0, this class runs FMI 2"):
        FMU2CoSimulationSlave(fmu_path("Oscillator", 3))
