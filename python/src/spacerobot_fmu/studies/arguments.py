"""Command-line values of the studies: grids of numbers and NAME=VALUE assignments checked against
the variables an FMU declares and converted to their FMI types. Imports the library's fmu_file only.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..fmu_file import parse_value, variables


def grid(text: str) -> list[float]:
    """'1,2,4' or 'START:STOP:N' (N values spaced geometrically from START to STOP)."""
    if ":" in text:
        start, stop, n = text.split(":")
        return [float(v) for v in np.round(np.geomspace(float(start), float(stop), int(n)), 6)]
    return [float(v) for v in text.split(",") if v.strip()]


def linear_grid(text: str) -> list[float]:
    """'-20,0,20' or 'START:STOP:N' (N values spaced evenly from START to STOP)."""
    if ":" in text:
        start, stop, n = text.split(":")
        return [float(v) for v in np.round(np.linspace(float(start), float(stop), int(n)), 9)]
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
