"""spacerobot_fmu.linearize on the Oscillator test model (its Jacobian is analytic), FMI 2.0
and 3.0, and the `python -m spacerobot_fmu.linearize` command: shapes and eigenvalues printed,
.npz and CSV written, refusals that name the thing, the rule and the fix and write nothing. The
robots' linear models: test_linearize_robots.py.
"""

from __future__ import annotations

import zipfile

import numpy as np
import pytest

from conftest import DIST
from spacerobot_fmu.linearize import LinearizeError, cli, linearize

OSCILLATOR = {2: DIST / "Oscillator.fmu", 3: DIST / "fmi3" / "Oscillator.fmu"}


def oscillator(version: int):
    path = OSCILLATOR[version]
    if not path.is_file():
        pytest.fail(f"{path} is missing: run `make fmus` first")
    return path


@pytest.mark.parametrize("version", [2, 3])
def test_oscillator_linear_model_is_the_analytic_one(version):
    """m x'' + c x' + k x = F: A = [[0, 1], [-k/m, -c/m]], B = [0, 1/m], outputs x and v."""
    m, c, k = 2.0, 0.3, 5.0
    lin = linearize(oscillator(version), {"m": m, "c": c, "k": k, "x0": 0.7, "F": 0.2}, time=1.5)
    assert lin.states == ["x", "v"] and lin.derivatives == ["der(x)", "der(v)"]
    assert lin.inputs == ["F"] and lin.outputs == ["x", "v"] and lin.point.time == 1.5
    np.testing.assert_allclose(lin.A, [[0.0, 1.0], [-k / m, -c / m]], rtol=1e-15, atol=0)
    np.testing.assert_allclose(lin.B, [[0.0], [1.0 / m]], rtol=1e-15, atol=0)
    np.testing.assert_array_equal(lin.C, np.eye(2))
    np.testing.assert_array_equal(lin.D, np.zeros((2, 1)))
    np.testing.assert_allclose(lin.eigenvalues(), np.sort_complex(np.roots([m, c, k])), rtol=1e-14)


# ---- the command ---------------------------------------------------------------------------------


@pytest.mark.parametrize("version", [2, 3])
def test_command_prints_and_writes(tmp_path, capsys, version):
    assert cli([str(oscillator(version)), "--at", "k=9", "--at", "m=1", "--at", "c=0", "--output", "v",
                "--out", str(tmp_path / "osc")]) == 0
    out = capsys.readouterr().out
    assert "2 states, 1 inputs, 1 outputs" in out
    assert "A: 2 x 2" in out and "B: 2 x 1" in out and "C: 1 x 2" in out and "D: 1 x 1" in out
    assert "0 - 3j" in out and "0 + 3j" in out  # x'' = -9 x: +-3j
    saved = np.load(tmp_path / "osc.npz")
    np.testing.assert_array_equal(saved["A"], [[0.0, 1.0], [-9.0, 0.0]])
    assert list(saved["states"]) == ["x", "v"] and list(saved["outputs"]) == ["v"]
    assert (tmp_path / "osc_A.csv").read_text().splitlines() == [",x,v", "der(x),0.0,1.0", "der(v),-9.0,0.0"]
    assert (tmp_path / "osc_C.csv").read_text().splitlines() == [",x,v", "v,0.0,1.0"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["osc.npz"] + [f"osc_{m}.csv" for m in "ABCD"]


@pytest.mark.parametrize("argv,message", [
    (["--at", "q=1"], "has no variable 'q'"),
    (["--at", "steps=3"], "'steps' (output) cannot be set"),
    (["--input", "x"], "'x' is a Float64 output, --input takes a float input; give one of: F"),
    (["--output", "F"], "'F' is a Float64 input, --output takes a float output"),
    (["--at", "k"], "expected NAME=VALUE"),
    (["--at", "k=stiff"], "--at 'k=stiff'"),
    (["--out", "{tmp}/no/such/dir/x"], "no such directory"),
])
def test_command_refuses_and_writes_nothing(tmp_path, capsys, argv, message):
    fmu = oscillator(3)
    argv = [a.replace("{tmp}", str(tmp_path)) for a in argv]
    out = [] if "--out" in argv else ["--out", str(tmp_path / "x")]
    assert cli([str(fmu)] + argv + out) == 2
    assert message in capsys.readouterr().err
    assert list(tmp_path.iterdir()) == []


def test_refuses_an_fmu_that_does_not_provide_directional_derivatives(tmp_path):
    """A copy of the FMU that says providesDirectionalDerivative="false" is refused by name."""
    source, copy = oscillator(2), tmp_path / "NoDerivatives.fmu"
    with zipfile.ZipFile(source) as zin, zipfile.ZipFile(copy, "w") as zout:
        for item in zin.infolist():
            data = zin.read(item)
            if item.filename == "modelDescription.xml":
                data = data.replace(b'providesDirectionalDerivative="true"', b'providesDirectionalDerivative="false"')
            zout.writestr(item, data)
    with pytest.raises(LinearizeError, match="does not provide directional derivatives"):
        linearize(copy)


def test_a_failed_write_leaves_no_file(tmp_path, monkeypatch):
    """The files are staged and renamed only when all are written: a failure in the third
    leaves none of them, nor a staged part."""
    import spacerobot_fmu.linearize as module

    lin = linearize(oscillator(2))
    real_writer, calls = module.csv.writer, []

    def failing_writer(f):
        calls.append(f)
        if len(calls) == 3:
            raise OSError("disk full")
        return real_writer(f)

    monkeypatch.setattr(module.csv, "writer", failing_writer)
    with pytest.raises(OSError, match="disk full"):
        lin.write(tmp_path / "osc")
    assert list(tmp_path.iterdir()) == []
