"""The paper's scenario as an SSP for libcosim (dist/PaperScenario.ssp), and its check against the
FMPy master.

    python -m spacerobot_fmu.paper.scenario_ssp [--out FILE] [--fmus DIR] [--run]

--run also runs it with libcosim and prints the largest difference from CoSimulation's run (the
two masters' step semantics are the same: bit-identical). Imports the library's ssp and cosim
and this package's scenario.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from .. import cosim, ssp
from ..paths import default_fmu_dir
from . import scenario as ps


def paper_ssp(path: str | Path, fmu_dir: str | Path, robot_overrides: dict | None = None,
              base_target: float | None = None, stop_time: float | None = None) -> tuple[Path, dict]:
    """The paper's scenario (scenario.scenario_parameters) as an SSP; returns the path and the
    per-instance parameters written into it."""
    params, _, _ = ps.scenario_parameters(fmu_dir, robot_overrides, base_target)
    path = ssp.write_ssp(
        path,
        ps.fmu_paths(fmu_dir),
        parameters=params,
        step_size=ps.STEP,
        stop_time=ps.T_MOTION if stop_time is None else stop_time,
        name="PaperScenario",
    )
    return path, params


def main(argv=None) -> None:
    dist = default_fmu_dir()
    parser = argparse.ArgumentParser(description="Write the paper's scenario as dist/PaperScenario.ssp")
    parser.add_argument("--out", default=str(dist / "PaperScenario.ssp"))
    parser.add_argument("--fmus", default=str(dist))
    parser.add_argument("--run", action="store_true", help="also run it with libcosim and compare with fmpy")
    args = parser.parse_args(argv)
    out, params = paper_ssp(args.out, args.fmus)
    print(f"wrote {out}")
    if args.run:
        variables = {i: ps.variable_names(p) for i, p in ps.fmu_paths(args.fmus).items()}
        record = ps.record_list(variables)
        theirs = ssp.run_ssp_subprocess(out, ps.T_MOTION, record, ps.STEP)
        with cosim.CoSimulation(ps.fmu_paths(args.fmus), parameters=params, record=record) as sim:
            sim.run(ps.T_MOTION, ps.STEP)
            ours = sim.results()[1:]
        diff = np.abs(theirs.view(np.float64) - ours.view(np.float64)).max()
        print(f"libcosim vs fmpy master: max difference {diff:.3e} over {len(ours)} points")


if __name__ == "__main__":
    main()
