"""The one registry of study kinds: for each, its command-line options, how a Study is made from
them, the worker function that runs a chunk of its samples and the outputs written from its
table. runner.run_chunk (on the workers) and __main__ (the command line) both look kinds up
here; a new kind is one entry in KINDS. Imports the kinds' modules (uncertainty, reachability
and attitude_map), arguments, study and system; imported by runner and __main__ only.
"""

from __future__ import annotations

import argparse
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import pyarrow as pa

from ..fmu_file import variables
from . import attitude_map, reachability, uncertainty
from .arguments import assignments, grid, linear_grid, shared_assignments
from .study import Study
from .system import is_attitude_planner

DEG = math.pi / 180.0
CHUNK_SIZE = 16  # samples per task unless --chunk-size


@dataclass(frozen=True)
class StudyKind:
    """One kind of study. make_study(args, paths, planner_params) builds the Study from the parsed
    options (paths: instance -> FMU file; planner_params: the checked --planner-param values);
    write_outputs(study, table, out, plots) writes summary.txt and the rest, returning the files."""

    name: str
    help: str
    add_arguments: Callable[[argparse.ArgumentParser], None]
    make_study: Callable[[argparse.Namespace, dict[str, Path], dict], Study]
    run_samples: Callable[[dict, dict[str, Path], list[dict]], list[dict]]
    write_outputs: Callable[[Study, pa.Table, Path, bool], list[Path]]


# ---- uncertainty -----------------------------------------------------------------------------------


def _uncertainty_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--samples", type=int, default=100)
    p.add_argument("--spread", type=float, default=0.05, help="relative standard deviation (default 0.05 = 5%%)")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--step", type=float, default=uncertainty.DEFAULT_STEP,
                   help=f"communication step [s] (default {uncertainty.DEFAULT_STEP:g})")
    p.add_argument("--stop-time", type=float, default=None, help="default: the planner's T")
    p.add_argument("--robot-param", action="append", metavar="NAME=VALUE",
                   help="a robot parameter for every sample (not the planner's); repeat")
    p.add_argument("--param", action="append", metavar="NAME=VALUE",
                   help="a robot description value for every FMU that declares it (nominal robot); repeat")


def _uncertainty_study(args: argparse.Namespace, paths: dict[str, Path], planner_params: dict) -> Study:
    return uncertainty.make_study(
        args.fmus, robot=args.robot, samples=args.samples, spread=args.spread, seed=args.seed, step=args.step,
        stop_time=args.stop_time, planner_params=planner_params,
        robot_params=assignments(args.robot_param, paths["robot"], "--robot-param"),
        shared_params=shared_assignments(args.param, paths), chunk_size=args.chunk_size or CHUNK_SIZE)


def _uncertainty_outputs(study: Study, table: pa.Table, out: Path, plots: bool) -> list[Path]:
    return uncertainty.write_outputs(study, table, out, uncertainty.nominal_row(study), plots=plots)


# ---- reachability ----------------------------------------------------------------------------------


def _reachability_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--masses", type=grid, default=None, help="planar: base masses [kg]: 1,2,4 or START:STOP:N")
    p.add_argument("--inertias", type=grid, default=None,
                   help="planar: base inertias [kg m^2]: 0.1,0.4 or START:STOP:N")
    p.add_argument("--link-mass-scales", type=grid, default=[1.0], help="planar: factors on every link mass")
    p.add_argument("--target-deg", type=float, default=5.0, help="planar: the target whose reachability is mapped")
    p.add_argument("--rolls-deg", type=linear_grid, default=None,
                   help="3D: target base roll angles [deg]: -20,0,20 or START:STOP:N (default -20:20:5)")
    p.add_argument("--pitches-deg", type=linear_grid, default=None,
                   help="3D: target base pitch angles [deg] (default -20:20:5)")
    p.add_argument("--yaw-deg", type=float, default=None, help="3D: the map's target yaw [deg] (default the planner's)")
    p.add_argument("--step", type=float, default=uncertainty.DEFAULT_STEP,
                   help="3D: communication step of each point's co-simulation [s]")


def _reachability_study(args: argparse.Namespace, paths: dict[str, Path], planner_params: dict) -> Study:
    if is_attitude_planner(variables(paths["planner"])):
        return attitude_map.make_study(
            args.fmus, robot=args.robot, rolls_deg=args.rolls_deg or attitude_map.DEFAULT_ROLLS_DEG,
            pitches_deg=args.pitches_deg or attitude_map.DEFAULT_PITCHES_DEG, yaw_deg=args.yaw_deg, step=args.step,
            planner_params=planner_params, chunk_size=args.chunk_size or attitude_map.CHUNK_SIZE)
    return reachability.make_study(
        args.fmus, masses=args.masses or reachability.DEFAULT_MASSES,
        inertias=args.inertias or reachability.DEFAULT_INERTIAS, link_mass_scales=args.link_mass_scales,
        target=args.target_deg * DEG, planner_params=planner_params, chunk_size=args.chunk_size or CHUNK_SIZE)


def _reachability_map(config: dict):
    """The module of a reachability study: a 3D robot's attitude map or the planar range."""
    return attitude_map if config.get("map") == "attitude" else reachability


def _reachability_samples(config: dict, paths: dict[str, Path], samples: list[dict]) -> list[dict]:
    return _reachability_map(config).run_samples(config, paths, samples)


def _reachability_outputs(study: Study, table: pa.Table, out: Path, plots: bool) -> list[Path]:
    return _reachability_map(study.config).write_outputs(study, table, out, plots=plots)


KINDS: dict[str, StudyKind] = {
    kind.name: kind
    for kind in (
        StudyKind(uncertainty.KIND, "Monte-Carlo over the robot's inertial parameters", _uncertainty_arguments,
                  _uncertainty_study, uncertainty.run_samples, _uncertainty_outputs),
        StudyKind(reachability.KIND, "reachable final base attitudes over a grid", _reachability_arguments,
                  _reachability_study, _reachability_samples, _reachability_outputs),
    )
}


def study_kind(name: str) -> StudyKind:
    try:
        return KINDS[name]
    except KeyError:
        raise ValueError(f"unknown study kind {name!r}; have {sorted(KINDS)}") from None
