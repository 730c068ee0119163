"""Uncertainty study (Monte-Carlo): plan once with the nominal robot, run that plan on N robots
whose inertial parameters are drawn from a seeded distribution, and see where the base ends.

Perturbed (every one the robot FMU declares): base mass; base inertia (base.I.xx = base.I.yy by
one factor, base.I.zz by another); per link the mass <arm>.m[i], the CM offset <arm>.l[i] and the
inertia <arm>.I[i]; per motor the rotor inertia <arm>.motor.J[i]. Each value is its nominal times
a lognormal factor of mean 1 and the given relative standard deviation (positive whatever the
spread; exactly 1 at zero spread). Principal moments that would break the triangle inequality
(I.zz > I.xx + I.yy) are made a flat plate (I.xx = I.yy = I.zz / 2), which the summary counts.
A link's <arm>.I[i] is its moment about the joint axis, its other two moments fixed by the robot
description: at large spreads the FMU may refuse a sample for the triangle inequality, and that
sample is recorded with the FMU's message.

The planner gets the nominal parameters only (the plan is the same for every sample: the
planner is deterministic, so re-initializing it after fmi2Reset re-makes the same plan bit for
bit); the robot gets the sample's. Per sample: the final base attitude error (robot base.theta
minus the plan's base.theta_plan at the end), the final joint errors (q - q_ref), the peak motor
current and voltage over all joints at the communication points, and whether the voltage reached
V_max (saturation).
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
from ..paper import scenario
from . import worker
from .study import Study, float_columns, fmu_entries

KIND = "uncertainty"
DEFAULT_SPREAD = 0.05
METRICS = ["base.theta_final", "base.theta_plan_final", "base.theta_error", "peak_current", "peak_voltage"]


def joints(robot_vars: dict) -> list[tuple[str, int]]:
    """(arm, joint) of every link the robot declares, in declaration order."""
    out = []
    for name in robot_vars:
        m = re.fullmatch(r"(\w+)\.m\[(\d+)\]", name)
        if m:
            out.append((m.group(1), int(m.group(2))))
    return out


def perturbed_parameters(robot_vars: dict) -> list[tuple[str, list[str]]]:
    """(factor name, the robot parameters it scales): one factor per parameter, except the base's
    in-plane principal moments, which share one."""
    groups = [("base.m", ["base.m"]), ("base.I.xx=yy", ["base.I.xx", "base.I.yy"]), ("base.I.zz", ["base.I.zz"])]
    for arm, i in joints(robot_vars):
        groups += [(n, [n]) for n in (f"{arm}.m[{i}]", f"{arm}.l[{i}]", f"{arm}.I[{i}]", f"{arm}.motor.J[{i}]")]
    return [(g, names) for g, names in groups if all(n in robot_vars for n in names)]


def lognormal_factors(rng: np.random.Generator, n: int, k: int, spread: float) -> np.ndarray:
    """n x k factors of mean 1 and relative standard deviation `spread`."""
    if spread < 0:
        raise ValueError(f"relative spread {spread} < 0")
    s = math.sqrt(math.log1p(spread * spread))
    z = rng.standard_normal((n, k))
    return np.exp(s * z - 0.5 * s * s)


def record_list(joint_list) -> list[str]:
    rec = ["robot.base.theta", "planner.base.theta_plan"]
    for arm, i in joint_list:
        rec += [f"robot.{arm}.q[{i}]", f"planner.{arm}.q_ref[{i}]", f"robot.{arm}.current[{i}]",
                f"robot.{arm}.voltage[{i}]"]
    return rec


def make_study(
    fmu_dir: str | Path | None = None,
    *,
    samples: int = 100,
    spread: float = DEFAULT_SPREAD,
    seed: int = 1,
    step: float = scenario.STEP,
    stop_time: float | None = None,
    planner_params: dict | None = None,
    robot_params: dict | None = None,
    shared_params: dict | None = None,
    chunk_size: int = 16,
) -> Study:
    """The study: the demo's nominal system (its planner parameters and base target, unless
    planner_params set base.theta_final), planner_params / robot_params for one FMU,
    shared_params (robot description names) for every FMU that declares them."""
    paths = scenario.fmu_paths(fmu_dir)
    fmu_vars = {inst: variables(p) for inst, p in paths.items()}
    planner_params, robot_params = dict(planner_params or {}), dict(robot_params or {})
    for inst, given in (("planner", planner_params), ("robot", robot_params)):
        for name in given:
            if name not in fmu_vars[inst]:
                raise KeyError(f"{paths[inst].name} declares no parameter {name!r}")
    target = planner_params.get("base.theta_final")
    params, _, _ = scenario.scenario_parameters(fmu_dir, shared_params or {}, base_target=target)
    planner = params["planner"] | planner_params
    robot = params["robot"] | robot_params
    stop = float(stop_time if stop_time is not None else planner.get("T", scenario.T_MOTION))

    robot_vars = fmu_vars["robot"]
    groups = perturbed_parameters(robot_vars)
    nominal = {n: float(robot.get(n, start_value(robot_vars[n]))) for _, names in groups for n in names}
    rng = np.random.default_rng(seed)
    factors = lognormal_factors(rng, samples, len(groups), spread)
    rows = []
    for k in range(samples):
        row = {"sample": k}
        for (_, names), f in zip(groups, factors[k]):
            for n in names:
                row[n] = nominal[n] * float(f)
        if {"base.I.xx", "base.I.yy", "base.I.zz"} <= row.keys() and row["base.I.zz"] > row["base.I.xx"] + row["base.I.yy"]:
            row["base.I.xx"] = row["base.I.yy"] = row["base.I.zz"] / 2.0
            row["flat_base"] = True
        rows.append(row)

    fmus, blobs = fmu_entries(paths)
    jl = joints(robot_vars)
    config = {
        "fmus": fmus,
        "planner": planner,
        "robot": robot,
        "perturbed": [n for _, names in groups for n in names],
        "nominal": nominal,
        "spread": spread,
        "seed": seed,
        "step": step,
        "stop_time": stop,
        "joints": [list(j) for j in jl],
        "V_max": float(robot.get("V_max", start_value(robot_vars["V_max"]))) if "V_max" in robot_vars else math.inf,
    }
    for r in rows:
        r.setdefault("flat_base", False)
    return Study(KIND, config, rows, schema(config), chunk_size, blobs)


def joint_error_names(config: dict) -> list[str]:
    return [f"{arm}.q_error[{i}]" for arm, i in config["joints"]]


def schema(config: dict) -> pa.Schema:
    return pa.schema(
        [pa.field("sample", pa.int64())]
        + float_columns(config["perturbed"])
        + [pa.field("flat_base", pa.bool_())]
        + float_columns(METRICS + joint_error_names(config))
        + [pa.field("saturated", pa.bool_()), pa.field("error", pa.string())]
    )


# ---- the worker's side ----------------------------------------------------------------------------


def _system(config: dict, paths: dict) -> CoSimulation:
    joint_list = [tuple(j) for j in config["joints"]]
    return CoSimulation(paths, record=record_list(joint_list), stop_time=config["stop_time"], initialize=False)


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
            row.update(metrics(sim.results(), joint_list, config["V_max"]))
            row["error"] = None
        except (FMUError, ValueError) as exc:
            row.update({n: math.nan for n in METRICS + joint_error_names(config)})
            row["saturated"] = None
            row["error"] = worker.error_text(exc)
        rows.append(row)
    return rows


def metrics(r: np.ndarray, joint_list, v_max: float) -> dict:
    out = {
        "base.theta_final": float(r["robot.base.theta"][-1]),
        "base.theta_plan_final": float(r["planner.base.theta_plan"][-1]),
    }
    out["base.theta_error"] = out["base.theta_final"] - out["base.theta_plan_final"]
    out["peak_current"] = max(float(np.abs(r[f"robot.{a}.current[{i}]"]).max()) for a, i in joint_list)
    out["peak_voltage"] = max(float(np.abs(r[f"robot.{a}.voltage[{i}]"]).max()) for a, i in joint_list)
    out["saturated"] = bool(out["peak_voltage"] >= v_max * (1 - 1e-9))
    for a, i in joint_list:
        out[f"{a}.q_error[{i}]"] = float(r[f"robot.{a}.q[{i}]"][-1] - r[f"planner.{a}.q_ref[{i}]"][-1])
    return out


def nominal_row(study: Study, paths: dict | None = None) -> dict:
    """The nominal robot's run (no perturbation), in this process."""
    paths = paths or worker.fmu_paths(study.config, study.fmu_bytes)
    return run_samples(study.config, paths, [{"sample": -1}])[0]


# ---- outputs ---------------------------------------------------------------------------------------


def factor_columns(config: dict) -> dict[str, str]:
    """Sensitivity label -> the column that carries that factor (xx and yy share one)."""
    out = {}
    for name in config["perturbed"]:
        if name == "base.I.yy" and "base.I.xx" in config["perturbed"]:
            continue
        out["base.I.xx=yy" if name == "base.I.xx" else name] = name
    return out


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
        "metrics": {m: report.describe(ok[m]) for m in METRICS + joint_error_names(config)
                    if m != "base.theta_plan_final"},
    }
    if nominal is not None:
        out["nominal"] = {k: v for k, v in nominal.items() if k != "sample"}
    if len(ok) >= 3 and config["spread"] > 0:
        sens = report.sensitivity(df, factor_columns(config), config["nominal"], config["spread"])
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
        lines.append(f"nominal robot: final base attitude error {summary['nominal']['base.theta_error'] / deg:+.4f} deg")
    ci = int(round(100 * m["confidence"]))
    lines += [
        "",
        f"{'metric':<26s}{'mean':>12s}{'std':>11s}{f'mean {ci}% CI':>27s}{f'std {ci}% CI':>23s}{'2.5%':>12s}{'97.5%':>12s}",
    ]
    for name, d in summary["metrics"].items():
        angle = name.startswith("base.theta") or ".q_error" in name
        s, unit = (1 / deg, "deg") if angle else (1.0, "A" if "current" in name else "V")
        mean_ci = f"[{d['mean_ci'][0] * s:.5g}, {d['mean_ci'][1] * s:.5g}]"
        std_ci = f"[{d['std_ci'][0] * s:.4g}, {d['std_ci'][1] * s:.4g}]"
        label = f"{name} [{unit}]"
        lines.append(f"{label:<26s}{d['mean'] * s:12.5g}{d['std'] * s:11.4g}{mean_ci:>27s}{std_ci:>23s}"
                     f"{d['p2.5'] * s:12.5g}{d['p97.5'] * s:12.5g}")
    if summary.get("sensitivity"):
        lines += ["", f"sensitivity of the final base attitude ({summary['sensitivity'][0]['method']}):"]
        for r in summary["sensitivity"][:8]:
            lines.append(f"  {r['parameter']:<22s}{r['per_sigma'] / deg:+.5f} deg per sigma   r = {r['correlation']:+.2f}")
    return "\n".join(lines) + "\n"


def write_outputs(study: Study, table: pa.Table, out: Path, nominal: dict | None = None, plots: bool = True) -> list[Path]:
    from . import report

    out = Path(out)
    files = []
    df = table.to_pandas()
    df.to_csv(out / "results.csv", index=False)
    files.append(out / "results.csv")
    summary = summarize(study, table, nominal)
    files.append(report.write_json(out / "summary.json", summary))
    text = summary_text(summary)
    (out / "summary.txt").write_text(text)
    files.append(out / "summary.txt")
    if plots and summary["samples"] > summary["failed"]:
        title = f"{summary['samples']} robots, {study.config['spread']:.0%} inertial parameter spread"
        files.append(report.plot_histograms(df, joint_error_names(study.config), study.config["V_max"], title,
                                            out / "histograms.png"))
        if summary.get("sensitivity"):
            import pandas as pd

            files.append(report.plot_sensitivity(pd.DataFrame(summary["sensitivity"]),
                                                 "Which parameter moves the final base attitude", out / "sensitivity.png"))
    return files
