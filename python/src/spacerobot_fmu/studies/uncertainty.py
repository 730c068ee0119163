"""Uncertainty study (Monte-Carlo), for any robot: plan once with the nominal robot, run that plan
on N robots whose inertial parameters are drawn from a seeded distribution, and see where the
base ends.

Perturbed: every inertial parameter the robot FMU declares, found by name in its model
description. Masses (base.m, <arm>.m[i]), rotor inertias <arm>.motor.J[i] and a planar robot's
CM offsets <arm>.l[i] and joint-axis inertias <arm>.I[i] are their nominal times a lognormal
factor of mean 1 and the given relative standard deviation (positive whatever the spread;
exactly 1 at zero spread). A planar base's principal moments: base.I.xx = base.I.yy by one
factor, base.I.zz by another; a set breaking the triangle inequality (I.zz > I.xx + I.yy) is made
a flat plate (I.xx = I.yy = I.zz / 2), which the summary counts. A 3D robot's inertia tensors
(base.I.*, <arm>.I[i].*) have their principal second moments of mass scaled by three such
factors and their principal axes turned by a random rotation (rotation vector of standard
deviation `spread` rad per axis), and its CM offsets <arm>.cm[i].* are scaled in length and
turned the same way (inertia.py): every tensor stays physical. A planar link's other two
moments are fixed by the robot description: at large spreads the FMU may refuse a sample for
the triangle inequality, and that sample is recorded with the FMU's message.

The planner gets the nominal parameters only (the plan is the same for every sample: the
planner is deterministic, so re-initializing it after fmi2Reset re-makes the same plan bit for
bit); the robot gets the sample's. Per sample: the final base yaw error (robot base.theta minus
the plan's base.theta_plan at the end), for a 3D robot the final base attitude error (the
rotation from the plan's final attitude to the robot's: its angle and the inertial components of
its axis), the final joint errors (q - q_ref), the peak motor current and voltage over all joints
at the communication points, and whether the voltage reached V_max (saturation).
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pyarrow as pa

from scipy.spatial.transform import Rotation

from ..cosim import CoSimulation
from ..fmu import FMUError
from ..fmu_file import start_value, variables
from . import inertia, worker
from .study import Study, float_columns, fmu_entries
from .system import DEFAULT_ROBOT, nominal_system

KIND = "uncertainty"
DEFAULT_SPREAD = 0.05
# the default communication step: the largest whose results stay within 1e-8 rad of 1 ms for
# both robots (README, Studies)
DEFAULT_STEP = 1e-2
METRICS = ["base.theta_final", "base.theta_plan_final", "base.theta_error", "peak_current", "peak_voltage"]
# a 3D robot's: the rotation from the plan's final base attitude to the robot's
ATTITUDE_METRICS = ["base.attitude_error", "base.attitude_error_axis.x", "base.attitude_error_axis.y",
                    "base.attitude_error_axis.z"]
QUATERNION = ("w", "x", "y", "z")


def joints(robot_vars: dict) -> list[tuple[str, int]]:
    """(arm, joint) of every link the robot declares, in declaration order."""
    out = []
    for name in robot_vars:
        m = re.fullmatch(r"(\w+)\.m\[(\d+)\]", name)
        if m:
            out.append((m.group(1), int(m.group(2))))
    return out


def perturbed_parameters(robot_vars: dict) -> list[tuple[str, list[str], str]]:
    """(label, the robot parameters it perturbs, how) of every inertial parameter the robot
    declares; how: "scale" (one factor on every name: a planar base's in-plane principal moments
    share one), "tensor" (an inertia tensor's six components) or "offset" (a CM offset's three)."""
    tensor_base = all(n in robot_vars for n in inertia.tensor_names("base.I"))
    groups = [("base.m", ["base.m"], "scale")]
    if tensor_base:
        groups.append(("base.I", inertia.tensor_names("base.I"), "tensor"))
    else:
        groups += [("base.I.xx=yy", ["base.I.xx", "base.I.yy"], "scale"), ("base.I.zz", ["base.I.zz"], "scale")]
    for arm, i in joints(robot_vars):
        cm, tensor = f"{arm}.cm[{i}]", f"{arm}.I[{i}]"
        groups.append((f"{arm}.m[{i}]", [f"{arm}.m[{i}]"], "scale"))
        groups.append((cm, [f"{cm}.{c}" for c in inertia.VECTOR_COMPONENTS], "offset"))
        groups.append((f"{arm}.l[{i}]", [f"{arm}.l[{i}]"], "scale"))
        groups.append((tensor, inertia.tensor_names(tensor), "tensor"))
        groups.append((tensor, [tensor], "scale"))
        groups.append((f"{arm}.motor.J[{i}]", [f"{arm}.motor.J[{i}]"], "scale"))
    return [(g, names, how) for g, names, how in groups if all(n in robot_vars for n in names)]


def lognormal_factors(rng: np.random.Generator, n: int, k: int, spread: float) -> np.ndarray:
    """n x k factors of mean 1 and relative standard deviation `spread`."""
    if spread < 0:
        raise ValueError(f"relative spread {spread} < 0")
    s = math.sqrt(math.log1p(spread * spread))
    z = rng.standard_normal((n, k))
    return np.exp(s * z - 0.5 * s * s)


def record_list(joint_list, attitude: bool = False) -> list[str]:
    rec = ["robot.base.theta", "planner.base.theta_plan"]
    if attitude:
        rec += [f"robot.base.quaternion.{c}" for c in QUATERNION]
        rec += [f"planner.base.quaternion_plan.{c}" for c in QUATERNION]
    for arm, i in joint_list:
        rec += [f"robot.{arm}.q[{i}]", f"planner.{arm}.q_ref[{i}]", f"robot.{arm}.current[{i}]",
                f"robot.{arm}.voltage[{i}]"]
    return rec


def make_study(
    fmu_dir: str | Path | None = None,
    *,
    robot: str = DEFAULT_ROBOT,
    samples: int = 100,
    spread: float = DEFAULT_SPREAD,
    seed: int = 1,
    step: float = DEFAULT_STEP,
    stop_time: float | None = None,
    planner_params: dict | None = None,
    robot_params: dict | None = None,
    shared_params: dict | None = None,
    chunk_size: int = 16,
) -> Study:
    """The study of robot <robot>.fmu and its planner: the nominal system (system.py; for the
    paper's robot the demo's), planner_params / robot_params for one FMU, shared_params (robot
    description names) for every FMU that declares them."""
    system = nominal_system(fmu_dir, robot, planner_params, shared_params)
    paths = system.paths
    robot_vars = variables(paths["robot"])
    robot_params = dict(robot_params or {})
    for name in robot_params:
        if name not in robot_vars:
            raise KeyError(f"{paths['robot'].name} declares no parameter {name!r}")
    planner = system.planner
    robot_nominal = system.robot | robot_params
    stop = float(stop_time if stop_time is not None else system.stop_time)

    groups = perturbed_parameters(robot_vars)
    nominal = {n: float(robot_nominal.get(n, start_value(robot_vars[n]))) for _, names, _ in groups for n in names}
    rows = draw_samples(groups, nominal, samples, spread, np.random.default_rng(seed))

    fmus, blobs = fmu_entries(paths)
    jl = joints(robot_vars)
    config = {
        "fmus": fmus,
        "planner": planner,
        "robot": robot_nominal,
        "perturbed": [n for _, names, _ in groups for n in names],
        "groups": [[label, names, how] for label, names, how in groups],
        "nominal": nominal,
        "spread": spread,
        "seed": seed,
        "step": step,
        "stop_time": stop,
        "joints": [list(j) for j in jl],
        "attitude": system.attitude,
        "V_max": float(robot_nominal.get("V_max", start_value(robot_vars["V_max"]))) if "V_max" in robot_vars
        else math.inf,
    }
    return Study(KIND, config, rows, schema(config), chunk_size, blobs)


def draw_samples(groups, nominal: dict, samples: int, spread: float, rng: np.random.Generator) -> list[dict]:
    """The samples' parameters: the scale factors first (one draw for all of them, so a planar
    robot's samples do not depend on the 3D draws), then the tensors' and offsets' factors and
    rotations."""
    scaled = [g for g in groups if g[2] == "scale"]
    shaped = [g for g in groups if g[2] != "scale"]
    factors = lognormal_factors(rng, samples, len(scaled), spread)
    shape_factors = lognormal_factors(rng, samples, 3 * len(shaped), spread).reshape(samples, len(shaped), 3)
    turns = spread * rng.standard_normal((samples, len(shaped), 3))
    rows = []
    for k in range(samples):
        row = {"sample": k}
        for (_, names, _), f in zip(scaled, factors[k]):
            for n in names:
                row[n] = nominal[n] * float(f)
        for (_, names, how), f, turn in zip(shaped, shape_factors[k], turns[k]):
            base = [nominal[n] for n in names]
            if how == "tensor":
                values = inertia.components(inertia.perturbed_inertia(inertia.tensor(base), f, turn))
            else:
                values = inertia.perturbed_offset(base, f[0], turn).tolist()
            row.update(zip(names, values))
        if {"base.I.xx", "base.I.yy", "base.I.zz"} <= row.keys() and "base.I.xy" not in row \
                and row["base.I.zz"] > row["base.I.xx"] + row["base.I.yy"]:
            row["base.I.xx"] = row["base.I.yy"] = row["base.I.zz"] / 2.0
            row["flat_base"] = True
        row.setdefault("flat_base", False)
        rows.append(row)
    return rows


def metric_names(config: dict) -> list[str]:
    return METRICS + (ATTITUDE_METRICS if config.get("attitude") else []) + joint_error_names(config)


def joint_error_names(config: dict) -> list[str]:
    return [f"{arm}.q_error[{i}]" for arm, i in config["joints"]]


def schema(config: dict) -> pa.Schema:
    return pa.schema(
        [pa.field("sample", pa.int64())]
        + float_columns(config["perturbed"])
        + [pa.field("flat_base", pa.bool_())]
        + float_columns(metric_names(config))
        + [pa.field("saturated", pa.bool_()), pa.field("error", pa.string())]
    )


# ---- the worker's side ----------------------------------------------------------------------------


def _system(config: dict, paths: dict) -> CoSimulation:
    joint_list = [tuple(j) for j in config["joints"]]
    return CoSimulation(paths, record=record_list(joint_list, config.get("attitude", False)),
                        stop_time=config["stop_time"], initialize=False)


def run_samples(config: dict, paths: dict, samples: list[dict]) -> list[dict]:
    key = (KIND, tuple(sorted((i, e["sha256"]) for i, e in config["fmus"].items())), config["stop_time"])
    joint_list = [tuple(j) for j in config["joints"]]
    rows = []
    for sample in samples:
        robot = dict(config["robot"])
        robot.update({n: sample[n] for n in config["perturbed"] if n in sample})
        row = {k: v for k, v in sample.items()}
        try:
            sim = worker.cached(key, lambda: _system(config, paths))
            try:
                sim.reset({"planner": config["planner"], "robot": robot})
            except FMUError as exc:
                if exc.function != "fmi2Reset":
                    raise
                # an instance that cannot even reset (fatal): a new system, once
                worker.drop(key)
                sim = worker.cached(key, lambda: _system(config, paths))
                sim.reset({"planner": config["planner"], "robot": robot})
            sim.run(config["stop_time"], config["step"])
            row.update(metrics(sim.results(), joint_list, config["V_max"], config.get("attitude", False)))
            row["error"] = None
        except (FMUError, ValueError) as exc:
            row.update({n: math.nan for n in metric_names(config)})
            row["saturated"] = None
            row["error"] = worker.error_text(exc)
        rows.append(row)
    return rows


def attitude_error(robot: np.ndarray, plan: np.ndarray) -> tuple[float, np.ndarray]:
    """The rotation from the plan's attitude to the robot's (quaternions w, x, y, z, base to
    inertial): its angle (rad) and its axis in inertial components (zero for no rotation)."""
    def rot(q):
        return Rotation.from_quat([q[1], q[2], q[3], q[0]])

    vector = (rot(robot) * rot(plan).inv()).as_rotvec()
    angle = float(np.linalg.norm(vector))
    return angle, (vector / angle if angle > 0 else np.zeros(3))


def metrics(r: np.ndarray, joint_list, v_max: float, attitude: bool = False) -> dict:
    out = {
        "base.theta_final": float(r["robot.base.theta"][-1]),
        "base.theta_plan_final": float(r["planner.base.theta_plan"][-1]),
    }
    out["base.theta_error"] = out["base.theta_final"] - out["base.theta_plan_final"]
    out["peak_current"] = max(float(np.abs(r[f"robot.{a}.current[{i}]"]).max()) for a, i in joint_list)
    out["peak_voltage"] = max(float(np.abs(r[f"robot.{a}.voltage[{i}]"]).max()) for a, i in joint_list)
    out["saturated"] = bool(out["peak_voltage"] >= v_max * (1 - 1e-9))
    if attitude:
        angle, axis = attitude_error(np.array([r[f"robot.base.quaternion.{c}"][-1] for c in QUATERNION]),
                                     np.array([r[f"planner.base.quaternion_plan.{c}"][-1] for c in QUATERNION]))
        out["base.attitude_error"] = angle
        out.update({f"base.attitude_error_axis.{c}": float(v) for c, v in zip("xyz", axis)})
    for a, i in joint_list:
        out[f"{a}.q_error[{i}]"] = float(r[f"robot.{a}.q[{i}]"][-1] - r[f"planner.{a}.q_ref[{i}]"][-1])
    return out


def nominal_row(study: Study, paths: dict | None = None) -> dict:
    """The nominal robot's run (no perturbation), in this process."""
    paths = paths or worker.fmu_paths(study.config, study.fmu_bytes)
    return run_samples(study.config, paths, [{"sample": -1}])[0]


# ---- outputs ---------------------------------------------------------------------------------------


def sensitivity_factors(config: dict, df):
    """What the sensitivity fit regresses on: per perturbed group a column whose relative
    deviation from its nominal is the group's (a scale factor's own column, a tensor's trace, a
    CM offset's length; groups with a zero nominal do not vary and are left out). Returns the
    table with those columns, label -> column, and the columns' nominal values."""
    df = df.copy()
    factors, nominal = {}, {}
    for label, names, how in config["groups"]:
        base = [config["nominal"][n] for n in names]
        if how == "scale":
            column, value = names[0], base[0]
        elif how == "tensor":
            column, value = f"{label} trace", sum(base[:3])
            df[column] = df[names[:3]].sum(axis=1)
        else:
            column, value = f"{label} length", float(np.linalg.norm(base))
            df[column] = np.linalg.norm(df[names].to_numpy(float), axis=1)
        if value != 0:
            factors[label], nominal[column] = column, value
    return df, factors, nominal


def summarize(study: Study, table: pa.Table, nominal: dict | None = None) -> dict:
    from . import report

    df = table.to_pandas()
    ok = df[df["error"].isna()]
    config = study.config
    out = {
        "samples": len(df),
        "failed": int(df["error"].notna().sum()),
        "flat_base": int(df["flat_base"].sum()),
        "spread": config["spread"],
        "seed": config["seed"],
        "step": config["step"],
        "saturated": int(ok["saturated"].sum()),
        # the plan's final attitude is the same for every sample: not a statistic
        "attitude": bool(config.get("attitude")),
        "metrics": {m: report.describe(ok[m]) for m in metric_names(config) if m != "base.theta_plan_final"},
    }
    if nominal is not None:
        out["nominal"] = {k: v for k, v in nominal.items() if k != "sample"}
    if len(ok) >= 3 and config["spread"] > 0:
        sens = report.sensitivity(*sensitivity_factors(config, df), config["spread"])
        out["sensitivity"] = sens.to_dict(orient="records")
    return out


def summary_text(summary: dict) -> str:
    deg = math.pi / 180.0
    m = summary["metrics"]["base.theta_error"]
    lines = [
        f"Uncertainty study: {summary['samples']} robots, inertial parameters with {summary['spread']:.1%} relative "
        f"standard deviation (lognormal, seed {summary['seed']}), plan of the nominal robot, step {summary['step']:g} s",
        f"failed samples: {summary['failed']}; voltage saturated: {summary['saturated']}; "
        f"flat-plate base inertia: {summary['flat_base']}",
    ]
    if "nominal" in summary:
        nominal = summary["nominal"]
        lines.append(f"nominal robot: final base {'yaw' if summary['attitude'] else 'attitude'} error "
                     f"{nominal['base.theta_error'] / deg:+.4g} deg"
                     + (f", final base attitude error {nominal['base.attitude_error'] / deg:.4g} deg"
                        if summary["attitude"] else ""))
    ci = int(round(100 * m["confidence"]))
    lines += [
        "",
        f"{'metric':<32s}{'mean':>12s}{'std':>11s}{f'mean {ci}% CI':>27s}{f'std {ci}% CI':>23s}{'2.5%':>12s}{'97.5%':>12s}",
    ]
    for name, d in summary["metrics"].items():
        angle = name.startswith("base.theta") or name == "base.attitude_error" or ".q_error" in name
        if angle:
            s, unit = 1 / deg, "deg"
        elif name.startswith("base.attitude_error_axis"):
            s, unit = 1.0, "1"
        else:
            s, unit = 1.0, "A" if "current" in name else "V"
        mean_ci = f"[{d['mean_ci'][0] * s:.5g}, {d['mean_ci'][1] * s:.5g}]"
        std_ci = f"[{d['std_ci'][0] * s:.4g}, {d['std_ci'][1] * s:.4g}]"
        label = f"{name} [{unit}]"
        lines.append(f"{label:<32s}{d['mean'] * s:12.5g}{d['std'] * s:11.4g}{mean_ci:>27s}{std_ci:>23s}"
                     f"{d['p2.5'] * s:12.5g}{d['p97.5'] * s:12.5g}")
    if summary.get("sensitivity"):
        what = "yaw" if summary["attitude"] else "attitude"
        lines += ["", f"sensitivity of the final base {what} ({summary['sensitivity'][0]['method']}):"]
        for r in summary["sensitivity"][:8]:
            lines.append(f"  {r['parameter']:<22s}{r['per_sigma'] / deg:+.5f} deg per sigma   r = {r['correlation']:+.2f}")
    return "\n".join(lines) + "\n"


def write_outputs(study: Study, table: pa.Table, out: Path, nominal: dict | None = None, plots: bool = True) -> list[Path]:
    from . import report

    out = Path(out)
    df = table.to_pandas()
    summary = summarize(study, table, nominal)
    files = report.write_table(df, summary_text(summary), out)
    files.append(report.write_json(out / "summary.json", summary))
    if plots and summary["samples"] > summary["failed"]:
        title = f"{summary['samples']} robots, {study.config['spread']:.0%} inertial parameter spread"
        files.append(report.plot_histograms(df, joint_error_names(study.config), study.config["V_max"], title,
                                            out / "histograms.png", bool(study.config.get("attitude"))))
        if summary.get("sensitivity"):
            import pandas as pd

            files.append(report.plot_sensitivity(pd.DataFrame(summary["sensitivity"]),
                                                 "Which parameter moves the final base "
                                                 + ("yaw" if summary["attitude"] else "attitude"),
                                                 out / "sensitivity.png"))
    return files
