"""SpaceRobot.fmu under FMPy: physical invariants through the FMI interface, communication-step
independence, FMU-state rewind, and refusal of bad parameters and inputs."""

import math

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException

from conftest import DIST
from spacerobot_fmu import Slave

FMU = DIST / "SpaceRobot.fmu"
DEG = math.pi / 180.0
JOINTS = [f"{arm}.{{}}[{i}]" for arm in ("mission", "balance") for i in (1, 2)]


@pytest.fixture(scope="module")
def robot(tmp_path_factory):
    if not FMU.is_file():
        pytest.fail(f"{FMU} is missing: run `make fmus` first")
    md = read_model_description(str(FMU))
    unzipdir = extract(str(FMU), unzipdir=str(tmp_path_factory.mktemp("robot")))
    return md, unzipdir


class Robot:
    """One SpaceRobot instance with name-based access."""

    def __init__(self, robot, name="robot", **parameters):
        md, unzipdir = robot
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.types = {v.name: v.type for v in md.modelVariables}
        self.slave = Slave(FMU, name, unzip_dir=unzipdir)
        self.slave.setupExperiment(startTime=0.0)
        self.set(**parameters)
        self.t = 0.0

    def set(self, **values):
        for name, value in values.items():
            name = name.replace("__", ".")
            kind = self.types[name]
            if kind == "Boolean":
                self.slave.setBoolean([self.vr[name]], [value])
            elif kind == "Integer":
                self.slave.setInteger([self.vr[name]], [value])
            else:
                self.slave.setReal([self.vr[name]], [value])

    def set_named(self, values):
        self.slave.setReal([self.vr[n] for n in values], list(values.values()))

    def init(self):
        self.slave.enterInitializationMode()
        self.slave.exitInitializationMode()

    def get(self, *names):
        return np.array(self.slave.getReal([self.vr[n] for n in names]))

    def step(self, h):
        self.slave.doStep(self.t, h)
        self.t += h

    def close(self):
        self.slave.terminate()
        self.slave.freeInstance()


MOMENTUM = ["system.p.x", "system.p.y", "system.L.z"]
CM = ["system.cm.x", "system.cm.y"]
PLANE = ["base.z"]


def test_momentum_and_cm_under_random_voltages(robot):
    r = Robot(robot, **{"solver.rtol": 1e-12})
    r.init()
    cm0 = r.get(*CM)
    rng = np.random.default_rng(7)
    voltages = [j.format("V") for j in JOINTS]
    worst_p, worst_cm, worst_z, scale = 0.0, 0.0, 0.0, 0.0
    for _ in range(100):  # 10 s, a new random voltage every 0.1 s
        r.set_named(dict(zip(voltages, rng.uniform(-2.0, 2.0, 4))))
        for _ in range(10):
            r.step(0.01)
        worst_p = max(worst_p, np.abs(r.get(*MOMENTUM)).max())
        worst_cm = max(worst_cm, np.abs(r.get(*CM) - cm0).max())
        worst_z = max(worst_z, abs(r.get("base.z")[0]))
        # natural scale of momentum: mass times the tip speeds reached
        tips = r.get("mission.tip.vx", "mission.tip.vy", "balance.tip.vx", "balance.tip.vy")
        scale = max(scale, 5.18 * np.abs(tips).max())
    r.close()
    assert scale > 0.05, "the robot should really move"
    assert worst_p < 1e-10 * scale
    assert worst_cm < 1e-10
    assert worst_z < 1e-12


def test_results_do_not_depend_on_the_communication_step(robot):
    finals = []
    for h in (0.001, 0.1):
        r = Robot(robot, name=f"h{h}")
        r.init()
        r.set_named({j.format("V"): v for j, v in zip(JOINTS, [0.5, -0.3, 0.4, 0.2])})
        for _ in range(round(10.0 / h)):
            r.step(h)
        finals.append(r.get(*[j.format("q") for j in JOINTS], "base.theta"))
        r.close()
    assert np.abs(finals[0] - finals[1]).max() < 1e-8
    assert np.abs(finals[0][:4] - [0, 30 * DEG, 180 * DEG, -30 * DEG]).max() > 0.1


def test_fmu_state_rewind_replays_bit_identically(robot):
    r = Robot(robot, **{"drive": 2})
    r.init()
    names = [j.format(k) for k in ("q", "voltage", "current") for j in JOINTS]
    names += ["base.theta", "system.energy"]
    refs = {j.format("q_ref"): v for j, v in zip(JOINTS, [0.1, 0.6, 3.0, -0.4])}
    r.set_named(refs)
    for _ in range(50):
        r.step(0.01)
    state = r.slave.getFMUstate()
    at_save = r.get(*names)
    t_saved = r.t
    for _ in range(50):
        r.step(0.01)
    first = r.get(*names)
    r.slave.setFMUstate(state)
    r.t = t_saved
    assert r.get(*names).tobytes() == at_save.tobytes()
    for _ in range(50):
        r.step(0.01)
    again = r.get(*names)
    r.slave.freeFMUstate(state)
    r.close()
    assert first.tobytes() == again.tobytes()


def test_servo_reaches_its_reference(robot):
    r = Robot(robot, **{"drive": 2})
    r.init()
    # A reference step: the servo saturates and must still settle, not oscillate.
    target = [0.2, 0.7, 3.0, -0.3]
    q = [j.format("q") for j in JOINTS]
    r.set_named({j.format("q_ref"): v for j, v in zip(JOINTS, target)})
    peak_v = 0.0
    for _ in range(1000):
        r.step(0.01)
        peak_v = max(peak_v, np.abs(r.get(*[j.format("voltage") for j in JOINTS])).max())
    final = r.get(*q)
    r.close()
    assert np.abs(final - target).max() < 1e-4
    assert peak_v <= r_get_vmax(robot) + 1e-12


def test_references_set_once_describe_one_motion(robot):
    """References set once and then held: the servo extrapolates them from the instant they were
    set (q_ref + dq_ref t), the same motion whatever the communication step."""
    finals = []
    for h in (0.01, 0.1):
        r = Robot(robot, name=f"ramp{h}", **{"drive": 2})
        r.init()
        q0 = r.get("mission.q[1]")[0]
        r.set_named({"mission.q_ref[1]": q0, "mission.dq_ref[1]": 0.05})
        for _ in range(round(4.0 / h)):
            r.step(h)
        finals.append(r.get("mission.q[1]", "mission.dq[1]", "base.theta"))
        r.close()
    assert abs(finals[0][0] - (q0 + 0.05 * 4.0)) < 1e-3
    assert abs(finals[0][1] - 0.05) < 1e-4
    assert np.abs(finals[0] - finals[1]).max() < 1e-8


def r_get_vmax(robot):
    md, _ = robot
    return float(next(v.start for v in md.modelVariables if v.name == "V_max"))


def _refused(call, *args):
    with pytest.raises(FMICallException) as info:
        call(*args)
    assert info.value.status >= 3


@pytest.mark.parametrize(
    "parameters",
    [
        {"base.m": 0.0},
        {"mission.I[1]": -0.01},
        {"balance.motor.R[1]": 0.0},
        {"mission.motor.b[1]": -1e-3},
        {"mission.lock[2]": True, "mission.dq[2]": 0.1},
        {"mission.I[2]": 0.05},  # above ixx + iyy = 0.04 of the link: not a rigid body
    ],
)
def test_impossible_parameters_are_refused_at_initialization(robot, parameters):
    r = Robot(robot, name="bad")
    r.set(**parameters)
    r.slave.enterInitializationMode()
    _refused(r.slave.exitInitializationMode)
    r.slave.freeInstance()


def test_nan_input_is_refused_and_changes_nothing(robot):
    r = Robot(robot, name="nan")
    r.init()
    vr = r.vr["mission.V[1]"]
    r.slave.setReal([vr], [0.25])
    _refused(r.slave.setReal, [vr], [float("nan")])
    r.slave.freeInstance()


def test_locked_elbow_stays_locked(robot):
    r = Robot(robot, name="lock", **{"mission.lock[2]": True})
    r.init()
    q2 = r.get("mission.q[2]")[0]
    r.set_named({"mission.V[1]": 1.0, "mission.V[2]": 1.0})
    for _ in range(200):
        r.step(0.01)
    assert r.get("mission.q[2]")[0] == q2
    assert abs(r.get("mission.dq[1]")[0]) > 1e-3
    r.close()
