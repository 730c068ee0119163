"""What a worker runs: one chunk of samples on FMU instances that the worker loads once and
reuses (fmi2Reset between samples), so a sample costs its co-simulation and not an FMU load.

run_chunk(kind, config, fmu_bytes, index, samples) -> rows is the Dask task (and the serial
path). The FMU files come as bytes by SHA-256 and are written once per worker process into a
private directory; instances are cached per thread.
"""

from __future__ import annotations

import atexit
import os
import shutil
import tempfile
import threading
from pathlib import Path

from ..fmu import FMUError

# Fault injection for the tests: "CHUNK:MARKER" makes the worker process that first runs chunk
# CHUNK exit abruptly (once: MARKER records that it happened), as a dying worker does.
CRASH_ENV = "SPACEROBOT_STUDY_CRASH_CHUNK"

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


def _maybe_crash(index: int) -> None:
    spec = os.environ.get(CRASH_ENV)
    if not spec:
        return
    chunk, _, marker = spec.partition(":")
    if int(chunk) == index and marker and not os.path.exists(marker):
        Path(marker).write_text(str(os.getpid()))
        os._exit(17)


def run_chunk(kind: str, config: dict, fmu_bytes: dict, index: int, samples: list[dict]) -> list[dict]:
    _maybe_crash(index)
    from . import reachability, uncertainty

    kinds = {"uncertainty": uncertainty.run_samples, "reachability": reachability.run_samples}
    try:
        run = kinds[kind]
    except KeyError:
        raise ValueError(f"unknown study kind {kind!r}; have {sorted(kinds)}") from None
    return run(config, fmu_paths(config, fmu_bytes), samples)
