"""Every packaged FMU passes FMPy's validation (XSD, ModelStructure, start values, units,
variable names) and has the layout of the FMI 2.0 standard."""

import subprocess
import zipfile
from pathlib import Path

import pytest
from fmpy import read_model_description
from fmpy.validation import validate_fmu

from conftest import DIST, FMI2_CS_FUNCTIONS, ROOT, all_fmus

FMUS = all_fmus()


def test_the_fmus_were_built():
    names = [p.stem for p in FMUS]
    assert "Oscillator" in names, f"no Oscillator.fmu in {DIST}: run `make fmus`"


@pytest.mark.parametrize("fmu", FMUS, ids=[p.stem for p in FMUS])
def test_fmpy_finds_no_problem(fmu):
    assert validate_fmu(str(fmu)) == []


@pytest.mark.parametrize("fmu", FMUS, ids=[p.stem for p in FMUS])
def test_archive_layout(fmu):
    md = read_model_description(str(fmu))
    identifier = md.coSimulation.modelIdentifier
    assert identifier == fmu.stem
    assert md.modelExchange is None
    with zipfile.ZipFile(fmu) as zf:
        names = set(zf.namelist())
        expected = {
            "modelDescription.xml",
            f"binaries/linux64/{identifier}.so",
            "documentation/index.html",
        }
        # the robot FMUs carry their robot; the Oscillator needs no resources
        if identifier != "Oscillator":
            expected.add("resources/robot.toml")
        assert names == expected
        assert all(info.compress_type == zipfile.ZIP_DEFLATED for info in zf.infolist())
        # The FMU carries exactly the committed golden modelDescription.xml.
        golden = ROOT / "modelDescription" / f"{identifier}.xml"
        assert zf.read("modelDescription.xml") == golden.read_bytes()
        html = zf.read("documentation/index.html").decode()
        assert md.guid in html
        for variable in md.modelVariables:
            assert f"<code>{variable.name}</code>" in html


@pytest.mark.parametrize("fmu", FMUS, ids=[p.stem for p in FMUS])
def test_exports_exactly_the_34_fmi2_functions(fmu, tmp_path):
    with zipfile.ZipFile(fmu) as zf:
        library = Path(zf.extract(f"binaries/linux64/{fmu.stem}.so", tmp_path))
    out = subprocess.run(
        ["nm", "-D", "--defined-only", str(library)],
        check=True,
        capture_output=True,
        text=True,
    ).stdout
    symbols = {line.split()[-1] for line in out.splitlines() if line.strip()}
    assert symbols == FMI2_CS_FUNCTIONS, (
        f"missing: {sorted(FMI2_CS_FUNCTIONS - symbols)}, extra: {sorted(symbols - FMI2_CS_FUNCTIONS)}"
    )
