"""FMU state across processes for SpaceRobot and PolynomialPlanner, mid-motion, servo drive.

The paper's scenario (planner -> robot, robot in servo drive from the paper's start pose, the
planner's <arm>.q_ref[i] and its rates up to ddddq_ref[i] set on the robot's inputs of the same names at
every 1 ms communication point, Jacobi as in spacerobot_fmu.cosim) runs to t = 4.0 s; both FMU
states are serialized (fmi2SerializeFMUstate) to files. A fresh Python process (this file run as
a script) loads both FMUs, instantiates them, first feeds each corrupted copies of its state
(every byte with one bit flipped, truncations, one byte too many: each must be refused with
fmi2Error), then deserializes and sets the good states (fmi2SetFMUstate is allowed in the error
state the refusals left the instance in) and continues to t = 6.0 s, writing every output at
every communication point. The parent continues from 4.0 s to 6.0 s in-process; both must agree
bit for bit. The child sets no parameter: whatever the continuation needs is in the state.
"""

import ctypes
import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import conftest
from conftest import DIST

DEG = math.pi / 180.0
STEP_MS = 1  # communication step, ms (t_k = k / 1000 s, as integer nanoseconds in cosim.py)
SAVE_AT_K, STOP_AT_K = 4000, 6000  # 4.0 s, 6.0 s
T_MOTION = 10.0
FMI2_ERROR = 3
ARMS, JOINTS = ("mission", "balance"), (1, 2)
COUPLED = [f"{arm}.{kind}[{i}]" for kind in ("q_ref", "dq_ref", "ddq_ref", "dddq_ref", "ddddq_ref") for arm in ARMS for i in JOINTS]

# The paper's scenario (spacerobot_fmu.paper.scenario: planner_parameters, robot_parameters).
THETA_START = {"mission": (0.0, 30.0), "balance": (180.0, 150.0)}
THETA_FINAL = {"mission": (30.0, 60.0), "balance": (140.0, 100.0)}
PLANNER_PARAMETERS = {
    "T": T_MOTION, "t_start": 0.0, "base.theta_start": 0.0, "base.theta_final": 5.0 * DEG, "split_auto": True,
    **{f"{arm}.b4_auto": True for arm in ARMS},
    **{f"{arm}.theta_start[{i}]": THETA_START[arm][i - 1] * DEG for arm in ARMS for i in JOINTS},
    **{f"{arm}.theta_final[{i}]": THETA_FINAL[arm][i - 1] * DEG for arm in ARMS for i in JOINTS},
}
ROBOT_PARAMETERS = {
    "drive": 2, "base.theta": 0.0,
    "mission.q[1]": 0.0, "mission.q[2]": 30.0 * DEG, "balance.q[1]": 180.0 * DEG, "balance.q[2]": -30.0 * DEG,
}


def time_at(k: int) -> float:
    return k * STEP_MS * 1_000_000 / 1e9


class Model:
    """One FMU instance (spacerobot_fmu.Slave, its messages in conftest.LOG) with its variables
    by name and fixed exchange buffers."""

    def __init__(self, unzipdir: str, name: str):
        from spacerobot_fmu import Slave

        self.slave = Slave(unzipdir, name, messages=conftest.LOG)
        self.md = self.slave.model_description
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.outputs = [v.name for v in self.md.modelVariables if v.causality == "output"]
        self.out_vrs = (ctypes.c_uint * len(self.outputs))(*[self.vars[n].valueReference for n in self.outputs])
        self.out_values = np.zeros(len(self.outputs))
        self.out_pointer = self.out_values.ctypes.data_as(ctypes.POINTER(ctypes.c_double))

    def set(self, name, value):
        v = self.vars[name]
        if v.type == "Real":
            self.slave.setReal([v.valueReference], [float(value)])
        elif v.type == "Integer":
            self.slave.setInteger([v.valueReference], [int(value)])
        else:
            self.slave.setBoolean([v.valueReference], [bool(value)])

    def read_outputs(self) -> np.ndarray:
        self.slave.fmi2GetReal(self.slave.component, self.out_vrs, len(self.outputs), self.out_pointer)
        return self.out_values


class Coupling:
    """planner outputs -> robot inputs of the same names, one get and one set per step."""

    def __init__(self, planner: Model, robot: Model):
        self.planner, self.robot = planner, robot
        shared = sorted(n for n in planner.outputs if robot.vars.get(n) is not None and robot.vars[n].causality == "input")
        assert shared == sorted(COUPLED), shared
        n = len(COUPLED)
        self.src = (ctypes.c_uint * n)(*[planner.vars[x].valueReference for x in COUPLED])
        self.dst = (ctypes.c_uint * n)(*[robot.vars[x].valueReference for x in COUPLED])
        self.values = (ctypes.c_double * n)()

    def exchange(self):
        p, r, n = self.planner.slave, self.robot.slave, len(COUPLED)
        p.fmi2GetReal(p.component, self.src, n, self.values)
        r.fmi2SetReal(r.component, self.dst, n, self.values)

    def step(self, k: int):
        """Communication point k -> k + 1: exchange, then both FMUs step (Jacobi)."""
        t, t_next = time_at(k), time_at(k + 1)
        self.exchange()
        for m in (self.planner, self.robot):
            m.slave.fmi2DoStep(m.slave.component, t, t_next - t, 1)

    def run(self, k_from: int, k_to: int) -> np.ndarray:
        """Rows of every output of both FMUs at points k_from .. k_to (time in column 0)."""
        rows = [self.row(k_from)]
        for k in range(k_from, k_to):
            self.step(k)
            rows.append(self.row(k + 1))
        return np.array(rows, dtype=np.float64)

    def row(self, k: int) -> np.ndarray:
        return np.concatenate([[time_at(k)], self.planner.read_outputs(), self.robot.read_outputs()])


def start_scenario(planner_dir: str, robot_dir: str) -> Coupling:
    planner, robot = Model(planner_dir, "planner"), Model(robot_dir, "robot")
    for m, parameters in ((planner, PLANNER_PARAMETERS), (robot, ROBOT_PARAMETERS)):
        m.slave.setupExperiment(startTime=0.0, stopTime=T_MOTION)
        for name, value in parameters.items():
            m.set(name, value)
    coupling = Coupling(planner, robot)
    for m in (planner, robot):
        m.slave.enterInitializationMode()
    coupling.exchange()
    for m in (planner, robot):
        m.slave.exitInitializationMode()
    return coupling


def corruptions(blob: bytes):
    """(what, bytes): every byte with one bit flipped, truncations, one byte appended."""
    for i in range(len(blob)):
        flipped = bytearray(blob)
        flipped[i] ^= 1 << (i % 8)
        yield f"bit {i % 8} of byte {i} flipped", bytes(flipped)
    for n in sorted({0, 1, 16, len(blob) // 2, len(blob) - 4, len(blob) - 1}):
        yield f"truncated to {n} of {len(blob)} bytes", blob[:n]
    yield "one byte appended", blob + b"\0"


def child(planner_dir: str, robot_dir: str, state_dir: str, out: str) -> None:
    """The fresh process: instantiate only, refuse corrupted states, restore, continue."""
    from fmpy.fmi1 import FMICallException

    planner, robot = Model(planner_dir, "planner-child"), Model(robot_dir, "robot-child")
    report = {}
    states = []
    for m, name in ((planner, "planner"), (robot, "robot")):
        blob = (Path(state_dir) / f"{name}.state").read_bytes()
        refused, wrong = 0, []
        for what, bad in corruptions(blob):
            conftest.LOG.clear()
            try:
                state = m.slave.deSerializeFMUstate(bad)
            except FMICallException as e:
                if e.status == FMI2_ERROR and any(s == FMI2_ERROR for s, _, _ in conftest.LOG):
                    refused += 1
                else:
                    wrong.append(f"{what}: status {e.status}, log {conftest.LOG}")
                continue
            m.slave.freeFMUstate(state)
            wrong.append(f"{what}: accepted")
        state = m.slave.deSerializeFMUstate(blob)
        m.slave.setFMUstate(state)
        states.append((m, state))
        report[name] = {"size": len(blob), "refused": refused, "wrong": wrong[:5], "n_wrong": len(wrong)}
    rows = Coupling(planner, robot).run(SAVE_AT_K, STOP_AT_K)
    np.save(out, rows)
    for m, state in states:
        m.slave.freeFMUstate(state)
        m.slave.terminate()
        m.slave.freeInstance()
    print("CHILD " + json.dumps(report))


# ---------------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def unzipped(tmp_path_factory):
    from fmpy import extract

    out = {}
    for name in ("PolynomialPlanner", "SpaceRobot"):
        path = DIST / f"{name}.fmu"
        if not path.is_file():
            pytest.fail(f"{path} is missing: run `make fmus` first")
        out[name] = extract(str(path), unzipdir=str(tmp_path_factory.mktemp(name)))
    return out


def test_both_states_restore_in_a_fresh_process_and_continue_bit_identically(unzipped, tmp_path):
    coupling = start_scenario(unzipped["PolynomialPlanner"], unzipped["SpaceRobot"])
    planner, robot = coupling.planner, coupling.robot
    for k in range(SAVE_AT_K):
        coupling.step(k)
    # mid-motion: the joints and the base are moving at 4.0 s
    rates = [robot.slave.getReal([robot.vars[f"{a}.dq[{i}]"].valueReference])[0] for a in ARMS for i in JOINTS]
    assert min(abs(r) for r in rates) > 1e-3, rates
    assert abs(robot.slave.getReal([robot.vars["base.omega"].valueReference])[0]) > 1e-4
    sizes = {}
    for m, name in ((planner, "planner"), (robot, "robot")):
        state = m.slave.getFMUstate()
        blob = m.slave.serializeFMUstate(state)
        (tmp_path / f"{name}.state").write_bytes(blob)
        sizes[name] = len(blob)
        m.slave.freeFMUstate(state)

    out = tmp_path / "child.npy"
    stdout_file, stderr_file = tmp_path / "child.out", tmp_path / "child.err"
    with stdout_file.open("w") as so, stderr_file.open("w") as se:
        proc = subprocess.Popen(
            [sys.executable, __file__, "--child", unzipped["PolynomialPlanner"], unzipped["SpaceRobot"],
             str(tmp_path), str(out)],
            stdout=so, stderr=se,
        )
        try:
            here = coupling.run(SAVE_AT_K, STOP_AT_K)  # the parent continues while the child does
            for m in (planner, robot):
                m.slave.terminate()
                m.slave.freeInstance()
            proc.wait(timeout=120)
        finally:
            if proc.poll() is None:
                proc.kill()
                proc.wait()
    stdout, stderr = stdout_file.read_text(), stderr_file.read_text()
    assert proc.returncode == 0, stdout[-2000:] + stderr[-4000:]
    report = json.loads([line for line in stdout.splitlines() if line.startswith("CHILD ")][-1][6:])

    for name in ("planner", "robot"):
        r = report[name]
        assert r["size"] == sizes[name]
        expected = r["size"] + len({0, 1, 16, r["size"] // 2, r["size"] - 4, r["size"] - 1}) + 1
        assert r["n_wrong"] == 0, f"{name}: {r['n_wrong']} corrupted states not refused with fmi2Error: {r['wrong']}"
        assert r["refused"] == expected, (name, r)
    there = np.load(out)
    names = ["time"] + [f"planner.{n}" for n in planner.outputs] + [f"robot.{n}" for n in robot.outputs]
    assert here.dtype == there.dtype == np.float64
    assert here.shape == there.shape == (STOP_AT_K - SAVE_AT_K + 1, len(names))
    if not np.array_equal(here, there):
        row, col = np.argwhere(here != there)[0]
        pytest.fail(f"first difference at t = {here[row, 0]}: {names[col]} {here[row, col]!r} here, {there[row, col]!r} there")
    # the continuation really moves (not a frozen copy of the 4.0 s point)
    assert np.abs(here[-1, 1:] - here[0, 1:]).max() > 1e-2
    print(f"\nserialized states: planner {sizes['planner']} bytes, robot {sizes['robot']} bytes; "
          f"{len(names)} columns x {len(here)} points bit-identical; "
          f"corrupted states refused: planner {report['planner']['refused']}, robot {report['robot']['refused']}")


if __name__ == "__main__":
    if sys.argv[1] != "--child":
        raise SystemExit(f"usage: {sys.argv[0]} --child PLANNER_DIR ROBOT_DIR STATE_DIR OUT.npy")
    child(*sys.argv[2:6])
