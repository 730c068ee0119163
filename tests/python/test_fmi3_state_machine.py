"""The FMI 3.0 state machines of Model Exchange and Co-Simulation, typed in from the standard,
checked in both directions through the C ABI of every FMU in dist/fmi3/.

ME_TABLE and CS_TABLE below are the "Allowed Function Calls" of every state of FMI 3.0.2
(sections 3.2 "Model Exchange" and 4.2 "Co-Simulation", the state machines of figures 21 and
25 with the super states FMU State Settable and Initialized), written out by hand; they are not
derived from the implementation (whose rules sit beside each function in
src/fmi/fmi3/abi.rs). For every FMU, every reachable state, every function (72: all of
fmi3Functions.h but fmi3GetVersion and the three instantiate functions, which take no instance)
and, for the getters and setters, one variable of every class, a fresh instance is driven into
the state and the function is called once with valid arguments:

- a call the table forbids ("."), must return fmi3Error, log a message containing "illegal call
  sequence", and leave the instance in Terminated (FMI 3.0 has no error state: an error ends in
  Terminated; checked by the next illegal call, which must say "state is Terminated");
- a call the table allows ("x") must return fmi3OK and must not be refused for its calling
  sequence;
- a condition ("c0" ... "c9", "g7": which variables fmi3GetXXX/fmi3SetXXX may touch, below in
  the standard's words) is checked for one variable of every (type, causality, variability,
  initial, continuous state or not) class of the FMU: fmi3OK where the condition holds,
  fmi3Error (but no "illegal call sequence") where it does not; for a type the FMU has no
  variable of, the call with nValueReferences = 0 must return fmi3OK;
- a cell that depends on a capability this FMU does not have ("k": clocked variables only, no
  clocks; "s": only with structural parameters, none; "e": only if eventModeUsed, which is
  refused at instantiation since hasEventMode="false"; "u": no state restriction stated, but
  providesPerElementDependencies="false"; "o": order <= maxOutputDerivativeOrder="0"; the
  directional and adjoint derivatives with providesDirectionalDerivatives and
  providesAdjointDerivatives "false") must be refused with fmi3Error and a reason that is not
  "illegal call sequence", except "k" with nValueReferences = 0, which must return fmi3OK.

Reachable states: Model Exchange: Instantiated, Initialization Mode, Event Mode, Continuous-Time
Mode, Terminated; Co-Simulation: Instantiated, Initialization Mode, Step Mode, Terminated.
Never entered, so their columns are not checked: Configuration and Reconfiguration Mode (no
structural parameters), Intermediate Update Mode (no intermediate update), Event Mode of
Co-Simulation (hasEventMode="false").
"""

import ctypes
import math
import xml.etree.ElementTree as ET
from collections import Counter
from ctypes import POINTER, c_bool, c_char_p, c_double, c_int, c_size_t, c_uint, c_uint8, c_void_p
from dataclasses import dataclass
from pathlib import Path

import pytest
from fmpy import extract

from interfaces import DIST3, FMI3_FUNCTIONS, all_fmi3_fmus

ME_STATES = ("Instantiated", "ConfigurationMode", "InitializationMode", "EventMode", "ContinuousTimeMode",
             "ReconfigurationMode", "Terminated")
CS_STATES = ("Instantiated", "ConfigurationMode", "InitializationMode", "EventMode", "StepMode",
             "IntermediateUpdateMode", "ReconfigurationMode", "Terminated")

GETTERS = ["fmi3Get" + t for t in ("Float32", "Float64", "Int8", "UInt8", "Int16", "UInt16", "Int32", "UInt32",
                                   "Int64", "UInt64", "Boolean", "String", "Binary")]
SETTERS = ["fmi3Set" + t[7:] for t in GETTERS]
FMU_STATE = ("fmi3GetFMUState", "fmi3SetFMUState", "fmi3FreeFMUState", "fmi3SerializedFMUStateSize",
             "fmi3SerializeFMUState", "fmi3DeserializeFMUState")
ME_ONLY = ("fmi3EnterContinuousTimeMode", "fmi3CompletedIntegratorStep", "fmi3SetTime", "fmi3SetContinuousStates",
           "fmi3GetContinuousStateDerivatives", "fmi3GetEventIndicators", "fmi3GetContinuousStates",
           "fmi3GetNominalsOfContinuousStates", "fmi3GetNumberOfEventIndicators", "fmi3GetNumberOfContinuousStates")
CS_ONLY = ("fmi3EnterStepMode", "fmi3GetOutputDerivatives", "fmi3DoStep")


def rows(names, cells):
    return {name: cells for name in names}


# ---------------------------------------------------------------------------------------------
# FMI 3.0.2, 3.2: the states of Model Exchange and their allowed function calls.
# Columns:                          Inst Conf Init Ev   CT   Reconf Term
ME_TABLE = {
    "fmi3SetDebugLogging":          "x    .    x    x    x    .    x",
    "fmi3FreeInstance":             "x    .    x    x    x    .    x",
    "fmi3EnterInitializationMode":  "x    .    .    .    .    .    .",
    "fmi3ExitInitializationMode":   ".    .    x    .    .    .    .",
    "fmi3EnterEventMode":           ".    .    .    .    x    .    .",
    "fmi3Terminate":                ".    .    .    x    x    .    .",
    "fmi3Reset":                    "x    .    x    x    x    .    x",
    **rows(GETTERS,                 "c0   .    x    x    x    .    x"),
    **rows(SETTERS,                 "c1   c2   c3   c4   c5   c6   ."),
    "fmi3GetClock":                 ".    .    k    k    .    .    .",
    "fmi3SetClock":                 ".    .    k    k    .    .    .",
    "fmi3GetNumberOfVariableDependencies": "u u u u u u u",
    "fmi3GetVariableDependencies":  "u    u    u    u    u    u    u",
    **rows(FMU_STATE,               "x    .    x    x    x    .    x"),
    "fmi3GetDirectionalDerivative": ".    .    x    x    x    .    x",
    "fmi3GetAdjointDerivative":     ".    .    x    x    x    .    x",
    "fmi3EnterConfigurationMode":   "s    .    .    s    .    .    .",
    "fmi3ExitConfigurationMode":    ".    x    .    .    .    x    .",
    "fmi3GetIntervalDecimal":       ".    .    k    k    .    .    .",
    "fmi3GetIntervalFraction":      ".    .    k    k    .    .    .",
    "fmi3GetShiftDecimal":          ".    .    k    .    .    .    .",
    "fmi3GetShiftFraction":         ".    .    k    .    .    .    .",
    "fmi3SetIntervalDecimal":       ".    .    k    .    .    .    .",
    "fmi3SetIntervalFraction":      ".    .    k    .    .    .    .",
    "fmi3SetShiftDecimal":          ".    .    k    .    .    .    .",
    "fmi3SetShiftFraction":         ".    .    k    .    .    .    .",
    "fmi3EvaluateDiscreteStates":   ".    .    .    x    .    .    .",
    "fmi3UpdateDiscreteStates":     ".    .    .    x    .    .    .",
    "fmi3EnterContinuousTimeMode":  ".    .    .    x    .    .    .",
    "fmi3CompletedIntegratorStep":  ".    .    .    .    x    .    .",
    "fmi3SetTime":                  ".    .    .    .    x    .    .",
    "fmi3SetContinuousStates":      ".    .    .    .    x    .    .",
    "fmi3GetContinuousStateDerivatives": ". . x x x . x",
    "fmi3GetEventIndicators":       ".    .    x    x    x    .    x",
    "fmi3GetContinuousStates":      ".    .    x    x    x    .    x",
    "fmi3GetNominalsOfContinuousStates": ". . x x x . x",
    "fmi3GetNumberOfEventIndicators": "x  .    .    x    .    .    .",
    "fmi3GetNumberOfContinuousStates": "x .    .    x    .    .    .",
    **rows(CS_ONLY,                 ".    .    .    .    .    .    ."),
    "fmi3ActivateModelPartition":   ".    .    .    .    .    .    .",
}

# FMI 3.0.2, 4.2: the states of Co-Simulation and their allowed function calls.
# Columns:                          Inst Conf Init Ev   Step IUM  Reconf Term
CS_TABLE = {
    "fmi3SetDebugLogging":          "x    .    x    x    x    .    .    x",
    "fmi3FreeInstance":             "x    .    x    x    x    .    .    x",
    "fmi3EnterInitializationMode":  "x    .    .    .    .    .    .    .",
    "fmi3ExitInitializationMode":   ".    .    x    .    .    .    .    .",
    "fmi3EnterEventMode":           ".    .    .    .    e    .    .    .",
    "fmi3Terminate":                ".    .    .    x    x    .    .    .",
    "fmi3Reset":                    "x    .    x    x    x    .    .    x",
    **rows(GETTERS,                 "c0   .    x    x    g7   g8   .    x"),
    **rows(SETTERS,                 "c1   c2   c3   c4cs c7   c8   c6   ."),
    "fmi3GetClock":                 ".    .    k    k    .    .    .    .",
    "fmi3SetClock":                 ".    .    k    k    .    .    .    .",
    "fmi3GetNumberOfVariableDependencies": "u u u u u u u u",
    "fmi3GetVariableDependencies":  "u    u    u    u    u    u    u    u",
    **rows(FMU_STATE,               "x    .    x    x    x    .    .    x"),
    "fmi3GetDirectionalDerivative": ".    .    x    x    x    .    .    x",
    "fmi3GetAdjointDerivative":     ".    .    x    x    x    .    .    x",
    "fmi3EnterConfigurationMode":   "s    .    .    .    s    .    .    .",
    "fmi3ExitConfigurationMode":    ".    x    .    .    .    .    x    .",
    "fmi3GetIntervalDecimal":       ".    .    k    k    .    .    .    .",
    "fmi3GetIntervalFraction":      ".    .    k    k    .    .    .    .",
    "fmi3GetShiftDecimal":          ".    .    k    .    .    .    .    .",
    "fmi3GetShiftFraction":         ".    .    k    .    .    .    .    .",
    "fmi3SetIntervalDecimal":       ".    .    k    .    .    .    .    .",
    "fmi3SetIntervalFraction":      ".    .    k    .    .    .    .    .",
    "fmi3SetShiftDecimal":          ".    .    k    .    .    .    .    .",
    "fmi3SetShiftFraction":         ".    .    k    .    .    .    .    .",
    "fmi3EvaluateDiscreteStates":   ".    .    .    x    .    .    .    .",
    "fmi3UpdateDiscreteStates":     ".    .    .    x    .    .    .    .",
    "fmi3EnterStepMode":            ".    .    .    x    .    .    .    .",
    "fmi3GetOutputDerivatives":     ".    .    .    .    o    g8   .    o",
    "fmi3DoStep":                   ".    .    .    .    x    .    .    .",
    **rows(ME_ONLY,                 ".    .    .    .    .    .    .    ."),
    "fmi3ActivateModelPartition":   ".    .    .    .    .    .    .    .",
}

# The conditions of the getters and setters, in the standard's words (3.2.x, 4.2.x "Allowed
# Function Calls"; fmi3GetXXX in Instantiated: "get variable start values").
CONDITIONS = {
    "c0": "Instantiated: variable start values",
    "c1": 'variables with variability != "constant" that have initial = "exact" or "approx"',
    "c2": 'causality = "structuralParameter" with variability = "fixed" or "tunable"',
    "c3": 'variables with variability != "constant" that have initial = "exact"',
    "c4": 'causality = "input", or causality = "parameter" and variability = "tunable", or '
          "continuous-time states (Model Exchange)",
    "c4cs": 'causality = "input", or causality = "parameter" and variability = "tunable"',
    "c5": 'causality = "input" and variability = "continuous", and continuous-time states',
    "c6": 'causality = "structuralParameter" and variability = "tunable"',
    "c7": 'causality = "input" (not clocked), or causality = "parameter" and variability = "tunable"',
    "g7": "all variables that are not clocked",
    "c8": "intermediate variables, when the callback allows it",
    "g8": "intermediate variables, when the callback allows it",
}
# The capability each "u", "o" and capability-gated "x" cell needs (<ModelExchange> /
# <CoSimulation> attributes).
CAPABILITY = {
    "fmi3GetNumberOfVariableDependencies": "providesPerElementDependencies",
    "fmi3GetVariableDependencies": "providesPerElementDependencies",
    "fmi3GetDirectionalDerivative": "providesDirectionalDerivatives",
    "fmi3GetAdjointDerivative": "providesAdjointDerivatives",
    "fmi3GetOutputDerivatives": "maxOutputDerivativeOrder",
}

REACHABLE = {"ME": ("Instantiated", "InitializationMode", "EventMode", "ContinuousTimeMode", "Terminated"),
             "CS": ("Instantiated", "InitializationMode", "StepMode", "Terminated")}
TABLES = {"ME": (ME_TABLE, ME_STATES), "CS": (CS_TABLE, CS_STATES)}
NO_INSTANCE = {"fmi3GetVersion", "fmi3InstantiateModelExchange", "fmi3InstantiateCoSimulation",
               "fmi3InstantiateScheduledExecution"}

OK, WARNING, DISCARD, ERROR, FATAL = range(5)
STATUS_NAMES = ("fmi3OK", "fmi3Warning", "fmi3Discard", "fmi3Error", "fmi3Fatal")


def cell(interface: str, function: str, state: str) -> str:
    table, states = TABLES[interface]
    return table[function].split()[states.index(state)]


def default_initial(causality: str, variability: str):
    """FMI 3.0 2.4.7.4: the default of `initial`."""
    if causality in ("parameter", "structuralParameter", "input"):
        return "exact"
    if causality == "calculatedParameter":
        return "calculated"
    if causality == "independent":
        return None
    return "exact" if variability == "constant" else "calculated"


@dataclass(frozen=True)
class Var:
    name: str
    vr: int
    type: str
    causality: str
    variability: str
    initial: str | None
    start: str | None
    state: bool

    @property
    def kind(self):
        return (f"{self.type} {self.causality}/{self.variability}/initial={self.initial}"
                + (" state" if self.state else ""))


def condition_holds(code: str, v: Var) -> bool:
    """The condition of a getter or setter cell for one variable (the words above)."""
    input_, tunable = v.causality == "input", v.causality == "parameter" and v.variability == "tunable"
    if code in ("c0", "g7"):
        return True
    if code == "c1":
        return v.variability != "constant" and v.initial in ("exact", "approx")
    if code == "c3":
        return v.variability != "constant" and v.initial == "exact"
    if code == "c4":
        return input_ or tunable or v.state
    if code in ("c4cs", "c7"):
        return input_ or tunable
    if code == "c5":
        return (input_ and v.variability == "continuous") or v.state
    raise AssertionError(f"condition {code} is not reachable here")


# ---------------------------------------------------------------------------------------------
# The C ABI through ctypes.

LOG = []
LOG_MESSAGE = ctypes.CFUNCTYPE(None, c_void_p, c_int, c_char_p, c_char_p)
_LOGGER = LOG_MESSAGE(lambda env, status, category, message: LOG.append(
    (status, (category or b"").decode(), (message or b"").decode())))

P = POINTER
VR = P(c_uint)
SIGNATURES = {
    "fmi3GetVersion": (c_char_p,),
    "fmi3SetDebugLogging": (c_int, c_void_p, c_bool, c_size_t, c_void_p),
    "fmi3InstantiateModelExchange": (c_void_p, c_char_p, c_char_p, c_char_p, c_bool, c_bool, c_void_p, LOG_MESSAGE),
    "fmi3InstantiateCoSimulation": (c_void_p, c_char_p, c_char_p, c_char_p, c_bool, c_bool, c_bool, c_bool, VR,
                                    c_size_t, c_void_p, LOG_MESSAGE, c_void_p),
    "fmi3InstantiateScheduledExecution": (c_void_p, c_char_p, c_char_p, c_char_p, c_bool, c_bool, c_void_p,
                                          LOG_MESSAGE, c_void_p, c_void_p, c_void_p),
    "fmi3FreeInstance": (None, c_void_p),
    "fmi3EnterInitializationMode": (c_int, c_void_p, c_bool, c_double, c_double, c_bool, c_double),
    **{f: (c_int, c_void_p) for f in ("fmi3ExitInitializationMode", "fmi3EnterEventMode", "fmi3Terminate",
                                      "fmi3Reset", "fmi3EnterConfigurationMode", "fmi3ExitConfigurationMode",
                                      "fmi3EvaluateDiscreteStates", "fmi3EnterContinuousTimeMode",
                                      "fmi3EnterStepMode")},
    **{f: (c_int, c_void_p, VR, c_size_t, c_void_p, c_size_t) for f in GETTERS + SETTERS
       if f not in ("fmi3GetBinary", "fmi3SetBinary")},
    "fmi3GetBinary": (c_int, c_void_p, VR, c_size_t, c_void_p, c_void_p, c_size_t),
    "fmi3SetBinary": (c_int, c_void_p, VR, c_size_t, c_void_p, c_void_p, c_size_t),
    "fmi3GetClock": (c_int, c_void_p, VR, c_size_t, c_void_p),
    "fmi3SetClock": (c_int, c_void_p, VR, c_size_t, c_void_p),
    "fmi3GetNumberOfVariableDependencies": (c_int, c_void_p, c_uint, P(c_size_t)),
    "fmi3GetVariableDependencies": (c_int, c_void_p, c_uint, c_void_p, c_void_p, c_void_p, c_void_p, c_size_t),
    "fmi3GetFMUState": (c_int, c_void_p, P(c_void_p)),
    "fmi3SetFMUState": (c_int, c_void_p, c_void_p),
    "fmi3FreeFMUState": (c_int, c_void_p, P(c_void_p)),
    "fmi3SerializedFMUStateSize": (c_int, c_void_p, c_void_p, P(c_size_t)),
    "fmi3SerializeFMUState": (c_int, c_void_p, c_void_p, c_char_p, c_size_t),
    "fmi3DeserializeFMUState": (c_int, c_void_p, c_char_p, c_size_t, P(c_void_p)),
    "fmi3GetDirectionalDerivative": (c_int, c_void_p, VR, c_size_t, VR, c_size_t, P(c_double), c_size_t,
                                     P(c_double), c_size_t),
    "fmi3GetAdjointDerivative": (c_int, c_void_p, VR, c_size_t, VR, c_size_t, P(c_double), c_size_t,
                                 P(c_double), c_size_t),
    "fmi3GetIntervalDecimal": (c_int, c_void_p, VR, c_size_t, c_void_p, c_void_p),
    "fmi3GetIntervalFraction": (c_int, c_void_p, VR, c_size_t, c_void_p, c_void_p, c_void_p),
    "fmi3GetShiftDecimal": (c_int, c_void_p, VR, c_size_t, c_void_p),
    "fmi3GetShiftFraction": (c_int, c_void_p, VR, c_size_t, c_void_p, c_void_p),
    "fmi3SetIntervalDecimal": (c_int, c_void_p, VR, c_size_t, c_void_p),
    "fmi3SetIntervalFraction": (c_int, c_void_p, VR, c_size_t, c_void_p, c_void_p),
    "fmi3SetShiftDecimal": (c_int, c_void_p, VR, c_size_t, c_void_p),
    "fmi3SetShiftFraction": (c_int, c_void_p, VR, c_size_t, c_void_p, c_void_p),
    "fmi3UpdateDiscreteStates": (c_int, c_void_p, P(c_bool), P(c_bool), P(c_bool), P(c_bool), P(c_bool),
                                 P(c_double)),
    "fmi3CompletedIntegratorStep": (c_int, c_void_p, c_bool, P(c_bool), P(c_bool)),
    "fmi3SetTime": (c_int, c_void_p, c_double),
    **{f: (c_int, c_void_p, P(c_double), c_size_t) for f in (
        "fmi3SetContinuousStates", "fmi3GetContinuousStateDerivatives", "fmi3GetEventIndicators",
        "fmi3GetContinuousStates", "fmi3GetNominalsOfContinuousStates")},
    "fmi3GetNumberOfEventIndicators": (c_int, c_void_p, P(c_size_t)),
    "fmi3GetNumberOfContinuousStates": (c_int, c_void_p, P(c_size_t)),
    "fmi3GetOutputDerivatives": (c_int, c_void_p, VR, c_size_t, P(c_int), P(c_double), c_size_t),
    "fmi3DoStep": (c_int, c_void_p, c_double, c_double, c_bool, P(c_bool), P(c_bool), P(c_bool), P(c_double)),
    "fmi3ActivateModelPartition": (c_int, c_void_p, c_uint, c_double),
}
assert set(SIGNATURES) == FMI3_FUNCTIONS
assert set(ME_TABLE) == set(CS_TABLE) == FMI3_FUNCTIONS - NO_INSTANCE


class Api:
    def __init__(self, library: Path):
        self.dll = ctypes.CDLL(str(library))
        for name, (restype, *argtypes) in SIGNATURES.items():
            fn = getattr(self.dll, name)
            fn.restype, fn.argtypes = restype, argtypes
            setattr(self, name, fn)


@dataclass
class Fmu:
    name: str
    api: Api
    token: bytes
    resources: bytes
    capabilities: dict
    variables: list
    nx: int

    def representatives(self, type_name: str) -> list:
        seen = {}
        for v in self.variables:
            if v.type == type_name:
                seen.setdefault((v.causality, v.variability, v.initial, v.state), v)
        return list(seen.values())

    def first(self, causality: str):
        return next(v for v in self.variables if v.type == "Float64" and v.causality == causality)


def load_fmu(path: Path, root: Path) -> Fmu:
    directory = Path(extract(str(path), unzipdir=str(root / path.stem)))
    tree = ET.fromstring((directory / "modelDescription.xml").read_bytes())
    identifier = tree.find("CoSimulation").get("modelIdentifier")
    capabilities = {**tree.find("ModelExchange").attrib, **tree.find("CoSimulation").attrib}
    elements = list(tree.find("ModelVariables"))
    states = {int(e.get("derivative")) for e in elements if e.get("derivative") is not None}
    variables = []
    for e in elements:
        causality = e.get("causality", "local")
        variability = e.get("variability", "continuous" if e.tag.startswith("Float") else "discrete")
        start = e.get("start")
        if e.tag == "String":
            start = e.find("Start").get("value")
        variables.append(Var(e.get("name"), int(e.get("valueReference")), e.tag, causality, variability,
                             e.get("initial") or default_initial(causality, variability), start,
                             int(e.get("valueReference")) in states))
    nx = len(tree.find("ModelStructure").findall("ContinuousStateDerivative"))
    library = directory / "binaries" / "x86_64-linux" / f"{identifier}.so"
    return Fmu(path.stem, Api(library), tree.get("instantiationToken").encode(),
               (str(directory / "resources") + "/").encode(), capabilities, variables, nx)


# ---------------------------------------------------------------------------------------------
# Instances driven into a state.


class Instance:
    def __init__(self, fmu: Fmu, interface: str, name: str, state: str = "Instantiated"):
        self.fmu, self.api, self.interface, self.state = fmu, fmu.api, interface, state
        if interface == "ME":
            self.c = self.api.fmi3InstantiateModelExchange(name.encode(), fmu.token, fmu.resources, False, True,
                                                           None, _LOGGER)
        else:
            self.c = self.api.fmi3InstantiateCoSimulation(name.encode(), fmu.token, fmu.resources, False, True,
                                                          False, False, None, 0, None, _LOGGER, None)
        assert self.c, f"{fmu.name}: instantiate returned NULL: {LOG[-3:]}"
        self.api.fmi3SetDebugLogging(self.c, False, 0, None)  # errors are logged anyway
        self.time = 0.0
        self.freed = False

    def require(self, what, status):
        assert status == OK, f"{self.fmu.name}: driving the instance, {what} returned {STATUS_NAMES[status]}: {LOG[-3:]}"

    def drive(self, state: str):
        a, c = self.api, self.c
        if state == "Instantiated":
            return
        self.require("fmi3EnterInitializationMode", a.fmi3EnterInitializationMode(c, False, 0.0, 0.0, False, 0.0))
        if state == "InitializationMode":
            return
        self.require("fmi3ExitInitializationMode", a.fmi3ExitInitializationMode(c))
        if self.interface == "ME":
            if state == "EventMode":
                return
            flags = [c_bool() for _ in range(5)]
            self.require("fmi3UpdateDiscreteStates", a.fmi3UpdateDiscreteStates(
                c, *[ctypes.byref(f) for f in flags], ctypes.byref(c_double())))
            self.require("fmi3EnterContinuousTimeMode", a.fmi3EnterContinuousTimeMode(c))
            if state == "ContinuousTimeMode":
                return
        else:
            out = [c_bool(), c_bool(), c_bool()]
            self.require("fmi3DoStep", a.fmi3DoStep(c, 0.0, 1e-3, True, *[ctypes.byref(o) for o in out],
                                                    ctypes.byref(c_double())))
            self.time = 1e-3
            if state == "StepMode":
                return
        assert state == "Terminated"
        self.require("fmi3Terminate", a.fmi3Terminate(c))

    def free(self):
        if not self.freed:
            self.api.fmi3FreeInstance(self.c)
            self.freed = True


def vrs(*variables):
    return (c_uint * max(1, len(variables)))(*[v.vr for v in variables])


CTYPES = {"Float32": ctypes.c_float, "Float64": c_double, "Int8": ctypes.c_int8, "UInt8": c_uint8,
          "Int16": ctypes.c_int16, "UInt16": ctypes.c_uint16, "Int32": ctypes.c_int32, "UInt32": ctypes.c_uint32,
          "Int64": ctypes.c_int64, "UInt64": ctypes.c_uint64, "Boolean": c_uint8, "String": c_char_p,
          "Binary": c_void_p}


def value_of(v: Var):
    if v.type == "Float64":
        return float(v.start) if v.start is not None else 0.0
    if v.type == "Int32":
        return int(v.start) if v.start is not None else 0
    if v.type == "Boolean":
        return 1 if v.start == "true" else 0
    return (v.start or "").encode()


def call(inst: Instance, function: str, var: Var | None, type_name: str | None) -> int:
    """Call `function` once with valid arguments (preconditions use only calls the standard
    allows in every reachable state). The status (OK for the void fmi3FreeInstance)."""
    a, c, fmu = inst.api, inst.c, inst.fmu
    fn = getattr(a, function)
    byref = ctypes.byref
    if function == "fmi3FreeInstance":
        inst.free()
        return OK
    if function == "fmi3SetDebugLogging":
        return fn(c, True, 0, None)
    if function == "fmi3EnterInitializationMode":
        return fn(c, False, 0.0, 0.0, False, 0.0)
    if function in ("fmi3ExitInitializationMode", "fmi3EnterEventMode", "fmi3Terminate", "fmi3Reset",
                    "fmi3EnterConfigurationMode", "fmi3ExitConfigurationMode", "fmi3EvaluateDiscreteStates",
                    "fmi3EnterContinuousTimeMode", "fmi3EnterStepMode"):
        return fn(c)
    if function in GETTERS + SETTERS:
        n = 0 if var is None else 1
        values = (CTYPES[type_name] * 1)()
        if function.startswith("fmi3Set") and var is not None:
            values[0] = value_of(var)
            getter = "fmi3Get" + type_name
            if var.state and cell(inst.interface, getter, inst.state) != ".":
                # a valid value for a state: its current one (the quaternion must stay a rotation)
                inst.require(f"{getter} (precondition)", getattr(a, getter)(c, vrs(var), 1, values, 1))
                LOG.clear()
        if function in ("fmi3GetBinary", "fmi3SetBinary"):
            return fn(c, vrs(), 0, (c_size_t * 1)(), values, 0)
        return fn(c, vrs(*([var] if var else [])), n, values, n)
    if function in ("fmi3GetClock", "fmi3SetClock", "fmi3GetShiftDecimal", "fmi3SetIntervalDecimal",
                    "fmi3SetShiftDecimal"):
        return fn(c, vrs(), 0, (c_double * 1)())
    if function in ("fmi3GetIntervalDecimal", "fmi3GetShiftFraction", "fmi3SetIntervalFraction",
                    "fmi3SetShiftFraction"):
        return fn(c, vrs(), 0, (c_double * 1)(), (c_double * 1)())
    if function == "fmi3GetIntervalFraction":
        return fn(c, vrs(), 0, (c_double * 1)(), (c_double * 1)(), (c_int * 1)())
    if function == "fmi3GetNumberOfVariableDependencies":
        return fn(c, fmu.first("output").vr, byref(c_size_t()))
    if function == "fmi3GetVariableDependencies":
        return fn(c, fmu.first("output").vr, None, None, None, None, 0)
    if function in ("fmi3GetDirectionalDerivative", "fmi3GetAdjointDerivative"):
        # A valid known is an input (or, in Model Exchange, a continuous state).
        out = fmu.first("output")
        known = next((v for v in fmu.variables if v.type == "Float64" and v.causality == "input"), out)
        return fn(c, vrs(out), 1, vrs(known), 1, (c_double * 1)(1.0), 1, (c_double * 1)(), 1)
    if function == "fmi3UpdateDiscreteStates":
        flags = [c_bool() for _ in range(5)]
        return fn(c, *[byref(f) for f in flags], byref(c_double()))
    if function == "fmi3CompletedIntegratorStep":
        return fn(c, True, byref(c_bool()), byref(c_bool()))
    if function == "fmi3SetTime":
        return fn(c, inst.time)
    x = (c_double * max(1, fmu.nx))()
    if function == "fmi3SetContinuousStates":
        if cell(inst.interface, function, inst.state) != ".":
            inst.require("fmi3GetContinuousStates (precondition)", a.fmi3GetContinuousStates(c, x, fmu.nx))
            LOG.clear()
        return fn(c, x, fmu.nx)
    if function in ("fmi3GetContinuousStateDerivatives", "fmi3GetContinuousStates",
                    "fmi3GetNominalsOfContinuousStates"):
        return fn(c, x, fmu.nx)
    if function == "fmi3GetEventIndicators":
        return fn(c, x, 0)
    if function in ("fmi3GetNumberOfEventIndicators", "fmi3GetNumberOfContinuousStates"):
        return fn(c, byref(c_size_t()))
    if function == "fmi3GetOutputDerivatives":
        return fn(c, vrs(fmu.first("output")), 1, (c_int * 1)(1), (c_double * 1)(), 1)
    if function == "fmi3DoStep":
        out = [c_bool(), c_bool(), c_bool()]
        return fn(c, inst.time, 1e-3, True, *[byref(o) for o in out], byref(c_double()))
    if function == "fmi3ActivateModelPartition":
        return fn(c, 0, inst.time)

    def get_state():
        s = c_void_p()
        inst.require("fmi3GetFMUState (precondition)", a.fmi3GetFMUState(c, byref(s)))
        return s

    if function == "fmi3GetFMUState":
        s = c_void_p()
        return fn(c, byref(s))
    s = get_state()
    size = c_size_t()
    inst.require("fmi3SerializedFMUStateSize (precondition)", a.fmi3SerializedFMUStateSize(c, s, byref(size)))
    buffer = ctypes.create_string_buffer(size.value)
    inst.require("fmi3SerializeFMUState (precondition)", a.fmi3SerializeFMUState(c, s, buffer, size.value))
    LOG.clear()
    if function == "fmi3SetFMUState":
        return fn(c, s)
    if function == "fmi3FreeFMUState":
        return fn(c, byref(s))
    if function == "fmi3SerializedFMUStateSize":
        return fn(c, s, byref(c_size_t()))
    if function == "fmi3SerializeFMUState":
        return fn(c, s, ctypes.create_string_buffer(size.value), size.value)
    if function == "fmi3DeserializeFMUState":
        return fn(c, buffer.raw, size.value, byref(c_void_p()))
    raise AssertionError(f"no valid call for {function}")


# ---------------------------------------------------------------------------------------------
# One check: a fresh instance, one state, one call.


@dataclass(frozen=True)
class Case:
    interface: str
    state: str
    function: str
    type_name: str | None = None
    var_name: str | None = None

    def __str__(self):
        what = f"({self.var_name or f'nValueReferences=0, no {self.type_name} variable'})" if self.type_name else ""
        return f"{self.interface}: {self.function}{what} in {self.state}"


def capability_on(fmu: Fmu, flag: str) -> bool:
    value = fmu.capabilities.get(flag, "false")
    return value == "true" or (value.isdigit() and int(value) > 0)


def expectation(fmu: Fmu, case: Case) -> tuple[str, str]:
    """(verdict, why): "allowed" (fmi3OK), "illegal" (refused for its calling sequence) or
    "refused" (fmi3Error for another reason: a condition, a missing capability)."""
    code = cell(case.interface, case.function, case.state)
    if code == ".":
        return "illegal", "blank cell"
    if case.function in CAPABILITY and not capability_on(fmu, CAPABILITY[case.function]):
        return "refused", f'cell "{code}", but {CAPABILITY[case.function]}="{fmu.capabilities.get(CAPABILITY[case.function])}"'
    if code == "s":
        return "refused", "only with structural parameters; the FMU has none"
    if code == "e":
        return "refused", 'only if eventModeUsed; hasEventMode="false"'
    if code == "k":
        return "allowed", "clocked variables only: nValueReferences = 0"
    if code in CONDITIONS:
        var = next((v for v in fmu.variables if v.name == case.var_name), None)
        if var is None:
            return "allowed", f"condition {code}, nValueReferences = 0"
        if condition_holds(code, var):
            return "allowed", f"condition {code} ({CONDITIONS[code]}) holds for {var.kind}"
        return "refused", f"condition {code} ({CONDITIONS[code]}) fails for {var.kind}"
    assert code == "x", code
    return "allowed", 'cell "x"'


def run_case(fmu: Fmu, case: Case) -> str | None:
    """None if the FMU does what the standard says, else what it did instead."""
    inst = Instance(fmu, case.interface, f"{fmu.name}-{case.interface}-{case.state}-{case.function}", case.state)
    try:
        inst.drive(case.state)
        var = next((v for v in fmu.variables if v.name == case.var_name), None)
        LOG.clear()
        status = call(inst, case.function, var, case.type_name)
        errors = [m for s, _, m in LOG if s >= ERROR]
        illegal = [m for m in errors if "illegal call sequence" in m]
        verdict, why = expectation(fmu, case)
        got = STATUS_NAMES[status] + (f" ({errors[-1]!r})" if errors else "")
        if verdict == "allowed":
            if status != OK or illegal:
                return f"{case}: standard allows it ({why}), got {got}"
            return None
        if status != ERROR:
            return f"{case}: standard wants fmi3Error ({why}), got {got}"
        if verdict == "illegal" and not illegal:
            return f"{case}: refused, but no 'illegal call sequence' message: {errors}"
        if verdict == "refused" and illegal:
            return f"{case}: refused ({why}), but for its calling sequence: {illegal[-1]!r}"
        if not errors:
            return f"{case}: fmi3Error without a message"
        # an error ends in Terminated
        if not inst.freed and case.function != "fmi3Reset":
            LOG.clear()
            inst.api.fmi3ExitInitializationMode(inst.c)
            last = LOG[-1][2] if LOG else ""
            if "state is Terminated" not in last:
                return f"{case}: after fmi3Error the instance is not Terminated: {last!r}"
        return None
    finally:
        inst.free()


def cases(fmu: Fmu, interface: str) -> list:
    out = []
    for state in REACHABLE[interface]:
        for function in TABLES[interface][0]:
            if function in GETTERS + SETTERS:
                type_name = function[7:]
                reps = fmu.representatives(type_name)
                if reps:
                    out += [Case(interface, state, function, type_name, v.name) for v in reps]
                else:
                    out.append(Case(interface, state, function, type_name, None))
            else:
                out.append(Case(interface, state, function))
    return out


FMU_PATHS = all_fmi3_fmus()


@pytest.fixture(scope="module")
def fmus(tmp_path_factory):
    if not FMU_PATHS:
        pytest.fail(f"no FMU in {DIST3}: run `make fmus` first")
    root = tmp_path_factory.mktemp("fmi3_state_machine")
    return {p.stem: load_fmu(p, root) for p in FMU_PATHS}


def test_the_typed_tables_are_complete():
    for interface, (table, states) in TABLES.items():
        for function, row in table.items():
            cells = row.split()
            assert len(cells) == len(states), (interface, function)
            allowed = {"x", ".", "k", "s", "e", "u", "o", *CONDITIONS}
            assert set(cells) <= allowed, (interface, function, cells)
    # The ME-only functions are blank in every Co-Simulation state and back.
    for f in ME_ONLY:
        assert set(CS_TABLE[f].split()) == {"."}
    for f in CS_ONLY:
        assert set(ME_TABLE[f].split()) == {"."}


@pytest.mark.parametrize("interface", ["ME", "CS"])
@pytest.mark.parametrize("name", [p.stem for p in FMU_PATHS])
def test_every_function_in_every_reachable_state_as_the_standard_says(fmus, name, interface, record_property):
    fmu = fmus[name]
    checked, pairs, found = Counter(), set(), []
    for case in cases(fmu, interface):
        pairs.add((case.state, case.function))
        checked[expectation(fmu, case)[0]] += 1
        problem = run_case(fmu, case)
        if problem:
            found.append(problem)
    total = sum(checked.values())
    print(f"\n{name} {interface}: {len(pairs)} (state, function) pairs in {total} calls "
          f"({', '.join(f'{k} {v}' for k, v in sorted(checked.items()))})")
    record_property("calls", total)
    assert not found, f"{len(found)} calls disagree with the FMI 3.0 tables:\n" + "\n".join(found)


def test_an_error_ends_in_terminated_where_reset_and_get_still_work(fmus):
    fmu = fmus["Oscillator"]
    inst = Instance(fmu, "CS", "error")
    try:
        inst.drive("StepMode")
        a, c = inst.api, inst.c
        x = next(v for v in fmu.variables if v.name == "x")
        LOG.clear()
        out = [c_bool(), c_bool(), c_bool()]
        assert a.fmi3DoStep(c, 5.0, 1e-3, True, *[ctypes.byref(o) for o in out], ctypes.byref(c_double())) == ERROR
        assert "differs from the instance time" in LOG[-1][2]
        value = (c_double * 1)()
        assert a.fmi3GetFloat64(c, vrs(x), 1, value, 1) == OK  # for debugging, in Terminated
        assert math.isfinite(value[0])
        assert a.fmi3DoStep(c, 1e-3, 1e-3, True, *[ctypes.byref(o) for o in out], ctypes.byref(c_double())) == ERROR
        assert "illegal call sequence (state is Terminated)" in LOG[-1][2]
        assert a.fmi3Reset(c) == OK
        inst.drive("StepMode")
    finally:
        inst.free()


def test_event_mode_in_co_simulation_and_scheduled_execution_are_refused_with_a_reason(fmus):
    fmu = fmus["Oscillator"]
    a = fmu.api
    LOG.clear()
    c = a.fmi3InstantiateCoSimulation(b"ev", fmu.token, fmu.resources, False, False, True, False, None, 0, None,
                                      _LOGGER, None)
    assert not c
    assert 'hasEventMode="false"' in LOG[-1][2]
    LOG.clear()
    c = a.fmi3InstantiateScheduledExecution(b"se", fmu.token, fmu.resources, False, False, None, _LOGGER, None,
                                            None, None)
    assert not c
    assert "Scheduled Execution is not supported" in LOG[-1][2]
    assert a.fmi3GetVersion() == b"3.0"

