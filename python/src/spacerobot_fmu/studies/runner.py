"""The Dask task (and the serial path): run_chunk(kind, config, fmu_bytes, index, samples) -> rows,
the kind looked up in kinds.KINDS, the FMUs and systems kept by worker.py. Imports kinds and
worker.
"""

from __future__ import annotations

import os
from pathlib import Path

from .kinds import study_kind
from .worker import fmu_paths

# Fault injection for the tests: "CHUNK:MARKER" makes the worker process that first runs chunk
# CHUNK exit abruptly (once: MARKER records that it happened), as a dying worker does.
CRASH_ENV = "SPACEROBOT_STUDY_CRASH_CHUNK"


def _maybe_crash(index: int) -> None:
    spec = os.environ.get(CRASH_ENV)
    if not spec:
        return
    chunk, _, marker = spec.partition(":")
    if int(chunk) == index and marker and not os.path.exists(marker):
        Path(marker).write_text(str(os.getpid()))
        os._exit(17)


def run_chunk(kind: str, config: dict, fmu_bytes: dict, index: int, samples: list[dict]) -> list[dict]:
    """One chunk's rows, by the kind's run_samples on this worker's copies of the FMUs."""
    _maybe_crash(index)
    return study_kind(kind).run_samples(config, fmu_paths(config, fmu_bytes), samples)
