"""The robots' <ModelStructure> dependencies (issue 20), through FMPy on Model Exchange
instances: for every derivative and output, a perturbation of a state or input it does not
list leaves it unchanged bit for bit, and every state or input it lists moves it at some
random point (by 1e-3, an input also by 1e2) of the robot with its parameters moved off their
defaults (voltage or servo drive: a listing covers both). FMI 3.0 lists `time` only where a
variable depends on it explicitly, which a robot's never do: a changed time changes none.
"""

from __future__ import annotations

import numpy as np
import pytest

from conftest import DIST
from test_linearize_robots import Evaluator
from spacerobot_fmu.fmu import MODEL_EXCHANGE, FMUError, Slave
from spacerobot_fmu.linearize import (
    continuous_states,
    provides_directional_derivatives,
    set_continuous_states,
    state_derivatives,
)

FMUS = [DIST / "SpaceRobot.fmu", DIST / "fmi3" / "SpaceRobot.fmu", DIST / "Servicer.fmu", DIST / "fmi3" / "Servicer.fmu"]
POINTS = 4  # random points per drive
# the exact dependencies come with the robots' exact derivatives (issue 20 items 1-2)
if all(p.is_file() for p in FMUS) and not all(map(provides_directional_derivatives, FMUS)):
    pytest.skip("the robot FMUs in dist/ declare no directional derivatives (issue 20 items 1-2 not in this build)",
                allow_module_level=True)


def unknowns_and_dependencies(md):
    """[(unknown name, set of the names it depends on or None for 'every known')] for the
    derivatives and the float outputs."""
    out = []
    for u in list(md.derivatives) + [u for u in md.outputs if u.variable.type in ("Real", "Float64")]:
        deps = None if u.dependencies is None else {v.name for v in u.dependencies}
        out.append((u.variable.name, deps))
    return out


def moved_parameters(fmu, rng, zeros_too):
    """Every float parameter of the robot's mass, geometry and motors off its default (5 %), a
    zero one (a CM on a joint axis, a frictionless motor) made small and positive if
    `zeros_too`: the dependencies hold for any parameter values an importer may set."""
    md = Slave(fmu, "read", interface=MODEL_EXCHANGE).model_description
    parameters = {v.name: float(v.start) for v in md.modelVariables
                  if v.causality == "parameter" and v.type in ("Real", "Float64") and not v.name.startswith("solver.")}
    moved, factors, scales = {}, {}, {}
    for name, start in parameters.items():
        group = name.rsplit(".", 1)[0]  # `boom.I[2]` of `boom.I[2].xx`
        scales[group] = max(scales.get(group, 0.0), abs(start))
    for name, start in parameters.items():
        group = name.rsplit(".", 1)[0]
        # one factor per tensor or vector: an inertia stays a rigid body's
        factor = factors.setdefault(group, 1 + 0.05 * rng.uniform(-1, 1))
        if start != 0.0:
            moved[name] = start * factor
        elif zeros_too:
            # small beside the other components (a product of inertia beside the moments)
            moved[name] = 0.005 * (1.5 + rng.uniform(-1, 1)) * (scales[group] or 1.0)
    return moved


class Probe(Evaluator):
    """The robot in Continuous-Time Mode with its parameters moved (or, if the robot refuses
    the zeros made positive, its non-zero ones only)."""

    def __init__(self, fmu, drive, rng):
        for zeros_too in (True, False):
            try:
                super().__init__(fmu, {**moved_parameters(fmu, rng, zeros_too), "drive": drive, "V_max": 1e6})
                break
            except FMUError:
                if not zeros_too:
                    raise
        self.get, self.set = self.slave.access[self.slave.FLOAT]

    def values(self, names):
        dx = dict(zip(self.derivatives, state_derivatives(self.slave)))
        others = [n for n in names if n not in dx]
        dx.update(zip(others, getattr(self.slave, self.get)(self.slave.value_references(others))))
        return np.array([dx[n] for n in names])

    def perturbed(self, names, known, delta, time):
        """The unknowns' values with `known` (a state, an input or 'time') moved by delta."""
        if known == "time":
            self.slave.setTime(time + delta)
            try:
                return self.values(names)
            finally:
                self.slave.setTime(time)
        if known in self.states:
            x0 = continuous_states(self.slave)
            x = x0.copy()
            x[self.states.index(known)] += delta
            set_continuous_states(self.slave, x)
            try:
                return self.values(names)
            finally:
                set_continuous_states(self.slave, x0)  # bit for bit: (x + d) - d need not be x
        vr = self.slave.value_references([known])
        u0 = getattr(self.slave, self.get)(vr)[0]
        getattr(self.slave, self.set)(vr, [u0 + delta])
        try:
            return self.values(names)
        finally:
            getattr(self.slave, self.set)(vr, [u0])

    def randomize(self, rng):
        x = continuous_states(self.slave)
        for k, name in enumerate(self.states):
            if not name.startswith("base.attitude."):
                x[k] += rng.uniform(-0.5, 0.5)
        quaternion = rng.normal(size=4)
        for c, value in zip("wxyz", quaternion / np.linalg.norm(quaternion)):
            x[self.states.index(f"base.attitude.{c}")] = value
        set_continuous_states(self.slave, x)
        vrs = self.slave.value_references(self.inputs)
        getattr(self.slave, self.set)(vrs, list(rng.uniform(-1, 1, size=len(vrs))))


@pytest.mark.parametrize("fmu", FMUS, ids=[f"{p.parent.name}/{p.stem}" for p in FMUS])
def test_model_structure_dependencies_are_exact(fmu):
    if not fmu.is_file():
        pytest.fail(f"{fmu} is missing: run `make fmus` first")
    moved: dict[str, set] = {}
    listing = None
    for drive in (1, 2):
        rng = np.random.default_rng(drive)
        probe = Probe(fmu, drive, rng)
        try:
            listing = unknowns_and_dependencies(probe.slave.model_description)
            names = [n for n, _ in listing]
            knowns = probe.states + probe.inputs + (["time"] if probe.slave.fmi_version == 3 else [])
            for _ in range(POINTS):
                probe.randomize(rng)
                base = probe.values(names)
                for known in knowns:
                    # an input also moves a lot: the references' snap enters the servo's voltage
                    # through the feedforward's rate with a weight of order (1 ms)⁴ / 24
                    deltas = (1e-3, 1e2) if known in probe.inputs else (1e-3,)
                    changed = np.any([probe.perturbed(names, known, d, 0.0) != base for d in deltas], axis=0)
                    for (name, deps), c in zip(listing, changed):
                        if c:
                            moved.setdefault(name, set()).add(known)
                            assert deps is None or known in deps, \
                                f"{fmu.name}: {name} moves with {known}, which its dependencies do not list"
        finally:
            probe.close()
    for name, deps in listing:
        assert deps is not None, f"{fmu.name}: {name} lists no dependencies (read: every known)"
        never = deps - moved.get(name, set())
        assert not never, f"{fmu.name}: {name} lists {sorted(never)}, which moved it at no random point"
