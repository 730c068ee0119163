"""python -m spacerobot_fmu.studies KIND [options]: see studies/__init__.py; the kinds and their
options are kinds.KINDS."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from ..paths import default_fmu_dir, default_out_dir
from . import engine
from .arguments import assignments
from .kinds import KINDS
from .system import DEFAULT_ROBOT, fmu_paths


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m spacerobot_fmu.studies", description=__doc__)
    sub = p.add_subparsers(dest="kind", required=True)
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument("--out", help="output directory (default dist/studies/<kind>)")
    common.add_argument("--fmus", default=str(default_fmu_dir()), help="directory holding the FMUs")
    common.add_argument("--robot", default=DEFAULT_ROBOT,
                        help=f"the robot FMU's model identifier, <ROBOT>.fmu in --fmus (default {DEFAULT_ROBOT}, the "
                             "paper's); its planner is the one its robot.toml names")
    common.add_argument("--workers", type=int, default=None,
                        help="LocalCluster worker processes (default: one per core); 0 = serially in this process")
    common.add_argument("--scheduler", default=None,
                        help=f"address of an existing Dask scheduler (default ${engine.SCHEDULER_ENV} if set; "
                             "'' for none)")
    common.add_argument("--chunk-size", type=int, default=None,
                        help="samples per task (default 16; 2 for a 3D reachability map, whose points take seconds)")
    common.add_argument("--resume", action="store_true", help="continue the study in --out, skipping finished chunks")
    common.add_argument("--overwrite", action="store_true", help="discard a study already in --out")
    common.add_argument("--planner-param", action="append", metavar="NAME=VALUE",
                        help="a planner parameter (any the planner FMU declares, e.g. planning_model=1); repeat")
    common.add_argument("--no-progress", action="store_true")
    common.add_argument("--no-plots", action="store_true")

    for kind in KINDS.values():
        kind.add_arguments(sub.add_parser(kind.name, parents=[common], help=kind.help))
    return p


def main(argv=None) -> int:
    args = parser().parse_args(argv)
    paths = fmu_paths(args.fmus, args.robot)
    out = Path(args.out) if args.out else default_out_dir() / "studies" / args.kind
    planner_params = assignments(args.planner_param, paths["planner"], "--planner-param")
    kind = KINDS[args.kind]
    study = kind.make_study(args, paths, planner_params)
    try:
        info = engine.run_study(study, out, workers=args.workers, scheduler=args.scheduler, resume=args.resume,
                                overwrite=args.overwrite, progress=not args.no_progress)
    except engine.StudyError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    files = kind.write_outputs(study, info.table, out, not args.no_plots)
    print((out / "summary.txt").read_text(), end="")
    print(f"{len(study.samples)} samples on {info.engine}: {info.chunks_run} chunks run, {info.chunks_skipped} "
          f"already done, {info.wall_time:.1f} s; wrote {out / 'results.parquet'} and {len(files)} more files in {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
