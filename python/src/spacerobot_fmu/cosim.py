"""A small generic FMI 2.0 co-simulation master on fmpy.

Loads any set of Co-Simulation FMUs, connects outputs to inputs by name (an output of one
instance feeds every other instance's input of the same name) plus explicit extra connections,
steps all instances with a fixed or varying communication step (Jacobi: every instance sees the
others' outputs from the previous communication point, the same semantics as libcosim's
fixed-step algorithm), records chosen variables (CSV and numpy structured arrays) and saves and
restores the state of the whole system.

Nothing here knows about the models it runs.

    from spacerobot_fmu import CoSimulation
    with CoSimulation({"a": "A.fmu", "b": "B.fmu"},
                      parameters={"a": {"k": 2.0}},
                      connections=[("a.x", "b.F")],
                      record=["a.x", "b.x"]) as sim:
        sim.run(stop_time=10.0, step_size=1e-3)
        results = sim.results()          # numpy structured array: time, a.x, b.x
        sim.write_csv("out.csv")

A variable is addressed as "<instance>.<variable name>" (the instance name must not contain a
dot; the variable name may) or as a tuple (instance, variable name).

Step semantics (identical to libcosim's fixed-step algorithm, so both give bit-identical results):
at each communication point every instance's outputs are read, then every connected input is
set, then every instance steps. Fixed-step runs keep time in integer nanoseconds as libcosim does
(t = ns / 1e9). Per step and instance there is one get and one set call per FMI type in use
(value references and index arrays are precomputed), so the master costs about 25 us per step
for two FMUs. save_state()/restore_state() snapshot every FMU (fmi2GetFMUstate) with the
master's time, step grid and recorder length; a restored run replays bit-identically.
"""

from __future__ import annotations

import csv
import ctypes
import math
import time as _time
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Iterable, Mapping, Sequence

import numpy as np
from .fmu import FMU2CoSimulationSlave, Slave
from .fmu_log import claim_logger

_VALUE_TYPES = {
    # exchange type -> (numpy dtype of the exchange buffer, ctypes element, getter, setter)
    "Real": (np.float64, ctypes.c_double, "fmi2GetReal", "fmi2SetReal"),
    "Integer": (np.int32, ctypes.c_int32, "fmi2GetInteger", "fmi2SetInteger"),
    "Boolean": (np.int32, ctypes.c_int32, "fmi2GetBoolean", "fmi2SetBoolean"),
}
# FMI 2.0 type of a variable -> the type it is exchanged as every step (Enumerations travel with
# Integers; Strings are not exchanged)
_EXCHANGE_TYPE = {"Real": "Real", "Integer": "Integer", "Enumeration": "Integer", "Boolean": "Boolean"}

VariableRef = str | tuple[str, str]


def split_ref(ref: VariableRef) -> tuple[str, str]:
    """'inst.var.name[1]' or ('inst', 'var.name[1]') -> ('inst', 'var.name[1]')."""
    if isinstance(ref, tuple):
        return ref
    instance, sep, name = ref.partition(".")
    if not sep or not name:
        raise ValueError(f"{ref!r}: expected '<instance>.<variable>'")
    return instance, name


class _Exchange:
    """One FMI value type's exchange buffer of one instance: the value references read (or
    written) every step, in one array, so a step costs one get (set) call per type. The calls
    go to the bare ctypes functions (the status checked here), skipping FMPy's wrapper."""

    def __init__(self, slave: Slave, vrs: Sequence[int], type_name: str):
        dtype, ctype, getter, setter = _VALUE_TYPES[type_name]
        self.slave = slave
        self.getter, self.setter = getter, setter
        self.vrs = (ctypes.c_uint32 * len(vrs))(*vrs)
        self.n = len(vrs)
        self.values = np.zeros(len(vrs), dtype=dtype)
        self.pointer = self.values.ctypes.data_as(ctypes.POINTER(ctype))
        self._get, self._set = slave.raw(getter), slave.raw(setter)

    def get(self) -> None:
        if self.n:
            status = self._get(self.slave.component, self.vrs, self.n, self.pointer)
            if status > 1:
                self.slave.check(self.getter, status)

    def set(self) -> None:
        if self.n:
            status = self._set(self.slave.component, self.vrs, self.n, self.pointer)
            if status > 1:
                self.slave.check(self.setter, status)


@dataclass(frozen=True)
class Connection:
    source: tuple[str, str]
    target: tuple[str, str]

    def __str__(self) -> str:
        return f"{self.source[0]}.{self.source[1]} -> {self.target[0]}.{self.target[1]}"


@dataclass
class SystemState:
    """A snapshot of the whole system: every instance's FMU state, the master's time and step
    counter, and the recorder's length. Free it with CoSimulation.free_state (or let the
    CoSimulation free all remaining snapshots when it closes)."""

    fmu_states: dict
    time: float
    steps: int
    recorded_rows: int
    segment: tuple


def resolve_connections(model_descriptions: Mapping, explicit=(), by_name: bool = True) -> list[Connection]:
    """The system's connections from the instances' model descriptions (instance name -> fmpy
    ModelDescription): by name, an output feeds every other instance's input of the same name;
    explicit (source, target) pairs are added and replace a by-name connection to the same
    input. An input produced by several other instances must be connected explicitly."""
    variables = {inst: {v.name: v for v in md.modelVariables} for inst, md in model_descriptions.items()}

    def checked(ref: VariableRef, causality: str) -> tuple[str, str]:
        inst, name = split_ref(ref)
        if inst not in variables:
            raise KeyError(f"no instance {inst!r}; have {sorted(variables)}")
        v = variables[inst].get(name)
        if v is None:
            raise KeyError(f"{inst} has no variable {name!r}")
        if v.causality != causality:
            raise ValueError(f"{inst}.{name} has causality {v.causality}, need {causality}")
        if v.type not in _EXCHANGE_TYPE:
            raise TypeError(f"{inst}.{name}: type {v.type} cannot be exchanged each step")
        return inst, name

    explicit_links: dict[tuple[str, str], Connection] = {}
    for source, target in explicit:
        src = checked(source, "output")
        dst = checked(target, "input")
        if dst in explicit_links:
            raise ValueError(f"input {dst[0]}.{dst[1]} connected twice")
        explicit_links[dst] = Connection(src, dst)
    by_target: dict[tuple[str, str], Connection] = {}
    if by_name:
        producers: dict[str, list[str]] = {}
        for inst, vs in variables.items():
            for v in vs.values():
                if v.causality == "output":
                    producers.setdefault(v.name, []).append(inst)
        for inst, vs in variables.items():
            for v in vs.values():
                if v.causality != "input" or (inst, v.name) in explicit_links:
                    continue
                sources = [s for s in producers.get(v.name, []) if s != inst]
                if len(sources) > 1:
                    raise ValueError(
                        f"input {inst}.{v.name} is produced by several instances {sources}: connect it explicitly"
                    )
                if sources:
                    by_target[(inst, v.name)] = Connection((sources[0], v.name), (inst, v.name))
    by_target.update(explicit_links)
    for c in by_target.values():
        ts = _EXCHANGE_TYPE[variables[c.source[0]][c.source[1]].type]
        td = _EXCHANGE_TYPE[variables[c.target[0]][c.target[1]].type]
        if ts != td:
            raise TypeError(f"{c}: type {ts} does not match {td}")
    return sorted(by_target.values(), key=lambda c: (c.target, c.source))


def fixed_grid(start: float, step: float) -> Callable[[int], float]:
    """k -> the k-th communication point start + k step. When start and step are whole
    nanoseconds the points are computed as libcosim does (integer nanoseconds, t = ns / 1e9, the
    step handed to the FMU being the difference of consecutive points), so both masters give
    the FMUs bit-identical communication points; otherwise start + k step."""
    start_ns, step_ns = start * 1e9, step * 1e9
    if step_ns >= 1 and abs(step_ns - round(step_ns)) < 1e-6 and abs(start_ns - round(start_ns)) < 1e-6:
        s, d = round(start_ns), round(step_ns)
        return lambda k: (s + k * d) / 1e9
    return lambda k: start + k * step


class CoSimulation:
    """A fixed- or variable-step Jacobi co-simulation of a set of FMU instances.

    fmus: instance name -> FMU path (the same FMU may appear under several names).
    parameters: instance name -> {variable name: value}; set after instantiation, before
        initialization (parameters and start values with initial="exact").
    connections: explicit (source, target) pairs, each a variable reference; an explicit
        connection to an input replaces a by-name one.
    connect_by_name: connect every output to every other instance's input of the same name.
    record: variable references to record at each communication point (default: every output
        of every instance).
    initialize: False leaves the instances instantiated; reset(parameters) initializes them.

    initialization_times: instance name -> wall time (s) of its FMI calls in the last
        initialization, fmi2EnterInitializationMode to fmi2ExitInitializationMode with the
        output reads and input writes between them (a planner FMU plans in there: at the first
        read of its outputs, or at exit).

    The instances are spacerobot_fmu.fmu.FMU2CoSimulationSlave objects (components[name]);
    reset() returns the whole system to a new initialization with other parameters without
    instantiating again, which is how a study reuses one system for many samples.
    """

    def __init__(
        self,
        fmus: Mapping[str, str | Path],
        *,
        parameters: Mapping[str, Mapping[str, object]] | None = None,
        connections: Iterable[tuple[VariableRef, VariableRef]] = (),
        connect_by_name: bool = True,
        record: Iterable[VariableRef] | None = None,
        start_time: float = 0.0,
        stop_time: float | None = None,
        tolerance: float | None = None,
        initialize: bool = True,
    ):
        self.components: dict[str, Slave] = {}
        self._states: list[SystemState] = []
        self._closed = False
        self._initialized: set[str] = set()  # left initialization mode: terminate before freeing
        self.initialization_times: dict[str, float] = {}
        try:
            for name, path in fmus.items():
                if "." in name:
                    raise ValueError(f"instance name {name!r} must not contain '.'")
                self.components[name] = FMU2CoSimulationSlave(path, name)  # the FMI 2.0 calls below
            self.connections = resolve_connections(
                {n: c.model_description for n, c in self.components.items()}, connections, connect_by_name
            )
            self.record_refs = self._resolve_record(record)
            self._build_exchange()
            self.start_time = float(start_time)
            self._stop_time, self._tolerance = stop_time, tolerance
            if initialize:
                self._initialize(parameters or {})
        except BaseException:
            self.close()
            raise

    # ---- set-up -------------------------------------------------------------------------------

    def component(self, name: str) -> Slave:
        try:
            return self.components[name]
        except KeyError:
            raise KeyError(f"no instance {name!r}; have {sorted(self.components)}") from None

    def _resolve_record(self, record) -> list[tuple[str, str]]:
        if record is None:
            return [(name, n) for name, c in self.components.items() for n in c.names("output")]
        refs = []
        for ref in record:
            inst, name = split_ref(ref)
            v = self.component(inst).variable(name)
            if v.type not in _EXCHANGE_TYPE:
                raise TypeError(f"{inst}.{name}: type {v.type} cannot be recorded")
            refs.append((inst, name))
        return refs

    def _build_exchange(self) -> None:
        """Precompute, per instance and type, the value references read and written every step
        and the index arrays that copy outputs into inputs and into the recorder row."""
        reads: dict[tuple[str, str], list[int]] = {}  # (instance, type) -> vrs
        writes: dict[tuple[str, str], list[int]] = {}

        def slot(table, inst: str, name: str) -> tuple[tuple[str, str], int]:
            v = self.component(inst).variable(name)
            key = (inst, _EXCHANGE_TYPE[v.type])
            vrs = table.setdefault(key, [])
            if v.valueReference not in vrs:
                vrs.append(v.valueReference)
            return key, vrs.index(v.valueReference)

        copies: dict[tuple, tuple[list[int], list[int]]] = {}
        for c in self.connections:
            src_key, src_i = slot(reads, *c.source)
            dst_key, dst_i = slot(writes, *c.target)
            s, d = copies.setdefault((src_key, dst_key), ([], []))
            s.append(src_i)
            d.append(dst_i)
        record_slots = [slot(reads, inst, name) for inst, name in self.record_refs]

        self._reads = {k: _Exchange(self.components[k[0]], v, k[1]) for k, v in reads.items()}
        self._writes = {k: _Exchange(self.components[k[0]], v, k[1]) for k, v in writes.items()}
        self._copies = [
            (self._reads[sk].values, np.array(s, dtype=np.intp), self._writes[dk].values, np.array(d, dtype=np.intp))
            for (sk, dk), (s, d) in copies.items()
        ]
        # recorder row = concatenation of the read buffers, gathered by one index array
        offsets, total = {}, 0
        for k, ex in self._reads.items():
            offsets[k] = total
            total += ex.n
        self._row_scratch = np.zeros(total)
        self._row_parts = [(offsets[k], offsets[k] + ex.n, ex.values) for k, ex in self._reads.items()]
        self._record_index = np.array([offsets[k] + i for k, i in record_slots], dtype=np.intp)
        self._read_list = list(self._reads.values())
        self._write_list = list(self._writes.values())
        self._slaves = list(self.components.values())
        self._do_steps = [(s, s.raw("fmi2DoStep"), s.component) for s in self._slaves]
        self._rows = np.empty((1024, 1 + len(self.record_refs)))
        self._n_rows = 0

    def _initialize(self, parameters) -> None:
        for name in parameters:
            self.component(name)
        for name, comp in self.components.items():
            comp.setupExperiment(tolerance=self._tolerance, startTime=self.start_time, stopTime=self._stop_time)
            comp.set_values(parameters.get(name, {}))
        clock = _time.perf_counter
        spent = dict.fromkeys(self.components, 0.0)  # wall time of each instance's FMI calls
        for name, comp in self.components.items():
            t0 = clock()
            comp.enterInitializationMode()
            spent[name] += clock() - t0
        # propagate outputs to inputs; one pass per instance settles any acyclic chain
        for _ in range(len(self.components)):
            self._timed_exchange(spent)
        for name, comp in self.components.items():
            t0 = clock()
            comp.exitInitializationMode()
            spent[name] += clock() - t0
            self._initialized.add(name)
        self.initialization_times = spent
        self.time = self.start_time
        self.steps = 0
        self._n_rows = 0
        # a fixed-step run computes the k-th point of its grid instead of summing h:
        # (start, h, k) of the current fixed-step segment
        self._segment = (self.start_time, None, 0)

    def reset(self, parameters: Mapping[str, Mapping[str, object]] | None = None) -> None:
        """fmi2Reset every instance and initialize the system again with these parameters
        (instance -> {name: value}; values not given are the FMUs' defaults again). The
        recorder starts empty; saved states stay valid. If an instance refuses the new
        parameters the system is left reset but not initialized: reset() again to go on."""
        for name, comp in self.components.items():
            comp.clear_messages()
            comp.reset()
            self._initialized.discard(name)
        self._initialize(parameters or {})

    # ---- stepping -----------------------------------------------------------------------------

    def _exchange(self) -> None:
        """Read every instance's outputs, then write every connected input."""
        for ex in self._read_list:
            ex.get()
        for src, si, dst, di in self._copies:
            dst[di] = src[si]
        for ex in self._write_list:
            ex.set()

    def _timed_exchange(self, spent: dict) -> None:
        """_exchange, adding each instance's get and set time to spent[instance]."""
        clock = _time.perf_counter
        for (name, _), ex in self._reads.items():
            t0 = clock()
            ex.get()
            spent[name] += clock() - t0
        for src, si, dst, di in self._copies:
            dst[di] = src[si]
        for (name, _), ex in self._writes.items():
            t0 = clock()
            ex.set()
            spent[name] += clock() - t0

    def _record(self) -> None:
        if self._n_rows == len(self._rows):
            self._rows = np.concatenate([self._rows, np.empty_like(self._rows)])
        row = self._rows[self._n_rows]
        row[0] = self.time
        for a, b, values in self._row_parts:
            self._row_scratch[a:b] = values
        row[1:] = self._row_scratch[self._record_index]
        self._n_rows += 1

    def step(self, step_size: float) -> None:
        """One communication step of length step_size: outputs at the current time feed the
        inputs, then every instance steps (Jacobi). Records the communication point before the
        step; call record_final() (or use run) to record the last point."""
        self._step_to(self.time + step_size, step_size)
        self._segment = (self.time, None, 0)

    def _step_to(self, t_next: float, h: float) -> None:
        self._exchange()
        self._record()
        t = self.time
        for slave, do_step, component in self._do_steps:
            status = do_step(component, t, h, 1)
            if status > 1:
                slave.check("fmi2DoStep", status)
        self.time = t_next
        self.steps += 1

    def record_final(self) -> None:
        """Record the current point (outputs after the last step) if not yet recorded."""
        if self._n_rows and self._rows[self._n_rows - 1, 0] == self.time:
            return
        for ex in self._read_list:
            ex.get()
        self._record()

    def _discard_final(self) -> None:
        # the point recorded by record_final is recorded again (same values) by the next step
        if self._n_rows and self._rows[self._n_rows - 1, 0] == self.time:
            self._n_rows -= 1

    def run(
        self,
        stop_time: float,
        step_size: float | Callable[[float], float],
        progress: Callable[[float], None] | None = None,
        progress_every: float = 0.05,
    ) -> None:
        """Step until stop_time. step_size: a fixed step, or a function of the current time
        giving the next step (the last step is shortened to end exactly at stop_time).
        progress(fraction) is called every progress_every of the way."""
        claim_logger()  # the step loop's bare calls log through FMPy's proxy: make sure it is ours
        self._discard_final()
        span = stop_time - self.time
        next_report = progress_every
        if callable(step_size):
            while self.time < stop_time - 1e-12 * max(1.0, abs(stop_time)):
                h = min(float(step_size(self.time)), stop_time - self.time)
                if not h > 0:
                    raise ValueError(f"step size {h} at t = {self.time}")
                self._step_to(self.time + h, h)
                if progress and (self.time - (stop_time - span)) / span >= next_report:
                    progress(min(1.0, (self.time - (stop_time - span)) / span))
                    next_report += progress_every
            self._segment = (self.time, None, 0)
        else:
            h = float(step_size)
            if not h > 0:
                raise ValueError(f"step size {h}")
            n = math.floor(span / h + 1e-9)
            if abs(self.time + n * h - stop_time) > 1e-9 * max(1.0, abs(stop_time)):
                raise ValueError(f"{span} s is not a whole number of {h} s steps")
            seg_start, seg_h, seg_steps = self._segment
            if seg_h != h or self.time != fixed_grid(seg_start, h)(seg_steps):
                seg_start, seg_steps = self.time, 0
            point = fixed_grid(seg_start, h)
            every = max(1, int(n * progress_every)) if progress else 0
            for k in range(seg_steps + 1, seg_steps + n + 1):
                t_next = point(k)
                self._step_to(t_next, t_next - self.time)
                if every and (k - seg_steps) % every == 0:
                    progress((k - seg_steps) / n)
            self._segment = (seg_start, h, seg_steps + n)
        self.record_final()

    # ---- results ------------------------------------------------------------------------------

    @property
    def column_names(self) -> list[str]:
        return ["time"] + [f"{i}.{n}" for i, n in self.record_refs]

    def results(self) -> np.ndarray:
        """The recorded points as a numpy structured array (fields: time, '<inst>.<var>')."""
        dtype = np.dtype([(name, np.float64) for name in self.column_names])
        data = np.ascontiguousarray(self._rows[: self._n_rows])
        return data.view(dtype).reshape(-1).copy()

    def write_csv(self, path: str | Path) -> Path:
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        with path.open("w", newline="") as f:
            w = csv.writer(f)
            w.writerow(self.column_names)
            for row in self._rows[: self._n_rows]:
                w.writerow([repr(float(x)) for x in row])
        return path

    def write_animation(self, path: str | Path, *, robot: str | Path | None = None, urdf: str | Path | None = None,
                        instance: str | None = None, title: str | None = None) -> Path:
        """The 3D animation page of this run (spacerobot_fmu.animate.write_animation; the run must
        record `animation_record(robot FMU)`)."""
        from .animate import write_animation  # the animation needs this module, not the reverse

        return write_animation(self, path, robot=robot, urdf=urdf, instance=instance, title=title)

    def get(self, ref: VariableRef):
        """Current value of any variable (not for the step loop)."""
        inst, name = split_ref(ref)
        return self.component(inst).get(name)

    # ---- state --------------------------------------------------------------------------------

    def save_state(self) -> SystemState:
        for comp in self.components.values():
            if not comp.can_get_set_state:
                raise RuntimeError(f"{comp.instanceName}: FMU cannot get and set its state")
        state = SystemState(
            fmu_states={name: c.getFMUstate() for name, c in self.components.items()},
            time=self.time,
            steps=self.steps,
            recorded_rows=self._n_rows,
            segment=self._segment,
        )
        self._states.append(state)
        return state

    def restore_state(self, state: SystemState) -> None:
        """Return the whole system to a saved snapshot; the recorder forgets later points."""
        for name, fmu_state in state.fmu_states.items():
            self.components[name].setFMUstate(fmu_state)
        self.time = state.time
        self.steps = state.steps
        self._n_rows = state.recorded_rows
        self._segment = state.segment

    def free_state(self, state: SystemState) -> None:
        if state in self._states:
            for name, fmu_state in state.fmu_states.items():
                self.components[name].freeFMUstate(fmu_state)
            self._states.remove(state)

    # ---- tear-down ----------------------------------------------------------------------------

    def close(self) -> None:
        if self._closed:
            return
        self._closed = True
        for state in list(self._states):
            self.free_state(state)
        for name, comp in self.components.items():
            if comp.instantiated:
                try:
                    if name in self._initialized:
                        comp.terminate()
                finally:
                    comp.freeInstance()
        self._initialized.clear()

    def __enter__(self) -> "CoSimulation":
        return self

    def __exit__(self, *exc) -> None:
        self.close()
