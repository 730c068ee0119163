"""Every FMI 3.0 FMU in dist/fmi3/ passes FMPy's validation (XSD, ModelStructure, start
values, units, variable names, one independent variable, unique value references), has the
layout of the FMI 3.0 standard (2.5), carries the committed golden modelDescription.xml, uses
the FMI 2.0 FMU's GUID as its instantiation token and the same scalar names, and its binary
exports exactly the functions of the interfaces the library serves: FMPy loads all 75 FMI 3.0
functions (it resolves every one for FMU3Slave and FMU3Model) and the 44 of FMI 2.0."""

import subprocess
import zipfile
from pathlib import Path

import pytest
from fmpy import extract, read_model_description
from fmpy.validation import validate_fmu

from conftest import DIST, ROOT, all_fmus
from interfaces import DIST3, EXPORTED, FMI3_FUNCTIONS, all_fmi3_fmus

FMUS = all_fmi3_fmus()
PLATFORM = "x86_64-linux"


def test_both_versions_were_built():
    assert [p.stem for p in FMUS] == [p.stem for p in all_fmus()], f"run `make fmus` ({DIST3})"


@pytest.mark.parametrize("fmu", FMUS, ids=[p.stem for p in FMUS])
def test_fmpy_finds_no_problem(fmu):
    assert validate_fmu(str(fmu)) == []


@pytest.mark.parametrize("fmu", FMUS, ids=[p.stem for p in FMUS])
def test_archive_layout_and_the_same_variables_as_fmi2(fmu):
    md = read_model_description(str(fmu))
    assert md.fmiVersion == "3.0"
    identifier = md.coSimulation.modelIdentifier
    assert identifier == md.modelExchange.modelIdentifier == fmu.stem
    assert md.scheduledExecution is None
    with zipfile.ZipFile(fmu) as zf:
        names = set(zf.namelist())
        expected = {"modelDescription.xml", f"binaries/{PLATFORM}/{identifier}.so", "documentation/index.html"}
        if identifier != "Oscillator":
            expected.add("resources/robot.toml")
        assert names == expected
        assert all(info.compress_type == zipfile.ZIP_DEFLATED for info in zf.infolist())
        golden = ROOT / "modelDescription" / "fmi3" / f"{identifier}.xml"
        assert zf.read("modelDescription.xml") == golden.read_bytes()
        html = zf.read("documentation/index.html").decode()
        assert md.guid in html and "FMI 3.0" in html
        for variable in md.modelVariables:
            assert f"<code>{variable.name}</code>" in html
    # the instantiation token is the FMI 2.0 GUID; the names are FMI 2.0's, plus time
    md2 = read_model_description(str(DIST / fmu.name))
    assert md.guid == md2.guid
    assert [v.name for v in md.modelVariables] == ["time"] + [v.name for v in md2.modelVariables]
    assert md.numberOfContinuousStates == md2.numberOfContinuousStates
    assert md.numberOfEventIndicators == md2.numberOfEventIndicators == 0
    vrs = [v.valueReference for v in md.modelVariables]
    assert vrs == list(range(len(vrs))), "value references: time 0, then the variables in order"
    time = md.modelVariables[0]
    assert (time.causality, time.variability, time.start) == ("independent", "continuous", None)
    # units through declared types, as FMI 2.0 has them on the variables
    for v3, v2 in zip(md.modelVariables[1:], md2.modelVariables):
        unit3 = v3.declaredType.unit if v3.declaredType is not None else None
        assert unit3 == v2.unit, v3.name
    # capability flags
    assert md.modelExchange.needsCompletedIntegratorStep
    assert md.coSimulation.canHandleVariableCommunicationStepSize
    assert not md.coSimulation.hasEventMode
    assert md.coSimulation.canGetAndSetFMUstate and md.coSimulation.canSerializeFMUstate
    assert md.modelExchange.canGetAndSetFMUstate and md.modelExchange.canSerializeFMUstate


@pytest.mark.parametrize("fmu", FMUS, ids=[p.stem for p in FMUS])
def test_exports_exactly_the_functions_of_the_interfaces(fmu, tmp_path):
    with zipfile.ZipFile(fmu) as zf:
        library = Path(zf.extract(f"binaries/{PLATFORM}/{fmu.stem}.so", tmp_path))
    out = subprocess.run(["nm", "-D", "--defined-only", str(library)], check=True, capture_output=True,
                         text=True).stdout
    symbols = {line.split()[-1] for line in out.splitlines() if line.strip()}
    assert FMI3_FUNCTIONS <= symbols
    assert symbols == EXPORTED, f"missing: {sorted(EXPORTED - symbols)}, extra: {sorted(symbols - EXPORTED)}"


@pytest.mark.parametrize("fmu", FMUS, ids=[p.stem for p in FMUS])
def test_fmpy_loads_every_function_of_both_versions_and_interfaces(fmu, tmp_path):
    from fmpy.fmi2 import FMU2Model, FMU2Slave
    from fmpy.fmi3 import FMU3Model, FMU3Slave

    for path, classes in ((fmu, (FMU3Slave, FMU3Model)), (DIST / fmu.name, (FMU2Slave, FMU2Model))):
        md = read_model_description(str(path))
        directory = extract(str(path), unzipdir=str(tmp_path / path.parent.name))
        for cls in classes:
            instance = cls(guid=md.guid, unzipDirectory=directory, modelIdentifier=md.coSimulation.modelIdentifier,
                           instanceName="load")
            # every fmi3*/fmi2* method of the class was resolved in the library
            assert all(hasattr(instance, name) for name in dir(cls) if name.startswith(("fmi2", "fmi3")))
            instance.freeLibrary()
