"""Where the FMUs and outputs are: the repository's dist/ when the package runs from a checkout
(editable install, `make setup`), else ./dist; SPACEROBOT_FMU_DIR overrides the FMU directory."""

from __future__ import annotations

import os
from pathlib import Path


def repository_root() -> Path | None:
    """The checkout this package lives in (python/src/spacerobot_fmu -> three levels up)."""
    root = Path(__file__).resolve().parents[3]
    return root if (root / "Cargo.toml").is_file() and (root / "python" / "pyproject.toml").is_file() else None


def default_out_dir() -> Path:
    root = repository_root()
    return root / "dist" if root is not None else Path("dist")


def default_fmu_dir() -> Path:
    env = os.environ.get("SPACEROBOT_FMU_DIR")
    return Path(env) if env else default_out_dir()


def fmu_paths(fmu_dir: str | Path | None = None) -> dict[str, Path]:
    """The paper system's instances: planner and robot."""
    d = Path(fmu_dir) if fmu_dir is not None else default_fmu_dir()
    return {"planner": d / "PolynomialPlanner.fmu", "robot": d / "SpaceRobot.fmu"}


def require(paths) -> None:
    missing = [str(p) for p in paths if not Path(p).is_file()]
    if missing:
        raise FileNotFoundError(f"{', '.join(missing)} not found: build the FMUs first (make fmus)")
