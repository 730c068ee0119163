"""The general planner drives its robot: ServicerPlanner.fmu -> Servicer.fmu (servo drive, its
geared rotors included) at a 1 ms communication step, references connected by name, the
shipped scenario (10 deg about (1, 2, 2)/3 while two arms move, T = 20 s).

The plan is exact (planner.residual <= 1e-10 rad) and the servo tracks it; what is left at the
end is the tracking error, bounded here at 1e-9 rad for the base attitude and the joints
(typically 4e-12 and 1e-12 rad), and the planned attitude stays within that bound of the
robot's along the whole motion (typically 5e-11 rad)."""

import numpy as np
import pytest

from conftest import DIST
from spacerobot_fmu.fmu import Slave
from spacerobot_fmu.paper.servicer_scenario import rotation_angle, zyx_quaternion

STEP = 1e-3


@pytest.fixture(scope="module")
def run():
    planner = Slave(DIST / "ServicerPlanner.fmu", "planner")
    robot = Slave(DIST / "Servicer.fmu", "robot")
    try:
        planner.initialize()
        robot.initialize({"drive": 2})
        refs = [n for n in planner.names("output") if "_ref[" in n and n in robot.variables]
        ref_vr, robot_vr = planner.value_references(refs), robot.value_references(refs)
        quat = [f"base.quaternion.{c}" for c in "wxyz"]
        plan_quat = [f"base.quaternion_plan.{c}" for c in "wxyz"]
        joints = [n for n in robot.names("output") if ".q[" in n]
        duration = planner.get("T")
        worst_along = 0.0
        t = 0.0
        while t < duration + 1.0 - 1e-9:
            robot.setReal(robot_vr, planner.getReal(ref_vr))
            planner.doStep(t, STEP)
            robot.doStep(t, STEP)
            t += STEP
            worst_along = max(worst_along, float(rotation_angle(np.array(robot.get_many(quat)),
                                                            np.array(planner.get_many(plan_quat)))))
        target = zyx_quaternion(planner.get("base.roll_final"), planner.get("base.pitch_final"),
                                   planner.get("base.theta_final"))
        q_final = [planner.get(n.replace(".q[", ".q_final[")) for n in joints]
        return {
            "residual": planner.get("planner.residual"),
            "miss": float(rotation_angle(np.array(robot.get_many(quat)), target)),
            "plan_miss": float(rotation_angle(np.array(planner.get_many(plan_quat)), target)),
            "joint_miss": max(abs(q - f) for q, f in zip(robot.get_many(joints), q_final)),
            "worst_along": worst_along,
        }
    finally:
        planner.close()
        robot.close()


def test_the_plan_is_exact(run):
    assert run["residual"] <= 1e-10
    assert run["plan_miss"] <= 1e-10


def test_the_robot_ends_on_the_target_attitude_and_joint_angles(run):
    print(run)
    assert run["miss"] < 1e-9, run
    assert run["joint_miss"] < 1e-9, run


def test_the_planned_attitude_follows_the_robot_throughout(run):
    assert run["worst_along"] < 1e-9, run
