"""One FMPy slave wrapper for every FMI 2.0 Co-Simulation FMU the project runs.

    from spacerobot_fmu.fmu import Slave
    with Slave("dist/PolynomialPlanner.fmu", logging_on=True) as planner:
        planner.setupExperiment(startTime=0.0)
        planner.set("base.theta_final", 0.05)     # by name, converted to the variable's type
        planner.initialize()                      # enter + exit initialization mode
        lo, hi = planner.get_many(["base.theta_final_min", "base.theta_final_max"])
        print(planner.messages)                   # what the FMU logged, this instance only

Slave is an fmpy FMU2Slave (every FMPy method is there) that also extracts the FMU (once per
process and file), instantiates itself, sets and gets variables by name with their FMI type,
keeps the FMU's log messages of this instance in `messages`, and raises FMUError (an
FMICallException carrying the FMU's error messages) when a call fails.

The logger. FMPy formats the FMU's printf-style messages in a native proxy that keeps ONE
process-wide pointer to the last Python logger it was handed (fmpy.logging.addLoggerProxy): a
short-lived Python logger that is garbage-collected leaves every later FMU that logs calling
freed memory. So this module makes one logger for the life of the process, hands it to the
proxy, and routes each message to the instance it came from by the callbacks'
componentEnvironment (a per-instance key). It reclaims the proxy before every FMPy-wrapped call
and every CoSimulation run, in case other code (fmpy.simulate_fmu with a logger of its own, since
collected) took it meanwhile. Messages from instances this
module did not create (fmpy's default callbacks go through the same proxy) are printed as FMPy
prints them.
"""

from __future__ import annotations

import atexit
import ctypes
import hashlib
import itertools
import shutil
import tempfile
import threading
from collections import deque
from ctypes import byref
from pathlib import Path
from typing import Iterable, Mapping, NamedTuple

from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException, calloc, free
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy.logging import addLoggerProxy

STATUS_NAMES = ("OK", "WARNING", "DISCARD", "ERROR", "FATAL", "PENDING")
FMI2_ERROR = 3

#: FMI type of a variable -> the type its values travel as (Enumerations are Integers).
EXCHANGE_TYPE = {"Real": "Real", "Integer": "Integer", "Enumeration": "Integer", "Boolean": "Boolean",
                 "String": "String"}


class LogMessage(NamedTuple):
    """One message an FMU logged (unpacks as (status, category, text))."""

    status: int
    category: str
    text: str

    def __str__(self) -> str:
        label = STATUS_NAMES[self.status] if 0 <= self.status < len(STATUS_NAMES) else str(self.status)
        return f"[{label}] {self.text}"


class FMUError(FMICallException):
    """An FMI call failed; `messages` are the error messages the FMU logged for it."""

    def __init__(self, instance: str, function: str, status: int, messages: list[str]):
        super().__init__(function, status)
        self.instance = instance
        self.messages = messages
        detail = "; ".join(m.strip() for m in messages) or "the FMU logged no error message"
        self.args = (f"{instance}: {function} failed with status {status} "
                     f"({STATUS_NAMES[status] if 0 <= status < 6 else 'illegal'}): {detail}",)

    @property
    def message(self) -> str:
        """The FMU's own error text (what a study records)."""
        return "\n".join(m.strip() for m in self.messages) or str(self)


# ---- the process-wide logger ------------------------------------------------------------------

_SINKS: dict[int, deque] = {}  # componentEnvironment key -> that instance's messages
_KEYS = itertools.count(1)
_MAX_MESSAGES = 2000  # per instance; a long-lived worker instance must not grow without bound


def _log(env, instance_name, status, category, message):
    entry = LogMessage(int(status), (category or b"").decode("utf-8", "replace"),
                       (message or b"").decode("utf-8", "replace"))
    sink = _SINKS.get(env or 0)
    if sink is None:
        print(entry)  # not one of ours: behave as FMPy's default logger
    else:
        sink.append(entry)


# Module globals: they live as long as the process, so the native proxy never calls freed code.
_LOGGER = fmi2CallbackLoggerTYPE(_log)
_ALLOCATE = fmi2CallbackAllocateMemoryTYPE(calloc)
_FREE = fmi2CallbackFreeMemoryTYPE(free)
_PROXY_LOCK = threading.Lock()


def claim_logger() -> None:
    """Make this module's logger the one FMPy's native proxy calls (idempotent, a few us)."""
    # a fresh struct each time: addLoggerProxy replaces its logger by the proxy itself, and a
    # struct handed in twice would make the proxy call itself
    callbacks = fmi2CallbackFunctions()
    callbacks.logger = _LOGGER
    with _PROXY_LOCK:
        addLoggerProxy(byref(callbacks))


def callbacks_for(sink) -> fmi2CallbackFunctions:
    """FMI callbacks whose log messages go to `sink` (anything with append; LogMessage tuples)
    through this module's one logger: for importers that call an FMU's C functions themselves.
    Keep the returned struct alive while instances use it."""
    key = next(_KEYS)
    _SINKS[key] = sink
    return _callbacks(key)


def _callbacks(key: int) -> fmi2CallbackFunctions:
    """Callbacks for one instance: the native proxy as logger, `key` as environment."""
    probe = fmi2CallbackFunctions()
    probe.logger = _LOGGER
    with _PROXY_LOCK:
        addLoggerProxy(byref(probe))  # targets _LOGGER again; probe.logger is now the proxy
    callbacks = fmi2CallbackFunctions()
    callbacks.logger = probe.logger
    callbacks.allocateMemory = _ALLOCATE
    callbacks.freeMemory = _FREE
    callbacks.componentEnvironment = key
    return callbacks


# ---- extraction --------------------------------------------------------------------------------

_EXTRACT_ROOT: Path | None = None
_EXTRACTED: dict[tuple, Path] = {}
_EXTRACT_LOCK = threading.Lock()


def _cleanup() -> None:
    if _EXTRACT_ROOT is not None:
        shutil.rmtree(_EXTRACT_ROOT, ignore_errors=True)


atexit.register(_cleanup)


def file_digest(path: str | Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def extracted(fmu: str | Path) -> Path:
    """The FMU unpacked once per process (keyed by path, size and mtime: a rebuilt FMU is
    unpacked anew); removed when the process exits. A directory is taken as extracted."""
    global _EXTRACT_ROOT
    p = Path(fmu).resolve()
    if p.is_dir():
        return p
    st = p.stat()
    key = (str(p), st.st_size, st.st_mtime_ns)
    with _EXTRACT_LOCK:
        if key not in _EXTRACTED:
            if _EXTRACT_ROOT is None:
                _EXTRACT_ROOT = Path(tempfile.mkdtemp(prefix="spacerobot-fmu-"))
            target = _EXTRACT_ROOT / f"{p.stem}-{len(_EXTRACTED)}"
            _EXTRACTED[key] = Path(extract(str(p), unzipdir=str(target)))
        return _EXTRACTED[key]


_DESCRIPTIONS: dict[tuple, object] = {}


def model_description(fmu: str | Path):
    """fmpy's ModelDescription, read once per process and file version."""
    p = Path(fmu).resolve()
    st = p.stat()
    key = (str(p), st.st_size, st.st_mtime_ns)
    if key not in _DESCRIPTIONS:
        _DESCRIPTIONS[key] = read_model_description(str(p))
    return _DESCRIPTIONS[key]


def variables(fmu: str | Path) -> dict:
    """Variable name -> fmpy ScalarVariable."""
    return {v.name: v for v in model_description(fmu).modelVariables}


def start_value(variable):
    """A variable's declared start value in its Python type (None if it has none)."""
    s = variable.start
    if s is None or not isinstance(s, str):
        return s
    t = EXCHANGE_TYPE.get(variable.type, variable.type)
    if t == "Real":
        return float(s)
    if t == "Integer":
        return int(s)
    if t == "Boolean":
        return s.strip().lower() in ("true", "1")
    return s


def parse_value(variable, text: str):
    """A command-line value for this variable, converted to its FMI type."""
    t = EXCHANGE_TYPE.get(variable.type, variable.type)
    if t == "Boolean":
        low = text.strip().lower()
        if low not in ("true", "false", "1", "0"):
            raise ValueError(f"{variable.name} is Boolean: give true or false, not {text!r}")
        return low in ("true", "1")
    if t == "Integer":
        return int(text)
    if t == "Real":
        return float(text)
    return text


# ---- the slave ---------------------------------------------------------------------------------


class Slave(FMU2Slave):
    """One FMI 2.0 Co-Simulation instance of an FMU file, instantiated on construction.

    fmu: path of the .fmu (or of an extracted FMU's directory); instance_name: defaults to the
    model identifier; unzip_dir: an already extracted copy (default: extracted once per
    process); logging_on: the FMU's loggingOn, every category (errors reach the messages either
    way; never stdout); messages: where this instance's messages go (default: a deque of the
    last 2000, self.messages)."""

    def __init__(self, fmu: str | Path, instance_name: str | None = None, *, unzip_dir: str | Path | None = None,
                 logging_on: bool = False, instantiate: bool = True, messages=None):
        self.fmu = Path(fmu)
        md = model_description(self.fmu)
        if md.coSimulation is None:
            raise ValueError(f"{self.fmu}: not a Co-Simulation FMU")
        if not md.fmiVersion.startswith("2."):
            raise ValueError(f"{self.fmu}: FMI {md.fmiVersion}, need 2.0")
        self.model_description = md
        self.variables = {v.name: v for v in md.modelVariables}
        self.logging_on = logging_on
        self._key = next(_KEYS)
        self.messages = deque(maxlen=_MAX_MESSAGES) if messages is None else messages
        super().__init__(
            guid=md.guid,
            unzipDirectory=str(unzip_dir if unzip_dir is not None else extracted(self.fmu)),
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName=instance_name or md.coSimulation.modelIdentifier,
        )
        self.can_get_set_state = bool(md.coSimulation.canGetAndSetFMUstate)
        self.instantiated = False
        if instantiate:
            self.instantiate()

    def _loadFunctions(self) -> None:
        # FMPy picks the API prefix from the class name (FMU2... -> fmi2): load as FMU2Slave
        cls = self.__class__
        self.__class__ = FMU2Slave
        try:
            FMU2Slave._loadFunctions(self)
        finally:
            self.__class__ = cls

    # -- life cycle --

    def instantiate(self, visible=False, callbacks=None, loggingOn=None):
        """fmi2Instantiate with this module's logger (callbacks=None) routed to self.messages."""
        if callbacks is None:
            callbacks = _callbacks(self._key)
            _SINKS[self._key] = self.messages
        super().instantiate(visible=visible, callbacks=callbacks,
                            loggingOn=self.logging_on if loggingOn is None else loggingOn)
        self.instantiated = True

    def freeInstance(self):
        try:
            super().freeInstance()
        finally:
            self.instantiated = False
            _SINKS.pop(self._key, None)

    def close(self) -> None:
        """Terminate if possible and free the instance (safe to call twice)."""
        if not self.instantiated:
            return
        try:
            self.fmi2Terminate(self.component)  # refused unless initialized: fine
        except FMICallException:
            pass
        self.freeInstance()

    def __enter__(self) -> "Slave":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def initialize(self, parameters: Mapping[str, object] | None = None, *, start_time: float = 0.0,
                   stop_time: float | None = None, tolerance: float | None = None, setup: bool = True) -> None:
        """setupExperiment (unless setup=False), set parameters, enter and exit initialization."""
        if setup:
            self.setupExperiment(tolerance=tolerance, startTime=start_time, stopTime=stop_time)
        self.set_values(parameters or {})
        self.enterInitializationMode()
        self.exitInitializationMode()

    # -- values by name --

    def variable(self, name: str):
        try:
            return self.variables[name]
        except KeyError:
            raise KeyError(f"{self.instanceName} ({self.fmu.name}) has no variable {name!r}") from None

    def names(self, causality: str) -> list[str]:
        return [v.name for v in self.model_description.modelVariables if v.causality == causality]

    def set(self, name: str, value) -> None:
        """Set one variable by name, converting the value to its FMI type."""
        v = self.variable(name)
        t = EXCHANGE_TYPE.get(v.type, v.type)
        vr = [v.valueReference]
        if t == "Real":
            self.setReal(vr, [float(value)])
        elif t == "Integer":
            self.setInteger(vr, [int(value)])
        elif t == "Boolean":
            self.setBoolean(vr, [bool(value)])
        elif t == "String":
            self.setString(vr, [str(value)])
        else:
            raise TypeError(f"{name}: unsupported type {v.type}")

    def set_values(self, values: Mapping[str, object]) -> None:
        for name, value in values.items():
            self.set(name, value)

    def get(self, name: str):
        v = self.variable(name)
        t = EXCHANGE_TYPE.get(v.type, v.type)
        vr = [v.valueReference]
        if t == "Real":
            return self.getReal(vr)[0]
        if t == "Integer":
            return self.getInteger(vr)[0]
        if t == "Boolean":
            return bool(self.getBoolean(vr)[0])
        return self.getString(vr)[0]

    def get_many(self, names: Iterable[str]) -> list[float]:
        """Real variables by name, one fmi2GetReal call."""
        return self.getReal([self.variable(n).valueReference for n in names])

    def value_references(self, names: Iterable[str]) -> list[int]:
        return [self.variable(n).valueReference for n in names]

    # -- messages --

    def clear_messages(self) -> None:
        self.messages.clear()

    def error_messages(self) -> list[str]:
        return [m.text for m in self.messages if m.status >= FMI2_ERROR]

    def raw(self, function: str):
        """The bare ctypes function (no FMPy wrapper): for hot loops that check the status
        themselves, see check()."""
        return self._functions[function]

    def check(self, function: str, status: int) -> None:
        """Raise FMUError for a status returned by a raw() call if it is an error."""
        if status > 1:
            raise FMUError(self.instanceName, function, status, self.error_messages())

    def _call(self, fname: str, *args):
        claim_logger()
        try:
            return super()._call(fname, *args)
        except FMUError:
            raise
        except FMICallException as e:
            raise FMUError(self.instanceName, fname, e.status, self.error_messages()) from None


def c_array(ctype, values) -> ctypes.Array:
    values = list(values)
    return (ctype * len(values))(*values)
