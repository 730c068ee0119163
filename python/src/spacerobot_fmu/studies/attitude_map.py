"""Reachability of a 3D robot: a map over target base attitudes, a grid of roll x pitch (the ZYX
angles base.roll_final, base.pitch_final) at one yaw (base.theta_final, default the planner's).

Per grid point the planned system runs once (the planner plans at fmi2ExitInitializationMode of
the co-simulation, the robot follows in servo drive to the end of the motion): whether the
planner reached the target or refused (with its message: the target not reachable, T shorter
than T_min, a joint limit...), the planner's residual, Gauss-Newton iterations, sigma_min and
T_min (for a refusal the ones its message names), and for a planned point the peak motor
voltage over all joints and the angle between the robot's final base attitude and the target.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pyarrow as pa

from ..cosim import CoSimulation
from ..fmu import FMUError
from ..fmu_file import start_value, variables
from ..paper.servicer_scenario import rotation_angle, zyx_quaternion
from . import worker
from .study import Study, fmu_entries
from .system import DEFAULT_ROBOT, nominal_system
from .uncertainty import DEFAULT_STEP, QUATERNION, joints

KIND = "reachability"
DEFAULT_ROLLS_DEG = tuple(np.linspace(-20.0, 20.0, 5))
DEFAULT_PITCHES_DEG = tuple(np.linspace(-20.0, 20.0, 5))
DEG = math.pi / 180.0
CHUNK_SIZE = 2  # grid points per task: a point takes seconds (its plan)
CALCULATED = ("planner.residual", "planner.iterations", "planner.sigma_min", "T_min")
COLUMNS = ("residual", "iterations", "sigma_min", "T_min")

# what the general planner's refusals name (src/planner/general/mod.rs)
_RESIDUAL = re.compile(r"residual ([-+0-9.eE]+) rad after (\d+) iterations")
_SIGMA = re.compile(r"singular value of the attitude Jacobian ([-+0-9.eE]+)")
_T_MIN = re.compile(r"T_min = ([-+0-9.eE]+) s")


def make_study(
    fmu_dir: str | Path | None = None,
    *,
    robot: str = DEFAULT_ROBOT,
    rolls_deg=DEFAULT_ROLLS_DEG,
    pitches_deg=DEFAULT_PITCHES_DEG,
    yaw_deg: float | None = None,
    step: float = DEFAULT_STEP,
    planner_params: dict | None = None,
    chunk_size: int = CHUNK_SIZE,
) -> Study:
    system = nominal_system(fmu_dir, robot, planner_params)
    pv = variables(system.paths["planner"])
    yaw = float(system.planner.get("base.theta_final", start_value(pv["base.theta_final"]))) if yaw_deg is None \
        else yaw_deg * DEG
    rows = [{"sample": k, "base.roll_final": float(r) * DEG, "base.pitch_final": float(p) * DEG,
             "base.theta_final": yaw}
            for k, (r, p) in enumerate((r, p) for r in rolls_deg for p in pitches_deg)]
    fmus, blobs = fmu_entries(system.paths)
    default = [float(system.planner.get(f"base.{a}_final", start_value(pv[f"base.{a}_final"])))
               for a in ("roll", "pitch", "theta")]
    config = {"map": "attitude", "fmus": fmus, "planner": system.planner, "robot": system.robot,
              "stop_time": system.stop_time, "step": step, "joints": [list(j) for j in joints(variables(
                  system.paths["robot"]))], "default_target": default,
              "T": float(system.planner.get("T", start_value(pv["T"])))}
    return Study(KIND, config, rows, schema(), chunk_size, blobs)


def schema() -> pa.Schema:
    return pa.schema([
        pa.field("sample", pa.int64()),
        pa.field("base.roll_final", pa.float64()),
        pa.field("base.pitch_final", pa.float64()),
        pa.field("base.theta_final", pa.float64()),
        pa.field("reached", pa.bool_()),
        pa.field("residual", pa.float64()),
        pa.field("iterations", pa.float64()),
        pa.field("sigma_min", pa.float64()),
        pa.field("T_min", pa.float64()),
        pa.field("peak_voltage", pa.float64()),
        pa.field("final_attitude_miss", pa.float64()),
        pa.field("message", pa.string()),  # the planner's refusal
        pa.field("error", pa.string()),  # anything else that failed
    ])


def _record(joint_list) -> list[str]:
    return ([f"robot.base.quaternion.{c}" for c in QUATERNION]
            + [f"robot.{a}.voltage[{i}]" for a, i in joint_list])


def refusal_numbers(message: str) -> dict:
    """The residual, iterations, sigma_min and T_min a refusal names (NaN where it names none)."""
    out = dict.fromkeys(COLUMNS, math.nan)
    if m := _RESIDUAL.search(message):
        out["residual"], out["iterations"] = float(m.group(1)), float(m.group(2))
    if m := _SIGMA.search(message):
        out["sigma_min"] = float(m.group(1))
    if m := _T_MIN.search(message):
        out["T_min"] = float(m.group(1))
    return out


def _reset(key, paths: dict, config: dict, joint_list, parameters: dict) -> CoSimulation:
    """This worker's system, initialized with these parameters (FMUError if an FMU refuses
    them); an instance that cannot even reset is replaced once."""
    def make():
        return CoSimulation(paths, record=_record(joint_list), stop_time=config["stop_time"], initialize=False)

    sim = worker.cached(key, make)
    try:
        sim.reset(parameters)
    except FMUError as exc:
        if exc.function != "fmi2Reset":
            raise
        worker.drop(key)
        sim = worker.cached(key, make)
        sim.reset(parameters)
    return sim


def run_samples(config: dict, paths: dict, samples: list[dict]) -> list[dict]:
    key = (KIND, "attitude", tuple(sorted((i, e["sha256"]) for i, e in config["fmus"].items())), config["stop_time"])
    joint_list = [tuple(j) for j in config["joints"]]
    rows = []
    for sample in samples:
        row = dict(sample) | {"peak_voltage": math.nan, "final_attitude_miss": math.nan, "message": None,
                              "error": None}
        target = {n: sample[n] for n in ("base.roll_final", "base.pitch_final", "base.theta_final")}
        try:
            sim = _reset(key, paths, config, joint_list, {"planner": config["planner"] | target,
                                                          "robot": config["robot"]})
        except FMUError as exc:
            if exc.instance == "planner":
                row |= {"reached": False, "message": exc.message} | refusal_numbers(exc.message)
            else:
                row |= {"reached": False, "error": worker.error_text(exc)} | dict.fromkeys(COLUMNS, math.nan)
            rows.append(row)
            continue
        row |= {"reached": True} | {c: float(sim.get(("planner", n))) for c, n in zip(COLUMNS, CALCULATED)}
        try:
            sim.run(config["stop_time"], config["step"])
            r = sim.results()
            final = np.array([r[f"robot.base.quaternion.{c}"][-1] for c in QUATERNION])
            aim = zyx_quaternion(target["base.roll_final"], target["base.pitch_final"], target["base.theta_final"])
            row["final_attitude_miss"] = float(rotation_angle(final, aim))
            row["peak_voltage"] = max(float(np.abs(r[f"robot.{a}.voltage[{i}]"]).max()) for a, i in joint_list)
        except (FMUError, ValueError) as exc:
            row["error"] = worker.error_text(exc)
        rows.append(row)
    return rows


# ---- outputs ---------------------------------------------------------------------------------------


def refusal_kind(message) -> str:
    """A refusal's reason in two words, for the map's legend."""
    if not isinstance(message, str):
        return "reached"
    if "shorter than T_min" in message:
        return "T < T_min"
    if "not reachable" in message:
        return "not reachable"
    if "limits" in message:
        return "joint limits"
    return "refused"


def summary_text(study: Study, table: pa.Table) -> str:
    df = table.to_pandas()
    c = study.config
    lines = [
        f"Reachability map: {len(df)} target base attitudes (roll x pitch at yaw "
        f"{df['base.theta_final'].iloc[0] / DEG:.3f} deg), T = {c['T']:g} s, co-simulated at {c['step']:g} s: "
        f"reached {int(df['reached'].sum())}, refused {int((~df['reached'].astype(bool)).sum())}, "
        f"failed {int(df['error'].notna().sum())}",
        "",
        f"{'roll deg':>9s}{'pitch deg':>10s}  {'reached':<14s}{'residual':>10s}{'iter':>6s}{'T_min s':>9s}"
        f"{'peak V':>9s}{'miss rad':>10s}",
    ]
    for d in df.to_dict(orient="records"):
        lines.append(f"{d['base.roll_final'] / DEG:9.2f}{d['base.pitch_final'] / DEG:10.2f}  "
                     f"{refusal_kind(d['message']):<14s}{d['residual']:10.2e}{d['iterations']:6.0f}{d['T_min']:9.3f}"
                     f"{d['peak_voltage']:9.3f}{d['final_attitude_miss']:10.2e}")
    refused = df[df["message"].notna()]
    if len(refused):
        lines += ["", "the planner's messages:"]
        for d in refused.to_dict(orient="records"):
            lines.append(f"  ({d['base.roll_final'] / DEG:.2f}, {d['base.pitch_final'] / DEG:.2f}) deg: {d['message']}")
    return "\n".join(lines) + "\n"


def write_outputs(study: Study, table: pa.Table, out: Path, plots: bool = True) -> list[Path]:
    from . import report

    out = Path(out)
    df = table.to_pandas()
    files = report.write_table(df, summary_text(study, table), out)
    if plots and len(df):
        c = study.config
        df = df.assign(reason=[refusal_kind(m) for m in df["message"]])
        files.append(report.plot_attitude_map(df, c["default_target"], c["T"], float(c["robot"].get("V_max", math.inf)),
                                              out / "reachability_map.png"))
    return files
