"""Where the FMUs and outputs are: the repository's dist/ when the package runs from a checkout
(editable install, `make setup`), else ./dist; SPACEROBOT_FMU_DIR overrides the FMU directory.

Knows no FMU by name (each application names its own files); imports nothing of this package."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Mapping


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


def instance_paths(file_names: Mapping[str, str], fmu_dir: str | Path | None = None) -> dict[str, Path]:
    """Instance name -> its FMU file (`file_names`: instance -> file name) in fmu_dir (default:
    default_fmu_dir())."""
    d = Path(fmu_dir) if fmu_dir is not None else default_fmu_dir()
    return {instance: d / name for instance, name in file_names.items()}


def require(paths) -> None:
    missing = [str(p) for p in paths if not Path(p).is_file()]
    if missing:
        raise FileNotFoundError(f"{', '.join(missing)} not found: build the FMUs first (make fmus)")
