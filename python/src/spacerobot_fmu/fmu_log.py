"""The FMUs' log messages: LogMessage, and the routing of each instance's messages to its own sink
(a deque of the Slave, or anything with append). Imports FMPy only.

FMI 2.0. FMPy formats the FMU's printf-style messages in a native proxy that keeps ONE
process-wide pointer to the last Python logger it was handed (fmpy.logging.addLoggerProxy): a
short-lived Python logger that is garbage-collected leaves every later FMU that logs calling
freed memory. So this module makes one logger for the life of the process, hands it to the
proxy, and routes each message to the instance it came from by the callbacks'
componentEnvironment (a per-instance key, route()). claim_logger() takes the proxy back in case
other code (fmpy.simulate_fmu with a logger of its own, since collected) took it meanwhile: the
Slave calls it before every FMPy-wrapped call, CoSimulation before every run. Messages from
instances this module did not route (fmpy's default callbacks go through the same proxy) are
printed as FMPy prints them.

FMI 3.0 has no such proxy: FMPy keeps each instance's own callback alive with the instance
(fmi3_logger).
"""

from __future__ import annotations

import itertools
import threading
from ctypes import byref
from typing import NamedTuple

from fmpy.fmi1 import calloc, free
from fmpy.fmi2 import (
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy.logging import addLoggerProxy

STATUS_NAMES = ("OK", "WARNING", "DISCARD", "ERROR", "FATAL", "PENDING")
ERROR_STATUS = 3  # fmi2Error and fmi3Error


class LogMessage(NamedTuple):
    """One message an FMU logged (unpacks as (status, category, text))."""

    status: int
    category: str
    text: str

    def __str__(self) -> str:
        label = STATUS_NAMES[self.status] if 0 <= self.status < len(STATUS_NAMES) else str(self.status)
        return f"[{label}] {self.text}"


# ---- the FMI 2.0 process-wide logger -------------------------------------------------------------

_SINKS: dict[int, object] = {}  # componentEnvironment key -> that instance's messages
_KEYS = itertools.count(1)


def _log(env, instance_name, status, category, message):
    entry = _message(status, category, message)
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
    """FMI 2.0 callbacks whose log messages go to `sink` (anything with append; LogMessage
    tuples) through this module's one logger: for importers that call an FMU's C functions
    themselves. Keep the returned struct alive while instances use it."""
    return route(sink)[1]


def route(sink) -> tuple[int, fmi2CallbackFunctions]:
    """A new key whose messages go to `sink`, and the FMI 2.0 callbacks that carry it; unroute(key)
    when the instance is freed."""
    key = next(_KEYS)
    _SINKS[key] = sink
    return key, _callbacks(key)


def unroute(key: int) -> None:
    _SINKS.pop(key, None)


def fmi3_logger(sink):
    """An FMI 3.0 logMessage function appending to `sink` (FMPy hands each FMI 3.0 instance its
    own ctypes callback and keeps it alive with the instance: no proxy to share)."""

    def log_message(env, status, category, message):
        sink.append(_message(status, category, message))

    return log_message


def _message(status, category, message) -> LogMessage:
    return LogMessage(int(status), (category or b"").decode("utf-8", "replace"),
                      (message or b"").decode("utf-8", "replace"))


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
