"""Shared fixtures: the packaged FMUs in dist/ (built by `make fmus`) and the analytic
solution of the Oscillator test model.

FMU log messages: spacerobot_fmu.fmu.Slave keeps each instance's messages in its `messages`
(one process-wide FMPy logger routes them; a garbage-collected logger would crash the next FMU
that logs), so no test installs a logger of its own: LOG below is fed by that same logger."""

import math
import os
import shutil
import subprocess
from pathlib import Path

import pytest

from spacerobot_fmu.fmu_log import callbacks_for

ROOT = Path(__file__).resolve().parents[2]
DIST = ROOT / "dist"
#: The exporter binary (`make fmus` builds it).
EXPORTER = ROOT / (os.environ.get("CARGO_TARGET_DIR") or "target") / "release" / "spacerobot-fmu"


@pytest.fixture(scope="session")
def exporter():
    if not EXPORTER.is_file():
        pytest.fail(f"{EXPORTER} does not exist: build the exporter (make fmus)")
    return EXPORTER


def export_robot(exporter, toml_path, out, model_identifier):
    """`spacerobot-fmu export toml_path --out out`; the path of out/<model_identifier>.fmu."""
    out.mkdir(parents=True, exist_ok=True)
    run = subprocess.run([str(exporter), "export", str(toml_path), "--out", str(out)], capture_output=True, text=True)
    assert run.returncode == 0, f"export {Path(toml_path).name} failed: {run.stderr.strip()}"
    fmu = out / f"{model_identifier}.fmu"
    assert fmu.is_file(), f"the exporter wrote no {fmu.name} (it wrote {sorted(p.name for p in out.iterdir())})"
    return fmu

#: The 34 functions of the FMI 2.0 Co-Simulation API (common + CS-specific).
FMI2_CS_FUNCTIONS = frozenset(
    """
    fmi2GetTypesPlatform fmi2GetVersion fmi2SetDebugLogging fmi2Instantiate fmi2FreeInstance
    fmi2SetupExperiment fmi2EnterInitializationMode fmi2ExitInitializationMode fmi2Terminate
    fmi2Reset fmi2GetReal fmi2GetInteger fmi2GetBoolean fmi2GetString fmi2SetReal
    fmi2SetInteger fmi2SetBoolean fmi2SetString fmi2GetFMUstate fmi2SetFMUstate
    fmi2FreeFMUstate fmi2SerializedFMUstateSize fmi2SerializeFMUstate fmi2DeSerializeFMUstate
    fmi2GetDirectionalDerivative fmi2SetRealInputDerivatives fmi2GetRealOutputDerivatives
    fmi2DoStep fmi2CancelStep fmi2GetStatus fmi2GetRealStatus fmi2GetIntegerStatus
    fmi2GetBooleanStatus fmi2GetStringStatus
    """.split()
)
assert len(FMI2_CS_FUNCTIONS) == 34


def all_fmus():
    return sorted(DIST.glob("*.fmu"))


@pytest.fixture(scope="session")
def oscillator_fmu():
    path = DIST / "Oscillator.fmu"
    if not path.is_file():
        pytest.fail(f"{path} is missing: run `make fmus` first")
    return str(path)


@pytest.fixture(scope="session")
def extracted_oscillator(oscillator_fmu, tmp_path_factory):
    """The Oscillator FMU unpacked once for the FMU2Slave tests."""
    from fmpy import extract

    directory = tmp_path_factory.mktemp("oscillator")
    extract(oscillator_fmu, unzipdir=str(directory))
    yield str(directory)
    shutil.rmtree(directory, ignore_errors=True)


def oscillator_exact(m, c, k, force, x0, v0, t):
    """m x'' + c x' + k x = force (constant), under-damped: (x(t), v(t))."""
    gamma = c / (2.0 * m)
    wd = math.sqrt(k / m - gamma * gamma)
    y0 = x0 - force / k
    b = (v0 + gamma * y0) / wd
    decay = math.exp(-gamma * t)
    s, co = math.sin(wd * t), math.cos(wd * t)
    x = force / k + decay * (y0 * co + b * s)
    v = decay * ((b * wd - gamma * y0) * co - (y0 * wd + gamma * b) * s)
    return x, v


#: Messages (status, category, text) of the instances made with CAPTURING_CALLBACKS (tests that
#: call an FMU's C functions themselves) or Slave(..., messages=LOG); clear it before reading.
LOG = []
CAPTURING_CALLBACKS = callbacks_for(LOG)


def assert_bit_identical(a, b) -> None:
    """Two pyarrow tables (study results) equal bit for bit: schema, rows, every float's bytes."""
    import pyarrow as pa

    assert a.schema == b.schema and a.num_rows == b.num_rows
    for name in a.column_names:
        x, y = a.column(name).combine_chunks(), b.column(name).combine_chunks()
        if pa.types.is_floating(x.type):
            assert x.to_numpy(zero_copy_only=False).tobytes() == y.to_numpy(zero_copy_only=False).tobytes(), name
        else:
            assert x.to_pylist() == y.to_pylist(), name
