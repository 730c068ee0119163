"""Any system of FMUs as an SSP 1.0 package, run by libcosim (libcosimpy).

write_ssp() writes any set of FMUs as a SystemStructure.ssd inside an .ssp zip (FMUs under
resources/, connections by name as cosim.py makes them, parameter values as inline ssv
parameter sets in each component's ParameterBindings, the step in libcosim's osp:FixedStepAlgorithm
annotation). run_ssp() runs one with libcosim's fixed-step algorithm and returns the recorded
outputs as a numpy structured array with the same columns as CoSimulation.results().
run_ssp_subprocess() does the same in a child process, because libcosim exits its process when
an FMU fails to instantiate.

Knows no model (the paper's SSP: spacerobot_fmu.paper.scenario_ssp); imports fmu and cosim only;
libcosimpy is imported where an SSP runs (the [libcosim] extra).
"""

from __future__ import annotations

import math
import pickle
import subprocess
import sys
import tempfile
import zipfile
from pathlib import Path
from typing import Iterable, Mapping
from xml.sax.saxutils import quoteattr

import numpy as np

from . import cosim
from .fmu_file import model_description

SSD_NS = "http://ssp-standard.org/SSP1/SystemStructureDescription"
SSC_NS = "http://ssp-standard.org/SSP1/SystemStructureCommon"
SSV_NS = "http://ssp-standard.org/SSP1/SystemStructureParameterValues"
OSP_NS = "http://opensimulationplatform.com/SSP/OSPAnnotations"

_SSC_TYPE = {"Real": "Real", "Integer": "Integer", "Enumeration": "Integer", "Boolean": "Boolean", "String": "String"}


def _ssv_value(type_name: str, value) -> str:
    if type_name == "Real":
        return f'<ssv:Real value="{float(value)!r}"/>'
    if type_name in ("Integer", "Enumeration"):
        return f'<ssv:Integer value="{int(value)}"/>'
    if type_name == "Boolean":
        return f'<ssv:Boolean value="{"true" if value else "false"}"/>'
    return f"<ssv:String value={quoteattr(str(value))}/>"


def system_structure(
    fmus: Mapping[str, str | Path],
    *,
    parameters: Mapping[str, Mapping[str, object]] | None = None,
    connections: Iterable = (),
    connect_by_name: bool = True,
    step_size: float = 1e-3,
    start_time: float = 0.0,
    stop_time: float | None = None,
    name: str = "System",
) -> str:
    """The SystemStructure.ssd text; component sources are resources/<file name>."""
    parameters = parameters or {}
    mds = {inst: model_description(path) for inst, path in fmus.items()}
    links = cosim.resolve_connections(mds, connections, connect_by_name)
    connectors: dict[str, dict[str, str]] = {inst: {} for inst in fmus}  # inst -> name -> kind
    for c in links:
        connectors[c.source[0]][c.source[1]] = "output"
        connectors[c.target[0]][c.target[1]] = "input"
    variables = {inst: {v.name: v for v in md.modelVariables} for inst, md in mds.items()}
    for inst, values in parameters.items():
        if inst not in fmus:
            raise KeyError(f"parameters for unknown instance {inst!r}")
        for var in values:
            if var not in variables[inst]:
                raise KeyError(f"{inst} has no variable {var!r}")

    out = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        f'<ssd:SystemStructureDescription xmlns:ssd="{SSD_NS}" xmlns:ssc="{SSC_NS}" '
        f'xmlns:ssv="{SSV_NS}" xmlns:osp="{OSP_NS}" version="1.0" name={quoteattr(name)}>',
        f"  <ssd:System name={quoteattr(name)}>",
        "    <ssd:Elements>",
    ]
    for inst, path in fmus.items():
        out.append(
            f'      <ssd:Component name={quoteattr(inst)} type="application/x-fmu-sharedlibrary" '
            f"source={quoteattr('resources/' + Path(path).name)}>"
        )
        if connectors[inst]:
            out.append("        <ssd:Connectors>")
            for var, kind in connectors[inst].items():
                t = _SSC_TYPE[variables[inst][var].type]
                out.append(f"          <ssd:Connector name={quoteattr(var)} kind=\"{kind}\"><ssc:{t}/></ssd:Connector>")
            out.append("        </ssd:Connectors>")
        if parameters.get(inst):
            out += [
                "        <ssd:ParameterBindings>",
                "          <ssd:ParameterBinding>",
                "            <ssd:ParameterValues>",
                f'              <ssv:ParameterSet version="1.0" name={quoteattr(inst + "_parameters")}>',
                "                <ssv:Parameters>",
            ]
            for var, value in parameters[inst].items():
                t = variables[inst][var].type
                out.append(
                    f"                  <ssv:Parameter name={quoteattr(var)}>{_ssv_value(t, value)}</ssv:Parameter>"
                )
            out += [
                "                </ssv:Parameters>",
                "              </ssv:ParameterSet>",
                "            </ssd:ParameterValues>",
                "          </ssd:ParameterBinding>",
                "        </ssd:ParameterBindings>",
            ]
        out.append("      </ssd:Component>")
    out.append("    </ssd:Elements>")
    if links:
        out.append("    <ssd:Connections>")
        for c in links:
            out.append(
                f"      <ssd:Connection startElement={quoteattr(c.source[0])} startConnector={quoteattr(c.source[1])} "
                f"endElement={quoteattr(c.target[0])} endConnector={quoteattr(c.target[1])}/>"
            )
        out.append("    </ssd:Connections>")
    stop = "" if stop_time is None else f' stopTime="{float(stop_time)!r}"'
    out += [
        "  </ssd:System>",
        f'  <ssd:DefaultExperiment startTime="{float(start_time)!r}"{stop}>',
        "    <ssd:Annotations>",
        '      <ssc:Annotation type="com.opensimulationplatform">',
        "        <osp:Algorithm>",
        f'          <osp:FixedStepAlgorithm baseStepSize="{float(step_size)!r}"/>',
        "        </osp:Algorithm>",
        "      </ssc:Annotation>",
        "    </ssd:Annotations>",
        "  </ssd:DefaultExperiment>",
        "</ssd:SystemStructureDescription>",
        "",
    ]
    return "\n".join(out)


def write_ssp(path: str | Path, fmus: Mapping[str, str | Path], **kwargs) -> Path:
    """Write an .ssp zip: SystemStructure.ssd and every FMU under resources/."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    names = [Path(p).name for p in fmus.values()]
    sources = {}
    for p in fmus.values():
        other = sources.setdefault(Path(p).name, Path(p).resolve())
        if other != Path(p).resolve():
            raise ValueError(f"two different FMUs named {Path(p).name}")
    ssd = system_structure(fmus, **kwargs)
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", ssd)
        for name in dict.fromkeys(names):
            z.write(sources[name], f"resources/{name}")
    return path


def run_ssp(
    ssp_path: str | Path,
    stop_time: float,
    record: Iterable[cosim.VariableRef],
    step_size: float = 1e-3,
) -> np.ndarray:
    """Run an SSP with libcosim's fixed-step algorithm (start values libcosim skips are applied
    as initial values, see _apply_start_values_libcosim_skips); returns the recorded variables at every
    communication point h, 2h, ..., stop_time (libcosim shows no values before its first step;
    compare with CoSimulation.results()[1:]) (fields: time, '<inst>.<var>')."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver

    step_ns = round(step_size * 1e9)
    n_steps = round(stop_time / step_size)
    if not math.isclose(n_steps * step_size, stop_time, rel_tol=0, abs_tol=1e-12):
        raise ValueError(f"{stop_time} s is not a whole number of {step_size} s steps")
    execution = CosimExecution.from_ssp_file(str(ssp_path), step_size=step_ns)
    index = {info.name.decode(): info.index for info in execution.slave_infos()}
    _apply_start_values_libcosim_skips(execution, index, ssp_path)
    refs = [cosim.split_ref(r) for r in record]
    columns = []
    for inst, name in refs:
        slave = index[inst]
        vr = {v.name.decode(): v for v in execution.slave_variables(slave)}[name]
        columns.append((slave, vr.reference))
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    by_slave: dict[int, list[int]] = {}
    for slave, ref in columns:
        by_slave.setdefault(slave, []).append(ref)
    rows = np.empty((n_steps, 1 + len(columns)))
    # libcosim initializes the FMUs inside its first step, so the first point observable is t = h
    for k in range(1, n_steps + 1):
        execution.step()
        values = {}
        for slave, refs_ in by_slave.items():
            values.update(zip(((slave, r) for r in refs_), observer.last_real_values(slave, refs_)))
        rows[k - 1, 0] = k * step_ns / 1e9  # as libcosim converts its integer time
        rows[k - 1, 1:] = [values[c] for c in columns]
    execution.stop()
    names = ["time"] + [f"{i}.{n}" for i, n in refs]
    return rows.view(np.dtype([(n, np.float64) for n in names])).reshape(-1)


def ssp_parameter_values(ssp_path: str | Path) -> dict[str, dict[str, tuple[str, object]]]:
    """Component -> {variable: (ssv type, value)} from the inline parameter sets of an .ssp
    (or of an unpacked directory or a SystemStructure.ssd)."""
    import xml.etree.ElementTree as ET

    p = Path(ssp_path)
    if p.is_dir():
        text = (p / "SystemStructure.ssd").read_bytes()
    elif p.suffix == ".ssd":
        text = p.read_bytes()
    else:
        with zipfile.ZipFile(p) as z:
            text = z.read("SystemStructure.ssd")
    ns = {"ssd": SSD_NS, "ssv": SSV_NS}
    out: dict[str, dict[str, tuple[str, object]]] = {}
    for comp in ET.fromstring(text).iter(f"{{{SSD_NS}}}Component"):
        values = out.setdefault(comp.get("name"), {})
        for par in comp.findall("ssd:ParameterBindings/ssd:ParameterBinding/ssd:ParameterValues/"
                                "ssv:ParameterSet/ssv:Parameters/ssv:Parameter", ns):
            for child in par:
                kind = child.tag.split("}")[1]
                raw = child.get("value")
                value = {"Real": float, "Integer": int, "Boolean": lambda v: v in ("true", "1")}.get(kind, str)(raw)
                values[par.get("name")] = (kind, value)
    return out


def _apply_start_values_libcosim_skips(execution, index: dict[str, int], ssp_path) -> None:
    """libcosim applies SSP parameter values only to parameters and inputs ("Non-input
    causality" warning) and skips start values of other variables with initial="exact" (the
    robot's start state, e.g. mission.q[2], is such an output): set those as initial values."""
    from libcosimpy.CosimEnums import CosimVariableCausality

    settable = (CosimVariableCausality.INPUT.value, CosimVariableCausality.PARAMETER.value)
    for inst, values in ssp_parameter_values(ssp_path).items():
        slave = index[inst]
        variables = {v.name.decode(): v for v in execution.slave_variables(slave)}
        for name, (kind, value) in values.items():
            v = variables[name]
            if v.causality in settable:
                continue
            setter = {"Real": execution.real_initial_value, "Integer": execution.integer_initial_value,
                      "Boolean": execution.boolean_initial_value, "String": execution.string_initial_value}[kind]
            if not setter(slave, v.reference, value):
                raise RuntimeError(f"libcosim refused the start value of {inst}.{name}")


def run_ssp_subprocess(ssp_path, stop_time, record, step_size=1e-3, timeout=600) -> np.ndarray:
    """run_ssp in a child process (libcosim terminates its process if an FMU fails)."""
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "result.pkl"
        args = pickle.dumps((str(ssp_path), stop_time, list(record), step_size, str(out)))
        code = (
            "import pickle, sys; from spacerobot_fmu import ssp; "
            "a = pickle.loads(sys.stdin.buffer.read()); "
            "r = ssp.run_ssp(a[0], a[1], a[2], a[3]); "
            "pickle.dump(r, open(a[4], 'wb'))"
        )
        proc = subprocess.run([sys.executable, "-c", code], input=args, capture_output=True, timeout=timeout)
        if proc.returncode != 0 or not out.exists():
            raise RuntimeError(
                f"libcosim run failed (exit {proc.returncode}):\n{proc.stdout.decode(errors='replace')}"
                f"\n{proc.stderr.decode(errors='replace')}"
            )
        with out.open("rb") as f:
            return pickle.load(f)
