"""The FMI 2.0 Co-Simulation calling-sequence table, typed in from the standard, checked in both
directions through the C ABI of every FMU in dist/.

STANDARD_TABLE below is the table of FMI 2.0.x section 4.2.4 ("State Machine of Calling Sequence
from Master to Slave"), written out by hand; it is not derived from the implementation (whose own
masks, in src/fmi2/abi.rs, the Rust tests in src/fmi2/tests.rs use). For every FMU, every
reachable state and every function (33: the table's rows without fmi2Instantiate, whose only
column is "start, end", before any instance exists) a fresh instance is driven into the state
and the function is called once with valid arguments:

- a call the table forbids (blank cell) must return fmi2Error and log a message containing
  "illegal call sequence";
- a call the table allows ("x", "7", "8") must return fmi2OK, or the status of ALLOWED_STATUS
  where the standard itself makes a valid call return something else (see there), and must not
  be refused for its calling sequence;
- a conditional cell ("1", "2", "3", "6": which variables fmi2SetXXX/fmi2GetXXX may touch) is
  checked for one variable of every (type, causality, variability, initial) class the FMU has:
  fmi2OK where the footnote's condition holds, fmi2Error where it does not; for a type the FMU
  has no variable of, the call with nvr = 0 (vacuously within the condition) must return fmi2OK.

Reachable states: instantiated, initializationMode, stepComplete (after one 1 ms step),
terminated, error (entered by a refused call with valid calling sequence: a NaN input, or for
the PolynomialPlanner, which has no inputs, fmi2DoStep with a NaN step size).
Never entered by this implementation, so their columns are not checked:
- stepInProgress: entered only when fmi2DoStep returns fmi2Pending (asynchronous step); here
  canRunAsynchronuously="false" and fmi2DoStep always finishes before it returns;
- stepCanceled: entered only by fmi2CancelStep, which is legal only in stepInProgress;
- stepFailed: entered only when fmi2DoStep returns fmi2Discard; these FMUs never discard a step
  (a step either completes or is refused with fmi2Error);
- fatal: entered only on fmi2Fatal, which the layer returns only for an internal panic, which no
  valid call triggers.

Not testable for that reason, but visible in src/fmi2/abi.rs: its mask of the fmi2GetXXXStatus
functions includes stepCanceled, a blank cell of the table; fmi2FreeInstance checks no state (the
table forbids it in stepInProgress and fatal).

Where the implementation disagrees with the standard, the pair is listed in KNOWN_DISAGREEMENTS
and checked in a separate strict-xfail test that asserts the standard's expectation: the
disagreement shows as xfailed, and the day the implementation follows the standard the test
XPASSes, which fails the run (strict) so that the entry is removed.
"""

import ctypes
import math
import xml.etree.ElementTree as ET
import zipfile
from collections import Counter
from ctypes import POINTER, c_char_p, c_double, c_int, c_size_t, c_uint, c_void_p
from dataclasses import dataclass
from pathlib import Path

import pytest
from fmpy import extract

import conftest
from conftest import DIST, FMI2_CS_FUNCTIONS

# ---------------------------------------------------------------------------------------------
# The standard's table, typed in from FMI 2.0.x (identical in 2.0.1 ... 2.0.5), "FMI for
# Co-Simulation", section 4.2.4 "State Machine of Calling Sequence from Master to Slave": "The
# allowed function calls in the respective states are summarized in the following table".
# "x" = call is allowed in the corresponding state, "." = blank cell (not allowed), a number =
# allowed if the footnote's condition holds.

STATES = (
    "startEnd", "instantiated", "initializationMode", "stepComplete", "stepInProgress",
    "stepFailed", "stepCanceled", "terminated", "error", "fatal",
)
STANDARD_TABLE = {
    #                                start  inst  init  stCo  stIP  stFa  stCa  term  err   fatal
    "fmi2GetTypesPlatform":         "x     x     x     x     x     x     x     x     x     .",
    "fmi2GetVersion":               "x     x     x     x     x     x     x     x     x     .",
    "fmi2SetDebugLogging":          ".     x     x     x     x     x     x     x     x     .",
    "fmi2Instantiate":              "x     .     .     .     .     .     .     .     .     .",
    "fmi2FreeInstance":             ".     x     x     x     .     x     x     x     x     .",
    "fmi2SetupExperiment":          ".     x     .     .     .     .     .     .     .     .",
    "fmi2EnterInitializationMode":  ".     x     .     .     .     .     .     .     .     .",
    "fmi2ExitInitializationMode":   ".     .     x     .     .     .     .     .     .     .",
    "fmi2Terminate":                ".     .     .     x     .     x     .     .     .     .",
    "fmi2Reset":                    ".     x     x     x     .     x     x     x     x     .",
    "fmi2GetReal":                  ".     .     2     x     .     8     7     x     7     .",
    "fmi2GetInteger":               ".     .     2     x     .     8     7     x     7     .",
    "fmi2GetBoolean":               ".     .     2     x     .     8     7     x     7     .",
    "fmi2GetString":                ".     .     2     x     .     8     7     x     7     .",
    "fmi2SetReal":                  ".     1     3     6     .     .     .     .     .     .",
    "fmi2SetInteger":               ".     1     3     6     .     .     .     .     .     .",
    "fmi2SetBoolean":               ".     1     3     6     .     .     .     .     .     .",
    "fmi2SetString":                ".     1     3     6     .     .     .     .     .     .",
    "fmi2GetFMUstate":              ".     x     x     x     .     8     7     x     7     .",
    "fmi2SetFMUstate":              ".     x     x     x     .     x     x     x     x     .",
    "fmi2FreeFMUstate":             ".     x     x     x     .     x     x     x     x     .",
    "fmi2SerializedFMUstateSize":   ".     x     x     x     .     x     x     x     x     .",
    "fmi2SerializeFMUstate":        ".     x     x     x     .     x     x     x     x     .",
    "fmi2DeSerializeFMUstate":      ".     x     x     x     .     x     x     x     x     .",
    "fmi2GetDirectionalDerivative": ".     .     x     x     .     8     7     x     7     .",
    "fmi2SetRealInputDerivatives":  ".     x     x     x     .     .     .     .     .     .",
    "fmi2GetRealOutputDerivatives": ".     .     .     x     .     8     x     x     7     .",
    "fmi2DoStep":                   ".     .     .     x     .     .     .     .     .     .",
    "fmi2CancelStep":               ".     .     .     .     x     .     .     .     .     .",
    "fmi2GetStatus":                ".     .     .     x     x     x     .     x     .     .",
    "fmi2GetRealStatus":            ".     .     .     x     x     x     .     x     .     .",
    "fmi2GetIntegerStatus":         ".     .     .     x     x     x     .     x     .     .",
    "fmi2GetBooleanStatus":         ".     .     .     x     x     x     .     x     .     .",
    "fmi2GetStringStatus":          ".     .     .     x     x     x     .     x     .     .",
}
# The table's footnotes, verbatim:
FOOTNOTES = {
    "1": 'for a variable with variability != "constant" that has initial = "exact" or "approx"',
    "2": 'for a variable with causality = "output" or variables listed under '
         "<ModelStructure><InitialUnknowns>",
    "3": 'for a variable with variability != "constant" that has initial = "exact", '
         'or causality = "input"',
    "6": 'for a variable with causality = "input" or (causality = "parameter" and '
         'variability = "tunable")',
    "7": "always, but retrieved values are usable for debugging only",
    "8": "always, but if status is other than fmi2Terminated, retrieved values are useable for "
         "debugging only",
}


def standard_cell(function: str, state: str) -> str:
    return STANDARD_TABLE[function].split()[STATES.index(state)]


def footnote_holds(note: str, var: "Var") -> bool:
    """The condition of footnote 1, 2, 3 or 6 for one variable (the table's own words above)."""
    if note == "1":
        return var.variability != "constant" and var.initial in ("exact", "approx")
    if note == "2":
        return var.causality == "output" or var.initial_unknown
    if note == "3":
        return (var.variability != "constant" and var.initial == "exact") or var.causality == "input"
    if note == "6":
        return var.causality == "input" or (var.causality == "parameter" and var.variability == "tunable")
    raise AssertionError(f"footnote {note} has no condition")


# The default of `initial` where a variable does not give one (FMI 2.0 section 2.2.7, the table of
# causality x variability; None: no initial is defined for that combination, e.g. inputs).
def default_initial(causality: str, variability: str):
    if causality == "parameter":
        return "exact"
    if causality == "calculatedParameter":
        return "calculated"
    if causality in ("input", "independent"):
        return None
    if variability == "constant":
        return "exact"
    return "calculated"  # output or local, not constant


REACHABLE = ("instantiated", "initializationMode", "stepComplete", "terminated", "error")
assert set(STANDARD_TABLE) == FMI2_CS_FUNCTIONS
FUNCTIONS = [f for f in STANDARD_TABLE if f != "fmi2Instantiate"]

OK, WARNING, DISCARD, ERROR, FATAL, PENDING = range(6)
STATUS_NAMES = ("fmi2OK", "fmi2Warning", "fmi2Discard", "fmi2Error", "fmi2Fatal", "fmi2Pending")
DO_STEP_STATUS, PENDING_STATUS, LAST_SUCCESSFUL_TIME, TERMINATED = range(4)  # fmi2StatusKind

# Where the standard makes a valid call in an allowed state return something other than fmi2OK.
# "Retrieving Status Information from the Slave" (4.2.3): "If a status is required which cannot
# be retrieved by the slave it returns fmi2Discard". The kinds: fmi2DoStepStatus (fmi2Status)
# and fmi2PendingStatus (fmi2String) "can be called when the fmi2DoStep function returned
# fmi2Pending", fmi2LastSuccessfulTime (fmi2Real) and fmi2Terminated (fmi2Boolean) "can be called
# after fmi2DoStep(..) returned fmi2Discard" -- none of which happened, so fmi2OK or fmi2Discard.
# No status kind has the type fmi2Integer, so fmi2GetIntegerStatus has no valid argument at all:
# fmi2Discard (status cannot be retrieved) or fmi2Error (bad argument), never a call-sequence
# refusal. The capability-gated functions can only be refused (fmi2Error) when the capability
# flag is off ("not supported", never "illegal call sequence"); see CAPABILITY.
ALLOWED_STATUS = {
    "fmi2GetStatus": {OK, DISCARD},
    "fmi2GetRealStatus": {OK, DISCARD},
    "fmi2GetBooleanStatus": {OK, DISCARD},
    "fmi2GetStringStatus": {OK, DISCARD},
    "fmi2GetIntegerStatus": {DISCARD, ERROR},
}
# Function -> the <CoSimulation> capability that makes it usable (4.3.1). With the capability off
# the master must not call the function; an FMU that is called anyway refuses with fmi2Error.
CAPABILITY = {
    "fmi2GetDirectionalDerivative": "providesDirectionalDerivative",
    "fmi2SetRealInputDerivatives": "canInterpolateInputs",
    "fmi2GetRealOutputDerivatives": "maxOutputDerivativeOrder",
}

# Where the implementation does not do what the table says, found by this test: (state,
# function, (causality, variability, initial) of the variable) -> what the FMU does instead. Each
# is checked against the standard, in every FMU that has such a variable, by
# test_known_disagreement (strict xfail), and left out of the main test.
_GETS = ("fmi2GetReal", "fmi2GetInteger", "fmi2GetBoolean", "fmi2GetString")
_SETS = ("fmi2SetReal", "fmi2SetInteger", "fmi2SetBoolean", "fmi2SetString")
_SETTING_AN_INPUT_BEFORE_INITIALIZATION = (
    "the FMU accepts fmi2SetXXX of an input in instantiated (fmi2OK); footnote 1 allows only "
    'variables with initial = "exact" or "approx", and the text of 4.2.4 says of instantiated: '
    '"this does not include inputs as they do not have an initial attribute"'
)
_GETTING_A_NON_UNKNOWN_IN_INITIALIZATION = (
    "the FMU answers fmi2GetXXX of a parameter or an input in initializationMode (fmi2OK); "
    'footnote 2 allows only causality = "output" and the <InitialUnknowns>'
)
KNOWN_DISAGREEMENTS = {
    **{("instantiated", f, ("input", v, None)): _SETTING_AN_INPUT_BEFORE_INITIALIZATION
       for f in _SETS for v in ("continuous", "discrete")},
    **{("initializationMode", f, kind): _GETTING_A_NON_UNKNOWN_IN_INITIALIZATION
       for f in _GETS
       for kind in (("parameter", "fixed", "exact"), ("parameter", "tunable", "exact"),
                    ("input", "continuous", None), ("input", "discrete", None))},
}

# ---------------------------------------------------------------------------------------------
# The C ABI through ctypes.


class Api:
    """The 34 functions of one FMU's binary, with their C signatures."""

    SIGNATURES = {
        "fmi2GetTypesPlatform": (c_char_p,),
        "fmi2GetVersion": (c_char_p,),
        "fmi2SetDebugLogging": (c_int, c_void_p, c_int, c_size_t, c_void_p),
        "fmi2Instantiate": (c_void_p, c_char_p, c_int, c_char_p, c_char_p, c_void_p, c_int, c_int),
        "fmi2FreeInstance": (None, c_void_p),
        "fmi2SetupExperiment": (c_int, c_void_p, c_int, c_double, c_double, c_int, c_double),
        "fmi2EnterInitializationMode": (c_int, c_void_p),
        "fmi2ExitInitializationMode": (c_int, c_void_p),
        "fmi2Terminate": (c_int, c_void_p),
        "fmi2Reset": (c_int, c_void_p),
        "fmi2GetReal": (c_int, c_void_p, POINTER(c_uint), c_size_t, POINTER(c_double)),
        "fmi2GetInteger": (c_int, c_void_p, POINTER(c_uint), c_size_t, POINTER(c_int)),
        "fmi2GetBoolean": (c_int, c_void_p, POINTER(c_uint), c_size_t, POINTER(c_int)),
        "fmi2GetString": (c_int, c_void_p, POINTER(c_uint), c_size_t, POINTER(c_char_p)),
        "fmi2SetReal": (c_int, c_void_p, POINTER(c_uint), c_size_t, POINTER(c_double)),
        "fmi2SetInteger": (c_int, c_void_p, POINTER(c_uint), c_size_t, POINTER(c_int)),
        "fmi2SetBoolean": (c_int, c_void_p, POINTER(c_uint), c_size_t, POINTER(c_int)),
        "fmi2SetString": (c_int, c_void_p, POINTER(c_uint), c_size_t, POINTER(c_char_p)),
        "fmi2GetFMUstate": (c_int, c_void_p, POINTER(c_void_p)),
        "fmi2SetFMUstate": (c_int, c_void_p, c_void_p),
        "fmi2FreeFMUstate": (c_int, c_void_p, POINTER(c_void_p)),
        "fmi2SerializedFMUstateSize": (c_int, c_void_p, c_void_p, POINTER(c_size_t)),
        "fmi2SerializeFMUstate": (c_int, c_void_p, c_void_p, c_char_p, c_size_t),
        "fmi2DeSerializeFMUstate": (c_int, c_void_p, c_char_p, c_size_t, POINTER(c_void_p)),
        "fmi2GetDirectionalDerivative": (
            c_int, c_void_p, POINTER(c_uint), c_size_t, POINTER(c_uint), c_size_t,
            POINTER(c_double), POINTER(c_double),
        ),
        "fmi2SetRealInputDerivatives": (
            c_int, c_void_p, POINTER(c_uint), c_size_t, POINTER(c_int), POINTER(c_double),
        ),
        "fmi2GetRealOutputDerivatives": (
            c_int, c_void_p, POINTER(c_uint), c_size_t, POINTER(c_int), POINTER(c_double),
        ),
        "fmi2DoStep": (c_int, c_void_p, c_double, c_double, c_int),
        "fmi2CancelStep": (c_int, c_void_p),
        "fmi2GetStatus": (c_int, c_void_p, c_int, POINTER(c_int)),
        "fmi2GetRealStatus": (c_int, c_void_p, c_int, POINTER(c_double)),
        "fmi2GetIntegerStatus": (c_int, c_void_p, c_int, POINTER(c_int)),
        "fmi2GetBooleanStatus": (c_int, c_void_p, c_int, POINTER(c_int)),
        "fmi2GetStringStatus": (c_int, c_void_p, c_int, POINTER(c_char_p)),
    }

    def __init__(self, library: Path):
        assert set(self.SIGNATURES) == FMI2_CS_FUNCTIONS
        self.dll = ctypes.CDLL(str(library))
        for name, (restype, *argtypes) in self.SIGNATURES.items():
            fn = getattr(self.dll, name)
            fn.restype, fn.argtypes = restype, argtypes
            setattr(self, name, fn)


@dataclass
class Var:
    name: str
    vr: int
    type: str
    causality: str
    variability: str
    initial: str | None  # the given one or the standard's default
    start: str | None
    initial_unknown: bool

    @property
    def kind(self) -> str:
        return f"{self.type} {self.causality}/{self.variability}/initial={self.initial}"


@dataclass
class Fmu:
    name: str
    api: Api
    guid: bytes
    resources: bytes
    capabilities: dict
    variables: list

    def representatives(self, type_name: str) -> list:
        """One variable of every (causality, variability, initial) class of this type."""
        seen = {}
        for v in self.variables:
            if v.type == type_name:
                seen.setdefault((v.causality, v.variability, v.initial), v)
        return list(seen.values())

    def first(self, type_name: str, causality: str):
        return next((v for v in self.variables if v.type == type_name and v.causality == causality), None)


def parse_description(xml: bytes) -> tuple:
    """(guid, modelIdentifier, CoSimulation capabilities, variables) of a modelDescription.xml."""
    root = ET.fromstring(xml)
    cs = root.find("CoSimulation")
    scalars = root.find("ModelVariables").findall("ScalarVariable")
    unknowns = root.find("ModelStructure").find("InitialUnknowns")
    initial_unknowns = {int(u.get("index")) for u in (unknowns if unknowns is not None else [])}
    variables = []
    for index, sv in enumerate(scalars, start=1):
        (typed,) = [child for child in sv if child.tag in ("Real", "Integer", "Boolean", "String", "Enumeration")]
        causality = sv.get("causality", "local")
        variability = sv.get("variability", "continuous" if typed.tag == "Real" else "discrete")
        variables.append(Var(
            name=sv.get("name"), vr=int(sv.get("valueReference")), type=typed.tag,
            causality=causality, variability=variability,
            initial=sv.get("initial") or default_initial(causality, variability),
            start=typed.get("start"), initial_unknown=index in initial_unknowns,
        ))
    return root.get("guid"), cs.get("modelIdentifier"), dict(cs.attrib), variables


def load_fmu(path: Path, unzip_root: Path) -> Fmu:
    directory = Path(extract(str(path), unzipdir=str(unzip_root / path.stem)))
    guid, identifier, capabilities, variables = parse_description((directory / "modelDescription.xml").read_bytes())
    library = directory / "binaries" / "linux64" / (identifier + ".so")
    return Fmu(path.stem, Api(library), guid.encode(), (directory / "resources").as_uri().encode(),
               capabilities, variables)


def capability_on(fmu: Fmu, function: str) -> bool:
    value = fmu.capabilities.get(CAPABILITY[function], "false")
    return value == "true" or (value.isdigit() and int(value) > 0)


# ---------------------------------------------------------------------------------------------
# Instances driven into a state.


class Instance:
    def __init__(self, fmu: Fmu, name: str):
        self.fmu, self.api = fmu, fmu.api
        self.c = self.api.fmi2Instantiate(
            name.encode(), 1, fmu.guid, fmu.resources,  # 1 = fmi2CoSimulation
            ctypes.addressof(conftest.CAPTURING_CALLBACKS), 0, 1,
        )
        assert self.c, f"{fmu.name}: fmi2Instantiate returned NULL"
        self.time = 0.0
        self.freed = False

    def require(self, what: str, status: int, wanted=(OK,)):
        assert status in wanted, (
            f"{self.fmu.name}: driving the instance, {what} returned {STATUS_NAMES[status]}; log: {conftest.LOG[-3:]}"
        )

    def drive(self, state: str) -> None:
        if state == "instantiated":
            return
        self.require("fmi2SetupExperiment", self.api.fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 0, 0.0))
        self.require("fmi2EnterInitializationMode", self.api.fmi2EnterInitializationMode(self.c))
        if state == "initializationMode":
            return
        self.require("fmi2ExitInitializationMode", self.api.fmi2ExitInitializationMode(self.c))
        self.require("fmi2DoStep", self.api.fmi2DoStep(self.c, 0.0, 1e-3, 0))
        self.time = 1e-3
        if state == "stepComplete":
            return
        if state == "terminated":
            self.require("fmi2Terminate", self.api.fmi2Terminate(self.c))
            return
        assert state == "error"
        u = self.fmu.first("Real", "input")
        if u is not None:  # a NaN input: legal in stepComplete, refused for its value
            status = self.api.fmi2SetReal(self.c, vrs(u), 1, (c_double * 1)(math.nan))
            self.require(f"fmi2SetReal({u.name} = NaN)", status, (ERROR,))
        else:  # no inputs: a NaN step size, refused for its value
            self.require("fmi2DoStep(h = NaN)", self.api.fmi2DoStep(self.c, self.time, math.nan, 0), (ERROR,))

    def free(self):
        if not self.freed:
            self.api.fmi2FreeInstance(self.c)
            self.freed = True


def vrs(*variables):
    return (c_uint * max(1, len(variables)))(*[v.vr for v in variables])


def value_of(var: Var):
    """A valid value to set: the start value, else a neutral one."""
    if var.type == "Real":
        return float(var.start) if var.start is not None else 0.0
    if var.type in ("Integer", "Enumeration"):
        return int(var.start) if var.start is not None else 0
    if var.type == "Boolean":
        return 1 if var.start == "true" else 0
    return (var.start or "").encode()


CTYPE = {"Real": c_double, "Integer": c_int, "Enumeration": c_int, "Boolean": c_int, "String": c_char_p}


def call_with_valid_arguments(inst: Instance, function: str, var: Var | None, type_name: str | None) -> int:
    """Call `function` once with valid arguments; preconditions (an FMU state to set, free or
    serialize) use only functions the standard allows in every reachable state and must succeed.
    Returns the status (OK for the void fmi2FreeInstance and the two strings)."""
    api, c = inst.api, inst.c
    fn = getattr(api, function)
    if function == "fmi2GetTypesPlatform":
        assert fn() == b"default"
        return OK
    if function == "fmi2GetVersion":
        assert fn() == b"2.0"
        return OK
    if function == "fmi2FreeInstance":
        inst.free()
        return OK
    if function == "fmi2SetDebugLogging":
        return fn(c, 1, 0, None)
    if function == "fmi2SetupExperiment":
        return fn(c, 0, 0.0, 0.0, 0, 0.0)
    if function in ("fmi2EnterInitializationMode", "fmi2ExitInitializationMode", "fmi2Terminate",
                    "fmi2Reset", "fmi2CancelStep"):
        return fn(c)
    if function == "fmi2DoStep":
        return fn(c, inst.time, 1e-3, 0)
    if function[:7] in ("fmi2Get", "fmi2Set") and type_name is not None:
        ctype = CTYPE[type_name]
        n = 0 if var is None else 1
        values = (ctype * 1)()
        if function.startswith("fmi2Set") and var is not None:
            values[0] = value_of(var)
        return fn(c, vrs(*([var] if var else [])), n, values)

    def get_state():
        state = c_void_p()
        inst.require("fmi2GetFMUstate (precondition)", api.fmi2GetFMUstate(c, ctypes.byref(state)))
        return state

    def serialize(state):
        size = c_size_t()
        inst.require("fmi2SerializedFMUstateSize (precondition)",
                     api.fmi2SerializedFMUstateSize(c, state, ctypes.byref(size)))
        buffer = ctypes.create_string_buffer(size.value)
        inst.require("fmi2SerializeFMUstate (precondition)", api.fmi2SerializeFMUstate(c, state, buffer, size.value))
        return buffer.raw

    if function == "fmi2GetFMUstate":
        state = c_void_p()
        return fn(c, ctypes.byref(state))
    if function in ("fmi2SetFMUstate", "fmi2FreeFMUstate", "fmi2SerializedFMUstateSize",
                    "fmi2SerializeFMUstate", "fmi2DeSerializeFMUstate"):
        state = get_state()
        conftest.LOG.clear()  # the tested call's messages only
        if function == "fmi2SetFMUstate":
            return fn(c, state)
        if function == "fmi2FreeFMUstate":
            return fn(c, ctypes.byref(state))
        if function == "fmi2SerializedFMUstateSize":
            size = c_size_t()
            return fn(c, state, ctypes.byref(size))
        if function == "fmi2SerializeFMUstate":
            size = c_size_t()
            inst.require("fmi2SerializedFMUstateSize (precondition)",
                         api.fmi2SerializedFMUstateSize(c, state, ctypes.byref(size)))
            conftest.LOG.clear()
            return fn(c, state, ctypes.create_string_buffer(size.value), size.value)
        blob = serialize(state)
        conftest.LOG.clear()
        restored = c_void_p()
        return fn(c, blob, len(blob), ctypes.byref(restored))
    if function == "fmi2GetDirectionalDerivative":
        out = next(v for v in inst.fmu.variables if v.causality == "output" and v.type == "Real")
        known = inst.fmu.first("Real", "input") or out
        return fn(c, vrs(out), 1, vrs(known), 1, (c_double * 1)(1.0), (c_double * 1)())
    if function == "fmi2SetRealInputDerivatives":
        u = inst.fmu.first("Real", "input")
        return fn(c, vrs(*([u] if u else [])), 1 if u else 0, (c_int * 1)(1), (c_double * 1)(0.0))
    if function == "fmi2GetRealOutputDerivatives":
        y = inst.fmu.first("Real", "output")
        return fn(c, vrs(y), 1, (c_int * 1)(1), (c_double * 1)())
    if function == "fmi2GetStatus":
        return fn(c, DO_STEP_STATUS, ctypes.byref(c_int()))
    if function == "fmi2GetRealStatus":
        return fn(c, LAST_SUCCESSFUL_TIME, ctypes.byref(c_double()))
    if function == "fmi2GetIntegerStatus":
        return fn(c, DO_STEP_STATUS, ctypes.byref(c_int()))
    if function == "fmi2GetBooleanStatus":
        return fn(c, TERMINATED, ctypes.byref(c_int()))
    if function == "fmi2GetStringStatus":
        return fn(c, PENDING_STATUS, ctypes.byref(c_char_p()))
    raise AssertionError(f"no valid call for {function}")


# ---------------------------------------------------------------------------------------------
# One check: a fresh instance, one state, one call.


@dataclass(frozen=True)
class Case:
    state: str
    function: str
    type_name: str | None = None  # fmi2Get/SetXXX: the variable's type
    var_name: str | None = None  # None: nvr = 0 (the FMU has no variable of this type)

    def __str__(self):
        what = ""
        if self.type_name:
            what = f"({self.var_name or f'nvr=0, no {self.type_name} variable'})"
        return f"{self.function}{what} in {self.state}"


def expectation(fmu: Fmu, case: Case) -> tuple[str, set, str]:
    """(verdict, accepted statuses, why) from the standard's table for this call.
    verdict: "allowed", "illegal" (blank cell: refused as an illegal call sequence) or
    "condition" (a footnote's condition fails for this variable: refused with fmi2Error)."""
    cell = standard_cell(case.function, case.state)
    if cell == ".":
        return "illegal", {ERROR}, "blank cell"
    if case.function in CAPABILITY and not capability_on(fmu, case.function):
        flag = CAPABILITY[case.function]
        return "capability", {ERROR}, f'cell "{cell}", but {flag}="{fmu.capabilities.get(flag)}"'
    if cell in FOOTNOTES and cell not in ("7", "8"):
        var = next((v for v in fmu.variables if v.name == case.var_name), None)
        if var is not None and not footnote_holds(cell, var):
            return "condition", {ERROR}, f"footnote {cell} ({FOOTNOTES[cell]}) fails for {var.kind}"
        why = f"footnote {cell} holds for {var.kind}" if var else f"footnote {cell}, nvr = 0"
        return "allowed", {OK}, why
    return "allowed", ALLOWED_STATUS.get(case.function, {OK}), f'cell "{cell}"'


def run_case(fmu: Fmu, case: Case) -> str | None:
    """None if the FMU does what the standard says, else what it did instead."""
    inst = Instance(fmu, f"{fmu.name}-{case.state}-{case.function}")
    try:
        inst.drive(case.state)
        var = next((v for v in fmu.variables if v.name == case.var_name), None)
        conftest.LOG.clear()
        status = call_with_valid_arguments(inst, case.function, var, case.type_name)
        messages = [m for _, _, m in conftest.LOG]
        errors = [m for s, _, m in conftest.LOG if s >= ERROR]
        illegal = [m for m in messages if "illegal call sequence" in m]
        illegal_errors = [m for m in errors if "illegal call sequence" in m]
        verdict, accepted, why = expectation(fmu, case)
        got = f"{STATUS_NAMES[status]}" + (f" ({errors[-1]!r})" if errors else "")
        if status not in accepted:
            return f"{case}: standard ({why}) wants {' or '.join(STATUS_NAMES[s] for s in sorted(accepted))}, got {got}"
        if verdict == "illegal" and not illegal_errors:
            return f"{case}: refused, but no 'illegal call sequence' error message: {messages}"
        if verdict != "illegal" and illegal:
            return f"{case}: standard allows it ({why}), but the FMU says {illegal[-1]!r}"
        if verdict == "allowed" and case.function == "fmi2FreeInstance" and errors:
            return f"{case}: allowed, but logged {errors}"
        return None
    finally:
        inst.free()


def cases(fmu: Fmu) -> list:
    out = []
    for state in REACHABLE:
        for function in FUNCTIONS:
            if function[:7] in ("fmi2Get", "fmi2Set") and function[7:] in ("Real", "Integer", "Boolean", "String"):
                type_name = function[7:]
                reps = fmu.representatives(type_name)
                if reps:
                    out += [Case(state, function, type_name, v.name) for v in reps]
                else:
                    out.append(Case(state, function, type_name, None))
            else:
                out.append(Case(state, function))
    return out


def disagreement_key(fmu: Fmu, case: Case):
    var = next((v for v in fmu.variables if v.name == case.var_name), None)
    if var is None:
        return None
    key = (case.state, case.function, (var.causality, var.variability, var.initial))
    return key if key in KNOWN_DISAGREEMENTS else None


FMU_PATHS = conftest.all_fmus()


@pytest.fixture(scope="module")
def fmus(tmp_path_factory):
    if not FMU_PATHS:
        pytest.fail(f"no FMU in {DIST}: run `make fmus` first")
    root = tmp_path_factory.mktemp("state_machine")
    return {p.stem: load_fmu(p, root) for p in FMU_PATHS}


def test_the_typed_table_is_complete():
    assert len(STATES) == 10
    for function, row in STANDARD_TABLE.items():
        cells = row.split()
        assert len(cells) == len(STATES), function
        assert set(cells) <= {"x", ".", *FOOTNOTES}, function


@pytest.mark.parametrize("name", [p.stem for p in FMU_PATHS])
def test_every_function_in_every_reachable_state_as_the_standard_says(fmus, name, record_property):
    fmu = fmus[name]
    checked, pairs, skipped, found = Counter(), set(), [], []
    for case in cases(fmu):
        pairs.add((case.state, case.function))
        if disagreement_key(fmu, case):
            skipped.append(case)
            continue
        verdict = expectation(fmu, case)[0]
        checked[verdict] += 1
        problem = run_case(fmu, case)
        if problem:
            found.append(problem)
    total = sum(checked.values())
    print(f"\n{name}: {len(pairs)} (state, function) pairs in {total + len(skipped)} calls: {total} checked "
          f"here ({', '.join(f'{k} {v}' for k, v in sorted(checked.items()))}), {len(skipped)} known "
          "disagreements in test_known_disagreement")
    record_property("pairs", len(pairs))
    record_property("calls", total)
    assert not found, f"{len(found)} calls disagree with the FMI 2.0 table:\n" + "\n".join(found)


def known_disagreement_params():
    """(FMU, key) for every known disagreement the FMU has a variable for (read from the .fmu at
    collection time)."""
    params = []
    for path in FMU_PATHS:
        with zipfile.ZipFile(path) as z:
            variables = parse_description(z.read("modelDescription.xml"))[3]
        kinds = {(v.type, (v.causality, v.variability, v.initial)) for v in variables}
        for key, reason in KNOWN_DISAGREEMENTS.items():
            state, function, kind = key
            if (function[7:], kind) in kinds:
                params.append(pytest.param(path.stem, key, id=f"{path.stem}-{state}-{function}-{'/'.join(map(str, kind))}",
                                           marks=pytest.mark.xfail(strict=True, reason=reason)))
    return params


@pytest.mark.parametrize("name,key", known_disagreement_params())
def test_known_disagreement(fmus, name, key):
    """The standard's expectation for a pair where the implementation is known to differ."""
    fmu = fmus[name]
    matching = [c for c in cases(fmu) if disagreement_key(fmu, c) == key]
    assert matching, key
    problems = [p for p in (run_case(fmu, c) for c in matching) if p]
    assert not problems, "\n".join(problems)
