"""The FMUs of both FMI versions through FMPy, for the FMI 3.0 and Model Exchange tests: one
instance class over FMU2Slave / FMU2Model / FMU3Slave / FMU3Model with variables by name, the
paper scenario's planner -> robot co-simulation (as in make demo and
test_fmu_state_cross_process.py) in either version, and the voltages it applies, which the
Model Exchange tests feed to the robot in voltage drive."""

import ctypes
import functools
import math
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description

import conftest
from conftest import DIST
from interfaces import DIST3

DEG = math.pi / 180.0
ARMS, JOINTS = ("mission", "balance"), (1, 2)
T_MOTION = 10.0
STEP = 1e-3
N_STEPS = 10_000
VOLTAGES = [f"{arm}.V[{i}]" for arm in ARMS for i in JOINTS]
APPLIED = [f"{arm}.voltage[{i}]" for arm in ARMS for i in JOINTS]
ANGLES = ["base.theta"] + [f"{arm}.q[{i}]" for arm in ARMS for i in JOINTS]
MOMENTUM = ["system.p.x", "system.p.y", "system.L.z"]

# The paper's scenario (python/src/spacerobot_fmu/paper/scenario.py: planner_parameters,
# robot_parameters).
THETA_START = {"mission": (0.0, 30.0), "balance": (180.0, 150.0)}
THETA_FINAL = {"mission": (30.0, 60.0), "balance": (140.0, 100.0)}
PLANNER_PARAMETERS = {
    "T": T_MOTION, "t_start": 0.0, "base.theta_start": 0.0, "base.theta_final": 5.0 * DEG, "split_auto": True,
    **{f"{arm}.b4_auto": True for arm in ARMS},
    **{f"{arm}.theta_start[{i}]": THETA_START[arm][i - 1] * DEG for arm in ARMS for i in JOINTS},
    **{f"{arm}.theta_final[{i}]": THETA_FINAL[arm][i - 1] * DEG for arm in ARMS for i in JOINTS},
}
ROBOT_START = {
    "base.theta": 0.0,
    "mission.q[1]": 0.0, "mission.q[2]": 30.0 * DEG, "balance.q[1]": 180.0 * DEG, "balance.q[2]": -30.0 * DEG,
}
SERVO = {"drive": 2, **ROBOT_START}
VOLTAGE_DRIVE = {"drive": 1, **ROBOT_START}

#: (status, category, message) of every FMI 3.0 instance made here with logging.
FMI3_LOG = []


def _fmi3_log(env, status, category, message):
    FMI3_LOG.append((status, (category or b"").decode(), (message or b"").decode()))


def fmu_path(name: str, version: int) -> Path:
    return (DIST if version == 2 else DIST3) / f"{name}.fmu"


@functools.lru_cache(maxsize=None)
def unzipped(name: str, version: int) -> str:
    """The FMU extracted once per process (FMPy's extract to a temporary directory)."""
    path = fmu_path(name, version)
    assert path.is_file(), f"{path} is missing: run `make fmus` first"
    return extract(str(path))


class Instance:
    """One instance of an FMU in FMI version 2 or 3, interface "CS" or "ME", through FMPy."""

    def __init__(self, name: str, version: int, interface: str, instance_name: str | None = None):
        from fmpy.fmi2 import FMU2Model, FMU2Slave
        from fmpy.fmi3 import FMU3Model, FMU3Slave

        self.version, self.interface = version, interface
        directory = unzipped(name, version)
        self.md = read_model_description(directory)
        self.vars = {v.name: v for v in self.md.modelVariables}
        cls = {(2, "CS"): FMU2Slave, (2, "ME"): FMU2Model, (3, "CS"): FMU3Slave, (3, "ME"): FMU3Model}[
            (version, interface)]
        identifier = (self.md.coSimulation if interface == "CS" else self.md.modelExchange).modelIdentifier
        self.fmu = cls(guid=self.md.guid, unzipDirectory=directory, modelIdentifier=identifier,
                       instanceName=instance_name or f"{name}-{version}-{interface}")
        if version == 2:
            self.fmu.instantiate(callbacks=conftest.CAPTURING_CALLBACKS, loggingOn=False)
        else:
            self.fmu.instantiate(loggingOn=False, logMessage=_fmi3_log)
        self.time = 0.0
        self._get = self.fmu.fmi2GetReal if version == 2 else self.fmu.fmi3GetFloat64
        self._set = self.fmu.fmi2SetReal if version == 2 else self.fmu.fmi3SetFloat64

    # -- values by name --

    def vrs(self, names):
        return (ctypes.c_uint * len(names))(*[self.vars[n].valueReference for n in names])

    def reader(self, names):
        """A function returning the Real/Float64 values of `names` as a new array."""
        vrs, n = self.vrs(names), len(names)
        out = (ctypes.c_double * n)()
        c = self.fmu.component
        if self.version == 2:
            return lambda: (self._get(c, vrs, n, out), np.frombuffer(out, dtype=np.float64).copy())[1]
        return lambda: (self._get(c, vrs, n, out, n), np.frombuffer(out, dtype=np.float64).copy())[1]

    def writer(self, names):
        """A function setting the Real/Float64 values of `names` from a sequence."""
        vrs, n = self.vrs(names), len(names)
        buf = (ctypes.c_double * n)()
        c = self.fmu.component

        def write(values):
            buf[:] = list(map(float, values))
            if self.version == 2:
                self._set(c, vrs, n, buf)
            else:
                self._set(c, vrs, n, buf, n)
        return write

    def set(self, name, value):
        v = self.vars[name]
        vr = [v.valueReference]
        if v.type in ("Real", "Float64"):
            (self.fmu.setReal if self.version == 2 else self.fmu.setFloat64)(vr, [float(value)])
        elif v.type in ("Integer", "Int32"):
            (self.fmu.setInteger if self.version == 2 else self.fmu.setInt32)(vr, [int(value)])
        else:
            self.fmu.setBoolean(vr, [bool(value)])

    def get(self, name) -> float:
        return float(self.reader([name])()[0])

    # -- the call sequence --

    def enter_initialization(self, parameters=None, start_time=0.0, stop_time=None, tolerance=None):
        """Parameters in instantiated, then Initialization Mode."""
        if self.version == 2:
            self.fmu.setupExperiment(tolerance=tolerance, startTime=start_time, stopTime=stop_time)
        for name, value in (parameters or {}).items():
            self.set(name, value)
        if self.version == 2:
            self.fmu.enterInitializationMode()
        else:
            self.fmu.enterInitializationMode(tolerance=tolerance, startTime=start_time, stopTime=stop_time)
        self.time = start_time

    def exit_initialization(self):
        self.fmu.exitInitializationMode()
        if self.interface == "ME":
            if self.version == 2:
                while self.fmu.newDiscreteStates()[0]:
                    pass
            else:
                while self.fmu.updateDiscreteStates()[0]:
                    pass
            self.fmu.enterContinuousTimeMode()

    def initialize(self, parameters=None, **experiment):
        self.enter_initialization(parameters, **experiment)
        self.exit_initialization()

    def step(self, t, h):
        if self.version == 2:
            self.fmu.fmi2DoStep(self.fmu.component, t, h, 1)
        else:
            self.fmu.doStep(t, h, noSetFMUStatePriorToCurrentPoint=True)
        self.time = t + h

    def free(self):
        try:
            self.fmu.terminate()
        except Exception:
            pass
        self.fmu.freeInstance()


def coupled(planner: "Instance", robot: "Instance") -> list:
    """The planner's outputs that are robot inputs of the same name: what the demo's master
    connects (the references and their derivatives)."""
    inputs = {v.name for v in robot.md.modelVariables if v.causality == "input"}
    names = [v.name for v in planner.md.modelVariables if v.causality == "output" and v.name in inputs]
    assert {f"{arm}.q_ref[{i}]" for arm in ARMS for i in JOINTS} <= set(names), names
    return names


def time_at(k: int) -> float:
    """Communication point k, as examples' master computes it (integer nanoseconds)."""
    return k * round(STEP * 1e9) / 1e9


@functools.lru_cache(maxsize=None)
def paper_scenario(version: int):
    """The paper scenario (planner -> robot in servo drive, Jacobi, 1 ms, 10 s) in one FMI
    version: every output of both FMUs at every communication point (time in column 0), and
    the output names."""
    planner = Instance("PolynomialPlanner", version, "CS")
    robot = Instance("SpaceRobot", version, "CS")
    for m, parameters in ((planner, PLANNER_PARAMETERS), (robot, SERVO)):
        m.enter_initialization(parameters, stop_time=T_MOTION)
    names = coupled(planner, robot)
    get, put = planner.reader(names), robot.writer(names)
    put(get())
    for m in (planner, robot):
        m.exit_initialization()
    outputs = {m: [v.name for v in m.md.modelVariables if v.causality == "output"] for m in (planner, robot)}
    read = [m.reader(outputs[m]) for m in (planner, robot)]
    rows = [np.concatenate([[0.0], read[0](), read[1]()])]
    for k in range(N_STEPS):
        t, t_next = time_at(k), time_at(k + 1)
        put(get())
        for m in (planner, robot):
            m.step(t, t_next - t)
        rows.append(np.concatenate([[t_next], read[0](), read[1]()]))
    for m in (planner, robot):
        m.free()
    names = ["time"] + [f"planner.{n}" for n in outputs[planner]] + [f"robot.{n}" for n in outputs[robot]]
    return np.array(rows), names


def column(rows_names, name):
    rows, names = rows_names
    return rows[:, names.index(name)]


@functools.lru_cache(maxsize=None)
def paper_voltages():
    """The voltages the servo applies in the FMI 2.0 paper scenario at every communication
    point, as an FMPy input table (held over each step by both a Co-Simulation master and
    FMPy's Model Exchange loop, which sets inputs at its output points)."""
    run = paper_scenario(2)
    table = np.zeros(N_STEPS + 1, dtype=[("time", np.float64)] + [(v, np.float64) for v in VOLTAGES])
    table["time"] = column(run, "time")
    for v, applied in zip(VOLTAGES, APPLIED):
        table[v] = column(run, f"robot.{applied}")
    return table
