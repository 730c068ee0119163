"""Benchmark (reported, never asserted): a full Jacobian of the paper robot and of the Servicer
(every derivative and output w.r.t. every state and input) through the FMU's C ABI at a new
state each time, one fmi2GetDirectionalDerivative call per column from ctypes, against Pinocchio's
`computeABADerivatives` on the same URDF (rotor inertia 0 in the FMU, as Pinocchio has no
rotors) in the same run, both timed from Python (so both include a call's Python overhead).

    python -m spacerobot_fmu.linearize_bench [--fmus DIR] [--repeat N]

Needs Pinocchio (the test environment's requirements.txt); imports fmu, fmu_file, linearize.
"""

from __future__ import annotations

import argparse
import ctypes
import timeit
from pathlib import Path

import numpy as np

from .fmu import MODEL_EXCHANGE, Slave
from .fmu_file import variables
from .linearize import continuous_states, set_continuous_states
from .paths import default_fmu_dir, repository_root

#: (FMU file, its URDF in robots/)
ROBOTS = (("SpaceRobot.fmu", "paper.urdf"), ("Servicer.fmu", "example3d.urdf"))


def fmu_jacobian_time(fmu: Path, repeat: int) -> tuple[float, int, int]:
    """Seconds per full Jacobian through fmi2GetDirectionalDerivative (one call per known),
    the number of knowns and of unknowns."""
    no_rotors = {n: 0.0 for n in variables(fmu) if ".motor.J[" in n}
    with Slave(fmu, "bench", interface=MODEL_EXCHANGE) as slave:
        slave.initialize(no_rotors | {"drive": 2})
        slave._update_discrete_states()
        slave.enterContinuousTimeMode()
        md = slave.model_description
        states = [u.variable.derivative.name for u in md.derivatives]
        inputs = [v.name for v in md.modelVariables if v.causality == "input" and v.type == "Real"]
        outputs = [v.name for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
        unknowns = slave.value_references([u.variable.name for u in md.derivatives] + outputs)
        knowns = slave.value_references(states + inputs)
        assert len(continuous_states(slave)) == len(states)
        function = slave.raw("fmi2GetDirectionalDerivative")
        unknown_array = (ctypes.c_uint32 * len(unknowns))(*unknowns)
        known_arrays = [(ctypes.c_uint32 * 1)(k) for k in knowns]
        seed = (ctypes.c_double * 1)(1.0)
        out = (ctypes.c_double * len(unknowns))()
        component = slave.component

        x0 = continuous_states(slave)
        points = [x0 + 1e-9 * k * np.eye(len(x0))[-1] for k in range(2)]
        count = iter(range(1 << 62))

        def jacobian():
            # a new point every time (the FMU keeps the Jacobian of the last one)
            set_continuous_states(slave, points[next(count) % 2])
            for known in known_arrays:
                function(component, unknown_array, len(unknowns), known, 1, seed, out)

        status = function(component, unknown_array, len(unknowns), known_arrays[0], 1, seed, out)
        slave.check("fmi2GetDirectionalDerivative", status)
        seconds = min(timeit.repeat(jacobian, number=repeat, repeat=5)) / repeat
    return seconds, len(knowns), len(unknowns)


def pinocchio_time(urdf: Path, repeat: int) -> tuple[float, int]:
    """Seconds per pin.computeABADerivatives at a random state, and the model's nv."""
    import pinocchio as pin

    model = pin.buildModelFromUrdf(str(urdf), pin.JointModelFreeFlyer())
    model.gravity = pin.Motion.Zero()
    data = model.createData()
    rng = np.random.default_rng(1)
    q = pin.randomConfiguration(model, -np.ones(model.nq), np.ones(model.nq))
    v, tau = rng.normal(size=model.nv), rng.normal(size=model.nv)
    seconds = min(timeit.repeat(lambda: pin.computeABADerivatives(model, data, q, v, tau),
                                number=repeat, repeat=5)) / repeat
    return seconds, model.nv


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--fmus", default=str(default_fmu_dir()), help="directory of the FMI 2.0 FMUs")
    parser.add_argument("--repeat", type=int, default=200)
    args = parser.parse_args(argv)
    robots = (repository_root() or Path(".")) / "robots"
    for fmu_name, urdf in ROBOTS:
        fmu_seconds, n_known, n_unknown = fmu_jacobian_time(Path(args.fmus) / fmu_name, args.repeat)
        pin_seconds, nv = pinocchio_time(robots / urdf, args.repeat)
        print(f"{fmu_name}: full Jacobian {n_unknown} x {n_known} through the C ABI {fmu_seconds * 1e6:.1f} us "
              f"({fmu_seconds / n_known * 1e6:.2f} us per column); pin.computeABADerivatives (nv {nv}) "
              f"{pin_seconds * 1e6:.1f} us; ratio {fmu_seconds / pin_seconds:.2f}")


if __name__ == "__main__":
    main()
