"""One FMPy slave wrapper for every FMU the project runs: FMI 2.0 and 3.0, Co-Simulation and
Model Exchange.

    from spacerobot_fmu.fmu import Slave
    with Slave("dist/PolynomialPlanner.fmu", logging_on=True) as planner:
        planner.initialize({"base.theta_final": 0.05})   # by name, converted to the variable's type
        lo, hi = planner.get_many(["base.theta_final_min", "base.theta_final_max"])
        print(planner.messages)                           # what the FMU logged, this instance only

Slave(...) is an instance of the FMPy class of the FMU's version and interface (every FMPy
method is there) that also extracts the FMU (once per process and file), instantiates itself,
sets and gets variables by name with their FMI type, keeps the FMU's log messages of this
instance in `messages`, and raises FMUError (an FMICallException carrying the FMU's error
messages) when a call fails. A Model Exchange FMU steps like a Co-Simulation one: doStep(t, h)
integrates it with FMPy's CVODE (ModelExchangeSlave). The FMU file's extraction and description:
fmu_file; the log messages' routing: fmu_log. Imports FMPy, fmu_file and fmu_log.
"""

from __future__ import annotations

import math
from collections import deque
from pathlib import Path
from typing import Iterable, Mapping

from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Model, FMU2Slave
from fmpy.fmi3 import FMU3Model, FMU3Slave

from .fmu_file import PYTHON_TYPE, extracted, model_description
from .fmu_log import ERROR_STATUS, STATUS_NAMES, claim_logger, fmi3_logger, route, unroute

_MAX_MESSAGES = 2000  # per instance; a long-lived worker instance must not grow without bound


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


# ---- the slave ---------------------------------------------------------------------------------

#: FMI 2.0: the type of a variable -> FMPy's get and set methods. ACCESS3: the same for FMI 3.0.
ACCESS = {
    "Real": ("getReal", "setReal"),
    "Integer": ("getInteger", "setInteger"),
    "Enumeration": ("getInteger", "setInteger"),
    "Boolean": ("getBoolean", "setBoolean"),
    "String": ("getString", "setString"),
}
ACCESS3 = {
    "Float64": ("getFloat64", "setFloat64"),
    "Float32": ("getFloat32", "setFloat32"),
    "Int32": ("getInt32", "setInt32"),
    "Int64": ("getInt64", "setInt64"),
    "UInt32": ("getUInt32", "setUInt32"),
    "UInt64": ("getUInt64", "setUInt64"),
    "Enumeration": ("getInt64", "setInt64"),
    "Boolean": ("getBoolean", "setBoolean"),
    "String": ("getString", "setString"),
}

CO_SIMULATION, MODEL_EXCHANGE = "CoSimulation", "ModelExchange"

#: CVODE's relative tolerance for a Model Exchange slave when initialize() names none.
MODEL_EXCHANGE_TOLERANCE = 1e-10


class Slave:
    """One instance of an FMU file, FMI 2.0 or 3.0, Co-Simulation or Model Exchange, instantiated
    on construction; the same calls for all four: initialize(), set/get by name, doStep(t, h).

    Slave(...) makes the class of the FMU's version and interface (FMU2CoSimulationSlave,
    FMU3CoSimulationSlave, FMU2ModelExchangeSlave, FMU3ModelExchangeSlave), each an FMPy FMU
    class as well, so every FMPy method of that class is there. A Model Exchange slave's doStep
    integrates the model with FMPy's CVODE (see ModelExchangeSlave).

    fmu: path of the .fmu (or of an extracted FMU's directory); instance_name: defaults to the
    model identifier; interface: CO_SIMULATION or MODEL_EXCHANGE (default: Co-Simulation if the
    FMU has it); unzip_dir: an already extracted copy (default: extracted once per process);
    logging_on: the FMU's loggingOn, every category (errors reach the messages either way; never
    stdout); messages: where this instance's messages go (default: a deque of the last 2000,
    self.messages). interface is read by Slave(...) alone, to pick the class."""

    # set by the version's and the interface's classes
    fmi_version: int
    interface: str
    access: dict  # ACCESS or ACCESS3
    FLOAT: str  # the type of get_many's variables

    def __new__(cls, fmu, *args, interface: str | None = None, **kwargs):
        if cls is Slave:
            md = model_description(fmu)
            cls = _SLAVE_CLASSES[(int(md.fmiVersion[0]), interface or _default_interface(md, fmu))]
        return object.__new__(cls)

    def __init__(self, fmu: str | Path, instance_name: str | None = None, *, interface: str | None = None,
                 unzip_dir: str | Path | None = None, logging_on: bool = False, instantiate: bool = True,
                 messages=None):
        self.fmu = Path(fmu)
        md = model_description(self.fmu)
        if md.fmiVersion[0] != str(self.fmi_version):
            raise ValueError(f"{self.fmu}: FMI {md.fmiVersion}, this class runs FMI {self.fmi_version}")
        kind = md.coSimulation if self.interface == CO_SIMULATION else md.modelExchange
        if kind is None:
            raise ValueError(f"{self.fmu}: not a {self.interface} FMU")
        self.model_description = md
        self.variables = {v.name: v for v in md.modelVariables}
        self.logging_on = logging_on
        self._route = None  # the FMI 2.0 logger's key for this instance while it is instantiated
        self.messages = deque(maxlen=_MAX_MESSAGES) if messages is None else messages
        super().__init__(
            guid=md.guid,
            unzipDirectory=str(unzip_dir if unzip_dir is not None else extracted(self.fmu)),
            modelIdentifier=kind.modelIdentifier,
            instanceName=instance_name or kind.modelIdentifier,
        )
        self.can_get_set_state = bool(kind.canGetAndSetFMUstate)
        self.instantiated = False
        if instantiate:
            self.instantiate()

    # -- life cycle --

    def freeInstance(self):
        try:
            super().freeInstance()
        finally:
            self.instantiated = False
            if self._route is not None:
                unroute(self._route)
                self._route = None

    def close(self) -> None:
        """Terminate if possible and free the instance (safe to call twice)."""
        if not self.instantiated:
            return
        try:
            self.terminate()  # refused unless initialized: fine
        except FMICallException:
            pass
        self.freeInstance()

    def __enter__(self) -> "Slave":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def initialize(self, parameters: Mapping[str, object] | None = None, *, start_time: float = 0.0,
                   stop_time: float | None = None, tolerance: float | None = None, setup: bool = True) -> None:
        """Set parameters, enter and exit initialization (FMI 2.0: after setupExperiment unless
        setup=False, the caller having made it)."""
        self._enter_initialization(parameters or {}, start_time, stop_time, tolerance, setup)
        self.exitInitializationMode()

    # -- values by name --

    def variable(self, name: str):
        try:
            return self.variables[name]
        except KeyError:
            raise KeyError(f"{self.instanceName} ({self.fmu.name}) has no variable {name!r}") from None

    def names(self, causality: str) -> list[str]:
        return [v.name for v in self.model_description.modelVariables if v.causality == causality]

    def _accessor(self, name: str) -> tuple[int, str, str, type]:
        """value reference, FMPy's get and set methods, Python type"""
        v = self.variable(name)
        try:
            getter, setter = self.access[v.type]
        except KeyError:
            raise TypeError(f"{name}: unsupported type {v.type}") from None
        return v.valueReference, getter, setter, PYTHON_TYPE[v.type]

    def set(self, name: str, value) -> None:
        """Set one variable by name, converting the value to its FMI type."""
        vr, _, setter, python_type = self._accessor(name)
        getattr(self, setter)([vr], [python_type(value)])

    def set_values(self, values: Mapping[str, object]) -> None:
        for name, value in values.items():
            self.set(name, value)

    def get(self, name: str):
        vr, getter, _, python_type = self._accessor(name)
        value = getattr(self, getter)([vr])[0]
        return bool(value) if python_type is bool else value

    def get_many(self, names: Iterable[str]) -> list[float]:
        """Float variables (FMI 2.0 Real, 3.0 Float64) by name, one get call."""
        return getattr(self, self.access[self.FLOAT][0])(self.value_references(names))

    def value_references(self, names: Iterable[str]) -> list[int]:
        return [self.variable(n).valueReference for n in names]

    # -- messages --

    def clear_messages(self) -> None:
        self.messages.clear()

    def error_messages(self) -> list[str]:
        return [m.text for m in self.messages if m.status >= ERROR_STATUS]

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


def _default_interface(md, fmu) -> str:
    if md.coSimulation is not None:
        return CO_SIMULATION
    if md.modelExchange is not None:
        return MODEL_EXCHANGE
    raise ValueError(f"{fmu}: neither Co-Simulation nor Model Exchange")


class _FMI2(Slave):
    """What FMI 2.0 does its own way: callbacks with this module's logger, setupExperiment."""

    fmi_version = 2
    access = ACCESS
    FLOAT = "Real"

    def instantiate(self, visible=False, callbacks=None, loggingOn=None):
        """fmi2Instantiate with this module's logger (callbacks=None) routed to self.messages."""
        if callbacks is None:
            self._route, callbacks = route(self.messages)
        super().instantiate(visible=visible, callbacks=callbacks,
                            loggingOn=self.logging_on if loggingOn is None else loggingOn)
        self.instantiated = True

    def _enter_initialization(self, parameters, start_time, stop_time, tolerance, setup) -> None:
        if setup:
            self.setupExperiment(tolerance=tolerance, startTime=start_time, stopTime=stop_time)
        self.set_values(parameters)
        self.enterInitializationMode()


class _FMI3(Slave):
    """What FMI 3.0 does its own way: a logMessage callback per instance, the experiment in
    fmi3EnterInitializationMode."""

    fmi_version = 3
    access = ACCESS3
    FLOAT = "Float64"

    def instantiate(self, visible=False, loggingOn=None):
        """fmi3Instantiate* with a logger that appends to self.messages."""
        super().instantiate(visible=visible, loggingOn=self.logging_on if loggingOn is None else loggingOn,
                            logMessage=fmi3_logger(self.messages))
        self.instantiated = True

    def _enter_initialization(self, parameters, start_time, stop_time, tolerance, setup) -> None:
        self.set_values(parameters)
        self.enterInitializationMode(tolerance=tolerance, startTime=start_time, stopTime=stop_time)


class _HeldInputs:
    """FMPy's CVODE wrapper re-applies an input table at its root checks; a slave's inputs are
    what the master set before the step, held over it."""

    def apply(self, *args, **kwargs) -> None:
        pass


class ModelExchangeSlave(Slave):
    """A Model Exchange FMU behind the Co-Simulation calls: doStep(t, h) integrates it from t to
    t + h with FMPy's CVODE (BDF, dense Newton; relative tolerance initialize()'s tolerance,
    default MODEL_EXCHANGE_TOLERANCE, absolute tolerance that times the states' nominals).

    Every communication point is an input event: doStep enters Event Mode, updates the
    discrete states and restarts CVODE there, so inputs set between steps act from t on, held
    over the step (as a Co-Simulation FMU holds them). Inside the step CVODE stops at the FMU's
    state events (event indicators), time events and completed-integrator-step events, which
    are handled the same way. Since CVODE restarts at each communication point, an FMU state
    restored there (setFMUstate) continues as a Co-Simulation FMU's would. The version's class
    supplies _new_discrete_states and _get_derivatives."""

    interface = MODEL_EXCHANGE

    def initialize(self, parameters: Mapping[str, object] | None = None, *, start_time: float = 0.0,
                   stop_time: float | None = None, tolerance: float | None = None, setup: bool = True) -> None:
        """As Slave.initialize; the instance stays in Event Mode until the first doStep."""
        super().initialize(parameters, start_time=start_time, stop_time=stop_time, tolerance=tolerance, setup=setup)
        self._tolerance = MODEL_EXCHANGE_TOLERANCE if tolerance is None else tolerance
        self._solver = None  # made at the first doStep
        self._in_event_mode = True  # where exitInitializationMode leaves Model Exchange
        self._next_event_time = math.inf

    def _update_discrete_states(self) -> float:
        """The event iteration; returns the next time event (inf if none)."""
        needed, terminate = True, False
        while needed and not terminate:
            needed, terminate, _, _, time_defined, next_time = self._new_discrete_states()
        if terminate:
            raise RuntimeError(f"{self.instanceName}: the model requested termination in Event Mode")
        return next_time if time_defined else math.inf

    def _handle_event(self, time: float) -> None:
        """Event Mode at `time`, the event iteration, back to Continuous-Time Mode, CVODE restarted."""
        if not self._in_event_mode:
            self.enterEventMode()
        self._next_event_time = self._update_discrete_states()
        self.enterContinuousTimeMode()
        self._in_event_mode = False
        if self._solver is None:
            self._solver = self._make_solver(time)
        else:
            self._solver.reset(time)

    def _make_solver(self, start_time: float):
        from fmpy.sundials import CVodeSolver

        md = self.model_description
        return CVodeSolver(nx=md.numberOfContinuousStates, nz=md.numberOfEventIndicators,
                           get_x=self.getContinuousStates, set_x=self.setContinuousStates,
                           get_dx=self._get_derivatives, get_z=self.getEventIndicators,
                           get_nominals=self.getNominalsOfContinuousStates, set_time=self.setTime,
                           input=_HeldInputs(), startTime=start_time, relativeTolerance=self._tolerance)

    def doStep(self, currentCommunicationPoint: float, communicationStepSize: float,
               noSetFMUStatePriorToCurrentPoint: bool = True) -> None:
        """Integrate from the communication point over the step (see the class); the last
        argument is there for the Co-Simulation signature."""
        t_end = currentCommunicationPoint + communicationStepSize
        self._handle_event(currentCommunicationPoint)
        time = currentCommunicationPoint
        needs_completed_step = self.model_description.modelExchange.needsCompletedIntegratorStep
        while time < t_end and not math.isclose(time, t_end, rel_tol=1e-15, abs_tol=1e-15):
            target = min(t_end, self._next_event_time)
            state_event, _, time = self._solver.step(time, target)
            self.setTime(time)
            step_event = False
            if needs_completed_step:
                step_event, terminate = self.completedIntegratorStep()
                if terminate:
                    raise RuntimeError(f"{self.instanceName}: the model requested termination at t = {time}")
            if state_event or step_event or time >= self._next_event_time:
                self._handle_event(time)


# FMPy picks the C API's prefix (fmi2, fmi3) from the class name: these names start with FMU2 / FMU3.


class FMU2CoSimulationSlave(_FMI2, FMU2Slave):
    interface = CO_SIMULATION


class FMU3CoSimulationSlave(_FMI3, FMU3Slave):
    interface = CO_SIMULATION


class FMU2ModelExchangeSlave(ModelExchangeSlave, _FMI2, FMU2Model):
    _new_discrete_states = FMU2Model.newDiscreteStates
    _get_derivatives = FMU2Model.getDerivatives


class FMU3ModelExchangeSlave(ModelExchangeSlave, _FMI3, FMU3Model):
    _new_discrete_states = FMU3Model.updateDiscreteStates
    _get_derivatives = FMU3Model.getContinuousStateDerivatives


_SLAVE_CLASSES = {
    (2, CO_SIMULATION): FMU2CoSimulationSlave,
    (3, CO_SIMULATION): FMU3CoSimulationSlave,
    (2, MODEL_EXCHANGE): FMU2ModelExchangeSlave,
    (3, MODEL_EXCHANGE): FMU3ModelExchangeSlave,
}
