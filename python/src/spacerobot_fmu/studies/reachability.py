"""Reachability study of a planar robot (the paper's planner; a 3D robot's map is attitude_map.py):
over a grid of base mass x base inertia (optionally x a scale of every link mass), the range of
final base attitudes the planner can reach and whether a target (the paper's 5 deg) is in it.

The range is the planner's: its calculated parameters base.theta_final_min / max, readable once
it left initialization mode. A target out of reach is refused at fmi2ExitInitializationMode with
a message naming the range; the study then reads the range from that message (9 decimals) and
probes again with a target inside it to get the calculated parameters to the bit. Where the
planner refuses for another reason (an impossible robot), the grid point records its message.
The base inertia sets base.I.xx = base.I.yy = base.I.zz (a physical set of principal moments).
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pyarrow as pa

from ..fmu import FMUError, Slave
from ..fmu_file import start_value, variables
from ..paper import scenario
from . import worker
from .study import Study, fmu_entries

KIND = "reachability"
DEFAULT_MASSES = tuple(np.round(np.geomspace(1.0, 40.0, 13), 4))
DEFAULT_INERTIAS = tuple(np.round(np.geomspace(0.1, 4.0, 13), 4))

# the planner names the range as "reachable: base.theta_final in [<lo> rad (<deg>°), <hi> rad (<deg>°)]"
_REACHABLE = re.compile(r"reachable: base\.theta_final in \[\s*([-+0-9.eE]+) rad[^,]*,\s*([-+0-9.eE]+) rad")


def link_mass_names(planner_vars: dict) -> list[str]:
    return [n for n in planner_vars if re.fullmatch(r"\w+\.m\[\d+\]", n)]


def make_study(
    fmu_dir: str | Path | None = None,
    *,
    masses=DEFAULT_MASSES,
    inertias=DEFAULT_INERTIAS,
    link_mass_scales=(1.0,),
    target: float = scenario.PAPER_BASE_TARGET,
    planner_params: dict | None = None,
    chunk_size: int = 16,
) -> Study:
    paths = scenario.fmu_paths(fmu_dir)
    planner_fmu = paths["planner"]
    pvars = variables(planner_fmu)
    planner_params = dict(planner_params or {})
    for name in planner_params:
        if name not in pvars:
            raise KeyError(f"{planner_fmu.name} declares no parameter {name!r}")
    planner = scenario.planner_parameters(target) | planner_params
    links = link_mass_names(pvars)
    nominal_links = {n: float(planner.get(n, start_value(pvars[n]))) for n in links}
    rows = []
    for s in link_mass_scales:
        for m in masses:
            for inertia in inertias:
                rows.append({"sample": len(rows), "base.m": float(m), "base.I": float(inertia),
                             "link_mass_scale": float(s)})
    fmus, blobs = fmu_entries({"planner": planner_fmu})
    config = {"fmus": fmus, "planner": planner, "target": float(planner["base.theta_final"]),
              "link_masses": nominal_links,
              # the planner's own robot (the paper's Table 2): marked on the map
              "declared_base": [float(start_value(pvars["base.m"])), float(start_value(pvars["base.I.zz"]))]}
    return Study(KIND, config, rows, schema(), chunk_size, blobs)


def schema() -> pa.Schema:
    return pa.schema([
        pa.field("sample", pa.int64()),
        pa.field("base.m", pa.float64()),
        pa.field("base.I", pa.float64()),
        pa.field("link_mass_scale", pa.float64()),
        pa.field("theta_final_min", pa.float64()),
        pa.field("theta_final_max", pa.float64()),
        pa.field("target", pa.float64()),
        pa.field("target_reachable", pa.bool_()),
        pa.field("range_from", pa.string()),  # "calculated" parameters, or the refusal "message"
        pa.field("error", pa.string()),
    ])


def grid_parameters(config: dict, sample: dict) -> dict:
    p = dict(config["planner"])
    p["base.m"] = sample["base.m"]
    for axis in ("xx", "yy", "zz"):
        p[f"base.I.{axis}"] = sample["base.I"]
    for name, value in config["link_masses"].items():
        p[name] = value * sample["link_mass_scale"]
    return p


def _initialize(planner: Slave, parameters: dict) -> tuple[float, float]:
    planner.clear_messages()
    planner.reset()
    planner.initialize(parameters)
    return planner.get("base.theta_final_min"), planner.get("base.theta_final_max")


def probe(planner: Slave, parameters: dict) -> tuple[float, float, bool, str]:
    """(lo, hi, target accepted, where the range came from); FMUError if the planner refuses
    without naming a range."""
    try:
        lo, hi = _initialize(planner, parameters)
        return lo, hi, True, "calculated"
    except FMUError as exc:
        found = [m for m in map(_REACHABLE.search, exc.messages) if m]
        if not found:
            raise
        lo, hi = float(found[-1].group(1)), float(found[-1].group(2))
    if not (math.isfinite(lo) and math.isfinite(hi) and lo <= hi):
        return lo, hi, False, "message"
    try:  # the exact range: a target inside it is accepted and the range does not depend on it
        exact = _initialize(planner, parameters | {"base.theta_final": 0.5 * (lo + hi)})
        return exact[0], exact[1], False, "calculated"
    except FMUError:
        return lo, hi, False, "message"


def run_samples(config: dict, paths: dict, samples: list[dict]) -> list[dict]:
    key = (KIND, config["fmus"]["planner"]["sha256"])
    rows = []
    for sample in samples:
        row = dict(sample)
        try:
            planner = worker.cached(key, lambda: Slave(paths["planner"], "planner", logging_on=True))
            lo, hi, accepted, source = probe(planner, grid_parameters(config, sample))
            t = config["target"]
            row.update({"theta_final_min": lo, "theta_final_max": hi, "target": t,
                        "target_reachable": bool(accepted or lo <= t <= hi), "range_from": source, "error": None})
        except FMUError as exc:
            row.update({"theta_final_min": math.nan, "theta_final_max": math.nan, "target": config["target"],
                        "target_reachable": None, "range_from": None, "error": worker.error_text(exc)})
        rows.append(row)
    return rows


# ---- outputs ---------------------------------------------------------------------------------------


def summary_text(study: Study, table: pa.Table) -> str:
    df = table.to_pandas()
    ok = df[df["error"].isna()]
    t = study.config["target"]
    deg = math.pi / 180.0
    lines = [
        f"Reachability study: {len(df)} robots (base mass x base inertia"
        + (" x link mass scale" if df["link_mass_scale"].nunique() > 1 else "") + "), target "
        f"{t / deg:.3f} deg: reachable for {int(ok['target_reachable'].sum())}, not for "
        f"{int((~ok['target_reachable'].astype(bool)).sum())}, planner refused {int(df['error'].notna().sum())}",
        "",
        f"{'base.m':>10s}{'base.I':>10s}{'links x':>9s}{'min deg':>10s}{'max deg':>10s}  target",
    ]
    for d in df.to_dict(orient="records"):
        head = f"{d['base.m']:10.4g}{d['base.I']:10.4g}{d['link_mass_scale']:9.3g}"
        if isinstance(d["error"], str):
            lines.append(f"{head}  refused: {d['error'][:100]}")
        else:
            lines.append(f"{head}{d['theta_final_min'] / deg:10.4f}{d['theta_final_max'] / deg:10.4f}  "
                         f"{'reachable' if d['target_reachable'] else '-'}")
    return "\n".join(lines) + "\n"


def write_outputs(study: Study, table: pa.Table, out: Path, plots: bool = True) -> list[Path]:
    from . import report

    out = Path(out)
    df = table.to_pandas()
    files = report.write_table(df, summary_text(study, table), out)
    if plots and df["error"].isna().any():
        t = study.config["target"]
        for s in sorted(df["link_mass_scale"].unique()):
            part = df[(df["link_mass_scale"] == s) & df["error"].isna()]
            if part.empty:
                continue
            name = "reachability_map.png" if s == 1.0 else f"reachability_map_links_x{s:g}.png"
            paper = tuple(study.config["declared_base"])
            files.append(report.plot_reachability(
                part, t, paper, out / name,
                f"Reachable final base attitudes (the planner's range, b4 and split automatic), "
                f"link masses x {s:g}"))
    return files
