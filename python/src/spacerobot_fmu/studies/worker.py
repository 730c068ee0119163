"""What a worker process keeps between chunks: its copies of the FMU files (sent as bytes by
SHA-256, written once per process into a private directory) and the systems it loaded (cached per
thread and reused, fmi2Reset between samples, so a sample costs its co-simulation and not an FMU
load); and what a failed sample records. Imports the library's fmu only.
"""

from __future__ import annotations

import atexit
import shutil
import tempfile
import threading
from pathlib import Path

from ..fmu import FMUError

_FILES: dict[str, Path] = {}
_FILES_LOCK = threading.Lock()
_LOCAL = threading.local()


def fmu_file(name: str, digest: str, fmu_bytes: dict) -> Path:
    """This worker's copy of an FMU (by digest), written on first use."""
    with _FILES_LOCK:
        path = _FILES.get(digest)
        if path is None or not path.is_file():
            directory = Path(tempfile.mkdtemp(prefix="spacerobot-study-"))
            atexit.register(shutil.rmtree, directory, True)
            path = directory / name
            path.write_bytes(fmu_bytes[digest])
            _FILES[digest] = path
        return path


def fmu_paths(config: dict, fmu_bytes: dict) -> dict[str, Path]:
    return {inst: fmu_file(e["name"], e["sha256"], fmu_bytes) for inst, e in config["fmus"].items()}


def cached(key: tuple, make):
    """A per-thread cache of systems: a thread never shares FMU instances with another."""
    systems = getattr(_LOCAL, "systems", None)
    if systems is None:
        systems = _LOCAL.systems = {}
    if key not in systems:
        systems[key] = make()
    return systems[key]


def drop(key: tuple) -> None:
    """Forget (and close) a cached system, e.g. after an FMU became unusable."""
    system = getattr(_LOCAL, "systems", {}).pop(key, None)
    if system is not None:
        try:
            system.close()
        except Exception:  # an instance in fatal state may refuse even that
            pass


def error_text(exc: BaseException) -> str:
    """What a sample records: the FMU's own message when it gave one."""
    if isinstance(exc, FMUError):
        return f"{exc.instance}: {exc.message}"  # the FMU's message names the function
    return f"{type(exc).__name__}: {exc}"


