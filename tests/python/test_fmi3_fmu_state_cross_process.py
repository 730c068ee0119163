"""FMI 3.0 FMU states across processes, the same byte format as FMI 2.0's.

Co-Simulation: the paper scenario with the FMI 3.0 FMUs (planner -> robot in servo drive, 1 ms,
FMU3Slave) runs to 4.0 s; both states are serialized (fmi3SerializeFMUState) to files. Model
Exchange: the robot in voltage drive under a fixed-step Runge-Kutta master of its own
(fmi3SetTime, fmi3SetContinuousStates, fmi3GetContinuousStateDerivatives,
fmi3CompletedIntegratorStep) runs to 1.0 s and is serialized in Continuous-Time Mode. A fresh
Python process (this file run as a script) instantiates the FMUs, first feeds each corrupted
copies of its state (one bit flipped in every byte, truncations, one byte too many: each must be
refused with fmi3Error), then deserializes and sets the good states (allowed in Terminated,
where the refusals left the instances) and continues (to 6.0 s, to 1.5 s). The parent
continues in-process; both must agree bit for bit. An FMI 2.0 state of the same FMU is refused
by the FMI 3.0 instance and back."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import fmi_versions as fv

SAVE_AT_K, STOP_AT_K = 4000, 6000
ME_H, ME_SAVE, ME_STOP = 1e-3, 1000, 1500
ME_VOLTAGES = {"mission.V[1]": 0.8, "mission.V[2]": -0.4, "balance.V[1]": 0.3, "balance.V[2]": 0.6}
FMI_ERROR = 3


class Scenario:
    """The paper scenario's planner -> robot co-simulation, FMI 3.0 Co-Simulation."""

    def __init__(self, tag: str):
        self.planner = fv.Instance("PolynomialPlanner", 3, "CS", f"planner-{tag}")
        self.robot = fv.Instance("SpaceRobot", 3, "CS", f"robot-{tag}")
        names = fv.coupled(self.planner, self.robot)
        self.get, self.put = self.planner.reader(names), self.robot.writer(names)
        outputs = [[v.name for v in m.md.modelVariables if v.causality == "output"] for m in (self.planner, self.robot)]
        self.read = [self.planner.reader(outputs[0]), self.robot.reader(outputs[1])]

    def start(self):
        for m, parameters in ((self.planner, fv.PLANNER_PARAMETERS), (self.robot, fv.SERVO)):
            m.enter_initialization(parameters, stop_time=fv.T_MOTION)
        self.put(self.get())
        for m in (self.planner, self.robot):
            m.exit_initialization()

    def row(self, k):
        return np.concatenate([[fv.time_at(k)], self.read[0](), self.read[1]()])

    def run(self, k_from, k_to):
        rows = [self.row(k_from)]
        for k in range(k_from, k_to):
            t, t_next = fv.time_at(k), fv.time_at(k + 1)
            self.put(self.get())
            for m in (self.planner, self.robot):
                m.step(t, t_next - t)
            rows.append(self.row(k + 1))
        return np.array(rows)


class Exchange:
    """The robot under a classical Runge-Kutta master of its own, FMI 3.0 Model Exchange."""

    OUT = fv.ANGLES + fv.MOMENTUM + ["mission.current[1]"]

    def __init__(self, tag: str):
        self.robot = fv.Instance("SpaceRobot", 3, "ME", f"me-{tag}")
        self.nx = self.robot.md.numberOfContinuousStates
        self.read = self.robot.reader(self.OUT)

    def start(self):
        self.robot.initialize({**fv.VOLTAGE_DRIVE, **ME_VOLTAGES})

    def derivatives(self, t, x):
        from ctypes import POINTER, c_double
        f = self.robot.fmu
        f.setTime(t)
        f.setContinuousStates(x.ctypes.data_as(POINTER(c_double)), self.nx)
        dx = np.zeros(self.nx)
        f.getContinuousStateDerivatives(dx.ctypes.data_as(POINTER(c_double)), self.nx)
        return dx

    def run(self, k_from, k_to):
        from ctypes import POINTER, c_double
        f = self.robot.fmu
        x = np.zeros(self.nx)
        f.getContinuousStates(x.ctypes.data_as(POINTER(c_double)), self.nx)
        rows = [np.concatenate([[k_from * ME_H], self.read()])]
        for k in range(k_from, k_to):
            t, h = k * ME_H, ME_H
            k1 = self.derivatives(t, x)
            k2 = self.derivatives(t + h / 2, x + h / 2 * k1)
            k3 = self.derivatives(t + h / 2, x + h / 2 * k2)
            k4 = self.derivatives(t + h, x + h * k3)
            x = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
            f.setTime((k + 1) * ME_H)
            f.setContinuousStates(x.ctypes.data_as(POINTER(c_double)), self.nx)
            f.completedIntegratorStep()
            rows.append(np.concatenate([[(k + 1) * ME_H], self.read()]))
        return np.array(rows)


def corruptions(blob: bytes):
    for i in range(len(blob)):
        flipped = bytearray(blob)
        flipped[i] ^= 1 << (i % 8)
        yield f"bit {i % 8} of byte {i} flipped", bytes(flipped)
    for n in sorted({0, 1, 16, len(blob) // 2, len(blob) - 4, len(blob) - 1}):
        yield f"truncated to {n} of {len(blob)} bytes", blob[:n]
    yield "one byte appended", blob + b"\0"


def restore(instance, blob: bytes) -> dict:
    """Refuse every corruption of `blob`, then restore it."""
    from fmpy.fmi1 import FMICallException

    refused, wrong = 0, []
    for what, bad in corruptions(blob):
        fv.FMI3_LOG.clear()
        try:
            state = instance.fmu.deserializeFMUState(bad)
        except FMICallException as e:
            if e.status == FMI_ERROR and any(s == FMI_ERROR for s, _, _ in fv.FMI3_LOG):
                refused += 1
            else:
                wrong.append(f"{what}: status {e.status}")
            continue
        instance.fmu.freeFMUState(state)
        wrong.append(f"{what}: accepted")
    state = instance.fmu.deserializeFMUState(blob)
    instance.fmu.setFMUState(state)
    instance.fmu.freeFMUState(state)
    return {"size": len(blob), "refused": refused, "wrong": wrong[:5], "n_wrong": len(wrong)}


def child(state_dir: str, out_cs: str, out_me: str) -> None:
    """The fresh process: instantiate only, refuse corrupted states, restore, continue."""
    d = Path(state_dir)
    scenario, exchange = Scenario("child"), Exchange("child")
    report = {
        "planner": restore(scenario.planner, (d / "planner.state").read_bytes()),
        "robot": restore(scenario.robot, (d / "robot.state").read_bytes()),
        "me": restore(exchange.robot, (d / "me.state").read_bytes()),
    }
    np.save(out_cs, scenario.run(SAVE_AT_K, STOP_AT_K))
    np.save(out_me, exchange.run(ME_SAVE, ME_STOP))
    print("CHILD " + json.dumps(report))


def save(instance, path: Path) -> int:
    state = instance.fmu.getFMUState()
    blob = instance.fmu.serializeFMUState(state)
    instance.fmu.freeFMUState(state)
    path.write_bytes(blob)
    return len(blob)


def test_states_restore_in_a_fresh_process_and_continue_bit_identically(tmp_path):
    scenario, exchange = Scenario("parent"), Exchange("parent")
    scenario.start()
    scenario.run(0, SAVE_AT_K)
    exchange.start()
    exchange.run(0, ME_SAVE)
    sizes = {name: save(m, tmp_path / f"{name}.state")
             for name, m in (("planner", scenario.planner), ("robot", scenario.robot), ("me", exchange.robot))}
    out_cs, out_me = tmp_path / "cs.npy", tmp_path / "me.npy"
    proc = subprocess.Popen([sys.executable, __file__, "--child", str(tmp_path), str(out_cs), str(out_me)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        here_cs = scenario.run(SAVE_AT_K, STOP_AT_K)
        here_me = exchange.run(ME_SAVE, ME_STOP)
        stdout, stderr = proc.communicate(timeout=300)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode == 0, stdout[-2000:] + stderr[-4000:]
    report = json.loads([line for line in stdout.splitlines() if line.startswith("CHILD ")][-1][6:])
    for name, r in report.items():
        assert r["size"] == sizes[name]
        assert r["n_wrong"] == 0, f"{name}: {r['n_wrong']} corrupted states not refused with fmi3Error: {r['wrong']}"
        assert r["refused"] == r["size"] + len({0, 1, 16, r["size"] // 2, r["size"] - 4, r["size"] - 1}) + 1
    for here, there in ((here_cs, np.load(out_cs)), (here_me, np.load(out_me))):
        assert here.shape == there.shape
        assert np.array_equal(here.view(np.uint64), there.view(np.uint64))
        assert np.abs(here[-1, 1:] - here[0, 1:]).max() > 1e-3, "the continuation moves"
    print(f"\nFMI 3.0 serialized states: planner {sizes['planner']}, robot {sizes['robot']} (Co-Simulation), "
          f"robot {sizes['me']} bytes (Model Exchange, Continuous-Time Mode); continued bit-identically")


def test_a_state_of_the_other_fmi_version_is_refused():
    from fmpy.fmi1 import FMICallException

    blobs = {}
    for version in (2, 3):
        robot = fv.Instance("SpaceRobot", version, "CS", f"v{version}")
        robot.initialize(fv.VOLTAGE_DRIVE)
        state = robot.fmu.getFMUstate() if version == 2 else robot.fmu.getFMUState()
        blobs[version] = (robot.fmu.serializeFMUstate(state) if version == 2
                          else robot.fmu.serializeFMUState(state))
        robot.free()
    assert len(blobs[2]) == len(blobs[3]), "the same format"
    fmi3 = fv.Instance("SpaceRobot", 3, "CS", "refuses-fmi2")
    fv.FMI3_LOG.clear()
    with pytest.raises(FMICallException):
        fmi3.fmu.deserializeFMUState(blobs[2])
    assert "saved by another FMI version" in fv.FMI3_LOG[-1][2]
    fmi3.free()
    import conftest
    fmi2 = fv.Instance("SpaceRobot", 2, "CS", "refuses-fmi3")
    conftest.LOG.clear()
    with pytest.raises(FMICallException):
        fmi2.fmu.deSerializeFMUstate(blobs[3])
    assert "saved by another FMI version" in conftest.LOG[-1][2]
    fmi2.free()


if __name__ == "__main__":
    if sys.argv[1] != "--child":
        raise SystemExit(f"usage: {sys.argv[0]} --child STATE_DIR CS.npy ME.npy")
    sys.path.insert(0, str(Path(__file__).parent))
    child(*sys.argv[2:5])
