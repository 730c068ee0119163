"""The linear model of an FMU at an operating point: A, B, C, D with the names of the states,
inputs and outputs, from the FMU's own directional derivatives (exact, no finite differences).

    from spacerobot_fmu.linearize import linearize
    lin = linearize("dist/SpaceRobot.fmu", at={"drive": 2}, outputs=["base.theta"])
    lin.A, lin.B, lin.C, lin.D          # dx/dt = A dx + B du, dy = C dx + D du
    lin.states, lin.inputs, lin.outputs  # the names of their rows and columns
    lin.eigenvalues()

The operating point is a time, the continuous states, the inputs and the parameters. `at` names
any of them by variable name: parameters, inputs and start values are set before
initialization, continuous states (by their state variable, e.g. `base.attitude.w`) are set
after it and override the initialized state; what `at` does not name keeps the FMU's start
value. `at` may also be an OperatingPoint, e.g. `operating_point(sim, "robot")`: a running
CoSimulation's instance at its current time. The derivatives come from a Model Exchange
instance of the same FMU (FMI 2.0 `fmi2GetDirectionalDerivative`, FMI 3.0
`fmi3GetDirectionalDerivative`), one seed per state and input.

    python -m spacerobot_fmu.linearize FMU [--at NAME=VALUE ...] [--time T] [--input NAME ...]
        [--output NAME ...] [--out PREFIX]

prints the matrices' shapes and A's eigenvalues and writes PREFIX.npz (A, B, C, D and the
names) and PREFIX_A.csv ... PREFIX_D.csv (row and column names), all or nothing. Imports fmu,
fmu_file and numpy.
"""

from __future__ import annotations

import argparse
import csv
import ctypes
import os
import sys
import tempfile
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping, Sequence

import numpy as np

from .fmu import MODEL_EXCHANGE, FMUError, Slave
from .fmu_file import extracted, model_description, parse_value

#: The FMI types of the variables a linear model is made of (FMI 2.0, FMI 3.0).
_FLOAT_TYPES = ("Real", "Float64")


class LinearizeError(ValueError):
    """A request linearize cannot fulfil; the message names the thing, the rule and the fix."""


@dataclass(frozen=True)
class OperatingPoint:
    """Where to linearize: the time and variable values by name (parameters, inputs, start
    values, continuous states)."""

    time: float = 0.0
    values: Mapping[str, object] = field(default_factory=dict)


@dataclass(frozen=True)
class Linearization:
    """dx/dt = A dx + B du, dy = C dx + D du about `point`; `states`, `inputs`, `outputs` name
    the rows and columns (`derivatives`: the der(...) variable of each state)."""

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    states: list[str]
    derivatives: list[str]
    inputs: list[str]
    outputs: list[str]
    point: OperatingPoint
    fmu: Path
    fmi_version: int

    def eigenvalues(self) -> np.ndarray:
        """A's eigenvalues, sorted by real part, then imaginary part."""
        return _sorted(np.linalg.eigvals(self.A))

    def subsystem(self, states: Sequence[str]) -> np.ndarray:
        """The block of A that maps the named states to their derivatives."""
        index = [self._state_index(s) for s in states]
        return self.A[np.ix_(index, index)]

    def _state_index(self, name: str) -> int:
        try:
            return self.states.index(name)
        except ValueError:
            raise KeyError(f"{name!r} is not a continuous state of {self.fmu.name}; its states: "
                           f"{', '.join(self.states)}") from None

    def matrices(self) -> dict[str, tuple[np.ndarray, list[str], list[str]]]:
        """name -> (matrix, row names, column names)."""
        return {"A": (self.A, self.derivatives, self.states), "B": (self.B, self.derivatives, self.inputs),
                "C": (self.C, self.outputs, self.states), "D": (self.D, self.outputs, self.inputs)}

    def write(self, prefix: str | Path) -> list[Path]:
        """PREFIX.npz and PREFIX_A.csv ... PREFIX_D.csv, each written to a temporary file first
        and renamed once all are there, so a failure leaves none of them."""
        prefix = Path(prefix)
        if not prefix.parent.is_dir():
            raise LinearizeError(f"{prefix.parent}: no such directory: the files PREFIX.npz and PREFIX_*.csv go "
                                 f"into an existing directory; create it or give another --out")
        targets = [prefix.with_name(prefix.name + ".npz")]
        targets += [prefix.with_name(f"{prefix.name}_{m}.csv") for m in self.matrices()]
        staged: list[tuple[Path, Path]] = []
        try:
            fd, tmp = tempfile.mkstemp(dir=prefix.parent, suffix=".npz.part")
            with os.fdopen(fd, "wb") as f:
                np.savez(f, A=self.A, B=self.B, C=self.C, D=self.D, states=np.array(self.states, dtype=str),
                         derivatives=np.array(self.derivatives, dtype=str), inputs=np.array(self.inputs, dtype=str),
                         outputs=np.array(self.outputs, dtype=str), time=self.point.time)
            staged.append((Path(tmp), targets[0]))
            for (matrix, rows, columns), target in zip(self.matrices().values(), targets[1:]):
                fd, tmp = tempfile.mkstemp(dir=prefix.parent, suffix=".csv.part")
                staged.append((Path(tmp), target))
                with os.fdopen(fd, "w", newline="") as f:
                    writer = csv.writer(f)
                    writer.writerow([""] + columns)
                    for name, row in zip(rows, matrix):
                        writer.writerow([name] + [repr(float(x)) for x in row])
        except BaseException:
            for tmp, _ in staged:
                tmp.unlink(missing_ok=True)
            raise
        for tmp, target in staged:
            os.replace(tmp, target)
        return targets


def _sorted(values: np.ndarray) -> np.ndarray:
    return values[np.lexsort((values.imag, values.real))]


def operating_point(sim, instance: str) -> OperatingPoint:
    """The operating point of a running CoSimulation's instance at the master's current time:
    its parameters, inputs and continuous states as they are now."""
    slave = sim.component(instance)
    md = slave.model_description
    states = {_state_name(u) for u in md.derivatives}
    names = [v.name for v in md.modelVariables
             if (v.causality in ("parameter", "input") and v.variability != "constant") or v.name in states]
    return OperatingPoint(float(sim.time), {n: slave.get(n) for n in names})


def _state_name(derivative) -> str:
    return derivative.variable.derivative.name


def provides_directional_derivatives(fmu: str | Path) -> bool:
    """Whether the FMU's Model Exchange interface declares directional derivatives (FMPy reads
    FMI 2.0's attribute; FMI 3.0's plural one is read from the description here)."""
    md = model_description(fmu)
    if md.modelExchange is None:
        return False
    if md.fmiVersion.startswith("2"):
        return bool(md.modelExchange.providesDirectionalDerivative)
    root = ET.parse(Path(extracted(fmu)) / "modelDescription.xml").getroot()
    me = root.find("ModelExchange")
    return me is not None and me.get("providesDirectionalDerivatives") in ("true", "1")


def linearize(fmu: str | Path, at: OperatingPoint | Mapping[str, object] | None = None,
              inputs: Sequence[str] | None = None, outputs: Sequence[str] | None = None, *,
              time: float | None = None) -> Linearization:
    """A, B, C, D of the FMU (FMI 2.0 or 3.0, with Model Exchange) at the operating point `at`.

    inputs/outputs: the columns of B and D and the rows of C and D, by name (default: every
    float input, every float output); time: the operating point's time (default `at`'s, else
    0). Refused with LinearizeError: an FMU without Model Exchange or directional derivatives,
    a name that is no variable of the FMU or not of the kind asked for."""
    fmu = Path(fmu)
    if not fmu.exists():
        raise LinearizeError(f"{fmu}: no such FMU: give the path of a .fmu (make fmus builds dist/)")
    md = model_description(fmu)
    if md.modelExchange is None:
        raise LinearizeError(f"{fmu}: has no Model Exchange interface: linearize needs one (the derivatives "
                             "come from fmiGetDirectionalDerivative in Model Exchange); export the model with it")
    if not provides_directional_derivatives(fmu):
        raise LinearizeError(f"{fmu}: its Model Exchange interface does not provide directional derivatives "
                             "(providesDirectionalDerivative(s) is not true): linearize uses the FMU's exact "
                             "derivatives only, never finite differences; export the model with a spacerobot-fmu that "
                             "provides them (make fmus)")
    point = at if isinstance(at, OperatingPoint) else OperatingPoint(0.0, dict(at or {}))
    if time is not None:
        point = OperatingPoint(float(time), point.values)
    variables = {v.name: v for v in md.modelVariables}
    state_names = [_state_name(u) for u in md.derivatives]
    derivative_names = [u.variable.name for u in md.derivatives]
    inputs = list(inputs) if inputs is not None else _floats_of(variables, "input")
    outputs = list(outputs) if outputs is not None else _floats_of(variables, "output")
    _check_names(fmu, variables, inputs, "input", "--input")
    _check_names(fmu, variables, outputs, "output", "--output")
    before, after = _split_point(fmu, variables, set(state_names), point.values)

    with Slave(fmu, "linearize", interface=MODEL_EXCHANGE) as slave:
        slave.initialize(before, start_time=point.time)
        slave._update_discrete_states()  # Event Mode after initialization, then Continuous-Time Mode
        slave.enterContinuousTimeMode()
        slave.setTime(point.time)
        if after:
            x = continuous_states(slave)
            for name, value in after.items():
                x[state_names.index(name)] = float(value)
            set_continuous_states(slave, x)
        unknowns = slave.value_references(derivative_names + outputs)
        columns = [_column(slave, unknowns, vr) for vr in slave.value_references(state_names + inputs)]
    jacobian = np.array(columns, dtype=float).T.reshape(len(unknowns), len(columns))
    n_x = len(state_names)
    return Linearization(A=jacobian[:n_x, :n_x], B=jacobian[:n_x, n_x:], C=jacobian[n_x:, :n_x],
                         D=jacobian[n_x:, n_x:], states=state_names, derivatives=derivative_names,
                         inputs=inputs, outputs=outputs, point=point, fmu=fmu, fmi_version=int(md.fmiVersion[0]))


def continuous_states(slave) -> np.ndarray:
    """A Model Exchange slave's continuous state vector (fmi2GetContinuousStates /
    fmi3GetContinuousStates)."""
    x = (ctypes.c_double * slave.model_description.numberOfContinuousStates)()
    slave.getContinuousStates(x, len(x))
    return np.array(x, dtype=float)


def set_continuous_states(slave, x) -> None:
    values = (ctypes.c_double * len(x))(*map(float, x))
    slave.setContinuousStates(values, len(values))


def state_derivatives(slave) -> np.ndarray:
    """The right-hand side at the slave's time, states and inputs (fmi2GetDerivatives /
    fmi3GetContinuousStateDerivatives)."""
    dx = (ctypes.c_double * slave.model_description.numberOfContinuousStates)()
    slave._get_derivatives(dx, len(dx))
    return np.array(dx, dtype=float)


def _column(slave, unknowns: list[int], known: int) -> list[float]:
    """The Jacobian's column of one known: the directional derivative with a unit seed."""
    return list(slave.getDirectionalDerivative(unknowns, [known], [1.0]))


def _check_names(fmu: Path, variables, names: Sequence[str], causality: str, option: str) -> None:
    for name in names:
        v = variables.get(name)
        if v is None:
            raise LinearizeError(f"{fmu.name} has no variable {name!r}: {option} names a variable of the FMU "
                                 f"(fmpy info {fmu} lists them)")
        if v.causality != causality or v.type not in _FLOAT_TYPES:
            raise LinearizeError(f"{fmu.name}: {name!r} is a {v.type} {v.causality}, {option} takes a float "
                                 f"{causality}; give one of: {', '.join(_floats_of(variables, causality))}")


def _floats_of(variables, causality: str) -> list[str]:
    """The float variables of this causality, in the description's order."""
    return [n for n, v in variables.items() if v.causality == causality and v.type in _FLOAT_TYPES]


def _settable_before_initialization(v) -> bool:
    return v.variability != "constant" and (
        v.causality in ("parameter", "input") or getattr(v, "initial", None) in ("exact", "approx"))


def _split_point(fmu: Path, variables, states: set[str], values: Mapping[str, object]):
    """The operating point's values -> (set before initialization, continuous states set after it)."""
    before, after = {}, {}
    for name, value in values.items():
        v = variables.get(name)
        if v is None:
            raise LinearizeError(f"{fmu.name} has no variable {name!r}: the operating point names parameters, "
                                 "inputs, start values and continuous states of the FMU")
        settable = _settable_before_initialization(v)
        if not settable and name not in states:
            raise LinearizeError(f"{fmu.name}: {name!r} ({v.causality}) cannot be set: the operating point "
                                 "names parameters, inputs, start values and continuous states; drop it")
        if settable:
            before[name] = value
        if name in states:
            after[name] = value
    return before, after


# ---- the command ---------------------------------------------------------------------------------


def _assignment(variables, text: str) -> tuple[str, object]:
    name, sep, value = text.partition("=")
    if not sep:
        raise LinearizeError(f"--at {text!r}: expected NAME=VALUE, e.g. --at drive=2")
    v = variables.get(name)
    if v is None:
        return name, value  # linearize names the missing variable
    try:
        return name, parse_value(v, value)
    except ValueError as e:
        raise LinearizeError(f"--at {text!r}: {e}") from None


def _format_eigenvalue(z: complex) -> str:
    return f"{z.real: .9g}" if z.imag == 0 else f"{z.real: .9g} {'+-'[z.imag < 0]} {abs(z.imag):.9g}j"


def cli(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m spacerobot_fmu.linearize",
                                     description=__doc__.split("\n\n")[0])
    parser.add_argument("fmu", help="the FMU (FMI 2.0 or 3.0 with Model Exchange)")
    parser.add_argument("--at", action="append", default=[], metavar="NAME=VALUE",
                        help="a parameter, input, start value or continuous state of the operating point")
    parser.add_argument("--time", type=float, default=0.0, help="the operating point's time (s)")
    parser.add_argument("--input", action="append", dest="inputs", metavar="NAME",
                        help="a column of B and D (default: every float input)")
    parser.add_argument("--output", action="append", dest="outputs", metavar="NAME",
                        help="a row of C and D (default: every float output)")
    parser.add_argument("--out", metavar="PREFIX", help="write PREFIX.npz and PREFIX_A.csv ... PREFIX_D.csv "
                        "(default: the model identifier in the current directory)")
    args = parser.parse_args(argv)
    try:
        if not Path(args.fmu).exists():
            raise LinearizeError(f"{args.fmu}: no such FMU: give the path of a .fmu (make fmus builds dist/)")
        variables = {v.name: v for v in model_description(args.fmu).modelVariables}
        at = dict(_assignment(variables, a) for a in args.at)
        lin = linearize(args.fmu, at, args.inputs, args.outputs, time=args.time)
        prefix = Path(args.out) if args.out else Path(Path(args.fmu).stem)
        files = lin.write(prefix)
    except (LinearizeError, FMUError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    print(f"{lin.fmu} (FMI {lin.fmi_version}) at t = {lin.point.time:g}: {len(lin.states)} states, "
          f"{len(lin.inputs)} inputs, {len(lin.outputs)} outputs")
    for name, (matrix, _, _) in lin.matrices().items():
        print(f"  {name}: {matrix.shape[0]} x {matrix.shape[1]}")
    print("eigenvalues of A:")
    for z in lin.eigenvalues():
        print(f"  {_format_eigenvalue(complex(z))}")
    print("wrote " + ", ".join(str(f) for f in files))
    return 0


if __name__ == "__main__":
    sys.exit(cli())
