"""The Oscillator FMU under FMPy: simulate_fmu and the FMU2Slave call sequence against the
analytic solution, FMU state save/restore and serialization (also across processes), and
refusal of illegal call sequences."""

import json
import struct
import subprocess
import sys
import textwrap

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException

from conftest import DIST, oscillator_exact
from spacerobot_fmu import Slave

OSCILLATOR = DIST / "Oscillator.fmu"
PARAMS = dict(m=2.0, c=0.8, k=18.0, x0=-0.3, v0=1.5)
FORCE = 2.0
FMI2_ERROR = 3


def exact(t):
    return oscillator_exact(PARAMS["m"], PARAMS["c"], PARAMS["k"], FORCE, PARAMS["x0"], PARAMS["v0"], t)


@pytest.fixture
def md(oscillator_fmu):
    return read_model_description(oscillator_fmu)


def vrs(md):
    return {v.name: v.valueReference for v in md.modelVariables}


def new_slave(md, unzipdir, name="osc"):
    return Slave(OSCILLATOR, name, unzip_dir=unzipdir)


def initialize(slave, md):
    vr = vrs(md)
    slave.setupExperiment(startTime=0.0)
    slave.setReal([vr[n] for n in PARAMS], list(PARAMS.values()))
    slave.enterInitializationMode()
    slave.setReal([vr["F"]], [FORCE])
    slave.exitInitializationMode()


def test_simulate_fmu_matches_the_analytic_solution(oscillator_fmu):
    result = simulate_fmu(
        oscillator_fmu,
        fmi_type="CoSimulation",
        stop_time=5.0,
        output_interval=0.01,
        start_values={**PARAMS, "F": FORCE},
        output=["x", "v"],
    )
    assert result["time"][-1] == pytest.approx(5.0)
    assert len(result) == 501
    expected = np.array([exact(t) for t in result["time"]])
    assert np.max(np.abs(result["x"] - expected[:, 0])) < 1e-12
    assert np.max(np.abs(result["v"] - expected[:, 1])) < 1e-12


def test_simulate_fmu_with_a_force_step_between_communication_points(oscillator_fmu):
    # FMPy shortens the step to land on the input event (the FMU accepts variable steps), then
    # applies the new force: the response is the analytic one, piecewise.
    t_event, force = 1.234, 2.0
    signal = np.array([(0.0, 0.0), (t_event, 0.0), (t_event, force), (3.0, force)], dtype=[("time", float), ("F", float)])
    result = simulate_fmu(
        oscillator_fmu,
        fmi_type="CoSimulation",
        stop_time=3.0,
        output_interval=0.1,
        start_values=PARAMS,
        input=signal,
        output=["x", "v"],
    )
    assert np.any(np.isclose(result["time"], t_event)), "no communication point at the event"
    p = PARAMS
    x_e, v_e = oscillator_exact(p["m"], p["c"], p["k"], 0.0, p["x0"], p["v0"], t_event)
    for t, x, v in zip(result["time"], result["x"], result["v"]):
        if t <= t_event:
            xa, va = oscillator_exact(p["m"], p["c"], p["k"], 0.0, p["x0"], p["v0"], t)
        else:
            xa, va = oscillator_exact(p["m"], p["c"], p["k"], force, x_e, v_e, t - t_event)
        assert abs(x - xa) < 1e-12 and abs(v - va) < 1e-12, t


def test_slave_sequence_with_varying_steps_and_states(md, extracted_oscillator):
    vr = vrs(md)
    slave = new_slave(md, extracted_oscillator)
    initialize(slave, md)
    assert slave.getReal([vr["x"], vr["v"]]) == [PARAMS["x0"], PARAMS["v0"]]

    t = 0.0
    for i, h in enumerate([0.001, 0.25, 0.01, 0.5, 0.033, 0.1] * 3):
        slave.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        t += h
        x, v = slave.getReal([vr["x"], vr["v"]])
        xa, va = exact(t)
        assert abs(x - xa) < 1e-12 and abs(v - va) < 1e-12, (i, t)
    assert slave.getInteger([vr["steps"]]) == [18]

    # Save, go on, restore: the same steps again give the same bits.
    state = slave.getFMUstate()
    serialized = slave.serializeFMUstate(state)
    assert isinstance(serialized, bytes) and len(serialized) > 0

    def run(s, t0):
        out = []
        for j in range(5):
            s.doStep(currentCommunicationPoint=t0 + 0.2 * j, communicationStepSize=0.2)
            out.append(s.getReal([vr["x"], vr["v"]]))
        return out

    first = run(slave, t)
    slave.setFMUstate(state)
    assert run(slave, t) == first
    restored = slave.deSerializeFMUstate(serialized)
    slave.setFMUstate(restored)
    assert run(slave, t) == first
    slave.freeFMUstate(state)
    slave.freeFMUstate(restored)

    slave.terminate()
    slave.freeInstance()


def test_serialized_state_size(md, extracted_oscillator):
    slave = new_slave(md, extracted_oscillator)
    initialize(slave, md)
    state = slave.getFMUstate()
    size = len(slave.serializeFMUstate(state))
    print(f"serialized Oscillator state: {size} bytes")
    # Framing + GUID + checksum + a handful of f64: small, but not empty.
    assert 16 < size < 1024
    slave.freeFMUstate(state)
    slave.terminate()
    slave.freeInstance()


def _check_refused(call, *args):
    with pytest.raises(FMICallException) as info:
        call(*args)
    assert info.value.status >= FMI2_ERROR, info.value


def test_illegal_sequences_return_errors(md, extracted_oscillator):
    vr = vrs(md)

    s = new_slave(md, extracted_oscillator, "before-init")
    _check_refused(s.doStep, 0.0, 0.1)
    s.freeInstance()

    s = new_slave(md, extracted_oscillator, "exit-without-enter")
    s.setupExperiment(startTime=0.0)
    _check_refused(s.exitInitializationMode)
    s.freeInstance()

    s = new_slave(md, extracted_oscillator, "output-set")
    _check_refused(s.setReal, [vr["x"]], [1.0])
    s.freeInstance()

    s = new_slave(md, extracted_oscillator, "fixed-after-init")
    initialize(s, md)
    _check_refused(s.setReal, [vr["m"]], [5.0])
    s.freeInstance()

    s = new_slave(md, extracted_oscillator, "bad-vr")
    _check_refused(s.getReal, [9999])
    s.freeInstance()

    s = new_slave(md, extracted_oscillator, "negative-step")
    initialize(s, md)
    _check_refused(s.doStep, 0.0, -0.1)
    s.freeInstance()

    s = new_slave(md, extracted_oscillator, "wrong-time")
    initialize(s, md)
    s.doStep(0.0, 0.1)
    _check_refused(s.doStep, 0.5, 0.1)  # the communication point must be where we are
    s.freeInstance()

    s = new_slave(md, extracted_oscillator, "after-terminate")
    initialize(s, md)
    s.terminate()
    _check_refused(s.doStep, 0.0, 0.1)
    s.freeInstance()

    s = new_slave(md, extracted_oscillator, "interpolation")
    initialize(s, md)
    _check_refused(s.setRealInputDerivatives, [vr["F"]], [1], [0.5])
    s.freeInstance()

    s = new_slave(md, extracted_oscillator, "corrupt-state")
    initialize(s, md)
    state = s.getFMUstate()
    blob = bytearray(s.serializeFMUstate(state))
    blob[len(blob) // 2] ^= 0x01
    _check_refused(s.deSerializeFMUstate, bytes(blob))
    s.freeFMUstate(state)
    s.freeInstance()


CONTINUE_IN_CHILD = textwrap.dedent(
    """
    import json, struct, sys
    from spacerobot_fmu import Slave
    fmu, fmu_dir, state_file = sys.argv[1], sys.argv[2], sys.argv[4]
    s = Slave(fmu, "child", unzip_dir=fmu_dir)
    vr = {v.name: v.valueReference for v in s.model_description.modelVariables}
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    state = s.deSerializeFMUstate(open(state_file, "rb").read())
    s.setFMUstate(state)
    t, out = float(sys.argv[3]), []
    for j in range(10):
        s.doStep(currentCommunicationPoint=t, communicationStepSize=0.05)
        t += 0.05
        out.append([struct.pack("<d", x).hex() for x in s.getReal([vr["x"], vr["v"]])])
    s.freeFMUstate(state)
    s.terminate()
    s.freeInstance()
    print(json.dumps(out))
    """
)


def test_serialized_state_continues_bit_identically_in_another_process(md, extracted_oscillator, tmp_path):
    vr = vrs(md)
    s = new_slave(md, extracted_oscillator)
    initialize(s, md)
    t = 0.0
    for _ in range(7):
        s.doStep(currentCommunicationPoint=t, communicationStepSize=0.13)
        t += 0.13
    t_saved = t
    state = s.getFMUstate()
    state_file = tmp_path / "state.bin"
    state_file.write_bytes(s.serializeFMUstate(state))
    here = []
    for _ in range(10):
        s.doStep(currentCommunicationPoint=t, communicationStepSize=0.05)
        t += 0.05
        here.append([struct.pack("<d", x).hex() for x in s.getReal([vr["x"], vr["v"]])])
    s.freeFMUstate(state)
    s.terminate()
    s.freeInstance()

    child = subprocess.run(
        [sys.executable, "-c", CONTINUE_IN_CHILD, str(OSCILLATOR), extracted_oscillator, repr(t_saved),
         str(state_file)],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert child.returncode == 0, child.stderr
    there = json.loads(child.stdout.strip().splitlines()[-1])
    assert there == here
