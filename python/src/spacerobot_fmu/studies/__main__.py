"""python -m spacerobot_fmu.studies {uncertainty,reachability} [options]: see studies/__init__.py."""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np

from ..fmu import parse_value, variables
from ..paths import default_fmu_dir, default_out_dir, fmu_paths, require
from . import engine

DEG = math.pi / 180.0


def grid(text: str) -> list[float]:
    """'1,2,4' or 'START:STOP:N' (N values spaced geometrically from START to STOP)."""
    if ":" in text:
        start, stop, n = text.split(":")
        return [float(v) for v in np.round(np.geomspace(float(start), float(stop), int(n)), 6)]
    return [float(v) for v in text.split(",") if v.strip()]


def assignments(items: list[str], fmu: Path, what: str) -> dict:
    """NAME=VALUE pairs for parameters the FMU declares, each converted to its FMI type."""
    declared = variables(fmu)
    out = {}
    for item in items or []:
        name, sep, value = item.partition("=")
        if not sep:
            raise SystemExit(f"{what} {item!r}: expected NAME=VALUE")
        if name not in declared:
            raise SystemExit(f"{what} {name!r}: {fmu.name} declares no such variable")
        if declared[name].causality not in ("parameter", "input") and declared[name].initial != "exact":
            raise SystemExit(f"{what} {name!r}: not settable ({declared[name].causality})")
        out[name] = parse_value(declared[name], value)
    return out


def shared_assignments(items: list[str], paths: dict) -> dict:
    """--param NAME=VALUE: robot description values for every FMU that declares the name."""
    out = {}
    for item in items or []:
        name, sep, value = item.partition("=")
        holders = [p for p in paths.values() if name in variables(p)]
        if not sep or not holders:
            raise SystemExit(f"--param {item!r}: expected NAME=VALUE with a name some FMU declares")
        out[name] = parse_value(variables(holders[0])[name], value)
    return out


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m spacerobot_fmu.studies", description=__doc__)
    sub = p.add_subparsers(dest="kind", required=True)
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument("--out", help="output directory (default dist/studies/<kind>)")
    common.add_argument("--fmus", default=str(default_fmu_dir()), help="directory holding the FMUs")
    common.add_argument("--workers", type=int, default=None,
                        help="LocalCluster worker processes (default: one per core); 0 = serially in this process")
    common.add_argument("--scheduler", default=None,
                        help=f"address of an existing Dask scheduler (default ${engine.SCHEDULER_ENV} if set; "
                             "'' for none)")
    common.add_argument("--chunk-size", type=int, default=16, help="samples per task")
    common.add_argument("--resume", action="store_true", help="continue the study in --out, skipping finished chunks")
    common.add_argument("--overwrite", action="store_true", help="discard a study already in --out")
    common.add_argument("--planner-param", action="append", metavar="NAME=VALUE",
                        help="a planner parameter (any the planner FMU declares, e.g. planning_model=1); repeat")
    common.add_argument("--no-progress", action="store_true")
    common.add_argument("--no-plots", action="store_true")

    u = sub.add_parser("uncertainty", parents=[common], help="Monte-Carlo over the robot's inertial parameters")
    u.add_argument("--samples", type=int, default=100)
    u.add_argument("--spread", type=float, default=0.05, help="relative standard deviation (default 0.05 = 5%%)")
    u.add_argument("--seed", type=int, default=1)
    u.add_argument("--step", type=float, default=1e-3, help="communication step [s]")
    u.add_argument("--stop-time", type=float, default=None, help="default: the planner's T")
    u.add_argument("--robot-param", action="append", metavar="NAME=VALUE",
                   help="a robot parameter for every sample (not the planner's); repeat")
    u.add_argument("--param", action="append", metavar="NAME=VALUE",
                   help="a robot description value for every FMU that declares it (nominal robot); repeat")

    r = sub.add_parser("reachability", parents=[common], help="reachable final base attitudes over a grid")
    r.add_argument("--masses", type=grid, default=None, help="base masses [kg]: 1,2,4 or START:STOP:N")
    r.add_argument("--inertias", type=grid, default=None, help="base inertias [kg m^2]: 0.1,0.4 or START:STOP:N")
    r.add_argument("--link-mass-scales", type=grid, default=[1.0], help="factors on every link mass")
    r.add_argument("--target-deg", type=float, default=5.0, help="the target whose reachability is mapped")
    return p


def main(argv=None) -> int:
    args = parser().parse_args(argv)
    paths = fmu_paths(args.fmus)
    require(paths.values())
    out = Path(args.out) if args.out else default_out_dir() / "studies" / args.kind
    planner_params = assignments(args.planner_param, paths["planner"], "--planner-param")
    if args.kind == "uncertainty":
        from . import uncertainty as module

        study = module.make_study(
            args.fmus, samples=args.samples, spread=args.spread, seed=args.seed, step=args.step,
            stop_time=args.stop_time, planner_params=planner_params,
            robot_params=assignments(args.robot_param, paths["robot"], "--robot-param"),
            shared_params=shared_assignments(args.param, paths), chunk_size=args.chunk_size)
    else:
        from . import reachability as module
        from .reachability import DEFAULT_INERTIAS, DEFAULT_MASSES

        study = module.make_study(
            args.fmus, masses=args.masses or DEFAULT_MASSES, inertias=args.inertias or DEFAULT_INERTIAS,
            link_mass_scales=args.link_mass_scales, target=args.target_deg * DEG,
            planner_params=planner_params, chunk_size=args.chunk_size)
    try:
        info = engine.run_study(study, out, workers=args.workers, scheduler=args.scheduler, resume=args.resume,
                                overwrite=args.overwrite, progress=not args.no_progress)
    except engine.StudyError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    if args.kind == "uncertainty":
        files = module.write_outputs(study, info.table, out, module.nominal_row(study), plots=not args.no_plots)
    else:
        files = module.write_outputs(study, info.table, out, plots=not args.no_plots)
    print((out / "summary.txt").read_text(), end="")
    print(f"{len(study.samples)} samples on {info.engine}: {info.chunks_run} chunks run, {info.chunks_skipped} "
          f"already done, {info.wall_time:.1f} s; wrote {out / 'results.parquet'} and {len(files)} more files in {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
